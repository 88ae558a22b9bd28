"""An irregular sea over a 200 m foreshore of 1:50 with breaking, for 1000 peak periods, in the
wave model (issue 31): Hm0, Tm-1,0, the infragravity height and the set-up along it, against
Battjes & Janssen's (1978) depth-limited Hm0 and set-up from the toe's measured sea.

Prototype scale: 4 m of water over 20 m of flat bed, then 1:50 to the still-water line at
x = 220 m and a dry beach to x = 245 m; JONSWAP Hm0 1.0 m, Tp 6 s, gamma 3.3 (s0 = 0.018),
200 components, order 2 (the bound long wave generated), 2 layers, dx 0.25 m (150 cells per
peak wavelength at the toe), the hydrostatic front approximation.

    python validation/foreshore/run.py run [RUN_DIR] [nonhydrostatic|hydrostatic] [CFL]
    (resumable: run it again after a kill)
    python validation/foreshore/run.py analyse [RUN_DIR]

`hydrostatic`: the same case as one hydrostatic layer (the nonlinear shallow-water equations),
the reference the README compares the non-hydrostatic model's surf zone with.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import xarray as xr

from hybridflume.analysis.spectral import spectral_parameters, variance_spectrum
from hybridflume.case.schema import validate_case
from hybridflume.case.setup import resolve_setup
from hybridflume.runs import run_to_end
from hybridflume.waves.surf_zone import battjes_janssen, battjes_stive_gamma

DEPTH, TOE, SLOPE, HM0, TP = 4.0, 20.0, 50.0, 1.0, 6.0
SHORE = TOE + SLOPE * DEPTH
SPIN_UP = 100.0                  # s: the sea has crossed the foreshore (c_g 6 m/s at the toe)
DURATION = 1000 * TP
GAUGES = [10.0, *np.arange(30.0, 201.0, 10.0), 205.0, 210.0, 215.0]
RUN_DIR = Path(__file__).resolve().parent / "runs" / "foreshore"   # runs/: git-ignored


def case(hydrostatic: bool = False, cfl: float = 0.5) -> dict:
    model = {"layers": 1, "nonhydrostatic": False} if hydrostatic else {"layers": 2}
    model["cflnumber"] = cfl
    return {
        "title": "foreshore 1:50, JONSWAP Hm0 1 m Tp 6 s, 1000 Tp",
        "solver": "wave_model",
        "numerics": {"tmax": SPIN_UP + DURATION},
        "domain": {"bathymetry": [[0.0, -DEPTH], [TOE, -DEPTH], [SHORE + 25.0, 0.5]],
                   "x_max": SHORE + 25.0},
        "wave_model": {"dx": 0.25, **model, "breaking": True, "output_interval": 0.2,
                       "incident": {"type": "spectrum", "hm0": HM0, "tp": TP, "gamma": 3.3,
                                    "components": 200, "discretisation": "uneven", "seed": 7,
                                    "order": 2, "ramp_time": 2 * TP}},
        "gauges": [{"name": f"x{x:g}", "kind": "elevation", "x": float(x)} for x in GAUGES],
    }


def run(run_dir: Path, variant: str = "nonhydrostatic", cfl: str = "0.5") -> None:
    start = time.time()
    run_to_end(validate_case(case(variant == "hydrostatic", float(cfl))), run_dir, threads=1)
    print(f"done in {time.time() - start:.0f} s (this call)")


def analyse(run_dir: Path) -> None:
    still_depth = resolve_setup(validate_case(case())).depth
    with xr.open_dataset(run_dir / "gauges.nc", decode_times=False) as ds:
        t = ds["time"].values
        keep = t >= SPIN_UP
        fs = 1.0 / float(np.median(np.diff(t)))
        series = {x: ds[f"x{x:g}_eta"].values[keep] for x in GAUGES}
    fp = 1.0 / TP
    print(f"record {t[keep][-1] - t[keep][0]:.0f} s ({(t[keep][-1] - t[keep][0]) / TP:.0f} Tp), "
          f"fs {fs:.1f} Hz")
    rows = []
    for x, eta in series.items():
        wet = eta + still_depth(x) > 1e-3
        spectrum = variance_spectrum(eta[wet], fs, "welch", nperseg=4096)
        short = spectral_parameters(spectrum, fmin=fp / 2, fmax=4 * fp)
        long = 4 * np.sqrt(float(spectrum.where(spectrum.f < fp / 2, 0).integrate("f")))
        rows.append((x, float(still_depth(x)), short.hm0, short.tm_10, long,
                     float(eta.mean())))
    toe = next(r for r in rows if r[0] >= TOE)
    gamma = battjes_stive_gamma(toe[2] / np.sqrt(2), TP)
    bj = battjes_janssen(toe[0], toe[2] / np.sqrt(2), fp, still_depth, gamma)
    bx, bh, bs = bj.x, bj.hrms, bj.setup
    print(f"Battjes & Janssen from x = {toe[0]:g} m: gamma {gamma:.3f} (Battjes & Stive), alpha 1")
    print("   x [m]   d [m]  Hm0 [m]  BJ Hm0  diff    Hm0/d  Tm-1,0 [s]  Hm0 IG [m]  "
          "set-up [m]  BJ set-up")
    for x, d, hm0, tm, ig, mean in rows:
        bj = np.interp(x, bx, np.sqrt(2) * bh, right=np.nan)
        bset = np.interp(x, bx, bs, right=np.nan)
        diff = f"{100 * (hm0 / bj - 1):+5.1f} %" if x >= toe[0] and np.isfinite(bj) else "   -   "
        print(f"  {x:6.1f}  {d:5.2f}   {hm0:6.3f}   {bj:6.3f}  {diff}  {hm0 / d:5.2f}   "
              f"{tm:6.2f}      {ig:6.3f}      {mean:+7.4f}    {bset:+7.4f}")


if __name__ == "__main__":
    command = sys.argv[1] if len(sys.argv) > 1 else "run"
    where = Path(sys.argv[2]) if len(sys.argv) > 2 else RUN_DIR
    {"run": run, "analyse": analyse}[command](where, *sys.argv[3:])
