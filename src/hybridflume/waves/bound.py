"""Second-order bound long waves (difference-frequency, sub-harmonic) of collinear components.

For first-order components eta1 = sum a_i cos(theta_i), theta_i = w_i t - k_i x + phi_i, the bound
sub-harmonic elevation is (Hasselmann 1962, eqs. 4.2-4.4, in the collinear form used by Herbers,
Elgar & Guza 1994, appendix A)
    eta2- = sum_{i<j} D(f_j, f_i) a_i a_j cos(theta_j - theta_i),
with, writing w1 = w_j, w2 = -w_i, k1 = k_j, k2 = k_i, dk = k1 - k2:
    D  = T1 + T2,
    T1 = Dp g (w1 + w2) / (w1 w2) / (g dk tanh(dk d) - (w1 + w2)^2),
    Dp = (w1 + w2) ((w1 w2)^2 / g^2 + k1 k2)
         - (w1 k2^2 / cosh^2(k2 d) + w2 k1^2 / cosh^2(k1 d)) / 2,
    T2 = g k1 k2 / (2 w1 w2) + (w1^2 + w1 w2 + w2^2) / (2 g).
For close frequencies D tends to the set-down of Longuet-Higgins & Stewart (1962),
-g (2 cg/c - 1/2) / (g d - cg^2): the long wave is lowest under the highest waves of a group.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .dispersion import G, group_velocity_ratio, wavenumber
from .spectra import Components, cosine_sum


def difference_coefficient(f1, f2, depth: float, g: float = G):
    """D(f1, f2) [1/m] of the bound wave at f1 - f2 (f1 > f2 > 0) on depth d."""
    w1, w2 = 2 * np.pi * np.asarray(f1, dtype=float), -2 * np.pi * np.asarray(f2, dtype=float)
    k1, k2 = wavenumber(w1, depth, g), wavenumber(-w2, depth, g)
    dk = k1 - k2
    dw = w1 + w2
    dp = dw * ((w1 * w2) ** 2 / g**2 + k1 * k2) \
        - 0.5 * (w1 * k2**2 / np.cosh(k2 * depth) ** 2 + w2 * k1**2 / np.cosh(k1 * depth) ** 2)
    t1 = dp * g * dw / (w1 * w2) / (g * dk * np.tanh(dk * depth) - dw**2)
    t2 = g * k1 * k2 / (2 * w1 * w2) + 0.5 * (w1**2 + w1 * w2 + w2**2) / g
    return t1 + t2


def longuet_higgins_stewart(f, depth: float, g: float = G):
    """Narrow-band limit of D: -g (2n - 1/2) / (g d - cg^2), n = cg / c (LH&S 1962)."""
    k = wavenumber(2 * np.pi * np.asarray(f, dtype=float), depth, g)
    n = group_velocity_ratio(k * depth)
    cg = n * 2 * np.pi * np.asarray(f) / k
    return -g * (2 * n - 0.5) / (g * depth - cg**2)


class BoundPairs(NamedTuple):
    """The bound long wave of a set of components, one entry per pair (f_j > f_i): elevation
    amplitude D_ji a_i a_j of cos(omega t - dk x + phase)."""

    i: np.ndarray
    j: np.ndarray
    omega: np.ndarray   # w_j - w_i [rad/s]
    dk: np.ndarray      # k_j - k_i [1/m]
    phase: np.ndarray   # phi_j - phi_i
    amplitude: np.ndarray


def bound_pairs(components: Components, depth: float, g: float = G,
                min_frequency: float = 0.0) -> BoundPairs:
    """All component pairs at least min_frequency [Hz] apart, with their bound long wave."""
    f, a, phi = components.frequency, components.amplitude, components.phase
    k = wavenumber(2 * np.pi * f, depth, g)
    j, i = np.nonzero(np.tril(np.ones((len(f), len(f)), dtype=bool), -1))
    j, i = np.where(f[j] > f[i], j, i), np.where(f[j] > f[i], i, j)
    keep = f[j] - f[i] > max(min_frequency, 0.0)
    j, i = j[keep], i[keep]
    return BoundPairs(i, j, 2 * np.pi * (f[j] - f[i]), k[j] - k[i], phi[j] - phi[i],
                      difference_coefficient(f[j], f[i], depth, g) * a[i] * a[j])


def bound_long_wave(components: Components, depth: float, t, x: float = 0.0, g: float = G,
                    min_frequency: float = 0.0):
    """eta2-(x, t) [m] of all component pairs (those at least min_frequency [Hz] apart);
    components are referred to x = 0."""
    b = bound_pairs(components, depth, g, min_frequency)
    return cosine_sum(t, b.omega, b.phase - b.dk * x, b.amplitude)
