"""Scalar catenary solver for every branch of one line (pure Python ``math``, no numpy per call).

:mod:`symmoor.catenary` calls :func:`solve` for one line (its public ``solve_segment`` and
``solve_line``) and for the points of a batch that its vectorised path does not cover. The
physics and the conventions are documented in ``docs/catenary.md``; in short:

* the line runs from end A (anchor, origin) to end B (fairlead, at ``(X, Z)``); segments
  ``(L_i, w_i, EA_i)`` from A, point bodies ``P_k`` [N, + down] at the connections;
* the seabed is the straight line ``z = -h_a + x tan(alpha)`` (``h_a`` the anchor height);
  Coulomb friction ``cb`` acts only when the anchor is on the seabed (``h_a = 0``), fully
  mobilised toward the fairlead; where the tension on the seabed falls to zero the rest lies
  straight and unstretched, which needs ``cb >= |tan(alpha)|`` (else the line would slide:
  refused);
* branches: fully suspended; anchor-side contact with touchdown (inside a segment or at a
  clump weight); U-shape (``h_a > 0``, contact inside the line, frictionless); slack
  (``H = 0``: vertical hang(s), the rest lying); vertical (``X = 0``); entirely on the seabed;
  fairlead on the seabed with the anchor above it (solved reversed); with a buoy or buoyant
  segment and the anchor on the seabed: arches lifted between contact stretches (also a lazy
  wave touching down twice), an arch from the anchor, and vertical tents of slack lines (the
  section "lifted arches" at the end of this module).

For ``H > 0`` the unknowns are the fairlead tensions ``(H, V_B)``. The map ``(H, V_B) -> (X, Z)``
is evaluated in closed form per piece with its analytic Jacobian: the vertical tension a fully
suspended line would have (``V_B`` minus the weight below) decides where the line touches the
seabed, so the map is continuous across the branches, and damped Newton on ``(log H, V_B)``
inverts it. In the U-shape the weight of the anchor-side hanging piece is a third unknown fixed
by the anchor height (bracketed inner solve, implicit differentiation for the Jacobian).
"""

from __future__ import annotations

import math

__all__ = ["Line", "solve", "Solution", "NotCovered"]

#: one piece of a solved profile: its kind ("anchor", "vert", "susp", "bed", "pile", "heap",
#: "clump") and its numbers (segment index, length, forces), as the profile code reads them
Piece = tuple[str, float, float, *tuple[float, ...]]

_GL = [(0.5 * (1.0 + t), 0.5 * w) for t, w in zip(
    (-0.9739065285171717, -0.8650633666889845, -0.6794095682990244, -0.4333953941292472,
     -0.1488743389816312, 0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
     0.8650633666889845, 0.9739065285171717),
    (0.0666713443086881, 0.1494513491505806, 0.2190863625159820, 0.2692667193099963,
     0.2955242247147529, 0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
     0.1494513491505806, 0.0666713443086881))]


class NotCovered(Exception):
    """The inputs have no solution in the solver's model, or one it does not cover (reason)."""


class _ArchAtClump(NotCovered):
    """An arch's fairlead-side end stops at the clump weight at arc ``S[j]`` (the rise jumps
    there); :func:`_solve_arch_at_clump` solves that configuration."""

    def __init__(self, msg, j):
        super().__init__(msg)
        self.j = j


def _asinhc(u):
    if abs(u) < 1e-4:
        return 1.0 - u * u / 6.0 + 0.075 * u ** 4
    return math.asinh(u) / u


def _sp(H, Vt, L, w, EA):
    """Suspended piece: extents and partials ``(dx, dz, x_H, x_V, x_L, z_H, z_V, z_L)``.

    ``H > 0`` horizontal tension, ``Vt`` vertical tension at the piece's top, ``L >= 0`` its
    unstretched length; the bottom has ``Vt - w L``. Divided differences keep ``w -> 0`` exact.
    """
    a = Vt / H
    b = (Vt - w * L) / H
    Sa = math.sqrt(1.0 + a * a)
    Sb = math.sqrt(1.0 + b * b)
    d = a - b
    same = a * b >= 0.0
    if same:
        den = a * Sb + b * Sa
        q = (a + b) / den if den != 0.0 else 1.0
        F1 = q * _asinhc(d * q)
        Dh = q / (Sa * Sb)
    else:
        F1 = (math.asinh(a) - math.asinh(b)) / d
        Dh = (a / Sa - b / Sb) / d
    F2 = (a + b) / (Sa + Sb)
    Dg = -(a + b) / ((Sa + Sb) * Sa * Sb)
    if same and abs(d) <= 0.25 * max(1.0, min(abs(a), abs(b))):
        Dphi = 0.0
        for t, wt in _GL:
            x = b + d * t
            Dphi += wt * x * x / (1.0 + x * x) ** 1.5
    else:
        Dphi = (math.asinh(a) - a / Sa - math.asinh(b) + b / Sb) / d
    LH = L / H
    return (L * F1 + H * L / EA, L * F2 + L * (a + b) * H / (2.0 * EA),
            LH * Dphi + L / EA, LH * Dg, 1.0 / Sb + H / EA,
            LH * Dg, LH * Dh + L / EA, b / Sb + b * H / EA)


def _add(g, h, f=1.0):
    return [x + f * y for x, y in zip(g, h)]


def _scale(g, f):
    return [f * x for x in g]


class Solution:
    """Result of :func:`solve` (SI): fairlead and anchor forces, stiffness, pieces, branch."""

    __slots__ = ("H", "V", "H_A", "V_A", "K", "grounded", "branch", "pieces", "iterations",
                 "strain", "dA", "dA_ha", "dB_ha")

    def __init__(self, H, V, H_A, V_A, K, grounded, branch, pieces, iterations=0, dA=None):
        self.H, self.V, self.H_A, self.V_A = H, V, H_A, V_A
        self.K = K
        self.grounded = grounded
        self.branch = branch
        self.pieces = pieces
        self.iterations = iterations
        self.strain = 0.0
        self.dA = dA            # d(H_A, V_A)/d(X, Z) when known (2x2 nested lists)
        self.dA_ha = (0.0, 0.0)  # d(H_A, V_A)/d(anchor height) at fixed (X, Z)
        self.dB_ha = (0.0, 0.0)  # d(H, V)/d(anchor height) at fixed (X, Z)


class Line:
    """One line and its seabed: segments from the anchor, point bodies, geometry (SI)."""

    def __init__(self, L, w, EA, P=None, cb=0.0, anchor_height=0.0, slope_deg=0.0):
        self.n = len(L)
        self.L, self.w, self.EA = list(map(float, L)), list(map(float, w)), list(map(float, EA))
        self.P = list(map(float, P)) if P is not None else [0.0] * (self.n - 1)
        self.ha = float(anchor_height)
        self.slope_deg = float(slope_deg)
        if self.slope_deg == 0.0:
            self.ca, self.sa, self.t = 1.0, 0.0, 0.0
        else:
            a = math.radians(self.slope_deg)
            self.ca, self.sa, self.t = math.cos(a), math.sin(a), math.tan(a)
        self.cb = float(cb)
        self.cbe = self.cb if self.ha == 0.0 else 0.0       # friction only at an anchor on the seabed
        self.Lt = sum(self.L)
        self.held = self.ca * self.cbe >= abs(self.sa)       # zero-tension line stays put
        self.W = sum(wi * Li for wi, Li in zip(self.w, self.L)) + sum(self.P)
        self.seen: set = set()          # reasons met while iterating (for the error message)
        self.stalls: list[tuple[float, float]] = []     # where Newton stopped (H, V_B)
        self.mirrored = False           # the reversed copy of a user's line (_reverse)
        self.lift = any(v < 0.0 for v in self.w) or any(v < 0.0 for v in self.P)   # may lift arches
        self.arches = self.tents = 0      # lifted arches / tents of the last forward evaluation
        self.arch_clipped = False
        self.u_warm = None              # (kind, index, u / u_max) of the last U-shape inner solve
        self.clump_pile = False         # an arch leaves the seabed at a clump slid down to the anchor's pile
        self.slide_refusal: str | None = None   # why a line sliding toward the fairlead has no slide

    def reversed(self) -> Line:
        """The same line seen from the other end (anchor height 0, slope mirrored, no friction)."""
        return Line(self.L[::-1], self.w[::-1], self.EA[::-1], self.P[::-1], 0.0, 0.0, -self.slope_deg)

    # ----------------------------------------------------------------------------------------
    # forward map (H, V_B) -> (X, Z) for H > 0
    # ----------------------------------------------------------------------------------------
    def _virtual(self, VB):
        """Vertical tension at each segment top if the whole line were suspended."""
        n, w, L, P = self.n, self.w, self.L, self.P
        Vt = [0.0] * n
        v = VB
        for i in range(n - 1, -1, -1):
            Vt[i] = v
            v -= w[i] * L[i]
            if i:
                v -= P[i - 1]
        return Vt, v

    def _touchdown(self, H, Vt):
        """Where the suspended part ends going from the anchor: (kind, index).

        kind ``None`` (fully suspended), ``"in"`` (inside segment k), ``"conn"`` (at the
        connection above segment k, a clump resting on the seabed), ``"all"`` (whole line).
        """
        Ht = H * self.t
        w, L, P = self.w, self.L, self.P
        if Vt[0] - w[0] * L[0] - Ht >= 0.0 or w[0] <= 0.0:
            return None, -1                  # lifts off at the anchor (a buoyant end never lies)
        for i in range(self.n):
            gtop = Vt[i] - Ht
            if gtop > 0.0:
                return "in", i
            if i == self.n - 1:
                return "all", i
            if gtop + P[i] > 0.0:
                return "conn", i
        return "all", self.n - 1     # pragma: no cover

    def _susp(self, H, gH, items, pieces=None):
        """Sum the extents of suspended pieces ``(j, l, gl, Vtop, gVtop)`` listed from the
        anchor side; gradients are lists over the unknowns. Returns x, gx, z, gz."""
        x = z = 0.0
        m = len(gH)
        gx = [0.0] * m
        gz = [0.0] * m
        for j, l, gl, Vt, gV in items:
            dx, dz, xH, xV, xL, zH, zV, zL = _sp(H, Vt, l, self.w[j], self.EA[j])
            if pieces is not None:
                pieces.append(("susp", j, l, H, Vt))
            x += dx
            z += dz
            for c in range(m):
                gx[c] += xH * gH[c] + xV * gV[c] + xL * gl[c]
                gz[c] += zH * gH[c] + zV * gV[c] + zL * gl[c]
        return x, gx, z, gz

    def _bed(self, T, gT, items, flags, pieces=None):
        """March a seabed run from its fairlead side toward the anchor.

        ``items``: ``(j, l, gl, P_below)`` from the fairlead side; ``P_below`` is the point body
        at the anchor-side end of the piece (0 for none). Returns along-slope extent D, gD, the
        tension at the anchor-side end T, gT.
        """
        sa, ca, cbe = self.sa, self.ca, self.cbe
        m = len(gT)
        D = 0.0
        gD = [0.0] * m
        zero = T <= 0.0
        if zero:
            T, gT = 0.0, [0.0] * m
        for j, l, gl, Pb in items:
            wj, EAj = self.w[j], self.EA[j]
            if wj < 0.0 and l > 0.0:
                flags.add(f"buoyant segment {j + 1} would rest on the seabed")
            r = wj * (sa + cbe * ca)
            if pieces is not None:
                pieces.append(("bed", j, l, T, r))
            if zero:
                if self.held:                 # lies straight, unstretched, where it was laid
                    D += l
                    gD = _add(gD, gl)
                elif pieces is not None:      # slides down to the anchor and piles up there
                    pieces[-1] = ("pile", j, l)
            else:
                Te = T - r * l
                if r > 0.0 and Te <= 0.0:
                    l0 = T / r
                    D += (l if self.held else l0) + T * T / (2.0 * r * EAj)
                    gD = [a + (b if self.held else c / r) + T / (r * EAj) * c for a, b, c in zip(gD, gl, gT)]
                    if pieces is not None and not self.held:
                        pieces[-1] = ("bed", j, l0, T, r)
                        pieces.append(("pile", j, l - l0))
                    T, gT, zero = 0.0, [0.0] * m, True
                else:
                    D += l + (T * l - 0.5 * r * l * l) / EAj
                    gD = [a + b * (1.0 + Te / EAj) + c * (l / EAj) for a, b, c in zip(gD, gl, gT)]
                    gT = [c - r * b for b, c in zip(gl, gT)]
                    T = Te
            if Pb != 0.0:
                if Pb < 0.0:
                    flags.add("a buoy would rest on the seabed")
                if not zero:
                    dT = Pb * (sa + cbe * ca)
                    if dT > 0.0 and T - dT <= 0.0:
                        T, gT, zero = 0.0, [0.0] * m, True
                    else:
                        T -= dT
        return D, gD, T, gT

    def fwd(self, H, VB, pieces=None, flags=None, _plain=False):
        """``(X, Z, J, HA, VA, gHA, gVA)`` of the configuration with fairlead tensions (H, V_B).

        ``J`` = d(X, Z)/d(H, V_B) as ``[[XH, XV], [ZH, ZV]]``; ``gHA``, ``gVA`` the gradients of
        the anchor force w.r.t. (H, V_B). ``pieces`` (a list) receives the pieces for profiles.
        """
        if flags is None:
            flags = set()
        Vt, VA = self._virtual(VB)
        if self.ha > 0.0:
            return self._fwd_hanging_anchor(H, VB, Vt, VA, pieces, flags)
        if self.lift and not _plain:             # buoyant elements: arches between contacts
            return fwd_lift(self, H, VB, Vt, VA, pieces, flags)
        kind, k = self._touchdown(H, Vt)
        n, w, L, P, t = self.n, self.w, self.L, self.P, self.t
        g1 = [0.0, 1.0]
        if kind is None:
            items = [(j, L[j], [0.0, 0.0], Vt[j], g1) for j in range(n)]
            x, gx, z, gz = self._susp(H, [1.0, 0.0], items, pieces)
            if pieces is not None:
                pieces.insert(0, ("anchor", H, VA))
            return x, z, [[gx[0], gx[1]], [gz[0], gz[1]]], H, VA, [1.0, 0.0], [0.0, 1.0]
        Ht = H * t
        bed = []
        susp = []
        if kind == "in":
            wk = w[k]
            Ls = (Vt[k] - Ht) / wk
            gLs = [-t / wk, 1.0 / wk]
            susp.append((k, Ls, gLs, Vt[k], g1))
            bed.append((k, L[k] - Ls, [-gLs[0], -gLs[1]], P[k - 1] if k else 0.0))
            T, gT = H / self.ca, [1.0 / self.ca, 0.0]
            first = k - 1
        elif kind == "conn":
            Vab = Vt[k] + P[k]
            gab = Vab - Ht
            cbe, ca, sa = self.cbe, self.ca, self.sa
            T = H * ca + (Vab - P[k]) * sa - cbe * ca * (P[k] - gab)
            gT = [ca - cbe * sa, sa + cbe * ca]
            first = k
        else:                                   # whole line on the seabed: extension for Newton
            T, gT = H / self.ca, [1.0 / self.ca, 0.0]
            first = n - 1
        for j in range(first, -1, -1):
            bed.append((j, L[j], [0.0, 0.0], P[j - 1] if j else 0.0))
        for j in range(k + 1, n):
            susp.append((j, L[j], [0.0, 0.0], Vt[j], g1))
        bp = [] if pieces is not None else None
        D, gD, TA, gTA = self._bed(T, gT, bed, flags, bp)
        ca, sa = self.ca, self.sa
        if pieces is not None:
            pieces.append(("anchor", TA * ca, TA * sa))
            pieces.extend(reversed(bp))
        x, gx, z, gz = self._susp(H, [1.0, 0.0], susp, pieces)
        X = x + D * ca
        Z = z + D * sa
        J = [[gx[0] + ca * gD[0], gx[1] + ca * gD[1]], [gz[0] + sa * gD[0], gz[1] + sa * gD[1]]]
        if kind == "all":                       # keep the map invertible where V_B < H tan(alpha)
            c = self.Lt / (abs(self.W) + H)
            Z += (VB - Ht) * c
            J[1][0] += -t * c
            J[1][1] += c
        return X, Z, J, TA * ca, TA * sa, _scale(gTA, ca), _scale(gTA, sa)

    # -- anchor above the seabed: suspended, or U-shape with contact inside the line ------------
    def _crossings(self, H, Vt):
        """Upward crossings of V = H tan(alpha) (local minima of the height above the slope):
        list of ``(kind, index, clearance)`` for the fully suspended shape."""
        Ht = H * self.t
        w, L, P, EA, t = self.w, self.L, self.P, self.EA, self.t
        out = []
        x = z = 0.0
        for i in range(self.n):
            Vb = Vt[i] - w[i] * L[i]
            gb, gt = Vb - Ht, Vt[i] - Ht
            if gb < 0.0 < gt:
                lc = -gb / w[i]
                dx, dz = _sp(H, Ht, lc, w[i], EA[i])[:2]
                out.append(("in", i, self.ha + (z + dz) - t * (x + dx)))
            dx, dz = _sp(H, Vt[i], L[i], w[i], EA[i])[:2]
            x += dx
            z += dz
            if i < self.n - 1 and gt <= 0.0 < gt + P[i]:
                out.append(("conn", i, self.ha + z - t * x))
        return out

    def _fwd_hanging_anchor(self, H, VB, Vt, VA, pieces, flags, _plain=False):
        if self.lift and not _plain:             # buoyant elements: arches on the U's contact
            return fwd_u_lift(self, H, VB, Vt, VA, pieces, flags)
        n, L = self.n, self.L
        cross = self._crossings(H, Vt)
        low = min(cross, key=lambda c: c[2]) if cross else None
        self.d_ha = (0.0, 0.0, 0.0, 0.0)
        if low is None or low[2] >= 0.0:
            items = [(j, L[j], [0.0, 0.0], Vt[j], [0.0, 1.0]) for j in range(n)]
            x, gx, z, gz = self._susp(H, [1.0, 0.0], items, pieces)
            if pieces is not None:
                pieces.insert(0, ("anchor", H, VA))
            return x, z, [[gx[0], gx[1]], [gz[0], gz[1]]], H, VA, [1.0, 0.0], [0.0, 1.0]
        kind, k = low[0], low[1]
        umax = self._weight_below(H, Vt, kind, k)
        # bracketed Newton on u (weight of the anchor-side hanging piece): rho(u) = h_a
        lo, hi = 0.0, umax
        warm = self.u_warm             # start where the last evaluation (a nearby H, V_B) ended
        u = warm[2] * umax if warm is not None and warm[0] == kind and warm[1] == k else 0.5 * umax
        if not 0.0 < u < umax:
            u = 0.5 * umax
        for _ in range(100):
            r = self._u_shape(H, VB, Vt, kind, k, u, None, flags)
            f = r[7] - self.ha
            if abs(f) <= 1e-13 * (self.Lt + self.ha):
                break
            if f > 0.0:
                hi = u
            else:
                lo = u
            du = r[8][2]
            un = u - f / du if du > 0.0 else -1.0
            if not (lo < un < hi):
                un = 0.5 * (lo + hi)
            if hi - lo <= 1e-15 * umax:
                break
            u = un
        else:
            r = None
        self.u_warm = (kind, k, u / umax)
        if pieces is not None or r is None:
            r = self._u_shape(H, VB, Vt, kind, k, u, pieces, flags)
        X, gX, Z, gZ, HA, gHA, VAh, rho, grho, gVA = r
        # implicit differentiation: du/d(H, V) = -rho_(H,V) / rho_u
        dudH, dudV = -grho[0] / grho[2], -grho[1] / grho[2]
        J = [[gX[0] + gX[2] * dudH, gX[1] + gX[2] * dudV], [gZ[0] + gZ[2] * dudH, gZ[1] + gZ[2] * dudV]]
        gHA2 = [gHA[0] + gHA[2] * dudH, gHA[1] + gHA[2] * dudV]
        gVA2 = [gVA[0] + gVA[2] * dudH, gVA[1] + gVA[2] * dudV]
        # d/d(anchor height) at fixed (H, V_B): du/dh_a = 1 / rho_u
        du = 1.0 / grho[2]
        self.d_ha = (gX[2] * du, gZ[2] * du, gHA[2] * du, gVA[2] * du)
        return X, Z, J, HA, VAh, gHA2, gVA2

    def _weight_below(self, H, Vt, kind, k):
        w, L, P = self.w, self.L, self.P
        u = sum(w[j] * L[j] for j in range(k)) + sum(P[j] for j in range(k))
        # the anchor-side weight of the fully suspended shape: at a clump touchdown up to the
        # part of the clump the anchor side carries when it just touches (point contact)
        u += (H * self.t - (Vt[k] - w[k] * L[k]))
        return u

    def _u_shape(self, H, VB, Vt, kind, k, u, pieces, flags):
        """U-shape with anchor-side hanging weight ``u``: X, gX, Z, gZ, HA, gHA, VA, rho, grho, gVA
        (gradients over (H, V_B, u)); rho is the anchor's height above the seabed."""
        w, L, P, t, ca, sa = self.w, self.L, self.P, self.t, self.ca, self.sa
        Ht = H * t
        g0 = [0.0, 0.0, 0.0]
        g1 = [0.0, 1.0, 0.0]
        # fairlead-side suspended part
        susp = []
        if kind == "in":
            Ls = (Vt[k] - Ht) / w[k]
            gLs = [-t / w[k], 1.0 / w[k], 0.0]
            susp.append((k, Ls, gLs, Vt[k], g1))
            T, gT = H / ca, [1.0 / ca, 0.0, 0.0]
        else:
            Ls, gLs = 0.0, g0
            Vab = Vt[k] + P[k]
            T = H * ca + (Vab - P[k]) * sa
            gT = [ca, sa, 0.0]
        for j in range(k + 1, self.n):
            susp.append((j, L[j], g0, Vt[j], g1))
        # locate the lift-off from the anchor: weight u of [0, s_lo]
        rem = u
        m = 0
        part = 0.0              # partial clump weight carried at a lift-off on a connection
        lo_kind = "in"
        while True:
            wl = w[m] * L[m]
            if w[m] <= 0.0:
                raise NotCovered(f"segment {m + 1} (w <= 0) between the anchor and the seabed contact")
            if rem <= wl or (m == k and kind == "in"):
                l_a = min(rem / w[m], L[m])
                break
            rem -= wl
            if rem <= P[m] or m == k:       # m == k: only the touchdown clump rests (point contact)
                lo_kind, part, l_a = "conn", min(rem, P[m]), L[m]
                break
            rem -= P[m]
            m += 1
        # seabed run from the touchdown down to the lift-off (lowest lying segment m_lo)
        m_lo = m if lo_kind == "in" else m + 1
        bed = []
        for j in range(k, m_lo - 1, -1):
            if j == k:
                ln, gl = (L[k] - Ls, [-gLs[0], -gLs[1], 0.0]) if kind == "in" else (L[k], g0)
            else:
                ln, gl = L[j], g0
            if j == m and lo_kind == "in":           # lift-off l_a above this segment's bottom
                ln -= l_a
                gl = [gl[0], gl[1], gl[2] - 1.0 / w[m]]
            bed.append((j, ln, gl, P[j - 1] if j > m_lo else 0.0))
        flg = set()
        D, gD, Tlo, gTlo = self._bed(T, gT, bed, flg, [] if pieces is not None else None)
        flags |= flg
        if lo_kind == "conn":       # along the seabed at the clump: its resting part's weight
            # (at the touchdown clump alone, T is already the tension below it, net of all of P)
            Tlo = Tlo + part * sa if (kind == "conn" and m == k) else Tlo - (P[m] - part) * sa
            gTlo = [gTlo[0], gTlo[1], gTlo[2] + sa]
        if Tlo <= 0.0:
            raise NotCovered("the tension on the seabed falls to zero inside a U-shaped line on a "
                             "frictionless slope (the line would slide)")
        HA = Tlo * ca
        gHA = _scale(gTlo, ca)
        # anchor-side hanging piece, listed from the anchor
        V = HA * t - (part if lo_kind == "conn" else 0.0)
        gV = [gHA[0] * t, gHA[1] * t, gHA[2] * t - (1.0 if lo_kind == "conn" else 0.0)]
        items = []
        if lo_kind == "in":
            items.append((m, l_a, [0.0, 0.0, 1.0 / w[m]], V, gV))
            V -= w[m] * l_a
            gV = [gV[0], gV[1], gV[2] - 1.0]
        else:
            items.append((m, L[m], g0, V, gV))
            V -= w[m] * L[m]
        for j in range(m - 1, -1, -1):
            V -= P[j]
            items.append((j, L[j], g0, V, gV))
            V -= w[j] * L[j]
        items.reverse()
        xa, gxa, za, gza = self._susp(HA, gHA, items, None)
        VAh = V
        gVA = gV
        rho = t * xa - za
        grho = [t * a - b for a, b in zip(gxa, gza)]
        # fairlead-side piece from the touchdown
        xb, gxb, zb, gzb = self._susp(H, [1.0, 0.0, 0.0], susp, None)
        X = xa + D * ca + xb
        Z = za + D * sa + zb
        gX = [a + ca * b + c for a, b, c in zip(gxa, gD, gxb)]
        gZ = [a + sa * b + c for a, b, c in zip(gza, gD, gzb)]
        if pieces is not None:
            pieces.append(("anchor", HA, VAh))
            self._susp(HA, gHA, items, pieces)
            bp = []
            self._bed(T, gT, bed, set(), bp)
            if lo_kind == "conn":
                pieces.append(("clump", m, P[m] - part))
            pieces.extend(reversed(bp))
            self._susp(H, [1.0, 0.0, 0.0], susp, pieces)
        return X, gX, Z, gZ, HA, gHA, VAh, rho, grho, gVA


