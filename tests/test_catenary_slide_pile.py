"""Sloped seabeds that do not hold a zero-tension line (friction below tan(slope)): what slides
down gathers in a pile, and a clump or a buoy at that pile (docs/catenary.md, "Frictionless
slopes").

A. *Rising toward the fairlead, a clump where an arch leaves the seabed whose resting part would
   slide down* (its share of the slope weight, ``(P - c) sin a``, exceeds the tension the arch
   leaves below it): the clump slides down to the anchor with the line below it, which piles
   there, and rests at the pile; the arch over the buoy leaves the seabed at it (``touchdown,
   lifted arch from the clump at the pile``; refused before). The independent reference is
   :func:`oracles.chain_equilibrium` with ``anchor_stop``: the energy minimum of the discretised
   chain on the frictionless slope (a conservative system, so its minimum is the static state)
   with a wall normal to the seabed at the anchor, which is what the model's pile at the anchor
   is (what slides down gathers there and the anchor takes its along-slope weight).
B. *Falling toward the fairlead, a slack line whose buoy lies in the pile at the foot of the
   fairlead's hang*: the buoy stands over the pile as a vertical tent, both legs down into it
   (``slack, piled at the fairlead, tent over the pile``; refused before, "a tent over the pile
   is not covered"). Closed forms (the hang, the taut anchor side, the tent) and the chain's
   energy minimum with the wall at the foot of the hang (``foot_stop``).

Seeded samples of both with a count per branch; closure of every returned solution by the
sweep's own walk (``tests/test_catenary_sweep.py``: its quadrature, its brentq for the arches, the
tents and the start of the taut part).
"""

import collections
import math

import numpy as np
import pytest
from oracles import chain_equilibrium

from symmoor.catenary import CatenaryError, PointBody, solve_line
from symmoor.catenary_scalar import Line, solve
from tests.test_catenary_sweep import _closure_lifted, _clump_lift_cases, _items, _lift_cases, _lifted_sweep

CLUMP_PILE = "touchdown, lifted arch from the clump at the pile"
TENT_PILE = "slack, piled at the fairlead, tent over the pile"
SLIDE_ARCH = "slack, piled at the fairlead, lifted arch"

# two chain / clump / chain / buoy / chain lines on frictionless seabeds rising 1.3 and 1.1 deg
# from a 3600-line sample (seeds 2-7 of the clump/buoy cases of tests/test_catenary_sweep.py with
# slopes 0.5-3 deg) that were refused before: (L, w, EA, P, cb, h_a, slope, X, Z)
A1 = ([394.00817990152837, 51.37007573732692, 1269.2103177225772],
      [1318.5964635853427, 1359.0865986691595, 1482.5247070640544], [1454775175.3776999] * 3,
      [517693.1003115755, -513883.4947496009], 0.0, 0.0, 1.2796522871598408, 1042.0565247526285,
      248.91467943382887)
A2 = ([472.9474544918824, 80.10248609619077, 1377.412144570803],
      [1105.151140894487, 1210.8143567656368, 829.6519886368469], [1613715524.7065222] * 3,
      [609008.3438108416, -458906.2681715107], 0.0, 0.0, 1.1190532780722977, 1209.1497184508935,
      173.57560049987532)
# chain 400 m / buoy 50 kN / chain 400 m, w 1000 N/m, EA 1e9 N, seabed falling 3 deg toward the
# fairlead, frictionless, the fairlead 100 m above the seabed (tests/test_catenary_sweep.py:
# test_slide_with_an_arch has the same line at a span of 600 m, where the buoy lifts an arch)
B_LINE = ([400.0, 400.0], [1000.0, 1000.0], [1e9, 1e9], [-50e3])
B_SLOPE, B_HB = -3.0, 100.0


def _solve(case, X=None, Z=None):
    L, w, EA, P, cb, ha, slope, X0, Z0 = case
    return solve_line(_items(L, w, EA, P), X0 if X is None else X, Z0 if Z is None else Z, cb,
                      anchor_height=ha, seabed_slope_deg=slope, n_points=400)


def _b_case(X, cb=0.0):
    L, w, EA, P = B_LINE
    return (L, w, EA, P, cb, 0.0, B_SLOPE, X, B_HB + X * math.tan(math.radians(B_SLOPE)))


