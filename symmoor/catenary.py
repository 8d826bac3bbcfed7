"""Elastic catenary of a mooring line with seabed contact (numpy/scipy, SI, no CasADi).

A line is a chain of uniform elastic segments listed from the anchor to the fairlead. The
anchor lies on a flat seabed at the origin; the fairlead is at horizontal distance
``span_x >= 0`` and height ``span_z >= 0`` above it. Unknowns are the horizontal tension
``H`` and the vertical tension ``V`` at the fairlead; the fairlead position follows from them
in closed form (Irvine's elastic catenary, with the touchdown and Coulomb seabed friction of
Jonkman's formulation), and Newton's method on ``(log H, V)`` with the analytic Jacobian
inverts that map. Every evaluation is vectorised over any number of lines or grid points.

Suspended segment of unstretched length ``L``, submerged weight ``w`` [N/m], axial stiffness
``EA``, with vertical tension ``V_t`` at its top and ``V_b = V_t - w L`` at its bottom, and slopes
``a = V_t / H``, ``b = V_b / H``::

    dx = L (asinh a - asinh b) / (a - b) + H L / EA
    dz = L (a + b) / (sqrt(1 + a^2) + sqrt(1 + b^2)) + L (V_t + V_b) / (2 EA)

written without the ``H / w`` factor so that ``w -> 0`` (straight elastic line) and ``w < 0``
(buoyant line) need no special case. A segment whose bottom vertical tension would be
negative touches down: its suspended length is ``V_t / w`` and the rest of the line rests on
the seabed, where the tension falls by ``cb w`` per metre toward the anchor (never below 0).

References
----------
H. M. Irvine, *Cable Structures*, MIT Press 1981, ch. 2 (elastic catenary);
J. Jonkman, *Dynamics modeling and loads analysis of an offshore floating wind turbine*,
NREL/TP-500-41958 (2007), section 4.2 (seabed contact with friction).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from . import catenary_scalar as _cs
from .errors import SymmoorError

__all__ = ["CatenaryError", "CatenaryResult", "LineGridSolution", "PointBody", "solve_segment", "solve_line",
           "solve_segments", "solve_line_grid", "segment_arrays", "line_arrays", "line_extent", "MAX_STRAIN",
           "MAX_SLOPE_DEG"]

log = logging.getLogger(__name__)

#: default limit on the largest axial strain of any segment [-]
MAX_STRAIN = 0.25
_GL_T, _GL_W = np.polynomial.legendre.leggauss(10)
_GL_T = 0.5 * (_GL_T + 1.0)
_GL_W = 0.5 * _GL_W


class CatenaryError(SymmoorError, ValueError):
    """No catenary solution exists for the given inputs (named in the message)."""


# --------------------------------------------------------------------------------------------
# closed-form extents of one suspended segment and their derivatives
# --------------------------------------------------------------------------------------------
def _asinhc(u):
    """asinh(u) / u, exact near 0."""
    small = np.abs(u) < 1e-4
    us = np.where(small, 1.0, u)
    return np.where(small, 1.0 - u * u / 6.0 + 0.075 * u ** 4, np.arcsinh(us) / us)


def _suspended(H, Vt, L, w, EA):
    """Extents ``dx, dz`` of a suspended segment and their partials w.r.t. H, V_t and L.

    All arguments broadcast; ``H > 0`` [N], ``V_t`` [N], ``L >= 0`` [m], ``w`` [N/m], ``EA`` [N].
    Returns ``(dx, dz, dx_H, dx_V, dx_L, dz_H, dz_V, dz_L)``.
    """
    a = Vt / H
    b = (Vt - w * L) / H
    Sa, Sb = np.hypot(1.0, a), np.hypot(1.0, b)
    same = a * b >= 0.0
    den = a * Sb + b * Sa                       # no cancellation when a, b share a sign
    zero = den == 0.0
    q = np.where(zero, 1.0, (a + b) / np.where(zero, 1.0, den))
    d = a - b
    dsafe = np.where(d == 0.0, 1.0, d)
    # F1 = (asinh a - asinh b) / (a - b), F2 = (a + b) / (Sa + Sb)
    F1 = np.where(same, q * _asinhc(d * q), (np.arcsinh(a) - np.arcsinh(b)) / dsafe)
    F2 = (a + b) / (Sa + Sb)
    # divided differences of g = 1/S, h = x/S, phi = asinh x - x/S (phi' = x^2 / S^3)
    Dg = -(a + b) / ((Sa + Sb) * Sa * Sb)
    Dh = np.where(same, q / (Sa * Sb), (a / Sa - b / Sb) / dsafe)
    close = same & (np.abs(d) <= 0.25 * np.maximum(1.0, np.minimum(np.abs(a), np.abs(b))))
    xq = b[..., None] + np.multiply.outer(d, _GL_T) if np.ndim(d) else b + d * _GL_T
    Dphi_q = np.sum(_GL_W * xq * xq / np.hypot(1.0, xq) ** 3, axis=-1)
    Dphi_d = (np.arcsinh(a) - a / Sa - np.arcsinh(b) + b / Sb) / dsafe
    Dphi = np.where(close, Dphi_q, Dphi_d)
    LH = L / H
    dx = L * F1 + H * L / EA
    dz = L * F2 + L * (a + b) * H / (2.0 * EA)
    return (dx, dz, LH * Dphi + L / EA, LH * Dg, 1.0 / Sb + H / EA,
            LH * Dg, LH * Dh + L / EA, b / Sb + b * H / EA)


def _grounded(T, dT_H, dT_V, lg, dlg_V, w, EA, cb):
    """Stretch of a seabed piece of length ``lg`` starting (touchdown side) at tension ``T``.

    Returns ``(stretch, dstretch_H, dstretch_V, T_end, dTend_H, dTend_V)``.
    """
    mu = cb * np.maximum(w, 0.0)                     # friction per length [N/m]
    T_end = T - mu * lg
    full = T_end >= 0.0
    musafe = np.where(mu > 0.0, mu, 1.0)
    st = np.where(full, (T * lg - 0.5 * mu * lg * lg) / EA, T * T / (2.0 * musafe * EA))
    st_H = np.where(full, dT_H * lg / EA, T * dT_H / (musafe * EA))
    st_V = np.where(full, (dT_V * lg + T * dlg_V - mu * lg * dlg_V) / EA, T * dT_V / (musafe * EA))
    return (st, st_H, st_V, np.maximum(T_end, 0.0), np.where(full, dT_H, 0.0),
            np.where(full, dT_V - mu * dlg_V, 0.0))


def line_extent(H, V, L, w, EA, cb=0.0, detail=False):
    """Fairlead position of a line for given fairlead tensions, with the Jacobian.

    Parameters
    ----------
    H, V
        Horizontal (> 0) and vertical tension at the fairlead [N], arrays of shape ``(n,)``.
    L, w, EA
        Segment lengths [m], submerged weights [N/m] and axial stiffnesses [N], arrays of shape
        ``(n_seg, n)`` or ``(n_seg, 1)``, anchor segment first.
    cb
        Seabed friction coefficient [-].
    detail
        Also return per-segment data (top tensions, suspended and grounded lengths).

    Returns
    -------
    tuple
        ``(X, Z, J)`` with ``J`` of shape ``(n, 2, 2)`` = d(X, Z)/d(H, V) [m/N], plus a dict
        when ``detail``: ``V_top``, ``L_susp``, ``L_ground`` (n_seg, n), ``T_ground`` tension at
        the touchdown end of every segment's seabed piece, ``H_anchor``, ``V_anchor``.
    """
    H = np.asarray(H, dtype=float)
    V = np.asarray(V, dtype=float)
    nseg = L.shape[0]
    X = np.zeros_like(H)
    Z = np.zeros_like(H)
    XH, XV, ZH, ZV = (np.zeros_like(H) for _ in range(4))
    touched = np.zeros(H.shape, dtype=bool)
    Vt = V.copy()
    Tg, Tg_H, Tg_V = H.copy(), np.ones_like(H), np.zeros_like(H)
    info = {k: np.zeros((nseg,) + H.shape) for k in ("V_top", "L_susp", "L_ground", "T_ground")}
    for i in range(nseg - 1, -1, -1):
        Li, wi, EAi = (np.broadcast_to(arr[i], H.shape) for arr in (L, w, EA))
        Vt = np.where(touched, 0.0, Vt)
        Vb = Vt - wi * Li
        td = ~touched & (wi > 0.0) & (Vb < 0.0)
        wsafe = np.where(wi > 0.0, wi, 1.0)
        Ls = np.where(touched, 0.0, np.where(td, np.maximum(Vt, 0.0) / wsafe, Li))
        dLs = np.where(td & (Vt > 0.0), 1.0 / wsafe, 0.0)
        dx, dz, dx_H, dx_V, dx_L, dz_H, dz_V, dz_L = _suspended(H, Vt, Ls, wi, EAi)
        X += dx
        Z += dz
        XH += dx_H
        ZH += dz_H
        XV += dx_V + dx_L * dLs
        ZV += dz_V + dz_L * dLs
        grounded = td | touched
        lg = np.where(grounded, Li - Ls, 0.0)
        dlg = -dLs
        st, st_H, st_V, Te, Te_H, Te_V = _grounded(Tg, Tg_H, Tg_V, lg, dlg, wi, EAi, cb)
        X += np.where(grounded, lg + st, 0.0)
        XH += np.where(grounded, st_H, 0.0)
        XV += np.where(grounded, dlg + st_V, 0.0)
        if detail:
            info["V_top"][i] = Vt
            info["L_susp"][i] = Ls
            info["L_ground"][i] = lg
            info["T_ground"][i] = np.where(grounded, Tg, 0.0)
        Tg = np.where(grounded, Te, Tg)
        Tg_H = np.where(grounded, Te_H, Tg_H)
        Tg_V = np.where(grounded, Te_V, Tg_V)
        touched = grounded
        Vt = Vb
    J = np.stack([np.stack([XH, XV], -1), np.stack([ZH, ZV], -1)], -2)
    if not detail:
        return X, Z, J
    info["H_anchor"] = Tg
    info["V_anchor"] = np.where(touched, 0.0, Vt)
    return X, Z, J, info


# --------------------------------------------------------------------------------------------
# Newton solver, vectorised
# --------------------------------------------------------------------------------------------
def _initial_guess(L, w, EA, X, Z):
    """Deterministic start: equivalent uniform line; taut elastic or Jonkman's catenary guess."""
    Lt = L.sum(0)
    W = (w * L).sum(0)
    weq = W / Lt
    EAeq = Lt / (L / EA).sum(0)
    C = np.hypot(X, Z)
    Xs = np.maximum(X, 1e-12 * Lt)
    taut = C >= Lt
    lam = np.sqrt(np.maximum(3.0 * ((Lt * Lt - Z * Z) / (Xs * Xs) - 1.0), 1e-6))
    lam = np.where(taut, 0.2, np.minimum(lam, 1e3))
    H_cat = np.abs(weq * Xs / (2.0 * lam))
    V_cat = 0.5 * weq * (Z / np.tanh(lam) + Lt)
    T_el = EAeq * np.maximum(C / Lt - 1.0, 0.0)
    H_el = T_el * Xs / np.maximum(C, 1e-300)
    V_el = T_el * Z / np.maximum(C, 1e-300) + 0.5 * W
    H0 = np.where(taut, np.maximum(H_el, H_cat), H_cat)
    V0 = np.where(taut, V_el, V_cat)
    H0 = np.maximum(H0, 1e-8 * (np.abs(W) + 1.0))
    return H0, V0


