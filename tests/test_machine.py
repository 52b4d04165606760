"""The machine: load, run and its options (modes, set, every, record, x0), settle, errors in the patch's names."""
import numpy as np
import pytest

import arrow_analog
import arrow_analog.errors
from arrow_analog import machine


def test_modes_ic_op_hold_at_set_times(example):
    m = example("decay")
    rec = m.run(4.0, dt=1e-3, modes=[(0, "IC"), (1, "OP"), (2, "HOLD"), (3, "OP")])
    x, t = rec.volts("x"), rec.t
    assert np.all(x[t <= 1.0] == 100.0)                                # IC: held at the IC
    x2 = 100 * np.exp(-0.5)
    assert x[np.searchsorted(t, 2.0)] == pytest.approx(x2, abs=1e-9)
    assert np.all(np.abs(x[(t >= 2.0) & (t <= 3.0)] - x2) < 1e-9)     # HOLD
    assert x[-1] == pytest.approx(100 * np.exp(-1.0), abs=1e-9)        # then on again


def test_mode_switch_of_one_integrator_leaves_the_others_running():
    m = arrow_analog.load_string("""
blocks:
  - {name: I1, kind: integrator, in: {-ref: 0.1}, out: a}
  - {name: I2, kind: integrator, in: {-ref: 0.1}, out: b}
""")
    rec = m.run(2.0, dt=1e-3, modes=[(0.5, "HOLD", "I1"), (1.5, "OP", ["I1"])])
    assert rec.volts("a")[-1] == pytest.approx(10.0, abs=1e-9)         # 10 V/s for 1 s of the 2
    assert rec.volts("b")[-1] == pytest.approx(20.0, abs=1e-9)
    with pytest.raises(KeyError, match="names 'A9', which is not an integrator"):
        m.run(1.0, modes=[(0.5, "HOLD", "A9")])
    with pytest.raises(ValueError, match="mode 'STOP': choose IC, OP or HOLD"):
        m.run(1.0, modes=[(0.5, "STOP")])


def test_set_parameter_for_one_run_and_persistently(example):
    m = example("decay")
    r = m.run(1.0, set={"P1.k": 0.25})
    assert r.volts("x")[-1] == pytest.approx(100 * np.exp(-0.25), abs=1e-9)
    assert m.get("P1.k") == 0.5
    with pytest.raises(ValueError, match="outside"):
        m.run(1.0, set={"P1.k": 1.5})
    with pytest.raises(KeyError, match="no parameter"):
        m.set("P1.q", 1)


def test_set_names_a_pot_or_integrator_alone_and_stays_set():
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: a}
  - {name: I1, kind: integrator, in: {a: 0.1}, out: x, ic: 10}
  - {name: A1, kind: summer, in: {x: 1}, out: -x}