# --------------------------------------------------------------------------------------------
# A: the clump at the pile at the anchor
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("case", [A1, A2], ids=["A1", "A2"])
def test_clump_at_the_pile_is_the_chain_equilibrium(case):
    """Fairlead forces within 5e-5 of T of the discrete chain (1600 links, wall at the anchor;
    measured 1.7e-5 and 5.8e-6); in the chain too the clump's node has slid down to the wall
    (within a micrometre) with the line below it heaped there (its links slack: zero tension at the
    anchor, as the solver's anchor force) and the arch touches down where the solver's does (within
    two links); the solver's clump rests with part of its weight, the arch leaving at it."""
    L, w, EA, P, cb, ha, slope, X, Z = case
    r = _solve(case)
    assert r.branch == CLUMP_PILE
    assert r.H_anchor == 0.0 and r.V_anchor == 0.0
    o = chain_equilibrium(L, w, EA, P, ha, X, Z, links=1600, slope_deg=slope, anchor_stop=True)
    T = math.hypot(r.H_fairlead, r.V_fairlead)
    assert abs(o["H_fairlead"] - r.H_fairlead) <= 5e-5 * T
    assert abs(o["V_fairlead"] - r.V_fairlead) <= 5e-5 * T
    a = math.radians(slope)
    u = o["x"] * math.cos(a) + o["z"] * math.sin(a)           # along the seabed from the anchor
    c = o["conn"][0]
    assert abs(u[c]) <= 1e-6 and o["reaction"][c] > 0.0        # the clump at the wall, resting
    assert np.all(np.abs(u[:c + 1]) <= 1e-6)                  # the line below it heaped there
    d = np.hypot(np.diff(o["x"]), np.diff(o["z"]))
    assert d[0] < sum(L) / 1600                               # the first link slack
    s, x, z = r.profile
    k = int(np.argmin(np.abs(np.asarray(s) - L[0])))
    assert abs(x[k]) <= 1e-9 * sum(L)                         # the solver's clump at the anchor
    sol = solve(Line(L, w, EA, P, cb, ha, slope), X, Z)
    kinds = [p[0] for p in sol.pieces]
    assert kinds[1] == "pile" and kinds[2] == "clump" and kinds[3] == "susp"
    rest = sol.pieces[2][2]
    assert 0.0 < rest < P[0]
    # the arch's touchdown (the second contact, on the fairlead side of the buoy)
    on = o["reaction"] > 0.0
    i = c + 1 + int(np.argmax(on[c + 1:] & ~on[c:-1]))        # first node back on the seabed
    arc, s_td = 0.0, None
    for p in sol.pieces:
        if p[0] in ("susp", "bed", "pile"):
            if p[0] == "bed" and s_td is None and arc > L[0]:
                s_td = arc
            arc += p[2]
    assert abs(o["s"][i] - s_td) <= 2 * sum(L) / 1600, (o["s"][i], s_td)


def _boundary(case, Xa, Xb):
    """Bisect the span between two branches; the solutions just either side."""
    ba = _solve(case, Xa, _z(case, Xa)).branch
    for _ in range(60):
        Xm = 0.5 * (Xa + Xb)
        if _solve(case, Xm, _z(case, Xm)).branch == ba:
            Xa = Xm
        else:
            Xb = Xm
    return _solve(case, Xa, _z(case, Xa)), _solve(case, Xb, _z(case, Xb))


def _z(case, X):
    """The fairlead height of ``case`` kept above the seabed while the span changes."""
    t = math.tan(math.radians(case[6]))
    return case[8] - case[7] * t + X * t


def _vec(r):
    return np.array([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor])


@pytest.mark.parametrize("Xa, Xb, other", [(1030.0, 1040.0, "touchdown, lifted tent"),
                                           (1045.0, 1050.0, "touchdown, lifted arch")],
                         ids=["from-the-tent", "into-the-arch"])
