"""The patch as a directed graph, and the compiler passes over it.

:func:`patch_graph` makes a :class:`Digraph` whose nodes are blocks and whose
edges run from the block driving a net to each block reading it (edge
attribute ``nets``).  Servo shafts are edges too: a card on a servo has an
edge from the servo.  The passes are plain functions over that graph; each
raises one precise exception (a :class:`~arrow_analog.netlist.PatchError`
subclass) listing every instance it found.

:class:`Digraph` is the part of :class:`networkx.DiGraph` the passes use
(nodes and edges with attributes, in the order they were added, and
subgraphs), with the four algorithms they need below it: strongly connected
components, a cycle, the ancestors of a node, and the topological sort that
takes the least ready node first.  networkx takes about 0.3 s to import,
as long as the rest of a small run; ``tests/test_graph.py`` checks these
against networkx's on the examples, the Arrow and generated patches.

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
import heapq

from .elements import BUILTIN_NETS
from .errors import PatchError, Problem
from .netlist import Net, Patch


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


class Digraph:
    """A directed graph whose nodes and edges carry attributes: what the passes use of :class:`networkx.DiGraph`.

    ``g.graph`` (the graph's attributes), ``g.nodes[n]`` and ``g.nodes(data=True)``,
    ``g.edges`` (``(u, v)`` pairs, by node then by edge as added) and
    ``g.edges[u, v]``, ``g.has_edge``, ``g.successors``, ``g.predecessors``,
    ``g.subgraph(nodes)`` (a new graph: nodes and edges in this graph's order).
    """

    def __init__(self, **graph):
        self.graph = graph
        self._node: dict = {}        # node -> its attributes
        self._succ: dict = {}        # node -> {successor: the edge's attributes}
        self._pred: dict = {}        # node -> {predecessor: the edge's attributes}

    def add_node(self, n, **attr) -> None:
        if n not in self._node:
            self._node[n], self._succ[n], self._pred[n] = {}, {}, {}
        self._node[n].update(attr)

    def add_edge(self, u, v, **attr) -> None:
        self.add_node(u)
        self.add_node(v)
        d = self._succ[u].setdefault(v, {})
        d.update(attr)
        self._pred[v][u] = d

    def remove_edges_from(self, edges) -> None:
        for u, v in list(edges):
            del self._succ[u][v], self._pred[v][u]

    def has_edge(self, u, v) -> bool:
        return v in self._succ.get(u, ())

    def successors(self, n):
        return iter(self._succ[n])

    def predecessors(self, n):
        return iter(self._pred[n])

    @property
    def nodes(self) -> "_Nodes":
        return _Nodes(self._node)

    @property
    def edges(self) -> "_Edges":
        return _Edges(self._succ)

    def subgraph(self, nodes) -> "Digraph":
        keep = set(nodes)
        h = Digraph(**self.graph)
        for n, d in self._node.items():
            if n in keep:
                h.add_node(n, **d)
        for u, v in self.edges:
            if u in keep and v in keep:
                h.add_edge(u, v, **self._succ[u][v])
        return h

    def copy(self) -> "Digraph":
        return self.subgraph(self._node)

    def __iter__(self):
        return iter(self._node)

    def __contains__(self, n) -> bool:
        return n in self._node

    def __len__(self) -> int:
        return len(self._node)


class _Nodes:
    """``g.nodes``: iterate the nodes, ``g.nodes[n]`` their attributes, ``g.nodes(data=True)`` both."""

    def __init__(self, node):
        self._node = node

    def __call__(self, data: bool = False):
        return iter(self._node.items()) if data else iter(self._node)

    def __getitem__(self, n) -> dict:
        return self._node[n]

    def __iter__(self):
        return iter(self._node)

    def __contains__(self, n) -> bool:
        return n in self._node

    def __len__(self) -> int:
        return len(self._node)


class _Edges:
    """``g.edges``: iterate the ``(u, v)`` pairs, ``g.edges[u, v]`` an edge's attributes."""

    def __init__(self, succ):
        self._succ = succ

    def __iter__(self):
        return ((u, v) for u, nbrs in self._succ.items() for v in nbrs)

    def __getitem__(self, edge) -> dict:
        u, v = edge
        return self._succ[u][v]

    def __contains__(self, edge) -> bool:
        u, v = edge
        return v in self._succ.get(u, ())

    def __len__(self) -> int:
        return sum(len(nbrs) for nbrs in self._succ.values())


def strongly_connected_components(g: Digraph) -> list[set]:
    """The strongly connected sets of nodes (Tarjan's algorithm, without recursion: a loop may be long)."""
    index, low, on_stack, stack, comps = {}, {}, set(), [], []
    for root in g:
        if root in index:
            continue
        work = [(root, iter(g.successors(root)))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            n, it = work[-1]
            for m in it:
                if m not in index:
                    index[m] = low[m] = len(index)
                    stack.append(m)
                    on_stack.add(m)
                    work.append((m, iter(g.successors(m))))
                    break
                if m in on_stack:
                    low[n] = min(low[n], index[m])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[n])
                if low[n] == index[n]:
                    comp = set()
                    while True:
                        m = stack.pop()
                        on_stack.discard(m)
                        comp.add(m)
                        if m == n:
                            break
                    comps.append(comp)
    return comps


def find_cycle(g: Digraph) -> list | None:
    """A cycle of ``g`` as its nodes in order (the first not repeated), or None: searched from the least node."""
    state = {}                               # node -> 1 on the path searched, 2 done
    for root in sorted(g):
        if root in state:
            continue
        path, work = [root], [iter(sorted(g.successors(root)))]
        state[root] = 1
        while work:
            for m in work[-1]:
                if state.get(m) == 1:
                    return path[path.index(m):]
                if m not in state:
                    state[m] = 1
                    path.append(m)
                    work.append(iter(sorted(g.successors(m))))
                    break
            else:
                state[path.pop()] = 2
                work.pop()
    return None


def ancestors(g: Digraph, n) -> set:
    """The nodes from which ``n`` can be reached, ``n`` itself left out (as :func:`networkx.ancestors`)."""
    seen, todo = set(), [n]
    while todo:
        for p in g.predecessors(todo.pop()):
            if p not in seen:
                seen.add(p)
                todo.append(p)
    seen.discard(n)
    return seen


def topological_sort(g: Digraph, key=None) -> list:
    """The nodes, each after every node with an edge to it, the least ready one (by ``key``) first.

    ``key`` (default: the node itself) tells the nodes apart, so the order is
    the one :func:`networkx.lexicographical_topological_sort` gives.  A graph
    with a cycle has none: ValueError.
    """
    key = key or (lambda n: n)
    waiting = {n: len(g._pred[n]) for n in g}
    ready = [(key(n), n) for n, k in waiting.items() if k == 0]
    heapq.heapify(ready)
    order = []
    while ready:
        _, n = heapq.heappop(ready)
        order.append(n)
        for m in g.successors(n):
            waiting[m] -= 1
            if waiting[m] == 0:
                heapq.heappush(ready, (key(m), m))
    if len(order) != len(g):
        raise ValueError("the graph has a cycle: it has no topological order")
    return order


def _problem(patch: Patch, name: str, message: str) -> Problem:
    return patch.problem(name, message)


def drivers(patch: Patch) -> dict:
    """net -> [(block, port)] that drive it."""
    out: dict[str, list] = {}
    for b in patch.blocks.values():
        for port, net in b.outs.items():
            out.setdefault(net, []).append((b.name, port))
    return out


def patch_graph(patch: Patch) -> Digraph:
    """The patch's block graph.  Nets driven by no block get no edges."""
    g = Digraph(patch=patch)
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


def check_nets(g: Digraph) -> None:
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


def check_servos(g: Digraph) -> None:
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


def algebraic_graph(g: Digraph) -> Digraph:
    """The graph less the edges out of stateful blocks: what must settle at each instant."""
    h = Digraph()
    for n, d in g.nodes(data=True):
        h.add_node(n, **d)
    for u, v in g.edges:
        if not g.nodes[u]["stateful"]:
            h.add_edge(u, v)
    return h


def algebraic_loops(g: Digraph) -> list[list[str]]:
    """The strongly connected sets of the algebraic graph that are loops, sorted."""
    h = algebraic_graph(g)
    loops = [sorted(c) for c in strongly_connected_components(h)
             if len(c) > 1 or h.has_edge(next(iter(c)), next(iter(c)))]
    return sorted(loops)


def check_algebraic_loops(g: Digraph) -> None:
    """Every algebraic loop runs through a high-gain amplifier.

    Cutting the edges out of the high-gain amplifiers must leave no cycle:
    each remaining cycle is named.  Raises :class:`AlgebraicLoopError`.
    """
    patch: Patch = g.graph["patch"]
    h = algebraic_graph(g)
    bad = []
    for comp in algebraic_loops(g):
        sub = h.subgraph(comp)
        sub.remove_edges_from([(u, v) for u, v in sub.edges if g.nodes[u]["highgain"]])
        cycle = find_cycle(sub)
        if cycle is None:
            continue
        names = cycle + [cycle[0]]
        first = min(names[:-1])
        i = names.index(first)
        names = names[i:-1] + names[:i] + [first]
        bad.append(_problem(patch, first, "algebraic loop with no integrator and no high-gain amplifier: "
                            + " -> ".join(names)))
    if bad:
        raise AlgebraicLoopError(bad)


def check_highgain_in_loop(g: Digraph) -> None:
    """A high-gain amplifier outside every feedback loop is a patching error."""
    patch: Patch = g.graph["patch"]
    in_loop = {n for comp in algebraic_loops(g) for n in comp}
    bad = [_problem(patch, n, "high-gain amplifier is not inside a feedback loop")
           for n, d in g.nodes(data=True) if d["highgain"] and n not in in_loop]
    if bad:
        raise AlgebraicLoopError(bad)


#: every pass, in the order ``arrow-analog check`` runs them
PASSES = (check_nets, check_servos, check_algebraic_loops, check_highgain_in_loop)


def validate(g: Digraph) -> None:
    """Run every pass; raise one :class:`PatchError` with all their problems."""
    problems = []
    for check in PASSES:
        try:
            check(g)
        except PatchError as e:
            problems.extend(e.problems)
    if problems:
        raise PatchError(problems)


def evaluation_order(g: Digraph) -> list:
    """Blocks in the order they settle: names, and loops as ``("loop", body, tears)``.

    Stateful blocks appear where the sort puts them, but their outputs are
    known from their state (their out-edges are not in the algebraic graph),
    so the compiler leaves them out of the patch program; a loop's body is
    ordered with the edges out of its high-gain amplifiers cut, and those
    amplifiers are the loop's tear variables.
    """
    h = algebraic_graph(g)
    cond = _condensation(h)
    order = []
    def key(c):
        # among the blocks ready to settle, like with like: same kind, same number
        # of inputs, so that the kernel's branches and inner loops predict well
        first = min(cond.nodes[c]["members"])
        b = g.nodes[first]["block"]
        return f"{b.kind.opcode:02d}{sum(len(t) for t in b.sums.values()):03d}{first}"
    for c in topological_sort(cond, key=key):
        members = cond.nodes[c]["members"]
        if len(members) == 1 and not h.has_edge(next(iter(members)), next(iter(members))):
            order.append(next(iter(members)))
            continue
        sub = h.subgraph(members)
        tears = sorted(n for n in members if g.nodes[n]["highgain"])
        sub.remove_edges_from([(u, v) for u, v in sub.edges if u in tears])
        body = topological_sort(sub)
        order.append(("loop", body, tears))
    return order


def _condensation(h: Digraph) -> Digraph:
    """The graph of h's strongly connected sets (numbered, ``members`` each), an edge where h has one between."""
    cond, where = Digraph(), {}
    for i, comp in enumerate(strongly_connected_components(h)):
        cond.add_node(i, members=comp)
        where.update(dict.fromkeys(comp, i))
    for u, v in h.edges:
        if where[u] != where[v]:
            cond.add_edge(where[u], where[v])
    return cond


def net_of(patch: Patch, name: str) -> Net:
    """The :class:`Net` of a name, declaring an undeclared driven net as 1 V per V."""
    net = patch.nets.get(name)
    if net is None:
        net = Net(name, name, "V", 1.0, declared=False)
        patch.nets[name] = net
    return net
