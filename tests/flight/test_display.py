"""The display (sheet 3.20) and the Ay monitor (3.25): card 57's air data, the calibrated airspeed,
the lateral load factor, the monitor's lamp, and every instrument line against the reference."""
import numpy as np
import pytest

from arrow_analog.flight.arrow import PATCH, settings
from arrow_analog.flight.panel import DISPLAY_NETS
from arrow_analog.flight.reference import CAS_CARD, Controls
from arrow_analog.flight.scenario import Scenario, fly
from arrow_analog.flight.static import static_check

P0, A0, KT = 2116.0, 1116.0, 6076.115 / 3600          # lb/ft^2, ft/s; ft/s per knot


def _qc_of_cas(vc):
    """Impact pressure of a calibrated airspeed (ft/s): isentropic below a0, Rayleigh's pitot formula above."""
    m = vc / A0
    if m <= 1.0:
        return P0 * ((1 + 0.2 * m * m) ** 3.5 - 1)
    return P0 * (166.9215801 * m ** 7 / (7 * m * m - 1) ** 2.5 - 1)


def test_card_57_gives_qc_at_m_0_9_30000_ft(arrow, trim_09):
    # the report's known answer: 40 M^2 P/P0 = 9.623 V, card 57 at M 0.9 is 1806.1/4000: qc/100 = 4.345 V
    v = arrow.settle("IC", set=settings(arrow, trim_09.state, trim_09.controls))
    assert v["-40M2P"] == pytest.approx(-9.623, rel=1e-3)
    assert v["qc/100"] == pytest.approx(4.345, rel=5e-3)


def test_the_cas_card_is_the_pitot_law_at_its_taps_and_the_asi_reads_346_kt(arrow, trim_09):
    taps, fractions = CAS_CARD
    for qc, f in zip(taps, fractions):
        if qc > 0:
            assert _qc_of_cas(1000.0 * f * KT) == pytest.approx(qc, rel=2e-5), qc
    assert _qc_of_cas(A0) == pytest.approx(taps[10], abs=0.05)          # the tap at Vc = a0
    v = arrow.settle("IC", set=settings(arrow, trim_09.state, trim_09.controls))
    cas = v["cas/10"] * 10
    assert cas == pytest.approx(584.0 / KT, rel=0.01)                   # qc 434.5 lb/ft^2: 584 ft/s, 346 kt
    # between taps the card is a chord of the law: within 1 % of the law's airspeed here
    lo, hi = 0.0, 2 * A0
    for _ in range(60):
        lo, hi = ((lo + hi) / 2, hi) if _qc_of_cas((lo + hi) / 2) < v["qc/100"] * 100 else (lo, (lo + hi) / 2)
    assert cas == pytest.approx(lo / KT, rel=0.01) and cas != pytest.approx(lo / KT, rel=1e-4)


def test_one_g_lateral_is_5_5_volts_on_y_over_10000(ref, arrow, trim_09):
    x = trim_09.state + np.array([0, 0, 3.0, 0, 0, 0, 0, 0, 0, 0])      # 3 deg of sideslip
    v = arrow.settle("IC", set=settings(arrow, x, trim_09.controls))
    assert v["10ny"] == pytest.approx(v["Y/10000"] * 10 / 5.5, rel=1e-12)     # 5.5 V on Y/10,000 is 1 g
    Y = ref.signals(x, trim_09.controls)["Y"]                            # the reference's side force
    assert v["10ny"] / 10 == pytest.approx(Y / 55000.0, rel=1e-6) and v["10ny"] < -1.0


def test_the_ay_lamp_lights_above_0_3_g_and_goes_out_below_0_2_g(ref):
    # released from 7 deg of sideslip, dampers out: |n_y| starts near 0.4 g and the Dutch roll decays through both
    sc = Scenario(name="ay", patch=PATCH, mach=0.9, alt=30000.0, ics={"beta": 7.0}, t_end=6.0, dampers=(),
                  record=["10ny", "ay_lamp"])
    rec = fly(sc, ref).recording
    ny, lamp = np.abs(rec.volts("10ny")) / 10, rec.volts("ay_lamp") > 50.0
    assert ny[0] > 0.3 and lamp[0]
    change = np.flatnonzero(np.diff(lamp.astype(int)))
    assert len(change) >= 2                                              # out, and on again on a later swing
    for i in change:
        if lamp[i]:                                                      # going out: below 0.2 g, never above
            assert ny[i + 1] < 0.2 + 1e-3 and ny[i] >= 0.2 - 1e-3
        else:                                                            # lighting: above 0.3 g
            assert ny[i + 1] > 0.3 - 1e-3
    between = (ny > 0.21) & (ny < 0.29)
    assert between.any() and lamp[between].any() and (~lamp[between]).any()   # the dead band holds either


def test_every_instrument_line_reads_the_reference(ref, arrow, trim_09):
    x = trim_09.state + np.array([20.0, 1.0, 2.0, 5.0, 2.0, 3.0, 15.0, 4.0, 30.0, 500.0])
    readings = {r.net: r for r in static_check(arrow, x, Controls(trim_09.de, trim_09.pla, dr=1.0), ref)}
    for net in DISPLAY_NETS + ("qc/100", "10ny", "-HE/2000", "-HA/1000", "HR/500"):
        if net == "ay_lamp":
            continue
        assert abs(readings[net].error) < 1e-5, net


def test_the_sheets_cas_card_is_the_references(arrow):
    card = arrow.patch.blocks["C_CAS"].options
    assert (tuple(card["taps"]), tuple(card["values"])) == CAS_CARD
