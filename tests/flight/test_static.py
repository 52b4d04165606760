"""The static check: the patch in IC mode against the reference, and a mis-patched card caught."""
import shutil

import numpy as np

from arrow_analog.flight.arrow import PATCH, load_arrow
from arrow_analog.flight.reference import Controls
from arrow_analog.flight.static import check_report, static_check


def test_static_check_at_trim_and_off_trim(ref, arrow, trim_09):
    tr = trim_09
    for x, u in [(tr.state, tr.controls),
                 (tr.state + np.array([40.0, 1.5, 2.0, 10.0, 2.0, 3.0, 20.0, -3.0, 5.0, 2000.0]),
                  Controls(tr.de - 2.0, 1.4, da=2.0, dr=-1.5))]:
        readings = static_check(arrow, x, u, ref)
        assert len(readings) > 80
        worst = max(abs(r.error) for r in readings)
        assert worst < 0.01, [(r.net, r.error) for r in readings[:3]]


def test_static_check_names_a_mispatched_sheet(ref, trim_09, tmp_path):
    bad = tmp_path / "arrow"
    shutil.copytree(PATCH, bad)
    sheet = bad / "3.04-pitch.yaml"
    text = sheet.read_text()
    assert "c15: {R: 0.4}" in text
    sheet.write_text(text.replace("c15: {R: 0.4}", "c15: {R: 0.5}"))      # card 15 on the wrong resistor
    x = trim_09.state + np.array([0, 2.0, 0, 0, 0, 0, 0, 0, 0, 0])                       # off trim: CL(alpha) matters
    readings = static_check(load_arrow(bad), x, trim_09.controls, ref)
    flagged = {r.net for r in readings if abs(r.error) > 0.1}
    assert "505CM" in flagged and "-0.2qdot" in flagged
    assert not flagged & {"-20CL", "20CLa", "-200CD", "2Vdot"}            # the lift and drag sheets are fine
    report = check_report(readings, 0.1).splitlines()
    assert report[0] == (f"static check: {len(readings)} nets read against the reference; "
                         f"{len(flagged)} differ by more than 0.1 V")
    assert {line.split()[0] for line in report[1:]} == flagged
