"""Lines on a sloped seabed with friction (anchor on the seabed) against an independent derivation.

Friction sense. Take the arc length s from the anchor, a the seabed slope (positive: rising
toward the fairlead), T(s) the tension in the lying line. The forces along the seabed on an
element ds: T(s + ds) toward the fairlead, T(s) toward the anchor, the weight's component
-w sin(a) ds (downhill is toward the anchor when a > 0) and the friction f ds, |f| <= cb w cos(a),
positive toward the fairlead. Balance: dT/ds = w sin(a) - f. A lying line that is taut is pulled
toward the fairlead (by the fairlead, and on a seabed falling toward the fairlead also by its own
weight): the friction opposes that impending motion, f = -cb w cos(a) (toward the anchor), so

    dT/ds = w (sin(a) + cb cos(a)).

Rising toward the fairlead the tension drops toward the anchor; where it reaches zero the rest
stays where it lies when cb cos(a) >= |sin(a)| (held), else it slides down and piles at the anchor
(no extent). Falling toward the fairlead with cb cos(a) < |sin(a)| the tension rises toward the
anchor: a slack line (H = 0) slides down to the foot of the fairlead's hang and piles there, the
anchor's side of the line taut with zero tension where the pile starts. The suspended part is
Irvine's elastic catenary (Cable Structures, eqs 2.26-2.27), written here again. The solver's
fairlead forces are shot down the line with these rules and must close at the anchor with the
solver's anchor tension and grounded length.
"""

import math
import random
from collections import Counter

import pytest
from scipy.optimize import brentq

from symmoor import catenary_scalar as cs


def _irvine(H, Vt, l, w, EA):
    # elastic catenary piece: top vertical tension Vt, unstretched length l -> span, rise
    Vb = Vt - w * l
    dx = H * l / EA + H / w * (math.asinh(Vt / H) - math.asinh(Vb / H))
    dz = (Vt * Vt - Vb * Vb) / (2.0 * w * EA) + (math.hypot(H, Vt) - math.hypot(H, Vb)) / w
    return dx, dz


def _shoot(segs, cb, slope, H, VB, P=None):
    """From the fairlead forces down to the anchor: (x, z) of the suspended part, along-slope
    extent of the lying part, anchor tension, arc of the touchdown from the anchor, whether it
    touches down at a clump weight. ``P[i]``: clump weight at the top of segment i (N)."""
    a = math.radians(slope)
    ca, sa, Ht = math.cos(a), math.sin(a), H * math.tan(a)
    held = cb * ca >= abs(sa)
    P = P or [0.0] * (len(segs) - 1)
    S = [0.0]
    for seg in segs:
        S.append(S[-1] + seg[0])
    x = z = 0.0
    V, T = VB, None
    for i in range(len(segs) - 1, -1, -1):
        l, w, EA = segs[i]
        if V - w * l > Ht:
            dx, dz = _irvine(H, V, l, w, EA)
            x, z, V = x + dx, z + dz, V - w * l
            if i and V - P[i - 1] <= Ht:
                # the clump at the foot of segment i rests on the seabed: its balance normal to the
                # slope gives the normal force N = cos(a) (P - (V - H tan a)), along the slope the
                # lying line's tension T = H cos(a) + (V - P) sin(a) - cb N (friction toward the anchor)
                T = H * ca + (V - P[i - 1]) * sa - cb * ca * (P[i - 1] - (V - Ht))
                s_td, top = S[i], i - 1
                break
            V -= P[i - 1] if i else 0.0
            continue
        ls = (V - Ht) / w                            # touches down tangentially: V = H tan(a)
        dx, dz = _irvine(H, V, ls, w, EA)
        x, z = x + dx, z + dz
        T, s_td, top = H / ca, S[i] + l - ls, i
        break
    if T is None:
        return None
    conn = T != H / ca
    D, zero, T = 0.0, T <= 0.0, max(T, 0.0)          # friction at the clump may hold all of it
    for i in range(top, -1, -1):
        l, w, EA = segs[i]
        l = min(l, s_td - S[i])
        r = w * (sa + cb * ca)                        # dT/ds
        if zero:
            D += l if held else 0.0
        elif r > 0.0 and T <= r * l:
            l0 = T / r
            D += l0 + T * T / (2.0 * r * EA) + ((l - l0) if held else 0.0)
            T, zero = 0.0, True
        else:
            D += l + (T * l - 0.5 * r * l * l) / EA
            T -= r * l
        if i and not zero:                            # a clump lying on the seabed
            dT = P[i - 1] * (sa + cb * ca)
            T, zero = (0.0, True) if 0.0 < dT and T <= dT else (T - dT, False)
    return x, z, D, T, s_td, conn