def _newton(L, w, EA, X, Z, cb, H0, V0, tol=1e-12, maxiter=60):
    """Damped Newton on (H, V), H stored as log H > 0, for all points at once; returns H, V, converged, iterations.

    Each iteration takes the Newton step in (H, V) (limited to a factor 10 on H and to the
    line's weight scale on V) and halves it until the residual norm decreases; the residual and Jacobian of
    the accepted point serve the next iteration.
    """
    Lt = L.sum(0)
    scale_V = np.abs(w * L).sum(0) + 1e-6 * (Lt / (L / EA).sum(0))
    eta = np.log(H0)
    V = V0.astype(float).copy()
    it = np.zeros(X.shape, dtype=int)

    def resid(eta_, V_, idx):
        Xc, Zc, J = line_extent(np.exp(eta_), V_, L[:, idx], w[:, idx], EA[:, idx], cb)
        return Xc - X[idx], Zc - Z[idx], J

    idx = np.arange(X.size)
    rx, rz, J = resid(eta, V, idx)
    nrm = np.hypot(rx, rz)
    done = nrm <= tol * Lt
    for k in range(1, maxiter + 1):
        act = np.nonzero(~done)[0]
        if act.size == 0:
            break
        e, v, Hc = eta[act], V[act], np.exp(eta[act])
        a, bb = J[act, 0, 0] * Hc, J[act, 0, 1]          # columns w.r.t. (log H, V)
        c, d = J[act, 1, 0] * Hc, J[act, 1, 1]
        det = a * d - bb * c
        det = np.where(det == 0.0, 1e-300, det)
        de = -(d * rx[act] - bb * rz[act]) / det
        dv = -(-c * rx[act] + a * rz[act]) / det
        # de = dH / H of the linear Newton step; keep H within [H/10, 10 H] per step and the V
        # change within the line's weight scale
        lim = np.maximum(np.maximum(-de / 0.9, de / 9.0), np.abs(dv) / (scale_V[act] + np.abs(v) + Hc))
        f = np.where(lim > 1.0, 1.0 / lim, 1.0)
        de, dv = de * f, dv * f
        step = np.ones_like(e)
        pend = np.arange(act.size)                     # positions in act still backtracking
        for _ in range(40):
            g = act[pend]
            en = e[pend] + np.log1p(step[pend] * de[pend])
            vn = v[pend] + step[pend] * dv[pend]
            rxn, rzn, Jn = resid(en, vn, g)
            nn = np.hypot(rxn, rzn)
            ok = (nn < nrm[g] * (1.0 - 1e-4 * step[pend]) + tol * Lt[g]) & np.isfinite(nn)
            gi = g[ok]
            eta[gi], V[gi], rx[gi], rz[gi], J[gi], nrm[gi] = en[ok], vn[ok], rxn[ok], rzn[ok], Jn[ok], nn[ok]
            it[gi] = k
            pend = pend[~ok]
            if pend.size == 0:
                break
            step[pend] *= 0.5
        done = nrm <= tol * Lt
    done |= nrm <= 1e3 * tol * Lt                      # stalled at round-off: accept
    return np.exp(eta), V, done, it


