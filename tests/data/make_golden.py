"""Fingerprints of today's results, to hold later code to them bit for bit.

Run once, at the commit named in ``golden.json``, with
``python tests/data/make_golden.py``; the tests (``tests/test_golden.py``)
then recompute every case and compare SHA-256 digests of the raw float64
bytes.  A digest is not an answer: it only says "the same as at that
commit".  The physics is checked elsewhere against analytic solutions and
the engineering reference.
"""
from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent

#: patch examples: (file, t_end, dt, method)
PATCH_CASES = [("oscillator", 10.0, 1e-3, "rk4"), ("decay", 5.0, 1e-3, "rk4"), ("bang_bang", 30.0, 1e-3, "rk4"),
               ("division", 8.0, 1e-3, "rk4"), ("overload", 15.0, 1e-3, "rk4"), ("card_sweep", 10.0, 1e-3, "rk4"),
               ("oscillator", 10.0, 1e-3, "euler"), ("bang_bang", 30.0, 1e-3, "heun")]
#: Arrow scenarios, flown for this long (s)
SCENARIOS = [("arrow_elevator_doublet", 20.0), ("arrow_rudder_doublet", 20.0), ("arrow_aileron_pulse", 20.0),
             ("arrow_sideslip_release", 20.0)]


def digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        a = np.ascontiguousarray(np.asarray(a, dtype=np.float64))
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def recording_digest(rec) -> dict:
    ov = sorted((o.element, o.first_time, o.peak, o.time_overloaded) for o in rec.overloads)
    return {"nets": list(rec.nets), "rows": int(len(rec.t)), "digest": digest(rec.t, rec.data),
            "final": [float(x) for x in rec.data[-1]], "overloads": [list(o) for o in ov]}


def environment() -> dict:
    """The versions that decide the last bits: a fingerprint is bit-exact only where they are the same."""
    import platform

    import numba
    import scipy
    return {"python": platform.python_version(), "numpy": np.__version__, "numba": numba.__version__,
            "scipy": scipy.__version__, "machine": platform.machine()}


def compute() -> dict:
    import arrow_analog
    out = {}
    for name, t_end, dt, method in PATCH_CASES:
        m = arrow_analog.load(ROOT / "examples" / f"{name}.yaml")
        rec = m.run(t_end, dt=dt, method=method, progress=False)
        out[f"{name}-{method}"] = recording_digest(rec)
    from arrow_analog.flight.scenario import fly, load_scenario
    for name, t_end in SCENARIOS:
        sc = load_scenario(ROOT / "examples" / f"{name}.yaml")
        sc.t_end = t_end
        if hasattr(sc, "dampers"):          # since issue 8: today's machine is the one with the dampers out
            sc.dampers = ()
        flight = fly(sc, progress=False)
        out[name] = recording_digest(flight.recording)
        if name == "arrow_elevator_doublet":
            v = flight.machine.settle("IC", set=flight.settings)
            names = sorted(v)
            out["arrow-static-reading"] = {"nets": names, "digest": digest([v[n] for n in names]),
                                           "volts": v}
    return out


if __name__ == "__main__":
    commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    cases = compute()
    cases["arrow-static-reading"].pop("volts")
    (HERE / "golden.json").write_text(json.dumps({"commit": commit, "environment": environment(), "cases": cases},
                                                 indent=1) + "\n")
    print(f"{len(cases)} cases fingerprinted at {commit}", file=sys.stderr)
