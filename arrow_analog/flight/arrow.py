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
INTEGRATORS = {"V": ("I_V", "-V/50"), "alpha": ("I_A", "2a"), "q": ("I_Q", "2q"),
               "theta": ("I_TH", "2th"), "h": ("I_H", "h/800")}
#: control -> (input block, its output net)
CONTROLS = {"de": ("DE", "2de"), "pla": ("PLA", "50pla")}


def load_arrow(path=PATCH):
    from ..machine import load
    return load(path)


def settings(machine, x, u: Controls) -> dict:
    """``{BLOCK.PARAM: value}`` that put the patch at state x (its integrators' ICs) and controls u."""
    out = {}
    for name, value in zip(STATE, x):
        block, net = INTEGRATORS[name]
        out[f"{block}.ic"] = machine.net(net).scale * float(value)
    for name, value in (("de", u.de), ("pla", u.pla)):
        block, net = CONTROLS[name]
        out[f"{block}.offset"] = machine.net(net).scale * float(value)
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
