"""Input signals: the shapes an ``input`` element (or a scenario's control) can follow.

One home for what a signal is: its shapes and their keys (:data:`SHAPES`),
the check a loader makes (:func:`signal_problem`), the corner points the
kernel interpolates (:func:`signal_points`), the sine's parameters
(:func:`sine_parameters`) and a numpy evaluator with the kernel's meaning
(:func:`evaluate`), which the engineering reference uses for the same inputs.

=========  ==============================  ===========================================
shape      keys (defaults)                 value
=========  ==============================  ===========================================
constant   a number                        that number from t = 0
step       t (0), v, v0 (0)                v0, then v from t on
ramp       t0, t1, v1, v0 (0)              v0 until t0, linear to v1 at t1, then held
pulse      t (0), width, v                 v for ``width`` seconds from t, else 0
doublet    t (0), width, v                 +v for ``width``, then -v for ``width``
sine       amplitude (1), freq_hz (1),     amplitude sin(2π freq_hz t + phase) + offset
           phase_deg (0), offset (0)
table      [[t, v], ...]                   linear between points, held after the last;
                                           a repeated time is a jump
=========  ==============================  ===========================================

>>> signal_problem({"step": {"t": 1}})
"step needs 'v' (it takes t, v, v0)"
>>> signal_points({"doublet": {"t": 1, "width": 0.5, "v": 10}})
[(0.0, 0.0), (1.0, 0.0), (1.0, 10.0), (1.5, 10.0), (1.5, -10.0), (2.0, -10.0), (2.0, 0.0)]
>>> evaluate({"doublet": {"t": 1, "width": 0.5, "v": 10}}, [0.5, 1.0, 1.25, 1.5, 3.0]).tolist()
[0.0, 10.0, 10.0, -10.0, 0.0]
"""
from __future__ import annotations

import bisect
import difflib
import math

import numpy as np

#: shape -> (required keys, optional keys); ``constant`` and ``table`` take a number and a list
SHAPES = {
    "constant": ((), ()),
    "step": (("v",), ("t", "v0")),
    "ramp": (("t0", "t1", "v1"), ("v0",)),
    "pulse": (("width", "v"), ("t",)),
    "doublet": (("width", "v"), ("t",)),
    "sine": ((), ("amplitude", "freq_hz", "phase_deg", "offset")),
    "table": ((), ()),
}
#: the keys of each shape in the order the docs print them
_KEY_ORDER = {"step": ("t", "v", "v0"), "ramp": ("t0", "t1", "v0", "v1"), "pulse": ("t", "width", "v"),
              "doublet": ("t", "width", "v"), "sine": ("amplitude", "freq_hz", "phase_deg", "offset")}


