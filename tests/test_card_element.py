"""The function-card element with the report's cards: a ramp sweeps each card over its range."""
import numpy as np
import pytest

import arrow_analog
from arrow_analog.cards import load_cards
from arrow_analog.netlist import build_patch
from arrow_analog.program import compile_patch

CARDS = load_cards("cg29")


def _sweep_machine():
    blocks = [
        {"name": "RAMP", "kind": "input", "signal": {"ramp": {"t0": 0, "t1": 10, "v0": 0, "v1": 100}}, "out": "cmd"},
        {"name": "MACH", "kind": "servo", "in": {"cmd": 1}, "out": "40M"},
        {"name": "ALT", "kind": "servo", "in": {"cmd": 1}, "out": "h/800"},
    ]
    for n, c in CARDS.items():
        if not c.blank:
            blocks.append({"name": f"C{n}", "kind": "card", "card": n, "exc": "+ref", "out": f"c{n}",
                           "servo": "MACH" if c.tap_kind == "mach" else "ALT"})
    sheet = {"nets": {"40M": {"quantity": "Mach number", "unit": "1", "scale": 40},
                      "h/800": {"quantity": "altitude", "unit": "ft", "scale": 1 / 800}},
             "blocks": blocks}
    return arrow_analog.Machine(compile_patch(build_patch([("<sweep>", sheet)]), cards=CARDS))


def test_every_card_reproduces_its_taps_and_is_linear_between():
    m = _sweep_machine()
    rec = m.run(10.0, dt=1e-3)
    shafts = {"mach": rec.eng("40M"), "altitude": rec.eng("h/800")}
    checked = 0
    for n, c in CARDS.items():
        if c.blank:
            continue
        x = shafts[c.tap_kind]
        out = rec.volts(f"c{n}")
        for tap, frac in zip(c.taps, c.fractions):
            i = int(np.argmin(np.abs(x - tap)))
            assert abs(x[i] - tap) < 1e-9 * max(1.0, tap)
            assert out[i] == pytest.approx(100 * frac, abs=1e-9), (n, tap)
        np.testing.assert_allclose(out, 100 * np.interp(x, c.taps, c.fractions), rtol=0, atol=1e-9)
        checked += 1
    assert checked == sum(not c.blank for c in CARDS.values()) > 80


def test_a_blank_card_or_missing_number_is_a_patch_error():
    for n, why in ((11, "blank"), (200, "not in the card set")):
        with pytest.raises(arrow_analog.PatchError, match=why):
            arrow_analog.load_string(f"""
blocks:
  - {{name: S, kind: servo, in: {{+ref: 0.4}}, out: 40M}}
  - {{name: C, kind: card, card: {n}, servo: S, exc: +ref, out: f}}
""")


def test_card_2_at_mach_1_15_gives_the_report_lift_slope():
    # card 2: input -2(α-α0) V, output -20 CL: 10 deg of α at M 1.15 gives CL = 10 * 3.28 / 57.3
    m = arrow_analog.load_string("""
nets:
  40M: {quantity: Mach number, unit: "1", scale: 40}
  -2a: {quantity: alpha - alpha0, unit: deg, scale: -2}
blocks:
  - {name: M, kind: input, signal: {constant: 46}, out: m}
  - {name: MS, kind: servo, in: {m: 1}, out: 40M}
  - {name: A, kind: input, signal: {constant: -20}, out: -2a}
  - {name: C2, kind: card, card: 2, servo: MS, exc: -2a, out: c2}
  - {name: CL, kind: summer, in: {c2: {R: 1.0}}, out: -20CL}
""")
    v = m.settle()
    assert -v["-20CL"] / -20 == pytest.approx(10 * 3.28 / 57.3, rel=1e-12)


def test_card_loading_option():
    # card 2 at M 1.15 (46 V on a 40 V-per-Mach shaft), a 0.1 MΩ card into a 1 MΩ load: β = 10
    m = arrow_analog.load_string("""
nets: {40M: {quantity: Mach number, unit: "1", scale: 40}}
blocks:
  - {name: S, kind: servo, in: {+ref: 0.46}, out: 40M}
  - {name: C2, kind: card, card: 2, servo: S, exc: +ref, out: c2, r_pot: 0.1, load: 1.0}
""")
    a = 3.28 * 10 / 57.3
    assert m.settle()["c2"] == pytest.approx(100 * a / (1 + a * (1 - a) / 10), rel=1e-12)
