"""One run interface for both solvers: a registry, one signature, one summary, and the thread
count of each run; a run directory that carries its own inputs."""

import os

import numpy as np
import pytest
import tomli_w

from hybridflume import _core
from hybridflume.case.schema import load_case, validate_case
from hybridflume.io.rundir import PADDLE_SERIES, RunSummary, load_run_case
from hybridflume.runs import RUNS, open_run

from conftest import dam_break_case, wave1_case


def _channel(tmax=1.0, **numerics):
    return {"solver": "wave_model", "numerics": {"tmax": tmax, **numerics},
            "domain": {"bathymetry": [[0.0, -0.4], [10.0, -0.4]], "x_max": 10.0},
            "wave_model": {"dx": 0.05, "sponge_width": 3.0,
                           "incident": {"type": "regular", "height": 0.05, "period": 1.5}},
            "gauges": [{"name": "wg", "kind": "elevation", "x": 2.0}]}


@pytest.mark.parametrize("data", [dam_break_case(n=10, tmax=0.05), _channel()],
                         ids=["sph", "wave_model"])
def test_both_solvers_run_through_one_interface(tmp_path, data):
    case = validate_case(data)
    sim = open_run(case, tmp_path / "run", threads=1)
    assert isinstance(sim, RUNS[case.solver])
    assert sim.time == 0.0
    summary = sim.run()
    assert isinstance(summary, RunSummary) and summary.solver == case.solver
    assert summary.steps > 0 and summary.ns_per_unit_step > 0 and summary.work_units > 0
    assert sim.time == pytest.approx(case.numerics.tmax, abs=1e-3)
    assert (tmp_path / "run" / "setup.json").exists()
    assert "steps" in summary.line() and summary.unit in summary.line()


def test_threads_from_the_case_the_command_line_or_the_affinity(tmp_path):
    case = validate_case(dam_break_case(n=10, tmax=0.01, threads=1))
    sim = open_run(case, tmp_path / "a")
    assert sim.threads == 1 and _core.max_threads() == 1
    sim = open_run(case, tmp_path / "b", threads=2)
    assert sim.threads == 2 and _core.max_threads() == 2
    sim = open_run(validate_case(dam_break_case(n=10, tmax=0.01)), tmp_path / "c")
    assert sim.threads == len(os.sched_getaffinity(0)) == _core.max_threads()


def test_threads_do_not_change_the_result(tmp_path):
    runs = []
    for threads in (1, 2):
        sim = open_run(validate_case(dam_break_case(n=10, tmax=0.02)), tmp_path / str(threads),
                       threads=threads)
        sim.run()
        a = sim.model.arrays()
        runs.append(a["x"])
    np.testing.assert_array_equal(*runs)


def test_a_paddle_series_travels_with_the_run_directory(tmp_path):
    t = np.linspace(0.0, 2.0, 41)
    series = tmp_path / "input" / "paddle.txt"
    series.parent.mkdir()
    np.savetxt(series, np.column_stack([t, 0.01 * np.sin(np.pi * t)]))
    data = wave1_case(dp=0.04, tmax=0.05)
    data["wavemaker"] = {"type": "series", "x": 0.0, "file": "paddle.txt"}
    data["damping"] = []
    (series.parent / "case.toml").write_text(tomli_w.dumps(data))
    run_dir = tmp_path / "run"
    open_run(load_case(series.parent / "case.toml"), run_dir).run()
    assert (run_dir / PADDLE_SERIES).read_text() == series.read_text()
    series.unlink()                                   # the run no longer needs the original
    case = load_run_case(run_dir)
    assert case.wavemaker.file == str((run_dir / PADDLE_SERIES).resolve())
    resumed = open_run(case, run_dir, resume=True)
    assert resumed.model.paddle.displacement(0.5) == pytest.approx(0.01, rel=1e-3)


