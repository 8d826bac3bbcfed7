"""SLS and Wiechert rope laws: closed forms against independent formulas and the
reference tables of docs/theory.md §8 (values computed from those closed forms), and IDAS runs
of their symbolic blocks against those closed forms.

Independent oracles written here (not the package's code paths):
* Eqs 2, 5, 12-15 of OMAE2010-20040 typed here (corrected forms, theory §§1.2, 1.5, 2.4-2.6);
* Wiechert K', K'' from the omega form ``EA (w tau)^2 / (1 + (w tau)^2)``, ``EA w tau / (...)``;
* Wiechert creep compliance from the matrix exponential of the stress-driven arm equations;
* the Boltzmann identity ``E(t) J(0) + int_0^t E(t-s) J'(s) ds = 1`` by quadrature;
* natural periods as brentq roots of Eq 14 written here;
* dissipated energy as a dashpot-power state ``sum EA_k tau_k (dz_k/dt)^2`` integrated by IDAS.
"""

import math

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import quad
from scipy.linalg import expm
from scipy.optimize import brentq
from tolerance import tol_units

from symmoor import SLS, Wiechert
from symmoor.dae import Block, assemble, sym, time
from symmoor.material import complex_modulus, loss_stiffness_sym, storage_stiffness_sym
from symmoor.simulate import simulate

MBL = 17.466e6                       # [N] theory §7 item 1 (3,926 kips)
TAU = 120.0                          # [s] the paper's choice
RTOL, ATOL = 1e-8, 1e-8
TWO_PI = 2 * math.pi


def sls_half(tau=1.0):
    """r = E_inf/E0 = 1/2, E0 = 1 (theory §§2.1-2.6 and 8)."""
    return SLS(E0A=1.0, AE_inf=0.5, tau=tau)


def sls_paper():
    """E0A = 30 MBL, AE_inf = 13 MBL, tau = 120 s (theory §3)."""
    return SLS(E0A=30 * MBL, AE_inf=13 * MBL, tau=TAU)


W_INF = 13 * MBL
W_ARMS = [(9 * MBL, 0.25 * TAU), (5 * MBL, TAU), (3 * MBL, 4 * TAU)]   # E0A = 30 MBL in total


def wiechert3():
    return Wiechert(AE_inf=W_INF, arms=W_ARMS)


# ---- independent formulas ---------------------------------------------------------------
def sls_E(t, E0, Ei, tau):                      # Eq 2
    return Ei + (E0 - Ei) * np.exp(-t / tau)


def sls_J(t, E0, Ei, tau):                      # theory §1.5, retardation time tau E0/Ei
    return 1 / Ei - (1 / Ei - 1 / E0) * np.exp(-t * Ei / (E0 * tau))


def sls_Kp(T, E0, Ei, tau):                     # Eq 12
    x = T / tau
    return (4 * np.pi**2 * E0 + Ei * x**2) / (4 * np.pi**2 + x**2)


def sls_Kpp(T, E0, Ei, tau):                    # Eq 13 with the 2 pi factor (theory §1.8)
    x = T / tau
    return 2 * np.pi * (E0 - Ei) * x / (4 * np.pi**2 + x**2)


def sls_zeta(T, E0, Ei, tau):                   # Eq 15
    x = T / tau
    return np.pi * (E0 - Ei) * x / (4 * np.pi**2 * E0 + Ei * x**2)


def w_Kp_Kpp(T, Ei, arms):
    """Wiechert storage/loss stiffness in the omega form (a different algebra from Eq 12-13)."""
    w = 2 * np.pi / np.asarray(T, float)
    Kp, Kpp = np.full_like(w, Ei), np.zeros_like(w)
    for E, tau in arms:
        wt = w * tau
        Kp = Kp + E * wt**2 / (1 + wt**2)
        Kpp = Kpp + E * wt / (1 + wt**2)
    return Kp, Kpp


def w_E(t, Ei, arms):
    return Ei + sum(E * np.exp(-np.asarray(t, float) / tau) for E, tau in arms)


