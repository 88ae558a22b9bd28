"""The SPH run loop: steps the model and writes gauges, snapshots, checkpoints and the log.

Outputs are due when the simulated time passes a multiple of their interval (as DualSPHysics:
at the first step at or after it, the actual time recorded). Everything is flushed as it is
written, and a checkpoint every `checkpoint_every` steps lets `resume` continue a killed run to
the same result as an uninterrupted one.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from ..case.geometry import FLUID
from ..case.schema import Case
from ..io.checkpoint import load_checkpoint, save_checkpoint
from ..io.gauges_nc import GaugeWriter
from ..io.rundir import GAUGES, RESOLVED_CASE, SERIES, SNAPSHOTS, RunSummary, SolverRun
from ..io.vtk import write_pvd, write_vtp
from .gauges import GaugeSet
from .model import SPHModel

Progress = Callable[[float, float, int, float], None]  # (time, tmax, steps, steps per second)


class SPHRun(SolverRun):
    """One SPH run writing into a run directory."""

    def __init__(self, case: Case, run_dir: str | Path, resume: bool = False,
                 overwrite: bool = False, threads: int | None = None):
        super().__init__(case, run_dir, threads)
        self.model = SPHModel(case)
        self.open_directory(resume, overwrite, self.model.setup)
        (self.run_dir / SNAPSHOTS).mkdir(exist_ok=True)
        self.gauges = GaugeSet(case, self.model.setup, self.model.particles)
        self.snapshot_times: list[float] = []
        self.wall_before = 0.0
        self.steps_before = 0
        self.gauge_record = 0
        if resume:
            state = load_checkpoint(self.run_dir)
            self.model.restore(state)
            self.gauge_record = int(state["gauge_record"])
            self.snapshot_times = list(np.atleast_1d(state["snapshot_times"]).astype(float))
            self.wall_before = float(state["wall_seconds"])
            self.steps_before = int(state["nstep"])
            self.log.info("resumed at t = %.6f s, step %d", self.model.time, self.steps_before)
        else:
            self._log_start()

    @property
    def time(self) -> float:
        return self.model.time

    def _log_start(self) -> None:
        ps, s = self.model.particles, self.model.setup
        self.log.info("case '%s': %d fluid + %d boundary particles, dp = %g m, h = %.5g m, "
                      "c0 = %.4g m/s, first dt = %.3e s, %d threads", self.case.title,
                      ps.n_fluid, ps.n_boundary, s.dp, s.h, s.c0, self.model.engine.dt_next,
                      self.threads)

    def _run(self, progress: Progress | None = None, t_stop: float | None = None,
             max_steps: int | None = None) -> RunSummary:
        """Step to tmax (or t_stop, or max_steps more steps: call again to go on); returns the
        run's cost summary. The gauge file is open only while this steps."""
        out = self.case.output
        tmax = self.case.numerics.tmax if t_stop is None else min(t_stop, self.case.numerics.tmax)
        engine = self.model.engine
        attrs = {"title": self.case.title, "source": "hybridflume SPH",
                 "case": str(self.run_dir / RESOLVED_CASE)}
        self.writer = GaugeWriter(self.run_dir / GAUGES,
                                  self.gauges.variables + self.model.mover.variables, attrs,
                                  self.gauge_record, out.reference_time)
        if self.writer.record == 0:
            # The forces of the initial state (a step would otherwise be their first source).
            engine.evaluate()
            self._sample()
            self._snapshot()
        t_wall = time.perf_counter()
        steps = 0
        last_report = t_wall
        try:
            while self.model.time < tmax and (max_steps is None or steps < max_steps):
                self.model.step()
                steps += 1
                t = self.model.time
                if t >= self.writer.record * out.gauge_interval - 1e-12:
                    self._sample()
                if t >= len(self.snapshot_times) * out.snapshot_interval - 1e-12:
                    self._snapshot()
                if engine.nstep % out.checkpoint_every == 0:
                    self._checkpoint(time.perf_counter() - t_wall)
                now = time.perf_counter()
                if progress is not None and (now - last_report > 0.25 or t >= tmax):
                    progress(t, tmax, engine.nstep, steps / max(now - t_wall, 1e-9))
                    last_report = now
        finally:
            self.writer.flush()  # what led to an error is kept too
        wall = time.perf_counter() - t_wall
        if self.model.time >= self.case.numerics.tmax:
            if self.snapshot_times[-1] < self.model.time:
                self._snapshot()
            self._checkpoint(wall)
        self.gauge_record = self.writer.record
        self.writer.close()
        summary = self._finish(wall)
        self.wall_before += wall
        return summary

    def _sample(self) -> None:
        self.writer.append(self.model.time, np.concatenate(
            [self.gauges.sample(self.model.engine), self.model.mover.record()]))

    def _snapshot(self) -> None:
        a = self.model.engine.arrays()
        p = self.model.engine.pressure()
        name = f"part_{len(self.snapshot_times):05d}.vtp"
        write_vtp(self.run_dir / SNAPSHOTS / name, a["x"], a["z"], {
            "velocity": np.column_stack([a["vx"], a["vz"]]), "density": a["rho"],
            "pressure": p, "type": a["type"], "id": a["id"]})
        self.snapshot_times.append(self.model.time)
        write_pvd(self.run_dir / SERIES, [(t, f"{SNAPSHOTS}/part_{i:05d}.vtp")
                                          for i, t in enumerate(self.snapshot_times)])

    def _checkpoint(self, wall: float) -> None:
        self.writer.flush()  # the file holds every record the checkpoint counts
        state = self.model.state()
        state.update(gauge_record=self.writer.record,
                     snapshot_times=np.asarray(self.snapshot_times),
                     wall_seconds=self.wall_before + wall)
        save_checkpoint(self.run_dir, state)
        e = self.model.engine
        self.log.info("t = %.5f s, step %d, dt = %.3e s, particles %d, removed %s, "
                      "dt at floor %d", e.time, e.nstep, e.dt_next, e.size, e.removed(),
                      e.dt_clamped)

    def _finish(self, wall: float) -> RunSummary:
        e = self.model.engine
        types = e.arrays()["type"]
        total_wall = self.wall_before + wall
        # Over the whole run, like steps and wall_seconds: a resumed run that only re-reads a
        # finished one (no steps) must not report the cost of its start-up.
        ns = total_wall / max(e.nstep, 1) / max(e.size, 1) * 1e9
        summary = RunSummary("sph", int(e.nstep), total_wall, int(e.size), "particle-step", ns,
                             {"fluid_particles": int(np.sum(types == FLUID)),
                              "removed": e.removed(), "threads": self.threads})
        summary.write(self.run_dir)
        self.log.info("finished at t = %.5f s after %d steps, %.1f s wall, %.0f ns per "
                      "particle-step; removed %s", e.time, e.nstep, total_wall, ns, e.removed())
        return summary
