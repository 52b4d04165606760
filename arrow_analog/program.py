"""The patch graph compiled to flat arrays: what the kernel runs.

:func:`compile_patch` lays the validated patch out as a :class:`Arrays`
namedtuple of numpy arrays (the kernel's only argument besides its work
space) and keeps, in :class:`Program`, the names that map back to them:
net indices, block indices, parameter slots, integrator states.

Per block ``i`` (what the bookkeeping needs: states, overloads, parameters):

=========  ===========================================================
``op``     the kind's opcode (:mod:`arrow_analog.elements`)
``out``    output net index
``in0``    first of the block's record inputs in ``in_net``/``in_gain``
``in1``    one past its last
``p0``     first parameter slot in ``par``: the kind's params in order,
           then its derived slots (a pot's loaded fraction, a card's β,
           an input's sine constants), each named by the kind
           (``par[p0 + E.POT_FRACTION]``)
``st``     first state index (integrator; servo position, velocity), or none
``aux``    table start (card, input), control net (integrator), second
           output (resolver)
``aux2``   table length (card, input), control mode (integrator)
=========  ===========================================================

A block's record inputs are its kind's input ports in order: a summing
port's terms, a net port's net (or its default), a servo port's shaft.

The *patch program* ``code`` is what the kernel reads at every evaluation:
one record per block, in the order the blocks settle: a header of
:data:`HDR` words (``HDR_OPN`` = op | n << 8, ``HDR_OUT``, ``HDR_P0``,
``HDR_BLOCK``, ``HDR_AUX``, ``HDR_AUX2``) followed by the block's n input
nets.  The gains of summing inputs follow one another in ``gain``.  A loop's
body lies between a LOOP_OPEN and a LOOP_CLOSE record whose ``aux`` is the
loop's number j; its tear variables (the high-gain amplifiers) are
``loop_tear[lt0[j]:lt0[j+1]]``.

``commit_run`` = ``(pc0, pc1, pf0)`` is the whole patch, settled at each
step's commit (what is recorded and checked for overload).  ``stage_run``,
read at the other stages of a Runge–Kutta step, holds only the blocks that
the integrators and servos depend on (:func:`derivative_cone`); its records
follow the whole program's in ``code``.  A block that feeds only a recorder
trace or a voltmeter is not evaluated between commits, where nothing reads
it.

``integ`` and ``servos`` list the blocks with states the step advances;
``watch`` the blocks the overload latch watches (each kind's ``overload``)
and ``watch_kind`` what it reads in each (:data:`~arrow_analog.elements.OVERLOADS`).
"""
from __future__ import annotations

import dataclasses
import difflib
import hashlib
import math
from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from . import elements as E
from . import resources
from .cards import load_cards
from .errors import PatchError, Problem, SettingError
from .netlist import Patch, net_of

Arrays = namedtuple("Arrays", [
    "op", "out", "in0", "in1", "p0", "st", "aux", "aux2",
    "in_net", "in_gain", "par", "tab_x", "tab_y",
    "code", "gain", "commit_run", "stage_run", "loop_tear", "lt0",
    "integ", "servos", "watch", "watch_kind",
])

