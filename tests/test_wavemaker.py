"""Piston wavemaker and damping zones in SPH (seed appendix D sections 3.1-3.2)."""

from __future__ import annotations

import numpy as np
import pytest

from hybridflume import _core
from hybridflume.case.geometry import FLUID
from hybridflume.case.schema import CaseError, validate_case
from hybridflume.case.setup import resolve, resolve_setup
from hybridflume.sph import SPHModel
from hybridflume.sph.damping import damping_zones
from hybridflume.sph.model import make_params
from hybridflume.sph.wavemaker import make_paddle
from hybridflume.waves.dispersion import wavelength

from conftest import tank_case, wave1_case


def test_wavemaker_needs_its_wave_parameters():
    data = wave1_case()
    del data["wavemaker"]["period"]
    with pytest.raises(CaseError, match="wavemaker of type regular needs period"):
        validate_case(data)


def test_damping_length_defaults_to_one_wavelength_and_needs_a_wave_otherwise():
    data = wave1_case()
    data["damping"] = [{"x0": 11.0}]
    case = validate_case(data)
    zones = damping_zones(case, resolve_setup(case))
    assert zones[0][1] == pytest.approx(11.0 + wavelength(2.0, 0.66), rel=1e-12)
    del data["wavemaker"]
    with pytest.raises(CaseError, match=r"damping\[0\].length"):
        validate_case(data)


def test_piston_is_a_plate_of_kernel_thickness_with_the_bed_under_its_whole_stroke():
    case = validate_case(wave1_case(dp=0.04))
    setup, ps = resolve(case)
    piston = ps.body == 1
    columns = np.unique(np.round(ps.x[piston], 9))
    assert len(columns) == setup.boundary_layers
    first_fluid = ps.x[ps.type == FLUID].min()
    assert first_fluid - columns.max() == pytest.approx(0.04)
    assert 0.5 * (first_fluid + columns.max()) == pytest.approx(0.0)   # the face at x = 0
    assert ps.tag_names[-1] == "wavemaker"
    bed = (ps.body == 0) & (ps.x > -0.6) & (ps.x < 0.2)
    behind = np.concatenate([columns, columns - 0.08])   # the stroke reaches 0.083 m back
    rows_under = [np.sum(bed & (np.abs(ps.x - x) < 1e-9)) for x in behind]
    assert min(rows_under) >= setup.boundary_layers


def test_piston_too_close_to_the_end_wall_is_refused():
    data = wave1_case(dp=0.04)
    data["domain"]["x_min"] = -0.2
    data["domain"]["bathymetry"][0][0] = -0.2
    with pytest.raises(ValueError, match="wavemaker.x = 0.0: the piston moves back"):
        SPHModel(validate_case(data))


def test_piston_follows_the_paddle_displacement_exactly():
    model = SPHModel(validate_case(wave1_case(dp=0.04, tmax=1.0, ramp_time=0.0)))
    x0 = np.sort(model.arrays()["x"][model.particles.body == 1])
    model.advance_to(0.2)
    a = model.arrays()
    x = np.sort(a["x"][a["body"] == 1])
    e = float(make_paddle(model.case, model.setup).displacement(model.time))
    assert np.abs(x - x0 - e).max() < 1e-9
    assert e > 1e-3


