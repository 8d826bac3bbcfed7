"""Lifted arches between contact stretches (anchor on the seabed, H > 0).

A buoy at a connection or a buoyant segment (w < 0) inside the part of a line that would lie on
the seabed lifts the line off it: between two contact stretches hangs an *arch*, a suspended
piece whose ends touch the seabed tangentially. The same object is the sag bend of a lazy wave
that reaches the seabed a second time. :mod:`symmoor.catenary_scalar` calls :func:`fwd_lift`
for lines with a buoyant element and the anchor on the seabed; conventions there and in
``docs/catenary.md``.

An arch over the unstretched arc ``[s_lo, s_hi]`` (from the anchor) has one horizontal tension
``H_a = T cos(a)`` (``T`` the seabed tension where it touches down, the same at both ends: no
friction in the air) and the vertical tension ``H_a tan(a)`` at both ends (tangent to the
seabed), so its net weight is zero: ``G(s_lo) = G(s_hi)`` with ``G`` the cumulative weight from
the anchor (point bodies included). Its chord must lie along the seabed: ``rise(s_hi) = z - x
tan(a) = 0``, a bracketed 1-D solve for ``s_hi`` (``rise > 0`` with no chain on the fairlead
side of the buoyant element, ``< 0`` with none on the anchor side). The Jacobian of the map
(H, V_B) -> (X, Z) follows by implicit differentiation of ``rise = 0``. If ``G(s_hi) < 0`` the
arch reaches the anchor: the anchor is lifted (``V_A = H_a tan(a) - G(s_hi) > H_a tan(a)``),
the same 1-D solve with ``s_lo = 0``.

Which configuration holds for given fairlead tensions (H, V_B): the one with a single
touchdown (the first crossing of ``V = H tan a`` seen from the anchor, as for any line), unless
it puts a buoyant element on the seabed or passes below the seabed; then the touchdown is the
first crossing seen from the fairlead and the seabed run from there toward the anchor lifts
into an arch around each buoyant element it meets. The two coincide where the second contact
stretch shrinks to a point (the single-touchdown line just grazes the seabed), so the map stays
continuous.
"""

from __future__ import annotations

import math

from symmoor import catenary_scalar as _cs


def _prefix(line):
    S = getattr(line, "_S", None)
    if S is None:
        S = [0.0]
        for v in line.L:
            S.append(S[-1] + v)
        line._S = S
    return S


def _range(line, a, ga, b, gb):
    """Pieces of the arc ``[a, b]`` from the anchor side: ``(j, l, gl, bottom_is_connection)``;
    ``ga``, ``gb`` the gradients of the ends (the first piece's bottom is ``a``, the last
    piece's top ``b``)."""
    S = _prefix(line)
    out = []
    m = len(ga)
    for j in range(line.n):
        lo, hi = max(a, S[j]), min(b, S[j + 1])
        if hi > lo:
            out.append([j, hi - lo, [0.0] * m, S[j] > a])
    if out:
        out[0][2] = [g - h for g, h in zip(out[0][2], ga)]
        out[-1][2] = [g + h for g, h in zip(out[-1][2], gb)]
    return out


def _bed_items(line, rng):
    """``_bed`` items (fairlead side first) for the pieces ``rng`` of :func:`_range`."""
    return [(j, l, gl, line.P[j - 1] if conn else 0.0) for j, l, gl, conn in reversed(rng)]


def _susp_items(line, rng, V, gV):
    """``_susp`` items (anchor side first) for ``rng``, the vertical tension at its bottom ``V``."""
    items = []
    w = line.w
    for i, (j, l, gl, conn) in enumerate(rng):
        if i and conn:
            V += line.P[j - 1]
        V = V + w[j] * l
        gV = [a + w[j] * b for a, b in zip(gV, gl)]
        items.append((j, l, gl, V, gV))
    return items


def _first_buoyant(line, s):
    """Arc of the top of the first buoyant element (w < 0 segment, buoy) at or below arc ``s``,
    or ``None``."""
    S = _prefix(line)
    for j in range(line.n - 1, -1, -1):
        if S[j] >= s:
            continue
        if line.w[j] < 0.0:
            return min(S[j + 1], s)
        if j and line.P[j - 1] < 0.0:
            return S[j]
    return None