@dataclass(frozen=True)
class LineGridSolution:
    """Vectorised solution for many points (arrays of shape ``(n,)``; stiffness ``(n, 2, 2)``).

    Attributes
    ----------
    H_fairlead, V_fairlead, H_anchor, V_anchor
        Tension components [N] at the fairlead and the anchor.
    grounded_length
        Length resting on the seabed [m].
    stiffness
        [[dH/dx, dH/dz], [dV/dx, dV/dz]] at the fairlead [N/m].
    converged
        Newton converged at this point.
    iterations
        Newton iterations used.
    """

    H_fairlead: np.ndarray
    V_fairlead: np.ndarray
    H_anchor: np.ndarray
    V_anchor: np.ndarray
    grounded_length: np.ndarray
    stiffness: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    max_strain: np.ndarray

    @property
    def tension(self) -> np.ndarray:
        """Fairlead tension magnitude [N]."""
        return np.hypot(self.H_fairlead, self.V_fairlead)


def _check(L, w, EA, X, Z, cb, max_strain, anchor_height=0.0, seabed_slope_deg=0.0, P=None):
    """One clear error naming the first bad input (arrays of any shape)."""
    for name, arr, test, what in (("length", L, L > 0, "positive"), ("EA", EA, EA > 0, "positive"),
                                  ("w", w, np.isfinite(w), "finite")):
        bad = ~(test & np.isfinite(arr))
        if bad.any():
            raise CatenaryError(f"segment {name} must be {what}, got {float(arr[bad].ravel()[0])!r}")
    if P is not None and not np.all(np.isfinite(P)):
        raise CatenaryError(f"point body weight must be finite, got {float(np.asarray(P)[~np.isfinite(P)][0])!r}")
    if not np.all(np.isfinite(X)) or np.any(X < 0):
        raise CatenaryError(f"span_x must be finite and >= 0, got {float(X[~(np.isfinite(X) & (X >= 0))][0])!r}")
    if not np.all(np.isfinite(Z)):
        raise CatenaryError(f"span_z must be finite, got {float(Z[~np.isfinite(Z)][0])!r}")
    if not (np.isfinite(cb) and cb >= 0):
        raise CatenaryError(f"seabed friction cb must be >= 0, got {cb!r}")
    if not (np.isfinite(anchor_height) and anchor_height >= 0):
        raise CatenaryError(f"anchor_height must be >= 0 m (height of the anchor above the seabed), "
                            f"got {anchor_height!r}")
    if not (np.isfinite(seabed_slope_deg) and abs(seabed_slope_deg) <= MAX_SLOPE_DEG):
        raise CatenaryError(f"seabed_slope_deg must be within +-{MAX_SLOPE_DEG:g} deg, got {seabed_slope_deg!r}")
    if not (max_strain > 0):
        raise CatenaryError(f"max_strain must be positive, got {max_strain!r}")
    hB = Z + anchor_height - X * math.tan(math.radians(seabed_slope_deg))
    tol = 1e-12 * (L.sum(0) + np.abs(X) + np.abs(Z))
    if np.any(hB < -tol):
        i = np.flatnonzero(hB < -tol)[0]
        where = (f"span_z = {float(Z.ravel()[i])!r} m: the fairlead is below the seabed ({-hB.ravel()[i]:.6g} m "
                 f"under it")
        if anchor_height or seabed_slope_deg:
            where += f"; anchor_height {anchor_height:g} m, seabed_slope_deg {seabed_slope_deg:g}"
        raise CatenaryError(where + ")")


