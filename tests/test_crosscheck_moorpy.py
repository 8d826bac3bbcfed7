"""Cross-check of the single-segment catenary against NREL's MoorPy (``moorpy.Catenary.catenary``).

Run with ``pip install moorpy`` then ``python -m pytest -m crosscheck``. The tests are excluded
from the default run (``-m 'not studies and not crosscheck'`` in pyproject.toml) and they FAIL,
not skip, when MoorPy is missing: ``moorpy`` is imported inside each test body, not at module
level, so that the default run (which deselects them) still collects this file without it.

MoorPy's conventions (moorpy 1.3.0, ``Catenary.py``): ``catenary(XF, ZF, L, EA, W, CB=0, ...,
Tol=1e-6)`` returns ``(FxA, FzA, FxB, FzB, info)``, the forces of the line on its end A (the
anchor) and end B (the fairlead), horizontal positive from A to B and vertical positive up. So
``FxA = H_anchor``, ``FzA = V_anchor``, ``FxB = -H_fairlead``, ``FzB = -V_fairlead`` in
symmoor's convention (fairlead tension pulling toward the anchor and down). ``CB >= 0`` is the
seabed friction coefficient with end A on the seabed, as in symmoor; ``info["LBot"]`` is the
unstretched length on the seabed and ``info["ProfileType"]`` is 1 (fully suspended), 2
(grounded, anchor tension > 0) or 3 (grounded, friction takes all the tension before the
anchor). ``Tol`` is an absolute error on the fairlead position [m], not on the forces.

Tolerance: MoorPy stops once its position residual is below ``Tol`` (1e-6 m by default, used
here as shipped), so its forces are within about ``|K| Tol`` of the exact solution, ``K`` the
fairlead stiffness matrix [N/m]; symmoor converges to 1e-12 of the line length. Each force is
compared with ``|dF| <= 10 |K|_2 Tol + 1e-9 T`` (``T`` the fairlead tension); over these cases the
bound is 7e-9 to 5e-7 of ``T``. Measured (moorpy 1.3.0): the largest difference is 1.2e-10 T
(a slack polyester line), everything else at or near round-off; see docs/catenary.md.
"""

import math

import numpy as np
import pytest

from symmoor.catenary import solve_segment

pytestmark = pytest.mark.crosscheck

#: MoorPy's default position tolerance [m]
TOL_MOORPY = 1e-6
#: round-off floor of the comparison, relative to the fairlead tension [-]
RTOL_FLOOR = 1e-9

DEPTH = 2194.6                                   # water depth of the paper case [m]
CHAIN = {"EA": 1.38e9, "w": 2740.0}              # 127 mm studless chain
POLY = {"EA": 13 * 17.466e6, "w": 130.0}         # 254 mm polyester, static stiffness 13 MBL