""")
    m.set("P1", 0.2)                       # a pot's k
    m.set("I1", -30)                       # an integrator's ic
    assert m.get("P1.k") == 0.2 and m.get("I1.ic") == -30.0
    rec = m.run(1.0)                       # x = -30 - 0.1 * 20 t
    assert rec.volts("x")[0] == -30.0 and rec.volts("x")[-1] == pytest.approx(-32.0, abs=1e-9)
    with pytest.raises(KeyError, match="A1: say which parameter"):
        m.set("A1", 2.0)
    with pytest.raises(KeyError, match="no block 'Q9'"):
        m.get("Q9.k")


def test_runs_are_bit_identical_run_after_run(example, stateful):
    """A run leaves nothing behind (relay memory, loop Jacobians) that changes the next."""
    m = example("bang_bang")
    a = m.run(3.0, dt=1e-4)
    b = m.run(3.0, dt=1e-4)
    assert np.array_equal(a.data, b.data)          # 30,000 steps: two chunks of the kernel
    a, b = stateful.run(), stateful.run()
    assert np.array_equal(a.data, b.data) and a.overloads == b.overloads


def test_every_nth_step_recording(example):
    m = example("oscillator")
    full = m.run(2.0, dt=1e-3)
    thin = m.run(2.0, dt=1e-3, every=100, record=["x"])
    assert thin.data.shape == (21, 1)
    assert np.array_equal(thin.volts("x"), full.volts("x")[::100])


def test_record_chooses_nets_and_their_order(example):
    rec = example("oscillator").run(0.5, record=["-y", "x"])
    assert list(rec.nets) == ["-y", "x"] and rec.data.shape == (501, 2)
    assert rec.nets["-y"] == ("y", "V", -1.0)
    assert rec.dt == 1e-3 and rec.method == "rk4" and rec.status == "completed"
    with pytest.raises(KeyError, match="cannot record 'q': no such net"):
        example("oscillator").run(0.5, record=["q"])


def test_run_from_a_given_state(example, answer):
    m = example("decay")
    rec = m.run(2.0, x0=[50.0])
    np.testing.assert_allclose(rec.volts("x"), answer("decay", "x", rec.t) / 2, rtol=0, atol=1e-9)
    assert m.last_state[0] == rec.volts("x")[-1]
    with pytest.raises(ValueError, match=r"x0 has \(2,\) states, the patch has 1"):
        m.run(1.0, x0=[1.0, 2.0])


@pytest.mark.parametrize("kwargs, error, message", [
    ({"t_end": 1.0, "dt": 0.0}, ValueError, "dt must be positive"),
    ({"t_end": 1.0, "dt": float("nan")}, ValueError, "dt must be positive"),
    ({"t_end": -1.0}, ValueError, "t_end must be >= 0"),
    ({"t_end": 1.0005}, ValueError, "not a whole number of steps"),
    ({"t_end": 1.0, "every": 0}, ValueError, "every must be a whole number >= 1"),
    ({"t_end": 1.0, "every": 2.7}, ValueError, "every must be a whole number >= 1, not 2.7"),
    ({"t_end": 1.0, "method": "rk45"}, ValueError, "unknown method 'rk45'"),
    ({"t_end": 1.0, "record": ["x", "kx", "x"]}, KeyError, "cannot record 'x' twice"),
    ({"t_end": 1.0, "engine": "gpu"}, ValueError, "engine is one of auto, generated, interpreter, oracle, numba, not 'gpu'"),
])
def test_run_refuses_bad_arguments(example, kwargs, error, message):
    with pytest.raises(arrow_analog.SettingError, match=message):       # an AnalogError, and a ValueError
        example("decay").run(**kwargs)
    with pytest.raises(error, match=message):
        example("decay").run(**kwargs)


def test_progress_is_shown_on_stderr(example, capsys):
    example("decay").run(1.0, progress=True)
    err = capsys.readouterr().err
    assert "100.0%" in err and "1000/1000 steps" in err and err.endswith("\n")
    example("decay").run(1.0)                      # a short run shows none by default
    assert capsys.readouterr().err == ""


def test_settle_reads_the_patch_in_ic_mode(example):
    v = example("oscillator").settle()
    assert v["-x"] == -80.0 and v["x"] == 80.0 and v["-y"] == 0.0


def test_settle_at_a_state_gives_the_derivatives(example):
    m = example("oscillator")
    v = m.settle("OP", x=[30.0, -40.0])            # states of I1 (-y) and I2 (-x)
    assert v["-y"] == 30.0 and v["-x"] == -40.0 and v["x"] == 40.0
    # -y' = -2x and -x' = -2(-y): 2 V/s per V through the 0.5 MΩ resistors
    np.testing.assert_allclose(m.last_derivatives, [-2 * 40.0, -2 * 30.0], rtol=0, atol=1e-12)
    m.settle(x=[30.0, -40.0])                      # in IC mode nothing moves
    assert np.all(m.last_derivatives == 0.0)
    assert m.settle(set={"I1.ic": 12.0})["-y"] == 12.0


def test_names_of_the_machine(example):
    m = example("overload")
    assert m.integrators() == ["I1"] and sorted(m.amplifiers()) == ["A1", "I1"]
    assert m.net("-3x").scale == -3 and {"x", "u", "-3x", "+ref", "-ref", "gnd"} == set(m.nets)
    with pytest.raises(KeyError, match="no net 'y' in the patch"):
        m.net("y")


# --------------------------------------------------------------------------- NaN, Ctrl-C, long recordings
NAN_PATCH = """
blocks:
  - {name: U, kind: input, signal: {step: {t: 0.5, v: 1.0e+308}}, out: u}
  - {name: M1, kind: multiplier, x: u, y: u, out: uu}
  - {name: A1, kind: summer, in: {uu: 1, u: 1}, out: s}
  - {name: P1, kind: pot, in: u, k: 0.5, out: pu}
  - {name: A2, kind: summer, in: {pu: 1.0e+308, u: -1.0e+308}, out: d}
  - {name: I1, kind: integrator, in: {+ref: 0.01}, out: x}
