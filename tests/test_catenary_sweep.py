"""Seeded random sweep of valid lines over every branch: zero failures, geometric closure from the
returned end forces by independent quadrature, and a count per branch.

The closure check integrates dx/ds = H/T + H/EA, dz/ds = V/T + V/EA (suspended), the stretch
of the seabed pieces (tension changing by w (sin a + cb cos a) per metre) and the vertical hangs
(H = 0) by Gauss-Legendre quadrature from the returned fairlead forces down to the anchor, using
only the inputs, the returned forces and the returned grounded length; it must land on the
anchor within 1e-6 of the line length and reproduce the returned anchor force.

Sampled: single segments (chain- to rope-like, 10 % buoyant) and chain-rope-chain lines (half
with a clump weight at the lower connection); anchor on a flat seabed (with and without
friction), raised above it (U-shapes, with the clump weights: a clump may rest alone on the
seabed, a point contact), or on a seabed sloping
+-10 deg; fairlead heights from on the seabed to 90 % of the line length; spans from 0
(vertical) over slack to 0.2 % beyond the chord that the line reaches unstretched (taut).
"""

import collections
import math

import numpy as np
import pytest

from symmoor.catenary import CatenaryError, PointBody, solve_line

GL_T, GL_W = np.polynomial.legendre.leggauss(12)
GL_T, GL_W = (0.5 * (GL_T + 1.0)).tolist(), (0.5 * GL_W).tolist()
CLOSE = 1e-6


def _gl(f, a, b):
    return (b - a) * sum(wt * f(a + (b - a) * t) for t, wt in zip(GL_T, GL_W))


def _quad(f, a, b, s0=None, width=None):
    """Composite Gauss-Legendre on [a, b], split at ``s0`` (a kink or the peak of H/T; clamped to
    [a, b]) and graded geometrically toward it down to ``width`` (the peak's width H/|w|)."""
    if s0 is None:
        return _gl(f, a, b)
    s0 = min(max(s0, a), b)
    total = 0.0
    for d in (b - s0, a - s0):
        if d == 0.0:
            continue
        fr = [1.0]
        while width is not None and abs(d) * fr[-1] > 1e-3 * width and len(fr) < 60:
            fr.append(fr[-1] * 0.25)
        fr.append(0.0)
        for f1, f0 in zip(fr[:-1], fr[1:]):
            p, q = s0 + d * f0, s0 + d * f1
            total += _gl(f, min(p, q), max(p, q))
    return total


class _Walk:
    """March from the fairlead toward the anchor; x, z measured from the fairlead (negative)."""

    def __init__(self, L, w, EA, P):
        self.L, self.w, self.EA, self.P = L, w, EA, P
        self.x = self.z = 0.0
        self.j = len(L) - 1            # current segment
        self.left = L[-1]              # unstretched length left in it

    def next_segment(self, V):
        """Cross the connection below the current segment: returns V below the point body."""
        self.j -= 1
        self.left = self.L[self.j]
        return V - self.P[self.j]

    def hang(self, H, V, length):
        """Suspended piece of ``length`` (within the current segment) with V at its top."""
        w, EA = self.w[self.j], self.EA[self.j]

        def dx(s):
            v = V - w * s
            return H / math.hypot(H, v) + H / EA if H > 0 else 0.0

        def dz(s):
            v = V - w * s
            return (v / math.hypot(H, v) if H > 0 else math.copysign(1.0, v)) + v / EA

        s0 = V / w if w != 0.0 else None                 # where V = 0 (peak of H/T, fold)
        width = max(H, 1e-300) / abs(w) if w != 0.0 else None
        self.x -= _quad(dx, 0.0, length, s0, width)
        self.z -= _quad(dz, 0.0, length, s0, width)
        self.left -= length
        return V - w * length


def _implied(case, r):
    """Anchor position relative to the fairlead's (X, Z) and anchor force from the returned
    fairlead forces: (dX, dZ, H_A, V_A)."""
    L, w, EA, P, cb, ha, slope, X, Z = case
    a = math.radians(slope)
    ca, sa, t = math.cos(a), math.sin(a), math.tan(a)
    cbe = cb if ha == 0.0 else 0.0
    held = ca * cbe >= abs(sa)
    Lt = sum(L)
    H, V = r.H_fairlead, r.V_fairlead
    wk = _Walk(L, w, EA, P)
    if H == 0.0 and r.grounded_length == 0.0:           # vertical, no contact
        for j in range(len(L) - 1, -1, -1):
            V = wk.hang(0.0, V, L[j])
            if j:
                V = wk.next_segment(V)
        return X + wk.x, Z + wk.z, 0.0, V
    if H == 0.0:                                        # slack: vertical hang to the seabed
        hB = Z + ha - X * t
        while True:
            wj = w[wk.j]
            if wj > 0 and V <= wj * wk.left * (1 + 1e-12):
                wk.hang(0.0, V, V / wj)
                break
            V = wk.hang(0.0, V, wk.left)
            if V <= wk.P[wk.j - 1]:                     # a clump resting at the foot
                wk.next_segment(V)
                break
            V = wk.next_segment(V)
        foot = -wk.z                                    # height of the hang
        return 0.0, foot - hB, r.H_anchor, r.V_anchor   # heap: x closes within the lying length
    contact = r.grounded_length > 0.0 or r.branch == "U-shape"     # a clump alone may rest (point)
    if not contact:                                     # fully suspended
        for j in range(len(L) - 1, -1, -1):
            V = wk.hang(H, V, L[j])
            if j:
                V = wk.next_segment(V)
        return X + wk.x, Z + wk.z, H, V
    Ls = Lt - r.grounded_length                         # suspended length above the seabed part
    if ha > 0.0:                                        # U-shape or suspended: B part to the tangent
        Ls = None
    s_done = 0.0
    while True:
        wj = w[wk.j]
        g = V - H * t
        if Ls is None:
            if contact and wj > 0 and g <= wj * wk.left and g >= 0:
                V = wk.hang(H, V, g / wj)
                s_done += g / wj
                break
        elif Ls - s_done <= wk.left * (1 + 1e-15):
            V = wk.hang(H, V, Ls - s_done)
            s_done = Ls
            break
        if wk.j == 0:
            V = wk.hang(H, V, wk.left)
            return X + wk.x, Z + wk.z, H, V             # fully suspended
        s_done += wk.left
        V = wk.hang(H, V, wk.left)
        if Ls is None and contact and V - H * t > 0 and V - H * t - wk.P[wk.j - 1] <= 0:
            break                                       # touchdown at a clump (U side)
        if Ls is not None and abs(Ls - s_done) <= 1e-9 * Lt:
            break                                       # touchdown at a connection
        V = wk.next_segment(V)
    # seabed: force balance at the touchdown (tangent, or a clump resting on the seabed)
    g = V - H * t
    if wk.left <= 1e-9 * Lt and wk.j > 0 and g > 1e-9 * abs(V) + 1e-9:
        Pk = wk.P[wk.j - 1]
        T = H * ca + (V - Pk) * sa - cbe * ca * (Pk - g)
        wk.next_segment(V)
    else:
        T = math.hypot(H, V)
        if wk.left <= 1e-9 * Lt and wk.j > 0:
            T -= wk.P[wk.j - 1] * (sa + cbe * ca)
            wk.next_segment(V)
    lying = r.grounded_length
    D = 0.0
    while lying > 1e-12 * Lt:
        l = min(lying, wk.left)
        wj, EAj = w[wk.j], EA[wk.j]
        rate = wj * (sa + cbe * ca)
        T0 = T

        def ext(u, T0=T0, rate=rate, EAj=EAj):
            Tu = T0 - rate * u
            if Tu <= 0.0:
                return 1.0 if held else 0.0
            return 1.0 + Tu / EAj

        D += _quad(ext, 0.0, l, T0 / rate if rate > 0.0 and T0 < rate * l else None)
        T = max(T0 - rate * l, 0.0)
        lying -= l
        wk.left -= l
        if lying > 1e-12 * Lt and wk.left <= 1e-12 * Lt:
            Pk = wk.P[wk.j - 1]
            T = max(T - Pk * (sa + cbe * ca), 0.0)
            wk.next_segment(0.0)
    wk.x -= D * ca
    wk.z -= D * sa
    if ha == 0.0:
        return X + wk.x, Z + wk.z, T * ca, T * sa
    # anchor-side hanging piece: leaves the seabed with H_A = T cos(a); a clump at the lift-off
    # may rest partly on the seabed, so its top V is taken from the returned anchor force
    HA = T * ca
    if wk.left <= 1e-12 * Lt and wk.j > 0:
        wk.next_segment(0.0)
    below = sum(w[i] * L[i] for i in range(wk.j)) + w[wk.j] * wk.left + sum(P[i] for i in range(wk.j))
    VA = r.V_anchor + below
    while True:
        VA = wk.hang(HA, VA, wk.left)
        if wk.j == 0:
            break
        VA = wk.next_segment(VA)
    return X + wk.x, Z + wk.z, HA, VA


