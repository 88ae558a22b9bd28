"""The case's piston wavemaker: its paddle signal e(t) from `hybridflume.waves`, and the wave
figures `check` prints (L, kd, Ursell number, stroke, warnings).

The depth for the generation theory is the still-water depth at the piston face (the resolved
set-up's paddle_depth). Solitary
paddle paths (an ODE, `waves.solitary`) are tabulated once and followed by a cubic spline, so a
step costs the same for every paddle type.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..case.schema import Case
from ..case.setup import Setup
from ..coupling.piston import RecordPaddle
from ..coupling.records import read_record
from ..waves.dispersion import wavelength
from ..waves.kinematics import (
    HarmonicKinematics,
    irregular_kinematics,
    paddle_series_kinematics,
    stokes_kinematics,
)
from ..waves.paddle import (
    IrregularPaddle,
    RegularPaddle,
    SeriesPaddle,
    check_regular_wave,
    ursell_number,
)
from ..waves.solitary import SolitaryPaddle
from ..waves.spectra import generated_band, sea_components
from .height_loss import expected_height_loss

SOLITARY_SAMPLES = 4001


def make_paddle(case: Case, setup: Setup):
    """The paddle of the case's [wavemaker]: an object with displacement(t) [m]."""
    w, g = case.wavemaker, setup.g
    depth = setup.paddle_depth
    if w.type == "regular":
        return RegularPaddle(w.height, w.period, depth, w.order, ramp_time=w.ramp, g=g)
    if w.type == "irregular":
        # Difference frequencies below 1/tmax cannot be a wave within the run (subharmonic_stroke).
        return IrregularPaddle(sea_components(w), depth, w.ramp, w.order, g,
                               min_difference_frequency=1.0 / case.numerics.tmax)
    if w.type == "solitary":
        paddle = SolitaryPaddle(w.height, depth, g)
        t = np.linspace(0.0, paddle.duration, SOLITARY_SAMPLES)
        return SeriesPaddle(t, paddle.displacement(t))
    if w.type == "record":
        return RecordPaddle(read_record(w.source, setup, w.swash_input, "wavemaker"),
                            setup.piston_x)
    try:
        return SeriesPaddle.from_file(Path(w.file))
    except OSError as err:
        raise ValueError(f"wavemaker.file = {w.file!r}: cannot read it ({err}); give the path "
                         "of a two-column file (t [s], e [m]), relative to the case file") from None


def target_kinematics(case: Case, setup: Setup) -> HarmonicKinematics | None:
    """The wave the wavemaker is to make, from its face at rest, on the paddle's depth: Stokes
    2nd order for a regular wave (the piston velocity ~ cos(w t) puts its crest at the face at
    t = 0), the linear components plus, at order 2, their bound long wave for an irregular sea,
    the linear wave of its own path for a series (Biesel's transfer per Fourier component),
    the record itself for a record (`coupling.piston`); None for a solitary paddle."""
    w = case.wavemaker
    if w is None or w.type == "solitary":
        return None
    if w.type == "record":
        return read_record(w.source, setup, w.swash_input, "wavemaker")
    if w.type == "series":
        return paddle_series_kinematics(make_paddle(case, setup), setup.paddle_depth,
                                        x0=setup.piston_x, g=setup.g)
    if w.type == "regular":
        return stokes_kinematics(w.height, w.period, setup.paddle_depth, x0=setup.piston_x,
                                 ramp_time=w.ramp, g=setup.g)
    return irregular_kinematics(sea_components(w), setup.paddle_depth, w.order,
                                x0=setup.piston_x, ramp_time=w.ramp, g=setup.g)


