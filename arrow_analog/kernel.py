"""The fixed-step kernel: numba-compiled, over the flat arrays of a :class:`~arrow_analog.program.Program`.

One evaluation settles every net at an instant: stateful outputs from the
state, then the patch program's records in settling order (a loop's body
run again and again by its closing record until its high-gain amplifiers
are solved), then the derivatives of the integrators and servos.
:func:`run` steps it with an explicit Runge–Kutta tableau (``A``, ``b``,
``c``), one evaluation per stage; the first stage of each step is also the
step's *commit*: it settles the whole patch and is what is recorded, what
latches overloads and what advances relays with hysteresis.  The other
stages settle only what the derivatives need.

What a step costs is mostly what it reads, plus one thing that does not
show in the source: numba takes an atomic reference count on every array
passed to a call, inlined or not, each time the call is made (with
``NUMBA_DEBUG_NRT=1`` they can be counted; about 90 a step remain on the
benchmark patch).  So the hot path passes few arrays: the evaluation is
written once in :func:`run`'s stage loop, not called; the records
interpreter (inlined there) is given only the arrays it reads; and a loop is
solved inside the interpreter rather than by a call per pass.

:func:`run` is the step loop of both engines: given a patch's generated
evaluation (:mod:`arrow_analog.codegen`, a compiled function of the
signature :data:`EVALUATE`, taking raw pointers, which no reference count
touches), it calls that where the interpreter would run the records, and
does everything else itself.

Compiled with ``cache=True`` and without fastmath, so that
:mod:`arrow_analog.oracle` (the same functions run as plain Python) gives
bit-identical results.

The boundary is narrow: :func:`prepare` gathers everything a run reads and
writes into one :class:`PreparedRun` of named groups (state, events,
recorder, overload latch, work space), and :func:`run` takes it and the
steps to make.  It is called once per chunk of steps, so the tuple costs
nothing per step.  Status codes returned by :func:`run`: ``OK``, ``HALTED``
(first overload, when asked), ``LOOP_DIVERGED`` and ``LOOP_SINGULAR`` (the
workspace's ``info[0]`` holds the loop), and ``NONFINITE`` (a watched
block's demand, command or wiper was NaN or infinite at a commit: ``info[0]`` holds the block, and the
commit's nets are left in ``v`` for the machine to find where it began).
"""
from __future__ import annotations

import math
from collections import namedtuple

import numpy as np


def _numba_without_all_of_scipy_linalg() -> bool:
    """Have numba load its array lowering (``numba.np.arraymath``) now, its BLAS probe reading only the two
    modules of scipy.linalg it looks for, not the whole package (0.3 s of a process's start-up, for linear
    algebra that no kernel does); True if it was so loaded.

    The probe (``numba.np.arraymath._check_blas``, run as that module is imported, at numba's first
    compile or cache load) imports ``scipy.linalg.cython_blas``, and with it ``scipy/linalg/__init__.py``.
    Here, while the probe runs, a bare module with the package's path stands in for ``scipy.linalg``:
    ``cython_blas`` and ``cython_lapack`` load from it as they would, and numba finds its BLAS as before.
    The stand-in is taken away after, and they with it (an extension module is loaded once a process:
    imported again, it is the same module), so a later ``import scipy.linalg`` is the whole package, its
    submodules on it, as ever.
    Where numba's lowering or scipy.linalg is in already, scipy is not installed, or another thread runs
    (an import of its own could see the stand-in), numba is left to load as it does; where the probe
    failed on the stand-in (a scipy whose BLAS module needs more of its package), it is run again on
    the whole package, so that numba finds what it would have found.
    """
    import importlib
    import os
    import sys
    import threading
    import types as _types

    if "numba.np.arraymath" in sys.modules or "scipy.linalg" in sys.modules or threading.active_count() > 1:
        return False
    try:
        import scipy
    except ImportError:
        return False
    stand_in = _types.ModuleType("scipy.linalg", "stands in for scipy.linalg while numba probes its BLAS")
    stand_in.__path__ = [os.path.join(os.path.dirname(scipy.__file__), "linalg")]
    sys.modules["scipy.linalg"] = stand_in
    try:
        arraymath = importlib.import_module("numba.np.arraymath")      # its import is its BLAS probe
    except ImportError:               # a numba without it: left to load as it does
        return False
    finally:
        if sys.modules.get("scipy.linalg") is stand_in:
            del sys.modules["scipy.linalg"]
            for name in [m for m in sys.modules if m.startswith("scipy.linalg.")]:
                del sys.modules[name]     # imported again, they are the same modules, set on the whole package
        if vars(scipy).get("linalg") is stand_in:
            del scipy.linalg
    if getattr(arraymath, "_HAVE_BLAS", True) is False:     # a scipy whose BLAS needs more of its package:
        arraymath._HAVE_BLAS = arraymath._check_blas()      # numba's probe again, on the whole of it
        return False
    return True


