"""The generated kernel: bit for bit the interpreter's, compiled once per patch structure, and its fall-backs.

Every example patch, a patch with every element kind (run whole and cut into
many small parts) and two Arrow scenarios run on both engines and must give
the same recordings, overloads and status, to the bit.  Parameters, ICs and
input signals changed between runs must not compile anything new (counted
by the loader, not timed).  A kernel that cannot be generated or compiled
leaves the interpreter running, and says so.

Kernels are compiled into the user's cache (``arrow_analog.codegen.cache_root``),
so a second run of these tests loads them; the tests of the cache itself use
a folder of their own.
"""
import ast
import os
import subprocess
import sys
import time
import warnings
from pathlib import Path

import pytest

import arrow_analog
from arrow_analog import codegen, kernel
from arrow_analog import elements as E
from arrow_analog.errors import LoopError, NonFiniteError, SettingError

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ["oscillator", "decay", "division", "card_sweep", "bang_bang", "overload"]

#: every element kind, each way the interpreter runs it
EVERY_KIND = """
blocks:
  - {name: TAB, kind: input, signal: {table: [[0, -40], [0.3, 60], [0.6, 60], [0.6, -30], [1.0, 20]]}, out: u}
  - {name: SIN, kind: input, signal: {sine: {amplitude: 50, freq_hz: 2, phase_deg: 30, offset: 5}}, offset: 3, out: w}
  - {name: GATE, kind: input, signal: {step: {t: 0.2, v: 1}}, out: gate}
  - {name: DEN, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: 30, v1: 90}}, out: den}
  - {name: I1, kind: integrator, in: {x: 2.0, d: 1.0}, out: -xd, ic: 0}
  - {name: I2, kind: integrator, in: {-xd: 2.0}, out: x, ic: 80}
  - {name: PD, kind: pot, in: -xd, k: 0.2, r_pot: 0.01, out: d}
  - {name: PC, kind: pot, in: +ref, k: 0.37, out: pc}
  - {name: SV, kind: servo, in: {u: 1}, out: shaft}
  - {name: SV2, kind: servo, in: {w: 1}, out: shaft2, wn: 20, zeta: 0.5, rate: 200, lo: -60, hi: 60}
  - {name: SV3, kind: servo, in: {u: 2}, out: shaft3}
  - {name: SV4, kind: servo, in: {w: 2.5}, out: shaft4, wn: 30, zeta: 0.7}
  - {name: C1, kind: card, servo: SV, exc: +ref, out: f, taps: [-50, 0, 50], values: [0.2, 0.5, -0.4], r_pot: 0.05, load: 1.0}
  - {name: C2, kind: card, servo: SV, exc: x, out: f2, taps: [-50, 0, 50], values: [-0.9, 0.1, 0.7]}
  - {name: C3, kind: card, servo: SV2, exc: -ref, out: f3, taps: [-60, -20, 20, 60], values: [1, 0.5, -0.5, -1]}
  - {name: MS, kind: multiplier, servo: SV2, y: x, k: 0.8, out: mxs}
  - {name: ME, kind: multiplier, x: x, y: w, out: mxw}
  - {name: MO, kind: multiplier, x: x, y: +ref, k: 1.5, out: mo}
  - {name: R1, kind: relay, ctl: w, a: -ref, b: +ref, hysteresis: 30, out: r1}
  - {name: R2, kind: relay, ctl: x, a: gnd, b: f, out: r2}
  - {name: L, kind: limiter, in: mxw, lo: -20, hi: 30, out: lim}
  - {name: DZ, kind: deadzone, in: w, d: 10, out: dz}
  - {name: DF, kind: diode, in: w, bias: 5, out: df}
  - {name: DR, kind: diode, in: w, forward: 0, out: dr}
  - {name: RS, kind: resolver, servo: SV, x: +ref, y: x, cos: rc, sin: rs, deg_per_volt: 1.5}
  - {name: A1, kind: summer, in: {lim: 2, dz: 3, r1: 0.5, f2: 1, mxs: 0.5}, out: big}
  - {name: A2, kind: summer, in: {df: 1, dr: 1, rc: 0.2, rs: 0.2, f: 1, f3: 1, z2: 0.5}, out: sum7}
  - {name: I3, kind: integrator, in: {r2: 0.5, f3: 1, pc: 0.1}, out: y3, control: gate, control_mode: HOLD}
  - {name: I4, kind: integrator, in: {big: 3}, out: y4, ic: 10, control: r1, control_mode: IC}
  - {name: I5, kind: integrator, in: {sum7: 1, +ref: 0.5}, out: y5}
  - {name: HG1, kind: highgain, in: {x: 0.2, m1: 1, z2: 0.1}, out: z1}
  - {name: M1, kind: multiplier, x: z1, y: den, out: m1}
  - {name: HG2, kind: highgain, in: {z1: 0.3, m2: 1, +ref: 0.1}, out: z2}
  - {name: M2, kind: multiplier, x: z2, y: den, out: m2}
"""
MODES = [(0.1, "HOLD"), (0.15, "OP"), (0.5, "IC", ["I5"]), (0.55, "OP", ["I5"])]


