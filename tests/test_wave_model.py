"""The multi-layer non-hydrostatic wave model: dispersion, standing waves, generation."""

import numpy as np
import pytest

from hybridflume import _core
from hybridflume.analysis.spectral import harmonic_fit
from hybridflume.waves.dispersion import wavenumber
from hybridflume.waves.kinematics import irregular_kinematics, stokes_kinematics
from hybridflume.waves2dv import NonHydrostaticFlume

G, D = 9.81, 1.0


def _core_params(nx: int, layers: int, dx: float, **settings):
    """The core's parameters set as the driver sets them (the core holds no defaults)."""
    p = _core.WaveModelParams()
    p.nx, p.layers, p.dx, p.g, p.min_depth, p.nonhydrostatic = nx, layers, dx, G, 1e-4, True
    for name, value in settings.items():
        setattr(p, name, value)
    return p


def _standing_wave(kd: float, layers: int, periods: int = 20, steps_per_period: int = 200):
    """Closed basin one wavelength long, initial cos(kx) surface: period and amplitude left."""
    k = kd / D
    L = 2 * np.pi / k
    n = 40
    p = _core_params(n, layers, L / n)
    model = _core.WaveModel(p, np.full(n, D))
    x = (np.arange(n) + 0.5) * L / n
    a = 1e-3 * D
    model.zeta = a * np.cos(k * x)
    period = 2 * np.pi / np.sqrt(G * k * np.tanh(kd))
    dt = period / steps_per_period
    t, eta = [], []
    closed = np.zeros(layers)
    for _ in range(periods * steps_per_period):
        model.step(dt, closed, closed)
        t.append(model.time)
        eta.append(model.zeta[0])
    t, eta = np.array(t), np.array(eta)
    i = np.nonzero((eta[:-1] < 0) & (eta[1:] >= 0))[0]
    crossings = t[i] - eta[i] * (t[i + 1] - t[i]) / (eta[i + 1] - eta[i])
    model_period = np.mean(np.diff(crossings))
    amplitude = np.abs(eta[-steps_per_period:]).max() / a
    return period / model_period, amplitude, np.sqrt(G * k**2 * D / (1 + kd**2 / 4))


@pytest.mark.parametrize("kd", [0.5, 1.0, 2.0, 3.0])
def test_one_layer_follows_the_keller_box_relation(kd):
    # K = 1 with the Keller box: omega^2 = g k^2 d / (1 + (kd)^2 / 4) (Zijlema & Stelling 2005).
    speed, _, keller = _standing_wave(kd, 1)
    omega_exact = np.sqrt(G * kd / D * np.tanh(kd))
    assert speed * omega_exact == pytest.approx(keller, rel=2e-3)


@pytest.mark.parametrize(("layers", "kd", "tolerance"), [
    (1, 0.5, 0.01), (1, 2.5, 0.03),          # SWASH manual table 5.1: K=1 1 % to 0.5, 3 % to 2.9
    (2, 1.0, 0.01), (2, 3.0, 0.01), (2, 7.0, 0.01),   # K=2 1 % to kd 7.7
    (3, 1.0, 0.01), (3, 7.0, 0.01),                   # K=3 1 % to kd 16.4 (tested to 7)
])
def test_phase_speed_against_linear_theory(layers, kd, tolerance):
    speed, amplitude, _ = _standing_wave(kd, layers)
    assert speed == pytest.approx(1.0, abs=tolerance)
    assert amplitude > 0.985   # amplitude held over 20 periods (loss below 1.5 %)


def test_hydrostatic_mode_is_the_shallow_water_limit():
    p = _core_params(40, 1, 0.5, nonhydrostatic=False)
    model = _core.WaveModel(p, np.full(40, D))
    x = (np.arange(40) + 0.5) * 0.5
    model.zeta = 1e-3 * np.cos(2 * np.pi * x / 20.0)
    model.step(0.01, np.zeros(1), np.zeros(1))
    assert np.all(model.q == 0.0)


