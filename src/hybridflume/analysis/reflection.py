"""Separation of incident and reflected waves from gauges along the flume.

Each gauge signal's Fourier coefficient B_p(f) (eta_p = sum Re(B_p e^{i w t})) is modelled as an
incident wave travelling towards +x and a reflected one towards -x,
    B_p = A_I e^{-i k x_p} + A_R e^{+i k x_p},   x_p from the first gauge, k from linear dispersion,
and solved per frequency:
- Goda & Suzuki (1976): two gauges, the exact solution of the 2 x 2 system;
- Mansard & Funke (1980): three gauges, least squares over the three equations;
- Zelt & Skjelbreia (1992): N gauges, every gauge pair's two-gauge estimate weighted by
  sin^2(k dx_pq), which vanishes where that pair is singular (dx_pq = n L / 2).
A warning names any gauge pair whose spacing is singular (|sin(k dx)| < 0.05) inside the analysed
band. Incident and reflected spectra S = |A|^2 / (2 df) give Kr = sqrt(m0_R / m0_I), the incident
Hm0 and Tm-1,0.
"""

from __future__ import annotations

import itertools
import warnings

import numpy as np
import xarray as xr

from ..waves.dispersion import G, wavenumber

SINGULAR = 0.05


class ReflectionWarning(UserWarning):
    """A gauge spacing that cannot separate the waves at some analysed frequency."""


def _fourier(eta, fs: float):
    eta = np.asarray(eta, dtype=float)
    eta = eta - eta.mean(axis=-1, keepdims=True)
    n = eta.shape[-1]
    coef = np.fft.rfft(eta, axis=-1) * 2.0 / n
    return np.fft.rfftfreq(n, 1.0 / fs), coef


def _two_gauge(b1, b2, dx, k):
    """Exact solution for gauges at 0 and dx (Goda & Suzuki 1976)."""
    # b1 = A_I + A_R and b2 = A_I / e + A_R e with e = exp(i k dx); det = -2 i sin(k dx).
    e = np.exp(1j * k * dx)
    a_inc = (b2 - b1 * e) / (1.0 / e - e)
    a_ref = b1 - a_inc
    return a_inc, a_ref


def _least_squares(b, x, k):
    """Least squares over all gauges (Mansard & Funke 1980), per frequency."""
    m = np.stack([np.exp(-1j * np.outer(k, x)), np.exp(1j * np.outer(k, x))], axis=-1)
    mh = np.conj(np.swapaxes(m, -1, -2))
    lhs = mh @ m
    rhs = mh @ b.T[..., None]
    sol = np.linalg.solve(lhs, rhs)[..., 0]
    return sol[:, 0], sol[:, 1]


def _pair_weighted(b, x, k):
    """Weighted mean of all two-gauge estimates, weights sin^2(k dx) (Zelt & Skjelbreia 1992)."""
    num_i = num_r = 0.0
    weight = 0.0
    for p, q in itertools.combinations(range(len(x)), 2):
        dx = x[q] - x[p]
        a_i, a_r = _two_gauge(b[p], b[q], dx, k)
        # refer the pair's estimate (relative to gauge p) back to the first gauge
        a_i, a_r = a_i * np.exp(1j * k * (x[p] - x[0])), a_r * np.exp(-1j * k * (x[p] - x[0]))
        w = np.sin(k * dx) ** 2
        num_i, num_r, weight = num_i + w * a_i, num_r + w * a_r, weight + w
    return num_i / weight, num_r / weight


METHODS = {"goda_suzuki": 2, "mansard_funke": 3, "zelt_skjelbreia": None}


