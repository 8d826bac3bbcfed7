"""Linear analysis of the moored spar: equilibrium, modes, K(T), C(T) and response spectra.

Everything is computed from the time-domain graph (:func:`symmoor.model.spar_model`) with the
generic tools of :mod:`symmoor.linear` (DESIGN.md section 4.5):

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

Harmonic convention ``x(t) = Re(X exp(+i omega t))``. SI units throughout.

References
----------
OMAE2010-20040 (Kim, Kyoung & Sablok) Eqs 10-15 and Figs 9-10; digest sections 2.4-2.6 and 5;
Borgman (1967), J. Waterways Harbors Div. 93(2) (equivalent linearisation of Morison drag);
Newman (1974) (second-order slow-drift approximation).
"""

from __future__ import annotations

import argparse
import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np
from scipy.special import erf

from .dae import Block, Dae, assemble, sym
from .environment import drift_coefficient, mean_drift_force, npd_spectrum
from .errors import ModelError, SolverError
from .forcing import wave_channel_coefficients
from .hull import DOFS, HullModel
from .linear import (LinearModel, OperatingPoint, complex_stiffness, equilibrium, linearize,
                     modes, natural_period_from_stiffness)
from .lineforce import LINE_MODELS, line_force_block
from .model import SparParts, build_parts, mean_offset, spar_model
from .mooring import fairlead_position

__all__ = ["ROPE_MODELS", "mean_load_parameters", "spar_equilibrium", "SparModes", "spar_modes",
           "mooring_model", "MooringStiffness", "mooring_stiffness", "rope_shape",
           "SpectralResponse", "frequency_response", "time_domain_std", "add_linearize_command"]

log = logging.getLogger(__name__)

ROPE_MODELS = LINE_MODELS
_FORCE_NAMES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")


# ---------------------------------------------------------------------------------------------
# equilibrium under the mean loads
# ---------------------------------------------------------------------------------------------
def _hull(case, parts: SparParts) -> HullModel:
    return HullModel(case.hull, parts.forcing, dofs=tuple(case.dofs),
                     mooring_vertical_pretension=parts.vertical_pretension())


