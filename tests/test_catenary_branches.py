"""Every branch of the catenary solver against closed forms, symmetries and finite differences.

Reference values come from closed forms derived here (elastic bar under its own weight, linearly
varying tension on the seabed, the classical catenary rise/span of a cable leaving the seabed
tangentially, force balance), never from the solver's output.
"""

import math

import numpy as np
import pytest

from symmoor.catenary import CatenaryError, PointBody, solve_line, solve_segment

RTOL = 1e-9
L, W, EA = 1000.0, 1000.0, 1e9              # a chain-like single segment


def _hang_length(h, w, EA):
    # elastic bar hanging under its own weight, zero tension at its foot: h = l + w l^2 / (2 EA)
    return (math.sqrt(EA * EA + 2.0 * w * EA * h) - EA) / w


def _rise_span(H, l, w, EA):
    # cable of weight w leaving the seabed tangentially, suspended length l, horizontal tension H
    # (Irvine, Cable Structures, eqs 2.26-2.27 with V = 0 at the bottom): height and span
    z = H / w * (math.sqrt(1.0 + (w * l / H) ** 2) - 1.0) + w * l * l / (2.0 * EA)
    x = H / w * math.asinh(w * l / H) + H * l / EA
    return z, x


def test_slack_vertical_hang():
    # span 500 x 180 m, 860 m of chain: more line than the span needs (issue 11's example)
    h = 180.0
    r = solve_segment(500.0, h, 860.0, EA, W)
    lh = _hang_length(h, W, EA)
    assert r.branch == "slack"
    assert r.H_fairlead == 0.0 and r.H_anchor == 0.0 and r.V_anchor == 0.0
    assert r.V_fairlead == pytest.approx(W * lh, rel=1e-12)
    assert r.grounded_length == pytest.approx(860.0 - lh, rel=1e-12)
    # dV/dz of the hang: w / (dh/dl) = w / (1 + w l / EA)
    assert r.stiffness[1, 1] == pytest.approx(W / (1.0 + W * lh / EA), rel=1e-10)
    assert np.all(np.isfinite(r.stiffness))
    s, x, z = r.profile
    assert x[-1] == pytest.approx(500.0) and z[-1] == pytest.approx(h, rel=1e-9)


def test_slack_and_touchdown_meet_continuously():
    # boundary: span_x = L - l_hang(Z); forces continuous across it (H -> 0 from the catenary side)
    Z = 180.0
    xb = 860.0 - _hang_length(Z, W, EA)
    a = solve_segment(xb - 1e-6, Z, 860.0, EA, W)
    b = solve_segment(xb + 1e-6, Z, 860.0, EA, W)
    assert a.branch == "slack" and b.branch.startswith("touchdown")
    assert abs(b.H_fairlead - a.H_fairlead) < 1e-3 * W * 1.0
    assert b.V_fairlead == pytest.approx(a.V_fairlead, rel=1e-6)


@pytest.mark.parametrize("cb", [0.0, 0.5])
def test_lying_on_seabed_slack(cb):
    r = solve_segment(200.0, 0.0, 300.0, EA, W, cb)
    assert r.branch == "seabed-slack"
    assert r.tension == 0.0 and r.grounded_length == 300.0
    assert np.all(np.isfinite(r.stiffness))


def test_lying_on_seabed_stretched_no_friction():
    X = 300.3
    r = solve_segment(X, 0.0, 300.0, EA, W)
    assert r.H_fairlead == pytest.approx(EA * (X / 300.0 - 1.0), rel=1e-10)      # Hooke's law
    assert r.V_fairlead == 0.0 and r.H_anchor == pytest.approx(r.H_fairlead, rel=1e-12)
    assert r.stiffness[0, 0] == pytest.approx(EA / 300.0, rel=1e-9)


