"""Strip charts: recorder traces in machine volts, with the engineering scale beside them."""
from __future__ import annotations

from pathlib import Path

import numpy as np


def strip_chart(rec, nets, path, title: str = "", overloaded=()) -> Path:
    """One trace per net, stacked as on a pen recorder, written as a PNG.

    Each trace's left axis is machine volts, spanning the trace's travel (the
    ±100 V machine unit dashed where in view);
    the right axis reads the same trace in engineering units (volts / scale).
    Nets driven by an amplifier that overloaded are drawn red.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    nets = list(nets)
    fig, axes = plt.subplots(len(nets), 1, sharex=True, figsize=(9, 1.6 + 1.45 * len(nets)), squeeze=False)
    for ax, net in zip(axes[:, 0], nets):
        quantity, unit, scale = rec.nets[net]
        v = rec.volts(net)
        ax.plot(rec.t, v, color="tab:red" if net in overloaded else "tab:blue", lw=1.2)
        lo, hi = (float(np.min(v)), float(np.max(v))) if len(v) else (-100.0, 100.0)
        pad = max(0.1 * (hi - lo), 0.25)          # the pen's travel, not the whole ±100 V
        lo, hi = max(lo - pad, -115.0), min(hi + pad, 115.0)
        for y in (-100, 100):
            if lo <= y <= hi:
                ax.axhline(y, color="0.5", ls="--", lw=0.7)
        ax.set_ylim(lo, hi)
        ax.set_ylabel(f"{net}\n[V]", rotation=0, ha="right", va="center", fontsize=9)
        ax.grid(True, lw=0.3)
        sec = ax.secondary_yaxis("right", functions=(lambda x, s=scale: x / s, lambda y, s=scale: y * s))
        sec.set_ylabel(f"{quantity} [{unit}]", fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
