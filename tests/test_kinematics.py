"""One kinematics interface: theory (Stokes, stream function, irregular), the wave model's
export and SWASH's TABLE output all answer eta(x, t), u, w(x, z, t) and layer means."""

from pathlib import Path

import numpy as np
import pytest

from hybridflume.coupling.records import LayeredRecord, interpolation_bound
from hybridflume.io.gauges_nc import kinematics_writer
from hybridflume.waves.bound import bound_long_wave
from hybridflume.waves.kinematics import (
    StreamFunctionKinematics,
    irregular_kinematics,
    layer_average,
    stokes_kinematics,
)
from hybridflume.waves.spectra import Spectrum, discretise
from hybridflume.waves.stokes import StokesWave

H, T, D = 0.15, 2.0, 0.66
REPO = Path(__file__).resolve().parents[1]
SWASH = REPO / ".." / "shared" / "validation" / "swash_output" / "swash701_case1_3layers"
SWASH_BUNDLED = REPO / "validation" / "data" / "swash_output" / "swash701_regular_2layers"
RNG = np.random.default_rng(7)


def _points(n=400, x=(0.0, 10.0), t=(0.0, 20.0)):
    return (RNG.uniform(*x, n), RNG.uniform(-D, -0.01, n), RNG.uniform(*t, n))


def test_stokes_modes_are_stokes_second_order():
    x, z, t = _points()
    kin = stokes_kinematics(H, T, D, x0=1.5)
    wave = StokesWave(H, T, D)
    np.testing.assert_allclose(kin.eta(x, t), wave.eta(x - 1.5, t), atol=1e-13)
    u, w = kin.velocity(x, z, t)
    u_ref, w_ref = wave.velocity(x - 1.5, z, t)
    np.testing.assert_allclose(u, u_ref, atol=1e-13)
    np.testing.assert_allclose(w, w_ref, atol=1e-13)


@pytest.mark.parametrize("layers", [1, 2, 3, 5])
def test_exact_layer_means_equal_the_quadrature_of_the_profile(layers):
    kin = stokes_kinematics(H, T, D)
    x, _, t = _points(50)
    np.testing.assert_allclose(kin.layer_velocity(x, t, layers),
                               layer_average(kin, x, t, layers, D), atol=1e-12)
    # The boundary signal is the same layer means at x0.
    omega, phase, eta_amp, u_amp, _ = kin.harmonics(layers)
    tt = np.linspace(0, 4, 9)
    np.testing.assert_allclose(np.cos(np.outer(tt, omega) + phase) @ u_amp,
                               kin.layer_velocity(0.0, tt, layers), atol=1e-13)


def test_irregular_sea_with_its_bound_long_wave_conserves_mass():
    comps = discretise(Spectrum(0.1, 2.0), 24, "uneven", seed=2)
    kin = irregular_kinematics(comps, D, order=2)
    t = np.linspace(5.0, 30.0, 200)
    np.testing.assert_allclose(kin.eta(0.0, t), comps.eta(t) + bound_long_wave(comps, D, t),
                               atol=1e-12)
    # Continuity du/dx + dw/dz = 0 for every mode, the depth-uniform long wave included, and
    # no flow through the bed.
    x, z, t = _points(200)
    e = 1e-5
    dudx = (kin.velocity(x + e, z, t)[0] - kin.velocity(x - e, z, t)[0]) / (2 * e)
    dwdz = (kin.velocity(x, z + e, t)[1] - kin.velocity(x, z - e, t)[1]) / (2 * e)
    assert np.abs(dudx + dwdz).max() < 1e-6 * np.abs(dudx).max()
    assert np.abs(kin.velocity(x, -D, t)[1]).max() < 1e-14