def w_J_expm(t, Ei, arms):
    """Creep compliance by the matrix exponential of the stress-driven Maxwell arms.

    Unit stress: 1 = E0 eps - sum E_k z_k  ->  eps = (1 + sum E_k z_k)/E0, and
    dz/dt = (eps - z)/tau_k = A z + b with A = (e E^T/E0 - I)/tau, b = e/(E0 tau); z(0) = 0.
    """
    E = np.array([a[0] for a in arms])
    tau = np.array([a[1] for a in arms])
    E0 = Ei + E.sum()
    n = len(arms)
    A = (np.outer(np.ones(n), E) / E0 - np.eye(n)) / tau[:, None]
    b = 1 / (E0 * tau)
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n] = A, b
    out = []
    for ti in np.atleast_1d(t):
        z = expm(M * ti)[:n, n]
        out.append((1 + E @ z) / E0)
    return np.array(out)


def eq14_root(m, Kp):
    """T_N with K'(T_N) (T_N / 2 pi)^2 = m (Eq 14), bracketed widely, by brentq."""
    g = lambda T: Kp(T) * (T / TWO_PI) ** 2 - m
    lo, hi = 1e-9, 1.0
    while g(hi) < 0:
        hi *= 10
    return brentq(g, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)


SWEEP = np.logspace(-3, 4, 57)          # T/tau over 1e-3 ... 1e4


# ---- (a) closed forms ---------------------------------------------------------------------
@pytest.mark.parametrize("model", [sls_half(), sls_paper(), SLS(E0A=5.0, AE_inf=4.9, tau=0.01)],
                         ids=["r=1/2", "30/13", "r=0.98"])
def test_sls_closed_forms_match_the_paper_equations(model):
    E0, Ei, tau = model.E0A, model.AE_inf, model.tau
    t = tau * np.linspace(0.0, 100.0, 201)
    np.testing.assert_allclose(model.relaxation_modulus(t), sls_E(t, E0, Ei, tau), rtol=1e-13)
    np.testing.assert_allclose(model.creep_compliance(t), sls_J(t, E0, Ei, tau), rtol=1e-13)
    assert model.retardation_time == pytest.approx(tau * E0 / Ei, rel=1e-15)
    T = tau * SWEEP
    np.testing.assert_allclose(model.storage_stiffness(T), sls_Kp(T, E0, Ei, tau), rtol=1e-13)
    np.testing.assert_allclose(model.loss_stiffness(T), sls_Kpp(T, E0, Ei, tau), rtol=1e-13)
    np.testing.assert_allclose(model.damping_ratio(T), sls_zeta(T, E0, Ei, tau), rtol=1e-13)
    K = model.complex_stiffness(TWO_PI / T)
    np.testing.assert_allclose(K.real, sls_Kp(T, E0, Ei, tau), rtol=1e-13)
    np.testing.assert_allclose(K.imag, sls_Kpp(T, E0, Ei, tau), rtol=1e-13)


def test_array_shapes_are_kept():
    m = sls_half()
    t = np.linspace(0, 3, 12).reshape(3, 4)
    for f in (m.relaxation_modulus, m.creep_compliance, m.storage_stiffness, m.loss_stiffness,
              m.damping_ratio):
        assert f(t).shape == (3, 4)
        assert np.ndim(f(2.0)) == 0


def test_wiechert_closed_forms_match_independent_formulas():
    w = wiechert3()
    assert w.E0A == pytest.approx(30 * MBL, rel=1e-15) and w.n_arms == 3
    t = TAU * np.linspace(0.0, 100.0, 201)
    np.testing.assert_allclose(w.relaxation_modulus(t), w_E(t, W_INF, W_ARMS), rtol=1e-13)
    T = TAU * SWEEP
    Kp, Kpp = w_Kp_Kpp(T, W_INF, W_ARMS)
    np.testing.assert_allclose(w.storage_stiffness(T), Kp, rtol=1e-13)
    np.testing.assert_allclose(w.loss_stiffness(T), Kpp, rtol=1e-12)
    np.testing.assert_allclose(w.damping_ratio(T), Kpp / (2 * Kp), rtol=1e-12)
    K = w.complex_stiffness(TWO_PI / T)
    np.testing.assert_allclose(K.real, Kp, rtol=1e-13)
    np.testing.assert_allclose(K.imag, Kpp, rtol=1e-12)


