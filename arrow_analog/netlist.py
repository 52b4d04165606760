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

**Names as written.**  Where a name goes (a block's name, a port's net, a
servo, an input term's net, a net's declaration, ``sheet``, ``card_set``), a
plain YAML scalar is the text it is written as: ``off``, ``no``, ``yes``,
``null``, ``1`` and ``1.50`` stay those strings, where YAML 1.1 would make
them booleans, None or numbers.  It is decided here, not by a resolver:
:class:`LinedSafeLoader` keeps each plain scalar's text beside its value, and
the reader of a name takes the text, the reader of a number or a flag the
value (``scale_in_name: no`` is still false).  A resolver could not tell the
two positions apart.

**Bounded.**  A sheet is read within the limits of
:mod:`arrow_analog.safeyaml` (a regular file of at most 4 MB; 100,000 YAML
nodes, aliases expanded; 50 levels), and a patch within these:
:data:`MAX_SHEETS` sheets in a folder, :data:`MAX_BLOCKS` blocks,
:data:`MAX_PATCH_NODES` nodes over its sheets, names of :data:`MAX_NAME`
characters.  A number is an integer of at most 15 digits or a finite float;
an expression has at most :data:`MAX_TOKENS` tokens.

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
import os
import re
import stat
from dataclasses import dataclass, field, replace
from fractions import Fraction
from pathlib import Path

import yaml

from .elements import BUILTIN_NETS, KINDS, MACHINE_UNIT, Kind
from .errors import PatchError, Problem
from .safeyaml import MAX_INT_DIGITS, LimitError, LinedSafeLoader, LongInt, Unreadable, read_text, shown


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
    #: (file, line) of the ``card_set:`` that named the card set, if a sheet did
    card_set_at: tuple | None = None
    #: True for the part of a patch with problems that could be checked further
    #: (``PatchError.patch``): blocks or reads are missing from it
    partial: bool = False

    def problem(self, block_name: str, message: str) -> Problem:
        b = self.blocks[block_name]
        return Problem(b.file, b.line, b.name, message)


def net_of(patch: Patch, name: str) -> Net:
    """The :class:`Net` of a name, declaring an undeclared driven net as 1 V per V."""
    net = patch.nets.get(name)
    if net is None:
        net = Net(name, name, "V", 1.0, declared=False)
        patch.nets[name] = net
    return net


# --------------------------------------------------------------------------- YAML with lines and limits
def read_yaml(path) -> object:
    """A YAML data file (a scenario, say) read as a sheet is: a regular file within the size limit,
    through :class:`LinedSafeLoader` within its node and depth limits.  Raises :class:`PatchError`."""
    try:
        text = read_text(path)
    except Unreadable as e:
        raise PatchError([Problem(shown(str(path)), e.line, None, str(e))]) from None
    return _parse_yaml(text, shown(str(path)))[0]


def _parse_yaml(text: str, filename: str, max_nodes: int | None = None):
    """One sheet's YAML, read by :class:`LinedSafeLoader` within its limits; ``(doc, nodes)``.

    Raises :class:`PatchError` (one problem, with the line where known).
    """
    loader = None
    try:
        loader = LinedSafeLoader(text)          # SafeLoader subclass: data only
        if max_nodes is not None:
            loader.max_nodes = min(loader.max_nodes, max_nodes)
        return loader.get_single_data(), loader.nodes
    except LimitError as e:
        message = e.problem
        if e.limit == "nodes" and loader.max_nodes < LinedSafeLoader.max_nodes:
            message = (f"the patch's sheets have more than {MAX_PATCH_NODES:,} YAML nodes together (the limit "
                       "of a patch), counting what aliases repeat")
        raise PatchError([Problem(filename, e.problem_mark.line + 1, None, message)]) from None
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        line = mark.line + 1 if mark else 1
        raise PatchError([Problem(filename, line, None, f"YAML: {_yaml_message(e)}")]) from None
    except yaml.reader.ReaderError as e:
        line = text.encode("utf-8", "replace")[:max(e.position, 0)].count(b"\n") + 1
        raise PatchError([Problem(filename, line, None, f"YAML: {e.reason}: #x{e.character:04x}"
                                  if isinstance(e.character, int) else f"YAML: {e.reason}")]) from None
    except yaml.YAMLError as e:
        raise PatchError([Problem(filename, 1, None, f"YAML: {shown(str(e))}")]) from None
    except UnicodeError as e:                   # a lone surrogate: not text
        raise PatchError([Problem(filename, 1, None, f"not valid text: {e.reason}")]) from None
    finally:
        if loader is not None:
            loader.dispose()


