"""A raised anchor on a frictionless slope whose seabed tension would run out (a tent or a pile):
refused, not solved as the anchor-on-the-seabed line (red-team finding, issue 11)."""
import math

import numpy as np
import pytest

from symmoor.catenary import CatenaryError, solve_line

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
