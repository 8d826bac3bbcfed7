"""A slack line's vertical tent over a buoy whose fairlead-side leg ends at a clump weight: the
leg hangs from the buoy down onto the clump, which rests on the seabed carrying the rest of its
weight, and the line lies slack beyond (``slack, lifted tent``; with friction taking the tension
to zero before the buoy, the same tent in the friction-held part of ``touchdown, lifted tent``).

Statics (H = 0 everywhere in the tent): the anchor-side leg hangs from the buoy down to its foot
``s_lo`` with zero tension there, the fairlead-side leg from the buoy down to the clump, whose
weight ``P`` it carries in part, ``q``; the clump rests with ``P - q``. Unknowns ``s_lo`` and
``q``; equations: the vertical balance of the tent, ``q = B - W(s_lo .. clump)``, and equal
heights of the two legs (both feet on the seabed). Between ``q = 0`` (the leg ending just below the
lying clump: the ordinary tent) and ``q = P`` (the clump lifted whole) the tent ends at the clump.
Before, the solver refused such lines ("a buoy ... would lift the line up to the anchor", 91 of the
400 sampled lines chain / buoy / chain / clump / chain of ``tests/test_catenary_sweep.py``).

References: a closed form of the equal legs (elastic bars hanging under their own weight), and the
independent discretised chain of :func:`oracles.chain_equilibrium` on two sampled lines.
"""

import math

import numpy as np
import pytest
from oracles import chain_equilibrium

from symmoor.catenary import PointBody, solve_line
from symmoor.catenary_scalar import Line, solve

W, EA = 1000.0, 1e9
L1, L2, L3, C = 300.0, 40.0, 600.0, 50e3


def _segs(B, cb=0.0):
    return [dict(length=L1, w=W, EA=EA), PointBody(-B), dict(length=L2, w=W, EA=EA), PointBody(C),
            dict(length=L3, w=W, EA=EA)]


def _line(B, cb=0.0):
    return Line([L1, L2, L3], [W] * 3, [EA] * 3, [-B, C], cb)


def _hang_length(h):
    # elastic bar hanging under its own weight, zero tension at its foot: h = l + w l^2 / (2 EA)
    return (math.sqrt(EA * EA + 2.0 * W * EA * h) - EA) / W


def _closed_form(B):
    """Anchor-side leg l_a and the clump's carried part q: the fairlead-side leg (L2, tension q at
    its foot) rises l2 + (q l2 + w l2^2 / 2) / EA, the anchor-side leg (zero tension at its foot)
    l_a + w l_a^2 / (2 EA); equal heights with q = B - w (l_a + l2): a quadratic in l_a."""
    a = W / (2.0 * EA)
    b = 1.0 + W * L2 / EA
    c = -(L2 + ((B - W * L2) * L2 + 0.5 * W * L2 * L2) / EA)
    la = (-b + math.sqrt(b * b - 4.0 * a * c)) / (2.0 * a)
    return la, B - W * (la + L2)


def _rest(sol):
    return next((p[2] for p in sol.pieces if p[0] == "clump"), None)


