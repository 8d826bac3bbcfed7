"""The curves of the paper's material figures (OMAE2010-20040 Figs 2-7, 9(a), 9(b), 10).

Every figure uses ``E_inf = E0/2`` and ``tau = 1`` (so times and periods read as ``t/tau`` and
``T/tau``) with ``E0 = 1`` and ``sigma0 = 1`` (so stresses read as ``sigma/sigma0`` and strains
as ``strain/(sigma0/E0)``), as the paper does (theory §§2.1-2.6 and 6). Figures 3-7 are
IDAS runs of the SLS block (:meth:`symmoor.material.Wiechert.strain_history`,
:meth:`~symmoor.material.Wiechert.tension_history`); the others are closed forms.
Axis ranges are the paper's (theory §6). Figure 11 (Table 1 data) lives elsewhere.

:func:`material_figures` computes them, has :mod:`symmoor.plots.material` draw one PNG per
figure and returns, per figure, the plotted arrays (:class:`~symmoor.plots.material.FigureData`),
so that tests can check the plotted values against closed forms computed independently.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .material import SLS
from .plots.material import Curve, FigureData, draw_material_figures

__all__ = ["material_figures", "PULSE_END", "PULSE_RUN"]

PULSE_END = 150.0      # [tau] end of the rectangular stress pulse of Figs 5-7 (theory §2.3, [A])
PULSE_RUN = 300.0      # [tau] length of the stepped-history run (Fig 5 axis)
RTOL, ATOL = 1e-8, 1e-8


def _rope() -> SLS:
    """The figures' rope: E0 = 1, E_inf = E0/2, tau = 1 (theory §2)."""
    return SLS(E0A=1.0, AE_inf=0.5, tau=1.0)