def same(a, b):
    """Two recordings bit for bit: times, traces, overloads, status."""
    assert a.t.tobytes() == b.t.tobytes()
    assert a.data.tobytes() == b.data.tobytes()
    assert [(o.element, o.first_time, o.peak, o.time_overloaded) for o in a.overloads] == \
           [(o.element, o.first_time, o.peak, o.time_overloaded) for o in b.overloads]
    assert a.status == b.status


def both(m, *args, **kw):
    g = m.run(*args, engine="generated", progress=False, **kw)
    i = m.run(*args, engine="interpreter", progress=False, **kw)
    assert (g.engine, i.engine) == ("generated", "interpreter")
    same(g, i)
    return g


@pytest.fixture(scope="module")
def every_kind():
    return arrow_analog.load_string(EVERY_KIND)


from arrow_analog.flight.scenario import build_machine, load_scenario, set_up


@pytest.fixture(scope="module", autouse=True)
def arrow_kernel():
    """The Arrow's kernel, compiled in the background (on the other core) while the tests before it run."""
    sc = load_scenario(ROOT / "examples" / "arrow_elevator_doublet.yaml")
    k = build_machine(sc.patch, sc.inputs).generated_kernel()
    if not k.cached():
        k.compile_in_background()
    return k


@pytest.fixture(scope="module")
def arrow(arrow_kernel):
    """The Arrow trimmed at the elevator doublet's condition: (machine, scenario, settings), its kernel compiled."""
    sc = load_scenario(ROOT / "examples" / "arrow_elevator_doublet.yaml")
    m, _trim, settings, _x0 = set_up(sc)
    deadline = time.monotonic() + 600
    while arrow_kernel.compiling() and time.monotonic() < deadline:
        time.sleep(0.2)
    return m, sc, settings


# --------------------------------------------------------------------------- bit for bit
@pytest.mark.parametrize("name", EXAMPLES)
def test_every_example_bit_identical(example, name):
    m = example(name)
    for method in ("rk4", "heun", "euler"):
        both(m, 4.0, dt=2e-3, method=method)


def test_overload_halt_bit_identical(example):
    rec = both(example("overload"), 15.0, dt=1e-3, halt_on_overload=True)
    assert rec.status.startswith("halted")


def test_every_kind_bit_identical(every_kind):
    used = {b.kind.opcode for b in every_kind.patch.blocks.values()}
    assert {k.opcode for k in E.KINDS.values()} <= used          # a new kind must be added here
    rec = both(every_kind, 1.0, dt=1e-3, modes=MODES)
    # latched: amplifiers that clipped, servos commanded past the shaft's end (ideal and stateful), a card off its taps
    assert {"summer", "multiplier", "integrator", "card"} <= {o.kind for o in rec.overloads}
    assert {"SV3", "SV4"} <= {o.element for o in rec.overloads}
    both(every_kind, 1.0, dt=1e-3, method="euler", every=7)


def test_cut_into_many_parts():
    """Parts of a few calls each: a loop kept whole, a card group's search again in each part that uses it."""
    m = arrow_analog.load_string("""
blocks:
  - {name: TAB, kind: input, signal: {table: [[0, -60], [1, 60]]}, out: u}
  - {name: SV, kind: servo, in: {u: 1}, out: shaft}
  - {name: C1, kind: card, servo: SV, exc: +ref, out: f1, taps: [-50, 0, 50], values: [0.2, 0.5, -0.4]}
  - {name: A1, kind: summer, in: {f1: 1}, out: a1}
  - {name: I1, kind: integrator, in: {a1: 1, z: 0.5}, out: x, ic: 20}
  - {name: C2, kind: card, servo: SV, exc: x, out: f2, taps: [-50, 0, 50], values: [-0.9, 0.1, 0.7]}
  - {name: HG1, kind: highgain, in: {f2: 0.2, m1: 1}, out: z}
  - {name: M1, kind: multiplier, x: z, y: den, out: m1}
  - {name: DEN, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: 30, v1: 90}}, out: den}
  - {name: C3, kind: card, servo: SV, exc: z, out: f3, taps: [-50, 0, 50], values: [-0.3, 0.3, 0.9]}
""")
    whole = m.run(1.0, dt=1e-3, engine="interpreter")
    m._kernel = codegen.Kernel(codegen.generate(m.program, part_calls=2))
    assert m._kernel.source.parts >= 6
    same(m.run(1.0, dt=1e-3, engine="generated"), whole)


