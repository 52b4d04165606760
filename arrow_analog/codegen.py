"""The generated kernel: a patch program written out as numba source, one patch structure at a time.

The records interpreter (:mod:`arrow_analog.kernel`) reads the patch program
at every evaluation: it decodes each record's header, dispatches on its
opcode and fetches its nets from the program.  For a given patch all of that
is known before the run starts, so this module writes it out once:
:func:`generate` turns a :class:`~arrow_analog.program.Program` into the
source of a small Python module in which each record is one call of a
*record form*, its words written in as numbers, in the order the interpreter
runs them (``python -m arrow_analog.codegen PATCH --print`` shows one)::

    P.summer(v, dem, cm, 269, 128, P.acc3(0.0, v, 0.5, 269, -1.0, 92, 2.0, 89))
    P.pot(v, par, 168, 170, 454)

A record form (``P.summer``, ``P.pot``, ``P.card``, ...) is the
interpreter's branch for that opcode with the record's words as arguments,
compiled once (with an explicit signature, so that numba does not
specialise it on every constant) and inlined by LLVM into the generated
code.  Its float operations are the interpreter's, in its order: a summing
input's terms are added to ``0.0`` one by one, with the program's own gains
(written in as numbers);
a clip is the kernel's ``_clip``; a card's value is the kernel's formula on
the segment the kernel's ``_interp`` finds.  Nothing is compiled with
fastmath, so nothing reassociates, and the recordings, overloads and status
are the interpreter's to the bit (``tests/test_codegen.py``: every example,
a patch of every element kind, the Arrow).

What is written in, and what is read at run time:

* written in (the *structure*): the records, their order, nets, blocks,
  parameter slots, summing gains (fixed by the resistors when the patch is
  loaded) and places in the program; which records
  the derivative cone holds; the loops and their tears; the integrators,
  servos and amplifiers; and the function cards' tables (the card set's
  taps and fractions, patch content like the wiring);
* read at run time, from the run's arrays as the interpreter reads them:
  every parameter (``par``: pot settings, ICs, limits, relay hysteresis,
  loading, an input's offset and sine), each input's table and
  where it lies (its record's ``aux`` words: an input's points may change
  in number from run to run), the modes and the state.

The cache key is a hash of the generated source (with the versions of the
package, numba, numpy and Python, and this module's and the kernel's code),
so programs share a kernel exactly when nothing written into it differs: a
new pot setting, IC, relay threshold, input shape or input length is a new
run, not a new kernel.

Two things the interpreter does are done otherwise, with the same result:

* cards ganged on one shaft with the same taps share one search for the
  segment (the search reads only the taps and the shaft), started where the
  wiper last was;
* a record that reads nothing the state or time moves gives at every
  stage what it gave at the step's commit, so it runs at the commit only;
  and the records outside the derivative cone (read by no stage, reading
  nothing the cone settles after them) run after the derivatives, at the
  commit.

Each amplifier's demand is written in ``dem`` where the interpreter writes
it (a summer's or multiplier's at the commit, a tear's when its loop
settles); the overload latch, the NaN/infinity stop and the halt are the
step loop's, the one :func:`arrow_analog.kernel.run` of both engines.

How it is split, so that compiling stays bounded: numba's compile time grows
with a function's size, faster than linearly, and one function with the step
loop inside did not compile in ten minutes.  The stateful outputs, the
records and the derivatives are cut into *parts* of at most
:data:`PART_CALLS` calls each (a loop is never cut), each part an ``@njit``
function taking raw pointers; a ``@cfunc``, ``evaluate``, calls the parts in
order for one evaluation, taking what :data:`arrow_analog.kernel.EVALUATE`
names.  The step loop is the interpreter's own, :func:`arrow_analog.kernel.run`
(mode switches, IC resets, the Runge–Kutta stages, the overload latch, the
recorder, the state update): it does not depend on the patch, is compiled
once for every patch, and calls ``evaluate`` through a first-class function
pointer where the interpreter runs its records.  A patch costs only its
parts to compile, and loading it is one cached ``cfunc``.  Raw pointers
cross each call: numba counts a reference on every array (or
``arr.ctypes``) passed to a call, each time.

High-gain loops are solved as the interpreter solves them: the body's
records run in a ``while`` loop, closed by the interpreter's LOOP_CLOSE
logic (chord iteration on the loop's last Jacobian; :func:`_loop_jacobian`
when a Jacobian must be found).

Where kernels are cached: ``$ARROW_ANALOG_CACHE``, else
``$XDG_CACHE_HOME/arrow_analog``, else ``~/.cache/arrow_analog``; a folder
per key, holding the generated module and numba's compiled code beside it.
A second process imports the module and numba loads the compiled code.

Which engine runs (:func:`choose`, for ``Machine.run(engine="auto")``, the
default): the generated kernel when it is loaded or compiled in the cache;
otherwise the interpreter, and once a patch structure has kept the
interpreter busy for :data:`BACKGROUND_AFTER` seconds in this process, a
background process compiles its kernel into the cache for the runs after.
``engine="generated"`` compiles it now if it must.  If it cannot be generated
or compiled, the interpreter runs (a warning says why, for ``generated``);
``Recording.engine`` says which ran.

``python -m arrow_analog.codegen PATCH`` compiles a patch's kernel into the
cache ahead of its runs (``patches/arrow``: the kernel of every Arrow
scenario, whose inputs are the runs').
"""
from __future__ import annotations

import hashlib
import importlib.util
import math
import os
import re
import subprocess
import sys
import threading
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numba
import numpy as np
from numba import njit, types

from . import elements as E
from . import kernel, program as _program
from .kernel import DEG, LOOP_CHORD, LOOP_DIVERGED, LOOP_FD, LOOP_SINGULAR, MU, OK, _between, _chord_step, _clip, \
    _factor, _interp, _perturb
from .program import HDR, HDR_AUX, HDR_AUX2, HDR_BLOCK, HDR_OUT, HDR_P0, LOOP_CLOSE, LOOP_OPEN, NONE
from .resources import cache_root, code_digest

