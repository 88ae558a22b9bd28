"""Gauges against states with known answers."""

import numpy as np
import pytest

from hybridflume.case.geometry import FLUID
from hybridflume.case.schema import validate_case
from hybridflume.case.setup import resolve_setup
from hybridflume.sph import SPHModel
from hybridflume.sph.gauges import (
    ElevationProbe,
    GaugeSet,
    runup_stations,
    surface_elevation,
    waterline,
)

from conftest import dam_break_case, tank_case


def _gauges(data, gauges):
    data["gauges"] = gauges
    case = validate_case(data)
    model = SPHModel(case)
    return model, GaugeSet(case, model.setup, model.particles)


def _values(model, gauges):
    return dict(zip([v.name for v in gauges.variables], gauges.sample(model.engine), strict=True))


def test_shepard_interpolation_reproduces_a_uniform_field():
    model, gauges = _gauges(tank_case(depth=0.2, length=0.4, dp=0.02),
                            [{"name": "v", "kind": "velocity", "x": 0.2, "z": -0.1},
                             {"name": "dry", "kind": "velocity", "x": 0.2, "z": 0.08}])
    state = model.state()
    fluid = state["type"] == FLUID
    state["vx"][fluid], state["vz"][fluid] = 0.3, -0.1
    model.restore(state)
    v = _values(model, gauges)
    assert v["v_u"] == pytest.approx(0.3, rel=1e-6) and v["v_w"] == pytest.approx(-0.1, rel=1e-6)
    assert np.isnan(v["dry_u"])


def test_the_awas_probe_reads_the_surface_and_the_flux_of_a_uniform_stream():
    # The absorbing paddle's eyes (`sph.awas`): water 0.3 m deep moving at 1 m/s carries
    # 0.3 m^2/s through any section. The column integral of the kernel sums catches it to
    # 0.5 % (the kernels reaching into the bed are summed inside it, those over the surface
    # above it); stopped at the still water level it would miss 6 % at this dp.
    model, _ = _gauges(tank_case(depth=0.3, length=1.2, dp=0.03), [])
    state = model.state()
    state["vx"][state["type"] == FLUID] = 1.0
    model.restore(state)
    eta, flux = ElevationProbe(model.setup, model.particles.box[3])(model.engine, 0.6)
    assert abs(eta) < 0.003
    assert flux == pytest.approx(0.3, rel=0.005)


def test_elevation_gauge_finds_the_column_top_and_dry_bed():
    # Dam-break column at rest: surface at z = 0 over the column, dry bed beside it.
    model, gauges = _gauges(dam_break_case(a=0.1, n=20),
                            [{"name": "col", "kind": "elevation", "x": 0.05},
                             {"name": "bed", "kind": "elevation", "x": 0.3}])
    v = _values(model, gauges)
    assert abs(v["col_eta"]) < 0.1 * 0.005
    assert np.isnan(v["bed_eta"])


def test_surface_crossing_is_interpolated():
    z = np.array([0.0, 0.1, 0.2, 0.3])
    assert surface_elevation(z, np.array([1.0, 0.9, 0.3, 0.0])) == pytest.approx(0.1 + 0.1 * 4 / 6)
    assert np.isnan(surface_elevation(z, np.zeros(4)))


def test_force_on_a_wall_is_the_hydrostatic_thrust():
    # Still water against a vertical wall: F = rho g d^2 / 2 per metre (horizontal).
    data = tank_case(depth=0.3, length=0.9, dp=0.015, tmax=1.0)
    data["structures"] = [{"name": "wall", "kind": "vertical_wall", "x": 0.75,
                           "thickness": 0.06, "crest": 0.05}]
    model, gauges = _gauges(data, [{"name": "f", "kind": "force", "structure": "wall"}])
    model.advance_to(1.0)
    v = _values(model, gauges)
    assert v["f_fx"] == pytest.approx(1000 * 9.81 * 0.3**2 / 2, rel=0.03)


def _beach(dp, still_level=0.0, structures=()):
    # Flat 1 m, then a 1:6.7 slope up to z = 0.1 m at the end wall.
    return {"numerics": {"dp": dp, "tmax": 1.0},
            "domain": {"bathymetry": [[0.0, -0.2], [1.0, -0.2], [3.0, 0.1]], "x_max": 3.0,
                       "z_top": 0.3, "still_water_level": still_level},
            "structures": list(structures)}


