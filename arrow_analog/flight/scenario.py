"""Scenarios: a starting condition, pilot inputs and a run length for the Arrow patch, as data.

A scenario file::

    scenario: 1 degree elevator doublet at M 0.9, 30,000 ft
    patch: ../patches/arrow          # relative to this file (default: the Arrow patch shipped)
    trim: {mach: 0.9, alt: 30000}    # the start: steady level flight (the reference's trim)
    ics: {beta: 2.0, phi: 10.0}      # optional: states set explicitly, on top of the trim
                                     # (V ft/s, alpha beta phi theta psi deg, p q r deg/s, h ft)
    inputs:                          # added to the trim, in the control's units
      de: {doublet: {t: 1.0, width: 1.0, v: 1.0}}      # deg
      pla: {step: {t: 5, v: 0.1}}                      # power lever
    t_end: 30
    dt: 0.001
    record: [2a, 2q, 2th, -V/50, h/800, 10nz]          # nets (default: the states and n_z)
    dampers: all                     # the augmentation switched in: all (default), none, or a list
                                     # of pitch, roll, yaw, yaw-variable, rudder-actuator

Input shapes are those of the ``input`` element (step, ramp, pulse, doublet,
sine, table, constant).  Files are read with ``yaml.safe_load``; nothing in
them is executed.

The inputs are an overlay on the patch's control inputs, found by their
nets' quantities (:func:`~arrow_analog.flight.arrow.control_inputs`): the
loaded patch is not edited.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from ..cards import load_cards
from ..errors import AnalogError
from ..machine import Machine
from ..netlist import Patch, load_patch
from ..program import compile_patch
from ..signals import signal_problem
from .arrow import DEFAULT_RECORD, PATCH, control_inputs, settings
from .reference import CONTROLS, DAMPERS, STATE, Reference
from .trim import trim

_KEYS = {"scenario", "patch", "trim", "ics", "inputs", "t_end", "dt", "record", "every", "dampers"}


def parse_dampers(value, where: str = "dampers") -> tuple:
    """``all``, ``none``, a comma-separated string or a list of :data:`~.reference.DAMPERS` -> a tuple of them.

    >>> parse_dampers("none"), parse_dampers("pitch, roll")
    ((), ('pitch', 'roll'))
    """
    if value in (None, "all"):
        return DAMPERS
    if value == "none" or value == []:
        return ()
    names = [v.strip() for v in value.split(",")] if isinstance(value, str) else value
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise ScenarioError(f"{where}: all, none, or a list of {', '.join(DAMPERS)}")
    for n in names:
        if n not in DAMPERS:
            raise ScenarioError(f"{where}: unknown damper {n!r} (dampers: {', '.join(DAMPERS)}; or all, none)")
    return tuple(d for d in DAMPERS if d in names)


class ScenarioError(AnalogError, ValueError):
    """A scenario file that cannot be flown; the message names the file and the key."""


@dataclass
class Scenario:
    """What to fly: the patch, the trim condition (Mach, ft), explicit ics, the pilot's inputs, the run."""

    name: str
    patch: Path
    mach: float
    alt: float
    inputs: dict = field(default_factory=dict)
    ics: dict = field(default_factory=dict)
    t_end: float = 30.0
    dt: float = 1e-3
    every: int = 1
    record: list = field(default_factory=lambda: list(DEFAULT_RECORD))
    file: str = "<scenario>"
    dampers: tuple = DAMPERS          # the augmentation switched in (all by default: the aircraft as it flew)


def is_scenario(path) -> bool:
    """Whether a YAML file is a scenario (it has a top-level ``scenario`` key)."""
    p = Path(path)
    if not p.is_file():
        return False
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (yaml.YAMLError, OSError, UnicodeDecodeError):
        return False
    return isinstance(doc, dict) and "scenario" in doc


