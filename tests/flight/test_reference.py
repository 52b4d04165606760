"""The engineering-units reference: trim, trim hold, and its modes against its own time response."""
import numpy as np
import pytest

from arrow_analog.flight import aircraft as ac
from arrow_analog.flight.modes import jacobian, modes
from arrow_analog.flight.reference import Reference
from arrow_analog.flight.trim import NoTrim, trim


@pytest.fixture(scope="module")
def ref():
    return Reference()


def test_sheet_note_constants():
    notes = ac.SHEET_NOTES
    for key, printed in [("S c^2 a0 rho0 / 4 Iy", 1.907), ("S b^2 a0 rho0 / 4 Iz", 4.485),
                         ("S P0 gamma b / 2 Iz", 200.25), ("S P0 gamma c / 2 Iy", 140.78)]:
        assert notes[key] == pytest.approx(printed, rel=5e-3)


def test_trim_m09_30000ft_is_the_reports_sanity_check(ref):
    tr = trim(0.9, 30000, ref)
    # lift carries the weight: CL = W / (Q S), Q = 0.7 P M^2 with P/P0 from card 93
    q_dyn = 0.7 * ac.P0 * ref.f(93, 30000) * 0.81
    assert tr.CL == pytest.approx(ac.MASS * ac.G / (q_dyn * ac.S), rel=0.01)
    assert tr.CL == pytest.approx(0.13, abs=0.01) and 1.0 < tr.alpha < 5.0
    assert tr.V == pytest.approx(0.9 / ref.f(84, 30000))
    d = ref.derivatives(tr.state, tr.controls)
    assert np.max(np.abs(d)) < 1e-7


def test_sixty_seconds_from_trim_holds_altitude_and_speed(ref):
    # steady flight stays put: from the trim (its rates below 1e-7) the reference drifts some 4e-6 ft and
    # 4e-7 ft/s in a minute, while a start only 1e-4 deg of alpha off the trim drifts 0.017 ft and fails
    tr = trim(0.9, 30000, ref)
    t, X = ref.simulate(tr.state, 60.0, tr.controls, t_eval=np.linspace(0, 60, 601))
    assert t[-1] == 60.0
    assert np.max(np.abs(X[:, 9] - 30000)) < 1e-2
    assert np.max(np.abs(X[:, 0] - tr.V)) < 1e-3


def test_modes_predict_the_nonlinear_time_response(ref):
    # x(t) = sum of the modes' eigenvectors times exp(λ t): from the eigen-decomposition
    # of the Jacobian, against the nonlinear equations integrated by solve_ivp
    tr = trim(0.9, 30000, ref)
    J = jacobian(ref, tr)
    lam, vec = np.linalg.eig(J)
    named = [m.eigenvalue for m in modes(ref, tr)]
    named += [e.conjugate() for e in named if e.imag]
    assert len(named) == len(lam) == 10
    for e in named:            # every named mode is an eigenvalue of the whole Jacobian
        assert np.min(np.abs(lam - e)) < 1e-6 * max(1.0, abs(e))
    dx0 = np.array([0.0, 0.05, 0.02, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    c = np.linalg.solve(vec, dx0)
    t = np.linspace(0, 6, 601)
    lin = np.real((vec * c) @ np.exp(np.outer(lam, t))).T
    _, X = ref.simulate(tr.state + dx0, 6.0, tr.controls, t_eval=t)
    for j in (4, 3):      # q and p: a longitudinal and a lateral mode
        assert np.max(np.abs(X[:, j] - lin[:, j])) < 0.02 * np.max(np.abs(X[:, j]))


def test_no_trim_says_why(ref):
    with pytest.raises(NoTrim, match="thrust"):
        trim(2.4, 75000, ref)
