"""The surf zone: the wave model's vertical mixing, and its set-up against Battjes & Janssen."""

import numpy as np
import pytest
import xarray as xr

from hybridflume.analysis.spectral import spectral_parameters, variance_spectrum
from hybridflume.case.schema import validate_case
from hybridflume.case.setup import resolve_setup
from hybridflume.runs import run_to_end
from hybridflume.waves.dispersion import group_velocity_ratio, wavenumber
from hybridflume.waves.surf_zone import battjes_janssen, battjes_stive_gamma
from hybridflume.waves2dv import NonHydrostaticFlume

G, KAPPA = 9.81, 0.41


@pytest.mark.parametrize("layers", [2, 4])
def test_mixing_decays_a_layer_shear_by_the_mixing_length_law_and_keeps_the_mean(layers):
    # A uniform shear u(z) = U (2 sigma - 1) in a closed basin, at rest in the mean. With two
    # layers the one interface (mid-depth, l = kappa h / (2 sqrt 2)) gives
    # d(du)/dt = -2 kappa^2 du^2 / h, du(t) = du0 / (1 + 2 kappa^2 du0 t / h).
    depth, dx, U = 1.0, 0.5, 0.5
    flume = NonHydrostaticFlume(np.full(40, depth), dx, layers, sponge_width=0.0)
    sigma = (np.arange(layers) + 0.5) / layers
    u = np.tile(U * (2 * sigma - 1), (41, 1))
    u[[0, -1]] = 0.0
    flume.model.u = u.ravel()
    flume.advance_to(5.0)
    mid = flume.model.u.reshape(41, layers)[20]
    assert abs(mid.mean()) < 2e-3 * U   # the walls' flux tilts the surface a little
    if layers == 2:
        du0 = U
        expected = du0 / (1 + 2 * KAPPA**2 * du0 * 5.0 / depth)
        assert mid[1] - mid[0] == pytest.approx(expected, rel=0.01)   # 0.374 of 0.5
    else:
        assert np.all(np.diff(mid) > 0) and mid[-1] - mid[0] < 0.6 * (u[20, -1] - u[20, 0])


def test_battjes_janssen_without_breaking_is_linear_shoaling_and_set_down():
    # Small waves on a mild slope never break: Hrms by the energy flux, the mean level
    # -Hrms^2 k / (8 sinh 2kh) (Longuet-Higgins & Stewart 1962) with Hrms for H.
    fp, hrms0 = 0.5, 0.005

    def still(x):
        return 0.5 - x / 100.0

    sea = battjes_janssen(0.0, hrms0, fp, still, gamma=0.7, dx=0.5)
    omega = 2 * np.pi * fp
    for i in (10, 40, 80):
        h = still(sea.x[i])
        k0, k = wavenumber(omega, 0.5), wavenumber(omega, h)
        cg0 = group_velocity_ratio(k0 * 0.5) * omega / k0
        cg = group_velocity_ratio(k * h) * omega / k
        assert sea.hrms[i] == pytest.approx(hrms0 * np.sqrt(cg0 / cg), rel=1e-3)
        set_down = -sea.hrms[i] ** 2 * k / (8 * np.sinh(2 * k * h))
        set_down0 = -hrms0**2 * k0 / (8 * np.sinh(2 * k0 * 0.5))
        assert sea.setup[i] == pytest.approx(set_down - set_down0, rel=0.03)


def test_an_irregular_sea_on_a_1_30_beach_sets_the_level_up_as_battjes_janssen(tmp_path):
    # JONSWAP Hm0 0.1 m, Tp 2 s from d = 0.5 m onto 1:30 (lab scale of validation/foreshore),
    # 2 layers, dx 0.025 m, 100 Tp after 30 s. Measured: Hm0 +1.4 / +2.6 % of Battjes &
    # Janssen where it shoals (d 0.3 / 0.23 m; over 150 Tp +0.6 %), +8 .. +19 % in the surf
    # zone (the model breaks late at this dx; at dx 0.0125 m -5 .. +11 %); the mean level at
    # d = 0.067 / 0.05 m +2.4 / +3.6 mm against +4.9 / +6.2 mm. Without the vertical mixing the
    # bed layer ran offshore under an onshore surface layer and the surf zone drained: -27 /
    # -28 mm there.
    depth, toe, slope, hm0, tp = 0.5, 4.0, 30.0, 0.10, 2.0
    shore = toe + slope * depth
    gauges = [4.0, 10.0, 12.0, 17.0, 17.5]
    case = validate_case({
        "solver": "wave_model", "numerics": {"tmax": 230.0},
        "domain": {"bathymetry": [[0, -depth], [toe, -depth], [shore + 2.0, 2.0 / slope]],
                   "x_max": shore + 2.0},
        "wave_model": {"dx": 0.025, "layers": 2, "output_interval": 0.05,
                       "incident": {"type": "spectrum", "hm0": hm0, "tp": tp, "gamma": 3.3,
                                    "components": 100, "discretisation": "uneven", "seed": 3,
                                    "order": 2, "ramp_time": 2 * tp}},
        "gauges": [{"name": f"g{i}", "kind": "elevation", "x": x}
                   for i, x in enumerate(gauges)]})
    run_to_end(case, tmp_path, threads=1)
    with xr.open_dataset(tmp_path / "gauges.nc", decode_times=False) as ds:
        keep = ds["time"].values >= 30.0
        records = [ds[f"g{i}_eta"].values[keep] for i in range(len(gauges))]
    heights = [spectral_parameters(variance_spectrum(eta, 20.0, "welch", nperseg=1024),
                                   fmin=0.25, fmax=2.0).hm0 for eta in records]
    hrms0 = heights[0] / np.sqrt(2)
    bj = battjes_janssen(gauges[0], hrms0, 1 / tp, resolve_setup(case).depth,
                         battjes_stive_gamma(hrms0, tp))
    bj_hm0 = np.sqrt(2) * np.interp(gauges, bj.x, bj.hrms)
    bj_setup = np.interp(gauges, bj.x, bj.setup)
    np.testing.assert_allclose(heights[1:3], bj_hm0[1:3], rtol=0.04)
    assert np.all(np.asarray(heights[3:]) < 1.25 * bj_hm0[3:])
    for eta, reference in zip(records[3:], bj_setup[3:], strict=True):
        assert 0.4 * reference < eta.mean() < 1.3 * reference
