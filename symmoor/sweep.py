"""Design-load-case sweeps: plain-data jobs run on any ``concurrent.futures.Executor``.

A sweep file (TOML, docs/sweep.md) names a case and the axes of the sweep (seeds, headings,
sea states, rope models, damaged conditions); :func:`load_sweep` turns it into a list of
:class:`Job` (plain data, picklable). :func:`run_sweep` runs them on an executor: the default
is a local process pool sized to the machine; a Dask ``distributed.Client`` (or its
``get_executor()``) runs them on a cluster. Every job runs on the ONE model of its case
(:class:`symmoor.storm.StormModel`, the ``general`` rope graph with the metocean parameters of
:data:`symmoor.hull.METOCEAN`): a worker builds and compiles it at its first job and reuses it
for every later one (the local pool forks after the parent compiled it, so its workers compile
nothing).

Results survive interruption: each finished run is written to ``DIR/runs/<id>.json``
(atomically, by rename) and then appended to ``DIR/runs.csv`` as one complete row in one
write; ``resume=True`` skips the runs whose last row says ``ok``.
"""

from __future__ import annotations

import csv
import ctypes
import io
import itertools
import json
import logging
import math
import multiprocessing as mp
import os
import re
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import asdict, dataclass, field, replace
from dataclasses import replace as _r
from pathlib import Path

import numpy as np

from .case import embedded_case_path, load_case, read_toml
from .designcheck import standard_factors
from .errors import CaseError
from .hull import metocean_values
from .settings import ROPE_MODELS, StormSettings, check_settings, parse_break
from .simulate import simulate
from .storm import StormModel

__all__ = ["Job", "SeaState", "Sweep", "load_sweep", "parse_sweep", "make_jobs", "run_job",
           "run_sweep", "default_executor", "dask_executor", "read_runs", "SWEEP_AXES",
           "EXAMPLE_SWEEP"]

#: axes a sweep file's ``[axes]`` table (or a ``[[runs]]`` row) may vary
SWEEP_AXES = ("seeds", "heading_deg", "models", "breaks", "sea_states")
#: file name of the example sweep shipped in ``symmoor/cases``
EXAMPLE_SWEEP = "kim2010_sweep.toml"


@dataclass(frozen=True)
class SeaState:
    """One sea state of a sweep (SI). ``None`` fields keep the case's value.

    ``wind_speed`` is the NPD 1-hour mean at 10 m [m/s]; ``current_scale`` multiplies the
    case's current profile [-].
    """

    name: str = "case"
    Hs: float | None = None
    Tp: float | None = None
    gamma: float | None = None
    wind_speed: float | None = None
    current_scale: float = 1.0

    def changes_tables(self) -> bool:
        """True when the wave or gust tables differ from the case's (else they are reused)."""
        return any(v is not None for v in (self.Hs, self.Tp, self.gamma, self.wind_speed))


@dataclass(frozen=True)
class Job:
    """One run of a sweep, as plain data (sent to workers as is).

    ``case`` is a case file path (or ``None``: the embedded paper spar); ``heading_deg`` the
    direction waves, wind and current travel toward, counter-clockwise from +x (``None``: the
    case's own headings); ``breaks`` the damaged condition as ``"LINE@TIME"`` texts (``()``:
    intact).
    """

    id: str
    case: str | None
    seed: int
    model: str = "sls"
    heading_deg: float | None = None
    breaks: tuple[str, ...] = ()
    sea_state: SeaState = SeaState()
    duration: float = 10800.0
    dt_out: float = 0.5
    transient: float = 1200.0
    rtol: float = 1e-6
    atol: float = 1e-6
    jit: bool = True

    @property
    def break_label(self) -> str:
        """``none`` or the breaks joined by ``+`` (``9@0``, ``4@0+9@2350``)."""
        return "+".join(self.breaks) if self.breaks else "none"

    @property
    def condition(self) -> str:
        """``intact``, ``damaged`` (lines broken from the start) or ``transient`` (a line
        breaks during the run)."""

        if not self.breaks:
            return "intact"
        return "transient" if any(parse_break(b).time > 0 for b in self.breaks) else "damaged"

    def group(self) -> str:
        """Design-load-case group: every axis but the seed."""
        h = "case" if self.heading_deg is None else f"{self.heading_deg:g}"
        return f"{self.sea_state.name}|{h}|{self.model}|{self.break_label}"

    def model_key(self) -> tuple:
        """What the built model depends on (jobs with equal keys share one model)."""
        return (self.case, self.duration, self.dt_out, self.transient, self.rtol, self.atol, self.jit)


@dataclass(frozen=True)
class Sweep:
    """A parsed sweep file: the jobs, the design-check settings and where it came from."""

    jobs: tuple[Job, ...]
    case: str | None
    design: dict = field(default_factory=dict)
    path: str = ""


