"""Prescribed motion of boundary bodies (dynamic boundary particles that move: a gate, a piston).

The core knows the length of the next step before taking it (as DualSPHysics: the smaller of
the two passes' limits in the last step), so a body is given the velocity that carries it
exactly onto its prescribed path: v = (X(t + dt) - X(t)) / dt.
"""

from __future__ import annotations

import numpy as np

from ..case.schema import LinearMotion, Oscillation


def displacement(motion, t: float) -> np.ndarray:
    """Displacement (dx, dz) of a body from its initial position at time t [m]."""
    if isinstance(motion, Oscillation):
        amplitude = np.asarray(motion.amplitude)
        omega_t = 2 * np.pi * t / motion.period
        return amplitude * (np.sin(omega_t + motion.phase) - np.sin(motion.phase))
    if isinstance(motion, LinearMotion):
        active = np.clip(t, motion.start, motion.stop) - motion.start
        return np.asarray(motion.velocity) * active
    if hasattr(motion, "displacement"):  # a wavemaker paddle (waves.paddle), moving along x
        return np.array([float(motion.displacement(t)), 0.0])
    raise TypeError(f"unknown motion {type(motion).__name__}")


class BodyMover:
    """Gives body k = 1.. the velocity that takes it along its path over the next step.

    The end of one step is the start of the next (t + dt is the next step's t, bit for bit), so
    the displacement there is kept and not evaluated twice: an irregular paddle at order 2 sums
    thousands of terms per evaluation.
    """

    def __init__(self, motions: list):
        self.motions = motions
        self._end: tuple[float, list[np.ndarray]] | None = None

    def apply(self, engine) -> None:
        t, dt = engine.time, engine.dt_next
        if self._end is not None and self._end[0] == t:
            start = self._end[1]
        else:
            start = [displacement(m, t) for m in self.motions]
        end = [displacement(m, t + dt) for m in self.motions]
        self._end = (t + dt, end)
        for k, (x0, x1) in enumerate(zip(start, end, strict=True), start=1):
            v = (x1 - x0) / dt
            engine.set_body_velocity(k, float(v[0]), float(v[1]))
