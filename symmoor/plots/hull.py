"""The hull drawn from its sections: elevation to scale, ballast, plates, CG, CB and fairlead."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
from matplotlib.patches import Rectangle

from ..constants import G
from ..hull import HullBalance
from ..sections import Tank
from ..units import FT, KIP
from .canvas import subplots

__all__ = ["plot_hull_sections"]


def plot_hull_sections(spec, balance: HullBalance, path: str | Path, *,
                       fairlead_depth: float | None = None, title: str | None = None) -> Path:
    """Elevation of a section-stack hull (``spec.sections``) to scale, in ft.

    Tanks are outlined, their fixed ballast shaded brown and the variable (sea-water) ballast
    blue (``balance``: :func:`symmoor.hull.hull_balance` under the mooring pull); truss legs
    and braces are drawn as lines, heave plates as bars; the topsides box is its wind area.
    CG, CB and the fairlead depth [m] are marked; the side panel lists the masses.
    """
    st = spec.sections
    if st is None:
        raise ValueError("plot_hull_sections needs a hull of type 'sections'")
    mp, hs = balance.mass, balance.hydrostatics
    mooring_vertical_pretension = balance.mooring_vertical_pretension
    fig, (ax, ax2) = subplots(1, 2, figsize=(10, 8.5), gridspec_kw={"width_ratios": [3, 2]})
    for s in st.sections:
        zb, zt = (v / FT for v in st.span(s))
        if isinstance(s, Tank):
            r = s.diameter / FT / 2
            ax.add_patch(Rectangle((-r, zb), 2 * r, zt - zb, fill=False, lw=1.5, ec="k"))
            ax.text(r + 4, 0.5 * (zb + zt), s.name, va="center", fontsize=8)
        else:
            b = s.leg_spacing / FT / 2
            ax.plot([-b, -b], [zb, zt], "k-", lw=2.5)
            ax.plot([b, b], [zb, zt], "k-", lw=2.5)
            edges = np.r_[zb, sorted(-p.depth / FT for p in s.plates), zt]
            for lo, hi in itertools.pairwise(edges):
                ax.plot([-b, b], [lo, hi], "k-", lw=0.7)
                ax.plot([-b, b], [hi, lo], "k-", lw=0.7)
            for p in s.plates:
                w = p.width / FT / 2
                ax.add_patch(Rectangle((-w, -p.depth / FT - 1.5), 2 * w, 3.0, color="0.3"))
            ax.text(b + 4, 0.5 * (zb + zt) + 20, f"{s.name}\n{len(s.plates)} heave plates",
                    va="center", fontsize=8)
    for item in mp.items:
        if "ballast" not in item.name:
            continue
        tank = next(s for s in st.sections if item.name.startswith(s.name + " "))
        A = tank.area
        rho = st.water_density
        if "fixed" in item.name:
            h = tank.ballast_weight / (G * tank.ballast_specific_gravity * rho * A)
            colour = "#a0522d"
        else:
            h = item.mass / (rho * A)
            colour = "#6fa8dc"
        r = tank.diameter / FT / 2
        ax.add_patch(Rectangle((-r, item.z / FT - h / FT / 2), 2 * r, h / FT, color=colour, alpha=0.7,
                               label=item.name))
    t = st.topsides
    ax.add_patch(Rectangle((-t.width / FT / 2, t.bottom / FT), t.width / FT, t.height / FT,
                           fill=False, hatch="//", ec="0.4", label="topsides (wind area)"))
    xmax = max([s.diameter for s in st.tanks] + [t.width]) / FT / 2 + 60
    ax.axhline(0.0, color="tab:blue", lw=1)
    ax.text(-xmax + 5, 4, "MWL", color="tab:blue", fontsize=8)
    ax.plot(0, mp.z_G / FT, "o", color="tab:red", ms=8, label=f"CG {mp.z_G / FT:.1f} ft")
    ax.plot(0, hs.z_B / FT, "^", color="tab:green", ms=8, label=f"CB {hs.z_B / FT:.1f} ft")
    if fairlead_depth is not None:
        ax.plot([-xmax + 20, xmax - 20], [-fairlead_depth / FT] * 2, "--", color="tab:purple",
                lw=1, label=f"fairleads {fairlead_depth / FT:.0f} ft deep")
    ax.set(xlim=(-xmax, xmax), ylim=(-st.draft / FT - 20, (t.bottom + t.height) / FT + 20),
           aspect="equal", xlabel="x [ft]", ylabel="z [ft] (up from MWL)",
           title=title or "hull sections (to scale)")
    ax2.axis("off")
    ax2.legend(*ax.get_legend_handles_labels(), fontsize=8, loc="lower left")
    rows = [f"{i.name}: {i.mass * G / KIP:,.0f} kips at {i.z / FT:.0f} ft" for i in mp.items]
    gm = balance.gm
    rows += ["", f"displacement {spec.displacement / KIP:,.0f} kips",
             (f"weight {mp.mass * G / KIP:,.0f} kips (+ mooring pull "
             f"{mooring_vertical_pretension / KIP:,.0f} kips)"),
             f"draft {st.draft / FT:.0f} ft, hull length {st.hull_length / FT:.0f} ft",
             (f"KB {(st.draft + hs.z_B) / FT:.1f} ft, KG {(st.draft + mp.z_G) / FT:.1f} ft, "
             f"GM {gm / FT:.1f} ft"),
             f"heave added mass {balance.heave_added_mass / 1e3:,.0f} t",
             f"wind: sum C_s A {spec.wind_area / FT**2:,.0f} ft^2 at {spec.wind_centroid / FT:.0f} ft"]
    ax2.text(0.0, 1.0, "\n".join(rows), va="top", fontsize=8, family="monospace",
             transform=ax2.transAxes)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return Path(path)