def test_generated_regular_wave_height_and_absorbing_sponge():
    # Weakly reflective generation at the west, sponge of 3 L at the east.
    kd, layers = 1.0, 2
    k = kd / D
    L = 2 * np.pi / k
    period = 2 * np.pi / np.sqrt(G * k * np.tanh(kd))
    H = 2e-3
    flume = NonHydrostaticFlume(np.full(int(9 * 40), D), L / 40, layers,
                                stokes_kinematics(H, period, D, ramp_time=2 * period),
                                sponge_width=3 * L)
    gauges = np.linspace(L, 3 * L, 21)
    ds = flume.run(20 * period, gauges, period / 40)
    late = ds.sel(time=slice(12 * period, 20 * period))
    omega = 2 * np.pi / period
    t = late["time"].values
    amplitude, phase = harmonic_fit(t, late["eta"].values, [1 / period])
    heights = 2 * amplitude[0]
    assert np.mean(heights) == pytest.approx(H, rel=0.02)
    # A partial standing wave would modulate the height along x by 2 Kr.
    assert (heights.max() - heights.min()) / np.mean(heights) < 0.02
    k_model = np.polyfit(gauges, np.unwrap(phase[0]), 1)[0]
    assert k_model == pytest.approx(wavenumber(omega, D), rel=0.01)
    # The surface moves with the vertical velocity there (kinematic condition, linear waves).
    deta = np.gradient(late["eta"].values[:, 10], t)
    w_surface = late["w"].values[:, 10, 0]
    assert np.corrcoef(deta, w_surface)[0, 1] > 0.99
    assert np.std(w_surface) == pytest.approx(np.std(deta), rel=0.05)


@pytest.mark.parametrize("layers", [1, 2, 3])
def test_solitary_wave_keeps_its_height_over_20_depths(layers):
    # Boussinesq solitary wave H/d = 0.1 (waves.solitary) in a closed channel 60 d long.
    H, x0 = 0.1 * D, 10.0
    flume = NonHydrostaticFlume(np.full(1200, D), 0.05, layers, cfl=0.25)
    flume.set_solitary(H, x0)
    c = np.sqrt(G * (D + H))
    flume.advance_to(20 * D / c)
    zeta = flume.model.zeta
    assert zeta.max() == pytest.approx(H, rel=0.02)
    assert flume.x[np.argmax(zeta)] == pytest.approx(x0 + c * flume.model.time, abs=0.5 * D)


def test_jonswap_sea_reaches_the_gauge_with_its_hm0_and_tm10():
    from hybridflume.analysis.spectral import spectral_parameters, variance_spectrum
    from hybridflume.waves.spectra import Spectrum, discretise

    d, layers, tp = 0.66, 2, 2.0
    comps = discretise(Spectrum(0.05, tp), 100, "uneven", seed=11)
    flume = NonHydrostaticFlume(np.full(1200, d), 0.025, layers,
                                irregular_kinematics(comps, d, ramp_time=5.0),
                                sponge_width=10.0)
    ds = flume.run(230.0, [5.0], 0.05)
    # The gauge record and the incident signal over the same 200 s, analysed alike.
    window = slice(30.0, 230.0)
    record = ds["eta"].sel(time=window).values[:, 0]
    incident = flume.incident.eta(0.0, ds["time"].sel(time=window).values)

    def params(series):
        return spectral_parameters(variance_spectrum(series, 20.0, "welch", nperseg=1024),
                                   fmin=0.25, fmax=1.5)

    measured, target = params(record), params(incident)
    assert measured.hm0 == pytest.approx(target.hm0, rel=0.03)
    assert measured.tm_10 == pytest.approx(target.tm_10, rel=0.03)


