"""The line-level SLS implied by the ``creep`` line: (r_line, tau_line) fitted by IPOPT.

A line's complex stiffness ``k(T) = dT/dr`` (fairlead tension per horizontal fairlead motion
away from the anchor, harmonic convention ``exp(+i omega t)``) comes from the linearised graph
of the ``creep`` line (:func:`symmoor.creep.single_line_model`). The lumped ``sls`` model of
the same line has ``k_sls(T) = k_qs (1 + (r - 1) i omega tau / (1 + i omega tau))`` with
``k_qs`` the static table's slope (the same at both models' long-period limit, check (b) of
docs/creep.md). :func:`fit_line_sls` finds the ``(r_line, tau_line)`` minimising the mean
squared relative misfit ``|k_sls - k| / |k|`` over log-spaced periods of a band, by IPOPT
over ``log(r - 1)`` and ``log tau``.

With ``[rope] lumped = "line"`` in a case, the ``sls`` model uses each line's fit at the
zero-offset pose instead of the material's ``r0`` and ``tau`` (:func:`lumped_line_sls`).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np

from .creep import creep_tables, line_stiffness, polyester_index, single_line_model
from .errors import CaseError, SolverError
from .linear import equilibrium, linearize
from .material import complex_modulus, loss_stiffness_sym, storage_stiffness_sym
from .tables import build_tables

__all__ = ["LineSLS", "fit_line_sls", "lumped_line_sls", "write_line_sls_csv", "N_BAND_PERIODS"]

#: log-spaced periods of the fit band
N_BAND_PERIODS = 41
_IPOPT = {"print_time": False, "ipopt.print_level": 0, "ipopt.sb": "yes", "ipopt.tol": 1e-12,
          "ipopt.max_iter": 500}


@dataclass(frozen=True)
class LineSLS:
    """The SLS of one line that best matches its ``creep`` line stiffness over a band.

    Attributes
    ----------
    line
        1-based line number.
    name
        Line name.
    r_line
        Line-level instantaneous-to-relaxed stiffness ratio [-] (the material's r0 is
        E0A / AE_inf).
    tau_line
        Line-level relaxation time [s].
    rms_misfit
        Root mean square of ``|k_sls - k_creep| / |k_creep|`` over the band's periods [-].
    band
        ``(T_min, T_max)`` [s].
    pose
        Hull pose (6) the line was linearised at [m, rad].
    periods
        The band's periods [s].
    k_creep
        Complex line stiffness of the ``creep`` line at ``periods`` [N/m].
    k_static
        Static (long-period) line stiffness ``dT_qs/dr`` from the static table [N/m].
    r0, tau
        The polyester's material ratio and relaxation time [-, s].
    """

    line: int
    name: str
    r_line: float
    tau_line: float
    rms_misfit: float
    band: tuple[float, float]
    pose: np.ndarray = field(repr=False)
    periods: np.ndarray = field(repr=False)
    k_creep: np.ndarray = field(repr=False)
    k_static: float = 0.0
    r0: float = 1.0
    tau: float = 0.0

    def k_sls(self, periods=None, r: float | None = None, tau: float | None = None) -> np.ndarray:
        """Complex stiffness of a lumped SLS line (default the fit) at ``periods`` [s] [N/m]."""
        T = self.periods if periods is None else np.atleast_1d(np.asarray(periods, float))
        r = self.r_line if r is None else r
        tau = self.tau_line if tau is None else tau
        iwt = 1j * (2 * np.pi / T) * tau
        return self.k_static * (1.0 + (r - 1.0) * iwt / (1.0 + iwt))


def _line_index(case, line) -> int:
    names = [ln.name for ln in case.mooring.lines]
    if isinstance(line, str):
        if line in names:
            return names.index(line)
        raise CaseError(f"line = {line!r} is not a line of the case; lines: {', '.join(names)}")
    if isinstance(line, (int, np.integer)) and not isinstance(line, bool) and 1 <= line <= len(names):
        return int(line) - 1
    raise CaseError(f"line = {line!r}: give the 1-based number (1..{len(names)}) or the name")


def _check_band(band) -> tuple[float, float]:
    try:
        lo, hi = (float(b) for b in band)
    except (TypeError, ValueError):
        raise CaseError(f"band = {band!r} must be two periods (T_min, T_max) in s") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise CaseError(f"band = {band!r} must satisfy 0 < T_min < T_max (s)")
    return lo, hi


def _check_pose(pose) -> np.ndarray:
    if pose is None:
        return np.zeros(6)
    q = np.asarray(pose, float).ravel()
    if q.size != 6 or not np.all(np.isfinite(q)):
        raise CaseError(f"pose = {pose!r} must be 6 finite numbers (surge, sway, heave [m], "
                        "roll, pitch, yaw [rad])")
    return q


def fit_line_sls(case, line, band: Sequence[float] = (60.0, 1200.0), pose=None, *,
                 parts=None) -> LineSLS:
    """Equivalent lumped SLS ``(r_line, tau_line)`` of one line of ``case`` (see the module).

    Parameters
    ----------
    case
        The case.
    line
        1-based line number or line name.
    band
        Period band ``(T_min, T_max)`` [s] of the fit (default 60-1200 s).
    pose
        Hull pose (6) [m, rad] to linearise at; default the zero-offset rest position.
    parts
        :class:`symmoor.model.SparParts` whose tables to use (built when ``None``).

    Returns
    -------
    LineSLS
        ``r_line``, ``tau_line``, ``rms_misfit``, ``band`` and the stiffness data.

    Raises
    ------
    CaseError
        For an unknown line, a bad band or pose, or a line without polyester.
    SolverError
        When IPOPT does not converge.
    """

    i = _line_index(case, line)
    lo, hi = _check_band(band)
    q = _check_pose(pose)
    ln = case.mooring.lines[i]
    if polyester_index(ln) < 0:
        raise CaseError(f"line {i + 1} ({ln.name!r}) has no polyester segment: no line SLS")
    tables = parts.tables if parts is not None else build_tables(case.mooring)
    ct = creep_tables(case.mooring, tables)[i]
    dae = single_line_model(ln, tables[i], ctable=ct, pose=q)
    periods = np.geomspace(lo, hi, N_BAND_PERIODS)
    k = line_stiffness(dae, periods)
    op = equilibrium(dae, u={"motion.dr": 0.0})
    k_qs = float(linearize(dae, op, inputs=["motion.dr"], outputs=["line.tension_qs"]).D[0, 0])
    r, tau = _fit(periods, k, k_qs, ln.r0, ln.tau)
    kf = k_qs * complex_modulus(2 * np.pi / periods, 1.0, [(r - 1.0, tau)])
    rms = float(np.sqrt(np.mean(np.abs(kf - k) ** 2 / np.abs(k) ** 2)))
    return LineSLS(i + 1, ln.name, r, tau, rms, (lo, hi), q, periods, k, k_qs, float(ln.r0),
                   float(ln.tau))


def _fit(periods, k, k_qs, r0, tau0) -> tuple[float, float]:
    """IPOPT over ``x = (log(r - 1), log tau)``; a few deterministic starts, the best kept."""
    x = ca.MX.sym("x", 2)
    rm1, tau = ca.exp(x[0]), ca.exp(x[1])
    f = 0.0
    for T, kc in zip(periods, k):
        # the line's SLS: k_qs (1 + (r-1) i wt / (1 + i wt)), Eqs 12-13 with AE_inf = k_qs
        re = storage_stiffness_sym(T, k_qs, [k_qs * rm1], [tau])
        im = loss_stiffness_sym(T, [k_qs * rm1], [tau])
        f = f + ((re - kc.real) ** 2 + (im - kc.imag) ** 2) / abs(kc) ** 2
    f = f / len(periods)
    solver = ca.nlpsol("line_sls", "ipopt", {"x": x, "f": f}, _IPOPT)
    best = None
    for rs in (0.5, 1.0):
        for ts in (0.5, 1.0, 2.0, 4.0):
            x0 = [math.log(max(r0 - 1.0, 1e-3) * rs), math.log(tau0 * ts)]
            sol = solver(x0=x0, lbx=[math.log(1e-4), math.log(1e-2)], ubx=[math.log(1e3), math.log(1e6)])
            ok = bool(solver.stats().get("success", False))
            run = (float(sol["f"]), np.asarray(sol["x"]).ravel(), ok)
            if ok and (best is None or run[0] < best[0]):
                best = run
    if best is None:
        raise SolverError(f"fit_line_sls: IPOPT did not converge ({solver.stats().get('return_status')})")
    return 1.0 + math.exp(best[1][0]), math.exp(best[1][1])


_LUMPED: dict[int, tuple[object, list[LineSLS]]] = {}


def lumped_line_sls(case) -> list[LineSLS]:
    """Every line's :func:`fit_line_sls` at the zero-offset pose and the default band (cached
    per case object): the ``sls`` model's parameters under ``[rope] lumped = "line"``."""
    hit = _LUMPED.get(id(case))
    if hit is not None and hit[0] is case:
        return hit[1]
    fits: list[LineSLS] = []
    done: dict[tuple, LineSLS] = {}
    for i, ln in enumerate(case.mooring.lines):
        sig = (tuple(ln.segments),) + tuple(round(v, 6) for v in case.mooring.span(ln))
        if sig in done:
            f0 = done[sig]
            fits.append(LineSLS(i + 1, ln.name, f0.r_line, f0.tau_line, f0.rms_misfit, f0.band,
                                f0.pose, f0.periods, f0.k_creep, f0.k_static, f0.r0, f0.tau))
            continue
        f = fit_line_sls(case, i + 1)
        done[sig] = f
        fits.append(f)
    _LUMPED[id(case)] = (case, fits)
    return fits


def write_line_sls_csv(path, fits: Sequence[LineSLS]) -> Path:
    """``line_sls.csv``: columns ``line, r_line, tau_line_s, rms_misfit`` (one row per line)."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["line", "r_line", "tau_line_s", "rms_misfit"])
        for f in fits:
            w.writerow([f.line, f"{f.r_line:.8g}", f"{f.tau_line:.8g}", f"{f.rms_misfit:.6g}"])
    tmp.replace(path)
    return path
