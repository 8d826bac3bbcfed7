"""Catenary speed: per-call time of the scalar path (``solve_segment``) and of the batched path
(``solve_segments``) over a fixed set of single-segment cases of every branch, with the ratio to
MoorPy's ``catenary()`` for the same inputs when MoorPy is installed; a 3-segment line; and the
wall time to build all 9 tables of the paper case with the disk cache disabled.

Run from the repository root: PYTHONPATH=. python benchmarks/catenary.py   (last line: one JSON object)
"""

import json
import math
import os
import time

import numpy as np

from symmoor.catenary import solve_line, solve_line_grid, solve_segment, solve_segments
from symmoor.mooring import paper_mooring
from symmoor.tables import build_tables

CHAIN = (1.38e9, 2740.0)                       # EA [N], w [N/m]: 127 mm chain
POLY = (13 * 17.466e6, 130.0)                  # 254 mm polyester, static stiffness
DEPTH = 2194.6
T5 = math.tan(math.radians(5.0))
# (name, (EA, w), span_x, span_z, length, cb, anchor_height, slope_deg); MoorPy-comparable
CASES = [
    ("suspended", CHAIN, 1200.0, DEPTH, 2600.0, 0.0, 0.0, 0.0),
    ("touchdown", CHAIN, 800.0, DEPTH, 2600.0, 0.0, 0.0, 0.0),
    ("touchdown-cb0.5", CHAIN, 800.0, DEPTH, 2600.0, 0.5, 0.0, 0.0),
    ("touchdown-anchor-slack", CHAIN, 800.0, DEPTH, 2600.0, 1.0, 0.0, 0.0),
    ("taut-polyester", POLY, 1600.0, DEPTH, 2600.0, 0.0, 0.0, 0.0),
    ("slack-hang", CHAIN, 500.0, 180.0, 860.0, 0.0, 0.0, 0.0),
    ("on-seabed-stretched", CHAIN, 300.3, 0.0, 300.0, 0.0, 0.0, 0.0),
    ("on-seabed-slack", CHAIN, 200.0, 0.0, 300.0, 0.0, 0.0, 0.0),
    ("vertical", CHAIN, 0.0, 1001.5, 1000.0, 0.0, 0.0, 0.0),
    ("U-shape", CHAIN, 950.0, 0.0, 1000.0, 0.0, 30.0, 0.0),
    ("U-shape-slack", CHAIN, 500.0, 50.0, 1000.0, 0.0, 60.0, 0.0),
    ("raised-anchor-suspended", CHAIN, 1200.0, 900.0, 1600.0, 0.0, 300.0, 0.0),
    ("slope+5-touchdown", CHAIN, 900.0, 200.0 + 900.0 * T5, 1000.0, 0.0, 0.0, 5.0),
]


def best(fn, repeat=5, number=1):
    """Best wall time of ``number`` calls over ``repeat`` runs [s per call]."""
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        out.append((time.perf_counter() - t0) / number)
    return min(out)


def _moorpy():
    try:
        from moorpy.Catenary import catenary
    except ImportError:
        return None
    return catenary


ROUNDS, CALLS = 9, 30


def _case_times(catenary, mat, X, Z, L, cb, ha, sl):
    """(scalar us, batched us per line, MoorPy us or None, median over rounds of scalar/MoorPy)
    for one case. The scalar and MoorPy calls alternate: ROUNDS rounds of CALLS calls of each,
    so both see the same load; the per-call time is the minimum over the rounds (the least
    disturbed), and the median of the rounds' ratios is a second, load-robust figure."""
    EA, w = mat
    CB = -ha if ha > 0 else cb
    ts, tm = [], []
    for _ in range(ROUNDS):
        ts.append(best(lambda: solve_segment(X, Z, L, EA, w, cb, anchor_height=ha, seabed_slope_deg=sl),
                       repeat=1, number=CALLS) * 1e6)
        if catenary is not None:
            tm.append(best(lambda: catenary(X, Z, L, EA, w, CB=CB, alpha=sl), repeat=1, number=CALLS) * 1e6)
    nb = 2000
    batch_us = best(lambda: solve_segments(np.full(nb, X), np.full(nb, Z), L, EA, w, cb, anchor_height=ha,
                                           seabed_slope_deg=sl), repeat=3) / nb * 1e6
    if catenary is None:
        return min(ts), batch_us, None, None
    return min(ts), batch_us, min(tm), float(np.median([a / b for a, b in zip(ts, tm)]))


