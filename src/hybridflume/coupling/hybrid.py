"""The hybrid model in one run (seed main report section 3, appendix A section V; DESIGN.md
section 6): a case with solver = 'hybrid' and a [coupling] section is split into the two cases
it stands for, run one after the other into one run directory.

  wave model  over [x_min, zone end + absorber]: the case's bed up to the zone's shoreward end,
              flat beyond it, no structures, a sponge (absorber_length) beyond the zone and an
              export of eta, u_k and w over the zone every exchange_interval, so that the
              record holds the incident waves there and not what the structure reflects;
  SPH         over [zone start - damping_length, x_max] with the same bed (the bathymetry cut at
              the new x_min, the wave model's cells reading the same piecewise-linear bed, so
              still water and bed match at the joint exactly) and every structure, driven by
              the record: a source zone over the zone (method 'source', with its damping
              behind), or a piston at x moved by the record (method 'piston', `coupling.piston`,
              with AWAS against the record's surface).

The zone is [x - width/2, x + width/2], width one wavelength of the incident waves at x by
default (the seed's L/Wsg = 1); for the piston it is only the stretch recorded around the face.
Gauges go to the model whose domain holds them: the wave model takes the elevation and velocity
gauges seaward of the zone's shoreward end, SPH every gauge shoreward of the zone's seaward end
(of the piston face), both those in the zone (the joint on one figure). The run directory
holds the hybrid case at its top and the two runs in `wave_model/` and `sph/`; a killed run
resumes stage by stage.
"""

from __future__ import annotations

import json
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..case.schema import Case, CaseError, validate_case
from ..case.setup import boundary_layers, geometric_setup
from ..io.checkpoint import CHECKPOINT
from ..io.rundir import HYBRID_SPH as SPH_DIR
from ..io.rundir import HYBRID_WAVE_MODEL as WAVE_MODEL_DIR
from ..io.rundir import SUMMARY, RunSummary, SolverRun
from ..waves.dispersion import wavelength, wavenumber
from ..waves.paddle import biesel_height_to_stroke
from .records import read_record

EXCHANGES_PER_PERIOD = 50
ABSORBER_WAVELENGTHS = 2.0


@dataclass(frozen=True)
class Layout:
    """Where the two models meet, all in the flume's x [m]."""

    x: float              # coupling point
    width: float          # the zone (source) or recorded stretch (piston)
    period: float         # T or Tp of what drives SPH [s]
    wavelength: float     # at x
    sph_x_min: float      # SPH's offshore wall
    wave_model_x_max: float
    absorber: float       # the wave model's sponge beyond the zone
    interval: float       # between the records of the zone [s]

    @property
    def zone(self) -> tuple[float, float]:
        return self.x - 0.5 * self.width, self.x + 0.5 * self.width


def drive_period(case: Case) -> float:
    """T or Tp of the incident waves; for a recorded drive, the period of its largest component
    of the depth-averaged velocity at the coupling point."""
    c, s = case.coupling, case.wave_model
    if c.source == "model":
        return s.incident.period if s.incident.period is not None else s.incident.tp
    from .piston import RecordPaddle

    record = read_record(c.source, geometric_setup(case), c.swash_input, "coupling")
    return RecordPaddle(record, c.x).peak_period()


def design_height(case: Case) -> float:
    """The height the piston's room is sized for: H, or 2 Hm0 (about the largest of a few
    hundred waves) of the incident waves; 0 for a recorded drive (sized from the record)."""
    if case.coupling.source != "model":
        return 0.0
    incident = case.wave_model.incident
    return incident.height if incident.height is not None else 2.0 * incident.hm0


def record_back(case: Case, drive: str) -> float:
    """How far the record `drive` moves the piston back from rest over the run [m]."""
    from .piston import RecordPaddle

    c = case.coupling
    record = read_record(drive, geometric_setup(case), c.swash_input, "coupling")
    path = RecordPaddle(record, c.x).displacement(np.linspace(0.0, case.numerics.tmax, 20001))
    return -min(0.0, float(np.min(path)))


