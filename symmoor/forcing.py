"""Seeded excitation tables and their symbolic cubic-Hermite look-up inside the CasADi graph.

Each excitation channel ``c(t) = Re sum_i C_i exp(i omega_i t)`` of one realisation is
tabulated with its exact time derivative on a uniform grid ``t_k = k dt``,
``k = 0..n`` (blocked phasor recurrence: ``exp(i omega t)`` is built once for one block of
times and advanced block to block by ``exp(i omega B dt)``, never ``cos`` on a full
time x components array). In the graph the channel is the cubic Hermite interpolant

    c(t) = h00(s) c_k + h10(s) dt c'_k + h01(s) c_{k+1} + h11(s) dt c'_{k+1},
    k = floor(t/dt), s = t/dt - k,

whose table is a symbolic **parameter** (interleaved ``[c_0, c'_0, c_1, c'_1, ...]``), so one
built Function serves every seed: pass :meth:`Forcing.values` of another seed as ``p``. The
interpolation error is at most ``dt^4/384 max|c''''|``. Outside ``[0, n dt]`` the look-up holds
the end value.

Channels (all at the undisplaced hull, ``x = y = 0``: the wave phase does not follow the hull's
offset, a documented simplification):

``eta``
    Wave elevation at the origin [m].
``wave_force``, ``wave_moment``
    Morison inertia excitation ``sum_j m_j a(z_j)`` along the wave heading [N] and
    ``sum_j z_j m_j a(z_j)`` [N m] (the moment of that force about the origin, see
    docs/environment.md for the axes), ``m_j = rho C_M (pi D^2/4) dz_j``.
``wave_heave``
    Froude-Krylov keel-pressure force ``rho g A_keel sum a_i e^{-k_i d_keel} cos(...)`` [N]
    (only when the geometry gives a keel depth) plus, per heave face of a section-stack hull,
    ``(rho g A_f - m_f omega_i^2) e^{-k_i d_f}`` per unit amplitude (its pressure on the
    signed area ``A_f`` and its added mass ``m_f`` times the vertical particle acceleration).
``w0 .. w{m-1}``
    Vertical wave particle velocity at each heave plate [m/s] (its drag).
``u0 .. u{n-1}``
    Horizontal wave particle velocity along the heading at each strip centre [m/s].
``gust``
    Wind gust speed at the wind-force centroid [m/s].
``drift_p``, ``drift_q``
    In-phase and quadrature parts of ``X(t) = sum a_i sqrt(D_i) exp(i(omega_i t + phi_i))``
    [sqrt(N)]; the slow-drift force is ``F = |X|^2 = p^2 + q^2`` [N] (Newman's approximation
    with its difference-frequency part only: ``2 Re(X)^2 = |X|^2 + Re(X^2)``, the second term
    being spurious sum-frequency content). Its mean is ``sum a_i^2 D(omega_i)``.

An optional start-up ramp ``r(t) = (1 - cos(pi t/T_r))/2`` for ``t < T_r`` (1 after,
``T_r = environment.ramp_time``, default 0 = off) multiplies every channel; the hull multiplies
the mean wind and the current by the same :attr:`Forcing.ramp`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from .dae import Block, sym, time
from .constants import G, RHO_WATER
from .environment import (EnvironmentSpec, WaveComponents, WindComponents,
                          drift_coefficient, wave_components, wind_components)
from .errors import ModelError

__all__ = ["ForcingGeometry", "Forcing", "build_forcing", "tabulate", "hermite_lookup",
           "interleave", "wave_channel_coefficients"]

_OFFSETS = ca.DM([0, 1, 2, 3])


def tabulate(omega, coeff, dt: float, n: int, block: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """Values and exact time derivatives of ``Re sum_i coeff[i, m] exp(i omega_i t)`` at ``t = k dt``.

    Parameters
    ----------
    omega
        Component frequencies [rad/s], shape ``(nc,)``.
    coeff
        Complex coefficients, shape ``(nc,)`` or ``(nc, m)`` for ``m`` channels.
    dt, n
        Grid step [s] and number of steps (``n + 1`` rows).
    block
        Rows per block of the phasor recurrence.

    Returns
    -------
    values, derivatives
        Arrays of shape ``(n + 1, m)`` (``(n + 1,)`` for a 1-D ``coeff``).
    """
    omega = np.asarray(omega, dtype=float)
    coeff = np.asarray(coeff, dtype=complex)
    flat = coeff.ndim == 1
    C = coeff[:, None] if flat else coeff
    m = C.shape[1]
    C2 = np.hstack([C, 1j * omega[:, None] * C])
    rows = np.arange(block) * dt
    E = np.exp(1j * np.outer(rows, omega))
    Ec, Es = np.ascontiguousarray(E.real), np.ascontiguousarray(E.imag)
    step = np.exp(1j * omega * block * dt)
    phasor = np.ones_like(step)
    out = np.empty((n + 1, 2 * m))
    for start in range(0, n + 1, block):
        stop = min(start + block, n + 1)
        Gm = phasor[:, None] * C2
        # contiguous copies of the real and imaginary parts: matmul copies a strided operand
        # anyway (the same BLAS product, the same numbers), only slower
        rows_k = stop - start
        np.matmul(Ec[:rows_k], np.ascontiguousarray(Gm.real), out=out[start:stop])
        out[start:stop] -= Es[:rows_k] @ np.ascontiguousarray(Gm.imag)
        phasor = phasor * step
        phasor /= np.abs(phasor)
    V, D = out[:, :m], out[:, m:]
    return (V[:, 0], D[:, 0]) if flat else (V, D)


def interleave(values: np.ndarray, derivatives: np.ndarray) -> np.ndarray:
    """``[v0, d0, v1, d1, ...]``: the data layout of a Hermite table parameter."""
    out = np.empty(2 * len(values))
    out[0::2] = values
    out[1::2] = derivatives
    return out


@dataclass(frozen=True)
class _Basis:
    index: ca.MX
    h: tuple


def _basis(t: ca.MX, dt: float, n: int) -> _Basis:
    tau = ca.fmin(ca.fmax(t / dt, 0.0), float(n))
    i = ca.fmin(ca.floor(tau), float(n - 1))
    s = tau - i
    s2 = s * s
    s3 = s2 * s
    h = (2 * s3 - 3 * s2 + 1, (s3 - 2 * s2 + s) * dt, 3 * s2 - 2 * s3, (s3 - s2) * dt)
    return _Basis(2 * i + _OFFSETS, h)


def hermite_lookup(t: ca.MX, data: ca.MX, dt: float, n: int, basis: _Basis | None = None) -> ca.MX:
    """Symbolic cubic-Hermite value at time ``t`` of an interleaved table ``data`` (size 2(n+1)).

    ``basis`` (from the same ``t``, ``dt``, ``n``) lets many channels share one index and one
    set of Hermite weights.
    """
    b = basis or _basis(t, dt, n)
    w = data[b.index]
    return b.h[0] * w[0] + b.h[1] * w[1] + b.h[2] * w[2] + b.h[3] * w[3]


@dataclass(frozen=True)
class ForcingGeometry:
    """Where the hull needs the excitation (SI), given by :meth:`symmoor.hull.HullSpec.forcing_geometry`.

    Attributes
    ----------
    strip_z
        Strip-centre elevations [m] (< 0).
    strip_inertia
        Morison inertia mass per strip ``rho C_M (pi D^2/4) dz_j`` [kg].
    wind_height
        Wind-force centroid above the still-water line [m].
    drift_radius
        Radius of the cylinder of the drift coefficient [m].
    keel_depth, keel_area
        Depth [m] and area [m^2] of the keel face loaded by the Froude-Krylov pressure;
        ``keel_depth = None``: no keel term.
    rho
        Water density [kg/m^3].
    heave_faces
        ``((depth [m], signed pressure area [m^2], added mass [kg]), ...)`` of a section-stack
        hull (:meth:`symmoor.sections.SectionStack.heave_faces`); they add to ``wave_heave``.
    plate_depths
        Depths [m] of the heave plates whose vertical wave velocity is tabulated (``w<p>``).
    """

    strip_z: tuple
    strip_inertia: tuple
    wind_height: float
    drift_radius: float
    keel_depth: float | None = None
    keel_area: float = 0.0
    rho: float = RHO_WATER
    heave_faces: tuple = ()
    plate_depths: tuple = ()

    @property
    def has_heave(self) -> bool:
        """Whether a ``wave_heave`` channel exists."""
        return self.keel_depth is not None or bool(self.heave_faces)


def wave_channel_coefficients(geometry: ForcingGeometry, omega, k=None) -> dict[str, np.ndarray]:
    """Complex value of each first-order wave channel per unit complex wave amplitude.

    A wave component ``Re(a exp(i omega t))`` at the origin gives the channel
    ``Re(a H_c(omega) exp(i omega t))``; ``H_c`` is returned for ``eta`` [-],
    ``wave_force`` [N/m], ``wave_moment`` [N m/m], ``wave_heave`` [N/m] (when the geometry
    has a keel or heave faces), ``u0 .. u{n-1}`` [1/s] and ``w0 .. w{m-1}`` [1/s] (heave
    plates). ``k`` [1/m] defaults to deep water
    ``omega^2 / g``. :meth:`Forcing.tables` and the frequency-domain analysis
    (:mod:`symmoor.spar_linear`) both use this.
    """
    om = np.asarray(omega, dtype=float)
    k = om**2 / G if k is None else np.asarray(k, dtype=float)
    zs = np.asarray(geometry.strip_z)
    decay = np.exp(np.outer(k, zs))                          # (n_omega, n_strips)
    acc = 1j * (om**2)[:, None] * decay                      # particle acceleration per strip
    out = {"eta": np.ones_like(om, dtype=complex),
           "wave_force": acc @ np.asarray(geometry.strip_inertia),
           "wave_moment": acc @ (np.asarray(geometry.strip_inertia) * zs)}
    if geometry.has_heave:
        h = np.zeros_like(om, dtype=complex)
        if geometry.keel_depth is not None:
            h += geometry.rho * G * geometry.keel_area * np.exp(-k * geometry.keel_depth)
        for d, area, m in geometry.heave_faces:
            h += (geometry.rho * G * area - m * om**2) * np.exp(-k * d)
        out["wave_heave"] = h
    for j in range(len(zs)):
        out[f"u{j}"] = (om * decay[:, j]).astype(complex)
    for j, d in enumerate(geometry.plate_depths):
        out[f"w{j}"] = 1j * om * np.exp(-k * d)
    return out


@dataclass(frozen=True)
class Forcing:
    """Tabulated excitation of one environment and geometry; seeds change only parameter data.

    Build with :func:`build_forcing`. The symbols are created once, so every expression
    (:meth:`channel`, :attr:`drift_force`, :attr:`ramp`) refers to the parameters declared by
    :meth:`block`.
    """

    env: EnvironmentSpec
    geometry: ForcingGeometry
    duration: float
    name: str
    seed: int
    dt: float
    n: int
    channels: tuple
    symbols: dict = field(repr=False)
    _default: dict = field(repr=False)
    _basis: _Basis = field(repr=False)
    n_window: int | None = None
    t_window: ca.MX | None = field(default=None, repr=False)
    _cache: dict = field(default_factory=dict, repr=False)

    @property
    def window(self) -> float | None:
        """Length of the table window the graph holds [s] (``None``: the whole run)."""
        return None if self.n_window is None else self.n_window * self.dt

    def window_values(self, tables: dict[str, np.ndarray], t0: float, t1: float) -> dict[str, np.ndarray]:
        """Parameter values of the window that covers ``[t0, t1]`` [s].

        ``tables`` are full interleaved tables (:meth:`values`); the window starts at the
        grid point at or before ``t0``. Raises ``ValueError`` when ``[t0, t1]`` does not fit.
        """
        if self.n_window is None:
            return tables
        k0 = int(math.floor(t0 / self.dt + 1e-9))
        if t1 > (k0 + self.n_window) * self.dt + 1e-9:
            raise ValueError(f"interval [{t0:g}, {t1:g}] s does not fit the forcing window of "
                             f"{self.window:g} s starting at {k0 * self.dt:g} s")
        m = 2 * (self.n_window + 1)
        out = {}
        for q, full in tables.items():
            w = full[2 * k0: 2 * k0 + m]
            if len(w) < m:             # past the end of the realisation: hold the last point
                w = np.concatenate([w, np.tile(full[-2:], (m - len(w)) // 2)])
            out[q] = w
        out[f"{self.name}.t_window"] = np.array([k0 * self.dt])
        return out

    def windows(self, seed: int | None = None):
        """Callable ``(t0, t1) -> parameter values`` for :func:`symmoor.simulate` (``windows=``)."""
        full = self.values(seed)
        return lambda t0, t1: self.window_values(full, t0, t1)

    # -- numbers ------------------------------------------------------------------------------
    def components(self, seed: int | None = None) -> tuple[WaveComponents, WindComponents]:
        """The wave and gust components of ``seed`` (default: the build seed)."""
        s = self.seed if seed is None else int(seed)
        return (wave_components(self.env.waves, s),
                wind_components(self.env.wind, self.geometry.wind_height, s))

    def tables(self, seed: int | None = None) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Channel -> (values, derivatives) on the grid ``k dt``, ``k = 0..n``."""
        if seed is None or int(seed) == self.seed:
            if self._default:
                return dict(self._default)
        waves, wind = self.components(seed)
        om, c = waves.omega, waves.complex_amplitude
        cols = {q: v * c for q, v in wave_channel_coefficients(self.geometry, om, waves.k).items()}
        sq = np.sqrt(drift_coefficient(self.env.drift, om, self.geometry.drift_radius,
                                       self.geometry.rho)) * c
        cols["drift_p"], cols["drift_q"] = sq, -1j * sq
        names = list(cols)
        V, D = tabulate(om, np.column_stack([cols[q] for q in names]), self.dt, self.n)
        out = {q: (V[:, j], D[:, j]) for j, q in enumerate(names)}
        out["gust"] = tabulate(wind.omega, wind.amplitude * np.exp(1j * wind.phase), self.dt, self.n)
        return {q: out[q] for q in self.channels}

    def values(self, seed: int | None = None) -> dict[str, np.ndarray]:
        """``{qualified parameter name: interleaved table}`` of the whole run for ``seed``.

        Without a window these are the parameter values to pass as ``p``; with a window pass
        :meth:`windows` to :func:`symmoor.simulate` instead."""
        return {f"{self.name}.{q}": interleave(*v) for q, v in self.tables(seed).items()}

    # -- symbols ------------------------------------------------------------------------------
    @property
    def ramp(self) -> ca.MX:
        """Start-up ramp factor ``r(t)`` [-] (constant 1 when ``ramp_time = 0``)."""
        tr = self.env.ramp_time
        if tr <= 0:
            return ca.MX(1.0)
        t = time()
        return ca.if_else(t < tr, 0.5 * (1.0 - ca.cos(math.pi * t / tr)), 1.0)

    def channel(self, key: str, ramped: bool = True) -> ca.MX:
        """Symbolic look-up ``c(t)`` of channel ``key`` (times the ramp unless ``ramped=False``)."""
        if key not in self.symbols:
            raise ModelError(f"forcing {self.name!r} has no channel {key!r}; "
                             f"known: {', '.join(self.channels)}")
        v = self._all_channels()[self.channels.index(key)]
        return v * self.ramp if ramped else v

    def _all_channels(self) -> ca.MX:
        """Every channel at ``t``, through one call of a look-up Function.

        A call node keeps the look-ups out of derivative propagation with respect to the
        states (they depend on t and the tables only): inlined, every Jacobian of the model
        also swept the tables' entries, which made an IDAS Jacobian cost grow with the table
        size (120 us vs 3 us per residual at 6,500 table entries)."""
        cached = self._cache.get("all")
        if cached is None:
            n = self.n if self.n_window is None else self.n_window
            t_s = ca.MX.sym("t")
            tw = ca.MX.sym("t_window")
            datas = [ca.MX.sym(q, self.symbols[q].numel()) for q in self.channels]
            b = _basis(t_s - tw, self.dt, n)
            vals = ca.vertcat(*[hermite_lookup(t_s - tw, d, self.dt, n, b) for d in datas])
            fn = ca.Function(f"{self.name}_lookup", [t_s, tw, *datas], [vals])
            t_w = self.t_window if self.t_window is not None else ca.MX(0.0)
            cached = fn(time(), t_w, *[self.symbols[q] for q in self.channels])
            self._cache["all"] = cached
        return cached

    def strip_velocity(self, j: int) -> ca.MX:
        """Wave particle velocity along the heading at strip ``j`` [m/s] (ramped)."""
        return self.channel(f"u{j}")

    @property
    def drift_force(self) -> ca.MX:
        """Slow-drift force along the wave heading ``r(t) (p^2 + q^2)`` [N]."""
        p = self.channel("drift_p", ramped=False)
        q = self.channel("drift_q", ramped=False)
        return self.ramp * (p * p + q * q)

    def block(self, name: str | None = None) -> Block:
        """Block declaring the table parameters (defaults: the build seed's tables).

        Outputs ``eta`` [m] (wave elevation at the origin) and ``gust`` [m/s].
        """
        if name is not None and name != self.name:
            raise ModelError(f"forcing was built with name {self.name!r}, not {name!r}; "
                             f"pass name= to build_forcing")
        units = {"eta": "m", "wave_force": "N", "wave_moment": "N*m", "wave_heave": "N",
                 "gust": "m/s", "drift_p": "N^0.5", "drift_q": "N^0.5"}
        values = {q: interleave(*v) for q, v in self._default.items()}
        p = dict(self.symbols)
        if self.n_window is not None:
            full = {f"{self.name}.{q}": v for q, v in values.items()}
            values = {k.split(".", 1)[1]: v for k, v in self.window_values(full, 0.0, 0.0).items()}
            p["t_window"] = self.t_window
            units["t_window"] = "s"
        return Block(self.name, p=p,
                     out={"eta": self.channel("eta"), "gust": self.channel("gust")},
                     units={**{q: units.get(q, "m/s") for q in self.channels}, "eta": "m",
                            "gust": "m/s", **({"t_window": "s"} if self.n_window is not None else {})},
                     values=values)