def _cases(rng, n1, n3):
    out = []
    for k in range(n1 + n3):
        three = k >= n1
        Lt = rng.uniform(100.0, 3000.0)
        kind = rng.integers(0, 10)
        P = []
        if not three:
            L = [Lt]
            w = [rng.uniform(-400.0, -20.0)] if kind == 0 else [rng.uniform(50.0, 3000.0)]
            EA = [rng.uniform(5e7, 2e9)]
        else:
            L = [0.25 * Lt, 0.55 * Lt, 0.2 * Lt]
            wc = rng.uniform(500.0, 3000.0)
            w = [wc, rng.uniform(0.0, 300.0), wc]
            EA = [rng.uniform(5e8, 2e9), rng.uniform(5e7, 5e8), rng.uniform(5e8, 2e9)]
            P = [rng.uniform(0.0, 0.2) * wc * Lt if rng.random() < 0.5 else 0.0, 0.0]
        ha = slope = cb = 0.0
        if kind in (1, 2):                               # anchor above a flat seabed
            ha = rng.uniform(0.0, 0.3) * Lt
        elif kind in (3, 4):                             # sloped seabed, anchor on it
            slope = rng.uniform(-10.0, 10.0)
            cb = float(rng.choice([0.0, 0.3, 1.0]))
        elif kind in (5, 6):
            cb = float(rng.choice([0.3, 1.0]))
        buoyant = w[0] < 0
        hB = (rng.uniform(0.02, 0.9) if rng.random() < 0.9 else rng.uniform(0.0, 1e-3)) * Lt
        if buoyant and ha == 0.0:
            hB = rng.uniform(0.05, 0.95) * Lt
        u = rng.uniform(0.0, 1.0) if rng.random() < 0.6 else rng.uniform(0.97, 1.0)
        Xmax = math.sqrt(max(Lt * Lt - (hB - ha) ** 2, 0.0)) * 1.002
        X = u * Xmax
        if rng.random() < 0.02:
            X = 0.0
        elif rng.random() < 0.02 and not buoyant:        # fairlead on the seabed
            hB = 0.0
            X = rng.uniform(0.2, 1.002) * math.sqrt(max(Lt * Lt - ha * ha, 0.0))
        Z = hB - ha + X * math.tan(math.radians(slope))
        out.append((L, w, EA, P, cb, ha, slope, X, Z))
    return out


def _items(L, w, EA, P):
    items = []
    for i in range(len(L)):
        items.append({"length": L[i], "w": w[i], "EA": EA[i]})
        if i < len(P) and P[i]:
            items.append(PointBody(P[i]))
    return items


def test_random_sweep_every_branch():
    rng = np.random.default_rng(20260611)
    cases = _cases(rng, 10000, 2000)
    counts = collections.Counter()
    worst = 0.0
    worstA = 0.0
    failures = []
    for case in cases:
        L, w, EA, P, cb, ha, slope, X, Z = case
        try:
            r = solve_line(_items(L, w, EA, P), X, Z, cb, anchor_height=ha, seabed_slope_deg=slope,
                           n_points=2)
        except CatenaryError as err:
            failures.append((case, str(err)))
            continue
        counts[(len(L), r.branch)] += 1
        dX, dZ, HA, VA = _implied(case, r)
        Lt = sum(L)
        worst = max(worst, math.hypot(dX, dZ) / Lt)
        T = math.hypot(r.H_fairlead, r.V_fairlead) + abs(sum(a * b for a, b in zip(w, L))) + 1.0
        worstA = max(worstA, math.hypot(HA - r.H_anchor, VA - r.V_anchor) / T)
        assert np.all(np.isfinite(r.stiffness))
    print("\nbranch counts (segments, branch):")
    for k, v in sorted(counts.items()):
        print(f"  {k[0]} segment(s)  {k[1]:32s} {v}")
    print(f"largest closure error {worst:.2e} of the line length; anchor force {worstA:.2e} of T")
    assert not failures, f"{len(failures)} failures, first: {failures[0]}"
    assert worst < CLOSE and worstA < CLOSE
    assert sum(counts.values()) == 12000
    for b in ("suspended", "touchdown", "touchdown, anchor slack", "U-shape", "slack", "vertical",
              "touchdown, piled at the anchor", "slack, piled at the fairlead", "seabed", "seabed-slack"):
        assert counts[(1, b)] + counts[(3, b)] >= 5, b


# ------------------------------------------------------------------------------------------------
# lines with a buoy or a buoyant segment, anchor on the seabed: arches between contact stretches
# (lazy waves touching down twice, a buoy lifting the lying part), tents of slack lines
# ------------------------------------------------------------------------------------------------
def _lift_cases(rng, n):
    out = []
    for k in range(n):
        Lt = rng.uniform(200.0, 2000.0)
        wc = rng.uniform(300.0, 3000.0)
        EAc = rng.uniform(5e8, 2e9)
        if k % 3 != 1:                                    # lazy wave: chain / buoyant / chain
            f1, fb = rng.uniform(0.2, 0.5), rng.uniform(0.05, 0.25)
            if k % 3 == 2:                                # short anchor chain: arch from the anchor
                f1 = rng.uniform(0.01, 0.06)
            L = [f1 * Lt, fb * Lt, (1.0 - f1 - fb) * Lt]
            w = [wc, -rng.uniform(0.2, 1.5) * wc, wc * rng.uniform(0.5, 1.5)]
            EA = [EAc, rng.uniform(1e8, 5e8), EAc]
            P = [0.0, 0.0]
        else:                                             # chain / buoy / chain
            f1 = rng.uniform(0.2, 0.7)
            L = [f1 * Lt, (1.0 - f1) * Lt]
            w = [wc, wc * rng.uniform(0.5, 1.5)]
            EA = [EAc, EAc]
            P = [-rng.uniform(0.02, 0.3) * wc * Lt]
        slope = cb = 0.0
        kind = rng.integers(0, 3)
        if kind == 1:
            cb = float(rng.choice([0.3, 1.0]))
        elif kind == 2:                                   # sloped seabed that holds the line
            slope, cb = rng.uniform(-5.0, 5.0), float(rng.choice([0.3, 1.0]))
        # the fairlead's slack hang and the tent's leg stay within the top chain (a buoyant
        # element reaching into the fairlead's vertical hang, H = 0, is refused: not sampled)
        lift = -(P[0] if P[0] else w[1] * L[1])
        room = max(L[-1] - lift / w[-1], 0.05 * L[-1])
        hB = rng.uniform(0.05, 0.9) * room if rng.random() < 0.95 else 0.0
        u = rng.uniform(0.3, 1.0) if rng.random() < 0.7 else rng.uniform(0.95, 1.0)
        X = u * math.sqrt(max(Lt * Lt - hB * hB, 0.0))
        Z = hB + X * math.tan(math.radians(slope))
        out.append((L, w, EA, P, cb, 0.0, slope, X, Z))
    return out


def _lin_int(f, a, b):
    return _gl(f, a, b) if b > a else 0.0


