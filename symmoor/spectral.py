"""Frequency-domain response of the moored spar, from the linearised time-domain graph.

:func:`frequency_response`: transfer functions from waves, gusts and slow drift to surge and
line tensions, response spectra and standard deviations, with the quadratic drag linearised
stochastically (Borgman). Frequency domain only: the same statistics from IDAS runs are
:func:`symmoor.storm.time_domain_std`; :mod:`symmoor.spar_linear` re-exports both.

Harmonic convention ``x(t) = Re(X exp(+i omega t))``. SI units throughout.

References
----------
Borgman (1967), J. Waterways Harbors Div. 93(2) (equivalent linearisation of Morison drag);
Newman (1974) (second-order slow-drift approximation); OMAE2010-20040 theory §7.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.special import erf

from .environment import drift_coefficient, mean_drift_force, npd_spectrum
from .errors import ModelError, SolverError
from .dae import Dae
from .forcing import wave_channel_coefficients
from .linear import LinearModel, linearize
from .model import SparParts, build_parts, spar_equilibrium, spar_model

__all__ = ["SpectralResponse", "frequency_response"]

log = logging.getLogger(__name__)

# ---------------------------------------------------------------------------------------------
# frequency-domain response
# ---------------------------------------------------------------------------------------------
def _expected_abs(mu, sigma):
    """``E|u|`` of a Gaussian ``u`` with mean ``mu`` and standard deviation ``sigma``."""
    mu, sigma = np.abs(np.asarray(mu, float)), np.asarray(sigma, float)
    s = np.maximum(sigma, 1e-300)
    return s * math.sqrt(2 / math.pi) * np.exp(-mu**2 / (2 * s**2)) + mu * erf(mu / (s * math.sqrt(2)))


def _trapz(y, x, axis=-1):
    return np.trapezoid(y, x, axis=axis)


def _drift_spectrum(env, geo, mu, n_inner: int = 3000) -> np.ndarray:
    """One-sided spectrum of the slow-drift force ``|X|^2`` [N^2 s/rad] at difference frequencies ``mu``.

    With ``X = sum a_i sqrt(D_i) exp(i(w_i t + phi_i))`` (symmoor.forcing) the fluctuation of
    ``|X|^2`` has ``S_F(mu) = 8 int S(w) D(w) S(w + mu) D(w + mu) dw`` over the wave band; its
    integral is the squared mean drift force.
    """
    w = env.waves
    om = np.linspace(w.omega_low, w.omega_high, n_inner)
    SD = w.spectrum(om) * drift_coefficient(env.drift, om, geo.drift_radius, geo.rho)
    mu = np.atleast_1d(mu)
    out = np.empty(mu.size)
    for k, m in enumerate(mu):
        shifted = np.interp(om + m, om, SD, right=0.0)
        out[k] = 8.0 * _trapz(SD * shifted, om)
    return out


@dataclass(frozen=True)
class SpectralResponse:
    """Frequency-domain response of the spar to waves, gusts and slow drift.

    Attributes
    ----------
    rope_model
        Line model.
    omega
        Frequencies [rad/s].
    outputs
        Output names (e.g. ``hull.surge``, ``line1.tension``).
    transfer
        Source (``waves``, ``wind``, ``drift``) -> complex (n_omega, n_outputs): per unit wave
        amplitude [unit/m], per unit gust speed [unit/(m/s)], per unit drift force [unit/N].
    input_spectra
        Source -> one-sided spectrum [m^2 s/rad, (m/s)^2 s/rad, N^2 s/rad].
    spectra
        Output -> one-sided response spectrum [unit^2 s/rad] (all sources).
    std
        Output -> ``{"waves", "wind", "drift", "total"}`` standard deviations [unit].
    drag_factors
        Per strip, the stochastic-to-deterministic drag linearisation ratio
        ``E|u_r| / |mean u_r|`` [-] (1 without stochastic linearisation).
    iterations
        Fixed-point iterations of the drag linearisation.
    linear
        The final linear model (inputs ``waves``, ``wind``, ``drift`` in the order above are
        not columns: the wave input combines the wave channels per frequency).
    """

    rope_model: str
    omega: np.ndarray
    outputs: tuple[str, ...]
    transfer: dict
    input_spectra: dict
    spectra: dict
    std: dict
    drag_factors: np.ndarray
    iterations: int
    linear: LinearModel = field(repr=False)

    def component_spectra(self, output: str) -> dict[str, np.ndarray]:
        """Source -> the response spectrum of ``output`` to that source alone,
        ``|H(omega)|^2 S_source(omega)`` [unit^2 s/rad]."""
        k = self.outputs.index(output)
        return {s: np.abs(H[:, k]) ** 2 * self.input_spectra[s] for s, H in self.transfer.items()}

    def rows(self) -> list[dict]:
        """One dict per output: ``output`` and the standard deviations per source."""
        return [{"output": o, **self.std[o]} for o in self.outputs]


def _state_transfer(A, B, omega):
    n = A.shape[0]
    M = 1j * omega[:, None, None] * np.eye(n) - A[None]
    return np.linalg.solve(M, np.broadcast_to(B.astype(complex), (omega.size, *B.shape)))


def frequency_response(case, rope_model: str = "sls", parts: SparParts | None = None, *,
                       outputs: Sequence[str] = ("hull.surge", "line1.tension"), omega=None,
                       stochastic_drag: bool = True, max_iter: int = 50, tol: float = 1e-6,
                       dae: Dae | None = None, p: dict | None = None) -> SpectralResponse:
    """Transfer functions, response spectra and standard deviations in the case's storm.

    The spar graph is linearised at its mean-load equilibrium with one value of every
    forcing table promoted to an input (at ``t = 0`` the Hermite look-up returns exactly that
    value): the wave channels (Morison inertia force and moment, keel pressure, strip
    velocities), the gust and ``drift_p``. Per frequency the wave channels combine by
    :func:`symmoor.forcing.wave_channel_coefficients` into one input per unit wave amplitude;
    the drift force ``F = p^2 + q^2`` linearised at ``p = sqrt(F_mean)`` gives
    ``dF = 2 p dp``. Spectra: JONSWAP over the wave band, NPD gusts at the wind centroid over
    the gust band, and the Newman slow-drift spectrum (see :func:`_drift_spectrum`); the
    three are independent, so response spectra add.

    Quadratic drag (``stochastic_drag=True``): the graph's linearisation gives each strip
    the drag slope ``rho C_d D dz |U_j|`` x 2 about the mean current ``U_j``; the statistical
    (Borgman) linearisation replaces it by ``rho C_d D dz E|u_r|`` (``E[d(|u|u)/du] = 2 E|u|``)
    for a Gaussian relative velocity ``u_r`` of mean ``U_j`` and standard deviation
    ``sigma_j`` (with zero current ``sqrt(8/pi) sigma_j rho C_d D/2`` per unit length).
    Both the damping (hull velocity) and the excitation (wave velocity) of the strip scale by
    ``E|u_r| / |U_j|``; ``sigma_j`` comes from the response itself, so the ratio is iterated
    to a fixed point (relative change below ``tol``). In-line (wave-heading) terms only: the
    paper's environment is collinear; transverse terms keep the deterministic slope.

    Parameters
    ----------
    outputs
        Output names of the spar model (``hull.surge``, ``line<i>.tension``, ...).
    omega
        Frequencies [rad/s]; default log-spaced from the lowest gust frequency to the top of
        the wave band, refined around the surge resonance.
    p
        Rope parameter values other than the case's (e.g. ``line<i>.tau`` [s]).
    """
    parts = parts or build_parts(case, 60.0, window=None)
    dae = dae or spar_model(case, rope_model, parts=parts)
    fo, env, geo = parts.forcing, case.environment, parts.forcing.geometry
    op = spar_equilibrium(dae, parts, p=p)
    wave_ch = [q for q in fo.channels if q in ("wave_force", "wave_moment", "wave_heave")
               or (q.startswith("u") and q[1:].isdigit())]
    ins = [f"{fo.name}.{q}[0]" for q in wave_ch] + [f"{fo.name}.gust[0]", f"{fo.name}.drift_p[0]"]
    lm0 = linearize(dae, op, inputs=ins, outputs=list(outputs))
    if omega is None:
        lo = 2 * math.pi * env.wind.freq_low
        omega = np.unique(np.r_[np.geomspace(lo, env.waves.omega_high, 4000),
                                np.linspace(0.005, 0.3, 3000)])
    omega = np.asarray(omega, float)
    coeff = wave_channel_coefficients(geo, omega)
    Gw = np.stack([coeff[q] for q in wave_ch], axis=1)              # (n_omega, n_wave)
    p0 = math.sqrt(max(mean_drift_force(env, geo.drift_radius, geo.rho), 0.0))
    band_w = (omega >= env.waves.omega_low) & (omega <= env.waves.omega_high)
    S_eta = np.where(band_w, env.waves.spectrum(omega), 0.0)
    f = omega / (2 * math.pi)
    band_g = (f >= env.wind.freq_low) & (f <= env.wind.freq_high)
    S_gust = np.where(band_g, npd_spectrum(f, env.wind.U0, geo.wind_height) / (2 * math.pi), 0.0) \
        if env.wind.U0 > 0 else np.zeros_like(omega)
    S_drift = _drift_spectrum(env, geo, omega) if p0 > 0 else np.zeros_like(omega)

    # strips: which inputs are strip velocities, the hull velocities they load
    z = np.asarray(geo.strip_z)
    strip_cols = [wave_ch.index(f"u{j}") for j in range(len(z))]
    cw = math.cos(env.waves.heading)
    if abs(cw) < 1e-9:
        raise ModelError("stochastic drag linearisation needs waves with an x component")
    mu = case.environment.current.speed_at(z) * math.cos(env.current.heading)
    iv0 = lm0.state_index("hull.surge_vel")
    iv4 = lm0.state_index("hull.pitch_vel") if "hull.pitch_vel" in lm0.states else None
    ix0 = lm0.state_index("hull.surge")
    ix4 = lm0.state_index("hull.pitch") if "hull.pitch" in lm0.states else None
    Gu = Gw[:, strip_cols]                                          # wave velocity per strip

    rho = np.ones(len(z))
    it = 0
    while True:
        A, B, C, D = lm0.A.copy(), lm0.B.copy(), lm0.C.copy(), lm0.D.copy()
        for j, c in enumerate(strip_cols):
            dr = rho[j] - 1.0
            if dr == 0.0:
                continue
            for M_, N_ in ((A, B), (C, D)):
                col = N_[:, c].copy()
                M_[:, iv0] -= dr * col / cw
                if iv4 is not None:
                    M_[:, iv4] -= dr * z[j] * col / cw
                N_[:, c] += dr * col
        X = _state_transfer(A, B, omega)                            # (n_omega, nx, nu)
        nw = len(wave_ch)
        Xw = np.einsum("wxk,wk->wx", X[:, :, :nw], Gw)               # per unit wave amplitude
        Xg, Xd = X[:, :, nw], X[:, :, nw + 1] / (2 * p0) if p0 > 0 else X[:, :, nw + 1] * 0
        if not stochastic_drag:
            break

        def vel(Xs):                                                # hull strip velocity
            v = 1j * omega[:, None] * (Xs[:, ix0, None] + (z[None] * Xs[:, ix4, None]
                                                           if ix4 is not None else 0.0))
            return v
        ur_w = cw * Gu - vel(Xw)
        var = (_trapz(np.abs(ur_w) ** 2 * S_eta[:, None], omega, axis=0)
               + _trapz(np.abs(vel(Xg)) ** 2 * S_gust[:, None], omega, axis=0)
               + _trapz(np.abs(vel(Xd)) ** 2 * S_drift[:, None], omega, axis=0))
        if np.any(np.abs(mu) == 0):
            raise ModelError("stochastic drag linearisation needs a mean current at every strip "
                             f"(current speeds {np.abs(mu)} m/s)")
        new = _expected_abs(mu, np.sqrt(var)) / np.abs(mu)
        it += 1
        change = float(np.max(np.abs(new - rho) / rho))
        rho = new
        if change < tol:
            break
        if it >= max_iter:
            raise SolverError(f"stochastic drag linearisation did not converge in {max_iter} "
                              f"iterations (last relative change {change:.3g})")
    lm = LinearModel(A, B, C, D, lm0.states, lm0.inputs, lm0.outputs, op)
    Hw = np.einsum("ox,wxk->wok", C, X) + D[None]                   # (n_omega, ny, nu)
    H = {"waves": np.einsum("wok,wk->wo", Hw[:, :, :nw], Gw),
         "wind": Hw[:, :, nw],
         "drift": Hw[:, :, nw + 1] / (2 * p0) if p0 > 0 else Hw[:, :, nw + 1] * 0}
    S_in = {"waves": S_eta, "wind": S_gust, "drift": S_drift}
    spectra, std = {}, {}
    for k, o in enumerate(outputs):
        parts_ = {s: np.abs(H[s][:, k]) ** 2 * S_in[s] for s in H}
        spectra[o] = sum(parts_.values())
        std[o] = {s: float(math.sqrt(_trapz(v, omega))) for s, v in parts_.items()}
        std[o]["total"] = float(math.sqrt(_trapz(spectra[o], omega)))
    return SpectralResponse(rope_model, omega, tuple(outputs), H, S_in, spectra, std, rho, it, lm)