def test_wiechert_creep_compliance_by_matrix_exponential():
    w = wiechert3()
    t = TAU * np.r_[0.0, np.logspace(-3, 2, 31)]
    np.testing.assert_allclose(w.creep_compliance(t), w_J_expm(t, W_INF, W_ARMS), rtol=1e-12)
    assert w.creep_compliance(0.0) == pytest.approx(1 / w.E0A, rel=1e-13)
    assert w.creep_compliance(1e6 * TAU) == pytest.approx(1 / W_INF, rel=1e-13)
    lam, c = w.retardation()
    assert np.all(lam > 0) and np.all(c > 0) and len(lam) == 3      # real, positive spectrum


@pytest.mark.parametrize("model", [wiechert3(), sls_paper()], ids=["wiechert3", "sls"])
def test_boltzmann_identity_relaxation_creep(model):
    # E(t) J(0) + int_0^t E(t - s) J'(s) ds = 1 for every t (unit stress from the strain
    # history J through Eq 1); J' by a central difference of the package's J, E the
    # independent formula.
    E = lambda s: w_E(s, model.AE_inf, model.arms)             # noqa: E731
    h = 1e-4 * TAU

    def dJ(s):
        return float(model.creep_compliance(s + h) - model.creep_compliance(max(s - h, 0.0))) / \
            (s + h - max(s - h, 0.0))

    for t in TAU * np.array([0.1, 1.0, 5.0, 30.0]):
        integral, _ = quad(lambda s: float(E(t - s)) * dJ(s), 0.0, t, limit=200,  # noqa: B023
                           epsabs=1e-16, epsrel=1e-11)
        total = float(E(t)) * float(model.creep_compliance(0.0)) + integral
        assert total == pytest.approx(1.0, abs=1e-7)


def test_reference_table_r_half():
    # Eqs 12, 13, 15 by hand (theory §8), r = 1/2, tau = 1: T/tau, K'/E0, K''/E0, zeta [%] at T_N = T
    rows = [(0.25, 0.99921, 0.01986, 0.994), (0.5, 0.99685, 0.03954, 1.983),
            (1, 0.98765, 0.07761, 3.929), (2, 0.95400, 0.14451, 7.574),
            (5, 0.80614, 0.24362, 15.11), (10, 0.64152, 0.22524, 17.555),
            (20, 0.54492, 0.14297, 13.118), (100, 0.50197, 0.03129, 3.117)]
    m = sls_half()
    for T, kp, kpp, z in rows:
        assert m.storage_stiffness(T) == pytest.approx(kp, abs=6e-6)
        assert m.loss_stiffness(T) == pytest.approx(kpp, abs=6e-6)
        assert 100 * m.damping_ratio(T) == pytest.approx(z, abs=6e-4 if z < 10 else 6e-3)
    # Eq 7 (theory §2.1, §8): E/E0 at t = tau, 2 tau, 5 tau
    np.testing.assert_allclose(m.relaxation_modulus([1.0, 2.0, 5.0]), [0.68394, 0.56767, 0.50337],
                               atol=6e-6)
    # Eq 9 (theory §2.2, §8): creep strain / (sigma0/E0) at tau, 2 tau, 5 tau, 10 tau
    np.testing.assert_allclose(m.creep_compliance([1.0, 2.0, 5.0, 10.0]),
                               [1.39347, 1.63212, 1.91792, 1.99326], atol=6e-6)