# --------------------------------------------------------------------------------------------
# closed-form branches with H = 0 and on the seabed
# --------------------------------------------------------------------------------------------
def _hang(line: Line, h):
    """Vertical hang from the fairlead down to the seabed ``h`` below it (H = 0).

    Returns ``(arc of the foot from the anchor, V at the fairlead, dV/dh, pieces A->B, foot
    support)`` or ``None`` when the line cannot hang so (too short, or w <= 0 / a buoy in the hang).
    """
    n, L, w, EA, P = line.n, line.L, line.w, line.EA, line.P
    A = C = 0.0                       # height with zero tension at the current bottom; d h / d V0
    W = 0.0                           # weight hanging above the current bottom
    for j in range(n - 1, -1, -1):
        Pj = P[j] if j < n - 1 else 0.0
        a2 = w[j] / (2.0 * EA[j])
        a1 = 1.0 + w[j] * C
        a0 = A + Pj * C
        full = a2 * L[j] * L[j] + a1 * L[j] + a0
        if full >= h:
            if w[j] <= 0.0:
                return None
            c0 = a0 - h
            disc = a1 * a1 - 4.0 * a2 * c0
            l = (-2.0 * c0) / (a1 + math.sqrt(max(disc, 0.0)))      # stable positive root
            l = min(max(l, 0.0), L[j])
            V = W + Pj + w[j] * l
            kv = w[j] / (2.0 * a2 * l + a1)
            pieces = [("vert", j, l, 0.0)]
            Vb = w[j] * l + Pj
            for i in range(j + 1, n):
                pieces.append(("vert", i, L[i], Vb))
                Vb += w[i] * L[i] + (P[i] if i < n - 1 else 0.0)
            return _valid_hang(pieces, w, (sum(L[:j]) + L[j] - l, V, kv, pieces, 0.0))
        A = full
        W += Pj + w[j] * L[j]
        C += L[j] / EA[j]
        if j > 0 and P[j - 1] > 0.0 and A + P[j - 1] * C >= h:
            p = (h - A) / C
            pieces = []
            Vb = p
            for i in range(j, n):
                pieces.append(("vert", i, L[i], Vb))
                Vb += w[i] * L[i] + (P[i] if i < n - 1 else 0.0)
            return _valid_hang(pieces, w, (sum(L[:j]), W + p, 1.0 / C, pieces, P[j - 1] - p))
    return None


def _valid_hang(pieces, w, out):
    """``out`` if the tension stays >= 0 all along the hang (buoys, buoyant pieces), else None."""
    for _, i, l, Vb in pieces:
        if Vb < 0.0 or Vb + w[i] * l < 0.0:
            return None
    return out


def _slack(line: Line, X, hB):
    """Slack branch (H = 0): vertical hang(s) and the rest lying slack; ``None`` if it does not exist."""
    if line.sa != 0.0 and not line.held and line.ha == 0.0 and X > 0.0:
        if line.sa > 0.0:
            return None          # slides toward the anchor and piles there: H > 0 (Newton)
        return _slack_slide(line, X, hB)
    hb = _hang(line, hB)
    if hb is None:
        return None
    sB, VB, kvB, pB, _ = hb
    pA: list[Piece] = []
    sA, VA, kvA = 0.0, 0.0, 0.0
    if line.ha > 0.0:
        rev = line.reversed()
        ha_ = _hang(rev, line.ha)
        if ha_ is None:
            return None
        sAr, VAr, kvA, pAr, _ = ha_
        sA = line.Lt - sAr
        VA = -VAr
        # mirror the reversed pieces: ("vert", i, l, Vb) -> segment n-1-i, V at its anchor side
        for _, i, l, Vb in reversed(pAr):
            j = line.n - 1 - i
            wj = line.w[j]
            pA.append(("vert", j, l, -(Vb + wj * l)))
    lying = sB - sA
    Dfeet = X / line.ca
    between: list = []              # the lying part with its tents (buoyant elements)
    V_tent = 0.0                    # > 0: a tent standing on the anchor lifts it
    if line.lift:
        mid = slack_lying(line, sA, sB, Dfeet) if lying >= 0.0 else None
        if mid is None:
            return None
        lying, between, V_tent = mid
        if V_tent > 0.0:
            VA = V_tent
    elif lying < 0.0 or lying < Dfeet * (1.0 - 1e-14):
        return None
    # the lying part: segments between the feet must press on the seabed and stay put
    pieces: list[Piece] = [("anchor", 0.0, VA), *pA]
    s = 0.0
    for j in range(0 if line.lift else line.n):
        a, b = max(s, sA), min(s + line.L[j], sB)
        if b > a:
            if line.w[j] < 0.0:
                raise NotCovered(f"buoyant segment {j + 1} would rest on the seabed of a slack line")
            pieces.append(("heap", j, b - a, lying, Dfeet))
        s += line.L[j]
        if j < line.n - 1 and sA < s < sB and line.P[j] < 0.0:
            raise NotCovered(f"the buoy at connection {j + 1} would lift a slack line off the seabed")
    if lying > 0.0 and Dfeet > 0.0 and not (line.sa == 0.0 or line.held):
        raise NotCovered(f"a slack line on a seabed sloping {line.slope_deg:g} deg would slide "
                         f"(friction {line.cbe:g} < tan(slope); the anchor friction applies only at "
                         "anchor_height = 0)")
    pieces += between
    pieces += pB
    t = line.t
    K = [[0.0, 0.0], [-t * kvB, kvB]]
    dA = [[0.0, 0.0], [0.0, 0.0]]
    tent = any(p[0] == "vert" for p in between)
    name = "slack" if not tent else ("slack, tent from the anchor" if V_tent > 0.0 else "slack, lifted tent")
    out = Solution(0.0, VB, 0.0, VA, K, lying, name, pieces, 0, dA)
    out.dB_ha, out.dA_ha = (0.0, kvB), (0.0, -kvA)
    return out


def _slack_slide(line: Line, X, hB):
    """Seabed falling toward the fairlead, friction below tan(slope), anchor on the seabed, line
    slack: the lying part slides down to the foot of the fairlead's vertical hang and piles there;
    between the pile and the anchor it is taut, its tension rising toward the anchor by
    w (|sin a| - cb cos a) per metre. ``None`` if the line is too short for that."""
    hb = _hang(line, hB)
    if hb is None:
        return None
    sB, VB, kvB, pB, _ = hb
    if line.lift:
        return slide_lift(line, X, sB, VB, kvB, pB)
    ca, sa = line.ca, line.sa
    taut = _slide_taut(line, X / ca, sB)
    if taut is None:                    # too short: taut all along
        return None
    x, T, dT, pieces = taut
    S = _prefix(line)
    for j in range(line.n):             # piled at the foot: the arc [x, sB]
        a, c = max(x, S[j]), min(S[j + 1], sB)
        if c > a:
            pieces.append(("pile", j, c - a))
    pieces += pB
    t = line.t
    dA = [[dT, 0.0], [dT * t, 0.0]]
    return Solution(0.0, VB, T * ca, T * sa, [[0.0, 0.0], [-t * kvB, kvB]], sB, "slack, piled at the fairlead",
                    pieces, 0, dA)


