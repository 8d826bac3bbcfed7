"""Linear analysis of the paper's spar (issue 5, items 3-6).

Reference values: the closed form of the lumped SLS line law (docs/mooring.md with
Eqs 12-13 over AE_inf, theory §2.4), an independent static solve (``oracles.fsolve_mean_offset``, scipy
fsolve on the numpy restoring force), and the Eq 14-style undamped period
``2 pi sqrt(M_11 / K_11)`` from ``symmoor.mooring.stiffness_matrix`` and
``HullModel.mass_matrix()``.
"""

import math
from dataclasses import replace

import numpy as np
import pytest

from symmoor.hull import HullModel
from symmoor.kinematics import DOFS
from symmoor.linear import linearize
from symmoor.model import spar_model
from symmoor.mooring import stiffness_matrix
from symmoor import spar_linear as sl
from symmoor import spectral
from symmoor.model import build_parts, dual_mean_tensions, mean_equilibrium, pose_of

from oracles import fsolve_mean_offset, static_tensions


@pytest.fixture(scope="module")
def parts(lin_parts):
    """Tables and 60 s of whole-run forcing tables (zeroed for the mean-load equilibrium)."""
    return lin_parts


@pytest.fixture(scope="module")
def static_op(case, parts):
    """Mean-load equilibrium of the static-rope spar."""
    dae = spar_model(case, "static", parts=parts)
    return sl.spar_equilibrium(dae, parts)


def _hull(case, parts):
    return HullModel(case.hull, parts.forcing, dofs=case.dofs,
                     mooring_vertical_pretension=parts.vertical_pretension())


def test_equilibrium_matches_static_solve(case, parts, static_op):
    # independent: fsolve of hydrostatics + numpy restoring force + HullModel.mean_load()
    q_ref = fsolve_mean_offset(parts, _hull(case, parts))
    q = sl.pose_of(static_op)
    assert static_op.residual < 1e-9
    assert abs(q[0] - q_ref[0]) <= 1e-6 * abs(q_ref[0])          # surge (-58.9 m)
    assert np.max(np.abs(q - q_ref)) <= 1e-5                      # m and rad
    assert q[0] < -50.0                                            # pushed toward -x


def test_dual_mean_tensions_from_the_graph_match_the_fsolve_oracle(case, parts, static_op):
    # the dual model's a-priori mean position and tensions come from the static-rope graph's
    # equilibrium; the oracle balances HullModel.mean_load() (closed-form U^2 wind, current
    # drag, mean drift) against the static tables with scipy fsolve (tests/oracles.py)
    q_ref = fsolve_mean_offset(parts, _hull(case, parts))
    T_ref = static_tensions(parts, q_ref)
    op = mean_equilibrium(parts, dae=static_op.dae)
    q = pose_of(op)
    # the graph regularises |u| in the drag by 1e-3 m/s: 1e-6 of the surge (-58.9 m)
    assert abs(q[0] - q_ref[0]) <= 1e-6 * abs(q_ref[0])
    assert np.max(np.abs(q - q_ref)) <= 1e-5
    T_bar = dual_mean_tensions(parts, op)
    np.testing.assert_allclose(T_bar, T_ref, rtol=1e-6)
    # the windward and leeward lines differ by far more than that tolerance
    assert max(T_ref) / min(T_ref) > 1.5


def test_mean_equilibrium_is_taken_after_the_start_up_ramp(case, static_op):
    # with a 100 s ramp the mean loads are ramped from 0 at t = 0: the equilibrium is taken at
    # t = ramp_time, where the ramp is 1, so the mean position is the unramped case's
    ramped = replace(case, environment=replace(case.environment, ramp_time=100.0))
    parts = build_parts(ramped, 60.0, window=None)
    q = pose_of(mean_equilibrium(parts))
    np.testing.assert_allclose(q, sl.pose_of(static_op), rtol=1e-9, atol=1e-9)


def test_mean_load_parameters_keep_only_the_mean_drift(case, parts, static_op):
    dae = static_op.dae
    pv = sl.mean_load_parameters(dae, parts.forcing)
    drift = static_op["hull.drift_force_x"]
    mean = _hull(case, parts).mean_load()
    assert drift == pytest.approx(mean.drift[0], rel=1e-12)
    assert static_op["hull.wave_force_x"] == 0.0
    assert np.all(pv["env.drift_p"][1::2] == 0.0)                 # derivative entries


