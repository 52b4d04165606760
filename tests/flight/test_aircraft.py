"""Sheet 1's constants: the notes the sheets print, recomputed from the aircraft's data."""
import pytest

from arrow_analog.flight import aircraft as ac


def test_sheet_note_constants():
    notes = ac.SHEET_NOTES
    for key, printed in [("S c^2 a0 rho0 / 4 Iy", 1.907), ("S b^2 a0 rho0 / 4 Iz", 4.485),
                         ("S P0 gamma b / 2 Iz", 200.25), ("S P0 gamma c / 2 Iy", 140.78)]:
        assert notes[key] == pytest.approx(printed, rel=5e-3)