def test_tent_ending_at_a_clump_closed_form():
    """Chain 300 m / buoy 120 kN / chain 40 m / clump 50 kN / chain 600 m (w 1 kN/m, EA 1 GN),
    anchor on a flat seabed, fairlead 100 m up, span 600 m: slack (H = 0); the buoy lifts
    l_a ~ 40 m of the anchor chain and the whole 40 m chain, whose leg carries q ~ 40 kN of the
    clump. Checked: forces, grounded length, the tent's height and verticality, the clump's
    resting part."""
    B, h, X = 120e3, 100.0, 600.0
    la, q = _closed_form(B)
    assert 0.0 < q < C
    r = solve_line(_segs(B), X, h, n_points=2000)
    assert r.branch == "slack, lifted tent"
    assert r.H_fairlead == 0.0 and r.H_anchor == 0.0 and r.V_anchor == 0.0
    lh = _hang_length(h)
    assert r.V_fairlead == pytest.approx(W * lh, rel=1e-12)
    assert r.grounded_length == pytest.approx(L1 + L2 + L3 - lh - la - L2, rel=1e-12)
    s, x, z = r.profile
    tent = (s > L1 - la + 1e-6) & (s < L1 + L2 - 1e-6)
    assert z[tent].max() == pytest.approx(la + W * la * la / (2.0 * EA), rel=1e-9)
    assert np.ptp(x[tent]) < 1e-9                                   # vertical legs
    assert abs(z[(s >= L1 + L2) & (s <= L1 + L2 + L3 - lh - 1e-6)]).max() < 1e-9 * h     # lies beyond
    assert _rest(solve(_line(B), X, h)) == pytest.approx(C - q, rel=1e-9)
    assert r.stiffness[0].tolist() == [0.0, 0.0] and np.all(np.isfinite(r.stiffness))


@pytest.mark.parametrize("edge, Ba, Bb", [("the leg reaches the lying clump", 60e3, 100e3),
                                          ("the clump lifts whole", 100e3, 160e3)])
def test_tent_ending_at_a_clump_continuous_in_the_buoy(edge, Ba, Bb):
    """Across both edges of the configuration the tent (grounded length, the clump's carried part)
    is continuous: q -> 0 where the leg's foot reaches the lying clump, q -> P where the clump
    lifts off and the leg runs on into the top chain."""
    X, h = 600.0, 100.0

    def at(B):
        sol = solve(_line(B), X, h)
        rest = _rest(sol)
        return sol.grounded, rest
    inside = "reaches" not in edge            # which end of [Ba, Bb] ends at the clump
    assert (at(Ba)[1] is not None) == inside and (at(Bb)[1] is not None) != inside
    for _ in range(60):
        m = 0.5 * (Ba + Bb)
        if (at(m)[1] is not None) == inside:
            Ba = m
        else:
            Bb = m
    (ga, ra), (gb, rb) = at(Ba), at(Bb)
    assert abs(ga - gb) <= 1e-9 * (L1 + L2 + L3), (ga, gb)
    rest = ra if ra is not None else rb
    assert rest == pytest.approx(0.0 if inside else C, abs=1e-6 * C)


@pytest.mark.parametrize("cb, names", [(0.0, ("slack, lifted tent", "touchdown, lifted arch")),
                                       (0.5, ("slack, lifted tent", "touchdown, lifted tent"))])
def test_tent_ending_at_a_clump_continuous_in_the_span(cb, names):
    """As the fairlead moves out the slack line's lying part runs out (H = 0 -> H > 0): the forces
    are continuous into the arch over the buoy ending at the clump (frictionless) or into the
    friction-held tent, still ending at the clump (cb = 0.5)."""
    B, h = 120e3, 100.0
    la, _ = _closed_form(B)
    Xs = L1 + L2 + L3 - _hang_length(h) - la - L2              # the slack limit (closed form)

    def at(X):
        r = solve_line(_segs(B), X, h, cb, n_points=2)
        return np.array([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor]), r.branch
    Xa, Xb = Xs - 1.0, Xs + 1.0
    assert at(Xa)[1] == names[0] and at(Xb)[1] == names[1]
    for _ in range(60):
        m = 0.5 * (Xa + Xb)
        if at(m)[1] == names[0]:
            Xa = m
        else:
            Xb = m
    assert Xa == pytest.approx(Xs, abs=1e-6)
    fa, fb = at(Xa)[0], at(Xb)[0]
    assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (fa, fb)
    sol = solve(_line(B, cb), Xb + 1.0, h)
    assert _rest(sol) is not None                          # still resting at the clump beyond


