"""Wave spectra and their discretisation into N components (seed appendix D section 3.1.3).

Spectra (variance density S(f) [m^2/Hz]):
- JONSWAP (Hasselmann et al. 1973): S = beta f^-5 exp(-5/4 (fp/f)^4) gamma^r,
  r = exp(-(f - fp)^2 / (2 sigma^2 fp^2)), sigma = 0.07 for f <= fp, 0.09 above;
- Pierson-Moskowitz (1964): the same with gamma = 1.
beta is fixed numerically so that m0 = int S df = Hm0^2 / 16 exactly.

Discretisations of [fmin, fmax] into N bins (bin width df_i, centre f_i), with df = (fmax-fmin)/N:
- `uniform`: equal bins df;
- `uneven`: bin widths drawn uniformly in [0, 2 df], scaled to tile the range (random repeat
  periods: no wave group recurs within the record);
- `cosine_stretched`: bins densest at the peak: edges f = fmin + (fp - fmin) sin(pi/2 i/N_low)
  below fp and f = fp + (fmax - fp)(1 - cos(pi/2 i/N_high)) above, the edges split between the
  two sides in proportion to their widths (the idea of N. G. Jacobsen's waves2Foam);
- `energy_stretched`: bins of equal energy, except that neighbouring widths may not differ by more
  than 2 df: the bin density follows max(S(f), S_floor) with the lowest floor that meets that
  limit, so the bins carry equal energy around the peak and have equal widths in the far tails.
Each component carries the energy of its own bin, a_i = sqrt(2 int_bin S df), so the components'
Hm0 equals the spectrum's over [fmin, fmax] whatever the discretisation. Phases come from
numpy.random.Generator(PCG64(seed)): one seed gives one sea state on every platform (the phases
are drawn first, `uneven` widths after them).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.integrate import quad

DISCRETISATIONS = ("uniform", "uneven", "cosine_stretched", "energy_stretched")


@dataclass(frozen=True)
class Spectrum:
    """JONSWAP (gamma > 1) or Pierson-Moskowitz (gamma = 1) spectrum of given Hm0 and Tp."""

    hm0: float
    tp: float
    gamma: float = 3.3
    sigma_a: float = 0.07
    sigma_b: float = 0.09

    @property
    def fp(self) -> float:
        return 1.0 / self.tp

    def _shape(self, f):
        f = np.asarray(f, dtype=float)
        fp = self.fp
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            sigma = np.where(f <= fp, self.sigma_a, self.sigma_b)
            r = np.exp(-((f - fp) ** 2) / (2 * sigma**2 * fp**2))
            s = f**-5.0 * np.exp(-1.25 * (fp / f) ** 4) * self.gamma**r
        return np.where(f > 0, s, 0.0)

    @cached_property
    def _beta(self) -> float:
        fp = self.fp
        m0 = sum(quad(self._shape, a, b, limit=200)[0]
                 for a, b in ((0.0, fp), (fp, 4 * fp), (4 * fp, np.inf)))
        return self.hm0**2 / 16.0 / m0

    def density(self, f):
        """S(f) [m^2/Hz]."""
        return self._beta * self._shape(f)

    def energy(self, f0, f1) -> float:
        """int_f0^f1 S df [m^2]."""
        return float(quad(self.density, f0, f1, points=[self.fp] if f0 < self.fp < f1 else None,
                          limit=200)[0])


def pierson_moskowitz(hm0: float, tp: float) -> Spectrum:
    return Spectrum(hm0, tp, gamma=1.0)


@dataclass(frozen=True)
class Components:
    """Discrete wave components: eta(t) = sum a_i cos(2 pi f_i t + phase_i) at the reference x."""

    frequency: np.ndarray
    bandwidth: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray

    @property
    def hm0(self) -> float:
        return float(4 * np.sqrt(np.sum(self.amplitude**2) / 2))

    @property
    def peak_period(self) -> float:
        """1 / the vertex of the parabola through the highest variance density a^2 / (2 df)
        and its two neighbours (the bin centre alone is off by up to a bin width)."""
        density = self.amplitude**2 / (2 * self.bandwidth)
        i = int(np.clip(np.argmax(density), 1, len(density) - 2))
        fit = np.polyfit(self.frequency[i - 1:i + 2], density[i - 1:i + 2], 2)
        if fit[0] >= 0:
            return float(1 / self.frequency[i])
        return float(1 / (-fit[1] / (2 * fit[0])))

    def eta(self, t):
        t = np.asarray(t, dtype=float)[..., None]
        return np.sum(self.amplitude * np.cos(2 * np.pi * self.frequency * t + self.phase),
                      axis=-1)


def bin_edges(spectrum: Spectrum, n: int, fmin: float, fmax: float, method: str,
              rng: np.random.Generator) -> np.ndarray:
    """The N + 1 bin edges of a discretisation (see the module docstring)."""
    df = (fmax - fmin) / n
    if method == "uniform":
        return fmin + df * np.arange(n + 1)
    if method == "uneven":
        widths = rng.uniform(0.0, 2.0 * df, n)
        return fmin + np.concatenate([[0.0], np.cumsum(widths)]) * (fmax - fmin) / widths.sum()
    if method == "cosine_stretched":
        fp = min(max(spectrum.fp, fmin + df), fmax - df)
        n_low = int(np.clip(np.round(n * (fp - fmin) / (fmax - fmin)), 1, n - 1))
        n_high = n - n_low
        low = fmin + (fp - fmin) * np.sin(0.5 * np.pi * np.arange(n_low) / n_low)
        high = fp + (fmax - fp) * (1 - np.cos(0.5 * np.pi * np.arange(n_high + 1) / n_high))
        return np.concatenate([low, high])
    if method == "energy_stretched":
        return _energy_edges(spectrum, n, fmin, fmax)
    raise ValueError(f"discretisation {method!r}: use one of {DISCRETISATIONS}")


def _energy_edges(spectrum: Spectrum, n: int, fmin: float, fmax: float) -> np.ndarray:
    f = np.linspace(fmin, fmax, 20001)
    s = spectrum.density(f)
    limit = 2.0 * (fmax - fmin) / n

    def edges(floor):
        # Bin density proportional to max(S, floor): equal energy where S > floor, equal widths
        # in the tails below it.
        phi = np.maximum(s, floor)
        cdf = np.concatenate([[0.0], np.cumsum(0.5 * (phi[1:] + phi[:-1]) * np.diff(f))])
        return np.interp(np.linspace(0.0, 1.0, n + 1), cdf / cdf[-1], f)

    def ok(floor):
        return np.max(np.abs(np.diff(np.diff(edges(floor))))) <= limit

    if ok(0.0):
        return edges(0.0)
    lo, hi = 0.0, float(s.max())
    for _ in range(60):  # bisection on the lowest floor that meets the width limit
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return edges(hi)


def discretise(spectrum: Spectrum, n: int, method: str = "uniform", seed: int = 0,
               fmin: float | None = None, fmax: float | None = None) -> Components:
    """N components of a spectrum over [fmin, fmax] (default 0.5 fp .. 3 fp).

    Example
    -------
    >>> c = discretise(Spectrum(hm0=0.1, tp=2.0), 64, "energy_stretched", seed=7)
    >>> round(c.hm0, 3)
    0.1
    """
    if n < 2:
        raise ValueError(f"n = {n}: a spectrum needs at least 2 components")
    fmin = 0.5 * spectrum.fp if fmin is None else fmin
    fmax = 3.0 * spectrum.fp if fmax is None else fmax
    if not 0 < fmin < fmax:
        raise ValueError(f"frequency range {fmin}..{fmax} Hz: need 0 < fmin < fmax")
    rng = np.random.Generator(np.random.PCG64(seed))
    phase = rng.uniform(0.0, 2 * np.pi, n)
    edges = bin_edges(spectrum, n, fmin, fmax, method, rng)
    energy = np.array([spectrum.energy(a, b) for a, b in zip(edges[:-1], edges[1:],
                                                             strict=True)])
    return Components(frequency=0.5 * (edges[1:] + edges[:-1]), bandwidth=np.diff(edges),
                      amplitude=np.sqrt(2 * energy), phase=phase)


def sea_components(sea) -> Components:
    """The components of a case's irregular sea (a [wavemaker], [[source_generation]] or
    [wave_model.incident] table: hm0, tp, gamma, components, discretisation, seed)."""
    return discretise(Spectrum(sea.hm0, sea.tp, gamma=sea.gamma), sea.components,
                      sea.discretisation, sea.seed)


def generated_band(sea) -> str:
    """What the components of a sea carry against what was asked: `check` says it, since
    the spectrum's tails beyond the band (0.5 fp .. 3 fp) are not generated."""
    comps = sea_components(sea)
    lo, hi = comps.frequency[0] - comps.bandwidth[0] / 2, comps.frequency[-1] + \
        comps.bandwidth[-1] / 2
    left_out = 1.0 - (comps.hm0 / sea.hm0) ** 2
    return (f"{len(comps.frequency)} components ({sea.discretisation}, seed {sea.seed}) over "
            f"{lo:.3g} .. {hi:.3g} Hz carry Hm0 = {comps.hm0:.4g} m of the {sea.hm0:g} m asked: "
            f"the spectrum's {100 * left_out:.1f} % of energy outside 0.5-3 fp is not generated")


def cosine_sum(t, omega, phase, amplitude) -> np.ndarray:
    """sum_n A_n cos(w_n t + p_n) at the times t (any shape), in chunks of the time axis so a
    long record of many terms (N^2/2 pairs of a bound wave) stays within memory."""
    t = np.asarray(t, dtype=float)
    flat = t.ravel()
    out = np.empty(flat.shape)
    step = max(1, 2_000_000 // max(len(omega), 1))
    for s in range(0, len(flat), step):
        out[s:s + step] = np.cos(np.outer(flat[s:s + step], omega) + phase) @ amplitude
    return out.reshape(t.shape)