if __name__ == "arrow_analog.pure_kernel":     # this file read as plain Python by arrow_analog.oracle: no numba
    from .oracle import intrinsic, njit, types
else:
    _numba_without_all_of_scipy_linalg()
    from numba import njit, types
    from numba.extending import intrinsic

from .elements import (CARD, CARD_BETA, DEADZONE, DEADZONE_D, DIODE, DIODE_BIAS, DIODE_FORWARD, HIGHGAIN,
                       HIGHGAIN_GAIN, INPUT, INPUT_AMPLITUDE, INPUT_FREQ_HZ, INPUT_OFFSET, INPUT_PHASE_DEG,
                       INPUT_SINE_OFFSET, LIMITER, LIMITER_HI, LIMITER_LO, LOOP_MAXIT, LOOP_TOL, MACHINE_UNIT,
                       MODE_IC, MODE_OP, MULTIPLIER, MULTIPLIER_K, POT, POT_FRACTION, RELAY, RELAY_HYSTERESIS,
                       RESOLVER, RESOLVER_DEG_PER_VOLT, SERVO, SERVO_HI, SERVO_LO, SERVO_RATE, SERVO_WN,
                       SERVO_ZETA, SUMMER, WATCH_INTEGRATOR, WATCH_TAPS)
from .program import HDR, HDR_AUX, HDR_AUX2, HDR_BLOCK, HDR_OUT, HDR_P0, LOOP_CLOSE, LOOP_OPEN, NONE

OK, HALTED, LOOP_DIVERGED, LOOP_SINGULAR, NONFINITE = 0, 1, 2, 3, 4
MU = MACHINE_UNIT
LOOP_CHORD = 3        # chord iterations on a loop's last Jacobian before it is found afresh
LOOP_FD = 1e-3        # V: finite-difference step for the loop Jacobian
LOOP_STALE = MU       # V: a chord step larger than this on an old Jacobian is not taken: the Jacobian is stale
BASE, FD, ITER, FINAL = 0, 1, 2, 3    # what the last pass of a loop's body was
DEG = math.pi / 180.0
#: the demand recorded for an integrator the limit holds against its input: just past the machine unit
HELD_DEMAND = MU + 1e-9
#: demands this close past the limit are an integrator held there (its peak is then the limit itself)
HELD_BAND = MU + 1e-6
# unsigned offsets into the patch program (so that its indices stay unsigned)
U1, U2, U8, UHDR = np.uint64(1), np.uint64(2), np.uint32(8), np.uint64(HDR)
H_OUT, H_P0, H_BLOCK = np.uint64(HDR_OUT), np.uint64(HDR_P0), np.uint64(HDR_BLOCK)
H_AUX, H_AUX2 = np.uint64(HDR_AUX), np.uint64(HDR_AUX2)


@intrinsic
def _ptr(typingctx, arr):
    """An array's data pointer, holding no reference (an ``arr.ctypes`` passed to a call is counted at each call)."""
    def codegen(context, builder, signature, args):
        return context.make_array(signature.args[0])(context, builder, args[0]).data
    return types.CPointer(arr.dtype)(arr), codegen


_P8, _PI, _PU = types.CPointer(types.float64), types.CPointer(types.int64), types.CPointer(types.uint32)
#: what a generated evaluation takes, in order (:func:`run` passes them): the run's arrays as raw pointers --
#: nets, parameters, record gains, integrator/servo input gains, relay memories, tables, the patch program,
#: the loop workspace (J, R, dy, info, piv, have), block outputs, loop tears, stage state, stage derivatives,
#: modes, demands, card wipers -- then the table length, the number of stages, t, the stage j, and the commit flag
EVALUATE_ARGS = (("v", _P8), ("par", _P8), ("gain", _P8), ("in_gain", _P8), ("mem", _P8), ("tab_x", _P8),
                 ("tab_y", _P8), ("code", _PU), ("J", _P8), ("R", _P8), ("dy", _P8), ("info", _PI), ("piv", _PI),
                 ("have", _PI), ("out_net", _PU), ("loop_tear", _PI), ("xs", _P8), ("K", _P8), ("mode", _PI),
                 ("dem", _P8), ("wiper", _PI),
                 ("ntab", types.int64), ("ns", types.int64), ("t", types.float64), ("j", types.int64),
                 ("cm", types.boolean))
