"""The absorbing paddle's dispersive filter (`sph.awas`, filter = "dispersive"): the velocity
correction U_R that cancels the wave coming back to the piston, for waves of any depth, from
the surface and the flux measured at one gauge in front of it.

Per frequency (e^(i w t)), gauge x out, a wave a coming in at the gauge, in linear theory:
  eta = a (1 + e^(-2ikx)) + (P e^(-ikx) + E_eta) U
  q   = c a (e^(-2ikx) - 1) + (c P e^(-ikx) + E_q) U          (q: the volume flux)
(the incoming wave, its reflection from the face, the paddle's progressive and evanescent
field per unit velocity, `waves.piston_field`; P = (H/S0)(kd) / w, Biesel's transfer;
c = w / k). The target's eta_I and q_I taken off, the incoming wave is separated from what
goes out, (eta_r - q_r / c) / 2 (Frigaard & Christensen 1994 use a surface and a velocity
likewise), the paddle's near field taken off with it, and the paddle absorbs when P U_R
cancels it at the face (Schaffer & Klopman 2000's far-field absorber, moved x out):
  U_R = A_eta * eta_r + A_q * q_r + A_u * U,
  A_eta = Phi, A_q = -Phi / c, A_u = -Phi (E_eta - E_q / c),  Phi = -e^(-ikx) / (2 P).
Why not the surface alone (eta_R = eta_I - eta_SPH, eqs. 12-13): that loop sees the paddle's
own correction wave and is blind where the gauge sits at a node of the standing wave of the
incoming wave and its reflection (2 k x = pi), where it resonates. With the long-wave gain and
delay on d = 0.3 m and the gauge 0.2 m out its margin is 0.20 at 1.57 Hz, where it gives back
4.5 times what comes in (33 times undelayed, at 1.95 Hz); a surface-only filter fitted to the
dispersive law still gave back up to 1.6 times above its band (all computed with
`closed_loop`). Separated, the outgoing wave cancels out of the measurement and the loop
closes only through the filters' errors.
Each A is a causal FIR on samples every `interval`, over the last MEMORY seconds or three
times the band's travel time from the gauge to the face if longer, fitted by least squares,
relative to its law, to the law up to `band`, tapered (cos^2) to 0 at 2 band and 0 beyond
(weight 0.01): the sea is absorbed, the gauge's noise above it not amplified (A_q grows as
w^2). U_R is held between samples, half an interval late on average, which the fit includes.
The laws are delays of the wave from the gauge to the face, so a causal filter can follow
them only if the gauge is far enough out: measured with `closed_loop`, the largest |R| up to
the band is 4 % with the gauge 1 d out, 1.3-2.0 % at 1.5 d (d 0.3-1.5 m, band 1-3 Hz), with
|R| at most 1.10 above the band and margins of 0.95 or more; at 4 h (the seed's 0.2 m at dp
0.03) 6-13 %. The default gauge is 1.5 d out.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..waves.dispersion import group_velocity_ratio, wavenumber
from ..waves.piston_field import piston_field

STOP = 2.0          # of the band: the laws tapered to 0 there and fitted to 0 above ...
STOP_WEIGHT = 0.01  # ... with this weight against the band's 1
MEMORY = 4.8        # s of measurements the filters use at least, and ...
TRAVEL = 3.0        # ... this many times the band's travel time from the gauge to the face
MAX_TAPS = 1000
GRID = 2000         # fitting frequencies from 0 to the Nyquist frequency
RESONANCE_MARGIN = 0.5  # |D| below it: errors amplified more than twice, `check` warns


@dataclass(frozen=True)
class AbsorberFilter:
    depth: float
    distance: float
    interval: float
    band: float
    g: float
    eta_taps: np.ndarray        # A_eta on eta_r samples, newest first [m/s per m]
    flux_taps: np.ndarray       # A_q on q_r samples [m/s per m^2/s]
    velocity_taps: np.ndarray   # A_u on paddle velocity samples [-]

    def correction(self, eta_r: np.ndarray, q_r: np.ndarray, u: np.ndarray) -> float:
        """U_R from the newest-first histories (as long as the taps)."""
        return float(self.eta_taps @ eta_r + self.flux_taps @ q_r + self.velocity_taps @ u)

    def closed_loop(self, f) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(R, generation error U_R / U_I, margin |D|) of the linear loop at f > 0 [Hz]: the
        reflection of the paddle, the share of its own motion it takes for a wave coming
        in, and by how much its errors are amplified (1 / |D|)."""
        w = 2.0 * np.pi * np.asarray(f, dtype=float)
        laws = _laws(w, self.depth, self.distance, self.g)
        k, c, p = laws["k"], laws["c"], laws["p"]
        a_eta, a_q, a_u = (_response(t, w, self.interval)
                           for t in (self.eta_taps, self.flux_taps, self.velocity_taps))
        turn = np.exp(-2j * k * self.distance)
        leak = (a_eta + c * a_q) * p * np.exp(-1j * k * self.distance)
        near = a_eta * laws["e_eta"] + a_q * laws["e_q"] + a_u
        loop = 1.0 - leak - near
        u_r = (a_eta * (1.0 + turn) + c * a_q * (turn - 1.0)) / loop
        return (1.0 + p * np.exp(1j * k * self.distance) * u_r, near / loop, np.abs(loop))

    def absorbing_band(self, limit: float = 0.1) -> float:
        """The frequency up to which |R| stays below `limit` [Hz]."""
        f = np.linspace(0.005, STOP * self.band, 800)
        above = np.nonzero(np.abs(self.closed_loop(f)[0]) > limit)[0]
        if len(above) == 0:
            return float(f[-1])
        return float(f[above[0] - 1]) if above[0] > 0 else 0.0


