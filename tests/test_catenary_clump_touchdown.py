"""A raised anchor with a clump weight between the anchor and a buoy, nearly taut: the anchor's
hang comes down onto the seabed at the clump (with a kink: the clump rests there as a point
contact carrying part of its weight) and an arch over the buoy follows (``U-shape, clump contact,
lifted arch``), or a lying stretch reaches the clump, where the arch leaves the seabed
(``U-shape, lifted arch``), also with the fairlead below the anchor.

The reference is independent of the solver: :func:`oracles.chain_equilibrium`, the equilibrium
of the discretised elastic chain over a frictionless seabed (convex energy of tension-only
links, the seabed a penalty spring, damped Newton), at 400 and 800 links, Richardson-extrapolated
(its discretisation error falls as h^2: 1.6e-5, 4.0e-6, 0.9e-6 of T at 400 / 800 / 1600 links on
the first line). The lines are from seeded raised-anchor chain / clump / chain / buoy / chain
samples (anchor 2-10 % of the length up, spans 93-100 % of the reach) that the solver refused
before (the first two: "not covered: ...", the other two: Newton stalled). Closure of the
returned forces by the sweep's own walk (``tests/test_catenary_sweep.py``), which finds the
hang's carried part of the clump with its own brentq."""

import math

import numpy as np
import pytest
from oracles import chain_equilibrium
from scipy.optimize import minimize

from symmoor.catenary import PointBody, solve_line
from symmoor.catenary_scalar import Line, solve
from tests.test_catenary_sweep import _implied_lifted

# (L, w, EA, P, anchor height, X, Z); the first: fairlead above the anchor, the second below it
HANG = ([148.22764550226827, 48.90639178488895, 360.22245399616287],
        [376.9673183857914, 441.939431127059, 419.69207607230175], 1799362244.7768319,
        [38838.36103513461, -49429.95694184762], 42.467791900249736, 519.0320144228889, 64.32703187980043)
ARCH = ([546.333299189111, 158.55578460388546, 913.4668886477875],
        [1140.9853906771536, 1242.6323934049346, 1096.714589381052], 1061088799.7378161,
        [139563.70917053823, -454333.8938482874], 114.15734299086824, 1542.4633715055252, -42.89643430179645)
# two where the Newton iteration stalled before; fairlead above / below the anchor
STALL_UP = ([116.24986909530169, 29.738064194743803, 232.19027384983113],
            [772.0559523235838, 983.890055244868, 982.4340980537464], 787698075.0853496,
            [63571.13413425044, -61113.004834159736], 33.129109563686576, 349.55230512131703, 47.17811545770363)
STALL_DOWN = ([322.4352176197269, 115.08915932913065, 565.758385576487],
              [2154.3950260631887, 1676.95519563997, 1930.0605884822926], 993983698.5627005,
              [750126.2361626878, -516462.98831533873], 99.7173784327353, 988.0131762404234, -79.10295355835068)
# from the 400-line sample of tests/test_catenary_sweep.py (seed 20261218): lines whose span
# scan crosses the new branch's boundaries
WIDE = ([363.0267837555279, 78.26860988098346, 1238.44323813765],
        [1339.248329879781, 1400.4756384142493, 1217.826822157302], 1811991660.7636518,
        [562104.6409373577, -404358.0866190962], 96.65085170239598, 1581.4815732530706, 209.85578564115605)
LIFT = ([266.9294230978473, 77.50323805305993, 875.9301278582793],
        [671.7134718324604, 525.3268603048723, 660.0355170469455], 1879330716.3803012,
        [101123.81901755957, -90538.59504833724], 64.78939267031664, 1179.2366307856282, 71.52860243609963)

CONTACT = "U-shape, clump contact, lifted arch"
CASES = [(HANG, CONTACT), (ARCH, "U-shape, lifted arch"), (STALL_UP, CONTACT), (STALL_DOWN, CONTACT)]
IDS = ["hang", "arch", "stall-up", "stall-down"]


