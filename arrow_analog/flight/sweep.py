"""Sweeps: a scenario flown over a grid or a list of cases, as a table of trims, modes, peaks and overloads.

A sweep file::

    sweep: Dutch roll damping over Mach and altitude, the augmentation out and in
    scenario: arrow_rudder_doublet.yaml    # the base case: a scenario file (relative to this file) or a shipped one
    grid:                                  # every combination of these axes (or cases:, a list of mappings)
      mach: [0.6, 0.9, 1.2, 1.5, 2.0]
      alt: [20000, 40000]
      dampers: [none, all]
    t_end: 10                              # optional: the scenario's run, changed (t_end, dt, every)
    peaks: [2b, r, p/4]                    # nets whose peaks each case reports (default: the scenario's record)
    plot: {x: mach, y: Dutch roll zeta}    # optional: a column against an axis, a line for each other axis value

What a case may change (a key of ``grid:`` with a list of values, or of each
mapping of ``cases:``):

==========================  ====================================================================
``mach``, ``alt``           the trim condition (0 < M ≤ 2.5; 0 to 80,000 ft)
``dampers``                 the augmentation switched in: all, none, or a list (``[pitch, yaw]``)
``cards``                   a card set by name (``cg29``; another in ``$ARROW_ANALOG_CARDS``),
                            for the reference's trim and the patch's cards alike
``inputs.CONTROL.PARAM``    a parameter of one of the scenario's inputs: ``inputs.dr.v`` is the
                            rudder doublet's size, deg; ``inputs.de.t`` its time
``set.BLOCK.PARAM``         a machine setting: a pot (``set.P_K12.k``: the yaw damper's yaw-rate
                            gain), a gain, a limit
==========================  ====================================================================

Each case is one row: ``case`` (1, 2, ...), the value of every key swept
(where a case does not give one, the scenario's, or the patch's setting),
``status`` (the run's, or why the case could not fly: no trim, a control
beyond its travel), the trim (``trim V`` ft/s, ``trim alpha``, ``trim theta``,
``trim de`` deg, ``trim pla``, ``trim thrust`` lb), the patch's modes with the
case's dampers and settings, named as :mod:`.modes` names them (``Dutch roll
zeta``, ``Dutch roll wn`` rad/s; a real root's ``tau``, its time constant, s,
or if unstable ``t2``, its time to double; a second root of one name is
``pitch subsidence 2 tau``), for each net of ``peaks`` its largest magnitude
(``peak 2b`` in its quantity's units, ``peak 2b V`` in machine volts), and the
overloads (``overloads``: how many amplifiers, ``overloaded``: which).

The file is checked as a scenario is, with the same bounded reader and the
same checks (:mod:`.scenario`): every problem at once, each as
``file:line: key: message`` in one :class:`SweepError`; at most
:data:`MAX_CASES` cases.  Nothing in it is executed.

:func:`fly_case` flies one case; :func:`run_sweep` flies them all, in this
process, in local processes (``jobs``), or on a Dask cluster
(``scheduler``): the same function on the same data, so the same rows.
"""
from __future__ import annotations

import copy
import csv
import itertools
import json
import math
import os
import pickle
import re
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

from ..cards import CardError, load_cards
from ..errors import LoopError, NonFiniteError, PatchError, Problem, SettingError
from ..machine import Machine
from ..netlist import read_yaml
from ..resources import data_root, shipped, write_whole
from ..safeyaml import Unreadable, read_text
from ..signals import signal_problem
from .modes import ORDER, patch_modes
from .reference import DAMPERS, Reference
from .scenario import (Scenario, ScenarioError, _line, _patch_of, _Reader, _shown, _suggest, build_machine, kept,
                       load_scenario, read_net_names, parse_dampers, run_problems, set_up)
from .trim import NoTrim, alt_problem, mach_problem

#: the most cases one sweep may have
MAX_CASES = 10_000
_KEYS = ("sweep", "scenario", "grid", "cases", "t_end", "dt", "every", "peaks", "plot")
#: what a case may change, besides inputs.CONTROL.PARAM and set.BLOCK.PARAM
CASE_KEYS = ("mach", "alt", "dampers", "cards")
#: the trim's columns: (column, the Trim's attribute)
TRIM_COLUMNS = (("trim V", "V"), ("trim alpha", "alpha"), ("trim theta", "theta"), ("trim de", "de"),
                ("trim pla", "pla"), ("trim thrust", "thrust"))
