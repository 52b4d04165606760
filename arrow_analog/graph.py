"""The patch as a networkx graph, and the compiler passes over it.

:func:`patch_graph` makes a :class:`networkx.DiGraph` whose nodes are blocks
and whose edges run from the block driving a net to each block reading it
(edge attribute ``nets``).  Servo shafts are edges too: a card on a servo has
an edge from the servo.  The passes are plain functions over that graph; each
raises one precise exception (a :class:`~arrow_analog.netlist.PatchError`
subclass) listing every instance it found.

>>> from arrow_analog.netlist import loads
>>> g = patch_graph(loads('''
... blocks:
...   - {name: A1, kind: summer, in: {x: 1, y: 1}, out: s}
...   - {name: A2, kind: summer, in: {s: 1}, out: y}
...   - {name: P1, kind: pot, in: +ref, k: 0.5, out: x}
... '''))
>>> sorted(g.edges)
[('A1', 'A2'), ('A2', 'A1'), ('P1', 'A1')]
>>> check_algebraic_loops(g)
Traceback (most recent call last):
...
arrow_analog.graph.AlgebraicLoopError: <string>:3: A1: algebraic loop with no integrator and no high-gain amplifier: A1 -> A2 -> A1
"""
from __future__ import annotations

import difflib

import networkx as nx

from .elements import BUILTIN_NETS
from .errors import PatchError, Problem
from .netlist import Patch


class UnknownNetError(PatchError):
    """A block reads a net that is neither declared nor driven."""


class DoubleDriveError(PatchError):
    """Two outputs drive one net."""


class OpenInputError(PatchError):
    """A declared net that a block reads is driven by nothing."""


class ServoError(PatchError):
    """A card, resolver or servo multiplier names no servo."""


class AlgebraicLoopError(PatchError):
    """A loop through which a signal passes in no time, with nothing to solve it."""


def _problem(patch: Patch, name: str, message: str) -> Problem:
    return patch.problem(name, message)


def drivers(patch: Patch) -> dict:
    """net -> [(block, port)] that drive it."""
    out: dict[str, list] = {}
    for b in patch.blocks.values():
        for port, net in b.outs.items():
            out.setdefault(net, []).append((b.name, port))
    return out


def patch_graph(patch: Patch) -> nx.DiGraph:
    """The patch's block graph.  Nets driven by no block get no edges."""
    g = nx.DiGraph(patch=patch)
    for b in patch.blocks.values():
        g.add_node(b.name, block=b, stateful=b.kind.holds_state(b), highgain=b.kind.high_gain)
    drv = drivers(patch)
    for b in patch.blocks.values():
        for _port, net in b.input_nets():
            for src, _ in drv.get(net, ()):
                _edge(g, src, b.name, net)
        if b.servo is not None and b.servo in patch.blocks:
            _edge(g, b.servo, b.name, f"{b.servo}.shaft")
    return g


def _edge(g, src, dst, net):
    if g.has_edge(src, dst):
        g.edges[src, dst]["nets"].add(net)
    else:
        g.add_edge(src, dst, nets={net})


