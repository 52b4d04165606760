"""The errors the package raises about what it was given: one base, so a caller catches one type.

Every error about a patch, a card set, a setting, a scenario or a run is an
:class:`AnalogError`; the ``arrow-analog`` command catches that one type and
prints its message (which names the file, line and element, or the setting).
Each is also the builtin error a Python caller would expect (``ValueError``
for bad data, ``KeyError`` for an unknown name, ``RuntimeError`` for a loop
that did not settle), so ``except ValueError`` keeps working.

=======================  ======================================================================  ============================
error                    raised when                                                             also a
=======================  ======================================================================  ============================
:class:`PatchError`      a patch cannot be loaded or compiled                                    ``ValueError``
:class:`SettingError`    a block, parameter, net or mode is unknown, or a value is out of range  ``KeyError``, ``ValueError``
:class:`LoopError`       a high-gain loop did not settle                                         ``RuntimeError``
:class:`NonFiniteError`  a net went NaN or infinite during a run                                 ``ArithmeticError``
``CardError``            a card set cannot be read (:mod:`.cards`)                               ``ValueError``
``ScenarioError``        a scenario cannot be flown                                              ``ValueError``
``NoTrim``               no steady flight at a condition                                         ``ValueError``
=======================  ======================================================================  ============================

>>> issubclass(PatchError, AnalogError) and issubclass(SettingError, KeyError)
True
>>> str(SettingError("no block 'P9'"))       # plain text, not KeyError's quoted repr
"no block 'P9'"
"""
from __future__ import annotations

from dataclasses import dataclass


class AnalogError(Exception):
    """Something the package was given cannot be run; the message says what and where."""

    def __str__(self) -> str:
        return str(self.args[0]) if len(self.args) == 1 else super().__str__()


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a patch, where it is."""

    file: str
    line: int | None
    element: str | None
    message: str

    def __str__(self) -> str:
        where = self.file if self.line is None else f"{self.file}:{self.line}"
        return f"{where}: {self.element}: {self.message}" if self.element else f"{where}: {self.message}"


class PatchError(AnalogError, ValueError):
    """A patch that cannot be run; ``problems`` lists every one found."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class SettingError(AnalogError, KeyError, ValueError):
    """An unknown block, parameter, net or mode, or a value outside its range."""


class LoopError(AnalogError, RuntimeError):
    """A high-gain loop that did not settle (names its blocks and the time)."""


class NonFiniteError(AnalogError, ArithmeticError):
    """A net went NaN or infinite: the run stopped there.

    ``element`` is the block whose output went first (in settling order),
    ``net`` its output, ``time`` the instant, and ``recording`` what was
    recorded up to the step before.
    """

    def __init__(self, message, element=None, net=None, time=None, recording=None):
        super().__init__(message)
        self.element, self.net, self.time, self.recording = element, net, time, recording


__all__ = ["AnalogError", "Problem", "PatchError", "SettingError", "LoopError", "NonFiniteError"]
