"""The package's import graph: no circle, the machine half free of the Arrow wing, the wing's imports in view.

Read from the source with ``ast`` (every import statement, at the top of a
module or inside a function), so an import hidden inside a function counts.
"""
import ast
from pathlib import Path

import networkx as nx
import pytest

import arrow_analog

PACKAGE = Path(arrow_analog.__file__).parent
#: the command-line front ends: they sit above both halves and may import either (``drawing`` is the
#: ``run`` command's drawing worker: it draws the panel, the wing's, as the command would)
FRONT_ENDS = {"arrow_analog.cli", "arrow_analog.bench", "arrow_analog.drawing"}


def _modules():
    """{dotted name: (file, is a package)} for every module of arrow_analog."""
    out = {}
    for f in sorted(PACKAGE.rglob("*.py")):
        parts = list(f.relative_to(PACKAGE.parent).with_suffix("").parts)
        is_package = parts[-1] == "__init__"
        out[".".join(parts[:-1] if is_package else parts)] = (f, is_package)
    return out


def _imports(name, f, is_package, modules):
    """(module imported, at the module's top level?) for each import of the package's own modules."""
    package = name if is_package else name.rpartition(".")[0]
    tree = ast.parse(f.read_text(encoding="utf-8"))
    top = {id(node) for node in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package
                for _ in range(node.level - 1):
                    base = base.rpartition(".")[0]
                source = f"{base}.{node.module}" if node.module else base
            else:
                source = node.module
            targets = [f"{source}.{a.name}" if f"{source}.{a.name}" in modules else source for a in node.names]
        else:
            continue
        for target in targets:
            while target and target not in modules:        # a name inside a module: the module
                target = target.rpartition(".")[0]
            if target and target != name:
                yield target, id(node) in top


@pytest.fixture(scope="module")
def graph():
    modules = _modules()
    g = nx.DiGraph()
    for name, (f, is_package) in modules.items():
        g.add_node(name)
        for target, at_top in _imports(name, f, is_package, modules):
            g.add_edge(name, target, top=g.edges[name, target]["top"] and at_top if g.has_edge(name, target)
                       else at_top)
    return g


def test_the_graph_is_read(graph):
    # the reading itself: edges known from the source are there, so the tests below are not of an empty graph
    assert graph.has_edge("arrow_analog.flight.scenario", "arrow_analog.flight.arrow")
    assert graph.has_edge("arrow_analog.flight.reference", "arrow_analog.flight.aircraft")   # from . import x
    assert graph.has_edge("arrow_analog.machine", "arrow_analog.program")
    assert len(graph) > 25


def test_no_module_imports_itself_in_a_circle(graph):
    assert list(nx.simple_cycles(graph)) == []


def test_the_machine_half_does_not_import_the_arrow_wing(graph):
    wing = {m for m in graph if m.startswith("arrow_analog.flight")}
    machine_half = set(graph) - wing - FRONT_ENDS
    assert "arrow_analog.netlist" in machine_half and "arrow_analog.flight.scenario" in wing
    assert {(a, b) for a, b in graph.edges if a in machine_half and b in wing} == set()


def test_the_wing_imports_the_package_at_the_top_of_each_module(graph):
    lazy = {(a, b) for a, b, top in graph.edges(data="top") if a.startswith("arrow_analog.flight") and not top}
    assert lazy == set()
