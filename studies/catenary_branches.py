"""Figure of every catenary branch: profiles drawn from ``solve_line(..., n_points=...)``.

Run from the repository root: PYTHONPATH=. python studies/catenary_branches.py [OUT.png [ARCHES.png]]
(default docs/figures/catenary_branches.png and docs/figures/catenary_arches.png, the branches
with buoyant elements: arches between contact stretches and tents of slack lines). A few seconds.
"""

import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from symmoor.catenary import PointBody, solve_line  # noqa: E402

CH = {"w": 1000.0, "EA": 1e9}                 # chain-like [N/m], [N]
RP = {"w": 100.0, "EA": 2e8}                  # rope-like
T = lambda deg: math.tan(math.radians(deg))   # noqa: E731


def seg(L, m):
    return {"length": L, **m}


# (title, segments, span_x, span_z, keyword arguments)
CASES = [
    ("suspended", [seg(1000, CH)], 700, 650, {}),
    ("touchdown", [seg(1000, CH)], 800, 300, {}),
    ("touchdown, anchor slack (cb = 1)", [seg(1000, CH)], 800, 300, {"cb": 1.0}),
    ("slack: vertical hang + heap", [seg(860, CH)], 500, 180, {}),
    ("on the seabed, stretched", [seg(300, CH)], 300.3, 0, {}),
    ("on the seabed, slack", [seg(300, CH)], 200, 0, {}),
    ("U-shape (anchor 60 m up)", [seg(1000, CH)], 900, 0, {"anchor_height": 60.0}),
    ("slack U (both ends hang)", [seg(1000, CH)], 500, 50, {"anchor_height": 60.0}),
    ("vertical, folded (anchor 300 m up)", [seg(400, CH)], 0, -100, {"anchor_height": 300.0}),
    ("slope +5 deg, frictionless: piled at anchor", [seg(860, CH)], 500, 180 + 500 * T(5),
     {"seabed_slope_deg": 5.0}),
    ("slope -5 deg: piled at the fairlead's foot", [seg(860, CH)], 500, 180 - 500 * T(5),
     {"seabed_slope_deg": -5.0}),
    ("slope +5 deg, cb = 0.3: touchdown", [seg(1000, CH)], 900, 280, {"seabed_slope_deg": 5.0, "cb": 0.3}),
    ("fairlead on the seabed, anchor 80 m up", [seg(1000, CH)], 975, -80, {"anchor_height": 80.0}),
    ("clump weight resting on the seabed", [seg(400, CH), PointBody(3e5), seg(600, CH)], 900, 150, {}),
    ("buoy at a connection (lazy wave)", [seg(500, CH), PointBody(-2.5e5), seg(700, RP), seg(150, CH)], 1000, 500,
     {}),
    ("buoyant segment (w < 0)", [seg(1000, {"w": -100.0, "EA": 1e9})], 500, 700, {}),
]

BUOYANT = {"w": -800.0, "EA": 5e8}            # buoyancy modules over a segment

