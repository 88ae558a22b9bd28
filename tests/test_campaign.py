"""Campaigns (`hybridflume sweep`): the campaign file, and members on a Dask LocalCluster giving
what the same members give run one by one, surviving a killed worker, never run twice."""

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
from typer.testing import CliRunner

from hybridflume.analysis.run_analysis import analyse_run
from hybridflume.campaign.results import MissingResult, collected
from hybridflume.campaign.spec import load_campaign, set_dotted
from hybridflume.campaign.sweep import RESULT, member_dir, member_threads
from hybridflume.case.schema import CaseError
from hybridflume.cli import app
from hybridflume.runs import run_to_end

runner = CliRunner()


def channel_case(tmax=12.0, checkpoint_every=2000):
    """A 12 m wave-model channel (240 cells, 2 layers): a member of a fraction of a second."""
    return {
        "title": "tiny channel", "solver": "wave_model",
        "numerics": {"tmax": tmax},
        "output": {"checkpoint_every": checkpoint_every},
        "domain": {"bathymetry": [[0.0, -0.4], [12.0, -0.4]], "x_max": 12.0},
        "wave_model": {"dx": 0.05, "layers": 2, "sponge_width": 4.0, "output_interval": 0.05,
                       "profile_interval": 100.0,
                       "incident": {"type": "regular", "height": 0.04, "period": 1.5,
                                    "ramp_time": 1.5}},
        "gauges": [{"name": "wg1", "kind": "elevation", "x": 3.0},
                   {"name": "wg2", "kind": "elevation", "x": 3.4}],
    }


def write_campaign(folder, case, **campaign):
    (folder / "base.toml").write_text(tomli_w.dumps(case))
    path = folder / "campaign.toml"
    path.write_text(tomli_w.dumps({"case": "base.toml", **campaign}))
    return path


# Four members and one whose height the case schema refuses.
FOUR = {"vary": {"wave_model.incident.height": [0.03, 0.04, -0.02],
                 "wave_model.incident.period": {"linspace": [1.2, 1.5, 2]}},
        "collect": {"hm0": "elevation.wg1.spectral_hm0", "kr": "reflection.Kr"}}


def one_by_one(members, folder):
    """Each member run and analysed in this process, as `run` and `analyse` would."""
    out = {}
    for m in members:
        run_to_end(m.case, folder / m.key, threads=1)
        summary = analyse_run(folder / m.key).summary
        out[m.index] = {"hm0": collected(summary, "elevation.wg1.spectral_hm0"),
                        "kr": collected(summary, "reflection.Kr")}
    return out


def test_the_product_ranges_zipped_groups_and_keys_by_name(tmp_path):
    case = channel_case()
    path = write_campaign(tmp_path, case, vary={"wave_model.incident.seed": {"range": [1, 4]},
                                                "gauges.wg2.x": [3.4, 3.6]},
                          vary_together=[{"wave_model.incident.height": [0.03, 0.04],
                                          "wave_model.incident.period": [1.2, 1.6]}])
    campaign, members = load_campaign(path)
    combinations = [tuple(m.parameters.values()) for m in members]
    keys = [k for factor in campaign.factors() for k in factor]
    assert set(keys) == set(members[0].parameters)
    seeds = [c[keys.index("wave_model.incident.seed")] for c in combinations]
    heights = [c[keys.index("wave_model.incident.height")] for c in combinations]
    periods = [c[keys.index("wave_model.incident.period")] for c in combinations]
    assert len(set(combinations)) == len(members) == 3 * 2 * 2
    assert sorted(set(seeds)) == [1, 2, 3]
    assert set(zip(heights, periods, strict=True)) == {(0.03, 1.2), (0.04, 1.6)}
    slowest = [m.parameters[keys[0]] for m in members]  # the first factor: in blocks
    assert slowest == sorted(slowest, key=slowest.index)
    last = members[-1]
    assert last.case.gauges[1].x == 3.6 and last.case.wave_model.incident.period == 1.6
    assert last.case.wave_model.incident.seed == 3
    assert campaign.ensemble_key() == "wave_model.incident.seed"
    assert len({m.key for m in members}) == len(members)
    assert load_campaign(path)[1][5].key == members[5].key  # stable across loads


@pytest.mark.parametrize("campaign, message", [
    ({"vary_together": [{"wave_model.incident.height": [0.03, 0.04],
                         "wave_model.incident.period": [1.2]}]}, "differ in length"),
    ({"vary": {"numerics.tmax": {"range": [5, 5]}}}, "the range is empty"),
    ({"vary": {"numerics.tmax": {"linspace": [1, 2]}}}, "linspace = [start, stop, num]"),
    ({"vary": {"numerics.tmax": [1.0, 2.0]}, "ensemble": "numerics.dp"}, "not a varied key"),
    ({"collect": {"F1/10": "forces.f.max"}}, "letters, digits and _"),
    ({"analysis": {"begin": 2.0}}, "analysis.begin: no such option"),
    ({"vary": {"gauges.wg7.x": [1.0]}}, "has no element 'wg7'"),
    ({"vary": {"numerics.tmax": [1.0, 1.0]}}, "are the same case"),
    ({"vary": {"numerics.tmax": [1.0]}, "cases": "x"},
     "cases = 'x': Extra inputs are not permitted; fix: remove it or correct its spelling; "
     "allowed here: case, ensemble, vary, vary_together, analysis, collect"),
])
def test_an_invalid_campaign_is_refused_naming_the_field(tmp_path, campaign, message):
    path = write_campaign(tmp_path, channel_case(), **campaign)
    with pytest.raises(CaseError) as err:
        load_campaign(path)
    assert message in str(err.value)


