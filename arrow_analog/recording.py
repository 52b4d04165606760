"""A run's traces, in machine volts and in engineering units, and its overloads.

>>> import numpy as np
>>> r = Recording(t=np.array([0.0, 1.0]), data=np.array([[40.0], [20.0]]),
...               nets={"40M": NetInfo("Mach", "1", 40.0)})
>>> r.eng("40M")
array([1. , 0.5])
>>> print(r.overload_report())
Overloads: none (every amplifier and servo command stayed within ±100 V, every card wiper on its taps)
"""
from __future__ import annotations

import csv
import os
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np

from .elements import KINDS, MACHINE_UNIT
from .errors import SettingError
from .plots import strip_chart_figure
from .resources import write_whole

#: the suffixes :meth:`Recording.save` writes, and how (no suffix: NPZ, as it always was)
SAVE_FORMATS = {".csv": "to_csv", ".npz": "to_npz", "": "to_npz"}
#: rows of a CSV recording formatted at a time (:meth:`Recording.to_csv`)
CSV_BLOCK = 10_000


class NetInfo(NamedTuple):
    """What a recorded net stands for: ``scale`` volts per ``unit`` of ``quantity``."""

    quantity: str
    unit: str
    scale: float


#: how the overload report counts what overloaded, by the kind's ``overload``: (one, more than one)
_OVERLOADED = {"demand": ("amplifier", "amplifiers"), "stop": ("servo at its stop", "servos at their stops"),
               "taps": ("card past its taps", "cards past their taps")}


@dataclass(frozen=True)
class Overload:
    """A block past its limit: when first, how far, how long.

    An amplifier whose demand passed the machine unit; a servo commanded past
    the shaft's end (the machine unit: its peak is the command); a card whose
    wiper left its taps (its peak is the wiper's |V|).
    """

    element: str
    kind: str
    sheet: str
    first_time: float
    peak: float
    time_overloaded: float


