"""The Arrow patch as the reference sees it: its state and control maps (read from the nets' quantities),
its settings, and sheet 3.17's card table."""
import pytest
import yaml

from arrow_analog.errors import PatchError
from arrow_analog.flight.arrow import ENGAGED, PATCH, control_inputs, settings, state_integrators, switch_inputs
from arrow_analog.flight.reference import AUGMENTED, DAMPERS
from arrow_analog.flight.trim import trim
from arrow_analog.netlist import loads

STATE_AND_AUGMENTED = ("V", "alpha", "beta", "p", "q", "r", "phi", "theta", "psi", "h") + AUGMENTED

#: the maps as they were written by hand before they were read from the patch (the sheets' own names)
HAND_WRITTEN_INTEGRATORS = {
    "V": ("I_V", "-V/50"), "alpha": ("I_A", "2a"), "beta": ("I_B", "2b"), "p": ("I_P", "p/4"),
    "q": ("I_Q", "2q"), "r": ("I_R", "r"), "phi": ("I_PH", "phi/2"), "theta": ("I_TH", "2th"),
    "psi": ("I_PS", "psi/2"), "h": ("I_H", "h/800")}
HAND_WRITTEN_CONTROLS = {"de": ("DE", "2dep"), "da": ("DA", "2dap"), "dr": ("DR", "2drp"), "pla": ("PLA", "50pla")}
#: the augmentation's states and switches, as sheets 3.16 and 3.21-3.24 name them
HAND_WRITTEN_AUGMENTED = {"gyro lag": ("I_WO", "-rl"), "ny lag": ("I_NYL", "-10nyl"),
                          "rudder actuator": ("I_DR", "2dra")}
HAND_WRITTEN_SWITCHES = {"pitch": ("ENG_PD", "eng_pitch"), "roll": ("ENG_RD", "eng_roll"), "yaw": ("ENG_YD", "eng_yaw"),
                         "yaw-variable": ("ENG_VY", "eng_yawvar"), "rudder-actuator": ("ENG_RA", "eng_ract")}


def test_the_maps_read_from_the_quantities_are_the_sheets_names(arrow):
    # in order too: the settings (and so the machine settings printed) follow it
    assert list(state_integrators(arrow.patch).items()) == list(HAND_WRITTEN_INTEGRATORS.items())
    assert list(control_inputs(arrow.patch).items()) == list(HAND_WRITTEN_CONTROLS.items())
    both = state_integrators(arrow.patch, STATE_AND_AUGMENTED)
    assert {k: both[k] for k in AUGMENTED} == HAND_WRITTEN_AUGMENTED
    assert switch_inputs(arrow.patch) == HAND_WRITTEN_SWITCHES


def test_a_state_missing_or_found_twice_is_named():
    patch = loads("""
nets:
  2a: {quantity: alpha, unit: deg, scale: 2}
  a:  {quantity: alpha, unit: deg, scale: 1}
blocks:
  - {name: I_A, kind: integrator, in: {+ref: 1}, out: 2a}
  - {name: I_A2, kind: integrator, in: {+ref: 1}, out: a}
""", "two.yaml")
    with pytest.raises(PatchError) as e:
        state_integrators(patch)
    messages = [str(p) for p in e.value.problems]
    assert ("two.yaml:7: I_A2: drives a (quantity 'alpha'), and so does I_A at two.yaml:6 (2a): "
            "the state alpha must have one integrator") in messages
    assert ("two.yaml: no integrator drives a net of quantity 'V': "
            "the reference's state V has no place on this patch") in messages
    assert len(messages) == 10            # nine states missing, one twice
    with pytest.raises(PatchError, match="no input drives a net of quantity 'de'"):
        control_inputs(patch)


def test_settings_put_the_integrators_on_the_state(ref, arrow):
    tr = trim(1.5, 40000, ref)
    st = settings(arrow, tr.state, tr.controls)
    assert st["I_A.ic"] == pytest.approx(2 * tr.alpha) and st["I_V.ic"] == pytest.approx(-tr.V / 50)
    assert st["I_H.ic"] == pytest.approx(40000 / 800) and st["I_TH.ic"] == pytest.approx(2 * tr.theta)
    assert st["PLA.offset"] == pytest.approx(50 * tr.pla) and st["DE.offset"] == pytest.approx(2 * tr.de)
    # ten ICs, the augmentation's three at their trim values, four control offsets, five switches (out)
    assert len(st) == 22
    assert (st["I_WO.ic"], st["I_NYL.ic"], st["I_DR.ic"]) == (0.0, 0.0, 2 * tr.controls.dr)
    assert [st[f"{b}.offset"] for b, _ in HAND_WRITTEN_SWITCHES.values()] == [0.0] * 5


def test_settings_switch_the_dampers_named_in_and_refuse_an_unknown_one(arrow, trim_09):
    tr = trim_09
    st = settings(arrow, tr.state, tr.controls, dampers=("pitch", "yaw"))
    assert {d: st[f"{b}.offset"] for d, (b, _) in HAND_WRITTEN_SWITCHES.items()} == {
        "pitch": ENGAGED, "roll": 0.0, "yaw": ENGAGED, "yaw-variable": 0.0, "rudder-actuator": 0.0}
    every = settings(arrow, tr.state, tr.controls, dampers=DAMPERS)
    assert [every[f"{b}.offset"] for b, _ in HAND_WRITTEN_SWITCHES.values()] == [ENGAGED] * 5
    with pytest.raises(PatchError, match="unknown damper 'pich'"):
        settings(arrow, tr.state, tr.controls, dampers=("pich",))


def test_sheet_3_17_lists_every_card_the_patch_uses(arrow):
    notes = yaml.safe_load((PATCH / "3.17-function-generators.yaml").read_text())["notes"]
    listed = set()
    for line in notes.splitlines():
        parts = line.split()
        if len(parts) == 6 and parts[0].isdigit() and parts[4] == "sheet":
            listed.add((int(parts[0]), parts[3], parts[5]))
    used = {(b.options["card"], b.name, b.sheet) for b in arrow.patch.blocks.values()
            if b.kind.name == "card" and "card" in b.options}
    assert listed == used and len(used) > 60
