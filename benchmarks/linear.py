"""Time equilibrium + linearisation + eigen-analysis after the model is built.

Models: the paper case (the OMAE2010-20040 spar, SLS lines, 6 DOF, 21 states, forcing tables
of 60 s as parameters, mean-load equilibrium as in symmoor.spar_linear), the SDOF mass-SLS
model (30/13 x 1e5 N/m, tau = 120 s, m from Eq 14 for T_N = 120 s), and a synthetic stand-in
of the paper case's size (3 planar DOFs, 9 lines with 3-arm Wiechert ropes: 33 states, 10^3
extra parameters). Prints the first call (which builds the CasADi Functions of the model's
Linearizer) and the median of repeated calls. Last line: one JSON object with
``equilibrium_s``, ``linearize_s``, ``eigen_s``, ``total_s`` (paper case, medians per call,
after the model is built), ``first_call_s``, ``model_build_s``, ``repeats``, and the same
figures with ``sdof_`` and ``proxy_`` prefixes.

Run from the repository root: ``PYTHONPATH=. python benchmarks/linear.py`` (or after
``pip install -e .``).
"""

import json
import statistics
import time

import casadi as ca
import numpy as np

import symmoor as sm
from symmoor.dae import Block, assemble, sym
from symmoor.linear import equilibrium, linearize, modes
from symmoor.sdof import sdof_sls_model


def proxy_model() -> sm.Dae:
    """Stand-in of the paper case's size: 33 states, about 10^3 parameters."""
    mat = sm.Wiechert(AE_inf=1.3e6, arms=[(1e6, 12.0), (5e5, 120.0), (2e5, 1200.0)])
    dofs = ("surge", "sway", "yaw")
    q = {k: sym("hull", k) for k in dofs}
    v = {"v" + k: sym("hull", "v" + k) for k in dofs}
    extra = {f"c{i}": sym("hull", f"c{i}") for i in range(1000)}
    blocks, force = [], dict.fromkeys(dofs, 0)
    for i in range(9):
        a = np.deg2rad(55.0 + 40.0 * i)
        arm = (np.cos(a), np.sin(a), 10.0 * np.sin(a))
        strain = sum(c * q[k] for c, k in zip(arm, dofs)) / 1000.0
        rope = mat.block(f"line{i + 1}", signal=strain)
        blocks.append(rope)
        for c, k in zip(arm, dofs):
            force[k] = force[k] - c * rope.out["tension"] / 1000.0
    bias = 1e-12 * ca.sum1(ca.vertcat(*extra.values()))
    ode = {**{k: v["v" + k] for k in dofs},
           **{"v" + k: (force[k] - 1e4 * v["v" + k]) / 1e7 + bias for k in dofs}}
    values = dict.fromkeys([*q, *v, *extra], 0.0)
    blocks.append(Block("hull", x={**q, **v}, p=extra, ode=ode, out={"fx": force["surge"]},
                        values=values))
    return assemble(blocks, "proxy")


def time_calls(dae: sm.Dae, repeats: int, p=None):
    """First call and median per-call times [s] of equilibrium, linearize and modes."""
    tic = time.perf_counter()
    modes(linearize(dae, equilibrium(dae, p)))
    first = time.perf_counter() - tic
    te, tl, tm, tt = [], [], [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        op = equilibrium(dae, p)
        t1 = time.perf_counter()
        lm = linearize(dae, op)
        t2 = time.perf_counter()
        table = modes(lm)
        t3 = time.perf_counter()
        te.append(t1 - t0)
        tl.append(t2 - t1)
        tm.append(t3 - t2)
        tt.append(t3 - t0)
    med = statistics.median
    return table, {"equilibrium_s": med(te), "linearize_s": med(tl), "eigen_s": med(tm),
                   "total_s": med(tt), "first_call_s": first, "repeats": repeats}


def _line(label, f):
    return (f"{label}: first call {f['first_call_s'] * 1e3:.2f} ms; median of {f['repeats']}: "
            f"equilibrium {f['equilibrium_s'] * 1e3:.3f} ms, linearize "
            f"{f['linearize_s'] * 1e3:.3f} ms, eigen {f['eigen_s'] * 1e3:.3f} ms, "
            f"total {f['total_s'] * 1e3:.3f} ms")


def paper_case(repeats: int):
    """The OMAE2010-20040 spar with SLS lines: build, then time the linear analysis."""
    from symmoor.case import load_case
    from symmoor.model import build_parts, spar_model
    from symmoor.spar_linear import mean_load_parameters

    case = load_case()
    parts = build_parts(case, 60.0, window=None)
    tic = time.perf_counter()
    dae = spar_model(case, "sls", parts=parts)
    build = time.perf_counter() - tic
    p = mean_load_parameters(dae, parts.forcing)
    table, fig = time_calls(dae, repeats, p)
    fig["model_build_s"] = build
    fig.update(nx=dae.size("x"), np=dae.size("p"))
    return table, fig


def main(repeats: int = 200) -> dict:
    ctable, cfig = paper_case(max(repeats // 10, 5))
    mat = sm.SLS(E0A=30e5, AE_inf=13e5, tau=120.0)
    mass = float(mat.storage_stiffness(120.0)) * (120.0 / (2 * np.pi)) ** 2   # Eq 14, T_N = 120 s
    tic = time.perf_counter()
    dae = sdof_sls_model(mass, mat)
    build = time.perf_counter() - tic
    table, fig = time_calls(dae, repeats)
    fig["model_build_s"] = build
    tic = time.perf_counter()
    proxy = proxy_model()
    pbuild = time.perf_counter() - tic
    _, pfig = time_calls(proxy, max(repeats // 4, 5))
    pfig["model_build_s"] = pbuild
    print("SDOF mass on SLS spring (30/13 x 1e5 N/m, tau = 120 s, T_N = 120 s)")
    print(table.to_text())
    print(f"SDOF model build {build * 1e3:.2f} ms")
    print(_line("SDOF", fig))
    print(f"proxy (nx = {proxy.size('x')}, np = {proxy.size('p')}) model build "
          f"{pbuild * 1e3:.1f} ms")
    print(_line("proxy", pfig))
    print(f"paper case (spar, sls lines; nx = {cfig['nx']}, np = {cfig['np']}) model build "
          f"{cfig['model_build_s'] * 1e3:.1f} ms")
    print(ctable.to_text())
    print(_line("paper case", cfig))
    out = dict(cfig)
    out.update({f"sdof_{k}": val for k, val in fig.items()})
    out.update({f"proxy_{k}": val for k, val in pfig.items()})
    out.update(proxy_nx=proxy.size("x"), proxy_np=proxy.size("p"))
    print(json.dumps(out))
    return out


if __name__ == "__main__":
    main()
