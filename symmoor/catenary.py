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
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from .errors import SymmoorError

__all__ = ["CatenaryError", "CatenaryResult", "LineGridSolution", "solve_segment", "solve_line",
           "solve_segments", "solve_line_grid", "segment_arrays", "line_extent"]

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


def _check(L, w, EA, X, Z, cb, max_strain):
    for name, arr, test, what in (("length", L, L > 0, "positive"), ("EA", EA, EA > 0, "positive"),
                                  ("w", w, np.isfinite(w), "finite")):
        bad = ~(test & np.isfinite(arr))
        if bad.any():
            raise CatenaryError(f"segment {name} must be {what}, got {arr[bad].ravel()[0]!r}")
    if not np.all(np.isfinite(X)) or np.any(X < 0):
        raise CatenaryError(f"span_x must be finite and >= 0, got {X[~(np.isfinite(X) & (X >= 0))][0]!r}")
    if not np.all(np.isfinite(Z)) or np.any(Z < 0):
        raise CatenaryError(f"span_z = {Z[~(np.isfinite(Z) & (Z >= 0))][0]!r} m: the fairlead is "
                            "below the seabed (anchor)")
    if not (np.isfinite(cb) and cb >= 0):
        raise CatenaryError(f"seabed friction cb must be >= 0, got {cb!r}")
    if not (max_strain > 0):
        raise CatenaryError(f"max_strain must be positive, got {max_strain!r}")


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


def _solve_arrays(L, w, EA, X, Z, cb=0.0, max_strain=MAX_STRAIN, guess=None, tol=1e-12):
    """Core vectorised solve; L, w, EA broadcast to ``(n_seg, n)``. No exceptions per point."""
    n = X.size
    L, w, EA = (np.broadcast_to(a, (L.shape[0], n)) for a in (L, w, EA))
    _check(L, w, EA, X, Z, cb, max_strain)
    Xs = np.maximum(X, 1e-9 * L.sum(0))               # a vertical line: tiny offset, H -> 0+
    H0, V0 = _initial_guess(L, w, EA, Xs, Z) if guess is None else guess
    H, V, ok, it = _newton(L, w, EA, Xs, Z, cb, np.asarray(H0, float), np.asarray(V0, float), tol=tol)
    _X, _Z, J, info = line_extent(H, V, L, w, EA, cb, detail=True)
    det = J[:, 0, 0] * J[:, 1, 1] - J[:, 0, 1] * J[:, 1, 0]
    K = np.stack([np.stack([J[:, 1, 1], -J[:, 0, 1]], -1), np.stack([-J[:, 1, 0], J[:, 0, 0]], -1)], -2)
    K = K / det[:, None, None]
    strain = (np.hypot(H[None, :], info["V_top"]) / EA).max(0)
    ok = ok & np.isfinite(H) & np.isfinite(V) & (strain <= max_strain)
    return LineGridSolution(H, V, info["H_anchor"], info["V_anchor"], info["L_ground"].sum(0), K,
                            ok, it, strain), info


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


def _failure(spans, L, w, EA, strain, max_strain, i):
    X, Z = spans
    lines = ", ".join(f"(L={L[k, i]:g} m, w={w[k, i]:g} N/m, EA={EA[k, i]:g} N)" for k in range(L.shape[0]))
    why = (f"largest strain {strain[i]:.3g} exceeds the limit {max_strain:g}" if strain[i] > max_strain
           else "Newton did not converge (e.g. a weightless line longer than the chord is slack)")
    return CatenaryError(f"no catenary solution for span_x={X[i]:g} m, span_z={Z[i]:g} m, "
                         f"segments [{lines}]: {why}")


