"""arrow_analog: the analog computer of the Avro Arrow flight simulator, at its patch panel.

The pipeline a patch goes through, one module a step::

    netlist   (YAML sheets -> Patch)        graph    (Patch -> networkx graph, passes)
    program   (graph -> flat arrays)        kernel   (numba fixed-step Runge-Kutta, 4 tableaux)
    recording (traces, overloads)           machine  (load(), Machine.run())

beneath them ``errors``, ``signals``, ``elements``, ``resources`` and
``cards``; beside them ``plots``; above them ``flight`` (the Arrow), ``cli``
and ``bench``.

>>> import arrow_analog
>>> m = arrow_analog.load_string('blocks: [{name: P1, kind: pot, in: +ref, k: 0.3, out: x}]')
>>> round(m.settle()["x"], 12)
30.0
"""
from .errors import AnalogError, LoopError, PatchError, SettingError

__version__ = "0.3.0"

#: the names the package gives, and the module each lives in: imported when first asked for, so that
#: ``import arrow_analog`` (and ``arrow-analog --version``) does not load numba, networkx or numpy
_LAZY = {"load": "machine", "load_string": "machine", "Machine": "machine", "Recording": "recording",
         "load_cards": "cards"}


def __getattr__(name):
    if name in _LAZY:
        from importlib import import_module
        value = getattr(import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))

__all__ = ["load", "load_string", "Machine", "Recording", "load_cards",
           "AnalogError", "PatchError", "SettingError", "LoopError", "__version__"]
