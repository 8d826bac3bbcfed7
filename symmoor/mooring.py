"""Mooring system: line layout, anchors, restoring force and stiffness.

Axes (docs/conventions.md): origin at the still-water line above the spar centre at rest, z up,
x toward the paper's upwind side (the environment travels toward -x), azimuths counter-clockwise
from +x, from the spar centre toward the anchor. A rigid-body pose is
``(surge, sway, heave, roll, pitch, yaw)`` [m, m, m, rad, rad, rad]; a body point ``b`` goes to
``p = (surge, sway, heave) + R b`` with ``R = Rz(yaw) Ry(pitch) Rx(roll)``.

The system's generalized mooring force is the 6-vector ``[F; M]``: the sum of the line forces
on the hull [N] and their moment [N m] about the displaced body origin
``(surge, sway, heave)``, both in global axes. Its stiffness ``K = -d[F; M]/d(pose)`` comes
from the interpolant graph by automatic differentiation.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import cast
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import casadi as ca
import numpy as np
from scipy.optimize import brentq

from .caseio import Table, embedded_case_path, read_toml
from .catenary import CatenaryError, PointBody, solve_line, solve_line_grid
from .errors import CaseError
from .kinematics import DOFS, fairlead_position, rotation_matrix
from .lineforce import LINE_MODELS, line_force_block
from .lines import SegmentSpec, segment_from_table
from .tables import LineTables, build_tables

__all__ = ["LineSpec", "MooringSpec", "rotation_matrix", "fairlead_position", "restoring_function",
           "restoring_force", "stiffness_matrix", "solve_anchor_radius", "KIM2010_MOORING",
           "paper_mooring", "paper_tables", "pretensions", "restoring_curve", "warn_table_range", "line_profiles",
           "line_force_block", "LINE_MODELS", "DOF"]

#: embedded mooring fragment of the paper case (OMAE2010-20040)
KIM2010_MOORING = "kim2010_spar.toml"  # the mooring section of the embedded paper case
DOF = DOFS  # the pose order (symmoor.kinematics)


@dataclass(frozen=True)
class LineSpec:
    """One mooring line (SI).

    Attributes
    ----------
    name
        Line name (``"line1"``).
    azimuth
        Direction from the spar centre toward the anchor, counter-clockwise from +x [rad].
    fairlead_body
        Fairlead in the hull frame (origin at the still-water line on the spar axis) [m] (3,).
    anchor
        Anchor on the seabed, global axes [m] (3,).
    segments
        :class:`~symmoor.lines.SegmentSpec` from the anchor to the fairlead.
    pretension
        Fairlead tension at the zero-offset pose [N].
    anchor_height
        Height of the anchor above the seabed [m] (0: on the seabed, where the seabed
        friction acts).
    seabed_slope_deg
        Slope of the seabed along the line [deg], positive rising from the anchor toward the
        fairlead.
    points
        Point bodies at connections: ``((i, PointBody), ...)`` with ``i`` the 0-based index of
        the segment the body follows (clump weight: positive weight; buoy: negative).
    """

    name: str
    azimuth: float
    fairlead_body: tuple[float, float, float]
    anchor: tuple[float, float, float]
    segments: tuple[SegmentSpec, ...]
    pretension: float
    anchor_height: float = 0.0
    seabed_slope_deg: float = 0.0
    points: tuple = ()

    @property
    def items(self) -> list:
        """Segments with the point bodies between them, anchor first (for :mod:`symmoor.catenary`)."""
        out = []
        for i, s in enumerate(self.segments):
            out.append(s)
            out += [p for k, p in self.points if k == i]
        return out

    @property
    def catenary_kwargs(self) -> dict:
        """Seabed geometry keywords of :func:`symmoor.catenary.solve_line` for this line."""
        return {"anchor_height": self.anchor_height, "seabed_slope_deg": self.seabed_slope_deg}

    @property
    def length(self) -> float:
        """Total unstretched length [m]."""
        return float(sum(s.length for s in self.segments))

    @property
    def MBL(self) -> float:
        """Breaking load of the weakest segment [N]."""
        return float(min(s.MBL for s in self.segments))

    def _visco(self) -> list[SegmentSpec]:
        return [s for s in self.segments if s.E0A is not None]

    @property
    def r0(self) -> float:
        """Storm-to-static stiffness ratio E0A / AE_inf of the polyester [-] (1 without)."""
        v = self._visco()
        if not v:
            return 1.0
        ratios = {round(cast(float, s.E0A) / s.EA, 12) for s in v}    # _visco: E0A given
        if len(ratios) > 1:
            raise CaseError(f"line {self.name!r}: polyester segments with different E0A/AE_inf "
                            f"{sorted(ratios)} are not one lumped SLS (docs/theory.md §4.2)")
        return float(cast(float, v[0].E0A) / v[0].EA)

    @property
    def tau(self) -> float | None:
        """Relaxation time of the polyester [s] (``None`` without polyester)."""
        v = self._visco()
        if not v:
            return None
        taus = {cast(float, s.tau) for s in v}     # a segment with E0A has its tau
        if len(taus) > 1:
            raise CaseError(f"line {self.name!r}: polyester segments with different tau {sorted(taus)}")
        return float(cast(float, v[0].tau))


@dataclass(frozen=True)
class MooringSpec:
    """A mooring system (SI).

    Attributes
    ----------
    water_depth
        Water depth [m]; the seabed is at ``z = -water_depth``.
    lines
        :class:`LineSpec` in line order.
    cb
        Seabed friction coefficient [-].
    """

    water_depth: float
    lines: tuple[LineSpec, ...]
    cb: float = 0.0

    def span(self, line: LineSpec, pose=None) -> tuple[float, float]:
        """``(r, h)`` [m]: horizontal fairlead-anchor distance and fairlead height above the anchor."""
        f = fairlead_position(np.zeros(6) if pose is None else pose, line.fairlead_body)
        a = np.asarray(line.anchor)
        return float(np.hypot(a[0] - f[0], a[1] - f[1])), float(f[2] - a[2])

    def line(self, name: str) -> LineSpec:
        """The line called ``name``."""
        for ln in self.lines:
            if ln.name == name:
                return ln
        raise KeyError(f"no line {name!r}; lines: {[ln.name for ln in self.lines]}")

    @classmethod
    def from_table(cls, t: Table) -> MooringSpec:
        """Read the ``[mooring]`` table of a case (see docs/mooring.md for the keys).

        Raises
        ------
        CaseError
            For a missing or bad field (named with its value), an unknown line material or
            grade, a fairlead below the seabed, or a line that cannot reach its anchor.
        """
        depth = t.number("water_depth", positive=True, unit_hint="ft")
        cb = t.number("seabed_friction", 0.0, nonnegative=True)
        defaults = _line_defaults(t, None)
        base_geo = (t.number("anchor_height", 0.0, nonnegative=True, unit_hint="m"),
                    math.degrees(t.number("seabed_slope", 0.0, unit_hint="deg")))
        base_segments = tuple(segment_from_table(s) for s in t.tables("segment")) if "segment" in t else None
        lines = []
        for i, lt in enumerate(t.tables("line")):
            name = lt.text("name", f"line{i + 1}")
            az = lt.number("azimuth", unit_hint="deg")
            segs = tuple(segment_from_table(s) for s in lt.tables("segment")) if "segment" in lt \
                else base_segments
            if not segs:
                raise CaseError(f"{lt.where}: no segments (give [[mooring.segment]] or "
                                f"[[mooring.line.segment]])")
            d = _line_defaults(lt, defaults)
            if d["fairlead_depth"] >= depth:
                raise CaseError(f"{lt.where}: fairlead_depth {d['fairlead_depth']:g} m puts the fairlead "
                                f"below the seabed (water_depth {depth:g} m)")
            own = "segment" in lt
            pts = _points(lt if own else t, segs)
            ha = lt.number("anchor_height", nonnegative=True, unit_hint="m") if "anchor_height" in lt \
                else base_geo[0]
            slope = math.degrees(lt.number("seabed_slope", unit_hint="deg")) if "seabed_slope" in lt \
                else base_geo[1]
            if abs(slope) > MAX_SLOPE_DEG:
                raise CaseError(f"{lt.where}.seabed_slope_deg must be within +-{MAX_SLOPE_DEG:g} deg, got {slope:g}")
            if ha >= depth - d["fairlead_depth"]:
                raise CaseError(f"{lt.where}: anchor_height {ha:g} m puts the anchor at or above the fairlead "
                                f"depth (water_depth {depth:g} m, fairlead_depth {d['fairlead_depth']:g} m)")
            probe = LineSpec(name, az, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), segs, 0.0, ha, slope, pts)
            items, geo = probe.items, probe.catenary_kwargs
            fb = (d["fairlead_radius"] * math.cos(az), d["fairlead_radius"] * math.sin(az), -d["fairlead_depth"])
            h0 = depth - d["fairlead_depth"] - ha
            if d["anchor_radius"] is not None:
                ra = d["anchor_radius"]
                if ra <= d["fairlead_radius"]:
                    raise CaseError(f"{lt.where}: anchor_radius {ra:g} m must exceed fairlead_radius "
                                    f"{d['fairlead_radius']:g} m")
                mbl = min(s.MBL for s in segs)
                try:
                    pre = solve_line(items, ra - d["fairlead_radius"], h0, cb, **geo).tension
                except CatenaryError as err:
                    raise CaseError(f"{lt.where}: anchor_radius = {ra:g} m: the line "
                                    f"({sum(s.length for s in segs):g} m) cannot reach its anchor: {err}") from None
                if pre >= mbl:
                    raise CaseError(f"{lt.where}: anchor_radius = {ra:g} m: the line "
                                    f"({sum(s.length for s in segs):g} m) "
                                    f"cannot reach its anchor without breaking (pretension {pre:g} N >= MBL {mbl:g} N)")
            else:
                pre = d["pretension"] if d["pretension"] is not None \
                    else d["pretension_fraction"] * min(s.MBL for s in segs)
                try:
                    ra = d["fairlead_radius"] + solve_anchor_radius(items, h0, pre, cb, **geo)
                except CatenaryError as err:
                    raise CaseError(f"{lt.where}: no anchor position gives the pretension {pre:g} N: {err}") from None
            anchor = (ra * math.cos(az), ra * math.sin(az), -depth + ha)
            lines.append(LineSpec(name, az, fb, anchor, segs, float(pre), ha, slope, pts))
        names = [ln.name for ln in lines]
        if len(set(names)) != len(names):
            raise CaseError(f"mooring.line names must be unique, got {names}")
        return cls(depth, tuple(lines), cb)


#: largest seabed slope a case may give [deg] (as symmoor.catenary)
MAX_SLOPE_DEG = 45.0


def _points(t: Table, segs) -> tuple:
    """``[[...point]]`` tables of ``t``: ``((segment index, PointBody), ...)`` (see docs/mooring.md)."""
    if "point" not in t:
        return ()
    out: list = []
    names = [s.name for s in segs]
    for pt in t.tables("point"):
        after = pt.require("after_segment")
        if isinstance(after, str):
            if after not in names:
                raise CaseError(f"{pt.where}.after_segment = {after!r} is not a segment name ({names})")
            i = names.index(after)
        elif isinstance(after, int) and not isinstance(after, bool):
            i = after - 1
        else:
            raise CaseError(f"{pt.where}.after_segment must be a segment name or number (1 = anchor "
                            f"segment), got {after!r}")
        if not 0 <= i < len(segs) - 1:
            raise CaseError(f"{pt.where}.after_segment = {after!r}: a point body stands between two "
                            f"segments (1 to {len(segs) - 1} of {len(segs)})")
        given = [k for k in ("weight", "buoyancy") if k in pt]
        if len(given) != 1:
            # name what was given instead (a misspelt key), not only "none"
            other = [k for k in pt.unused() if not k.endswith(".name")] if not given else []
            got = ', '.join(given) or 'none' + (f"; unknown field(s) {', '.join(other)}" if other else "")
            raise CaseError(f"{pt.where}: give one of weight_kN / weight_kips or buoyancy_kN / "
                            f"buoyancy_kips (got {got})")
        v = pt.number(given[0], positive=True, unit_hint="kN")
        out.append((i, PointBody(v if given[0] == "weight" else -v, pt.text("name", f"point{len(out) + 1}"))))
    return tuple(out)


_LAYOUT = ("fairlead_depth", "fairlead_radius", "anchor_radius", "pretension", "pretension_fraction")


def _line_defaults(t: Table, parent: dict | None) -> dict:
    """Layout fields of ``t``, falling back on ``parent`` (the [mooring] level, ``None`` there)."""
    top = parent is None
    parent = parent or dict.fromkeys(_LAYOUT)
    d = {}
    for key in ("fairlead_depth", "fairlead_radius"):
        d[key] = t.number(key, nonnegative=True, unit_hint="ft") if key in t else parent[key]
        if d[key] is None and not top:
            raise CaseError(f"missing field {t.where}.{key} (or mooring.{key})")
    given = [k for k in _LAYOUT[2:] if k in t]
    if len(given) > 1:
        raise CaseError(f"{t.where}: give only one of anchor_radius, pretension, pretension_fraction "
                        f"(got {', '.join(given)})")
    if given:
        d.update(dict.fromkeys(_LAYOUT[2:]))
        k = given[0]
        d[k] = t.number(k, positive=True, unit_hint={"anchor_radius": "ft", "pretension": "kips"}.get(k, ""))
        if k == "pretension_fraction" and d[k] >= 1:
            raise CaseError(f"{t.where}.pretension_fraction must be below 1 (of MBL), got {d[k]:g}")
    else:
        d.update({k: parent[k] for k in _LAYOUT[2:]})
    if not top and all(d[k] is None for k in _LAYOUT[2:]):
        raise CaseError(f"{t.where}: give anchor_radius, pretension or pretension_fraction "
                        "(here or in [mooring])")
    return d


def solve_anchor_radius(segments: Sequence, h0: float, pretension: float, cb: float = 0.0, *,
                        anchor_height: float = 0.0, seabed_slope_deg: float = 0.0) -> float:
    """Horizontal fairlead-anchor distance [m] at which the fairlead tension is ``pretension``.

    Parameters
    ----------
    segments
        Segments (and point bodies) from the anchor to the fairlead.
    h0
        Fairlead height above the anchor [m].
    pretension
        Target fairlead tension [N].
    cb
        Seabed friction coefficient [-].
    anchor_height, seabed_slope_deg
        Seabed geometry, as :func:`symmoor.catenary.solve_line`.
    """
    return _anchor_radius(tuple(segments), float(h0), float(pretension), float(cb), float(anchor_height),
                          float(seabed_slope_deg))


@lru_cache(maxsize=64)
def _anchor_radius(items, h0, pretension, cb, ha=0.0, slope=0.0):
    segments = [s for s in items if not isinstance(s, PointBody)]
    geo = {"anchor_height": ha, "seabed_slope_deg": slope}
    L = sum(s.length for s in segments)
    stretched = sum(s.length * (1.0 + 2.0 * pretension / s.EA) for s in segments)
    if stretched <= abs(h0):
        raise CatenaryError(f"the line ({L:g} m) is too short to reach the seabed {h0:g} m below the fairlead")
    hi = math.sqrt(stretched ** 2 - h0 ** 2)
    plain = ha == 0.0 and slope == 0.0 and len(items) == len(segments)
    lo = max(L - h0, 0.0) + 1e-6 * L if plain else 1e-6 * L
    r = np.linspace(lo, hi, 64)
    sol = solve_line_grid(list(items), r, h0, cb, raise_on_failure=False, **geo)
    T = np.where(sol.converged, sol.tension, np.nan)
    if not np.any(np.isfinite(T)):
        mid = float(r[len(r) // 2])
        try:
            solve_line(list(items), mid, h0, cb, **geo)
            why = "the grid solve failed"
        except CatenaryError as err:
            why = str(err)
        raise CatenaryError(f"no fairlead-anchor distance from {lo:g} to {hi:g} m gives a static "
                            f"equilibrium of this line at fairlead height {h0:g} m (at {mid:g} m: {why})")
    above = np.nonzero(np.isfinite(T) & (T >= pretension))[0]
    if above.size == 0 or above[0] == 0 or not np.isfinite(T[above[0] - 1]):
        raise CatenaryError(f"pretension {pretension:g} N is outside the tensions reachable "
                            f"({np.nanmin(T):g} to {np.nanmax(T):g} N) at fairlead height {h0:g} m")
    k = above[0]
    return float(brentq(lambda x: solve_line(list(items), x, h0, cb, **geo).tension - pretension,
                        r[k - 1], r[k], xtol=1e-9 * L, rtol=1e-14))


# --------------------------------------------------------------------------------------------
# restoring force and stiffness from the interpolant graph
# --------------------------------------------------------------------------------------------
def restoring_function(tables: LineTables, model: str = "static", intact=None) -> ca.Function:
    """``ca.Function`` pose (6) -> ``[F; M]`` (6) and tensions (n_lines) of the whole mooring.

    Parameters
    ----------
    tables
        :class:`~symmoor.tables.LineTables` (each table knows its line and anchor).
    model
        ``static``, ``storm`` or ``dual`` (the quasi-static models; ``sls`` and ``wiechert``
        at a relaxed state equal ``static``).
    intact
        Optional sequence of 0/1 per line (a broken line gives zero force).

    Returns
    -------
    ca.Function
        Inputs ``pose``; outputs ``force`` (6) [N, N m] (moment about the displaced body
        origin, global axes) and ``tension`` (n) [N].
    """
    if model not in ("static", "storm", "dual"):
        raise ValueError(f"restoring_function model must be static, storm or dual, got {model!r}")
    pose = ca.MX.sym("pose", 6)
    F = ca.MX.zeros(6)
    T = []
    for i, t in enumerate(tables):
        blk = line_force_block(t.name, t, fairlead_position(pose, t.spec.fairlead_body), model,
                               reference=pose[:3], r0=t.spec.r0, tau=t.spec.tau,
                               T_pre=t.spec.pretension)
        vals = dict(blk.values)
        if intact is not None:
            vals["intact"] = float(intact[i])
        syms = [blk.p[k] for k in blk.p]
        nums = [ca.DM(np.atleast_1d(np.asarray(vals[k], float))) for k in blk.p]
        out = ca.substitute([ca.vertcat(blk.out["force"], blk.out["moment"]), blk.out["tension"]], syms, nums)
        F += out[0]
        T.append(out[1])
    return ca.Function(f"mooring_{model}", [pose], [F, ca.vertcat(*T)], ["pose"], ["force", "tension"])


def restoring_force(tables: LineTables, pose, model: str = "static") -> np.ndarray:
    """Generalized mooring force ``[F; M]`` [N, N m] at a numeric pose (6,)."""
    pose = np.asarray(pose, float)
    warn_table_range(tables, pose)
    return np.asarray(restoring_function(tables, model)(pose)[0]).ravel()


def stiffness_matrix(tables: LineTables, pose=None, model: str = "static") -> np.ndarray:
    """6x6 mooring stiffness ``K = -d[F; M]/d(pose)`` [N/m, N, N m/rad] by automatic differentiation."""
    pose = np.zeros(6) if pose is None else np.asarray(pose, float)
    warn_table_range(tables, pose)
    f = restoring_function(tables, model)
    p = ca.MX.sym("p", 6)
    J = ca.Function("K", [p], [-ca.jacobian(f(p)[0], p)])
    return np.asarray(J(pose))


def warn_table_range(tables: LineTables, pose) -> None:
    """Warn (:class:`~symmoor.tables.TableRangeWarning`) for every fairlead that the numeric
    ``pose`` (6) [m, rad] puts outside its line's table."""
    for t in tables:
        f = fairlead_position(pose, t.spec.fairlead_body)
        a = np.asarray(t.anchor)
        t.check_range(np.hypot(a[0] - f[0], a[1] - f[1]), f[2] - a[2])


