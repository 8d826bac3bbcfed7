"""Drawing of Fig 11 of OMAE2010-20040 (SLS stiffness against rope test data) and of its
extension with fits.

The curves come computed (:func:`symmoor.material_curves.fig11_data`,
:func:`~symmoor.material_curves.fig11_extended_data`); each function here draws one PNG and
returns its path.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ..ropedata import RopeTests
from .canvas import subplots

__all__ = ["draw_fig11", "draw_fig11_extended", "data_sets"]

_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")


def data_sets(tests: RopeTests) -> dict[str, dict[str, np.ndarray]]:
    """Set label -> ``{"period", "ea_over_ea0"}`` of the rope tests (the markers drawn)."""
    labels = np.array(tests.set_labels, dtype=object)
    return {s: {"period": np.asarray(tests.period[labels == s]),
                "ea_over_ea0": np.asarray(tests.ea_over_ea0[labels == s])} for s in tests.sets()}


def _axes_data(ax, sets):
    for k, (name, d) in enumerate(sets.items()):
        ax.plot(d["period"], d["ea_over_ea0"], _MARKERS[k % len(_MARKERS)], ls="none",
                mfc="none", mew=1.3, ms=7, label=name)


def _finish(fig, ax, outdir, name: str) -> Path:
    """Grid, legend, write ``outdir/name`` as PNG, close; returns the path."""
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / name
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return path


def draw_fig11(outdir, d: dict, *, E0A: float, AE_inf: float,
               period_range: tuple[float, float]) -> Path:
    """Draw :func:`symmoor.material_curves.fig11_data` ``d`` to
    ``outdir/fig11_stiffness_vs_period.png``."""
    fig, ax = subplots(figsize=(7.0, 4.6))
    for t, y in d["curves"].items():
        ax.plot(d["period"], y, lw=1.8, label=f"SLS, tau = {t:g} s")
    _axes_data(ax, d["data"])
    ax.set(xscale="log", xlim=period_range, ylim=(0.4, 1.1), xlabel="loading period T [s]",
           ylabel="K'/E0A (SLS), EA/EA0 (tests) [-]",
           title=f"OMAE2010-20040 Fig 11: E0A = {E0A:g} MBL, AE_inf = {AE_inf:g} MBL")
    return _finish(fig, ax, outdir, "fig11_stiffness_vs_period.png")


def draw_fig11_extended(outdir, d: dict, fits: Mapping) -> Path:
    """Draw :func:`symmoor.material_curves.fig11_extended_data` ``d`` of ``fits`` (label ->
    :class:`~symmoor.design.FitResult`, whose RMS misfits the legend states) to
    ``outdir/fig11_extended_fits.png``."""
    T, T0 = d["period"], d["T0"]
    fig, ax = subplots(figsize=(7.6, 4.8))
    for k, (label, f) in enumerate(fits.items()):
        line, = ax.plot(T, d["curves"][label], lw=1.6, ls=("-", "--", ":", "-.")[k % 4],
                        label=f"{label} (RMS {f.rms:.4f})")
        x, y = d["predicted"][label]
        ax.plot(x, y, ".", color=line.get_color(), ms=5)
    _axes_data(ax, d["data"])
    ax.set(xscale="log", xlim=(T[0], T[-1]), ylim=(0.4, 1.1), xlabel="loading period T [s]",
           ylabel=f"K'(T)/K'({T0:g} s) (fits), EA/EA0 (tests) [-]",
           title="Least-squares SLS and Wiechert fits to OMAE2010-20040 Table 1")
    return _finish(fig, ax, outdir, "fig11_extended_fits.png")
