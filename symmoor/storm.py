"""Storm runs of a case: rope models x seeds x line breaks, statistics and the results folder.

The model of each rope type is built once (one CasADi graph, one integrator per chunk shape);
seeds change only parameter values, and a line break switches the line's ``intact``
parameter between integrator calls (docs/architecture.md, docs/mooring.md).
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
import signal
import time as _t
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import casadi
import numpy as np

from .case import Case
from .claims import break_rows, checks, with_scatter
from .dae import Dae
from .display import case_units
from .display import units as unit_system
from .errors import CaseError, RunFailures, SolverError, SymmoorError
from .interrupts import check, jit_options
from .kinematics import DOFS
from .linear import OperatingPoint
from .linestats import (force_surge, governing_line, is_paper_case, line_statistics, motion_statistics,
                        peaks_after_break)
from .model import (FORCING_MARGIN, SparParts, build_parts, chunk_span, chunk_steps, dual_mean_tensions,
                    mean_equilibrium, pose_of, rope_parameters, spar_equilibrium, spar_model)
from .plots.storm import storm_figures
from .report import write_report
from .results import atomic_folder, statistics, write_csv, write_json
from .settings import (PAPER_MODELS, ROPE_MODELS, Break, StormSettings,  # noqa: F401 (re-export)
                       check_settings, parse_break, parse_seeds, settings_from_table)
from .simulate import Switch, simulate
from .tables import TableRangeWarning
from .version import __version__

__all__ = ["ROPE_MODELS", "PAPER_MODELS", "Break", "StormSettings", "parse_break", "parse_seeds",
           "check_settings", "settings_from_table", "StormModel", "Run", "run_storm", "summarise",
           "write_results", "summary_keys", "time_domain_std"]

log = logging.getLogger(__name__)

ProgressFn = Callable[[str], None]


# ----------------------------------------------------------------------------------------------
# running
# ----------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Run:
    """One time-domain run: a rope model, a seed, the output series and solver figures.

    ``series`` maps output names to arrays over ``t``: ``surge`` ... ``yaw`` [m, rad],
    ``tension_1`` ... [N], ``mooring_fx`` [N] (mooring force on the hull along x) and the rope
    states ``T_relax_<line>_<k>`` [N] (``creep``: ``eps_v_<line>_<k>`` [-], the creep strains).
    """

    model: str
    seed: int
    t: np.ndarray
    series: dict
    wall_s: float
    steps: int
    rhs_evals: int
    outputs_s: float = 0.0

    def stats(self, transient: float) -> dict[str, dict[str, float]]:
        """Statistics per series after ``transient`` [s]."""

        return {k: statistics(v, self.t, transient) for k, v in self.series.items()
                if not k.startswith(("T_relax", "eps_v"))}


def _jit_options(flags: str = "-O1") -> dict:
    """CasADi JIT options (docs/storm.md CasADi item 6): :func:`symmoor.interrupts.jit_options`."""
    return jit_options(flags)


#: IDAS steps allowed per output interval (a normal run takes ~5; a run that needs thousands
#: has lost its way, e.g. a fairlead left its table, and fails soon with TOO_MUCH_WORK)
MAX_STEPS = 5000


@dataclass
class StormModel:
    """The built model of a case, shared by every rope model, seed and break of a study."""

    case: Case
    settings: StormSettings
    parts: SparParts
    dae: Dae
    options: dict = field(default_factory=dict)
    build_s: float = 0.0
    creep_dae: Dae | None = None
    _mean: dict = field(default_factory=dict, repr=False)
    failed: list = field(default_factory=list)

    def dae_for(self, model: str):
        """The graph that runs ``model``: the ``general`` spar model, or the ``creep`` one."""
        return self.creep_dae if model == "creep" else self.dae

    @classmethod
    def build(cls, case, settings: StormSettings) -> StormModel:
        """Tables, forcing windows and the ``general`` spar model for runs of ``settings``."""


        check_settings(settings, len(case.mooring.lines))
        case.check_models(settings.models, "the models")
        tic = _t.perf_counter()
        parts = build_parts(case, settings.duration,
                            window=chunk_span(settings.jit) + FORCING_MARGIN)
        dae = spar_model(case, "general", parts=parts)
        creep = spar_model(case, "creep", parts=parts) if "creep" in settings.models else None
        opts = _jit_options() if settings.jit else {}
        return cls(case, settings, parts, dae, opts, _t.perf_counter() - tic, creep)

    def simulation_arguments(self, model: str, seed: int, overrides: dict | None = None,
                             windows=None, x0: dict | None = None) -> dict:
        """Keyword arguments of :func:`symmoor.simulate.simulate` for one run (``dae`` aside):
        ``t``, ``p`` (a mapping), ``switches``, ``rtol``, ``atol``, ``options``, ``chunk_steps``,
        ``windows``. ``overrides`` updates the rope model's parameters (see :meth:`run`);
        ``windows`` replaces the forcing windows of the case's sea state and ``seed``."""

        s = self.settings
        t = np.arange(0.0, s.duration + 0.5 * s.dt_out, s.dt_out)
        t = t[t <= s.duration + 1e-9]
        dae = self.dae_for(model)
        p = self.rope_parameters(model)
        for name, val in (overrides or {}).items():
            if name not in dae.names["p"]:
                raise CaseError(f"override {name!r} is not a parameter of model {dae.name!r}")
            p[name] = np.atleast_1d(np.asarray(val, float))
        switches = []
        for b in s.breaks:
            if b.time <= 0.0:
                p[f"line{b.line}.intact"] = np.array([0.0])
            else:
                switches.append(Switch(b.time, {f"line{b.line}.intact": 0.0}))
        out = {"t": t, "p": p, "switches": switches, "rtol": s.rtol, "atol": s.atol,
               "options": {"max_num_steps": MAX_STEPS, **self.options},
               "chunk_steps": chunk_steps(self.parts, s.dt_out),
               "windows": windows or self.parts.forcing.windows(seed)}
        if x0 is not None:
            out["x0"] = dict(x0)
        elif model == "dual":
            # the dual model linearises the lines about the a-priori mean offset: start the hull
            # there (at rest), so that the run has no start-up swing from zero offset
            out["x0"] = self.dual_start()
        return out

    def mean_equilibrium(self, p: dict | None = None, env=None) -> OperatingPoint:
        """The a-priori mean position of the dual model (:func:`symmoor.model.mean_equilibrium`)
        on this model's ``general`` graph, solved once per ``(p, env)``: ``p`` the hull's
        metocean parameter values and ``env`` the environment of the mean drift of a sweep job
        (default the case's)."""
        key = repr((sorted((k, np.asarray(v).tolist()) for k, v in (p or {}).items()), env))
        op = self._mean.get(key)
        if op is None:
            op = self._mean[key] = mean_equilibrium(self.parts, dae=self.dae, p=p, env=env)
        return op

    def dual_start(self, p: dict | None = None, env=None) -> dict:
        """Initial hull state of the dual model: at rest at the a-priori mean position
        (:meth:`mean_equilibrium` of ``p`` and ``env``)."""
        q = pose_of(self.mean_equilibrium(p, env))
        return {f"hull.{d}": float(q[DOFS.index(d)]) for d in DOFS if f"hull.{d}" in self.dae.names["x"]}

    def rope_parameters(self, model: str) -> dict[str, np.ndarray]:
        """Parameter values that make :meth:`dae_for` ``(model)`` run ``model`` in the case's
        environment: :func:`symmoor.model.rope_parameters` (:meth:`dual_parameters` for the
        dual model); none for the creep graph."""
        if model == "creep":
            return {}
        return self.dual_parameters() if model == "dual" else rope_parameters(self.case, self.parts, model)

    def dual_parameters(self, p: dict | None = None, env=None) -> dict[str, np.ndarray]:
        """:func:`symmoor.model.rope_parameters` of the dual model, its mean tensions at
        :meth:`mean_equilibrium` of ``p`` and ``env``."""
        T_bar = dual_mean_tensions(self.parts, self.mean_equilibrium(p, env))
        return rope_parameters(self.case, self.parts, "dual", T_bar)

    def run(self, model: str, seed: int, progress: ProgressFn | None = None,
            overrides: dict | None = None, windows=None, x0: dict | None = None) -> Run:
        """One run of rope model ``model`` on realisation ``seed`` with the settings' breaks.

        ``overrides``: ``{parameter name: value}`` applied on top of
        :func:`symmoor.model.rope_parameters` (e.g. ``{"line1.tau": [90.0, 120.0, 120.0]}``,
        the ``general`` graph's relaxation times, one per arm [s], or the hull's metocean
        parameters ``hull.wave_heading`` ...); unknown names raise
        :class:`~symmoor.errors.CaseError`. ``windows``: forcing windows of another sea state
        (:meth:`symmoor.forcing.Forcing.windows`, as :mod:`symmoor.sweep` passes them).
        """

        s = self.settings
        args = self.simulation_arguments(model, seed, overrides, windows, x0)
        last = [0.0]

        def tick(tt: float) -> None:
            if progress is not None and (tt - last[0] >= s.duration / 10 or tt >= s.duration):
                last[0] = tt
                progress(f"  {model:>8s} seed {seed}: t = {tt:7.0f} s of {s.duration:.0f} s")

        try:
            r = self._simulate(model, args, tick)
        except SolverError as err:
            raise self.explain(err, model, seed) from None
        _check_table_range(r, self.parts.n_lines, model, seed)
        return Run(model, int(seed), r.t, _series(r, self.parts.n_lines), r.wall_s,
                   int(r.stats.get("nsteps", 0)), int(r.stats.get("nfevals", 0)), r.outputs_s)

    def run_outputs(self, model: str) -> list[str]:
        """The model outputs a :class:`Run` needs (line tension, force, table-range flags;
        the hull series are states): :meth:`run` evaluates only these."""
        names = self.dae_for(model).names["out"]
        return [n for n in names if n.startswith("line") and
                n.rsplit(".", 1)[-1] in ("tension", "force", "range_ok", "range_margin")]

    def _simulate(self, model: str, args: dict, tick):
        args = {"outputs": self.run_outputs(model), **args}
        try:
            return simulate(self.dae_for(model), progress=tick, **args)
        except RuntimeError as err:
            if not self.options.get("jit") or isinstance(err, SymmoorError):
                raise
            check()                 # an interrupted compile is not a reason to run interpreted
            # the C compiler failed: carry on interpreted (same results, slower)
            log.warning("JIT compilation failed (%s); running the model interpreted",
                        str(err).strip().splitlines()[-1][:200])
            self.options = {}
            return simulate(self.dae_for(model), progress=tick,
                            **{**args, "options": {"max_num_steps": MAX_STEPS}})

    def failure_cause(self, partial) -> str:
        """The likely cause of a failed run in words, from its trajectory up to the last good
        output (``partial``, a :class:`~symmoor.simulate.SimResult`): a fairlead that left or
        reached the edge of its line's table, or a roll/pitch angle beyond 15 deg; ``""`` if
        neither."""
        if partial is None or len(partial.t) == 0:
            return ""
        t = partial.t
        pose_at = lambda k: np.array([float(np.ravel(partial[f"hull.{d}"])[k])  # noqa: E731
                                      for d in DOFS])
        lines = self.case.mooring.lines
        worst = None
        for i in range(1, len(lines) + 1):
            try:
                margin = np.ravel(partial[f"line{i}.range_margin"])
            except KeyError:
                continue
            k = int(np.flatnonzero(margin < 0)[0]) if np.any(margin < 0) else len(t) - 1
            if worst is None or margin[k] < worst[0]:
                worst = (float(margin[k]), i, k)
        m, i, k = worst if worst is not None else (1.0, 1, len(t) - 1)
        tab = self.parts.tables[i - 1]
        r, h = self.case.mooring.span(lines[i - 1], pose_at(k))
        where = (f"horizontal span {r:,.1f} m, table {tab.r[0]:,.1f}-{tab.r[-1]:,.1f} m; "
                 f"fairlead height {h:,.1f} m, table {tab.h[0]:,.1f}-{tab.h[-1]:,.1f} m")
        if m < 0:
            return (f"line {i}'s fairlead left its table at t = {t[k]:.1f} s ({where}); widen "
                    f"the tables (symmoor.tables.build_tables r_margin/h_margin)")
        if m < 0.02:
            return (f"line {i}'s fairlead reached the edge of its table at t = {t[k]:.1f} s "
                    f"({where}); widen the tables (symmoor.tables.build_tables r_margin/h_margin)")
        pose = pose_at(len(t) - 1)
        big = [(d, np.degrees(pose[j])) for j, d in ((3, "roll"), (4, "pitch"))
               if abs(np.degrees(pose[j])) > 15.0]
        if big:
            return (", ".join(f"{d} {a:.0f} deg" for d, a in big) + f" at t = {t[-1]:.1f} s "
                    f"(beyond the small-angle range of the hull model; check the hull's GM "
                    f"and the loads)")
        return ""

    def explain(self, err: SolverError, model: str, seed: int) -> SolverError:
        """``err`` restated with the rope model, the seed and :meth:`failure_cause`; the new
        error carries ``model``, ``seed``, ``t_reached`` [s] and ``cause``."""
        partial = err.partial
        cause = self.failure_cause(partial)
        last = f"last good output t = {partial.t[-1]:g} s" if partial is not None and len(partial.t) \
            else "no output"
        msg = (f"rope model {model!r}, seed {seed}: {err}; "
               + (f"likely cause: {cause}" if cause else
                  f"no table exit or large angle at the {last}"))
        e = SolverError(msg)
        e.model, e.seed, e.cause = model, int(seed), cause
        e.t_reached = err.t_reached
        return e


