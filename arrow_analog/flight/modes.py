"""Modes: the equations linearized about trim, their eigenvalues named.

The Jacobian of the state derivatives is taken by central differences
about the trim state.  In wings-level trim the longitudinal states (V, α,
q, θ, h) and the lateral ones (β, p, r, φ, ψ) do not couple, so each block's
eigenvalues are named on their own: longitudinally the faster complex pair
is the short period, the slower the phugoid, the real root near zero the
height mode; laterally the complex pair is the Dutch roll, the fast real
root the roll subsidence, the slow one the spiral, and the zero root the
heading (ψ does not feed back).

:func:`modes` takes the reference's Jacobian; :func:`patch_modes` the patch's
own, the machine settled in OP mode about the trim (:func:`patch_jacobian`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .arrow import settings, state_integrators
from .reference import LATERAL, LONGITUDINAL, STATE, Reference
from .trim import Trim

#: a step for each state in the central differences
_STEPS = {"V": 0.1, "alpha": 1e-3, "beta": 1e-3, "p": 1e-3, "q": 1e-3, "r": 1e-3,
          "phi": 1e-3, "theta": 1e-3, "psi": 1e-3, "h": 1.0}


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
        if lam.real == 0:
            return f"{self.name:<14}{lam.real:>+10.4f}{'':>10}  neutral"
        tc = -1.0 / lam.real
        what = "time constant" if tc > 0 else "doubling time"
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


def patch_jacobian(machine, x_volts, settings: dict, step: float = 1e-3, states=None) -> np.ndarray:
    """The patch's own Jacobian, in machine volts, by central differences on its integrators.

    The patch is settled in OP mode at each perturbed state and its integrators'
    input rates read: the machine linearized as it stands, independent of the
    reference.  Its eigenvalues are the modes (scaling does not change them).
    ``states`` picks (and orders) the state indices to linearize over.
    """
    x0 = np.asarray(x_volts, float)
    idx = list(range(len(x0))) if states is None else list(states)
    n = len(idx)
    J = np.zeros((n, n))
    for j, sj in enumerate(idx):
        cols = []
        for sgn in (1.0, -1.0):
            x = x0.copy()
            x[sj] += sgn * step
            machine.settle("OP", x=x, set=settings)
            cols.append(machine.last_derivatives[idx].copy())
        J[:, j] = (cols[0] - cols[1]) / (2 * step)
    return J


def modes(ref: Reference, tr: Trim) -> list[Mode]:
    """The modes of the reference at a trim."""
    return modes_of(jacobian(ref, tr), STATE)


def patch_modes(machine, tr: Trim) -> list[Mode]:
    """The modes of the patch itself, linearized about the trim (see :func:`patch_jacobian`)."""
    st = settings(machine, tr.state, tr.controls)
    par = machine.par.copy()
    for k, v in st.items():
        machine.set(k, v, par)
    x = machine.program.initial_state(par)
    integrators = state_integrators(machine.patch)
    states = [machine.program.state_of[integrators[name][0]] for name in STATE]
    return modes_of(patch_jacobian(machine, x, st, states=states), STATE)


def modes_of(J, names) -> list[Mode]:
    """The modes named from a Jacobian whose rows and columns are the states ``names``."""
    names = list(names)
    out = []
    long_ = [names.index(n) for n in LONGITUDINAL if n in names]
    lat = [names.index(n) for n in LATERAL if n in names]
    if long_:
        lam = np.linalg.eigvals(J[np.ix_(long_, long_)])
        pairs = sorted([l for l in lam if l.imag > 1e-9], key=abs, reverse=True)
        reals = sorted([l.real for l in lam if abs(l.imag) <= 1e-9], key=abs, reverse=True)
        for i, l in enumerate(pairs):
            out.append(Mode(["short period", "phugoid"][i] if i < 2 else f"oscillation {i + 1}", complex(l)))
        for i, r in enumerate(reals):
            out.append(Mode("height mode" if i == len(reals) - 1 else "real root", complex(r)))
    if lat:
        lam = np.linalg.eigvals(J[np.ix_(lat, lat)])
        pairs = [l for l in lam if l.imag > 1e-9]
        reals = sorted([l.real for l in lam if abs(l.imag) <= 1e-9], key=abs, reverse=True)
        for l in pairs:
            out.append(Mode("Dutch roll", complex(l)))
        named = ["roll subsidence", "spiral", "heading"]
        for i, r in enumerate(reals):
            name = "heading" if abs(r) < 1e-7 else (named[i] if i < 2 else "real root")
            out.append(Mode(name, complex(0.0 if name == "heading" else r)))
    return out


def modes_table(ms) -> str:
    return "\n".join(m.describe() for m in ms)
