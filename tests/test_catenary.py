"""Catenary solver against closed forms, symmetries, finite differences and a property test."""

import numpy as np
import pytest

from symmoor.catenary import CatenaryError, solve_line, solve_segment, solve_segments
from symmoor.errors import SymmoorError

RTOL = 1e-9


def _classic_suspended(H, Va, L, w, EA):
    """Irvine's elastic catenary in its textbook sinh/cosh form (Cable Structures, eq 2.26-2.27).

    H horizontal tension, Va vertical tension at the lower end; returns (X, Z, Vf).
    """
    Vf = Va + w * L
    X = H / w * (np.arcsinh(Vf / H) - np.arcsinh(Va / H)) + H * L / EA
    Z = H / w * (np.sqrt(1 + (Vf / H) ** 2) - np.sqrt(1 + (Va / H) ** 2)) + (Va * L + w * L * L / 2) / EA
    return X, Z, Vf


def test_inextensible_catenary_identity():
    # Inextensible catenary: sqrt(L^2 - Z^2) = (2H/w) sinh(w X / (2H)) (classical closed form,
    # e.g. Irvine 1981 eq 1.16); EA huge makes the elastic terms ~1e-16 relative.
    L, w, EA = 1500.0, 1200.0, 1e22
    for X, Z in [(1100.0, 1000.0), (1300.0, 700.0), (400.0, 1440.0)]:
        r = solve_segment(X, Z, L, EA, w)
        assert r.grounded_length == 0.0
        H = r.H_fairlead
        assert np.sqrt(L * L - Z * Z) == pytest.approx(2 * H / w * np.sinh(w * X / (2 * H)), rel=1e-9)
        # vertical balance: the fairlead carries the anchor's vertical force plus the weight
        assert r.V_fairlead - r.V_anchor == pytest.approx(w * L, rel=1e-12)


def test_suspended_matches_textbook_form():
    # forward: choose H, Va and compute the geometry from the textbook form; the solver must
    # recover H and Vf (independent formula, not the divided-difference form of the code)
    for H, Va, L, w, EA in [(2e6, 5e5, 2000.0, 1500.0, 1.2e9), (3e5, 1e3, 800.0, 300.0, 3e8),
                            (5e6, 2e6, 3000.0, 100.0, 2e8)]:
        X, Z, Vf = _classic_suspended(H, Va, L, w, EA)
        r = solve_segment(X, Z, L, EA, w)
        assert r.H_fairlead == pytest.approx(H, rel=RTOL)
        assert r.V_fairlead == pytest.approx(Vf, rel=RTOL)
        assert r.V_anchor == pytest.approx(Va, rel=1e-8)
        assert r.H_anchor == pytest.approx(H, rel=RTOL)


@pytest.mark.parametrize("w", [0.0, 1e-9, -1e-9])
def test_taut_straight_elastic_line(w):
    # weightless line: straight, T = EA (C/L - 1), H = T X/C, V = T Z/C (Hooke's law)
    L, EA, X, Z = 1000.0, 2e8, 800.0, 640.0
    C = np.hypot(X, Z)
    T = EA * (C / L - 1.0)
    r = solve_segment(X, Z, L, EA, w)
    assert r.tension == pytest.approx(T, rel=1e-8)
    assert r.H_fairlead == pytest.approx(T * X / C, rel=1e-8)
    assert r.V_fairlead == pytest.approx(T * Z / C, rel=1e-8)


def _grounded_forward(H, V, L, w, EA, cb):
    """Jonkman (NREL/TP-500-41958, eqs 4-9 and 4-10): seabed contact with friction."""
    LB = L - V / w
    X = LB + H / w * np.arcsinh(V / H) + H * L / EA
    x0 = LB - H / (cb * w) if cb > 0 else -np.inf
    if cb > 0:
        X += cb * w / (2 * EA) * (-LB * LB + (x0 * max(x0, 0.0)))
    Z = H / w * (np.sqrt(1 + (V / H) ** 2) - 1) + V * V / (2 * EA * w)
    return X, Z, LB, max(H - cb * w * LB, 0.0)