def test_clump_at_the_pile_continuous_with_its_neighbours(Xa, Xb, other):
    """Moving the fairlead of A1 out: the buoy's tent over the pile at the anchor becomes the arch
    leaving the seabed at the clump at the pile (its tension growing from 0), which becomes the
    arch leaving at the clump resting up the slope, the line below it taut (where the clump's
    balance along the slope leaves it a tension below, T1 - (P - c) sin a > 0). Fairlead and anchor
    forces continuous across both boundaries (to 1e-6 of T after 60 bisections)."""
    a, b = _boundary(A1, Xa, Xb)
    assert {a.branch, b.branch} == {CLUMP_PILE, other}
    assert np.abs(_vec(a) - _vec(b)).max() <= 1e-6 * a.tension


@pytest.mark.parametrize("case, dX", [(A1, 0.0), (A1, -3.0), (A2, 0.0)], ids=["A1", "A1-3m", "A2"])
def test_clump_at_the_pile_stiffness_vs_central_differences(case, dX):
    X = case[7] + dX
    Z = _z(case, X)
    r = _solve(case, X, Z)
    assert r.branch == CLUMP_PILE
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p, m = _solve(case, X + dx, Z + dz), _solve(case, X - dx, Z - dz)
        assert p.branch == m.branch == r.branch
        fd[:, j] = [(p.H_fairlead - m.H_fairlead) / (2 * d), (p.V_fairlead - m.V_fairlead) / (2 * d)]
    assert np.allclose(r.stiffness, fd, rtol=1e-5, atol=1e-5 * np.abs(fd).max()), (r.stiffness, fd)


def test_clump_at_the_pile_kink_is_one_sided():
    """At the boundary into the arch with the line taut below the clump the stiffness has a kink:
    with the clump held at the pile the fairlead's pull is stiffer (the line cannot pay out from
    below the clump), the solver gives each side's own value (documented)."""
    a, b = _boundary(A1, 1045.0, 1050.0)
    pile, arch = (a, b) if a.branch == CLUMP_PILE else (b, a)
    assert np.all(np.isfinite(pile.stiffness)) and np.all(np.isfinite(arch.stiffness))
    assert pile.stiffness[0, 0] > 2.0 * arch.stiffness[0, 0] > 0.0


def _clump_pile_cases(rng, n):
    """The clump/buoy lines of ``tests/test_catenary_sweep.py`` (chain / clump / chain / buoy /
    chain) with heavy clumps (1.5-4 times the buoy's lift) on seabeds rising 0.5-5 deg toward the
    fairlead, frictionless or with friction below tan(slope), spans from half the reach to 90 % of
    it: the arch over the buoy often leaves the seabed at the clump."""
    out = []
    for L, w, EA, P, _, _, _, _, _ in _clump_lift_cases(rng, n, cbs=(0.0,)):
        B = -P[1]
        P = [rng.uniform(1.5, 4.0) * B, -B]
        slope = float(rng.uniform(0.5, 5.0))
        cb = 0.0 if rng.random() < 0.8 else float(rng.uniform(0.0, 0.9)) * math.tan(math.radians(slope))
        room = max(L[-1] - B / w[-1], 0.05 * L[-1])
        hB = rng.uniform(0.05, 0.5) * room
        X = rng.uniform(0.5, 0.9) * math.sqrt(max(sum(L) ** 2 - hB ** 2, 0.0))
        out.append((L, w, EA, P, cb, 0.0, slope, X, hB + X * math.tan(math.radians(slope))))
    return out


def _clump_balance(case):
    """The clump's balance along the slope read from the solution's pieces (the arch's horizontal
    tension and the clump's resting part): ``T1 - R (sin a + cb cos a)``, the tension the arch
    would leave below the clump, ``T1 = H_arch / cos a``."""
    L, w, EA, P, cb, ha, slope, X, Z = case
    sol = solve(Line(L, w, EA, P, cb, ha, slope), X, Z)
    i = next(k for k, p in enumerate(sol.pieces) if p[0] == "clump")
    R, Ha = sol.pieces[i][2], sol.pieces[i + 1][3]
    a = math.radians(slope)
    return Ha / math.cos(a) - R * (math.sin(a) + cb * math.cos(a))