def solve_segments(span_x, span_z, length, EA, w, cb=0.0, max_strain=MAX_STRAIN, raise_on_failure=True):
    """Vectorised solve of many independent lines, one per entry.

    Parameters
    ----------
    span_x, span_z
        Fairlead spans [m], shape ``(n,)``.
    length, EA, w
        Segment length [m], axial stiffness [N] and submerged weight [N/m]: shape ``(n,)`` for
        single-segment lines or ``(n_seg, n)`` (anchor segment first) for multi-segment lines.
    cb, max_strain
        As :func:`solve_line`.

    Returns
    -------
    LineGridSolution
    """
    X, Z = (np.atleast_1d(np.asarray(v, dtype=float)).ravel() for v in (span_x, span_z))
    X, Z = np.broadcast_arrays(X, Z)
    n = X.size
    Ln, EAn, wn = (np.broadcast_to(np.asarray(v, float) if np.ndim(v) == 2 else
                                   np.atleast_1d(np.asarray(v, float))[None], (np.shape(length)[0]
                                   if np.ndim(length) == 2 else 1, n)).copy() for v in (length, EA, w))
    sol, _ = _solve_arrays(Ln, wn, EAn, X.copy(), Z.copy(), cb, max_strain)
    if raise_on_failure and not sol.converged.all():
        i = int(np.nonzero(~sol.converged)[0][0])
        raise _failure((X, Z), Ln, wn, EAn, sol.max_strain, max_strain, i)
    return sol