def long_wave_filter(depth: float, distance: float, interval: float, band: float, g: float,
                     delay: float) -> AbsorberFilter:
    """The seed's eq. 13, U_R = -sqrt(g/d) eta_r taken `delay` [s] earlier, as surface taps of
    the same sampled and held form, for the linear theory of its loop (`closed_loop`)."""
    lag = max(delay / interval - 0.5, 0.0)  # the hold's half sample is in _response
    n = int(np.floor(lag))
    taps = np.zeros(n + 2)
    taps[n], taps[n + 1] = -(1.0 - (lag - n)) * np.sqrt(g / depth), -(lag - n) * np.sqrt(g / depth)
    return AbsorberFilter(depth, distance, interval, band, g, taps, np.zeros(n + 2),
                          np.zeros(n + 2))


def loop_summary(absorber: AbsorberFilter) -> str:
    """What linear theory says of a law's loop up to the sampling's Nyquist frequency: its
    largest reflection in the band and where the loop comes nearest to resonance."""
    f = np.linspace(0.005, 0.5 / absorber.interval, 2000)
    reflection, _, margin = absorber.closed_loop(f)
    in_band = f <= absorber.band
    worst, near = int(np.argmax(np.abs(np.where(in_band, reflection, 0.0)))), int(np.argmin(margin))
    text = (f"linear theory: |R| up to {abs(reflection[worst]):.2f} (at {f[worst]:.2f} Hz) "
            f"within {absorber.band:.2f} Hz, the loop {margin[near]:.2f} from resonance at "
            f"{f[near]:.2f} Hz")
    if margin[near] < RESONANCE_MARGIN:
        text += (f" (it gives back {abs(reflection[near]):.1f} times what comes in there: "
                 "filter = 'dispersive' does not)")
    return text


def design_absorber(depth: float, distance: float, interval: float, band: float,
                    g: float) -> AbsorberFilter:
    """The filters for a gauge `distance` in front of the face on `depth`, sampled every
    `interval` [s], absorbing up to `band` [Hz] (the module's design)."""
    nyquist = 0.5 / interval
    if nyquist < 2.0 * STOP * band:
        raise ValueError(
            f"wavemaker.awas.sample_interval = {interval:g} s: too long for an absorber up to "
            f"{band:g} Hz; sample at most every {1.0 / (4.0 * STOP * band):.4f} s or lower "
            "wavemaker.awas.band")
    k = wavenumber(2.0 * np.pi * band, depth, g)
    travel = distance / (group_velocity_ratio(k * depth) * 2.0 * np.pi * band / k)
    taps = int(np.clip(round(max(MEMORY, TRAVEL * travel) / interval), 8, MAX_TAPS))
    w = 2.0 * np.pi * np.linspace(0.0, nyquist, GRID)[1:]
    f = w / (2.0 * np.pi)
    laws = _laws(w, depth, distance, g)
    phi = -np.exp(-1j * laws["k"] * distance) / (2.0 * laws["p"])
    targets = (phi, -phi / laws["c"], -phi * (laws["e_eta"] - laws["e_q"] / laws["c"]))
    taper = np.cos(0.5 * np.pi * np.clip((f - band) / ((STOP - 1.0) * band), 0.0, 1.0)) ** 2
    weight = np.where(f >= STOP * band, STOP_WEIGHT, 1.0)
    columns = np.exp(-1j * w[:, None] * (np.arange(taps)[None, :] + 0.5) * interval)
    eta, flux, velocity = (_least_squares(columns, t * taper, weight / np.abs(t) ** 2)
                           for t in targets)
    return AbsorberFilter(depth, distance, interval, band, g, eta, flux, velocity)


def _laws(w: np.ndarray, depth: float, distance: float, g: float) -> dict:
    field = piston_field(w, depth, distance, g=g)
    k = wavenumber(w, depth, g)
    return {"k": k, "c": w / k, "p": np.abs(field.eta_progressive),
            "e_eta": field.eta_evanescent, "e_q": field.flux_evanescent}


def _response(taps: np.ndarray, w: np.ndarray, interval: float) -> np.ndarray:
    """A FIR's response with the hold: tap n acts (n + 1/2) interval late."""
    return np.exp(-1j * w[:, None] * (np.arange(len(taps))[None, :] + 0.5) * interval) @ taps


def _least_squares(columns: np.ndarray, target: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Real taps h minimising sum weight |columns h - target|^2."""
    root = np.sqrt(weight)
    a = np.vstack([(columns * root[:, None]).real, (columns * root[:, None]).imag])
    b = np.concatenate([(target * root).real, (target * root).imag])
    return np.linalg.lstsq(a, b, rcond=None)[0]
