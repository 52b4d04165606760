"""The Arrow patch (``patches/arrow/``) as the reference sees it: its state and control maps, its settings.

The patch says itself which net carries each state and control: every net
declares its ``quantity``.  The integrator whose output net's quantity is
``alpha`` is the α state; the ``input`` block whose output net's quantity is
``de`` is the elevator.  :func:`state_integrators` and :func:`control_inputs`
read those maps off a loaded patch, so nothing here restates the sheets.

>>> from arrow_analog.netlist import load_patch
>>> patch = load_patch(PATCH)
>>> state_integrators(patch)["alpha"], control_inputs(patch)["de"]
(('I_A', '2a'), ('DE', '2de'))
"""
from __future__ import annotations

import os

from ..errors import PatchError, Problem
from ..machine import load
from ..resources import data_path
from .reference import CONTROLS, STATE, Controls

#: the Arrow patch shipped with the package: 13 sheets
PATCH = data_path("patches", "arrow")

#: the nets a scenario records when it names none: α, q, θ, V, h and the normal load factor
DEFAULT_RECORD = ["2a", "2q", "2th", "-V/50", "h/800", "10nz"]


def load_arrow(path=PATCH):
    """The Arrow patch (or another patch of the same nets), loaded as a machine."""
    return load(path)


def state_integrators(patch) -> dict:
    """``{state: (integrator, its output net)}`` for each state of the reference, in :data:`.STATE` order.

    Found by quantity: the integrator driving the net whose ``quantity`` is
    the state's name.  Raises :class:`PatchError` if a state has no such
    integrator, or more than one.
    """
    return _blocks_by_quantity(patch, STATE, "integrator", "state")


def control_inputs(patch) -> dict:
    """``{control: (input block, its output net)}`` for each control, in :data:`.CONTROLS` order.

    Found by quantity: the ``input`` block driving the net whose ``quantity``
    is the control's name.  Raises :class:`PatchError` if a control has no
    such block, or more than one.
    """
    return _blocks_by_quantity(patch, CONTROLS, "input", "control")


def _blocks_by_quantity(patch, names, kind: str, what: str) -> dict:
    found = {name: [] for name in names}
    for b in patch.blocks.values():
        if b.kind.name != kind or "out" not in b.outs:
            continue
        net = patch.nets[b.outs["out"]]
        if net.quantity in found:
            found[net.quantity].append(b)
    problems = []
    for name, blocks in found.items():
        if not blocks:
            problems.append(Problem(_where(patch), None, None,
                                    f"no {kind} drives a net of quantity {name!r}: "
                                    f"the reference's {what} {name} has no place on this patch"))
        for b in blocks[1:]:
            first = blocks[0]
            problems.append(patch.problem(b.name, f"drives {b.outs['out']} (quantity {name!r}), and so does "
                                                  f"{first.name} at {first.where} ({first.outs['out']}): "
                                                  f"the {what} {name} must have one {kind}"))
    if problems:
        raise PatchError(problems)
    return {name: (blocks[0].name, blocks[0].outs["out"]) for name, blocks in found.items()}


def _where(patch) -> str:
    """The patch's file, or the folder of its sheets."""
    if len(patch.files) == 1:
        return str(patch.files[0])
    return os.path.commonpath([str(f) for f in patch.files]) if patch.files else "<patch>"


def settings(machine, x, u: Controls) -> dict:
    """``{BLOCK.PARAM: value}`` that put the patch at state x (its integrators' ICs) and controls u.

    The ICs come first, in :data:`.STATE` order, then the control inputs'
    offsets; each in volts, by its net's scale.
    """
    out = {}
    integrators = state_integrators(machine.patch)
    for name, value in zip(STATE, x):
        block, net = integrators[name]
        out[f"{block}.ic"] = machine.net(net).scale * float(value)
    for name, (block, net) in control_inputs(machine.patch).items():
        out[f"{block}.offset"] = machine.net(net).scale * float(getattr(u, name))
    return out
