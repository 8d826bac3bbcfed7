"""Rope model ``creep``: polyester that creeps inside its catenary (theory §4.4, Kelvin form).

Each polyester segment is an elastic ``E0A`` rope whose unstretched length creeps. A material
element of unstretched length ``ds`` has the strain ``eps = T / E0A + eps_v`` with the creep
strain of the Kelvin form of the SLS (one Kelvin element per retardation time; a Wiechert rope
has several, the exact generalisation)::

    tau_c,j d(eps_v,j)/dt = dJ_j T_p - eps_v,j,      eps_v = sum_j eps_v,j

For the SLS ``tau_c = tau E0A / AE_inf`` and ``dJ = 1/AE_inf - 1/E0A``. ``T_p`` is the segment's
mean tension over its length; since the creep law is linear in ``T``, the segment's mean creep
strain obeys it exactly with the mean tension, and one state per segment (per arm) keeps the
segment's total creep length ``L_p eps_v``.

The tension comes from the catenary of the current geometry and creep strain, tabulated: for a
creep strain ``e`` the polyester is solved by :mod:`symmoor.catenary` as a segment of unstretched
length ``L_p (1 + e)``, stiffness ``E0A (1 + e)`` and weight ``w / (1 + e)`` per length, which is
exactly the strain sum above (stretched element ``ds (1 + e + T / E0A)``, weight conserved).
At steady state ``eps_v = dJ T`` and the element is ``ds (1 + T / AE_inf)``: the static line,
up to the along-segment variation of the tension that one state averages.

The table (:class:`CreepTable`) is a cubic B-spline over (horizontal fairlead-anchor distance
``r``, fairlead height ``h``, creep strain ``e``) with three outputs ``H, V, T_p`` [N], constant
data in the graph. Why a table and not the catenary solved in the graph (the segment end forces
as algebraic variables): docs/creep.md.

References
----------
OMAE2010-20040 (Kim, Kyoung & Sablok) Eqs 1-5 and 16; theory §§1.5, 4.4 and 5.4;
symbols in docs/notation.md.
"""

from __future__ import annotations

import hashlib
import json
import logging
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

import casadi as ca
import numpy as np
from scipy.interpolate import make_interp_spline
from scipy.optimize import brentq, fsolve

from .catenary import line_extent, segment_arrays, solve_line
from .dae import Block, assemble, sym, time
from .errors import ModelError
from .linear import equilibrium, linearize
from .lineforce import line_force_block
from .material import Wiechert
from .mooring import LineSpec, fairlead_position
from .tables import H_MARGIN, H_STEP, R_MARGIN, R_STEP, TableRangeWarning, _solve_table, cache_dir, line_grid

__all__ = ["CreepTable", "build_creep_table", "creep_tables", "creep_line_block", "kelvin_arms",
           "polyester_index", "creeped_segments", "segment_mean_tensions", "relaxed_creep",
           "single_line_model", "line_stiffness", "DistributedLine", "E_STEP", "E_MAX_FRACTION"]

log = logging.getLogger(__name__)

_VERSION = "symmoor-creep-tables-1"
#: creep-strain step of the table grid [-]
E_STEP = 2.5e-3
#: the creep-strain axis spans 0 .. dJ_total * E_MAX_FRACTION * MBL of the polyester
E_MAX_FRACTION = 1.0
_GL_T, _GL_W = np.polynomial.legendre.leggauss(12)
_GL_T, _GL_W = 0.5 * (_GL_T + 1.0), 0.5 * _GL_W


# --------------------------------------------------------------------------------------------
# material: Kelvin (retardation) form of the rope law
# --------------------------------------------------------------------------------------------
def kelvin_arms(segment, arms: Sequence[tuple[float, float]] | None = None
                ) -> list[tuple[float, float]]:
    """Creep-compliance increments and retardation times ``[(dJ_j [1/N], tau_c,j [s]), ...]``.

    ``arms=None``: the segment's SLS, one arm ``(1/AE_inf - 1/E0A, tau E0A / AE_inf)``.
    ``arms``: Wiechert arms ``[(r_k, tau_k), ...]`` (Maxwell form, ``r_k = EA_k / AE_inf``,
    as ``[rope] wiechert_r`` / ``wiechert_tau_s``); their creep compliance
    ``J(t) = 1/E0A + sum_j dJ_j (1 - exp(-t / tau_c,j))`` is the exact Kelvin form.
    """
    if segment.E0A is None:
        raise ModelError(f"segment {segment.name!r} is not viscoelastic (no E0A)")
    Ei = float(segment.EA)
    if arms is None:
        E0, tau = float(segment.E0A), float(segment.tau)
        return [(1.0 / Ei - 1.0 / E0, tau * E0 / Ei)]
    w = Wiechert(Ei, [(float(r) * Ei, float(t)) for r, t in arms])
    lam, c = w.retardation()
    return [(float(cj), float(lj)) for cj, lj in zip(c, lam)]


