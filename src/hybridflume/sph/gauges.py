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
- run-up: stations every dp/2 along the solid surface from x to x_end, each a short column of
  points along the surface's normal from dp/2 to 2h - dp/2 off it: the band in which fluid
  particles touch the boundary through their kernel. Water at rest stands dp/2 off a wall (the
  lattice), a flowing film 1.5-3 dp (the boundary particles' repulsion, DBC; measured in the
  run-up tongue of validation/synolakis_breaking at coefh 1.2), so a line at one offset misses
  the film. A station is wet
  where the fluid fraction (the velocity gauge's 0.1) is reached anywhere in its column; the
  waterline is the end of the wet stretch that starts at x, interpolated to the crossing,
  so a drop thrown further up does not count. A film one particle thick is wet (a lone
  particle's own fraction is 0.19 at coefh 1.2), as a lab's run-up wire sees the thinnest
  film. Reported as the height above still water of the stretch's highest point, on the
  points dp/2 off the surface (where still water's surface meets them at the still level):
  negative in run-down, the crest's height while water flows over it.
All kernel sums run in the core (`Engine.sample`); this module lays out points and reads sums.
"""

from __future__ import annotations

import numpy as np

from ..case.geometry import ParticleSet, solid_surface
from ..case.schema import Case
from ..case.setup import Setup
from ..io.gauges_nc import CF_STANDARD_NAMES, GaugeVariable, gauge_attrs

FRACTION_SURFACE = 0.5
FRACTION_WET = 0.1

QUANTITIES = {  # gauge kind -> (quantity names, units, long names)
    "elevation": (("eta",), ("m",), ("free-surface elevation above still water",)),
    "velocity": (("u", "w"), ("m s-1", "m s-1"), ("horizontal velocity", "vertical velocity")),
    "pressure": (("p",), ("Pa",), ("pressure",)),
    "force": (("fx", "fz"), ("N m-1", "N m-1"),
              ("horizontal force per metre", "vertical force per metre")),
    "overtopping": (("volume",), ("m3 m-1",), ("water volume per metre beyond the section",)),
    "runup": (("level",), ("m",), ("height of the waterline on the slope above still water",)),
}


class GaugeSet:
    """All gauges of a case, sampled together with one kernel-sum call."""

    def __init__(self, case: Case, setup: Setup, particles: ParticleSet):
        self.case = case
        self.gauges = case.gauges
        self.still_level = setup.still_water_level
        dp = setup.dp
        self._cell_area = setup.particle_volume
        z_top = particles.box[3]
        xs, zs, self._slices = [], [], []
        self._runup_shape: dict[str, tuple[int, int]] = {}
        for g in self.gauges:
            start = sum(len(x) for x in xs)
            if g.kind == "elevation":
                z = np.arange(setup.bed(g.x), z_top + dp, 0.5 * dp)
                xs.append(np.full(z.shape, g.x))
                zs.append(z)
            elif g.kind in ("velocity", "pressure"):
                xs.append(np.array([g.x]))
                zs.append(np.array([g.z]))
            elif g.kind == "runup":
                x, z = runup_stations(case, setup, g.x, setup.x_max if g.x_end is None
                                      else g.x_end)
                self._runup_shape[g.name] = x.shape
                xs.append(x.ravel())
                zs.append(z.ravel())
            self._slices.append(slice(start, sum(len(x) for x in xs)))
        self.px = np.concatenate(xs) if xs else np.zeros(0)
        self.pz = np.concatenate(zs) if zs else np.zeros(0)
        self._tag = {g.name: particles.tag_names.index(g.structure) for g in self.gauges
                     if g.kind == "force"}
        self.variables = [
            GaugeVariable(f"{g.name}_{q}", u, ln, gauge_attrs(g), CF_STANDARD_NAMES.get(q))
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
            elif g.kind == "runup":
                shape = self._runup_shape[g.name]
                column_wet = sums[sl, 0].reshape(shape).max(axis=1)
                values.append(waterline(self.pz[sl].reshape(shape)[:, 0], column_wet)
                              - self.still_level)
            else:
                w, su, sv, sp = sums[sl][0]
                wet = w >= FRACTION_WET
                if g.kind == "velocity":
                    values.extend([su / w if wet else np.nan, sv / w if wet else np.nan])
                else:
                    values.append(sp / w if wet else np.nan)
        return np.asarray(values, dtype=np.float64)


class ElevationProbe:
    """A closed-loop paddle's eyes at any x, on demand, from one kernel-sum call on a column of
    points every dp/2 from 2h below the bed to 2h above the top: the elevation gauge's surface,
    and the volume flux through the whole depth, the column integral of sum_b V_b u_b W, which
    is sum_b V_b u_b W1(x - x_b) with W1 the kernel's marginal: the flux smoothed in x alone
    (the points inside the bed catch the kernels of the particles next to it)."""

    def __init__(self, setup: Setup, z_top: float):
        self.setup, self.z_top = setup, z_top

    def __call__(self, engine, x: float) -> tuple[float, float]:
        """(eta [m], flux [m^2/s])."""
        s = self.setup
        z = np.arange(float(s.bed(x)) - 2.0 * s.h, self.z_top + 2.0 * s.h, 0.5 * s.dp)
        sums = engine.sample(np.full(z.shape, float(x)), z).reshape(-1, 4)
        return (surface_elevation(z, sums[:, 0]) - s.still_water_level,
                float(np.trapezoid(sums[:, 1], z)))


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


def runup_stations(case: Case, setup: Setup, x_start: float, x_end: float
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Points (x, z) of shape (stations, offsets): stations every dp/2 along the solid surface
    from x_start to x_end, each with points along the surface's normal from dp/2 to 2h - dp/2
    off it, on the water's side. The surface is traced every dp/8 in x, so a vertical step (a
    parapet) is one near-vertical segment up which the stations climb, in front of its face."""
    dp, h = setup.dp, setup.h
    x = np.arange(x_start, x_end, dp / 8)
    z = solid_surface(case, setup, x)
    seg_x, seg_z = np.diff(x), np.diff(z)
    seg_len = np.hypot(seg_x, seg_z)
    along = np.concatenate([[0.0], np.cumsum(seg_len)])
    stations = np.arange(0.0, along[-1], dp / 2)
    seg = np.minimum(np.searchsorted(along, stations, side="right") - 1, len(seg_len) - 1)
    normal_x, normal_z = -seg_z[seg] / seg_len[seg], seg_x[seg] / seg_len[seg]
    offsets = np.arange(0.5 * dp, 2 * h - 0.5 * dp + 1e-9 * dp, 0.5 * dp)
    return (np.interp(stations, along, x)[:, None] + offsets * normal_x[:, None],
            np.interp(stations, along, z)[:, None] + offsets * normal_z[:, None])


def waterline(z: np.ndarray, fraction: np.ndarray) -> float:
    """Highest z of the wet stretch from the first point, its end interpolated to the crossing
    of the wet fraction (water over a crest and down its back reads the crest); NaN if the
    first point is dry."""
    dry = np.nonzero(fraction < FRACTION_WET)[0]
    if len(dry) == 0:
        return float(z.max())
    i = dry[0]
    if i == 0:
        return float("nan")
    f0, f1 = fraction[i - 1], fraction[i]
    end = z[i - 1] + (z[i] - z[i - 1]) * (f0 - FRACTION_WET) / (f0 - f1)
    return float(max(z[:i].max(), end))
