"""The patch graph compiled to flat arrays: what the kernel runs.

:func:`compile_patch` lays the validated patch out as a :class:`Arrays`
namedtuple of numpy arrays (the kernel's only argument besides its work
space) and keeps, in :class:`Program`, the names that map back to them:
net indices, block indices, parameter slots, integrator states.

Per block ``i`` (what the bookkeeping needs: states, overloads, parameters):

=========  ===========================================================
``op``     the kind's opcode (:mod:`arrow_analog.elements`)
``out``    output net index
``in0``    first term of the block's inputs in ``in_net``/``in_gain``
``in1``    one past its last term
``p0``     first parameter slot in ``par`` (the kind's params, in order,
           then derived slots: a pot's loaded fraction, a card's β)
``st``     state index (integrator; servo position, velocity), or -1
``aux``    table start (card, input), control net (integrator)
``aux2``   table length (card, input), control mode (integrator)
=========  ===========================================================

The *patch program* ``code`` is what the kernel reads at every evaluation:
one record per block, in the order the blocks settle, ``op | n << 8, out,
p0, block, aux, aux2`` followed by the block's n input nets (a card's or
resolver's shaft last; a resolver's second output in ``aux``).  The gains of
summing inputs follow one another in ``gain``.  A loop's body lies between
a LOOP_OPEN and a LOOP_CLOSE record whose ``aux`` is the loop's number j;
its tear variables (the high-gain amplifiers) are
``loop_tear[lt0[j]:lt0[j+1]]``.

``commit_run`` = ``(pc0, pc1, pf0)`` is the whole patch, settled at each
step's commit (what is recorded and checked for overload).  ``stage_run``,
read at the other stages of a Runge–Kutta step, holds only the blocks that
the integrators and servos depend on (:func:`derivative_cone`); its records
follow the whole program's in ``code``.  A block that feeds only a recorder
trace or a voltmeter is not evaluated between commits, where nothing reads
it.
"""
from __future__ import annotations

import math
from collections import namedtuple
from dataclasses import dataclass

import networkx as nx
import numpy as np

from . import elements as E
from .graph import algebraic_graph, evaluation_order, net_of, patch_graph, validate
from .netlist import Patch, PatchError, Problem
from .signals import signal_points, signal_problem, sine_parameters

Arrays = namedtuple("Arrays", [
    "op", "out", "in0", "in1", "p0", "st", "aux", "aux2",
    "in_net", "in_gain", "par", "tab_x", "tab_y",
    "code", "gain", "commit_run", "stage_run", "loop_tear", "lt0",
    "integ", "servos", "amps", "amp_int",
])

#: ints in a record's header in ``code``: op | n << 8, out, p0, block, aux, aux2 (then n input nets)
HDR = 6
#: "none" in ``code``, whose entries are unsigned (an unsigned index needs no wrap-around test)
NONE = 0xFFFFFFFF
#: the records around a loop's body in ``code`` (``aux`` = the loop's number); not element kinds
LOOP_OPEN, LOOP_CLOSE = 254, 255

OP, HOLD, IC = 0, 1, 2
MODES = {"OP": OP, "HOLD": HOLD, "IC": IC}


@dataclass
class Program:
    """A compiled patch: the kernel's arrays and the names behind every index."""

    arrays: Arrays
    patch: Patch
    net_index: dict          # net name -> index into the signal vector
    net_names: list
    block_index: dict        # block name -> row
    block_names: list
    state_of: dict           # integrator/servo name -> first state index
    n_states: int
    x0: np.ndarray           # initial state (integrator ICs, servo positions)
    loops: list              # [(body names, tear names)]
    order_names: list

    def param_slot(self, block: str, param: str) -> int:
        """The ``par`` index of ``block.param``; KeyError with a clear message if none."""
        if block not in self.block_index:
            raise KeyError(f"no block {block!r}")
        b = self.patch.blocks[block]
        if param not in b.kind.param_index:
            have = ", ".join(p.name for p in b.kind.params) or "none"
            raise KeyError(f"{block} ({b.kind.name}) has no parameter {param!r} (it has: {have})")
        return int(self.arrays.p0[self.block_index[block]]) + b.kind.param_index[param]

    def set_param(self, par: np.ndarray, block: str, param: str, value: float) -> None:
        """Set ``block.param`` in a parameter vector, checking its range and derived slots."""
        b = self.patch.blocks.get(block)
        slot = self.param_slot(block, param)
        p = b.kind.param(param)
        if not p.lo <= value <= p.hi:
            raise ValueError(f"{block}.{param} = {value:g} is outside [{p.lo:g}, {p.hi:g}]")
        par[slot] = value
        _derive(b, par, int(self.arrays.p0[self.block_index[block]]), self)

    def initial_state(self, par: np.ndarray) -> np.ndarray:
        """Integrator states at their ICs (under ``par``), servos at rest at 0."""
        x = self.x0.copy()
        a = self.arrays
        for i in a.integ:
            x[a.st[i]] = par[a.p0[i]]
        return x