#: the words a mode's columns end in: an oscillation's ζ and ωn, a real root's time constant or time to double
MODE_WORDS = ("zeta", "wn", "tau", "t2")
#: the columns that hold text (the others hold numbers)
TEXT_COLUMNS = ("dampers", "cards", "status", "overloaded")


class SweepError(ScenarioError):
    """A sweep that cannot be run; ``problems`` lists every one found (file, line, key, message)."""


@dataclass
class Sweep:
    """A checked sweep: the base scenario, the cases (each ``{key: value}``), what each row reports."""

    title: str
    file: str
    scenario: Scenario
    keys: list                  # the keys swept, in the order the file gives them
    cases: list                 # [{key: value}], values as flown (dampers a tuple)
    peaks: list
    plot: dict | None = None
    lines: dict = field(default_factory=dict, repr=False)   # (case index, key) -> the line it was given at
    shipped_from: str = ""      # the package's data folder where the sweep was read (see scenario_of)

    def scenario_of(self, i: int) -> Scenario:
        """Case ``i`` (from 0) as a scenario: the base with the case's condition, dampers and inputs.

        A shipped patch (the Arrow's) is the one shipped where the case is flown: a Dask worker on
        another machine has the package in a folder of its own.  Any other patch is read from its path.
        """
        case, base = self.cases[i], self.scenario
        sc = replace(base, inputs=copy.deepcopy(base.inputs), ics=dict(base.ics), record=list(self.peaks),
                     origins=dict(base.origins))
        if self.shipped_from and Path(self.shipped_from) != data_root():
            try:
                sc.patch = data_root() / Path(base.patch).relative_to(self.shipped_from)
            except ValueError:
                pass
        at = {k: (self.file, self.lines.get((i, k)), k) for k in case}
        if "mach" in case:
            sc.mach, sc.origins["trim: mach"] = case["mach"], at["mach"]
        if "alt" in case:
            sc.alt, sc.origins["trim: alt"] = case["alt"], at["alt"]
        if "dampers" in case:
            sc.dampers = case["dampers"]
        for key, value in case.items():
            if key.startswith("inputs."):
                _, control, param = key.split(".", 2)
                (spec,) = sc.inputs[control].values()
                spec[param] = value
                sc.origins[f"inputs: {control}"] = at[key]
        sc.origins["record"] = (self.file, self.lines.get("peaks"), "peaks")
        return sc

    def settings_of(self, i: int) -> dict:
        """Case ``i``'s machine settings, ``{BLOCK.PARAM: value}``."""
        return {k[4:]: v for k, v in self.cases[i].items() if k.startswith("set.")}


def is_sweep(path) -> bool:
    """Whether a YAML file is a sweep: a line of it starts ``sweep:``."""
    p = Path(path)
    if not p.is_file():
        return False
    try:
        return re.search(r"^[\"']?sweep[\"']?[ \t]*:", read_text(p), re.M) is not None
    except Unreadable:
        return False


# --------------------------------------------------------------------------- reading and checking
def load_sweep(path) -> Sweep:
    """Read a sweep file and check it, its scenario and its cases against the patch: every problem
    found, at once, in one :class:`SweepError` (the scenario's own problems name the scenario)."""
    path = Path(path)
    where = str(path)
    try:
        doc = read_yaml(path)
    except PatchError as e:
        raise SweepError(e.problems) from None
    if not isinstance(doc, dict):
        raise SweepError(Problem(where, _line(doc), None, "a sweep is a mapping of " + ", ".join(_KEYS)
                                 + f", not {_shown(doc)}"))
    r = _Reader(where)
    r.keys(doc, _KEYS, None, "key")
    title = doc.get("sweep")
    if isinstance(title, bool) or not isinstance(title, (str, int, float)) or not str(title).strip():
        r.add(_line(doc, "sweep"), "sweep", f"a title, in text, not {_shown(title)}")

    sc = None
    if "scenario" not in doc:
        r.add(doc.line, "scenario", "missing: name the scenario the cases change (a file, or a shipped one)")
    elif not isinstance(doc["scenario"], str) or not doc["scenario"].strip():
        r.add(_line(doc, "scenario"), "scenario", f"a scenario file, as a path, not {_shown(doc['scenario'])}")
    else:
        name = doc["scenario"]
        p = Path(name) if Path(name).is_absolute() else path.parent / name
        if not p.exists() and shipped(name) is not None:
            p = shipped(name)
        if not p.is_file():
            r.add(_line(doc, "scenario"), "scenario", f"no scenario file {name!r} (beside the sweep, or shipped)")
        else:
            try:
                sc = load_scenario(p)
            except ScenarioError as e:
                r.problems.extend(e.problems)

    if sc is not None:
        for key in ("t_end", "dt", "every"):
            if key in doc:
                if key == "every":
                    value = r.number(doc, key, key, "a whole number ≥ 1 (record every n-th step)",
                                     lambda v: None if v >= 1 and v == int(v) else f"a whole number ≥ 1, not {v:g}")
                else:
                    value = r.number(doc, key, key, "a number of seconds > 0",
                                     lambda v: None if v > 0 else f"must be > 0, not {v:g}")
                if value is not None:
                    setattr(sc, key, int(value) if key == "every" else value)
                    sc.origins[key] = (where, _line(doc, key), key)

    keys, cases, lines = _read_cases(r, doc)
    patch = machine = None
    if sc is not None:
        patch, machine = _base_machine(r, doc, sc)
    peaks = _read_peaks(r, doc, sc, patch)
    if sc is not None and peaks is not None:
        for key, message in run_problems(sc.t_end, sc.dt, sc.every, len(peaks)):
            file, line, name = sc.at(key)
            r.problems.append(Problem(file, line, name, message))
    checked = []
    for i, case in enumerate(cases):
        checked.append(_check_case(r, case, i, lines, sc, machine))
    plot = _read_plot(r, doc, keys, peaks)
    if r.problems:
        raise SweepError(_sorted(r.problems, where))
    return Sweep(title=str(title), file=where, scenario=sc, keys=keys, cases=checked, peaks=peaks, plot=plot,
                 lines={**lines, "peaks": _line(doc, "peaks") if "peaks" in doc else None},
                 shipped_from=str(data_root()))