def _slide_taut(line: Line, D, top):
    """Taut part of a line sliding toward the fairlead (friction below tan(slope)): the arc
    ``[0, x]`` from the anchor, zero tension at ``x`` and rising toward the anchor by
    ``w (|sin a| - cb cos a)`` per metre, whose along-slope extent is ``D``, with ``x <= top``
    (no buoyant element in it). Returns ``(x, T_anchor, dT_anchor/dD, pieces from the anchor)``
    or ``None`` if ``[0, top]`` taut does not reach ``D``."""
    ca, sa, cbe = line.ca, line.sa, line.cbe
    qp = -sa - cbe * ca                 # tension rise toward the anchor per unit weight
    # with x = S_k + u inside segment k its tension is q_k u + b below
    # segment k's part and its along-slope extent e0 + e1 u + e2 u^2
    s = 0.0
    for k in range(line.n):
        lk = min(line.L[k], top - s)
        if lk <= 0.0:
            return None
        qk = line.w[k] * qp
        e0, e1, e2, b = 0.0, 1.0, 0.5 * qk / line.EA[k], 0.0
        bed = []
        for j in range(k - 1, -1, -1):
            b += line.P[j] * qp
            bed.append((j, b))
            e0 += line.L[j] + (b * line.L[j] + 0.5 * line.w[j] * qp * line.L[j] ** 2) / line.EA[j]
            e1 += qk * line.L[j] / line.EA[j]
            b += line.w[j] * qp * line.L[j]
        c0 = e0 - D
        if e0 + lk * (e1 + e2 * lk) >= D:
            u = -2.0 * c0 / (e1 + math.sqrt(max(e1 * e1 - 4.0 * e2 * c0, 0.0))) if c0 < 0.0 else 0.0
            break
        s += line.L[k]
    else:
        return None
    T = qk * u + b
    dT = qk / (e1 + 2.0 * e2 * u)
    pieces: list[Piece] = [("anchor", T * ca, T * sa)]
    for j, bj in reversed(bed):
        pieces.append(("bed", j, line.L[j], qk * u + bj, -line.w[j] * qp))
    pieces.append(("bed", k, u, 0.0, -qk))
    return s + u, T, dT, pieces


def _vertical_extent(line: Line, VA):
    """Height of the fairlead for a vertical line (H = 0) with anchor tension V_A: Z, dZ/dV_A, S
    (integral of ds/|V|, ``inf`` if V vanishes), min height along the line."""
    L, w, EA, P = line.L, line.w, line.EA, line.P
    V = VA
    Z = dZ = S = 0.0
    zmin = 0.0
    for i in range(line.n):
        if i:
            if V * (V + P[i - 1]) < 0.0:
                S = math.inf
            V += P[i - 1]
        Vb, Vt = V, V + w[i] * L[i]
        z0 = Z
        Z += 0.5 * (Vb + Vt) * L[i] / EA[i]
        dZ += L[i] / EA[i]
        if Vb > 0.0 and Vt > 0.0 or Vb < 0.0 and Vt < 0.0:
            Z += math.copysign(L[i], Vb)
            if S != math.inf:
                S += abs(math.log(Vt / Vb) / w[i]) if w[i] != 0.0 else L[i] / abs(Vb)
        elif Vb == 0.0 and Vt == 0.0:
            S = math.inf
        else:
            s0 = -Vb / w[i]
            Z += math.copysign(L[i] - s0, Vt) + math.copysign(s0, Vb) if Vb != 0.0 else math.copysign(L[i], Vt)
            dZ += 2.0 / abs(w[i]) if Vb != 0.0 and Vt != 0.0 else 0.0
            S = math.inf
            if Vb < 0.0:                      # lowest point of the fold
                zmin = min(zmin, z0 - s0 + (Vb * s0 + 0.5 * w[i] * s0 * s0) / EA[i])
        zmin = min(zmin, Z)
        V = Vt
    return Z, dZ, S, zmin


def _vertical(line: Line, Z):
    """Vertical line without seabed contact (X = 0, H = 0): closed form per piece, 1-D solve."""
    W = abs(line.W) + sum(abs(p) for p in line.P) + 1.0
    c = sum(L / EA for L, EA in zip(line.L, line.EA))
    # taut everywhere (the usual case): Z is linear in V_A, closed form
    below = 0.0
    z0 = 0.0
    for i in range(line.n):
        if i:
            below += line.P[i - 1]
        z0 += line.L[i] + (below + 0.5 * line.w[i] * line.L[i]) * line.L[i] / line.EA[i]
        below += line.w[i] * line.L[i]
    VA = (Z - z0) / c
    z, dz, S, zmin = _vertical_extent(line, VA)
    lo, hi = -W - 1.0, W + 1.0
    if abs(z - Z) <= 1e-12 * (line.Lt + abs(Z)) and S != math.inf:
        lo = hi = VA
    while lo != hi and _vertical_extent(line, lo)[0] > Z:
        lo = 2.0 * lo - W
    while lo != hi and _vertical_extent(line, hi)[0] < Z:
        hi = 2.0 * hi + W + (Z - line.Lt) / c
    if lo != hi:
        VA = 0.5 * (lo + hi)
    for _ in range(200 if lo != hi else 0):
        z, dz, S, zmin = _vertical_extent(line, VA)
        f = z - Z
        if f > 0.0:
            hi = VA
        else:
            lo = VA
        if abs(f) <= 1e-13 * (line.Lt + abs(Z)) or hi - lo <= 1e-15 * max(abs(lo), abs(hi)):
            break
        VN = VA - f / dz
        VA = VN if lo < VN < hi else 0.5 * (lo + hi)
    z, dz, S, zmin = _vertical_extent(line, VA)
    if line.ha == 0.0 and VA < -1e-9 * W:
        raise NotCovered("a vertical line would pass below its anchor on the seabed")
    if zmin < -line.ha - 1e-9 * line.Lt:
        raise NotCovered("a vertical line folded below the seabed")
    kx = 1.0 / (S + c) if S != math.inf else 0.0
    K = [[kx, 0.0], [0.0, 1.0 / dz]]
    VB = VA + line.W
    pieces: list[Piece] = [("anchor", 0.0, VA)]
    V = VA
    for i in range(line.n):
        if i:
            V += line.P[i - 1]
        pieces.append(("vert", i, line.L[i], V))
        V += line.w[i] * line.L[i]
    return Solution(0.0, VB, 0.0, VA, K, 0.0, "vertical", pieces, 0, [[kx, 0.0], [0.0, 1.0 / dz]])


def _on_seabed(line: Line, X):
    """Whole line on the seabed (anchor and fairlead on it): stretched or slack."""
    n = line.n
    if any(v < 0.0 for v in line.w) or any(p < 0.0 for p in line.P):
        raise NotCovered("a buoyant segment or buoy cannot rest on the seabed with both ends on it")
    D = X / line.ca
    items = [(j, line.L[j], [0.0], line.P[j - 1] if j else 0.0) for j in range(n - 1, -1, -1)]
    ca, sa, t = line.ca, line.sa, line.t
    if line.sa < 0.0 and not line.held:
        # slides toward the fairlead: taut from the anchor down to where its tension (rising
        # toward the anchor by w (|sin a| - cb cos a) per metre) is zero, the rest piled at the
        # fairlead: the slack slide with a hang of zero height (the limit of a lifted fairlead).
        # None: the line is too short for that, taut all along (solved below).
        sol = _slack_slide(line, X, 0.0)
        if sol is not None:
            return sol
    if D <= line.Lt and not (line.sa == 0.0 or line.held):
        pass                            # rising toward the fairlead: slides to the anchor (below)
    elif D <= line.Lt:
        kv = line.w[-1]
        pieces: list[Piece] = [("anchor", 0.0, 0.0)] + [("heap", j, line.L[j], line.Lt, D) for j in range(n)]
        return Solution(0.0, 0.0, 0.0, 0.0, [[0.0, 0.0], [-t * kv, kv]], line.Lt, "seabed-slack",
                        pieces, 0, [[0.0, 0.0], [0.0, 0.0]])
    c = sum(L / EA for L, EA in zip(line.L, line.EA))

    def ext(T):
        flags = set()
        d, gd, TA, gTA = line._bed(T, [1.0], items, flags)
        return d, gd[0], TA, gTA[0], flags

    lo, hi = 0.0, max(D - line.Lt, 0.0) / c + sum(abs(wj) * Lj for wj, Lj in zip(line.w, line.L)) + 1.0
    while ext(hi)[0] < D:
        hi *= 2.0
    T = min(max(max(D - line.Lt, 0.0) / c + 0.5 * sum(abs(wj) * Lj for wj, Lj in zip(line.w, line.L))
                * (abs(line.sa) + line.cbe * line.ca), lo), hi)
    T = _safe_newton(lambda T: (lambda r: (r[0] - D, r[1]))(ext(T)), T, lo, hi, 1e-13 * line.Lt)
    d, dd, TA, dTA, flags = ext(T)
    if "slides" in flags:
        raise NotCovered(f"the zero-tension part of a line on a seabed sloping {line.slope_deg:g} deg "
                         f"would slide (friction {line.cbe:g} < tan(slope))")
    k = 1.0 / dd
    K = [[k * ca * ca, k * ca * sa], [k * sa * ca, k * sa * sa]]
    kA = dTA * k
    bp: list[Piece] = []
    line._bed(T, [1.0], items, set(), bp)
    pieces = [("anchor", TA * ca, TA * sa), *reversed(bp)]
    return Solution(T * ca, T * sa, TA * ca, TA * sa, K, line.Lt, "seabed", pieces, 0,
                    [[kA * ca * ca, kA * ca * sa], [kA * sa * ca, kA * sa * sa]])


# --------------------------------------------------------------------------------------------
# Newton for H > 0
# --------------------------------------------------------------------------------------------
def _guess(line: Line, X, Z):
    """Equivalent uniform line: taut elastic guess or Jonkman's catenary guess."""
    Lt = line.Lt
    W = line.W
    weq = W / Lt
    EAeq = Lt / sum(L / EA for L, EA in zip(line.L, line.EA))
    C = math.hypot(X, Z)
    Xs = max(X, 1e-12 * Lt)
    if C >= Lt:
        lam = 0.2
    else:
        lam = min(math.sqrt(max(3.0 * ((Lt * Lt - Z * Z) / (Xs * Xs) - 1.0), 1e-6)), 1e3)
    H_cat = abs(weq * Xs / (2.0 * lam))
    V_cat = 0.5 * weq * (Z / math.tanh(lam) + Lt)
    T_el = EAeq * max(C / Lt - 1.0, 0.0)
    H_el = T_el * Xs / max(C, 1e-300)
    V_el = T_el * Z / max(C, 1e-300) + 0.5 * W
    if C >= Lt:
        H0, V0 = max(H_el, H_cat), V_el
    else:
        H0, V0 = H_cat, V_cat
    return max(H0, 1e-8 * (abs(W) + 1.0)), V0


def _u_guess(line: Line, X, Z):
    """U-shape guess for a raised anchor: the equivalent uniform line, inextensible, on a flat
    seabed, each end hanging as a catenary that leaves the seabed tangentially (a piece rising
    h has length ``l = sqrt(h^2 + 2 h c)`` and span ``c asinh(l / c)``, ``c = H / w``), the rest
    lying straight: the ``c`` that closes the span (monotone; regula falsi in log c). ``(H, V_B)``,
    or ``None`` when no such shape exists (slack, taut, or the ends' pieces use the whole line)."""
    Lt = line.Lt
    w = line.W / Lt
    ha, hB = line.ha, Z + line.ha - X * line.t
    if w <= 0.0 or X >= Lt or Lt - ha - hB - X >= 0.0:
        return None

    def f(e):
        c = math.exp(e)
        la, lb = math.sqrt(ha * ha + 2.0 * ha * c), math.sqrt(hB * hB + 2.0 * hB * c)
        return c * (math.asinh(la / c) + math.asinh(lb / c)) + Lt - la - lb - X, la, lb

    a, b = math.log(1e-9 * Lt), math.log(1e3 * Lt)
    fa, fb = f(a)[0], f(b)[0]
    if not fa < 0.0 < fb:
        return None
    side = 0
    for _ in range(60):
        e = b - fb * (b - a) / (fb - fa)
        fe, la, lb = f(e)
        if abs(fe) <= 1e-10 * Lt or b - a <= 1e-12:
            break
        if fe > 0.0:
            b, fb = e, fe
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            a, fa = e, fe
            if side == 1:
                fb *= 0.5
            side = 1
    if la + lb >= Lt:
        return None
    return w * math.exp(e), w * lb


def _eval(line, H, V, X, Z):
    try:
        x, z, J = line.fwd(H, V)[:3]
    except NotCovered as err:
        line.seen.add(str(err))
        return math.inf, math.inf, None
    except (ValueError, OverflowError, ZeroDivisionError):
        return math.inf, math.inf, None
    return x - X, z - Z, J


def _newton(line: Line, X, Z, H0, V0, tol=1e-12, maxiter=60):
    """Damped Newton on (log H, V_B) with backtracking; returns (H, V, converged, iterations)."""
    Lt = line.Lt
    scale_V = sum(abs(w * L) for w, L in zip(line.w, line.L)) + sum(abs(p) for p in line.P) \
        + 1e-6 * Lt / sum(L / EA for L, EA in zip(line.L, line.EA))
    eta, V = math.log(H0), float(V0)
    rx, rz, J = _eval(line, H0, V, X, Z)
    if J is None:
        return H0, V, False, 0
    nrm = math.hypot(rx, rz)
    for k in range(1, maxiter + 1):
        if nrm <= tol * Lt:
            return math.exp(eta), V, True, k - 1
        H = math.exp(eta)
        a, b, c, d = J[0][0] * H, J[0][1], J[1][0] * H, J[1][1]
        det = a * d - b * c
        if det == 0.0 or not math.isfinite(det):
            break
        de = -(d * rx - b * rz) / det
        dv = -(-c * rx + a * rz) / det
        lim = max(-de / 0.9, de / 9.0, abs(dv) / (scale_V + abs(V) + H))
        if lim > 1.0:
            de, dv = de / lim, dv / lim
        step = 1.0
        for _ in range(40):
            en = eta + math.log1p(step * de)
            vn = V + step * dv
            rxn, rzn, Jn = _eval(line, math.exp(en), vn, X, Z)
            nn = math.hypot(rxn, rzn)
            if Jn is not None and nn < nrm * (1.0 - 1e-4 * step) + tol * Lt:
                eta, V, rx, rz, J, nrm = en, vn, rxn, rzn, Jn, nn
                break
            step *= 0.5
        else:
            break
    H = math.exp(eta)
    return H, V, nrm <= 1e3 * tol * Lt, maxiter