def test_reference_table_paper_rope():
    # Eqs 12, 13, 15 evaluated by hand (table in theory §8), E0A = 30, AE_inf = 13 MBL, tau = 120 s
    T = np.array([10, 30, 60, 120, 240, 600, 1200, 2000, 3600], float)
    kp = [0.9999, 0.9991, 0.9964, 0.9860, 0.9479, 0.7803, 0.5937, 0.5038, 0.4571]
    kpp = [0.0075, 0.0225, 0.0448, 0.0880, 0.1638, 0.2761, 0.2553, 0.1870, 0.1137]
    zeta = [0.376, 1.127, 2.249, 4.460, 8.639, 17.69, 21.50, 18.56, 12.44]
    m = sls_paper()
    np.testing.assert_allclose(m.storage_stiffness(T) / m.E0A, kp, atol=6e-5)
    np.testing.assert_allclose(m.loss_stiffness(T) / m.E0A, kpp, atol=6e-5)
    z = 100 * m.damping_ratio(T)
    for zi, ref in zip(z, zeta):                         # table rounding: 3 decimals < 10 %, else 2
        assert zi == pytest.approx(ref, abs=6e-4 if ref < 10 else 6e-3)
    # transient_time: the creep deficit falls to a fraction of its start after tau_c ln(1/f)
    assert m.transient_time(0.01) == pytest.approx(m.retardation_time * math.log(100), rel=1e-9)
    # theory §2.2: at 10 tau the strain deficit is 0.74 % of the final strain; relative to the
    # initial deficit (1 - r) that is the fraction 0.0074 / (1 - 13/30)
    assert m.transient_time(0.0074 / (1 - 13 / 30)) == pytest.approx(10 * TAU, rel=2e-3)


@pytest.mark.parametrize("model", [sls_half(), sls_paper(), wiechert3()],
                         ids=["r=1/2", "30/13", "wiechert3"])
def test_limits_and_loss_peak(model):
    E0, Ei = model.E0A, model.AE_inf
    assert model.storage_stiffness(1e-6 * TAU) == pytest.approx(E0, rel=1e-9)
    assert model.storage_stiffness(1e8 * TAU) == pytest.approx(Ei, rel=1e-9)
    assert model.relaxation_modulus(0.0) == pytest.approx(E0, rel=1e-14)
    T = TAU * np.logspace(-3, 4, 400)
    Kp, Kpp = model.storage_stiffness(T), model.loss_stiffness(T)
    assert np.all(np.diff(Kp) < 0) and np.all(Kpp > 0) and np.all((Kp > Ei) & (Kp < E0))


@pytest.mark.parametrize("model", [sls_half(), sls_paper()], ids=["r=1/2", "30/13"])
def test_sls_loss_peak_and_zeta_max(model):
    E0, Ei, tau = model.E0A, model.AE_inf, model.tau
    # theory §2.4: K'' peaks at T/tau = 2 pi with value (E0A - AE_inf)/2
    assert model.loss_stiffness(TWO_PI * tau) == pytest.approx((E0 - Ei) / 2, rel=1e-14)
    for f in (0.999, 1.001):
        assert model.loss_stiffness(f * TWO_PI * tau) < (E0 - Ei) / 2
    # theory §2.6: zeta_max = (E0 - Ei)/(4 sqrt(E0 Ei)) at T_N/tau = 2 pi sqrt(E0/Ei)
    T_star = TWO_PI * tau * math.sqrt(E0 / Ei)
    z_max = (E0 - Ei) / (4 * math.sqrt(E0 * Ei))
    assert model.damping_ratio(T_star) == pytest.approx(z_max, rel=1e-14)
    for f in (0.99, 1.01):
        assert model.damping_ratio(f * T_star) < z_max
    if Ei / E0 == 0.5:                                         # 17.7 % at 8.89 (theory §2.6)
        assert 100 * z_max == pytest.approx(17.68, abs=0.005)
        assert T_star / tau == pytest.approx(8.886, abs=5e-4)
    else:                                                      # 21.5 % at 1145 s
        assert 100 * z_max == pytest.approx(21.5, abs=0.05)
        assert T_star == pytest.approx(1145, abs=0.5)