def _yaml_message(e: yaml.MarkedYAMLError) -> str:
    """What a YAML error says: where it was (its context), what it found."""
    return ": ".join(shown(str(part)) for part in (e.context, e.problem) if part)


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
#: the most numbers, names and signs in one expression (the shipped sheets' longest has 15)
MAX_TOKENS = 100
#: the most digits after a decimal point (a double needs 17 to be written exactly)
MAX_FRACTION_DIGITS = 20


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
        if len(tokens) == MAX_TOKENS:
            raise ValueError(f"more than {MAX_TOKENS} numbers, names and signs (the limit of an expression)")
        if m["num"]:
            tokens.append(("num", _decimal(m["num"], col), col))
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


def _decimal(text: str, col: int) -> Fraction:
    """A decimal of an expression, exactly; one of more digits than a double can mean is refused."""
    mantissa = re.split("[eE]", text, maxsplit=1)[0].replace(",", "")
    whole, _, fraction = mantissa.partition(".")
    if len(whole.lstrip("0")) > MAX_INT_DIGITS:
        raise ValueError(f"a number of {len(whole.lstrip('0'))} digits at column {col}: more than "
                         f"{MAX_INT_DIGITS} digits before the point (the limit)")
    if len(fraction) > MAX_FRACTION_DIGITS:
        raise ValueError(f"a number of {len(fraction)} digits after the point at column {col}: more than "
                         f"{MAX_FRACTION_DIGITS} (the limit)")
    return Fraction(text.replace(",", ""))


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
#: the most sheet files in a patch folder (the Arrow has 13)
MAX_SHEETS = 200
#: the most blocks in a patch (the Arrow has 205, the benchmark 300)
MAX_BLOCKS = 20_000
#: the most YAML nodes over all of a patch's sheets, aliases expanded (each sheet's own limit is
#: :data:`arrow_analog.safeyaml.MAX_NODES`; the Arrow's 13 sheets have 4,356 together)
MAX_PATCH_NODES = 500_000
#: the longest block or net name, characters
MAX_NAME = 200


def load_patch(path) -> Patch:
    """Read a patch file, or every ``*.yaml`` sheet in a folder, into a :class:`Patch`.

    Only regular files are read (:func:`arrow_analog.safeyaml.read_text`): a
    FIFO, socket or device named ``*.yaml`` is a problem and is never opened.
    A sheet that cannot be read is a problem and the others are still read,
    so that one run reports them all.  File names are shown with any
    character that cannot be printed escaped.
    """
    path = Path(path)
    where = shown(str(path))
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise PatchError([Problem(where, None, None, "no such patch file or folder")]) from None
    except (OSError, ValueError) as e:
        raise PatchError([Problem(where, None, None, f"cannot read: {getattr(e, 'strerror', None) or e}")]) from None
    if stat.S_ISDIR(st.st_mode):
        try:
            files = sorted(p for p in path.iterdir() if p.suffix in (".yaml", ".yml"))
        except OSError as e:
            raise PatchError([Problem(where, None, None, f"cannot read the folder: {e.strerror or e}")]) from None
        if not files:
            raise PatchError([Problem(where, None, None, "no .yaml sheet files in this folder")])
        if len(files) > MAX_SHEETS:
            raise PatchError([Problem(where, None, None, f"{len(files):,} sheet files: more than the limit "
                                                         f"of {MAX_SHEETS} a patch")])
    else:
        files = [path]

    def sheets():                   # read one at a time: only one sheet's text is held at once
        for f in files:
            try:
                yield shown(str(f)), read_text(f)
            except Unreadable as e:
                yield shown(str(f)), e
    return build_patch(sheets())


def loads(text: str, filename: str = "<string>") -> Patch:
    """A patch from YAML text (one sheet)."""
    return build_patch([(filename, text)])