class _Arc:
    """The line by unstretched arc length from the anchor (test's own bookkeeping)."""

    def __init__(self, L, w, EA, P):
        self.L, self.w, self.EA, self.P = L, w, EA, P
        self.held = True            # zero-tension seabed parts stay put (else: piled, no extent)
        self.S = [0.0]
        for v in L:
            self.S.append(self.S[-1] + v)

    def pieces(self, a, b):
        """(segment, lo, hi, point body at lo inside (a, b))"""
        out = []
        for j in range(len(self.L)):
            lo, hi = max(a, self.S[j]), min(b, self.S[j + 1])
            if hi > lo:
                out.append((j, lo, hi, self.P[j - 1] if self.S[j] > a else 0.0))
        return out

    def net(self, a, b):
        """Net weight of [a, b], a point body at a included."""
        return sum(self.w[j] * (hi - lo) for j, lo, hi, p in self.pieces(a, b)) + \
            sum(self.P[j - 1] for j in range(1, len(self.L)) if a <= self.S[j] < b)

    def buoyant_top(self, s):
        for j in range(len(self.L) - 1, -1, -1):
            if self.S[j] >= s:
                continue
            if self.w[j] < 0.0:
                return min(self.S[j + 1], s)
            if j and self.P[j - 1] < 0.0:
                return self.S[j]
        return None

    def lift_off(self, s_hi):
        """Arc where the net weight of [s, s_hi] returns to zero below the buoyant element, or
        (0, N) with N < 0 the net weight of [0, s_hi] (arch from the anchor); None: no arch."""
        seen = False
        for j, lo, hi, p in reversed(self.pieces(0.0, s_hi)):
            Nt = self.net(hi, s_hi)
            Nb = Nt + self.w[j] * (hi - lo)
            seen = seen or Nb < 0.0
            if seen and Nt < 0.0 <= Nb:
                return hi + Nt / self.w[j], 0.0
            if seen and Nb < 0.0 <= Nb + p:         # at a clump: it carries -Nb, rests Nb + p
                return lo, Nb, Nb + p
            seen = seen or Nb + p < 0.0
        N = self.net(0.0, s_hi)
        return (0.0, N) if seen and N < 0.0 else None

    def tent(self, core, top, t):
        """The test's vertical tent (H = 0) over the buoyant element whose top is ``core``, its
        fairlead-side foot below ``top``: brentq on the height of that foot above the anchor-side
        one (net weight zero between them). Where that height jumps at a clump weight (carried
        just above it, lying just below) the fairlead-side leg ends at the clump: brentq on the
        anchor-side foot for equal heights, the leg carrying q = -(net weight of the tent) of the
        clump. Returns (s_lo, s_hi, uplift on the anchor, resting part of a clump at s_hi)."""
        from scipy.optimize import brentq
        Lt = self.S[-1]

        def height(s):
            lo = self.lift_off(s)
            return -1.0 if lo is None else self.suspended(0.0, -lo[1], lo[0], s, t)[1]
        s_hi = brentq(height, core + 1e-9 * Lt, top, xtol=1e-13 * Lt)
        lo = self.lift_off(s_hi)
        if lo is not None and abs(height(s_hi)) <= 1e-9 * Lt:
            return lo[0], s_hi, (-lo[1] if lo[1] < 0.0 and len(lo) == 2 else 0.0), None
        c = min(range(1, len(self.L)), key=lambda j: abs(self.S[j] - s_hi))
        assert abs(self.S[c] - s_hi) <= 1e-9 * Lt and self.P[c - 1] > 0.0, "a jump not at a clump"
        Sc, Pc = self.S[c], self.P[c - 1]
        j = next(i for i in range(len(self.L)) if self.S[i] < core <= self.S[i + 1])
        bottom = (self.S[j] if self.w[j] < 0.0 else core) - 1e-9 * Lt
        a = brentq(lambda s: self.net(s, Sc), 0.0, bottom, xtol=1e-14 * Lt) if self.net(0.0, Sc) > 0.0 else 0.0
        s_lo = brentq(lambda s: self.suspended(0.0, 0.0, s, Sc, t)[1], a, bottom, xtol=1e-14 * Lt)
        q = -self.net(s_lo, Sc)
        assert -1e-9 * Pc <= q <= Pc * (1.0 + 1e-9), (q, Pc)
        return s_lo, Sc, 0.0, Pc - q

    def suspended(self, H, V0, a, b, t):
        """(x, z) extent of the suspended arc [a, b] with horizontal tension H, V0 at a
        (H = 0: vertical, height only, signed by V)."""
        x = z = 0.0
        V = V0
        for j, lo, hi, p in self.pieces(a, b):
            if lo > a:
                V += p
            w, EA = self.w[j], self.EA[j]

            def dx(s, V=V, w=w, EA=EA):
                v = V + w * s
                return H / math.hypot(H, v) + H / EA if H > 0.0 else 0.0

            def dz(s, V=V, w=w, EA=EA):
                v = V + w * s
                return (v / math.hypot(H, v) if H > 0.0 else math.copysign(1.0, v)) + v / EA

            s0 = -V / w if w != 0.0 else None
            width = max(H, 1e-300) / abs(w) if w != 0.0 else None
            x += _quad(dx, 0.0, hi - lo, s0, width)
            z += _quad(dz, 0.0, hi - lo, s0, width)
            V += w * (hi - lo)
        return x, z

    def bed(self, T, a, b, rate):
        """Along-seabed extent of [a, b] with tension T at b falling by rate(j) per metre toward
        a (zero tension: unstretched), and the tension at a."""
        D = 0.0
        for j, lo, hi, p in reversed(self.pieces(a, b)):
            r = rate(j)
            l = hi - lo
            u = min(l, T / r) if r > 0.0 else l          # stretched length
            # zero tension beyond u: lies straight where friction holds it, else slid and piled
            D += (l if self.held else u) + _lin_int(lambda s, T=T, r=r: max(T - r * s, 0.0), 0.0, u) / self.EA[j]
            T = max(T - r * l - p * r / self.w[j], 0.0)  # a lying clump at lo: P (sin a + cb cos a)
        return D, T


