"""Each element kind's law, run through the machine against its analytic answer.

One section per kind of :mod:`arrow_analog.elements`, in the order of ``KINDS``:
summer, integrator, pot, multiplier, servo, card, relay, limiter, deadzone, diode,
resolver, input.  (The high-gain amplifier's law is its loop: see test_kernel.)
"""
import numpy as np
import pytest

import arrow_analog
from arrow_analog import elements as E
from arrow_analog.elements import loaded_fraction
from arrow_analog.netlist import build_patch
from arrow_analog.program import compile_patch


@pytest.fixture(scope="module")
def swept():
    """Nonlinear elements fed one ramp, e from -60 V to +60 V over 1 s: the recording."""
    m = arrow_analog.load_string("""
blocks:
  - {name: IN, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: -60, v1: 60}}, out: e}
  - {name: L, kind: limiter, in: e, lo: -20, hi: 30, out: lim}
  - {name: D, kind: deadzone, in: e, d: 10, out: dz}
  - {name: DI, kind: diode, in: e, bias: 5, out: di}
  - {name: DR, kind: diode, in: e, forward: 0, out: dr}
  - {name: DB, kind: diode, in: e, forward: 0, bias: -15, out: db}
  - {name: R, kind: relay, ctl: e, a: -ref, b: +ref, hysteresis: 20, out: rel}
  - {name: R0, kind: relay, ctl: e, a: gnd, b: e, out: rel0}
  - {name: S, kind: servo, in: {e: 1}, out: th}
  - {name: RS, kind: resolver, servo: S, x: +ref, cos: c, sin: s, deg_per_volt: 1.5}
  - {name: P2, kind: pot, in: +ref, k: 0.25, out: y}
  - {name: RS2, kind: resolver, servo: S, x: e, y: y, cos: c2, sin: s2}
""")
    return m.run(1.0, dt=1e-3)


# --------------------------------------------------------------------------- summer
def test_summer_inverts_and_clips_at_machine_unit():
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.3, out: a}
  - {name: A1, kind: summer, in: {a: 1, +ref: {R: 10}}, out: s}
  - {name: A2, kind: summer, in: {a: 4}, out: big}
  - {name: A3, kind: summer, in: {a: 1}, rf: 0.1, out: small}
""")
    v = m.settle()
    assert v["s"] == pytest.approx(-(30 + 10)) and v["big"] == -100.0 and v["small"] == pytest.approx(-30.0)


# --------------------------------------------------------------------------- integrator
def test_exponential_decay(example, answer):
    rec = example("decay").run(5.0, dt=1e-3)
    np.testing.assert_allclose(rec.volts("x"), answer("decay", "x", rec.t), rtol=0, atol=1e-9)


def test_integrator_held_by_relay_control():
    m = arrow_analog.load_string("""
blocks:
  - {name: CLK, kind: input, signal: {table: [[0, -1], [1, -1], [1, 1], [2, 1], [2, -1]]}, out: ctl}
  - {name: I1, kind: integrator, in: {-ref: 0.1}, out: x, control: ctl, control_mode: HOLD}
""")
    rec = m.run(3.0, dt=1e-3)
    # runs at 10 V/s except while ctl > 0 (1 s .. 2 s)
    assert rec.volts("x")[-1] == pytest.approx(20.0, abs=10 * 2e-3)


def test_integrator_reset_to_its_ic_by_relay_control():
    m = arrow_analog.load_string("""
blocks:
  - {name: CLK, kind: input, signal: {table: [[0, -1], [1, -1], [1, 1], [1.5, 1], [1.5, -1]]}, out: ctl}
  - {name: I1, kind: integrator, in: {-ref: 0.1}, out: x, ic: 5, control: ctl, control_mode: IC}