# --------------------------------------------------------------------------------------------
# the embedded paper case: one call each
# --------------------------------------------------------------------------------------------
def paper_mooring(path: str | Path | None = None) -> MooringSpec:
    """The mooring of the OMAE2010-20040 spar (9 chain-polyester-chain lines) from the embedded case."""
    t = read_toml(path or embedded_case_path(KIM2010_MOORING))
    m = MooringSpec.from_table(t.table("mooring"))
    t.table("mooring").check_unused()
    return m


def paper_tables(mooring: MooringSpec | None = None, **kwargs) -> LineTables:
    """Static-stiffness tables of the paper case (or of ``mooring``); keywords to :func:`build_tables`."""
    return build_tables(mooring or paper_mooring(), **kwargs)


def pretensions(mooring: MooringSpec | None = None) -> list[dict]:
    """Pretension table: one dict per line at the zero-offset pose (SI).

    Keys: ``line``, ``azimuth`` [rad], ``anchor_radius`` [m], ``span_x``, ``span_z`` [m],
    ``tension``, ``H``, ``V`` [N], ``angle`` (fairlead angle from horizontal) [rad],
    ``grounded_length`` [m], ``fraction_MBL`` [-].
    """
    mooring = mooring or paper_mooring()
    rows = []
    for ln in mooring.lines:
        r, h = mooring.span(ln)
        s = solve_line(ln.items, r, h, mooring.cb, **ln.catenary_kwargs)
        rows.append({"line": ln.name, "azimuth": ln.azimuth, "anchor_radius": float(np.hypot(*ln.anchor[:2])),
                     "span_x": r, "span_z": h, "tension": s.tension, "H": s.H_fairlead, "V": s.V_fairlead,
                     "angle": math.atan2(s.V_fairlead, s.H_fairlead), "grounded_length": s.grounded_length,
                     "fraction_MBL": s.tension / ln.MBL})
    return rows