def _implied_lifted(case, r, root=None, start=None):
    """Closure of an arch/tent configuration from the returned fairlead forces: the test shoots
    for each arch's ends (net weight zero, chord along the seabed) by brentq on its own
    quadrature; returns (dX, dZ, H_A, V_A, grounded).

    ``root`` (an index): at the first buoyant element take the ``root``-th arch with positive end
    tension (roots of the rise found on a grid) even where the tension would run out before the
    buoyant element. With fully mobilised friction the same fairlead forces can hold a tent and
    up to two such arches (the fold between a friction-held tent and an arch leaving at a clump,
    docs/catenary.md); :func:`_closure_lifted` tries each."""
    from scipy.optimize import brentq
    L, w, EA, P, cb, ha, slope, X, Z = case
    a = math.radians(slope)
    ca, sa, t = math.cos(a), math.sin(a), math.tan(a)
    ln = _Arc(L, w, EA, P)
    ln.held = cb * ca >= abs(sa)
    Lt = ln.S[-1]
    H, V = r.H_fairlead, r.V_fairlead
    rate = lambda j: w[j] * (sa + cb * ca)          # noqa: E731
    extra = 0.0                     # resting part of a clump at `cur` the anchor's hang may carry
    td_rest = None                  # (connection, resting part) of a touchdown at a clump
    if start is not None:                           # (arc, tension, x, z) where the walk starts
        cur, T, x, z = start
    elif r.branch.startswith("slack, piled at the fairlead"):
        return _implied_slide(case, r, ln)
    elif r.branch.startswith("seabed"):
        cur, T, x, z = Lt, math.hypot(H, V), 0.0, 0.0
    else:                                           # hang from the fairlead to the tangent point
        cands, VV = [], V                           # (V = H tan a; the one on the seabed, below)
        for j in range(len(L) - 1, -1, -1):         # (arc, V there, seabed tension, clump rest)
            g = VV - H * t
            if w[j] > 0.0 and (0.0 <= g or not ha) and g <= w[j] * L[j]:
                cands.append((ln.S[j + 1] - g / w[j], H * t, H / ca, 0.0))
                if not ha:
                    break
            VV -= w[j] * L[j]
            if j and not ha and P[j - 1] > 0.0 and VV - P[j - 1] < H * t <= VV:
                # touchdown at a clump (anchor on the seabed): the clump rests with
                # R = P - (V - H tan a); along the seabed T = H cos a + (V - P) sin a - cb cos a R
                R = P[j - 1] - (VV - H * t)
                cands.append((ln.S[j], VV, H * ca + (VV - P[j - 1]) * sa - cb * ca * R, 0.0))
                td_rest = (j, R)
                break
            if j and ha and P[j - 1] > 0.0 and VV - P[j - 1] < H * t <= VV:
                # down onto a clump with a kink (raised anchor): the line below would lie with
                # the tension from the balance along the seabed; P - (V - H tan a) rests on it
                cands.append((ln.S[j], VV, H * ca + (VV - P[j - 1]) * sa, P[j - 1] - (VV - H * t)))
            VV -= P[j - 1] if j else 0.0
        hB = Z + ha - X * t                         # the fairlead's height above the seabed

        def off(c):
            xc, zc = ln.suspended(H, c[1], c[0], Lt, t)
            return abs(zc - t * xc - hB)
        cur, V0, T, extra = min(cands, key=off) if cands else (Lt, H * t, H / ca, 0.0)
        x, z = ln.suspended(H, V0, cur, Lt, t)
    grounded = 0.0

    def u_hang(T, cur, extra, want=False):
        """The raised anchor's hang below `cur` (seabed tension T there): brentq on the weight u
        it carries, its lift-off tangential inside a lying segment or with a kink at a clump
        (carrying q of it; at `cur` q of its resting part `extra`). None: it cannot reach."""
        spans, u = [], 0.0
        for j, lo, hi, p in ln.pieces(0.0, cur):
            if p > 0.0:
                spans.append((u, u + p, "clump", lo, p))
                u += p
            spans.append((u, u + w[j] * (hi - lo), "seg", lo, w[j]))
            u += w[j] * (hi - lo)
        if extra > 0.0:
            spans.append((u, u + extra, "top", cur, extra))
            u += extra

        def at(uu):
            u0, u1, kind, lo, c = next((sp for sp in spans if sp[0] <= uu <= sp[1]), spans[-1])
            if kind == "seg":
                s_a = lo + (uu - u0) / c
                d, Tb = ln.bed(T, s_a, cur, rate)
            elif kind == "clump":               # a lying clump below: p - q of it rests
                s_a = lo
                d, Tb = ln.bed(T, s_a, cur, rate)
                Tb -= (c - (uu - u0)) * sa
            else:
                s_a, d, Tb = cur, 0.0, T + (uu - u0) * sa
            Ha = Tb * ca
            xh, zh = ln.suspended(Ha, Ha * t - uu, 0.0, s_a, t)
            return t * xh - zh - ha, Ha, Ha * t - uu, xh, zh, d, s_a
        if at(u)[0] < 0.0:
            return None
        if not want:
            return True
        uu = brentq(lambda v: at(v)[0], 0.0, u, xtol=1e-15 * u)
        return at(uu)[1:]
    D = 0.0
    while True:
        core = ln.buoyant_top(cur)
        def hang(s, T=T, cur=cur):
            # the raised anchor hangs to s: height of the anchor above the seabed there - h_a
            Ha = ln.bed(T, s, cur, rate)[1] * ca
            xh, zh = ln.suspended(Ha, Ha * t - ln.net(0.0, s), 0.0, s, t)
            return t * xh - zh - ha, Ha, xh, zh
        if core is None and ha > 0.0:             # U-shape: the raised anchor hangs to a lift-off
            Ha, VA, xh, zh, d, s_a = u_hang(T, cur, extra, True)
            D += d
            grounded += cur - s_a
            return X - x - xh - D * ca, Z - z - zh - D * sa, Ha, VA, grounded
        if core is None:
            d, T = ln.bed(T, 0.0, cur, rate)
            D += d
            grounded += cur
            return X - x - D * ca, Z - z - D * sa, T * ca, T * sa, grounded
        d0, Tc = ln.bed(T, core, cur, rate)

        if Tc <= 0.0 and root is None:
            s_lo, s_hi, VA, R = ln.tent(core, cur, t)
            d, T1 = ln.bed(T, s_hi, cur, rate)
            if R is not None and T1 <= R * (sa + cb * ca):
                T1 = 0.0                            # the clump at the tent's foot holds it
        if Tc <= 0.0 and root is None and T1 <= 0.0:    # a tent in the zero-tension part (H = 0)
            D += d
            grounded += cur - s_hi
            if VA > 0.0:                            # standing on the anchor: lifts it
                return X - x - D * ca, Z - z - D * sa, 0.0, VA, grounded
            cur, T = s_lo, 0.0
            continue

        def rise(s, T=T, cur=cur):
            d, Th = ln.bed(T, s, cur, rate)
            lo = ln.lift_off(s)
            if Th <= 0.0:
                return 1.0
            if lo is None:
                return -1.0
            Ha = Th * ca
            xa, za = ln.suspended(Ha, Ha * t - lo[1], lo[0], s, t)
            return za - t * xa
        try:
            if root is not None:                    # the root-th arch with positive end tension
                # arches with a small end tension end just above where it runs out (s0):
                # a grid dense there (geometric in s - s0) and linear over the rest
                s0 = brentq(lambda v, T=T, cur=cur: ln.bed(T, v, cur, rate)[1] - 1e-300, core, cur) \
                    if Tc <= 0.0 else core
                key = (tuple(L), tuple(P), slope, cb, cur, T)
                if key not in _BRACKETS:            # (the same walk for each root: scan once)
                    grid = np.unique(np.concatenate([np.linspace(core, cur, 801)[1:-1],
                                                     s0 + np.geomspace(1e-12 * Lt, cur - s0, 801)[:-1]]))
                    g = [rise(v) if ln.bed(T, v, cur, rate)[1] > 0.0 else None for v in grid]
                    _BRACKETS[key] = [(a, b) for a, b, fa, fb in zip(grid, grid[1:], g, g[1:])
                                      if fa is not None and fb is not None and fa * fb < 0.0]
                brk = _BRACKETS[key]
                if root >= len(brk):
                    raise ValueError("no such arch")
                s_hi = brentq(rise, *brk[root], xtol=1e-14 * Lt)
                root = None
            elif td_rest is not None and abs(ln.S[td_rest[0]] - cur) <= 1e-12 * Lt and \
                    rise(core + 1e-9 * Lt) * rise(cur) > 0.0:
                # the arch ends at the fairlead's touchdown clump: R0 of it rests with no arch,
                # the seabed tension below it with none carried T (Ta = T + R0 k above it)
                c, R0 = td_rest
                s_lo, Ha = _arch_at_clump(ln, c, core, T + R0 * (sa + cb * ca), sa + cb * ca, ca, t, R0)
                xa, za = ln.suspended(Ha, Ha * t, s_lo, cur, t)
                x += xa
                z += za
                cur, T, extra, td_rest = s_lo, Ha / ca, 0.0, None
                continue
            else:
                s_hi = brentq(rise, core + 1e-9 * Lt, cur, xtol=1e-14 * Lt)
            if abs(rise(s_hi)) > 1e-9 * Lt:         # the rise jumps at a clump: the arch ends there
                c = min(range(1, len(L)), key=lambda j: abs(ln.S[j] - s_hi))
                assert abs(ln.S[c] - s_hi) <= 1e-9 * Lt and P[c - 1] > 0.0, "a jump not at a clump"
                d, Ta = ln.bed(T, ln.S[c], cur, rate)           # the seabed tension above the clump
                s_lo, Ha = _arch_at_clump(ln, c, core, Ta, sa + cb * ca, ca, t)
                xa, za = ln.suspended(Ha, Ha * t, s_lo, ln.S[c], t)
                D += d
                grounded += cur - ln.S[c]
                x += xa
                z += za
                cur, T, extra = s_lo, Ha / ca, 0.0
                continue
            d, Th = ln.bed(T, s_hi, cur, rate)
            s_lo, N0, *rest = ln.lift_off(s_hi)
            # a clump at the lift-off: its resting part loads the seabed below (cb = 0 if raised)
            Tlo = max(Th - rest[0] * (sa + cb * ca), 0.0) if rest else Th
            # (the anchor's hang may come down onto a clump the arch leaves at, carrying part
            # of its resting weight)
            merged = ha > 0.0 and ((N0 < 0.0 and not rest) or (ln.buoyant_top(s_lo) is None and
                                                                u_hang(Tlo, s_lo, rest[0] if rest else 0.0) is None))
        except ValueError:
            merged = ha > 0.0
            if not merged or root is not None:
                raise
        if merged:          # the raised anchor's hang takes in the arch: one piece from the anchor
            s_hi = brentq(lambda s: hang(s)[0], core + 1e-9 * Lt, cur, xtol=1e-14 * Lt)
            d = ln.bed(T, s_hi, cur, rate)[0]
            _, Ha, xh, zh = hang(s_hi)
            D += d
            grounded += cur - s_hi
            return (X - x - xh - D * ca, Z - z - zh - D * sa, Ha, Ha * t - ln.net(0.0, s_hi),
                    grounded)
        Ha = Th * ca
        xa, za = ln.suspended(Ha, Ha * t - N0, s_lo, s_hi, t)
        D += d
        grounded += cur - s_hi
        x += xa
        z += za
        if N0 < 0.0 and not rest:                   # the arch reaches the anchor
            return X - x - D * ca, Z - z - D * sa, Ha, Ha * t - N0, grounded
        cur, T, extra = s_lo, Tlo, rest[0] if rest else 0.0


