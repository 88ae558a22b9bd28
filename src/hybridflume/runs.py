"""One way to run any case: the solver named by the case's `solver` opens its run through this
registry, and every run has the same interface (`io.rundir.SolverRun`):
`run(progress=None, t_stop=None, max_steps=None) -> RunSummary` and `time`.

Example
-------
>>> sim = open_run(case, "runs/a", threads=2)       # doctest: +SKIP
>>> sim.run().line()                                # doctest: +SKIP
"""

from __future__ import annotations

import json
from pathlib import Path

from .case.schema import Case
from .coupling.hybrid import HybridRun
from .io.checkpoint import CHECKPOINT
from .io.rundir import HYBRID_WAVE_MODEL, SUMMARY, SolverRun
from .sph.run import SPHRun
from .waves2dv.run import WaveModelRun

RUNS: dict[str, type[SolverRun]] = {"sph": SPHRun, "wave_model": WaveModelRun,
                                    "hybrid": HybridRun}


def open_run(case: Case, run_dir: str | Path, resume: bool = False, overwrite: bool = False,
             threads: int | None = None) -> SolverRun:
    """The run of the case's solver in run_dir: a new one, or (resume) the killed one there."""
    return RUNS[case.solver](case, run_dir, resume=resume, overwrite=overwrite, threads=threads)


def run_to_end(case: Case, run_dir: str | Path, threads: int | None = None) -> dict:
    """Run the case into run_dir to its end, continuing from the checkpoint a killed run left
    there and not again once it has finished, i.e. written its run_summary.json (a study's
    runs can span sessions); returns that summary."""
    run_dir = Path(run_dir)
    if not (run_dir / SUMMARY).exists():
        # A hybrid run continues stage by stage once its first stage has begun.
        resume = (run_dir / CHECKPOINT).exists() or (run_dir / HYBRID_WAVE_MODEL).is_dir()
        open_run(case, run_dir, resume=resume, overwrite=not resume, threads=threads).run()
    return json.loads((run_dir / SUMMARY).read_text())