@dataclass
class Recording:
    """What the recorder drew: ``t`` and one column of volts per recorded net.

    ``nets`` maps each recorded net, in column order, to its
    :class:`NetInfo` (quantity, unit, scale in volts per unit).  ``status`` is 'completed', or why the run
    stopped early ('halted at first overload').
    """

    t: np.ndarray
    data: np.ndarray
    nets: dict
    overloads: list = field(default_factory=list)
    status: str = "completed"
    dt: float = 0.0
    method: str = ""
    engine: str = ""          # which engine ran: generated, interpreter or oracle

    def __post_init__(self):
        self.nets = {n: NetInfo(*info) for n, info in self.nets.items()}

    @property
    def interrupted(self) -> bool:
        """Whether the run was stopped by the operator (Ctrl-C) before its end."""
        return self.status.startswith("interrupted")

    def _col(self, net: str) -> int:
        try:
            return list(self.nets).index(net)
        except ValueError:
            raise KeyError(f"net {net!r} was not recorded") from None

    def volts(self, net: str) -> np.ndarray:
        """The net's trace in machine volts."""
        return self.data[:, self._col(net)]

    def eng(self, net: str) -> np.ndarray:
        """The net's trace in engineering units (volts / scale)."""
        return self.volts(net) / self.nets[net].scale

    def peaks(self) -> dict:
        """Each net's peak |V| over the run."""
        return {n: float(np.max(np.abs(self.data[:, i]))) if len(self.t) else 0.0
                for i, n in enumerate(self.nets)}

    def plot(self, nets=None, title: str = "", overloaded=()):
        """A strip chart of the recorded nets (default: the first eight), as a matplotlib Figure."""
        return strip_chart_figure(self, nets, title=title, overloaded=overloaded)

    def to_pandas(self, units: str = "eng"):
        """The traces as a :class:`pandas.DataFrame` indexed by t, one column per net.

        ``units="eng"`` (default) gives each column in its quantity's
        engineering units, ``"volts"`` in machine volts; ``df.attrs["nets"]``
        keeps each net's :class:`NetInfo`.  Needs pandas (``pip install
        'arrow_analog[pandas]'``).
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Recording.to_pandas needs pandas: pip install 'arrow_analog[pandas]'") from None
        if units not in ("eng", "volts"):
            raise ValueError(f"units is 'eng' or 'volts', not {units!r}")
        cols = {n: (self.eng(n) if units == "eng" else self.volts(n)) for n in self.nets}
        df = pd.DataFrame(cols, index=pd.Index(self.t, name="t [s]"))
        df.attrs["nets"] = dict(self.nets)
        df.attrs["units"] = units
        return df

    def overload_report(self) -> str:
        """One readable block: which amplifiers, servos and cards overloaded, when, how far, how long."""
        if not self.overloads:
            return (f"Overloads: none (every amplifier and servo command stayed within ±{MACHINE_UNIT:g} V, "
                    f"every card wiper on its taps)")
        counts = dict.fromkeys(_OVERLOADED, 0)
        for o in self.overloads:
            counts[KINDS[o.kind].overload if o.kind in KINDS else "demand"] += 1
        what = ", ".join(f"{c} {_OVERLOADED[k][c > 1]}" for k, c in counts.items() if c)
        rows = [f"Overloads: {what}" + (f" ({self.status})" if self.status != "completed" else ""),
                f"  {'element':<14}{'kind':<12}{'sheet':<12}{'first (s)':>10}{'peak |V|':>10}{'over (s)':>10}"]
        for o in sorted(self.overloads, key=lambda o: (o.first_time, o.element)):
            rows.append(f"  {o.element:<14}{o.kind:<12}{o.sheet:<12}{o.first_time:>10.4f}"
                        f"{o.peak:>10.2f}{o.time_overloaded:>10.4f}")
        return "\n".join(rows)

    # ------------------------------------------------------------------ files
    def save(self, path, overwrite: bool = False) -> Path:
        """Write CSV (``.csv``) or NPZ (``.npz``, or no suffix); refuses to overwrite unless asked.

        Another suffix is refused (:class:`~arrow_analog.errors.SettingError`),
        and so is a path that exists but is not a regular file (a folder, a
        device such as ``/dev/full``): the file is written beside it and renamed
        over it, which must never replace a folder or a device.
        """
        path = Path(path)
        suffix = path.suffix.lower()
        if suffix not in SAVE_FORMATS:
            raise SettingError(f"{path}: unknown suffix {path.suffix!r}: a recording is .csv or .npz")
        if path.exists() and not path.is_file():
            raise SettingError(f"{path}: not a regular file (a folder or a device); not overwritten")
        if path.exists() and not overwrite:
            raise FileExistsError(f"{path} exists; not overwritten")
        return write_whole(path, getattr(self, SAVE_FORMATS[suffix]), make_folder=False)   # whole or not at all

    def to_csv(self, path) -> None:
        """A header row ``t`` and ``net [V]``, a units row, then one row per sample."""
        with open(path, "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(["t"] + list(self.nets))
            first = "s" if self.status == "completed" else f"s ({self.status})"     # a run cut short says so
            w.writerow([first] + [f"V ({s:g} V/{u})" for _q, u, s in self.nets.values()])
            # each float as its repr, the shortest text that reads back the same, as the csv writer gives it
            # (numbers need no quoting), joined here in blocks of rows: about twice as fast as the writer
            rows = np.column_stack([self.t, self.data])
            for k in range(0, len(rows), CSV_BLOCK):
                f.write("".join([",".join(map(repr, row)) + "\r\n" for row in rows[k:k + CSV_BLOCK].tolist()]))

    def to_npz(self, path) -> None:
        names = list(self.nets)
        meta = np.array([[q, u, repr(s)] for q, u, s in self.nets.values()], dtype=str).reshape(-1, 3)
        ov = np.array([[o.element, o.kind, o.sheet, repr(o.first_time), repr(o.peak), repr(o.time_overloaded)]
                       for o in self.overloads], dtype=str).reshape(-1, 6)
        with open(path, "wb") as f:
            np.savez(f, t=self.t, data=self.data, names=np.array(names, dtype=str), meta=meta,
                     overloads=ov, status=np.array(self.status), dt=np.array(self.dt),
                     method=np.array(self.method))

    @classmethod
    def load(cls, path) -> "Recording":
        """Read a recording written by :meth:`to_npz`."""
        with np.load(path, allow_pickle=False) as z:
            nets = {str(n): NetInfo(str(m[0]), str(m[1]), float(m[2])) for n, m in zip(z["names"], z["meta"])}
            ovs = [Overload(str(o[0]), str(o[1]), str(o[2]), float(o[3]), float(o[4]), float(o[5]))
                   for o in z["overloads"]]
            return cls(t=z["t"], data=z["data"], nets=nets, overloads=ovs, status=str(z["status"]),
                       dt=float(z["dt"]), method=str(z["method"]))


class Tape:
    """The recorder's paper: rows taken from the kernel after each call, kept in memory or on disk.

    A run is made in chunks; after each, :meth:`take` moves the rows the
    kernel wrote into its small buffer onto the tape and empties the buffer.
    A recording that would exceed ``stream_bytes`` streams to a temporary
    file instead of memory, so a long run never allocates every row up front.
    """

    def __init__(self, n_cols: int, max_rows: int, stream_bytes: int):
        self.n_cols = n_cols
        self.rows = 0
        self._t, self._data = [], []
        self._file = None
        if max_rows * (n_cols + 1) * 8 > stream_bytes:
            self._file = tempfile.NamedTemporaryFile(prefix="arrow_analog-", suffix=".rec", delete=False)

    def take(self, recorder) -> None:
        """Move the kernel's buffered rows (``recorder.t``/``data`` up to ``row[0]``) onto the tape."""
        n = int(recorder.row[0])
        if n == 0:
            return
        if self._file is not None:
            self._file.write(np.column_stack([recorder.t[:n], recorder.data[:n]]).tobytes())
        else:
            self._t.append(recorder.t[:n].copy())
            self._data.append(recorder.data[:n].copy())
        self.rows += n
        recorder.row[0] = 0

    def finish(self):
        """(t, data): in memory, or memory-mapped from the tape's file (removed once mapped)."""
        if self._file is None:
            if not self._t:
                return np.zeros(0), np.zeros((0, self.n_cols))
            return np.concatenate(self._t), np.concatenate(self._data)
        self._file.close()
        try:
            if self.rows == 0:
                return np.zeros(0), np.zeros((0, self.n_cols))
            block = np.memmap(self._file.name, dtype=np.float64, mode="r", shape=(self.rows, self.n_cols + 1))
            return block[:, 0], block[:, 1:]
        finally:
            os.unlink(self._file.name)


def free_name(path) -> Path:
    """``path`` if it does not exist, else ``stem-1.suffix``, ``stem-2.suffix``, ...: never overwrites."""
    path = Path(path)
    if not path.exists():
        return path
    i = 1
    while True:
        p = path.with_name(f"{path.stem}-{i}{path.suffix}")
        if not p.exists():
            return p
        i += 1


def may_write(path, force: bool = False) -> bool:
    """Whether to write ``path``: yes if new or forced; if it exists, ask on a terminal, else no.

    An end of input at the question (Ctrl-D) is a no.
    """
    path = Path(path)
    if force or not path.exists():
        return True
    if sys.stdin is not None and sys.stdin.isatty() and os.environ.get("CI") is None:
        try:
            answer = input(f"{path} exists. Overwrite? [y/N] ")
        except EOFError:                   # Ctrl-D, or the input ran out: no
            print()
            return False
        return answer.strip().lower() in ("y", "yes")
    return False
