"""The block graph and its passes: each pass's precise exception, the evaluation order, the derivative cone."""
import networkx as nx
import pytest

import arrow_analog
from arrow_analog.bench import synthetic_sheet
from arrow_analog.graph import (AlgebraicLoopError, DoubleDriveError, OpenInputError, ServoError,
                                UnknownNetError, algebraic_loops, check_algebraic_loops,
                                check_highgain_in_loop, check_nets, check_servos, derivative_cone,
                                evaluation_order, patch_graph, validate)
from arrow_analog.netlist import PatchError, build_patch, loads


def problems(text):
    """The whole pipeline's problems with a patch, as the user reads them."""
    with pytest.raises(PatchError) as e:
        arrow_analog.load_string(text, filename="p.yaml")
    return [str(p) for p in e.value.problems]


def graph(text):
    return patch_graph(loads(text, "p.yaml"))


def raised(check, text):
    """Run one pass on a patch: the exception it raised, and its problems as text."""
    with pytest.raises(PatchError) as e:
        check(graph(text))
    return type(e.value), [str(p) for p in e.value.problems]


# --------------------------------------------------------------------------- the graph
def test_edges_run_from_driver_to_reader_with_their_nets_and_shafts():
    g = graph("""
blocks:
  - {name: S, kind: servo, in: {+ref: 0.5}, out: sh}
  - {name: C, kind: card, servo: S, exc: a, out: f, taps: [0, 100], values: [0, 1]}
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: a}
  - {name: A1, kind: summer, in: {a: 1, f: 2, sh: 1}, out: s}
""")
    assert sorted(g.edges) == [("C", "A1"), ("P1", "A1"), ("P1", "C"), ("S", "A1"), ("S", "C")]
    assert g.edges["S", "C"]["nets"] == {"S.shaft"} and g.edges["S", "A1"]["nets"] == {"sh"}
    assert g.edges["P1", "A1"]["nets"] == {"a"}
    assert not g.nodes["S"]["stateful"] and not g.nodes["A1"]["highgain"]   # an ideal servo is algebraic


def test_a_servo_with_a_position_loop_is_stateful():
    g = graph("""
blocks:
  - {name: S1, kind: servo, in: {+ref: 0.5}, out: a}
  - {name: S2, kind: servo, in: {+ref: 0.5}, out: b, wn: 10}
  - {name: I1, kind: integrator, in: {a: 1}, out: x}
""")
    assert [n for n, d in g.nodes(data=True) if d["stateful"]] == ["S2", "I1"]


# --------------------------------------------------------------------------- nets
def test_net_driven_twice_unknown_and_open():
    got = problems("""
nets:
  a: {quantity: a, unit: V, scale: 1}
  d: {quantity: d, unit: V, scale: 1}
blocks:
  - {name: A1, kind: summer, in: {d: 1}, out: b}
  - {name: A2, kind: summer, in: {+ref: 1}, out: b}
  - {name: A3, kind: summer, in: {bb: 1}, out: c}
""")
    assert got == ["p.yaml:7: A2: net 'b' is driven twice (A1.out, A2.out)"]   # precedence: drive first
    got = problems("""
nets:
  d: {quantity: d, unit: V, scale: 1}
blocks:
  - {name: A1, kind: summer, in: {d: 1}, out: b}
  - {name: A3, kind: summer, in: {bx: 1}, out: c}
""")
    assert got == ["p.yaml:6: A3: input in reads unknown net 'bx' (did you mean 'b'?)"]
    got = problems("""
nets:
  d: {quantity: d, unit: V, scale: 1}
blocks:
  - {name: A1, kind: summer, in: {d: 1}, out: b}
""")
    assert got == ["p.yaml:5: A1: input in reads 'd', which nothing drives (open input)"]


def test_check_nets_raises_double_drive_error_for_each_extra_driver():
    kind, got = raised(check_nets, """
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: b}
  - {name: A2, kind: summer, in: {+ref: 1}, out: b}
  - {name: A3, kind: summer, in: {+ref: 1}, out: b}
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: gnd}
  - {name: A4, kind: summer, in: {nowhere: 1}, out: c}
""")
    assert kind is DoubleDriveError
    assert got == ["p.yaml:4: A2: net 'b' is driven twice (A1.out, A2.out, A3.out)",
                   "p.yaml:5: A3: net 'b' is driven twice (A1.out, A2.out, A3.out)",
                   "p.yaml:6: P1: output out drives 'gnd', a built-in net"]