def test_random_sweep_clump_at_the_pile():
    """600 such lines (seed 20261220): zero refusals (the 3600-line sample that found the refusal
    had 7 in 3600), closure by the sweep's walk; every clump at the pile has its balance along the
    slope negative (the arch leaves it no tension below), every arch leaving at a clump up the
    slope a positive one: the branch is chosen by the inputs."""
    cases = _clump_pile_cases(np.random.default_rng(20261220), 600)
    counts = _lifted_sweep(cases, "clump / buoy lines on seabeds rising 0.5-5 deg, heavy clumps")
    assert counts[CLUMP_PILE] >= 10
    checked = collections.Counter()
    for case in cases:
        r = _solve(case)
        if r.branch == CLUMP_PILE:
            assert _clump_balance(case) <= 0.0
            checked["pile"] += 1
        elif r.branch == "touchdown, lifted arch" and any(
                p[0] == "clump" for p in solve(Line(*case[:7]), *case[7:]).pieces):
            assert _clump_balance(case) > 0.0
            checked["up the slope"] += 1
    print(f"  clump balance checked: {dict(checked)}")
    assert checked["up the slope"] >= 15


# --------------------------------------------------------------------------------------------
# B: a tent over the pile at the foot of the fairlead's hang
# --------------------------------------------------------------------------------------------
def test_tent_over_the_pile_closed_form():
    """B_LINE at a span of 200 m: H = 0 and V = w l of the hang (l + w l^2 / (2 EA) = 100 m); the
    anchor side taut from the anchor to the foot, its tension 0 at the pile and rising toward the
    anchor by w sin 3 deg per metre, so T_A = w sin(a) x with x + w sin(a) x^2 / (2 EA) = X / cos a;
    the buoy (50 kN) on a tent of two 25 m legs (net weight zero) standing at the foot, as high as a
    leg (25 m + its stretch w 25^2 / (2 EA)); grounded: the rest, 800 - l - 50 m. Before: refused
    ("a tent over the pile is not covered")."""
    X = 200.0
    case = _b_case(X)
    r = _solve(case)
    assert r.branch == TENT_PILE
    w, EA = 1000.0, 1e9
    l_hang = 2.0 * B_HB / (1.0 + math.sqrt(1.0 + 2.0 * w / EA * B_HB))     # (the stable root)
    assert r.H_fairlead == 0.0 and r.V_fairlead == pytest.approx(w * l_hang, rel=1e-12)
    a = math.radians(-B_SLOPE)
    q = w * math.sin(a)
    x = 2.0 * X / math.cos(a) / (1.0 + math.sqrt(1.0 + 2.0 * q / EA * X / math.cos(a)))
    assert r.H_anchor == pytest.approx(q * x * math.cos(a), rel=1e-12)
    assert r.V_anchor == pytest.approx(-q * x * math.sin(a), rel=1e-12)
    assert r.grounded_length == pytest.approx(800.0 - l_hang - 50.0, rel=1e-12)
    s, xs, zs = (np.asarray(v) for v in r.profile)
    k = int(np.argmin(np.abs(s - 400.0)))                   # the buoy
    foot = X * math.tan(math.radians(B_SLOPE))
    assert s[k] == pytest.approx(400.0, abs=1e-9) and xs[k] == pytest.approx(X, abs=1e-9)
    assert zs[k] - foot == pytest.approx(25.0 + w * 25.0 ** 2 / (2.0 * EA), rel=1e-12)
    legs = (s >= 375.0) & (s <= 425.0)
    assert np.allclose(xs[legs], X, atol=1e-9)                # vertical legs over the foot
    dX, dZ, HA, VA, g = _closure_lifted(case, r)
    assert math.hypot(dX, dZ) < 1e-9 * 800.0 and abs(g - r.grounded_length) < 1e-9 * 800.0
    assert math.hypot(HA - r.H_anchor, VA - r.V_anchor) < 1e-9 * r.tension


