"""The ``symmoor`` command: a thin argparse layer over the public API (docs/cli.md).

Every subcommand's parser, handler and printing lives here; no other module prints.

Exit codes: 0 success; 1 a domain error (an invalid case field, a solver failure: one line
``symmoor: error: ...``); 2 a usage error (unknown option, malformed option value: argparse's
message); 130 interrupted (Ctrl-C), 143 terminated (SIGTERM); an unforeseen exception is
``symmoor: internal error: <type>: <message>`` with exit code 1.
"""

from __future__ import annotations

import argparse
import logging
import math
import shutil
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from .case import load_case
from .checks.dynamic_lines import dynamic_lines
from .design import DEFAULT_AE_INF, DEFAULT_E0A, DEFAULT_NATURAL_PERIOD, select_tau
from .designcheck import write_design
from .errors import CaseError, RunFailures, SymmoorError
from .interrupts import install, pending
from .io import moordyn
from .kinematics import DOFS
from .lineforce import LINE_MODELS
from .linesls import fit_line_sls, write_line_sls_csv
from .model import FORCE_NAMES, build_parts, spar_equilibrium, spar_model
from .motions import mode_rows, write_modes_csv
from .plots.hull import plot_hull_sections
from .plots.linear import plot_damping_ratio, plot_response_spectra, plot_stiffness_vs_period
from .hull import hull_balance
from .material_curves import fig11, material_figures
from .results import check_output_folder, write_marker
from .settings import CASE_NAMES, ROPE_MODELS, check_settings, parse_break, parse_seeds
from .spar_linear import fig09_data, fig10_data, mooring_stiffness, pose_of, spar_modes, storm_periods
from .spectral import frequency_response
from .checkcase import case_warnings, interpreted_keys, rest_state, unit_rows
from .display import case_units, units
from .linestats import is_paper_case
from .storm import failure_message, run_intact, run_removed, run_storm, write_results
from .sweep import EXAMPLE_SWEEP, executor_for, load_sweep, progress_bar, read_runs, run_sweep
from .version import __version__

__all__ = ["main", "build_parser", "add_tau_command", "add_linearize_command", "add_sweep_command",
           "EXIT_OK", "EXIT_DOMAIN", "EXIT_USAGE", "EXIT_INTERRUPT"]

#: exit codes of the command (docs/cli.md)
EXIT_OK, EXIT_DOMAIN, EXIT_USAGE, EXIT_INTERRUPT = 0, 1, 2, 130

#: -q / -v level: -1 quiet (errors and final results only), 0 normal, >= 1 verbose
_VERBOSITY = [0]


def _progress(msg: str) -> None:
    if _VERBOSITY[0] >= 0:
        print(msg, file=sys.stderr, flush=True)


def _option_type(parse, option: str):
    """An argparse ``type=`` from a symmoor parser: a bad value is a usage error (exit 2)."""
    def conv(text):
        try:
            return parse(text)
        except SymmoorError as err:
            raise argparse.ArgumentTypeError(str(err)) from None
    conv.__name__ = option
    return conv


def _number(option: str, *, kind=float, positive: bool = False, nonnegative: bool = False):
    """An argparse ``type=`` for a finite number (``kind`` float or int) with a sign check:
    ``inf``, ``nan``, ``1.5`` for an integer or a wrong sign is a usage error (exit 2)."""
    what = "an integer" if kind is int else "a finite number"
    sign = " > 0" if positive else " >= 0" if nonnegative else ""

    def conv(text):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be {what}{sign}, got {text!r}") from None
        if (kind is float and not math.isfinite(v)) or (positive and not v > 0) \
                or (nonnegative and not v >= 0):
            raise argparse.ArgumentTypeError(f"must be {what}{sign}, got {text!r}")
        return v
    conv.__name__ = option
    return conv


