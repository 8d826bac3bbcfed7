"""Case-file keys of the seabed geometry and point bodies, and the tables built with them."""

import tomllib

import warnings

import numpy as np
import pytest

from symmoor.case import si_table
from symmoor.catenary import CatenaryError, PointBody, solve_line
from symmoor.errors import CaseError
from symmoor.mooring import MooringSpec, pretensions, solve_anchor_radius
from symmoor.tables import build_tables
from symmoor.units import FT, KIP, KN

BASE = """
[mooring]
water_depth_m = 300
fairlead_depth_m = 20
fairlead_radius_m = 10
{top}
[[mooring.segment]]
name = "bottom"
material = "chain"
diameter_mm = 100
length_m = 300
[[mooring.segment]]
name = "top"
material = "chain"
diameter_mm = 100
length_m = 500
{points}
[[mooring.line]]
azimuth_deg = 0
anchor_radius_m = 700
{line}
"""


def _mooring(top="", points="", line=""):
    raw = tomllib.loads(BASE.format(top=top, points=points, line=line))
    t = si_table(raw).table("mooring")
    m = MooringSpec.from_table(t)
    t.check_unused()
    return m


def test_defaults_unchanged():
    m = _mooring()
    ln = m.lines[0]
    assert ln.anchor_height == 0.0 and ln.seabed_slope_deg == 0.0 and ln.points == ()
    assert ln.anchor[2] == -300.0


def test_anchor_height_and_slope_reach_the_catenary():
    m = _mooring(line="anchor_height_ft = 50")
    ln = m.lines[0]
    assert ln.anchor_height == pytest.approx(50 * FT) and ln.seabed_slope_deg == 0.0
    assert ln.anchor[2] == pytest.approx(-300.0 + 50 * FT)          # anchor raised above the seabed
    r, h = m.span(ln)
    assert h == pytest.approx(280.0 - 50 * FT)
    direct = solve_line(ln.segments, r, h, anchor_height=50 * FT)
    assert ln.pretension == pytest.approx(direct.tension, rel=1e-12)
    row = pretensions(m)[0]
    assert row["tension"] == pytest.approx(direct.tension, rel=1e-12)
    # the table at the zero-offset span equals the direct solve (not the flat-seabed one)
    flat = solve_line(ln.segments, r, h)
    assert abs(flat.tension - direct.tension) > 1e-3 * direct.tension
    t = build_tables(m, cache=False)[0]
    H, V = t.forces(r, h)
    assert float(np.hypot(H, V)) == pytest.approx(direct.tension, rel=1e-4)


def test_sloped_seabed_reaches_the_catenary():
    m = _mooring(top="seabed_friction = 0.5", line="seabed_slope_deg = 2.5")
    ln = m.lines[0]
    r, h = m.span(ln)
    direct = solve_line(ln.segments, r, h, 0.5, seabed_slope_deg=2.5)
    assert ln.pretension == pytest.approx(direct.tension, rel=1e-12)
    t = build_tables(m, cache=False)[0]
    H, V = t.forces(r + 30.0, h + 5.0)
    d = solve_line(ln.segments, r + 30.0, h + 5.0, 0.5, seabed_slope_deg=2.5)
    assert float(np.hypot(H, V)) == pytest.approx(d.tension, rel=1e-4)
    assert abs(d.tension - solve_line(ln.segments, r + 30.0, h + 5.0, 0.5).tension) > 1e-3 * d.tension


def test_mooring_level_default_and_line_override():
    m = _mooring(top="anchor_height_m = 5", line="")
    assert m.lines[0].anchor_height == 5.0
    m2 = _mooring(top="anchor_height_m = 5", line="anchor_height_m = 0")
    assert m2.lines[0].anchor_height == 0.0


def test_points_between_segments():
    pts = '[[mooring.point]]\nafter_segment = "bottom"\nweight_kN = 200\n'
    m = _mooring(points=pts)
    (i, p), = m.lines[0].points
    assert i == 0 and p.weight == pytest.approx(200 * KN)
    items = m.lines[0].items
    assert isinstance(items[1], PointBody) and len(items) == 3
    r, h = m.span(m.lines[0])
    direct = solve_line(items, r, h)
    assert m.lines[0].pretension == pytest.approx(direct.tension, rel=1e-12)
    buoy = _mooring(points="[[mooring.point]]\nafter_segment = 1\nbuoyancy_kips = 100\n")
    assert buoy.lines[0].points[0][1].weight == pytest.approx(-100 * KIP)
    small = {"cache": False, "r_margin": 20.0, "h_margin": 5.0}
    t_clump = build_tables(m, **small)[0]
    t_buoy = build_tables(buoy, **small)[0]
    assert t_clump.key != t_buoy.key != build_tables(_mooring(), **small)[0].key
    r, h = buoy.span(buoy.lines[0])
    H, V = t_buoy.forces(r, h)
    assert float(np.hypot(H, V)) == pytest.approx(buoy.lines[0].pretension, rel=1e-4)


def test_a_buoy_no_line_can_hold_gets_one_reason():
    # a 1,000 MN buoy lifts any line: no anchor radius gives the pretension; the error says why
    # (the refusal of a solve), not "reachable tensions nan to nan N", and numpy warns nothing
    segs = _mooring().lines[0].segments
    items = (segs[0], PointBody(-1e9, "buoy"), *segs[1:])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(CatenaryError) as err:
            solve_anchor_radius(items, 280.0, 2e6)
    msg = str(err.value)
    assert "nan" not in msg and "no fairlead-anchor distance" in msg and "strain" in msg


@pytest.mark.parametrize("points, line, field", [
    ("[[mooring.point]]\nafter_segment = 2\nweight_kN = 1\n", "", "after_segment"),
    ("[[mooring.point]]\nafter_segment = \"nope\"\nweight_kN = 1\n", "", "nope"),
    ("[[mooring.point]]\nafter_segment = 1\nweight_kN = 1\nbuoyancy_kN = 1\n", "", "weight_kN"),
    ("[[mooring.point]]\nafter_segment = 1\nweight_kN = -1\n", "", "weight"),
    # a misspelt weight is named, not only "got none"
    ("[[mooring.point]]\nafter_segment = 1\nweigth_kN = 5\n", "", "weigth_kN"),
    ("", "anchor_height_m = -1", "anchor_height"),
    ("", "seabed_slope_deg = 50", "seabed_slope_deg"),
])
def test_bad_keys_are_named(points, line, field):
    with pytest.raises(CaseError, match=field):
        _mooring(points=points, line=line)
