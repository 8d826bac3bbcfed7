"""The Block -> Dae core and the IDAS driver, on models whose answers are known in closed form.

`assemble` must refuse every inconsistent model with a ModelError naming the culprit;
`simulate` must reproduce linear ODEs whose solutions are exact exponentials (also with
inputs held or interpolated linearly per interval, where the discrete solution is exact), make
algebraic variables consistent, keep states continuous across a parameter switch, and say
where IDAS stopped when it fails.
"""

import re

import casadi as ca
import numpy as np
import pytest
from tolerance import tol_units

from symmoor.dae import Block, assemble, sym, time
from symmoor.errors import ModelError, SolverError
from symmoor.simulate import Switch, consistent_z, simulate

RTOL, ATOL = 1e-8, 1e-8


def decay(name="b", T=2.0, x0=1.5, forced=False):
    """dx/dt = (u - x)/T (forced) or -x/T, with parameter T [s]."""
    x, T_ = sym(name, "x"), sym(name, "T")
    u = {"u": sym(name, "u")} if forced else {}
    rhs = ((u["u"] if forced else 0.0) - x) / T_
    return Block(name, x={"x": x}, p={"T": T_}, u=u, ode={"x": rhs}, out={"twice": 2 * x},
                 nominal={"x": 1.0}, units={"x": "-", "T": "s", "twice": "-"},
                 values={"x": x0, "T": T, **({"u": 0.0} if forced else {})})


# -- assemble: each inconsistency is one ModelError that names the culprit ------------------
def test_missing_ode_is_named():
    x, y = sym("b", "x"), sym("b", "y")
    blk = Block("b", x={"x": x, "y": y}, ode={"x": -x})
    with pytest.raises(ModelError, match=r"states without an ODE: \['b\.y'\]"):
        assemble([blk])


def test_ode_without_state_is_named():
    x = sym("b", "x")
    blk = Block("b", x={"x": x}, ode={"x": -x, "ghost": x})
    with pytest.raises(ModelError, match=r"ODEs without a state: \['b\.ghost'\]"):
        assemble([blk])


def test_ode_of_wrong_size_is_named():
    x = sym("b", "x", 2)
    blk = Block("b", x={"x": x}, ode={"x": -x[0]})
    with pytest.raises(ModelError, match=r"ODE of 'b\.x' has shape"):
        assemble([blk])


def test_non_square_algebraic_system_names_both_sides():
    x, z1, z2 = sym("b", "x"), sym("b", "z1"), sym("b", "z2")
    blk = Block("b", x={"x": x}, z={"z1": z1, "z2": z2}, ode={"x": -z1},
                alg={"r1": z1 - x})
    with pytest.raises(ModelError, match=r"1 algebraic equations .*b\.r1.* for 2 algebraic "
                                         r"variables .*b\.z1.*b\.z2"):
        assemble([blk])


def test_residual_in_another_block_than_its_variable_is_fine():
    # DESIGN: a residual may be declared in another block than the z it determines
    x, z = sym("a", "x"), sym("a", "z")
    a = Block("a", x={"x": x}, z={"z": z}, ode={"x": -z})
    b = Block("b", alg={"link": z - 3 * x})
    dae = assemble([a, b])
    assert dae.names["z"] == ("a.z",) and dae.size("z") == 1


def test_undeclared_symbol_is_named():
    x, k = sym("b", "x"), sym("other", "k")
    blk = Block("b", x={"x": x}, ode={"x": -k * x})
    with pytest.raises(ModelError, match=r"ode b\.x uses undeclared symbols \['other\.k'\]"):
        assemble([blk])


def test_undeclared_symbol_in_an_output_is_named():
    x, k = sym("b", "x"), sym("b", "k")
    blk = Block("b", x={"x": x}, ode={"x": -x}, out={"y": k * x})
    with pytest.raises(ModelError, match=r"out b\.y uses undeclared symbols \['b\.k'\]"):
        assemble([blk])


def test_time_symbol_needs_no_declaration():
    x = sym("b", "x")
    dae = assemble([Block("b", x={"x": x}, ode={"x": ca.cos(time())}, values={"x": 0.0})])
    r = simulate(dae, np.linspace(0.0, 3.0, 7), rtol=RTOL, atol=ATOL)
    assert tol_units(r["b.x"], np.sin(r.t), RTOL, ATOL) <= 5       # x = sin t