# (id, material, span_x [m], span_z [m], length [m], cb [-], expected MoorPy ProfileType)
CASES = [
    ("chain-grounded", CHAIN, 800.0, DEPTH, 2600.0, 0.0, 2),
    ("chain-grounded-cb0.5", CHAIN, 800.0, DEPTH, 2600.0, 0.5, 2),
    ("chain-grounded-cb1-anchor0", CHAIN, 800.0, DEPTH, 2600.0, 1.0, 3),
    ("chain-grounded-long", CHAIN, 1600.0, DEPTH, 3000.0, 0.0, 2),
    ("chain-grounded-long-cb1", CHAIN, 1600.0, DEPTH, 3000.0, 1.0, 2),
    ("chain-grounded-1100m-cb0.5-anchor0", CHAIN, 2000.0, DEPTH, 3600.0, 0.5, 3),
    ("chain-near-vertical", CHAIN, 100.0, DEPTH, 2230.0, 0.0, 2),
    ("chain-suspended", CHAIN, 1200.0, DEPTH, 2600.0, 0.0, 1),
    ("chain-suspended-cb-unused", CHAIN, 2000.0, DEPTH, 3000.0, 0.5, 1),
    ("chain-suspended-steep", CHAIN, 1000.0, DEPTH, 2420.0, 0.0, 1),
    ("chain-taut-4.7pct", CHAIN, 1600.0, DEPTH, 2600.0, 0.0, 1),
    ("chain-shallow-mostly-grounded", CHAIN, 850.0, 200.0, 1000.0, 0.0, 2),
    ("chain-shallow-mostly-grounded-cb1", CHAIN, 850.0, 200.0, 1000.0, 1.0, 3),
    ("chain-shallow-tight", CHAIN, 970.0, 200.0, 1000.0, 0.0, 2),
    ("poly-grounded", POLY, 800.0, DEPTH, 2600.0, 0.0, 2),
    ("poly-grounded-cb0.5", POLY, 800.0, DEPTH, 2600.0, 0.5, 2),
    ("poly-grounded-cb1-anchor0", POLY, 800.0, DEPTH, 2600.0, 1.0, 3),
    ("poly-grounded-long-cb0.6", POLY, 1600.0, DEPTH, 3000.0, 0.6, 2),
    ("poly-grounded-longest-cb1", POLY, 2400.0, DEPTH, 3600.0, 1.0, 2),
    ("poly-suspended-slack", POLY, 1200.0, DEPTH, 2600.0, 0.0, 1),
    ("poly-suspended", POLY, 2000.0, DEPTH, 3000.0, 0.0, 1),
    ("poly-taut-leg", POLY, 1200.0, DEPTH, 2480.0, 0.0, 1),
    ("poly-taut-4.5pct", POLY, 1600.0, DEPTH, 2600.0, 0.0, 1),
]

QUANTITIES = ("H_fairlead", "V_fairlead", "H_anchor", "V_anchor")


def _compare(mat, X, Z, L, cb):
    """Both solutions and the allowed force difference [N] for one case."""
    from moorpy.Catenary import catenary             # no importorskip: fail if MoorPy is missing

    r = solve_segment(X, Z, L, mat["EA"], mat["w"], cb)
    fAH, fAV, fBH, fBV, info = catenary(X, Z, L, mat["EA"], mat["w"], CB=cb, Tol=TOL_MOORPY)
    ours = np.array([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor])
    theirs = np.array([-fBH, -fBV, fAH, fAV], dtype=float)
    T = float(np.hypot(r.H_fairlead, r.V_fairlead))
    bound = 10.0 * np.linalg.norm(r.stiffness, 2) * TOL_MOORPY + RTOL_FLOOR * T
    return r, info, ours, theirs, T, bound


@pytest.mark.parametrize("name, mat, X, Z, L, cb, profile", CASES, ids=[c[0] for c in CASES])
def test_forces_match_moorpy(name, mat, X, Z, L, cb, profile):
    r, info, ours, theirs, T, bound = _compare(mat, X, Z, L, cb)
    assert bound < 1e-6 * T                          # the comparison is meaningful (< 1 ppm)
    diff = np.abs(ours - theirs)
    for q, d, a, b in zip(QUANTITIES, diff, ours, theirs):
        assert d <= bound, f"{name}: {q} symmoor {a!r} vs MoorPy {b!r}: |diff| {d:.3e} N > {bound:.3e} N"
    # same regime: suspended / grounded / friction takes all the tension before the anchor
    assert info["ProfileType"] == profile
    assert (r.grounded_length > 0.0) == (profile in (2, 3))
    assert (r.H_anchor == 0.0) == (profile == 3)
    assert (r.V_anchor > 0.0) if profile == 1 else (r.V_anchor == 0.0)
    # grounded (unstretched) length: dL = dV / w
    assert abs(r.grounded_length - info["LBot"]) <= bound / mat["w"] + 1e-12 * L


def test_case_set_covers_every_regime():
    from moorpy.Catenary import catenary  # noqa: F401  (fail, not skip, without MoorPy)

    profiles = {c[6] for c in CASES}
    assert profiles == {1, 2, 3}
    assert {c[5] > 0 for c in CASES if c[6] == 2} == {False, True}     # grounded with/without friction
    assert len(CASES) >= 20


