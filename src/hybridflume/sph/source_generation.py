"""Source generation (SG): the case's relaxation zones for the core (`cpp/sph/step_terms.hpp`).

Inside a zone of width Wsg about x_c the fluid velocity is relaxed every step towards a target
wave, u <- u + F (u_target - u) (seed appendix A eqs. 1-2; eqs. 5-6 with SWASH's velocities),
F from the weighting C(xi), xi = 2 (x - x_c) / Wsg:
- "tanh": the seed's eq. 7 with (alpha, beta); (0.1, 5) is the seed's optimum against
  re-reflection (appendix A section V.D). The seed says (0.5, 2.5) reproduces Ni & Feng's
  shape: it is within 0.042 of cos^2(pi xi / 2) but up to 0.21 from their quarter cosine,
  which (0.865, 0.873) reproduces within 1e-4 (tests/test_source_generation.py);
- "ni_feng": Ni & Feng's (2013) quarter cosine each side of the centre, C = cos(pi xi / 2)
  (the cosine DualSPHysics' relaxation zone keeps beside eq. 7);
- "table": (xi, C) rows, linear between them.
The target comes through the kinematics interface (`waves.kinematics`, `coupling.records`):
Stokes 2nd order, Fenton's stream function, an irregular sea (with its bound long wave at
order 2), a wave-model export or a SWASH table. Python tabulates it on the zone's nodes (x every
dp, SIGMA_LEVELS levels from the bed to the target's surface) at frame times; the core
interpolates bilinearly in (x, sigma) and linearly in time between two frames. Frames are
FRAMES_PER_PERIOD per period of the shortest wave of a theory target (the linear interpolation
in time errs by (w dt)^2 / 8 = 2e-3 of the amplitude at 50), or a record's own times (where
the record itself is linear in time). A theory target's Eulerian velocities carry the waves'
mass flux M shoreward; with return_flow the zone adds the depth-uniform return current
-r(t)^2 M / d (r the start-up ramp) that a closed flume has, so it does not pump water.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..case.schema import Case, SourceGeneration
from ..case.setup import Setup
from ..coupling.records import LayeredRecord, read_record
from ..waves.dispersion import free_wave_flux, wavelength
from ..waves.kinematics import StreamFunctionKinematics, irregular_kinematics, stokes_kinematics
from ..waves.paddle import ramp
from ..waves.spectra import generated_band, sea_components

SIGMA_LEVELS = 25
FRAMES_PER_PERIOD = 50
MIN_NODES = 9


def tanh_weighting(xi, alpha: float, beta: float) -> np.ndarray:
    """Seed appendix A eq. 7: 1 at xi = 0, 0 at xi = +-1."""
    xi = np.asarray(xi, dtype=float)
    edge = np.tanh((1 + alpha) * beta) - np.tanh((1 - alpha) * beta)
    top = np.tanh(alpha * beta) - np.tanh(-alpha * beta)
    c = (np.tanh((xi + alpha) * beta) - np.tanh((xi - alpha) * beta) - edge) / (top - edge)
    return np.where(np.abs(xi) <= 1, np.clip(c, 0.0, 1.0), 0.0)


def ni_feng_weighting(xi) -> np.ndarray:
    """Ni & Feng (2013): a quarter cosine each side of the centre, cos(pi xi / 2)."""
    xi = np.asarray(xi, dtype=float)
    return np.where(np.abs(xi) <= 1, np.cos(0.5 * np.pi * np.clip(xi, -1, 1)), 0.0)


def weighting(sg: SourceGeneration, xi) -> np.ndarray:
    """C(xi) of a zone's weighting."""
    if sg.weighting == "tanh":
        return tanh_weighting(xi, sg.alpha, sg.beta)
    if sg.weighting == "ni_feng":
        return ni_feng_weighting(xi)
    rows = np.asarray(sg.table, dtype=float)
    return np.interp(xi, rows[:, 0], rows[:, 1], left=0.0, right=0.0)


def zone_width(sg: SourceGeneration, setup: Setup) -> float:
    """Wsg: as given, else one wavelength of the target at the zone's depth (L/Wsg = 1)."""
    if sg.width is not None:
        return sg.width
    return wavelength(sg.wave_period, float(setup.depth(sg.x)), setup.g)