#: a generated evaluation's signature: it returns a status (OK, LOOP_DIVERGED, LOOP_SINGULAR)
EVALUATE = types.int64(*[ty for _, ty in EVALUATE_ARGS])


@njit(cache=True, inline='always')
def _clip(e):
    if e > MU:
        return MU
    if e < -MU:
        return -MU
    return e


@njit(cache=True, inline='always')
def _between(e, lo, hi):
    if e < lo:
        return lo
    if e > hi:
        return hi
    return e


@njit(cache=True, inline='always')
def _servo_command(a, i, v):
    """A servo's command: the sum of its inputs, within its shaft stops."""
    p = a.p0[i]
    return _between(_wsum(a, i, v), a.par[p + SERVO_LO], a.par[p + SERVO_HI])


@njit(cache=True, inline='always')
def _interp(tx, ty, s, n, u):
    """Piecewise-linear through (tx, ty)[s:s+n] at u, clamped; exact at the taps.

    At a repeated x (a jump) the later point holds from that x on, the first
    point's x included (a step at t = 0 is the new value at t = 0).
    """
    if u < tx[s]:
        return ty[s]
    last = s + n - U1
    if u >= tx[last]:
        return ty[last]
    j = s
    while tx[j + 1] <= u:
        j += 1
    return ty[j] + (ty[j + 1] - ty[j]) * (u - tx[j]) / (tx[j + 1] - tx[j])


@njit(cache=True, inline='always')
def _wsum(a, i, v):
    s = 0.0
    for k in range(a.in0[i], a.in1[i]):
        s += a.in_gain[k] * v[a.in_net[k]]
    return s


@njit(cache=True, inline="always")
def _perturb(out, loop_tear, k, v):
    """Raise tear ``loop_tear[k]`` by LOOP_FD for a Jacobian column; returns its value before."""
    o = out[loop_tear[k]]
    y = v[o]
    v[o] = y + LOOP_FD
    return y


@njit(cache=True, inline="always")
def _chord_step(j, n, ws):
    """dy = -J^-1 R[0] for loop j (its last factored Jacobian); returns max |dy|."""
    J, R, dy, piv = ws[0], ws[1], ws[2], ws[4]
    for r in range(n):
        dy[r] = -R[0, r]
    _lu_solve(J, j, n, piv, dy)
    step = 0.0
    for q in range(n):
        if abs(dy[q]) > step:
            step = abs(dy[q])
    return step


