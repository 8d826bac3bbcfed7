"""Metocean environment: JONSWAP waves, NPD wind, current profile, seeded realisations, drift.

Everything here is numeric (numpy/scipy); the symbolic forcing tables that feed the CasADi graph
are in :mod:`symmoor.forcing`, built from the realisations of this module.

Conventions (docs/environment.md):

* Long-crested waves, wind and current each travel along a heading ``beta`` [rad], measured
  counter-clockwise from +x; the paper's case travels toward -x (``beta = pi``).
* Wave elevation at a point ``s`` along the heading (``s = x cos beta + y sin beta``)::

      eta(s, t) = sum_i a_i cos(omega_i t - k_i s + phi_i)

  Linear **deep-water** kinematics (``k = omega^2 / g``; for the paper's 2,195 m depth
  ``k h > 8.9`` at the lowest component, 0.2 rad/s, so the finite-depth correction is below
  1e-7) evaluated at the still-water position of each point, **no stretching** (kinematics are
  only asked for at ``z <= 0``).
* Wind gust ``u(t) = sum_j b_j cos(omega_j t + psi_j)`` at one height (no spatial coherence).

References
----------
DNV-RP-C205 (JONSWAP, Morison, kinematics); ISO 19901-1 / API RP 2A / NORSOK N-003 (NPD wind);
OMAE2010-20040 theory §§5.1 (Table 4) and 7 (items 7-10 and formulas).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy import integrate
from scipy.optimize import brentq
from scipy.special import hankel1, jv

from .caseio import Table, heading_angle, read_array, read_flag, read_int  # noqa: F401
from .constants import G, RHO_AIR, RHO_WATER
from .errors import CaseError

__all__ = [
    "G", "RHO_WATER", "RHO_AIR",
    "WaveSpec", "WindSpec", "CurrentSpec", "DriftSpec", "EnvironmentSpec",
    "jonswap", "jonswap_A_gamma", "spectral_moment",
    "npd_spectrum", "npd_mean_speed", "npd_turbulence_intensity", "npd_speed_at_averaging_time",
    "npd_one_hour_speed",
    "WaveComponents", "WindComponents", "wave_components", "wind_components",
    "cylinder_drift_coefficient", "drift_coefficient", "mean_drift_force",
    "heading_angle",
]



def _check(cond: bool, field_: str, value, what: str) -> None:
    if not cond:
        raise CaseError(f"{field_} {what}, got {value!r}")


# --------------------------------------------------------------------------------------------
# spectra
def jonswap_A_gamma(gamma: float) -> float:
    """Normalising factor ``A_gamma = 1 - 0.287 ln(gamma)`` [-] (DNV-RP-C205)."""
    return 1.0 - 0.287 * math.log(gamma)


def jonswap(omega, Hs: float, Tp: float, gamma: float, renormalise: bool = False) -> np.ndarray:
    """JONSWAP spectral density ``S(omega)`` [m^2 s/rad], DNV-RP-C205 form (theory §7).

    Parameters
    ----------
    omega
        Angular frequencies [rad/s] (> 0).
    Hs, Tp
        Significant wave height [m] and peak period [s].
    gamma
        Peak enhancement factor [-], ``1 <= gamma`` (``gamma = 1``: Pierson-Moskowitz).
    renormalise
        ``False``: the standard ``A_gamma``, whose integral gives ``Hm0 = 4 sqrt(m0)`` slightly
        off ``Hs`` (11.077 m for 11.095 m at gamma = 1.67, -0.16 %). ``True``: ``A_gamma`` is
        replaced by the factor that makes ``4 sqrt(m0)`` over ``(0, inf)`` exactly ``Hs``.
    """
    omega = np.asarray(omega, dtype=float)
    wp = 2.0 * math.pi / Tp
    A = jonswap_A_gamma(gamma)
    if renormalise and Hs > 0:
        A = A * (Hs / (4.0 * math.sqrt(spectral_moment(
            lambda w: jonswap(w, Hs, Tp, gamma), 0, peak=wp))))**2
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        sigma = np.where(omega <= wp, 0.07, 0.09)
        peak = gamma ** np.exp(-((omega - wp) ** 2) / (2.0 * sigma**2 * wp**2))
        s = A * 5.0 / 16.0 * Hs**2 * wp**4 * omega**-5.0 * np.exp(-1.25 * (omega / wp) ** -4.0) * peak
    return np.where(omega > 0, s, 0.0)


def spectral_moment(spectrum, n: int = 0, peak: float = 1.0, lo: float = 0.0,
                    hi: float = math.inf) -> float:
    """``m_n = int omega^n S(omega) d omega`` over ``(lo, hi)`` by adaptive quadrature."""
    f = lambda w: float(w**n * spectrum(np.array([w]))[0])  # noqa: E731
    parts = [p for p in (lo, min(max(peak, lo), hi), hi)]
    total = 0.0
    for a, b in zip(parts[:-1], parts[1:]):
        if b > a:
            total += integrate.quad(f, a, b, limit=400, epsabs=0.0, epsrel=1e-10)[0]
    return total


def npd_spectrum(freq, U0: float, z: float) -> np.ndarray:
    """NPD (Froya) wind spectrum ``S(f)`` [(m/s)^2/Hz] at height ``z`` [m] (theory §7).

    ``U0`` is the 1-hour mean speed at 10 m [m/s], ``freq`` in Hz.
    """
    f = np.asarray(freq, dtype=float)
    n = 0.468
    ft = 172.0 * f * (z / 10.0) ** (2.0 / 3.0) * (U0 / 10.0) ** -0.75
    return 320.0 * (U0 / 10.0) ** 2 * (z / 10.0) ** 0.45 / (1.0 + ft**n) ** (5.0 / (3.0 * n))


def npd_mean_speed(U0: float, z) -> np.ndarray:
    """NPD 1-hour mean profile ``U(z) = U0 [1 + C ln(z/10)]`` [m/s], ``C = 0.0573 sqrt(1 + 0.148 U0)``."""
    C = 5.73e-2 * math.sqrt(1.0 + 0.148 * U0)
    return U0 * (1.0 + C * np.log(np.asarray(z, dtype=float) / 10.0))


def npd_turbulence_intensity(U0: float, z) -> np.ndarray:
    """NPD ``I_u(z) = 0.06 (1 + 0.043 U0) (z/10)^-0.22`` [-]."""
    return 0.06 * (1.0 + 0.043 * U0) * (np.asarray(z, dtype=float) / 10.0) ** -0.22


def npd_speed_at_averaging_time(U0: float, z, averaging_time: float) -> np.ndarray:
    """Mean speed [m/s] over ``averaging_time`` [s] at ``z`` [m]: ``U(z)[1 - 0.41 I_u ln(t/3600)]``."""
    return npd_mean_speed(U0, z) * (1.0 - 0.41 * npd_turbulence_intensity(U0, z)
                                    * math.log(averaging_time / 3600.0))


def npd_one_hour_speed(speed: float, z: float, averaging_time: float) -> float:
    """Invert :func:`npd_speed_at_averaging_time`: the 1-hour speed at 10 m ``U0`` [m/s]."""
    if averaging_time == 3600.0 and z == 10.0:
        return speed
    g = lambda u0: float(npd_speed_at_averaging_time(u0, z, averaging_time)) - speed  # noqa: E731
    return brentq(g, 1e-6, 10.0 * speed + 1.0, xtol=1e-12)


# --------------------------------------------------------------------------------------------
# drift coefficient of a vertical circular cylinder
def cylinder_drift_coefficient(kR) -> np.ndarray:
    """Non-dimensional mean drift ``f(kR) = F / (rho g R a^2)`` [-] of a vertical cylinder.

    Far-field (Maruo) momentum formula with the MacCamy-Fuchs scattered wave (theory §7,
    item 10): ``f = 1/(2 pi kR) int_0^{2pi} |S(theta)|^2 (1 - cos theta) d theta`` with
    ``S = -sum_n eps_n J_n'(kR)/H_n'(kR) cos(n theta)``. Limits: ``(5 pi^2/16)(kR)^3`` for
    ``kR -> 0`` and ``2/3`` for ``kR -> inf``. The trapezoidal rule on ``4 n_max + 8``
    points integrates the trigonometric polynomial exactly.
    """
    kR = np.atleast_1d(np.asarray(kR, dtype=float))
    out = np.empty_like(kR)
    if kR.size == 0:
        return out
    nmaxs = [int(x + 4.0 * x ** (1.0 / 3.0) + 10) for x in kR]
    # the Bessel ratios J_n'/H_n' of the orders 0..nmax of every kR: J and H1 of the orders
    # -1..nmax+1 in one call each, the derivatives by the recurrence scipy's jvp/h1vp use,
    # (L_{n-1} - L_{n+1}) / 2 with the same operations (the same numbers, half the calls)
    counts = np.asarray(nmaxs) + 3
    orders = np.concatenate([np.arange(-1, nm + 2) for nm in nmaxs])
    args = np.repeat(kR, counts)
    lo = np.concatenate([s0 + np.arange(nm + 1) for s0, nm in zip(np.cumsum(counts) - counts, nmaxs)])
    J, H = jv(orders, args), hankel1(orders, args)
    dJ = (J[lo] + -1.0 * J[lo + 2]) / 2.0
    dH = (H[lo] + -1.0 * H[lo + 2]) / 2.0
    ratios = np.split(dJ / dH, np.cumsum(np.asarray(nmaxs) + 1)[:-1])
    # the quadrature of one truncation order serves every kR of that order (the same
    # numbers as building it per kR: only the cosines are shared)
    quad: dict[int, tuple] = {}
    for j, x in enumerate(kR):
        nmax = nmaxs[j]
        q = quad.get(nmax)
        if q is None:
            m = 4 * nmax + 8
            th = 2.0 * math.pi * np.arange(m) / m
            n = np.arange(nmax + 1)
            q = quad[nmax] = (np.where(n == 0, 1.0, 2.0), np.cos(np.outer(th, n)), 1.0 - np.cos(th))
        eps, cos_nth, weight = q
        S = cos_nth @ (-eps * ratios[j])
        out[j] = np.mean(np.abs(S) ** 2 * weight) / x
    return out


# --------------------------------------------------------------------------------------------
# specs
@dataclass(frozen=True)
class WaveSpec:
    """Long-crested JONSWAP sea state and its discretisation (SI).

    Attributes
    ----------
    Hs, Tp, gamma
        Significant height [m] (0: calm), peak period [s], peak enhancement [-].
    heading
        Travel direction [rad] counter-clockwise from +x.
    renormalise
        Scale the spectrum to give exactly ``Hs`` (see :func:`jonswap`).
    n_components
        Number of components (>= 1; the paper case uses 600 >= 500, theory §7 item 9).
    omega_low, omega_high
        Band of the components [rad/s]; one component per equal-width bin, at a uniformly
        random position inside its bin (frequency jitter) so the record never repeats.
    """

    Hs: float = 0.0
    Tp: float = 10.0
    gamma: float = 1.0
    heading: float = math.pi
    renormalise: bool = False
    n_components: int = 600
    omega_low: float = 0.2
    omega_high: float = 2.5

    def __post_init__(self):
        _check(self.Hs >= 0 and math.isfinite(self.Hs), "environment.Hs", self.Hs, "must be >= 0 [m]")
        _check(self.Tp > 0, "environment.Tp", self.Tp, "must be positive [s]")
        _check(self.gamma >= 1.0, "environment.gamma", self.gamma, "must be >= 1")
        _check(0 < self.omega_low < self.omega_high, "environment.wave_omega_low/high",
               (self.omega_low, self.omega_high), "must satisfy 0 < low < high [rad/s]")

    def spectrum(self, omega) -> np.ndarray:
        """``S(omega)`` [m^2 s/rad]."""
        return jonswap(omega, self.Hs, self.Tp, self.gamma, self.renormalise)


@dataclass(frozen=True)
class WindSpec:
    """NPD wind: 1-hour mean ``U0`` at 10 m [m/s] and the gust discretisation.

    ``freq_low``/``freq_high`` [Hz] bound the gust components, spaced uniformly in
    ``log(freq)`` with random jitter inside each bin (fine resolution near the surge
    resonance, ~0.005 Hz).
    """

    U0: float = 0.0
    heading: float = math.pi
    n_components: int = 600
    freq_low: float = 1e-4
    freq_high: float = 0.5

    def __post_init__(self):
        _check(self.U0 >= 0 and math.isfinite(self.U0), "environment.wind_speed", self.U0,
               "must be >= 0 [m/s]")
        _check(0 < self.freq_low < self.freq_high, "environment.wind_freq_low/high",
               (self.freq_low, self.freq_high), "must satisfy 0 < low < high [Hz]")

    def mean_speed(self, z) -> np.ndarray:
        """1-hour mean speed at height ``z`` [m] [m/s]."""
        return npd_mean_speed(self.U0, z)

    def spectrum(self, freq, z: float) -> np.ndarray:
        """Gust spectrum [(m/s)^2/Hz] at ``z`` [m]."""
        return npd_spectrum(freq, self.U0, z)


@dataclass(frozen=True)
class CurrentSpec:
    """Current speed profile: linear between the points, held below the deepest (Table 4).

    ``depth`` [m] (>= 0, increasing, downward) and ``speed`` [m/s] tuples; ``heading`` [rad].
    """

    depth: tuple = (0.0,)
    speed: tuple = (0.0,)
    heading: float = math.pi

    def __post_init__(self):
        d, s = np.asarray(self.depth), np.asarray(self.speed)
        _check(len(d) == len(s) and len(d) >= 1, "environment.current_depth/current_speed",
               (len(d), len(s)), "must have equal, non-zero lengths")
        _check(bool(np.all(d >= 0)) and bool(np.all(np.diff(d) > 0)), "environment.current_depth",
               self.depth, "must be >= 0 and strictly increasing [m]")
        _check(bool(np.all(s >= 0)), "environment.current_speed", self.speed, "must be >= 0")

    def speed_at(self, z) -> np.ndarray:
        """Speed [m/s] at elevation ``z`` [m] (``z <= 0``; depth ``-z``)."""
        return np.interp(-np.asarray(z, dtype=float), self.depth, self.speed)


@dataclass(frozen=True)
class DriftSpec:
    """Mean-drift coefficient ``D(omega) = F / a^2`` [N/m^2] for Newman's approximation.

    ``model``: ``"cylinder"`` (vertical circular cylinder of the hull radius,
    :func:`cylinder_drift_coefficient`), ``"table"`` (``omega`` [rad/s] and ``coefficient``
    [N/m^2], linear, held outside) or ``"none"``.
    """

    model: str = "cylinder"
    omega: tuple = ()
    coefficient: tuple = ()

    def __post_init__(self):
        _check(self.model in ("cylinder", "table", "none"), "environment.drift_model", self.model,
               "must be 'cylinder', 'table' or 'none'")
        if self.model == "table":
            _check(len(self.omega) == len(self.coefficient) >= 2 and bool(np.all(np.diff(self.omega) > 0)),
                   "environment.drift_omega/drift_coefficient", (self.omega, self.coefficient),
                   "must be equal-length arrays (>= 2) with increasing omega")


@dataclass(frozen=True)
class EnvironmentSpec:
    """The case's ``[environment]``: waves, wind, current, drift, seed, tables (SI)."""

    waves: WaveSpec = WaveSpec()
    wind: WindSpec = WindSpec()
    current: CurrentSpec = CurrentSpec()
    drift: DriftSpec = DriftSpec()
    seed: int = 1
    ramp_time: float = 0.0
    table_step: float = 0.25

    def __post_init__(self):
        _check(self.ramp_time >= 0, "environment.ramp_time", self.ramp_time, "must be >= 0 [s]")
        _check(self.table_step > 0, "environment.table_step", self.table_step, "must be positive [s]")
        if self.waves.Hs > 0:
            _check(self.table_step <= self.waves.Tp / 20, "environment.table_step",
                   self.table_step, f"must be at most Tp/20 = {self.waves.Tp / 20:g} s (Tp = "
                   f"{self.waves.Tp:g} s) for the forcing tables to resolve the waves [s]")

    @classmethod
    def from_table(cls, t: Table) -> EnvironmentSpec:
        """Read an SI :class:`~symmoor.case.Table` of the ``[environment]`` section.

        Keys (paper units shown; any unit suffix of :mod:`symmoor.units` works):
        ``heading`` (``"toward -x"``...) or ``heading_deg``; ``wave_spectrum = "JONSWAP"``,
        ``Hs_ft``, ``Tp_s``, ``gamma``, ``renormalise_Hs``, ``wave_components``,
        ``wave_omega_low``/``wave_omega_high`` [rad/s], ``wave_heading_deg``;
        ``wind_spectrum = "NPD"``, ``wind_speed_knot``, ``wind_averaging_time_s``,
        ``wind_reference_height_m``, ``wind_components``, ``wind_freq_low``/``wind_freq_high``
        [Hz], ``wind_heading_deg``; ``current_depth_ft``, ``current_speed_ftps`` (arrays),
        ``current_heading_deg``; ``drift_model``, ``drift_omega``, ``drift_coefficient``;
        ``seed``, ``ramp_time_s``, ``table_step_s``. Unknown keys are left for
        :meth:`~symmoor.case.Table.check_unused` to report.
        """
        heading = heading_angle(t, "heading", math.pi)
        t.text("wave_spectrum", "JONSWAP", choices=("JONSWAP",))
        t.text("wind_spectrum", "NPD", choices=("NPD",))
        waves = WaveSpec(
            Hs=t.number("Hs", 0.0, nonnegative=True), Tp=t.number("Tp", 10.0, positive=True),
            gamma=t.number("gamma", 1.0), heading=heading_angle(t, "wave_heading", heading),
            renormalise=read_flag(t, "renormalise_Hs", False),
            n_components=read_int(t, "wave_components", 600),
            omega_low=t.number("wave_omega_low", 0.2, positive=True),
            omega_high=t.number("wave_omega_high", 2.5, positive=True))
        speed = t.number("wind_speed", 0.0, nonnegative=True)
        avg = t.number("wind_averaging_time", 3600.0, positive=True)
        zref = t.number("wind_reference_height", 10.0, positive=True)
        wind = WindSpec(U0=npd_one_hour_speed(speed, zref, avg) if speed > 0 else 0.0,
                        heading=heading_angle(t, "wind_heading", heading),
                        n_components=read_int(t, "wind_components", 600),
                        freq_low=t.number("wind_freq_low", 1e-4, positive=True),
                        freq_high=t.number("wind_freq_high", 0.5, positive=True))
        if "current_depth" in t or "current_speed" in t:
            current = CurrentSpec(read_array(t, "current_depth"), read_array(t, "current_speed"),
                                  heading_angle(t, "current_heading", heading))
        else:
            current = CurrentSpec(heading=heading_angle(t, "current_heading", heading))
        model = t.text("drift_model", "cylinder", choices=("cylinder", "table", "none"))
        drift = DriftSpec(model, read_array(t, "drift_omega"), read_array(t, "drift_coefficient")) \
            if model == "table" else DriftSpec(model)
        return cls(waves, wind, current, drift, seed=read_int(t, "seed", 1, minimum=0),
                   ramp_time=t.number("ramp_time", 0.0, nonnegative=True),
                   table_step=t.number("table_step", 0.25, positive=True))


