"""The machine: a compiled patch you run.

``load(path) -> Machine`` reads and compiles a patch; ``Machine.run`` steps it
and returns a :class:`~arrow_analog.recording.Recording`.  This module owns
the bookkeeping (parameters, modes, chunking, progress, overload latch,
errors in the patch's own names); :mod:`arrow_analog.kernel` does the work.

>>> m = load_string('''
... nets: {x: {quantity: x, unit: m, scale: 50}}
... blocks:
...   - {name: I1, kind: integrator, in: {x: 1.0}, out: x, ic: 50}
... ''')
>>> rec = m.run(1.0, dt=1e-3)
>>> round(float(rec.eng("x")[-1]), 9)      # x' = -x, x(0) = 1 m: e^-1
0.367879441
"""
from __future__ import annotations

import math
import os
import signal
import sys
import threading
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import elements as E
from . import oracle
from .methods import method as _method
from .cards import CardError
from .errors import LoopError, NonFiniteError, PatchError, Problem, SettingError
from .netlist import Patch, load_patch, loads
# the kernel's status codes, from its plain-Python reading: the compiled kernel (numba, 1-2 s to load) is
# imported where a run needs it (_compiled), so that a run the oracle makes never loads numba
from .oracle import HALTED, LOOP_DIVERGED, LOOP_SINGULAR, NONFINITE, OK
from .program import Program, compile_patch
from .recording import NetInfo, Overload, Recording, Tape

#: steps per kernel call: a long run is made in chunks (bit-identical to one call), with progress between
CHUNK_STEPS = {"generated": 20000, "interpreter": 20000, "oracle": 500, "lanes": 20000}
#: a recording larger than this streams to a temporary file as it is made, instead of into memory
STREAM_BYTES = 512 * 2**20
#: what ``engine=`` takes: "auto" (the default) is the oracle for a small run in a process that has not loaded
#: numba (:func:`arrow_analog.oracle.sooner`), else the generated kernel where it is compiled (or in the cache),
#: else the interpreter; "generated" the patch's generated kernel (:mod:`arrow_analog.codegen`, compiled now if
#: need be); "interpreter" the compiled records interpreter (:mod:`arrow_analog.kernel`; "numba" is its old name);
#: "oracle" the interpreter's source run as plain Python (:mod:`arrow_analog.oracle`)
ENGINES = ("auto", "generated", "interpreter", "oracle", "numba")
#: the engine when a run names none (the command's --engine sets it); if None: $ARROW_ANALOG_ENGINE, else "auto"
DEFAULT_ENGINE = None


def engine_named(engine: str | None) -> str:
    """The engine a run asks for: ``engine``, else :data:`DEFAULT_ENGINE`, else $ARROW_ANALOG_ENGINE, else "auto"."""
    return engine or DEFAULT_ENGINE or os.environ.get("ARROW_ANALOG_ENGINE") or "auto"


