"""`analyse`, `report` and `animate` on a small real SPH run directory (tests/conftest.py)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

from hybridflume.cli import app

runner = CliRunner()


def test_analyse_writes_summary_and_tables(small_run, tmp_path):
    out = tmp_path / "analysis"
    result = runner.invoke(app, ["analyse", str(small_run), "-o", str(out)])
    assert result.exit_code == 0, result.output
    s = json.loads((out / "summary.json").read_text())
    assert set(s["elevation"]) == {"wg1", "wg2", "wg3"}
    # Regular waves H = 0.13 m, T = 1.2 s at H/dp = 4.3: heights and phase close to Stokes.
    assert s["elevation"]["wg1"]["spectral_tp"] == pytest.approx(1.2, rel=0.1)
    assert s["taylor_vs_stokes2"]["wg1"]["correlation"] > 0.9
    assert s["reflection"]["method"] == "mansard_funke"
    assert 0.0 < s["reflection"]["Kr"] < 1.0
    over = s["overtopping"]["over"]
    assert over["mean_q_l_per_s_per_m"] > 0 and over["events"] >= 1
    assert over["eurotop"]["formula"].startswith("EurOtop (2018) eqs. 5.10-5.11")
    assert over["eurotop"]["band_90_l_per_s_per_m"][0] < over["eurotop"]["q_l_per_s_per_m"]
    with xr.open_dataset(small_run / "gauges.nc", decode_times=False) as ds:
        t, v = ds["time"].values, ds["over_volume"].values
    # What crossed the crest stays in the dry basin behind it: the volume never falls.
    assert np.all(np.diff(v) >= 0) and v[-1] > 0
    window = s["window"]
    gained = np.interp(window[1], t, v) - np.interp(window[0], t, v)
    assert over["mean_q_l_per_s_per_m"] == pytest.approx(1e3 * gained / (window[1] - window[0]))
    # The water that overtops runs over the whole crest: the waterline reaches the crest,
    # read dp/2 above it (on the points next to the surface).
    runup = s["runup"]["runup"]
    assert runup["max_m"] == pytest.approx(0.0 + 0.5 * 0.03, abs=1e-6)
    assert runup["events"] >= 1 and runup["ru2_m"] <= runup["max_m"]
    assert runup["eurotop"]["formula"].startswith("EurOtop (2018) eqs. 5.1-5.2")
    waves = (out / "waves.csv").read_text().splitlines()
    assert len(waves) == 4 and waves[0].startswith("gauge")
    assert (out / "spectra.csv").exists() and (out / "overtopping_over.csv").exists()


def test_analyse_subcommand_options(small_run, tmp_path):
    result = runner.invoke(app, ["analyse", "reflection", str(small_run), "--gauges", "wg1,wg3",
                                 "-o", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert "goda_suzuki" in result.output
    assert json.loads((tmp_path / "summary.json").read_text())["reflection"]["gauges"] == \
        ["wg1", "wg3"]
    result = runner.invoke(app, ["analyse", "reflection", str(small_run), "--gauges", "nope"])
    assert result.exit_code == 2 and "choose from" in result.output


def _chromium():
    return shutil.which("chromium") or shutil.which("chromium-browser")


def test_report_opens_in_headless_chromium_with_every_figure(small_run, tmp_path):
    html = tmp_path / "report.html"
    result = runner.invoke(app, ["report", str(small_run), "-o", str(html)])
    assert result.exit_code == 0, result.output
    text = html.read_text()
    assert "http://" not in text and "https://" not in text   # self-contained
    figures = text.count("<img ")
    assert figures >= 11 and "<h2>Run-up</h2>" in text
    browser = _chromium()
    if browser is None:
        if os.environ.get("HYBRIDFLUME_REQUIRE_CHROMIUM"):
            pytest.fail("chromium is not installed but HYBRIDFLUME_REQUIRE_CHROMIUM is set")
        pytest.skip("Debian's chromium is not installed (.ci/run installs it)")
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", "--v=0"]
    shot = tmp_path / "report.png"
    run = subprocess.run([browser, *flags, "--window-size=1200,4000", f"--screenshot={shot}",
                          html.as_uri()], capture_output=True, text=True, timeout=120)
    assert shot.exists() and shot.stat().st_size > 20_000, run.stderr[-2000:]
    console = [line for line in run.stderr.splitlines() if "CONSOLE" in line]
    assert console == [], console
    dom = subprocess.run([browser, *flags, "--dump-dom", html.as_uri()], capture_output=True,
                         text=True, timeout=120)
    assert f'data-figures-loaded="{figures}/{figures}"' in dom.stdout


def test_animation_of_the_snapshots(small_run, tmp_path):
    from PIL import Image

    out = tmp_path / "movie.gif"
    result = runner.invoke(app, ["animate", str(small_run), "--field", "pressure", "-o",
                                 str(out)])
    assert result.exit_code == 0, result.output
    with Image.open(out) as gif:
        frames = gif.n_frames
    snapshots = len(list((small_run / "snapshots").glob("*.vtp")))
    assert frames == snapshots >= 10


def test_target_wave_of_an_irregular_wavemaker():
    from hybridflume.case.schema import validate_case
    from hybridflume.case.setup import resolve_setup
    from hybridflume.report.figures import theory
    from hybridflume.sph.wavemaker import make_paddle
    from hybridflume.waves.bound import bound_long_wave

    from conftest import wave1_case

    data = wave1_case()
    data["wavemaker"] = {"type": "irregular", "x": 0.0, "hm0": 0.1, "tp": 2.0, "components": 32,
                         "seed": 3, "order": 2, "ramp_time": 2.0}
    case = validate_case(data)
    setup = resolve_setup(case)
    paddle = make_paddle(case, setup)
    eta, label = theory(case, setup)
    assert label == "linear components + bound long wave"
    t = np.linspace(4.0, 30.0, 500)
    c = paddle.components
    expected = c.eta(t) + bound_long_wave(c, 0.66, t)
    np.testing.assert_allclose(eta(0.0, t), expected, atol=1e-12)


def test_the_report_shows_the_recorded_body_motion_not_a_rebuilt_signal(small_run, tmp_path):
    """The piston's displacement and velocity are recorded with every gauge sample; the
    report plots that record. A run whose recorded motion differs from the paddle's signal
    (a paddle corrected in the loop) shows the recorded one."""
    import netCDF4

    from hybridflume.case.setup import load_run_setup
    from hybridflume.io.rundir import load_run_case
    from hybridflume.report.figures import body_motion, moving_bodies
    from hybridflume.sph.wavemaker import make_paddle

    case = load_run_case(small_run)
    paddle = make_paddle(case, load_run_setup(small_run, case))
    with xr.open_dataset(small_run / "gauges.nc", decode_times=False) as ds:
        t, dx = ds["time"].values, ds["wavemaker_dx"].values
        assert ds["wavemaker_dx"].attrs["body"] == "wavemaker"
    # As prescribed, the record is the paddle's path (to the float32 step of the velocity).
    np.testing.assert_allclose(dx, paddle.displacement(t), atol=1e-6)
    steered = tmp_path / "steered"
    shutil.copytree(small_run, steered)
    with netCDF4.Dataset(steered / "gauges.nc", "a") as nc:
        nc["wavemaker_dx"][:] = 0.5 * dx + 0.01 * np.sin(3.0 * t)
    with xr.open_dataset(steered / "gauges.nc", decode_times=False) as ds:
        gauges = ds.load()
    assert moving_bodies(gauges) == ["wavemaker"]
    line = body_motion(gauges, ["wavemaker"]).axes[0].lines[0]
    np.testing.assert_allclose(line.get_ydata(), 0.5 * dx + 0.01 * np.sin(3.0 * t))
    result = runner.invoke(app, ["report", str(steered)])
    assert result.exit_code == 0, result.output
    assert "<h2>Moving bodies</h2>" in (steered / "report.html").read_text()