def _sorted(problems, where):
    """The sweep's own problems first, by line; then those of the files it names."""
    return sorted(problems, key=lambda p: (p.file != where, p.file, p.line or 0))


def _read_cases(r: _Reader, doc):
    """(keys, [{key: value as written}], {(case, key): line}) of the grid or the list of cases."""
    lines = {}
    if "grid" in doc and "cases" in doc:
        r.add(_line(doc, "cases"), "cases", "a sweep has a grid or a list of cases, not both")
        return [], [], lines
    if "grid" not in doc and "cases" not in doc:
        r.add(doc.line, None, "missing: give a grid (axes, each a list of values) or cases (a list of mappings)")
        return [], [], lines
    if "grid" in doc:
        grid = doc["grid"]
        if not isinstance(grid, dict) or not grid:
            r.add(_line(doc, "grid"), "grid", f"a mapping of axis: [values], e.g. {{mach: [0.9, 1.2]}}, not "
                                              f"{_shown(grid)}")
            return [], [], lines
        axes = {}
        for key, values in grid.items():
            label = f"grid: {key}"
            if not _known_key(r, grid, key, label):
                continue
            if not isinstance(values, list) or not values:
                r.add(_line(grid, key), label, f"a list of values, at least one, not {_shown(values)}")
                continue
            axes[key] = values
        n = math.prod(len(v) for v in axes.values()) if axes else 0
        if n > MAX_CASES:
            r.add(_line(doc, "grid"), "grid", f"{' × '.join(str(len(v)) for v in axes.values())} = {n:,} cases, "
                                              f"more than the {MAX_CASES:,} a sweep may have")
            return list(grid), [], lines
        keys = list(axes)
        cases = []
        for i, at in enumerate(itertools.product(*(range(len(v)) for v in axes.values()))):
            cases.append({k: axes[k][j] for k, j in zip(keys, at)})
            for k, j in zip(keys, at):          # each value at its own line
                item_lines = getattr(axes[k], "item_lines", None)
                lines[(i, k)] = item_lines[j] if item_lines else _line(grid, k)
        return list(grid), cases, lines
    raw = doc["cases"]
    if not isinstance(raw, list) or not raw:
        r.add(_line(doc, "cases"), "cases", f"a list of cases, each a mapping such as {{mach: 0.9, dampers: none}}, "
                                            f"not {_shown(raw)}")
        return [], [], lines
    if len(raw) > MAX_CASES:
        r.add(_line(doc, "cases"), "cases", f"{len(raw):,} cases, more than the {MAX_CASES:,} a sweep may have")
        return [], [], lines
    keys, cases = [], []
    for i, case in enumerate(raw):
        label = f"cases[{i + 1}]"
        if not isinstance(case, dict) or not case:
            line = raw.item_lines[i] if hasattr(raw, "item_lines") else _line(raw)
            r.add(line, label, f"a mapping of what the case changes, e.g. {{mach: 0.9}}, not {_shown(case)}")
            cases.append({})
            continue
        for key in case:
            if _known_key(r, case, key, label) and key not in keys:
                keys.append(key)
            lines[(i, key)] = _line(case, key)
        cases.append({k: v for k, v in case.items() if _pattern(k)})
    return keys, cases, lines


