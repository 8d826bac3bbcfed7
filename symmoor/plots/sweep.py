"""Figures of a sweep's design checks (SI: kN, m): MPM tension per line against the limit,
the Gumbel plot of the governing line, the offset envelope over headings (watch circle) and
the MPM tension against heading."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib import colormaps

from .canvas import subplots
from .storm import _save

_COND_COLOURS = {"intact": "tab:blue", "damaged": "tab:orange", "transient": "tab:red"}


def sweep_figures(out, res: dict, rows) -> list[Path]:
    """Write the four figures into ``out``; returns their paths (those that apply)."""
    out = Path(out)
    paths = [mpm_vs_limit(out, res), gumbel_plot(out, res), watch_circle(out, res, rows),
             tension_vs_heading(out, res)]
    return [p for p in paths if p is not None]


def _checked(g):
    return [ln for ln in g["lines"] if "passed" in ln]


def mpm_vs_limit(out: Path, res: dict) -> Path | None:
    """Per line and condition: the largest MPM over the groups and the allowable MPM."""
    conds = [c for c in ("intact", "damaged", "transient")
             if any(g["condition"] == c and _checked(g) for g in res["groups"])]
    if not conds:
        return None
    n = max(ln["line"] for g in res["groups"] for ln in g["lines"])
    fig, ax = subplots(figsize=(9.5, 4))
    w = 0.8 / len(conds)
    for k, c in enumerate(conds):
        mpm, lim = np.full(n, np.nan), np.full(n, np.nan)
        for g in res["groups"]:
            if g["condition"] != c:
                continue
            for ln in _checked(g):
                i = ln["line"] - 1
                if not mpm[i] >= ln["mpm_N"]:
                    mpm[i], lim[i] = ln["mpm_N"], ln["allowable_mpm_N"]
        x = np.arange(1, n + 1) + (k - (len(conds) - 1) / 2) * w
        ax.bar(x, mpm / 1e3, w, color=_COND_COLOURS[c], label=f"{c}: largest MPM")
        ax.hlines(lim / 1e3, x - w / 2, x + w / 2, colors="k", linestyles="--", lw=1.5)
    ax.plot([], [], "k--", label="allowable MPM (criterion met)")
    ax.set_xticks(range(1, n + 1))
    ax.set_xlabel("line")
    ax.set_ylabel("tension [kN]")
    ax.set_title(f"Most probable maximum tension vs the {res['standard']} limit")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))    # clear of the bars
    ax.grid(axis="y", alpha=0.3)
    return _save(fig, out / "mpm_vs_limit.png")


def gumbel_plot(out: Path, res: dict) -> Path | None:
    """Sample maxima of the governing line on Gumbel paper with the fitted law and its MPM."""
    gv = res.get("governing")
    if not gv:
        return None
    g = next(g for g in res["groups"] if g["group"] == gv["group"])
    ln = next(ln for ln in g["lines"] if ln["line"] == gv["line"])
    fit = ln["fit"]
    x = np.asarray(fit["sample_maxima"]) / 1e3
    pp = np.arange(1, len(x) + 1) / (len(x) + 1.0)
    y = -np.log(-np.log(pp))
    fig, ax = subplots(figsize=(6, 4.2))
    ax.plot(x, y, "ko", label="seed maxima (plotting position i/(n+1))")
    if fit["method"] == "gumbel":
        xs = np.linspace(x.min() - 0.1 * np.ptp(x), x.max() + 0.1 * np.ptp(x), 50)
        ax.plot(xs, (xs * 1e3 - fit["loc"]) / fit["scale"], "b-",
                label=f"Gumbel fit (loc {fit['loc'] / 1e3:,.0f} kN, scale {fit['scale'] / 1e3:,.0f} kN)")
    ax.axvline(fit["mpm"] / 1e3, color="r", ls="--", label=f"MPM {fit['mpm'] / 1e3:,.0f} kN")
    ax.axvline(ln["allowable_mpm_N"] / 1e3, color="k", ls=":", label="allowable MPM")
    ax.set_xlabel("storm maximum tension [kN]")
    ax.set_ylabel("Gumbel reduced variate -ln(-ln F)")
    ax.set_title(f"Line {gv['line']}, {g['group']}", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return _save(fig, out / "gumbel_governing.png")


def watch_circle(out: Path, res: dict, rows) -> Path | None:
    """Horizontal offset at each run's largest excursion, coloured by condition, with the
    envelope over headings (per condition) and circles at % of the water depth."""
    ok = [r for r in rows if r["status"] == "ok"]
    if not ok:
        return None
    fig, ax = subplots(figsize=(6, 6))
    depth = res["water_depth_m"]
    rmax = max(float(r["max_offset_m"]) for r in ok)
    for c in ("intact", "damaged", "transient"):
        rs = [r for r in ok if r["condition"] == c]
        if not rs:
            continue
        x = np.array([float(r["offset_x_at_max_m"]) for r in rs])
        y = np.array([float(r["offset_y_at_max_m"]) for r in rs])
        ax.plot(x, y, ".", color=_COND_COLOURS[c], alpha=0.6, label=f"{c}: offset at max")
        env: dict[float, tuple[float, float]] = {}
        for r, xi, yi in zip(rs, x, y):
            h = r["heading_deg"]
            if h not in env or math.hypot(xi, yi) > math.hypot(*env[h]):
                env[h] = (xi, yi)
        if len(env) > 1:
            pts = sorted(env.values(), key=lambda p: math.atan2(p[1], p[0]))
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=_COND_COLOURS[c], lw=1.2)
    th = np.linspace(0, 2 * np.pi, 200)
    step = max(1, math.ceil(100 * rmax / depth / 4))
    for pct in range(step, int(math.ceil(100 * rmax / depth)) + step, step):
        r = pct / 100 * depth
        ax.plot(r * np.cos(th), r * np.sin(th), color="0.7", lw=0.7)
        ax.text(r * 0.707, r * 0.707, f"{pct} %", fontsize=7, color="0.4")
    limits = {g["offset"]["limit_percent"] for g in res["groups"]
              if g.get("offset") and g["offset"].get("limit_percent") is not None}
    for pct in sorted(limits):
        r = pct / 100 * depth
        ax.plot(r * np.cos(th), r * np.sin(th), "r--", lw=1.0, label=f"offset limit {pct:g} %")
    ax.plot(0, 0, "k+")
    ax.set_aspect("equal")
    ax.set_xlabel("x offset [m]")
    ax.set_ylabel("y offset [m]")
    ax.set_title("Offset envelope over headings (watch circle, % of water depth)", fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    return _save(fig, out / "watch_circle.png")


def tension_vs_heading(out: Path, res: dict) -> Path | None:
    """MPM tension of each line against heading, per condition (first sea state and model)."""
    gs = [g for g in res["groups"] if g["heading_deg"] is not None and _checked(g)]
    headings = sorted({g["heading_deg"] for g in gs})
    if len(headings) < 2:
        return None
    sea, model = gs[0]["sea_state"], gs[0]["model"]
    fig, ax = subplots(figsize=(8, 4.5))
    n = max(ln["line"] for g in gs for ln in g["lines"])
    cmap = colormaps["tab10"]
    labelled = False
    for c, ls in (("intact", "-"), ("damaged", "--"), ("transient", ":")):
        for brk in sorted({g["breaks"] for g in gs if g["condition"] == c}):
            sel = {g["heading_deg"]: g for g in gs if g["condition"] == c and g["breaks"] == brk
                   and g["sea_state"] == sea and g["model"] == model}
            if len(sel) < 2:
                continue
            hs = sorted(sel)
            for i in range(1, n + 1):
                v = [next((ln["mpm_N"] for ln in sel[h]["lines"] if ln["line"] == i and "mpm_N" in ln),
                          np.nan) / 1e3 for h in hs]
                ax.plot(hs, v, ls, marker="o", ms=3, color=cmap((i - 1) % 10),
                        label=None if labelled else f"line {i}")
            labelled = True
            ax.plot([], [], ls, color="k", label=f"{c} ({brk})")
    ax.set_xlabel("heading [deg] (direction the environment travels toward, CCW from +x)")
    ax.set_ylabel("MPM tension [kN]")
    ax.set_title(f"MPM tension vs heading ({sea}, {model})", fontsize=9)
    ax.legend(fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    return _save(fig, out / "tension_vs_heading.png")
