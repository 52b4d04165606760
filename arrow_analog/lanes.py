"""Batch runs as lanes: one pass of the records interpreter steps many runs of one patch at once.

A batch (:meth:`Machine.run_batch`) is many runs of one patch that differ
only in what a run may change -- pot settings and every other parameter,
ICs and the starting state, input signals, mode switches.  Their patch
program is the same record for record, so the interpreter's cost of a
record (reading its header, dispatching on its opcode, fetching its nets)
need be paid once for all of them.  Here each net holds one voltage per
*lane*, ``v[net, lane]``, and each record does its arithmetic for every
lane in a row, the lanes innermost (so that the compiler may use the
processor's vector instructions on them)::

    summer:  for each input k:  for each lane l:  s[l] += gain[k] * v[net_k, l]

Everything a lane computes is what :func:`arrow_analog.kernel.run` computes
for its run alone, operation for operation in the same order (nothing is
compiled with fastmath), so a lane's recording, overloads and status are the
single run's to the bit (``tests/test_lanes.py``).  Where the lanes would
take different paths, each goes its own way:

* a high-gain loop is solved in every lane at once, each lane in its own
  phase (its own Jacobians, chord steps, perturbations and count of
  iterations): the body's records run for every lane while
  any lane still needs a pass.  A lane that has settled is run again on its
  settled tears, which gives it the same nets (the records are functions of
  their inputs; a relay's memory is written only in a pass that commits in
  its lane, and writing it again is writing the same value); the demands a
  pass writes are overwritten by the lane's final pass, which at a commit
  every lane makes;
* a card's segment is found per lane: once for all the cards with the same
  taps on one shaft, and only when the wiper has moved, walked to from where
  it was (on taps that do not decrease, the walk ends where the kernel's
  scan from the first tap ends, from any start); an input's table is looked up per lane, each lane's tables its own
  (they follow the program's card tables in ``tab_x``/``tab_y``, and each
  lane's input records point at its own);
* mode switches, IC resets, relay memories, the overload latch and the
  recorder are per lane;
* a lane that stops -- a loop that does not settle, a NaN or infinity, the
  first overload when the batch halts on it -- stops alone: what it had at
  that moment is kept (its ``stop`` arrays), and the other lanes go on.  The
  arithmetic of a stopped lane goes on in the vector loops, unread.

:func:`pack` lays the lanes' prepared runs (:func:`arrow_analog.kernel.prepare`,
one per run, as :meth:`Machine.run` makes them) side by side; :func:`run`
steps them; :func:`take` moves each lane's recorded rows back into its own
prepared run (whose tape takes them as a single run's would), and
:func:`unpack` puts back each lane's state, latch and work space, so that the
machine reads each lane's result from its prepared run exactly as it reads a
single run's.

The kernel's small helpers that read arrays (``_interp``, ``_wsum``, the
chord step's ``_lu_solve``) are written out where the lanes use them: numba
counts a reference on every array passed to a call, inlined or not, each
time, and here they would be called once a lane.  Their float operations
are the kernel's, in its order.
"""
from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from .elements import (CARD, CARD_BETA, DEADZONE, DEADZONE_D, DIODE, DIODE_BIAS, DIODE_FORWARD, HIGHGAIN,
                       HIGHGAIN_GAIN, INPUT, INPUT_AMPLITUDE, INPUT_FREQ_HZ, INPUT_OFFSET, INPUT_PHASE_DEG,
                       INPUT_SINE_OFFSET, LIMITER, LIMITER_HI, LIMITER_LO, LOOP_MAXIT, LOOP_TOL, MODE_IC, MODE_OP,
                       MULTIPLIER, MULTIPLIER_K, POT, POT_FRACTION, RELAY, RELAY_HYSTERESIS, RESOLVER,
                       RESOLVER_DEG_PER_VOLT, SERVO, SERVO_HI, SERVO_LO, SERVO_RATE, SERVO_WN, SERVO_ZETA, SUMMER,
                       WATCH_INTEGRATOR, WATCH_TAPS)
from .kernel import (BASE, DEG, FD, FINAL, HELD_BAND, HELD_DEMAND, ITER, LOOP_CHORD, LOOP_DIVERGED, LOOP_FD,
                     LOOP_SINGULAR, LOOP_STALE, MU, NONFINITE, HALTED, OK, _between, _clip, _factor)
from .program import HDR, HDR_AUX, HDR_AUX2, HDR_BLOCK, HDR_OUT, HDR_P0, LOOP_CLOSE, LOOP_OPEN, NONE

#: a lane that is still running (its ``status``); any other value is the kernel status it stopped with
RUNNING = -1