def test_check_nets_raises_unknown_net_error_before_open_inputs():
    kind, got = raised(check_nets, """
nets: {d: {quantity: d, unit: V, scale: 1}}
blocks:
  - {name: A1, kind: summer, in: {d: 1, speed: 1}, out: b}
  - {name: A2, kind: summer, in: {spede: 1}, out: c}
""")
    assert kind is UnknownNetError
    assert got == ["p.yaml:4: A1: input in reads unknown net 'speed'",
                   "p.yaml:5: A2: input in reads unknown net 'spede'"]


def test_check_nets_raises_open_input_error():
    kind, got = raised(check_nets, """
nets: {d: {quantity: d, unit: V, scale: 1}, e: {quantity: e, unit: V, scale: 1}}
blocks:
  - {name: A1, kind: summer, in: {d: 1}, out: b}
  - {name: R1, kind: relay, ctl: e, a: +ref, b: b, out: r}
""")
    assert kind is OpenInputError
    assert got == ["p.yaml:4: A1: input in reads 'd', which nothing drives (open input)",
                   "p.yaml:5: R1: input ctl reads 'e', which nothing drives (open input)"]


# --------------------------------------------------------------------------- servos
def test_card_on_a_summer_is_named():
    got = problems("""
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: b}
  - {name: C1, kind: card, servo: A1, exc: +ref, out: f, taps: [0, 1], values: [0, 1]}
""")
    assert got == ["p.yaml:4: C1: servo 'A1' is a summer, not a servo"]


def test_check_servos_raises_servo_error_for_every_bad_shaft():
    kind, got = raised(check_servos, """
blocks:
  - {name: A1, kind: summer, in: {+ref: 1}, out: b}
  - {name: M1, kind: multiplier, servo: SV9, y: +ref, out: m}
  - {name: R1, kind: resolver, servo: A1, x: +ref, cos: c, sin: s}
""")
    assert kind is ServoError
    assert got == ["p.yaml:4: M1: servo 'SV9' is no block",
                   "p.yaml:5: R1: servo 'A1' is a summer, not a servo"]


# --------------------------------------------------------------------------- algebraic loops
def test_loop_without_integrator_or_high_gain_is_named():
    got = problems("""
blocks:
  - {name: A1, kind: summer, in: {c: 1, +ref: 0.1}, out: b}
  - {name: P1, kind: pot, in: b, k: 0.5, out: c}
""")
    assert got == ["p.yaml:3: A1: algebraic loop with no integrator and no high-gain amplifier: A1 -> P1 -> A1"]


def test_check_algebraic_loops_raises_for_each_loop_and_passes_a_high_gain_one():
    kind, got = raised(check_algebraic_loops, """
blocks:
  - {name: B2, kind: summer, in: {c: 1}, out: b}
  - {name: B1, kind: pot, in: b, k: 0.5, out: c}
  - {name: L1, kind: limiter, in: l, out: l}
  - {name: HG1, kind: highgain, in: {+ref: 0.5, hz: 1}, out: z}
  - {name: P1, kind: pot, in: z, k: 0.5, out: hz}
""")
    assert kind is AlgebraicLoopError
    assert got == ["p.yaml:4: B1: algebraic loop with no integrator and no high-gain amplifier: B1 -> B2 -> B1",
                   "p.yaml:5: L1: algebraic loop with no integrator and no high-gain amplifier: L1 -> L1"]
    g = graph("""
blocks:
  - {name: HG1, kind: highgain, in: {+ref: 0.5, hz: 1}, out: z}
  - {name: P1, kind: pot, in: z, k: 0.5, out: hz}
""")
    check_algebraic_loops(g)                           # the high-gain amplifier solves it
    assert algebraic_loops(g) == [["HG1", "P1"]]


def test_loop_through_an_integrator_is_fine():
    m = arrow_analog.load_string("""
blocks:
  - {name: A1, kind: summer, in: {c: 1}, out: b}
  - {name: I1, kind: integrator, in: {b: 1}, out: c, ic: 1}
""")
    assert m.run(0.1).volts("c")[-1] > 1.0


def test_high_gain_outside_a_loop_is_an_error():
    got = problems("blocks: [{name: H1, kind: highgain, in: {+ref: 1}, out: z}]")
    assert got == ["p.yaml:1: H1: high-gain amplifier is not inside a feedback loop"]


def test_check_highgain_in_loop_raises_algebraic_loop_error():
    # H2 is in a loop only through an integrator: no algebraic loop for it to solve
    kind, got = raised(check_highgain_in_loop, """
blocks:
  - {name: H1, kind: highgain, in: {+ref: 1}, out: z}
  - {name: H2, kind: highgain, in: {x: 1}, out: y}
  - {name: I1, kind: integrator, in: {y: 1}, out: x}
""")
    assert kind is AlgebraicLoopError
    assert got == ["p.yaml:3: H1: high-gain amplifier is not inside a feedback loop",
                   "p.yaml:4: H2: high-gain amplifier is not inside a feedback loop"]


