"""Every study script runs through its public ``main`` (the quick variant in the fast suite).

The storm application study integrates the spar for several models and breaks; its quick
form takes a few minutes, so it carries the ``studies`` marker:
``python -m pytest -m studies`` runs it (and the full 3-hour study with ``SYMMOOR_FULL=1``).
"""

import json
import math
import os
import runpy
from pathlib import Path

import numpy as np
import pytest

from symmoor.catenary import solve_line
from symmoor.kinematics import fairlead_position
from symmoor.mooring import paper_mooring

STUDIES = Path(__file__).resolve().parents[1] / "studies"


def test_mooring_study_runs():
    out = runpy.run_path(str(STUDIES / "mooring_lines.py"))["main"](quick=True)
    assert all(Path(f).stat().st_size > 0 for f in out["files"])
    # pretension is the case's 20 % of MBL on every line (kim2010_spar.toml pretension_fraction)
    assert all(abs(r["fraction_MBL"] - 0.20) < 1e-6 for r in out["pretensions"])
    # three groups 120 deg apart: no net force at zero offset (sum of cos(azimuth) = 0)
    for m in ("static", "storm"):
        assert abs(out["curves"][m][-1]) < 1e-6 * out["pretensions"][0]["tension"]
    # restoring: the force on the hull at negative surge points to +x and grows with offset
    assert out["curves"]["static"][0] > out["curves"]["static"][5] > 0
    # both curves against an independent sum over the lines' catenaries (solve_line at each
    # fairlead span, no tables): static sum_i H_i e_ix; storm with each line's tension scaled
    # to T_pre + r0 (T_i - T_pre) along the same direction (the lumped law, docs/mooring.md)
    mooring = paper_mooring()
    ref = {"static": [], "storm": []}
    for x in out["surge"]:
        fs = ft = 0.0
        for ln in mooring.lines:
            pose = np.array([x, 0, 0, 0, 0, 0])
            r, h = mooring.span(ln, pose)
            sol = solve_line(ln.segments, r, h, mooring.cb)
            H, V = float(np.squeeze(sol.H_fairlead)), float(np.squeeze(sol.V_fairlead))
            T = math.hypot(H, V)
            f = fairlead_position(pose, ln.fairlead_body)
            ex = (ln.anchor[0] - f[0]) / math.hypot(ln.anchor[0] - f[0], ln.anchor[1] - f[1])
            fs += H * ex
            ft += H * ex * (ln.pretension + ln.r0 * (T - ln.pretension)) / T
        ref["static"].append(fs)
        ref["storm"].append(ft)
    scale = np.abs(ref["storm"]).max()
    for m in ("static", "storm"):
        assert np.allclose(out["curves"][m], ref[m], rtol=0.0, atol=2e-3 * scale), m
    # global slope ratio storm/static near zero offset: above 1, below r0 = 30/13, since the
    # law scales the lines' tension changes by r0 but not their change of direction
    r0 = mooring.lines[0].r0
    ratio = (out["curves"]["storm"][-2] - out["curves"]["storm"][-1]) / \
        (out["curves"]["static"][-2] - out["curves"]["static"][-1])
    assert 1.5 < ratio < r0


@pytest.mark.studies
def test_storm_application_study(tmp_path):
    full = os.environ.get("SYMMOOR_FULL") == "1"
    summary = runpy.run_path(str(STUDIES / "storm_application.py"))["main"](
        quick=not full, outdir=tmp_path / "storm")
    files = {p.name for p in (tmp_path / "storm").iterdir()}
    assert {"summary.json", "report.md", "fig13_surge.png", "fig17_force_vs_surge.png",
            "fig20a_broken_tension1.png", "fig21_broken_surge.png"} <= files
    assert set(summary["models"]) == {"static", "storm", "dual", "sls", "wiechert", "creep"}
    data = json.loads((tmp_path / "storm" / "summary.json").read_text())
    verdicts = {r["claim"]: r["verdict"] for r in data["checklist"]}
    # every row has a verdict: "holds", "does not hold[: why]", or "information" (the sls vs
    # creep comparison, a statement the paper does not make)
    assert all(v in ("holds", "information") or v.startswith("does not hold") for v in verdicts.values()), verdicts
    # the line-break statements the quick study is built to check (600 s, breaks at 0 and
    # 300 s) hold; the 3-hour statistics of the others need the full run (SYMMOOR_FULL=1)
    expected = {
        "largest line-1 tension for the mid-storm break at 2350 s, about 5 % above line 9 removed "
        "from t = 0": "holds",
        "maximum surge smaller with the transient modelled (break 2350 s) than with the line "
        "missing from the start": "holds",
    }
    assert {k: verdicts.get(k) for k in expected} == expected
    # a broken windward line raises line 1's peak tension above the intact run's
    intact_peak = data["models"]["sls"]["tension_1"]["max"]
    assert max(v["tension_1_max"] for v in data["broken_line9_sls"].values()) > intact_peak
