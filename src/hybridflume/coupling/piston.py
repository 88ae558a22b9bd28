"""The piston of the hybrid model (Altomare et al. 2015, Coastal Eng. 96): it moves with the
depth-averaged velocity of a recorded wave at its face, so that it pushes the volume flux the
wave model carries there, U (d + eta); active absorption (`sph.awas`) takes the record's
surface as its target and sends back out what the structure reflects.

U(t) is the mean of the record's K layer velocities at the face's rest position (equal sigma
layers: their mean is the depth average), linear in time between records as the record is; the
displacement is its exact integral (quadratic within each record interval), so that the
displacement and velocity the motion protocol sees agree to round-off.
"""

from __future__ import annotations

import numpy as np

from .records import LayeredRecord


class RecordPaddle:
    """A piston path from a record: at rest before the record's first time and after its last.

    Example
    -------
    >>> record = LayeredRecord.from_export("runs/a/kinematics.nc")   # doctest: +SKIP
    >>> paddle = RecordPaddle(record, 20.0)                          # doctest: +SKIP
    >>> paddle.displacement(12.5), paddle.velocity(12.5)             # doctest: +SKIP
    """

    def __init__(self, record: LayeredRecord, x: float):
        if not record.x[0] <= x <= record.x[-1]:
            raise ValueError(f"the record spans x = {record.x[0]:g} .. {record.x[-1]:g} m; the "
                             f"piston face at x = {x:g} m lies outside it: record the stretch "
                             "around the face")
        self.t = record.t
        self.u = record.layer_velocity(np.full(self.t.shape, float(x)), self.t,
                                       record.layers).mean(axis=-1)
        step = np.diff(self.t)
        self.e = np.concatenate([[0.0], np.cumsum(0.5 * (self.u[1:] + self.u[:-1]) * step)])

    def _interval(self, t):
        t = np.clip(np.asarray(t, dtype=float), self.t[0], self.t[-1])
        n = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 2)
        tau = t - self.t[n]
        slope = (self.u[n + 1] - self.u[n]) / (self.t[n + 1] - self.t[n])
        return n, tau, slope

    def displacement(self, t):
        n, tau, slope = self._interval(t)
        return self.e[n] + self.u[n] * tau + 0.5 * slope * tau * tau

    def velocity(self, t):
        t = np.asarray(t, dtype=float)
        n, tau, slope = self._interval(t)
        inside = (t >= self.t[0]) & (t <= self.t[-1])
        return np.where(inside, self.u[n] + slope * tau, 0.0)

    def peak_period(self) -> float:
        """Period of the largest Fourier component of U (not the mean) [s]: the time scale of
        the AWAS defaults."""
        dt = float(np.median(np.diff(self.t)))
        grid = np.arange(self.t[0], self.t[-1], dt)
        u = np.interp(grid, self.t, self.u)
        power = np.abs(np.fft.rfft(u - u.mean())) ** 2
        freq = np.fft.rfftfreq(len(grid), dt)
        if len(freq) < 3 or not np.any(power[1:] > 0):
            raise ValueError("the record holds no wave at the piston face (its velocity is "
                             "constant there)")
        return float(1.0 / freq[1 + np.argmax(power[1:])])