def test_set_dotted_by_index_and_name_and_a_collected_path_that_is_missing():
    data = {"gauges": [{"name": "a", "x": 1.0}, {"name": "b", "x": 2.0}]}
    set_dotted(data, "gauges.1.x", 5.0)
    set_dotted(data, "gauges.a.x", 4.0)
    set_dotted(data, "numerics.dp", 0.01)
    assert data == {"gauges": [{"name": "a", "x": 4.0}, {"name": "b", "x": 5.0}],
                    "numerics": {"dp": 0.01}}
    with pytest.raises(MissingResult, match=r"elevation has no 'wg9'; there: \['wg1'\]"):
        collected({"elevation": {"wg1": {"hm0": 0.1}}}, "elevation.wg9.hm0")
    assert np.isnan(collected({"reflection": {"Kr": None}}, "reflection.Kr"))
    with pytest.raises(MissingResult, match=r"is a table, not a number; go on with one of "
                       r"\['Kr', 'method'\]"):
        collected({"reflection": {"Kr": 0.1, "method": "x"}}, "reflection")
    assert collected({"band": [1.0, 2.0]}, "band.1") == 2.0


@pytest.mark.slow(seconds=12)
def test_members_on_two_workers_equal_the_members_one_by_one_and_never_rerun(tmp_path):
    path = write_campaign(tmp_path, channel_case(), **FOUR)
    _, members = load_campaign(path)
    valid = [m for m in members if m.case is not None]
    out = tmp_path / "sweep"
    listed = runner.invoke(app, ["sweep", str(path), "-o", str(out), "--list"])
    assert listed.exit_code == 0, listed.output
    assert "4 to run" in listed.output and "2 invalid" in listed.output
    assert all(m.key in listed.output for m in members), listed.output
    assert not out.exists()
    result = runner.invoke(app, ["sweep", str(path), "-o", str(out), "--workers", "2",
                                 "--quiet"])
    # The invalid members are reported with the schema's message; the others all ran.
    assert result.exit_code == 1, result.output
    assert "4 to run" in result.output and "2 invalid" in result.output
    assert "member 4 (wave_model.incident.height = -0.02, wave_model.incident.period = 1.2) " \
        "is invalid: wave_model.incident.height = -0.02: Input should be greater than 0" in \
        " ".join(result.output.split())
    table = xr.load_dataset(out / "results.nc")
    assert [str(s) for s in table["status"].values] == ["done"] * 4 + ["invalid"] * 2
    assert np.isnan(table["hm0"].values[4:]).all()
    alone = one_by_one(valid, tmp_path / "alone")
    for m in valid:
        for name in ("hm0", "kr"):
            assert float(table[name].values[m.index]) == pytest.approx(
                alone[m.index][name], rel=1e-12), (m.label, name)
    records = [json.loads((member_dir(out, m) / RESULT).read_text()) for m in valid]
    assert {r["host"] for r in records} == {os.uname().nodename}
    # Two members at once on this machine's cores (one under the suite's pinning, or two).
    assert {r["run"]["details"]["threads"] for r in records} == {1}
    assert "data-figures-loaded" in (out / "report.html").read_text()
    stamps = {m.key: (member_dir(out, m) / RESULT).stat().st_mtime_ns for m in valid}
    again = runner.invoke(app, ["sweep", str(path), "-o", str(out), "--quiet"])
    assert "4 done" in again.output and "0 to run" in again.output, again.output
    assert stamps == {m.key: (member_dir(out, m) / RESULT).stat().st_mtime_ns for m in valid}
    assert xr.load_dataset(out / "results.nc").equals(table)


