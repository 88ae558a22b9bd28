"""Piston wavemaker theory (seed appendix D section 3.1).

- Biesel transfer function (eq. 6/8): H / S0 = m1 = 2 sinh^2(kd) / (sinh(kd) cosh(kd) + kd).
- Madsen (1971) second order, in the form of Hughes (1993) (eq. 9; the converted seed text misplaces
  a bracket, the dimensionally consistent form is):
      e(t) = S0/2 sin(w t + d) + H^2/(32 d) (3 cosh(kd)/sinh^3(kd) - 2/m1) sin(2 w t + 2 d),
  valid for Ursell numbers H L^2 / d^3 < 8 pi^2 / 3 (a warning beyond).
- Breaking limits: McCowan (1894) H/d <= 0.78; Miche (1944) H/L <= 0.142 tanh(kd).
- Start-up ramp r(t) = (1 - cos(pi t / T_ramp)) / 2 for t < T_ramp, applied to the displacement;
  the paddle velocity is the exact derivative of the ramped displacement.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .bound import bound_pairs
from .dispersion import G, group_velocity_ratio, wavenumber
from .spectra import Components, cosine_sum

URSELL_LIMIT = 8 * np.pi**2 / 3
MCCOWAN = 0.78
MICHE = 0.142


class WaveWarning(UserWarning):
    """A requested wave outside the validity of its theory or beyond breaking."""


def biesel_height_to_stroke(kd):
    """m1 = H / S0 of a piston wavemaker (Biesel & Suquet 1951; seed appendix D eq. 6)."""
    kd = np.asarray(kd, dtype=float)
    # The same ratio divided through by sinh(kd) cosh(kd): finite for deep water too.
    with np.errstate(over="ignore"):
        return 2 * np.tanh(kd) / (1 + 2 * kd / np.sinh(2 * kd))


def madsen_second_order_amplitude(height: float, depth: float, kd: float) -> float:
    """Amplitude of the 2nd-harmonic paddle motion (Madsen 1971, Hughes 1993; eq. 9) [m]."""
    m1 = biesel_height_to_stroke(kd)
    return height**2 / (32 * depth) * (3 * np.cosh(kd) / np.sinh(kd) ** 3 - 2 / m1)


def ursell_number(height: float, length: float, depth: float) -> float:
    return height * length**2 / depth**3


def check_regular_wave(height: float, period: float, depth: float, order: int,
                       g: float = G) -> list[str]:
    """Warnings for a regular wave: breaking (McCowan, Miche) and Madsen's Ursell limit."""
    k = wavenumber(2 * np.pi / period, depth, g)
    length = 2 * np.pi / k
    found = []
    if height / depth > MCCOWAN:
        found.append(f"H/d = {height / depth:.3f} > {MCCOWAN} (McCowan): the wave breaks on "
                     "this depth; lower H or deepen the water")
    limit = MICHE * np.tanh(k * depth)
    if height / length > limit:
        found.append(f"H/L = {height / length:.4f} > {limit:.4f} (Miche): the wave is too steep "
                     "and breaks; lower H or lengthen T")
    ur = ursell_number(height, length, depth)
    if order == 2 and ur >= URSELL_LIMIT:
        found.append(f"Ursell number H L^2/d^3 = {ur:.1f} >= 8 pi^2/3 = {URSELL_LIMIT:.1f}: "
                     "outside Madsen's 2nd-order paddle theory; consider order = 1 or a "
                     "cnoidal/solitary generation")
    for message in found:
        warnings.warn(message, WaveWarning, stacklevel=2)
    return found


def ramp(t, duration: float):
    """Start-up ramp and its time derivative: r = (1 - cos(pi t / T)) / 2 for t < T, else 1."""
    t = np.asarray(t, dtype=float)
    if duration <= 0:
        return np.ones_like(t), np.zeros_like(t)
    inside = t < duration
    r = np.where(inside, 0.5 * (1 - np.cos(np.pi * np.clip(t, 0, duration) / duration)), 1.0)
    dr = np.where(inside & (t > 0), 0.5 * np.pi / duration * np.sin(np.pi * t / duration), 0.0)
    return r, dr