def _pattern(key) -> bool:
    """Whether ``key`` is one a case may change (its values are checked elsewhere)."""
    return isinstance(key, str) and (key in CASE_KEYS or re.fullmatch(r"inputs\.[^.\s]+\.[^.\s]+", key) is not None
                                     or re.fullmatch(r"set\.[^.\s]+(\.[^.\s]+)?", key) is not None)


def _known_key(r: _Reader, mapping, key, label) -> bool:
    if _pattern(key):
        return True
    forms = list(CASE_KEYS) + ["inputs.CONTROL.PARAM", "set.BLOCK.PARAM"]
    r.add(_line(mapping, key), label, f"unknown key {key!r} (a case changes: {', '.join(forms)})"
                                      f"{_suggest(key, CASE_KEYS)}")
    return False


def _base_machine(r: _Reader, doc, sc: Scenario):
    """The scenario's patch and its machine (for checking nets and settings), or (None, None) with a problem."""
    try:
        return _patch_of(sc.patch), _case_machine(sc, None)      # compiled once a process, as for the cases
    except (PatchError, CardError) as e:
        r.add(_line(doc, "scenario"), "scenario", f"its patch cannot be compiled: {e}")
        return None, None


def _read_peaks(r: _Reader, doc, sc, patch):
    """The nets whose peaks are reported: ``peaks``, or the scenario's record."""
    if "peaks" not in doc:
        return list(sc.record) if sc is not None else None
    return read_net_names(r, doc, "peaks", "[2b, r]", patch)


class _At(dict):
    """One value with its line, as the scenario's reader takes it (a mapping with ``key_lines``)."""

    def __init__(self, values, key_lines):
        super().__init__(values)
        self.key_lines = key_lines


def _check_case(r: _Reader, case: dict, i: int, lines: dict, sc, machine) -> dict:
    """One case's values checked, each at its line: the case as flown (dampers a tuple, numbers floats)."""
    out = {}
    for key, value in case.items():
        line, label = lines.get((i, key)), key
        holder_line = _At({key: value}, {key: line})
        if key in ("mach", "alt"):
            what, check = ("a Mach number", mach_problem) if key == "mach" else ("an altitude in feet", alt_problem)
            v = r.number(holder_line, key, label, what, check)
            if v is not None:
                out[key] = v
        elif key == "dampers":
            try:
                out[key] = parse_dampers(value, "dampers")
            except SettingError as e:
                r.add(line, label, str(e).removeprefix("dampers: "))
        elif key == "cards":
            if not isinstance(value, str) or not value.strip():
                r.add(line, label, f"a card set's name, e.g. cg29, not {_shown(value)}")
                continue
            try:
                load_cards(value)
            except CardError as e:
                r.add(line, label, str(e))
                continue
            out[key] = value
        elif key.startswith("inputs."):
            _, control, param = key.split(".", 2)
            v = r.number(holder_line, key, label, f"a number for {control}'s {param}")
            if v is None or sc is None:
                continue
            sig = sc.inputs.get(control)
            if sig is None:
                given = ", ".join(sc.inputs) or "none"
                r.add(line, label, f"the scenario has no input on {control} (its inputs: {given}): "
                                   "a case changes the size of an input the scenario gives")
                continue
            (shape, spec), = sig.items()
            if not isinstance(spec, dict):
                r.add(line, label, f"{control}'s input is a {shape}, which has no {param} to change")
                continue
            changed = {shape: {**spec, param: v}}
            problem = signal_problem(changed)
            if problem:
                r.add(line, label, f"{control}'s {shape} with {param} = {v:g}: {problem}")
                continue
            out[key] = v
        elif key.startswith("set."):
            v = r.number(holder_line, key, label, f"a number for {key[4:]}")
            if v is None or machine is None:
                continue
            try:
                machine.set(key[4:], v, machine.par.copy())
            except SettingError as e:
                r.add(line, label, str(e))
                continue
            out[key] = v
    return out


