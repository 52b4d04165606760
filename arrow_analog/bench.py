"""The benchmark: a synthetic patch the size of the Arrow's, timed on the kernel and the oracle.

The patch has 300 blocks: 40 integrators (20 damped oscillators, coupled),
sums of 2-5 inputs, 8 function cards on 2 servos, 12 multipliers, 6 relays
and 14 limiters, wired at random (fixed seed) so that nothing is special.
``arrow-analog bench`` prints RK4 steps per second for the numba kernel and
the pure-Python oracle, the same for the Arrow patch flying its default
scenario, and the wall time of a cached ``arrow-analog run``.
"""
from __future__ import annotations

import statistics
import subprocess
import sys
import time

import numpy as np

from .resources import data_path

MACH_TAPS = [0, .5, .7, .9, 1.0, 1.05, 1.10, 1.15, 1.20, 1.40, 1.70, 2.00, 2.50]


def synthetic_sheet(seed: int = 1958) -> dict:
    """The benchmark patch as one sheet (a dict in the YAML layout)."""
    rng = np.random.default_rng(seed)
    blocks, nets = [], {}
    sources = []                     # nets an algebraic block may read (no algebraic loops)

    def add(block):
        blocks.append(block)
        outs = [block[k] for k in ("out", "cos", "sin") if k in block]
        sources.extend(outs)

    def pick(k):
        return [str(s) for s in rng.choice(sources, size=k, replace=False)]

    for u in range(20):              # 20 damped oscillators: 40 integrators, 20 inverters, 20 pots
        w = float(rng.uniform(0.5, 3.0))
        nets[f"x{u}"] = {"quantity": f"x{u}", "unit": "m", "scale": 50}
        add({"name": f"Ia{u}", "kind": "integrator", "in": {f"x{u}": w, f"d{u}": 1.0, f"c{u}": 0.05},
             "out": f"my{u}", "ic": 0.0})
        add({"name": f"Ib{u}", "kind": "integrator", "in": {f"my{u}": w}, "out": f"mx{u}", "ic": float(rng.uniform(-60, 60))})
        add({"name": f"N{u}", "kind": "summer", "in": {f"mx{u}": 1.0}, "out": f"x{u}"})
        add({"name": f"D{u}", "kind": "pot", "in": f"my{u}", "k": float(rng.uniform(0.05, 0.3)), "out": f"d{u}"})
    for s in range(2):
        add({"name": f"SV{s}", "kind": "servo", "in": {str(pick(1)[0]): 0.5, "+ref": 0.5}, "out": f"shaft{s}"})
    for c in range(8):
        vals = [float(v) for v in np.round(rng.uniform(-1, 1, 13), 4)]
        add({"name": f"C{c}", "kind": "card", "servo": f"SV{c % 2}", "exc": pick(1)[0], "out": f"card{c}",
             "taps": [40 * t for t in MACH_TAPS], "values": vals})
    for m in range(12):
        x, y = pick(2)
        add({"name": f"M{m}", "kind": "multiplier", "x": x, "y": y, "out": f"mul{m}"})
    for r in range(6):
        ctl, a, b = pick(3)
        add({"name": f"R{r}", "kind": "relay", "ctl": ctl, "a": a, "b": b, "out": f"rel{r}"})
    for i in range(14):
        add({"name": f"L{i}", "kind": "limiter", "in": pick(1)[0], "lo": -50.0, "hi": 50.0, "out": f"lim{i}"})
    n_left = 300 - len(blocks) - 20        # 20 coupling pots come last
    for i in range(n_left):
        if i % 3 == 2:
            add({"name": f"P{i}", "kind": "pot", "in": pick(1)[0], "k": float(rng.uniform(0, 1)), "out": f"p{i}"})
        else:
            k = int(rng.integers(2, 6))
            add({"name": f"S{i}", "kind": "summer",
                 "in": {n: float(np.round(rng.uniform(-1, 1) / k, 3)) for n in pick(k)}, "out": f"s{i}"})
    late = [b["out"] for b in blocks[-20:]]
    for u in range(20):              # coupling back into the oscillators, through the integrators
        add({"name": f"K{u}", "kind": "pot", "in": late[u], "k": 0.1, "out": f"c{u}"})
    return {"sheet": "bench", "title": "synthetic benchmark patch", "nets": nets, "blocks": blocks}


def synthetic_machine(seed: int = 1958):
    from .machine import Machine
    from .netlist import build_patch
    from .program import compile_patch
    return Machine(compile_patch(build_patch([("<bench>", synthetic_sheet(seed))])))


def _time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times), max(times)


def arrow_steps_per_s(scenario, repeat) -> float:
    """RK4 steps per second of the Arrow patch flying a scenario from its trim."""
    from .flight.scenario import load_scenario, set_up
    sc = load_scenario(scenario)
    m, _trim, st, _x0 = set_up(sc)
    n = int(round(sc.t_end / sc.dt))
    med, lo, hi = _time(lambda: m.run(sc.t_end, dt=sc.dt, every=10, record=sc.record, set=st, progress=False),
                        repeat)
    print(f"the Arrow patch ({len(m.patch.blocks)} blocks), RK4, {scenario.stem}: {n / med:,.0f} steps/s  "
          f"(median of {repeat}: {med:.3f} s for {sc.t_end:g} s at {sc.dt * 1e3:g} ms; min {lo:.3f}, max {hi:.3f})")
    return n / med


def main(args) -> int:
    m = synthetic_machine()
    kinds = {}
    for b in m.patch.blocks.values():
        kinds[b.kind.name] = kinds.get(b.kind.name, 0) + 1
    print(f"synthetic patch: {len(m.patch.blocks)} blocks "
          + ", ".join(f"{n} {k}" for k, n in sorted(kinds.items())))
    dt = 1e-3
    n = int(round(args.seconds / dt))
    m.run(0.01, dt=dt)                                          # load the compiled kernel
    med, lo, hi = _time(lambda: m.run(args.seconds, dt=dt, every=10, progress=False), args.repeat)
    print(f"kernel (numba), RK4: {n / med:,.0f} steps/s  (median of {args.repeat}: {med:.3f} s for "
          f"{args.seconds:g} s at 1 ms; min {lo:.3f}, max {hi:.3f})")
    med_e, _, _ = _time(lambda: m.run(args.seconds, dt=dt, every=10, method="euler", progress=False), args.repeat)
    print(f"kernel (numba), Euler: {n / med_e:,.0f} steps/s")
    arrow_steps_per_s(data_path("examples", "arrow_elevator_doublet.yaml"), args.repeat)
    no = 200
    med_o, _, _ = _time(lambda: m.run(no * dt, dt=dt, engine="oracle", progress=False), 1)
    print(f"oracle (pure Python), RK4: {no / med_o:,.0f} steps/s  ({med_o:.2f} s for {no} steps)")
    patch = data_path("examples", "decay.yaml")
    cmd = [sys.executable, "-m", "arrow_analog.cli", "run", str(patch), "--t-end", "1"]
    subprocess.run(cmd, capture_output=True, check=True)          # make sure the cache is warm
    med_s, lo_s, hi_s = _time(lambda: subprocess.run(cmd, capture_output=True, check=True), args.repeat)
    print(f"cached 'arrow-analog run examples/decay.yaml --t-end 1': {med_s:.2f} s wall "
          f"(median of {args.repeat}; min {lo_s:.2f}, max {hi_s:.2f})")
    return 0