@pytest.mark.parametrize("model", [sls_half(), sls_paper(), wiechert3()],
                         ids=["r=1/2", "30/13", "wiechert3"])
def test_natural_period_is_the_root_of_eq14(model):
    if isinstance(model, SLS):
        Kp = lambda T: sls_Kp(T, model.E0A, model.AE_inf, model.tau)
    else:
        Kp = lambda T: float(w_Kp_Kpp(np.array([T]), W_INF, W_ARMS)[0][0])
    T_target = TAU * np.logspace(-3, 4, 22)
    masses = np.array([Kp(T) * (T / TWO_PI) ** 2 for T in T_target])   # Eq 14 solved for m
    got = model.natural_period(masses)
    np.testing.assert_allclose(got, T_target, rtol=1e-11)
    for m in masses[::5]:
        assert model.natural_period(float(m)) == pytest.approx(eq14_root(m, Kp), rel=1e-11)
    # theory §2.6: eigenvalue check quotes T_N = 120 s for the paper rope, zeta 4.46 %
    if isinstance(model, SLS) and model.AE_inf != 0.5:
        m120 = Kp(120.0) * (120.0 / TWO_PI) ** 2
        assert model.natural_period(m120) == pytest.approx(120.0, rel=1e-12)


def test_sls_is_a_one_arm_wiechert_to_round_off():
    for E0, Ei, tau in [(1.0, 0.5, 1.0), (30 * MBL, 13 * MBL, TAU), (2.0, 1e-3, 1e-2)]:
        s = SLS(E0A=E0, AE_inf=Ei, tau=tau)
        w = Wiechert(AE_inf=Ei, arms=[(E0 - Ei, tau)])
        t = tau * np.linspace(0, 100, 101)
        T = tau * SWEEP
        for name, arg in [("relaxation_modulus", t), ("creep_compliance", t),
                          ("storage_stiffness", T), ("loss_stiffness", T), ("damping_ratio", T)]:
            np.testing.assert_allclose(getattr(s, name)(arg), getattr(w, name)(arg), rtol=1e-13,
                                       atol=0, err_msg=name)
        m = sls_Kp(T, E0, Ei, tau) * (T / TWO_PI) ** 2
        np.testing.assert_allclose(s.natural_period(m), w.natural_period(m), rtol=1e-12)
        lam_w, c_w = w.retardation()
        assert lam_w[0] == pytest.approx(s.retardation_time, rel=1e-13)
        assert c_w[0] == pytest.approx(1 / Ei - 1 / E0, rel=1e-12)
        assert s.transient_time(0.01) == pytest.approx(w.transient_time(0.01), rel=1e-9)


@pytest.mark.parametrize("kwargs, msg", [
    (dict(E0A=1.0, AE_inf=1.0, tau=1.0), r"E0A must exceed AE_inf, got E0A=1.0 <= AE_inf=1.0"),
    (dict(E0A=1.0, AE_inf=2.0, tau=1.0), r"E0A must exceed AE_inf, got E0A=1.0 <= AE_inf=2.0"),
    (dict(E0A=1.0, AE_inf=0.5, tau=0.0), r"tau must be a positive finite number, got 0.0"),
    (dict(E0A=1.0, AE_inf=0.5, tau=-3.0), r"tau must be a positive finite number, got -3.0"),
    (dict(E0A=-1.0, AE_inf=0.5, tau=1.0), r"E0A must be a positive finite number, got -1.0"),
    (dict(E0A=1.0, AE_inf=0.0, tau=1.0), r"AE_inf must be a positive finite number, got 0.0"),
    (dict(E0A=float("nan"), AE_inf=0.5, tau=1.0), r"E0A must be a positive finite number, got nan"),
    (dict(E0A=1.0, AE_inf=0.5, tau=float("inf")), r"tau must be a positive finite number, got inf"),
    (dict(E0A="stiff", AE_inf=0.5, tau=1.0), r"E0A must be a positive number, got 'stiff'"),
])
def test_sls_invalid_parameters(kwargs, msg):
    with pytest.raises(ValueError, match=msg):
        SLS(**kwargs)