#: largest seabed slope accepted [deg]
MAX_SLOPE_DEG = 45.0


@dataclass(frozen=True)
class PointBody:
    """A clump weight or a buoy at a connection between two segments.

    ``weight`` is its net downward force in water [N]: positive for a clump weight, negative
    for a buoy (``-buoyancy``). In a ``segments`` list it stands between the two segments it
    joins.
    """

    weight: float
    name: str = ""


def _is_point(s) -> bool:
    if isinstance(s, PointBody):
        return True
    if isinstance(s, Mapping):
        return "length" not in s and ("weight" in s or "buoyancy" in s)
    return not hasattr(s, "length") and hasattr(s, "weight")


def _point_weight(s) -> float:
    if isinstance(s, Mapping):
        if "weight" in s and "buoyancy" in s:
            raise CatenaryError(f"point body {s!r}: give weight or buoyancy, not both")
        return float(s["weight"]) if "weight" in s else -float(s["buoyancy"])
    return float(s.weight)


def line_arrays(items: Sequence) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(L, w, EA, P)`` from a list of segments and point bodies (anchor first).

    Segments are mappings or objects with ``length`` [m], ``w`` [N/m], ``EA`` [N]; a point body
    (:class:`PointBody`, or a mapping with ``weight`` [N] or ``buoyancy`` [N]) between two
    segments adds its weight at that connection. ``P`` has ``n_seg - 1`` entries.
    """
    if isinstance(items, Mapping) or not isinstance(items, Sequence) or len(items) == 0:
        raise CatenaryError("segments must be a non-empty list of segments (anchor first)")
    segs: list = []
    P: list = []
    pending = 0.0
    for i, s in enumerate(items):
        if _is_point(s):
            if not segs or i == len(items) - 1:
                raise CatenaryError(f"item {i} of segments: a point body must stand between two segments")
            pending += _point_weight(s)
            continue
        if segs:
            P.append(pending)
        pending = 0.0
        segs.append(s)
    L, w, EA = segment_arrays(segs)
    return L, w, EA, np.array(P, dtype=float)


def _solve_arrays(L, w, EA, X, Z, cb=0.0, max_strain=MAX_STRAIN, guess=None, tol=1e-12):
    """Core vectorised solve (flat seabed, anchor on it, no point bodies; L, w, EA broadcast to
    ``(n_seg, n)``). No exceptions per point."""
    n = X.size
    L, w, EA = (np.broadcast_to(a, (L.shape[0], n)) for a in (L, w, EA))
    Xs = np.maximum(X, 1e-9 * L.sum(0))
    H0, V0 = _initial_guess(L, w, EA, Xs, Z) if guess is None else guess
    H, V, ok, it = _newton(L, w, EA, Xs, Z, cb, np.asarray(H0, float), np.asarray(V0, float), tol=tol)
    _X, _Z, J, info = line_extent(H, V, L, w, EA, cb, detail=True)
    det = J[:, 0, 0] * J[:, 1, 1] - J[:, 0, 1] * J[:, 1, 0]
    K = np.stack([np.stack([J[:, 1, 1], -J[:, 0, 1]], -1), np.stack([-J[:, 1, 0], J[:, 0, 0]], -1)], -2)
    K = K / det[:, None, None]
    strain = (np.hypot(H[None, :], info["V_top"]) / EA).max(0)
    ok = ok & np.isfinite(H) & np.isfinite(V) & (strain <= max_strain) & np.isfinite(K).all((1, 2))
    return LineGridSolution(H, V, info["H_anchor"], info["V_anchor"], info["L_ground"].sum(0), K,
                            ok, it, strain), info


def _slack_screen(L, w, EA, X, Z):
    """Slack branch of flat-seabed lines (all w > 0, no point bodies, anchor on the seabed) in
    closed form: ``(mask, V_fairlead, grounded, dV/dz)``; ``mask`` where the line hangs vertically
    from its fairlead (H = 0) and the rest lies within span_x (as ``catenary_scalar._hang``)."""
    nseg = L.shape[0]
    A = np.zeros_like(X)
    C = np.zeros_like(X)
    Wab = np.zeros_like(X)
    sfoot = np.full(X.shape, -1.0)
    V = np.zeros_like(X)
    kv = np.zeros_like(X)
    found = np.zeros(X.shape, bool)
    below = L.sum(0)
    for j in range(nseg - 1, -1, -1):
        Lj, wj, EAj = L[j], w[j], EA[j]
        below = below - Lj
        a2 = wj / (2.0 * EAj)
        a1 = 1.0 + wj * C
        full = a2 * Lj * Lj + a1 * Lj + A
        here = ~found & (full >= Z)
        c0 = A - Z
        l = np.clip(-2.0 * c0 / (a1 + np.sqrt(np.maximum(a1 * a1 - 4.0 * a2 * c0, 0.0))), 0.0, Lj)
        sfoot = np.where(here, below + Lj - l, sfoot)
        V = np.where(here, Wab + wj * l, V)
        kv = np.where(here, wj / (2.0 * a2 * l + a1), kv)
        found |= here
        C = C + Lj / EAj
        A = full
        Wab = Wab + wj * Lj
    mask = found & (X <= sfoot)
    return mask, V, sfoot, kv


def _regular(L, w, P, anchor_height, seabed_slope_deg):
    return anchor_height == 0.0 and seabed_slope_deg == 0.0 and not np.any(P) and bool(np.all(w > 0))


def _solve_batch(L, w, EA, P, X, Z, cb, max_strain, anchor_height, seabed_slope_deg, guess=None):
    """Vectorised path where it applies, the scalar all-branch solver elsewhere and wherever the
    vectorised Newton did not converge. Returns (LineGridSolution, reasons {index: text})."""
    n = X.size
    nseg = L.shape[0]
    L, w, EA = (np.broadcast_to(a, (nseg, n)) for a in (L, w, EA))
    P = np.broadcast_to(P.reshape(nseg - 1, -1) if P.size else np.zeros((nseg - 1, 1)), (nseg - 1, n))
    _check(L, w, EA, X, Z, cb, max_strain, anchor_height, seabed_slope_deg, P)
    fast = np.zeros(n, bool)
    uniform = all(np.all(a == a[:, :1]) for a in (L, w, EA, P))
    H, V, HA, VA, lg = (np.zeros(n) for _ in range(5))
    K = np.zeros((n, 2, 2))
    ok = np.zeros(n, bool)
    it = np.zeros(n, int)
    strain = np.zeros(n)
    if _regular(L, w, P, anchor_height, seabed_slope_deg):
        slack, Vs, sf, kv = _slack_screen(L, w, EA, X, Z)
        slack &= Z > 0.0
        fast = (X > 0.0) & (Z > 0.0) & ~slack
        V[slack], lg[slack], K[slack, 1, 1] = Vs[slack], sf[slack], kv[slack]
        strain[slack] = (Vs / EA.min(0))[slack]       # bound (V_B is the largest tension): above
                                                        # the limit, the scalar solver decides
        ok[slack] = strain[slack] <= max_strain
    idx = np.flatnonzero(fast)
    if idx.size:
        g = None if guess is None else (np.asarray(guess[0], float)[idx], np.asarray(guess[1], float)[idx])
        sol, _ = _solve_arrays(L[:, idx], w[:, idx], EA[:, idx], X[idx], Z[idx], cb, max_strain, g)
        for arr, val in ((H, sol.H_fairlead), (V, sol.V_fairlead), (HA, sol.H_anchor), (VA, sol.V_anchor),
                         (lg, sol.grounded_length), (K, sol.stiffness), (ok, sol.converged),
                         (it, sol.iterations), (strain, sol.max_strain)):
            arr[idx] = val
    reasons = {}
    line = None
    todo = np.flatnonzero(~ok)
    one = (L[0, todo].tolist(), w[0, todo].tolist(), EA[0, todo].tolist()) if nseg == 1 else None
    geo = (float(cb), float(anchor_height), float(seabed_slope_deg))
    for m, (i, Xi, Zi) in enumerate(zip(todo.tolist(), X[todo].tolist(), Z[todo].tolist())):
        s = _cs.solve_single(Xi, Zi, one[0][m], one[1][m], one[2][m], *geo) if one else None
        if s is None or s.strain > max_strain:
            if line is None or not uniform:
                line = _cs.Line(L[:, i], w[:, i], EA[:, i], P[:, i], cb, anchor_height, seabed_slope_deg)
            g = None if guess is None else (float(np.asarray(guess[0]).ravel()[i]),
                                            float(np.asarray(guess[1]).ravel()[i]))
            try:
                s = _cs.solve(line, Xi, Zi, max_strain, g)
            except _cs.NotCovered as err:
                reasons[int(i)] = str(err)
                strain[i] = np.nan
                continue
        H[i], V[i], HA[i], VA[i], lg[i] = s.H, s.V, s.H_A, s.V_A, s.grounded
        K[i] = s.K
        ok[i] = True
        it[i] = s.iterations
        strain[i] = s.strain
    return LineGridSolution(H, V, HA, VA, lg, K, ok, it, strain), reasons


def segment_arrays(segments: Sequence) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(L, w, EA)`` arrays of shape ``(n_seg,)`` from mappings or objects with those fields."""
    if isinstance(segments, Mapping) or not isinstance(segments, Sequence) or len(segments) == 0:
        raise CatenaryError("segments must be a non-empty list of segments (anchor first)")
    out = []
    for key in ("length", "w", "EA"):
        vals = []
        for i, s in enumerate(segments):
            v = s.get(key) if isinstance(s, Mapping) else getattr(s, key, None)
            if v is None:
                raise CatenaryError(f"segment {i} has no field {key!r}")
            vals.append(float(v))
        out.append(np.array(vals))
    return out[0], out[1], out[2]


