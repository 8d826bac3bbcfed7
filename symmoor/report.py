"""``report.md`` of a storm run: the inputs, every line's tensions against its MBL, the hull
motions, the peaks after a line break and, for the paper's case only, the paper's statements.

Only formatting lives here: the numbers come from :mod:`symmoor.linestats` (through
``summary``) and :mod:`symmoor.claims`. Units follow ``--units`` (:mod:`symmoor.display`).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .claims import break_rows, checks, slope, with_scatter  # noqa: F401 (re-export)
from .display import UNIT_SYSTEMS, Units
from .linestats import API_SAFETY_FACTORS
from .motions import motion_lines

__all__ = ["write_report", "checks", "slope", "input_summary"]


def _table(head: list[str], rows: list[list[str]]) -> list[str]:
    return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] + \
        ["| " + " | ".join(r) + " |" for r in rows]


def _n(v: float, digits: int = 4) -> str:
    return f"{v:.{digits}g}"


def input_summary(case, U: Units, pull: float = 0.0) -> list[str]:
    """Markdown lines: hull, lines, environment, rope models and the defaults the case takes
    (``pull``: the mooring's vertical pull at zero offset [N], for a section hull's ballast)."""
    h, env, moor = case.hull, case.environment, case.mooring
    L, F = (lambda v: U.fmt(v, "length")), (lambda v: U.fmt(v, "force"))
    out = ["## Input summary", "",
           f"Case file `{Path(case.path).name}`; degrees of freedom: {', '.join(case.dofs)}.", "",
           "### Hull", ""]
    wind = [["wind area (sum C_s A), centroid", f"{h.wind_area / U.length[1] ** 2:.5g} "
             f"{U.label('length')}², {L(h.wind_centroid)} above MWL"],
            ["wind, current load factors", f"{h.wind_load_factor:g}, {h.current_load_factor:g}"]]
    if h.sections is None:
        out += _table(["quantity", "value"], [
            ["hull type", "equivalent cylinder"],
            ["displacement", F(h.displacement)], ["diameter", L(h.diameter)],
            ["draft (real hull)", L(h.draft)], ["equivalent-cylinder draft", L(h.T)],
            ["KG", L(h.KG)], ["C_a, C_d, C_M", f"{h.added_mass_coefficient:g}, {h.drag_coefficient:g}, "
                                             f"{h.inertia_coefficient:g}"]] + wind)
    else:
        st, hs = h.sections, h.hydrostatics()
        mp = h.mass_properties(pull)
        secs = "; ".join(f"{s.name} ({type(s).__name__.lower()}, {L(s.length)})" for s in st.sections)
        out += _table(["quantity", "value"], [
            ["hull type", f"section stack, keel up: {secs}"],
            ["displacement (computed)", F(h.displacement)], ["waterline diameter", L(h.diameter)],
            ["draft, hull length", f"{L(h.draft)}, {L(h.hull_length)}"],
            ["KB, KG (with the mooring's pull), GM",
             f"{L(h.draft + hs.z_B)}, {L(h.draft + mp.z_G)}, "
             f"{L(h.metacentric_height(pull))}"],
            ["heave added mass", f"{h.heave_added_mass_total() / 1e3:.4g} t"]] + wind)
    out += ["", "### Lines", "",
            f"{len(moor.lines)} lines in {L(moor.water_depth)} of water; seabed friction "
            f"{moor.cb:g}. Segments listed from the anchor to the fairlead.", ""]
    rows = []
    for i, ln in enumerate(moor.lines, start=1):
        segs = " + ".join(f"{s.material} {U.fmt(s.diameter, 'diameter', 3)} x {L(s.length)}"
                          for s in ln.segments)
        ra = math.hypot(ln.anchor[0], ln.anchor[1])
        rows.append([str(i), ln.name, f"{math.degrees(ln.azimuth):g}", segs, F(ln.MBL),
                     F(ln.pretension), f"{100 * ln.pretension / ln.MBL:.1f}", L(ra)])
    out += _table(["#", "name", "azimuth [deg]", "segments", "MBL", "pretension",
                   "pretension [% MBL]", "anchor radius"], rows)
    w, c = env.waves, env.current
    out += ["", "### Environment", ""]
    out += _table(["quantity", "value"], [
        ["waves", f"JONSWAP Hs {L(w.Hs)}, Tp {w.Tp:g} s, gamma {w.gamma:g}, "
                  f"{w.n_components} components, heading {math.degrees(w.heading):g} deg"],
        ["wind", f"NPD, 1-h mean at 10 m {U.fmt(env.wind.U0, 'speed')}, heading "
                 f"{math.degrees(env.wind.heading):g} deg"],
        ["current", f"{U.fmt(c.speed[0], 'speed')} at the surface"
                    + (f" to {U.fmt(c.speed[-1], 'speed')} at {L(c.depth[-1])}" if len(c.speed) > 1 else "")
                    + f", heading {math.degrees(c.heading):g} deg"],
        ["mean wave drift", env.drift.model], ["seed of the case", str(env.seed)]])
    out += ["", "### Rope models", ""]
    rows = []
    for i, ln in enumerate(moor.lines, start=1):
        if ln.tau is not None:
            arms = (", ".join(f"({r:.3g}, {t:g} s)" for r, t in case.wiechert_arms(ln)) if case.wiechert
                    else "none (the case gives no [rope] wiechert_tau_s)")
            rows.append([str(i), f"{ln.r0:.4g}", f"{ln.tau:g} s", arms])
    if rows:
        out += ["Static tables use the static stiffness AE∞; storm stiffness E0A = r0 AE∞; "
                "SLS relaxation time tau; Wiechert arms (r_k, tau_k).", ""]
        out += _table(["line", "r0 = E0A/AE∞", "tau (SLS)", "Wiechert arms"], rows)
    else:
        out += ["No viscoelastic segment: every rope model is the static one."]
    out += ["", "### Defaults taken", "",
            ("Keys the case file leaves out, so that their documented default (or computed "
             "value) applies (`docs/case-file.md`): " + ", ".join(f"`{k}`" for k in case.defaults) + ".")
            if case.defaults else "The case file gives every key."]
    return out


def _line_section(summary: dict, U: Units) -> list[str]:
    s = summary["settings"]
    n_seeds = len(s["seeds"])
    out = ["## Line tensions", "",
           f"Fairlead tensions after the first {s['transient']:g} s, "
           + (f"pooled over seeds {', '.join(map(str, s['seeds']))}" if n_seeds > 1
              else f"seed {s['seeds'][0]}")
           + ". Safety factor SF = MBL / max. API RP 2SK minimum SF for a dynamic analysis: "
           f"intact {API_SAFETY_FACTORS['intact']}, one line broken "
           f"{API_SAFETY_FACTORS['damaged']}, transient after a break "
           f"{API_SAFETY_FACTORS['transient']}. The governing line (largest max/MBL) is in bold.", ""]
    rows = []
    limit = API_SAFETY_FACTORS["damaged" if s["breaks"] else "intact"]
    for m, g in summary["governing"].items():
        ok = g["safety_factor"] >= limit
        rows.append([m, f"{g['line']} ({g['name']})", U.fmt(g["max"], "force"),
                     f"{100 * g['max_over_MBL']:.1f}", f"{g['safety_factor']:.2f}",
                     f"{limit} ({'met' if ok else 'NOT met'})"])
    out += _table(["model", "governing line", "max", "max [% MBL]", "SF", "API minimum SF"], rows)
    for m, lines in summary["lines"].items():
        gov = summary["governing"][m]["line"]
        out += ["", f"### {m}", ""]
        rows = []
        for r in lines:
            cells = [str(r["line"]), U.fmt(r["mean"], "force"), U.fmt(r["std"], "force", 3),
                     U.fmt(r["max"], "force"), f"{100 * r['max_over_MBL']:.1f}",
                     f"{r['safety_factor']:.2f}",
                     f"broken at {r['broken_at']:g} s" if r["broken_at"] is not None else ""]
            if n_seeds > 1:
                cells.insert(4, U.fmt(float(np.std(r["max_over_seeds"], ddof=1)), "force", 3))
            if r["line"] == gov:
                cells = [f"**{c}**" if c else c for c in cells]
            rows.append(cells)
        head = ["line", "mean", "std", "max", "max [% MBL]", "SF", "note"]
        if n_seeds > 1:
            head.insert(4, "seed-to-seed std of max")
        out += _table(head, rows)
    return out


def _motion_section(summary: dict, U: Units) -> list[str]:
    out = ["## Hull motions", "",
           "After the transient; translations of the reference point at the still-water line, "
           "rotations in degrees; offset = horizontal distance from the zero-offset position.", ""]
    rows = []
    for m, mo in summary["motions"].items():
        def lin(k, mo=mo):
            return " / ".join(f"{U(mo[k][q], 'length'):.2f}" for q in ("mean", "std", "min", "max"))

        def ang(k, mo=mo):
            return f"{math.degrees(mo[k]['min']):.2f} / {math.degrees(mo[k]['max']):.2f}"
        rows.append([m, lin("surge"), lin("sway"), lin("heave"), ang("roll"), ang("pitch"),
                     ang("yaw"), f"{U.fmt(mo['offset']['max'], 'length')} "
                                 f"({100 * mo['offset']['max_over_depth']:.2f} % of depth)"])
    lu = U.label("length")
    out += _table(["model", f"surge mean/std/min/max [{lu}]", f"sway [{lu}]", f"heave [{lu}]",
                   "roll min/max [deg]", "pitch min/max [deg]", "yaw min/max [deg]", "max offset"], rows)
    return out


def _break_section(summary: dict, U: Units) -> list[str]:
    b = summary.get("after_break")
    if not b:
        return []
    out = ["## After the break", "",
           f"Every line's largest tension after the break at {b['time']:g} s (line "
           f"{b['line']}), broken run against the same seed(s) intact. API RP 2SK minimum SF: "
           f"transient {API_SAFETY_FACTORS['transient']}, damaged "
           f"{API_SAFETY_FACTORS['damaged']}. The most loaded line is in bold.", ""]
    for m, rows in b["models"].items():
        top = max((r for r in rows if r["line"] != b["line"]), key=lambda r: r["broken_max"])
        out += [f"### {m}", ""]
        tab = []
        for r in rows:
            cells = [str(r["line"]), U.fmt(r["intact_max"], "force"), U.fmt(r["broken_max"], "force"),
                     f"{100 * r['change']:+.1f}" if r["line"] != b["line"] else "broken",
                     f"{100 * r['broken_max_over_MBL']:.1f}", f"{r['safety_factor']:.2f}",
                     f"{r['time_of_max']:.1f}"]
            if r is top:
                cells = [f"**{c}**" for c in cells]
            tab.append(cells)
        out += _table(["line", "intact max", "broken max", "change [%]", "broken max [% MBL]",
                       "SF", "time of max [s]"], tab) + [""]
    return out


def _fmt_scatter(r: dict, U: Units) -> str:
    if "scatter" not in r:
        return "one seed: scatter not known"
    q, sd = r["quantity"], r["scatter"]
    txt = (f"{100 * sd:.2g} %" if q == "fraction" else U.fmt(sd, "length", 3) if q == "length"
           else f"{sd:.3g} s" if q == "time" else f"{sd:.3g}")
    return (f"holds in {r['seeds_holding']} seeds; seed-to-seed std {txt}; "
            + ("verdict stands out of the scatter" if r["resolved"] else
               "within 2 std of the tolerance bound: not resolved by these seeds"))


def write_report(path: Path, summary: dict, sm, runs, extra_rows=(), *, units: Units | None = None,
                 paper_rows: list[dict] | None = None) -> None:
    """Write the markdown report of a storm run.

    ``summary``: :func:`symmoor.storm.summarise` (with ``lines``, ``governing``, ``motions``
    and, after a break, ``after_break``); ``units``: of every number shown (default
    imperial); ``paper_rows``: the paper's checklist rows (:mod:`symmoor.claims`), shown only
    when given (the paper's case, or asked for); ``extra_rows``: more rows for it.
    """
    U = units or UNIT_SYSTEMS["imperial"]
    s = sm.settings
    lines = [f"# symmoor storm run — {summary['case']['title']}", ""]
    if summary.get("failed"):
        lines += ["**Incomplete result**: " + "; ".join(
            f"{f['model']} seed {f['seed']} failed"
            + (f" at t = {f['t_reached']:g} s" if f.get("t_reached") is not None else "")
            for f in summary["failed"]) + ". Everything below covers the finished runs only; "
            "`summary.json` lists the failures with their messages.", ""]
    if summary["case"]["source"]:
        lines += [f"Source of the case's numbers: {summary['case']['source']}.", ""]
    lines += [f"Models {', '.join(s.models)}; seeds {', '.join(map(str, s.seeds))}; duration "
              f"{s.duration:g} s; output every {s.dt_out:g} s; statistics after the first "
              f"{s.transient:g} s; IDAS rtol {s.rtol:g}"
              + (f"; line breaks {', '.join(b.label() for b in s.breaks)}" if s.breaks else "")
              + f". Units: {U.name} ({', '.join(U.label(q) for q in ('length', 'force', 'speed'))}).", ""]
    lines += input_summary(sm.case, U, sm.parts.vertical_pretension()) + [""]
    lines += _line_section(summary, U) + [""]
    lines += _motion_section(summary, U) + motion_lines(summary) + [""]
    lines += _break_section(summary, U)
    rows = list(paper_rows or []) + list(extra_rows)
    if rows:
        lines += ["## The paper's statements checked", "",
                  "OMAE2010-20040's statements about its spar, with our numbers, the tolerance "
                  "within which a statement counts as holding, and the verdict"
                  + ("; with several seeds, how the verdict compares with the seed-to-seed scatter."
                     if len(s.seeds) > 1 else "; one seed, so the seed-to-seed scatter is not known "
                     "(run `--seed 1-8` to compare)."), ""]
        lines += _table(["statement", "paper", "ours", "tolerance", "verdict", "over seeds"],
                        [[r["claim"], r["paper"], r["ours"], r.get("tolerance", ""), r["verdict"],
                          _fmt_scatter(r, U)] for r in rows])
        lines += [""]
    figs = summary.get("figures", [])
    if figs:
        caps = summary.get("figure_captions", {})
        lines += ["## Figures", ""]
        for f in figs:
            lines += [f"![{f}]({f})", ""] + ([f"*{caps[f]}*", ""] if f in caps else [])
    lines += ["Solver: " + "; ".join(f"{r['model']} seed {r['seed']}: {r['wall_s']:.1f} s, "
                                     f"{r['steps']} steps" for r in summary["runs"]) + ".", ""]
    Path(path).write_text("\n".join(lines))
