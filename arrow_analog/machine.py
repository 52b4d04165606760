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
import sys
import time
from pathlib import Path

import numpy as np

from . import elements as E
from . import kernel
from .methods import method as _method
from .errors import LoopError, PatchError, Problem, SettingError
from .netlist import Patch, load_patch, loads
from .program import MODES, Program, compile_patch
from .recording import Overload, Recording


class Machine:
    """A patch compiled and ready to run.

    Parameters set with :meth:`set` stay set for later runs; ``run(set=...)``
    changes them for one run only.  Every run starts from the integrators' ICs
    unless ``x0`` is given.
    """

    def __init__(self, program: Program):
        self.program = program
        self.par = program.arrays.par.copy()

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
            raise KeyError(f"no net {name!r} in the patch") from None

    def integrators(self) -> list:
        return [n for n, b in self.patch.blocks.items() if b.kind.opcode == E.INTEGRATOR]

    def amplifiers(self) -> list:
        return [self.program.block_names[i] for i in self.program.arrays.amps]

    # ------------------------------------------------------------------ parameters
    def set(self, name: str, value: float, par=None) -> None:
        """Set ``BLOCK.PARAM`` (or ``BLOCK`` for a pot's k, an integrator's ic)."""
        block, _, param = name.partition(".")
        if not param:
            b = self.patch.blocks.get(block)
            param = {"pot": "k", "integrator": "ic"}.get(b.kind.name if b else "", "")
            if not param:
                raise KeyError(f"{name}: say which parameter, as BLOCK.PARAM")
        self.program.set_param(self.par if par is None else par, block, param, float(value))

    def get(self, name: str) -> float:
        block, _, param = name.partition(".")
        return float(self.par[self.program.param_slot(block, param)])

    # ------------------------------------------------------------------ running
    def run(self, t_end: float, dt: float = 1e-3, method: str = "rk4", every: int = 1,
            record=None, set: dict | None = None, modes=None, halt_on_overload: bool = False,
            x0=None, progress=None, engine: str = "numba") -> Recording:
        """Run from t = 0 to ``t_end`` with a fixed step ``dt``.

        ``record``: nets to keep (default all); ``every``: keep every n-th step;
        ``set``: ``{"BLOCK.PARAM": value}`` for this run; ``modes``: a list of
        ``(t, "IC"|"OP"|"HOLD")`` or ``(t, mode, [integrators])`` switches
        (all integrators start in OP, at their ICs); ``halt_on_overload``:
        stop at the first overload; ``x0``: the initial state vector;
        ``progress``: print progress to stderr (default: for runs over ~3 s);
        ``engine``: "numba" (the kernel) or "oracle" (the same in plain Python).
        """
        if not (dt > 0 and math.isfinite(dt)):
            raise ValueError(f"dt must be positive, not {dt}")
        if not (t_end >= 0 and math.isfinite(t_end)):
            raise ValueError(f"t_end must be >= 0, not {t_end}")
        every = int(every)
        if every < 1:
            raise ValueError("every must be >= 1")
        tab = _method(method)
        prog, a = self.program, self.program.arrays
        par = self.par.copy()
        for k, val in (set or {}).items():
            self.set(k, val, par)
        a = a._replace(par=par)
        n_steps = int(round(t_end / dt))
        if abs(n_steps * dt - t_end) > 1e-9 * max(1.0, t_end):
            raise ValueError(f"t_end {t_end} is not a whole number of steps of {dt}")
        names = list(prog.net_names) if record is None else list(record)
        for n in names:
            if n not in prog.net_index:
                raise KeyError(f"cannot record {n!r}: no such net")
        rec_idx = np.array([prog.net_index[n] for n in names], dtype=np.int64)
        n_rows = n_steps // every + 1
        rec_t = np.zeros(n_rows)
        rec = np.zeros((n_rows, len(names)))
        x = prog.initial_state(par) if x0 is None else np.array(x0, dtype=float)
        if x.shape != (max(prog.n_states, 0),):
            raise ValueError(f"x0 has {x.shape} states, the patch has {prog.n_states}")
        x = x.copy()
        xraw = x.copy()
        ic = prog.initial_state(par)
        mode = np.zeros(max(prog.n_states, 0), dtype=np.int64)
        ev_n, ev_s, ev_mode = self._events(modes, dt)
        ev = np.zeros(1, dtype=np.int64)
        mem = np.zeros(len(prog.block_names))
        work = kernel.workspace(a, len(prog.net_names), prog.n_states, tab.stages)
        v = work[0]
        for net, volts in E.BUILTIN_NETS.items():
            v[prog.net_index[net]] = volts
        na = len(a.amps)
        ov_first, ov_peak, ov_steps = np.full(na, -1.0), np.zeros(na), np.zeros(na, dtype=np.int64)
        row = np.zeros(1, dtype=np.int64)
        err = np.zeros(1)
        if engine == "numba":
            step_fn = kernel.run
        elif engine == "oracle":
            from .oracle import run as step_fn
        else:
            raise ValueError("engine is 'numba' or 'oracle'")
        chunk = max(1, min(n_steps, 20000 if engine == "numba" else 500))
        started = time.perf_counter()
        show = progress
        n0, status = 0, kernel.OK
        while True:
            n1 = min(n0 + chunk, n_steps)
            final = n1 == n_steps
            status, n_at = step_fn(a, x, xraw, mode, mem, ic, n0, n1, final, 0.0, dt, tab.A, tab.b, tab.c,
                                   ev_n, ev_s, ev_mode, ev, every, rec_idx, rec_t, rec, row,
                                   ov_first, ov_peak, ov_steps, halt_on_overload, work, err)
            if status != kernel.OK or final:
                break
            n0 = n1
            elapsed = time.perf_counter() - started
            if show is None and elapsed > 0.5 and elapsed * n_steps / n1 > 3.0:
                show = True
            if show:
                _progress(n1, n_steps, elapsed)
        if show:
            _progress(n_steps if status == kernel.OK else n_at, n_steps, time.perf_counter() - started, end=True)
        if status in (kernel.LOOP_DIVERGED, kernel.LOOP_SINGULAR):
            raise LoopError(self._loop_message(status, int(work[4][3][0]), float(err[0])))
        rows = int(row[0])
        overloads = []
        for q in range(na):
            if ov_first[q] >= 0:
                b = self.patch.blocks[prog.block_names[a.amps[q]]]
                overloads.append(Overload(b.name, b.kind.name, b.sheet, float(ov_first[q]),
                                          float(ov_peak[q]), float(ov_steps[q]) * dt))
        meta = {n: (self.patch.nets[n].quantity, self.patch.nets[n].unit, self.patch.nets[n].scale) for n in names}
        self.last_state = x.copy()
        return Recording(t=rec_t[:rows].copy(), data=rec[:rows].copy(), nets=meta, overloads=overloads,
                         status="completed" if status == kernel.OK else f"halted at first overload, t = {n_at * dt:g} s",
                         dt=dt, method=tab.name)

    def settle(self, mode: str = "IC", x=None, t: float = 0.0, set: dict | None = None) -> dict:
        """Every net's voltage at one instant, nothing moving: the static check's reading.

        In IC mode the integrators sit at their ICs (or at ``x``, the state
        vector); the rest of the patch settles on them.
        """
        prog = self.program
        par = self.par.copy()
        for k, val in (set or {}).items():
            self.set(k, val, par)
        a = prog.arrays._replace(par=par)
        x = prog.initial_state(par) if x is None else np.asarray(x, dtype=float).copy()
        tab = _method("euler")
        work = kernel.workspace(a, len(prog.net_names), prog.n_states, tab.stages)
        v, _dem, K, _xs, ws = work
        for net, volts in E.BUILTIN_NETS.items():
            v[prog.net_index[net]] = volts
        modes = np.full(max(prog.n_states, 0), MODES[mode], dtype=np.int64)
        mem = np.zeros(len(prog.block_names))
        na = len(a.amps)
        none = np.zeros(0, dtype=np.int64)
        # one commit (a run of no steps), with the state as the ICs so that IC mode holds it
        status, _n = kernel.run(a, x, x.copy(), modes, mem, x.copy(), 0, 0, True, t, 1.0, tab.A, tab.b, tab.c,
                                none, none, none, np.zeros(1, dtype=np.int64), 1, none, np.zeros(1), np.zeros((1, 0)),
                                np.zeros(1, dtype=np.int64), np.full(na, -1.0), np.zeros(na), np.zeros(na, dtype=np.int64),
                                False, work, np.zeros(1))
        if status != kernel.OK:
            raise LoopError(self._loop_message(status, int(ws[3][0]), t))
        self.last_derivatives = K[0][:prog.n_states].copy()
        return {n: float(v[i]) for i, n in enumerate(prog.net_names)}

    # ------------------------------------------------------------------ helpers
    def _events(self, modes, dt):
        ev = []
        for item in modes or ():
            if len(item) == 2:
                t, m = item
                who = None
            else:
                t, m, who = item
            if m not in MODES:
                raise ValueError(f"mode {m!r}: choose IC, OP or HOLD")
            n = int(round(float(t) / dt))
            if who is None:
                ev.append((n, -1, MODES[m]))
            else:
                for name in ([who] if isinstance(who, str) else who):
                    if name not in self.program.state_of or self.patch.blocks[name].kind.opcode != E.INTEGRATOR:
                        raise KeyError(f"mode switch names {name!r}, which is not an integrator")
                    ev.append((n, self.program.state_of[name], MODES[m]))
        ev.sort(key=lambda e: e[0])
        arr = np.array(ev, dtype=np.int64).reshape(-1, 3)
        return arr[:, 0].copy(), arr[:, 1].copy(), arr[:, 2].copy()

    def _loop_message(self, status, j, t):
        body, tears = self.program.loops[j]
        why = "did not settle to 1e-9 V in 50 iterations" if status == kernel.LOOP_DIVERGED else \
            "has a singular Jacobian (the loop gain is zero: dividing by zero?)"
        b = self.patch.blocks[tears[0]]
        return f"{b.file}:{b.line}: loop {' -> '.join(body)} (high-gain {', '.join(tears)}) {why} at t = {t:g} s"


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


__all__ = ["Machine", "load", "load_string", "LoopError", "PatchError", "Problem"]
