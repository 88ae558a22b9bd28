"""Source generation (seed appendix A): the weightings, the zone's tabulated target and the
relaxation step of the core, each against its formula."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hybridflume import _core
from hybridflume.case.schema import CaseError, validate_case
from hybridflume.sph.model import SPHModel, make_params
from hybridflume.sph.source_generation import (
    SIGMA_LEVELS,
    ni_feng_weighting,
    tanh_weighting,
    weighting,
)

XI = np.linspace(-1.0, 1.0, 2001)


def sg_case(dp=0.04, tmax=0.2, **zone):
    """Case 1 of seed appendix A (H = 0.1 m, T = 1.6 s, d = 0.8 m) in a short tank."""
    source = {"type": "regular", "height": 0.1, "period": 1.6, "x": 2.0, "width": 2.0, **zone}
    return {"numerics": {"dp": dp, "tmax": tmax},
            "domain": {"bathymetry": [[0.0, -0.8], [5.0, -0.8]], "x_max": 5.0},
            "source_generation": [source]}


@pytest.mark.parametrize("alpha, beta", [(0.1, 5.0), (0.5, 2.5), (0.3, 1.0), (0.9, 8.0)])
def test_tanh_weighting_is_one_at_the_centre_and_zero_at_the_edges(alpha, beta):
    c = tanh_weighting(XI, alpha, beta)
    assert tanh_weighting(0.0, alpha, beta) == pytest.approx(1.0, abs=1e-12)
    assert tanh_weighting([-1.0, 1.0], alpha, beta) == pytest.approx([0.0, 0.0], abs=1e-12)
    assert np.all((c >= 0) & (c <= 1))
    assert c == pytest.approx(c[::-1], abs=1e-12)  # symmetric
    assert np.all(np.diff(c[1000:]) <= 1e-15)  # falling from the centre outwards
    assert tanh_weighting([-1.5, 1.2], alpha, beta) == pytest.approx([0.0, 0.0])


def test_every_weighting_is_one_at_the_centre_and_zero_at_the_edges():
    from hybridflume.case.schema import SourceGeneration

    base = {"type": "regular", "height": 0.1, "period": 1.6, "x": 2.0}
    for extra in ({"weighting": "tanh"}, {"weighting": "ni_feng"},
                  {"weighting": "table", "table": [[-1, 0], [-0.2, 1], [0.2, 1], [1, 0]]}):
        sg = SourceGeneration(**base, **extra)
        assert weighting(sg, [-1.0, 0.0, 1.0]) == pytest.approx([0.0, 1.0, 0.0], abs=1e-12)


def test_ni_feng_is_a_quarter_cosine_and_tanh_0_5_2_5_only_approximates_it():
    # Ni & Feng's C is cos(pi xi / 2) (the cosine DualSPHysics' relaxation zone carries beside
    # eq. 7). The seed's eq. 7 with (0.5, 2.5) is not it: it differs by up to 0.209 (at |xi|
    # = 0.66) and 0.130 rms; it is within 0.042 of cos^2(pi xi / 2). Eq. 7 does reproduce the
    # quarter cosine with alpha 0.865, beta 0.873: within 1e-4 everywhere.
    cosine = ni_feng_weighting(XI)
    assert cosine == pytest.approx(np.cos(np.pi * XI / 2), abs=1e-12)
    diff = np.abs(tanh_weighting(XI, 0.5, 2.5) - cosine)
    assert diff.max() == pytest.approx(0.209, abs=0.002)
    assert np.sqrt(np.mean(diff**2)) == pytest.approx(0.130, abs=0.002)
    assert np.abs(tanh_weighting(XI, 0.5, 2.5) - cosine**2).max() < 0.045
    assert np.abs(tanh_weighting(XI, 0.865, 0.873) - cosine).max() < 1e-4


def test_schema_refuses_a_zone_without_target_or_out_of_the_tank():
    with pytest.raises(CaseError, match="either type"):
        validate_case(sg_case(type=None))
    with pytest.raises(CaseError, match="runs out of the tank"):
        validate_case(sg_case(x=0.5))
    with pytest.raises(CaseError, match="xi"):
        validate_case(sg_case(weighting="table", table=[[-1, 0], [0.5, 1], [0.2, 0]]))
    data = sg_case()
    data["wavemaker"] = {"type": "regular", "height": 0.1, "period": 1.6, "x": 0.2}
    with pytest.raises(CaseError, match="wavemaker"):
        validate_case(data)


def test_zone_frames_are_the_target_on_the_nodes():
    model = SPHModel(validate_case(sg_case()))
    zone = model.sources[0]
    assert zone.x_nodes[0] == pytest.approx(1.0) and zone.x_nodes[-1] == pytest.approx(3.0)
    t = 3.3
    eta, u, w = zone.frame(t)
    kin = zone.kinematics
    assert eta == pytest.approx(kin.eta(zone.x_nodes, t), abs=1e-12)
    z_top = eta  # the last sigma level is the target's surface
    u_top, w_top = kin.velocity(zone.x_nodes, z_top, t)
    assert u[:, -1] == pytest.approx(u_top - zone.flux / zone.depth, abs=1e-12)
    assert w[:, -1] == pytest.approx(w_top, abs=1e-12)
    assert u.shape == (len(zone.x_nodes), SIGMA_LEVELS)
    # The return current carries the waves' mean flux back: g H^2 / (8 c) over the depth.
    c = 3.552 / 1.6
    assert zone.flux == pytest.approx(9.81 * 0.1**2 / (8 * c), rel=0.01)


def isolated_engine(case_data, positions, velocity):
    """An engine of fluid particles 1 m apart (no neighbours), no gravity: a step changes
    their velocity only through the zone terms."""
    case = validate_case(case_data)
    model = SPHModel(case)
    params = make_params(case, model.setup, model.particles)
    params.gz = 0.0
    x, z = np.array(positions, dtype=float).T
    n = len(x)
    arrays = {"x": x, "z": z, "vx": np.full(n, velocity[0], np.float32),
              "vz": np.full(n, velocity[1], np.float32), "rho": np.full(n, 1000.0, np.float32),
              "id": np.arange(n, dtype=np.int32), "type": np.zeros(n, np.uint8),
              "body": np.zeros(n, np.int16), "tag": np.full(n, -1, np.int16)}
    engine = _core.Engine(params, arrays, nbodies=1, ntags=1)
    zone = model.sources[0]
    zone.attach(engine)
    engine.dt_next = 1e-3
    return engine, zone


@pytest.mark.parametrize("coefdt", [0.0, 300.0])
def test_relaxation_step_sets_the_interpolated_target_with_its_factor(coefdt):
    # C = 1 over the zone's inner half, falling linearly to 0.25 at xi = +-0.9 (table); the
    # particles' velocity after a step must be v0 + F (u_target - v0) with F = C (coefdt 0)
    # or 1 - exp(-coefdt C dt), the target interpolated from the frames (in x, sigma and t)
    # matching the theory at the particle within the interpolation error.
    table = [[-1, 0], [-0.9, 0.25], [-0.5, 1], [0.5, 1], [0.9, 0.25], [1, 0]]
    data = sg_case(dp=0.02, weighting="table", table=table, coefdt=coefdt, ramp_time=0.0)
    positions = [(1.3, -0.05), (1.75, -0.4), (2.0, -0.7), (2.6, -0.2), (2.85, -0.1),
                 (3.5, -0.3)]
    v0 = (0.05, -0.02)
    engine, zone = isolated_engine(data, positions, v0)
    engine.time = 2.0
    zone.update(engine)
    dt = engine.step()
    a = engine.arrays()
    order = np.argsort(a["id"])
    x, z = a["x"][order], a["z"][order]
    vx, vz = a["vx"][order], a["vz"][order]
    t_end = engine.time
    u, w = zone.kinematics.velocity(x, z, t_end)
    u = u - zone.flux / zone.depth
    xi = 2 * (x - 2.0) / 2.0
    c = np.interp(xi, *np.array(table).T)
    f = c if coefdt == 0 else 1 - np.exp(-coefdt * c * dt)
    amplitude = 0.5 * 0.1 * 2 * np.pi / 1.6 / np.sinh(2 * np.pi / 3.552 * 0.8)
    assert vx[:5] == pytest.approx(v0[0] + f[:5] * (u[:5] - v0[0]), abs=0.01 * amplitude)
    assert vz[:5] == pytest.approx(v0[1] + f[:5] * (w[:5] - v0[1]), abs=0.01 * amplitude)
    assert (vx[5], vz[5]) == pytest.approx(v0)  # outside the zone


def test_vertical_false_leaves_w_free():
    data = sg_case(dp=0.02, weighting="table", table=[[-1, 1], [1, 1]], vertical=False,
                   coefdt=0.0, ramp_time=0.0)
    engine, zone = isolated_engine(data, [(2.0, -0.3), (2.4, -0.1)], (0.0, 0.03))
    engine.time = 1.0
    zone.update(engine)
    engine.step()
    a = engine.arrays()
    assert a["vz"] == pytest.approx([0.03, 0.03])
    u, _ = zone.kinematics.velocity(a["x"], a["z"], engine.time)
    assert a["vx"] == pytest.approx(u - zone.flux / zone.depth, abs=2e-4)


def test_dt_rate_makes_the_relaxation_independent_of_the_step():
    # Over the same 0.02 s a zone relaxes as exp(-coefdt C t) with coefdt > 0, whatever the
    # step (10 steps or 40); with coefdt = 0 the per-step factor C compounds with the number
    # of steps (here: 1 - (1 - C)^n), so the result depends on dt.
    def relaxed(coefdt, steps):
        data = sg_case(dp=0.02, weighting="table", table=[[-1, 0.3], [1, 0.3]],
                       coefdt=coefdt, ramp_time=0.0)
        data["source_generation"][0]["vertical"] = False
        engine, zone = isolated_engine(data, [(2.0, -0.79)], (0.0, 0.0))
        # Across t = T/2 the target at the zone's centre is at its extreme: constant to 0.1 %.
        engine.time = 0.79
        zone.update(engine)
        start = zone.frame(0.8)[1][len(zone.x_nodes) // 2, 0]  # the target at the bed
        for _ in range(steps):
            engine.dt_next = 0.02 / steps
            zone.update(engine)
            engine.step()
        return float(engine.arrays()["vx"][0]) / start

    assert relaxed(50.0, 10) == pytest.approx(relaxed(50.0, 40), rel=0.01)
    assert relaxed(50.0, 40) == pytest.approx(1 - np.exp(-50.0 * 0.3 * 0.02), rel=0.01)
    assert relaxed(0.0, 10) == pytest.approx(1 - 0.7**10, rel=0.01)
    assert relaxed(0.0, 40) == pytest.approx(1.0, rel=0.01)


@pytest.mark.slow(seconds=100)
def test_case1_source_zone_makes_the_stokes_wave():
    # Seed appendix A section III at CI's coarse dp: H = 0.1 m, T = 1.6 s, d = 0.8 m,
    # L/Wsg = 1, tanh(0.1, 5), coefdt 1000, coefsound 10 (the seed's section V), damping
    # behind the zone and at the end; H/dp = 2 (the seed: 10; validation/source_generation
    # has the finer runs). Three gauges 0.25-0.75 L past the zone's shore edge, two periods
    # once the wave is developed there. Measured: heights +0.1 / +1.9 / -3.6 %, mean -0.5 %;
    # correlation with Stokes 2nd order (no phase fitted) 0.995-0.999; mean levels within
    # 2.1 mm (0.3 % of d).
    from hybridflume.analysis.zero_crossing import individual_waves
    from hybridflume.sph.source_generation import generated_target
    from test_wave_generation_sph import run_gauges

    length, period, height, depth = 3.552, 1.6, 0.1, 0.8
    x_c = length
    edge = x_c + 0.5 * length
    xs = [edge + 0.25 * length, edge + 0.5 * length, edge + 0.75 * length]
    start = period + (xs[-1] - x_c) / 1.48 + 0.5 * period  # ramp + travel at c_g
    window = (start, start + 2 * period)
    data = {"numerics": {"dp": 0.05, "tmax": window[1], "coefsound": 10.0},
            "domain": {"bathymetry": [[0, -depth], [edge + 2.25 * length, -depth]],
                       "x_max": edge + 2.25 * length},
            "source_generation": [{"type": "regular", "height": height, "period": period,
                                   "x": x_c, "width": length, "ramp_time": period}],
            "damping": [{"x0": edge + 1.25 * length, "length": length}],
            "gauges": [{"name": f"g{i}", "kind": "elevation", "x": x}
                       for i, x in enumerate(xs)]}
    case = validate_case(data)
    t, series, _ = run_gauges(case)
    theory = generated_target(case, SPHModel(case).setup)
    sel = (t >= window[0]) & (t <= window[1])
    heights = []
    for i, x in enumerate(xs):
        eta = series[f"g{i}_eta"]
        heights.append(np.mean(individual_waves(t[sel], eta[sel])[0]))
        assert np.corrcoef(eta[sel], theory.eta(x, t[sel]))[0, 1] > 0.95
        assert abs(eta[t > period].mean()) < 0.01 * depth
    assert np.mean(heights) == pytest.approx(height, rel=0.03), heights
    assert heights == pytest.approx([height] * 3, rel=0.06), heights


SWASH = Path(__file__).resolve().parents[1] / ".." / "shared" / "validation" / "swash_output" / \
    "swash701_case1_3layers"


@pytest.mark.skipif(not SWASH.exists(), reason=f"SWASH output not found at {SWASH}")
def test_swash_source_frames_are_the_swash_layers():
    # A zone over SWASH 7.01's Case 1 curve (x = 2..10 m, 3 layers): its frames at a record
    # time hold SWASH's own surface, and at the layers' centres its layer velocities (the
    # depth standing on the SPH tank's bed, which SWASH's tables do not carry).
    from hybridflume.io.swash import read_table

    data = sg_case()
    data["domain"] = {"bathymetry": [[2.0, -0.8], [14.0, -0.8]], "x_min": 2.0, "x_max": 14.0}
    data["source_generation"] = [{"source": f"swash:{SWASH / 'zone_velk_vz.tbl'}", "x": 6.0,
                                  "width": 3.0}]
    zone = SPHModel(validate_case(data)).sources[0]
    assert zone.interval == pytest.approx(0.05) and zone.flux == 0.0
    raw = read_table(SWASH / "zone_velk_vz.tbl", layers=3)
    n = 600                                         # t = 30 s
    eta, u, _ = zone.frame(float(raw["time"][n]))
    x_raw = raw["x"].values
    on_record = np.isin(np.round(zone.x_nodes, 6), np.round(x_raw, 6))
    assert on_record.sum() >= 15
    i = np.abs(x_raw[None, :] - zone.x_nodes[on_record, None]).argmin(axis=1)
    assert eta[on_record] == pytest.approx(raw["eta"].values[n, i], abs=1e-6)
    # sigma levels 0..1 in 24 steps: the middle layer spans levels 8..16, over which the
    # profile (a quadratic: the layer means preserved, K = 3) averages to its u_k (Simpson's
    # rule is exact for it).
    from scipy.integrate import simpson

    mean = simpson(u[on_record, 8:17], dx=1.0, axis=1) / 8.0
    assert mean == pytest.approx(raw["u_k"].values[n, i, 1], abs=1e-6)