def test_damping_factor_on_isolated_particles():
    """Particles far apart feel no pair forces: without gravity, one step multiplies their
    velocity by f = 1 - dt beta xi^2, xi = (x - x0)/(x1 - x0) clipped to [0, 1] (eq. 11)."""
    case = validate_case(tank_case(depth=0.3, length=2.0, dp=0.02))
    setup, ps = resolve(case)
    params = make_params(case, setup, ps)
    params.gz = 0.0
    x = np.array([0.1, 0.7, 1.0, 1.3, 1.9])
    n = len(x)
    arrays = {"x": x, "z": np.full(n, -0.1), "vx": np.full(n, 0.5, np.float32),
              "vz": np.full(n, -0.2, np.float32), "rho": np.full(n, 1000.0, np.float32),
              "id": np.arange(n, dtype=np.int32), "type": np.zeros(n, np.uint8),
              "body": np.zeros(n, np.int16), "tag": np.full(n, -1, np.int16)}
    engine = _core.Engine(params, arrays, nbodies=1, ntags=1)
    engine.add_damping(0.5, 1.5, 40.0, -1.0, 1.0)
    engine.add_damping(1.5, 1.8, 40.0, 0.0, 1.0)   # above these particles: no effect
    dt = engine.step()
    out = engine.arrays()
    order = np.argsort(out["id"])
    xi = np.clip((x + 0.5 * dt - 0.5) / 1.0, 0.0, 1.0)   # at the end-of-step position
    f = 1.0 - dt * 40.0 * xi**2
    np.testing.assert_allclose(out["vx"][order], 0.5 * f, rtol=1e-6)
    np.testing.assert_allclose(out["vz"][order], -0.2 * f, rtol=1e-6)
    assert f[0] == 1.0 and f[-1] < f[-2] < 1.0


def test_check_prints_the_wave_and_its_warnings(tmp_path):
    import tomli_w
    from typer.testing import CliRunner

    from hybridflume.cli import app

    data = wave1_case(dp=0.04)
    data["wavemaker"]["height"] = 0.6     # steeper than Miche allows on this depth
    path = tmp_path / "w.toml"
    path.write_text(tomli_w.dumps(data))
    result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code == 0, result.output
    text = " ".join(result.output.split())
    assert "L = 4.524 m" in text and "kd = 0.917" in text and "Ursell" in text
    assert "(Miche)" in text and "damping zone" in text and "paddle stroke" in text
    assert "SPH height loss" in text


def test_check_states_the_height_loss_measured_at_the_case_resolution():
    from hybridflume.case.schema import validate_case
    from hybridflume.sph.height_loss import expected_height_loss

    def row(**options):
        [(name, text)] = expected_height_loss(validate_case(wave1_case(**options)), 4.524)
        assert name == "SPH height loss"
        return " ".join(text.split())

    # WG3 at 7.1 m is 1.57 wavelengths from the paddle: 1 - 0.98^1.57 = 3 % at H/dp 3.75.
    text = row(dp=0.04)
    assert "1.6 L" in text and "about 3%" in text and "H/dp = 3.75" in text
    # 1 - 0.97^1.57 = 4.7 % at H/dp 7.5, rounded to 5 %.
    assert "H/dp = 7.5" in row(dp=0.02) and "about 5%" in row(dp=0.02)
    assert "H/dp = 7.5" in row(dp=0.0175)  # between two runs: the coarser one's loss
    # More neighbours lose less: 1 - 0.99^1.57 = 1.6 %; the coefh 1.2 row points to it.
    assert "coefh 1.5" in row(dp=0.02, coefh=1.5) and "about 2%" in row(dp=0.02, coefh=1.5)
    assert "with coefh = 1.5 it loses 1 %" in row(dp=0.0175)
    assert "with coefh = 1.5 it loses 0.3 % per wavelength (at H/dp = 10" in row(dp=0.015)
    assert "H/dp = 10" in row(dp=0.015, coefh=1.5) and "about 0%" in row(dp=0.015, coefh=1.5)
    assert "with coefh = 1.5 it loses 1.8 %" in row(dp=0.04)
    assert "H/dp = 3.75" in row(dp=0.04, coefh=1.5) and "about 3%" in row(dp=0.04, coefh=1.5)
    assert "not measured below H/dp = 3.75" in row(dp=0.05, coefh=1.5)
    assert "not measured at coefh 1.3" in row(dp=0.02, coefh=1.3)
    # 1 - 0.966^1.57 = 5 % at H/dp 10: the default loses more there than at 3.75.
    assert "H/dp = 10" in row(dp=0.015) and "about 5%" in row(dp=0.015)
    assert "H/dp = 10" in row(dp=0.01)
    assert "about 5%" in row(dp=0.04, pressure_gradient="standard")
    # The standard form loses more at coefh 1.5 (3.8 %): no pointer to it.
    assert "coefh = 1.5" not in row(dp=0.04, pressure_gradient="standard")
    text = row(dp=0.04, coefh=1.5, pressure_gradient="standard")
    assert "about 6%" in text
    assert "with coefh = 1.2 it loses 3.3 % per wavelength (at H/dp = 3.75, the default)" in text
    assert "not measured below H/dp = 3.75" in row(dp=0.05) and "refine dp" in row(dp=0.05)
    assert "coefh 1" in row(dp=0.04, coefh=1.0) and "use coefh >= 1.2" in row(dp=0.04, coefh=1.0)
    # A case that measures overtopping is not sent to the longer kernel, which runs up less.
    data = wave1_case(dp=0.015)
    data["gauges"].append({"name": "over", "kind": "overtopping", "x": 10.0})
    [(_, text)] = expected_height_loss(validate_case(data), 4.524)
    assert "H/dp = 10" in text and "coefh = 1.5" not in text