def polyester_index(line) -> int:
    """Index (anchor first) of the line's one viscoelastic segment; ``-1`` for a line without.

    Raises
    ------
    ModelError
        For a line with more than one viscoelastic segment (one creep axis per table).
    """
    idx = [i for i, s in enumerate(line.segments) if s.E0A is not None]
    if len(idx) > 1:
        raise ModelError(f"line {line.name!r}: the creep model takes one polyester segment per "
                         f"line, got {len(idx)} ({[line.segments[i].name for i in idx]})")
    return idx[0] if idx else -1


def creeped_segments(segments: Sequence, k: int, e: float) -> list:
    """The segments with segment ``k`` as an ``E0A`` rope of creep strain ``e`` [-]."""
    s = segments[k]
    out = list(segments)
    out[k] = replace(s, length=s.length * (1.0 + e), EA=s.E0A * (1.0 + e), w=s.w / (1.0 + e))
    return out


# --------------------------------------------------------------------------------------------
# mean tension of a segment from the solved catenary
# --------------------------------------------------------------------------------------------
def segment_mean_tensions(H, V, L, w, EA, cb: float = 0.0) -> np.ndarray:
    """Mean tension over each segment's unstretched length [N], shape ``(n_seg, n)``.

    ``H, V`` (n,) fairlead tensions, ``L, w, EA`` (n_seg, n) or (n_seg, 1) as
    :func:`symmoor.catenary.line_extent`. Suspended part: Gauss-Legendre (12 points) of
    ``sqrt(H^2 + V(s)^2)``; seabed part: the exact mean of the friction-reduced tension.
    """
    H = np.asarray(H, float)
    _, _, _, info = line_extent(H, V, L, w, EA, cb, detail=True)
    Lb, wb = (np.broadcast_to(a, info["V_top"].shape) for a in (L, w))
    Ls, lg, Vt, Tg = info["L_susp"], info["L_ground"], info["V_top"], info["T_ground"]
    Vb = Vt - wb * Ls
    s = Vb[..., None] + (wb * Ls)[..., None] * _GL_T          # V along the suspended part
    susp = Ls * np.sum(_GL_W * np.hypot(H[None, :, None], s), axis=-1)
    mu = cb * np.maximum(wb, 0.0)
    full = Tg - mu * lg >= 0.0
    musafe = np.where(mu > 0, mu, 1.0)
    ground = np.where(full, Tg * lg - 0.5 * mu * lg * lg, Tg * Tg / (2.0 * musafe))
    ground = np.where(lg > 0, ground, 0.0)
    return (susp + ground) / Lb


# --------------------------------------------------------------------------------------------
# tables over (r, h, e)
# --------------------------------------------------------------------------------------------
_INTERPOLANTS: dict[str, ca.Function] = {}