def _check_table_range(r, n_lines: int, model: str, seed: int) -> None:
    """Warn (TableRangeWarning) when a fairlead left its line's table, where a B-spline gives 0."""


    for i in range(1, n_lines + 1):
        bad = np.asarray(r[f"line{i}.range_ok"]) < 0.5
        if bad.any() and np.any(np.asarray(r[f"line{i}.tension"])[bad] != 0.0):
            warnings.warn(f"{model} seed {seed}: line {i}'s fairlead left its offset-tension "
                          f"table at t = {r.t[bad][0]:g} s ({int(bad.sum())} output samples); "
                          f"widen the table (tables.build_tables r_margin/h_margin)",
                          TableRangeWarning, stacklevel=2)


def _series(r, n_lines: int) -> dict:
    out = {d: r[f"hull.{d}"] for d in DOFS}
    fx = 0.0
    for i in range(1, n_lines + 1):
        out[f"tension_{i}"] = r[f"line{i}.tension"]
        fx = fx + r[f"line{i}.force"][:, 0]
    out["mooring_fx"] = fx
    state = "eps_v" if "line1.eps_v" in r.dae.names["x"] else "T_relax"
    for i in range(1, n_lines + 1):
        st = np.atleast_2d(r[f"line{i}.{state}"].T).T
        for k in range(st.shape[1]):
            out[f"{state}_{i}_{k + 1}"] = st[:, k]
    return out


