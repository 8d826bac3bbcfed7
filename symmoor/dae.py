"""Block -> Dae: the one symbolic core every numerical consumer of symmoor reads.

A *Block* is a small frozen bundle of named CasADi symbols and equations for one component
(a rope, a line, the hull). :func:`assemble` is the single place that checks a set of blocks
and freezes it into a :class:`Dae`, the semi-explicit system

    dx/dt = ode(x, z, p, u, t),    0 = alg(x, z, p, u, t),    y = out(x, z, p, u, t)

with named, ordered vectors and one CasADi Function ``f``. Simulation, linearisation and
design consume ``f`` and never re-derive physics (docs/architecture.md).

This module is generic: it knows nothing of moorings.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import casadi as ca
import numpy as np

from .errors import ModelError

__all__ = ["Block", "Dae", "ModelError", "assemble", "sym", "time"]

KINDS = ("x", "z", "p", "u")
_TIME = ca.MX.sym("t")


def time() -> ca.MX:
    """The model time symbol ``t`` [s], shared by every block that depends on time."""
    return _TIME


def sym(block: str, key: str, n: int = 1) -> ca.MX:
    """Symbol named ``"block.key"`` so that printed graphs and solver errors read like the model."""
    return ca.MX.sym(f"{block}.{key}", n)


@dataclass(frozen=True)
class Block:
    """One component of ``dx/dt = ode``, ``0 = alg``, ``y = out``; keys are local (``"q"``).

    Attributes
    ----------
    name
        Block name, the prefix of every qualified name (``"line2"`` -> ``"line2.q"``).
    x, z, p, u
        Differential states, algebraic variables, parameters (fixed within a run) and inputs
        (piecewise given per output interval), each a purely symbolic ``ca.MX``.
    ode
        One right-hand side per key of ``x``, of the same size.
    alg
        Algebraic residuals; over all blocks their total size equals that of all ``z``.
        Residuals may be declared in another block than the ``z`` they determine.
    out
        Named outputs kept in results.
    nominal
        Typical magnitude of ``x`` and ``z`` entries in SI, used to scale tolerances.
    units
        SI unit of every symbol and output, e.g. ``{"q": "N"}``.
    values
        Default numeric values: parameter values, initial states, algebraic guesses, inputs.
    """

    name: str
    x: dict[str, ca.MX] = field(default_factory=dict)
    z: dict[str, ca.MX] = field(default_factory=dict)
    p: dict[str, ca.MX] = field(default_factory=dict)
    u: dict[str, ca.MX] = field(default_factory=dict)
    ode: dict[str, ca.MX] = field(default_factory=dict)
    alg: dict[str, ca.MX] = field(default_factory=dict)
    out: dict[str, ca.MX] = field(default_factory=dict)
    nominal: dict[str, float] = field(default_factory=dict)
    units: dict[str, str] = field(default_factory=dict)
    values: dict[str, Any] = field(default_factory=dict)


def _vec(parts: Sequence[ca.MX]) -> ca.MX:
    return ca.vertcat(*parts) if parts else ca.MX(0, 1)


@dataclass(frozen=True)
class Dae:
    """A checked, frozen model: named vectors and the Function ``f(x, z, p, u, t) -> (ode, alg, out)``.

    Attributes
    ----------
    name
        Model name.
    names
        ``"x" | "z" | "p" | "u" | "out"`` -> qualified names in vector order.
    sizes
        Same keys -> the size of each named entry (most are 1).
    f
        ``ca.Function`` with inputs ``x, z, p, u, t`` and outputs ``ode, alg, out``.
    nominal
        ``"x"`` and ``"z"`` -> typical magnitude of every vector entry [SI].
    units
        Qualified name -> SI unit string.
    values
        Qualified name -> default value (1-D float array).
    """

    name: str
    names: Mapping[str, tuple[str, ...]]
    sizes: Mapping[str, tuple[int, ...]]
    f: ca.Function
    nominal: Mapping[str, np.ndarray]
    units: Mapping[str, str]
    values: Mapping[str, np.ndarray]

    # -- vector bookkeeping -------------------------------------------------------------
    def size(self, kind: str) -> int:
        """Length of the vector ``kind`` (``"x"``, ``"z"``, ``"p"``, ``"u"`` or ``"out"``)."""
        return int(sum(self.sizes[kind]))

    def index(self, kind: str, name: str) -> slice:
        """Slice of the entry ``name`` (qualified) in the vector ``kind``."""
        slices = self.__dict__.get("_slices")
        if slices is None:          # built once (simulate looks names up at every chunk)
            slices = {}
            for k in self.names:
                start = 0
                for n, s in zip(self.names[k], self.sizes[k]):
                    slices[k, n] = slice(start, start + s)
                    start += s
            object.__setattr__(self, "_slices", slices)
        sl = slices.get((kind, name))
        if sl is not None:
            return sl
        raise KeyError(f"{name!r} is not a {kind!r} entry of model {self.name!r}; "
                       f"known: {', '.join(self.names[kind]) or '(none)'}")

    def find(self, name: str) -> tuple[str, slice]:
        """Which vector holds ``name`` and where: ``(kind, slice)``."""
        for kind in ("x", "z", "out", "p", "u"):
            if name in self.names[kind]:
                return kind, self.index(kind, name)
        raise KeyError(f"{name!r} is not a state, algebraic variable, output, parameter or input "
                       f"of model {self.name!r}")

    def vector(self, kind: str, values: Mapping[str, Any] | None = None) -> np.ndarray:
        """Numeric vector ``kind`` from the defaults, overridden by ``values`` (qualified names).

        Raises
        ------
        ModelError
            For a name the model does not have, a value of the wrong size, or an entry with
            neither a default nor a given value.
        """
        values = dict(values or {})
        unknown = sorted(set(values) - set(self.names[kind]))
        if unknown:
            raise ModelError(f"model {self.name!r} has no {kind!r} entries named {unknown}")
        parts = []
        for n, s in zip(self.names[kind], self.sizes[kind]):
            v = values.get(n, self.values.get(n))
            if v is None:
                raise ModelError(f"no value for {kind!r} entry {n!r} of model {self.name!r}")
            arr = np.broadcast_to(np.asarray(v, dtype=float).ravel(), (s,)) if np.size(v) in (1, s) \
                else None
            if arr is None:
                raise ModelError(f"{kind!r} entry {n!r} has size {s}, got a value of size {np.size(v)}")
            parts.append(arr)
        return np.concatenate(parts) if parts else np.zeros(0)

    def unpack(self, kind: str, vec) -> dict[str, np.ndarray]:
        """Split a vector (or an array whose last axis is the vector) into named pieces."""
        vec = np.asarray(vec)
        return {n: vec[..., self.index(kind, n)] for n in self.names[kind]}

    def symbols(self) -> dict[str, ca.MX]:
        """Fresh vector symbols ``x, z, p, u, t`` and the expressions ``ode, alg, out`` of ``f``."""
        s = {k: ca.MX.sym(k, self.size(k)) for k in KINDS}
        s["t"] = ca.MX.sym("t")
        # inlined (always_inline=True): through a call node, derivatives of the graph also
        # handle a Jacobian block w.r.t. every parameter entry; a table parameter read at a
        # symbolic index (forcing look-ups) is structurally dense, which made the JIT-compiled
        # IDAS Jacobian of the spar 1,000x slower (1.5 ms vs 1.6 us per call at 330k entries)
        s["ode"], s["alg"], s["out"] = self.f.call([s["x"], s["z"], s["p"], s["u"], s["t"]],
                                                   True, False)
        return s

    def integrator_dict(self) -> dict[str, ca.MX]:
        """The ``{'x','z','p','u','t','ode','alg'}`` dictionary of ``casadi.integrator``."""
        s = self.symbols()
        return {k: s[k] for k in ("x", "z", "p", "u", "t", "ode", "alg")}

    def abstol(self, atol: float) -> np.ndarray:
        """Absolute tolerance per ``[x; z]`` entry: ``atol`` times each entry's nominal magnitude."""
        return atol * np.r_[self.nominal["x"], self.nominal["z"]]


