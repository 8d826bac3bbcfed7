"""Model assembly: every Dae of a case (the spar, the mooring alone) and its mean-load state.

:func:`spar_model` assembles the hull, the tabulated environment and one line-force block per
mooring line into one :class:`~symmoor.dae.Dae` for one rope model; :func:`mooring_model`
the lines alone under a prescribed pose; :func:`spar_equilibrium` the mean-load equilibrium
of a spar model, :func:`mean_equilibrium` that of its static-rope graph (the dual model's
a-priori mean position) and :func:`dual_mean_tensions` the dual model's a-priori mean tensions. Rope properties
(``r0``, ``tau``), intact flags, load factors and the realisation's tables are parameters, so
one built model serves every seed and rope setting (docs/architecture.md, docs/mooring.md).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import casadi as ca
import numpy as np

from .case import Case
from .creep import creep_line_block, creep_tables
from .dae import Block, Dae, assemble, sym
from .environment import EnvironmentSpec, mean_drift_force
from .errors import ModelError
from .forcing import Forcing
from .hull import HullModel, hull_forcing
from .kinematics import DOF_UNITS, DOFS, fairlead_position
from .linear import OperatingPoint, equilibrium
from .lineforce import LINE_MODELS, general_values, line_force_block
from .linesls import lumped_line_sls
from .mooring import warn_table_range
from .tables import LineTables, build_tables

__all__ = ["spar_model", "SparParts", "build_parts", "mean_equilibrium", "pose_of", "rope_parameters",
           "mean_load_parameters", "spar_equilibrium", "dual_mean_tensions", "mooring_model",
           "line_blocks", "generalised_force", "FORCE_NAMES",
           "FORCING_MARGIN", "CHUNK_SPAN", "CHUNK_SPAN_INTERPRETED", "chunk_span", "chunk_steps"]

#: names of the generalised force components [N, N m], in pose order
FORCE_NAMES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
#: the environment tables run this long past the end of a run [s]: IDAS may step past its
#: last output time and interpolate back
FORCING_MARGIN = 10.0
#: time span of one integrator call [s] of a compiled (JIT) model; the graph holds a forcing
#: window of this span plus FORCING_MARGIN, so that its parameter vector does not grow with the
#: run's duration. Each call restarts IDAS: long chunks restart it less often
CHUNK_SPAN = 400.0
#: the same for an interpreted model, whose cost per call grows with the parameter count
#: (the window): 50 s
CHUNK_SPAN_INTERPRETED = 50.0


def chunk_span(jit: bool) -> float:
    """Integrator call span [s] for a compiled (``jit``) or an interpreted model."""
    return CHUNK_SPAN if jit else CHUNK_SPAN_INTERPRETED


def chunk_steps(parts: SparParts, dt_out: float) -> int:
    """Output intervals per integrator call for ``parts``' forcing window (its span less
    FORCING_MARGIN; :data:`CHUNK_SPAN` without a window)."""
    w = parts.forcing.window
    span = CHUNK_SPAN if w is None else w - FORCING_MARGIN
    return max(1, int(round(span / dt_out)))


@dataclass(frozen=True)
class SparParts:
    """What a spar model is built from, built once per case and duration."""

    case: Case
    tables: LineTables
    forcing: Forcing
    duration: float

    @property
    def n_lines(self) -> int:
        """Number of mooring lines."""
        return len(self.tables)

    def hull(self, dofs: Sequence[str] | None = None) -> HullModel:
        """The case's hull on this realisation, in vertical balance with the lines at zero
        offset; ``dofs``: free degrees of freedom (default the case's)."""
        return HullModel(self.case.hull, self.forcing, dofs=tuple(dofs or self.case.dofs),
                         mooring_vertical_pretension=self.vertical_pretension())

    def vertical_pretension(self) -> float:
        """Total downward pull of the lines at zero offset [N]."""
        return float(sum(t.forces(*self.case.mooring.span(t.spec))[1] for t in self.tables))


def build_parts(case: Case, duration: float | None = None, *,
                window: float | None = CHUNK_SPAN + FORCING_MARGIN) -> SparParts:
    """Tables and the environment realisation (of the case's seed) for runs up to ``duration`` [s].

    ``window`` [s]: the forcing window the graph holds (``None``: the whole run's tables as
    parameters, simple but slow for long runs); runs then pass ``parts.forcing.windows(seed)``
    to :func:`symmoor.simulate` with chunks no longer than ``window - FORCING_MARGIN``.
    """
    duration = float(case.run.duration if duration is None else duration)
    tables = build_tables(case.mooring)
    forcing = hull_forcing(case.hull, case.environment, duration + FORCING_MARGIN, window=window)
    return SparParts(case, tables, forcing, duration)


def spar_model(case: Case, rope_model: str = "sls", *, parts: SparParts | None = None,
               dofs: Sequence[str] | None = None) -> Dae:
    """The spar in its environment, with every line on the rope model ``rope_model``.

    Parameters
    ----------
    case
        The case (SI), e.g. ``symmoor.load_case()`` for the paper's spar.
    rope_model
        One of ``static``, ``storm``, ``dual``, ``sls``, ``wiechert`` (docs/mooring.md),
        ``creep`` (the polyester creeping inside its catenary, :mod:`symmoor.creep`,
        docs/creep.md; states ``line<i>.eps_v``), or ``general``: one graph that becomes any
        of the lumped ones by its parameters (:func:`rope_parameters`), so that one compiled
        model serves every lumped rope model.
    parts
        Tables and forcing from :func:`build_parts` (built here when ``None``); pass them to
        build several rope models on the same tables and realisation.
    dofs
        Free degrees of freedom (default the case's).

    Returns
    -------
    Dae
        States ``hull.<dof>``, ``hull.<dof>_vel`` and the rope states ``line<i>.T_relax``;
        parameters ``line<i>.intact``, ``line<i>.r0``, ``line<i>.tau``, ... and the tables
        ``env.*``; outputs ``line<i>.tension`` [N], ``hull.surge`` [m], ..., loads.
    """
    if rope_model not in LINE_MODELS + ("general",):
        raise ModelError(f"unknown rope model {rope_model!r}; choose from {list(LINE_MODELS)}")
    parts = parts or build_parts(case)
    hull = parts.hull(dofs)
    T_bar = None
    if rope_model == "dual":
        T_bar = dual_mean_tensions(parts, mean_equilibrium(parts, dae=spar_model(case, "static", parts=parts,
                                                                                   dofs=dofs)))
    blocks = [parts.forcing.block()]
    lines = line_blocks(parts, rope_model, hull.pose, T_bar)
    blocks += lines
    moor = sum((generalised_force(b) for b in lines), ca.MX.zeros(6))
    blocks.append(hull.block(moor))
    return assemble(blocks, name=f"spar_{rope_model}")


def line_block(case: Case, parts: SparParts, i: int, fairlead, rope_model: str, reference,
               T_bar: Sequence[float] | None = None):
    """The force block ``line<i+1>`` of line ``i`` (0-based) on ``rope_model`` at ``fairlead``.

    ``T_bar``: the dual model's a-priori mean tensions (one per line). ``creep`` lines use
    the creep tables of :func:`symmoor.creep.creep_tables` on the static tables' grids and
    the polyester's SLS, or the case's Wiechert arms with ``[rope] creep_arms = "wiechert"``.
    """
    table = parts.tables[i]
    name = f"line{i + 1}"
    if rope_model == "creep":
        ct = creep_tables(case.mooring, parts.tables)[i]
        arms = case.wiechert_arms(table.spec) if case.creep_arms == "wiechert" else None
        return creep_line_block(name, ct, fairlead, static_table=table, reference=reference,
                                arms=arms)
    line = table.spec
    kw: dict = {"r0": line.r0, "tau": line.tau, "T_pre": line.pretension}     # explicit line data
    if T_bar is not None:
        kw["T_bar"] = T_bar[i]
    if rope_model == "wiechert" or (rope_model == "general" and case.wiechert):
        kw["arms"] = case.wiechert_arms(table.spec)     # general without arms: one (the SLS) arm
    if rope_model == "sls":
        kw.update(lumped_line_parameters(case, i))
    return line_force_block(name, table, fairlead, rope_model, reference=reference, **kw)


def lumped_line_parameters(case: Case, i: int) -> dict[str, float]:
    """``{"r0", "tau"}`` of line ``i`` for the ``sls`` model under ``[rope] lumped = "line"``
    (the line-level SLS of :func:`symmoor.design.fit_line_sls`); ``{}`` for the material's."""
    if case.lumped != "line":
        return {}

    fit = lumped_line_sls(case)[i]
    return {"r0": fit.r_line, "tau": fit.tau_line}


def dual_mean_tensions(parts: SparParts, mean: OperatingPoint | None = None) -> list[float]:
    """Each line's a-priori mean tension T_bar [N]: its tension at the a-priori mean position
    ``mean`` (default :func:`mean_equilibrium` of the case's environment), the dual-stiffness
    model of theory §5.4."""
    mean = mean or mean_equilibrium(parts)
    return [float(np.squeeze(mean[f"line{i + 1}.tension"])) for i in range(parts.n_lines)]


def mean_equilibrium(parts: SparParts, *, dae: Dae | None = None, p=None,
                     env: EnvironmentSpec | None = None) -> OperatingPoint:
    """The a-priori mean position (theory §5.4): the equilibrium of the spar graph with static
    lines under the mean loads, every line intact.

    The mean loads are those of :func:`mean_load_parameters`: the mean wind ``1/2 rho_a C_s A
    U(z_c)^2`` (gust tables zero), the steady current drag (wave tables zero), the mean wave
    drift, and no wave force; the hull at rest, so that its velocity terms vanish. The only
    difference to a closed-form balance of those loads is the graph's drag regularisation
    ``|u| ~ sqrt(u^2 + 1e-6 m^2/s^2)``, below 1e-4 m in the mean offset.

    Parameters
    ----------
    parts
        Tables and forcing (:func:`build_parts`).
    dae
        A spar model built on ``parts``: ``static``, or the ``general`` graph (then set to the
        static rope law by :func:`rope_parameters`). Default: a ``static`` model built here.
    p
        Further parameter values, e.g. a sweep job's metocean values ``hull.wind_mean_speed``.
    env
        Environment whose mean wave drift acts (default the one ``parts`` was built for).

    Returns
    -------
    OperatingPoint
        Pose by :func:`pose_of`, line tensions ``line<i>.tension`` [N].
    """
    case = parts.case
    if dae is None:
        dae = spar_model(case, "static", parts=parts)
    pv: dict = {}
    if dae.name == "spar_general":
        pv.update(rope_parameters(case, parts, "static"))
    elif dae.name != "spar_static":
        raise ModelError(f"mean_equilibrium needs the static or the general spar model, got {dae.name!r}")
    forcing = parts.forcing if env is None else replace(parts.forcing, env=env, _cache={})
    pv.update(p or {})
    op = spar_equilibrium(dae, parts, p=pv, drift=forcing)
    warn_table_range(parts.tables, pose_of(op))          # a fairlead outside its line's table
    return op


def pose_of(op: OperatingPoint) -> np.ndarray:
    """The hull pose (6) [m, rad] of an operating point of a spar model; frozen DOFs are 0."""
    names = op.dae.names["x"]
    return np.array([float(np.squeeze(op[f"hull.{d}"])) if f"hull.{d}" in names else 0.0
                     for d in DOFS])


def rope_parameters(case: Case, parts: SparParts, rope_model: str,
                    T_bar: Sequence[float] | None = None) -> dict[str, np.ndarray]:
    """Parameter values that make a ``general`` spar model behave as ``rope_model``.

    ``T_bar``: the dual model's a-priori mean tensions [N], one per line (default
    :func:`dual_mean_tensions` of the case's environment).
    """
    n_arms = max(len(case.wiechert), 1)        # the general graph has one arm without the case's
    if rope_model == "dual" and T_bar is None:
        T_bar = dual_mean_tensions(parts)
    out: dict[str, np.ndarray] = {}
    for i, table in enumerate(parts.tables):
        line = table.spec
        lump = lumped_line_parameters(case, i) if rope_model == "sls" else {}
        vals = general_values(rope_model, n_arms, r0=lump.get("r0", line.r0),
                              tau=lump.get("tau", line.tau or 0.0),
                              T_pre=line.pretension, T_bar=None if T_bar is None else T_bar[i],
                              arms=case.wiechert_arms(line) if case.wiechert or rope_model == "wiechert"
                              else None)
        for k, v in vals.items():
            out[f"line{i + 1}.{k}"] = np.atleast_1d(np.asarray(v, float))
    return out


def mean_load_parameters(dae: Dae, forcing: Forcing) -> dict[str, np.ndarray]:
    """Forcing-table values that leave only the mean loads in the spar graph.

    Every ``env.<channel>`` table is zero, except ``env.drift_p``, whose value entries hold
    ``sqrt(F_drift)`` (derivative entries 0) with ``F_drift`` the mean drift force of
    ``forcing.env`` (:func:`symmoor.environment.mean_drift_force`): the graph's drift force
    ``p^2 + q^2`` is then the mean drift. Mean wind and steady current drag are in the hull
    block (the gust and wave tables being zero).
    """
    out: dict[str, np.ndarray] = {}
    for q in forcing.channels:
        name = f"{forcing.name}.{q}"
        sl = dae.index("p", name)
        out[name] = np.zeros(sl.stop - sl.start)
    geo = forcing.geometry
    fd = mean_drift_force(forcing.env, geo.drift_radius, geo.rho)
    out[f"{forcing.name}.drift_p"][0::2] = math.sqrt(max(fd, 0.0))
    return out


def spar_equilibrium(dae: Dae, parts: SparParts, *, p=None, fixed=None, tol: float = 1e-9,
                     drift: Forcing | None = None) -> OperatingPoint:
    """Static equilibrium of a spar model under the mean loads (rope states relaxed), at the
    end of the start-up ramp (``t = environment.ramp_time``, 0 by default: the ramp then
    multiplies the mean loads by 1).

    ``p``: further parameter values (e.g. ``{"line3.intact": 0.0}``). ``fixed``: states held
    (e.g. ``{"hull.yaw": 0.0}``); the paper case needs none, the lines restore yaw.
    ``drift``: the forcing whose environment gives the mean drift (default ``parts.forcing``).
    """
    pv = mean_load_parameters(dae, drift or parts.forcing)
    pv.update(p or {})
    return equilibrium(dae, pv, fixed=fixed, tol=tol, t=parts.forcing.env.ramp_time)


# ---------------------------------------------------------------------------------------------
# modes
# ---------------------------------------------------------------------------------------------
def generalised_force(block: Block) -> ca.MX:
    """``[force; moment]`` (6) of a line block on the hull."""
    return ca.vertcat(block.out["force"], block.out["moment"])


def line_blocks(parts: SparParts, rope_model: str, pose: ca.MX,
                T_bar: Sequence[float] | None = None) -> list[Block]:
    """One line-force block per line (:func:`line_block`), its fairlead moving with ``pose``
    (MX, 6: m, rad); moments about the displaced body origin ``pose[:3]``; ``T_bar``: the dual
    model's a-priori mean tensions [N] (:func:`dual_mean_tensions`)."""
    return [line_block(parts.case, parts, i, fairlead_position(pose, table.spec.fairlead_body),
                       rope_model, pose[:3], T_bar) for i, table in enumerate(parts.tables)]


def mooring_model(case: Case, rope_model: str = "sls", parts: SparParts | None = None) -> Dae:
    """The mooring lines alone, the hull pose an input (prescribed motion).

    Inputs ``pose.surge .. pose.yaw`` [m, rad]; states the rope states ``line<i>.T_relax``;
    outputs ``mooring.Fx, Fy, Fz`` [N] and ``Mx, My, Mz`` [N m] (the generalised force of
    all lines on the hull, moments about the displaced body origin, as in the spar model),
    and every line block's outputs (``line<i>.tension``, ``line<i>.tension_qs``, ...).
    Fairleads follow the exact rigid-body kinematics (:func:`symmoor.kinematics.fairlead_position`).
    """
    if rope_model not in LINE_MODELS:
        raise ModelError(f"unknown rope model {rope_model!r}; choose from {list(LINE_MODELS)}")
    parts = parts or build_parts(case, 60.0, window=None)
    u = {d: sym("pose", d) for d in DOFS}
    pose = ca.vertcat(*u.values())
    T_bar = dual_mean_tensions(parts) if rope_model == "dual" else None
    blocks = line_blocks(parts, rope_model, pose, T_bar)
    total = sum((generalised_force(b) for b in blocks), ca.MX.zeros(6))
    out = {k: total[i] for i, k in enumerate(FORCE_NAMES)}
    blocks.append(Block("pose", u=u, values=dict.fromkeys(u, 0.0),
                        units={d: DOF_UNITS[d] for d in DOFS}))
    blocks.append(Block("mooring", out=out, units={k: ("N" if k[0] == "F" else "N*m")
                                                    for k in FORCE_NAMES}))
    return assemble(blocks, name=f"mooring_{rope_model}")
