"""Active wave absorption at the piston (seed appendix D eqs. 12-16): the closed-loop paddle
against its equations, with a stand-in for the measured surface."""

from __future__ import annotations

import numpy as np
import pytest

from hybridflume.case.schema import CaseError, validate_case
from hybridflume.sph.awas import AbsorbingPaddle, LongWaveLaw
from hybridflume.waves.paddle import RegularPaddle

G, DEPTH, H, T = 9.81, 0.66, 0.15, 2.0


def _no_flux(x, t):
    return 0.0


def paddle_with(measured, drift_limit=None, excursion=0.1, interval=0.0, delay=False):
    """A Wave #1 paddle with the long-wave law whose gauge, 0.1 m out, reads
    measured(x, t, target)."""
    paddle = RegularPaddle(H, T, DEPTH, 2, ramp_time=T)
    target = lambda x, t: 0.5 * H * np.sin(2 * np.pi * t / T)  # noqa: E731
    clock = {"t": 0.0}
    probe = lambda engine, x: (measured(x, clock["t"], target), 0.0)  # noqa: E731
    law = LongWaveLaw(DEPTH, G, 0.1 / np.sqrt(G * DEPTH) if delay else 0.0)
    awas = AbsorbingPaddle(paddle, target, _no_flux, probe, law, 0.0, 0.1, interval,
                           excursion, drift_limit, 5 * T)
    return awas, paddle, clock


def drive(awas, clock, t_end, dt=1e-3):
    """Rows (time after the step, e then, U_R over the step)."""
    t, path = 0.0, []
    while t < t_end - 1e-12:
        clock["t"] = t
        awas.velocity(t, dt, None)
        t += dt
        path.append((t, awas.e, awas.values[3]))
    return np.array(path)


def test_without_reflection_the_paddle_follows_its_signal():
    # eta_SPH = eta_I: U_R = 0, and the trapezoidal update (eq. 16) of U_C(t + dt) = U_I(t)
    # follows e(t) to O(dt): within 0.2 % of the stroke after 3 periods at dt = 1 ms.
    awas, paddle, clock = paddle_with(lambda x, t, target: target(x, t))
    path = drive(awas, clock, 3 * T)
    exact = paddle.displacement(path[:, 0])
    assert np.max(np.abs(path[:, 1] - exact)) < 2e-3 * paddle.stroke


def test_a_reflected_wave_moves_the_paddle_by_its_long_wave_velocity():
    # The surface 1 cm below its target: a reflected trough coming in, whose water moves
    # towards +x at 1 cm sqrt(g/d). U_R = (eta_I - eta_SPH) sqrt(g/d) (eqs. 12-13) is added to
    # the paddle's velocity, so the paddle moves with that water and lets the trough through.
    # Against the same paddle without reflection: the difference is U_R (t - dt/2), the
    # first step carrying half of it (U_C starts from rest).
    eta_r, dt = 0.01, 1e-3
    awas, paddle, clock = paddle_with(lambda x, t, target: target(x, t) - eta_r)
    clean, _, clock_clean = paddle_with(lambda x, t, target: target(x, t))
    path, reference = drive(awas, clock, 1.0, dt), drive(clean, clock_clean, 1.0, dt)
    rate = eta_r * np.sqrt(G / DEPTH)
    offset = path[-1, 1] - reference[-1, 1]
    assert offset == pytest.approx(rate * (path[-1, 0] - dt / 2), rel=1e-9)
    assert awas.values[3] == pytest.approx(rate)


def test_with_the_delay_the_correction_acts_when_the_wave_reaches_the_face():
    # A reflected trough reaches the gauge (0.1 m out) at 0.5 s; the face tau = 0.1 / sqrt(g d)
    # later, and so does the correction: none before, the full U_R from then on.
    eta_r, dt = 0.01, 1e-3
    measured = lambda x, t, target: target(x, t) - (eta_r if t >= 0.5 else 0.0)  # noqa: E731
    awas, _, clock = paddle_with(measured, delay=True)
    tau, rate = 0.1 / np.sqrt(G * DEPTH), eta_r * np.sqrt(G / DEPTH)
    path = drive(awas, clock, 1.0, dt)
    start, u_r = path[:, 0] - dt, path[:, 2]
    assert np.all(u_r[start < 0.5 + tau - dt] == 0.0)
    assert np.allclose(u_r[start > 0.5 + tau + dt], rate)


