"""The benchmark's helpers (not its timing): the synthetic patch it times, and its timer."""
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
