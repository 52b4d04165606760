"""The benchmark: a synthetic patch the size of the Arrow's, timed on the kernel and the oracle.

The patch has 300 blocks: 40 integrators (20 damped oscillators, coupled),
sums of 2-5 inputs, 8 function cards on 2 servos, 12 multipliers, 6 relays
and 14 limiters, wired at random (fixed seed) so that nothing is special.
``arrow-analog bench`` prints RK4 steps per second of the generated kernel
and of the records interpreter, timed in turn on the same machine, on this
patch and on the Arrow flying its elevator doublet (with the ratio); the
Arrow's generated kernel's cold-compile CPU and cache-load seconds; batch
flights per second (:meth:`Machine.run_batch`) against flights one after
another through the API; the pure-Python oracle; and the wall time of a
cached ``arrow-analog run``.
Start-up (:func:`startup`): whole commands, each timed as a fresh process.
The peers (:func:`peers`), where installed (``pip install 'arrow_analog[peers]'``):
PathSim flying the same benchmark patch block for block, and JSBSim's c172x
at 120 Hz against the Arrow's real-time factor; a peer not installed is one
line, and the bench goes on.
"""
from __future__ import annotations

import os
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


def main(args) -> int:
    m = synthetic_machine()
    kinds = {}
    for b in m.patch.blocks.values():
        kinds[b.kind.name] = kinds.get(b.kind.name, 0) + 1
    print(f"synthetic patch: {len(m.patch.blocks)} blocks "
          + ", ".join(f"{n} {k}" for k, n in sorted(kinds.items())))
    dt = 1e-3
    n = int(round(args.seconds / dt))
    m.run(0.01, dt=dt, engine="interpreter")                    # load the compiled kernel
    med_e, _, _ = _time(lambda: m.run(args.seconds, dt=dt, every=10, method="euler", progress=False,
                                      engine="interpreter"), args.repeat)
    print(f"interpreter, Euler, 300-block benchmark: {n / med_e:,.0f} steps/s")
    rates = engines_main(args)                                  # the default engine's steps/s
    no = 200
    med_o, _, _ = _time(lambda: m.run(no * dt, dt=dt, engine="oracle", progress=False), 1)
    print(f"oracle (pure Python), RK4: {no / med_o:,.0f} steps/s  ({med_o:.2f} s for {no} steps)")
    startup(args.repeat)
    peers(rates["bench"], rates["arrow"], arrow_cpu=rates["arrow_cpu"])
    return 0


# --------------------------------------------------------------------------- the engines (issue #10)
#: how many Arrow flights the batch line flies by default (the issue's figure is 1,000 60-s flights:
#: ``--flights 1000``); each flight is ``--seconds`` long (default 60)
BATCH_FLIGHTS = 40
#: below this many ``--seconds`` (a smoke run) the cold compile is not measured: it costs 15-30 s of CPU
COMPILE_SECONDS = 10.0
#: how many flights the single line flies, one after another through the API with their set-up
SINGLE_FLIGHTS = 3


def engine_lines(m, label: str, seconds: float, repeat: int, **run) -> dict:
    """Print RK4 steps/s of the generated kernel and of the interpreter on one machine, timed in turn, and the
    ratio; returns ``{engine: steps/s}`` (the interpreter's only, if the generated kernel is not available).

    The generated kernel is compiled (or loaded from the cache) first, outside the timing.
    """
    dt = run.pop("dt", 1e-3)
    n = int(round(seconds / dt))
    rates = {}
    times = {"generated": [], "interpreter": []}
    for engine in ("generated", "interpreter"):
        rec = m.run(0.01, dt=dt, engine=engine, progress=False, **run)
        if rec.engine != engine:
            print(f"{engine}, RK4, {label}: not available (the interpreter ran)")
            del times[engine]
    for _ in range(repeat):                       # in turn, so that both see the same load
        for engine in times:
            t0 = time.perf_counter()
            m.run(seconds, dt=dt, every=10, engine=engine, progress=False, **run)
            times[engine].append(time.perf_counter() - t0)
    for engine, ts in times.items():
        med = statistics.median(ts)
        rates[engine] = n / med
        print(f"{engine}, RK4, {label}: {rates[engine]:,.0f} steps/s  (median of {repeat}: {med:.3f} s for "
              f"{seconds:g} s at {dt * 1e3:g} ms; min {min(ts):.3f}, max {max(ts):.3f})")
    if "generated" in rates:
        print(f"  generated / interpreter on {label}: {rates['generated'] / rates['interpreter']:.2f}x")
    return rates