def load_scenario(path) -> Scenario:
    path = Path(path)
    where = str(path)
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as e:
        raise ScenarioError(f"{where}: cannot read: {e}") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f":{mark.line + 1}" if mark else ""
        raise ScenarioError(f"{where}{line}: YAML: {getattr(e, 'problem', e)}") from None
    if not isinstance(doc, dict):
        raise ScenarioError(f"{where}: a scenario is a mapping (scenario, patch, trim, inputs, t_end)")
    extra = set(doc) - _KEYS
    if extra:
        raise ScenarioError(f"{where}: unknown key {sorted(extra)[0]!r} (keys: {', '.join(sorted(_KEYS))})")
    condition = doc.get("trim") or {}
    if not isinstance(condition, dict) or set(condition) - {"mach", "alt"} or not all(
            isinstance(condition.get(k), (int, float)) for k in ("mach", "alt")):
        raise ScenarioError(f"{where}: trim: give {{mach: M, alt: FT}}")
    ics = doc.get("ics") or {}
    if not isinstance(ics, dict):
        raise ScenarioError(f"{where}: ics: a mapping of state: value ({', '.join(STATE)})")
    for name, value in ics.items():
        if name not in STATE:
            raise ScenarioError(f"{where}: ics: unknown state {name!r} (states: {', '.join(STATE)})")
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ScenarioError(f"{where}: ics: {name}: a number, not {value!r}")
    inputs = doc.get("inputs") or {}
    if not isinstance(inputs, dict):
        raise ScenarioError(f"{where}: inputs: a mapping of control: signal")
    for name, sig in inputs.items():
        if name not in CONTROLS:
            raise ScenarioError(f"{where}: inputs: unknown control {name!r} (controls: {', '.join(CONTROLS)})")
        problem = signal_problem(sig)
        if problem:
            raise ScenarioError(f"{where}: inputs: {name}: {problem}")
    patch = Path(doc["patch"]) if "patch" in doc else PATCH
    if not patch.is_absolute():
        patch = (path.parent / patch).resolve()
    record = doc.get("record", DEFAULT_RECORD)
    if not isinstance(record, list) or not all(isinstance(n, str) for n in record):
        raise ScenarioError(f"{where}: record: a list of net names")
    for key in ("t_end", "dt"):
        if key in doc and (not isinstance(doc[key], (int, float)) or doc[key] <= 0):
            raise ScenarioError(f"{where}: {key}: a positive number of seconds")
    dampers = parse_dampers(doc.get("dampers", "all"), f"{where}: dampers")
    return Scenario(name=str(doc.get("scenario", path.stem)), patch=patch, mach=float(condition["mach"]),
                    alt=float(condition["alt"]), inputs=dict(inputs), ics={k: float(v) for k, v in ics.items()},
                    t_end=float(doc.get("t_end", 30.0)), dt=float(doc.get("dt", 1e-3)), every=int(doc.get("every", 1)),
                    record=record, file=where, dampers=dampers)


@dataclass
class Flight:
    """A flown scenario: the machine, its recording, the trim it started from."""

    scenario: Scenario
    machine: object
    recording: object
    trim: object
    settings: dict
    start: object = None          # the state flown from: the trim, with any explicit ics


#: sheets and card sets already read, by what they were read from: a scenario flies many times, and
#: reading YAML takes a second a time (a sheet edited since is read again; a card file is not)
_READ: dict = {}


def _read(key, load):
    if key not in _READ:
        if len(_READ) > 8:
            _READ.clear()
        _READ[key] = load()
    return _READ[key]


def _patch_of(path) -> Patch:
    path = Path(path)
    files = sorted(path.glob("*.yaml")) if path.is_dir() else [path]
    stamp = tuple((f.name, f.stat().st_mtime_ns, f.stat().st_size) for f in files if f.exists())
    return _read(("patch", str(path.resolve()), stamp), lambda: load_patch(path))


def _cards_of(patch: Patch):
    if not any("card" in b.options for b in patch.blocks.values()):
        return None
    name = patch.card_set or "cg29"
    return _read(("cards", name, os.environ.get("ARROW_ANALOG_CARDS")), lambda: load_cards(name))


def _reference() -> Reference:
    return _read(("reference",), Reference)


def build_machine(patch, inputs: dict) -> Machine:
    """The patch (a path, or a loaded :class:`~arrow_analog.netlist.Patch`) compiled with the inputs' signals.

    ``inputs`` maps a control to its signal, in the control's units; each goes
    on the control's input block as an overlay: the patch is not edited.
    """
    p = patch if isinstance(patch, Patch) else _patch_of(patch)
    blocks = control_inputs(p)
    overlay = {blocks[name][0]: {"signal": sig, "units": "eng"} for name, sig in inputs.items()}
    return Machine(compile_patch(p, cards=_cards_of(p), inputs=overlay))


def set_up(sc: Scenario, ref=None):
    """The scenario's start on the machine: (machine, trim, settings, start state).

    The reference is trimmed at the scenario's condition, any explicit ``ics``
    go on top of the trim, and ``settings`` are the machine settings there,
    with the scenario's dampers switched in (the trim is theirs too: at a
    wings-level trim they command nothing).
    """
    tr = trim(sc.mach, sc.alt, ref or _reference())
    m = build_machine(sc.patch, sc.inputs)
    x0 = tr.state.copy()
    for name, value in sc.ics.items():
        x0[STATE.index(name)] = value
    return m, tr, settings(m, x0, tr.controls, dampers=sc.dampers), x0


def fly(sc: Scenario, ref=None, progress=None, method: str = "rk4", set: dict | None = None,
        halt_on_overload: bool = False) -> Flight:
    """Trim the reference at the scenario's condition, set the patch there, and run it.

    ``set`` (``{"BLOCK.PARAM": value}``) is applied on top of the trim's machine settings.
    """
    m, tr, st, x0 = set_up(sc, ref)
    st.update(set or {})
    rec = m.run(sc.t_end, dt=sc.dt, every=sc.every, record=sc.record, set=st, progress=progress,
                method=method, halt_on_overload=halt_on_overload)
    return Flight(sc, m, rec, tr, st, x0)
