"""The ``arrow-analog`` command: run, check, kinds, cards, trim, modes, envelope, scaling, panel, sweep, bench.

Every error about what it was given is an :class:`~arrow_analog.errors.AnalogError`,
printed as one line (or a ``file:line: element: message`` list), never a traceback;
so is a bad argument, and an output file that cannot be written.

Exit status: 0 the command completed; 1 bad input (a patch, scenario, card
set, argument or output file that cannot be used; a run refused); 2 no
command given (the help is printed); 3 a run stopped at its first overload
(``--halt-on-overload``); 130 interrupted (Ctrl-C); 141 the output pipe was
closed (``| head``).
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

from . import __version__
from .errors import AnalogError, PatchError
from .resources import data_path, shipped

# Each command imports what it uses when it runs, so that ``--version``, ``--help`` and ``check``
# do not pay for numba, matplotlib or scipy (a few tenths of a second each).

DEFAULT_PATCH = data_path("examples", "arrow_elevator_doublet.yaml")
DEFAULT_T_END = 10.0
DEFAULT_DT = 1e-3
#: what the output files may be: the recording's formats, the chart's (the first is the default suffix)
OUT_SUFFIXES = (".csv", ".npz")
PLOT_SUFFIXES = (".png", ".pdf", ".svg")
#: exit status
EXIT_OK, EXIT_BAD, EXIT_NO_COMMAND, EXIT_HALTED, EXIT_INTERRUPTED = 0, 1, 2, 3, 130


class Refused(AnalogError, ValueError):
    """A command-line argument, or an output file, that cannot be used."""


class _Usage(Exception):
    """argparse could not read the command line."""


class _Help(argparse.HelpFormatter):
    """argparse's help, with ``{dampers}`` written out only when the help is printed (the list lives
    with the reference, which the commands that need no aircraft should not have to import)."""

    def _expand_help(self, action):
        text = super()._expand_help(action)
        if "{dampers}" in text:
            from .flight.reference import DAMPERS
            text = text.replace("{dampers}", ",".join(DAMPERS))
        return text


class _Parser(argparse.ArgumentParser):
    """argparse, its errors one line (and exit status 1) instead of the usage and exit status 2."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _Help)
        super().__init__(*args, **kwargs)

    def error(self, message):
        raise _Usage(f"{self.prog}: {message} (see {self.prog} --help)")


def _number(text) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


def _seconds(text) -> float:
    value = _number(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"a number of seconds ≥ 0, not {text!r}")
    return value


def _nonneg(text) -> float:
    value = _number(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"a number ≥ 0, not {text!r}")
    return value


def _step(text) -> float:
    value = _number(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"a number of seconds > 0, not {text!r}")
    return value


def _whole(text) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a whole number ≥ 1, not {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"a whole number ≥ 1, not {text!r}")
    return value


def _parse_set(items, option="--set", example="P1.k=0.25"):
    out = {}
    for item in items or ():
        name, eq, value = item.partition("=")
        if not eq or not name.strip():
            raise Refused(f"{option} {item!r}: write NAME=VALUE, e.g. {example}")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise Refused(f"{option} {item!r}: {value!r} is not a number") from None
        if not math.isfinite(out[name.strip()]):
            raise Refused(f"{option} {item!r}: {value.strip()!r} is not a finite number")
    return out


def _parse_modes(text):
    if not text:
        return None
    modes = []
    for part in text.split(","):
        t, _, m = part.partition(":")
        try:
            t = float(t)
        except ValueError:
            raise Refused(f"--modes {text!r}: write T:MODE,..., e.g. 0:IC,1:OP") from None
        if not (math.isfinite(t) and t >= 0):
            raise Refused(f"--modes {text!r}: a switch's time is a finite number of seconds ≥ 0, not {t:g}")
        modes.append((t, m.strip().upper()))
    return modes


def _patch_path(name) -> Path:
    """A patch or scenario argument: a path, or the name of a shipped example or patch (``oscillator``, ``arrow``)."""
    p = Path(name)
    if not p.exists() and shipped(name) is not None:
        return shipped(name)
    return p


def _fail(message: str, code: int = 1):
    print(message, file=sys.stderr)
    return code


def cmd_run(args) -> int:
    from .drawing import Drawer
    # a run that will draw starts its drawing worker first, before numba is imported (arrow_analog.drawing)
    default_job = args.patch is None
    with Drawer(None if default_job or args.plot else False) as drawer:
        if default_job and not args.nets:
            drawer.prepare("panel")
        from . import machine
        kept = machine.DEFAULT_ENGINE
        machine.DEFAULT_ENGINE = args.engine or kept      # the engine of this command's runs (a scenario's too)
        try:
            return _run(args, drawer)
        finally:
            machine.DEFAULT_ENGINE = kept