def test_lying_on_seabed_stretched_with_friction():
    # tension falls by cb w per metre toward the anchor: stretch = (T l - cb w l^2 / 2) / EA
    cb, l = 0.5, 300.0
    X = 320.0
    r = solve_segment(X, 0.0, l, EA, W, cb)
    T = EA * (X - l) / l + 0.5 * cb * W * l
    assert r.H_fairlead == pytest.approx(T, rel=1e-10)
    assert r.H_anchor == pytest.approx(T - cb * W * l, rel=1e-10)
    # zero anchor tension: stretch = T^2 / (2 cb w EA)
    EAs = 1e6
    X2 = 300.0 + 0.5
    r2 = solve_segment(X2, 0.0, l, EAs, W, cb)
    assert r2.H_fairlead == pytest.approx(math.sqrt(2.0 * cb * W * EAs * (X2 - l)), rel=1e-10)
    assert r2.H_anchor == 0.0


def test_on_seabed_meets_lifted_fairlead():
    # span_z -> 0+: forces tend to the on-seabed ones
    a = solve_segment(300.3, 0.0, 300.0, EA, W)
    b = solve_segment(300.3, 1e-6, 300.0, EA, W)
    assert b.H_fairlead == pytest.approx(a.H_fairlead, rel=1e-5)
    assert abs(b.V_fairlead) < 1e-3 * a.H_fairlead


def test_touchdown_zero_anchor_tension_under_friction():
    # Jonkman NREL/TP-500-41958 eq 4-9/4-10 forward; friction capacity cb w L_B > H: anchor slack
    H, V, cb = 1.2e5, 3e5, 1.0
    LB = L - V / W
    X = LB + H / W * math.asinh(V / H) + H * L / EA
    x0 = LB - H / (cb * W)
    X += cb * W / (2 * EA) * (-LB * LB + x0 * max(x0, 0.0))
    Z = H / W * (math.sqrt(1 + (V / H) ** 2) - 1) + V * V / (2 * EA * W)
    r = solve_segment(X, Z, L, EA, W, cb)
    assert r.branch == "touchdown, anchor slack"
    assert r.H_anchor == 0.0 and r.V_anchor == 0.0
    assert r.H_fairlead == pytest.approx(H, rel=RTOL) and r.V_fairlead == pytest.approx(V, rel=RTOL)


def test_u_shape_symmetric_closed_form():
    # anchor and fairlead both 60 m above a flat seabed: symmetric U, each side a catenary leaving
    # the seabed tangentially; H is common (no friction), V_B = -V_A = w l.
    ha = 60.0
    X = 900.0
    r = solve_segment(X, 0.0, L, EA, W, 0.7, anchor_height=ha)      # friction ignored off the seabed
    assert r.branch == "U-shape"
    assert r.H_anchor == pytest.approx(r.H_fairlead, rel=1e-12)
    assert r.V_anchor == pytest.approx(-r.V_fairlead, rel=1e-9)
    H = r.H_fairlead
    l = r.V_fairlead / W
    z, x = _rise_span(H, l, W, EA)
    assert z == pytest.approx(ha, rel=1e-9)
    lying = L - 2.0 * l
    assert r.grounded_length == pytest.approx(lying, rel=1e-8)
    assert 2.0 * x + lying * (1.0 + H / EA) == pytest.approx(X, rel=1e-10)


def test_u_shape_meets_suspended():
    # lowering the seabed under a U-shaped line: contact length -> 0 and the forces tend to the
    # free catenary's (which does not depend on the seabed)
    X, Z = 900.0, 0.0
    free = solve_segment(X, Z + 400.0, L, EA, W)                    # anchor on a seabed 400 m lower ...
    r = solve_segment(X, Z + 400.0, L, EA, W, anchor_height=0.0)
    assert r.branch == free.branch
    # the free hanging shape for anchor 2 m above its lowest point's seabed: find the clearance
    sus = solve_segment(X, 0.0, L, EA, W, anchor_height=300.0)
    assert sus.branch == "suspended"
    sag = -min(sus.profile[2])                                      # lowest point below the anchor
    just_off = solve_segment(X, 0.0, L, EA, W, anchor_height=sag * (1 + 1e-7))
    just_on = solve_segment(X, 0.0, L, EA, W, anchor_height=sag * (1 - 1e-7))
    assert just_off.branch == "suspended" and just_on.branch == "U-shape"
    assert just_on.H_fairlead == pytest.approx(just_off.H_fairlead, rel=1e-5)
    assert just_on.V_fairlead == pytest.approx(just_off.V_fairlead, rel=1e-5)


