"""The kernel's pure-Python twin: the same source, run by the Python interpreter, without numba.

:mod:`arrow_analog.kernel`'s file is read a second time, as the module
``arrow_analog.pure_kernel`` (:data:`pure`), with numba's decorators replaced
by the stand-ins below, which leave every function as written: ``pure.run``
calls ``pure._run_records``, which calls ``pure._interp``, ..., all plain
Python.  There is one home for the kernel's source and nothing is copied;
being the same source, the two must agree bit for bit, and the tests check
that they do, which is how the compiled kernel is held to the plain meaning
of its code (no fastmath, no reassociation, no fused multiply-add).

Reading it imports neither numba nor scipy, so a small run in a fresh
process (:func:`sooner`) is done here before numba would have loaded
(``Machine.run(engine="auto")``).  The twin has its own :func:`prepare` and
its own named tuples; its :func:`run` takes the compiled kernel's too.

>>> from arrow_analog import kernel
>>> pure.run.__globals__ is vars(pure) and pure.run.__code__ == kernel.run.py_func.__code__
True
"""
from __future__ import annotations

import importlib.util
import sys
import threading


# --------------------------------------------------------------------------- numba's names, as stand-ins
def njit(*args, **options):
    """``numba.njit`` that compiles nothing: the function as written (bare, or with options)."""
    if len(args) == 1 and callable(args[0]) and not options:
        return args[0]
    return lambda f: f


def intrinsic(f):
    """``numba.extending.intrinsic``: an intrinsic is LLVM code, with no meaning in plain Python."""
    def refused(*args):
        raise TypeError(f"{f.__name__} is a numba intrinsic: the oracle does not run a generated evaluation")
    refused.__name__ = f.__name__
    return refused


class _Type:
    """A numba type by name only (``types.CPointer(types.float64)``, a signature ``types.int64(...)``)."""

    def __init__(self, name: str):
        self.name = name

    def __call__(self, *args):
        return _Type(f"{self.name}({', '.join(map(repr, args))})")

    def __repr__(self):
        return self.name


class _Types:
    """``numba.types``: the kernel's signatures (:data:`~arrow_analog.kernel.EVALUATE`) as names."""

    def __getattr__(self, name: str) -> _Type:
        if name.startswith("__"):              # copy, pickle and inspect ask for dunders: there are none
            raise AttributeError(name)
        return _Type(name)


types = _Types()


# --------------------------------------------------------------------------- the kernel, read as plain Python
def _read_kernel():
    name = "arrow_analog.pure_kernel"            # kernel.py takes the stand-ins above under this name
    if name in sys.modules:
        return sys.modules[name]
    source = importlib.util.find_spec(".kernel", __package__).origin     # found, not imported
    spec = importlib.util.spec_from_file_location(name, source)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except BaseException:
        del sys.modules[name]
        raise
    return module


#: the kernel's module read as plain Python (``pure.run``, ``pure._run_records``, ``pure.prepare``, ``pure.OK``...)
pure = _read_kernel()
run = pure.run
prepare = pure.prepare
#: the kernel's status codes (the same numbers in both)
OK, HALTED, LOOP_DIVERGED, LOOP_SINGULAR, NONFINITE = pure.OK, pure.HALTED, pure.LOOP_DIVERGED, pure.LOOP_SINGULAR, \
    pure.NONFINITE


# --------------------------------------------------------------------------- when the oracle is the faster engine
# What decides it, measured on the 2-core test machine (Python 3.11, numba 0.68; each figure the best of 3):
#
# * the compiled kernel's start-up in a process that has not imported it: importing numba (and the scipy
#   its BLAS check pulls in), then loading its cached machine code and its typing and lowering registries
#   at the first call: 0.9-1.9 s before the first step (interpreter 1.08-1.87 s, generated 0.95-1.04 s);
#   after that a step costs microseconds;
# * the oracle, per block evaluated (a step is one evaluation per Runge-Kutta stage), counting the
#   evaluation's own work as two blocks more: 2.5 us (examples/card_sweep), 4.3 (decay), 5.5 (oscillator),
#   5.8 (bang_bang), 6.3 (overload), 7.3 (division: a high-gain loop), 10.7 (tests' STATEFUL patch: a relay,
#   a loop, a servo, a reset), 3.2 (the bench's 300-block patch), 4.8 (the Arrow, 367 blocks).
#
# So a run of 100,000 such units takes the oracle 0.25-0.5 s as a rule, 1.07 s at the worst seen: before
# numba would have loaded.  Larger runs go to the compiled kernel.  examples/decay.yaml for 1 s (1,000
# RK4 steps, 2 blocks) is 16,000; for 10 s, 160,000.  At the threshold, whole commands in fresh processes
# (medians of 5, load average 3.9): decay for 6 s and division for 4 s (96,000 units each) took 1.22 s
# and 1.23 s on the oracle, 2.2-2.3 s on either compiled engine.  The typical patch would still gain
# somewhat above it; the threshold is where the slowest patch seen breaks even, so auto never loses much.
# The budget is the process's (take): many small runs in one process (a script's loop) go to the oracle
# until it has done ORACLE_WORK in all, then to the compiled kernel, so a process spends on the oracle at
# most what loading numba costs: at worst about twice the better choice, made without knowing the future.
ORACLE_WORK = 100_000


def work(n_steps: int, n_stages: int, n_blocks: int) -> int:
    """A run's size, in the oracle's units of cost: steps x stages x (blocks + 2, the evaluation's own work)."""
    return n_steps * n_stages * (n_blocks + 2)


def sooner(work: int, taken: int = 0) -> bool:
    """Whether the oracle makes a run of this size (:func:`work`), after the ``taken`` it has made in this
    process, before numba would have loaded the compiled kernel: the budget is the process's, so that
    many small runs (a script's loop) go to the compiled kernel once it would have paid for itself."""
    return taken + work <= ORACLE_WORK


_taken = 0                    # the work "auto" has given the oracle in this process
_lock = threading.Lock()


def take(work: int) -> bool:
    """What ``Machine.run(engine="auto")`` asks in a process without the compiled kernel: whether the
    oracle takes this run (:func:`sooner`, counting what it took before); if it does, it is counted."""
    global _taken
    with _lock:
        if not sooner(work, _taken):
            return False
        _taken += work
        return True
