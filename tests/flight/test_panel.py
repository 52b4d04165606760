"""The instrument panel drawn from a recording's display nets, and the commands of issue 8:
``panel``, ``run --dampers``, ``modes`` side by side and ``--compare-equations``."""
import numpy as np
import pytest

from arrow_analog.cli import main
from arrow_analog.flight.arrow import PATCH
from arrow_analog.flight.panel import (DISPLAY_NETS, INSTRUMENT_NETS, PanelError, load_recording, panel_at, panel_gif,
                                       peak_time, reading)
from arrow_analog.flight.scenario import Scenario, fly
from arrow_analog.plots import PANEL_LAYOUT, panel_figure
from arrow_analog.resources import data_path


@pytest.fixture(scope="module")
def flown(ref):
    """A 3 s rudder doublet at M 0.9, 30,000 ft, the dampers in, with the display nets recorded."""
    sc = Scenario(name="rudder doublet", patch=PATCH, mach=0.9, alt=30000.0, t_end=3.0, every=20,
                  inputs={"dr": {"doublet": {"t": 0.5, "width": 0.5, "v": 2.0}}},
                  record=["2b", "r"] + list(DISPLAY_NETS))
    return fly(sc, ref)


def test_the_instruments_read_the_flight_in_their_units(flown):
    rec = flown.recording
    start = reading(rec, 0)
    assert start["h"] == pytest.approx(30000.0) and start["mach"] == pytest.approx(0.9)
    assert start["cas"] == pytest.approx(346.0, rel=0.01) and start["nz"] == pytest.approx(1.0, abs=1e-3)
    assert start["theta"] == pytest.approx(flown.trim.theta) and not start["lamp"]
    t = peak_time(rec, ["2b", "r"])
    i = int(np.searchsorted(rec.t, t))
    assert 0.5 < t < 3.0 and abs(reading(rec, i)["beta"]) > 0.3          # the sideslip the rudder made


def test_the_panel_is_drawn_as_a_png_and_a_gif_and_read_back_from_csv(flown, tmp_path):
    rec = flown.recording
    rec.save(tmp_path / "f.csv")
    again = load_recording(tmp_path / "f.csv")
    assert np.allclose(again.eng("altimeter"), rec.eng("altimeter"), rtol=1e-6)
    png, t = panel_at(again, tmp_path / "p.png", at=1.0, title="doublet")
    assert t == pytest.approx(1.0, abs=0.02) and png.read_bytes()[:4] == b"\x89PNG"
    gif, n = panel_gif(again, tmp_path / "p.gif", fps=1.0)
    assert n == 4 and gif.read_bytes()[:6] == b"GIF89a"
    from PIL import Image
    assert Image.open(gif).n_frames == n
    with pytest.raises(PanelError, match="--at 9: the recording runs from 0 to 3 s"):
        panel_at(again, tmp_path / "q.png", at=9.0)


def test_a_recording_without_the_display_nets_says_which(ref, tmp_path):
    bare = fly(Scenario(name="x", patch=PATCH, mach=0.9, alt=30000.0, t_end=0.1, record=["2q"]), ref).recording
    with pytest.raises(PanelError, match="has no cas/10, machmeter"):
        panel_at(bare, tmp_path / "x.png")


def test_the_figure_has_the_eight_instruments():
    fig = panel_figure({"cas": 346, "mach": 0.9, "h": 30000, "lamp": True, "t": 1.0}, "title")
    titles = [ax.get_title() for ax in fig.axes]
    assert len(titles) == 8 == sum(len(row) for row in PANEL_LAYOUT)
    assert {"AIRSPEED  kt (CAS)", "MACH", "ATTITUDE", "ALTITUDE  ft", "ACCELERATION  g", "TURN AND SLIP",
            "HEADING", "VERTICAL SPEED  1000 ft/min"} == set(titles)
    assert set(INSTRUMENT_NETS) >= {"cas", "mach", "h", "vsi", "theta", "phi", "psi", "turn", "nz", "ny"}


def test_the_panel_command(flown, tmp_path, capsys):
    flown.recording.save(tmp_path / "f.npz")
    assert main(["panel", str(tmp_path / "f.npz"), "--at", "1.5", "--out", str(tmp_path / "a.png")]) == 0
    assert "instrument panel at t = 1.5" in capsys.readouterr().out and (tmp_path / "a.png").exists()
    assert main(["panel", str(tmp_path / "f.npz"), "--out", str(tmp_path / "a.png")]) == 1      # never overwrites
    assert "exists" in capsys.readouterr().err


def test_run_takes_dampers_and_none_flies_the_open_loop_machine(tmp_path, capsys):
    sc = str(data_path("examples", "arrow_rudder_doublet.yaml"))
    assert main(["run", sc, "--t-end", "1", "--dampers", "none", "--nets", "2dr,2drp", "--out",
                 str(tmp_path / "n.csv")]) == 0
    text = capsys.readouterr().out
    assert "dampers none" in text and "DR.offset = 0.0000 V" in text and "ENG_YD.offset = 0.0000 V" in text
    rows = [r.split(",") for r in (tmp_path / "n.csv").read_text().splitlines()[2:]]
    assert all(a == b for _t, a, b in rows)                              # the rudder is the pilot's
    assert main(["run", sc, "--t-end", "1", "--dampers", "pitch,yawl"]) == 1
    assert "--dampers: unknown damper 'yawl'" in capsys.readouterr().err


def test_modes_prints_the_augmentation_out_and_in_side_by_side(capsys):
    assert main(["modes", "--mach", "2.0", "--alt", "50000"]) == 0
    text = capsys.readouterr().out
    head = next(line for line in text.splitlines() if "dampers none" in line)
    assert head.split() == ["dampers", "none", "dampers", "all"]
    dutch = next(line for line in text.splitlines() if line.strip().startswith("Dutch roll"))
    assert "unstable" in dutch and "ζ -0.233" in dutch and "ζ +0.519" in dutch
    assert "modes of the engineering reference, dampers all" in text
