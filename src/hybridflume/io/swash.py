"""Reading SWASH (Zijlema et al. 2011) command files and TABLE output into xarray.

Layouts (SWASH user manual, command TABLE):
- NOHEAD: numbers only, the columns being the quantities of the TABLE command in order;
- HEAD: the same with a '%' header whose last lines name the columns and their units;
- STAB ("SWASH standard file"): self-describing; a QUANT header lists each quantity with its
  unit, its 'dimension in vertical' (1, K for layer quantities, K+1 for interface quantities)
  and its exception value, then one line per quantity per record.
Several output points share one table: their rows follow each other at every output time.
Times are TSEC (seconds), TIME (SWASH's HHMMSS.sss code) or, with neither, the TABLE command's
OUTPUT start and interval. A table compressed with gzip (`name.tbl.gz`) reads as the table its
TABLE command names (`name.tbl`).

The result uses the structure of hybridflume's own wave model output:
  dims time, point, layer (k = 1 at the surface .. K at the bed, as SWASH numbers them) and
  interface (0 = surface .. K = bed); variables eta (WATL), u and v (VEL, depth averaged),
  u_k and v_k (VELK, per layer), w (VZ, at interfaces); coordinate x of each point (XP or the
  POINTS command). Exception values become NaN.
"""

from __future__ import annotations

import gzip
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import xarray as xr

# Columns each TABLE keyword writes: (variable names, vertical kind) with kind 1 (one value),
# 'layer' (K values) or 'interface' (K + 1 values).
_KEYWORDS = {
    "TSEC": (("time",), 1), "TIME": (("time_code",), 1), "XP": (("x",), 1), "YP": (("y",), 1),
    "WATL": (("eta",), 1), "WATLEV": (("eta",), 1), "BOTL": (("bed_level",), 1),
    "DEPTH": (("depth",), 1), "VEL": (("u", "v"), 1), "VELK": (("u_k", "v_k"), "layer"),
    "VZ": (("w",), "interface"), "HSIG": (("hsig",), 1), "SETUP": (("setup",), 1),
    "PRESS": (("pressure",), 1), "NHPRSK": (("q_k",), "layer"),
}
# STAB quantity names as SWASH writes them in the header.
_STAB_NAMES = {"Tsec": "time", "Time": "time_code", "Xp": "x", "Yp": "y", "Watlev": "eta",
               "X-Vel": "u", "Y-Vel": "v", "X-vel_k": "u_k", "Y-vel_k": "v_k", "w": "w",
               "Botlev": "bed_level", "Depth": "depth"}


class SwashFormatError(ValueError):
    """A SWASH file that does not read as the layout it claims."""


@dataclass
class SwashTable:
    """One TABLE command of a SWASH command file."""

    points: str
    layout: str
    file: str
    quantities: list[str]
    start: float = 0.0
    interval: float | None = None


@dataclass
class SwashCommands:
    """What the readers need from a SWASH command file (INPUT)."""

    layers: int = 1
    points: dict[str, list[tuple[float, float]]] = field(default_factory=dict)
    tables: list[SwashTable] = field(default_factory=list)

    def table_for(self, filename: str) -> SwashTable:
        name = Path(filename).name.removesuffix(".gz")
        for t in self.tables:
            if Path(t.file).name == name:
                return t
        raise KeyError(f"no TABLE command writes {filename!r}; tables: "
                       f"{[t.file for t in self.tables]}")


def _open_text(path: Path):
    """A SWASH file for reading as text, gzip-compressed or not."""
    if path.suffix == ".gz":
        return gzip.open(path, "rt", errors="replace")
    return open(path, errors="replace")


def hhmmss_to_seconds(code) -> np.ndarray:
    """SWASH time code HHMMSS.sss (e.g. 000130.500 = 90.5 s) to seconds."""
    code = np.asarray(code, dtype=float)
    hours = np.floor(code / 10000.0)
    minutes = np.floor((code - hours * 10000.0) / 100.0)
    return hours * 3600.0 + minutes * 60.0 + (code - hours * 10000.0 - minutes * 100.0)


_UNIT_SECONDS = {"SEC": 1.0, "MIN": 60.0, "HR": 3600.0, "DAY": 86400.0}


def _interval_seconds(value: str, unit: str) -> float:
    unit = unit.upper()
    if unit not in _UNIT_SECONDS:
        raise SwashFormatError(f"output interval unit {unit!r}: SWASH uses SEC, MIN, HR or DAY")
    return float(value) * _UNIT_SECONDS[unit]