def build_patch(sheets) -> Patch:
    """A patch from ``[(filename, yaml_text_or_dict), ...]``; raises :class:`PatchError`.

    Every problem of every sheet is collected.  The error's ``patch`` is the
    part of the patch that the later checks can still be trusted on (see
    :func:`_checkable`), or None.
    """
    problems: list[Problem] = []
    nets: dict[str, Net] = {n: Net(n, "reference" if v else "ground", "V", 1.0) for n, v in BUILTIN_NETS.items()}
    blocks: dict[str, Block] = {}
    sound: set[str] = set()         # blocks read without a problem
    taint: set[str] = set()         # every name a block or net that could not be read may have meant
    lost = False                    # a sheet, or a part of one, could not be read at all
    card_set = card_set_at = None
    titles, files = [], []
    budget, n_blocks, full = MAX_PATCH_NODES, 0, False
    for filename, doc in sheets:
        files.append(filename)
        if isinstance(doc, Unreadable):
            problems.append(Problem(filename, doc.line, None, str(doc)))
            lost = True
            continue
        if isinstance(doc, str):
            try:
                doc, used = _parse_yaml(doc, filename, budget)
            except PatchError as e:
                problems.extend(e.problems)
                lost = True
                continue
            budget -= used
        if doc is None:
            problems.append(Problem(filename, 1, None, "empty sheet"))
            continue
        if not isinstance(doc, dict):
            problems.append(Problem(filename, getattr(doc, "line", 1), None,
                                    "a sheet is a mapping with 'nets' and 'blocks'"))
            lost = True
            continue
        key_lines = getattr(doc, "key_lines", {})
        line_of = lambda key: key_lines.get(key, getattr(doc, "line", 1))   # noqa: E731
        texts = getattr(doc, "texts", {})
        for key in doc:
            if key not in _SHEET_KEYS:
                problems.append(Problem(filename, line_of(key), None,
                                        f"unknown sheet key {_brief(key)}{_suggest(key, _SHEET_KEYS)}"))
        sheet = _name(doc.get("sheet"), texts.get("sheet"), "sheet", problems, (filename, line_of("sheet"), None),
                      "sheet is the sheet's number or name, such as '3.4'")
        if sheet is None or sheet is _BAD:
            sheet = Path(filename).stem
        title = _text_of(doc.get("title"), texts.get("title"))
        if title is _BAD:
            problems.append(Problem(filename, line_of("title"), None, "title is one line of text"))
        elif title:
            titles.append(title)
        cs = _name(doc.get("card_set"), texts.get("card_set"), "card_set", problems,
                   (filename, line_of("card_set"), None), "card_set names a card set, such as 'cg29'")
        if cs is not None and cs is not _BAD:
            if card_set is not None and cs != card_set:
                problems.append(Problem(filename, line_of("card_set"), None,
                                        f"card_set {_brief(cs)} differs from {_brief(card_set)} of another sheet"))
            else:
                problem = _card_set_problem(cs)
                if problem:
                    problems.append(Problem(filename, line_of("card_set"), None, problem))
                card_set, card_set_at = cs, (filename, line_of("card_set"))
        constants = _read_constants(_or_empty(doc, "constants"), filename, line_of("constants"), problems)
        _read_nets(_or_empty(doc, "nets"), filename, nets, problems, constants, taint, line_of("nets"))
        raw_blocks = doc.get("blocks")
        if raw_blocks is None:
            raw_blocks = []
        if not isinstance(raw_blocks, list):
            problems.append(Problem(filename, line_of("blocks"), None, "'blocks' must be a list"))
            lost = True
            raw_blocks = []
        item_lines = getattr(raw_blocks, "item_lines", None)
        for i, raw in enumerate(raw_blocks):
            if n_blocks == MAX_BLOCKS:
                if not full:
                    problems.append(Problem(filename, item_lines[i] if item_lines else line_of("blocks"), None,
                                            f"more than {MAX_BLOCKS:,} blocks: the limit of a patch; "
                                            "the blocks from here on are not read"))
                full = lost = True
                break
            n_blocks += 1
            n0 = len(problems)
            b = _read_block(raw, filename, sheet, problems, constants,
                            item_lines[i] if item_lines else line_of("blocks"))
            if b is not None and b.name in blocks:
                other = blocks[b.name]
                problems.append(Problem(filename, b.line, b.name,
                                        f"block name used twice (also at {other.where})"))
            elif b is not None:
                blocks[b.name] = b
            if len(problems) > n0:
                taint |= _strings(raw)
            else:
                sound.add(b.name)
    if problems:
        err = PatchError(problems)
        err.patch = _checkable(nets, blocks, sound, taint, lost, files=files, card_set=card_set,
                               card_set_at=card_set_at, title="; ".join(titles))
        raise err
    _undeclared_nets(blocks, nets)
    return Patch(nets=nets, blocks=blocks, files=files, card_set=card_set, title="; ".join(titles),
                 card_set_at=card_set_at)