"""


def test_a_nan_stops_the_run_and_names_the_element_the_net_and_the_time():
    m = arrow_analog.load_string(NAN_PATCH)
    with pytest.raises(arrow_analog.errors.NonFiniteError) as e:
        m.run(1.0, dt=1e-2)
    err = e.value
    # u = 1e308 from t = 0.5: A2's pu x 1e308 + u x -1e308 is inf - inf, NaN, and M1's u u / 100 is
    # infinite (clipped, but its demand is inf); A2 settles first, so it is the one named
    assert m.program.order_names.index("A2") < m.program.order_names.index("M1")
    assert (err.element, err.net) == ("A2", "d")
    assert err.time == pytest.approx(0.5)
    assert isinstance(err, ArithmeticError) and "went NaN or infinite at t = 0.5 s" in str(err)
    rec = err.recording                                           # what came before is kept
    assert rec.t[-1] == pytest.approx(0.49) and np.all(np.isfinite(rec.data))
    assert rec.volts("x")[-1] == pytest.approx(-0.49)


def test_a_recording_larger_than_the_stream_limit_goes_through_a_file(monkeypatch, example):
    m = example("oscillator")
    whole = m.run(3.0, dt=1e-3)
    monkeypatch.setattr(machine, "STREAM_BYTES", 1000)
    monkeypatch.setattr(machine, "CHUNK_STEPS", {**machine.CHUNK_STEPS, "interpreter": 700, "generated": 700})
    streamed = m.run(3.0, dt=1e-3)
    assert isinstance(streamed.data, np.memmap)
    assert np.array_equal(streamed.t, whole.t) and np.array_equal(streamed.data, whole.data)


def test_ctrl_c_ends_the_run_cleanly_with_what_was_simulated(monkeypatch, example):
    import signal
    m = example("oscillator")
    from arrow_analog import kernel
    real, calls = kernel.run, []

    def press_ctrl_c_during_the_second_chunk(*args):
        calls.append(args[1])
        if len(calls) == 2:
            signal.raise_signal(signal.SIGINT)             # as a user would, while the kernel works
        return real(*args)
    monkeypatch.setattr(kernel, "run", press_ctrl_c_during_the_second_chunk)
    monkeypatch.setattr(machine, "CHUNK_STEPS", {**machine.CHUNK_STEPS, "interpreter": 1000, "generated": 1000})
    with pytest.raises(machine.RunInterrupted) as e:
        m.run(10.0, dt=1e-3)
    rec = e.value.recording
    assert rec.interrupted and rec.status == "interrupted at t = 2 s"
    assert len(rec.t) == 2001 and rec.t[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(rec.volts("x"), 80 * np.cos(2 * rec.t), atol=1e-6)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler         # put back


def test_at_limits_reads_the_last_settle(example):
    from arrow_analog.errors import SettingError
    m = machine.Machine(example("overload").program)
    with pytest.raises(SettingError, match="settle the machine first"):
        m.at_limits()
    m.settle("IC")                                   # x = 0: nothing near the machine unit
    assert m.at_limits() == []
    m.settle("IC", x=[50.0])                         # A1 asks -3 x = -150 V
    assert m.at_limits() == [("A1", -150.0)]
