"""The run directory: resolved case, VTK snapshots, ParaView series, NetCDF gauges, log."""

import json
import tomllib

import numpy as np
import pytest
import xarray as xr

from hybridflume.case.schema import Numerics, validate_case
from hybridflume.io.vtk import read_vtp, write_vtp
from hybridflume.sph.run import SPHRun

from conftest import tank_case


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    data = tank_case(depth=0.2, length=0.4, dp=0.02, tmax=0.1)
    data["output"] = {"snapshot_interval": 0.05, "gauge_interval": 0.01, "checkpoint_every": 50}
    data["gauges"] = [{"name": "wg", "kind": "elevation", "x": 0.2},
                      {"name": "pb", "kind": "pressure", "x": 0.2, "z": -0.18},
                      {"name": "uv", "kind": "velocity", "x": 0.2, "z": -0.1},
                      {"name": "bed", "kind": "force", "structure": "tank"}]
    out = tmp_path_factory.mktemp("run")
    SPHRun(validate_case(data), out).run()
    return out


def test_resolved_case_reloads_to_the_same_case(run_dir):
    resolved = tomllib.loads((run_dir / "case.resolved.toml").read_text())
    # defaults are written out
    assert resolved["numerics"]["coefh"] == Numerics.model_fields["coefh"].default
    assert validate_case(resolved).numerics.dp == 0.02


def test_gauges_file_is_cf_netcdf_with_every_quantity(run_dir):
    with xr.open_dataset(run_dir / "gauges.nc", decode_times=False) as ds:
        assert {"wg_eta", "pb_p", "uv_u", "uv_w", "bed_fx", "bed_fz"} <= set(ds.data_vars)
        # CF time: a reference date (by default 1970-01-01, the stored numbers are seconds)
        assert ds["time"].attrs["units"] == "seconds since 1970-01-01 00:00:00"
        assert ds["time"].attrs["standard_name"] == "time" and ds["pb_p"].attrs["units"] == "Pa"
        assert ds.attrs["Conventions"] == "CF-1.8"
        assert ds["wg_eta"].attrs["standard_name"] == "sea_surface_height_above_geopotential_datum"
        assert ds["uv_w"].attrs["standard_name"] == "upward_sea_water_velocity"
        assert ds["pb_p"].attrs["standard_name"] == "sea_water_pressure_due_to_sea_water"
        assert "standard_name" not in ds["bed_fx"].attrs                # the table has none
        assert ds["pb_p"].attrs["x"] == 0.2
        t = ds["time"].values
        assert t[0] == 0.0 and t[-1] >= 0.1 - 1e-9 and np.all(np.diff(t) > 0)
        assert len(t) == 11  # every 0.01 s from 0 to 0.1 s
        assert ds["pb_p"].values[-1] == pytest.approx(1000 * 9.81 * 0.18, rel=0.03)


def test_a_reference_time_is_the_date_of_t_0(tmp_path):
    """With output.reference_time (a TOML date-time or its text) the time is "seconds since" it:
    xarray decodes the dates, the package's own readers still see seconds (analyse runs)."""
    from datetime import datetime

    from hybridflume.analysis.run_analysis import analyse_run

    data = tank_case(depth=0.2, length=0.4, dp=0.02, tmax=0.05)
    data["output"] = {"gauge_interval": 0.005, "reference_time": datetime(2026, 1, 5, 6)}
    data["gauges"] = [{"name": "wg", "kind": "elevation", "x": 0.2}]
    SPHRun(validate_case(data), tmp_path / "run").run()
    with xr.open_dataset(tmp_path / "run" / "gauges.nc") as ds:
        assert ds["time"].encoding["units"] == "seconds since 2026-01-05 06:00:00"
        after = (ds["time"].values[1] - np.datetime64("2026-01-05T06:00")) / np.timedelta64(1, "ms")
        assert 5.0 <= after < 6.0            # the first step at or after the 5 ms sample
    resolved = tomllib.loads((tmp_path / "run" / "case.resolved.toml").read_text())
    assert validate_case(resolved).output.reference_time == datetime(2026, 1, 5, 6)
    result = analyse_run(tmp_path / "run")
    assert result.summary["window"][1] == pytest.approx(0.05, abs=2e-3)  # seconds, not dates
    data["output"]["reference_time"] = "2026-01-05 06:00"
    assert validate_case(data).output.reference_time == datetime(2026, 1, 5, 6)


def test_snapshots_and_series(run_dir):
    files = sorted((run_dir / "snapshots").glob("part_*.vtp"))
    assert len(files) == 3  # t = 0, 0.05, 0.1
    pvd = (run_dir / "particles.pvd").read_text()
    assert pvd.count("<DataSet") == 3 and 'file="snapshots/part_00002.vtp"' in pvd
    snap = read_vtp(files[-1])
    assert {"x", "z", "velocity", "density", "pressure", "type", "id"} <= set(snap)
    assert snap["velocity"].shape == (len(snap["x"]), 2)


def test_log_and_summary(run_dir):
    log = (run_dir / "run.log").read_text()
    assert "fluid" in log and "removed" in log and "finished" in log
    summary = json.loads((run_dir / "run_summary.json").read_text())
    assert summary["steps"] > 0 and summary["ns_per_unit_step"] > 0
    assert summary["solver"] == "sph" and summary["unit"] == "particle-step"


def test_vtp_round_trip(tmp_path):
    x, z = np.array([0.0, 1.5]), np.array([-1.0, 0.25])
    vel = np.array([[1.0, 2.0], [3.0, 4.0]], dtype=np.float32)
    write_vtp(tmp_path / "a.vtp", x, z, {"velocity": vel, "kind": np.array([0, 1], np.uint8)})
    back = read_vtp(tmp_path / "a.vtp")
    np.testing.assert_allclose(back["x"], x)
    np.testing.assert_allclose(back["z"], z)
    np.testing.assert_array_equal(back["velocity"], vel)
    np.testing.assert_array_equal(back["kind"], [0, 1])
