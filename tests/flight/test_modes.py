"""Modes: the reference's against its own time response, and the patch's against the reference's."""
import numpy as np

from arrow_analog.flight.modes import jacobian, modes, patch_modes


def test_modes_predict_the_nonlinear_time_response(ref, trim_09):
    # x(t) = sum of the modes' eigenvectors times exp(λ t): from the eigen-decomposition
    # of the Jacobian, against the nonlinear equations integrated by solve_ivp
    tr = trim_09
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


def test_the_patch_linearized_has_the_references_modes(ref, arrow, trim_09):
    tr = trim_09
    got = {m.name: m.eigenvalue for m in patch_modes(arrow, tr)}
    want = {m.name: m.eigenvalue for m in modes(ref, tr)}
    assert set(got) == set(want) == {"short period", "phugoid", "height mode", "Dutch roll",
                                      "roll subsidence", "spiral", "heading"}
    for name in want:
        assert abs(got[name] - want[name]) < 5e-3 * abs(want[name]) + 1e-5, name