@pytest.mark.parametrize("cb", [0.0, 0.05, 1.0])
def test_line_resting_on_seabed(cb):
    L, w, EA = 1000.0, 1000.0, 1e9
    H, V = 1.2e5, 3e5                     # V < w L: 700 m of the line on the seabed
    X, Z, LB, Ha = _grounded_forward(H, V, L, w, EA, cb)
    r = solve_segment(X, Z, L, EA, w, cb=cb)
    assert r.H_fairlead == pytest.approx(H, rel=RTOL)
    assert r.V_fairlead == pytest.approx(V, rel=RTOL)
    assert r.grounded_length == pytest.approx(LB, rel=RTOL)
    assert r.V_anchor == 0.0
    assert r.H_anchor == pytest.approx(Ha, rel=RTOL, abs=1e-6 * H)
    if cb == 1.0:                         # friction capacity 7e5 N > H: anchor slack
        assert r.H_anchor == 0.0


def test_solved_from_either_end():
    # swap the ends and flip z: a line of weight w hanging between two points equals a line of
    # weight -w (buoyant) with the segments reversed; H is common, the vertical forces swap.
    segs = [dict(length=300.0, w=2500.0, EA=1.3e9), dict(length=2000.0, w=120.0, EA=2.2e8),
            dict(length=150.0, w=2500.0, EA=1.3e9)]
    X, Z = 1850.0, 1600.0
    a = solve_line(segs, X, Z)
    assert a.V_anchor > 0
    flipped = [dict(s, w=-s["w"]) for s in reversed(segs)]
    b = solve_line(flipped, X, Z)
    assert b.H_fairlead == pytest.approx(a.H_fairlead, rel=RTOL)
    assert b.V_fairlead == pytest.approx(a.V_anchor, rel=1e-8)
    assert b.V_anchor == pytest.approx(a.V_fairlead, rel=1e-8)
    assert np.allclose(b.joint_tensions[::-1], a.joint_tensions, rtol=1e-8)


def test_multi_segment_equals_single_uniform():
    # a line split into identical pieces is the same line
    one = solve_segment(1800.0, 1500.0, 2500.0, 1e9, 800.0)
    three = solve_line([dict(length=1000.0, w=800.0, EA=1e9), dict(length=700.0, w=800.0, EA=1e9),
                        dict(length=800.0, w=800.0, EA=1e9)], 1800.0, 1500.0)
    assert three.H_fairlead == pytest.approx(one.H_fairlead, rel=RTOL)
    assert three.V_fairlead == pytest.approx(one.V_fairlead, rel=RTOL)


def test_profile_ends_at_fairlead_and_joint_balance():
    segs = [dict(length=400.0, w=2700.0, EA=1.4e9), dict(length=1500.0, w=130.0, EA=2.3e8),
            dict(length=180.0, w=2700.0, EA=1.4e9)]
    r = solve_line(segs, 1750.0, 900.0)          # touchdown in the anchor chain
    assert r.grounded_length > 0
    s, x, z = r.profile
    assert x[-1] == pytest.approx(1750.0, rel=1e-9) and z[-1] == pytest.approx(900.0, rel=1e-9)
    assert np.all(z >= -1e-9)
    # vertical balance over the suspended part: V_fairlead = sum of suspended weights
    susp = np.array([1500.0 * 130.0 + 180.0 * 2700.0, 0.0]).sum() + (400.0 - r.grounded_length) * 2700.0
    assert r.V_fairlead == pytest.approx(susp, rel=1e-10)