def _run(args: argparse.Namespace) -> int:
    tic = time.perf_counter()
    case = load_case(args.case)
    U = units(args.units or case_units(case.path))
    paper = is_paper_case(case) if args.paper_checks is None else args.paper_checks
    s = case.run
    models = tuple(args.model) if args.model else s.models
    s = replace(s, models=models,
                duration=float(args.duration) if args.duration is not None else s.duration,
                seeds=args.seed if args.seed is not None else s.seeds,
                breaks=tuple(args.breaks) if args.breaks else s.breaks,
                jit=args.jit if args.jit is not None else s.jit,
                transient=float(args.transient) if args.transient is not None else s.transient)
    short = args.transient is None and s.transient >= s.duration
    if short:
        s = replace(s, transient=s.duration / 3)
    if args.workers:
        s = replace(s, workers=int(args.workers))
    opt = {"models": "--model", "duration": "--duration", "seeds": "--seed", "breaks": "--break",
           "transient": "--transient", "workers": "--workers"}
    given = {"models": args.model, "duration": args.duration, "seeds": args.seed,
             "breaks": args.breaks, "transient": args.transient, "workers": args.workers}
    names = {k: (opt[k] if given[k] is not None else CASE_NAMES[k]) for k in opt}
    if args.duration is not None and args.transient is None:
        names["transient"] = "--transient (default: a third of --duration)"
    check_settings(s, len(case.mooring.lines), names)
    case.check_models(s.models, names["models"])
    if short:
        _progress(f"note: the run is shorter than the default transient; statistics after "
                  f"{s.transient:g} s (set --transient to choose)")
    _progress(f"symmoor run: {case.title} ({case.path})")
    sm, runs = run_storm(case, s, progress=_progress, keep_going=True)
    intact = removed = None
    if s.breaks:
        intact = run_intact(sm, _progress)
        first = min(s.breaks, key=lambda b: b.time)
        if paper and first.time > 0 and "sls" in s.models:
            _progress(f"the sls model with line {first.line} missing from t = 0 (the paper's Fig 20)")
            removed = run_removed(sm, first.line, "sls", s.seeds[0], _progress)
    summary = write_results(args.out, sm, runs, units=U, paper=paper, intact=intact,
                            removed=removed, periods=storm_periods(sm))
    print(f"results written to {args.out}/ (summary.json, timeseries.csv, report.md, "
          f"{len(summary.get('figures', []))} figures) in {time.perf_counter() - tic:.0f} s")
    _print_run_summary(summary, U)
    if sm.failed:
        raise RunFailures(f"{failure_message(sm.failed, len(sm.failed) + len(runs))}; the "
                          f"{len(runs)} finished run(s) are in {args.out}/ (summary.json "
                          f"\"complete\": false)", sm.failed, out=args.out, runs=runs)
    return 0


def _print_run_summary(summary: dict, U) -> None:
    """The console summary of a storm run, in the report's units."""
    lu = U.label("length")
    for m, st in summary["models"].items():
        su, g = st["surge"], summary["governing"][m]
        print(f"  {m:>8s}: surge mean {U(su['mean'], 'length'):8.1f} {lu}, std "
              f"{U(su['std'], 'length'):6.2f} {lu}, min {U(su['min'], 'length'):8.1f} {lu}; "
              f"governing line {g['line']}: max {U.fmt(g['max'], 'force')} = "
              f"{100 * g['max_over_MBL']:.1f} % MBL, SF {g['safety_factor']:.2f}")
        if "pitch" in st and "heave" in st:
            pi_, he = st["pitch"], st["heave"]
            print(f"  {'':>8s}  pitch {np.degrees(pi_['min']):6.2f} to {np.degrees(pi_['max']):5.2f} deg "
                  f"(std {np.degrees(pi_['std']):4.2f}); heave std {U(he['std'], 'length'):5.2f} {lu}")
    for m, rows in summary.get("natural_periods", {}).items():
        if isinstance(rows, list):
            first: dict = {}
            for r in rows:
                first.setdefault(r["dof"], r["natural_period_s"])
            print(f"  {m:>8s}: natural periods " + ", ".join(f"{d} {t:.1f} s" for d, t in first.items()))
    b = summary.get("after_break")
    if b:
        for m, rows in b["models"].items():
            top = max((r for r in rows if r["line"] != b["line"]), key=lambda r: r["broken_max"])
            print(f"  {m:>8s} after line {b['line']} breaks at {b['time']:g} s: line {top['line']} "
                  f"peaks at {U.fmt(top['broken_max'], 'force')} = "
                  f"{100 * top['broken_max_over_MBL']:.1f} % MBL ({100 * top['change']:+.1f} % vs "
                  f"intact), SF {top['safety_factor']:.2f}")
    for r in summary.get("checklist", []):
        if not r["verdict"].startswith(("holds", "information")):
            print(f"  paper check not holding: {r['claim']} ({r['ours']})")