def _read_plot(r: _Reader, doc, keys, peaks):
    """``plot: {x: AXIS, y: COLUMN}`` checked: x a key swept with numbers, y a column a row can have."""
    if "plot" not in doc:
        return None
    plot = doc["plot"]
    if not isinstance(plot, dict):
        r.add(_line(doc, "plot"), "plot", f"a mapping {{x: AXIS, y: COLUMN}}, not {_shown(plot)}")
        return None
    r.keys(plot, ("x", "y"), "plot", "key")
    ok = True
    for k in ("x", "y"):
        if k not in plot:
            r.add(_line(plot), "plot", f"needs {k} (give {{x: AXIS, y: COLUMN}})")
            ok = False
        elif not isinstance(plot[k], str):
            r.add(_line(plot, k), f"plot: {k}", f"a column's name, in text, not {_shown(plot[k])}")
            ok = False
    if not ok:
        return None
    x, y = plot["x"], plot["y"]
    if keys and x not in keys:
        r.add(_line(plot, "x"), "plot: x", f"{x!r} is not swept (the keys swept: {', '.join(keys)})"
                                          f"{_suggest(x, keys)}")
        ok = False
    elif x in ("dampers", "cards"):
        r.add(_line(plot, "x"), "plot: x", f"{x} is not a number to draw along; draw against another axis "
                                          "(each of its values is a line)")
        ok = False
    if not _is_column(y, peaks or []):
        examples = ["Dutch roll zeta", "short period wn", "roll subsidence tau", "trim alpha", "overloads"]
        if peaks:
            examples.insert(3, f"peak {peaks[0]}")
        r.add(_line(plot, "y"), "plot: y", f"no column {y!r} (columns such as: {', '.join(examples)})"
                                          f"{_suggest(y, examples)}")
        ok = False
    return {"x": x, "y": y} if ok else None


def _is_column(name: str, peaks) -> bool:
    if name in [c for c, _ in TRIM_COLUMNS] or name == "overloads":
        return True
    if any(name in (f"peak {n}", f"peak {n} V") for n in peaks):
        return True
    m = re.fullmatch(r"(.+?)(?: (\d+))? (" + "|".join(MODE_WORDS) + ")", name)
    return m is not None and m[1] in ORDER


# --------------------------------------------------------------------------- one case
#: what a process has read and compiled for the cases it flies: the references and the compiled patches
#: (a Dask worker or a local process keeps them from one case, and one sweep, to the next)
_MADE: dict = {}


def _made(key, make):
    return kept(_MADE, key, make, 33)


def _case_machine(sc: Scenario, cards: str | None):
    """A fresh machine of the scenario's patch with its inputs (compiled once a process) and its card set."""
    patch = _patch_of(sc.patch)          # itself cached by the sheets' sizes and times: a sheet edited, a new one
    key = ("program", str(sc.patch), json.dumps(sc.inputs, sort_keys=True, default=str), cards)
    made_from, program = _MADE.get(key, (None, None))
    if made_from is not patch:
        program = build_machine(patch, sc.inputs, None if cards is None else load_cards(cards)).program
        if len(_MADE) > 32:
            _MADE.clear()
        _MADE[key] = (patch, program)
    return Machine(program)


def _case_reference(cards: str | None):
    return _made(("reference", cards), lambda: Reference(None if cards is None else load_cards(cards)))


def fly_case(sweep: Sweep, i: int) -> dict:
    """Case ``i`` (from 0) flown: its row (see the module's docstring).

    The scenario's own flight, through the scenario API: trimmed on the
    case's cards, checked (:func:`~.scenario.set_up`), the patch's modes
    with its dampers and settings, and the run.  A case that cannot fly
    (no trim, a control beyond its travel, a loop that does not settle, a
    net gone infinite) is a row too, its ``status`` saying why.
    """
    sc = sweep.scenario_of(i)
    cards = sweep.cases[i].get("cards")
    row = _axes(sweep, i, sc, cards)
    try:
        machine = _case_machine(sc, cards)
        for name, value in sweep.settings_of(i).items():       # pots stay set: the modes see them too
            machine.set(name, value)
        m, tr, st, _x0 = set_up(sc, _case_reference(cards), machine=machine)
        ms = patch_modes(m, tr, sc.dampers)
        rec = m.run(sc.t_end, dt=sc.dt, every=sc.every, record=sc.record, set=st, progress=False)
    except (NoTrim, ScenarioError, LoopError, NonFiniteError) as e:
        row["status"] = " ".join(str(e).split())
        return row
    row.update(case_columns(tr, ms, rec, sc.record, m))
    for key in sweep.keys:
        if key.startswith("set.") and key not in sweep.cases[i]:
            row[key] = machine.get(key[4:])
    return row


