"""Linear dispersion relation omega^2 = g k tanh(k d) (e.g. Dean & Dalrymple 1991, eq. 4.19).

Solved for k d with Newton's method on f(x) = x tanh(x) - y, y = omega^2 d / g, from the explicit
approximation of Fenton & McKee (1990), x0 = y (tanh(y^(3/4)))^(-2/3), which is within 1.5 % for
every depth, so a few iterations reach machine precision for any kd (shallow to deep).
"""

from __future__ import annotations

import numpy as np

G = 9.81


def wavenumber(omega, depth, g: float = G):
    """Wavenumber k [rad/m] of angular frequency omega [rad/s] in water of depth d [m]."""
    omega = np.asarray(omega, dtype=float)
    y = omega**2 * depth / g
    with np.errstate(divide="ignore", invalid="ignore"):
        x = y / np.tanh(y**0.75) ** (2.0 / 3.0)
        for _ in range(50):
            t = np.tanh(x)
            step = (x * t - y) / (t + x * (1.0 - t * t))
            x = x - step
            if np.all(np.abs(step) <= 1e-15 * np.maximum(x, 1e-300)):
                break
    k = np.where(y > 0, x / depth, 0.0)
    return k if k.ndim else float(k)


def wavelength(period, depth, g: float = G):
    """Wavelength L [m] of a wave of period T [s] in depth d [m]."""
    return 2 * np.pi / wavenumber(2 * np.pi / np.asarray(period, dtype=float), depth, g)


def group_velocity_ratio(kd):
    """n = c_g / c = 1/2 (1 + 2 kd / sinh(2 kd))."""
    kd = np.asarray(kd, dtype=float)
    return 0.5 * (1.0 + 2.0 * kd / np.sinh(2.0 * kd))


def free_wave_flux(frequency, amplitude, depth: float, g: float = G) -> float:
    """The mean volume flux per unit width of linear waves, M/rho = sum g a^2 / (2 c)
    (Dean & Dalrymple 1991 eq. 7.88 with E = rho g a^2 / 2): what a return current carries
    back in a closed flume."""
    frequency, amplitude = np.atleast_1d(frequency), np.atleast_1d(amplitude)
    celerity = wavelength(1.0 / frequency, depth, g) * frequency
    return float(np.sum(g * amplitude**2 / (2.0 * celerity)))