def _run(args, drawer) -> int:
    from .flight.scenario import is_scenario, run_problems
    from .flight.sweep import is_sweep
    from .machine import NonFiniteError, RunInterrupted, load
    default_job = args.patch is None
    patch = _patch_path(args.patch) if args.patch else DEFAULT_PATCH
    if is_sweep(patch):
        return _fail(f"arrow-analog: {patch} is a sweep: fly it with 'arrow-analog sweep {args.patch}'")
    if is_scenario(patch):
        return _fly(args, patch, default_job, drawer)
    try:
        m = load(patch)
    except PatchError as e:
        return _fail(f"{patch}: the patch has {len(e.problems)} problem(s):\n{e}")
    set_ = _parse_set(args.set)
    modes_ = _parse_modes(args.modes)
    nets = [n.strip() for n in args.nets.split(",")] if args.nets else None
    for i, n in enumerate(nets or ()):
        if n not in m.program.net_index:
            return _fail(f"arrow-analog: --nets: no net {n!r} in {patch}")
        if n in nets[:i]:
            return _fail(f"arrow-analog: --nets: {n!r} is named twice")
    every = args.every or 1
    # a plain patch records every net (--nets only chooses what is printed and drawn)
    names = {"t_end": "--t-end", "dt": "--dt", "every": "--every", "record": None}
    for key, message in run_problems(args.t_end, args.dt, every, len(m.nets), names):
        return _fail(f"arrow-analog: {names.get(key) or 'the run'}: {message}")
    out, plot = _outputs(args, patch.stem if default_job else None)
    if out is False or plot is False:
        return EXIT_BAD
    show = nets or [m.patch.blocks[i].outs["out"] for i in m.integrators()] or \
        [n for n in m.nets if n not in ("+ref", "-ref", "gnd")]
    if plot:
        drawer.prepare("strip chart", strips=len(show[:8]))
    title = m.patch.title or patch.stem
    try:
        rec = m.run(args.t_end, dt=args.dt, method=args.method, every=every, set=set_,
                    modes=modes_, halt_on_overload=args.halt_on_overload,
                    progress=True if args.progress else None)
    except (RunInterrupted, NonFiniteError) as e:
        return _cut_short(e, out, plot, title, m, drawer)
    print(f"{patch}: {title}")
    print(f"  {len(m.patch.blocks)} blocks, {len(m.integrators())} integrators; "
          f"{rec.method} at dt = {args.dt:g} s to t = {rec.t[-1]:g} s ({rec.status})")
    _print_table(rec, show)
    print(rec.overload_report())
    return _write(rec, out, plot, show, title, m, drawer)


def _fly(args, path, default_job, drawer) -> int:
    """Run a scenario: trim, modes, the flight, peaks, overloads, recording and strip chart."""
    from .flight.panel import DISPLAY_NETS, peak_time
    from .flight.reference import Reference
    from .flight.groundrun import report as ground_report
    from .flight.scenario import COMMAND_LINE, OPTIONS, fly, load_scenario, parse_dampers
    from .machine import NonFiniteError, RunInterrupted
    if args.modes:
        return _fail("arrow-analog: --modes does not apply to a scenario, which starts in OP from its trim")
    sc = load_scenario(path)
    overrides = {"t_end": args.t_end if args.t_end_given else None, "dt": args.dt if args.dt_given else None,
                 "every": args.every, "record": [n.strip() for n in args.nets.split(",")] if args.nets else None}
    for key, value in overrides.items():
        if value is not None:
            setattr(sc, key, value)
            sc.origins[key] = (COMMAND_LINE, None, OPTIONS[key])
    if args.dampers is not None:
        sc.dampers = parse_dampers(args.dampers, "--dampers")
    shown = list(sc.record)
    if default_job and not args.nets:           # the panel's nets too, for the snapshot
        sc.record = shown + [n for n in DISPLAY_NETS if n not in shown]
    set_ = _parse_set(args.set)
    out, plot = _outputs(args, path.stem if default_job else None)
    if out is False or plot is False:
        return EXIT_BAD
    if plot:
        drawer.prepare("strip chart", strips=len(shown[:8]))
    ref = Reference()
    try:
        flight = fly(sc, ref, progress=True if args.progress else None, method=args.method,
                     set=set_, halt_on_overload=args.halt_on_overload)
    except PatchError as e:
        return _fail(f"{sc.patch}: the patch has {len(e.problems)} problem(s):\n{e}")
    except (RunInterrupted, NonFiniteError) as e:
        return _cut_short(e, out, plot, sc.name, None, drawer)
    m, rec, tr = flight.machine, flight.recording, flight.trim
    print(f"{path}: {sc.name}")
    print(tr.report())
    print("  machine settings: " + ", ".join(f"{k} = {v:.4f} V" for k, v in flight.settings.items()))
    _print_modes(ref, tr, m, sc.dampers)
    print(f"flight: {len(m.patch.blocks)} blocks, {rec.method} at dt = {sc.dt:g} s for {sc.t_end:g} s ({rec.status}); "
          f"dampers {_dampers_label(sc.dampers)}")
    _print_table(rec, shown)
    if flight.events:
        print("events:")
        for t, name, why, what in flight.events:
            print(f"  t = {t:8.3f} s  {name} ({why}): {what}")
    ground = ground_report(rec)
    if ground:
        print(ground)
    print(rec.overload_report())
    panel = None
    if default_job and not args.nets and not rec.status.startswith("halted"):    # a panel only with status 0
        panel = {"path": Path("out") / f"{path.stem}-panel.png", "at": peak_time(rec, shown), "title": sc.name}
    return _write(rec, out, plot, shown, sc.name, m, drawer, panel)