@njit(cache=True, inline="always")
def _run_records(code, gain, par, tab_x, tab_y, out_net, lt0, loop_tear, pc, pc1, pf, t, v, dem, mem, commit, ws):
    """Run the patch program ``code[pc:pc1]`` at time t, writing output nets in v. Returns a status.

    Each record is ``op | n << 8, out, p0, block, aux, aux2`` and then its n
    input nets; the gains of summing inputs follow in ``gain`` from ``pf`` on.  The
    records lie in the order the blocks settle, so the kernel reads them
    straight through.  It takes the program's arrays one by one, not as the
    :class:`~arrow_analog.program.Arrays` tuple: each array passed costs a
    reference count at every evaluation, so it is given only those it reads.

    A loop lies between a LOOP_OPEN and a LOOP_CLOSE record (``aux`` = the
    loop's number j).  Each pass of its body leaves the high-gain
    amplifiers' residuals ``y/G + sum(N E)`` in ``R[slot]``; LOOP_CLOSE
    decides, from them, whether to run the body again, and jumps back if so.
    It solves by chord iteration on the loop's last Jacobian (``ws``); a
    Jacobian is found by finite differences, one pass per tear, when the
    loop has none yet or LOOP_CHORD iterations on an old one have not
    settled it.  The passes between are made with ``commit`` off; at a
    commit (and whenever the last pass was not at the final tears) one more
    pass settles the body with it.  The loop's state lives in locals here, so
    that solving a loop makes no call.
    """
    J, R, dy, info, piv, have = ws
    cm = commit                 # the commit flag of the records being run
    slot = 0                    # which row of R a pass's residuals go to
    r = 0
    j = 0                       # the loop being solved, and its state:
    phase = BASE
    it = 0
    col = 0
    yp = 0.0
    fresh = False               # its Jacobian was found in this solve
    stale = False               # the body's nets are those of a perturbed pass
    pc = np.uint64(pc)          # unsigned: an index that cannot be negative needs no wrap-around code
    pc1 = np.uint64(pc1)
    pf = np.uint64(pf)
    body_pc = pc
    body_pf = pf
    while pc < pc1:
        rec = pc                                # the record: its header, then its n input nets from q on
        w = code[rec]
        op = w & 255
        n = w >> U8
        out = code[rec + H_OUT]
        p = code[rec + H_P0]
        q = rec + UHDR
        pc = q + n
        if op == SUMMER:
            s = 0.0
            for k in range(n):
                s += gain[pf + k] * v[code[q + k]]
            pf += n
            if cm:                              # overloads are read at the commit only
                dem[code[rec + H_BLOCK]] = -s
            v[out] = _clip(-s)
        elif op == POT:
            v[out] = par[p + POT_FRACTION] * v[code[q]]
        elif op == MULTIPLIER:
            e = par[p + MULTIPLIER_K] * v[code[q]] * v[code[q + U1]] / MU
            if cm:
                dem[code[rec + H_BLOCK]] = e
            v[out] = _clip(e)
        elif op == CARD:
            u = v[code[q + U1]]                 # the wiper: the shaft's position
            if cm:
                dem[code[rec + H_BLOCK]] = u
            f = _interp(tab_x, tab_y, code[rec + H_AUX], code[rec + H_AUX2], u)
            beta = par[p + CARD_BETA]
            if beta > 0.0:
                m = abs(f)
                f = f / (1.0 + m * (1.0 - m) / beta)
            v[out] = f * v[code[q]]
        elif op == SERVO:                       # ideal follower
            s = 0.0
            for k in range(n):
                s += gain[pf + k] * v[code[q + k]]
            pf += n
            if cm:                              # the command, against the shaft's end
                dem[code[rec + H_BLOCK]] = s
            v[out] = _between(s, par[p + SERVO_LO], par[p + SERVO_HI])
        elif op == RELAY:
            e1 = v[code[q]]
            h = par[p + RELAY_HYSTERESIS]
            if h > 0.0:
                i = code[rec + H_BLOCK]
                on = mem[i]
                if e1 > 0.5 * h:
                    on = 1.0
                elif e1 < -0.5 * h:
                    on = 0.0
                if cm:
                    mem[i] = on
            else:
                on = 1.0 if e1 > 0.0 else 0.0
            v[out] = v[code[q + U2]] if on > 0.5 else v[code[q + U1]]
        elif op == LIMITER:
            v[out] = _between(v[code[q]], par[p + LIMITER_LO], par[p + LIMITER_HI])
        elif op == DEADZONE:
            e = v[code[q]]
            d = par[p + DEADZONE_D]
            if e > d:
                v[out] = e - d
            elif e < -d:
                v[out] = e + d
            else:
                v[out] = 0.0
        elif op == DIODE:
            e = v[code[q]] - par[p + DIODE_BIAS]
            if par[p + DIODE_FORWARD] > 0.5:
                v[out] = e if e > 0.0 else 0.0
            else:
                v[out] = e if e < 0.0 else 0.0
        elif op == RESOLVER:
            th = v[code[q + U2]] * par[p + RESOLVER_DEG_PER_VOLT] * DEG
            x = v[code[q]]
            y = v[code[q + U1]]
            c = math.cos(th)
            sn = math.sin(th)
            v[out] = x * c - y * sn
            v[code[rec + H_AUX]] = x * sn + y * c
        elif op == INPUT:
            if code[rec + H_AUX] != NONE:
                v[out] = par[p + INPUT_OFFSET] + _interp(tab_x, tab_y, code[rec + H_AUX], code[rec + H_AUX2], t)
            else:
                v[out] = (par[p + INPUT_OFFSET]
                          + par[p + INPUT_AMPLITUDE] * math.sin(2.0 * math.pi * par[p + INPUT_FREQ_HZ] * t
                                                                + par[p + INPUT_PHASE_DEG] * DEG)
                          + par[p + INPUT_SINE_OFFSET])
        elif op == HIGHGAIN:
            s = 0.0
            for k in range(n):
                s += gain[pf + k] * v[code[q + k]]
            pf += n
            R[slot, r] = v[out] / par[p + HIGHGAIN_GAIN] + s
            r += 1
        elif op == LOOP_OPEN:
            j = code[rec + H_AUX]
            body_pc = pc
            body_pf = pf
            phase = BASE
            it = 0
            fresh = False
            stale = False
            slot = 0
            r = 0
            cm = False
        elif op == LOOP_CLOSE:
            r = 0
            t0 = lt0[j]
            nt = lt0[j + 1] - t0
            again = True
            if phase == FINAL:
                again = False
            else:
                chord = True
                if phase == FD:                  # column col of the Jacobian
                    for z in range(nt):
                        J[j, z, col] = (R[1, z] - R[0, z]) / LOOP_FD
                    v[out_net[loop_tear[t0 + col]]] = yp
                    col += 1
                    if col < nt:
                        yp = _perturb(out_net, loop_tear, t0 + col, v)
                        chord = False
                    else:
                        if not _factor(J, j, nt, piv):
                            info[0] = j
                            return LOOP_SINGULAR
                        have[j] = 1
                        fresh = True
                        stale = True
                elif phase == ITER:
                    stale = False
                    it += 1
                elif have[j] == 0:               # BASE, and no Jacobian yet
                    phase = FD
                    col = 0
                    yp = _perturb(out_net, loop_tear, t0, v)
                    chord = False
                if chord:
                    step = _chord_step(j, nt, ws)
                    if step < LOOP_TOL:
                        clipped = False
                        for z in range(nt):
                            b = loop_tear[t0 + z]
                            y = v[out_net[b]]
                            dem[b] = y
                            if abs(y) > MU:
                                v[out_net[b]] = _clip(y)
                                clipped = True
                        if clipped or stale or commit:
                            phase = FINAL        # settle the body on the final (clipped) tears
                        else:
                            again = False
                    elif it == LOOP_MAXIT:
                        info[0] = j
                        return LOOP_DIVERGED
                    elif not fresh and (it == LOOP_CHORD or step > LOOP_STALE):
                        # an old Jacobian, slow (or asking a step beyond the machine unit: it was found
                        # where the loop's gain was other, a division loop at V = 0, say): find it afresh
                        phase = FD
                        col = 0
                        yp = _perturb(out_net, loop_tear, t0, v)
                    else:
                        for z in range(nt):
                            v[out_net[loop_tear[t0 + z]]] += dy[z]
                        phase = ITER
            if again:
                pc = body_pc
                pf = body_pf
                slot = 1 if phase == FD or phase == FINAL else 0
                cm = commit and phase == FINAL
            else:
                cm = commit
    return OK


