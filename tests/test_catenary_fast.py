"""The single-segment fast path (``catenary_scalar.solve_single``, used by ``solve_segment``)
against the general scalar solver (``catenary_scalar.solve``) at seeded random inputs of every
closed-form branch: lying on the seabed (slack, stretched with and without friction, the
tension reaching zero before the anchor or not, flat and sloped, taut on a slope too steep for
the friction), slack hang, slack U (raised
anchor; fairlead above or below it) and taut vertical lines. The general solver reaches the
same answers by a different route (Newton/bisection over the seabed march, the multi-segment
hang and vertical solvers), so agreement checks the closed forms; the branch boundaries (where the fast path must hand
over) are sampled densely, and a fast answer where the general solver refuses fails.
"""

import math

import numpy as np
import pytest

from symmoor import catenary_scalar as cs
from symmoor.catenary import CatenaryError, solve_segment
from symmoor.catenary import _result, solve_line


def _close(a, b, scale, rtol):
    return abs(a - b) <= rtol * (abs(a) + abs(b)) + rtol * scale


def _compare(f, g, scale_F, rtol):
    """Every field of two Solutions agrees (forces to ``rtol`` of ``scale_F``, stiffness to
    ``rtol`` of its largest entry); returns the largest relative difference seen."""
    assert f.branch == g.branch and f.iterations == 0
    assert _close(f.grounded, g.grounded, 0.0, rtol) or abs(f.grounded - g.grounded) <= 1e-9 * (1 + g.grounded)
    for a, b in ((f.H, g.H), (f.V, g.V), (f.H_A, g.H_A), (f.V_A, g.V_A)):
        assert _close(a, b, scale_F, rtol), (f.branch, a, b)
    for Ma, Mb in ((f.K, g.K), (f.dA, g.dA)):
        s = max(abs(v) for row in Mb for v in row)
        for ra, rb in zip(Ma, Mb):
            for a, b in zip(ra, rb):
                assert _close(a, b, s, rtol), (f.branch, Ma, Mb)
    for a, b in zip(f.dB_ha + f.dA_ha, g.dB_ha + g.dA_ha):
        assert _close(a, b, abs(a) + abs(b), rtol), (f.branch, f.dB_ha, g.dB_ha, f.dA_ha, g.dA_ha)
    assert _close(f.strain, g.strain, 0.0, rtol)
    fp, gp = f.pieces, g.pieces
    if gp and gp[0] == "reversed":              # solved from the fairlead end
        assert fp[0] == "reversed"
        fp, gp = fp[1], gp[1]
    assert len(fp) == len(gp)
    for p, q in zip(fp, gp):
        assert p[0] == q[0] and len(p) == len(q), (f.pieces, g.pieces)
        for a, b in zip(p[1:], q[1:]):
            assert _close(a, b, scale_F, rtol), (p, q)


def _cases(rng, n):
    """Random single-segment inputs around every closed-form branch and its boundaries:
    ``(X, Z, L, w, EA, cb, ha, slope_deg)``."""
    out = []
    for i in range(n):
        L = rng.uniform(20.0, 2500.0)
        EA = 10.0 ** rng.uniform(5.0, 9.5)
        w = 0.0 if rng.random() < 0.05 else 10.0 ** rng.uniform(0.5, 3.5) * (1.0 if rng.random() < 0.93 else -1.0)
        cb = 0.0 if rng.random() < 0.3 else rng.uniform(0.0, 1.5)
        slope = 0.0 if rng.random() < 0.5 else rng.uniform(-20.0, 20.0)
        t = math.tan(math.radians(slope))
        kind = i % 5
        if kind == 0:                        # both ends on the seabed
            ca, sa = math.cos(math.radians(slope)), math.sin(math.radians(slope))
            r = abs(w) * (sa + cb * ca)
            E_thr = 0.5 * r * L * L / EA if r > 0.0 else 1e-4 * L
            D = L - rng.uniform(0.0, 0.5 * L) if rng.random() < 0.25 else \
                L + E_thr * 10.0 ** rng.uniform(-3.0, 3.0)
            X = D * ca
            out.append((X, X * t, L, w, EA, cb, 0.0, slope))
        elif kind in (1, 2):                 # slack hang (kind 2: raised anchor, slack U)
            ha = 0.0 if kind == 1 else rng.uniform(0.0, 0.45 * L)
            hB = rng.uniform(0.01, 1.02) * (L - ha)
            X = rng.uniform(0.0, 1.05) * max(L - hB - ha, 0.0)
            if rng.random() < 0.1:
                X = 0.0
            out.append((X, hB - ha + X * t, L, w, EA, cb, ha, slope))
        elif kind == 4:                      # suspended, touchdown, taut: the general solver's
            ha = 0.0 if rng.random() < 0.7 else rng.uniform(0.0, 0.3 * L)
            C = L * (1.0 + rng.uniform(-0.3, 0.01))
            X = rng.uniform(0.0, C)
            out.append((X, math.sqrt(C * C - X * X) - ha, L, w, EA, cb, ha, slope))
        else:                                # vertical, slack or taut
            ha = 0.0 if rng.random() < 0.7 else rng.uniform(0.0, 0.3 * L)
            Z = L * rng.uniform(0.6, 1.0 + min(0.2, 0.5 * EA / (abs(w) * L + EA)))
            out.append((0.0, Z, L, w, EA, cb, ha, slope))
    return out


