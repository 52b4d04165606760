"""The level-flight envelope: its edges are where the thrust runs out."""
import pytest

from arrow_analog.flight.envelope import level_envelope
from arrow_analog.flight.trim import trim


def test_level_envelope_edges_are_where_thrust_runs_out(ref):
    (row,) = level_envelope(ref, altitudes=[30000])
    lo, hi = row.military
    assert lo < 0.9 < hi
    need = trim(hi, 30000, ref).thrust
    assert need == pytest.approx(ref.thrust_limits(hi, 30000)[0], rel=0.02)   # the top speed uses all of military
    assert row.afterburner[1] > hi                                           # afterburner goes faster