def _susp_solution(line: Line, X, Z, guess=None):
    starts = []
    if guess is not None and guess[0] > 0.0:
        starts.append(guess)
    H0, V0 = _guess(line, X, Z)
    starts += [(H0, V0), (10.0 * H0, V0), (0.1 * H0, V0)]
    if line.ha > 0.0:
        u = _u_guess(line, X, Z)
        if u is not None:
            starts.insert(len(starts) - 3, u)
    if X < 1e-2 * line.Lt:
        try:
            v = _vertical(line, Z)
            kx = v.K[0][0]
            if kx > 0.0:
                starts.insert(0, (kx * X, v.V))
        except NotCovered:
            pass
    if X > 0.0:     # last resort: V along the chord (a heavy chain below a strong buoy misleads V0)
        starts.append((H0, H0 * Z / X + 0.5 * line.W))
    it_total = 0
    line.stalls = []
    fold = line.lift and line.ha == 0.0 and line.cbe > 0.0 and line.held
    for H0, V0 in starts:
        H, V, ok, it = _newton(line, X, Z, H0, V0, maxiter=20 if fold else 60)
        it_total += it
        if ok:
            break
        line.stalls.append((H, V))
        if fold:                        # stalled where fwd jumps: an arch with a tent's forces?
            sol = _fold_solution(line, X, Z, [(H, V)])
            if sol is not None:
                sol.iterations = it_total
                return sol, it_total
    else:
        ok = False
        for H0, V0 in starts if fold else ():      # then the full iterations, as for any line
            H, V, ok, it = _newton(line, X, Z, H0, V0)
            it_total += it
            if ok:
                break
        if not ok:
            return None, it_total
    pieces: list[Piece] = []
    flags: set[str] = set()
    x, z, J, HA, VA, gHA, gVA = line.fwd(H, V, pieces, flags)
    det = J[0][0] * J[1][1] - J[0][1] * J[1][0]
    K = [[J[1][1] / det, -J[0][1] / det], [-J[1][0] / det, J[0][0] / det]]
    dA = [[gHA[0] * K[0][0] + gHA[1] * K[1][0], gHA[0] * K[0][1] + gHA[1] * K[1][1]],
          [gVA[0] * K[0][0] + gVA[1] * K[1][0], gVA[0] * K[0][1] + gVA[1] * K[1][1]]]
    grounded = sum(p[2] for p in pieces if p[0] in ("bed", "pile"))
    dB_ha = dA_ha = (0.0, 0.0)
    if line.ha > 0.0:
        dX, dZ, dHA, dVA = line.d_ha
        dB_ha = (-(K[0][0] * dX + K[0][1] * dZ), -(K[1][0] * dX + K[1][1] * dZ))
        dA_ha = (dHA + gHA[0] * dB_ha[0] + gHA[1] * dB_ha[1], dVA + gVA[0] * dB_ha[0] + gVA[1] * dB_ha[1])
    if flags:
        raise NotCovered(_flag_text(line, sorted(flags)))
    if line.ha > 0.0 and (line.tents or any(p[0] == "pile" for p in pieces)):
        # a tent or a pile needs the seabed tension to run out: with a raised anchor (no friction)
        # the zero-tension part would slide; the seabed run below it would end at the anchor
        # (in mid-water, the anchor height ignored), an answer to another problem
        raise NotCovered("the tension on the seabed falls to zero inside a U-shaped line on a "
                         "frictionless slope (the line would slide)")
    rests = any(p[0] == "clump" and p[2] > 0.0 for p in pieces)      # a clump alone on the seabed
    kind = "suspended" if grounded == 0.0 and not rests else ("U-shape" if line.ha > 0.0 else "touchdown")
    if line.arches or line.tents:
        kind = branch_name(line, "U-shape" if line.ha > 0.0 else "touchdown")
    if kind == "touchdown" and any(p[0] == "pile" for p in pieces):
        kind = "touchdown, piled at the anchor"
    elif kind == "touchdown" and HA == 0.0 and VA == 0.0:
        kind = "touchdown, anchor slack"
    out = Solution(H, V, HA, VA, K, grounded, kind, pieces, it_total, dA)
    out.dA_ha, out.dB_ha = dA_ha, dB_ha
    return out, it_total


def _tent_arch_jump(line: Line, X, Z):
    """Where Newton stopped (``line.stalls``), does the forward map jump between a friction-held
    tent over a buoy and an arch leaving the seabed at a clump weight? Returns the message, or
    ``None``. (The arches between have the fairlead forces of tents, which ``fwd`` stands
    instead; :func:`_fold_solution` solves them, so this message is left for a failure of that.)"""
    if not (line.lift and line.held and line.cbe > 0.0 and line.ha == 0.0):
        return None
    for H, V in getattr(line, "stalls", []):
        tent: tuple[float, float, int] | None = None
        arch: tuple[float, float, int, float] | None = None
        for f in (1.0 - 1e-7, 1.0 + 1e-7):
            pieces: list[Piece] = []
            try:
                x, z = line.fwd(H * f, V * f, pieces, set())[:2]
            except (NotCovered, ValueError, OverflowError, ZeroDivisionError):
                continue
            clump = [p for p in pieces if p[0] == "clump"]
            if any(p[0] == "vert" for p in pieces):
                tent = (x, z, int(next(p[1] for p in pieces if p[0] == "vert")))
            elif clump and line.arches:
                up = next(p for p in pieces[pieces.index(clump[0]):] if p[0] == "susp")
                arch = (x, z, int(clump[0][1]), float(up[3]))  # type: ignore[misc]
        if tent is not None and arch is not None:
            xt, zt, jt = tent
            xa, za, jc, Ha = arch
            if math.hypot(xa - xt, za - zt) > 1e-6 * line.Lt:
                return (f"not covered: the span lies between a friction-held vertical tent over the "
                        f"buoy at connection {jt + 1} and an arch leaving the seabed at the clump weight "
                        f"at connection {jc + 1}; with fully mobilised seabed friction the model's arch "
                        f"resting at the clump starts at a horizontal tension of {Ha:.4g} N, not 0, so "
                        f"its tents and arches jump there (about span_x {xt:.6g} m to {xa:.6g} m at "
                        f"this fairlead height) and Newton stopped at the jump; the solve with the "
                        f"arch's end as a third unknown (arches with a tent's fairlead forces, "
                        f"docs/catenary.md) found no equilibrium either")
    return None


def _no_equilibrium(line: Line, it, X=None, Z=None):
    jump = _tent_arch_jump(line, X, Z) if X is not None else None
    if jump is not None:
        return jump
    slide = getattr(line, "slide_refusal", None)
    if slide is not None:
        return f"not covered: {slide} (and no equilibrium with H > 0: {it} Newton iterations)"
    why = [f"no equilibrium found among the configurations the solver covers ({it} Newton iterations)"]
    if line.sa != 0.0 and not line.held:
        why.append(f"on this {line.slope_deg:g} deg seabed with friction {line.cbe:g} < tan(slope) a slack "
                   "part of the line would slide, which is not covered")
    back = getattr(line, "mirrored", False)      # solved from the fairlead of a higher anchor
    clump = _clump_before_buoyant(line) if line.lift and (line.ha > 0.0 or back) else None
    if clump is not None:
        why.append(f"not covered: with a raised anchor and the clump weight at connection {clump[0]} "
                   f"between the anchor and {clump[1]}, the line may rest on the seabed at the "
                   f"clump, the anchor's hang coming down to it, with an arch over the buoyant element "
                   f"beyond it (an energy minimisation of the chain shows this shape for such lines, "
                   f"docs/catenary.md); the solver covers it (U-shape, clump contact) but did not "
                   f"converge to it here")
    elif line.lift and line.ha > 0.0:
        why.append("with a raised anchor (U-shape) the solver covers arches lifted by a buoy or buoyant "
                   "segment off the seabed contact, not a buoyant element in the anchor's hanging part "
                   "or this configuration")
    elif line.lift:
        why.append("with a buoy or buoyant segment the solver covers arches between contact stretches and "
                   "vertical tents of slack lines, not this configuration")
    why += sorted(line.seen)
    return "; ".join(why)


def _flag_text(line, flags):
    out = []
    for f in flags:
        if f == "slides":
            out.append(f"the zero-tension part of the line on a seabed sloping {line.slope_deg:g} deg "
                       f"would slide (friction {line.cbe:g} < tan(slope); friction applies only at "
                       "anchor_height = 0)")
        else:
            out.append(f)
    return "; ".join(out)


def _flip(line: Line, X, Z, max_strain):
    """Fairlead on the seabed, anchor above it: solve the reversed line, map back."""
    rev = line.reversed()
    s = solve(rev, X, -Z, max_strain)
    ca, sa = line.ca, line.sa
    e2 = (ca, -sa)                                   # old motion along the seabed, new frame
    dAp = [s.dA[0][0] * e2[0] + s.dA[0][1] * e2[1], s.dA[1][0] * e2[0] + s.dA[1][1] * e2[1]]
    dBp = [s.K[0][0] * e2[0] + s.K[0][1] * e2[1], s.K[1][0] * e2[0] + s.K[1][1] * e2[1]]
    fB = (dAp[0], -dAp[1])
    fA = (dBp[0], -dBp[1])
    K = [[fB[0] * ca, fB[0] * sa], [fB[1] * ca, fB[1] * sa]]
    dA = [[fA[0] * ca, fA[0] * sa], [fA[1] * ca, fA[1] * sa]]
    out = Solution(s.H_A, -s.V_A, s.H, -s.V, K, s.grounded, "fairlead on seabed, " + s.branch,
                   ("reversed", s.pieces), s.iterations, dA)
    out.strain = s.strain
    return out


def _reverse(line: Line, X, Z, hB, max_strain):
    """Anchor higher above the seabed than the fairlead: solve the line from its fairlead end
    (the lower end then carries the inner, bracketed anchor-side solve), map back."""
    rev = Line(line.L[::-1], line.w[::-1], line.EA[::-1], line.P[::-1], 0.0, hB, -line.slope_deg)
    rev.mirrored = True                 # messages number connections as the user's line
    return _from_reversed(solve(rev, X, -Z, max_strain), line.t)


def _from_reversed(s: Solution, t):
    """The solution ``s`` of the reversed line (:func:`_reverse`) seen from the anchor again."""
    # (X', Z', h_a') = (X, -Z, Z + h_a - X t); forces mirror with M = diag(1, -1)
    dA, Kp = s.dA, s.K
    bx = (dA[0][0] - t * s.dA_ha[0], dA[1][0] - t * s.dA_ha[1])
    bz = (-dA[0][1] + s.dA_ha[0], -dA[1][1] + s.dA_ha[1])
    K = [[bx[0], bz[0]], [-bx[1], -bz[1]]]
    ax = (Kp[0][0] - t * s.dB_ha[0], Kp[1][0] - t * s.dB_ha[1])
    az = (-Kp[0][1] + s.dB_ha[0], -Kp[1][1] + s.dB_ha[1])
    dAo = [[ax[0], az[0]], [-ax[1], -az[1]]]
    out = Solution(s.H_A, -s.V_A, s.H, -s.V, K, s.grounded, s.branch, ("reversed", s.pieces),
                   s.iterations, dAo)
    out.strain = s.strain
    return out


def solve(line: Line, X, Z, max_strain=0.25, guess=None) -> Solution:
    """Static equilibrium of ``line`` with its fairlead at ``(X, Z)`` from the anchor; raises
    :class:`NotCovered` with the reason when no solution of the model exists."""
    hB = Z + line.ha - X * line.t
    tolz = 1e-12 * (line.Lt + abs(X) + abs(Z))
    line.u_warm = None                  # each solve on its own (a reused line gives the same answer)
    line.slide_refusal = None           # why a slack line sliding toward the fairlead has no slide
    if hB < -tolz:
        raise NotCovered(f"the fairlead is {-hB:.6g} m below the seabed")
    if line.ha > 0.0 and tolz < hB and not line.mirrored:
        a = b = False
        if line.lift:
            a, b = _clump_first(line.w, line.P), _clump_first(line.w[::-1], line.P[::-1])
        if (hB < line.ha and not (a and not b)) or (b and not a):
            return _reverse(line, X, Z, hB, max_strain)
    if hB <= tolz and line.lift and line.ha == 0.0:       # buoyant elements: arches, tents
        sol = _slack(line, X, 0.0)
        if sol is None:
            sol = on_seabed_lift(line, X)
        if sol is None:
            sol, it = _susp_solution(line, X, Z, guess)
            if sol is None:
                raise NotCovered(_no_equilibrium(line, it, X, Z))
    elif hB <= tolz:
        if line.ha == 0.0:
            sol = _on_seabed(line, X)
        else:
            return _flip(line, X, Z, max_strain)
    else:
        sol = _slack(line, X, hB)
        if sol is None:
            if X == 0.0:
                sol = _vertical(line, Z)
            else:
                sol, it = _susp_solution(line, X, Z, guess)
                if sol is None:
                    raise NotCovered(_no_equilibrium(line, it, X, Z))
    sol.strain = _check_pieces(line, sol)
    if sol.strain > max_strain:
        raise NotCovered(f"largest strain {sol.strain:.3g} exceeds the limit {max_strain:g}")
    return sol


def _clump_first(w, P):
    """A clump weight between the first end and the first buoyant element of the line with
    segment weights ``w`` and point bodies ``P`` listed from that end? With a raised anchor such
    a line is solved from the end where this holds (also when that end is the higher one): its
    hang may come down onto the seabed at the clump with the arch over the buoyant element beyond
    it, which seen from the other end would be an arch ending at the resting clump with a kink
    (not covered)."""
    k = next((i for i in range(len(w)) if w[i] < 0.0 or (i < len(P) and P[i] < 0.0)), None)
    return k is not None and any(p > 0.0 for p in P[:k])


def _buoyant_index(line: Line):
    """Index of the first buoyant element from the anchor: segment ``k`` (w < 0) or the buoy at
    connection ``k + 1`` (P < 0); ``None`` if there is none."""
    return next((i for i in range(line.n) if line.w[i] < 0.0 or (i < line.n - 1 and line.P[i] < 0.0)),
                None)


def _buoyant_name(line: Line, k):
    """The buoyant element ``k`` of ``_buoyant_index`` as the user numbers it."""
    n, back = line.n, getattr(line, "mirrored", False)
    if line.w[k] < 0.0:
        return f"the buoyant segment {n - k if back else k + 1}"
    return f"the buoy at connection {n - 1 - k if back else k + 1}"


def _clump_before_buoyant(line: Line):
    """In the user's line (numbered from its anchor also when ``line`` is the reversed copy), a
    clump weight between the anchor and the first buoyant element: (its connection number, the
    buoyant element's name), or ``None``."""
    back = getattr(line, "mirrored", False)
    w = line.w[::-1] if back else line.w
    P = line.P[::-1] if back else line.P
    k = next((i for i in range(line.n) if w[i] < 0.0 or (i < line.n - 1 and P[i] < 0.0)), None)
    j = next((i for i in range(k) if P[i] > 0.0), None) if k is not None else None
    if j is None or k is None:
        return None
    what = f"the buoyant segment {k + 1}" if w[k] < 0.0 else f"the buoy at connection {k + 1}"
    return j + 1, what


def _below_text(line: Line, sol: Solution, j, l):
    """Message for a suspended piece (segment ``j``, ``l`` of it) ending below the seabed. With a
    raised anchor, a clump and a buoyant element, where that end is a clump weight, the message
    names the configuration the line takes there (seen by an energy minimisation of the chain,
    docs/catenary.md) instead of claiming that the line passes below the seabed."""
    S = _prefix(line)
    k = None
    if (line.ha > 0.0 and "arch" in sol.branch and j < line.n - 1
            and abs(S[j] + l - S[j + 1]) <= 1e-9 * line.Lt and line.P[j] > 0.0):
        k = _buoyant_index(line)
    if k is None:
        return "the line would pass below the seabed (two contact stretches are not covered)"
    n, back = line.n, getattr(line, "mirrored", False)       # connection numbers of the user's line
    clump = n - 1 - j if back else j + 1
    what = _buoyant_name(line, k)
    if sol.branch.endswith("arch from the anchor"):
        return (f"not covered: the raised anchor's hanging part would come down onto the seabed at "
                f"(or just before) the clump weight at connection {clump}, resting there, with an arch "
                f"over {what} beyond it; the solver's one piece hung from the anchor over the buoyant "
                f"element would pass below the seabed at the clump (a raised anchor's hang touching "
                f"down at a clump next to an arch is covered only where the arch leaves the seabed at "
                f"the clump)")
    return (f"not covered: the arch over {what} would leave the seabed at the clump weight at "
            f"connection {clump}, the clump partly resting there; with a raised anchor (U-shape) the "
            f"solver's arch leaving the seabed short of the clump would pass below the seabed at it "
            f"(not covered from this end)")


def _check_pieces(line: Line, sol: Solution):
    """Largest strain; raises NotCovered if a suspended piece passes below the seabed."""
    strain = 0.0
    x = z = 0.0
    t, ha = line.t, line.ha
    tolc = 1e-9 * line.Lt
    for p in sol.pieces:
        kind = p[0]
        if kind == "susp":
            _, j, l, H, Vt = p
            wj, EAj = line.w[j], line.EA[j]
            Vb = Vt - wj * l
            strain = max(strain, math.hypot(H, Vt) / EAj, math.hypot(H, Vb) / EAj)
            Ht = H * t
            if wj > 0.0 and Vb < Ht < Vt:                       # local minimum above the slope
                lc = (Ht - Vb) / wj
                dx, dz = _sp(H, Ht, lc, wj, EAj)[:2]
                if ha + z + dz - t * (x + dx) < -tolc:
                    raise NotCovered("the line would touch the seabed a second time (two contact "
                                     "stretches are not covered)")
            dx, dz = _sp(H, Vt, l, wj, EAj)[:2]
            x += dx
            z += dz
            if ha + z - t * x < -tolc:
                raise NotCovered(_below_text(line, sol, j, l))
        elif kind == "bed":
            _, j, l, T, r = p
            strain = max(strain, T / line.EA[j], (T - r * l) / line.EA[j])
            d = l + _bed_stretch(T, r, l, l) / line.EA[j]
            x += d * line.ca
            z += d * line.sa
        elif kind == "vert":
            _, j, l, Vb = p
            strain = max(strain, abs(Vb) / line.EA[j], abs(Vb + line.w[j] * l) / line.EA[j])
    return strain


