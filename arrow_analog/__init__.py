"""arrow_analog: the analog computer of the Avro Arrow flight simulator, at its patch panel.

The pipeline a patch goes through, one module a step::

    netlist  (YAML sheets -> Patch)      graph   (Patch -> networkx graph, passes)
    program  (graph -> flat arrays)      kernel  (numba fixed-step RK4/Euler)
    recording (traces, overloads)        machine (load(), Machine.run())

>>> import arrow_analog
>>> m = arrow_analog.load_string('blocks: [{name: P1, kind: pot, in: +ref, k: 0.3, out: x}]')
>>> round(m.settle()["x"], 12)
30.0
"""
from .machine import LoopError, Machine, load, load_string
from .netlist import PatchError
from .recording import Recording

__version__ = "0.2.0"


def __getattr__(name):
    if name == "load_cards":
        from .cards import load_cards
        return load_cards
    raise AttributeError(name)


__all__ = ["load", "load_string", "Machine", "Recording", "PatchError", "LoopError", "load_cards"]