# --------------------------------------------------------------------------------------------
# realisations
def _rng(seed: int, stream: int) -> np.random.Generator:
    # independent streams per seed: waves 1, wind 2 (theory §7 item 12 suggests seeds 1 and 2)
    return np.random.default_rng([int(seed), stream])


@dataclass(frozen=True)
class WaveComponents:
    """One wave realisation: ``omega`` [rad/s], ``amplitude`` [m], ``phase`` [rad], ``k`` [1/m]."""

    omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    k: np.ndarray
    heading: float

    @property
    def complex_amplitude(self) -> np.ndarray:
        """``a_i exp(i phi_i)`` [m]."""
        return self.amplitude * np.exp(1j * self.phase)

    def _sum(self, factor, t, s: float = 0.0) -> np.ndarray:
        t = np.atleast_1d(np.asarray(t, dtype=float))
        ph = np.outer(t, self.omega) - self.k * s
        return np.real(np.exp(1j * ph) @ (self.complex_amplitude * factor))

    def elevation(self, t, s: float = 0.0) -> np.ndarray:
        """Direct cosine sum ``eta(s, t)`` [m] (oracle; use forcing tables for long records)."""
        return self._sum(1.0, t, s)

    def velocity(self, z: float, t, s: float = 0.0) -> np.ndarray:
        """Horizontal particle velocity along the heading [m/s] at elevation ``z <= 0`` [m]."""
        return self._sum(self.omega * np.exp(self.k * z), t, s)

    def acceleration(self, z: float, t, s: float = 0.0) -> np.ndarray:
        """Horizontal particle acceleration along the heading [m/s^2] at ``z <= 0`` [m]."""
        return self._sum(1j * self.omega**2 * np.exp(self.k * z), t, s)

    def vertical_velocity(self, z: float, t, s: float = 0.0) -> np.ndarray:
        """Vertical particle velocity [m/s] at ``z <= 0`` [m]."""
        return self._sum(1j * self.omega * np.exp(self.k * z), t, s)

    def dynamic_pressure(self, z: float, t, s: float = 0.0, rho: float = RHO_WATER) -> np.ndarray:
        """Linear dynamic pressure ``rho g a e^{kz} cos(...)`` [Pa] at ``z <= 0`` [m]."""
        return self._sum(rho * G * np.exp(self.k * z), t, s)


