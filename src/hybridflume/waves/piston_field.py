"""The linear surface a piston makes in front of it, per unit paddle velocity, in the frequency
domain: the progressive wave and the evanescent (standing, exponentially decaying) modes of the
complete wavemaker solution (Havelock 1929; Dean & Dalrymple 1991 section 6.2). An absorbing
paddle needs both: the progressive part is what it must cancel, the evanescent part is what its
gauge sees of its own motion and must not take for a reflected wave.

With U(t) = Re(U e^(i w t)) uniform over the depth at the face (x = 0), the potential is
  phi = Re{ [A_0 cosh(k (z + d)) e^(-i k x) + sum_n A_n cos(kappa_n (z + d)) e^(-kappa_n x)]
            e^(i w t) },
  w^2 = g k tanh(k d),  w^2 = -g kappa_n tan(kappa_n d)  (kappa_n d in ((n - 1/2) pi, n pi)).
The depth functions are orthogonal on [-d, 0], so projecting u(0, z) = U on each gives A_0 and
A_n, and eta = -(1/g) d(phi)/dt at z = 0:
  progressive  eta_0 / U = 2 w sinh(2kd) / (g k (sinh(2kd) + 2kd)) e^(-i k x)
                         = (H/S0)(kd) / w e^(-i k x)      (Biesel's transfer, seed app. D eq. 6)
  evanescent   eta_n / U = i w 2 sin(2 kappa_n d) / (g kappa_n (sin(2 kappa_n d)
                           + 2 kappa_n d)) e^(-kappa_n x)
The evanescent surface is in phase with the paddle's displacement, a quarter period from its
velocity. The volume flux below the still water level, q = integral of u over the depth:
  progressive  q_0 / U = (w / k) eta_0 / U                (the wave's celerity times eta)
  evanescent   q_n / U = 4 sin^2(kappa_n d) / (kappa_n (sin(2 kappa_n d) + 2 kappa_n d))
                         e^(-kappa_n x)
and at the face the two add up to d, the flux of the uniform U.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .dispersion import G, wavenumber
from .paddle import biesel_height_to_stroke


def evanescent_wavenumbers(omega, depth: float, modes: int, g: float = G) -> np.ndarray:
    """kappa_n, n = 1..modes, of w^2 = -g kappa tan(kappa d), shape omega.shape + (modes,).
    With kappa d = n pi - delta, tan(delta) = y / (n pi - delta), y = w^2 d / g: a fixed-point
    iteration whose slope y / ((n pi - delta)^2 + y^2) is below 1 for every y and n >= 1."""
    y = (np.asarray(omega, dtype=float) ** 2 * depth / g)[..., None]
    n_pi = np.pi * np.arange(1, modes + 1)
    delta = np.arctan(y / n_pi)
    for _ in range(200):
        new = np.arctan(y / (n_pi - delta))
        if np.max(np.abs(new - delta)) < 1e-14:
            break
        delta = new
    return (n_pi - new) / depth


@dataclass(frozen=True)
class PistonField:
    """The piston's linear field `distance` in front of it per unit paddle velocity, e^(i w t)
    convention: surface elevation [s] and flux below the still water level [m], each split into
    its progressive and evanescent parts."""

    eta_progressive: np.ndarray
    eta_evanescent: np.ndarray
    flux_progressive: np.ndarray
    flux_evanescent: np.ndarray


def piston_field(omega, depth: float, distance: float, modes: int = 200,
                 g: float = G) -> PistonField:
    """The field of the module's formulas at angular frequencies omega > 0."""
    omega = np.asarray(omega, dtype=float)
    k = wavenumber(omega, depth, g)
    eta = biesel_height_to_stroke(k * depth) / omega * np.exp(-1j * k * distance)
    kappa = evanescent_wavenumbers(omega, depth, modes, g)
    s = 2.0 * kappa * depth
    decay = np.exp(-kappa * distance) / (kappa * (np.sin(s) + s))
    return PistonField(
        eta, 1j * omega / g * np.sum(2.0 * np.sin(s) * decay, axis=-1),
        omega / k * eta, np.sum(4.0 * np.sin(0.5 * s) ** 2 * decay, axis=-1).astype(complex))

