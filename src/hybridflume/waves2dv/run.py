"""A wave-model run from a case file into a run directory.

The same run directory as an SPH run (resolved case, set-up, log, gauges.nc written sample by
sample, run_summary.json): elevation gauges record eta, velocity gauges u and w at their z (the
layers' mean-preserving profile, `coupling.records`), the depth-averaged u (`_u_mean`),
the layer velocities u_k (k = 1 at the surface, as SWASH numbers them) and the vertical velocity
w at the layer interfaces (0 = surface); with profile_interval set, profiles.nc holds eta(x) and
the depth-averaged u(x) along the whole flume; with export set, kinematics.nc holds eta, u_k
(at cell centres, the mean of the two faces) and w of every cell in the export's x-range, the
record that `coupling.records.LayeredRecord` reads. Checkpoints every checkpoint_every steps let
`hybridflume run --resume` continue a killed run to the same result.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from ..case.geometry import wave_model_grid
from ..case.schema import Case
from ..case.setup import resolve_setup
from ..coupling.records import EXPORT_FILE, interface_profile, mean_preserving_profile
from ..io.checkpoint import load_checkpoint, save_checkpoint
from ..io.gauges_nc import (
    CF_STANDARD_NAMES,
    GaugeVariable,
    GaugeWriter,
    gauge_attrs,
    kinematics_writer,
    profile_writer,
)
from ..io.rundir import RESOLVED_CASE, RunSummary, SolverRun
from .incident import incident_from_case
from .model import NonHydrostaticFlume


class WaveModelRun(SolverRun):
    """One wave-model run of a case with solver = 'wave_model'."""

    def __init__(self, case: Case, run_dir: str | Path, resume: bool = False,
                 overwrite: bool = False, threads: int | None = None):
        super().__init__(case, run_dir, threads)
        s = case.wave_model
        self.setup = resolve_setup(case)
        x, depth = wave_model_grid(case, self.setup)
        incident = incident_from_case(s.incident, self.setup, float(depth[0]),
                                      case.numerics.tmax) \
            if s.incident is not None else None
        self.flume = NonHydrostaticFlume(depth, s.dx, s.layers, incident, s.sponge_width,
                                         s.manning, s.cflnumber, s.nonhydrostatic,
                                         self.setup.g, breaking=s.breaking,
                                         alpha=s.breaking_alpha, beta=s.breaking_beta,
                                         vertical_mixing=s.vertical_mixing)
        self.open_directory(resume, overwrite, self.setup)
        self.x0 = case.domain.x_min
        self.gauges = [g for g in case.gauges if g.kind in ("elevation", "velocity")]
        self.variables = []
        for g in self.gauges:
            if g.kind == "elevation":
                self.variables.append(GaugeVariable(f"{g.name}_eta", "m",
                                                    "free-surface elevation", gauge_attrs(g),
                                                    CF_STANDARD_NAMES["eta"]))
            else:
                self.variables += [
                    GaugeVariable(f"{g.name}_u", "m s-1", "horizontal velocity at the gauge's "
                                  "z (the layers' mean-preserving profile)", gauge_attrs(g),
                                  CF_STANDARD_NAMES["u"]),
                    GaugeVariable(f"{g.name}_w", "m s-1", "vertical velocity at the gauge's z "
                                  "(linear between interfaces)", gauge_attrs(g),
                                  CF_STANDARD_NAMES["w"]),
                    GaugeVariable(f"{g.name}_u_mean", "m s-1", "depth-averaged velocity",
                                  gauge_attrs(g))]
                self.variables += [GaugeVariable(f"{g.name}_u_k{k}", "m s-1",
                                                 f"velocity of layer {k} (1 = surface)",
                                                 gauge_attrs(g))
                                   for k in range(1, s.layers + 1)]
                self.variables += [GaugeVariable(f"{g.name}_w_{m}", "m s-1",
                                                 f"vertical velocity at interface {m} "
                                                 "(0 = surface)", gauge_attrs(g))
                                   for m in range(s.layers + 1)]
        attrs = {"title": case.title, "source": "hybridflume non-hydrostatic wave model",
                 "case": str(self.run_dir / RESOLVED_CASE)}
        self.counts, self.steps, self.wall_before = [0, 0, 0], 0, 0.0
        if resume:
            state = load_checkpoint(self.run_dir)
            m = self.flume.model
            m.zeta, m.u, m.w = state["zeta"], state["u"], state["w"]
            m.breaking = state["breaking"]
            m.time = float(state["time"])
            self.flume.steps = self.steps = int(state["steps"])
            self.counts = [int(c) for c in state["counts"]] + [0] * (3 - len(state["counts"]))
            self.wall_before = float(state["wall_seconds"])
            self.log.info("resumed at t = %.4f s", m.time)
        reference_time = case.output.reference_time
        self.writer = GaugeWriter(self.run_dir / "gauges.nc", self.variables, attrs,
                                  self.counts[0], reference_time)
        self.profiles = None
        if s.profile_interval is not None:
            self.profiles = profile_writer(
                self.run_dir / "profiles.nc", x,
                {"eta": ("m", "free-surface elevation", CF_STANDARD_NAMES["eta"]),
                 "u": ("m s-1", "depth-averaged velocity at cell centres")},
                attrs, self.counts[1], reference_time)
        self.export = None
        if s.export is not None:
            inside = (x >= s.export.x[0]) & (x <= s.export.x[1])
            if not inside.any():
                raise ValueError(f"wave_model.export.x = {list(s.export.x)}: no cell centre of "
                                 f"dx = {s.dx:g} m in it; widen the stretch")
            self._export_cells = np.nonzero(inside)[0]
            self.export = kinematics_writer(self.run_dir / EXPORT_FILE, x[inside],
                                            depth[inside], s.layers, attrs, self.counts[2],
                                            reference_time)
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
                # At the gauge's height in the moving column, as an SPH velocity gauge reads.
                bed = float(self.setup.bed(g.x))
                sigma = np.clip((g.z - bed) / max(values["eta"][i] + self.setup.still_water_level
                                                  - bed, 1e-9), 0.0, 1.0)
                row.append(float(mean_preserving_profile(sigma, values["u_k"][i][::-1])))
                row.append(float(interface_profile(sigma, values["w"][i][::-1])))
                row.append(values["u"][i])
                row.extend(values["u_k"][i])
                row.extend(values["w"][i])
        self.writer.append(self.flume.model.time, np.asarray(row, dtype=float))

    def _writers(self) -> list:
        """The open NetCDF writers: gauges, and profiles and export where the case has them."""
        return [w for w in (self.writer, self.profiles, self.export) if w is not None]

    def _checkpoint(self, wall: float) -> None:
        for writer in self._writers():
            writer.flush()  # the files hold every record the checkpoint counts
        m = self.flume.model
        save_checkpoint(self.run_dir, {"zeta": m.zeta, "u": m.u, "w": m.w,
                                       "breaking": m.breaking, "time": m.time,
                                       "steps": self.steps, "counts": np.array(self.counts),
                                       "wall_seconds": self.wall_before + wall})

    def _profile(self) -> None:
        self.profiles.append(self.flume.model.time,
                             {"eta": self.flume.model.zeta, "u": self._cell_layer_u().mean(axis=1)})

    def _cell_layer_u(self) -> np.ndarray:
        """Layer velocities at the cell centres, the mean of each cell's two faces [cell, K],
        bottom to top."""
        u = self.flume.model.u.reshape(-1, self.flume.layers)
        return 0.5 * (u[1:] + u[:-1])

    def _export(self) -> None:
        cells, K = self._export_cells, self.flume.layers
        w = self.flume.model.w.reshape(-1, K + 1)
        # In SWASH's order, as the gauges: layer 1 and interface 0 at the surface.
        self.export.append(self.flume.model.time, {"eta": self.flume.model.zeta[cells],
                                                   "u_k": self._cell_layer_u()[cells, ::-1],
                                                   "w": w[cells, ::-1]})

    @property
    def time(self) -> float:
        return self.flume.model.time

    def _run(self, progress=None, t_stop: float | None = None,
             max_steps: int | None = None) -> RunSummary:
        """Step to tmax (or t_stop, or past max_steps more steps) writing gauges, profiles and
        the kinematics export at their exact output times; a checkpoint (and a log line) at the
        first output time after every output.checkpoint_every steps and at the end, so that
        `--resume` continues a killed run from there (rewriting the outputs after it)."""
        tmax = self.case.numerics.tmax if t_stop is None else min(t_stop, self.case.numerics.tmax)
        s = self.case.wave_model
        outputs = [(s.output_interval, self._sample),
                   (s.profile_interval if self.profiles else None, self._profile),
                   (s.export.interval if self.export else None, self._export)]
        t_wall, steps_before = time.perf_counter(), self.steps
        last_checkpoint = self.steps
        try:
            while True:
                t = self.flume.model.time
                due = [iv is not None and self.counts[i] * iv <= t + 1e-9
                       for i, (iv, _) in enumerate(outputs)]
                for i, (_, write) in enumerate(outputs):
                    if due[i]:
                        write()
                        self.counts[i] += 1
                done = t >= tmax - 1e-9 or (max_steps is not None
                                            and self.steps - steps_before >= max_steps)
                if any(due) and (done or self.steps - last_checkpoint
                                 >= self.case.output.checkpoint_every):
                    self._checkpoint(time.perf_counter() - t_wall)
                    last_checkpoint = self.steps
                    self.log.info("t = %.4f s, step %d", t, self.steps)
                if done:
                    if not any(due):
                        self._checkpoint(time.perf_counter() - t_wall)
                    break
                t_next = min(min(self.counts[i] * iv for i, (iv, _) in enumerate(outputs)
                                 if iv is not None), tmax)
                self.steps += self.flume.advance_to(t_next)
                if progress is not None:
                    elapsed = time.perf_counter() - t_wall
                    progress(self.flume.model.time, tmax, self.steps,
                             (self.steps - steps_before) / max(elapsed, 1e-9))
        finally:
            for writer in self._writers():
                writer.flush()  # what led to an error is kept too
        for writer in self._writers():
            writer.close()
        wall = self.wall_before + time.perf_counter() - t_wall
        cell_layers = len(self.flume.depth) * self.flume.layers
        summary = RunSummary("wave_model", self.steps, wall, cell_layers, "cell-layer-step",
                             wall / max(self.steps, 1) / cell_layers * 1e9,
                             {"cells": len(self.flume.depth), "layers": self.flume.layers,
                              "threads": self.threads})
        summary.write(self.run_dir)
        self.log.info("finished at t = %.4f s after %d steps, %.1f s wall, %.3g "
                      "cell-layer-steps/s", self.flume.model.time, self.steps, wall,
                      cell_layers * self.steps / max(wall, 1e-9))
        return summary
