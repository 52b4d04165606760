"""The command line: exit codes, no tracebacks, files never overwritten unasked."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from arrow_analog import plots
from arrow_analog.cli import main
from arrow_analog.recording import Recording

ROOT = Path(__file__).resolve().parent.parent


def test_run_writes_recording_and_plot_and_refuses_to_overwrite(tmp_path, capsys):
    out, png = tmp_path / "r.npz", tmp_path / "r.png"
    args = ["run", str(ROOT / "examples/overload.yaml"), "--t-end", "12", "--out", str(out), "--plot", str(png)]
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "Overloads: 2 amplifiers" in text and "A1" in text
    rec = Recording.load(out)
    assert rec.volts("x")[-1] == pytest.approx(20.0, abs=0.02) and len(rec.overloads) == 2
    assert {o.element for o in rec.overloads} == {"A1", "I1"}
    assert png.read_bytes()[:4] == b"\x89PNG"
    before = out.read_bytes()
    assert main(args) == 1                              # exists: refused, untouched
    assert out.read_bytes() == before
    assert main(args + ["--force"]) == 0


def test_run_csv_has_units_row(tmp_path):
    out = tmp_path / "r.csv"
    assert main(["run", str(ROOT / "examples/decay.yaml"), "--t-end", "1", "--every", "100", "--out", str(out)]) == 0
    rows = out.read_text().splitlines()
    assert rows[0].startswith("t,") and rows[1].startswith("s,") and len(rows) == 2 + 11


def test_set_changes_a_parameter(tmp_path, capsys):
    assert main(["run", str(ROOT / "examples/decay.yaml"), "--t-end", "1", "--set", "P1.k=0.25", "--nets", "x"]) == 0
    assert f"{100 * np.exp(-0.25):.4f}" in capsys.readouterr().out


def test_check_lists_every_problem_without_traceback(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("blocks:\n  - {name: P1, kind: pot, in: +ref, k: 2, out: x}\n"
                   "  - {name: A1, kind: summer, in: {nope: 1}, out: y}\n")
    r = subprocess.run([sys.executable, "-m", "arrow_analog.cli", "check", str(bad)], capture_output=True, text=True)
    assert r.returncode == 1 and "Traceback" not in r.stdout + r.stderr
    assert f"{bad}:2: P1: k = 2 is outside [0, 1]" in r.stdout
    # the same command in this process (the module's exit status is main's return value)
    bad.write_text("blocks:\n  - {name: A1, kind: summer, in: {nope: 1}, out: y}\n")
    assert main(["check", str(bad)]) == 1 and "unknown net 'nope'" in capsys.readouterr().out
    assert main(["check", str(ROOT / "examples/division.yaml")]) == 0 and "clean" in capsys.readouterr().out


def test_run_of_a_bad_patch_fails_cleanly(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("blocks: [{name: P1, kind: pot, in: +ref, k: 2, out: x}]\n")
    assert main(["run", str(bad)]) == 1
    assert "k = 2 is outside" in capsys.readouterr().err


def _card(number, name, tap_kind="mach", printed=None, scale="0.5"):
    return {"number": number, "name": name, "ascii": name, "tap_kind": tap_kind, "scale": scale,
            "load_resistor": 1.0, "input": "-100v", "output": "40M",
            "printed": printed or [f"{0.1 * i:.1f}" for i in range(13)]}


def test_cards_lists_and_plots(tmp_path, capsys):
    assert main(["cards"]) == 0                        # the report's cards: listed, not drawn
    text = capsys.readouterr().out
    assert "CL_alpha_R" in text and "blank" in text
    mine = tmp_path / "mine.yaml"                      # two cards and a blank one: one PNG per card drawn
    mine.write_text(yaml.safe_dump({"card_set": "mine", "cards": [
        _card(1, "f_one"), _card(2, "blank_two", "blank", [""] * 13, ""),
        _card(3, "f_three", "altitude")]}), encoding="utf-8")
    plots = tmp_path / "plots"
    assert main(["cards", "--path", str(mine), "--plot", str(plots)]) == 0
    text = capsys.readouterr().out
    assert "f_one" in text and "blank" in text and f"2 card plots in {plots}" in text
    pngs = sorted(plots.glob("*.png"))
    assert [p.name for p in pngs] == ["card01_f_one.png", "card03_f_three.png"]
    assert all(p.read_bytes()[:4] == b"\x89PNG" for p in pngs)
    assert main(["cards", "--path", str(tmp_path / "none.yaml")]) == 1
    assert "cannot read" in capsys.readouterr().err


def test_every_example_runs_from_the_command_line(capsys):
    for f in sorted((ROOT / "examples").glob("*.yaml")):
        if f.name.startswith("sweep_"):               # a sweep is flown by 'sweep' (tests/flight/test_sweep.py)
            assert main(["run", str(f)]) == 1
            assert f"is a sweep: fly it with 'arrow-analog sweep {f}'" in capsys.readouterr().err
            continue
        assert main(["run", str(f), "--t-end", "1"]) == 0, f


def test_static_check_command(capsys):
    assert main(["check", str(ROOT / "patches/arrow"), "--static"]) == 0
    out = capsys.readouterr().out
    assert "0 differ by more than 0.1 V" in out and "dampers all" in out


def test_static_check_off_trim_catches_a_mispatched_damper_pot(tmp_path, capsys):
    # the yaw damper's K12 pot set at half: at the trim no yaw rate flows through it, so only the
    # check with the state moved off the trim (--at) sees it, downstream of the pot
    import shutil
    sheets = tmp_path / "arrow"
    shutil.copytree(ROOT / "patches/arrow", sheets)
    f = sheets / "3.23-yaw-damper.yaml"
    text = f.read_text()
    assert text.count("    k: K12\n") == 1
    f.write_text(text.replace("    k: K12\n", "    k: K12/2\n"))
    assert main(["check", str(sheets), "--static", "--tol", "0.01"]) == 0
    capsys.readouterr()
    assert main(["check", str(sheets), "--static", "--tol", "0.01", "--at", "r=3,beta=1"]) == 1
    out = capsys.readouterr().out
    assert "r +3, beta +1" in out and "-k12w" in out
    assert main(["check", str(ROOT / "patches/arrow"), "--static", "--tol", "0.01", "--at", "p=5,q=2",
                 "--at", "r=3,beta=1"]) == 0
    assert main(["check", "arrow", "--static", "--at", "rr=3"]) == 1
    assert "--at 'rr': not a state" in capsys.readouterr().err


def test_default_job_flies_the_arrow(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["run", "--t-end", "5"]) == 0
    text = capsys.readouterr().out
    assert "trim at M 0.9, 30,000 ft" in text and "short period" in text and "Overloads: none" in text
    assert (tmp_path / "out" / "arrow_elevator_doublet.png").exists()
    first = {p.name: p.read_bytes() for p in (tmp_path / "out").iterdir()}
    charts = []                                                # the second chart is not drawn, only named
    monkeypatch.setattr(plots, "strip_chart", lambda rec, nets, path, **kw: charts.append(Path(path)))
    assert main(["run", "--t-end", "5"]) == 0                  # a second run never overwrites the first
    assert (tmp_path / "out" / "arrow_elevator_doublet-1.csv").exists()
    assert charts == [Path("out") / "arrow_elevator_doublet-1.png"]
    assert {p: (tmp_path / "out" / p).read_bytes() for p in first} == first


def test_trim_and_modes_commands(capsys):
    assert main(["modes", "--mach", "0.9", "--alt", "30000"]) == 0
    text = capsys.readouterr().out
    assert "short period" in text and "phugoid" in text
    assert main(["trim", "--mach", "2.4", "--alt", "75000"]) == 1
    assert "thrust" in capsys.readouterr().err


def test_scenario_run_takes_dt_method_set_and_nets(tmp_path, capsys):
    sc = str(ROOT / "examples" / "arrow_elevator_doublet.yaml")
    out = tmp_path / "f.csv"
    assert main(["run", sc, "--t-end", "2", "--dt", "0.002", "--method", "heun", "--nets", "2q,h/800",
                 "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "heun at dt = 0.002 s for 2 s" in text
    rows = out.read_text().splitlines()
    assert rows[0] == "t,2q,h/800" and len(rows) == 2 + 1001
    # --set goes on top of the trim's settings, and the settings printed are those flown
    assert main(["run", sc, "--t-end", "2", "--set", "DE.offset=2", "--nets", "2q", "--out", str(tmp_path / "g.csv")]) == 0
    assert "DE.offset = 2.0000 V" in capsys.readouterr().out
    assert main(["run", sc, "--modes", "0:IC"]) == 1
    assert "--modes does not apply" in capsys.readouterr().err
    assert main(["run", sc, "--t-end", "1", "--set", "NOPE.k=1"]) == 1
    assert "no block 'NOPE'" in capsys.readouterr().err


def test_ctrl_c_during_a_run_writes_what_was_simulated_and_exits_130(tmp_path, monkeypatch, capsys):
    import signal

    from arrow_analog import kernel, machine
    real, calls = kernel.run, []

    def press_ctrl_c_during_the_second_chunk(*args):
        calls.append(1)
        if len(calls) == 2:
            signal.raise_signal(signal.SIGINT)
        return real(*args)
    monkeypatch.setattr(kernel, "run", press_ctrl_c_during_the_second_chunk)
    monkeypatch.setattr(machine, "CHUNK_STEPS", {**machine.CHUNK_STEPS, "interpreter": 1000, "generated": 1000})
    out = tmp_path / "cut.csv"
    assert main(["run", "oscillator", "--t-end", "10", "--out", str(out)]) == 130
    captured = capsys.readouterr()
    assert "cut short: interrupted at t = 2 s" in captured.out and "Traceback" not in captured.err
    rows = out.read_text().splitlines()
    assert rows[1].startswith("s (interrupted at t = 2 s)") and len(rows) == 2 + 2001   # whole, and marked


def test_a_nan_stops_the_command_naming_the_element_and_keeps_the_recording(tmp_path, capsys):
    patch = tmp_path / "nan.yaml"
    patch.write_text("blocks:\n"
                     "  - {name: U, kind: input, signal: {step: {t: 0.5, v: 1.0e+308}}, out: u}\n"
                     "  - {name: A2, kind: summer, in: {u: 1.0e+308}, out: d}\n"
                     "  - {name: I1, kind: integrator, in: {+ref: 0.01}, out: x}\n")
    out = tmp_path / "nan.csv"
    assert main(["run", str(patch), "--t-end", "1", "--dt", "0.01", "--out", str(out)]) == 1
    err = capsys.readouterr().err
    assert f"{patch}:3: A2: its output 'd' went NaN or infinite at t = 0.5 s" in err and "Traceback" not in err
    assert len(out.read_text().splitlines()) == 2 + 50                               # t = 0 .. 0.49


@pytest.mark.parametrize("argv, absent", [(["--version"], ("numpy", "numba", "networkx", "matplotlib", "scipy")),
                                          (["check", str(ROOT / "examples" / "decay.yaml")],
                                           ("numba", "matplotlib", "scipy"))])
def test_a_command_imports_only_what_it_uses(argv, absent):
    """--version needs none of the heavy packages, check no numba, matplotlib or scipy (python -X importtime)."""
    r = subprocess.run([sys.executable, "-X", "importtime", "-m", "arrow_analog", *argv], capture_output=True,
                       text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-2000:]
    imported = {line.rsplit("|", 1)[1].strip().split(".")[0] for line in r.stderr.splitlines() if "|" in line}
    assert "arrow_analog" in imported and not imported & set(absent), sorted(imported & set(absent))


def _command(code, tmp_path):
    """Run ``code`` (which ends in ``command()``) in a fresh process; (exit status, stdout, stderr)."""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    return p.returncode, p.stdout, p.stderr


def test_the_command_leaves_with_mains_status_its_output_and_the_exit_handlers_run(tmp_path):
    # command() leaves without the interpreter's tear-down (os._exit): main's status, all of a long
    # output, and the exit handlers that a normal exit runs, in the order they would run
    head = ("import atexit, sys\n"
            "atexit.register(print, 'second handler', file=sys.stderr)\n"
            "atexit.register(print, 'first handler', file=sys.stderr)\n"
            "from arrow_analog.cli import command, main\n")
    status, out, err = _command(head + "sys.argv = ['arrow-analog', 'kinds']\ncommand()", tmp_path)
    assert status == 0 and err.splitlines() == ["first handler", "second handler"]
    status, whole, _ = _command(head + "import atexit; atexit._clear()\nsys.exit(main(['kinds']))", tmp_path)
    assert status == 0 and out == whole and len(out) > 2000          # every byte, as a plain exit gives
    status, out, err = _command(head + "sys.argv = ['arrow-analog', 'run', 'no-such.yaml']\ncommand()", tmp_path)
    assert status == 1 and "no such patch file" in err and err.rstrip().endswith("second handler")


def test_the_command_leaves_as_usual_while_another_thread_runs(tmp_path):
    code = ("import sys, threading, time\n"
            "from arrow_analog.cli import command\n"
            "t = threading.Thread(target=lambda: (time.sleep(0.5), print('thread done', flush=True)))\n"
            "t.start()\n"
            "sys.argv = ['arrow-analog', '--version']\n"
            "command()")
    status, out, _ = _command(code, tmp_path)
    assert status == 0 and out.splitlines() == [f"arrow-analog {__import__('arrow_analog').__version__}",
                                                "thread done"]   # joined, as at any exit


@pytest.mark.parametrize("watch, torn_down", [("", False), ("sys.setprofile(lambda *a: None)\n", True),
                                               ("sys.settrace(lambda *a: None)\n", True)])
def test_the_command_skips_the_tear_down_unless_a_profiler_or_debugger_watches(tmp_path, watch, torn_down):
    # a file left open is flushed by the tear-down: not by a plain command (whose own files are all
    # closed before it leaves), but under a profiler or a debugger, which report as the process ends
    # (`python -m cProfile -m arrow_analog ...`)
    code = ("import sys\n"
            "left_open = open('left-open.txt', 'w')\n"
            "left_open.write('flushed by the tear-down')\n"
            "from arrow_analog.cli import command\n"
            "sys.argv = ['arrow-analog', '--version']\n" + watch + "command()")
    status, out, _ = _command(code, tmp_path)
    assert status == 0 and out.startswith("arrow-analog ")
    assert ((tmp_path / "left-open.txt").read_text() == "flushed by the tear-down") == torn_down
