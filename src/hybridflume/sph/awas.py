"""Active wave absorption at the piston (AWAS; seed appendix D section 3.3, after Schaffer &
Klopman 2000): the paddle in closed loop, as one `sph.motion.BodyMotion`.

Every step from t to t + dt, with the gauge in front of the moving face read every
sample_interval and held in between:
  U_C(t + dt) = U_I(t) + U_R(t) + U_D(t)       (eq. 15 with the sign of the physics, plus the
                                                drift correction U_D)
  e(t + dt)   = e(t) + (U_C(t + dt) + U_C(t)) dt / 2      (eq. 16)
so the body moves with (U_C(t + dt) + U_C(t)) / 2 over the step. U_I is the theoretical paddle
velocity, and U_R comes from one of three laws (`filter`):
- "dispersive" (the default, `sph.awas_filter`): the wave coming in is separated from what the
  paddle sends out by the surface and the flux through the depth at the gauge, both less the
  target's, and U_R cancels it at the face with Biesel's transfer, through causal filters
  fitted to linear theory for any depth. In linear theory it reflects under 2 % up to three
  times the peak frequency with the gauge 1.5 d out (`closed_loop`).
- "long_wave" (the seed): eta_R = eta_I - eta_SPH (eq. 12), U_R = eta_R sqrt(g / d) (eq. 13),
  at once.
- "long_wave_delayed": the same eta_R taken distance / sqrt(g d) earlier, the time a reflected
  long wave takes from the gauge to the face (and the paddle's own correction wave back).
  Used at once, eta_R makes the face move early by tau: in linear long waves the loop then
  gives eta_out(t) = -eta_out(t - tau) + eta_in(t) - eta_in(t + tau), an imperfect absorber
  that resonates where e^(-i w tau) = -1. Delayed, eta_in cancels exactly (eta_out(t) =
  -eta_out(t - 2 tau), zero from rest). A hump 1 m wide returning along a linear long-wave
  channel (d 0.3 m, tests/test_awas.py) keeps 0.02 % / 0.35 % of its energy with the gauge
  0.05 / 0.3 m out, against 0.15 % / 10.5 % undelayed. Both long-wave laws see the paddle's
  own wave, and in dispersive water their gain sqrt(g/d) is up to 1.2 times Biesel's and their
  phase off by k x - w x / sqrt(g d): with the gauge 0.2 m out on 0.3 m the delayed loop comes
  within 0.20 of resonance at 1.57 Hz (`sph.awas_filter`), which an irregular sea of Tp 1.2 s
  grew into: 74 % of the gauge's variance in 1.2-2.5 Hz, twice the target's height.
The sign of U_R: a wave running towards the paddle with surface eta_SPH - eta_I carries the
water at -(eta_SPH - eta_I) sqrt(g/d), and a piston moving with it lets it through; that is
Schaffer & Klopman's (2000) long-wave absorber U = sqrt(g/d) (2 eta_I - eta), and DualSPHysics
adds U_R to the target velocity (JWaveAwasZsurf). The paper prints U_I - U_R in eq. 15 with eq.
12's eta_R, which feeds the measured excess back into the paddle: before any reflection had
come back, Wave #1's surface at the gauge grew to 1.26 times its target in 4 s (dp 0.08 m).
eta_I is the target wave at the gauge (`sph.wavemaker.target_kinematics`), d the depth at the
paddle. A kernel-sum column per step would cost a sort, hence the sampling.
Drift correction (the seed: once 80 % of the stroke is reached the paddle is forced back,
slowly and smoothly): U_D = -s e / T_D with s = smoothstep((|e| - f E) / ((1 - f) E)) rising
from 0 at f E to 1 at E, E the largest theoretical excursion, f = drift_limit, T_D = drift_time.
"""

from __future__ import annotations

import numpy as np

from ..io.gauges_nc import GaugeVariable
from .awas_filter import AbsorberFilter

RECORDED = (("eta_sph", "m", "surface measured in front of the piston (AWAS)"),
            ("eta_target", "m", "target surface at the AWAS gauge"),
            ("flux_sph", "m2 s-1", "volume flux measured at the AWAS gauge"),
            ("u_r", "m s-1", "AWAS velocity correction U_R"),
            ("u_drift", "m s-1", "drift-correction velocity"))


