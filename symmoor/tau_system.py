"""System-level check of the relaxation time tau: sweeps and the derivative of the maximum tension.

How the choice of the SLS relaxation time tau shows in the moored spar itself, not only in the
rope's K'(T) (:mod:`symmoor.design`):

* :func:`tau_sweep`: per tau (and for the case's Wiechert model) the surge natural period and
  damping ratio of the linearised spar (:func:`symmoor.spar_linear.spar_modes`), the
  frequency-domain standard deviations of surge and line-1 tension
  (:func:`symmoor.spar_linear.frequency_response`) and the time-domain maxima of line-1
  tension and |surge| from IDAS storm runs (:class:`symmoor.storm.StormModel`, the ``general``
  graph with ``line<i>.tau`` set).
* :func:`max_tension_sensitivity`: the derivative of the time-domain maximum line-1 tension
  with respect to tau from the forward sensitivities of :mod:`symmoor.sensitivity`
  (re-exported here: :func:`simulate_sensitivity`, :class:`Sensitivity`), beside a central
  finite difference of two runs.

SI units throughout: tau [s], tensions [N], surge [m].

References
----------
OMAE2010-20040 (Kim, Kyoung & Sablok) section 3 (choice of tau) and Eqs 12-15; IDAS forward
sensitivity analysis: Hindmarsh et al. (2005), ACM TOMS 31(3), 363-396.
"""

from __future__ import annotations

import logging
import math
import time as _time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from .case import Case
from .errors import CaseError
from .model import build_parts, rope_parameters, spar_model
from .sensitivity import Sensitivity, simulate_sensitivity
from .simulate import simulate
from .spar_linear import frequency_response, spar_modes
from .storm import StormModel, StormSettings

__all__ = ["TauSweep", "tau_sweep", "Sensitivity", "simulate_sensitivity",
           "max_tension_sensitivity", "COLUMNS"]

log = logging.getLogger(__name__)

#: columns of a :class:`TauSweep` row (SI): label, rope model, tau [s]; linear: surge
#: natural and damped period [s], damping ratio [-], Eq 14 surge period [s]; frequency
#: domain: std of surge [m] and line-1 tension [N]; time domain (after the transient): max
#: line-1 tension [N], max |surge| [m], std of surge [m] and line-1 tension [N], wall time [s]
COLUMNS = ("label", "rope_model", "tau_s", "natural_period_s", "damped_period_s",
           "damping_ratio", "eq14_period_s", "fd_std_surge_m", "fd_std_tension1_N",
           "td_max_tension1_N", "td_max_abs_surge_m", "td_std_surge_m", "td_std_tension1_N",
           "td_wall_s")


# ---------------------------------------------------------------------------------------------
# the spar: tau sweep and the derivative of the maximum tension
# ---------------------------------------------------------------------------------------------
def _tau_overrides(sm, tau: float) -> dict[str, np.ndarray]:
    """``line<i>.tau`` of the ``general`` graph with the first (SLS) arm's entry set to ``tau``."""

    base = rope_parameters(sm.case, sm.parts, "sls")
    out = {}
    for i in range(sm.parts.n_lines):
        v = np.array(base[f"line{i + 1}.tau"], float)
        v[0] = tau
        out[f"line{i + 1}.tau"] = v
    return out


def _positive_taus(taus) -> list[float]:
    vals = [float(v) for v in np.atleast_1d(np.asarray(taus, float))]
    bad = [v for v in vals if not (math.isfinite(v) and v > 0)]
    if bad or not vals:
        raise CaseError(f"taus must be positive relaxation times [s], got {list(np.atleast_1d(taus))}")
    return vals