def test_duplicate_block_names():
    with pytest.raises(ModelError, match=r"duplicate block name 'b'"):
        assemble([decay("b"), decay("b")])


def test_duplicate_qualified_names_across_blocks():
    # block "a" key "b.x" and block "a.b" key "x" both qualify to "a.b.x"
    x1, x2 = sym("a", "b.x"), sym("a.b", "x")
    b1 = Block("a", x={"b.x": x1}, ode={"b.x": -x1})
    b2 = Block("a.b", x={"x": x2}, ode={"x": -x2})
    with pytest.raises(ModelError, match=r"duplicate name 'a\.b\.x'"):
        assemble([b1, b2])


def test_same_name_in_two_kinds():
    x, p = sym("b", "x"), sym("b", "xp")
    blk = Block("b", x={"x": x}, p={"x": p}, ode={"x": -p * x})
    with pytest.raises(ModelError, match=r"'b\.x' is declared both as 'x' and 'p'"):
        assemble([blk])


def test_one_symbol_under_two_names():
    x = sym("b", "x")
    blk = Block("b", x={"x": x}, p={"k": x}, ode={"x": -x})
    with pytest.raises(ModelError, match=r"declared twice \(again as 'b\.k'\)"):
        assemble([blk])


def test_value_for_an_unknown_name():
    blk = Block("b", x={"x": sym("b", "x")}, ode={"x": ca.MX(0)}, values={"x": 1.0, "nope": 2.0})
    with pytest.raises(ModelError, match=r"value is given for 'b\.nope'"):
        assemble([blk])


def test_non_symbolic_variable():
    s = sym("b", "s")
    blk = Block("b", x={"x": 2 * s}, ode={"x": -s})
    with pytest.raises(ModelError, match=r"'x' entry 'b\.x' must be a pure symbol"):
        assemble([blk])


def test_non_block_argument():
    with pytest.raises(ModelError, match=r"takes Blocks, got dict"):
        assemble([{"name": "b"}])


# -- Dae bookkeeping ----------------------------------------------------------------------
@pytest.fixture(scope="module")
def two_blocks():
    xa, va = sym("a", "x"), sym("a", "v", 2)
    ka, za = sym("a", "k"), sym("a", "z")
    a = Block("a", x={"x": xa, "v": va}, z={"z": za}, p={"k": ka},
              ode={"x": va[0], "v": ca.vertcat(-ka * xa, -va[1])}, alg={"r": za - ka * xa},
              out={"e": 0.5 * ka * xa**2}, nominal={"x": 10.0},
              values={"x": 1.0, "v": [2.0, 3.0], "k": 4.0, "z": 0.0})
    b = decay("b", T=5.0, x0=7.0, forced=True)
    return assemble([a, b], name="pair")


def test_names_sizes_and_index(two_blocks):
    d = two_blocks
    assert d.names["x"] == ("a.x", "a.v", "b.x")
    assert d.sizes["x"] == (1, 2, 1) and d.size("x") == 4
    assert d.names["p"] == ("a.k", "b.T") and d.names["u"] == ("b.u",)
    assert d.names["out"] == ("a.e", "b.twice")
    assert d.index("x", "a.v") == slice(1, 3) and d.index("x", "b.x") == slice(3, 4)
    assert d.find("b.twice") == ("out", slice(1, 2))
    with pytest.raises(KeyError, match=r"'a\.q' is not a 'x' entry of model 'pair'"):
        d.index("x", "a.q")
    with pytest.raises(KeyError, match=r"'zz'"):
        d.find("zz")
    # nominal scales: given for a.x, default 1 elsewhere; abstol scales with them
    np.testing.assert_array_equal(d.nominal["x"], [10.0, 1.0, 1.0, 1.0])
    np.testing.assert_array_equal(d.abstol(1e-6), 1e-6 * np.array([10.0, 1, 1, 1, 1]))


def test_vector_defaults_overrides_and_errors(two_blocks):
    d = two_blocks
    np.testing.assert_array_equal(d.vector("x"), [1.0, 2.0, 3.0, 7.0])
    np.testing.assert_array_equal(d.vector("x", {"a.v": [5.0, 6.0], "b.x": -1.0}),
                                  [1.0, 5.0, 6.0, -1.0])
    np.testing.assert_array_equal(d.vector("x", {"a.v": 9.0}), [1.0, 9.0, 9.0, 7.0])  # broadcast
    np.testing.assert_array_equal(d.vector("p"), [4.0, 5.0])
    with pytest.raises(ModelError, match=r"no 'p' entries named \['a\.nope'\]"):
        d.vector("p", {"a.nope": 1.0})
    with pytest.raises(ModelError, match=r"'a\.v' has size 2, got a value of size 3"):
        d.vector("x", {"a.v": [1.0, 2.0, 3.0]})


