"""The computing elements of the machine, each kind defined once.

Every element kind of the patch panel is one :class:`Kind` in :data:`KINDS`: its
equation, its ports and its parameters.  The netlist loader validates a patch
against these definitions, the compiler lays blocks out by them, the kernel
dispatches on their ``opcode`` and ``arrow-analog kinds`` prints their tables.

Machine conventions (report 70/Sim/14, sheet "Explanation of symbols"):

* the machine unit is the reference, 100 V; an amplifier cannot exceed it
  (it *overloads*, and the machine clips it);
* summing amplifiers and integrators invert: ``E_o = -sum(N_i E_i)``,
  ``N_i = R_f / R_i`` with resistors in megohms;
* a potentiometer gives ``K E_i`` with ``0 <= K <= 1``;
* a servo turns a shaft; pots, function cards and resolvers ganged on it read
  the shaft position (in volts, the same scale as the servo's command).

Port kinds:

``sum``
    a weighted sum of nets, ``{net: gain}`` or ``{net: {R: megohms}}``;
``net``
    one net;
``servo``
    the name of a servo block whose shaft the element reads.

>>> KINDS["pot"].opcode == POT
True
>>> sorted(k for k, v in KINDS.items() if v.amplifier)
['highgain', 'integrator', 'multiplier', 'summer']
>>> loaded_fraction(0.5, beta=10.0)   # a half-set pot into a load 10x its resistance
0.487804878...
>>> round(loaded_fraction(dial_setting(0.5, beta=10.0), beta=10.0), 12)
0.5
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

#: the machine unit: the reference voltage, and the limit of every amplifier
MACHINE_UNIT = 100.0

# opcodes, one per kind (the kernel dispatches on these)
SUMMER, INTEGRATOR, HIGHGAIN, POT, MULTIPLIER, SERVO, CARD, RELAY = range(8)
LIMITER, DEADZONE, DIODE, RESOLVER, INPUT, SERVO_SHAFT = range(8, 14)


@dataclass(frozen=True)
class Param:
    """A numeric parameter of a kind: name, default, allowed range, meaning."""

    name: str
    default: float | None
    doc: str
    lo: float = -math.inf
    hi: float = math.inf
    settable: bool = True  # may be changed per run (--set BLOCK.PARAM=VALUE)


@dataclass(frozen=True)
class Port:
    """An input or output port: ``kind`` is 'sum', 'net' or 'servo'."""

    name: str
    kind: str
    doc: str
    required: bool = True


@dataclass(frozen=True)
class Kind:
    """One element kind of the patch panel.

    ``equation`` is the element's law as the docs print it; ``inputs`` and
    ``outputs`` are its ports; ``params`` its numeric parameters; ``options``
    the non-numeric keys it accepts.  ``amplifier`` kinds are clipped at the
    machine unit and watched for overload; ``stateful`` kinds hold state that
    breaks algebraic loops (their output is not a function of this instant's
    inputs).
    """

    name: str
    opcode: int
    title: str
    equation: str
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]
    params: tuple[Param, ...] = ()
    options: tuple[str, ...] = ()
    amplifier: bool = False
    stateful: bool = False
    doc: str = ""
    param_index: dict = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self):
        self.param_index.update({p.name: i for i, p in enumerate(self.params)})

    def param(self, name: str) -> Param:
        return self.params[self.param_index[name]]

    def table(self) -> str:
        """The port and parameter table of this kind, as the docs print it."""
        rows = [f"{self.name}: {self.title}", f"    {self.equation}", ""]
        rows.append("    port      direction  kind   meaning")
        for p in self.inputs:
            req = "" if p.required else " (optional)"
            rows.append(f"    {p.name:<9} in         {p.kind:<6} {p.doc}{req}")
        for p in self.outputs:
            rows.append(f"    {p.name:<9} out        net    {p.doc}")
        if self.params:
            rows.append("")
            rows.append("    parameter  default   range            meaning")
            for p in self.params:
                rng = f"[{_fmt(p.lo)}, {_fmt(p.hi)}]"
                rows.append(f"    {p.name:<10} {_fmt(p.default):<9} {rng:<16} {p.doc}")
        for o in self.options:
            rows.append(f"    option {o}")
        if self.doc:
            rows.append("")
            rows.extend("    " + line for line in self.doc.strip().splitlines())
        return "\n".join(rows)


def _fmt(x) -> str:
    if x is None:
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:g}"


_OUT = (Port("out", "net", "output net"),)
_SUM = Port("in", "sum", "weighted inputs: {net: gain} or {net: {R: MΩ}}")
_LOAD = (
    Param("r_pot", 0.0, "pot resistance, MΩ (0: ideal, no loading)", 0.0),
    Param("load", 0.0, "load resistance, MΩ (0: the input resistors the output feeds)", 0.0),
)

KINDS: dict[str, Kind] = {
    k.name: k
    for k in (
        Kind(
            "summer", SUMMER, "summing amplifier",
            "E_o = -sum(N_i E_i),  N_i = R_f / R_i",
            (_SUM,), _OUT,
            (Param("rf", 1.0, "feedback resistor, MΩ (scales {R: ...} inputs)", 1e-6),),
            amplifier=True,
        ),
        Kind(
            "integrator", INTEGRATOR, "integrating amplifier",
            "E_o = IC - ∫ sum(N_i E_i) dt,  N_i = 1 / (R_i C)",
            (_SUM, Port("control", "net", "mode control: when > 0 the integrator is in control_mode", False)),
            _OUT,
            (
                Param("ic", 0.0, "initial condition: the output in IC mode, V", -MACHINE_UNIT, MACHINE_UNIT),
                Param("c", 1.0, "feedback capacitor, µF (scales {R: ...} inputs)", 1e-9),
            ),
            options=("control_mode",),
            amplifier=True, stateful=True,
            doc="Modes: IC holds the output at ic, OP integrates, HOLD freezes it.\n"
                "At ±100 V it stops integrating outward (no wind-up) and comes off\n"
                "the limit as soon as its input reverses.",
        ),
        Kind(
            "highgain", HIGHGAIN, "high-gain amplifier",
            "E_o = -G sum(N_i E_i),  G = 1e7",
            (_SUM,), _OUT,
            (Param("gain", 1e7, "open-loop gain", 1.0),),
            amplifier=True,
            doc="Only inside a feedback loop (division, implicit functions); the\n"
                "loop is solved at every evaluation to 1e-9 V.",
        ),
        Kind(
            "pot", POT, "coefficient potentiometer",
            "E_o = K E_i,  0 <= K <= 1",
            (Port("in", "net", "excitation"),), _OUT,
            (Param("k", None, "setting", 0.0, 1.0),) + _LOAD,
            doc="With r_pot > 0 the pot is loaded: E_o/E_i = K / (1 + K(1-K)/β),\n"
                "β = load / r_pot.",
        ),
        Kind(
            "multiplier", MULTIPLIER, "multiplier (electronic, or servo-driven pot)",
            "E_o = K E_1 E_2 / 100",
            (
                Port("x", "net", "E_1 (electronic multiplier)", False),
                Port("servo", "servo", "E_1 is this servo's shaft (servo multiplier)", False),
                Port("y", "net", "E_2, the excitation"),
            ),
            _OUT,
            (Param("k", 1.0, "coefficient K"),),
            amplifier=True,
            doc="Give exactly one of x (electronic) or servo (a ganged pot on the\n"
                "servo's shaft, excited by y).",
        ),
        Kind(
            "servo", SERVO, "servo (shaft positioned by a voltage)",
            "shaft = sum(N_i E_i)  (ideal follower), or\n"
            "    shaft'' = ωn² (cmd - shaft) - 2 ζ ωn shaft',  |shaft'| <= rate",
            (_SUM,), (Port("out", "net", "shaft position, V (the command's scale)"),),
            (
                Param("wn", 0.0, "natural frequency, rad/s (0: ideal follower)", 0.0),
                Param("zeta", 0.7, "damping ratio", 0.0),
                Param("rate", 0.0, "rate limit, V/s (0: none)", 0.0),
                Param("lo", -MACHINE_UNIT, "lower shaft stop, V"),
                Param("hi", MACHINE_UNIT, "upper shaft stop, V"),
            ),
            doc="Pots, cards, multipliers and resolvers are ganged on a servo by\n"
                "naming it in their servo port.  Not inverting.",
        ),
        Kind(
            "card", CARD, "function card: 13-tap pot on a servo shaft",
            "E_o = E_exc f(shaft),  f piecewise linear between taps, clamped at the ends",
            (Port("servo", "servo", "the shaft that turns the wiper"), Port("exc", "net", "excitation")),
            _OUT,
            _LOAD,
            options=("card", "taps", "values"),
            doc="card: N takes card N of the loaded card set (taps in the shaft\n"
                "net's engineering units, fractions = scale x value); or give\n"
                "taps (shaft engineering units) and values (fractions) directly.",
        ),
        Kind(
            "relay", RELAY, "relay / comparator",
            "E_o = E_2 when E_1 <= 0,  E_3 when E_1 > 0",
            (
                Port("ctl", "net", "E_1, the coil"),
                Port("a", "net", "E_2, connected while E_1 <= 0"),
                Port("b", "net", "E_3, connected while E_1 > 0"),
            ),
            _OUT,
            (Param("hysteresis", 0.0, "dead band, V: pulls in above +h/2, drops out below -h/2", 0.0),),
        ),
        Kind(
            "limiter", LIMITER, "diode limiter",
            "E_o = min(max(E_i, lo), hi)",
            (Port("in", "net", "input"),), _OUT,
            (Param("lo", -MACHINE_UNIT, "lower limit, V"), Param("hi", MACHINE_UNIT, "upper limit, V")),
        ),
        Kind(
            "deadzone", DEADZONE, "dead zone",
            "E_o = E_i - min(max(E_i, -d), d)",
            (Port("in", "net", "input"),), _OUT,
            (Param("d", None, "half-width of the dead zone, V", 0.0),),
        ),
        Kind(
            "diode", DIODE, "ideal diode",
            "E_o = max(E_i - bias, 0) (forward), min(E_i - bias, 0) (reverse)",
            (Port("in", "net", "input"),), _OUT,
            (
                Param("bias", 0.0, "bias voltage, V"),
                Param("forward", 1.0, "1: passes E_i > bias, 0: passes E_i < bias", 0.0, 1.0),
            ),
        ),
        Kind(
            "resolver", RESOLVER, "sine/cosine resolver on a servo shaft",
            "u = x cos θ - y sin θ,  w = x sin θ + y cos θ,  θ = shaft · deg_per_volt",
            (
                Port("servo", "servo", "the shaft that turns the rotor"),
                Port("x", "net", "first input"),
                Port("y", "net", "second input (ground if absent)", False),
            ),
            (Port("cos", "net", "u"), Port("sin", "net", "w")),
            (Param("deg_per_volt", 1.8, "shaft angle per volt of shaft position, degrees"),),
        ),
        Kind(
            "input", INPUT, "external input (time function or table of points)",
            "E_o = offset + s(t)",
            (), _OUT,
            (Param("offset", 0.0, "added to the signal, V (a trim setting, say)"),),
            options=("signal", "units"),
            doc="signal: one of\n"
                "  {constant: v} | {step: {t, v, v0}} | {ramp: {t0, t1, v0, v1}}\n"
                "  {pulse: {t, width, v}} | {doublet: {t, width, v}}\n"
                "  {sine: {amplitude, freq_hz, phase_deg, offset}} | {table: [[t, v], ...]}\n"
                "units: volts (default) or eng (values in the output net's units).",
        ),
    )
}

#: nets that exist in every patch: the reference and ground
BUILTIN_NETS = {"+ref": MACHINE_UNIT, "-ref": -MACHINE_UNIT, "gnd": 0.0}


def loaded_fraction(a: float, beta: float) -> float:
    """Output/excitation of a pot set to ``a`` feeding a load ``beta`` times its resistance.

    ``a / (1 + a (1 - a) / beta)``; ``beta = inf`` is the ideal pot.  A signed
    fraction (a card tap tied to the negative bus) is loaded by its magnitude.

    >>> loaded_fraction(1.0, 0.1), loaded_fraction(0.0, 0.1)
    (1.0, 0.0)
    """
    if math.isinf(beta):
        return a
    m = abs(a)
    return a / (1.0 + m * (1.0 - m) / beta)


def dial_setting(f: float, beta: float) -> float:
    """The pot setting that gives the fraction ``f`` under load ``beta``.

    Inverts :func:`loaded_fraction` (the operator's correction for loading):
    solves ``(f/β) a² + (1 - f/β) a - f = 0`` for the root in [0, 1].

    >>> round(dial_setting(0.25, beta=1.0), 6)
    0.302776
    """
    if not -1.0 <= f <= 1.0:
        raise ValueError(f"fraction {f} outside [-1, 1]: no pot setting gives it")
    if f == 0.0 or math.isinf(beta):
        return f
    m = abs(f)
    p = m / beta
    a = (-(1.0 - p) + math.sqrt((1.0 - p) ** 2 + 4.0 * p * m)) / (2.0 * p)
    return math.copysign(a, f)


def describe_kinds() -> str:
    """Every kind's table, as ``arrow-analog kinds`` prints it."""
    return "\n\n".join(k.table() for k in KINDS.values())
