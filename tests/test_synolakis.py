"""Solitary wave run-up on a 1:19.85 beach (Synolakis 1987) with the wave model.

Depth d = 1 m, flat bed, then the beach rising 1:19.85 through the still water level; the
solitary wave (H/d = 0.0185, non-breaking) starts with its crest arccosh(sqrt 20)/gamma before
the toe (the NTHMP benchmark set-up, gamma = sqrt(3H/4d^3)). The run-up R is the highest bed
level that gets wet (water deeper than 1e-3 d); compared with the laboratory run-up of
validation/data/synolakis/nthmp_lab/Lab_runup.txt at the same H/d.
"""

from pathlib import Path

import numpy as np
import pytest

from hybridflume.waves2dv import NonHydrostaticFlume

DATA = Path(__file__).resolve().parents[1] / "validation" / "data" / "synolakis"
COT_BETA, D, G = 19.85, 1.0, 9.81


def lab_run_up(hd: float, tolerance: float) -> float:
    """Mean laboratory R/d of the runs with H/d within tolerance of hd."""
    lab = np.loadtxt(DATA / "nthmp_lab" / "Lab_runup.txt", comments="#")
    return lab[np.abs(lab[:, 0] - hd) <= tolerance, 1].mean()


def model_run_up(hd: float, layers: int, t_star_end: float, dx: float = 0.025,
                 land: float = 6.0) -> float:
    """Highest wetted bed level R/d of the wave model up to t* = t sqrt(g/d) = t_star_end."""
    x_toe = 30.0
    x_shore = x_toe + COT_BETA * D
    x = (np.arange(int((x_shore + land) / dx)) + 0.5) * dx
    depth = np.where(x < x_toe, D, D - (x - x_toe) / COT_BETA)
    flume = NonHydrostaticFlume(depth, dx, layers, cfl=0.4)
    gamma = np.sqrt(3 * hd / 4)
    flume.set_solitary(hd * D, x_toe - np.arccosh(np.sqrt(20.0)) / gamma, depth=D)
    run_up = -np.inf
    while flume.model.time < t_star_end / np.sqrt(G / D):
        flume.advance_to(flume.model.time + 0.02)
        wet = flume.model.zeta + depth > 1e-3 * D
        run_up = max(run_up, float(-depth[wet].min()))
    return run_up / D


def test_non_breaking_run_up_within_10_percent_of_the_lab():
    # Until the wave has run 15 d past the shoreline, plus 40 in t* for the run-up (d = 1 m).
    assert model_run_up(0.0185, 2, COT_BETA + 15.0 + 40.0) == pytest.approx(
        lab_run_up(0.0185, 0.0011), rel=0.10)


def test_breaking_run_up_within_15_percent_of_the_lab_and_the_backwash_completes():
    # H/d = 0.3 breaks on the slope (hydrostatic front approximation); lab R/d 0.530 (mean of
    # the 9 runs within 0.03). Measured with 3 layers: R/d 0.532 (+0.4 %), and the run goes on
    # through the backwash to t* = 80. Before the layers mixed it was 0.486: the middle layer
    # of the run-up sheet stood still under the two others. Without vertical advection it was
    # 0.462 (-13 %) and became unstable in the backwash at t* = 61-66; with a non-hydrostatic
    # pressure gradient across the backwash's depth jumps, at t* = 51-58 (2-4 layers).
    r = model_run_up(0.3, 3, 80.0, land=20.0)
    assert r == pytest.approx(lab_run_up(0.3, 0.03), rel=0.15)
