"""Depth-limited random waves and their set-up over a beach profile: Battjes & Janssen (1978).

The energy balance d(E c_g)/dx = -D of the root-mean-square wave, E = rho g Hrms^2 / 8, with the
dissipation of a bore in the broken fraction Q_b of the waves, D = alpha/4 rho g fp Q_b Hm^2
(eq. 10), the breaker height Hm = 0.88/k tanh(gamma k h / 0.88) (eq. 19, Miche's criterion) and
Q_b from (1 - Q_b) / ln Q_b = -(Hrms / Hm)^2 (eq. 12); the peak frequency's k and c_g. The
mean level from the radiation stress, d eta/dx = -dS_xx/dx / (rho g (h + eta)),
S_xx = E (2 n - 1/2) (Longuet-Higgins & Stewart 1964). gamma from the deep-water steepness,
gamma = 0.5 + 0.4 tanh(33 s0) (Battjes & Stive 1985, eq. 12).

The reference a coastal engineer checks a surf zone against (and the one the wave model's
foreshore validation and surf-zone test compare with).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .dispersion import G, group_velocity_ratio, wavenumber


def battjes_stive_gamma(hrms0: float, peak_period: float, g: float = G) -> float:
    """Breaker parameter gamma from the deep-water steepness s0 = Hrms,0 / L0 (Battjes & Stive
    1985, eq. 12)."""
    s0 = hrms0 / (g * peak_period**2 / (2 * np.pi))
    return 0.5 + 0.4 * np.tanh(33.0 * s0)


def breaking_fraction(b2: float) -> float:
    """Q_b of (1 - Q_b) / ln Q_b = -b2 for b2 = (Hrms / Hm)^2 < 1 (Battjes & Janssen 1978,
    eq. 12): the root below b2 (1 - q + b2 ln q rises to q = b2, then falls to q = 1); zero
    where that root is below the smallest double (b2 < 1/690)."""
    def residual(q):
        return (1 - q) + b2 * np.log(q)

    return 0.0 if residual(1e-300) > 0 else brentq(residual, 1e-300, b2)


@dataclass(frozen=True)
class SurfZone:
    x: np.ndarray        # [m]
    hrms: np.ndarray     # root-mean-square height [m] (Hm0 ~ sqrt(2) Hrms)
    setup: np.ndarray    # mean level [m]


def battjes_janssen(x0: float, hrms0: float, peak_frequency: float, still_depth, gamma: float,
                    alpha: float = 1.0, dx: float = 0.05, min_depth: float = 0.05,
                    g: float = G) -> SurfZone:
    """Hrms and set-up from x0 (where the sea has Hrms0 and no set-up) shorewards in steps of
    dx, over still_depth(x) [m], until the water (set-up included) is shallower than
    min_depth or the wave's energy is spent."""
    omega = 2 * np.pi * peak_frequency
    rows, x, eta, flux, s_prev = [], x0, 0.0, None, None
    while True:
        h = float(still_depth(x)) + eta
        if h < min_depth:
            break
        k = wavenumber(omega, h, g)
        n = group_velocity_ratio(k * h)
        cg = n * omega / k
        flux = g * hrms0**2 / 8 * cg if flux is None else flux
        if flux <= 0:
            break
        hrms = np.sqrt(8 * flux / (g * cg))
        s_xx = g * hrms**2 / 8 * (2 * n - 0.5)
        eta -= 0.0 if s_prev is None else (s_xx - s_prev) / (g * h)
        s_prev = s_xx
        rows.append((x, hrms, eta))
        hm = 0.88 / k * np.tanh(gamma * k * h / 0.88)
        b2 = (hrms / hm) ** 2
        qb = 1.0 if b2 >= 1.0 else breaking_fraction(b2)
        flux -= dx * alpha / 4 * g * peak_frequency * qb * hm**2
        x += dx
    return SurfZone(*(np.array(c) for c in zip(*rows, strict=True)))