def _lift_off(line, s_hi):
    """Anchor-side end of an arch ending at ``s_hi``: ``(s_lo, ds_lo/ds_hi, N0, dN0/ds_hi)``
    with ``N0`` the net weight of ``[0, s_hi]`` when the arch reaches the anchor (``s_lo = 0``,
    else ``N0 = 0``); ``None`` if the net weight never falls below zero (no arch)."""
    S = _prefix(line)
    w, P = line.w, line.P
    jh = next(j for j in range(line.n) if S[j] < s_hi <= S[j + 1]) if s_hi > 0.0 else 0
    w_hi = w[jh]
    N = 0.0
    seen = False
    top = s_hi
    for j in range(jh, -1, -1):
        l = top - S[j]
        Nb = N + w[j] * l
        if Nb < 0.0:
            seen = True
        if seen and N < 0.0 <= Nb and w[j] > 0.0:
            return top + N / w[j], w_hi / w[j], 0.0, 0.0
        N = Nb
        if j:
            Na = N + P[j - 1]
            if Na < 0.0:
                seen = True
            elif seen and N < 0.0:
                raise _cs.NotCovered(f"the arch lifted by a buoyant element would leave the seabed at the "
                                     f"clump weight at connection {j} (a lift-off at a clump is not covered)")
            N = Na
        top = S[j]
    if not seen:
        return None
    if N >= 0.0:
        return None                  # pragma: no cover (returned inside the loop)
    return 0.0, 0.0, N, w_hi


def _arch(line, s_hi, T0, gT0, s_top, g_top, flags, want_pieces=False):
    """Seabed run from ``s_top`` (tension ``T0``) down to ``s_hi``, then the arch to its
    lift-off. Gradients over (H, V_B, s_hi). Returns a dict, or ``None`` (no arch)."""
    lo = _lift_off(line, s_hi)
    if lo is None:
        return None
    s_lo, ds_lo, N0, dN0 = lo
    ca, sa, t = line.ca, line.sa, line.t
    g_hi = [0.0, 0.0, 1.0]
    bed_rng = _range(line, s_hi, g_hi, s_top, list(g_top) + [0.0])
    bp = [] if want_pieces else None
    D, gD, T1, gT1 = line._bed(T0, list(gT0) + [0.0], _bed_items(line, bed_rng), flags, bp)
    if T1 <= 0.0:
        raise _cs.NotCovered("a buoy or buoyant segment would lift the part of the line that the "
                             "seabed friction holds slack (H = 0 there; not covered)")
    Ha = T1 * ca
    gHa = [ca * g for g in gT1]
    gs_lo = [0.0, 0.0, ds_lo]
    V0 = Ha * t - N0
    gV0 = [t * g for g in gHa]
    gV0[2] -= dN0
    arch_rng = _range(line, s_lo, gs_lo, s_hi, g_hi)
    items = _susp_items(line, arch_rng, V0, gV0)
    ap = [] if want_pieces else None
    x, gx, z, gz = line._susp(Ha, gHa, items, ap)
    return dict(s_lo=s_lo, gs_lo=gs_lo, D=D, gD=gD, T=T1, gT=gT1, x=x, gx=gx, z=z, gz=gz,
                rise=z - t * x, grise=[c - t * b for b, c in zip(gx, gz)], clipped=N0 < 0.0,
                VA=V0, gVA=gV0, Ha=Ha, gHa=gHa, bed_pieces=bp, arch_pieces=ap)


def _solve_arch(line, core_top, T0, gT0, s_top, g_top, flags, want_pieces):
    """1-D bracketed Newton for the arch's fairlead-side end in ``[core_top, s_top]``; returns
    the arch with gradients reduced to (H, V_B) by implicit differentiation."""
    lo, hi = core_top, s_top
    r = _arch(line, hi, T0, gT0, s_top, g_top, flags)
    if r is not None and r["rise"] > 0.0:
        raise _cs.NotCovered("the arch would reach past the touchdown (the line would not rest on the "
                             "seabed between them)")
    s = 0.5 * (lo + hi)
    for _ in range(200):
        r = _arch(line, s, T0, gT0, s_top, g_top, flags)
        if r is None:
            hi = s
            s = 0.5 * (lo + hi)
            continue
        f = r["rise"]
        if abs(f) <= 1e-13 * line.Lt:
            break
        if f > 0.0:
            lo = s
        else:
            hi = s
        d = r["grise"][2]
        sn = s - f / d if d != 0.0 else -1.0
        if hi - lo <= 1e-15 * line.Lt:
            break
        s = sn if lo < sn < hi else 0.5 * (lo + hi)
    r = _arch(line, s, T0, gT0, s_top, g_top, flags, want_pieces)
    if r is None:
        raise _cs.NotCovered("no arch over the buoyant element")        # pragma: no cover
    c = r["grise"][2]
    ds = [-r["grise"][0] / c, -r["grise"][1] / c]

    def red(g):
        return [g[0] + g[2] * ds[0], g[1] + g[2] * ds[1]]
    for key in ("gs_lo", "gD", "gT", "gx", "gz", "gVA", "gHa"):
        r[key] = red(r[key])
    r["s_hi"] = s
    return r