def test_fast_path_equals_the_general_solver_at_random_inputs():
    rng = np.random.default_rng(20261215)
    hits: dict = {}
    handed_over = 0
    for X, Z, L, w, EA, cb, ha, sl in _cases(rng, 5000):
        fast = cs.solve_single(X, Z, L, w, EA, cb, ha, sl)
        if fast is None:
            handed_over += 1
            continue
        line = cs.Line([L], [w], [EA], None, cb, ha, sl)
        try:
            gen = cs.solve(line, X, Z, max_strain=math.inf)
        except cs.NotCovered as err:        # the fast path answered where the model has no answer
            pytest.fail(f"fast path solved {(X, Z, L, w, EA, cb, ha, sl)} ({fast.branch}), general refused: {err}")
        # the general seabed solve stops at a span residual of 1e-13 of the length: its tension
        # then carries a relative error of up to ~1e-13 L / stretch (and the stiffness with it)
        rtol = 1e-9
        if fast.branch == "seabed":
            rtol += 1e-12 * L / (X / math.cos(math.radians(sl)) - L)
        _compare(fast, gen, abs(w) * L + EA * 1e-12, rtol)
        key = fast.branch + (", friction" if fast.branch == "seabed" and cb > 0.0 else "") \
            + (", tension zero before the anchor" if fast.branch == "seabed" and fast.H_A == 0.0 else "") \
            + (", sloped" if sl != 0.0 else "") + (", raised anchor" if ha > 0.0 else "") \
            + (", fairlead lower" if 0.0 < Z + ha - X * math.tan(math.radians(sl)) < ha else "")
        hits[key] = hits.get(key, 0) + 1
    print(f"\nfast path hits per branch: {dict(sorted(hits.items()))}; handed over to the general solver: "
          f"{handed_over}")
    for key in ("seabed", "seabed, friction", "seabed, friction, tension zero before the anchor",
                "seabed, friction, sloped", "seabed, friction, tension zero before the anchor, sloped",
                "seabed, sloped",
                "seabed-slack", "seabed-slack, sloped", "slack", "slack, sloped", "slack, raised anchor",
                "slack, raised anchor, fairlead lower",
                "vertical", "vertical, raised anchor"):
        assert hits.get(key, 0) >= 10, (key, hits)
    assert handed_over >= 200                # the boundaries were sampled on both sides


