"""A buoy or buoyant segment on the seabed contact of a U-shaped line (raised anchor): the line
hangs from the anchor down to a lift-off, lies, is lifted into an arch by the buoyant element,
lies again and hangs up to the fairlead.

References are derived here: the classical rise/span of a cable leaving the seabed tangentially
(Irvine, Cable Structures, eqs 2.26-2.27, plus the elastic stretch) and an independent
integration of the line's differential equations (scipy solve_ivp, shooting on the lift-off
points), never the solver's output.
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from symmoor.catenary import CatenaryError, PointBody, solve_line
from tests.test_catenary_arch import EA, W, _boundary, _ode_piece, _rise_span, ch


def test_symmetric_buoy_arch_with_raised_anchor_closed_form():
    # chain 400 m / buoy B / chain 400 m, flat frictionless seabed, anchor 20 m above it. For
    # fairlead tensions (H, V_B) the top V_B / w hangs to the touchdown; the buoy lifts B / (2 w)
    # of chain on each side into a symmetric arch with H everywhere; the anchor hangs l_h of
    # chain down to its lift-off, l_h from the rise h_a = 20 m; the rest lies stretched by H.
    B, H, VB, ha = 250e3, 150e3, 200e3, 20.0
    Ls, la = VB / W, B / (2.0 * W)
    zs, xs = _rise_span(H, Ls, W, EA)
    za, xa = _rise_span(H, la, W, EA)
    lh = brentq(lambda l: _rise_span(H, l, W, EA)[0] - ha, 1e-6, 400.0 - la, xtol=1e-14)
    xh = _rise_span(H, lh, W, EA)[1]
    lying = 800.0 - Ls - 2.0 * la - lh
    X = xh + xs + 2.0 * xa + lying * (1.0 + H / EA)
    r = solve_line([ch(400.0), PointBody(-B), ch(400.0)], X, zs - ha, anchor_height=ha, n_points=400)
    assert r.branch == "U-shape, lifted arch"
    assert r.H_fairlead == pytest.approx(H, rel=1e-9)
    assert r.V_fairlead == pytest.approx(VB, rel=1e-9)
    assert r.H_anchor == pytest.approx(H, rel=1e-9)
    assert r.V_anchor == pytest.approx(-W * lh, rel=1e-9)       # leaves the anchor downward
    assert r.grounded_length == pytest.approx(lying, rel=1e-9)
    s, x, z = r.profile
    i = int(np.argmin(abs(s - 400.0)))
    assert s[i] == pytest.approx(400.0) and z[i] + ha == pytest.approx(za, rel=1e-9)   # the buoy
    assert z.min() == pytest.approx(-ha, abs=1e-9)


def test_lazy_wave_with_raised_anchor_against_shooting_integration():
    # chain 300 m / buoyant 100 m (w -800, EA 5e8) / chain 400 m, anchor 30 m above a flat
    # frictionless seabed, span 700 x 100 m. With the returned H (constant along the line) the
    # test shoots on the anchor hang's length (its rise is h_a) and on the arch's lift-off (net
    # weight zero, height back to the seabed), integrating every piece by solve_ivp; the pieces
    # must close on the span.
    segs = [ch(300.0), ch(100.0, -800.0, 5e8), ch(400.0)]
    X, Z, ha = 700.0, 100.0, 30.0
    r = solve_line(segs, X, Z, anchor_height=ha, n_points=400)
    assert r.branch == "U-shape, lifted arch"
    H, VB = r.H_fairlead, r.V_fairlead
    Ls = VB / W
    lh = brentq(lambda l: _ode_piece(H, 0.0, W, EA, l, [0.0, 0.0])[1] - ha, 1e-3, 299.0, xtol=1e-13)
    xh = _ode_piece(H, 0.0, W, EA, lh, [0.0, 0.0])[0]

    def arch(s_lo):
        l1 = 300.0 - s_lo
        l3 = (800.0 * 100.0 - W * l1) / W
        y = _ode_piece(H, 0.0, W, EA, l1, [0.0, 0.0])
        y = _ode_piece(H, W * l1, -800.0, 5e8, 100.0, y)
        y = _ode_piece(H, W * l1 - 800.0 * 100.0, W, EA, l3, y)
        return y, l3

    s_lo = brentq(lambda s: arch(s)[0][1], 300.0 - 79.9, 300.0 - 0.1, xtol=1e-13)
    (xa, za), l3 = arch(s_lo)
    s_hi = 400.0 + l3
    assert lh < s_lo and s_hi < 800.0 - Ls          # contact stretches on both sides of the arch
    xt, zt = _ode_piece(H, 0.0, W, EA, Ls, [0.0, 0.0])
    Xq = xh + (s_lo - lh) * (1.0 + H / EA) + xa + (800.0 - Ls - s_hi) * (1.0 + H / EA) + xt
    assert Xq == pytest.approx(X, abs=1e-7)
    assert zt - ha == pytest.approx(Z, abs=1e-7)
    assert r.grounded_length == pytest.approx(s_lo - lh + 800.0 - Ls - s_hi, abs=1e-7)
    assert r.H_anchor == pytest.approx(H, rel=1e-12)
    assert r.V_anchor == pytest.approx(-W * lh, rel=1e-9)


BUOY = [ch(300.0), PointBody(-100e3), ch(500.0)]
LAZY = [ch(300.0), ch(100.0, -800.0, 5e8), ch(400.0)]
SHORT = [ch(150.0), PointBody(-100e3), ch(500.0)]
T2 = math.tan(math.radians(2.0))


@pytest.mark.parametrize("segs, Xa, Xb, Z, kw, names", [
    # H -> 0: the arch becomes the slack line's tent
    (BUOY, 600.0, 610.0, 60.0, dict(anchor_height=20.0), ("slack, lifted tent", "U-shape, lifted arch")),
    # the contact between the arch and the fairlead hang shrinks to a point: one contact beyond
    (BUOY, 790.0, 800.0, 60.0, dict(anchor_height=20.0), ("U-shape, lifted arch", "U-shape")),
    (LAZY, 760.0, 770.0, 100.0, dict(anchor_height=30.0), ("U-shape, lifted arch", "U-shape")),
    (LAZY, 760.0, 770.0, 100.0 + 700.0 * T2, dict(anchor_height=30.0, seabed_slope_deg=2.0),
     ("U-shape, lifted arch", "U-shape")),
    (BUOY, 790.0, 800.0, 60.0 - 700.0 * T2, dict(anchor_height=20.0, seabed_slope_deg=-2.0),
     ("U-shape, lifted arch", "U-shape")),
    # the anchor's hang reaches the arch: one suspended piece from the anchor over the buoy
    (SHORT, 610.0, 620.0, 20.0, dict(anchor_height=40.0),
     ("U-shape, lifted arch", "U-shape, arch from the anchor")),
    (SHORT, 630.0, 640.0, 20.0, dict(anchor_height=40.0), ("U-shape, arch from the anchor", "U-shape")),
])
def test_forces_continuous_across_the_u_arch_boundaries(segs, Xa, Xb, Z, kw, names):
    (fa, ba), (fb, bb) = _boundary(segs, Xa, Xb, Z, **kw)
    assert (ba, bb) == names
    assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (ba, bb, fa, fb)


CLUMPED = [ch(200.0), PointBody(60e3), ch(100.0), PointBody(-100e3), ch(500.0)]


@pytest.mark.parametrize("segs, X, Z, kw", [
    (BUOY, 700.0, 60.0, dict(anchor_height=20.0)),
    (LAZY, 650.0, 100.0, dict(anchor_height=30.0)),
    (LAZY, 650.0, 100.0 + 650.0 * T2, dict(anchor_height=30.0, seabed_slope_deg=2.0)),
    (BUOY, 720.0, 60.0 - 720.0 * T2, dict(anchor_height=20.0, seabed_slope_deg=-2.0)),
    (CLUMPED, 700.0, 60.0, dict(anchor_height=20.0)),
    (SHORT, 630.0, 20.0, dict(anchor_height=40.0)),                 # arch from the anchor
    (BUOY, 700.0, -20.0, dict(anchor_height=80.0)),                 # anchor above the fairlead
    (SHORT, 630.0, 20.0 - 630.0 * T2, dict(anchor_height=40.0, seabed_slope_deg=-2.0)),
])
def test_u_arch_stiffness_vs_central_differences(segs, X, Z, kw):
    r = solve_line(segs, X, Z, **kw)
    assert r.branch.startswith("U-shape, ") and "arch" in r.branch
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p = solve_line(segs, X + dx, Z + dz, **kw)
        m = solve_line(segs, X - dx, Z - dz, **kw)
        assert p.branch == m.branch == r.branch
        fd[:, j] = [(p.H_fairlead - m.H_fairlead) / (2 * d), (p.V_fairlead - m.V_fairlead) / (2 * d)]
    K = r.stiffness
    assert np.all(np.isfinite(K))
    assert np.allclose(K, fd, rtol=1e-5, atol=1e-5 * np.abs(K).max()), (K, fd)


def test_anchor_hang_reaching_into_the_arch_is_refused():
    # on a seabed falling 2 deg toward the fairlead the anchor's hang would have to take in the
    # buoy (a buoyant element in the hanging part of a U-shape): refused with the reason
    with pytest.raises(CatenaryError, match="anchor's hanging part"):
        solve_line(BUOY, 640.0, 60.0 - 640.0 * T2, anchor_height=20.0, seabed_slope_deg=-2.0)


# --- an arch that leaves the seabed at a clump weight (the clump partly resting) -------------
def _clump_arch(P):
    return [ch(300.0), PointBody(P), ch(100.0), PointBody(-4e5), ch(400.0)]


def test_arch_leaving_the_seabed_at_a_clump_closed_form():
    # chain 300 m / clump 300 kN / chain 100 m / buoy 400 kN / chain 400 m, flat frictionless
    # seabed, fairlead tensions (H, V_B). The arch starts at the clump carrying c of its weight
    # (V = c just above it), V = c + 100 w below the buoy, c + 100 w - B above it, and touches
    # down where V = 0 after l3 = (B - 100 w - c) / w. Its ends are on the seabed: the rise
    # of the catenary pieces sum(sqrt(H^2 + V^2) / w + V^2 / (2 w EA)) over them is zero, which
    # fixes c (brentq); the rest lies stretched by H.
    H, VB, B, C = 150e3, 200e3, 4e5, 3e5

    def piece(v0, v1):            # (rise, span) of a chain piece with V from v0 to v1
        z = (math.hypot(H, v1) - math.hypot(H, v0)) / W + (v1 * v1 - v0 * v0) / (2.0 * W * EA)
        x = H / W * (math.asinh(v1 / H) - math.asinh(v0 / H)) + H * (v1 - v0) / (W * EA)
        return z, x

    def arch(c):
        z1, x1 = piece(c, c + 100.0 * W)
        z3, x3 = piece(c + 100.0 * W - B, 0.0)
        return z1 + z3, x1 + x3, (B - 100.0 * W - c) / W

    c = brentq(lambda c: arch(c)[0], 0.0, C, xtol=1e-9)
    assert 0.0 < c < C
    _, xa, l3 = arch(c)
    Ls = VB / W
    zs, xs = _rise_span(H, Ls, W, EA)
    lying = 300.0 + (400.0 - l3 - Ls)
    X = lying * (1.0 + H / EA) + xa + xs
    r = solve_line(_clump_arch(C), X, zs, n_points=2000)
    assert r.branch == "touchdown, lifted arch"
    assert r.H_fairlead == pytest.approx(H, rel=1e-9)
    assert r.V_fairlead == pytest.approx(VB, rel=1e-9)
    assert r.H_anchor == pytest.approx(H, rel=1e-9) and r.V_anchor == 0.0
    assert r.grounded_length == pytest.approx(lying, rel=1e-9)
    s, x, z = r.profile
    i = int(np.argmin(abs(s - 300.0)))
    assert s[i] == pytest.approx(300.0) and abs(z[i]) < 1e-9 and z[i + 1] > 0.0   # kink at the clump
    assert abs(z[s < 300.0]).max() < 1e-9


def _clump_state(P, B):
    from symmoor.catenary_scalar import Line, solve
    sol = solve(Line([300.0, 100.0, 400.0], [W] * 3, [EA] * 3, [P, -B]), 700.0, 100.0)
    return any(p[0] == "clump" for p in sol.pieces), np.array([sol.H, sol.V, sol.H_A, sol.V_A])


@pytest.mark.parametrize("which, a, b", [
    ("clump", 1e4, 1.5e5),        # light clump lifted whole with the arch / partly resting
    ("buoy", 1.5e5, 2.5e5),       # weak buoy: the arch leaves the seabed above the lying clump
])
def test_arch_at_a_clump_is_continuous(which, a, b):
    # bisect in the clump's (buoy's) weight between the configurations with the clump partly
    # resting at the lift-off (a "clump" piece) and without: forces equal either side
    def state(v):
        return _clump_state(v, 4e5) if which == "clump" else _clump_state(3e5, v)
    sa, sb = state(a)[0], state(b)[0]
    assert sa != sb
    for _ in range(60):
        m = 0.5 * (a + b)
        if state(m)[0] == sa:
            a = m
        else:
            b = m
    fa, fb = state(a)[1], state(b)[1]
    assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (fa, fb)


@pytest.mark.parametrize("X, Z, kw", [
    (700.0, 100.0, {}),
    (700.0, 100.0, dict(cb=0.5)),
    (650.0, 100.0, dict(cb=0.5)),                       # the resting clump takes the tension to 0
    (700.0, 100.0 + 700.0 * T2, dict(seabed_slope_deg=2.0, cb=0.3)),
    (650.0, 100.0, dict(anchor_height=20.0)),
])
def test_arch_at_a_clump_stiffness_vs_central_differences(X, Z, kw):
    segs = _clump_arch(3e5)
    r = solve_line(segs, X, Z, **kw)
    assert "lifted arch" in r.branch
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p = solve_line(segs, X + dx, Z + dz, **kw)
        m = solve_line(segs, X - dx, Z - dz, **kw)
        assert p.branch == m.branch == r.branch
        fd[:, j] = [(p.H_fairlead - m.H_fairlead) / (2 * d), (p.V_fairlead - m.V_fairlead) / (2 * d)]
    K = r.stiffness
    assert np.all(np.isfinite(K))
    assert np.allclose(K, fd, rtol=1e-5, atol=1e-5 * np.abs(K).max()), (K, fd)