""")
    rec = m.run(3.0, dt=1e-3)
    x, t = rec.volts("x"), rec.t
    # the reset takes effect for the step at which ctl rises: from the next sample on, x is at its IC
    assert x[np.searchsorted(t, 1.0)] == pytest.approx(5 + 10 * 1.0, abs=10 * 1e-3)
    assert np.all(x[(t > 1.0005) & (t < 1.4995)] == 5.0)
    assert x[-1] == pytest.approx(5 + 10 * 1.5, abs=10 * 2e-3)       # then 10 V/s from 1.5 s


# --------------------------------------------------------------------------- pot
def test_pot_loading_law_from_the_patch():
    # pot 0.1 MΩ into a 1 MΩ input resistor: β = 10
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, r_pot: 0.1, out: a}
  - {name: A1, kind: summer, in: {a: {R: 1.0}}, out: s}
""")
    assert m.settle()["a"] == pytest.approx(100 * 0.5 / (1 + 0.25 / 10), rel=1e-14)


def test_pot_loaded_by_inputs_in_parallel_or_a_given_load():
    # P1 feeds 1 MΩ and 0.5 MΩ inputs: 1/3 MΩ in parallel, β = (1/3)/0.1; P2's load is given: β = 5
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.3, r_pot: 0.1, out: a}
  - {name: A1, kind: summer, in: {a: {R: 1.0}}, out: s1}
  - {name: A2, kind: summer, in: {a: {R: 0.5}}, out: s2}
  - {name: P2, kind: pot, in: -ref, k: 0.8, r_pot: 0.1, load: 0.5, out: b}
  - {name: P3, kind: pot, in: +ref, k: 0.8, r_pot: 0.1, out: c}
""")
    v = m.settle()
    k, beta = 0.3, (1 / 3) / 0.1
    assert v["a"] == pytest.approx(100 * k / (1 + k * (1 - k) / beta), rel=1e-14)
    assert v["b"] == pytest.approx(-100 * 0.8 / (1 + 0.8 * 0.2 / 5), rel=1e-14)
    assert v["c"] == pytest.approx(80.0, rel=1e-15)        # feeds nothing: no load
    m.set("P1.k", 0.6)                                     # the loaded fraction follows the setting
    assert m.settle()["a"] == pytest.approx(100 * loaded_fraction(0.6, beta), rel=1e-14)
    assert m.settle()["a"] == pytest.approx(100 * 0.6 / (1 + 0.6 * 0.4 / beta), rel=1e-14)


# --------------------------------------------------------------------------- multiplier
def test_multipliers_electronic_and_on_a_servo_shaft():
    """E_o = K E_1 E_2 / 100, clipped at the machine unit (and latched as an overload)."""
    m = arrow_analog.load_string("""
blocks:
  - {name: X, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: -100, v1: 100}}, out: x}
  - {name: Y, kind: input, signal: {constant: -70}, out: y}
  - {name: M1, kind: multiplier, x: x, y: y, out: xy}
  - {name: M2, kind: multiplier, x: x, y: y, k: 2, out: 2xy}
  - {name: SV, kind: servo, in: {x: 0.5}, out: sh}
  - {name: M3, kind: multiplier, servo: SV, y: y, k: 0.5, out: shy}
""")
    rec = m.run(1.0, dt=1e-3)
    x = -100 + 200 * rec.t
    np.testing.assert_allclose(rec.volts("xy"), x * -70 / 100, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rec.volts("2xy"), np.clip(2 * x * -70 / 100, -100, 100), rtol=0, atol=1e-12)
    np.testing.assert_allclose(rec.volts("shy"), 0.5 * (0.5 * x) * -70 / 100, rtol=0, atol=1e-12)
    (o,) = rec.overloads                   # 2 x y / 100 beyond 100 V while |x| > 71.4 V
    assert o.element == "M2" and o.peak == pytest.approx(140.0) and o.first_time == 0.0
    assert o.time_overloaded == pytest.approx(2 * (100 - 100 / 1.4) / 200, abs=2e-3)


# --------------------------------------------------------------------------- servo
def test_ideal_servo_follows_its_command_within_its_stops():
    m = arrow_analog.load_string("""
blocks:
  - {name: X, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: -100, v1: 100}}, out: x}
  - {name: S, kind: servo, in: {x: 0.5, +ref: 0.2}, lo: -10, hi: 45, out: sh}