def smoothstep(s):
    s = np.clip(s, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


class LongWaveLaw:
    """Eqs. 12-13: U_R = sqrt(g/d) (eta_I - eta_SPH), at once or `delay` later; its gauge
    moves with the face, as the seed's 4 h in front of it."""

    gauge_follows_mean = False

    def __init__(self, depth: float, g: float, delay: float):
        self.factor, self.delay = float(np.sqrt(g / depth)), delay
        self.history = np.zeros((0, 2))  # (t, eta_R) samples of the last delay

    def correction(self, t: float, eta_residual: float, flux_residual: float, u: float,
                   sampled: bool) -> float:
        eta_r = -eta_residual
        if self.delay == 0.0:
            return eta_r * self.factor
        # Kept: the samples after t - delay and the last one before it.
        first = max(int(np.searchsorted(self.history[:, 0], t - self.delay)) - 1, 0)
        self.history = np.vstack([self.history[first:], [t, eta_r]])
        return self.factor * float(np.interp(t - self.delay, self.history[:, 0],
                                             self.history[:, 1], left=0.0))

    def state(self) -> dict:
        return {"awas_history": self.history.copy()}

    def restore(self, state: dict) -> None:
        self.history = np.asarray(state.get("awas_history", np.zeros((0, 2))),
                                  dtype=float).reshape(-1, 2)


class DispersiveLaw:
    """`sph.awas_filter`: U_R from the last samples of the surface and flux residuals and of the
    paddle's velocity, updated at each sample and held in between. Its gauge stands `distance`
    from the face's mean position (its displacement averaged over drift_time), where linear
    wavemaker theory has the face: one moving with the face reads the wave at a shifting
    phase k e, whose products with the wave make a mean and a second harmonic that move the
    paddle (3 degrees of error at 1 Hz for a 1 cm stroke on d 0.3 m, in tests/test_awas.py);
    one standing still sees the face drift, as it does in a standing wave (4 cm at Wave #1's
    wall), and the law's e^(-ikx) go wrong by k times that."""

    gauge_follows_mean = True

    def __init__(self, absorber: AbsorberFilter):
        self.absorber = absorber
        self.samples = np.zeros((3, len(absorber.eta_taps)))  # newest first
        self.u_r = 0.0

    def correction(self, t: float, eta_residual: float, flux_residual: float, u: float,
                   sampled: bool) -> float:
        if sampled:
            self.samples = np.roll(self.samples, 1, axis=1)
            self.samples[:, 0] = (eta_residual, flux_residual, u)
            self.u_r = self.absorber.correction(*self.samples)
        return self.u_r

    def state(self) -> dict:
        return {"awas_samples": self.samples.copy(), "awas_held": np.array([self.u_r])}

    def restore(self, state: dict) -> None:
        self.samples = np.array(state["awas_samples"], dtype=float)
        self.u_r = float(state["awas_held"][0])


class AbsorbingPaddle:
    """The piston moved by its paddle signal corrected for what comes back to it: `law` (one of
    the laws above) turns what the probe reads at the gauge, less the target there, into U_R.
    probe(engine, x) -> (eta, volume flux); target_eta and target_flux (x, t)."""

    name = "wavemaker"

    def __init__(self, paddle, target_eta, target_flux, probe, law, x_face: float,
                 gauge_distance: float, sample_interval: float, excursion: float,
                 drift_limit: float | None, drift_time: float):
        self.paddle, self.probe, self.law = paddle, probe, law
        self.target_eta, self.target_flux = target_eta, target_flux
        self.x_face, self.distance = x_face, gauge_distance
        self.interval = sample_interval
        self.excursion, self.drift_limit, self.drift_time = excursion, drift_limit, drift_time
        self.e = 0.0           # displacement from rest [m]
        self.e_mean = 0.0      # e averaged over drift_time [m]
        self.u_c = 0.0         # U_C at the current time [m/s]
        self.eta_sph = self.flux_sph = 0.0
        self.next_sample = 0.0
        self.values = np.zeros(len(RECORDED))

    def drift_velocity(self) -> float:
        if self.drift_limit is None or self.excursion <= 0.0:
            return 0.0
        start = self.drift_limit * self.excursion
        s = smoothstep((abs(self.e) - start) / (self.excursion - start))
        return float(-s * self.e / self.drift_time)

    def velocity(self, t: float, dt: float, engine) -> tuple[float, float]:
        x_gauge = self.x_face + self.distance + (self.e_mean if self.law.gauge_follows_mean
                                                  else self.e)
        sampled = t >= self.next_sample - 1e-12
        if sampled:
            eta, flux = self.probe(engine, x_gauge)
            if np.isfinite(eta):
                self.eta_sph, self.flux_sph = eta, flux
            # On a fixed grid: the filters' taps are whole intervals apart.
            self.next_sample = t if self.interval == 0.0 else self.next_sample + self.interval * (
                np.floor((t - self.next_sample) / self.interval + 1e-9) + 1.0)
        eta_i = float(self.target_eta(x_gauge, t))
        # The flux enters only the dispersive law, and only at a sample.
        flux_i = float(self.target_flux(x_gauge, t)) if sampled else 0.0
        u_r = self.law.correction(t, self.eta_sph - eta_i, self.flux_sph - flux_i, self.u_c,
                                  sampled)
        u_d = self.drift_velocity()
        u_next = float(self.paddle.velocity(t)) + u_r + u_d
        v = 0.5 * (u_next + self.u_c)
        self.e += v * dt
        self.e_mean += (self.e - self.e_mean) * min(dt / self.drift_time, 1.0)
        self.u_c = u_next
        self.values = np.array([self.eta_sph, eta_i, self.flux_sph, u_r, u_d])
        return v, 0.0

    @property
    def variables(self) -> list[GaugeVariable]:
        return [GaugeVariable(f"{self.name}_{q}", units, f"{self.name}: {long_name}",
                              {"body": self.name}) for q, units, long_name in RECORDED]

    def state(self) -> dict:
        return {"awas": np.array([self.e, self.e_mean, self.u_c, self.eta_sph, self.flux_sph,
                                  self.next_sample]), **self.law.state()}

    def restore(self, state: dict) -> None:
        self.e, self.e_mean, self.u_c, self.eta_sph, self.flux_sph, self.next_sample = (
            float(v) for v in state["awas"])
        self.law.restore(state)
