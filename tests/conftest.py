"""Shared case builders for the tests, and how the suite shares the cores.

The suite runs in pytest-xdist workers (pyproject: `-n auto`), each pinned to one core before
the SPH core (and its OpenMP runtime) is loaded: the engine then runs one thread per worker,
which uses the cores better than two threads per test (1.6x from 2 threads on the 8.5k
particles of Wave #1), and two workers never spin on each other's cores (benchmarks/README.md,
two runs at once). The slow tests go first, so the longest is not left to the end.
"""

from __future__ import annotations

import os

_WORKER = os.environ.get("PYTEST_XDIST_WORKER")  # "gw0", "gw1", ... under xdist
if _WORKER is not None and hasattr(os, "sched_setaffinity"):
    _cores = sorted(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {_cores[int(_WORKER.removeprefix("gw")) % len(_cores)]})

from dataclasses import dataclass  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from hybridflume.case.schema import validate_case  # noqa: E402
from hybridflume.waves.dispersion import group_velocity_ratio, wavenumber  # noqa: E402


def pytest_collection_modifyitems(items):
    """The slow tests first, the longest first (`slow(seconds=...)`, its cost in one worker),
    the rest in file order: with `--dist worksteal` one worker starts on the longest at once
    while the other takes the rest and steals what is left of its queue."""
    def cost(item):
        marker = item.get_closest_marker("slow")
        return -marker.kwargs.get("seconds", 1) if marker is not None else 0
    items.sort(key=cost)


def tank_case(depth=0.3, length=1.0, dp=0.015, tmax=2.0, **numerics):
    """A closed tank of still water over a flat bed."""
    return {
        "numerics": {"dp": dp, "tmax": tmax, **numerics},
        "domain": {"bathymetry": [[0.0, -depth], [length, -depth]], "x_max": length,
                   "z_top": 0.1},
    }


def dam_break_case(a=0.1, n=25, tmax=1.0, **numerics):
    """Martin & Moyce set-up: a column a wide and 2a high at the left wall of a dry tank 5a long."""
    return {
        "numerics": {"dp": a / n, "tmax": tmax, **numerics},
        "domain": {"bathymetry": [[0.0, -2 * a], [5 * a, -2 * a]], "x_max": 5 * a,
                   "z_top": 0.5 * a,
                   "water_region": [[0, -3 * a], [a, -3 * a], [a, a], [0, a]]},
    }


def best_time_shift(model, times, measured, shifts) -> float:
    """The shift s of `shifts` at which model(times + s) correlates best with `measured`: a
    laboratory record's time origin is arbitrary, so model and record are aligned once at one
    gauge and that shift is kept for the others."""
    return float(shifts[np.argmax([np.corrcoef(model(times + s), measured)[0, 1]
                                   for s in shifts])])


@pytest.fixture
def case_from():
    return validate_case


@dataclass(frozen=True)
class PaperWave:
    """A regular wave of seed appendix D (Altomare et al. 2017, Tables 1-2) in its tank: a piston
    face at x = 0, gauges WG1-3 and VG, a damping zone from damping_x0 to the end wall."""

    height: float
    period: float
    depth: float
    gauges: tuple[float, float, float]
    velocity_gauge: tuple[float, float]  # (x, z) [m]
    length: float
    damping_x0: float
    ramp_time: float

    @property
    def developed_from(self) -> float:
        """A time [s] after which the whole ramped wave front has passed WG3: the ramp, the
        travel to WG3 at the group velocity and one period for the front's tail."""
        k = wavenumber(2 * np.pi / self.period, self.depth)
        cg = 2 * np.pi / self.period / k * group_velocity_ratio(k * self.depth)
        return float(self.period * np.ceil((self.ramp_time + self.gauges[2] / cg) / self.period
                                           + 1.0))


# Wave #1: the paper's gauges (Table 2), VG 0.4 m above the bed, damping 11-15.5 m (section 4.2).
WAVE1 = PaperWave(0.15, 2.0, 0.66, (6.0, 6.5, 7.1), (6.5, -0.26), 15.5, 11.0, 4.0)
# Wave #2: damping 26-36.5 m (section 4.2). The seed's copy of Table 2 lost the Wave #2 column, so
# the gauges are Wave #1's scaled by the wavelength (10.22 / 4.52 m, the same Mansard & Funke
# spacing in wavelengths) and VG at the same fraction of the depth above the bed.
WAVE2 = PaperWave(0.10, 3.0, 1.5, (13.6, 14.7, 16.0), (14.7, -0.59), 36.5, 26.0, 6.0)