@dataclass(frozen=True)
class CreepTable:
    """Fairlead force and polyester mean tension of one line over ``(r, h, e)``.

    Attributes
    ----------
    name
        Line name.
    r, h, e
        Grid: horizontal fairlead-anchor distance [m], fairlead height above the anchor [m],
        creep strain of the polyester [-].
    H, V, Tp
        Horizontal and vertical fairlead tension and the polyester's mean tension [N],
        arrays of shape ``(len(r), len(h), len(e))``.
    anchor
        Anchor position, global axes [m] (3,).
    key
        Hash of the segments, friction and grid.
    line
        The :class:`~symmoor.mooring.LineSpec`.
    """

    name: str
    r: np.ndarray
    h: np.ndarray
    e: np.ndarray
    H: np.ndarray
    V: np.ndarray
    Tp: np.ndarray
    anchor: np.ndarray = field(default_factory=lambda: np.zeros(3))
    key: str = ""
    line: LineSpec | None = None

    @property
    def spec(self) -> LineSpec:
        """:attr:`line`, required (see :attr:`symmoor.tables.LineTable.spec`)."""
        if self.line is None:
            raise ModelError(f"creep table {self.name!r} was built without its LineSpec "
                             f"(build it with creep_tables)")
        return self.line

    @cached_property
    def interpolant(self) -> ca.Function:
        """``[r; h; e]`` (3) -> ``[H; V; T_p]`` (3) [N], cubic B-spline (shared per key)."""
        hit = _INTERPOLANTS.get(self.key) if self.key else None
        if hit is not None:
            return hit
        f = _tensor_bspline(f"creep_{self.key[:12] or self.name}", (self.r, self.h, self.e),
                            np.stack([self.H, self.V, self.Tp], -1))
        if self.key:
            _INTERPOLANTS[self.key] = f
        return f

    def symbolic(self, r, h, e):
        """``(H, V, T_p)`` [N] as CasADi expressions."""
        out = self.interpolant(ca.vertcat(r, h, e))
        return out[0], out[1], out[2]

    def guard(self, r, h, e):
        """Range margin [-], positive inside the grid (numbers or CasADi expressions)."""
        m = []
        for v, g in ((r, self.r), (h, self.h), (e, self.e)):
            d = g[-1] - g[0]
            m += [(v - g[0]) / d, (g[-1] - v) / d]
        if any(isinstance(v, (ca.MX, ca.SX, ca.DM)) for v in m):
            out = m[0]
            for v in m[1:]:
                out = ca.fmin(out, v)
            return out
        return np.min(np.array(np.broadcast_arrays(*m)), axis=0)

    def evaluate(self, r, h, e) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Interpolated ``(H, V, T_p)`` [N] at numeric points (broadcast); warns outside."""
        r, h, e = np.broadcast_arrays(*(np.asarray(v, float) for v in (r, h, e)))
        if np.any(self.guard(r, h, e) < 0):
            warnings.warn(f"creep table {self.name!r} queried outside its range r in "
                          f"[{self.r[0]:.6g}, {self.r[-1]:.6g}] m, h in [{self.h[0]:.6g}, "
                          f"{self.h[-1]:.6g}] m, e in [{self.e[0]:.4g}, {self.e[-1]:.4g}]; "
                          "the B-spline returns 0 there", TableRangeWarning, stacklevel=2)
        pts = np.vstack([r.ravel(), h.ravel(), e.ravel()])
        out = np.asarray(self.interpolant.map(pts.shape[1])(pts))
        return tuple(out[k].reshape(r.shape) for k in range(3))


def _tensor_bspline(name: str, grid, data) -> ca.Function:
    """Cubic not-a-knot tensor-product B-spline interpolating ``data`` (grid shape + (n_out,)).

    The coefficients come from scipy's separable 1-D solves (``make_interp_spline`` along each
    axis), so building a 3-D table takes milliseconds, where ``casadi.interpolant`` took
    5.5 s for the paper's 101 x 11 x 19 x 3 table; the graph holds ``casadi.bspline`` with
    these constant coefficients (column-major, outputs fastest).
    """

    C = np.asarray(data, float)
    knots = []
    for ax, g in enumerate(grid):
        sp = make_interp_spline(np.asarray(g, float), C, k=3, axis=ax)
        C = np.moveaxis(sp.c, 0, ax)
        knots.append([float(v) for v in sp.t])
    n_out = C.shape[-1]
    coef = np.moveaxis(C, -1, 0).ravel(order="F")
    x = ca.MX.sym("x", len(grid))
    y = ca.bspline(x, ca.DM(coef), knots, [3] * len(grid), n_out, {})
    return ca.Function(name, [x], [y], ["x"], ["y"])


def _key(segments, k, cb, r, h, e) -> str:
    payload = {"v": _VERSION, "cb": float(cb), "k": int(k),
               "seg": [[float(s.length), float(s.w), float(s.EA), float(s.E0A or 0.0)]
                       for s in segments],
               "r": np.asarray(r, float).tolist(), "h": np.asarray(h, float).tolist(),
               "e": np.asarray(e, float).tolist()}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:24]


def _refuse_unsupported_geometry(line) -> None:
    """The creep tables solve a flat seabed with the anchor on it and no point bodies; say so
    rather than tabulate a different line (clump weights, buoys, raised anchors, slopes)."""
    what = []
    if line.points:
        what.append(f"{len(line.points)} point bod{'y' if len(line.points) == 1 else 'ies'} "
                    "([[mooring.point]])")
    if line.anchor_height != 0.0:
        what.append(f"anchor_height {line.anchor_height:g} m")
    if line.seabed_slope_deg != 0.0:
        what.append(f"seabed_slope_deg {line.seabed_slope_deg:g}")
    if what:
        raise ModelError(f"line {line.name!r}: the creep model covers lines on a flat seabed with "
                         f"the anchor on it and no point bodies; this line has {', '.join(what)} "
                         f"(use a lumped rope model for it)")


def creep_grid(line, e_step: float = E_STEP, arms=None) -> np.ndarray:
    """Creep-strain axis [-]: 0 to the steady creep at ``E_MAX_FRACTION`` of the polyester's MBL."""
    k = polyester_index(line)
    seg = line.segments[k]
    dJ = sum(a for a, _ in kelvin_arms(seg, arms))
    top = dJ * E_MAX_FRACTION * seg.MBL
    n = max(int(np.ceil(top / e_step)), 4) + 1
    return np.linspace(0.0, top, n)


