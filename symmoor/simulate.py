"""Time integration of any :class:`~symmoor.dae.Dae` with IDAS on an output grid.

Inputs ``u`` are given at the output times and either held over each interval (``"hold"``)
or interpolated linearly inside it (``"linear"``, exact piecewise-linear forcing, done by
carrying the interval's start value, slope and start time as held integrator inputs).
Consistent initial algebraic values come from an explicit Newton rootfinder on the same
Function. Parameter switches at given times (a line breaking) restart the integrator with
the states carried over unchanged and the algebraic variables re-solved.
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
import sys
import tempfile
import threading
import time as _time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from .dae import Dae
from .errors import SolverError
from .interrupts import check as check_interrupt

__all__ = ["SimResult", "simulate", "consistent_z", "Switch", "Chunk", "chunks", "restart_times",
           "windowed", "chunk_inputs", "chunk_integrator", "call_chunk", "input_matrix",
           "evaluate_outputs", "output_rows", "output_slices"]

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Switch:
    """Parameter change at time ``t`` [s]: ``{qualified parameter name: new value}``."""

    t: float
    values: Mapping[str, float]


@dataclass(frozen=True)
class SimResult:
    """Trajectories on the output grid; rows are times.

    Attributes
    ----------
    t
        Output times [s], shape ``(n,)``.
    x, z, out
        States, algebraic variables and outputs, shapes ``(n, nx)``, ``(n, nz)``, ``(n, nout)``.
    p
        Parameter vector in force at the start.
    dae
        The model, for names and units.
    stats
        Solver statistics summed over integrator calls (``nsteps``, ``nfevals``, ...).
    wall_s
        Wall time of the integrator calls [s]: IDAS alone (building, argument and result
        copies, message capture and output evaluation excluded).
    outputs
        The outputs held in ``out``, in model order (``None``: every output of the model;
        see :func:`simulate`'s ``outputs``).
    outputs_s
        Wall time of evaluating the outputs at the output times [s].
    """

    t: np.ndarray
    x: np.ndarray
    z: np.ndarray
    out: np.ndarray
    p: np.ndarray
    dae: Dae
    stats: dict = field(default_factory=dict)
    wall_s: float = 0.0
    outputs: tuple[str, ...] | None = None
    outputs_s: float = 0.0

    def __getitem__(self, name: str) -> np.ndarray:
        """Time series of a state, algebraic variable or output by qualified name."""
        kind, sl = self.dae.find(name)
        if kind in ("p", "u"):
            raise KeyError(f"{name!r} is a {kind!r} entry; SimResult holds x, z and out")
        if kind == "out" and self.outputs is not None:
            if name not in self.outputs:
                raise KeyError(f"output {name!r} was not evaluated in this run (outputs= "
                               f"{', '.join(self.outputs)})")
            sl = output_slices(self.dae, self.outputs)[name]
        arr = {"x": self.x, "z": self.z, "out": self.out}[kind][:, sl]
        return arr[:, 0] if arr.shape[1] == 1 else arr


def consistent_z(dae: Dae, x, p, u, t: float = 0.0, z_guess=None) -> np.ndarray:
    """Algebraic values that satisfy ``alg(x, z, p, u, t) = 0``, by Newton on the model Function.

    Raises
    ------
    SolverError
        When Newton does not converge; the message gives the residual names.
    """
    nz = dae.size("z")
    if nz == 0:
        return np.zeros(0)
    z = ca.MX.sym("z", nz)
    _, alg, _ = dae.f(ca.DM(x), z, ca.DM(p), ca.DM(u), t)
    rf = ca.rootfinder("z0", "newton", ca.Function("g", [z], [alg]),
                       {"abstol": 1e-10, "max_iter": 100, "error_on_fail": True})
    guess = dae.vector("z") if z_guess is None else np.asarray(z_guess, float)
    try:
        return np.asarray(rf(guess)).ravel()
    except RuntimeError as err:
        raise SolverError(f"no consistent algebraic state for model {dae.name!r} at t = {t} s "
                          f"(algebraic variables {list(dae.names['z'])}): {err}") from None


@contextlib.contextmanager
def _c_stderr():
    """Capture what C code (SUNDIALS) writes to file descriptor 2 (the caller logs it).

    IDAS reports the time it reached only there ("At t = ..., mxstep steps taken ...").
    """
    box: dict = {}
    try:
        fd = sys.stderr.fileno()
    except (AttributeError, OSError, ValueError):
        yield box
        return
    tmp = _capture_file()
    sys.stderr.flush()
    saved = os.dup(fd)
    os.dup2(tmp.fileno(), fd)
    try:
        yield box
    finally:
        sys.stderr.flush()
        os.dup2(saved, fd)
        os.close(saved)
        tmp.seek(0)
        box["text"] = tmp.read().decode(errors="replace")
        tmp.seek(0)
        tmp.truncate()


_CAPTURE: dict = {}


def _capture_file():
    """This process's and thread's empty temporary file for :func:`_c_stderr` (one file reused
    by every chunk instead of one created per chunk; a forked child, which would share the
    parent's file offset, makes its own)."""
    key = (os.getpid(), threading.get_ident())
    tmp = _CAPTURE.get(key)
    if tmp is None:
        for k in [k for k in _CAPTURE if k[0] != key[0]]:
            del _CAPTURE[k]             # a forked parent's files
        tmp = _CAPTURE[key] = tempfile.TemporaryFile(mode="w+b")
    return tmp


def _time_reached(msg: str) -> float | None:
    """Last time IDAS reports in its diagnostics (``"At t = 0.999984, ..."``), or ``None``."""
    m = re.findall(r"\bt\s*=\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)", msg)
    return float(m[-1]) if m else None


def _diagnostic(text: str) -> str:
    """The last IDAS diagnostic line of captured solver output (CasADi warnings skipped)."""
    lines = [ln.strip() for ln in text.splitlines()
             if ln.strip() and not ln.lstrip().startswith("CasADi -")]
    return lines[-1] if lines else ""


def _regrid(U: np.ndarray, t_user: np.ndarray, t: np.ndarray, u_mode: str) -> np.ndarray:
    """Inputs given on ``t_user`` carried to the finer grid ``t`` (switch times added)."""
    if U.shape[1] == 0:
        return np.zeros((len(t), 0))
    if u_mode == "hold":
        return U[np.searchsorted(t_user, t, side="right") - 1]
    return np.column_stack([np.interp(t, t_user, U[:, j]) for j in range(U.shape[1])])


def input_matrix(dae: Dae, t: np.ndarray, u) -> np.ndarray:
    """Inputs as an ``(n_t, nu)`` array from defaults, a mapping or an array."""
    nu = dae.size("u")
    if u is None or isinstance(u, Mapping):
        base = dae.vector("u", {k: v for k, v in (u or {}).items() if np.size(v) == 1}) if nu else \
            np.zeros(0)
        U = np.tile(base, (len(t), 1))
        for k, v in (u or {}).items():
            if np.size(v) != 1:
                v = np.asarray(v, float)
                if v.shape[0] != len(t):
                    raise ValueError(f"input {k!r}: {v.shape[0]} values for {len(t)} output times")
                U[:, dae.index("u", k)] = v.reshape(len(t), -1)
        return U
    U = np.asarray(u, float)
    if U.shape != (len(t), nu):
        raise ValueError(f"inputs must have shape (n_times, nu) = ({len(t)}, {nu}), got {U.shape}")
    return U


def restart_times(dae: Dae, t: np.ndarray, U: np.ndarray, u_mode: str,
                  switch_times: Sequence[float] = ()) -> list[float]:
    """Times where :func:`simulate` restarts IDAS: start, parameter switches, the times where a
    held input jumps (with algebraic variables, which jump with it) and the end [s]."""
    nz, nu = dae.size("z"), dae.size("u")
    jumps = t[1:-1][np.any(U[1:-1] != U[:-2], axis=1)] if (nz and nu and u_mode == "hold") \
        else np.zeros(0)
    return [float(b) for b in np.union1d(np.r_[t[0], list(switch_times), jumps], [t[-1]])]


@dataclass(frozen=True)
class Chunk:
    """One integrator call of a run: output rows ``j0 .. j1`` (``grid = t[j0:j1 + 1]``) inside
    the restart segment ``segment`` (rows ``i0 .. i1``, from :func:`restart_times`)."""

    segment: int
    i0: int
    i1: int
    j0: int
    j1: int
    grid: np.ndarray

    @property
    def restarts(self) -> bool:
        """True for the first chunk of a restart segment after the first (IDAS restarts here)."""
        return self.segment > 0 and self.j0 == self.i0


def chunks(t: np.ndarray, bounds: Sequence[float], chunk_steps: int) -> Iterator[Chunk]:
    """The chunk/restart driver shared by :func:`simulate` and the sensitivity runs
    (:func:`symmoor.sensitivity.simulate_sensitivity`): restart segments between the
    ``bounds`` [s] (:func:`restart_times`), each cut into calls of ``chunk_steps`` intervals."""
    for k in range(len(bounds) - 1):
        i0 = int(np.searchsorted(t, bounds[k]))
        i1 = int(np.searchsorted(t, bounds[k + 1]))
        for j0 in range(i0, i1, chunk_steps):
            j1 = min(j0 + chunk_steps, i1)
            yield Chunk(k, i0, i1, j0, j1, t[j0:j1 + 1])


def windowed(dae: Dae, pvec: np.ndarray, windows, t0: float, t1: float) -> np.ndarray:
    """``pvec`` with the forcing windows of the chunk ``[t0, t1]`` applied (a copy), or
    ``pvec`` itself when ``windows`` is ``None``."""
    if windows is None:
        return pvec
    pw = pvec.copy()
    for name, val in windows(t0, t1).items():
        pw[dae.index("p", name)] = val
    return pw


def chunk_inputs(U: np.ndarray, grid: np.ndarray, j0: int, j1: int, u_mode: str):
    """The integrator input ``u`` of the chunk of output rows ``j0 .. j1`` (columns per interval)."""
    Uk = U[j0:j1]
    if u_mode == "linear":
        slope = (U[j0 + 1:j1 + 1] - Uk) / np.diff(grid)[:, None]
        Uk = np.hstack([Uk, slope, grid[:-1, None]])
    return Uk.T if Uk.size else ca.DM(Uk.shape[1], len(grid) - 1)


def call_chunk(F: ca.Function, dae: Dae, grid: np.ndarray, t_end: float, **args) -> dict:
    """Call a chunk integrator (or its derivative) ``F(**args)`` over ``grid`` [s].

    SUNDIALS' messages are captured and logged; a failure raises :class:`SolverError` with the
    time reached and IDAS's message (``t_end`` [s]: the end of the whole run, for the text).
    """
    with _c_stderr() as captured:
        try:
            res, err = F(**args), None
        except RuntimeError as e:
            res, err = None, e
    text = captured.get("text", "")
    if err is not None:
        check_interrupt()           # Ctrl-C inside IDAS arrives as a RuntimeError: re-raise it
        diag = _diagnostic(text)
        reached = _time_reached(diag)
        if reached is not None:         # IDAS counts from the chunk's start: say run time
            diag = re.sub(r"\bt\s*=\s*[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?",
                          f"t = {reached + grid[0]:.6g} s (run time)", diag, count=1)
        where = (f"at t = {reached + grid[0]:.6g} s" if reached is not None else
                 f"between t = {grid[0]:g} s and t = {grid[-1]:g} s (time reached not reported)")
        flag = str(err).strip().splitlines()[-1]
        exc = SolverError(f"IDAS failed on model {dae.name!r} {where} of a run to "
                          f"t = {t_end:g} s: {flag}" + (f" [{diag}]" if diag else ""))
        exc.t_reached = None if reached is None else float(reached + grid[0])
        raise exc from None
    if text.strip():
        _log.warning("IDAS on model %r: %s", dae.name, text.strip()[-2000:])
    assert res is not None          # err is None: the call returned
    return res


_CACHE: dict = {}


def _integrator_key(dae: Dae, rel_grid: np.ndarray, u_mode: str, opts: Mapping) -> tuple:
    return (id(dae), u_mode, tuple(np.round(rel_grid, 12)), repr(sorted(opts.items())))


def cached_integrator(dae: Dae, rel_grid: np.ndarray, u_mode: str, opts: Mapping) -> ca.Function | None:
    """The chunk integrator of :func:`chunk_integrator` if it was built before, else ``None``."""
    hit = _CACHE.get(_integrator_key(dae, rel_grid, u_mode, opts))
    return hit[1] if hit is not None and hit[0] is dae else None


def chunk_integrator(dae: Dae, rel_grid: np.ndarray, u_mode: str, opts: Mapping) -> ca.Function:
    """IDAS over the relative grid ``rel_grid`` (starting at 0); the start time is the last
    parameter, so that one integrator serves every chunk of the same shape. Cached."""
    key = _integrator_key(dae, rel_grid, u_mode, opts)
    F = cached_integrator(dae, rel_grid, u_mode, opts)
    if F is not None:
        return F
    s = dae.symbols()
    t_loc = ca.MX.sym("t_local")
    t0 = ca.MX.sym("t_start")
    nu = dae.size("u")
    u_in = s["u"]
    u_of_t = s["u"]
    if u_mode == "linear":
        u_in = ca.MX.sym("u_aug", 2 * nu + 1)
        u_of_t = u_in[:nu] + (t0 + t_loc - u_in[2 * nu]) * u_in[nu:2 * nu]
    # inlined (always_inline): a call node would make every Jacobian evaluate the dense
    # derivative block with respect to all parameters (the forcing tables)
    ode, alg, _ = dae.f.call([s["x"], s["z"], s["p"], u_of_t, t0 + t_loc], True, False)
    d = {"x": s["x"], "z": s["z"], "p": ca.vertcat(s["p"], t0), "u": u_in, "t": t_loc,
         "ode": ode, "alg": alg}
    F = ca.integrator(f"{dae.name}_idas", "idas", d, 0.0, list(rel_grid[1:]), dict(opts))
    if len(_CACHE) > 64:
        _CACHE.clear()
    _CACHE[key] = (dae, F)
    return F


def _memory(a: np.ndarray) -> memoryview:
    """The memory of the column-major array ``a`` as a flat view (what a FunctionBuffer binds:
    the array itself, never a copy)."""
    flat = a.reshape(-1, order="F")
    if a.size and not np.shares_memory(flat, a):
        raise ValueError("a FunctionBuffer array must be column-major (Fortran) contiguous")
    return flat.data


class _Buffered:
    """A chunk integrator called through a ``casadi.FunctionBuffer`` bound to preallocated
    arrays: ``B(**args)`` sets the named ``inputs`` (the others are zero) and returns the
    ``outputs`` as arrays of the Function's shapes (copies; the others are not computed). It
    raises what the Function raises (IDAS failures as ``RuntimeError``) and saves the
    work-vector allocation and the DM conversions of a ``Function.__call__`` (about 1 ms per
    chunk with a 13,600-entry parameter vector)."""

    def __init__(self, F: ca.Function, inputs=("x0", "z0", "p", "u"), outputs=("xf", "zf")):
        self.F = F
        self.args = {n: np.zeros(F.size_in(n), order="F") for n in inputs}
        self.res = {n: np.zeros(F.size_out(n), order="F") for n in outputs}
        self.buf, self.trigger = F.buffer()
        for n, a in self.args.items():
            self.buf.set_arg(F.index_in(n), _memory(a))
        for n, a in self.res.items():         # the outputs not bound are not computed
            self.buf.set_res(F.index_out(n), _memory(a))
        self.lock = threading.Lock()
        self.last_s = 0.0       # wall time of the last call's integration (the trigger) [s]

    def __call__(self, **args) -> dict:
        with self.lock:
            for name, v in args.items():
                a = self.args[name]
                a[...] = np.reshape(np.asarray(v, float), a.shape, order="F")
            tic = _time.perf_counter()
            try:
                self.trigger()
            finally:
                self.last_s = _time.perf_counter() - tic
            return {k: v.copy() for k, v in self.res.items()}

    def stats(self) -> dict:
        """Statistics of the last call (the buffer's own memory)."""
        return self.buf.stats()


def _buffered(F: ca.Function) -> _Buffered:
    """The cached :class:`_Buffered` of the chunk integrator ``F``."""
    key = ("buffer", id(F))
    hit = _CACHE.get(key)
    if hit is not None and hit[0] is F:
        return hit[1]
    B = _Buffered(F)
    _CACHE[key] = (F, B)
    return B


_OUT_CHUNK = 128


def _selected_rows(dae: Dae, out: ca.MX, rows: Sequence[int]) -> ca.MX:
    """``out[rows]`` built from the pieces of the outputs those rows belong to, so that a
    Function of it computes only these outputs: indexing the whole ``out`` vector would keep
    every output's graph (and half the work of the run's outputs, the unused ones)."""
    offsets = [int(o) for o in np.cumsum([0, *dae.sizes["out"]])]
    scalars: list = []
    for piece in ca.vertsplit(out, offsets):
        scalars += ca.vertsplit(piece, 1) if piece.numel() > 1 else [piece]
    return ca.vertcat(*[scalars[r] for r in rows])


class _OutputBlock:
    """``out`` at ``size`` times in one call of one Function, evaluated through a
    ``casadi.FunctionBuffer`` bound to preallocated arrays.

    The Function is ``size`` explicit calls of the model's output expression (``f`` inlined,
    only the outputs asked for, expanded to SX where it can be) that share ONE parameter input. Neither
    ``Function.map`` with a non-repeated input (it replicates ``p`` ``size`` times in its work
    vector: ~15 us per time at 13,600 parameters) nor a per-call ``Function.__call__`` (work
    vector allocation and DM conversions, ~0.3-1 ms per call) is used.
    """

    def __init__(self, dae: Dae, jit_opts: Mapping | None, size: int,
                 rows: Sequence[int] | None = None):
        s = dae.symbols()
        _, _, out = dae.f.call([s["x"], s["z"], s["p"], s["u"], s["t"]], True, False)
        if rows is not None:
            out = _selected_rows(dae, out, rows)
        g = ca.Function(f"{dae.name}_out", [s["x"], s["z"], s["p"], s["u"], s["t"]], [out])
        try:        # scalar (SX) code: about 15 % faster here; the same numbers
            g = g.expand()
        except RuntimeError:
            pass    # a node without SX form (the forcing tables' index look-up): keep MX
        nx, nz, nu = dae.size("x"), dae.size("z"), dae.size("u")
        X, Z, U = (ca.MX.sym(n, m, size) for n, m in (("X", nx), ("Z", nz), ("U", nu)))
        P, T = ca.MX.sym("P", dae.size("p")), ca.MX.sym("T", 1, size)
        cols = [g(X[:, k], Z[:, k], P, U[:, k], T[0, k]) for k in range(size)]
        F = ca.Function(f"{dae.name}_out_block", [X, Z, P, U, T], [ca.horzcat(*cols)],
                        dict(jit_opts or {}))
        self.size, self.F, self.g = size, F, g
        self.args = [np.zeros((nx, size), order="F"), np.zeros((nz, size), order="F"),
                     np.zeros(dae.size("p")), np.zeros((nu, size), order="F"),
                     np.zeros((1, size), order="F")]
        self.res = np.zeros((out.numel(), size), order="F")
        self.buf, self.trigger = F.buffer()
        for i, a in enumerate(self.args):
            self.buf.set_arg(i, _memory(a))
        self.buf.set_res(0, _memory(self.res))
        self.lock = threading.Lock()

    def set_parameters(self, p) -> None:
        """Bind the parameter vector ``p`` for the following :meth:`evaluate` calls (hold
        :attr:`lock` across both)."""
        self.args[2][:] = p

    def evaluate(self, X, Z, U, t) -> np.ndarray:
        """Outputs ``(n, nout)`` at ``n <= size`` rows with the parameters last set (the rest of
        the block repeats the last row; hold :attr:`lock`)."""
        n = len(t)
        for a, v in zip(self.args[:2] + self.args[3:], (X, Z, U, np.reshape(t, (n, 1)))):
            if a.shape[0]:
                a[:, :n] = v.T
                a[:, n:] = v[-1:].T
        self.trigger()
        return self.res[:, :n].T.copy()


def output_rows(dae: Dae, outputs: Sequence[str] | None) -> list[int] | None:
    """Rows of the model's ``out`` vector holding the named ``outputs`` (model order;
    ``None``: all). An unknown name raises ``ValueError`` naming it."""
    if outputs is None:
        return None
    want = set(outputs)
    unknown = sorted(want - set(dae.names["out"]))
    if unknown:
        raise ValueError(f"outputs: {', '.join(map(repr, unknown))} is not an output of model "
                         f"{dae.name!r}")
    rows: list[int] = []
    for n in dae.names["out"]:
        if n in want:
            sl = dae.index("out", n)
            rows += range(sl.start, sl.stop)
    return rows


def output_slices(dae: Dae, outputs: Sequence[str]) -> dict[str, slice]:
    """Where each of ``outputs`` (model order) sits in an ``out`` holding only them."""
    out, start = {}, 0
    for n in dae.names["out"]:
        if n in outputs:
            size = dae.sizes["out"][dae.names["out"].index(n)]
            out[n] = slice(start, start + size)
            start += size
    return out


def _output_block(dae: Dae, jit_opts: Mapping | None = None, size: int = _OUT_CHUNK,
                  rows: Sequence[int] | None = None) -> _OutputBlock:
    """The cached :class:`_OutputBlock` of ``dae`` (one per size, output rows and JIT setting)."""
    key = ("out", id(dae), size, None if rows is None else tuple(rows),
           repr(sorted((jit_opts or {}).items())))
    hit = _CACHE.get(key)
    if hit is not None and hit[0] is dae:
        return hit[1]
    ob = _OutputBlock(dae, jit_opts, size, rows)
    _CACHE[key] = (dae, ob)
    return ob


def evaluate_outputs(dae: Dae, X: np.ndarray, Z: np.ndarray, p: np.ndarray, U: np.ndarray,
                     t: np.ndarray, jit_opts: Mapping | None = None, size: int = _OUT_CHUNK,
                     rows: Sequence[int] | None = None) -> np.ndarray:
    """Outputs ``(n, nout)`` at the rows of states ``X``, ``Z``, inputs ``U`` and times ``t``,
    with one parameter vector ``p`` (passed once per block of ``size`` times, never replicated);
    ``rows``: only these rows of the model's ``out`` (:func:`output_rows`), in that order."""
    n = len(t)
    n_out = dae.size("out") if rows is None else len(rows)
    if n == 0 or n_out == 0:
        return np.zeros((n, n_out))
    ob = _output_block(dae, jit_opts, size, rows)
    p = np.asarray(p, float).ravel()
    Xa, Za, Ua = (np.asarray(A, float).reshape(n, w) for A, w in
                  ((X, dae.size("x")), (Z, dae.size("z")), (U, dae.size("u"))))
    t = np.asarray(t, float).ravel()
    res = []
    with ob.lock:                   # the parameters are copied once, not once per block
        ob.set_parameters(p)
        for j in range(0, n, size):
            sl = slice(j, min(j + size, n))
            res.append(ob.evaluate(Xa[sl], Za[sl], Ua[sl], t[sl]))
    return np.vstack(res)


def _refine_failed_chunk(err, F, dae, grid, pc, X, Z, out, U, j0, j1, u_mode, opts, t_end,
                         rows=None) -> int:
    """After a failed chunk, integrate it again (interpreted) up to the last output before the
    time IDAS reached, filling ``X``, ``Z``, ``out``; returns the index of the last good row."""
    out[j0] = evaluate_outputs(dae, X[j0:j0 + 1], Z[j0:j0 + 1], pc, U[j0:j0 + 1], grid[:1],
                               rows=rows)[0]
    reached = getattr(err, "t_reached", None)
    if reached is None:
        return j0
    k = int(np.searchsorted(grid, reached, side="left")) - 1    # grid[k] < reached
    if k < 1:
        return j0
    plain = {key: v for key, v in opts.items()
             if key not in ("jit", "compiler", "jit_options", "jit_cleanup")}
    sub = grid[:k + 1]
    try:
        G = chunk_integrator(dae, sub - sub[0], u_mode, plain)
        res = call_chunk(G, dae, sub, t_end, x0=X[j0], z0=Z[j0], p=np.r_[pc, sub[0]],
                         u=chunk_inputs(U, sub, j0, j0 + k, u_mode))
    except SolverError:
        return j0
    X[j0 + 1:j0 + k + 1] = np.asarray(res["xf"]).T
    if dae.size("z"):
        Z[j0 + 1:j0 + k + 1] = np.asarray(res["zf"]).T
    sl = slice(j0, j0 + k + 1)
    out[sl] = evaluate_outputs(dae, X[sl], Z[sl], pc, U[sl], sub, rows=rows)
    return j0 + k


def _prefix_chunk(dae: Dae, rel: np.ndarray, chunk_steps: int, u_mode: str, opts: Mapping,
                  windows, pv: np.ndarray, pc: np.ndarray, grid: np.ndarray, x0, z0, u,
                  t_end: float):
    """``(result, buffered integrator)`` of the short chunk ``grid`` integrated by the compiled
    integrator of a full chunk (``chunk_steps`` intervals of the same step) over its whole span,
    rows past the chunk dropped; ``None`` when there is no such integrator yet, the grid is not
    uniform, the forcing window does not reach, or that longer integration fails (the caller
    then integrates the chunk's own shape)."""
    h = rel[1] - rel[0]
    full = h * np.arange(chunk_steps + 1)
    if not np.allclose(rel, full[:len(rel)], rtol=0.0, atol=1e-9 * max(1.0, full[-1])):
        return None
    F = cached_integrator(dae, full, u_mode, opts)
    if F is None:
        return None
    try:
        p_full = windowed(dae, pv, windows, grid[0], grid[0] + full[-1]) if windows is not None else pc
    except ValueError:
        return None
    n = len(rel) - 1
    u = np.asarray(u, float)
    if u.size:                      # hold the chunk's last input column over the extra span
        u = np.hstack([u, np.repeat(u[:, -1:], chunk_steps - n, axis=1)])
    else:
        u = np.zeros((u.shape[0], chunk_steps))
    B = _buffered(F)
    try:
        res = call_chunk(B, dae, grid[0] + full, t_end, x0=x0, z0=z0, p=np.r_[p_full, grid[0]], u=u)
    except SolverError:
        return None
    return {k: np.asarray(v)[:, :n] for k, v in res.items()}, B


def simulate(dae: Dae, t: Sequence[float] | np.ndarray, *, x0: Mapping | np.ndarray | None = None,
             p: Mapping | np.ndarray | None = None, u=None, u_mode: str = "hold",
             switches: Sequence[Switch] = (), rtol: float = 1e-8, atol: float = 1e-8,
             z0=None, options: Mapping | None = None, chunk_steps: int = 400,
             progress: Callable[[float], None] | None = None,
             windows: Callable[[float, float], Mapping[str, np.ndarray]] | None = None,
             outputs: Sequence[str] | None = None) -> SimResult:
    """Integrate ``dae`` with IDAS from ``t[0]`` and return states and outputs at every ``t``.

    Parameters
    ----------
    dae
        The model.
    t
        Increasing output times [s]; the first is the start time.
    x0, p
        Initial states and parameters: a mapping of qualified names (others take the
        model's defaults) or a full vector.
    u
        Inputs at the output times: ``None`` (defaults), a mapping name -> scalar or
        ``(n_t,)`` series, or an ``(n_t, nu)`` array.
    u_mode
        ``"hold"``: ``u[k]`` holds on ``[t_k, t_k+1)``; ``"linear"``: interpolated linearly.
    switches
        Parameter changes at given times, applied in order; each time must lie strictly
        inside the run and is added to the output grid if absent. Every change at one
        instant is applied together (several switches may share a time).
    rtol, atol
        Relative tolerance and absolute tolerance per unit of each variable's nominal value.
    z0
        Guess for the initial algebraic variables (re-solved for consistency).
    options
        Extra ``casadi.integrator`` options (e.g. JIT settings).
    chunk_steps
        Output intervals per integrator call. Each call restarts IDAS; on a uniform grid one
        integrator (one build, one compile) serves every chunk of full length.
    progress
        Called with the time reached [s] after every chunk.
    windows
        ``(t0, t1) -> {parameter name: value}`` applied for each chunk ``[t0, t1]``: time
        windows of tabulated forcing (:meth:`symmoor.forcing.Forcing.windows`), so that the
        graph holds a short window instead of the whole run's tables.
    outputs
        Names of the model outputs to evaluate (``None``: all). The result's ``out`` then
        holds only these (``SimResult.outputs``; asking it for another output raises
        ``KeyError``): a caller that needs a few outputs skips the cost of the others.

    Raises
    ------
    SolverError
        When IDAS fails: the message states the time reached and IDAS's message; the error's
        ``t_reached`` [s] is that time (or ``None``) and ``partial`` the :class:`SimResult`
        up to the last good output.
    """
    jit_dir = ((options or {}).get("jit_options") or {}).get("directory") \
        if (options or {}).get("jit") else None
    if jit_dir and os.path.realpath(os.getcwd()) != os.path.realpath(jit_dir):
        # CasADi writes some generated C files to the working directory whatever the JIT's
        # "directory" option says: compile inside the private JIT folder instead
        with contextlib.chdir(jit_dir):
            return simulate(dae, t, x0=x0, p=p, u=u, u_mode=u_mode, switches=switches, rtol=rtol,
                            atol=atol, z0=z0, options=options, chunk_steps=chunk_steps,
                            progress=progress, windows=windows, outputs=outputs)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or len(t) < 2 or np.any(np.diff(t) <= 0):
        raise ValueError("t must be an increasing 1-D grid of at least two output times [s]")
    if u_mode not in ("hold", "linear"):
        raise ValueError(f"u_mode must be 'hold' or 'linear', got {u_mode!r}")
    sw = sorted(switches, key=lambda s: s.t)
    by_time: dict[float, dict] = {}
    for s in sw:
        if not t[0] < s.t < t[-1]:
            raise ValueError(f"switch time {s.t} s lies outside the run ({t[0]} s, {t[-1]} s)")
        # every change at one instant applies together; one parameter set twice must agree
        at = by_time.setdefault(float(s.t), {})
        for name, val in s.values.items():
            if name in at and not np.array_equal(np.asarray(at[name]), np.asarray(val)):
                raise ValueError(f"switches at t = {s.t:g} s set {name!r} twice, to {at[name]!r} "
                                 f"and {val!r}")
            at[name] = val
    U = input_matrix(dae, t, u)
    if sw:
        t_user, t = t, np.union1d(t, [s.t for s in sw])
        U = _regrid(U, t_user, t, u_mode)

    xv = dae.vector("x", x0) if x0 is None or isinstance(x0, Mapping) else np.asarray(x0, float)
    pv = dae.vector("p", p) if p is None or isinstance(p, Mapping) else np.asarray(p, float).copy()
    if xv.shape != (dae.size("x"),) or pv.shape != (dae.size("p"),):
        raise ValueError(f"x0 must have {dae.size('x')} and p {dae.size('p')} entries")

    nu = dae.size("u")
    opts = {"reltol": rtol, "abstolv": list(dae.abstol(atol)) or [1.0],
            "calc_ic": True, "max_num_steps": 100000, "print_stats": False,
            "show_eval_warnings": False}
    opts.update(options or {})

    # Restart points: parameter switches, and (hold mode with algebraic variables) the times
    # where a held input jumps, since the algebraic variables then jump with it and IDAS
    # must restart from re-solved consistent values.
    nz = dae.size("z")
    bounds = restart_times(dae, t, U, u_mode, [s.t for s in sw])

    def with_window(pvec, t0, t1):
        return windowed(dae, pvec, windows, t0, t1)

    n_t = len(t)
    X = np.zeros((n_t, dae.size("x")))
    Z = np.zeros((n_t, nz))
    rows = output_rows(dae, outputs)
    out = np.zeros((n_t, dae.size("out") if rows is None else len(rows)))
    kept = None if outputs is None else tuple(n for n in dae.names["out"] if n in set(outputs))
    X[0] = xv
    Z[0] = consistent_z(dae, xv, with_window(pv, t[0], t[min(chunk_steps, n_t - 1)]), U[0], t[0], z0)
    stats: dict = {}
    p_start = pv.copy()
    wall = outputs_s = 0.0
    jit_opts = {k: opts[k] for k in ("jit", "compiler", "jit_options", "jit_cleanup") if k in opts}
    integrators: dict = {}
    numeric: list | None = None
    p_t0 = np.empty(len(pv) + 1)        # the chunk's parameters and its start time
    for c in chunks(t, bounds, chunk_steps):
        j0, j1, grid = c.j0, c.j1, c.grid
        pc = with_window(pv, grid[0], grid[-1])
        if c.restarts:
            if bounds[c.segment] in by_time:
                for name, val in by_time[bounds[c.segment]].items():
                    pv[dae.index("p", name)] = val
                pc = with_window(pv, grid[0], grid[-1])
            Z[j0] = consistent_z(dae, X[j0], pc, U[j0], t[j0], Z[j0])
        rel = grid - grid[0]
        short = None
        if len(rel) - 1 < chunk_steps:
            # a short chunk (before a switch, at the end) on the grid of a full chunk whose
            # integrator is compiled: integrate the full span with it and keep the first rows
            # (IDAS interpolates back to each output), instead of compiling a new shape
            short = _prefix_chunk(dae, rel, chunk_steps, u_mode, opts, windows, pv, pc, grid,
                                  X[j0], Z[j0], chunk_inputs(U, grid, j0, j1, u_mode), t[-1])
        if short is not None:
            res, F = short
        else:
            key = (len(rel), rel.round(12).tobytes())     # one integrator per chunk shape
            F = integrators.get(key)
            if F is None:
                F = integrators[key] = _buffered(chunk_integrator(dae, rel, u_mode, opts))
            try:
                p_t0[:-1] = pc
                p_t0[-1] = grid[0]
                res = call_chunk(F, dae, grid, t[-1], x0=X[j0], z0=Z[j0], p=p_t0,
                                 u=chunk_inputs(U, grid, j0, j1, u_mode))
            except SolverError as err:
                # the trajectory up to the last good output, for the caller's diagnosis
                k = _refine_failed_chunk(err, F, dae, grid, pc, X, Z, out, U, j0, j1, u_mode,
                                         opts, t[-1], rows)
                err.partial = SimResult(t=t[:k + 1], x=X[:k + 1], z=Z[:k + 1], out=out[:k + 1],
                                        p=pc, dae=dae, stats=stats, wall_s=wall, outputs=kept)
                raise
        wall += F.last_s            # the IDAS call alone (no argument copies, no capture)
        st = F.stats()
        if numeric is None:          # the numeric statistics (the same keys at every chunk)
            numeric = [k for k, v in st.items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
        for key in numeric:
            if key in st:
                stats[key] = stats.get(key, 0) + st[key]
        X[j0 + 1:j1 + 1] = np.asarray(res["xf"]).T
        if nz:
            Z[j0 + 1:j1 + 1] = np.asarray(res["zf"]).T
        if nz and nu and u_mode == "hold" and j1 == n_t - 1 and np.any(U[-1] != U[-2]):
            # the last sample's input only enters the outputs: make z consistent with it too
            Z[-1] = consistent_z(dae, X[-1], pc, U[-1], t[-1], Z[-1])
        # outputs of this chunk with the parameters in force (a switch at t[j0] included)
        sl = slice(j0, j1 + 1)
        tic = _time.perf_counter()
        out[sl] = evaluate_outputs(dae, X[sl], Z[sl], pc, U[sl], t[sl], jit_opts,
                                   size=min(chunk_steps + 1, _OUT_CHUNK), rows=rows)
        outputs_s += _time.perf_counter() - tic
        check_interrupt()           # a signal CasADi swallowed during the chunk (SIGTERM)
        if progress is not None:
            progress(float(grid[-1]))

    return SimResult(t=t, x=X, z=Z, out=out, p=p_start, dae=dae, stats=stats, wall_s=wall,
                     outputs=kept, outputs_s=outputs_s)