def test_stream_function_wave_of_low_steepness_is_stokes():
    """Fenton's wave (raschii) at H/L 0.4 % agrees with Stokes 2nd order to the third-order
    terms, a fraction (kH)^2 of the amplitude; steep, it departs."""
    x, z, t = _points(200)
    small = StreamFunctionKinematics(0.02, T, D, order=12)
    stokes = stokes_kinematics(0.02, T, D)
    assert np.abs(small.eta(x, t) - stokes.eta(x, t)).max() < 0.01 * 0.01
    u, w = small.velocity(x, z, t)
    u_s, w_s = stokes.velocity(x, z, t)
    assert np.abs(u - u_s).max() < 0.02 * np.abs(u_s).max()
    assert np.abs(w - w_s).max() < 0.02 * np.abs(w_s).max()
    # Steep, it is still the wave asked for: height H, mass conserved, no flow through the bed.
    steep = StreamFunctionKinematics(H, T, D, order=12)
    length = steep.wave.length
    surface = steep.eta(np.linspace(0.0, length, 2001), 0.0)
    assert np.ptp(surface) == pytest.approx(H, rel=1e-6)
    e = 1e-5
    dudx = (steep.velocity(x + e, z, t)[0] - steep.velocity(x - e, z, t)[0]) / (2 * e)
    dwdz = (steep.velocity(x, z + e, t)[1] - steep.velocity(x, z - e, t)[1]) / (2 * e)
    assert np.abs(dudx + dwdz).max() < 1e-5 * np.abs(dudx).max()
    assert np.abs(steep.velocity(x, -D, t)[1]).max() < 1e-12
    assert steep.layer_velocity(1.0, 0.3, 3).shape == (3,)


def _write_stokes_record(path, x, t, layers):
    """Stokes 2nd order in the wave model's export format: layer means over sigma layers of
    the column -d .. eta (by quadrature), w at the sigma interfaces."""
    kin = stokes_kinematics(H, T, D)
    writer = kinematics_writer(path, x, np.full(len(x), D), layers, {"source": "test"})
    nodes, weights = np.polynomial.legendre.leggauss(12)
    for tn in t:
        eta = kin.eta(x, tn)
        column = D + eta
        u_k = np.zeros((len(x), layers))
        for k in range(layers):
            z = -D + column[:, None] * (k + 0.5 + 0.5 * nodes) / layers
            u_k[:, k] = 0.5 * np.sum(kin.velocity(x[:, None], z, tn)[0] * weights, axis=1)
        faces = -D + column[:, None] * np.arange(layers + 1) / layers
        w = kin.velocity(x[:, None], faces, tn)[1]
        writer.append(tn, {"eta": eta, "u_k": u_k[:, ::-1], "w": w[:, ::-1]})
    writer.close()


def test_the_flux_of_a_harmonic_sea_balances_its_surface_and_is_its_layers_at_first_order():
    # The AWAS target's flux (`sph.awas`): dq/dx = -d(eta)/dt for every mode, the bound long
    # wave included, and for the linear sea the depth-averaged velocity times d.
    comps = discretise(Spectrum(0.1, 2.0), 24, "uneven", seed=2)
    kin = irregular_kinematics(comps, D, order=2)
    x, _, t = _points(200)
    e = 1e-5
    dqdx = (kin.flux(x + e, t) - kin.flux(x - e, t)) / (2 * e)
    detadt = (kin.eta(x, t + e) - kin.eta(x, t - e)) / (2 * e)
    assert np.abs(dqdx + detadt).max() < 1e-6 * np.abs(detadt).max()
    linear = irregular_kinematics(comps, D, order=1)
    np.testing.assert_allclose(linear.flux(x, t), D * linear.layer_velocity(x, t, 1)[..., 0],
                               atol=1e-12)
    # Stokes: its second harmonic moves with the wave, so the flux is c eta.
    stokes, wave = stokes_kinematics(H, T, D), StokesWave(H, T, D)
    np.testing.assert_allclose(stokes.flux(x, t), wave.omega / wave.k * stokes.eta(x, t),
                               atol=1e-12)