def _arch_at_clump(ln, c, core, Ta, k, ca, t, Pc=None):
    """The test's arch over the buoyant element below ``core`` ending at the clump at connection
    ``c`` with a kink, the seabed tension ``Ta`` just above the clump: the clump rests with
    R = P + N (N < 0 the arch's net weight), the balance along the seabed at the clump gives the
    arch's H_a / cos a = Ta - R k (k = sin a + cb cos a: the resting part's share of the slope
    weight and its friction), the arch leaves the seabed tangentially at s_lo where its chord
    lies along the seabed: brentq on s_lo (``Pc``: the clump's part that rests with no arch, its
    weight unless the fairlead's hang touches down on it). Returns (s_lo, H_a)."""
    from scipy.optimize import brentq
    Lt = ln.S[-1]
    Sc, Pc = ln.S[c], ln.P[c - 1] if Pc is None else Pc
    j = next(i for i in range(len(ln.L)) if ln.S[i] < core <= ln.S[i + 1])
    bottom = (ln.S[j] if ln.w[j] < 0.0 else core) - 1e-9 * Lt

    def rise(s):
        Ha = ca * (Ta - (Pc + ln.net(s, Sc)) * k)
        xa, za = ln.suspended(Ha, Ha * t, s, Sc, t)
        return za - t * xa
    a = brentq(lambda s: ln.net(s, Sc), 0.0, bottom, xtol=1e-14 * Lt) \
        if ln.net(0.0, Sc) > 0.0 else 0.0                                          # R = P or the anchor
    if Ta < (Pc + ln.net(a, Sc)) * k:    # R would take all the tension above: from H_a = 0 (a tent)
        a = brentq(lambda s: Ta - (Pc + ln.net(s, Sc)) * k, a, bottom, xtol=1e-14 * Lt)
    b = brentq(lambda s: ln.net(s, Sc) + Pc, a, bottom, xtol=1e-14 * Lt) \
        if ln.net(bottom, Sc) + Pc < 0.0 else bottom                             # R = 0
    s_lo = brentq(rise, a, b, xtol=1e-14 * Lt)
    Ha = ca * (Ta - (Pc + ln.net(s_lo, Sc)) * k)
    assert Ha > 0.0 and 0.0 <= Pc + ln.net(s_lo, Sc) <= Pc
    return s_lo, Ha


FOLDS: list = []          # cases closed through the fold's arches (_closure_lifted)
_BRACKETS: dict = {}      # root brackets of the fold's arch closure per walk state


def _implied_slide(case, r, ln):
    """A slack line sliding toward the fairlead with arches in its taut part: the test's vertical
    hang from the fairlead to its foot (arc sB), then its own 1-D solve for the arc x where the
    taut part starts (zero tension, rising toward the anchor; [x, sB] piled at the foot): the walk
    from x to the anchor must reach the foot's distance X. Returns the walk's (dX, dZ, H_A, V_A,
    grounded) at that x (dX = 0 by construction; dZ, the anchor force and the grounded length
    are the checks)."""
    from scipy.optimize import brentq
    L, w, EA, P, cb, ha, slope, X, Z = case
    t = math.tan(math.radians(slope))
    Lt = ln.S[-1]
    V, sB = r.V_fairlead, Lt                        # vertical hang: V falls to 0 at the foot
    for j in range(len(L) - 1, -1, -1):
        if V <= w[j] * L[j]:
            sB = ln.S[j] + L[j] - V / w[j]
            break
        V -= w[j] * L[j] + (P[j - 1] if j else 0.0)
    zB = ln.suspended(0.0, 0.0, sB, Lt, t)[1]       # the hang's height

    def f(x):
        return _implied_lifted(case, r, start=(x, 1e-300, 0.0, zB))[0]

    # each buoyant element's tent in the pile (zero tension at its feet), from the top: the taut
    # part may also start below a tent, which then stands over the pile at the foot
    tents, cur = [], sB
    while (core := ln.buoyant_top(cur)) is not None:
        s_lo, s_hi, _, _ = ln.tent(core, cur, t)      # (also a tent ending at a clump)
        tents.append((s_lo, s_hi))
        cur = tents[-1][0]
    # f falls with x: the gap below the lowest tent whose top end overshoots holds the root
    for k in range(len(tents), 0, -1):              # x below tent k - 1 (it stands over the pile)
        top, bottom = tents[k - 1][0], tents[k][1] if k < len(tents) else 0.0
        if f(top) <= 0.0:
            br = (top, bottom)
            break
    else:                                           # x above the top tent: arches below it, the
        k, bottom = 0, tents[0][1] if tents else ln.buoyant_top(sB)   # end tension growing from 0
        vals = []                                   # at the tent's foot (a grid dense there)
        for x in np.unique(np.concatenate([np.linspace(bottom, sB, 41), bottom + (sB - bottom) *
                                           np.geomspace(1e-12, 1.0, 41)]))[::-1][:-1]:
            try:
                vals.append((x, f(x)))
            except ValueError:
                break
            if len(vals) > 1 and vals[-1][1] * vals[-2][1] <= 0.0:
                break
        br = next((a, b) for (a, fa), (b, fb) in zip(vals, vals[1:]) if fa * fb <= 0.0)
    x = brentq(f, br[1], br[0], xtol=1e-14 * Lt)
    dX, dZ, HA, VA, g = _implied_lifted(case, r, start=(x, 1e-300, 0.0, zB))
    return dX, dZ, HA, VA, g + sB - x - sum(b - a for a, b in tents[:k])


def _closure_lifted(case, r):
    """:func:`_implied_lifted`; where that walk does not close on an arch (the solver's state is
    one of the fold's arches that share the fairlead forces of a tent), the walk through each arch
    with positive end tension at the first buoyant element: the one that closes best."""
    out = _implied_lifted(case, r)
    Lt = sum(case[0])
    if math.hypot(out[0], out[1]) <= CLOSE * Lt or "tent" in r.branch:
        return out
    FOLDS.append(case)
    _BRACKETS.clear()
    for k in range(3):
        try:
            o = _implied_lifted(case, r, root=k)
        except ValueError:
            break
        if math.hypot(o[0], o[1]) < math.hypot(out[0], out[1]):
            out = o
    return out


def _slack_tents(case, r):
    """A slack line (H = 0, anchor on the seabed) with tents: the test's vertical hang from the
    fairlead to its foot, then each tent below it by :meth:`_Arc.tent`: the lying length
    (between the feet, tents excluded) and the uplift on the anchor."""
    L, w, EA, P, cb, ha, slope, X, Z = case
    t = math.tan(math.radians(slope))
    ln = _Arc(L, w, EA, P)
    V, cur = r.V_fairlead, None
    for j in range(len(L) - 1, -1, -1):
        if w[j] > 0.0 and V <= w[j] * L[j]:
            cur = ln.S[j] + L[j] - V / w[j]
            break
        V -= w[j] * L[j]
        if V <= P[j - 1]:                           # a clump resting at the foot
            cur = ln.S[j]
            break
        V -= P[j - 1]
    lying, VA = cur, 0.0
    while (core := ln.buoyant_top(cur)) is not None:
        s_lo, s_hi, VA, _ = ln.tent(core, cur, t)
        lying -= s_hi - s_lo
        if VA > 0.0:
            break
        cur = s_lo
    return lying, VA