def build_creep_table(line, cb: float = 0.0, *, r=None, h=None, e=None, span=None,
                      r_margin: float = R_MARGIN, h_margin: float = H_MARGIN,
                      r_step: float = R_STEP, h_step: float = H_STEP, e_step: float = E_STEP,
                      cache: bool = True, directory: str | Path | None = None) -> CreepTable:
    """Creep table of one line (its one polyester segment creeping).

    ``span``: the zero-offset ``(r0, h0)`` [m] the default grid is centred on (as the static
    tables, :func:`symmoor.tables.line_grid`); ``r``, ``h``, ``e`` give the grid directly.
    """
    k = polyester_index(line)
    if k < 0:
        raise ModelError(f"line {line.name!r} has no polyester segment to creep")
    _refuse_unsupported_geometry(line)
    if r is None or h is None:
        r0, h0 = span
        r, h = line_grid(r0, h0, r_margin, h_margin, r_step, h_step)
    e = creep_grid(line, e_step) if e is None else np.asarray(e, float)
    r, h = np.asarray(r, float), np.asarray(h, float)
    key = _key(line.segments, k, cb, r, h, e)
    path = Path(directory or cache_dir()) / f"creep-{key}.npz"
    anchor = np.asarray(line.anchor, float)
    if cache and path.is_file():
        try:
            with np.load(path) as f:
                if str(f["key"]) == key:
                    return CreepTable(line.name, r, h, e, f["H"], f["V"], f["Tp"], anchor, key, line)
        except (OSError, ValueError, KeyError) as err:
            log.warning("ignoring unreadable creep table cache %s: %s", path, err)
    shape = (r.size, h.size, e.size)
    H, V, Tp = (np.empty(shape) for _ in range(3))
    R, Hh = np.meshgrid(r, h, indexing="ij")
    for j, ej in enumerate(e):
        segs = creeped_segments(line.segments, k, float(ej))
        Hj, Vj = _solve_table(segs, cb, r, h)
        L, w, EA = segment_arrays(segs)
        Tm = segment_mean_tensions(Hj.ravel(), Vj.ravel(), L[:, None], w[:, None], EA[:, None], cb)
        H[:, :, j], V[:, :, j], Tp[:, :, j] = Hj, Vj, Tm[k].reshape(R.shape)
    t = CreepTable(line.name, r, h, e, H, V, Tp, anchor, key, line)
    if cache:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(path.name + ".tmp.npz")
            np.savez(tmp, H=H, V=V, Tp=Tp, key=np.array(key))
            tmp.replace(path)
        except OSError as err:
            log.warning("could not write creep table cache %s: %s", path, err)
    return t


