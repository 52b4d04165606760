"""The instrument panel: sheet 3.20's lines read off a recording, for :func:`~arrow_analog.plots.panel_figure`.

Each instrument reads one net of the display sheet (:data:`INSTRUMENT_NETS`),
in the instrument's units (the net's scale says how many volts a unit is).
A recording made with those nets (``arrow-analog run`` records them for the
default job; ``--nets`` can name them) draws as the panel at one time
(:func:`panel_at`) or as an animated GIF of the run (:func:`panel_gif`).

>>> sorted(INSTRUMENT_NETS)[:4]
['beta', 'cas', 'h', 'lamp']
"""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from ..errors import AnalogError
from ..plots import panel_figure, panel_frames, save, save_gif, update_panel
from ..recording import NetInfo, Recording

#: instrument quantity -> the net of sheet 3.20 (or 3.25) that drives it
INSTRUMENT_NETS = {"cas": "cas/10", "mach": "machmeter", "h": "altimeter", "vsi": "vsi",
                   "theta": "pitch_attitude", "phi": "bank_attitude", "psi": "heading", "turn": "turn_rate",
                   "nz": "g_meter", "ny": "slip", "beta": "sideslip", "lamp": "ay_lamp"}
#: the nets a run records so that its panel can be drawn
DISPLAY_NETS = tuple(INSTRUMENT_NETS.values())


class PanelError(AnalogError, ValueError):
    """A recording that cannot be drawn as the panel; the message says why."""


def load_recording(path) -> Recording:
    """A recording written by :meth:`Recording.save`: NPZ, or CSV (its scales read from the units row)."""
    path = Path(path)
    if path.suffix.lower() != ".csv":
        return Recording.load(path)
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if len(rows) < 3 or not rows[0] or rows[0][0] != "t":
        raise PanelError(f"{path}: not a recording (a header row t, net..., a units row, then samples)")
    nets = {}
    for name, unit in zip(rows[0][1:], rows[1][1:]):
        # "V (0.1 V/kt)": the scale, then the unit
        inner = unit.strip()[3:-1] if unit.strip().startswith("V (") else ""
        scale, _, u = inner.partition(" V/")
        try:
            nets[name] = NetInfo(name, u, float(scale))
        except ValueError:
            raise PanelError(f"{path}: net {name}: unreadable units {unit!r}") from None
    data = np.array([[float(x) for x in row] for row in rows[2:] if row], float)
    return Recording(t=data[:, 0], data=data[:, 1:], nets=nets)


def missing_nets(rec) -> list:
    return [n for n in DISPLAY_NETS if n not in rec.nets]


def _check(rec, where: str = "the recording"):
    missing = missing_nets(rec)
    if missing:
        raise PanelError(f"{where} has no {', '.join(missing)}: record the display nets of sheet 3.20 "
                         f"(arrow-analog run --nets {','.join(DISPLAY_NETS)})")


def reading(rec, i: int) -> dict:
    """The instruments at sample i, in instrument units (the lamp lit above half the reference)."""
    out = {q: float(rec.eng(net)[i]) for q, net in INSTRUMENT_NETS.items() if q != "lamp"}
    out["lamp"] = bool(rec.volts(INSTRUMENT_NETS["lamp"])[i] > 50.0)
    out["t"] = float(rec.t[i])
    return out


def peak_time(rec, nets=None) -> float:
    """When the response is largest: the time the nets (default: all but the display's) are, together,
    farthest from where they started, each against its own largest excursion."""
    nets = [n for n in (nets or rec.nets) if n not in DISPLAY_NETS] or list(rec.nets)
    total = np.zeros(len(rec.t))
    for n in nets:
        dev = np.abs(rec.volts(n) - rec.volts(n)[0])
        top = float(np.max(dev))
        if top > 0:
            total += dev / top
    return float(rec.t[int(np.argmax(total))])


def panel_at(rec, path, at: float | None = None, title: str = "", figure=None) -> tuple[Path, float]:
    """The panel at time ``at`` (default: :func:`peak_time`) as a PNG; returns (path, the time drawn).

    ``figure``: a :func:`~arrow_analog.plots.panel_figure` built beforehand (while the run flew), moved
    to this reading and titled instead of a new one built; the same picture, to the pixel.
    """
    _check(rec)
    t = peak_time(rec) if at is None else float(at)
    if not rec.t[0] <= t <= rec.t[-1]:
        raise PanelError(f"--at {t:g}: the recording runs from {rec.t[0]:g} to {rec.t[-1]:g} s")
    i = int(np.argmin(np.abs(rec.t - t)))
    if figure is None:
        figure = panel_figure(reading(rec, i), title)
    else:
        figure.panel_title = title
        update_panel(figure, reading(rec, i))
    return save(figure, path), float(rec.t[i])


def panel_gif(rec, path, fps: float = 5.0, title: str = "", dpi: int = 60) -> tuple[Path, int]:
    """The run as an animated GIF at ``fps`` frames per second of flight; returns (path, frames)."""
    _check(rec)
    times = np.arange(rec.t[0], rec.t[-1] + 1e-9, 1.0 / fps)
    idx = np.unique(np.searchsorted(rec.t, times).clip(0, len(rec.t) - 1))
    frames = list(panel_frames((reading(rec, int(i)) for i in idx), title, dpi))
    return save_gif(frames, path, fps), len(frames)