def _lifted_sweep(cases, title):
    """Solve every case; closure by the test's own walk. Returns the branch counts (asserts zero
    failures and the closure)."""
    counts = collections.Counter()
    worst = worstA = worstG = 0.0
    failures = []
    for case in cases:
        L, w, EA, P, cb, ha, slope, X, Z = case
        try:
            r = solve_line(_items(L, w, EA, P), X, Z, cb, anchor_height=ha, seabed_slope_deg=slope, n_points=2)
        except CatenaryError as err:
            failures.append((case, str(err)))
            continue
        counts[r.branch] += 1
        Lt = sum(L)
        T = math.hypot(r.H_fairlead, r.V_fairlead) + sum(abs(a * b) for a, b in zip(w, L)) + 1.0
        if "arch" in r.branch or (r.branch.endswith("tent") and not r.branch.startswith("slack")) \
                or r.branch == "U-shape" or r.branch.endswith("tent over the pile"):
            dX, dZ, HA, VA, g = _closure_lifted(case, r)
            worstG = max(worstG, abs(g - r.grounded_length) / Lt)
        else:
            dX, dZ, HA, VA = _implied(case, r)
        if r.branch.startswith("slack") and "tent" in r.branch and not ha \
                and not r.branch.startswith("slack, piled"):    # (a slide: its own walk above)
            g, VA = _slack_tents(case, r)
            worstG = max(worstG, abs(g - r.grounded_length) / Lt)
        worst = max(worst, math.hypot(dX, dZ) / Lt)
        worstA = max(worstA, math.hypot(HA - r.H_anchor, VA - r.V_anchor) / T)
        assert np.all(np.isfinite(r.stiffness))
    print(f"\n{title}, branch counts:")
    for k, v in sorted(counts.items()):
        print(f"  {k:36s} {v}")
    print(f"largest closure error {worst:.2e} of the line length; anchor force {worstA:.2e} of T; "
          f"grounded length {worstG:.2e}")
    assert not failures, f"{len(failures)} failures, first: {failures[0]}"
    assert worst < CLOSE and worstA < CLOSE and worstG < CLOSE
    return counts


def test_random_sweep_lifted_lines():
    counts = _lifted_sweep(_lift_cases(np.random.default_rng(20261215), 800), "lifted lines")
    for b in ("touchdown, lifted arch", "touchdown, arch from the anchor", "slack, lifted tent",
              "slack, tent from the anchor", "touchdown, lifted tent", "seabed, lifted arch",
              "seabed, arch from the anchor"):
        assert counts[b] >= 5, b


def _u_arch_cases(rng, n):
    """Raised anchor (U-shape) with a buoy or a buoyant segment on the seabed contact: lazy waves
    and chain / buoy / chain, the anchor 2-10 % of the length above a flat or +-2 deg seabed
    (no friction with the anchor raised), spans from 85 % (sloped: 93 %) of the reach to taut."""
    out = []
    for k in range(n):
        Lt = rng.uniform(300.0, 2000.0)
        wc = rng.uniform(300.0, 3000.0)
        EAc = rng.uniform(5e8, 2e9)
        f1 = rng.uniform(0.3, 0.5)
        if k % 2 == 0:                                    # lazy wave
            fb = rng.uniform(0.05, 0.15)
            L = [f1 * Lt, fb * Lt, (1.0 - f1 - fb) * Lt]
            w = [wc, -rng.uniform(0.3, 1.0) * wc, wc * rng.uniform(0.7, 1.3)]
            EA = [EAc, rng.uniform(1e8, 5e8), EAc]
            P = [0.0, 0.0]
        else:                                             # chain / buoy / chain
            L = [f1 * Lt, (1.0 - f1) * Lt]
            w = [wc, wc * rng.uniform(0.7, 1.3)]
            EA = [EAc, EAc]
            P = [-rng.uniform(0.05, 0.2) * wc * Lt]
        slope = rng.uniform(-2.0, 2.0) if rng.random() < 0.5 else 0.0
        ha = rng.uniform(0.02, 0.1) * Lt
        lift = -(P[0] if P[0] else w[1] * L[1])
        room = max(L[-1] - lift / w[-1], 0.05 * L[-1])
        hB = rng.uniform(0.05, 0.5) * room
        # (on a frictionless slope a slacker U slides: no equilibrium of the model, not sampled)
        X = rng.uniform(0.93 if slope else 0.85, 1.0) * math.sqrt(max(Lt * Lt - (hB - ha) ** 2, 0.0))
        Z = hB - ha + X * math.tan(math.radians(slope))
        out.append((L, w, EA, P, 0.0, ha, slope, X, Z))
    return out


def test_random_sweep_u_arches():
    counts = _lifted_sweep(_u_arch_cases(np.random.default_rng(20261216), 300),
                           "U-shapes with a buoyant element")
    assert counts["U-shape, lifted arch"] >= 100 and counts["U-shape, arch from the anchor"] >= 3


def _clump_lift_cases(rng, n, slope_deg=0.0, cbs=(0.0, 0.3, 1.0)):
    """chain / clump / chain / buoy / chain: the arch over the buoy may leave the seabed at the
    clump (partly resting there), lift it whole, or leave above it. Anchor on the seabed with
    friction from ``cbs``, the seabed flat or sloping uniformly within +-``slope_deg``; spans from
    60 % of the reach to taut."""
    out = []
    for _ in range(n):
        Lt = rng.uniform(300.0, 2000.0)
        wc = rng.uniform(300.0, 3000.0)
        EAc = rng.uniform(5e8, 2e9)
        f1, f2 = rng.uniform(0.2, 0.4), rng.uniform(0.02, 0.15)
        L = [f1 * Lt, f2 * Lt, (1.0 - f1 - f2) * Lt]
        w = [wc, wc * rng.uniform(0.7, 1.3), wc * rng.uniform(0.7, 1.3)]
        EA = [EAc] * 3
        B = rng.uniform(0.05, 0.25) * wc * Lt
        P = [rng.uniform(0.1, 1.5) * B, -B]
        ha = 0.0
        cb = float(rng.choice(cbs))
        slope = float(rng.uniform(-slope_deg, slope_deg)) if slope_deg else 0.0
        room = max(L[-1] - B / w[-1], 0.05 * L[-1])
        hB = rng.uniform(0.05, 0.5) * room
        X = rng.uniform(0.93 if ha else 0.6, 1.0) * math.sqrt(max(Lt * Lt - (hB - ha) ** 2, 0.0))
        Z = hB - ha + X * math.tan(math.radians(slope))
        out.append((L, w, EA, P, cb, ha, slope, X, Z))
    return out


def _buoy_clump_cases(rng, n):
    """The lines of :func:`_clump_lift_cases` with the buoy and the clump swapped: chain / buoy /
    chain / clump / chain, anchor on a flat seabed, cb 0, 0.3 or 1, spans 60-100 % of the reach.
    A slack line's tent over the buoy may end at the clump (its fairlead-side leg carrying part of
    it), as may an arch."""
    return [(L, w, EA, P[::-1], cb, ha, slope, X, Z)
            for L, w, EA, P, cb, ha, slope, X, Z in _clump_lift_cases(rng, n)]


def test_random_sweep_buoy_before_a_clump():
    """The 400-line buoy-before-clump sample (seed 5; cb 0, 0.3, 1): zero refusals (106 were
    refused before: 104 slack lines, or lines whose Newton met one, with the tent over the buoy
    ending at the clump, misnamed "would lift the line up to the anchor"; 2 arches ending at the
    clump whose clump's friction would exceed the tension above it), closure by the test's own
    walk: slack tents by its own brentq for the feet (at the clump: for equal legs), arches ending
    at the clump (also at the fairlead's touchdown clump) by its own brentq on the lift-off, a
    friction-held tent at the clump held while T <= (sin a + cb cos a) R."""
    cases = _buoy_clump_cases(np.random.default_rng(5), 400)
    counts = _lifted_sweep(cases, "buoy before a clump")
    assert sum(counts.values()) == 400
    assert counts["slack, lifted tent"] >= 100 and counts["touchdown, lifted arch"] >= 100
    assert counts["touchdown, lifted tent"] >= 30