def _describe(X, Z, L, w, EA, P, anchor_height, seabed_slope_deg):
    segs = ", ".join(f"(L={L[k]:g} m, w={w[k]:g} N/m, EA={EA[k]:g} N)" for k in range(len(L)))
    extra = ""
    if any(p != 0 for p in P):
        extra += ", point bodies [" + ", ".join(f"{p:g} N" for p in P) + "] (+ weight, - buoyancy)"
    if anchor_height:
        extra += f", anchor_height={anchor_height:g} m"
    if seabed_slope_deg:
        extra += f", seabed_slope_deg={seabed_slope_deg:g}"
    return f"span_x={X:g} m, span_z={Z:g} m, segments [{segs}]{extra}"


def _batch_failure(sol, reasons, X, Z, L, w, EA, P, max_strain, anchor_height, seabed_slope_deg):
    i = int(np.nonzero(~sol.converged)[0][0])
    why = reasons.get(i)
    if why is None:
        why = (f"largest strain {sol.max_strain[i]:.3g} exceeds the limit {max_strain:g}"
               if sol.max_strain[i] > max_strain else "Newton did not converge")
    col = (lambda a: a[:, i]) if L.ndim == 2 else (lambda a: a)
    where = _describe(X[i], Z[i], col(L), col(w), col(EA), col(P), anchor_height, seabed_slope_deg)
    return CatenaryError(f"no catenary solution for {where}: {why}")


