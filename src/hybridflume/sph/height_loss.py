"""What the SPH flume was measured to do to a wave's height (validation/wave1), and the `check`
row that states the loss to expect at a case's resolution, coefh and pressure gradient, so a
low height at a far gauge is not taken for a paddle or set-up error.

Each table is keyed by (coefh, pressure gradient) and holds (resolution, value) pairs from the
coarsest run up; a case gets the value of the finest run not finer than itself, and is told of
another coefh only where that one was measured to lose less.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from ..case.schema import Case

# Regular waves, measured on Wave #1 (kd 0.92: first-harmonic fits at 11 gauges from 1 to 10 m,
# alpha 0.01), as (H/dp, loss of height per wavelength). The wave leaves the paddle as generated
# (1 m out its first harmonic is within 3 % of the fully nonlinear wave's, Fenton's stream
# function), then loses this much. kgc is the default (the correction near the surface only,
# since 2026-12-17). At coefh 1.2 it loses more the finer dp (2.0, 3.0, 3.4 % at H/dp 3.75,
# 7.5, 10): its band is a fixed number of particle layers, and below it the standard form's
# 3.3 %, which does not shrink with dp at a fixed h/dp. More neighbours do: coefh 1.5 loses 1.8,
# 1.0 and 0.3 % at 3.75, 7.5 and 10. The standard form alone loses more at coefh 1.5 at H/dp
# 3.75 (its kernel, 2h = 0.17 m, is longer than H, and the artificial viscosity grows with h).
# The whole-fluid correction lost 0.1 % and 0.0 % at coefh 1.2, H/dp 7.5 and 10, but that gain
# came from B on the full pressure below 0.2 m, where it made energy: correcting in full down
# to 0.2 m only lost 2.7 % at 7.5.
LOSS_PER_WAVELENGTH = {(1.2, "kgc"): ((3.75, 0.02), (7.5, 0.03), (10.0, 0.034)),
                       (1.2, "standard"): ((3.75, 0.033),),
                       (1.5, "kgc"): ((3.75, 0.018), (7.5, 0.01), (10.0, 0.003)),
                       (1.5, "standard"): ((3.75, 0.038),)}
# An irregular sea loses more than the regular wave of H = Hm0: its smaller waves and shorter
# components sit far below Hm0/dp, and SPH damps a wave more the smaller it is against dp (half
# the sea at the same dp: 3.2 % per wavelength at the peak against 2.1 %). Measured on irregular
# Wave #1 (JONSWAP, gamma 3.3, Tp 2 s): the incident Hm0 at WG1-3, 1.3-1.6 peak wavelengths
# from the paddle, below the paddle's linear target series, as (Hm0/dp, deficit), over 8-22 s in
# a 30 m tank. About 1.5 points of it is the sea's own nonlinearity, not SPH: the
# non-hydrostatic wave model driven by the same components is 1.5 % below the target there.
# Both with the default form (the correction near the surface only), 2026-12-18: 9.1 % at coefh
# 1.2 (WG1-3 -9.3 / -8.5 / -8.5 %), 7.0 % at 1.5 (-7.3 / -6.5 / -6.9 %). (The whole-fluid
# correction, before 2026-12-17, lost 6.4 % at 3.75 and 8.0 % at Hm0/dp 1.9; those runs are no
# longer the code's, so they are not used.)
HM0_DEFICIT = {(1.2, "kgc"): ((3.75, 0.091),),
               (1.5, "kgc"): ((3.75, 0.070),)}
# The least coefh measured since the 2026-12-13 neighbour-search fix.
LEAST_COEFH = 1.2
# Wave #1 at dp 0.02 m: 3425 s against 2891 s at coefh 1.2 (the alpha 0.005 run, which costs
# what the default does per step; the default's own run was split over two sessions).
COEFH_COST = {1.2: "the default", 1.5: "18 % more run time"}


def expected_height_loss(case: Case, length: float) -> list[tuple[str, str]]:
    """The `check` row of the height the SPH solver is expected to lose by the farthest
    elevation gauge; none without such a gauge. length: the wavelength [m]."""
    w, n = case.wavemaker, case.numerics
    xs = [g.x for g in case.gauges if g.kind == "elevation" and g.x is not None and g.x > w.x]
    if not xs:
        return []
    if n.coefh < LEAST_COEFH:
        return [("SPH height loss", f"not measured at coefh {n.coefh:g}, but larger than at "
                 f"{LEAST_COEFH:g}: fewer neighbours damp waves more "
                 f"(validation/standing_wave); use coefh >= {LEAST_COEFH:g} to propagate "
                 "waves")]
    # A case that measures overtopping is not pointed at a longer kernel, which runs up less
    # (the warning of `validate_case`).
    overtopping = any(g.kind == "overtopping" for g in case.gauges)
    if w.type == "irregular":
        return [("SPH height loss", irregular_row(w.hm0 / n.dp, n.coefh, n.pressure_gradient,
                                                  overtopping))]
    wavelengths = (max(xs) - w.x) / length
    return [("SPH height loss", regular_row(w.height / n.dp, n.coefh, n.pressure_gradient,
                                            wavelengths, overtopping))]


class Quantity(NamedTuple):
    """How a table's values read in a row: '<verb> <100 value> <unit>' at <symbol> = ..."""
    symbol: str
    verb: str
    unit: str

    def describe(self, value: float) -> str:
        return f"{self.verb} {100 * value:g} {self.unit}"


