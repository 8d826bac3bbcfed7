"""Time equilibrium + linearisation + eigen-analysis on the SDOF mass-SLS model.

Prints the first call (which builds the CasADi Functions of the model's Linearizer) and the
median of repeated calls (Functions built once, evaluated many times). Last line: one JSON
object with ``equilibrium_s``, ``linearize_s``, ``eigen_s``, ``total_s`` (medians per call)
and ``first_call_s``, ``model_build_s``, ``repeats``.

Run from the repository root: ``PYTHONPATH=. python benchmarks/linear.py`` (or after
``pip install -e .``).
"""

import json
import statistics
import time

import numpy as np

import symmoor as sm
from symmoor.linear import equilibrium, linearize, modes
from symmoor.sdof import sdof_sls_model


def main(repeats: int = 200) -> dict:
    mat = sm.SLS(E0A=30e5, AE_inf=13e5, tau=120.0)
    mass = float(mat.storage_stiffness(120.0)) * (120.0 / (2 * np.pi)) ** 2   # Eq 14, T_N = 120 s
    tic = time.perf_counter()
    dae = sdof_sls_model(mass, mat)
    model_build = time.perf_counter() - tic

    tic = time.perf_counter()
    table = modes(linearize(dae, equilibrium(dae)))
    first = time.perf_counter() - tic

    te, tl, tm, tt = [], [], [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        op = equilibrium(dae)
        t1 = time.perf_counter()
        lm = linearize(dae, op)
        t2 = time.perf_counter()
        table = modes(lm)
        t3 = time.perf_counter()
        te.append(t1 - t0)
        tl.append(t2 - t1)
        tm.append(t3 - t2)
        tt.append(t3 - t0)
    fig = {"equilibrium_s": statistics.median(te), "linearize_s": statistics.median(tl),
           "eigen_s": statistics.median(tm), "total_s": statistics.median(tt),
           "first_call_s": first, "model_build_s": model_build, "repeats": repeats}
    print("SDOF mass on SLS spring (30/13 x 1e5 N/m, tau = 120 s, T_N = 120 s)")
    print(table.to_text())
    print(f"model build {model_build * 1e3:.2f} ms; first call (builds Functions) "
          f"{first * 1e3:.2f} ms")
    print(f"median of {repeats}: equilibrium {fig['equilibrium_s'] * 1e3:.3f} ms, "
          f"linearize {fig['linearize_s'] * 1e3:.3f} ms, eigen {fig['eigen_s'] * 1e3:.3f} ms, "
          f"total {fig['total_s'] * 1e3:.3f} ms")
    print(json.dumps(fig))
    return fig


if __name__ == "__main__":
    main()