#: most calls of record forms in one generated part (a loop's body is never cut)
PART_CALLS = 60
#: seconds of interpreter time on one patch, in this process, after which ``auto`` compiles it in the background
BACKGROUND_AFTER = 2.0
#: the loop phases of the interpreter (kernel.BASE, FD, ITER, FINAL)
BASE, FD, ITER, FINAL = kernel.BASE, kernel.FD, kernel.ITER, kernel.FINAL


class CannotGenerate(Exception):
    """The patch program has something the generator does not write out (the interpreter runs it)."""


# =========================================================================== record forms
# Each is one branch of the records interpreter (kernel._run_records), or
# one piece of its step loop, with the record's words as arguments.  ``p``
# is the record's first parameter slot, as in the interpreter; a summing
# input's terms arrive already added (``s``, from the acc forms, which read
# the program's own gains).  They are compiled lazily, each with one explicit
# signature (numba would otherwise compile a new one for every constant it
# is called with), without reference counting (they allocate nothing), and
# LLVM inlines them into the generated parts.
#
# An amplifier's demand goes in ``dem`` as the interpreter puts it there (a
# summer's and a multiplier's at the commit -- ``cm``: in a loop's body, its
# final pass -- a tear's when its loop settles); the step loop latches it.

def _acc1(s, v, g0, a0):
    return s + g0 * v[a0]


def _acc2(s, v, g0, a0, g1, a1):
    return s + g0 * v[a0] + g1 * v[a1]


def _acc3(s, v, g0, a0, g1, a1, g2, a2):
    return s + g0 * v[a0] + g1 * v[a1] + g2 * v[a2]


def _acc4(s, v, g0, a0, g1, a1, g2, a2, g3, a3):
    return s + g0 * v[a0] + g1 * v[a1] + g2 * v[a2] + g3 * v[a3]


@njit(inline="always")
def _clip_demand(v, dem, cm, out, b, e):
    """v[out] = _clip(e); at the commit, block b's demand is e (the interpreter's summer and multiplier)."""
    if cm:
        dem[b] = e
    v[out] = _clip(e)


def _summer(v, dem, cm, out, b, s):
    _clip_demand(v, dem, cm, out, b, -s)


def _pot(v, par, out, a, p):
    v[out] = par[p + E.POT_FRACTION] * v[a]


def _multiplier(v, par, dem, cm, out, blk, a, b, p):
    _clip_demand(v, dem, cm, out, blk, par[p + E.MULTIPLIER_K] * v[a] * v[b] / MU)


def _segment(taps, s, n, u, wiper, i):
    """Where ``u`` lies on the taps ``taps[s:s+n]``, found as the kernel's ``_interp`` finds it.

    Returns (inside, j, u - taps[j], taps[j+1] - taps[j]): ``inside`` is False
    at or below the first tap (j = s) and at or above the last (j = s+n-1).
    The kernel scans from the first tap for the first segment j with
    ``taps[j+1] > u``; on taps that do not decrease, a walk from any other
    segment (down while ``taps[j] > u``, up while ``taps[j+1] <= u``) ends
    on that same j.  It starts where the card's wiper was last
    (``wiper[i]``), so it is mostly no walk at all.  All the cards ganged on
    one shaft with the same taps share one search: the search reads only
    the taps and the shaft.
    """
    if u < taps[s]:
        return False, s, 0.0, 1.0
    last = s + n - 1
    if u >= taps[last]:
        return False, last, 0.0, 1.0
    j = s + wiper[i]
    if j >= last:
        j = last - 1
    if taps[j] <= u:
        while taps[j + 1] <= u:
            j += 1
    else:
        while j > s and not taps[j] <= u:
            j -= 1
    wiper[i] = j - s
    return True, j, u - taps[j], taps[j + 1] - taps[j]


def _card(v, par, dem, cm, b, shaft, fractions, inside, k, du, dx, out, exc, p):
    """A card whose wiper lies at ``fractions[k]`` (between k and k+1 when ``inside``): the kernel's formula.

    At the commit its demand is the wiper's place, the shaft's volts (the latch watches it against the taps).
    """
    if cm:
        dem[b] = v[shaft]
    if inside:
        f = fractions[k] + (fractions[k + 1] - fractions[k]) * du / dx
    else:
        f = fractions[k]
    beta = par[p + E.CARD_BETA]
    if beta > 0.0:
        m = abs(f)
        f = f / (1.0 + m * (1.0 - m) / beta)
    v[out] = f * v[exc]


def _follower(v, par, dem, cm, b, out, p, s):
    """An ideal servo: its command within its stops; at the commit its demand is the command."""
    if cm:
        dem[b] = s
    v[out] = _between(s, par[p + E.SERVO_LO], par[p + E.SERVO_HI])


def _relay(v, par, mem, cm, out, ctl, a, b, p, block):
    e1 = v[ctl]
    h = par[p + E.RELAY_HYSTERESIS]
    if h > 0.0:
        on = mem[block]
        if e1 > 0.5 * h:
            on = 1.0
        elif e1 < -0.5 * h:
            on = 0.0
        if cm:
            mem[block] = on
    else:
        on = 1.0 if e1 > 0.0 else 0.0
    v[out] = v[b] if on > 0.5 else v[a]


def _limiter(v, par, out, a, p):
    v[out] = _between(v[a], par[p + E.LIMITER_LO], par[p + E.LIMITER_HI])


def _deadzone(v, par, out, a, p):
    e = v[a]
    d = par[p + E.DEADZONE_D]
    if e > d:
        v[out] = e - d
    elif e < -d:
        v[out] = e + d
    else:
        v[out] = 0.0


def _diode(v, par, out, a, p):
    e = v[a] - par[p + E.DIODE_BIAS]
    if par[p + E.DIODE_FORWARD] > 0.5:
        v[out] = e if e > 0.0 else 0.0
    else:
        v[out] = e if e < 0.0 else 0.0


def _resolver(v, par, out, out2, a, b, shaft, p):
    th = v[shaft] * par[p + E.RESOLVER_DEG_PER_VOLT] * DEG
    x = v[a]
    y = v[b]
    c = math.cos(th)
    sn = math.sin(th)
    v[out] = x * c - y * sn
    v[out2] = x * sn + y * c


