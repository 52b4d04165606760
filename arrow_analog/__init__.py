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
from .cards import load_cards
from .errors import AnalogError, LoopError, PatchError, SettingError
from .machine import Machine, load, load_string
from .recording import Recording

__version__ = "0.2.0"

__all__ = ["load", "load_string", "Machine", "Recording", "load_cards",
           "AnalogError", "PatchError", "SettingError", "LoopError", "__version__"]