@dataclass(frozen=True)
class RegularPaddle:
    """Piston motion e(t) for a regular wave of height H, period T on depth d (eqs. 7, 9)."""

    height: float
    period: float
    depth: float
    order: int = 2
    phase: float = 0.0
    ramp_time: float = 0.0
    g: float = G

    @property
    def kd(self) -> float:
        return wavenumber(2 * np.pi / self.period, self.depth, self.g) * self.depth

    @property
    def stroke(self) -> float:
        """S0 = H / m1 [m]."""
        return self.height / biesel_height_to_stroke(self.kd)

    @cached_property
    def _harmonics(self):
        """(amplitude, angular frequency, phase) of each harmonic of the motion."""
        om = 2 * np.pi / self.period
        parts = [(0.5 * self.stroke, om, self.phase)]
        if self.order >= 2:
            a2 = madsen_second_order_amplitude(self.height, self.depth, self.kd)
            parts.append((a2, 2 * om, 2 * self.phase))
        return parts

    def displacement(self, t):
        """Paddle displacement e(t) [m] from its rest position."""
        t = np.asarray(t, dtype=float)
        e = sum(a * np.sin(w * t + p) for a, w, p in self._harmonics)
        return ramp(t, self.ramp_time)[0] * e

    def velocity(self, t):
        """de/dt [m/s], consistent with :meth:`displacement` (ramp included)."""
        t = np.asarray(t, dtype=float)
        e = sum(a * np.sin(w * t + p) for a, w, p in self._harmonics)
        de = sum(a * w * np.cos(w * t + p) for a, w, p in self._harmonics)
        r, dr = ramp(t, self.ramp_time)
        return r * de + dr * e


def subharmonic_stroke(components: Components, depth: float, g: float = G,
                       min_frequency: float = 0.0):
    """Second-order sub-harmonic paddle motion of a piston for first-order components
    eta1 = sum a_i cos(w_i t + phi_i) at the paddle: per pair i < j (f_j > f_i)
        X2 = sum (a_i a_j / d) [D_ji / dk - (1/m1_j - 1/m1_i) / 2] sin(dw t + phi_j - phi_i),
    dw = w_j - w_i, dk = k_j - k_i, D the bound-wave coefficient (waves.bound), m1 Biesel's H/S.
    It is the volume balance at the paddle of Sand (1982) and Barthel et al. (1983): the paddle
    supplies the bound wave's second-order flux (dw/dk) D a_i a_j, less the flux d(X1 eta1)/dt
    that its first-order excursion X1 already carries, so no free (parasitic) long wave is
    radiated. This is Schaeffer's (1996) sub-harmonic transfer function with its progressive
    terms only: his evanescent-mode contribution, and the depth variation of the bound-wave
    velocity that a piston cannot follow, are left out (both vanish as dk d -> 0).

    Pairs closer than min_frequency [Hz] are left out: their X2 grows as 1/dw, so within a run
    shorter than 1/dw they are a drift of the paddle rather than a wave (centimetres for a lab
    sea), which the ramp would start as a step.

    Returns (amplitude [pairs], angular frequency [pairs], phase [pairs]) of X2 = A sin(w t + p).
    """
    b = bound_pairs(components, depth, g, min_frequency)
    a = components.amplitude
    inv_m1 = 1.0 / biesel_height_to_stroke(
        wavenumber(2 * np.pi * components.frequency, depth, g) * depth)
    stroke = (b.amplitude / b.dk - 0.5 * a[b.i] * a[b.j] * (inv_m1[b.j] - inv_m1[b.i])) / depth
    return stroke, b.omega, b.phase