_COMPILE_SCRIPT = """
import sys, time
from arrow_analog import codegen
from arrow_analog.flight.scenario import build_machine, load_scenario
sc = load_scenario(sys.argv[1])
m = build_machine(sc.patch, sc.inputs)
k = m.generated_kernel()
cpu, wall = time.process_time(), time.perf_counter()
m.run(0.002, engine="interpreter", record=sc.record[:1])           # numba's start-up, and the interpreter's load
cpu0, wall0 = time.process_time() - cpu, time.perf_counter() - wall
cpu, wall = time.process_time(), time.perf_counter()
rec = m.run(0.002, engine="generated", record=sc.record[:1])        # the generated kernel: compiled, or loaded
print(time.process_time() - cpu, time.perf_counter() - wall, codegen.compilations, k.source.parts, rec.engine,
      cpu0, wall0)
"""


def arrow_compile_lines(scenario) -> None:
    """Print the CPU seconds of compiling the Arrow's generated kernel into an empty cache, and of loading it back.

    Two fresh processes on a temporary cache folder: the first compiles, the second loads.  Each first makes
    a short interpreter run, so that numba's own start-up (which any run pays, on either engine) is not counted;
    then a short generated run: the kernel compiled or loaded, and the step loop's generated form loaded.  The
    record forms and the step loop are the package's (compiled once per installation, in its ``__pycache__``).
    """
    import tempfile
    from pathlib import Path
    root = str(Path(__file__).resolve().parent.parent)
    with tempfile.TemporaryDirectory(prefix="arrow_analog-bench-") as cache:
        env = {**os.environ, "ARROW_ANALOG_CACHE": cache,
               "PYTHONPATH": root + os.pathsep + os.environ.get("PYTHONPATH", "")}
        out = []
        for _ in range(2):
            p = subprocess.run([sys.executable, "-c", _COMPILE_SCRIPT, str(scenario)], capture_output=True, text=True,
                               env=env)
            if p.returncode != 0:
                print(f"the Arrow's generated kernel: did not compile ({p.stderr.strip().splitlines()[-1:]})")
                return
            out.append(p.stdout.split())
    (cpu, wall, compiled, parts, engine, _, _), (cpu2, wall2, compiled2, _, engine2, cpu0, wall0) = out
    ok = compiled == "1" and engine == engine2 == "generated"
    print(f"the Arrow's generated kernel, cold cache: {float(cpu):.1f} s CPU to compile ({float(wall):.1f} s wall, "
          f"{parts} parts{'' if ok else ', NOT as expected: ' + ' '.join(out[0])})")
    print(f"the Arrow's generated kernel, from the cache: {float(wall2):.3f} s to load ({float(cpu2):.3f} s CPU"
          f"{'' if compiled2 == '0' else ', but it compiled again'}; beyond numba's start-up and the interpreter's "
          f"load, {float(wall0):.2f} s, which every process pays)")


def _doublets(n: int) -> list:
    """n elevator doublets of different widths, sizes and times (deg), fixed by a seed."""
    rng = np.random.default_rng(105)
    return [{"doublet": {"t": float(np.round(rng.uniform(0.5, 3.0), 3)), "width": float(np.round(rng.uniform(0.3, 1.5), 3)),
                         "v": float(np.round(rng.uniform(-2.0, 2.0), 3))}} for _ in range(n)]