def solve_segments(span_x, span_z, length, EA, w, cb=0.0, max_strain=MAX_STRAIN, raise_on_failure=True, *,
                   anchor_height=0.0, seabed_slope_deg=0.0, point_weight=None):
    """Vectorised solve of many independent lines, one per entry.

    Parameters
    ----------
    span_x, span_z
        Fairlead spans [m], shape ``(n,)``.
    length, EA, w
        Segment length [m], axial stiffness [N] and submerged weight [N/m]: shape ``(n,)`` for
        single-segment lines or ``(n_seg, n)`` (anchor segment first) for multi-segment lines.
    cb, max_strain, anchor_height, seabed_slope_deg
        As :func:`solve_line` (scalars, common to all lines).
    point_weight
        Optional point-body weights [N] at the connections, shape ``(n_seg - 1,)`` or
        ``(n_seg - 1, n)`` (+ clump weight, - buoy).

    Returns
    -------
    LineGridSolution
    """
    X, Z = (np.atleast_1d(np.asarray(v, dtype=float)).ravel() for v in (span_x, span_z))
    X, Z = np.broadcast_arrays(X, Z)
    n = X.size
    nseg = np.shape(length)[0] if np.ndim(length) == 2 else 1
    Ln, EAn, wn = (np.broadcast_to(np.asarray(v, float) if np.ndim(v) == 2 else
                                   np.atleast_1d(np.asarray(v, float))[None], (nseg, n)).copy()
                   for v in (length, EA, w))
    Pn = np.zeros((nseg - 1, n)) if point_weight is None else \
        np.broadcast_to(np.asarray(point_weight, float).reshape(nseg - 1, -1), (nseg - 1, n)).copy()
    if nseg == 1:
        Pn = np.zeros((0, n))
    sol, reasons = _solve_batch(Ln, wn, EAn, Pn, X.copy(), Z.copy(), cb, max_strain, anchor_height,
                                seabed_slope_deg)
    if raise_on_failure and not sol.converged.all():
        raise _batch_failure(sol, reasons, X, Z, Ln, wn, EAn, Pn, max_strain, anchor_height, seabed_slope_deg)
    return sol