#: the lanes' state: per lane, the kernel's State (``x[s, lane]`` ...)
LaneState = namedtuple("LaneState", ["x", "xraw", "mode", "mem", "ic"])
#: per lane, its mode switches (``n[lane, e]`` ..., ``count[lane]`` of them, ``next[lane]`` the next due)
LaneEvents = namedtuple("LaneEvents", ["n", "state", "mode", "count", "next"])
#: per lane, its recorded rows: ``t[lane, w]``, ``data[lane, w, k]``, ``row[lane]`` of them in hand
LaneRecorder = namedtuple("LaneRecorder", ["every", "nets", "t", "data", "row"])
#: per watched block and lane: the overload latch (``first[q, lane]`` ...)
LaneLatch = namedtuple("LaneLatch", ["first", "peak", "steps"])
#: scratch: nets, demands, stage derivatives, stage state, a summing input's sum per lane, a loop's workspace
#: (J, R, dy, info, piv, have, the loops' rows lane by lane: row j * lanes + lane; R is :data:`Loops`'); per
#: shaft (a group of cards with the same taps on one shaft) and lane, where the wiper was last found and on
#: which segment; and per lane at a commit: a first overload, the block that went NaN or infinite (-1: none)
LaneWork = namedtuple("LaneWork", ["v", "dem", "K", "xs", "acc", "ws", "wiper_at", "wiper_seg", "fresh", "bad"])
#: per lane: ``status`` (RUNNING, or how it stopped), the step it stopped at, the time, the loop or block that
#: failed (``info``), and what it had when it stopped: nets, demands, state, relay memories
Lanes = namedtuple("Lanes", ["status", "n_at", "err", "info", "v", "dem", "x", "xraw", "mode", "mem"])
#: everything :func:`run` reads and writes, made by :func:`pack`
#: (``shaft[block]``: a card's group, the cards with the same taps on its shaft; ``rising[group]``: its taps do not
#: decrease, so that a search may start where the wiper was)
LaneRun = namedtuple("LaneRun", ["arrays", "tableau", "par", "code", "lane_code", "tab_x", "tab_y", "shaft", "rising",
                                 "state", "events", "recorder", "latch", "work", "loops", "lanes"])
#: per lane, the state of the loop being solved (every lane solves it at once, each in its own phase): the
#: interpreter's phase, iterations, Jacobian column, perturbed tear's value, fresh and stale flags, and R row
#: of the pass; whether it is still solving; whether its pass commits (relay memories are then written);
#: and its pass's residuals ``R[lane, row, tear]``
Loops = namedtuple("Loops", ["phase", "it", "col", "yp", "fresh", "stale", "slot", "solving", "settles", "R"])


def exact() -> bool:
    """Whether a lane is its single run to the bit here: not where numba vectorises ``sin`` and ``cos`` with
    Intel's SVML (installed with the ``icc_rt`` package), whose results may differ in the last bit from the
    C library's that the single run's scalar code calls (a resolver's, a sine input's)."""
    import numba
    return not numba.config.USING_SVML


def pack(runs, n_common: int) -> LaneRun:
    """The prepared runs ``runs`` (of one program, one tableau, one recorder shape) side by side, as lanes.

    What may differ from run to run is what a run may change: ``par``, the
    input tables past the program's own ``n_common`` entries (and where each
    input's records point: :meth:`Program.with_inputs` puts a run's tables
    behind the program's), the state, ICs, modes and mode switches.  Each
    lane's own tables are laid one after another behind the program's.
    """
    r0 = runs[0]
    L = len(runs)
    a0 = r0.arrays
    tx, ty = [a0.tab_x[:n_common]], [a0.tab_y[:n_common]]
    lane_code = np.empty((L, a0.code.shape[0]), dtype=np.int64)
    at = n_common
    for ln, r in enumerate(runs):
        a = r.arrays
        extra = a.tab_x.shape[0] - n_common
        code = a.code.astype(np.int64)
        if extra:
            tx.append(a.tab_x[n_common:])
            ty.append(a.tab_y[n_common:])
            moved = (code != NONE) & (code >= n_common) & _aux_words(a)
            code[moved] += at - n_common
            at += extra
        lane_code[ln] = code
    col = lambda get: np.ascontiguousarray(np.stack([get(r) for r in runs], axis=-1))  # noqa: E731
    ev = [r.events for r in runs]
    n_ev = max(1, max(e.n.shape[0] for e in ev))
    ev_n = np.full((L, n_ev), np.iinfo(np.int64).max, dtype=np.int64)
    ev_s = np.zeros((L, n_ev), dtype=np.int64)
    ev_m = np.zeros((L, n_ev), dtype=np.int64)
    for ln, e in enumerate(ev):
        k = e.n.shape[0]
        ev_n[ln, :k], ev_s[ln, :k], ev_m[ln, :k] = e.n, e.state, e.mode
    rc = r0.recorder
    w0 = r0.work
    J, R, dy, info, piv, have = w0.ws
    nloop, nt = J.shape[0], J.shape[1]
    ws = (np.zeros((nloop * L, nt, nt)), np.zeros_like(R), np.zeros_like(dy), np.zeros(1, dtype=np.int64),
          np.zeros((nloop * L, nt), dtype=np.int64), np.zeros(nloop * L, dtype=np.int64))
    nx, n_nets, n_blocks = r0.state.x.shape[0], w0.v.shape[0], w0.dem.shape[0]
    shaft, rising = _shafts(a0)
    return LaneRun(
        arrays=a0, tableau=r0.tableau, par=col(lambda r: r.arrays.par), code=lane_code[0].copy(), lane_code=lane_code,
        tab_x=np.concatenate(tx), tab_y=np.concatenate(ty), shaft=shaft, rising=rising,
        state=LaneState(*(col(lambda r, k=k: r.state[k]) for k in range(5))),
        events=LaneEvents(ev_n, ev_s, ev_m, np.array([e.n.shape[0] for e in ev], dtype=np.int64),
                          np.array([e.next[0] for e in ev], dtype=np.int64)),
        recorder=LaneRecorder(rc.every, rc.nets, np.zeros((L, rc.t.shape[0])), np.zeros((L,) + rc.data.shape),
                              np.zeros(L, dtype=np.int64)),
        latch=LaneLatch(*(col(lambda r, k=k: r.latch[k]) for k in range(3))),
        work=LaneWork(col(lambda r: r.work.v), col(lambda r: r.work.dem), col(lambda r: r.work.K),
                      col(lambda r: r.work.xs), np.zeros(L), ws, np.full((rising.shape[0], L), np.nan),
                      np.zeros((rising.shape[0], L), dtype=np.int64),
                      np.zeros(L, dtype=np.bool_), np.full(L, -1, dtype=np.int64)),
        loops=Loops(np.zeros(L, dtype=np.int64), np.zeros(L, dtype=np.int64), np.zeros(L, dtype=np.int64),
                    np.zeros(L), np.zeros(L, dtype=np.bool_), np.zeros(L, dtype=np.bool_),
                    np.zeros(L, dtype=np.int64), np.zeros(L, dtype=np.bool_), np.ones(L, dtype=np.bool_),
                    np.zeros((L, 2, nt))),
        lanes=Lanes(np.full(L, RUNNING, dtype=np.int64), np.full(L, -1, dtype=np.int64), np.zeros(L),
                    np.zeros(L, dtype=np.int64), np.zeros((L, n_nets)), np.zeros((L, n_blocks)),
                    np.zeros((L, nx)), np.zeros((L, nx)), np.zeros((L, nx), dtype=np.int64),
                    np.zeros((L, n_blocks))),
    )