def test_tent_over_the_pile_is_the_chain_equilibrium():
    """The discrete chain (1600 links) with the wall at the foot of the hang (what slides down
    gathers there: the model's pile at the foot): the buoy's node stands over the foot (within a
    micrometre) as high as the closed form's tent (within 1e-6 m); fairlead V within a link's
    weight (the chain's lowest hanging node rests its half-link weight in the pile, an O(h) error),
    the anchor's H within a link's along-slope weight (the chain's first link carries the tension
    half a link up the slope; the span is chosen so that its taut part, a whole number of links,
    ends at the wall as the continuum's does)."""
    w, EA, a = 1000.0, 1e9, math.radians(B_SLOPE)
    x = 200.0 + w * math.sin(-a) * 200.0 ** 2 / (2.0 * EA)  # 200 m of taut chain (a whole number
    X = x * math.cos(a)                                       # of links) ending at the foot
    case = _b_case(X)
    L, w_, EA_, P, cb, ha, slope, X, Z = case
    r = _solve(case)
    assert r.branch == TENT_PILE
    o = chain_equilibrium(L, w_, EA_, P, 0.0, X, Z, links=1600, slope_deg=slope, foot_stop=True)
    c = o["conn"][0]
    assert abs(o["x"][c] - X) <= 1e-6
    assert o["z"][c] - X * math.tan(a) == pytest.approx(25.0 + w * 25.0 ** 2 / (2.0 * EA), abs=1e-6)
    link = 800.0 / 1600
    assert abs(o["V_fairlead"] - r.V_fairlead) <= w * link
    assert abs(o["H_fairlead"]) <= 1e-6 * r.tension
    assert abs(o["H_anchor"] - r.H_anchor) <= w * link * math.sin(-a)


def test_tent_over_the_pile_into_the_arch():
    """Moving the fairlead out, the taut part reaches the tent's anchor-side foot and the buoy's
    tent becomes the arch in the taut part (``slack, piled at the fairlead, lifted arch``), its
    tension growing from 0: fairlead and anchor forces continuous (to 1e-6 of T after 60
    bisections); the anchor force's derivative in the tent branch against central differences
    (H = 0 and the hang at the fairlead: the taut part does not depend on the fairlead height)."""
    case = _b_case(300.0)
    a, b = _boundary(case, 300.0, 400.0)
    assert {a.branch, b.branch} == {TENT_PILE, SLIDE_ARCH}
    assert np.abs(_vec(a) - _vec(b)).max() <= 1e-6 * a.tension
    line = Line(*case[:7])
    # the anchor force's one-sided derivatives at the boundary: on the tent's side that of the taut
    # part, d(T cos a)/dX = q / (1 + q x / EA) (x its length, q = w sin a), smaller on the arch's
    kink = []
    for r in (a, b):
        X = r.profile[1][-1]
        kink.append((r.branch, solve(line, X, _z(case, X)).dA[0][0]))
    q = 1000.0 * math.sin(math.radians(-B_SLOPE))
    tent = dict(kink)[TENT_PILE]
    x = 375.0                                    # the taut part reaches the tent's anchor-side foot
    assert tent == pytest.approx(q / (1.0 + q * x / 1e9), rel=1e-6)
    assert 0.0 < dict(kink)[SLIDE_ARCH] < 0.5 * tent
    X, Z = 300.0, _z(case, 300.0)
    sol = solve(line, X, Z)
    h = 1e-3
    p, m = solve(line, X + h, Z), solve(line, X - h, Z)
    fd = [(p.H_A - m.H_A) / (2 * h), (p.V_A - m.V_A) / (2 * h)]
    assert sol.dA[0][0] == pytest.approx(fd[0], rel=1e-6) and sol.dA[1][0] == pytest.approx(fd[1], rel=1e-6)
    q, n = solve(line, X, Z + h), solve(line, X, Z - h)
    assert q.H_A == pytest.approx(n.H_A, rel=1e-12) and sol.dA[0][1] == 0.0
    t = math.tan(math.radians(B_SLOPE))
    assert sol.K[0] == [0.0, 0.0] and sol.K[1][0] == pytest.approx(-t * sol.K[1][1])


def test_tent_over_the_pile_with_friction_below_tan_slope():
    """cb = 0.03 < tan 3 deg: the same shape, the taut part's tension rising by w (sin a - cb cos a)
    per metre toward the anchor (closed form as above with that rate)."""
    X = 200.0
    r = _solve(_b_case(X, cb=0.03))
    assert r.branch == TENT_PILE
    w, EA, a = 1000.0, 1e9, math.radians(-B_SLOPE)
    q = w * (math.sin(a) - 0.03 * math.cos(a))
    x = 2.0 * X / math.cos(a) / (1.0 + math.sqrt(1.0 + 2.0 * q / EA * X / math.cos(a)))
    assert math.hypot(r.H_anchor, r.V_anchor) == pytest.approx(q * x, rel=1e-12)


