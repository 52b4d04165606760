"""YAML sheets → a validated :class:`Patch`, every element with its file and line.

A patch is data.  Sheets are read with a SafeLoader subclass that only adds
line numbers: no YAML object tags, nothing in a patch is executed.  A patch
may be one file or a folder of sheet files (``*.yaml``, read in name order)
that share net names, as the report's circuit sheets share trunk lines.

A sheet reads like the report's circuit sheet, one block of YAML to an
element and one input resistor to a line::

    sheet: "3.4"                      # optional: the sheet's number or name
    title: Pitch equation             # optional
    card_set: cg29                    # optional: the function-card set
    constants:                        # optional: the sheet's named numbers
      K_CM: 505/57.3
    nets:                             # the trunk lines: quantity, unit, scale (V per unit)
      2q:  {quantity: q, unit: deg/s}                        # 2 V per deg/s, from the name
      c87: {quantity: a rho/a0 rho0 q, unit: deg/s, scale: 2}  # the name gives none
    blocks:
      - name: A_CM                    # unique over the whole patch
        kind: summer                  # a kind of arrow_analog.elements.KINDS
        in:                           # net: gain, or net: {R: megohms}
          c13: {R: 4.0}               # card 13, CM0
          c16: {R: 4.4/K_CM}          # card 16, CMdeltaE: an exact ratio
        out: 505CM
        source: "cards 13-17, 60"     # provenance: card, equation or "reconstructed: why"

**A net's scale from its name.**  A name of the report's form
``[sign][coefficient]<quantity>[/divisor]`` gives the net's scale in volts per
unit of its quantity:

- the sign is ``-`` or ``+``, the coefficient a decimal (``2``, ``0.2``,
  ``.5``), the divisor a decimal after the last ``/``;
- the quantity between them starts with none of a digit, ``.``, a sign or
  ``/``, and has a letter in it;
- the scale is ``±coefficient/divisor`` (each 1 when absent), an exact ratio
  rounded once, so it is the double of the decimal the report would print
  (``rp/400`` is 0.0025 exactly);
- a name with no sign, no coefficient and no divisor (``c84``, ``mach_shaft``,
  ``x``) claims no scale: its ``scale:`` says it, 1 if not given.  Built-in
  nets are not read.

>>> named_scale("-V/50"), named_scale("505CM"), named_scale("-4de2/50"), named_scale("c84")
(-0.02, 505.0, -0.08, None)

Such a net needs no ``scale:``.  One that is given must agree with the name
(to 1 part in 10^9: a ten-figure literal of a ratio such as 5/57.3 does) and
is then used as written; otherwise it is a problem.  A name that is only a
label says ``scale_in_name: false``.

>>> loads('''nets: {2q: {quantity: q, unit: deg/s, scale: 3}}
... blocks: [{name: A1, kind: summer, in: {+ref: 0.02}, out: 2q}]''')
Traceback (most recent call last):
...
arrow_analog.errors.PatchError: <string>:1: net 2q: the name gives 2 V per unit but scale: is 3; ...

**Undeclared nets.**  A net that a block drives need not be declared: it is
taken as declared ``{}`` (quantity its name, unit V, scale its name's or 1),
and the wiper of a numbered card as "card N wiper", 1 V per V.

**Numbers as a sheet writes them.**  Wherever a number is read (a gain, an
``R:``, a parameter, a scale), a string is an exact expression: decimals
(thousands commas as the report prints them, ``1/1,116``), the sheet's own
``constants`` (each a number or an expression of those above it), ``+ - * x ×
/`` and parentheses.  :func:`parse_ratio` reads it by hand, nothing is
evaluated by Python, and a name that is not a constant of the sheet is a
problem.  The arithmetic is exact and rounded once: ``0.1 x 3`` is 0.3.

>>> p = loads('''
... constants: {K_CM: 505/57.3}
... blocks: [{name: A1, kind: summer, in: {+ref: {R: 4.4/K_CM}, a: 0.1 x 3}, out: s}]
... ''')
>>> p.blocks["A1"].sums["in"]
[('+ref', 2.003014437569411), ('a', 0.3)]
>>> loads("blocks: [{name: A1, kind: summer, in: {+ref: {R: 4.4/K_CN}}, out: x}]")
Traceback (most recent call last):
...
arrow_analog.errors.PatchError: <string>:1: A1: input +ref: R: '4.4/K_CN': 'K_CN' is not a constant of this sheet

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
import re
from dataclasses import dataclass, field
from fractions import Fraction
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


# --------------------------------------------------------------------------- a net's scale from its name
_SCALE_NAME = re.compile(r"""
    (?P<sign>[-+])?
    (?P<coef>\d+(?:\.\d+)?|\.\d+)?
    (?P<quantity>[^-+./\d].*?)
    (?:/(?P<div>\d+(?:\.\d+)?|\.\d+))?
    """, re.X)
#: a declared scale agrees with its name's when equal to this relative difference: a
#: literal of ten significant figures standing for a ratio such as 5/57.3
SCALE_AGREEMENT = 1e-9


def named_scale(name: str) -> float | None:
    """The scale, in volts per unit, that a report-style net name gives, or None.

    The form is ``[sign][coefficient]<quantity>[/divisor]``; see the module
    docstring.  The value is the exact ratio ``±coefficient/divisor`` of the
    decimals as written, rounded once to a double, so it equals the decimal
    a sheet would write for it (``1/400`` is exactly ``0.0025``).

    >>> [named_scale(n) for n in ("2q", "-V/50", "h/800", "-4de2/50", "1010MPPCM", "-r", "5abMPP/57.3")]
    [2.0, -0.02, 0.00125, -0.08, 1010.0, -1.0, 0.08726003490401396]
    >>> [named_scale(n) for n in ("c84", "mach_shaft", "x", "P/P0", "2", "-")]
    [None, None, None, None, None, None]
    """
    m = _SCALE_NAME.fullmatch(name)
    if m is None or not (m["sign"] or m["coef"] or m["div"]) or not re.search("[A-Za-z]", m["quantity"]):
        return None
    value = Fraction(m["coef"] or 1) / Fraction(m["div"] or 1)
    return float(-value if m["sign"] == "-" else value)


def _scales_agree(declared: float, named: float) -> bool:
    return declared == named or abs(declared - named) <= SCALE_AGREEMENT * abs(named)


# --------------------------------------------------------------------------- numbers as a sheet writes them
_TOKEN = re.compile(r"""\s*(?:
    (?P<num>(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d*)?(?:[eE][-+]?\d{1,3})?|\.\d+(?:[eE][-+]?\d{1,3})?)
  | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<op>[-+*/×()])
  )""", re.X)
_TIMES = ("*", "×", "x")
_MAX_DEPTH = 32


def parse_ratio(text: str, constants: dict | None = None) -> Fraction:
    """A number as a sheet writes it, exactly: ``"4.4/K_CM"``, ``"2 x 2.2 x 57.3/505"``, ``"1/1,116"``.

    Decimals (thousands commas allowed, as the report prints them; an
    exponent ``e-3``), the sheet's named ``constants`` (name -> Fraction),
    ``+ - * x × /`` and parentheses.  ``x`` is the times sign when it stands
    alone.  Hand-written, like :func:`arrow_analog.cards.parse_value`: nothing
    is evaluated by Python, and a name that is not a declared constant is an
    error.  The arithmetic is exact (fractions); the caller rounds once.

    >>> parse_ratio("2 x 2.2 x 57.3/505") == Fraction(2 * 22 * 573, 10 * 10 * 505)
    True
    >>> float(parse_ratio("4.4/K_CM", {"K_CM": parse_ratio("505/57.3")})), float(parse_ratio("1/1,116")) == 1 / 1116
    (0.49924752475247525, True)
    >>> parse_ratio("__import__('os')")
    Traceback (most recent call last):
    ...
    ValueError: unexpected "'" at column 12
    """
    if not isinstance(text, str):
        raise ValueError(f"not a number: {text!r}")
    constants = constants or {}
    tokens = []
    pos, end = 0, len(text.rstrip())
    while pos < end:
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            col = len(text) - len(text[pos:].lstrip()) + 1
            raise ValueError(f"unexpected {text[col - 1]!r} at column {col}")
        col = m.start(m.lastgroup) + 1
        if m["num"]:
            tokens.append(("num", Fraction(m["num"].replace(",", "")), col))
        elif m["name"] == "x":
            tokens.append(("op", "*", col))
        elif m["name"]:
            tokens.append(("name", m["name"], col))
        else:
            tokens.append(("op", "*" if m["op"] in _TIMES else m["op"], col))
        pos = m.end()
    if not tokens:
        raise ValueError("empty")
    value, i = _expression(tokens, 0, constants, 0)
    if i < len(tokens):
        raise ValueError(f"unexpected {_shown(tokens[i])} at column {tokens[i][2]}")
    return value


def _shown(token) -> str:
    kind, v, _col = token
    return repr(v) if kind != "num" else f"number {float(v):g}"


def _expression(tokens, i, constants, depth):
    """sum := product (('+' | '-') product)*"""
    value, i = _product(tokens, i, constants, depth)
    while i < len(tokens) and tokens[i][:2] in (("op", "+"), ("op", "-")):
        op = tokens[i][1]
        rhs, i = _product(tokens, i + 1, constants, depth)
        value = value + rhs if op == "+" else value - rhs
    return value, i


def _product(tokens, i, constants, depth):
    """product := factor (('*' | '/') factor)*"""
    value, i = _factor(tokens, i, constants, depth)
    while i < len(tokens) and tokens[i][:2] in (("op", "*"), ("op", "/")):
        op, col = tokens[i][1], tokens[i][2]
        rhs, i = _factor(tokens, i + 1, constants, depth)
        if op == "/" and rhs == 0:
            raise ValueError(f"division by zero at column {col}")
        value = value * rhs if op == "*" else value / rhs
    return value, i


def _factor(tokens, i, constants, depth):
    """factor := ('+' | '-')* (number | constant | '(' sum ')')"""
    sign = 1
    while i < len(tokens) and tokens[i][:2] in (("op", "+"), ("op", "-")):
        sign = -sign if tokens[i][1] == "-" else sign
        i += 1
    if i >= len(tokens):
        raise ValueError("ends where a number was expected")
    kind, v, col = tokens[i]
    if kind == "num":
        return sign * v, i + 1
    if kind == "name":
        if v not in constants:
            raise ValueError(f"{v!r} is not a constant of this sheet{_suggest(v, constants)}")
        return sign * constants[v], i + 1
    if v == "(":
        if depth >= _MAX_DEPTH:
            raise ValueError(f"parentheses nested more than {_MAX_DEPTH} deep")
        value, i = _expression(tokens, i + 1, constants, depth + 1)
        if i >= len(tokens) or tokens[i][:2] != ("op", ")"):
            raise ValueError(f"'(' at column {col} is not closed")
        return sign * value, i + 1
    raise ValueError(f"unexpected {v!r} at column {col}")


# --------------------------------------------------------------------------- loading
_SHEET_KEYS = {"sheet", "title", "card_set", "constants", "nets", "blocks", "notes"}
_NET_KEYS = {"quantity", "unit", "scale", "scale_in_name", "note"}
_CONSTANT_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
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
        constants = _read_constants(doc.get("constants") or {}, filename, line_of("constants"), problems)
        _read_nets(doc.get("nets") or {}, filename, nets, problems, constants)
        raw_blocks = doc.get("blocks") or []
        if not isinstance(raw_blocks, list):
            problems.append(Problem(filename, line_of("blocks"), None, "'blocks' must be a list"))
            raw_blocks = []
        for raw in raw_blocks:
            b = _read_block(raw, filename, sheet, problems, constants)
            if b is None:
                continue
            if b.name in blocks:
                other = blocks[b.name]
                problems.append(Problem(filename, b.line, b.name,
                                        f"block name used twice (also at {other.where})"))
                continue
            blocks[b.name] = b
    _undeclared_nets(blocks, nets)
    if problems:
        raise PatchError(problems)
    return Patch(nets=nets, blocks=blocks, files=[f for f, _ in sheets], card_set=card_set,
                 title="; ".join(titles))


def _suggest(word, choices) -> str:
    close = difflib.get_close_matches(str(word), list(choices), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _number(value, what, problems, where, constants=None) -> float | None:
    """A number, or an exact expression of the sheet's constants (a string), as a double."""
    if isinstance(value, str):
        try:
            value = float(parse_ratio(value, constants))
        except ValueError as e:
            problems.append(Problem(*where, f"{what}: {value!r}: {e}"))
            return None
        except OverflowError:
            problems.append(Problem(*where, f"{what}: {value!r} is too large for a double"))
            return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        problems.append(Problem(*where, f"{what} must be a number, not {value!r}"))
        return None
    if not math.isfinite(value):
        problems.append(Problem(*where, f"{what} must be finite"))
        return None
    return float(value)