def compile_patch(patch: Patch, cards=None, inputs: dict | None = None) -> Program:
    """Validate the patch and lay it out as arrays.

    ``cards`` is a ``{number: Card}`` set for blocks that take ``card: N``;
    when None and the patch needs one, the patch's ``card_set`` (default
    ``cg29``) is loaded.  ``inputs`` is an overlay on the patch's input
    elements, ``{block: {"signal": ..., "units": "volts" | "eng"}}`` (a
    scenario's pilot inputs, say): the patch itself is not changed.
    Raises :class:`PatchError` with every problem.
    """
    g = patch_graph(patch)
    validate(g)
    overlay = dict(inputs or {})
    _check_overlay(patch, overlay)
    if cards is None and any("card" in b.options for b in patch.blocks.values()):
        from .cards import load_cards
        cards = load_cards(patch.card_set or "cg29")
    order = evaluation_order(g)

    # nets: built-ins first, then every other net in name order
    for b in patch.blocks.values():
        for net in b.outs.values():
            net_of(patch, net)
    net_names = list(E.BUILTIN_NETS) + sorted(n for n in patch.nets if n not in E.BUILTIN_NETS)
    net_index = {n: i for i, n in enumerate(net_names)}
    block_names = list(patch.blocks)
    block_index = {n: i for i, n in enumerate(block_names)}
    nb = len(block_names)

    cols = {c: np.full(nb, -1, dtype=np.int64) for c in
            ("op", "out", "out2", "in0", "in1", "p0", "shaft", "st", "aux", "aux2")}
    in_net, in_gain, par, tab_x, tab_y = [], [], [], [], []
    state_of, x0 = {}, []
    problems = []

    for i, name in enumerate(block_names):
        b = patch.blocks[name]
        k = b.kind
        cols["op"][i] = k.opcode
        outs = [b.outs[p.name] for p in k.outputs]
        cols["out"][i] = net_index[outs[0]] if outs else -1
        if len(outs) > 1:
            cols["out2"][i] = net_index[outs[1]]
        if b.servo is not None:
            cols["shaft"][i] = net_index[patch.blocks[b.servo].outs["out"]]
        # inputs: sum terms, then single-net ports in the kind's order
        cols["in0"][i] = len(in_net)
        for port in k.inputs:
            if port.kind == "sum":
                for net, gain in b.sums.get(port.name, ()):
                    in_net.append(net_index[net])
                    in_gain.append(gain)
            elif port.kind == "servo" and k.opcode == E.MULTIPLIER:
                if b.servo is not None:
                    in_net.append(int(cols["shaft"][i]))
                    in_gain.append(1.0)
            elif port.kind == "net" and port.name != "control":
                if port.name in b.nets:
                    in_net.append(net_index[b.nets[port.name]])
                    in_gain.append(1.0)
                elif k.opcode == E.RESOLVER and port.name == "y":
                    in_net.append(net_index["gnd"])
                    in_gain.append(1.0)
        cols["in1"][i] = len(in_net)
        # parameters, then derived slots
        cols["p0"][i] = len(par)
        par.extend(b.params[p.name] for p in k.params)
        if k.opcode == E.POT:
            par.append(0.0)      # loaded fraction
        elif k.opcode == E.CARD:
            par.append(0.0)      # β of the loading law (0: ideal)
        elif k.opcode == E.INPUT:
            opts = {**b.options, **overlay.get(name, {})}
            sig = opts["signal"]
            scale = patch.nets[b.outs["out"]].scale if opts.get("units") == "eng" else 1.0
            if "sine" in sig:
                par.extend(sine_parameters(sig, scale))
            else:
                pts = signal_points(sig, scale)
                cols["aux"][i], cols["aux2"][i] = len(tab_x), len(pts)
                tab_x.extend(p[0] for p in pts)
                tab_y.extend(p[1] for p in pts)
        if k.opcode == E.CARD:
            taps, fracs, prob = _card_table(b, patch, cards)
            if prob:
                problems.append(Problem(b.file, b.line, b.name, prob))
                continue
            cols["aux"][i], cols["aux2"][i] = len(tab_x), len(taps)
            tab_x.extend(taps)
            tab_y.extend(fracs)
        # states
        if k.opcode == E.INTEGRATOR:
            cols["st"][i] = len(x0)
            state_of[name] = len(x0)
            x0.append(b.params["ic"])
            if "control" in b.nets:
                cols["aux"][i] = net_index[b.nets["control"]]
                cols["aux2"][i] = MODES[b.options.get("control_mode", "HOLD")]
        elif k.opcode == E.SERVO and b.params["wn"] > 0:
            cols["st"][i] = len(x0)
            state_of[name] = len(x0)
            x0.extend([0.0, 0.0])
    if problems:
        raise PatchError(problems)

    # the patch program: one record per block in the order they settle;
    # stateful blocks are set from their state, not evaluated
    code, gains, tears, lt0, loops, order_names = [], [], [], [0], [], []

    def emit(i):
        """Append block i's record: header, input nets; its summing gains to ``gains``."""
        k0, k1 = int(cols["in0"][i]), int(cols["in1"][i])
        aux, aux2 = int(cols["aux"][i]), int(cols["aux2"][i])
        nets = [int(n) for n in in_net[k0:k1]]
        op = int(cols["op"][i])
        if op in (E.CARD, E.RESOLVER):
            nets.append(int(cols["shaft"][i]))
        if op == E.RESOLVER:
            aux = int(cols["out2"][i])
        if op in (E.SUMMER, E.SERVO, E.HIGHGAIN):
            gains.extend(in_gain[k0:k1])
        code.extend([op | (len(nets) << 8), int(cols["out"][i]), int(cols["p0"][i]), i, aux, aux2] + nets)

    def emit_program(keep):
        """The records of the blocks (and loops) ``keep`` admits, in order; returns (pc0, pc1, pf0)."""
        pc0, pf0, j = len(code), len(gains), 0
        for item in order:
            if isinstance(item, tuple):
                if keep(item[1][0]):     # a loop lies wholly in the cone or wholly outside it
                    code.extend([LOOP_OPEN, -1, -1, -1, j, 0])
                    for n in item[1]:
                        emit(block_index[n])
                    code.extend([LOOP_CLOSE, -1, -1, -1, j, 0])
                j += 1
            elif not g.nodes[item]["stateful"] and keep(item):
                emit(block_index[item])
        return (pc0, len(code), pf0)

    for item in order:
        if isinstance(item, tuple):
            _, names, tear_names = item
            tears.extend(block_index[n] for n in tear_names)
            lt0.append(len(tears))
            loops.append((names, tear_names))
            order_names.append(("loop", names, tear_names))
        elif not g.nodes[item]["stateful"]:
            order_names.append(item)
    commit_run = emit_program(lambda name: True)
    cone = derivative_cone(g)
    stage_run = emit_program(lambda name: name in cone)

    amps = [i for i, n in enumerate(block_names) if patch.blocks[n].kind.amplifier]
    i64 = lambda xs: np.asarray(xs, dtype=np.int64)  # noqa: E731
    f64 = lambda xs: np.asarray(xs, dtype=np.float64)  # noqa: E731
    u32 = lambda xs: np.asarray(xs, dtype=np.uint32)  # noqa: E731  (indices that are never "none")
    servos = [i for i in range(nb) if cols["op"][i] == E.SERVO and cols["st"][i] >= 0]
    for c in ("out", "in0", "in1", "p0", "st"):
        cols[c] = u32([v if v >= 0 else NONE for v in cols[c]])
    arrays = Arrays(
        **{c: v for c, v in cols.items() if c not in ("shaft", "out2")},
        in_net=u32(in_net), in_gain=f64(in_gain), par=f64(par), tab_x=f64(tab_x), tab_y=f64(tab_y),
        code=np.asarray([c if c >= 0 else NONE for c in code], dtype=np.uint32), gain=f64(gains),
        commit_run=i64(commit_run), stage_run=i64(stage_run), loop_tear=i64(tears), lt0=i64(lt0),
        integ=u32([i for i in range(nb) if cols["op"][i] == E.INTEGRATOR]),
        servos=u32(servos),
        amps=u32(amps),
        amp_int=i64([1 if cols["op"][i] == E.INTEGRATOR else 0 for i in amps]),
    )
    prog = Program(arrays=arrays, patch=patch, net_index=net_index, net_names=net_names,
                   block_index=block_index, block_names=block_names, state_of=state_of,
                   n_states=len(x0), x0=f64(x0), loops=loops, order_names=order_names)
    for name in block_names:
        b = patch.blocks[name]
        _derive(b, arrays.par, int(arrays.p0[block_index[name]]), prog)
    return prog