""")
    rec = m.run(1.0, dt=1e-3)
    x = -100 + 200 * rec.t
    np.testing.assert_allclose(rec.volts("sh"), np.clip(0.5 * x + 20, -10, 45), rtol=0, atol=1e-12)  # not inverting


def test_second_order_servo_follows_the_damped_step_response():
    m = arrow_analog.load_string("""
blocks:
  - {name: IN, kind: input, signal: {constant: 10}, out: cmd}
  - {name: S, kind: servo, in: {cmd: 1}, out: shaft, wn: 20, zeta: 0.6}
""")
    rec = m.run(1.0, dt=1e-3)
    wn, z, t = 20.0, 0.6, rec.t
    wd = wn * np.sqrt(1 - z * z)
    step = 10 * (1 - np.exp(-z * wn * t) * (np.cos(wd * t) + z / np.sqrt(1 - z * z) * np.sin(wd * t)))
    np.testing.assert_allclose(rec.volts("shaft"), step, rtol=0, atol=1e-6)
    peak = int(np.argmax(rec.volts("shaft")))             # the overshoot, at t = π / ωd
    assert abs(t[peak] - np.pi / wd) <= 1e-3
    assert rec.volts("shaft")[peak] == pytest.approx(10 * (1 + np.exp(-np.pi * z / np.sqrt(1 - z * z))), abs=1e-4)


def test_second_order_servo_settles_and_respects_rate_limit():
    m = arrow_analog.load_string("""
blocks:
  - {name: IN, kind: input, signal: {step: {t: 0.0, v: 50}}, out: cmd}
  - {name: S, kind: servo, in: {cmd: 1}, out: shaft, wn: 20, zeta: 0.7, rate: 100}
""")
    rec = m.run(3.0, dt=1e-3)
    sh = rec.volts("shaft")
    assert sh[-1] == pytest.approx(50.0, abs=1e-3)
    assert np.max(np.diff(sh)) / 1e-3 <= 100.0 + 1e-6
    assert sh[np.searchsorted(rec.t, 0.25)] < 30.0       # rate-limited: 25 V at 0.25 s


def test_second_order_servo_stops_at_its_shaft_stops():
    m = arrow_analog.load_string("""
blocks:
  - {name: IN, kind: input, signal: {constant: 80}, out: cmd}
  - {name: S, kind: servo, in: {cmd: 1}, out: shaft, wn: 20, zeta: 0.2, hi: 60}
""")
    sh = m.run(3.0, dt=1e-3).volts("shaft")
    assert np.max(sh) == 60.0                              # never beyond the stop, though underdamped
    assert np.sum(sh == 60.0) > 500                        # held there while it would overshoot
    assert sh[-1] == pytest.approx(60.0, abs=1e-6)         # the command is beyond the stop: it rests there


# --------------------------------------------------------------------------- card
def test_card_swept_by_ramp_exact_at_taps_linear_between(example):
    m = example("card_sweep")
    rec = m.run(10.0, dt=1e-3)
    mach = rec.eng("40M")
    block = m.patch.blocks["C1"]
    taps, values = np.array(block.options["taps"]), np.array(block.options["values"])
    out = rec.volts("out")
    for tap, f in zip(taps, values):
        i = np.flatnonzero(np.isclose(mach, tap, atol=1e-12, rtol=0))
        if len(i):       # the ramp passes every tap at a whole step
            assert out[i[0]] == pytest.approx(100 * f, abs=1e-12)
    # between taps: np.interp is the independent answer
    np.testing.assert_allclose(out, 100 * np.interp(mach, taps, values), rtol=0, atol=1e-11)


def test_card_clamped_at_end_taps():
    m = arrow_analog.load_string("""
blocks:
  - {name: IN, kind: input, signal: {table: [[0, -100], [1, 100]]}, out: cmd}
  - {name: S, kind: servo, in: {cmd: 1}, out: shaft}
  - {name: C, kind: card, servo: S, exc: +ref, out: f, taps: [-50, 0, 50], values: [0.2, 0.5, -0.4]}