@dataclass(frozen=True)
class TauSweep:
    """Rows of :func:`tau_sweep`: one dict per tau and one for the Wiechert model (keys
    :data:`COLUMNS`, SI), with the settings of the time-domain runs."""

    rows: tuple[dict, ...]
    duration: float
    transient: float
    seed: int
    settings: dict = field(default_factory=dict)

    def column(self, key: str, rope_model: str = "sls") -> np.ndarray:
        """One column over the rows of ``rope_model`` as an array."""
        return np.array([r[key] for r in self.rows if r["rope_model"] == rope_model], float)

    def to_text(self) -> str:
        """Fixed-width table (periods [s], damping [%], surge [m], tension [kN])."""
        head = (f"{'model':<10}{'tau [s]':>9}{'T_n [s]':>9}{'T_d [s]':>9}{'zeta [%]':>9}"
                f"{'Eq14 [s]':>9}{'FD sd x':>9}{'FD sd T1':>10}{'TD max T1':>11}{'TD max|x|':>10}"
                f"{'TD sd x':>9}{'TD sd T1':>10}")
        units = (f"{'':<10}{'':>9}{'':>9}{'':>9}{'':>9}{'':>9}{'[m]':>9}{'[kN]':>10}{'[kN]':>11}"
                 f"{'[m]':>10}{'[m]':>9}{'[kN]':>10}")
        lines = [f"seed {self.seed}, {self.duration:g} s, statistics after {self.transient:g} s",
                 head, units]
        for r in self.rows:
            tau = f"{r['tau_s']:.1f}" if math.isfinite(r["tau_s"]) else "arms"
            lines.append(f"{r['label']:<10}{tau:>9}{r['natural_period_s']:>9.2f}"
                         f"{r['damped_period_s']:>9.2f}{100 * r['damping_ratio']:>9.2f}"
                         f"{r['eq14_period_s']:>9.2f}{r['fd_std_surge_m']:>9.3f}"
                         f"{r['fd_std_tension1_N'] / 1e3:>10.1f}{r['td_max_tension1_N'] / 1e3:>11.1f}"
                         f"{r['td_max_abs_surge_m']:>10.2f}{r['td_std_surge_m']:>9.3f}"
                         f"{r['td_std_tension1_N'] / 1e3:>10.1f}")
        return "\n".join(lines)