#: the words of a record's header in ``code``, then its n input nets
HDR_OPN, HDR_OUT, HDR_P0, HDR_BLOCK, HDR_AUX, HDR_AUX2 = range(6)
HDR = 6
#: "none" in ``code``, whose entries are unsigned (an unsigned index needs no wrap-around test)
NONE = 0xFFFFFFFF
#: the records around a loop's body in ``code`` (``aux`` = the loop's number); not element kinds
LOOP_OPEN, LOOP_CLOSE = 254, 255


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
    x0: np.ndarray           # initial state (integrator ICs, servos at rest)
    loops: list              # [(body names, tear names)]
    order_names: list
    context: "Context" = None

    def param_slot(self, block: str, param: str) -> int:
        """The ``par`` index of ``block.param``; :class:`SettingError` naming what there is if none."""
        if block not in self.block_index:
            close = difflib.get_close_matches(block, self.block_names, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise SettingError(f"no block {block!r}{hint}")
        b = self.patch.blocks[block]
        if param not in b.kind.param_index:
            have = ", ".join(p.name for p in b.kind.params) or "none"
            raise SettingError(f"{block} ({b.kind.name}) has no parameter {param!r} (it has: {have})")
        return int(self.arrays.p0[self.block_index[block]]) + b.kind.slot(param)

    def set_param(self, par: np.ndarray, block: str, param: str, value: float) -> None:
        """Set ``block.param`` in a parameter vector, checking it and refilling the derived slots."""
        slot = self.param_slot(block, param)
        b = self.patch.blocks[block]
        p = b.kind.param(param)
        if not p.settable:
            raise SettingError(f"{block}.{param} is fixed when the patch is loaded "
                               f"(it scales the input resistors); change it in the patch")
        if not math.isfinite(value):
            raise SettingError(f"{block}.{param} = {value} is not a finite number")
        if not p.lo <= value <= p.hi:
            raise SettingError(f"{block}.{param} = {value:g} is outside [{p.lo:g}, {p.hi:g}]")
        par[slot] = value
        if b.kind.derive:
            b.kind.derive(b, par, int(self.arrays.p0[self.block_index[block]]), self.context)

    def with_inputs(self, arrays: Arrays, inputs: dict) -> Arrays:
        """The run's arrays with other signals on input blocks: ``{BLOCK: signal}`` or ``{BLOCK: {signal, units}}``.

        What a new signal changes is the run's, not the program's: its table
        goes on the end of ``tab_x``/``tab_y`` (the cards' tables stay where
        they are), the input's records in ``code`` point at it (both copies,
        the commit's and the stages'), and a sine's constants go in
        ``arrays.par`` (the run's copy, changed in place).  The patch, the
        program and both kernels are unchanged.  A signal is checked by the
        input kind's own check: :class:`PatchError` names what is wrong.
        """
        overlay = {}
        for name, value in inputs.items():
            opts = dict(value) if isinstance(value, dict) and "signal" in value else {"signal": value}
            overlay[name] = opts
        _check_overlay(self.patch, overlay)
        ctx = Context(self.patch, self.net_index, self.context._cards, {**self.context._overlay, **overlay})
        tab_x, tab_y = [arrays.tab_x], [arrays.tab_y]
        n_tab = len(arrays.tab_x)
        code, aux, aux2 = arrays.code.copy(), arrays.aux.copy(), arrays.aux2.copy()
        for name in overlay:
            b = self.patch.blocks[name]
            i = self.block_index[name]
            try:
                table = b.kind.table(b, ctx)
            except ValueError as e:
                raise PatchError([Problem(b.file, b.line, b.name, str(e))]) from None
            if table is not None:
                aux[i], aux2[i] = n_tab, len(table[0])
                tab_x.append(_f64(table[0]))
                tab_y.append(_f64(table[1]))
                n_tab += len(table[0])
            else:
                aux[i], aux2[i] = -1, -1
            for pc in self._records_of(i):
                code[pc + HDR_AUX] = aux[i] if aux[i] >= 0 else NONE
                code[pc + HDR_AUX2] = aux2[i] if aux2[i] >= 0 else NONE
            b.kind.derive(b, arrays.par, int(arrays.p0[i]), ctx)
        return arrays._replace(tab_x=np.concatenate(tab_x), tab_y=np.concatenate(tab_y), code=code, aux=aux,
                               aux2=aux2)

    def _records_of(self, i: int) -> list:
        """Where block i's records start in ``code`` (its record in the commit's run, and in the stages' if there)."""
        code = self.arrays.code
        cached = getattr(self, "_record_pcs", None)
        if cached is None or cached[0] is not code:
            pcs = {}
            for run in (self.arrays.commit_run, self.arrays.stage_run):
                pc = int(run[0])
                while pc < int(run[1]):
                    w = int(code[pc])
                    if w & 255 not in (LOOP_OPEN, LOOP_CLOSE):
                        pcs.setdefault(int(code[pc + HDR_BLOCK]), []).append(pc)
                    pc += HDR + (w >> 8)
            self._record_pcs = cached = (code, pcs)
        return cached[1].get(i, [])

    def initial_state(self, par: np.ndarray) -> np.ndarray:
        """Integrator states at their ICs (under ``par``), servos at rest at 0."""
        x = self.x0.copy()
        a = self.arrays
        for i in a.integ:
            x[a.st[i]] = par[a.p0[i] + E.INTEGRATOR_IC]
        return x


class Context:
    """The compiler's view of a patch, as the kinds' layout hooks see it (:class:`arrow_analog.elements.Kind`)."""

    def __init__(self, patch: Patch, net_index: dict, cards, overlay: dict):
        self.patch = patch
        self._net_index = net_index
        self._cards = cards or {}
        self._overlay = overlay
        self._conductance = {}
        for other in patch.blocks.values():      # the amplifier input resistors each net feeds, in parallel
            if other.kind.amplifier:
                numerator = other.kind.resistor_numerator(other.params)
                for net, gain in other.sums.get("in", ()):
                    self._conductance[net] = self._conductance.get(net, 0.0) + abs(gain) / numerator

    def net(self, name: str) -> int:
        return self._net_index[name]

    def scale(self, name: str) -> float:
        return self.patch.nets[name].scale

    def shaft(self, b) -> int:
        """The net of the servo shaft a block is ganged on."""
        return self._net_index[self.patch.blocks[b.servo].outs["out"]]

    def shaft_scale(self, b) -> float:
        return self.patch.nets[self.patch.blocks[b.servo].outs["out"]].scale

    def card(self, n):
        return self._cards.get(n)

    def options(self, b) -> dict:
        """A block's options, with the run's overlay (a scenario's input signals) on top."""
        return {**b.options, **self._overlay.get(b.name, {})}

    def load_conductance(self, net: str) -> float:
        """1/R of the amplifier inputs a net feeds, in parallel (1/MΩ): what loads a pot's wiper."""
        return self._conductance.get(net, 0.0)


def _record_inputs(b, ctx: Context) -> list:
    """A block's record inputs, (net index, gain), in its kind's port order: sums, nets, shafts."""
    terms = []
    for port in b.kind.inputs:
        if port.kind == "sum":
            terms.extend((ctx.net(net), gain) for net, gain in b.sums.get(port.name, ()))
        elif port.kind == "servo":
            if b.servo is not None:
                terms.append((ctx.shaft(b), 1.0))
        elif port.record:
            net = b.nets.get(port.name, port.default)
            if net is not None:
                terms.append((ctx.net(net), 1.0))
    return terms


def compile_patch(patch: Patch, cards=None, inputs: dict | None = None) -> Program:
    """Validate the patch and lay it out as arrays.

    ``cards`` is a ``{number: Card}`` set for blocks that take ``card: N``;
    when None and the patch needs one, the patch's ``card_set`` (default
    ``cg29``) is loaded.  ``inputs`` is an overlay on the patch's input
    elements, ``{block: {"signal": ..., "units": "volts" | "eng"}}`` (a
    scenario's pilot inputs, say): the patch itself is not changed.
    Raises :class:`PatchError` with every problem.

    Every kind is laid out the same way, by what its :class:`~arrow_analog.elements.Kind`
    says: its record inputs in port order, its parameters and derived slots,
    its table, its ``aux`` words and its states.
    """
    order, cone = settled(patch)
    overlay = dict(inputs or {})
    _check_overlay(patch, overlay)
    if cards is None and any("card" in b.options for b in patch.blocks.values()):
        cards = load_cards(patch.card_set or "cg29")

    # nets: built-ins first, then every other net in name order
    for b in patch.blocks.values():
        for net in b.outs.values():
            net_of(patch, net)
    net_names = list(E.BUILTIN_NETS) + sorted(n for n in patch.nets if n not in E.BUILTIN_NETS)
    net_index = {n: i for i, n in enumerate(net_names)}
    block_names = list(patch.blocks)
    block_index = {n: i for i, n in enumerate(block_names)}
    nb = len(block_names)
    ctx = Context(patch, net_index, cards, overlay)

    cols = {c: np.full(nb, -1, dtype=np.int64) for c in ("op", "out", "in0", "in1", "p0", "st", "aux", "aux2")}
    in_net, in_gain, par, tab_x, tab_y = [], [], [], [], []
    state_of, x0 = {}, []
    problems = []
    for i, name in enumerate(block_names):
        b = patch.blocks[name]
        k = b.kind
        cols["op"][i] = k.opcode
        cols["out"][i] = net_index[b.outs[k.outputs[0].name]] if k.outputs else -1
        cols["in0"][i] = len(in_net)
        for net, gain in _record_inputs(b, ctx):
            in_net.append(net)
            in_gain.append(gain)
        cols["in1"][i] = len(in_net)
        cols["p0"][i] = len(par)
        par.extend(b.params[p.name] for p in k.params)
        par.extend(0.0 for _ in k.derived)
        try:
            table = k.table(b, ctx) if k.table else None
        except ValueError as e:
            problems.append(Problem(b.file, b.line, b.name, str(e)))
            continue
        if table is not None:
            cols["aux"][i], cols["aux2"][i] = len(tab_x), len(table[0])
            tab_x.extend(table[0])
            tab_y.extend(table[1])
        elif k.aux:
            cols["aux"][i], cols["aux2"][i] = k.aux(b, ctx)
        states = k.initial_states(b)
        if states:
            cols["st"][i] = len(x0)
            state_of[name] = len(x0)
            x0.extend(states)
    if problems:
        raise PatchError(problems)

    # the patch program: one record per block in the order they settle;
    # stateful blocks are set from their state, not evaluated
    code, gains, tears, lt0, loops, order_names = [], [], [], [0], [], []
    stateful = {n for n, b in patch.blocks.items() if b.kind.holds_state(b)}

    def emit(i):
        """Append block i's record (header, then its input nets) and its summing gains to ``gains``."""
        k0, k1 = int(cols["in0"][i]), int(cols["in1"][i])
        nets = [int(n) for n in in_net[k0:k1]]
        if any(port.kind == "sum" for port in patch.blocks[block_names[i]].kind.inputs):
            gains.extend(in_gain[k0:k1])
        header = [0] * HDR
        header[HDR_OPN] = int(cols["op"][i]) | (len(nets) << 8)
        header[HDR_OUT], header[HDR_P0], header[HDR_BLOCK] = int(cols["out"][i]), int(cols["p0"][i]), i
        header[HDR_AUX], header[HDR_AUX2] = int(cols["aux"][i]), int(cols["aux2"][i])
        code.extend(header + nets)

    def loop_record(op, j):
        header = [-1] * HDR
        header[HDR_OPN], header[HDR_AUX], header[HDR_AUX2] = op, j, 0
        return header

    def emit_program(keep):
        """The records of the blocks (and loops) ``keep`` admits, in order; returns (pc0, pc1, pf0)."""
        pc0, pf0, j = len(code), len(gains), 0
        for item in order:
            if isinstance(item, tuple):
                if keep(item[1][0]):     # a loop lies wholly in the cone or wholly outside it
                    code.extend(loop_record(LOOP_OPEN, j))
                    for n in item[1]:
                        emit(block_index[n])
                    code.extend(loop_record(LOOP_CLOSE, j))
                j += 1
            elif item not in stateful and keep(item):
                emit(block_index[item])
        return (pc0, len(code), pf0)

    for item in order:
        if isinstance(item, tuple):
            _, names, tear_names = item
            tears.extend(block_index[n] for n in tear_names)
            lt0.append(len(tears))
            loops.append((names, tear_names))
            order_names.append(("loop", names, tear_names))
        elif item not in stateful:
            order_names.append(item)
    commit_run = emit_program(lambda name: True)
    stage_run = emit_program(lambda name: name in cone)

    # the overload latch's blocks, and what it watches in each (elements.OVERLOADS)
    watch = [i for i, n in enumerate(block_names) if patch.blocks[n].kind.overload]
    watch_kind = [E.WATCH_INTEGRATOR if cols["op"][i] == E.INTEGRATOR
                  else E.OVERLOADS[patch.blocks[block_names[i]].kind.overload] for i in watch]
    integ = [i for i in range(nb) if cols["op"][i] == E.INTEGRATOR]
    servos = [i for i in range(nb) if cols["op"][i] == E.SERVO and cols["st"][i] >= 0]
    for c in ("out", "in0", "in1", "p0", "st"):
        cols[c] = _u32([v if v >= 0 else NONE for v in cols[c]])
    arrays = Arrays(
        **cols,
        in_net=_u32(in_net), in_gain=_f64(in_gain), par=_f64(par), tab_x=_f64(tab_x), tab_y=_f64(tab_y),
        code=_u32([c if c >= 0 else NONE for c in code]), gain=_f64(gains),
        commit_run=_i64(commit_run), stage_run=_i64(stage_run), loop_tear=_i64(tears), lt0=_i64(lt0),
        integ=_u32(integ), servos=_u32(servos), watch=_u32(watch), watch_kind=_i64(watch_kind),
    )
    prog = Program(arrays=arrays, patch=patch, net_index=net_index, net_names=net_names,
                   block_index=block_index, block_names=block_names, state_of=state_of,
                   n_states=len(x0), x0=_f64(x0), loops=loops, order_names=order_names, context=ctx)
    for name in block_names:
        b = patch.blocks[name]
        if b.kind.derive:
            b.kind.derive(b, arrays.par, int(arrays.p0[block_index[name]]), ctx)
    return prog


def _i64(xs):
    return np.asarray(xs, dtype=np.int64)


def _f64(xs):
    return np.asarray(xs, dtype=np.float64)


def _u32(xs):
    return np.asarray(xs, dtype=np.uint32)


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
        if unknown:
            problems.append(Problem(b.file, b.line, name,
                                    f"an input overlay takes signal and units, not {sorted(unknown)[0]!r}"))
            continue
        overlaid = dataclasses.replace(b, options={**b.options, **opts})
        problems.extend(Problem(b.file, b.line, name, m) for m in b.kind.problems(overlaid))
    if problems:
        raise PatchError(problems)


# --------------------------------------------------------------------------- the graph passes, settled once
def settled(patch: Patch) -> tuple:
    """The graph passes' verdict on a patch's structure: ``(order, cone)``, or :class:`PatchError`.

    The passes (:func:`arrow_analog.graph.validate`, then
    :func:`~arrow_analog.graph.evaluation_order` and
    :func:`~arrow_analog.graph.derivative_cone`) read only the structure: the
    blocks in order, their kinds, the nets they read and drive (with the
    summing gains), their shafts, and the patch's net names.  A structure that
    passed them once is kept in the cache (:func:`structure_key`, a JSON file
    under :func:`arrow_analog.resources.cache_root`), so that a patch loaded
    again settles without building the networkx graph -- or importing
    networkx, a third of a small run's start-up.  A patch with problems is
    never kept: its passes run, and raise, every time.  An unreadable or
    inconsistent cache entry is ignored, and the passes run.
    """
    key = structure_key(patch)
    kept = _settled_of(resources.kept("settled", key), patch)
    if kept is not None:
        return kept
    from .graph import derivative_cone, evaluation_order, patch_graph, validate
    g = patch_graph(patch)
    validate(g)
    order, cone = evaluation_order(g), derivative_cone(g)
    resources.keep("settled", key, {"order": order, "cone": sorted(cone)})
    return order, cone


def _settled_of(kept, patch: Patch):
    """A kept ``{"order", "cone"}`` as ``(order, cone)``, if it is whole and of this patch's blocks; else None."""
    try:
        order = [item if isinstance(item, str) else ("loop", list(item[1]), list(item[2]))
                 for item in kept["order"]]
        cone = set(kept["cone"])
    except (KeyError, TypeError, IndexError):
        return None
    names = [n for item in order for n in ([item] if isinstance(item, str) else item[1])]
    if not all(isinstance(n, str) for n in names) or sorted(names) != sorted(patch.blocks) or \
            not cone <= set(patch.blocks):
        return None
    return order, cone


def structure_key(patch: Patch) -> str:
    """A hash of what the graph passes read of a patch, and of the code that reads it.

    Equal for two patches exactly when the passes must give them the same
    verdict: a pot setting, an IC or an input's signal does not change it;
    a block, a wire, a summing gain or a net's name does.

    >>> from arrow_analog.netlist import loads
    >>> a = loads("blocks: [{name: I1, kind: integrator, in: {x: -1}, out: x, ic: 1}]")
    >>> b = loads("blocks: [{name: I1, kind: integrator, in: {x: -1}, out: x, ic: 2}]")
    >>> c = loads("blocks: [{name: I1, kind: integrator, in: {x: -2}, out: x, ic: 1}]")
    >>> structure_key(a) == structure_key(b), structure_key(a) == structure_key(c)
    (True, False)
    """
    from pathlib import Path
    from . import __version__
    here = Path(__file__).parent
    h = hashlib.sha256(resources.code_digest(tuple(here / n for n in ("graph.py", "elements.py", "netlist.py",
                                                                       "program.py")), __version__))
    for b in patch.blocks.values():
        k = b.kind
        h.update(repr((b.name, k.name, k.opcode, k.high_gain, k.holds_state(b), list(b.outs.items()),
                       [(port, list(terms)) for port, terms in b.sums.items()], list(b.nets.items()),
                       b.servo)).encode())
    h.update(repr(sorted(patch.nets)).encode())
    return h.hexdigest()