def layout(case: Case, back: float | None = None) -> Layout:
    """The joint of a hybrid case (module docstring). A piston's room behind it is sized for
    `back`, its record's largest backward excursion, when known (a recorded drive's is read
    here; the wave model's once it has run), else for the linear stroke of the incident
    waves."""
    c, d, n = case.coupling, case.domain, case.numerics
    setup = geometric_setup(case)
    depth = float(setup.depth(c.x))
    if depth <= 0:
        raise ValueError(f"coupling.x = {c.x}: the bed there is at or above the still water "
                         "level; put the coupling point in the water, seaward of the structure")
    period = drive_period(case)
    length = wavelength(period, depth, n.gravity)
    width = c.width if c.width is not None else length
    if c.damping_length is not None:
        behind = c.damping_length
    elif c.method == "source":
        behind = length
    else:
        # The backward excursion, twice with AWAS (it may take as much again to absorb), plus
        # the piston's boundary layers and two columns. The record's path includes its mean
        # current (the return flow of the wave model's waves), which the linear stroke lacks.
        if back is None and c.source != "model":
            back = record_back(case, c.source)
        if back is None:
            kd = wavenumber(2 * np.pi / period, depth, n.gravity) * depth
            back = 0.5 * design_height(case) / float(biesel_height_to_stroke(kd))
        behind = back * (2.0 if c.awas is not None else 1.0) + \
            (boundary_layers(n) + 2) * n.dp
    zone_start = c.x - 0.5 * width if c.method == "source" else c.x
    # Whole particle columns behind it: the piston face then rests exactly at x.
    behind = float(np.ceil(behind / n.dp - 1e-9) * n.dp)
    absorber = c.absorber_length if c.absorber_length is not None else \
        ABSORBER_WAVELENGTHS * length
    interval = c.exchange_interval if c.exchange_interval is not None else \
        period / EXCHANGES_PER_PERIOD
    out = Layout(c.x, width, period, length, zone_start - behind, c.x + 0.5 * width + absorber,
                 absorber, interval)
    problems = []
    if out.sph_x_min <= d.x_min:
        problems.append(f"coupling.x = {c.x}: SPH would start at x = {out.sph_x_min:.4g} m, at "
                        f"or behind the flume's x_min = {d.x_min}; move the coupling point "
                        "shoreward or shorten coupling.width / damping_length")
    if out.zone[1] >= d.x_max:
        problems.append(f"coupling: the zone ends at x = {out.zone[1]:.4g} m, at or beyond "
                        f"domain.x_max = {d.x_max}; move the coupling point seaward")
    if problems:
        raise ValueError("\n".join(problems))
    return out


def _bed_between(case: Case, a: float, b: float) -> list[list[float]]:
    """The bathymetry on [a, b]: its points inside plus the bed at both ends."""
    bed = geometric_setup(case).bed
    inside = [[float(x), float(z)] for x, z in case.domain.bathymetry if a < x < b]
    return [[a, float(bed(a))], *inside, [b, float(bed(b))]]


def wave_model_case(case: Case, joint: Layout) -> Case:
    """The wave model's part (module docstring)."""
    data = case.model_dump(exclude_none=True)
    for key in ("coupling", "wavemaker", "source_generation", "damping"):
        data.pop(key, None)
    end = joint.zone[1]
    bed = _bed_between(case, case.domain.x_min, end)
    bed.append([joint.wave_model_x_max, bed[-1][1]])
    # Two records beyond SPH's end: the zone's last frame pair lies inside the record.
    data["numerics"]["tmax"] = case.numerics.tmax + 2.0 * joint.interval
    data.update(solver="wave_model", structures=[],
                title=f"{case.title}: wave model over the foreshore")
    data["domain"].update(bathymetry=bed, x_max=joint.wave_model_x_max)
    data["domain"].pop("z_top", None)
    data["gauges"] = [g for g in data.get("gauges", []) if g["kind"] in ("elevation", "velocity")
                      and g["x"] < end]
    dx = case.wave_model.dx
    data["wave_model"].update(
        sponge_width=joint.absorber,
        export={"x": [max(joint.zone[0] - dx, case.domain.x_min), end + dx],
                "interval": joint.interval})
    return validate_case(data)


def sph_case(case: Case, joint: Layout, drive: str) -> Case:
    """The SPH part, driven by the record `drive` ('run:DIR' or 'swash:TABLE')."""
    c = case.coupling
    data = case.model_dump(exclude_none=True)
    for key in ("coupling", "wave_model"):
        data.pop(key, None)
    x0 = joint.sph_x_min
    data.update(solver="sph", title=f"{case.title}: SPH at the structure")
    data["domain"].update(bathymetry=_bed_between(case, x0, case.domain.x_max), x_min=x0)
    # Not behind the generation: there SPH's water is damped or behind the piston.
    front = joint.zone[0] if c.method == "source" else c.x
    data["gauges"] = [g for g in data.get("gauges", []) if g.get("x") is None or g["x"] > front]
    swash = {"swash_input": c.swash_input} if c.swash_input is not None else {}
    if c.method == "source":
        data["source_generation"] = [{
            "x": c.x, "width": joint.width, "source": drive, "weighting": c.weighting,
            "alpha": c.alpha, "beta": c.beta, "coefdt": c.coefdt, "vertical": c.vertical,
            **swash}]
    else:
        data["wavemaker"] = {"type": "record", "x": c.x, "source": drive, **swash,
                             "awas": c.awas.model_dump() if c.awas is not None else False}
    return validate_case(data)


def parts(case: Case, drive: str | None = None) -> tuple[Layout, Case | None, Case]:
    """(joint, the wave model's case or None for a recorded drive, SPH's case): SPH's driven
    by `drive`, or by the case's record or a stand-in for the wave model's run not made yet
    (enough to check and estimate it). Raises ValueError with the problems found."""
    joint = layout(case)
    if drive is None:
        drive = case.coupling.source if case.coupling.source != "model" else \
            "run:(the wave model's run)"
    derived = []
    for name, make in (("wave model", lambda: wave_model_case(case, joint)
                        if case.coupling.source == "model" else None),
                       ("SPH", lambda: sph_case(case, joint, drive))):
        try:
            derived.append(make())
        except CaseError as err:
            raise ValueError("\n".join(f"coupling, the {name} part: {line}"
                                        for line in str(err).splitlines())) from None
    return joint, derived[0], derived[1]