""")
    rec = m.run(1.0, dt=1e-2)
    shaft, f = rec.volts("shaft"), rec.volts("f")
    assert np.all(f[shaft <= -50] == 20.0) and np.all(f[shaft >= 50] == -40.0)


def test_card_on_a_negatively_scaled_shaft():
    """Taps in engineering units on a shaft of -20 V per unit: the card reads the unit, not the volts."""
    m = arrow_analog.load_string("""
nets: {-20u: {quantity: u, unit: "1", scale: -20}}
blocks:
  - {name: IN, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: 0, v1: 100}}, out: cmd}
  - {name: S, kind: servo, in: {cmd: -1}, out: -20u}
  - {name: C, kind: card, servo: S, exc: -ref, out: f, taps: [0, 1, 2, 5], values: [0.1, 0.5, -0.2, 0.9]}
""")
    rec = m.run(1.0, dt=1e-3)
    u = rec.eng("-20u")                                  # 0 .. 5
    np.testing.assert_allclose(rec.volts("f"), -100 * np.interp(u, [0, 1, 2, 5], [0.1, 0.5, -0.2, 0.9]),
                               rtol=0, atol=1e-11)


def _sweep_machine(cards):
    blocks = [
        {"name": "RAMP", "kind": "input", "signal": {"ramp": {"t0": 0, "t1": 10, "v0": 0, "v1": 100}}, "out": "cmd"},
        {"name": "MACH", "kind": "servo", "in": {"cmd": 1}, "out": "40M"},
        {"name": "ALT", "kind": "servo", "in": {"cmd": 1}, "out": "h/800"},
    ]
    for n, c in cards.items():
        if not c.blank:
            blocks.append({"name": f"C{n}", "kind": "card", "card": n, "exc": "+ref", "out": f"c{n}",
                           "servo": "MACH" if c.tap_kind == "mach" else "ALT"})
    sheet = {"nets": {"40M": {"quantity": "Mach number", "unit": "1", "scale": 40},
                      "h/800": {"quantity": "altitude", "unit": "ft", "scale": 1 / 800}},
             "blocks": blocks}
    return arrow_analog.Machine(compile_patch(build_patch([("<sweep>", sheet)]), cards=cards))


def test_every_card_reproduces_its_taps_and_is_linear_between(cg29):
    """The report's cards (cg29), every one swept over its range by a ramp on its servo."""
    m = _sweep_machine(cg29)
    rec = m.run(10.0, dt=1e-3)
    shafts = {"mach": rec.eng("40M"), "altitude": rec.eng("h/800")}
    checked = 0
    for n, c in cg29.items():
        if c.blank:
            continue
        x = shafts[c.tap_kind]
        out = rec.volts(f"c{n}")
        for tap, frac in zip(c.taps, c.fractions):
            i = int(np.argmin(np.abs(x - tap)))
            assert abs(x[i] - tap) < 1e-9 * max(1.0, tap)
            assert out[i] == pytest.approx(100 * frac, abs=1e-9), (n, tap)
        np.testing.assert_allclose(out, 100 * np.interp(x, c.taps, c.fractions), rtol=0, atol=1e-9)
        checked += 1
    assert checked == sum(not c.blank for c in cg29.values()) > 80


def test_card_2_at_mach_1_15_gives_the_report_lift_slope(cg29):
    # card 2: input -2(α-α0) V, output -20 CL: 10 deg of α at M 1.15 gives CL = 10 * 3.28 / 57.3
    m = arrow_analog.load_string("""
nets:
  40M: {quantity: Mach number, unit: "1", scale: 40}
  -2a: {quantity: alpha - alpha0, unit: deg, scale: -2}
blocks:
  - {name: M, kind: input, signal: {constant: 46}, out: m}
  - {name: MS, kind: servo, in: {m: 1}, out: 40M}
  - {name: A, kind: input, signal: {constant: -20}, out: -2a}
  - {name: C2, kind: card, card: 2, servo: MS, exc: -2a, out: c2}
  - {name: CL, kind: summer, in: {c2: {R: 1.0}}, out: -20CL}
""", cards=cg29)
    v = m.settle()
    assert -v["-20CL"] / -20 == pytest.approx(10 * 3.28 / 57.3, rel=1e-12)


