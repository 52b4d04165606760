"""Fingerprint of the Arrow patch as compiled: every array of its program, and its nets.

Made from the sheets as they stood before they were rewritten in block
style (commit d54353a), compiled by the compiler of the commit it names:
``python tests/data/make_arrow_program.py [SHEETS_FOLDER [SHEETS_COMMIT]]``
(the folder holding that commit's ``patches/arrow`` sheets; by default the
current ones).  ``tests/test_netlist.py`` then compiles ``patches/arrow`` and
compares.  When the compiler's layout changes on purpose, the fingerprint is
made again from the old sheets (``git show d54353a:patches/arrow/...``),
never from the rewritten ones.  The rewrite may change how a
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
    sheets = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "patches" / "arrow"
    sheets_commit = sys.argv[2] if len(sys.argv) > 2 else commit
    OUT.write_text(json.dumps({"commit": commit, "sheets_commit": sheets_commit, **fingerprint(sheets)}, indent=1)
                   + "\n")
    print(f"Arrow program of the sheets at {sheets_commit} fingerprinted by the compiler at {commit}", file=sys.stderr)