@pytest.mark.parametrize("AE_inf, arms, msg", [
    (1.0, [], r"arms must hold at least one \(EA_k, tau_k\) pair, got none"),
    (1.0, 5.0, r"arms must be a list of \(EA_k, tau_k\) pairs, got 5.0"),
    (1.0, [1.0, 2.0], r"arms must be a list of \(EA_k, tau_k\) pairs"),
    (1.0, [(1.0, 2.0, 3.0)], r"arm 1 must be a pair \(EA_1, tau_1\), got \(1.0, 2.0, 3.0\)"),
    (1.0, np.ones((2, 3)), r"arm 1 must be a pair"),
    (1.0, [(1.0, 1.0), (0.0, 1.0)], r"EA_2 must be a positive finite number, got 0.0"),
    (1.0, [(1.0, 1.0), (1.0, -2.0)], r"tau_2 must be a positive finite number, got -2.0"),
    (1.0, [(1.0, float("nan"))], r"tau_1 must be a positive finite number, got nan"),
    (-1.0, [(1.0, 1.0)], r"AE_inf must be a positive finite number, got -1.0"),
    (float("nan"), [(1.0, 1.0)], r"AE_inf must be a positive finite number, got nan"),
])
def test_wiechert_invalid_parameters(AE_inf, arms, msg):
    with pytest.raises(ValueError, match=msg):
        Wiechert(AE_inf=AE_inf, arms=arms)


def test_wiechert_accepts_an_array_of_arms():
    w = Wiechert(AE_inf=1.0, arms=np.array([[1.0, 2.0], [3.0, 4.0]]))
    assert w.arms == [(1.0, 2.0), (3.0, 4.0)] and w.E0A == 5.0


def test_invalid_method_arguments():
    m = sls_half()
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(ValueError, match=r"mass must be positive and finite"):
            m.natural_period(bad)
        with pytest.raises(ValueError, match=r"mass must be positive and finite"):
            wiechert3().natural_period([1.0, bad])
    with pytest.raises(ValueError, match=r"fraction must lie in \(0, 1\), got 1.5"):
        m.transient_time(1.5)
    with pytest.raises(ValueError, match=r"drive must be 'strain' or 'tension', got 'stress'"):
        m.block("r", drive="stress")


# ---- (b) IDAS integration of the blocks ----------------------------------------------------
MODELS = {"sls": sls_paper, "wiechert3": wiechert3}
EPS0 = 1e-2            # strain step [-], the blocks' nominal strain
SIG0 = 0.3 * MBL       # tension step [N]


def arm_taus(model):
    return [tk for _, tk in model.arms]


@pytest.mark.parametrize("key", MODELS)
def test_strain_step_gives_the_relaxation_modulus(key):
    model = MODELS[key]()
    dae = assemble([model.block("rope", drive="strain")])
    t = TAU * np.r_[0.0, np.logspace(-3, 2, 60)]
    r = simulate(dae, t, u={"rope.strain": EPS0}, rtol=RTOL, atol=ATOL)
    # states: z_k = eps0 (1 - exp(-t/tau_k)); tension = eps0 E(t), E from the formula here
    for k, tk in enumerate(arm_taus(model), start=1):
        assert tol_units(r[f"rope.z{k}"], EPS0 * (1 - np.exp(-t / tk)), RTOL, ATOL, EPS0) <= 5
    E_ref = w_E(t, model.AE_inf, model.arms)
    tension_unit = model.E0A * EPS0          # tension error scale of a strain error
    assert tol_units(r["rope.tension"] / tension_unit, EPS0 * E_ref / tension_unit,
                     RTOL, ATOL) <= 5
    np.testing.assert_allclose(r["rope.strain"], EPS0, rtol=0, atol=0)


