"""The kernel's pure-Python twin: the same functions, run by the interpreter.

Every numba function of :mod:`arrow_analog.kernel` is rebuilt here from its
Python source (``py_func``) with its globals rebound to the other rebuilt
functions, so nothing in this module runs compiled code.  Being the same
source, the two must agree bit for bit; the tests check that they do, which
is how the compiled kernel is held to the plain meaning of its code (no
fastmath, no reassociation, no fused multiply-add).

>>> import numba
>>> any(isinstance(f, numba.core.registry.CPUDispatcher) for f in vars(pure).values())
False
"""
from __future__ import annotations

import types

from numba.core.registry import CPUDispatcher

from . import kernel as _kernel


def _pure_namespace(module) -> dict:
    ns = dict(vars(module))
    for name, obj in vars(module).items():
        if isinstance(obj, CPUDispatcher):
            f = obj.py_func
            ns[name] = types.FunctionType(f.__code__, ns, name, f.__defaults__, f.__closure__)
    return ns


#: the kernel's functions as plain Python (``pure.run``, ``pure._run_records``, ...)
pure = types.SimpleNamespace(**{k: v for k, v in _pure_namespace(_kernel).items() if callable(v)})
run = pure.run