def mean_load_parameters(dae: Dae, forcing) -> dict[str, np.ndarray]:
    """Forcing-table values that leave only the mean loads in the spar graph.

    Every ``env.<channel>`` table is zero, except ``env.drift_p``, whose value entries hold
    ``sqrt(F_drift)`` (derivative entries 0) with ``F_drift`` the mean drift force
    (:func:`symmoor.environment.mean_drift_force`): the graph's drift force ``p^2 + q^2`` is
    then the mean drift. Mean wind and steady current drag are in the hull block.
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


def spar_equilibrium(dae: Dae, parts: SparParts, *, p=None, fixed=None, tol: float = 1e-9
                     ) -> OperatingPoint:
    """Static equilibrium of a spar model under the mean loads (rope states relaxed), at t = 0.

    ``p``: further parameter values (e.g. ``{"line3.intact": 0.0}``). ``fixed``: states held
    (e.g. ``{"hull.yaw": 0.0}``); the paper case needs none, the lines restore yaw.
    """
    pv = mean_load_parameters(dae, parts.forcing)
    pv.update(p or {})
    return equilibrium(dae, pv, fixed=fixed, tol=tol)


# ---------------------------------------------------------------------------------------------
# modes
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
               p: dict | None = None) -> SparModes:
    """Modes of the spar with every line on ``rope_model`` at the mean-load equilibrium.

    ``parts``: from ``build_parts(case, 60.0, window=None)`` (short tables: the forcing is
    zero here anyway). ``dae``: an already built spar model of ``rope_model``. ``stiffness``:
    its :func:`mooring_stiffness` (computed when ``None``) for the Eq 14 surge period.
    ``p``: rope parameter values other than the case's (e.g. ``{"line1.tau": 90.0, ...}``),
    applied to the spar and to the mooring model alike.
    """
    parts = parts or build_parts(case, 60.0, window=None)
    dae = dae or spar_model(case, rope_model, parts=parts)
    op = spar_equilibrium(dae, parts, p=p)
    lm = linearize(dae, op, inputs=[], outputs=[])
    shape_states = [f"hull.{d}" for d in case.dofs]
    table = modes(lm, shape_states=shape_states)
    M = _hull(case, parts).mass_matrix()
    rows = []
    for r in table.oscillatory:
        part = _participation(r["shape"], M)
        dof = max(part, key=part.get)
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
                     "dof": max(part, key=part.get) if moving else None,
                     "participation": part if moving else {}})
    m11 = float(M[0, 0])
    try:
        ms = stiffness or mooring_stiffness(case, rope_model, parts, pose=_pose(op), p=p)
        T_N = natural_period_from_stiffness(m11, ms.linear, input="pose.surge",
                                            output="mooring.Fx", bracket=(10.0, 5000.0))
    except SolverError as err:
        log.warning("no Eq 14 surge period for %s: %s", rope_model, err)
        T_N = float("nan")
    return SparModes(rope_model, op, lm, tuple(rows), T_N, m11)


def _pose(op: OperatingPoint) -> np.ndarray:
    names = op.dae.names["x"]
    return np.array([op[f"hull.{d}"] if f"hull.{d}" in names else 0.0 for d in DOFS])


# ---------------------------------------------------------------------------------------------
# the mooring alone under prescribed motion: K(T), C(T)
# ---------------------------------------------------------------------------------------------
def mooring_model(case, rope_model: str = "sls", parts: SparParts | None = None) -> Dae:
    """The mooring lines alone, the hull pose an input (prescribed motion).

    Inputs ``pose.surge .. pose.yaw`` [m, rad]; states the rope states ``line<i>.T_relax``;
    outputs ``mooring.Fx, Fy, Fz`` [N] and ``Mx, My, Mz`` [N m] (the generalised force of
    all lines on the hull, moments about the displaced body origin, as in the spar model),
    and every line block's outputs (``line<i>.tension``, ``line<i>.tension_qs``, ...).
    Fairleads follow the exact rigid-body kinematics (:func:`symmoor.mooring.fairlead_position`).
    """
    if rope_model not in LINE_MODELS:
        raise ModelError(f"unknown rope model {rope_model!r}; choose from {list(LINE_MODELS)}")
    parts = parts or build_parts(case, 60.0, window=None)
    u = {d: sym("pose", d) for d in DOFS}
    pose = ca.vertcat(*u.values())
    T_bar = None
    if rope_model == "dual":
        q_bar = mean_offset(parts, _hull(case, parts))
        T_bar = [float(t.tension(*case.mooring.span(t.line, q_bar))) for t in parts.tables]
    blocks, total = [], ca.MX.zeros(6)
    for i, table in enumerate(parts.tables):
        kw = {"T_bar": T_bar[i]} if T_bar is not None else {}
        if rope_model == "wiechert":
            kw["arms"] = case.wiechert_arms(table.line)
        b = line_force_block(f"line{i + 1}", table, fairlead_position(pose, table.line.fairlead_body),
                             rope_model, reference=pose[:3], **kw)
        blocks.append(b)
        total = total + ca.vertcat(b.out["force"], b.out["moment"])
    out = {k: total[i] for i, k in enumerate(_FORCE_NAMES)}
    blocks.append(Block("pose", u=u, values=dict.fromkeys(u, 0.0),
                        units={d: ("m" if i < 3 else "rad") for i, d in enumerate(DOFS)}))
    blocks.append(Block("mooring", out=out, units={k: ("N" if k[0] == "F" else "N*m")
                                                    for k in _FORCE_NAMES}))
    return assemble(blocks, name=f"mooring_{rope_model}")


def rope_shape(case, rope_model: str, omega, p: dict | None = None) -> np.ndarray:
    """Rope-law factor ``S(omega)`` of the lumped line models: tension change per static one [-].

    static 1; storm and dual ``r0``; sls ``1 + (r0 - 1) i w tau / (1 + i w tau)``; wiechert
    ``1 + sum_k r_k i w tau_k / (1 + i w tau_k)`` (DESIGN.md 4.3, digest Eqs 12-13 over AE_inf).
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
    arms = [(r0 - 1.0, tau)] if rope_model == "sls" else case.wiechert_arms(lines[0])
    if rope_model == "wiechert" and ("line1.r" in p or "line1.tau" in p):
        rk = np.ravel(p.get("line1.r", [a for a, _ in arms]))
        tk = np.ravel(p.get("line1.tau", [b for _, b in arms]))
        arms = list(zip(rk, tk))
    s = np.ones_like(w, dtype=complex)
    for rk, tk in arms:
        iwt = 1j * w * tk
        s = s + rk * iwt / (1.0 + iwt)
    return s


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
        pose = _pose(spar_equilibrium(spar_model(case, rope_model, parts=parts), parts, p=p))
    pose = np.asarray(pose, float).ravel()
    periods = np.geomspace(1.0, 1e5, 200) if periods is None else \
        np.atleast_1d(np.asarray(periods, float))
    dae = dae or mooring_model(case, rope_model, parts)
    op = equilibrium(dae, p, u={f"pose.{d}": pose[i] for i, d in enumerate(DOFS)})
    n = parts.n_lines
    motions = [f"pose.{d}" for d in DOFS]
    outs = ([f"mooring.{k}" for k in _FORCE_NAMES] + [f"line{i + 1}.tension" for i in range(n)]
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


# ---------------------------------------------------------------------------------------------
# frequency-domain response
# ---------------------------------------------------------------------------------------------
def _expected_abs(mu, sigma):
    """``E|u|`` of a Gaussian ``u`` with mean ``mu`` and standard deviation ``sigma``."""
    mu, sigma = np.abs(np.asarray(mu, float)), np.asarray(sigma, float)
    s = np.maximum(sigma, 1e-300)
    return s * math.sqrt(2 / math.pi) * np.exp(-mu**2 / (2 * s**2)) + mu * erf(mu / (s * math.sqrt(2)))


def _trapz(y, x, axis=-1):
    return np.trapezoid(y, x, axis=axis)


def _drift_spectrum(env, geo, mu, n_inner: int = 3000) -> np.ndarray:
    """One-sided spectrum of the slow-drift force ``|X|^2`` [N^2 s/rad] at difference frequencies ``mu``.

    With ``X = sum a_i sqrt(D_i) exp(i(w_i t + phi_i))`` (symmoor.forcing) the fluctuation of
    ``|X|^2`` has ``S_F(mu) = 8 int S(w) D(w) S(w + mu) D(w + mu) dw`` over the wave band; its
    integral is the squared mean drift force.
    """
    w = env.waves
    om = np.linspace(w.omega_low, w.omega_high, n_inner)
    SD = w.spectrum(om) * drift_coefficient(env.drift, om, geo.drift_radius, geo.rho)
    mu = np.atleast_1d(mu)
    out = np.empty(mu.size)
    for k, m in enumerate(mu):
        shifted = np.interp(om + m, om, SD, right=0.0)
        out[k] = 8.0 * _trapz(SD * shifted, om)
    return out


@dataclass(frozen=True)
class SpectralResponse:
    """Frequency-domain response of the spar to waves, gusts and slow drift.

    Attributes
    ----------
    rope_model
        Line model.
    omega
        Frequencies [rad/s].
    outputs
        Output names (e.g. ``hull.surge``, ``line1.tension``).
    transfer
        Source (``waves``, ``wind``, ``drift``) -> complex (n_omega, n_outputs): per unit wave
        amplitude [unit/m], per unit gust speed [unit/(m/s)], per unit drift force [unit/N].
    input_spectra
        Source -> one-sided spectrum [m^2 s/rad, (m/s)^2 s/rad, N^2 s/rad].
    spectra
        Output -> one-sided response spectrum [unit^2 s/rad] (all sources).
    std
        Output -> ``{"waves", "wind", "drift", "total"}`` standard deviations [unit].
    drag_factors
        Per strip, the stochastic-to-deterministic drag linearisation ratio
        ``E|u_r| / |mean u_r|`` [-] (1 without stochastic linearisation).
    iterations
        Fixed-point iterations of the drag linearisation.
    linear
        The final linear model (inputs ``waves``, ``wind``, ``drift`` in the order above are
        not columns: the wave input combines the wave channels per frequency).
    """

    rope_model: str
    omega: np.ndarray
    outputs: tuple[str, ...]
    transfer: dict
    input_spectra: dict
    spectra: dict
    std: dict
    drag_factors: np.ndarray
    iterations: int
    linear: LinearModel = field(repr=False)

    def rows(self) -> list[dict]:
        """One dict per output: ``output`` and the standard deviations per source."""
        return [{"output": o, **self.std[o]} for o in self.outputs]


def _state_transfer(A, B, omega):
    n = A.shape[0]
    M = 1j * omega[:, None, None] * np.eye(n) - A[None]
    return np.linalg.solve(M, np.broadcast_to(B.astype(complex), (omega.size, *B.shape)))


def frequency_response(case, rope_model: str = "sls", parts: SparParts | None = None, *,
                       outputs: Sequence[str] = ("hull.surge", "line1.tension"), omega=None,
                       stochastic_drag: bool = True, max_iter: int = 50, tol: float = 1e-6,
                       dae: Dae | None = None, p: dict | None = None) -> SpectralResponse:
    """Transfer functions, response spectra and standard deviations in the case's storm.

    The spar graph is linearised at its mean-load equilibrium with one value of every
    forcing table promoted to an input (at ``t = 0`` the Hermite look-up returns exactly that
    value): the wave channels (Morison inertia force and moment, keel pressure, strip
    velocities), the gust and ``drift_p``. Per frequency the wave channels combine by
    :func:`symmoor.forcing.wave_channel_coefficients` into one input per unit wave amplitude;
    the drift force ``F = p^2 + q^2`` linearised at ``p = sqrt(F_mean)`` gives
    ``dF = 2 p dp``. Spectra: JONSWAP over the wave band, NPD gusts at the wind centroid over
    the gust band, and the Newman slow-drift spectrum (see :func:`_drift_spectrum`); the
    three are independent, so response spectra add.

    Quadratic drag (``stochastic_drag=True``): the graph's linearisation gives each strip
    the drag slope ``rho C_d D dz |U_j|`` x 2 about the mean current ``U_j``; the statistical
    (Borgman) linearisation replaces it by ``rho C_d D dz E|u_r|`` (``E[d(|u|u)/du] = 2 E|u|``)
    for a Gaussian relative velocity ``u_r`` of mean ``U_j`` and standard deviation
    ``sigma_j`` (with zero current ``sqrt(8/pi) sigma_j rho C_d D/2`` per unit length).
    Both the damping (hull velocity) and the excitation (wave velocity) of the strip scale by
    ``E|u_r| / |U_j|``; ``sigma_j`` comes from the response itself, so the ratio is iterated
    to a fixed point (relative change below ``tol``). In-line (wave-heading) terms only: the
    paper's environment is collinear; transverse terms keep the deterministic slope.

    Parameters
    ----------
    outputs
        Output names of the spar model (``hull.surge``, ``line<i>.tension``, ...).
    omega
        Frequencies [rad/s]; default log-spaced from the lowest gust frequency to the top of
        the wave band, refined around the surge resonance.
    p
        Rope parameter values other than the case's (e.g. ``line<i>.tau`` [s]).
    """
    parts = parts or build_parts(case, 60.0, window=None)
    dae = dae or spar_model(case, rope_model, parts=parts)
    fo, env, geo = parts.forcing, case.environment, parts.forcing.geometry
    op = spar_equilibrium(dae, parts, p=p)
    wave_ch = [q for q in fo.channels if q in ("wave_force", "wave_moment", "wave_heave")
               or (q.startswith("u") and q[1:].isdigit())]
    ins = [f"{fo.name}.{q}[0]" for q in wave_ch] + [f"{fo.name}.gust[0]", f"{fo.name}.drift_p[0]"]
    lm0 = linearize(dae, op, inputs=ins, outputs=list(outputs))
    if omega is None:
        lo = 2 * math.pi * env.wind.freq_low
        omega = np.unique(np.r_[np.geomspace(lo, env.waves.omega_high, 4000),
                                np.linspace(0.005, 0.3, 3000)])
    omega = np.asarray(omega, float)
    coeff = wave_channel_coefficients(geo, omega)
    Gw = np.stack([coeff[q] for q in wave_ch], axis=1)              # (n_omega, n_wave)
    p0 = math.sqrt(max(mean_drift_force(env, geo.drift_radius, geo.rho), 0.0))
    band_w = (omega >= env.waves.omega_low) & (omega <= env.waves.omega_high)
    S_eta = np.where(band_w, env.waves.spectrum(omega), 0.0)
    f = omega / (2 * math.pi)
    band_g = (f >= env.wind.freq_low) & (f <= env.wind.freq_high)
    S_gust = np.where(band_g, npd_spectrum(f, env.wind.U0, geo.wind_height) / (2 * math.pi), 0.0) \
        if env.wind.U0 > 0 else np.zeros_like(omega)
    S_drift = _drift_spectrum(env, geo, omega) if p0 > 0 else np.zeros_like(omega)

    # strips: which inputs are strip velocities, the hull velocities they load
    z = np.asarray(geo.strip_z)
    strip_cols = [wave_ch.index(f"u{j}") for j in range(len(z))]
    cw = math.cos(env.waves.heading)
    if abs(cw) < 1e-9:
        raise ModelError("stochastic drag linearisation needs waves with an x component")
    mu = case.environment.current.speed_at(z) * math.cos(env.current.heading)
    iv0 = lm0.state_index("hull.surge_vel")
    iv4 = lm0.state_index("hull.pitch_vel") if "hull.pitch_vel" in lm0.states else None
    ix0 = lm0.state_index("hull.surge")
    ix4 = lm0.state_index("hull.pitch") if "hull.pitch" in lm0.states else None
    Gu = Gw[:, strip_cols]                                          # wave velocity per strip

    rho = np.ones(len(z))
    it = 0
    while True:
        A, B, C, D = lm0.A.copy(), lm0.B.copy(), lm0.C.copy(), lm0.D.copy()
        for j, c in enumerate(strip_cols):
            dr = rho[j] - 1.0
            if dr == 0.0:
                continue
            for M_, N_ in ((A, B), (C, D)):
                col = N_[:, c].copy()
                M_[:, iv0] -= dr * col / cw
                if iv4 is not None:
                    M_[:, iv4] -= dr * z[j] * col / cw
                N_[:, c] += dr * col
        X = _state_transfer(A, B, omega)                            # (n_omega, nx, nu)
        nw = len(wave_ch)
        Xw = np.einsum("wxk,wk->wx", X[:, :, :nw], Gw)               # per unit wave amplitude
        Xg, Xd = X[:, :, nw], X[:, :, nw + 1] / (2 * p0) if p0 > 0 else X[:, :, nw + 1] * 0
        if not stochastic_drag:
            break

        def vel(Xs):                                                # hull strip velocity
            v = 1j * omega[:, None] * (Xs[:, ix0, None] + (z[None] * Xs[:, ix4, None]
                                                           if ix4 is not None else 0.0))
            return v
        ur_w = cw * Gu - vel(Xw)
        var = (_trapz(np.abs(ur_w) ** 2 * S_eta[:, None], omega, axis=0)
               + _trapz(np.abs(vel(Xg)) ** 2 * S_gust[:, None], omega, axis=0)
               + _trapz(np.abs(vel(Xd)) ** 2 * S_drift[:, None], omega, axis=0))
        if np.any(np.abs(mu) == 0):
            raise ModelError("stochastic drag linearisation needs a mean current at every strip "
                             f"(current speeds {np.abs(mu)} m/s)")
        new = _expected_abs(mu, np.sqrt(var)) / np.abs(mu)
        it += 1
        change = float(np.max(np.abs(new - rho) / rho))
        rho = new
        if change < tol:
            break
        if it >= max_iter:
            raise SolverError(f"stochastic drag linearisation did not converge in {max_iter} "
                              f"iterations (last relative change {change:.3g})")
    lm = LinearModel(A, B, C, D, lm0.states, lm0.inputs, lm0.outputs, op)
    Hw = np.einsum("ox,wxk->wok", C, X) + D[None]                   # (n_omega, ny, nu)
    H = {"waves": np.einsum("wok,wk->wo", Hw[:, :, :nw], Gw),
         "wind": Hw[:, :, nw],
         "drift": Hw[:, :, nw + 1] / (2 * p0) if p0 > 0 else Hw[:, :, nw + 1] * 0}
    S_in = {"waves": S_eta, "wind": S_gust, "drift": S_drift}
    spectra, std = {}, {}
    for k, o in enumerate(outputs):
        parts_ = {s: np.abs(H[s][:, k]) ** 2 * S_in[s] for s in H}
        spectra[o] = sum(parts_.values())
        std[o] = {s: float(math.sqrt(_trapz(v, omega))) for s, v in parts_.items()}
        std[o]["total"] = float(math.sqrt(_trapz(spectra[o], omega)))
    return SpectralResponse(rope_model, omega, tuple(outputs), H, S_in, spectra, std, rho, it, lm)


# ---------------------------------------------------------------------------------------------
# time domain, for the comparison
# ---------------------------------------------------------------------------------------------
def time_domain_std(case, rope_model: str = "sls", *, duration: float = 10800.0,
                    transient: float = 1200.0, dt_out: float = 0.5,
                    outputs: Sequence[str] = ("hull.surge", "line1.tension"),
                    rtol: float = 1e-6, atol: float = 1e-6, jit: bool = True) -> dict:
    """Standard deviations of ``outputs`` after ``transient`` [s] of an IDAS storm run.

    The run starts at the mean-load equilibrium (rope states relaxed there) with the case's
    seed, windowed forcing tables and chunks of 25 s. Returns ``{output: std}`` plus
    ``mean:<output>`` entries and ``wall_s``.
    """
    from .model import CHUNK_SPAN
    from .simulate import simulate

    parts = build_parts(case, duration)
    dae = spar_model(case, rope_model, parts=parts)
    op = spar_equilibrium(dae, parts)
    t = np.arange(0.0, duration + 0.5 * dt_out, dt_out)
    opts = {"jit": True, "compiler": "shell", "jit_options": {"flags": ["-O0"], "verbose": False}} \
        if jit else {}
    res = simulate(dae, t, x0=op.x, rtol=rtol, atol=atol, options=opts,
                   windows=parts.forcing.windows(), chunk_steps=int(round(CHUNK_SPAN / dt_out)))
    keep = res.t >= transient
    out: dict = {"wall_s": res.wall_s}
    for o in outputs:
        y = np.asarray(res[o], float)[keep]
        out[o] = float(np.std(y))
        out[f"mean:{o}"] = float(np.mean(y))
    return out


# ---------------------------------------------------------------------------------------------
# command line
# ---------------------------------------------------------------------------------------------
def _write_matrix_csv(path: Path, periods, M) -> Path:
    head = ["period_s"] + [f"{f}_{d}" for f in _FORCE_NAMES for d in DOFS]
    rows = np.column_stack([periods, M.reshape(len(periods), 36)])
    np.savetxt(path, rows, delimiter=",", header=",".join(head), comments="", fmt="%.10g")
    return path


def _linearize_command(args: argparse.Namespace) -> int:
    from .case import load_case
    from .plots.linear import plot_damping_ratio, plot_stiffness_vs_period

    case = load_case(args.case)
    parts = build_parts(case, 60.0, window=None)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    periods = np.geomspace(args.period_min, args.period_max, args.n_periods)
    written = []
    for m in args.model:
        dae = spar_model(case, m, parts=parts)
        op = spar_equilibrium(dae, parts)
        ms = mooring_stiffness(case, m, parts, periods=periods, pose=_pose(op))
        md = spar_modes(case, m, parts, dae=dae, stiffness=ms)
        print(md.to_text())
        frac = ms.geometric_fraction()
        print("geometric (line-direction) share of the long-period diagonal stiffness: "
              + ", ".join(f"{d} {100 * v:.1f} %" for d, v in frac.items()))
        print()
        written.append(_write_matrix_csv(out / f"K_{m}.csv", periods, ms.K.real))
        written.append(_write_matrix_csv(out / f"Kloss_{m}.csv", periods, ms.K.imag))
        written.append(_write_matrix_csv(out / f"C_{m}.csv", periods, ms.damping))
        if m in ("sls", "wiechert"):
            written.append(plot_stiffness_vs_period(case, ms, out / f"fig09_{m}.png"))
            written.append(plot_damping_ratio(case, ms, out / f"fig10_{m}.png"))
        if args.spectra:
            from .plots.linear import plot_response_spectra

            sr = frequency_response(case, m, parts, dae=dae)
            print(f"frequency-domain standard deviations ({m}, stochastic drag, "
                  f"{sr.iterations} iterations):")
            for row in sr.rows():
                print("  " + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{v}"
                                       for k, v in row.items()))
            written.append(plot_response_spectra(sr, out / f"spectra_{m}.png"))
    print(f"written to {out}:")
    for p in written:
        print(f"  {p}")
    return 0