def _safe_newton(fun, x, lo, hi, ftol):
    """Root of an increasing ``fun`` (returns value, derivative) in ``[lo, hi]``: Newton steps
    kept inside the shrinking bracket, bisection otherwise."""
    for _ in range(200):
        f, df = fun(x)
        if f > 0.0:
            hi = x
        else:
            lo = x
        if abs(f) <= ftol or hi - lo <= 1e-15 * hi:
            break
        xn = x - f / df if df != 0.0 else lo - 1.0
        x = xn if lo < xn < hi else 0.5 * (lo + hi)
    return x


def _bisect_falling(f, lo, hi, xtol):
    """Root of a falling ``f`` in ``[lo, hi]`` by bisection (``f`` may jump; the root is where
    its sign changes)."""
    while hi - lo > xtol:
        m = 0.5 * (lo + hi)
        if m in (lo, hi):
            break
        if f(m) > 0.0:
            lo = m
        else:
            hi = m
    return 0.5 * (lo + hi)


def _bed_stretch(T, r, l, u):
    """Integral of the tension over the first ``u`` of a seabed piece measured from its anchor
    side, the piece of length ``l`` having tension ``T`` at its fairlead side, falling by ``r``
    per metre toward the anchor (never below 0)."""
    def F(v):                       # integral over the first v metres from the fairlead side
        if r > 0.0 and v * r > T:
            return 0.5 * T * T / r
        return T * v - 0.5 * r * v * v
    return F(l) - F(l - u)


def profile(line: Line, sol: Solution, X, Z, n_points=100):
    """Points ``(s, x, z)`` along the solved line from the anchor and the tension components at
    the anchor and at the top of every segment: ``(s, x, z), jH, jV`` (lists)."""
    if sol.pieces and sol.pieces[0] == "reversed":
        rev = line.reversed()
        inner = Solution(sol.H_A, -sol.V_A, sol.H, -sol.V, sol.K, sol.grounded, "", sol.pieces[1])
        (s, x, z), jH, jV = profile(rev, inner, X, -Z, n_points)
        s = [line.Lt - v for v in reversed(s)]
        x = [X - v for v in reversed(x)]
        z = [Z + v for v in reversed(z)]
        # the reversed line's segment tops are this line's segment bottoms (= the tops of the
        # segments below, above a point body if there is one)
        return (s, x, z), jH[::-1], [-v for v in jV[::-1]]
    ss, xs, zs = [0.0], [0.0], [0.0]
    s = x = z = 0.0
    jH = [0.0] * (line.n + 1)
    jV = [0.0] * (line.n + 1)
    ca, sa = line.ca, line.sa
    for p in sol.pieces:
        kind = p[0]
        if kind == "anchor":
            jH[0], jV[0] = p[1], p[2]
            continue
        if kind == "clump":
            continue
        j, l = p[1], p[2]
        wj, EAj = line.w[j], line.EA[j]
        m = max(int(n_points * l / line.Lt), 2)
        us = [l * (i + 1) / m for i in range(m)]
        if kind == "susp":
            H, Vt = p[3], p[4]
            Vb = Vt - wj * l
            for u in us:
                dx, dz = _sp(H, Vb + wj * u, u, wj, EAj)[:2]
                ss.append(s + u)
                xs.append(x + dx)
                zs.append(z + dz)
            jH[j + 1], jV[j + 1] = H, Vt
        elif kind == "bed":
            T, r = p[3], p[4]
            for u in us:
                d = u + _bed_stretch(T, r, l, u) / EAj
                ss.append(s + u)
                xs.append(x + d * ca)
                zs.append(z + d * sa)
            jH[j + 1], jV[j + 1] = T * ca, T * sa
        elif kind == "vert":
            Vb = p[3]
            for u in us:
                ss.append(s + u)
                xs.append(x)
                zs.append(z + _vert_dz(Vb, wj, EAj, u))
            jH[j + 1], jV[j + 1] = 0.0, Vb + wj * l
        elif kind == "pile":                      # heaped at one point
            for u in us:
                ss.append(s + u)
                xs.append(x)
                zs.append(z)
            jH[j + 1], jV[j + 1] = 0.0, 0.0
        elif kind == "heap":
            lying, D = p[3], p[4]
            f = D / lying if lying > 0.0 else 0.0
            for u in us:
                ss.append(s + u)
                xs.append(x + u * f * ca)
                zs.append(z + u * f * sa)
            jH[j + 1], jV[j + 1] = 0.0, 0.0
        s, x, z = ss[-1], xs[-1], zs[-1]
    return (ss, xs, zs), jH, jV


def _vert_dz(Vb, w, EA, u):
    """Rise of a vertical (H = 0) piece over its first ``u`` metres from its anchor-side end."""
    Vu = Vb + w * u
    dz = (Vb + Vu) * 0.5 * u / EA
    if Vb >= 0.0 and Vu >= 0.0:
        return dz + u
    if Vb <= 0.0 and Vu <= 0.0:
        return dz - u
    s0 = -Vb / w
    return dz + math.copysign(u - s0, Vu) + math.copysign(s0, Vb)


# --------------------------------------------------------------------------------------------
# single segment: closed-form branches without the general machinery (speed)
# --------------------------------------------------------------------------------------------
def solve_single(X, Z, L, w, EA, cb=0.0, ha=0.0, slope_deg=0.0) -> Solution | None:
    """One segment ``(L, w, EA)`` in a closed-form branch: the same :class:`Solution` (strain
    set) as ``solve(Line([L], [w], [EA], None, cb, ha, slope_deg), X, Z)``, or ``None`` when the
    inputs are not plainly in one of those branches (lying on the seabed stretched or slack,
    slack hang and slack U on a seabed that holds it, taut vertical line); :func:`solve` then
    decides (Newton branches, refusals and their messages, the strain limit)."""
    if slope_deg == 0.0:
        ca, sa, t = 1.0, 0.0, 0.0
    else:
        a = math.radians(slope_deg)
        ca, sa, t = math.cos(a), math.sin(a), math.tan(a)
    cbe = cb if ha == 0.0 else 0.0
    held = ca * cbe >= abs(sa)
    hB = Z + ha - X * t
    tolz = 1e-12 * (L + abs(X) + abs(Z))
    if hB <= tolz:
        if ha != 0.0 or hB < -tolz or w < 0.0:
            return None
        return _single_seabed(X / ca, L, w, EA, cbe, ca, sa, t, held)
    if ha > 0.0 and hB < ha:                      # the general solve works from the fairlead end
        s = solve_single(X, -Z, L, w, EA, 0.0, hB, -slope_deg) if slope_deg == 0.0 else None
        return None if s is None or s.branch != "slack" else _from_reversed(s, t)
    # slack: vertical hang from the fairlead (and from a raised anchor), the rest lying
    a2 = w / (2.0 * EA)
    full = a2 * L * L + L                         # height a hang of the whole line reaches
    if w > 0.0 and full >= hB and (ha == 0.0 or full >= ha):
        if not held and (ha > 0.0 or X > 0.0):
            return None                           # slides, or piles at the fairlead
        lB = min(2.0 * hB / (1.0 + math.sqrt(1.0 + 4.0 * a2 * hB)), L)
        lA = min(2.0 * ha / (1.0 + math.sqrt(1.0 + 4.0 * a2 * ha)), L) if ha > 0.0 else 0.0
        lying = L - lB - lA
        Dfeet = X / ca
        if lying >= 0.0 and lying >= Dfeet * (1.0 - 1e-14):
            kvB = w / (2.0 * a2 * lB + 1.0)
            VA = -(w * lA) if ha > 0.0 else 0.0
            pieces: list[Piece] = [("anchor", 0.0, VA)]
            if ha > 0.0:
                pieces.append(("vert", 0, lA, VA))
            if lying > 0.0:
                pieces.append(("heap", 0, lying, lying, Dfeet))
            pieces.append(("vert", 0, lB, 0.0))
            out = Solution(0.0, w * lB, 0.0, VA, [[0.0, 0.0], [-t * kvB, kvB]], lying, "slack", pieces, 0,
                           [[0.0, 0.0], [0.0, 0.0]])
            kvA = w / (2.0 * a2 * lA + 1.0) if ha > 0.0 else 0.0
            out.dB_ha, out.dA_ha = (0.0, kvB), (0.0, -kvA)
            out.strain = max(w * lA / EA, w * lB / EA)
            return out
    if X > 0.0:
        return None                               # Newton branches
    # vertical line (X = 0, no slack hang): taut everywhere in closed form, else the general solve
    c = L / EA
    VA = (Z - (L + 0.5 * w * L * L / EA)) / c
    Vt = VA + w * L
    if not (VA > 0.0 and Vt > 0.0) or abs(0.5 * (VA + Vt) * L / EA + L - Z) > 1e-12 * (L + abs(Z)):
        return None
    S = abs(math.log(Vt / VA) / w) if w != 0.0 else L / VA
    kx = 1.0 / (S + c)
    out = Solution(0.0, Vt, 0.0, VA, [[kx, 0.0], [0.0, 1.0 / c]], 0.0, "vertical",
                   [("anchor", 0.0, VA), ("vert", 0, L, VA)], 0, [[kx, 0.0], [0.0, 1.0 / c]])
    out.strain = max(VA, Vt) / EA
    return out


def _single_seabed(D, L, w, EA, cbe, ca, sa, t, held):
    """One segment lying on the seabed (``D`` the along-slope span): slack, or stretched with
    the slope and friction ``r = w (sin a + cb cos a)`` per metre taking up the tension toward
    the anchor (reaching zero before it when the stretch is small). ``None`` where a part
    without tension would slide (the seabed does not hold it: the general solver decides)."""
    if D <= L:
        if not held:
            return None
        return Solution(0.0, 0.0, 0.0, 0.0, [[0.0, 0.0], [-t * w, w]], L, "seabed-slack",
                        [("anchor", 0.0, 0.0), ("heap", 0, L, L, D)], 0, [[0.0, 0.0], [0.0, 0.0]])
    r = w * (sa + cbe * ca)
    E = D - L                                       # stretch
    if r > 0.0 and E < 0.5 * r * L * L / EA:        # tension zero over part of the line
        if not held:
            return None
        T = math.sqrt(2.0 * r * EA * E)
        TA, k, kA = 0.0, r * EA / T, 0.0
    else:                                           # D = L + (T L - r L^2 / 2) / EA
        T = EA * E / L + 0.5 * r * L
        TA = T - r * L
        if not (held or T > 0.0 and TA > 0.0):      # taut all along: nothing slides
            return None
        k = kA = EA / L
    out = Solution(T * ca, T * sa, TA * ca, TA * sa, [[k * ca * ca, k * ca * sa], [k * sa * ca, k * sa * sa]],
                   L, "seabed", [("anchor", TA * ca, TA * sa), ("bed", 0, L, T, r)], 0,
                   [[kA * ca * ca, kA * ca * sa], [kA * sa * ca, kA * sa * sa]])
    out.strain = max(T, TA) / EA
    return out


# --------------------------------------------------------------------------------------------
# lifted arches between contact stretches, tents of slack lines (buoyant elements)
# --------------------------------------------------------------------------------------------
# Lifted arches between contact stretches (anchor on the seabed, H > 0).
#
# A buoy at a connection or a buoyant segment (w < 0) inside the part of a line that would lie on
# the seabed lifts the line off it: between two contact stretches hangs an *arch*, a suspended
# piece whose ends touch the seabed tangentially. The same object is the sag bend of a lazy wave
# that reaches the seabed a second time. :mod:`symmoor.catenary_scalar` calls :func:`fwd_lift`
# for lines with a buoyant element and the anchor on the seabed; conventions there and in
# ``docs/catenary.md``.
#
# An arch over the unstretched arc ``[s_lo, s_hi]`` (from the anchor) has one horizontal tension
# ``H_a = T cos(a)`` (``T`` the seabed tension where it touches down, the same at both ends: no
# friction in the air) and the vertical tension ``H_a tan(a)`` at both ends (tangent to the
# seabed), so its net weight is zero: ``G(s_lo) = G(s_hi)`` with ``G`` the cumulative weight from
# the anchor (point bodies included). Its chord must lie along the seabed: ``rise(s_hi) = z - x
# tan(a) = 0``, a bracketed 1-D solve for ``s_hi`` (``rise > 0`` with no chain on the fairlead
# side of the buoyant element, ``< 0`` with none on the anchor side). The Jacobian of the map
# (H, V_B) -> (X, Z) follows by implicit differentiation of ``rise = 0``. If ``G(s_hi) < 0`` the
# arch reaches the anchor: the anchor is lifted (``V_A = H_a tan(a) - G(s_hi) > H_a tan(a)``),
# the same 1-D solve with ``s_lo = 0``.
#
# Which configuration holds for given fairlead tensions (H, V_B): the one with a single
# touchdown (the first crossing of ``V = H tan a`` seen from the anchor, as for any line), unless
# it puts a buoyant element on the seabed or passes below the seabed; then the touchdown is the
# first crossing seen from the fairlead and the seabed run from there toward the anchor lifts
# into an arch around each buoyant element it meets. The two coincide where the second contact
# stretch shrinks to a point (the single-touchdown line just grazes the seabed), so the map stays
# continuous.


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
    """Anchor-side end of an arch ending at ``s_hi``: ``(s_lo, ds_lo/ds_hi, N0, dN0/ds_hi, rest)``
    with ``N0`` the net weight of ``[0, s_hi]`` when the arch reaches the anchor (``s_lo = 0``,
    else ``N0 = 0``); ``None`` if the net weight never falls below zero (no arch). An arch that
    leaves the seabed at a clump weight (connection ``c``) carries part of it: then ``N0`` is the
    net weight of ``[s_lo, s_hi]`` without the clump (< 0, the arch carries ``-N0``) and
    ``rest = (c, P_c + N0)`` its part resting on the seabed, else ``rest = None``."""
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
            return top + N / w[j], w_hi / w[j], 0.0, 0.0, None
        N = Nb
        if j:
            Na = N + P[j - 1]
            if Na < 0.0:
                seen = True
            elif seen and N < 0.0:             # leaves the seabed at the clump, carrying -N of it
                return S[j], 0.0, N, w_hi, (j - 1, Na)
            N = Na
        top = S[j]
    if not seen:
        return None
    if N >= 0.0:
        return None                  # pragma: no cover (returned inside the loop)
    return 0.0, 0.0, N, w_hi, None


def _arch(line, s_hi, T0, gT0, s_top, g_top, flags, want_pieces=False, to_anchor=False):
    """Seabed run from ``s_top`` (tension ``T0``) down to ``s_hi``, then the arch to its
    lift-off (``to_anchor``: the piece hangs from a raised anchor, ``rise`` then measured from
    the seabed under the anchor). Gradients over (H, V_B, s_hi). Returns a dict, or ``None``
    (no arch)."""
    lo = _to_anchor(line, s_hi) if to_anchor else _lift_off(line, s_hi)
    if lo is None:
        return None
    s_lo, ds_lo, N0, dN0, rest = lo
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
    T_lo, gT_lo = T1, gT1
    if rest is not None:             # the clump's resting part loads the seabed below the arch
        k = line.sa + line.cbe * ca
        T_lo = T1 - rest[1] * k
        gT_lo = [a - (k * dN0 if i == m else 0.0) for i, a in enumerate(gT1)]
    return dict(s_lo=s_lo, gs_lo=gs_lo, D=D, gD=gD, T=T1, gT=gT1, x=x, gx=gx, z=z, gz=gz,
                T_lo=T_lo, gT_lo=gT_lo, rest=rest,
                rise=z - t * x + (line.ha if to_anchor else 0.0), grise=[c - t * b for b, c in zip(gx, gz)],
                clipped=(N0 < 0.0 and rest is None) or to_anchor,
                VA=V0, gVA=gV0, Ha=Ha, gHa=gHa, bed_pieces=bp, arch_pieces=ap)


