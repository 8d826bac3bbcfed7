"""Independent solves the tests compare the package against (not part of symmoor).

:func:`fsolve_mean_offset`: the a-priori mean position of the dual model by scipy ``fsolve``
on closed-form loads. It shares with :func:`symmoor.model.mean_equilibrium` (the spar graph's
own equilibrium) only the line tables: the loads are :meth:`symmoor.hull.HullModel.mean_load`
(mean wind ``1/2 rho_a C_s A U^2``, steady current drag ``1/2 rho C_d D u_c^2`` summed over the
strips, the mean drift), the hydrostatics the linear stiffness ``K_hs``, and the mooring the
numpy-evaluated :func:`symmoor.mooring.restoring_function` of the static tables.
"""

import numpy as np
from scipy.optimize import fsolve

from symmoor.kinematics import DOFS
from symmoor.mooring import restoring_function


def fsolve_mean_offset(parts, hull) -> np.ndarray:
    """Static equilibrium pose (6) under ``hull.mean_load()`` with static line stiffness."""
    load = hull.mean_load().total
    K_hs = hull.hydrostatic_stiffness()
    free = [DOFS.index(d) for d in hull.dofs]
    moor = restoring_function(parts.tables, "static")
    f0 = np.asarray(moor(np.zeros(6))[0]).ravel()      # zero offset is in vertical balance

    def residual(qf):
        q = np.zeros(6)
        q[free] = qf
        return (np.asarray(moor(q)[0]).ravel() - f0 + load - K_hs @ q)[free] / 1e6

    qf, _info, ok, msg = fsolve(residual, np.zeros(len(free)), full_output=True, xtol=1e-12)
    assert ok == 1, msg
    q = np.zeros(6)
    q[free] = qf
    return q


def static_tensions(parts, q) -> list[float]:
    """Every line's static-table tension [N] at the pose ``q``."""
    return [float(t.tension(*parts.case.mooring.span(t.spec, q))) for t in parts.tables]


DEBUG = False


def _ipopt_start(l0, kk, load, ha, hB, X, ca, sa, umin, umax):
    """Node positions (interior nodes, flattened x, z) minimising the chain's energy with IPOPT:
    positions along and above the seabed as variables, the seabed and the wall at the anchor as
    bounds, each link's elongation ``e >= 0`` a variable with ``|d|^2 <= (l0 + e)^2`` (a convex
    form of the tension-only link); the interior point's barrier leaves the slack links a small
    tension, which the Newton polish removes."""
    import casadi

    n = len(l0)
    scale = np.abs(load).sum() * l0.sum()
    uA, vA = ha * sa, ha * ca                          # (along, above) the seabed, from its point
    uB, vB = X * ca + hB * sa, hB * ca - X * sa        # below the anchor
    U, V, E = (casadi.SX.sym(k, m) for k, m in (("u", n - 1), ("v", n - 1), ("e", n)))
    u = casadi.vertcat(uA, U, uB)
    v = casadi.vertcat(vA, V, vB)
    du, dv = u[1:] - u[:-1], v[1:] - v[:-1]
    f = (0.5 * casadi.dot(kk, E * E) + casadi.dot(load, u * sa + v * ca)) / scale
    g = (du * du + dv * dv - (l0 + E) ** 2) / (l0 * l0)
    nlp = casadi.nlpsol("chain", "ipopt", {"x": casadi.vertcat(U, V, E), "f": f, "g": g},
                        {"ipopt.print_level": 0, "print_time": 0, "ipopt.tol": 1e-12,
                         "ipopt.max_iter": 3000, "ipopt.sb": "yes"})
    s = np.concatenate([[0.0], np.cumsum(l0)]) / l0.sum()
    u0, v0 = uA + (uB - uA) * s, vA + (vB - vA) * s
    r = nlp(x0=np.concatenate([u0[1:-1], v0[1:-1], np.zeros(n)]), ubg=0.0,
            lbx=np.concatenate([np.full(n - 1, umin), np.zeros(n - 1), np.zeros(n)]),
            ubx=np.concatenate([np.full(n - 1, umax), np.full(2 * n - 1, np.inf)]))
    if not nlp.stats()["success"]:
        raise RuntimeError(f"chain_equilibrium: IPOPT {nlp.stats()['return_status']}")
    xo = np.array(r["x"]).ravel()
    uo, vo = xo[:n - 1], xo[n - 1:2 * n - 2]
    return np.column_stack([uo * ca - vo * sa, uo * sa + vo * ca]).ravel()