def test_vector_without_a_value():
    x, k = sym("b", "x"), sym("b", "k")
    d = assemble([Block("b", x={"x": x}, p={"k": k}, ode={"x": -k * x}, values={"x": 1.0})])
    with pytest.raises(ModelError, match=r"no value for 'p' entry 'b\.k'"):
        d.vector("p")
    np.testing.assert_array_equal(d.vector("p", {"b.k": 2.0}), [2.0])


def test_unpack_round_trip(two_blocks):
    d = two_blocks
    v = np.array([1.0, 2.0, 3.0, 4.0])
    parts = d.unpack("x", v)
    assert list(parts) == ["a.x", "a.v", "b.x"]
    np.testing.assert_array_equal(parts["a.v"], [2.0, 3.0])
    rows = np.vstack([v, 10 * v])                      # last axis is the vector
    np.testing.assert_array_equal(d.unpack("x", rows)["a.v"], [[2.0, 3.0], [20.0, 30.0]])
    np.testing.assert_array_equal(np.concatenate(list(parts.values())), v)


def test_function_evaluates_the_declared_equations(two_blocks):
    d = two_blocks
    ode, alg, out = d.f([1.0, 2.0, 3.0, 4.0], [0.5], [4.0, 5.0], [9.0], 0.0)
    np.testing.assert_allclose(np.asarray(ode).ravel(), [2.0, -4.0, -3.0, (9.0 - 4.0) / 5.0])
    np.testing.assert_allclose(np.asarray(alg).ravel(), [0.5 - 4.0])
    np.testing.assert_allclose(np.asarray(out).ravel(), [2.0, 8.0])


# -- simulate against closed forms ----------------------------------------------------------
def test_free_decay_is_exponential():
    T, x0 = 2.0, 1.5
    dae = assemble([decay(T=T, x0=x0)])
    t = np.linspace(0.0, 10.0, 41)
    r = simulate(dae, t, rtol=RTOL, atol=ATOL)
    ref = x0 * np.exp(-t / T)                       # x = x0 exp(-t/T)
    assert tol_units(r["b.x"], ref, RTOL, ATOL) <= 5
    np.testing.assert_allclose(r["b.twice"], 2 * r["b.x"], rtol=0, atol=1e-15)
    assert r.stats["nsteps"] > 0 and r.wall_s > 0


def test_parameters_and_initial_state_by_name():
    dae = assemble([decay(T=2.0, x0=1.5)])
    t = np.linspace(0.0, 3.0, 7)
    r = simulate(dae, t, x0={"b.x": -0.5}, p={"b.T": 0.5}, rtol=RTOL, atol=ATOL)
    assert tol_units(r["b.x"], -0.5 * np.exp(-t / 0.5), RTOL, ATOL) <= 5


def _forced_step(x, t0, t1, u0, u1, T, mode):
    """Exact map of dx/dt = (u - x)/T over [t0, t1] for a held / linear input.

    Held: x1 = a x0 + (1 - a) u0. Linear: the exact update for a piecewise-linear input
    (theory §1.7), x1 = a x0 + (1 - a) u0 + (u1 - u0)(1 - T(1 - a)/h), a = exp(-h/T).
    """
    h = t1 - t0
    a = np.exp(-h / T)
    nxt = a * x + (1 - a) * u0
    return nxt + (u1 - u0) * (1 - T * (1 - a) / h) if mode == "linear" else nxt


def _forced_reference(t, u, T, x0, mode):
    x = [x0]
    for k in range(len(t) - 1):
        x.append(_forced_step(x[-1], t[k], t[k + 1], u[k], u[k + 1], T, mode))
    return np.array(x)


