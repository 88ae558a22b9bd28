"""A wave flume run of the non-hydrostatic wave model: generating west boundary, absorbing east.

- West: weakly reflective generation (SWASH's BTYPE WEAK): the boundary velocity of each layer is
  u_k = u_I,k + sqrt(g / d) (eta_I - eta_0), so waves leaving the domain pass out while the
  incident wave enters (the linear Riemann invariant of the outgoing wave); u_I,k is the
  incident velocity over the moving sigma layer (the core takes it there from the still-water
  layer means and the interface velocities, model.hpp).
- East: a closed wall behind a sponge of width W, relaxation towards still water each step
  (Mayer et al. 1998), phi <- (1 - s) phi with s = 0.5 xi^3 + 0.5 xi^6, xi the fraction of the
  sponge crossed (as the wave-model issue specifies); or a bare closed wall without a sponge.
- Variable time step from the CFL limit dt = cfl dx / max(sqrt(g h) + |u|), chosen in the core
  every step; output times are hit exactly.
- Dry land (negative still depth) wets and dries in the core (min_depth, default 0.1 mm).
- Gauges: eta, depth-averaged u, layer velocities u_k and interface w at given x (linear
  interpolation between cells), in the Dataset structure of `hybridflume.io.swash`.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .. import _core
from ..case.schema import Numerics, WaveModelSettings
from ..waves.solitary import solitary_profile


def _default(name: str, model=WaveModelSettings):
    """The schema's default of a setting: the one place each default lives."""
    return model.model_fields[name].default