def test_a_restored_loop_goes_on_as_the_one_it_was_saved_from():
    # The checkpoint carries the delay's history of eta_R: a loop restored half-way moves
    # exactly as the one that ran through.
    measured = lambda x, t, target: 0.8 * target(x, t)  # noqa: E731
    whole, _, clock = paddle_with(measured, interval=0.01, delay=True)
    path = drive(whole, clock, 2.0)
    half, _, clock2 = paddle_with(measured, interval=0.01, delay=True)
    drive(half, clock2, 1.0)
    restored, _, clock3 = paddle_with(measured, interval=0.01, delay=True)
    restored.restore(half.state())
    t, rest = 1.0, []
    while t < 2.0 - 1e-12:
        clock3["t"] = t
        restored.velocity(t, 1e-3, None)
        t += 1e-3
        rest.append(restored.e)
    assert rest[-1] == pytest.approx(path[-1, 1], abs=1e-12)


class _StillPaddle:
    def velocity(self, t):
        return 0.0


def channel_energy_left(absorbing: bool, distance: float = 0.05, delay: bool = True,
                        sign: float = 1.0) -> float:
    """A hump of linear long waves (d = 0.3 m, 5 mm high, 1 m wide) sent towards a paddle that
    has nothing to generate (eta_I = 0), in a staggered-grid linear shallow-water channel whose
    left face the paddle moves (its flux d U), its gauge `distance` out; the energy still in
    the channel when the hump would have come back, against the energy sent. sign = -1: the
    paddle of the paper's printed eq. 15 (U_I - U_R)."""
    depth, dx, length = 0.3, 0.01, 12.0
    c = np.sqrt(G * depth)
    x = (np.arange(int(length / dx)) + 0.5) * dx
    eta = 0.005 * np.exp(-((x - 6.0) / 0.5) ** 2)
    u = np.zeros(len(x) + 1)
    u[1:-1] = -np.sqrt(G / depth) * 0.5 * (eta[1:] + eta[:-1])  # running towards -x
    probe = lambda engine, xg: (float(np.interp(xg, x, eta)), 0.0)  # noqa: E731
    law = LongWaveLaw(depth, G, distance / c if delay else 0.0)
    law.factor *= sign
    awas = AbsorbingPaddle(_StillPaddle(), _no_flux, _no_flux, probe, law, 0.0, distance, 0.0,
                           1.0, None, 1.0)

    def energy():
        return np.sum(G * eta**2 + depth * (0.5 * (u[1:] + u[:-1])) ** 2) * dx / 2

    sent, dt, t = energy(), 0.5 * dx / c, 0.0
    while t < 2 * 6.0 / c:
        u[0] = awas.velocity(t, dt, None)[0] if absorbing else 0.0
        u[1:-1] -= dt * G * np.diff(eta) / dx
        eta -= dt * depth * np.diff(u) / dx
        t += dt
    return energy() / sent


def test_the_loop_absorbs_a_long_wave_that_comes_back_to_the_paddle():
    # Schaffer & Klopman (2000): in shallow water the paddle moving at sqrt(g/d) (2 eta_I -
    # eta) absorbs what reaches it. A fixed paddle sends the whole hump back. With the gauge
    # out at distance and eta_R used when the wave reaches the face (`delay`), the loop keeps
    # under 1 % of the energy at 0.05 and 0.3 m; used at once (the seed) it keeps more the
    # farther the gauge, and with the paper's printed sign the paddle pushes the hump back.
    assert channel_energy_left(absorbing=False) == pytest.approx(1.0, abs=0.02)
    assert channel_energy_left(True, 0.05) < 0.01
    assert channel_energy_left(True, 0.3) < 0.01
    assert channel_energy_left(True, 0.3, delay=False) > 0.05
    assert channel_energy_left(True, 0.05, delay=False, sign=-1.0) > 1.0