def _read_constants(raw, filename, line, problems) -> dict:
    """A sheet's ``constants:``, in order, each a number or an expression of those before it."""
    constants: dict[str, Fraction] = {}
    if not isinstance(raw, dict):
        problems.append(Problem(filename, line, None, "'constants' must be a mapping of NAME: number"))
        return constants
    for name, value in raw.items():
        where = (filename, getattr(raw, "key_lines", {}).get(name, line), f"constant {name}")
        if not _CONSTANT_NAME.fullmatch(name) or name == "x":
            problems.append(Problem(*where, "a constant's name is a letter or _ then letters, digits "
                                            "or _ (and not x, the times sign)"))
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float, str)):
            problems.append(Problem(*where, f"must be a number or an expression, not {value!r}"))
            continue
        try:
            # a YAML number is read as the decimal it is written as, like one inside an expression
            exact = parse_ratio(value if isinstance(value, str) else repr(value), constants)
            float(exact)
        except ValueError as e:
            problems.append(Problem(*where, f"{value!r}: {e}"))
            continue
        except OverflowError:
            problems.append(Problem(*where, f"{value!r} is too large for a double"))
            continue
        constants[name] = exact
    return constants


def _read_nets(raw, filename, nets, problems, constants=None):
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
        in_name = spec.get("scale_in_name", True)
        if not isinstance(in_name, bool):
            problems.append(Problem(*where, f"scale_in_name is true or false, not {in_name!r}"))
            continue
        named = named_scale(name)
        if not in_name and named is None:
            problems.append(Problem(*where, "scale_in_name: false, but the name gives no scale"))
            continue
        if "scale" not in spec:
            scale = named if in_name and named is not None else 1.0
        else:
            scale = _number(spec["scale"], "scale", problems, where, constants)
            if scale is None:
                continue
        if scale == 0.0:
            problems.append(Problem(*where, "scale must not be zero (volts per unit)"))
            continue
        if in_name and named is not None and not _scales_agree(scale, named):
            problems.append(Problem(*where, f"the name gives {named:.10g} V per unit but scale: is "
                                            f"{scale:.10g}; correct one, or say scale_in_name: false "
                                            "if the name is only a label"))
            continue
        net = Net(name, str(spec.get("quantity", name)), str(spec.get("unit", "V")), scale, filename, line)
        old = nets.get(name)
        if old is not None:
            if (old.scale, old.unit, old.quantity) != (net.scale, net.unit, net.quantity):
                problems.append(Problem(*where, f"declared differently at {old.file}:{old.line} "
                                                f"({old.scale:g} V per {old.unit} vs {net.scale:g} V per {net.unit})"))
            continue
        nets[name] = net


