"""A run killed halfway and resumed gives the same result as an uninterrupted run."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import tomli_w
import xarray as xr

from hybridflume.case.schema import validate_case
from hybridflume.io.checkpoint import load_checkpoint
from hybridflume.io.rundir import prepare_run_dir

from conftest import dam_break_case


def _case_file(tmp_path):
    data = dam_break_case(a=0.1, n=15, tmax=0.2)
    data["output"] = {"snapshot_interval": 0.02, "gauge_interval": 0.002,
                      "checkpoint_every": 200}
    data["gauges"] = [{"name": "toe", "kind": "elevation", "x": 0.15},
                      {"name": "wall", "kind": "force", "structure": "tank"},
                      {"name": "u", "kind": "velocity", "x": 0.1, "z": -0.19}]
    path = tmp_path / "case.toml"
    path.write_text(tomli_w.dumps(data))
    return path


def _cli(*args):
    return [sys.executable, "-m", "hybridflume", *map(str, args), "--quiet"]


def test_resume_after_kill_equals_uninterrupted_run(tmp_path):
    case = _case_file(tmp_path)
    whole, killed = tmp_path / "whole", tmp_path / "killed"
    subprocess.run(_cli("run", case, "-o", whole), check=True, capture_output=True)

    proc = subprocess.Popen(_cli("run", case, "-o", killed), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        ck = killed / "checkpoint.npz"
        if ck.exists() and load_checkpoint(killed)["nstep"] >= 400:
            break
        time.sleep(0.02)
    assert proc.poll() is None, "the run finished before it could be killed"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    at_kill = load_checkpoint(killed)
    assert at_kill["time"] < 0.2

    # What was written before the kill is readable.
    with xr.open_dataset(killed / "gauges.nc", decode_times=False) as partial:
        assert partial.sizes["time"] >= int(at_kill["gauge_record"])

    subprocess.run([sys.executable, "-m", "hybridflume", "run", "--resume", str(killed),
                    "--quiet"], check=True, capture_output=True)
    a, b = load_checkpoint(whole), load_checkpoint(killed)
    assert a["nstep"] == b["nstep"] and a["time"] == b["time"]
    for key in ("x", "z", "vx", "vz", "rho", "bxx", "bxz", "bzz", "id"):
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)
    with xr.open_dataset(whole / "gauges.nc", decode_times=False) as ga, \
            xr.open_dataset(killed / "gauges.nc", decode_times=False) as gb:
        assert ga.sizes["time"] == gb.sizes["time"]
        for name in ga.data_vars:
            np.testing.assert_array_equal(ga[name].values, gb[name].values, err_msg=name)
    assert sorted(os.listdir(whole / "snapshots")) == sorted(os.listdir(killed / "snapshots"))
    assert (whole / "particles.pvd").read_text() == (killed / "particles.pvd").read_text()
    assert "resumed at t" in (killed / "run.log").read_text()

    # Resuming a finished run only re-reads it; its summary keeps the cost of the whole run.
    cost = json.loads((whole / "run_summary.json").read_text())["ns_per_unit_step"]
    subprocess.run([sys.executable, "-m", "hybridflume", "run", "--resume", str(whole),
                    "--quiet"], check=True, capture_output=True)
    summary = json.loads((whole / "run_summary.json").read_text())
    assert summary["ns_per_unit_step"] == pytest.approx(cost, rel=0.05)


def _resume_message(run_dir):
    out = subprocess.run([sys.executable, "-m", "hybridflume", "run", "--resume", str(run_dir)],
                         capture_output=True, text=True)
    assert out.returncode == 2
    return " ".join((out.stdout + out.stderr).split())


def test_resume_of_a_folder_that_is_no_run_says_why(tmp_path):
    assert "is not a run directory" in _resume_message(tmp_path)


def test_resume_without_checkpoint_says_why(tmp_path):
    prepare_run_dir(validate_case(dam_break_case()), tmp_path)
    assert "no checkpoint to resume from" in _resume_message(tmp_path)


def test_run_in_pieces_equals_one_run(tmp_path):
    from hybridflume.sph.run import SPHRun

    data = dam_break_case(a=0.1, n=10, tmax=0.05)
    data["output"] = {"snapshot_interval": 0.05, "gauge_interval": 0.002}
    data["gauges"] = [{"name": "wall", "kind": "force", "structure": "tank"}]
    case = validate_case(data)
    SPHRun(case, tmp_path / "whole").run()
    pieces = SPHRun(case, tmp_path / "pieces")
    while pieces.model.time < 0.05:
        summary = pieces.run(max_steps=40)
    assert summary.steps == load_checkpoint(tmp_path / "whole")["nstep"]
    with xr.open_dataset(tmp_path / "whole" / "gauges.nc", decode_times=False) as a, \
            xr.open_dataset(tmp_path / "pieces" / "gauges.nc", decode_times=False) as b:
        assert a.sizes["time"] == b.sizes["time"] > 20
        np.testing.assert_array_equal(a["wall_fx"].values, b["wall_fx"].values)


def test_checkpoint_without_correction_matrix_loads_and_a_broken_one_says_why():
    from hybridflume.sph import SPHModel

    model = SPHModel(validate_case(dam_break_case(a=0.1, n=10, tmax=0.05)))
    model.advance_to(0.01)
    state = model.state()
    old = {k: v for k, v in state.items() if k not in ("bxx", "bxz", "bzz")}
    model.restore(old)  # as written before the gradient correction: B = I
    a = model.engine.arrays()
    assert np.all(a["bxx"] == 1.0) and np.all(a["bxz"] == 0.0) and np.all(a["bzz"] == 1.0)
    del state["vx"]
    with pytest.raises(ValueError, match=r"lacks the particle arrays \['vx'\]"):
        model.restore(state)
