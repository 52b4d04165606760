"""Scenarios: read from YAML, their inputs laid over the patch (never written into it), flown from trim."""
import copy

import numpy as np
import pytest

from arrow_analog.flight.arrow import DEFAULT_RECORD, PATCH, settings
from arrow_analog.flight.reference import DAMPERS
from arrow_analog.flight.scenario import Scenario, ScenarioError, build_machine, fly, load_scenario
from arrow_analog.netlist import load_patch
from arrow_analog.resources import data_path


def test_sixty_seconds_from_trim_holds_altitude_and_speed(ref):
    sc = Scenario(name="hold", patch=PATCH, mach=0.9, alt=30000, t_end=60.0,
                  record=["-V/50", "h/800"], every=10)
    flight = fly(sc, ref)
    h = flight.recording.eng("h/800")
    V = flight.recording.eng("-V/50")
    assert np.max(np.abs(h - 30000)) < 50.0
    assert np.max(np.abs(V - flight.trim.V)) < 5.0


def test_scenario_errors_name_the_file_and_key(tmp_path):
    bad = tmp_path / "s.yaml"
    bad.write_text("scenario: x\ntrim: {mach: 0.9, alt: 30000}\nics: {gamma: 3}\n")
    with pytest.raises(ScenarioError, match=r"s.yaml: ics: unknown state 'gamma'"):
        load_scenario(bad)
    bad.write_text("scenario: x\ntrim: {mach: 0.9, alt: 30000}\ninputs: {de: {wobble: 1}}\n")
    with pytest.raises(ScenarioError, match=r"inputs: de: unknown signal 'wobble'"):
        load_scenario(bad)
    bad.write_text("scenario: x\ntrim: {mach: 0.9, alt: 30000}\ninputs: {dz: {step: {v: 1}}}\n")
    with pytest.raises(ScenarioError, match=r"inputs: unknown control 'dz' \(controls: de, da, dr, pla\)"):
        load_scenario(bad)


def test_the_patch_is_the_arrow_unless_named_and_a_named_one_is_found_beside_the_file(tmp_path):
    (tmp_path / "runs").mkdir()
    plain = tmp_path / "runs" / "plain.yaml"
    plain.write_text("scenario: plain\ntrim: {mach: 0.9, alt: 30000}\n")
    sc = load_scenario(plain)
    assert sc.patch == data_path("patches", "arrow") and (sc.patch / "3.01-lift.yaml").is_file()
    assert sc.record == DEFAULT_RECORD
    assert set(DEFAULT_RECORD) <= set(load_patch(sc.patch).nets)
    named = tmp_path / "runs" / "named.yaml"
    named.write_text("scenario: named\npatch: ../mine\ntrim: {mach: 0.9, alt: 30000}\n")
    assert load_scenario(named).patch == (tmp_path / "mine").resolve()


def test_inputs_are_an_overlay_the_patch_is_not_edited(ref, trim_09):
    patch = load_patch(PATCH)
    before = copy.deepcopy(patch)
    m = build_machine(patch, {"de": {"doublet": {"t": 1.0, "width": 1.0, "v": 1.0}}})
    assert patch == before and patch.blocks["DE"].options["signal"] == {"constant": 0}
    # and the machine flies the doublet: 2 V per degree of elevator, on top of the trim's
    rec = m.run(2.5, dt=1e-3, record=["2de"], set=settings(m, trim_09.state, trim_09.controls))
    de = rec.volts("2de") / 2
    for t, want in ((0.5, 0.0), (1.5, 1.0), (2.25, -1.0)):
        assert de[np.searchsorted(rec.t, t)] == pytest.approx(trim_09.de + want, abs=1e-12)


def test_a_scenario_takes_its_dampers_all_by_default(tmp_path):
    f = tmp_path / "s.yaml"
    f.write_text("scenario: x\ntrim: {mach: 0.9, alt: 30000}\n")
    assert load_scenario(f).dampers == DAMPERS
    for text, want in (("none", ()), ("all", DAMPERS), ("[yaw, pitch]", ("pitch", "yaw")),
                       ("pitch, roll", ("pitch", "roll"))):
        f.write_text(f"scenario: x\ntrim: {{mach: 0.9, alt: 30000}}\ndampers: {text}\n")
        assert load_scenario(f).dampers == want, text
    f.write_text("scenario: x\ntrim: {mach: 0.9, alt: 30000}\ndampers: [yaw, pich]\n")
    with pytest.raises(ScenarioError, match=r"s.yaml: dampers: unknown damper 'pich' \(dampers: pitch, roll, yaw"):
        load_scenario(f)
    f.write_text("scenario: x\ntrim: {mach: 0.9, alt: 30000}\ndampers: 3\n")
    with pytest.raises(ScenarioError, match="dampers: all, none, or a list of"):
        load_scenario(f)


def test_the_dampers_flown_are_the_scenarios(ref):
    sc = Scenario(name="x", patch=PATCH, mach=0.9, alt=30000.0, t_end=0.01, dampers=("roll",), record=["2q"])
    st = fly(sc, ref).settings
    assert [st[f"{b}.offset"] for b in ("ENG_PD", "ENG_RD", "ENG_YD", "ENG_VY", "ENG_RA")] == [0, 100, 0, 0, 0]