def _failure(err: SolverError, model: str, seed: int) -> dict:
    return {"model": model, "seed": int(seed), "t_reached": err.t_reached,
            "message": str(err)}


def _run_one(sm: StormModel, model: str, seed: int, progress):
    """``Run`` or, when IDAS fails, the failure record (``_failure``)."""
    try:
        return sm.run(model, seed, progress)
    except SolverError as err:
        if progress:
            progress(f"  {model:>8s} seed {seed}: FAILED: {err}")
        return _failure(err, model, seed)


def run_storm(case, settings: StormSettings, progress: ProgressFn | None = None,
              model: StormModel | None = None, *, keep_going: bool = False
              ) -> tuple[StormModel, list[Run]]:
    """Every (rope model, seed) run of ``settings``; parallel over ``settings.workers`` processes.

    The model is built and compiled once in this process (a first short run), then the runs
    are forked so that workers reuse the compiled code. A run whose solver fails does not stop
    the others: its record ``{"model", "seed", "t_reached", "message"}`` goes to the returned
    model's ``failed`` list. Then, unless ``keep_going``, :class:`~symmoor.errors.RunFailures`
    is raised (its ``runs`` hold the finished runs); with ``keep_going`` the finished runs are
    returned and :func:`write_results` marks the summary ``"complete": false``.
    """
    sm = model or StormModel.build(case, settings)
    sm.failed = []
    jobs = [(m, s) for s in settings.seeds for m in settings.models]
    if progress:
        progress(f"{len(jobs)} run(s) of {settings.duration:.0f} s: models {', '.join(settings.models)}; "
                 f"seeds {', '.join(map(str, settings.seeds))}"
                 + (f"; breaks {', '.join(b.label() for b in settings.breaks)}" if settings.breaks else ""))
    workers = min(settings.workers, len(jobs))
    if workers <= 1 or len(jobs) == 1:
        results = [_run_one(sm, m, s, progress) for m, s in jobs]
    else:
        if "dual" in settings.models:
            sm.dual_start()                     # solved once here, inherited by the workers
        first = _run_one(sm, *jobs[0], progress)    # compiles here; children inherit it
        global _FORKED
        _FORKED = (sm, progress)
        ctx = mp.get_context("fork")
        try:
            with ctx.Pool(workers, initializer=_worker_init) as pool:
                rest = pool.map(_worker_run, jobs[1:], chunksize=1)
        finally:
            _FORKED = None
        results = [first, *rest]
    runs = [r for r in results if isinstance(r, Run)]
    sm.failed = [r for r in results if not isinstance(r, Run)]
    if sm.failed and not keep_going:
        raise RunFailures(failure_message(sm.failed, len(jobs)), sm.failed, runs=runs)
    return sm, runs