def _taut_from_anchor(segs, TA, k, lmax):
    """Along-slope extent of the anchor's side of the line with anchor tension TA and dT/ds =
    w k < 0 until the tension is zero (or lmax of line): extent, arc where T = 0 (or None)."""
    T, D, s = TA, 0.0, 0.0
    for l, w, EA in segs:
        r = w * k
        l = min(l, lmax - s)
        if l <= 0.0:
            break
        if T + r * l <= 0.0:
            l0 = -T / r
            return D + l0 + T * T / (-2.0 * r * EA), s + l0
        D += l + (T * l + 0.5 * r * l * l) / EA
        T, s = T + r * l, s + l
    return D, None


def _closure(TA, segs, k, lmax, D):
    return _taut_from_anchor(segs, TA, k, lmax)[0] - D


def _hang(segs, VB):
    # vertical hang of weight VB from the fairlead, zero tension at its foot: height, length
    V, h, lt = VB, 0.0, 0.0
    for l, w, EA in reversed(segs):
        ll = min(l, V / w)
        h, lt, V = h + ll + (V * ll - 0.5 * w * ll * ll) / EA, lt + ll, V - w * ll
        if V <= 1e-12 * VB:
            break
    return h, lt


def _segs(rng):
    n = rng.choice([1, 3])
    return [(rng.uniform(200.0, 800.0), rng.uniform(100.0, 2000.0), 10.0 ** rng.uniform(7.0, 9.5))
            for _ in range(n)]


def _line(segs, cb, slope, P=None):
    return cs.Line([s[0] for s in segs], [s[1] for s in segs], [s[2] for s in segs], P, cb, 0.0, slope)


def test_touchdown_branches_on_sloped_friction_seabed_close_with_the_shot_line():
    # seeded: slope +-15 deg, cb in [0, 1.5], one and three segments (clump weights at some
    # connections), fairlead 2-40 % of the line
    # above the seabed: every touchdown branch (plain, anchor slack, piled at the anchor, on
    # seabeds rising and falling, friction above and below tan(slope))
    rng = random.Random(11)
    seen: Counter = Counter()
    for _ in range(500):
        slope, cb, segs = rng.uniform(-15.0, 15.0), rng.uniform(0.0, 1.5), _segs(rng)
        P = [rng.choice([0.0, rng.uniform(0.0, 300.0) * segs[0][1]]) for _ in segs[1:]]   # clumps
        Lt = sum(s[0] for s in segs)
        a = math.radians(slope)
        X = rng.uniform(0.4, 1.0) * Lt * math.cos(a)
        Z = X * math.tan(a) + rng.uniform(0.02, 0.4) * Lt
        try:
            sol = cs.solve(_line(segs, cb, slope, P), X, Z)
        except cs.NotCovered:
            seen["refused"] += 1
            continue
        if sol.H <= 0.0 or not sol.branch.startswith("touchdown"):
            continue
        x, z, D, TA, s_td, conn = _shoot(segs, cb, slope, sol.H, sol.V, P)
        held = cb * math.cos(a) >= abs(math.sin(a))
        seen[(sol.branch, slope > 0.0, held)] += 1
        seen["at a clump"] += conn
        assert X - x == pytest.approx(D * math.cos(a), abs=1e-9 * Lt)
        assert Z - z == pytest.approx(D * math.sin(a), abs=1e-9 * Lt)
        assert math.hypot(sol.H_A, sol.V_A) == pytest.approx(TA, abs=1e-9 * sol.H)
        assert sol.grounded == pytest.approx(s_td, abs=1e-9 * Lt)
    assert seen["refused"] <= 5 and seen["at a clump"] >= 3, seen
    for key in [("touchdown", True, True), ("touchdown", False, True), ("touchdown", False, False),
                ("touchdown, anchor slack", True, True), ("touchdown, anchor slack", False, True),
                ("touchdown, piled at the anchor", True, False)]:
        assert seen[key] >= 3, (key, seen)