@pytest.mark.parametrize("mode", ["hold", "linear"])
def test_forced_decay_exact_for_piecewise_inputs(mode):
    # The input changes at every output time, so IDAS restarts there: each output interval is
    # a fresh integration whose error the tolerance controls. Check (i) the error committed
    # on each interval, from IDAS's own start value through the exact map, within 5 tolerance
    # units; (ii) the global error within the sum of those bounds (the map contracts, a < 1).
    T, x0 = 1.5, 0.2
    dae = assemble([decay(T=T, x0=x0, forced=True)])
    t = np.r_[0.0, np.cumsum([0.3, 0.7, 0.2, 1.1, 0.5, 0.9, 0.4, 1.3])]   # uneven grid
    u = np.array([1.0, -0.5, 2.0, 0.3, 0.3, -1.2, 0.8, 1.7, 0.0])
    r = simulate(dae, t, u={"b.u": u}, u_mode=mode, rtol=RTOL, atol=ATOL)
    x = r["b.x"]
    local = [tol_units(x[k + 1], _forced_step(x[k], t[k], t[k + 1], u[k], u[k + 1], T, mode),
                       RTOL, ATOL) for k in range(len(t) - 1)]
    assert max(local) <= 5, local
    ref = _forced_reference(t, u, T, x0, mode)
    assert tol_units(x, ref, RTOL, ATOL) <= 5 * (len(t) - 1)
    other = _forced_reference(t, u, T, x0, "linear" if mode == "hold" else "hold")
    assert tol_units(x, other, RTOL, ATOL) > 1e4     # the two modes really differ


@pytest.mark.parametrize("mode", ["hold", "linear"])
def test_short_chunks_reuse_the_full_chunk_integrator(mode):
    # 23 intervals in chunks of 5: the last chunk (3 intervals) is integrated by the full
    # chunk's integrator over 5 intervals, its first rows kept, its inputs held past its end;
    # the result is still the exact piecewise solution, and no integrator of the short shape
    # is built (one compiled integrator per model serves every chunk)
    from symmoor.simulate import cached_integrator
    T, x0 = 1.5, 0.2
    dae = assemble([decay(T=T, x0=x0, forced=True)])
    t = 0.25 * np.arange(24)
    u = np.sin(1.3 * t) + 0.5 * np.cos(3.1 * t)
    r = simulate(dae, t, u={"b.u": u}, u_mode=mode, rtol=RTOL, atol=ATOL, chunk_steps=5)
    ref = _forced_reference(t, u, T, x0, mode)
    assert tol_units(r["b.x"], ref, RTOL, ATOL) <= 5 * (len(t) - 1)
    opts = {"reltol": RTOL, "abstolv": list(dae.abstol(ATOL)), "calc_ic": True,
            "max_num_steps": 100000, "print_stats": False, "show_eval_warnings": False}
    assert cached_integrator(dae, 0.25 * np.arange(6), mode, opts) is not None
    assert cached_integrator(dae, 0.25 * np.arange(4), mode, opts) is None


def test_short_chunk_before_a_switch_reuses_the_full_chunk_integrator():
    # x' = -x/T with T = 2 -> 0.5 at ts = 1.3 s on a 0.1-s grid in chunks of 5 intervals:
    # the chunks [1.0, 1.3] and [2.8, 3.0] are short; closed form x0 e^{-t/T1}, then
    # x(ts) e^{-(t - ts)/T2}
    T1, T2, ts, x0 = 2.0, 0.5, 1.3, 1.5
    dae = assemble([decay(T=T1, x0=x0)])
    t = np.round(0.1 * np.arange(31), 12)
    r = simulate(dae, t, switches=[Switch(ts, {"b.T": T2})], rtol=RTOL, atol=ATOL, chunk_steps=5)
    ref = np.where(r.t <= ts, x0 * np.exp(-r.t / T1), x0 * np.exp(-ts / T1) * np.exp(-(r.t - ts) / T2))
    assert tol_units(r["b.x"], ref, RTOL, ATOL) <= 10


def test_inputs_as_full_array_and_shape_error():
    dae = assemble([decay(T=1.0, x0=0.0, forced=True)])
    t = np.linspace(0.0, 2.0, 5)
    r = simulate(dae, t, u=np.ones((5, 1)), rtol=RTOL, atol=ATOL)
    assert tol_units(r["b.x"], 1 - np.exp(-t), RTOL, ATOL) <= 5      # unit step response
    with pytest.raises(ValueError, match=r"shape \(n_times, nu\) = \(5, 1\), got \(4, 1\)"):
        simulate(dae, t, u=np.ones((4, 1)))