# two of the sampled lines (tests/test_catenary_sweep.py, seed 5: lines 0 and 83), frictionless
SAMPLED = [([429.07273155575104, 45.06797325463696, 1194.3632925262212],
            [2481.4403466591327, 2307.7860848612757, 2345.170911839117], 1272993929.8707614,
            [-244504.56838044446, 41140.717451474976], 1128.0753723779433, 374.5230104317447),
           ([258.65988481666005, 53.735226330150745, 957.4972869744894],
            [2957.784040673563, 3061.8336169491686, 3325.9233123423683], 1706036553.0413778,
            [-930756.4546378884, 809416.808647951], 759.8270925273492, 176.95060512103097)]


@pytest.mark.parametrize("case", SAMPLED, ids=["line0", "line83"])
def test_tent_ending_at_a_clump_against_the_discrete_chain(case):
    """The discretised chain (600 links) rests the clump on the seabed at the fairlead-side foot
    of the tent: its contacts (the anchor-side foot, the clump), the fairlead force and the clump's
    reaction agree within what the links resolve (the feet of a slack line move node by node:
    two links, and the weight of two links in the forces)."""
    L, w, EA_, P, X, Z = case
    links = 600                 # (its Newton can stall on the slack heap at some link counts)
    o = chain_equilibrium(L, w, [EA_] * 3, P, 0.0, X, Z, links=links)
    sol = solve(Line(L, w, [EA_] * 3, P), X, Z)
    assert sol.branch == "slack, lifted tent"
    h = sum(L) / links
    tol = 2.0 * h * max(w)
    assert abs(sol.V - o["V_fairlead"]) <= tol and abs(o["H_fairlead"]) <= 1e-3 * tol
    k = [p[0] for p in sol.pieces].index("vert")
    s_lo = sum(p[2] for p in sol.pieces[1:k])                    # the heap below the tent
    on = o["reaction"] > 0.0
    c = o["conn"][1]
    assert on[c] and not on[o["conn"][0]]                        # the clump rests, the buoy is up
    lift = np.flatnonzero(on[: o["conn"][0]])[-1]                # the oracle's anchor-side foot
    assert abs(o["s"][lift] - s_lo) <= 2.0 * h, (o["s"][lift], s_lo)
    rest = o["reaction"][c] - 0.5 * w[2] * (o["s"][c + 1] - o["s"][c])    # less the half link beyond
    assert abs(rest - _rest(sol)) <= tol, (rest, _rest(sol))


def _top_run_tension(sol):
    """Seabed tension at the anchor-side end of the fairlead's seabed run (just above the clump)."""
    bed = [p for p in sol.pieces if p[0] == "bed"][-1]
    return bed[3] - bed[4] * bed[2]


def test_friction_held_tent_at_a_clump_holds_then_arches():
    """cb = 0.5, the same line: beyond the slack limit the friction takes the seabed tension to
    zero before the clump, the tent (independent of the fairlead) stands in the friction-held
    part. Further out tension reaches the clump; the clump's resting part R = P - q holds it by
    friction as long as T <= cb R (the tent pulls the clump only vertically), then an arch with
    H_a > 0 forms. At that boundary the seabed tension above the clump is cb (P - q) of the closed
    form, and the forces are continuous (the stiffness has a kink there: the held run is pulled
    taut on the tent side, the arch opens freely beyond; both one-sided values)."""
    B, h, cb = 120e3, 100.0, 0.5
    _, q = _closed_form(B)
    line = _line(B, cb)
    Xa, Xb = 828.3, 828.7
    a, b = solve(line, Xa, h), solve(line, Xb, h)
    assert a.branch == "touchdown, lifted tent" and b.branch == "touchdown, lifted arch"
    assert 0.0 < _top_run_tension(a) < cb * (C - q)         # held by the clump with tension
    assert _rest(a) == pytest.approx(C - q, rel=1e-9)
    for _ in range(24):                     # to 2e-8 m (Newton needs ~20 iterations at the kink)
        m = 0.5 * (Xa + Xb)
        if solve(line, m, h).branch == a.branch:
            Xa = m
        else:
            Xb = m
    a, b = solve(line, Xa, h), solve(line, Xb, h)
    assert _top_run_tension(a) == pytest.approx(cb * (C - q), rel=1e-6)
    fa, fb = np.array([a.H, a.V, a.H_A, a.V_A]), np.array([b.H, b.V, b.H_A, b.V_A])
    assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (fa, fb)
    assert _rest(b) == pytest.approx(C - q, rel=1e-6)         # the arch starts as the tent
    assert a.K[0][0] > 50.0 * b.K[0][0] > 0.0                 # the kink