def creep_tables(mooring, tables=None, **kw) -> tuple[CreepTable, ...]:
    """Creep tables of every line of ``mooring`` on the grids of its static ``tables`` (if given)."""
    out: list[CreepTable] = []
    done: dict[tuple, CreepTable] = {}
    for i, line in enumerate(mooring.lines):
        grid = {"r": tables[i].r, "h": tables[i].h} if tables is not None else \
            {"span": mooring.span(line)}
        sig = (tuple(line.segments), np.asarray(grid.get("r", grid.get("span"))).tobytes())
        if sig in done:
            t0 = done[sig]
            out.append(replace(t0, name=line.name, anchor=np.asarray(line.anchor, float), line=line))
            continue
        t = build_creep_table(line, mooring.cb, **grid, **kw)
        done[sig] = t
        out.append(t)
    return tuple(out)


def relaxed_creep(ctable: CreepTable, r: float, h: float, arms) -> np.ndarray:
    """Creep strains ``eps_v,j`` [-] relaxed at ``(r, h)``: ``eps_v,j = dJ_j T_p(r, h, sum eps_v)``."""

    dJ = np.array([a for a, _ in arms])
    g = lambda e: e - dJ.sum() * float(ctable.evaluate(r, h, e)[2])   # increasing in e
    lo, hi = float(ctable.e[0]), float(ctable.e[-1])
    if not g(lo) < 0 < g(hi):
        raise ModelError(f"line {ctable.name!r}: no relaxed creep strain on the table's axis "
                         f"[{lo:.4g}, {hi:.4g}] at r = {r:.6g} m, h = {h:.6g} m")
    e = brentq(g, lo, hi, xtol=1e-15, rtol=1e-14)
    Tp = float(ctable.evaluate(r, h, e)[2])
    return dJ * Tp


# --------------------------------------------------------------------------------------------
# the line block
# --------------------------------------------------------------------------------------------
def creep_line_block(name: str, ctable: CreepTable, fairlead_global, *, static_table=None,
                     reference=None, arms: Sequence[tuple[float, float]] | None = None,
                     pose0=None) -> Block:
    """Fairlead force of one ``creep`` line as a :class:`~symmoor.dae.Block`.

    Parameters
    ----------
    name
        Block name, e.g. ``"line1"``.
    ctable
        The line's :class:`CreepTable` (its ``line`` gives the polyester and the anchor).
    fairlead_global
        Fairlead position in global axes [m], an MX 3-vector.
    static_table
        The line's static :class:`~symmoor.tables.LineTable` for the output ``tension_qs``
        (omitted: no ``tension_qs`` output).
    reference
        Point about which ``moment`` is taken [m] (default the origin).
    arms
        Wiechert arms ``[(r_k, tau_k), ...]`` (Maxwell form) for one creep strain per
        retardation time (:func:`kelvin_arms`); default the polyester's SLS.
    pose0
        ``(r, h)`` [m] at which the creep starts relaxed (default the zero-offset span).

    Returns
    -------
    Block
        x: ``eps_v`` [-] (one per arm). p: ``intact`` [-], ``dJ`` [1/N] and ``tau_c`` [s]
        (one per arm). out: ``tension``, ``tension_p`` (polyester mean tension),
        ``tension_qs`` [N], ``force`` (3) [N], ``moment`` (3) [N m], ``creep`` (total creep
        strain) [-], ``range_ok``, ``range_margin`` [-].
    """
    line = ctable.spec
    seg = line.segments[polyester_index(line)]
    ka = kelvin_arms(seg, arms)
    n = len(ka)
    f = fairlead_global if isinstance(fairlead_global, ca.MX) else \
        ca.vertcat(*[fairlead_global[i] for i in range(3)])
    ref = ca.MX.zeros(3) if reference is None else reference
    ax, ay, az = (float(v) for v in ctable.anchor)
    dx, dy = ax - f[0], ay - f[1]
    r = ca.sqrt(dx * dx + dy * dy)
    h = f[2] - az
    ev = sym(name, "eps_v", n)
    e = ca.sum1(ev)
    H, V, Tp = ctable.symbolic(r, h, e)
    T = ca.sqrt(H * H + V * V)
    intact = sym(name, "intact")
    pdJ, ptc = sym(name, "dJ", n), sym(name, "tau_c", n)
    F = intact * ca.vertcat(H * dx / r, H * dy / r, -V)
    M = ca.cross(f - ref, F)
    margin = ctable.guard(r, h, e)
    out = {"tension": intact * T, "tension_p": intact * Tp}
    if static_table is not None:
        out["tension_qs"] = static_table.tension(r, h)
    out.update({"force": F, "moment": M, "creep": e,
                "range_ok": ca.if_else(margin >= 0, 1.0, 0.0), "range_margin": margin})
    r0, h0 = pose0 if pose0 is not None else _span(line)
    values = {"intact": 1.0, "dJ": np.array([a for a, _ in ka]),
              "tau_c": np.array([t for _, t in ka]), "eps_v": relaxed_creep(ctable, r0, h0, ka)}
    units = {"intact": "-", "dJ": "1/N", "tau_c": "s", "eps_v": "-", "tension": "N",
             "tension_p": "N", "tension_qs": "N", "force": "N", "moment": "N*m", "creep": "-",
             "range_ok": "-", "range_margin": "-"}
    # a broken line keeps its creep memory relaxing with zero tension
    ode = {"eps_v": (pdJ * intact * Tp - ev) / ptc}
    return Block(name, x={"eps_v": ev}, p={"intact": intact, "dJ": pdJ, "tau_c": ptc}, ode=ode,
                 out=out, nominal={"eps_v": 1e-2}, units=units, values=values)


