"""Active wave absorption at the piston (AWAS; seed appendix D section 3.3, after Schaffer &
Klopman 2000): the paddle in closed loop, as one `sph.motion.BodyMotion`.

Every step from t to t + dt, with eta_SPH measured at the gauge in front of the moving face:
  eta_R = eta_I - eta_SPH                      (eq. 12)
  U_R   = eta_R sqrt(g / d)                    (eq. 13: linear long-wave velocity of it)
  U_C(t + dt) = U_I(t) + U_R(t) + U_D(t)       (eq. 15 with the sign of the physics, plus the
                                                drift correction U_D)
  e(t + dt)   = e(t) + (U_C(t + dt) + U_C(t)) dt / 2      (eq. 16)
so the body moves with (U_C(t + dt) + U_C(t)) / 2 over the step. The sign: a wave running
towards the paddle with surface eta_SPH - eta_I carries the water at -(eta_SPH - eta_I)
sqrt(g/d), and a piston moving with it lets it through; that is Schaffer & Klopman's (2000)
long-wave absorber U = sqrt(g/d) (2 eta_I - eta), and DualSPHysics adds U_R to the target
velocity (JWaveAwasZsurf). The paper prints U_I - U_R in eq. 15 with eq. 12's eta_R, which
feeds the measured excess back into the paddle: before any reflection had come back, Wave #1's
surface at the gauge grew to 1.26 times its target in 4 s (dp 0.08 m). eta_I is the target wave at
the gauge (`sph.wavemaker.target_kinematics`), U_I the theoretical paddle velocity, d the depth
at the paddle. eta_SPH is measured every sample_interval and held in between (a kernel-sum
column per step would cost a sort).
Delay (`delay`; the seed leaves it out): the gauge sees a reflected wave tau = distance /
sqrt(g d) before it reaches the face, and the paddle's own correction wave tau after it left.
Used at once, eta_R makes the face move early by tau: in linear long waves the loop then gives
eta_out(t) = -eta_out(t - tau) + eta_in(t) - eta_in(t + tau), an imperfect absorber that
resonates where e^(-i w tau) = -1. With eta_R taken from tau earlier, eta_in cancels exactly
(eta_out(t) = -eta_out(t - 2 tau), zero from rest). A hump 1 m wide returning along a linear
long-wave channel (d 0.3 m, tests/test_awas.py) keeps 0.02 % / 0.35 % of its energy with the
gauge 0.05 / 0.3 m out, against 0.15 % / 10.5 % undelayed; on d 0.66 m with the gauge 0.5 m
out, humps 0.4-1 m wide come back 3-60 times stronger undelayed, 0.1-0.5 % delayed.
Drift correction (the seed: once 80 % of the stroke is reached the paddle is forced back,
slowly and smoothly): U_D = -s e / T_D with s = smoothstep((|e| - f E) / ((1 - f) E)) rising
from 0 at f E to 1 at E, E the largest theoretical excursion, f = drift_limit, T_D = drift_time.
"""

from __future__ import annotations

import numpy as np

from ..io.gauges_nc import GaugeVariable

RECORDED = (("eta_sph", "m", "surface measured in front of the piston (AWAS)"),
            ("eta_target", "m", "target surface at the AWAS gauge"),
            ("u_r", "m s-1", "AWAS velocity correction U_R"),
            ("u_drift", "m s-1", "drift-correction velocity"))


def smoothstep(s):
    s = np.clip(s, 0.0, 1.0)
    return s * s * (3.0 - 2.0 * s)


class AbsorbingPaddle:
    """The piston moved by its paddle signal corrected for what comes back to it."""

    name = "wavemaker"

    def __init__(self, paddle, target_eta, probe, x_face: float, depth: float, g: float,
                 gauge_distance: float, sample_interval: float, excursion: float,
                 drift_limit: float | None, drift_time: float, delay: bool = True):
        self.paddle, self.target_eta, self.probe = paddle, target_eta, probe
        self.x_face, self.distance = x_face, gauge_distance
        self.celerity_factor = float(np.sqrt(g / depth))
        self.delay = gauge_distance / float(np.sqrt(g * depth)) if delay else 0.0
        self.interval = sample_interval
        self.history = np.zeros((0, 2))  # (t, eta_R) samples of the last delay
        self.excursion, self.drift_limit, self.drift_time = excursion, drift_limit, drift_time
        self.e = 0.0           # displacement from rest [m]
        self.u_c = 0.0         # U_C at the current time [m/s]
        self.eta_sph = 0.0
        self.next_sample = 0.0
        self.values = np.zeros(len(RECORDED))

    def reflected(self, t: float, eta_r: float) -> float:
        """eta_R at the face now: the gauge's from `delay` earlier (0 before the first)."""
        if self.delay == 0.0:
            return eta_r
        # Kept: the samples after t - delay and the last one before it.
        first = max(int(np.searchsorted(self.history[:, 0], t - self.delay)) - 1, 0)
        self.history = np.vstack([self.history[first:], [t, eta_r]])
        return float(np.interp(t - self.delay, self.history[:, 0], self.history[:, 1],
                               left=0.0))

    def drift_velocity(self) -> float:
        if self.drift_limit is None or self.excursion <= 0.0:
            return 0.0
        start = self.drift_limit * self.excursion
        s = smoothstep((abs(self.e) - start) / (self.excursion - start))
        return float(-s * self.e / self.drift_time)

    def velocity(self, t: float, dt: float, engine) -> tuple[float, float]:
        x_gauge = self.x_face + self.e + self.distance
        if t >= self.next_sample - 1e-12:
            measured = self.probe(engine, x_gauge)
            if np.isfinite(measured):
                self.eta_sph = measured
            self.next_sample = t + self.interval
        eta_i = float(self.target_eta(x_gauge, t))
        u_r = self.reflected(t, eta_i - self.eta_sph) * self.celerity_factor
        u_d = self.drift_velocity()
        u_next = float(self.paddle.velocity(t)) + u_r + u_d
        v = 0.5 * (u_next + self.u_c)
        self.e += v * dt
        self.u_c = u_next
        self.values = np.array([self.eta_sph, eta_i, u_r, u_d])
        return v, 0.0

    @property
    def variables(self) -> list[GaugeVariable]:
        return [GaugeVariable(f"{self.name}_{q}", units, f"{self.name}: {long_name}",
                              {"body": self.name}) for q, units, long_name in RECORDED]

    def state(self) -> dict:
        return {"awas": np.array([self.e, self.u_c, self.eta_sph, self.next_sample]),
                "awas_history": self.history.copy()}

    def restore(self, state: dict) -> None:
        self.e, self.u_c, self.eta_sph, self.next_sample = (float(v) for v in state["awas"])
        self.history = np.asarray(state.get("awas_history", np.zeros((0, 2))),
                                  dtype=float).reshape(-1, 2)
