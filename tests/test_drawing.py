"""The drawing worker (arrow_analog.drawing): the same files and lines as drawing in the command's
own process, its errors reported as the command's, and Ctrl-C leaving no partial file or process.

Each command runs in a fresh Python (``python -c``), as a user's would: the worker is forked only
where numba is not yet imported, which in this test process it soon is.  ``ARROW_ANALOG_DRAW_HERE=1``
is the worker forced off.
"""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from arrow_analog import drawing

ROOT = Path(__file__).resolve().parent.parent

#: the start of each command: drawing.DRAWINGS wrapped to note where each drawing was made
PRELUDE = """
import os, sys
from arrow_analog import drawing, plots
from arrow_analog.cli import main
COMMAND = os.getpid()

def noted(name, draw):
    def draw_and_note(rec, **kw):
        with open("drawn.txt", "a") as f:
            f.write(f"{name}: {'the worker' if os.getpid() != COMMAND else 'the command'}\\n")
        return draw(rec, **kw)
    return draw_and_note

drawing.DRAWINGS.update({name: noted(name, draw) for name, draw in drawing.DRAWINGS.items()})
"""


def _start(folder, argv, here, patch=""):
    """The command ``arrow-analog ARGV`` started in ``folder`` (its own process group, as at a terminal),
    the worker on (``here`` False) or off."""
    env = {**os.environ, drawing.HERE: "1" if here else "0", "PYTHONPATH": str(ROOT)}
    script = PRELUDE + patch + f"\nsys.exit(main({list(argv)!r}))\n"
    return subprocess.Popen([sys.executable, "-c", script], cwd=folder, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def _run(folder, argv, here, patch=""):
    folder.mkdir(parents=True, exist_ok=True)
    p = _start(folder, argv, here, patch)
    out, err = p.communicate(timeout=300)
    return p.returncode, out, err


def _files(folder):
    """Every file under folder/out, by name: its bytes."""
    out = folder / "out"
    return {p.name: p.read_bytes() for p in sorted(out.iterdir())} if out.is_dir() else {}


def _drawn(folder):
    f = folder / "drawn.txt"
    return f.read_text().splitlines() if f.exists() else []


def _no_process_left(pgid):
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return True
    return False


def test_the_default_job_writes_the_same_files_and_lines_with_the_worker_and_without(tmp_path):
    argv = ["run", "--t-end", "3"]
    code, out, err = _run(tmp_path / "worker", argv, here=False)
    code_here, out_here, err_here = _run(tmp_path / "here", argv, here=True)
    assert code == code_here == 0, err + err_here
    assert out == out_here and "Traceback" not in err
    assert out.splitlines()[-3:] == ["recording: out/arrow_elevator_doublet.csv",
                                     "strip chart: out/arrow_elevator_doublet.png",
                                     "instrument panel at t = 2 s (the peak response): "
                                     "out/arrow_elevator_doublet-panel.png"]
    files, files_here = _files(tmp_path / "worker"), _files(tmp_path / "here")
    assert sorted(files) == ["arrow_elevator_doublet-panel.png", "arrow_elevator_doublet.csv",
                             "arrow_elevator_doublet.png"]
    assert files == files_here                             # the CSV, and the pictures too, to the byte
    assert _drawn(tmp_path / "worker") == ["strip chart: the worker", "panel: the worker"]
    assert _drawn(tmp_path / "here") == ["strip chart: the command", "panel: the command"]


FAILURES = {
    "the chart cannot be written": (
        "def full(rec, nets, path, **kw):\n"
        "    raise OSError(28, 'No space left on device', str(path))\n"
        "plots.strip_chart = full\n",
        "arrow-analog: out/arrow_elevator_doublet.png: No space left on device",
        ["arrow_elevator_doublet.csv"]),
    "the panel cannot be drawn": (
        "from arrow_analog.flight import panel\n"
        "def refuse(rec, path, at=None, **kw):\n"
        "    raise panel.PanelError(f'--at {at:g}: no such time')\n"
        "panel.panel_at = refuse\n",
        "arrow-analog: --at 2: no such time",
        ["arrow_elevator_doublet.csv", "arrow_elevator_doublet.png"]),
}


@pytest.mark.parametrize("failure", sorted(FAILURES))
def test_a_drawing_that_fails_in_the_worker_fails_the_command_as_it_would_in_process(tmp_path, failure):
    patch, message, written = FAILURES[failure]
    argv = ["run", "--t-end", "3"]
    code, out, err = _run(tmp_path / "worker", argv, here=False, patch=patch)
    code_here, out_here, err_here = _run(tmp_path / "here", argv, here=True, patch=patch)
    assert code == code_here == 1
    assert out == out_here
    assert err.splitlines()[-1] == err_here.splitlines()[-1] == message
    assert "Traceback" not in err + err_here
    assert sorted(_files(tmp_path / "worker")) == sorted(_files(tmp_path / "here")) == written
    assert "the worker" in _drawn(tmp_path / "worker")[0]


#: the chart's file is begun and then takes a minute: time to press Ctrl-C
SLOW_CHART = """
import time
from arrow_analog.resources import write_whole
def slow_save(fig, path, dpi=110):
    def write(tmp):
        tmp.write_bytes(b"half a chart")
        time.sleep(60)
    return write_whole(path, write)
plots.save = slow_save
"""


@pytest.mark.parametrize("here", [False, True], ids=["worker", "here"])
def test_ctrl_c_while_drawing_leaves_no_partial_file_and_no_process(tmp_path, here):
    p = _start(tmp_path, ["run", "--t-end", "3"], here, SLOW_CHART)
    part = tmp_path / "out" / ".arrow_elevator_doublet.png.part"
    end = time.monotonic() + 120
    while not part.exists() and p.poll() is None and time.monotonic() < end:
        time.sleep(0.05)
    assert part.exists(), p.communicate()
    os.killpg(p.pid, signal.SIGINT)                   # as a terminal sends it: to every process of the group
    out, err = p.communicate(timeout=60)
    assert p.returncode == 130 and err.splitlines()[-1] == "interrupted" and "Traceback" not in err
    files = _files(tmp_path)
    assert not [name for name in files if name.endswith(".part")] and "arrow_elevator_doublet.png" not in files
    assert "strip chart:" not in out
    assert _no_process_left(p.pid)                    # the worker ended and was waited for
    assert _drawn(tmp_path) == [f"strip chart: {'the command' if here else 'the worker'}"]


#: Ctrl-C in the second chunk of the flight, pressed at the terminal (the whole group has it); the
#: kernel (and numba with it) imported once the worker is forked, as the command itself does
CTRL_C_IN_FLIGHT = """
import signal
start_drawer = drawing.Drawer.__init__
def start_drawer_then_patch_the_kernel(self, *args, **kw):
    start_drawer(self, *args, **kw)
    from arrow_analog import kernel, machine
    real, calls = kernel.run, []
    def ctrl_c_in_the_second_chunk(*args):
        calls.append(1)
        if len(calls) == 2:
            os.killpg(os.getpgrp(), signal.SIGINT)
        return real(*args)
    kernel.run = ctrl_c_in_the_second_chunk
    machine.CHUNK_STEPS = {**machine.CHUNK_STEPS, "interpreter": 1000, "generated": 1000}
drawing.Drawer.__init__ = start_drawer_then_patch_the_kernel
"""


def test_ctrl_c_in_flight_cuts_the_run_short_and_the_worker_draws_what_was_simulated(tmp_path):
    argv = ["run", "oscillator", "--t-end", "10", "--engine", "interpreter", "--out", "cut.csv", "--plot", "cut.png"]
    p = _start(tmp_path, argv, False, CTRL_C_IN_FLIGHT)
    out, err = p.communicate(timeout=300)
    assert p.returncode == 130 and "Traceback" not in err, err
    assert "cut short: interrupted at t = 2 s" in out and out.splitlines()[-1] == "strip chart: cut.png"
    rows = (tmp_path / "cut.csv").read_text().splitlines()
    assert rows[1].startswith("s (interrupted at t = 2 s)") and len(rows) == 2 + 2001
    assert (tmp_path / "cut.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(tmp_path.glob(".*.part")) and _no_process_left(p.pid)
    assert _drawn(tmp_path) == ["strip chart: the worker"]


def test_no_worker_where_a_fork_is_unsafe_or_refused(monkeypatch):
    monkeypatch.setenv(drawing.HERE, "1")
    assert not drawing.can_fork()
    with drawing.Drawer() as drawer:                   # drawn here, each when its result is asked for
        assert drawer.pid is None
        assert hasattr(drawer.draw(None, [("strip chart", {"nets": [], "path": "x.png"})]), "__next__")
    monkeypatch.setenv(drawing.HERE, "0")
    monkeypatch.setitem(sys.modules, "numba", sys.modules.get("numba", drawing))
    assert not drawing.can_fork()                      # numba's threads may exist: no fork