def _undeclared_nets(blocks, nets):
    """Declare each net that a block drives and no sheet declares, as ``{}`` would.

    Its quantity is its name, its unit V, its scale its name's (or 1); a
    card's wiper is "card N wiper", 1 V per V.
    """
    for b in blocks.values():
        for net in b.outs.values():
            if net in nets or net in BUILTIN_NETS:
                continue
            card = b.options.get("card") if b.kind.name == "card" else None
            if isinstance(card, int) and not isinstance(card, bool):
                nets[net] = Net(net, f"card {card} wiper", "V", 1.0, b.file, b.line, declared=False)
            else:
                nets[net] = Net(net, net, "V", named_scale(net) or 1.0, b.file, b.line, declared=False)


def _read_block(raw, filename, sheet, problems, constants=None) -> Block | None:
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
        v = _number(value, p.name, problems, (filename, key_line(p.name, line), name), constants)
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
            terms = _read_sum(value, kind, b.params, problems, (filename, key_line(port.name, line), name),
                              constants)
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


def _read_sum(value, kind, params, problems, where, constants=None):
    """``{net: gain | {R: MΩ} | {gain: g}}`` or a list of ``[net, gain]`` → [(net, gain)].

    A problem with one term names that term's own line (one resistor a line).
    """
    if isinstance(value, (str, int, float)) and not isinstance(value, bool):
        value = {str(value): 1.0}
    lines = {}
    if isinstance(value, list):
        items = []
        for item in value:
            if isinstance(item, list) and len(item) == 2:
                items.append((str(item[0]), item[1]))
            else:
                problems.append(Problem(*where, f"an input term is [net, gain], not {item!r}"))
        value = items
    elif isinstance(value, dict):
        lines = getattr(value, "key_lines", {})
        value = list(value.items())
    else:
        problems.append(Problem(*where, "inputs are {net: gain} or {net: {R: megohms}}"))
        return None
    if not value:
        problems.append(Problem(*where, "no inputs"))
        return None
    per_r = kind.resistor_numerator(params)
    terms = []
    whole = where
    for net, g in value:
        net = str(net)
        where = (whole[0], lines.get(net, whole[1]), whole[2])
        if isinstance(g, dict):
            extra = set(g) - {"R", "gain"}
            if extra or len(g) != 1:
                problems.append(Problem(*where, f"input {net}: give one of R (MΩ) or gain"))
                continue
            if "R" in g:
                r = _number(g["R"], f"input {net}: R", problems, where, constants)
                if r is None:
                    continue
                if r <= 0:
                    problems.append(Problem(*where, f"input {net}: R = {r:g} MΩ must be positive"))
                    continue
                terms.append((net, per_r / r))
                continue
            g = g["gain"]
        gain = _number(g, f"input {net}: gain", problems, where, constants)
        if gain is not None:
            terms.append((net, gain))
    return terms


def _check_options(b: Block, raw, problems):
    """The kind's own checks of a block (its ``Kind.check``)."""
    for message in b.kind.problems(b):
        problems.append(Problem(b.file, b.line, b.name, message))


__all__ = ["Problem", "PatchError", "Net", "Block", "Patch", "load_patch", "loads", "build_patch",
           "LinedSafeLoader", "MACHINE_UNIT"]
