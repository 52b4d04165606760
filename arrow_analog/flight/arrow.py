"""The Arrow patch (``patches/arrow/``) tied to the engineering reference: trim settings, static check.

The patch's integrators and controls are named once here: which net carries
each state of the reference, and which block sets each control.

>>> INTEGRATORS["alpha"]
('I_A', '2a')
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .reference import STATE, Controls, Reference

PATCH = Path(__file__).resolve().parent.parent.parent / "patches" / "arrow"

#: reference state -> (integrator, its output net)
INTEGRATORS = {"V": ("I_V", "-V/50"), "alpha": ("I_A", "2a"), "beta": ("I_B", "2b"), "p": ("I_P", "p/4"),
               "q": ("I_Q", "2q"), "r": ("I_R", "r"), "phi": ("I_PH", "phi/2"), "theta": ("I_TH", "2th"),
               "psi": ("I_PS", "psi/2"), "h": ("I_H", "h/800")}
#: control -> (input block, its output net)
CONTROLS = {"de": ("DE", "2de"), "da": ("DA", "2da"), "dr": ("DR", "2dr"), "pla": ("PLA", "50pla")}


def load_arrow(path=PATCH):
    from ..machine import load
    return load(path)


def settings(machine, x, u: Controls) -> dict:
    """``{BLOCK.PARAM: value}`` that put the patch at state x (its integrators' ICs) and controls u."""
    out = {}
    for name, value in zip(STATE, x):
        block, net = INTEGRATORS[name]
        if block in machine.patch.blocks:
            out[f"{block}.ic"] = machine.net(net).scale * float(value)
    for name in CONTROLS:
        block, net = CONTROLS[name]
        if block in machine.patch.blocks:
            out[f"{block}.offset"] = machine.net(net).scale * float(getattr(u, name))
    return out


@dataclass(frozen=True)
class Reading:
    net: str
    quantity: str
    expected: float     # V, from the reference
    read: float         # V, the patch in IC mode

    @property
    def error(self) -> float:
        return self.read - self.expected


def static_check(machine, x, u: Controls, ref: Reference | None = None):
    """Every net whose quantity the reference computes: what it should read and what it reads.

    The operator's static check: the patch is held in IC mode at state x, and
    each amplifier's voltage is compared with the value its scale gives the
    reference's quantity.  Returns the readings, largest error first.
    """
    ref = ref or Reference()
    expect = ref.signals(x, u)
    volts = machine.settle("IC", set=settings(machine, x, u))
    readings = []
    for name in machine.nets:
        net = machine.patch.nets[name]
        if net.quantity in expect:
            readings.append(Reading(name, net.quantity, net.scale * expect[net.quantity], volts[name]))
    return sorted(readings, key=lambda r: -abs(r.error))


def check_report(readings, tol: float = 0.1) -> str:
    bad = [r for r in readings if abs(r.error) > tol]
    rows = [f"static check: {len(readings)} nets read against the reference; "
            f"{len(bad)} differ by more than {tol:g} V"]
    for r in bad:
        rows.append(f"  {r.net:<14}{r.quantity:<28} expected {r.expected:>10.4f} V  reads {r.read:>10.4f} V"
                    f"  ({r.error:+.4f})")
    return "\n".join(rows)


def control_history(trim_controls: Controls, inputs: dict):
    """(u(t), breakpoints): the scenario's inputs, in engineering units, about the trim controls."""
    from ..signals import signal_points
    tables = {}
    breaks = set()
    for name, sig in inputs.items():
        pts = signal_points(sig)
        if pts is None:          # a sine: smooth, no breakpoints
            (_, s), = sig.items()
            tables[name] = ("sine", s)
        else:
            tables[name] = ("table", np.array(pts))
            breaks.update(p[0] for p in pts)

    def value(name, t):
        kind, data = tables[name]
        if kind == "sine":
            return (data.get("amplitude", 1.0) * np.sin(2 * np.pi * data.get("freq_hz", 1.0) * t
                                                          + np.radians(data.get("phase_deg", 0.0)))
                    + data.get("offset", 0.0))
        ts, vs = data[:, 0], data[:, 1]
        j = np.searchsorted(ts, t, side="right") - 1       # a repeated time is a jump: the later point holds
        if j < 0:
            return vs[0]
        if j >= len(ts) - 1:
            return vs[-1]
        return vs[j] + (vs[j + 1] - vs[j]) * (t - ts[j]) / (ts[j + 1] - ts[j])

    def u(t):
        return Controls(**{n: getattr(trim_controls, n) + (value(n, t) if n in tables else 0.0)
                           for n in ("de", "da", "dr", "pla")})
    return u, sorted(b for b in breaks if b > 0)


def reference_flight(ref: Reference, x0, trim_controls: Controls, inputs: dict, t):
    """The reference flown through the same inputs, sampled at times t.

    Integrated piecewise between the inputs' corners, so that no step in a
    control is smeared by the adaptive solver; inside each piece the controls
    are evaluated just inside it.
    """
    from scipy.integrate import solve_ivp
    u, breaks = control_history(trim_controls, inputs)
    edges = [0.0] + [b for b in breaks if b < t[-1]] + [float(t[-1])]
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
    """Each integrator's largest difference, in machine volts, between the patch's run and the reference."""
    ref = ref or Reference()
    rec = flight.recording
    start = flight.start if flight.start is not None else flight.trim.state
    X = reference_flight(ref, start, flight.trim.controls, flight.scenario.inputs, rec.t)
    out = {}
    for j, name in enumerate(STATE):
        _, net = INTEGRATORS[name]
        if net in rec.nets and INTEGRATORS[name][0] in flight.machine.patch.blocks:
            out[name] = float(np.max(np.abs(rec.volts(net) - flight.machine.net(net).scale * X[:, j])))
    return out


#: the envelope runs of the issue: trim points and the inputs flown from each
ENVELOPE_POINTS = ((0.3, 5000.0), (0.9, 30000.0), (1.5, 40000.0))
ENVELOPE_INPUTS = {"1 deg elevator doublet": {"de": {"doublet": {"t": 1.0, "width": 1.0, "v": 1.0}}},
                   "2 deg rudder doublet": {"dr": {"doublet": {"t": 1.0, "width": 1.0, "v": 2.0}}}}


@dataclass(frozen=True)
class Peak:
    block: str
    kind: str
    sheet: str
    peak: float          # V, over every run
    overloaded: bool


def scaling_survey(points=ENVELOPE_POINTS, inputs=ENVELOPE_INPUTS, t_end=30.0, progress=False):
    """Each amplifier's peak |V| over the envelope runs (every input from every trim point)."""
    import sys
    from ..scenario import Scenario, fly
    ref = Reference()
    peaks, over = {}, set()
    runs = [(p, name, inp) for p in points for name, inp in inputs.items()]
    machine = None
    for k, ((mach, alt), _name, inp) in enumerate(runs):
        flight = fly(Scenario(name="survey", patch=PATCH, mach=mach, alt=alt, inputs=inp, t_end=t_end,
                              record=None, every=10), ref)
        machine, rec = flight.machine, flight.recording
        for b in machine.amplifiers():
            net = machine.patch.blocks[b].outs["out"]
            peaks[b] = max(peaks.get(b, 0.0), float(np.max(np.abs(rec.volts(net)))))
        over.update(o.element for o in rec.overloads)
        if progress:
            sys.stderr.write(f"\r  scaling: {k + 1}/{len(runs)} runs")
            sys.stderr.flush()
    if progress:
        sys.stderr.write("\n")
    return sorted((Peak(b, machine.patch.blocks[b].kind.name, machine.patch.blocks[b].sheet, peaks[b], b in over)
                   for b in peaks), key=lambda p: (p.sheet, p.block))


def scaling_report(survey, low: float = 5.0) -> str:
    flagged = [p for p in survey if p.overloaded or p.peak < low]
    rows = [f"scaling: {len(survey)} amplifiers over the envelope runs; "
            f"{sum(p.overloaded for p in survey)} overloaded, {sum(p.peak < low for p in survey)} under {low:g} V",
            f"  {'block':<12}{'kind':<12}{'sheet':<7}{'peak |V|':>9}  flag"]
    for p in survey:
        flag = "OVERLOAD" if p.overloaded else (f"< {low:g} V" if p.peak < low else "")
        rows.append(f"  {p.block:<12}{p.kind:<12}{p.sheet:<7}{p.peak:>9.3f}  {flag}")
    rows.append(f"flagged: {', '.join(p.block for p in flagged) or 'none'}")
    return "\n".join(rows)


def patch_modes(machine, tr, ref: Reference | None = None):
    """The modes of the patch itself, linearized about the trim (see :func:`.modes.patch_jacobian`)."""
    from .modes import modes_of, patch_jacobian
    st = settings(machine, tr.state, tr.controls)
    x = machine.program.initial_state(_params(machine, st))
    names = [n for n in STATE if INTEGRATORS[n][0] in machine.patch.blocks]
    states = [machine.program.state_of[INTEGRATORS[n][0]] for n in names]
    return modes_of(patch_jacobian(machine, x, st, states=states), names)


def _params(machine, st):
    par = machine.par.copy()
    for k, v in st.items():
        machine.set(k, v, par)
    return par