@pytest.mark.parametrize("key", MODELS)
def test_tension_step_gives_the_creep_compliance(key):
    model = MODELS[key]()
    dae = assemble([model.block("rope", drive="tension")])
    assert dae.names["z"] == ("rope.eps",)
    t = TAU * np.r_[0.0, np.logspace(-3, 2, 60)]
    r = simulate(dae, t, u={"rope.tension": SIG0}, rtol=RTOL, atol=ATOL)
    J_ref = (sls_J(t, model.E0A, model.AE_inf, model.tau) if isinstance(model, SLS)
             else w_J_expm(t, W_INF, W_ARMS))
    assert tol_units(r["rope.eps"], SIG0 * J_ref, RTOL, ATOL, nominal=EPS0) <= 5
    assert r["rope.eps"][0] == pytest.approx(SIG0 / model.E0A, rel=1e-10)   # consistent start
    np.testing.assert_allclose(r["rope.tension"], SIG0, rtol=1e-8)


def _dissipation_meter(rope: Block, n_arms: int) -> Block:
    """State W [J/m or N]: dW/dt = sum_k EA_k tau_k (dz_k/dt)^2 = sum EA_k (eps - z_k)^2/tau_k."""
    W = sym("meter", "W")
    eps = rope.z["eps"]
    power = sum(rope.p[f"EA{k}"] * (eps - rope.x[f"z{k}"]) ** 2 / rope.p[f"tau{k}"]
                for k in range(1, n_arms + 1))
    return Block("meter", x={"W": W}, ode={"W": power}, values={"W": 0.0})


def _loop_integral(eps, T):
    """Closed-cycle integral of T d(eps) over the polygon of the points, from and back to (0, 0).

    The jumps of a stepped history are straight legs of slope E0A in the (eps, T) plane and
    the creep legs have constant T, so the trapezoid rule is exact on both.
    """
    e = np.r_[0.0, eps, 0.0]
    s = np.r_[0.0, T, 0.0]
    return float(np.sum(0.5 * (s[1:] + s[:-1]) * np.diff(e)))


@pytest.mark.parametrize("key", MODELS)
@pytest.mark.parametrize("hold", [150.0, 3.0], ids=["full-creep", "partial"])
def test_stepped_tension_hysteresis_area_is_the_dissipated_energy(key, hold):
    # rectangular pulse (theory §2.3): T = SIG0 for 0 <= t < hold*tau, then 0 until 300 tau
    model = MODELS[key]()
    rope = model.block("rope", drive="tension")
    dae = assemble([rope, _dissipation_meter(rope, model.n_arms)])
    t1 = hold * TAU
    t = np.r_[0.0, TAU * np.logspace(-3, np.log10(hold), 40)[:-1], t1,
              t1 + TAU * np.logspace(-3, np.log10(300.0 - hold), 40)]
    i = 40
    assert t[i] == t1
    u = np.where(t < t1, SIG0, 0.0)
    r = simulate(dae, t, u={"rope.tension": u}, rtol=RTOL, atol=ATOL)
    # the sample at t1 is after the unloading jump (held input 0 from t1 on); the loaded end
    # of the creep leg is its limit from the left, eps(t1-) = eps(t1+) + SIG0/E0A
    assert r["rope.tension"][i] == pytest.approx(0.0, abs=1e-6 * SIG0)
    eps = np.r_[r["rope.eps"][:i], r["rope.eps"][i] + SIG0 / model.E0A, r["rope.eps"][i:]]
    ten = np.r_[r["rope.tension"][:i], SIG0, r["rope.tension"][i:]]
    area = _loop_integral(eps, ten)
    J = (lambda s: sls_J(s, model.E0A, model.AE_inf, model.tau)) if isinstance(model, SLS) \
        else (lambda s: w_J_expm(s, W_INF, W_ARMS)[0])
    # work in = sigma0 (eps(t1-) - eps(0+)) on the creep leg; the two elastic legs cancel and
    # the stored energy is 0 at both ends, so dissipated = sigma0^2 (J(t1) - J(0))
    area_ref = SIG0**2 * (float(J(t1)) - 1 / model.E0A)
    if hold == 150.0:                                               # theory §2.3 closed form
        assert area_ref == pytest.approx(SIG0**2 * (1 / model.AE_inf - 1 / model.E0A), rel=1e-12)
    energy_unit = SIG0 * (ATOL * EPS0 + RTOL * SIG0 / model.AE_inf)  # SIG0 x a strain tolerance
    assert abs(area - area_ref) / energy_unit <= 5
    # the dashpot-power meter is a pure quadrature: IDAS bounds its local error per step only,
    # and its global error is the sum over the run's ~400-900 steps (measured <= 20 rtol)
    W = r["meter.W"][-1]
    assert W == pytest.approx(area_ref, rel=100 * RTOL)
    assert W == pytest.approx(area, rel=100 * RTOL)
    assert abs(r["rope.eps"][-1]) <= 1e-6 * SIG0 / model.E0A        # cycle closed (recovered)