def _check(args: argparse.Namespace) -> int:
    """``symmoor check``: the case as read (each key as written and in SI), derived line
    quantities in SI and the user's units, the rest state, and the warnings. Exit 0 with or
    without warnings (they are not errors); 1 for an invalid case."""
    case = load_case(args.case)
    U = units(args.units or case_units(case.path))
    print(f"case {case.path}: {case.title}")
    print(f"units: SI beside the file's own ({U.name})")
    print("keys as written -> SI:")
    rows = interpreted_keys(case.path)
    w = max(len(k) for k, _, _ in rows)
    for k, shown, si in rows:
        print(f"  {k:<{w}s}  {shown:>22s}  ->  {si}")
    if case.defaults:
        print("not in the file (documented defaults or computed values, docs/case-file.md):")
        print("  " + ", ".join(case.defaults))
    print(f"lines (SI | {U.name}):")
    for what, si, user in unit_rows(case, U):
        print(f"  {what:<28s} {si:>32s} | {user}")
    rest = rest_state(case)
    q = rest["pose"]
    print(f"at rest under the mean load: surge {q[0]:.4g} m ({U.fmt(q[0], 'length')}), sway "
          f"{q[1]:.4g} m, pitch {math.degrees(q[4]):.3g} deg")
    for r in rest["lines"]:
        print(f"  {r['name']:<10s} tension {r['tension']:.6g} N ({U.fmt(r['tension'], 'force')}) = "
              f"{100 * r['fraction_MBL']:.1f} % MBL; table margin {100 * r['table_margin']:.0f} %")
    print("free-floating natural periods: " + ", ".join(
        f"{d} {T:.1f} s" for d, T in rest["natural_periods"].items()))
    warns = case_warnings(case, rest)
    for wn in warns:
        print(f"warning: {wn}")
    print(f"{len(warns)} warning(s)")
    return EXIT_OK


def _material(args: argparse.Namespace) -> int:
    figs = material_figures(args.out)
    paths = [f.path for f in figs.values()] + [fig11(args.out)["path"]]
    print(f"material study (OMAE2010-20040 Figs 2-7, 9-11): {len(paths)} figures written to "
          f"{args.out}")
    for p in paths:
        print(f"  {p}")
    return 0


_MOORDYN_SUFFIXES = (".dat", ".txt")


def _convert(args: argparse.Namespace) -> int:
    src, dst = Path(args.input), Path(args.output)
    kinds = []
    for p, role in ((src, "IN"), (dst, "OUT")):
        suf = p.suffix.lower()
        if suf == ".toml":
            kinds.append("toml")
        elif suf in _MOORDYN_SUFFIXES:
            kinds.append("moordyn")
        else:
            raise SymmoorError(f"convert {role} {p}: suffix {p.suffix!r} is neither .toml (case file) "
                               f"nor .dat/.txt (MoorDyn v2 file)")
    if kinds == ["toml", "toml"]:
        raise SymmoorError(f"convert {src} -> {dst}: both are case files; one side must be a MoorDyn "
                           f"file (.dat/.txt)")
    if args.rest_from is not None and kinds[1] != "toml":
        raise SymmoorError("--rest-from applies only when converting a MoorDyn file to a case (.toml)")
    if kinds[0] == "toml":
        case = load_case(src)
        moordyn.write(case, dst, segment_length=args.segment_length)
        print(f"MoorDyn v2 file of {src} ({len(case.mooring.lines)} lines) written to {dst}")
        return 0
    system = moordyn.read(src)
    if kinds[1] == "moordyn":
        moordyn.write(system, dst, segment_length=args.segment_length)
        print(f"MoorDyn v2 file {src} read and written back to {dst}")
        return 0
    text = moordyn.case_toml(system, args.rest_from)
    if args.rest_from is not None:          # the whole case must load before it is written
        with tempfile.TemporaryDirectory() as tmpdir:
            probe = Path(tmpdir) / dst.name
            probe.write_text(text)
            load_case(probe)
    part = dst.with_name(dst.name + ".part")
    part.write_text(text)
    part.replace(dst)
    print(f"case file with the mooring of {src} ({len(system.mooring.lines)} lines) written to {dst}"
          + ("" if args.rest_from else "; add [hull] and [environment] before `symmoor run`"))
    for note in system.notes:
        print(f"  assumed: {note}")
    return 0