def read_commands(path: str | Path) -> SwashCommands:
    """Parse VERTICAL, POINTS and TABLE commands of a SWASH command file."""
    text = Path(path).read_text(errors="replace")
    # Join continuation lines ('&' or '_' at the end) and drop comments ($ and ! to end of line).
    lines, current = [], ""
    for raw in text.splitlines():
        line = re.split(r"[$!]", raw, maxsplit=1)[0].rstrip()
        if line.endswith(("&", "_")):
            current += line[:-1] + " "
            continue
        lines.append(current + line)
        current = ""
    cmds = SwashCommands()
    for line in lines:
        words = re.findall(r"'[^']*'|\S+", line)
        if not words:
            continue
        key = words[0].upper()
        if key.startswith("VERT"):
            cmds.layers = int(words[1])
        elif key.startswith("POIN"):
            name = words[1].strip("'")
            nums = [float(w) for w in words[2:] if _is_number(w)]
            cmds.points[name] = list(zip(nums[0::2], nums[1::2], strict=False))
        elif key.startswith("TABL"):
            cmds.tables.append(_parse_table(words))
    return cmds


def _is_number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True


def _parse_table(words: list[str]) -> SwashTable:
    name = words[1].strip("'")
    layout = words[2].upper()
    layout = {"NOHEADER": "NOHEAD", "HEADER": "HEAD", "INDEXED": "IND"}.get(layout, layout)
    file = words[3].strip("'")
    rest = [w.upper() for w in words[4:]]
    start, interval = 0.0, None
    if "OUTPUT" in rest or "OUT" in rest:
        i = rest.index("OUTPUT") if "OUTPUT" in rest else rest.index("OUT")
        quantities = rest[:i]
        start = float(hhmmss_to_seconds(float(rest[i + 1])))
        interval = _interval_seconds(rest[i + 2], rest[i + 3])
    else:
        quantities = rest
    return SwashTable(name, layout, file, quantities, start, interval)


def _columns(quantities: list[str], layers: int) -> list[tuple[str, int]]:
    """(variable, count) per output column group, in file order."""
    cols = []
    for q in quantities:
        if q not in _KEYWORDS:
            raise SwashFormatError(f"TABLE quantity {q!r} is not read here; known: "
                                   f"{sorted(_KEYWORDS)}")
        names, kind = _KEYWORDS[q]
        count = {1: 1, "layer": layers, "interface": layers + 1}[kind]
        cols += [(n, count) for n in names]
    return cols


def read_table(path: str | Path, quantities: list[str] | None = None, layers: int = 1,
               npoints: int | None = None, start: float = 0.0, interval: float | None = None,
               x: list[float] | None = None) -> xr.Dataset:
    """Read a SWASH TABLE file of any layout into a Dataset (see the module docstring).

    NOHEAD and HEAD files need `quantities` (the TABLE command's keywords, e.g.
    ['TSEC', 'XP', 'WATL']) unless HEAD names them; `layers` for VELK/VZ; `npoints` when
    several points share the table and neither XP nor a time column tells them apart.
    """
    path = Path(path)
    with _open_text(path) as f:
        first = f.readline()
    if first.startswith("SWASH"):
        records, cols = _read_stab(path)
    else:
        values, head_names = _read_numbers(path)
        if quantities is None:
            if head_names is None:
                raise SwashFormatError(
                    f"{path}: a NOHEAD table does not name its columns; pass quantities=[...] "
                    "as in its TABLE command, or use read_swash_output with the command file")
            quantities = head_names
        cols = _columns(quantities, layers)
        width = sum(c for _, c in cols)
        if values.size % width:
            raise SwashFormatError(f"{path}: {values.size} numbers do not fill rows of {width} "
                                   f"columns ({quantities}, {layers} layers)")
        records = values.reshape(-1, width)
    return _to_dataset(records, cols, npoints, start, interval, x, path)


def _read_numbers(path: Path):
    names, rows = None, []
    header = []
    with _open_text(path) as f:
        for line in f:
            if line.startswith("%"):
                header.append(line[1:].strip())
                continue
            if line.strip():
                rows.append(line)
    if header:
        names = _head_names(header)
    values = np.array(" ".join(rows).split(), dtype=float)
    return values, names


def _head_names(header: list[str]) -> list[str]:
    """Quantity keywords from a HEAD table's column titles (the line above the units)."""
    lines = [h for h in header if h]
    units = next((i for i, h in enumerate(lines) if h.startswith("[")), None)
    if units is None or units == 0:
        raise SwashFormatError("HEAD table without a line of column names above the units")
    by_title = {"Tsec": "TSEC", "Time": "TIME", "Xp": "XP", "Yp": "YP", "Watlev": "WATL",
                "X-Vel": "VEL", "X-vel_k": "VELK", "w": "VZ", "Botlev": "BOTL",
                "Depth": "DEPTH", "Hsig": "HSIG", "Setup": "SETUP"}
    keys = []
    for title in lines[units - 1].split():
        key = by_title.get(title)
        if key is not None and key not in keys:
            keys.append(key)
    return keys