def absorbing_paddle(case: Case, setup: Setup, particles, paddle, excursion):
    """The [wavemaker] with awas on: the paddle in closed loop (`sph.awas`), its target the
    wave of :func:`target_kinematics`, its law of :func:`absorption_law`."""
    from .awas import AbsorbingPaddle
    from .gauges import ElevationProbe

    a = case.wavemaker.absorption
    target = target_kinematics(case, setup)
    period = generation_period(case, setup, target, paddle)
    law, distance, interval = absorption_law(case, setup, paddle, excursion, target)
    return AbsorbingPaddle(
        paddle, target.eta, target.flux, ElevationProbe(setup, particles.box[3]), law,
        setup.piston_x, distance, interval, max(abs(excursion[0]), abs(excursion[1])),
        a.drift_limit if a.drift_correction else None,
        a.drift_time if a.drift_time is not None else 5.0 * period)


def absorption_law(case: Case, setup: Setup, paddle, excursion, target=None):
    """(law, gauge distance [m], sample interval [s]) of [wavemaker.awas] by its settings'
    defaults, its gauge checked (:func:`check_awas_gauge`)."""
    from .awas import DispersiveLaw, LongWaveLaw
    from .awas_filter import design_absorber

    a = case.wavemaker.absorption
    period = generation_period(case, setup, target, paddle)
    depth, dispersive = setup.paddle_depth, a.filter == "dispersive"
    distance = a.gauge_distance if a.gauge_distance is not None else (
        1.5 * depth if dispersive else 4.0 * setup.h)
    check_awas_gauge(setup, distance, 2.0 * max(abs(excursion[0]), abs(excursion[1])),
                     moving=not dispersive)
    interval = a.sample_interval if a.sample_interval is not None else period / 50.0
    if dispersive:
        band = a.band if a.band is not None else 3.0 / period
        return DispersiveLaw(design_absorber(depth, distance, interval, band, setup.g)), \
            distance, interval
    delay = distance / np.sqrt(setup.g * depth) if a.filter == "long_wave_delayed" else 0.0
    return LongWaveLaw(depth, setup.g, delay), distance, interval


def check_awas_gauge(setup: Setup, distance: float, reach: float, moving: bool) -> None:
    """The AWAS gauge reads linear waves on the paddle's depth (the laws' premise): the depth
    from the piston's rest position to the gauge, as far as the paddle may go forward (reach),
    must stay within 10 % of the paddle's; a gauge that follows only the face's mean position
    must stay clear of the face's kernel as it swings (reach + 2 h)."""
    if not moving and distance < reach + 2.0 * setup.h:
        raise ValueError(
            f"wavemaker.awas.gauge_distance = {distance:g} m: the paddle may come {reach:.3f} m "
            f"forward (twice its open-loop excursion, with AWAS), and the dispersive law's "
            f"gauge follows only its mean position; give at least {reach + 2.0 * setup.h:.3f} m")
    x = np.linspace(setup.piston_x, setup.piston_x + distance + reach, 200)
    change = np.abs(np.asarray(setup.depth(x), dtype=float) - setup.paddle_depth)
    if change.max() > 0.1 * setup.paddle_depth:
        where = float(x[np.argmax(change > 0.1 * setup.paddle_depth)])
        raise ValueError(
            f"wavemaker.awas.gauge_distance = {distance:g} m: the depth in front of the piston "
            f"changes by more than 10 % before the gauge (at x = {where:.3f} m, with the "
            f"paddle up to {reach:.3f} m forward); give a gauge_distance below "
            f"{max(where - setup.piston_x - reach, 0.0):.3f} m or start the slope farther from "
            "the piston")


def generation_period(case: Case, setup: Setup, target: HarmonicKinematics | None = None,
                      paddle=None) -> float:
    """T or Tp of the wavemaker, or for a series the period of its wave's largest component
    [s] (from `target` when the caller has built it), for a record that of the velocity at
    the face: the time scale of the AWAS defaults."""
    w = case.wavemaker
    if w.period or w.tp:
        return w.period or w.tp
    if w.type == "record":
        return (paddle if paddle is not None else make_paddle(case, setup)).peak_period()
    target = target if target is not None else target_kinematics(case, setup)
    return float(2 * np.pi / target.omega[np.argmax(target.eta_amp)])


