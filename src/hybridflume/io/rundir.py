"""The run directory: self-describing (resolved case, versions, log) so that analysis needs
nothing else (DESIGN.md section 1)."""

from __future__ import annotations

import fcntl
import json
import logging
import os
import platform
import shutil
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import tomli_w

from .. import __version__
from ..case.schema import Case, load_case

RESOLVED_CASE = "case.resolved.toml"
LOG = "run.log"
GAUGES = "gauges.nc"
SNAPSHOTS = "snapshots"
SERIES = "particles.pvd"
SUMMARY = "run_summary.json"
PADDLE_SERIES = "wavemaker_series.txt"
# Outputs beside the gauges: the wave model's profiles and export, the report, the set-up.
LATER_OUTPUTS = ("profiles.nc", "kinematics.nc", "report.html", "setup.json", PADDLE_SERIES)


def _toml_ready(value):
    """model_dump output made TOML-writable (tuples to lists)."""
    if isinstance(value, dict):
        return {k: _toml_ready(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_toml_ready(v) for v in value]
    return value


def resolved_case_text(case: Case) -> str:
    """The case with every default filled in, as TOML; a paddle series file is named by its
    copy in the run directory (see :func:`prepare_run_dir`)."""
    data = _toml_ready(case.model_dump(exclude_none=True))
    if case.wavemaker is not None and case.wavemaker.file is not None:
        data["wavemaker"]["file"] = PADDLE_SERIES
    return tomli_w.dumps(data)


class RunDirExists(FileExistsError):
    """A run directory that already holds results."""


class RunDirBusy(RunDirExists):
    """A run directory that another live process is running in."""


LOCK = "run.lock"


def prepare_run_dir(case: Case, run_dir: Path, overwrite: bool = False) -> Path:
    """Create the run directory with the resolved case and the versions used.

    A directory that holds results of an earlier run is refused unless overwrite is set; then
    its outputs are removed first, so no stale snapshot or series outlives its run.
    """
    series = case.wavemaker.file if case.wavemaker is not None else None
    results = [run_dir / name for name in (GAUGES, SERIES, SUMMARY, "checkpoint.npz", LOG)]
    if any(p.exists() for p in results) and not overwrite:
        raise RunDirExists(f"{run_dir} holds results of an earlier run; give another -o, "
                           f"--resume {run_dir} to continue it, or --overwrite to replace it")
    if overwrite:
        # Everything an earlier run, its analysis and report wrote: one directory, one run.
        for p in results + [run_dir / name for name in LATER_OUTPUTS] + sorted(
                run_dir.glob("animation_*")):
            p.unlink(missing_ok=True)
        for folder in (SNAPSHOTS, "analysis"):
            shutil.rmtree(run_dir / folder, ignore_errors=True)
    run_dir.mkdir(parents=True, exist_ok=True)
    if series is not None:
        # The run directory must describe the run alone: the paddle's input travels with it.
        shutil.copyfile(series, run_dir / PADDLE_SERIES)
    (run_dir / RESOLVED_CASE).write_text(resolved_case_text(case))
    versions = {"hybridflume": __version__, "python": platform.python_version(),
                "numpy": np.__version__, "platform": platform.platform()}
    (run_dir / "versions.json").write_text(json.dumps(versions, indent=2) + "\n")
    return run_dir


# A hybrid run (`coupling.hybrid`) holds its two runs in these folders.
HYBRID_WAVE_MODEL = "wave_model"
HYBRID_SPH = "sph"


def results_dir(run_dir: str | Path) -> Path:
    """Where a run's gauges and snapshots are: the run directory itself, or a hybrid run's SPH
    part (its structure, forces and overtopping)."""
    run_dir = Path(run_dir)
    part = run_dir / HYBRID_SPH
    if not (run_dir / GAUGES).exists() and (part / RESOLVED_CASE).exists():
        return part
    return run_dir


def load_run_case(run_dir: Path) -> Case:
    """The resolved case of an existing run directory (to resume it)."""
    resolved = Path(run_dir) / RESOLVED_CASE
    if not resolved.exists():
        raise FileNotFoundError(f"{run_dir} is not a run directory (no {RESOLVED_CASE}); "
                                "give the folder that `hybridflume run` wrote")
    return load_case(resolved)


def open_log(run_dir: Path) -> logging.Logger:
    """A logger that appends to the run's log file (each line written at once)."""
    log = logging.getLogger(f"hybridflume.run.{run_dir.resolve()}")
    log.setLevel(logging.INFO)
    log.propagate = False
    for handler in list(log.handlers):
        handler.close()
        log.removeHandler(handler)
    handler = logging.FileHandler(run_dir / LOG)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    log.addHandler(handler)
    return log


@dataclass
class RunSummary:
    """What any run reports when it stops: its steps, wall time and cost per unit of work (a
    particle-step for SPH, a cell-layer-step for the wave model), plus the solver's own
    figures in `details`. Written to run_summary.json."""

    solver: str
    steps: int
    wall_seconds: float
    work_units: int          # particles, or cells x layers
    unit: str                # "particle-step" or "cell-layer-step"
    ns_per_unit_step: float
    details: dict = field(default_factory=dict)

    def write(self, run_dir: Path) -> None:
        (run_dir / SUMMARY).write_text(json.dumps(asdict(self), indent=2) + "\n")

    def line(self) -> str:
        """One line for the terminal."""
        extra = f", removed {self.details['removed']}" if "removed" in self.details else ""
        wave = self.details.get("wave_model")
        if self.solver == "hybrid":
            extra = f", removed {self.details['sph']['removed']}" + (
                f"; of the wall time the wave model {wave['wall_seconds']:.1f} s "
                f"({wave['steps']:,} steps)" if wave else "")
        return (f"{self.steps:,} steps, {self.wall_seconds:.1f} s, "
                f"{self.ns_per_unit_step:.0f} ns per {self.unit}{extra}")


def available_cores() -> int:
    """Cores this process may run on (its affinity mask, not the machine's count)."""
    return len(os.sched_getaffinity(0))


class SolverRun:
    """What the runs of both solvers share: the thread count, the run directory (a new one, or
    a killed run's to resume), its log and the set-up file.

    Subclasses build their model first and then call :meth:`open_directory`, so a case that
    fails to build writes nothing; they implement `_run(progress=None, t_stop=None,
    max_steps=None) -> RunSummary`, which :meth:`run` calls holding the directory's lock, and
    the property `time`.
    """

    def __init__(self, case: Case, run_dir: str | Path, threads: int | None = None):
        from .. import _core

        self.case, self.run_dir = case, Path(run_dir)
        self._lock = None  # the open run.lock while this run holds the directory
        self.threads = threads or case.numerics.threads or available_cores()
        _core.set_threads(self.threads)

    def open_directory(self, resume: bool, overwrite: bool, setup) -> None:
        """A new run directory (refusing one that holds results unless overwrite), or the
        killed run's to resume; its log, and the set-up the run was made with."""
        from ..case.setup import write_setup

        self.hold_lock()
        try:
            if not resume:
                prepare_run_dir(self.case, self.run_dir, overwrite)
                write_setup(self.run_dir, setup)
        except BaseException:
            self.release_lock()  # a refused run leaves the directory to others
            raise
        self.log = open_log(self.run_dir)

    def run(self, progress=None, t_stop: float | None = None,
            max_steps: int | None = None) -> RunSummary:
        """Step to tmax (or t_stop, or max_steps more steps: call again to go on); returns the
        run's cost summary."""
        self.hold_lock()
        try:
            return self._run(progress, t_stop, max_steps)
        finally:
            self.release_lock()

    def hold_lock(self) -> None:
        """Take the run directory's lock (an flock on run.lock, released by the system when
        this process ends however it ends), refusing a directory another process runs in."""
        if self._lock is not None:
            return
        self.run_dir.mkdir(parents=True, exist_ok=True)
        handle = open(self.run_dir / LOCK, "a+")  # noqa: SIM115 (held for the run)
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.seek(0)
            owner = handle.read().strip() or "another process"
            handle.close()
            raise RunDirBusy(f"{self.run_dir} is in use by a live run ({owner}); wait for it "
                             "to end or choose another -o") from None
        handle.seek(0)
        handle.truncate()
        handle.write(f"pid {os.getpid()}\n")
        handle.flush()
        self._lock = handle

    def release_lock(self) -> None:
        """Let other processes use the run directory (the run can go on by holding it again)."""
        if self._lock is not None:
            fcntl.flock(self._lock, fcntl.LOCK_UN)
            self._lock.close()
            self._lock = None
