"""The Arrow patch as the reference sees it: its state and control maps (read from the nets' quantities),
its settings, and sheet 3.17's card table."""
import pytest
import yaml

from arrow_analog.errors import PatchError
from arrow_analog.flight.arrow import PATCH, control_inputs, settings, state_integrators
from arrow_analog.flight.trim import trim
from arrow_analog.netlist import loads

#: the maps as they were written by hand before they were read from the patch (the sheets' own names)
HAND_WRITTEN_INTEGRATORS = {
    "V": ("I_V", "-V/50"), "alpha": ("I_A", "2a"), "beta": ("I_B", "2b"), "p": ("I_P", "p/4"),
    "q": ("I_Q", "2q"), "r": ("I_R", "r"), "phi": ("I_PH", "phi/2"), "theta": ("I_TH", "2th"),
    "psi": ("I_PS", "psi/2"), "h": ("I_H", "h/800")}
HAND_WRITTEN_CONTROLS = {"de": ("DE", "2de"), "da": ("DA", "2da"), "dr": ("DR", "2dr"), "pla": ("PLA", "50pla")}


def test_the_maps_read_from_the_quantities_are_the_sheets_names(arrow):
    # in order too: the settings (and so the machine settings printed) follow it
    assert list(state_integrators(arrow.patch).items()) == list(HAND_WRITTEN_INTEGRATORS.items())
    assert list(control_inputs(arrow.patch).items()) == list(HAND_WRITTEN_CONTROLS.items())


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
    assert len(st) == 14                  # ten ICs and four control offsets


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