def _items(case):
    L, w, EA, P = case[:4]
    items = []
    for i in range(3):
        items.append({"length": L[i], "w": w[i], "EA": EA})
        if i < 2:
            items.append(PointBody(P[i]))
    return items


def _solve(case, X=None, Z=None):
    L, w, EA, P, ha, X0, Z0 = case
    return solve_line(_items(case), X0 if X is None else X, Z0 if Z is None else Z, 0.0, anchor_height=ha,
                      n_points=2)


def _contacts(case):
    """The solver's contacts with the seabed as arcs from the anchor, touching ones merged, and
    the resting part of the clump."""
    L, w, EA, P, ha, X, Z = case
    sol = solve(Line(L, w, [EA] * 3, P, 0.0, ha, 0.0), X, Z)
    assert sol.pieces[0] != "reversed"        # solved from the anchor (the clump's side)
    return _contact_arcs(sol)


def _contact_arcs(sol):
    s, out, rest = 0.0, [], None
    for p in sol.pieces:
        if p[0] in ("susp", "bed"):
            if p[0] == "bed":
                out.append([s, s + p[2]])
            s += p[2]
        elif p[0] == "clump":
            out.append([s, s])
            rest = p[2]
    merged = [out[0]]
    for a, b in out[1:]:
        if a - merged[-1][1] <= 1e-9 * s:
            merged[-1][1] = b
        else:
            merged.append([a, b])
    return merged, rest


def _oracle_runs(o):
    on = o["reaction"] > 0.0
    runs, i = [], 0
    while i < len(on):
        if on[i]:
            j = i
            while j + 1 < len(on) and on[j + 1]:
                j += 1
            runs.append([o["s"][i], o["s"][j]])
            i = j + 1
        else:
            i += 1
    return runs


def _assert_chain_forces(forces, L, w, EA, P, ha, X, Z, links=(400, 800), slope=0.0):
    """End forces (H, V at the fairlead, H, V at the anchor) within 2e-5 of T of the discrete
    chain, Richardson-extrapolated from ``links``; returns the finer chain."""
    o1, o2 = (chain_equilibrium(L, w, EA, P, ha, X, Z, links=k, slope_deg=slope) for k in links)
    T = math.hypot(forces[0], forces[1])
    for f, key in zip(forces, ("H_fairlead", "V_fairlead", "H_anchor", "V_anchor")):
        ref = (4.0 * o2[key] - o1[key]) / 3.0
        assert abs(f - ref) <= 2e-5 * T, (key, f, ref)
    return o2


@pytest.mark.parametrize("case, branch", CASES, ids=IDS)
def test_example_lines_solve_as_the_chain_equilibrium(case, branch):
    """End forces within 2e-5 of T of the extrapolated discrete chain (its own error is below
    3e-6 here); the same contacts (the clump and the stretch on the fairlead-side segment; in the
    "arch" line also a stretch lying up to the clump) within two links; the clump's seabed
    reaction; closure of the returned forces within 1e-6 of the length."""
    L, w, EA, P, ha, X, Z = case
    r = _solve(case)
    assert r.branch == branch
    o2 = _assert_chain_forces([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor], L, w, [EA] * 3, P, ha, X, Z)
    assert o2["tension_min"] > 0.0                          # no slack link: the chain model holds
    T = math.hypot(r.H_fairlead, r.V_fairlead)
    mine, rest = _contacts(case)
    theirs = _oracle_runs(o2)
    h = sum(L) / 800
    assert len(mine) == len(theirs) == 2, (mine, theirs)
    S1 = L[0]                                                 # the clump's arc
    assert mine[0][1] == pytest.approx(S1, abs=1e-9) and theirs[0][1] == pytest.approx(S1, abs=1e-6)
    for a, b in zip(mine, theirs):
        assert abs(a[0] - b[0]) <= 2 * h and abs(a[1] - b[1]) <= 2 * h, (mine, theirs)
    assert 0.0 < rest < P[0]
    if branch == CONTACT:                 # a point contact: the node carries the clump's reaction
        assert mine[0][0] == mine[0][1] and abs(o2["reaction"][o2["conn"][0]] - rest) <= 1e-4 * P[0]
    else:                                 # the hang lifts off before the clump, a stretch lies
        assert mine[0][1] - mine[0][0] > 100.0
    dX, dZ, HA, VA, grounded = _implied_lifted((L, w, [EA] * 3, P, 0.0, ha, 0.0, X, Z), r)
    assert math.hypot(dX, dZ) <= 1e-6 * sum(L)
    assert math.hypot(HA - r.H_anchor, VA - r.V_anchor) <= 1e-6 * T
    assert grounded == pytest.approx(r.grounded_length, abs=1e-6 * sum(L))


