"""Batch runs and a run's own input signals: each lane is the single run, bit for bit.

``Machine.run_batch`` runs variants (parameters, ICs, input signals, mode
switches) on threads; each must equal the same variant run alone through
``Machine.run``.  ``Machine.run(inputs=...)`` puts other signals on input
blocks for one run; it must equal the patch compiled with those signals, and
compile no kernel.
"""
import numpy as np
import pytest

import arrow_analog
from arrow_analog import codegen, kernel
from arrow_analog.errors import NonFiniteError, PatchError, SettingError
from arrow_analog.netlist import loads
from arrow_analog.program import compile_patch
from arrow_analog.machine import Machine

from test_codegen import EVERY_KIND, MODES, same

#: signals on the every-kind patch's inputs, of other shapes and sizes than the patch's
SIGNALS = [
    {"TAB": {"table": [[0, 10], [0.25, -70], [0.5, 20]]}},
    {"TAB": {"doublet": {"t": 0.1, "width": 0.2, "v": 40}}, "GATE": {"sine": {"amplitude": 1, "freq_hz": 3}}},
    {"SIN": {"step": {"t": 0.0, "v": 30}}, "DEN": {"constant": 55}},
    {"DEN": {"signal": {"ramp": {"t0": 0.1, "t1": 0.4, "v0": 80, "v1": 20}}, "units": "volts"}},
]


@pytest.fixture(scope="module")
def every_kind():
    return arrow_analog.load_string(EVERY_KIND)


def compiled_with(inputs) -> Machine:
    """The every-kind patch compiled with the signals in (the way a scenario's inputs are put on)."""
    overlay = {b: (s if "signal" in s else {"signal": s}) for b, s in inputs.items()}
    return Machine(compile_patch(loads(EVERY_KIND), inputs=overlay))


@pytest.mark.parametrize("engine", ["interpreter", "generated"])
def test_run_inputs_equal_the_patch_compiled_with_them(every_kind, engine):
    every_kind.run(0.05, engine=engine)
    compiled, loops = codegen.compilations, len(kernel.run.signatures)
    for inputs in SIGNALS:
        a = every_kind.run(1.0, dt=1e-3, engine=engine, inputs=inputs, modes=MODES)
        b = compiled_with(inputs).run(1.0, dt=1e-3, engine="interpreter", modes=MODES)
        assert a.engine == engine
        same(a, b)
    assert (codegen.compilations, len(kernel.run.signatures)) == (compiled, loops)
    # the machine's own signals are untouched
    same(every_kind.run(1.0, dt=1e-3, engine=engine), every_kind.run(1.0, dt=1e-3, engine="interpreter"))


def test_run_inputs_refused_with_the_reason(every_kind):
    with pytest.raises(PatchError, match="I1.*not an input"):
        every_kind.run(0.1, inputs={"I1": {"constant": 1}})
    with pytest.raises(PatchError, match="TAB"):
        every_kind.run(0.1, inputs={"TAB": {"wobble": 3}})


def _variants():
    return [
        {},
        {"set": {"PD.k": 0.6, "R1.hysteresis": 4.0, "SV2.wn": 5.0}},
        {"set": {"I2.ic": -40.0}, "inputs": SIGNALS[0]},
        {"x0": [0.0, 10.0, 0.0, 5.0, 0.0, 0.0, -20.0, 0.0, 0.0]},
        {"inputs": SIGNALS[1], "modes": MODES},
        {"inputs": SIGNALS[2], "set": {"ME.k": 1.7, "L.hi": 10.0}},
        {"inputs": SIGNALS[3]},
    ]


@pytest.mark.parametrize("engine", ["lanes", "interpreter", "generated"])
def test_batch_lanes_equal_single_runs(every_kind, engine):
    variants = _variants()
    assert len(variants[3]["x0"]) == every_kind.program.n_states
    lanes = every_kind.run_batch(variants, 1.0, dt=1e-3, every=3, engine=engine, threads=2)
    assert len(lanes) == len(variants)
    for var, lane in zip(variants, lanes):
        single = every_kind.run(1.0, dt=1e-3, every=3, engine="interpreter", **var)
        assert lane.engine == engine
        same(lane, single)
    assert len({lane.data.tobytes() for lane in lanes}) == len(lanes)       # the variants differ


def test_batch_peaks_and_halts(every_kind):
    variants = _variants()
    nets = ["x", "big", "y4", "z1"]
    peaks = every_kind.run_batch(variants, 1.0, record=nets, reduce="peaks", threads=2)
    halted = every_kind.run_batch(variants, 1.0, record=nets, halt_on_overload=True, threads=1)
    for var, p, h in zip(variants, peaks, halted):
        single = every_kind.run(1.0, record=nets, engine="interpreter", **var)
        assert p == {n: float(np.max(np.abs(single.volts(n)))) for n in nets}
        same(h, every_kind.run(1.0, record=nets, engine="interpreter", halt_on_overload=True, **var))


