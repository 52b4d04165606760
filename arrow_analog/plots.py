"""Every picture the package draws, in one place: strip charts, function cards, the envelope.

Each ``*_figure`` function returns a :class:`matplotlib.figure.Figure` built
without pyplot, so nothing here chooses or switches the user's backend: in a
notebook the figure shows itself, and :func:`save` writes it as a file.
:meth:`Recording.plot <arrow_analog.recording.Recording.plot>` is
:func:`strip_chart_figure` on a recording.

>>> import numpy as np
>>> from arrow_analog.recording import Recording
>>> rec = Recording(t=np.linspace(0, 1, 11), data=np.linspace(0, 50, 11)[:, None], nets={"2q": ("q", "deg/s", 2.0)})
>>> fig = strip_chart_figure(rec)
>>> [ax.get_ylabel() for ax in fig.axes[:1]]
['2q\\n[V]']
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .elements import MACHINE_UNIT

#: how far past the machine unit a strip chart's axis may reach, V (an overloaded trace shows its excursion)
CHART_REACH = 1.15 * MACHINE_UNIT


def _figure(figsize):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    return fig


def save(fig, path, dpi: int = 110) -> Path:
    """Write a figure (the format from the suffix), whole or not at all.

    It is drawn into a temporary file beside ``path`` and renamed over it
    only when complete, so an interrupted save leaves no half-written file.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.part")
    try:
        fig.savefig(tmp, dpi=dpi, format=path.suffix.lstrip(".").lower() or "png")
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


# --------------------------------------------------------------------------- strip charts
def strip_chart_figure(rec, nets=None, title: str = "", overloaded=()):
    """One trace per net, stacked as on a pen recorder.

    Each trace's left axis is machine volts, spanning the trace's travel (the
    ±100 V machine unit dashed where in view); the right axis reads the same
    trace in engineering units (volts / scale).  Nets driven by an amplifier
    that overloaded are drawn red.  ``nets`` defaults to the first eight recorded.
    """
    nets = list(rec.nets)[:8] if nets is None else list(nets)
    fig = _figure((9, 1.6 + 1.45 * len(nets)))
    axes = fig.subplots(len(nets), 1, sharex=True, squeeze=False)
    for ax, net in zip(axes[:, 0], nets):
        info = rec.nets[net]
        v = rec.volts(net)
        ax.plot(rec.t, v, color="tab:red" if net in overloaded else "tab:blue", lw=1.2)
        lo, hi = (float(np.min(v)), float(np.max(v))) if len(v) else (-MACHINE_UNIT, MACHINE_UNIT)
        pad = max(0.1 * (hi - lo), 0.25)          # the pen's travel, not the whole machine unit
        lo, hi = max(lo - pad, -CHART_REACH), min(hi + pad, CHART_REACH)
        for y in (-MACHINE_UNIT, MACHINE_UNIT):
            if lo <= y <= hi:
                ax.axhline(y, color="0.5", ls="--", lw=0.7)
        ax.set_ylim(lo, hi)
        ax.set_ylabel(f"{net}\n[V]", rotation=0, ha="right", va="center", fontsize=9)
        ax.grid(True, lw=0.3)
        sec = ax.secondary_yaxis("right", functions=(lambda x, s=info.scale: x / s, lambda y, s=info.scale: y * s))
        sec.set_ylabel(f"{info.quantity} [{info.unit}]", fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig


def strip_chart(rec, nets, path, title: str = "", overloaded=()) -> Path:
    """:func:`strip_chart_figure`, written as a PNG."""
    return save(strip_chart_figure(rec, nets, title=title, overloaded=overloaded), path)


# --------------------------------------------------------------------------- function cards
def card_figure(n: int, card):
    """A function card: the values used against Mach or altitude, taps marked,
    printed values that differ shown as red crosses, the tap fractions on a second axis."""
    from .cards import parse_value
    fig = _figure((7.0, 4.2))
    ax = fig.add_subplot(1, 1, 1)
    c = card
    x = c.taps / 1000.0 if c.tap_kind == "altitude" else c.taps
    ax.plot(x, c.values, "-o", color="tab:blue", ms=4, label="value used")
    printed = []
    for i, p in enumerate(c.printed):
        try:
            v = parse_value(p)
        except ValueError:      # '=0.675': say what was printed; '' (reconstructed): nothing
            if p.strip():
                ax.annotate(f"printed {p!r}", (x[i], c.values[i]), textcoords="offset points",
                            xytext=(4, 8), fontsize=8, color="red")
            continue
        if v != c.values[i]:
            printed.append((x[i], v))
    if printed:
        px, pv = zip(*printed)
        ax.plot(px, pv, "x", color="red", ms=9, mew=2, label="as printed")
    ax.set_xlabel("altitude (1000 ft)" if c.tap_kind == "altitude" else "Mach number")
    ax.set_ylabel(f"value ({c.ascii})")
    for xi in x:
        ax.axvline(xi, color="0.9", lw=0.6, zorder=0)
    ax2 = ax.twinx()
    ax2.plot(x, c.fractions, "--", color="tab:green", lw=1, label="tap fraction")
    lo, hi = min(-0.05, c.fractions.min() * 1.1), max(0.05, c.fractions.max() * 1.1)
    ax2.set_ylim(max(lo, -1.1), min(hi, 1.1))
    ax2.set_ylabel(f"tap fraction = {c.scale:.5g}" + (" x M" if c.mach_factor else "") + " x value",
                   color="tab:green")
    fix = f"  [{len(c.corrections)} correction(s)]" if c.corrections else ""
    fig.suptitle(f"card {n}: {c.name}{fix}")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="best")
    fig.tight_layout()
    return fig


def draw_cards(cards: dict, outdir) -> list[Path]:
    """One PNG per non-blank card in ``outdir`` (created if needed; files of the same name are replaced)."""
    out = Path(outdir)
    written = []
    for n, c in cards.items():
        if c.blank:
            continue
        written.append(save(card_figure(n, c), out / f"card{n:02d}_{_safe_filename(c.ascii)}.png", dpi=90))
    return written


# --------------------------------------------------------------------------- the level-flight envelope
def envelope_figure(rows):
    """The level-flight envelope (:func:`arrow_analog.flight.envelope.level_envelope`): Mach range at each altitude."""
    fig = _figure((7, 5.5))
    ax = fig.add_subplot(1, 1, 1)
    for which, color in (("military", "tab:blue"), ("afterburner", "tab:red")):
        pts = [(getattr(r, which), r.h) for r in rows if getattr(r, which)]
        if not pts:
            continue
        lo = [(p[0][0], p[1]) for p in pts]
        hi = [(p[0][1], p[1]) for p in pts]
        outline = lo + hi[::-1]
        ax.plot([p[0] for p in outline], [p[1] / 1000 for p in outline], color=color, lw=1.8, label=which)
        ax.fill([p[0] for p in outline], [p[1] / 1000 for p in outline], color=color, alpha=0.08)
    ax.set_xlabel("Mach number")
    ax.set_ylabel("altitude (1000 ft)")
    ax.set_title("Arrow level-flight envelope from the function cards (c.g. 0.29 c, 55,000 lb)", fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend()
    fig.tight_layout()
    return fig


def _safe_filename(text: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "_-" else "_" for ch in text)


__all__ = ["save", "strip_chart_figure", "strip_chart", "card_figure", "draw_cards", "envelope_figure",
           "CHART_REACH"]