def target_kinematics(sg: SourceGeneration, setup: Setup, tmax: float):
    """The zone's target through the kinematics interface; theory waves stand on the depth at
    the zone's centre with their crest there at t = 0."""
    if sg.source is not None:
        return read_record(sg.source, setup, sg.swash_input, "source_generation")
    depth, g = float(setup.depth(sg.x)), setup.g
    if sg.type == "regular":
        return stokes_kinematics(sg.height, sg.period, depth, sg.order, x0=sg.x,
                                 ramp_time=sg.ramp, g=g)
    if sg.type == "stream_function":
        return StreamFunctionKinematics(sg.height, sg.period, depth, sg.stream_order, x0=sg.x,
                                        ramp_time=sg.ramp, g=g)
    # Difference frequencies below 1/tmax cannot be a wave within the run (as for the piston).
    return irregular_kinematics(sea_components(sg), depth, sg.order, x0=sg.x,
                                ramp_time=sg.ramp, g=g, min_difference_frequency=1.0 / tmax)


def generated_target(case: Case, setup: Setup):
    """The target kinematics of the case's generator (`Case.generator`): the wavemaker's
    (`sph.wavemaker.target_kinematics`) or the first theory source zone's; None otherwise."""
    from .wavemaker import target_kinematics as paddle_target

    w = case.generator
    if w is None:
        return None
    if w is case.wavemaker:
        return paddle_target(case, setup)
    return target_kinematics(w, setup, case.numerics.tmax)


def return_flow_flux(sg: SourceGeneration, setup: Setup) -> float:
    """The mean volume flux of the target's free waves per unit width (`free_wave_flux`), for
    return_flow; 0 for records, whose own model carries its mean flow."""
    if not sg.return_flow or sg.source is not None:
        return 0.0
    if sg.type == "irregular":
        comp = sea_components(sg)
        freq, amp = comp.frequency, comp.amplitude
    else:
        freq, amp = 1.0 / sg.period, 0.5 * sg.height
    return free_wave_flux(freq, amp, float(setup.depth(sg.x)), setup.g)


def frame_interval(sg: SourceGeneration, kin) -> float:
    """Time between target frames: a record's own spacing, else the shortest period / 50."""
    if isinstance(kin, LayeredRecord):
        # SWASH writes its times in ms (HHMMSS.sss): the spacing to the microsecond.
        return float(np.round(np.median(np.diff(kin.t)), 6))
    if sg.type == "irregular":
        return 1.0 / (FRAMES_PER_PERIOD * float(np.max(sea_components(sg).frequency)))
    return sg.period / (FRAMES_PER_PERIOD * (sg.order if sg.type == "regular" else 4))