def test_second_order_spectral_boundary_carries_the_bound_long_wave():
    # JONSWAP Hm0 = 0.08 m, Tp = 2.5 s on d = 0.4 m (kd about 0.6, a strong bound wave); the
    # elevation below fp/2 at two gauges against Hasselmann's bound wave of the same components.
    # The channel is long enough (80 m, 40 m sponge) that no reflected long wave is back
    # within the window. Measured: order 2 correlation 0.99-1.00, std 4.0-4.2 mm against
    # 4.7 mm; order 1 (free long waves of the first-order boundary) correlation -0.1-0.3.
    from scipy.signal import butter, sosfiltfilt

    from hybridflume.waves.bound import bound_long_wave
    from hybridflume.waves.spectra import Spectrum, discretise

    d, layers, tp, tmax, gauges = 0.4, 2, 2.5, 160.0, [5.0, 15.0]
    comps = discretise(Spectrum(0.08, tp), 100, "uneven", seed=3)
    low_pass = butter(4, 0.5 / tp / 10.0, output="sos")   # f < fp / 2 at 20 Hz sampling
    misfit = {}
    for order in (1, 2):
        incident = irregular_kinematics(comps, d, order, ramp_time=5.0,
                                        min_difference_frequency=1 / tmax)
        flume = NonHydrostaticFlume(np.full(1600, d), 0.05, layers, incident,
                                    sponge_width=40.0)
        ds = flume.run(tmax, gauges, 0.05)
        t = ds["time"].values
        window = (t > 30.0) & (t < 150.0)
        for n, x in enumerate(gauges):
            low = sosfiltfilt(low_pass, ds["eta"].values[:, n])[window]
            bound = sosfiltfilt(low_pass, bound_long_wave(comps, d, t, x, min_frequency=1 / tmax))
            low, bound = low - low.mean(), bound[window] - bound[window].mean()
            r = np.corrcoef(low, bound)[0, 1]
            misfit[order, x] = np.std(low - bound)
            if order == 2:
                assert r > 0.98
                assert np.std(low) == pytest.approx(np.std(bound), rel=0.2)
            else:
                assert r < 0.5
    for x in gauges:
        assert misfit[2, x] < 0.3 * misfit[1, x]


def test_manning_friction_decays_a_uniform_current():
    # Far from the walls a uniform current u0 over depth h only feels the bed:
    # du/dt = -g n^2 |u| u / h^(4/3), so u(t) = u0 / (1 + g n^2 u0 t / h^(4/3)).
    h, u0, n_manning, t_end = 0.5, 0.5, 0.05, 3.0
    p = _core_params(400, 1, 0.1, manning=n_manning, nonhydrostatic=False)
    model = _core.WaveModel(p, np.full(400, h))
    model.u = np.concatenate([[0.0], np.full(399, u0), [0.0]])
    model.advance_to(t_end, 0.2, 0.01)
    # Walls 20 m away: their signal needs 20 / sqrt(g h) = 9 s to reach the middle.
    expected = u0 / (1 + G * n_manning**2 * u0 * t_end / h ** (4 / 3))   # 8.5 % below u0
    assert model.u[200] == pytest.approx(expected, rel=0.01)


def _stoker_bore(h_left: float, h_right: float, g: float = G):
    """Stoker (1957) wet-bed dam break: the middle depth hm, its velocity um and the bore speed
    s from the rarefaction invariant um = 2 (sqrt(g hl) - sqrt(g hm)) and the bore's mass and
    momentum jumps s (hm - hr) = hm um, hm um (um - s) + g (hm^2 - hr^2) / 2 = 0."""
    from scipy.optimize import brentq

    def middle(hm):
        um = 2 * (np.sqrt(g * h_left) - np.sqrt(g * hm))
        s = hm * um / (hm - h_right)
        return hm * um * (um - s) + 0.5 * g * (hm**2 - h_right**2)

    hm = brentq(middle, h_right * (1 + 1e-9), h_left * (1 - 1e-9))
    um = 2 * (np.sqrt(g * h_left) - np.sqrt(g * hm))
    return hm, um, hm * um / (hm - h_right)


def test_breaking_bore_of_a_wet_bed_dam_break_follows_stoker():
    """hl = 1 m, hr = 0.2 m: a breaking bore (Froude 2.1). The hydrostatic front keeps the
    front hydrostatic and the momentum-conservative advection there gives the jump its speed."""
    hl, hr, t_end = 1.0, 0.2, 6.0
    hm, _, speed = _stoker_bore(hl, hr)
    flume = NonHydrostaticFlume(np.full(6000, hr), 0.01, 2, cfl=0.4)
    x = flume.x
    flume.model.zeta = (hl - hr) * 0.5 * (1 - np.tanh((x - 30.0) / 0.5))
    breaking = 0
    while flume.model.time < t_end - 1e-9:
        flume.advance_to(min(flume.model.time + 0.5, t_end))
        breaking = max(breaking, int(flume.model.breaking.sum()))
    h = flume.model.zeta + hr
    front = x[np.nonzero(h > 0.5 * (hm + hr))[0].max()]
    # The advective momentum form alone would conserve energy across the jump: 12 % slower.
    assert front - 30.0 == pytest.approx(speed * t_end, rel=0.04)
    plateau = h[(x > 30.0 + 0.2 * speed * t_end) & (x < 30.0 + 0.8 * speed * t_end)]
    assert np.median(plateau) == pytest.approx(hm, rel=0.03)
    assert breaking > 0


