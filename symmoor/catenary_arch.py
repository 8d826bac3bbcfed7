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
    ca, t = line.ca, line.t
    m = len(gT0)
    g_hi = [0.0] * m + [1.0]
    bed_rng = _range(line, s_hi, g_hi, s_top, list(g_top) + [0.0])
    bp = [] if want_pieces else None
    D, gD, T1, gT1 = line._bed(T0, list(gT0) + [0.0], _bed_items(line, bed_rng), flags, bp)
    if T1 <= 0.0:
        return {"rise": math.inf}        # inside the zero-tension part: s_hi lies higher
    Ha = T1 * ca
    gHa = [ca * g for g in gT1]
    gs_lo = [0.0] * m + [ds_lo]
    V0 = Ha * t - N0
    gV0 = [t * g for g in gHa]
    gV0[m] -= dN0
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
        if f == math.inf:
            lo = s
            s = 0.5 * (lo + hi)
            continue
        if abs(f) <= 1e-13 * line.Lt:
            break
        if f > 0.0:
            lo = s
        else:
            hi = s
        d = r["grise"][-1]
        sn = s - f / d if d != 0.0 else -1.0
        if hi - lo <= 1e-15 * line.Lt:
            break
        s = sn if lo < sn < hi else 0.5 * (lo + hi)
    r = _arch(line, s, T0, gT0, s_top, g_top, flags, want_pieces)
    if r is None or r["rise"] == math.inf:
        raise _cs.NotCovered("no arch over the buoyant element")        # pragma: no cover
    m = len(gT0)
    c = r["grise"][m]
    ds = [-r["grise"][i] / c for i in range(m)]

    def red(g):
        return [g[i] + g[m] * ds[i] for i in range(m)]
    for key in ("gs_lo", "gD", "gT", "gx", "gz", "gVA", "gHa"):
        r[key] = red(r[key])
    r["s_hi"] = s
    return r


def branch_name(line, base):
    """Branch of a solution with arches or tents (``line.arches``, ``line.tents`` set by the
    last forward evaluation)."""
    if line.arch_clipped:
        return base + ", arch from the anchor"
    return base + (", lifted arch" if line.arches else "") + (", lifted tent" if line.tents else "")


def _touchdown_from_fairlead(line, H, Vt):
    """First crossing of V = H tan(a) seen from the fairlead: ``(kind, k)`` as in
    ``Line._touchdown`` or ``None`` when the fully suspended V stays above it."""
    Ht = H * line.t
    w, L = line.w, line.L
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
    line.arches = line.tents = 0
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
    want = pieces is not None
    sp = []
    if want:
        line._susp(H, [1.0, 0.0], susp, sp)
    X, Z, J, HA, VA, gHA, gVA = _bed_walk(line, T, gT, s_top, g_top, x, gx, z, gz, sp, pieces, flags)
    return X, Z, [J[0][:2], J[1][:2]], HA, VA, gHA, gVA


def _bed_walk(line, T, gT, s_top, g_top, x, gx, z, gz, sp, pieces, flags):
    """March the seabed from arc ``s_top`` (tension ``T``) to the anchor, lifting an arch around
    each buoyant element; ``x, z`` (gradients ``gx, gz``) the extent of what lies above ``s_top``,
    ``sp`` its pieces. Gradients over the caller's unknowns."""
    ca, sa = line.ca, line.sa
    m = len(gT)
    D = 0.0
    gD = [0.0] * m
    want = pieces is not None
    blocks = [sp] if want else []   # pieces from the fairlead side, each block in anchor order
    arches = tents = 0
    r = None
    HA = VA = None
    while True:
        core = _first_buoyant(line, s_top)
        if core is None:
            bp = [] if want else None
            rng = _range(line, 0.0, [0.0] * m, s_top, g_top)
            d, gd, TA, gTA = line._bed(T, gT, _bed_items(line, rng), flags, bp)
            D += d
            gD = [a + b for a, b in zip(gD, gd)]
            HA, VA, gHA, gVA = TA * ca, TA * sa, [ca * g for g in gTA], [sa * g for g in gTA]
            if want:
                blocks.append(bp[::-1])
            break
        tail = _zero_tension_tail(line, T, gT, s_top, g_top, flags, want)
        if tail is not None:
            d, gd, bl, VA = tail          # VA > 0: a tent standing on the anchor lifts it
            D += d
            gD = [a + b for a, b in zip(gD, gd)]
            HA = 0.0
            gHA, gVA = [0.0] * m, [0.0] * m
            blocks.extend(bl)
            tents = sum(1 for b in bl if b and b[0][0] == "vert") if want else 1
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
    line.arches, line.tents = arches, tents
    line.arch_clipped = arches > 0 and not tents and r["clipped"]
    if want:
        pieces.append(("anchor", HA, VA))
        for b in reversed(blocks):
            pieces.extend(b)
    X = x + D * ca
    Z = z + D * sa
    J = [[a + ca * b for a, b in zip(gx, gD)], [a + sa * b for a, b in zip(gz, gD)]]
    return X, Z, J, HA, VA, gHA, gVA