def test_stokes_written_as_an_export_and_read_back_is_stokes_within_the_bound(tmp_path):
    dx, dt, layers = 0.05, 0.02, 8
    x = np.arange(0.0, 6.0 + 1e-9, dx)
    t = np.arange(0.0, 6.0 + 1e-9, dt)
    _write_stokes_record(tmp_path / "kinematics.nc", x, t, layers)
    record = LayeredRecord.from_export(tmp_path / "kinematics.nc")
    kin = stokes_kinematics(H, T, D)
    wave = StokesWave(H, T, D)
    # Bounds of the second harmonic (2k, 2w) dominate; scales a and a w coth(kd).
    eta_bound, u_bound = interpolation_bound(2 * wave.k, 2 * wave.omega, dx, dt, D, layers)
    u_scale = 0.5 * H * wave.omega / np.tanh(wave.k * D)
    xs = RNG.uniform(0.5, 5.5, 500)
    ts = RNG.uniform(1.0, 5.0, 500)
    assert np.abs(record.eta(xs, ts) - kin.eta(xs, ts)).max() < eta_bound * 0.5 * H
    # Velocities inside the column (below the trough), where the record's profile applies.
    zs = RNG.uniform(-D + 0.02, -0.5 * H - 0.02, 500)
    u, w = record.velocity(xs, zs, ts)
    u_ref, w_ref = kin.velocity(xs, zs, ts)
    assert np.abs(u - u_ref).max() < u_bound * u_scale
    assert np.abs(w - w_ref).max() < u_bound * u_scale
    assert u_bound * u_scale < 0.02 * u_scale     # the bound itself is tight: 2 % of u
    # The record's flux, (d + eta) times its layers' mean, is the flux of the column it was
    # written from, bed to surface, to the interpolation's bound.
    nodes, weights = np.polynomial.legendre.leggauss(12)
    column = D + kin.eta(xs, ts)
    z = -D + column[:, None] * (0.5 + 0.5 * nodes)
    through = 0.5 * column * np.sum(kin.velocity(xs[:, None], z, ts[:, None])[0] * weights, 1)
    flux_scale = wave.omega / wave.k * 0.5 * H
    assert np.abs(record.flux(xs, ts) - through).max() < 2 * u_bound * flux_scale
    # Reading the layers upside down (bed for surface) would be far outside it.
    assert np.abs(u_ref - record.velocity(xs, -D - zs - 0.5 * H, ts)[0]).max() > \
        5 * u_bound * u_scale


def test_a_bundled_swash_stab_file_reads_back_as_that_runs_own_numbers():
    """SWASH 7.01, 2 layers, H = 0.15 m on 0.66 m (bundled): the STAB table read through the
    interface gives its own NOHEAD gauges' eta, its layer means, and a surface w that moves
    the surface (the kinematic condition)."""
    from hybridflume.io.swash import read_swash_output

    stab = read_swash_output(SWASH_BUNDLED / "INPUT", SWASH_BUNDLED / "velk_vz.tbl.gz")
    gauges = read_swash_output(SWASH_BUNDLED / "INPUT", SWASH_BUNDLED / "watl.tbl.gz")
    record = LayeredRecord(stab, 0.66)
    t = gauges["time"].values
    # To the digits the two tables print (their times too: eta moves 2e-7 m in 1e-6 s).
    for i, x in enumerate(gauges["x"].values):
        np.testing.assert_allclose(record.eta(x, t), gauges["eta"].values[:, i], atol=5e-7)
    n, i = 600, 2                                   # t = 30 s, x = 6 m
    x0, t0 = float(stab["x"][i]), float(stab["time"][n])
    np.testing.assert_allclose(record.layer_velocity(x0, t0, 2), stab["u_k"].values[n, i, ::-1],
                               atol=1e-12)
    late = np.arange(20.0, 40.0, 0.05)
    eta = record.eta(x0, late)
    w_surface = record.velocity(x0, eta, late)[1]
    assert np.corrcoef(np.gradient(eta, late), w_surface)[0, 1] > 0.95


needs_swash = pytest.mark.skipif(not SWASH.exists(), reason=f"SWASH output not found at {SWASH}")


@pytest.fixture(scope="module")
def swash_record():
    return LayeredRecord.from_swash(SWASH / "INPUT", SWASH / "zone_velk_vz.tbl", 0.8)


@needs_swash
def test_swash_stab_kinematics_read_back_are_that_runs_own_numbers(swash_record):
    from hybridflume.io.swash import read_swash_output

    gauges = read_swash_output(SWASH / "INPUT", SWASH / "watl.tbl")
    t = gauges["time"].values
    late = t >= 25.0
    for i, x in enumerate(gauges["x"].values):
        if not 2.0 <= x <= 10.0:
            continue
        eta = swash_record.eta(x, t[late])
        np.testing.assert_allclose(eta, gauges["eta"].values[late, i], atol=2e-6)
        assert 0.098 < eta.max() - eta.min() < 0.103        # H = 0.1 m, as SWASH's log says
    # At a record's own time and point the profile's mean over each layer is that layer's
    # u_k (the reconstruction preserves the means), and the layer means are the file's.
    from hybridflume.io.swash import read_table

    raw = read_table(SWASH / "zone_velk_vz.tbl", layers=3)
    n, i = 600, 20                                 # t = 30 s, x = 4 m
    x0, t0 = float(raw["x"][i]), float(raw["time"][n])
    eta0 = float(raw["eta"][n, i])
    nodes, weights = np.polynomial.legendre.leggauss(4)   # exact for the quadratic profile
    for k in range(3):                              # k = 0 at the surface
        sigma = 1 - (k + 0.5 - 0.5 * nodes) / 3
        u = swash_record.velocity(x0, -0.8 + sigma * (0.8 + eta0), t0)[0]
        assert 0.5 * np.sum(weights * u) == pytest.approx(float(raw["u_k"][n, i, k]), abs=1e-9)
    np.testing.assert_allclose(swash_record.layer_velocity(x0, t0, 3),
                               raw["u_k"].values[n, i, ::-1], atol=1e-12)