def tau_sweep(case: Case, taus: Sequence[float], *, parts=None, duration: float = 10800.0,
              transient: float | None = None, seed: int = 1, wiechert: bool = True,
              wiechert_arms: Sequence[tuple[float, float]] | None = None,
              time_domain: bool = True, storm=None, rtol: float = 1e-6, atol: float = 1e-6,
              jit: bool = False, progress: Callable[[str], None] | None = None,
              creep: bool = False) -> TauSweep:
    """The paper case's response against the SLS relaxation time, linear and time domain.

    Parameters
    ----------
    case
        The case (SI), e.g. ``symmoor.case.load_case()``; its lines are set to the SLS model
        with ``line<i>.tau = tau`` (all lines alike).
    taus
        Relaxation times [s], > 0.
    parts
        :func:`symmoor.model.build_parts` of the linear analysis (default
        ``build_parts(case, 60.0, window=None)``).
    duration, transient
        Time-domain run length and the start-up excluded from the maxima [s] (default
        transient: the case's ``run.transient`` when shorter than ``duration``, else
        ``duration / 3``).
    seed
        Realisation seed of the runs.
    wiechert, wiechert_arms
        Add a row for the ``wiechert`` model with the case's arms, or with ``wiechert_arms``
        ``[(r_k, tau_k)]`` (relative weights, rescaled to ``sum r_k = r0 - 1`` as the case does).
    time_domain
        Run IDAS (``False``: linear columns only, time-domain columns NaN).
    storm
        A built :class:`symmoor.storm.StormModel` of the same case and duration (else built).
    rtol, atol, jit
        IDAS tolerances and JIT compilation of the runs (:class:`symmoor.storm.StormSettings`).
    progress
        Called with one line of text per finished row.
    creep
        Also a row per tau for the ``creep`` rope model (docs/creep.md), its polyester's
        relaxation time set to tau (retardation time ``line<i>.tau_c = tau E0A / AE_inf``).

    Returns
    -------
    TauSweep
        Rows with the keys :data:`COLUMNS` (SI).
    """

    taus = _positive_taus(taus)
    if wiechert_arms is not None:
        arms = tuple((float(r), float(t)) for r, t in wiechert_arms)
        if not arms or any(not (r > 0 and t > 0) for r, t in arms):
            raise CaseError(f"wiechert_arms must be (r_k > 0, tau_k > 0) pairs, got {wiechert_arms!r}")
        case = replace(case, wiechert=arms)
    if transient is None:
        tr = float(case.run.transient)
        transient = tr if tr < duration else duration / 3.0
    if not 0 <= transient < duration:
        raise CaseError(f"transient must lie in [0, duration) = [0, {duration:g}) s, got {transient}")
    parts = parts or build_parts(case, 60.0, window=None)
    n = parts.n_lines
    if time_domain and storm is None:
        storm = StormModel.build(case, StormSettings(models=("sls", "creep") if creep else ("sls",),
                                                     seeds=(seed,), duration=duration,
                                                     transient=transient, rtol=rtol, atol=atol,
                                                     jit=jit))
    jobs = [("sls", tau) for tau in taus] + ([("wiechert", math.nan)] if wiechert else [])
    jobs += [("creep", tau) for tau in taus] if creep else []
    r0s = [ln.r0 for ln in case.mooring.lines]
    rows = []
    daes: dict = {}
    for model, tau in jobs:
        dae = daes.get(model) or daes.setdefault(model, spar_model(case, model, parts=parts))
        p = {f"line{i + 1}.tau": tau for i in range(n)} if model == "sls" else \
            {f"line{i + 1}.tau_c": tau * r0s[i] for i in range(n)} if model == "creep" else None
        md = spar_modes(case, model, parts, dae=dae, p=p)
        surge = md.mode("surge")
        fr = frequency_response(case, model, parts, dae=dae, p=p)
        row = {"label": f"{model} {tau:g}" if model in ("sls", "creep") else "wiechert",
               "rope_model": model,
               "tau_s": tau, "natural_period_s": surge["natural_period_s"],
               "damped_period_s": surge["damped_period_s"], "damping_ratio": surge["damping_ratio"],
               "eq14_period_s": md.surge_period_from_stiffness,
               "fd_std_surge_m": fr.std["hull.surge"]["total"],
               "fd_std_tension1_N": fr.std["line1.tension"]["total"]}
        row.update(dict.fromkeys(COLUMNS[9:], math.nan))
        if time_domain:
            ov = _tau_overrides(storm, tau) if model == "sls" else p if model == "creep" else None
            run = storm.run(model, seed, overrides=ov)
            keep = run.t >= transient
            t1, x = run.series["tension_1"][keep], run.series["surge"][keep]
            row.update({"td_max_tension1_N": float(t1.max()),
                        "td_max_abs_surge_m": float(np.abs(x).max()),
                        "td_std_surge_m": float(x.std()), "td_std_tension1_N": float(t1.std()),
                        "td_wall_s": run.wall_s})
        rows.append(row)
        if progress is not None:
            progress(f"{row['label']}: T_n {row['natural_period_s']:.1f} s, zeta "
                     f"{100 * row['damping_ratio']:.1f} %, max T1 {row['td_max_tension1_N'] / 1e3:.0f} kN")
    settings = {"rtol": rtol, "atol": atol, "jit": jit, "time_domain": time_domain,
                "wiechert_arms": list(case.wiechert)}
    return TauSweep(tuple(rows), float(duration), float(transient), int(seed), settings)


