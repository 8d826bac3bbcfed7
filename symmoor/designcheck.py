"""Design checks of a sweep: most probable maximum tension per line and design-load-case
group (Gumbel fit of the seeds' maxima), safety factors against a standard, offsets.

Standards (data; a sweep file's ``[design]`` table chooses and overrides them):

``API RP 2SK`` (3rd ed., 2005, Table 2, dynamic analysis)
    Safety factor ``SF = MBL / T_max`` of each line at least 1.67 intact, 1.25 with one
    line damaged (broken from the start), 1.05 in the transient after a line breaks. The
    design tension ``T_max`` is the most probable maximum (MPM) of the storm.
``DNV-OS-E301`` (position mooring, Ch.2 Sec.2)
    Partial factors on the mean and dynamic tension: ``u = (g_mean T_mean + g_dyn (T_MPM -
    T_mean)) / (0.95 MBL) <= 1``; ULS (intact) ``g_mean, g_dyn = 1.10, 1.50`` for
    consequence class 1 and ``1.40, 2.10`` for class 2; ALS (one line failed, damaged or
    transient) ``1.00, 1.10`` (class 1) and ``1.00, 1.25`` (class 2).

Extreme values: each seed of a group gives the maximum of one storm of the run's duration;
a Gumbel distribution (``scipy.stats.gumbel_r``, maximum likelihood) fitted to these maxima
has its mode, the most probable maximum of one storm, at the location parameter.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from scipy import stats

from .errors import CaseError
from .plots.sweep import sweep_figures
from .results import write_json
from .settings import parse_break

__all__ = ["STANDARDS", "CONDITIONS", "standard_factors", "gumbel_mpm", "line_check", "allowable_mpm",
           "design_checks", "write_design", "report_markdown"]

#: built-in standards: API RP 2SK safety factors; DNV-OS-E301 partial factors per
#: consequence class (``"DNV-OS-E301"`` is class 1 unless ``consequence_class = 2``)
STANDARDS: dict[str, dict] = {
    "API RP 2SK": {"method": "safety_factor",
                   "intact": 1.67, "damaged": 1.25, "transient": 1.05,
                   "source": "API RP 2SK 3rd ed. (2005), Table 2: dynamic analysis"},
    "DNV-OS-E301 CC1": {"method": "partial_factors", "capacity_factor": 0.95,
                        "intact": {"mean": 1.10, "dynamic": 1.50},
                        "damaged": {"mean": 1.00, "dynamic": 1.10},
                        "transient": {"mean": 1.00, "dynamic": 1.10},
                        "source": "DNV-OS-E301 Ch.2 Sec.2: ULS/ALS partial factors, "
                                  "consequence class 1; S_C = 0.95 MBS"},
    "DNV-OS-E301 CC2": {"method": "partial_factors", "capacity_factor": 0.95,
                        "intact": {"mean": 1.40, "dynamic": 2.10},
                        "damaged": {"mean": 1.00, "dynamic": 1.25},
                        "transient": {"mean": 1.00, "dynamic": 1.25},
                        "source": "DNV-OS-E301 Ch.2 Sec.2: ULS/ALS partial factors, "
                                  "consequence class 2; S_C = 0.95 MBS"},
}
CONDITIONS = ("intact", "damaged", "transient")


def standard_factors(standard: str = "API RP 2SK", overrides: Mapping | None = None,
                     consequence_class: int = 1) -> dict:
    """The factors of ``standard`` with ``overrides`` (``{condition: factor}`` for API,
    ``{condition: {"mean": .., "dynamic": ..}}`` for DNV, ``capacity_factor``) applied."""
    key = standard
    if standard == "DNV-OS-E301":
        if consequence_class not in (1, 2):
            raise CaseError(f"design.consequence_class must be 1 or 2, got {consequence_class!r}")
        key = f"DNV-OS-E301 CC{consequence_class}"
    if key not in STANDARDS:
        raise CaseError(f"design.standard = {standard!r} is not one of "
                        f"'API RP 2SK', 'DNV-OS-E301'")
    f = {k: (dict(v) if isinstance(v, dict) else v) for k, v in STANDARDS[key].items()}
    f["standard"] = key
    for k, v in (overrides or {}).items():
        if k == "capacity_factor" and f["method"] == "partial_factors":
            f[k] = _positive(v, "design.factors.capacity_factor")
        elif k not in CONDITIONS:
            raise CaseError(f"design.factors.{k}: unknown; give {', '.join(CONDITIONS)}"
                            + (" or capacity_factor" if f["method"] == "partial_factors" else ""))
        elif f["method"] == "safety_factor":
            f[k] = _positive(v, f"design.factors.{k}")
        else:
            if not isinstance(v, Mapping) or set(v) - {"mean", "dynamic"}:
                raise CaseError(f"design.factors.{k} must be {{mean = .., dynamic = ..}}, got {v!r}")
            f[k] = {**f[k], **{q: _positive(x, f"design.factors.{k}.{q}") for q, x in v.items()}}
        f["source"] = f"{f['source']} (factors overridden in the sweep file)"
    return f


def _positive(v, name: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0 or not math.isfinite(v):
        raise CaseError(f"{name} must be a positive number, got {v!r}")
    return float(v)


def gumbel_mpm(maxima: Sequence[float]) -> dict:
    """Most probable maximum from storm maxima: Gumbel fit (``scipy.stats.gumbel_r.fit``,
    maximum likelihood) with its mode ``loc``, the scale and the fit's quality (Kolmogorov-
    Smirnov statistic and p-value against the fitted law; correlation of the Gumbel
    probability plot with plotting positions ``i/(n+1)``).

    With fewer than 3 maxima no distribution is fitted: ``mpm`` is then the largest sample
    (``method = "largest sample"``).
    """

    x = np.sort(np.asarray(maxima, float))
    if x.size == 0:
        raise ValueError("no maxima")
    out = {"n": int(x.size), "sample_maxima": [float(v) for v in x]}
    if x.size < 3 or np.ptp(x) <= 1e-12 * max(1.0, abs(x).max()):
        out.update(method="largest sample", mpm=float(x.max()), loc=None, scale=None,
                   ks_statistic=None, ks_pvalue=None, ppcc=None)
        return out
    loc, scale = stats.gumbel_r.fit(x)
    ks = stats.kstest(x, "gumbel_r", args=(loc, scale))
    pp = np.arange(1, x.size + 1) / (x.size + 1.0)
    y = -np.log(-np.log(pp))
    out.update(method="gumbel", mpm=float(loc), loc=float(loc), scale=float(scale),
               ks_statistic=float(ks.statistic), ks_pvalue=float(ks.pvalue),
               ppcc=float(np.corrcoef(y, x)[0, 1]))
    return out


def line_check(mpm: float, mean: float, MBL: float, condition: str, factors: Mapping) -> dict:
    """Safety factor, utilisation and pass/fail of one line under ``factors``
    (:func:`standard_factors`). Utilisation ``<= 1`` passes.

    API: ``SF = MBL / MPM``, ``utilisation = required / SF``. DNV: ``utilisation = (g_mean
    T_mean + g_dyn (MPM - T_mean)) / (capacity_factor MBL)``, ``SF = MBL / MPM`` informative.
    """
    if condition not in CONDITIONS:
        raise ValueError(f"condition must be one of {CONDITIONS}, got {condition!r}")
    sf = MBL / mpm if mpm > 0 else math.inf
    if factors["method"] == "safety_factor":
        req = float(factors[condition])
        util = req / sf
        out = {"safety_factor": sf, "required_safety_factor": req}
    else:
        g = factors[condition]
        design = g["mean"] * mean + g["dynamic"] * (mpm - mean)
        util = design / (factors["capacity_factor"] * MBL)
        out = {"safety_factor": sf, "design_tension_N": design, "gamma_mean": g["mean"],
               "gamma_dynamic": g["dynamic"]}
    out.update(utilisation=util, passed=bool(util <= 1.0),
               allowable_mpm_N=allowable_mpm(mean, MBL, condition, factors))
    return out


def allowable_mpm(mean: float, MBL: float, condition: str, factors: Mapping) -> float:
    """The MPM tension [N] at which the criterion is just met (utilisation 1): ``MBL / SF_req``
    (API) or ``T_mean + (capacity MBL - g_mean T_mean) / g_dyn`` (DNV)."""
    if factors["method"] == "safety_factor":
        return MBL / float(factors[condition])
    g = factors[condition]
    return mean + (factors["capacity_factor"] * MBL - g["mean"] * mean) / g["dynamic"]


def _f(v) -> float | None:
    try:
        x = float(v)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def design_checks(rows: Sequence[Mapping], MBL: Sequence[float], water_depth: float,
                  factors: Mapping, offset_limit_percent: float | None = None) -> dict:
    """Design checks from ``runs.csv`` rows (:func:`symmoor.sweep.read_runs`): per group of
    runs that differ only in the seed, per line the Gumbel MPM, safety factor and criterion;
    the group's max offset as % of the water depth; the governing line and group.

    Broken lines (those of the group's ``breaks``) are not checked.
    """

    n = len(MBL)
    groups: dict[tuple, list] = {}
    for r in rows:
        key = (r["sea_state"], r["heading_deg"], r["model"], r["breaks"])
        groups.setdefault(key, []).append(r)
    out_groups = []
    governing = None
    for key, rs in groups.items():
        ok = [r for r in rs if r["status"] == "ok"]
        sea, heading, model, brk = key
        cond = rs[0]["condition"]
        broken = set() if brk == "none" else {parse_break(b).line for b in brk.split("+")}
        h = _f(heading)
        label = "|".join([sea, "case" if h is None else f"{h:g}", model, brk])
        g = {"group": label, "sea_state": sea,
             "heading_deg": h, "model": model, "breaks": brk, "condition": cond,
             "seeds": sorted(int(r["seed"]) for r in ok),
             "failed_seeds": sorted(int(r["seed"]) for r in rs if r["status"] != "ok"),
             "lines": []}
        if not ok:
            g["note"] = "no successful run"
            out_groups.append(g)
            continue
        for i in range(1, n + 1):
            if i in broken:
                g["lines"].append({"line": i, "broken": True})
                continue
            fit = gumbel_mpm([float(r[f"max_tension_{i}_N"]) for r in ok])
            mean = float(np.mean([float(r[f"mean_tension_{i}_N"]) for r in ok]))
            chk = line_check(fit["mpm"], mean, MBL[i - 1], cond, factors)
            ln = {"line": i, "MBL_N": MBL[i - 1], "mean_tension_N": mean, "mpm_N": fit["mpm"],
                  "fit": fit, **chk}
            g["lines"].append(ln)
            if governing is None or chk["utilisation"] > governing["utilisation"]:
                governing = {"group": g["group"], "line": i, "condition": cond,
                             "mpm_N": fit["mpm"], **chk}
        offs = [float(r["max_offset_m"]) for r in ok]
        ofit = gumbel_mpm(offs)
        pct = 100.0 * max(offs) / water_depth
        g["offset"] = {"max_m": max(offs), "mpm_m": ofit["mpm"], "max_percent_of_depth": pct,
                       "mpm_percent_of_depth": 100.0 * ofit["mpm"] / water_depth,
                       "limit_percent": offset_limit_percent,
                       "passed": None if offset_limit_percent is None else bool(pct <= offset_limit_percent),
                       "max_pitch_deg": max(float(r["max_pitch_deg"]) for r in ok)}
        out_groups.append(g)
    checked = [ln for g in out_groups for ln in g["lines"] if "passed" in ln]
    offs = [g["offset"]["passed"] for g in out_groups if "offset" in g and g["offset"]["passed"] is not None]
    worst_off = max((g for g in out_groups if "offset" in g), key=lambda g: g["offset"]["max_m"], default=None)
    return {
        "standard": factors.get("standard"), "factors": dict(factors),
        "water_depth_m": water_depth,
        "groups": out_groups,
        "governing": governing,
        "governing_offset": None if worst_off is None else
        {"group": worst_off["group"], **worst_off["offset"]},
        "passed": bool(checked) and all(ln["passed"] for ln in checked) and all(offs),
        "failed_runs": sum(len(g["failed_seeds"]) for g in out_groups),
        "method": "MPM = mode of a Gumbel law fitted (maximum likelihood, scipy.stats.gumbel_r) "
                  "to the seeds' storm maxima; fewer than 3 seeds: the largest sample",
    }


def write_design(out, rows: Sequence[Mapping], case, design: Mapping, *, figures: bool = True) -> dict:
    """Write ``design.json``, ``report.md`` and the figures into the sweep folder ``out``."""


    out = Path(out)
    MBL = [ln.MBL for ln in case.mooring.lines]
    res = design_checks(rows, MBL, case.mooring.water_depth, design["factors"],
                        design.get("offset_limit_percent"))
    res["case"] = {"title": case.title, "path": case.path}
    if figures:

        res["figures"] = [p.name for p in sweep_figures(out, res, rows)]
    tmp = out / ".design.json.tmp"
    write_json(tmp, res)
    tmp.replace(out / "design.json")
    tmp = out / ".report.md.tmp"
    tmp.write_text(report_markdown(res))
    tmp.replace(out / "report.md")
    return res


def report_markdown(res: Mapping) -> str:
    """The sweep's ``report.md``: criterion, governing line and case, a table per group."""
    f = res["factors"]
    L = [f"# Design check: {res['case']['title']}", "",
         f"Standard: **{res['standard']}** ({f['source']}).", ""]
    if f["method"] == "safety_factor":
        L.append("Required safety factor MBL/MPM: " + ", ".join(f"{c} {f[c]:g}" for c in CONDITIONS) + ".")
    else:
        L.append(f"Partial factors (mean, dynamic) on the tension, capacity {f['capacity_factor']:g} MBL: "
                 + ", ".join(f"{c} {f[c]['mean']:g}/{f[c]['dynamic']:g}" for c in CONDITIONS) + ".")
    L += ["", f"Most probable maximum: {res['method']}.", ""]
    gv = res["governing"]
    if gv:
        L += [f"**Overall: {'PASS' if res['passed'] else 'FAIL'}.** Governing: line {gv['line']} in "
              f"`{gv['group']}` ({gv['condition']}), MPM {gv['mpm_N'] / 1e3:,.0f} kN, safety factor "
              f"{gv['safety_factor']:.3f}, utilisation {gv['utilisation']:.3f}.", ""]
    go = res.get("governing_offset")
    if go:
        L += [f"Largest offset: {go['max_m']:.1f} m = {go['max_percent_of_depth']:.2f} % of the "
              f"water depth ({res['water_depth_m']:.0f} m) in `{go['group']}`"
              + (f" (limit {go['limit_percent']:g} %)" if go["limit_percent"] is not None else "")
              + ".", ""]
    if res["failed_runs"]:
        L += [f"{res['failed_runs']} run(s) failed; see runs.csv (status, error).", ""]
    for g in res["groups"]:
        L += [f"## `{g['group']}` ({g['condition']})", "",
              f"Seeds {', '.join(map(str, g['seeds'])) or '-'}"
              + (f"; failed seeds {', '.join(map(str, g['failed_seeds']))}" if g["failed_seeds"] else "")
              + ".", ""]
        if not g["lines"] or "note" in g:
            L += [g.get("note", ""), ""]
            continue
        L += ["| line | MBL [kN] | mean [kN] | MPM [kN] | fit | KS p | SF | utilisation | result |",
              "|---:|---:|---:|---:|---|---:|---:|---:|---|"]
        for ln in g["lines"]:
            if ln.get("broken"):
                L.append(f"| {ln['line']} | | | | broken | | | | |")
                continue
            fit = ln["fit"]
            p = "" if fit["ks_pvalue"] is None else f"{fit['ks_pvalue']:.2f}"
            L.append(f"| {ln['line']} | {ln['MBL_N'] / 1e3:,.0f} | {ln['mean_tension_N'] / 1e3:,.0f} | "
                     f"{ln['mpm_N'] / 1e3:,.0f} | {fit['method']} (n={fit['n']}) | {p} | "
                     f"{ln['safety_factor']:.3f} | {ln['utilisation']:.3f} | "
                     f"{'pass' if ln['passed'] else 'FAIL'} |")
        o = g["offset"]
        L += ["", f"Offset: max {o['max_m']:.1f} m ({o['max_percent_of_depth']:.2f} % of depth), "
              f"MPM {o['mpm_m']:.1f} m; max pitch {o['max_pitch_deg']:.2f} deg.", ""]
    if res.get("figures"):
        L += ["## Figures", ""] + [f"![{p}]({p})" for p in res["figures"]] + [""]
    return "\n".join(L)