def test_solve_segment_fast_result_equals_the_general_one():
    # the public result of the fast path (fields, stiffness, profile, joint tensions) against the
    # general scalar path, one case per branch, with stiffness
    T5 = math.tan(math.radians(5.0))
    cases = [
        (500.0, 180.0, 860.0, 1.38e9, 2740.0, 0.0, 0.0, 0.0),          # slack hang
        (300.3, 0.0, 300.0, 1.38e9, 2740.0, 0.0, 0.0, 0.0),            # on the seabed, stretched
        (300.3, 0.0, 300.0, 1.38e7, 2740.0, 0.8, 0.0, 0.0),            # friction, zero before anchor
        (300.01 * math.cos(0.1), 300.01 * math.sin(0.1), 300.0, 1e8, 500.0, 0.5, 0.0, math.degrees(0.1)),
        (200.0, 0.0, 300.0, 1.38e9, 2740.0, 0.0, 0.0, 0.0),            # on the seabed, slack
        (0.0, 1001.5, 1000.0, 1.38e9, 2740.0, 0.0, 0.0, 0.0),          # vertical
        (500.0, 50.0, 1000.0, 1.38e9, 2740.0, 0.0, 60.0, 0.0),         # slack U
        (100.0, 50.0 + 100.0 * T5, 1000.0, 1e9, 1000.0, 0.5, 0.0, 5.0),  # slack hang, sloped
    ]
    for X, Z, L, EA, w, cb, ha, sl in cases:
        assert cs.solve_single(X, Z, L, w, EA, cb, ha, sl) is not None
        a = solve_segment(X, Z, L, EA, w, cb, anchor_height=ha, seabed_slope_deg=sl, n_points=50)
        line = cs.Line([L], [w], [EA], None, cb, ha, sl)
        b = _result(line, cs.solve(line, X, Z, 0.25), X, Z, 50)           # the general solver
        c = solve_line([{"length": L, "w": w, "EA": EA}], X, Z, cb, anchor_height=ha, seabed_slope_deg=sl,
                       n_points=50)
        assert c.branch == a.branch and c.H_fairlead == a.H_fairlead and c.V_fairlead == a.V_fairlead
        assert a.branch == b.branch and a.iterations == b.iterations == 0
        F = w * L
        for f in ("H_fairlead", "V_fairlead", "H_anchor", "V_anchor", "grounded_length", "tension"):
            assert getattr(a, f) == pytest.approx(getattr(b, f), rel=1e-9, abs=1e-9 * F), f
        assert isinstance(a.stiffness, np.ndarray) and a.stiffness.shape == (2, 2)
        np.testing.assert_allclose(a.stiffness, b.stiffness, rtol=1e-8, atol=1e-8 * np.abs(b.stiffness).max())
        for u, v in zip(a.profile, b.profile):
            np.testing.assert_allclose(u, v, rtol=1e-9, atol=1e-9 * L)
        np.testing.assert_allclose(a.joint_tensions, b.joint_tensions, rtol=1e-9, atol=1e-9 * F)
        np.testing.assert_allclose(a.joint_H, b.joint_H, rtol=1e-9, atol=1e-9 * F)
        np.testing.assert_allclose(a.joint_V, b.joint_V, rtol=1e-9, atol=1e-9 * F)
        assert repr(a) == repr(a) and a.__dataclass_fields__ == b.__dataclass_fields__
        with pytest.raises(AttributeError):      # still frozen
            a.H_fairlead = 0.0


def test_fast_path_keeps_the_strain_limit_and_the_errors():
    # a stretched lying line beyond max_strain: the same refusal as the general path
    with pytest.raises(CatenaryError, match="largest strain .* exceeds the limit 0.01"):
        solve_segment(303.1, 0.0, 300.0, 1e8, 100.0, max_strain=0.01)
    with pytest.raises(CatenaryError, match="span_z"):
        solve_segment(300.0, -1.0, 300.0, 1e8, 100.0)
    with pytest.raises(CatenaryError, match=r"segment length must be positive, got -300\.0$"):
        solve_segment(300.0, 0.0, -300.0, 1e8, 100.0)      # the value as written, not np.float64(...)
    with pytest.raises(CatenaryError, match=r"span_x must be finite and >= 0, got -3\.0$"):
        solve_segment(-3.0, 0.0, 300.0, 1e8, 100.0)
    with pytest.raises(CatenaryError, match=r"^span_z = -1\.0 m: the fairlead is below the seabed"):
        solve_segment(300.0, -1.0, 300.0, 1e8, 100.0)
    with pytest.raises(CatenaryError, match="anchor_height"):
        solve_segment(300.0, 0.0, 300.0, 1e8, 100.0, anchor_height=-1.0)


def test_u_shape_starts_from_the_inextensible_u_guess():
    # raised anchor, the middle resting on a flat seabed: the inextensible U-shape guess (both
    # ends' catenaries leaving the seabed tangentially) is within 10 % of the elastic
    # chain's H, so Newton needs few iterations (it took 8 from the chord guess)
    rng = np.random.default_rng(7)
    n_u = 0
    for _ in range(40):
        ha = rng.uniform(5.0, 100.0)
        Z = rng.uniform(-0.5 * ha, 200.0)
        X = rng.uniform(0.8, 0.97) * 1000.0
        try:
            r = solve_segment(X, Z, 1000.0, 1.38e9, 2740.0, anchor_height=ha)
        except CatenaryError:
            continue
        if r.branch != "U-shape" or Z + ha < ha:        # (lower fairlead: solved reversed)
            continue
        n_u += 1
        g = cs._u_guess(cs.Line([1000.0], [2740.0], [1.38e9], None, 0.0, ha, 0.0), X, Z)
        assert g is not None and g[0] == pytest.approx(r.H_fairlead, rel=0.1), (X, Z, ha)
        assert g[1] == pytest.approx(r.V_fairlead, rel=0.1), (X, Z, ha)
        assert r.iterations <= 4, (X, Z, ha, r.iterations)
    assert n_u >= 10