@pytest.mark.parametrize("dp", [0.02, 0.01])
def test_runup_gauge_reads_the_still_waterline_on_a_beach_and_a_dike(dp):
    # Still water meets the slope at the still level: the waterline reads 0, to 0.1 dp on the
    # beach and, with the level raised, to 0.3 dp on a 1:2 dike face standing on it (measured
    # +0.04 and +0.27 dp: a steeper face holds a thicker wedge at the waterline, whose kernel
    # sum stays wet a little past it).
    model, gauges = _gauges(_beach(dp), [{"name": "ru", "kind": "runup", "x": 0.5}])
    assert abs(_values(model, gauges)["ru_level"]) < 0.1 * dp
    dike = {"name": "dike", "kind": "dike", "toe_x": 1.6, "slope": 2.0, "crest": 0.25,
            "crest_width": 0.2}
    model, gauges = _gauges(_beach(dp, still_level=0.1, structures=[dike]),
                            [{"name": "ru", "kind": "runup", "x": 0.5, "x_end": 2.5}])
    assert abs(_values(model, gauges)["ru_level"]) < 0.3 * dp


def test_runup_gauge_sees_a_film_standing_off_the_slope():
    # A one-particle film from x = 1.2 to 2.0 m up the slope, lying on it or standing 2 dp
    # off it (as a flowing tongue does under the boundary's repulsion): both read the film's
    # end, a little past it where the kernel reaches (measured +0.65 dp in z). A single line
    # dp/2 off the surface reads the lifted film as dry.
    dp, normal = 0.02, np.hypot(1.0, 0.15)

    def bed(x):
        return -0.2 + 0.15 * (x - 1.0)

    levels = []
    for lo, hi in ((0.0, 1.0), (1.75, 2.75)):
        data = _beach(dp)
        data["domain"]["water_region"] = [
            [1.2, bed(1.2) + lo * dp * normal], [2.0, bed(2.0) + lo * dp * normal],
            [2.0, bed(2.0) + hi * dp * normal], [1.2, bed(1.2) + hi * dp * normal]]
        model, gauges = _gauges(data, [{"name": "ru", "kind": "runup", "x": 1.25}])
        levels.append(_values(model, gauges)["ru_level"])
    assert levels[1] == pytest.approx(levels[0], abs=0.1 * dp)
    assert bed(2.0) < levels[1] < bed(2.0) + dp


def test_runup_stations_follow_the_surface_in_steps_of_half_a_spacing():
    # Stations dp/2 apart along the surface; each a column from dp/2 to 2h - dp/2 off it along
    # the normal (the band where fluid touches the boundary through its kernel).
    dp = 0.02
    case = validate_case(_beach(dp, structures=[{"name": "wall", "kind": "vertical_wall",
                                                 "x": 2.0, "thickness": 0.1, "crest": 0.25}]))
    setup = resolve_setup(case)
    x, z = runup_stations(case, setup, 0.5, 2.05)
    h = setup.h
    assert x.shape[1] == 5 and 2 * h - dp < 2.5 * dp < 2 * h  # 0.5 ... 2.5 dp at coefh 1.2
    step = np.hypot(np.diff(x[:, 0]), np.diff(z[:, 0]))
    assert np.median(step) == pytest.approx(0.5 * dp, rel=1e-6)
    slope = (x[:, 0] > 1.1) & (x[:, 0] < 1.9)
    bed = -0.2 + 0.15 * (x[slope] - 1.0)
    normal_distance = (z[slope] - bed) / np.hypot(1.0, 0.15)
    assert np.allclose(normal_distance, 0.5 * dp * np.arange(1, 6))
    # The surface is traced every dp/8, so the wall's face is found to dp/8.
    face = (z[:, 0] > 0.0) & (x[:, 0] < 2.0)
    assert np.allclose(x[face], 2.0 - 0.5 * dp * np.arange(1, 6), atol=dp / 8)
    assert z[face, 0].max() > 0.24


def test_waterline_ends_at_the_first_dry_point_so_thrown_drops_do_not_count():
    z = np.linspace(0.0, 0.9, 10)
    wet = np.array([1, 1, 0.5, 0.3, 0.05, 0, 0.4, 0.4, 0, 0])  # a drop at z = 0.6-0.7
    assert waterline(z, wet) == pytest.approx(0.3 + 0.1 * 0.2 / 0.25)
    assert np.isnan(waterline(z, np.zeros(10)))
    over_a_crest = np.concatenate([z[:6], z[4::-1]])  # up to 0.5, then down the back
    assert waterline(over_a_crest, np.ones(11)) == pytest.approx(0.5)