@njit(cache=True, inline="always")
def _factor(J, j, n, piv):
    """J[j, :n, :n] becomes its LU factors in place (partial pivoting, rows swapped as ``piv[j]``); False if singular."""
    for c in range(n):
        p = c
        for r in range(c + 1, n):
            if abs(J[j, r, c]) > abs(J[j, p, c]):
                p = r
        piv[j, c] = p
        if J[j, p, c] == 0.0:
            return False
        if p != c:
            for q in range(n):
                tmp = J[j, c, q]
                J[j, c, q] = J[j, p, q]
                J[j, p, q] = tmp
        for r in range(c + 1, n):
            f = J[j, r, c] / J[j, c, c]
            J[j, r, c] = f
            for q in range(c + 1, n):
                J[j, r, q] -= f * J[j, c, q]
    return True


@njit(cache=True, inline="always")
def _lu_solve(J, j, n, piv, b):
    """b := J[j]^-1 b, from the factors :func:`_factor` left in J (no allocation)."""
    for c in range(n):
        p = piv[j, c]
        if p != c:
            tmp = b[c]
            b[c] = b[p]
            b[p] = tmp
    for c in range(n):
        for r in range(c + 1, n):
            b[r] -= J[j, r, c] * b[c]
    for c in range(n - 1, -1, -1):
        s = b[c]
        for q in range(c + 1, n):
            s -= J[j, c, q] * b[q]
        b[c] = s / J[j, c, c]