def restoring_curve(surge, model: str = "static", tables: LineTables | None = None) -> np.ndarray:
    """Mooring force ``Fx`` [N] against surge [m] (other DOFs zero), as the paper's Fig 17.

    ``model`` ``static`` or ``storm`` (lumped: ``T = T_pre + r0 (T_qs - T_pre)`` per line, so the
    global slope is ``r0`` times the static one near zero offset).
    """
    tables = tables or paper_tables()
    surge = np.atleast_1d(np.asarray(surge, float))
    poses = np.zeros((6, surge.size))
    poses[0] = surge
    for t in tables:
        f = np.array([fairlead_position(p, t.spec.fairlead_body) for p in poses.T])
        a = np.asarray(t.anchor)
        t.check_range(np.hypot(a[0] - f[:, 0], a[1] - f[:, 1]), f[:, 2] - a[2])
    F = restoring_function(tables, model).map(surge.size)(poses)[0]
    return np.asarray(F)[0]


def line_profiles(mooring: MooringSpec | None = None, pose=None, n_points: int = 100) -> dict:
    """Line shapes at ``pose`` (default zero offset): ``{name: (x, y, z)}`` global points [m].

    Points run from the anchor to the fairlead, from the static catenary solution.
    """
    mooring = mooring or paper_mooring()
    pose = np.zeros(6) if pose is None else np.asarray(pose, float)
    out = {}
    for ln in mooring.lines:
        f = fairlead_position(pose, ln.fairlead_body)
        a = np.asarray(ln.anchor, float)
        r, h = float(np.hypot(*(f[:2] - a[:2]))), float(f[2] - a[2])
        s = solve_line(ln.items, r, h, mooring.cb, n_points=n_points, **ln.catenary_kwargs)
        _, x, z = s.profile
        e = (f[:2] - a[:2]) / r
        out[ln.name] = (a[0] + x * e[0], a[1] + x * e[1], a[2] + z)
    return out