def _span(line) -> tuple[float, float]:

    fl = fairlead_position(np.zeros(6), line.fairlead_body)
    a = np.asarray(line.anchor, float)
    return float(np.hypot(a[0] - fl[0], a[1] - fl[1])), float(fl[2] - a[2])


# --------------------------------------------------------------------------------------------
# one line under prescribed fairlead motion
# --------------------------------------------------------------------------------------------
def single_line_model(line, static_table, rope_model: str = "creep", *, ctable=None,
                      harmonic: bool = False, arms=None, pose=None, **line_kw):
    """One line whose fairlead moves horizontally away from its anchor by ``dr`` [m].

    ``harmonic=False``: ``dr`` is the input ``motion.dr`` [m]. ``harmonic=True``:
    ``dr = motion.amplitude sin(motion.omega t)`` with both parameters [m, rad/s], so that
    IDAS integrates smooth forcing (no input steps). The line's block is ``line``
    (:func:`creep_line_block` or :func:`symmoor.lineforce.line_force_block`, which also
    take ``line_kw``, e.g. ``r0=``, ``tau=``); outputs ``line.tension`` [N] etc. The fairlead
    moves from its position at the hull ``pose`` (6, default zero offset) along the
    horizontal direction away from the anchor; the rope starts relaxed at ``dr = 0``.
    """


    base = fairlead_position(np.zeros(6) if pose is None else np.asarray(pose, float),
                             line.fairlead_body)
    a = np.asarray(line.anchor, float)
    d = np.r_[a[:2] - base[:2], 0.0]
    d /= np.linalg.norm(d)                                            # fairlead -> anchor
    r0, h0 = float(np.hypot(*(a[:2] - base[:2]))), float(base[2] - a[2])
    blocks = []
    if harmonic:
        amp, om = sym("motion", "amplitude"), sym("motion", "omega")
        dr = amp * ca.sin(om * time())
        blocks.append(Block("motion", p={"amplitude": amp, "omega": om},
                            values={"amplitude": 0.0, "omega": 2 * np.pi / 120.0},
                            units={"amplitude": "m", "omega": "rad/s"}, out={"dr": dr}))
    else:
        dr = sym("motion", "dr")
        blocks.append(Block("motion", u={"dr": dr}, values={"dr": 0.0}, units={"dr": "m"}))
    fl = ca.DM(base) - dr * ca.DM(d)
    if rope_model == "creep":
        ct = ctable if ctable is not None else \
            build_creep_table(line, r=static_table.r, h=static_table.h)
        blocks.append(creep_line_block("line", ct, fl, static_table=static_table, arms=arms,
                                       pose0=(r0, h0), **line_kw))
    else:
        kw = {"arms": arms} if arms is not None else {}
        if rope_model in ("sls", "wiechert", "general"):
            kw["T0"] = float(static_table.tension(r0, h0))                # relaxed at dr = 0
        blocks.append(line_force_block("line", static_table, fl, rope_model, **kw, **line_kw))
    return assemble(blocks, name=f"line_{rope_model}")