def failure_message(failed: Sequence[dict], n_jobs: int) -> str:
    """One line: how many runs failed and the first failure's message."""
    which = ", ".join(f"{f['model']} seed {f['seed']}" for f in failed)
    return f"{len(failed)} of {n_jobs} run(s) failed ({which}): {failed[0]['message']}"


_FORKED: tuple[StormModel, ProgressFn | None] | None = None


def _worker_init() -> None:
    os.environ["OPENBLAS_NUM_THREADS"] = "1"
    signal.signal(signal.SIGINT, signal.SIG_IGN)    # Ctrl-C: the parent stops the pool
    signal.signal(signal.SIGTERM, signal.SIG_DFL)   # pool.terminate() ends workers quietly


def _worker_run(job):
    sm, progress = _FORKED
    return _run_one(sm, job[0], job[1], progress)


def run_intact(sm: StormModel, progress: ProgressFn | None = None) -> list[Run]:
    """The runs of ``sm``'s settings without their line breaks (same model, seeds, forcing)."""
    s = replace(sm.settings, breaks=())
    smi = replace(sm, settings=s)
    if progress:
        progress("the same runs intact, for the intact-vs-broken comparison")
    return run_storm(sm.case, s, progress, model=smi)[1]


def run_removed(sm: StormModel, line: int, model: str, seed: int,
                progress: ProgressFn | None = None) -> Run:
    """One run of ``model`` on ``seed`` with line ``line`` missing from t = 0 (no other break)."""
    s = replace(sm.settings, breaks=(Break(line, 0.0),), models=(model,), seeds=(seed,))
    smr = replace(sm, settings=s)
    return smr.run(model, seed, progress)


