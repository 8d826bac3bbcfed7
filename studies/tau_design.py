"""Choosing tau for OMAE2010-20040 (section 3, Table 1, Fig 11) by optimisation, and fits.

Prints tau* and the feasible interval for the paper's case (Table 1, E0A = 30 MBL,
AE_inf = 13 MBL, T_N = 120 s) with criterion 1 up to T_N and up to 200 s, the table of
least-squares fit residuals (SLS and Wiechert 2-4 arms), and writes Fig 11 and the extended
Fig 11 as PNGs to ``studies/out/tau_design`` (or ``outdir``). Public API only.

Run: ``PYTHONPATH=. python studies/tau_design.py``
"""

from __future__ import annotations

from pathlib import Path

from symmoor.design import fit_all, select_tau
from symmoor.material_curves import fig11, fig11_extended
from symmoor.ropedata import load_rope_tests


def main(quick: bool = False, outdir: str | Path | None = None) -> dict:
    """Run the study; ``quick`` fits Wiechert with 2 arms only. Returns the results."""
    out = Path(outdir) if outdir is not None else Path(__file__).parent / "out" / "tau_design"
    data = load_rope_tests()
    print("OMAE2010-20040 Table 1, E0A = 30 MBL, AE_inf = 13 MBL, T_N = 120 s "
          "(criterion 2 from 10 T_N = 1200 s)")
    selections = {}
    for label, band1 in (("criterion 1 up to T_N = 120 s", None),
                         ("criterion 1 up to 200 s", 200.0)):
        sel = select_tau(data, 30.0, 13.0, 120.0, band1=band1)
        selections[label] = sel
        print(f"\n[{label}]")
        print(sel.summary())
    print("\nThe paper chose tau = 120 s by judgement (docs/theory.md §3).")

    fits = fit_all(data, arms=(2,) if quick else (2, 3, 4))
    print("\nLeast-squares fits of K'(T)/K'(T_ref) to EA/EA0 (13 informative points, "
          "3 s .. 77,400 s):")
    print(f"{'model':<24}{'params':>7}{'RMS':>10}{'max |res|':>11}  parameters")
    for label, f in fits.items():
        m = f.model
        arms = ", ".join(f"({e:.3g} MBL, {t:.4g} s)" for e, t in m.arms)
        print(f"{label:<24}{f.n_params:>7}{f.rms:>10.5f}{f.max_abs:>11.5f}  "
              f"AE_inf = {m.AE_inf:.4g} MBL, arms {arms}")
    paths = [fig11(out, data=data)["path"], fig11_extended(out, fits, data=data)["path"]]
    for p in paths:
        print(f"wrote {p}")
    return {"selections": selections, "fits": fits, "paths": paths}


if __name__ == "__main__":
    main()
