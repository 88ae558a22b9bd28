"""Incident waves at the generating boundary, from the wave theory of `hybridflume.waves`.

Layer velocities are the exact layer averages of the theory's velocity profile: for spectral
components linear theory,
  u_k = a w / sinh(kd) [sinh(k(z_top + d)) - sinh(k(z_bot + d))] / (k h_k) cos(w t + phi),
for regular waves Stokes first or second order (`waves.stokes.StokesWave.layer_velocity`, the
bound second harmonic included), so the vertical structure of a K-layer boundary is consistent
with the wave whatever K; a start-up ramp (`waves.paddle.ramp`) applies to eta and u alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..waves.bound import bound_pairs
from ..waves.paddle import ramp
from ..waves.spectra import Components
from ..waves.stokes import StokesWave, linear_layer_velocity


class Harmonics:
    """Base of the incident signals: the harmonics: eta = r(t) sum A_n cos(w_n t + p_n) and
    u_k = r(t) sum U_nk cos(w_n t + p_n), the form the core evaluates at every step."""

    ramp_time: float = 0.0

    def harmonics(self):
        """(omega [N], phase [N], eta amplitude [N], layer velocity amplitude [N, K])."""
        raise NotImplementedError

    def __call__(self, t):
        """Incident elevation eta(t) [nt] and layer velocities u(t) [nt, layer], bottom to top."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        omega, phase, eta_amp, u_amp = self.harmonics()
        cos = np.cos(np.outer(t, omega) + phase)
        r = ramp(t, self.ramp_time)[0]
        return r * (cos @ eta_amp), r[:, None] * (cos @ u_amp)


@dataclass
class SpectralIncident(Harmonics):
    """Linear superposition of components eta = sum a cos(w t + phi) at the boundary; at order 2
    plus their bound long wave (waves.bound, pairs at least min_difference_frequency apart) with
    the depth-uniform velocity that carries its flux, u = (dw/dk) eta2 / d (the volume balance
    of the bound wave, as for the paddle in waves.paddle.subharmonic_stroke), so the boundary
    does not radiate the free long waves a first-order signal would."""

    components: Components
    depth: float
    layers: int
    ramp_time: float = 0.0
    order: int = 1
    min_difference_frequency: float = 0.0

    def harmonics(self):
        c = self.components
        omega = 2 * np.pi * c.frequency
        parts = [(omega, c.phase, c.amplitude, c.amplitude[:, None] * linear_layer_velocity(
            omega, self.depth, self.layers))]
        if self.order >= 2:
            b = bound_pairs(c, self.depth, min_frequency=self.min_difference_frequency)
            u = b.amplitude * b.omega / b.dk / self.depth
            parts.append((b.omega, b.phase, b.amplitude,
                          np.repeat(u[:, None], self.layers, axis=1)))
        return tuple(np.concatenate(p) for p in zip(*parts, strict=True))


@dataclass
class RegularIncident(Harmonics):
    """A regular wave of height H and period T, Stokes order 1 or 2 (default 2): the first
    harmonic and, at order 2, the bound second harmonic (waves.stokes)."""

    height: float
    period: float
    depth: float
    layers: int
    ramp_time: float = 0.0
    order: int = 2

    def harmonics(self):
        wave = StokesWave(self.height, self.period, self.depth)
        # At x = 0 the phase k x - w t + phi becomes cos(w t - phi); one harmonic per order.
        omega = wave.omega * np.arange(1, self.order + 1)
        phase = -wave.phase * np.arange(1, self.order + 1)
        eta_amp = np.array([wave.eta(0.0, 0.0, 1)] + (
            [wave.eta(0.0, 0.0, 2) - wave.eta(0.0, 0.0, 1)] if self.order >= 2 else []))
        u1 = wave.layer_velocity(0.0, self.layers, 1)[0]
        rows = [u1] + ([wave.layer_velocity(0.0, self.layers, 2)[0] - u1]
                       if self.order >= 2 else [])
        return omega, phase, eta_amp, np.array(rows)


def incident_from_case(settings, depth: float, layers: int, duration: float):
    """The incident signal of a case's [wave_model.incident] for a boundary of depth d, in a
    run of the given duration [s] (difference frequencies below 1/duration are no wave within
    it, as for the paddle: sph.wavemaker.make_paddle)."""
    from ..waves.spectra import Spectrum, discretise

    if settings.type == "regular":
        return RegularIncident(settings.height, settings.period, depth, layers, settings.ramp,
                               settings.order)
    spectrum = Spectrum(settings.hm0, settings.tp, gamma=settings.gamma)
    comps = discretise(spectrum, settings.components, settings.discretisation, settings.seed)
    return SpectralIncident(comps, depth, layers, settings.ramp, settings.order, 1.0 / duration)
