"""A wave-model run from a case file into a run directory.

The same run directory as an SPH run (resolved case, log, gauges.nc written sample by sample,
run_summary.json): elevation gauges record eta, velocity gauges the depth-averaged u, the
layer velocities u_k (k = 1 at the surface, as SWASH numbers them) and the vertical velocity
w at the layer interfaces (0 = surface); with profile_interval set,
profiles.nc holds eta(x) and the depth-averaged u(x) along the whole flume. A checkpoint after
every output lets `hybridflume run --resume` continue a killed run to the same result.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from ..case.geometry import wave_model_grid
from ..case.schema import Case
from ..io.checkpoint import load_checkpoint, save_checkpoint
from ..io.gauges_nc import GaugeVariable, GaugeWriter, ProfileWriter
from ..io.rundir import RESOLVED_CASE, SUMMARY, open_log, prepare_run_dir
from .incident import incident_from_case
from .model import NonHydrostaticFlume


class WaveModelRun:
    """One wave-model run of a case with solver = 'wave_model'."""

    def __init__(self, case: Case, run_dir: str | Path, overwrite: bool = False,
                 resume: bool = False):
        self.case, self.run_dir = case, Path(run_dir)
        if not resume:
            prepare_run_dir(case, self.run_dir, overwrite)
        self.log = open_log(self.run_dir)
        s = case.wave_model
        x, depth = wave_model_grid(case)
        incident = incident_from_case(s.incident, float(depth[0]), s.layers,
                                      case.numerics.tmax) \
            if s.incident is not None else None
        self.flume = NonHydrostaticFlume(depth, s.dx, s.layers, incident, s.sponge_width,
                                         s.manning, s.cflnumber, s.nonhydrostatic,
                                         case.numerics.gravity, breaking=s.breaking,
                                         alpha=s.breaking_alpha, beta=s.breaking_beta)
        self.x0 = case.domain.x_min
        self.gauges = [g for g in case.gauges if g.kind in ("elevation", "velocity")]
        self.variables = []
        for g in self.gauges:
            if g.kind == "elevation":
                self.variables.append(GaugeVariable(f"{g.name}_eta", "m",
                                                    "free-surface elevation", g))
            else:
                self.variables.append(GaugeVariable(f"{g.name}_u", "m s-1",
                                                    "depth-averaged velocity", g))
                self.variables += [GaugeVariable(f"{g.name}_u_k{k}", "m s-1",
                                                 f"velocity of layer {k} (1 = surface)", g)
                                   for k in range(1, s.layers + 1)]
                self.variables += [GaugeVariable(f"{g.name}_w_{m}", "m s-1",
                                                 f"vertical velocity at interface {m} "
                                                 "(0 = surface)", g)
                                   for m in range(s.layers + 1)]
        attrs = {"title": case.title, "source": "hybridflume non-hydrostatic wave model",
                 "case": str(self.run_dir / RESOLVED_CASE)}
        self.counts, self.steps, self.wall_before = [0, 0], 0, 0.0
        if resume:
            state = load_checkpoint(self.run_dir)
            m = self.flume.model
            m.zeta, m.u, m.w = state["zeta"], state["u"], state["w"]
            m.breaking = state["breaking"]
            m.time = float(state["time"])
            self.flume.steps = self.steps = int(state["steps"])
            self.counts = [int(c) for c in state["counts"]]
            self.wall_before = float(state["wall_seconds"])
            self.log.info("resumed at t = %.4f s", m.time)
        self.writer = GaugeWriter(self.run_dir / "gauges.nc", self.variables, attrs,
                                  self.counts[0])
        self.profiles = None
        if s.profile_interval is not None:
            self.profiles = ProfileWriter(
                self.run_dir / "profiles.nc", x,
                {"eta": ("m", "free-surface elevation"), "u": ("m s-1", "depth-averaged "
                                                                 "velocity at cell centres")},
                attrs, self.counts[1])
        self.log.info("wave model: %d cells of %g m, %d layers, dt <= %.4g s, depth %.3g..%.3g m",
                      len(x), s.dx, s.layers, self.flume.dt_max, depth.min(), depth.max())

    def _sample(self) -> None:
        xs = np.array([g.x - self.x0 for g in self.gauges])
        values = self.flume.sample(xs) if len(xs) else {}
        row = []
        for i, g in enumerate(self.gauges):
            if g.kind == "elevation":
                row.append(values["eta"][i])
            else:
                row.append(values["u"][i])
                row.extend(values["u_k"][i])
                row.extend(values["w"][i])
        self.writer.append(self.flume.model.time, np.asarray(row, dtype=float))

    def _checkpoint(self, wall: float) -> None:
        m = self.flume.model
        save_checkpoint(self.run_dir, {"zeta": m.zeta, "u": m.u, "w": m.w,
                                       "breaking": m.breaking, "time": m.time,
                                       "steps": self.steps, "counts": np.array(self.counts),
                                       "wall_seconds": self.wall_before + wall})

    def _profile(self) -> None:
        K = self.flume.layers
        u = self.flume.model.u.reshape(-1, K).mean(axis=1)
        self.profiles.append(self.flume.model.time,
                             {"eta": self.flume.model.zeta, "u": 0.5 * (u[1:] + u[:-1])})

    def run(self, progress=None, t_stop: float | None = None) -> dict:
        """Step to tmax (or t_stop) writing gauges and profiles at their exact output times,
        with a checkpoint after each output so that `--resume` continues a killed run."""
        tmax = self.case.numerics.tmax if t_stop is None else t_stop
        s = self.case.wave_model
        intervals = [s.output_interval] + ([s.profile_interval] if self.profiles else [])
        t_wall = time.perf_counter()
        while True:
            t = self.flume.model.time
            due = [self.counts[i] * iv <= t + 1e-9 for i, iv in enumerate(intervals)]
            if due[0]:
                self._sample()
            if len(due) > 1 and due[1]:
                self._profile()
            for i, d in enumerate(due):
                self.counts[i] += int(d)
            if any(due):
                self._checkpoint(time.perf_counter() - t_wall)
            if t >= tmax - 1e-9:
                break
            t_next = min(min(self.counts[i] * iv for i, iv in enumerate(intervals)), tmax)
            self.steps += self.flume.advance_to(t_next)
            if progress is not None:
                elapsed = time.perf_counter() - t_wall
                progress(self.flume.model.time, tmax, self.steps,
                         self.steps / max(elapsed, 1e-9))
        self.writer.close()
        if self.profiles:
            self.profiles.close()
        wall = self.wall_before + time.perf_counter() - t_wall
        cells = len(self.flume.depth) * self.flume.layers
        summary = {"cells": len(self.flume.depth), "layers": self.flume.layers,
                   "steps": self.steps, "wall_seconds": wall,
                   "cell_layer_steps_per_second": cells * self.steps / max(wall, 1e-9)}
        (self.run_dir / SUMMARY).write_text(json.dumps(summary, indent=2) + "\n")
        self.log.info("finished at t = %.4f s after %d steps, %.1f s wall, %.3g "
                      "cell-layer-steps/s", self.flume.model.time, self.steps, wall,
                      summary["cell_layer_steps_per_second"])
        return summary
