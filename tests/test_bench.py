"""The benchmark's helpers (not its timing): the synthetic patch it times, and its timer."""
import sys
from collections import Counter

import numpy as np
import pytest

from arrow_analog import bench
from arrow_analog.graph import algebraic_loops, patch_graph
from arrow_analog.netlist import build_patch


@pytest.fixture(scope="module")
def machine():
    return bench.synthetic_machine()


def test_synthetic_patch_has_the_blocks_the_readme_counts(machine):
    kinds = Counter(b.kind.name for b in machine.patch.blocks.values())
    assert kinds == {"integrator": 40, "summer": 126, "pot": 92, "card": 8, "servo": 2, "multiplier": 12,
                     "relay": 6, "limiter": 14}
    assert {b.servo for b in machine.patch.blocks.values() if b.kind.name == "card"} == {"SV0", "SV1"}
    assert machine.program.n_states == 40 and machine.program.loops == []


def test_synthetic_patch_is_fixed_by_its_seed():
    assert bench.synthetic_sheet() == bench.synthetic_sheet(1958)
    other = bench.synthetic_sheet(7)
    assert other != bench.synthetic_sheet() and len(other["blocks"]) == 300
    assert algebraic_loops(patch_graph(build_patch([("<7>", other)]))) == []   # any seed: no algebraic loop


def test_synthetic_patch_runs_without_overload_and_every_oscillator_moves(machine):
    rec = machine.run(2.0, dt=1e-3, every=10, record=[f"mx{u}" for u in range(20)])
    assert rec.status == "completed" and rec.data.shape == (201, 20)
    assert rec.overloads == []
    assert min(np.ptp(rec.data, axis=0)) > 1.0


def test_time_calls_the_function_repeat_times_and_orders_its_figures():
    calls = []
    median, lo, hi = bench._time(lambda: calls.append(1), 5)
    assert len(calls) == 5 and 0 <= lo <= median <= hi


def test_a_peer_not_installed_is_one_line_and_the_bench_goes_on(monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "pathsim", None)          # import pathsim, import jsbsim: ImportError
    monkeypatch.setitem(sys.modules, "jsbsim", None)
    assert bench.peers(200_000.0, 80_000.0) == {}
    assert capsys.readouterr().out.splitlines() == [
        "PathSim: not installed (pip install 'arrow_analog[peers]', or pip install pathsim); skipped",
        "JSBSim: not installed (pip install 'arrow_analog[peers]', or pip install jsbsim); skipped"]


def test_pathsim_flies_the_same_patch_to_the_same_volts():
    """Where PathSim is installed: its model of the benchmark sheet, block for block, ends where the kernel does."""
    pytest.importorskip("pathsim")
    rate, diff = bench.pathsim_steps_per_s(steps=5)
    assert rate > 0 and diff < 1e-9


def test_jsbsim_holds_the_c172x_in_straight_and_level_flight():
    """Where JSBSim is installed: the trimmed c172x flown 2 s at 120 Hz stays within a few feet."""
    pytest.importorskip("jsbsim")
    rtf, climbed, cpu_rtf = bench.jsbsim_real_time_factor(seconds=2.0)
    assert rtf > 0 and cpu_rtf > 0 and abs(climbed) < 5.0


def test_a_start_up_figure_is_a_whole_command_in_a_fresh_process(tmp_path):
    median, lo, hi = bench._command_seconds(["--version"], 2, cwd=tmp_path)     # check=True: it ran, exit 0
    assert 0 < lo <= median <= hi