def _forces(case, X, Z=None):
    r = _solve(case, X, Z)
    return np.array([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor]), r.branch


def _boundary(case, Xa, Xb):
    """Bisect the span between two branches; forces just either side."""
    ba = _forces(case, Xa)[1]
    for _ in range(60):
        Xm = 0.5 * (Xa + Xb)
        if _forces(case, Xm)[1] == ba:
            Xa = Xm
        else:
            Xb = Xm
    return _forces(case, Xa), _forces(case, Xb)


@pytest.mark.parametrize("case, Xa, Xb, other", [
    # the hang's tangent lift-off reaches the clump: a stretch lying before it / the kink
    (HANG, 512.0, 516.0, "U-shape, lifted arch"),
    # the arch's stretch lying on the fairlead side shrinks to a point: the plain U-shape with the
    # clump resting alone (the buoy lifted in the fairlead's suspended part)
    (HANG, 522.0, 526.0, "U-shape"),
    # the clump's seabed reaction falls to zero: one piece from the anchor over the buoy
    (LIFT, 1185.0, 1195.0, "U-shape, arch from the anchor"),
    # fairlead 200 m above the anchor, a longer line
    (WIDE, 1560.0, 1580.0, "U-shape, lifted arch"),
], ids=["lying-stretch", "plain-U", "clump-lifts", "wide"])
def test_forces_continuous_across_the_clump_contact_boundaries(case, Xa, Xb, other):
    (fa, ba), (fb, bb) = _boundary(case, Xa, Xb)
    assert {ba, bb} == {CONTACT, other}
    assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (ba, bb, fa, fb)


@pytest.mark.parametrize("case, dX", [(HANG, 0.0), (HANG, -3.0), (ARCH, 0.0), (STALL_UP, 0.0),
                                      (STALL_DOWN, 0.0), (LIFT, 5.0)],
                         ids=["hang", "hang-3m", "arch", "stall-up", "stall-down", "lift"])
def test_clump_contact_stiffness_vs_central_differences(case, dX):
    X, Z = case[5] + dX, case[6]
    r = _solve(case, X, Z)
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p = _solve(case, X + dx, Z + dz)
        m = _solve(case, X - dx, Z - dz)
        assert p.branch == m.branch == r.branch
        fd[:, j] = [(p.H_fairlead - m.H_fairlead) / (2 * d), (p.V_fairlead - m.V_fairlead) / (2 * d)]
    K = r.stiffness
    assert np.all(np.isfinite(K))
    assert np.allclose(K, fd, rtol=1e-5, atol=1e-5 * np.abs(K).max()), (r.branch, K, fd)


@pytest.mark.parametrize("case", [HANG, ARCH, STALL_UP, STALL_DOWN], ids=IDS)
def test_same_line_from_either_end(case):
    """The line seen from its fairlead (segments reversed, the fairlead as a raised "anchor"
    above the seabed, the buoy now before the clump) is solved from the clump's side and gives the
    same forces, mirrored; its stiffness (through the derivatives with respect to the anchor
    height of the reversed solve) agrees with central differences."""
    L, w, EA, P, ha, X, Z = case
    r = _solve(case)
    segs = _items((L[::-1], w[::-1], EA, P[::-1]))

    def back(X, Z):
        return solve_line(segs, X, Z, 0.0, anchor_height=case[6] + ha, n_points=2)
    b = back(X, -Z)
    T = math.hypot(r.H_fairlead, r.V_fairlead)
    assert abs(b.H_fairlead - r.H_anchor) <= 1e-9 * T and abs(b.V_fairlead + r.V_anchor) <= 1e-9 * T
    assert abs(b.H_anchor - r.H_fairlead) <= 1e-9 * T and abs(b.V_anchor + r.V_fairlead) <= 1e-9 * T
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p, m = back(X + dx, -Z + dz), back(X - dx, -Z - dz)
        assert p.branch == m.branch == b.branch
        fd[:, j] = [(p.H_fairlead - m.H_fairlead) / (2 * d), (p.V_fairlead - m.V_fairlead) / (2 * d)]
    assert np.allclose(b.stiffness, fd, rtol=1e-5, atol=1e-5 * np.abs(fd).max()), (b.stiffness, fd)


