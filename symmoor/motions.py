"""Hull natural periods and motions: the rows of ``modes.csv`` and the report's motion tables.

* :func:`mode_rows`: the oscillatory modes of a :class:`~symmoor.spar_linear.SparModes` as rows
  ``model, mode, dof, natural_period_s, damped_period_s, damping_ratio`` (``mode`` numbers the
  oscillatory modes from the longest period, ``dof`` is the DOF with the largest
  kinetic-energy share);
* :func:`write_modes_csv`: ``modes.csv`` of ``symmoor linearize --out DIR``;
* :func:`symmoor.spar_linear.storm_periods` gives the same rows for every rope model of a
  storm run;
* :func:`motion_lines`: the markdown of the report's "Hull natural periods and motions".
"""

from __future__ import annotations

import csv
from pathlib import Path

from .kinematics import DOFS
from .units import DEG, FT

__all__ = ["MODE_COLUMNS", "mode_rows", "motion_lines", "write_modes_csv"]

#: columns of ``modes.csv``
MODE_COLUMNS = ("model", "mode", "dof", "natural_period_s", "damped_period_s", "damping_ratio")


def mode_rows(md) -> list[dict]:
    """The oscillatory modes of ``md`` (a :class:`~symmoor.spar_linear.SparModes`) as rows."""
    osc = [r for r in md.rows if r["kind"] == "oscillatory"]
    osc.sort(key=lambda r: -r["natural_period_s"])
    return [{"model": md.rope_model, "mode": k + 1, "dof": r["dof"],
             "natural_period_s": float(r["natural_period_s"]),
             "damped_period_s": float(r["damped_period_s"]),
             "damping_ratio": float(r["damping_ratio"])} for k, r in enumerate(osc)]


def write_modes_csv(path, rows) -> Path:
    """Write ``rows`` (:func:`mode_rows` of one or more models) to ``path`` with
    :data:`MODE_COLUMNS`; periods in s, damping ratio as a fraction of critical."""
    path = Path(path)
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=MODE_COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.6g}" if isinstance(r[k], float) else r[k]) for k in MODE_COLUMNS})
    return path


def _stat(st: dict, scale: float, fmt: str = ".2f") -> str:
    return " / ".join(format(st[k] * scale, fmt) for k in ("mean", "std", "min", "max"))


def motion_lines(summary: dict) -> list[str]:
    """Markdown: natural periods per rope model and heave, roll and pitch statistics."""
    lines = [""]
    periods = summary.get("natural_periods")
    if periods:
        lines += ["### Natural periods", ""]
        dofs = DOFS
        lines += [("Natural periods [s] (damping, % of critical) of the moored spar linearised at "
                  "its mean-load equilibrium, lines intact; one column per dominant DOF "
                  "(longest-period mode of that DOF)."), "",
                  "| model | " + " | ".join(dofs) + " |", "|---|" + "---|" * len(dofs)]
        for m, rows in periods.items():
            if isinstance(rows, dict):
                lines.append(f"| {m} | not computed: {rows['error']} |")
                continue
            cell: dict[str, str] = {}
            for r in rows:
                cell.setdefault(r["dof"], f"{r['natural_period_s']:.1f} "
                                           f"({100 * r['damping_ratio']:.1f})")
            lines.append(f"| {m} | " + " | ".join(cell.get(d, "-") for d in dofs) + " |")
        lines.append("")
    lines += ["### Heave, roll and pitch", "",
              "After the transient, mean / std / min / max (pooled over seeds):",
              "", "| model | heave [ft] | heave [m] | roll [deg] | pitch [deg] |",
              "|---|---|---|---|---|"]
    for m, st in summary["models"].items():
        if not all(k in st for k in ("heave", "roll", "pitch")):
            continue
        lines.append(f"| {m} | {_stat(st['heave'], 1 / FT)} | {_stat(st['heave'], 1.0)} | "
                     f"{_stat(st['roll'], 1 / DEG)} | {_stat(st['pitch'], 1 / DEG)} |")
    ext = [max(abs(st["pitch"]["min"]), abs(st["pitch"]["max"])) for st in summary["models"].values()
           if "pitch" in st]
    if ext:
        lines += ["", (f"Largest pitch over the rope models: {max(ext) / DEG:.2f} deg "
                      f"({'below' if max(ext) < 10 * DEG else 'not below'} 10 deg, a usual limit "
                      f"for dry-tree spars; docs/hull.md).")]
    return lines