def test_drift_correction_bounds_the_paddle_that_a_biased_gauge_pushes_away():
    # A gauge 2 mm high pulls the paddle back at 7.7 mm/s without end (0.39 m behind its rest
    # on average over the last 20 s of a minute, against a stroke of 0.28 m); with the drift
    # correction it stays within the stroke it started pulling back at (80 %) and the full one.
    biased = lambda x, t, target: target(x, t) + 0.002  # noqa: E731
    free, paddle, clock = paddle_with(biased)
    drifting = drive(free, clock, 60.0, dt=4e-3)
    held, _, clock2 = paddle_with(biased, drift_limit=0.8, excursion=paddle.stroke / 2)
    bounded = drive(held, clock2, 60.0, dt=4e-3)

    def window_mean(path, start, end):
        keep = (path[:, 0] >= start) & (path[:, 0] < end)
        return np.mean(path[keep, 1])

    assert window_mean(drifting, 40, 60) < -0.3
    # Held: the mean position no longer grows (it settles where the pull-back, active beyond
    # 80 % of the excursion E, balances the push: here 1.07 E) and stays within 1.25 E.
    late, later = window_mean(bounded, 40, 50), window_mean(bounded, 50, 60)
    assert abs(later - late) < 0.002
    assert abs(later) < 1.25 * paddle.stroke / 2


def test_the_gauge_is_read_every_sample_interval_and_held_between():
    calls = []

    def count(x, t, target):
        calls.append(t)
        return target(x, t)

    # On a fixed grid of 0.04 s, whatever the steps: at 3 ms steps the readings are the first
    # step at or after each multiple of 0.04 s (reading again 0.04 s after each would drift to
    # every 0.042 s, and the dispersive law's taps assume whole intervals).
    awas, _, clock = paddle_with(count, interval=0.04)
    drive(awas, clock, 1.0, dt=3e-3)
    assert len(calls) == 25
    grid = np.arange(25) * 0.04
    assert np.all((np.array(calls) >= grid - 1e-9) & (np.array(calls) < grid + 3e-3))


def test_awas_needs_a_target_wave():
    data = {"numerics": {"dp": 0.02, "tmax": 1.0},
            "domain": {"bathymetry": [[-0.5, -0.3], [4.0, -0.3]], "x_min": -0.5, "x_max": 4.0},
            "wavemaker": {"type": "solitary", "x": 0.0, "height": 0.05, "awas": True}}
    with pytest.raises(CaseError, match="active absorption needs a target wave"):
        validate_case(data)
    data["wavemaker"] = {"type": "regular", "x": 0.0, "height": 0.05, "period": 1.5,
                         "awas": {"gauge_distance": 0.1, "drift_limit": 0.7}}
    w = validate_case(data).wavemaker
    assert w.absorption.gauge_distance == 0.1 and w.absorption.drift_limit == 0.7


@pytest.mark.parametrize("law", ["long_wave", "dispersive"])
def test_an_absorbing_run_records_its_loop_and_resumes_it(tmp_path, law):
    # The paddle in an SPH run: gauges.nc carries the measured surface and flux, the target
    # and the corrections beside the recorded motion; a run stopped and resumed goes on with
    # the loop's state (displacement, U_C, the held readings, the filters' samples) and ends
    # where one run ends.
    import xarray as xr

    from hybridflume.io.rundir import load_run_case
    from hybridflume.runs import open_run

    from conftest import small_dike_case

    data = small_dike_case(tmax=0.3)
    data["numerics"]["dp"] = 0.05
    data["wavemaker"]["awas"] = {"sample_interval": 0.02, "filter": law}
    data["output"]["checkpoint_every"] = 100
    case = validate_case(data)
    open_run(case, tmp_path / "whole", threads=1).run()
    part = open_run(case, tmp_path / "part", threads=1)
    part.run(max_steps=150)  # killed after the checkpoint of step 100
    open_run(load_run_case(tmp_path / "part"), tmp_path / "part", resume=True,
             threads=1).run()
    with xr.open_dataset(tmp_path / "whole" / "gauges.nc", decode_times=False) as a, \
            xr.open_dataset(tmp_path / "part" / "gauges.nc", decode_times=False) as b:
        for name in ("wavemaker_dx", "wavemaker_eta_sph", "wavemaker_eta_target",
                     "wavemaker_flux_sph", "wavemaker_u_r", "wavemaker_u_drift"):
            assert name in a and np.all(np.isfinite(a[name].values)), name
        np.testing.assert_allclose(a["wavemaker_dx"].values[-1], b["wavemaker_dx"].values[-1],
                                   atol=1e-9)
        if law == "long_wave":
            # U_R is what the loop says: the target minus the measured surface, times
            # sqrt(g/d) (undelayed here; the delay's own test is above).
            u_r = (a["wavemaker_eta_target"] - a["wavemaker_eta_sph"]).values * np.sqrt(9.81
                                                                                      / 0.3)
            np.testing.assert_allclose(a["wavemaker_u_r"].values, u_r, atol=1e-9)
    from hybridflume.report import write_report

    page = write_report(tmp_path / "whole").read_text()
    assert "Moving bodies" in page