# ----------------------------------------------------------------------------------------------
# results folder
# ----------------------------------------------------------------------------------------------
#: series written to summary.json statistics (SI): surge [m] and each line's tension [N]
def summary_keys(n_lines: int) -> list[str]:
    """Quantities with statistics in ``summary.json``: ``surge`` and ``tension_1..n``."""
    return ["surge"] + [f"tension_{i}" for i in range(1, n_lines + 1)]


def summarise(sm: StormModel, runs: Sequence[Run], failed: Sequence[dict] | None = None) -> dict:
    """The ``summary.json`` content: settings, per-model statistics (pooled over seeds) and
    per-seed statistics and solver figures; ``complete`` (no run failed) and ``failed``
    (default: the model's ``failed`` list from :func:`run_storm`)."""
    failed = list(sm.failed if failed is None else failed)


    s = sm.settings
    keys = summary_keys(sm.parts.n_lines) + ["sway", "heave", "roll", "pitch", "yaw", "mooring_fx"]
    models: dict = {}
    per_seed: dict = {}
    for m in s.models:
        rs = [r for r in runs if r.model == m]
        if not rs:                      # every run of this model failed (see "failed")
            continue
        pooled = {}
        for k in keys:
            vals = np.concatenate([r.series[k][r.t >= s.transient] for r in rs])
            pooled[k] = {"mean": float(vals.mean()), "std": float(vals.std()),
                         "min": float(vals.min()), "max": float(vals.max())}
            if len(rs) > 1:
                post = [r.series[k][r.t >= s.transient] for r in rs]
                pooled[k]["max_mean_over_seeds"] = float(np.mean([v.max() for v in post]))
                pooled[k]["min_mean_over_seeds"] = float(np.mean([v.min() for v in post]))
        models[m] = pooled
        per_seed[m] = {str(r.seed): r.stats(s.transient) for r in rs}
    case = sm.case
    present = [m for m in s.models if m in models]      # models with a finished run
    lines = {m: line_statistics(case, [r for r in runs if r.model == m], s.transient, s.breaks)
             for m in present}
    gov = {}
    for m, rows in lines.items():
        g = governing_line(rows)
        gov[m] = {k: g[k] for k in ("line", "name", "max", "max_over_MBL", "safety_factor")}
    motions = {m: motion_statistics(case, [r for r in runs if r.model == m], s.transient)
               for m in present}
    return {
        "software": {"symmoor": __version__, "casadi": casadi.__version__},
        "case": {"title": case.title, "source": case.source, "path": case.path},
        "settings": {**s.to_dict(), "units": "SI (m, rad, N, s)",
                     "statistics": f"over t >= {s.transient:g} s (transient discarded)"},
        "models": models,
        "lines": lines,
        "governing": gov,
        "motions": motions,
        "seeds": per_seed,
        "complete": not failed,
        "failed": [dict(f) for f in failed],
        "runs": [{"model": r.model, "seed": r.seed, "wall_s": r.wall_s, "steps": r.steps,
                  "rhs_evals": r.rhs_evals} for r in runs],
        "build_s": sm.build_s,
    }