def reflection_analysis(eta, x, fs: float, depth: float, method: str = "mansard_funke",
                        fmin: float | None = None, fmax: float | None = None,
                        g: float = G) -> xr.Dataset:
    """Incident and reflected spectra and Kr from gauge records eta[gauge, time] at positions x.

    Example
    -------
    >>> ds = reflection_analysis(eta, [6.0, 6.3, 6.8], fs=100, depth=0.66)  # doctest: +SKIP
    >>> ds.attrs["Kr"]                                                      # doctest: +SKIP
    """
    eta = np.atleast_2d(np.asarray(eta, dtype=float))
    x = np.asarray(x, dtype=float)
    if method not in METHODS:
        raise ValueError(f"method {method!r}: use one of {list(METHODS)}")
    need = METHODS[method]
    if (need is not None and len(x) != need) or (need is None and len(x) < 2):
        raise ValueError(f"{method} needs {need or 'at least 2'} gauges, got {len(x)}")
    if eta.shape[0] != len(x):
        raise ValueError(f"eta has {eta.shape[0]} gauge records but x has {len(x)} positions")
    f, b = _fourier(eta, fs)
    df = f[1] - f[0]
    if fmin is None or fmax is None:
        power = np.abs(b[0]) ** 2
        fp = f[1:][np.argmax(power[1:])]
        fmin = 0.5 * fp if fmin is None else fmin
        fmax = 3.0 * fp if fmax is None else fmax
    band = (f >= fmin) & (f <= fmax) & (f > 0)
    k = wavenumber(2 * np.pi * f[band], depth, g)
    _warn_singular(x, k, f[band])
    bb = b[:, band]
    rel = x - x[0]
    if method == "goda_suzuki":
        a_inc, a_ref = _two_gauge(bb[0], bb[1], rel[1], k)
    elif method == "mansard_funke":
        a_inc, a_ref = _least_squares(bb, rel, k)
    else:
        a_inc, a_ref = _pair_weighted(bb, rel, k)
    s_inc = np.abs(a_inc) ** 2 / (2 * df)
    s_ref = np.abs(a_ref) ** 2 / (2 * df)
    ds = xr.Dataset({"S_incident": ("f", s_inc), "S_reflected": ("f", s_ref)},
                    coords={"f": f[band]})
    for name in ("S_incident", "S_reflected"):
        ds[name].attrs["units"] = "m2 Hz-1"
    # Moments as sums over the bins, so that a band of one bin (a regular wave) works too.
    m0_i, m0_r = float(np.sum(s_inc) * df), float(np.sum(s_ref) * df)
    tm_10 = float(np.sum(s_inc / f[band]) * df / m0_i)
    ds.attrs.update(method=method, Kr=float(np.sqrt(m0_r / m0_i)),
                    Hm0_incident=float(4 * np.sqrt(m0_i)), Hm0_reflected=float(4 * np.sqrt(m0_r)),
                    Tm_10_incident=tm_10, fmin=float(fmin), fmax=float(fmax))
    return ds


def _warn_singular(x, k, f) -> None:
    for p, q in itertools.combinations(range(len(x)), 2):
        dx = x[q] - x[p]
        bad = np.abs(np.sin(k * dx)) < SINGULAR
        if bad.any():
            warnings.warn(
                f"gauges {p + 1} and {q + 1} (spacing {dx:.3f} m) are n L/2 apart at "
                f"f = {f[bad].min():.3f}..{f[bad].max():.3f} Hz inside the analysed band (n = 0: "
                "much closer than L): that pair cannot separate incident and reflected waves "
                "there; change the spacing",
                ReflectionWarning, stacklevel=3)


def envelope(eta) -> np.ndarray:
    """Crest-to-trough envelope of each gauge record eta[gauge, time] (standing-wave pattern)."""
    eta = np.atleast_2d(np.asarray(eta, dtype=float))
    return eta.max(axis=1) - eta.min(axis=1)


def envelope_reflection(heights) -> float:
    """Kr = (Hmax - Hmin) / (Hmax + Hmin) of an envelope over half a wavelength (Healy 1953)."""
    h = np.asarray(heights, dtype=float)
    return float((h.max() - h.min()) / (h.max() + h.min()))