def batch_lines(scenario, flights: int, single: int, t_end: float = 60.0) -> float:
    """Print flights/s of ``flights`` Arrow flights in one :meth:`Machine.run_batch`, on each of its batch engines
    (the lanes interpreter; the generated kernel, a run a flight on threads), and of ``single`` flights flown
    one after another through :func:`~arrow_analog.flight.scenario.fly` (the trim, the patch compiled with the
    flight's inputs, the run), with the CPU seconds a flight; the ratios.  The generated kernel and the lanes
    kernel are compiled (or loaded) first, untimed; the single flights run on the generated kernel and on
    the interpreter (the way a flight was flown before issue 10).  Every flight is ``t_end`` s of the scenario
    with its own elevator doublet; a batch keeps each flight's peaks (``reduce="peaks"``) of the scenario's
    recorded nets, which each single flight must equal.
    Returns the best batch's flights/s over the single flights' on the generated kernel."""
    import dataclasses
    from .flight.arrow import control_inputs
    from .flight.scenario import fly, load_scenario, set_up
    sc = dataclasses.replace(load_scenario(scenario), t_end=float(t_end))
    signals = _doublets(max(flights, single))
    m0 = set_up(sc)[0]
    m0.run(0.0, dt=sc.dt, record=sc.record[:1], engine="generated", progress=False)   # compiled, untimed
    t0, c0 = time.perf_counter(), time.process_time()
    m0.run_batch([{}, {}], sc.dt, dt=sc.dt, record=sc.record[:1], engine="lanes")      # likewise the lanes kernel
    print(f"the lanes kernel, compiled once per installation (or loaded from its cache), untimed below: "
          f"{time.perf_counter() - t0:.1f} s ({time.process_time() - c0:.1f} s CPU) in this run")
    batches, peaks = {}, None
    for engine in ("lanes", "generated"):
        t0, c0 = time.perf_counter(), time.process_time()
        m, _trim, settings, _x0 = set_up(sc)
        block = control_inputs(m.patch)["de"][0]
        variants = [{"set": settings, "inputs": {block: {"signal": s, "units": "eng"}}} for s in signals[:flights]]
        out = m.run_batch(variants, sc.t_end, dt=sc.dt, every=sc.every, record=sc.record, reduce="peaks",
                          engine=engine)
        batches[engine] = (time.perf_counter() - t0, time.process_time() - c0)
        if peaks is not None and out != peaks:
            print("  the batch engines' peaks differ")
        peaks = out
    failed = sum(isinstance(p, Exception) for p in peaks)
    from . import machine
    rates = {}
    for name in ("generated", "interpreter"):          # the interpreter: the way a flight was flown before issue 10
        kept, machine.DEFAULT_ENGINE = machine.DEFAULT_ENGINE, name
        try:
            t0, c0 = time.perf_counter(), time.process_time()
            for k in range(single):
                f = fly(dataclasses.replace(sc, inputs={"de": signals[k]}), progress=False)
                if k < flights and not isinstance(peaks[k], Exception) and \
                        any(float(np.max(np.abs(f.recording.volts(n)))) != peaks[k][n] for n in sc.record):
                    print(f"  flight {k}: the single flight's peaks differ from its batch lane's")
            single_s, single_cpu = time.perf_counter() - t0, time.process_time() - c0
        finally:
            machine.DEFAULT_ENGINE = kept
        rates[name] = single / single_s
        print(f"single, {single} {t_end:g}-s Arrow flights one after another through fly() with their set-up, "
              f"{name}: {rates[name]:.2f} flights/s  ({single_s:.1f} s, {single_cpu / single:.2f} s CPU a flight)")
    note = "" if flights >= 1000 and t_end == 60.0 else "; the issue's figure is 1,000 60-s flights: --flights 1000"
    how = {"lanes": f"lanes of {machine.lane_groups(flights, machine.LANES, os.cpu_count() or 1)}",
           "generated": "the generated kernel, a run a flight"}
    best = 0.0
    for engine, (wall, cpu) in batches.items():
        rate_b = flights / wall
        best = max(best, rate_b)
        print(f"batch, {flights} {t_end:g}-s Arrow flights (each its own doublet), {how[engine]}, "
              f"{os.cpu_count()} threads: {rate_b:.2f} flights/s  ({wall:.1f} s with the set-up, "
              f"{cpu / flights:.2f} s CPU a flight{note}{f'; {failed} failed' if failed else ''})")
        for name, rate in rates.items():
            print(f"  batch ({engine}) / single ({name}): {rate_b / rate:.1f}x")
    return best / rates["generated"]


