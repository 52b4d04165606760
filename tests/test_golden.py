"""Today's results, bit for bit: every example patch and Arrow scenario against its fingerprint.

The fingerprints (``tests/data/golden.json``) were taken by
``tests/data/make_golden.py`` at the commit the file names, before the
package was reshaped; a refactor that changes one bit of one trace fails
here, and names the case.
"""
import json
from pathlib import Path

import pytest

from data.make_golden import compute

GOLDEN = json.loads((Path(__file__).parent / "data" / "golden.json").read_text())


@pytest.fixture(scope="module")
def now():
    return compute()


@pytest.mark.parametrize("case", sorted(GOLDEN["cases"]))
def test_bit_identical_to_the_fingerprint(now, case):
    want, got = GOLDEN["cases"][case], now[case]
    assert got["nets"] == want["nets"]
    if "final" in want:
        assert got["rows"] == want["rows"]
        assert got["final"] == want["final"]
        assert got["overloads"] == want["overloads"]
    assert got["digest"] == want["digest"], f"{case}: traces differ from {GOLDEN['commit'][:7]}"
