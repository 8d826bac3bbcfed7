"""A buoy next to a clump weight on a sloped seabed with friction: the spans between the last
friction-held vertical tent over the buoy and the arch leaving the seabed at the clump that the
solver used to reach (849.6 to 854.7 m here, refused before) are arches over the buoy whose
fairlead forces are those of a friction-held tent (the fold, docs/catenary.md, "Tents, arches
and the fold"). They are equilibria of the model with fully mobilised friction.

The line is one of 360 seeded clump/buoy lines on +-3 deg with cb = 1 (the sampling of
``tests/test_catenary_sweep.py::_clump_lift_cases`` with a slope) that Newton could not solve.

References independent of the solver: the test shoots each solution from the fairlead with its
own quadrature (``scipy.integrate.quad``) and the friction rule (tension falling toward the anchor
by w (sin a + cb cos a) per metre where it is positive, zero-tension chain held by friction up to
cb w cos a per metre), from the returned fairlead forces and the arch's horizontal tension, and
checks: the arch's anchor-side end (at the clump) on the seabed, the clump's seabed reaction
(normal >= 0, friction <= cb * normal), the span, the balance of all forces on the line, and that
the seabed run's material moves toward the fairlead as the fairlead moves out (the direction the
fully mobilised friction assumes)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from symmoor.catenary import PointBody, solve_line
from symmoor.catenary_scalar import Line, profile, solve

L = [192.96690814205382, 26.637671949999348, 702.329419514826]
W = [457.7406139842643, 342.3741887492855, 395.0626855136094]
EA = [1460015837.4765148] * 3
P = [85621.80022089797, -69745.71752153104]
SLOPE, CB = -1.3968504929924352, 1.0
X0, Z0 = 852.8078808586716, 72.4933501565852
A = math.radians(SLOPE)
CA, SA, TA = math.cos(A), math.sin(A), math.tan(A)
HB = Z0 - X0 * TA        # fairlead height above the seabed (93.3 m)
LT = sum(L)
TENT_END, ARCH_START = 849.6410, 854.720     # measured ends of the fold at this fairlead height
LINE = Line(L, W, EA, P, CB, 0.0, SLOPE)


def _Z(X):
    return HB + X * TA


def _susp(H, Vtop, l, w, EA_):
    """(dx, dz) of a suspended piece of unstretched length l, vertical tension Vtop at its top,
    by quadrature of dx/ds = H/T + H/EA, dz/ds = V/T + V/EA."""
    def V(s):
        return Vtop - w * (l - s)
    dx = quad(lambda s: H / math.hypot(H, V(s)) + H / EA_, 0.0, l, epsabs=0.0, epsrel=1e-13, limit=200)[0]
    dz = quad(lambda s: V(s) / math.hypot(H, V(s)) + V(s) / EA_, 0.0, l, epsabs=0.0, epsrel=1e-13,
              limit=200)[0]
    return dx, dz


def _shoot(sol):
    """The test's own configuration from the fairlead forces (H, V) and the arch's horizontal
    tension Ha: hang to the tangent touchdown in segment 3, the seabed run with fully mobilised
    friction down to tension Ha / cos a, the arch over the buoy down to the clump, segment 1 lying
    unstretched with zero tension. Returns the pieces' extents and forces."""
    H, V = sol.H, sol.V
    Ha = next(p for p in sol.pieces if p[0] == "susp")[3]
    r3 = W[2] * (SA + CB * CA)
    Ls = (V - H * TA) / W[2]                       # hang: V falls to H tan a at the touchdown
    xh, zh = _susp(H, V, Ls, W[2], EA[2])
    lb = (H - Ha) / (CA * r3)                      # seabed run from H / cos a down to Ha / cos a
    Tt = H / CA
    Db = lb + (Tt * lb - 0.5 * r3 * lb * lb) / EA[2]
    l3 = L[2] - Ls - lb                            # the arch's part of segment 3
    Vtop = Ha * TA                                 # tangent at its fairlead-side end
    x3, z3 = _susp(Ha, Vtop, l3, W[2], EA[2])
    Vbuoy = Vtop - W[2] * l3 - P[1]                # below the buoy
    x2, z2 = _susp(Ha, Vbuoy, L[1], W[1], EA[1])
    Vc = Vbuoy - W[1] * L[1]                       # the line's pull up on the clump
    xa, za = x3 + x2, z3 + z2                      # the arch, from the clump to its seabed end
    X = L[0] * CA + xa + Db * CA + xh
    Z = L[0] * SA + za + Db * SA + zh
    # the clump: weight P0, pull (Ha, Vc) of the arch, zero tension below; seabed normal N along
    # n = (-sin a, cos a), friction f along e = (cos a, sin a)
    N = Ha * SA + (P[0] - Vc) * CA
    f = -Ha * CA + (P[0] - Vc) * SA
    return dict(X=X, Z=Z, rise=za - TA * xa, Ha=Ha, Vc=Vc, N=N, f=f, lb=lb, Ls=Ls, l3=l3)


def _solve(X):
    return solve(LINE, X, _Z(X))


SPANS = np.linspace(TENT_END + 0.005, ARCH_START - 0.005, 9)


