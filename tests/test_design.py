"""Tests of symmoor.ropedata, symmoor.design and the Fig 11 curves (symmoor.material_curves).

Reference values come from closed forms derived here, independently of the code under test:

* Eq 12 of OMAE2010-20040 (theory §2.4), normalised by E0A with r = AE_inf/E0A and
  x = T/tau: k(T, tau) = (4 pi^2 + r x^2)/(4 pi^2 + x^2). Solving k = d for tau gives
  tau_d(T) = T/(2 pi) * sqrt((d - r)/(1 - d)) for r < d < 1 (k increases with tau).
* Eq 15 (theory §2.6): zeta = pi (E0 - Einf)(T/tau)/(4 pi^2 E0 + Einf (T/tau)^2).
* Table 1 values and the SLS reference numbers of theory §§3 and 8.
"""

from __future__ import annotations

import argparse
import math

import casadi as ca
import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from symmoor import SLS, CaseError, Wiechert
from symmoor.cli import add_tau_command
from symmoor.design import (fit_all, fit_sls, fit_wiechert, select_tau,
                            storage_stiffness_sym)
from symmoor.material_curves import fig11, fig11_extended
from symmoor.ropedata import REQUIRED_COLUMNS, load_rope_tests

HEADER = ("reference,rope_or_basis,mean_load_pct_mbl,load_amplitude_pct_mbl,n_cycles,"
          "loading_period_s,ea_x_mbl,ea_over_ea0")


def k_norm(T, tau, r):
    """K'(T)/E0A of the SLS, Eq 12 written out here [-]."""
    x = np.asarray(T, float) / tau
    return (4 * np.pi**2 + r * x**2) / (4 * np.pi**2 + x**2)


def tau_bound(T, d, r):
    """tau solving k(T, tau) = d, by hand from Eq 12 [s]."""
    return T / (2 * np.pi) * math.sqrt((d - r) / (1 - d))


def write_csv(tmp_path, rows, header=HEADER, name="tests.csv"):
    p = tmp_path / name
    p.write_text(header + "\n" + "\n".join(rows) + "\n", encoding="utf-8")
    return p


def synthetic(tmp_path, rows):
    """rows: (reference, period [s], EA/EA0 [-]) -> CSV path (mean 40, amplitude 10 %MBL)."""
    return write_csv(tmp_path, [f"{r},rope,40,10,100,{T},,{d}" for r, T, d in rows])


# -------------------------------------------------------------------------------- ropedata
def test_table1_packaged_content():
    d = load_rope_tests()
    assert len(d) == 17                                    # theory §3, Table 1
    assert len(d.sets()) == 4                              # two Del Vecchio ropes, Petruska, Casey
    assert d.period[-1] == 77400.0 and d.ea_over_ea0[-1] == 0.93      # last row of Table 1
    assert d.ea_x_mbl[8] == 31.52 and d.amplitude_pct[9] == 15.0      # Petruska rows 9, 10
    info = d.informative()
    assert len(info) == 13                                 # four normalising points dropped
    assert not np.any(info.ea_over_ea0 == 1.0)
    # Casey & Banfield is normalised at 3 s, Petruska at 20 s, Del Vecchio at 8 s
    assert list(np.unique(info.reference_period)) == [3.0, 8.0, 20.0]
    assert info.row(info.period.tolist().index(3600.0))["row"] == 13
    with pytest.raises(ValueError):
        d.period[0] = 1.0                                  # read-only arrays


def test_user_csv_extra_and_optional_columns(tmp_path):
    p = write_csv(tmp_path, ["A,10,1.0,40,10,note", "A,100,0.9,40,10,x"],
                  header="reference,loading_period_s,ea_over_ea0,mean_load_pct_mbl,"
                         "load_amplitude_pct_mbl,comment")
    d = load_rope_tests(p)
    assert d.rope == ("", "") and np.all(np.isnan(d.n_cycles)) and np.all(np.isnan(d.ea_x_mbl))
    assert d.informative().period.tolist() == [100.0]


