"""Wave kinematics behind one interface: eta(x, t), u(x, z, t), w(x, z, t) and layer averages.

Everything that needs a target wave reads it through :class:`Kinematics`: the wave model's
generating boundary (layer-averaged u and the harmonics the core sums), the report's and the
analysis' targets, a source-generation zone and the coupling. All methods broadcast their
arguments like numpy (x, z, t of any compatible shapes: "vectorised over points"); z is up
from the still water level, x is measured in the tank's coordinates, the wave starting at x0.

Implementations here, from theory:
- :class:`HarmonicKinematics`: a sum of linear-form modes; :func:`stokes_kinematics` (Stokes
  2nd order, Dean & Dalrymple 1991 section 11.3, as `waves.stokes`) and
  :func:`irregular_kinematics` (linear components, plus at order 2 the bound long wave of
  Hasselmann 1962 with the depth-uniform velocity that carries its flux, u = (dw/dk) eta2 / d);
- :class:`StreamFunctionKinematics`: Fenton's (1988) stream-function wave by raschii.
Recorded kinematics (a hybridflume wave-model export, SWASH TABLE output) are in
`hybridflume.coupling.records`.

A mode m of a harmonic sum, with theta_m = W_m t - K_m (x - x0) + phi_m:
  eta = r(t) sum A_m cos(theta_m)
  u   = r(t) sum U_m P_m(z) cos(theta_m),  w = -r(t) sum U_m Q_m(z) sin(theta_m)
  P = cosh(K (z + d)), Q = sinh(K (z + d))   (a wave of linear form: Airy, Stokes harmonics)
  P = 1,               Q = K (z + d)         (a depth-uniform long wave; w from continuity)
with r(t) the start-up ramp of `waves.paddle.ramp`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .bound import bound_pairs
from .dispersion import G, wavenumber
from .paddle import ramp
from .spectra import Components
from .stokes import StokesWave

GAUSS_POINTS = 8  # per layer, for layer averages of profiles without a closed form


class Kinematics(Protocol):
    """What any source of wave kinematics provides."""

    depth: float

    def eta(self, x, t) -> np.ndarray:
        """Free-surface elevation above the still water level [m]."""
        ...

    def velocity(self, x, z, t) -> tuple[np.ndarray, np.ndarray]:
        """Horizontal and vertical velocity (u, w) [m/s]."""
        ...

    def layer_velocity(self, x, t, layers: int) -> np.ndarray:
        """u averaged over each of K equal layers, [..., K] bottom to top [m/s]."""
        ...

    def flux(self, x, t) -> np.ndarray:
        """Volume flux from the bed to the surface [m^2/s]."""
        ...


def layer_average(kin, x, t, layers: int, depth: float) -> np.ndarray:
    """u of `kin` averaged over K equal still-water layers by Gauss-Legendre quadrature
    (GAUSS_POINTS per layer), [..., K] bottom to top."""
    nodes, weights = np.polynomial.legendre.leggauss(GAUSS_POINTS)
    x, t = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(t, dtype=float))
    thickness = depth / layers
    out = np.zeros(x.shape + (layers,))
    for k in range(layers):
        z = -depth + thickness * (k + 0.5 + 0.5 * nodes)
        u = kin.velocity(x[..., None], z, t[..., None])[0]
        out[..., k] = 0.5 * np.sum(u * weights, axis=-1)
    return out


@dataclass(frozen=True)
class HarmonicKinematics:
    """A sum of modes of linear form (module docstring) on still-water depth d, from x0."""

    depth: float
    omega: np.ndarray      # W_m [rad/s]
    k: np.ndarray          # K_m [1/m]
    phase: np.ndarray      # phi_m [rad]
    eta_amp: np.ndarray    # A_m [m]
    u_amp: np.ndarray      # U_m [m/s]
    uniform: np.ndarray    # True: depth-uniform long-wave mode
    x0: float = 0.0
    ramp_time: float = 0.0

    def _theta(self, x, t):
        x, t = np.asarray(x, dtype=float), np.asarray(t, dtype=float)
        return self.omega * t[..., None] - self.k * (x[..., None] - self.x0) + self.phase

    def _ramp(self, t):
        return ramp(np.asarray(t, dtype=float), self.ramp_time)[0]

    def eta(self, x, t):
        return self._ramp(t) * np.sum(self.eta_amp * np.cos(self._theta(x, t)), axis=-1)

    def velocity(self, x, z, t):
        # The phases depend on (x, t) only and the long-wave modes' profiles are 1 and
        # K (z + d): only the short modes need the (x, z) product, which a source zone's
        # bound long waves (thousands of pairs) would otherwise pay per point.
        shape = np.broadcast_shapes(np.shape(x), np.shape(z), np.shape(t))
        z = np.asarray(z, dtype=float)
        theta = self._theta(x, t)
        short, long = ~self.uniform, self.uniform
        s = self.k[short] * (z[..., None] + self.depth)
        th = theta[..., short]
        u = np.sum(self.u_amp[short] * np.cosh(s) * np.cos(th), axis=-1)
        w = -np.sum(self.u_amp[short] * np.sinh(s) * np.sin(th), axis=-1)
        if long.any():
            th = theta[..., long]
            u = u + np.sum(self.u_amp[long] * np.cos(th), axis=-1)
            w = w - (z + self.depth) * np.sum(self.u_amp[long] * self.k[long] * np.sin(th),
                                              axis=-1)
        r = self._ramp(t)
        return np.broadcast_to(r * u, shape), np.broadcast_to(r * w, shape)

    def flux(self, x, t):
        """The flux that balances the surface mode by mode (dq/dx = -d(eta)/dt): each mode a
        form moving at W/K with flux (W/K) eta_m, so a progressive wave of permanent form has
        c eta, its bound harmonics moving with it. No mean flux: the Stokes drift's, which a
        closed flume's return current cancels, is left out."""
        celerity = np.divide(self.omega, self.k, out=np.zeros_like(self.omega),
                             where=self.k != 0)
        return self._ramp(t) * np.sum(celerity * self.eta_amp * np.cos(self._theta(x, t)),
                                      axis=-1)

    def layer_profile(self, layers: int) -> np.ndarray:
        """[mode, layer]: P averaged exactly over each of K equal still-water layers, bottom to
        top: (sinh(K z_top') - sinh(K z_bot')) / (K h_k), or 1 for uniform modes."""
        s = np.outer(self.k, np.linspace(0.0, self.depth, layers + 1))  # K (z + d) at interfaces
        with np.errstate(invalid="ignore", divide="ignore"):
            mean = np.diff(np.sinh(s), axis=1) / (self.k[:, None] * self.depth / layers)
        return np.where(self.uniform[:, None], 1.0, mean)

    def layer_velocity(self, x, t, layers: int):
        theta = self._theta(x, t)
        amp = self.u_amp[:, None] * self.layer_profile(layers)
        return self._ramp(t)[..., None] * (np.cos(theta) @ amp)

    def interface_profile(self, layers: int) -> np.ndarray:
        """[mode, interface]: P at the K + 1 still-water layer interfaces, bed to surface:
        cosh(K (z + d)), or 1 for uniform modes."""
        s = np.outer(self.k, np.linspace(0.0, self.depth, layers + 1))
        return np.where(self.uniform[:, None], 1.0, np.cosh(s))

    def harmonics(self, layers: int):
        """The boundary signal at x0 in the form the wave model's core sums:
        (omega, phase, eta amplitude, layer velocity amplitude [mode, layer], interface velocity
        amplitude [mode, interface]) of eta = r(t) sum A cos(W t + phi), u_k = r(t) sum U_k
        cos(W t + phi), and the point velocity at the still-water interfaces alike (the core
        takes the layers from still water to the moving sigma layers with them)."""
        return (self.omega, self.phase, self.eta_amp,
                self.u_amp[:, None] * self.layer_profile(layers),
                self.u_amp[:, None] * self.interface_profile(layers))

    def __add__(self, other: HarmonicKinematics) -> HarmonicKinematics:
        if other.depth != self.depth or other.x0 != self.x0 or \
                other.ramp_time != self.ramp_time:
            raise ValueError("only kinematics of one depth, origin and ramp add up")
        fields = ("omega", "k", "phase", "eta_amp", "u_amp", "uniform")
        return HarmonicKinematics(self.depth, *(np.concatenate(
            [getattr(self, f), getattr(other, f)]) for f in fields), self.x0, self.ramp_time)


