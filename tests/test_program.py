"""The compiled layout: the patch program's records, parameter slots, states, nets."""
from types import SimpleNamespace

import numpy as np
import pytest

import arrow_analog
from arrow_analog import elements as E
from arrow_analog.elements import loaded_fraction
from arrow_analog.netlist import PatchError, loads
from arrow_analog.program import HDR, LOOP_CLOSE, LOOP_OPEN, NONE, compile_patch

PATCH = """
blocks:
  - {name: I1, kind: integrator, in: {s: 0.5}, out: x, ic: 7}
  - {name: A1, kind: summer, in: {x: 2, +ref: {R: 4}}, out: s}
  - {name: P1, kind: pot, in: x, k: 0.3, out: kx}
  - {name: SV, kind: servo, in: {kx: 1}, out: sh}
  - {name: C1, kind: card, servo: SV, exc: +ref, out: f, taps: [-100, 100], values: [-1, 1]}
  - {name: RS, kind: resolver, servo: SV, x: f, cos: u, sin: w}
  - {name: M1, kind: multiplier, x: yv, y: z, out: yz}
  - {name: Y, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: 20, v1: 50}}, out: yv}
  - {name: HG1, kind: highgain, in: {kx: 1, yz: 1}, out: z}
  - {name: A9, kind: summer, in: {u: 1}, out: shown}
  - {name: S2, kind: servo, in: {z: 1}, out: sh2, wn: 5}
"""


@pytest.fixture(scope="module")
def prog():
    return compile_patch(loads(PATCH, "p.yaml"))


def records(prog, run):
    """The patch program's records in ``code[run[0]:run[1]]``: (op, out, p0, block, aux, aux2, nets)."""
    code = [int(c) for c in prog.arrays.code]
    pc, out = int(run[0]), []
    while pc < int(run[1]):
        n = code[pc] >> 8
        out.append((code[pc] & 255, *code[pc + 1:pc + HDR], code[pc + HDR:pc + HDR + n]))
        pc += HDR + n
    return out


def _names(prog, recs):
    return [prog.block_names[r[3]] if r[0] not in (LOOP_OPEN, LOOP_CLOSE) else r[0] for r in recs]


def test_the_commit_runs_a_record_per_algebraic_block_in_settling_order(prog):
    recs = records(prog, prog.arrays.commit_run)
    assert prog.order_names == ["A1", "P1", "SV", "C1", "RS", "A9", "Y", ("loop", ["M1", "HG1"], ["HG1"])]
    # the stateful blocks (I1, S2) are set from their state: they have no record
    assert _names(prog, recs) == ["A1", "P1", "SV", "C1", "RS", "A9", "Y", LOOP_OPEN, "M1", "HG1", LOOP_CLOSE]
    net, a = prog.net_index, prog.arrays
    by = {prog.block_names[r[3]]: r for r in recs if r[0] < LOOP_OPEN}
    for name, (op, out, p0, block, aux, aux2, nets) in by.items():
        b = prog.patch.blocks[name]
        assert op == b.kind.opcode and p0 == a.p0[block] and block == prog.block_index[name]
        assert out == net[b.outs[b.kind.outputs[0].name]]
    assert by["A1"][-1] == [net["x"], net["+ref"]]
    assert by["C1"][-1] == [net["+ref"], net["sh"]]                 # exc, then the shaft
    assert by["RS"][-1] == [net["f"], net["gnd"], net["sh"]]        # x, y (ground when absent), shaft
    assert by["RS"][4] == net["w"]                                  # the second output in aux
    assert by["M1"][-1] == [net["yv"], net["z"]]
    # the summing gains, in record order (A1, SV, A9, HG1): N = R_f / R for {R: 4}
    assert list(a.gain[a.commit_run[2]:a.stage_run[2]]) == [2.0, 0.25, 1.0, 1.0, 1.0, 1.0]
    # tables: the card's taps in shaft volts, the input's points
    s, n = by["C1"][4], by["C1"][5]
    assert list(a.tab_x[s:s + n]) == [-100.0, 100.0] and list(a.tab_y[s:s + n]) == [-1.0, 1.0]
    s, n = by["Y"][4], by["Y"][5]
    assert list(a.tab_x[s:s + n]) == [0.0, 0.0, 1.0] and list(a.tab_y[s:s + n]) == [20.0, 20.0, 50.0]
    loop = [r for r in recs if r[0] in (LOOP_OPEN, LOOP_CLOSE)]
    assert [r[4] for r in loop] == [0, 0] and prog.loops == [(["M1", "HG1"], ["HG1"])]
    assert list(a.loop_tear[a.lt0[0]:a.lt0[1]]) == [prog.block_index["HG1"]]


