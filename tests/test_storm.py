"""The spar in a storm: equilibrium, steady-load means, line breaks, seeds, bad input, results.

Short runs of the embedded paper case (OMAE2010-20040), interpreted, so the suite stays fast.
"""

from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest

from symmoor.case import embedded_case_path, load_case
from symmoor.environment import mean_drift_force
from symmoor.errors import CaseError
from symmoor.hull import HullModel
from symmoor.linear import equilibrium
from symmoor.linestats import force_surge
from symmoor.model import build_parts, rope_parameters, spar_model
from symmoor.mooring import stiffness_matrix
from symmoor.results import atomic_folder
from symmoor.simulate import Switch, simulate
from symmoor.spar_linear import storm_periods
from symmoor.storm import StormModel, StormSettings, check_settings, parse_break, write_results

from oracles import fsolve_mean_offset


@pytest.fixture(scope="module")
def parts(case):
    """Tables and a whole-run (unwindowed) forcing of 400 s."""
    return build_parts(case, 400.0, window=None)


def calm(parts, drift: bool = True):
    """Forcing tables of a calm sea and steady wind: every channel 0 except a constant drift
    channel ``drift_p = sqrt(mean drift)``, so that the drift force equals its mean."""
    fo = parts.forcing
    vals = {k: np.zeros_like(v) for k, v in fo.values().items()}
    if drift:
        F = mean_drift_force(fo.env, fo.geometry.drift_radius, fo.geometry.rho)
        vals[f"{fo.name}.drift_p"][0::2] = np.sqrt(F)
    return vals


def test_intact_equilibrium_matches_static_solve_of_tables(case, parts):
    # The DAE's equilibrium (CasADi rootfinder on the graph) against an independent numeric
    # solve of the static tables (scipy fsolve on the catenary restoring force, tests/oracles.py).
    dae = spar_model(case, "static", parts=parts)
    op = equilibrium(dae, p=calm(parts))
    hull = HullModel(case.hull, parts.forcing, dofs=case.dofs,
                     mooring_vertical_pretension=parts.vertical_pretension())
    q = fsolve_mean_offset(parts, hull)
    for i, d in enumerate(("surge", "sway", "heave", "roll", "pitch", "yaw")):
        # 0.1 mm: the graph regularises |u| in the drag
        assert float(np.squeeze(op[f"hull.{d}"])) == pytest.approx(q[i], abs=1e-4 if i < 3 else 1e-6), d
    assert q[0] < -40.0          # the mean load pushes the spar toward -x by tens of metres


def test_sls_mean_equals_static_in_calm_sea_with_steady_load(case, parts):
    # Steady load: after the creep, the SLS model's position equals the static model's
    # (theory §4.3: T = T_qs at steady state). tau shortened to 5 s (a parameter) so the
    # creep ends within the run; both start at rest at zero offset.
    g = spar_model(case, "general", parts=parts)
    t = np.arange(0.0, 400.0 + 1e-9, 1.0)
    ends = {}
    for m in ("static", "sls"):
        p = {**calm(parts), **rope_parameters(case, parts, m)}
        if m == "sls":
            for i in range(1, 10):
                p[f"line{i}.tau"] = np.r_[5.0, p[f"line{i}.tau"][1:]]
        op = equilibrium(g, p=p, x_guess={"hull.surge": -60.0})
        r = simulate(g, t, p=p, x0=op.x, rtol=1e-9, atol=1e-9)
        ends[m] = (r["hull.surge"], op)
    # both equilibria agree to solver tolerance, and the SLS run stays at it
    assert float(np.squeeze(ends["sls"][1]["hull.surge"])) == pytest.approx(
        float(np.squeeze(ends["static"][1]["hull.surge"])), abs=1e-7)
    assert np.max(np.abs(ends["sls"][0] - ends["static"][0])) < 1e-5


def test_sls_creeps_to_static_mean_from_zero_offset(case, parts):
    # From rest at zero offset with relaxed ropes the SLS model is stiffer at first, then creeps:
    # its late surge approaches the static model's equilibrium (tau = 5 s here).
    g = spar_model(case, "general", parts=parts)
    p = {**calm(parts), **rope_parameters(case, parts, "sls")}
    for i in range(1, 10):
        p[f"line{i}.tau"] = np.r_[5.0, p[f"line{i}.tau"][1:]]
    q_static = equilibrium(g, p={**calm(parts), **rope_parameters(case, parts, "static")},
                           x_guess={"hull.surge": -60.0})["hull.surge"]
    r = simulate(g, np.arange(0.0, 400.0 + 1e-9, 2.0), p=p, rtol=1e-7, atol=1e-7)
    q_static = float(np.squeeze(q_static))
    late = r["hull.surge"][r.t > 300]
    assert abs(late.mean() - q_static) < 0.05 * abs(q_static)


