"""Today's results, bit for bit: every example patch and Arrow scenario against its fingerprint.

The fingerprints (``tests/data/golden.json``) were taken by
``tests/data/make_golden.py`` at the commit the file names, before the
package was reshaped; a refactor that changes one bit of one trace fails
here, and names the case.  Bit for bit holds in the environment the file
names (Python, numpy, numba, scipy); with other versions (CI's oldest
supported ones) the final values must agree to 1e-9, the overloads by name.
The Arrow scenarios fly with every damper out and the actuators ideal
(issue 8): the machine as it was.  The static reading is compared on the
nets the fingerprint lists: later sheets (the dampers, the display) add nets
of their own, and the nets that were there must read the same to the bit.
"""
import json
from pathlib import Path

import numpy as np
import pytest

from data.make_golden import compute, digest, environment

GOLDEN = json.loads((Path(__file__).parent / "data" / "golden.json").read_text())
#: bit for bit where the versions that decide the last bits are those of the fingerprint; elsewhere
#: (the oldest supported numpy, numba and scipy, say) the same run to round-off
EXACT = environment() == GOLDEN["environment"]


@pytest.fixture(scope="module")
def now():
    return compute()


@pytest.mark.parametrize("case", sorted(GOLDEN["cases"]))
def test_bit_identical_to_the_fingerprint(now, case):
    want, got = GOLDEN["cases"][case], now[case]
    if "volts" in got:                       # the static reading: on the fingerprint's nets
        assert set(want["nets"]) <= set(got["nets"])
        got = {"nets": want["nets"], "digest": digest([got["volts"][n] for n in want["nets"]])}
    assert got["nets"] == want["nets"]
    if "final" in want:
        assert got["rows"] == want["rows"]
        if EXACT:
            assert got["final"] == want["final"]
            assert got["overloads"] == want["overloads"]
        else:
            np.testing.assert_allclose(got["final"], want["final"], rtol=1e-9, atol=1e-9)
            assert [o[0] for o in got["overloads"]] == [o[0] for o in want["overloads"]]
    if EXACT:
        assert got["digest"] == want["digest"], f"{case}: traces differ from {GOLDEN['commit'][:7]}"