@njit(cache=True, nogil=True)
def run(r, n0, n1, final, t0, dt, halt, evaluate=None):
    """Advance the prepared run ``r`` (:func:`prepare`) over steps n0 .. n1 (and commit step n1 too when ``final``).

    Returns (status, last n).  Each stage j of a step is one *evaluation*: it
    settles every net at (t + C[j] dt, state) and writes the state
    derivatives in K[j]: stateful outputs from the state, the patch
    program's records, the integrators' and servos' derivatives.  Stage 0 is
    the commit (mode switches due and IC resets before it; overload latch
    and recording after it).  The evaluation is written once, here, not
    called: a call would take a reference to each of its arrays at every
    stage.

    Every array of ``r`` is updated in place, so that a run may be split into
    chunks with bit-identical results.  A run of n0 = n1 = 0 with ``final``
    is one commit: :meth:`Machine.settle` uses it (with the ICs equal to the
    state, so that IC mode holds the state).

    ``evaluate``: None for the records interpreter (written in here), or a
    patch's generated evaluation (:mod:`arrow_analog.codegen`), a compiled
    function of the signature :data:`EVALUATE`, which does what the
    interpreter's evaluation does (the same nets, demands, relay memories and
    derivatives, bit for bit).  Everything else -- mode switches, IC resets,
    the stages, the overload latch, the recorder, the state update -- is this
    one step loop for both.  numba compiles it once per kind of ``evaluate``
    (none, or a function of that signature), not per patch.  Released from
    the GIL, so that runs on threads run at once (:meth:`Machine.run_batch`).
    """
    a = r.arrays
    A, B, C = r.tableau
    x, xraw, mode, mem, ic = r.state
    ev_n, ev_s, ev_mode, ev = r.events
    every, rec_idx, rec_t, rec, row = r.recorder
    ov_first, ov_peak, ov_steps, span = r.latch
    v, dem, K, xs, ws, err = r.work
    ns = B.shape[0]
    nx = x.shape[0]
    if evaluate is not None:                     # what a generated evaluation reads and writes, as raw pointers
        J, R, dy, info, piv, have = ws
        wiper = np.zeros(a.op.shape[0], dtype=np.int64)      # each card's last segment: where its search starts
        p_v, p_par, p_gain, p_in_gain, p_mem = _ptr(v), _ptr(a.par), _ptr(a.gain), _ptr(a.in_gain), _ptr(mem)
        p_tx, p_ty, p_code, p_out, p_tear = _ptr(a.tab_x), _ptr(a.tab_y), _ptr(a.code), _ptr(a.out), _ptr(a.loop_tear)
        p_J, p_R, p_dy, p_info, p_piv, p_have = _ptr(J), _ptr(R), _ptr(dy), _ptr(info), _ptr(piv), _ptr(have)
        p_xs, p_K, p_mode, p_dem, p_wiper = _ptr(xs), _ptr(K), _ptr(mode), _ptr(dem), _ptr(wiper)
    for n in range(n0, n1 + 1):
        if n == n1 and not final:
            return OK, n
        t = t0 + n * dt
        for j in range(ns):
            commit = j == 0
            if commit:                           # mode switches due, IC resets
                while ev[0] < ev_n.shape[0] and ev_n[ev[0]] <= n:
                    e = ev[0]
                    if ev_s[e] < 0:
                        for s in range(mode.shape[0]):
                            mode[s] = ev_mode[e]
                    else:
                        mode[ev_s[e]] = ev_mode[e]
                    ev[0] += 1
                for q in range(a.integ.shape[0]):
                    i = a.integ[q]
                    s = a.st[i]
                    if mode[s] == MODE_IC:
                        x[s] = ic[s]
                        xraw[s] = ic[s]
                for s in range(nx):
                    xs[s] = x[s]
            else:                                # xs = x + dt * sum_l A[j, l] K[l] (zero entries skipped)
                for s in range(nx):
                    xs[s] = 0.0
                for l in range(j):
                    c = A[j, l]
                    if c != 0.0:
                        for s in range(nx):
                            xs[s] += c * K[l, s]
                for s in range(nx):
                    xs[s] = x[s] + dt * xs[s]
            # -- the evaluation at (t + C[j] dt, xs) --
            if evaluate is None:                 # the records interpreter, inline
                for q in range(a.integ.shape[0]):
                    i = a.integ[q]
                    v[a.out[i]] = _clip(xs[a.st[i]])
                for q in range(a.servos.shape[0]):
                    i = a.servos[q]
                    pos = xs[a.st[i]]
                    p = a.p0[i]
                    if pos < a.par[p + SERVO_LO]:
                        pos = a.par[p + SERVO_LO]
                    elif pos > a.par[p + SERVO_HI]:
                        pos = a.par[p + SERVO_HI]
                    v[a.out[i]] = pos
                rp = a.commit_run if commit else a.stage_run    # the whole patch, or what the derivatives need
                status = _run_records(a.code, a.gain, a.par, a.tab_x, a.tab_y, a.out, a.lt0, a.loop_tear,
                                      rp[0], rp[1], rp[2], t + C[j] * dt, v, dem, mem, commit, ws)
                if status != OK:
                    err[0] = t
                    return status, n
                for q in range(a.integ.shape[0]):
                    i = a.integ[q]
                    s = a.st[i]
                    m = mode[s]
                    if a.aux[i] >= 0 and v[a.aux[i]] > 0.0:
                        m = a.aux2[i]
                    if m != MODE_OP:
                        K[j, s] = 0.0
                        continue
                    r = -_wsum(a, i, v)
                    if (xs[s] >= MU and r > 0.0) or (xs[s] <= -MU and r < 0.0):
                        r = 0.0                      # at the limit: no wind-up
                    K[j, s] = r
                for q in range(a.servos.shape[0]):
                    i = a.servos[q]
                    s = a.st[i]
                    p = a.p0[i]
                    wn = a.par[p + SERVO_WN]
                    cmd = _servo_command(a, i, v)
                    lo = a.par[p + SERVO_LO]
                    hi = a.par[p + SERVO_HI]
                    rate = xs[s + 1]
                    lim = a.par[p + SERVO_RATE]
                    if lim > 0.0:
                        if rate > lim:
                            rate = lim
                        elif rate < -lim:
                            rate = -lim
                    if (xs[s] >= hi and rate > 0.0) or (xs[s] <= lo and rate < 0.0):
                        rate = 0.0
                    K[j, s] = rate
                    K[j, s + 1] = wn * wn * (cmd - xs[s]) - 2.0 * a.par[p + SERVO_ZETA] * wn * xs[s + 1]
            else:                                # a generated evaluation (arrow_analog.codegen)
                status = evaluate(p_v, p_par, p_gain, p_in_gain, p_mem, p_tx, p_ty, p_code, p_J, p_R, p_dy,
                                  p_info, p_piv, p_have, p_out, p_tear, p_xs, p_K, p_mode, p_dem, p_wiper,
                                  a.tab_x.shape[0], ns, t + C[j] * dt, j, commit)
                if status != OK:
                    err[0] = t
                    return status, n
            if not commit:
                continue
            # -- the commit's overload latch and recording --
            for q in range(a.integ.shape[0]):
                i = a.integ[q]
                s = a.st[i]
                # an integrator is overloaded while the limit holds it against its input
                # (or the last step carried it past the limit): its demand is then > MU
                d = abs(xraw[s])
                if d <= MU and mode[s] == MODE_OP and abs(x[s]) >= MU:
                    r = -_wsum(a, i, v)
                    if (x[s] >= MU and r > 0.0) or (x[s] <= -MU and r < 0.0):
                        d = HELD_DEMAND
                dem[i] = d
                if a.aux[i] >= 0 and a.aux2[i] == MODE_IC and v[a.aux[i]] > 0.0:
                    x[s] = ic[s]                 # relay-controlled reset: takes effect for this step
            for q in range(a.servos.shape[0]):
                i = a.servos[q]
                dem[i] = _wsum(a, i, v)          # a servo's command, against the shaft's end
            fresh = False
            for q in range(a.watch.shape[0]):
                i = a.watch[q]
                if span[q, 0] <= dem[i] <= span[q, 1]:
                    continue                     # neither over nor NaN: what follows would do nothing
                d = abs(dem[i])
                w = a.watch_kind[q]
                if w == WATCH_TAPS:              # a card: its wiper off the taps
                    k = a.aux[i]
                    over = dem[i] < a.tab_x[k] or dem[i] > a.tab_x[k + a.aux2[i] - 1]
                else:
                    over = d > MU
                if over:
                    if d == math.inf:
                        ws[3][0] = i
                        err[0] = t
                        return NONFINITE, n
                    if ov_first[q] < 0.0:
                        ov_first[q] = t
                        fresh = True
                    if w == WATCH_INTEGRATOR and d < HELD_BAND:
                        d = MU                   # held at the limit: its peak is the limit
                    if d > ov_peak[q]:
                        ov_peak[q] = d
                    ov_steps[q] += 1
                elif d != d:                     # NaN: inf - inf in a summer, inf x 0 in a multiplier
                    ws[3][0] = i
                    err[0] = t
                    return NONFINITE, n
            if n % every == 0:
                w = row[0]
                if w < rec_t.shape[0]:
                    rec_t[w] = t
                    for k in range(rec_idx.shape[0]):
                        rec[w, k] = v[rec_idx[k]]
                    row[0] = w + 1
            if halt and fresh:
                return HALTED, n
            if n == n1:
                return OK, n
        for s in range(nx):                      # x += dt * sum_j B[j] K[j]
            xs[s] = 0.0
        for j in range(ns):
            c = B[j]
            if c != 0.0:
                for s in range(nx):
                    xs[s] += c * K[j, s]
        for s in range(nx):
            x[s] = x[s] + dt * xs[s]
        for q in range(a.integ.shape[0]):
            s = a.st[a.integ[q]]
            xraw[s] = x[s]
            if x[s] > MU:
                x[s] = MU
            elif x[s] < -MU:
                x[s] = -MU
    return OK, n1


