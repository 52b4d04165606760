"""The lanes interpreter (``arrow_analog.lanes``): each lane is the single run, bit for bit.

Runs of one patch that differ in parameters, ICs, input signals and mode
switches are stepped together as lanes of one call; each lane's recording,
overloads and status must equal the same variant run alone on the records
interpreter, whatever its place among the lanes and however many there are,
and a lane that stops (a NaN, a loop that cannot settle, the first overload)
must stop alone, as its single run stops.
"""
from pathlib import Path

import numpy as np
import pytest

import arrow_analog
from arrow_analog.errors import LoopError, NonFiniteError, SettingError
from arrow_analog.flight.arrow import control_inputs
from arrow_analog.flight.scenario import load_scenario, set_up

from test_batch import INF, OVERFLOWING, SIGNALS, _variants
from test_codegen import EVERY_KIND, EXAMPLES, MODES, same

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def every_kind():
    return arrow_analog.load_string(EVERY_KIND)


def single(m, t_end, **run):
    """The variant run alone on the records interpreter (its error, if it ends in one)."""
    try:
        return m.run(t_end, engine="interpreter", progress=False, **run)
    except (LoopError, NonFiniteError) as e:
        return e


def same_result(lane, alone):
    if isinstance(alone, Exception):
        assert type(lane) is type(alone) and str(lane) == str(alone)
    else:
        assert lane.engine == "lanes"
        same(lane, alone)


@pytest.mark.parametrize("name", EXAMPLES)
@pytest.mark.parametrize("method", ["rk4", "heun", "euler"])
def test_every_example_as_lanes(example, name, method):
    """Each example, with its integrators' ICs spread over the lanes (a variant each), in one call."""
    m = example(name)
    integ = [b.name for b in m.patch.blocks.values() if b.kind.name == "integrator"]
    variants = [{}] + [{"set": {f"{i}.ic": float(np.clip(m.get(f"{i}.ic") * f - 3.0 * k, -100, 100))
                                for i in integ}} for k, f in enumerate((0.5, -0.8, 1.2, 0.1))]
    out = m.run_batch(variants, 4.0, dt=2e-3, method=method, engine="lanes", threads=1)
    for var, lane in zip(variants, out):
        same_result(lane, single(m, 4.0, dt=2e-3, method=method, **var))


def test_every_kind_as_lanes_in_any_place(every_kind):
    """The every-kind patch's variants (parameters, ICs, signals of other shapes and sizes, mode switches), in
    one call of seven lanes, in lanes of two, and one by one: each equal to its single run."""
    variants = _variants()
    alone = [single(every_kind, 1.0, dt=1e-3, every=3, **var) for var in variants]
    for width in (len(variants), 2, 1):
        out = every_kind.run_batch(variants, 1.0, dt=1e-3, every=3, engine="lanes", lanes=width, threads=1)
        for lane, a in zip(out, alone):
            same_result(lane, a)
    shuffled = variants[::-1]
    out = every_kind.run_batch(shuffled, 1.0, dt=1e-3, every=3, engine="lanes", threads=2)
    for lane, a in zip(out, alone[::-1]):
        same_result(lane, a)


#: a loop that settles while its relay feeds back less than x = 50 V, and cannot once it feeds back more
#: (z > 0 feeds back +b, z <= 0 feeds back -b: no z balances 50 V + r): it fails when the ramp b passes 50 V
UNSETTLING = """
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: x}
  - {name: B, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: 0, v1: 100}}, out: b}
  - {name: A1, kind: summer, in: {b: 1}, out: -b}
  - {name: R1, kind: relay, ctl: z, a: -b, b: b, out: r}
  - {name: HG1, kind: highgain, in: {x: 1, r: 1}, out: z}
  - {name: I1, kind: integrator, in: {z: 0.5}, out: y}
"""


def test_a_lane_that_stops_stops_alone():
    """Loops that cannot settle from some time on, at other times in other lanes; a halt at the first overload:
    the lanes beside them run on, and each ends as its single run ends."""
    m = arrow_analog.load_string(UNSETTLING)
    variants = [{"inputs": {"B": {"ramp": {"t0": 0, "t1": t1, "v0": 0, "v1": 100}}}} for t1 in (1.5, 3.0, 4.0, 2.5)]
    variants.insert(1, {"set": {"P1.k": 0.0}, "inputs": {"B": {"constant": 0}}})
    for halt in (False, True):
        out = m.run_batch(variants, 1.0, dt=1e-3, engine="lanes", halt_on_overload=halt, threads=1)
        alone = [single(m, 1.0, dt=1e-3, halt_on_overload=halt, **var) for var in variants]
        failed = {str(a) for a in alone if isinstance(a, LoopError)}
        halted = [a for a in alone if not isinstance(a, Exception) and a.status.startswith("halted")]
        if halt:                                # z's first overload comes before the loop fails
            assert len(halted) >= 2
        else:
            assert len(failed) >= 2 and all("did not settle" in f for f in failed)    # at other times
        assert not isinstance(alone[1], Exception) and alone[1].status == "completed"
        for lane, a in zip(out, alone):
            same_result(lane, a)