def _checkable(nets, blocks, sound, taint, lost, **patch) -> Patch:
    """The part of a patch with problems that later checks (the graph passes, the cards) can trust.

    Its blocks are those read without a problem.  A net that may be driven
    by what could not be read (a refused block names it, a net declaration
    of its name failed, or a whole sheet is unread) is not read by them
    here, and a servo that may be such a block is not named: so the graph
    passes find no unknown net, open input or missing servo that follows
    from a problem already reported.  ``partial`` says that something is
    missing, so that a check needing the whole patch is not made.
    """
    keep = {n: b for n, b in blocks.items() if n in sound}
    driven = {net for b in keep.values() for net in b.outs.values()}

    def unsure(net):
        return net not in driven and net not in BUILTIN_NETS and (lost or net in taint)
    out = {}
    for name, b in keep.items():
        sums = {port: [(n, g) for n, g in terms if not unsure(n)] for port, terms in b.sums.items()}
        servo = None if b.servo is not None and b.servo not in keep and (lost or b.servo in taint) else b.servo
        out[name] = replace(b, sums={p: t for p, t in sums.items() if t},
                            nets={p: n for p, n in b.nets.items() if not unsure(n)}, servo=servo)
    nets = dict(nets)
    _undeclared_nets(out, nets)
    return Patch(nets=nets, blocks=out, partial=bool(lost or taint or len(keep) < len(blocks)), **patch)


def _strings(raw) -> set:
    """Every string in a raw block, keys and plain scalars' texts too: what it may name."""
    out, stack, seen = set(), [raw], set()
    while stack:
        x = stack.pop()
        if isinstance(x, str):
            out.add(x)
        elif isinstance(x, (dict, list)) and id(x) not in seen:
            seen.add(id(x))
            out.update(getattr(x, "texts", {}).values())
            if isinstance(x, dict):
                out.update(k for k in x if isinstance(k, str))
                stack.extend(x.values())
            else:
                stack.extend(x)
        elif isinstance(x, (int, float)) and not isinstance(x, bool):
            out.add(str(x))
    return out


def _card_set_problem(name: str) -> str | None:
    """Why a sheet's ``card_set`` cannot be found, or None."""
    from .cards import CardError, _find
    try:
        _find(name)
    except CardError as e:
        return f"card_set: {e}".replace(" (use path= for a file)", "")
    return None


def _or_empty(doc, key):
    value = doc.get(key)
    return {} if value is None else value


def _brief(value, width: int = 100) -> str:
    """``repr(value)`` cut to about ``width`` characters, for a message."""
    r = repr(value)
    return r if len(r) <= width else r[:width - 3] + "..."


_BAD = object()     # a name where a list or mapping stands


def _text_of(value, text=None):
    """A scalar as the text it is written as: a plain YAML scalar's own text (``off``, ``1.50``,
    ``null``), a string as it is; None if absent or empty; ``_BAD`` for a list or mapping."""
    if text is not None:
        return text or None
    if value is None or isinstance(value, str):
        return value or None
    if isinstance(value, (bool, int, float)):       # a sheet given as a dict
        return str(value)
    return _BAD