def _shafts(a) -> tuple:
    """The cards' groups: ``(group of each block (-1: not a card), whether each group's taps do not decrease)``.

    Cards on one shaft with the same taps find the same segment for the same
    wiper position (the search reads only the taps and the shaft's volts), so
    a group finds it once for all of them.
    """
    groups, rising = {}, []
    shaft = np.full(a.op.shape[0], -1, dtype=np.int64)
    where = {}
    for run in (a.commit_run, a.stage_run):            # each card's shaft net, from its record
        pc, pc1 = int(run[0]), int(run[1])
        while pc < pc1:
            w = int(a.code[pc])
            op, n = w & 255, w >> 8
            if op == CARD:
                where[int(a.code[pc + HDR_BLOCK])] = int(a.code[pc + HDR + 1])
            pc += HDR + n
    for i, net in sorted(where.items()):
        k, n = int(a.aux[i]), int(a.aux2[i])
        taps = a.tab_x[k:k + n]
        key = (net, taps.tobytes())
        if key not in groups:
            groups[key] = len(groups)
            rising.append(bool(np.all(np.diff(taps) >= 0.0)))
        shaft[i] = groups[key]
    return shaft, np.array(rising or [True], dtype=np.bool_)


def _aux_words(a) -> np.ndarray:
    """A mask of ``code``: the table words (``aux``) of the input records, the only words a run's inputs move."""
    mask = np.zeros(a.code.shape[0], dtype=bool)
    code = a.code
    for run in (a.commit_run, a.stage_run):
        pc, pc1 = int(run[0]), int(run[1])
        while pc < pc1:
            w = int(code[pc])
            op, n = w & 255, w >> 8
            if op == INPUT:
                mask[pc + HDR_AUX] = True
            pc += HDR + n
    return mask


def take(lr: LaneRun, runs) -> None:
    """Move each lane's recorded rows into its own prepared run's recorder (for its tape to take)."""
    rc = lr.recorder
    for ln, r in enumerate(runs):
        k = int(rc.row[ln])
        r.recorder.t[:k] = rc.t[ln, :k]
        r.recorder.data[:k] = rc.data[ln, :k]
        r.recorder.row[0] = k
        rc.row[ln] = 0