def line_stiffness(dae, periods, p=None) -> np.ndarray:
    """Complex line stiffness ``dT/dr`` [N/m] at ``periods`` [s] from the linearised
    :func:`single_line_model` at ``dr = 0`` with the rope relaxed (restoring sign: positive)."""

    op = equilibrium(dae, p, u={"motion.dr": 0.0})
    lm = linearize(dae, op, inputs=["motion.dr"], outputs=["line.tension"])
    return lm.frequency_response(np.atleast_1d(np.asarray(periods, float)))[:, 0, 0]


# --------------------------------------------------------------------------------------------
# distributed reference: the polyester as N sub-segments, each creeping on its own tension
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class DistributedLine:
    """Quasi-static line whose polyester is ``N`` sub-segments with their own creep strains.

    The oracle of the one-state ``creep`` line (docs/creep.md): numpy catenary
    (:func:`symmoor.catenary.solve_line`), each sub-segment's tension the mean of its two end
    tensions, creep ``tau_c de_k/dt = dJ T_k - e_k`` per sub-segment (SLS), derivatives by
    central differences. Independent of the tables and of the graph.
    """

    line: LineSpec
    n: int
    cb: float = 0.0

    @cached_property
    def _law(self):
        k = polyester_index(self.line)
        (dJ, tc), = kelvin_arms(self.line.segments[k])
        return k, dJ, tc

    def segments(self, e) -> list:
        """Segments with the polyester split into ``n`` creeping sub-segments."""
        k, _, _ = self._law
        segs = list(self.line.segments)
        p = segs[k]
        sub = [replace(p, name=f"{p.name}_{j}", length=p.length / self.n * (1 + ej),
                       EA=p.E0A * (1 + ej), w=p.w / (1 + ej)) for j, ej in enumerate(e)]
        return segs[:k] + sub + segs[k + 1:]

    def solve(self, r: float, h: float, e) -> tuple[float, np.ndarray]:
        """Fairlead tension [N] and the sub-segments' tensions [N] (n,)."""
        s = solve_line(self.segments(e), r, h, self.cb, n_points=4)
        k, _, _ = self._law
        jt = s.joint_tensions[k:k + self.n + 1]
        return float(s.tension), 0.5 * (jt[:-1] + jt[1:])

    def relaxed(self, r: float, h: float) -> np.ndarray:
        """Creep strains at rest: ``e_k = dJ T_k(e)`` (Newton with a difference Jacobian)."""
        _, dJ, _ = self._law
        T0 = self.solve(r, h, np.zeros(self.n))[1]
        g = lambda e: (e - dJ * self.solve(r, h, e)[1]) / (dJ * T0.mean())
        e, _, ok, msg = fsolve(g, dJ * T0 * 0.7, full_output=True, xtol=1e-13)
        if ok != 1:
            raise ModelError(f"distributed reference: no relaxed creep at r = {r:g} m: {msg}")
        return e

    def stiffness(self, r: float, h: float, periods, dr: float = 0.05, de: float = 1e-6
                  ) -> np.ndarray:
        """Complex stiffness ``dT/dr`` [N/m] at ``periods`` [s], linearised at rest at ``(r, h)``."""
        _, dJ, tc = self._law
        e = self.relaxed(r, h)
        Tp_, Tk_p = self.solve(r + dr, h, e)
        Tm_, Tk_m = self.solve(r - dr, h, e)
        D, B = (Tp_ - Tm_) / (2 * dr), dJ * (Tk_p - Tk_m) / (2 * dr) / tc
        C = np.empty(self.n)
        A = np.empty((self.n, self.n))
        for j in range(self.n):
            ep, em = e.copy(), e.copy()
            ep[j] += de
            em[j] -= de
            (a1, k1), (a2, k2) = self.solve(r, h, ep), self.solve(r, h, em)
            C[j] = (a1 - a2) / (2 * de)
            A[:, j] = dJ * (k1 - k2) / (2 * de) / tc
        A -= np.eye(self.n) / tc
        w = 2 * np.pi / np.atleast_1d(np.asarray(periods, float))
        return np.array([D + C @ np.linalg.solve(1j * wi * np.eye(self.n) - A, B) for wi in w])
