"""The oracle: the kernel's own functions run as plain Python, bit for bit the compiled kernel's results."""
import numpy as np
import pytest
from numba.core.registry import CPUDispatcher

from arrow_analog import kernel, oracle

EXAMPLES = ["oscillator", "decay", "division", "card_sweep", "bang_bang", "overload"]


@pytest.mark.parametrize("name", EXAMPLES)
@pytest.mark.parametrize("method", ["rk4", "euler"])
def test_numba_kernel_equals_python_oracle_bit_for_bit(example, name, method):
    m = example(name)
    a = m.run(1.0, dt=5e-3, method=method)
    b = m.run(1.0, dt=5e-3, method=method, engine="oracle")
    assert np.array_equal(a.t, b.t)
    assert np.array_equal(a.data, b.data)
    assert [(o.element, o.first_time, o.peak) for o in a.overloads] == \
           [(o.element, o.first_time, o.peak) for o in b.overloads]


def test_the_oracle_is_every_kernel_function_and_none_compiled():
    compiled = {n for n, f in vars(kernel).items() if isinstance(f, CPUDispatcher)}
    assert {"run", "_run_records", "_interp", "_factor", "_lu_solve"} <= compiled
    assert compiled <= set(vars(oracle.pure))
    for name in compiled:
        f = getattr(oracle.pure, name)
        # the same source (kernel.py, read again without numba): the same code, compiled nothing
        assert not isinstance(f, CPUDispatcher) and f.__code__ == getattr(kernel, name).py_func.__code__
        assert f.__code__.co_filename == kernel.__file__
        assert f.__globals__ is vars(oracle.pure)                   # calls one another, not the kernel
    assert oracle.run is oracle.pure.run and oracle.prepare is oracle.pure.prepare