def test_suspended_line_ignores_a_deeper_seabed():
    a = solve_segment(1200.0, 900.0, L * 1.55, EA, W)
    b = solve_segment(1200.0, 900.0, L * 1.55, EA, W, anchor_height=50.0)
    assert a.branch == "suspended" == b.branch
    assert b.H_fairlead == pytest.approx(a.H_fairlead, rel=1e-12)
    assert b.V_fairlead == pytest.approx(a.V_fairlead, rel=1e-12)


@pytest.mark.parametrize("slope", [4.0, -6.0])
def test_sloped_seabed_mirror(slope):
    # the same line seen from its other end: anchor height and fairlead height swap, the slope
    # and span_z change sign, the segments reverse; forces mirror (H same, V sign flips).
    segs = [dict(length=300.0, w=2500.0, EA=1.3e9), dict(length=800.0, w=400.0, EA=4e8)]
    X, ha, hb = 1060.0, 40.0, 120.0
    t = math.tan(math.radians(slope))
    Z = hb - ha + X * t
    a = solve_line(segs, X, Z, anchor_height=ha, seabed_slope_deg=slope)
    b = solve_line(segs[::-1], X, -Z, anchor_height=hb, seabed_slope_deg=-slope)
    assert a.branch == "U-shape" == b.branch
    assert b.H_fairlead == pytest.approx(a.H_anchor, rel=1e-9)
    assert b.V_fairlead == pytest.approx(-a.V_anchor, rel=1e-8)
    assert b.H_anchor == pytest.approx(a.H_fairlead, rel=1e-9)
    assert a.grounded_length == pytest.approx(b.grounded_length, rel=1e-8)
    # vertical balance over the whole line: the seabed carries the weight of the contact part
    # (frictionless: along the slope the tension changes by w sin(a) per metre of contact)


def test_sloped_seabed_lying_line_closed_form():
    # both ends on a seabed rising 5 deg toward the fairlead, friction 0.3 (>= tan 5 deg):
    # T falls toward the anchor by w (sin a + cb cos a) per metre
    a = math.radians(5.0)
    cb, l = 0.3, 300.0
    D = 300.5
    r = solve_segment(D * math.cos(a), D * math.sin(a), l, 1e8, W, cb, seabed_slope_deg=5.0)
    rate = W * (math.sin(a) + cb * math.cos(a))
    T = 1e8 * (D - l) / l + 0.5 * rate * l
    assert r.tension == pytest.approx(T, rel=1e-10)
    assert r.V_fairlead / r.H_fairlead == pytest.approx(math.tan(a), rel=1e-12)


