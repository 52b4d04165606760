"""Input signals: the shapes' checks, their corner points, and two evaluators that must agree with the kernel."""
import math

import numpy as np
import pytest

import arrow_analog
from arrow_analog.signals import SHAPES, corners, evaluate, signal_function, signal_points, signal_problem

SIGNALS = [
    {"constant": 2.5},
    {"step": {"t": 1.5, "v": 4.0, "v0": -1.0}},
    {"ramp": {"t0": 0.3, "t1": 2.2, "v1": 7.0}},
    {"pulse": {"t": 1.0, "width": 0.25, "v": -3.0}},
    {"doublet": {"t": 1.0, "width": 0.5, "v": 10.0}},
    {"sine": {"amplitude": 3.0, "freq_hz": 0.7, "phase_deg": 20.0, "offset": 1.0}},
    {"table": [[0, 1], [1, 3], [1, -2], [4, 5]]},
]


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: next(iter(s)))
def test_the_scalar_evaluator_is_the_array_evaluator_bit_for_bit(sig):
    ts = np.linspace(-1.0, 5.0, 1201)
    f = signal_function(sig, 2.0)
    assert np.array_equal(np.array([f(t) for t in ts]), evaluate(sig, ts, 2.0))


@pytest.mark.parametrize("sig", SIGNALS, ids=lambda s: next(iter(s)))
def test_the_kernel_runs_each_shape_as_the_evaluator_says(sig):
    m = arrow_analog.load_string(f"blocks: [{{name: U, kind: input, signal: {sig}, out: u}}]")
    rec = m.run(5.0, dt=1e-2, record=["u"])
    assert np.array_equal(rec.volts("u"), evaluate(sig, rec.t))


def test_a_sine_is_its_formula():
    sig = SIGNALS[5]
    t = np.linspace(0, 3, 7)
    want = 3.0 * np.sin(2 * math.pi * 0.7 * t + math.radians(20.0)) + 1.0
    np.testing.assert_allclose(evaluate(sig, t), want, rtol=0, atol=1e-14)
    assert signal_points(sig) is None and corners(sig) == []


def test_corners_are_where_the_signal_jumps_or_bends():
    assert corners({"doublet": {"t": 1, "width": 0.5, "v": 10}}) == [0.0, 1.0, 1.5, 2.0]
    assert corners({"ramp": {"t0": 1, "t1": 3, "v1": 2}}) == [0.0, 1.0, 3.0]


@pytest.mark.parametrize("sig, message", [
    ({"step": {"t": 1}}, "step needs 'v'"),
    ({"ramp": {"t0": 0, "t1": 2}}, "ramp needs 'v1'"),
    ({"pulse": {"t": 1, "v": 1}}, "pulse needs 'width'"),
    ({"doublet": {"t": 1, "width": 0, "v": 1}}, "width must be positive"),
    ({"ramp": {"t0": 2, "t1": 1, "v1": 1}}, "t1 must be after t0"),
    ({"step": {"t": 1, "v": True}}, "finite number"),
    ({"step": {"t": 1, "v": float("inf")}}, "finite number"),
    ({"stpe": {"t": 1, "v": 1}}, "did you mean 'step'"),
    ({"table": [[1, 0], [0, 1]]}, "must not decrease"),
    ({"sine": {"amplitude": 1, "period": 2}}, "sine has no 'period'"),
    ("step", "signal must be one of"),
])
def test_a_bad_signal_is_named(sig, message):
    assert message in signal_problem(sig)


def test_every_shape_is_in_the_modules_table():
    import arrow_analog.signals as signals
    rows = [line.split()[0] for line in signals.__doc__.splitlines() if line and line[0].isalpha()]
    assert set(SHAPES) <= set(rows)


@pytest.mark.parametrize("sig, at_zero", [({"step": {"t": 0, "v": 4.0, "v0": -1.0}}, 4.0),
                                          ({"pulse": {"t": 0, "width": 0.5, "v": 3.0}}, 3.0),
                                          ({"table": [[0, 1], [0, 2], [1, 2]]}, 2.0)])
def test_a_jump_at_t_0_holds_from_t_0(sig, at_zero):
    """A repeated time is a jump: the later point holds from that instant, t = 0 included."""
    m = arrow_analog.load_string(f"blocks: [{{name: U, kind: input, signal: {sig}, out: u}}]")
    assert m.settle()["u"] == at_zero
    rec = m.run(1.0, dt=0.25, record=["u"])
    assert rec.volts("u")[0] == at_zero == float(evaluate(sig, [0.0])[0])