def test_static_surge_period_matches_closed_form(case, parts, static_op):
    md = sl.spar_modes(case, "static", parts, dae=static_op.dae)
    K = stiffness_matrix(parts.tables, sl.pose_of(static_op), "static")
    M = _hull(case, parts).mass_matrix()
    T_ref = 2 * math.pi * math.sqrt(M[0, 0] / K[0, 0])               # Eq 14, static stiffness
    surge = md.mode("surge")
    assert surge["natural_period_s"] == pytest.approx(T_ref, rel=0.01)
    # Eq 14 on the mooring model's K'(T) (constant for the static rope) is the same closed form
    assert md.surge_period_from_stiffness == pytest.approx(T_ref, rel=1e-6)
    assert surge["participation"]["surge"] > 0.9
    assert 0 < surge["damping_ratio"] < 1                          # linearised drag damps


def test_sls_line_tension_transfer_is_quasi_static_times_rope_law(case, parts):
    ms = sl.mooring_stiffness(case, "sls", parts, periods=np.geomspace(1.0, 1e5, 60))
    line = case.mooring.lines[0]
    r0, tau = line.r0, line.tau
    w = 2 * np.pi / ms.periods
    shape = 1 + (r0 - 1) * 1j * w * tau / (1 + 1j * w * tau)       # Eq 12-13 / AE_inf
    ref = shape[:, None, None] * ms.tension_stiffness_qs[None]
    scale = np.max(np.abs(ms.tension_stiffness_qs), axis=1)[None, :, None]
    assert np.max(np.abs(ms.tension_stiffness - ref) / scale) <= 1e-9
    # the system stiffness: tension part scaled by the law plus a period-independent geometry
    assert ms.geometric_spread <= 1e-9
    K_long = ms.at(1e9)[0].real
    K_static = stiffness_matrix(parts.tables, ms.pose, "static")
    assert np.allclose(K_long, K_static, rtol=1e-7, atol=1e-6 * np.abs(K_static).max())
    # storm limit: K(T -> 0) = r0 K_t + K_g
    assert np.allclose(ms.at(1e-3)[0].real, r0 * ms.tension_part + ms.geometric_part,
                       rtol=1e-6, atol=1e-9 * np.abs(K_static).max())


def test_linearize_names_outputs_in_the_callers_order(static_op):
    dae = static_op.dae
    outs = ["line2.tension", "hull.surge", "line1.tension"]
    lm = linearize(dae, static_op, inputs=["env.gust[0]"], outputs=outs)
    assert lm.outputs == tuple(outs)
    i = lm.state_index("hull.surge")
    assert lm.C[1, i] == 1.0 and lm.C[1].sum() == 1.0              # y = surge picks its state


