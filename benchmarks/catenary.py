"""Catenary and table speed: single-segment solves (scalar, vectorised), a 3-segment line solve,
and the wall time to build all 9 tables of the paper case with the disk cache disabled.

Run from the repository root: PYTHONPATH=. python benchmarks/catenary.py   (last line: one JSON object of the figures)
"""

import json
import time

import numpy as np

from symmoor.catenary import solve_line, solve_line_grid, solve_segment, solve_segments
from symmoor.mooring import paper_mooring
from symmoor.tables import build_tables


def best(fn, repeat=5, number=1):
    """Best wall time of ``number`` calls over ``repeat`` runs [s per call]."""
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        out.append((time.perf_counter() - t0) / number)
    return min(out)


def main():
    mooring = paper_mooring()
    line = mooring.lines[0]
    r0, h0 = mooring.span(line)
    seg_us = best(lambda: solve_segment(900.0, 200.0, 1000.0, 1e9, 1000.0), number=50) * 1e6
    rng = np.random.default_rng(1)
    n = 10000
    X, Z = rng.uniform(880.0, 960.0, n), rng.uniform(150.0, 250.0, n)   # grounded and suspended
    vec_us = best(lambda: solve_segments(X, Z, 1000.0, 1e9, 1000.0), repeat=3) / n * 1e6
    line_us = best(lambda: solve_line(line.segments, r0, h0), number=50) * 1e6
    R = rng.uniform(r0 - 100, r0 + 100, n)
    line_vec_us = best(lambda: solve_line_grid(line.segments, R, h0), repeat=3) / n * 1e6
    t9 = best(lambda: build_tables(mooring, cache=False, reuse=False) and None, repeat=3)
    t9_interp = best(lambda: [t.interpolant for t in build_tables(mooring, cache=False, reuse=False)], repeat=3)
    t9_reuse = best(lambda: build_tables(mooring, cache=False, reuse=True) and None, repeat=3)
    print(f"single segment, scalar solve_segment:          {seg_us:9.1f} us")
    print(f"single segment, vectorised (10^4 lines):        {vec_us:9.2f} us per solve")
    print(f"3-segment paper line, scalar solve_line:        {line_us:9.1f} us")
    print(f"3-segment paper line, vectorised (10^4 points): {line_vec_us:9.2f} us per solve")
    print(f"9 tables of the paper case, no cache, no reuse: {t9:9.3f} s "
          f"({t9_interp:.3f} s including the 9 bspline interpolants)")
    print(f"9 tables, identical lines solved once:          {t9_reuse:9.3f} s")
    print(json.dumps({"segment_solve_us": round(seg_us, 1), "segment_solve_vectorised_us": round(vec_us, 3),
                      "line_solve_us": round(line_us, 1), "line_solve_vectorised_us": round(line_vec_us, 3),
                      "tables_9_s": round(t9, 4), "tables_9_with_interpolants_s": round(t9_interp, 4),
                      "tables_9_reuse_s": round(t9_reuse, 4)}))


if __name__ == "__main__":
    main()