def max_tension_sensitivity(case=None, tau: float | None = None, *, storm=None, duration: float = 300.0,
                            transient: float = 100.0, seed: int = 1, line: int = 1,
                            h: float | None = 1.0, rtol: float = 1e-8, atol: float = 1e-8) -> dict:
    """``d max T_line / d tau`` of an SLS storm run from IDAS forward sensitivities, and a
    central finite difference of two runs at ``tau +- h``.

    The direction is ``line<i>.tau[0]`` of every line jointly (the paper's single tau; the
    first arm of the ``general`` graph is the SLS arm). The maximum is taken over the output
    grid after ``transient`` [s]; its derivative is the tension sensitivity at the argmax
    sample. The finite difference is meaningful while the argmax sample stays the same in the
    perturbed runs (reported as ``argmax_same``).

    Parameters
    ----------
    case
        The case (with ``storm``, may be ``None``).
    tau
        Relaxation time [s] about which to differentiate (default the polyester's of ``line``).
    storm
        A built :class:`symmoor.storm.StormModel` (its settings' duration, transient and
        tolerances are then used); else built from ``duration``, ``transient``, ``rtol``, ``atol``.
    line
        1-based line whose maximum tension is differentiated.
    h
        Finite-difference step [s]; ``None`` skips the finite difference.

    Returns
    -------
    dict
        ``tau`` [s], ``max_tension`` [N], ``t_max`` [s], ``derivative`` [N/s] (IDAS),
        ``fd_derivative`` [N/s], ``h`` [s], ``rel_diff`` [-], ``argmax_same``, ``t_max_plus``,
        ``t_max_minus`` [s], ``max_plus``, ``max_minus`` [N], ``wall_nominal_s``,
        ``wall_sensitivity_s``, ``wall_fd_s``, ``series`` (``t``, ``tension``, ``dtension``).
    """

    if tau is not None:
        tau = _positive_taus([tau])[0]
    if storm is None:
        if case is None:
            raise CaseError("max_tension_sensitivity needs a case or a built StormModel")
        storm = StormModel.build(case, StormSettings(models=("sls",), seeds=(seed,),
                                                     duration=duration, transient=transient,
                                                     rtol=rtol, atol=atol))
    s = storm.settings
    n = storm.parts.n_lines
    if not 1 <= line <= n:
        raise CaseError(f"line must be 1..{n}, got {line}")
    if tau is None:
        tau = _positive_taus([storm.case.mooring.lines[line - 1].tau])[0]
    name = f"line{line}.tension"
    args = storm.simulation_arguments("sls", seed, _tau_overrides(storm, tau))
    direction = {}
    for i in range(n):
        d = np.zeros(np.size(args["p"][f"line{i + 1}.tau"]))
        d[0] = 1.0
        direction[f"line{i + 1}.tau"] = d
    tic = _time.perf_counter()
    sens = simulate_sensitivity(storm.dae, direction=direction, **args)
    wall_nom = sens.result.wall_s
    m = sens.at_max(name, s.transient)
    out = {"tau": tau, "max_tension": m["max"], "t_max": m["t"], "derivative": m["derivative"],
           "wall_nominal_s": wall_nom, "wall_sensitivity_s": sens.wall_s,
           "wall_total_s": _time.perf_counter() - tic,
           "series": {"t": sens.t, "tension": np.asarray(sens.result[name]),
                      "dtension": np.asarray(sens[name])}}
    if h is not None:
        if not 0 < h < tau:
            raise CaseError(f"finite-difference step h must lie in (0, tau), got {h}")
        tic = _time.perf_counter()
        res = {}
        for sign in (+1, -1):
            a = storm.simulation_arguments("sls", seed, _tau_overrides(storm, tau + sign * h))
            r = simulate(storm.dae, **a)
            y = np.asarray(r[name])
            keep = np.flatnonzero(r.t >= s.transient)
            k = int(keep[np.argmax(y[keep])])
            res[sign] = (float(y[k]), float(r.t[k]))
        fd = (res[1][0] - res[-1][0]) / (2 * h)
        out.update({"fd_derivative": fd, "h": float(h),
                    "rel_diff": abs(m["derivative"] - fd) / max(abs(fd), 1e-300),
                    "argmax_same": res[1][1] == m["t"] == res[-1][1],
                    "t_max_plus": res[1][1], "t_max_minus": res[-1][1],
                    "max_plus": res[1][0], "max_minus": res[-1][0],
                    "wall_fd_s": _time.perf_counter() - tic})
    return out