def _check_overlay(patch: Patch, overlay: dict) -> None:
    problems = []
    for name, opts in overlay.items():
        b = patch.blocks.get(name)
        if b is None or b.kind.opcode != E.INPUT:
            what = "no such block" if b is None else f"a {b.kind.name}, not an input"
            problems.append(Problem(patch.files[0] if patch.files else "<patch>", None, name,
                                    f"an input signal is given for {name}, but it is {what}"))
            continue
        unknown = set(opts) - {"signal", "units"}
        prob = signal_problem(opts.get("signal", b.options.get("signal")))
        if unknown:
            prob = f"an input overlay takes signal and units, not {sorted(unknown)[0]!r}"
        elif opts.get("units", "volts") not in ("volts", "eng"):
            prob = f"units must be volts or eng, not {opts['units']!r}"
        if prob:
            problems.append(Problem(b.file, b.line, name, prob))
    if problems:
        raise PatchError(problems)


def derivative_cone(g) -> set:
    """The algebraic blocks that the integrators' and servos' inputs depend on.

    Between commits a Runge–Kutta stage needs only the state derivatives,
    so only these blocks are evaluated there.

    >>> from arrow_analog.netlist import loads
    >>> from arrow_analog.graph import patch_graph
    >>> g = patch_graph(loads('''
    ... blocks:
    ...   - {name: I1, kind: integrator, in: {s: 1}, out: x}
    ...   - {name: A1, kind: summer, in: {x: 1}, out: s}
    ...   - {name: A2, kind: summer, in: {x: 1}, out: display}
    ... '''))
    >>> sorted(derivative_cone(g))
    ['A1']
    """
    h = algebraic_graph(g)
    cone = set()
    for n, d in g.nodes(data=True):
        if d["stateful"]:
            cone |= nx.ancestors(h, n)
    return {n for n in cone if not g.nodes[n]["stateful"]}