def _zero_tension_tail(line, T, gT, s_top, g_top, flags, want):
    """If the seabed friction takes the tension to zero before the next buoyant element can lift
    an arch, the rest of the line lies with zero tension (held where it lies) and each buoyant
    element in it stands up as a vertical tent: ``(D, gD, blocks)``; else ``None``."""
    if not line.held or line.cbe == 0.0:
        return None
    m = len(gT)
    z0 = [0.0] * m
    core = _first_buoyant(line, s_top)
    _, _, Tc, _ = line._bed(T, gT, _bed_items(line, _range(line, core, z0, s_top, g_top)), set())
    if Tc > 0.0:                     # tension left where the buoyant element starts: an arch
        return None
    tents = slack_tents(line, 0.0, s_top)
    if not tents:
        return None
    hi = tents[-1][1]
    _, _, Th, _ = line._bed(T, gT, _bed_items(line, _range(line, hi, z0, s_top, g_top)), set())
    if Th > 0.0:
        return None
    D, gD = 0.0, [0.0] * m
    blocks = []
    top, gtop = s_top, g_top
    for a, b, tp, _ in reversed([(0.0, 0.0, [], 0.0)] + tents):
        bp = [] if want else None
        d, gd, T, gT = line._bed(T, gT, _bed_items(line, _range(line, b, z0, top, gtop)), flags, bp)
        D += d
        gD = [u + v for u, v in zip(gD, gd)]
        if want:
            blocks.append(bp[::-1])
            blocks.append(tp)
        top, gtop = a, z0
    return D, gD, blocks, tents[0][3]


def on_seabed_lift(line, X):
    """Fairlead and anchor on the seabed, the line lying at the fairlead, buoyant elements
    lifting arches between: 1-D solve for the tension ``T`` at the fairlead (along the seabed).
    ``None`` when the top segment is buoyant (the line leaves the fairlead upward: Newton)."""
    if line.w[-1] <= 0.0:
        return None
    ca, sa = line.ca, line.sa

    def ext(T, pieces=None):
        flags = set()
        out = _bed_walk(line, T, [1.0], line.Lt, [0.0], 0.0, [0.0], 0.0, [0.0], [], pieces, flags)
        if flags:
            raise _cs.NotCovered(_cs._flag_text(line, sorted(flags)))
        return out
    scale = sum(abs(a * b) for a, b in zip(line.w, line.L)) + sum(abs(p) for p in line.P)
    lo, hi = 0.0, scale
    while ext(hi)[0] < X:
        hi *= 2.0
        if hi > 1e6 * scale + 1e3 * max(line.EA):
            raise _cs.NotCovered("no tension stretches the line over the span")   # pragma: no cover
    T = 0.5 * hi
    for _ in range(200):
        r = ext(T)
        f = r[0] - X
        if f > 0.0:
            hi = T
        else:
            lo = T
        if abs(f) <= 1e-13 * line.Lt or hi - lo <= 1e-15 * hi:
            break
        TN = T - f / r[2][0][0]
        T = TN if lo < TN < hi else 0.5 * (lo + hi)
    pieces = []
    Xr, Zr, J, HA, VA, gHA, gVA = ext(T, pieces)
    k = 1.0 / (J[0][0] / ca)              # dT / d(distance along the seabed)
    K = [[k * ca * ca, k * ca * sa], [k * sa * ca, k * sa * sa]]
    dA = [[gHA[0] * k * ca, gHA[0] * k * sa], [gVA[0] * k * ca, gVA[0] * k * sa]]
    kind = branch_name(line, "seabed")
    grounded = sum(p[2] for p in pieces if p[0] in ("bed", "pile"))
    return _cs.Solution(T * ca, T * sa, HA, VA, K, grounded, kind, pieces, 0, dA)