def _sine_run(model, period, cycles_fit=1, n_fit=400):
    """Strain eps_a sin(2 pi t/T) from a relaxed start; tension on the last cycle after the
    transients (exp(-t/tau_max) < 1e-13) have died out."""
    amp, Tp = sym("drive", "amp"), sym("drive", "period")
    drive = Block("drive", p={"amp": amp, "period": Tp}, values={"amp": EPS0, "period": period})
    rope = model.block("rope", drive="strain", signal=amp * ca.sin(TWO_PI * time() / Tp))
    dae = assemble([drive, rope])
    t_settle = period * math.ceil(30 * max(arm_taus(model)) / period)
    t_fit = t_settle + np.linspace(0.0, cycles_fit * period, n_fit + 1)
    t = np.r_[0.0, t_fit]
    r = simulate(dae, t, rtol=RTOL, atol=ATOL)
    return t[1:], r["rope.tension"][1:]


@pytest.mark.parametrize("key", MODELS)
@pytest.mark.parametrize("x", [0.3, 1.0, TWO_PI, 20.0])
def test_sinusoidal_strain_gives_storage_and_loss_stiffness(key, x):
    model = MODELS[key]()
    period = x * TAU
    t, ten = _sine_run(model, period)
    w = TWO_PI / period
    A = np.c_[EPS0 * np.sin(w * t), EPS0 * np.cos(w * t)]
    (Kp_fit, Kpp_fit), *_ = np.linalg.lstsq(A[:-1], ten[:-1], rcond=None)   # one full cycle
    Kp, Kpp = w_Kp_Kpp(np.array([period]), model.AE_inf, model.arms)
    unit = model.E0A * (ATOL + RTOL)                     # stiffness error of a tolerance-sized z error
    assert abs(Kp_fit - Kp[0]) / unit <= 5
    assert abs(Kpp_fit - Kpp[0]) / unit <= 5


def test_symbolic_storage_and_loss_stiffness_are_the_complex_modulus():
    # Eqs 12-13 in CasADi (material.storage_/loss_stiffness_sym) against the numpy complex
    # modulus AE_inf + sum EA_k i w tau_k / (1 + i w tau_k), and both against the SLS closed
    # form of Eq 13 written here: K'' = (E0A - AE_inf) 2 pi (T/tau) / (4 pi^2 + (T/tau)^2)
    rng = np.random.default_rng(7)
    EA, tau = rng.uniform(0.1, 2.0, 3), rng.uniform(5.0, 500.0, 3)
    for T in rng.uniform(1.0, 3000.0, 8):
        K = complex_modulus(2 * np.pi / T, 1.5, list(zip(EA, tau)))
        assert float(storage_stiffness_sym(T, 1.5, list(EA), list(tau))) == pytest.approx(K.real, rel=1e-13)
        assert float(loss_stiffness_sym(T, list(EA), list(tau))) == pytest.approx(K.imag, rel=1e-13)
        x = T / tau[0]
        assert float(loss_stiffness_sym(T, [EA[0]], [tau[0]])) == pytest.approx(
            EA[0] * 2 * np.pi * x / (4 * np.pi ** 2 + x * x), rel=1e-13)