def test_card_loading_option(cg29):
    # card 2 at M 1.15 (46 V on a 40 V-per-Mach shaft), a 0.1 MΩ card into a 1 MΩ load: β = 10
    m = arrow_analog.load_string("""
nets: {40M: {quantity: Mach number, unit: "1", scale: 40}}
blocks:
  - {name: S, kind: servo, in: {+ref: 0.46}, out: 40M}
  - {name: C2, kind: card, card: 2, servo: S, exc: +ref, out: c2, r_pot: 0.1, load: 1.0}
""", cards=cg29)
    a = 3.28 * 10 / 57.3
    assert m.settle()["c2"] == pytest.approx(100 * a / (1 + a * (1 - a) / 10), rel=1e-12)


# --------------------------------------------------------------------------- relay
def test_relay_switches_at_zero_without_hysteresis(swept):
    e, rel0 = swept.volts("e"), swept.volts("rel0")
    assert np.array_equal(rel0, np.where(e > 0, e, 0.0))             # a while e <= 0, b while e > 0
    assert np.any(e == 0.0) and rel0[e == 0.0] == 0.0                 # exactly 0 V: still a


def test_relay_with_hysteresis_pulls_in_above_half_band(swept):
    e, rel = swept.volts("e"), swept.volts("rel")       # starts dropped out; pulls in only above +10 V
    assert np.all(rel[e < 10 - 1e-9] == -100.0) and np.all(rel[e > 10 + 0.2] == 100.0)


def test_relay_hysteresis_drops_out_below_minus_half_band():
    m = arrow_analog.load_string("""
blocks:
  - {name: IN, kind: input, signal: {table: [[0, 0], [1, 50], [3, -50]]}, out: e}
  - {name: R, kind: relay, ctl: e, a: gnd, b: +ref, hysteresis: 40, out: rel}
""")
    rec = m.run(3.0, dt=1e-3)
    rel, t = rec.volts("rel"), rec.t
    on = t[np.argmax(rel > 0)]
    off = t[np.flatnonzero(rel > 0)[-1]]
    assert on == pytest.approx(0.4, abs=2e-3)            # e rises past +20 V
    assert off == pytest.approx(1 + 70 / 50, abs=2e-3)   # e falls past -20 V


def test_relay_bang_bang_period_and_amplitude(example):
    rec = example("bang_bang").run(4 * 12.649, dt=1e-3)
    x, t = rec.volts("x"), rec.t
    period = 4 * np.sqrt(2 * 50 / 10)
    # upward zero crossings are one period apart
    up = np.flatnonzero((x[:-1] <= 0) & (x[1:] > 0))
    crossings = t[up] - x[up] * (t[up + 1] - t[up]) / (x[up + 1] - x[up])
    # the relay switches between steps: each period is good to about 2 steps
    np.testing.assert_allclose(np.diff(crossings), period, rtol=0, atol=2e-3)
    assert np.max(x) == pytest.approx(50, abs=0.01)
    assert np.max(np.abs(rec.volts("-v"))) == pytest.approx(np.sqrt(2 * 10 * 50), abs=0.01)


# --------------------------------------------------------------------------- limiter, deadzone, diode
def test_limiter(swept):
    np.testing.assert_allclose(swept.volts("lim"), np.clip(swept.volts("e"), -20, 30), atol=1e-12)


def test_deadzone(swept):
    e = swept.volts("e")
    np.testing.assert_allclose(swept.volts("dz"), np.sign(e) * np.maximum(np.abs(e) - 10, 0), atol=1e-12)


