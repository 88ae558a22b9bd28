"""Gauges: what a flume's instruments measure, from kernel sums over the fluid particles.

- elevation at x (DualSPHysics' GaugeSwl): points every dp/2 up the vertical from the bed; at each
  the fluid fraction sum_b (m_b/rho_b) W_ab; the surface is the highest point where the fraction
  reaches 0.5, interpolated linearly to the crossing. Reported as eta = z_surface - still level.
- velocity and pressure at a point: Shepard-normalised kernel interpolation,
  f(x) = sum_b f_b V_b W / sum_b V_b W (NaN where the point is dry, fraction below 0.1); for
  pressure f_b = p_b + rho_b g.(x - x_b), each neighbour's pressure carried to the point along
  the hydrostatic gradient (Adami, Hu & Adams 2012, eq. 27), so a sensor on a wall or bed,
  whose neighbours all lie on one side, reads the pressure there and not at their centroid.
- force per metre on a structure: the sum over its boundary particles of the force the fluid
  exerts on them, m_a * (pressure and viscous acceleration from fluid neighbours).
- overtopping: the volume per metre of fluid beyond the section x (above z when given), each
  particle carrying its lattice cell dp^2; the discharge is its time derivative
  (`analysis.overtopping`).
All kernel sums run in the core (`Engine.sample`); this module lays out points and reads sums.
"""

from __future__ import annotations

import numpy as np

from ..case.geometry import ParticleSet
from ..case.schema import Case
from ..io.gauges_nc import GaugeVariable

FRACTION_SURFACE = 0.5
FRACTION_WET = 0.1

QUANTITIES = {  # gauge kind -> (quantity names, units, long names)
    "elevation": (("eta",), ("m",), ("free-surface elevation above still water",)),
    "velocity": (("u", "w"), ("m s-1", "m s-1"), ("horizontal velocity", "vertical velocity")),
    "pressure": (("p",), ("Pa",), ("pressure",)),
    "force": (("fx", "fz"), ("N m-1", "N m-1"),
              ("horizontal force per metre", "vertical force per metre")),
    "overtopping": (("volume",), ("m3 m-1",), ("water volume per metre beyond the section",)),
}


class GaugeSet:
    """All gauges of a case, sampled together with one kernel-sum call."""

    def __init__(self, case: Case, particles: ParticleSet):
        self.case = case
        self.gauges = case.gauges
        self.still_level = case.domain.still_water_level
        dp = case.numerics.dp
        self._cell_area = dp * dp
        bx = [p[0] for p in case.domain.bathymetry]
        bz = [p[1] for p in case.domain.bathymetry]
        z_top = particles.box[3]
        xs, zs, self._slices = [], [], []
        for g in self.gauges:
            start = sum(len(x) for x in xs)
            if g.kind == "elevation":
                z = np.arange(np.interp(g.x, bx, bz), z_top + dp, 0.5 * dp)
                xs.append(np.full(z.shape, g.x))
                zs.append(z)
            elif g.kind in ("velocity", "pressure"):
                xs.append(np.array([g.x]))
                zs.append(np.array([g.z]))
            self._slices.append(slice(start, sum(len(x) for x in xs)))
        self.px = np.concatenate(xs) if xs else np.zeros(0)
        self.pz = np.concatenate(zs) if zs else np.zeros(0)
        self._tag = {g.name: particles.tag_names.index(g.structure) for g in self.gauges
                     if g.kind == "force"}
        self.variables = [
            GaugeVariable(f"{g.name}_{q}", u, ln, g)
            for g in self.gauges for q, u, ln in zip(*QUANTITIES[g.kind], strict=True)]

    def sample(self, engine) -> np.ndarray:
        """Current value of every variable, in the order of `self.variables`."""
        sums = engine.sample(self.px, self.pz).reshape(-1, 4) if len(self.px) else None
        forces = engine.tag_forces().reshape(-1, 2)
        values = []
        for g, sl in zip(self.gauges, self._slices, strict=True):
            if g.kind == "elevation":
                values.append(surface_elevation(self.pz[sl], sums[sl, 0]) - self.still_level)
            elif g.kind == "force":
                values.extend(forces[self._tag[g.name]])
            elif g.kind == "overtopping":
                z_min = -np.inf if g.z is None else g.z
                values.append(engine.count_fluid_beyond(g.x, z_min) * self._cell_area)
            else:
                w, su, sv, sp = sums[sl][0]
                wet = w >= FRACTION_WET
                if g.kind == "velocity":
                    values.extend([su / w if wet else np.nan, sv / w if wet else np.nan])
                else:
                    values.append(sp / w if wet else np.nan)
        return np.asarray(values, dtype=np.float64)


def surface_elevation(z: np.ndarray, fraction: np.ndarray) -> float:
    """Highest z where the fluid fraction reaches 0.5, interpolated to the crossing; NaN if dry."""
    wet = np.nonzero(fraction >= FRACTION_SURFACE)[0]
    if len(wet) == 0:
        return float("nan")
    i = wet[-1]
    if i + 1 >= len(z):
        return float(z[i])
    f0, f1 = fraction[i], fraction[i + 1]
    return float(z[i] + (z[i + 1] - z[i]) * (f0 - FRACTION_SURFACE) / (f0 - f1))