def solve_line_grid(segments, span_x, span_z, cb=0.0, max_strain=MAX_STRAIN, raise_on_failure=True,
                    guess=None, *, anchor_height=0.0, seabed_slope_deg=0.0):
    """Solve one line at many fairlead positions at once (table building).

    Parameters
    ----------
    segments
        Segments (and point bodies) from the anchor to the fairlead, as :func:`solve_line`.
    span_x, span_z
        Arrays (broadcast) of horizontal distance and height of the fairlead above the anchor [m].
    cb
        Seabed friction coefficient [-].
    max_strain
        Largest admissible axial strain [-].
    guess
        Optional ``(H0, V0)`` start arrays [N] (e.g. from a neighbouring grid point).
    anchor_height, seabed_slope_deg
        As :func:`solve_line`.

    Returns
    -------
    LineGridSolution
        Arrays of the broadcast shape, flattened to 1-D.
    """
    L, w, EA, P = line_arrays(segments)
    X, Z = (a.ravel().astype(float) for a in np.broadcast_arrays(np.atleast_1d(span_x),
                                                                 np.atleast_1d(span_z)))
    sol, reasons = _solve_batch(L[:, None], w[:, None], EA[:, None], P[:, None], X, Z, cb, max_strain,
                                anchor_height, seabed_slope_deg, guess)
    if raise_on_failure and not sol.converged.all():
        raise _batch_failure(sol, reasons, X, Z, L, w, EA, P, max_strain, anchor_height, seabed_slope_deg)
    return sol