@pytest.mark.parametrize("header,rows,needle", [
    ("", [], "empty"),
    (HEADER, [], "no data rows"),
    (HEADER.replace("ea_over_ea0", "stiffness"), ["A,r,40,10,1,5,1,1"], "'ea_over_ea0'"),
    (HEADER, ["A,r,40,10,1,5,1,1", "A,r,40,10,1,abc,1,0.9"], "row 2 (line 3), column 'loading_period_s'"),
    (HEADER, ["A,r,40,10,1,5,1,1", "A,r,40,10,1,-5,1,0.9"], "row 2 (line 3), column 'loading_period_s'"),
    (HEADER, ["A,r,40,10,1,5,1,1", "A,r,40,10,1,50,1,0"], "row 2 (line 3), column 'ea_over_ea0'"),
    (HEADER, ["A,r,40,10,1,5,1,1", "A,r,40,10,1,50,1,-0.2"], "row 2 (line 3), column 'ea_over_ea0'"),
    (HEADER, ["A,r,40,10,1,5,1,1", "A,r,x,10,1,50,1,0.9"], "row 2 (line 3), column 'mean_load_pct_mbl'"),
    (HEADER, ["A,r,40,10,1,5,1,1", "A,r,40,10,1,50,1,nan"], "row 2 (line 3), column 'ea_over_ea0'"),
    (HEADER, ["A,r,40,10,1,5,1,1", ",r,40,10,1,50,1,0.9"], "row 2 (line 3), column 'reference'"),
    (HEADER, ["A,r,40,10,1,5,1,1", "A,r,40,10,1,50"], "row 2 (line 3): 6 fields"),
    (HEADER, ["A,r,40,10,1,5,1,0.98", "A,r,40,10,1,50,1,0.9"], "row 1 (line 2), column 'ea_over_ea0'"),
])
def test_loader_errors(tmp_path, header, rows, needle):
    p = tmp_path / "bad.csv"
    p.write_text(header + ("\n" + "\n".join(rows) if rows else ""), encoding="utf-8")
    with pytest.raises(CaseError) as err:
        load_rope_tests(p)
    assert needle in str(err.value) and str(p) in str(err.value)


def test_loader_missing_file(tmp_path):
    with pytest.raises(CaseError, match="cannot read"):
        load_rope_tests(tmp_path / "nope.csv")


def test_required_columns_documented():
    assert set(REQUIRED_COLUMNS) == {"reference", "loading_period_s", "ea_over_ea0",
                                     "mean_load_pct_mbl", "load_amplitude_pct_mbl"}


# --------------------------------------------------------------------- symbolic stiffness
def test_symbolic_storage_stiffness_equals_closed_forms():
    T = np.geomspace(0.5, 1e5, 37)
    sls = SLS(30.0, 13.0, 120.0)
    tau = ca.MX.sym("tau")
    f = ca.Function("k", [tau], [ca.vertcat(*[storage_stiffness_sym(t, 13.0, [17.0], [tau])
                                              for t in T])])
    np.testing.assert_allclose(np.asarray(f(120.0)).ravel(), sls.storage_stiffness(T),
                               rtol=1e-14, atol=0)
    w = Wiechert(2.0, [(0.5, 3.0), (1.5, 400.0), (0.2, 9e4)])
    got = [float(storage_stiffness_sym(t, 2.0, ca.DM([0.5, 1.5, 0.2]), ca.DM([3.0, 400.0, 9e4])))
           for t in T]
    np.testing.assert_allclose(got, w.storage_stiffness(T), rtol=1e-14, atol=0)


# ------------------------------------------------------------------------------ select_tau
def test_select_tau_synthetic_closed_form(tmp_path):
    # E0A = 2, AE_inf = 1 (r = 1/2). Criterion 1 point (50 s, 0.9): tau >= 50/(2 pi)*sqrt(0.4/0.1)
    # = 50/pi; criterion 2 point (5000 s, 0.6): tau <= 5000/(2 pi)*sqrt(0.1/0.4) = 5000/(4 pi).
    p = synthetic(tmp_path, [("S", 5, 1.0), ("S", 50, 0.9), ("S", 300, 0.5), ("S", 5000, 0.6)])
    sel = select_tau(p, E0A=2.0, AE_inf=1.0, natural_period=60.0, band2=600.0)
    assert sel.success, sel.message
    assert sel.tau == pytest.approx(50 / math.pi, rel=1e-6)
    assert sel.tau_min == pytest.approx(50 / math.pi, rel=1e-12)
    assert sel.tau_max == pytest.approx(5000 / (4 * math.pi), rel=1e-12)
    assert sel.active["period"] == 50.0 and sel.active["criterion"] == 1 and sel.active["row"] == 2
    assert k_norm(50.0, sel.tau, 0.5) == pytest.approx(0.9, rel=1e-6)   # the constraint binds
    assert len(sel.constraints) == 2                       # the 300 s point lies between the bands
    x = 60.0 / sel.tau                                     # Eq 15 at T_N = 60 s
    assert sel.damping_ratio == pytest.approx(math.pi * 1.0 * x / (4 * math.pi**2 * 2 + x * x),
                                              rel=1e-9)
    # 1 % creep deficit: exp(-t/tau_c) = 0.01 with tau_c = tau E0A/AE_inf (theory §2.2)
    assert sel.transient_time == pytest.approx(2 * sel.tau * math.log(100), rel=1e-9)


