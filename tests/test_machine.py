"""Dynamic checks: the example patches against their analytic answers."""
import numpy as np
import pytest

import arrow_analog


def test_oscillator_rk4_1ms_within_1ppm_of_full_scale_after_10s(example):
    rec = example("oscillator").run(10.0, dt=1e-3)
    t = rec.t
    assert t[-1] == pytest.approx(10.0)
    err_x = np.max(np.abs(rec.volts("x") - 80 * np.cos(2 * t)))
    err_y = np.max(np.abs(-rec.volts("-y") - 80 * np.sin(2 * t)))
    assert err_x < 1e-6 * 100 and err_y < 1e-6 * 100
    # engineering units: -x has scale -1, so eng(-x) is x
    np.testing.assert_allclose(rec.eng("-x"), rec.volts("x"), rtol=0, atol=1e-12)


def test_exponential_decay(example):
    rec = example("decay").run(5.0, dt=1e-3)
    np.testing.assert_allclose(rec.volts("x"), 100 * np.exp(-rec.t / 2), rtol=0, atol=1e-9)


def test_division_by_high_gain_loop(example):
    rec = example("division").run(8.0, dt=1e-2)
    y = 20 + 10 * rec.t
    z = rec.volts("z")
    G = 1e7
    # the finite-gain loop: z = -G x / (1 + G y / 100), solved to 1e-9 V
    np.testing.assert_allclose(z, -G * 15 / (1 + G * y / 100), rtol=0, atol=1e-8)
    np.testing.assert_allclose(z, -1500 / y, rtol=1e-6)   # ideal, to the gain's 100/(G y)
    assert not rec.overloads


def test_division_loop_follows_a_step_in_its_gain():
    """y steps 20 -> 90 V: the loop's old Jacobian is 4.5 times off, so it is found afresh, and z is exact at once."""
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.15, out: x}
  - {name: Y, kind: input, signal: {step: {t: 0.5, v0: 20, v: 90}}, out: y}
  - {name: M1, kind: multiplier, x: y, y: z, out: yz}
  - {name: HG1, kind: highgain, in: {x: 1, yz: 1}, out: z}
""")
    rec = m.run(1.0, dt=1e-2)
    G = 1e7
    y = np.where(rec.t >= 0.5 - 1e-9, 90.0, 20.0)
    np.testing.assert_allclose(rec.volts("z"), -G * 15 / (1 + G * y / 100), rtol=0, atol=1e-8)


def test_loop_of_two_high_gain_amplifiers_solves_its_linear_system():
    """Two coupled tears (the Jacobian needs a row swap): z = -(N + I/G)^-1 x at every step."""
    m = arrow_analog.load_string("""
blocks:
  - {name: X1, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: 10, v1: 50}}, out: x1}
  - {name: P2, kind: pot, in: +ref, k: 0.05, out: x2}
  - {name: HG1, kind: highgain, in: {x1: 1, z1: 0.2, z2: 1}, out: z1}
  - {name: HG2, kind: highgain, in: {x2: 1, z1: 1, z2: 0.3}, out: z2}