def _axes(sweep: Sweep, i: int, sc: Scenario, cards) -> dict:
    """The row's first columns: the case's number and the value of every key swept, as flown."""
    row = {"case": i + 1}
    for key in sweep.keys:
        if key == "mach":
            row[key] = sc.mach
        elif key == "alt":
            row[key] = sc.alt
        elif key == "dampers":
            d = tuple(sc.dampers)
            row[key] = "all" if d == DAMPERS else ("none" if not d else ",".join(d))
        elif key == "cards":
            row[key] = cards or "the patch's"
        elif key.startswith("inputs."):
            _, control, param = key.split(".", 2)
            (spec,) = sc.inputs[control].values()
            row[key] = float(spec[param]) if param in spec else None
        else:
            row[key] = sweep.cases[i].get(key)           # set.*: the patch's own filled in once flown
    row["status"] = ""
    return row


def case_columns(tr, ms, rec, peaks, machine) -> dict:
    """A flown case's columns: the run's status, the trim, the modes, the peaks, the overloads.

    Apart from flying, so that any way of flying the cases (one run after another, or a batch of
    them) makes its rows the same way.
    """
    out = {"status": rec.status}
    for column, attr in TRIM_COLUMNS:
        out[column] = float(getattr(tr, attr))
    out.update(mode_columns(ms))
    volts = rec.peaks()
    for n in peaks:
        scale = rec.nets[n].scale
        out[f"peak {n}"] = volts[n] / abs(scale) if scale else math.nan
        out[f"peak {n} V"] = volts[n]
    out["overloads"] = len(rec.overloads)
    out["overloaded"] = " ".join(o.element for o in rec.overloads) or None
    return out


def mode_columns(ms) -> dict:
    """The modes' columns: ``NAME zeta``, ``NAME wn`` of an oscillation; ``NAME tau`` (stable) or
    ``NAME t2`` (unstable) of a real root; a second root of one name is ``NAME 2 ...``.  The heading,
    always neutral, has none."""
    out, seen = {}, {}
    for m in ms:
        if m.name == "heading":
            continue
        seen[m.name] = seen.get(m.name, 0) + 1
        name = m.name if seen[m.name] == 1 else f"{m.name} {seen[m.name]}"
        if m.oscillatory:
            out[f"{name} zeta"], out[f"{name} wn"] = float(m.zeta), float(m.wn)
        elif m.unstable:
            out[f"{name} t2"] = float(m.time_to_double)
        else:
            out[f"{name} tau"] = float(m.time_constant)
    return out


def columns(sweep: Sweep, rows) -> list:
    """The table's columns in order: case, the keys swept, status, the trim, the modes (in
    :data:`~.modes.ORDER`), the peaks, the overloads."""
    head = ["case", *sweep.keys, "status"] + [c for c, _ in TRIM_COLUMNS]
    tail = [f"peak {n}{v}" for n in sweep.peaks for v in ("", " V")] + ["overloads", "overloaded"]
    modes = []
    for row in rows:
        for c in row:
            if c not in head and c not in tail and c not in modes:
                modes.append(c)

    def order(c):
        m = re.fullmatch(r"(.+?)(?: (\d+))? (" + "|".join(MODE_WORDS) + ")", c)
        base = m[1] if m else c
        return (ORDER.index(base) if base in ORDER else len(ORDER), int(m[2] or 1) if m else 0,
                MODE_WORDS.index(m[3]) if m else 0)
    return head + sorted(modes, key=order) + tail


# --------------------------------------------------------------------------- every case
def run_sweep(sweep: Sweep, jobs: int | None = None, scheduler=None, progress=None) -> tuple[list, bool]:
    """Fly every case: (rows in case order, whether all were flown).

    ``jobs`` local processes (default: one a core; 1: in this process), or
    the Dask cluster whose scheduler is at ``scheduler`` (an address, or a
    ``distributed.Client``).  ``progress(done, total)`` is called as cases
    finish.  Ctrl-C stops the sweep: the rows flown so far are returned,
    with False.
    """
    n = len(sweep.cases)
    done = {}

    def finished(row):
        done[row["case"]] = row
        if progress:
            progress(len(done), n)
    try:
        if scheduler is not None:
            _on_dask(sweep, scheduler, finished)
        else:
            jobs = min(jobs or os.cpu_count() or 1, n)
            if jobs <= 1:
                for i in range(n):
                    finished(fly_case(sweep, i))
            else:
                _in_processes(sweep, jobs, finished)
    except KeyboardInterrupt:
        return [done[k] for k in sorted(done)], False
    return [done[k] for k in sorted(done)], True