def unpack(lr: LaneRun, runs) -> list:
    """Put back each lane's state, latch and work space into its prepared run: [(status, the step it stopped at)].

    A lane that stopped gets what it had when it stopped; the others, what they have now.
    """
    out = []
    st, ln_ = lr.state, lr.lanes
    for ln, r in enumerate(runs):
        stopped = ln_.status[ln] != RUNNING
        if stopped:
            r.state.x[:], r.state.xraw[:], r.state.mode[:], r.state.mem[:] = \
                ln_.x[ln], ln_.xraw[ln], ln_.mode[ln], ln_.mem[ln]
            r.work.v[:], r.work.dem[:] = ln_.v[ln], ln_.dem[ln]
        else:
            r.state.x[:], r.state.xraw[:], r.state.mode[:], r.state.mem[:] = \
                st.x[:, ln], st.xraw[:, ln], st.mode[:, ln], st.mem[:, ln]
            r.work.v[:], r.work.dem[:] = lr.work.v[:, ln], lr.work.dem[:, ln]
        for k in range(3):
            r.latch[k][:] = lr.latch[k][:, ln]
        r.work.err[0] = ln_.err[ln]
        r.work.ws[3][0] = ln_.info[ln]
        out.append((int(ln_.status[ln]) if stopped else OK, int(ln_.n_at[ln])))
    return out


# =========================================================================== the kernel
@njit(cache=True, inline="always")
def _stop(lr, ln, status, n, t):
    """Lane ``ln`` stops with ``status`` at step n, time t: what it has now is kept."""
    s = lr.lanes
    s.status[ln] = status
    s.n_at[ln] = n
    s.err[ln] = t
    v, dem = lr.work.v, lr.work.dem
    for i in range(v.shape[0]):
        s.v[ln, i] = v[i, ln]
    for i in range(dem.shape[0]):
        s.dem[ln, i] = dem[i, ln]
    x, xraw, mode, mem = lr.state.x, lr.state.xraw, lr.state.mode, lr.state.mem
    for i in range(x.shape[0]):
        s.x[ln, i] = x[i, ln]
        s.xraw[ln, i] = xraw[i, ln]
        s.mode[ln, i] = mode[i, ln]
    for i in range(mem.shape[0]):
        s.mem[ln, i] = mem[i, ln]