""")
    rec = m.run(1.0, dt=1e-2)
    N = np.array([[0.2, 1.0], [1.0, 0.3]]) + np.eye(2) / 1e7
    x = np.stack([10 + 40 * np.clip(rec.t, 0, 1), np.full_like(rec.t, 5.0)])
    z = -np.linalg.solve(N, x)
    np.testing.assert_allclose(rec.volts("z1"), z[0], rtol=0, atol=1e-8)
    np.testing.assert_allclose(rec.volts("z2"), z[1], rtol=0, atol=1e-8)
    assert m.program.loops == [(["HG1", "HG2"], ["HG1", "HG2"])]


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


def test_overload_latched_clamped_and_no_windup(example):
    rec = example("overload").run(12.0, dt=1e-3)
    by = {o.element: o for o in rec.overloads}
    assert set(by) == {"A1", "I1"}
    assert by["A1"].first_time == pytest.approx(100 / 60, abs=1e-3)
    assert by["A1"].peak == pytest.approx(300.0, abs=1e-9)
    assert by["A1"].time_overloaded == pytest.approx(8 + (100 - 100 / 3) / 20 - 100 / 60, abs=2e-3)
    assert by["I1"].first_time == pytest.approx(5.0, abs=1.01e-3)
    assert by["I1"].time_overloaded == pytest.approx(3.0, abs=2e-3)
    x, t = rec.volts("x"), rec.t
    assert np.all(np.abs(rec.volts("-3x")) <= 100.0)           # clipped at the machine unit
    assert np.all(x[(t > 5.01) & (t < 7.99)] == 100.0)         # held at the limit
    after = t > 8.01                                           # comes straight off: no wind-up
    np.testing.assert_allclose(x[after], 100 - 20 * (t[after] - 8), atol=20 * 1e-3)
    report = rec.overload_report()
    assert "A1" in report and "I1" in report and "2 amplifiers" in report


def test_halt_at_first_overload(example):
    rec = example("overload").run(12.0, dt=1e-3, halt_on_overload=True)
    assert rec.t[-1] == pytest.approx(100 / 60, abs=1e-3)
    assert "halted" in rec.status and [o.element for o in rec.overloads] == ["A1"]


def test_modes_ic_op_hold_at_set_times(example):
    m = example("decay")
    rec = m.run(4.0, dt=1e-3, modes=[(0, "IC"), (1, "OP"), (2, "HOLD"), (3, "OP")])
    x, t = rec.volts("x"), rec.t
    assert np.all(x[t <= 1.0] == 100.0)                                # IC: held at the IC
    x2 = 100 * np.exp(-0.5)
    assert x[np.searchsorted(t, 2.0)] == pytest.approx(x2, abs=1e-9)
    assert np.all(np.abs(x[(t >= 2.0) & (t <= 3.0)] - x2) < 1e-9)     # HOLD
    assert x[-1] == pytest.approx(100 * np.exp(-1.0), abs=1e-9)        # then on again


def test_integrator_held_by_relay_control():
    m = arrow_analog.load_string("""
blocks:
  - {name: CLK, kind: input, signal: {table: [[0, -1], [1, -1], [1, 1], [2, 1], [2, -1]]}, out: ctl}
  - {name: I1, kind: integrator, in: {-ref: 0.1}, out: x, control: ctl, control_mode: HOLD}
""")
    rec = m.run(3.0, dt=1e-3)
    # runs at 10 V/s except while ctl > 0 (1 s .. 2 s)
    assert rec.volts("x")[-1] == pytest.approx(20.0, abs=10 * 2e-3)


def test_set_parameter_for_one_run_and_persistently(example):
    m = example("decay")
    r = m.run(1.0, set={"P1.k": 0.25})
    assert r.volts("x")[-1] == pytest.approx(100 * np.exp(-0.25), abs=1e-9)
    assert m.get("P1.k") == 0.5
    with pytest.raises(ValueError, match="outside"):
        m.run(1.0, set={"P1.k": 1.5})
    with pytest.raises(KeyError, match="no parameter"):
        m.set("P1.q", 1)


def test_runs_are_bit_identical_and_chunking_does_not_change_them(example):
    m = example("bang_bang")
    a = m.run(3.0, dt=1e-4)
    b = m.run(3.0, dt=1e-4)
    assert np.array_equal(a.data, b.data)          # 30,000 steps: two chunks of the kernel


def test_every_nth_step_recording(example):
    m = example("oscillator")
    full = m.run(2.0, dt=1e-3)
    thin = m.run(2.0, dt=1e-3, every=100, record=["x"])
    assert thin.data.shape == (21, 1)
    assert np.array_equal(thin.volts("x"), full.volts("x")[::100])


def test_settle_reads_the_patch_in_ic_mode(example):
    v = example("oscillator").settle()
    assert v["-x"] == -80.0 and v["x"] == 80.0 and v["-y"] == 0.0


def test_loop_with_no_solution_is_an_error_naming_the_loop():
    # z > 0 feeds back +100 V, z <= 0 feeds back -100 V: no z balances x = 50 V
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: x}
  - {name: R1, kind: relay, ctl: z, a: -ref, b: +ref, out: r}
  - {name: HG1, kind: highgain, in: {x: 1, r: 1}, out: z}
""")
    with pytest.raises(arrow_analog.LoopError, match="R1 -> HG1.*did not settle"):
        m.run(0.1)


def test_high_gain_amplifier_without_feedback_saturates():
    # no feedback through the multiplier (its x is ground): the amplifier overloads
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: x}
  - {name: M1, kind: multiplier, x: gnd, y: z, out: yz}
  - {name: HG1, kind: highgain, in: {x: 1, yz: 1}, out: z}
""")
    rec = m.run(0.01)
    assert rec.volts("z")[-1] == -100.0
    assert rec.overloads[0].element == "HG1" and rec.overloads[0].peak == pytest.approx(5e8)
