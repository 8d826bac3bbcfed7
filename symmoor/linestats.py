"""Per-line and hull-motion statistics of storm runs, the peaks after a line break and the
mooring force against surge (Fig 17's data) (SI).

Plain post-processing of :class:`symmoor.storm.Run` series; the report, the console and
``summary.json`` show these numbers (``docs/cli.md`` lists the keys).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .caseio import embedded_case_path
from .kinematics import DOFS
from .mooring import restoring_curve
from .tables import LineTables

__all__ = ["line_statistics", "governing_line", "motion_statistics", "peaks_after_break",
           "is_paper_case", "API_SAFETY_FACTORS", "ForceSurge", "force_surge"]

#: API RP 2SK (3rd ed., 2005) minimum line safety factors MBL / max tension for a dynamic
#: analysis: intact system 1.67, damaged (one line broken) 1.25, transient after a break 1.05
API_SAFETY_FACTORS = {"intact": 1.67, "damaged": 1.25, "transient": 1.05}

_MOTIONS = DOFS


def _after(r, transient: float, key: str) -> np.ndarray:
    return np.asarray(r.series[key])[r.t >= transient]


def line_statistics(case, runs: Sequence, transient: float, breaks=()) -> list[dict]:
    """Every line's fairlead tension over ``t >= transient`` [s], pooled over the runs (seeds)
    of one rope model.

    Returns one dict per line: ``line`` (1-based), ``name``, ``MBL`` [N], ``pretension`` [N],
    ``mean``, ``std``, ``min``, ``max`` [N], ``max_over_MBL`` [-], ``safety_factor`` (MBL / max)
    [-], ``broken_at`` [s] or ``None``, and with several runs ``max_over_seeds``: each run's
    maximum [N] (their scatter is the seed-to-seed scatter of the extreme).
    """
    broken = {b.line: b.time for b in breaks}
    out = []
    for i, ln in enumerate(case.mooring.lines, start=1):
        vals = np.concatenate([_after(r, transient, f"tension_{i}") for r in runs])
        mx = float(vals.max())
        row = {"line": i, "name": ln.name, "MBL": ln.MBL, "pretension": ln.pretension,
               "mean": float(vals.mean()), "std": float(vals.std()), "min": float(vals.min()),
               "max": mx, "max_over_MBL": mx / ln.MBL,
               "safety_factor": ln.MBL / mx if mx > 0 else float("inf"),
               "broken_at": broken.get(i)}
        if len(runs) > 1:
            row["max_over_seeds"] = [float(_after(r, transient, f"tension_{i}").max()) for r in runs]
        out.append(row)
    return out


def governing_line(rows: Sequence[dict]) -> dict:
    """The row of :func:`line_statistics` with the largest ``max_over_MBL`` (lowest safety factor)."""
    top = max(r["max_over_MBL"] for r in rows)
    # symmetric lines tie to round-off: the lowest-numbered of them governs
    return next(r for r in rows if r["max_over_MBL"] >= top * (1 - 1e-9))


def motion_statistics(case, runs: Sequence, transient: float) -> dict:
    """Hull motions over ``t >= transient`` pooled over runs: ``surge`` ... ``yaw`` -> ``mean``,
    ``std``, ``min``, ``max`` [m, rad], and ``offset`` (horizontal, ``hypot(surge, sway)``) ->
    ``max`` [m], ``max_over_depth`` [-]."""
    out = {}
    for k in _MOTIONS:
        v = np.concatenate([_after(r, transient, k) for r in runs])
        out[k] = {"mean": float(v.mean()), "std": float(v.std()), "min": float(v.min()),
                  "max": float(v.max())}
    off = np.concatenate([np.hypot(_after(r, transient, "surge"), _after(r, transient, "sway"))
                          for r in runs])
    out["offset"] = {"max": float(off.max()),
                     "max_over_depth": float(off.max()) / case.mooring.water_depth}
    return out


def peaks_after_break(case, broken: Sequence, intact: Sequence, t_break: float,
                      window: float | None = None) -> list[dict]:
    """Every line's largest tension after ``t_break`` [s] (up to ``t_break + window`` when given)
    with the line broken and intact, pooled over the runs (seeds) of one rope model.

    Returns one dict per line: ``line``, ``name``, ``MBL``, ``intact_max``, ``broken_max`` [N],
    ``change`` (broken / intact - 1) [-], ``broken_max_over_MBL``, ``safety_factor`` [-] and
    ``time_of_max`` [s] (in the first broken run).
    """
    t1 = np.inf if window is None else t_break + window

    def peak(rs, i):
        return max(float(np.asarray(r.series[f"tension_{i}"])[(r.t >= t_break) & (r.t <= t1)].max())
                   for r in rs)

    rows = []
    for i, ln in enumerate(case.mooring.lines, start=1):
        b, a = peak(broken, i), peak(intact, i)
        r0 = broken[0]
        sel = (r0.t >= t_break) & (r0.t <= t1)
        rows.append({"line": i, "name": ln.name, "MBL": ln.MBL, "intact_max": a, "broken_max": b,
                     "change": b / a - 1.0 if a > 0 else float("nan"),
                     "broken_max_over_MBL": b / ln.MBL,
                     "safety_factor": ln.MBL / b if b > 0 else float("inf"),
                     "time_of_max": float(r0.t[sel][np.argmax(np.asarray(r0.series[f"tension_{i}"])[sel])])})
    return rows


def is_paper_case(case) -> bool:
    """True when ``case`` was read from the embedded OMAE2010-20040 case file (or a byte-for-byte
    copy of it): the paper's checklist applies to it and to no other case."""
    try:
        return Path(case.path).read_bytes() == embedded_case_path().read_bytes()
    except OSError:
        return False