def test_nonfinite_stop_is_the_interpreters():
    """A multiplier fed an infinity (1/0 by a high-gain divider whose denominator reaches 0) stops both alike."""
    m = arrow_analog.load_string("""
blocks:
  - {name: DEN, kind: input, signal: {ramp: {t0: 0, t1: 1, v0: 40, v1: -40}}, out: den}
  - {name: BIG, kind: input, signal: {table: [[0, 10], [0.3, 10], [0.3, 1e308], [1, 1e308]]}, out: big}
  - {name: M1, kind: multiplier, x: big, y: big, out: m}
  - {name: I1, kind: integrator, in: {m: 1}, out: x}
""")
    errors = []
    for engine in ("generated", "interpreter", "oracle"):
        with pytest.raises(NonFiniteError) as e:
            m.run(1.0, dt=1e-2, engine=engine)
        errors.append(e.value)
    assert errors[0].element == "M1" and errors[0].time == pytest.approx(0.3)
    assert [e.recording.engine for e in errors] == ["generated", "interpreter", "oracle"]
    for other in errors[1:]:
        assert str(other) == str(errors[0])
        same(other.recording, errors[0].recording)


def test_loop_errors_are_the_interpreters():
    # z > 0 feeds back +100 V, z <= 0 feeds back -100 V: no z balances x = 50 V
    m = arrow_analog.load_string("""
blocks:
  - {name: P1, kind: pot, in: +ref, k: 0.5, out: x}
  - {name: R1, kind: relay, ctl: z, a: -ref, b: +ref, out: r}
  - {name: HG1, kind: highgain, in: {x: 1, r: 1}, out: z}
""")
    msgs = []
    for engine in ("generated", "interpreter"):
        with pytest.raises(LoopError) as e:
            m.run(0.1, engine=engine)
        msgs.append(str(e.value))
    assert msgs[0] == msgs[1] and "did not settle" in msgs[0]


def test_every_arrow_scenario_bit_identical(arrow):
    """The example scenarios (their own trims, inputs and dampers) on one kernel: the Arrow's structure is one."""
    key = arrow[0].generated_kernel().key
    for path in sorted((ROOT / "examples").glob("arrow_*.yaml")):
        sc = load_scenario(path)
        m, _trim, st, _x0 = set_up(sc)
        assert m.generated_kernel().key == key, path.name
        rec = both(m, sc.t_end, dt=sc.dt, every=sc.every, record=sc.record, set=st)
        assert rec.status == "completed" and len(rec.t) == int(round(sc.t_end / sc.dt)) // sc.every + 1


# --------------------------------------------------------------------------- compiled once
def test_runtime_parameters_compile_nothing(every_kind):
    m = every_kind
    both(m, 0.5, dt=1e-3)                                          # compiled (or loaded) here
    compiled, loops = codegen.compilations, len(kernel.run.signatures)
    settings = [{"PD.k": 0.6}, {"I2.ic": -40.0, "I4.ic": 55.0}, {"SIN.offset": -12.0}, {"R1.hysteresis": 4.0},
                {"C1.r_pot": 0.0, "SV2.wn": 5.0, "SV2.rate": 0.0, "L.hi": 10.0, "ME.k": 1.7}]
    for st in settings:
        both(m, 0.5, dt=1e-3, set=st)
    # input signals of other shapes, sizes and times: another machine, the same kernel
    other = EVERY_KIND.replace("{table: [[0, -40], [0.3, 60], [0.6, 60], [0.6, -30], [1.0, 20]]}",
                               "{table: [[0, 10], [0.25, -70], [0.5, 20]]}")
    other = other.replace("{sine: {amplitude: 50, freq_hz: 2, phase_deg: 30, offset: 5}}",
                          "{doublet: {t: 0.1, width: 0.2, v: 40}}")
    other = other.replace("{step: {t: 0.2, v: 1}}", "{sine: {amplitude: 1, freq_hz: 3}}")
    m2 = arrow_analog.load_string(other)
    assert m2.generated_kernel().key == m.generated_kernel().key
    both(m2, 0.5, dt=1e-3)
    assert (codegen.compilations, len(kernel.run.signatures)) == (compiled, loops)