#: a product that goes infinite when its input jumps to 1e308 V (signal INF)
OVERFLOWING = """
blocks:
  - {name: BIG, kind: input, signal: {constant: 10}, out: big}
  - {name: M1, kind: multiplier, x: big, y: big, out: m}
  - {name: I1, kind: integrator, in: {m: 1}, out: x}
"""
INF = {"BIG": {"table": [[0, 10], [0.3, 10], [0.3, 1e308], [1, 1e308]]}}


def test_a_failing_lane_keeps_its_error_and_the_others_run():
    m = arrow_analog.load_string(OVERFLOWING)
    inf = INF
    out = m.run_batch([{}, {"inputs": inf}, {"set": {"M1.k": 0.5}}], 1.0, dt=1e-2)
    assert isinstance(out[1], NonFiniteError) and out[1].element == "M1"
    with pytest.raises(NonFiniteError) as e:
        m.run(1.0, dt=1e-2, inputs=inf)
    assert str(e.value) == str(out[1])
    same(out[0], m.run(1.0, dt=1e-2))
    same(out[2], m.run(1.0, dt=1e-2, set={"M1.k": 0.5}))


@pytest.mark.parametrize("variants, message", [
    ([{}, {"sett": {}}], "variant 1: 'sett' is not one of set, x0, inputs, modes"),
    ([{"set": {"PD.k": 2.0}}], r"variant 0: PD.k = 2 is outside \[0, 1\]"),
    ([{}, {}, {"x0": [1.0]}], "variant 2: x0 has"),
    ([{}, 3], "variant 1: a mapping"),
])
def test_bad_variants_refused_naming_the_variant(every_kind, variants, message):
    with pytest.raises(SettingError, match=message):
        every_kind.run_batch(variants, 0.1)


def test_bad_batch_options_refused(every_kind):
    with pytest.raises(SettingError, match="threads"):
        every_kind.run_batch([{}], 0.1, threads=0)
    with pytest.raises(SettingError, match="reduce"):
        every_kind.run_batch([{}], 0.1, reduce="max")


@pytest.mark.parametrize("engine, driver", [("interpreter", "_drive"), ("lanes", "_drive_lanes")])
def test_ctrl_c_drops_the_lanes_not_started(every_kind, monkeypatch, engine, driver):
    """A KeyboardInterrupt while the batch runs: it is raised, and the lanes not yet started never run."""
    real, started = getattr(Machine, driver), []

    def drive(self, plan, *args):
        started.append(plan)
        if len(started) == 2:
            raise KeyboardInterrupt
        return real(self, plan, *args)
    monkeypatch.setattr(Machine, driver, drive)
    with pytest.raises(KeyboardInterrupt):
        every_kind.run_batch([{}] * 20, 5.0, record=["x"], threads=2, engine=engine, lanes=2)
    assert len(started) < (20 if engine == "interpreter" else 10)


#: two cards of the report's set, on a Mach servo swept by a ramp: what a card set changes
CARDS = """
nets:
  40M: {quantity: Mach number, unit: "1", scale: 40}
blocks:
  - {name: RAMP, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: 0, v1: 100}}, out: cmd}
  - {name: SV1, kind: servo, in: {cmd: 1}, out: 40M}
  - {name: C1, kind: card, card: 1, servo: SV1, exc: +ref, out: f1}
  - {name: C2, kind: card, card: 2, servo: SV1, exc: +ref, out: f2}
  - {name: I1, kind: integrator, in: {f1: 1, f2: 0.5}, out: x}
"""


def test_batch_lanes_on_other_card_sets_equal_the_patch_compiled_with_them():
    import dataclasses
    from arrow_analog.cards import load_cards
    cg29 = load_cards("cg29")
    n1, n2 = [n for n in sorted(cg29) if not cg29[n].blank and cg29[n].tap_kind == "mach"][:2]
    text = CARDS.replace("card: 1,", f"card: {n1},").replace("card: 2,", f"card: {n2},")
    other = dict(cg29)
    other[n1] = dataclasses.replace(cg29[n1], fractions=tuple(-f for f in cg29[n1].fractions))
    m = Machine(compile_patch(loads(text), cg29))
    variants = [{}, {"cards": other}, {"cards": "cg29", "set": {"I1.ic": 20.0}}, {"cards": other, "x0": [5.0]}]
    lanes = m.run_batch(variants, 1.0, dt=1e-3, engine="interpreter", threads=2)
    for var, lane in zip(variants, lanes):
        cards = var.get("cards", cg29)
        single = Machine(compile_patch(loads(text), load_cards(cards) if isinstance(cards, str) else cards))
        same(lane, single.run(1.0, dt=1e-3, engine="interpreter", set=var.get("set"), x0=var.get("x0")))
    assert not np.array_equal(lanes[0].volts("f1"), lanes[1].volts("f1"))       # the other set really differs
    with pytest.raises(arrow_analog.AnalogError, match="variant 1"):
        m.run_batch([{}, {"cards": "no-such-set"}], 0.1)
