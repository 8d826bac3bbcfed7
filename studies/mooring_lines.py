"""OMAE2010-20040 mooring: line profiles, pretension table and the static/storm restoring
curves Fx(surge) (the "static" and "storm" lines of the paper's Fig 17).

Run from the repository root: PYTHONPATH=. python studies/mooring_lines.py
"""

from pathlib import Path

import numpy as np

from symmoor.mooring import line_profiles, paper_mooring, paper_tables, pretensions, restoring_curve
from symmoor.plots.mooring import plot_line_profiles, plot_pretensions, plot_restoring_curves
from symmoor.units import FT, KIP, LBF

OUT = Path(__file__).parent / "out"


def main(quick: bool = False) -> dict:
    """Write the three figures to ``studies/out``; return the numbers they show (SI)."""
    OUT.mkdir(parents=True, exist_ok=True)
    mooring = paper_mooring()
    tables = paper_tables(mooring)
    rows = pretensions(mooring)
    surge = np.linspace(-250.0, 0.0, 11 if quick else 51) * FT
    curves = {m: restoring_curve(surge, m, tables) for m in ("static", "storm")}
    files = [plot_line_profiles(line_profiles(mooring, n_points=40 if quick else 150), OUT / "mooring_profiles.png"),
             plot_pretensions(rows, OUT / "mooring_pretensions.png"),
             plot_restoring_curves(surge, curves, OUT / "mooring_restoring.png")]
    for r in rows:
        print(f"{r['line']}: pretension {r['tension'] / KIP:7.1f} kips ({r['fraction_MBL']:.1%} MBL), "
              f"anchor radius {r['anchor_radius'] / FT:7.1f} ft")
    print(f"Fx(-200 ft): static {np.interp(-200 * FT, surge, curves['static']) / LBF:.4g} lb, "
          f"storm {np.interp(-200 * FT, surge, curves['storm']) / LBF:.4g} lb")
    return {"pretensions": rows, "surge": surge, "curves": curves, "files": files}


if __name__ == "__main__":
    main()