def _energy_minimum(case, per=400, soft=0.1):
    """Nodes of the elastic chain (EA scaled by ``soft`` to condition L-BFGS-B; the contact
    pattern, not the numbers, is compared) minimising elastic + potential energy with z >= 0."""
    L, w, EA, P, ha, X, Z = case
    hB = Z + ha
    h = sum(L) / per
    l0, wl, conn = [], [], []
    for j in range(3):
        k = max(2, round(L[j] / h))
        l0 += [L[j] / k] * k
        wl += [w[j] * L[j] / k] * k
        conn.append(len(l0))
    l0a, wla, n = np.array(l0), np.array(wl), len(l0)
    load = np.zeros(n + 1)
    load[:-1] += wla / 2
    load[1:] += wla / 2
    load[conn[0]] += P[0]
    load[conn[1]] += P[1]
    k_el = soft * EA / l0a
    s = np.concatenate([[0.0], np.cumsum(l0a)]) / sum(L)

    def nodes(v):
        return np.concatenate([[0.0], v[:n - 1], [X]]), np.concatenate([[ha], v[n - 1:], [hB]])

    def energy(v):
        x, z = nodes(v)
        dx, dz = np.diff(x), np.diff(z)
        d = np.hypot(dx, dz)
        e = d - l0a
        f = k_el * e / d
        gx, gz = np.zeros(n + 1), load.copy()
        gx[:-1] -= f * dx
        gx[1:] += f * dx
        gz[:-1] -= f * dz
        gz[1:] += f * dz
        return 0.5 * np.sum(k_el * e * e) + np.sum(load * z), np.concatenate([gx[1:-1], gz[1:-1]])

    v0 = np.concatenate([(s * X)[1:-1], np.maximum(ha + (hB - ha) * s, 0.0)[1:-1]])
    r = minimize(energy, v0, jac=True, method="L-BFGS-B", bounds=[(None, None)] * (n - 1) + [(0.0, None)] * (n - 1),
                 options=dict(maxiter=50000, maxfun=100000, ftol=1e-15, gtol=1e-9))
    assert r.success
    x, z = nodes(r.x)
    return z, conn


@pytest.mark.studies
@pytest.mark.parametrize("case", [HANG, ARCH, STALL_UP, STALL_DOWN], ids=IDS)
def test_energy_minimum_rests_at_the_clump(case):
    """A second, generic minimiser (L-BFGS-B with bounds z >= 0, softened chain): the minimum
    touches the seabed at the clump, is lifted at the buoy, and lies again on the fairlead-side
    segment: two contacts with an arch between."""
    z, conn = _energy_minimum(case)
    on = z < 1e-6
    assert on[conn[0]] and not on[conn[1]]
    assert not on[conn[0] + 1: conn[1] + 1].any()             # the arch over the buoy
    assert on[conn[1]:].any()                                 # lying again beyond the buoy
    assert math.isclose(z[0], case[4])


# anchor on the seabed, chain / buoy / chain / clump / chain (cb = 0), from a seeded sample (the
# span is varied below)
BUOY_FIRST = ([263.54148771776136, 116.03292550965081, 555.0835596325301],
              [2867.0967880862395, 2039.79622988953, 2123.6426117833594], 670033839.3823646,
              [-632383.8215278852, 669014.1715000407], 0.0, 739.551378791255, 43.08943704368405)