def test_frictionless_slope_piles_the_slack_line_at_the_anchor():
    # seabed rising 5 deg toward the fairlead, no friction, 860 m of chain over a 500 m span:
    # the part that would be slack slides down and piles at the anchor; above the pile the line
    # lies taut with tension w sin(a) per metre of lying length (0 at the pile), leaves the seabed
    # tangentially (T = H / cos a) and hangs as a catenary whose bottom slope is tan(a).
    a = math.radians(5.0)
    X = 500.0
    Z = 180.0 + X * math.tan(a)
    r = solve_segment(X, Z, 860.0, EA, W, seabed_slope_deg=5.0)
    assert r.branch == "touchdown, piled at the anchor"
    H, V = r.H_fairlead, r.V_fairlead
    assert r.H_anchor == 0.0 and r.V_anchor == 0.0
    lt = H / math.cos(a) / (W * math.sin(a))                      # taut lying length
    Dt = lt + W * math.sin(a) * lt * lt / (2 * EA)                  # its extent along the slope
    Vb = H * math.tan(a)
    ls = (V - Vb) / W                                                # suspended length
    Xs = H / W * (math.asinh(V / H) - math.asinh(Vb / H)) + H * ls / EA
    Zs = H / W * (math.sqrt(1 + (V / H) ** 2) - math.sqrt(1 + (Vb / H) ** 2)) + (Vb * ls + W * ls * ls / 2) / EA
    assert Xs + Dt * math.cos(a) == pytest.approx(X, rel=1e-9)
    assert Zs + Dt * math.sin(a) == pytest.approx(Z, rel=1e-9)
    assert r.grounded_length == pytest.approx(860.0 - ls, rel=1e-9)


def test_clump_weight_lands_on_seabed():
    # a clump resting on the seabed at the connection: the upper segment leaves it at a kink with
    # 0 < V < P at its bottom, the anchor segment lies flat (no friction: H_anchor = H_fairlead).
    # Forward closed form: upper segment from the textbook catenary (Irvine eqs 2.26-2.27).
    P, H, Vb = 3e5, 2e5, 1.5e5
    l2 = 600.0
    Vf = Vb + W * l2
    X2 = H / W * (math.asinh(Vf / H) - math.asinh(Vb / H)) + H * l2 / EA
    Z2 = H / W * (math.sqrt(1 + (Vf / H) ** 2) - math.sqrt(1 + (Vb / H) ** 2)) + (Vb * l2 + W * l2 * l2 / 2) / EA
    X = 400.0 * (1.0 + H / EA) + X2
    segs = [dict(length=400.0, w=W, EA=EA), PointBody(P), dict(length=l2, w=W, EA=EA)]
    r = solve_line(segs, X, Z2)
    assert r.H_fairlead == pytest.approx(H, rel=RTOL) and r.V_fairlead == pytest.approx(Vf, rel=RTOL)
    assert r.grounded_length == pytest.approx(400.0, rel=1e-12)
    assert r.H_anchor == pytest.approx(H, rel=1e-12) and r.V_anchor == 0.0
    # with the clump lifted (fairlead higher), vertical balance includes it
    r2 = solve_line(segs, 700.0, 700.0)
    assert r2.grounded_length == 0.0
    assert r2.V_fairlead - r2.V_anchor == pytest.approx(W * 1000.0 + P, rel=1e-10)


def test_buoy_in_suspended_line_and_mapping_spelling():
    # mapping {"buoyancy": B} equals PointBody(-B); the rope above the buoy sags without touching
    segs = [dict(length=400.0, w=2000.0, EA=1e9), {"buoyancy": 4e5}, dict(length=900.0, w=300.0, EA=2e8)]
    a = solve_line(segs, 1100.0, 500.0)
    b = solve_line([segs[0], PointBody(-4e5), segs[2]], 1100.0, 500.0)
    assert a.H_fairlead == b.H_fairlead and a.V_fairlead == b.V_fairlead
    grounded_w = 2000.0 * a.grounded_length
    assert a.V_fairlead - a.V_anchor == pytest.approx(2000.0 * 400.0 + 300.0 * 900.0 - 4e5 - grounded_w, rel=1e-9)


