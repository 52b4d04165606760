"""The scaling survey: the envelope runs fly without overload, and the survey reads each amplifier's peak."""
import numpy as np
import pytest

from arrow_analog.flight.arrow import PATCH
from arrow_analog.flight.scaling import ENVELOPE_INPUTS, ENVELOPE_POINTS, scaling_report, scaling_survey
from arrow_analog.flight.scenario import Scenario, fly


@pytest.mark.parametrize("mach,alt", [(0.3, 5000.0), (0.9, 30000.0), (1.5, 40000.0)])
@pytest.mark.parametrize("control,amount", [("de", 1.0), ("dr", 2.0)])
def test_envelope_runs_without_overload(ref, mach, alt, control, amount):
    assert (mach, alt) in ENVELOPE_POINTS
    assert {control: {"doublet": {"t": 1.0, "width": 1.0, "v": amount}}} in ENVELOPE_INPUTS.values()
    sc = Scenario(name="envelope", patch=PATCH, mach=mach, alt=alt, t_end=30.0, every=10, record=["2q", "r"],
                  inputs={control: {"doublet": {"t": 1.0, "width": 1.0, "v": amount}}})
    flight = fly(sc, ref)
    assert flight.recording.overloads == []
    assert np.ptp(flight.recording.volts("2q" if control == "de" else "r")) > 1.0


def test_the_survey_reads_each_amplifiers_peak(arrow, trim_09):
    survey = scaling_survey(points=((0.9, 30000.0),), inputs={"elevator": ENVELOPE_INPUTS["1 deg elevator doublet"]},
                            t_end=5.0)
    peaks = {p.block: p for p in survey}
    assert set(peaks) == set(arrow.amplifiers())
    assert [(p.sheet, p.block) for p in survey] == sorted((p.sheet, p.block) for p in survey)
    assert not any(p.overloaded for p in survey)
    # in 5 s the speed and height barely move: their integrators peak at the trim's V/50 and h/800
    assert peaks["I_V"].peak == pytest.approx(trim_09.V / 50, abs=0.05)
    assert peaks["I_H"].peak == pytest.approx(30000 / 800, abs=0.1)
    assert peaks["I_A"].peak > 2 * trim_09.alpha                 # the doublet raises alpha above its trim
    report = scaling_report(survey, low=5.0).splitlines()
    low = [p.block for p in survey if p.peak < 5.0]
    assert report[0] == f"scaling: {len(survey)} amplifiers over the envelope runs; 0 overloaded, {len(low)} under 5 V"
    assert report[-1] == f"flagged: {', '.join(low) or 'none'}"
