"""Wave theory against analytic limits, published relations and an independent nonlinear solver."""

import re
import warnings
from types import SimpleNamespace

import numpy as np
import pytest

from hybridflume.waves.bound import bound_long_wave, difference_coefficient, longuet_higgins_stewart
from hybridflume.waves.dispersion import G, wavelength, wavenumber
from hybridflume.waves.paddle import (
    IrregularPaddle,
    RegularPaddle,
    WaveWarning,
    biesel_height_to_stroke,
    check_regular_wave,
    madsen_second_order_amplitude,
    ramp,
)
from hybridflume.waves.solitary import SolitaryPaddle
from hybridflume.waves.spectra import (
    Components,
    Spectrum,
    discretise,
    generated_band,
    pierson_moskowitz,
)
from hybridflume.waves.stokes import StokesWave


def test_dispersion_residual_for_any_kd():
    d = 0.66
    kd = np.logspace(-3, np.log10(50), 400)
    omega = np.sqrt(G * kd / d * np.tanh(kd))
    k = wavenumber(omega, d)
    assert np.max(np.abs(k * d - kd) / kd) < 1e-10
    assert np.max(np.abs(omega**2 - G * k * np.tanh(k * d)) / omega**2) < 1e-10


def test_dispersion_limits():
    assert wavenumber(2.0, 1000.0) == pytest.approx(4.0 / G, rel=1e-12)          # deep water
    assert wavenumber(0.01, 1.0) == pytest.approx(0.01 / np.sqrt(G), rel=1e-5)   # shallow water
    # Seed Wave #1 (T = 2 s, d = 0.66 m): 9.81 k tanh(0.66 k) = pi^2 by hand gives k = 1.389 rad/m.
    assert wavelength(2.0, 0.66) == pytest.approx(2 * np.pi / 1.389, rel=2e-4)


def test_stokes_second_order_against_fenton_stream_function():
    # Stokes 2nd order leaves an O(H^3) error against the converged stream-function solution:
    # halving H divides it by about 8, where linear theory's O(H^2) error divides by 4.
    raschii = pytest.importorskip("raschii")
    d, L = 0.66, 4.524
    k = 2 * np.pi / L
    period = 2 * np.pi / np.sqrt(G * k * np.tanh(k * d))
    x = np.linspace(0, L, 200, endpoint=False)
    errors = {}
    for H in (0.04, 0.02):
        fenton = raschii.FentonWave(height=H, depth=d, length=L, N=20)
        eta_f = fenton.surface_elevation(x, 0.0) - d
        eta_f -= eta_f.mean()
        wave = StokesWave(H, period, d)
        errors[H] = [np.max(np.abs(wave.eta(x, 0.0, order) - eta_f)) for order in (1, 2)]
    ratio_linear = errors[0.04][0] / errors[0.02][0]
    ratio_stokes = errors[0.04][1] / errors[0.02][1]
    assert 3.5 < ratio_linear < 4.5
    assert 7.0 < ratio_stokes < 9.0
    assert errors[0.04][1] < 0.2 * errors[0.04][0]


def test_stokes_velocity_satisfies_continuity_and_kinematics():
    wave = StokesWave(0.15, 2.0, 0.66)
    x, z, h = 1.3, -0.3, 1e-5
    du = (wave.velocity(x + h, z, 0.4)[0] - wave.velocity(x - h, z, 0.4)[0]) / (2 * h)
    dw = (wave.velocity(x, z + h, 0.4)[1] - wave.velocity(x, z - h, 0.4)[1]) / (2 * h)
    assert abs(du + dw) < 1e-6 * abs(du)
    assert wave.velocity(x, -0.66, 0.4)[1] == pytest.approx(0.0, abs=1e-15)  # no flow through bed


def test_biesel_transfer_function():
    assert biesel_height_to_stroke(1e-4) == pytest.approx(1e-4, rel=1e-6)   # shallow: H/S0 = kd
    assert biesel_height_to_stroke(20.0) == pytest.approx(2.0, rel=1e-9)    # deep: H/S0 = 2
    # kd = 1: 2 sinh^2(1) / (sinh(1) cosh(1) + 1) = 0.98180
    assert biesel_height_to_stroke(1.0) == pytest.approx(0.98180, abs=5e-5)


