"""Stokes second-order regular waves on depth d (Dean & Dalrymple 1991, section 11.3).

With theta = k x - omega t + phase and linear dispersion for omega:
  eta = H/2 cos(theta) + (H^2 k / 16) cosh(kd) (2 + cosh(2kd)) / sinh^3(kd) cos(2 theta)
  u   = (H/2) omega cosh(k(z+d))/sinh(kd) cos(theta)
        + (3/16) H^2 omega k cosh(2k(z+d))/sinh^4(kd) cos(2 theta)
  w   = (H/2) omega sinh(k(z+d))/sinh(kd) sin(theta)
        + (3/16) H^2 omega k sinh(2k(z+d))/sinh^4(kd) sin(2 theta)
z is up from the still water level (bed at z = -d).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .dispersion import G, wavenumber


@dataclass(frozen=True)
class StokesWave:
    """A second-order Stokes wave of height H [m], period T [s] on depth d [m]."""

    height: float
    period: float
    depth: float
    phase: float = 0.0
    g: float = G

    @property
    def omega(self) -> float:
        return 2 * np.pi / self.period

    @property
    def k(self) -> float:
        return wavenumber(self.omega, self.depth, self.g)

    @property
    def length(self) -> float:
        return 2 * np.pi / self.k

    def _theta(self, x, t):
        return self.k * np.asarray(x) - self.omega * np.asarray(t) + self.phase

    def eta(self, x, t, order: int = 2):
        """Free-surface elevation above the still water level [m]."""
        H, k, kd = self.height, self.k, self.k * self.depth
        th = self._theta(x, t)
        eta = 0.5 * H * np.cos(th)
        if order >= 2:
            eta = eta + H**2 * k / 16 * np.cosh(kd) * (2 + np.cosh(2 * kd)) / np.sinh(kd) ** 3 \
                * np.cos(2 * th)
        return eta

    def velocity(self, x, z, t, order: int = 2):
        """Horizontal and vertical velocity (u, w) [m/s] at (x, z)."""
        H, k, om, d = self.height, self.k, self.omega, self.depth
        th = self._theta(x, t)
        s = k * (np.asarray(z) + d)
        kd = k * d
        u = 0.5 * H * om * np.cosh(s) / np.sinh(kd) * np.cos(th)
        w = 0.5 * H * om * np.sinh(s) / np.sinh(kd) * np.sin(th)
        if order >= 2:
            c2 = 3.0 / 16.0 * H**2 * om * k / np.sinh(kd) ** 4
            u = u + c2 * np.cosh(2 * s) * np.cos(2 * th)
            w = w + c2 * np.sinh(2 * s) * np.sin(2 * th)
        return u, w