# ----------------------------------------------------------------------------------------------
# sweep files
# ----------------------------------------------------------------------------------------------
def _resolve_case(name, base: Path) -> str | None:

    if not isinstance(name, str) or not name.strip():
        raise CaseError(f"sweep.case must be an embedded case name or a case file path, got {name!r}")
    if name in ("kim2010_spar", "kim2010_spar.toml"):
        return None
    p = Path(name)
    if not p.is_absolute():
        p = base / p
    if p.is_file():
        return str(p.resolve())
    try:
        return str(embedded_case_path(name if name.endswith(".toml") else name + ".toml"))
    except CaseError:
        raise CaseError(f"sweep.case = {name!r}: neither an embedded case nor a file "
                        f"({p})") from None


def _axis(t, key: str, kind: Callable, what: str) -> list:
    v = t.get(key)
    name = t._name(key)
    if not isinstance(v, list):
        v = [v]
    if not v:
        raise CaseError(f"sweep axis {name} is empty; give at least one value")
    out = []
    for x in v:
        try:
            out.append(kind(x))
        except (TypeError, ValueError, CaseError):
            raise CaseError(f"sweep axis {name}: {x!r} is not {what}") from None
    if len(set(map(repr, out))) != len(out):
        raise CaseError(f"sweep axis {name} repeats a value: {v!r}")
    return out


def _number(x) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        raise ValueError(x)
    return float(x)


def _seed(x) -> int:
    if isinstance(x, bool) or not isinstance(x, int) or x < 0:
        raise ValueError(x)
    return int(x)


def _breaks(x) -> tuple[str, ...]:

    if not isinstance(x, str):
        raise ValueError(x)
    if x.strip().lower() in ("none", "intact", ""):
        return ()
    return tuple(parse_break(b).label() for b in x.split("+"))


def _sea_states(t) -> dict[str, SeaState]:
    out = {"case": SeaState()}
    tab = t.table("sea_states", optional=True)
    for name in list(tab.keys()):
        s = tab.table(name)
        if name == "case":
            raise CaseError("sweep.sea_states.case is reserved for the case's own environment")
        kw = {k: s.number(k, positive=True) for k in ("Hs", "Tp", "wind_speed") if k in s}
        if "gamma" in s:
            kw["gamma"] = s.number("gamma")
            if kw["gamma"] < 1:
                raise CaseError(f"sweep.sea_states.{name}.gamma must be >= 1, got {kw['gamma']:g}")
        if "current_scale" in s:
            kw["current_scale"] = s.number("current_scale", nonnegative=True)
        out[name] = SeaState(name=name, **kw)
    return out


def parse_sweep(t, base: Path = Path("."), path: str = "") -> Sweep:
    """Jobs and design settings of a sweep file already read into an SI table (see
    :func:`load_sweep`). Each error names the field and the value."""

    case_path = _resolve_case(t.require("case"), base)
    case = load_case(case_path)
    d = case.run
    duration = t.number("duration", d.duration, positive=True)
    transient = t.number("transient", d.transient if d.transient < duration else duration / 3,
                         nonnegative=True)
    dt_out = t.number("dt_out", d.dt_out, positive=True)
    jit = t.get("jit", d.jit)
    if not isinstance(jit, bool):
        raise CaseError(f"sweep.jit must be true or false, got {jit!r}")
    states = _sea_states(t)
    n_lines = len(case.mooring.lines)

    def check_model(m):
        if m not in ROPE_MODELS:
            raise ValueError(m)
        return m

    def check_state(s):
        if s not in states:
            raise ValueError(s)
        return s

    kinds = {"seeds": (_seed, "a seed (an integer >= 0)"),
             "heading": (lambda h: round(math.degrees(_number(h)), 9), "a heading (a number)"),
             "models": (check_model, f"a rope model ({', '.join(ROPE_MODELS)})"),
             "breaks": (_breaks, "'none' or LINE@TIME[+LINE@TIME...] (e.g. 9@0)"),
             "sea_states": (check_state, f"a sea state of [sea_states] ({', '.join(states)})")}
    defaults = {"seeds": [d.seeds[0]], "heading": [None], "models": ["sls"], "breaks": [()],
                "sea_states": ["case"]}
    names = tuple(kinds)            # SI keys; heading_deg in the file is "heading" [rad] here

    def read_axes(tab, where: str) -> dict:
        bad = [tab.raw_keys.get(k, k) for k in tab.keys() if k not in names]
        if bad:
            raise CaseError(f"{where}: unknown sweep axis {', '.join(bad)}; the axes are "
                            f"{', '.join(SWEEP_AXES)}")
        return {k: _axis(tab, k, *kinds[k]) for k in names if k in tab}

    axes = {**defaults, **read_axes(t.table("axes", optional=True), "sweep.axes")}
    rows: list[dict] = []
    if "runs" in t:
        for i, r in enumerate(t.tables("runs")):
            row = read_axes(r, f"sweep.runs[{i}]")
            for k, v in row.items():
                if len(v) != 1:
                    raise CaseError(f"sweep.runs[{i}].{r.raw_keys.get(k, k)} must be one value, "
                                    f"got {r.get(k)!r}")
            rows.append({**axes, **row})
    else:
        rows.append(axes)

    jobs: list[Job] = []
    seen: set = set()
    for row in rows:
        for ss, h, m, b, s in itertools.product(row["sea_states"], row["heading"], row["models"],
                                                 row["breaks"], row["seeds"]):
            j = Job(id="", case=case_path, seed=s, model=m, heading_deg=h, breaks=b,
                    sea_state=states[ss], duration=duration, dt_out=dt_out, transient=transient,
                    rtol=d.rtol, atol=d.atol, jit=jit)
            j = replace(j, id=job_id(j))
            if j.id in seen:
                continue
            seen.add(j.id)
            try:
                check_settings(StormSettings(models=(m,), seeds=(s,), duration=duration,
                                             dt_out=dt_out, transient=transient,
                                             breaks=tuple(_parse_breaks(b))), n_lines)
            except CaseError as err:
                raise CaseError(f"sweep: {str(err).replace('--break', 'breaks')}") from None
            jobs.append(j)
    design = _design_table(t)
    extra = t.unused()
    if extra:
        raise CaseError(f"unknown field(s) in the sweep file: {', '.join(extra)}")
    return Sweep(tuple(jobs), case_path, design, path)


