"""SPH wave generation against theory: seed appendix D Wave #1 (Altomare et al. 2017).

A piston generates regular waves H = 0.15 m, T = 2 s on d = 0.66 m (Madsen's 2nd-order paddle
motion); a damping zone from 11 m to the end wall at 15.5 m absorbs them. CI runs the coarse
H/dp = 3.75 (8.5k particles); `validation/wave1/` runs the finer ones. Checked here:
- the generated wave: its first harmonic 1-3 m from the paddle within 4 % of H/2;
- at WG1-3 (x = 6.0, 6.5, 7.1 m) the issue's criteria: their mean height within 5 % of H and the
  paper's Taylor targets for elevation and for velocity at VG (against the fully nonlinear
  wave);
- the damping zone's reflection coefficient at most the paper's 12.2 % (its Table 3).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from hybridflume.analysis.reflection import reflection_analysis
from hybridflume.analysis.spectral import harmonic_fit
from hybridflume.analysis.taylor import taylor_statistics
from hybridflume.analysis.zero_crossing import individual_waves
from hybridflume.case.schema import validate_case
from hybridflume.sph import SPHModel
from hybridflume.sph.gauges import GaugeSet
from hybridflume.waves.stokes import StokesWave

from conftest import WAVE1, PaperWave, wave1_case

H = WAVE1.height
SAMPLE = 0.02


def run_gauges(case) -> tuple[np.ndarray, dict[str, np.ndarray], float]:
    """Gauge records every SAMPLE seconds to tmax; returns (t, {variable: series}, wall)."""
    import time

    model = SPHModel(case)
    gauges = GaugeSet(case, model.setup, model.particles)
    times, values = [], []
    wall = time.perf_counter()
    for n in range(int(round(case.numerics.tmax / SAMPLE)) + 1):
        model.advance_to(n * SAMPLE)
        times.append(model.time)
        values.append(gauges.sample(model.engine))
    wall = time.perf_counter() - wall
    values = np.array(values)
    return np.array(times), {v.name: values[:, i] for i, v in enumerate(gauges.variables)}, wall


def wave_report(t, series, window: tuple[float, float], wave: PaperWave = WAVE1,
                theory=None) -> dict:
    """Heights, Taylor statistics against a wave theory (Stokes 2nd order unless `theory`, an
    object with eta(x, t) and velocity(x, z, t)), and Kr over a window of whole periods.

    The theory's phase is that of the paddle, eta = H/2 cos(k x - w t) + 2nd harmonic (the
    piston velocity, in phase with eta at x = 0, is dX/dt ~ cos(w t)); no phase is fitted."""
    # Resample onto a uniform grid: the recorded times are the first step at or after each
    # sample time.
    grid = np.arange(window[0], window[1], SAMPLE)
    at = {name: np.interp(grid, t, s) for name, s in series.items()}
    if theory is None:
        theory = StokesWave(wave.height, wave.period, wave.depth)
    report = {}
    for i, x in enumerate(wave.gauges):
        eta = at[f"wg{i + 1}_eta"]
        heights, _ = individual_waves(grid, eta)
        ts = taylor_statistics(eta, theory.eta(x, grid))
        report[f"wg{i + 1}"] = {"H": float(np.mean(heights)), "taylor": ts}
    u, w = theory.velocity(*wave.velocity_gauge, grid)
    report["vg_u"] = taylor_statistics(at["vg_u"], u)
    report["vg_w"] = taylor_statistics(at["vg_w"], w)
    eta = np.array([at[f"wg{i + 1}_eta"] for i in range(3)])
    ds = reflection_analysis(eta, wave.gauges, 1 / SAMPLE, wave.depth, fmin=0.8 / wave.period,
                             fmax=1.2 / wave.period)
    report["Kr"] = ds.attrs["Kr"]
    report["H_incident"] = ds.attrs["Hm0_incident"] / np.sqrt(2)  # a sine: Hm0 = sqrt(2) H
    return report


class StreamFunctionWave:
    """The fully nonlinear wave of a PaperWave's H and T (Rienecker & Fenton 1981, through
    raschii, N = 20) in the paddle's phase (crest at x = 0 at t = 0, as StokesWave). For Wave #1
    (H/d = 0.23, Ursell 10.7) it is 2.0 % longer than linear theory (L = 4.61 m against 4.52 m),
    so its phase at WG2 is 0.18 rad behind Stokes 2nd order's, and the SPH wave follows it."""

    def __init__(self, wave: PaperWave = WAVE1):
        import raschii

        self.depth = wave.depth
        self.wave = raschii.FentonWave(height=wave.height, depth=wave.depth,
                                       period=wave.period, N=20)

    def eta(self, x, t):
        return self.wave.surface_elevation(x, t, include_depth=False)

    def velocity(self, x, z, t):
        uw = self.wave.velocity(x, z + self.depth, t)  # raschii's z is above the bed
        return uw[..., 0], uw[..., 1]


