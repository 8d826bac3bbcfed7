"""Dynamic-line check: symmoor's quasi-static (table) lines against MoorDyn's lumped-mass lines.

:func:`dynamic_lines` takes the hull motion of a symmoor storm run over a window (by default
the 600 s around the largest line-1 tension), drives MoorDyn's lines with it through the
``moordyn`` Python package (the file :func:`symmoor.io.moordyn.write` writes, one coupled
body carrying every fairlead) and compares each fairlead's tension with symmoor's: the ratio of
the maxima and of the standard deviations over the window, per line.

MoorDyn's start-up. MoorDyn's initial-condition solver starts a viscoelastic (``EA_s|EA_D``)
segment with its whole stretch on the static spring (``dl_1 = dl``), i.e. with the dashpot
unrelaxed; with ``tau = 120 s`` the line then relaxes over minutes and its at-rest tension
drifts (measured on the paper case: +4e-4 of the pretension at t = 0, -1.1e-3 after 20 s,
and further). :class:`MoorDynLines` therefore relaxes a copy of the file whose relaxation time
is short (``relax_tau``, 1 s) at the starting pose, saves MoorDyn's state and loads it into
the real file (same layout, only ``BA_s`` differs), so that the run starts from the relaxed
state symmoor's SLS starts from. :func:`at_rest` reports both starts against symmoor.

Fairlead tension. MoorDyn's ``GetLineFairTen`` is the tension of the top segment, which lacks
the weight of the end node's half segment (1.3 % of the paper's pretension with 50-m chain
segments); the tension compared here is the magnitude of the force of the line on its
fairlead point (``GetPointForce``), the quantity symmoor's catenary gives.

Rotations. symmoor's pose uses ``R = Rz(yaw) Ry(pitch) Rx(roll)``; MoorDyn's coupled body
``R = Rx(a) Ry(b) Rz(c)``; the angles are converted exactly (scipy, intrinsic ``XYZ``).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import sys
import tempfile
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation

from ..catenary import solve_line
from ..errors import CaseError, SolverError
from ..io.moordyn import write_moordyn_text
from ..kinematics import DOFS, rotation_matrix
from ..plots.dynamic_lines import tension_comparison
from ..settings import ROPE_MODELS
from ..storm import run_storm

__all__ = [
    "DynamicLineCheck",
    "MoorDynLines",
    "at_rest",
    "dynamic_lines",
    "elastic_copy",
    "moordyn_pose",
]


@contextlib.contextmanager
def _quiet(log_path: Path):
    """Send the C library's stdout/stderr (MoorDyn prints its set-up) to ``log_path``."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    with open(log_path, "ab") as fh:
        os.dup2(fh.fileno(), 1)
        os.dup2(fh.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])


def moordyn_pose(pose) -> np.ndarray:
    """MoorDyn coupled-body coordinates ``(x, y, z, a, b, c)`` of symmoor poses (6,) or (n, 6).

    symmoor ``R = Rz(yaw) Ry(pitch) Rx(roll)`` equals MoorDyn's ``Rx(a) Ry(b) Rz(c)``.
    """
    pose = np.atleast_2d(np.asarray(pose, float))
    R = np.array([rotation_matrix(*p[3:6]) for p in pose])
    ang = Rotation.from_matrix(R).as_euler("XYZ")
    out = np.hstack([pose[:, :3], ang])
    return out[0] if np.ndim(pose) == 2 and out.shape[0] == 1 else out


def elastic_copy(mooring, stiffness: str = "static"):
    """The mooring with its viscoelastic segments made elastic at the ``static`` (AE_inf) or
    ``storm`` (E0A) stiffness."""
    segs = lambda ln: tuple(replace(s, E0A=None, tau=None, EA=s.EA if stiffness == "static" else s.E0A)
                            if s.E0A is not None else s for s in ln.segments)
    return replace(mooring, lines=tuple(replace(ln, segments=segs(ln)) for ln in mooring.lines))