def _check_dynamics(args: argparse.Namespace) -> int:
    case = load_case(args.case)
    _progress(f"symmoor check-dynamics: {case.title} ({case.path})")
    chk = dynamic_lines(case, model=args.model, seed=int(args.seed), window=args.window,
                        lead_in=args.lead_in, duration=args.duration,
                        segment_length=args.segment_length, dt_coupling=args.dt_coupling,
                        moordyn_rope=args.moordyn_rope, relax=not args.unrelaxed, jit=args.jit,
                        progress=_progress)
    chk.write(args.out)
    print(chk.report())
    print(f"written to {args.out}/ (dynamic_lines.csv, .json, .md, .png)")
    return 0


# ----------------------------------------------------------------------------------------
# command line: symmoor tau
# ----------------------------------------------------------------------------------------
def _tau_command(args: argparse.Namespace) -> int:
    """Handler of ``symmoor tau``: prints tau*, the interval and the active constraint.

    Returns 0 when a tau was selected, 1 when the problem is infeasible or unbounded.
    """
    sel = select_tau(args.data, E0A=args.e0a, AE_inf=args.ae_inf,
                     natural_period=args.natural_period, band1=args.band1, band2=args.band2)
    source = args.data if args.data is not None else "OMAE2010-20040 Table 1 (packaged)"
    print(f"rope test data: {source}")
    print(sel.summary())
    return 0 if sel.success else 1


def add_tau_command(subparsers) -> argparse.ArgumentParser:
    """Add the ``tau`` subcommand to an argparse ``subparsers`` object (from ``add_subparsers``).

    ``symmoor tau [DATA.csv] [--natural-period T_N] [--e0a E0A] [--ae-inf AE_inf]
    [--band1 T1] [--band2 T2]``; defaults: the packaged Table 1, T_N = 120 s (the paper's
    typical spar surge period), E0A = 30 MBL, AE_inf = 13 MBL, band1 = T_N, band2 = 10 T_N.
    The handler is stored as ``func`` and returns the exit code.
    """
    p = subparsers.add_parser(
        "tau", help="choose the SLS relaxation time tau against rope test data",
        description="Shortest tau with K'/E0A >= EA/EA0 at test periods <= band1 (criterion 1) "
                    "and K'/E0A <= EA/EA0 at test periods >= band2 (criterion 2); "
                    "OMAE2010-20040 section 3.")
    p.add_argument("data", nargs="?", default=None,
                   help="rope test CSV (columns as docs/design.md); default: the paper's Table 1")
    p.add_argument("--natural-period", type=_number("--natural-period", positive=True),
                   default=DEFAULT_NATURAL_PERIOD,
                   metavar="T_N", help=f"platform natural period [s] (default {DEFAULT_NATURAL_PERIOD:g})")
    p.add_argument("--e0a", type=_number("--e0a", positive=True), default=DEFAULT_E0A,
                   help=f"storm stiffness E0A [MBL] (default {DEFAULT_E0A:g})")
    p.add_argument("--ae-inf", type=_number("--ae-inf", positive=True), default=DEFAULT_AE_INF,
                   help=f"static stiffness AE_inf [MBL] (default {DEFAULT_AE_INF:g})")
    p.add_argument("--band1", type=_number("--band1", positive=True), default=None, metavar="T1",
                   help="criterion 1 applies to test periods <= T1 [s] (default T_N)")
    p.add_argument("--band2", type=_number("--band2", positive=True), default=None, metavar="T2",
                   help="criterion 2 applies to test periods >= T2 [s] (default 10 T_N)")
    p.set_defaults(func=_tau_command)
    return p


# ---------------------------------------------------------------------------------------------
# command line
# ---------------------------------------------------------------------------------------------
def _write_matrix_csv(path: Path, periods, M) -> Path:
    head = ["period_s"] + [f"{f}_{d}" for f in FORCE_NAMES for d in DOFS]
    rows = np.column_stack([periods, M.reshape(len(periods), 36)])
    np.savetxt(path, rows, delimiter=",", header=",".join(head), comments="", fmt="%.10g")
    return path


