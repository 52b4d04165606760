"""YAML sheets → a validated :class:`Patch`, every element with its file and line.

A patch is data.  Sheets are read with a SafeLoader subclass that only adds
line numbers: no YAML object tags, nothing in a patch is executed.  A patch
may be one file or a folder of sheet files (``*.yaml``, read in name order)
that share net names, as the report's circuit sheets share trunk lines.

A sheet::

    sheet: "3.4"                      # optional: the sheet's number or name
    title: Pitch equation             # optional
    card_set: cg29                    # optional: the function-card set
    nets:                             # the signals, with their scaling
      q:   {quantity: pitch rate, unit: deg/s, scale: 2}     # 2 V per deg/s
      -q:  {quantity: pitch rate, unit: deg/s, scale: -2}
    blocks:
      - name: I4                      # unique over the whole patch
        kind: integrator              # a kind of arrow_analog.elements.KINDS
        in: {qdot: 0.1, -q: {R: 10}}  # net: gain, or net: {R: megohms}
        out: -q
        ic: 0
        source: "eq. pitch (sheet 1)" # provenance: card, equation or "reconstructed: why"

Every problem found is collected (not just the first) and raised together
as a :class:`PatchError` whose lines read ``file:line: element: message``.

>>> p = loads('''
... blocks:
...   - {name: P1, kind: pot, in: +ref, k: 0.25, out: x}
... ''')
>>> p.blocks["P1"].params["k"], p.blocks["P1"].nets["in"]
(0.25, '+ref')
>>> loads('blocks: [{name: P1, kind: pot, in: +ref, k: 1.5, out: x}]')
Traceback (most recent call last):
...
arrow_analog.errors.PatchError: <string>:1: P1: k = 1.5 is outside [0, 1]
"""
from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from .elements import BUILTIN_NETS, KINDS, MACHINE_UNIT, Kind
from .errors import PatchError, Problem


# --------------------------------------------------------------------------- data
@dataclass
class Net:
    """A trunk line: a named voltage standing for ``scale`` volts per ``unit`` of ``quantity``."""

    name: str
    quantity: str
    unit: str
    scale: float
    file: str = "<builtin>"
    line: int | None = None
    declared: bool = True


@dataclass
class Block:
    """One element placed on the patch panel."""

    name: str
    kind: Kind
    file: str
    line: int | None
    sums: dict = field(default_factory=dict)     # port -> [(net, gain)]
    nets: dict = field(default_factory=dict)     # single-net port -> net
    servo: str | None = None                     # the shaft it reads
    outs: dict = field(default_factory=dict)     # output port -> net
    params: dict = field(default_factory=dict)   # numeric parameters
    options: dict = field(default_factory=dict)  # non-numeric keys
    source: str = ""
    sheet: str = ""

    @property
    def where(self) -> str:
        return f"{self.file}:{self.line}"

    def input_nets(self):
        """Every net this block reads, with the port it enters by."""
        for port, terms in self.sums.items():
            for net, _gain in terms:
                yield port, net
        for port, net in self.nets.items():
            yield port, net


@dataclass
class Patch:
    """A whole patch: its nets and blocks, from one or more sheet files."""

    nets: dict
    blocks: dict
    files: list
    card_set: str | None = None
    title: str = ""

    def problem(self, block_name: str, message: str) -> Problem:
        b = self.blocks[block_name]
        return Problem(b.file, b.line, b.name, message)


# --------------------------------------------------------------------------- YAML with lines
class _Mapping(dict):
    line: int = 0
    key_lines: dict


class _List(list):
    line: int = 0


class LinedSafeLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that records each mapping's and key's line (1-based)."""

    def construct_mapping(self, node, deep=False):
        self.flatten_mapping(node)
        m = _Mapping()
        m.line = node.start_mark.line + 1
        m.key_lines = {}
        for key_node, value_node in node.value:
            key = self.construct_object(key_node, deep=deep)
            if not isinstance(key, (str, int, float, bool)) or key is None:
                raise yaml.constructor.ConstructorError(
                    None, None, "a mapping key must be a plain scalar", key_node.start_mark)
            key = str(key)
            if key in m:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark)
            m[key] = self.construct_object(value_node, deep=deep)
            m.key_lines[key] = key_node.start_mark.line + 1
        return m

    def construct_sequence(self, node, deep=False):
        seq = _List(self.construct_object(child, deep=deep) for child in node.value)
        seq.line = node.start_mark.line + 1
        return seq


LinedSafeLoader.add_constructor("tag:yaml.org,2002:map", LinedSafeLoader.construct_mapping)
LinedSafeLoader.add_constructor("tag:yaml.org,2002:seq", LinedSafeLoader.construct_sequence)


def _parse_yaml(text: str, filename: str):
    try:
        return yaml.load(text, Loader=LinedSafeLoader)  # SafeLoader subclass: data only
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = mark.line + 1 if mark else None
        raise PatchError([Problem(filename, line, None, f"YAML: {e.problem or e.context}")]) from None
    except yaml.YAMLError as e:
        raise PatchError([Problem(filename, None, None, f"YAML: {e}")]) from None


# --------------------------------------------------------------------------- loading
_SHEET_KEYS = {"sheet", "title", "card_set", "nets", "blocks", "notes"}
_NET_KEYS = {"quantity", "unit", "scale", "note"}
_COMMON_KEYS = {"name", "kind", "source", "note"}


def load_patch(path) -> Patch:
    """Read a patch file, or every ``*.yaml`` sheet in a folder, into a :class:`Patch`."""
    path = Path(path)
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.suffix in (".yaml", ".yml"))
        if not files:
            raise PatchError([Problem(str(path), None, None, "no .yaml sheet files in this folder")])
    elif path.exists():
        files = [path]
    else:
        raise PatchError([Problem(str(path), None, None, "no such patch file or folder")])
    sheets = []
    for f in files:
        try:
            text = f.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as e:
            raise PatchError([Problem(str(f), None, None, f"cannot read: {e}")]) from None
        sheets.append((str(f), text))
    return build_patch(sheets)


def loads(text: str, filename: str = "<string>") -> Patch:
    """A patch from YAML text (one sheet)."""
    return build_patch([(filename, text)])


def build_patch(sheets) -> Patch:
    """A patch from ``[(filename, yaml_text_or_dict), ...]``; raises :class:`PatchError`."""
    problems: list[Problem] = []
    nets: dict[str, Net] = {n: Net(n, "reference" if v else "ground", "V", 1.0) for n, v in BUILTIN_NETS.items()}
    blocks: dict[str, Block] = {}
    card_set = None
    titles = []
    for filename, doc in sheets:
        if isinstance(doc, str):
            try:
                doc = _parse_yaml(doc, filename)
            except PatchError as e:
                problems.extend(e.problems)
                continue
        if doc is None:
            problems.append(Problem(filename, None, None, "empty sheet"))
            continue
        if not isinstance(doc, dict):
            problems.append(Problem(filename, getattr(doc, "line", 1), None,
                                    "a sheet is a mapping with 'nets' and 'blocks'"))
            continue
        line_of = getattr(doc, "key_lines", {}).get
        for key in doc:
            if key not in _SHEET_KEYS:
                problems.append(Problem(filename, line_of(key), None,
                                        f"unknown sheet key {key!r}{_suggest(key, _SHEET_KEYS)}"))
        sheet = str(doc.get("sheet", Path(filename).stem))
        if doc.get("title"):
            titles.append(str(doc["title"]))
        if doc.get("card_set") is not None:
            cs = str(doc["card_set"])
            if card_set is not None and cs != card_set:
                problems.append(Problem(filename, line_of("card_set"), None,
                                        f"card_set {cs!r} differs from {card_set!r} of another sheet"))
            card_set = cs
        _read_nets(doc.get("nets") or {}, filename, nets, problems)
        raw_blocks = doc.get("blocks") or []
        if not isinstance(raw_blocks, list):
            problems.append(Problem(filename, line_of("blocks"), None, "'blocks' must be a list"))
            raw_blocks = []
        for raw in raw_blocks:
            b = _read_block(raw, filename, sheet, problems)
            if b is None:
                continue
            if b.name in blocks:
                other = blocks[b.name]
                problems.append(Problem(filename, b.line, b.name,
                                        f"block name used twice (also at {other.where})"))
                continue
            blocks[b.name] = b
    if problems:
        raise PatchError(problems)
    return Patch(nets=nets, blocks=blocks, files=[f for f, _ in sheets], card_set=card_set,
                 title="; ".join(titles))


def _suggest(word, choices) -> str:
    close = difflib.get_close_matches(str(word), list(choices), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _number(value, what, problems, where) -> float | None:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        problems.append(Problem(*where, f"{what} must be a number, not {value!r}"))
        return None
    if not math.isfinite(value):
        problems.append(Problem(*where, f"{what} must be finite"))
        return None
    return float(value)


def _read_nets(raw, filename, nets, problems):
    if not isinstance(raw, dict):
        problems.append(Problem(filename, getattr(raw, "line", None), None, "'nets' must be a mapping"))
        return
    for name, spec in raw.items():
        line = raw.key_lines.get(name) if hasattr(raw, "key_lines") else None
        where = (filename, line, f"net {name}")
        if name in BUILTIN_NETS:
            problems.append(Problem(*where, "is a built-in net (the reference or ground)"))
            continue
        if isinstance(spec, (int, float)) and not isinstance(spec, bool):
            spec = {"scale": spec}
        if not isinstance(spec, dict):
            problems.append(Problem(*where, "a net is {quantity, unit, scale}"))
            continue
        for k in spec:
            if k not in _NET_KEYS:
                problems.append(Problem(*where, f"unknown net key {k!r}{_suggest(k, _NET_KEYS)}"))
        scale = _number(spec.get("scale", 1.0), "scale", problems, where)
        if scale is None:
            continue
        if scale == 0.0:
            problems.append(Problem(*where, "scale must not be zero (volts per unit)"))
            continue
        net = Net(name, str(spec.get("quantity", name)), str(spec.get("unit", "V")), scale, filename, line)
        old = nets.get(name)
        if old is not None:
            if (old.scale, old.unit, old.quantity) != (net.scale, net.unit, net.quantity):
                problems.append(Problem(*where, f"declared differently at {old.file}:{old.line} "
                                                f"({old.scale:g} V per {old.unit} vs {net.scale:g} V per {net.unit})"))
            continue
        nets[name] = net


def _read_block(raw, filename, sheet, problems) -> Block | None:
    line = getattr(raw, "line", None)
    if not isinstance(raw, dict):
        problems.append(Problem(filename, line, None, "a block is a mapping with name and kind"))
        return None
    name = raw.get("name")
    if name is None or not isinstance(name, (str, int)) or isinstance(name, bool):
        problems.append(Problem(filename, line, None, "block has no name"))
        return None
    name = str(name)
    kind_name = raw.get("kind")
    if kind_name not in KINDS:
        problems.append(Problem(filename, line, name,
                                f"unknown kind {kind_name!r}{_suggest(kind_name, KINDS)}"
                                if kind_name is not None else "block has no kind"))
        return None
    kind = KINDS[kind_name]
    b = Block(name=name, kind=kind, file=filename, line=line, sheet=sheet,
              source=str(raw.get("source", "")))
    where = (filename, line, name)
    key_line = getattr(raw, "key_lines", {}).get
    allowed = (_COMMON_KEYS | {p.name for p in kind.inputs} | {p.name for p in kind.outputs}
               | {p.name for p in kind.params} | set(kind.options))
    for key in raw:
        if key not in allowed:
            problems.append(Problem(filename, key_line(key, line), name,
                                    f"{kind.name} has no {key!r}{_suggest(key, allowed)}"))
    # parameters first: R-to-gain needs rf and c
    for p in kind.params:
        value = raw.get(p.name, p.default)
        if value is None:
            problems.append(Problem(*where, f"needs parameter {p.name!r} ({p.doc})"))
            continue
        v = _number(value, p.name, problems, where)
        if v is None:
            continue
        if not p.lo <= v <= p.hi:
            problems.append(Problem(filename, key_line(p.name, line), name,
                                    f"{p.name} = {v:g} is outside [{p.lo:g}, {p.hi:g}]"))
            continue
        b.params[p.name] = v
    for port in kind.inputs:
        value = raw.get(port.name)
        if value is None:
            if port.required and port.kind == "servo":
                problems.append(Problem(*where, f"a {kind.name} must be on a servo shaft (servo: NAME)"))
            elif port.required:
                problems.append(Problem(*where, f"input {port.name!r} is not connected ({port.doc})"))
            continue
        if port.kind == "sum":
            terms = _read_sum(value, kind, b.params, problems, (filename, key_line(port.name, line), name))
            if terms is not None:
                b.sums[port.name] = terms
        elif port.kind == "servo":
            b.servo = str(value)
        else:
            if not isinstance(value, (str, int, float)) or isinstance(value, bool):
                problems.append(Problem(*where, f"input {port.name!r} takes one net name"))
                continue
            b.nets[port.name] = str(value)
    for port in kind.outputs:
        value = raw.get(port.name)
        if value is None:
            problems.append(Problem(*where, f"output {port.name!r} names no net"))
        elif not isinstance(value, (str, int, float)) or isinstance(value, bool):
            problems.append(Problem(*where, f"output {port.name!r} takes one net name"))
        else:
            b.outs[port.name] = str(value)
    for opt in kind.options:
        if opt in raw:
            b.options[opt] = raw[opt]
    _check_options(b, raw, problems)
    return b


def _read_sum(value, kind, params, problems, where):
    """``{net: gain | {R: MΩ} | {gain: g}}`` or a list of ``[net, gain]`` → [(net, gain)]."""
    if isinstance(value, (str, int, float)) and not isinstance(value, bool):
        value = {str(value): 1.0}
    if isinstance(value, list):
        items = []
        for item in value:
            if isinstance(item, list) and len(item) == 2:
                items.append((str(item[0]), item[1]))
            else:
                problems.append(Problem(*where, f"an input term is [net, gain], not {item!r}"))
        value = items
    elif isinstance(value, dict):
        value = list(value.items())
    else:
        problems.append(Problem(*where, "inputs are {net: gain} or {net: {R: megohms}}"))
        return None
    if not value:
        problems.append(Problem(*where, "no inputs"))
        return None
    per_r = kind.resistor_numerator(params)
    terms = []
    for net, g in value:
        net = str(net)
        if isinstance(g, dict):
            extra = set(g) - {"R", "gain"}
            if extra or len(g) != 1:
                problems.append(Problem(*where, f"input {net}: give one of R (MΩ) or gain"))
                continue
            if "R" in g:
                r = _number(g["R"], f"input {net}: R", problems, where)
                if r is None:
                    continue
                if r <= 0:
                    problems.append(Problem(*where, f"input {net}: R = {r:g} MΩ must be positive"))
                    continue
                terms.append((net, per_r / r))
                continue
            g = g["gain"]
        gain = _number(g, f"input {net}: gain", problems, where)
        if gain is not None:
            terms.append((net, gain))
    return terms


def _check_options(b: Block, raw, problems):
    """The kind's own checks of a block (its ``Kind.check``)."""
    for message in b.kind.problems(b):
        problems.append(Problem(b.file, b.line, b.name, message))


__all__ = ["Problem", "PatchError", "Net", "Block", "Patch", "load_patch", "loads", "build_patch",
           "LinedSafeLoader", "MACHINE_UNIT"]
