"""Lines lifted off the seabed between two contact stretches: a buoy or a buoyant segment on the
seabed (arch), a lazy wave touching down a second time, tents of slack lines (H = 0), the
fairlead on the seabed with an arch between, an arch that reaches the anchor.

References are derived here: the classical catenary rise/span of a cable leaving the seabed
tangentially (Irvine, Cable Structures, eqs 2.26-2.27), the elastic bar hanging under its own
weight, and an independent integration of the line's differential equations (scipy solve_ivp
and a shooting on the lift-off point), never the solver's output.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from symmoor.catenary import CatenaryError, PointBody, solve_line

W, EA = 1000.0, 1e9


def ch(L, w=W, ea=EA):
    return dict(length=L, w=w, EA=ea)


def _rise_span(H, l, w, EA):
    # cable of weight w leaving the seabed tangentially, suspended length l, horizontal tension H
    z = H / w * (math.sqrt(1.0 + (w * l / H) ** 2) - 1.0) + w * l * l / (2.0 * EA)
    x = H / w * math.asinh(w * l / H) + H * l / EA
    return z, x


def _hang_length(h, w, EA):
    # elastic bar hanging under its own weight, zero tension at its foot: h = l + w l^2 / (2 EA)
    return (math.sqrt(EA * EA + 2.0 * w * EA * h) - EA) / w


def test_symmetric_buoy_arch_closed_form():
    # chain 400 m / buoy B / chain 400 m on a flat frictionless seabed. For fairlead tensions
    # (H, V_B): the top V_B / w hangs to the touchdown; the buoy lifts B / (2 w) of chain on each
    # side into a symmetric arch with H everywhere; the rest lies stretched by H.
    B, H, VB = 250e3, 150e3, 200e3
    Ls, la = VB / W, B / (2.0 * W)
    zs, xs = _rise_span(H, Ls, W, EA)
    za, xa = _rise_span(H, la, W, EA)
    lying = 800.0 - Ls - 2.0 * la
    X = xs + 2.0 * xa + lying * (1.0 + H / EA)
    r = solve_line([ch(400.0), PointBody(-B), ch(400.0)], X, zs, n_points=400)
    assert r.branch == "touchdown, lifted arch"
    assert r.H_fairlead == pytest.approx(H, rel=1e-9)
    assert r.V_fairlead == pytest.approx(VB, rel=1e-9)
    assert r.H_anchor == pytest.approx(H, rel=1e-9) and r.V_anchor == 0.0
    assert r.grounded_length == pytest.approx(lying, rel=1e-9)
    s, x, z = r.profile
    arch = (s > 400.0 - la - 1.0) & (s < 400.0 + la + 1.0)
    assert z[arch].max() == pytest.approx(za, rel=1e-9)          # the buoy's height
    i = int(np.argmin(abs(s - 400.0)))
    assert s[i] == pytest.approx(400.0) and z[i] == pytest.approx(za, rel=1e-9)
    # the arch ends rest on the seabed on both sides
    assert abs(z[(s < 400.0 - la - 1e-6) | ((s > 400.0 + la + 1e-6) & (s < 800.0 - Ls - 1e-6))]).max() < 1e-9


def test_slack_buoy_tent_closed_form():
    # H = 0: the fairlead hangs vertically; the buoy B lifts B / (2 w) of chain on each side into
    # a vertical tent of height l + w l^2 / (2 EA); the rest lies slack
    B, h = 50e3, 100.0
    r = solve_line([ch(400.0), PointBody(-B), ch(400.0)], 300.0, h, n_points=800)
    lh = _hang_length(h, W, EA)
    l = B / (2.0 * W)
    assert r.branch == "slack, lifted tent"
    assert r.H_fairlead == 0.0 and r.H_anchor == 0.0 and r.V_anchor == 0.0
    assert r.V_fairlead == pytest.approx(W * lh, rel=1e-12)
    assert r.grounded_length == pytest.approx(800.0 - lh - 2.0 * l, rel=1e-12)
    s, x, z = r.profile
    tent = (s > 400.0 - l - 1e-6) & (s < 400.0 + l + 1e-6)
    assert z[tent].max() == pytest.approx(l + W * l * l / (2.0 * EA), rel=1e-12)
    assert np.ptp(x[tent]) < 1e-9                                   # vertical


def test_slack_buoyant_segment_tent_closed_form():
    # a 20 m buoyant segment (w = -1000 N/m, EA_b) between chains stands up as a vertical fold:
    # 10 m of chain and 10 m of the buoyant segment on each side (net weight zero, equal legs);
    # peak height 20 m + chain stretch w l^2 / (2 EA) + buoyant stretch (w l) l / (2 EA_b)
    EAb = 2e8
    r = solve_line([ch(300.0), ch(20.0, -1000.0, EAb), ch(400.0)], 300.0, 100.0, n_points=1440)
    assert r.branch == "slack, lifted tent"
    s, x, z = r.profile
    peak = 20.0 + W * 100.0 / (2.0 * EA) + 1000.0 * 10.0 * 10.0 / (2.0 * EAb)
    assert z[(s > 280.0) & (s < 340.0)].max() == pytest.approx(peak, rel=1e-9)
    assert r.grounded_length == pytest.approx(720.0 - _hang_length(100.0, W, EA) - 40.0, rel=1e-12)


def _ode_piece(H, V0, w, ea, length, y0):
    # d(x, z)/ds = (H, V) / T + (H, V) / EA with V = V0 + w s, from the anchor side
    def f(s, y):
        v = V0 + w * s
        T = math.hypot(H, v)
        return [H / T + H / ea, v / T + v / ea]
    sol = solve_ivp(f, (0.0, length), y0, method="DOP853", rtol=1e-12, atol=1e-12)
    return sol.y[:, -1].tolist()


def test_lazy_wave_against_shooting_integration():
    # chain 300 m (w 1000, EA 1e9) / buoyant 150 m (w -800, EA 5e8) / chain 300 m, span 640 x
    # 150 m, flat frictionless seabed: the sag bend of the lazy wave rests on the seabed. With the
    # returned H (constant along a frictionless line), the test shoots on the lift-off point s_lo
    # of the arch: the arch ends where its net weight is zero (V back to 0), and there its height
    # must be 0; integrating every piece by solve_ivp must then close on the span.
    segs = [ch(300.0), ch(150.0, -800.0, 5e8), ch(300.0)]
    X, Z = 640.0, 150.0
    r = solve_line(segs, X, Z, n_points=400)
    assert r.branch == "touchdown, lifted arch"
    H, VB = r.H_fairlead, r.V_fairlead
    Ls = VB / W                                   # top hang down to V = 0
    assert Ls < 300.0

    def arch(s_lo):
        l1 = 300.0 - s_lo
        l3 = (800.0 * 150.0 - W * l1) / W          # net weight zero
        y = _ode_piece(H, 0.0, W, EA, l1, [0.0, 0.0])
        y = _ode_piece(H, W * l1, -800.0, 5e8, 150.0, y)
        y = _ode_piece(H, W * l1 - 800.0 * 150.0, W, EA, l3, y)
        return y, l3

    s_lo = brentq(lambda s: arch(s)[0][1], 300.0 - 119.9, 300.0 - 0.1, xtol=1e-13)
    (xa, za), l3 = arch(s_lo)
    s_hi = 450.0 + l3
    assert s_hi < 750.0 - Ls                      # a second contact stretch exists
    xt, zt = _ode_piece(H, 0.0, W, EA, Ls, [0.0, 0.0])
    Xq = s_lo * (1.0 + H / EA) + xa + (750.0 - Ls - s_hi) * (1.0 + H / EA) + xt
    assert Xq == pytest.approx(X, abs=1e-7)
    assert zt == pytest.approx(Z, abs=1e-7)
    assert r.grounded_length == pytest.approx(s_lo + 750.0 - Ls - s_hi, abs=1e-7)
    assert r.H_anchor == pytest.approx(H, rel=1e-12) and r.V_anchor == 0.0


def _forces(segs, X, Z, **kw):
    r = solve_line(segs, X, Z, **kw)
    return np.array([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor]), r.branch


def _boundary(segs, Xa, Xb, Z, **kw):
    """Bisect the span between two branches; forces just either side."""
    ba = _forces(segs, Xa, Z, **kw)[1]
    for _ in range(60):
        Xm = 0.5 * (Xa + Xb)
        if _forces(segs, Xm, Z, **kw)[1] == ba:
            Xa = Xm
        else:
            Xb = Xm
    return _forces(segs, Xa, Z, **kw), _forces(segs, Xb, Z, **kw)


@pytest.mark.parametrize("segs, Xa, Xb, Z, kw, names", [
    # the lazy wave's second contact stretch shrinks to a point (single touchdown beyond)
    ([ch(300.0), ch(150.0, -800.0, 5e8), ch(300.0)], 660.0, 680.0, 150.0, {},
     ("touchdown, lifted arch", "touchdown")),
    # the buoy's arch meets the fairlead's suspended part
    ([ch(400.0), PointBody(-250e3), ch(400.0)], 760.0, 780.0, 100.0, {},
     ("touchdown, lifted arch", "touchdown")),
    # H -> 0: the arch becomes the slack line's vertical tent
    ([ch(400.0), PointBody(-50e3), ch(400.0)], 649.0, 651.0, 100.0, {},
     ("slack, lifted tent", "touchdown, lifted arch")),
    # friction takes the tension to zero before the buoy: tent in the slack part / arch
    ([ch(400.0), PointBody(-50e3), ch(400.0)], 740.0, 760.0, 30.0, dict(cb=0.5),
     ("touchdown, lifted tent", "touchdown, lifted arch")),
    # the arch reaches the anchor (anchor lifted) / arch with a contact stretch at the anchor
    ([ch(36.0), ch(100.0, -800.0, 5e8), ch(600.0, 2000.0)], 550.0, 600.0, 100.0, {},
     None),
])
def test_forces_continuous_across_the_new_boundaries(segs, Xa, Xb, Z, kw, names):
    (fa, ba), (fb, bb) = _boundary(segs, Xa, Xb, Z, **kw)
    if names is not None:
        assert (ba, bb) == names
    else:
        assert {ba, bb} == {"touchdown, lifted arch", "touchdown, arch from the anchor"}
    scale = abs(fa).max()
    assert abs(fa - fb).max() <= 1e-6 * scale, (ba, bb, fa, fb)


STIFF_CASES = [
    ([ch(400.0), PointBody(-250e3), ch(400.0)], 740.0, 100.0, {}),
    ([ch(400.0), PointBody(-250e3), ch(400.0)], 740.0, 100.0, dict(cb=0.5)),
    ([ch(300.0), ch(150.0, -800.0, 5e8), ch(300.0)], 640.0, 150.0, {}),
    ([ch(300.0), ch(150.0, -800.0, 5e8), ch(300.0)], 640.0, 150.0 + 640.0 * math.tan(math.radians(3.0)),
     dict(seabed_slope_deg=3.0, cb=0.3)),
    ([ch(300.0), ch(50.0, -1000.0), ch(400.0)], 700.0, 100.0, dict(cb=1.0)),
    ([ch(30.0), ch(100.0, -800.0, 5e8), ch(600.0, 2000.0)], 650.0, 100.0, {}),      # arch from the anchor
    ([ch(400.0), PointBody(-50e3), ch(400.0)], 770.0, 0.0, dict(cb=0.5)),           # fairlead on the seabed
    ([ch(400.0), PointBody(-50e3), ch(400.0)], 770.0, 0.0, {}),
]


@pytest.mark.parametrize("segs, X, Z, kw", STIFF_CASES)
def test_stiffness_vs_central_differences(segs, X, Z, kw):
    r = solve_line(segs, X, Z, **kw)
    K = r.stiffness
    d = 1e-4
    fd = np.empty((2, 2))
    cols = [(d, 0.0), (0.0, d)]
    if Z == 0.0:                        # fairlead on the seabed: motion along it (documented choice)
        cols = [(d, 0.0), (d, 0.0)]
    for j, (dx, dz) in enumerate(cols):
        p = solve_line(segs, X + dx, Z + dz, **kw)
        m = solve_line(segs, X - dx, Z - dz, **kw)
        fd[0, j] = (p.H_fairlead - m.H_fairlead) / (2 * d)
        fd[1, j] = (p.V_fairlead - m.V_fairlead) / (2 * d)
        assert p.branch == m.branch == r.branch
    if Z == 0.0:
        K = K[:, :1].repeat(2, axis=1)
    assert np.all(np.isfinite(K))
    assert np.allclose(K, fd, rtol=1e-5, atol=1e-5 * np.abs(K).max()), (r.branch, K, fd)


def test_arch_from_the_anchor_lifts_it():
    # 30 m of chain below a 100 m buoyant segment cannot balance its lift: the arch reaches the
    # anchor, which is pulled up (V_anchor > 0); the line still touches down before the fairlead
    r = solve_line([ch(30.0), ch(100.0, -800.0, 5e8), ch(600.0, 2000.0)], 650.0, 100.0, n_points=200)
    assert r.branch == "touchdown, arch from the anchor"
    assert r.V_anchor > 0.0 and r.grounded_length > 0.0
    # force balance of the whole line: V_B - V_A = weight of the suspended parts (the lying part
    # carries its own weight); the arch (from the anchor) and the top hang are suspended
    s, x, z = r.profile
    assert z.min() >= -1e-9


@pytest.mark.parametrize("segs, X, Z, kw, why", [
    # d) slack U on a frictionless slope: the lying part would slide
    ([ch(600.0)], 200.0, 50.0, dict(anchor_height=50.0, seabed_slope_deg=5.0), "slide"),
    # a slack line whose buoy would reach into the fairlead's vertical hang (a fold in the water)
    ([ch(400.0), PointBody(-50e3), ch(60.0)], 300.0, 50.0, {}, "vertical fold"),
    # (a buoy in the taut part of a line that slides down a seabed steeper than its friction now
    # lifts an arch there: tests/test_catenary_sweep.py::test_slide_with_an_arch)
])
def test_still_refused_with_a_reason(segs, X, Z, kw, why):
    with pytest.raises(CatenaryError, match=why):
        solve_line(segs, X, Z, **kw)


def test_slack_tent_standing_on_the_anchor():
    # 30 m chain (w 1000) / 100 m buoyant (w -800, EA 5e8) / 600 m chain (w 2000), slack (H = 0):
    # the buoyant segment folds up vertically over the anchor. Anchor leg: the 30 m chain, then
    # u1 of the buoyant segment up to the peak (V = 0 there): V_A = 800 u1 - 30 * 1000 (the
    # uplift on the anchor). Other leg: the rest u3 = 100 - u1 down, then chain l3 with
    # 2000 l3 = 800 u3 down to its foot (V = 0). Both legs reach the peak: heights equal,
    # elastic stretch integral V / EA included; solved here by brentq on u1.
    def heights(u1):
        VA = 800.0 * u1 - 30e3
        u3 = 100.0 - u1
        l3 = 800.0 * u3 / 2000.0
        hA = 30.0 + (VA + 15e3) * 30.0 / EA + u1 + (VA + 30e3) * u1 / (2.0 * 5e8)
        hB = u3 + 800.0 * u3 * u3 / (2.0 * 5e8) + l3 + 2000.0 * l3 * l3 / (2.0 * EA)
        return hA - hB, VA, hA, l3 + u3 - u1
    u1 = brentq(lambda u: heights(u)[0], 37.5, 100.0, xtol=1e-13)
    _, VA, peak, _ = heights(u1)
    r = solve_line([ch(30.0), ch(100.0, -800.0, 5e8), ch(600.0, 2000.0)], 300.0, 100.0, n_points=7300)
    assert r.branch == "slack, tent from the anchor"
    assert r.H_anchor == 0.0 and r.V_anchor == pytest.approx(VA, rel=1e-9)
    s, x, z = r.profile
    i = int(np.argmin(abs(s - 30.0)))                 # top of the anchor chain (a sampled piece end)
    assert s[i] == pytest.approx(30.0) and z[i] == pytest.approx(30.0 + (VA + 15e3) * 30.0 / EA, rel=1e-12)
    u3 = 100.0 - u1
    tent = s <= 130.0 + 0.4 * u3 + 1e-9
    assert 0.0 <= peak - z[tent].max() <= 0.1         # the fold's peak, sampled every 0.1 m
    assert np.ptp(x[tent]) < 1e-9                     # vertical over the anchor
    assert abs(z[tent][-1]) < 1e-9                    # the other leg's foot on the seabed
    lh = _hang_length(100.0, 2000.0, EA)
    assert r.grounded_length == pytest.approx(730.0 - 130.0 - 0.4 * u3 - lh, rel=1e-12)
    assert r.V_fairlead == pytest.approx(2000.0 * lh, rel=1e-12)


# a raised anchor (224.5 m) and a clump weight: as the span grows the clump's contact shrinks
# from a stretch of lying chain to the clump alone on the seabed (kinks on both sides, part of
# its weight carried by each side), then the line lifts off: forces continuous across both
CLUMP_U = [dict(length=336.0, w=540.0, EA=2e9), PointBody(132e3), dict(length=740.0, w=127.5, EA=2.8e8),
           dict(length=269.0, w=540.0, EA=6.4e8)]


def _u(X):
    r = solve_line(CLUMP_U, X, 666.4, anchor_height=224.5, n_points=3)
    return r, np.array([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor])


@pytest.mark.parametrize("side", ["stretch to point", "point to suspended"])
def test_clump_alone_on_the_seabed_is_continuous(side):
    def state(r):
        return r.grounded_length > 0.0 if side == "stretch to point" else r.branch == "U-shape"
    Xa, Xb = (650.0, 687.7) if side == "stretch to point" else (687.7, 720.0)
    ra, rb = _u(Xa)[0], _u(Xb)[0]
    assert state(ra) and not state(rb)
    assert ra.branch == "U-shape" and rb.branch == ("U-shape" if side == "stretch to point" else "suspended")
    for _ in range(60):
        Xm = 0.5 * (Xa + Xb)
        if state(_u(Xm)[0]):
            Xa = Xm
        else:
            Xb = Xm
    fa, fb = _u(Xa)[1], _u(Xb)[1]
    assert abs(fa - fb).max() <= 1e-6 * abs(fa).max()


def test_clump_alone_on_the_seabed_stiffness_and_balance():
    r, f = _u(687.7)
    assert r.branch == "U-shape" and r.grounded_length == 0.0
    # vertical balance of the whole line: V_B - V_A = weight - the clump's seabed reaction, and
    # the reaction lies between 0 and the clump's weight
    W = 336.0 * 540.0 + 132e3 + 740.0 * 127.5 + 269.0 * 540.0
    R = W - (r.V_fairlead - r.V_anchor)
    assert 0.0 < R < 132e3
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p = solve_line(CLUMP_U, 687.7 + dx, 666.4 + dz, anchor_height=224.5)
        m = solve_line(CLUMP_U, 687.7 - dx, 666.4 - dz, anchor_height=224.5)
        fd[:, j] = [(p.H_fairlead - m.H_fairlead) / (2 * d), (p.V_fairlead - m.V_fairlead) / (2 * d)]
    assert np.allclose(r.stiffness, fd, rtol=1e-5, atol=1e-5 * np.abs(r.stiffness).max())
