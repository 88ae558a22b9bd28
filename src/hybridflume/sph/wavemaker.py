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
# first-harmonic fits at 11 gauges from 1 to 10 m, alpha 0.01). The wave leaves the paddle as
# generated (1 m out its first harmonic is within 3 % of the fully nonlinear wave's, Fenton's
# stream function), then loses this much height per wavelength, keyed by (coefh, pressure
# gradient), as (H/dp, loss) from the coarsest run up; a case gets the loss of the finest run
# not finer than itself. kgc is the default (the correction near the surface only, since
# 2026-12-17). At coefh 1.2 it loses more the finer dp (2.0, 3.0, 3.4 % at H/dp 3.75, 7.5, 10):
# its band is a fixed number of particle layers, and below it the standard form's 3.3 %, which
# does not shrink with dp at a fixed h/dp. More neighbours do: coefh 1.5 loses 1.8, 1.0 and
# 0.3 % at 3.75, 7.5 and 10. The standard form alone loses more at coefh 1.5 at H/dp 3.75
# (its kernel, 2h = 0.17 m, is longer than H, and the artificial viscosity grows with h).
# The whole-fluid correction lost 0.1 % and 0.0 % at coefh 1.2, H/dp 7.5 and 10, but that gain
# came from B on the full pressure below 0.2 m, where it made energy: correcting in full down
# to 0.2 m only lost 2.7 % at 7.5.
SPH_LOSS_PER_WAVELENGTH = {(1.2, "kgc"): ((3.75, 0.02), (7.5, 0.03), (10.0, 0.034)),
                           (1.2, "standard"): ((3.75, 0.033),),
                           (1.5, "kgc"): ((3.75, 0.018), (7.5, 0.01), (10.0, 0.003)),
                           (1.5, "standard"): ((3.75, 0.038),)}
# The least coefh measured since the 2026-12-13 neighbour-search fix, and the only one at which
# the irregular sea was (SPH_IRREGULAR_HM0_DEFICIT).
SPH_LOSS_COEFH = 1.2
# Wave #1 at dp 0.02 m: 3425 s against 2891 s at coefh 1.2 (the alpha 0.005 run, which costs
# what the default does per step; the default's own run was split over two sessions).
COEFH_COST = {1.2: "the default", 1.5: "18 % more run time"}
# An irregular sea loses more than the regular wave of H = Hm0: its smaller waves and shorter
# components sit far below Hm0/dp, and SPH damps a wave more the smaller it is against dp (half
# the sea at the same dp: 3.2 % per wavelength at the peak against 2.1 %). Measured on irregular
# Wave #1 (JONSWAP, gamma 3.3, Tp 2 s): the incident Hm0 at WG1-3, 1.3-1.6 peak wavelengths
# from the paddle, below the paddle's linear target series, as (Hm0/dp, deficit), over 8-22 s in
# a 30 m tank. About 1.5 points of it is the sea's own nonlinearity, not SPH: the
# non-hydrostatic wave model driven by the same components is 1.5 % below the target there.
# Measured with the whole-fluid correction, which at Hm0/dp 3.75 lost what the default does; its
# 5.8 and 4.8 % at 7.5 and 10 are left out, since there the default loses more (regular wave).
SPH_IRREGULAR_HM0_DEFICIT = ((1.875, 0.080), (3.75, 0.064))