def test_select_tau_paper_case():
    # Table 1, E0A = 30, AE_inf = 13 MBL, T_N = 120 s, criterion 2 from 10 T_N = 1200 s.
    r = 13 / 30
    sel = select_tau(None, 30.0, 13.0, 120.0)
    assert sel.success, sel.message
    # binding criterion-1 point: Del Vecchio, 100 s, EA/EA0 = 0.97 (Table 1)
    assert sel.tau == pytest.approx(tau_bound(100, 0.97, r), rel=1e-6)      # 67.31 s
    assert sel.tau == pytest.approx(67.315, abs=1e-3)
    assert (sel.active["period"], sel.active["ea_over_ea0"]) == (100.0, 0.97)
    # upper bound from Petruska 3600 s, 0.63 (77,400 s, 0.93 allows up to ~3.3e4 s)
    assert sel.tau_max == pytest.approx(tau_bound(3600, 0.63, r), rel=1e-12)   # 417.7 s
    # criterion 1 up to 200 s (the paper's discussion of Fig 11)
    sel200 = select_tau(None, 30.0, 13.0, 120.0, band1=200.0)
    assert sel200.tau == pytest.approx(tau_bound(200, 0.96, r), rel=1e-6)     # 115.5 s
    assert sel200.tau_max == sel.tau_max
    # the paper's choice of 120 s lies in that interval, 3.9 % above its lower end, and gives
    # K'(200 s)/E0A = 0.963 >= 0.96 (theory §3)
    assert sel200.tau_min < 120.0 < sel200.tau_max
    assert k_norm(200.0, 120.0, r) == pytest.approx(0.963, abs=5e-4)
    assert 120.0 / sel200.tau - 1 == pytest.approx(0.0389, abs=1e-3)


def test_select_tau_infeasible_report(tmp_path):
    # lower bound from (100 s, 0.99) = 100/(2 pi)*sqrt(0.49/0.01) = 111.4 s > upper bound from
    # (2000 s, 0.55) = 2000/(2 pi)*sqrt(0.05/0.45) = 106.1 s  (r = 1/2)
    p = synthetic(tmp_path, [("S", 5, 1.0), ("S", 100, 0.99), ("S", 2000, 0.55)])
    sel = select_tau(p, E0A=2.0, AE_inf=1.0, natural_period=100.0, band2=1000.0)
    assert not sel.success and math.isnan(sel.tau)
    assert "infeasible" in sel.message
    assert sorted(c["period"] for c in sel.conflicts) == [100.0, 2000.0]
    assert sel.tau_min == pytest.approx(tau_bound(100, 0.99, 0.5), rel=1e-12)
    assert sel.tau_max == pytest.approx(tau_bound(2000, 0.55, 0.5), rel=1e-12)
    assert "conflict" in sel.summary()


def test_select_tau_infeasible_stiffness_ratio():
    # AE_inf/E0A = 2/3 > 0.63: no SLS can be as soft as Petruska's 3600 s point (K' > AE_inf)
    sel = select_tau(None, 30.0, 20.0, 120.0, band1=200.0)
    assert not sel.success
    assert [(c["row"], c["period"]) for c in sel.conflicts] == [(13, 3600.0)]


def test_select_tau_unbounded_and_bad_input():
    sel = select_tau(None, 30.0, 13.0, 120.0, band1=5.0)   # only normalising points below 5 s
    assert not sel.success and "unbounded" in sel.message
    with pytest.raises(CaseError, match="band2"):
        select_tau(None, natural_period=120.0, band1=300.0, band2=200.0)
    with pytest.raises(CaseError, match="E0A must exceed AE_inf"):
        select_tau(None, E0A=10.0, AE_inf=13.0)
    with pytest.raises(CaseError, match="natural_period"):
        select_tau(None, natural_period=-1.0)


