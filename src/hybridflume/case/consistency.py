"""Problems of a case that no single field shows: geometry conflicts and settings that cannot
resolve what they ask for. Each problem is one line naming the fields, the values and the fix,
raised with the schema's own (`schema.validate_case`), before anything is built or written.

- solids: every structure in the tank (a fixed one may run into an end wall, which cuts it),
  none overlapping another or standing at or behind the piston face, a moving body clear of
  the end walls over its whole path;
- the bed under the tank top; gauges in the water column (not inside the bed, not above the
  top); a water region that overlaps the tank;
- the wave model's grid: at least 8 cells, a sponge shorter than the flume;
- a hybrid case: the joint fits the flume and both its parts (`coupling.hybrid.parts`) are
  consistent cases;
- waves the resolution can carry: a wavelength of at least 8 dp (SPH) or 8 dx (wave model),
  checked with the deep-water length g T^2 / (2 pi) (the shortest at any depth), so a period
  too short gets this line and no overflow of the dispersion relation;
- dtmin below h / c0 (a Courant number of 1), with a warning above cflnumber h / c0 (every
  step then at the floor);
- a warning where the particle lattice moves a structure's crest level by more than a tenth of
  its freeboard.
"""

from __future__ import annotations

import warnings

import numpy as np

from .geometry import points_in_polygon, structure_polygon
from .schema import Case, CaseWarning, LinearMotion, Oscillation, segments_cross

MIN_CELLS = 8
MIN_POINTS_PER_WAVELENGTH = 8


def case_problems(case: Case) -> list[str]:
    """Every problem found; an empty list for a consistent case."""
    from .setup import geometric_setup

    setup = geometric_setup(case)
    problems = _bed_problems(case, setup) + _gauge_problems(case, setup)
    problems += _wave_problems(case)
    if case.solver == "sph":
        problems += _solid_problems(case, setup) + _dtmin_problems(case, setup)
        _warn_of_crests_on_the_lattice(case)
    elif case.solver == "hybrid":
        problems += _hybrid_problems(case)
    elif case.wave_model is not None:
        problems += _grid_problems(case)
    return problems


def _hybrid_problems(case: Case) -> list[str]:
    """Structures in the SPH part, the coupling's layout and the problems of the two cases it
    stands for."""
    from ..coupling.hybrid import parts
    from .setup import geometric_setup

    x, bed = case.coupling.x, geometric_setup(case).bed
    problems = [f"structures '{s.name}' starts seaward of coupling.x = {x}: the structures "
                "stand in the SPH part, shoreward of the coupling zone; move the coupling "
                "point seaward" for s in case.structures
                if structure_polygon(s, bed)[:, 0].min() <= x]
    try:
        parts(case)
    except ValueError as err:
        problems += str(err).splitlines()
    return problems


def _bed_problems(case: Case, setup) -> list[str]:
    d, problems = case.domain, []
    if d.z_top is not None and max(setup.bed_z) >= d.z_top:
        problems.append(f"domain.bathymetry reaches z = {max(setup.bed_z):g}, at or above "
                        f"domain.z_top = {d.z_top:g}; raise z_top above the highest bed point")
    if d.water_region is not None:
        xs = [p[0] for p in d.water_region]
        if max(xs) <= d.x_min or min(xs) >= d.x_max:
            problems.append(f"domain.water_region spans x = {min(xs):g}..{max(xs):g}, outside "
                            f"the tank {d.x_min:g}..{d.x_max:g}; move it into the tank")
    return problems


def _gauge_problems(case: Case, setup) -> list[str]:
    problems = []
    for g in case.gauges:
        if g.z is None or g.kind not in ("velocity", "pressure"):
            continue
        bed = float(setup.bed(g.x))
        if g.z < bed - 1e-9:
            problems.append(f"gauges '{g.name}'.z = {g.z:g}: inside the bed (z_b = {bed:g} at "
                            f"x = {g.x:g}); put it at or above the bed")
        elif g.z > setup.z_top:
            problems.append(f"gauges '{g.name}'.z = {g.z:g}: above the tank top "
                            f"(z = {setup.z_top:g}); put it below it")
    return problems