class Machine:
    """A patch compiled and ready to run.

    Parameters set with :meth:`set` stay set for later runs; ``run(set=...)``
    changes them for one run only.  Every run starts from the integrators' ICs
    unless ``x0`` is given.
    """

    def __init__(self, program: Program):
        self.program = program
        self.par = program.arrays.par.copy()
        self._kernel = None          # the generated kernel (codegen.Kernel), or why there is none (a string)
        self._settled_dem = None     # the demands of the last settle (at_limits)

    def generated_kernel(self):
        """This patch's generated kernel (:class:`arrow_analog.codegen.Kernel`), or why it has none (a string)."""
        if self._kernel is None:
            from . import codegen
            try:
                self._kernel = codegen.kernel_for(self.program)
            except codegen.CannotGenerate as e:
                self._kernel = str(e)
            except Exception as e:           # a generator's fault is never the run's: the interpreter runs it
                self._kernel = f"the generator failed: {type(e).__name__}: {e}"
        return self._kernel

    def _step_function(self, engine, work=None):
        """(the step function, the engine that runs) for ``engine`` (see :data:`ENGINES`).

        ``work`` is the run's size (:func:`arrow_analog.oracle.work`), if known: "auto" gives a small run
        to the oracle while this process has not loaded the compiled kernel and the oracle's budget in it
        is not spent (:func:`arrow_analog.oracle.take`).
        """
        engine = engine_named(engine)
        if engine not in ENGINES:
            raise SettingError(f"engine is one of {', '.join(ENGINES)}, not {engine!r}")
        if engine == "auto" and work is not None and not _compiled_loaded() and oracle.take(work):
            return oracle.run, "oracle"
        if engine in ("auto", "generated"):
            from . import codegen
            return codegen.choose(self.generated_kernel(), engine)
        if engine == "oracle":
            return oracle.run, "oracle"
        return _compiled().run, "interpreter"

    # ------------------------------------------------------------------ names
    @property
    def patch(self) -> Patch:
        return self.program.patch

    @property
    def nets(self) -> list:
        return self.program.net_names

    def net(self, name: str):
        try:
            return self.patch.nets[name]
        except KeyError:
            raise SettingError(f"no net {name!r} in the patch") from None

    def integrators(self) -> list:
        return [n for n, b in self.patch.blocks.items() if b.kind.opcode == E.INTEGRATOR]

    def amplifiers(self) -> list:
        return [n for n in self.program.block_names if self.patch.blocks[n].kind.amplifier]

    # ------------------------------------------------------------------ parameters
    def set(self, name: str, value: float, par=None) -> None:
        """Set ``BLOCK.PARAM`` (or ``BLOCK`` for a pot's k, an integrator's ic)."""
        block, _, param = name.partition(".")
        if not param:
            b = self.patch.blocks.get(block)
            param = {"pot": "k", "integrator": "ic"}.get(b.kind.name if b else "", "")
            if not param:
                raise SettingError(f"{name}: say which parameter, as BLOCK.PARAM")
        self.program.set_param(self.par if par is None else par, block, param, float(value))

    def get(self, name: str) -> float:
        block, _, param = name.partition(".")
        return float(self.par[self.program.param_slot(block, param)])

    # ------------------------------------------------------------------ running
    def run(self, t_end: float, dt: float = 1e-3, method: str = "rk4", every: int = 1,
            record=None, set: dict | None = None, modes=None, halt_on_overload: bool = False,
            x0=None, progress=None, engine: str | None = None, inputs: dict | None = None,
            events=None) -> Recording:
        """Run from t = 0 to ``t_end`` with a fixed step ``dt``.

        ``record``: nets to keep (default all); ``every``: keep every n-th step;
        ``set``: ``{"BLOCK.PARAM": value}`` for this run; ``modes``: a list of
        ``(t, "IC"|"OP"|"HOLD")`` or ``(t, mode, [integrators])`` switches
        (all integrators start in OP, at their ICs); ``halt_on_overload``:
        stop at the first overload; ``x0``: the initial state vector;
        ``inputs``: ``{INPUT_BLOCK: signal}`` (or ``{INPUT_BLOCK: {"signal":
        signal, "units": "volts"|"eng"}}``), other signals on input blocks for
        this run (the patch and both kernels unchanged: the tables are the
        run's); ``progress``: print progress to stderr (default: for runs over
        ~3 s); ``engine``: "auto" (the default, or ``$ARROW_ANALOG_ENGINE``):
        the oracle if the run is small and this process has not loaded the
        compiled kernel (it is done before numba would have loaded:
        :func:`arrow_analog.oracle.sooner`), else the patch's generated
        kernel if it is compiled, else the records interpreter; "generated"
        (compiled now if it is not in the cache), "interpreter" ("numba" is its old name) or "oracle" (the interpreter as
        plain Python).  All give the same recording and overloads, bit for
        bit; ``Recording.engine`` says which ran.  ``events``: an object that
        changes the run's parameters or input tables as it goes
        (:class:`arrow_analog.flight.events.EventRunner`), see
        :func:`_run_with_events`.
        """
        auto = engine_named(engine) == "auto"
        step_fn, engine = self._step_function(engine, self._work(t_end, dt, method))
        plan = self._plan(t_end, dt, method, every, record, set, modes, x0, inputs, engine, events)
        started = time.perf_counter()
        with _CtrlC() as ctrl_c:
            status, n_at = self._drive(plan, step_fn, halt_on_overload, progress, ctrl_c, events)
        if auto and engine == "interpreter":        # the generated kernel compiles in the background, once worth it
            from . import codegen
            codegen.note_interpreter_time(self.generated_kernel(), time.perf_counter() - started)
        result = self._finish(plan, status, n_at, ctrl_c.pressed)
        if isinstance(result, BaseException):
            raise result
        return result

    def run_batch(self, variants, t_end: float, dt: float = 1e-3, method: str = "rk4", every: int = 1,
                  record=None, modes=None, halt_on_overload: bool = False, engine: str | None = None,
                  threads: int | None = None, reduce=None, lanes: int | None = None) -> list:
        """Run N variants of this patch at once: one result per variant, in order.

        Each variant is a mapping of what :meth:`run` takes per run:
        ``set`` (``{"BLOCK.PARAM": value}``), ``x0``, ``inputs`` and
        ``modes``, and ``cards``: another card set for the patch's cards
        (a set's name, or ``{number: Card}`` as :func:`~arrow_analog.cards.load_cards`
        gives), for which the patch is compiled once (a card set is patch
        content: its program, and its generated kernel, are its own; the
        machine's settings go with it); the rest (``t_end``, ``dt``, ``method``, ``every``,
        ``record``, ``halt_on_overload``, ``engine``) is the batch's.

        How they run (``engine``):

        * ``"lanes"``: the variants of one card set are *lanes* of one call
          of the lanes interpreter (:mod:`arrow_analog.lanes`), ``lanes`` of
          them at a time (default :data:`LANES`), each record's arithmetic
          done for every lane in a row: the cost of interpreting the patch
          program is paid once for all of them.  The calls run on
          ``threads`` threads (default: one per core), each a group of lanes.
        * ``"auto"`` (the default): lanes where they are the faster, else each
          variant its own run, as ``run``'s ``auto`` makes it: over the
          generated kernel, where the card set's groups of lanes are at least
          :data:`LANES_OVER_GENERATED` wide (a batch of 32 or more on two
          threads); over the interpreter, for a card set with at least
          :data:`LANES_FROM` variants (:func:`batch_engine`).
        * ``"generated"``, ``"interpreter"``, ``"oracle"``: each variant is
          its own run of that engine, as :meth:`run` makes it, on the threads.

        Whichever runs, a variant's recording and overloads are the single
        run's, bit for bit (``Recording.engine`` says which ran).

        Memory: a variant's recording holds ``record`` (default: every net)
        every ``every`` steps.  ``reduce`` (a function of a
        :class:`Recording`, or ``"peaks"``: ``{net: max |volts|}``) is applied
        to each variant's recording as soon as it is made, in its thread, and
        its result is kept instead, so that only the recordings of the lanes
        in hand are ever held at once.

        A variant whose run fails (:class:`LoopError`, :class:`NonFiniteError`)
        has that error in its place, so that one bad variant does not lose
        the others (in lanes, it stops alone); Ctrl-C stops the batch once the lanes in hand are done; a variant that cannot be run at all (an unknown key,
        parameter or net, a bad signal) raises :class:`SettingError` (or
        :class:`PatchError`) naming the variant, before anything runs.
        """
        import concurrent.futures
        variants = list(variants)
        if reduce == "peaks":
            reduce = _peaks
        elif reduce is not None and not callable(reduce):
            raise SettingError(f"reduce is a function of a Recording or 'peaks', not {reduce!r}")
        asked = engine_named(engine)
        if asked not in ENGINES and asked != "lanes":
            raise SettingError(f"engine is one of {', '.join(ENGINES + ('lanes',))}, not {asked!r}")
        if lanes is None:
            lanes = LANES
        if isinstance(lanes, bool) or int(lanes) != lanes or lanes < 1:
            raise SettingError(f"lanes must be a whole number >= 1, not {lanes}")
        lanes = int(lanes)
        if threads is None:
            threads = os.cpu_count() or 1
        if isinstance(threads, bool) or int(threads) != threads or threads < 1:
            raise SettingError(f"threads must be a whole number >= 1, not {threads}")
        threads = int(threads)
        counts = {}                          # how many variants each card set has (lanes need enough of them)
        for i, var in enumerate(variants):
            if not isinstance(var, dict):
                raise SettingError(f"variant {i}: a mapping of {', '.join(VARIANT_KEYS)}, not {var!r}")
            unknown = [k for k in var if k not in VARIANT_KEYS]
            if unknown:
                raise SettingError(f"variant {i}: {unknown[0]!r} is not one of {', '.join(VARIANT_KEYS)}")
            counts[_card_key(var.get("cards"))] = counts.get(_card_key(var.get("cards")), 0) + 1
        exact = True                         # a lane is its single run to the bit (lanes.exact)
        if asked in ("auto", "lanes"):
            from . import lanes as lanes_module
            exact = lanes_module.exact()
            if asked == "lanes" and not exact:
                warnings.warn("numba vectorises sin and cos with Intel's SVML here: a lane's resolvers and sine "
                              "inputs may differ in the last bit from its single run", RuntimeWarning, stacklevel=2)
        machines = {}                        # card set -> (its machine, step function, engine)

        def machine_for(cards):
            key = _card_key(cards)
            if key not in machines:
                m = self if cards is None else self._with_cards(cards)
                step_fn, ran = m._step_function("interpreter" if asked == "lanes" else asked)
                if batch_engine(asked, ran, counts[key], exact, lanes, threads) == "lanes":
                    step_fn, ran = None, "lanes"
                machines[key] = (m, step_fn, ran)
            return machines[key]
        plans = []
        for i, var in enumerate(variants):
            try:
                m, step_fn, ran = machine_for(var.get("cards"))
                plans.append((m, step_fn, m._plan(t_end, dt, method, every, record, var.get("set"),
                                                  var.get("modes", modes), var.get("x0"), var.get("inputs"), ran)))
            except (SettingError, PatchError, CardError) as e:
                e.args = (f"variant {i}: {e.args[0]}",) + e.args[1:] if e.args else e.args
                raise

        def call(ks):
            """The variants ``ks`` (indices into ``plans``): one run of their engine, or lanes of one call."""
            m, step_fn, plan = plans[ks[0]]
            if step_fn is None:
                out = m._drive_lanes([plans[k][2] for k in ks], halt_on_overload)
            else:
                out = [m._finish(plan, *m._drive(plan, step_fn, halt_on_overload, False, None), False)]
            return [reduce(r) if reduce is not None and not isinstance(r, BaseException) else r for r in out]

        work = [[k] for k, (_, step_fn, _) in enumerate(plans) if step_fn is not None]
        by_set = {}                          # the lanes' variants, by card set (its machine)
        for k, (m, step_fn, _) in enumerate(plans):
            if step_fn is None:
                by_set.setdefault(id(m), []).append(k)
        for ks in by_set.values():           # groups of lanes, as even as the threads allow
            size = lane_groups(len(ks), lanes, threads)
            work.extend(ks[i:i + size] for i in range(0, len(ks), size))
        if threads == 1 or len(work) <= 1:
            outs = [call(ks) for ks in work]
        else:
            with concurrent.futures.ThreadPoolExecutor(max_workers=threads) as pool:
                outs = list(pool.map(call, work))    # a fault (Ctrl-C) cancels the calls not started
        results = [None] * len(plans)
        for ks, out in zip(work, outs):
            for k, r in zip(ks, out):
                results[k] = r
        return results

    def _drive_lanes(self, plans, halt) -> list:
        """Step planned runs of this machine's program together as lanes (:mod:`arrow_analog.lanes`), chunk by
        chunk onto their tapes; each one's result (a :class:`Recording` or the error it ended in), in order."""
        from . import lanes
        runs = [p.r for p in plans]
        lr = lanes.pack(runs, self.program.arrays.tab_x.shape[0])
        n_steps, dt, chunk = plans[0].n_steps, plans[0].dt, plans[0].chunk
        n0 = 0
        while True:
            n1 = min(n0 + chunk, n_steps)
            final = n1 == n_steps
            live = lanes.run(lr, n0, n1, final, 0.0, dt, halt)
            lanes.take(lr, runs)
            for p in plans:
                p.tape.take(p.r.recorder)
            if final or live == 0:
                break
            n0 = n1
        return [self._finish(p, status, n_at if status != OK else n_steps, False)
                for p, (status, n_at) in zip(plans, lanes.unpack(lr, runs))]

    def _with_cards(self, cards) -> "Machine":
        """This patch compiled with another card set (a name, or ``{number: Card}``), with this machine's settings."""
        from .cards import load_cards
        card_set = load_cards(cards) if isinstance(cards, str) else cards
        if not isinstance(card_set, dict):
            raise SettingError(f"cards: a card set's name or {{number: Card}}, not {cards!r}")
        other = Machine(compile_patch(self.patch, card_set, self.program.context._overlay or None))
        other.par = self.par.copy()          # the same blocks, slots and settings; a card's values are not in par
        return other

    def _work(self, t_end, dt, method):
        """The size of a run (:func:`arrow_analog.oracle.work`), or None if its arguments are wrong (for :meth:`_plan`
        to say how)."""
        try:
            return oracle.work(int(round(t_end / dt)), _method(method).stages, len(self.program.block_names))
        except (SettingError, TypeError, ValueError, OverflowError, ZeroDivisionError):
            return None

    def _plan(self, t_end, dt, method, every, record, set, modes, x0, inputs, engine, events=None) -> "_Plan":
        """A run checked and prepared for the kernel (:func:`arrow_analog.kernel.prepare`), nothing run yet."""
        if not (dt > 0 and math.isfinite(dt)):
            raise SettingError(f"dt must be positive, not {dt}")
        if not (t_end >= 0 and math.isfinite(t_end)):
            raise SettingError(f"t_end must be >= 0, not {t_end}")
        if isinstance(every, bool) or int(every) != every or every < 1:
            raise SettingError(f"every must be a whole number >= 1, not {every}")
        every = int(every)
        tab = _method(method)
        prog = self.program
        par = self.par.copy()
        for k, val in (set or {}).items():
            self.set(k, val, par)
        a = prog.arrays._replace(par=par)
        if inputs:
            a = prog.with_inputs(a, inputs)
        if events is not None:          # the run's own input tables: events may move them
            a = a._replace(tab_x=a.tab_x.copy(), tab_y=a.tab_y.copy())
        n_steps = int(round(t_end / dt))
        if abs(n_steps * dt - t_end) > 1e-9 * max(1.0, t_end):
            raise SettingError(f"t_end {t_end} is not a whole number of steps of {dt}")
        names = list(prog.net_names) if record is None else list(record)
        for i, n in enumerate(names):
            if n not in prog.net_index:
                raise SettingError(f"cannot record {n!r}: no such net")
            if n in names[:i]:
                raise SettingError(f"cannot record {n!r} twice")
        x = prog.initial_state(par) if x0 is None else np.array(x0, dtype=float)
        if x.shape != (max(prog.n_states, 0),):
            raise SettingError(f"x0 has {x.shape} states, the patch has {prog.n_states}")
        max_rows = n_steps // every + 1
        chunk = max(1, min(n_steps, CHUNK_STEPS[engine]))
        kernel = oracle if engine == "oracle" else _compiled()    # each engine runs on its own module's tuples
        r = kernel.prepare(a, tab, len(prog.net_names), x.copy(), prog.initial_state(par),
                           np.zeros(max(prog.n_states, 0), dtype=np.int64), events=self._events(modes, dt),
                           record=[prog.net_index[n] for n in names], n_rows=min(max_rows, chunk // every + 2),
                           every=every, builtin=self._builtin())
        return _Plan(r, Tape(len(names), max_rows, STREAM_BYTES), names, n_steps, dt, chunk, tab.name, engine)

    def _drive(self, plan, step_fn, halt, progress, ctrl_c, events=None) -> tuple:
        """Step a planned run to its end, chunk by chunk, onto its tape: (status, the step it stopped at).

        ``ctrl_c`` (a :class:`_CtrlC`, or None) asks it to stop after the chunk in hand; ``events`` (or
        None) changes settings as the run goes (:func:`_run_with_events`).
        """
        r, tape, n_steps, dt, chunk = plan.r, plan.tape, plan.n_steps, plan.dt, plan.chunk
        started = time.perf_counter()
        show = progress
        n0, n1, status, n_at = 0, 0, OK, 0
        if events is not None:
            events.fire_due(r, 0, dt)   # what is set at t = 0 acts from the first commit
        while True:
            n1 = min(n0 + chunk, n_steps)
            if events is not None:
                n1 = min(n1, events.next_stop(n0, n_steps))
            final = n1 == n_steps
            if events is None:
                status, n_at = step_fn(r, n0, n1, final, 0.0, dt, halt)
            else:
                status, n_at, n1, final = _run_with_events(events, step_fn, r, n0, n1, final, dt, halt, n_steps)
            tape.take(r.recorder)
            if events is not None and status == OK and not final:
                events.fire_due(r, n1, dt)
            if status == OK and ctrl_c is not None and ctrl_c.pressed and not final:
                # commit step n1 as the last: the recording ends there, as a run to that time would
                status, n_at = step_fn(r, n1, n1, True, 0.0, dt, halt)
                tape.take(r.recorder)
                plan.cut_at = n1
                break
            if status != OK or final:
                break
            n0 = n1
            elapsed = time.perf_counter() - started
            if show is None and elapsed > 0.5 and elapsed * n_steps / n1 > 3.0:
                show = True
            if show:
                _progress(n1, n_steps, elapsed)
        if show:
            _progress(n_steps if status == OK else n_at, n_steps, time.perf_counter() - started, end=True)
        return status, n_at

    def _finish(self, plan, status, n_at, pressed):
        """The :class:`Recording` of a run stepped by :meth:`_drive`, or the error it ended in (returned, not raised)."""
        prog, r, dt = self.program, plan.r, plan.dt
        if status in (LOOP_DIVERGED, LOOP_SINGULAR):
            return LoopError(self._loop_message(status, int(r.work.ws[3][0]), float(r.work.err[0])))
        a, latch = r.arrays, r.latch
        overloads = []
        for q in range(len(a.watch)):
            if latch.first[q] >= 0:
                b = self.patch.blocks[prog.block_names[a.watch[q]]]
                overloads.append(Overload(b.name, b.kind.name, b.sheet, float(latch.first[q]),
                                          float(latch.peak[q]), float(latch.steps[q]) * dt))
        meta = {n: NetInfo(self.patch.nets[n].quantity, self.patch.nets[n].unit, self.patch.nets[n].scale)
                for n in plan.names}
        self.last_state = r.state.x.copy()
        cut = status == OK and plan.cut_at is not None
        if cut:
            why = f"interrupted at t = {plan.cut_at * dt:g} s"
        elif status == HALTED:
            why = f"halted at first overload, t = {n_at * dt:g} s"
        elif status == NONFINITE:
            why = f"stopped at t = {float(r.work.err[0]):g} s: a net went NaN or infinite"
        else:
            why = "completed"
        t_rec, data = plan.tape.finish()
        rec = Recording(t=t_rec, data=data, nets=meta, overloads=overloads, status=why, dt=dt, method=plan.method,
                        engine=plan.engine)
        if status == NONFINITE:
            return self._nonfinite(r, rec)
        if rec.interrupted:
            return RunInterrupted(why, rec)
        return rec

    def settle(self, mode: str = "IC", x=None, t: float = 0.0, set: dict | None = None) -> dict:
        """Every net's voltage at one instant, nothing moving: the static check's reading.

        In IC mode the integrators sit at their ICs (or at ``x``, the state
        vector); the rest of the patch settles on them.
        """
        prog = self.program
        par = self.par.copy()
        for k, val in (set or {}).items():
            self.set(k, val, par)
        if mode not in E.MODES:
            raise SettingError(f"mode {mode!r}: choose IC, OP or HOLD")
        x = prog.initial_state(par) if x is None else np.asarray(x, dtype=float).copy()
        # one commit (a run of no steps), with the state as the ICs so that IC mode holds it
        kernel = _compiled()
        r = kernel.prepare(prog.arrays._replace(par=par), _method("euler"), len(prog.net_names), x, x.copy(),
                           np.full(max(prog.n_states, 0), E.MODES[mode], dtype=np.int64), builtin=self._builtin())
        status, _n = kernel.run(r, 0, 0, True, t, 1.0, False)
        if status != OK:
            raise LoopError(self._loop_message(status, int(r.work.ws[3][0]), t))
        self.last_derivatives = r.work.K[0][:prog.n_states].copy()
        self._settled_dem = r.work.dem           # read by at_limits(), if asked: not worked out at every settle
        return {n: float(r.work.v[i]) for i, n in enumerate(prog.net_names)}

    def at_limits(self) -> list:
        """``(block, reading)`` of each watched block at or past its limit at the last :meth:`settle`: an
        amplifier or a servo's command at the machine unit, a card's wiper on an end tap (a linearization
        there is one-sided: the machine's range ends at it)."""
        dem = self._settled_dem
        if dem is None:
            raise SettingError("at_limits() reads the last settle: settle the machine first")
        a, out = self.program.arrays, []
        for q, i in enumerate(a.watch):
            d = float(dem[i])
            if a.watch_kind[q] == E.WATCH_TAPS:
                k = int(a.aux[i])
                at = d <= a.tab_x[k] or d >= a.tab_x[k + int(a.aux2[i]) - 1]
            else:
                at = abs(d) >= E.MACHINE_UNIT * (1.0 - 1e-9)
            if at:
                out.append((self.program.block_names[i], d))
        return out

    # ------------------------------------------------------------------ helpers
    def _nonfinite(self, r, rec):
        """The error for a run stopped by a NaN or infinity: the first block, in settling order, whose output
        (or, for an amplifier, its demand before the clip) went."""
        prog, v, dem = self.program, r.work.v, r.work.dem
        t = float(r.work.err[0])
        first = prog.block_names[int(r.work.ws[3][0])]
        for item in prog.order_names:
            for name in (item[1] if isinstance(item, tuple) else [item]):
                b = self.patch.blocks[name]
                if (any(not math.isfinite(v[prog.net_index[net]]) for net in b.outs.values())
                        or (b.kind.overload and not math.isfinite(dem[prog.block_index[name]]))):
                    first = name
                    break
            else:
                continue
            break
        b = self.patch.blocks[first]
        net = b.outs.get("out", next(iter(b.outs.values())))
        return NonFiniteError(f"{b.file}:{b.line}: {b.name}: its output {net!r} went NaN or infinite at t = {t:g} s "
                              f"(the run stopped there; the recording holds what came before)",
                              element=b.name, net=net, time=t, recording=rec)

    def _builtin(self):
        return [(self.program.net_index[net], volts) for net, volts in E.BUILTIN_NETS.items()]

    def _events(self, modes, dt):
        ev = []
        for item in modes or ():
            if len(item) == 2:
                t, m = item
                who = None
            else:
                t, m, who = item
            if m not in E.MODES:
                raise SettingError(f"mode {m!r}: choose IC, OP or HOLD")
            n = int(round(float(t) / dt))
            if who is None:
                ev.append((n, -1, E.MODES[m]))
            else:
                for name in ([who] if isinstance(who, str) else who):
                    if name not in self.program.state_of or self.patch.blocks[name].kind.opcode != E.INTEGRATOR:
                        raise SettingError(f"mode switch names {name!r}, which is not an integrator")
                    ev.append((n, self.program.state_of[name], E.MODES[m]))
        ev.sort(key=lambda e: e[0])
        arr = np.array(ev, dtype=np.int64).reshape(-1, 3)
        return arr[:, 0].copy(), arr[:, 1].copy(), arr[:, 2].copy()

    def _loop_message(self, status, j, t):
        body, tears = self.program.loops[j]
        why = f"did not settle to {E.LOOP_TOL:g} V in {E.LOOP_MAXIT} iterations" if status == LOOP_DIVERGED else \
            "has a singular Jacobian (the loop gain is zero: dividing by zero?)"
        b = self.patch.blocks[tears[0]]
        return f"{b.file}:{b.line}: loop {' -> '.join(body)} (high-gain {', '.join(tears)}) {why} at t = {t:g} s"


def _compiled_loaded() -> bool:
    """Whether this process has imported the compiled kernel (and so numba)."""
    return f"{__package__}.kernel" in sys.modules


def _compiled():
    """The compiled kernel, :mod:`arrow_analog.kernel`, imported when a run first needs it (numba with it)."""
    from . import kernel
    return kernel


#: lanes in one call of the lanes interpreter (:meth:`Machine.run_batch`), at most
LANES = 32
#: ``run_batch(engine="auto")`` runs a card set's variants as lanes, where a run would be the interpreter's,
#: when it has at least this many
LANES_FROM = 4
#: ... and, where a run would be the generated kernel's, when each group of lanes is at least this wide:
#: measured on a 2-core AMD EPYC (60-s Arrow flights, 2 threads), lanes ran a flight in 0.33 s of CPU in
#: groups of 16 and 0.29 s in groups of 32, against the generated kernel's 0.41-0.42 s on the same
#: threads; in groups of 8, 0.49 s (``python -m arrow_analog bench --flights N`` prints both)
LANES_OVER_GENERATED = 16


def lane_groups(n: int, lanes: int = LANES, threads: int = 1) -> int:
    """The width of the groups ``n`` lanes are run in by :meth:`Machine.run_batch`: at most ``lanes``, as
    even as the ``threads`` allow (a group a thread where the lanes are few enough).

    >>> lane_groups(1000, 32, 2), lane_groups(40, 32, 2), lane_groups(5, 32, 2), lane_groups(3, 32, 8)
    (32, 20, 3, 1)
    """
    return -(-n // max(-(-n // lanes), min(threads, n)))


def batch_engine(asked: str, single: str, n: int, exact: bool = True, lanes: int = LANES, threads: int = 1) -> str:
    """What runs a card set's ``n`` variants in :meth:`Machine.run_batch` when ``asked`` for an engine, and a
    single run would take ``single``: "lanes", or ``single`` (each variant its own run, on threads).

    ``auto`` takes lanes where a lane is its single run to the bit (``exact``: :func:`arrow_analog.lanes.exact`)
    and they are the faster: over the interpreter, for :data:`LANES_FROM` variants or more (they compile
    nothing); over the generated kernel, where the groups of lanes (:func:`lane_groups`, of ``lanes`` on
    ``threads``) are at least :data:`LANES_OVER_GENERATED` wide.

    >>> batch_engine("auto", "generated", 100), batch_engine("auto", "interpreter", 100)
    ('lanes', 'lanes')
    >>> batch_engine("auto", "generated", 20, threads=2), batch_engine("auto", "generated", 32, threads=2)
    ('generated', 'lanes')
    >>> batch_engine("auto", "interpreter", 2), batch_engine("lanes", "interpreter", 1)
    ('interpreter', 'lanes')
    >>> batch_engine("auto", "interpreter", 100, exact=False)
    'interpreter'
    """
    if asked == "lanes":
        return "lanes"
    if asked != "auto" or not exact:
        return single
    if single == "generated":
        return "lanes" if lane_groups(n, lanes, threads) >= LANES_OVER_GENERATED else single
    return "lanes" if n >= LANES_FROM else single


def _card_key(cards):
    """What tells one variant's card set from another's: None (the patch's own), a set's name, or its object."""
    return cards if cards is None or isinstance(cards, str) else id(cards)


#: what a variant of :meth:`Machine.run_batch` may give
VARIANT_KEYS = ("set", "x0", "inputs", "modes", "cards")


@dataclass
class _Plan:
    """A run prepared by :meth:`Machine._plan`: the kernel's arrays, the tape, and what the recording needs."""

    r: tuple                           # kernel.PreparedRun
    tape: Tape
    names: list
    n_steps: int
    dt: float
    chunk: int
    method: str
    engine: str
    cut_at: int | None = None          # the step a Ctrl-C ended it at


def _peaks(rec: Recording) -> dict:
    """``{net: max |volts|}`` of a recording (0 for an empty one): :meth:`Machine.run_batch`'s ``reduce="peaks"``."""
    return {n: float(np.max(np.abs(rec.data[:, k]))) if len(rec.t) else 0.0 for k, n in enumerate(rec.nets)}


def _run_with_events(events, step_fn, r, n0, n1, final, dt, halt, n_steps):
    """Steps n0 .. n1 with the scenario's condition events watched: (status, n_at, n1, final).

    Deterministic and exact: the chunk is run from a copy of the whole machine
    state (integrators and servos, relay latches, mode switches, the loops'
    Jacobians and last tear values, the overload latch, the recorder's row);
    if a condition holds at a recorded step n_k of it, the state is put back,
    the chunk is run again to n_k (the same steps, so the same bits), the event
    fires, and the run goes on from step n_k + 1, where the new settings act.
    """
    snap = _snapshot(r) if events.watching() else None
    status, n_at = step_fn(r, n0, n1, final, 0.0, dt, halt)
    if snap is None or status != OK:
        return status, n_at, n1, final
    hit = events.first_hit(r.recorder, dt)
    if hit is None or hit >= n_steps:
        return status, n_at, n1, final
    _restore(r, snap)
    n1 = hit + 1
    status, n_at = step_fn(r, n0, n1, False, 0.0, dt, halt)
    if status == OK:
        events.fire_hit(r, hit, dt)
    return status, n_at, n1, False


def _snapshot(r):
    arrays = [*r.state, r.events.next, r.recorder.row, *r.latch, *r.work[:4], *r.work.ws, r.work.err]
    return [(a, a.copy()) for a in arrays]


def _restore(r, snap):
    for a, saved in snap:
        np.copyto(a, saved)


class RunInterrupted(KeyboardInterrupt):
    """Ctrl-C during a run: it stopped cleanly at the end of a chunk, and ``recording`` holds what was simulated."""

    def __init__(self, message, recording):
        super().__init__(message)
        self.recording = recording


class _CtrlC:
    """While a run is made, the first Ctrl-C asks it to stop after the chunk in hand; a second stops it at once."""

    def __enter__(self):
        self.pressed = False
        self._old = None
        if threading.current_thread() is threading.main_thread():
            self._old = signal.signal(signal.SIGINT, self._press)
        return self

    def _press(self, signum, frame):
        if self.pressed:
            raise KeyboardInterrupt
        self.pressed = True

    def __exit__(self, *exc):
        if self._old is not None:
            signal.signal(signal.SIGINT, self._old)
        return False


def _progress(n, total, elapsed, end=False):
    frac = n / total if total else 1.0
    bar = "#" * int(30 * frac)
    rate = n / elapsed if elapsed > 0 else 0.0
    sys.stderr.write(f"\r  [{bar:<30}] {100 * frac:5.1f}%  {n}/{total} steps  {rate:,.0f} steps/s")
    if end:
        sys.stderr.write("\n")
    sys.stderr.flush()


def load(path, cards=None) -> Machine:
    """A patch file, or a folder of sheet files, compiled into a :class:`Machine`."""
    return Machine(compile_patch(load_patch(Path(path)), cards))


def load_string(text: str, cards=None, filename: str = "<string>") -> Machine:
    """A one-sheet patch from YAML text."""
    return Machine(compile_patch(loads(text, filename), cards))


__all__ = ["Machine", "load", "load_string", "LoopError", "NonFiniteError", "PatchError", "Problem", "RunInterrupted"]