@njit(cache=True, inline="always")
def _records(lr, pc, pc1, pf, t, commit):
    """Run the patch program ``code[pc:pc1]`` at time t for every lane: :func:`arrow_analog.kernel._run_records`,
    each record's arithmetic done for every lane in a row, a loop solved in every lane at once (see the module's
    docstring).

    A lane whose loop does not settle or is singular stops (here its ``status`` and ``info`` are set; the step
    loop stamps it with :func:`_stop`).
    """
    a = lr.arrays
    code, lane_code, gain, par, tab_x, tab_y = lr.code, lr.lane_code, a.gain, lr.par, lr.tab_x, lr.tab_y
    lt0 = a.lt0
    v, dem, acc = lr.work.v, lr.work.dem, lr.work.acc
    wiper_at, wiper_seg = lr.work.wiper_at, lr.work.wiper_seg
    mem = lr.state.mem
    status = lr.lanes.status
    phase, it, col, yp, fresh, stale, slot, solving, settles, R = lr.loops
    J, _R, dy, _info, piv, have = lr.work.ws
    out_net, loop_tear, info = a.out, a.loop_tear, lr.lanes.info
    L = v.shape[1]
    cm = commit
    r = 0                       # the loop being solved (every lane solves it at once, each in its own phase)
    j = 0
    body_pc = pc
    body_pf = pf
    while pc < pc1:
        rec = pc
        w = code[rec]
        op = w & 255
        n = w >> 8
        out = code[rec + HDR_OUT]
        p = code[rec + HDR_P0]
        q = rec + HDR
        pc = q + n
        if op == SUMMER or op == SERVO or op == HIGHGAIN:   # its summing inputs, added in order, every lane at once
            if n == 0:                      # (the kernel's s = 0.0; s += gain * v, ...: the first term added to 0.0)
                for ln in range(L):
                    acc[ln] = 0.0
            else:
                g = gain[pf]
                a0 = code[q]
                for ln in range(L):
                    acc[ln] = 0.0 + g * v[a0, ln]
            for k in range(1, n):
                g = gain[pf + k]
                a0 = code[q + k]
                for ln in range(L):
                    acc[ln] += g * v[a0, ln]
            pf += n
        if op == SUMMER:
            if cm:
                b = code[rec + HDR_BLOCK]
                for ln in range(L):
                    e = -acc[ln]
                    dem[b, ln] = e
                    v[out, ln] = _clip(e)
            else:
                for ln in range(L):
                    v[out, ln] = _clip(-acc[ln])
        elif op == POT:
            a0 = code[q]
            for ln in range(L):
                v[out, ln] = par[p + POT_FRACTION, ln] * v[a0, ln]
        elif op == MULTIPLIER:
            a0 = code[q]
            a1 = code[q + 1]
            b = code[rec + HDR_BLOCK]
            if cm:
                for ln in range(L):
                    e = par[p + MULTIPLIER_K, ln] * v[a0, ln] * v[a1, ln] / MU
                    dem[b, ln] = e
                    v[out, ln] = _clip(e)
            else:
                for ln in range(L):
                    v[out, ln] = _clip(par[p + MULTIPLIER_K, ln] * v[a0, ln] * v[a1, ln] / MU)
        elif op == CARD:
            exc = code[q]
            shaft = code[q + 1]
            b = code[rec + HDR_BLOCK]
            s0 = code[rec + HDR_AUX]
            last = s0 + code[rec + HDR_AUX2] - 1
            g = lr.shaft[b]
            rising = lr.rising[g]
            if cm:                                 # its demand: the wiper's place on the taps
                for ln in range(L):
                    dem[b, ln] = v[shaft, ln]
            for ln in range(L):
                u = v[shaft, ln]
                if u < tab_x[s0]:                  # the kernel's _interp: the segment the group's wiper is on,
                    f = tab_y[s0]                  # found (from the last) when the wiper has moved
                elif u >= tab_x[last]:
                    f = tab_y[last]
                else:
                    if u != wiper_at[g, ln]:      # the wiper has moved: the first k with tab_x[k + 1] > u,
                        k = s0 + wiper_seg[g, ln] if rising else s0         # walked to from where it was
                        if k >= last:
                            k = last - 1
                        if tab_x[k] <= u:
                            while tab_x[k + 1] <= u:
                                k += 1
                        else:
                            while k > s0 and not tab_x[k] <= u:
                                k -= 1
                        wiper_seg[g, ln] = k - s0
                        wiper_at[g, ln] = u
                    k = s0 + wiper_seg[g, ln]
                    f = tab_y[k] + (tab_y[k + 1] - tab_y[k]) * (u - tab_x[k]) / (tab_x[k + 1] - tab_x[k])
                beta = par[p + CARD_BETA, ln]
                if beta > 0.0:
                    m = abs(f)
                    f = f / (1.0 + m * (1.0 - m) / beta)
                v[out, ln] = f * v[exc, ln]
        elif op == SERVO:
            b = code[rec + HDR_BLOCK]
            if cm:                                 # its command, against the shaft's end
                for ln in range(L):
                    dem[b, ln] = acc[ln]
                    v[out, ln] = _between(acc[ln], par[p + SERVO_LO, ln], par[p + SERVO_HI, ln])
            else:
                for ln in range(L):
                    v[out, ln] = _between(acc[ln], par[p + SERVO_LO, ln], par[p + SERVO_HI, ln])
        elif op == RELAY:
            c0 = code[q]
            a1 = code[q + 1]
            a2 = code[q + 2]
            i = code[rec + HDR_BLOCK]
            for ln in range(L):
                e1 = v[c0, ln]
                h = par[p + RELAY_HYSTERESIS, ln]
                if h > 0.0:
                    on = mem[i, ln]
                    if e1 > 0.5 * h:
                        on = 1.0
                    elif e1 < -0.5 * h:
                        on = 0.0
                    if cm and settles[ln]:
                        mem[i, ln] = on
                else:
                    on = 1.0 if e1 > 0.0 else 0.0
                v[out, ln] = v[a2, ln] if on > 0.5 else v[a1, ln]
        elif op == LIMITER:
            a0 = code[q]
            for ln in range(L):
                v[out, ln] = _between(v[a0, ln], par[p + LIMITER_LO, ln], par[p + LIMITER_HI, ln])
        elif op == DEADZONE:
            a0 = code[q]
            for ln in range(L):
                e = v[a0, ln]
                d = par[p + DEADZONE_D, ln]
                if e > d:
                    v[out, ln] = e - d
                elif e < -d:
                    v[out, ln] = e + d
                else:
                    v[out, ln] = 0.0
        elif op == DIODE:
            a0 = code[q]
            for ln in range(L):
                e = v[a0, ln] - par[p + DIODE_BIAS, ln]
                if par[p + DIODE_FORWARD, ln] > 0.5:
                    v[out, ln] = e if e > 0.0 else 0.0
                else:
                    v[out, ln] = e if e < 0.0 else 0.0
        elif op == RESOLVER:
            a0 = code[q]
            a1 = code[q + 1]
            a2 = code[q + 2]
            o2 = code[rec + HDR_AUX]
            for ln in range(L):
                th = v[a2, ln] * par[p + RESOLVER_DEG_PER_VOLT, ln] * DEG
                x = v[a0, ln]
                y = v[a1, ln]
                c = math.cos(th)
                sn = math.sin(th)
                v[out, ln] = x * c - y * sn
                v[o2, ln] = x * sn + y * c
        elif op == INPUT:
            for ln in range(L):
                s0 = lane_code[ln, rec + HDR_AUX]
                if s0 != NONE:                     # the kernel's _interp over the lane's own table, at t
                    last = s0 + lane_code[ln, rec + HDR_AUX2] - 1
                    if t < tab_x[s0]:
                        y = tab_y[s0]
                    elif t >= tab_x[last]:
                        y = tab_y[last]
                    else:
                        k = s0
                        while tab_x[k + 1] <= t:
                            k += 1
                        y = tab_y[k] + (tab_y[k + 1] - tab_y[k]) * (t - tab_x[k]) / (tab_x[k + 1] - tab_x[k])
                    v[out, ln] = par[p + INPUT_OFFSET, ln] + y
                else:
                    v[out, ln] = (par[p + INPUT_OFFSET, ln]
                                  + par[p + INPUT_AMPLITUDE, ln] * math.sin(2.0 * math.pi * par[p + INPUT_FREQ_HZ, ln] * t
                                                                            + par[p + INPUT_PHASE_DEG, ln] * DEG)
                                  + par[p + INPUT_SINE_OFFSET, ln])
        elif op == HIGHGAIN:                  # in a loop's body: its residual, in each lane's row of R
            for ln in range(L):
                R[ln, slot[ln], r] = v[out, ln] / par[p + HIGHGAIN_GAIN, ln] + acc[ln]
            r += 1
        elif op == LOOP_OPEN:
            j = code[rec + HDR_AUX]
            body_pc = pc
            body_pf = pf
            for ln in range(L):
                phase[ln] = BASE
                it[ln] = 0
                fresh[ln] = False
                stale[ln] = False
                slot[ln] = 0
                solving[ln] = status[ln] == RUNNING
                settles[ln] = False
            r = 0
            cm = commit
        elif op == LOOP_CLOSE:
            r = 0
            t0 = lt0[j]
            nt = lt0[j + 1] - t0
            again = False
            for ln in range(L):
                if not solving[ln]:
                    continue
                # -- the interpreter's LOOP_CLOSE in lane ln, its Jacobian in row jl: is its body run again?
                jl = j * L + ln
                more = True
                chord = True
                if phase[ln] == FINAL:
                    more = False
                    chord = False
                elif phase[ln] == FD:            # column c of the Jacobian
                    c = col[ln]
                    for z in range(nt):
                        J[jl, z, c] = (R[ln, 1, z] - R[ln, 0, z]) / LOOP_FD
                    v[out_net[loop_tear[t0 + c]], ln] = yp[ln]
                    col[ln] = c + 1
                    if c + 1 < nt:
                        o = out_net[loop_tear[t0 + c + 1]]
                        yp[ln] = v[o, ln]
                        v[o, ln] = yp[ln] + LOOP_FD
                        chord = False
                    elif not _factor(J, jl, nt, piv):
                        status[ln] = LOOP_SINGULAR
                        info[ln] = j
                        more = False
                        chord = False
                    else:
                        have[jl] = 1
                        fresh[ln] = True
                        stale[ln] = True
                elif phase[ln] == ITER:
                    stale[ln] = False
                    it[ln] += 1
                elif have[jl] == 0:               # BASE, and no Jacobian yet
                    phase[ln] = FD
                    col[ln] = 0
                    o = out_net[loop_tear[t0]]
                    yp[ln] = v[o, ln]
                    v[o, ln] = yp[ln] + LOOP_FD
                    chord = False
                if chord:                         # the kernel's _chord_step: dy = -J^-1 R[0], its _lu_solve
                    for z in range(nt):
                        dy[z] = -R[ln, 0, z]
                    for c in range(nt):
                        pz = piv[jl, c]
                        if pz != c:
                            tmp = dy[c]
                            dy[c] = dy[pz]
                            dy[pz] = tmp
                    for c in range(nt):
                        for z in range(c + 1, nt):
                            dy[z] -= J[jl, z, c] * dy[c]
                    for c in range(nt - 1, -1, -1):
                        sz = dy[c]
                        for z in range(c + 1, nt):
                            sz -= J[jl, c, z] * dy[z]
                        dy[c] = sz / J[jl, c, c]
                    step = 0.0
                    for z in range(nt):
                        if abs(dy[z]) > step:
                            step = abs(dy[z])
                    if step < LOOP_TOL:
                        clipped = False
                        for z in range(nt):
                            b = loop_tear[t0 + z]
                            y = v[out_net[b], ln]
                            dem[b, ln] = y
                            if abs(y) > MU:
                                v[out_net[b], ln] = _clip(y)
                                clipped = True
                        if clipped or stale[ln] or commit:
                            phase[ln] = FINAL     # settle the body on the final (clipped) tears
                        else:
                            more = False
                    elif it[ln] == LOOP_MAXIT:
                        status[ln] = LOOP_DIVERGED
                        info[ln] = j
                        more = False
                    elif not fresh[ln] and (it[ln] == LOOP_CHORD or step > LOOP_STALE):
                        phase[ln] = FD            # an old Jacobian, slow or stale: find it afresh
                        col[ln] = 0
                        o = out_net[loop_tear[t0]]
                        yp[ln] = v[o, ln]
                        v[o, ln] = yp[ln] + LOOP_FD
                    else:
                        for z in range(nt):
                            v[out_net[loop_tear[t0 + z]], ln] += dy[z]
                        phase[ln] = ITER
                if more:
                    again = True
                    slot[ln] = 1 if phase[ln] == FD or phase[ln] == FINAL else 0
                    settles[ln] = commit and phase[ln] == FINAL
                else:
                    solving[ln] = False
                    settles[ln] = False
            if again:
                pc = body_pc
                pf = body_pf
            else:
                for ln in range(L):
                    settles[ln] = True