def engines_main(args) -> dict:
    """The engines' lines of ``arrow-analog bench``: both kernels on the benchmark and the Arrow, compile, batch.

    Returns the default engine's (the generated kernel's, where it is available) RK4 steps/s on the
    benchmark and on the Arrow, ``{"bench": ..., "arrow": ...}``, for the peers' ratios.
    """
    from .flight.scenario import load_scenario, set_up
    seconds, repeat = args.seconds, args.repeat
    bench = engine_lines(synthetic_machine(), "300-block benchmark", seconds, repeat)
    scenario = data_path("examples", "arrow_elevator_doublet.yaml")
    sc = load_scenario(scenario)
    m, _trim, settings, _x0 = set_up(sc)
    arrow = engine_lines(m, f"the Arrow ({len(m.patch.blocks)} blocks), {scenario.stem}", seconds, repeat,
                 dt=sc.dt, record=sc.record, set=settings)
    if seconds >= COMPILE_SECONDS:
        arrow_compile_lines(scenario)
    else:
        print(f"the Arrow's generated kernel, cold cache and from the cache: not measured in a run of "
              f"--seconds under {COMPILE_SECONDS:g} (compiling it costs 15-30 s of CPU)")
    flights = getattr(args, "flights", None) or BATCH_FLIGHTS
    batch_lines(scenario, flights, min(SINGLE_FLIGHTS, flights), t_end=seconds)
    fastest = lambda rates: rates.get("generated", rates["interpreter"])  # noqa: E731

    def arrow_cpu(seconds=20.0):
        """The Arrow's real-time factor in CPU seconds of one run on the fastest engine (for the peers' pairs)."""
        engine = "generated" if "generated" in arrow else "interpreter"
        c0 = time.process_time()
        m.run(seconds, dt=sc.dt, every=10, engine=engine, progress=False, record=sc.record, set=settings)
        return seconds / (time.process_time() - c0)
    return {"bench": fastest(bench), "arrow": fastest(arrow), "arrow_cpu": arrow_cpu}


# --------------------------------------------------------------------------- start-up
def _command_seconds(argv, repeat, cwd=None):
    """Wall seconds of ``python -m arrow_analog ARGV`` as a fresh process: (median, min, max) of ``repeat``
    after one untimed run (the caches warm)."""
    import os
    from pathlib import Path
    cmd = [sys.executable, "-m", "arrow_analog", *argv]
    here = str(Path(__file__).resolve().parents[1])          # this package, whatever folder the command runs in
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (here, os.environ.get("PYTHONPATH")) if p)}
    subprocess.run(cmd, capture_output=True, check=True, cwd=cwd, env=env)
    return _time(lambda: subprocess.run(cmd, capture_output=True, check=True, cwd=cwd, env=env), repeat)


def _fresh_engine(path, t_end: float) -> str:
    """Which engine ``run(t_end)`` of a patch takes by default in a fresh process, and what that process loaded."""
    import os
    from pathlib import Path
    script = ("import sys, arrow_analog\n"
              f"r = arrow_analog.load({str(path)!r}).run({t_end!r})\n"
              "print(r.engine, ', '.join(m for m in ('numba', 'scipy', 'matplotlib') if m in sys.modules)"
              " or 'none of numba, scipy, matplotlib')\n")
    here = str(Path(__file__).resolve().parents[1])
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (here, os.environ.get("PYTHONPATH")) if p)}
    ran, _, loaded = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True,
                                    env=env).stdout.strip().partition(" ")
    return f"the {ran} (loaded: {loaded})"


def startup(repeat: int) -> dict:
    """The start-up lines: ``--version``, a cached run of decay, and the default job's whole command
    (trim, modes, the 30 s flight, its files), each the wall time of a fresh process (the median of
    ``repeat``, at most 3 for the default job); and which engine the decay run takes there."""
    import tempfile
    out = {}
    decay = data_path("examples", "decay.yaml")
    for key, argv, what in (("version", ["--version"], "'arrow-analog --version'"),
                            ("decay", ["run", str(decay), "--t-end", "1"],
                             "cached 'arrow-analog run examples/decay.yaml --t-end 1'"),
                            ("default", ["run"], "the default job, 'arrow-analog run' (its files in a temporary folder)")):
        n = repeat if key != "default" else min(repeat, 3)
        with tempfile.TemporaryDirectory() as cwd:
            med, lo, hi = _command_seconds(argv, n, cwd=cwd)
        out[key] = med
        print(f"start-up: {what}: {med:.2f} s wall (median of {n}; min {lo:.2f}, max {hi:.2f})")
        if key == "decay":
            print(f"start-up: the decay run's engine in a fresh process: {_fresh_engine(decay, 1.0)}")
    return out


# --------------------------------------------------------------------------- the peers
def _missing(name: str, package: str) -> None:
    print(f"{name}: not installed (pip install 'arrow_analog[peers]', or {package}); skipped")