def _input(v, par, tab_x, tab_y, code, t, out, p, rec):
    if code[rec + HDR_AUX] != NONE:
        v[out] = par[p + E.INPUT_OFFSET] + _interp(tab_x, tab_y, code[rec + HDR_AUX], code[rec + HDR_AUX2], t)
    else:
        v[out] = (par[p + E.INPUT_OFFSET]
                  + par[p + E.INPUT_AMPLITUDE] * math.sin(2.0 * math.pi * par[p + E.INPUT_FREQ_HZ] * t
                                                          + par[p + E.INPUT_PHASE_DEG] * DEG)
                  + par[p + E.INPUT_SINE_OFFSET])


def _highgain(v, par, R, slot, r, out, p, s):
    R[slot, r] = v[out] / par[p + E.HIGHGAIN_GAIN] + s


def _integrator_out(v, xs, out, st):
    v[out] = _clip(xs[st])


def _servo_out(v, par, xs, out, p, st):
    pos = xs[st]
    if pos < par[p + E.SERVO_LO]:
        pos = par[p + E.SERVO_LO]
    elif pos > par[p + E.SERVO_HI]:
        pos = par[p + E.SERVO_HI]
    v[out] = pos


def _integrator_rate(xs, K, mode, j, st, s):
    if mode[st] != E.MODE_OP:
        K[j, st] = 0.0
        return
    r = -s
    if (xs[st] >= MU and r > 0.0) or (xs[st] <= -MU and r < 0.0):
        r = 0.0                          # at the limit: no wind-up
    K[j, st] = r


def _controlled_integrator_rate(v, xs, K, mode, j, st, ctl, ctl_mode, s):
    m = mode[st]
    if v[ctl] > 0.0:
        m = ctl_mode
    if m != E.MODE_OP:
        K[j, st] = 0.0
        return
    r = -s
    if (xs[st] >= MU and r > 0.0) or (xs[st] <= -MU and r < 0.0):
        r = 0.0
    K[j, st] = r


def _servo_rate(par, xs, K, j, st, p, s):
    wn = par[p + E.SERVO_WN]
    cmd = _between(s, par[p + E.SERVO_LO], par[p + E.SERVO_HI])
    lo = par[p + E.SERVO_LO]
    hi = par[p + E.SERVO_HI]
    rate = xs[st + 1]
    lim = par[p + E.SERVO_RATE]
    if lim > 0.0:
        if rate > lim:
            rate = lim
        elif rate < -lim:
            rate = -lim
    if (xs[st] >= hi and rate > 0.0) or (xs[st] <= lo and rate < 0.0):
        rate = 0.0
    K[j, st] = rate
    K[j, st + 1] = wn * wn * (cmd - xs[st]) - 2.0 * par[p + E.SERVO_ZETA] * wn * xs[st + 1]


# the pieces of the interpreter's LOOP_CLOSE record
def _loop_jacobian(J, R, info, piv, have, v, out_net, loop_tear, j, t0, nt, phase, col, yp, fresh, stale):
    """LOOP_CLOSE while a loop's Jacobian is found: a column from the last pass (FD), or the first perturbation.

    Returns (status, chord, phase, col, yp, fresh, stale): ``chord`` when the
    Jacobian is complete and factored, and the chord step is to be taken.
    """
    chord = True
    if phase == FD:                      # column col of the Jacobian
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
                return LOOP_SINGULAR, chord, phase, col, yp, fresh, stale
            have[j] = 1
            fresh = True
            stale = True
    else:                                # BASE, and no Jacobian yet
        phase = FD
        col = 0
        yp = _perturb(out_net, loop_tear, t0, v)
        chord = False
    return OK, chord, phase, col, yp, fresh, stale


def _chord(J, R, dy, info, piv, have, j, nt):
    """A loop's chord step on its last Jacobian (dy = -J^-1 R[0]); returns max |dy|."""
    return _chord_step(j, nt, (J, R, dy, info, piv, have))


def _tear(v, dem, out, b):
    """A settled loop's tear, block b: its demand is its value, clipped at the machine unit; whether it was."""
    y = v[out]
    dem[b] = y
    if abs(y) > MU:
        v[out] = _clip(y)
        return True
    return False


def _step_tears(v, dy, out_net, loop_tear, t0, nt):
    for z in range(nt):
        v[out_net[loop_tear[t0 + z]]] += dy[z]


def _perturb_tear(v, out_net, loop_tear, k):
    return _perturb(out_net, loop_tear, k, v)