def start_method() -> str:
    """How local workers start: forked on Linux while this process runs one thread (a worker then has
    at once the patch, cards and kernels this process has read and compiled), else spawned (a worker
    imports, reads and compiles once, for every case it is given; macOS's system libraries are not
    safe to fork)."""
    import multiprocessing
    import threading
    if sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods() \
            and threading.active_count() == 1:
        return "fork"
    return "spawn"


def _in_processes(sweep: Sweep, jobs: int, finished):
    import concurrent.futures as cf
    import multiprocessing
    method, todo = start_method(), range(len(sweep.cases))
    if method == "fork":        # the first case flown here loads the kernels, which every worker forked then has
        finished(fly_case(sweep, 0))
        todo = range(1, len(sweep.cases))
    # a spawned worker imports numba afresh: it starts with NUMBA_NUM_THREADS=1 in its environment (set
    # here only while the workers start; never for a forked one, whose numba is this process's, read)
    before = os.environ.get("NUMBA_NUM_THREADS")
    if method != "fork":
        os.environ["NUMBA_NUM_THREADS"] = "1"
    try:
        pool = cf.ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context(method),
                                      initializer=_start_worker, initargs=(pickle.dumps(sweep),))
        futures = [pool.submit(_worker_case, i) for i in todo]
    finally:
        if method != "fork":
            if before is None:
                os.environ.pop("NUMBA_NUM_THREADS", None)
            else:
                os.environ["NUMBA_NUM_THREADS"] = before
    try:
        for f in cf.as_completed(futures):
            finished(f.result())
    except BaseException:                           # Ctrl-C: the workers stop now, not after the cases in hand
        if hasattr(pool, "terminate_workers"):      # Python 3.14
            pool.terminate_workers()
        else:
            for process in list(getattr(pool, "_processes", {}).values()):
                process.terminate()
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown()


_WORKER_SWEEP = None


def _start_worker(data: bytes):
    """A local worker's start: one numba thread, Ctrl-C left to the parent, the sweep read."""
    global _WORKER_SWEEP
    import signal
    import numba
    numba.set_num_threads(1)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _WORKER_SWEEP = pickle.loads(data)


def _worker_case(i: int) -> dict:
    return fly_case(_WORKER_SWEEP, i)


def _dask_case(sweep: Sweep, i: int) -> dict:
    """A case on a Dask worker: numba at one thread for it (the worker's processes and threads are the
    cores).  The environment is not touched: numba refuses a changed NUMBA_NUM_THREADS once its threads
    run, and a worker may share its process with the client (a LocalCluster without processes)."""
    import numba
    numba.set_num_threads(1)
    return fly_case(sweep, i)


class SchedulerError(SweepError):
    """A Dask scheduler that cannot be used: dask missing, or nothing answering at the address."""


def connect(address, timeout: float = 10.0):
    """A ``distributed.Client`` of the scheduler at ``address``, or :class:`SchedulerError` saying why not.

    A ``HOST:PORT`` address (``tcp://`` or ``tls://`` before it, or nothing) is first tried with a plain
    connection, so that nothing answering there is said in one line, without Dask's retries.
    """
    try:
        from distributed import Client
    except ImportError:
        raise SchedulerError(Problem("--scheduler", None, None, "needs Dask's distributed scheduler: "
                                     "pip install 'arrow_analog[cluster]'")) from None
    import socket
    text = str(address).strip()
    m = re.fullmatch(r"(?:(?:tcp|tls)://)?\[?([^\s\[\]/]+?)\]?:(\d{1,5})", text)
    if m:
        try:
            socket.create_connection((m[1], int(m[2])), timeout=timeout).close()
        except (OSError, ValueError, OverflowError) as e:
            raise SchedulerError(Problem("--scheduler", None, None, f"nothing answers at {text}: "
                                         f"{getattr(e, 'strerror', None) or e}")) from None
    elif not re.fullmatch(r"[a-z][a-z0-9+.-]*://\S+", text):
        raise SchedulerError(Problem("--scheduler", None, None, f"{text!r} is not a scheduler's address "
                                     "(HOST:PORT, or tcp://HOST:PORT)"))
    try:
        return Client(text, timeout=timeout, set_as_default=False)
    except (OSError, TimeoutError, ValueError, TypeError) as e:
        raise SchedulerError(Problem("--scheduler", None, None, f"no Dask scheduler answered at {text} "
                                     f"within {timeout:g} s ({' '.join(str(e).split())[:200]})")) from None