def _linearize_command(args: argparse.Namespace) -> int:
    if not args.period_min < args.period_max:
        raise CaseError(f"--period-min {args.period_min:g} s must be below --period-max "
                        f"{args.period_max:g} s")
    dup = sorted({m for m in args.model if args.model.count(m) > 1})
    if dup:
        raise CaseError(f"--model lists {', '.join(dup)} more than once")
    case = load_case(args.case)
    parts = build_parts(case, 60.0, window=None)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    periods = np.geomspace(args.period_min, args.period_max, args.n_periods)
    written, mode_table = [], []
    for m in args.model:
        dae = spar_model(case, m, parts=parts)
        op = spar_equilibrium(dae, parts)
        ms = mooring_stiffness(case, m, parts, periods=periods, pose=pose_of(op))
        md = spar_modes(case, m, parts, dae=dae, stiffness=ms)
        mode_table += mode_rows(md)
        print(md.to_text())
        frac = ms.geometric_fraction()
        print("geometric (line-direction) share of the long-period diagonal stiffness: "
              + ", ".join(f"{d} {100 * v:.1f} %" for d, v in frac.items()))
        print()
        written.append(_write_matrix_csv(out / f"K_{m}.csv", periods, ms.K.real))
        written.append(_write_matrix_csv(out / f"Kloss_{m}.csv", periods, ms.K.imag))
        written.append(_write_matrix_csv(out / f"C_{m}.csv", periods, ms.damping))
        if m == "creep":
            written.append(_line_sls(case, parts, pose_of(op), out))
        if m in ("sls", "wiechert"):
            panels = [fig09_data(case, ms, np.linspace(top / 400, top, 400)) for top in (100.0, 2.0)]
            written.append(plot_stiffness_vs_period(panels, m, case.mooring.lines[0].r0,
                                                    out / f"fig09_{m}.png"))
            written.append(plot_damping_ratio(fig10_data(case, ms, np.linspace(0.005, 2.0, 400)), m,
                                              out / f"fig10_{m}.png"))
        if args.spectra:
            sr = frequency_response(case, m, parts, dae=dae)
            print(f"frequency-domain standard deviations ({m}, stochastic drag, "
                  f"{sr.iterations} iterations):")
            for row in sr.rows():
                print("  " + ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{v}"
                                       for k, v in row.items()))
            written.append(plot_response_spectra(sr, out / f"spectra_{m}.png"))
    written.append(write_modes_csv(out / "modes.csv", mode_table))
    if case.hull.sections is not None:
        balance = hull_balance(case.hull, parts.vertical_pretension())
        written.append(plot_hull_sections(case.hull, balance, out / "hull_sections.png",
                                          fairlead_depth=-case.mooring.lines[0].fairlead_body[2],
                                          title=case.title.split(",")[0]))
    print(f"written to {out}:")
    for p in written:
        print(f"  {p}")
    return 0


def _line_sls(case, parts, pose, out: Path) -> Path:
    """Print the line-level SLS of every creep line at ``pose`` and write ``line_sls.csv``."""

    fits = [fit_line_sls(case, i + 1, pose=pose, parts=parts) for i in range(parts.n_lines)]
    lo, hi = fits[0].band
    print(f"line-level SLS of the creep lines at the mean-load equilibrium (fit over "
          f"{lo:g}-{hi:g} s; material r0 = {fits[0].r0:.4g}, tau = {fits[0].tau:g} s):")
    print(f"{'line':>6} {'r_line':>9} {'tau_line_s':>11} {'rms_misfit':>11}")
    for f in fits:
        print(f"{f.line:>6d} {f.r_line:>9.4f} {f.tau_line:>11.2f} {f.rms_misfit:>11.2e}")
    return write_line_sls_csv(out / "line_sls.csv", fits)


def add_linearize_command(subparsers) -> argparse.ArgumentParser:
    """Add ``symmoor linearize [CASE.toml] [--model M ...] [--out DIR]`` to argparse ``subparsers``.

    Prints the modal table of each rope model and writes ``modes.csv`` (columns ``model, mode,
    dof, natural_period_s, damped_period_s, damping_ratio``: the oscillatory modes of every
    model, :func:`symmoor.motions.mode_rows`), for a section-stack hull ``hull_sections.png``
    (:func:`symmoor.plots.hull.plot_hull_sections`) and, per model, ``K_<model>.csv``
    (storage stiffness K'(T)), ``Kloss_<model>.csv`` (K''(T)) and ``C_<model>.csv``
    (C(T) = K''(T)/omega, equivalent viscous damping) with one row per period and 36 columns
    ``<Fx..Mz>_<surge..yaw>`` in SI, and for sls/wiechert the Fig 9 and Fig 10 PNGs. With
    ``creep`` it also prints each line's line-level SLS (:func:`symmoor.linesls.fit_line_sls`
    at the mean-load equilibrium) and writes ``line_sls.csv``.
    """
    p = subparsers.add_parser(
        "linearize", help="modes, period-dependent mooring stiffness K(T) and damping C(T)",
        description="Linearise the spar at its mean-load equilibrium (OMAE2010-20040 Eqs 12-15 "
                    "from the full model): modal table, K(T) and C(T) as CSV, Figs 9-10.")
    p.add_argument("case", nargs="?", default=None,
                   help="case TOML (default: the embedded OMAE2010-20040 spar)")
    p.add_argument("--model", nargs="+", default=["sls"], choices=list(LINE_MODELS),
                   help="rope model(s) (default sls)")
    p.add_argument("--out", default="linearize", help="output folder (default: linearize)")
    p.add_argument("--period-min", type=_number("--period-min", positive=True), default=1.0,
                   help="shortest period [s] (default 1)")
    p.add_argument("--period-max", type=_number("--period-max", positive=True), default=1e5,
                   help="longest period [s] (default 1e5)")
    p.add_argument("--n-periods", type=_number("--n-periods", kind=int, positive=True), default=200,
                   help="number of periods (default 200)")
    p.add_argument("--spectra", action="store_true",
                   help="also the storm's response spectra and standard deviations (surge, line 1)")
    p.set_defaults(func=_linearize_command)
    return p


