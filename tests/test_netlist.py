"""The loader: safe YAML, every problem named with file, line and element."""
import re

import pytest

import arrow_analog
from arrow_analog.netlist import PatchError, load_patch, loads


def problems(text):
    with pytest.raises(PatchError) as e:
        arrow_analog.load_string(text, filename="p.yaml")
    return [str(p) for p in e.value.problems]


def test_every_problem_is_reported_with_file_line_and_element():
    got = problems("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 1.3, out: a}
  - {name: X9, kind: sumer, in: {a: 1}, out: b}
  - {name: A1, kind: summer, in: {a: 1}, out: c, colour: red}
""")
    assert got == [
        "p.yaml:3: P1: k = 1.3 is outside [0, 1]",
        "p.yaml:4: X9: unknown kind 'sumer' (did you mean 'summer'?)",
        "p.yaml:5: A1: summer has no 'colour'",
    ]


def test_yaml_object_tags_are_refused_not_executed():
    got = problems("""
blocks:
  - !!python/object/apply:os.system ["echo pwned"]
""")
    assert len(got) == 1 and got[0].startswith("p.yaml:3: YAML") and "python/object" in got[0]


def test_yaml_syntax_error_names_the_line():
    got = problems("blocks:\n  - {name: P1, kind: pot\n  - x\n")
    assert re.match(r"p\.yaml:\d+: YAML: ", got[0])


def test_duplicate_key_is_an_error():
    got = problems("blocks:\n  - {name: A1, kind: summer, in: {a: 1}, in: {b: 1}, out: c}\n")
    assert "duplicate key 'in'" in got[0]


def test_card_must_name_a_servo():
    got = problems("blocks: [{name: C2, kind: card, exc: +ref, out: g, taps: [0, 1], values: [0, 1]}]")
    assert got == ["p.yaml:1: C2: a card must be on a servo shaft (servo: NAME)"]


def test_net_declared_differently_in_two_sheets(tmp_path):
    (tmp_path / "a.yaml").write_text("nets: {x: {quantity: x, unit: m, scale: 2}}\n"
                                     "blocks: [{name: P1, kind: pot, in: +ref, k: 0.5, out: x}]\n")
    (tmp_path / "b.yaml").write_text("nets: {x: {quantity: x, unit: m, scale: 4}}\n"
                                     "blocks: [{name: A1, kind: summer, in: {x: 1}, out: y}]\n")
    with pytest.raises(PatchError, match=r"b.yaml:1: net x: declared differently at .*a.yaml:1"):
        load_patch(tmp_path)


def test_a_patch_may_span_sheets_sharing_trunk_lines(tmp_path):
    (tmp_path / "1.yaml").write_text("sheet: '1'\nnets: {x: {quantity: x, unit: m, scale: 2}}\n"
                                     "blocks: [{name: P1, kind: pot, in: +ref, k: 0.5, out: x}]\n")
    (tmp_path / "2.yaml").write_text("sheet: '2'\nblocks: [{name: A1, kind: summer, in: {x: 1}, out: y}]\n")
    m = arrow_analog.load(tmp_path)
    assert m.settle()["y"] == -50.0
    assert m.patch.blocks["A1"].sheet == "2" and m.net("x").scale == 2


def test_resistor_inputs_become_gains():
    p = loads("""
blocks:
  - {name: A1, kind: summer, rf: 2, in: {a: {R: 0.5}, b: 3}, out: s}
  - {name: I1, kind: integrator, c: 0.5, in: {a: {R: 4}}, out: i}
""")
    assert p.blocks["A1"].sums["in"] == [("a", 4.0), ("b", 3.0)]
    assert p.blocks["I1"].sums["in"] == [("a", 0.5)]


def test_missing_file_is_a_clear_error(tmp_path):
    with pytest.raises(PatchError, match="no such patch file"):
        load_patch(tmp_path / "nope.yaml")