# --------------------------------------------------------------------------------------------
# slack line (H = 0): a buoyant element in the lying part stands up as a vertical tent
# --------------------------------------------------------------------------------------------
def _vert_range(line, a, b, V0=0.0):
    """Height reached over the arc ``[a, b]`` hanging vertically with the tension ``V0`` at
    ``a`` (0 at a foot on the seabed, the uplift at the anchor), the lowest height on the way and
    the ``("vert", j, l, V_bottom)`` pieces."""
    rng = _range(line, a, [0.0], b, [0.0])
    sub = _cs.Line([p[1] for p in rng], [line.w[p[0]] for p in rng], [line.EA[p[0]] for p in rng],
                   [line.P[p[0] - 1] for p in rng[1:]])
    Z, _, _, zmin = _cs._vertical_extent(sub, V0)
    pieces = []
    V = V0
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
            raise _cs.NotCovered("a buoy or buoyant segment of a slack line (H = 0) would reach into the "
                                 "fairlead's vertical hang and fold it (a vertical fold in the water "
                                 "is not covered)")
        for _ in range(200):
            s = 0.5 * (lo + hi)
            r = _lift_off(line, s)
            if r is None:
                hi = s
                continue
            if r[2] < 0.0 and sA > 0.0:
                lo = s
                continue
            z = _vert_range(line, r[0], s, -r[2])[0]
            if z > 0.0:
                lo = s
            else:
                hi = s
            if hi - lo <= 1e-14 * line.Lt:
                break
        s = 0.5 * (lo + hi)
        r = _lift_off(line, s)
        s_lo = r[0] if r is not None and (r[2] >= 0.0 or sA == 0.0) else -1.0
        z, zmin, pcs = _vert_range(line, s_lo, s, -r[2]) if s_lo >= sA else (math.inf, 0.0, [])
        if s_lo < sA or abs(z) > 1e-9 * line.Lt:
            raise _cs.NotCovered("a buoy or buoyant segment of a slack line (H = 0) would lift the line "
                                 "up to the anchor or its hang, with too little line below it to balance "
                                 "its lift (a vertical tent from the anchor is not covered)")
        if zmin < -1e-9 * line.Lt:
            raise _cs.NotCovered("a buoyant tent of a slack line would fold below the seabed")
        out.append((s_lo, s, pcs, -r[2]))      # -r[2] > 0: the tent stands on the anchor
        if r[2] < 0.0:
            break
        top = s_lo
    return out[::-1]


def slack_lying(line, sA, sB, Dfeet):
    """Lying part of a slack line between the feet with its tents: ``(lying arc, pieces)``, or
    ``None`` when the lying arc is shorter than the distance between the feet (not slack)."""
    try:
        tents = slack_tents(line, sA, sB)
    except _cs.NotCovered as err:        # no slack equilibrium; H > 0 may have one
        line.seen.add(str(err))
        return None
    lying = sB - sA - sum(b - a for a, b, _, _ in tents)
    if lying < 0.0 or lying < Dfeet * (1.0 - 1e-14):
        return None
    pieces = []
    cuts = [(a, b, p) for a, b, p, _ in tents] + [(sB, sB, [])]
    s = sA
    for a, b, tp in cuts:
        for j, l, _, _ in _range(line, s, [0.0], a, [0.0]):
            if line.w[j] < 0.0:
                raise _cs.NotCovered(f"buoyant segment {j + 1} would rest on the seabed of a slack line")
            pieces.append(("heap", j, l, lying, Dfeet))
        pieces.extend(tp)
        s = b
    return lying, pieces, tents[0][3] if tents else 0.0
