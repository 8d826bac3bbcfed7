"""Sweep throughput: runs per minute sequential vs the local process pool vs a
Dask LocalCluster, the per-run overhead beyond the integration, and a 64-run sweep of 3-h
storms timed end to end.

Run from the repository root (the machine is shared: nice it)::

    nice /work/venv/bin/python benchmarks/sweep.py                 # full (about an hour)
    nice /work/venv/bin/python benchmarks/sweep.py --quick         # 300 s runs, no big sweep

What is measured (the last printed line is one JSON object of the figures):

* ``compile_s``: building the paper spar's model and JIT-compiling its chunk integrator in
  this process (paid once; the pool's forked workers inherit it, each Dask worker pays it
  once at its first job, ``dask_warmup_s``).
* ``runs_per_min_sequential``: ``--runs`` jobs (SLS, intact, seeds x 2 headings: each seed's
  forcing tables are computed once per worker and reused by its second heading, as in a
  sweep) one after the other in this process with the compiled model.
* ``runs_per_min_pool``: ``--runs`` other jobs on :func:`symmoor.sweep.run_sweep`'s default
  executor, a forked process pool of ``--workers`` processes, timed from the call (pool start
  included) to the last result.
* ``runs_per_min_dask``: ``--runs`` other jobs on a Dask ``LocalCluster`` of ``--workers``
  single-threaded workers, after one warm-up job per worker (cluster start and compilation
  reported apart as ``dask_start_s`` and ``dask_warmup_s``).
* ``speedup_pool``, ``speedup_dask``: those rates over the sequential rate (goal >= 1.8 on
  2 workers). On a machine that other work shares they measure the share of the cores the
  workers got, not the parallel efficiency: ``load_average_start``/``_end`` and the per-run
  wall and CPU times (``run_wall_s_*``, ``run_cpu_s_*``) tell whether the cores were free.
* ``overhead_fraction``: mean over the sequential jobs of (job wall time - IDAS integration
  time) / job wall time: forcing tables of the seed and sea state, parameters, outputs,
  statistics (goal <= 0.10 for 3-h runs once compiled). A worker keeps the forcing tables
  of its last seeds (``symmoor.sweep._TABLES``), so the second heading of a seed reuses
  them: ``overhead_fraction_fresh_tables`` / ``_reused_tables`` split the mean by that
  (``tables_reused_runs`` of the jobs reused), ``tables_fraction`` and
  ``outputs_and_rest_fraction`` (outputs, statistics, chunk bookkeeping) split the overhead,
  and ``outputs_fraction`` (the model outputs at the output times, ``SimResult.outputs_s``)
  with ``bookkeeping_fraction`` (everything else: job set-up, parameters and forcing windows,
  argument copies, statistics, the record) split the second part again.
  The integration time is the IDAS calls alone (``SimResult.wall_s``: the time inside the
  integrator's buffer trigger; argument copies, message capture and outputs are overhead).
* ``overhead_fraction_example_mix``: the same per-run fractions weighted as in the shipped
  example sweep ``kim2010_sweep.toml``, where a run computes fresh tables only for the first
  run of each table set (:func:`symmoor.sweep.tables_key`: seed and sea state; headings and
  damaged conditions share them): ``example_table_sets`` of ``example_runs`` runs fresh
  (``f * fresh + (1 - f) * reused``, ``f`` = sets / runs, one worker holding each set; an
  added figure, ``overhead_fraction`` keeps its definition).
* ``cpu_per_run_ratio_pool`` / ``_dask``: CPU seconds per run in the workers over those in
  this process (about 1 when nothing oversubscribes the cores, whatever the load).
* ``big_sweep_*``: ``symmoor sweep`` on the shipped example ``kim2010_sweep.toml`` (8 seeds x
  4 headings x intact / line 9 broken = 64 three-hour runs) on the default executor, end to
  end (model build, compile, runs, design checks and figures), in a fresh folder.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import Executor, Future
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from symmoor.sweep import (_model_for, _warm, dask_executor, load_sweep,  # noqa: E402
                           make_jobs, run_sweep, single_thread_blas, tables_key)


class Inline(Executor):
    """Runs each job in this process, one after the other."""

    def submit(self, fn, *args, **kwargs):
        f = Future()
        f.set_result(fn(*args, **kwargs))
        return f


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="300 s runs, 4 per executor, no big sweep")
    ap.add_argument("--duration", type=float, default=None, help="run length [s] (default 10800)")
    ap.add_argument("--runs", type=int, default=None, help="jobs per executor (default 32: 16 seeds x 2 headings)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--no-big", action="store_true", help="skip the 64-run example sweep")
    args = ap.parse_args()
    duration = args.duration or (300.0 if args.quick else 10800.0)
    # seeds x 2 headings with as many seeds per executor as a multiple of the workers, so that
    # each executor computes the same number of forcing-table sets (a worker keeps its tables)
    n = args.runs or (4 if args.quick else 32)
    big = not (args.no_big or args.quick)
    single_thread_blas()
    settings = {"duration": duration, "transient": min(1200.0, duration / 3), "jit": True}
    # disjoint job sets (different seeds, two headings), so that no executor reuses a table
    pool_of = lambda k: make_jobs(None, seeds=range(100 * k + 1, 100 * k + 1 + n // 2 + n % 2),  # noqa: E731
                                  headings=[180.0, 200.0], **settings)[:n]
    out: dict = {"duration_s": duration, "runs_per_executor": n, "workers": args.workers,
                 "cpu_count": os.cpu_count(), "load_average_start": os.getloadavg()[0]}

    def per_run(recs, key):
        return [round(r[key] if key == "wall_s" else r["timing"][key], 2) for r in recs]

    tic = time.perf_counter()
    _warm(pool_of(0)[0])
    out["compile_s"] = time.perf_counter() - tic
    sm = _model_for(pool_of(0)[0])
    print(f"model built and compiled in {out['compile_s']:.1f} s (build {sm.build_s:.1f} s)", flush=True)

    jobs = pool_of(1)
    tic = time.perf_counter()
    recs = run_sweep(jobs, Inline())
    seq = time.perf_counter() - tic
    assert all(r["status"] == "ok" for r in recs), [r["error"] for r in recs]
    out["runs_per_min_sequential"] = 60.0 * n / seq
    fr = [(r["wall_s"] - r["integration_s"]) / r["wall_s"] for r in recs]
    out["overhead_fraction"] = sum(fr) / len(fr)
    # where it goes: the seed's forcing tables, and (inside StormModel.run) the model outputs
    # at every output time (simulate evaluates them after each chunk) and the statistics
    tm = [r["timing"] for r in recs]
    out["tables_fraction"] = sum(t["tables_s"] / r["wall_s"] for t, r in zip(tm, recs)) / n
    out["outputs_and_rest_fraction"] = sum((t["run_s"] - t["integration_s"]) / r["wall_s"]
                                           for t, r in zip(tm, recs)) / n
    # the split of that: the model outputs at the output times (line tensions, forces and
    # table-range flags: what the run is for), and the rest (the sweep's own bookkeeping:
    # job set-up, parameters and forcing windows, argument copies, statistics, the record)
    out["outputs_fraction"] = sum(t["outputs_s"] / r["wall_s"] for t, r in zip(tm, recs)) / n
    out["bookkeeping_fraction"] = sum((r["wall_s"] - t["integration_s"] - t["outputs_s"]
                                       - t["tables_s"]) / r["wall_s"] for t, r in zip(tm, recs)) / n
    out["run_outputs_s_sequential"] = [round(t["outputs_s"], 3) for t in tm]
    # a worker keeps the forcing tables of the last seeds: the runs of a seed at its second
    # heading reuse them (as the runs of one seed at other headings/conditions of a sweep do)
    reused = [t["tables_reused"] for t in tm]
    out["tables_reused_runs"] = sum(reused)
    for flag, key in ((False, "overhead_fraction_fresh_tables"), (True, "overhead_fraction_reused_tables")):
        f = [x for x, u in zip(fr, reused) if u == flag]
        out[key] = sum(f) / len(f) if f else None
    ex_jobs = load_sweep(ROOT / "symmoor" / "cases" / "kim2010_sweep.toml").jobs
    sets = len({tables_key(j) for j in ex_jobs})
    out["example_runs"], out["example_table_sets"] = len(ex_jobs), sets
    if out["overhead_fraction_fresh_tables"] is not None and out["overhead_fraction_reused_tables"] is not None:
        f = sets / len(ex_jobs)
        out["overhead_fraction_example_mix"] = (f * out["overhead_fraction_fresh_tables"]
                                                + (1 - f) * out["overhead_fraction_reused_tables"])
    out["run_wall_s_sequential"] = per_run(recs, "wall_s")
    out["run_cpu_s_sequential"] = per_run(recs, "cpu_s")
    out["integration_s_sequential"] = [round(r["integration_s"], 2) for r in recs]
    print(f"sequential: {n} runs in {seq:.1f} s = {out['runs_per_min_sequential']:.2f} runs/min; "
          f"overhead {100 * out['overhead_fraction']:.1f} % of a run (forcing tables "
          f"{100 * out['tables_fraction']:.1f} %, model outputs {100 * out['outputs_fraction']:.1f} %, "
          f"bookkeeping {100 * out['bookkeeping_fraction']:.1f} %); {out['tables_reused_runs']} of {n} runs "
          f"reused their seed's tables", flush=True)

    jobs = pool_of(2)
    tic = time.perf_counter()
    recs = run_sweep(jobs, None, workers=args.workers)
    pool = time.perf_counter() - tic
    assert all(r["status"] == "ok" for r in recs), [r["error"] for r in recs]
    out["runs_per_min_pool"] = 60.0 * n / pool
    out["run_wall_s_pool"], out["run_cpu_s_pool"] = per_run(recs, "wall_s"), per_run(recs, "cpu_s")
    out["speedup_pool"] = out["runs_per_min_pool"] / out["runs_per_min_sequential"]
    # CPU seconds per run in the workers over those in this process: ~1 when the workers do
    # the same work (no thread oversubscription), whatever share of the cores they got
    out["cpu_per_run_ratio_pool"] = sum(out["run_cpu_s_pool"]) / sum(out["run_cpu_s_sequential"])
    print(f"process pool ({args.workers}): {n} runs in {pool:.1f} s = "
          f"{out['runs_per_min_pool']:.2f} runs/min, x{out['speedup_pool']:.2f}", flush=True)

    tic = time.perf_counter()
    ex, close = dask_executor("local", args.workers)
    out["dask_start_s"] = time.perf_counter() - tic
    try:
        tic = time.perf_counter()
        ex._client.run(_warm, pool_of(3)[0])              # build + compile on every worker
        out["dask_warmup_s"] = time.perf_counter() - tic
        jobs = pool_of(4)
        tic = time.perf_counter()
        recs = run_sweep(jobs, ex)
        dask = time.perf_counter() - tic
    finally:
        close()
    assert all(r["status"] == "ok" for r in recs), [r["error"] for r in recs]
    out["runs_per_min_dask"] = 60.0 * n / dask
    out["run_wall_s_dask"], out["run_cpu_s_dask"] = per_run(recs, "wall_s"), per_run(recs, "cpu_s")
    out["speedup_dask"] = out["runs_per_min_dask"] / out["runs_per_min_sequential"]
    out["cpu_per_run_ratio_dask"] = sum(out["run_cpu_s_dask"]) / sum(out["run_cpu_s_sequential"])
    print(f"Dask LocalCluster ({args.workers}): start {out['dask_start_s']:.1f} s, warm-up "
          f"{out['dask_warmup_s']:.1f} s; {n} runs in {dask:.1f} s = "
          f"{out['runs_per_min_dask']:.2f} runs/min, x{out['speedup_dask']:.2f}", flush=True)

    if big:
        d = Path(tempfile.mkdtemp(prefix="symmoor-sweep-bench-"))
        try:
            cmd = [sys.executable, "-m", "symmoor", "sweep", "kim2010_sweep.toml", "--out",
                   str(d / "out"), "--workers", str(args.workers)]
            tic = time.perf_counter()
            p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
            wall = time.perf_counter() - tic
            print(p.stdout.strip(), flush=True)
            if p.returncode:
                print(p.stderr[-3000:], file=sys.stderr)
            lines = (d / "out" / "runs.csv").read_text().splitlines()[1:]
            ok = sum(",ok," in ln for ln in lines)
            out.update(big_sweep_runs=len(lines), big_sweep_ok=ok, big_sweep_wall_s=wall,
                       big_sweep_runs_per_min=60.0 * len(lines) / wall,
                       big_sweep_exit_code=p.returncode,
                       big_sweep_design=json.loads((d / "out" / "design.json").read_text())["governing"])
            print(f"example sweep: {len(lines)} runs ({ok} ok) of 3 h in {wall / 60:.1f} min "
                  f"= {out['big_sweep_runs_per_min']:.2f} runs/min end to end", flush=True)
        finally:
            shutil.rmtree(d, ignore_errors=True)
    out["load_average_end"] = os.getloadavg()[0]
    print(json.dumps({k: (round(v, 4) if isinstance(v, float) else v) for k, v in out.items()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
