"""Overtopping of the small dike over 8 random-phase seeds of one sea state, against EurOtop.

Runs `hybridflume sweep seeds.toml` (a LocalCluster, one member per core; a stopped sweep is
continued by running this again), then prints each member's mean discharge q beside EurOtop
(2018)'s mean and 90 % band, for the Hm0 and Tm-1,0 that `analyse` takes (the toe gauge's
record: incident and reflected waves together) and for the incident sea of the gauges'
reflection analysis (what EurOtop means by the waves at the toe), and the ensemble: mean,
spread over the seeds and the 90 % confidence interval of the mean.

    python validation/campaign/run.py [--output campaigns/small_dike_seeds] [--workers 2]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import numpy as np
import xarray as xr
from scipy import stats

from hybridflume.analysis.overtopping import eurotop_dike

HERE = Path(__file__).parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--output", type=Path, default=Path("campaigns/small_dike_seeds"))
    ap.add_argument("--workers", type=int, default=None)
    args = ap.parse_args()
    command = [sys.executable, "-m", "hybridflume", "sweep", str(HERE / "seeds.toml"), "-o",
               str(args.output), "--quiet"]
    if args.workers:
        command += ["--workers", str(args.workers)]
    subprocess.run(command, check=True)
    table = xr.load_dataset(args.output / "results.nc")
    print(f"{'seed':>4} {'Hm0 toe':>8} {'Tm-1,0':>7} {'Kr':>6} {'q [l/s/m]':>10} "
          f"{'EurOtop q':>10} {'EurOtop 90 % band':>19} {'wall [s]':>9}")
    for i in range(table.sizes["member"]):
        r = {name: float(table[name].values[i]) for name in table.data_vars
             if table[name].dtype.kind == "f"}
        print(f"{int(table['source_generation.0.seed'].values[i]):>4} {r['hm0_toe']:8.4f} "
              f"{r['tm10_toe']:7.3f} {r['kr']:6.3f} {r['q']:10.4f} {r['q_eurotop']:10.4f} "
              f"{r['q_eurotop_5']:9.4f} ..{r['q_eurotop_95']:8.4f} "
              f"{r['wall_seconds']:9.0f}")
    q = table["q"].values
    n = len(q)
    half = stats.t.ppf(0.95, n - 1) * q.std(ddof=1) / np.sqrt(n)
    print(f"ensemble of {n}: q mean {q.mean():.4f} l/s/m, seeds 5-95 % "
          f"{np.percentile(q, 5):.4f} .. {np.percentile(q, 95):.4f}, std {q.std(ddof=1):.4f} "
          f"(cv {q.std(ddof=1) / q.mean():.2f}), 90 % confidence of the mean "
          f"{q.mean() - half:.4f} .. {q.mean() + half:.4f}")
    print(f"EurOtop from the toe gauge (members' mean): q {table['q_eurotop'].values.mean():.4f}"
          f" l/s/m, 90 % band {table['q_eurotop_5'].values.mean():.4f} .. "
          f"{table['q_eurotop_95'].values.mean():.4f}; ensemble mean / EurOtop "
          f"{q.mean() / table['q_eurotop'].values.mean():.2f}")
    incident = [eurotop_dike(h, t, rc=0.0, slope_cot=2.0).in_litres() for h, t in
                zip(table["hm0_incident"].values, table["tm10_incident"].values, strict=True)]
    mean_i, low_i, high_i = np.mean(incident, axis=0)
    print(f"EurOtop from the incident sea (Hm0 {table['hm0_incident'].values.mean():.4f} m, "
          f"Tm-1,0 {table['tm10_incident'].values.mean():.3f} s): q {mean_i:.4f} l/s/m, 90 % "
          f"band {low_i:.4f} .. {high_i:.4f}; ensemble mean / EurOtop {q.mean() / mean_i:.2f}")


if __name__ == "__main__":
    main()
