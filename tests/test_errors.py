"""One base for every error about what the package is given, each also the builtin a caller expects."""
import pytest

from arrow_analog.cards import CardError
from arrow_analog.errors import AnalogError, LoopError, PatchError, Problem, SettingError
from arrow_analog.flight.scenario import ScenarioError
from arrow_analog.flight.trim import NoTrim


@pytest.mark.parametrize("cls, builtin", [(PatchError, ValueError), (SettingError, KeyError),
                                          (SettingError, ValueError), (LoopError, RuntimeError),
                                          (CardError, ValueError), (ScenarioError, ValueError),
                                          (NoTrim, ValueError)])
def test_each_error_is_an_AnalogError_and_its_builtin(cls, builtin):
    assert issubclass(cls, AnalogError) and issubclass(cls, builtin)


def test_a_patch_error_lists_its_problems_where_they_are():
    e = PatchError([Problem("a.yaml", 3, "P1", "k = 2 is outside [0, 1]"), Problem("b.yaml", None, None, "empty sheet")])
    assert str(e) == "a.yaml:3: P1: k = 2 is outside [0, 1]\nb.yaml: empty sheet"
    assert len(e.problems) == 2


def test_the_machine_api_raises_setting_errors_in_plain_words(example):
    m = example("decay")
    with pytest.raises(SettingError) as e:
        m.set("P9.k", 0.1)
    assert str(e.value) == "no block 'P9'"                              # not KeyError's quoted repr
    with pytest.raises(SettingError, match="has no parameter 'gain'"):
        m.get("P1.gain")
    with pytest.raises(SettingError, match="not a finite number"):
        m.set("P1.k", float("nan"))


def test_the_command_catches_the_one_type(capsys):
    from arrow_analog.cli import main
    assert main(["run", "oscillator", "--t-end", "1", "--set", "I1.c=2"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("arrow-analog: I1.c is fixed when the patch is loaded") and "Traceback" not in err