def _read_stab(path: Path):
    with _open_text(path) as f:
        lines = f.read().splitlines()
    try:
        i = next(n for n, line in enumerate(lines) if line.startswith("QUANT"))
        nq = int(lines[i + 1].split()[0])
    except (StopIteration, ValueError, IndexError):
        raise SwashFormatError(f"{path}: a SWASH standard file without a QUANT header") from None
    cols, exceptions = [], []
    for q in range(nq):
        name, _unit, dim, exc = (lines[i + 2 + 4 * q + j].split()[0] for j in range(4))
        cols.append((_STAB_NAMES.get(name, name.lower()), int(dim)))
        exceptions.append(float(exc))
    values = np.array(" ".join(lines[i + 2 + 4 * nq:]).split(), dtype=float)
    width = sum(c for _, c in cols)
    if values.size % width:
        raise SwashFormatError(f"{path}: {values.size} numbers do not fill records of {width}")
    records = values.reshape(-1, width)
    start = 0
    for (name, count), exc in zip(cols, exceptions, strict=True):
        block = records[:, start:start + count]
        if name not in ("time", "x", "y") and exc != 0.0:
            block[block == exc] = np.nan
        start += count
    return records, cols


def _to_dataset(records, cols, npoints, start, interval, x, path) -> xr.Dataset:
    data, pos = {}, 0
    for name, count in cols:
        data[name] = records[:, pos:pos + count]
        pos += count
    nrows = len(records)
    if npoints is None:
        if "x" in data:
            npoints = len(np.unique(data["x"][:, 0]))
        elif "time" in data:
            npoints = int(np.sum(data["time"][:, 0] == data["time"][0, 0]))
        elif x is not None:
            npoints = len(x)
        else:
            npoints = 1
    if nrows % npoints:
        raise SwashFormatError(f"{path}: {nrows} rows are not whole blocks of {npoints} points")
    nt = nrows // npoints

    def block(name):
        return data[name].reshape(nt, npoints, -1)

    if "time" in data:
        time = block("time")[:, 0, 0]
    elif "time_code" in data:
        time = hhmmss_to_seconds(block("time_code")[:, 0, 0])
    elif interval is not None:
        time = start + interval * np.arange(nt)
    else:
        raise SwashFormatError(f"{path}: no TSEC or TIME column; give the OUTPUT start and "
                               "interval of its TABLE command")
    xs = block("x")[0, :, 0] if "x" in data else (np.asarray(x, float) if x is not None
                                                   else np.arange(npoints, dtype=float))
    ds = xr.Dataset(coords={"time": ("time", time, {"units": "s"}),
                            "x": ("point", xs, {"units": "m"})})
    for name, _count in cols:
        if name in ("time", "time_code", "x"):
            continue
        values = block(name)
        if name in ("u_k", "v_k", "q_k"):
            ds[name] = (("time", "point", "layer"), values)
        elif name == "w":
            ds[name] = (("time", "point", "interface"), values)
        else:
            ds[name] = (("time", "point"), values[..., 0])
    if "layer" in ds.dims:
        ds = ds.assign_coords(layer=np.arange(1, ds.sizes["layer"] + 1))
    if "interface" in ds.dims:
        ds = ds.assign_coords(interface=np.arange(ds.sizes["interface"]))
    units = {"eta": "m", "u": "m s-1", "v": "m s-1", "u_k": "m s-1", "v_k": "m s-1",
             "w": "m s-1", "bed_level": "m", "depth": "m", "hsig": "m", "setup": "m"}
    for name, unit in units.items():
        if name in ds:
            ds[name].attrs["units"] = unit
    ds.attrs["source"] = f"SWASH table {path.name}"
    return ds


def read_swash_output(command_file: str | Path, table_file: str | Path) -> xr.Dataset:
    """Read a TABLE file using its TABLE command (quantities, times, points) from the INPUT."""
    cmds = read_commands(command_file)
    table = cmds.table_for(str(table_file))
    pts = cmds.points.get(table.points)
    return read_table(table_file, table.quantities if table.layout != "STAB" else None,
                      layers=cmds.layers, npoints=len(pts) if pts else None, start=table.start,
                      interval=table.interval, x=[p[0] for p in pts] if pts else None)


def seconds_to_hhmmss(seconds: float) -> str:
    """Seconds to SWASH's HHMMSS.sss time code (the inverse of hhmmss_to_seconds)."""
    hours, rest = divmod(float(seconds), 3600.0)
    minutes, secs = divmod(rest, 60.0)
    return f"{int(hours):02d}{int(minutes):02d}{secs:06.3f}"