def test_strip_drag_columns_reproduce_the_hull_velocity_damping(case, parts, static_op):
    """The drag correction of frequency_response assumes: the surge-velocity column of A
    (wind and surge linear damping off) is -sum_j B_uj / cos(beta). Check it on the graph."""
    dae = static_op.dae
    p = dict(sl.mean_load_parameters(dae, parts.forcing))
    p["hull.wind_factor"] = 0.0
    op = sl.equilibrium(dae, p, x_guess=static_op.x)
    ins = [f"env.u{j}[0]" for j in range(case.hull.n_strips)]
    lm = linearize(dae, op, inputs=ins, outputs=[])
    cw = math.cos(case.environment.waves.heading)
    acc = [i for i, n in enumerate(lm.states) if n.endswith("_vel")]   # acceleration rows
    col = lm.A[acc, lm.state_index("hull.surge_vel")]
    ref = -lm.B[acc].sum(axis=1) / cw
    assert np.abs(ref).max() > 0
    assert np.allclose(col, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
    # pitch: the strip at z_j moves at surge_vel + z_j pitch_vel, so the pitch-velocity column
    # is -sum_j z_j B_uj / cos(beta), less the hull's linear pitch damping M^-1 B_d
    z = np.asarray(parts.forcing.geometry.strip_z)
    hull = parts.hull()
    damp = np.linalg.solve(hull.mass_matrix(), hull.damping_matrix())[:, DOFS.index("pitch")]
    dof_of_row = [DOFS.index(lm.states[i][len("hull."):-len("_vel")]) for i in acc]
    col4 = lm.A[acc, lm.state_index("hull.pitch_vel")] + damp[dof_of_row]
    ref4 = -(lm.B[acc] * z[None, :]).sum(axis=1) / cw
    assert np.abs(ref4).max() > 0
    assert np.allclose(col4, ref4, rtol=1e-9, atol=1e-12 * np.abs(ref4).max())


def test_stochastic_drag_scales_every_column_it_touches(case, parts):
    """The stochastic linearisation multiplies strip j's drag slope by rho_j (drag_factors):
    its input column by rho_j, and the hull-velocity columns it loads (surge_vel with 1,
    pitch_vel with z_j, per cos(beta)) by the same change; nothing else moves."""
    sr1 = spectral.frequency_response(case, "sls", parts, omega=np.geomspace(0.01, 1.5, 400))
    sr0 = spectral.frequency_response(case, "sls", parts, omega=np.geomspace(0.01, 1.5, 400),
                                      stochastic_drag=False)
    rho = np.asarray(sr1.drag_factors)
    # the waves' velocity spread raises E|u_r| above |U| (most near the surface)
    assert np.all(rho >= 1.0) and rho.max() > 1.01
    z = np.asarray(parts.forcing.geometry.strip_z)
    cw = math.cos(case.environment.waves.heading)
    l0, l1 = sr0.linear, sr1.linear
    strips = [l0.inputs.index(f"env.u{j}[0]") for j in range(len(z))]
    for M0, M1, N0, N1 in ((l0.A, l1.A, l0.B, l1.B), (l0.C, l1.C, l0.D, l1.D)):
        dN = N1[:, strips] - N0[:, strips]
        # the model holds the factors of the last iteration; drag_factors the converged ones
        # (they differ by less than the fixed point's tolerance, 1e-6)
        assert np.allclose(dN, (rho - 1.0) * N0[:, strips], rtol=0.0, atol=2e-6 * np.abs(N0).max())
        dM = M1 - M0
        iv0, iv4 = l0.state_index("hull.surge_vel"), l0.state_index("hull.pitch_vel")
        scale = max(np.abs(M0).max(), 1e-300)
        assert np.allclose(dM[:, iv0], -dN.sum(axis=1) / cw, rtol=1e-10, atol=1e-14 * scale)
        assert np.allclose(dM[:, iv4], -(dN * z).sum(axis=1) / cw, rtol=1e-10, atol=1e-14 * scale)
        others = [k for k in range(M0.shape[1]) if k not in (iv0, iv4)]
        assert np.all(dM[:, others] == 0.0)
    assert np.abs(l1.A[:, l0.state_index("hull.pitch_vel")] - l0.A[:, l0.state_index("hull.pitch_vel")]).max() > 0


def test_rope_shape_limits(case):
    r0 = case.mooring.lines[0].r0
    s = sl.rope_shape(case, "sls", [1e-9, 1e9])
    assert s[0].real == pytest.approx(1.0, abs=1e-6) and s[1].real == pytest.approx(r0, rel=1e-6)
    sw = sl.rope_shape(case, "wiechert", [1e-9, 1e9])
    assert sw[1].real == pytest.approx(r0, rel=1e-6)
    assert np.all(sl.rope_shape(case, "storm", [1.0, 100.0]) == r0)


def test_mooring_model_rejects_unknown_rope(case, parts):
    with pytest.raises(sl.ModelError, match="unknown rope model"):
        sl.mooring_model(case, "elastic", parts)


def test_expected_abs_gaussian():
    # E|u| for u ~ N(0, s): s sqrt(2/pi); for |mu| >> s: |mu|
    assert spectral._expected_abs(0.0, 2.0) == pytest.approx(2.0 * math.sqrt(2 / math.pi), rel=1e-12)
    assert spectral._expected_abs(-5.0, 1e-3) == pytest.approx(5.0, rel=1e-12)
    rng = np.random.default_rng(3)
    u = rng.normal(0.7, 0.5, 400_000)
    assert spectral._expected_abs(0.7, 0.5) == pytest.approx(np.mean(np.abs(u)), rel=5e-3)


def test_drift_spectrum_integrates_to_squared_mean(case, parts):
    # |X|^2 of a complex Gaussian X: variance = mean^2 (forcing.py, Newman's approximation)
    from symmoor.environment import mean_drift_force

    env, geo = case.environment, parts.forcing.geometry
    mu = np.linspace(0.0, env.waves.omega_high - env.waves.omega_low, 1500)
    S = spectral._drift_spectrum(env, geo, mu, n_inner=1500)
    var = np.trapezoid(S, mu)
    mean = mean_drift_force(env, geo.drift_radius, geo.rho)
    assert var == pytest.approx(mean**2, rel=0.02)


@pytest.mark.studies
def test_frequency_domain_std_close_to_time_domain(case, parts):
    """FD std (stochastic drag) within a factor 1.5 of a 3-hour IDAS run (same case, SLS)."""
    fd = sl.frequency_response(case, "sls", parts)
    td = sl.time_domain_std(case, "sls", duration=10800.0, transient=1200.0)
    for o in ("hull.surge", "line1.tension"):
        ratio = fd.std[o]["total"] / td[o]
        assert 1 / 1.5 < ratio < 1.5, (o, ratio)
