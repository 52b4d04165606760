"""The reference flown through a scenario's inputs, and its agreement with the patch's run.

:func:`reference_flight` integrates the engineering reference through the
same pilot inputs the patch flew (the inputs evaluated by
:func:`~arrow_analog.signals.signal_function`, with the kernel's meaning);
:func:`agreement` reads each integrator of the patch's recording against it,
in machine volts.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..signals import corners, signal_function
from .arrow import state_integrators
from .modes import TARGET_POINTS, handling, modes
from .reference import DAMPERS, STATE, Controls, Reference
from .trim import trim


def reference_flight(ref: Reference, x0, trim_controls: Controls, inputs: dict, t) -> np.ndarray:
    """The reference flown through ``inputs`` (added to the trim controls), sampled at times t.

    Returns X of shape (len(t), n), its columns in the order of ``ref.states``
    (the ten of :data:`.STATE`, then the augmentation's if it has dampers in).
    Integrated piecewise between the inputs' corners, so that no step in a
    control is smeared by the adaptive solver; inside each piece the controls
    are evaluated just inside it.
    """
    from scipy.integrate import solve_ivp

    shapes = {name: signal_function(sig) for name, sig in inputs.items()}

    def u(tt):
        return replace(trim_controls, **{name: getattr(trim_controls, name) + f(tt) for name, f in shapes.items()})

    breaks = sorted({c for sig in inputs.values() for c in corners(sig) if 0 < c < t[-1]})
    edges = [0.0] + breaks + [float(t[-1])]
    X = np.zeros((len(t), len(x0)))
    x = np.asarray(x0, float)
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (t >= a - 1e-12) & (t <= b + 1e-12)
        te = np.union1d(t[sel], [b])
        sol = solve_ivp(lambda tt, y: ref.derivatives(y, u(min(max(tt, a + 1e-9), b - 1e-9))), (a, b), x,
                        method="DOP853", rtol=1e-11, atol=1e-10, t_eval=te)
        X[sel] = sol.y.T[np.isin(te, t[sel])]
        x = sol.y[:, -1]
    return X


def agreement(flight, ref: Reference | None = None) -> dict:
    """``{state: volts}``: each recorded integrator's largest difference from the reference flown alike.

    ``flight`` is a :class:`~arrow_analog.flight.scenario.Flight`; the
    reference gets the flight's dampers (the augmentation's states are
    compared too when any is in); states whose integrator's net was not
    recorded are left out.
    """
    ref = (ref or Reference()).variant(dampers=flight.scenario.dampers)
    rec = flight.recording
    start = flight.start if flight.start is not None else flight.trim.state
    X = reference_flight(ref, ref.full_state(start, flight.trim.controls), flight.trim.controls,
                         flight.scenario.inputs, rec.t)
    integrators = state_integrators(flight.machine.patch, ref.states)
    out = {}
    for j, name in enumerate(ref.states):
        _, net = integrators[name]
        if net in rec.nets:
            out[name] = float(np.max(np.abs(rec.volts(net) - flight.machine.net(net).scale * X[:, j])))
    return out


# --------------------------------------------------------------------------- the 1958 equations against the full ones
#: the doublets flown to compare the equations: 1 deg of elevator, 2 deg of rudder (the scenarios' inputs)
DOUBLETS = {"elevator": {"de": {"doublet": {"t": 1.0, "width": 1.0, "v": 1.0}}},
            "rudder": {"dr": {"doublet": {"t": 1.0, "width": 1.0, "v": 2.0}}}}
#: the states whose responses are compared, for each doublet
RESPONSES = {"elevator": ("alpha", "q", "theta", "V", "h"), "rudder": ("beta", "p", "r", "phi", "psi")}


@dataclass(frozen=True)
class EquationsCost:
    """What sheet 1's simplifications cost at one trim point: trims, modes and doublet responses of both.

    ``peaks[(doublet, state)]`` is (the 1958 response's largest excursion from
    its trim, the largest difference of the full equations' from it), each
    response taken about its own trim, over ``t_end`` seconds.
    """

    mach: float
    alt: float
    trim_1958: object
    trim_full: object
    modes_1958: list
    modes_full: list
    peaks: dict


def compare_equations(points=None, dampers=DAMPERS, ref: Reference | None = None, t_end: float = 20.0,
                      progress=None) -> list[EquationsCost]:
    """The reference with sheet 1's equations against ``equations: full``, at each (Mach, ft) of ``points``.

    Each is trimmed on its own, linearized (its modes) and flown through the
    doublets of :data:`DOUBLETS` with ``dampers`` in (all by default: the
    aircraft as it flew; without them it diverges past M 2, and the doublets'
    differences are those of two divergences).
    """
    base = (ref or Reference()).variant(dampers=dampers)
    pair = {"1958": base.variant(equations="1958"), "full": base.variant(equations="full")}
    points = TARGET_POINTS if points is None else points
    t = np.linspace(0.0, t_end, int(round(t_end / 0.05)) + 1)
    rows = []
    for k, (mach, alt) in enumerate(points):
        trims = {eq: trim(mach, alt, r) for eq, r in pair.items()}
        ms = {eq: modes(r, trims[eq]) for eq, r in pair.items()}
        peaks = {}
        for name, inputs in DOUBLETS.items():
            resp = {}
            for eq, r in pair.items():
                tr = trims[eq]
                x0 = r.full_state(tr.state, tr.controls)
                resp[eq] = reference_flight(r, x0, tr.controls, inputs, t)[:, :len(STATE)] - tr.state
            for state in RESPONSES[name]:
                j = STATE.index(state)
                peaks[(name, state)] = (float(np.max(np.abs(resp["1958"][:, j]))),
                                        float(np.max(np.abs(resp["full"][:, j] - resp["1958"][:, j]))))
        rows.append(EquationsCost(mach, alt, trims["1958"], trims["full"], ms["1958"], ms["full"], peaks))
        if progress:
            progress(k + 1, len(points))
    return rows


_UNITS = {"alpha": "°", "q": "°/s", "theta": "°", "V": "ft/s", "h": "ft", "beta": "°", "p": "°/s", "r": "°/s",
          "phi": "°", "psi": "°"}
_SYMBOLS = {"alpha": "α", "q": "q", "theta": "θ", "V": "V", "h": "h", "beta": "β", "p": "p", "r": "r", "phi": "φ",
            "psi": "ψ"}


def equations_table(rows) -> str:
    """The comparison as two text tables: trims and modes, then the doublets' peak differences.

    Each cell of the first is "1958 / full"; each of the second is the
    largest difference of the full equations' response from the 1958 one,
    with the 1958 response's own largest excursion after it in brackets.
    """
    def pt(row):
        return f"M {row.mach:g}, {row.alt / 1000:g}k ft"

    head = ("point", "trim α °", "trim δe °", "short period", "Dutch roll", "roll", "spiral")
    lines = ["trims and modes, 1958 / full:",
             f"  {head[0]:<15}{head[1]:<17}{head[2]:<17}{head[3]:<23}{head[4]:<23}{head[5]:<19}{head[6]}"]
    for row in rows:
        a, b = row.trim_1958, row.trim_full
        h58, hfull = handling(row.modes_1958).text(), handling(row.modes_full).text()
        cells = [f"{a.alpha:.3f} / {b.alpha:.3f}", f"{a.de:.3f} / {b.de:.3f}"]
        for k in ("short period", "Dutch roll", "roll", "spiral"):
            first, second = h58[k], hfull[k]
            if first[:2] in ("ζ ", "τ ") and second[:2] == first[:2]:
                second = second[2:]                     # "ζ 0.703 / 0.702"
            cells.append(f"{first} / {second}")
        lines.append(f"  {pt(row):<15}{cells[0]:<17}{cells[1]:<17}{cells[2]:<23}{cells[3]:<23}{cells[4]:<19}{cells[5]}")
    for name in DOUBLETS:
        states = RESPONSES[name]
        lines.append(f"{name} doublet, the largest difference full - 1958 [the 1958 response's largest excursion]:")
        lines.append(f"  {'point':<15}" + "".join(f"{_SYMBOLS[st] + ' ' + _UNITS[st]:<20}" for st in states))
        for row in rows:
            cells = [f"{row.peaks[(name, st)][1]:.2g} [{row.peaks[(name, st)][0]:.3g}]" for st in states]
            lines.append(f"  {pt(row):<15}" + "".join(f"{c:<20}" for c in cells))
    return "\n".join(line.rstrip() for line in lines)
