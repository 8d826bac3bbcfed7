"""Sweeps (symmoor.sweep) and design checks (symmoor.designcheck).

Runs are short (20 s of storm, interpreted model) so that the whole file stays near a minute;
one Dask LocalCluster of 2 workers is started.
"""

from __future__ import annotations

import csv
import json
import math
import os
from concurrent.futures import Executor, Future
from dataclasses import replace

import numpy as np
import pytest

from symmoor.case import load_case
from symmoor.cli import main
from symmoor.designcheck import (allowable_mpm, design_checks, gumbel_mpm, line_check,
                                 standard_factors)
from symmoor.errors import CaseError
from symmoor.sweep import (EXAMPLE_SWEEP, SeaState, load_sweep, make_jobs, run_job,
                           run_sweep)

SHORT = {"duration": 20.0, "transient": 5.0, "jit": False}


class Inline(Executor):
    """A concurrent.futures.Executor that runs each job at submit (counts them)."""

    def __init__(self):
        self.calls = []

    def submit(self, fn, *args, **kwargs):
        self.calls.append(args)
        f = Future()
        f.set_result(fn(*args, **kwargs))
        return f


def _rows(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _strip_wall(rows):
    return sorted(({k: v for k, v in r.items() if k != "wall_s"} for r in rows), key=lambda r: r["id"])


# ----------------------------------------------------------------------------------------------
# metocean parameters
# ----------------------------------------------------------------------------------------------
def test_heading_parameter_mirror_symmetry():
    """The mooring and hull are symmetric about the x axis (lines 1-3 at 55-65 deg, 4-6 at
    175-185 deg, 7-9 at 295-305 deg): a heading of 180 + a is the mirror image of 180 - a, so
    line 1 at one heading carries line 9's tension at the other (2 <-> 8, 3 <-> 7, 4 <-> 6),
    surge is equal and sway opposite. Both runs use the same compiled 180-deg model."""
    ex = Inline()
    a, b = run_sweep(make_jobs(None, seeds=[2], headings=[165, 195], **SHORT), ex)
    assert a["status"] == b["status"] == "ok"
    ta, tb = np.array(a["max_tension"]), np.array(b["max_tension"])
    np.testing.assert_allclose(ta, tb[::-1], rtol=1e-6)
    assert abs(ta[0] - ta[8]) > 1e3                     # the headings do differ
    assert a["mean_surge"] == pytest.approx(b["mean_surge"], rel=1e-6)
    assert a["mean_sway"] == pytest.approx(-b["mean_sway"], rel=1e-6, abs=1e-6)
    assert abs(a["mean_sway"]) > 0.1


def test_heading_parameter_turns_every_load_to_that_direction():
    """At heading h the wave, drift, wind and drag forces on the hull point along
    (cos h, sin h): F_y / F_x = tan h (wind and drag at t = 0, where the hull is at rest and
    the relative velocity is the environment's own)."""
    from symmoor.simulate import simulate
    from symmoor.sweep import _model_for, job_arguments

    for h in (200.0, 100.0):
        job = make_jobs(None, seeds=[1], headings=[h], **SHORT)[0]
        sm = _model_for(job)
        over, windows = job_arguments(sm, job)
        args = sm.simulation_arguments("sls", 1, over, windows)
        args["t"] = args["t"][:5]
        r = simulate(sm.dae, **args)
        c, s = math.cos(math.radians(h)), math.sin(math.radians(h))
        for load, rows in (("wave", slice(None)), ("drift", slice(None)), ("wind", 0), ("drag", 0)):
            fx, fy = r[f"hull.{load}_force_x"][rows], r[f"hull.{load}_force_y"][rows]
            np.testing.assert_allclose(fx * s - fy * c, 0.0, atol=1e-9 * np.max(np.abs(fx) + np.abs(fy)))
            assert np.all(fx * c + fy * s > 0) or load == "wave", load     # along, not against


def test_heading_parameter_equals_a_model_built_at_that_heading():
    """A run at heading 200 deg through the parameters of the 180-deg model equals a run of a
    model whose case file says heading 200 deg (built afresh), and sea-state parameters
    (Hs, Tp, wind, current) equal a case built with those values."""
    from symmoor.storm import StormModel, StormSettings

    h = math.radians(200.0)
    ss = SeaState("mild", Hs=6.0, Tp=11.0, gamma=2.0, wind_speed=25.0, current_scale=0.5)
    job = make_jobs(None, seeds=[3], headings=[200], sea_states=[ss], models=["dual"], **SHORT)[0]
    rec = run_sweep([job], Inline())[0]
    assert rec["status"] == "ok", rec["error"]
    case = load_case()
    env = case.environment
    env = replace(env, waves=replace(env.waves, heading=h, Hs=6.0, Tp=11.0, gamma=2.0),
                  wind=replace(env.wind, heading=h, U0=25.0),
                  current=replace(env.current, heading=h,
                                  speed=tuple(0.5 * v for v in env.current.speed)))
    sm = StormModel.build(replace(case, environment=env),
                          StormSettings(models=("dual",), seeds=(3,), duration=20.0,
                                        transient=5.0, jit=False))
    r = sm.run("dual", 3)
    keep = r.t >= 5.0
    ref = [float(r.series[f"tension_{i}"][keep].max()) for i in range(1, 10)]
    np.testing.assert_allclose(rec["max_tension"], ref, rtol=1e-8)
    off = np.hypot(r.series["surge"][keep], r.series["sway"][keep]).max()
    assert rec["max_offset"] == pytest.approx(off, rel=1e-8)


# ----------------------------------------------------------------------------------------------
# executors, failures, resume
# ----------------------------------------------------------------------------------------------
SMALL = """
case = "kim2010_spar"
duration_s = 20
transient_s = 5
jit = false
[axes]
seeds = [1, 2, 3]
heading_deg = [180, 195]
models = ["sls"]
breaks = ["none", "9@0"]
"""


def test_cli_pool_and_dask_local_cluster_give_identical_rows(tmp_path, capsys):
    sweep = tmp_path / "small.toml"
    sweep.write_text(SMALL)
    out = tmp_path / "pool"
    assert main(["sweep", str(sweep), "--out", str(out), "--workers", "2"]) == 0
    for name in ("runs.csv", "design.json", "report.md", "mpm_vs_limit.png", "gumbel_governing.png",
                 "watch_circle.png", "tension_vs_heading.png"):
        assert (out / name).is_file(), name
    rows = _rows(out / "runs.csv")
    assert len(rows) == 12 and all(r["status"] == "ok" for r in rows)
    assert len(list((out / "runs").glob("*.json"))) == 12
    design = json.loads((out / "design.json").read_text())
    assert len(design["groups"]) == 4
    assert {g["condition"] for g in design["groups"]} == {"intact", "damaged"}
    # the broken line is not checked; its tension is zero
    dam = next(g for g in design["groups"] if g["breaks"] == "9@0")
    assert dam["lines"][8] == {"line": 9, "broken": True}
    assert all(float(r["max_tension_9_N"]) == 0.0 for r in rows if r["breaks"] == "9@0")
    # again without --resume: refused, nothing changed
    before = (out / "runs.csv").read_text()
    assert main(["sweep", str(sweep), "--out", str(out)]) == 1
    assert "--resume" in capsys.readouterr().err
    assert (out / "runs.csv").read_text() == before

    from symmoor.sweep import LOCAL_CLUSTER_CONFIG, dask_executor

    jobs = load_sweep(sweep).jobs
    ex, close = dask_executor("local", 2)
    try:
        run_sweep(jobs, ex, out=tmp_path / "dask")
        # the LocalCluster's settings reach the worker processes (set in the parent, a worker
        # would otherwise run Dask's defaults: profiler, 20 ms tick, work stealing)
        seen = ex.submit(_worker_config, sorted(LOCAL_CLUSTER_CONFIG)).result()
    finally:
        close()
    assert _strip_wall(_rows(tmp_path / "dask" / "runs.csv")) == _strip_wall(rows)
    assert seen["pid"] != os.getpid()
    assert {k: seen[k] for k in LOCAL_CLUSTER_CONFIG} == LOCAL_CLUSTER_CONFIG


def _worker_config(keys):
    import dask
    return {"pid": os.getpid(), **{k: dask.config.get(k) for k in keys}}


def test_failed_job_is_recorded_and_the_sweep_goes_on(tmp_path):
    jobs = make_jobs(None, seeds=[1, 2], **SHORT)
    bad = replace(jobs[0], id="bad", breaks=("12@0",))      # a line the case does not have
    recs = run_sweep([jobs[0], bad, jobs[1]], Inline(), out=tmp_path)
    assert [r["status"] for r in recs] == ["ok", "failed", "ok"]
    assert "line 12 does not exist" in recs[1]["error"]
    rows = {r["id"]: r for r in _rows(tmp_path / "runs.csv")}
    assert rows["bad"]["status"] == "failed" and "line 12" in rows["bad"]["error"]
    assert rows["bad"]["max_tension_1_N"] == ""
    assert not (tmp_path / "runs" / "bad.json").exists()
    assert (tmp_path / "runs" / f"{jobs[1].id}.json").is_file()


def test_resume_after_an_interrupted_sweep(tmp_path):
    jobs = make_jobs(None, seeds=[1, 2, 3, 4], **SHORT)
    seen = []

    def stop_after_two(done, failed, total, elapsed, left):
        seen.append(done)
        if done == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(jobs, Inline(), out=tmp_path, progress=stop_after_two)
    rows = _rows(tmp_path / "runs.csv")
    done = [r["id"] for r in rows]
    assert len(done) == 2 and set(done) < {j.id for j in jobs}
    assert sorted(p.stem for p in (tmp_path / "runs").glob("*.json")) == sorted(done)
    rest = [j.id for j in jobs if j.id not in done]
    # a crash in the middle of writing a row leaves half a line: resume drops it
    with open(tmp_path / "runs.csv", "a") as fh:
        fh.write(f"{rest[0]},3,180.0,sls")
    ex = Inline()
    left = []
    recs = run_sweep(jobs, ex, out=tmp_path, resume=True, progress=lambda *a: left.append(a))
    assert sorted(c[0].id for c in ex.calls) == sorted(rest)
    assert [r["status"] for r in recs] == ["ok"] * 4
    assert [a[0] for a in left] == [3, 4] and left[-1][4] == 0.0
    rows = _rows(tmp_path / "runs.csv")
    assert sorted(r["id"] for r in rows) == sorted(j.id for j in jobs)
    assert all(r["status"] == "ok" and r["max_tension_1_N"] for r in rows)
    k = next(i for i, j in enumerate(jobs) if j.id == done[0])
    assert recs[k]["max_tension"] == json.loads((tmp_path / "runs" / f"{done[0]}.json")
                                               .read_text())["max_tension"]
    # everything done: a second resume runs nothing
    ex2 = Inline()
    run_sweep(jobs, ex2, out=tmp_path, resume=True)
    assert ex2.calls == []


# ----------------------------------------------------------------------------------------------
# design checks
# ----------------------------------------------------------------------------------------------
def _gumbel_mle(x):
    """Closed-form conditions of the Gumbel maximum-likelihood fit (e.g. NIST/SEMATECH e-Handbook
    1.3.6.6.16): beta = mean(x) - sum x e^(-x/beta) / sum e^(-x/beta) solved by brentq, then
    mu = -beta ln(mean e^(-x/beta)); shifted by the sample minimum for conditioning."""
    from scipy.optimize import brentq

    c = x.min()
    y = x - c

    def g(b):
        w = np.exp(-y / b)
        return b - y.mean() + (y * w).sum() / w.sum()

    b = brentq(g, 1e-3 * y.std(), 10 * y.std(), xtol=1e-14 * y.std())
    mu = -b * np.log(np.mean(np.exp(-y / b))) + c
    return mu, b


def test_gumbel_mpm_against_closed_form_mle():
    x = np.array([5.71, 6.02, 5.88, 6.44, 5.95, 6.20, 5.79, 6.61]) * 1e6
    fit = gumbel_mpm(x)
    mu, b = _gumbel_mle(x)
    assert fit["method"] == "gumbel"
    assert fit["mpm"] == pytest.approx(mu, rel=1e-6)
    assert fit["scale"] == pytest.approx(b, rel=1e-4)
    assert fit["sample_maxima"] == sorted(x.tolist()) and fit["n"] == 8
    assert 0.9 < fit["ppcc"] <= 1.0 and 0 < fit["ks_pvalue"] <= 1
    # a large sample of a known Gumbel law: the MPM is its location (std of the MLE of mu
    # ~ 1.05 beta / sqrt(n) = 0.12 here)
    rng = np.random.default_rng(7)
    big = gumbel_mpm(100.0 - 5.0 * np.log(-np.log(rng.random(2000))))
    assert big["mpm"] == pytest.approx(100.0, abs=0.5)
    assert big["scale"] == pytest.approx(5.0, rel=0.05)
    small = gumbel_mpm([3.0, 4.0])
    assert small["method"] == "largest sample" and small["mpm"] == 4.0


def test_safety_factors_against_hand_numbers():
    api = standard_factors("API RP 2SK")
    assert (api["intact"], api["damaged"], api["transient"]) == (1.67, 1.25, 1.05)
    # MBL 16,000 kN: MPM 8,000 -> SF 2.0 >= 1.67, utilisation 1.67/2 = 0.835
    c = line_check(8.0e6, 5.0e6, 16.0e6, "intact", api)
    assert c["safety_factor"] == pytest.approx(2.0) and c["utilisation"] == pytest.approx(0.835)
    assert c["passed"] and c["allowable_mpm_N"] == pytest.approx(16.0e6 / 1.67)
    # MPM 13,000 damaged -> SF 1.2308 < 1.25 fails, utilisation 1.25 * 13/16 = 1.015625
    c = line_check(13.0e6, 5.0e6, 16.0e6, "damaged", api)
    assert not c["passed"] and c["utilisation"] == pytest.approx(1.015625)
    # MPM 15,000 transient -> SF 1.0667 >= 1.05, utilisation 1.05 * 15/16 = 0.984375
    c = line_check(15.0e6, 5.0e6, 16.0e6, "transient", api)
    assert c["passed"] and c["utilisation"] == pytest.approx(0.984375)
    # DNV-OS-E301 CC1 ULS: 1.1 * 5000 + 1.5 * (9000 - 5000) = 11,500 kN vs 0.95 * 16,000 = 15,200
    dnv = standard_factors("DNV-OS-E301")
    c = line_check(9.0e6, 5.0e6, 16.0e6, "intact", dnv)
    assert c["utilisation"] == pytest.approx(11500 / 15200) and c["passed"]
    # allowable MPM: 5000 + (15,200 - 1.1 * 5000) / 1.5 = 11,466.7 kN
    assert allowable_mpm(5.0e6, 16.0e6, "intact", dnv) == pytest.approx(11466.666667e3)
    # CC2 ALS: 1.0 * 5000 + 1.25 * 8000 = 15,000 <= 15,200
    c = line_check(13.0e6, 5.0e6, 16.0e6, "damaged", standard_factors("DNV-OS-E301", None, 2))
    assert c["utilisation"] == pytest.approx(15000 / 15200) and c["passed"]
    over = standard_factors("API RP 2SK", {"intact": 2.0})
    assert over["intact"] == 2.0 and over["damaged"] == 1.25
    with pytest.raises(CaseError, match="design.standard"):
        standard_factors("ISO 19901-7")
    with pytest.raises(CaseError, match="design.factors.intct"):
        standard_factors("API RP 2SK", {"intct": 2.0})


def _row(rid, seed, heading, brk, t, off):
    cond = "intact" if brk == "none" else "damaged"
    r = {"id": rid, "seed": str(seed), "heading_deg": str(heading), "model": "sls", "breaks": brk,
         "sea_state": "case", "condition": cond, "status": "ok", "error": "",
         "max_offset_m": str(off), "max_pitch_deg": "1.0"}
    for i, v in enumerate(t, 1):
        r[f"max_tension_{i}_N"] = str(v)
        r[f"mean_tension_{i}_N"] = str(0.5 * v)
    return r


def test_design_checks_groups_governing_line_and_offset():
    maxima = [7.0e6, 7.5e6, 8.0e6]
    rows = [_row(f"a{s}", s, 180.0, "none", [m, 0.5 * m], 40.0 + s) for s, m in enumerate(maxima)]
    rows += [_row(f"b{s}", s, 180.0, "2@0", [1.5 * m, 0.0], 60.0) for s, m in enumerate(maxima)]
    res = design_checks(rows, [16.0e6, 16.0e6], 2000.0, standard_factors(), offset_limit_percent=2.5)
    assert len(res["groups"]) == 2
    mpm = gumbel_mpm(maxima)["mpm"]
    g0 = res["groups"][0]
    assert g0["lines"][0]["mpm_N"] == pytest.approx(mpm)
    assert g0["lines"][0]["safety_factor"] == pytest.approx(16.0e6 / mpm)
    # governing: line 1 damaged, utilisation 1.25 * MPM(1.5 maxima) / MBL (> intact 1.67 MPM / MBL)
    gv = res["governing"]
    assert (gv["line"], gv["condition"]) == (1, "damaged")
    assert gv["utilisation"] == pytest.approx(1.25 * gumbel_mpm([1.5 * m for m in maxima])["mpm"] / 16e6)
    assert res["groups"][1]["lines"][1] == {"line": 2, "broken": True}
    # offsets: 42 m = 2.1 % passes 2.5 %, 60 m = 3 % fails -> overall FAIL
    assert g0["offset"]["max_percent_of_depth"] == pytest.approx(2.1)
    assert g0["offset"]["passed"] and not res["groups"][1]["offset"]["passed"]
    assert not res["passed"]
    assert res["governing_offset"]["max_m"] == 60.0


# ----------------------------------------------------------------------------------------------
# sweep files
# ----------------------------------------------------------------------------------------------
def test_example_sweep_is_64_three_hour_runs():
    sw = load_sweep(EXAMPLE_SWEEP)
    assert len(sw.jobs) == 64 and {j.duration for j in sw.jobs} == {10800.0}
    assert {j.heading_deg for j in sw.jobs} == {180.0, 195.0, 210.0, 225.0}
    assert {j.condition for j in sw.jobs} == {"intact", "damaged"}
    assert {j.seed for j in sw.jobs} == set(range(1, 9))
    assert sw.design["factors"]["intact"] == 1.67


@pytest.mark.parametrize("body, message", [
    ("[axes]\nseeds = [1]\nheadings = [180]\n", "unknown sweep axis headings"),
    ("[axes]\nseeds = []\n", "sweep axis axes.seeds is empty"),
    ("[axes]\nbreaks = [\"12@0\"]\n", "line 12 does not exist"),
    ("[axes]\nheading_deg = [180, \"south\"]\n", "axes.heading_deg[1] must be a number, got 'south'"),
    ("[axes]\nmodels = [\"elastic\"]\n", "'elastic' is not a rope model"),
    ("[axes]\nsea_states = [\"storm\"]\n", "'storm' is not a sea state"),
    ("duration_s = 20\nbreaks = [\"9@0\"]\n", "unknown field(s) in the sweep file: breaks"),
    ("[axes]\nbreaks = [\"9@30\"]\n", "break time 30 s lies outside the run"),
    ("[design]\nstandard = \"ABS\"\n", "design.standard = 'ABS'"),
])
def test_bad_sweep_files_get_one_clear_error(tmp_path, capsys, body, message):
    f = tmp_path / "bad.toml"
    head = "case = \"kim2010_spar\"\n" + ("" if "duration_s" in body else "duration_s = 20\n")
    f.write_text(head + body)
    with pytest.raises(CaseError) as err:
        load_sweep(f)
    assert message in str(err.value)
    assert main(["sweep", str(f), "--out", str(tmp_path / "o")]) == 1
    e = capsys.readouterr().err
    assert message in e and "Traceback" not in e and len(e.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_run_job_is_plain_data_in_and_out():
    import pickle

    job = make_jobs(None, seeds=[1], **SHORT)[0]
    assert pickle.loads(pickle.dumps(job)) == job
    rec = run_job(replace(job, model="elastic"))
    assert rec["status"] == "failed" and "elastic" in rec["error"]
    json.dumps(rec)


def test_sweep_file_sea_states_listed_runs_and_dnv_factors(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text("""
case = "kim2010_spar"
duration_s = 20
[sea_states.ten_year]
Hs_ft = 25.0
Tp_s = 13.0
wind_speed_knot = 50.0
current_scale = 0.6
[axes]
seeds = [1, 2]
heading_deg = [180]
[[runs]]
sea_states = ["ten_year"]
heading_deg = [200]
breaks = ["4@0+9@0"]
[[runs]]
models = ["dual"]
[design]
standard = "DNV-OS-E301"
consequence_class = 2
[design.factors]
intact = {mean = 1.5, dynamic = 2.2}
""")
    sw = load_sweep(f)
    # listed table: each [[runs]] row times the seeds axis; 2 + 2 jobs
    assert len(sw.jobs) == 4
    a = [j for j in sw.jobs if j.sea_state.name == "ten_year"]
    assert len(a) == 2 and all(j.heading_deg == 200.0 and j.breaks == ("4@0", "9@0") for j in a)
    ss = a[0].sea_state
    # unit suffixes: 25 ft, 50 knots (1852/3600 m/s per knot)
    assert ss.Hs == pytest.approx(25 * 0.3048) and ss.wind_speed == pytest.approx(50 * 1852 / 3600)
    assert ss.current_scale == 0.6 and ss.Tp == 13.0 and ss.gamma is None
    assert a[0].condition == "damaged"
    b = [j for j in sw.jobs if j.model == "dual"]
    assert len(b) == 2 and all(j.heading_deg == 180.0 and j.sea_state.name == "case" for j in b)
    f_ = sw.design["factors"]
    assert f_["standard"] == "DNV-OS-E301 CC2" and f_["intact"] == {"mean": 1.5, "dynamic": 2.2}
    assert f_["damaged"] == {"mean": 1.0, "dynamic": 1.25}


def test_runs_csv_rows_follow_the_submission_order_on_an_inline_executor(tmp_path):
    # jobs that fail at once (a line the case does not have), distinct seeds: each its own
    # table group, so the submission order is the jobs' order; the rows must keep it (they
    # were once written in the order of a set of futures, which varies between processes)
    jobs = [replace(j, id=f"bad{j.seed}", breaks=("12@0",))
            for j in make_jobs(None, seeds=range(1, 13), **SHORT)]
    recs = run_sweep(jobs, Inline(), out=tmp_path)
    assert [r["id"] for r in recs] == [j.id for j in jobs]
    assert [r["id"] for r in _rows(tmp_path / "runs.csv")] == [j.id for j in jobs]