#: a run's state: integrator and servo states (``xraw``: before clipping), modes, relay memories, ICs
State = namedtuple("State", ["x", "xraw", "mode", "mem", "ic"])
#: mode switches: at step ``n``, state ``state`` (-1: every integrator) goes to ``mode``; ``next[0]`` is the next due
Events = namedtuple("Events", ["n", "state", "mode", "next"])
#: what the recorder keeps: every ``every``-th commit, the nets ``nets``, into ``t`` and ``data`` up to ``row[0]``
Recorder = namedtuple("Recorder", ["every", "nets", "t", "data", "row"])
#: the overload latch, per watched block (amplifier, servo, card): time first overloaded (-1: never), peak |demand|,
#: steps overloaded; and its span (within it the latch has nothing to do: ±MU, a card's first to last tap)
Latch = namedtuple("Latch", ["first", "peak", "steps", "span"])
#: scratch: net voltages, demands, stage derivatives, stage state, loop workspace, the time of a failure
Work = namedtuple("Work", ["v", "dem", "K", "xs", "ws", "err"])
#: everything :func:`run` reads and writes, made by :func:`prepare`
PreparedRun = namedtuple("PreparedRun", ["arrays", "tableau", "state", "events", "recorder", "latch", "work"])


def workspace(arrays, n_nets: int, n_states: int, n_stages: int) -> Work:
    """The kernel's scratch arrays, for one machine.

    ``ws`` is (J, R, dy, info, piv, have): per loop its factored Jacobian,
    pivots and whether it has one; a loop pass's residuals; the chord step;
    and ``info[0]``, the loop that failed.
    """
    n_blocks = arrays.op.shape[0]
    ntear = 1
    nloop = max(1, arrays.lt0.shape[0] - 1)
    for j in range(arrays.lt0.shape[0] - 1):
        ntear = max(ntear, int(arrays.lt0[j + 1] - arrays.lt0[j]))
    ws = (np.zeros((nloop, ntear, ntear)), np.zeros((2, ntear)), np.zeros(ntear), np.zeros(1, dtype=np.int64),
          np.zeros((nloop, ntear), dtype=np.int64), np.zeros(nloop, dtype=np.int64))
    return Work(np.zeros(n_nets), np.zeros(n_blocks), np.zeros((n_stages, max(n_states, 1))),
                np.zeros(max(n_states, 1)), ws, np.zeros(1))