def _touchdown_from_fairlead(line, H, Vt):
    """First crossing of V = H tan(a) seen from the fairlead: ``(kind, k)`` as in
    ``Line._touchdown`` or ``None`` when the fully suspended V stays above it."""
    Ht = H * line.t
    w, L, P = line.w, line.L, line.P
    for i in range(line.n - 1, -1, -1):
        gt = Vt[i] - Ht
        if gt <= 0.0:
            return None
        if w[i] > 0.0 and gt - w[i] * L[i] <= 0.0:
            return "in", i
        if i and Vt[i - 1] - Ht <= 0.0:
            return "conn", i - 1
    return None


def _clearance(line, pieces):
    """Least height above the seabed of the local minima and the piece ends of a configuration
    (pieces from the anchor, anchor on the seabed)."""
    t = line.t
    x = z = 0.0
    c = math.inf
    for p in pieces:
        if p[0] == "susp":
            _, j, l, H, Vt = p
            wj, EAj = line.w[j], line.EA[j]
            Vb = Vt - wj * l
            Ht = H * t
            if wj > 0.0 and Vb < Ht < Vt:
                dx, dz = _cs._sp(H, Ht, (Ht - Vb) / wj, wj, EAj)[:2]
                c = min(c, z + dz - t * (x + dx))
            dx, dz = _cs._sp(H, Vt, l, wj, EAj)[:2]
            x += dx
            z += dz
            c = min(c, z - t * x)
        elif p[0] == "bed":
            _, j, l, T, r = p
            d = l + _cs._bed_stretch(T, r, l, l) / line.EA[j]
            x += d * line.ca
            z += d * line.sa
    return c


def fwd_lift(line, H, VB, Vt, VA, pieces, flags):
    """``Line.fwd`` for a line with a buoyant element and the anchor on the seabed."""
    pl, fl = [], set()
    out = line.fwd(H, VB, pl, fl, _plain=True)
    line.arches = 0
    if not fl and _clearance(line, pl) >= -1e-12 * line.Lt:
        if pieces is not None:
            pieces.extend(pl)
        flags |= fl
        return out
    td = _touchdown_from_fairlead(line, H, Vt)
    if td is None:
        if pieces is not None:
            pieces.extend(pl)
        flags |= fl
        return out
    return _walk(line, H, VB, Vt, td, pieces, flags)


def _walk(line, H, VB, Vt, td, pieces, flags):
    kind, k = td
    n, w, L, P, t, ca, sa = line.n, line.w, line.L, line.P, line.t, line.ca, line.sa
    S = _prefix(line)
    Ht = H * t
    g1 = [0.0, 1.0]
    susp = []
    if kind == "in":
        Ls = (Vt[k] - Ht) / w[k]
        gLs = [-t / w[k], 1.0 / w[k]]
        susp.append((k, Ls, gLs, Vt[k], g1))
        s_top, g_top = S[k + 1] - Ls, [-gLs[0], -gLs[1]]
        T, gT = H / ca, [1.0 / ca, 0.0]
    else:
        Vab = Vt[k] + P[k]
        gab = Vab - Ht
        cbe = line.cbe
        T = H * ca + (Vab - P[k]) * sa - cbe * ca * (P[k] - gab)
        gT = [ca - cbe * sa, sa + cbe * ca]
        s_top, g_top = S[k + 1], [0.0, 0.0]
    for j in range(k + 1, n):
        susp.append((j, L[j], [0.0, 0.0], Vt[j], g1))
    x, gx, z, gz = line._susp(H, [1.0, 0.0], susp, None)
    D = 0.0
    gD = [0.0, 0.0]
    blocks = []                   # pieces from the fairlead side, each block in anchor order
    want = pieces is not None
    if want:
        sp = []
        line._susp(H, [1.0, 0.0], susp, sp)
        blocks.append(sp)
    arches = 0
    HA = VA = None
    while True:
        core = _first_buoyant(line, s_top)
        if core is None:
            bp = [] if want else None
            rng = _range(line, 0.0, [0.0, 0.0], s_top, g_top)
            d, gd, TA, gTA = line._bed(T, gT, _bed_items(line, rng), flags, bp)
            D += d
            gD = [a + b for a, b in zip(gD, gd)]
            HA, VA, gHA, gVA = TA * ca, TA * sa, [ca * g for g in gTA], [sa * g for g in gTA]
            if want:
                blocks.append(bp[::-1])
            break
        r = _solve_arch(line, core, T, gT, s_top, g_top, flags, want)
        arches += 1
        D += r["D"]
        gD = [a + b for a, b in zip(gD, r["gD"])]
        x += r["x"]
        z += r["z"]
        gx = [a + b for a, b in zip(gx, r["gx"])]
        gz = [a + b for a, b in zip(gz, r["gz"])]
        if want:
            blocks.append(r["bed_pieces"][::-1])
            blocks.append(r["arch_pieces"])
        if r["clipped"]:
            HA, VA, gHA, gVA = r["Ha"], r["VA"], r["gHa"], r["gVA"]
            break
        T, gT = r["T"], r["gT"]
        s_top, g_top = r["s_lo"], r["gs_lo"]
    line.arches = arches
    line.arch_clipped = HA is not None and arches > 0 and r["clipped"]
    if want:
        pieces.append(("anchor", HA, VA))
        for b in reversed(blocks):
            pieces.extend(b)
    X = x + D * ca
    Z = z + D * sa
    J = [[gx[0] + ca * gD[0], gx[1] + ca * gD[1]], [gz[0] + sa * gD[0], gz[1] + sa * gD[1]]]
    return X, Z, J, HA, VA, gHA, gVA


