"""Recordings: volts and engineering units, CSV and NPZ round trips, free names, the overload report."""
import csv
import io
import sys

import numpy as np
import pytest

from arrow_analog.recording import Overload, Recording, free_name, may_write


@pytest.fixture
def rec():
    t = np.arange(5) * 0.25
    data = np.column_stack([40 * t, -100 * np.sin(t), np.full_like(t, 1 / 3)])
    return Recording(t=t, data=data,
                     nets={"40M": ("Mach", "1", 40.0), "-h/800": ("altitude", "ft", -1 / 800),
                           "x": ("x", "V", 1.0)},
                     overloads=[Overload("A2", "summer", "3.4", 0.75, 123.456, 0.25),
                                Overload("I1", "integrator", "3.1", 0.5, 100.0, 0.5)],
                     status="halted at first overload, t = 1 s", dt=0.25, method="heun")


def test_volts_and_engineering_units(rec):
    np.testing.assert_array_equal(rec.volts("40M"), 40 * rec.t)
    np.testing.assert_allclose(rec.eng("40M"), rec.t, rtol=1e-15)          # volts / scale
    np.testing.assert_allclose(rec.eng("-h/800"), 800 * 100 * np.sin(rec.t), rtol=1e-15)
    with pytest.raises(KeyError, match="net 'y' was not recorded"):
        rec.volts("y")
    assert rec.peaks() == {"40M": 40.0, "-h/800": pytest.approx(100 * np.sin(1.0)), "x": 1 / 3}


def test_npz_round_trip_is_exact(rec, tmp_path):
    path = rec.save(tmp_path / "r.npz")
    back = Recording.load(path)
    assert np.array_equal(back.t, rec.t) and np.array_equal(back.data, rec.data)
    assert back.nets == rec.nets and back.overloads == rec.overloads
    assert (back.status, back.dt, back.method) == (rec.status, rec.dt, rec.method)


def test_npz_round_trip_of_an_empty_recording(tmp_path):
    empty = Recording(t=np.zeros(0), data=np.zeros((0, 0)), nets={})
    back = Recording.load(empty.save(tmp_path / "e.npz"))
    assert back.data.shape == (0, 0) and back.nets == {} and back.overloads == [] and back.status == "completed"


def test_csv_has_a_header_a_units_row_and_exact_values(rec, tmp_path):
    path = rec.save(tmp_path / "r.csv")
    rows = list(csv.reader(io.StringIO(path.read_text(encoding="utf-8"))))
    assert rows[0] == ["t", "40M", "-h/800", "x"]
    assert rows[1] == [f"s ({rec.status})", "V (40 V/1)", "V (-0.00125 V/ft)", "V (1 V/V)"]   # cut short: says so
    assert rec.status.startswith("halted")
    values = np.array(rows[2:], dtype=float)
    assert np.array_equal(values[:, 0], rec.t) and np.array_equal(values[:, 1:], rec.data)   # repr: no digits lost


@pytest.mark.parametrize("rows", [0, 1, 25_001])
def test_csv_rows_are_the_csv_writers_to_the_byte(tmp_path, monkeypatch, rows):
    # the rows are joined by hand (a third faster), in blocks: the same text as Python's csv writer gives,
    # signed zeros, NaN and infinities, and across a block's end, included
    import arrow_analog.recording as recording
    monkeypatch.setattr(recording, "CSV_BLOCK", 10_000)
    t = np.arange(rows) * 1e-3
    data = np.random.default_rng(3).standard_normal((rows, 3)) * 50
    if rows:
        data[0, 0], data[-1, 1], data[-1, 2] = -0.0, np.nan, -np.inf
    rec = Recording(t=t, data=data, nets={"a": ("x", "V", 1.0), "b": ("y", "m", 2.0), "c": ("z", "s", -1.0)})
    written = rec.save(tmp_path / "r.csv").read_bytes().decode("utf-8")
    f = io.StringIO(newline="")
    w = csv.writer(f)
    w.writerow(["t", "a", "b", "c"])
    w.writerow(["s", "V (1 V/V)", "V (2 V/m)", "V (-1 V/s)"])
    w.writerows([u, *row] for u, row in zip(t.tolist(), data.tolist()))
    assert written == f.getvalue()


def test_save_refuses_to_overwrite_unless_asked(rec, tmp_path):
    path = tmp_path / "r.npz"
    path.write_bytes(b"earlier")
    with pytest.raises(FileExistsError, match="exists; not overwritten"):
        rec.save(path)
    assert path.read_bytes() == b"earlier"
    rec.save(path, overwrite=True)
    assert np.array_equal(Recording.load(path).data, rec.data)


def test_free_name_never_names_a_file_that_exists(tmp_path):
    p = tmp_path / "run.csv"
    assert free_name(p) == p
    p.touch()
    assert free_name(p) == tmp_path / "run-1.csv"
    (tmp_path / "run-1.csv").touch()
    (tmp_path / "run-3.csv").touch()
    assert free_name(p) == tmp_path / "run-2.csv"


def test_may_write_asks_only_on_a_terminal(tmp_path, monkeypatch):
    p = tmp_path / "r.png"
    assert may_write(p)                                  # new
    p.touch()
    monkeypatch.setattr(sys, "stdin", io.StringIO(""))   # not a terminal: no
    assert not may_write(p) and may_write(p, force=True)

    class Terminal(io.StringIO):
        def isatty(self):
            return True
    monkeypatch.setattr(sys, "stdin", Terminal())
    monkeypatch.delenv("CI", raising=False)
    answers = iter(["y", "no"])
    monkeypatch.setattr("builtins.input", lambda prompt: next(answers))
    assert may_write(p) and not may_write(p)
    monkeypatch.setenv("CI", "true")                     # in CI nobody answers: no
    assert not may_write(p)


def test_overload_report_in_order_of_first_time(rec):
    lines = rec.overload_report().splitlines()
    assert lines[0] == "Overloads: 2 amplifiers (halted at first overload, t = 1 s)"
    assert lines[1].split() == ["element", "kind", "sheet", "first", "(s)", "peak", "|V|", "over", "(s)"]
    assert lines[2].split() == ["I1", "integrator", "3.1", "0.5000", "100.00", "0.5000"]
    assert lines[3].split() == ["A2", "summer", "3.4", "0.7500", "123.46", "0.2500"]
    one = Recording(t=rec.t, data=rec.data, nets=rec.nets, overloads=rec.overloads[:1])
    assert one.overload_report().splitlines()[0] == "Overloads: 1 amplifier"
    none = Recording(t=rec.t, data=rec.data, nets=rec.nets)
    assert none.overload_report() == ("Overloads: none (every amplifier and servo command stayed within ±100 V, "
                                     "every card wiper on its taps)")
