"""Viscoelastic rope laws: the Standard Linear Solid (SLS) and the Wiechert model.

Each law exists twice (docs/material.md):

* as closed forms, vectorised over numpy arrays (relaxation modulus, creep compliance,
  storage and loss stiffness, damping ratio, natural period): the test oracles and quick
  design tools;
* as a symbolic :class:`~symmoor.dae.Block` with one Maxwell-arm state per relaxation time,
  usable in any DAE, driven by strain (tension explicit) or by tension (strain algebraic).

Stiffnesses are axial stiffnesses ``EA`` in any consistent unit: force [N] for a rope, or
force per length [N/m] for the one-degree-of-freedom spring of the paper's Fig 8.

Maxwell-arm form, arm k with stiffness ``EA_k`` and relaxation time ``tau_k``::

    dz_k/dt = (eps - z_k) / tau_k,        T = AE_inf * eps + sum_k EA_k (eps - z_k)

so that ``E(t) = AE_inf + sum_k EA_k exp(-t / tau_k)`` and, for one arm, ``E0A = AE_inf + EA_1``.

References
----------
OMAE2010-20040 (Kim, Kyoung & Sablok), Eqs 1-5 and 11-15, in the corrected forms of the
theory §§1.4-1.7 and 2.4-2.6; symbols in docs/notation.md.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import casadi as ca
import numpy as np
from scipy.optimize import brentq

from .dae import Block, assemble, sym
from .simulate import simulate

__all__ = ["Wiechert", "SLS", "complex_modulus", "storage_stiffness_sym", "loss_stiffness_sym"]

TWO_PI_SQ = 4.0 * math.pi**2


def _positive(name: str, value, error: type[Exception] = ValueError) -> float:
    """``float(value)``, or ``error`` naming ``name`` and the value when not positive and finite
    (text and booleans are not numbers here, even if ``float`` would take them)."""
    if isinstance(value, (str, bytes, bool, np.bool_)):
        raise error(f"{name} must be a positive number, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise error(f"{name} must be a positive number, got {value!r}") from None
    if not math.isfinite(v) or v <= 0.0:
        raise error(f"{name} must be a positive finite number, got {value!r}")
    return v


def _periods(period, name: str = "period") -> np.ndarray:
    """``period`` [s] as a float array, or ValueError naming it when a value is negative or
    not a number (0 and infinity are the storm and static limits)."""
    if isinstance(period, (str, bytes)):
        raise ValueError(f"{name} must be numbers >= 0 [s], got {period!r}")
    x = np.asarray(period, dtype=float)
    ok = ~np.isnan(x) & (x >= 0)
    if not np.all(ok):
        raise ValueError(f"{name} must be >= 0 [s], got {x[~ok].ravel()[0]!r}")
    return x


def complex_modulus(omega, AE_inf, arms: Sequence[tuple[float, float]]) -> np.ndarray:
    """``K*(omega) = AE_inf + sum_k EA_k i omega tau_k / (1 + i omega tau_k)`` (numpy, complex).

    Harmonic convention ``x(t) = Re(X exp(+i omega t))``; ``omega`` [rad/s]; ``arms``
    ``[(EA_k, tau_k), ...]`` (``EA_k = 0`` allowed: a rope without an arm). With
    ``AE_inf = 1`` and ``EA_k = r_k`` this is the lumped line's rope-law factor
    (:func:`symmoor.spar_linear.rope_shape`). Its real part at ``omega = 2 pi / T`` is Eq 12.
    """
    iw = 1j * np.asarray(omega, dtype=float)
    EA = np.array([float(e) for e, _ in arms])
    tau = np.array([float(t) for _, t in arms])
    iwt = iw[..., None] * tau
    return AE_inf + np.sum(EA * iwt / (1.0 + iwt), axis=-1)


def storage_stiffness_sym(period, AE_inf, EA, tau):
    """Storage stiffness ``K'(T)`` of a Wiechert rope as a CasADi expression (Eq 12).

    ``K'(T) = AE_inf + sum_k EA_k 4 pi^2 / (4 pi^2 + (T/tau_k)^2)``; one arm is the SLS with
    ``EA_1 = E0A - AE_inf``.

    Parameters
    ----------
    period
        Loading period T [s]: a number or a scalar CasADi expression.
    AE_inf
        Static stiffness [any stiffness unit]: number or scalar expression.
    EA, tau
        Arm stiffnesses [same unit] and relaxation times [s]: equal-length column vectors
        (CasADi expressions, or sequences of numbers/expressions).

    Returns
    -------
    casadi.MX or casadi.DM
        ``K'(T)`` [unit of ``AE_inf``].

    References
    ----------
    OMAE2010-20040 Eq 12 (theory §2.4).
    """
    EA = ca.vertcat(*EA) if isinstance(EA, (list, tuple)) else EA
    tau = ca.vertcat(*tau) if isinstance(tau, (list, tuple)) else tau
    x = period / tau
    return AE_inf + ca.sum1(EA * TWO_PI_SQ / (TWO_PI_SQ + x * x))


def loss_stiffness_sym(period, EA, tau):
    """Loss stiffness ``K''(T) = sum_k EA_k 2 pi (T/tau_k) / (4 pi^2 + (T/tau_k)^2)`` of a
    Wiechert rope as a CasADi expression (Eq 13 with the factor 2 pi, theory §2.4); arguments
    as :func:`storage_stiffness_sym`. ``K' + i K''`` is :func:`complex_modulus` at
    ``omega = 2 pi / T``."""
    EA = ca.vertcat(*EA) if isinstance(EA, (list, tuple)) else EA
    tau = ca.vertcat(*tau) if isinstance(tau, (list, tuple)) else tau
    x = period / tau
    return ca.sum1(EA * (2.0 * math.pi) * x / (TWO_PI_SQ + x * x))


class Wiechert:
    """Generalised Maxwell (Wiechert) rope: a static spring ``AE_inf`` and N Maxwell arms.

    Parameters
    ----------
    AE_inf
        Static (long-term) stiffness [N, or N/m].
    arms
        ``[(EA_1, tau_1), ...]``: arm stiffness [same unit as ``AE_inf``] and relaxation
        time [s] of each arm, N >= 1.

    Raises
    ------
    ValueError
        For no arms, or a stiffness or relaxation time that is not positive and finite;
        the message names the parameter and its value.
    """

    def __init__(self, AE_inf: float, arms: Sequence[Sequence[float]]):
        self.AE_inf = _positive("AE_inf", AE_inf)
        try:
            arms = [tuple(a) for a in arms]
        except TypeError:
            raise ValueError(f"arms must be a list of (EA_k, tau_k) pairs, got {arms!r}") from None
        if not arms:
            raise ValueError("arms must hold at least one (EA_k, tau_k) pair, got none")
        for k, a in enumerate(arms, start=1):
            if len(a) != 2:
                raise ValueError(f"arm {k} must be a pair (EA_{k}, tau_{k}), got {a!r}")
        self.EA = np.array([_positive(f"EA_{k}", a[0]) for k, a in enumerate(arms, 1)])
        self.tau_k = np.array([_positive(f"tau_{k}", a[1]) for k, a in enumerate(arms, 1)])

    # -- derived constants ------------------------------------------------------------------
    @property
    def arms(self) -> list[tuple[float, float]]:
        """The arms as ``[(EA_k, tau_k), ...]``."""
        return [(float(e), float(t)) for e, t in zip(self.EA, self.tau_k)]

    @property
    def E0A(self) -> float:
        """Instantaneous (storm, high-rate) stiffness ``AE_inf + sum EA_k``."""
        return float(self.AE_inf + self.EA.sum())

    @property
    def n_arms(self) -> int:
        """Number of Maxwell arms N."""
        return len(self.EA)

    def __repr__(self) -> str:
        return f"{type(self).__name__}(AE_inf={self.AE_inf!r}, arms={self.arms!r})"

    # -- closed forms -------------------------------------------------------------------------
    def relaxation_modulus(self, t):
        """Stiffness under a unit strain step, ``E(t) = AE_inf + sum EA_k exp(-t/tau_k)`` (Eq 2).

        ``t`` [s] >= 0, any array shape; returns the same shape.
        """
        t = np.asarray(t, dtype=float)
        return self.AE_inf + np.sum(self.EA * np.exp(-t[..., None] / self.tau_k), axis=-1)

    def retardation(self) -> tuple[np.ndarray, np.ndarray]:
        """Retardation times ``lambda_j`` [s] and weights ``c_j`` of the creep compliance.

        ``J(t) = 1/AE_inf - sum_j c_j exp(-t/lambda_j)``. The Laplace transform of the
        relaxation function is ``s E(s) = N(s)/D(s)`` with ``D = prod(1 + s tau_k)``; the
        retardation rates are the (real, negative) roots ``r_j`` of ``N`` and, by partial
        fractions of ``J(s) = D(s) / (s N(s))``, ``c_j = -D(r_j) / (r_j N'(r_j))``.
        """
        D = np.poly1d([1.0])
        for tk in self.tau_k:
            D = D * np.poly1d([tk, 1.0])
        N = self.AE_inf * D
        for k, (ek, tk) in enumerate(zip(self.EA, self.tau_k)):
            term = np.poly1d([ek * tk, 0.0])
            for j, tj in enumerate(self.tau_k):
                if j != k:
                    term = term * np.poly1d([tj, 1.0])
            N = N + term
        roots = np.sort(np.real(N.roots))
        c = -D(roots) / (roots * N.deriv()(roots))
        return -1.0 / roots, c

    def creep_compliance(self, t):
        """Strain per unit tension under a tension step, ``J(t)`` [1/stiffness] (Eq 5).

        Starts at ``1/E0A`` and tends to ``1/AE_inf``; for the SLS the retardation time is
        ``tau * E0A / AE_inf``.
        """
        t = np.asarray(t, dtype=float)
        lam, c = self.retardation()
        return 1.0 / self.AE_inf - np.sum(c * np.exp(-t[..., None] / lam), axis=-1)

    def complex_stiffness(self, omega):
        """Complex stiffness ``K*(omega) = AE_inf + sum EA_k i omega tau_k / (1 + i omega tau_k)``.

        Harmonic convention ``x(t) = Re(X exp(+i omega t))``; ``omega`` [rad/s].
        """
        return complex_modulus(omega, self.AE_inf, self.arms)

    def storage_stiffness(self, period):
        """In-phase stiffness ``K'(T)`` at loading period ``T`` [s] (Eq 12, theory §2.4)."""
        x = _periods(period)[..., None] / self.tau_k       # T / tau_k
        return self.AE_inf + np.sum(self.EA * 4 * np.pi**2 / (4 * np.pi**2 + x**2), axis=-1)

    def loss_stiffness(self, period):
        """Quadrature (loss) stiffness ``K''(T)`` at period ``T`` [s] (Eq 13 with its 2 pi factor)."""
        x = _periods(period)[..., None] / self.tau_k
        return np.sum(self.EA * 2 * np.pi * x / (4 * np.pi**2 + x**2), axis=-1)

    def damping_ratio(self, period):
        """Equivalent viscous damping ratio ``K''/(2K')`` [-] at natural period ``T_N`` [s] (Eq 15)."""
        return self.loss_stiffness(period) / (2.0 * self.storage_stiffness(period))

    def natural_period(self, mass):
        """Natural period ``T_N`` [s] of a mass on the rope: ``K'(T_N) (T_N / 2 pi)^2 = m`` (Eq 14).

        ``mass`` in the unit that makes ``mass / stiffness`` a time squared (kg with N/m).
        ``K'(T) T^2`` increases strictly with ``T``, so the root is unique and bracketed by the
        storm-only and static-only periods.
        """
        m = np.asarray(mass, dtype=float)
        if np.any(~np.isfinite(m)) or np.any(m <= 0):
            raise ValueError(f"mass must be positive and finite, got {mass!r}")

        def one(mi):
            lo = 2 * np.pi * np.sqrt(mi / self.E0A)
            hi = 2 * np.pi * np.sqrt(mi / self.AE_inf)
            g = lambda T: float(self.storage_stiffness(T)) * (T / (2 * np.pi)) ** 2 - mi
            return brentq(g, lo * (1 - 1e-12), hi * (1 + 1e-12), xtol=1e-14 * hi, rtol=1e-15)

        out = np.vectorize(one, otypes=[float])(m)
        return out if out.ndim else float(out)

    def transient_time(self, fraction: float = 0.01) -> float:
        """Time [s] after which the creep deficit falls below ``fraction`` of its start.

        For the SLS this is ``tau_c ln(1/fraction)`` with ``tau_c = tau E0A/AE_inf``; with the
        paper's 1 % and 30/13 MBL it is about 10 tau (theory §2.2).
        """
        if not 0 < fraction < 1:
            raise ValueError(f"fraction must lie in (0, 1), got {fraction!r}")
        lam, c = self.retardation()
        d0 = float(np.sum(c))
        g = lambda t: float(np.sum(c * np.exp(-t / lam))) - fraction * d0
        hi = float(lam.max() * np.log(1 / fraction) * 2 + 1.0)
        return brentq(g, 0.0, hi, xtol=1e-12 * hi)

    # -- symbolic block -------------------------------------------------------------------------
    def block(self, name: str, drive: str = "strain", signal: ca.MX | None = None,
              strain0: float = 0.0, strain_nominal: float = 1e-2) -> Block:
        """Symbolic rope block with one Maxwell-arm state ``z_k`` [-] per arm.

        Parameters
        ----------
        name
            Block name, e.g. ``"line2.poly"``.
        drive
            ``"strain"``: strain ``eps`` [-] is given and tension is explicit;
            ``"tension"``: tension ``T`` is given and the strain is an algebraic variable
            ``eps`` solving ``T_given - T(eps, z) = 0`` (creep form).
        signal
            Expression of the driving strain or tension from another block; when ``None`` it
            is a model input ``u`` named ``"strain"`` or ``"tension"``.
        strain0
            Strain at which the arm states start relaxed (``z_k(0) = strain0``) [-].
        strain_nominal
            Typical strain, used to scale solver tolerances [-].

        Returns
        -------
        Block
            x: ``z1..zN`` arm (dashpot) strains [-]. z (tension drive): ``eps`` [-].
            p: ``AE_inf``, ``EA1..EAN`` [stiffness], ``tau1..tauN`` [s].
            out: ``tension`` [stiffness unit], ``strain`` [-].
        """
        if drive not in ("strain", "tension"):
            raise ValueError(f"drive must be 'strain' or 'tension', got {drive!r}")
        n = self.n_arms
        AE_inf = sym(name, "AE_inf")
        EA = [sym(name, f"EA{k}") for k in range(1, n + 1)]
        tau = [sym(name, f"tau{k}") for k in range(1, n + 1)]
        zs = [sym(name, f"z{k}") for k in range(1, n + 1)]
        u: dict[str, ca.MX] = {}
        z: dict[str, ca.MX] = {}
        alg: dict[str, ca.MX] = {}
        if signal is None:
            signal = sym(name, drive)
            u[drive] = signal
        eps = signal if drive == "strain" else sym(name, "eps")
        tension = AE_inf * eps + sum(e * (eps - zk) for e, zk in zip(EA, zs))
        if drive == "tension":
            z["eps"] = eps
            alg["balance"] = (signal - tension) / self.E0A
        p = {"AE_inf": AE_inf, **{f"EA{k + 1}": e for k, e in enumerate(EA)},
             **{f"tau{k + 1}": t for k, t in enumerate(tau)}}
        x = {f"z{k + 1}": zk for k, zk in enumerate(zs)}
        values = {"AE_inf": self.AE_inf, **{f"EA{k + 1}": e for k, e in enumerate(self.EA)},
                  **{f"tau{k + 1}": t for k, t in enumerate(self.tau_k)},
                  **{f"z{k + 1}": strain0 for k in range(n)}}
        if drive == "tension":
            values["eps"] = strain0
        if "strain" in u or "tension" in u:
            values[drive] = 0.0
        units = {"AE_inf": "N", "eps": "-", "strain": "-", "tension": "N",
                 **{f"EA{k + 1}": "N" for k in range(n)}, **{f"tau{k + 1}": "s" for k in range(n)},
                 **{f"z{k + 1}": "-" for k in range(n)}}
        return Block(name, x=x, z=z, p=p, u=u,
                     ode={f"z{k + 1}": (eps - zk) / tk for k, (zk, tk) in enumerate(zip(zs, tau))},
                     alg=alg, out={"tension": tension, "strain": eps},
                     nominal={**{f"z{k + 1}": strain_nominal for k in range(n)}, "eps": strain_nominal},
                     units={k: v for k, v in units.items() if k in {**x, **z, **p, **u, "tension": 0,
                                                                        "strain": 0}},
                     values=values)


    # -- IDAS runs of the block ----------------------------------------------------------------
    def strain_history(self, t, strain, *, rtol: float = 1e-8, atol: float = 1e-8):
        """Strain-driven run of :meth:`block` by IDAS from a relaxed start: ``(strain, tension)``
        at the times ``t`` [s] for the held ``strain`` (a number or one value per time)."""
        dae = assemble([self.block("rope", drive="strain")], name="strain_driven")
        r = simulate(dae, np.asarray(t, float), u={"rope.strain": strain}, rtol=rtol, atol=atol)
        return r["rope.strain"], r["rope.tension"]

    def tension_history(self, t, tension, *, rtol: float = 1e-8, atol: float = 1e-8):
        """Tension-driven run of :meth:`block` by IDAS from a relaxed start: ``(tension, strain)``
        at the times ``t`` [s] for the held ``tension`` (a number or one value per time)."""
        dae = assemble([self.block("rope", drive="tension")], name="tension_driven")
        r = simulate(dae, np.asarray(t, float), u={"rope.tension": tension}, rtol=rtol, atol=atol)
        return r["rope.tension"], r["rope.eps"]

class SLS(Wiechert):
    """Standard Linear Solid: storm stiffness ``E0A``, static ``AE_inf``, relaxation time ``tau``.

    A Wiechert model with one arm ``(E0A - AE_inf, tau)``; closed forms specialised.

    Parameters
    ----------
    E0A
        Storm (instantaneous) stiffness [N or N/m]; must exceed ``AE_inf``.
    AE_inf
        Static (long-term) stiffness [same unit].
    tau
        Relaxation time [s] (at constant strain; creep is slower, ``tau E0A / AE_inf``).
    """

    def __init__(self, E0A: float, AE_inf: float, tau: float):
        E0 = _positive("E0A", E0A)
        Ei = _positive("AE_inf", AE_inf)
        t = _positive("tau", tau)
        if not E0 > Ei:
            raise ValueError(f"E0A must exceed AE_inf, got E0A={E0A!r} <= AE_inf={AE_inf!r}")
        super().__init__(Ei, [(E0 - Ei, t)])
        self._E0A = E0

    @property
    def E0A(self) -> float:  # exact as given, not AE_inf + (E0A - AE_inf)
        """Storm stiffness as given."""
        return self._E0A

    @property
    def tau(self) -> float:
        """Relaxation time [s]."""
        return float(self.tau_k[0])

    @property
    def retardation_time(self) -> float:
        """Creep (retardation) time ``tau E0A / AE_inf`` [s]."""
        return self.tau * self.E0A / self.AE_inf

    def __repr__(self) -> str:
        return f"SLS(E0A={self.E0A!r}, AE_inf={self.AE_inf!r}, tau={self.tau!r})"

    def creep_compliance(self, t):
        """``J(t) = 1/AE_inf - (1/AE_inf - 1/E0A) exp(-t / tau_c)`` (Eq 5 / theory §1.5)."""
        t = np.asarray(t, dtype=float)
        return 1 / self.AE_inf - (1 / self.AE_inf - 1 / self.E0A) * np.exp(-t / self.retardation_time)

    def natural_period(self, mass):
        """Closed-form root of Eq 14 (theory §2.5) [s]."""
        m = np.asarray(mass, dtype=float)
        if np.any(~np.isfinite(m)) or np.any(m <= 0):
            raise ValueError(f"mass must be positive and finite, got {mass!r}")
        K0, Ki, tau = self.E0A, self.AE_inf, self.tau
        b = 4 * np.pi**2 * (K0 * tau**2 - m)
        disc = np.sqrt(b * b + 64 * np.pi**4 * m * Ki * tau**2)
        # the two forms of the positive root avoid cancellation for either sign of b
        u = np.where(b <= 0, (-b + disc) / (2 * Ki * tau**2), 32 * np.pi**4 * m / (b + disc))
        out = tau * np.sqrt(u)
        return out if out.ndim else float(out)