def test_slack_slide_on_a_seabed_falling_to_the_fairlead_is_taut_on_the_anchor_side():
    # seeded: slope -0.5..-15 deg, cb in [0, 1.5], one and three segments, fairlead on the seabed,
    # 1e-7 m above it or up to 30 % of the line: where the line slides and piles at the fairlead,
    # the hang closes the height and the anchor's side of the line (its own w and EA) the span
    rng = random.Random(12)
    n_slides = Counter()
    for _ in range(300):
        slope, cb, segs = -rng.uniform(0.5, 15.0), rng.uniform(0.0, 1.5), _segs(rng)
        Lt = sum(s[0] for s in segs)
        a = math.radians(slope)
        ca, sa = math.cos(a), math.sin(a)
        X = rng.uniform(0.3, 1.02) * Lt * ca
        hB = rng.choice([0.0, 1e-7, rng.uniform(0.0, 0.3) * Lt])
        sol = cs.solve(_line(segs, cb, slope), X, X * math.tan(a) + hB)
        if sol.branch != "slack, piled at the fairlead":
            continue
        n_slides[len(segs)] += 1
        h, lB = _hang(segs, sol.V)
        assert h == pytest.approx(hB, abs=1e-9 * Lt)
        k = sa + cb * ca                              # dT/ds = w k < 0: rises toward the anchor
        W = sum(l * w for l, w, _ in segs)
        TA = brentq(_closure, 0.0, 10.0 * W, args=(segs, k, Lt - lB, X / ca), xtol=1e-10, rtol=1e-14)
        assert _taut_from_anchor(segs, TA, k, Lt - lB)[1] is not None         # a pile is left
        assert math.hypot(sol.H_A, sol.V_A) == pytest.approx(TA, rel=1e-9, abs=1e-6)
        assert sol.V_A / sol.H_A == pytest.approx(math.tan(a), rel=1e-12)
        assert sol.grounded == pytest.approx(Lt - lB, abs=1e-9 * Lt)
    assert n_slides[1] >= 5 and n_slides[3] >= 10, n_slides


def test_slack_slide_of_chain_polyester_chain_pulls_on_the_anchor_chain():
    # seabed falling 10 deg toward the fairlead, cb 0.05 < tan(10 deg); chain 600 m (1000 N/m,
    # EA 1e9), polyester 500 m (50 N/m, EA 1e8), chain 300 m; fairlead 50 m above the seabed,
    # along-slope span 400 m. The bottom chain lies taut from the anchor over x, zero tension at
    # x, the rest piled at the foot of the 50 m hang: x + q x^2 / (2 EA) = 400, anchor tension
    # q x with q = w (sin 10 - cb cos 10) (the force balance of the taut part). Before, the taut
    # part was taken from the segments next to the hang (top chain and polyester): 36 % less.
    a, cb = math.radians(10.0), 0.05
    q = 1000.0 * (math.sin(a) - cb * math.cos(a))
    x = 2.0 * 400.0 / (1.0 + math.sqrt(1.0 + 2.0 * q * 400.0 / 1e9))
    line = cs.Line([600.0, 500.0, 300.0], [1000.0, 50.0, 1000.0], [1e9, 1e8, 1e9], None, cb, 0.0, -10.0)
    X = 400.0 * math.cos(a)
    sol = cs.solve(line, X, -X * math.tan(a) + 50.0)
    assert sol.branch == "slack, piled at the fairlead"
    assert math.hypot(sol.H_A, sol.V_A) == pytest.approx(q * x, rel=1e-12)
    bed = [p for p in sol.pieces if p[0] == "bed"]
    assert [p[1] for p in bed] == [0] and bed[0][2] == pytest.approx(x, rel=1e-12)
    # the anchor's stiffness along the slope: dT_A/dD = q / (1 + q x / EA) (the closed form above)
    assert sol.dA[0][0] == pytest.approx(q / (1.0 + q * x / 1e9), rel=1e-9)


