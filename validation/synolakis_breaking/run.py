"""Breaking solitary wave run-up on a 1:19.85 beach (Synolakis 1987, NTHMP benchmark 4), H/d = 0.3,
with the wave model (2 layers, dx = d/40): the run-up R/d against the laboratory run-up, and the
surface profiles at t* = t sqrt(g/d) = 15, 20, 25, 30 against the measured ones (the wave is
released with its crest arccosh(sqrt 20)/gamma before the toe, as tests/test_synolakis.py).

    python validation/synolakis_breaking/run.py [DX] [LAYERS]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from hybridflume.waves2dv import NonHydrostaticFlume

DATA = Path(__file__).resolve().parents[1] / "data" / "synolakis"
COT_BETA, D, G, HD = 19.85, 1.0, 9.81, 0.3


def main(dx: float = 0.025, layers: int = 2) -> None:
    lab = np.loadtxt(DATA / "nthmp_lab" / "Lab_runup.txt", comments="#")
    near = np.abs(lab[:, 0] - HD) <= 0.03
    lab_r = lab[near, 1].mean()
    x_toe = 30.0
    x_shore = x_toe + COT_BETA * D
    x = (np.arange(int((x_shore + 20.0) / dx)) + 0.5) * dx
    depth = np.where(x < x_toe, D, D - (x - x_toe) / COT_BETA)
    flume = NonHydrostaticFlume(depth, dx, layers, cfl=0.4)
    gamma = np.sqrt(3 * HD / 4)
    flume.set_solitary(HD * D, x_toe - np.arccosh(np.sqrt(20.0)) / gamma, depth=D)
    run_up, profiles = -np.inf, {15: None, 20: None, 25: None, 30: None}
    t_star, t_end = 0.0, 80.0
    try:
        while t_star < t_end:
            t_star += 0.05
            flume.advance_to(t_star / np.sqrt(G / D))
            wet = flume.model.zeta + depth > 1e-3 * D
            run_up = max(run_up, float(-depth[wet].min()))
            for ts in profiles:
                if profiles[ts] is None and t_star >= ts - 1e-9:
                    profiles[ts] = np.where(wet, flume.model.zeta, np.nan)
    except RuntimeError as err:
        print(f"stopped at t* = {t_star:.1f}: {err}")
    error = 100 * (run_up / lab_r - 1)
    print(f"H/d = {HD}, dx = {dx}, K = {layers}: R/d = {run_up:.3f}, lab {lab_r:.3f} "
          f"(mean of {near.sum()} runs with H/d within 0.03) -> {error:+.0f} %")
    for ts, eta in profiles.items():
        if eta is None:
            continue
        data = np.loadtxt(DATA / "nthmp_lab" / f"Case0_3.t={ts}")
        model = np.interp(x_shore - data[:, 0] * D, x, eta)
        i, j = np.argmax(data[:, 1]), np.nanargmax(model)
        rms = np.sqrt(np.nanmean((model - data[:, 1]) ** 2))
        print(f"  t* = {ts}: crest {model[j]:.3f} at x/d = {data[j, 0]:.2f} (lab "
              f"{data[i, 1]:.3f} at {data[i, 0]:.2f}), rms difference {rms:.3f}")


if __name__ == "__main__":
    main(*(float(a) for a in sys.argv[1:2]), *(int(a) for a in sys.argv[2:3]))
