"""The patch flown against the reference flown through the same inputs: every integrator within 0.05 V."""
import numpy as np
import pytest

from arrow_analog.flight.agreement import agreement
from arrow_analog.flight.arrow import PATCH, state_integrators
from arrow_analog.flight.reference import STATE
from arrow_analog.flight.scenario import Scenario, fly, load_scenario
from arrow_analog.resources import data_path


def _every_integrator(sc, arrow):
    sc.t_end = 20.0
    sc.record = [net for _, net in state_integrators(arrow.patch).values()]
    return sc


@pytest.mark.parametrize("case", ["arrow_elevator_doublet", "arrow_rudder_doublet", "arrow_aileron_pulse"])
def test_every_integrator_agrees_with_the_reference_within_0_05_V(ref, arrow, case):
    sc = _every_integrator(load_scenario(data_path("examples", f"{case}.yaml")), arrow)
    flight = fly(sc, ref)
    assert not flight.recording.overloads
    errors = agreement(flight, ref)
    assert set(errors) == set(STATE)
    assert max(errors.values()) < 0.05, errors
    # and the input really moved the aircraft (the comparison is not of two flat lines)
    moved = "2q" if "elevator" in case else "p/4"
    assert np.ptp(flight.recording.volts(moved)) > 5.0


def test_a_scenario_with_explicit_ics_agrees_with_the_reference(ref, arrow):
    sc = _every_integrator(load_scenario(data_path("examples", "arrow_sideslip_release.yaml")), arrow)
    flight = fly(sc, ref)
    assert flight.recording.volts("2b")[0] == pytest.approx(6.0)        # beta starts at 3 degrees
    errors = agreement(flight, ref)
    assert max(errors.values()) < 0.05, errors


def test_a_sine_input_agrees_with_the_reference(ref, arrow):
    # the kernel's sine on the aileron input against signals.evaluate's in the reference: no other test flies one
    sc = Scenario(name="aileron sine", patch=PATCH, mach=0.9, alt=30000.0, t_end=10.0,
                  inputs={"da": {"sine": {"amplitude": 2.0, "freq_hz": 0.5, "phase_deg": 30.0}}})
    sc.record = [net for _, net in state_integrators(arrow.patch).values()] + ["2da"]
    flight = fly(sc, ref)
    da = flight.recording.volts("2da") / 2 - flight.trim.controls.da
    t = flight.recording.t
    assert np.max(np.abs(da - 2.0 * np.sin(np.pi * t + np.pi / 6))) < 1e-9       # the kernel's sine, in degrees
    errors = agreement(flight, ref)
    assert max(errors.values()) < 0.05, errors
    assert np.ptp(flight.recording.volts("p/4")) > 2.0