def _spans(arrays) -> np.ndarray:
    """Each watched block's span, ``(lo, hi)``: within it the latch has nothing to do (worked out once a run)."""
    span = np.empty((arrays.watch.shape[0], 2))
    span[:, 0], span[:, 1] = -MU, MU             # an amplifier's (or a servo's) demand: within the machine unit
    for q in np.nonzero(arrays.watch_kind == WATCH_TAPS)[0]:
        i = arrays.watch[q]                      # a card's wiper: on its taps
        span[q] = arrays.tab_x[arrays.aux[i]], arrays.tab_x[arrays.aux[i] + arrays.aux2[i] - 1]
    return span


def prepare(arrays, tableau, n_nets: int, x, ic, mode, events=None, record=(), n_rows: int = 1, every: int = 1,
            builtin=()) -> PreparedRun:
    """A run ready for :func:`run`: the arrays it reads and every array it writes, named and grouped.

    ``arrays`` are the program's (with the run's parameters); ``tableau`` a
    :class:`~arrow_analog.methods.Tableau`; ``x`` the state to start from and
    ``ic`` the ICs that IC mode holds; ``mode`` each state's mode; ``events``
    the ``(n, state, mode)`` arrays of mode switches; ``record`` the net
    indices to record into ``n_rows`` rows, one every ``every`` steps;
    ``builtin`` the ``(net index, volts)`` of the reference and ground.
    """
    work = workspace(arrays, n_nets, x.shape[0], tableau.stages)
    for i, volts in builtin:
        work.v[i] = volts
    none = np.zeros(0, dtype=np.int64)
    ev_n, ev_s, ev_mode = events if events is not None else (none, none, none)
    nets = np.asarray(record, dtype=np.int64)
    na = arrays.watch.shape[0]
    return PreparedRun(
        arrays=arrays,
        tableau=(tableau.A, tableau.b, tableau.c),
        state=State(x, x.copy(), mode, np.zeros(arrays.op.shape[0]), ic),
        events=Events(ev_n, ev_s, ev_mode, np.zeros(1, dtype=np.int64)),
        recorder=Recorder(int(every), nets, np.zeros(n_rows), np.zeros((n_rows, nets.shape[0])),
                          np.zeros(1, dtype=np.int64)),
        latch=Latch(np.full(na, -1.0), np.zeros(na), np.zeros(na, dtype=np.int64), _spans(arrays)),
        work=work,
    )