@pytest.mark.parametrize("X", [828.4, 829.5], ids=["held tent", "arch, friction of the clump > T"])
def test_friction_held_tent_at_a_clump_stiffness(X):
    """Stiffness against central differences: the tent held by the clump (the seabed run above
    it stretches with the fairlead) and the arch ending at the clump where the friction of the
    whole clump would exceed the tension above it (the arch's lift-off bracket from H_a = 0)."""
    line = _line(120e3, 0.5)
    h = 100.0
    r = solve(line, X, h)
    d = 1e-5
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p, m = solve(line, X + dx, h + dz), solve(line, X - dx, h - dz)
        assert p.branch == m.branch == r.branch
        fd[:, j] = [(p.H - m.H) / (2 * d), (p.V - m.V) / (2 * d)]
    assert np.allclose(r.K, fd, rtol=1e-5, atol=1e-5 * np.abs(fd).max()), (r.K, fd)


# frictionless seabed rising 2.75 deg toward the fairlead (tests/test_catenary_sweep.py, the
# frictionless sloped buoy-before-clump sample, seed 20261219, line 188), fairlead 273.6 m up
PILE = ([460.4741391735066, 100.23063700000653, 1433.5468386476093],
        [1870.1114099862066, 2057.0930094946543, 1346.3360839087474], 618408958.2011957,
        [-707627.2872703593, 1047054.9515423286], 2.7499201591660842, 1250.5230675339435, 333.6905335232729)


def test_tent_over_the_pile_held_by_its_clump():
    """Frictionless rising seabed: the zero-tension part slides to the anchor and piles there, the
    tent over the buoy stands over the pile with its fairlead-side leg ending at the clump, in the
    pile. As the fairlead moves out the seabed run's tension reaches the clump; the pile at the
    anchor holds the clump while that tension is below its resting part's slope weight R sin a
    (refused before over about 18 m of span: "not covered: the arch ... would end at the clump"),
    then an arch forms. Forces continuous at both boundaries; at the second the tension at the
    clump is R sin a."""
    L, w, EA_, P, slope, X0, Z0 = PILE
    line = Line(L, w, [EA_] * 3, P, 0.0, 0.0, slope)

    def at(X):
        return solve(line, X, Z0 + (X - X0) * line.t)
    seen = []
    for Xa, Xb in ((1236.0, 1239.0), (1252.0, 1255.0)):
        a, b = at(Xa), at(Xb)
        held = lambda s: s.branch == "touchdown, lifted tent" and "pile" not in [p[0] for p in s.pieces][5:]  # noqa: E731
        side = (held(a), a.branch)
        assert (held(b), b.branch) != side
        for _ in range(18):                 # to 1e-5 m
            m = 0.5 * (Xa + Xb)
            sm = at(m)
            if (held(sm), sm.branch) == side:
                Xa = m
            else:
                Xb = m
        a, b = at(Xa), at(Xb)
        fa, fb = np.array([a.H, a.V, a.H_A, a.V_A]), np.array([b.H, b.V, b.H_A, b.V_A])
        assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (fa, fb)     # K dX: 2.4e-8 of T
        seen.append((a, b))
    (_, h1), (h2, arch) = seen
    assert held(h1) and held(h2) and arch.branch == "touchdown, lifted arch"
    assert h1.H_A == h1.V_A == 0.0
    assert _top_run_tension(h2) == pytest.approx(_rest(h2) * line.sa, rel=1e-5)


