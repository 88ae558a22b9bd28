"""Gauge time series in NetCDF, written as the run goes so a killed run keeps what it had.

The file is NetCDF-3 (64-bit offset) with an unlimited time dimension: records are appended in
blocks, at most FLUSH_SECONDS of wall time apart and before every checkpoint, each block synced
with the header's record count, and a file cut off after a sync stays readable (HDF5-based
NetCDF-4 can be left unreadable by a kill mid-write). xarray opens it as usual. On resume the
writer continues at the checkpoint's record, overwriting records written after it.

CF-1.8: time is a CF calendar time, "seconds since" `output.reference_time`, the date of t = 0
(by default 1970-01-01, so the stored numbers are the seconds from the start). xarray decodes it
to dates; the package's readers open the files with decode_times=False and read seconds.
Measured quantities carry their CF standard names where the table has one (CF_STANDARD_NAMES).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import netCDF4
import numpy as np

from ..case.schema import UNIX_EPOCH, Gauge

FLUSH_SECONDS = 1.0  # of wall time between writes of the records held in memory

# CF standard name table (v84): the still water level is the flume's geopotential datum; the
# pressure is the water's alone (the gauges exclude the atmosphere). Forces, overtopping
# volumes and run-up levels have none and carry a long_name only.
CF_STANDARD_NAMES = {"eta": "sea_surface_height_above_geopotential_datum",
                     "u": "sea_water_x_velocity", "w": "upward_sea_water_velocity",
                     "p": "sea_water_pressure_due_to_sea_water"}


@dataclass
class GaugeVariable:
    """One recorded series: `{gauge}_{quantity}`, with attributes saying what it measures
    (:func:`gauge_attrs` for a gauge of the case; a moving body's name) and its CF standard
    name, if any."""

    name: str
    units: str
    long_name: str
    attrs: dict
    standard_name: str | None = None


def time_attributes(reference_time: datetime) -> dict:
    """The time coordinate's attributes (module docstring)."""
    return {"units": f"seconds since {reference_time.isoformat(sep=' ')}",
            "calendar": "standard", "standard_name": "time", "axis": "T",
            "long_name": "time (t = 0 at the start of the run)"}


def gauge_attrs(gauge: Gauge) -> dict:
    """The attributes of a gauge's variables: its name and the placement it was given."""
    return {"gauge": gauge.name, **{key: getattr(gauge, key) for key in
                                    ("x", "x_end", "z", "structure")
                                    if getattr(gauge, key) is not None}}


class _Records:
    """Records appended in memory and written in blocks, synced at most FLUSH_SECONDS of wall
    time apart, at flush() and at close. A record costs a few variable writes and a sync of the
    header when written alone: 2 ms per sample, two thirds of a wave-model run with 9 gauge
    variables sampled every 0.01 s (4.1 of 7.5 s). The runs flush before every checkpoint, so a
    checkpoint never counts a record the file lacks; a kill loses at most FLUSH_SECONDS of
    samples after the last checkpoint, which a resume writes again anyway."""

    def _open(self, ds, start_record: int) -> None:
        self.ds, self.record, self._written = ds, start_record, start_record
        self._times: list[float] = []
        self._rows: list[dict] = []
        self._flushed_at = time.monotonic()

    def _append(self, t: float, row: dict) -> None:
        self._times.append(t)
        self._rows.append(row)
        self.record += 1
        if time.monotonic() - self._flushed_at >= FLUSH_SECONDS:
            self.flush()

    def flush(self) -> None:
        """Write the records held in memory and sync the file."""
        if self._rows:
            a, b = self._written, self.record
            self.ds["time"][a:b] = self._times
            for name in self._rows[0]:
                self.ds[name][a:b, ...] = np.array([row[name] for row in self._rows])
            self._times, self._rows, self._written = [], [], b
        self.ds.sync()
        self._flushed_at = time.monotonic()

    def close(self) -> None:
        self.flush()
        self.ds.close()


class GaugeWriter(_Records):
    """Append-only writer of `time` plus one float64 variable per gauge quantity."""

    def __init__(self, path: str | Path, variables: list, attrs: dict, start_record: int = 0,
                 reference_time: datetime = UNIX_EPOCH):
        path = Path(path)
        exists = path.exists() and start_record > 0
        ds = netCDF4.Dataset(path, "a" if exists else "w", format="NETCDF3_64BIT_OFFSET")
        if not exists:
            ds.createDimension("time", None)
            t = ds.createVariable("time", "f8", ("time",))
            t.setncatts(time_attributes(reference_time))
            for v in variables:
                var = ds.createVariable(v.name, "f8", ("time",), fill_value=np.nan)
                var.units, var.long_name = v.units, v.long_name
                if v.standard_name is not None:
                    var.standard_name = v.standard_name
                var.setncatts(v.attrs)
            ds.setncatts({k: str(val) for k, val in attrs.items()})
            ds.Conventions = "CF-1.8"
        self.names = [v.name for v in variables]
        self._open(ds, start_record)

    def append(self, time: float, values: np.ndarray) -> None:
        self._append(time, dict(zip(self.names, values, strict=True)))


class FieldWriter(_Records):
    """Fields over the time (unlimited) and fixed dimensions, appended record by record (in
    blocks, as _Records): axes are (name, dim, values, units, long_name) of the fixed
    variables, fields are {name: (dims after time, units, long_name[, CF standard name])}. On
    resume it reopens the file and continues at start_record."""

    def __init__(self, path: str | Path, dims: dict[str, int], axes: list[tuple],
                 fields: dict[str, tuple[tuple[str, ...], str, str]], attrs: dict,
                 start_record: int = 0, reference_time: datetime = UNIX_EPOCH):
        path = Path(path)
        if path.exists() and start_record > 0:
            self._open(netCDF4.Dataset(path, "a"), start_record)
            return
        ds = netCDF4.Dataset(path, "w", format="NETCDF3_64BIT_OFFSET")
        ds.createDimension("time", None)
        for dim, size in dims.items():
            ds.createDimension(dim, size)
        t = ds.createVariable("time", "f8", ("time",))
        t.setncatts(time_attributes(reference_time))
        for name, dim, values, units, long_name in axes:
            var = ds.createVariable(name, "f8", (dim,))
            var[:], var.units, var.long_name = values, units, long_name
        for name, (field_dims, units, long_name, *standard_name) in fields.items():
            var = ds.createVariable(name, "f8", ("time", *field_dims))
            var.units, var.long_name = units, long_name
            if standard_name:
                var.standard_name = standard_name[0]
        ds.setncatts({k: str(v) for k, v in attrs.items()})
        ds.Conventions = "CF-1.8"
        self._open(ds, start_record)

    def append(self, time: float, values: dict[str, np.ndarray]) -> None:
        self._append(time, {name: np.asarray(v) for name, v in values.items()})


def profile_writer(path: str | Path, x: np.ndarray, fields: dict[str, tuple[str, str]],
                   attrs: dict, start_record: int = 0,
                   reference_time: datetime = UNIX_EPOCH) -> FieldWriter:
    """Snapshots of fields {name: (units, long_name[, standard name])} along the flume."""
    return FieldWriter(path, {"x": len(x)}, [("x", "x", x, "m", "x along the flume")],
                       {name: (("x",), *meta) for name, meta in fields.items()}, attrs,
                       start_record, reference_time)


def kinematics_writer(path: str | Path, x: np.ndarray, depth: np.ndarray, layers: int,
                      attrs: dict, start_record: int = 0,
                      reference_time: datetime = UNIX_EPOCH) -> FieldWriter:
    """The wave model's kinematics export: eta(time, point), u_k(time, point, layer) and
    w(time, point, interface) at points x of still-water depth d, in the structure of
    `io.swash` (layer 1 and interface 0 at the surface)."""
    axes = [("x", "point", x, "m", "x of the cell centre"),
            ("depth", "point", depth, "m", "still-water depth"),
            ("layer", "layer", np.arange(1, layers + 1), "1", "layer (1 = surface)"),
            ("interface", "interface", np.arange(layers + 1), "1",
             "layer interface (0 = surface)")]
    fields = {"eta": (("point",), "m", "free-surface elevation", CF_STANDARD_NAMES["eta"]),
              "u_k": (("point", "layer"), "m s-1", "horizontal velocity of each layer"),
              "w": (("point", "interface"), "m s-1", "vertical velocity at the interfaces",
                    CF_STANDARD_NAMES["w"])}
    return FieldWriter(path, {"point": len(x), "layer": layers, "interface": layers + 1}, axes,
                       fields, attrs, start_record, reference_time)
