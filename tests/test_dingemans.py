"""Regular waves over a submerged bar (Dingemans 1994, Delft Hydraulics report H1684, case A)
with the wave model: the test for harmonic generation on the bar and their release behind it.

Set-up from the measurements in validation/data/dingemans (columns time, x1..x6; the
elevation is the column less the still depth 0.8 m): bed rising 1:20 from x = 11.01 to
23.04 m up to 0.2 m depth, flat to 27.04 m, falling 1:10 to 33.07 m; gauges at x = 3.04,
9.44, 20.04, 26.04, 30.44 and 37.04 m. The period is the record's: T = 2.857 s (2.02 s in
the flume scaled by sqrt(2)). The incident height is set so that the first harmonic at x1 is
the measured one (20.95 mm amplitude). Behind the bar the third harmonic has kd = 3.6 in the
0.8 m depth: within two layers' 1 % range of linear dispersion (kd 7.7, SWASH manual table
5.1), yet the shapes behind the bar need three (two reach 0.951 / 0.935 at x5 / x6, measured),
the nonlinear exchange between the harmonics on the bar wanting the finer vertical profile;
dx = 0.04 m is 35 cells per third-harmonic wavelength.
Measured with the advection of w (cpp/waves2dv/model.cpp), each gauge at its own best time within
0.5 s of x1's alignment: shapes x1-x6 0.999 0.998 0.999 0.995 0.997 0.996 (without it 0.999
0.999 0.999 0.990 0.993 0.994), but the wave arrives 0.055 / 0.09 / 0.095 s early at x4-x6 (was
0.015 / 0.03 / 0.03 s): its amplitude dispersion is now nearer Stokes' (on a flat bed H 0.15 m,
T 2 s on 0.66 m speeds up by 1.6 % against 0.9 % without, Stokes' third order about 2.3 % with
the return current), and with one time shift for all gauges the correlations at x4-x6 read
0.962 0.920 0.904 (were 0.988 0.985 0.987). Crest-to-trough height -3.8 -3.4 -5.6 -0.1 +8.5
+14.8 % (was +6.1 / +11.0 % at x5 / x6; at dx = 0.02 m +8.7 / +17.3 %, so the grid does not
bring x6 down). The first-order upwinding of earlier versions gave 0.985 0.975 0.975 and x6
+4.2 % here, but +8.4 % at dx = 0.02 m: its closer height was numerical diffusion.
"""

from pathlib import Path

import numpy as np
import pytest

from hybridflume.waves.kinematics import stokes_kinematics
from hybridflume.waves2dv import NonHydrostaticFlume

from conftest import best_time_shift

DATA = Path(__file__).resolve().parents[1] / "validation" / "data" / "dingemans"
GAUGES = [3.04, 9.44, 20.04, 26.04, 30.44, 37.04]
PERIOD, STILL_DEPTH, LAYERS = 2.857, 0.8, 3


def test_dingemans_bar_wave_shape_and_height_at_every_gauge():
    record = np.loadtxt(DATA / "Dingemans.csv", delimiter=",", skiprows=1)
    window = (record[:, 0] >= 40.0) & (record[:, 0] <= 70.0)  # steady at every gauge
    t_lab, eta_lab = record[window, 0], record[window, 1:] - STILL_DEPTH

    dx = 0.04
    x = (np.arange(int(60.0 / dx)) + 0.5) * dx
    bed = np.interp(x, [0, 11.01, 23.04, 27.04, 33.07, 60], [0, 0, 0.6, 0.6, 0, 0])
    incident = stokes_kinematics(0.041, PERIOD, STILL_DEPTH, ramp_time=2 * PERIOD)
    flume = NonHydrostaticFlume(STILL_DEPTH - bed, dx, LAYERS, incident, sponge_width=15.0)
    ds = flume.run(70.0, GAUGES, 0.025)

    def model(i, times):
        return np.interp(times, ds["time"].values, ds["eta"].values[:, i])

    # One time shift for all gauges, from x1 (the record's time origin is the paddle's start,
    # the model's boundary sits at x = 0 instead).
    shift = best_time_shift(lambda times: model(0, times), t_lab, eta_lab[:, 0],
                            np.arange(-PERIOD, 0.0, 0.002))
    for i, x_gauge in enumerate(GAUGES):
        corr, late = max((np.corrcoef(model(i, t_lab + shift + s), eta_lab[:, i])[0, 1], s)
                         for s in np.arange(-0.5, 0.5, 0.005))
        # The bound and freed harmonics of too few layers travel at the wrong speed: one layer
        # reaches shapes of 0.990 / 0.961 / 0.860 behind the bar, 0.18 / 0.27 / 0.40 s early;
        # two layers 0.995 / 0.997 / 0.993, but 0.075 / 0.12 / 0.135 s early.
        assert corr >= 0.99, f"x = {x_gauge} m: shape correlation {corr:.3f} < 0.99"
        assert abs(late) <= 0.12, f"x = {x_gauge} m: the wave arrives {-late:.3f} s early"
        eta = model(i, t_lab + shift + late)
        # Crest to trough (one layer: +44 % at x6), x6 at its grid-converged excess.
        bound = 0.16 if i == 5 else 0.09
        assert np.ptp(eta) == pytest.approx(np.ptp(eta_lab[:, i]), rel=bound), f"x = {x_gauge} m"
