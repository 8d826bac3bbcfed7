"""Unit factors (exact by definition, NIST SP 811) and the case reader's unit-suffix conversion."""

import math

import pytest

from symmoor import units
from symmoor.case import si_table
from symmoor.errors import CaseError


def test_exact_factors():
    # NIST SP 811 appendix B: exact definitions
    assert units.FT == 0.3048
    assert units.INCH * 12 == pytest.approx(units.FT, rel=1e-15)
    assert math.isclose(units.LBF, 0.45359237 * 9.80665, rel_tol=1e-15)  # lb x standard gravity
    assert units.KNOT == pytest.approx(0.514444444444, rel=1e-11)
    assert units.SLUG == pytest.approx(14.5939029372, rel=1e-10)


def test_round_trip_and_conversion():
    t = si_table({"length_ft": 600.0, "speed_knot": 78.5, "name": "chain", "w_lbfpft": 187.5})
    assert t.number("length") == pytest.approx(600 * 0.3048)
    assert t.number("speed") / units.KNOT == pytest.approx(78.5, rel=1e-15)
    assert t.number("w") == pytest.approx(187.5 * 4.4482216152605 / 0.3048)
    assert t.text("name") == "chain"
    t.check_unused()


def test_unit_errors_name_field_and_value():
    with pytest.raises(CaseError, match="length_ft.*-5 ft"):
        si_table({"length_ft": -5.0}).number("length", positive=True)
    with pytest.raises(CaseError, match="given twice"):
        si_table({"length_ft": 1.0, "length_m": 1.0})
    with pytest.raises(CaseError, match="missing field seg.length"):
        si_table({"seg": {}}).table("seg").number("length")
    t = si_table({"a_m": 1.0, "typo_m": 2.0})
    t.number("a")
    with pytest.raises(CaseError, match="typo_m"):
        t.check_unused()
    with pytest.raises(CaseError, match="must be a number"):
        si_table({"a_m": "ten"})