def test_select_tau_callable_model_matches_closed_form():
    # a user-supplied K'/E0A (here Eq 12 again, written as a CasADi expression)
    r = 13 / 30

    def stiffness(T, tau):
        x = T / tau
        return (4 * math.pi**2 + r * x**2) / (4 * math.pi**2 + x**2)

    sel = select_tau(None, 30.0, 13.0, 120.0, band1=200.0, stiffness=stiffness)
    assert sel.success, sel.message
    assert sel.tau == pytest.approx(tau_bound(200, 0.96, r), rel=1e-6)
    assert sel.tau_max == pytest.approx(tau_bound(3600, 0.63, r), rel=1e-9)


def test_tau_command(capsys):
    ap = argparse.ArgumentParser(prog="symmoor")
    add_tau_command(ap.add_subparsers(dest="command", required=True))
    args = ap.parse_args(["tau", "--natural-period", "120", "--band1", "200"])
    assert args.func(args) == 0
    out = capsys.readouterr().out
    assert f"tau* = {tau_bound(200, 0.96, 13 / 30):.6g} s" in out          # 115.502 s
    assert "417.722" in out and "T = 200 s, EA/EA0 = 0.96" in out
    args = ap.parse_args(["tau", "--ae-inf", "20", "--band1", "200"])
    assert args.func(args) == 1
    assert "conflict: row 13" in capsys.readouterr().out


# ------------------------------------------------------------------------------------ fits
def test_sls_tau_fit_matches_bounded_scalar_search():
    d = load_rope_tests()
    info = d.informative()
    T, Tr, y = info.period, info.reference_period, info.ea_over_ea0
    r = 13 / 30

    def sse(log_tau):          # residual of K'(T)/K'(T_ref) against EA/EA0, Eq 12 by hand
        tau = math.exp(log_tau)
        return float(np.sum((k_norm(T, tau, r) / k_norm(Tr, tau, r) - y) ** 2))

    grid = np.linspace(math.log(1.0), math.log(1e5), 2001)          # brute-force bracket
    i = int(np.argmin([sse(g) for g in grid]))
    ref = minimize_scalar(sse, bounds=(grid[i - 1], grid[i + 1]), method="bounded",
                          options={"xatol": 1e-12})
    fit = fit_sls(d)
    assert fit.success
    assert fit.model.tau == pytest.approx(math.exp(ref.x), rel=1e-6)
    assert fit.model.AE_inf == pytest.approx(13.0, rel=1e-12) and fit.model.E0A == 30.0
    assert fit.rms == pytest.approx(math.sqrt(ref.fun / len(y)), rel=1e-9)


def test_sls_free_fit_beats_a_brute_force_grid():
    info = load_rope_tests().informative()
    T, Tr, y = info.period, info.reference_period, info.ea_over_ea0
    r = np.linspace(0.05, 0.99, 189)[:, None, None]                 # AE_inf/E0A
    tau = np.geomspace(1.0, 1e6, 241)[None, :, None]
    pred = k_norm(T[None, None, :], tau, r) / k_norm(Tr[None, None, :], tau, r)
    grid_rms = np.sqrt(np.mean((pred - y) ** 2, axis=-1))
    fit = fit_sls(None, free_stiffness=True)
    assert fit.success and fit.rms <= grid_rms.min()
    i, j = np.unravel_index(np.argmin(grid_rms), grid_rms.shape)
    assert fit.model.AE_inf / 30.0 == pytest.approx(r.ravel()[i], abs=0.01)
    assert fit.model.tau == pytest.approx(tau.ravel()[j], rel=0.05)


def test_wiechert_fits_improve_on_sls_and_respect_the_data_floor():
    fits = fit_all()
    sls_tau, sls_free = fits["SLS (tau)"], fits["SLS (tau, E0A/AE_inf)"]
    assert all(f.success for f in fits.values())
    assert sls_free.rms <= sls_tau.rms
    prev = sls_free.rms
    for n in (2, 3, 4):
        w = fits[f"Wiechert {n}"]
        assert w.model.n_arms == n
        assert w.rms <= prev * (1 + 1e-9)
        prev = w.rms
    assert fits["Wiechert 2"].rms < sls_free.rms * (1 - 1e-3)
    # Lower bound for any model whose K'(T) decreases with T (every Wiechert): the Casey &
    # Banfield 77,400 s prediction K'(77400)/K'(3) <= K'(3600)/K'(20), the Petruska 3600 s
    # prediction, but the data are 0.93 > 0.63. So the two residuals cost at least
    # (0.93 - 0.63)^2 / 2 in the sum of squares, and max |residual| >= 0.15.
    floor = math.sqrt((0.93 - 0.63) ** 2 / 2 / 13)
    for f in fits.values():
        assert f.rms >= floor * (1 - 1e-12) and f.max_abs >= 0.15 * (1 - 1e-12)
        np.testing.assert_allclose(f.predicted - f.data, f.residuals, rtol=0, atol=1e-15)