def _design_table(t) -> dict:
    dt = t.table("design", optional=True)
    std = dt.text("standard", "API RP 2SK")
    ft = dt.table("factors", optional=True)
    factors = {}
    for k in list(ft.keys()):
        v = ft.get(k)
        factors[k] = {q: v.get(q) for q in list(v.keys())} if hasattr(v, "keys") else v
    cc = dt.get("consequence_class", 1)
    offset = dt.number("offset_limit_percent", 0.0, nonnegative=True) if "offset_limit_percent" in dt \
        else None
    return {"standard": std, "factors": standard_factors(std, factors, cc),
            "offset_limit_percent": offset, "consequence_class": cc}


def _parse_breaks(labels: Sequence[str]):

    return [parse_break(b) for b in labels]


def load_sweep(path: str | Path) -> Sweep:
    """Read a sweep file (docs/sweep.md) into a :class:`Sweep`; one clear error per problem."""

    path = Path(path)
    if not path.is_file():
        try:

            path = embedded_case_path(path.name if path.suffix else path.name + ".toml")
        except CaseError:
            raise CaseError(f"sweep file not found: {path}") from None
    t = read_toml(path)
    return parse_sweep(t, path.parent, str(path))


def make_jobs(case: str | None = None, *, seeds: Iterable[int] = (1,), headings: Iterable = (None,),
              models: Iterable[str] = ("sls",), breaks: Iterable[str] = ("none",),
              sea_states: Iterable[SeaState] = (SeaState(),), **settings) -> list[Job]:
    """The full product of the given axes as jobs (the API form of a sweep file's ``[axes]``);
    ``settings``: ``duration``, ``dt_out``, ``transient``, ``rtol``, ``atol``, ``jit``."""

    out = []
    for ss, h, m, b, s in itertools.product(sea_states, headings, models, breaks, seeds):
        j = Job(id="", case=case, seed=int(s), model=m, heading_deg=None if h is None else float(h),
                breaks=_breaks(b), sea_state=ss, **settings)
        out.append(replace(j, id=job_id(j)))
    return out


def job_id(job: Job) -> str:
    """File-name-safe run id from the axis values, e.g. ``case_h180_sls_9at0_s3``."""
    h = "case" if job.heading_deg is None else f"{job.heading_deg:g}"
    text = f"{job.sea_state.name}_h{h}_{job.model}_{job.break_label}_s{job.seed}"
    return re.sub(r"[^A-Za-z0-9._-]", "", text.replace("@", "at").replace("+", "-"))


# ----------------------------------------------------------------------------------------------
# one job (runs in a worker)
# ----------------------------------------------------------------------------------------------
_MODELS: dict = {}


def _model_for(job: Job):
    """The worker's built model for ``job`` (built at the first job of its kind)."""

    key = job.model_key()
    sm = _MODELS.get(key)
    if sm is None:
        case = load_case(job.case)
        s = StormSettings(models=(job.model,), seeds=(job.seed,), duration=job.duration,
                          dt_out=job.dt_out, transient=job.transient, rtol=job.rtol,
                          atol=job.atol, jit=job.jit, workers=1)
        sm = StormModel.build(case, s)
        _MODELS.clear()          # one model per worker at a time (memory)
        _TABLES.clear()
        _MODELS[key] = sm
    return sm