@needs_swash
def test_swash_surface_velocity_obeys_the_kinematic_condition(swash_record):
    t = np.arange(25.0, 40.0, 0.05)
    for x in (3.0, 6.55, 9.0):
        eta = swash_record.eta(x, t)
        w_surface = swash_record.velocity(x, eta, t)[1]
        deta = np.gradient(eta, t)
        assert np.corrcoef(deta, w_surface)[0, 1] > 0.98
        assert np.std(w_surface) == pytest.approx(np.std(deta), rel=0.1)


def test_a_wave_model_run_exports_kinematics_that_read_back_as_its_gauges(tmp_path):
    """`[wave_model] export`: the cells of a stretch written every interval; read back through
    the interface they are the run's own gauge values at a cell centre, and the generated
    wave is the Stokes wave asked for at the boundary."""
    import xarray as xr

    from hybridflume.case.schema import validate_case
    from hybridflume.runs import open_run

    case = validate_case({
        "solver": "wave_model", "numerics": {"tmax": 12.0},
        "domain": {"bathymetry": [[0.0, -D], [30.0, -D]], "x_max": 30.0},
        "wave_model": {"dx": 0.05, "layers": 3, "sponge_width": 10.0,
                       "export": {"x": [1.5, 3.0], "interval": 0.05},
                       "incident": {"type": "regular", "height": 0.05, "period": T}},
        "gauges": [{"name": "wg", "kind": "elevation", "x": 2.025},
                   {"name": "vg", "kind": "velocity", "x": 2.025, "z": -0.3}]})
    open_run(case, tmp_path / "run").run()
    record = LayeredRecord.from_export(tmp_path / "run" / "kinematics.nc")
    assert record.layers == 3 and record.x[0] >= 1.5 and record.x[-1] <= 3.0
    assert record.depth_x == pytest.approx(D)
    with xr.open_dataset(tmp_path / "run" / "gauges.nc", decode_times=False) as g:
        t, eta = g["time"].values, g["wg_eta"].values
        u_k = np.stack([g[f"vg_u_k{k}"].values for k in (3, 2, 1)], axis=-1)   # bed to top
    np.testing.assert_allclose(record.eta(2.025, t), eta, atol=1e-12)
    np.testing.assert_allclose(record.layer_velocity(2.025, t, 3), u_k, atol=1e-12)
    # Fully developed (after the 2 T ramp and the travel), the wave is the one generated.
    later = t > 8.0
    target = stokes_kinematics(0.05, T, D)
    assert np.ptp(record.eta(2.025, t[later])) == pytest.approx(0.05, rel=0.05)
    u_mid = record.velocity(2.025, -0.3, t[later])[0]
    assert np.ptp(u_mid) == pytest.approx(np.ptp(target.velocity(2.025, -0.3, t[later])[0]),
                                          rel=0.05)


def test_a_paddle_series_target_is_the_linear_wave_of_its_path():
    # A first-order regular paddle's path written as a series: the wave its Fourier
    # components make (Biesel's transfer per component) is the regular paddle's own linear
    # target, H/2 cos(w t - k (x - x0)), within 1 % of H over the series' span (measured:
    # 0.19 % of H, 159 components).
    from hybridflume.waves.kinematics import paddle_series_kinematics
    from hybridflume.waves.paddle import RegularPaddle, SeriesPaddle

    regular = RegularPaddle(0.1, 1.6, 0.8, order=1, ramp_time=3.2)
    t = np.arange(0.0, 32.0 + 1e-9, 0.02)
    series = SeriesPaddle(t, regular.displacement(t))
    kin = paddle_series_kinematics(series, 0.8, x0=1.0)
    target = stokes_kinematics(0.1, 1.6, 0.8, order=1, x0=1.0, ramp_time=3.2)
    ts = np.linspace(4.0, 30.0, 400)
    for x in (1.0, 1.2):
        assert np.abs(kin.eta(x, ts) - target.eta(x, ts)).max() < 0.01 * 0.1
