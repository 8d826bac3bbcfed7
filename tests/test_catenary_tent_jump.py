"""A buoy next to a clump weight on a sloped seabed with friction: between the friction-held vertical
tent over the buoy and the arch leaving the seabed at the clump, the model (fully mobilised
friction) has a jump, and the refusal says so (docs/catenary.md, "What is refused and why").

The line is one of 360 seeded clump/buoy lines on +-3 deg with cb = 1 (the sampling of
``tests/test_catenary_sweep.py::_clump_lift_cases`` with a slope) that Newton could not solve."""

import math

import pytest

from symmoor.catenary import CatenaryError, PointBody, solve_line
from symmoor.catenary_scalar import Line, solve

L = [192.96690814205382, 26.637671949999348, 702.329419514826]
W = [457.7406139842643, 342.3741887492855, 395.0626855136094]
EA = [1460015837.4765148] * 3
P = [85621.80022089797, -69745.71752153104]
SLOPE, CB = -1.3968504929924352, 1.0
X0, Z0 = 852.8078808586716, 72.4933501565852
HB = Z0 - X0 * math.tan(math.radians(SLOPE))        # fairlead height above the seabed


def _at(f):
    X = f * X0
    return X, HB + X * math.tan(math.radians(SLOPE))


def test_refusal_names_the_tent_arch_jump():
    items = [{"length": L[0], "w": W[0], "EA": EA[0]}, PointBody(P[0]),
             {"length": L[1], "w": W[1], "EA": EA[1]}, PointBody(P[1]),
             {"length": L[2], "w": W[2], "EA": EA[2]}]
    with pytest.raises(CatenaryError) as err:
        solve_line(items, X0, Z0, CB, seabed_slope_deg=SLOPE, n_points=2)
    msg = str(err.value)
    assert "tent over the buoy at connection 2" in msg
    assert "clump weight at connection 1" in msg
    assert "no equilibrium" not in msg and "below the seabed" not in msg


def test_the_jump_is_in_the_model():
    """Either side of the refused span: a tent whose fairlead-side foot carries no tension (the
    tension runs out on the seabed before the tent, by friction), and an arch resting at the clump
    whose horizontal tension is far from 0 — so the two branches do not meet."""
    line = Line(L, W, EA, P, CB, 0.0, SLOPE)
    tent = solve(line, *_at(0.995))
    assert tent.branch == "touchdown, lifted tent"
    bed = [p for p in tent.pieces if p[0] == "bed"][-1]        # ("bed", j, l, T at top, rate)
    assert bed[3] - bed[2] * bed[4] < 0.0                      # friction exhausts T before the tent
    arch = solve(line, *_at(1.0025))
    assert arch.branch == "touchdown, lifted arch"
    k = [p[0] for p in arch.pieces].index("clump")
    H_arch = arch.pieces[k + 1][3]
    # a tangent touchdown of the arch on the -1.4 deg slope: V/H there = tan(slope)
    foot = arch.pieces[k + 2]
    Vfoot = foot[4]                                            # V at its fairlead-side end
    assert Vfoot / H_arch == pytest.approx(math.tan(math.radians(SLOPE)), rel=1e-6)
    # 2 m of span past the refused one the arch's H is still several hundred N: the arch that
    # rests at the clump does not start from H = 0 (where the tent's foot tension ends)
    assert H_arch > 500.0
