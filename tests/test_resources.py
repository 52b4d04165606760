"""The shipped data: found through importlib.resources, by folder and by name."""
from pathlib import Path

import pytest

import arrow_analog

from arrow_analog.resources import FOLDERS, data_path, data_root, shipped

ROOT = Path(__file__).resolve().parent.parent


def test_every_shipped_folder_is_there_with_its_files():
    assert (data_path("cards") / "cg29.yaml").is_file() and (data_path("cards") / "cg29.errata.yaml").is_file()
    sheets = {f.name for f in data_path("patches", "arrow").glob("*.yaml")}
    assert len(sheets) == 25 and {"3.11-high-incidence-pitch.yaml", "3.12-high-incidence-sideslip.yaml",
                                  "3.13-ground-reaction.yaml", "3.14-ground-effect.yaml",
                                  "3.15-undercarriage.yaml"} <= sheets
    for name in ("arrow_elevator_doublet.yaml", "arrow_takeoff.yaml", "arrow_landing.yaml"):
        assert (data_path("examples") / name).is_file()
    assert {p.name for p in data_root().iterdir()} >= set(FOLDERS)


def test_the_data_is_the_packages_own_or_in_a_checkout_the_repositorys():
    package = Path(arrow_analog.__file__).resolve().parent
    if (package / "data").is_dir():                       # an installed wheel: package data
        assert data_root() == package / "data"
    else:                                                 # a source checkout (editable install)
        assert package.parent == ROOT and data_root() == ROOT


@pytest.mark.parametrize("name, where", [("arrow", "patches/arrow"), ("oscillator", "examples/oscillator.yaml"),
                                         ("oscillator.yaml", "examples/oscillator.yaml"),
                                         ("arrow_rudder_doublet", "examples/arrow_rudder_doublet.yaml")])
def test_a_shipped_example_or_patch_is_found_by_name(name, where):
    assert shipped(name) == data_root() / where


@pytest.mark.parametrize("name", ["", "nothing", "../cards/cg29", "examples/oscillator", ".hidden", "/etc/passwd"])
def test_anything_else_is_not_shipped(name):
    assert shipped(name) is None


def test_only_the_shipped_folders_are_served():
    with pytest.raises(ValueError, match="shipped data lives in cards, patches, examples"):
        data_path("..", "secrets")


# --------------------------------------------------------------------------- the cache's small entries
def test_kept_gives_back_what_keep_kept_for_its_key_only(tmp_path, monkeypatch):
    from arrow_analog.resources import keep, kept
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    key, other = "ab" * 32, "ab" * 20 + "cd" * 12            # the same first 40 characters: the same file
    assert kept("things", key) is None
    keep("things", key, {"order": ["P1", ["loop", ["A"], ["A"]]], "x": 0.1 + 0.2})
    assert kept("things", key) == {"order": ["P1", ["loop", ["A"], ["A"]]], "x": 0.30000000000000004}
    assert kept("things", other) is None                       # another key's entry is not given out
    (tmp_path / "things" / f"{key[:40]}.json").write_text('{"key": "')
    assert kept("things", key) is None
    assert not [f for f in (tmp_path / "things").iterdir() if f.name.startswith(".")]   # no part-written file


def test_keep_passes_over_a_cache_it_cannot_write_and_prunes_a_full_folder(tmp_path, monkeypatch):
    import os
    from arrow_analog import resources
    (tmp_path / "file").write_text("")
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path / "file" / "cache"))
    resources.keep("things", "00" * 32, 1)                     # a file where the folder would be: nothing raised
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(resources, "KEEP_MOST", 10)
    for i in range(11):
        resources.keep("things", f"{i:040x}" + "0" * 24, i)
        os.utime(tmp_path / "cache" / "things" / f"{i:040x}.json", ns=(i * 10**9, i * 10**9))
    left = sorted(int(f.stem, 16) for f in (tmp_path / "cache" / "things").glob("*.json"))
    assert left == list(range(5, 11))                          # the older half gone, the newest kept
    assert resources.kept("things", f"{10:040x}" + "0" * 24) == 10
