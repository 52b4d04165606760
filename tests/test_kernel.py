"""The kernel: its pure-Python twin, its order of accuracy, the machine unit."""
import numpy as np
import pytest

import arrow_analog
from arrow_analog.kernel import _interp

EXAMPLES = ["oscillator", "decay", "division", "card_sweep", "bang_bang", "overload"]


@pytest.mark.parametrize("name", EXAMPLES)
@pytest.mark.parametrize("method", ["rk4", "euler"])
def test_numba_kernel_equals_python_oracle_bit_for_bit(example, name, method):
    m = example(name)
    a = m.run(1.0, dt=5e-3, method=method)
    b = m.run(1.0, dt=5e-3, method=method, engine="oracle")
    assert np.array_equal(a.t, b.t)
    assert np.array_equal(a.data, b.data)
    assert [(o.element, o.first_time, o.peak) for o in a.overloads] == \
           [(o.element, o.first_time, o.peak) for o in b.overloads]


def _oscillator_error(example, dt, method):
    rec = example("oscillator").run(2.0, dt=dt, method=method, record=["x"])
    return abs(rec.volts("x")[-1] - 80 * np.cos(4.0))


@pytest.mark.parametrize("method,order,dts", [
    ("rk4", 4, [0.1, 0.05, 0.025, 0.0125]),
    ("heun", 2, [0.02, 0.01, 0.005, 0.0025]),
    ("euler", 1, [0.004, 0.002, 0.001, 0.0005]),
])
def test_convergence_order_over_step_sizes(example, method, order, dts):
    errs = [_oscillator_error(example, dt, method) for dt in dts]
    slopes = np.diff(np.log(errs)) / np.diff(np.log(dts))
    assert np.all(np.abs(slopes - order) < 0.15), slopes


def test_interp_exact_at_taps_clamped_outside():
    tx = np.array([0.0, 0.3, 0.7, 1.0])
    ty = np.array([0.1, -0.37, 0.9, 0.11])
    s, n = np.uint32(0), np.uint32(4)     # a table's start and length, as the patch program holds them
    for x, y in zip(tx, ty):
        assert _interp(tx, ty, s, n, x) == y
    assert _interp(tx, ty, s, n, -5.0) == 0.1 and _interp(tx, ty, s, n, 5.0) == 0.11
    u = np.linspace(-0.2, 1.2, 57)
    np.testing.assert_allclose([_interp(tx, ty, s, n, x) for x in u], np.interp(u, tx, ty), atol=1e-15)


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


def test_nonlinear_elements():
    m = arrow_analog.load_string("""
blocks:
  - {name: IN, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: -60, v1: 60}}, out: e}
  - {name: L, kind: limiter, in: e, lo: -20, hi: 30, out: lim}
  - {name: D, kind: deadzone, in: e, d: 10, out: dz}
  - {name: DI, kind: diode, in: e, bias: 5, out: di}
  - {name: DR, kind: diode, in: e, forward: 0, out: dr}
  - {name: R, kind: relay, ctl: e, a: -ref, b: +ref, hysteresis: 20, out: rel}
  - {name: S, kind: servo, in: {e: 1}, out: th}
  - {name: RS, kind: resolver, servo: S, x: +ref, cos: c, sin: s, deg_per_volt: 1.5}
""")
    rec = m.run(1.0, dt=1e-3)
    e = rec.volts("e")
    np.testing.assert_allclose(rec.volts("lim"), np.clip(e, -20, 30), atol=1e-12)
    np.testing.assert_allclose(rec.volts("dz"), np.sign(e) * np.maximum(np.abs(e) - 10, 0), atol=1e-12)
    np.testing.assert_allclose(rec.volts("di"), np.maximum(e - 5, 0), atol=1e-12)
    np.testing.assert_allclose(rec.volts("dr"), np.minimum(e, 0), atol=1e-12)
    th = np.radians(1.5 * e)
    np.testing.assert_allclose(rec.volts("c"), 100 * np.cos(th), atol=1e-11)
    np.testing.assert_allclose(rec.volts("s"), 100 * np.sin(th), atol=1e-11)
    rel = rec.volts("rel")       # starts dropped out; pulls in only above +10 V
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


def test_pot_loading_law_from_the_patch():
    # pot 0.1 MΩ into a 1 MΩ input resistor: β = 10
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, r_pot: 0.1, out: a}
  - {name: A1, kind: summer, in: {a: {R: 1.0}}, out: s}
""")
    assert m.settle()["a"] == pytest.approx(100 * 0.5 / (1 + 0.25 / 10), rel=1e-14)


def test_stages_evaluating_only_the_derivative_cone_change_nothing():
    """Between commits only the blocks the states depend on are evaluated: bit-identical to all of them."""
    import dataclasses

    from arrow_analog.bench import synthetic_machine
    from arrow_analog.machine import Machine
    m = synthetic_machine()
    a = m.program.arrays
    words = lambda run: int(run[1] - run[0])  # noqa: E731  (the records' length in code)
    assert 0 < words(a.stage_run) < 0.7 * words(a.commit_run)
    whole = Machine(dataclasses.replace(m.program, arrays=a._replace(stage_run=a.commit_run)))
    r1, r2 = m.run(2.0, dt=1e-3), whole.run(2.0, dt=1e-3)
    assert np.array_equal(r1.data, r2.data)
    assert np.array_equal(m.last_state, whole.last_state)