def drive_source(case: Case, run_dir: Path) -> str:
    """The record that drives SPH: the wave model's run in run_dir, or the case's record."""
    source = case.coupling.source
    return f"run:{(run_dir / WAVE_MODEL_DIR).resolve()}" if source == "model" else source


class HybridRun(SolverRun):
    """One hybrid run: the wave model into run_dir/wave_model, then SPH into run_dir/sph."""

    def __init__(self, case: Case, run_dir: str | Path, resume: bool = False,
                 overwrite: bool = False, threads: int | None = None):
        super().__init__(case, run_dir, threads)
        self.joint = layout(case)
        self.wave_case = wave_model_case(case, self.joint) \
            if case.coupling.source == "model" else None
        self.sph = self.sph_case = None
        self.open_directory(resume, overwrite, geometric_setup(case))
        if overwrite:
            for folder in (WAVE_MODEL_DIR, SPH_DIR):
                shutil.rmtree(self.run_dir / folder, ignore_errors=True)
        if not resume:
            self.log.info("hybrid '%s': coupling at x = %g m (%s), zone %.4g .. %.4g m; wave "
                          "model over %g .. %.4g m, SPH over %.4g .. %g m", case.title,
                          self.joint.x, case.coupling.method, *self.joint.zone,
                          case.domain.x_min, self.joint.wave_model_x_max,
                          self.joint.sph_x_min, case.domain.x_max)

    @property
    def time(self) -> float:
        return self.sph.time if self.sph is not None else 0.0

    def _stage(self, stage_case: Case, folder: str):
        """The run of one stage: continued where a checkpoint is, else started afresh."""
        from ..runs import open_run

        path = self.run_dir / folder
        resume = (path / CHECKPOINT).exists()
        return open_run(stage_case, path, resume=resume, overwrite=not resume,
                        threads=self.threads)

    def _run(self, progress=None, t_stop: float | None = None,
             max_steps: int | None = None) -> RunSummary:
        """The wave model to its end (once), then SPH to tmax (or t_stop, or max_steps)."""
        t_wall = time.perf_counter()
        if self.wave_case is not None and not (self.run_dir / WAVE_MODEL_DIR / SUMMARY).exists():
            self.log.info("wave model: running into %s", self.run_dir / WAVE_MODEL_DIR)
            wave = self._stage(self.wave_case, WAVE_MODEL_DIR)
            done = wave.run(progress)
            self.log.info("wave model: %s", done.line())
        if self.sph is None:
            drive = drive_source(self.case, self.run_dir)
            c = self.case.coupling
            if c.method == "piston" and c.source == "model" and c.damping_length is None:
                self.joint = layout(self.case, record_back(self.case, drive))
                self.log.info("SPH from x = %.4g m: room for the piston's stroke in the "
                              "wave model's record", self.joint.sph_x_min)
            elif c.method == "piston":
                self._check_piston_room(drive)
            self.sph_case = sph_case(self.case, self.joint, drive)
            self.sph = self._stage(self.sph_case, SPH_DIR)
            self.log.info("SPH: running into %s", self.run_dir / SPH_DIR)
        sph = self.sph.run(progress, t_stop, max_steps)
        summary = hybrid_summary(self.run_dir, sph)
        summary.write(self.run_dir)
        self.log.info("SPH: %s; this call %.1f s wall", sph.line(), time.perf_counter() - t_wall)
        return summary


    def _check_piston_room(self, drive: str) -> None:
        """The record's backward stroke (twice it with AWAS, as `sph.wavemaker`) must stay in
        front of SPH's offshore wall; said in the coupling's terms."""
        c, n = self.case.coupling, self.case.numerics
        back = record_back(self.case, drive)
        need = back * (2.0 if c.awas is not None else 1.0) + \
            (boundary_layers(self.case.numerics) + 1) * n.dp
        room = c.x - self.joint.sph_x_min
        if need > room:
            raise ValueError(f"coupling.damping_length = {room:.4g} m: the record moves the "
                             f"piston back {back:.4g} m" + (" (AWAS may take as much again)"
                                                            if c.awas is not None else "")
                             + f"; set coupling.damping_length >= {need:.3f}")


def hybrid_summary(run_dir: Path, sph: RunSummary) -> RunSummary:
    """SPH's summary, with both stages' cost in its details (the measured split)."""
    wave_path = run_dir / WAVE_MODEL_DIR / SUMMARY
    wave = json.loads(wave_path.read_text()) if wave_path.exists() else None
    wave_wall = wave["wall_seconds"] if wave is not None else 0.0
    details = {"sph": {**sph.details, "wall_seconds": sph.wall_seconds, "steps": sph.steps},
               "wave_model": wave, "wall_share_wave_model": wave_wall / max(
                   wave_wall + sph.wall_seconds, 1e-12)}
    return RunSummary("hybrid", sph.steps, wave_wall + sph.wall_seconds, sph.work_units,
                      sph.unit, sph.ns_per_unit_step, details)