def main():
    catenary = _moorpy()
    load0 = os.getloadavg()
    rows = [(c[0],) + _case_times(catenary, *c[1:]) for c in CASES]
    load1 = os.getloadavg()
    print(f"load average (1, 5, 15 min) at start {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}, after the cases "
          f"{load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f}")
    print(f"scalar and MoorPy calls alternate: {ROUNDS} rounds x {CALLS} calls each per case; us = minimum over "
          "the rounds, 'median ratio' = median over the rounds of scalar/MoorPy")
    print(f"{'case':26s} {'scalar us':>10s} {'batched us':>11s} {'MoorPy us':>10s} {'scalar/MoorPy':>14s} "
          f"{'median ratio':>13s}")
    for name, us, b, mp, med in rows:
        ratio = f"{us / mp:14.2f} {med:13.2f}" if mp else f"{'-':>14s} {'-':>13s}"
        print(f"{name:26s} {us:10.1f} {b:11.2f} {mp if mp else float('nan'):10.1f} {ratio}")
    scal = [r[1] for r in rows]
    bat = [r[2] for r in rows]
    mps = [r[3] for r in rows if r[3]]
    gm = lambda v: float(np.exp(np.mean(np.log(v))))           # noqa: E731  geometric mean
    mooring = paper_mooring()
    line = mooring.lines[0]
    r0, h0 = mooring.span(line)
    line_us = best(lambda: solve_line(line.segments, r0, h0), number=40) * 1e6
    rng = np.random.default_rng(1)
    n = 10000
    R = rng.uniform(r0 - 100, r0 + 100, n)
    line_vec_us = best(lambda: solve_line_grid(line.segments, R, h0), repeat=3) / n * 1e6
    X, Z = rng.uniform(880.0, 960.0, n), rng.uniform(150.0, 250.0, n)   # grounded and suspended
    vec_us = best(lambda: solve_segments(X, Z, 1000.0, 1e9, 1000.0), repeat=3) / n * 1e6
    t9 = best(lambda: build_tables(mooring, cache=False, reuse=False) and None, repeat=3)
    t9_reuse = best(lambda: build_tables(mooring, cache=False, reuse=True) and None, repeat=3)
    print(f"geometric mean over the cases: scalar {gm(scal):.1f} us, batched {gm(bat):.2f} us"
          + (f", MoorPy {gm(mps):.1f} us (scalar/MoorPy {gm(scal) / gm(mps):.2f})" if mps else ""))
    print(f"3-segment paper line, scalar solve_line:        {line_us:9.1f} us")
    print(f"3-segment paper line, vectorised (10^4 points): {line_vec_us:9.2f} us per solve")
    print(f"single segment, vectorised (10^4 lines):        {vec_us:9.2f} us per solve")
    print(f"9 tables of the paper case, no cache, no reuse: {t9:9.3f} s; identical lines solved once {t9_reuse:.3f} s")
    out = {"cases": {name: {"scalar_us": round(us, 1), "batched_us": round(b, 3),
                            "moorpy_us": round(mp, 1) if mp else None,
                            "scalar_over_moorpy": round(us / mp, 3) if mp else None,
                            "scalar_over_moorpy_median": round(med, 3) if mp else None}
                     for name, us, b, mp, med in rows},
           "loadavg_start": [round(v, 2) for v in load0], "loadavg_after_cases": [round(v, 2) for v in load1],
           "timing": f"alternating, {ROUNDS} rounds x {CALLS} calls, minimum per call",
           "scalar_us_geomean": round(gm(scal), 1), "batched_us_geomean": round(gm(bat), 3),
           "moorpy_us_geomean": round(gm(mps), 1) if mps else None,
           "scalar_over_moorpy_geomean": round(gm(scal) / gm(mps), 3) if mps else None,
           "scalar_over_moorpy_max": round(max(r[1] / r[3] for r in rows if r[3]), 3) if mps else None,
           "line_solve_us": round(line_us, 1), "line_solve_vectorised_us": round(line_vec_us, 3),
           "segment_solve_vectorised_us": round(vec_us, 3), "tables_9_s": round(t9, 4),
           "tables_9_reuse_s": round(t9_reuse, 4)}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