def main():
    """Print the differences per case and the largest relative to |F| and to T (for the docs)."""
    worst = {q: (0.0, "") for q in QUANTITIES}
    worst_T = (0.0, "")
    for name, mat, X, Z, L, cb, _ in CASES:
        r, info, ours, theirs, T, bound = _compare(mat, X, Z, L, cb)
        d = np.abs(ours - theirs)
        rel = np.where(np.abs(theirs) > 0, d / np.where(theirs == 0, 1.0, np.abs(theirs)), d)
        print(f"{name:36s} T={T:10.4e} N lg={r.grounded_length:7.1f} m PT={info['ProfileType']} "
              f"bound/T={bound / T:.1e} |dF|/T={d.max() / T:.1e} rel=" + " ".join(f"{x:.1e}" for x in rel))
        for q, x in zip(QUANTITIES, rel):
            if x > worst[q][0]:
                worst[q] = (float(x), name)
        if d.max() / T > worst_T[0]:
            worst_T = (float(d.max() / T), name)
    for q, (x, n) in worst.items():
        print(f"largest relative difference in {q}: {x:.2e} ({n})")
    print(f"largest difference relative to the fairlead tension: {worst_T[0]:.2e} ({worst_T[1]})")


if __name__ == "__main__":
    main()


# ---------------------------------------------------------------------------------------------
# branches beyond the fully suspended / grounded ones (moorpy 1.3.0 ProfileType in the last
# column: 0 on the seabed, 4 slack with one end on the seabed, 5 slack U, 6 vertical, 7 sloped
# seabed with contact, "U" raised anchor with contact). MoorPy takes a raised anchor as CB < 0
# (CB = -anchor height) and the slope as alpha [deg]; with CB < 0 it applies no friction, as
# symmoor. Its sloped-seabed friction term is W (sin a + CB) rather than W (sin a + CB cos a), so
# the sloped cases are frictionless; where the tension on a frictionless slope falls to zero
# MoorPy lays the rest straight while symmoor piles it (it would slide), so those are not
# compared either.
# ---------------------------------------------------------------------------------------------
T5, T3, T4 = (math.tan(math.radians(a)) for a in (5.0, 3.0, 4.0))
# (id, material, span_x, span_z, length, cb, anchor_height, slope_deg, ProfileType, symmoor branch)
BRANCH_CASES = [
    ("chain-slack-hang", CHAIN, 500.0, 180.0, 860.0, 0.0, 0.0, 0.0, 4, "slack"),
    ("chain-slack-hang-cb1", CHAIN, 240.0, 45.0, 300.0, 1.0, 0.0, 0.0, 4, "slack"),
    ("chain-vertical-hang-slack", CHAIN, 0.0, 1000.1, 1000.0, 0.0, 0.0, 0.0, 4, "slack"),
    ("chain-on-seabed-stretched", CHAIN, 300.3, 0.0, 300.0, 0.0, 0.0, 0.0, 0, "seabed"),
    ("chain-on-seabed-stretched-cb0.5", CHAIN, 300.05, 0.0, 300.0, 0.5, 0.0, 0.0, 0, "seabed"),
    ("chain-on-seabed-slack", CHAIN, 200.0, 0.0, 300.0, 0.0, 0.0, 0.0, 0, "seabed-slack"),
    ("chain-vertical-taut", CHAIN, 0.0, 1001.5, 1000.0, 0.0, 0.0, 0.0, 6, "vertical"),
    ("chain-U", CHAIN, 950.0, 0.0, 1000.0, 0.0, 30.0, 0.0, "U", "U-shape"),
    ("chain-U-tight", CHAIN, 980.0, 20.0, 1000.0, 0.0, 40.0, 0.0, "U", "U-shape"),
    ("chain-U-fairlead-low", CHAIN, 960.0, -10.0, 1000.0, 0.0, 60.0, 0.0, "U", "U-shape"),
    ("poly-U", POLY, 1900.0, 100.0, 2000.0, 0.0, 80.0, 0.0, "U", "U-shape"),
    ("chain-U-slack", CHAIN, 500.0, 50.0, 1000.0, 0.0, 60.0, 0.0, 5, "slack"),
    ("poly-U-slack", POLY, 1800.0, 0.0, 2000.0, 0.0, 100.0, 0.0, 5, "slack"),
    ("chain-raised-anchor-suspended", CHAIN, 1200.0, 900.0, 1600.0, 0.0, 300.0, 0.0, 1, "suspended"),
    ("chain-slope+5-touchdown", CHAIN, 900.0, 200.0 + 900.0 * T5, 1000.0, 0.0, 0.0, 5.0, 7, "touchdown"),
    ("chain-slope-3-touchdown", CHAIN, 900.0, 200.0 - 900.0 * T3, 1000.0, 0.0, 0.0, -3.0, 7, "touchdown"),
    ("poly-slope+4-touchdown", POLY, 1600.0, 900.0 + 1600.0 * T4, 2100.0, 0.0, 0.0, 4.0, 7, "touchdown"),
]


