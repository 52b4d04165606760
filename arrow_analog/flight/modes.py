"""Modes: the equations linearized about trim, their eigenvalues named.

The Jacobian of (V', α', q', θ', h') with respect to (V, α, q, θ, h) is
taken by central differences about the trim state; its eigenvalues are
the aircraft's modes.  A complex pair is named by its frequency (the faster
pair is the short period, the slower the phugoid); a real root near zero
is the height mode.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .reference import STATE, Reference
from .trim import Trim

#: a step for each state in the central differences
_STEPS = {"V": 0.1, "alpha": 1e-3, "q": 1e-3, "theta": 1e-3, "h": 1.0}


@dataclass(frozen=True)
class Mode:
    name: str
    eigenvalue: complex

    @property
    def wn(self) -> float:
        return abs(self.eigenvalue)

    @property
    def zeta(self) -> float:
        return -self.eigenvalue.real / abs(self.eigenvalue) if self.eigenvalue != 0 else float("nan")

    def describe(self) -> str:
        lam = self.eigenvalue
        if abs(lam.imag) > 1e-9:
            period = 2 * np.pi / abs(lam.imag)
            return (f"{self.name:<14}{lam.real:>+10.4f} ±{abs(lam.imag):.4f}j  ωn {self.wn:8.4f} rad/s  "
                    f"ζ {self.zeta:+.4f}  period {period:8.2f} s")
        tc = -1.0 / lam.real if lam.real != 0 else float("inf")
        what = "time constant" if tc > 0 else "doubling time" if np.isfinite(tc) else "neutral"
        return f"{self.name:<14}{lam.real:>+10.4f}{'':>10}  {what} {abs(tc):10.2f} s"


def jacobian(ref: Reference, tr: Trim) -> np.ndarray:
    x0 = tr.state
    u = tr.controls
    n = len(STATE)
    J = np.zeros((n, n))
    for j, name in enumerate(STATE):
        dx = np.zeros(n)
        dx[j] = _STEPS[name]
        J[:, j] = (ref.derivatives(x0 + dx, u) - ref.derivatives(x0 - dx, u)) / (2 * dx[j])
    return J


def patch_jacobian(machine, x_volts, settings: dict, step: float = 1e-3) -> np.ndarray:
    """The patch's own Jacobian, in machine volts, by central differences on its integrators.

    The patch is settled in OP mode at each perturbed state and its integrators'
    input rates read: the machine linearized as it stands, independent of the
    reference.  Its eigenvalues are the modes (scaling does not change them).
    """
    x0 = np.asarray(x_volts, float)
    n = len(x0)
    J = np.zeros((n, n))
    for j in range(n):
        cols = []
        for sgn in (1.0, -1.0):
            x = x0.copy()
            x[j] += sgn * step
            machine.settle("OP", x=x, set=settings)
            cols.append(machine.last_derivatives.copy())
        J[:, j] = (cols[0] - cols[1]) / (2 * step)
    return J


def modes(ref: Reference, tr: Trim) -> list[Mode]:
    """The longitudinal modes of the reference at a trim, fastest first."""
    return modes_of(jacobian(ref, tr))


def modes_of(J) -> list[Mode]:
    """The modes named from a Jacobian's eigenvalues."""
    lam = np.linalg.eigvals(J)
    pairs = sorted([l for l in lam if l.imag > 1e-9], key=abs, reverse=True)
    reals = sorted([l.real for l in lam if abs(l.imag) <= 1e-9], key=abs, reverse=True)
    out = []
    names = ["short period", "phugoid"]
    for i, l in enumerate(pairs):
        out.append(Mode(names[i] if i < len(names) else f"oscillation {i + 1}", complex(l)))
    for i, r in enumerate(reals):
        name = "height mode" if i == len(reals) - 1 else ("short-period root" if not pairs else "real root")
        out.append(Mode(name, complex(r)))
    return out


def modes_table(ms) -> str:
    return "\n".join(m.describe() for m in ms)
