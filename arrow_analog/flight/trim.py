"""Trim: steady, wings-level flight at a Mach number and altitude.

Unknowns α, elevator, power lever and θ; conditions V' = α' = q' = h' = 0
with q = 0.  Where no trim exists, :class:`NoTrim` says why: a condition
outside the cards' tables (:data:`MACH_RANGE`, :data:`ALT_RANGE`), not enough
thrust even in full afterburner, or an α beyond what the machine can hold.

>>> print(condition_problem(0.0, 30000))
M 0 is outside the trim's range 0 < M ≤ 2.5: level flight needs airspeed, and the cards' tables run from M 0 to 2.5
>>> print(condition_problem(0.9, -1000))
-1,000 ft is outside the cards' range: altitude 0 to 80,000 ft
"""
from __future__ import annotations

import functools
import hashlib
import math
import pickle
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import __version__, resources
from ..errors import AnalogError
from . import aircraft as ac
from .reference import GROUND, Controls, Reference

#: the largest residual (V'/10, α', q', h'/10) of a trim the solver's root is taken as
TRIMMED = 1e-8
ALPHA_MAX = 25.0       # deg: beyond it the cards (linear in α) are no longer the aircraft
#: Mach and altitude (ft) as far as the cards' tables go (cg29: every Mach card 0-2.5, every altitude card
#: 0-80,000 ft); beyond them a card holds its end value, which is not the aircraft.  Level flight needs
#: M > 0: at M 0 there is no lift and no airspeed to divide by.
MACH_RANGE = (0.0, 2.5)
ALT_RANGE = (0.0, 80000.0)


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def mach_problem(mach) -> str | None:
    """What is wrong with a trim's Mach number (outside ``0 < M ≤ 2.5``), or None."""
    lo, hi = MACH_RANGE
    if not _is_number(mach):
        return f"Mach must be a finite number, not {mach!r}"
    if mach <= lo:
        return (f"M {mach:g} is outside the trim's range {lo:g} < M ≤ {hi:g}: level flight needs airspeed, "
                f"and the cards' tables run from M {lo:g} to {hi:g}")
    if mach > hi:
        return f"M {mach:g} is outside the trim's range {lo:g} < M ≤ {hi:g}: the cards' tables end at M {hi:g}"
    return None


def alt_problem(h) -> str | None:
    """What is wrong with an altitude in feet (outside the cards' 0 to 80,000 ft), or None."""
    lo, hi = ALT_RANGE
    if not _is_number(h):
        return f"altitude must be a finite number of feet, not {h!r}"
    if not lo <= h <= hi:
        return f"{h:,.0f} ft is outside the cards' range: altitude {lo:,.0f} to {hi:,.0f} ft"
    return None


def condition_problem(mach, h) -> str | None:
    """What is wrong with a trim condition (Mach, feet), or None: both must lie on the cards' tables."""
    return mach_problem(mach) or alt_problem(h)


def check_condition(mach, h) -> None:
    """Raise :class:`NoTrim` for a condition off the cards' tables (:func:`condition_problem`)."""
    problem = condition_problem(mach, h)
    if problem:
        raise NoTrim(f"no level-flight trim: {problem}")


class NoTrim(AnalogError, ValueError):
    """No steady level flight here; the message says why.

    ``thrust`` (lb) and ``alpha`` (deg) are what level flight would need, where
    the solver found them (None where it did not converge).
    """

    def __init__(self, message, thrust=None, alpha=None):
        super().__init__(message)
        self.thrust = thrust
        self.alpha = alpha


@dataclass(frozen=True)
class Trim:
    mach: float
    h: float
    V: float
    alpha: float
    de: float
    pla: float
    theta: float
    thrust: float
    drag: float
    CL: float
    ground: bool = False      # standing or rolling on the runway (:func:`ground_trim`), not in the air

    @property
    def state(self) -> np.ndarray:
        return np.array([self.V, self.alpha, 0.0, 0.0, 0.0, 0.0, 0.0, self.theta, 0.0, self.h])

    @property
    def controls(self) -> Controls:
        return Controls(de=self.de, pla=self.pla)

    def report(self) -> str:
        if self.ground:
            return (f"ON THE GROUND (runway, sea level): {'standing' if self.V == 0 else 'rolling'} on the gear "
                    f"at V = {self.V:.2f} ft/s "
                    f"(M {self.mach:g}), α = θ = 0°, c.g. {self.h:g} ft above the runway, power lever idle, "
                    f"brakes as the scenario sets them: not a level-flight trim")
        return (f"trim at M {self.mach:g}, {self.h:,.0f} ft: V = {self.V:.2f} ft/s, "
                f"α = {self.alpha:.4f}°, θ = {self.theta:.4f}°, δe = {self.de:.4f}°, "
                f"power lever = {self.pla:.4f} ({'afterburner' if self.pla > 1 else 'military fraction'}), "
                f"thrust = {self.thrust:,.0f} lb, CL = {self.CL:.4f}")


