"""OMAE2010-20040 application study: Figs 13-21 and the docs/theory.md §6 checklist.

One seed, identical across rope models, 3 hours: the paper's four rope models plus the
Wiechert model and the consistent ``creep`` line (docs/creep.md) intact (Figs 13-19), and
the SLS model with line 9 removed at t = 0, 2350,
2400 and 2450 s (Figs 20-21). Writes PNGs, summary.json and report.md to ``outdir``.

Run: ``python studies/storm_application.py [OUTDIR [CASE]]`` (about 5 minutes on 2 cores);
CASE defaults to the embedded truss spar (``kim2010_spar.toml``); ``kim2010_cylinder.toml``
(an embedded name or a path) runs the same study on the equivalent-cylinder hull, for the
comparison in docs/storm.md. ``main(quick=True)`` runs 600 s with breaks at 0 and 300 s, for
the test suite.
"""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path


from symmoor.case import embedded_case_path, load_case
from symmoor.spar_linear import storm_periods
from symmoor.linestats import force_surge
from symmoor.plots.storm import storm_figures, time_history
from symmoor.claims import break_rows, checks
from symmoor.report import write_report
from symmoor.results import atomic_folder, write_json
from symmoor.storm import Break, run_storm, summarise
from symmoor.units import FT, LBF


def main(quick: bool = False, outdir: str | Path | None = None, case: str | Path | None = None) -> dict:
    if case is not None and not Path(case).is_file():
        case = embedded_case_path(str(case))
    case = load_case(case)
    duration = 600.0 if quick else 10800.0
    transient = 200.0 if quick else 1200.0
    t_breaks = (0.0, 300.0) if quick else (0.0, 2350.0, 2400.0, 2450.0)
    outdir = Path(outdir or Path(__file__).parent / "out" / "storm_application")
    s = replace(case.run, models=("static", "storm", "dual", "sls", "wiechert", "creep"), seeds=(1,),
                duration=duration, transient=transient, breaks=())
    log = lambda m: print(m, file=sys.stderr, flush=True)  # noqa: E731
    sm, runs = run_storm(case, s, progress=log)
    intact = {r.model: r for r in runs}
    broken = {}
    for tb in t_breaks:
        sb = replace(s, models=("sls",), breaks=(Break(9, tb),))
        smb = replace(sm, settings=sb)
        broken[tb] = smb.run("sls", 1, log)
    summary = summarise(sm, runs)
    summary["natural_periods"] = storm_periods(sm)
    window = (200.0, duration) if quick else (2000.0, 2800.0)
    rows = checks(summary, runs, transient, sm.parts.tables) + break_rows(intact["sls"], broken,
                                                                          t_breaks[1], window)
    summary["broken_line9_sls"] = {f"{tb:g}": {"tension_1_max": float(r.series["tension_1"].max()),
                                             "surge_min": float(r.series["surge"].min()),
                                             "tension_1_max_in_window": float(
                                                 r.series["tension_1"][(r.t >= window[0]) & (r.t <= window[1])].max()),
                                             "window_s": list(window)}
                                  for tb, r in broken.items()}
    summary["checklist"] = rows
    with atomic_folder(outdir) as tmp:
        first = [r for r in runs if r.seed == sm.settings.seeds[0]]
        figs = storm_figures(tmp, sm, runs, summary,
                             force_surge=force_surge(first, sm.parts.tables, sm.settings.transient))
        order = [intact["sls"], *broken.values()]
        labels = ["intact"] + [f"line 9 broken at {tb:g} s" for tb in broken]
        figs.append(time_history(tmp, order, "tension_1", scale=LBF, ylabel="line 1 tension [lb]",
                                 name="fig20a_broken_tension1.png", labels=labels,
                                 title="Fig 20(a): line #1 tension, line #9 broken (SLS)"))
        if not quick:
            figs.append(time_history(tmp, order, "tension_1", scale=LBF, ylabel="line 1 tension [lb]",
                                     name="fig20b_broken_tension1_zoom.png", labels=labels,
                                     window=(2000, 2800), title="Fig 20(b): zoom 2000-2800 s"))
        sel = [0, 1, 2] if len(order) > 2 else [0, 1]
        figs.append(time_history(tmp, [order[i] for i in sel], "surge", scale=FT, ylabel="surge [ft]",
                                 name="fig21_broken_surge.png", labels=[labels[i] for i in sel],
                                 title="Fig 21: surge, line #9 broken (SLS)"))
        summary["figures"] = [p.name for p in figs]
        write_json(tmp / "summary.json", summary)
        write_report(tmp / "report.md", summary, sm, runs, paper_rows=rows)
    print(f"study written to {outdir}")
    for r in rows:
        print(f"- {r['claim']}: {r['ours']} -> {r['verdict']}")
    return summary


if __name__ == "__main__":
    main(outdir=sys.argv[1] if len(sys.argv) > 1 else None,
         case=sys.argv[2] if len(sys.argv) > 2 else None)