ARCH_CASES = [
    ("buoy lifts the lying line: arch", [seg(400, CH), PointBody(-2.5e5), seg(400, CH)], 740, 100, {}),
    ("buoyant segment on the seabed, cb = 1", [seg(300, CH), seg(50, {"w": -1000.0, "EA": 1e9}), seg(400, CH)],
     700, 100, {"cb": 1.0}),
    ("lazy wave touching down twice", [seg(300, CH), seg(150, BUOYANT), seg(300, CH)], 640, 150, {}),
    ("lazy wave, slope +3 deg, cb = 0.3", [seg(300, CH), seg(150, BUOYANT), seg(300, CH)], 640, 150 + 640 * T(3),
     {"seabed_slope_deg": 3.0, "cb": 0.3}),
    ("short anchor chain: arch lifts the anchor", [seg(30, CH), seg(100, BUOYANT), seg(600, {"w": 2000.0, "EA": 1e9})],
     650, 100, {}),
    ("slack line, buoy: vertical tent", [seg(400, CH), PointBody(-5e4), seg(400, CH)], 300, 100, {}),
    ("slack lazy wave: tent on the anchor", [seg(30, CH), seg(100, BUOYANT), seg(600, {"w": 2000.0, "EA": 1e9})],
     300, 100, {}),
    ("friction holds the slack part: tent (cb = 0.5)", [seg(400, CH), PointBody(-1.5e5), seg(400, CH)], 640, 30,
     {"cb": 0.5}),
    ("fairlead on the seabed, buoy arch", [seg(400, CH), PointBody(-1e5), seg(400, CH)], 750, 0, {}),
    ("buoyant line between two seabed points", [seg(300, {"w": -10.0, "EA": 1e9})], 200, 0, {}),
    ("anchor 30 m up: lazy wave arch on the U", [seg(300, CH), seg(100, BUOYANT), seg(400, CH)], 650, 70,
     {"anchor_height": 30.0}),
    ("anchor 40 m up: hung over the buoy", [seg(150, CH), PointBody(-1e5), seg(500, CH)], 630, 20,
     {"anchor_height": 40.0}),
    ("anchor 50 m up: hang onto the resting clump",
     [seg(200, CH), PointBody(2e5), seg(80, CH), PointBody(-2e5), seg(500, CH)], 730, 100, {"anchor_height": 50.0}),
    ("anchor 50 m up: stretch lying up to the clump",
     [seg(200, CH), PointBody(2e5), seg(80, CH), PointBody(-2e5), seg(500, CH)], 715, 100, {"anchor_height": 50.0}),
    ("slope +4 deg, frictionless: clump slid to the anchor's pile",
     [seg(200, CH), PointBody(4e5), seg(60, CH), PointBody(-1.5e5), seg(600, CH)], 510, 100 + 510 * T(4),
     {"seabed_slope_deg": 4.0}),
    ("slope -3 deg, frictionless: tent over the pile at the foot",
     [seg(400, CH), PointBody(-5e4), seg(400, CH)], 200, 100 - 200 * T(3), {"seabed_slope_deg": -3.0}),
]


def main(out="docs/figures/catenary_branches.png", cases=CASES):
    n = len(cases)
    cols = 4
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.0 * cols, 3.0 * rows))
    for ax, (title, segs, X, Z, kw) in zip(axes.flat, cases):
        r = solve_line(segs, X, Z, n_points=400, **kw)
        s, x, z = r.profile
        ha = kw.get("anchor_height", 0.0)
        t = T(kw.get("seabed_slope_deg", 0.0))
        xs = np.array([min(x.min(), 0.0) - 50.0, max(x.max(), X) + 50.0])
        ax.fill_between(xs, -ha + xs * t, -ha + xs * t - 60.0, color="0.85")
        ax.plot(xs, -ha + xs * t, color="0.4", lw=0.8)
        ax.plot(x, z, lw=1.6)
        ax.plot([0.0], [0.0], "ks", ms=5)
        ax.plot([X], [Z], "o", color="C3", ms=5)
        i = 0
        for item in segs:                            # mark point bodies
            if isinstance(item, PointBody):
                k = np.searchsorted(s, sum(sg["length"] for sg in segs[:i] if not isinstance(sg, PointBody)))
                k = min(k, len(x) - 1)
                ax.plot([x[k]], [z[k]], "v" if item.weight > 0 else "^", color="C2", ms=7)
            i += 1
        ax.set_title(f"{title}\n[{r.branch}] H={r.H_fairlead / 1e3:.4g} kN, V={r.V_fairlead / 1e3:.4g} kN",
                     fontsize=8)
        ax.set_aspect("equal", adjustable="datalim")
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.suptitle("symmoor.catenary branches (anchor: square, fairlead: circle, point bodies: triangles; "
                 "grey: seabed)", fontsize=10)
    fig.tight_layout()
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


if __name__ == "__main__":
    print(main(*sys.argv[1:2]))
    print(main(*(sys.argv[2:3] or ["docs/figures/catenary_arches.png"]), cases=ARCH_CASES))