def _buoy_first(X, B=None, Z=None):
    L, w, EA, P, ha, X0, Z0 = BUOY_FIRST
    P = [P[0] if B is None else -B, P[1]]
    sol = solve(Line(L, w, [EA] * 3, P, 0.0, ha, 0.0), X, Z0 if Z is None else Z)
    k = [i for i, p in enumerate(sol.pieces) if p[0] == "clump"]
    pinned = bool(k) and sol.pieces[k[0] - 1][0] == "susp"      # the clump at the arch's upper end
    return sol, pinned


def test_arch_ending_at_a_clump():
    """Anchor on the seabed: the arch over the buoy ends at the clump with a kink, the clump
    resting there (the arch carries part of it), the line lying beyond. Against the discrete
    chain (800 links; its contacts move node by node, so 1e-4 of T): end forces, contacts, the
    clump's reaction. Before, the solver stopped where the arch's rise jumps at the clump and
    returned the equilibrium of the line without the clump (H 29 % low at span 739.6 m)."""
    L, w, EA, P, ha, X, Z = BUOY_FIRST
    X = 830.0
    sol, pinned = _buoy_first(X)
    assert pinned and sol.branch == "touchdown, lifted arch"
    o = chain_equilibrium(L, w, [EA] * 3, P, ha, X, Z, links=800)
    T = math.hypot(sol.H, sol.V)
    assert abs(sol.H - o["H_fairlead"]) <= 1e-4 * T and abs(sol.V - o["V_fairlead"]) <= 1e-4 * T
    assert abs(sol.H_A - o["H_anchor"]) <= 1e-4 * T and sol.V_A == 0.0      # lying at the anchor
    mine, rest = _contact_arcs(sol)                           # the clump joins the stretch beyond
    theirs = _oracle_runs(o)
    h = sum(L) / 800
    assert len(theirs) == 2 and all(abs(a - b) <= 2 * h for u, v in zip(mine, theirs) for a, b in zip(u, v)), \
        (mine, theirs)
    c = o["conn"][1]                                          # the node's reaction less the half link
    lying = o["reaction"][c] - 0.5 * w[2] * (o["s"][c + 1] - o["s"][c])   # lying beyond it
    assert 0.0 < rest < P[1] and abs(rest - lying) <= 1e-3 * P[1], (rest, lying)


@pytest.mark.parametrize("cb, slope", [(0.0, 0.0), (0.3, 0.0), (0.3, 2.0), (0.5, -2.0)])
def test_arch_ending_at_a_clump_continuous(cb, slope):
    """Forces continuous where the arch's upper end reaches the clump (a smaller buoy: the arch
    ends tangentially below the lying clump), also with friction and on slopes (where the arch's
    tension comes from the balance along the seabed at the clump, friction on its resting part)."""
    L, w, EA, P, ha, X0, Z0 = BUOY_FIRST
    X, Z = 830.0, Z0 + 830.0 * math.tan(math.radians(slope))

    def at(B):
        sol = solve(Line(L, w, [EA] * 3, [-B, P[1]], cb, 0.0, slope), X, Z)
        k = [i for i, p in enumerate(sol.pieces) if p[0] == "clump"]
        return np.array([sol.H, sol.V, sol.H_A, sol.V_A]), bool(k) and sol.pieces[k[0] - 1][0] == "susp"
    a, b = 500e3, 560e3
    assert not at(a)[1] and at(b)[1]
    for _ in range(60):
        m = 0.5 * (a + b)
        if at(m)[1]:
            b = m
        else:
            a = m
    fa, fb = at(a)[0], at(b)[0]
    assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (fa, fb)


def test_arch_ending_at_a_clump_stiffness():
    """Stiffness of the arch ending at the clump against central differences."""
    Z = BUOY_FIRST[6]
    r = _buoy_first(830.0)[0]
    d = 1e-4
    fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(d, 0.0), (0.0, d)]):
        p, m = _buoy_first(830.0 + dx, Z=Z + dz), _buoy_first(830.0 - dx, Z=Z - dz)
        assert p[1] and m[1]
        fd[:, j] = [(p[0].H - m[0].H) / (2 * d), (p[0].V - m[0].V) / (2 * d)]
    assert np.allclose(r.K, fd, rtol=1e-5, atol=1e-5 * np.abs(fd).max()), (r.K, fd)