def _outputs(args, default_stem):
    """The recording's and the chart's paths, settled before the run: (out, plot), each a Path or None.

    The default job writes both under ``out/``, under a free name.  A path
    that cannot be written is refused (:func:`output_path`); one that exists
    and may not be overwritten is False (the message printed).
    """
    from .recording import free_name, may_write
    out, plot = args.out, args.plot
    if default_stem is not None:
        out = out or free_name(Path("out") / f"{default_stem}.csv")
        plot = plot or free_name(Path("out") / f"{default_stem}.png")
    settled = []
    for path, option, suffixes in ((out, "--out", OUT_SUFFIXES), (plot, "--plot", PLOT_SUFFIXES)):
        if path is None:
            settled.append(None)
            continue
        path = output_path(path, option, suffixes)
        if not may_write(path, args.force):
            _fail(f"arrow-analog: {path} exists; not overwritten (use --force, or another {option})")
            path = False
        settled.append(path)
    return tuple(settled)


def _dampers_label(dampers) -> str:
    from .flight.reference import DAMPERS
    dampers = tuple(dampers)
    return "all" if dampers == DAMPERS else ("none" if not dampers else ",".join(dampers))


def output_path(path, option: str, suffixes) -> Path:
    """``path`` as a file the command may write, its suffix settled; else :class:`Refused`, saying why.

    A name without a suffix gets the first of ``suffixes`` (before anyone
    asks whether it may be overwritten); another suffix is refused, naming
    those that are known.  A folder, a device or anything else that is not
    a regular file is refused, and so is a folder that cannot be written in.
    """
    raw = str(path)
    if not raw.strip():
        raise Refused(f"{option}: give a file name, e.g. run{suffixes[0]}")
    path = Path(path)
    what = "a recording" if option == "--out" else "a chart"
    known = ", ".join(suffixes[:-1]) + f" or {suffixes[-1]}"
    if path.is_dir() or raw.endswith(("/", os.sep)):
        raise Refused(f"{option} {raw}: is a folder; name a file in it, e.g. {path / ('run' + suffixes[0])}")
    if path.exists() and not path.is_file():
        raise Refused(f"{option} {raw}: not a regular file (a device, pipe or socket); name a file")
    if not path.suffix:
        path = path.with_name(path.name + suffixes[0])
    if path.suffix.lower() not in suffixes:
        raise Refused(f"{option} {raw}: unknown suffix {path.suffix!r}: {what} is {known}")
    if path.is_dir():
        raise Refused(f"{option} {path}: is a folder; name a file in it, e.g. {path / ('run' + suffixes[0])}")
    if path.exists() and not path.is_file():
        raise Refused(f"{option} {path}: not a regular file (a device, pipe or socket); name a file")
    folder = path.parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise Refused(f"{option} {path}: {folder} is not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise Refused(f"{option} {path}: cannot write in {folder}: permission denied")
    return path


def _cut_short(e, out, plot, title, m, drawer) -> int:
    """A run that Ctrl-C or a NaN stopped: what it simulated is reported and written, marked as such."""
    from .machine import NonFiniteError
    rec = e.recording
    print(f"the run was cut short: {rec.status}; {len(rec.t)} samples kept"
          + (f", to t = {rec.t[-1]:g} s" if len(rec.t) else ""))
    if len(rec.t):
        _print_table(rec, list(rec.nets)[:12])
        print(rec.overload_report())
        _write(rec, out, plot, list(rec.nets), f"{title} ({rec.status})", m, drawer)
    if isinstance(e, NonFiniteError):
        return _fail(f"arrow-analog: {e}", EXIT_BAD)
    return _fail(f"arrow-analog: {rec.status}", EXIT_INTERRUPTED)


def _write(rec, out, plot, nets, title, m, drawer, panel=None) -> int:
    """Write the recording and the chart (paths settled by :func:`_outputs`), and the instrument panel
    if asked (``panel``: its path before a free name is found, its time and title); the run's exit status.

    The drawings go to ``drawer`` (:class:`~arrow_analog.drawing.Drawer`) first, so that its worker
    draws them while this process writes the recording; each line is printed as before, in order,
    once its file is written.
    """
    halted = rec.status.startswith("halted")
    drawings = []
    if plot:
        driven = {m.patch.blocks[o.element].outs.get("out") for o in rec.overloads} if m is not None else set()
        drawings.append(("strip chart", {"nets": nets[:8], "path": plot, "title": title, "overloaded": driven}))
    if panel:
        drawings.append(("panel", panel))
    drawn = drawer.draw(rec, drawings)
    if out:
        out.parent.mkdir(parents=True, exist_ok=True)
        rec.save(out, overwrite=True)
        print(f"recording: {out}")
    if plot:
        next(drawn)
        print(f"strip chart: {plot}")
    if panel:
        print(f"instrument panel at t = {panel['at']:g} s (the peak response): {next(drawn)}")
    if halted:
        return _fail(f"arrow-analog: the run {rec.status} (--halt-on-overload): exit status {EXIT_HALTED}",
                     EXIT_HALTED)
    return EXIT_OK


def _print_table(rec, nets):
    w = max([11, *(len(n) for n in nets)]) + 1          # a long net name keeps its own column
    print(f"  {'net':<{w}}{'quantity':<26}{'final V':>10}{'final':>13}  {'unit':<8}{'peak |V|':>9}")
    peaks = rec.peaks()
    for n in nets:
        q, u, _s = rec.nets[n]
        v = rec.volts(n)[-1]
        print(f"  {n:<{w}}{q[:25]:<26}{v:>10.4f}{rec.eng(n)[-1]:>13.6g}  {u:<8}{peaks[n]:>9.3f}")


def cmd_check(args) -> int:
    """Every problem of every stage reached, in one run: the loader's (every sheet), the graph
    passes', then the compiler's (cards, tables).  A later stage looks only at what an earlier one
    could read (``PatchError.patch``), so that nothing is reported that only follows from a problem
    already reported."""
    from .cards import CardError, load_cards
    from .graph import PASSES, check_highgain_in_loop, patch_graph
    from .netlist import PatchError, Problem, load_patch
    from .program import Context, compile_patch
    from .safeyaml import shown

    def card_problem(patch, e):
        file, line = patch.card_set_at or (patch.files[0] if patch.files else "<patch>", None)
        return Problem(file, line, None, f"card set {patch.card_set or 'cg29'!r}: {e}")

    def table_problems(patch):
        """The compiler's problems of each block's table (a card's card, an input's points) that
        can be found on the part of the patch that was read."""
        found = []
        cards = None
        if any("card" in b.options for b in patch.blocks.values()):
            try:
                cards = load_cards(patch.card_set or "cg29")
            except CardError as e:
                if not any((p.file, p.line) == patch.card_set_at for p in problems):
                    found.append(card_problem(patch, e))
                return found
        nets = list(patch.nets)
        ctx = Context(patch, {n: i for i, n in enumerate(nets)}, cards, {})
        for b in patch.blocks.values():
            if not b.kind.table:
                continue
            on_shaft = any(port.kind == "servo" for port in b.kind.inputs)
            servo = patch.blocks.get(b.servo) if b.servo is not None else None
            if on_shaft and (servo is None or not servo.kind.drives_shaft):
                continue
            try:
                b.kind.table(b, ctx)
            except ValueError as e:
                found.append(Problem(b.file, b.line, b.name, str(e)))
        return found

    problems, prog = [], None
    try:
        patch = load_patch(_patch_path(args.patch))
    except PatchError as e:
        problems.extend(e.problems)
        patch = getattr(e, "patch", None)
    if patch is not None:
        graph_problems = []
        g = patch_graph(patch)
        for check in PASSES:
            if check is check_highgain_in_loop and patch.partial:
                continue                # the loop it needs may run through what was not read
            try:
                check(g)
            except PatchError as e:
                graph_problems.extend(e.problems)
        problems.extend(graph_problems)
        if not problems:
            try:
                prog = compile_patch(patch)
            except PatchError as e:
                problems.extend(e.problems)
            except CardError as e:
                problems.append(card_problem(patch, e))
        else:
            problems.extend(table_problems(patch))
    if problems:
        print(f"{shown(args.patch)}: {len(problems)} problem(s)")
        print("\n".join(str(p) for p in problems))
        return 1
    print(f"{shown(args.patch)}: clean: {len(patch.blocks)} blocks on {len(patch.files)} sheet(s), "
          f"{len(prog.net_names)} nets, {prog.n_states} states, {len(prog.loops)} high-gain loop(s)")
    if not args.static:
        return 0
    from .flight.arrow import STATE
    from .flight.static import check_report, static_check
    from .flight.reference import Reference
    from .flight.scenario import parse_dampers
    from .flight.trim import NoTrim, trim
    from .machine import Machine
    dampers = parse_dampers(args.dampers, "--dampers")
    at = _parse_set([p for item in args.at or () for p in item.split(",")], "--at", "p=5")
    unknown = sorted(set(at) - set(STATE))
    if unknown:
        raise Refused(f"--at {unknown[0]!r}: not a state; the states are {', '.join(STATE)}")
    ref = Reference()
    try:
        tr = trim(args.mach, args.alt, ref)
    except NoTrim as e:
        return _fail(str(e))
    print(f"at the {tr.report()}")
    x = [float(v) for v in tr.state]
    for name, dx in at.items():
        x[STATE.index(name)] += dx
    if at:
        print("  the state moved off the trim by " + ", ".join(f"{k} {v:+g}" for k, v in at.items())
              + " (engineering units)")
    print(f"  dampers {_dampers_label(dampers)}")
    try:
        readings = static_check(Machine(prog), x, tr.controls, ref.variant(dampers=dampers))
    except PatchError as e:
        return _fail(f"{args.patch}: no static check: the reference's states and controls are not all on it:\n{e}")
    print(check_report(readings, args.tol))
    return 1 if any(abs(r.error) > args.tol for r in readings) else 0


def cmd_kinds(args) -> int:
    from .elements import describe_kinds
    print(describe_kinds())
    return 0


def cmd_cards(args) -> int:
    from .cards import card_summary, load_cards
    from .plots import draw_cards
    cards = load_cards(args.card_set, path=args.path)
    print(card_summary(cards))
    if args.plot:
        files = draw_cards(cards, args.plot)
        print(f"{len(files)} card plots in {args.plot}")
    return 0


def cmd_trim(args) -> int:
    from .flight.arrow import load_arrow, settings
    from .flight.reference import GROUND, Reference
    from .flight.scenario import parse_dampers
    from .flight.trim import check_condition, trim
    if args.mach is None:
        args.mach = 0.0 if getattr(args, "ground", False) else 0.9
    if getattr(args, "ground", False):
        return _ground_trim(args)
    check_condition(args.mach, args.alt)         # before the cards are read
    ref = Reference()
    if args.cmd == "modes" and args.compare_equations:
        return _compare_equations(args, ref)
    dampers = parse_dampers(args.dampers, "--dampers")
    tr = trim(args.mach, args.alt, ref)
    print(tr.report())
    if tr.h - GROUND.hcg < 0.11:         # the weight-on-wheels relay would be in (sheet 3.15)
        print(f"NOTE: at {tr.h:g} ft the c.g. is {GROUND.hcg - tr.h:+.2f} ft below its standing height on a "
              f"sea-level runway ({GROUND.hcg:g} ft): over a runway (a scenario's runway: true) this condition is "
              "ON THE GROUND, the gear on the runway; without one (the default) the patch flies it in the air, "
              "as these figures are")
    if args.cmd == "trim":
        st = settings(load_arrow(), tr.state, tr.controls, dampers=dampers)
        print(f"machine settings (IC and input offsets, volts; dampers {_dampers_label(dampers)}):")
        for k, v in st.items():
            print(f"  {k:<12} {v:>10.4f}")
        return 0
    _print_modes(ref, tr, dampers=dampers)
    return 0


def _ground_trim(args) -> int:
    """``trim --ground`` / ``modes --ground``: the aircraft on the runway, said as such."""
    from .flight.arrow import load_arrow, settings
    from .flight.reference import Reference
    from .flight.scenario import parse_dampers
    from .flight.trim import NoTrim, ground_trim
    ref = Reference()
    try:
        tr = ground_trim(args.mach, ref)
    except NoTrim as e:
        return _fail(f"arrow-analog: {e}")
    print(tr.report())
    if args.cmd == "modes":
        print("ON THE GROUND: no modes of free flight: the aircraft stands on its gear (sheets 3.13-3.15 hold "
              "alpha to theta, beta, and the c.g. on the oleos)")
        return 0
    machine = load_arrow()
    st = settings(machine, tr.state, tr.controls, dampers=parse_dampers(args.dampers, "--dampers"))
    st.update({"GEAR.offset": 100.0, "I_GEAR.ic": 50.0, "RWY.offset": 100.0})
    print("machine settings (IC and input offsets, volts; on the ground, gear down):")
    for k, v in st.items():
        print(f"  {k:<12} {v:>10.4f}")
    return 0


def _print_modes(ref, tr, machine=None, dampers=None):
    from .flight.arrow import load_arrow
    from .flight.modes import limits_at_trim, modes, modes_side_by_side, modes_table, patch_modes
    from .flight.reference import DAMPERS
    dampers = DAMPERS if dampers is None else dampers
    if getattr(tr, "ground", False):
        print("modes: none: the scenario starts ON THE GROUND (standing on its gear), not in free flight")
        return
    machine = machine or load_arrow()
    columns = {"dampers none": patch_modes(machine, tr, ())}
    if tuple(dampers) not in ((), DAMPERS):
        columns[f"dampers {_dampers_label(dampers)}"] = patch_modes(machine, tr, dampers)
    columns["dampers all"] = patch_modes(machine, tr, DAMPERS)
    print("modes of the patch, linearized about the trim, the augmentation out and in:")
    print("  " + modes_side_by_side(columns).replace("\n", "\n  "))
    for note in limits_at_trim(machine, tr, DAMPERS):
        print(f"  note: at this trim {note}")
    print(f"modes of the engineering reference, dampers {_dampers_label(dampers)}, for comparison:")
    print("  " + modes_table(modes(ref.variant(dampers=dampers), tr)).replace("\n", "\n  "))


def _compare_equations(args, ref) -> int:
    from .flight.agreement import compare_equations, equations_table
    from .flight.scenario import parse_dampers
    dampers = parse_dampers(args.dampers or "all", "--dampers")

    def progress(k, n):
        sys.stderr.write(f"\r  equations: {k}/{n} trim points")
        sys.stderr.flush()
        if k == n:
            sys.stderr.write("\n")
    rows = compare_equations(dampers=dampers, ref=ref, progress=progress)
    print(f"sheet 1's equations (1958) against the full ones, the reference with dampers "
          f"{_dampers_label(dampers)}; the doublets' responses about each trim over 20 s:")
    print(equations_table(rows))
    return 0


def cmd_panel(args) -> int:
    from .flight.panel import load_recording, panel_at, panel_gif
    from .recording import free_name, may_write
    rec = load_recording(args.recording)
    if args.gif:
        gif = Path(args.gif)
        if not may_write(gif, args.force):
            return _fail(f"arrow-analog: {gif} exists; not overwritten (use --force, or another --gif)")
        path, n = panel_gif(rec, gif, fps=args.fps, title=args.title or Path(args.recording).stem)
        print(f"instrument panel, {n} frames at {args.fps:g} per second of flight: {path}")
        return 0
    out = Path(args.out) if args.out else free_name(Path("out") / f"{Path(args.recording).stem}-panel.png")
    if not may_write(out, args.force):
        return _fail(f"arrow-analog: {out} exists; not overwritten (use --force, or another --out)")
    path, t = panel_at(rec, out, args.at, title=args.title or Path(args.recording).stem)
    print(f"instrument panel at t = {t:g} s: {path}")
    return 0


def cmd_envelope(args) -> int:
    from .flight.envelope import envelope_table, level_envelope
    from .flight.reference import Reference
    from .plots import envelope_figure, save
    from .recording import free_name, may_write
    plot = output_path(args.plot or free_name(Path("out") / "envelope.png"), "--plot", PLOT_SUFFIXES)
    if not may_write(plot, args.force):              # asked before the survey, not after
        return _fail(f"arrow-analog: {plot} exists; not overwritten (use --force, or another --plot)")
    rows = level_envelope(Reference(thrust=args.thrust), progress=True)
    which = "" if args.thrust == "printed" else "; card 78's thrust sign corrected, sheet 3.8's T78"
    print(f"level-flight envelope of the engineering reference (cards cg29{which}):")
    print(envelope_table(rows))
    save(envelope_figure(rows), plot)
    print(f"envelope chart: {plot}")
    return 0


def cmd_scaling(args) -> int:
    from .flight.scaling import scaling_report, scaling_survey
    survey = scaling_survey(progress=True)
    print(scaling_report(survey, low=args.low))
    return 1 if any(s.overloaded for s in survey) else 0


TABLE_SUFFIXES = (".csv",)


def cmd_sweep(args) -> int:
    """Fly a sweep's cases: the table (CSV; Parquet beside it where pyarrow is), the chart, a summary."""
    from .flight.sweep import (Progress, columns, connect, default_plot, has_parquet, load_sweep, plot_lines,
                               run_sweep, write_csv, write_parquet)
    from .plots import save, sweep_figure
    from .recording import may_write
    if args.scheduler and args.jobs:
        raise Refused("--jobs: the cases go to the Dask cluster's workers with --scheduler; give one of the two")
    path = _patch_path(args.sweep)
    sweep = load_sweep(path)
    parquet = has_parquet()
    if args.out:
        out = output_path(args.out, "--out", TABLE_SUFFIXES)
    else:                                   # the first name free for the table, its Parquet twin and the chart
        out = _free_stem(Path("out"), path.stem, (".csv", ".parquet", ".png"))
    plot = output_path(args.plot, "--plot", PLOT_SUFFIXES) if args.plot else out.with_suffix(".png")
    targets = [out] + ([out.with_suffix(".parquet")] if parquet else []) + [plot]
    for target in targets:                  # asked before the cases are flown, not after
        if not may_write(target, args.force):
            return _fail(f"arrow-analog: {target} exists; not overwritten (use --force, or another --out/--plot)")
    client, where = None, f"{min(args.jobs or os.cpu_count() or 1, len(sweep.cases))} local process(es)"
    if args.scheduler:
        client = connect(args.scheduler)
        where = f"the Dask cluster at {args.scheduler}"
    n = len(sweep.cases)
    print(f"{path}: {sweep.title}: {n} case{'s' if n != 1 else ''} of {sweep.scenario.name} "
          f"({', '.join(sweep.keys)}) on {where}")
    show = args.progress or sys.stderr.isatty()
    try:
        rows, complete = run_sweep(sweep, jobs=args.jobs, scheduler=client, progress=Progress() if show else None)
    finally:
        if client is not None:
            client.close()
    cols = columns(sweep, rows)
    if not complete:
        if show:
            Progress().end()
        stem = f"{out.stem}.partial"        # one free name for the CSV and its Parquet twin alike
        first = out.with_name(stem + ".csv") if args.force else _free_stem(out.parent, stem, (".csv", ".parquet"))
        partial = [first, first.with_suffix(".parquet")]
        print(f"the sweep was interrupted: {len(rows)} of {n} cases flown")
        if rows:
            write_csv(rows, cols, partial[0])
            print(f"partial table: {partial[0]}")
            if parquet:
                write_parquet(rows, cols, partial[1])
                print(f"partial table: {partial[1]}")
        return _fail("arrow-analog: interrupted", EXIT_INTERRUPTED)
    spec = sweep.plot or default_plot(sweep, rows)
    _print_sweep(sweep, rows, spec)
    write_csv(rows, cols, out)
    print(f"table: {out}")
    if parquet:
        print(f"table: {write_parquet(rows, cols, out.with_suffix('.parquet'))}")
    else:
        print("  (no Parquet: pyarrow is not installed; pip install 'arrow_analog[cluster]')")
    if spec:
        lines = plot_lines(sweep, rows, spec["x"], spec["y"])
        if lines:
            save(sweep_figure(lines, spec["x"], spec["y"], title=sweep.title), plot)
            print(f"chart: {plot} ({spec['y']} against {spec['x']})")
        else:
            print(f"  (no chart: no case has {spec['y']!r})")
    return EXIT_OK


def _free_stem(folder: Path, stem: str, suffixes) -> Path:
    """``folder/stem`` + the first suffix, with ``-1``, ``-2``... after the stem until every suffix's file is new."""
    name, i = stem, 0
    while any((folder / f"{name}{s}").exists() for s in suffixes):
        i += 1
        name = f"{stem}-{i}"
    return folder / f"{name}{suffixes[0]}"


def _print_sweep(sweep, rows, spec):
    """A line a case: the keys swept, the status, the plotted column and the overloads."""
    y = spec["y"] if spec else None
    head = ["case", *sweep.keys] + ([y] if y else []) + ["overloads", "status"]
    cells = [[_sweep_cell(row.get(c)) for c in head] for row in rows]
    widths = [max(len(h), *(len(r[j]) for r in cells)) for j, h in enumerate(head)]
    print("  " + "  ".join(h.ljust(w) for h, w in zip(head, widths)))
    for r in cells:
        print("  " + "  ".join(c.ljust(w) for c, w in zip(r, widths)))


def _sweep_cell(v) -> str:
    if v is None:
        return "-"
    return f"{v:.5g}" if isinstance(v, float) else str(v)[:60]


def cmd_bench(args) -> int:
    from .bench import main as bench_main
    return bench_main(args)


def main(argv=None) -> int:
    p = _Parser(prog="arrow-analog",
                                description="The Avro Arrow flight simulator's analog computer, at its patch panel.")
    p.add_argument("--version", action="version", version=f"arrow-analog {__version__}")
    sub = p.add_subparsers(dest="cmd")

    r = sub.add_parser("run", help="run a patch: overload report, recording, strip chart")
    r.add_argument("patch", nargs="?", help=f"patch or scenario file, folder of sheets, or a shipped example's name (default: the shipped examples/{DEFAULT_PATCH.name})")
    r.add_argument("--t-end", type=_seconds, default=None, help="run length, s (default 10; a scenario's own)")
    r.add_argument("--dt", type=_step, default=None, help="step, s (default 0.001; a scenario's own)")
    r.add_argument("--method", default="rk4", help="rk4 (default), heun, midpoint or euler")
    r.add_argument("--every", type=_whole, default=None, help="record every n-th step (default 1; a scenario's own)")
    r.add_argument("--set", action="append", metavar="NAME=VALUE", help="set BLOCK.PARAM for this run")
    r.add_argument("--modes", help="integrator modes at times, e.g. 0:IC,1:OP,5:HOLD")
    r.add_argument("--nets", help="comma-separated nets to print and plot (default: integrator outputs)")
    r.add_argument("--out", help="write the recording (.csv or .npz; no suffix: .csv)")
    r.add_argument("--plot", help="write a strip chart (.png, .pdf or .svg; no suffix: .png)")
    r.add_argument("--halt-on-overload", action="store_true",
                   help=f"stop at the first overload (exit status {EXIT_HALTED} when it does)")
    r.add_argument("--dampers", help="a scenario's dampers: all, none, or some of {dampers}")
    r.add_argument("--force", action="store_true", help="overwrite --out/--plot files that exist")
    r.add_argument("--progress", action="store_true", help="always show progress")
    r.add_argument("--engine", choices=("auto", "generated", "interpreter", "oracle"), default=None,
                   help="auto (default: the patch's generated kernel once compiled, else the interpreter), "
                        "generated (compiled now if need be), interpreter, or oracle (plain Python); all give "
                        "the same recording")
    r.set_defaults(func=cmd_run)

    c = sub.add_parser("check", help="validate a patch; list every problem")
    c.add_argument("patch", help="patch file, folder of sheets, or a shipped patch's name (arrow)")
    c.add_argument("--static", action="store_true",
                   help="also the static check: every amplifier in IC mode against the reference, at trim")
    c.add_argument("--mach", type=_number, default=0.9, help="0 < M ≤ 2.5")
    c.add_argument("--alt", type=_number, default=30000.0, help="altitude, ft (0 to 80,000)")
    c.add_argument("--tol", type=_nonneg, default=0.1, help="volts (default 0.1)")
    c.add_argument("--dampers", default="all",
                   help="the static check's dampers: all (default), none, or some of {dampers}")
    c.add_argument("--at", action="append", metavar="STATE=VALUE",
                   help="move the state off the trim for the static check, e.g. p=5,q=2,r=3,beta=1 "
                        "(deg, deg/s, ft/s, ft), so that the rate paths (dampers among them) read non-zero")
    c.set_defaults(func=cmd_check)

    k = sub.add_parser("kinds", help="the element kinds: equations, ports, parameters")
    k.set_defaults(func=cmd_kinds)

    cd = sub.add_parser("cards", help="list the function cards; --plot DIR draws them")
    cd.add_argument("--card-set", default="cg29")
    cd.add_argument("--path", help="a card file of your own")
    cd.add_argument("--plot", metavar="DIR", help="write one PNG per card here")
    cd.set_defaults(func=cmd_cards)

    for name, what in (("trim", "trim for steady level flight at a Mach number and altitude"),
                       ("modes", "trim, linearize and print the modes")):
        tp = sub.add_parser(name, help=what)
        tp.add_argument("--mach", type=_number, default=None, help="0 < M ≤ 2.5 (default 0.9; on the ground 0 to 0.5, default 0)")
        tp.add_argument("--alt", type=_number, default=30000.0, help="altitude, ft (0 to 80,000)")
        tp.add_argument("--ground", action="store_true",
                        help="standing (or rolling at --mach, 0 to 0.5) on the runway at sea level, gear down")
        tp.add_argument("--dampers", default="all", help="all (default), none, or some of {dampers}")
        if name == "modes":
            tp.add_argument("--compare-equations", action="store_true",
                            help="sheet 1's equations against the full ones at the envelope points")
        tp.set_defaults(func=cmd_trim)

    pn = sub.add_parser("panel", help="the cockpit's instruments from a recording: a PNG at one time, or a GIF")
    pn.add_argument("recording", help="a recording with the display nets (.csv or .npz)")
    pn.add_argument("--at", type=float, help="the time to draw, s (default: the peak response)")
    pn.add_argument("--gif", help="write an animated GIF of the whole run instead")
    pn.add_argument("--fps", type=float, default=5.0, help="GIF frames per second of flight (default 5)")
    pn.add_argument("--out", help="the PNG (default: out/RECORDING-panel.png, never overwritten)")
    pn.add_argument("--title", help="a title (default: the recording's name)")
    pn.add_argument("--force", action="store_true")
    pn.set_defaults(func=cmd_panel)

    e = sub.add_parser("envelope", help="the level-flight envelope the cards allow: table and chart")
    e.add_argument("--plot", help="the chart (.png, .pdf or .svg; default: out/envelope.png, never overwritten)")
    e.add_argument("--thrust", choices=("printed", "corrected"), default="printed",
                   help="card 78's military M^2 sign: as printed (the default) or corrected (issue 9)")
    e.add_argument("--force", action="store_true")
    e.set_defaults(func=cmd_envelope)

    sc = sub.add_parser("scaling", help="each amplifier's peak |V| over the envelope runs; flags low and overloaded")
    sc.add_argument("--low", type=_nonneg, default=5.0, help="flag amplifiers whose peak stays under this, V")
    sc.set_defaults(func=cmd_scaling)

    sw = sub.add_parser("sweep", help="fly a scenario over a grid or a list of cases: trim, modes, peaks, "
                                      "overloads, as a table and a chart")
    sw.add_argument("sweep", help="a sweep file (see the README's 'Sweeps'), or a shipped one's name")
    sw.add_argument("--jobs", type=_whole, default=None, help="local processes (default: one a core; 1: this one)")
    sw.add_argument("--scheduler", metavar="ADDRESS", help="fly the cases on the Dask cluster there "
                                                          "(tcp://HOST:PORT; needs the cluster extra)")
    sw.add_argument("--out", help="the table (.csv; Parquet beside it where pyarrow is installed; "
                                  "default: out/SWEEP.csv, never overwritten)")
    sw.add_argument("--plot", help="the chart (.png, .pdf or .svg; default: beside the table)")
    sw.add_argument("--force", action="store_true", help="overwrite the table and chart if they exist")
    sw.add_argument("--progress", action="store_true", help="always show progress (default: on a terminal)")
    sw.set_defaults(func=cmd_sweep)

    b = sub.add_parser("bench", help="steps per second of the kernel and the oracle; start-up time")
    b.add_argument("--seconds", type=_step, default=60.0, help="simulated seconds for the kernel timing")
    b.add_argument("--repeat", type=_whole, default=5)
    b.add_argument("--flights", type=_whole, default=None,
                   help="Arrow flights of --seconds each in the batch line (default 40; the issue's figure is "
                        "1000 of 60 s)")
    b.set_defaults(func=cmd_bench)

    try:
        args = p.parse_args(argv)
    except _Usage as e:
        return _fail(str(e), EXIT_BAD)
    except SystemExit as e:                  # --help, --version: printed, and done
        return e.code if isinstance(e.code, int) else EXIT_OK
    if args.cmd == "run":
        args.t_end_given = args.t_end is not None
        if args.t_end is None:
            args.t_end = DEFAULT_T_END
        args.dt_given = args.dt is not None
        if args.dt is None:
            args.dt = DEFAULT_DT
    if args.cmd is None:
        p.print_help()
        return EXIT_NO_COMMAND
    try:
        code = args.func(args)
        sys.stdout.flush()                   # a closed pipe shows here, not at exit
        return code
    except PatchError as e:
        return _fail(f"{len(e.problems)} problem(s):\n{e}")
    except AnalogError as e:             # every error about what the command was given: one line
        problems = getattr(e, "problems", None)     # a scenario's or a sweep's: one line, or the list
        if problems and len(problems) > 1:
            return _fail(f"{len(problems)} problems:\n{e}")
        return _fail(f"arrow-analog: {e}")
    except OSError as e:
        if isinstance(e, BrokenPipeError):
            return _closed_output()
        return _fail(f"arrow-analog: {e.filename or ''}{': ' if e.filename else ''}{e.strerror or e}")
    except KeyboardInterrupt:
        return _fail("interrupted", EXIT_INTERRUPTED)


def _closed_output() -> int:
    """The reader of our output went away (``arrow-analog trim | head``): leave quietly."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    return 128 + 13                      # as a shell reports a command ended by SIGPIPE


def command():
    """The ``arrow-analog`` command (its entry point, and ``python -m arrow_analog``): :func:`main`, then
    out of the process without the interpreter's tear-down of every module, which a run's numba,
    LLVM and matplotlib make long (0.13 s of the default job's 2.3 s here, a twentieth).

    Nothing is left undone by it: by the time :func:`main` returns, every file the command wrote is
    closed and its drawing worker ended; the exit handlers run as at any exit (:mod:`atexit`: a
    cluster closed, temporary files removed), and stdout and stderr are flushed.  Where another
    Python thread still runs, a profiler or a debugger watches (it reports as the process ends), or the
    exit handlers cannot be run first, the process leaves as usual.
    """
    import atexit
    import threading

    status = main()
    run_exit_handlers = getattr(atexit, "_run_exitfuncs", None)
    watched = sys.getprofile() is not None or sys.gettrace() is not None   # a profiler, a debugger, coverage
    if run_exit_handlers is None or threading.active_count() > 1 or watched:
        sys.exit(status)
    run_exit_handlers()
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        status = _closed_output()
    try:
        sys.stderr.flush()
    except OSError:
        pass
    os._exit(status if isinstance(status, int) else EXIT_OK)


if __name__ == "__main__":
    command()