def test_forces_continuous_as_the_fairlead_leaves_a_sloped_friction_seabed():
    # seeded: both ends on the seabed, then the fairlead 1e-7 m above it (a different branch:
    # seabed -> touchdown, seabed-slack -> slack, ...); spans near the line's stretched length.
    # The forces may move by the square-root law of a line lifted off the seabed,
    # dV ~ sqrt(2 w T dz), never jump (the old mirror solve: 238 vs 66 kN)
    rng = random.Random(13)
    pairs: Counter = Counter()
    for _ in range(150):
        slope, cb, segs = rng.uniform(-15.0, 15.0), rng.uniform(0.0, 1.5), _segs(rng)
        Lt, W = sum(s[0] for s in segs), sum(l * w for l, w, _ in segs)
        line = _line(segs, cb, slope)
        X = Lt * line.ca * (1.0 + rng.uniform(-0.02, 0.3) * W / min(s[2] for s in segs))
        try:
            s0 = cs.solve(line, X, X * line.t)
            s1 = cs.solve(line, X, X * line.t + 1e-7)
        except cs.NotCovered as e:
            assert "strain" in str(e)
            continue
        pairs[(s0.branch, s1.branch)] += 1
        T0 = math.hypot(s0.H, s0.V)
        tol = 10.0 * math.sqrt(2.0 * segs[-1][1] * T0 * 1e-7) + 1e-9 * W
        assert math.hypot(s1.H_A, s1.V_A) == pytest.approx(math.hypot(s0.H_A, s0.V_A), abs=tol)
        assert math.hypot(s1.H, s1.V) == pytest.approx(T0, abs=tol)
    for key in [("seabed", "touchdown"), ("seabed", "touchdown, anchor slack"),
                ("seabed", "touchdown, piled at the anchor"), ("seabed-slack", "slack")]:
        assert pairs[key] >= 3, (key, pairs)


@pytest.mark.parametrize("slope, cb", [(-10.0, 0.05), (-10.0, 0.5), (10.0, 0.05), (10.0, 0.5), (0.0, 0.3)])
@pytest.mark.parametrize("hB", [0.0, 1e-7, 30.0])
def test_forces_continuous_across_branch_boundaries_in_span(slope, cb, hB):
    # three segments (chain, polyester, chain): sweep the span from slack to taut; wherever the
    # branch changes between two spans, bisect to 1e-9 m and compare the forces there (at most
    # 1e-3 of the line's weight apart: the old mirror solve jumped by a quarter of it)
    segs = [(400.0, 1000.0, 5e8), (500.0, 60.0, 5e7), (300.0, 1000.0, 5e8)]
    line = _line(segs, cb, slope)
    W = sum(l * w for l, w, _ in segs)

    def at(X):
        s = cs.solve(line, X, X * line.t + hB)
        pieces = s.pieces[1] if s.pieces[0] == "reversed" else s.pieces
        kind = (s.branch, any(p[0] == "pile" for p in pieces))      # a pile vanishing counts too
        return kind, math.hypot(s.H_A, s.V_A), math.hypot(s.H, s.V)

    spans = [line.ca * 1200.0 * f for f in (0.5, 0.8, 0.95, 0.99, 0.995, 1.0, 1.002, 1.005, 1.01, 1.02)]
    prev = (spans[0], at(spans[0]))
    changes = 0
    for X in spans[1:]:
        cur = (X, at(X))
        if cur[1][0] != prev[1][0]:
            lo, hi = prev[0], cur[0]
            blo = prev[1][0]
            while hi - lo > 1e-9:
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if at(mid)[0] == blo else (lo, mid)
            a, b = at(lo), at(hi)
            # square-root laws at the kinks (taut lying line held by friction: T = sqrt(2 r EA dD);
            # a line lifted off the seabed: dV ~ sqrt(2 w T dz)), never a jump
            tol = 10.0 * math.sqrt(2.0 * 1000.0 * (5e8 + max(a[2], b[2])) * 1e-9) + 1e-6 * W
            assert b[1] == pytest.approx(a[1], abs=tol), (a, b)
            assert b[2] == pytest.approx(a[2], abs=tol), (a, b)
            changes += 1
        prev = cur
    assert changes >= 1