def pathsim_model(sheet: dict):
    """The benchmark sheet as a PathSim model, block for block: ``(blocks, connections, outputs)``.

    Each algebraic block is a ``Function`` of its inputs with the machine's equation (a summer's
    sign inversion, a pot's k, a card's taps by ``numpy.interp``, a multiplier's x y / 100, a
    relay's changeover, a limiter's clip); an integrator is a ``Function`` of its weighted inputs
    into an ``Integrator`` from its IC; the reference bars are ``Constant``s.  ``outputs`` maps each
    net to the block that drives it.
    """
    import numpy as np
    from pathsim import Connection
    from pathsim.blocks import Constant, Function, Integrator

    blocks, wires, drives, shafts = [], [], {}, {}

    def weighted(b, sign):
        nets = list(b["in"])
        k = np.array([float(b["in"][n]) for n in nets])
        f = Function(func=lambda *u, k=k, s=sign: s * float(np.dot(k, u)))
        wires.extend((n, f, j) for j, n in enumerate(nets))
        return f

    for b in sheet["blocks"]:
        kind = b["kind"]
        if kind in ("summer", "servo"):             # a summer inverts; an ideal servo's shaft follows its sum
            f = weighted(b, -1.0 if kind == "summer" else 1.0)
            if kind == "servo":
                shafts[b["name"]] = f
        elif kind == "integrator":
            f = weighted(b, -1.0)
            integ = Integrator(initial_value=float(b.get("ic", 0.0)))
            blocks.append(f)
            wires.append((f, integ, 0))
            f = integ
        elif kind == "pot":
            f = Function(func=lambda x, k=float(b["k"]): k * x)
            wires.append((b["in"], f, 0))
        elif kind == "card":
            taps, values = np.array(b["taps"], float), np.array(b["values"], float)
            f = Function(func=lambda shaft, exc, t=taps, v=values: exc * float(np.interp(shaft, t, v)))
            wires.extend(((("shaft", b["servo"]), f, 0), (b["exc"], f, 1)))
        elif kind == "multiplier":
            f = Function(func=lambda x, y: x * y / 100.0)
            wires.extend(((b["x"], f, 0), (b["y"], f, 1)))
        elif kind == "relay":
            f = Function(func=lambda ctl, a, bb: bb if ctl > 0 else a)
            wires.extend(((b["ctl"], f, 0), (b["a"], f, 1), (b["b"], f, 2)))
        elif kind == "limiter":
            f = Function(func=lambda x, lo=float(b["lo"]), hi=float(b["hi"]): min(max(x, lo), hi))
            wires.append((b["in"], f, 0))
        else:                                        # pragma: no cover - the sheet has no other kind
            raise ValueError(f"no PathSim block for a {kind}")
        blocks.append(f)
        if "out" in b:
            drives[b["out"]] = f
    bars = {}
    for name, volts in (("+ref", 100.0), ("-ref", -100.0), ("gnd", 0.0)):
        bars[name] = Constant(volts)
    connections = []
    for source, block, port in wires:
        if isinstance(source, tuple):
            src = shafts[source[1]]
        elif source in bars:
            src = bars[source]
            if src not in blocks:
                blocks.append(src)
        elif isinstance(source, str):
            src = drives[source]
        else:
            src = source
        connections.append(Connection(src, block[port]))
    return blocks, connections, drives


def pathsim_steps_per_s(steps: int = 50, seed: int = 1958):
    """PathSim's RK4 at 1 ms on the benchmark patch: (steps/s, the largest |difference| from this
    machine's integrator outputs after those steps, V), or None if PathSim is not installed."""
    try:
        from pathsim import Simulation
        from pathsim.solvers import RK4
    except ImportError:
        return None
    sheet = synthetic_sheet(seed)
    blocks, connections, drives = pathsim_model(sheet)
    sim = Simulation(blocks, connections, dt=1e-3, Solver=RK4, log=False)
    t0 = time.perf_counter()
    sim.run(steps * 1e-3)
    elapsed = time.perf_counter() - t0
    nets = [b["out"] for b in sheet["blocks"] if b["kind"] == "integrator"]
    rec = synthetic_machine(seed).run(steps * 1e-3, dt=1e-3, record=nets, progress=False)
    diff = max(abs(float(drives[n].outputs[0]) - float(rec.volts(n)[-1])) for n in nets)
    return steps / elapsed, diff


