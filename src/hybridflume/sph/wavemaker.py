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
from .height_loss import expected_height_loss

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