def _compare_branch(mat, X, Z, L, cb, ha, slope):
    from moorpy.Catenary import catenary             # no importorskip: fail if MoorPy is missing

    r = solve_segment(X, Z, L, mat["EA"], mat["w"], cb, anchor_height=ha, seabed_slope_deg=slope)
    fAH, fAV, fBH, fBV, info = catenary(X, Z, L, mat["EA"], mat["w"], CB=-ha if ha > 0 else cb, alpha=slope,
                                        Tol=TOL_MOORPY)
    ours = np.array([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor])
    theirs = np.array([-fBH, -fBV, fAH, fAV], dtype=float)
    T = float(np.hypot(r.H_fairlead, r.V_fairlead))
    bound = 10.0 * np.linalg.norm(r.stiffness, 2) * TOL_MOORPY + RTOL_FLOOR * T
    return r, info, ours, theirs, T, bound


@pytest.mark.parametrize("name, mat, X, Z, L, cb, ha, slope, profile, branch", BRANCH_CASES,
                         ids=[c[0] for c in BRANCH_CASES])
def test_branches_match_moorpy(name, mat, X, Z, L, cb, ha, slope, profile, branch):
    r, info, ours, theirs, T, bound = _compare_branch(mat, X, Z, L, cb, ha, slope)
    assert r.branch == branch
    assert info["ProfileType"] == profile
    diff = np.abs(ours - theirs)
    for q, d, a, b in zip(QUANTITIES, diff, ours, theirs):
        assert d <= bound, f"{name}: {q} symmoor {a!r} vs MoorPy {b!r}: |diff| {d:.3e} N > {bound:.3e} N"
    assert abs(r.grounded_length - info["LBot"]) <= bound / mat["w"] + 1e-9 * L


def test_branch_cases_cover_the_new_profile_types():
    from moorpy.Catenary import catenary  # noqa: F401  (fail, not skip, without MoorPy)

    assert {c[8] for c in BRANCH_CASES} == {0, 1, 4, 5, 6, 7, "U"}


# ------------------------------------------------------------------------------------------------
# lifted arches: a line of several segments whose connections are free points, solved with
# MoorPy's single-segment catenary() per segment and the force balance of each free point
# (scipy fsolve), against symmoor's arch branch. The fairlead-side segment leaves its raised
# lower end, touches the seabed and rises to the fairlead: MoorPy's U profile (CB = -height).
# ------------------------------------------------------------------------------------------------
ARCH_CASES = [
    # (name, segments (L, w, EA) from the anchor, point body weights at the connections, X, Z)
    ("buoy arch", [(400.0, 1000.0, 1e9), (400.0, 1000.0, 1e9)], [-2.5e5], 740.0, 100.0),
    ("buoy arch, unequal chains", [(350.0, 1000.0, 1e9), (450.0, 1500.0, 8e8)], [-2.0e5], 720.0, 120.0),
    ("lazy wave touching down twice", [(300.0, 1000.0, 1e9), (150.0, -800.0, 5e8), (300.0, 1000.0, 1e9)], [0.0, 0.0],
     640.0, 150.0),
]