def test_the_stages_run_only_the_derivative_cone(prog):
    # I1 reads A1; S2 reads the loop, which reads P1 and Y; SV, C1, RS, A9 feed no state
    recs = records(prog, prog.arrays.stage_run)
    assert _names(prog, recs) == ["A1", "P1", "Y", LOOP_OPEN, "M1", "HG1", LOOP_CLOSE]
    assert prog.arrays.stage_run[0] == prog.arrays.commit_run[1]     # the stage records follow the commit's
    assert list(prog.arrays.gain[prog.arrays.stage_run[2]:]) == [2.0, 0.25, 1.0, 1.0]


def test_nets_builtins_first_then_by_name(prog):
    assert prog.net_names == ["+ref", "-ref", "gnd", "f", "kx", "s", "sh", "sh2", "shown", "u", "w", "x",
                              "yv", "yz", "z"]
    assert all(prog.net_names[i] == n for n, i in prog.net_index.items())
    shown = prog.patch.nets["shown"]                  # driven but not declared: 1 V per V
    assert (shown.scale, shown.unit, shown.declared) == (1.0, "V", False)


def test_states_of_integrators_and_second_order_servos(prog):
    a = prog.arrays
    assert prog.n_states == 3 and prog.state_of == {"I1": 0, "S2": 1}    # S2: position and rate
    assert list(prog.x0) == [7.0, 0.0, 0.0]
    assert a.st[prog.block_index["SV"]] == NONE                          # an ideal servo holds none
    assert [prog.block_names[i] for i in a.integ] == ["I1"]
    assert [prog.block_names[i] for i in a.servos] == ["S2"]
    par = a.par.copy()
    prog.set_param(par, "I1", "ic", -3.0)
    assert list(prog.initial_state(par)) == [-3.0, 0.0, 0.0] and list(prog.x0) == [7.0, 0.0, 0.0]


def test_amplifiers_servos_and_cards_are_watched_for_overload(prog):
    a = prog.arrays
    watched = [prog.block_names[i] for i in a.watch]
    assert watched == [n for n in prog.block_names if n in {"I1", "A1", "M1", "HG1", "A9", "SV", "S2", "C1"}]
    kinds = dict(zip(watched, a.watch_kind))
    assert kinds["I1"] == E.WATCH_INTEGRATOR and kinds["C1"] == E.WATCH_TAPS
    assert {kinds[n] for n in ("A1", "M1", "HG1", "A9", "SV", "S2")} == {E.OVERLOADS["demand"]}


def test_param_slot_of_each_parameter(prog):
    a = prog.arrays
    p0 = int(a.p0[prog.block_index["P1"]])
    assert [prog.param_slot("P1", p) for p in ("k", "r_pot", "load")] == [p0, p0 + 1, p0 + 2]
    assert a.par[prog.param_slot("P1", "k")] == 0.3 and a.par[p0 + 3] == 0.3   # then its loaded fraction
    assert a.par[prog.param_slot("I1", "ic")] == 7.0 and a.par[prog.param_slot("I1", "c")] == 1.0
    assert a.par[prog.param_slot("S2", "wn")] == 5.0 and a.par[prog.param_slot("S2", "zeta")] == 0.7
    assert a.par[prog.param_slot("HG1", "gain")] == 1e7
    with pytest.raises(KeyError, match="no block 'P9'"):
        prog.param_slot("P9", "k")
    with pytest.raises(KeyError, match=r"P1 \(pot\) has no parameter 'gain' \(it has: k, r_pot, load\)"):
        prog.param_slot("P1", "gain")
    with pytest.raises(KeyError, match=r"RS \(resolver\) has no parameter 'k' \(it has: deg_per_volt\)"):
        prog.param_slot("RS", "k")


def test_set_param_checks_the_range_and_fills_the_derived_slots(prog):
    par = prog.arrays.par.copy()
    with pytest.raises(ValueError, match=r"P1.k = 1.5 is outside \[0, 1\]"):
        prog.set_param(par, "P1", "k", 1.5)
    with pytest.raises(ValueError, match=r"S2.wn = -1 is outside \[0, inf\]"):
        prog.set_param(par, "S2", "wn", -1.0)
    assert np.array_equal(par, prog.arrays.par)                  # nothing changed
    p0 = prog.param_slot("P1", "k")
    prog.set_param(par, "P1", "k", 0.6)
    assert par[p0] == 0.6 and par[p0 + 3] == 0.6                  # ideal: the fraction is the setting
    prog.set_param(par, "P1", "r_pot", 0.1)                       # it feeds HG1 through 1 MΩ: β = 10
    assert par[p0 + 3] == loaded_fraction(0.6, 10.0) == 0.6 / (1 + 0.6 * 0.4 / 10)
    assert prog.arrays.par[p0] == 0.3                             # the program's own vector is untouched


def test_a_blank_card_or_missing_number_is_a_patch_error(cg29):
    # cards=None: the patch's card set (cg29 by default) is loaded
    for n, why, cards in ((11, "blank", None), (200, "not in the card set", cg29)):
        with pytest.raises(arrow_analog.PatchError, match=why):
            arrow_analog.load_string(f"""
blocks:
  - {{name: S, kind: servo, in: {{+ref: 0.4}}, out: 40M}}
  - {{name: C, kind: card, card: {n}, servo: S, exc: +ref, out: f}}
""", cards=cards)


