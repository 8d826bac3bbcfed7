"""Drawing of paper Figs 9 and 10 from the full moored system beside the closed forms, and of
response spectra.

The curves come computed: :func:`symmoor.spar_linear.fig09_data` and
:func:`~symmoor.spar_linear.fig10_data` (the surge entry ``K_11(T)`` of the linearised mooring
model and the closed forms of Eqs 12, 15), :meth:`symmoor.spectral.SpectralResponse.component_spectra`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .canvas import subplots

__all__ = ["plot_stiffness_vs_period", "plot_damping_ratio", "plot_response_spectra"]


def plot_stiffness_vs_period(panels, rope_model: str, r0: float, path: str | Path) -> Path:
    """Fig 9 (a) ``T/tau`` 0-100 and (b) 0-2: normalised surge storage stiffness; ``panels``:
    the two :func:`symmoor.spar_linear.fig09_data` of the rope model ``rope_model``."""
    fig, axes = subplots(1, 2, figsize=(10, 4))
    for ax, d in zip(axes, panels):
        top = float(d["T_over_tau"][-1])
        ax.plot(d["T_over_tau"], d["system"], label="moored system, surge K'(T)/K'(0)")
        ax.plot(d["T_over_tau"], d["closed_form"], "--", label="SLS closed form K'(T)/E0A (Eq 12)")
        ax.set(xlabel="T / tau", ylabel="normalised stiffness [-]", xlim=(0, top))
        ax.grid(alpha=0.3)
    axes[0].set_title(f"(a) {rope_model}, r0 = {r0:.3f}")
    axes[1].set_title("(b) short periods")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return Path(path)


def plot_damping_ratio(d, rope_model: str, path: str | Path) -> Path:
    """Fig 10: damping ratio ``K''/(2K')`` [%] against ``T_N/tau`` in 0-2; ``d``:
    :func:`symmoor.spar_linear.fig10_data` of the rope model ``rope_model``."""
    fig, ax = subplots(figsize=(6, 4))
    ax.plot(d["T_over_tau"], 100 * d["system"], label="moored system, surge")
    ax.plot(d["T_over_tau"], 100 * d["closed_form"], "--", label="SLS closed form (Eq 15)")
    ax.set(xlabel="T_N / tau", ylabel="damping ratio [%]", xlim=(0, 2), ylim=(0, None),
           title=f"Fig 10 from the full system ({rope_model})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return Path(path)


def _si_unit(output: str) -> str:
    """SI unit of a spar model output by its name (``hull.surge`` m, ``hull.pitch`` rad,
    ``line1.tension`` N)."""
    name = output.rsplit(".", 1)[-1]
    if name in ("surge", "sway", "heave"):
        return "m"
    if name in ("roll", "pitch", "yaw"):
        return "rad"
    if "tension" in name or "force" in name:
        return "N"
    return "SI unit"


def plot_response_spectra(sr, path: str | Path) -> Path:
    """Response spectra per output of a :class:`symmoor.spar_linear.SpectralResponse` (log axes)."""
    fig, axes = subplots(1, len(sr.outputs), figsize=(5 * len(sr.outputs), 4), squeeze=False)
    for ax, o in zip(axes[0], sr.outputs):
        for s, S in sr.component_spectra(o).items():
            ax.loglog(sr.omega, S + 1e-300, lw=1, label=s)
        ax.loglog(sr.omega, sr.spectra[o] + 1e-300, "k", lw=1.5, label="total")
        top = float(np.max(sr.spectra[o]))
        unit = _si_unit(o)
        ax.set(xlabel="omega [rad/s]", ylabel=f"S [{unit}^2 s/rad]", ylim=(top * 1e-6, top * 3),
               title=f"{o}: std {sr.std[o]['total']:.4g}")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return Path(path)