def test_a_lane_gone_nan_stops_alone():
    m = arrow_analog.load_string(OVERFLOWING)
    inf = INF
    variants = [{}, {"inputs": inf}, {"set": {"M1.k": 0.5}}, {"inputs": inf, "set": {"M1.k": 0.2}}]
    out = m.run_batch(variants, 1.0, dt=1e-2, engine="lanes")
    assert isinstance(out[1], NonFiniteError) and out[1].element == "M1"
    for lane, var in zip(out, variants):
        same_result(lane, single(m, 1.0, dt=1e-2, **var))
        if isinstance(lane, NonFiniteError):       # the recording up to the stop is the single run's too
            same(lane.recording, single(m, 1.0, dt=1e-2, **var).recording)


def test_the_arrow_as_lanes():
    """Arrow flights with their own elevator doublets and one with a damper gain changed, as lanes of one call:
    each equal to its single flight (cards, resolvers, the division loops, relays, every sheet)."""
    sc = load_scenario(ROOT / "examples" / "arrow_elevator_doublet.yaml")
    m, _trim, settings, _x0 = set_up(sc)
    block = control_inputs(m.patch)["de"][0]
    doublets = [{"doublet": {"t": 0.3 + 0.2 * k, "width": 0.4 + 0.1 * k, "v": (-1) ** k * (0.5 + 0.4 * k)}}
                for k in range(5)]
    variants = [{"set": settings, "inputs": {block: {"signal": d, "units": "eng"}}} for d in doublets]
    variants.append({"set": settings})
    out = m.run_batch(variants, 3.0, dt=sc.dt, every=sc.every, record=sc.record, engine="lanes", threads=1)
    for lane, var in zip(out, variants):
        same_result(lane, single(m, 3.0, dt=sc.dt, every=sc.every, record=sc.record, **var))
    assert len({lane.data.tobytes() for lane in out}) == len(out)


def test_auto_runs_lanes_for_enough_variants_without_the_generated_kernel(every_kind, monkeypatch):
    from arrow_analog import codegen, kernel
    from arrow_analog.machine import LANES_FROM, batch_engine
    assert [batch_engine("auto", "interpreter", n) for n in (LANES_FROM - 1, LANES_FROM)] == ["interpreter", "lanes"]
    monkeypatch.setattr(codegen, "choose", lambda k, engine: (kernel.run, "interpreter"))
    few = every_kind.run_batch([{}] * (LANES_FROM - 1), 0.1, engine="auto", threads=1)
    many = every_kind.run_batch([{}] * LANES_FROM, 0.1, engine="auto", threads=1)
    assert {r.engine for r in few} == {"interpreter"} and {r.engine for r in many} == {"lanes"}
    same(few[0], many[-1])


def test_auto_runs_lanes_over_the_generated_kernel_where_the_groups_are_wide(every_kind, monkeypatch):
    from arrow_analog import codegen, kernel
    from arrow_analog.machine import LANES_OVER_GENERATED as WIDE, batch_engine, lane_groups
    assert [lane_groups(n, 32, 2) for n in (2 * WIDE - 1, 2 * WIDE, 1000)] == [WIDE, WIDE, 32]
    assert batch_engine("auto", "generated", 2 * WIDE - 2, threads=2) == "generated"      # groups of WIDE - 1
    assert batch_engine("auto", "generated", 2 * WIDE, threads=2) == "lanes"
    assert batch_engine("auto", "generated", WIDE - 1, threads=1) == "generated"
    assert batch_engine("auto", "generated", 1000, lanes=WIDE - 1, threads=1) == "generated"   # narrow, asked
    # the choice, in a batch: the interpreter's kernel stands in for a compiled generated one
    monkeypatch.setattr(codegen, "choose", lambda k, engine: (kernel.run, "generated"))
    few = every_kind.run_batch([{}] * (WIDE - 1), 0.1, engine="auto", threads=1)
    many = every_kind.run_batch([{}] * WIDE, 0.1, engine="auto", threads=1)
    assert {r.engine for r in few} == {"generated"} and {r.engine for r in many} == {"lanes"}
    same(few[0], many[-1])


def test_where_a_lane_is_not_its_single_run_to_the_bit_auto_runs_no_lanes(every_kind, monkeypatch):
    """Where numba vectorises sin and cos with Intel's SVML (lanes.exact() is False), auto keeps to single runs
    and lanes asked for say why they may differ."""
    from arrow_analog import codegen, kernel, lanes
    monkeypatch.setattr(lanes, "exact", lambda: False)
    monkeypatch.setattr(codegen, "choose", lambda k, engine: (kernel.run, "interpreter"))
    assert {r.engine for r in every_kind.run_batch([{}] * 6, 0.1, engine="auto", threads=1)} == {"interpreter"}
    with pytest.warns(RuntimeWarning, match="SVML"):
        out = every_kind.run_batch([{}] * 2, 0.1, engine="lanes", threads=1)
    assert {r.engine for r in out} == {"lanes"}


def test_bad_lanes_refused(every_kind):
    with pytest.raises(SettingError, match="lanes must be"):
        every_kind.run_batch([{}], 0.1, lanes=0)
    with pytest.raises(SettingError, match="engine is one of"):
        every_kind.run_batch([{}], 0.1, engine="lanez")


def test_signals_are_each_lanes_own(every_kind):
    """Lanes whose signals have tables of other lengths: each lane reads its own (they lie one after another)."""
    variants = [{"inputs": s} for s in SIGNALS] + [{}]
    out = every_kind.run_batch(variants, 1.0, dt=1e-3, engine="lanes", modes=MODES, threads=1)
    for lane, var in zip(out, variants):
        same_result(lane, single(every_kind, 1.0, dt=1e-3, modes=MODES, **var))