def first_harmonic(t, records, window, period: float = WAVE1.period
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Amplitude and phase of the first harmonic of each record, fitted with the mean and the
    second harmonic over a window of whole periods."""
    grid = np.arange(*window, SAMPLE)
    amplitude, phase = harmonic_fit(grid, np.column_stack([np.interp(grid, t, r) for r in records]),
                                    [1 / period, 2 / period])
    return amplitude[0], phase[0]


NEAR = (1.0, 2.0, 3.0)


@pytest.mark.slow(seconds=240)
def test_wave1_generation_phase_and_damping_reflection():
    # Two periods from when the ramped front has passed WG3 (8 s with a ramp of one period;
    # the paper's 4 s ramp would cost two periods more of the suite's longest test).
    # coefsound 10 (the seed's appendix A section V) halves the steps of coefsound 20; the same
    # run at both (one sitting): WG1-3 heights 0.1467 / 0.1448 / 0.1449 m against 0.1463 /
    # 0.1431 / 0.1424, R 0.991-0.994 against 0.986-0.988, E'n 0.117-0.136 against 0.157-0.170,
    # Kr 0.015 against 0.019, near-paddle first harmonic 0.966 against 0.965 of H/2.
    wave = replace(WAVE1, ramp_time=WAVE1.period)
    window = (wave.developed_from, wave.developed_from + 2 * wave.period)
    data = wave1_case(dp=0.04, tmax=window[1], ramp_time=wave.ramp_time, coefsound=10.0)
    data["gauges"] += [{"name": f"near{x:g}", "kind": "elevation", "x": x} for x in NEAR]
    t, series, _ = run_gauges(validate_case(data))
    # Madsen's paddle makes a first harmonic of H/2 (its crest-to-trough height is then 3-5 %
    # above H at this Ursell number: the third-order part 2nd-order theory leaves out). Each
    # gauge also carries the partial standing wave of the damping zone's 3 % reflection, whose
    # period L/2 = 2.3 m the three gauges nearly span, so their mean is the paddle's check.
    amplitude, _ = first_harmonic(t, [series[f"near{x:g}_eta"] for x in NEAR], window)
    assert amplitude.mean() == pytest.approx(H / 2, rel=0.04), amplitude
    assert amplitude == pytest.approx(H / 2, rel=0.05), amplitude
    # The criteria at WG1-3: heights within 5 % of H, and the paper's Taylor targets
    # (R >= 0.97, E'n <= 0.25, std_n >= 0.85) for elevation and velocity, here against the fully
    # nonlinear wave of H and T, whose wavelength the SPH wave has (Stokes 2nd order's linear
    # wavelength puts it 0.2 rad out of phase at WG2: R 0.96 against it).
    report = wave_report(t, series, window, theory=StreamFunctionWave())
    for name in ("wg1", "wg2", "wg3", "vg_u", "vg_w"):
        ts = report[name]["taylor"] if name.startswith("wg") else report[name]
        assert ts.correlation >= 0.97 and ts.normalised_crmsd <= 0.25, (name, ts)
        assert ts.normalised_std >= 0.85, (name, ts)
    # Heights: the 5 % for the mean of WG1-3. Each gauge also sees the damping zone's
    # reflection, which moves its local height by up to 2 Kr H either way (Kr 1.5-1.9 % here),
    # and rounding alone moves a gauge's height by 2 % at this H/dp: 0.1458 m at WG3 before the
    # AVX2 pass, 0.1425 m after, with the mean 0.1453 and 0.1440 m (coefsound 20).
    heights = np.array([report[f"wg{i + 1}"]["H"] for i in range(3)])
    assert heights.mean() == pytest.approx(H, rel=0.05), report
    assert heights == pytest.approx(H, rel=0.05 + 2 * report["Kr"]), report
    assert report["Kr"] <= 0.122, report


def test_goring_paddle_makes_the_solitary_wave():
    # H/d = 0.3 on d = 0.2 m at d/dp = 10 (the breaking run-up case of
    # validation/synolakis_breaking, without its beach). Goring's paddle (waves.solitary) must
    # make the solitary wave: its height, its width at half height 2 arccosh(sqrt 2) / (kappa c)
    # in time, and its celerity c = sqrt(g (d + H)) (Boussinesq; Fenton's 1972 series gives
    # 0.2 % less at this height), the crest arriving when the paddle's theory says (at
    # mid-stroke at half the motion's duration). Measured at 0.8 / 1.1 / 1.4 m: heights +3.1 /
    # +2.2 / +2.2 %, widths -0.7 / -0.6 / +1.4 %, celerity -1.7 %, arrivals within 0.03 s.
    from hybridflume.waves.solitary import SolitaryPaddle

    depth, height, xs = 0.2, 0.06, (0.8, 1.1, 1.4)
    paddle = SolitaryPaddle(height, depth)
    # The tank ends 0.9 m past the last gauge: what the end wall reflects is back there after
    # the wave's half-height tail has passed (tmax).
    data = {"numerics": {"dp": depth / 10, "tmax": 2.2},
            "domain": {"bathymetry": [[-0.2, -depth], [2.3, -depth]], "x_min": -0.2,
                       "x_max": 2.3, "z_top": 0.2},
            "wavemaker": {"type": "solitary", "x": 0.0, "height": height},
            "gauges": [{"name": f"g{x:g}", "kind": "elevation", "x": x} for x in xs]}
    t, series, _ = run_gauges(validate_case(data))
    crests, arrivals, widths = [], [], []
    for x in xs:
        eta = series[f"g{x:g}_eta"]
        i = int(np.argmax(eta))
        a, b, c = eta[i - 1: i + 2]
        arrivals.append(t[i] + 0.5 * (a - c) / (a - 2 * b + c) * (t[i + 1] - t[i]))
        crests.append(b)
        up = np.nonzero(eta[:i] < b / 2)[0][-1]  # the last sample below half height, rising
        down = i + np.nonzero(eta[i:] < b / 2)[0][0]  # the first below it, falling
        widths.append(np.interp(b / 2, eta[[down, down - 1]], t[[down, down - 1]])
                      - np.interp(b / 2, eta[[up, up + 1]], t[[up, up + 1]]))
    assert crests == pytest.approx([height] * 3, rel=0.05)
    width = 2 * np.arccosh(np.sqrt(2.0)) / (paddle.kappa * paddle.celerity)
    assert widths == pytest.approx([width] * 3, rel=0.05), widths
    celerity = (xs[-1] - xs[0]) / (arrivals[-1] - arrivals[0])
    assert celerity == pytest.approx(paddle.celerity, rel=0.03)
    expected = 0.5 * paddle.duration + (np.array(xs) - 0.5 * paddle.stroke) / paddle.celerity
    assert arrivals == pytest.approx(expected, abs=0.05)