def test_tent_reaching_into_the_hang_is_refused_by_name():
    """Chain 700 m / buoy 50 kN / chain 100 m, the fairlead 90 m up: the hang takes the top 90 m, so
    the buoy's tent (25 m legs) would reach into it (a fold in the water, not covered): one
    CatenaryError naming the buoy, the pile and the hang."""
    items = [{"length": 700.0, "w": 1000.0, "EA": 1e9}, PointBody(-50e3), {"length": 100.0, "w": 1000.0, "EA": 1e9}]
    t = math.tan(math.radians(B_SLOPE))
    with pytest.raises(CatenaryError) as err:
        solve_line(items, 300.0, 90.0 + 300.0 * t, 0.0, seabed_slope_deg=B_SLOPE)
    msg = str(err.value)
    assert "the buoy at connection 1 would stand at the pile" in msg
    assert "would reach into the fairlead's vertical hang" in msg


def _slide_tent_cases(rng, n):
    """The lines with a buoyant element of ``tests/test_catenary_sweep.py`` (lazy waves, a third of
    them with a short anchor chain, and chain / buoy / chain) on seabeds falling 0.5-8 deg toward
    the fairlead that do not hold them (frictionless, or cb below tan(slope)), the fairlead's hang
    within the top chain with room for a tent's leg, spans from 2 % of the reach to taut."""
    out = []
    for L, w, EA, P, _, _, _, _, _ in _lift_cases(rng, n):
        lift = -(P[0] if P[0] else w[1] * L[1])
        slope = -float(rng.uniform(0.5, 8.0))
        a = math.radians(-slope)
        cb = 0.0 if rng.random() < 0.6 else float(rng.uniform(0.0, 0.9)) * math.tan(a)
        room = max(L[-1] - lift / w[-1], 0.05 * L[-1])
        hB = rng.uniform(0.05, 0.9) * room
        X = rng.uniform(0.02, 1.0) * math.sqrt(max(sum(L) ** 2 - hB ** 2, 0.0))
        out.append((L, w, EA, P, cb, 0.0, slope, X, hB + X * math.tan(math.radians(slope))))
    return out


def test_random_sweep_slide_with_a_tent_over_the_pile():
    """200 such lines (seed 20261221): zero refusals, closure by the sweep's walk (its own brentq
    for the tent and for where the taut part starts below it)."""
    counts = _lifted_sweep(_slide_tent_cases(np.random.default_rng(20261221), 200),
                           "slack lines sliding toward the fairlead with a buoyant element")
    assert counts[TENT_PILE] >= 30 and counts[SLIDE_ARCH] >= 30


def _rising_clump_cases(seed):
    """The 600 clump/buoy lines of the sweep (``_clump_lift_cases``, frictionless, slopes within
    +-3 deg) with each slope mapped to 0.5-3 deg rising toward the fairlead (the fairlead kept at
    its height above the seabed): the sample that measured the refusal of A (7 of 3600 then)."""
    out = []
    for L, w, EA, P, cb, ha, slope, X, Z in _clump_lift_cases(np.random.default_rng(seed), 600, slope_deg=3.0,
                                                              cbs=(0.0,)):
        up = 0.5 + abs(slope) * 2.5 / 3.0
        Z += X * (math.tan(math.radians(up)) - math.tan(math.radians(slope)))
        out.append((L, w, EA, P, cb, ha, up, X, Z))
    return out