def test_diode_forward_reverse_and_biased(swept):
    e = swept.volts("e")
    np.testing.assert_allclose(swept.volts("di"), np.maximum(e - 5, 0), atol=1e-12)
    np.testing.assert_allclose(swept.volts("dr"), np.minimum(e, 0), atol=1e-12)
    np.testing.assert_allclose(swept.volts("db"), np.minimum(e + 15, 0), atol=1e-12)


# --------------------------------------------------------------------------- resolver
def test_resolver_rotates_by_the_shaft_angle(swept):
    e = swept.volts("e")
    th = np.radians(1.5 * e)                 # the shaft follows e; 1.5 degrees per volt
    np.testing.assert_allclose(swept.volts("c"), 100 * np.cos(th), atol=1e-11)
    np.testing.assert_allclose(swept.volts("s"), 100 * np.sin(th), atol=1e-11)
    th2 = np.radians(1.8 * e)                # the default angle per volt; y = 25 V
    np.testing.assert_allclose(swept.volts("c2"), e * np.cos(th2) - 25 * np.sin(th2), atol=1e-11)
    np.testing.assert_allclose(swept.volts("s2"), e * np.sin(th2) + 25 * np.cos(th2), atol=1e-11)


# --------------------------------------------------------------------------- input
def test_input_shapes_as_time_functions():
    m = arrow_analog.load_string("""
blocks:
  - {name: K, kind: input, signal: {constant: -12.5}, out: k}
  - {name: ST, kind: input, signal: {step: {t: 0.3, v0: 5, v: -40}}, out: st}
  - {name: RA, kind: input, signal: {ramp: {t0: 0.2, t1: 0.7, v0: -10, v1: 30}}, out: ra}
  - {name: PU, kind: input, signal: {pulse: {t: 0.25, width: 0.5, v: 60}}, out: pu}
  - {name: DO, kind: input, signal: {doublet: {t: 0.1, width: 0.3, v: 8}}, out: do}
  - {name: TA, kind: input, signal: {table: [[0, 1], [0.4, 9], [0.4, -3], [0.8, 5]]}, offset: 2, out: ta}
""")
    rec = m.run(1.0, dt=1e-3)
    t = rec.t
    expect = {
        "k": np.full_like(t, -12.5),
        "st": np.where(t >= 0.3, -40.0, 5.0),
        "ra": np.interp(t, [0.2, 0.7], [-10, 30]),
        "pu": np.where((t >= 0.25) & (t < 0.75), 60.0, 0.0),
        "do": np.select([t < 0.1, t < 0.4, t < 0.7], [0.0, 8.0, -8.0], 0.0),
        "ta": 2 + np.where(t < 0.4, 1 + 20 * t, np.interp(t, [0.4, 0.8], [-3, 5])),
    }
    for net, want in expect.items():
        np.testing.assert_allclose(rec.volts(net), want, rtol=0, atol=1e-12, err_msg=net)


def test_sine_input_compiled_and_run():
    """amplitude sin(2π f t + phase) + offset, in volts, plus the block's offset."""
    m = arrow_analog.load_string("""
blocks:
  - {name: W, kind: input, signal: {sine: {amplitude: 40, freq_hz: 1.5, phase_deg: 30, offset: 5}}, offset: -2, out: w}
  - {name: D, kind: input, signal: {sine: {}}, out: d}
  - {name: I1, kind: integrator, in: {w: 1}, out: x}
""")
    rec = m.run(2.0, dt=1e-3)
    t = rec.t
    phase = 2 * np.pi * 1.5 * t + np.pi / 6
    np.testing.assert_allclose(rec.volts("w"), 40 * np.sin(phase) + 5 - 2, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rec.volts("d"), np.sin(2 * np.pi * t), rtol=0, atol=1e-12)  # 1 V, 1 Hz
    # read at the Runge-Kutta stages' times too: the integrator is -∫ w dt to RK4's accuracy
    integral = 40 / (2 * np.pi * 1.5) * (np.cos(np.pi / 6) - np.cos(phase)) + 3 * t
    np.testing.assert_allclose(rec.volts("x"), -integral, rtol=0, atol=1e-9)


