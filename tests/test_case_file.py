"""docs/case-file.md covers every key the loader accepts; the tutorial case loads, checks and
runs; ``symmoor check`` warns on each implausible input (issue 16 items 4 and 1)."""

from __future__ import annotations

import math
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import symmoor.case as case_module
from symmoor.caseio import embedded_case_path
from symmoor.checkcase import EDGE_MARGIN, REST_LIMIT, case_warnings, rest_state
from symmoor.cli import main
from symmoor.display import UNIT_SYSTEMS
from symmoor.errors import CaseError
from symmoor.model import build_parts, rope_parameters, spar_model
from symmoor.settings import StormSettings
from symmoor.storm import StormModel, write_results

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "case-file.md"
TUTORIAL = ROOT / "docs" / "tutorial_case.toml"
PAPER = embedded_case_path()


def documented_keys() -> set[tuple[str, str]]:
    """``(section, key)`` of every row of the key tables of docs/case-file.md."""
    out, section = set(), None
    for line in DOC.read_text().splitlines():
        if line.startswith("## "):
            names = re.findall(r"`\[+([\w.]+)\]+`", line)
            section = names if names else ([""] if line == "## Top level" else None)
            continue
        m = re.match(r"^\| `([A-Za-z0-9_]+)(?:_<[^`]*>)?` \|", line)
        if section is not None and m:
            out |= {(s, m.group(1)) for s in section}
    return out


def _asked_keys(path, monkeypatch) -> set[tuple[str, str]]:
    seen = []
    orig = case_module.read_toml

    def capture(p):
        t = orig(p)
        seen.append(t)
        return t
    monkeypatch.setattr(case_module, "read_toml", capture)
    case_module.load_case(path)
    monkeypatch.setattr(case_module, "read_toml", orig)
    return set().union(*(t.asked() for t in seen))


VARIANT = '''
[[mooring.line]]
azimuth_deg = 300
anchor_height_m = 2
seabed_slope_deg = 1
fairlead_depth_m = 60
fairlead_radius_m = 20
pretension_kN = 1300
  [[mooring.line.segment]]
  name = "bottom"
  material = "chain"
  diameter_mm = 100
  length_m = 150
  w_Npm = 1800
  EA_N = 8.5e8
  mass_kgpm = 200
  MBL_kN = 9000
  [[mooring.line.point]]
  after_segment = 1
  weight_kN = 50
  name = "clump"
  [[mooring.line.segment]]
  name = "rope"
  material = "polyester"
  diameter_mm = 180
  length_m = 1500
  MBL_kN = 9000
  E0A_over_MBL = 28
  AEinf_over_MBL = 12
  tau_s = 100

[hull.linear_damping]
surge_x = 0

[rope]
wiechert_r = [1, 2]
wiechert_tau_s = [60, 300]
lumped = "material"
creep_arms = "sls"
'''


def _variant(tmp_path) -> Path:
    """The tutorial case with the keys it leaves out: a drift table, a line of its own
    segments, anchor height, seabed slope, a clump, segment overrides, [rope], damping."""
    text = TUTORIAL.read_text().replace("[environment]\n", "[environment]\ndrift_model = \"table\"\n"
                                        "drift_omega_radps = [0.3, 0.6, 1.0]\n"
                                        "drift_coefficient_Npm2 = [1000, 2000, 3000]\n"
                                        "wave_heading_deg = 180\nwind_heading = \"toward -x\"\n"
                                        "current_heading_deg = 180\nramp_time_s = 50\nseed = 2\n"
                                        "renormalise_Hs = true\n")
    text = text.replace("[[mooring.line]]\nazimuth_deg = 290\n", "[[mooring.line]]\nazimuth_deg = 290\n"
                        "name = \"six\"\n" + VARIANT.replace("surge_x = 0", "surge = 1000\nyaw = 5"))
    p = tmp_path / "variant.toml"
    p.write_text(text)
    return p