# The dispersive law (`sph.awas_filter`): the small dike's tank, d = 0.3 m, an irregular sea of
# Tp 1.2 s sampled every Tp/50 and absorbed up to 3 / Tp.
D_SMALL, INTERVAL, BAND = 0.3, 0.024, 2.5


def long_wave_as_taps(depth, distance, interval, delay=True):
    """Eq. 13 with its delay distance / sqrt(g d) (or none) in the loop's linear theory."""
    from hybridflume.sph.awas_filter import long_wave_filter

    lag = distance / np.sqrt(G * depth) if delay else 0.0
    return long_wave_filter(depth, distance, interval, BAND, G, lag)


def test_the_dispersive_law_absorbs_the_sea_where_the_long_wave_law_resonates():
    # Linear theory of the loop (the paddle, the wave coming in, its reflection from the face,
    # the evanescent modes): the long-wave law with its delay, on the seed's gauge 4 h out
    # (0.204 m at dp 0.03), comes within 0.25 of resonance and sends back more than 3 times
    # what comes in between 1 and 2 Hz; the dispersive law with its gauge 1.5 d out reflects
    # under 3 % up to its band and at most 1.15 times anywhere, its errors amplified less than
    # 1.12 times.
    from hybridflume.sph.awas_filter import design_absorber

    f = np.linspace(0.02, 0.5 / INTERVAL, 4000)
    reflection, _, margin = long_wave_as_taps(D_SMALL, 0.204, INTERVAL).closed_loop(f)
    assert margin.min() < 0.25
    assert np.abs(reflection[(f > 1.0) & (f < 2.0)]).max() > 3.0
    absorber = design_absorber(D_SMALL, 1.5 * D_SMALL, INTERVAL, BAND, G)
    reflection, generation, margin = absorber.closed_loop(f)
    assert np.abs(reflection[f <= BAND]).max() < 0.03
    assert np.abs(reflection).max() < 1.15 and margin.min() > 0.9
    assert np.abs(generation[f <= BAND]).max() < 0.01  # its own near field is not a wave
    assert absorber.absorbing_band(0.1) > BAND


@pytest.mark.parametrize("law", ["long_wave_delayed", "dispersive"])
def test_check_says_what_the_loop_does_in_linear_theory(tmp_path, law):
    # The small dike's irregular sea (Tp 1.2 s) at dp 0.03 m: the delayed long-wave law on its
    # gauge 4 h out comes 0.20 from resonance at 1.57 Hz (the run: 74 % of the gauge's
    # variance in 1.2-2.5 Hz, validation/awas/README.md), which check must say; the
    # dispersive law's rows give its band instead.
    import tomli_w
    from typer.testing import CliRunner

    from hybridflume.cli import app

    from conftest import small_dike_case

    data = small_dike_case(tmax=1.0)
    data["numerics"]["dp"] = 0.03
    data["wavemaker"] = {"type": "irregular", "x": 0.0, "hm0": 0.08, "tp": 1.2,
                         "awas": {"filter": law}}
    path = tmp_path / "c.toml"
    path.write_text(tomli_w.dumps(data))
    result = CliRunner().invoke(app, ["check", str(path)])
    assert result.exit_code == 0, result.output
    text = " ".join(result.output.replace("\u2502", " ").split())  # the table's column bars
    if law == "dispersive":
        assert "|R| < 2 % up to" in text and "resonance" not in text
    else:
        assert "0.20 from resonance at 1.57 Hz" in text and "filter = 'dispersive'" in text


