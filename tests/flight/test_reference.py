"""The engineering-units reference: its card lookup, its rates, its integration."""
import numpy as np
import pytest

from arrow_analog.flight.reference import STATE, Controls


def test_card_lookup_is_np_interp_to_the_bit(ref):
    # the reference reads each card with np.interp's arithmetic in plain Python: the same bits,
    # at the taps, just beside them, between them and beyond both ends
    rng = np.random.default_rng(1958)
    for n, card in ref.cards.items():
        if card.blank:
            continue
        taps = np.asarray(card.taps, float)
        vals = np.asarray(card.fractions, float) / card.scale
        span = taps[-1] - taps[0]
        xs = np.concatenate([taps, np.nextafter(taps, np.inf), np.nextafter(taps, -np.inf),
                             rng.uniform(taps[0] - 0.1 * span, taps[-1] + 0.1 * span, 200)])
        want = np.interp(xs, taps, vals)
        got = np.array([ref.f(n, x) for x in xs])
        assert np.array_equal(got, want), n


def test_derivatives_are_the_signals_rates(ref, trim_09):
    # off trim in every state and control, so that no rate is zero by symmetry
    x = trim_09.state + np.array([40.0, 1.5, 2.0, 10.0, 2.0, 3.0, 20.0, -3.0, 5.0, 2000.0])
    u = Controls(trim_09.de - 2.0, 1.4, da=2.0, dr=-1.5)
    s = ref.signals(x, u)
    d = ref.derivatives(x, u)
    assert np.all(d != 0.0)
    assert d.tolist() == [s[f"{name}dot"] for name in ("V", "alpha", "beta", "p", "q", "r", "phi", "theta",
                                                       "psi", "h")]
    assert [s[name] for name in STATE] == list(x)


def test_sixty_seconds_from_trim_holds_altitude_and_speed(ref, trim_09):
    # steady flight stays put: from the trim (its rates below 1e-7) the reference drifts some 4e-6 ft and
    # 4e-7 ft/s in a minute, while a start only 1e-4 deg of alpha off the trim drifts 0.017 ft and fails
    tr = trim_09
    t, X = ref.simulate(tr.state, 60.0, tr.controls, t_eval=np.linspace(0, 60, 601))
    assert t[-1] == 60.0 and X.shape == (601, 10)
    assert np.max(np.abs(X[:, 9] - 30000)) < 1e-2
    assert np.max(np.abs(X[:, 0] - tr.V)) < 1e-3


def test_constant_controls_need_no_step_limit(ref, trim_09):
    # controls given as a function of time are integrated with a 5 ms step limit, a constant Controls
    # without: from beside the M 0.9 and 30,000 ft taps (the cards' kinks), the two agree to the tolerance
    x0 = trim_09.state + np.array([30.0, 1.0, 2.0, 5.0, 2.0, 1.0, 10.0, 3.0, 0.0, 0.0])
    t = np.linspace(0, 3, 31)
    _, free = ref.simulate(x0, 3.0, trim_09.controls, t_eval=t)
    _, limited = ref.simulate(x0, 3.0, lambda _t: trim_09.controls, t_eval=t)
    moved = np.ptp(limited, axis=0)
    assert np.all(moved[:8] > 0.1) and moved[9] > 100.0         # the flight really moved (psi barely)
    assert np.max(np.abs(free - limited) / np.maximum(moved, 1.0)) < 1e-7


def test_the_full_equations_level_flight_keeps_theta_equal_to_alpha(ref):
    # at M 0.3, 5,000 ft (alpha near 11 deg) level flight is h' = 0: sheet 1's small-angle h' makes it
    # tan theta = alpha/57.3, the exact one theta = alpha; and the exact resolution of lift needs more alpha
    from arrow_analog.flight.trim import trim
    old, full = trim(0.3, 5000.0, ref), trim(0.3, 5000.0, ref.variant(equations="full"))
    assert np.tan(np.radians(old.theta)) == pytest.approx(old.alpha / 57.3, rel=1e-9)
    assert full.theta == pytest.approx(full.alpha, abs=1e-9)
    # lift's normal component L cos alpha: about 1 - cos 11 deg = 1.8 % short, made up by CL_alpha
    assert full.alpha - old.alpha == pytest.approx(0.0184 * old.CL / (ref.lift(0.3, 5000.0, 1.0, 0.0)[2] / 57.3),
                                                   rel=0.15)


def test_the_full_equations_side_force_has_minus_d_sin_beta(ref, trim_09):
    # sheet 1 resolves lift and drag through alpha only: its body side force is the side force Y alone
    x = trim_09.state + np.array([0, 0, 4.0, 0, 0, 0, 0, 0, 0, 0])
    u = trim_09.controls
    old, full = ref.signals(x, u), ref.variant(equations="full").signals(x, u)
    assert old["Fy/m"] == old["Y/m"] == full["Y/m"]
    assert full["Fy/m"] - old["Fy/m"] == pytest.approx(-old["D"] * np.sin(np.radians(4.0)) / 1710.0, rel=1e-12)
    assert abs(full["betadot"] - old["betadot"]) > 0.01                  # and beta' feels it


def test_a_damper_needs_a_name_the_reference_knows(ref):
    with pytest.raises(ValueError, match="unknown damper 'pich'"):
        ref.variant(dampers=("pich",))
    with pytest.raises(ValueError, match="equations"):
        ref.variant(equations="1959")
    assert ref.variant(dampers=("yaw",)).states[-3:] == ("gyro lag", "ny lag", "rudder actuator")
    assert len(ref.states) == 10