# raised anchor 30 m up, chain 300 m / clump 300 kN / chain 400 m, fairlead 40 m above a sloped seabed
SLOPED = ([300.0, 400.0], [1000.0, 1000.0], [1e9, 1e9], [3e5], 30.0)


def _sloped(X, slope):
    L, w, EA, P, ha = SLOPED
    Z = 40.0 + X * math.tan(math.radians(slope)) - ha
    sol = solve(Line(L, w, EA, P, 0.0, ha, slope), X, Z)
    sig = (sol.branch, tuple(sorted({p[1] for p in sol.pieces if p[0] == "bed"})),
           any(p[0] == "clump" for p in sol.pieces))
    return np.array([sol.H, sol.V, sol.H_A, sol.V_A]), sig, Z


def test_clump_alone_on_a_sloped_seabed():
    """The U-shape's clump resting alone (kinks on both sides) on a 3 deg seabed: the anchor's
    hang carries part q of it, and the balance along the seabed at the clump gives the hang's
    tension T + q sin a with T the tension below the clump net of its whole weight (the weight
    was counted twice, H 0.25 % off here). Against the discrete chain on the slope (Richardson
    from 200 and 400 links), and continuous where the stretch lying on the fairlead side of the
    clump shrinks to the point contact, on +-3 deg."""
    L, w, EA, P, ha = SLOPED
    f, sig, Z = _sloped(696.0, 3.0)
    assert sig == ("U-shape", (), True)
    _assert_chain_forces(f, L, w, EA, P, ha, 696.0, Z, links=(200, 400), slope=3.0)
    for slope, Xa, Xb in ((3.0, 695.0, 696.0), (-3.0, 696.0, 697.0)):
        sa, sb = _sloped(Xa, slope)[1], _sloped(Xb, slope)[1]
        assert sa == ("U-shape", (1,), True) and sb == ("U-shape", (), True)
        for _ in range(50):
            Xm = 0.5 * (Xa + Xb)
            if _sloped(Xm, slope)[1] == sa:
                Xa = Xm
            else:
                Xb = Xm
        fa, fb = _sloped(Xa, slope)[0], _sloped(Xb, slope)[0]
        assert abs(fa - fb).max() <= 1e-6 * abs(fa).max(), (slope, fa, fb)


# chain 200 m / clump 200 kN / chain 80 m / buoy 200 kN / chain 500 m (w 1 kN/m, EA 1 GN), anchor
# 50 m up, fairlead 100 m above the seabed (the branch figure's line), sloped seabeds
FIGURE = ([200.0, 80.0, 500.0], [1000.0] * 3, [1e9] * 3, [2e5, -2e5], 50.0)


@pytest.mark.parametrize("slope, X", [(2.0, 746.0), (-2.0, 748.0)])
def test_clump_contact_on_a_sloped_seabed(slope, X):
    """The hang coming down onto the resting clump on +-2 deg: the hang's tension from the
    balance along the seabed at the clump (T + q sin a), against the discrete chain on the
    slope (Richardson from 200 and 400 links)."""
    L, w, EA, P, ha = FIGURE
    Z = 100.0 + X * math.tan(math.radians(slope)) - ha
    r = solve_line([{"length": L[0], "w": w[0], "EA": EA[0]}, PointBody(P[0]), {"length": L[1], "w": w[1], "EA": EA[1]},
                    PointBody(P[1]), {"length": L[2], "w": w[2], "EA": EA[2]}], X, Z, 0.0, anchor_height=ha,
                   seabed_slope_deg=slope, n_points=2)
    assert r.branch == CONTACT
    _assert_chain_forces([r.H_fairlead, r.V_fairlead, r.H_anchor, r.V_anchor], L, w, EA, P, ha, X, Z,
                         links=(200, 400), slope=slope)
