"""A raised anchor with a clump weight and a buoy, nearly taut: the line comes down onto the seabed
at the clump (the anchor's hang touching down there, or an arch over the buoy leaving the seabed
at the clump), which the U-shape solver does not cover; the refusal names that configuration and
no longer says "the line would pass below the seabed".

The two lines are from 200 seeded raised-anchor chain / clump / chain / buoy / chain lines
(anchor 2-10 % of the length up, spans 93-100 % of the reach). Their shape was found by an
independent energy minimisation of the discretised elastic chain with z >= 0 on the nodes
(frictionless seabed, as the model has with a raised anchor): see ``test_energy_minimum_rests_at_
the_clump`` (studies)."""

import math

import numpy as np
import pytest
from scipy.optimize import minimize

from symmoor.catenary import CatenaryError, PointBody, solve_line

# (L, w, EA, P, anchor height, X, Z); the first: fairlead above the anchor, the second below it
HANG = ([148.22764550226827, 48.90639178488895, 360.22245399616287],
        [376.9673183857914, 441.939431127059, 419.69207607230175], 1799362244.7768319,
        [38838.36103513461, -49429.95694184762], 42.467791900249736, 519.0320144228889, 64.32703187980043)
ARCH = ([546.333299189111, 158.55578460388546, 913.4668886477875],
        [1140.9853906771536, 1242.6323934049346, 1096.714589381052], 1061088799.7378161,
        [139563.70917053823, -454333.8938482874], 114.15734299086824, 1542.4633715055252, -42.89643430179645)

# two more from the same kind of sample (seed 1 of 60) that the solver's Newton iteration does not
# converge for; the energy minimum has the same shape (studies test below), so "no equilibrium
# found" alone would be wrong: the refusal names the configuration. Fairlead above / below the anchor.
STALL_UP = ([116.24986909530169, 29.738064194743803, 232.19027384983113],
            [772.0559523235838, 983.890055244868, 982.4340980537464], 787698075.0853496,
            [63571.13413425044, -61113.004834159736], 33.129109563686576, 349.55230512131703, 47.17811545770363)
STALL_DOWN = ([322.4352176197269, 115.08915932913065, 565.758385576487],
              [2154.3950260631887, 1676.95519563997, 1930.0605884822926], 993983698.5627005,
              [750126.2361626878, -516462.98831533873], 99.7173784327353, 988.0131762404234, -79.10295355835068)


def _refusal(case):
    L, w, EA, P, ha, X, Z = case
    items = []
    for i in range(3):
        items.append({"length": L[i], "w": w[i], "EA": EA})
        if i < 2:
            items.append(PointBody(P[i]))
    with pytest.raises(CatenaryError) as err:
        solve_line(items, X, Z, 0.0, anchor_height=ha, n_points=2)
    return str(err.value)


def test_hang_touching_down_at_the_clump_is_named():
    msg = _refusal(HANG)
    assert "hanging part would come down onto the seabed at (or just before) the clump weight at " \
           "connection 1" in msg
    assert "arch over the buoy at connection 2" in msg
    assert "the line would pass below the seabed" not in msg and "no equilibrium" not in msg


def test_arch_leaving_at_the_clump_is_named():
    """Fairlead below the anchor (solved from the fairlead end): the connections are still
    numbered from the anchor."""
    msg = _refusal(ARCH)
    assert "the arch over the buoy at connection 2 would leave the seabed at the clump weight at " \
           "connection 1" in msg
    assert "the line would pass below the seabed" not in msg and "no equilibrium" not in msg


@pytest.mark.parametrize("case", [STALL_UP, STALL_DOWN], ids=["up", "down"])
def test_stalled_newton_names_the_clump_configuration(case):
    """Newton stops without converging; the refusal does not claim that no equilibrium exists but
    names the uncovered configuration with the connections numbered from the anchor (also when
    solved from the fairlead end, "down")."""
    msg = _refusal(case)
    assert "no equilibrium found among the configurations the solver covers" in msg
    assert "with a raised anchor and the clump weight at connection 1 between the anchor and the " \
           "buoy at connection 2, the line may rest on the seabed at the clump" in msg
    assert "not a buoyant element in the anchor's hanging part" not in msg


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
@pytest.mark.parametrize("case", [HANG, ARCH, STALL_UP, STALL_DOWN], ids=["hang", "arch", "stall-up", "stall-down"])
def test_energy_minimum_rests_at_the_clump(case):
    """The minimum touches the seabed at the clump, is lifted at the buoy, and lies again on the
    fairlead-side segment: two contacts with an arch between (what the refusals name)."""
    z, conn = _energy_minimum(case)
    on = z < 1e-6
    assert on[conn[0]] and not on[conn[1]]
    assert not on[conn[0] + 1: conn[1] + 1].any()             # the arch over the buoy
    assert on[conn[1]:].any()                                 # lying again beyond the buoy
    assert math.isclose(z[0], case[4])
