"""Seed appendix D Wave #2 in SPH (Altomare et al. 2017): regular H = 0.10 m, T = 3 s, d = 1.5 m.

    python validation/wave2/run.py DP [TMAX] [tank=L] [key=value ...]   # [numerics] overrides

The paper's tank (damping zone 26-36.5 m, beta 10), Madsen's 2nd-order paddle with a 6 s ramp.
tank=L ends the tank at L with the paper's zone (10.5 m, beta 10) over its last 10.5 m: the flat
tank between WG3 and the zone is what it shortens, and the cost goes with the tank's length.
The same report as Wave #1's regular runs (`validation/wave1/run.py`): heights at WG1-3, Taylor
statistics against Stokes 2nd order and the stream-function wave at WG1-3 and VG, the damping
zone's reflection, the decay along the tank. Gauges and VG: see `WAVE2` in tests/conftest.py.
Then whether the flow below the surface stays the wave's over the run: the first harmonic of VG's
u and w and of WG2's elevation (the same x) per period from PER_PERIOD_FROM, and in the final
snapshot the rms of the bin-mean departure of u and w from the stream-function wave at the
INTERIOR_LEVELS (`validation/wave1/interior.py`'s measure; coherent eddies show in it, particle
noise averages out). Runs go into runs/ next to this script and continue when the same command
is run again.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "tests"))
sys.path.insert(0, str(HERE.parent / "wave1"))
from interior import BIN, bin_mean_departures  # noqa: E402
from run import overrides_from, read_gauges, regular  # noqa: E402

from hybridflume.io.vtk import read_vtp  # noqa: E402
from hybridflume.report.html import snapshot_list  # noqa: E402
from test_wave_generation_sph import StreamFunctionWave, first_harmonic  # noqa: E402

from conftest import WAVE2, PaperWave  # noqa: E402

ALONG = (2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 18.0, 20.0, 22.0, 24.0)
ZONE_LENGTH = WAVE2.length - WAVE2.damping_x0  # [m], the paper's 26-36.5 m
PER_PERIOD_FROM = 12.0  # [s]: the wave has reached WG1-3 (at the group velocity, after the ramp)
INTERIOR_LEVELS = (-0.6, -0.9)  # [m]: VG's depth (-0.59 m) and 0.6 m above the bed
INTERIOR_X = (2.0, 17.0)  # [m]: off the paddle, to 1 m past WG3


def wave2_in_tank(tank: float) -> PaperWave:
    """Wave #2 with its damping zone over the last ZONE_LENGTH of a tank of length tank [m]."""
    wave = dataclasses.replace(WAVE2, length=tank, damping_x0=tank - ZONE_LENGTH)
    if wave.damping_x0 <= wave.gauges[2]:
        sys.exit(f"tank={tank:g}: the damping zone would start at {wave.damping_x0:g} m, before "
                 f"WG3 at {wave.gauges[2]:g} m; use tank > {wave.gauges[2] + ZONE_LENGTH:g}")
    return wave


def interior_report(wave: PaperWave, run_dir: Path, tmax: float) -> None:
    """Print VG's and WG2's first harmonic per period and the final snapshot's interior
    departure from the stream-function wave."""
    t, series = read_gauges(run_dir)
    starts = np.arange(PER_PERIOD_FROM, tmax - wave.period + 1e-6, wave.period)
    names = ("vg_u", "vg_w", "wg2_eta")
    per_period = np.array([first_harmonic(t, [series[n] for n in names], (s, s + wave.period),
                                          wave.period)[0] for s in starts])
    print(f"  first harmonic per period from {PER_PERIOD_FROM:g} s [mm/s, mm]: " + "; ".join(
        f"{n} " + " ".join(f"{1e3 * a:.0f}" for a in per_period[:, i])
        for i, n in enumerate(names)))
    theory = StreamFunctionWave(wave)
    u, w = theory.velocity(*wave.velocity_gauge, np.linspace(0.0, wave.period, 200))
    print(f"    (stream-function wave: u {1e3 * np.ptp(u) / 2:.0f}, w {1e3 * np.ptp(w) / 2:.0f} "
          f"mm/s half range; eta {1e3 * wave.height / 2:.0f} mm)")
    t_end, path = snapshot_list(run_dir)[-1]
    snapshot = read_vtp(path)
    cells = []
    for z in INTERIOR_LEVELS:
        du, dw, sw = bin_mean_departures(snapshot, t_end, theory, z, INTERIOR_X)
        cells.append(f"z = {z:g} m: u {1e3 * du:.1f}, w {1e3 * dw:.1f} (wave's std w "
                     f"{1e3 * sw:.1f})")
    print(f"  at t = {t_end:g} s, rms of the {BIN:g} m bin means of the departure from the "
          f"stream-function wave, x = {INTERIOR_X[0]:g}-{INTERIOR_X[1]:g} m [mm/s]: "
          + "; ".join(cells))


if __name__ == "__main__":
    options = overrides_from(sys.argv[3:])
    tank = options.pop("tank", WAVE2.length)
    wave = wave2_in_tank(tank)
    runs = HERE / "runs" / ("" if tank == WAVE2.length else f"tank{tank:g}")
    dp, tmax = float(sys.argv[1]), float(sys.argv[2]) if len(sys.argv) > 2 else 30.0
    run_dir = regular(wave, dp, tmax, runs, tuple(x for x in ALONG if x < wave.damping_x0),
                      **options)
    interior_report(wave, run_dir, tmax)
