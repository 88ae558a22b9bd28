"""Recorded layer kinematics as a `waves.kinematics.Kinematics`: a hybridflume wave-model export
(`kinematics.nc`, written by `waves2dv.run` for `[wave_model] export`) or SWASH TABLE output
(`io.swash`), so that either can drive an SPH zone.

The record: at points x_i and times t_n, the surface eta, the layer velocities u_k of K sigma
layers (each a fraction 1/K of the local column d + eta; k = 1 at the surface, as SWASH numbers
them) and the vertical velocity w at the K + 1 layer interfaces (0 = surface). Between records
every field is linear in x and in t. In the vertical, with sigma = (z + d) / (d + eta) from the
bed (0) to the surface (1):
  u: the polynomial of degree K - 1 in sigma whose mean over each layer is that layer's u_k
     (u_k are layer means, as SWASH's Keller-box layers hold them): for a wave's cosh profile
     it errs by 1-2 % at K = 3 and kd 1.3-1.5 where a linear profile between the layer centres,
     held beyond the outer ones, was 15-18 % low at the surface;
  w: linear in sigma between the interfaces sigma_m = m / K.
Points above the surface or below the bed take the value at sigma = 1 or 0 (no extrapolation),
so a zone whose particles stand above the recorded surface gets the surface's velocity.
An interpolation bound for smooth waves is given by :func:`interpolation_bound`.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

from ..waves.kinematics import layer_average

EXPORT_FILE = "kinematics.nc"


class LayeredRecord:
    """Kinematics from a record Dataset in the structure of `io.swash` (dims time, point,
    layer, interface; eta, u_k, w; coordinate x) over still-water depths d(x_i).

    Example
    -------
    >>> kin = LayeredRecord.from_export("runs/foreshore/kinematics.nc")    # doctest: +SKIP
    >>> kin.velocity(x=20.0, z=-0.3, t=12.5)                               # doctest: +SKIP
    """

    def __init__(self, ds: xr.Dataset, depth):
        ds = ds.transpose("time", "point", "layer", "interface")
        order = np.argsort(ds["x"].values)
        self.t = ds["time"].values.astype(float)
        self.x = ds["x"].values.astype(float)[order]
        if len(self.x) < 2 or len(self.t) < 2:
            raise ValueError(f"a kinematics record needs at least 2 points and 2 times (this "
                             f"one: {len(self.x)} and {len(self.t)}); record a longer stretch "
                             "or run longer")
        if np.any(np.diff(self.x) <= 0) or np.any(np.diff(self.t) <= 0):
            raise ValueError("a kinematics record needs distinct points and increasing times")
        self.depth_x = np.broadcast_to(np.asarray(depth, dtype=float), self.x.shape)[order]
        self.depth = float(np.mean(self.depth_x))
        self._eta = ds["eta"].values[:, order]
        # Stored bottom to top: layer index 0 and interface 0 at the bed.
        self._u = ds["u_k"].values[:, order, ::-1]
        self._w = ds["w"].values[:, order, ::-1]
        self.layers = self._u.shape[-1]

    @classmethod
    def from_export(cls, path: str | Path) -> LayeredRecord:
        """A hybridflume wave-model export (its depth is in the file)."""
        with xr.open_dataset(path, decode_times=False) as ds:  # seconds (io.gauges_nc)
            ds = ds.load()
        return cls(ds, ds["depth"].values)

    @classmethod
    def from_swash(cls, command_file: str | Path, table_file: str | Path,
                   depth) -> LayeredRecord:
        """A SWASH TABLE file with WATL, VELK and VZ (STAB layout) and the still-water depth at
        its points (SWASH's tables do not carry it: give the bottom of its INPUT), as values or
        as a function of x."""
        from ..io.swash import read_swash_output

        ds = read_swash_output(command_file, table_file)
        missing = [v for v in ("eta", "u_k", "w") if v not in ds]
        if missing:
            raise ValueError(f"{table_file}: no {missing} in it; a SWASH table drives SPH "
                             "with WATL, VELK and VZ (TABLE ... STAB ... WATL VELK VZ)")
        return cls(ds, depth(ds["x"].values) if callable(depth) else depth)

    def _weights(self, x, t):
        """Bilinear interpolation in (t, x): indices and weights of the four records."""
        x = np.clip(np.asarray(x, dtype=float), self.x[0], self.x[-1])
        t = np.clip(np.asarray(t, dtype=float), self.t[0], self.t[-1])
        i = np.clip(np.searchsorted(self.x, x, side="right") - 1, 0, len(self.x) - 2)
        n = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 2)
        fx = (x - self.x[i]) / (self.x[i + 1] - self.x[i])
        ft = (t - self.t[n]) / (self.t[n + 1] - self.t[n])
        return n, i, ft, fx

    def _field(self, values, n, i, ft, fx):
        if values.ndim > 2:
            ft, fx = ft[..., None], fx[..., None]
        return ((1 - ft) * ((1 - fx) * values[n, i] + fx * values[n, i + 1])
                + ft * ((1 - fx) * values[n + 1, i] + fx * values[n + 1, i + 1]))

    def eta(self, x, t):
        x, t = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(t, dtype=float))
        return self._field(self._eta, *self._weights(x, t))

    def _sigma(self, x, z, t):
        x, z, t = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (x, z, t)))
        idx = self._weights(x, t)
        d = np.interp(x, self.x, self.depth_x)
        eta = self._field(self._eta, *idx)
        return np.clip((z + d) / np.maximum(d + eta, 1e-12), 0.0, 1.0), idx

    def velocity(self, x, z, t):
        sigma, idx = self._sigma(x, z, t)
        u_layers = self._field(self._u, *idx)
        w_faces = self._field(self._w, *idx)
        return mean_preserving_profile(sigma, u_layers), interface_profile(sigma, w_faces)

    def flux(self, x, t):
        """The layers share d + eta equally: (d + eta) times their mean velocity."""
        x, t = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(t, dtype=float))
        idx = self._weights(x, t)
        d = np.interp(x, self.x, self.depth_x)
        return (d + self._field(self._eta, *idx)) * np.mean(self._field(self._u, *idx), axis=-1)

    def layer_velocity(self, x, t, layers: int):
        """The recorded layer means when K matches the record's, else the profile of
        :meth:`velocity` averaged over K equal still-water layers."""
        if layers == self.layers:
            x, t = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(t, dtype=float))
            return self._field(self._u, *self._weights(x, t))
        return layer_average(self, x, t, layers, self.depth)


def mean_preserving_profile(sigma, means):
    """At sigma in [0, 1], the polynomial of degree K - 1 whose mean over each of K equal
    layers (bottom to top, means[..., k]) is means[..., k]: coefficients c solve
    A c = means with A[k, j] = K int over layer k of sigma^j."""
    K = means.shape[-1]
    edges = np.arange(K + 1) / K
    powers = np.arange(1, K + 1)
    a = K * np.diff(edges[:, None] ** powers[None, :], axis=0) / powers[None, :]
    coefficients = means @ np.linalg.inv(a).T  # [..., j]
    value = np.zeros(np.shape(sigma))
    for j in range(K - 1, -1, -1):  # Horner
        value = value * sigma + coefficients[..., j]
    return value


def interface_profile(sigma, values):
    """values[..., m] at the K + 1 layer interfaces sigma_m = m / K (bottom to top), linear in
    sigma between them."""
    K = values.shape[-1] - 1
    return _profile(sigma, np.arange(K + 1) / K, values)


def _profile(sigma, nodes, values):
    """values[..., j] at nodes[j], linear in sigma between nodes, constant beyond them."""
    j = np.clip(np.searchsorted(nodes, sigma, side="right") - 1, 0, len(nodes) - 2)
    f = np.clip((sigma - nodes[j]) / (nodes[j + 1] - nodes[j]), 0.0, 1.0)
    lo = np.take_along_axis(values, j[..., None], axis=-1)[..., 0]
    hi = np.take_along_axis(values, j[..., None] + 1, axis=-1)[..., 0]
    return lo + f * (hi - lo)


def interpolation_bound(k: float, omega: float, dx: float, dt: float, depth: float,
                        layers: int) -> tuple[float, float]:
    """Relative errors (of eta, of u) that the interpolation of a smooth wave of wavenumber k
    and frequency w, recorded every dx and dt on K layers, stays within: linear interpolation
    over a spacing h errs by at most h^2/8 |f''|, so (k dx)^2/8 + (w dt)^2/8 of the amplitude
    for eta; the velocity adds the vertical: the mean-preserving polynomial of degree K - 1 of
    a cosh(k (z + d)) profile errs by at most (k d)^K / (K! 2^(K - 1)) of its largest value
    (checked for K = 1..10 and kd up to 6), and w, linear between interfaces d/K apart, by
    (k d / K)^2 / 8 (second-order terms scale the same way, so the bound is stated for the
    first harmonic and doubled k for the second: use the largest)."""
    horizontal = (k * dx) ** 2 / 8 + (omega * dt) ** 2 / 8
    kd = k * depth
    vertical = max(kd**layers / (math.factorial(layers) * 2 ** (layers - 1)),
                   (kd / layers) ** 2 / 8)
    return horizontal, horizontal + vertical


def read_record(source: str, setup, swash_input: str | None = None,
                section: str = "source_generation") -> LayeredRecord:
    """The record of `source = 'run:DIR'` or `'swash:TABLE'` (the key of `section` in the
    case) as kinematics; a SWASH record stands on the set-up's still-water depth at its points
    (SWASH's tables do not carry it)."""
    kind, _, where = source.partition(":")
    path = Path(where)
    if kind == "run":
        export = path / EXPORT_FILE
        if not export.is_file():
            raise ValueError(f"{section}.source = {source!r}: no {EXPORT_FILE} in {path}; run "
                             "the wave model with a [wave_model.export] over the zone first")
        return LayeredRecord.from_export(export)
    command = Path(swash_input) if swash_input is not None else path.parent / "INPUT"
    if not path.is_file() or not command.is_file():
        missing = path if not path.is_file() else command
        raise ValueError(f"{section}.source = {source!r}: {missing} not found; give the SWASH "
                         "table and its command file (swash_input, default INPUT beside the "
                         "table)")
    return LayeredRecord.from_swash(command, path, setup.depth)