@njit(cache=True, inline="always")
def _tableau_sum(out, x, K, w, n, dt):
    """out = x + dt * sum_l w[l] K[l] over the first n stages (zero weights skipped), every state and lane, in the
    kernel's order: a stage's state (w: the tableau's row of A) or the step's end (w: its b)."""
    for s in range(x.shape[0]):
        for ln in range(x.shape[1]):
            out[s, ln] = 0.0
    for k in range(n):
        c = w[k]
        if c != 0.0:
            for s in range(x.shape[0]):
                for ln in range(x.shape[1]):
                    out[s, ln] += c * K[k, s, ln]
    for s in range(x.shape[0]):
        for ln in range(x.shape[1]):
            out[s, ln] = x[s, ln] + dt * out[s, ln]


@njit(cache=True, nogil=True, error_model="numpy")
def run(lr, n0, n1, final, t0, dt, halt):
    """Advance every lane of ``lr`` (:func:`pack`) over steps n0 .. n1 (and commit n1 too when ``final``).

    :func:`arrow_analog.kernel.run`, lane by lane where a lane's path is its own
    (mode switches, the overload latch, the recorder) and every lane at once
    elsewhere.  A lane that stops keeps what it had (:func:`_stop`); the
    others go on.  Returns how many lanes are still running.  Released from
    the GIL: groups of lanes on threads run at once.
    """
    a = lr.arrays
    A, B, C = lr.tableau
    x, xraw, mode, mem, ic = lr.state
    ev_n, ev_s, ev_mode, ev_count, ev = lr.events
    every, rec_idx, rec_t, rec, row = lr.recorder
    ov_first, ov_peak, ov_steps = lr.latch
    v, dem, K, xs, acc, ws, _at, _seg, fresh, bad = lr.work
    status = lr.lanes.status
    par = lr.par
    ns = B.shape[0]
    nx = x.shape[0]
    L = v.shape[1]
    for n in range(n0, n1 + 1):
        if n == n1 and not final:
            break
        t = t0 + n * dt
        for j in range(ns):
            commit = j == 0
            if commit:
                for ln in range(L):
                    while ev[ln] < ev_count[ln] and ev_n[ln, ev[ln]] <= n:
                        e = ev[ln]
                        if ev_s[ln, e] < 0:
                            for s in range(nx):
                                mode[s, ln] = ev_mode[ln, e]
                        else:
                            mode[ev_s[ln, e], ln] = ev_mode[ln, e]
                        ev[ln] += 1
                for q in range(a.integ.shape[0]):
                    s = a.st[a.integ[q]]
                    for ln in range(L):
                        if mode[s, ln] == MODE_IC:
                            x[s, ln] = ic[s, ln]
                            xraw[s, ln] = ic[s, ln]
                for s in range(nx):
                    for ln in range(L):
                        xs[s, ln] = x[s, ln]
            else:
                _tableau_sum(xs, x, K, A[j], j, dt)
            # -- the evaluation at (t + C[j] dt, xs) --
            for q in range(a.integ.shape[0]):
                i = a.integ[q]
                o, s = a.out[i], a.st[i]
                for ln in range(L):
                    v[o, ln] = _clip(xs[s, ln])
            for q in range(a.servos.shape[0]):
                i = a.servos[q]
                o, s, p = a.out[i], a.st[i], a.p0[i]
                for ln in range(L):
                    pos = xs[s, ln]
                    if pos < par[p + SERVO_LO, ln]:
                        pos = par[p + SERVO_LO, ln]
                    elif pos > par[p + SERVO_HI, ln]:
                        pos = par[p + SERVO_HI, ln]
                    v[o, ln] = pos
            rp = a.commit_run if commit else a.stage_run
            _records(lr, rp[0], rp[1], rp[2], t + C[j] * dt, commit)
            for ln in range(L):             # a loop that failed in a lane stops it here, as it stops a run
                if (status[ln] == LOOP_DIVERGED or status[ln] == LOOP_SINGULAR) and lr.lanes.n_at[ln] == -1:
                    _stop(lr, ln, status[ln], n, t)
            n_int = a.integ.shape[0]
            for q in range(n_int + a.servos.shape[0]):     # the integrators', then the servos' derivatives
                i = a.integ[q] if q < n_int else a.servos[q - n_int]
                s = a.st[i]
                k0, k1 = a.in0[i], a.in1[i]      # the kernel's _wsum of the block's inputs, every lane at once
                if k1 == k0:
                    for ln in range(L):
                        acc[ln] = 0.0
                else:
                    g = a.in_gain[k0]
                    net = a.in_net[k0]
                    for ln in range(L):
                        acc[ln] = 0.0 + g * v[net, ln]
                for k in range(k0 + 1, k1):
                    g = a.in_gain[k]
                    net = a.in_net[k]
                    for ln in range(L):
                        acc[ln] += g * v[net, ln]
                if q >= n_int:
                    p = a.p0[i]
                    for ln in range(L):
                        wn = par[p + SERVO_WN, ln]
                        lo = par[p + SERVO_LO, ln]
                        hi = par[p + SERVO_HI, ln]
                        cmd = _between(acc[ln], lo, hi)
                        rate = xs[s + 1, ln]
                        lim = par[p + SERVO_RATE, ln]
                        if lim > 0.0:
                            if rate > lim:
                                rate = lim
                            elif rate < -lim:
                                rate = -lim
                        if (xs[s, ln] >= hi and rate > 0.0) or (xs[s, ln] <= lo and rate < 0.0):
                            rate = 0.0
                        K[j, s, ln] = rate
                        K[j, s + 1, ln] = wn * wn * (cmd - xs[s, ln]) - 2.0 * par[p + SERVO_ZETA, ln] * wn * xs[s + 1, ln]
                        if commit:               # its command, against the shaft's end (the latch's)
                            dem[i, ln] = acc[ln]
                    continue
                ctl = a.aux[i]
                for ln in range(L):
                    m = mode[s, ln]
                    if ctl >= 0 and v[ctl, ln] > 0.0:
                        m = a.aux2[i]
                    if m != MODE_OP:
                        K[j, s, ln] = 0.0
                        continue
                    rr = -acc[ln]
                    if (xs[s, ln] >= MU and rr > 0.0) or (xs[s, ln] <= -MU and rr < 0.0):
                        rr = 0.0
                    K[j, s, ln] = rr
            if not commit:
                continue
            # -- the commit's overload latch and recording: in each lane, the kernel's, in its order --
            for q in range(a.integ.shape[0]):
                i = a.integ[q]
                s = a.st[i]
                ctl = a.aux[i]
                for ln in range(L):
                    d = abs(xraw[s, ln])
                    if d <= MU and mode[s, ln] == MODE_OP and abs(x[s, ln]) >= MU:
                        rr = 0.0                 # the kernel's -_wsum: is the limit holding it against its input?
                        for k in range(a.in0[i], a.in1[i]):
                            rr += a.in_gain[k] * v[a.in_net[k], ln]
                        rr = -rr
                        if (x[s, ln] >= MU and rr > 0.0) or (x[s, ln] <= -MU and rr < 0.0):
                            d = HELD_DEMAND
                    dem[i, ln] = d
                    if ctl >= 0 and a.aux2[i] == MODE_IC and v[ctl, ln] > 0.0:
                        x[s, ln] = ic[s, ln]
            for ln in range(L):
                fresh[ln] = False
                bad[ln] = -1 if status[ln] == RUNNING else -2      # -2: a stopped lane, not latched
            for q in range(a.watch.shape[0]):
                i = a.watch[q]
                w = a.watch_kind[q]
                first_tap = 0.0
                last_tap = 0.0
                if w == WATCH_TAPS:
                    k = a.aux[i]
                    first_tap = a.tab_x[k]
                    last_tap = a.tab_x[k + a.aux2[i] - 1]
                for ln in range(L):
                    if bad[ln] != -1:
                        continue
                    dq = dem[i, ln]
                    d = abs(dq)
                    if w == WATCH_TAPS:
                        over = dq < first_tap or dq > last_tap
                    else:
                        over = d > MU
                    if over:
                        if d == math.inf:
                            bad[ln] = i
                            continue
                        if ov_first[q, ln] < 0.0:
                            ov_first[q, ln] = t
                            fresh[ln] = True
                        if w == WATCH_INTEGRATOR and d < HELD_BAND:
                            d = MU
                        if d > ov_peak[q, ln]:
                            ov_peak[q, ln] = d
                        ov_steps[q, ln] += 1
                    elif d != d:
                        bad[ln] = i
            for ln in range(L):
                if bad[ln] == -2:
                    continue
                if bad[ln] >= 0:
                    _stop(lr, ln, NONFINITE, n, t)
                    lr.lanes.info[ln] = bad[ln]
                    continue
                if n % every == 0:
                    wr = row[ln]
                    if wr < rec_t.shape[1]:
                        rec_t[ln, wr] = t
                        for k in range(rec_idx.shape[0]):
                            rec[ln, wr, k] = v[rec_idx[k], ln]
                        row[ln] = wr + 1
                if halt and fresh[ln]:
                    _stop(lr, ln, HALTED, n, t)
            if n == n1:
                break
        if n == n1:
            break
        _tableau_sum(xs, x, K, B, ns, dt)
        for s in range(nx):
            for ln in range(L):
                x[s, ln] = xs[s, ln]
        for q in range(a.integ.shape[0]):
            s = a.st[a.integ[q]]
            for ln in range(L):
                xraw[s, ln] = x[s, ln]
                if x[s, ln] > MU:
                    x[s, ln] = MU
                elif x[s, ln] < -MU:
                    x[s, ln] = -MU
    live = 0
    for ln in range(L):
        if status[ln] == RUNNING:
            live += 1
    return live