@pytest.mark.parametrize("case", [(1750.0, 900.0, 0.0), (1200.0, 1500.0, 0.0), (1750.0, 900.0, 0.4)])
def test_stiffness_vs_central_differences(case):
    X, Z, cb = case
    segs = [dict(length=400.0, w=2700.0, EA=1.4e9), dict(length=1500.0, w=130.0, EA=2.3e8),
            dict(length=180.0, w=2700.0, EA=1.4e9)]
    K = solve_line(segs, X, Z, cb=cb).stiffness
    d = 1e-3
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p, m = solve_line(segs, X + dx, Z + dz, cb=cb), solve_line(segs, X - dx, Z - dz, cb=cb)
        fd[0, j] = (p.H_fairlead - m.H_fairlead) / (2 * d)
        fd[1, j] = (p.V_fairlead - m.V_fairlead) / (2 * d)
    assert np.allclose(K, fd, rtol=1e-5, atol=1e-6 * np.abs(K).max())


def test_nearly_vertical_and_vertical():
    L, w, EA = 1000.0, 1000.0, 1e9
    Z = 1001.0                                # self-weight stretch alone is w L^2 / (2 EA) = 0.5 m
    r = solve_segment(0.0, Z, L, EA, w)       # hanging straight down, fully suspended
    # vertical elastic bar under its own weight: Z = L + (V L - w L^2/2)/EA
    assert r.V_fairlead == pytest.approx((Z - L) * EA / L + w * L / 2, rel=1e-7)
    assert r.H_fairlead < 1e-3 * r.V_fairlead
    r2 = solve_segment(1e-3, Z, L, EA, w)
    assert r2.V_fairlead == pytest.approx(r.V_fairlead, rel=1e-5)


@pytest.mark.parametrize("args, field", [
    ((100.0, -1.0, 500.0, 1e9, 100.0), "below the seabed"),
    ((100.0, 50.0, -500.0, 1e9, 100.0), "length"),
    ((100.0, 50.0, 500.0, 0.0, 100.0), "EA"),
    ((300.0, 300.0, 500.0, 1e9, 0.0), "span_x=300"),        # weightless and slack
    ((900.0, 100.0, 500.0, 1e7, 100.0), "strain"),          # 81 % strain needed
])
def test_errors_name_the_input(args, field):
    with pytest.raises(CatenaryError, match=field) as info:
        solve_segment(*args)
    assert isinstance(info.value, SymmoorError) and isinstance(info.value, ValueError)


def _quadrature_extent(H, Vf, L, w, EA, cb, n=400):
    """Independent check: integrate dx/ds = H/T + H/EA, dz/ds = V/T + V/EA along the line by
    Gauss-Legendre quadrature (per segment, from the fairlead down), plus the seabed stretch."""
    t, wt = np.polynomial.legendre.leggauss(n)
    t, wt = 0.5 * (t + 1), 0.5 * wt
    X = np.zeros_like(H)
    Z = np.zeros_like(H)
    Vt = Vf.copy()
    ground = np.zeros(H.shape, bool)
    Tg = H.copy()
    for i in range(L.shape[0] - 1, -1, -1):
        Vb = Vt - w[i] * L[i]
        td = ~ground & (Vb < 0) & (w[i] > 0)
        Ls = np.where(ground, 0.0, np.where(td, np.maximum(Vt, 0) / np.where(w[i] > 0, w[i], 1), L[i]))
        s = Ls[:, None] * t                                   # distance below the segment top
        Vs = Vt[:, None] - w[i][:, None] * s
        T = np.hypot(H[:, None], Vs)
        X += Ls * ((H[:, None] / T + H[:, None] / EA[i][:, None]) * wt).sum(1)
        Z += Ls * ((Vs / T + Vs / EA[i][:, None]) * wt).sum(1)
        g = ground | td
        lg = np.where(g, L[i] - Ls, 0.0)
        u = lg[:, None] * t
        Tu = np.maximum(Tg[:, None] - cb * w[i][:, None] * u, 0.0)
        X += np.where(g, lg + lg * ((Tu / EA[i][:, None]) * wt).sum(1), 0.0)
        Tg = np.where(g, np.maximum(Tg - cb * w[i] * lg, 0.0), Tg)
        ground = g
        Vt = Vb
    return X, Z