@pytest.mark.studies
def test_random_sweep_slide_pile_wide():
    """Heavier: 3000 clump-at-the-pile lines (seeds 40-44), 1000 slides with tents (seeds 45-46) and
    3600 clump/buoy lines on frictionless seabeds rising 0.5-3 deg (seeds 2-7); zero refusals,
    closure by the sweep's walk (docs/catenary.md quotes the counts)."""
    counts = collections.Counter()
    for seed in range(40, 45):
        counts += _lifted_sweep(_clump_pile_cases(np.random.default_rng(seed), 600), f"clump at the pile, seed {seed}")
    for seed in (45, 46):
        counts += _lifted_sweep(_slide_tent_cases(np.random.default_rng(seed), 500), f"slide with tents, seed {seed}")
    print(f"total {dict(counts)}")
    assert sum(counts.values()) == 4000
    rising = collections.Counter()
    for seed in range(2, 8):
        rising += _lifted_sweep(_rising_clump_cases(seed), f"clump/buoy lines rising 0.5-3 deg, seed {seed}")
    print(f"rising 0.5-3 deg: {dict(rising)}")
    assert sum(rising.values()) == 3600


@pytest.mark.studies
def test_raised_anchor_on_a_rising_frictionless_seabed_refusals_by_reason():
    """What stays refused (docs/catenary.md): the heavy-clump lines of ``_clump_pile_cases`` (seed
    7) with the anchor raised 2-10 % of the length (no friction then) and spans 90-100 % of the
    reach. A clump whose resting part would slide there would slide down to the raised anchor's
    hang, and a slack part of a U-shape slides off the slope (folded past the anchor): not covered,
    each refusal names one of these two reasons."""
    rng = np.random.default_rng(5)
    counts, reasons = collections.Counter(), collections.Counter()
    for L, w, EA, P, _, ha, slope, X, Z in _clump_pile_cases(np.random.default_rng(7), 400):
        Lt = sum(L)
        ha = rng.uniform(0.02, 0.1) * Lt
        hB = Z - X * math.tan(math.radians(slope))
        X = rng.uniform(0.9, 1.0) * math.sqrt(max(Lt * Lt - (hB - ha) ** 2, 0.0))
        try:
            r = solve_line(_items(L, w, EA, P), X, hB - ha + X * math.tan(math.radians(slope)), 0.0,
                           anchor_height=ha, seabed_slope_deg=slope, n_points=2)
            counts[r.branch] += 1
        except CatenaryError as err:
            msg = str(err)
            why = ("clump would take all the seabed tension" if "would take all the seabed tension" in msg
                   else "tension falls to zero inside a U-shape (slides)")
            assert "would take all the seabed tension" in msg or "the line would slide" in msg, msg
            reasons[why] += 1
    print(f"\nraised anchor, rising frictionless seabed: {dict(counts)}; refused: {dict(reasons)}")
    assert sum(counts.values()) + sum(reasons.values()) == 400


@pytest.mark.studies
def test_sampled_piles_are_the_chain_equilibrium():
    """The first 8 frictionless lines of each new branch in the heavy samples (seeds 40 and 45)
    against the discrete chain (1600 links, the wall at the anchor / at the foot of the hang):
    clump at the pile, fairlead forces within 1e-4 of T (measured up to 3.9e-5); tent over the pile,
    fairlead V within half a link's weight (the chain's lowest hanging node rests in the pile;
    measured up to 0.36) and the anchor's H within a link's along-slope weight (its taut part ends
    at a node; measured up to 0.07 of a link's weight)."""
    for cases, branch, wall in ((_clump_pile_cases(np.random.default_rng(40), 600), CLUMP_PILE, "anchor_stop"),
                                (_slide_tent_cases(np.random.default_rng(45), 500), TENT_PILE, "foot_stop")):
        n = 0
        for case in cases:
            L, w, EA, P, cb, ha, slope, X, Z = case
            r = _solve(case)
            if r.branch != branch or cb or n == 8:
                continue
            n += 1
            o = chain_equilibrium(L, w, EA, P, ha, X, Z, links=1600, slope_deg=slope, **{wall: True})
            if branch == CLUMP_PILE:
                assert abs(o["H_fairlead"] - r.H_fairlead) <= 1e-4 * r.tension
                assert abs(o["V_fairlead"] - r.V_fairlead) <= 1e-4 * r.tension
            else:
                link = max(abs(v) for v in w) * sum(L) / 1600
                assert abs(o["V_fairlead"] - r.V_fairlead) <= 0.5 * link
                assert abs(o["H_anchor"] - r.H_anchor) <= link * math.sin(math.radians(-slope))
        assert n == 8
