"""What a case will cost, estimated before anything is allocated: particles (or cells and
layers), memory and run time, against this machine; `check` and `run` refuse a case beyond its
memory (always) or one that would run for days (unless --force).

SPH: the lattice of case.geometry spans the tank plus the boundary layers, from below the
lowest bed to the top, (x_max - x_min + 2 margin) (z_top - z_low + margin) / dp^2 nodes;
the particles are the water's area / dp^2 plus the boundary's perimeter times its layers.
Steps: tmax / (cflnumber h / c0), the still-water step. The wave model: (x_max - x_min) / dx
cells of K layers, steps tmax / (cflnumber dx / sqrt(g d_max)).
Memory is the process's own (the interpreter and its libraries) plus the larger of the build's
peak and the run's: the build comes first and is freed before the run allocates the engine.
The per-unit costs are measured (benchmarks/README.md, "Memory"): the build's peak 56 bytes per
lattice node; the run 181-189 bytes per particle in the engine and its arrays, 490-526 with
its output (snapshots and checkpoints written: maxRSS 1,033 MB at 1.67 million particles and
3,395 MB at 6.61 million, 156 MB of it the process's own); 420 ns per particle-step and 1.1e7
cell-layer-steps per second on 2 cores.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from .schema import Case

PROCESS_BYTES = 2.0e8
BYTES_PER_LATTICE_NODE = 60
BYTES_PER_PARTICLE = 550
BYTES_PER_CELL_LAYER = 400
NS_PER_PARTICLE_STEP = 420.0
CELL_LAYER_STEPS_PER_SECOND = 1.1e7
MAX_RUN_DAYS = 2.0
MEMORY_SHARE = 0.8  # of the memory available now


@dataclass(frozen=True)
class Estimate:
    """The size and cost of a case before it is built."""

    units: float          # particles, or cells x layers
    unit: str             # "particles" or "cell-layers"
    memory_bytes: float   # PROCESS_BYTES included
    steps: float
    seconds: float
    resolution: str       # "numerics.dp" or "wave_model.dx", what scales the cost
    spacing: float        # its value [m]
    dimensions: int       # cost in memory ~ spacing^-dimensions (2 for SPH, 1 for the grid)


def available_memory() -> float:
    """Bytes of memory available to a new process now (MemAvailable), else the machine's."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))


def _water_area(case: Case) -> float:
    d = case.domain
    if d.water_region is not None:
        x, z = np.asarray(d.water_region, dtype=float).T
        return 0.5 * abs(float(np.dot(x, np.roll(z, -1)) - np.dot(z, np.roll(x, -1))))
    x = np.linspace(d.x_min, d.x_max, 2001)
    bed = np.interp(x, [p[0] for p in d.bathymetry], [p[1] for p in d.bathymetry])
    column = np.maximum(d.still_water_level - bed, 0.0)
    return float(np.sum(0.5 * (column[1:] + column[:-1]) * np.diff(x)))


def estimate(case: Case) -> Estimate:
    """Particles or cells, memory, steps and seconds of a case (module docstring)."""
    from .setup import geometric_setup, sound_speed

    if case.solver == "hybrid":
        from ..coupling.hybrid import parts

        return hybrid_estimate(*parts(case)[1:])[0]
    n, d = case.numerics, case.domain
    setup = geometric_setup(case)
    depth = max(case.max_depth(), 1e-3)
    length = d.x_max - d.x_min
    if case.solver == "wave_model":
        s = case.wave_model
        cell_layers = length / s.dx * s.layers
        steps = n.tmax / (s.cflnumber * s.dx / np.sqrt(n.gravity * depth))
        return Estimate(cell_layers, "cell-layers",
                        PROCESS_BYTES + cell_layers * BYTES_PER_CELL_LAYER, steps,
                        steps * cell_layers / CELL_LAYER_STEPS_PER_SECOND, "wave_model.dx",
                        s.dx, 1)
    dp, margin = n.dp, (setup.boundary_layers + 1) * n.dp
    height = setup.z_top - min(setup.bed_z) + 2 * margin
    nodes = (length + 2 * margin) / dp * height / dp
    # Boundary rows under the bed and in the end walls; the tank has no lid (counting one
    # put the template flume's all-SPH estimate 18 % above its set-up).
    walls = length + len(d.walls) * height
    particles = _water_area(case) / dp**2 + walls * setup.boundary_layers / dp
    c0 = sound_speed(case, depth)
    steps = n.tmax / (n.cflnumber * setup.h / c0)
    return Estimate(particles, "particles",
                    PROCESS_BYTES + max(nodes * BYTES_PER_LATTICE_NODE,
                                        particles * BYTES_PER_PARTICLE), steps,
                    steps * particles * NS_PER_PARTICLE_STEP * 1e-9, "numerics.dp", dp, 2)


def hybrid_estimate(wave_case: Case | None, sph_case: Case
                    ) -> tuple[Estimate, Estimate | None, Estimate]:
    """(the hybrid run, its wave model, its SPH part) from its parts (`coupling.hybrid.parts`):
    they run one after the other, so their times add and the larger memory counts."""
    sph = estimate(sph_case)
    wave = estimate(wave_case) if wave_case is not None else None
    seconds = sph.seconds + (wave.seconds if wave is not None else 0.0)
    memory = max(sph.memory_bytes, wave.memory_bytes if wave is not None else 0.0)
    return Estimate(sph.units, sph.unit, memory, sph.steps, seconds, sph.resolution,
                    sph.spacing, sph.dimensions), wave, sph


def budget_problems(case: Case, force: bool = False) -> list[str]:
    """A line for a case beyond this machine's memory (always) or that would run longer than
    MAX_RUN_DAYS (unless force), with the estimate and the resolution that would fit."""
    e = estimate(case)
    problems = []
    limit = MEMORY_SHARE * available_memory()
    if e.memory_bytes > limit:
        # What the case allocates scales as spacing^-dims; the process's own share does not.
        share = max(limit - PROCESS_BYTES, 1.0)
        fit = e.spacing * ((e.memory_bytes - PROCESS_BYTES) / share) ** (1 / e.dimensions)
        problems.append(
            f"{e.resolution} = {e.spacing:g}: about {e.units:.3g} {e.unit} needing "
            f"{e.memory_bytes / 1e9:.3g} GB, beyond the {limit / 1e9:.3g} GB this machine has "
            f"free; use {e.resolution} >= {fit:.3g} (or a smaller domain)")
    days = e.seconds / 86400.0
    if not force and days > MAX_RUN_DAYS:
        # Memory ~ spacing^-dims, steps ~ spacing^-1: run time ~ spacing^-(dims + 1).
        fit = e.spacing * (days / MAX_RUN_DAYS) ** (1 / (e.dimensions + 1))
        problems.append(
            f"{e.resolution} = {e.spacing:g} with numerics.tmax = {case.numerics.tmax:g}: "
            f"about {e.steps:.3g} steps of {e.units:.3g} {e.unit}, {days:.3g} days on this "
            f"machine; use {e.resolution} >= {fit:.3g}, a shorter tmax, or --force to run it")
    return problems
