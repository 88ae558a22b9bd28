"""SWASH TABLE readers on real SWASH 11.01A and 7.01 output (validation/data/swash_output)."""

import gzip
from pathlib import Path

import numpy as np
import pytest

from hybridflume.io.swash import (
    SwashFormatError,
    hhmmss_to_seconds,
    read_commands,
    read_swash_output,
    read_table,
)

DATA = Path(__file__).resolve().parents[1] / "validation" / "data" / "swash_output"
REG = DATA / "swash701_regular_2layers"
REAL = DATA / "swash11_real_run"


def test_command_file_gives_layers_points_and_tables():
    cmds = read_commands(REG / "INPUT")
    assert cmds.layers == 2
    assert [p[0] for p in cmds.points["gauges"]] == [2, 4, 6, 6.5, 7.1, 8, 10, 12, 15, 18, 20]
    table = cmds.table_for("velk_vz.tbl")
    assert table.layout == "STAB" and table.quantities == ["TSEC", "XP", "WATL", "VELK", "VZ"]
    assert table.interval == 0.05


def test_stab_layer_and_interface_quantities():
    ds = read_swash_output(REG / "INPUT", REG / "velk_vz.tbl.gz")
    assert dict(ds.sizes) == {"time": 801, "point": 11, "layer": 2, "interface": 3}
    np.testing.assert_allclose(ds["x"], [2, 4, 6, 6.5, 7.1, 8, 10, 12, 15, 18, 20], rtol=1e-6)
    assert ds["time"].values[-1] == pytest.approx(40.0)
    assert np.all(ds["v_k"] == 0.0)                        # one-dimensional run
    assert np.all(ds["w"].isel(interface=2) == 0.0)        # w at the flat bed vanishes
    late = ds.sel(time=slice(20, 40)).isel(point=2)        # x = 6 m, waves arrived
    assert 0.1 < float(late["eta"].max() - late["eta"].min()) < 0.2   # H = 0.15 m generated
    # Surface w and the time derivative of eta agree (kinematic condition, to the output rate).
    deta = np.gradient(late["eta"].values, late["time"].values)
    corr = np.corrcoef(deta, late["w"].isel(interface=0).values)[0, 1]
    assert corr > 0.95


def test_nohead_and_stab_of_the_same_run_agree():
    stab = read_swash_output(REG / "INPUT", REG / "velk_vz.tbl.gz")
    nohead = read_swash_output(REG / "INPUT", REG / "watl.tbl.gz")
    np.testing.assert_allclose(nohead["eta"], stab["eta"], atol=1e-7)


def test_nohead_without_time_column_uses_the_output_interval():
    ds = read_swash_output(REAL / "INPUT", REAL / "wg01.txt.gz")
    assert ds.sizes["time"] == 4801 and ds["time"].values[-1] == pytest.approx(480.0)
    assert float(ds["x"][0]) == 5.0
    assert {"eta", "u", "v"} <= set(ds.data_vars)


def test_head_layout_names_its_columns(tmp_path):
    rows = gzip.decompress((REG / "watl.tbl.gz").read_bytes()).decode().splitlines()
    head = tmp_path / "watl_head.tbl"
    head.write_text("%\n% Run:a2L  Table:gauges  SWASH version:7.01\n%\n"
                    "%       Tsec          Xp            Watlev\n"
                    "%       [s]           [m]           [m]\n%\n" + "\n".join(rows) + "\n")
    ds = read_table(head)
    ref = read_swash_output(REG / "INPUT", REG / "watl.tbl.gz")
    np.testing.assert_array_equal(ds["eta"], ref["eta"])


def test_time_codes_and_errors(tmp_path):
    np.testing.assert_allclose(hhmmss_to_seconds([130.5, 10000.0, 235959.25]),
                               [90.5, 3600.0, 86399.25])
    with pytest.raises(SwashFormatError, match="pass quantities"):
        read_table(REG / "watl.tbl.gz")
    with pytest.raises(SwashFormatError, match="do not fill rows of 4"):
        read_table(REG / "watl.tbl.gz", quantities=["TSEC", "XP", "VEL"])


def test_export_swash_writes_a_command_file_our_reader_understands(tmp_path):
    from hybridflume.case.schema import validate_case
    from hybridflume.io.swash import export_swash, seconds_to_hhmmss

    case = validate_case({
        "solver": "wave_model", "numerics": {"tmax": 75.5},
        "domain": {"bathymetry": [[0, -0.66], [20, -0.66], [35, -0.36]], "x_max": 35.0},
        "wave_model": {"dx": 0.025, "layers": 3, "sponge_width": 5.0, "manning": 0.012,
                       "incident": {"type": "regular", "height": 0.1, "period": 2.0}},
        "gauges": [{"name": "a", "kind": "elevation", "x": 6.0},
                   {"name": "b", "kind": "elevation", "x": 30.0}]})
    path = export_swash(case, tmp_path)
    text = path.read_text()
    assert "BOUNDCOND SIDE WEST BTYPE WEAK SMOOTHING 4 SEC ADDBOUNDWAVE CON REGULAR 0.1 2" in text
    assert "SPONGELAYER EAST 5" in text and "FRICTION MANNING 0.012" in text
    assert "VISCOSITY VERTICAL KEPS" in text
    assert "COMPUTE 000000.000" in text and text.rstrip().endswith("STOP")
    assert seconds_to_hhmmss(75.5) == "000115.500"
    cmds = read_commands(path)
    assert cmds.layers == 3 and [p[0] for p in cmds.points["gauges"]] == [6.0, 30.0]
    assert cmds.table_for("gauges.tbl").quantities == ["TSEC", "XP", "WATL", "VEL"]
    bottom = np.loadtxt(tmp_path / "bottom.txt")
    assert len(bottom) == 1401
    assert bottom[0] == pytest.approx(0.66, abs=1e-3) and bottom[-1] == pytest.approx(0.36,
                                                                                       abs=1e-3)


def test_export_swash_writes_a_spectral_boundary(tmp_path):
    from hybridflume.case.schema import validate_case
    from hybridflume.io.swash import export_swash

    case = validate_case({
        "solver": "wave_model", "numerics": {"tmax": 600.0},
        "domain": {"bathymetry": [[0, -0.66], [35, -0.66]], "x_max": 35.0},
        "wave_model": {"dx": 0.025, "incident": {"type": "spectrum", "hm0": 0.1, "tp": 2.0,
                                                 "gamma": 1.0, "order": 1, "ramp_time": 5.0}}})
    lines = export_swash(case, tmp_path).read_text().splitlines()
    assert "BOUND SHAPESPEC JONSWAP 1 SIG PEAK" in lines
    assert ("BOUNDCOND SIDE WEST BTYPE WEAK SMOOTHING 5 SEC CON SPECTRUM 0.1 2 CYCLE 600 SEC"
            in lines)