def _to_anchor(line, s_hi):
    """``_lift_off`` for a piece hanging from a raised anchor to ``s_hi``: ``(0, 0, N0, w(s_hi))``
    with ``N0`` the net weight of ``[0, s_hi]``."""
    S = _prefix(line)
    jh = next(j for j in range(line.n) if S[j] < s_hi <= S[j + 1]) if s_hi > 0.0 else 0
    N0 = sum(line.w[j] * L for j, L, _, _ in _range(line, 0.0, [], s_hi, []))
    N0 += sum(line.P[j - 1] for j in range(1, jh + 1))
    return 0.0, 0.0, N0, line.w[jh], None


def _arch_d_ha(line, r):
    """``Line.d_ha`` of a walk ending in a piece hung from the raised anchor (``r`` from
    :func:`_solve_arch` with ``to_anchor``): at fixed fairlead tensions the anchor height moves
    only that piece's end, ``ds_hi / dh_a = -1 / rise_s``."""
    d = r["d_rise"]
    return (-(d["gx"] + line.ca * d["gD"]), -(d["gz"] + line.sa * d["gD"]), -d["gHa"], -d["gVA"])


def _solve_arch(line, core_top, T0, gT0, s_top, g_top, flags, want_pieces, to_anchor=False):
    """1-D bracketed Newton for the arch's fairlead-side end in ``[core_top, s_top]``; returns
    the arch with gradients reduced to (H, V_B) by implicit differentiation."""
    lo, hi = core_top, s_top
    r = _arch(line, hi, T0, gT0, s_top, g_top, flags, to_anchor=to_anchor)
    if r is not None and r["rise"] > 0.0:
        why = "the arch would reach past the touchdown (the line would not rest on the seabed between them)"
        S = _prefix(line)
        c = next((j for j in range(1, line.n) if core_top < S[j] <= s_top and line.P[j - 1] > 0.0), None)
        if c is not None and not to_anchor:   # it may end at a clump on the way, with a kink
            raise _ArchAtClump(why, c)
        raise NotCovered(why)
    s = 0.5 * (lo + hi)
    for _ in range(200):
        r = _arch(line, s, T0, gT0, s_top, g_top, flags, to_anchor=to_anchor)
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
    r = _arch(line, s, T0, gT0, s_top, g_top, flags, want_pieces, to_anchor)
    if r is None or r["rise"] == math.inf:
        raise NotCovered("no arch over the buoyant element")        # pragma: no cover
    if abs(r["rise"]) > 1e-9 * line.Lt:
        # the rise jumps where the arch's end passes a clump weight (carried just above it, lying
        # just below): the arch would end at the clump with a kink, the clump partly resting
        S = _prefix(line)
        c = min(range(1, line.n), key=lambda j: abs(S[j] - s))
        if to_anchor or abs(S[c] - s) > 1e-9 * line.Lt or line.P[c - 1] <= 0.0:
            raise NotCovered("no arch over the buoyant element closes on the seabed")
        raise _ArchAtClump(f"not covered: the arch over the buoyant element would end at the clump weight at "
                           f"connection {line.n - c if line.mirrored else c} with a kink (the clump partly "
                           f"resting at the arch's fairlead-side end)", c)
    m = len(gT0)
    c = r["grise"][m]
    ds = [-r["grise"][i] / c for i in range(m)]
    r["d_rise"] = {key: r[key][m] / c for key in ("gD", "gx", "gz", "gVA", "gHa")}

    def red(g):
        return [g[i] + g[m] * ds[i] for i in range(m)]
    for key in ("gs_lo", "gD", "gT", "gx", "gz", "gVA", "gHa", "gT_lo"):
        r[key] = red(r[key])
    r["s_hi"] = s
    return r


def _net_below(line, s_hi, target):
    """Arc ``s < s_hi`` below the buoyant element(s) where the net weight of ``[s, s_hi]``
    (point bodies inside included), having fallen below ``target``, rises back to it inside a
    weighted segment; ``None`` if it does not (or does so at a point body)."""
    S, w, P = _prefix(line), line.w, line.P
    N, top, seen = 0.0, s_hi, False
    for j in range(line.n - 1, -1, -1):
        if S[j] >= top:
            continue
        Nb = N + w[j] * (top - S[j])
        seen = seen or Nb < target
        if seen and N < target <= Nb and w[j] > 0.0:
            return top - (target - N) / w[j]
        N = Nb
        if j:
            Na = N + P[j - 1]
            if seen and N < target <= Na:
                return None
            seen = seen or Na < target
            N = Na
        top = S[j]
    return None


def _solve_arch_at_clump(line, err, core, T0, gT0, s_top, g_top, flags, want):
    """The arch over a buoyant element whose fairlead-side end stops at the clump weight at arc
    ``S[j]`` with a kink: the line lies from ``s_top`` down to the clump (or the fairlead's hang
    touches down on it), the clump rests with ``R = P' + N`` (``P'`` what would rest with no arch,
    ``N < 0`` the net weight of the arch, which carries ``-N`` of the clump), and the arch lifts
    off tangentially at ``s_lo``. The balance along the seabed at the clump gives the arch's
    horizontal tension ``(T' - N (sin a + cb cos a)) cos a`` (``T'`` the seabed tension below the
    clump with none of it carried);
    the chord along the seabed (zero rise) fixes ``s_lo``, between the arch ending just below the
    clump (``R = P``) and just above it (``R = 0``), where this joins the ordinary arches.
    Gradients reduced to the caller's unknowns by implicit differentiation; ``None``-free dict as
    :func:`_solve_arch` (``top_rest``: the clump's connection and resting weight)."""
    S, w, P = _prefix(line), line.w, line.P
    j = err.j
    Sc = S[j]
    ca, sa, t = line.ca, line.sa, line.t
    k = sa + line.cbe * ca
    m = len(gT0)
    bp = [] if want else None
    D, gD, T1, gT1 = line._bed(T0, list(gT0), _bed_items(line, _range(line, Sc, [0.0] * m, s_top, list(g_top))),
                               flags, bp)
    # the clump's weight resting if the arch carried none of it, and the seabed tension below
    # it then: a clump lying at the bottom of the run, or the fairlead's touchdown clump (its
    # hang carrying part of it, T0 already below it)
    cr = getattr(line, "conn_rest", None)
    if cr is not None and cr[0] == Sc == s_top and m == 2:
        Pc, gPc = cr[1], list(cr[2]) + [0.0]
    else:
        Pc, gPc = P[j - 1], [0.0] * (m + 1)
        T1, gT1 = T1 - Pc * k, list(gT1)
    jb = next(i for i in range(line.n) if S[i] < core <= S[i + 1])
    bottom = S[jb] if w[jb] < 0.0 else core          # the buoyant element's anchor-side end
    s_a = _net_below(line, Sc, 0.0)                  # R = P: the arch ending just below the clump
    s_b = _net_below(line, Sc, -Pc)                  # R = 0: ... just above it (if it exists)
    if s_b is None:                                  # lift-off just below the buoyant element
        s_b = bottom - 1e-9 * line.Lt
    target = 0.0
    if T1 <= 0.0 and Pc > 0.0 and k > 0.0:
        # the friction of the whole clump would take all the tension above it: the arch needs
        # R < P' + T' / k (H_a > 0); at H_a -> 0 it is the tent ending at the clump
        target = (T1 - 1e-9 * Pc * k) / k
        s_a = _net_below(line, Sc, target)
    e = [0.0] * m + [1.0]
    z0 = [0.0] * (m + 1)
    gT1e = list(gT1) + [0.0]
    N0 = _susp_items(line, _range(line, 0.0, z0, Sc, z0), 0.0, z0)[-1][3]    # net weight of [0, Sc]
    if s_a is None and line.ha == 0.0 and N0 < target:
        s_a = 0.0                    # too little line below the buoyant element: from the anchor on
    if Pc <= 0.0 or s_a is None or not (s_a < s_b <= bottom):
        raise err

    def at(s_lo, pieces=None):
        rng = _range(line, s_lo, e, Sc, z0)
        top = _susp_items(line, rng, 0.0, z0)[-1]
        N, gN = top[3], top[4]                  # net weight of the arch (buoyant: < 0)
        R = Pc + N
        Ha = ca * (T1 - N * k)
        gHa = [ca * (a - k * b) for a, b in zip(gT1e, gN)]
        items = _susp_items(line, rng, Ha * t, [t * g for g in gHa])
        x, gx, z, gz = line._susp(Ha, gHa, items, pieces)
        return dict(x=x, gx=gx, z=z, gz=gz, Ha=Ha, gHa=gHa, R=R, gR=gN,
                    rise=z - t * x, grise=[c - t * b for b, c in zip(gx, gz)])
    fa, fb = at(s_a)["rise"], at(s_b)["rise"]
    if fa * fb > 0.0 and s_a == 0.0 and at(s_a)["Ha"] > 0.0:
        return _arch_at_clump_from_anchor(line, err, j, Pc, N0, T1, gT1e, k, m, fa, D, gD, bp, want)
    if fa * fb > 0.0 or at(s_a)["Ha"] <= 0.0:
        raise err
    lo, hi, flo = s_a, s_b, fa
    s_lo, r, ap, red, ds = _close_rise(at, lo, hi, flo, m, 1e-13 * line.Lt, 1e-15 * line.Lt, want)
    Ha, gHa = r["Ha"], red(r["gHa"])
    r["gR"] = [a + b for a, b in zip(r["gR"], gPc)]
    return dict(s_lo=s_lo, gs_lo=ds, D=D, gD=gD, T=T1, gT=gT1, x=r["x"], gx=red(r["gx"]), z=r["z"],
                gz=red(r["gz"]), T_lo=Ha / ca, gT_lo=[g / ca for g in gHa], rest=None, clipped=False,
                VA=Ha * t, gVA=[t * g for g in gHa], Ha=Ha, gHa=gHa, bed_pieces=bp, arch_pieces=ap,
                top_rest=(j - 1, r["R"]), s_hi=Sc)


def _close_rise(at, lo, hi, flo, m, ftol, xtol, want):
    """Root of ``at(v)["rise"]`` in ``[lo, hi]`` (``flo`` its sign at ``lo``): Newton steps on
    ``grise[m]`` kept inside the shrinking bracket, bisection otherwise. Returns ``(v, at(v) with
    its pieces, pieces, red, dv)``: ``red`` reduces an ``m + 1`` gradient to the caller's ``m``
    unknowns by implicit differentiation of the zero rise, ``dv`` the root's gradient."""
    v = 0.5 * (lo + hi)
    for _ in range(200):
        r = at(v)
        f = r["rise"]
        if abs(f) <= ftol or hi - lo <= xtol:
            break
        if (f > 0.0) == (flo > 0.0):
            lo, flo = v, f
        else:
            hi = v
        d = r["grise"][m]
        vn = v - f / d if d != 0.0 else -1.0
        v = vn if lo < vn < hi else 0.5 * (lo + hi)
    ap = [] if want else None
    r = at(v, ap)
    c = r["grise"][m]
    dv = [-r["grise"][i] / c for i in range(m)]

    def red(g):
        return [g[i] + g[m] * dv[i] for i in range(m)]
    return v, r, ap, red, dv


def _arch_at_clump_from_anchor(line, err, j, Pc, N0, T1, gT1e, k, m, f0, D, gD, bp, want):
    """The arch over a buoyant element ending at the clump at connection ``j`` with a kink (as
    :func:`_solve_arch_at_clump`) that reaches the anchor: too little line below the buoyant
    element to lift off tangentially, so the arch lifts the anchor. Free body of the arch from the
    anchor to the clump (net weight ``N0 < 0``, no friction in the air): horizontal tension
    ``H_a``, vertical tension ``V_A = H_a tan a + u`` at the anchor (``u >= 0``: the line leaves the
    anchor above the seabed's slope) and ``V_A + N0`` at the clump; the clump rests with
    ``R = P' + N0 + u`` (normal balance) and the balance along the seabed at the clump gives
    ``H_a / cos a = T' - (N0 + u) k`` as for the arch that lifts off. One unknown ``u`` fixed by the
    chord along the seabed (zero rise), bracketed between the tangent lift-off at the anchor
    (``u = 0``, where this joins the arch with a lying stretch at the anchor) and the clump resting
    whole (``u = -N0``) or ``H_a = 0``. Gradients reduced by implicit differentiation; the dict of
    :func:`_solve_arch_at_clump` with ``clipped`` (the arch reaches the anchor)."""
    ca, t = line.ca, line.t
    S = _prefix(line)
    Sc = S[j]
    z0 = [0.0] * (m + 1)
    rng = _range(line, 0.0, z0, Sc, z0)
    u_max = -N0 if T1 - N0 * k > 0.0 and T1 > 0.0 else min(-N0, (T1 - 1e-9 * Pc * k) / k - N0)

    def at(u, pieces=None):
        Ha = ca * (T1 - (N0 + u) * k)
        gHa = list(gT1e)
        gHa[m] -= k
        gHa = [ca * g for g in gHa]
        V0 = Ha * t + u
        gV0 = [t * g for g in gHa]
        gV0[m] += 1.0
        x, gx, z, gz = line._susp(Ha, gHa, _susp_items(line, rng, V0, gV0), pieces)
        return dict(x=x, gx=gx, z=z, gz=gz, Ha=Ha, gHa=gHa, V0=V0, gV0=gV0, R=Pc + N0 + u,
                    rise=z - t * x, grise=[c - t * b for b, c in zip(gx, gz)])
    if not u_max > 0.0 or at(u_max)["rise"] * f0 > 0.0:
        raise err
    lo, hi, flo = 0.0, u_max, f0
    _, r, ap, red, _ = _close_rise(at, lo, hi, flo, m, 1e-13 * line.Lt, 1e-15 * max(u_max, 1.0), want)
    Ha, gHa = r["Ha"], red(r["gHa"])
    return dict(s_lo=0.0, gs_lo=[0.0] * m, D=D, gD=gD, T=T1, gT=gT1e[:m], x=r["x"], gx=red(r["gx"]),
                z=r["z"], gz=red(r["gz"]), T_lo=Ha / ca, gT_lo=[g / ca for g in gHa], rest=None,
                clipped=True, VA=r["V0"], gVA=red(r["gV0"]), Ha=Ha, gHa=gHa, bed_pieces=bp,
                arch_pieces=ap, top_rest=(j - 1, r["R"]), s_hi=Sc)


