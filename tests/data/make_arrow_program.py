"""Fingerprint of the Arrow patch as compiled: every array of its program, and its nets.

Run once, on the sheets as they stood before they were rewritten in block
style (``python tests/data/make_arrow_program.py``); ``tests/test_netlist.py``
then compiles ``patches/arrow`` and compares.  The rewrite may change how a
sheet reads (block style, expressions, implicit card wipers) but not one bit
of what the kernel runs: each array's SHA-256 is taken over its dtype, shape
and raw bytes, and every net's name, quantity, unit and scale (as the exact
``float.hex`` of its double) is kept in full.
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
OUT = HERE / "arrow_program.json"


def array_digest(a) -> str:
    a = np.ascontiguousarray(np.asarray(a))
    h = hashlib.sha256()
    h.update(f"{a.dtype.str} {a.shape}".encode())
    h.update(a.tobytes())
    return h.hexdigest()


def fingerprint(path=ROOT / "patches" / "arrow") -> dict:
    import arrow_analog
    prog = arrow_analog.load(path).program
    nets = prog.patch.nets
    return {
        "arrays": {f: array_digest(getattr(prog.arrays, f)) for f in prog.arrays._fields},
        "net_names": list(prog.net_names),
        "block_names": list(prog.block_names),
        "order_names": [str(x) for x in prog.order_names],
        "nets": {n: [nets[n].quantity, nets[n].unit, float(nets[n].scale).hex()] for n in prog.net_names},
    }


if __name__ == "__main__":
    commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    OUT.write_text(json.dumps({"commit": commit, **fingerprint()}, indent=1) + "\n")
    print(f"Arrow program fingerprinted at {commit}", file=sys.stderr)