def is_number(x) -> bool:
    """A finite int or float that is not a bool (YAML's ``true`` is no number)."""
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def signal_problem(sig) -> str | None:
    """What is wrong with a signal spec, or None.

    >>> signal_problem({"sine": {"amplitude": 2, "freq_hz": 0.5}}) is None
    True
    >>> signal_problem({"stpe": {"t": 1, "v": 2}})
    "unknown signal 'stpe' (did you mean 'step'?)"
    """
    if not isinstance(sig, dict) or len(sig) != 1:
        return "signal must be one of " + ", ".join(SHAPES) + ", e.g. {step: {t: 1, v: 10}}"
    (shape, spec), = sig.items()
    if shape not in SHAPES:
        close = difflib.get_close_matches(str(shape), list(SHAPES), n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        return f"unknown signal {shape!r}{hint}"
    if shape == "constant":
        return None if is_number(spec) else "constant takes a number"
    if shape == "table":
        if (not isinstance(spec, list) or len(spec) < 1
                or not all(isinstance(p, list) and len(p) == 2 and all(is_number(x) for x in p) for p in spec)):
            return "table is a list of [t, v] points"
        ts = [p[0] for p in spec]
        if any(b < a for a, b in zip(ts, ts[1:])):
            return "table times must not decrease"
        return None
    keys = ", ".join(_KEY_ORDER[shape])
    if not isinstance(spec, dict):
        return f"{shape} takes a mapping of {keys}"
    required, optional = SHAPES[shape]
    extra = sorted(str(k) for k in set(spec) - set(required) - set(optional))
    if extra:
        return f"{shape} has no {extra[0]!r} (it takes {keys})"
    missing = [k for k in required if k not in spec]
    if missing:
        return f"{shape} needs {missing[0]!r} (it takes {keys})"
    if not all(is_number(v) for v in spec.values()):
        return f"{shape}: every value must be a finite number"
    if shape in ("pulse", "doublet") and spec["width"] <= 0:
        return f"{shape}: width must be positive"
    if shape == "ramp" and spec["t1"] <= spec["t0"]:
        return "ramp: t1 must be after t0"
    return None


def signal_points(sig, scale: float = 1.0) -> list[tuple[float, float]] | None:
    """A signal as (t, value × scale) corner points, linear between, held after the last.

    A repeated time is a jump: the later point holds from that instant.
    Returns None for a sine, which has no corners (see :func:`sine_parameters`).
    """
    (shape, s), = sig.items()
    if shape == "constant":
        pts = [(0.0, s)]
    elif shape == "step":
        v0 = s.get("v0", 0.0)
        pts = [(0.0, v0), (s.get("t", 0.0), v0), (s.get("t", 0.0), s["v"])]
    elif shape == "ramp":
        pts = [(0.0, s.get("v0", 0.0)), (s["t0"], s.get("v0", 0.0)), (s["t1"], s["v1"])]
    elif shape == "pulse":
        t, w = s.get("t", 0.0), s["width"]
        pts = [(0.0, 0.0), (t, 0.0), (t, s["v"]), (t + w, s["v"]), (t + w, 0.0)]
    elif shape == "doublet":
        t, w, v = s.get("t", 0.0), s["width"], s["v"]
        pts = [(0.0, 0.0), (t, 0.0), (t, v), (t + w, v), (t + w, -v), (t + 2 * w, -v), (t + 2 * w, 0.0)]
    elif shape == "table":
        pts = [(p[0], p[1]) for p in s]
    else:
        return None
    return [(float(t), float(v) * scale) for t, v in pts]


def sine_parameters(sig, scale: float = 1.0) -> tuple[float, float, float, float]:
    """(amplitude × scale, freq_hz, phase_deg, offset × scale) of a sine signal."""
    s = sig["sine"]
    return (s.get("amplitude", 1.0) * scale, s.get("freq_hz", 1.0), s.get("phase_deg", 0.0),
            s.get("offset", 0.0) * scale)


def corners(sig) -> list[float]:
    """The times at which a signal jumps or bends (none for a sine): where an adaptive solver must stop."""
    pts = signal_points(sig)
    return [] if pts is None else sorted({p[0] for p in pts})


def signal_function(sig, scale: float = 1.0):
    """The signal as a function of one time t (a float), for solvers that ask one instant at a time.

    The same values as :func:`evaluate`, bit for bit, at a fraction of its cost per call.

    >>> f = signal_function({"doublet": {"t": 1, "width": 0.5, "v": 10}})
    >>> [f(t) for t in (0.5, 1.0, 1.25, 1.5, 3.0)]
    [0.0, 10.0, 10.0, -10.0, 0.0]
    """
    pts = signal_points(sig, scale)
    if pts is None:
        a, f, ph, off = sine_parameters(sig, scale)
        w, phase = 2.0 * math.pi * f, ph * (math.pi / 180.0)
        return lambda t: float(a * np.sin(w * t + phase) + off)
    ts = [p[0] for p in pts]
    vs = [p[1] for p in pts]
    last = len(ts) - 1

    def value(t: float) -> float:
        j = bisect.bisect_right(ts, t) - 1     # a repeated time is a jump: the later point holds
        if j < 0:
            return vs[0]
        if j >= last:
            return vs[last]
        return vs[j] + (vs[j + 1] - vs[j]) * (t - ts[j]) / (ts[j + 1] - ts[j])
    return value


def evaluate(sig, t, scale: float = 1.0) -> np.ndarray:
    """The signal at times ``t`` (array-like), as the kernel computes it.

    Tables are interpolated as the kernel's ``_interp`` does: clamped at both
    ends, and at a repeated time the later point holds.

    >>> evaluate({"ramp": {"t0": 1, "t1": 3, "v1": 10}}, [0, 2, 5], scale=2.0).tolist()
    [0.0, 10.0, 20.0]
    >>> round(float(evaluate({"sine": {"amplitude": 2, "freq_hz": 0.25}}, [1.0])[0]), 12)
    2.0
    """
    t = np.asarray(t, dtype=float)
    pts = signal_points(sig, scale)
    if pts is None:
        a, f, ph, off = sine_parameters(sig, scale)
        return a * np.sin(2.0 * math.pi * f * t + ph * (math.pi / 180.0)) + off
    ts = np.array([p[0] for p in pts])
    vs = np.array([p[1] for p in pts])
    if len(ts) == 1:
        return np.full(t.shape, vs[0])
    j = np.searchsorted(ts, t, side="right") - 1
    jc = np.clip(j, 0, len(ts) - 2)
    t0, t1 = ts[jc], ts[jc + 1]
    with np.errstate(invalid="ignore", divide="ignore"):
        lin = vs[jc] + (vs[jc + 1] - vs[jc]) * (t - t0) / (t1 - t0)
    return np.where(j < 0, vs[0], np.where(j >= len(ts) - 1, vs[-1], lin))


__all__ = ["SHAPES", "is_number", "signal_problem", "signal_points", "sine_parameters", "corners", "evaluate", "signal_function"]