def incident_commands(incident, duration: float) -> list[str]:
    """SWASH commands of the generating boundary (manual section 4.5, BOUNDCOND; in 1-D no
    direction and no spreading are given). A spectrum is JONSWAP with the case's gamma
    (1 is Pierson-Moskowitz) and SWASH draws its own phases over a cycle of the run's duration:
    the same sea state, not the same time series. Order 2 adds SWASH's second-order bound waves
    (ADDBOUNDWAVE), as this model's boundary adds Stokes' second harmonic to a regular wave and
    the bound long wave to a spectrum."""
    head = f"BOUNDCOND SIDE WEST BTYPE WEAK SMOOTHING {incident.ramp:g} SEC" \
        + (" ADDBOUNDWAVE" if incident.order == 2 else "")
    if incident.type == "regular":
        return [f"{head} CON REGULAR {incident.height:g} {incident.period:g}"]
    return [f"BOUND SHAPESPEC JONSWAP {incident.gamma:g} SIG PEAK",
            f"{head} CON SPECTRUM {incident.hm0:g} {incident.tp:g} CYCLE {duration:g} SEC"]


def export_swash(case, out_dir: str | Path) -> Path:
    """Write a SWASH command file (INPUT) and bottom file for a case's wave-model set-up.

    Same grid, layers, bed (bathymetry raised by the structures), incident waves,
    sponge, friction and gauges; SWASH's command names as in the manual (and as the SWASH 7.01
    and 11.01 runs in the validation data use them).
    """
    from .. import __version__
    from ..case.geometry import wave_model_grid
    from ..case.setup import geometric_setup

    s = case.wave_model
    if s is None:
        raise ValueError("export-swash needs a [wave_model] section (dx, layers, incident)")
    setup = geometric_setup(case)
    x, depth = wave_model_grid(case, setup)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    d = case.domain
    # SWASH's bottom file holds depths below the datum at the n + 1 grid points.
    edges = d.x_min + np.arange(len(x) + 1) * s.dx
    bottom = d.still_water_level - np.interp(edges, x, d.still_water_level - depth)
    (out / "bottom.txt").write_text("".join(f"{v:.6f}\n" for v in bottom))
    dt = s.cflnumber * s.dx / np.sqrt(setup.g * depth.max())
    lines = [f"$ {case.title}: written by hybridflume {__version__} export-swash",
             "PROJECT 'hf' '001'",
             f"SET level={d.still_water_level:g} grav={setup.g:g}",
             "MODE DYNAMIC ONEDIMENSIONAL",
             f"CGRID REGULAR {d.x_min:g} 0.0 0.0 {len(x) * s.dx:g} 0.0 {len(x)} 0",
             f"VERTICAL {s.layers}",
             f"INPGRID BOTTOM REGULAR {d.x_min:g} 0.0 0.0 {len(x)} 0 {s.dx:g} 1.0",
             "READINP BOTTOM 1.0 'bottom.txt' 1 0 FREE"]
    if s.incident is not None:
        lines += incident_commands(s.incident, case.numerics.tmax)
    if s.sponge_width > 0:
        lines.append(f"SPONGELAYER EAST {s.sponge_width:g}")
    if s.manning > 0:
        lines.append(f"FRICTION MANNING {s.manning:g}")
    if s.vertical_mixing and s.layers > 1:
        # SWASH's k-epsilon closure: the nearest of its vertical mixing models to the mixing
        # length here (its local-equilibrium limit).
        lines.append("VISCOSITY VERTICAL KEPS")
    if s.nonhydrostatic:
        lines.append("NONHYDROSTATIC BOX 1.0")
        if s.breaking:
            lines.append(f"BREAKING {s.breaking_alpha:g} {s.breaking_beta:g}")
    lines.append(f"TIMEI METH EXPLICIT {min(0.4, s.cflnumber):g} {max(0.8, s.cflnumber):g}")
    gauges = [g for g in case.gauges if g.x is not None]
    if gauges:
        pts = " ".join(f"{g.x:g} 0.0" for g in gauges)
        lines.append(f"POINTS 'gauges' {pts}")
        lines.append(f"TABLE 'gauges' NOHEAD 'gauges.tbl' TSEC XP WATL VEL OUTPUT 000000.000 "
                     f"{s.output_interval:g} SEC")
    lines += [f"COMPUTE 000000.000 {dt:.4g} SEC {seconds_to_hhmmss(case.numerics.tmax)}",
              "STOP"]
    (out / "INPUT").write_text("\n".join(lines) + "\n")
    return out / "INPUT"