@dataclass
class SourceZone:
    """One relaxation zone: its nodes, target and the frames it hands the engine."""

    sg: SourceGeneration
    kinematics: object
    x_nodes: np.ndarray
    bed: np.ndarray
    interval: float
    flux: float
    depth: float
    zone_id: int = -1
    frame_index: int | None = None         # k of the frames k dt_f, (k + 1) dt_f in the engine
    kept: tuple[int, tuple] | None = None  # the later of them, reused as the next earlier one

    @classmethod
    def build(cls, sg: SourceGeneration, setup: Setup, tmax: float) -> SourceZone:
        width = zone_width(sg, setup)
        n = max(MIN_NODES, int(np.ceil(width / setup.dp)) + 1)
        x = np.linspace(sg.x - width / 2, sg.x + width / 2, n)
        kin = target_kinematics(sg, setup, tmax)
        return cls(sg, kin, x, setup.bed(x).astype(float), frame_interval(sg, kin),
                   return_flow_flux(sg, setup), float(setup.depth(sg.x)))

    @property
    def width(self) -> float:
        return float(self.x_nodes[-1] - self.x_nodes[0])

    def weights(self) -> np.ndarray:
        return weighting(self.sg, 2.0 * (self.x_nodes - self.sg.x) / self.width)

    def attach(self, engine) -> None:
        """Add the zone to the engine's step terms (after those added before)."""
        self.zone_id = engine.add_relaxation(
            float(self.x_nodes[0]), float(self.x_nodes[1] - self.x_nodes[0]),
            self.weights().astype(np.float32), self.bed.astype(np.float32), SIGMA_LEVELS,
            self.sg.coefdt, self.sg.vertical)
        self.frame_index = self.kept = None

    def frame(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """eta [nx], u and w [nx, nsig] of the target at t on the zone's nodes."""
        x = self.x_nodes
        eta = np.asarray(self.kinematics.eta(x, t), dtype=float)
        sigma = np.linspace(0.0, 1.0, SIGMA_LEVELS)
        z = self.bed[:, None] + sigma[None, :] * (eta - self.bed)[:, None]
        u, w = self.kinematics.velocity(x[:, None], z, t)
        u = np.asarray(u, dtype=float)
        if self.flux:
            u = u - ramp(np.asarray(t, dtype=float), self.sg.ramp)[0] ** 2 * self.flux / self.depth
        return eta, u, np.asarray(w, dtype=float)

    def update(self, engine) -> None:
        """Give the engine the two frames around the end of its next step."""
        k = int(np.floor((engine.time + engine.dt_next) / self.interval))
        if k == self.frame_index:
            return
        earlier = self.kept[1] if self.kept is not None and self.kept[0] == k \
            else self.frame(k * self.interval)
        later = self.frame((k + 1) * self.interval)
        self.kept = (k + 1, later)
        engine.set_relaxation_frames(
            self.zone_id, k * self.interval, (k + 1) * self.interval,
            *(np.concatenate([a.ravel(), b.ravel()]).astype(np.float32)
              for a, b in zip(earlier, later, strict=True)))
        self.frame_index = k


def zone_summary(zone: SourceZone, index: int, setup: Setup, ps) -> list[tuple[str, str]]:
    """Rows for `check`: the zone, its particles, L/Wsg, the weighting and C(x), the target."""
    sg, name = zone.sg, f"source zone {index}"
    a, b = zone.x_nodes[0], zone.x_nodes[-1]
    inside = int(np.sum((ps.type == 0) & (ps.x >= a) & (ps.x <= b)))
    rows = [(name, f"x = {a:.4g} .. {b:.4g} m (Wsg = {zone.width:.4g} m), {inside:,} fluid "
                   "particles in it")]
    if sg.wave_period is not None:
        length = wavelength(sg.wave_period, zone.depth, setup.g)
        height = sg.height if sg.height is not None else sg.hm0
        rows.append(("target", f"{sg.type}: H = {height:g} m, T = {sg.wave_period:g} s, "
                     f"L = {length:.4g} m on d = {zone.depth:.4g} m, L/Wsg = "
                     f"{length / zone.width:.3g}, H/dp = {height / setup.dp:.1f}"))
        if sg.type == "irregular":
            rows.append(("spectrum", generated_band(sg)))
    else:
        kin = zone.kinematics
        rows.append(("target", f"{sg.source}: {kin.layers} layers, x = {kin.x[0]:g} .. "
                     f"{kin.x[-1]:g} m, t = {kin.t[0]:g} .. {kin.t[-1]:g} s"))
    shape = {"tanh": f"tanh (eq. 7, alpha {sg.alpha:g}, beta {sg.beta:g})",
             "ni_feng": "Ni & Feng quarter cosine", "table": "table"}[sg.weighting]
    xi = np.array([0.0, 0.25, 0.5, 0.75, 0.9])
    c = ", ".join(f"{v:.3f}" for v in weighting(sg, xi))
    rows.append(("weighting", f"{shape}: C at |xi| = 0, .25, .5, .75, .9: {c}"))
    rule = (f"F = 1 - exp(-coefdt C dt), coefdt = {sg.coefdt:g} 1/s" if sg.coefdt > 0
            else "F = C every step (coefdt = 0)")
    rows.append(("relaxation", f"{rule}; u{' and w' if sg.vertical else ''}; target frames "
                 f"every {zone.interval:.4g} s" + (f"; return current "
                 f"{-zone.flux / zone.depth:.4f} m/s" if zone.flux else "")))
    return rows


def source_zones(case: Case, setup: Setup) -> list[SourceZone]:
    """The case's [[source_generation]] zones."""
    return [SourceZone.build(sg, setup, case.numerics.tmax) for sg in case.source_generation]


def source_damping(case: Case, setup: Setup) -> list[tuple[float, float, float, float, float]]:
    """The damping zone behind each source zone (offshore side, seed appendix A Fig. 1): from
    the zone's offshore edge to the wall at x_min, at full strength at the wall."""
    out = []
    for sg in case.source_generation:
        x0 = sg.x - zone_width(sg, setup) / 2
        if sg.damping and x0 - setup.x_min > setup.dp:
            out.append((x0, setup.x_min, sg.damping_beta, -np.inf, np.inf))
    return out