def _raised_clump_buoy_cases(rng, n):
    """chain / clump / chain / buoy / chain with a raised anchor (2-10 % of the length up, no
    friction), flat seabed, the fairlead above or below the anchor, spans 93-100 % of the reach:
    nearly taut lines whose anchor hang may come down onto the seabed at the clump."""
    out = []
    for L, w, EA, P, _, _, _, X, Z in _clump_lift_cases(rng, n):
        Lt = sum(L)
        ha = rng.uniform(0.02, 0.1) * Lt
        X = rng.uniform(0.93, 1.0) * math.sqrt(max(Lt * Lt - (Z - ha) ** 2, 0.0))
        out.append((L, w, EA, P, 0.0, ha, 0.0, X, Z - ha))
    return out


def test_random_sweep_raised_anchor_clump_buoy():
    """400 raised-anchor lines with a clump between the anchor and a buoy (seed 20261218): zero
    refusals (an equilibrium exists for each: the energy minimum of the discretised chain,
    ``tests/test_catenary_clump_touchdown.py``), closure by the test's own walk, which finds the
    hang coming down onto the resting clump with its own brentq on the carried part."""
    cases = _raised_clump_buoy_cases(np.random.default_rng(20261218), 400)
    counts = _lifted_sweep(cases, "raised anchor, clump between the anchor and a buoy")
    below = sum(1 for c in cases if c[-1] < 0.0)
    print(f"  fairlead below the anchor: {below}")
    assert counts["U-shape, clump contact, lifted arch"] >= 10 and below >= 50


def test_random_sweep_raised_anchor_clump_buoy_mirrored():
    """The same 400 lines seen from the fairlead (segments reversed, the fairlead as a raised
    anchor, the buoy now before the clump): zero refusals, forces mirrored to 1e-9 of T (the
    lines from the anchor are checked by closure above)."""
    worst = 0.0
    for L, w, EA, P, _, ha, _, X, Z in _raised_clump_buoy_cases(np.random.default_rng(20261218), 400):
        r = solve_line(_items(L, w, EA, P), X, Z, 0.0, anchor_height=ha, n_points=2)
        b = solve_line(_items(L[::-1], w[::-1], EA, P[::-1]), X, -Z, 0.0, anchor_height=Z + ha, n_points=2)
        T = math.hypot(r.H_fairlead, r.V_fairlead)
        worst = max(worst, abs(b.H_fairlead - r.H_anchor) / T, abs(b.V_fairlead + r.V_anchor) / T,
                    abs(b.H_anchor - r.H_fairlead) / T, abs(b.V_anchor + r.V_fairlead) / T)
    print(f"\nmirrored raised-anchor clump/buoy lines: largest force difference {worst:.2e} of T")
    assert worst < 1e-9


def test_random_sweep_raised_anchor_clump_buoy_sloped():
    """300 such lines on seabeds sloping -2..+2 deg (seed 20261219; fairlead heights as above,
    now above the sloped seabed): zero refusals (12 refused before), closure by the test's walk."""
    rng = np.random.default_rng(20261219)
    cases = []
    for L, w, EA, P, cb, ha, _, X, Z in _raised_clump_buoy_cases(rng, 300):
        slope = float(rng.uniform(-2.0, 2.0))
        cases.append((L, w, EA, P, cb, ha, slope, X, Z + X * math.tan(math.radians(slope))))
    counts = _lifted_sweep(cases, "raised anchor, clump before a buoy, seabed +-2 deg")
    assert counts["U-shape, clump contact, lifted arch"] >= 5


def test_random_sweep_arch_at_a_clump():
    from symmoor.catenary_scalar import Line, solve
    cases = _clump_lift_cases(np.random.default_rng(20261217), 240)
    counts = _lifted_sweep(cases, "arches over a buoy next to a clump")
    resting = 0
    for L, w, EA, P, cb, ha, slope, X, Z in cases:     # the test's count: clump at the lift-off
        sol = solve(Line(L, w, EA, P, cb, ha, slope), X, Z)
        resting += any(p[0] == "clump" for p in sol.pieces) and "arch" in sol.branch
    print(f"  arch leaving the seabed at the clump: {resting}")
    assert resting >= 30 and counts["touchdown, lifted arch"] >= 50


def test_random_sweep_arch_at_a_clump_sloped():
    """The same lines on seabeds sloping +-3 deg with friction 0.3, 1 and 1.5 (each holding a
    zero-tension line: cb >= tan 3 deg): zero failures. Among them the fold of docs/catenary.md
    (an arch over the buoy whose fairlead forces are those of a friction-held tent), closed by the
    test's walk through each arch those forces admit."""
    from symmoor.catenary_scalar import Line, solve
    cases = _clump_lift_cases(np.random.default_rng(20261218), 360, slope_deg=3.0, cbs=(0.3, 1.0, 1.5))
    FOLDS.clear()
    counts = _lifted_sweep(cases, "arches over a buoy next to a clump, seabed +-3 deg")
    print(f"  of them arches with the fairlead forces of a friction-held tent (the fold): {len(FOLDS)}")
    resting = up = down = 0
    for L, w, EA, P, cb, ha, slope, X, Z in cases:
        sol = solve(Line(L, w, EA, P, cb, ha, slope), X, Z)
        if any(p[0] == "clump" for p in sol.pieces) and "arch" in sol.branch:
            resting += 1
            up += slope > 0.0
            down += slope < 0.0
    print(f"  arch leaving the seabed at the clump: {resting} ({up} rising, {down} falling toward "
          f"the fairlead)")
    assert resting >= 30 and up >= 10 and down >= 10 and len(FOLDS) >= 3
    assert counts["touchdown, lifted arch"] >= 50 and counts["touchdown, lifted tent"] >= 20


def test_random_sweep_arch_at_a_clump_frictionless_slopes():
    """The clump/buoy lines on frictionless seabeds sloping +-3 deg (the zero-tension part slides):
    falling toward the fairlead, a slack line slides to the foot of the fairlead's hang and piles
    there, its taut part lifting an arch over the buoy (``slack, piled at the fairlead, lifted
    arch``); rising, the part where the tension runs out slides to the anchor and piles there, the
    buoy standing over the pile as a tent, and a clump where the arch leaves the seabed whose
    resting part would slide down rests at that pile (``tests/test_catenary_slide_pile.py``).
    Closure by the test's walk (for the slide its own 1-D solve for the start of the taut part, the
    anchor force and grounded length compared). Zero refusals."""
    from symmoor.catenary_scalar import Line, solve
    cases = _clump_lift_cases(np.random.default_rng(20261219), 240, slope_deg=3.0, cbs=(0.0,))
    ok, refused = [], []
    for c in cases:
        L, w, EA, P, cb, ha, slope, X, Z = c
        try:
            solve_line(_items(L, w, EA, P), X, Z, cb, anchor_height=ha, seabed_slope_deg=slope, n_points=2)
            ok.append(c)
        except CatenaryError as err:
            refused.append((c, str(err)))
    counts = _lifted_sweep(ok, "arches over a buoy next to a clump, frictionless seabed +-3 deg")
    assert not refused, refused[0]
    assert counts["slack, piled at the fairlead, lifted arch"] >= 30 and counts["touchdown, lifted arch"] >= 50
    # the anchor force's derivative of the slide (H = 0 at the fairlead) against central differences
    n = 0
    for L, w, EA, P, cb, ha, slope, X, Z in ok:
        line = Line(L, w, EA, P, cb, ha, slope)
        sol = solve(line, X, Z)
        if not sol.branch.startswith("slack, piled") or n >= 5:
            continue
        n += 1
        h = 1e-4 * X
        t = math.tan(math.radians(slope))
        a, b = solve(line, X + h, Z), solve(line, X - h, Z)
        fd = [(a.H_A - b.H_A) / (2 * h), (a.V_A - b.V_A) / (2 * h)]
        assert abs(sol.dA[0][0] - fd[0]) <= 1e-5 * abs(fd[0]) and abs(sol.dA[1][0] - fd[1]) <= 1e-5 * abs(fd[0])
        a, b = solve(line, X, Z + h), solve(line, X, Z - h)     # the hang alone changes
        assert a.H_A == pytest.approx(b.H_A, rel=1e-12) and sol.dA[0][1] == 0.0
        assert sol.K[1][1] > 0.0 and sol.K[1][0] == pytest.approx(-t * sol.K[1][1])
    assert n == 5