def _moorpy_chain(segs, P, X, Z, guess):
    """Free connection points (x_k, z_k) such that every connection is in equilibrium; returns the
    fairlead and anchor forces (H_B, V_B, H_A, V_A)."""
    from moorpy.Catenary import catenary             # no importorskip: fail if MoorPy is missing
    from scipy.optimize import fsolve

    n = len(segs)

    def ends(q):
        pts = [(0.0, 0.0)] + [(q[2 * k], q[2 * k + 1]) for k in range(n - 1)] + [(X, Z)]
        out = []
        for k, (L, w, EA) in enumerate(segs):
            (xa, za), (xb, zb) = pts[k], pts[k + 1]
            # the anchor segment lies from the anchor (CB = 0); the others start above the seabed
            # (MoorPy's U for a chain that touches down). A buoyant segment arches up between its
            # ends, fully suspended: given to MoorPy as its mirror image (z -> -z, w -> -w) far
            # above a seabed, the vertical forces mirrored back
            if w < 0.0:
                fa, fav, fb, fbv, inf = catenary(xb - xa, za - zb, L, EA, -w, CB=-1e4, Tol=1e-8, MaxIter=500)
                out.append((fa, -fav, fb, -fbv, inf["LBot"]))
                continue
            cb = 0.0 if k == 0 else -za
            fa, fav, fb, fbv, inf = catenary(xb - xa, zb - za, L, EA, w, CB=cb, Tol=1e-8, MaxIter=500)
            out.append((fa, fav, fb, fbv, inf["LBot"]))
        return out

    def resid(q):
        f = ends(q)
        r = []
        for k in range(n - 1):          # forces on connection k+1: segment k's end B, segment k+1's end A
            r.append((f[k][2] + f[k + 1][0]) / 1e5)
            r.append((f[k][3] + f[k + 1][1] - P[k]) / 1e5)
        return r

    q, info, ok, msg = fsolve(resid, guess, xtol=1e-13, full_output=True)
    assert ok == 1, msg
    f = ends(q)
    return (-f[-1][2], -f[-1][3], f[0][0], f[0][1]), q, sum(e[4] for e in f)


@pytest.mark.parametrize("name, segs, P, X, Z", ARCH_CASES, ids=[c[0] for c in ARCH_CASES])
def test_arches_match_moorpy(name, segs, P, X, Z):
    from symmoor.catenary import PointBody, solve_line
    items = []
    for k, (L, w, EA) in enumerate(segs):
        items.append(dict(length=L, w=w, EA=EA))
        if k < len(P) and P[k]:
            items.append(PointBody(P[k]))
    r = solve_line(items, X, Z, n_points=2000)
    assert r.branch == "touchdown, lifted arch"
    s, x, z = r.profile
    S = np.cumsum([L for L, _, _ in segs])[:-1]
    Lt = sum(L for L, _, _ in segs)
    guess = []
    for sk in S:                     # start MoorPy's point solve near symmoor's connection points
        i = int(np.argmin(abs(s - sk)))
        guess += [x[i] * (1.0 + 1e-3), z[i] * (1.0 - 1e-2)]
    (HB, VB, HA, VA), q, grounded = _moorpy_chain(segs, P, X, Z, guess)
    assert r.grounded_length == pytest.approx(grounded, abs=1e-6 * Lt)      # MoorPy's LBot summed
    T = math.hypot(r.H_fairlead, r.V_fairlead)
    for ours, theirs in ((r.H_fairlead, HB), (r.V_fairlead, VB), (r.H_anchor, HA), (r.V_anchor, VA)):
        assert abs(ours - theirs) <= 1e-6 * T, (name, ours, theirs)
    # the connection points (the buoy, the ends of the buoyant segment) where MoorPy puts them
    for k, sk in enumerate(S):
        assert np.interp(sk, s, x) == pytest.approx(q[2 * k], abs=1e-6 * Lt)
        assert np.interp(sk, s, z) == pytest.approx(q[2 * k + 1], abs=1e-6 * Lt)