# --------------------------------------------------------------------------------------------
# scalar API
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class CatenaryResult:
    """Static equilibrium of one line.

    Attributes
    ----------
    H_fairlead, V_fairlead
        Tension components at the fairlead [N]: the line pulls the fairlead toward the anchor
        (horizontally) and down.
    H_anchor, V_anchor
        Tension components at the anchor [N]: the line pulls the anchor toward the fairlead and
        up (``V_anchor < 0``: down, the line leaves a raised anchor downward). On a flat seabed
        ``V_anchor`` is 0 when the line rests on the seabed at the anchor.
    grounded_length
        Unstretched length resting on the seabed [m].
    stiffness
        2x2 [[dH/dx, dH/dz], [dV/dx, dV/dz]] at the fairlead [N/m] (docs/catenary.md for the
        one-sided choices at branch kinks).
    iterations
        Newton iterations (0 for the closed-form branches).
    branch
        Which configuration was found (docs/catenary.md): ``suspended``, ``touchdown``,
        ``touchdown, anchor slack``, ``touchdown, piled at the anchor``, ``U-shape``, ``slack``,
        ``slack, piled at the fairlead``, ``vertical``, ``seabed``, ``seabed-slack``, or
        ``fairlead on seabed, <branch of the reversed line>``.
    joint_tensions
        Tension magnitude [N] at the anchor and at the top of each segment (n_seg + 1 values,
        anchor first; the last is the fairlead). Computed on first access, as are the next two.
    joint_H, joint_V
        Horizontal and vertical tension components at the same points [N].
    profile
        ``(s, x, z)`` arrays: unstretched arc length from the anchor [m], horizontal distance
        from the anchor [m] and height above the anchor [m] of points along the line.
    """

    H_fairlead: float
    V_fairlead: float
    H_anchor: float
    V_anchor: float
    grounded_length: float
    stiffness: np.ndarray
    iterations: int
    branch: str = ""
    _detail: tuple = field(default=(), repr=False, compare=False)

    @property
    def tension(self) -> float:
        """Fairlead tension magnitude [N]."""
        return float(np.hypot(self.H_fairlead, self.V_fairlead))

    @cached_property
    def _points(self):
        line, sol, X, Z, n_points = self._detail
        if type(line) is tuple:                 # the fast path defers building the line
            line = _cs.Line(*line)
        (s, x, z), jH, jV = _cs.profile(line, sol, X, Z, n_points)
        return (np.array(s), np.array(x), np.array(z)), np.array(jH), np.array(jV)

    @property
    def profile(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return self._points[0]

    @property
    def joint_H(self) -> np.ndarray:
        return self._points[1]

    @property
    def joint_V(self) -> np.ndarray:
        return self._points[2]

    @property
    def joint_tensions(self) -> np.ndarray:
        return np.hypot(self._points[1], self._points[2])


def _result(line, sol, X, Z, n_points) -> CatenaryResult:
    """The frozen result, its fields set directly (the dataclass ``__init__`` costs a microsecond
    of the scalar path); ``line`` is a :class:`catenary_scalar.Line` or its arguments."""
    r = _new(CatenaryResult)
    d = r.__dict__
    d["H_fairlead"], d["V_fairlead"], d["H_anchor"], d["V_anchor"] = sol.H, sol.V, sol.H_A, sol.V_A
    d["grounded_length"], d["stiffness"], d["iterations"] = sol.grounded, np.array(sol.K), int(sol.iterations)
    d["branch"], d["_detail"] = sol.branch, (line, sol, X, Z, n_points)
    return r


_new = object.__new__


def _check_scalar(L, w, EA, P, X, Z, cb, max_strain, anchor_height, seabed_slope_deg):
    """:func:`_check` for one line, in plain floats (the scalar fast path)."""
    fin = math.isfinite
    if not all(0 < v < math.inf for v in L) or not all(0 < v < math.inf for v in EA) or not all(map(fin, w)) \
            or not all(map(fin, P)) or not (fin(X) and X >= 0) or not fin(Z) or not (fin(cb) and cb >= 0) \
            or not (fin(anchor_height) and anchor_height >= 0) or not (max_strain > 0) \
            or not (fin(seabed_slope_deg) and abs(seabed_slope_deg) <= MAX_SLOPE_DEG) \
            or Z + anchor_height - X * math.tan(math.radians(seabed_slope_deg)) < 0:
        _check(np.asarray(L), np.asarray(w), np.asarray(EA), np.array([X]), np.array([Z]), cb, max_strain,
               anchor_height, seabed_slope_deg, np.asarray(P))


def _solve_scalar(L, w, EA, P, span_x, span_z, cb, max_strain, anchor_height, seabed_slope_deg, n_points,
                  checked=False):
    X, Z = float(span_x), float(span_z)
    if not checked:
        _check_scalar(L, w, EA, P, X, Z, cb, max_strain, anchor_height, seabed_slope_deg)
    if len(L) == 1:
        sol = _cs.solve_single(X, Z, L[0], w[0], EA[0], float(cb), float(anchor_height), float(seabed_slope_deg))
        if sol is not None and sol.strain <= max_strain:
            return _result((L, w, EA, None, cb, anchor_height, seabed_slope_deg), sol, X, Z, n_points)
    line = _cs.Line(L, w, EA, P, cb, anchor_height, seabed_slope_deg)
    try:
        sol = _cs.solve(line, X, Z, max_strain)
    except _cs.NotCovered as err:
        what = _describe(X, Z, L, w, EA, P, anchor_height, seabed_slope_deg)
        why = str(err)
        if not any(w) and not any(P) and sum(L) > math.hypot(X, Z):
            why = (f"a weightless line ({sum(L):g} m) longer than its chord ({math.hypot(X, Z):g} m) is slack "
                   "with no tension and no determined shape (give w != 0 or a span the line reaches taut)")
        raise CatenaryError(f"no catenary solution for {what}: {why}") from None
    return _result(line, sol, X, Z, n_points)


def solve_line(segments, span_x, span_z, cb=0.0, *, anchor_height=0.0, seabed_slope_deg=0.0,
               max_strain=MAX_STRAIN, n_points=100) -> CatenaryResult:
    """Static equilibrium of a multi-segment line with seabed contact.

    Parameters
    ----------
    segments
        From the anchor to the fairlead: segments, each a mapping or an object with ``length``
        [m], ``w`` (submerged weight per length) [N/m] and ``EA`` [N]; between two segments a
        point body (:class:`PointBody`, or a mapping with ``weight`` [N] or ``buoyancy`` [N])
        may stand: a clump weight or a buoy at that connection.
    span_x
        Horizontal distance from the anchor to the fairlead [m], >= 0.
    span_z
        Height of the fairlead above the anchor [m]; negative allowed when the anchor stands
        above the seabed, as long as the fairlead is not below the seabed.
    cb
        Coulomb friction coefficient of the seabed [-]; it acts only with the anchor on the
        seabed (``anchor_height = 0``).
    anchor_height
        Height of the anchor above the seabed [m] (>= 0).
    seabed_slope_deg
        Slope of the seabed along the line [deg], positive rising from the anchor toward the
        fairlead (within +-45).
    max_strain
        Largest admissible axial strain of any segment [-].
    n_points
        Approximate number of profile points.

    Returns
    -------
    CatenaryResult

    Raises
    ------
    CatenaryError
        Bad inputs (named), fairlead below the seabed, strain above ``max_strain``, or no
        equilibrium in the solver's model (the message names the inputs and why).
    """
    L, w, EA, P = line_arrays(segments)
    return _solve_scalar(L.tolist(), w.tolist(), EA.tolist(), P.tolist(), span_x, span_z, cb, max_strain,
                         anchor_height, seabed_slope_deg, n_points)


def solve_segment(span_x, span_z, length, EA, w, cb=0.0, *, anchor_height=0.0, seabed_slope_deg=0.0,
                  max_strain=MAX_STRAIN, n_points=100) -> CatenaryResult:
    """Static equilibrium of one elastic segment (see :func:`solve_line`).

    Parameters
    ----------
    span_x, span_z
        Horizontal distance and height of the fairlead above the anchor [m].
    length
        Unstretched length [m].
    EA
        Axial stiffness [N].
    w
        Submerged weight per unstretched length [N/m] (may be 0 or negative).
    cb
        Seabed friction coefficient [-].
    anchor_height, seabed_slope_deg, max_strain, n_points
        As :func:`solve_line`.

    Returns
    -------
    CatenaryResult
    """
    X, Z, L, EA, w = float(span_x), float(span_z), float(length), float(EA), float(w)
    fin = math.isfinite
    # _check_scalar inlined for one segment (a microsecond of the closed-form branches' few)
    ok = 0.0 < L < math.inf and 0.0 < EA < math.inf and fin(w) and fin(X) and X >= 0.0 and fin(Z) \
        and fin(cb) and cb >= 0 and fin(anchor_height) and anchor_height >= 0 and max_strain > 0 \
        and fin(seabed_slope_deg) and abs(seabed_slope_deg) <= MAX_SLOPE_DEG \
        and Z + anchor_height - (X * math.tan(math.radians(seabed_slope_deg)) if seabed_slope_deg else 0.0) >= 0
    return _solve_scalar([L], [w], [EA], [], X, Z, cb, max_strain, anchor_height, seabed_slope_deg, n_points, ok)