def jsbsim_real_time_factor(seconds: float = 60.0, rate_hz: float = 120.0):
    """JSBSim's c172x (the aircraft data its Python package ships), trimmed in straight and level
    flight at 4,000 ft and 100 kt, flown ``seconds`` at ``rate_hz``: (simulated / wall seconds of its
    ``run()`` calls, the altitude change over the flight, ft, simulated / CPU seconds), or None if JSBSim is
    not installed."""
    try:
        import jsbsim
    except ImportError:
        return None
    import os
    import tempfile
    devnull, saved = os.open(os.devnull, os.O_WRONLY), os.dup(1)
    scratch = tempfile.TemporaryDirectory()      # the model's own <output> writes JSBout172B.csv: there, not here
    try:
        sys.stdout.flush()
        os.dup2(devnull, 1)                  # its banner and trim report, written by the C++ library
        fdm = jsbsim.FGFDMExec(None)
        fdm.set_debug_level(0)
        fdm.set_output_path(scratch.name)
        fdm.load_model("c172x")
        fdm.disable_output()
        fdm.set_dt(1.0 / rate_hz)
        for name, value in (("ic/h-sl-ft", 4000.0), ("ic/vc-kts", 100.0), ("ic/gamma-deg", 0.0)):
            fdm[name] = value
        fdm.run_ic()
        for name, value in (("propulsion/magneto_cmd", 3), ("propulsion/starter_cmd", 1),
                            ("fcs/mixture-cmd-norm", 0.9), ("propulsion/engine/set-running", 1)):
            fdm[name] = value
        fdm["simulation/do_simple_trim"] = 1
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)
    h0, n = fdm["position/h-sl-ft"], int(round(seconds * rate_hz))
    try:
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(n):
            fdm.run()
        elapsed, cpu = time.perf_counter() - t0, time.process_time() - c0
        climbed = fdm["position/h-sl-ft"] - h0
    finally:
        del fdm
        scratch.cleanup()
    return n / rate_hz / elapsed, climbed, n / rate_hz / cpu


def peers(bench_steps_per_s: float, arrow_steps_per_s: float, pathsim_steps: int = 50, arrow_cpu=None,
          pairs: int = 3) -> dict:
    """The peer lines: PathSim on the benchmark patch, JSBSim's c172x at 120 Hz against the Arrow at
    RK4, 1 ms (this machine's figures measured in this run: passed in); each with the ratio.  With
    ``arrow_cpu`` (a function giving the Arrow's real-time factor in CPU seconds of a run), JSBSim and the
    Arrow are also timed in turn, ``pairs`` times, in CPU seconds: on a shared machine a pair timed
    together is the fairer ratio."""
    out = {}
    ps = pathsim_steps_per_s(pathsim_steps)
    if ps is None:
        _missing("PathSim", "pip install pathsim")
    else:
        out["pathsim"] = ps[0]
        print(f"PathSim {_version('pathsim')}, RK4 at 1 ms, the same 300-block patch block for block: "
              f"{ps[0]:,.1f} steps/s ({pathsim_steps} steps; its integrators within {ps[1]:.1e} V of the "
              f"kernel's); the kernel is {bench_steps_per_s / ps[0]:,.0f}x faster")
    js = jsbsim_real_time_factor()
    if js is None:
        _missing("JSBSim", "pip install jsbsim")
    else:
        out["jsbsim"] = js[0]
        arrow_rtf = arrow_steps_per_s * 1e-3
        print(f"JSBSim {_version('jsbsim')}, c172x trimmed straight and level at 120 Hz: {js[0]:,.0f}x real "
              f"time (60 s; height held within {abs(js[1]):.1f} ft); the Arrow at RK4, 1 ms: {arrow_rtf:,.0f}x "
              f"real time, {arrow_rtf / js[0]:.2f} of JSBSim's")
        if arrow_cpu is not None:
            ours, theirs = [], []
            for _ in range(pairs):
                theirs.append(jsbsim_real_time_factor(20.0)[2])
                ours.append(arrow_cpu(20.0))
            a, j = statistics.median(ours), statistics.median(theirs)
            print(f"  timed in turn in CPU seconds ({pairs} pairs of 20-s flights): the Arrow {a:,.0f}x, JSBSim "
                  f"{j:,.0f}x real time: {a / j:.2f} of JSBSim's")
    return out


def _version(package: str) -> str:
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version(package)
    except PackageNotFoundError:
        return "?"
