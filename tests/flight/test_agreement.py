"""The patch flown against the reference flown through the same inputs: every integrator within 0.05 V,
the dampers out and in; and the 1958 equations against the full ones."""
import numpy as np
import pytest

from arrow_analog.flight.agreement import agreement, compare_equations, equations_table
from arrow_analog.flight.arrow import PATCH, state_integrators
from arrow_analog.flight.reference import AUGMENTED, DAMPERS, STATE
from arrow_analog.flight.scenario import Scenario, fly, load_scenario
from arrow_analog.resources import data_path

#: what each case must have moved (net, volts peak to peak), so that no comparison is of two flat lines
MOVED = {"arrow_elevator_doublet": ("2q", 3.0), "arrow_rudder_doublet": ("2b", 1.0),
         "arrow_aileron_pulse": ("p/4", 1.0)}


def _every_integrator(sc, arrow, dampers=()):
    sc.t_end = 20.0
    sc.dampers = dampers
    names = STATE + AUGMENTED if dampers else STATE
    sc.record = [net for _, net in state_integrators(arrow.patch, names).values()]
    return sc


@pytest.mark.parametrize("dampers", [(), DAMPERS], ids=["dampers-out", "dampers-in"])
@pytest.mark.parametrize("case", sorted(MOVED))
def test_every_integrator_agrees_with_the_reference_within_0_05_V(ref, arrow, case, dampers):
    sc = _every_integrator(load_scenario(data_path("examples", f"{case}.yaml")), arrow, dampers)
    flight = fly(sc, ref)
    assert not flight.recording.overloads
    errors = agreement(flight, ref)
    # with the dampers in, their three states are compared too: the washout, the accelerometer, the actuator
    assert set(errors) == set(STATE + AUGMENTED if dampers else STATE)
    assert max(errors.values()) < 0.05, errors
    net, volts = MOVED[case]
    assert np.ptp(flight.recording.volts(net)) > volts


def test_a_scenario_with_explicit_ics_agrees_with_the_reference(ref, arrow):
    sc = _every_integrator(load_scenario(data_path("examples", "arrow_sideslip_release.yaml")), arrow, DAMPERS)
    flight = fly(sc, ref)
    assert flight.recording.volts("2b")[0] == pytest.approx(6.0)        # beta starts at 3 degrees
    errors = agreement(flight, ref)
    assert max(errors.values()) < 0.05, errors


def test_a_sine_input_agrees_with_the_reference(ref, arrow):
    # the kernel's sine on the aileron input against signals.evaluate's in the reference: no other test flies one
    sc = Scenario(name="aileron sine", patch=PATCH, mach=0.9, alt=30000.0, t_end=10.0, dampers=(),
                  inputs={"da": {"sine": {"amplitude": 2.0, "freq_hz": 0.5, "phase_deg": 30.0}}})
    sc.record = [net for _, net in state_integrators(arrow.patch).values()] + ["2da", "2dap"]
    flight = fly(sc, ref)
    da = flight.recording.volts("2dap") / 2 - flight.trim.controls.da
    t = flight.recording.t
    assert np.max(np.abs(da - 2.0 * np.sin(np.pi * t + np.pi / 6))) < 1e-9       # the kernel's sine, in degrees
    assert np.array_equal(flight.recording.volts("2da"), flight.recording.volts("2dap"))   # the dampers out
    errors = agreement(flight, ref)
    assert max(errors.values()) < 0.05, errors
    assert np.ptp(flight.recording.volts("p/4")) > 2.0


def test_the_full_equations_cost_little_at_cruise_and_more_at_high_alpha(ref):
    # the doublets at M 0.3/5,000 ft (alpha near 11 deg) and M 0.9/30,000 ft, 5 s, the dampers in
    rows = compare_equations(points=((0.3, 5000.0), (0.9, 30000.0)), ref=ref, t_end=5.0)
    slow, cruise = rows
    assert slow.trim_full.alpha - slow.trim_1958.alpha == pytest.approx(0.19, abs=0.03)
    assert abs(cruise.trim_full.alpha - cruise.trim_1958.alpha) < 0.01
    for name, state in (("elevator", "alpha"), ("rudder", "beta")):
        peak, diff = cruise.peaks[(name, state)]
        assert peak > 0.5 and diff < 0.01 * peak                 # at cruise the simplifications are invisible
        assert slow.peaks[(name, state)][1] > cruise.peaks[(name, state)][1]
    text = equations_table(rows).splitlines()
    assert text[0] == "trims and modes, 1958 / full:" and text[2].startswith("  M 0.3, 5k ft")
    assert "rudder doublet" in text[-4]