HEIGHT_LOSS = Quantity("H/dp", "it loses", "% per wavelength")
HM0_BELOW_TARGET = Quantity("Hm0/dp", "Hm0 is",
                            "% below the linear target 1.3-1.6 peak wavelengths out")


def regular_row(resolution: float, coefh: float, gradient: str, wavelengths: float,
                overtopping: bool) -> str:
    """The row of a regular wave at H/dp = resolution, its farthest gauge that many wavelengths
    from the paddle; overtopping: the case measures it (no pointer to another coefh)."""
    def sentence(at, loss):
        return (f"about {100 * loss:g} % per wavelength with the {gradient} pressure gradient at "
                f"coefh {coefh:g} (measured at H/dp = {at:g}, validation/wave1): "
                f"{wavelengths:.1f} L to the farthest gauge, so expect heights there about "
                f"{1 - (1 - loss) ** wavelengths:.0%} below the target")

    return table_row(LOSS_PER_WAVELENGTH, HEIGHT_LOSS, resolution, coefh, gradient, sentence,
                     overtopping)


def irregular_row(resolution: float, coefh: float, gradient: str,
                  overtopping: bool) -> str:
    """The row of an irregular sea at Hm0/dp = resolution (overtopping: as regular_row)."""
    def sentence(at, deficit):
        return (f"Hm0 about {100 * deficit:g} % below the paddle's linear target 1.3-1.6 peak "
                f"wavelengths out at coefh {coefh:g} (measured at Hm0/dp = {at:g} on Wave #1's "
                "sea, validation/wave1, about 1.5 points of it the sea's own nonlinearity; the "
                "shorter components lose most), more further along")

    return table_row(HM0_DEFICIT, HM0_BELOW_TARGET, resolution, coefh, gradient, sentence,
                     overtopping)


def table_row(tables: dict, quantity: Quantity, resolution: float, coefh: float, gradient: str,
              sentence: Callable[[float, float], str], overtopping: bool) -> str:
    """sentence(resolution, value) of the finest run not finer than the case, then (unless the
    case measures overtopping) the coefh measured to lose less; or the row that says what was
    not measured."""
    by_coefh = tables_for(tables, gradient)
    if not by_coefh:
        forms = sorted({form for _, form in tables})
        return (f"not measured with the {gradient} pressure gradient (only with "
                f"{', '.join(forms)}, validation/wave1)")
    found = measured_at(by_coefh, coefh, gradient, resolution, quantity)
    if isinstance(found, str):
        return found
    if overtopping:
        return sentence(*found)
    return sentence(*found) + less_at_another_coefh(by_coefh, resolution, found[1], quantity)


def tables_for(tables: dict, gradient: str) -> dict[float, tuple]:
    """The tables of one pressure gradient, by coefh."""
    return {at: table for (at, form), table in tables.items() if form == gradient}


def measured_at(by_coefh: dict, coefh: float, gradient: str, resolution: float,
                quantity: Quantity) -> tuple[float, float] | str:
    """(resolution, value) of the finest run not finer than the case at its coefh, or the row
    that says it was not measured."""
    measured = next((table for at, table in by_coefh.items() if np.isclose(at, coefh)), None)
    if measured is None:
        return (f"not measured at coefh {coefh:g} with the {gradient} pressure gradient "
                f"(measured at coefh {', '.join(f'{at:g}' for at in by_coefh)}, "
                "validation/wave1)")
    finest = finest_measured(measured, resolution)
    if finest is None:
        coarsest, value = measured[0]
        return (f"not measured below {quantity.symbol} = {coarsest:g}, where "
                f"{quantity.describe(value)} with the {gradient} pressure gradient at coefh "
                f"{coefh:g} (validation/wave1); at {quantity.symbol} = {resolution:.1f} expect "
                "more: refine dp")
    return finest


def less_at_another_coefh(by_coefh: dict, resolution: float, value: float,
                          quantity: Quantity) -> str:
    """'; with coefh = X it loses Y % ...' for each coefh measured to lose less here."""
    text = ""
    for at, table in by_coefh.items():
        other = finest_measured(table, resolution)
        if other is not None and other[1] < value:
            text += (f"; with coefh = {at:g} {quantity.describe(other[1])} (at "
                     f"{quantity.symbol} = {other[0]:g}, {COEFH_COST[at]})")
    return text


def finest_measured(table, resolution: float) -> tuple[float, float] | None:
    """The entry of a (resolution, value) table, coarsest first, of the finest run not finer than
    resolution (to a rounding); None below the coarsest."""
    below = [entry for entry in table if entry[0] <= resolution * (1 + 1e-6)]
    return below[-1] if below else None