def test_bad_grid_and_mode_are_refused():
    dae = assemble([decay()])
    with pytest.raises(ValueError, match="increasing"):
        simulate(dae, [0.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=r"u_mode must be 'hold' or 'linear', got 'spline'"):
        simulate(dae, [0.0, 1.0], u_mode="spline")
    with pytest.raises(ValueError, match=r"switch time 5\.0 s lies outside"):
        simulate(dae, [0.0, 1.0], switches=[Switch(5.0, {"b.T": 1.0})])


def _algebraic_block(c=3.0, z_guess=0.0):
    """dx/dt = -z, 0 = z - c x  ->  x = x0 exp(-c t), z = c x."""
    x, z, c_ = sym("m", "x"), sym("m", "z"), sym("m", "c")
    return Block("m", x={"x": x}, z={"z": z}, p={"c": c_}, ode={"x": -z},
                 alg={"r": z - c_ * x}, values={"x": 2.0, "z": z_guess, "c": c})


def test_algebraic_variable_made_consistent_at_start():
    c, x0 = 3.0, 2.0
    dae = assemble([_algebraic_block(c, z_guess=-40.0)])        # a poor guess on purpose
    t = np.linspace(0.0, 1.0, 11)
    r = simulate(dae, t, rtol=RTOL, atol=ATOL)
    assert abs(r["m.z"][0] - c * x0) <= 1e-10
    assert tol_units(r["m.x"], x0 * np.exp(-c * t), RTOL, ATOL) <= 5
    # z follows its residual along the run (IDAS's Newton error on top of x's error)
    assert tol_units(r["m.z"], c * r["m.x"], RTOL, ATOL) <= 5


def test_consistent_z_nonlinear():
    # 0 = z^3 + z - x has the unique real root z = 1 at x = 2
    x, z = sym("n", "x"), sym("n", "z")
    dae = assemble([Block("n", x={"x": x}, z={"z": z}, ode={"x": ca.MX(0)},
                          alg={"r": z**3 + z - x}, values={"x": 2.0, "z": 5.0})])
    zc = consistent_z(dae, [2.0], [], [])
    assert abs(zc[0] - 1.0) <= 1e-12


def test_parameter_switch_keeps_states_continuous():
    # dx/dt = -z, 0 = z - c x with c = 3 -> 0.5 at ts = 0.5 (not on the grid):
    # x(t) = x0 exp(-3 t) before, x(ts) exp(-0.5 (t - ts)) after; z jumps with c.
    c1, c2, ts, x0 = 3.0, 0.5, 0.5, 2.0
    dae = assemble([_algebraic_block(c1)])
    t = np.linspace(0.0, 2.0, 11)
    r = simulate(dae, t, switches=[Switch(ts, {"m.c": c2})], rtol=RTOL, atol=ATOL)
    assert np.any(np.isclose(r.t, ts)) and len(r.t) == 12           # switch time added
    xs = x0 * np.exp(-c1 * ts)
    ref_x = np.where(r.t <= ts, x0 * np.exp(-c1 * r.t), xs * np.exp(-c2 * (r.t - ts)))
    assert tol_units(r["m.x"], ref_x, RTOL, ATOL) <= 5
    i = int(np.argmin(abs(r.t - ts)))                              # values at ts are post-switch
    assert abs(r["m.z"][i] - c2 * r["m.x"][i]) <= 1e-10
    after = r.t > ts
    assert tol_units(r["m.z"][after], c2 * ref_x[after], RTOL, ATOL) <= 5
    np.testing.assert_array_equal(r.p, [c1])                       # p in force at the start


def test_idas_failure_reports_the_time_reached():
    # dx/dt = x^2, x(0) = 1 -> x = 1/(1 - t) blows up at t = 1; ask for t = 2
    x = sym("b", "x")
    dae = assemble([Block("b", x={"x": x}, ode={"x": x**2}, values={"x": 1.0})], name="blowup")
    with pytest.raises(SolverError) as info:
        simulate(dae, np.linspace(0.0, 2.0, 5), rtol=1e-6, atol=1e-6)
    msg = str(info.value)
    assert "model 'blowup'" in msg and "IDA_" in msg
    m = re.search(r"failed on model 'blowup' at t = ([0-9.eE+-]+) s of a run to t = 2 s", msg)
    assert m, msg
    assert abs(float(m.group(1)) - 1.0) < 1e-3                     # where the solution blows up


def _input_algebraic_block():
    """dx/dt = -k z, 0 = z - u: z follows the input, jumping where a held input jumps."""
    x, z, u, k = sym("j", "x"), sym("j", "z"), sym("j", "u"), sym("j", "k")
    return Block("j", x={"x": x}, z={"z": z}, u={"u": u}, p={"k": k}, ode={"x": -k * z},
                 alg={"r": z - u}, values={"x": 1.0, "z": 0.0, "u": 0.0, "k": 1.0})


def test_held_input_jump_moves_the_algebraic_variable():
    dae = assemble([_input_algebraic_block()])
    t = np.array([0.0, 0.5, 1.0, 1.5, 2.0, 3.0])
    u = np.array([2.0, 2.0, -1.0, -1.0, 0.5, 4.0])
    r = simulate(dae, t, u={"j.u": u}, rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(r["j.z"], u, rtol=0, atol=1e-9)        # z = u at every sample
    ref = 1.0 - np.r_[0.0, np.cumsum(u[:-1] * np.diff(t))]            # x = x0 - int u dt
    assert tol_units(r["j.x"], ref, RTOL, ATOL) <= 5


def test_switch_between_user_grid_points_keeps_the_input_series():
    # input series on the user's grid; the switch time is inserted and takes the held value
    dae = assemble([_input_algebraic_block()])
    t = np.array([0.0, 1.0, 2.0, 3.0])
    u = np.array([1.0, 2.0, 3.0, 0.0])
    r = simulate(dae, t, u={"j.u": u}, switches=[Switch(1.5, {"j.k": 3.0})], rtol=RTOL, atol=ATOL)
    np.testing.assert_array_equal(r.t, [0.0, 1.0, 1.5, 2.0, 3.0])
    np.testing.assert_allclose(r["j.z"], [1.0, 2.0, 2.0, 3.0, 0.0], atol=1e-9)
    # k = 1 until 1.5, then 3: x = 1 - 1 - 2*0.5 - 3*(2*0.5) - 3*(3*1)
    ref = np.array([1.0, 0.0, -1.0, -4.0, -13.0])
    assert tol_units(r["j.x"], ref, RTOL, ATOL) <= 5


# -- outputs evaluated in blocks of times (simulate's output path) ---------------------------
def _output_block_model():
    """Outputs mixing states, algebraic variables, a vector parameter, an input and time."""
    x, z, u = sym("o", "x", 2), sym("o", "z"), sym("o", "u")
    k, t = sym("o", "k", 3), time()
    return assemble([Block("o", x={"x": x}, z={"z": z}, u={"u": u}, p={"k": k},
                           ode={"x": ca.vertcat(-x[0], -x[1])}, alg={"r": z - u},
                           out={"a": x[0] * z + k[0] * u + ca.sin(t),
                                "b": ca.vertcat(k[1] * x[1] ** 2, k[2] * t * x[0] - z)},
                           values={"x": [1.0, 1.0], "z": 0.0, "u": 0.0, "k": [1.0, 2.0, 3.0]})])


def test_an_output_block_computes_only_the_outputs_asked_for():
    # "cheap" is x, "twice" 2 x; "costly" a chain of 60 sin/cos: the graph of the cheap two must not carry
    # the chain, as MX (a model whose outputs cannot expand to SX) and in the block's Function
    # (indexing the whole output vector would keep every output's graph)
    from symmoor.simulate import _output_block, _selected_rows, output_rows
    x = sym("c", "x")
    chain = x
    for _ in range(30):
        chain = ca.sin(ca.cos(chain))
    dae = assemble([Block("c", x={"x": x}, ode={"x": -x},
                          out={"cheap": x, "costly": chain, "twice": 2 * x}, values={"x": 1.0})])
    s = dae.symbols()
    _, _, out = dae.f.call([s["x"], s["z"], s["p"], s["u"], s["t"]], True, False)

    def mx_instructions(names):
        return ca.Function("g", [s["x"]], [_selected_rows(dae, out, output_rows(dae, names))]).n_instructions()

    cheap = ["c.cheap", "c.twice"]
    assert mx_instructions(cheap) < 8 < 60 < mx_instructions(["c.cheap", "c.costly"])
    n_cheap = _output_block(dae, size=1, rows=output_rows(dae, cheap)).g.n_instructions()
    assert n_cheap < 8, n_cheap


@pytest.mark.parametrize("jit", [False, True])
def test_outputs_in_blocks_match_the_closed_form_at_random_states(jit):
    # evaluate_outputs fills blocks of `size` times (the last block padded) with one shared
    # parameter vector; rows must come back in order, each with its own x, z, u, t and the
    # parameters of THIS call (the block's buffers are reused between calls)
    from symmoor.interrupts import jit_options
    from symmoor.simulate import evaluate_outputs
    dae = _output_block_model()
    rng = np.random.default_rng(7)
    n = 23                                      # 3 blocks of 8 minus one: padding exercised
    X, Z, U, t = rng.normal(size=(n, 2)), rng.normal(size=(n, 1)), rng.normal(size=(n, 1)), \
        np.sort(rng.uniform(0.0, 50.0, n))
    opts = jit_options() if jit else None
    for k in ([1.0, 2.0, 3.0], [-0.5, 4.0, 0.25]):
        out = evaluate_outputs(dae, X, Z, np.array(k), U, t, opts, size=8)
        x0, x1, z, u = X[:, 0], X[:, 1], Z[:, 0], U[:, 0]
        ref = np.column_stack([x0 * z + k[0] * u + np.sin(t), k[1] * x1 ** 2,
                               k[2] * t * x0 - z])
        np.testing.assert_allclose(out, ref, rtol=1e-14, atol=1e-14)
    # fewer rows than a block, and one row
    np.testing.assert_allclose(evaluate_outputs(dae, X[:1], Z[:1], np.array(k), U[:1], t[:1],
                                                opts, size=8), ref[:1], rtol=1e-14, atol=1e-14)


def test_simulate_evaluates_only_the_outputs_asked_for():
    dae = _output_block_model()
    t = np.linspace(0.0, 2.0, 9)
    u = {"o.u": np.linspace(-1.0, 1.0, 9)}
    full = simulate(dae, t, u=u, rtol=RTOL, atol=ATOL, chunk_steps=3)
    part = simulate(dae, t, u=u, rtol=RTOL, atol=ATOL, chunk_steps=3, outputs=["o.b"])
    assert part.out.shape == (9, 2) and part.outputs == ("o.b",)
    np.testing.assert_array_equal(part["o.b"], full["o.b"])
    np.testing.assert_array_equal(part["o.x"], full["o.x"])          # states are all there
    # o.b = (k1 x1^2, k2 t x0 - z) with the defaults k = (1, 2, 3) and z = u
    x = full["o.x"]
    np.testing.assert_allclose(part["o.b"], np.column_stack([2.0 * x[:, 1] ** 2,
                                                             3.0 * t * x[:, 0] - u["o.u"]]),
                               rtol=1e-12, atol=1e-12)
    with pytest.raises(KeyError, match=r"output 'o\.a' was not evaluated"):
        part["o.a"]
    # the output evaluation is timed apart from the IDAS calls (both measured, neither zero)
    assert full.outputs_s > 0.0 and full.wall_s > 0.0
    with pytest.raises(ValueError, match=r"outputs: 'o\.nope' is not an output of model"):
        simulate(dae, t, outputs=["o.nope"])


def test_sundials_message_capture_holds_each_call_alone_and_a_forked_child_its_own(monkeypatch):
    """simulate reuses one temporary file per process and thread to capture what IDAS writes
    to file descriptor 2: a call returns only its own text, and a forked pool worker (which
    would share the parent's file offset) makes its own file."""
    import os
    import sys

    from symmoor.simulate import _c_stderr, _capture_file

    monkeypatch.setattr(sys, "stderr", sys.__stderr__)     # a real descriptor 2
    with _c_stderr() as a:
        os.write(2, b"At t = 12.5, mxstep steps taken before reaching tout.\n")
    with _c_stderr() as b:
        os.write(2, b"second\n")
    with _c_stderr() as c:
        pass
    assert a["text"] == "At t = 12.5, mxstep steps taken before reaching tout.\n"
    assert b["text"] == "second\n" and c["text"] == ""
    parent = _capture_file()
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:                                            # the child: report and leave
        try:
            with _c_stderr() as d:
                os.write(2, b"child\n")
            ok = _capture_file() is not parent and d["text"] == "child\n"
            os.write(w, b"1" if ok else b"0")
        finally:
            os._exit(0)
    os.close(w)
    got = os.read(r, 1)
    os.waitpid(pid, 0)
    os.close(r)
    assert got == b"1"
    assert _capture_file() is parent