_f8, _i8, _u4, _b1 = types.float64, types.int64, types.uint32, types.boolean
_F1, _F2, _F3 = types.float64[::1], types.float64[:, ::1], types.float64[:, :, ::1]
_I1, _I2, _U1 = types.int64[::1], types.int64[:, ::1], types.uint32[::1]
_C1 = types.Array(types.float64, 1, "C", readonly=True)      # a table written into the generated module
_FORMS = {
    "acc1": (_acc1, _f8(_f8, _F1, _f8, _i8)),
    "acc2": (_acc2, _f8(_f8, _F1, _f8, _i8, _f8, _i8)),
    "acc3": (_acc3, _f8(_f8, _F1, _f8, _i8, _f8, _i8, _f8, _i8)),
    "acc4": (_acc4, _f8(_f8, _F1, _f8, _i8, _f8, _i8, _f8, _i8, _f8, _i8)),
    "summer": (_summer, types.void(_F1, _F1, _b1, _i8, _i8, _f8)),
    "pot": (_pot, types.void(_F1, _F1, _i8, _i8, _i8)),
    "multiplier": (_multiplier, types.void(_F1, _F1, _F1, _b1, _i8, _i8, _i8, _i8, _i8)),
    "segment": (_segment, types.Tuple((_b1, _i8, _f8, _f8))(_C1, _i8, _i8, _f8, _I1, _i8)),
    "card": (_card, types.void(_F1, _F1, _F1, _b1, _i8, _i8, _C1, _b1, _i8, _f8, _f8, _i8, _i8, _i8)),
    "follower": (_follower, types.void(_F1, _F1, _F1, _b1, _i8, _i8, _i8, _f8)),
    "relay": (_relay, types.void(_F1, _F1, _F1, _b1, _i8, _i8, _i8, _i8, _i8, _i8)),
    "limiter": (_limiter, types.void(_F1, _F1, _i8, _i8, _i8)),
    "deadzone": (_deadzone, types.void(_F1, _F1, _i8, _i8, _i8)),
    "diode": (_diode, types.void(_F1, _F1, _i8, _i8, _i8)),
    "resolver": (_resolver, types.void(_F1, _F1, _i8, _i8, _i8, _i8, _i8, _i8)),
    "input": (_input, types.void(_F1, _F1, _F1, _F1, _U1, _f8, _i8, _i8, _i8)),
    "highgain": (_highgain, types.void(_F1, _F1, _F2, _i8, _i8, _i8, _i8, _f8)),
    "integrator_out": (_integrator_out, types.void(_F1, _F1, _i8, _i8)),
    "servo_out": (_servo_out, types.void(_F1, _F1, _F1, _i8, _i8, _i8)),
    "integrator_rate": (_integrator_rate, types.void(_F1, _F2, _I1, _i8, _i8, _f8)),
    "controlled_integrator_rate": (_controlled_integrator_rate,
                                   types.void(_F1, _F1, _F2, _I1, _i8, _i8, _i8, _i8, _f8)),
    "servo_rate": (_servo_rate, types.void(_F1, _F1, _F2, _i8, _i8, _i8, _f8)),
    "loop_jacobian": (_loop_jacobian, types.Tuple((_i8, _b1, _i8, _i8, _f8, _b1, _b1))(
        _F3, _F2, _I1, _I2, _I1, _F1, _U1, _I1, _i8, _i8, _i8, _i8, _i8, _f8, _b1, _b1)),
    "chord": (_chord, _f8(_F3, _F2, _F1, _I1, _I2, _I1, _i8, _i8)),
    "tear": (_tear, _b1(_F1, _F1, _i8, _i8)),
    "step_tears": (_step_tears, types.void(_F1, _F1, _U1, _I1, _i8, _i8)),
    "perturb_tear": (_perturb_tear, _f8(_F1, _U1, _I1, _i8)),
}
_compiled_forms = {}
_forms_lock = threading.Lock()