def test_line_break_keeps_other_lines_memory(case, parts):
    g = spar_model(case, "general", parts=parts)
    p = rope_parameters(case, parts, "sls")
    t = np.arange(0.0, 200.0 + 1e-9, 0.5)
    intact = simulate(g, t, p=p, rtol=1e-8, atol=1e-8)
    broken = simulate(g, t, p=p, rtol=1e-8, atol=1e-8,
                      switches=[Switch(100.0, {"line9.intact": 0.0})])
    before = t <= 100.0
    # the same up to the break, states included, to the integration tolerance
    np.testing.assert_allclose(broken.x[before], intact.x[before], rtol=1e-6, atol=1e-6)
    k = int(np.searchsorted(t, 100.0))
    for i in range(1, 9):
        name = f"line{i}.T_relax"
        sl = g.index("x", name)
        # the state entering the post-break integration equals the state at the break
        assert broken.x[k, sl] == pytest.approx(intact.x[k, sl], rel=1e-6)
        assert broken[name].ndim and abs(broken[f"line{i}.tension"][k]) > 1e5
    assert np.all(broken["line9.tension"][t >= 100.0] == 0.0)
    assert np.all(broken["line9.force"][t >= 100.0] == 0.0)
    assert np.any(broken["line9.tension"][t < 100.0] > 1e6)
    # after the break the spar moves differently
    assert np.max(np.abs(broken["hull.surge"] - intact["hull.surge"])) > 0.1


def test_chunk_span_follows_the_jit_setting(case):
    # compiled: 400 s integrator calls (few IDAS restarts; the compiled model's cost does not
    # grow with the window's parameters); interpreted: 50 s (its cost per call grows with them)
    from symmoor.model import FORCING_MARGIN
    for jit, span in ((False, 50.0), (True, 400.0)):
        s = StormSettings(models=("sls",), seeds=(1,), duration=50.0, transient=10.0, workers=1,
                          jit=jit)
        sm = StormModel.build(case, s)
        assert sm.parts.forcing.window == pytest.approx(span + FORCING_MARGIN)
        assert sm.simulation_arguments("sls", 1)["chunk_steps"] == round(span / s.dt_out)


def test_seeds_reproduce_bit_for_bit(case):
    s = StormSettings(models=("sls",), seeds=(2,), duration=50.0, transient=10.0, workers=1)
    sm = StormModel.build(case, s)
    a, b = sm.run("sls", 2), sm.run("sls", 2)
    c = sm.run("sls", 3)
    np.testing.assert_array_equal(a.series["surge"], b.series["surge"])
    np.testing.assert_array_equal(a.series["tension_1"], b.series["tension_1"])
    assert np.max(np.abs(a.series["surge"] - c.series["surge"])) > 1e-3
    # the forcing tables themselves: same seed -> identical arrays
    v1, v2 = sm.parts.forcing.values(5), sm.parts.forcing.values(5)
    for k in v1:
        np.testing.assert_array_equal(v1[k], v2[k])


@pytest.mark.parametrize("settings, match", [
    (dict(models=("static", "elastic")), "unknown rope model"),
    (dict(breaks=(parse_break("9@20000"),)), "outside the run"),
    (dict(breaks=(parse_break("10@100"),)), "line 10 does not exist"),
    (dict(duration=-5.0), r"run\.duration_s must be positive"),
])
def test_bad_run_settings(settings, match):
    with pytest.raises(CaseError, match=match):
        check_settings(replace(StormSettings(), **settings), 9)


def test_bad_case_input(tmp_path):

    text = embedded_case_path().read_text()
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace("Hs_ft = 36.4", "Hs_ft = -36.4"))
    with pytest.raises(CaseError, match="Hs"):
        load_case(bad)
    bad.write_text(text.replace("length_ft = 10427", "length_ft = -10427"))
    with pytest.raises(CaseError, match="length"):
        load_case(bad)
    bad.write_text(text.replace("[run]", "[run]\nbogus_key = 1"))
    with pytest.raises(CaseError, match="bogus_key"):
        load_case(bad)


