"""The resolved set-up: every derived number once, read by both models from the same place."""

import numpy as np
import pytest

from hybridflume.case.schema import validate_case
from hybridflume.case.setup import Setup, load_run_setup, resolve, resolve_setup
from hybridflume.sph import SPHModel
from hybridflume.waves.dispersion import wavenumber

from conftest import tank_case, wave1_case

G_STANDARD = 9.80665


def _channel(gravity: float) -> dict:
    return {"solver": "wave_model", "numerics": {"tmax": 4.0, "gravity": gravity},
            "domain": {"bathymetry": [[0.0, -0.66], [30.0, -0.66]], "x_max": 30.0},
            "wave_model": {"dx": 0.05, "layers": 2, "sponge_width": 8.0,
                           "incident": {"type": "regular", "height": 0.1, "period": 2.0}},
            "gauges": [{"name": "wg", "kind": "elevation", "x": 5.0}]}


def test_numbers_of_an_sph_case():
    case = validate_case(wave1_case(dp=0.04, coefh=1.5, gamma=7.15))
    setup, particles = resolve(case)
    h = 1.5 * np.sqrt(2) * 0.04
    assert setup.h == pytest.approx(h, rel=1e-15)
    assert setup.kernel_alpha == pytest.approx(7 / (4 * np.pi * h * h), rel=1e-15)
    # The lattice's highest column: 17 rows of dp, the lowest standing on the bed at -0.66 m.
    assert setup.d_max == pytest.approx(17 * 0.04, abs=1e-9)
    assert setup.c0 == pytest.approx(20 * np.sqrt(9.81 * 0.68), rel=1e-12)
    assert setup.B == pytest.approx(setup.c0**2 * 1000 / 7.15, rel=1e-12)
    assert setup.particle_mass == pytest.approx(1000 * 0.04**2)
    assert setup.boundary_layers == 5 and setup.piston_x == 0.0   # ceil(2 h / dp)
    assert setup.paddle_depth == pytest.approx(0.66)
    # The initial densities are the EOS inverted at the hydrostatic pressure, with this gamma.
    fluid = particles.type == 0
    p = setup.tait_pressure(particles.rho[fluid])
    assert p == pytest.approx(1000 * 9.81 * -particles.z[fluid], rel=2e-3, abs=1.0)


def test_bed_and_depth_anywhere():
    data = tank_case(depth=0.3, length=2.0)
    data["domain"]["bathymetry"] = [[0.0, -0.3], [1.0, -0.3], [2.0, -0.1]]
    setup = resolve_setup(validate_case(data))
    np.testing.assert_allclose(setup.bed([0.5, 1.5, 2.0]), [-0.3, -0.2, -0.1])
    np.testing.assert_allclose(setup.depth([0.5, 1.5]), [0.3, 0.2])


def test_a_run_directory_holds_its_set_up(tmp_path, small_run):
    from hybridflume.io.rundir import load_run_case

    case = load_run_case(small_run)
    stored = load_run_setup(small_run, case)
    assert stored == resolve_setup(case)
    assert Setup.from_json(stored.to_json()) == stored


def test_gravity_of_the_case_reaches_the_wave_model_boundary_and_core(tmp_path):
    from hybridflume.waves2dv.run import WaveModelRun

    run = WaveModelRun(validate_case(_channel(G_STANDARD)), tmp_path / "g")
    incident = run.flume.incident
    omega = 2 * np.pi / 2.0
    assert incident.k[0] == pytest.approx(wavenumber(omega, 0.66, G_STANDARD), rel=1e-12)
    assert incident.k[0] != pytest.approx(wavenumber(omega, 0.66, 9.81), rel=1e-5)
    assert run.flume.g == G_STANDARD and run.setup.g == G_STANDARD
    # The core steps with the same g: a still channel's long-wave speed, from dt_max.
    assert run.flume.dt_max == pytest.approx(0.5 * 0.05 / np.sqrt(G_STANDARD * 0.66), rel=1e-12)


def test_gravity_of_the_case_reaches_the_sph_engine_and_paddle():
    model = SPHModel(validate_case(wave1_case(dp=0.04, gravity=G_STANDARD)))
    assert model.params.gz == pytest.approx(-G_STANDARD, rel=1e-7)
    assert model.paddle.g == G_STANDARD


def test_gamma_of_the_case_is_the_eos_and_the_density_diffusion_of_the_engine():
    """gamma 7.15: the engine's pressure is the set-up's EOS, and its density-diffusion term
    takes the hydrostatic density difference of that same EOS out (Fourtakas et al. 2019):
    two particles at rest, one a distance dz below the other with the density the EOS gives
    at rho0 g dz, exchange no density, while Molteni's uncorrected term moves their whole
    difference. With the term's gamma 7 against the EOS's 7.15, 2 % of it would remain."""
    from hybridflume import _core
    from hybridflume.sph.model import make_params

    case = validate_case(tank_case(depth=0.3, length=0.6, dp=0.015, gamma=7.15))
    model = SPHModel(case)
    setup = model.setup
    a = model.engine.arrays()
    # float32 evaluates (rho/rho0)^gamma - 1 to about 1e-7: 0.1 Pa here, where gamma 7 would
    # be 2 % (40 Pa at the bed) off.
    np.testing.assert_allclose(model.engine.pressure(), setup.tait_pressure(a["rho"]),
                               rtol=0, atol=2e-6 * setup.B)
    dz = 1.2 * 0.015
    rho = np.array([setup.rho0, setup.hydrostatic_density(dz)], np.float32)
    exchanged = {}
    for ddt in ("fourtakas", "molteni"):
        pair_case = validate_case(tank_case(depth=0.3, length=0.6, dp=0.015, gamma=7.15,
                                            densitydt=ddt))
        params = make_params(pair_case, setup, model.particles)
        arrays = {"x": np.array([0.3, 0.3]), "z": np.array([-0.1, -0.1 - dz]),
                  "vx": np.zeros(2, np.float32), "vz": np.zeros(2, np.float32), "rho": rho,
                  "id": np.arange(2, dtype=np.int32), "type": np.zeros(2, np.uint8),
                  "body": np.zeros(2, np.int16), "tag": np.full(2, -1, np.int16)}
        engine = _core.Engine(params, arrays, nbodies=1, ntags=1)
        engine.evaluate()
        out = engine.arrays()
        exchanged[ddt] = float(out["drho"][np.argmax(out["z"])])   # the upper particle
    assert abs(exchanged["molteni"]) > 0
    assert abs(exchanged["fourtakas"]) < 3e-3 * abs(exchanged["molteni"])
