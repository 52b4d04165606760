"""Trim: steady level flight, and why there is none where there is none."""
import numpy as np
import pytest

from arrow_analog.flight import aircraft as ac
from arrow_analog.flight.reference import Reference
from arrow_analog.flight.trim import ALT_RANGE, MACH_RANGE, NoTrim, condition_problem, root_key, trim


def test_trim_m09_30000ft_is_the_reports_sanity_check(ref, trim_09):
    tr = trim_09
    # lift carries the weight: CL = W / (Q S), Q = 0.7 P M^2 with P/P0 from card 93
    q_dyn = 0.7 * ac.P0 * ref.f(93, 30000) * 0.81
    assert tr.CL == pytest.approx(ac.MASS * ac.G / (q_dyn * ac.S), rel=0.01)
    assert tr.CL == pytest.approx(0.13, abs=0.01) and 1.0 < tr.alpha < 5.0
    assert tr.V == pytest.approx(0.9 / ref.f(84, 30000))
    d = ref.derivatives(tr.state, tr.controls)
    assert np.max(np.abs(d)) < 1e-7


def test_no_trim_says_why(ref):
    with pytest.raises(NoTrim, match="thrust"):
        trim(2.4, 75000, ref)


# --------------------------------------------------------------------------- conditions off the cards (issue #12)
@pytest.mark.parametrize("mach, h, says", [
    (0.0, 30000, "M 0 is outside the trim's range 0 < M ≤ 2.5: level flight needs airspeed"),
    (-0.9, 30000, "M -0.9 is outside the trim's range 0 < M ≤ 2.5"),
    (2.6, 30000, "the cards' tables end at M 2.5"),
    (float("nan"), 30000, "Mach must be a finite number, not nan"),
    (True, 30000, "Mach must be a finite number, not True"),
    (0.9, -1000, "-1,000 ft is outside the cards' range: altitude 0 to 80,000 ft"),
    (0.9, 80001, "80,001 ft is outside the cards' range"),
    (0.9, float("inf"), "altitude must be a finite number of feet, not inf"),
])
def test_a_condition_off_the_cards_is_no_trim_and_says_the_range(ref, mach, h, says):
    with pytest.raises(NoTrim, match="^no level-flight trim: ") as info:
        trim(mach, h, ref)
    assert says in str(info.value) and info.value.thrust is None


def test_the_ranges_are_the_cards_tables_and_their_ends_are_inside(ref):
    # every card of cg29 runs over Mach 0-2.5 or over 0-80,000 ft: the trim's ranges are those
    ends = {(c.taps[0], c.taps[-1]) for c in ref.cards.values() if not c.blank}
    assert ends == {(MACH_RANGE[0], MACH_RANGE[1]), (ALT_RANGE[0], ALT_RANGE[1])}
    for mach, h in ((2.5, 0.0), (1e-6, 80000.0), (0.9, 0)):
        assert condition_problem(mach, h) is None
    assert trim(0.9, 0, ref).h == 0                         # sea level itself trims


# --------------------------------------------------------------------------- the root kept
def _solved_afresh(monkeypatch, tmp_path, *args, **kw):
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path / "afresh"))
    return trim(*args, **kw)


@pytest.mark.parametrize("mach, h, guess", [(0.9, 30000, None), (1.5, 50000, None), (2.0, 60000, None),
                                            (0.9, 30000, [2.0, 1.0, 4.0, 2.0])])
def test_a_kept_root_is_the_solvers_root_to_the_bit_and_needs_no_solver(tmp_path, monkeypatch, ref, mach, h, guess):
    import scipy.optimize
    afresh = _solved_afresh(monkeypatch, tmp_path, mach, h, ref, guess=guess)
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path / "kept"))
    first = trim(mach, h, ref, guess=guess)                  # solved, and its root kept
    monkeypatch.setattr(scipy.optimize, "fsolve", lambda *a, **k: pytest.fail("solved again"))
    again = trim(mach, h, Reference(), guess=guess)          # another reference of the same cards and settings
    assert first == afresh and again == afresh               # every field of the dataclass, exactly
    assert np.max(np.abs(ref.derivatives(again.state, again.controls))) < 1e-7


def test_a_root_is_kept_for_its_reference_and_start_only(ref):
    R = Reference
    base = root_key(0.9, 30000, [3.0, 0.0, 5.0, 3.0], ref)
    assert root_key(0.9, 30000, [3.0, 0.0, 5.0, 3.0], R()) == base
    others = [root_key(0.9, 30000, [3.0, 0.0, 5.0, 2.0], ref), root_key(0.9, 30001, [3.0, 0.0, 5.0, 3.0], ref),
              root_key(0.9, 30000, [3.0, 0.0, 5.0, 3.0], R(thrust="corrected")),
              root_key(0.9, 30000, [3.0, 0.0, 5.0, 3.0], R(equations="full")),
              root_key(0.9, 30000, [3.0, 0.0, 5.0, 3.0], R(dampers=("pitch",)))]
    assert len({base, *others}) == 6


@pytest.mark.parametrize("bad", ["", "[", '{"key": "KEY", "value": [1.0, 2.0]}', '{"key": "KEY", "value": "x"}',
                                 '{"key": "KEY", "value": [3.0, 0.0, 5.0, 3.0]}'])
def test_a_damaged_or_wrong_kept_root_is_solved_again(tmp_path, monkeypatch, ref, bad):
    afresh = _solved_afresh(monkeypatch, tmp_path, 0.9, 30000, ref)
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path / "kept"))
    key = root_key(0.9, 30000, [3.0, 0.0, 5.0, 3.0], ref)
    (tmp_path / "kept" / "trims").mkdir(parents=True)
    entry = tmp_path / "kept" / "trims" / f"{key[:40]}.json"
    entry.write_text(bad.replace("KEY", key))                 # the last: whole, but not a trim (its residual)
    assert trim(0.9, 30000, ref) == afresh
    assert trim(0.9, 30000, ref) == afresh                    # mended: read back now


def test_no_trim_from_a_kept_root_says_what_the_solved_one_said(tmp_path, monkeypatch, ref):
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    said = []
    for _ in range(2):
        with pytest.raises(NoTrim, match="thrust") as e:
            trim(2.4, 75000, ref)
        said.append(str(e.value))
    assert said[0] == said[1]
