"""Every picture the package draws, in one place: strip charts, function cards, the envelope, a sweep, the panel.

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

from pathlib import Path

import numpy as np

from .elements import MACHINE_UNIT
from .resources import write_whole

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
    return write_whole(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format=path.suffix.lstrip(".").lower() or "png"))


# --------------------------------------------------------------------------- strip charts
def strip_chart_frame(n: int):
    """A strip chart's figure before its traces: ``n`` strips, each with its right-hand axis (a fifth
    of the chart's time, which the drawing worker spends while the run flies)."""
    fig = _figure((9, 1.6 + 1.45 * n))
    fig.strips = []
    for ax in fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]:
        scale = [1.0]                             # the net's, set when it is drawn: read by the axis then
        sec = ax.secondary_yaxis("right", functions=(lambda x, s=scale: x / s[0], lambda y, s=scale: y * s[0]))
        fig.strips.append((ax, sec, scale))
    return fig


def strip_chart_figure(rec, nets=None, title: str = "", overloaded=(), frame=None):
    """One trace per net, stacked as on a pen recorder.

    Each trace's left axis is machine volts, spanning the trace's travel (the
    ±100 V machine unit dashed where in view); the right axis reads the same
    trace in engineering units (volts / scale).  Nets driven by an amplifier
    that overloaded are drawn red.  ``nets`` defaults to the first eight recorded.
    ``frame``: a :func:`strip_chart_frame` for as many nets, made beforehand, drawn on instead
    of a new one (the same picture).
    """
    nets = list(rec.nets)[:8] if nets is None else list(nets)
    fig = strip_chart_frame(len(nets)) if frame is None else frame
    if len(fig.strips) != len(nets):
        raise ValueError(f"a frame of {len(fig.strips)} strips for {len(nets)} nets")
    for (ax, sec, scale), net in zip(fig.strips, nets):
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
        scale[0] = info.scale
        sec.set_ylabel(f"{info.quantity} [{info.unit}]", fontsize=8)
    fig.strips[-1][0].set_xlabel("t [s]")
    if title:
        fig.suptitle(title, fontsize=10)
    _strip_margins(fig, nets, bool(title))
    return fig


def _strip_margins(fig, nets, titled: bool) -> None:
    """A strip chart's fixed margins, in inches of its figure, set without measuring what is drawn
    (``tight_layout`` measured every tick label, a third of the chart's time).

    Left: the longest two-line net label (9 pt; a character at most 0.62 of its size), its pad, and
    the volts' tick labels (10 pt, six characters: ``−17.75``); right: the engineering units' tick
    labels and their one-line label (8 pt); below, the time axis; above, the title.
    """
    width, height = fig.get_size_inches()
    label = max([3, *(len(n) for n in nets)]) * 9 * 0.62 / 72
    left, right = 0.72 + label, 0.95
    bottom, top, gap = 0.6, 0.45 if titled else 0.15, 0.25
    n = max(len(nets), 1)
    trace = (height - bottom - top - (n - 1) * gap) / n
    fig.subplots_adjust(left=left / width, right=1 - right / width, bottom=bottom / height,
                        top=1 - top / height, hspace=gap / trace)


def strip_chart(rec, nets, path, title: str = "", overloaded=(), frame=None) -> Path:
    """:func:`strip_chart_figure`, written as a PNG."""
    return save(strip_chart_figure(rec, nets, title=title, overloaded=overloaded, frame=frame), path)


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


# --------------------------------------------------------------------------- the thrust cards
def thrust_figure(printed, corrected, altitudes=(0.0, 15000.0, 35000.0, 50000.0)):
    """Thrust per engine against Mach at a few altitudes, from sheet 3.8's cards (76-82): full
    afterburner, military as printed (card 78 +g32 M^2, dashed) and as corrected (-g32 M^2, solid).

    ``printed`` and ``corrected`` have the reference's ``thrust(M, h, pla)`` (both engines, lb):
    ``Reference(thrust="printed")`` and ``Reference(thrust="corrected")``.
    """
    fig = _figure((9, 5.2))
    axes = [fig.add_subplot(1, 2, i + 1) for i in range(2)]
    M = np.linspace(0.0, 2.5, 126)
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")
    for h, c in zip(altitudes, colors):
        label = f"{h:,.0f} ft"
        for ax, ref, style in ((axes[0], printed, "--"), (axes[1], corrected, "-")):
            mil = [ref.thrust(m, h, 1.0) / 2 / 1000 for m in M]
            ab = [ref.thrust(m, h, 2.0) / 2 / 1000 for m in M]
            ax.plot(M, mil, style, color=c, lw=1.6, label=f"military, {label}")
            ax.plot(M, ab, ":", color=c, lw=1.2, label=f"afterburner, {label}")
    for ax, what in zip(axes, ("card 78 as printed (+g32 M²)", "card 78 corrected (−g32 M²)")):
        ax.set_xlabel("Mach number")
        ax.set_title(f"thrust per engine: {what}", fontsize=9)
        ax.grid(True, lw=0.3)
        ax.set_ylim(0, 48)
    axes[0].set_ylabel("thrust per engine (1000 lb)")
    axes[1].legend(fontsize=6.5, ncol=2, loc="upper left")
    fig.tight_layout()
    return fig