def test_a_velocity_gauge_reads_at_its_height_as_in_sph(tmp_path):
    # A wave-model velocity gauge at z reports u and w there, from the layers (the
    # mean-preserving profile and w linear between interfaces), the depth average beside
    # them: on a 2nd-order Stokes wave (H 0.05 m, T 1.5 s, d 0.4 m, 3 layers) u near the bed
    # and near the trough differ as cosh(k (z + d)) says, and the depth mean lies between.
    import xarray as xr

    from hybridflume.case.schema import validate_case
    from hybridflume.runs import open_run

    data = {"solver": "wave_model", "numerics": {"tmax": 8.0},
            "domain": {"bathymetry": [[0.0, -0.4], [12.0, -0.4]], "x_max": 12.0},
            "wave_model": {"dx": 0.02, "layers": 3, "sponge_width": 5.0, "breaking": False,
                           "output_interval": 0.02,
                           "incident": {"type": "regular", "height": 0.05, "period": 1.5}},
            "gauges": [{"name": "low", "kind": "velocity", "x": 3.0, "z": -0.35},
                       {"name": "high", "kind": "velocity", "x": 3.0, "z": -0.05}]}
    open_run(validate_case(data), tmp_path / "run", threads=1).run()
    with xr.open_dataset(tmp_path / "run" / "gauges.nc", decode_times=False) as ds:
        late = ds["time"].values > 5.0
        amp = {n: np.ptp(ds[f"{n}_u"].values[late]) / 2 for n in ("low", "high")}
        mean = np.ptp(ds["low_u_mean"].values[late]) / 2
        w_high = np.ptp(ds["high_w"].values[late]) / 2
    from hybridflume.waves.kinematics import stokes_kinematics

    theory = stokes_kinematics(0.05, 1.5, 0.4, 2)
    t = np.linspace(0.0, 1.5, 601)
    expected = {n: np.ptp(theory.velocity(3.0, z, t)[0]) / 2
                for n, z in (("low", -0.35), ("high", -0.05))}
    w_expected = np.ptp(theory.velocity(3.0, -0.05, t)[1]) / 2
    # Measured: the ratio 1.381 against Stokes' 1.365; w 0.0909 m/s against 0.0899.
    assert amp["high"] / amp["low"] == pytest.approx(expected["high"] / expected["low"],
                                                     rel=0.03)
    assert amp["low"] < mean < amp["high"]
    assert w_high == pytest.approx(w_expected, rel=0.1)


def test_a_steep_regular_wave_keeps_its_first_harmonic_and_stokes_bound_second_harmonic():
    # Issue 31, regular H 0.15 m, T 2 s on d 0.66 m (2 layers, dx 0.025 m, cfl 0.5), 2-20 m:
    # - first harmonic: first-order upwind face depths and momentum advection (Stelling &
    #   Duinmeijer 2003) diffused by |u| dx / 2, which grows with the wave: -1.6 % over 18 m
    #   (H 0.01 m 0.1 %). Limited second order: +0.45 %, and +0.76 % with the advection of w,
    #   whose explicit step adds 0.3 % (+0.31 % in all at dx 0.0125 m: it converges).
    # - second harmonic = bound + free: eta2 / (eta1^2 / |eta1|) = B + F exp(-i dk x), dk the
    #   beat of the free harmonic against the bound one. Without the advection of w the bound
    #   part was 0.87 of Stokes' (the vertical acceleration's own nonlinearity missing); with
    #   it 0.99, but with still-water layer means at the boundary a free harmonic of 0.15 of
    #   Stokes' bound beside it (0.05 with the moving sigma layers' velocity).
    height, period, depth = 0.15, 2.0, 0.66
    flume = NonHydrostaticFlume(np.full(1400, depth), 0.025, 2,
                                stokes_kinematics(height, period, depth, ramp_time=4.0, order=2),
                                sponge_width=13.57)
    xs = np.arange(2.0, 20.01, 0.25)
    late = flume.run(60.0, xs, 0.05).sel(time=slice(30.0, 59.99))  # 15 periods, whole
    amplitude, phase = harmonic_fit(late["time"].values, late["eta"].values,
                                    [1 / period, 2 / period])
    first, second = amplitude * np.exp(-1j * phase)  # a cos(w t - phi) = Re(a e^-i phi e^i w t)
    slope, mean = np.polyfit(xs - xs.mean(), np.abs(first), 1)
    assert abs(slope * 18.0 / mean) < 0.01, slope * 18.0 / mean
    assert mean == pytest.approx(height / 2, rel=0.02)

    k = wavenumber(2 * np.pi / period, depth)
    coth = 1 / np.tanh(k * depth)
    stokes = k * (height / 2) / 4 * coth * (3 * coth**2 - 1)  # a2 / a1 (Dean & Dalrymple 1991)
    ratio = second / (first**2 / np.abs(first))

    def fit(beat_length):
        basis = np.c_[np.ones_like(xs), np.exp(-2j * np.pi / beat_length * xs)]
        coef = np.linalg.lstsq(basis, ratio, rcond=None)[0]
        return np.abs(ratio - basis @ coef).std(), np.abs(coef)

    _, (bound, free) = min((fit(b) for b in np.arange(4.0, 7.0, 0.05)), key=lambda r: r[0])
    assert bound / stokes == pytest.approx(1.0, abs=0.03), bound / stokes
    assert free / stokes < 0.08, free / stokes