def test_the_kernel_is_the_structure(every_kind):
    """What is written in: a gain (fixed at load) or a card's taps make another kernel; a pot setting does not."""
    key = every_kind.generated_kernel().key
    assert arrow_analog.load_string(EVERY_KIND.replace("k: 0.37", "k: 0.9")).generated_kernel().key == key
    assert arrow_analog.load_string(EVERY_KIND.replace("[0.2, 0.5, -0.4]", "[0.2, 0.6, -0.4]")) \
        .generated_kernel().key != key
    assert arrow_analog.load_string(EVERY_KIND.replace("big: 3}", "big: 3, x: 1}")).generated_kernel().key != key


def test_source_holds_numbers_and_its_own_names_only():
    m = arrow_analog.load_string("""
nets:
  "x); import os #": {quantity: x, unit: V, scale: 1}
blocks:
  - {name: "__import__('os')", kind: input, signal: {constant: 20}, out: "x); import os #"}
  - {name: "P; print(1)", kind: pot, in: "x); import os #", k: 0.5, out: "y'); z"}
  - {name: I1, kind: integrator, in: {"y'); z": 1}, out: q}
""")
    text = m.generated_kernel().source.text
    for name in list(m.patch.blocks) + list(m.patch.nets):
        if len(name) > 2:
            assert name not in text
    tree = ast.parse(text)
    strings = {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}
    docstrings = {ast.get_docstring(f, clean=False) for f in ast.walk(tree)
                  if isinstance(f, (ast.Module, ast.FunctionDef))}
    assert strings <= {"numpy"} | docstrings
    assert {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)} <= _own_names(tree)


def _own_names(tree):
    names = {"np", "carray", "cfunc", "njit", "P", "CARD_TAPS", "CARD_FRACTIONS"}
    for n in ast.walk(tree):
        if isinstance(n, ast.FunctionDef):
            names.add(n.name)
            names.update(a.arg for a in n.args.args)
        elif isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store):
            names.add(n.id)
    return names


# --------------------------------------------------------------------------- engines, fall-backs, the cache
def test_engine_names(example):
    m = example("decay")
    assert m.run(0.01, engine="numba").engine == "interpreter"
    assert m.run(0.01, engine="oracle").engine == "oracle"
    assert m.run(0.01).engine in ("generated", "interpreter")
    with pytest.raises(SettingError):
        m.run(0.01, engine="fortran")


def test_falls_back_when_it_cannot_be_generated(monkeypatch, example):
    def refuse(program, part_calls=codegen.PART_CALLS):
        raise codegen.CannotGenerate("not this one")
    monkeypatch.setattr(codegen, "generate", refuse)
    m = arrow_analog.load(ROOT / "examples" / "decay.yaml")
    with pytest.warns(RuntimeWarning, match="not this one"):
        rec = m.run(0.5, engine="generated")
    assert rec.engine == "interpreter"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert m.run(0.5).engine == "interpreter"                 # auto: silently
    same(rec, example("decay").run(0.5, engine="interpreter"))


def test_falls_back_when_it_does_not_compile(monkeypatch, tmp_path):
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    m = arrow_analog.load_string("blocks: [{name: I1, kind: integrator, in: {x: 0.25}, out: x, ic: 50}]")

    def broken(self):
        raise RuntimeError("numba said no")
    monkeypatch.setattr(codegen.Kernel, "load", broken)
    with pytest.warns(RuntimeWarning, match="numba said no"):
        assert m.run(0.1, engine="generated").engine == "interpreter"
    assert m.run(0.1).engine == "interpreter"


def test_auto_takes_it_once_compiled_and_another_process_loads_it(monkeypatch, tmp_path):
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    patch = "blocks: [{name: I1, kind: integrator, in: {x: 0.5}, out: x, ic: 60}, " \
            "{name: P1, kind: pot, in: x, k: 0.3, out: px}]"
    m = arrow_analog.load_string(patch)
    assert not m.generated_kernel().cached()
    assert m.run(0.1).engine == "interpreter"                     # auto, nothing compiled yet
    n = codegen.compilations
    assert m.run(0.1, engine="generated").engine == "generated"
    assert codegen.compilations == n + 1 and m.generated_kernel().cached()
    assert m.run(0.1).engine == "generated"
    script = ("import arrow_analog, arrow_analog.codegen as c\n"
              f"m = arrow_analog.load_string({patch!r})\n"
              "r = m.run(0.1)\n"
              "print(r.engine, c.compilations, m.generated_kernel().key)\n")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True,
                         env={**os.environ, "PYTHONPATH": str(ROOT)}).stdout.split()
    assert out == ["generated", "0", m.generated_kernel().key]