def paper_wave_case(wave: PaperWave, dp: float, tmax: float, length: float | None = None,
                    damping_x0: float | None = None, order: int = 2,
                    ramp_time: float | None = None, **numerics) -> dict:
    """The case of one :class:`PaperWave` (Madsen's 2nd-order paddle unless order = 1), with
    the default numerics (viscoboundfactor 0: validation/viscoboundfactor)."""
    length = wave.length if length is None else length
    damping_x0 = wave.damping_x0 if damping_x0 is None else damping_x0
    gauges = [{"name": f"wg{i + 1}", "kind": "elevation", "x": x}
              for i, x in enumerate(wave.gauges)]
    gauges.append({"name": "vg", "kind": "velocity", "x": wave.velocity_gauge[0],
                   "z": wave.velocity_gauge[1]})
    return {
        "numerics": {"dp": dp, "tmax": tmax, **numerics},
        "output": {"gauge_interval": 0.02},
        "domain": {"bathymetry": [[-0.6, -wave.depth], [length, -wave.depth]], "x_min": -0.6,
                   "x_max": length, "z_top": 0.4},
        "wavemaker": {"type": "regular", "x": 0.0, "height": wave.height,
                      "period": wave.period, "order": order,
                      "ramp_time": wave.ramp_time if ramp_time is None else ramp_time},
        "damping": [{"x0": damping_x0, "length": length - damping_x0}] if damping_x0 else [],
        "gauges": gauges,
    }


def wave1_case(dp=0.04, tmax=16.0, **options) -> dict:
    """Seed appendix D Wave #1: regular H = 0.15 m, T = 2 s on d = 0.66 m (see paper_wave_case)."""
    return paper_wave_case(WAVE1, dp, tmax, **options)


def small_dike_case(tmax=6.0):
    """A short flume: piston, regular waves H = 0.13 m, T = 1.2 s on d = 0.3 m, a 1:2 dike whose
    crest, 0.17 m wide, is at the still water level (zero freeboard, so waves overtop; a crest
    0.01 m above it would stand there too on this lattice, whose faces are whole dp from the
    still water level), dry behind, three gauges in front of it, a run-up gauge up the face to
    the crest's landward edge (x = 2.97 m). The overtopping section is that edge too: what
    crosses it falls into the dry basin behind and stays, so the volume beyond it only grows, as
    in a flume's overtopping tank (at the seaward edge it would count the water on the crest,
    which flows back)."""
    return {
        "title": "small dike flume",
        "numerics": {"dp": 0.03, "tmax": tmax},
        "output": {"snapshot_interval": 0.5, "gauge_interval": 0.02},
        "domain": {"bathymetry": [[-0.3, -0.3], [3.6, -0.3]], "x_min": -0.3, "x_max": 3.6,
                   "z_top": 0.3, "water_region": [[-0.3, -0.3], [2.82, -0.3], [2.82, 0.0],
                                                  [-0.3, 0.0]]},
        "wavemaker": {"type": "regular", "x": 0.0, "height": 0.13, "period": 1.2,
                      "ramp_time": 1.2},
        "structures": [{"name": "dike", "kind": "dike", "toe_x": 2.2, "slope": 2.0,
                        "crest": 0.0, "crest_width": 0.17}],
        "gauges": [{"name": f"wg{i}", "kind": "elevation", "x": x}
                   for i, x in enumerate((0.6, 0.9, 1.35), start=1)]
        + [{"name": "dike_force", "kind": "force", "structure": "dike"},
           {"name": "over", "kind": "overtopping", "x": 2.97},
           {"name": "runup", "kind": "runup", "x": 1.8, "x_end": 2.97},
           {"name": "u1", "kind": "velocity", "x": 0.9, "z": -0.15}],
    }


@pytest.fixture(scope="session")
def small_run(tmp_path_factory):
    """A real SPH run directory of :func:`small_dike_case` (about 20 s to make)."""
    from hybridflume.sph.run import SPHRun

    run_dir = tmp_path_factory.mktemp("runs") / "small_dike"
    SPHRun(validate_case(small_dike_case()), run_dir).run()
    return run_dir