def _on_dask(sweep: Sweep, scheduler, finished):
    from distributed import Client, as_completed
    client = scheduler if isinstance(scheduler, Client) else connect(scheduler)
    try:
        shared = client.scatter(sweep, broadcast=True)        # one copy a worker, not one a case
        futures = [client.submit(_dask_case, shared, i, pure=False) for i in range(len(sweep.cases))]
        try:
            for f in as_completed(futures, loop=client.loop):
                finished(f.result())
        except BaseException:
            client.cancel(futures)
            raise
    finally:
        if client is not scheduler:
            client.close()


# --------------------------------------------------------------------------- the table
def write_csv(rows, cols, path) -> Path:
    """The rows as CSV (numbers as Python writes them back exactly; a cell with nothing is empty),
    whole or not at all (a temporary file renamed over ``path``)."""
    def write(tmp):
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(cols)
            for row in rows:
                w.writerow(["" if row.get(c) is None else repr(row[c]) if isinstance(row[c], float)
                            else row[c] for c in cols])
    return write_whole(path, write)


def read_csv(path) -> list:
    """A sweep's CSV table back as rows: numbers as numbers, an empty cell as None."""
    rows = []
    with open(path, newline="", encoding="utf-8") as f:
        for raw in csv.DictReader(f):
            row = {}
            for c, v in raw.items():
                if v == "":
                    row[c] = None
                elif c in TEXT_COLUMNS:
                    row[c] = v
                elif c in ("case", "overloads"):
                    row[c] = int(v)
                else:
                    row[c] = float(v)
            rows.append(row)
    return rows


def has_parquet() -> bool:
    """Whether pyarrow is installed (the ``cluster`` extra), to write Parquet."""
    import importlib.util
    return importlib.util.find_spec("pyarrow") is not None


def write_parquet(rows, cols, path) -> Path:
    """The rows as Parquet (pyarrow; text columns as strings, the others as numbers), whole or not at all."""
    import pyarrow as pa
    import pyarrow.parquet as pq
    types = {c: pa.string() if c in TEXT_COLUMNS else pa.int64() if c in ("case", "overloads") else pa.float64()
             for c in cols}
    table = pa.table({c: pa.array([row.get(c) for row in rows], type=types[c]) for c in cols})
    return write_whole(path, lambda tmp: pq.write_table(table, tmp))


def read_parquet(path) -> list:
    """A sweep's Parquet table back as rows."""
    import pyarrow.parquet as pq
    return pq.read_table(path).to_pylist()


def default_plot(sweep: Sweep, rows) -> dict | None:
    """What to draw when the file does not say: the first numeric axis, against the first ζ found
    (else the first peak)."""
    x = next((k for k in sweep.keys if k not in ("dampers", "cards")), None)
    cols = columns(sweep, rows)
    y = next((c for c in cols if c.endswith(" zeta")), None) or next((c for c in cols if c.startswith("peak ")), None)
    return {"x": x, "y": y} if x and y else None


def plot_lines(sweep: Sweep, rows, x: str, y: str) -> list:
    """The plot's lines: ``[(label, [(x, y), ...])]``, one for each value of the other keys swept,
    each sorted along x (a case without the column is left out)."""
    others = [k for k in sweep.keys if k != x]
    lines = {}
    for row in rows:
        if row.get(y) is None or row.get(x) is None:
            continue
        label = ", ".join(f"{k} {_cell(row.get(k))}" for k in others)
        lines.setdefault(label, []).append((row[x], row[y]))
    return [(label, sorted(pts)) for label, pts in lines.items()]


def _cell(v) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


class Progress:
    """A sweep's progress bar on stderr: cases done of all, time taken and left."""

    def __init__(self, stream=None):
        self.stream = stream or sys.stderr
        self.started = time.perf_counter()

    def __call__(self, done: int, total: int):
        elapsed = time.perf_counter() - self.started
        frac = done / total if total else 1.0
        left = f", about {elapsed / done * (total - done):.0f} s left" if 0 < done < total else ""
        self.stream.write(f"\r  sweep [{'#' * int(30 * frac):<30}] {done}/{total} cases, {elapsed:.0f} s{left}   ")
        if done == total:
            self.stream.write("\n")
        self.stream.flush()

    def end(self):
        self.stream.write("\n")
        self.stream.flush()


__all__ = ["Sweep", "SweepError", "SchedulerError", "load_sweep", "is_sweep", "fly_case", "case_columns",
           "mode_columns", "columns", "run_sweep", "connect", "write_csv", "read_csv", "write_parquet",
           "read_parquet", "has_parquet", "default_plot", "plot_lines", "Progress", "MAX_CASES"]