def _name(value, text, what, problems, where, not_a_name=None):
    """A block, net, servo or card set name as written (``off`` is "off"), checked; None if absent.

    A list or mapping (``not_a_name`` says what is wanted), a name longer
    than :data:`MAX_NAME` or with a character that cannot be printed (a
    newline would forge a line of the problem list) is a problem, and
    ``_BAD`` is returned.
    """
    name = _text_of(value, text)
    if name is _BAD:
        problems.append(Problem(*where, not_a_name or f"{what} is a name, not {_brief(value)}"))
    elif name is not None and len(name) > MAX_NAME:
        problems.append(Problem(*where, f"{what} {_brief(name)} is {len(name):,} characters long: "
                                        f"more than the limit of {MAX_NAME} a name"))
        name = _BAD
    elif name is not None and not name.isprintable():
        problems.append(Problem(*where, f"{what} {_brief(name)} has a character that cannot be printed "
                                        "(a newline, tab or control character)"))
        name = _BAD
    return name


def _suggest(word, choices) -> str:
    if not isinstance(word, str) or len(word) > 64:
        return ""
    close = difflib.get_close_matches(word, list(choices), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _number(value, what, problems, where, constants=None) -> float | None:
    """A number, or an exact expression of the sheet's constants (a string), as a double.

    An integer of more than :data:`~arrow_analog.safeyaml.MAX_INT_DIGITS`
    digits, or a number that is not finite (``.nan``, ``.inf``, ``1e400``), is
    a problem.
    """
    if isinstance(value, LongInt) or (isinstance(value, int) and not isinstance(value, bool)
                                      and abs(value) >= 10 ** MAX_INT_DIGITS):
        digits = value.digits if isinstance(value, LongInt) else len(str(abs(value)))
        problems.append(Problem(*where, f"{what}: an integer of {digits:,} digits: more than the limit of "
                                        f"{MAX_INT_DIGITS} digits"))
        return None
    if isinstance(value, str):
        try:
            value = float(parse_ratio(value, constants))
        except ValueError as e:
            problems.append(Problem(*where, f"{what}: {_brief(value)}: {e}"))
            return None
        except OverflowError:
            problems.append(Problem(*where, f"{what}: {_brief(value)} is too large for a double"))
            return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        problems.append(Problem(*where, f"{what} must be a number, not {_brief(value)}"))
        return None
    if not math.isfinite(value):
        problems.append(Problem(*where, f"{what} must be finite, not {value}"))
        return None
    return float(value)


def _read_constants(raw, filename, line, problems) -> dict:
    """A sheet's ``constants:``, in order, each a number or an expression of those before it."""
    constants: dict[str, Fraction] = {}
    if not isinstance(raw, dict):
        problems.append(Problem(filename, line, None, "'constants' must be a mapping of NAME: number"))
        return constants
    for name, value in raw.items():
        where = (filename, getattr(raw, "key_lines", {}).get(name, line), f"constant {shown(_cut(name))}")
        if not _CONSTANT_NAME.fullmatch(name) or name == "x":
            problems.append(Problem(*where, "a constant's name is a letter or _ then letters, digits "
                                            "or _ (and not x, the times sign)"))
            continue
        if isinstance(value, LongInt):
            problems.append(Problem(*where, f"an integer of {value.digits:,} digits: more than the limit of "
                                            f"{MAX_INT_DIGITS} digits"))
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float, str)):
            problems.append(Problem(*where, f"must be a number or an expression, not {_brief(value)}"))
            continue
        if isinstance(value, float) and not math.isfinite(value):
            problems.append(Problem(*where, f"must be finite, not {value}"))
            continue
        try:
            # a YAML number is read as the decimal it is written as, like one inside an expression
            exact = parse_ratio(value if isinstance(value, str) else repr(value), constants)
            float(exact)
        except ValueError as e:
            problems.append(Problem(*where, f"{_brief(value)}: {e}"))
            continue
        except OverflowError:
            problems.append(Problem(*where, f"{_brief(value)} is too large for a double"))
            continue
        constants[name] = exact
    return constants


def _cut(text: str, width: int = 60) -> str:
    return text if len(text) <= width else text[:width - 3] + "..."