def job_environment(case, job: Job):
    """The case's environment with the job's heading (waves, wind and current collinear) and
    sea state applied, and the factor on the current profile."""
    env = case.environment
    ss = job.sea_state
    waves, wind, cur = env.waves, env.wind, env.current
    if job.heading_deg is not None:
        h = math.radians(job.heading_deg)
        waves, wind, cur = replace(waves, heading=h), replace(wind, heading=h), replace(cur, heading=h)
    waves = replace(waves, **{k: getattr(ss, k) for k in ("Hs", "Tp", "gamma") if getattr(ss, k) is not None})
    if ss.wind_speed is not None:
        wind = replace(wind, U0=ss.wind_speed)
    if ss.current_scale != 1.0:
        cur = replace(cur, speed=tuple(v * ss.current_scale for v in cur.speed))
    return replace(env, waves=waves, wind=wind, current=cur)


def job_arguments(sm, job: Job) -> tuple[dict, object]:
    """``(overrides, windows)`` that make the built model ``sm`` run ``job``'s metocean:
    the hull's :data:`~symmoor.hull.METOCEAN` parameters, the dual model's mean tensions
    under this environment and the forcing windows of the job's sea state and seed."""

    case, parts = sm.case, sm.parts
    env = job_environment(case, job)
    forcing = parts.forcing
    if job.sea_state.changes_tables():
        forcing = replace(forcing, env=env, _default={}, _cache={})
    over: dict[str, float | np.ndarray] = dict(job_metocean(sm, job))
    if job.model == "dual":
        over.update(sm.dual_parameters(job_metocean(sm, job), env))
    return over, _job_windows(sm, job, forcing)


#: forcing tables a worker keeps (each ~20 MB for a 3-h run of the paper spar): the runs of one
#: seed and sea state at other headings, rope models or damaged conditions reuse them
_TABLES_KEPT = 2
_TABLES: dict = {}


def tables_key(job: Job) -> tuple:
    """What a job's forcing tables depend on: the model, the seed and the wave and wind
    fields of its sea state (not the heading, the current or the rope model, which are
    graph parameters)."""
    ss = job.sea_state
    return (job.model_key(), job.seed, ss.Hs, ss.Tp, ss.gamma, ss.wind_speed)


def _job_windows(sm, job: Job, forcing):
    """Forcing windows of ``job`` (cached per worker, :data:`_TABLES_KEPT` table sets)."""
    key = tables_key(job)
    hit = _TABLES.pop(key, None)
    if hit is not None and hit[0] is sm:
        _TABLES[key] = hit                  # most recently used last
        return hit[1]
    w = forcing.windows(job.seed)
    _TABLES[key] = (sm, w)
    while len(_TABLES) > _TABLES_KEPT:
        _TABLES.pop(next(iter(_TABLES)))
    return w


def job_metocean(sm, job: Job) -> dict[str, float]:
    """The hull's :data:`~symmoor.hull.METOCEAN` parameter values of ``job``'s environment."""
    env = job_environment(sm.case, job)
    return {f"hull.{k}": v for k, v in metocean_values(sm.case.hull, env, job.sea_state.current_scale).items()}


def job_start(sm, job: Job) -> dict | None:
    """Initial state of ``job``'s run: the dual model starts at rest at the a-priori mean
    position of the job's environment (:meth:`symmoor.storm.StormModel.dual_start`); ``None``
    (the model's default start) otherwise."""
    if job.model != "dual":
        return None
    return sm.dual_start(job_metocean(sm, job), job_environment(sm.case, job))


def run_job(job: Job) -> dict:
    """Run one job and return its result record (plain data); never raises for a failed run:
    the record then has ``status = "failed"`` and ``error``."""
    tic, cpu = time.perf_counter(), time.process_time()
    rec: dict[str, object] = {"id": job.id, "job": _job_dict(job)}
    single_thread_blas()
    try:
        sm = _model_for(job)
        brk = tuple(_parse_breaks(job.breaks))
        settings = _r(sm.settings, models=(job.model,), seeds=(job.seed,), breaks=brk)
        check_settings(settings, sm.parts.n_lines)
        t0 = time.perf_counter()
        reused = tables_key(job) in _TABLES and _TABLES[tables_key(job)][0] is sm
        over, windows = job_arguments(sm, job)         # computes the seed's forcing tables
        x0 = job_start(sm, job)
        t1 = time.perf_counter()
        run_sm = _r(sm, settings=settings)
        r = run_sm.run(job.model, job.seed, overrides=over, windows=windows, x0=x0)
        t2 = time.perf_counter()
        sm.options = run_sm.options        # a JIT fallback sticks for later jobs
        rec.update(status="ok", error="", **_run_statistics(r, job, sm.parts.n_lines),
                   timing={"model_s": t0 - tic, "tables_s": t1 - t0, "run_s": t2 - t1,
                           "tables_reused": reused,
                           "integration_s": float(r.wall_s),
                           "outputs_s": float(r.outputs_s),
                           "cpu_s": time.process_time() - cpu})
    except Exception as err:  # noqa: BLE001 - a failed run is recorded, the sweep goes on
        msg = " ".join(str(err).split())[:500]
        rec.update(status="failed", error=f"{type(err).__name__}: {msg}")
    rec["wall_s"] = time.perf_counter() - tic
    return rec