def trim(mach: float, h: float, ref: Reference | None = None, guess=None) -> Trim:
    """Trim the reference aircraft for level flight at ``mach`` and ``h`` ft.

    ``guess`` is (α, δe, thrust in 1000 lb, θ) to start from (a neighbouring trim).
    A condition off the cards' tables (:func:`condition_problem`) is a :class:`NoTrim`.
    """
    check_condition(mach, h)
    ref = ref or Reference()
    inv_a, _, _ = ref.atmosphere(h)
    V = mach / inv_a

    def residual(z):
        alpha, de, thrust, theta = z
        d = ref.derivatives([V, alpha, 0.0, 0.0, 0.0, 0.0, 0.0, theta, 0.0, h], Controls(de, thrust=thrust * 1000.0))
        return [d[0] / 10.0, d[1], d[4], d[9] / 10.0]

    where = f"no level-flight trim at M {mach:g}, {h:,.0f} ft"
    start = list(guess or [3.0, 0.0, 5.0, 3.0])
    key = root_key(mach, h, start, ref)
    z = resources.kept("trims", key) if key else None
    if not (isinstance(z, list) and len(z) == 4 and all(isinstance(v, float) for v in z)
            and np.max(np.abs(residual(z))) <= TRIMMED):
        from scipy.optimize import fsolve
        z, _info, ier, msg = fsolve(residual, start, full_output=True, xtol=1e-13)
        if ier != 1 or np.max(np.abs(residual(z))) > TRIMMED:
            raise NoTrim(f"{where}: the solver did not converge ({' '.join(msg.split())})")
        if key:
            resources.keep("trims", key, [float(v) for v in z])
    alpha, de, thrust, theta = (float(v) for v in z)
    if abs(alpha) > ALPHA_MAX:
        raise NoTrim(f"{where}: it needs α = {alpha:.1f}°, beyond the cards' {ALPHA_MAX:g}°",
                     thrust * 1000.0, alpha)
    thrust *= 1000.0
    T_mil, T_ab = ref.thrust_limits(mach, h)
    if thrust > max(T_mil, T_ab):
        raise NoTrim(f"{where}: level flight needs {thrust:,.0f} lb of thrust; military gives "
                     f"{T_mil:,.0f} lb, full afterburner {T_ab:,.0f} lb", thrust, alpha)
    if thrust < 0:
        raise NoTrim(f"{where}: it needs negative thrust ({thrust:,.0f} lb): the aircraft would dive",
                     thrust, alpha)
    # the power lever that gives that thrust: linear in military, then in afterburner
    pla = thrust / T_mil if thrust <= T_mil else 1.0 + (thrust - T_mil) / (T_ab - T_mil)
    out = ref.outputs([V, alpha, 0.0, 0.0, 0.0, 0.0, 0.0, theta, 0.0, h], Controls(de, pla))
    return Trim(mach=mach, h=h, V=V, alpha=alpha, de=de, pla=pla, theta=theta, thrust=out["T"],
                drag=out["CD"] * out["q_dyn"] * ac.S, CL=out["CL"])


@functools.lru_cache(maxsize=None)
def _version(package: str) -> str:
    """An installed package's version, read without importing it ("?" where it is not installed)."""
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version(package)
    except PackageNotFoundError:
        return "?"


def root_key(mach, h, start, ref: Reference) -> str | None:
    """A hash of everything a trim's root depends on: the condition, the solver's start, the reference (its
    cards, equations, thrust reading, high incidence, runway, dampers: all it holds), the code of the
    reference and the trim, and the numpy and scipy that solve it.

    :func:`trim` keeps the root ``fsolve`` finds under this key (in the cache's ``trims`` folder), so that
    the same trim asked again, in this process or another, is the same root to the bit without importing
    scipy (a quarter of the default job's start-up).  A root read back is used only while its residual
    is within :data:`TRIMMED`.  None for a reference that cannot be pickled (its trims are solved each time).
    """
    here = Path(__file__).resolve().parent
    code = resources.code_digest((*sorted(here.glob("*.py")), here.parent / "cards.py"), __version__,
                                 *(f"{p} {_version(p)}" for p in ("numpy", "scipy")))
    held = {k: sorted(v) if isinstance(v, (set, frozenset)) else v for k, v in vars(ref).items() if k != "_read"}
    h_ = hashlib.sha256(code)
    h_.update(repr((float(mach), float(h), [float(v) for v in start])).encode())
    try:
        h_.update(pickle.dumps(held, protocol=4))
    except Exception:                   # a reference holding what cannot be pickled: its trims are not kept
        return None
    return h_.hexdigest()


def ground_trim(mach: float = 0.0, ref: Reference | None = None) -> Trim:
    """Standing (or rolling at ``mach``) on a level runway at sea level: the aircraft on its gear.

    α = θ = 0 (the nose oleo's THETA0 is set so that the aircraft stands level: sheet 3.13),
    h the c.g.'s standing height, power lever at idle, elevator neutral.  The reaction is
    what the gear carries: no level-flight condition to solve.
    """
    ref = ref or Reference()
    if not (_is_number(mach) and 0.0 <= mach <= 0.5):
        raise NoTrim(f"a ground start runs at M 0 to 0.5, not {mach!r}")
    inv_a, _, _ = ref.atmosphere(GROUND.hcg)
    V = mach / inv_a
    CL = ref.lift(mach, GROUND.hcg, 0.0, 0.0)[0]      # the equations' own terms: no division by V here
    q_s = 0.5 * ac.GAMMA * ac.P0 * mach * mach * ref.atmosphere(GROUND.hcg)[1] * ac.S
    return Trim(mach=mach, h=GROUND.hcg, V=V, alpha=0.0, de=0.0, pla=0.0, theta=0.0,
                thrust=ref.thrust(mach, GROUND.hcg, 0.0), drag=ref.drag(mach, CL, 0.0) * q_s, CL=CL, ground=True)