def test_vertical_line_folded_above_seabed():
    # anchor 300 m above the seabed, fairlead 100 m below the anchor, both on one vertical:
    # the line hangs down from both ends to a lowest point (H = 0): V_A = -w l_A, V_B = w l_B with
    # l_A + l_B = L and the two hangs' heights differing by 100 m (elastic bar closed form).
    r = solve_segment(0.0, -100.0, 400.0, EA, W, anchor_height=300.0)
    assert r.branch == "vertical"
    lA, lB = -r.V_anchor / W, r.V_fairlead / W
    assert lA + lB == pytest.approx(400.0, rel=1e-12)
    hA = lA + W * lA * lA / (2 * EA)
    hB = lB + W * lB * lB / (2 * EA)
    assert hA - hB == pytest.approx(100.0, rel=1e-10)


@pytest.mark.parametrize("case", [
    dict(X=900.0, Z=200.0),                                   # touchdown
    dict(X=900.0, Z=200.0, cb=0.5),                           # touchdown, anchor slack
    dict(X=800.0, Z=150.0, anchor_height=50.0),               # U-shape
    dict(X=800.0, Z=-60.0, anchor_height=150.0),              # U-shape, solved reversed
    dict(X=800.0, Z=-60.0, anchor_height=150.0, seabed_slope_deg=-4.0),
    dict(X=900.0, Z=280.0, cb=0.3, seabed_slope_deg=5.0),     # sloped touchdown
    dict(X=500.0, Z=700.0, w=-100.0),                         # buoyant, suspended
    dict(X=500.0, Z=180.0, L=860.0),                          # slack
])
def test_stiffness_vs_central_differences(case):
    c = dict(case)
    X, Z = c.pop("X"), c.pop("Z")
    Ll, w, cb = c.pop("L", L), c.pop("w", W), c.pop("cb", 0.0)
    K = solve_segment(X, Z, Ll, EA, w, cb, **c).stiffness
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p = solve_segment(X + dx, Z + dz, Ll, EA, w, cb, **c)
        m = solve_segment(X - dx, Z - dz, Ll, EA, w, cb, **c)
        fd[0, j] = (p.H_fairlead - m.H_fairlead) / (2 * d)
        fd[1, j] = (p.V_fairlead - m.V_fairlead) / (2 * d)
    assert np.all(np.isfinite(K))
    assert np.allclose(K, fd, rtol=1e-5, atol=1e-5 * np.abs(K).max())


@pytest.mark.parametrize("kwargs, field", [
    (dict(anchor_height=-1.0), "anchor_height"),
    (dict(seabed_slope_deg=60.0), "seabed_slope_deg"),
    (dict(seabed_slope_deg=10.0), "below the seabed"),        # fairlead under a rising seabed
])
def test_bad_geometry_is_named(kwargs, field):
    with pytest.raises(CatenaryError, match=field):
        solve_segment(900.0, 100.0, 1000.0, EA, W, **kwargs)


def test_not_covered_is_refused_with_reason():
    # a U-shaped slack line on a frictionless slope would slide (not covered)
    with pytest.raises(CatenaryError, match="slide"):
        solve_segment(500.0, 0.0, 860.0, EA, W, anchor_height=30.0, seabed_slope_deg=3.0)
    # a buoyant segment between two points on the seabed does not lie on it: it floats up as an
    # inverted catenary, each end carrying half the buoyancy; span = 2 (H/|w|) asinh(|w| L / (2H))
    # + H L / EA (the classical catenary, Irvine eq 2.27, symmetric about its apex)
    r = solve_segment(200.0, 0.0, 300.0, EA, -10.0)
    assert r.branch == "suspended" and r.V_fairlead == pytest.approx(-1500.0, rel=1e-12)
    H = r.H_fairlead
    assert 2.0 * H / 10.0 * math.asinh(1500.0 / H) + H * 300.0 / EA == pytest.approx(200.0, rel=1e-12)
    # a point body at the line's end is not a connection
    with pytest.raises(CatenaryError, match="between two segments"):
        solve_line([dict(length=100.0, w=W, EA=EA), PointBody(1e4)], 50.0, 50.0)