def _job_dict(job: Job) -> dict:
    d = asdict(job)
    d["breaks"] = list(job.breaks)
    return d


def _run_statistics(r, job: Job, n_lines: int) -> dict:
    """Per-line max/mean tension [N], max horizontal offset [m] (and where), max |pitch| [deg],
    mean surge/sway [m], after the transient."""
    keep = r.t >= job.transient
    s = {k: np.asarray(v)[keep] for k, v in r.series.items() if not k.startswith("T_relax")}
    off = np.hypot(s["surge"], s["sway"])
    k = int(np.argmax(off))
    out = {"max_tension": [float(s[f"tension_{i}"].max()) for i in range(1, n_lines + 1)],
           "mean_tension": [float(s[f"tension_{i}"].mean()) for i in range(1, n_lines + 1)],
           "max_offset": float(off[k]), "offset_x_at_max": float(s["surge"][k]),
           "offset_y_at_max": float(s["sway"][k]),
           "mean_surge": float(s["surge"].mean()), "mean_sway": float(s["sway"].mean()),
           "max_pitch_deg": float(np.degrees(np.abs(s["pitch"]).max())),
           "integration_s": float(r.wall_s), "steps": int(r.steps)}
    out["statistics"] = {q: {"mean": float(v.mean()), "std": float(v.std()), "min": float(v.min()),
                             "max": float(v.max())} for q, v in s.items()}
    return out


# ----------------------------------------------------------------------------------------------
# executors
# ----------------------------------------------------------------------------------------------
def _openblas_libs() -> list:
    """``(set, get)`` thread-count functions of every OpenBLAS loaded in this process (Linux:
    from ``/proc/self/maps``; elsewhere none)."""

    libs: list[tuple[Callable[[int], object], Callable[[], int]]] = []
    try:
        paths = {ln.split()[-1] for ln in Path("/proc/self/maps").read_text().splitlines()
                 if "openblas" in ln.rsplit("/", 1)[-1].lower() and ".so" in ln}
    except OSError:
        return libs
    for path in sorted(paths):
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        for stem in ("scipy_openblas", "openblas"):
            for suffix in ("64_", "", "_64_"):
                f, g = (getattr(lib, f"{stem}_{k}_num_threads{suffix}", None) for k in ("set", "get"))
                if f is not None and g is not None:
                    libs.append((f, g))
                    break
            else:
                continue
            break
    return libs


def single_thread_blas() -> list[int]:
    """Run OpenBLAS on one thread in this process; returns the previous thread counts.

    The seeded forcing tables are matrix products, whose last digits depend on how many
    threads BLAS splits them over: with one thread everywhere a run gives the same numbers
    in a pool worker, a Dask worker or this process (and forked workers do not oversubscribe
    the cores, docs/storm.md CasADi item 7)."""
    os.environ["OPENBLAS_NUM_THREADS"] = "1"
    before = []
    for f, g in _openblas_libs():
        before.append(int(g()))
        f(1)
    return before


def _restore_blas(before: Sequence[int]) -> None:
    for (f, _), n in zip(_openblas_libs(), before):
        f(int(n))


def _worker_init() -> None:
    single_thread_blas()


def default_executor(workers: int | None = None, warm: Sequence[Job] = ()):
    """A local process pool of ``workers`` processes (default: the machine's CPU count).

    On Linux the pool forks: the models of ``warm`` jobs are built and compiled here first
    (one short chunk each), so every worker inherits the compiled code.
    """

    n = workers or os.cpu_count() or 1
    if "fork" in mp.get_all_start_methods():
        for job in {j.model_key(): j for j in warm}.values():
            _warm(job)
        return ProcessPoolExecutor(n, mp_context=mp.get_context("fork"), initializer=_worker_init)
    return ProcessPoolExecutor(n, initializer=_worker_init)


def _warm(job: Job) -> None:
    """Build ``job``'s model and compile its full-chunk integrator (one chunk of integration)."""

    sm = _model_for(job)
    args = sm.simulation_arguments(job.model, job.seed)
    n = args["chunk_steps"]
    args["t"] = args["t"][:n + 1]
    args["switches"] = []
    try:
        simulate(sm.dae, outputs=sm.run_outputs(job.model), **args)
    except RuntimeError:
        pass                        # a failing compiler shows again, and is handled, in the run