@pytest.mark.parametrize("cb", [0.0, 0.3])
def test_property_random_lines(cb):
    # >= 10^4 random valid lines (chain-like, polyester-like, 1 and 3 segments, suspended and
    # grounded), seed fixed: zero failures; geometry by independent quadrature and force
    # balance to 1e-9 relative.
    rng = np.random.default_rng(20100603)
    n = 6000
    nseg = 3
    kind = rng.integers(0, 3, n)          # 0 chain, 1 polyester, 2 chain-polyester-chain
    Ltot = rng.uniform(300.0, 4000.0, n)
    frac = np.where(kind[None] == 2, np.array([[0.1], [0.8], [0.1]]), np.array([[0.3], [0.4], [0.3]]))
    L = frac * Ltot
    wc, wp = rng.uniform(500.0, 4000.0, n), rng.uniform(20.0, 300.0, n)
    EAc, EAp = rng.uniform(5e8, 2e9, n), rng.uniform(5e7, 5e8, n)
    w = np.where(kind == 0, wc, wp)[None].repeat(3, 0)
    EA = np.where(kind == 0, EAc, EAp)[None].repeat(3, 0)
    w[[0, 2]] = np.where(kind == 2, wc, w[[0, 2]])
    EA[[0, 2]] = np.where(kind == 2, EAc, EA[[0, 2]])
    Z = rng.uniform(0.05, 0.9, n) * Ltot
    lo, hi = Ltot - Z, np.sqrt(Ltot ** 2 - Z ** 2) * 1.003
    u = np.where(rng.random(n) < 0.5, rng.uniform(0.03, 1.0, n), rng.uniform(0.97, 1.0, n))
    X = lo + u * (hi - lo)
    sol = solve_segments(X, Z, L, EA, w, cb=cb)
    assert sol.converged.all()
    assert (sol.grounded_length > 0).sum() > 1000 and (sol.grounded_length == 0).sum() > 1000
    Xq, Zq = _quadrature_extent(sol.H_fairlead, sol.V_fairlead, L, w, EA, cb)
    assert np.max(np.abs(Xq - X) / Ltot) < 1e-9
    assert np.max(np.abs(Zq - Z) / Ltot) < 1e-9
    # vertical balance: fairlead = anchor + weight of the suspended length (all w > 0 here)
    Wsus = np.zeros(n)
    rest = sol.grounded_length.copy()
    for i in range(nseg):                 # the grounded length sits at the anchor end
        g = np.minimum(rest, L[i])
        Wsus += w[i] * (L[i] - g)
        rest -= g
    Vscale = np.hypot(sol.H_fairlead, sol.V_fairlead)
    assert np.max(np.abs(sol.V_fairlead - sol.V_anchor - Wsus) / Vscale) < 1e-9
    # horizontal balance: friction takes min(H, cb * weight on the seabed)
    Wg = np.zeros(n)
    rest = sol.grounded_length.copy()
    for i in range(nseg):
        g = np.minimum(rest, L[i])
        Wg += w[i] * g
        rest -= g
    Hexp = np.maximum(sol.H_fairlead - cb * Wg, 0.0)
    assert np.max(np.abs(sol.H_anchor - Hexp) / Vscale) < 1e-9


def test_single_segment_vectorised_equals_scalar():
    X = np.array([900.0, 1500.0])
    Z = np.array([200.0, 600.0])
    sol = solve_segments(X, Z, 1000.0 + np.array([0.0, 700.0]), 1e9, 1000.0)
    for i in range(2):
        r = solve_segment(X[i], Z[i], [1000.0, 1700.0][i], 1e9, 1000.0)
        assert sol.H_fairlead[i] == pytest.approx(r.H_fairlead, rel=1e-12)
        assert np.allclose(sol.stiffness[i], r.stiffness, rtol=1e-10)