def test_the_long_wave_law_absorbs_long_waves_in_the_loop_formula():
    # The formula's long-wave limit: on 2 cm of water a 0.05-0.2 Hz wave is a long wave, and
    # the delayed eq. 13 absorbs it to the hold's half-sample lag.
    f = np.array([0.05, 0.1, 0.2])
    reflection, _, _ = long_wave_as_taps(0.02, 0.05, 0.01).closed_loop(f)
    assert np.abs(reflection).max() < 0.03


def dispersive_response(frequency: float, incoming: bool, distance=1.5 * D_SMALL):
    """U_R of the dispersive paddle (still, no target) whose gauge reads a linear wave of
    1 cm running towards it (incoming) or away from it: its surface and flux q = -+ c eta,
    at the gauge; (complex U_R amplitude at the gauge's phase, k, the face's mean position).
    The drift time is the default 5 periods."""
    from dataclasses import replace

    from hybridflume.sph.awas import DispersiveLaw
    from hybridflume.sph.awas_filter import design_absorber
    from hybridflume.waves.dispersion import wavenumber

    omega = 2 * np.pi * frequency
    k = wavenumber(omega, D_SMALL)
    sign = 1.0 if incoming else -1.0
    clock = {"t": 0.0}

    def probe(engine, x):
        eta = 0.01 * np.cos(omega * clock["t"] + sign * k * x)
        return eta, -sign * omega / k * eta

    # This gauge sees no near field of the paddle, so the filter that takes it off is off.
    absorber = design_absorber(D_SMALL, distance, INTERVAL, BAND, G)
    law = DispersiveLaw(replace(absorber, velocity_taps=0.0 * absorber.velocity_taps))
    awas = AbsorbingPaddle(_StillPaddle(), _no_flux, _no_flux, probe, law, 0.0, distance,
                           INTERVAL, 1.0, None, 2.0)
    dt = 2e-3
    path = drive(awas, clock, 20.0, dt)
    start = path[:, 0] - dt
    late = start > 10.0  # the filters' memory and the start are behind
    basis = np.column_stack([np.cos(omega * start[late]), np.sin(omega * start[late])])
    c, s = np.linalg.lstsq(basis, path[late, 2], rcond=None)[0]
    return complex(c, -s) * np.exp(-1j * sign * k * distance), k, path[late, 1].mean()


@pytest.mark.parametrize("frequency", [0.4, 1.0, 2.0])
def test_the_dispersive_paddle_cancels_a_wave_coming_in_and_ignores_one_going_out(frequency):
    # Against linear theory in the time domain, through the sampled and held filters: the
    # paddle moving with U_R makes Biesel's wave P U_R at the face, which must cancel the
    # incoming 1 cm there, the whole of it. The start leaves the face 3-15 mm forward of rest
    # (e_m), and the gauge goes with that mean: the wave to cancel is the one at e_m,
    # a e^(ik(e_m - x)) = -P U_R, x the gauge's distance; cancelling it at the rest position
    # instead would miss by k e_m, 2-4 % of the wave. An outgoing wave at the gauge moves the
    # paddle less than 3 % as much.
    from hybridflume.waves.piston_field import piston_field

    u_in, k, e_mean = dispersive_response(frequency, incoming=True)
    p = abs(piston_field(2 * np.pi * frequency, D_SMALL, 0.0).eta_progressive)
    wave_at_face = 0.01 * np.exp(1j * k * (e_mean - 1.5 * D_SMALL))
    assert abs(wave_at_face + p * u_in) < 0.03 * 0.01
    u_out, _, _ = dispersive_response(frequency, incoming=False)
    assert abs(u_out) < 0.03 * abs(u_in)
