"""The scaling survey: each amplifier's peak voltage over the envelope runs.

The patch is flown through each input from each trim point of the envelope
runs; an amplifier that overloads is badly scaled one way, one that never
leaves a few volts the other (its noise and drift would be large against its
signal).
"""
from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np

from .arrow import PATCH
from .reference import Reference
from .scenario import Scenario, fly

#: the envelope runs: the trim points (Mach, ft), and the inputs flown from each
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


def scaling_survey(points=ENVELOPE_POINTS, inputs=ENVELOPE_INPUTS, t_end=30.0, progress=False) -> list[Peak]:
    """Each amplifier's peak |V| over the envelope runs (every input from every trim point), by sheet."""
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
    """A row per amplifier; those that overloaded or stayed under ``low`` volts flagged."""
    flagged = [p for p in survey if p.overloaded or p.peak < low]
    rows = [f"scaling: {len(survey)} amplifiers over the envelope runs; "
            f"{sum(p.overloaded for p in survey)} overloaded, {sum(p.peak < low for p in survey)} under {low:g} V",
            f"  {'block':<12}{'kind':<12}{'sheet':<7}{'peak |V|':>9}  flag"]
    for p in survey:
        flag = "OVERLOAD" if p.overloaded else (f"< {low:g} V" if p.peak < low else "")
        rows.append(f"  {p.block:<12}{p.kind:<12}{p.sheet:<7}{p.peak:>9.3f}  {flag}")
    rows.append(f"flagged: {', '.join(p.block for p in flagged) or 'none'}")
    return "\n".join(rows)