def test_fold_spans_solve_as_equilibria():
    items = [{"length": L[0], "w": W[0], "EA": EA[0]}, PointBody(P[0]),
             {"length": L[1], "w": W[1], "EA": EA[1]}, PointBody(P[1]),
             {"length": L[2], "w": W[2], "EA": EA[2]}]
    r = solve_line(items, X0, Z0, CB, seabed_slope_deg=SLOPE, n_points=2)   # refused before
    assert r.branch == "touchdown, lifted arch"
    for X in SPANS:
        sol = _solve(X)
        assert sol.branch == "touchdown, lifted arch"
        sh = _shoot(sol)
        assert math.hypot(sh["X"] - X, sh["Z"] - _Z(X)) < 1e-9 * LT, X       # closure
        assert abs(sh["rise"]) < 1e-9 * LT                                    # arch ends on the seabed
        assert 0.0 < sh["Ha"] < 900.0 and sh["l3"] > 0.0       # the arch starts from Ha -> 0
        assert 0.0 < sh["Vc"] < P[0]                                          # the clump partly rests
        assert sh["N"] > 0.0 and abs(sh["f"]) <= CB * sh["N"]                 # friction within its limit
        assert sol.H_A == 0.0 and sol.V_A == 0.0                              # held with zero tension
        # the tension at the arch's seabed end is positive, so a tent is not what lies there
        assert sol.H > sh["Ha"] > 0.0


def test_friction_within_its_limit_and_force_balance():
    """Per metre of every lying piece the friction (tension change minus the slope's share of the
    weight) is at most cb times the normal force and points toward the anchor where the line is
    taut; all the forces on the line sum to zero (anchor, fairlead, weights, point bodies, seabed
    normal forces and friction of the test's configuration, the clump's reaction from its own
    balance)."""
    for X in SPANS[::2]:
        sol = _solve(X)
        for p in sol.pieces:
            if p[0] == "bed":                                  # ("bed", j, l, T at top, rate)
                _, j, l, T, rate = p
                fr = rate - W[j] * SA                         # friction per metre, toward the anchor
                assert abs(fr) <= CB * W[j] * CA * (1.0 + 1e-12)
                if T - rate * l > 0.0:                        # taut all along: fully mobilised
                    assert fr == pytest.approx(CB * W[2] * CA, rel=1e-12)
        sh = _shoot(sol)
        e, n = (CA, SA), (-SA, CA)
        # seabed run: normal w l cos a, friction cb w l cos a toward the anchor (-e); segment 1
        # lying with zero tension: normal w l cos a, friction holding it, w l sin a along e
        Nb, Fb = W[2] * sh["lb"] * CA, -CB * W[2] * sh["lb"] * CA
        N1, F1 = W[0] * L[0] * CA, W[0] * L[0] * SA
        assert abs(F1) <= CB * N1
        weight = sum(w * l for w, l in zip(W, L)) + sum(P)
        Fx = sol.H - sol.H_A + (Nb + N1 + sh["N"]) * n[0] + (Fb + F1 + sh["f"]) * e[0]
        Fz = sol.V - sol.V_A - weight + (Nb + N1 + sh["N"]) * n[1] + (Fb + F1 + sh["f"]) * e[1]
        assert math.hypot(Fx, Fz) < 1e-9 * weight, (X, Fx, Fz)


def test_continuous_across_both_ends_of_the_fold():
    """Forces continuous from the last tent into the fold and from the fold into the arches the
    solver reached before: no step larger than the local stiffness times the step."""
    for lo, hi, n in ((TENT_END - 0.02, TENT_END + 0.02, 21), (ARCH_START - 0.06, ARCH_START + 0.06, 13)):
        Xs = np.linspace(lo, hi, n)
        sols = [_solve(X) for X in Xs]
        names = {s.branch for s in sols}
        assert names == {"touchdown, lifted tent", "touchdown, lifted arch"} if lo < TENT_END else \
            names == {"touchdown, lifted arch"}
        kmax = max(abs(k) for s in sols for row in s.K for k in row) * math.hypot(1.0, TA)
        dX = Xs[1] - Xs[0]
        for a, b in zip(sols, sols[1:]):
            assert math.hypot(b.H - a.H, b.V - a.V) <= 1.5 * kmax * dX, (a.branch, b.branch)
    # the tent's end: its foot tension reaches zero where the fold's arch has Ha -> 0
    a, b = _solve(TENT_END - 2e-4), _solve(TENT_END + 2e-4)
    assert a.branch.endswith("tent") and b.branch.endswith("arch")
    assert math.hypot(b.H - a.H, b.V - a.V) < 20.0 * 4e-4 * 2e4            # K_HH of the tent ~ 1.5e4 N/m
    assert next(p for p in b.pieces if p[0] == "susp")[3] < 0.1            # Ha of the arch, N


@pytest.mark.parametrize("X", [850.2, 851.5, 852.8, 853.9, 854.4])
def test_stiffness_matches_central_differences(X):
    sol = _solve(X)
    K = np.array(sol.K)
    h = 1e-4
    fd = np.zeros((2, 2))
    for c, (dx, dz) in enumerate(((h, 0.0), (0.0, h))):
        a = solve(LINE, X + dx, _Z(X) + dz)
        b = solve(LINE, X - dx, _Z(X) - dz)
        fd[:, c] = [(a.H - b.H) / (2 * h), (a.V - b.V) / (2 * h)]
    assert np.all(np.isfinite(K))
    assert np.abs(K - fd).max() <= 1e-5 * np.abs(fd).max()


def test_seabed_run_moves_toward_the_fairlead():
    """Along the fold, the material of the fairlead's seabed run (and the arch's seabed end) moves
    toward the fairlead as the fairlead moves out: the impending motion that fully mobilised
    friction toward the anchor assumes (MoorPy's and symmoor's rule)."""
    for X in (850.0, 852.0, 854.0):
        pts = []
        for Xi in (X, X + 0.01):
            sol = _solve(Xi)
            sh = _shoot(sol)
            (s, x, _), _, _ = profile(LINE, sol, Xi, _Z(Xi), n_points=4000)
            s_mid = LT - sh["Ls"] - 0.5 * sh["lb"]               # a material point of the seabed run
            pts.append(float(np.interp(s_mid, s, x)))
        assert pts[1] - pts[0] > 1e-4                             # moved toward the fairlead