def _pure_symbol(e) -> bool:
    return isinstance(e, ca.MX) and e.is_symbolic()


def assemble(blocks: Sequence[Block], name: str = "model") -> Dae:
    """Check a set of blocks and freeze it into a :class:`Dae`.

    Checks (each failure a :class:`ModelError` naming the culprit): block names are unique;
    qualified names are unique across all kinds; every declared variable is a pure symbol;
    every state has exactly one ODE of its size; the algebraic system is square; every
    expression uses only declared symbols (and the time ``t``).
    """
    seen_blocks: set[str] = set()
    for b in blocks:
        if not isinstance(b, Block):
            raise ModelError(f"assemble() takes Blocks, got {type(b).__name__}")
        if b.name in seen_blocks:
            raise ModelError(f"duplicate block name {b.name!r}")
        seen_blocks.add(b.name)

    def stack(kind: str) -> dict[str, ca.MX]:
        out: dict[str, ca.MX] = {}
        for b in blocks:
            for k, v in getattr(b, kind).items():
                q = f"{b.name}.{k}"
                if q in out:
                    raise ModelError(f"duplicate name {q!r} in {kind!r}")
                out[q] = ca.MX(v) if not isinstance(v, ca.MX) else v
        return out

    var = {k: stack(k) for k in KINDS}
    ode, alg, out = stack("ode"), stack("alg"), stack("out")

    qualified: dict[str, str] = {}
    declared: set[int] = {hash(_TIME)}     # node identity of pure symbols (== ca.is_equal here)
    for kind in KINDS:
        for q, v in var[kind].items():
            if q in qualified:
                raise ModelError(f"name {q!r} is declared both as {qualified[q]!r} and {kind!r}")
            qualified[q] = kind
            if not _pure_symbol(v):
                raise ModelError(f"{kind!r} entry {q!r} must be a pure symbol, got the expression {v}")
            if hash(v) in declared:
                raise ModelError(f"symbol {v} is declared twice (again as {q!r})")
            declared.add(hash(v))

    missing = sorted(set(var["x"]) - set(ode))
    extra = sorted(set(ode) - set(var["x"]))
    if missing:
        raise ModelError(f"states without an ODE: {missing}")
    if extra:
        raise ModelError(f"ODEs without a state: {extra}")
    for q in var["x"]:
        if ode[q].shape != var["x"][q].shape:
            raise ModelError(f"ODE of {q!r} has shape {ode[q].shape}, state has {var['x'][q].shape}")
    nz = sum(v.numel() for v in var["z"].values())
    na = sum(v.numel() for v in alg.values())
    if nz != na:
        raise ModelError(f"{na} algebraic equations ({sorted(alg)}) for {nz} algebraic variables "
                         f"({sorted(var['z'])})")

    exprs = {**{f"ode {k}": v for k, v in ode.items()}, **{f"alg {k}": v for k, v in alg.items()},
             **{f"out {k}": v for k, v in out.items()}}
    for where, e in exprs.items():
        free = [s for s in ca.symvar(e) if hash(s) not in declared]
        if free:
            raise ModelError(f"{where} uses undeclared symbols {[s.name() for s in free]}; "
                             f"declare them in some block's x, z, p or u")

    xs = [var["x"][q] for q in var["x"]]
    f = ca.Function(
        name,
        [_vec(xs), _vec(list(var["z"].values())), _vec(list(var["p"].values())),
         _vec(list(var["u"].values())), _TIME],
        [_vec([ode[q] for q in var["x"]]), _vec(list(alg.values())), _vec(list(out.values()))],
        ["x", "z", "p", "u", "t"], ["ode", "alg", "out"],
    )

    names = {k: tuple(var[k]) for k in KINDS}
    names["out"] = tuple(out)
    sizes = {k: tuple(int(v.numel()) for v in var[k].values()) for k in KINDS}
    sizes["out"] = tuple(int(v.numel()) for v in out.values())

    units: dict[str, str] = {}
    nominal_by_name: dict[str, float] = {}
    values: dict[str, np.ndarray] = {}
    for b in blocks:
        for k, unit in b.units.items():
            units[f"{b.name}.{k}"] = unit
        for k, nom in b.nominal.items():
            nominal_by_name[f"{b.name}.{k}"] = float(nom)
        for k, val in b.values.items():
            values[f"{b.name}.{k}"] = np.atleast_1d(np.asarray(val, dtype=float))
    for q in values:
        if q not in qualified:
            raise ModelError(f"a value is given for {q!r}, which no block declares")
    nominal = {k: np.concatenate([np.full(s, nominal_by_name.get(n, 1.0))
                                  for n, s in zip(names[k], sizes[k])]) if names[k] else np.zeros(0)
               for k in ("x", "z")}
    return Dae(name=name, names=names, sizes=sizes, f=f, nominal=nominal, units=units, values=values)