def sweep_figure(lines, x: str, y: str, title: str = ""):
    """A sweep's column against one of its axes: ``lines`` is ``[(label, [(x, y), ...])]``, one line
    for each value of the other axes (:func:`arrow_analog.flight.sweep.plot_lines`)."""
    fig = _figure((7.5, 5))
    ax = fig.add_subplot(1, 1, 1)
    for label, pts in lines:
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", ms=4, lw=1.4, label=label or None)
    if y.endswith(" zeta"):
        ax.axhline(0.0, color="0.4", lw=0.8)          # below it the mode grows: unstable
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(title, fontsize=9)
    ax.grid(True, lw=0.3)
    if any(label for label, _ in lines):
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------- the instrument panel
#: the instruments of the panel, in their places (two rows of four: the basic T, ASI - attitude -
#: altimeter over the heading, with the Machmeter, g meter, turn and slip and VSI about it)
PANEL_LAYOUT = (("mach", "asi", "attitude", "altimeter"), ("g", "turn", "heading", "vsi"))
_FACE, _INK, _NEEDLE = "#151515", "#f2f2e8", "#ffffff"


def _dial_angle(v, v0, v1, a0=-135.0, a1=135.0):
    """A dial's needle angle, degrees clockwise from 12 o'clock, for v on a scale v0..v1 (pinned at its ends)."""
    f = (min(max(v, v0), v1) - v0) / (v1 - v0)
    return a0 + f * (a1 - a0)


def _polar(angle, r):
    a = np.radians(90.0 - angle)
    return r * np.cos(a), r * np.sin(a)


def _face(ax, title):
    from matplotlib.patches import Circle
    ax.set_xlim(-1.18, 1.18)
    ax.set_ylim(-1.18, 1.18)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.add_patch(Circle((0, 0), 1.12, color="#3a3a3a", zorder=0))
    ax.add_patch(Circle((0, 0), 1.03, color=_FACE, zorder=1))
    ax.set_title(title, color=_INK, fontsize=9, pad=2)


def _scale(ax, v0, v1, major, minor, label=lambda v: f"{v:g}", a0=-135.0, a1=135.0, r=1.0, size=7):
    """Ticks and numerals of a dial (the ticks one collection: a line each cost a tenth of the panel's time)."""
    from matplotlib.collections import LineCollection
    n = int(round((v1 - v0) / minor))
    ticks, widths = [], []
    for i in range(n + 1):
        v = v0 + i * minor
        ang = _dial_angle(v, v0, v1, a0, a1)
        is_major = abs(((v - v0) / major) - round((v - v0) / major)) < 1e-6
        ticks.append([_polar(ang, r * (0.82 if is_major else 0.9)), _polar(ang, r * 0.99)])
        widths.append(1.6 if is_major else 0.8)
        if is_major:
            xt, yt = _polar(ang, r * 0.66)
            ax.text(xt, yt, label(v), color=_INK, fontsize=size, ha="center", va="center", zorder=2)
    ax.add_collection(LineCollection(ticks, colors=_INK, linewidths=widths, capstyle="projecting", zorder=2),
                      autolim=False)