@dataclass(frozen=True)
class WindComponents:
    """One gust realisation: ``omega`` [rad/s], ``amplitude`` [m/s], ``phase`` [rad]."""

    omega: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    height: float

    def gust(self, t) -> np.ndarray:
        """Direct cosine sum ``u(t)`` [m/s] (oracle)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        return np.real(np.exp(1j * np.outer(t, self.omega)) @ (self.amplitude * np.exp(1j * self.phase)))


def _jittered_bins(edges: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    return edges[:-1] + rng.random(len(edges) - 1) * np.diff(edges)


def wave_components(spec: WaveSpec, seed: int) -> WaveComponents:
    """Seeded JONSWAP realisation: one component per equal bin at a random (jittered) frequency.

    ``a_i = sqrt(2 S(omega_i) d omega)``, phases uniform on ``[0, 2 pi)``. The same seed
    gives the same components bit for bit (numpy ``default_rng([seed, 1])``).
    """
    rng = _rng(seed, 1)
    edges = np.linspace(spec.omega_low, spec.omega_high, spec.n_components + 1)
    omega = _jittered_bins(edges, rng)
    phase = rng.uniform(0.0, 2.0 * math.pi, spec.n_components)
    amp = np.sqrt(2.0 * spec.spectrum(omega) * np.diff(edges)) if spec.Hs > 0 else np.zeros_like(omega)
    return WaveComponents(omega, amp, phase, omega**2 / G, spec.heading)


def wind_components(spec: WindSpec, height: float, seed: int) -> WindComponents:
    """Seeded NPD gust realisation at ``height`` [m]: bins uniform in ``log f``, jittered.

    ``b_j = sqrt(2 S(f_j) d f_j)`` with ``S`` in (m/s)^2/Hz, phases uniform
    (``default_rng([seed, 2])``).
    """
    rng = _rng(seed, 2)
    edges = np.geomspace(spec.freq_low, spec.freq_high, spec.n_components + 1)
    freq = _jittered_bins(edges, rng)
    phase = rng.uniform(0.0, 2.0 * math.pi, spec.n_components)
    amp = np.sqrt(2.0 * spec.spectrum(freq, height) * np.diff(edges)) if spec.U0 > 0 \
        else np.zeros_like(freq)
    return WindComponents(2.0 * math.pi * freq, amp, phase, height)


def drift_coefficient(spec: DriftSpec, omega, radius: float, rho: float = RHO_WATER) -> np.ndarray:
    """Mean-drift coefficient ``D(omega)`` [N/m^2] (force per squared wave amplitude)."""
    omega = np.asarray(omega, dtype=float)
    if spec.model == "none":
        return np.zeros_like(omega)
    if spec.model == "table":
        return np.interp(omega, spec.omega, spec.coefficient)
    return rho * G * radius * cylinder_drift_coefficient(omega**2 / G * radius)


def mean_drift_force(env: EnvironmentSpec, radius: float, rho: float = RHO_WATER) -> float:
    """A-priori mean drift force ``2 int S(omega) D(omega) d omega`` [N] over the component band."""
    w = env.waves
    if w.Hs == 0 or env.drift.model == "none":
        return 0.0
    om, D = _drift_grid(env.drift, w.omega_low, w.omega_high, float(radius), float(rho))
    return float(2.0 * integrate.simpson(w.spectrum(om) * D, x=om))


@functools.lru_cache(maxsize=16)
def _drift_grid(drift: DriftSpec, lo: float, hi: float, radius: float, rho: float):
    """``D(omega)`` on the 4001-point quadrature grid of :func:`mean_drift_force`, computed once
    per hull and band (seconds for the cylinder; it does not depend on the sea state)."""
    om = np.linspace(lo, hi, 4001)
    D = drift_coefficient(drift, om, radius, rho)
    om.flags.writeable = D.flags.writeable = False
    return om, D