def test_wiechert_round_trip(tmp_path):
    truth = Wiechert(1.0, [(0.5, 20.0), (0.8, 2000.0)])
    T = np.geomspace(2.0, 2e5, 25)
    y = truth.storage_stiffness(T) / truth.storage_stiffness(2.0)
    p = synthetic(tmp_path, [("W", t, 1.0 if i == 0 else v) for i, (t, v) in
                             enumerate(zip(T, y))])
    fit = fit_wiechert(p, 2, E0A=truth.E0A)
    assert fit.success and fit.rms < 1e-9
    assert fit.model.AE_inf == pytest.approx(1.0, rel=1e-5)
    np.testing.assert_allclose(fit.model.tau_k, [20.0, 2000.0], rtol=1e-5)
    np.testing.assert_allclose(fit.model.EA, [0.5, 0.8], rtol=1e-5)


def test_sls_free_round_trip(tmp_path):
    truth = SLS(30.0, 21.0, 90.0)
    T = np.geomspace(3.0, 1e5, 15)
    y = truth.storage_stiffness(T) / truth.storage_stiffness(3.0)
    p = synthetic(tmp_path, [("S", t, 1.0 if i == 0 else v) for i, (t, v) in
                             enumerate(zip(T, y))])
    fit = fit_sls(p, E0A=30.0, free_stiffness=True)
    assert fit.model.AE_inf == pytest.approx(21.0, rel=1e-6)
    assert fit.model.tau == pytest.approx(90.0, rel=1e-6)


def test_fit_bad_input():
    with pytest.raises(CaseError, match="n_arms"):
        fit_wiechert(None, 0)
    with pytest.raises(CaseError, match="E0A must exceed AE_inf"):
        fit_sls(None, E0A=10.0, AE_inf=13.0)


# ----------------------------------------------------------------------------------- plots
def test_fig11_arrays(tmp_path):
    out = fig11(tmp_path)
    assert out["path"].is_file()
    T = out["period"]
    assert T[0] == pytest.approx(1.0) and T[-1] == pytest.approx(1e4)
    for tau, y in out["curves"].items():
        np.testing.assert_allclose(y, k_norm(T, tau, 13 / 30), rtol=1e-13)
    # theory §3: K'/E0A at 1000 s = 0.504, 0.639, 0.827 for tau = 60, 120, 240 s
    for tau, ref in ((60.0, 0.504), (120.0, 0.639), (240.0, 0.827)):
        assert k_norm(1000.0, tau, 13 / 30) == pytest.approx(ref, abs=5e-4)
        assert np.interp(3.0, np.log10(T), out["curves"][tau]) == pytest.approx(ref, abs=2e-3)
    assert sum(len(s["period"]) for s in out["data"].values()) == 17


def test_fig11_extended_arrays(tmp_path):
    fits = {k: v for k, v in fit_all(arms=(2,)).items()}
    out = fig11_extended(tmp_path, fits)
    assert out["path"].is_file() and out["T0"] == 3.0
    T = out["period"]
    assert T[0] <= 3.0 and T[-1] >= 77400.0
    f = fits["SLS (tau)"]
    np.testing.assert_allclose(out["curves"]["SLS (tau)"],
                               k_norm(T, f.model.tau, 13 / 30) / k_norm(3.0, f.model.tau, 13 / 30),
                               rtol=1e-12)
    np.testing.assert_allclose(out["predicted"]["Wiechert 2"][1], fits["Wiechert 2"].predicted)


# ----------------------------------------------------------------------------------- study
def test_tau_design_study_quick(tmp_path, capsys):
    import runpy
    from pathlib import Path
    path = Path(__file__).parents[1] / "studies" / "tau_design.py"
    res = runpy.run_path(str(path))["main"](quick=True, outdir=tmp_path)
    assert all(p.is_file() for p in res["paths"])
    out = capsys.readouterr().out
    assert f"tau* = {tau_bound(100, 0.97, 13 / 30):.6g} s" in out        # 67.315 s
    assert f"tau* = {tau_bound(200, 0.96, 13 / 30):.6g} s" in out        # 115.502 s
    assert "Wiechert 2" in out
