"""The hybrid model's joint (`coupling.hybrid`, `coupling.piston`): one case split into the
wave model's and SPH's, with the same bed at the joint, and the piston driven by a record."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from hybridflume.case.schema import CaseError, validate_case
from hybridflume.case.setup import piston_face, resolve_setup
from hybridflume.coupling.hybrid import layout, parts
from hybridflume.coupling.piston import RecordPaddle
from hybridflume.coupling.records import LayeredRecord
from hybridflume.waves.dispersion import wavelength

# Seed appendix A Case 1 (H = 0.1 m, T = 1.6 s, d = 0.8 m) behind a foreshore ramp.
BED = [[0.0, -0.8], [6.0, -0.8], [14.0, -0.6], [20.0, -0.6]]


def hybrid(method="source", **coupling):
    return {"solver": "hybrid", "numerics": {"dp": 0.05, "tmax": 4.0},
            "domain": {"bathymetry": BED, "x_max": 20.0},
            "wave_model": {"dx": 0.05, "layers": 3,
                           "incident": {"type": "regular", "height": 0.1, "period": 1.6}},
            "coupling": {"x": 10.3, "method": method, **coupling},
            "structures": [{"name": "wall", "kind": "vertical_wall", "x": 19.0,
                            "thickness": 0.5, "crest": 0.4}],
            "gauges": [{"name": "off", "kind": "elevation", "x": 3.0},
                       {"name": "joint", "kind": "elevation", "x": 10.3},
                       {"name": "wall_force", "kind": "force", "structure": "wall"}]}


def test_the_parts_share_the_bed_and_meet_at_the_zone():
    case = validate_case(hybrid())
    joint, wave, sph = parts(case)
    length = wavelength(1.6, float(resolve_setup(case).depth(10.3)), 9.81)
    assert joint.width == pytest.approx(length) and joint.period == 1.6
    a, b = joint.zone
    # SPH: whole particle columns behind the zone, at least one wavelength of damping.
    behind = a - sph.domain.x_min
    assert behind >= length and behind / 0.05 == pytest.approx(round(behind / 0.05), abs=1e-9)
    assert sph.source_generation[0].width == pytest.approx(length)
    assert sph.source_generation[0].source.startswith("run:")
    assert [s.name for s in sph.structures] == ["wall"]
    # The wave model: no structure, a sponge of two wavelengths beyond the zone, the zone
    # exported.
    assert wave.structures == [] and wave.domain.x_max == pytest.approx(b + 2 * length)
    assert wave.wave_model.sponge_width == pytest.approx(2 * length)
    assert wave.wave_model.export.x[0] < a and wave.wave_model.export.x[1] > b
    assert wave.wave_model.export.interval == pytest.approx(1.6 / 50)
    # The same bed wherever both models are, on the ramp included.
    x = np.linspace(sph.domain.x_min, b, 97)
    bed = resolve_setup(case).bed(x)
    for part in (wave, sph):
        assert resolve_setup(part).bed(x) == pytest.approx(bed, abs=1e-12)
        assert part.domain.still_water_level == 0.0
    # Each gauge in the model that holds it, the joint's in both.
    assert {g.name for g in wave.gauges} == {"off", "joint"}
    assert {g.name for g in sph.gauges} == {"joint", "wall_force"}


def test_the_piston_stands_at_the_coupling_point_with_room_for_its_stroke():
    case = validate_case(hybrid("piston"))
    joint, _, sph = parts(case)
    assert sph.wavemaker.type == "record" and sph.wavemaker.awas is not None
    assert piston_face(sph) == pytest.approx(10.3, abs=1e-9)
    # Biesel: H / S = 1.23 at kd = 1.29 (d 0.69 m): S/2 = 0.041 m, taken twice (AWAS), plus
    # the boundary's 4 layers and two columns of dp 0.05 m, rounded up to whole columns.
    assert 10.3 - joint.sph_x_min == pytest.approx(0.40, abs=1e-9)


@pytest.mark.parametrize("change, needle", [
    ({"coupling": None}, "needs a [coupling] section"),
    ({"solver": "sph"}, "coupling: only for solver = 'hybrid'"),
    ({"coupling": {"x": 19.2, "width": 0.5}}, "structures 'wall' starts seaward of coupling.x"),
    ({"coupling": {"x": 2.0}}, "move the coupling point shoreward"),
    ({"coupling": {"x": 18.0, "width": 6.0}, "structures": [], "gauges": []},
     "at or beyond domain.x_max"),
    ({"wavemaker": {"type": "regular", "x": 8.0, "height": 0.1, "period": 1.6}},
     "remove [wavemaker]"),
    ({"wave_model": {"dx": 0.05}}, "needs [wave_model.incident]"),
    ({"wave_model": None}, "needs a [wave_model] section"),
    ({"coupling": {"x": 10.3, "source": "run:/nowhere", "width": 3.0}},
     "no kinematics.nc in /nowhere"),
])
def test_bad_hybrid_cases_are_refused_naming_the_fix(change, needle):
    data = hybrid()
    for key, value in change.items():
        if value is None:
            data.pop(key)
        else:
            data[key] = value
    with pytest.raises(CaseError) as err:
        validate_case(data)
    assert needle in str(err.value), str(err.value)


def synthetic_record(u_of_t, t, x=(9.0, 11.0), depth=0.8, layers=2):
    """A record whose layers all move with u(t) (eta 0, w 0)."""
    u = np.asarray(u_of_t(t), dtype=float)
    nx = len(x)
    ds = xr.Dataset(
        {"eta": (("time", "point"), np.zeros((len(t), nx))),
         "u_k": (("time", "point", "layer"), np.repeat(u[:, None, None], nx, 1).repeat(layers, 2)),
         "w": (("time", "point", "interface"), np.zeros((len(t), nx, layers + 1)))},
        coords={"time": t, "x": ("point", np.asarray(x, dtype=float))})
    return LayeredRecord(ds, depth)


def test_record_paddle_integrates_the_depth_averaged_velocity():
    # U = U0 sin(w t), recorded every T/50: e(t) = U0 (1 - cos w t) / w. Linear U between
    # records errs by (w dt)^2 / 8 = 2e-3 of U0; its exact integral is the trapezoid rule's,
    # which errs by (dt^2 / 12) (U'(t) - U'(0)), at most (w dt)^2 / 6 = 2.6e-3 of U0 / w.
    omega, u0 = 2 * np.pi / 1.6, 0.2
    t = np.arange(0.0, 8.0 + 1e-9, 1.6 / 50)
    paddle = RecordPaddle(synthetic_record(lambda s: u0 * np.sin(omega * s), t), 10.0)
    s = np.linspace(0.0, 8.0, 1001)
    assert paddle.velocity(s) == pytest.approx(u0 * np.sin(omega * s), abs=2.5e-3 * u0)
    bound = (omega * 1.6 / 50) ** 2 / 6 * u0 / omega
    assert paddle.displacement(s) == pytest.approx(u0 * (1 - np.cos(omega * s)) / omega,
                                                   abs=1.01 * bound)
    # Displacement and velocity agree to round-off (the motion protocol follows the first).
    h = 1e-6
    fd = (paddle.displacement(s[1:-1] + h) - paddle.displacement(s[1:-1] - h)) / (2 * h)
    assert fd == pytest.approx(paddle.velocity(s[1:-1]), abs=1e-6)
    assert paddle.velocity(9.0) == 0.0 and paddle.displacement(9.0) == paddle.displacement(8.0)
    assert paddle.peak_period() == pytest.approx(1.6, rel=0.01)


def test_record_paddle_refuses_a_face_outside_the_record():
    t = np.linspace(0.0, 2.0, 11)
    with pytest.raises(ValueError, match="lies outside it"):
        RecordPaddle(synthetic_record(np.sin, t), 12.0)


def test_layout_of_a_recorded_drive_takes_the_record_s_period(tmp_path):
    from hybridflume.coupling.records import EXPORT_FILE

    t = np.arange(0.0, 20.0, 0.02)
    record = synthetic_record(lambda s: 0.1 * np.sin(2 * np.pi * s / 2.5), t, x=(8.0, 12.5))
    ds = xr.Dataset({"eta": (("time", "point"), record._eta),
                     "u_k": (("time", "point", "layer"), record._u),
                     "w": (("time", "point", "interface"), record._w),
                     "depth": ("point", record.depth_x)},
                    coords={"time": t, "x": ("point", record.x)})
    ds.to_netcdf(tmp_path / EXPORT_FILE)
    data = hybrid(source=f"run:{tmp_path}", width=3.0)
    data["wave_model"].pop("incident")
    joint = layout(validate_case(data))
    assert joint.period == pytest.approx(2.5, rel=0.01)
    assert joint.width == 3.0


@pytest.mark.slow(seconds=120)
def test_hybrid_run_reproduces_the_wave_model_past_the_zone_and_resumes(tmp_path):
    # One case, two models (the criterion): the wave model (3 layers) carries H =
    # 0.05 m, T = 1.2 s on d = 0.4 m (L = 1.96 m) to the coupling point; SPH, driven by its
    # record through a source zone (L/Wsg = 2, half a wavelength of damping behind it, CI's
    # H/dp = 2), makes the wave that the wave model alone makes over the same flume: 0.5 L and
    # 1 L past the zone its height within 5 % and correlation >= 0.95. The run is stopped
    # after its first SPH checkpoint and resumed: the wave model is not run again.
    # Measured: heights +2.0 / -2.1 % of the wave model's (0.0521 / 0.0551 m against 0.0511 /
    # 0.0563 m), correlation 0.999 / 0.999.
    from hybridflume.analysis.zero_crossing import individual_waves
    from hybridflume.io.rundir import GAUGES, SUMMARY
    from hybridflume.report import write_report
    from hybridflume.runs import open_run

    height, period, depth, length = 0.05, 1.2, 0.4, 1.957
    x_c, width = 3.0, 0.5 * length
    edge = x_c + 0.5 * width
    xs = [edge + 0.5 * length, edge + length]
    x_max = edge + 2.0 * length
    start = period + xs[-1] / 1.14 + 0.5 * period  # the ramp, travel at c_g
    window = (start, start + 2 * period)
    wave_model = {"dx": 0.02, "layers": 3, "breaking": False, "output_interval": 0.02,
                  "incident": {"type": "regular", "height": height, "period": period,
                               "ramp_time": period}}
    gauges = [{"name": f"g{i}", "kind": "elevation", "x": x} for i, x in enumerate(xs)]
    data = {"solver": "hybrid",
            "numerics": {"dp": height / 2, "tmax": window[1], "coefsound": 10.0},
            "output": {"snapshot_interval": 10.0, "gauge_interval": 0.02,
                       "checkpoint_every": 2000},
            "domain": {"bathymetry": [[0, -depth], [x_max, -depth]], "x_max": x_max},
            "wave_model": wave_model,
            "coupling": {"x": x_c, "width": width, "damping_length": 0.5 * length},
            "damping": [{"x0": edge + 1.25 * length, "length": 0.75 * length}],
            "gauges": gauges}
    case = validate_case(data)
    run_dir = tmp_path / "hybrid"
    open_run(case, run_dir).run(max_steps=2500)
    wave_done = (run_dir / "wave_model" / SUMMARY).stat().st_mtime_ns
    summary = open_run(case, run_dir, resume=True).run()
    assert (run_dir / "wave_model" / SUMMARY).stat().st_mtime_ns == wave_done
    assert "resumed at" in (run_dir / "sph" / "run.log").read_text()
    assert summary.solver == "hybrid" and summary.details["wave_model"]["steps"] > 0
    alone = {"solver": "wave_model", "numerics": {"tmax": window[1]},
             "domain": data["domain"], "gauges": gauges,
             "wave_model": {**wave_model, "sponge_width": 0.75 * length}}
    open_run(validate_case(alone), tmp_path / "alone").run()
    with xr.open_dataset(run_dir / "sph" / GAUGES, decode_times=False) as sph, \
            xr.open_dataset(tmp_path / "alone" / GAUGES, decode_times=False) as ref:
        grid = np.arange(*window, 0.02)
        for i in range(len(xs)):
            eta = np.interp(grid, sph["time"].values, sph[f"g{i}_eta"].values)
            own = np.interp(grid, ref["time"].values, ref[f"g{i}_eta"].values)
            h_sph = np.mean(individual_waves(grid, eta)[0])
            h_own = np.mean(individual_waves(grid, own)[0])
            correlation = np.corrcoef(eta, own)[0, 1]
            assert h_sph == pytest.approx(h_own, rel=0.05), (i, h_sph, h_own, correlation)
            assert correlation >= 0.95, (i, h_sph, h_own, correlation)
    page = write_report(run_dir).read_text()
    assert "Hybrid: wave model and SPH" in page and "both models&#x27; gauges" in page


def test_hybrid_piston_follows_the_wave_model_s_depth_averaged_velocity(tmp_path):
    # method = "piston" with AWAS off: the SPH piston's recorded path is the wave model's
    # depth-averaged velocity at the face integrated (`coupling.piston`), to round-off. A long
    # wave (T = 4 s on d = 0.8 m, c = 2.6 m/s) reaches the face within the short run.
    from hybridflume.coupling.records import EXPORT_FILE
    from hybridflume.io.rundir import GAUGES
    from hybridflume.runs import open_run

    data = {"solver": "hybrid", "numerics": {"dp": 0.05, "tmax": 2.5, "coefsound": 10.0},
            "output": {"snapshot_interval": 10.0, "gauge_interval": 0.02},
            "domain": {"bathymetry": [[0.0, -0.8], [8.0, -0.8]], "x_max": 8.0},
            "wave_model": {"dx": 0.05, "layers": 2,
                           "incident": {"type": "regular", "height": 0.08, "period": 4.0,
                                        "ramp_time": 1.0}},
            "coupling": {"x": 3.0, "method": "piston", "width": 1.0, "awas": False}}
    run_dir = tmp_path / "piston"
    open_run(validate_case(data), run_dir).run()
    # Independently of `coupling.piston`: the export's layer means, averaged over the layers,
    # linear in x to the face and in time, integrated on a fine grid.
    with xr.open_dataset(run_dir / "wave_model" / EXPORT_FILE, decode_times=False) as rec:
        times = rec["time"].values
        mean = rec["u_k"].mean("layer").values  # [time, point]
        u_face = np.array([np.interp(3.0, rec["x"].values, row) for row in mean])
    with xr.open_dataset(run_dir / "sph" / GAUGES, decode_times=False) as ds:
        t, dx = ds["time"].values, ds["wavemaker_dx"].values
    fine = np.arange(0.0, t[-1] + 1e-4, 1e-4)
    u = np.interp(fine, times, u_face)
    path = np.concatenate([[0.0], np.cumsum(0.5 * (u[1:] + u[:-1]) * np.diff(fine))])
    expected = np.interp(t, fine, path)
    assert np.max(np.abs(expected)) > 0.015  # 0.0165 m by t = 2.5 s
    assert dx == pytest.approx(expected, abs=1e-5)