def test_wave_model_checkpoints_every_n_steps_and_resumes_to_the_same_record(tmp_path):
    # A checkpoint after every output sample cost 8 ms each (issue 33: 26,000 in a 5-minute
    # run); now one at the first output after every output.checkpoint_every steps and at the
    # end. Stopped after 150 steps (one checkpoint, at >= 100) and resumed, the run writes the
    # same gauge record as an uninterrupted one: what followed the checkpoint is rewritten.
    import xarray as xr

    data = _channel(tmax=3.0)
    data["output"] = {"checkpoint_every": 100}
    whole = open_run(validate_case(data), tmp_path / "whole", threads=1)
    whole.run()
    log = (tmp_path / "whole" / "run.log").read_text()
    checkpoints = log.count(" INFO t = ")
    assert whole.steps // 100 <= checkpoints <= whole.steps // 100 + 1 < whole.counts[0]
    part = open_run(validate_case(data), tmp_path / "part", threads=1)
    part.run(max_steps=150)
    resumed = open_run(load_run_case(tmp_path / "part"), tmp_path / "part", resume=True,
                       threads=1)
    resumed.run()
    with xr.open_dataset(tmp_path / "whole" / "gauges.nc", decode_times=False) as a, \
            xr.open_dataset(tmp_path / "part" / "gauges.nc", decode_times=False) as b:
        assert a.sizes["time"] == b.sizes["time"]
        np.testing.assert_allclose(a["wg_eta"].values, b["wg_eta"].values, atol=1e-12)
    assert not (tmp_path / "whole" / "snapshots").exists()  # no particles, no folder


def test_overwrite_clears_every_output_of_the_earlier_run(tmp_path):
    data = _channel(tmax=0.5)
    data["wave_model"]["profile_interval"] = 0.1
    run_dir = tmp_path / "run"
    open_run(validate_case(data), run_dir, threads=1).run()
    (run_dir / "report.html").write_text("old")
    (run_dir / "analysis").mkdir()
    (run_dir / "analysis" / "summary.json").write_text("{}")
    assert (run_dir / "profiles.nc").exists()
    del data["wave_model"]["profile_interval"]
    open_run(validate_case(data), run_dir, overwrite=True, threads=1).run()
    assert not (run_dir / "profiles.nc").exists()
    assert not (run_dir / "report.html").exists() and not (run_dir / "analysis").exists()


def test_a_live_run_holds_its_directory(tmp_path):
    from hybridflume.io.rundir import RunDirBusy

    data = _channel(tmax=0.2)
    live = open_run(validate_case(data), tmp_path / "run", threads=1)
    live.hold_lock()  # as during run()
    with pytest.raises(RunDirBusy, match="in use by a live run"):
        open_run(validate_case(data), tmp_path / "run", overwrite=True, threads=1)
    live.run()  # releases it at the end
    open_run(validate_case(data), tmp_path / "run", overwrite=True, threads=1)


def test_run_to_end_finishes_a_killed_run_and_does_not_repeat_a_finished_one(tmp_path):
    # A study's runs span sessions: run_to_end continues the one killed after its checkpoint
    # (to the uninterrupted run's end) and, once finished, returns its summary without running.
    from hybridflume.runs import run_to_end

    data = _channel(tmax=3.0)
    data["output"] = {"checkpoint_every": 100}
    case = validate_case(data)
    open_run(case, tmp_path / "part", threads=1).run(max_steps=150)
    (tmp_path / "part" / "run_summary.json").unlink()  # killed: no summary written
    before = (tmp_path / "part" / "run.log").read_text()
    summary = run_to_end(case, tmp_path / "part", threads=1)
    assert (tmp_path / "part" / "run.log").read_text().startswith(before)  # continued
    whole = open_run(case, tmp_path / "whole", threads=1).run()
    assert summary["steps"] == whole.steps
    log = (tmp_path / "part" / "run.log").read_text()
    assert run_to_end(case, tmp_path / "part", threads=1) == summary
    assert (tmp_path / "part" / "run.log").read_text() == log