def chain_equilibrium(L, w, EA, P, anchor_height, X, Z, links=800, tol=1e-8, slope_deg=0.0,
                      anchor_stop=False, foot_stop=False):
    """Static equilibrium of the discretised elastic chain over a frictionless seabed.

    An independent reference for :mod:`symmoor.catenary` (no code of it): segments ``L``, ``w``,
    ``EA`` [m, N/m, N] from the anchor with point bodies ``P`` [N, + down] at the connections;
    the anchor at height ``anchor_height`` above the seabed, the fairlead at ``(X, Z)`` from it;
    the seabed rises by ``slope_deg`` toward the fairlead.
    About ``links`` straight elastic links (equal within a segment), their weight lumped half on
    each end node, the point bodies on the connection nodes. The links carry tension only
    (``k max(d - l0, 0)``, a chain cannot push) and the seabed is a stiff penalty spring on the
    nodes below it, so the total energy is convex in the node positions: damped Newton on it with
    the banded Cholesky of the Hessian converges to the one minimum. Returns ``dict(x, z, s,
    H_fairlead, V_fairlead, H_anchor, V_anchor, reaction, conn, tension_min)``: node positions
    (height above the seabed's point below the anchor), arc length from the anchor, end forces in ``symmoor.catenary``'s
    convention (the line's tension components at its ends, taking each end node's lumped weight
    into the line), the seabed reaction per node [N], the node index of each connection and the
    least link tension (> 0: no link went slack, so the tension-only model is the chain).

    ``anchor_stop``: a wall normal to the seabed through the seabed point below the anchor (a
    second penalty spring on the nodes behind it), so what slides down a frictionless slope toward
    the anchor gathers there instead of passing it: the pile at the anchor of a sliding line
    (``reaction_stop`` then gives the wall's reaction per node [N], along the slope).
    ``foot_stop``: the same wall through the seabed point below the fairlead, facing the anchor
    (what slides down a seabed falling toward the fairlead gathers at the foot of its hang). Newton pays
    a heap out one link per step (a slack link has no stiffness), so the start is then the same
    energy minimised by IPOPT with hard seabed and wall bounds (:func:`_ipopt_start`), which
    Newton polishes (the minimum does not depend on the start: the energy is convex)."""
    from scipy.linalg import LinAlgError, solveh_banded

    ha, hB = anchor_height, Z + anchor_height
    ca, sa = np.cos(np.radians(slope_deg)), np.sin(np.radians(slope_deg))
    l0, wl, kk, conn = [], [], [], []
    for j in range(len(L)):
        m = max(2, round(links * L[j] / sum(L)))
        l0 += [L[j] / m] * m
        wl += [w[j] * L[j] / m] * m
        kk += [EA[j] / (L[j] / m)] * m
        conn.append(len(l0))
    l0, wl, kk = np.array(l0), np.array(wl), np.array(kk)
    n = len(l0)                              # links; nodes 0..n, 0 and n fixed
    load = np.zeros(n + 1)
    load[:-1] += wl / 2
    load[1:] += wl / 2
    for c, p in zip(conn[:-1], P):
        load[c] += p
    scale = np.abs(load).sum()
    s = np.concatenate([[0.0], np.cumsum(l0)])
    S = s[-1]
    xs = s / S * X
    chord = ha + (hB - ha) * s / S
    bump = 4.0 * (s / S) * (1.0 - s / S)
    lo, hi = 0.0, S                          # initial sag: total length 0.1 % above the line's
    for _ in range(100):
        sag = 0.5 * (lo + hi)
        zz = chord - sag * bump
        if np.hypot(np.diff(xs), np.diff(zz)).sum() < 1.001 * S:
            lo = sag
        else:
            hi = sag
    v = np.column_stack([xs, chord - hi * bump])[1:-1].ravel()
    umin = 0.0 if anchor_stop else -np.inf  # the walls: bounds on the along-slope coordinate
    umax = X / ca if foot_stop else np.inf
    walls = anchor_stop or foot_stop
    if walls:                                # a heap gathers slowly under Newton (one link leaves it
        v = _ipopt_start(l0, kk, load, ha, hB, X, ca, sa, umin, umax)    # per step): from IPOPT
    def parts(v):
        p = np.vstack([[0.0, ha], v.reshape(-1, 2), [X, hB]])
        d = np.diff(p, axis=0)
        dl = np.hypot(d[:, 0], d[:, 1])
        e = np.maximum(dl - l0, 0.0)
        dl = np.where(dl > 0.0, dl, 1.0)     # coincident nodes in a heap: a slack link, no force
        pen = np.minimum(p[:, 1] * ca - p[:, 0] * sa, 0.0)      # distance above the seabed
        u = p[:, 0] * ca + p[:, 1] * sa
        back = np.minimum(u - umin, 0.0) + np.maximum(u - umax, 0.0)      # behind a wall
        E = 0.5 * np.sum(kk * e * e) + np.sum(load * p[:, 1]) + 0.5 * kc * np.sum(pen * pen + back * back)
        f = kk * e                           # link tensions
        fv = (f / dl)[:, None] * d           # force of link i pulling node i toward node i+1
        g = np.zeros((n + 1, 2))
        g[:-1] -= fv
        g[1:] += fv
        g[:, 1] += load + kc * pen * ca + kc * back * sa
        g[:, 0] += -kc * pen * sa + kc * back * ca
        return E, g[1:-1].ravel(), p, d, dl, e, f, fv

    def hessian(p, d, dl, e, f):
        u = d / dl[:, None]
        Kl = np.where((e > 0.0)[:, None, None], kk[:, None, None] * u[:, :, None] * u[:, None, :], 0.0)
        Kl += (f / dl)[:, None, None] * (np.eye(2) - u[:, :, None] * u[:, None, :])
        N = 2 * (n - 1)
        ab = np.zeros((4, N))                # upper banded storage, 3 super-diagonals
        diag = np.zeros((n + 1, 2, 2))
        diag[:-1] += Kl
        diag[1:] += Kl
        on = kc * (p[:, 1] * ca - p[:, 0] * sa < 0.0)
        diag[:, 0, 0] += on * sa * sa
        diag[:, 0, 1] -= on * sa * ca
        diag[:, 1, 0] -= on * sa * ca
        diag[:, 1, 1] += on * ca * ca
        if walls:
            u = p[:, 0] * ca + p[:, 1] * sa
            on = kc * ((u < umin) | (u > umax))
            diag[:, 0, 0] += on * ca * ca
            diag[:, 0, 1] += on * sa * ca
            diag[:, 1, 0] += on * sa * ca
            diag[:, 1, 1] += on * sa * sa
        D = diag[1:-1]
        ab[3, 0::2] = D[:, 0, 0]
        ab[3, 1::2] = D[:, 1, 1]
        ab[2, 1::2] = D[:, 0, 1]             # (2i, 2i+1)
        off = -Kl[1:-1]                      # coupling node i (1..n-2) to node i+1
        # entries (2i, 2i+2), (2i+1, 2i+3): offset 2; (2i+1, 2i+2): offset 1; (2i, 2i+3): offset 3
        ab[1, 2::2] = off[:, 0, 0]
        ab[1, 3::2] = off[:, 1, 1]
        ab[2, 2::2] = off[:, 1, 0]
        ab[0, 3::2] = off[:, 0, 1]
        return ab

    k_full = kk
    for soft in (1.0,) if walls else (1e-2, 1e-1, 1.0):   # continuation in the stiffness
        kk = soft * k_full
        kc = 10.0 * kk.max()                 # seabed penalty: penetration ~ R / kc, micrometres
        E, g, p, d, dl, e, f, fv = parts(v)
        mu = 0.0
        for it in range(1000):
            if np.abs(g).max() <= (tol if soft == 1.0 else 1e-6) * scale:
                break
            if DEBUG:
                print(soft, it, E, np.abs(g).max(), mu)
            ab = hessian(p, d, dl, e, f)
            while True:
                a = ab.copy()
                a[3] += mu * (1.0 + np.abs(ab[3]))
                try:
                    step = -solveh_banded(a, g)
                    break
                except LinAlgError:
                    mu = max(10.0 * mu, 1e-12)
            t = 1.0
            while True:                      # backtracking on the energy (never uphill)
                En, gn, pn, dn, dln, en, fn, fvn = parts(v + t * step)
                if En <= E + 1e-4 * t * g @ step or t < 1e-8:
                    break
                t *= 0.5
            if En > E + 1e-4 * t * g @ step:     # no descent along this step: damp more
                if np.abs(g).max() <= 1e3 * tol * scale:
                    break                    # at the rounding level of the stiff links
                mu = max(100.0 * mu, 1e-9)
                continue
            v = v + t * step
            E, g, p, d, dl, e, f, fv = En, gn, pn, dn, dln, en, fn, fvn
            if t == 1.0 and np.abs(step).max() <= 1e-12 * S:
                break                        # a full Newton step below the rounding of positions
            mu = mu * 0.1 if t == 1.0 else max(10.0 * mu, 1e-12)
        else:
            raise RuntimeError("chain_equilibrium: Newton did not converge")
    reaction = -kc * np.minimum(p[:, 1] * ca - p[:, 0] * sa, 0.0)     # normal to the seabed
    u = p[:, 0] * ca + p[:, 1] * sa
    stop = -kc * (np.minimum(u - umin, 0.0) + np.maximum(u - umax, 0.0))    # + toward the fairlead
    return dict(x=p[:, 0], z=p[:, 1], s=s, conn=conn[:-1], reaction=reaction, tension_min=f.min(),
                residual=np.abs(g).max() / scale,
                reaction_stop=stop,
                H_fairlead=fv[-1, 0], V_fairlead=fv[-1, 1] + load[-1],
                H_anchor=fv[0, 0], V_anchor=fv[0, 1] - load[0])
