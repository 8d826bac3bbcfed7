"""Linear analysis of the moored spar: equilibrium, modes, K(T), C(T) and response spectra.

Everything is computed from the time-domain graph (:func:`symmoor.model.spar_model`) with the
generic tools of :mod:`symmoor.linear` (docs/linear.md):

* :func:`mean_load_parameters` / :func:`spar_equilibrium`: the static equilibrium under the
  mean loads. Every forcing table is set to zero except ``env.drift_p``, which holds the
  constant ``sqrt(F_drift)`` (derivative entries 0), so that ``p^2 + q^2`` equals the mean
  drift force; mean wind (``U^2`` with the relative velocity) and the steady current drag
  (strip drag with zero wave velocity) are in the hull block already.
* :func:`spar_modes`: natural periods, damping ratios, mode shapes in named DOFs and the
  relaxation modes of the rope states, with the surge natural period from the period-dependent
  mooring stiffness (Eq 14 generalised) beside the eigenvalue.
* :func:`mooring_model` / :func:`mooring_stiffness`: the mooring alone, the hull pose an
  input, linearised at the equilibrium pose with relaxed rope states: the complex stiffness
  K(T) (6x6), its split into a tension part (scaled by the rope law) and a geometric
  (line-direction) part, and C(T) = K''(T) / omega.
* :func:`frequency_response`: transfer functions from waves, gusts and slow drift to surge
  and line tensions, response spectra and standard deviations, with the quadratic drag
  linearised stochastically; :func:`time_domain_std` gives the same statistics from IDAS.
* :func:`fig09_data` / :func:`fig10_data`: the paper's Figs 9 and 10 from the full system
  (surge ``K_11(T)``) beside the closed forms (Eqs 12, 15), drawn by :mod:`symmoor.plots.linear`.

Harmonic convention ``x(t) = Re(X exp(+i omega t))``. SI units throughout.

References
----------
OMAE2010-20040 (Kim, Kyoung & Sablok) Eqs 10-15 and Figs 9-10; theory §§2.4-2.6 and 5;
Borgman (1967), J. Waterways Harbors Div. 93(2) (equivalent linearisation of Morison drag);
Newman (1974) (second-order slow-drift approximation).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field

import numpy as np

from .dae import Dae
from .errors import ModelError, SolverError, SymmoorError
from .hull import DOFS
from .linear import (LinearModel, OperatingPoint, complex_stiffness, equilibrium, linearize,
                     modes, natural_period_from_stiffness)
from .lineforce import LINE_MODELS
from .material import SLS, complex_modulus
from .model import (FORCE_NAMES, SparParts, build_parts, lumped_line_parameters,  # noqa: F401
                    mean_load_parameters, mooring_model, pose_of, rope_parameters,
                    spar_equilibrium, spar_model)
from .motions import mode_rows
from .spectral import SpectralResponse, frequency_response  # noqa: F401
from .storm import time_domain_std  # noqa: F401

__all__ = ["ROPE_MODELS", "mean_load_parameters", "spar_equilibrium", "SparModes", "spar_modes",
           "mooring_model", "MooringStiffness", "mooring_stiffness", "rope_shape",
           "SpectralResponse", "frequency_response", "time_domain_std", "FORCE_NAMES", "pose_of",
           "storm_periods", "fig09_data", "fig10_data"]

# the frequency-domain response lives in symmoor.spectral (re-exported here)

log = logging.getLogger(__name__)

ROPE_MODELS = LINE_MODELS


# ---------------------------------------------------------------------------------------------
# equilibrium under the mean loads
# ---------------------------------------------------------------------------------------------
def _participation(shape: dict, M: np.ndarray) -> dict[str, float]:
    """Kinetic-energy share ``M_dd |phi_d|^2 / sum`` per hull DOF [-]."""
    e = {d: float(M[i, i] * abs(shape.get(f"hull.{d}", 0.0)) ** 2) for i, d in enumerate(DOFS)}
    tot = sum(e.values())
    return {d: (v / tot if tot > 0 else 0.0) for d, v in e.items()}


@dataclass(frozen=True)
class SparModes:
    """Modal analysis of one rope model of the spar at its mean-load equilibrium.

    Attributes
    ----------
    rope_model
        Line model name.
    op
        The equilibrium.
    linear
        The linear model (states of the spar, no inputs).
    rows
        One dict per mode. Oscillatory: ``kind``, ``natural_period_s`` (``2 pi/|s|``),
        ``damped_period_s``, ``damping_ratio`` [-], ``dof`` (largest kinetic-energy share),
        ``participation`` (DOF -> share [-]), ``shape`` (DOF -> complex amplitude, 1 on the
        dominant DOF [m or rad per unit]). Relaxation: ``kind``, ``time_constant_s``,
        ``dominant`` (rope state with the largest entry), ``dof`` and ``participation`` of the
        hull motion it carries (empty when none).
    surge_period_from_stiffness
        ``T_N`` [s] from ``T_N = 2 pi sqrt(M_11 / K'_11(T_N))`` with the mooring's K(T)
        (Eq 14 generalised), ``nan`` when not found.
    surge_mass
        Virtual surge mass ``M_11`` [kg] (structure plus added mass).
    """

    rope_model: str
    op: OperatingPoint
    linear: LinearModel
    rows: tuple[dict, ...]
    surge_period_from_stiffness: float
    surge_mass: float

    def mode(self, dof: str) -> dict:
        """The longest-period oscillatory mode dominated by ``dof`` (e.g. ``"surge"``)."""
        for r in self.rows:
            if r["kind"] == "oscillatory" and r["dof"] == dof:
                return r
        raise KeyError(f"no oscillatory mode dominated by {dof!r} ({self.rope_model})")

    def to_text(self) -> str:
        """Fixed-width table of the modes."""
        lines = [f"rope model {self.rope_model}: equilibrium surge "
                 f"{self.op['hull.surge']:.3f} m, pitch {math.degrees(self.op['hull.pitch']):.3f} deg",
                 f"{'kind':<12} {'T_n [s]':>9} {'T_d [s]':>9} {'zeta [%]':>9}  {'DOF':<6} "
                 f"participation"]
        for r in self.rows:
            part = ", ".join(f"{d} {v:.2f}" for d, v in sorted(r["participation"].items(),
                                                              key=lambda kv: -kv[1]) if v >= 0.01)
            if r["kind"] == "oscillatory":
                lines.append(f"{'oscillatory':<12} {r['natural_period_s']:>9.2f} "
                             f"{r['damped_period_s']:>9.2f} {100 * r['damping_ratio']:>9.3f}  "
                             f"{r['dof']:<6} {part}")
            else:
                lines.append(f"{'relaxation':<12} {r['time_constant_s']:>9.2f} {'':>9} {'':>9}  "
                             f"{r['dof'] or '-':<6} {part or r['dominant']}")
        if np.isfinite(self.surge_period_from_stiffness):
            lines.append(f"surge T_N from K'(T) (Eq 14 generalised, M_11 = {self.surge_mass:.4g} "
                         f"kg): {self.surge_period_from_stiffness:.2f} s")
        return "\n".join(lines)


def spar_modes(case, rope_model: str = "sls", parts: SparParts | None = None, *,
               dae: Dae | None = None, stiffness: MooringStiffness | None = None,
               p: dict | None = None, surge_from_stiffness: bool = True) -> SparModes:
    """Modes of the spar with every line on ``rope_model`` at the mean-load equilibrium.

    ``parts``: from ``build_parts(case, 60.0, window=None)`` (short tables: the forcing is
    zero here anyway). ``dae``: an already built spar model of ``rope_model``. ``stiffness``:
    its :func:`mooring_stiffness` (computed when ``None``) for the Eq 14 surge period.
    ``p``: rope parameter values other than the case's (e.g. ``{"line1.tau": 90.0, ...}``),
    applied to the spar and to the mooring model alike. ``surge_from_stiffness=False`` skips
    the Eq 14 surge period (``nan``; no mooring model is built).
    """
    parts = parts or build_parts(case, 60.0, window=None)
    dae = dae or spar_model(case, rope_model, parts=parts)
    op = spar_equilibrium(dae, parts, p=p)
    lm = linearize(dae, op, inputs=[], outputs=[])
    shape_states = [f"hull.{d}" for d in case.dofs]
    table = modes(lm, shape_states=shape_states)
    M = parts.hull().mass_matrix()
    rows = []
    for r in table.oscillatory:
        part = _participation(r["shape"], M)
        dof = max(part, key=lambda k: part[k])
        ref = r["shape"][f"hull.{dof}"]
        shape = {d: complex(r["shape"].get(f"hull.{d}", 0.0) / ref) for d in DOFS}
        rows.append({"kind": "oscillatory", "natural_period_s": r["natural_period_s"],
                     "damped_period_s": r["damped_period_s"], "damping_ratio": r["damping_ratio"],
                     "eigenvalue": r["eigenvalue"], "dof": dof, "participation": part,
                     "shape": shape})
    for r in table.relaxation:
        part = _participation(r["shape"], M)
        moving = sum(abs(r["shape"].get(f"hull.{d}", 0.0)) for d in DOFS) > 0
        rope = {k: v for k, v in r["shape"].items() if not k.startswith("hull.")}
        dom = max(rope, key=lambda k: abs(rope[k])) if rope else r["dominant"]
        rows.append({"kind": "relaxation", "time_constant_s": r["time_constant_s"],
                     "eigenvalue": r["eigenvalue"], "dominant": dom,
                     "dof": max(part, key=lambda k: part[k]) if moving else None,
                     "participation": part if moving else {}})
    m11 = float(M[0, 0])
    if not surge_from_stiffness:
        return SparModes(rope_model, op, lm, tuple(rows), float("nan"), m11)
    try:
        ms = stiffness or mooring_stiffness(case, rope_model, parts, pose=pose_of(op), p=p)
        T_N = natural_period_from_stiffness(m11, ms.linear, input="pose.surge",
                                            output="mooring.Fx", bracket=(10.0, 5000.0))
    except SolverError as err:
        log.warning("no Eq 14 surge period for %s: %s", rope_model, err)
        T_N = float("nan")
    return SparModes(rope_model, op, lm, tuple(rows), T_N, m11)


# ---------------------------------------------------------------------------------------------
# the mooring alone under prescribed motion: K(T), C(T)
# ---------------------------------------------------------------------------------------------
def rope_shape(case, rope_model: str, omega, p: dict | None = None) -> np.ndarray:
    """Rope-law factor ``S(omega)`` of the lumped line models: tension change per static one [-].

    static 1; storm and dual ``r0``; sls ``1 + (r0 - 1) i w tau / (1 + i w tau)``; wiechert
    ``1 + sum_k r_k i w tau_k / (1 + i w tau_k)`` (docs/mooring.md, Eqs 12-13 over AE_inf, theory §2.4;
    :func:`symmoor.material.complex_modulus`).
    All lines must share r0 and tau (the paper case does). ``p``: parameter values of the
    line blocks other than the case's (``line1.r0``, ``line1.tau``, ``line1.r``), read from line 1.
    """
    w = np.atleast_1d(np.asarray(omega, float))
    lines = [ln for ln in case.mooring.lines]
    r0s = {round(ln.r0, 12) for ln in lines}
    taus = {ln.tau for ln in lines}
    if len(r0s) != 1 or len(taus) != 1:
        raise ModelError(f"rope_shape needs one r0 and tau for all lines, got {sorted(r0s)}, {taus}")
    p = p or {}
    r0 = float(np.ravel(p.get("line1.r0", lines[0].r0))[0])
    tau = float(np.ravel(p.get("line1.tau", lines[0].tau or 0.0))[0])
    if rope_model == "static":
        return np.ones_like(w, dtype=complex)
    if rope_model in ("storm", "dual"):
        return np.full_like(w, r0, dtype=complex)
    if rope_model == "sls" and "line1.r0" not in p:
        lump = lumped_line_parameters(case, 0)
        r0, tau = lump.get("r0", r0), lump.get("tau", tau)
    # creep: the material SLS (the creep line is no lumped law; K_g then varies with T)
    arms = [(r0 - 1.0, tau)] if rope_model in ("sls", "creep") else case.wiechert_arms(lines[0])
    if rope_model == "wiechert" and ("line1.r" in p or "line1.tau" in p):
        rk = np.ravel(p.get("line1.r", [a for a, _ in arms]))
        tk = np.ravel(p.get("line1.tau", [b for _, b in arms]))
        arms = list(zip(rk, tk))
    return complex_modulus(w, 1.0, arms)


@dataclass(frozen=True)
class MooringStiffness:
    """Period-dependent stiffness of the mooring at one pose, from the linearised mooring model.

    Attributes
    ----------
    rope_model, pose
        Line model; pose [m, rad] (6).
    periods
        Periods [s] (n_T).
    K
        Complex stiffness ``K(T) = K' + i K''`` (n_T, 6, 6), rows forces/moments
        (``Fx .. Mz``), columns DOFs (``surge .. yaw``) [N/m, N/rad, N m/m, N m/rad];
        restoring convention (force on the hull ``-K X``).
    tension_part
        ``K_t = -sum_i e_i dT_qs,i/dq`` (6, 6): the part scaled by the rope law (``e_i`` the
        line's generalised force per unit tension).
    geometric_part
        ``K_g = K(T) - S(T) K_t`` (6, 6): the line-direction part, independent of the period
        (the largest spread over the periods is ``geometric_spread``).
    tension_stiffness
        ``dT_i/dq`` (n_T, n_lines, 6) complex [N/m, N/rad] of each line's tension.
    tension_stiffness_qs
        ``dT_qs,i/dq`` (n_lines, 6) [N/m, N/rad], quasi-static (static-stiffness table).
    linear
        The linearised mooring model (inputs ``pose.<dof>``, outputs ``mooring.Fx .. Mz``,
        ``line<i>.tension``, ``line<i>.tension_qs``).
    """

    rope_model: str
    pose: np.ndarray
    periods: np.ndarray
    K: np.ndarray
    tension_part: np.ndarray
    geometric_part: np.ndarray
    geometric_spread: float
    tension_stiffness: np.ndarray
    tension_stiffness_qs: np.ndarray
    linear: LinearModel = field(repr=False)

    @property
    def damping(self) -> np.ndarray:
        """``C(T) = K''(T) / omega`` [N s/m, ...] (n_T, 6, 6): equivalent viscous damping."""
        return self.K.imag * (self.periods / (2 * np.pi))[:, None, None]

    def at(self, period) -> np.ndarray:
        """``K`` at other periods [s] (n, 6, 6) from the same linear model."""
        H = self.linear.frequency_response(period)
        return -H[:, :6, :6]

    def geometric_fraction(self) -> dict[str, float]:
        """Per DOF: diagonal geometric part over the diagonal static stiffness ``K(T -> inf)`` [-]."""
        K_static = self.at(1e9)[0].real
        return {d: float(self.geometric_part[i, i] / K_static[i, i]) if K_static[i, i] != 0
                else float("nan") for i, d in enumerate(DOFS)}


def mooring_stiffness(case, rope_model: str = "sls", parts: SparParts | None = None, *,
                      periods=None, pose=None, dae: Dae | None = None,
                      p: dict | None = None) -> MooringStiffness:
    """K(T) of the mooring under prescribed harmonic hull motion about ``pose``.

    The mooring model (:func:`mooring_model`) is linearised at ``pose`` (default the spar's
    mean-load equilibrium of the same rope model) with its rope states relaxed
    (:func:`symmoor.linear.equilibrium`), then :func:`symmoor.linear.complex_stiffness`.

    Parameters
    ----------
    periods
        Periods [s]; default 200 log-spaced in ``[1, 1e5]``.
    pose
        Pose [m, rad] (6).
    p
        Line-block parameter values other than the case's (e.g. ``line<i>.tau``).
    """
    parts = parts or build_parts(case, 60.0, window=None)
    if pose is None:
        pose = pose_of(spar_equilibrium(spar_model(case, rope_model, parts=parts), parts, p=p))
    pose = np.asarray(pose, float).ravel()
    periods = np.geomspace(1.0, 1e5, 200) if periods is None else \
        np.atleast_1d(np.asarray(periods, float))
    dae = dae or mooring_model(case, rope_model, parts)
    op = equilibrium(dae, p, u={f"pose.{d}": pose[i] for i, d in enumerate(DOFS)})
    n = parts.n_lines
    motions = [f"pose.{d}" for d in DOFS]
    outs = ([f"mooring.{k}" for k in FORCE_NAMES] + [f"line{i + 1}.tension" for i in range(n)]
            + [f"line{i + 1}.tension_qs" for i in range(n)])
    lm = linearize(dae, op, inputs=motions, outputs=outs)
    H = lm.frequency_response(periods)
    K = complex_stiffness(dae, op, motions, outs[:6], periods)
    dT = H[:, 6:6 + n, :]
    dTqs = lm.D[6 + n:6 + 2 * n, :]
    F = np.stack([np.r_[op[f"line{i + 1}.force"], op[f"line{i + 1}.moment"]] / op[f"line{i + 1}.tension"]
                  for i in range(n)])                                 # (n, 6): e_i
    Kt = -F.T @ dTqs
    S = rope_shape(case, rope_model, 2 * np.pi / periods, p)
    Kg_all = K - S[:, None, None] * Kt[None]
    Kg = Kg_all[0].real
    spread = float(np.max(np.abs(Kg_all - Kg[None])) / max(np.max(np.abs(K)), 1e-300))
    return MooringStiffness(rope_model, pose, periods, K, Kt, Kg, spread, dT, dTqs, lm)


def _rope(case) -> tuple[SLS, float]:
    line = case.mooring.lines[0]
    if line.tau is None:
        raise ModelError(f"line 1 ({line.name}) has no relaxation time: Figs 9 and 10 need the SLS")
    return SLS(line.r0, 1.0, line.tau), line.tau


def fig09_data(case, ms, ratios) -> dict[str, np.ndarray]:
    """``T/tau``, system ``K'_11(T)/K'_11(0)`` and closed form ``K'(T)/E0A`` [-]."""
    rope, tau = _rope(case)
    T = np.asarray(ratios, float) * tau
    K = ms.at(T)[:, 0, 0].real
    K0 = ms.at(1e-6)[0, 0, 0].real
    return {"T_over_tau": np.asarray(ratios, float), "system": K / K0,
            "closed_form": rope.storage_stiffness(T) / rope.E0A}


def fig10_data(case, ms, ratios) -> dict[str, np.ndarray]:
    """``T_N/tau``, system ``K''_11/(2 K'_11)`` and closed-form Eq 15 damping ratio [-]."""
    rope, tau = _rope(case)
    T = np.asarray(ratios, float) * tau
    K = ms.at(T)[:, 0, 0]
    return {"T_over_tau": np.asarray(ratios, float), "system": K.imag / (2 * K.real),
            "closed_form": rope.damping_ratio(T)}


def storm_periods(sm) -> dict:
    """``{model: modes.csv rows or {"error": text}}`` for every rope model of the storm model
    ``sm`` (:class:`symmoor.storm.StormModel`).

    Each model's graph (the run's ``general`` graph with the model's parameters, or the creep
    graph) is linearised at its mean-load equilibrium with every line intact (:func:`spar_modes`
    without the Eq 14 surge period); :func:`symmoor.motions.mode_rows` gives the rows."""
    out: dict = {}
    for m in sm.settings.models:
        p = sm.rope_parameters(m)
        try:
            md = spar_modes(sm.case, m, sm.parts, dae=sm.dae_for(m), p=p, surge_from_stiffness=False)
            out[m] = mode_rows(md)
        except (SymmoorError, RuntimeError, ValueError) as err:
            out[m] = {"error": f"{type(err).__name__}: {err}"}
    return out