def test_every_pass_is_a_patch_error_and_validate_collects_them_all():
    for cls in (UnknownNetError, DoubleDriveError, OpenInputError, ServoError, AlgebraicLoopError):
        assert issubclass(cls, PatchError)
    with pytest.raises(PatchError) as e:
        validate(graph("""
blocks:
  - {name: A1, kind: summer, in: {nope: 1}, out: b}
  - {name: M1, kind: multiplier, servo: A1, y: +ref, out: m}
  - {name: A2, kind: summer, in: {c: 1}, out: c}
"""))
    assert [str(p) for p in e.value.problems] == [
        "p.yaml:3: A1: input in reads unknown net 'nope'",
        "p.yaml:4: M1: servo 'A1' is a summer, not a servo",
        "p.yaml:5: A2: algebraic loop with no integrator and no high-gain amplifier: A2 -> A2",
    ]


# --------------------------------------------------------------------------- evaluation order
def _check_order(g, order):
    """Every algebraic block comes after the algebraic blocks that drive it (a loop as one)."""
    position = {}
    for i, item in enumerate(order):
        for n in (item[1] if isinstance(item, tuple) else [item]):
            assert n not in position, n
            position[n] = i
    assert set(position) == set(g.nodes)                     # every block, once
    for u, v in g.edges:
        if not g.nodes[u]["stateful"] and position[u] != position[v]:
            assert position[u] < position[v], (u, v)
    for item in order:
        if isinstance(item, tuple):
            _, body, tears = item
            assert tears == sorted(n for n in body if g.nodes[n]["highgain"]) and tears
            at = {n: i for i, n in enumerate(body)}
            for u, v in g.subgraph(body).edges:
                if u not in tears:                           # the tears' edges are cut
                    assert at[u] < at[v], (u, v)


def test_evaluation_order_puts_a_driver_before_its_readers():
    g = graph("""
blocks:
  - {name: A3, kind: summer, in: {s2: 1}, out: s3}
  - {name: A2, kind: summer, in: {s1: 1, z: 1}, out: s2}
  - {name: HG1, kind: highgain, in: {s1: 1, yz: 1}, out: z}
  - {name: M1, kind: multiplier, x: y, y: z, out: yz}
  - {name: P2, kind: pot, in: x, k: 0.2, out: y}
  - {name: A1, kind: summer, in: {x: 1}, out: s1}
  - {name: I1, kind: integrator, in: {s3: 1}, out: x, ic: 10}
""")
    order = evaluation_order(g)
    names = [i if isinstance(i, str) else i[0] for i in order]
    assert names.index("A1") < names.index("loop") < names.index("A2") < names.index("A3")
    assert names.index("P2") < names.index("loop")
    assert ("loop", ["M1", "HG1"], ["HG1"]) in order         # HG1's edge to M1 is the one cut
    _check_order(g, order)


def test_evaluation_order_of_the_benchmark_patch():
    """300 blocks wired at random: every one after its drivers."""
    g = patch_graph(build_patch([("<bench>", synthetic_sheet())]))
    order = evaluation_order(g)
    assert len(order) == 300
    _check_order(g, order)
    assert nx.is_directed_acyclic_graph(nx.DiGraph([(u, v) for u, v in g.edges if not g.nodes[u]["stateful"]]))


# --------------------------------------------------------------------------- derivative cone
def test_derivative_cone_is_what_the_states_read():
    g = graph("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: a}
  - {name: S, kind: servo, in: {a: 1}, out: sh}
  - {name: C, kind: card, servo: S, exc: +ref, out: f, taps: [0, 100], values: [0, 1]}
  - {name: I1, kind: integrator, in: {f: 1, x2: 1}, out: x1}
  - {name: I2, kind: integrator, in: {x1: 1}, out: x2}
  - {name: SV2, kind: servo, in: {m: 1}, out: sh2, wn: 5}
  - {name: A1, kind: summer, in: {x1: 1}, out: m}
  - {name: A2, kind: summer, in: {x1: 1, x2: 1}, out: display}
  - {name: A3, kind: summer, in: {display: 1}, out: display2}
""")
    # through the card's shaft: P1 -> S -> C -> I1; A1 feeds the second-order servo SV2;
    # the integrators and SV2 hold state, and A2, A3 feed only a display
    assert derivative_cone(g) == {"P1", "S", "C", "A1"}