# ---------------------------------------------------------------------------------------------
# command line: symmoor sweep
# ---------------------------------------------------------------------------------------------
def _sweep_command(args: argparse.Namespace) -> int:
    """Handler of ``symmoor sweep SWEEP.toml [--out DIR] [--workers N] [--scheduler S]
    [--resume]`` (docs/sweep.md): 0 when every run succeeded, 1 otherwise."""


    if args.workers is not None and args.workers < 1:
        raise CaseError(f"--workers must be >= 1, got {args.workers}")
    sw = load_sweep(args.sweep)
    out = Path(args.out or Path("results") / Path(sw.path).stem)
    case = load_case(sw.case)
    _progress(f"symmoor sweep: {len(sw.jobs)} run(s) of {sw.jobs[0].duration:g} s on "
              f"{case.title} -> {out}/")
    if (out / "runs.csv").exists() and not args.resume:
        raise CaseError(f"{out / 'runs.csv'} exists: pass --resume to continue that sweep, or "
                        f"choose another --out")
    executor, close = executor_for(args.scheduler, args.workers)
    try:
        tic = time.perf_counter()
        out.mkdir(parents=True, exist_ok=True)
        if not (out / "sweep.toml").exists():
            shutil.copyfile(sw.path, out / "sweep.toml")
        recs = run_sweep(sw.jobs, executor, out=out, resume=args.resume, workers=args.workers,
                         progress=progress_bar() if _VERBOSITY[0] >= 0 else None, n_lines=len(case.mooring.lines))
    finally:
        close()
    ids = {j.id for j in sw.jobs}
    rows = [r for r in read_runs(out / "runs.csv") if r["id"] in ids]
    res = write_design(out, rows, case, sw.design)
    failed = [r for r in recs if r["status"] != "ok"]
    gv = res["governing"]
    print(f"{len(recs) - len(failed)} run(s) ok, {len(failed)} failed in "
          f"{time.perf_counter() - tic:.0f} s; runs.csv, runs/, design.json, report.md and "
          f"{len(res.get('figures', []))} figures in {out}/")
    if gv:
        print(f"design check ({res['standard']}): {'PASS' if res['passed'] else 'FAIL'}; governing "
              f"line {gv['line']} in {gv['group']}: MPM {gv['mpm_N'] / 1e3:,.0f} kN, safety factor "
              f"{gv['safety_factor']:.3f}, utilisation {gv['utilisation']:.3f}")
    for r in failed[:5]:
        print(f"  failed: {r['id']}: {r['error']}", file=sys.stderr)
    return 1 if failed else 0


def add_sweep_command(subparsers) -> argparse.ArgumentParser:
    """Register ``symmoor sweep`` on an argparse sub-parser collection (docs/sweep.md)."""

    p = subparsers.add_parser("sweep", help="design-load-case sweep: seeds x headings x sea states x "
                                     "damaged conditions, design checks (docs/sweep.md)")
    p.add_argument("sweep", help=f"sweep file (TOML), or the embedded example {EXAMPLE_SWEEP}")
    p.add_argument("--out", help="results folder (default: results/<sweep file name>)")
    p.add_argument("--workers", type=_number("--workers", kind=int, positive=True), metavar="N",
                   help="worker processes (default: the machine's CPU count)")
    p.add_argument("--scheduler", default="processes", metavar="local|processes|ADDRESS",
                   help="processes: local process pool (default); local: a Dask LocalCluster; "
                        "ADDRESS: an existing Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--resume", action="store_true",
                   help="continue the sweep in --out: skip the runs already done")
    p.set_defaults(func=_sweep_command)
    return p


