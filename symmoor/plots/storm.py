"""Figures of storm runs (the paper's Figs 13-21 and per-line tension bars), in the report's
units (:mod:`symmoor.display`; the conversion happens here, at the output edge).

Time histories show one seed (their titles say which); statistics bars pool every seed (their
titles say so; with several seeds the error bars are the seed-to-seed scatter).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from ..display import UNIT_SYSTEMS, Units
from ..linestats import API_SAFETY_FACTORS, ForceSurge
from .canvas import subplots

_COLOURS = {"static": "tab:blue", "storm": "tab:red", "dual": "tab:green", "sls": "k",
            "wiechert": "tab:purple", "creep": "tab:orange"}


@dataclass(frozen=True)
class Figure:
    """A written figure and its caption (what it shows, which seeds)."""

    path: Path
    caption: str

    @property
    def name(self) -> str:
        return self.path.name


def _save(fig, path: Path) -> Path:
    fig.savefig(path, dpi=110, bbox_inches="tight")
    return path


def _legend_outside(ax, **kw):
    """Legend to the right of the axes, never over the data."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize=8,
              frameon=False, **kw)


def _mark_breaks(ax, breaks, window=None):
    for b in breaks:
        if window is None or window[0] <= b.time <= window[1]:
            ax.axvline(b.time, color="0.4", ls="--", lw=0.9, label=f"line {b.line} breaks ({b.time:g} s)")


def time_history(outdir, runs, key: str, *, scale: float, ylabel: str, name: str, title: str,
                 window=None, ylim=None, labels=None, breaks=()) -> Path:
    """One quantity of several runs against time, written to ``outdir/name``; ``window`` =
    (t0, t1) [s]; ``breaks``: line breaks to mark."""
    fig, ax = subplots(figsize=(9, 3.6))
    _draw_history(ax, runs, key, scale=scale, ylabel=ylabel, title=title, window=window,
                  ylim=ylim, labels=labels, breaks=breaks)
    return _save(fig, Path(outdir) / name)


def _draw_history(ax, runs, key: str, *, scale: float, ylabel: str, title: str, window=None,
                  ylim=None, labels=None, breaks=()) -> None:
    """Draw :func:`time_history` into the axes ``ax``."""
    for i, r in enumerate(runs):
        sel = slice(None) if window is None else (r.t >= window[0]) & (r.t <= window[1])
        lab = labels[i] if labels else r.model
        ax.plot(r.t[sel], np.asarray(r.series[key])[sel] / scale, lw=0.8, label=lab,
                color=_COLOURS.get(r.model) if not labels else None)
    _mark_breaks(ax, breaks, window)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    if ylim:
        ax.set_ylim(*ylim)
    if window is not None:
        ax.set_xlim(*window)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    _legend_outside(ax)


def _window_text(w) -> str:
    t0, t1 = w
    return f"first {t1 / 60:g} min" if t0 == 0 else f"{t0:g}-{t1:g} s"


def _zoom_window(sm, rs, key, paper: bool) -> tuple[float, float]:
    s = sm.settings
    if paper and s.duration >= 2800:
        return (2300.0, 2800.0)                    # the paper's Figs 15-16
    r = next((r for r in rs if r.model == "sls"), rs[-1])
    keep = r.t >= s.transient
    tpk = float(r.t[keep][np.argmax(np.asarray(r.series[key])[keep])])
    half = min(250.0, 0.5 * (s.duration - s.transient))
    t0 = min(max(s.transient, tpk - half), s.duration - 2 * half)
    return (t0, t0 + 2 * half)