def _card_table(b, patch: Patch, cards):
    """Tap positions (shaft volts) and fractions of a card block, or a problem."""
    shaft_net = patch.nets[patch.blocks[b.servo].outs["out"]]
    if "card" in b.options:
        n = b.options["card"]
        card = (cards or {}).get(n)
        if card is None:
            return None, None, f"card {n} is not in the card set"
        if card.blank:
            return None, None, f"card {n} is blank in the card set"
        taps, fracs = list(card.taps), list(card.fractions)
    else:
        taps, fracs = b.options["taps"], b.options["values"]
    volts = [float(t) * shaft_net.scale for t in taps]
    if shaft_net.scale < 0:       # a shaft scaled negatively turns the other way
        volts, fracs = volts[::-1], fracs[::-1]
    if any(not -1.0 - 1e-12 <= f <= 1.0 + 1e-12 for f in fracs):
        return None, None, "a tap fraction lies outside ±1"
    return volts, [float(f) for f in fracs], None


def _load_beta(b, prog: Program, par, p0) -> float:
    """β = load / r_pot of a pot or card, the load found from the patch when not given."""
    k = b.kind
    r_pot = par[p0 + k.param_index["r_pot"]]
    if r_pot <= 0.0:
        return math.inf
    load = par[p0 + k.param_index["load"]]
    if load <= 0.0:
        # the amplifier inputs this output feeds, in parallel (gain N = 1/R for R_f = 1 MΩ)
        net = b.outs["out"]
        conductance = 0.0
        for other in prog.patch.blocks.values():
            if other.kind.opcode in (E.SUMMER, E.INTEGRATOR, E.HIGHGAIN):
                rf = other.params.get("rf", 1.0)
                c = other.params.get("c", 1.0)
                per_r = rf if other.kind.opcode == E.SUMMER else (1.0 / c if other.kind.opcode == E.INTEGRATOR else 1.0)
                conductance += sum(abs(gn) / per_r for n, gn in other.sums.get("in", ()) if n == net)
        if conductance == 0.0:
            return math.inf
        load = 1.0 / conductance
    return load / r_pot


def _derive(b, par, p0, prog: Program) -> None:
    """Fill a block's derived parameter slots from its parameters."""
    k = b.kind
    if k.opcode == E.POT:
        beta = _load_beta(b, prog, par, p0)
        par[p0 + len(k.params)] = E.loaded_fraction(par[p0], beta)
    elif k.opcode == E.CARD:
        beta = _load_beta(b, prog, par, p0)
        par[p0 + len(k.params)] = 0.0 if math.isinf(beta) else beta


def build(path_or_patch, cards=None) -> Program:
    """Load (if a path) and compile."""
    from .netlist import load_patch
    patch = path_or_patch if isinstance(path_or_patch, Patch) else load_patch(path_or_patch)
    return compile_patch(patch, cards)
