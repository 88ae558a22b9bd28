"""The command line: init writes a case, check reports it, run writes a run, bad input exits 2."""

import tomllib
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hybridflume.cli import TEMPLATES, app

runner = CliRunner()


def test_init_check_run(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["init", "flume"])
    assert result.exit_code == 0 and (tmp_path / "flume.toml").exists()
    result = runner.invoke(app, ["check", "flume.toml"])
    assert result.exit_code == 0
    for word in ("fluid particles", "boundary particles", "c0", "estimated dt",
                 "estimated run time"):
        assert word in result.output
    # A short run of the same case.
    data = tomllib.loads((tmp_path / "flume.toml").read_text())
    text = (tmp_path / "flume.toml").read_text().replace(
        f"tmax = {data['numerics']['tmax']}", "tmax = 0.01")
    (tmp_path / "short.toml").write_text(text)
    result = runner.invoke(app, ["run", "short.toml", "-o", "out", "--quiet"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "out" / "gauges.nc").exists()
    assert "ns per particle-step" in result.output


def _shortened(data: dict) -> dict:
    """The template's case run for a moment: enough gauge samples to analyse, two snapshots
    (SPH) or profiles (wave model) to animate."""
    tmax = 2.0 if data.get("solver") == "wave_model" else 0.04
    data["numerics"]["tmax"] = tmax
    data.setdefault("output", {}).update(gauge_interval=tmax / 10, snapshot_interval=tmax / 2)
    if data.get("solver") == "wave_model":
        data["wave_model"].update(output_interval=tmax / 10, profile_interval=tmax / 2)
    return data


def _force_gauges_read_their_structure(run_dir: Path) -> None:
    """A force gauge on a dike or wall with still water at its seaward foot reads, in its first
    sample (the still state), that water's thrust rho g h^2 / 2: it sums the solid it names
    (a gauge summing the tank would add the walls' and the bed's loads)."""
    import xarray as xr

    from hybridflume.case.setup import load_run_setup
    from hybridflume.io.rundir import load_run_case

    case = load_run_case(run_dir)
    setup = load_run_setup(run_dir, case)
    structures = {s.name: s for s in case.structures}
    with xr.open_dataset(run_dir / "gauges.nc", decode_times=False) as ds:
        for g in case.gauges:
            s = structures.get(g.structure)
            if (g.kind != "force" or s is None or s.kind not in ("dike", "vertical_wall")
                    or case.domain.water_region is not None):
                continue
            foot = s.toe_x if s.kind == "dike" else s.x
            h = setup.still_water_level - float(setup.bed(foot))
            thrust = case.numerics.rho0 * case.numerics.gravity * h**2 / 2
            # DBC's wall stands up to dp/2 beyond its outer particles: the thrust of a depth
            # up to h + dp/2 (the hybrid's dike, h/dp = 7: +8 %; the dike flume's, h/dp = 28).
            margin = (1 + 0.5 * case.numerics.dp / h) ** 2 - 1 + 0.02
            assert float(ds[f"{g.name}_fx"][0]) == pytest.approx(thrust, rel=margin), g.name


@pytest.mark.parametrize("name", TEMPLATES)
def test_the_readme_commands_work_on_every_template(name, tmp_path, monkeypatch):
    """README "Using it", command by command, on each template run for a moment."""
    import tomli_w
    import xarray as xr

    from hybridflume.io.rundir import results_dir

    monkeypatch.chdir(tmp_path)

    def ok(*args):
        result = runner.invoke(app, list(args))
        assert result.exit_code == 0, f"{' '.join(args)}: {result.output}"
        return " ".join(result.output.split())

    ok("init", name, "--template", name)
    assert "estimated memory" in ok("check", f"{name}.toml")
    data = _shortened(tomllib.loads((tmp_path / f"{name}.toml").read_text()))
    (tmp_path / "short.toml").write_text(tomli_w.dumps(data))
    ok("run", "short.toml", "-o", "runs/a", "--threads", "1", "--quiet")
    ok("run", "--resume", "runs/a", "--quiet")
    ok("analyse", "runs/a")
    assert (tmp_path / "runs/a/analysis/summary.json").exists()
    with xr.open_dataset(results_dir(tmp_path / "runs/a") / "gauges.nc",
                         decode_times=False) as ds:       # a hybrid's analysis reads SPH's
        elevation = [n.removesuffix("_eta") for n in ds.data_vars if n.endswith("_eta")]
    if len(elevation) >= 2:
        ok("analyse", "reflection", "runs/a", "--gauges", ",".join(elevation[:3]))
    _force_gauges_read_their_structure(results_dir(tmp_path / "runs/a"))
    ok("report", "runs/a")
    assert (tmp_path / "runs/a/report.html").stat().st_size > 10_000
    movie = ok("animate", "runs/a", "--field", "pressure")
    assert "wrote" in movie and Path(movie.split("wrote ")[-1]).stat().st_size > 1000
    if data.get("solver") == "wave_model":
        ok("export-swash", f"{name}.toml", "swash")
        assert any((tmp_path / "swash").iterdir())


def test_hybrid_template_checks_its_cost_split_and_runs_both_parts(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    runner.invoke(app, ["init", "hy", "--template", "dike_foreshore_hybrid"])
    result = runner.invoke(app, ["check", "hy.toml"])
    assert result.exit_code == 0, result.output
    for words in ("coupling", "wave model", "all-SPH instead", "times cheaper"):
        assert words in result.output
    text = (tmp_path / "hy.toml").read_text().replace("tmax = 60.0", "tmax = 0.02")
    (tmp_path / "short.toml").write_text(text)
    result = runner.invoke(app, ["run", "short.toml", "-o", "out", "--quiet"])
    assert result.exit_code == 0, result.output
    assert "of the wall time the wave model" in result.output
    for part in ("wave_model", "sph"):
        assert (tmp_path / "out" / part / "gauges.nc").exists()
    assert (tmp_path / "out" / "wave_model" / "kinematics.nc").exists()


def test_invalid_case_exits_2_with_the_field(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[numerics]\ndp = 0\ntmax = 1\n[domain]\nbathymetry = [[0, -1], [2, -1]]\n"
                   "x_max = 2\n")
    result = runner.invoke(app, ["check", str(bad)])
    assert result.exit_code == 2
    assert "numerics.dp = 0" in result.output


def test_init_refuses_to_overwrite(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "x.toml").write_text("keep")
    result = runner.invoke(app, ["init", "x"])
    assert result.exit_code == 2 and (tmp_path / "x.toml").read_text() == "keep"


def short_dam_break(tmp_path, monkeypatch) -> str:
    """db.toml in tmp_path (the working folder): the dam_break template run for 2 ms."""
    monkeypatch.chdir(tmp_path)
    runner.invoke(app, ["init", "db", "--template", "dam_break"])
    text = (tmp_path / "db.toml").read_text().replace("tmax = 0.3", "tmax = 0.002")
    (tmp_path / "db.toml").write_text(text)
    return text


def test_run_refuses_to_overwrite_results_unless_asked(tmp_path, monkeypatch):
    short_dam_break(tmp_path, monkeypatch)
    assert runner.invoke(app, ["run", "db.toml", "-o", "r", "--quiet"]).exit_code == 0
    again = runner.invoke(app, ["run", "db.toml", "-o", "r", "--quiet"])
    assert again.exit_code == 2 and "--overwrite" in again.output
    replaced = runner.invoke(app, ["run", "db.toml", "-o", "r", "--quiet", "--overwrite"])
    assert replaced.exit_code == 0


def test_wave_model_case_runs_into_a_run_directory(tmp_path, monkeypatch):
    import xarray as xr

    monkeypatch.chdir(tmp_path)
    runner.invoke(app, ["init", "wc", "--template", "wave_channel"])
    text = (tmp_path / "wc.toml").read_text().replace("tmax = 40.0", "tmax = 2.0")
    (tmp_path / "wc.toml").write_text(text)
    result = runner.invoke(app, ["run", "wc.toml", "-o", "wm"])
    assert result.exit_code == 0, result.output
    with xr.open_dataset(tmp_path / "wm" / "gauges.nc", decode_times=False) as ds:
        assert {"wg6_0_eta", "u6_5_u", "u6_5_u_k1", "u6_5_u_k2", "u6_5_w_0", "u6_5_w_2"} \
            <= set(ds.data_vars)
        assert np.all(ds["u6_5_w_2"].values == 0.0)    # w at the flat bed
        assert float(ds["time"][-1]) == pytest.approx(2.0, abs=0.01)
    assert "cell-layer-steps/s" in (tmp_path / "wm" / "run.log").read_text()
    with xr.open_dataset(tmp_path / "wm" / "profiles.nc", decode_times=False) as prof:
        assert prof["eta"].shape == (3, 1400)            # t = 0, 1, 2 s
        np.testing.assert_allclose(prof["time"], [0.0, 1.0, 2.0], atol=1e-9)


def test_wave_model_needs_water_at_the_generating_boundary(tmp_path):
    bad = tmp_path / "dry.toml"
    bad.write_text('solver = "wave_model"\n[numerics]\ntmax = 1\n[domain]\n'
                   "bathymetry = [[0, 0.1], [10, -0.5]]\nx_max = 10\nz_top = 0.5\n"
                   "[wave_model]\ndx = 0.1\n")
    result = runner.invoke(app, ["check", str(bad)])
    assert result.exit_code == 2
    assert "generating boundary needs water" in " ".join(result.output.split())


def test_wave_model_resume_equals_an_uninterrupted_run(tmp_path, monkeypatch):
    import xarray as xr

    from hybridflume.case.schema import load_case
    from hybridflume.waves2dv.run import WaveModelRun

    monkeypatch.chdir(tmp_path)
    runner.invoke(app, ["init", "wc", "--template", "wave_channel"])
    text = (tmp_path / "wc.toml").read_text().replace("tmax = 40.0", "tmax = 3.0")
    (tmp_path / "wc.toml").write_text(text)
    case = load_case(tmp_path / "wc.toml")
    WaveModelRun(case, tmp_path / "whole").run()
    WaveModelRun(case, tmp_path / "cut").run(t_stop=1.3)      # as if killed after 1.3 s
    result = runner.invoke(app, ["run", "--resume", str(tmp_path / "cut")])
    assert result.exit_code == 0, result.output
    for name in ("gauges.nc", "profiles.nc"):
        with xr.open_dataset(tmp_path / "whole" / name, decode_times=False) as a, \
                xr.open_dataset(tmp_path / "cut" / name, decode_times=False) as b:
            assert a.sizes == b.sizes
            for var in a.data_vars:
                np.testing.assert_array_equal(a[var].values, b[var].values, err_msg=var)


def test_resume_refuses_a_case_that_is_not_the_runs(tmp_path, monkeypatch):
    text = short_dam_break(tmp_path, monkeypatch)
    assert runner.invoke(app, ["run", "db.toml", "-o", "out", "--quiet"]).exit_code == 0
    (tmp_path / "other.toml").write_text(text.replace("tmax = 0.002", "tmax = 0.004"))
    result = runner.invoke(app, ["run", "other.toml", "--resume", "out", "--quiet"])
    assert result.exit_code == 2 and "differs from the case the run was started with" in \
        result.output.replace("\n", " ")
    assert runner.invoke(app, ["run", "db.toml", "--resume", "out", "--quiet"]).exit_code == 0