def check_nets(g: nx.DiGraph) -> None:
    """Every net read is driven once; none is unknown; none driven twice.

    Raises :class:`DoubleDriveError`, :class:`UnknownNetError` or
    :class:`OpenInputError` (in that order of precedence), listing all.
    """
    patch: Patch = g.graph["patch"]
    drv = drivers(patch)
    twice = []
    for net, srcs in drv.items():
        if net in BUILTIN_NETS:
            name, port = srcs[0]
            twice.append(_problem(patch, name, f"output {port} drives {net!r}, a built-in net"))
        elif len(srcs) > 1:
            where = ", ".join(f"{n}.{p}" for n, p in srcs)
            for name, _ in srcs[1:]:
                twice.append(_problem(patch, name, f"net {net!r} is driven twice ({where})"))
    if twice:
        raise DoubleDriveError(twice)
    unknown, open_ = [], []
    known = set(patch.nets) | set(drv)
    for b in patch.blocks.values():
        for port, net in b.input_nets():
            if net in drv or net in BUILTIN_NETS:
                continue
            if net in patch.nets:
                open_.append(_problem(patch, b.name, f"input {port} reads {net!r}, which nothing drives (open input)"))
            else:
                close = difflib.get_close_matches(net, sorted(known), n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                unknown.append(_problem(patch, b.name, f"input {port} reads unknown net {net!r}{hint}"))
    if unknown:
        raise UnknownNetError(unknown)
    if open_:
        raise OpenInputError(open_)


def check_servos(g: nx.DiGraph) -> None:
    """Every ``servo`` port names a servo block.  Raises :class:`ServoError`."""
    patch: Patch = g.graph["patch"]
    bad = []
    for b in patch.blocks.values():
        if b.servo is None:       # a required shaft left open is the loader's problem, found there
            continue
        other = patch.blocks.get(b.servo)
        if other is None or not other.kind.drives_shaft:
            what = "no block" if other is None else f"a {other.kind.name}, not a servo"
            bad.append(_problem(patch, b.name, f"servo {b.servo!r} is {what}"))
    if bad:
        raise ServoError(bad)


def algebraic_graph(g: nx.DiGraph) -> nx.DiGraph:
    """The graph less the edges out of stateful blocks: what must settle at each instant."""
    h = nx.DiGraph()
    h.add_nodes_from(g.nodes(data=True))
    h.add_edges_from((u, v) for u, v in g.edges if not g.nodes[u]["stateful"])
    return h


def algebraic_loops(g: nx.DiGraph) -> list[list[str]]:
    """The strongly connected sets of the algebraic graph that are loops, sorted."""
    h = algebraic_graph(g)
    loops = [sorted(c) for c in nx.strongly_connected_components(h)
             if len(c) > 1 or h.has_edge(next(iter(c)), next(iter(c)))]
    return sorted(loops)


def check_algebraic_loops(g: nx.DiGraph) -> None:
    """Every algebraic loop runs through a high-gain amplifier.

    Cutting the edges out of the high-gain amplifiers must leave no cycle:
    each remaining cycle is named.  Raises :class:`AlgebraicLoopError`.
    """
    patch: Patch = g.graph["patch"]
    h = algebraic_graph(g)
    bad = []
    for comp in algebraic_loops(g):
        sub = h.subgraph(comp).copy()
        sub.remove_edges_from([(u, v) for u, v in list(sub.edges) if g.nodes[u]["highgain"]])
        try:
            cycle = nx.find_cycle(sub)
        except nx.NetworkXNoCycle:
            continue
        names = [u for u, _ in cycle] + [cycle[0][0]]
        first = min(names[:-1])
        i = names.index(first)
        names = names[i:-1] + names[:i] + [first]
        bad.append(_problem(patch, first, "algebraic loop with no integrator and no high-gain amplifier: "
                            + " -> ".join(names)))
    if bad:
        raise AlgebraicLoopError(bad)


def check_highgain_in_loop(g: nx.DiGraph) -> None:
    """A high-gain amplifier outside every feedback loop is a patching error."""
    patch: Patch = g.graph["patch"]
    in_loop = {n for comp in algebraic_loops(g) for n in comp}
    bad = [_problem(patch, n, "high-gain amplifier is not inside a feedback loop")
           for n, d in g.nodes(data=True) if d["highgain"] and n not in in_loop]
    if bad:
        raise AlgebraicLoopError(bad)


#: every pass, in the order ``arrow-analog check`` runs them
PASSES = (check_nets, check_servos, check_algebraic_loops, check_highgain_in_loop)


def validate(g: nx.DiGraph) -> None:
    """Run every pass; raise one :class:`PatchError` with all their problems."""
    problems = []
    for check in PASSES:
        try:
            check(g)
        except PatchError as e:
            problems.extend(e.problems)
    if problems:
        raise PatchError(problems)


def evaluation_order(g: nx.DiGraph) -> list:
    """Blocks in the order they settle: names, and loops as ``("loop", body, tears)``.

    Stateful blocks appear where the sort puts them, but their outputs are
    known from their state (their out-edges are not in the algebraic graph),
    so the compiler leaves them out of the patch program; a loop's body is
    ordered with the edges out of its high-gain amplifiers cut, and those
    amplifiers are the loop's tear variables.
    """
    h = algebraic_graph(g)
    cond = nx.condensation(h)
    order = []
    def key(c):
        # among the blocks ready to settle, like with like: same kind, same number
        # of inputs, so that the kernel's branches and inner loops predict well
        first = min(cond.nodes[c]["members"])
        b = g.nodes[first]["block"]
        return f"{b.kind.opcode:02d}{sum(len(t) for t in b.sums.values()):03d}{first}"
    for c in nx.lexicographical_topological_sort(cond, key=key):
        members = cond.nodes[c]["members"]
        if len(members) == 1 and not h.has_edge(next(iter(members)), next(iter(members))):
            order.append(next(iter(members)))
            continue
        sub = h.subgraph(members).copy()
        tears = sorted(n for n in members if g.nodes[n]["highgain"])
        sub.remove_edges_from([(u, v) for u, v in list(sub.edges) if u in tears])
        body = list(nx.lexicographical_topological_sort(sub))
        order.append(("loop", body, tears))
    return order


def derivative_cone(g) -> set:
    """The algebraic blocks that the integrators' and servos' inputs depend on.

    Between commits a Runge–Kutta stage needs only the state derivatives,
    so only these blocks are evaluated there.

    >>> from arrow_analog.netlist import loads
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