def test_tent_over_the_pile_on_a_frictionless_rising_seabed():
    """Frictionless seabed rising 2.44 deg toward the fairlead: below the touchdown the tension
    falls to zero before the buoy; the rest slides down to the anchor and piles there, the buoy
    stands over the pile as a vertical tent (both legs into the pile, zero anchor force). Closure
    by the test's walk; continuous into the arch that forms as the fairlead moves out."""
    from symmoor.catenary_scalar import Line, solve
    case = ([389.14983428839184, 133.73697274744606, 1318.2811447872875],
            [2893.273943107053, 2900.742621202469, 2438.9005101645657], [1470857250.651926] * 3,
            [344078.41972930555, -304682.2827451202], 0.0, 0.0, 2.4418118091650376,
            1108.426713649712, 203.81520219465506)
    L, w, EA, P, cb, ha, slope, X, Z = case
    r = solve_line(_items(L, w, EA, P), X, Z, cb, seabed_slope_deg=slope, n_points=2)
    assert r.branch == "touchdown, lifted tent" and r.H_anchor == 0.0 and r.V_anchor == 0.0
    dX, dZ, HA, VA, g = _closure_lifted(case, r)
    assert math.hypot(dX, dZ) < 1e-9 * sum(L) and abs(g - r.grounded_length) < 1e-9 * sum(L)
    line = Line(L, w, EA, P, cb, ha, slope)
    kinds = [p[0] for p in solve(line, X, Z).pieces]
    i = kinds.index("vert")
    assert "pile" in kinds[:i] and "pile" in kinds[i + 2:i + 4]       # piled on both sides
    t = math.tan(math.radians(slope))
    hB = Z - X * t
    prev, seen = None, set()
    for Xi in np.linspace(X, 1.2 * X, 121):                             # into the arch
        s = solve(line, Xi, hB + Xi * t)
        seen.add(s.branch)
        if prev is not None:
            k = max(abs(v) for row in prev.K + s.K for v in row) * math.hypot(1.0, t)
            assert math.hypot(s.H - prev.H, s.V - prev.V) <= 2.0 * k * (0.2 * X / 120) + 1e-6 * s.H
        prev = s
    assert seen == {"touchdown, lifted tent", "touchdown, lifted arch"}


def test_slide_with_an_arch():
    """Chain 400 m / buoy 50 kN / chain 400 m (w 1000 N/m) on a frictionless seabed falling 3 deg
    toward the fairlead, 100 m below it, span 600 m: the slack line slides to the foot of the
    fairlead's hang and piles there; the buoy, in the taut part, lifts an arch (refused before as
    "lies in the part of the line that slides"). Checked by the test's own walk and a closed form
    of the fairlead: H = 0, V = w * (hang length), the hang as long as the fairlead is high (plus
    its stretch)."""
    L, w, EA, P = [400.0, 400.0], [1000.0, 1000.0], [1e9, 1e9], [-50e3]
    X, slope = 600.0, -3.0
    Z = 100.0 + X * math.tan(math.radians(slope))
    r = solve_line(_items(L, w, EA, P), X, Z, 0.0, seabed_slope_deg=slope, n_points=2)
    assert r.branch == "slack, piled at the fairlead, lifted arch"
    assert r.H_fairlead == 0.0
    lh = r.V_fairlead / 1000.0                       # the hang: h = l + w l^2 / (2 EA)
    assert lh + 1000.0 * lh * lh / 2e9 == pytest.approx(100.0, rel=1e-12)
    case = (L, w, EA, P, 0.0, 0.0, slope, X, Z)
    dX, dZ, HA, VA, g = _closure_lifted(case, r)
    T = r.V_fairlead + 1000.0 * 800.0
    assert math.hypot(dX, dZ) < 1e-9 * 800.0 and math.hypot(HA - r.H_anchor, VA - r.V_anchor) < 1e-9 * T
    assert abs(g - r.grounded_length) < 1e-9 * 800.0
    assert r.H_anchor > 0.0 and r.V_anchor < 0.0          # the taut part pulls along the slope
    # continuous into the touchdown (H > 0) as the pile runs out, fairlead and anchor forces
    t = math.tan(math.radians(slope))
    prev, seen = None, set()
    for Xi in np.linspace(640.0, 700.0, 241):
        s = solve_line(_items(L, w, EA, P), Xi, 100.0 + Xi * t, 0.0, seabed_slope_deg=slope, n_points=2)
        seen.add(s.branch)
        if prev is not None:
            k = np.abs(np.concatenate([prev.stiffness, s.stiffness])).max() * 2.0 + 2e3
            assert math.hypot(s.H_fairlead - prev.H_fairlead, s.V_fairlead - prev.V_fairlead) <= k * 0.25
            assert math.hypot(s.H_anchor - prev.H_anchor, s.V_anchor - prev.V_anchor) <= k * 0.25
        prev = s
    assert seen == {"slack, piled at the fairlead, lifted arch", "touchdown, lifted arch"}


@pytest.mark.studies
def test_random_sweep_clump_buoy_wide():
    """Heavier: 1600 clump/buoy lines on seabeds within +-5 deg, cb 0, 0.1, 0.3, 1, 1.5, 2 (seeds
    30-33): zero failures, closure by the test's walk (docs/catenary.md quotes the counts)."""
    counts = collections.Counter()
    FOLDS.clear()
    for seed in range(30, 34):
        cases = _clump_lift_cases(np.random.default_rng(seed), 400, slope_deg=5.0,
                                  cbs=(0.0, 0.1, 0.3, 1.0, 1.5, 2.0))
        counts += _lifted_sweep(cases, f"clump/buoy lines, +-5 deg, seed {seed}")
    print(f"total {sum(counts.values())}, the fold: {len(FOLDS)}")
    assert sum(counts.values()) == 1600


def _buoy_clump_sloped(rng, n, cbs):
    return [(L, w, EA, P[::-1], cb, ha, slope, X, Z) for L, w, EA, P, cb, ha, slope, X, Z in
            _clump_lift_cases(rng, n, slope_deg=3.0, cbs=cbs)]


@pytest.mark.studies
def test_random_sweep_buoy_before_a_clump_more_seeds():
    """Heavier: 1200 more flat such lines (seeds 6-8) and 360 on seabeds sloping +-3 deg with
    friction that holds them (cb 0.3, 1, 1.5; seed 20261218): zero refusals, closure by the
    test's walk."""
    counts = collections.Counter()
    for seed in (6, 7, 8):
        counts += _lifted_sweep(_buoy_clump_cases(np.random.default_rng(seed), 400),
                                f"buoy before a clump, seed {seed}")
    counts += _lifted_sweep(_buoy_clump_sloped(np.random.default_rng(20261218), 360, (0.3, 1.0, 1.5)),
                            "buoy before a clump, seabed +-3 deg, cb 0.3, 1, 1.5")
    print(f"total {sum(counts.values())}")
    assert sum(counts.values()) == 1560


# refusals met in the buoy-before-clump lines, by reason (docs/catenary.md, "What is refused")
REFUSAL_REASONS = {
    "a clump at the end of an arch on a frictionless slope (not covered)":
        "would end at the clump weight at connection",
}


@pytest.mark.studies
def test_random_sweep_buoy_before_a_clump_frictionless_slopes():
    """240 such lines on frictionless seabeds sloping +-3 deg (seed 20261219; the zero-tension
    part slides): the solved ones close by the test's walk; the refusals are counted by reason
    (docs/catenary.md quotes the counts)."""
    ok, refused = [], collections.Counter()
    for c in _buoy_clump_sloped(np.random.default_rng(20261219), 240, (0.0,)):
        L, w, EA, P, cb, ha, slope, X, Z = c
        try:
            solve_line(_items(L, w, EA, P), X, Z, cb, anchor_height=ha, seabed_slope_deg=slope, n_points=2)
            ok.append(c)
        except CatenaryError as err:
            why = next((k for k, v in REFUSAL_REASONS.items() if v in str(err)), None)
            assert why is not None, str(err)
            assert slope > 0.0, str(err)                 # seabed rising toward the fairlead
            refused[why] += 1
    counts = _lifted_sweep(ok, "buoy before a clump, frictionless +-3 deg")
    print(f"  refused: {sum(refused.values())}")
    for k, v in refused.most_common():
        print(f"    {k:64s} {v}")
    assert sum(counts.values()) + sum(refused.values()) == 240
    assert sum(refused.values()) == 0           # 1 before the pile at the anchor held the clump
