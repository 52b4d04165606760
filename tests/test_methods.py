"""Invariants of the tableaux: consistency and the order conditions they claim."""
import numpy as np
import pytest

from arrow_analog.methods import METHODS, method


@pytest.mark.parametrize("m", METHODS.values(), ids=list(METHODS))
def test_tableau_invariants(m):
    A, b, c = m.A, m.b, m.c
    assert A.shape == (m.stages, m.stages)
    assert np.allclose(np.triu(A), 0)                   # explicit
    assert np.isclose(b.sum(), 1.0)                     # order 1
    assert np.allclose(A.sum(axis=1), c)                # row sums are the nodes
    if m.order >= 2:
        assert np.isclose(b @ c, 1 / 2)
    if m.order >= 3:
        assert np.isclose(b @ c**2, 1 / 3) and np.isclose(b @ A @ c, 1 / 6)
    if m.order >= 4:
        assert np.isclose(b @ c**3, 1 / 4) and np.isclose(b @ (c * (A @ c)), 1 / 8)
        assert np.isclose(b @ A @ c**2, 1 / 12) and np.isclose(b @ A @ A @ c, 1 / 24)


def test_unknown_method_names_the_choices():
    with pytest.raises(ValueError, match="rk4"):
        method("rk45")