def linear_components(components: Components, depth: float, x0: float = 0.0,
                      ramp_time: float = 0.0, g: float = G) -> HarmonicKinematics:
    """Airy components eta = sum a cos(w t - k (x - x0) + phi): U = a w / sinh(kd)."""
    omega = 2 * np.pi * np.asarray(components.frequency, dtype=float)
    k = wavenumber(omega, depth, g)
    a = np.asarray(components.amplitude, dtype=float)
    return HarmonicKinematics(depth, omega, k, np.asarray(components.phase, dtype=float), a,
                              a * omega / np.sinh(k * depth), np.zeros(len(a), bool), x0,
                              ramp_time)


def paddle_series_kinematics(paddle, depth: float, x0: float = 0.0, g: float = G,
                             samples_per_second: float = 50.0) -> HarmonicKinematics:
    """The linear wave a piston makes from its own path e(t) (a `waves.paddle.SeriesPaddle`):
    each Fourier component e_n = a sin(w t + phi) of the path (sampled at samples_per_second,
    padded with its last value to twice its length so that the transform's periodic copy
    starts after the run) makes eta_n = m1(k d) a cos(w t - k (x - x0) + phi), m1 Biesel's
    H/S (seed appendix D eq. 6), as the regular paddle's crest leaves x0 at t = 0."""
    from .paddle import biesel_height_to_stroke

    n = int(np.ceil((paddle.t1 - paddle.t0) * samples_per_second)) + 1
    t = paddle.t0 + np.arange(2 * n) / samples_per_second
    e = paddle.displacement(t)
    spectrum = np.fft.rfft(e - e[0]) * 2.0 / len(t)
    omega = 2 * np.pi * np.fft.rfftfreq(len(t), 1.0 / samples_per_second)
    # Components of relative amplitude below 1e-6, and waves shorter than d/3 (kd > 20, far
    # below any particle spacing of the tank), are dropped.
    k = wavenumber(omega, depth, g)
    keep = (omega > 0) & (np.abs(spectrum) > 1e-6 * np.abs(spectrum).max()) & (k * depth < 20)
    omega, spectrum, k = omega[keep], spectrum[keep], k[keep]
    # e = Re{E e^{i w (t - t0)}}; a sine of phase phi has E = a e^{i (phi - pi/2)}, so the wave's
    # complex amplitude is i m1 E.
    wave = 1j * biesel_height_to_stroke(k * depth) * spectrum * np.exp(-1j * omega * paddle.t0)
    amplitude = np.abs(wave)
    return HarmonicKinematics(depth, omega, k, np.angle(wave), amplitude,
                              amplitude * omega / np.sinh(k * depth),
                              np.zeros(len(omega), bool), x0)