@dataclass(frozen=True)
class ForceSurge:
    """The mooring force ``Fx`` against surge of storm runs (the paper's Fig 17), SI.

    Attributes
    ----------
    surge
        Surge grid [m] spanning the runs' surge after the transient (15 % margin, not past 0
        when the runs stay at negative surge).
    curves
        ``{"static", "storm"}``: the quasi-static mooring force ``Fx`` on the grid [N]
        (:func:`symmoor.mooring.restoring_curve`).
    fits
        Per run's rope model: the least-squares line ``Fx = k surge + b`` of the run's samples
        after the transient, ``(k [N/m], b [N])``.
    local
        Per run's rope model: each curve's slope [N/m] at the run's mean surge (central
        difference over +-0.5 m of the grid's linear interpolant).
    """

    surge: np.ndarray
    curves: dict[str, np.ndarray]
    fits: dict[str, tuple[float, float]]
    local: dict[str, dict[str, float]]


def force_surge(runs: Sequence, tables: LineTables, transient: float, n: int = 81) -> ForceSurge:
    """:class:`ForceSurge` of ``runs`` (one per rope model, series ``surge`` and ``mooring_fx``)
    on the static ``tables``, from ``t >= transient`` [s]."""
    lo = min(float(np.min(_after(r, transient, "surge"))) for r in runs)
    hi = max(float(np.max(_after(r, transient, "surge"))) for r in runs)
    pad = 0.15 * (hi - lo)
    x = np.linspace(lo - pad, min(hi + pad, 0.0 if hi <= 0 else hi + pad), n)
    curves = {m: restoring_curve(x, m, tables) for m in ("static", "storm")}
    fits, local = {}, {}
    for r in runs:
        xs, fs = _after(r, transient, "surge"), _after(r, transient, "mooring_fx")
        k, b = np.polyfit(xs, fs, 1)
        fits[r.model] = (float(k), float(b))
        x0 = float(xs.mean())
        local[r.model] = {m: float(np.interp(x0 + 0.5, x, c) - np.interp(x0 - 0.5, x, c))
                          for m, c in curves.items()}
    return ForceSurge(x, curves, fits, local)