def _read_nets(raw, filename, nets, problems, constants=None, failed=None, line=None):
    """A sheet's ``nets:`` (at ``line``); the name of each declaration that fails goes into ``failed``."""
    failed = set() if failed is None else failed
    if not isinstance(raw, dict):
        problems.append(Problem(filename, getattr(raw, "line", None) or line, None, "'nets' must be a mapping"))
        return
    for name, spec in raw.items():
        line = raw.key_lines.get(name, line) if hasattr(raw, "key_lines") else line
        where = (filename, line, f"net {shown(_cut(name))}")
        n0 = len(problems)
        _read_net(name, spec, where, filename, line, nets, problems, constants)
        if len(problems) > n0:
            failed.add(name)


def _read_net(name, spec, where, filename, line, nets, problems, constants):
    if _name(name, None, "the net's name", problems, where) is _BAD:
        return
    if name in BUILTIN_NETS:
        problems.append(Problem(*where, "is a built-in net (the reference or ground)"))
        return
    if isinstance(spec, (int, float)) and not isinstance(spec, bool):
        spec = {"scale": spec}
    if not isinstance(spec, dict):
        problems.append(Problem(*where, "a net is {quantity, unit, scale}"))
        return
    for k in spec:
        if k not in _NET_KEYS:
            problems.append(Problem(*where, f"unknown net key {_brief(k)}{_suggest(k, _NET_KEYS)}"))
    in_name = spec.get("scale_in_name", True)
    if not isinstance(in_name, bool):
        problems.append(Problem(*where, f"scale_in_name is true or false, not {_brief(in_name)}"))
        return
    named = named_scale(name)
    if not in_name and named is None:
        problems.append(Problem(*where, "scale_in_name: false, but the name gives no scale"))
        return
    if "scale" not in spec:
        scale = named if in_name and named is not None else 1.0
    else:
        scale = _number(spec["scale"], "scale", problems, where, constants)
        if scale is None:
            return
    if scale == 0.0:
        problems.append(Problem(*where, "scale must not be zero (volts per unit)"))
        return
    if in_name and named is not None and not _scales_agree(scale, named):
        problems.append(Problem(*where, f"the name gives {named:.10g} V per unit but scale: is "
                                        f"{scale:.10g}; correct one, or say scale_in_name: false "
                                        "if the name is only a label"))
        return
    texts = getattr(spec, "texts", {})
    quantity = _text_of(spec.get("quantity", name), texts.get("quantity"))
    unit = _text_of(spec.get("unit", "V"), texts.get("unit"))
    if quantity is _BAD or unit is _BAD:
        problems.append(Problem(*where, "a net's quantity and unit are text"))
        return
    net = Net(name, quantity or "", unit or "", scale, filename, line)
    old = nets.get(name)
    if old is not None:
        if (old.scale, old.unit, old.quantity) != (net.scale, net.unit, net.quantity):
            problems.append(Problem(*where, f"declared differently at {old.file}:{old.line} "
                                            f"({old.scale:g} V per {old.unit} vs {net.scale:g} V per {net.unit})"))
        return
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


