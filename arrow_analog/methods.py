"""Integration methods as data: explicit Runge–Kutta tableaux.

The kernel takes any explicit tableau (``A`` strictly lower triangular,
``b`` the weights, ``c`` the nodes); the machine's default is the classical
fourth-order method, and Euler is there to show what a first-order method
does to a patch.

>>> RK4.order, round(float(sum(RK4.b)), 15)
(4, 1.0)
>>> [m.name for m in METHODS.values()]
['euler', 'heun', 'midpoint', 'rk4']
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import SettingError


@dataclass(frozen=True)
class Tableau:
    """An explicit Runge–Kutta method: ``k_j = f(t + c_j h, x + h sum_l A_jl k_l)``,
    ``x' = x + h sum_j b_j k_j``; ``order`` is its order of accuracy."""

    name: str
    A: np.ndarray
    b: np.ndarray
    c: np.ndarray
    order: int

    @property
    def stages(self) -> int:
        return len(self.b)


def _t(name, A, b, c, order):
    return Tableau(name, np.array(A, dtype=float), np.array(b, dtype=float), np.array(c, dtype=float), order)


EULER = _t("euler", [[0.0]], [1.0], [0.0], 1)
HEUN = _t("heun", [[0, 0], [1, 0]], [0.5, 0.5], [0, 1], 2)
MIDPOINT = _t("midpoint", [[0, 0], [0.5, 0]], [0, 1], [0, 0.5], 2)
RK4 = _t("rk4", [[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1, 0]],
         [1 / 6, 1 / 3, 1 / 3, 1 / 6], [0, 0.5, 0.5, 1], 4)

METHODS = {m.name: m for m in (EULER, HEUN, MIDPOINT, RK4)}


def method(name: str) -> Tableau:
    """The tableau called ``name``; :class:`SettingError` (a ValueError) naming the choices otherwise."""
    try:
        return METHODS[str(name).lower()]
    except KeyError:
        raise SettingError(f"unknown method {name!r}: choose one of {', '.join(METHODS)}") from None
