"""The Arrow patch against the engineering reference: static check, dynamic agreement, trim hold."""
import shutil
from pathlib import Path

import numpy as np
import pytest

from arrow_analog.flight.arrow import INTEGRATORS, PATCH, agreement, load_arrow, settings, static_check
from arrow_analog.flight.reference import Controls, Reference
from arrow_analog.flight.trim import trim
from arrow_analog.scenario import Scenario, fly, load_scenario

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def ref():
    return Reference()


@pytest.fixture(scope="module")
def arrow():
    return load_arrow()


def test_static_check_at_trim_and_off_trim(ref, arrow):
    tr = trim(0.9, 30000, ref)
    for x, u in [(tr.state, tr.controls),
                 (tr.state + np.array([40.0, 1.5, 2.0, 10.0, 2.0, 3.0, 20.0, -3.0, 5.0, 2000.0]),
                  Controls(tr.de - 2.0, 1.4, da=2.0, dr=-1.5))]:
        readings = static_check(arrow, x, u, ref)
        assert len(readings) > 80
        worst = max(abs(r.error) for r in readings)
        assert worst < 0.01, [(r.net, r.error) for r in readings[:3]]


def test_static_check_names_a_mispatched_sheet(ref, tmp_path):
    bad = tmp_path / "arrow"
    shutil.copytree(PATCH, bad)
    sheet = bad / "3.04-pitch.yaml"
    text = sheet.read_text()
    assert "c15: {R: 0.4}" in text
    sheet.write_text(text.replace("c15: {R: 0.4}", "c15: {R: 0.5}"))      # card 15 on the wrong resistor
    tr = trim(0.9, 30000, ref)
    x = tr.state + np.array([0, 2.0, 0, 0, 0, 0, 0, 0, 0, 0])                            # off trim: CL(alpha) matters
    readings = static_check(load_arrow(bad), x, tr.controls, ref)
    flagged = {r.net for r in readings if abs(r.error) > 0.1}
    assert "505CM" in flagged and "-0.2qdot" in flagged
    assert not flagged & {"-20CL", "20CLa", "-200CD", "2Vdot"}            # the lift and drag sheets are fine


@pytest.mark.parametrize("case", ["arrow_elevator_doublet", "arrow_rudder_doublet", "arrow_aileron_pulse"])
def test_every_integrator_agrees_with_the_reference_within_0_05_V(ref, case):
    sc = load_scenario(ROOT / "examples" / f"{case}.yaml")
    sc.t_end = 20.0
    sc.record = [net for _, net in INTEGRATORS.values()]
    flight = fly(sc, ref)
    assert not flight.recording.overloads
    errors = agreement(flight, ref)
    assert set(errors) == set(INTEGRATORS)
    assert max(errors.values()) < 0.05, errors
    # and the input really moved the aircraft (the comparison is not of two flat lines)
    moved = "2q" if "elevator" in case else "p/4"
    assert np.ptp(flight.recording.volts(moved)) > 5.0


def test_sixty_seconds_from_trim_holds_altitude_and_speed(ref):
    sc = Scenario(name="hold", patch=PATCH, mach=0.9, alt=30000, t_end=60.0,
                  record=["-V/50", "h/800"], every=10)
    flight = fly(sc, ref)
    h = flight.recording.eng("h/800")
    V = flight.recording.eng("-V/50")
    assert np.max(np.abs(h - 30000)) < 50.0
    assert np.max(np.abs(V - flight.trim.V)) < 5.0


def test_settings_put_the_integrators_on_the_state(ref, arrow):
    tr = trim(1.5, 40000, ref)
    st = settings(arrow, tr.state, tr.controls)
    assert st["I_A.ic"] == pytest.approx(2 * tr.alpha) and st["I_V.ic"] == pytest.approx(-tr.V / 50)
    assert st["PLA.offset"] == pytest.approx(50 * tr.pla)


@pytest.mark.parametrize("mach,alt", [(0.3, 5000.0), (0.9, 30000.0), (1.5, 40000.0)])
@pytest.mark.parametrize("control,amount", [("de", 1.0), ("dr", 2.0)])
def test_envelope_runs_without_overload(ref, mach, alt, control, amount):
    sc = Scenario(name="envelope", patch=PATCH, mach=mach, alt=alt, t_end=30.0, every=10, record=["2q", "r"],
                  inputs={control: {"doublet": {"t": 1.0, "width": 1.0, "v": amount}}})
    flight = fly(sc, ref)
    assert flight.recording.overloads == []
    assert np.ptp(flight.recording.volts("2q" if control == "de" else "r")) > 1.0


def test_level_envelope_edges_are_where_thrust_runs_out(ref):
    from arrow_analog.flight.envelope import level_envelope
    (row,) = level_envelope(ref, altitudes=[30000])
    lo, hi = row.military
    assert lo < 0.9 < hi
    need = trim(hi, 30000, ref).thrust
    assert need == pytest.approx(ref.thrust_limits(hi, 30000)[0], rel=0.02)   # the top speed uses all of military
    assert row.afterburner[1] > hi                                           # afterburner goes faster


def test_the_patch_linearized_has_the_references_modes(ref, arrow):
    from arrow_analog.flight.arrow import patch_modes
    from arrow_analog.flight.modes import modes
    tr = trim(0.9, 30000, ref)
    got = {m.name: m.eigenvalue for m in patch_modes(arrow, tr)}
    want = {m.name: m.eigenvalue for m in modes(ref, tr)}
    assert set(got) == set(want) == {"short period", "phugoid", "height mode", "Dutch roll",
                                      "roll subsidence", "spiral", "heading"}
    for name in want:
        assert abs(got[name] - want[name]) < 5e-3 * abs(want[name]) + 1e-5, name


def test_sheet_3_17_lists_every_card_the_patch_uses(arrow):
    import yaml
    notes = yaml.safe_load((PATCH / "3.17-function-generators.yaml").read_text())["notes"]
    listed = set()
    for line in notes.splitlines():
        parts = line.split()
        if len(parts) == 6 and parts[0].isdigit() and parts[4] == "sheet":
            listed.add((int(parts[0]), parts[3], parts[5]))
    used = {(b.options["card"], b.name, b.sheet) for b in arrow.patch.blocks.values()
            if b.kind.name == "card" and "card" in b.options}
    assert listed == used and len(used) > 60


def test_a_scenario_with_explicit_ics_agrees_with_the_reference(ref):
    sc = load_scenario(ROOT / "examples" / "arrow_sideslip_release.yaml")
    sc.t_end = 20.0
    sc.record = [net for _, net in INTEGRATORS.values()]
    flight = fly(sc, ref)
    assert flight.recording.volts("2b")[0] == pytest.approx(6.0)        # beta starts at 3 degrees
    errors = agreement(flight, ref)
    assert max(errors.values()) < 0.05, errors


def test_scenario_errors_name_the_file_and_key(tmp_path):
    from arrow_analog.scenario import ScenarioError
    bad = tmp_path / "s.yaml"
    bad.write_text("scenario: x\ntrim: {mach: 0.9, alt: 30000}\nics: {gamma: 3}\n")
    with pytest.raises(ScenarioError, match=r"s.yaml: ics: unknown state 'gamma'"):
        load_scenario(bad)
    bad.write_text("scenario: x\ntrim: {mach: 0.9, alt: 30000}\ninputs: {de: {wobble: 1}}\n")
    with pytest.raises(ScenarioError, match=r"inputs: de: unknown signal 'wobble'"):
        load_scenario(bad)