def test_check_states_the_irregular_hm0_deficit_measured_at_the_case_resolution():
    from hybridflume.case.schema import validate_case
    from hybridflume.sph.height_loss import expected_height_loss

    def row(hm0, dp, **numerics):
        data = wave1_case(dp=dp, **numerics)
        data["wavemaker"] = {"type": "irregular", "x": 0.0, "hm0": hm0, "tp": 2.0}
        [(_, text)] = expected_height_loss(validate_case(data), 4.524)
        return " ".join(text.split())

    assert "Hm0 about 9.1 % below" in row(0.15, 0.04) and "coefh 1.2" in row(0.15, 0.04)
    assert "Hm0/dp = 3.75" in row(0.15, 0.015)  # finer than measured: the finest measured
    assert "not measured below Hm0/dp = 3.75" in row(0.075, 0.04)
    assert "refine dp" in row(0.05, 0.04)
    assert "not measured" in row(0.15, 0.04, pressure_gradient="standard")
    # coefh 1.5 loses less of this sea at Hm0/dp 3.75 (7.0 %): the default's row points to it.
    assert ("with coefh = 1.5 Hm0 is 7 % below the linear target 1.3-1.6 peak wavelengths out "
            "(at Hm0/dp = 3.75, 18 % more run time)") in row(0.15, 0.04)
    text = row(0.15, 0.04, coefh=1.5)
    assert "Hm0 about 7 % below" in text and "coefh 1.5" in text
    assert "coefh = 1.2" not in text
    assert "Hm0/dp = 3.75" in row(0.15, 0.015, coefh=1.5)
    assert "not measured at coefh 1.3" in row(0.15, 0.04, coefh=1.3)


def test_series_paddle_file_is_found_relative_to_the_case(tmp_path):
    import tomli_w

    from hybridflume.case.schema import load_case

    t = np.linspace(0.0, 4.0, 81)
    np.savetxt(tmp_path / "paddle.txt", np.column_stack([t, 0.02 * np.sin(np.pi * t)]))
    data = wave1_case(dp=0.04, tmax=4.0)
    data["wavemaker"] = {"type": "series", "x": 0.0, "file": "paddle.txt"}
    data["damping"] = []
    (tmp_path / "case.toml").write_text(tomli_w.dumps(data))
    case = load_case(tmp_path / "case.toml")
    paddle = make_paddle(case, resolve_setup(case))
    assert paddle.displacement(0.5) == pytest.approx(0.02, rel=1e-3)
    data["wavemaker"]["file"] = "missing.txt"
    (tmp_path / "bad.toml").write_text(tomli_w.dumps(data))
    with pytest.raises(ValueError, match="wavemaker.file = .*missing.txt"):
        bad = load_case(tmp_path / "bad.toml")
        make_paddle(bad, resolve_setup(bad))