def branch_name(line, base):
    """Branch of a solution with arches or tents (``line.arches``, ``line.tents`` set by the
    last forward evaluation)."""
    if line.arch_clipped:
        return base + ", arch from the anchor"
    if getattr(line, "clump_contact", False):      # raised anchor's hang down onto a resting clump
        return base + ", clump contact, lifted arch"
    if getattr(line, "clump_pile", False):         # the arch leaves at a clump resting at the pile
        return base + ", lifted arch from the clump at the pile"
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
                dx, dz = _sp(H, Ht, (Ht - Vb) / wj, wj, EAj)[:2]
                c = min(c, z + dz - t * (x + dx))
            dx, dz = _sp(H, Vt, l, wj, EAj)[:2]
            x += dx
            z += dz
            c = min(c, z - t * x)
        elif p[0] == "bed":
            _, j, l, T, r = p
            d = l + _bed_stretch(T, r, l, l) / line.EA[j]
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
        line.conn_rest = (S[k + 1], P[k] - gab, [t, -1.0])   # the touchdown clump's resting part
    for j in range(k + 1, n):
        susp.append((j, L[j], [0.0, 0.0], Vt[j], g1))
    if kind != "conn":
        line.conn_rest = None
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
    rest = None                     # (connection, resting weight) of a clump the last arch left at
    line.clump_contact = False
    line.clump_pile = False         # an arch leaving the seabed at a clump slid down to the anchor's pile
    HA = VA = None
    while True:
        core = _first_buoyant(line, s_top)
        if core is None and line.ha > 0.0:       # U-shape: lift-off to the raised anchor's hang
            u = _u_hang(line, T, gT, s_top, g_top, flags, want, rest)
            if u is None:
                raise NotCovered("the raised anchor's hanging part of a U-shaped line would reach "
                                 "past its seabed contact (no contact left)")
            D += u["D"]
            gD = [a + b for a, b in zip(gD, u["gD"])]
            x += u["x"]
            z += u["z"]
            gx = [a + b for a, b in zip(gx, u["gx"])]
            gz = [a + b for a, b in zip(gz, u["gz"])]
            HA, VA, gHA, gVA = u["HA"], u["VA"], u["gHA"], u["gVA"]
            dh = u["d_ha"]
            line.d_ha = (dh[1] + ca * dh[0], dh[2] + sa * dh[0], dh[3], dh[4])
            if u["part"] is not None:  # the hang comes down onto the seabed at the resting clump
                line.clump_contact = True
                if want:
                    blocks[-1] = [("clump", rest[0], rest[1] - u["part"])]
            if want:
                blocks.append(u["bed_pieces"])
                blocks.append(u["hang_pieces"])
            break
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
        try:
            r = _solve_arch(line, core, T, gT, s_top, g_top, flags, want)
        except _ArchAtClump as err:            # the arch ends at the clump with a kink
            r = _solve_arch_at_clump(line, err, core, T, gT, s_top, g_top, flags, want)
        if r["rest"] is not None and r["T_lo"] <= 0.0 and line.held and line.ha == 0.0:
            r["T_lo"], r["gT_lo"] = 0.0, [0.0] * m      # friction holds the rest with zero tension
        elif r["rest"] is not None and r["T_lo"] <= 0.0 and line.ha == 0.0 and line.sa > 0.0:
            # a seabed rising toward the fairlead that does not hold the line: the clump's resting
            # part would slide down, so the clump has slid to the anchor with the line below it,
            # piled there; it rests at the pile, which takes the rest of its along-slope weight
            # (as the pile's own), and the arch leaves the seabed at it (the clump at the pile)
            r["T_lo"], r["gT_lo"] = 0.0, [0.0] * m
            line.clump_pile = True
        elif r["rest"] is not None and r["T_lo"] <= 0.0:     # (a raised anchor: no friction, no pile)
            back = line.mirrored                  # solved from the user's fairlead
            c = line.n - 1 - r["rest"][0] if back else r["rest"][0] + 1
            raise NotCovered(f"the clump weight at connection {c}, "
                             "where an arch leaves the seabed, would take all the seabed tension below it: "
                             "its resting part would slide down the slope toward the raised "
                             f"{'fairlead' if back else 'anchor'}, the line below it slack, with nothing to "
                             "stop it (not covered)")
        if line.ha > 0.0 and (r["clipped"] or (_first_buoyant(line, r["s_lo"]) is None and _u_hang(
                line, r["T_lo"], r["gT_lo"], r["s_lo"], r["gs_lo"], set(), False, r["rest"]) is None)):
            # the raised anchor's hang reaches the arch: one suspended piece from the anchor
            r = _solve_arch(line, core, T, gT, s_top, g_top, flags, want, to_anchor=True)
            line.d_ha = _arch_d_ha(line, r)
        arches += 1
        D += r["D"]
        gD = [a + b for a, b in zip(gD, r["gD"])]
        x += r["x"]
        z += r["z"]
        gx = [a + b for a, b in zip(gx, r["gx"])]
        gz = [a + b for a, b in zip(gz, r["gz"])]
        if want:
            blocks.append(r["bed_pieces"][::-1])
            if r.get("top_rest") is not None:      # the clump resting at the arch's upper end
                blocks.append([("clump", r["top_rest"][0], r["top_rest"][1])])
            blocks.append(r["arch_pieces"])
            if r["rest"] is not None:
                blocks.append([("clump", r["rest"][0], r["rest"][1])])
        if r["clipped"]:
            HA, VA, gHA, gVA = r["Ha"], r["VA"], r["gHa"], r["gVA"]
            break
        T, gT = r["T_lo"], r["gT_lo"]
        s_top, g_top = r["s_lo"], r["gs_lo"]
        rest = r["rest"]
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
    element in it stands up as a vertical tent: ``(D, gD, blocks)``; else ``None``. On a seabed
    rising toward the fairlead that does not hold the line (friction below tan(slope)) the
    zero-tension part slides down to the anchor and piles there, the tent standing over the pile
    (its legs come down into it)."""
    if not ((line.held and line.cbe > 0.0) or (not line.held and line.sa > 0.0)):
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
        # tension left at the tent's fairlead-side foot: an arch, unless the foot is a clump
        # whose resting part R holds it (along the seabed T <= R (sin a + cb cos a); the tent
        # pulls it only vertically): by friction where the seabed holds the line, the rest below
        # held with zero tension; on a seabed rising toward the fairlead that does not hold it,
        # in the pile at the anchor (the tent stands over the pile), pressed into it by the rest
        # of its slope weight
        foot = tents[-1][2][-1] if tents[-1][2] else None
        R = foot[2] if foot is not None and foot[0] == "clump" else 0.0
        if not Th <= R * (line.sa + line.cbe * line.ca):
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
        T, gT = 0.0, z0                  # below a tent the line lies with zero tension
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
            raise NotCovered(_flag_text(line, sorted(flags)))
        return out
    scale = sum(abs(a * b) for a, b in zip(line.w, line.L)) + sum(abs(p) for p in line.P)
    lo, hi = 0.0, scale
    while ext(hi)[0] < X:
        hi *= 2.0
        if hi > 1e6 * scale + 1e3 * max(line.EA):
            raise NotCovered("no tension stretches the line over the span")   # pragma: no cover
    T = _safe_newton(lambda T: (lambda r: (r[0] - X, r[2][0][0]))(ext(T)), 0.5 * hi, lo, hi, 1e-13 * line.Lt)
    pieces = []
    Xr, Zr, J, HA, VA, gHA, gVA = ext(T, pieces)
    k = 1.0 / (J[0][0] / ca)              # dT / d(distance along the seabed)
    K = [[k * ca * ca, k * ca * sa], [k * sa * ca, k * sa * sa]]
    dA = [[gHA[0] * k * ca, gHA[0] * k * sa], [gVA[0] * k * ca, gVA[0] * k * sa]]
    kind = branch_name(line, "seabed")
    grounded = sum(p[2] for p in pieces if p[0] in ("bed", "pile"))
    return Solution(T * ca, T * sa, HA, VA, K, grounded, kind, pieces, 0, dA)


# --------------------------------------------------------------------------------------------
# slack line (H = 0): a buoyant element in the lying part stands up as a vertical tent
# --------------------------------------------------------------------------------------------
def _vert_range(line, a, b, V0=0.0):
    """Height reached over the arc ``[a, b]`` hanging vertically with the tension ``V0`` at
    ``a`` (0 at a foot on the seabed, the uplift at the anchor), the lowest height on the way and
    the ``("vert", j, l, V_bottom)`` pieces."""
    rng = _range(line, a, [0.0], b, [0.0])
    sub = Line([p[1] for p in rng], [line.w[p[0]] for p in rng], [line.EA[p[0]] for p in rng],
                   [line.P[p[0] - 1] for p in rng[1:]])
    Z, _, _, zmin = _vertical_extent(sub, V0)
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
        zhi = ct = None
        lo_hi = _lift_off(line, hi)
        if lo_hi is not None and (lo_hi[2] >= 0.0 or lo_hi[4] is not None):
            zhi = _vert_range(line, lo_hi[0], hi, -lo_hi[2])[0]
        if zhi is not None and zhi > 0.0:
            raise NotCovered("a buoy or buoyant segment of a slack line (H = 0) would reach into the "
                                 "fairlead's vertical hang and fold it (a vertical fold in the water "
                                 "is not covered)")
        for _ in range(200):
            s = 0.5 * (lo + hi)
            r = _lift_off(line, s)
            if r is None:
                hi = s
                continue
            if r[2] < 0.0 and r[4] is None and sA > 0.0:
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
        s_lo = r[0] if r is not None and (r[2] >= 0.0 or r[4] is not None or sA == 0.0) else -1.0
        z, zmin, pcs = _vert_range(line, s_lo, s, -r[2]) if s_lo >= sA else (math.inf, 0.0, [])
        if s_lo < sA or abs(z) > 1e-9 * line.Lt:
            # the legs' height jumps where the fairlead-side foot passes a clump weight (carried
            # just above it, lying just below): the tent's fairlead-side leg ends at the clump
            ct = _tent_at_clump(line, s, sA, core)
            if ct is not None:
                s_lo, s, z, zmin, pcs = ct
        if s_lo < sA or abs(z) > 1e-9 * line.Lt:
            if r is not None and r[2] < 0.0 and r[4] is None and sA > 0.0:
                raise NotCovered("a buoy or buoyant segment of a slack line (H = 0) would lift the line "
                                 "up to the anchor's hang, with too little line below it to balance "
                                 "its lift (a tent from a raised anchor's hang is not covered)")
            raise NotCovered("no vertical tent over the buoyant element of a slack line (H = 0) "
                             "closes on the seabed (its legs cannot reach the same height)")
        if zmin < -1e-9 * line.Lt:
            raise NotCovered("a buoyant tent of a slack line would fold below the seabed")
        on_anchor = ct is None and r[2] < 0.0 and r[4] is None    # else a clump at the foot carries -r[2]
        out.append((s_lo, s, pcs, -r[2] if on_anchor else 0.0))      # > 0: stands on the anchor
        if on_anchor:
            break
        top = s_lo
    return out[::-1]


def _tent_at_clump(line, s, sA, core):
    """A slack line's tent whose fairlead-side leg ends at the clump weight at arc ``s`` (a
    connection): the leg hangs vertically from the buoyant element down to the clump, which rests
    on the seabed with ``P - q`` (``q`` the part the leg carries, ``0 <= q <= P``), the line lies
    slack beyond it. Free body of the tent ``[s_lo, s]`` (H = 0): the vertical forces give
    ``q = -N(s_lo)`` (``N`` the net weight of the arc, the clump not included), the legs reach the
    same height: ``z(s_lo) = 0`` (the height at ``s`` climbing from the anchor-side foot ``s_lo``
    with zero tension there, :func:`_vert_range`), one equation for ``s_lo``, bracketed between
    the leg ending just below the lying clump (``q = 0``; or, with too little line below for that,
    the anchor-side foot at the anchor's foot ``sA``) and the clump lifted whole (``q = P``).
    Returns ``(s_lo, s, z, zmin, pieces)`` with a ``("clump", connection, resting weight)`` piece
    after the tent's, or ``None`` when ``s`` is not at a clump or no such tent closes."""
    S = _prefix(line)
    c = min(range(1, line.n), key=lambda j: abs(S[j] - s))
    if abs(S[c] - s) > 1e-9 * line.Lt or line.P[c - 1] <= 0.0:
        return None
    Sc, Pc = S[c], line.P[c - 1]
    jb = next(i for i in range(line.n) if S[i] < core <= S[i + 1])
    bottom = S[jb] if line.w[jb] < 0.0 else core     # the buoyant element's anchor-side end
    s_a = _net_below(line, Sc, 0.0)                  # q = 0: the leg ending just below the clump
    s_b = _net_below(line, Sc, -Pc)                  # q = P: the clump lifted whole
    if s_b is None:                                  # the anchor-side leg shrinks to nothing first
        s_b = bottom - 1e-9 * line.Lt
    if s_a is None or s_a < sA:                      # the leg carries part of the clump even with
        s_a = sA                                     # all the line below in the tent
    if not s_a < s_b <= bottom:
        return None

    def z_at(s_lo):
        return _vert_range(line, s_lo, Sc, 0.0)[0]
    lo, hi = s_a, s_b
    tol = 1e-10 * line.Lt                            # (at an edge the root is at a bracket end)
    if not (z_at(lo) >= -tol and z_at(hi) <= tol):
        return None
    s_lo = _bisect_falling(z_at, lo, hi, 1e-15 * line.Lt)     # z falls as the anchor-side foot rises
    z, zmin, pcs = _vert_range(line, s_lo, Sc, 0.0)
    q = -(pcs[-1][3] + line.w[pcs[-1][1]] * pcs[-1][2])      # the leg's tension at the clump
    return s_lo, Sc, z, zmin, pcs + [("clump", c - 1, Pc - q)]


def slack_lying(line, sA, sB, Dfeet):
    """Lying part of a slack line between the feet with its tents: ``(lying arc, pieces)``, or
    ``None`` when the lying arc is shorter than the distance between the feet (not slack)."""
    try:
        tents = slack_tents(line, sA, sB)
    except NotCovered as err:        # no slack equilibrium; H > 0 may have one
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
                raise NotCovered(f"buoyant segment {j + 1} would rest on the seabed of a slack line")
            pieces.append(("heap", j, l, lying, Dfeet))
        pieces.extend(tp)
        s = b
    return lying, pieces, tents[0][3] if tents else 0.0


def fwd_u_lift(line, H, VB, Vt, VA, pieces, flags):
    """``Line.fwd`` for a line with a buoyant element and a raised anchor (U-shape): the plain
    U-shape (one contact) where it holds, else the touchdown seen from the fairlead and the
    seabed marched toward the anchor, lifting an arch around each buoyant element, down to the
    lift-off of the anchor's hanging part."""
    line.arches = line.tents = 0
    line.arch_clipped = False
    pl: list = []
    fl: set = set()
    err = None
    try:
        out = line._fwd_hanging_anchor(H, VB, Vt, VA, pl, fl, _plain=True)
        if not fl and _clearance(line, pl) + line.ha >= -1e-12 * line.Lt:
            if pieces is not None:
                pieces.extend(pl)
            return out
    except NotCovered as e:
        err, out = e, None
    td = _touchdown_from_fairlead(line, H, Vt)
    if td is None:
        if out is None:
            raise err
        if pieces is not None:
            pieces.extend(pl)
        flags |= fl
        return out
    return _walk(line, H, VB, Vt, td, pieces, flags)


def _u_hang(line, T, gT, s_top, g_top, flags, want, rest=None):
    """Lift-off of the raised anchor's hanging part below a seabed run starting at arc ``s_top``
    (tension ``T``, no buoyant element below): bracketed Newton on the weight ``u`` of the hang
    (as in ``Line._u_shape``), gradients reduced to the caller's unknowns by implicit
    differentiation; ``d_ha`` the derivatives of (D, x, z, HA, VA) w.r.t. the anchor height.

    ``rest = (c, R)``: ``s_top`` is the clump weight at connection ``c`` where an arch leaves the
    seabed, ``R`` of it resting there (``T`` already net of it). The hang may then come down onto
    the seabed exactly at the clump with a kink, carrying ``part`` of ``R`` (``R - part`` stays
    on the seabed, between 0 and the clump's weight): ``u`` runs up to the weight of the line
    below plus ``R``; with ``part = 0`` it is the hang lifting off tangentially at the clump, with
    ``part = R`` the clump just lifts (the caller's piece from the anchor over the arch)."""
    S = _prefix(line)
    w, P, L, ca, sa, t = line.w, line.P, line.L, line.ca, line.sa, line.t
    jt = next(j for j in range(line.n) if S[j] < s_top <= S[j + 1]) if s_top > 0.0 else 0
    for j in range(jt + 1):
        if w[j] <= 0.0:
            raise NotCovered(f"segment {j + 1} (w <= 0) between the anchor and the seabed contact")
    umax = sum(w[j] * L[j] + P[j] for j in range(jt)) + w[jt] * (s_top - S[jt])
    extra = rest[1] if rest is not None and rest[0] == jt and s_top == S[jt + 1] else 0.0
    m = len(gT)
    e_u = [0.0] * m + [1.0]
    z0 = [0.0] * (m + 1)

    def at(u, pieces):
        rem, conn, part = u, None, 0.0
        on_top = False
        for j in range(jt + 1):
            top = min(S[j + 1], s_top)
            wl = w[j] * (top - S[j])
            if j == jt and extra > 0.0 and rem > wl:        # kink at the resting clump (s_top)
                s_a, ds, conn, part, on_top = s_top, 0.0, jt, rem - wl, True
                break
            if rem <= wl or j == jt:
                s_a, ds = S[j] + min(rem / w[j], top - S[j]), 1.0 / w[j]
                break
            rem -= wl
            if rem <= P[j]:
                s_a, ds, conn, part = S[j + 1], 0.0, j, rem
                break
            rem -= P[j]
        bp = [] if pieces else None
        D, gD, Tlo, gTlo = line._bed(T, list(gT) + [0.0], _bed_items(
            line, _range(line, s_a, [0.0] * m + [ds], s_top, list(g_top) + [0.0])), flags, bp)
        if conn is not None:          # along the seabed: the clump's resting part (T net of R)
            Tlo = Tlo + part * sa if on_top else Tlo - (P[conn] - part) * sa
            gTlo = gTlo[:m] + [gTlo[m] + sa]
        if Tlo <= 0.0:
            raise NotCovered("the tension on the seabed falls to zero inside a U-shaped line on a "
                             "frictionless slope (the line would slide)")
        HA = Tlo * ca
        gHA = [ca * g for g in gTlo]
        VA = HA * t - u
        gVA = [t * g - c for g, c in zip(gHA, e_u)]
        hp = [] if pieces else None
        items = _susp_items(line, _range(line, 0.0, z0, s_a, [0.0] * m + [ds]), VA, gVA)
        xa, gxa, za, gza = line._susp(HA, gHA, items, hp)
        r = dict(D=D, gD=gD, x=xa, gx=gxa, z=za, gz=gza, HA=HA, gHA=gHA, VA=VA, gVA=gVA,
                 rho=t * xa - za, grho=[t * a - b for a, b in zip(gxa, gza)])
        r["part"] = part if on_top else None
        if pieces:
            r["hang_pieces"] = hp
            r["bed_pieces"] = ([("clump", conn, P[conn] - part)] if conn is not None and not on_top
                               else []) + bp[::-1]
        return r
    ha = line.ha
    umax += extra
    if at(umax, False)["rho"] < ha:
        return None                 # the hang would reach into the arch above (caller decides)
    lo, hi = 0.0, umax
    u = 0.5 * umax
    for _ in range(200):
        r = at(u, False)
        f = r["rho"] - ha
        if abs(f) <= 1e-13 * (line.Lt + ha):
            break
        if f > 0.0:
            hi = u
        else:
            lo = u
        du = r["grho"][m]
        un = u - f / du if du > 0.0 else -1.0
        if hi - lo <= 1e-15 * umax:
            break
        u = un if lo < un < hi else 0.5 * (lo + hi)
    r = at(u, want)
    c = r["grho"][m]
    dd = [-r["grho"][i] / c for i in range(m)]
    r["d_ha"] = tuple(r[k][m] / c for k in ("gD", "gx", "gz", "gHA", "gVA"))
    for k in ("gD", "gx", "gz", "gHA", "gVA"):
        g = r[k]
        r[k] = [g[i] + g[m] * dd[i] for i in range(m)]
    return r


# --------------------------------------------------------------------------------------------
# the first arch's fairlead-side end as an unknown: arches whose fairlead forces are those of a
# friction-held tent (the fold between a tent over a buoy and an arch leaving at a clump)
# --------------------------------------------------------------------------------------------
def _fwd_fold(line, H, VB, sig, pieces=None):
    """Forward map with the fairlead-side end ``sig`` of the first arch met from the touchdown as
    a third unknown: ``(X, Z, rise, J, HA, VA, gHA, gVA, T1)``, gradients over ``(H, V_B, sig)``
    (``J`` 3x3, its last row the arch's rise). With fully mobilised friction a line whose
    fairlead forces leave the seabed tension running out before a buoy (so the map of ``fwd``
    stands a tent there) can also rest as an arch over the buoy whose end tension is positive:
    two equilibria with the same fairlead forces and different spans, which ``fwd`` (unknowns
    ``H, V_B``) cannot tell apart. ``None`` where the configuration does not exist (no touchdown
    seen from the fairlead, zero tension at ``sig``, no arch)."""
    n, w, L, P, t, ca, sa = line.n, line.w, line.L, line.P, line.t, line.ca, line.sa
    Vt, _ = line._virtual(VB)
    td = _touchdown_from_fairlead(line, H, Vt)
    if td is None:
        return None
    kind, k = td
    S = _prefix(line)
    Ht = H * t
    g1 = [0.0, 1.0, 0.0]
    susp = []
    if kind == "in":
        Ls = (Vt[k] - Ht) / w[k]
        gLs = [-t / w[k], 1.0 / w[k], 0.0]
        susp.append((k, Ls, gLs, Vt[k], g1))
        s_top, g_top = S[k + 1] - Ls, [-gLs[0], -gLs[1], 0.0]
        T, gT = H / ca, [1.0 / ca, 0.0, 0.0]
    else:
        Vab = Vt[k] + P[k]
        cbe = line.cbe
        T = H * ca + (Vab - P[k]) * sa - cbe * ca * (P[k] - (Vab - Ht))
        gT = [ca - cbe * sa, sa + cbe * ca, 0.0]
        s_top, g_top = S[k + 1], [0.0, 0.0, 0.0]
    for j in range(k + 1, n):
        susp.append((j, L[j], [0.0, 0.0, 0.0], Vt[j], g1))
    core = _first_buoyant(line, s_top)
    if core is None or not core < sig < s_top:
        return None
    flags: set = set()
    x, gx, z, gz = line._susp(H, [1.0, 0.0, 0.0], susp, None)
    want = pieces is not None
    r = _arch(line, sig, T, gT, s_top, g_top, flags, want)
    if r is None or r["rise"] == math.inf or flags:
        return None

    def red(g):                                  # s_hi is sig: fold the 4th entry into the 3rd
        return [g[0], g[1], g[2] + g[3]]
    for key in ("gD", "gT", "gx", "gz", "gVA", "gHa", "gT_lo", "grise", "gs_lo"):
        r[key] = red(r[key])
    T_lo, gT_lo = r["T_lo"], r["gT_lo"]
    if r["rest"] is not None and T_lo <= 0.0:
        if not line.held:
            return None
        T_lo, gT_lo = 0.0, [0.0, 0.0, 0.0]
    x += r["x"] + r["D"] * ca
    z += r["z"] + r["D"] * sa
    gx = [a + b + ca * c for a, b, c in zip(gx, r["gx"], r["gD"])]
    gz = [a + b + sa * c for a, b, c in zip(gz, r["gz"], r["gD"])]
    sp = []
    if want:
        if r["rest"] is not None:
            sp.append(("clump", r["rest"][0], r["rest"][1]))
        sp += r["arch_pieces"] + r["bed_pieces"][::-1]
        line._susp(H, [1.0, 0.0, 0.0], susp, sp)
    if r["clipped"]:                              # the arch reaches the anchor
        X, Z, J = x, z, [gx, gz]
        HA, VA, gHA, gVA = r["Ha"], r["VA"], r["gHa"], r["gVA"]
        line.arches, line.tents, line.arch_clipped = 1, 0, True
        if want:
            pieces.append(("anchor", HA, VA))
            pieces.extend(sp)
    else:
        X, Z, J, HA, VA, gHA, gVA = _bed_walk(line, T_lo, gT_lo, r["s_lo"], r["gs_lo"], x, gx, z, gz,
                                              sp, pieces, flags)
        if flags:
            return None
        line.arches += 1
        line.arch_clipped = False
    return X, Z, r["rise"], [J[0], J[1], r["grise"]], HA, VA, gHA, gVA, r["T"]


def _fold_starts(line, stalls):
    """Starting points ``(H, V_B, sig)`` for :func:`_fold_solution` from where Newton stalled:
    the lower end of the fairlead's seabed run (the tent's or the arch's fairlead-side end) of
    the configurations either side of the stall, and points between."""
    out = []
    for H, V in stalls:
        ends = []
        for f in (1.0 - 1e-7, 1.0 + 1e-7):
            pcs: list[Piece] = []
            try:
                line.fwd(H * f, V * f, pcs, set())
            except (NotCovered, ValueError, OverflowError, ZeroDivisionError):
                continue
            arcs, s = [], 0.0
            for p in pcs:
                arcs.append(s)
                if p[0] in ("susp", "vert", "bed", "pile", "heap"):
                    s += p[2]
            i = max((i for i, p in enumerate(pcs) if p[0] == "bed"), default=None)
            if i is None:
                continue
            while i > 0 and pcs[i - 1][0] == "bed":
                i -= 1
            ends.append(arcs[i])
        out += [(H, V, s) for s in ends]
        if len(ends) == 2 and ends[0] != ends[1]:
            a, b = sorted(ends)
            out += [(H, V, a + f * (b - a)) for f in (0.5, 0.1, 0.9, 0.02, 0.98)]
    return out


def _fold_solution(line: Line, X, Z, stalls):
    """Solve with the first arch's end as a third unknown (:func:`_fwd_fold`), from the points
    where the Newton of :func:`_susp_solution` stalled; ``None`` if that finds no equilibrium.
    Used only when that Newton fails (the configuration ``fwd`` cannot reach)."""
    Lt = line.Lt
    tol = 1e-12 * Lt

    def ev(H, V, s, pieces=None):
        try:
            line.arches = line.tents = 0
            out = _fwd_fold(line, H, V, s, pieces)
        except (NotCovered, ValueError, OverflowError, ZeroDivisionError):
            return None
        return out
    for H0, V0, s0 in _fold_starts(line, stalls):
        u = [math.log(H0), V0, s0]
        o = ev(H0, V0, s0)
        if o is None:
            continue
        res = [o[0] - X, o[1] - Z, o[2]]
        nrm = math.sqrt(sum(c * c for c in res))
        for _ in range(80):
            if nrm <= tol:
                break
            H = math.exp(u[0])
            J = [[row[0] * H, row[1], row[2]] for row in o[3]]
            try:
                d = _solve3(J, [-c for c in res])
            except ZeroDivisionError:
                break
            lim = max(-d[0] / 0.9, d[0] / 9.0, abs(d[1]) / (abs(u[1]) + H + 1.0), abs(d[2]) / (0.1 * Lt))
            if lim > 1.0:
                d = [c / lim for c in d]
            step = 1.0
            for _ in range(40):
                un = [u[0] + math.log1p(step * d[0]) if step * d[0] > -1.0 else u[0] - 50.0,
                      u[1] + step * d[1], u[2] + step * d[2]]
                on = ev(math.exp(un[0]), un[1], un[2])
                if on is not None:
                    rn = [on[0] - X, on[1] - Z, on[2]]
                    nn = math.sqrt(sum(c * c for c in rn))
                    if nn < nrm * (1.0 - 1e-4 * step) + tol:
                        u, o, res, nrm = un, on, rn, nn
                        break
                step *= 0.5
            else:
                break
        if nrm > 1e3 * tol:
            continue
        H, V, s = math.exp(u[0]), u[1], u[2]
        pieces: list[Piece] = []
        o = ev(H, V, s, pieces)
        if o is None or o[8] <= 0.0:
            continue
        J, gHA, gVA = o[3], o[6], o[7]
        inv = [_solve3(J, e) for e in ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0])]    # columns d/dX, d/dZ
        K = [[inv[0][0], inv[1][0]], [inv[0][1], inv[1][1]]]
        dA = [[sum(gHA[i] * inv[c][i] for i in range(3)) for c in range(2)],
              [sum(gVA[i] * inv[c][i] for i in range(3)) for c in range(2)]]
        grounded = sum(p[2] for p in pieces if p[0] in ("bed", "pile"))
        return Solution(H, V, o[4], o[5], K, grounded, branch_name(line, "touchdown"), pieces, 0, dA)
    return None