def solve_line_grid(segments, span_x, span_z, cb=0.0, max_strain=MAX_STRAIN, raise_on_failure=True,
                    guess=None):
    """Solve one line at many fairlead positions at once (table building).

    Parameters
    ----------
    segments
        Segments from the anchor to the fairlead (mappings or objects with ``length`` [m],
        ``w`` [N/m], ``EA`` [N]).
    span_x, span_z
        Arrays (broadcast) of horizontal distance and height of the fairlead above the anchor [m].
    cb
        Seabed friction coefficient [-].
    max_strain
        Largest admissible axial strain [-].
    guess
        Optional ``(H0, V0)`` start arrays [N] (e.g. from a neighbouring grid point).

    Returns
    -------
    LineGridSolution
        Arrays of the broadcast shape, flattened to 1-D.
    """
    L, w, EA = segment_arrays(segments)
    X, Z = (a.ravel().astype(float) for a in np.broadcast_arrays(np.atleast_1d(span_x),
                                                                 np.atleast_1d(span_z)))
    sol, _ = _solve_arrays(L[:, None], w[:, None], EA[:, None], X, Z, cb, max_strain, guess)
    if raise_on_failure and not sol.converged.all():
        i = int(np.nonzero(~sol.converged)[0][0])
        Lb, wb, EAb = (np.broadcast_to(a[:, None], (L.size, X.size)) for a in (L, w, EA))
        raise _failure((X, Z), Lb, wb, EAb, sol.max_strain, max_strain, i)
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
        Tension components at the anchor [N]; ``V_anchor`` is 0 when part of the line rests on
        the seabed, positive when the line lifts off at the anchor.
    grounded_length
        Length resting on the seabed [m].
    stiffness
        2x2 [[dH/dx, dH/dz], [dV/dx, dV/dz]] at the fairlead [N/m].
    joint_tensions
        Tension magnitude [N] at the anchor, each joint and the fairlead (n_seg + 1 values,
        anchor first).
    joint_H, joint_V
        Horizontal and vertical tension components at the same points [N].
    profile
        ``(s, x, z)`` arrays: unstretched arc length from the anchor [m], horizontal distance
        from the anchor [m] and height above the seabed [m] of points along the line.
    iterations
        Newton iterations.
    """

    H_fairlead: float
    V_fairlead: float
    H_anchor: float
    V_anchor: float
    grounded_length: float
    stiffness: np.ndarray
    joint_tensions: np.ndarray
    joint_H: np.ndarray
    joint_V: np.ndarray
    profile: tuple[np.ndarray, np.ndarray, np.ndarray]
    iterations: int

    @property
    def tension(self) -> float:
        """Fairlead tension magnitude [N]."""
        return float(np.hypot(self.H_fairlead, self.V_fairlead))


def _profile(H, L, w, EA, info, n_points):
    """Points along the line from the anchor, from the solved per-segment data."""
    s_all, x_all, z_all = [0.0], [0.0], [0.0]
    s0 = x0 = z0 = 0.0
    nseg = L.shape[0]
    jH, jV = [float(info["H_anchor"][0])], [float(info["V_anchor"][0])]
    for i in range(nseg):
        Li, wi, EAi = float(L[i]), float(w[i]), float(EA[i])
        lg, Ls, Vt = float(info["L_ground"][i, 0]), float(info["L_susp"][i, 0]), float(info["V_top"][i, 0])
        m = max(int(n_points * Li / L.sum()), 4)
        if lg > 0.0:                                # seabed piece: tension falls toward the anchor
            Ttd = float(info["T_ground"][i, 0])
            sg = np.linspace(0.0, lg, m)
            u = lg - sg                             # distance from the touchdown side
            st_total = _seabed_stretch(Ttd, lg, wi, EAi, info["cb"])
            st_u = np.array([_seabed_stretch(Ttd, uu, wi, EAi, info["cb"]) for uu in u])
            xs = x0 + sg + (st_total - st_u)
            s_all += list(s0 + sg[1:])
            x_all += list(xs[1:])
            z_all += [0.0] * (m - 1)
            s0, x0 = s0 + lg, xs[-1]
        if Ls > 0.0:
            Vb = Vt - wi * Ls
            sg = np.linspace(0.0, Ls, m)[1:]
            dx, dz = _suspended(H, Vb + wi * sg, sg, wi, EAi)[:2]
            s_all += list(s0 + sg)
            x_all += list(x0 + dx)
            z_all += list(z0 + dz)
            s0, x0, z0 = s0 + Ls, x0 + float(dx[-1]), z0 + float(dz[-1])
        jH.append(H if Ls > 0.0 else float(info["T_ground"][i, 0]))
        jV.append(Vt if Ls > 0.0 else 0.0)
    return (np.array(s_all), np.array(x_all), np.array(z_all)), np.array(jH), np.array(jV)


def _seabed_stretch(Ttd, u, w, EA, cb):
    """Stretch of the seabed piece of length u next to the touchdown side at tension Ttd."""
    mu = cb * max(w, 0.0)
    if mu * u <= Ttd:
        return (Ttd * u - 0.5 * mu * u * u) / EA
    return Ttd * Ttd / (2.0 * mu * EA)


def solve_line(segments, span_x, span_z, cb=0.0, max_strain=MAX_STRAIN, n_points=100) -> CatenaryResult:
    """Static equilibrium of a multi-segment line with seabed contact.

    Parameters
    ----------
    segments
        Segments from the anchor to the fairlead, each a mapping or an object with
        ``length`` [m], ``w`` (submerged weight per length) [N/m] and ``EA`` [N].
    span_x
        Horizontal distance from the anchor to the fairlead [m], >= 0.
    span_z
        Height of the fairlead above the anchor (seabed) [m], >= 0.
    cb
        Coulomb friction coefficient of the seabed [-].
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
        Non-positive length or EA, fairlead below the seabed, strain above ``max_strain``, or no
        equilibrium (e.g. a weightless line longer than the chord); the message names the inputs.
    """
    L, w, EA = segment_arrays(segments)
    X, Z = np.array([float(span_x)]), np.array([float(span_z)])
    sol, info = _solve_arrays(L[:, None], w[:, None], EA[:, None], X, Z, cb, max_strain)
    if not sol.converged[0]:
        raise _failure((X, Z), L[:, None], w[:, None], EA[:, None], sol.max_strain, max_strain, 0)
    info["cb"] = cb
    H = float(sol.H_fairlead[0])
    prof, jH, jV = _profile(H, L, w, EA, info, n_points)
    return CatenaryResult(H, float(sol.V_fairlead[0]), float(sol.H_anchor[0]), float(sol.V_anchor[0]),
                          float(sol.grounded_length[0]), sol.stiffness[0], np.hypot(jH, jV), jH, jV,
                          prof, int(sol.iterations[0]))


def solve_segment(span_x, span_z, length, EA, w, cb=0.0, max_strain=MAX_STRAIN) -> CatenaryResult:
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
    max_strain
        Largest admissible axial strain [-].

    Returns
    -------
    CatenaryResult
    """
    return solve_line([{"length": length, "EA": EA, "w": w}], span_x, span_z, cb, max_strain)