def test_madsen_term_for_seed_wave_1():
    # H = 0.15 m, T = 2 s, d = 0.66 m, by hand: kd = 0.9166, m1 = 0.9045, second-harmonic
    # amplitude H^2/(32 d) (3 cosh(kd)/sinh^3(kd) - 2/m1) = 1.0653e-3 (3.7568 - 2.2112) = 1.647 mm.
    paddle = RegularPaddle(0.15, 2.0, 0.66, order=2)
    assert paddle.kd == pytest.approx(0.9166, abs=1e-3)
    assert madsen_second_order_amplitude(0.15, 0.66, paddle.kd) == pytest.approx(1.647e-3, rel=0.01)
    assert paddle.stroke == pytest.approx(0.15 / biesel_height_to_stroke(paddle.kd))


def test_wave_warnings():
    with pytest.warns(WaveWarning, match="Ursell"):
        check_regular_wave(0.10, 3.0, 0.3, order=2)
    with pytest.warns(WaveWarning, match="McCowan"):
        check_regular_wave(0.25, 3.0, 0.3, order=1)
    with pytest.warns(WaveWarning, match="Miche"):
        check_regular_wave(0.3, 0.8, 2.0, order=1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert check_regular_wave(0.15, 2.0, 0.66, order=2) == []   # seed Wave #1 is fine


def test_ramp_and_paddle_velocity_are_consistent():
    paddle = RegularPaddle(0.15, 2.0, 0.66, order=2, ramp_time=4.0)
    t = np.linspace(0.01, 8.0, 800)
    h = 1e-6
    fd = (paddle.displacement(t + h) - paddle.displacement(t - h)) / (2 * h)
    np.testing.assert_allclose(paddle.velocity(t), fd, atol=1e-6)
    assert paddle.displacement(0.0) == 0.0 and paddle.velocity(0.0) == 0.0
    r, _ = ramp(np.array([0.0, 2.0, 4.0, 9.0]), 4.0)
    np.testing.assert_allclose(r, [0.0, 0.5, 1.0, 1.0])


def test_irregular_paddle_velocity_matches_displacement():
    comps = discretise(Spectrum(0.1, 2.0), 32, "uneven", seed=1)
    paddle = IrregularPaddle(comps, 0.66, ramp_time=3.0)
    t = np.linspace(0.0, 20.0, 401)
    fd = (paddle.displacement(t + 1e-6) - paddle.displacement(t - 1e-6)) / 2e-6
    np.testing.assert_allclose(paddle.velocity(t), fd, atol=1e-6)


def test_irregular_paddle_target_elevation_travels_at_the_group_velocity():
    comps = discretise(Spectrum(0.1, 2.0), 32, "uneven", seed=1)
    paddle = IrregularPaddle(comps, 0.66, ramp_time=3.0)
    t = np.linspace(0.0, 30.0, 3001)
    np.testing.assert_allclose(paddle.elevation(0.0, t), ramp(t, 3.0)[0] * comps.eta(t),
                               atol=1e-12)
    # One component: silent until x / cg, cg = dw/dk from the dispersion relation itself.
    f, x = 0.8, 12.0
    one = IrregularPaddle(Components(np.array([f]), np.array([0.01]), np.array([0.05]),
                                     np.array([0.3])), 0.66, ramp_time=3.0)
    w = 2 * np.pi * f
    cg = 2e-6 / (wavenumber(w + 1e-6, 0.66) - wavenumber(w - 1e-6, 0.66))
    eta = one.elevation(x, t)
    assert t[np.argmax(eta != 0.0)] == pytest.approx(x / cg, abs=0.011)
    late = t > x / cg + 3.0
    np.testing.assert_allclose(eta[late], 0.05 * np.cos(w * t[late] - wavenumber(w, 0.66) * x
                                                         + 0.3), atol=1e-12)


def test_goring_solitary_paddle_travels_its_stroke():
    paddle = SolitaryPaddle(height=0.1, depth=0.5)
    t = np.linspace(0.0, paddle.duration, 400)
    x = paddle.displacement(t)
    assert np.all(np.diff(x) >= 0)
    assert x[-1] == pytest.approx(paddle.stroke, rel=0.01)   # S = sqrt(16 H d / 3)


def test_spectra_integrate_to_hm0():
    for spectrum in (Spectrum(0.1, 2.0, gamma=3.3), pierson_moskowitz(0.1, 2.0),
                     Spectrum(2.0, 9.0, gamma=7.0)):
        assert spectrum.energy(1e-4, 50.0 / spectrum.tp) == pytest.approx(
            spectrum.hm0**2 / 16, rel=1e-3)
    # The JONSWAP peak is gamma times sharper than Pierson-Moskowitz of the same Hm0 shape factor.
    j, pm = Spectrum(0.1, 2.0), pierson_moskowitz(0.1, 2.0)
    assert j.density(0.5) > 1.5 * pm.density(0.5)


@pytest.mark.parametrize("method", ["uniform", "uneven", "cosine_stretched", "energy_stretched"])
def test_discretisations_reproduce_hm0_and_tp(method):
    spectrum = Spectrum(0.1, 2.0)
    for seed in range(5):
        c = discretise(spectrum, 64, method, seed=seed)
        assert c.hm0 == pytest.approx(0.1, rel=0.01)
        assert c.peak_period == pytest.approx(2.0, rel=0.02)
        assert np.all(c.bandwidth > 0)
        assert c.frequency.min() > 0.25 and c.frequency.max() < 1.5


def test_energy_stretched_bins_limit_neighbouring_widths():
    c = discretise(Spectrum(0.1, 2.0), 64, "energy_stretched")
    df = (1.5 - 0.25) / 64
    assert np.max(np.abs(np.diff(c.bandwidth))) <= 2 * df * (1 + 1e-9)
    energy = c.amplitude**2 / 2
    equal = np.abs(energy / np.median(energy) - 1) < 0.01
    assert equal.mean() > 0.8   # equal energy wherever the width limit does not bind


def test_same_seed_same_sea_state():
    s = Spectrum(0.1, 2.0)
    a, b = discretise(s, 64, "uneven", seed=42), discretise(s, 64, "uneven", seed=42)
    np.testing.assert_array_equal(a.phase, b.phase)
    np.testing.assert_array_equal(a.frequency, b.frequency)
    assert not np.array_equal(a.phase, discretise(s, 64, "uneven", seed=43).phase)
    # PCG64 is specified bit for bit: the first phase of seed 42 is fixed on every platform.
    first = np.random.Generator(np.random.PCG64(42)).uniform(0, 2 * np.pi)
    assert a.phase[0] == first


def test_bound_wave_of_a_bichromatic_pair_matches_longuet_higgins_stewart():
    d = 0.66
    for f in (0.3, 0.5, 1.0):
        f1, f2 = 1.01 * f, 0.99 * f
        assert difference_coefficient(f1, f2, d) == pytest.approx(longuet_higgins_stewart(f, d),
                                                                  rel=0.01)
    # The series: lowest under the group's highest waves, at the difference frequency.
    pair = Components(frequency=np.array([0.49, 0.51]), bandwidth=np.array([0.02, 0.02]),
                      amplitude=np.array([0.03, 0.03]), phase=np.zeros(2))
    t = np.linspace(0, 50, 5001)
    eta2 = bound_long_wave(pair, d, t)
    expected = longuet_higgins_stewart(0.5, d) * 0.03 * 0.03 * np.cos(2 * np.pi * 0.02 * t)
    np.testing.assert_allclose(eta2, expected, atol=0.01 * np.abs(expected).max())
    assert eta2[0] < 0  # t = 0: both components in phase, highest waves, set-down


def test_subharmonic_paddle_supplies_the_bound_wave_volume_flux():
    """At second order the volume flux through x = 0 of a piston is d dX2/dt + d(X1 eta1)/dt
    (its excursion carries the surface with it); at the difference frequency it must equal the
    bound wave's flux (dw/dk) eta2-, so that no free long wave is needed to balance it."""
    d = 0.66
    pair = Components(frequency=np.array([0.5, 0.55]), bandwidth=np.array([0.05, 0.05]),
                      amplitude=np.array([0.04, 0.03]), phase=np.array([0.3, 1.9]))
    t = np.linspace(0.0, 20.0, 4000, endpoint=False)   # whole periods of 0.5, 0.55, 0.05 Hz
    first = IrregularPaddle(pair, d, order=1)
    x1 = first.displacement(t)
    x2 = IrregularPaddle(pair, d, order=2).displacement(t) - x1
    spectrum = np.fft.rfft(x1 * pair.eta(t))
    spectrum[np.fft.rfftfreq(len(t), t[1] - t[0]) > 0.25] = 0.0   # its sub-harmonic part
    carried = np.fft.irfft(spectrum, len(t))
    k = wavenumber(2 * np.pi * pair.frequency, d)
    celerity = 2 * np.pi * 0.05 / (k[1] - k[0])
    omega = 2 * np.pi * 0.05
    # d X2 + X1 eta1 = int (dw/dk) eta2- dt; eta2- = A cos(w t + p) integrates to A/w sin(..).
    eta2 = bound_long_wave(pair, d, t)
    eta2_quarter = bound_long_wave(pair, d, t - 0.25 / 0.05)   # cos shifted to sin
    np.testing.assert_allclose(d * x2 + carried, celerity / omega * eta2_quarter,
                               atol=1e-3 * np.abs(d * x2).max())
    assert np.abs(eta2).max() > 1e-4 and np.abs(x2).max() > 0.1 * np.abs(x1).max()


def test_series_paddle_reproduces_a_smooth_motion(tmp_path):
    from hybridflume.waves.paddle import SeriesPaddle

    t = np.linspace(0.0, 10.0, 501)
    e = 0.05 * np.sin(2 * np.pi * t / 2.0) * (1 - np.exp(-t))
    path = tmp_path / "paddle.txt"
    np.savetxt(path, np.column_stack([t, e]), header="t [s]  e [m]")
    paddle = SeriesPaddle.from_file(path)
    tt = np.linspace(0.5, 9.5, 97)
    exact_v = 0.05 * (np.pi * np.cos(np.pi * tt) * (1 - np.exp(-tt))
                      + np.sin(np.pi * tt) * np.exp(-tt))
    np.testing.assert_allclose(paddle.displacement(tt),
                               0.05 * np.sin(np.pi * tt) * (1 - np.exp(-tt)), atol=1e-7)
    np.testing.assert_allclose(paddle.velocity(tt), exact_v, atol=1e-5)
    assert paddle.velocity(11.0) == 0.0 and paddle.displacement(11.0) == pytest.approx(e[-1])
    with pytest.raises(ValueError, match="increase strictly"):
        SeriesPaddle([0, 1, 1, 2], [0, 0, 0, 0])


def test_check_says_what_the_components_of_a_sea_carry():
    # Issue 31's case: JONSWAP Hm0 0.15 m, Tp 2 s; the 100 components over 0.25-1.5 Hz (0.5-3
    # fp) carry 0.1492 m, the energy of the tails beyond them being left out.
    sea = SimpleNamespace(hm0=0.15, tp=2.0, gamma=3.3, components=100,
                          discretisation="uneven", seed=0)
    text = generated_band(sea)
    assert "over 0.25 .. 1.5 Hz carry Hm0 = 0.1492 m of the 0.15 m asked" in text, text
    share = float(re.search(r"spectrum's ([\d.]+) % of energy", text).group(1)) / 100
    inside = Spectrum(0.15, 2.0, gamma=3.3).energy(0.25, 1.5) * 16 / 0.15**2
    assert share == pytest.approx(1 - inside, abs=5e-4)
