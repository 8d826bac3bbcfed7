"""A raised anchor on a frictionless slope whose seabed tension would run out (a tent or a pile):
refused, not solved as the anchor-on-the-seabed line (red-team finding, issue 11)."""
import math

import numpy as np
import pytest

from symmoor.catenary import CatenaryError, solve_line, solve_segment

# chain / buoyant segment / chain, anchor raised above a seabed rising 5 deg toward the fairlead
SEGS = [{"length": 51.56480319428942, "w": 1839.7528918990247, "EA": 2607752495.0893908},
        {"length": 120.87580985814809, "w": -1271.4779318781432, "EA": 594640965.5250036},
        {"length": 2483.2123061734414, "w": 1369.706614935004, "EA": 2607752495.0893908}]
X, ZB = 1336.7413226417327, 727.1017492012169     # span; fairlead height above the anchor's foot


@pytest.mark.parametrize("h", [20.0, 40.0, 64.02655066202108])
def test_raised_anchor_tent_on_a_frictionless_slope_is_refused(h):
    # Before, this solved as "U-shape, lifted tent" with H_anchor = V_anchor = 0 and the line's
    # "lying" part drawn h above the seabed: the forces of the anchor-on-the-seabed line at the same
    # spans. With no friction (raised anchor) the zero-tension part slides (docs: refused).
    # Independent of the solver: a raised anchor with 51.6 m of chain (95 kN) hanging from it cannot
    # have zero force, and the profile's lying part must be on the seabed.
    try:
        r = solve_line(SEGS, X, ZB - h, 0.0, anchor_height=h, seabed_slope_deg=5.0, n_points=2000)
    except CatenaryError as err:
        assert "slide" in str(err)
        return
    s, x, z = r.profile
    gap = z - (-h + x * math.tan(math.radians(5.0)))
    assert np.min(gap) > -1e-7
    lying = np.diff(s) > 0
    flat = (np.abs(np.diff(z) - np.diff(x) * math.tan(math.radians(5.0))) < 1e-9) & lying
    assert np.all(gap[1:][flat] < 1e-6), "a lying stretch off the seabed"
    assert math.hypot(r.H_anchor, r.V_anchor) > 0.0


def _elastic_catenary(H, V_top, length, w, EA):
    """Span and rise of a suspended elastic segment from its top tension components (Irvine,
    Cable Structures, 1981, eqs. 2.24-2.25), V decreasing by w per metre downward."""
    V_bot = V_top - w * length
    dx = H / w * (math.asinh(V_top / H) - math.asinh(V_bot / H)) + H * length / EA
    dz = (math.hypot(H, V_top) - math.hypot(H, V_bot)) / w + (V_top ** 2 - V_bot ** 2) / (2 * w * EA)
    return dx, dz, V_bot


@pytest.mark.parametrize("X", [121.6056, 122.0, 122.5])
def test_near_taut_line_with_a_strong_buoy_solves(X):
    # chain 62 m / buoy 266 kN / chain 74 m: the line's net weight is -185 kN, the equivalent
    # uniform line's starting guess has V < 0 and Newton stalled; it was refused ("no vertical
    # tent ... closes") near taut, solved at 121.45 m (red-team finding, issue 11).
    segs = [{"length": 62.33250094585806, "w": 1152.4900662444252, "EA": 1944072628.0554762},
            {"buoyancy": 266356.2711144937},
            {"length": 74.16380858603407, "w": 122.78610088321601, "EA": 1944072628.0554762}]
    Z = 60.12013649444087
    r = solve_line(segs, X, Z, 0.0)
    assert r.branch == "suspended"
    # independent closure: walk down from the fairlead with the returned forces
    H = r.H_fairlead
    dx1, dz1, Vb = _elastic_catenary(H, r.V_fairlead, segs[2]["length"], segs[2]["w"], segs[2]["EA"])
    Vb += segs[1]["buoyancy"]                       # the buoy pushes up: V below it is larger
    dx0, dz0, VA = _elastic_catenary(H, Vb, segs[0]["length"], segs[0]["w"], segs[0]["EA"])
    assert abs(dx0 + dx1 - X) < 1e-9 * X
    assert abs(dz0 + dz1 - Z) < 1e-9 * X
    assert abs(VA - r.V_anchor) < 1e-9 * r.tension and abs(H - r.H_anchor) < 1e-9 * r.tension


@pytest.mark.parametrize("X, Z", [(200.0, 50.0), (300.0, 300.0)])
def test_weightless_slack_line_refusal_says_why(X, Z):
    # a weightless line longer than its chord carries no tension and takes any shape
    # (docs/catenary.md, "Refused"); the refusal used to say only "no equilibrium found ...
    # (240 Newton iterations)"
    with pytest.raises(CatenaryError, match="weightless line .* longer than its chord"):
        solve_segment(X, Z, 300.0 if Z < 100 else 500.0, 5e8, 0.0)
