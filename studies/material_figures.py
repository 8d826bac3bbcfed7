"""OMAE2010-20040 Figs 2-7, 9(a), 9(b) and 10: the SLS rope's characteristic figures.

Writes PNG files (E_inf = E0/2, as in the paper) through the public API and returns the
plotted data. Run: ``python studies/material_figures.py [outdir]``.
"""

import sys
from pathlib import Path

from symmoor.material_curves import material_figures


def main(quick: bool = False, outdir=None):
    """Write the figures to ``outdir`` (default ``studies/out/material``); return their data."""
    outdir = Path(outdir) if outdir is not None else Path(__file__).parent / "out" / "material"
    figs = material_figures(outdir, quick=quick)
    for f in figs.values():
        print(f"{f.name}: {f.path}")
    return figs


if __name__ == "__main__":
    main(outdir=sys.argv[1] if len(sys.argv) > 1 else None)
