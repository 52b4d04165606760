"""The level-flight envelope the cards allow: lowest and highest Mach for steady level flight.

At each altitude the Mach range is scanned, and each edge found by
bisection, for trims that exist with military thrust, and with full
afterburner (the larger of the two: above about M 2 the cards give less
afterburner than military thrust at altitude).  A trim fails for too little
thrust or for an α beyond the cards (:data:`~arrow_analog.flight.trim.ALPHA_MAX`).
"""
from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np

from .reference import Reference
from .trim import ALPHA_MAX, NoTrim, trim

#: the Mach scan's ends: the cards run to M 2.5; below M 0.2 nobody flies level
GRID = (0.2, 2.5)


@dataclass(frozen=True)
class EnvelopeRow:
    h: float
    military: tuple | None      # (lowest Mach, highest Mach), or None: no level flight
    afterburner: tuple | None


def _needs(ref, M, h):
    """(thrust needed, α needed) for level flight, or None where no trim converges."""
    try:
        tr = trim(M, h, ref)
    except NoTrim as e:
        return None if e.thrust is None else (e.thrust, e.alpha)
    return tr.thrust, tr.alpha


def _flies(ref, M, h, which):
    r = _needs(ref, M, h)
    if r is None:
        return False
    need, alpha = r
    T_mil, T_ab = ref.thrust_limits(M, h)
    avail = T_mil if which == "military" else max(T_mil, T_ab)
    return need <= avail and abs(alpha) <= ALPHA_MAX


def _edge(ref, h, lo, hi, which, tol):
    """Bisect between a Mach that flies (lo) and one that does not (hi)."""
    while abs(hi - lo) > tol:
        mid = 0.5 * (lo + hi)
        if _flies(ref, mid, h, which):
            lo = mid
        else:
            hi = mid
    return lo


def level_envelope(ref: Reference | None = None, altitudes=None, mach_step=0.05, tol=0.005, progress=False):
    ref = ref or Reference()
    altitudes = list(altitudes if altitudes is not None else range(0, 80001, 5000))
    grid = np.round(np.arange(GRID[0], GRID[1] + 1e-9, mach_step), 6)
    rows = []
    for k, h in enumerate(altitudes):
        out = {}
        for which in ("military", "afterburner"):
            ok = [_flies(ref, M, h, which) for M in grid]
            if not any(ok):
                out[which] = None
                continue
            i0 = ok.index(True)
            i1 = len(ok) - 1 - ok[::-1].index(True)
            lo = grid[i0] if i0 == 0 else _edge(ref, h, grid[i0], grid[i0 - 1], which, tol)
            hi = grid[i1] if i1 == len(grid) - 1 else _edge(ref, h, grid[i1], grid[i1 + 1], which, tol)
            out[which] = (float(lo), float(hi))
        rows.append(EnvelopeRow(float(h), out["military"], out["afterburner"]))
        if progress:
            sys.stderr.write(f"\r  envelope: {k + 1}/{len(altitudes)} altitudes")
            sys.stderr.flush()
    if progress:
        sys.stderr.write("\n")
    return rows


def envelope_table(rows) -> str:
    """A row per altitude; '≤' / '≥' mark a limit that is the end of the scan, not of the aircraft."""
    def rng(r):
        if not r:
            return "      no level flight"
        lo = ("≤" if r[0] <= GRID[0] + 1e-9 else " ") + f"{r[0]:.3f}"
        hi = ("≥" if r[1] >= GRID[1] - 1e-9 else " ") + f"{r[1]:.3f}"
        return f"{lo} – {hi}"
    lines = [f"{'altitude ft':>12}   {'military: Mach':<22}{'afterburner: Mach':<22}"]
    lines += [f"{r.h:>12,.0f}   {rng(r.military):<22}{rng(r.afterburner):<22}" for r in rows]
    return "\n".join(lines)
