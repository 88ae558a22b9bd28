"""Seed appendix D Wave #2 in SPH (Altomare et al. 2017): regular H = 0.10 m, T = 3 s, d = 1.5 m.

    python validation/wave2/run.py DP [TMAX] [tank=L] [key=value ...]   # [numerics] overrides

The paper's tank (damping zone 26-36.5 m, beta 10), Madsen's 2nd-order paddle with a 6 s ramp.
tank=L ends the tank at L with the paper's zone (10.5 m, beta 10) over its last 10.5 m: the flat
tank between WG3 and the zone is what it shortens, and the cost goes with the tank's length.
The same report as Wave #1's regular runs (`validation/wave1/run.py`): heights at WG1-3, Taylor
statistics against Stokes 2nd order and the stream-function wave at WG1-3 and VG, the damping
zone's reflection, the decay along the tank. Gauges and VG: see `WAVE2` in tests/conftest.py.
Runs go into runs/ next to this script and continue when the same command is run again.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "tests"))
sys.path.insert(0, str(HERE.parent / "wave1"))
from run import overrides_from, regular  # noqa: E402

from conftest import WAVE2, PaperWave  # noqa: E402

ALONG = (2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 18.0, 20.0, 22.0, 24.0)
ZONE_LENGTH = WAVE2.length - WAVE2.damping_x0  # [m], the paper's 26-36.5 m


def wave2_in_tank(tank: float) -> PaperWave:
    """Wave #2 with its damping zone over the last ZONE_LENGTH of a tank of length tank [m]."""
    wave = dataclasses.replace(WAVE2, length=tank, damping_x0=tank - ZONE_LENGTH)
    if wave.damping_x0 <= wave.gauges[2]:
        sys.exit(f"tank={tank:g}: the damping zone would start at {wave.damping_x0:g} m, before "
                 f"WG3 at {wave.gauges[2]:g} m; use tank > {wave.gauges[2] + ZONE_LENGTH:g}")
    return wave


if __name__ == "__main__":
    options = overrides_from(sys.argv[3:])
    tank = options.pop("tank", WAVE2.length)
    wave = wave2_in_tank(tank)
    runs = HERE / "runs" / ("" if tank == WAVE2.length else f"tank{tank:g}")
    regular(wave, float(sys.argv[1]), float(sys.argv[2]) if len(sys.argv) > 2 else 30.0, runs,
            tuple(x for x in ALONG if x < wave.damping_x0), **options)