def _read_block(raw, filename, sheet, problems, constants=None, line=None) -> Block | None:
    """One block; None if it has no name or kind (each problem is added to ``problems``)."""
    line = getattr(raw, "line", None) or line
    if not isinstance(raw, dict):
        problems.append(Problem(filename, line, None, "a block is a mapping with name and kind"))
        return None
    texts = getattr(raw, "texts", {})
    name = _name(raw.get("name"), texts.get("name"), "the block's name", problems, (filename, line, None),
                 f"a block's name is one name, not {_brief(raw.get('name'))}")
    if name is _BAD:
        return None
    if name is None:
        problems.append(Problem(filename, line, None, "block has no name"))
        return None
    kind_name = _text_of(raw.get("kind"), texts.get("kind"))
    if kind_name not in KINDS:
        problems.append(Problem(filename, line, name,
                                "block has no kind" if kind_name is None else
                                f"kind is the name of a kind such as 'summer', not {_brief(raw.get('kind'))}"
                                if kind_name is _BAD else
                                f"unknown kind {_brief(kind_name)}{_suggest(kind_name, KINDS)}"))
        return None
    kind = KINDS[kind_name]
    source = _text_of(raw.get("source"), texts.get("source"))
    b = Block(name=name, kind=kind, file=filename, line=line, sheet=sheet,
              source=str(raw["source"]) if source is _BAD else source or "")
    where = (filename, line, name)
    key_line = getattr(raw, "key_lines", {}).get
    allowed = (_COMMON_KEYS | {p.name for p in kind.inputs} | {p.name for p in kind.outputs}
               | {p.name for p in kind.params} | set(kind.options))
    for key in raw:
        if key not in allowed:
            problems.append(Problem(filename, key_line(key, line), name,
                                    f"{kind.name} has no {_brief(key)}{_suggest(key, allowed)}"))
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
        port_where = (filename, key_line(port.name, line), name)
        if value is None and not texts.get(port.name):       # absent or empty; `null` is the name "null"
            if port.required and port.kind == "servo":
                problems.append(Problem(*where, f"a {kind.name} must be on a servo shaft (servo: NAME)"))
            elif port.required:
                problems.append(Problem(*where, f"input {port.name!r} is not connected ({port.doc})"))
            continue
        if port.kind == "sum":
            terms = _read_sum(value, kind, b.params, problems, port_where, constants, texts.get(port.name))
            if terms is not None:
                b.sums[port.name] = terms
            continue
        net = _name(value, texts.get(port.name), port.name if port.kind == "servo" else f"input {port.name!r}",
                    problems, port_where,
                    f"{port.name} names one servo block" if port.kind == "servo" else
                    f"input {port.name!r} takes one net name")
        if net is _BAD:
            continue
        if net is None:
            problems.append(Problem(*port_where, f"input {port.name!r} names no net"))
        elif port.kind == "servo":
            b.servo = net
        else:
            b.nets[port.name] = net
    for port in kind.outputs:
        net = _name(raw.get(port.name), texts.get(port.name), f"output {port.name!r}", problems,
                    (filename, key_line(port.name, line), name), f"output {port.name!r} takes one net name")
        if net is None:
            problems.append(Problem(*where, f"output {port.name!r} names no net"))
        elif net is not _BAD:
            b.outs[port.name] = net
    for opt in kind.options:
        if opt in raw:
            b.options[opt] = raw[opt]
    _check_options(b, raw, problems)
    return b


def _read_sum(value, kind, params, problems, where, constants=None, text=None):
    """``{net: gain | {R: MΩ} | {gain: g}}`` or a list of ``[net, gain]`` → [(net, gain)].

    A problem with one term names that term's own line (one resistor a line).
    """
    if not isinstance(value, (dict, list)):
        net = _name(value, text, "input", problems, where)
        if net is None:
            problems.append(Problem(*where, "no inputs"))
        if net is None or net is _BAD:
            return None
        value = {net: 1.0}
    if isinstance(value, list):
        items = []
        item_lines = getattr(value, "item_lines", None)
        for i, item in enumerate(value):
            at = (where[0], item_lines[i] if item_lines else where[1], where[2])
            if isinstance(item, list) and len(item) == 2:
                net = _name(item[0], getattr(item, "texts", {}).get(0), "input", problems, at,
                            f"an input term is [net, gain], not {_brief(item)}")
                if net is None:
                    problems.append(Problem(*at, f"an input term is [net, gain], not {_brief(item)}"))
                elif net is not _BAD:
                    items.append((net, item[1], at[1]))
            else:
                problems.append(Problem(*at, f"an input term is [net, gain], not {_brief(item)}"))
        value = items
    else:
        key_lines = getattr(value, "key_lines", {})
        items = []
        for net, g in value.items():
            at = (where[0], key_lines.get(net, where[1]), where[2])
            if _name(net, None, "input", problems, at) is not _BAD:
                items.append((net, g, at[1]))
        value = items
    if not value:
        problems.append(Problem(*where, "no inputs"))
        return None
    per_r = kind.resistor_numerator(params)
    terms = []
    for net, g, line in value:
        where = (where[0], line, where[2])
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


__all__ = ["Problem", "PatchError", "Net", "Block", "Patch", "net_of", "load_patch", "loads", "build_patch",
           "LinedSafeLoader", "MACHINE_UNIT", "MAX_SHEETS", "MAX_BLOCKS", "MAX_PATCH_NODES", "MAX_NAME"]