def _verbosity_options(parser: argparse.ArgumentParser, default) -> None:
    parser.add_argument("-q", "--quiet", action="count", default=default,
                        help="no progress lines: errors, warnings and the final results only")
    parser.add_argument("-v", "--verbose", action="count", default=default,
                        help="more detail (solver and library log messages); -vv for debug")


def build_parser() -> argparse.ArgumentParser:
    """The command-line parser (documented in docs/cli.md)."""
    ap = argparse.ArgumentParser(prog="symmoor", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"symmoor {__version__}")
    _verbosity_options(ap, 0)
    sub = ap.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="storm time-domain runs of a case (default: the paper's spar)")
    run.add_argument("case", nargs="?", default=None,
                     help="case file (TOML); default: the embedded OMAE2010-20040 spar")
    run.add_argument("--model", nargs="+", metavar="MODEL", choices=ROPE_MODELS,
                     help="rope models: static storm dual sls wiechert creep (default: the case's, "
                          "the paper's four)")
    run.add_argument("--duration", type=_number("--duration", positive=True), metavar="S",
                     help="simulated time [s] (default 10800)")
    run.add_argument("--seed", metavar="N|N-M", type=_option_type(parse_seeds, "--seed"),
                     help="seed or range, e.g. 1 or 1-8 (default 1)")
    run.add_argument("--break", dest="breaks", action="append", metavar="LINE@TIME",
                     type=_option_type(parse_break, "--break"),
                     help="line LINE breaks at TIME [s], e.g. 9@2350 (repeatable)")
    run.add_argument("--transient", type=_number("--transient", nonnegative=True), metavar="S",
                     help="start-up time left out of the statistics [s] (default 1200)")
    run.add_argument("--out", default="results", help="output folder (default: results)")
    run.add_argument("--units", choices=("si", "imperial"),
                     help="units of the report, console and figures (default: the case file's own)")
    run.add_argument("--paper-checks", dest="paper_checks", action="store_true", default=None,
                     help="check the paper's statements (default: only for the paper's case)")
    run.add_argument("--no-paper-checks", dest="paper_checks", action="store_false")
    run.add_argument("--workers", type=_number("--workers", kind=int, positive=True),
                     help="parallel processes (default: the machine's cores available to "
                          "this process)")
    run.add_argument("--jit", dest="jit", action="store_true", default=None,
                     help="compile the model with CasADi JIT (needs gcc)")
    run.add_argument("--no-jit", dest="jit", action="store_false")
    run.set_defaults(func=_run)
    mat = sub.add_parser("material", help="the paper's material figures (Figs 2-7, 9-11)")
    mat.add_argument("--out", default="results/material", help="output folder")
    mat.set_defaults(func=_material)
    conv = sub.add_parser("convert", help="convert between a case file (.toml) and a MoorDyn v2 "
                          "input file (.dat/.txt); the direction comes from the suffixes")
    conv.add_argument("input", metavar="IN")
    conv.add_argument("output", metavar="OUT")
    conv.add_argument("--rest-from", metavar="CASE", default=None,
                      help="MoorDyn -> TOML: copy every section but [mooring] from this case file "
                           "('paper' = the embedded OMAE2010-20040 case); default: mooring only")
    conv.add_argument("--segment-length", type=float, default=50.0, metavar="M",
                      help="TOML -> MoorDyn: target MoorDyn segment length [m] (default 50)")
    conv.set_defaults(func=_convert)
    dyn = sub.add_parser("check-dynamics", help="drive MoorDyn's lines with a symmoor run's hull "
                         "motion and compare fairlead tensions")
    dyn.add_argument("case", nargs="?", default=None, help="case file (default: the paper's spar)")
    dyn.add_argument("--model", default="sls", help="symmoor rope model (default sls)")
    dyn.add_argument("--seed", default=1, type=int)
    dyn.add_argument("--duration", type=float, metavar="S",
                     help="symmoor run length [s] (default the case's, 10800)")
    dyn.add_argument("--window", type=float, default=600.0, metavar="S",
                     help="compared window around the largest line-1 tension [s] (default 600)")
    dyn.add_argument("--lead-in", type=float, default=600.0, metavar="S",
                     help="MoorDyn runs this long before the window [s] (default 600 = 5 tau)")
    dyn.add_argument("--segment-length", type=float, default=50.0, metavar="M",
                     help="MoorDyn segment length [m] (default 50)")
    dyn.add_argument("--dt-coupling", type=float, default=0.1, metavar="S",
                     help="hull-motion step handed to MoorDyn [s] (default 0.1)")
    dyn.add_argument("--moordyn-rope", default="sls", choices=("sls", "static", "storm"),
                     help="MoorDyn polyester: its SLS (EA_s|EA_D) or elastic at AE_inf / E0A")
    dyn.add_argument("--unrelaxed", action="store_true",
                     help="keep MoorDyn's own (unrelaxed) initial state of the SLS lines")
    dyn.add_argument("--jit", dest="jit", action="store_true", default=None)
    dyn.add_argument("--no-jit", dest="jit", action="store_false")
    dyn.add_argument("--out", default="results/dynamic_lines", help="output folder")
    dyn.set_defaults(func=_check_dynamics)
    add_tau_command(sub)
    add_linearize_command(sub)
    add_sweep_command(sub)
    chk = sub.add_parser("check", help="print a case as symmoor reads it and warn about "
                                       "implausible inputs")
    chk.add_argument("case", nargs="?", default=None,
                     help="case file (TOML); default: the embedded OMAE2010-20040 spar")
    chk.add_argument("--units", choices=("si", "imperial"),
                     help="the user's units shown beside SI (default: the case file's own)")
    chk.set_defaults(func=_check)
    for p in sub.choices.values():      # -q/-v after the command too; SUPPRESS keeps the global
        _verbosity_options(p, argparse.SUPPRESS)
    return ap