def expected_height_loss(case: Case, length: float) -> list[tuple[str, str]]:
    """A `check` row: the height the SPH solver is expected to lose by the farthest elevation
    gauge, so a low height there is not taken for a paddle or set-up error."""
    w = case.wavemaker
    xs = [g.x for g in case.gauges if g.kind == "elevation" and g.x is not None and g.x > w.x]
    if not xs:
        return []
    coefh = case.numerics.coefh
    if coefh < SPH_LOSS_COEFH:
        return [("SPH height loss", f"not measured at coefh {coefh:g}, but larger than at "
                 f"{SPH_LOSS_COEFH:g}: fewer neighbours damp waves more "
                 f"(validation/standing_wave); use coefh >= {SPH_LOSS_COEFH:g} to propagate "
                 "waves")]
    gradient = case.numerics.pressure_gradient
    if w.type == "irregular":
        if not np.isclose(coefh, SPH_LOSS_COEFH):
            return [("SPH height loss", f"not measured for an irregular sea at coefh {coefh:g} "
                     f"(only at {SPH_LOSS_COEFH:g}, validation/wave1)")]
        return [("SPH height loss", irregular_hm0_deficit(w.hm0 / case.numerics.dp, gradient))]
    resolution = w.height / case.numerics.dp
    by_coefh = {at: table for (at, form), table in SPH_LOSS_PER_WAVELENGTH.items()
                if form == gradient}
    measured = next((table for at, table in by_coefh.items() if np.isclose(at, coefh)), None)
    if measured is None:
        return [("SPH height loss", f"not measured at coefh {coefh:g} with the {gradient} "
                 f"pressure gradient (measured at coefh {', '.join(f'{at:g}' for at in by_coefh)}"
                 ", validation/wave1)")]
    coarsest = measured[0]
    finest = finest_measured(measured, resolution)
    if finest is None:
        return [("SPH height loss", f"not measured below H/dp = {coarsest[0]:g}, where it is "
                 f"{100 * coarsest[1]:g} % per wavelength with the {gradient} pressure gradient "
                 f"at coefh {coefh:g} (validation/wave1); at H/dp = {resolution:.1f} refine dp")]
    at, loss = finest
    n = (max(xs) - w.x) / length
    row = (f"about {100 * loss:g} % per wavelength with the {gradient} pressure gradient at "
           f"coefh {coefh:g} (measured at H/dp = {at:g}, validation/wave1): {n:.1f} L to the "
           "farthest gauge, so "
           f"expect heights there about {1 - (1 - loss) ** n:.0%} below the target")
    for at, table in by_coefh.items():
        other = finest_measured(table, resolution)
        if other is not None and other[1] < loss:
            row += (f"; with coefh = {at:g} it loses {100 * other[1]:g} % (at H/dp = "
                    f"{other[0]:g}, {COEFH_COST[at]})")
    return [("SPH height loss", row)]


def finest_measured(table, resolution: float) -> tuple[float, float] | None:
    """The entry of a (resolution, value) table, coarsest first, of the finest run not finer than
    resolution (to a rounding); None below the coarsest."""
    below = [entry for entry in table if entry[0] <= resolution * (1 + 1e-6)]
    return below[-1] if below else None


def irregular_hm0_deficit(resolution: float, gradient: str) -> str:
    """The `check` row of an irregular sea at Hm0/dp = resolution, from the measured table."""
    coarsest = SPH_IRREGULAR_HM0_DEFICIT[0]
    finest = finest_measured(SPH_IRREGULAR_HM0_DEFICIT, resolution)
    if gradient != "kgc":
        return (f"not measured for an irregular sea with the {gradient} pressure gradient; with "
                f"kgc its Hm0 is {100 * SPH_IRREGULAR_HM0_DEFICIT[-1][1]:g} % or more below the "
                "linear target 1.3-1.6 peak wavelengths out (validation/wave1)")
    if finest is None:
        return (f"not measured below Hm0/dp = {coarsest[0]:g}, where Hm0 is "
                f"{100 * coarsest[1]:g} % below the linear target 1.3-1.6 peak wavelengths out "
                f"(validation/wave1); at Hm0/dp = {resolution:.1f} expect more: refine dp")
    at, deficit = finest
    return (f"Hm0 about {100 * deficit:g} % below the paddle's linear target 1.3-1.6 peak "
            f"wavelengths out (measured at Hm0/dp = {at:g} on Wave #1's sea, validation/wave1, "
            "about 1.5 points of it the sea's own nonlinearity; the shorter components lose "
            "most), more further along")