def paddle_excursion(case: Case, paddle) -> tuple[float, float]:
    """(lowest, highest) paddle displacement over the run [m], from 20001 samples."""
    e = paddle.displacement(np.linspace(0.0, case.numerics.tmax, 20001))
    return float(e.min()), float(e.max())


def check_piston_room(case: Case, setup: Setup, excursion: tuple[float, float]) -> None:
    """The piston's backward stroke (excursion from :func:`paddle_excursion`; twice it with
    AWAS, which takes up to the stroke again to absorb a wave reflected whole) must not reach
    the tank's end wall behind it."""
    e_min = excursion[0] * (2.0 if case.wavemaker.absorption is not None else 1.0)
    back = setup.piston_x - setup.boundary_layers * setup.dp + e_min
    if back < case.domain.x_min:
        raise ValueError(
            f"wavemaker.x = {case.wavemaker.x}: the piston moves back to x = {back:.4f} m, behind "
            f"the tank wall at x_min = {case.domain.x_min}; set wavemaker.x >= "
            f"{case.wavemaker.x + case.domain.x_min - back + case.numerics.dp:.3f}")


def wave_summary(case: Case, setup: Setup, paddle, excursion: tuple[float, float]
                 ) -> tuple[list[tuple[str, str]], list[str]]:
    """Rows for `check` (the wave, the stroke range of `paddle`, its absorption) and the
    theory's warnings."""
    w, depth = case.wavemaker, setup.paddle_depth
    rows, found = [("wavemaker", f"{w.type} at x = {w.x:g} m, depth {depth:.4g} m")], []
    height, period = (w.height, w.period) if w.type == "regular" else (w.hm0, w.tp)
    if w.type in ("regular", "irregular"):
        length = wavelength(period, depth, setup.g)
        kd = 2 * np.pi / length * depth
        rows.append(("wave", f"H = {height:g} m, T = {period:g} s, L = {length:.3f} m, "
                     f"kd = {kd:.3f}, Ursell H L^2/d^3 = {ursell_number(height, length, depth):.2f}"
                     f", H/dp = {height / case.numerics.dp:.1f}"))
        found = check_regular_wave(height, period, depth, w.order, setup.g)
        if w.type == "irregular":
            rows.append(("spectrum", generated_band(w)))
        rows += expected_height_loss(case, length)
    rows.append(("paddle stroke", f"{excursion[0]:+.4f} .. {excursion[1]:+.4f} m about "
                 f"x = {w.x:g} m"))
    a = w.absorption
    if a is not None:
        law, distance, interval = absorption_law(case, setup, paddle, excursion)
        period = generation_period(case, setup, paddle=paddle)
        drift = (f"drift correction from {100 * a.drift_limit:.0f} % of the stroke, time "
                 f"scale {a.drift_time if a.drift_time is not None else 5 * period:g} s"
                 if a.drift_correction else "no drift correction")
        if a.filter == "dispersive":
            absorber = law.absorber
            how = (f"surface and flux {distance:.3g} m from the face's mean position, every "
                   f"{interval:.3g} s; linear theory: |R| < 2 % up to "
                   f"{absorber.absorbing_band(0.02):.2f} Hz, < 10 % up to "
                   f"{absorber.absorbing_band(0.1):.2f} Hz")
        else:
            from .awas_filter import long_wave_filter, loop_summary

            band = a.band if a.band is not None else 3.0 / period
            loop = long_wave_filter(setup.paddle_depth, distance, interval, band, setup.g,
                                    law.delay)
            how = (f"eta_SPH {distance:.3g} m in front of the moving face every {interval:.3g} "
                   f"s, U_R = eta_R sqrt(g/d)" + (f" {law.delay:.3g} s later" if law.delay
                                                  else "") + f"; {loop_summary(loop)}")
        rows.append(("active absorption", f"AWAS ({a.filter}): {how}; {drift}"))
    return rows, found