def _set_verbosity(args: argparse.Namespace) -> None:
    level = int(args.verbose or 0) - int(args.quiet or 0)
    _VERBOSITY[0] = level
    logging.basicConfig(format="symmoor: %(levelname)s: %(message)s",
                        level=logging.ERROR if level < 0 else logging.WARNING if level == 0
                        else logging.INFO if level == 1 else logging.DEBUG)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``symmoor`` console command; returns the exit code (module docstring).

    ``--out`` is checked before any computation (:func:`symmoor.results.check_output_folder`);
    SIGINT/SIGTERM end with ``symmoor: interrupted`` (:mod:`symmoor.interrupts`); anything
    unforeseen with ``symmoor: internal error: <type>: <message>`` and exit code 1.
    """
    args = build_parser().parse_args(argv)       # usage errors exit 2 here (argparse)
    _set_verbosity(args)
    restore = install()
    out = getattr(args, "out", None)
    created: list[Path] = []

    def discard() -> None:
        # a command that writes into --out directly leaves nothing behind when it fails
        for p in created:
            if p.is_dir():
                shutil.rmtree(p, ignore_errors=True)

    def interrupted(signum: int) -> int:
        discard()
        print("symmoor: interrupted" + (" (SIGTERM)" if signum == 15 else "")
              + "; no results written", file=sys.stderr)
        return EXIT_INTERRUPT if signum == 2 else 128 + signum

    try:
        if out is not None:
            p = check_output_folder(out, own=("runs.csv",) if args.command == "sweep" else ())
            if not p.exists():
                created.append(p)
        rc = args.func(args)
        if out is not None and args.command != "run" and Path(out).is_dir():
            write_marker(out, args.command)
        return rc
    except KeyboardInterrupt as err:
        return interrupted(getattr(err, "signum", 2))
    except RunFailures as err:                  # partial result: the folder stays
        if (sig := pending()) is not None:
            return interrupted(sig)
        print(f"symmoor: error: {err}", file=sys.stderr)
        return EXIT_DOMAIN
    except (SymmoorError, ValueError) as err:
        if (sig := pending()) is not None:
            return interrupted(sig)
        discard()
        print(f"symmoor: error: {err}", file=sys.stderr)
        return EXIT_DOMAIN
    except Exception as err:                    # last resort: never a traceback
        # a signal whose Interrupted was raised inside a C extension's call comes out as that
        # call's error (e.g. SystemError: "DM.__array__ returned a result with an exception
        # set"): the signal received decides, as for a KeyboardInterrupt
        if (sig := pending()) is not None:
            return interrupted(sig)
        discard()
        msg = " ".join(str(err).split())[:500]
        print(f"symmoor: internal error: {type(err).__name__}: {msg}", file=sys.stderr)
        return EXIT_DOMAIN
    finally:
        restore()


if __name__ == "__main__":
    sys.exit(main())