def paper_checklist(sm: StormModel, runs: Sequence[Run], intact: Sequence[Run] | None = None,
                    removed: Run | None = None, units=None) -> list[dict]:
    """The paper's statements (:mod:`symmoor.claims`) on the intact runs (``runs`` when they have
    no break, else ``intact``), with the seed-to-seed scatter when there are several seeds; with
    a mid-storm break of the SLS runs and ``removed`` (the line missing from t = 0), the
    statements of Figs 20-21 too."""
    s = sm.settings
    base = list(runs) if not s.breaks else list(intact or [])
    if not base:
        return []
    s0 = replace(s, breaks=())
    sm0 = replace(sm, settings=s0)
    rows = checks(summarise(sm0, base), base, s.transient, sm.parts.tables, units)
    if len(s.seeds) > 1:
        per_seed = []
        for seed in s.seeds:
            rs = [r for r in base if r.seed == seed]
            sms = replace(sm, settings=replace(s0, seeds=(seed,)))
            per_seed.append(checks(summarise(sms, rs), rs, s.transient, sm.parts.tables, units))
        rows = with_scatter(rows, per_seed)
    mid = [b for b in s.breaks if b.time > 0]
    brk = whole = None
    if removed is not None and mid and "sls" in s.models:
        b = mid[0]
        seed = removed.seed
        brk = next((r for r in runs if r.model == "sls" and r.seed == seed), None)
        whole = next((r for r in base if r.model == "sls" and r.seed == seed), None)
    if removed is not None and mid and brk is not None and whole is not None:
        rows += break_rows(whole, {0.0: removed, b.time: brk}, b.time,
                           window=(max(0.0, b.time - 350.0), min(s.duration, b.time + 450.0)),
                           units=units)
    return rows