def __getattr__(name):
    """The record forms, compiled when generated code first names them (``P.summer``): never on import."""
    if name in _FORMS:
        with _forms_lock:
            if name not in _compiled_forms:
                py, sig = _FORMS[name]
                _compiled_forms[name] = njit(sig, cache=True, error_model="numpy", _nrt=False)(py)
        return _compiled_forms[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# =========================================================================== the generator
_OP_NAMES = {E.SUMMER: "summer", E.POT: "pot", E.MULTIPLIER: "multiplier", E.CARD: "card", E.SERVO: "servo",
             E.RELAY: "relay", E.LIMITER: "limiter", E.DEADZONE: "deadzone", E.DIODE: "diode",
             E.RESOLVER: "resolver", E.INPUT: "input", E.HIGHGAIN: "highgain"}
#: the kinds whose record consumes its inputs' gains (the interpreter advances ``pf`` for these)
_SUMMING = (E.SUMMER, E.SERVO, E.HIGHGAIN)
#: the arrays a generated part may name, and the shape it gives each (``{}`` filled from the program)
_SHAPES = {"v": "({nets},)", "par": "({par},)", "gain": "({gains},)", "in_gain": "({in_gains},)",
           "mem": "({blocks},)", "tab_x": "(ntab,)",
           "tab_y": "(ntab,)", "code": "({code},)", "J": "({loops}, {tears}, {tears})", "R": "(2, {tears})",
           "dy": "({tears},)", "info": "(1,)", "piv": "({loops}, {tears})", "have": "({loops},)",
           "out_net": "({blocks},)", "loop_tear": "({all_tears},)", "xs": "({states1},)", "K": "(ns, {states1})",
           "mode": "({states},)", "dem": "({blocks},)",
           "wiper": "({blocks},)"}


@dataclass
class _Record:
    """One record of the patch program, decoded as the interpreter decodes it."""

    pc: int                   # where it starts in ``code``
    op: int
    n: int
    out: int
    p: int
    block: int
    aux: int
    aux2: int
    nets: list                # code[q], code[q+1], ...: what the interpreter reads (at least 3 words)
    pf: int = -1              # where its gains start in ``gain`` (summing kinds)
    gains: list = None        # its gains (summing kinds)


@dataclass
class _Loop:
    j: int
    body: list


@dataclass
class _Unit:
    """A piece of one evaluation: source lines, whether the stages need it, its calls, its card group."""

    lines: list
    every_stage: bool
    calls: int
    group: int | None = None
    fails: bool = False           # it solves a loop, which may fail


def _num(x) -> str:
    x = float(x)
    if not math.isfinite(x):
        raise CannotGenerate(f"{x} cannot be written in")
    return repr(x)


def _decode(a, run) -> list:
    """The records of one run of the program (``commit_run`` or ``stage_run``), loops gathered: [_Record | _Loop]."""
    code = a.code
    pc, pc1, pf = (int(x) for x in run)
    items, loop = [], None
    while pc < pc1:
        w = int(code[pc])
        op, n = w & 255, w >> 8
        q = pc + HDR
        if q + n > len(code):
            raise CannotGenerate(f"record at {pc} runs past the program")
        if op == LOOP_OPEN:
            if loop is not None:
                raise CannotGenerate("a loop inside a loop")
            loop = _Loop(int(code[pc + HDR_AUX]), [])
        elif op == LOOP_CLOSE:
            if loop is None or int(code[pc + HDR_AUX]) != loop.j:
                raise CannotGenerate("a loop's records do not pair")
            items.append(loop)
            loop = None
        elif op in _OP_NAMES:
            nets = [int(code[q + k]) if q + k < len(code) else -1 for k in range(max(n, 3))]
            rec = _Record(pc, op, n, int(code[pc + HDR_OUT]), int(code[pc + HDR_P0]), int(code[pc + HDR_BLOCK]),
                          int(code[pc + HDR_AUX]), int(code[pc + HDR_AUX2]), nets)
            if op in _SUMMING:
                if pf + n > len(a.gain):
                    raise CannotGenerate(f"record at {pc} has gains past the program's")
                rec.pf = pf
                rec.gains = [float(g) for g in a.gain[pf:pf + n]]
                pf += n
            (loop.body if loop is not None else items).append(rec)
        else:
            raise CannotGenerate(f"opcode {op} is not one the generator writes")
        pc = q + n
    if loop is not None:
        raise CannotGenerate("a loop is not closed")
    return items


def _key(it):
    return ("loop", it.j) if isinstance(it, _Loop) else it.block


def _sum(nets, gains) -> tuple:
    """The interpreter's ``s = 0.0; s += gain[k] * v[net]`` in order, as nested acc forms: (expression, calls).

    The gains are written in: they are fixed when the patch is loaded (by its resistors), like its wiring.
    """
    s, calls = "0.0", 0
    for i in range(0, len(nets), 4):
        terms = ", ".join(f"{_num(g)}, {a}" for g, a in zip(gains[i:i + 4], nets[i:i + 4]))
        s = f"P.acc{len(nets[i:i + 4])}({s}, v, {terms})"
        calls += 1
    return s, calls




class _Cards:
    """The function cards' tables, written into the generated module, and the groups that share a search.

    A card's taps and fractions are the patch's (its card set's), so they are
    written in: ``CARD_TAPS`` holds each distinct table of taps once, and
    ``CARD_FRACTIONS`` each card's fractions.  Cards ganged on one shaft with
    the same taps form a group: one search finds the segment for all of them.
    """

    def __init__(self, a):
        self.a = a
        self.taps, self.fractions = [], []
        self.groups = {}          # (shaft net, taps) -> (group number, first tap, wiper slot)
        self.first = {}           # block -> (group, where its fractions start relative to the group's taps)

    def card(self, rec) -> tuple:
        a = self.a
        s, n = rec.aux, rec.aux2
        if n < 2 or s + n > len(a.tab_x):
            raise CannotGenerate(f"card table at {s}+{n} is not in the program's tables")
        taps = tuple(float(x) for x in a.tab_x[s:s + n])
        if any(y < x for x, y in zip(taps, taps[1:])):
            raise CannotGenerate("a card's taps decrease")
        key = (rec.nets[1], taps)
        if key not in self.groups:
            self.groups[key] = (len(self.groups), len(self.taps), rec.block)
            self.taps.extend(taps)
        g, t0, slot = self.groups[key]
        f0 = len(self.fractions)
        self.fractions.extend(float(y) for y in a.tab_y[s:s + n])
        return g, t0, n, slot, f0 - t0

    def segment_line(self, g, name) -> str:
        for (shaft, taps), (gg, t0, slot) in self.groups.items():
            if gg == g:
                return (f"inside{name}, j{name}, du{name}, dx{name} = P.segment(CARD_TAPS, {t0}, {len(taps)}, "
                        f"v[{shaft}], wiper, {slot})    # the wiper of the cards on net {shaft}")
        raise KeyError(g)


def _record(rec: _Record, cm: str, r_slot, cards: _Cards) -> tuple:
    """One record as one call of its form: (source lines, calls, card group or None)."""
    o, p, b, q = rec.out, rec.p, rec.block, rec.nets
    if rec.op in _SUMMING:
        s, calls = _sum(q[:rec.n], rec.gains)
    else:
        s, calls = "", 0
    op, group, pre = rec.op, None, []
    if op == E.SUMMER:
        line = f"P.summer(v, dem, {cm}, {o}, {b}, {s})"
    elif op == E.POT:
        line = f"P.pot(v, par, {o}, {q[0]}, {p})"
    elif op == E.MULTIPLIER:
        line = f"P.multiplier(v, par, dem, {cm}, {o}, {b}, {q[0]}, {q[1]}, {p})"
    elif op == E.CARD:
        group, _t0, _n, _slot, dk = cards.card(rec)
        name = str(group)
        if r_slot is not None:            # in a loop's body: a search of its own, on every pass
            name = f"_{b}"
            pre = [cards.segment_line(group, name)]
            calls += 1
            group = None
        line = (f"P.card(v, par, dem, {cm}, {b}, {q[1]}, CARD_FRACTIONS, inside{name}, {dk} + j{name}, du{name}, "
                f"dx{name}, {o}, {q[0]}, {p})")
    elif op == E.SERVO:
        line = f"P.follower(v, par, dem, {cm}, {b}, {o}, {p}, {s})"
    elif op == E.RELAY:
        line = f"P.relay(v, par, mem, {cm}, {o}, {q[0]}, {q[1]}, {q[2]}, {p}, {b})"
    elif op == E.LIMITER:
        line = f"P.limiter(v, par, {o}, {q[0]}, {p})"
    elif op == E.DEADZONE:
        line = f"P.deadzone(v, par, {o}, {q[0]}, {p})"
    elif op == E.DIODE:
        line = f"P.diode(v, par, {o}, {q[0]}, {p})"
    elif op == E.RESOLVER:
        line = f"P.resolver(v, par, {o}, {rec.aux}, {q[0]}, {q[1]}, {q[2]}, {p})"
    elif op == E.INPUT:
        line = f"P.input(v, par, tab_x, tab_y, code, t, {o}, {p}, {rec.pc})"
    elif op == E.HIGHGAIN:
        if r_slot is None:
            raise CannotGenerate("a high-gain amplifier outside a loop")
        line = f"P.highgain(v, par, R, slot, {r_slot}, {o}, {p}, {s})"
    else:                                  # pragma: no cover - _decode refuses it first
        raise CannotGenerate(f"opcode {op}")
    return pre + [f"{line}    # record at {rec.pc}: {_OP_NAMES[op]}, block {b}"], calls + 1, group


def _loop(loop: _Loop, a, cards: _Cards) -> tuple:
    """A loop as the interpreter runs it: its body again and again until LOOP_CLOSE settles it: (lines, calls)."""
    j = loop.j
    t0 = int(a.lt0[j])
    nt = int(a.lt0[j + 1]) - t0
    lines = [f"# loop {j}: {len(loop.body)} records, {nt} high-gain tear(s), solved by chord iteration",
             "phase, it, col, yp, fresh, stale, slot, cmb = 0, 0, 0, 0.0, False, False, 0, False",
             "while True:"]
    calls, r = 6 + nt, 0
    for rec in loop.body:
        body, c, _ = _record(rec, "cmb", r, cards)
        r += rec.op == E.HIGHGAIN
        lines.extend("    " + ln for ln in body)
        calls += c
    tears = [int(a.loop_tear[t0 + z]) for z in range(nt)]
    lines += [f"    if phase == {FINAL}:                   # LOOP_CLOSE: settled, and the final pass made",
              "        break",
              "    chord = True",
              f"    if phase == {ITER}:",
              "        stale = False",
              "        it += 1",
              f"    elif phase == {FD} or have[{j}] == 0:    # the Jacobian, a column a pass",
              f"        st, chord, phase, col, yp, fresh, stale = P.loop_jacobian(J, R, info, piv, have, v, out_net, "
              f"loop_tear, {j}, {t0}, {nt}, phase, col, yp, fresh, stale)",
              "        if st != 0:",
              "            return st",
              "    if chord:",
              f"        step = P.chord(J, R, dy, info, piv, have, {j}, {nt})",
              f"        if step < {_num(E.LOOP_TOL)}:"]
    lines += [f"            c{z} = P.tear(v, dem, {int(a.out[b])}, {b})    # block {b}"
              for z, b in enumerate(tears)]
    lines += [f"            if {' or '.join(f'c{z}' for z in range(nt))} or stale or cm:",
              f"                phase = {FINAL}            # settle the body on the final (clipped) tears",
              "            else:",
              "                break",
              f"        elif it == {E.LOOP_MAXIT}:",
              f"            info[0] = {j}",
              f"            return {LOOP_DIVERGED}",
              f"        elif not fresh and (it == {LOOP_CHORD} or step > {_num(kernel.LOOP_STALE)}):"
              "    # an old Jacobian, slow (or stale): find it afresh",
              f"            phase, col, yp = {FD}, 0, P.perturb_tear(v, out_net, loop_tear, {t0})",
              "        else:",
              f"            P.step_tears(v, dy, out_net, loop_tear, {t0}, {nt})",
              f"            phase = {ITER}",
              f"    slot = 1 if phase == {FD} or phase == {FINAL} else 0",
              f"    cmb = cm and phase == {FINAL}"]
    return lines, calls


def _varying(a, items) -> set:
    """The nets that may change between the stages of a step: the state's, the inputs' (time), and all they feed.

    A record reading none of them gives at every stage what it gave at the
    step's commit (its parameters and a relay's memory change only between
    runs or at commits), so the generated kernel settles it at the commit
    only and the later stages read the value it left.
    """
    varying = {int(a.out[i]) for i in a.integ} | {int(a.out[i]) for i in a.servos}
    for it in items:
        if isinstance(it, _Loop):               # a loop's tears start where they were: always solved again
            for rec in it.body:
                varying |= {rec.out, rec.aux} if rec.op == E.RESOLVER else {rec.out}
            continue
        rec = it
        if rec.op == E.INPUT or any(n in varying for n in rec.nets[:rec.n]):
            varying |= {rec.out, rec.aux} if rec.op == E.RESOLVER else {rec.out}
    return varying


@dataclass
class Source:
    """A generated kernel's source and what it was made from."""

    text: str
    key: str
    parts: int
    records: int
    calls: int


def _fingerprint() -> str:
    """What compiled code depends on besides the generated source: the code of this module, the kernel, the
    element kinds and the program layout (what the numbers written in mean), and the versions of numba, numpy
    and Python."""
    return code_digest((__file__, kernel.__file__, E.__file__, _program.__file__),
                       f"numba {numba.__version__} numpy {np.__version__} {sys.version}").hex()


def generate(program, part_calls: int = PART_CALLS) -> Source:
    """The generated kernel of a patch program, as module source (numbers and names of its own only).

    Raises :class:`CannotGenerate` for a program it does not write out.
    """
    a = program.arrays
    items = _decode(a, a.commit_run)
    stage = _decode(a, a.stage_run)
    cone = {_key(it) for it in stage}
    if [_key(it) for it in items if _key(it) in cone] != [_key(it) for it in stage]:
        raise CannotGenerate("the stage run is not the commit run's records in order")
    varying = _varying(a, items)
    cards = _Cards(a)

    # one evaluation, in the interpreter's order, except that the records outside the derivative cone
    # (which no stage reads, and which read nothing the cone does not settle first) come last, at the commit:
    # so a stage runs straight through code of its own
    units, tail = [], []
    for i in (int(i) for i in a.integ):
        units.append(_Unit([f"P.integrator_out(v, xs, {int(a.out[i])}, {int(a.st[i])})    # block {i}"], True, 1))
    for i in (int(i) for i in a.servos):
        units.append(_Unit([f"P.servo_out(v, par, xs, {int(a.out[i])}, {int(a.p0[i])}, {int(a.st[i])})"
                            f"    # block {i}"], True, 1))
    n_records = 0
    for it in items:
        if isinstance(it, _Loop):
            lines, calls = _loop(it, a, cards)
            unit = _Unit(lines, True, calls, fails=True)
            n_records += len(it.body)
        else:
            lines, calls, group = _record(it, "cm", None, cards)
            unit = _Unit(lines, it.out in varying, calls, group)
            n_records += 1
        (units if _key(it) in cone else tail).append(unit)
    for i in (int(i) for i in a.integ):
        k0, k1 = int(a.in0[i]), int(a.in1[i])
        s, calls = _sum([int(x) for x in a.in_net[k0:k1]], [float(g) for g in a.in_gain[k0:k1]])
        st = int(a.st[i])
        if int(a.aux[i]) >= 0:
            line = (f"P.controlled_integrator_rate(v, xs, K, mode, j, {st}, {int(a.aux[i])}, {int(a.aux2[i])}, {s})"
                    f"    # block {i}")
        else:
            line = f"P.integrator_rate(xs, K, mode, j, {st}, {s})    # block {i}"
        units.append(_Unit([line], True, calls + 1))
    for i in (int(i) for i in a.servos):
        k0, k1 = int(a.in0[i]), int(a.in1[i])
        s, calls = _sum([int(x) for x in a.in_net[k0:k1]], [float(g) for g in a.in_gain[k0:k1]])
        units.append(_Unit([f"P.servo_rate(par, xs, K, j, {int(a.st[i])}, {int(a.p0[i])}, {s})    # block {i}"],
                           True, calls + 1))

    # cut into parts of at most part_calls calls (a loop is never cut); the tail's parts run at the commit only
    parts, at_commit = [], []
    for seq, commit_only in ((units, False), (tail, True)):
        cur, cur_calls = [], 0
        for u in seq:
            if cur and cur_calls + u.calls > part_calls:
                parts.append(cur)
                at_commit.append(commit_only)
                cur, cur_calls = [], 0
            if commit_only:
                u.every_stage = True          # the whole part is the commit's: no "if cm:" inside
            cur.append(u)
            cur_calls += u.calls
        if cur:
            parts.append(cur)
            at_commit.append(commit_only)

    nb = len(a.op)
    ntear, nloop = 1, max(1, len(a.lt0) - 1)
    for j in range(len(a.lt0) - 1):
        ntear = max(ntear, int(a.lt0[j + 1] - a.lt0[j]))
    sizes = dict(nets=len(program.net_names), par=len(a.par), gains=len(a.gain), in_gains=len(a.in_gain), blocks=nb,
                 code=len(a.code), loops=nloop, tears=ntear, all_tears=len(a.loop_tear), states=program.n_states,
                 states1=max(program.n_states, 1))
    names = [n for n, ty in kernel.EVALUATE_ARGS if isinstance(ty, types.CPointer)]
    scalars = ", ".join(n for n, ty in kernel.EVALUATE_ARGS if not isinstance(ty, types.CPointer))
    bodies = []
    for part in parts:
        body, in_cm, seen = [], False, set()

        def emit(lines, every_stage):
            nonlocal in_cm
            if not every_stage and not in_cm:
                body.append("if cm:    # the stages read what the commit left: settled at the commit only")
                in_cm = True
            elif every_stage:
                in_cm = False
            body.extend(("    " + ln if in_cm else ln) for ln in lines)

        for u in part:
            if u.group is not None and u.group not in seen:     # the group's search, before its first card
                seen.add(u.group)
                emit([cards.segment_line(u.group, str(u.group))],
                     any(w.every_stage for w in part if w.group == u.group))
            emit(u.lines, u.every_stage)
        bodies.append(body)

    out = ['"""The generated kernel of one patch program, written by arrow_analog.codegen: numbers and its own names.',
           "",
           f"{n_records} records, {len(a.integ)} integrators, {len(a.servos)} servos, {len(a.lt0) - 1} loops, "
           f"{len(cards.groups)} card wipers, in {len(parts)} parts.",
           '"""',
           "import numpy as np",
           "from numba import carray, cfunc, njit",
           "",
           "from arrow_analog import codegen as P",
           "",
           "#: each distinct table of card taps (shaft volts), once; each card's tap fractions",
           f"CARD_TAPS = np.array([{', '.join(_num(x) for x in cards.taps)}])",
           f"CARD_FRACTIONS = np.array([{', '.join(_num(x) for x in cards.fractions)}])"]
    used_all = []
    for k, body in enumerate(bodies):
        named = _names("\n".join(body))
        used = [n for n in names if n in named]
        used_all.append(used)
        out += ["", "", '@njit(cache=True, error_model="numpy")',
                f"def part_{k}({', '.join('p_' + n for n in used)}, {scalars}):"]
        out += [f"    {n} = carray(p_{n}, {_SHAPES[n].format(**sizes)})" for n in used]
        out += ["    " + ln for ln in body]
        out.append("    return 0")
    out += ["", "", '@cfunc(P.kernel.EVALUATE, cache=True, error_model="numpy")',
            f"def evaluate({', '.join('p_' + n for n in names)}, {scalars}):",
            '    """One evaluation: the stateful outputs, the records, the derivatives in K[j]; returns a status."""']
    for k, used in enumerate(used_all):
        call = f"part_{k}({', '.join('p_' + n for n in used)}, {scalars})"
        ind = "    "
        if at_commit[k] and (k == 0 or not at_commit[k - 1]):
            out.append("    if cm:    # the records no stage needs: settled at the commit, after the derivatives")
        if at_commit[k]:
            ind = "        "
        if any(u.fails for u in parts[k]):
            out += [f"{ind}st = {call}", f"{ind}if st != 0:", f"{ind}    return st"]
        else:
            out.append(f"{ind}{call}")
    out.append("    return 0")
    text = "\n".join(out) + "\n"
    key = hashlib.sha256((_fingerprint() + text).encode()).hexdigest()
    return Source(text, key, len(parts), n_records, sum(u.calls for u in units))


def _names(text: str) -> set:
    """The names generated text uses (not the forms' ``P.name``, nor what follows a ``#``)."""
    text = re.sub(r"#[^\n]*", "", re.sub(r"P\.\w+", "", text))
    return set(re.findall(r"[A-Za-z_]\w*", text))


# =========================================================================== the cache and the loader
_MODULES = {}                 # key -> the imported module of a kernel, in this process
_FAILED = {}                  # key -> why it could not be generated or compiled, in this process
_BACKGROUND = {}              # key -> the background compiler's Popen
_INTERPRETED = {}             # key -> seconds the interpreter ran it under "auto", in this process
_lock = threading.Lock()
#: how many generated kernels this process has compiled (not loaded) — what the tests count
compilations = 0


class Kernel:
    """A patch program's generated kernel: its source, its cache folder, and, once loaded, its ``evaluate``."""

    def __init__(self, source: Source):
        self.source = source
        self.key = source.key
        self.name = f"arrow_analog_kernel_{self.key[:20]}"

    @property
    def folder(self) -> Path:
        return cache_root() / self.key[:20]

    @property
    def path(self) -> Path:
        return self.folder / f"{self.name}.py"

    @property
    def _ready_mark(self) -> Path:
        return self.folder / "compiled"

    @property
    def loaded(self) -> bool:
        return self.key in _MODULES

    def cached(self) -> bool:
        """Whether its compiled code is in the cache (a process compiled and ran it there)."""
        return self._ready_mark.is_file() and self.path.is_file()

    def write(self) -> Path:
        """The generated module in its cache folder (written once, atomically: numba keys its cache on the file)."""
        path = self.path
        if path.is_file() and path.read_text(encoding="utf-8") == self.source.text:
            return path
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(self.source.text, encoding="utf-8")
        os.replace(tmp, path)
        return path

    def load(self):
        """Import the kernel (numba loads its compiled code from the cache, or compiles it); returns ``evaluate``."""
        global compilations
        with _lock:
            mod = _MODULES.get(self.key)
            if mod is None:
                was_cached = self.cached()
                path = self.write()
                spec = importlib.util.spec_from_file_location(self.name, path)
                mod = importlib.util.module_from_spec(spec)
                sys.modules[self.name] = mod
                try:
                    spec.loader.exec_module(mod)       # the @cfunc compiles (or loads) here
                except BaseException:
                    del sys.modules[self.name]
                    raise
                if not mod.evaluate._cache_hits:
                    compilations += 1
                _MODULES[self.key] = mod
                if not was_cached:
                    self._ready_mark.write_text(f"{numba.__version__}\n", encoding="utf-8")
            return mod.evaluate

    def run(self, r, n0, n1, final, t0, dt, halt):
        """The kernel's step loop (:func:`arrow_analog.kernel.run`) over a prepared run, with this kernel's evaluation."""
        return kernel.run(r, n0, n1, final, t0, dt, halt, self.load())

    # ------------------------------------------------------------------ background compilation
    def compile_in_background(self) -> bool:
        """Start a process that compiles this kernel into the cache (at most one per kernel); False if none started."""
        if self.key in _BACKGROUND or self.key in _FAILED:
            return False
        lock = self.folder / "compiling"
        try:
            self.write()
            if lock.exists() and time.time() - lock.stat().st_mtime < 600:
                return False                    # another process is at it
            lock.write_text(str(os.getpid()), encoding="utf-8")
            log = open(self.folder / "compile.log", "wb")
        except OSError:                         # no cache to write in: the interpreter it is
            _FAILED[self.key] = f"cannot write in {self.folder}"
            return False
        env = dict(os.environ)
        root = str(Path(__file__).resolve().parent.parent)
        env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        env["ARROW_ANALOG_CACHE"] = str(cache_root())
        try:
            _BACKGROUND[self.key] = subprocess.Popen(
                [sys.executable, "-m", "arrow_analog.codegen", "--module", str(self.path)],
                stdin=subprocess.DEVNULL, stdout=log, stderr=log, env=env, start_new_session=True)
        except OSError:
            lock.unlink(missing_ok=True)
            return False
        finally:
            log.close()
        return True

    def compiling(self) -> bool:
        """Whether a background compiler started here is still at work (it failing marks the kernel failed)."""
        proc = _BACKGROUND.get(self.key)
        if proc is None or proc.poll() is None:
            return proc is not None
        del _BACKGROUND[self.key]
        if proc.returncode != 0:
            _FAILED[self.key] = f"the background compiler failed (see {self.folder / 'compile.log'})"
        return False


def kernel_for(program) -> Kernel:
    """The generated kernel of a program (generated, not yet compiled); :class:`CannotGenerate` if it has none."""
    return Kernel(generate(program))


def _compile_module(path: str) -> int:
    """What the background compiler runs: import the module (compiling it) and mark it compiled."""
    folder = Path(path).parent
    try:
        name = Path(path).stem
        spec = importlib.util.spec_from_file_location(name, path)
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
        (folder / "compiled").write_text(f"{numba.__version__}\n", encoding="utf-8")
        return 0
    finally:
        try:
            (folder / "compiling").unlink()
        except OSError:
            pass


# =========================================================================== which engine runs
def choose(k, engine: str):
    """The step function for ``Machine.run(engine="auto" | "generated")``: (step function, engine name).

    ``k`` is the patch's :class:`Kernel`, or why it has none (a string).
    ``generated`` loads the kernel, compiling it now if it must; ``auto``
    takes it only when it is loaded or compiled in the cache.  Otherwise
    (or if it fails to compile) the interpreter runs; for ``generated`` a
    warning says why.
    """
    reason = k if isinstance(k, str) else _FAILED.get(k.key)
    if reason is None:
        if engine == "generated" or k.loaded or (not k.compiling() and k.cached()):
            try:
                k.load()
                return k.run, "generated"
            except Exception as e:        # numba's errors are many; any of them means: the interpreter runs
                reason = _FAILED[k.key] = f"it did not compile: {type(e).__name__}: {str(e).splitlines()[0][:200]}"
        else:
            return kernel.run, "interpreter"
    if engine == "generated":
        warnings.warn(f"the generated kernel is not available ({reason}); the interpreter ran", RuntimeWarning,
                      stacklevel=3)
    return kernel.run, "interpreter"


def note_interpreter_time(k, seconds: float) -> None:
    """``auto`` ran the interpreter for ``seconds`` on this patch: compile it in the background once that adds up."""
    if isinstance(k, str) or k.key in _FAILED:
        return
    _INTERPRETED[k.key] = _INTERPRETED.get(k.key, 0.0) + seconds
    if _INTERPRETED[k.key] >= BACKGROUND_AFTER and not k.cached():
        k.compile_in_background()


def _main(argv=None) -> int:
    import argparse
    ap = argparse.ArgumentParser(prog="python -m arrow_analog.codegen",
                                 description="compile a patch's generated kernel into the cache")
    ap.add_argument("patch", nargs="?", help="a patch: a file or a folder of sheets (patches/arrow for the "
                                             "Arrow's scenarios: their inputs are the run's, not the kernel's)")
    ap.add_argument("--module", help=argparse.SUPPRESS)      # the background compiler: a generated module's path
    ap.add_argument("--print", action="store_true", help="print the generated source instead")
    args = ap.parse_args(argv)
    if args.module:
        return _compile_module(args.module)
    if not args.patch:
        ap.error("name a patch or a scenario")
    from .netlist import load_patch
    from .program import compile_patch
    k = kernel_for(compile_patch(load_patch(Path(args.patch))))
    if args.print:
        sys.stdout.write(k.source.text)
        return 0
    t0 = time.process_time()
    was = k.cached()
    k.load()
    print(f"{k.path}: {k.source.records} records in {k.source.parts} parts; "
          + ("loaded from the cache" if was else f"compiled in {time.process_time() - t0:.1f} s of CPU"))
    return 0


if __name__ == "__main__":
    sys.exit(_main())