def test_card_problems_are_collected_with_their_lines():
    card = SimpleNamespace(blank=False, taps=[0.0, 1.0], fractions=[0.5, 1.2])   # beyond ±1
    with pytest.raises(PatchError) as e:
        compile_patch(loads("""
blocks:
  - {name: S, kind: servo, in: {+ref: 0.4}, out: sh}
  - {name: C1, kind: card, card: 1, servo: S, exc: +ref, out: f}
  - {name: C2, kind: card, card: 2, servo: S, exc: +ref, out: g}
""", "p.yaml"), cards={1: card})
    assert [str(p) for p in e.value.problems] == ["p.yaml:4: C1: a tap fraction lies outside ±1",
                                                  "p.yaml:5: C2: card 2 is not in the card set"]


def test_opcodes_are_distinct_and_fit_a_record_byte():
    ops = [k.opcode for k in E.KINDS.values()]
    assert len(set(ops)) == len(ops) and max(ops) < LOOP_OPEN < LOOP_CLOSE <= 255


# --------------------------------------------------------------------------- the graph passes, settled once
SETTLED_CASES = ["oscillator", "decay", "division", "card_sweep", "bang_bang", "overload"]


def _passes(patch):
    from arrow_analog.graph import derivative_cone, evaluation_order, patch_graph, validate
    g = patch_graph(patch)
    validate(g)
    return evaluation_order(g), derivative_cone(g)


@pytest.mark.parametrize("name", SETTLED_CASES + ["arrow"])
def test_a_settled_structure_is_kept_and_read_back_as_the_passes_give_it(tmp_path, monkeypatch, name):
    from arrow_analog import graph, program
    from arrow_analog.netlist import load_patch
    from arrow_analog.resources import data_path
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    path = data_path("patches", "arrow") if name == "arrow" else data_path("examples", f"{name}.yaml")
    patch = load_patch(path)
    answer = _passes(patch)
    assert program.settled(patch) == answer                      # the passes run, and their verdict is kept
    assert len(list((tmp_path / "settled").glob("*.json"))) == 1
    monkeypatch.setattr(graph, "patch_graph", lambda p: pytest.fail("the graph was built for a kept structure"))
    assert program.settled(load_patch(path)) == answer           # read back: the same order, loops and cone
    a, b = compile_patch(load_patch(path)), compile_patch(load_patch(path))
    assert np.array_equal(a.arrays.code, b.arrays.code) and a.order_names == b.order_names


def test_a_settled_structure_is_a_patchs_wiring_not_its_settings(tmp_path, monkeypatch):
    from arrow_analog import program
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    base = loads(PATCH)
    program.settled(base)
    assert program.structure_key(loads(PATCH.replace("k: 0.3", "k: 0.7").replace("ic: 7", "ic: -3"))) == \
        program.structure_key(base)
    rewired = loads(PATCH.replace("in: {kx: 1, yz: 1}, out: z", "in: {kx: 1, yz: 1, x: 1}, out: z"))
    regained = loads(PATCH.replace("in: {x: 2, +ref: {R: 4}}", "in: {x: 3, +ref: {R: 4}}"))
    renamed = loads(PATCH.replace("out: shown", "out: seen"))
    keys = {program.structure_key(p) for p in (base, rewired, regained, renamed)}
    assert len(keys) == 4
    assert program.settled(rewired) == _passes(rewired)


def test_a_damaged_or_foreign_cache_entry_is_ignored_and_mended(tmp_path, monkeypatch):
    from arrow_analog import program
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    patch = loads(PATCH)
    answer = _passes(patch)
    program.settled(patch)
    [entry] = (tmp_path / "settled").glob("*.json")
    good = entry.read_text()
    for bad in ("", "{not json", '{"key": "x", "order": [], "cone": []}',
                good.replace('"I1"', '"ZZ"'), good.replace('"order": [', '"order": [7, ')):
        entry.write_text(bad)
        assert program.settled(loads(PATCH)) == answer
        assert entry.read_text() == good                            # written again by the passes


def test_a_patch_with_problems_is_never_kept_and_fails_every_time(tmp_path, monkeypatch):
    from arrow_analog import program
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    bad = PATCH.replace("in: {kx: 1}, out: sh}", "in: {kx: 1, nowhere: 1}, out: sh}")
    patch = loads(bad)                                           # the loader finds nothing wrong: the passes do
    for settle in (program.settled, program.settled, compile_patch):
        with pytest.raises(PatchError, match="unknown net 'nowhere'"):
            settle(patch)
    assert not list(tmp_path.rglob("*.json"))


def test_a_cache_that_cannot_be_written_costs_only_the_passes(tmp_path, monkeypatch):
    from arrow_analog import program
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(blocker / "cache"))
    patch = loads(PATCH)
    assert program.settled(patch) == _passes(patch)