def _solve3(A, b):
    """``A x = b`` for 3x3 ``A`` (Cramer); raises ZeroDivisionError if singular."""
    def det(M):
        return (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1])
                - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
                + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]))
    d = det(A)
    if d == 0.0 or not math.isfinite(d):
        raise ZeroDivisionError("singular")
    out = []
    for c in range(3):
        M = [[b[i] if j == c else A[i][j] for j in range(3)] for i in range(3)]
        out.append(det(M) / d)
    return out


# --------------------------------------------------------------------------------------------
# slack line sliding toward the fairlead (friction below tan(slope)) with a buoyant element
# in its taut part: arches over it
# --------------------------------------------------------------------------------------------
def slide_lift(line, X, sB, VB, kvB, pB):
    """``slack, piled at the fairlead`` with buoyant elements: the taut part ``[0, x]`` (zero
    tension at ``x``, rising toward the anchor by ``w (|sin a| - cb cos a)`` per metre) marched
    from ``x`` toward the anchor, lifting an arch around each buoyant element in it
    (:func:`_bed_walk`); ``x`` is solved so the taut part with its arches reaches the foot of the
    fairlead's hang (``X`` from the anchor); the rest up to the foot is piled there, and each
    buoyant element in the pile stands over it as a vertical tent (zero tension at its feet, both
    legs down into the pile: :func:`slack_tents`).

    Where ``x`` may lie: below the anchor-side foot of every tent above it, and above the
    fairlead-side foot of each buoyant element's tent below it (there its arch, whose tension
    grows from 0 as ``x`` rises from that foot; at ``x`` inside a tent's legs neither holds). The
    extent is continuous over these intervals (the arch with zero tension is the tent, whose
    feet coincide) and grows with ``x``, so the interval is found from the extents at their ends.
    Raises :class:`NotCovered` where no ``x`` reaches ``X``."""
    tiny = 1e-15 * (abs(line.W) + sum(abs(p) for p in line.P) + 1.0)   # the tension starts at 0+
    core = _first_buoyant(line, sB)
    S = _prefix(line)
    if core is None:
        return None                              # the buoyant element hangs from the fairlead
    try:
        tents = slack_tents(line, 0.0, sB)       # (s_lo, s_hi, pieces, V on the anchor) from the anchor
        why = "and it would be a tent over the pile only closer to the anchor"
    except NotCovered as err:
        tents, why = None, f"and as a tent over the pile: {err}"
    pile = (f"{_buoyant_name(line, _buoyant_index(line))} would stand at the pile of a line sliding down "
            f"the slope (friction below tan(slope)): too little tension below it for an arch, {why}")

    def ext(x, pieces=None):
        flags: set = set()
        out = _bed_walk(line, tiny, [0.0], x, [1.0], 0.0, [0.0], 0.0, [0.0], [], pieces, flags)
        if flags:
            raise NotCovered(_flag_text(line, sorted(flags)))
        return out
    # intervals of x, each with the tents standing over the pile above it
    if tents is None:
        spans = [(core, sB, [])]
    else:
        feet = [0.0] + [b for _, b, _, _ in tents]
        spans = [(feet[k], tents[k][0] if k < len(tents) else sB, tents[k:]) for k in range(len(tents) + 1)]
        spans = [sp for sp in spans if sp[1] > sp[0]]
    for span in spans:
        try:
            Xhi = ext(span[1])[0]
        except NotCovered:
            continue
        if Xhi >= X:
            lo, hi, over = span
            break
    else:                                        # too short to slide: taut (Newton), or no slide
        if tents is None:                        # the reason to give if nothing else holds
            line.slide_refusal = pile
        return None
    x = 0.5 * (lo + hi)
    for _ in range(200):
        try:
            r = ext(x)
        except NotCovered:                       # no arch this close to the pile: x lies higher
            lo = x
            x = 0.5 * (lo + hi)
            continue
        f, df = r[0] - X, r[2][0][0]
        if abs(f) <= 1e-13 * line.Lt:
            break
        if f > 0.0:
            hi = x
        else:
            lo = x
        if hi - lo <= 1e-15 * line.Lt:
            break
        xn = x - f / df if df > 0.0 else -1.0
        x = xn if lo < xn < hi else 0.5 * (lo + hi)
    pieces: list[Piece] = []
    try:
        Xr, Zr, J, HA, VA, gHA, gVA = ext(x, pieces)
    except NotCovered:
        raise NotCovered(pile) from None
    if abs(Xr - X) > 1e-9 * line.Lt:
        raise NotCovered(pile)
    name = branch_name(line, "slack, piled at the fairlead") + (", tent over the pile" if over else "")
    top = x                                      # piled at the foot: the arc [x, sB], the tents
    for a, b, tp, _ in [*over, (sB, sB, [], 0.0)]:
        for j in range(line.n):
            c0, c1 = max(top, S[j]), min(S[j + 1], a)
            if c1 > c0:
                if line.w[j] < 0.0:
                    raise NotCovered(f"buoyant segment {j + 1} would rest in the pile at the foot of the "
                                     "fairlead's hang")     # pragma: no cover (tents take them)
                pieces.append(("pile", j, c1 - c0))
        pieces.extend(tp)
        top = b
    pieces += pB
    t = line.t
    dXdx = J[0][0]
    dA = [[gHA[0] / dXdx, 0.0], [gVA[0] / dXdx, 0.0]]
    grounded = sum(p[2] for p in pieces if p[0] in ("bed", "pile"))
    return Solution(0.0, VB, HA, VA, [[0.0, 0.0], [-t * kvB, kvB]], grounded, name, pieces, 0, dA)
