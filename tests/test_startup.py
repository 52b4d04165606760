"""Start-up: a small run goes to the oracle and loads neither numba nor scipy nor matplotlib.  Nothing here is
timed: the choice is a function of the run's size."""
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import arrow_analog
from arrow_analog import machine, oracle

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
HEAVY = ("numba", "scipy", "matplotlib")


def _python(script: str, *args, env=None) -> str:
    return subprocess.run([sys.executable, "-c", script, *args], capture_output=True, text=True, check=True,
                          cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT), **(env or {})}).stdout


# --------------------------------------------------------------------------- which engine "auto" takes
def test_the_oracle_takes_a_small_run_and_the_compiled_kernel_a_large_one():
    decay = arrow_analog.load(EXAMPLES / "decay.yaml")
    assert len(decay.program.block_names) == 2
    small = decay._work(1.0, 1e-3, "rk4")                  # the command: 1,000 RK4 steps, 2 blocks
    large = decay._work(10.0, 1e-3, "rk4")
    assert small == oracle.work(1000, 4, 2) == 16_000 and large == 160_000
    assert oracle.sooner(small) and not oracle.sooner(large)
    assert oracle.sooner(oracle.ORACLE_WORK) and not oracle.sooner(oracle.ORACLE_WORK + 1)
    assert decay._work(1.0, 1e-3, "euler") == small // 4
    assert decay._work(float("nan"), 1e-3, "rk4") is None and decay._work(1.0, 0.0, "rk4") is None


@pytest.mark.parametrize("loaded", [False, True])
def test_auto_gives_the_oracle_a_small_run_only_where_the_compiled_kernel_is_not_loaded(monkeypatch, loaded):
    monkeypatch.setattr(machine, "_compiled_loaded", lambda: loaded)
    monkeypatch.setattr(oracle, "_taken", 0)
    m = arrow_analog.load(EXAMPLES / "decay.yaml")
    small, large = m._work(1.0, 1e-3, "rk4"), m._work(10.0, 1e-3, "rk4")
    ran_small = m._step_function("auto", small)[1]
    assert (ran_small == "oracle") is not loaded
    assert m._step_function("auto", large)[1] in ("generated", "interpreter")
    assert m._step_function("auto")[1] in ("generated", "interpreter")            # size unknown: compiled
    assert m._step_function("interpreter", small)[1] == "interpreter"            # asked for: always that one
    assert m._step_function("oracle", large)[1] == "oracle"


def test_the_oracles_budget_is_the_processs_many_small_runs_go_compiled_once_it_is_spent(monkeypatch):
    monkeypatch.setattr(machine, "_compiled_loaded", lambda: False)
    monkeypatch.setattr(oracle, "_taken", 0)
    m = arrow_analog.load(EXAMPLES / "decay.yaml")
    small = m._work(1.0, 1e-3, "rk4")                           # 16,000: six of them fit in 100,000
    ran = [m._step_function("auto", small)[1] for _ in range(8)]
    assert ran[:6] == ["oracle"] * 6 and ran[6] in ("generated", "interpreter") and ran[7] == ran[6]
    assert oracle._taken == 6 * small
    assert not oracle.sooner(small, 6 * small) and oracle.sooner(4000, 6 * small) and not oracle.sooner(4001, 6 * small)
    assert m._step_function("oracle", small)[1] == "oracle" and oracle._taken == 6 * small   # not auto: not counted


def test_a_small_run_of_the_command_loads_no_numba_scipy_or_matplotlib(tmp_path):
    script = ("import sys\n"
              "from arrow_analog.cli import main\n"
              "code = main(sys.argv[1:])\n"
              f"print('\\nloaded', [m for m in {HEAVY!r} if m in sys.modules], code)\n")
    out = _python(script, "run", "examples/decay.yaml", "--t-end", "1", "--out", str(tmp_path / "d.csv"))
    assert out.splitlines()[-1] == "loaded [] 0"
    assert "60.6531" in out                                      # x(1 s) = 100 e^-0.5
    assert (tmp_path / "d.csv").read_text().count("\n") == 1003  # names, units and 1,001 rows


def _twice(script, tmp_path, args=lambda k: ()):
    """The outputs of ``script`` run in two processes one after the other (the ``k``-th given ``args(k)``),
    with one cache folder of their own, new to the first."""
    env = {"ARROW_ANALOG_CACHE": str(tmp_path / "cache")}
    return [_python(script, *args(k), env=env) for k in range(2)]


def test_a_patch_loaded_again_settles_without_networkx(tmp_path):
    """The first load runs the graph passes (networkx) and keeps their verdict; a second process reads it."""
    script = ("import sys\n"
              "from arrow_analog.cli import main\n"
              "code = main(sys.argv[1:])\n"
              "print('\\nnetworkx', 'networkx' in sys.modules, code)\n")
    runs = _twice(script, tmp_path, lambda k: ("run", "examples/decay.yaml", "--t-end", "1",
                                               "--out", str(tmp_path / f"d{k}.csv")))
    assert [r.splitlines()[-1] for r in runs] == ["networkx True 0", "networkx False 0"]
    assert (tmp_path / "d0.csv").read_bytes() == (tmp_path / "d1.csv").read_bytes()