def test_results_folder_is_written_whole_or_not_at_all(case, tmp_path):
    out = tmp_path / "res"
    with pytest.raises(RuntimeError):
        with atomic_folder(out) as tmp:
            (tmp / "summary.json").write_text("{}")
            raise RuntimeError("run failed")
    assert not out.exists() and not list(tmp_path.iterdir())
    s = StormSettings(models=("static", "sls"), seeds=(1,), duration=40.0, transient=10.0, workers=1)
    sm = StormModel.build(case, s)
    runs = [sm.run(m, 1) for m in s.models]
    summary = write_results(out, sm, runs, figures=False, periods=storm_periods(sm))
    for m in s.models:
        st = summary["models"][m]
        assert set(st) >= {"surge", *(f"tension_{i}" for i in range(1, 10))}
        assert st["surge"]["min"] <= st["surge"]["mean"] <= st["surge"]["max"]
        assert st["surge"]["std"] > 0
    assert {"case", "settings", "software"} <= set(summary)
    assert (out / "timeseries.csv").exists() and (out / "report.md").exists()
    # the report states the hull's natural periods per rope model and its motions: the
    # cylinder's moored heave period is near its free-floating 2 pi sqrt((m + a33)/(rho g A_wp))
    hull = sm.parts.hull()
    T33 = 2 * np.pi * np.sqrt(hull.mass_matrix()[2, 2] / hull.hydrostatic_stiffness()[2, 2])
    for m in s.models:
        heave = next(r for r in summary["natural_periods"][m] if r["dof"] == "heave")
        assert heave["natural_period_s"] == pytest.approx(T33, rel=0.02)
    report = (out / "report.md").read_text()
    assert "### Natural periods" in report and "| model | heave [ft] | heave [m] | roll [deg] | " \
        "pitch [deg] |" in report


def test_parallel_seeds_equal_sequential_runs(case, tmp_path):
    # run_storm forks workers after the first run; their results must equal sequential runs
    from symmoor.storm import run_storm

    s = StormSettings(models=("sls",), seeds=(1, 2, 3), duration=30.0, transient=10.0, workers=2)
    sm, runs = run_storm(case, s)
    assert [(r.model, r.seed) for r in runs] == [("sls", 1), ("sls", 2), ("sls", 3)]
    for r in runs:
        again = sm.run(r.model, r.seed)
        np.testing.assert_array_equal(r.series["surge"], again.series["surge"])
    summary = write_results(tmp_path / "res", sm, runs, figures=False)
    st = summary["models"]["sls"]["surge"]
    per_seed_max = [summary["seeds"]["sls"][str(k)]["surge"]["max"] for k in (1, 2, 3)]
    assert st["max"] == pytest.approx(max(per_seed_max))
    assert st["max_mean_over_seeds"] == pytest.approx(np.mean(per_seed_max))
    assert (tmp_path / "res" / "timeseries_seed3.csv").exists()


def test_force_surge_fits_the_runs_and_reads_the_curves_slopes(parts):
    # Fig 17's data (linestats.force_surge, computed for plots.storm): a synthetic run whose
    # Fx is exactly k surge + b is fitted back to (k, b); the static curve's local slope at
    # the run's mean surge is -K11 of the static stiffness by automatic differentiation
    t = np.arange(0.0, 300.0, 0.5)
    x = -40.0 + 8.0 * np.sin(2 * np.pi * t / 120.0)
    k, b = -2.0e6, -1.0e6
    run = SimpleNamespace(model="sls", t=t, series={"surge": x, "mooring_fx": k * x + b})
    fs = force_surge([run], parts.tables, transient=50.0)
    assert fs.fits["sls"] == pytest.approx((k, b), rel=1e-9)
    keep = t >= 50.0
    assert fs.surge[0] < x[keep].min() and fs.surge[-1] > x[keep].max()
    x0 = float(x[keep].mean())
    K = stiffness_matrix(parts.tables, [x0, 0, 0, 0, 0, 0], "static")
    assert fs.local["sls"]["static"] == pytest.approx(-K[0, 0], rel=0.01)
    # the storm curve is stiffer by about r0 = 30/13 (lumped law on the tension change only)
    assert 1.5 < fs.local["sls"]["storm"] / fs.local["sls"]["static"] < 30 / 13