def test_sine_input_in_engineering_units_on_a_scaled_net():
    m = arrow_analog.load_string("""
nets: {2de: {quantity: elevator, unit: deg, scale: 2}}
blocks:
  - {name: DE, kind: input, units: eng, signal: {sine: {amplitude: 10, freq_hz: 0.5, phase_deg: -90, offset: 3}},
     out: 2de}
""")
    rec = m.run(4.0, dt=1e-3)
    de = 10 * np.sin(2 * np.pi * 0.5 * rec.t - np.pi / 2) + 3          # degrees
    np.testing.assert_allclose(rec.eng("2de"), de, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rec.volts("2de"), 2 * de, rtol=0, atol=1e-12)
    assert rec.volts("2de")[0] == pytest.approx(2 * (3 - 10), abs=1e-12)


# --------------------------------------------------------------------------- a new kind, defined only by its Kind
# The diode function generator below is not in the package: it is a Kind
# whose opcode is the card's (so the kernel's card branch runs it) and whose
# layout hooks say where its table and input go.  Nothing else is touched.
BREAKS = [-100.0, -40.0, 0.0, 30.0, 100.0]      # V of the input
FRACTIONS = [0.8, 0.2, 0.0, 0.1, 0.9]           # of the excitation


def _table(b, ctx):
    return [float(x) for x in b.options["breaks"]], [float(f) for f in b.options["fractions"]]


def _check(b):
    br, fr = b.options.get("breaks"), b.options.get("fractions")
    if not isinstance(br, list) or not isinstance(fr, list) or len(br) != len(fr) or len(br) < 2:
        yield "breaks and fractions: lists of the same length, at least 2"


DFG = E.Kind(
    "diode_function", E.CARD, "diode function generator",
    "E_o = E_exc f(E_x),  f piecewise linear through (breaks, fractions)",
    (E.Port("exc", "net", "excitation"), E.Port("x", "net", "the input the breaks are read on")),
    (E.Port("out", "net", "output net"),),
    params=(E.Param("r_pot", 0.0, "pot resistance", 0.0), E.Param("load", 0.0, "load", 0.0)),
    options=("breaks", "fractions"),
    derived=("beta",), table=_table, check=_check,
)

PATCH = f"""
blocks:
  - {{name: X, kind: input, signal: {{ramp: {{t0: 0, t1: 4, v0: -100, v1: 100}}}}, out: x}}
  - {{name: F1, kind: diode_function, exc: +ref, x: x, breaks: {BREAKS}, fractions: {FRACTIONS}, out: fx}}
  - {{name: I1, kind: integrator, in: {{fx: 1}}, out: y}}
"""


@pytest.fixture
def dfg_kind():
    E.add_kind(DFG)
    yield DFG
    del E.KINDS[DFG.name]


def test_a_kind_defined_only_by_its_Kind_loads_runs_and_matches_the_oracle(dfg_kind):
    assert DFG.slot("beta") == E.CARD_BETA          # the card branch reads its slots where it puts them
    m = arrow_analog.load_string(PATCH)
    rec = m.run(4.0, dt=1e-3, record=["x", "fx", "y"])
    x = rec.volts("x")
    assert np.ptp(x) == pytest.approx(200.0)
    np.testing.assert_allclose(rec.volts("fx"), 100.0 * np.interp(x, BREAKS, FRACTIONS), rtol=0, atol=1e-12)
    oracle = m.run(0.2, dt=1e-3, record=["x", "fx", "y"], engine="oracle")
    short = m.run(0.2, dt=1e-3, record=["x", "fx", "y"])
    assert np.array_equal(oracle.data, short.data)
    assert "diode_function: diode function generator" in E.describe_kinds()


def test_a_new_kinds_own_check_is_the_loaders(dfg_kind):
    bad = PATCH.replace(f"fractions: {FRACTIONS}", "fractions: [1, 2]")
    with pytest.raises(arrow_analog.PatchError, match="F1: breaks and fractions"):
        arrow_analog.load_string(bad)