class MoorDynLines:
    """MoorDyn's lines of a symmoor mooring, coupled to one body moved by the hull pose.

    Parameters
    ----------
    mooring
        :class:`~symmoor.mooring.MooringSpec`.
    pose0
        symmoor pose (6,) [m, rad] at which the lines start at rest.
    segment_length
        Target MoorDyn segment length [m].
    relax
        Start from MoorDyn's state relaxed with a short-tau copy (see the module docstring);
        ``False`` keeps MoorDyn's own (unrelaxed) initial state.
    relax_tau
        Relaxation time of the copy [s]; it is held at ``pose0`` for ``20 relax_tau``.
    workdir
        Folder for MoorDyn's files and log (default a temporary folder, removed on close).
    """

    def __init__(self, mooring, pose0=None, *, segment_length: float = 50.0, relax: bool = True,
                 relax_tau: float = 1.0, workdir: str | Path | None = None):
        try:
            import moordyn
        except ImportError:
            raise CaseError("the dynamic-line check needs the moordyn package "
                            "(pip install moordyn)") from None
        self._md = moordyn
        self.mooring = mooring
        self._own = workdir is None
        self.workdir = Path(tempfile.mkdtemp(prefix="symmoor_md_")) if workdir is None else Path(workdir)
        self.workdir.mkdir(parents=True, exist_ok=True)
        self.log = self.workdir / "moordyn.log"
        self.path = self.workdir / "lines.dat"
        pose0 = np.zeros(6) if pose0 is None else np.asarray(pose0, float)
        self.path.write_text(write_moordyn_text(mooring, segment_length=segment_length, pose=pose0))
        self.x0 = moordyn_pose(pose0)
        v0 = np.zeros(6)
        visco = any(s.E0A is not None for ln in mooring.lines for s in ln.segments)
        self.relaxed = bool(relax and visco)
        with _quiet(self.log):
            if self.relaxed:
                short = self.workdir / "lines_short_tau.dat"
                short.write_text(write_moordyn_text(mooring, segment_length=segment_length, pose=pose0,
                                                    taus={ln.name: relax_tau for ln in mooring.lines}))
                s = self._create(short)
                self._check(moordyn.Init(s, self.x0, v0), "initial condition of the short-tau copy")
                dt, t = relax_tau / 2.0, 0.0
                try:
                    for _ in range(40):
                        moordyn.Step(s, self.x0, v0, t, dt)
                        t += dt
                except RuntimeError as err:
                    raise SolverError(f"MoorDyn failed relaxing the short-tau copy at t = {t:g} s "
                                      f"({err}; see {self.log}); try shorter segments") from None
                state = self.workdir / "relaxed.state"
                moordyn.Save(s, str(state))
                moordyn.Close(s)
                self.system = self._create(self.path)
                self._check(moordyn.Init_NoIC(self.system, self.x0, v0), "initialisation")
                moordyn.Load(self.system, str(state))
            else:
                self.system = self._create(self.path)
                self._check(moordyn.Init(self.system, self.x0, v0), "initial condition")
        # fairlead point of each line: the writer numbers points line by line, anchor first
        self._fair, pid = [], 0
        for ln in mooring.lines:
            pid += len(ln.segments) + 1
            self._fair.append(moordyn.GetPoint(self.system, pid))
        self.t = 0.0

    def _create(self, path):
        s = self._md.Create(str(path))
        if s is None:
            raise SolverError(f"MoorDyn could not load {path} (see {self.log})")
        return s

    def _check(self, rc, what):
        if rc not in (0, None):
            raise SolverError(f"MoorDyn {what} failed with code {rc} (see {self.log})")

    def fairlead_tensions(self) -> np.ndarray:
        """Magnitude of each line's force on its fairlead point [N] (n_lines,)."""
        return np.array([np.linalg.norm(self._md.GetPointForce(p)) for p in self._fair])

    def step(self, x0, x1, dt: float) -> None:
        """Advance by ``dt`` [s] while the body moves linearly from MoorDyn coordinates x0 to x1."""
        v = (np.asarray(x1) - np.asarray(x0)) / dt
        try:
            with _quiet(self.log):
                self._md.Step(self.system, list(x0), list(v), self.t, dt)
        except RuntimeError as err:
            tail = self.log.read_text(errors="replace").strip().splitlines()[-3:]
            raise SolverError(f"MoorDyn failed at t = {self.t:g} s ({err}): {' | '.join(tail)[-400:]}") from None
        self.t += dt

    def close(self) -> None:
        """Free MoorDyn and remove the temporary folder."""
        if getattr(self, "system", None) is not None:
            with _quiet(self.log):
                self._md.Close(self.system)
            self.system = None
        if self._own:
            shutil.rmtree(self.workdir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def at_rest(mooring, *, segment_length: float = 50.0, hold: float = 20.0) -> dict:
    """Fairlead tensions at rest: symmoor's pretensions and MoorDyn's, relaxed and unrelaxed start.

    Returns ``{"symmoor": [N], "moordyn_relaxed": [N], "moordyn_unrelaxed": [N]}`` after
    ``hold`` seconds at rest (the unrelaxed start only for viscoelastic lines), and the largest
    relative differences ``"relaxed_error"``, ``"unrelaxed_error"``.
    """
    pre = np.array([ln.pretension for ln in mooring.lines])
    out = {"symmoor": pre.tolist(), "hold_s": hold, "segment_length_m": segment_length}
    for key, relax in (("relaxed", True), ("unrelaxed", False)):
        with MoorDynLines(mooring, segment_length=segment_length, relax=relax) as md:
            x = md.x0
            T0 = md.fairlead_tensions()
            n = max(1, round(hold / 0.5))
            for _ in range(n):
                md.step(x, x, hold / n)
            T = md.fairlead_tensions()
        out[f"moordyn_{key}_start"] = T0.tolist()
        out[f"moordyn_{key}"] = T.tolist()
        out[f"{key}_error"] = float(np.max(np.abs(T / pre - 1.0)))
    return out


@dataclass
class DynamicLineCheck:
    """Fairlead tensions of symmoor and MoorDyn over one window of a symmoor run (SI).

    Attributes
    ----------
    t
        Times [s] of the symmoor run within the window.
    symmoor, moordyn
        Tensions [N], shape ``(n_lines, len(t))``.
    lines
        Line names.
    max_ratio, std_ratio
        MoorDyn over symmoor, per line: maxima and standard deviations over the window.
    settings
        What was run (model, seed, window, lead-in, segment length, time steps).
    at_rest
        Start-up: symmoor's and MoorDyn's tensions at the window's starting pose.
    """

    t: np.ndarray
    symmoor: np.ndarray
    moordyn: np.ndarray
    lines: list[str]
    max_ratio: np.ndarray
    std_ratio: np.ndarray
    settings: dict
    at_rest: dict = field(default_factory=dict)

    def table(self) -> list[dict]:
        """One row per line: max and std of both codes [N] and their ratios."""
        rows = []
        for i, name in enumerate(self.lines):
            rows.append({"line": name, "max_symmoor": float(self.symmoor[i].max()),
                         "max_moordyn": float(self.moordyn[i].max()), "max_ratio": float(self.max_ratio[i]),
                         "std_symmoor": float(self.symmoor[i].std()), "std_moordyn": float(self.moordyn[i].std()),
                         "std_ratio": float(self.std_ratio[i])})
        return rows

    def report(self) -> str:
        """Markdown section: settings, start-up and the per-line table."""
        s = self.settings
        lines = ["# Dynamic-line check: symmoor vs MoorDyn", "",
                 (f"symmoor rope model `{s['model']}`, seed {s['seed']}; window {s['t_start']:.1f}-"
                 f"{s['t_end']:.1f} s ({s['window']:.0f} s around the largest line-1 tension at "
                 f"{s['t_peak']:.1f} s), MoorDyn driven from {s['t_moordyn_start']:.1f} s (lead-in "
                 f"{s['lead_in']:.0f} s), segments of about {s['segment_length']:g} m, coupling step "
                 f"{s['dt_coupling']:g} s, MoorDyn rope `{s['moordyn_rope']}`."), "",
                 "MoorDyn starts at rest at the lead-in's first pose, from its state relaxed with a "
                 "short-tau copy (docs/interop.md)." if s.get("relaxed") else
                 "MoorDyn starts from its own initial condition (unrelaxed dashpot).", ""]
        if self.at_rest:
            a = self.at_rest
            lines += [(f"MoorDyn's start (t = {a['t']:.1f} s): line-1 tension {a['moordyn'][0] / 1e6:.4f} MN "
                       f"against symmoor's static catenary at that pose {a['symmoor'][0] / 1e6:.4f} MN "
                       f"(largest relative difference over the lines {a['error']:.2e}); symmoor's "
                       f"`{s['model']}` run had {a['symmoor_run'][0] / 1e6:.4f} MN there (its rope "
                       f"memory, which MoorDyn's lead-in lets fade)."), ""]
        lines += [("| line | max symmoor [MN] | max MoorDyn [MN] | max ratio | std symmoor [MN] | "
                  "std MoorDyn [MN] | std ratio |"), "|---|---|---|---|---|---|---|"]
        for r in self.table():
            lines.append(f"| {r['line']} | {r['max_symmoor'] / 1e6:.3f} | {r['max_moordyn'] / 1e6:.3f} | "
                         f"{r['max_ratio']:.3f} | {r['std_symmoor'] / 1e6:.4f} | {r['std_moordyn'] / 1e6:.4f} | "
                         f"{r['std_ratio']:.3f} |")
        return "\n".join(lines) + "\n"

    def write(self, out: str | Path) -> dict:
        """``dynamic_lines.csv``, ``dynamic_lines.json``, ``dynamic_lines.md`` and the figure
        ``dynamic_lines.png`` in ``out``; returns the JSON content."""
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        cols = ["t"] + [f"symmoor_{n}" for n in self.lines] + [f"moordyn_{n}" for n in self.lines]
        data = np.column_stack([self.t, self.symmoor.T, self.moordyn.T])
        np.savetxt(out / "dynamic_lines.csv", data, delimiter=",", header=",".join(cols), comments="")
        summary = {"settings": self.settings, "lines": self.table(), "at_rest": self.at_rest,
                   "figure": str(out / "dynamic_lines.png")}
        (out / "dynamic_lines.json").write_text(json.dumps(summary, indent=1))
        (out / "dynamic_lines.md").write_text(self.report())
        tension_comparison(self, out / "dynamic_lines.png")
        return summary


def dynamic_lines(case, run=None, *, model: str = "sls", seed: int = 1, window: float = 600.0,
                  lead_in: float = 600.0, duration: float | None = None, segment_length: float = 50.0,
                  dt_coupling: float = 0.1, moordyn_rope: str = "sls", relax: bool = True,
                  jit: bool | None = None, progress=None) -> DynamicLineCheck:
    """Drive MoorDyn's lines with the hull motion of a symmoor run and compare fairlead tensions.

    Parameters
    ----------
    case
        :class:`~symmoor.case.Case`.
    run
        A :class:`symmoor.storm.Run` of ``case`` (default: one is made, rope model ``model``,
        ``seed``, ``duration`` (default the case's run duration)).
    window
        Length of the compared window [s], centred on the largest line-1 tension after the
        case's transient (clipped to the run).
    lead_in
        MoorDyn runs this long before the window [s], starting at rest, relaxed, at the pose
        then (or at the run's start, where symmoor's lines start relaxed too), so that its
        rope states forget their start: the SLS memory fades as ``exp(-t / tau)``, 0.7 % after
        the default 600 s = 5 tau of the paper's rope.
    segment_length
        Target MoorDyn segment length [m].
    dt_coupling
        Step of the hull motion handed to MoorDyn [s] (the pose is interpolated with cubic
        splines of the run's output; MoorDyn sub-steps with its own ``dtM``).
    moordyn_rope
        ``sls``: MoorDyn's viscoelastic model for the polyester (EA_s|EA_D); ``static`` /
        ``storm``: elastic at AE_inf / E0A.
    relax
        Start MoorDyn from its relaxed state (see :class:`MoorDynLines`).
    """
    if model not in ROPE_MODELS:
        raise CaseError(f"model {model!r} is not one of {', '.join(ROPE_MODELS)}")
    if moordyn_rope not in ("sls", "static", "storm"):
        raise CaseError(f"moordyn_rope {moordyn_rope!r} is not one of sls, static, storm")
    for name, v in (("window", window), ("segment_length", segment_length), ("dt_coupling", dt_coupling)):
        if not (isinstance(v, (int, float)) and v > 0 and math.isfinite(v)):
            raise CaseError(f"{name} must be a positive number, got {v!r}")
    if not (lead_in >= 0):
        raise CaseError(f"lead_in must not be negative, got {lead_in!r}")
    s = case.run
    if run is None:
        dur = float(duration) if duration is not None else s.duration
        tr = min(s.transient, dur / 3)
        s = replace(s, models=(model,), seeds=(int(seed),), duration=dur, transient=tr,
                     jit=s.jit if jit is None else bool(jit), breaks=())
        _, runs = run_storm(case, s, progress=progress)
        run = runs[0]
    t, ser = np.asarray(run.t), run.series
    n = len(case.mooring.lines)
    transient = min(s.transient, t[-1] / 3)
    after = t >= transient
    k_peak = int(np.flatnonzero(after)[np.argmax(ser["tension_1"][after])])
    t_peak = float(t[k_peak])
    t0 = max(float(t[0]) + lead_in, t_peak - window / 2)
    t1 = min(float(t[-1]), t0 + window)
    t0 = max(float(t[0]) + lead_in, t1 - window)
    if t1 - t0 < 0.5 * window:
        raise CaseError(f"the run ({t[0]:g}-{t[-1]:g} s) is too short for a {window:g}-s window "
                        f"after a {lead_in:g}-s lead-in")
    t0 = float(t[np.searchsorted(t, t0 - 1e-9)])
    t1 = float(t[np.searchsorted(t, t1 + 1e-9) - 1])
    pose = np.column_stack([ser[d] for d in DOFS])
    spline = CubicSpline(t, pose, axis=0)
    lead = dt_coupling * round(min(lead_in, t0 - float(t[0])) / dt_coupling)
    tm0 = t0 - lead
    mooring = case.mooring if moordyn_rope == "sls" else elastic_copy(case.mooring, moordyn_rope)
    keep = (t >= t0 - 1e-9) & (t <= t1 + 1e-9)
    tw = t[keep]
    idx = np.rint((tw - tm0) / dt_coupling).astype(int)
    nsteps = int(idx[-1])
    grid = tm0 + dt_coupling * np.arange(nsteps + 1)
    if np.max(np.abs(grid[idx] - tw)) > 1e-6:
        raise CaseError(f"dt_coupling {dt_coupling:g} s must divide the run's output interval "
                        f"({t[1] - t[0]:g} s)")
    want: dict[int, list[int]] = {}
    for j, k in enumerate(idx):
        want.setdefault(int(k), []).append(j)
    P = spline(grid)
    # MoorDyn starts at rest: blend the motion in over the lead-in's first part (smoothstep),
    # so that the fairleads do not start with a velocity jump
    ramp = min(10.0, 0.5 * (t0 - tm0))
    if ramp > 0:
        w = np.clip((grid - tm0) / ramp, 0.0, 1.0)
        w = (w * w * (3.0 - 2.0 * w))[:, None]
        P = P[0] + w * (P - P[0])
    X = moordyn_pose(P)
    md_T = np.zeros((n, tw.size))
    with MoorDynLines(mooring, spline(tm0), segment_length=segment_length, relax=relax) as md:
        T_start = md.fairlead_tensions()
        for j in want.get(0, []):
            md_T[:, j] = T_start
        for k in range(nsteps):
            md.step(X[k], X[k + 1], dt_coupling)
            if k + 1 in want:
                Tk = md.fairlead_tensions()
                for j in want[k + 1]:
                    md_T[:, j] = Tk
            if progress and (k + 1) % max(1, nsteps // 10) == 0:
                progress(f"  MoorDyn: t = {grid[k + 1]:7.1f} s of {grid[-1]:.1f} s")
    sym_T = np.array([ser[f"tension_{i + 1}"][keep] for i in range(n)])
    pre0 = _symmoor_at(case.mooring, spline(tm0))
    settings = {"model": model, "seed": int(run.seed), "window": float(t1 - t0), "t_start": float(t0),
                "t_end": float(t1), "t_peak": t_peak, "lead_in": float(t0 - tm0),
                "t_moordyn_start": float(tm0), "segment_length": float(segment_length),
                "dt_coupling": float(dt_coupling), "moordyn_rope": moordyn_rope, "relaxed": bool(relax)}
    k0 = int(np.argmin(np.abs(t - tm0)))
    run_T0 = np.array([ser[f"tension_{i + 1}"][k0] for i in range(n)])
    rest = {"t": float(tm0), "pose": spline(tm0).tolist(), "symmoor": pre0.tolist(),
            "symmoor_run": run_T0.tolist(), "moordyn": T_start.tolist(),
            "error": float(np.max(np.abs(T_start / pre0 - 1.0)))}
    return DynamicLineCheck(tw, sym_T, md_T, [ln.name for ln in case.mooring.lines],
                            md_T.max(axis=1) / sym_T.max(axis=1), md_T.std(axis=1) / sym_T.std(axis=1),
                            settings, rest)


def _symmoor_at(mooring, pose) -> np.ndarray:
    """Quasi-static (static-stiffness catenary) fairlead tensions [N] at a pose."""
    T = []
    for ln in mooring.lines:
        r, h = mooring.span(ln, pose)
        T.append(solve_line(ln.items, r, h, mooring.cb, **ln.catenary_kwargs).tension)
    return np.array(T)
