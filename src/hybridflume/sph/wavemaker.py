"""The case's piston wavemaker: its paddle signal e(t) from `hybridflume.waves`, and the wave
figures `check` prints (L, kd, Ursell number, stroke, warnings).

The depth for the generation theory is the still-water depth at the piston face. Solitary
paddle paths (an ODE, `waves.solitary`) are tabulated once and followed by a cubic spline, so a
step costs the same for every paddle type.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..case.geometry import boundary_layers, piston_face
from ..case.schema import Case
from ..waves.dispersion import wavelength
from ..waves.paddle import (
    IrregularPaddle,
    RegularPaddle,
    SeriesPaddle,
    check_regular_wave,
    ursell_number,
)
from ..waves.solitary import SolitaryPaddle
from ..waves.spectra import Spectrum, discretise

SOLITARY_SAMPLES = 4001


def paddle_depth(case: Case) -> float:
    """Still-water depth at the piston face [m]."""
    d, w = case.domain, case.wavemaker
    bed = np.interp(w.x, [p[0] for p in d.bathymetry], [p[1] for p in d.bathymetry])
    return float(d.still_water_level - bed)


def make_paddle(case: Case):
    """The paddle of the case's [wavemaker]: an object with displacement(t) [m]."""
    w, g = case.wavemaker, case.numerics.gravity
    depth = paddle_depth(case)
    if w.type == "regular":
        return RegularPaddle(w.height, w.period, depth, w.order, ramp_time=w.ramp, g=g)
    if w.type == "irregular":
        spectrum = Spectrum(w.hm0, w.tp, gamma=w.gamma)
        components = discretise(spectrum, w.components, w.discretisation, w.seed)
        # Difference frequencies below 1/tmax cannot be a wave within the run (subharmonic_stroke).
        return IrregularPaddle(components, depth, w.ramp, w.order, g,
                               min_difference_frequency=1.0 / case.numerics.tmax)
    if w.type == "solitary":
        paddle = SolitaryPaddle(w.height, depth, g)
        t = np.linspace(0.0, paddle.duration, SOLITARY_SAMPLES)
        return SeriesPaddle(t, paddle.displacement(t))
    try:
        return SeriesPaddle.from_file(Path(w.file))
    except OSError as err:
        raise ValueError(f"wavemaker.file = {w.file!r}: cannot read it ({err}); give the path "
                         "of a two-column file (t [s], e [m]), relative to the case file") from None


def paddle_excursion(case: Case, paddle) -> tuple[float, float]:
    """(lowest, highest) paddle displacement over the run [m], from 20001 samples."""
    e = paddle.displacement(np.linspace(0.0, case.numerics.tmax, 20001))
    return float(e.min()), float(e.max())


def check_piston_room(case: Case, excursion: tuple[float, float]) -> None:
    """The piston's backward stroke (excursion from :func:`paddle_excursion`) must not reach the
    tank's end wall behind it."""
    e_min = excursion[0]
    back = piston_face(case) - boundary_layers(case) * case.numerics.dp + e_min
    if back < case.domain.x_min:
        raise ValueError(
            f"wavemaker.x = {case.wavemaker.x}: the piston moves back to x = {back:.4f} m, behind "
            f"the tank wall at x_min = {case.domain.x_min}; set wavemaker.x >= "
            f"{case.wavemaker.x + case.domain.x_min - back + case.numerics.dp:.3f}")


def wave_summary(case: Case, excursion: tuple[float, float]
                 ) -> tuple[list[tuple[str, str]], list[str]]:
    """Rows for `check` (the wave, the stroke range) and the theory's warnings."""
    w, depth = case.wavemaker, paddle_depth(case)
    rows, found = [("wavemaker", f"{w.type} at x = {w.x:g} m, depth {depth:.4g} m")], []
    height, period = (w.height, w.period) if w.type == "regular" else (w.hm0, w.tp)
    if w.type in ("regular", "irregular"):
        length = wavelength(period, depth, case.numerics.gravity)
        kd = 2 * np.pi / length * depth
        rows.append(("wave", f"H = {height:g} m, T = {period:g} s, L = {length:.3f} m, "
                     f"kd = {kd:.3f}, Ursell H L^2/d^3 = {ursell_number(height, length, depth):.2f}"
                     f", H/dp = {height / case.numerics.dp:.1f}"))
        found = check_regular_wave(height, period, depth, w.order, case.numerics.gravity)
        rows += expected_height_loss(case, length)
    rows.append(("paddle stroke", f"{excursion[0]:+.4f} .. {excursion[1]:+.4f} m about "
                 f"x = {w.x:g} m"))
    return rows, found


# What the SPH flume does to a regular wave, measured on Wave #1 (kd 0.92, validation/wave1:
# harmonic fits at 11 gauges from 1 to 10 m, dp 0.02-0.04 m, coefh 1.2-2.0, alpha
# 0.003-0.01). 1 m from the paddle the first harmonic is 1-5 % below that of the fully
# nonlinear wave of height H (Fenton's stream function, 72.8 mm for Wave #1, not H/2 = 75 mm),
# the crest-to-trough height 1-3 % below H. Then 5.3-6.8 % is lost per wavelength in six of the
# seven runs (3.4 % in the seventh); 9.1 % at dp 0.015 m. It does not shrink with dp and is not
# the artificial viscosity's Lamb decay, which would scale with alpha h.
SPH_LOSS_NEAR_PADDLE, SPH_LOSS_PER_WAVELENGTH = 0.03, 0.06
SPH_LOSS_COEFH_RANGE = (1.2, 2.0)


def expected_height_loss(case: Case, length: float) -> list[tuple[str, str]]:
    """A `check` row: the height the SPH solver is expected to lose by the farthest elevation
    gauge, so a low height there is not taken for a paddle or set-up error."""
    w = case.wavemaker
    xs = [g.x for g in case.gauges if g.kind == "elevation" and g.x is not None and g.x > w.x]
    if not xs:
        return []
    coefh = case.numerics.coefh
    low, high = SPH_LOSS_COEFH_RANGE
    if coefh < low:
        return [("SPH height loss", f"not measured at coefh {coefh:g}, but larger than at "
                 f"{low:g}: at 0.9 a standing wave lost 19 % per period "
                 f"(validation/standing_wave); use coefh >= {low:g} to propagate waves")]
    if coefh > high:
        return [("SPH height loss", f"not measured above coefh {high:g}")]
    n = (max(xs) - w.x) / length
    kept = (1.0 - SPH_LOSS_NEAR_PADDLE) * (1.0 - SPH_LOSS_PER_WAVELENGTH) ** n
    return [("SPH height loss", f"about {SPH_LOSS_NEAR_PADDLE:.0%} near the paddle, then "
             f"{SPH_LOSS_PER_WAVELENGTH:.0%} per wavelength (measured, validation/wave1): "
             f"{n:.1f} L to the farthest gauge, so expect heights there about {1 - kept:.0%} "
             "below the target")]
