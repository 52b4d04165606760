"""Trim: steady level flight, and why there is none where there is none."""
import numpy as np
import pytest

from arrow_analog.flight import aircraft as ac
from arrow_analog.flight.trim import NoTrim, trim


def test_trim_m09_30000ft_is_the_reports_sanity_check(ref, trim_09):
    tr = trim_09
    # lift carries the weight: CL = W / (Q S), Q = 0.7 P M^2 with P/P0 from card 93
    q_dyn = 0.7 * ac.P0 * ref.f(93, 30000) * 0.81
    assert tr.CL == pytest.approx(ac.MASS * ac.G / (q_dyn * ac.S), rel=0.01)
    assert tr.CL == pytest.approx(0.13, abs=0.01) and 1.0 < tr.alpha < 5.0
    assert tr.V == pytest.approx(0.9 / ref.f(84, 30000))
    d = ref.derivatives(tr.state, tr.controls)
    assert np.max(np.abs(d)) < 1e-7


def test_no_trim_says_why(ref):
    with pytest.raises(NoTrim, match="thrust"):
        trim(2.4, 75000, ref)