def write_results(out, sm: StormModel, runs: Sequence[Run], *, figures: bool = True,
                  units=None, paper: bool | None = None, intact: Sequence[Run] | None = None,
                  removed: Run | None = None, periods: dict | None = None) -> dict:
    """Write the results folder atomically: ``timeseries*.csv``, ``summary.json``, figures, report.

    ``timeseries.csv`` holds the first seed, one column group per rope model
    (``<model>.surge`` [m], ``<model>.tension_<i>`` [N], ... and the rope states); other seeds
    go to ``timeseries_seed<k>.csv``. ``units``: :class:`symmoor.display.Units` of the report
    and figures (default: the case file's own); ``paper``: run the paper's checklist (default:
    only for the paper's case); ``intact``: the same runs without the breaks (figures 20-21
    and every line's peak after the break); ``removed``: the SLS run with the broken line
    missing from t = 0 (the paper's Fig 20 comparison); ``periods``: the hull's natural
    periods per rope model (:func:`symmoor.spar_linear.storm_periods`), stated in the report.
    Runs that failed (the model's ``failed`` list) are left out and the summary says
    ``"complete": false``; a seed with no finished run has no file.
    """
    if not runs:
        raise RunFailures("no finished run to write" + (
            f": {failure_message(sm.failed, len(sm.failed))}" if sm.failed else ""), sm.failed)
    U = units or unit_system(case_units(sm.case.path))
    paper = is_paper_case(sm.case) if paper is None else paper
    summary = summarise(sm, runs)
    if periods is not None:       # the hull's natural periods per rope model (storm_periods)
        summary["natural_periods"] = periods
    summary["settings"]["report_units"] = U.name
    s = sm.settings
    if s.breaks and intact:
        b = min(s.breaks, key=lambda b: b.time)
        summary["after_break"] = {
            "line": b.line, "time": b.time,
            "models": {m: peaks_after_break(sm.case, [r for r in runs if r.model == m],
                                            [r for r in intact if r.model == m], b.time)
                       for m in s.models if any(r.model == m for r in runs)}}
    done = tuple(m for m in s.models if any(r.model == m for r in runs))
    if done != s.models:
        # figures, checklist and report of a partial result cover the finished models only
        sm = replace(sm, settings=replace(s, models=done))
    rows = paper_checklist(sm, runs, intact, removed, U) if paper else []
    if rows:
        summary["checklist"] = rows
    seeds = sm.settings.seeds
    with atomic_folder(out) as tmp:
        for k, seed in enumerate(seeds):
            rs = [r for r in runs if r.seed == seed]
            if not rs:
                continue
            cols = {"time": rs[0].t}
            for r in rs:
                cols.update({f"{r.model}.{q}": v for q, v in r.series.items()})
            write_csv(Path(tmp) / ("timeseries.csv" if k == 0 else f"timeseries_seed{seed}.csv"), cols)
        if figures:
            first = [r for r in runs if r.seed == seeds[0]]
            figs = storm_figures(tmp, sm, runs, summary, units=U, paper=paper, intact=intact,
                                 removed=removed,
                                 force_surge=force_surge(first, sm.parts.tables, sm.settings.transient))
            summary["figures"] = [f.name for f in figs]
            summary["figure_captions"] = {f.name: f.caption for f in figs}
        write_json(Path(tmp) / "summary.json", summary)
        write_report(Path(tmp) / "report.md", summary, sm, runs, units=U, paper_rows=rows)
    return summary


# ---------------------------------------------------------------------------------------------
# the frequency domain's time-domain check
# ---------------------------------------------------------------------------------------------
def time_domain_std(case, rope_model: str = "sls", *, duration: float = 10800.0,
                    transient: float = 1200.0, dt_out: float = 0.5,
                    outputs: Sequence[str] = ("hull.surge", "line1.tension"),
                    rtol: float = 1e-6, atol: float = 1e-6, jit: bool = True) -> dict:
    """Standard deviations of ``outputs`` after ``transient`` [s] of an IDAS storm run.

    The run starts at the mean-load equilibrium (rope states relaxed there) with the case's
    seed, windowed forcing tables and chunks of 400 s (50 s interpreted). Returns ``{output: std}`` plus
    ``mean:<output>`` entries and ``wall_s``.
    """
    parts = build_parts(case, duration, window=chunk_span(jit) + FORCING_MARGIN)
    dae = spar_model(case, rope_model, parts=parts)
    op = spar_equilibrium(dae, parts)
    t = np.arange(0.0, duration + 0.5 * dt_out, dt_out)
    opts = _jit_options("-O0") if jit else {}
    res = simulate(dae, t, x0=op.x, rtol=rtol, atol=atol, options=opts,
                   windows=parts.forcing.windows(), chunk_steps=chunk_steps(parts, dt_out))
    keep = res.t >= transient
    out: dict = {"wall_s": res.wall_s}
    for o in outputs:
        y = np.asarray(res[o], float)[keep]
        out[o] = float(np.std(y))
        out[f"mean:{o}"] = float(np.mean(y))
    return out