def test_closed_form_fast_path_equals_the_general_solve_on_sloped_friction_seabeds():
    # solve_single (one segment, closed-form branches) against solve on Line: both ends on the
    # seabed and the slack hang, slopes +-15 deg, cb in [0, 1.5]
    rng = random.Random(14)
    fast = 0
    for _ in range(200):
        slope, cb = rng.uniform(-15.0, 15.0), rng.uniform(0.0, 1.5)
        L_, w_, EA_ = rng.uniform(200.0, 1500.0), rng.uniform(100.0, 2000.0), 10.0 ** rng.uniform(7.0, 9.5)
        a = math.radians(slope)
        X = L_ * math.cos(a) * rng.uniform(0.5, 1.0 + 2.0 * w_ * L_ / EA_)
        Z = X * math.tan(a) + rng.choice([0.0, 1e-7, rng.uniform(0.0, 0.3) * L_])
        s = cs.solve_single(X, Z, L_, w_, EA_, cb, 0.0, slope)
        try:
            g = cs.solve(cs.Line([L_], [w_], [EA_], None, cb, 0.0, slope), X, Z)
        except cs.NotCovered:
            assert s is None
            continue
        if s is None:
            continue
        fast += 1
        assert s.branch == g.branch
        for u, v in [(s.H, g.H), (s.V, g.V), (s.H_A, g.H_A), (s.V_A, g.V_A)]:
            assert u == pytest.approx(v, rel=1e-9, abs=1e-9 * w_ * L_)
        assert s.grounded == pytest.approx(g.grounded, rel=1e-12)
    assert fast >= 50


def _down(segs, P, s0, V, H, target):
    """Suspended from arc s0 (vertical tension V there) toward the anchor until V falls to
    ``target`` after having been above it: x, z, arc where it stops (0: the anchor)."""
    S = [0.0]
    for seg in segs:
        S.append(S[-1] + seg[0])
    x = z = 0.0
    s, armed = s0, V > target
    i = max(j for j in range(len(segs)) if S[j] < s0)
    while True:
        l, w, EA = segs[i]
        if armed and V - w * (s - S[i]) <= target:
            ls = (V - target) / w
            dx, dz = _irvine(H, V, ls, w, EA)
            return x + dx, z + dz, s - ls
        dx, dz = _irvine(H, V, s - S[i], w, EA)
        x, z, V, s = x + dx, z + dz, V - w * (s - S[i]), S[i]
        if i == 0:
            return x, z, 0.0
        V -= P[i - 1]
        armed = armed or V > target
        i -= 1


def _lie(segs, P, s0, s1, T, slope, cb):
    """Lying from arc s0 (tension T) down to arc s1 < s0 with the friction rule of the module
    docstring: along-slope extent, tension at s1."""
    a = math.radians(slope)
    sa, ca = math.sin(a), math.cos(a)
    held = cb * ca >= abs(sa)
    S = [0.0]
    for seg in segs:
        S.append(S[-1] + seg[0])
    D, zero = 0.0, False
    for i in range(len(segs) - 1, -1, -1):
        lo, hi = max(S[i], s1), min(S[i + 1], s0)
        if hi <= lo:
            continue
        l, w, EA = hi - lo, segs[i][1], segs[i][2]
        r = w * (sa + cb * ca)
        if zero:
            D += l if held else 0.0
        elif r > 0.0 and T <= r * l:
            l0 = T / r
            D += l0 + T * T / (2.0 * r * EA) + ((l - l0) if held else 0.0)
            T, zero = 0.0, True
        else:
            D += l + (T * l - 0.5 * r * l * l) / EA
            T -= r * l
    return D, T


