"""A new card-like kind, defined only by its Kind, loads, runs and matches the oracle.

The diode function generator below is not in the package: it is a Kind
whose opcode is the card's (so the kernel's card branch runs it) and whose
layout hooks say where its table and input go.  Nothing else is touched.
"""
import numpy as np
import pytest

import arrow_analog
from arrow_analog import elements as E

BREAKS = [-100.0, -40.0, 0.0, 30.0, 100.0]      # V of the input
FRACTIONS = [0.8, 0.2, 0.0, 0.1, 0.9]           # of the excitation


def _table(b, ctx):
    return [float(x) for x in b.options["breaks"]], [float(f) for f in b.options["fractions"]]


def _check(b):
    br, fr = b.options.get("breaks"), b.options.get("fractions")
    if not isinstance(br, list) or not isinstance(fr, list) or len(br) != len(fr) or len(br) < 2:
        yield "breaks and fractions: lists of the same length, at least 2"


DFG = E.Kind(
    "diode_function", E.CARD, "diode function generator",
    "E_o = E_exc f(E_x),  f piecewise linear through (breaks, fractions)",
    (E.Port("exc", "net", "excitation"), E.Port("x", "net", "the input the breaks are read on")),
    (E.Port("out", "net", "output net"),),
    params=(E.Param("r_pot", 0.0, "pot resistance", 0.0), E.Param("load", 0.0, "load", 0.0)),
    options=("breaks", "fractions"),
    derived=("beta",), table=_table, check=_check,
)

PATCH = f"""
blocks:
  - {{name: X, kind: input, signal: {{ramp: {{t0: 0, t1: 4, v0: -100, v1: 100}}}}, out: x}}
  - {{name: F1, kind: diode_function, exc: +ref, x: x, breaks: {BREAKS}, fractions: {FRACTIONS}, out: fx}}
  - {{name: I1, kind: integrator, in: {{fx: 1}}, out: y}}
"""


@pytest.fixture
def dfg_kind():
    E.add_kind(DFG)
    yield DFG
    del E.KINDS[DFG.name]


def test_a_kind_defined_only_by_its_Kind_loads_runs_and_matches_the_oracle(dfg_kind):
    assert DFG.slot("beta") == E.CARD_BETA          # the card branch reads its slots where it puts them
    m = arrow_analog.load_string(PATCH)
    rec = m.run(4.0, dt=1e-3, record=["x", "fx", "y"])
    x = rec.volts("x")
    assert np.ptp(x) == pytest.approx(200.0)
    np.testing.assert_allclose(rec.volts("fx"), 100.0 * np.interp(x, BREAKS, FRACTIONS), rtol=0, atol=1e-12)
    oracle = m.run(0.2, dt=1e-3, record=["x", "fx", "y"], engine="oracle")
    short = m.run(0.2, dt=1e-3, record=["x", "fx", "y"])
    assert np.array_equal(oracle.data, short.data)
    assert "diode_function: diode function generator" in E.describe_kinds()


def test_a_new_kinds_own_check_is_the_loaders(dfg_kind):
    bad = PATCH.replace(f"fractions: {FRACTIONS}", "fractions: [1, 2]")
    with pytest.raises(arrow_analog.PatchError, match="F1: breaks and fractions"):
        arrow_analog.load_string(bad)