def _fig17(outdir, sm, rs, fsd: ForceSurge, U: Units, seed, prefix) -> Figure:
    """Mooring Fx against surge, one panel per rope model: the quasi-static static and storm
    curves, the run's points (every k-th sample after the transient) and their fitted slope
    (``fsd``: :func:`symmoor.linestats.force_surge` of ``rs``)."""
    s = sm.settings
    n = len(rs)
    cols = min(n, 2)
    rows_ = int(np.ceil(n / cols))
    fig, axes = subplots(rows_, cols, figsize=(5.2 * cols, 3.6 * rows_), squeeze=False,
                         sharex=True, sharey=True)
    x = fsd.surge
    lu, fu = U.length, U.force
    for ax, r in zip(axes.flat, rs):
        keep = r.t >= s.transient
        xs, fs = r.series["surge"][keep], r.series["mooring_fx"][keep]
        step = max(1, len(xs) // 2500)
        ax.plot(xs[::step] / lu[1], fs[::step] / fu[1], ".", ms=1.2, alpha=0.35,
                color=_COLOURS.get(r.model, "0.3"), label=f"{r.model} run (every {step * s.dt_out:g} s)")
        for m, c in fsd.curves.items():
            ax.plot(x / lu[1], c / fu[1], color=_COLOURS[m], lw=1.8, ls="-" if m == "static" else "--",
                    label=f"{m} quasi-static curve")
        k, b = fsd.fits[r.model]
        xx = np.array([xs.min(), xs.max()])
        ax.plot(xx / lu[1], (k * xx + b) / fu[1], color="orange", lw=2,
                label=f"fitted slope {U.fmt(-k, 'stiffness', 3)}")
        ks = fsd.local[r.model]
        ax.set_title(f"{r.model}: slope {k / ks['storm']:.2f} x storm, {k / ks['static']:.2f} x static",
                     fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5, loc="upper right", markerscale=6, framealpha=0.9)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(f"surge [{lu[0]}]")
    for ax in axes[:, 0]:
        ax.set_ylabel(f"mooring force Fx [{fu[0]}]")
    fig.suptitle(f"{prefix}mooring force on the hull vs surge, after {s.transient:g} s, seed {seed}",
                 fontsize=10)
    fig.tight_layout()
    path = _save(fig, Path(outdir) / "fig17_force_vs_surge.png")
    return Figure(path, f"Mooring force Fx against surge, seed {seed}, one panel per rope model: the "
                        "run's points (subsampled), the static and storm quasi-static curves and the "
                        "least-squares slope of the points; titles compare it with the curves' local "
                        "slopes at the mean offset.")


def _stats_bars(outdir, sm, summary, key, U: Units, quantity, name, title) -> Figure:
    """Signed max/min/mean and std of ``key`` per model, pooled over seeds; error bars: the
    seed-to-seed std of each seed's statistic (several seeds)."""
    s = sm.settings
    models = list(s.models)
    fig, ax = subplots(figsize=(8, 3.8))
    labels = ["max", "min", "mean", "std"]
    w = 0.8 / max(len(models), 1)
    for i, m in enumerate(models):
        st = summary["models"][m][key]
        vals = np.array([st["max"], st["min"], st["mean"], st["std"]])
        err = None
        if len(s.seeds) > 1:
            per = [summary["seeds"][m][str(sd)][key] for sd in s.seeds]
            err = np.array([np.std([p[q] for p in per], ddof=1) for q in ("max", "min", "mean", "std")])
            err = U(err, quantity)
        ax.bar(np.arange(4) + i * w, U(vals, quantity), w, yerr=err, capsize=2, label=m,
               color=_COLOURS.get(m))
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xticks(np.arange(4) + 0.4 - w / 2, labels)
    ax.set_ylabel(f"{key.replace('_', ' ')} [{U.label(quantity)}]")
    pooled = (f"pooled over seeds {s.seeds[0]}-{s.seeds[-1]}" if len(s.seeds) > 1
              else f"seed {s.seeds[0]}")
    ax.set_title(f"{title} statistics after {s.transient:g} s, {pooled}", fontsize=10)
    _legend_outside(ax)
    ax.grid(alpha=0.3, axis="y")
    path = _save(fig, Path(outdir) / name)
    cap = (f"Signed statistics of {key.replace('_', ' ')} after the transient, {pooled}"
           + ("; error bars: seed-to-seed std of each seed's statistic." if len(s.seeds) > 1 else "."))
    return Figure(path, cap)


def _line_bars(outdir, sm, summary, name="fig_line_tensions.png") -> Figure:
    """Every line's max (bar) and mean (marker) tension in % of its MBL, per model, against the
    API RP 2SK limits 1/SF."""
    s = sm.settings
    models = list(s.models)
    n = sm.parts.n_lines
    fig, ax = subplots(figsize=(max(7, 0.9 * n + 3), 3.8))
    w = 0.8 / max(len(models), 1)
    for i, m in enumerate(models):
        rows = summary["lines"][m]
        xs = np.arange(1, n + 1) - 0.4 + (i + 0.5) * w
        ax.bar(xs, [100 * r["max_over_MBL"] for r in rows], w, color=_COLOURS.get(m), label=f"{m} max")
        ax.plot(xs, [100 * r["mean"] / r["MBL"] for r in rows], "_", color="w", ms=7, mew=2)
    for kind, ls in (("intact", "-"), ("damaged", "--")):
        sf = API_SAFETY_FACTORS[kind]
        ax.axhline(100 / sf, color="tab:orange", ls=ls, lw=1.2,
                   label=f"API RP 2SK {kind}: SF {sf} = {100 / sf:.0f} % MBL")
    for b in s.breaks:
        ax.annotate(f"broken\n{b.time:g} s", (b.line, 2), ha="center", fontsize=7, color="0.3")
    ax.set_xticks(np.arange(1, n + 1))
    ax.set_xlabel("line")
    ax.set_ylabel("tension [% MBL]")
    pooled = (f"pooled over seeds {s.seeds[0]}-{s.seeds[-1]}" if len(s.seeds) > 1
              else f"seed {s.seeds[0]}")
    ax.set_title(f"Line tensions against MBL after {s.transient:g} s, {pooled} "
                 "(bar: max, white tick: mean)", fontsize=10)
    _legend_outside(ax)
    ax.grid(alpha=0.3, axis="y")
    path = _save(fig, Path(outdir) / name)
    return Figure(path, f"Every line's maximum (bar) and mean (white tick) fairlead tension in % of "
                        f"its MBL, {pooled}, with the API RP 2SK dynamic-analysis limits.")


def _break_figures(outdir, sm, runs, intact, removed, summary, U: Units, paper: bool) -> list[Figure]:
    s = sm.settings
    b = min(s.breaks, key=lambda b: b.time)
    model = "sls" if "sls" in s.models else s.models[-1]
    seed = s.seeds[0]
    brk = next(r for r in runs if r.model == model and r.seed == seed)
    whole = next(r for r in intact if r.model == model and r.seed == seed)
    if paper:
        line = 1
    else:
        peaks = summary["after_break"]["models"][model]
        line = max((p for p in peaks if p["line"] != b.line), key=lambda p: p["broken_max"])["line"]
    # before the break the broken run is the intact run: draw it from the break on only, so
    # that it does not hide the intact curve
    after = brk.t >= b.time - 1e-9
    brk_view = SimpleNamespace(model=brk.model, t=brk.t[after],
                               series={k: np.asarray(v)[after] for k, v in brk.series.items()
                                       if k in ("surge", f"tension_{line}")})
    order = [whole, brk_view] + ([removed] if removed is not None else [])
    labels = ["intact", f"line {b.line} broken at {b.time:g} s (same as intact before)"] + \
             ([f"line {b.line} missing from t = 0"] if removed is not None else [])
    zoom = (max(0.0, b.time - 350.0), min(s.duration, b.time + 450.0))
    out = []
    fu, lu = U.force, U.length
    for key, scale, ylabel, nm, what, num in (
            (f"tension_{line}", fu[1], f"line {line} tension [{fu[0]}]", "fig20_broken_tension.png",
             f"line {line} tension", "20"),
            ("surge", lu[1], f"surge [{lu[0]}]", "fig21_broken_surge.png", "surge", "21")):
        fig, axes = subplots(2, 1, figsize=(9, 6.4))
        pre = f"Fig {num}: " if paper else ""
        _draw_history(axes[0], order, key, scale=scale, ylabel=ylabel, labels=labels, breaks=[b],
                      title=f"{pre}{what}, {model} model, seed {seed}, whole run")
        _draw_history(axes[1], order, key, scale=scale, ylabel=ylabel, labels=labels, breaks=[b],
                      window=zoom, title=f"zoom {zoom[0]:g}-{zoom[1]:g} s around the break")
        fig.tight_layout()
        out.append(Figure(_save(fig, Path(outdir) / nm),
                          f"{what.capitalize()} of the {model} model, seed {seed}: intact, line "
                          f"{b.line} broken at {b.time:g} s" + (" and missing from the start" if removed
                                                               is not None else "")
                          + "; whole run and a zoom around the break (dashed line)."))
    # every line's peak after the break
    fig, ax = subplots(figsize=(max(7, 0.9 * sm.parts.n_lines + 3), 3.8))
    rows = summary["after_break"]["models"][model]
    xs = np.array([r["line"] for r in rows])
    ax.bar(xs - 0.2, [100 * r["intact_max"] / r["MBL"] for r in rows], 0.4, color="0.6",
           label="intact")
    ax.bar(xs + 0.2, [100 * r["broken_max_over_MBL"] for r in rows], 0.4, color="tab:red",
           label=f"line {b.line} broken at {b.time:g} s")
    for kind, ls in (("damaged", "--"), ("transient", ":")):
        sf = API_SAFETY_FACTORS[kind]
        ax.axhline(100 / sf, color="tab:orange", ls=ls, lw=1.2,
                   label=f"API RP 2SK {kind}: SF {sf} = {100 / sf:.0f} % MBL")
    ax.annotate("broken", (b.line + 0.2, 1), ha="center", fontsize=7, color="tab:red")
    ax.set_xticks(xs)
    ax.set_xlabel("line")
    ax.set_ylabel(f"max tension after {b.time:g} s [% MBL]")
    ax.set_title(f"Every line's peak tension after the break, {model} model, "
                 + (f"pooled over seeds {s.seeds[0]}-{s.seeds[-1]}" if len(s.seeds) > 1 else f"seed {seed}"),
                 fontsize=10)
    _legend_outside(ax)
    ax.grid(alpha=0.3, axis="y")
    out.append(Figure(_save(fig, Path(outdir) / "fig_line_peaks_after_break.png"),
                      f"Largest tension of every line after t = {b.time:g} s in % of MBL, intact "
                      f"against line {b.line} broken ({model} model)."))
    return out


def storm_figures(outdir, sm, runs, summary: dict, *, force_surge: ForceSurge,
                  units: Units | None = None, paper: bool = True, intact=None, removed=None
                  ) -> list[Figure]:
    """The storm figures: time histories of the first seed (Figs 13-16), force against surge
    (Fig 17), pooled statistics (Figs 18-19), every line's tension against MBL and, with a
    break and the ``intact`` runs, the intact-vs-broken figures (Figs 20-21) and every line's
    peak after the break. ``paper``: the case is the paper's (figure numbers in the titles,
    line 1 and the paper's zoom window; otherwise the governing line and a window around its
    peak). ``summary``: :func:`symmoor.storm.summarise` of ``runs``; ``force_surge``:
    :func:`symmoor.linestats.force_surge` of the first seed's runs (Fig 17's data). Returns
    :class:`Figure` (path and caption)."""
    U = units or UNIT_SYSTEMS["imperial"]
    s = sm.settings
    seed = s.seeds[0]
    rs = [r for r in runs if r.seed == seed]
    gov = 1 if paper else summary["governing"]["sls" if "sls" in s.models else s.models[-1]]["line"]
    tkey = f"tension_{gov}"
    pre = (lambda n: f"Fig {n}: ") if paper else (lambda n: "")
    lu, fu = U.length, U.force
    w = (0.0, min(6000.0, s.duration))
    z = _zoom_window(sm, rs, tkey, paper)
    out = []
    for win, nums, sfx in ((w, ("13", "14"), ""), (z, ("15", "16"), "_zoom")):
        out.append(Figure(time_history(outdir, rs, "surge", scale=lu[1], ylabel=f"surge [{lu[0]}]",
                                       name=f"fig{nums[0]}_surge{sfx}.png", window=win, breaks=s.breaks,
                                       title=f"{pre(nums[0])}surge, {_window_text(win)}, seed {seed}"),
                          f"Surge, {_window_text(win)}, seed {seed}, every rope model."))
        out.append(Figure(time_history(outdir, rs, tkey, scale=fu[1],
                                       ylabel=f"line {gov} tension [{fu[0]}]",
                                       name=f"fig{nums[1]}_tension1{sfx}.png", window=win, breaks=s.breaks,
                                       title=f"{pre(nums[1])}line {gov} fairlead tension, "
                                             f"{_window_text(win)}, seed {seed}"),
                          f"Line {gov} fairlead tension" + ("" if paper else " (the governing line)")
                          + f", {_window_text(win)}, seed {seed}, every rope model."))
    out.append(_fig17(outdir, sm, rs, force_surge, U, seed, pre("17")))
    out.append(_stats_bars(outdir, sm, summary, "surge", U, "length", "fig18_surge_stats.png",
                           f"{pre('18')}surge"))
    out.append(_stats_bars(outdir, sm, summary, tkey, U, "force", "fig19_tension1_stats.png",
                           f"{pre('19')}line {gov} tension"))
    out.append(_line_bars(outdir, sm, summary))
    if s.breaks and intact and "after_break" in summary:
        out += _break_figures(outdir, sm, runs, intact, removed, summary, U, paper)
    return out