def test_every_key_the_loader_accepts_is_documented(tmp_path, monkeypatch):
    doc = documented_keys()
    assert ("mooring", "water_depth") in doc and ("", "title") in doc     # the parser itself
    cases = [p for p in sorted((ROOT / "symmoor" / "cases").glob("*.toml")) if "sweep" not in p.name]
    assert {p.name for p in cases} >= {"kim2010_spar.toml", "kim2010_cylinder.toml"}
    asked = set()
    for p in [*cases, TUTORIAL, _variant(tmp_path)]:
        asked |= _asked_keys(p, monkeypatch)
    assert ("environment", "drift_omega") in asked and ("mooring.line.point", "weight") in asked
    missing = sorted(f"{s}.{k}" if s else k for s, k in asked - doc)
    assert missing == [], f"keys the loader reads but docs/case-file.md does not document: {missing}"


def test_tutorial_case_loads_with_the_values_written():
    c = case_module.load_case(TUTORIAL)
    # pretension 15 % of the 9000 kN polyester MBL (the weakest segment; R4 100 mm chain is
    # 0.0274 d^2 (44 - 0.08 d) kN = 9864 kN by DNV-OS-E302)
    assert c.mooring.lines[0].MBL == pytest.approx(9000e3)
    assert c.mooring.lines[0].pretension == pytest.approx(0.15 * 9000e3)
    assert [round(math.degrees(ln.azimuth)) for ln in c.mooring.lines] == [40, 50, 160, 170, 280, 290]
    # the equivalent draft from the displacement: 1.9e9 N / (1025 * 9.80665 * pi * 20^2) m
    assert c.hull.T == pytest.approx(1.9e9 / (1025 * 9.80665 * math.pi * 400), rel=1e-9)
    assert "hull.heave_added_mass" in c.defaults and "mooring.water_depth" not in c.defaults


def test_tutorial_case_runs_and_its_report_has_no_paper_verdicts(tmp_path):
    c = case_module.load_case(TUTORIAL)
    s = StormSettings(models=("static", "sls"), seeds=(1,), duration=60.0, transient=20.0,
                      workers=1)
    sm = StormModel.build(c, s)
    runs = [sm.run(m, 1) for m in s.models]
    summary = write_results(tmp_path / "res", sm, runs, figures=False)
    text = (tmp_path / "res" / "report.md").read_text()
    assert "The paper's statements" not in text and "checklist" not in summary
    assert summary["settings"]["report_units"] == "si"          # the file's own units
    assert " kN |" in text and " kips" not in text and " ft " not in text
    assert len(summary["lines"]["sls"]) == 6 and "## Hull motions" in text


def _warnings(case, **rest):
    base = {"lines": [{"name": ln.name, "fraction_MBL": 0.3, "table_margin": 0.4, "tension": 0.0}
                      for ln in case.mooring.lines],
            "natural_periods": {"heave": 60.0, "roll": 60.0, "pitch": 60.0, "pitch_coupled": 30.0}}
    base.update(rest)
    return [str(w) for w in case_warnings(case, base)]


def test_check_warns_on_pretension_outside_5_to_40_percent(tmp_path):
    c = case_module.load_case(TUTORIAL)
    assert _warnings(c) == []
    for f, bad in ((0.45, True), (0.04, True), (0.39, False), (0.06, False)):
        lines = tuple(replace(ln, pretension=f * ln.MBL) for ln in c.mooring.lines)
        cc = replace(c, mooring=replace(c.mooring, lines=lines))
        w = _warnings(cc)
        assert (len(w) == 6 and all("pretension" in x for x in w)) if bad else w == [], (f, w)


def test_check_warns_on_a_line_above_60_percent_at_rest():
    c = case_module.load_case(TUTORIAL)
    lines = [{"name": ln.name, "fraction_MBL": 0.3, "table_margin": 0.4, "tension": 0.0}
             for ln in c.mooring.lines]
    lines[2]["fraction_MBL"] = REST_LIMIT + 0.01
    w = _warnings(c, lines=lines)
    assert len(w) == 1 and "mooring.line[2]" in w[0] and "61.0 % of MBL at rest" in w[0]
    lines[2]["fraction_MBL"] = REST_LIMIT - 0.01
    assert _warnings(c, lines=lines) == []