def _polygons(case: Case, setup) -> list[tuple[str, np.ndarray]]:
    return [(s.name, structure_polygon(s, setup.bed)) for s in case.structures]


COLLISION_SAMPLES = 33


def _overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Two outlines overlap: an edge of one crosses an edge of the other, or one holds a
    corner of the other."""
    if points_in_polygon(a[:, 0], a[:, 1], b).any() or \
            points_in_polygon(b[:, 0], b[:, 1], a).any():
        return True
    return any(segments_cross(a[i - 1], a[i], b[j - 1], b[j])
               for i in range(len(a)) for j in range(len(b)))


def _motion_range(motion, tmax: float) -> tuple[float, float]:
    """Smallest and largest horizontal displacement of a prescribed motion over the run."""
    if isinstance(motion, Oscillation):
        s = np.sin(motion.phase)
        low, high = sorted(((-1 - s) * motion.amplitude[0], (1 - s) * motion.amplitude[0]))
        return low, high
    if isinstance(motion, LinearMotion):
        end = motion.velocity[0] * (min(motion.stop, tmax) - motion.start) \
            if tmax > motion.start else 0.0
        return min(0.0, end), max(0.0, end)
    return 0.0, 0.0


def _collision(a, sa, b, sb, tmax: float) -> list[str]:
    """A moving body that its horizontal motion drives into another structure (its outline
    tried at COLLISION_SAMPLES positions over the motion's range)."""
    for (name, poly), s, (other, fixed) in ((a, sa, b), (b, sb, a)):
        if s.motion is None:
            continue
        low, high = _motion_range(s.motion, tmax)
        for dx in np.linspace(low, high, COLLISION_SAMPLES):
            if dx != 0.0 and _overlap(poly + np.array([dx, 0.0]), fixed):
                return [f"structures '{name}' moves into '{other}' (at a displacement of "
                        f"{dx:+.3g} m of its motion's {low:+.3g}..{high:+.3g} m); shorten its "
                        "motion or move one of them"]
    return []


def _solid_problems(case: Case, setup) -> list[str]:
    d, problems = case.domain, []
    polys = _polygons(case, setup)
    for (name, poly), s in zip(polys, case.structures, strict=True):
        x0, x1 = poly[:, 0].min(), poly[:, 0].max()
        if x0 >= d.x_max or x1 <= d.x_min:
            problems.append(f"structures '{name}' spans x = {x0:g}..{x1:g}, outside the tank "
                            f"{d.x_min:g}..{d.x_max:g}; move it into the tank")
        elif s.motion is not None:
            # A fixed structure may run into an end wall (a dike's crest cut by it); a moving
            # body must stay clear of the walls over its whole path.
            low, high = _motion_range(s.motion, case.numerics.tmax)
            if x0 + low < d.x_min or x1 + high > d.x_max:
                problems.append(f"structures '{name}' moves over x = {x0 + low:g}.."
                                f"{x1 + high:g}, through the tank's end wall ({d.x_min:g}.."
                                f"{d.x_max:g}); shorten its motion or move it")
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            if _overlap(polys[i][1], polys[j][1]):
                problems.append(f"structures '{polys[i][0]}' and '{polys[j][0]}' overlap (a "
                                "structure stands down into the bed); give a wall on a dike as "
                                "its parapet, merge them into one polygon, or move one")
            else:
                problems += _collision(polys[i], case.structures[i], polys[j],
                                       case.structures[j], case.numerics.tmax)
    if case.wavemaker is not None:
        for name, poly in polys:
            if poly[:, 0].min() <= setup.piston_x:
                problems.append(f"structures '{name}' starts at x = {poly[:, 0].min():g}, at "
                                f"or behind the piston face (x = {setup.piston_x:g}); move it "
                                "shoreward of the paddle, or the paddle seaward")
    return problems


CREST_TOLERANCE = 0.1  # of the freeboard: overtopping falls exponentially with Rc / Hm0


def resolved_level(level: float, still_water_level: float, dp: float) -> float:
    """Where a horizontal face at `level` stands on the particle lattice: the nodes lie at the
    still water level +- (j + 1/2) dp (geometry.build_particles), a solid node fills dp around
    it, so the face is the still water level plus a whole number of dp: the top of the highest
    node below the level."""
    return still_water_level + dp * np.ceil((level - still_water_level) / dp - 0.5)


def _warn_of_crests_on_the_lattice(case: Case) -> None:
    """A crest (a dike's or wall's, a parapet's top, a polygon's top) that the lattice moves
    by more than CREST_TOLERANCE of its freeboard: legal, but the overtopping is then that of
    another structure (a 0.04 m freeboard stands at 0.05 m at dp 0.025 m)."""
    swl, dp = case.domain.still_water_level, case.numerics.dp
    for s in case.structures:
        levels = {"crest": s.crest} if hasattr(s, "crest") else {"top": s.top()}
        if levels.get("crest", s.top()) != s.top():
            levels["parapet's top"] = s.top()
        for what, level in levels.items():
            freeboard = level - swl
            moved = resolved_level(level, swl, dp) - level
            if abs(moved) > max(CREST_TOLERANCE * abs(freeboard), 1e-9):
                warnings.warn(
                    f"structures '{s.name}': its {what} at z = {level:g} m stands at "
                    f"{level + moved:.4g} m on the particle lattice (dp = {dp:g} m; faces lie "
                    f"whole dp from the still water level), a freeboard of "
                    f"{freeboard + moved:.4g} m for {freeboard:.4g} m; refine dp or give the "
                    "level a whole number of dp above the still water", CaseWarning,
                    stacklevel=3)


def _grid_problems(case: Case) -> list[str]:
    d, s, problems = case.domain, case.wave_model, []
    length = d.x_max - d.x_min
    cells = length / s.dx
    if cells < MIN_CELLS:
        problems.append(f"wave_model.dx = {s.dx:g}: only {cells:.1f} cells over the flume "
                        f"({length:g} m); use dx <= {length / MIN_CELLS:.3g}")
    if s.sponge_width >= length:
        problems.append(f"wave_model.sponge_width = {s.sponge_width:g}: as wide as the flume "
                        f"({length:g} m) or wider; leave water in front of it (a few "
                        "wavelengths are usual)")
    return problems


def _wave_problems(case: Case) -> list[str]:
    if case.solver == "sph" and case.wavemaker is not None:
        w, spacing, name = case.wavemaker, case.numerics.dp, "dp"
        section = "wavemaker"
    elif case.solver == "wave_model" and case.wave_model is not None \
            and case.wave_model.incident is not None:
        w, spacing, name = case.wave_model.incident, case.wave_model.dx, "dx"
        section = "wave_model.incident"
    else:
        return []
    period = w.period if w.period is not None else w.tp
    if period is None or spacing is None:
        return []
    key = "period" if w.period is not None else "tp"
    deep = case.numerics.gravity * period**2 / (2 * np.pi)
    if deep < MIN_POINTS_PER_WAVELENGTH * spacing:
        return [f"{section}.{key} = {period:g}: the wave is at most {deep:.3g} m long, "
                f"less than {MIN_POINTS_PER_WAVELENGTH} {name} = {spacing:g} m; lengthen the "
                f"period or refine {name}"]
    return []


def _dtmin_problems(case: Case, setup) -> list[str]:
    """A floor at or above h / c0 (Courant number 1 in still water) forces steps no explicit
    scheme is stable at: an error. One above cflnumber h / c0 makes every step the floor's
    (legal, for a test of the floor; doubtful otherwise): a warning."""
    from .setup import sound_speed

    n = case.numerics
    if n.dtmin is None:
        return []
    courant_one = setup.h / sound_speed(case, case.max_depth())
    if n.dtmin >= courant_one:
        return [f"numerics.dtmin = {n.dtmin:g}: at or above h / c0 = {courant_one:.3g} s, a "
                "Courant number of 1, so every step would be unstable; leave dtmin out or set "
                f"it below {0.1 * n.cflnumber * courant_one:.2g}"]
    if n.dtmin >= n.cflnumber * courant_one:
        warnings.warn(f"numerics.dtmin = {n.dtmin:g}: above the still-water step "
                      f"{n.cflnumber * courant_one:.3g} s, so every step is taken at the floor;"
                      " leave dtmin out unless that is what you test", CaseWarning,
                      stacklevel=3)
    return []
