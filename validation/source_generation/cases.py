"""The source-generation validation cases of seed appendix A, as case dictionaries.

- `propagation`: section III: a source zone of width L / lwsg, a damping zone behind it and a
  damping zone at the far end; three gauges 0.5-1 L past the zone's shore edge.
- `wall`: sections IV-V: no damping at the far end but a vertical wall (the tank's end wall)
  D = 2.5 L from the zone's centre; 22 gauges over the last L/2 before it.
Waves are Stokes 2nd order on a flat bed. The windows of the analysis follow the group
velocity c_g of linear theory: the full (ramped-up) wave front travels at c_g from the zone's
centre, and the re-reflected waves are those that came back from the zone once.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from hybridflume.analysis.zero_crossing import individual_waves
from hybridflume.waves.dispersion import group_velocity_ratio, wavelength


@dataclass(frozen=True)
class Condition:
    name: str
    height: float
    period: float
    depth: float

    @property
    def length(self) -> float:
        return wavelength(self.period, self.depth)

    @property
    def group_velocity(self) -> float:
        kd = 2 * np.pi / self.length * self.depth
        return group_velocity_ratio(kd) * self.length / self.period

    @property
    def ramp(self) -> float:
        return 2.0 * self.period


CASE1 = Condition("case1", 0.1, 1.6, 0.8)       # seed appendix A section III (L = 3.55 m)
LONG = Condition("long", 0.08, 2.0, 0.5)        # kd 0.77, Ursell 10.8
SHORT = Condition("short", 0.05, 1.2, 0.4)      # kd 1.28
WAVE1 = Condition("wave1", 0.15, 2.0, 0.66)     # seed appendix D Wave #1 (kd 0.92)
CONDITIONS = {c.name: c for c in (CASE1, LONG, SHORT, WAVE1)}

# The seed's section V numerics (coefsound 10; coefh as the default 1.2 rather than its 1.9).
NUMERICS = {"coefsound": 10.0}


def _zone(c: Condition, x: float, width: float, **zone) -> dict:
    return {"type": "regular", "height": c.height, "period": c.period, "order": 2, "x": x,
            "width": width, **zone}


def propagation(c: Condition, dp: float, lwsg: float = 1.0, tmax: float | None = None,
                end_damping: float = 1.0, **zone) -> tuple[dict, dict]:
    """(case, analysis window and gauges) of the section III tank; the far-end damping zone
    end_damping wavelengths long."""
    L = c.length
    width = L / lwsg
    x_c = L + width / 2  # one wavelength of damping behind the zone
    edge = x_c + width / 2
    gauges = [edge + 0.5 * L, edge + 0.75 * L, edge + L]
    x_end = edge + 2.0 * L
    x_max = x_end + end_damping * L
    # Fully developed from ramp + (x - x_c) / c_g at the last gauge; three periods.
    start = c.ramp + (gauges[-1] - x_c) / c.group_velocity + c.period
    window = (start, start + 3 * c.period)
    data = {"title": f"SG propagation {c.name} dp {dp} L/Wsg {lwsg}",
            "numerics": {"dp": dp, "tmax": tmax or window[1], **NUMERICS},
            "output": {"gauge_interval": 0.02, "snapshot_interval": 100.0,
                       "checkpoint_every": 20000},
            "domain": {"bathymetry": [[0.0, -c.depth], [x_max, -c.depth]], "x_max": x_max},
            "source_generation": [_zone(c, x_c, width, **zone)],
            "damping": [{"x0": x_end, "length": end_damping * L}],
            "gauges": [{"name": f"g{i + 1}", "kind": "elevation", "x": round(x, 4)}
                       for i, x in enumerate(gauges)]}
    return data, {"window": window, "gauges": gauges, "edge": edge}


def wall(c: Condition, dp: float, lwsg: float = 1.0, **zone) -> tuple[dict, dict]:
    """(case, windows and gauges) of the highly reflective tank (section IV)."""
    L = c.length
    width = L / lwsg
    x_c = L + width / 2
    distance = 2.5 * L
    x_wall = x_c + distance
    gauges = [x_wall - L / 2 + i * (L / 2 - 2 * dp) / 21 for i in range(22)]
    cg = c.group_velocity
    # Reflected: from when the full reflected wave covers the gauges until the first
    # re-reflected signal (from the zone's centre, at t = 0) reaches the farthest gauge.
    reflected = (c.ramp + (distance + L / 2) / cg, (3 * distance - L / 2) / cg)
    # Re-reflected: once the full re-reflected wave covers them; three periods.
    start = c.ramp + (3 * distance + L / 2) / cg
    rereflected = (start, start + 3 * c.period)
    data = {"title": f"SG wall {c.name} dp {dp} L/Wsg {lwsg}",
            "numerics": {"dp": dp, "tmax": rereflected[1], **NUMERICS},
            "output": {"gauge_interval": 0.02, "snapshot_interval": 100.0,
                       "checkpoint_every": 20000},
            "domain": {"bathymetry": [[0.0, -c.depth], [x_wall, -c.depth]], "x_max": x_wall},
            "source_generation": [_zone(c, x_c, width, **zone)],
            "gauges": [{"name": f"w{i:02d}", "kind": "elevation", "x": round(x, 4)}
                       for i, x in enumerate(gauges)]}
    return data, {"reflected": reflected, "rereflected": rereflected, "gauges": gauges}


SWASH_CASE1 = Path(__file__).resolve().parents[2] / ".." / "shared" / "validation" / \
    "swash_output" / "swash701_case1_3layers"


def driven(source: str, dp: float, **zone) -> tuple[dict, dict]:
    """The zone fed by a record of Case 1 on the coordinates of SWASH's run
    (`swash701_case1_3layers`: a 30 m flume, the wavemaker at x = 0, kinematics on x = 2..10 m
    every 0.1 m and 0.05 s): the zone 4.90..8.45 m, a gauge 1 L past it at x = 12 m (one of
    SWASH's gauges) and one at 10 m; damping behind the zone to x = 2 m and from 13.8 m."""
    c = CASE1
    L = c.length
    edge = 12.0 - L
    x_c = edge - L / 2
    window = (12.0, 19.6)
    data = {"title": f"SG driven by {source.split(':')[0]} dp {dp}",
            "numerics": {"dp": dp, "tmax": window[1], **NUMERICS},
            "output": {"gauge_interval": 0.02, "snapshot_interval": 100.0,
                       "checkpoint_every": 20000},
            "domain": {"bathymetry": [[2.0, -c.depth], [13.8 + L, -c.depth]], "x_min": 2.0,
                       "x_max": 13.8 + L},
            "source_generation": [{"source": source, "x": x_c, "width": L, **zone}],
            "damping": [{"x0": 13.8, "length": L}],
            "gauges": [{"name": "g10", "kind": "elevation", "x": 10.0},
                       {"name": "g12", "kind": "elevation", "x": 12.0}]}
    return data, {"window": window, "gauges": [10.0, 12.0]}


def wave_model_case1() -> dict:
    """hybridflume's wave model on SWASH's Case 1 run: the same flume, 3 layers, dx, sponge and
    exported kinematics."""
    c = CASE1
    return {"title": "wave model, Case 1, 3 layers", "solver": "wave_model",
            "numerics": {"tmax": 20.0},
            "domain": {"bathymetry": [[0.0, -c.depth], [30.0, -c.depth]], "x_max": 30.0},
            "wave_model": {"dx": 0.02, "layers": 3, "sponge_width": 10.35, "breaking": False,
                           "output_interval": 0.02,
                           "incident": {"type": "regular", "height": c.height,
                                        "period": c.period, "order": 2},
                           "export": {"x": [2.0, 10.0], "interval": 0.02}},
            "gauges": [{"name": "g10", "kind": "elevation", "x": 10.0},
                       {"name": "g12", "kind": "elevation", "x": 12.0}]}


def write_theory_record(kin, x, depth: float, times, layers: int, path: Path) -> None:
    """A theory wave written as a wave-model export (`coupling.records`): eta, the means of u
    over K sigma layers of the column d + eta (Gauss-Legendre, 8 points a layer) and w at
    their interfaces, layer 1 and interface 0 at the surface."""
    nodes, weights = np.polynomial.legendre.leggauss(8)
    t = np.asarray(times)[:, None]
    eta = kin.eta(x[None, :], t)
    column = depth + eta
    u = np.zeros(eta.shape + (layers,))
    for k in range(layers):  # from the bed
        z = -depth + column[..., None] * (k + 0.5 + 0.5 * nodes) / layers
        uk = kin.velocity(x[None, :, None], z, t[..., None])[0]
        u[..., layers - 1 - k] = 0.5 * np.sum(uk * weights, axis=-1)
    faces = -depth + column[..., None] * np.arange(layers, -1, -1) / layers
    w = kin.velocity(x[None, :, None], faces, t[..., None])[1]
    ds = xr.Dataset({"eta": (("time", "point"), eta), "u_k": (("time", "point", "layer"), u),
                     "w": (("time", "point", "interface"), w),
                     "depth": (("point",), np.full(len(x), depth))},
                    coords={"time": np.asarray(times), "x": (("point",), x)})
    path.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(path / "kinematics.nc")


def irregular(c: Condition, dp: float, tmax: float, **zone) -> tuple[dict, dict]:
    """The section III tank of `propagation` with a JONSWAP sea (Hm0 = H, Tp = T, gamma 3.3,
    100 components, order 2: with its bound long wave), zone width one peak wavelength. The
    far-end damping is three peak wavelengths long (one reflects the longer components back
    into the gauges' records), a fourth gauge `m` 0.1 Lp past g2 makes (g2, m, g3) a
    Mansard & Funke array (spacings 0.1 and 0.25 Lp), and snapshots every 2 s give the
    water volume in front of the zone (`fluid_volume`)."""
    data, info = propagation(c, dp, 1.0, tmax=tmax, end_damping=3.0)
    sg = data["source_generation"][0]
    for key in ("height", "period"):
        sg.pop(key)
    sg.update(type="irregular", hm0=c.height, tp=c.period, gamma=3.3, components=100, seed=1,
              **zone)
    data["title"] = f"SG irregular {c.name} dp {dp}"
    data["output"]["snapshot_interval"] = 2.0
    array = [info["gauges"][1], info["gauges"][1] + 0.1 * c.length, info["gauges"][2]]
    data["gauges"].append({"name": "m", "kind": "elevation", "x": round(array[1], 4)})
    return data, {"window": (info["window"][0], tmax), "gauges": info["gauges"],
                  "array": array, "front": (info["edge"], data["damping"][0]["x0"])}


def mean_height(t, eta, window) -> float:
    sel = (t >= window[0]) & (t <= window[1])
    heights, _ = individual_waves(t[sel], eta[sel])
    return float(np.mean(heights)) if len(heights) else float("nan")


def read_swash_gauges() -> xr.Dataset:
    """SWASH's own elevation at x = 10 and 12 m (its watl.tbl), named as the SPH gauges."""
    from hybridflume.io.swash import read_swash_output

    ds = read_swash_output(SWASH_CASE1 / "INPUT", SWASH_CASE1 / "watl.tbl")
    x = ds["x"].values
    return xr.Dataset({f"g{xg:g}_eta": ("time", ds["eta"].values[:, int(np.argmin(abs(x - xg)))])
                       for xg in (10.0, 12.0)}, coords={"time": ds["time"].values})