#: Dask settings of the LocalCluster ``--scheduler local`` starts (not of a cluster given by its
#: address, which keeps its own). Each stops periodic work that only costs CPU next to a sweep's
#: runs, which keep every worker busy with equal, independent jobs: the statistical profiler
#: (sampling each worker every 10 ms), the event-loop tick watchdog (every 20 ms in every
#: process), the system monitor (every 0.5 s) and work stealing (every 0.1 s; the scheduler's
#: queue already hands each job to the first free worker). Measured idle, a 2-worker cluster
#: used about 10 % of one core with Dask's defaults and about 2 % with these (docs/sweep.md).
LOCAL_CLUSTER_CONFIG = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "10s",
    "distributed.scheduler.work-stealing": False,
}


def dask_executor(scheduler: str = "local", workers: int | None = None):
    """``(executor, close)`` on Dask: ``"local"`` starts a ``LocalCluster`` of ``workers``
    single-threaded worker processes; any other text is a scheduler address
    (``tcp://host:8786``) for ``distributed.Client``. Needs the ``cluster`` extra."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise CaseError("--scheduler needs Dask: pip install 'symmoor[cluster]'") from None
    for name in ("distributed", "bokeh", "tornado"):     # their INFO lines are not progress
        if logging.getLogger(name).getEffectiveLevel() < logging.WARNING and \
                logging.getLogger().getEffectiveLevel() > logging.DEBUG:
            logging.getLogger(name).setLevel(logging.WARNING)
    if scheduler == "local":
        # one single-threaded process per core; memory_limit=0: no spilling to disk, pausing
        # or restarting of a worker by memory use (a run holds ~100-200 MiB)
        import dask
        one = {k: "1" for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")}
        with dask.config.set(LOCAL_CLUSTER_CONFIG):
            cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                                   processes=True, dashboard_address=":0", memory_limit=0, env=one)
        client = Client(cluster)

        def close():
            client.close()
            cluster.close()
    else:
        client = Client(scheduler)
        cluster = None

        def close():
            client.close()
    return client.get_executor(pure=False), close


# ----------------------------------------------------------------------------------------------
# the sweep
# ----------------------------------------------------------------------------------------------
ProgressFn = Callable[[int, int, int, float, float | None], None]


def run_sweep(jobs: Sequence[Job], executor=None, *, out: str | Path | None = None,
              resume: bool = False, workers: int | None = None,
              progress: ProgressFn | None = None, n_lines: int | None = None) -> list[dict]:
    """Run ``jobs`` on ``executor`` and return their result records (in job order).

    Parameters
    ----------
    jobs
        :class:`Job` list (:func:`load_sweep`, :func:`make_jobs`).
    executor
        Any ``concurrent.futures.Executor`` (or a ``distributed.Client``); ``None``: a local
        process pool of ``workers`` processes (:func:`default_executor`), shut down at the end.
    out
        Results folder: ``runs.csv`` (one row per run, appended as it finishes) and
        ``runs/<id>.json``. ``None``: nothing written.
    resume
        Skip the jobs whose last ``runs.csv`` row is ``ok`` (their records are read back).
    progress
        ``progress(done, failed, total, elapsed_s, left_s)`` after each finished run.
    """

    jobs = list(jobs)
    ids = [j.id for j in jobs]
    if len(set(ids)) != len(ids):
        raise CaseError("two jobs of the sweep have the same id")
    done: dict[str, dict] = {}
    writer = None
    if out is not None:
        out = Path(out)
        if n_lines is None:
            n_lines = _n_lines(jobs)
        writer = _RunsWriter(out, n_lines, resume)
        if resume:
            for rid, row in writer.previous.items():
                js = out / "runs" / f"{rid}.json"
                if row.get("status") == "ok" and rid in ids and js.is_file():
                    done[rid] = json.loads(js.read_text())
    todo = [j for j in jobs if j.id not in done]
    total, n_done, n_failed = len(jobs), len(done), 0
    tic = time.perf_counter()
    own = executor is None and bool(todo)
    blas = single_thread_blas() if own else None
    n_workers: int | None = None
    if own:
        n_workers = workers or min(len(todo), os.cpu_count() or 1)
        executor = default_executor(n_workers, warm=todo[:1])
    if hasattr(executor, "get_executor"):         # a distributed.Client
        executor = executor.get_executor(pure=False)
    if not own:
        n_workers = _executor_workers(executor)
    results: dict[str, dict] = dict(done)
    first = len(done)
    feeder = _Feeder(executor, todo, n_workers)
    try:
        for fut, job in feeder:
            try:
                rec = fut.result()
            except Exception as err:  # noqa: BLE001 - a worker died: record, go on
                rec = {"id": job.id, "job": _job_dict(job), "status": "failed",
                       "error": f"{type(err).__name__}: {' '.join(str(err).split())[:500]}",
                       "wall_s": float("nan")}
            results[job.id] = rec
            n_done += 1
            n_failed += rec["status"] != "ok"
            if writer is not None:
                writer.write(rec)
            if progress is not None:
                el = time.perf_counter() - tic
                fresh = n_done - first
                left = el / fresh * (total - n_done) if fresh else None
                progress(n_done, n_failed, total, el, left)
    except BaseException:
        feeder.cancel()
        raise
    finally:
        if own:
            executor.shutdown(wait=True, cancel_futures=True)
            _restore_blas(blas or [])
    return [results[i] for i in ids]


def _executor_workers(executor) -> int | None:
    """How many jobs ``executor`` runs at once, where it says (a Dask executor: the threads of
    its cluster's workers; a process or thread pool: its size), else ``None``."""
    client = getattr(executor, "_client", None)
    try:
        if client is not None:
            return max(1, sum(client.nthreads().values()))
        n = getattr(executor, "_max_workers", None)
        return None if n is None else max(1, int(n))
    except Exception:  # noqa: BLE001 - only a scheduling hint
        return None


class _Feeder:
    """Submits the jobs of a sweep and yields ``(future, job)`` as they finish.

    With the executor's worker count known, only that many jobs are in flight: when one
    finishes, the next job submitted is one sharing its forcing tables (:func:`tables_key`),
    which the worker that just became free takes, so that it reuses the tables it holds
    (a job of a table group no worker runs yet otherwise). Without it every job is submitted
    at once in :func:`submission_order`."""

    def __init__(self, executor, jobs: Sequence[Job], workers: int | None):
        self.executor, self.limit = executor, workers
        self.groups: dict = {}
        for j in jobs:
            self.groups.setdefault(tables_key(j), []).append(j)
        self.in_flight: dict = {}

    def _submit(self, job: Job) -> None:
        self.in_flight[self.executor.submit(run_job, job)] = job

    def _next(self, key=None) -> Job | None:
        if not self.groups.get(key):
            left = [k for k, q in self.groups.items() if q]
            if not left:
                return None
            busy = {tables_key(j) for j in self.in_flight.values()}
            idle = [k for k in left if k not in busy]
            key = idle[0] if idle else max(left, key=lambda k: len(self.groups[k]))
        return self.groups[key].pop(0)

    def __iter__(self):
        if self.limit is None:
            for j in submission_order([j for q in self.groups.values() for j in q]):
                self._submit(j)
            self.groups = {}
        else:
            for _ in range(self.limit):
                job = self._next()
                if job is None:
                    break
                self._submit(job)
        while self.in_flight:
            finished, _ = wait(list(self.in_flight), return_when=FIRST_COMPLETED)
            # in submission order (a set's order varies from one process to the next)
            for fut in [f for f in self.in_flight if f in finished]:
                job = self.in_flight.pop(fut)
                nxt = self._next(tables_key(job))
                if nxt is not None:
                    self._submit(nxt)
                yield fut, job

    def cancel(self) -> None:
        for f in self.in_flight:
            f.cancel()


def submission_order(jobs: Sequence[Job], workers: int = 1) -> list[Job]:
    """``jobs`` reordered so that the runs sharing forcing tables (:func:`tables_key`: one seed
    and sea state at several headings, rope models, damaged conditions) follow each other,
    ``workers`` table groups interleaved (so that, with runs of equal length, each worker
    tends to keep to one group and reuse its tables). Order inside a group is kept."""
    groups: dict = {}
    for j in jobs:
        groups.setdefault(tables_key(j), []).append(j)
    lists = list(groups.values())
    out: list[Job] = []
    w = max(1, int(workers))
    for k in range(0, len(lists), w):
        batch = lists[k:k + w]
        for i in range(max(len(g) for g in batch)):
            out += [g[i] for g in batch if i < len(g)]
    return out


def _n_lines(jobs: Sequence[Job]) -> int:

    cases = {j.case for j in jobs}
    if len(cases) > 1:
        raise CaseError("a sweep runs one case; its jobs name several")
    return len(load_case(next(iter(cases)) if cases else None).mooring.lines)


def csv_columns(n_lines: int) -> list[str]:
    """The columns of ``runs.csv`` (SI units in the names)."""
    return (["id", "seed", "heading_deg", "model", "breaks", "sea_state", "condition",
             "duration_s", "status", "error"]
            + [f"max_tension_{i}_N" for i in range(1, n_lines + 1)]
            + [f"mean_tension_{i}_N" for i in range(1, n_lines + 1)]
            + ["max_offset_m", "offset_x_at_max_m", "offset_y_at_max_m", "mean_surge_m",
               "mean_sway_m", "max_pitch_deg", "wall_s"])


def _row(rec: dict, n_lines: int) -> list[str]:
    j = rec["job"]
    ok = rec["status"] == "ok"
    job = Job(**{**j, "breaks": tuple(j["breaks"]), "sea_state": SeaState(**j["sea_state"])})

    def num(v):
        return repr(float(v)) if ok else ""

    h = "" if j["heading_deg"] is None else repr(float(j["heading_deg"]))
    row = [rec["id"], str(j["seed"]), h, j["model"], job.break_label, job.sea_state.name,
           job.condition, repr(float(j["duration"])), rec["status"], rec.get("error", "")]
    row += [num(v) for v in (rec.get("max_tension") or [0.0] * n_lines)]
    row += [num(v) for v in (rec.get("mean_tension") or [0.0] * n_lines)]
    row += [num(rec.get(k, 0.0)) for k in ("max_offset", "offset_x_at_max", "offset_y_at_max",
                                             "mean_surge", "mean_sway", "max_pitch_deg")]
    row.append(f"{rec['wall_s']:.3f}")
    return row


class _RunsWriter:
    """Appends complete rows to ``runs.csv`` (one ``write`` each, then fsync) and writes
    ``runs/<id>.json`` by rename; on resume it drops a half-written last row."""

    def __init__(self, out: Path, n_lines: int, resume: bool):
        self.out, self.n_lines = out, n_lines
        self.csv = out / "runs.csv"
        self.cols = csv_columns(n_lines)
        self.previous: dict[str, dict] = {}
        if self.csv.exists() and not resume:
            raise CaseError(f"{self.csv} exists: pass --resume to continue that sweep, or choose "
                            f"another --out")
        (out / "runs").mkdir(parents=True, exist_ok=True)
        if self.csv.exists():
            text = self.csv.read_text()
            whole = text if text.endswith("\n") else text[: text.rfind("\n") + 1]
            header = whole.splitlines()[0].split(",") if whole else []
            if header and header != self.cols:
                raise CaseError(f"{self.csv} was written by a different sweep (other columns); "
                                f"choose another --out")
            if whole != text:                                   # a half-written last row
                _atomic_write(self.csv, whole)
            self.previous = {r["id"]: r for r in read_runs(self.csv)}
        if not self.csv.exists() or not self.csv.read_text():
            _atomic_write(self.csv, _csv_line(self.cols))

    def write(self, rec: dict) -> None:
        if rec["status"] == "ok":
            _atomic_write(self.out / "runs" / f"{rec['id']}.json", json.dumps(rec, indent=1) + "\n")
        line = _csv_line(_row(rec, self.n_lines)).encode()
        fd = os.open(self.csv, os.O_WRONLY | os.O_APPEND)
        try:
            os.write(fd, line)
            os.fsync(fd)
        finally:
            os.close(fd)


def _csv_line(values: Sequence[str]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(values)
    return buf.getvalue()


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)


def read_runs(path: str | Path) -> list[dict]:
    """Rows of a ``runs.csv`` as dicts of text; for a run listed twice (resumed after a
    failure) the last row counts."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    last: dict[str, dict] = {}
    for r in rows:
        last[r["id"]] = r
    return list(last.values())


# ----------------------------------------------------------------------------------------------
# the command
# ----------------------------------------------------------------------------------------------
def _clock(s: float | None) -> str:
    if s is None or not math.isfinite(s):
        return "?"
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


def progress_bar(stream=None, width: int = 30) -> ProgressFn:
    """A :data:`ProgressFn` drawing ``[####----] done/total, failed, elapsed, time left``
    on ``stream`` (stderr): in place on a terminal, one line per run otherwise."""

    stream = stream or sys.stderr
    tty = hasattr(stream, "isatty") and stream.isatty()

    def show(done: int, failed: int, total: int, elapsed: float, left: float | None) -> None:
        k = int(width * done / max(total, 1))
        text = (f"[{'#' * k}{'-' * (width - k)}] {done}/{total} runs, {failed} failed, "
                f"{_clock(elapsed)} elapsed, {_clock(left)} left")
        stream.write(("\r" + text + ("\n" if done == total else "")) if tty else text + "\n")
        stream.flush()

    return show


def executor_for(scheduler: str, workers: int | None):
    """``(executor or None, close)`` for ``--scheduler``: ``processes`` (the default local
    pool, made by :func:`run_sweep`), ``local`` (Dask LocalCluster) or a scheduler address."""
    if scheduler in (None, "processes"):
        return None, (lambda: None)
    if scheduler != "local" and not re.match(r"^[a-z]+://", scheduler):
        raise CaseError(f"--scheduler must be 'processes', 'local' or a Dask scheduler address "
                        f"like tcp://host:8786, got {scheduler!r}")
    return dask_executor(scheduler, workers)
