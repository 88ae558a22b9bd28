"""Wave model throughput: cell-layer-steps per second on the regular-wave channel.

Seed appendix D Wave #1 in the set-up of the SWASH 7.01 reference run
(../shared/validation/swash_output/swash701_regular_2layers): flat bed d = 0.66 m, 35 m at
dx = 0.025 m (1400 cells), H = 0.15 m, T = 2.0 s, weakly reflective generation, sponge 13.57 m;
K = 2 and 3 layers, with the layers' vertical mixing (the default) and without it, alternating.
Also reports the wave height at x = 6.0, 6.5, 7.1 m over 20-40 s against
the SWASH run where its files are present (over the second half of the run).

    python benchmarks/wave_model_throughput.py [--tmax 40]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from hybridflume.io.swash import read_swash_output
from hybridflume.waves.kinematics import stokes_kinematics
from hybridflume.waves2dv import NonHydrostaticFlume

SWASH = Path(__file__).resolve().parents[1] / ".." / "shared" / "validation" / "swash_output" \
    / "swash701_regular_2layers"
GAUGES = [6.0, 6.5, 7.1]


def heights(ds, t0: float, t1: float) -> np.ndarray:
    sel = ds["eta"].sel(time=slice(t0, t1))
    return (sel.max("time") - sel.min("time")).values


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tmax", type=float, default=40.0)
    args = ap.parse_args()
    window = (args.tmax / 2, args.tmax)   # waves fully developed at the gauges
    ref = None
    if SWASH.exists():
        swash = read_swash_output(SWASH / "INPUT", SWASH / "watl.tbl")
        ref = heights(swash.sel(point=[2, 3, 4]), *window)
        print(f"SWASH 7.01, 2 layers: H at x = {GAUGES}: {np.round(ref, 4)} m")
    for layers, mixing in [(k, m) for k in (2, 3) for m in (True, False)]:
        flume = NonHydrostaticFlume(np.full(1400, 0.66), 0.025, layers,
                                    stokes_kinematics(0.15, 2.0, 0.66, ramp_time=4.0),
                                    sponge_width=13.57, vertical_mixing=mixing)
        t0 = time.perf_counter()
        ds = flume.run(args.tmax, GAUGES, 0.05)
        wall = time.perf_counter() - t0
        steps = flume.steps
        rate = 1400 * layers * steps / wall
        h = heights(ds, *window)
        vs = f", vs SWASH {np.round(100 * (h / ref - 1), 1)} %" if ref is not None else ""
        print(f"K = {layers}, mixing {'on ' if mixing else 'off'}: {steps} steps "
              f"(dt <= {flume.dt_max:.4f} s) in {wall:.1f} s: "
              f"{rate:.3g} cell-layer-steps/s; H = {np.round(h, 4)} m{vs}")


if __name__ == "__main__":
    main()