def test_auto_compiles_in_the_background(monkeypatch, tmp_path):
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(tmp_path))
    monkeypatch.setattr(codegen, "BACKGROUND_AFTER", 0.0)
    m = arrow_analog.load_string("blocks: [{name: I1, kind: integrator, in: {x: 0.5}, out: x, ic: 70}, "
                                 "{name: L1, kind: limiter, in: x, lo: -10, hi: 10, out: lx}]")
    k = m.generated_kernel()
    assert m.run(0.1).engine == "interpreter"                     # and a compiler started
    assert k.compiling()
    deadline = time.monotonic() + 300
    while k.compiling() and time.monotonic() < deadline:
        time.sleep(0.2)
    assert k.cached(), (k.folder / "compile.log").read_text()
    assert m.run(0.1).engine == "generated"


# --------------------------------------------------------------------------- the Arrow (last: its kernel compiles meanwhile)
def test_arrow_scenarios_bit_identical(arrow):
    m, sc, settings = arrow
    before = codegen.compilations
    both(m, 10.0, dt=sc.dt, record=sc.record, set=settings)
    first = codegen.compilations
    assert first - before <= 1                 # 0 when the background compiler finished first
    # another scenario at the same trim: other pilot inputs (other tables, on other input blocks), the same kernel
    sc2 = load_scenario(ROOT / "examples" / "arrow_rudder_doublet.yaml")
    m2 = build_machine(sc2.patch, sc2.inputs)
    assert m2.generated_kernel().key == m.generated_kernel().key
    both(m2, 10.0, dt=sc2.dt, record=sc2.record, set=settings)
    assert codegen.compilations == first


def test_the_command_runs_the_engine_it_is_given(monkeypatch, capsys, tmp_path):
    from arrow_analog import machine
    from arrow_analog.cli import main
    seen = []
    real = machine.Machine._step_function

    def spy(self, engine, *work):
        fn, ran = real(self, engine, *work)
        seen.append(ran)
        return fn, ran
    monkeypatch.setattr(machine.Machine, "_step_function", spy)
    monkeypatch.setenv("ARROW_ANALOG_ENGINE", "interpreter")        # --engine wins over the environment
    outs = []
    for engine in ("oracle", "generated"):
        out = tmp_path / f"{engine}.csv"
        assert main(["run", "decay", "--t-end", "0.2", "--engine", engine, "--out", str(out)]) == 0
        outs.append(out.read_text())
    assert seen == ["oracle", "generated"] and outs[0] == outs[1]
    assert machine.DEFAULT_ENGINE is None                            # put back
    assert main(["run", "decay", "--t-end", "0.2"]) == 0
    assert seen[-1] == "interpreter"


def test_a_cache_that_cannot_be_written_never_fails_a_run(monkeypatch, tmp_path, example):
    blocked = tmp_path / "not-a-folder"
    blocked.write_text("a file where the cache folder would be")
    monkeypatch.setenv("ARROW_ANALOG_CACHE", str(blocked))
    monkeypatch.setattr(codegen, "BACKGROUND_AFTER", 0.0)
    m = arrow_analog.load_string("blocks: [{name: I1, kind: integrator, in: {x: 0.5}, out: x, ic: 30}, "
                                 "{name: L1, kind: limiter, in: x, lo: -10, hi: 10, out: lx}, "
                                 "{name: P1, kind: pot, in: lx, k: 0.25, out: px}]")
    whole = m.run(0.3, engine="interpreter")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        same(m.run(0.3), whole)                                    # auto: the interpreter, silently
        same(m.run(0.3), whole)                                    # and no background compiler could start
    assert not m.generated_kernel().compiling()
    with pytest.warns(RuntimeWarning, match="not available"):
        rec = m.run(0.3, engine="generated")
    assert rec.engine == "interpreter"
    same(rec, whole)


def test_a_flight_with_events_bit_identical(arrow, monkeypatch):
    """The take-off: events at times and on conditions (chunks re-run to the step a condition holds), both engines."""
    from arrow_analog import machine
    from arrow_analog.flight.scenario import fly
    sc = load_scenario(ROOT / "examples" / "arrow_takeoff.yaml")
    flights = {}
    for engine in ("generated", "interpreter"):
        monkeypatch.setattr(machine, "DEFAULT_ENGINE", engine)
        f = fly(sc, progress=False)
        assert f.recording.engine == engine
        flights[engine] = f
    g, i = flights["generated"], flights["interpreter"]
    same(g.recording, i.recording)
    assert g.events == i.events and len(g.events) >= 5