def test_a_trim_asked_again_in_another_process_needs_no_scipy(tmp_path):
    script = ("import sys\n"
              "from arrow_analog.flight.trim import trim\n"
              "tr = trim(0.9, 30000)\n"
              "print(repr((tr.alpha, tr.de, tr.pla, tr.theta)), 'scipy' in sys.modules)\n")
    first, again = (out.split(") ") for out in _twice(script, tmp_path))
    assert first[1].strip() == "True" and again[1].strip() == "False" and first[0] == again[0]


def test_the_oracle_path_is_the_interpreter_bit_for_bit_on_the_examples(tmp_path):
    """``auto`` in a fresh process runs each example's small run on the oracle; the same run on the interpreter here."""
    names = ["oscillator", "decay", "division", "card_sweep", "bang_bang", "overload"]
    script = ("import json, sys, numpy as np, arrow_analog\n"
              "out, engines = sys.argv[1], {}\n"
              f"for name in {names!r}:\n"
              "    r = arrow_analog.load(f'examples/{name}.yaml').run(1.0, dt=5e-3)\n"
              "    engines[name] = [r.engine, [(o.element, o.first_time, o.peak) for o in r.overloads]]\n"
              "    np.save(f'{out}/{name}.npy', np.column_stack([r.t, r.data]))\n"
              f"print(json.dumps([engines, [m for m in {HEAVY!r} if m in sys.modules]]))\n")
    engines, loaded = json.loads(_python(script, str(tmp_path)))
    assert loaded == []
    for name in names:
        ran, overloads = engines[name]
        assert ran == "oracle"
        rec = arrow_analog.load(EXAMPLES / f"{name}.yaml").run(1.0, dt=5e-3, engine="interpreter")
        assert np.array_equal(np.load(tmp_path / f"{name}.npy"), np.column_stack([rec.t, rec.data]))
        assert overloads == [[o.element, o.first_time, o.peak] for o in rec.overloads]


def test_the_bench_says_which_engine_a_fresh_decay_run_takes():
    from arrow_analog import bench
    assert bench._fresh_engine(EXAMPLES / "decay.yaml", 1.0) == \
        "the oracle (loaded: none of numba, scipy, matplotlib)"


# --------------------------------------------------------------------------- numba without all of scipy.linalg
def test_a_compiled_run_loads_numba_without_all_of_scipy_linalg_which_is_whole_when_asked_for():
    # numba's BLAS probe reads scipy.linalg.cython_blas; the kernel has it read without running the whole
    # of scipy.linalg (kernel._numba_without_all_of_scipy_linalg), and a later import is the whole package
    script = r"""
import json, sys
import numpy as np
import arrow_analog
rec = arrow_analog.load("examples/decay.yaml").run(1.0, engine="interpreter")
seen = {"linalg_in": sorted(m for m in sys.modules if m.startswith("scipy.linalg")),
        "x": float(rec.volts("x")[-1])}
import numba
import numba.np.arraymath
seen["blas"] = numba.np.arraymath._HAVE_BLAS

@numba.njit
def solve_and_dot(a, b):
    return np.linalg.solve(a, b), np.dot(a, b)

a, b = np.array([[2.0, 1.0], [1.0, 3.0]]), np.array([1.0, 2.0])
x, y = solve_and_dot(a, b)
import scipy.linalg
import scipy.optimize
seen.update(numba_solve=x.tolist(), numba_dot=y.tolist(), scipy_solve=scipy.linalg.solve(a, b).tolist(),
            has=[hasattr(scipy.linalg, n) for n in ("lu", "cython_blas", "cython_lapack")],
            root=float(scipy.optimize.fsolve(lambda z: z * z - 2.0, 1.0)[0]))
print(json.dumps(seen))
"""
    seen = json.loads(_python(script).splitlines()[-1])
    assert seen["linalg_in"] == [] and seen["blas"] is True
    assert seen["x"] == pytest.approx(100.0 * np.exp(-0.5), abs=0.05)
    assert seen["numba_solve"] == pytest.approx([0.2, 0.6]) and seen["numba_dot"] == [4.0, 7.0]
    assert seen["scipy_solve"] == pytest.approx([0.2, 0.6]) and seen["has"] == [True, True, True]
    assert seen["root"] == pytest.approx(2.0 ** 0.5)


def test_where_scipy_linalg_is_in_already_numba_loads_as_it_does():
    script = ("import sys, scipy.linalg\n"
              "whole = sys.modules['scipy.linalg']\n"
              "from arrow_analog import kernel\n"
              "print(kernel._numba_without_all_of_scipy_linalg(), sys.modules['scipy.linalg'] is whole)")
    assert _python(script).split() == ["False", "True"]


def test_where_the_probe_fails_on_the_stand_in_it_is_run_again_on_the_whole_package():
    # a scipy whose cython_blas would need more of scipy.linalg than the stand-in has: refused while the
    # stand-in is in; numba must still find its BLAS, as it would have without the stand-in
    script = r"""
import importlib.abc, sys
class NeedsTheWholePackage(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        parent = sys.modules.get("scipy.linalg")
        if name == "scipy.linalg.cython_blas" and parent is not None and not hasattr(parent, "solve"):
            raise ImportError("cython_blas needs scipy.linalg._fblas")
        return None
sys.meta_path.insert(0, NeedsTheWholePackage())
from arrow_analog import kernel
import numba.np.arraymath
print(numba.np.arraymath._HAVE_BLAS, hasattr(sys.modules.get("scipy.linalg"), "solve"))
"""
    assert _python(script).split() == ["True", "True"]