def _short_anchor_chain(L1, B, C):
    return Line([L1, 40.0, 600.0], [W] * 3, [EA] * 3, [-B, C])


@pytest.mark.parametrize("L1, B, C, X", [(60.0, 150e3, 100e3, 660.0), (20.0, 150e3, 200e3, 640.0)])
def test_arch_from_the_anchor_ending_at_a_clump_against_the_discrete_chain(L1, B, C, X):
    """Too little chain below the buoy to balance its lift (60 m or 20 m, the buoy 150 kN, the
    chain to the clump 40 m): the arch over the buoy ending at the clump reaches the anchor and
    lifts it (refused before: "not covered: the arch ... would end at the clump ..."). Against the
    discrete chain (Richardson from 400 and 800 links): end forces within 2e-5 of T, the clump's
    reaction within 1e-4 of its weight."""
    line = _short_anchor_chain(L1, B, C)
    sol = solve(line, X, 60.0)
    assert sol.branch == "touchdown, arch from the anchor" and sol.V_A > 0.0
    L, w = line.L, line.w
    o1, o2 = (chain_equilibrium(L, w, line.EA, line.P, 0.0, X, 60.0, links=k) for k in (400, 800))
    T = math.hypot(sol.H, sol.V)
    for f, key in zip((sol.H, sol.V, sol.H_A, sol.V_A), ("H_fairlead", "V_fairlead", "H_anchor", "V_anchor")):
        assert abs(f - (4.0 * o2[key] - o1[key]) / 3.0) <= 2e-5 * T, key
    c = o2["conn"][1]
    rest = o2["reaction"][c] - 0.5 * w[2] * (o2["s"][c + 1] - o2["s"][c])
    assert abs(rest - _rest(sol)) <= 1e-4 * C, (rest, _rest(sol))


def test_arch_ending_at_a_clump_reaches_the_anchor_continuously():
    """The arch ending at the clump lifts off tangentially from a stretch lying at the anchor
    (with less chain below the buoy than it lifts: the lift-off bracket starts at the anchor),
    until the stretch shrinks to nothing and the arch lifts the anchor: forces continuous there."""
    line = _short_anchor_chain(60.0, 150e3, 100e3)
    Xa, Xb = 600.0, 660.0
    a, b = solve(line, Xa, 60.0), solve(line, Xb, 60.0)
    assert (a.branch, b.branch) == ("touchdown, lifted arch", "touchdown, arch from the anchor")
    assert _rest(a) is not None and _rest(b) is not None
    for _ in range(40):
        m = 0.5 * (Xa + Xb)
        if solve(line, m, 60.0).branch == a.branch:
            Xa = m
        else:
            Xb = m
    a, b = solve(line, Xa, 60.0), solve(line, Xb, 60.0)
    fa, fb = np.array([a.H, a.V, a.H_A, a.V_A]), np.array([b.H, b.V, b.H_A, b.V_A])
    assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (fa, fb)


@pytest.mark.parametrize("X", [600.0, 660.0], ids=["lying stretch at the anchor", "from the anchor"])
def test_arch_ending_at_a_clump_near_the_anchor_stiffness(X):
    line = _short_anchor_chain(60.0, 150e3, 100e3)
    r = solve(line, X, 60.0)
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p, m = solve(line, X + dx, 60.0 + dz), solve(line, X - dx, 60.0 - dz)
        assert p.branch == m.branch == r.branch
        fd[:, j] = [(p.H - m.H) / (2 * d), (p.V - m.V) / (2 * d)]
    assert np.allclose(r.K, fd, rtol=1e-5, atol=1e-5 * np.abs(fd).max()), (r.K, fd)