def test_batched_paths_equal_the_scalar_one_in_every_branch():
    # the vectorised path (closed-form slack, Newton for contact) and its scalar fallback give
    # what solve_segment / solve_line give point by point
    from symmoor.catenary import solve_line_grid, solve_segments
    X = np.array([500.0, 800.0, 1200.0, 0.0, 300.3, 200.0])
    Z = np.array([180.0, 300.0, 900.0, 1000.1, 0.0, 0.0])
    Ls = np.array([860.0, 1000.0, 1600.0, 1000.0, 300.0, 300.0])
    sol = solve_segments(X, Z, Ls, EA, W)
    for i in range(X.size):
        r = solve_segment(X[i], Z[i], Ls[i], EA, W)
        assert sol.H_fairlead[i] == pytest.approx(r.H_fairlead, rel=1e-10, abs=1e-9)
        assert sol.V_fairlead[i] == pytest.approx(r.V_fairlead, rel=1e-10, abs=1e-9)
        assert sol.grounded_length[i] == pytest.approx(r.grounded_length, rel=1e-10, abs=1e-9)
        assert np.allclose(sol.stiffness[i], r.stiffness, rtol=1e-8, atol=1e-6 * np.abs(r.stiffness).max())
    segs = [dict(length=300.0, w=2500.0, EA=1.3e9), dict(length=800.0, w=300.0, EA=3e8),
            dict(length=150.0, w=2500.0, EA=1.3e9)]
    R = np.array([200.0, 700.0, 1100.0])
    g = solve_line_grid(segs, R, 400.0)
    for i, x in enumerate(R):
        r = solve_line(segs, x, 400.0)
        assert g.V_fairlead[i] == pytest.approx(r.V_fairlead, rel=1e-10)
        assert g.H_fairlead[i] == pytest.approx(r.H_fairlead, rel=1e-10, abs=1e-9)
        assert g.stiffness[i, 1, 1] == pytest.approx(r.stiffness[1, 1], rel=1e-8)
    assert solve_line(segs, 200.0, 400.0).branch == "slack"


@pytest.mark.parametrize("cb", [0.0, 0.1])
@pytest.mark.parametrize("D", [900.0, 1000.5])
def test_line_on_a_seabed_falling_to_the_fairlead_slides_and_piles_there(cb, D):
    # seabed falling 10 deg toward the fairlead, friction below tan(10 deg), both ends on it: the
    # line slides down and piles at the fairlead; from the anchor it is taut, its tension falling
    # by q = w (sin 10 - cb cos 10) per metre to zero at the pile, so the taut length x closes the
    # along-slope span D: x + q x^2 / (2 EA) = D, anchor tension q x (force balance of the taut
    # part). D = 1000.5 > L: longer than the line, still within its own-weight stretch (this
    # used to return a line with no tension that did not reach the fairlead). The same forces as
    # the fairlead lifted by 1e-7 m (continuity with the slack slide).
    L_, w_, EA_, a = 1000.0, 1000.0, 1e7, math.radians(10.0)
    q = w_ * (math.sin(a) - cb * math.cos(a))
    x = 2.0 * D / (1.0 + math.sqrt(1.0 + 2.0 * q * D / EA_))
    assert x < L_
    X = D * math.cos(a)
    r = solve_segment(X, -X * math.tan(a), L_, EA_, w_, cb, seabed_slope_deg=-10.0)
    assert r.H_fairlead == 0.0 and r.V_fairlead == 0.0
    assert math.hypot(r.H_anchor, r.V_anchor) == pytest.approx(q * x, rel=1e-9)
    assert r.V_anchor / r.H_anchor == pytest.approx(-math.tan(a), rel=1e-12)
    up = solve_segment(X, -X * math.tan(a) + 1e-7, L_, EA_, w_, cb, seabed_slope_deg=-10.0)
    assert up.H_anchor == pytest.approx(r.H_anchor, rel=1e-6)
    assert up.V_fairlead == pytest.approx(r.V_fairlead, abs=1e-3)