@pytest.mark.slow(seconds=12)
def test_a_killed_worker_leaves_its_member_to_be_resumed_with_the_same_result(tmp_path):
    # Each member ~2 s on one core, a checkpoint every 300 steps (about 3 s of waves).
    path = write_campaign(tmp_path, channel_case(tmax=120.0, checkpoint_every=300),
                          vary={"wave_model.incident.height": [0.03, 0.04]},
                          collect={"hm0": "elevation.wg1.spectral_hm0",
                                   "kr": "reflection.Kr"})
    _, members = load_campaign(path)
    out = tmp_path / "sweep"
    sweep = subprocess.Popen([sys.executable, "-m", "hybridflume", "sweep", str(path), "-o",
                              str(out), "--workers", "2", "--quiet"],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    killed = None
    deadline = time.monotonic() + 120
    while killed is None and time.monotonic() < deadline and sweep.poll() is None:
        for m in members:
            run = member_dir(out, m) / "run"
            if (run / "checkpoint.npz").exists() and not (run / "run_summary.json").exists():
                pid = int((run / "run.lock").read_text().split()[1])
                os.kill(pid, signal.SIGKILL)
                killed = m
                break
        time.sleep(0.05)
    output, _ = sweep.communicate(timeout=300)
    assert killed is not None, "no member was caught mid-run: " + output
    assert sweep.returncode == 0, output
    log = (member_dir(out, killed) / "run" / "run.log").read_text()
    assert "resumed at t =" in log
    table = xr.load_dataset(out / "results.nc")
    alone = one_by_one([killed], tmp_path / "alone")[killed.index]
    for name in ("hm0", "kr"):
        assert float(table[name].values[killed.index]) == pytest.approx(alone[name], rel=1e-12)


class FakeClient:
    """What member_threads asks of a Dask client: workers by address, and their cores."""

    def __init__(self, workers):  # address -> (host, nthreads, cores)
        self.workers = workers

    def scheduler_info(self, n_workers):
        return {"workers": {a: {"host": h, "nthreads": n} for a, (h, n, _) in
                            self.workers.items()}}

    def run(self, function):
        return {a: c for a, (_, _, c) in self.workers.items()}


def test_members_get_their_host_s_cores_over_the_members_it_runs_at_once():
    two_by_one = {"a1": ("a", 1, 8), "a2": ("a", 1, 8)}
    assert member_threads(FakeClient(two_by_one)) == 4
    assert member_threads(FakeClient({**two_by_one, "b1": ("b", 3, 6)})) == 2
    assert member_threads(FakeClient({"c1": ("c", 4, 2)})) == 1


def test_a_member_that_fails_keeps_its_error_and_is_rerun_only_when_asked(tmp_path):
    from hybridflume.campaign.sweep import plan, prepare, run_member

    path = write_campaign(tmp_path, channel_case(),
                          vary={"wave_model.incident.height": [0.03]},
                          analysis={"reflection_gauges": ["wg1", "nowhere"]})
    campaign, members = load_campaign(path)
    out = tmp_path / "sweep"
    assert [m.index for m in plan(campaign, members, out).to_run] == [0]
    prepare(members, out)
    record = run_member(members[0].case, str(member_dir(out, members[0])), 1,
                        campaign.analysis)
    assert record["status"] == "failed" and "nowhere" in record["error"], record
    assert plan(campaign, members, out).to_run == []
    assert plan(campaign, members, out).records[0]["error"] == record["error"]
    assert [m.index for m in plan(campaign, members, out, retry_failed=True).to_run] == [0]


def test_the_report_gives_each_result_s_ensemble_mean_and_90_percent_band(tmp_path):
    from hybridflume.campaign.report import groups, spread, write_campaign_report
    from hybridflume.campaign.results import results_table

    path = write_campaign(tmp_path, channel_case(),
                          vary={"wave_model.incident.height": [0.03, 0.04],
                                "wave_model.incident.seed": {"range": [1, 6]}},
                          collect={"hm0": "elevation.wg1.spectral_hm0"})
    campaign, members = load_campaign(path)
    rng = np.random.default_rng(3)
    values = {m.index: m.parameters["wave_model.incident.height"] * (1.4 + 0.1 * rng.normal())
              for m in members}
    records = {i: {"status": "done", "wall_seconds": 1.0,
                   "summary": {"elevation": {"wg1": {"spectral_hm0": v}}}}
               for i, v in values.items()}
    table, problems = results_table(campaign, members, records)
    assert problems == []
    others, by_group = groups(campaign, table)
    assert others == ["wave_model.incident.height"] and sorted(by_group) == [(0.03,), (0.04,)]
    for (height,), rows in by_group.items():
        seeds = [v for m, v in zip(members, values.values(), strict=True)
                 if m.parameters["wave_model.incident.height"] == height]
        s = spread(table["hm0"].values[rows])
        assert s["n"] == 5 and s["mean"] == pytest.approx(np.mean(seeds), rel=1e-12)
        assert (s["p05"], s["p95"]) == pytest.approx(np.percentile(seeds, [5, 95]))
    page = write_campaign_report(campaign, table, tmp_path).read_text()
    assert page.count('alt="spread of hm0"') == 1
    mean = spread(table["hm0"].values[by_group[(0.04,)]])["mean"]
    assert f"<td>{mean:.4g}</td>" in page
    missing, problems = results_table(campaign.model_copy(update={
        "collect": {"hm0": "elevation.wg9.spectral_hm0"}}), members, records)
    assert np.isnan(missing["hm0"].values).all()
    assert problems == ["collect.hm0: elevation.wg9.spectral_hm0: elevation has no 'wg9'; "
                        "there: ['wg1']"]
