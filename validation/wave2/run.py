"""Seed appendix D Wave #2 in SPH (Altomare et al. 2017): regular H = 0.10 m, T = 3 s, d = 1.5 m.

    python validation/wave2/run.py DP [TMAX] [key=value ...]   # [numerics] overrides

The paper's tank (damping zone 26-36.5 m, beta 10), Madsen's 2nd-order paddle with a 6 s ramp.
The same report as Wave #1's regular runs (`validation/wave1/run.py`): heights at WG1-3, Taylor
statistics against Stokes 2nd order and the stream-function wave at WG1-3 and VG, the damping
zone's reflection, the decay along the tank. Gauges and VG: see `WAVE2` in tests/conftest.py.
Runs go into runs/ next to this script and continue when the same command is run again.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "tests"))
sys.path.insert(0, str(HERE.parent / "wave1"))
from run import overrides_from, regular  # noqa: E402

from conftest import WAVE2  # noqa: E402

ALONG = (2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 18.0, 20.0, 22.0, 24.0)

if __name__ == "__main__":
    regular(WAVE2, float(sys.argv[1]), float(sys.argv[2]) if len(sys.argv) > 2 else 30.0,
            HERE / "runs", ALONG, **overrides_from(sys.argv[3:]))
