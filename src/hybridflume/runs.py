"""One way to run any case: the solver named by the case's `solver` opens its run through this
registry, and every run has the same interface (`io.rundir.SolverRun`):
`run(progress=None, t_stop=None, max_steps=None) -> RunSummary` and `time`.

Example
-------
>>> sim = open_run(case, "runs/a", threads=2)       # doctest: +SKIP
>>> sim.run().line()                                # doctest: +SKIP
"""

from __future__ import annotations

from pathlib import Path

from .case.schema import Case
from .io.rundir import SolverRun
from .sph.run import SPHRun
from .waves2dv.run import WaveModelRun

RUNS: dict[str, type[SolverRun]] = {"sph": SPHRun, "wave_model": WaveModelRun}


def open_run(case: Case, run_dir: str | Path, resume: bool = False, overwrite: bool = False,
             threads: int | None = None) -> SolverRun:
    """The run of the case's solver in run_dir: a new one, or (resume) the killed one there."""
    return RUNS[case.solver](case, run_dir, resume=resume, overwrite=overwrite, threads=threads)