@dataclass(frozen=True)
class IrregularPaddle:
    """Piston motion for wave components eta = sum a_i cos(w_i t + phi_i) at the paddle:
    first order e1 = sum (a_i / m1(k_i d)) sin(w_i t + phi_i) (eq. 7 per component); at order 2
    plus the sub-harmonic correction of :func:`subharmonic_stroke` (the bound long wave)."""

    components: Components
    depth: float
    ramp_time: float = 0.0
    order: int = 1
    g: float = G
    min_difference_frequency: float = 0.0   # see subharmonic_stroke

    @cached_property
    def _harmonics(self):
        """(amplitude, angular frequency, phase) of every sine term of the motion."""
        omega = 2 * np.pi * self.components.frequency
        kd = wavenumber(omega, self.depth, self.g) * self.depth
        parts = [(self.components.amplitude / biesel_height_to_stroke(kd), omega,
                  self.components.phase)]
        if self.order >= 2:
            parts.append(subharmonic_stroke(self.components, self.depth, self.g,
                                            self.min_difference_frequency))
        return tuple(np.concatenate(p) for p in zip(*parts, strict=True))

    def _sum(self, t):
        """(e, de/dt) without the ramp: e = sum A sin(w t + p) = sum A cos(w t + p - pi/2)."""
        amp, om, ph = self._harmonics
        return cosine_sum(t, om, ph - 0.5 * np.pi, amp), cosine_sum(t, om, ph, amp * om)

    def displacement(self, t):
        return ramp(t, self.ramp_time)[0] * self._sum(t)[0]

    def velocity(self, t):
        e, de = self._sum(t)
        r, dr = ramp(t, self.ramp_time)
        return r * de + dr * e

    def elevation(self, x: float, t):
        """The first-order target elevation at x [m] from the paddle (linear theory):
        eta = sum a_i r(t - x / cg_i) cos(w_i t - k_i x + phi_i), each component started by the
        paddle's ramp delayed by its group-velocity travel time, so a record that begins before
        the slow short components arrive is compared with what can have arrived."""
        t = np.asarray(t, dtype=float)
        omega = 2 * np.pi * self.components.frequency
        k = wavenumber(omega, self.depth, self.g)
        arrival = x / (omega / k * group_velocity_ratio(k * self.depth))
        started = ramp(t[..., None] - arrival, self.ramp_time)[0] * (t[..., None] >= arrival)
        terms = self.components.amplitude * np.cos(omega * t[..., None] - k * x
                                                   + self.components.phase)
        return np.sum(started * terms, axis=-1)


class SeriesPaddle:
    """Piston motion from a user time series of displacement (two columns: t [s], e [m]).

    A cubic spline through the samples (scipy, not-a-knot) gives displacement and velocity
    consistently (the velocity is the spline's exact derivative); before the first sample the
    paddle rests at e(t0), after the last it stays at e(t_end) at rest.
    """

    def __init__(self, times, displacement):
        from scipy.interpolate import CubicSpline

        t = np.asarray(times, dtype=float)
        e = np.asarray(displacement, dtype=float)
        if t.ndim != 1 or t.shape != e.shape or len(t) < 4:
            raise ValueError("a paddle series needs at least 4 (t, e) samples in two columns")
        if np.any(np.diff(t) <= 0):
            raise ValueError("paddle series: times must increase strictly")
        self.t0, self.t1 = float(t[0]), float(t[-1])
        self._spline = CubicSpline(t, e)

    @classmethod
    def from_file(cls, path) -> SeriesPaddle:
        data = np.loadtxt(path, comments=("#", "%"), ndmin=2)
        if data.shape[1] < 2:
            raise ValueError(f"{path}: a paddle series needs two columns, t [s] and e [m]")
        return cls(data[:, 0], data[:, 1])

    def displacement(self, t):
        return self._spline(np.clip(np.asarray(t, dtype=float), self.t0, self.t1))

    def velocity(self, t):
        t = np.asarray(t, dtype=float)
        inside = (t >= self.t0) & (t <= self.t1)
        return np.where(inside, self._spline(np.clip(t, self.t0, self.t1), 1), 0.0)