def add_linearize_command(subparsers) -> argparse.ArgumentParser:
    """Add ``symmoor linearize [CASE.toml] [--model M ...] [--out DIR]`` to argparse ``subparsers``.

    Prints the modal table of each rope model and writes, per model, ``K_<model>.csv``
    (storage stiffness K'(T)), ``Kloss_<model>.csv`` (K''(T)) and ``C_<model>.csv``
    (C(T) = K''(T)/omega, equivalent viscous damping) with one row per period and 36 columns
    ``<Fx..Mz>_<surge..yaw>`` in SI, and for sls/wiechert the Fig 9 and Fig 10 PNGs.
    """
    p = subparsers.add_parser(
        "linearize", help="modes, period-dependent mooring stiffness K(T) and damping C(T)",
        description="Linearise the spar at its mean-load equilibrium (OMAE2010-20040 Eqs 12-15 "
                    "from the full model): modal table, K(T) and C(T) as CSV, Figs 9-10.")
    p.add_argument("case", nargs="?", default=None,
                   help="case TOML (default: the embedded OMAE2010-20040 spar)")
    p.add_argument("--model", nargs="+", default=["sls"], choices=list(LINE_MODELS),
                   help="rope model(s) (default sls)")
    p.add_argument("--out", default="linearize", help="output folder (default: linearize)")
    p.add_argument("--period-min", type=float, default=1.0, help="shortest period [s] (default 1)")
    p.add_argument("--period-max", type=float, default=1e5, help="longest period [s] (default 1e5)")
    p.add_argument("--n-periods", type=int, default=200, help="number of periods (default 200)")
    p.add_argument("--spectra", action="store_true",
                   help="also the storm's response spectra and standard deviations (surge, line 1)")
    p.set_defaults(func=_linearize_command)
    return p