def irregular_kinematics(components: Components, depth: float, order: int = 1,
                         x0: float = 0.0, ramp_time: float = 0.0, g: float = G,
                         min_difference_frequency: float = 0.0) -> HarmonicKinematics:
    """An irregular sea of linear components; at order 2 plus their bound long wave
    (`waves.bound`, pairs at least min_difference_frequency [Hz] apart) with the depth-uniform
    velocity that carries its flux, u = (dw/dk) eta2 / d (the volume balance of the bound wave,
    as for the paddle in `waves.paddle.subharmonic_stroke`)."""
    sea = linear_components(components, depth, x0, ramp_time, g)
    if order < 2:
        return sea
    b = bound_pairs(components, depth, g, min_difference_frequency)
    return sea + HarmonicKinematics(depth, b.omega, b.dk, b.phase, b.amplitude,
                                    b.amplitude * b.omega / b.dk / depth,
                                    np.ones(len(b.omega), bool), x0, ramp_time)


def stokes_kinematics(height: float, period: float, depth: float, order: int = 2,
                      x0: float = 0.0, phase: float = 0.0, ramp_time: float = 0.0,
                      g: float = G) -> HarmonicKinematics:
    """Stokes' wave of `waves.stokes` (order 1 or 2) as modes: its crest at x0 at t = 0 for
    phase 0. Stokes' theta_s = k x - w t + phase is -theta of the first mode, so phi = -phase
    and each sine changes sign (w = -U Q sin(theta))."""
    wave = StokesWave(height, period, depth, phase, g)
    n = np.arange(1, order + 1)
    kd = wave.k * depth
    eta2 = height**2 * wave.k / 16 * np.cosh(kd) * (2 + np.cosh(2 * kd)) / np.sinh(kd) ** 3
    u2 = 3.0 / 16.0 * height**2 * wave.omega * wave.k / np.sinh(kd) ** 4
    eta_amp = np.array([0.5 * height, eta2])[:order]
    u_amp = np.array([0.5 * height * wave.omega / np.sinh(kd), u2])[:order]
    return HarmonicKinematics(depth, wave.omega * n, wave.k * n, -phase * n, eta_amp, u_amp,
                              np.zeros(order, bool), x0, ramp_time)


class StreamFunctionKinematics:
    """Fenton's (1988) stream-function wave of order N (raschii.FentonWave): the steady
    nonlinear regular wave, exact to the truncation, for steep waves where Stokes' 2nd order
    is not enough. Its crest is at x0 at t = 0; it is steady in the frame moving with its
    celerity c, so any (x, t) is evaluated at x - x0 - c t, t = 0."""

    def __init__(self, height: float, period: float, depth: float, order: int = 10,
                 x0: float = 0.0, ramp_time: float = 0.0, g: float = G):
        from raschii import FentonWave

        self.depth, self.x0, self.ramp_time = depth, x0, ramp_time
        self.wave = FentonWave(height=height, depth=depth, period=period, N=order, g=g)

    def _frame(self, x, t):
        x, t = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(t, dtype=float))
        return x - self.x0 - self.wave.c * t, ramp(t, self.ramp_time)[0]

    def eta(self, x, t):
        xi, r = self._frame(x, t)
        surface = self.wave.surface_elevation(xi.ravel(), 0.0, include_depth=False)
        return r * np.reshape(surface, xi.shape)

    def velocity(self, x, z, t):
        shape = np.broadcast_shapes(np.shape(x), np.shape(z), np.shape(t))
        xi, r = self._frame(np.broadcast_to(x, shape), np.broadcast_to(t, shape))
        zb = np.broadcast_to(np.asarray(z, dtype=float) + self.depth, shape)
        uw = np.reshape(self.wave.velocity(xi.ravel(), zb.ravel(), 0.0, all_points_wet=True),
                        shape + (2,))
        return r * uw[..., 0], r * uw[..., 1]

    def layer_velocity(self, x, t, layers: int):
        return layer_average(self, x, t, layers, self.depth)

    def flux(self, x, t):
        """c eta: steady in the frame moving with c, and no mean flux (a closed flume's)."""
        return self.wave.c * self.eta(x, t)