def test_lifted_arch_on_sloped_friction_seabed_closes_with_the_shot_line():
    # seeded: three segments, a buoy at one connection, slope +-15 deg, cb in [0, 1.5]. Shoot the
    # solver's fairlead forces down to the touchdown, lie with friction to the arch's upper end
    # (taken from the solver's pieces: the shooting parameter), hang the arch with H_a = T cos(a)
    # and V = H_a tan(a) at its top (no friction in the air) until V is H_a tan(a) again (net
    # weight zero), lie to the anchor: the arch's chord must lie on the seabed, the line close at
    # the anchor, and the anchor tension agree
    rng = random.Random(41)
    seen: Counter = Counter()
    for _ in range(150):
        slope, cb = rng.uniform(-15.0, 15.0), rng.uniform(0.0, 1.5)
        a = math.radians(slope)
        ca, sa, t = math.cos(a), math.sin(a), math.tan(a)
        segs = [(rng.uniform(300.0, 800.0), rng.uniform(300.0, 2000.0), 10.0 ** rng.uniform(8.0, 9.5))
                for _ in range(3)]
        j = rng.choice([0, 1])
        P = [0.0, 0.0]
        P[j] = -rng.uniform(0.05, 0.5) * segs[j][1] * segs[j][0]
        Lt = sum(s[0] for s in segs)
        X = rng.uniform(0.6, 1.0) * Lt * ca
        Z = X * t + rng.uniform(0.02, 0.3) * Lt
        try:
            sol = cs.solve(_line(segs, cb, slope, P), X, Z)
        except cs.NotCovered:
            continue
        if sol.branch != "touchdown, lifted arch":
            continue
        arc, s_hi, prev = 0.0, None, None
        for p in sol.pieces[1:]:
            if p[0] == "bed" and prev == "susp":
                s_hi = arc
            arc += p[2] if p[0] in ("bed", "susp", "pile") else 0.0
            prev = p[0]
        x1, z1, s_td = _down(segs, P, Lt, sol.V, sol.H, sol.H * t)
        D1, T_hi = _lie(segs, P, s_td, s_hi, sol.H / ca, slope, cb)
        Ha = T_hi * ca
        x2, z2, s_lo = _down(segs, P, s_hi, Ha * t, Ha, Ha * t)
        D3, TA = _lie(segs, P, s_lo, 0.0, T_hi, slope, cb)
        assert z2 - x2 * t == pytest.approx(0.0, abs=1e-9 * Lt)
        assert x1 + x2 + (D1 + D3) * ca == pytest.approx(X, abs=1e-9 * Lt)
        assert z1 + z2 + (D1 + D3) * sa == pytest.approx(Z, abs=1e-9 * Lt)
        assert math.hypot(sol.H_A, sol.V_A) == pytest.approx(TA, abs=1e-9 * sol.H)
        seen[slope > 0.0, cb * ca >= abs(sa)] += 1
    assert seen[True, True] >= 5 and seen[False, True] >= 5 and seen[True, False] >= 1, seen


def test_lifted_tent_on_sloped_friction_seabed_closes_with_the_shot_line():
    # seeded: three segments, a buoy at one connection, slope +-15 deg, cb in [0.3, 1.5] (the
    # tent needs friction that takes the tension to zero before the buoy). Shoot the fairlead
    # forces to the touchdown, lie with friction to the anchor (zero tension: held, unstretched),
    # except the tent: two vertical legs from the buoy to the seabed, zero tension at the feet, of
    # equal height l + w l^2 / (2 EA) and together as heavy as the buoy's lift (net weight zero)
    rng = random.Random(51)
    seen: Counter = Counter()
    for _ in range(100):
        slope, cb = rng.uniform(-15.0, 15.0), rng.uniform(0.3, 1.5)
        a = math.radians(slope)
        ca, sa, t = math.cos(a), math.sin(a), math.tan(a)
        segs = [(rng.uniform(300.0, 800.0), rng.uniform(300.0, 2000.0), 10.0 ** rng.uniform(8.0, 9.5))
                for _ in range(3)]
        j = rng.choice([0, 1])
        P = [0.0, 0.0]
        P[j] = -rng.uniform(0.02, 0.3) * segs[j][1] * segs[j][0]
        Lt = sum(s[0] for s in segs)
        X = rng.uniform(0.5, 0.9) * Lt * ca
        Z = X * t + rng.uniform(0.02, 0.3) * Lt
        try:
            sol = cs.solve(_line(segs, cb, slope, P), X, Z)
        except cs.NotCovered:
            continue
        if sol.branch != "touchdown, lifted tent":
            continue
        x1, z1, s_td = _down(segs, P, Lt, sol.V, sol.H, sol.H * t)
        D, _ = _lie(segs, P, s_td, 0.0, sol.H / ca, slope, cb)
        (_, wb, EAb), (_, wt, EAt) = segs[j], segs[j + 1]
        lb = brentq(_leg_difference, 0.0, -P[j] / wb, args=(-P[j], wb, EAb, wt, EAt), xtol=1e-12)
        D -= lb + (-P[j] - wb * lb) / wt                  # the legs stand, they do not lie
        assert x1 + D * ca == pytest.approx(X, abs=1e-9 * Lt)
        assert z1 + D * sa == pytest.approx(Z, abs=1e-9 * Lt)
        assert sol.H_A == 0.0 and sol.V_A == 0.0
        seen[slope > 0.0] += 1
    assert seen[True] >= 2 and seen[False] >= 4, seen


def _leg_difference(lb, B, wb, EAb, wt, EAt):
    # height of the tent's leg below the buoy minus the one above, the legs weighing B together
    lt = (B - wb * lb) / wt
    return lb + wb * lb * lb / (2.0 * EAb) - (lt + wt * lt * lt / (2.0 * EAt))
