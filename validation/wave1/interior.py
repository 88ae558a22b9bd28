"""Regular Wave #1 in SPH: does the velocity below the surface stay the wave's over a long run?

    python validation/wave1/interior.py DP TMAX [key=value ...]   # [numerics] overrides
    python validation/wave1/interior.py 0.04 21
    python validation/wave1/interior.py 0.04 21 pressure_gradient=standard

The gauges see one point each; coherent eddies that grow in the interior show only as a slowly
drifting velocity at VG. Here the run (the paper's tank, as `run.py regular`) writes a snapshot
every SNAPSHOT_EVERY seconds; at each, the fluid particles within LEVEL_HALF_WIDTH of each depth
in LEVELS, between x = 1 and 10.5 m, are compared with the stream-function wave (Rienecker &
Fenton, raschii) at their own positions and that instant. The departures are averaged over
BIN-wide bins in x (about 30 particles each at dp = 0.04 m: the mean divides particle noise by
five or more, a coherent eddy it keeps); printed is the rms of the bin means of u and w, beside
the wave's own std of w there for scale. The run goes into runs/interior_... beside this
script; running the same command again continues a killed run, or reports a finished one
without running it.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "tests"))
from run import overrides_from, run_name, run_resumable  # noqa: E402

from hybridflume.case.geometry import FLUID  # noqa: E402
from hybridflume.case.schema import validate_case  # noqa: E402
from hybridflume.io.vtk import read_vtp  # noqa: E402
from hybridflume.report.html import snapshot_list  # noqa: E402
from test_wave_generation_sph import StreamFunctionWave  # noqa: E402

from conftest import WAVE1, wave1_case  # noqa: E402

SNAPSHOT_EVERY = 3.0  # [s]
FROM = 12.0  # [s]: the wave is developed over x = 1-10.5 m from WAVE1.developed_from (10 s)
LEVELS = (-0.3, -0.45)  # [m]: 0.36 and 0.21 m above the bed (VG is at -0.26 m)
LEVEL_HALF_WIDTH = 0.04  # [m]
X_RANGE = (1.0, 10.5)  # [m]: off the paddle, up to the damping zone (11 m)
BIN = 0.5  # [m]


def bin_mean_departures(snapshot: dict, t: float, wave: StreamFunctionWave, level: float,
                        x_range: tuple[float, float] = X_RANGE) -> tuple[float, float, float]:
    """rms over the bins of the bin-mean departure of u and of w from the wave, and the wave's
    std of w, at one level, x in x_range [m/s]."""
    x, z = snapshot["x"], snapshot["z"]
    keep = ((snapshot["type"] == FLUID) & (np.abs(z - level) < LEVEL_HALF_WIDTH)
            & (x > x_range[0]) & (x < x_range[1]))
    u_wave, w_wave = wave.velocity(x[keep], z[keep], t)
    velocity = snapshot["velocity"][keep]
    edges = np.arange(x_range[0], x_range[1] + 1e-9, BIN)
    bins = np.digitize(x[keep], edges) - 1
    rms = []
    for departure in (velocity[:, 0] - u_wave, velocity[:, 1] - w_wave):
        means = np.bincount(bins, departure, len(edges) - 1) / np.bincount(bins, None,
                                                                           len(edges) - 1)
        rms.append(float(np.sqrt(np.mean(means**2))))
    return rms[0], rms[1], float(np.std(w_wave))


def interior(dp: float, tmax: float, **numerics) -> None:
    data = wave1_case(dp=dp, tmax=tmax, **numerics)
    data["output"]["snapshot_interval"] = SNAPSHOT_EVERY
    run_dir = HERE / "runs" / run_name(f"interior_dp{dp:g}_t{tmax:g}", numerics)
    written = snapshot_list(run_dir)
    if not written or written[-1][0] < tmax - 1e-6:
        run_resumable(validate_case(data), run_dir)
        written = snapshot_list(run_dir)
    wave = StreamFunctionWave(WAVE1)
    print(f"Wave #1, dp = {dp:g} m {numerics}: rms of the {BIN:g} m bin means of the departure "
          f"from the stream-function wave [mm/s], x = {X_RANGE[0]:g}-{X_RANGE[1]:g} m")
    print("  t [s] | " + " | ".join(f"z = {z:g} m: u, w (wave's std w)" for z in LEVELS))
    for t, path in written:
        if t < FROM - 1e-6:
            continue
        snapshot = read_vtp(path)
        cells = [bin_mean_departures(snapshot, t, wave, z) for z in LEVELS]
        print(f"  {t:5.1f} | " + " | ".join(f"{1e3 * u:5.1f}, {1e3 * w:5.1f} ({1e3 * s:4.1f})"
                                            for u, w, s in cells))


if __name__ == "__main__":
    interior(float(sys.argv[1]), float(sys.argv[2]), **overrides_from(sys.argv[3:]))
