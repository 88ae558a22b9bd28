"""A tank of still water stays still: hydrostatic pressure, level and no motion after 2 s."""

import numpy as np
import pytest

from hybridflume.case.schema import validate_case
from hybridflume.sph import SPHModel
from hybridflume.sph.gauges import GaugeSet

from conftest import tank_case

DEPTH, DP = 0.3, 0.015
RHO_G = 1000.0 * 9.81


def _run(**numerics):
    data = tank_case(depth=DEPTH, length=0.9, dp=DP, tmax=2.0, **numerics)
    data["gauges"] = [{"name": "level", "kind": "elevation", "x": 0.45},
                      {"name": "bed", "kind": "pressure", "x": 0.45, "z": -DEPTH + 0.1 * DEPTH},
                      {"name": "sensor", "kind": "pressure", "x": 0.45, "z": -DEPTH},
                      {"name": "above", "kind": "pressure", "x": 0.45, "z": -DEPTH + 2 * DP},
                      {"name": "tank", "kind": "force", "structure": "tank"}]
    case = validate_case(data)
    model = SPHModel(case)
    gauges = GaugeSet(case, model.setup, model.particles)
    model.advance_to(2.0)
    return model, dict(zip([v.name for v in gauges.variables], gauges.sample(model.engine),
                           strict=True))


@pytest.fixture(scope="module")
def symplectic():
    return _run()


def test_bed_pressure_is_hydrostatic(symplectic):
    _, g = symplectic
    assert g["bed_p"] == pytest.approx(RHO_G * 0.9 * DEPTH, rel=0.03)


def test_pressure_sensor_on_the_bed_reads_the_bed_pressure(symplectic):
    # Its neighbours all lie above it: their plain Shepard mean is the pressure about a dp up
    # (2.9 % low here; 5.7 % at coefh 1.5, dp 0.02 m), which the hydrostatic term of the
    # gauge's interpolation takes out (measured: +1.0 %, and 295 Pa against rho g 2 dp = 294 Pa
    # between the bed and 2 dp above it).
    _, g = symplectic
    assert g["sensor_p"] == pytest.approx(RHO_G * DEPTH, rel=0.015)
    assert g["sensor_p"] - g["above_p"] == pytest.approx(RHO_G * 2 * DP, rel=0.1)


def test_bed_carries_the_weight_of_the_water(symplectic):
    # The pressure integrated over the bed, from the forces on its boundary particles, equals
    # rho g d L; the end walls' horizontal forces cancel.
    _, g = symplectic
    assert -g["tank_fz"] == pytest.approx(RHO_G * DEPTH * 0.9, rel=0.03)
    assert abs(g["tank_fx"]) < 0.01 * RHO_G * DEPTH * 0.9


def test_free_surface_stays_at_the_still_level(symplectic):
    _, g = symplectic
    assert abs(g["level_eta"]) < DP / 2


def test_water_stays_at_rest_and_nothing_is_lost(symplectic):
    model, _ = symplectic
    f = model.fluid()
    assert np.hypot(f["vx"], f["vz"]).max() < 0.03 * np.sqrt(9.81 * DEPTH)
    assert model.engine.removed() == {"out_of_domain": 0, "non_finite": 0,
                                      "density_out_of_range": 0}


def test_verlet_keeps_the_tank_still():
    model, g = _run(integrator="verlet")
    f = model.fluid()
    assert g["bed_p"] == pytest.approx(RHO_G * 0.9 * DEPTH, rel=0.03)
    assert abs(g["level_eta"]) < DP / 2
    assert np.hypot(f["vx"], f["vz"]).max() < 0.03 * np.sqrt(9.81 * DEPTH)


def test_molteni_diffusion_is_stable_with_its_known_hydrostatic_bias():
    # Without the hydrostatic correction the Molteni-Colagrossi term diffuses the hydrostatic
    # density gradient itself, lowering the bed pressure by a few percent (Fourtakas et al. 2019
    # section 3, the reason their form is the default); measured here: -4.8 % after 2 s.
    model, g = _run(densitydt="molteni")
    f = model.fluid()
    assert g["bed_p"] == pytest.approx(RHO_G * 0.9 * DEPTH, rel=0.07)
    assert g["bed_p"] < RHO_G * 0.9 * DEPTH
    assert np.hypot(f["vx"], f["vz"]).max() < 0.03 * np.sqrt(9.81 * DEPTH)


def test_laminar_viscosity_keeps_the_tank_still_and_limits_dt():
    # Water's own viscosity: still tank stays hydrostatic.
    model, g = _run(viscotype="laminar", visco=1e-6)
    assert g["bed_p"] == pytest.approx(RHO_G * 0.9 * DEPTH, rel=0.03)
    # A very viscous fluid: the viscous limit dt <= cfl h^2 / (8 nu) governs the step.
    case = validate_case(tank_case(depth=DEPTH, length=0.9, dp=DP, tmax=0.01,
                                   viscotype="laminar", visco=1.0))
    viscous = SPHModel(case)
    viscous.advance_to(0.002)
    h = viscous.setup.h
    assert viscous.engine.dt_next == pytest.approx(0.2 * h * h / 8.0, rel=1e-6)