def _needle(ax, length=0.85, width=2.2, color=_NEEDLE, tail=0.15):
    """A pointer (its angle set by :func:`_point`) and its hub."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle
    line = Line2D([0, 0], [0, length], color=color, lw=width, solid_capstyle="round", zorder=5)
    line.pointer = (length, tail)
    ax.add_line(line)
    ax.add_patch(Circle((0, 0), 0.06, color="#888888", zorder=6))
    return line


def _point(line, angle):
    length, tail = line.pointer
    x1, y1 = _polar(angle, length)
    x0, y0 = _polar(angle + 180.0, tail)
    line.set_data([x0, x1], [y0, y1])


def _readout(ax, y, size=8, boxed=False):
    kw = dict(bbox=dict(facecolor="black", edgecolor="#555555", pad=1.5)) if boxed else {}
    return ax.text(0, y, "", color=_INK, fontsize=size, ha="center", zorder=7, **kw)


def panel_figure(reading: dict, title: str = ""):
    """The 1958 cockpit's instruments, as a recording's display nets set them at one time.

    ``reading`` maps each instrument's quantity to its value in instrument
    units: ``cas`` (kt), ``mach``, ``h`` (ft), ``vsi`` (ft/min), ``theta``,
    ``phi``, ``psi`` (deg), ``turn`` (deg/s), ``nz``, ``ny`` (g), ``beta``
    (deg), ``lamp`` (the Ay monitor's, on or off) and ``t`` (s); a missing
    one reads zero.  Eight dials (:data:`PANEL_LAYOUT`): airspeed, Machmeter,
    attitude, altimeter (thousands and hundreds pointers), g meter, turn and
    slip, heading, vertical speed.  :func:`update_panel` moves what moves, for
    the frames of an animation (:func:`panel_frames`).
    """
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Circle, Polygon
    fig = _figure((12.0, 6.6))
    fig.patch.set_facecolor("#262626")
    axes = fig.subplots(2, 4)
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.04, top=0.88, wspace=0.08, hspace=0.2)
    ax = {name: axes[i][j] for i, row in enumerate(PANEL_LAYOUT) for j, name in enumerate(row)}
    for a in ax.values():
        a.set_facecolor("#262626")
    d = {}                                  # what moves
    _face(ax["asi"], "AIRSPEED  kt (CAS)")
    _scale(ax["asi"], 0, 900, 100, 50, a0=-150, a1=150)
    d["asi"], d["asi text"] = _needle(ax["asi"]), _readout(ax["asi"], -0.42)
    _face(ax["mach"], "MACH")
    _scale(ax["mach"], 0, 3.0, 0.5, 0.1, label=lambda v: f"{v:.1f}", a0=-150, a1=150)
    d["mach"], d["mach text"] = _needle(ax["mach"]), _readout(ax["mach"], -0.42)
    _face(ax["altimeter"], "ALTITUDE  ft")
    _scale(ax["altimeter"], 0, 10, 1, 0.2, label=lambda v: f"{v:.0f}" if v < 10 else "", a0=0, a1=360)
    d["alt 10000"] = _needle(ax["altimeter"], length=0.5, width=4.0)
    d["alt 1000"] = _needle(ax["altimeter"], length=0.88, width=1.8)
    d["alt text"] = _readout(ax["altimeter"], -0.45, boxed=True)
    _face(ax["vsi"], "VERTICAL SPEED  1000 ft/min")
    _scale(ax["vsi"], -6, 6, 2, 0.5, label=lambda v: f"{abs(v):.0f}", a0=-260, a1=80)   # 0 at 9 o'clock
    ax["vsi"].text(0.0, 0.3, "UP", color=_INK, fontsize=7, ha="center")
    ax["vsi"].text(0.0, -0.36, "DOWN", color=_INK, fontsize=7, ha="center")
    d["vsi"] = _needle(ax["vsi"])
    _face(ax["g"], "ACCELERATION  g")
    _scale(ax["g"], -3, 8, 1, 0.5, a0=-150, a1=150)
    d["g"], d["g text"] = _needle(ax["g"]), _readout(ax["g"], -0.42)
    # the attitude indicator: the horizon moves with pitch and turns with bank, the aircraft stays
    a = ax["attitude"]
    _face(a, "ATTITUDE")
    clip = Circle((0, 0), 1.03, transform=a.transData)
    d["sky"] = a.add_patch(Polygon([[0, 0]] * 4, color="#2f6fb0", zorder=2))
    d["ground"] = a.add_patch(Polygon([[0, 0]] * 4, color="#6b4a2b", zorder=2))
    d["ladder"] = a.add_collection(LineCollection([], colors="white", linewidths=[1.5, 1, 1, 1, 1], zorder=3))
    for art in (d["sky"], d["ground"], d["ladder"]):
        art.set_clip_path(clip)
    d["aircraft"] = a.plot([-0.55, -0.15, -0.08, 0, 0.08, 0.15, 0.55], [0, 0, -0.1, 0, -0.1, 0, 0],
                           color="#ffcc00", lw=3, zorder=4)[0]       # fixed, but drawn over the horizon
    d["sky pointer"] = a.plot([0, 0], [0.88, 1.02], color="#ffcc00", lw=3, zorder=4)[0]
    d["attitude text"] = a.text(0, -0.8, "", color="white", fontsize=7, ha="center", zorder=4)
    # the heading card turns under the lubber line
    a = ax["heading"]
    _face(a, "HEADING")
    d["card"] = a.add_collection(LineCollection([], colors=_INK, linewidths=[1.4 if k % 3 == 0 else 0.7
                                                                            for k in range(36)], zorder=3))
    d["card labels"] = [a.text(0, 0, {0: "N", 90: "E", 180: "S", 270: "W"}.get(deg, f"{deg // 10}"),
                               color=_INK, fontsize=8, ha="center", va="center", zorder=3)
                        for deg in range(0, 360, 30)]
    d["lubber"] = a.plot([0, 0], [1.0, 0.78], color="#ffcc00", lw=3, zorder=4)[0]    # fixed, over the card
    a.plot([-0.3, 0.3, 0, 0, -0.12, 0.12], [0.05, 0.05, 0.05, -0.35, -0.3, -0.3], color="#ffcc00", lw=2, zorder=4)
    d["heading text"] = _readout(a, -0.55)
    # the turn and slip: the needle (2 min turn = 3 deg/s) and the ball, thrown against the lateral acceleration
    a = ax["turn"]
    _face(a, "TURN AND SLIP")
    for rate in (-6, -3, 3, 6):
        ang = _dial_angle(rate, -9, 9, -60, 60)
        x0, y0 = _polar(ang, 0.78)
        x1, y1 = _polar(ang, 0.98)
        a.plot([x0, x1], [y0, y1], color=_INK, lw=2.0 if abs(rate) == 3 else 1.0, zorder=2)
    tube = np.linspace(-0.55, 0.55, 50)
    a.plot(tube, -0.55 + 0.35 * tube ** 2, color="#777777", lw=14, solid_capstyle="round", zorder=2)
    for x in (-0.09, 0.09):
        a.plot([x, x], [-0.66, -0.44], color=_INK, lw=1.0, zorder=3)
    a.text(0, 0.28, "2 MIN\nTURN", color=_INK, fontsize=6, ha="center", va="center", zorder=2)
    d["turn"] = _needle(a, length=0.8, width=3.0, tail=0.0)
    d["ball"] = a.add_patch(Circle((0, -0.55), 0.075, color="black", zorder=4))
    d["turn text"] = a.text(0, -0.88, "", color=_INK, fontsize=7, ha="center", zorder=4)
    # the Ay monitor's lamp, and the time
    d["lamp"] = fig.text(0.975, 0.955, "Ay", fontsize=10, ha="center", va="center",
                         bbox=dict(boxstyle="circle", edgecolor="#666666"))
    d["title"] = fig.suptitle("", color=_INK, fontsize=11)
    fig.panel_axes, fig.panel_artists, fig.panel_title = ax, d, title
    update_panel(fig, reading)
    return fig


def update_panel(fig, reading: dict) -> None:
    """Move the pointers, horizon, card and ball of a :func:`panel_figure` to a new reading."""
    d = fig.panel_artists
    r = {k: float(reading.get(k, 0.0) or 0.0) for k in ("cas", "mach", "h", "vsi", "theta", "phi", "psi",
                                                        "turn", "nz", "ny", "beta")}
    _point(d["asi"], _dial_angle(r["cas"], 0, 900, -150, 150))
    d["asi text"].set_text(f"{r['cas']:.0f}")
    _point(d["mach"], _dial_angle(r["mach"], 0, 3.0, -150, 150))
    d["mach text"].set_text(f"{r['mach']:.3f}")
    h = r["h"]
    _point(d["alt 10000"], 360.0 * (h % 10000.0) / 10000.0)
    _point(d["alt 1000"], 360.0 * (h % 1000.0) / 1000.0)
    d["alt text"].set_text(f"{h:,.0f}")
    _point(d["vsi"], _dial_angle(r["vsi"] / 1000.0, -6, 6, -260, 80))
    _point(d["g"], _dial_angle(r["nz"], -3, 8, -150, 150))
    d["g text"].set_text(f"{r['nz']:+.2f}")
    phi, per_deg = np.radians(r["phi"]), 0.035         # the world turns against the bank
    c, s = np.cos(phi), np.sin(phi)
    off = -r["theta"] * per_deg

    def rot(pts):
        pts = np.asarray(pts, float)
        return np.column_stack([c * pts[:, 0] - s * pts[:, 1], s * pts[:, 0] + c * pts[:, 1]])

    d["sky"].set_xy(rot([(-3, off), (3, off), (3, off + 3), (-3, off + 3)]))
    d["ground"].set_xy(rot([(-3, off), (3, off), (3, off - 3), (-3, off - 3)]))
    rungs = [(3.0, 0)] + [(0.25 if abs(deg) == 10 else 0.4, deg) for deg in (-20, -10, 10, 20)]
    d["ladder"].set_segments([rot([(-w, off + deg * per_deg), (w, off + deg * per_deg)]) for w, deg in rungs])
    d["sky pointer"].set_data(*_polar(-r["phi"], np.array([0.88, 1.02])))
    d["attitude text"].set_text(f"θ {r['theta']:+.1f}°  φ {r['phi']:+.1f}°")
    psi = r["psi"] % 360.0
    segments = []
    for k in range(36):
        ang = 10 * k - psi
        segments.append([_polar(ang, 0.86 if k % 3 == 0 else 0.92), _polar(ang, 0.99)])
    d["card"].set_segments(segments)
    for k, label in enumerate(d["card labels"]):
        ang = 30 * k - psi
        label.set_position(_polar(ang, 0.7))
        label.set_rotation(-ang)
    d["heading text"].set_text(f"{psi:05.1f}°")
    _point(d["turn"], _dial_angle(r["turn"], -9, 9, -60, 60))
    xb = min(max(-r["ny"] * 5.0, -0.5), 0.5)
    d["ball"].set_center((xb, -0.55 + 0.35 * xb ** 2))
    d["turn text"].set_text(f"β {r['beta']:+.2f}°  n_y {r['ny']:+.3f} g")
    lamp = bool(reading.get("lamp"))
    d["lamp"].set_color("white" if lamp else "#888888")
    d["lamp"].get_bbox_patch().set_facecolor("#ff2020" if lamp else "#402020")
    title = fig.panel_title
    d["title"].set_text(f"{title}{'   ' if title else ''}t = {float(reading.get('t', 0.0)):.2f} s")


def save_gif(frames, path, fps: float = 10.0) -> Path:
    """Write images (RGB arrays, or PIL images) as an animated GIF, whole or not at all (as :func:`save`)."""
    from PIL import Image
    images = [f if isinstance(f, Image.Image) else Image.fromarray(np.asarray(f)) for f in frames]
    if not images:
        raise ValueError("no frames to write")
    return write_whole(path, lambda tmp: images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:],
                                                        duration=int(round(1000.0 / fps)), loop=0))


def figure_image(fig, dpi: int = 60) -> np.ndarray:
    """A figure drawn to an RGB array."""
    fig.set_dpi(dpi)
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()


def panel_frames(readings, title: str = "", dpi: int = 60):
    """The panel at each reading, as RGB arrays: an animation's frames (see :func:`save_gif`).

    The faces are drawn once; each frame restores them and draws only what moves.
    """
    readings = iter(readings)
    first = next(readings, None)
    if first is None:
        return
    fig = panel_figure(first, title)
    fig.set_dpi(dpi)
    moving = [a for v in fig.panel_artists.values() for a in (v if isinstance(v, list) else [v])]
    for art in moving:
        art.set_visible(False)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    for art in moving:
        art.set_visible(True)
    reading = first
    while reading is not None:
        update_panel(fig, reading)
        canvas.restore_region(background)
        for art in moving:
            fig.draw_artist(art)
        yield np.asarray(canvas.buffer_rgba())[..., :3].copy()
        reading = next(readings, None)


def _safe_filename(text: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "_-" else "_" for ch in text)


__all__ = ["save", "strip_chart_frame", "strip_chart_figure", "strip_chart", "card_figure", "draw_cards", "envelope_figure",
           "panel_figure", "update_panel", "panel_frames", "save_gif", "figure_image", "PANEL_LAYOUT", "CHART_REACH"]
