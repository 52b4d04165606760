"""The reference flown through a scenario's inputs, and its agreement with the patch's run.

:func:`reference_flight` integrates the engineering reference through the
same pilot inputs the patch flew (the inputs evaluated by
:func:`~arrow_analog.signals.signal_function`, with the kernel's meaning);
:func:`agreement` reads each integrator of the patch's recording against it,
in machine volts.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..signals import corners, signal_function
from .arrow import state_integrators
from .reference import Controls, Reference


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