# --------------------------------------------------------------------------------------------
# slack line (H = 0): a buoyant element in the lying part stands up as a vertical tent
# --------------------------------------------------------------------------------------------
def _vert_range(line, a, b):
    """Height reached over the arc ``[a, b]`` hanging vertically with zero tension at ``a``,
    the lowest height on the way and the ``("vert", j, l, V_bottom)`` pieces."""
    rng = _range(line, a, [0.0], b, [0.0])
    sub = _cs.Line([p[1] for p in rng], [line.w[p[0]] for p in rng], [line.EA[p[0]] for p in rng],
                   [line.P[p[0] - 1] for p in rng[1:]])
    Z, _, _, zmin = _cs._vertical_extent(sub, 0.0)
    pieces = []
    V = 0.0
    for i, (j, l, _, conn) in enumerate(rng):
        if i and conn:
            V += line.P[j - 1]
        pieces.append(("vert", j, l, V))
        V += line.w[j] * l
    return Z, zmin, pieces


def slack_tents(line, sA, sB):
    """Vertical tents lifted by the buoyant elements lying between the feet ``sA < sB`` of a
    slack line: list of ``(s_lo, s_hi, pieces)`` from the anchor. A tent over ``[s_lo, s_hi]``
    has zero net weight and both legs reach the same height (the line hangs vertically from the
    buoyant element down to the seabed on either side, zero tension at the feet)."""
    out = []
    top = sB
    while True:
        core = _first_buoyant(line, top)
        if core is None or core <= sA:
            break
        lo, hi = core, top
        zhi = None
        lo_hi = _lift_off(line, hi)
        if lo_hi is not None and lo_hi[2] >= 0.0:
            zhi = _vert_range(line, lo_hi[0], hi)[0]
        if zhi is not None and zhi > 0.0:
            raise _cs.NotCovered("a buoy or buoyant segment of a slack line would lift the line up to "
                                 "the fairlead's vertical hang (not covered)")
        for _ in range(200):
            s = 0.5 * (lo + hi)
            r = _lift_off(line, s)
            if r is None:
                hi = s
                continue
            if r[2] < 0.0:
                lo = s
                continue
            z = _vert_range(line, r[0], s)[0]
            if z > 0.0:
                lo = s
            else:
                hi = s
            if hi - lo <= 1e-14 * line.Lt:
                break
        s = 0.5 * (lo + hi)
        r = _lift_off(line, s)
        s_lo = r[0] if r is not None and r[2] >= 0.0 else -1.0
        if s_lo < sA:
            raise _cs.NotCovered("a buoy or buoyant segment of a slack line would lift the line up to "
                                 "the anchor (not covered)")
        _, zmin, pcs = _vert_range(line, s_lo, s)
        if zmin < -1e-9 * line.Lt:
            raise _cs.NotCovered("a buoyant tent of a slack line would fold below the seabed")
        out.append((s_lo, s, pcs))
        top = s_lo
    return out[::-1]


def slack_lying(line, sA, sB, Dfeet):
    """Lying part of a slack line between the feet with its tents: ``(lying arc, pieces)``, or
    ``None`` when the lying arc is shorter than the distance between the feet (not slack)."""
    tents = slack_tents(line, sA, sB)
    lying = sB - sA - sum(b - a for a, b, _ in tents)
    if lying < 0.0 or lying < Dfeet * (1.0 - 1e-14):
        return None
    pieces = []
    cuts = [(a, b, p) for a, b, p in tents] + [(sB, sB, [])]
    s = sA
    for a, b, tp in cuts:
        for j, l, _, _ in _range(line, s, [0.0], a, [0.0]):
            if line.w[j] < 0.0:
                raise _cs.NotCovered(f"buoyant segment {j + 1} would rest on the seabed of a slack line")
            pieces.append(("heap", j, l, lying, Dfeet))
        pieces.extend(tp)
        s = b
    return lying, pieces