def _step_grid(t_end: float, n: int) -> np.ndarray:
    """Output times on [0, t_end], dense near 0 where the responses change fastest."""
    return np.union1d(np.linspace(0.0, t_end, n), t_end * np.logspace(-4, 0, n // 2))


def _relaxation_run(rope: SLS, n: int):
    """Unit strain step from a relaxed start (Eq 6): strain and stress histories by IDAS."""
    t = _step_grid(10.0 * rope.tau, n)
    return (t, *rope.strain_history(t, 1.0, rtol=RTOL, atol=ATOL))


def _creep_run(rope: SLS, n: int):
    """Unit stress step (Eq 8): stress and strain histories by IDAS (tension-driven DAE)."""
    t = _step_grid(10.0 * rope.tau, n)
    return (t, *rope.tension_history(t, 1.0, rtol=RTOL, atol=ATOL))


def _pulse_run(rope: SLS, n: int):
    """Rectangular stress pulse sigma0 = 1 on [0, PULSE_END tau) (theory §2.3), run to PULSE_RUN.

    Returns times, stress and strain with both one-sided limits at the two jumps (the sample
    before each jump is repeated with the pre-jump values), so the plotted strain-stress path
    shows the instantaneous legs of slope E0.
    """
    t1, t_end = PULSE_END * rope.tau, PULSE_RUN * rope.tau
    on = t1 * np.logspace(-4, 0, n // 2)[:-1]
    off = t1 + (t_end - t1) * np.logspace(-4, 0, n // 2)
    t = np.r_[0.0, on, np.linspace(0.0, t1, n)[1:-1], t1, off, np.linspace(t1, t_end, n)[1:-1]]
    t = np.unique(t)
    stress, strain = rope.tension_history(t, np.where(t < t1, 1.0, 0.0), rtol=RTOL, atol=ATOL)
    i = int(np.searchsorted(t, t1))
    # before t = 0: unloaded (0, 0); at t1 the output is already unloaded (held input 0 from
    # t1 on), the loaded limit from the left has the instantaneous strain E0 more
    tt = np.r_[0.0, t[:i], t1, t[i:]]
    ss = np.r_[0.0, stress[:i], 1.0, stress[i:]]
    ee = np.r_[0.0, strain[:i], strain[i] + 1.0 / rope.E0A, strain[i:]]
    return tt, ss, ee


def material_figures(outdir, *, quick: bool = False, dpi: int = 120) -> dict[str, FigureData]:
    """Write the paper's material figures as PNG files and return what each one plots.

    Parameters
    ----------
    outdir
        Folder for the PNG files (created if missing).
    quick
        Fewer plotted points (for tests); the curves are the same functions.
    dpi
        Resolution of the PNG files [dots per inch].

    Returns
    -------
    dict[str, FigureData]
        Keys ``"fig02"``, ``"fig03"``, ``"fig04"``, ``"fig05"``, ``"fig06"``, ``"fig07"``,
        ``"fig09a"``, ``"fig09b"``, ``"fig10"``; each value holds the file path, labels, axis
        ranges and the plotted arrays. All with E_inf = E0/2, tau = 1, E0 = 1, sigma0 = 1.

    References
    ----------
    OMAE2010-20040, Figs 2-7, 9, 10 and Eqs 2, 6-9, 12, 15 (theory §§2.1-2.6, 6).
    """
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    n = 120 if quick else 600
    rope = _rope()
    figs: list[FigureData] = []

    def add(name, title, xlabel, ylabel, xlim, ylim, *curves):
        figs.append(FigureData(name, out / f"{name}_material.png", title, xlabel, ylabel,
                               xlim, ylim, tuple(curves)))

    t = np.linspace(0.0, 10.0, n)
    add("fig02", "Fig 2: relaxation modulus (Eq 2), E_inf = E0/2", "t/tau", "E/E0",
        (0.0, 10.0), (0.0, 1.5), Curve("E/E0", t, rope.relaxation_modulus(t) / rope.E0A))

    t, strain, stress = _relaxation_run(rope, n)
    add("fig03", "Fig 3: relaxation under a unit strain step (Eqs 6-7, IDAS)", "t/tau",
        "strain/strain0, stress/(E0 strain0)", (0.0, 10.0), (0.0, 1.5),
        Curve("strain", t, strain), Curve("stress", t, stress / rope.E0A))

    t, stress, strain = _creep_run(rope, n)
    add("fig04", "Fig 4: creep under a stress step (Eqs 8-9, IDAS)", "t/tau",
        "strain/(sigma0/E0), stress/sigma0", (0.0, 10.0), (0.0, 2.5),
        Curve("strain", t, strain * rope.E0A), Curve("stress", t, stress))

    t, stress, strain = _pulse_run(rope, n)
    add("fig05", "Fig 5: stepped stress history (rectangular pulse)", "t/tau", "stress/sigma0",
        (0.0, PULSE_RUN), (0.0, 1.2), Curve("stress", t, stress))
    add("fig06", "Fig 6: strain history (IDAS, creep form)", "t/tau", "strain/(sigma0/E0)",
        (0.0, PULSE_RUN), (0.0, 2.5), Curve("strain", t, strain * rope.E0A))
    add("fig07", "Fig 7: strain-stress hysteresis", "stress/sigma0", "strain/(sigma0/E0)",
        (0.0, 1.5), (0.0, 2.5), Curve("loop", stress, strain * rope.E0A))

    x = np.linspace(0.0, 100.0, n)
    add("fig09a", "Fig 9(a): storage stiffness (Eq 12)", "T/tau", "K'/E0", (0.0, 100.0),
        (0.4, 1.0), Curve("K'/E0", x, rope.storage_stiffness(x * rope.tau) / rope.E0A))
    x = np.linspace(0.0, 2.0, n)
    add("fig09b", "Fig 9(b): storage stiffness, short periods (Eq 12)", "T/tau", "K'/E0",
        (0.0, 2.0), (0.95, 1.0),
        Curve("K'/E0", x, rope.storage_stiffness(x * rope.tau) / rope.E0A))
    add("fig10", "Fig 10: damping ratio at the natural period (Eq 15)", "T_N/tau",
        "damping ratio [%]", (0.0, 2.0), (0.0, 10.0),
        Curve("zeta", x, 100.0 * rope.damping_ratio(x * rope.tau)))

    draw_material_figures(figs, dpi)
    return {f.name: f for f in figs}