def build_forcing(env: EnvironmentSpec, geometry: ForcingGeometry, duration: float, *,
                  name: str = "env", seed: int | None = None, window: float | None = None) -> Forcing:
    """Tabulate the realisation of ``seed`` (default ``env.seed``) over ``[0, duration]`` [s].

    With ``window`` [s] the graph holds only a window of the tables (its start time is the
    parameter ``<name>.t_window``) and :meth:`Forcing.windows` feeds the window of each
    integration chunk: the parameter vector then no longer grows with the run's duration,
    which keeps the IDAS Jacobian (whose cost grows with the parameter count) cheap.

    The table step is ``env.table_step`` (0.25 s default; Hermite error ``~(omega dt)^4/384``
    relative, 4e-4 at 2.5 rad/s). The parameter sizes, hence the model structure, depend on
    ``duration``, ``dt``, the number of strips and the heave option, not on the seed.
    """
    if not duration > 0:
        raise ValueError(f"duration must be positive [s], got {duration!r}")
    dt = float(env.table_step)
    n = int(math.ceil(duration / dt)) + 1
    chans = ["eta", "wave_force", "wave_moment"]
    if geometry.has_heave:
        chans.append("wave_heave")
    chans += [f"u{j}" for j in range(len(geometry.strip_z))]
    chans += [f"w{j}" for j in range(len(geometry.plate_depths))] + ["gust", "drift_p", "drift_q"]
    n_w = None if window is None else int(math.ceil(window / dt))
    if n_w is not None and n_w < 1:
        raise ValueError(f"window must be positive [s], got {window!r}")
    symbols = {q: sym(name, q, 2 * ((n if n_w is None else n_w) + 1)) for q in chans}
    seed = env.seed if seed is None else int(seed)
    t_w = None if n_w is None else sym(name, "t_window")
    t_local = time() if n_w is None else time() - t_w
    f = Forcing(env, geometry, float(duration), name, seed, dt, n, tuple(chans), symbols, {},
                _basis(t_local, dt, n if n_w is None else n_w), n_w, t_w)
    object.__setattr__(f, "_default", f.tables(seed))
    return f
