"""The ``arrow-analog`` command: run, check, kinds, cards, trim, modes, envelope, scaling, bench.

Every error about what it was given is an :class:`~arrow_analog.errors.AnalogError`,
printed as one line (or a ``file:line: element: message`` list), never a traceback.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import __version__
from .resources import data_path, shipped

DEFAULT_PATCH = data_path("examples", "arrow_elevator_doublet.yaml")
DEFAULT_T_END = 10.0
DEFAULT_DT = 1e-3


def _parse_set(items):
    out = {}
    for item in items or ():
        name, eq, value = item.partition("=")
        if not eq:
            raise SystemExit(f"arrow-analog: --set {item!r}: write NAME=VALUE, e.g. P1.k=0.25")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise SystemExit(f"arrow-analog: --set {item!r}: {value!r} is not a number") from None
    return out


def _parse_modes(text):
    if not text:
        return None
    modes = []
    for part in text.split(","):
        t, _, m = part.partition(":")
        try:
            modes.append((float(t), m.strip().upper()))
        except ValueError:
            raise SystemExit(f"arrow-analog: --modes {text!r}: write T:MODE,..., e.g. 0:IC,1:OP") from None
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
    from .machine import LoopError, load
    from .netlist import PatchError
    from .recording import free_name
    from .scenario import is_scenario

    default_job = args.patch is None
    patch = _patch_path(args.patch) if args.patch else DEFAULT_PATCH
    if is_scenario(patch):
        return _fly(args, patch, default_job)
    try:
        m = load(patch)
    except PatchError as e:
        return _fail(f"{patch}: the patch has {len(e.problems)} problem(s):\n{e}")
    settings = _parse_set(args.set)
    nets = [n.strip() for n in args.nets.split(",")] if args.nets else None
    for n in nets or ():
        if n not in m.program.net_index:
            return _fail(f"arrow-analog: --nets: no net {n!r} in {patch}")
    try:
        rec = m.run(args.t_end, dt=args.dt, method=args.method, every=args.every, set=settings,
                    modes=_parse_modes(args.modes), halt_on_overload=args.halt_on_overload,
                    progress=True if args.progress else None)
    except (KeyError, ValueError) as e:
        return _fail(f"arrow-analog: {e.args[0] if e.args else e}")
    except LoopError as e:
        return _fail(f"arrow-analog: {e}")
    title = m.patch.title or patch.stem
    print(f"{patch}: {title}")
    print(f"  {len(m.patch.blocks)} blocks, {len(m.integrators())} integrators; "
          f"{rec.method} at dt = {args.dt:g} s to t = {rec.t[-1]:g} s ({rec.status})")
    show = nets or [m.patch.blocks[i].outs["out"] for i in m.integrators()] or \
        [n for n in m.nets if n not in ("+ref", "-ref", "gnd")]
    _print_table(rec, show)
    print(rec.overload_report())
    out, plot = args.out, args.plot
    if default_job:
        out = out or free_name(Path("out") / f"{patch.stem}.csv")
        plot = plot or free_name(Path("out") / f"{patch.stem}.png")
    return _write(args, rec, out, plot, show, title, m)


def _fly(args, path, default_job) -> int:
    """Run a scenario: trim, modes, the flight, peaks, overloads, recording and strip chart."""
    from .flight.reference import Reference
    from .flight.trim import NoTrim
    from .machine import LoopError
    from .netlist import PatchError
    from .recording import free_name
    from .scenario import ScenarioError, fly, load_scenario

    if args.modes:
        return _fail("arrow-analog: --modes does not apply to a scenario, which starts in OP from its trim")
    try:
        sc = load_scenario(path)
        if args.t_end_given:
            sc.t_end = args.t_end
        if args.dt_given:
            sc.dt = args.dt
        if args.every != 1:
            sc.every = args.every
        if args.nets:
            sc.record = [n.strip() for n in args.nets.split(",")]
        ref = Reference()
        flight = fly(sc, ref, progress=True if args.progress else None, method=args.method,
                     set=_parse_set(args.set), halt_on_overload=args.halt_on_overload)
    except (ScenarioError, NoTrim, LoopError) as e:
        return _fail(f"arrow-analog: {e}")
    except (KeyError, ValueError) as e:
        return _fail(f"arrow-analog: {e.args[0] if e.args else e}")
    except PatchError as e:
        return _fail(f"{sc.patch}: the patch has {len(e.problems)} problem(s):\n{e}")
    m, rec, tr = flight.machine, flight.recording, flight.trim
    print(f"{path}: {sc.name}")
    print(tr.report())
    print("  machine settings: " + ", ".join(f"{k} = {v:.4f} V" for k, v in flight.settings.items()))
    _print_modes(ref, tr, m)
    print(f"flight: {len(m.patch.blocks)} blocks, {rec.method} at dt = {sc.dt:g} s for {sc.t_end:g} s ({rec.status})")
    _print_table(rec, list(rec.nets))
    print(rec.overload_report())
    out, plot = args.out, args.plot
    if default_job:
        out = out or free_name(Path("out") / f"{path.stem}.csv")
        plot = plot or free_name(Path("out") / f"{path.stem}.png")
    return _write(args, rec, out, plot, list(rec.nets), sc.name, m)


def _write(args, rec, out, plot, nets, title, m) -> int:
    from .recording import may_write
    if out:
        out = Path(out)
        if not may_write(out, args.force):
            return _fail(f"arrow-analog: {out} exists; not overwritten (use --force, or another --out)")
        out.parent.mkdir(parents=True, exist_ok=True)
        rec.save(out, overwrite=True)
        print(f"recording: {out}")
    if plot:
        from .plots import strip_chart
        plot = Path(plot)
        if not may_write(plot, args.force):
            return _fail(f"arrow-analog: {plot} exists; not overwritten (use --force, or another --plot)")
        driven = {m.patch.blocks[o.element].outs.get("out") for o in rec.overloads}
        strip_chart(rec, nets[:8], plot, title=title, overloaded=driven)
        print(f"strip chart: {plot}")
    return 0


def _print_table(rec, nets):
    print(f"  {'net':<12}{'quantity':<26}{'final V':>10}{'final':>13}  {'unit':<8}{'peak |V|':>9}")
    peaks = rec.peaks()
    for n in nets:
        q, u, _s = rec.nets[n]
        v = rec.volts(n)[-1]
        print(f"  {n:<12}{q[:25]:<26}{v:>10.4f}{rec.eng(n)[-1]:>13.6g}  {u:<8}{peaks[n]:>9.3f}")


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
    from .flight.arrow import check_report, static_check
    from .flight.reference import Reference
    from .flight.trim import NoTrim, trim
    from .machine import Machine
    ref = Reference()
    try:
        tr = trim(args.mach, args.alt, ref)
    except NoTrim as e:
        return _fail(str(e))
    print(f"at the {tr.report()}")
    readings = static_check(Machine(prog), tr.state, tr.controls, ref)
    print(check_report(readings, args.tol))
    return 1 if any(abs(r.error) > args.tol for r in readings) else 0


def cmd_kinds(args) -> int:
    from .elements import describe_kinds
    print(describe_kinds())
    return 0


def cmd_cards(args) -> int:
    from .cards import CardError, card_summary, load_cards
    from .plots import draw_cards
    try:
        cards = load_cards(args.card_set, path=args.path)
    except CardError as e:
        return _fail(f"arrow-analog: {e}")
    print(card_summary(cards))
    if args.plot:
        files = draw_cards(cards, args.plot)
        print(f"{len(files)} card plots in {args.plot}")
    return 0


def cmd_trim(args) -> int:
    from .flight.reference import Reference
    from .flight.trim import NoTrim, trim
    ref = Reference()
    try:
        tr = trim(args.mach, args.alt, ref)
    except NoTrim as e:
        return _fail(str(e))
    print(tr.report())
    if args.cmd == "trim":
        from .flight.arrow import load_arrow, settings
        st = settings(load_arrow(), tr.state, tr.controls)
        print("machine settings (IC and input offsets, volts):")
        for k, v in st.items():
            print(f"  {k:<12} {v:>10.4f}")
        return 0
    _print_modes(ref, tr)
    return 0


def _print_modes(ref, tr, machine=None):
    from .flight.arrow import load_arrow, patch_modes
    from .flight.modes import modes, modes_table
    print("modes of the patch, linearized about the trim:")
    print("  " + modes_table(patch_modes(machine or load_arrow(), tr)).replace("\n", "\n  "))
    print("modes of the engineering reference, for comparison:")
    print("  " + modes_table(modes(ref, tr)).replace("\n", "\n  "))


def cmd_envelope(args) -> int:
    from .flight.envelope import draw_envelope, envelope_table, level_envelope
    from .recording import free_name, may_write
    rows = level_envelope(progress=True)
    print("level-flight envelope of the engineering reference (cards cg29):")
    print(envelope_table(rows))
    plot = Path(args.plot) if args.plot else free_name(Path("out") / "envelope.png")
    if not may_write(plot, args.force):
        return _fail(f"arrow-analog: {plot} exists; not overwritten (use --force, or another --plot)")
    plot.parent.mkdir(parents=True, exist_ok=True)
    draw_envelope(rows, plot)
    print(f"envelope chart: {plot}")
    return 0


def cmd_scaling(args) -> int:
    from .flight.arrow import scaling_survey, scaling_report
    survey = scaling_survey(progress=True)
    print(scaling_report(survey, low=args.low))
    return 1 if any(s.overloaded for s in survey) else 0


def cmd_bench(args) -> int:
    from .bench import main as bench_main
    return bench_main(args)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="arrow-analog",
                                description="The Avro Arrow flight simulator's analog computer, at its patch panel.")
    p.add_argument("--version", action="version", version=f"arrow-analog {__version__}")
    sub = p.add_subparsers(dest="cmd")

    r = sub.add_parser("run", help="run a patch: overload report, recording, strip chart")
    r.add_argument("patch", nargs="?", help=f"patch or scenario file, folder of sheets, or a shipped example's name (default: the shipped examples/{DEFAULT_PATCH.name})")
    r.add_argument("--t-end", type=float, default=None, help="run length, s (default 10; a scenario's own)")
    r.add_argument("--dt", type=float, default=None, help="step, s (default 0.001; a scenario's own)")
    r.add_argument("--method", default="rk4", help="rk4 (default), heun, midpoint or euler")
    r.add_argument("--every", type=int, default=1, help="record every n-th step")
    r.add_argument("--set", action="append", metavar="NAME=VALUE", help="set BLOCK.PARAM for this run")
    r.add_argument("--modes", help="integrator modes at times, e.g. 0:IC,1:OP,5:HOLD")
    r.add_argument("--nets", help="comma-separated nets to print and plot (default: integrator outputs)")
    r.add_argument("--out", help="write the recording (.csv or .npz)")
    r.add_argument("--plot", help="write a strip chart (.png)")
    r.add_argument("--halt-on-overload", action="store_true", help="stop at the first overload")
    r.add_argument("--force", action="store_true", help="overwrite --out/--plot files that exist")
    r.add_argument("--progress", action="store_true", help="always show progress")
    r.set_defaults(func=cmd_run)

    c = sub.add_parser("check", help="validate a patch; list every problem")
    c.add_argument("patch", help="patch file, folder of sheets, or a shipped patch's name (arrow)")
    c.add_argument("--static", action="store_true",
                   help="also the static check: every amplifier in IC mode against the reference, at trim")
    c.add_argument("--mach", type=float, default=0.9)
    c.add_argument("--alt", type=float, default=30000.0, help="altitude, ft")
    c.add_argument("--tol", type=float, default=0.1, help="volts (default 0.1)")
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
        tp.add_argument("--mach", type=float, default=0.9)
        tp.add_argument("--alt", type=float, default=30000.0, help="altitude, ft")
        tp.set_defaults(func=cmd_trim)

    e = sub.add_parser("envelope", help="the level-flight envelope the cards allow: table and chart")
    e.add_argument("--plot", help="the chart's PNG (default: out/envelope.png, never overwritten)")
    e.add_argument("--force", action="store_true")
    e.set_defaults(func=cmd_envelope)

    sc = sub.add_parser("scaling", help="each amplifier's peak |V| over the envelope runs; flags low and overloaded")
    sc.add_argument("--low", type=float, default=5.0, help="flag amplifiers whose peak stays under this, V")
    sc.set_defaults(func=cmd_scaling)

    b = sub.add_parser("bench", help="steps per second of the kernel and the oracle; start-up time")
    b.add_argument("--seconds", type=float, default=60.0, help="simulated seconds for the kernel timing")
    b.add_argument("--repeat", type=int, default=5)
    b.set_defaults(func=cmd_bench)

    args = p.parse_args(argv)
    if args.cmd == "run":
        args.t_end_given = args.t_end is not None
        if args.t_end is None:
            args.t_end = DEFAULT_T_END
        args.dt_given = args.dt is not None
        if args.dt is None:
            args.dt = DEFAULT_DT
    if args.cmd is None:
        p.print_help()
        return 2
    try:
        return args.func(args)
    except KeyboardInterrupt:
        return _fail("interrupted", 130)


if __name__ == "__main__":
    sys.exit(main())