def test_check_warns_on_a_natural_period_in_the_wave_spectrum():
    c = case_module.load_case(TUTORIAL)
    Tp = c.environment.waves.Tp
    # at Tp the JONSWAP density is its peak; at 60 s it is exp(-1.25 (60/11)^4) ~ 1e-600 of it
    w = _warnings(c, natural_periods={"heave": Tp, "roll": 60.0, "pitch": 60.0})
    assert len(w) == 1 and "hull (heave)" in w[0] and "S = 100 %" in w[0]
    assert _warnings(c, natural_periods={"heave": 60.0, "roll": 60.0, "pitch": 60.0}) == []


def test_check_warns_on_a_fairlead_near_its_table_edge():
    c = case_module.load_case(TUTORIAL)
    lines = [{"name": ln.name, "fraction_MBL": 0.3, "table_margin": 0.4, "tension": 0.0}
             for ln in c.mooring.lines]
    lines[0]["table_margin"] = EDGE_MARGIN / 2
    w = _warnings(c, lines=lines)
    assert len(w) == 1 and "fairlead" in w[0] and "5.0 % of its table's size" in w[0]


def test_rest_state_of_the_tutorial_balances_the_mean_load():
    # at rest the lines' horizontal pull balances the mean wind + current + drift along x
    c = case_module.load_case(TUTORIAL)
    from symmoor.model import build_parts
    from symmoor.mooring import restoring_force

    parts = build_parts(c, 60.0, window=None)
    rest = rest_state(c, parts)
    load = parts.hull().mean_load().total
    f = restoring_force(parts.tables, rest["pose"], "static")
    assert load[0] < 0 and rest["pose"][0] < 0                       # pushed toward -x
    assert f[0] + load[0] == pytest.approx(0.0, abs=1e-6 * abs(load[0]))
    assert all(0 < r["fraction_MBL"] < REST_LIMIT for r in rest["lines"])
    assert case_warnings(c, rest) == []


def test_check_command_prints_si_and_user_units_and_warnings(tmp_path, capsys):
    p = tmp_path / "pre.toml"
    p.write_text(TUTORIAL.read_text().replace("pretension_fraction = 0.15", "pretension_fraction = 0.45"))
    assert main(["check", str(p), "--units", "imperial"]) == 0
    out = capsys.readouterr().out
    assert "mooring.water_depth_m" in out and "1000 m  ->  1000 m" in out
    assert "kips" in out and "45.0 % MBL" in out
    assert out.count("warning: mooring.line[") >= 6 and "pretension" in out
    assert main(["check", str(tmp_path / "missing.toml")]) == 1
    np.testing.assert_equal(UNIT_SYSTEMS["si"].label("force"), "kN")


def test_a_case_without_wiechert_arms_runs_one_arm_and_refuses_the_wiechert_model():
    # the tutorial case gives no [rope] wiechert_tau_s: the code holds no arm times of its own
    c = case_module.load_case(TUTORIAL)
    assert c.wiechert == ()
    parts = build_parts(c, 60.0, window=None)
    p = rope_parameters(c, parts, "sls")
    tau = c.mooring.lines[0].tau
    assert p["line1.tau"].tolist() == [tau] and p["line1.c2"].size == 1      # the SLS arm alone
    dae = spar_model(c, "general", parts=parts)
    assert dae.index("x", "line1.T_relax").stop - dae.index("x", "line1.T_relax").start == 1
    for call in (lambda: spar_model(c, "wiechert", parts=parts),
                 lambda: rope_parameters(c, parts, "wiechert")):
        with pytest.raises(CaseError, match=r"^rope\.wiechert_tau_s is missing: the wiechert line model"):
            call()