class NonHydrostaticFlume:
    """Example
    -------
    >>> flume = NonHydrostaticFlume(np.full(1400, 0.66), dx=0.025, layers=2,
    ...                             incident=stokes_kinematics(0.15, 2.0, 0.66, ramp_time=4),
    ...                             sponge_width=13.6)                       # doctest: +SKIP
    >>> ds = flume.run(40.0, gauges=[6.0, 6.5, 7.1], interval=0.05)          # doctest: +SKIP
    """

    def __init__(self, depth, dx: float, layers: int = _default("layers"), incident=None,
                 sponge_width: float = _default("sponge_width"),
                 manning: float = _default("manning"), cfl: float = _default("cflnumber"),
                 nonhydrostatic: bool = _default("nonhydrostatic"),
                 g: float = _default("gravity", Numerics), min_depth: float = 1e-4,
                 breaking: bool = _default("breaking"),
                 alpha: float = _default("breaking_alpha"),
                 beta: float = _default("breaking_beta"),
                 vertical_mixing: bool = _default("vertical_mixing")):
        depth = np.asarray(depth, dtype=float)
        if depth[0] <= 0:
            raise ValueError("depth: the generating boundary (first cell) must be under water")
        p = _core.WaveModelParams()
        p.nx, p.layers, p.dx, p.g = len(depth), layers, dx, g
        p.manning, p.nonhydrostatic, p.min_depth = manning, nonhydrostatic, min_depth
        p.breaking, p.alpha, p.beta = breaking, alpha, beta
        p.vertical_mixing = vertical_mixing
        self.model = _core.WaveModel(p, depth)
        self.depth, self.dx, self.layers, self.g = depth, dx, layers, g
        self.incident = incident
        self.x = (np.arange(len(depth)) + 0.5) * dx
        self.cfl = cfl
        self.steps = 0
        # Upper bound of dt (still water); the core takes the CFL limit of the flow each step.
        self.dt_max = cfl * dx / np.sqrt(g * np.maximum(depth, 0).max())
        if incident is not None:
            omega, phase, eta_amp, u_layer, u_interface = incident.harmonics(layers)
            self.model.set_incident(omega, phase, eta_amp, np.ascontiguousarray(u_layer).ravel(),
                                    np.ascontiguousarray(u_interface).ravel(),
                                    incident.ramp_time, float(np.sqrt(g / depth[0])))
        if sponge_width > 0:
            self.model.set_sponge(*self._sponge_weights(sponge_width))

    def _sponge_weights(self, width: float):
        length = len(self.depth) * self.dx
        faces = np.arange(len(self.depth) + 1) * self.dx

        def s(x):
            xi = np.clip((x - (length - width)) / width, 0.0, 1.0)
            return 0.5 * xi**3 + 0.5 * xi**6

        return s(self.x), s(faces)

    def advance_to(self, t_end: float) -> int:
        """Step (in the core) until the time is t_end; returns the number of steps."""
        taken = self.model.advance_to(t_end, self.cfl, self.dt_max)
        self.steps += taken
        return taken

    def set_solitary(self, height: float, x_crest: float, depth: float | None = None) -> None:
        """Start from a Boussinesq solitary wave (waves.solitary) with its crest at x_crest,
        moving towards +x: u = c eta / (h) in every layer, w = -(z + d) du/dx; depth d of the
        wave (default the depth under the crest). Dry cells stay dry."""
        d = float(np.interp(x_crest, self.x, self.depth)) if depth is None else depth
        K, m = self.layers, self.model
        faces = np.arange(len(self.depth) + 1) * self.dx
        wet = self.depth > 0
        eta, c = solitary_profile(height, d, self.x - x_crest, self.g)
        m.zeta = np.where(wet, eta, m.zeta)
        h = np.maximum(self.depth + m.zeta, 0.0)
        depth_f = np.interp(faces, self.x, self.depth)
        eta_f = solitary_profile(height, d, faces - x_crest, self.g)[0]
        u_f = np.where(depth_f > 0, c * eta_f / np.maximum(depth_f + eta_f, 1e-12), 0.0)
        m.u = np.repeat(u_f, K)
        dudx = np.diff(u_f) / self.dx
        m.w = (-(np.arange(K + 1)[None, :] / K) * h[:, None] * dudx[:, None]).ravel()

    def sample(self, gauges) -> dict[str, np.ndarray]:
        """eta, depth-averaged u, layer velocities u_k and interface w at gauge positions
        (interpolated linearly), in SWASH's order: layer k = 1 and interface 0 at the surface."""
        K = self.layers
        u = self.model.u.reshape(-1, K)                 # faces x layers, bottom to top
        w = self.model.w.reshape(-1, K + 1)             # cells x interfaces, bed to surface
        faces = np.arange(u.shape[0]) * self.dx
        u_k = np.stack([np.interp(gauges, faces, u[:, k]) for k in range(K)], axis=-1)
        w_m = np.stack([np.interp(gauges, self.x, w[:, m]) for m in range(K + 1)], axis=-1)
        return {"eta": np.interp(gauges, self.x, self.model.zeta), "u": u_k.mean(axis=-1),
                "u_k": u_k[:, ::-1], "w": w_m[:, ::-1]}

    def run(self, tmax: float, gauges, interval: float) -> xr.Dataset:
        """Step to tmax, sampling the gauges every `interval` seconds."""
        gauges = np.atleast_1d(np.asarray(gauges, dtype=float))
        times, rows = [self.model.time], [self.sample(gauges)]
        while self.model.time < tmax - 1e-9:
            self.advance_to(min(self.model.time + interval, tmax))
            times.append(self.model.time)
            rows.append(self.sample(gauges))
        ds = xr.Dataset(
            {"eta": (("time", "point"), np.array([r["eta"] for r in rows]), {"units": "m"}),
             "u": (("time", "point"), np.array([r["u"] for r in rows]), {"units": "m s-1"}),
             "u_k": (("time", "point", "layer"), np.array([r["u_k"] for r in rows]),
                     {"units": "m s-1"}),
             "w": (("time", "point", "interface"), np.array([r["w"] for r in rows]),
                   {"units": "m s-1"})},
            coords={"time": ("time", np.array(times), {"units": "s"}),
                    "x": ("point", gauges, {"units": "m"}),
                    "layer": np.arange(1, self.layers + 1),
                    "interface": np.arange(self.layers + 1)})
        ds.attrs["source"] = "hybridflume non-hydrostatic wave model"
        return ds