def test_a_steep_standing_wave_in_a_closed_basin_keeps_its_amplitude():
    # Issue 31: the vertical momentum equation without advection (dw/dt = -dq/dz) took the
    # standing wave's energy out of its mode: a = 0.07 m, one wavelength (4.524 m, kd 0.92) in a
    # closed basin on 0.66 m, 2 layers, dx 0.025 m, lost 38 % in 60 s (a = 0.01 m: 1.4 %). With
    # u dw/dx + omega dw/dz: -1.9 % (dx 0.05 / 0.0125 m: -2.2 / -1.5 %).
    depth, length, amplitude = 0.66, 4.524, 0.07
    flume = NonHydrostaticFlume(np.full(181, depth), length / 181, 2, None, sponge_width=0.0)
    mode = np.cos(2 * np.pi / length * flume.x)
    flume.model.zeta = amplitude * mode

    def envelope(t0):
        values = []
        for t in np.arange(t0, t0 + 4.0, 0.05):
            flume.advance_to(t)
            values.append(abs(2 * np.mean(np.asarray(flume.model.zeta) * mode)))
        return max(values)

    start = envelope(0.0)
    assert envelope(56.0) / start == pytest.approx(1.0, abs=0.04)


def test_the_generating_boundary_returns_the_waves_mass_flux(tmp_path):
    # Issue 31: the boundary imposed the waves' velocity without the return current, so the
    # flume (closed beyond its sponge) filled: regular H 0.15 m, T 2 s on d 0.66 m (the
    # wave_channel template, 2 layers) stood 1.0-1.1 mm above still water at 6-20 m, where
    # Stokes 2nd order's set-down is -H^2 k / (8 sinh 2kd) = -1.28 mm. With the current
    # -sum g a^2 / (2 c) / d (Dean & Dalrymple 1991 eq. 7.88) it reads -1.29 .. -1.40 mm.
    import xarray as xr

    from hybridflume.case.schema import validate_case
    from hybridflume.runs import open_run

    height, period, depth = 0.15, 2.0, 0.66
    xs = (6.0, 10.0, 15.0, 20.0)
    data = {"solver": "wave_model", "numerics": {"tmax": 60.0},
            "domain": {"bathymetry": [[0.0, -depth], [35.0, -depth]], "x_max": 35.0},
            "wave_model": {"dx": 0.025, "layers": 2, "sponge_width": 13.57,
                           "output_interval": 0.05, "profile_interval": 100.0,
                           "incident": {"type": "regular", "height": height, "period": period,
                                        "order": 2, "ramp_time": 4.0}},
            "gauges": [{"name": f"g{x:g}", "kind": "elevation", "x": x} for x in xs]}
    open_run(validate_case(data), tmp_path / "run", threads=1).run()
    k = wavenumber(2 * np.pi / period, depth)
    setdown = -height**2 * k / (8 * np.sinh(2 * k * depth))
    with xr.open_dataset(tmp_path / "run" / "gauges.nc", decode_times=False) as ds:
        late = ds["time"].values >= 30.0  # 15 periods, whole
        means = [float(ds[f"g{x:g}_eta"].values[late][:-1].mean()) for x in xs]
    assert means == pytest.approx([setdown] * len(xs), abs=3e-4), (means, setdown)
