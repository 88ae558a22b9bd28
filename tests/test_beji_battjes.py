"""Waves over a submerged bar (Beji & Battjes 1993; Luth et al. 1994) with the wave model.

Set-up as in the shared validation README (data in validation/data/beji_battjes): still depth
0.4 m, bar rising 1:20 from x = 6 to 12 m up to 0.1 m depth, flat to 14 m, falling 1:10 to
17 m; regular waves T = 2.02 s (Stokes 2nd order at the boundary, height matched to WG4),
2 layers, dx = 0.02 m, sponge behind 30 m. Model and measurements are aligned once in time at
WG4; each gauge's correlation must reach that of SWASH 7.01 with the same layers and
resolution, and come within 0.02 of this model's own (MEASURED).
"""

from pathlib import Path

import numpy as np
import pytest

from hybridflume.waves.kinematics import stokes_kinematics
from hybridflume.waves2dv import NonHydrostaticFlume

from conftest import best_time_shift

DATA = Path(__file__).resolve().parents[1] / "validation" / "data" / "beji_battjes"
GAUGES = {4: 10.5, 5: 12.5, 6: 13.5, 7: 14.5, 8: 15.7, 9: 17.3, 10: 19.0, 11: 21.0}
SWASH_701 = {4: 0.996, 5: 0.957, 6: 0.843, 7: 0.621, 8: 0.874, 9: 0.813, 10: 0.862, 11: 0.829}
# This model with the advection of w (issue 31); without it 0.997 0.965 0.876 0.694 0.931 0.892
# 0.926 0.893, the harmonics freed behind the bar out of phase. Standard deviations against the
# record's: -0.6 +5.4 +9.6 +15.3 +18.9 +17.9 +23.1 +20.5 % (without: -0.2 +7.9 +13.7 +15.5
# +16.3 +15.1 +20.5 +18.0 %); 3 layers +5.3 .. +23.7 %, dx = 0.01 m +5.3 .. +21.2 % (correlations
# 0.980 0.954 0.852 0.995 0.987 0.992 0.990 at WG5-11): converged, the model's, not the grid's.
MEASURED = {4: 0.997, 5: 0.978, 6: 0.949, 7: 0.842, 8: 0.993, 9: 0.983, 10: 0.990, 11: 0.982}


def test_beji_battjes_bar_correlations_reach_swash():
    dx = 0.02
    x = (np.arange(int(40.0 / dx)) + 0.5) * dx
    depth = -np.interp(x, [0, 6, 12, 14, 17, 40], [-0.4, -0.4, -0.1, -0.1, -0.4, -0.4])
    flume = NonHydrostaticFlume(depth, dx, 2, stokes_kinematics(0.0213, 2.02, 0.4, ramp_time=4.0),
                                sponge_width=10.0)
    ds = flume.run(45.0, list(GAUGES.values()), 0.01)
    t, eta_cm = ds["time"].values, 100 * ds["eta"].values
    measured = {n: np.loadtxt(DATA / f"gauge-{n}") for n in GAUGES}

    def model(i, times):
        return np.interp(times, t, eta_cm[:, i])

    # One time shift for all gauges, from WG4 (the data's time origin is arbitrary); the model
    # is read 5 s later than the data's clock so that its waves are fully developed.
    t4, e4 = measured[4][:, 0] + 5.0, measured[4][:, 1]
    shift = best_time_shift(lambda times: model(0, times), t4, e4, np.arange(0.0, 2.02, 0.001))
    assert np.ptp(model(0, t4 + shift)) == pytest.approx(np.ptp(e4), rel=0.03)
    for i, n in enumerate(GAUGES):
        tm, em = measured[n][:, 0] + 5.0 + shift, measured[n][:, 1]
        corr = np.corrcoef(model(i, tm), em)[0, 1]
        assert corr >= SWASH_701[n], f"WG{n}: correlation {corr:.3f} < SWASH {SWASH_701[n]}"
        assert corr >= MEASURED[n] - 0.02, f"WG{n}: correlation {corr:.3f}, was {MEASURED[n]}"
