"""The default of `viscoboundfactor`: the artificial viscosity between fluid and boundary
particles on (1, DualSPHysics' default) or off (0), measured on the suite's three kinds of flow.

- dam break on a dry bed (tests/test_dam_break.py: a/dp 25, alpha 0.1): the front against
  Martin & Moyce (1952), where bed friction shows first;
- Wave #1 of seed appendix D (dp 0.04 m, H/dp 3.75, 12 s): wave heights at WG1-3 over 8-12 s
  against H = 0.15 m;
- the small dike of tests/conftest.py (dp 0.03 m, 6 s): the overtopped volume.

    python validation/viscoboundfactor/run.py [wave1_tmax]

Prints one row per flow and factor; the numbers are in this folder's README.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests"))
from hybridflume.analysis.zero_crossing import wave_statistics  # noqa: E402
from hybridflume.case.schema import validate_case  # noqa: E402
from hybridflume.runs import open_run  # noqa: E402
from hybridflume.sph import SPHModel  # noqa: E402
from test_dam_break import MARTIN_MOYCE  # noqa: E402

from conftest import dam_break_case, small_dike_case, wave1_case  # noqa: E402

FACTORS = (0.0, 1.0)


def dam_break(factor: float) -> str:
    a, n = 0.1, 25
    model = SPHModel(validate_case(dam_break_case(a=a, n=n, visco=0.1,
                                                  viscoboundfactor=factor)))
    errors = []
    for T, Z in MARTIN_MOYCE:
        model.advance_to(T * np.sqrt(a / (2 * 9.81)))
        errors.append((model.fluid()["x"].max() + 0.5 * a / n) / a / Z - 1)
    errors = 100 * np.array(errors)
    return (f"front error mean {errors.mean():+.1f} %, max |err| {np.abs(errors).max():.1f} %,"
            f" at T = 2.51 {errors[-1]:+.1f} %")


def _run(data: dict, out: Path) -> xr.Dataset:
    t0 = time.perf_counter()
    open_run(validate_case(data), out).run()
    with xr.open_dataset(out / "gauges.nc", decode_times=False) as ds:
        ds = ds.load()
    ds.attrs["wall"] = time.perf_counter() - t0
    return ds


def wave1(factor: float, out: Path, tmax: float) -> str:
    ds = _run(wave1_case(dp=0.04, tmax=tmax, viscoboundfactor=factor), out)
    t = ds["time"].values
    window = t >= tmax - 4.0
    heights = [wave_statistics(t[window], ds[f"wg{i}_eta"].values[window]).hmean
               for i in (1, 2, 3)]
    return ("WG1-3 mean height " + " / ".join(f"{100 * (h / 0.15 - 1):+.1f}" for h in heights)
            + f" % of H ({ds.attrs['wall']:.0f} s)")


def small_dike(factor: float, out: Path) -> str:
    data = small_dike_case()
    data["numerics"]["viscoboundfactor"] = factor
    ds = _run(data, out)
    return (f"overtopped {1e3 * float(ds['over_volume'].values[-1]):.1f} l/m in 6 s, run-up max "
            f"{float(np.nanmax(ds['runup_level'].values)):.3f} m ({ds.attrs['wall']:.0f} s)")


def main() -> None:
    tmax = float(sys.argv[1]) if len(sys.argv) > 1 else 12.0
    with tempfile.TemporaryDirectory() as tmp:
        for factor in FACTORS:
            print(f"viscoboundfactor {factor:g}: dam break: {dam_break(factor)}", flush=True)
            print(f"viscoboundfactor {factor:g}: small dike: "
                  f"{small_dike(factor, Path(tmp) / f'dike{factor:g}')}", flush=True)
            print(f"viscoboundfactor {factor:g}: Wave #1: "
                  f"{wave1(factor, Path(tmp) / f'wave{factor:g}', tmax)}", flush=True)


if __name__ == "__main__":
    main()
