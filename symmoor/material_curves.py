"""The curves of the paper's material figures (OMAE2010-20040 Figs 2-7, 9(a), 9(b), 10, 11).

Every figure uses ``E_inf = E0/2`` and ``tau = 1`` (so times and periods read as ``t/tau`` and
``T/tau``) with ``E0 = 1`` and ``sigma0 = 1`` (so stresses read as ``sigma/sigma0`` and strains
as ``strain/(sigma0/E0)``), as the paper does (theory §§2.1-2.6 and 6). Figures 3-7 are
IDAS runs of the SLS block (:meth:`symmoor.material.Wiechert.strain_history`,
:meth:`~symmoor.material.Wiechert.tension_history`); the others are closed forms.
Axis ranges are the paper's (theory §6). :func:`fig11` and :func:`fig11_extended`: the SLS
storage stiffness (Eq 12) against the rope test data of Table 1, and fitted models.

:func:`material_figures` computes them, has :mod:`symmoor.plots.material` draw one PNG per
figure and returns, per figure, the plotted arrays (:class:`~symmoor.plots.material.FigureData`),
so that tests can check the plotted values against closed forms computed independently.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from .material import SLS
from .plots.design import data_sets, draw_fig11, draw_fig11_extended
from .plots.material import Curve, FigureData, draw_material_figures
from .ropedata import RopeTests, load_rope_tests

__all__ = ["material_figures", "PULSE_END", "PULSE_RUN", "fig11", "fig11_data", "fig11_extended",
           "fig11_extended_data"]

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


def fig11(outdir, taus: Sequence[float] = (60.0, 120.0, 240.0), *, E0A: float = 30.0,
          AE_inf: float = 13.0, data: RopeTests | str | Path | None = None,
          period_range: tuple[float, float] = (1.0, 1e4), n: int = 400) -> dict:
    """The paper's Fig 11: SLS ``K'(T)/E0A`` for several tau with the rope test data.

    Parameters
    ----------
    outdir
        Folder for ``fig11_stiffness_vs_period.png`` (created if missing).
    taus
        Relaxation times of the curves [s] (paper: 60, 120, 240).
    E0A, AE_inf
        Storm and static stiffness [MBL] (paper: 30 and 13).
    data
        Rope tests (default: Table 1, all rows including the normalising points).
    period_range
        Abscissa limits [s] (paper: 1 to 10,000, log scale); ordinate 0.4 to 1.1.
    n
        Number of log-spaced curve points.

    Returns
    -------
    dict
        ``path``; ``period`` [s]; ``curves``: tau -> ``K'/E0A`` [-]; ``data``: set label ->
        ``{"period", "ea_over_ea0"}``.
    """
    d = fig11_data(taus, E0A=E0A, AE_inf=AE_inf, data=data, period_range=period_range, n=n)
    path = draw_fig11(outdir, d, E0A=E0A, AE_inf=AE_inf, period_range=period_range)
    return {"path": path, **d}


def fig11_data(taus: Sequence[float] = (60.0, 120.0, 240.0), *, E0A: float = 30.0,
               AE_inf: float = 13.0, data: RopeTests | str | Path | None = None,
               period_range: tuple[float, float] = (1.0, 1e4), n: int = 400) -> dict:
    """The curves of :func:`fig11` (same arguments, no file): ``period``, ``curves``, ``data``."""
    tests = data if isinstance(data, RopeTests) else load_rope_tests(data)
    T = np.geomspace(*period_range, n)
    curves = {float(t): np.asarray(SLS(E0A, AE_inf, t).storage_stiffness(T)) / E0A for t in taus}
    return {"period": T, "curves": curves, "data": data_sets(tests)}


def fig11_extended(outdir, fits: Mapping, *, data: RopeTests | str | Path | None = None,
                   n: int = 400) -> dict:
    """Extended Fig 11: least-squares SLS/Wiechert fits over the data's whole period range.

    Each fitted model is drawn as ``K'(T)/K'(T0)`` with ``T0`` the shortest normalising
    period of the data (3 s for Table 1), and its set-normalised predictions
    ``K'(T)/K'(T_ref)`` at the test points (the quantity fitted) as small filled markers.

    Parameters
    ----------
    outdir
        Folder for ``fig11_extended_fits.png``.
    fits
        Label -> :class:`~symmoor.design.FitResult` (e.g. from :func:`symmoor.design.fit_all`).
    data
        Rope tests the fits used (default: Table 1).
    n
        Number of log-spaced curve points.

    Returns
    -------
    dict
        ``path``; ``period`` [s]; ``T0`` [s]; ``curves``: label -> ``K'(T)/K'(T0)`` [-];
        ``predicted``: label -> (test periods [s], ``K'(T)/K'(T_ref)`` [-]); ``data``.
    """
    d = fig11_extended_data(fits, data=data, n=n)
    path = draw_fig11_extended(outdir, d, fits)
    return {"path": path, **d}


def fig11_extended_data(fits: Mapping, *, data: RopeTests | str | Path | None = None,
                        n: int = 400) -> dict:
    """The curves of :func:`fig11_extended` (same arguments, no file): ``period``, ``T0``,
    ``curves``, ``predicted``, ``data``."""
    tests = data if isinstance(data, RopeTests) else load_rope_tests(data)
    lo = float(min(tests.period.min(), tests.reference_period.min()))
    hi = float(tests.period.max())
    T = np.geomspace(lo / 3.0, hi * 3.0, n)
    T0 = float(tests.reference_period.min())
    curves, predicted = {}, {}
    for label, f in fits.items():
        curves[label] = np.asarray(f.model.storage_stiffness(T)) / float(f.model.storage_stiffness(T0))
        predicted[label] = (np.asarray(f.period), np.asarray(f.predicted))
    return {"period": T, "T0": T0, "curves": curves, "predicted": predicted, "data": data_sets(tests)}
