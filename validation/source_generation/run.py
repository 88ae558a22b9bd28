"""Run and analyse the source-generation validation (seed appendix A); the numbers go into
README.md. Each run is a hybridflume run directory under runs/ (resumed when killed); a finished
one is not rerun.

    python validation/source_generation/run.py propagation case1 --dp 0.04 [--lwsg 2]
        [--weighting tanh|ni_feng] [--coefdt 1000] [--cfl 0.2]
    python validation/source_generation/run.py wall case1 --dp 0.04 --weighting ni_feng
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from hybridflume.case.schema import validate_case
from hybridflume.runs import run_to_end

sys.path.insert(0, str(Path(__file__).parent))
from cases import (  # noqa: E402
    CONDITIONS,
    SWASH_CASE1,
    driven,
    irregular,
    mean_height,
    propagation,
    read_swash_gauges,
    wall,
    wave_model_case1,
    write_theory_record,
)

HERE = Path(__file__).parent


def run_case(data: dict, name: str, threads: int | None) -> tuple[xr.Dataset, dict]:
    summary = run_to_end(validate_case(data), HERE / "runs" / name, threads)
    with xr.open_dataset(HERE / "runs" / name / "gauges.nc", decode_times=False) as ds:
        return ds.load(), summary


def sea_state(ds: xr.Dataset, data: dict, info: dict) -> dict:
    """Hm0 and Tm-1,0 (0.5-3 fp) at each gauge, and the incident sea of Mansard & Funke over
    the array (g2, m, g3), against two references: the components' spectrum (Hm0 = 4 sqrt(sum
    a^2 / 2)) and the target's own surface at the gauge over the same window (a 50 s record
    of a 100-component sea does not hold the spectrum's variance: as for the piston,
    `validation/wave1`). The band below 0.5 fp against the target's there (its bound long
    wave): as the piston's test does (validation/wave1), the elevation less the target's linear
    sea, linearly detrended (the gauges' mean drifts, README) and low-passed at 0.5 fp,
    against the target's bound long wave treated alike: std and correlation."""
    import warnings

    from scipy import signal

    from hybridflume.analysis.reflection import ReflectionWarning, reflection_analysis
    from hybridflume.analysis.spectral import spectral_parameters, variance_spectrum
    from hybridflume.case.setup import resolve_setup
    from hybridflume.sph.source_generation import target_kinematics
    from hybridflume.waves.spectra import sea_components

    case = validate_case(data)
    sg = case.source_generation[0]
    setup = resolve_setup(case)
    fp = 1.0 / sg.tp
    comp = sea_components(sg)
    f, a = np.asarray(comp.frequency), np.asarray(comp.amplitude)
    band = (f >= 0.5 * fp) & (f <= 3 * fp)
    kin = target_kinematics(sg, setup, case.numerics.tmax)
    out = {"components": {"hm0": 4 * np.sqrt(np.sum(a[band] ** 2) / 2),
                          "tm_10": float(np.sum(a[band] ** 2 / f[band]) / np.sum(a[band] ** 2)),
                          "hm0_bound": float(4 * np.sqrt(np.sum(kin.eta_amp[kin.uniform] ** 2)
                                                         / 2))}}
    t = ds["time"].values
    sel = (t >= info["window"][0]) & (t <= info["window"][1])
    t, fs = t[sel], 1.0 / np.median(np.diff(t))
    out["window"] = [float(t[0]), float(t[-1])]

    def parameters(eta, fmax=3 * fp):
        s = variance_spectrum(eta - eta.mean(), fs, nperseg=int(20 * sg.tp * fs))
        return spectral_parameters(s, 0.5 * fp, fmax), spectral_parameters(s, 0.0, 0.5 * fp)

    linear = target_kinematics(sg.model_copy(update={"order": 1}), setup, case.numerics.tmax)
    low_pass = signal.butter(4, 0.5 * fp, fs=fs, output="sos")
    target = {}
    for g in data["gauges"]:
        name, xs = g["name"], np.full_like(t, g["x"])
        measured, target[name] = ds[f"{name}_eta"].values[sel], kin.eta(xs, t)
        sea = linear.eta(xs, t)
        (p, low), (q, qlow) = parameters(measured), parameters(target[name])
        residual, bound = (signal.sosfiltfilt(low_pass, signal.detrend(e - sea))
                           for e in (measured, target[name]))
        out[name] = {"hm0": p.hm0, "hm0_target": q.hm0, "tm_10": p.tm_10, "tm_10_target": q.tm_10,
                     "hm0_low": low.hm0, "hm0_low_target": qlow.hm0,
                     "hm0_error_percent": 100 * (p.hm0 / q.hm0 - 1),
                     "tm_10_error_percent": 100 * (p.tm_10 / q.tm_10 - 1),
                     "long_std": float(residual.std()), "long_std_bound": float(bound.std()),
                     "long_correlation": float(np.corrcoef(residual, bound)[0, 1])}
    records = np.array([ds[f"{g}_eta"].values[sel] for g in ("g2", "m", "g3")])
    # Up to 0.9 of the frequency at which the array's widest pair is half a wavelength apart
    # (about 1.5 fp): above it every pair in turn is singular for some band.
    depth = float(setup.depth(info["array"][0]))
    k = 0.9 * np.pi / (info["array"][2] - info["array"][0])
    fmax = float(np.sqrt(setup.g * k * np.tanh(k * depth)) / (2 * np.pi))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ReflectionWarning)
        r = reflection_analysis(records, info["array"], fs, depth, fmin=0.5 * fp, fmax=fmax)
    q, _ = parameters(target["g2"], fmax)  # the array's first gauge
    out["incident"] = {"band": [0.5 * fp, fmax],
                       "hm0": r.attrs["Hm0_incident"], "tm_10": r.attrs["Tm_10_incident"],
                       "Kr": r.attrs["Kr"], "hm0_target": q.hm0, "tm_10_target": q.tm_10,
                       "hm0_error_percent": 100 * (r.attrs["Hm0_incident"] / q.hm0 - 1),
                       "tm_10_error_percent": 100 * (r.attrs["Tm_10_incident"] / q.tm_10 - 1)}
    return out


def fluid_volume(run_dir: Path, front: tuple[float, float], depth: float, dp: float) -> dict:
    """The water in front of the zone (between its shore edge and the far-end damping) from
    the snapshots, as a change of mean level from the first (at rest): (fluid particles there)
    dp^2 / length. Mass, unlike a gauge's surface, which reads the free surface's particle
    disorder too. (At rest the lattice holds whole rows: where d/dp is not whole, its level
    differs from d.)"""
    from hybridflume.io.vtk import read_vtp
    from hybridflume.report.html import snapshot_list

    times, levels = [], []
    for t, path in snapshot_list(run_dir):
        p = read_vtp(path)
        fluid = (p["type"] == 0) & (p["x"] >= front[0]) & (p["x"] < front[1])
        times.append(t)
        levels.append(np.sum(fluid) * dp * dp / (front[1] - front[0]))
    change = np.array(levels) - levels[0]
    return {"time": times, "level_percent_of_d": (100 * change / depth).round(3).tolist()}


def write_theory_from(data: dict, record: Path) -> None:
    """The case's Stokes target written as a 5-layer record over its zone (dx 0.05 m, dt
    0.02 s): a file-driven run of the same wave."""
    from hybridflume.waves.kinematics import stokes_kinematics

    sg = data["source_generation"][0]
    depth = -data["domain"]["bathymetry"][0][1]
    kin = stokes_kinematics(sg["height"], sg["period"], depth, 2, x0=sg["x"],
                            ramp_time=2 * sg["period"])
    x = np.arange(sg["x"] - sg["width"] / 2 - 0.1, sg["x"] + sg["width"] / 2 + 0.15, 0.05)
    times = np.arange(0.0, data["numerics"]["tmax"] + 0.05, 0.02)
    write_theory_record(kin, x, depth, times, 5, record)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("kind", choices=["propagation", "wall", "swash", "wavemodel", "theoryfile",
                                         "irregular"])
    ap.add_argument("--tmax", type=float, default=80.0, help="irregular: run length [s]")
    ap.add_argument("condition", choices=sorted(CONDITIONS))
    ap.add_argument("--dp", type=float, default=0.04)
    ap.add_argument("--lwsg", type=float, default=1.0)
    ap.add_argument("--weighting", default="tanh")
    ap.add_argument("--coefdt", type=float, default=1000.0)
    ap.add_argument("--cfl", type=float, default=0.2)
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--no-return-flow", action="store_true")
    a = ap.parse_args()
    c = CONDITIONS[a.condition]
    zone = {"weighting": a.weighting, "coefdt": a.coefdt}
    if a.no_return_flow:
        zone["return_flow"] = False
    name = f"{a.kind}_{c.name}_dp{a.dp:g}_lwsg{a.lwsg:g}_{a.weighting}_coefdt{a.coefdt:g}" \
           f"_cfl{a.cfl:g}" + ("_noreturn" if a.no_return_flow else "")
    source = None
    if a.kind == "swash":
        data, info = driven(f"swash:{SWASH_CASE1 / 'zone_velk_vz.tbl'}", a.dp, **zone)
        source = read_swash_gauges()
    elif a.kind == "wavemodel":
        wm, _ = run_case(wave_model_case1(), "wavemodel_case1", a.threads)
        data, info = driven(f"run:{HERE / 'runs' / 'wavemodel_case1'}", a.dp, **zone)
        source = wm
    elif a.kind == "theoryfile":
        data, info = propagation(c, a.dp, a.lwsg, **zone)
        record = HERE / "runs" / f"theoryfile_{c.name}"
        write_theory_from(data, record)
        sg = data["source_generation"][0]
        for key in ("type", "height", "period", "order"):
            sg.pop(key)
        sg["source"] = f"run:{record}"
    elif a.kind == "irregular":
        data, info = irregular(c, a.dp, a.tmax, **zone)
        name += "_end3"
    else:
        build = propagation if a.kind == "propagation" else wall
        data, info = build(c, a.dp, a.lwsg, **zone)
    data["numerics"]["cflnumber"] = a.cfl
    ds, summary = run_case(data, name, a.threads)
    t = ds["time"].values
    out = {"name": name, "H": c.height, "dp": a.dp, "H/dp": c.height / a.dp,
           "wall_seconds": summary["wall_seconds"], "steps": summary["steps"],
           "fluid_particles": summary["details"].get("fluid_particles")}
    gauges = [v for v in ds.data_vars if v.endswith("_eta")]
    if source is not None:
        ts = source["time"].values
        sel = (t >= info["window"][0]) & (t <= info["window"][1])
        for g in gauges:
            ref = np.interp(t[sel], ts, source[g].values)
            out[g] = {"H_sph": mean_height(t, ds[g].values, info["window"]),
                      "H_source": mean_height(t[sel], ref, info["window"]),
                      "correlation": float(np.corrcoef(ds[g].values[sel], ref)[0, 1])}
            out[g]["error_percent"] = 100 * (out[g]["H_sph"] / out[g]["H_source"] - 1)
    elif a.kind == "irregular":
        out.update(sea_state(ds, data, info))
        out["volume"] = fluid_volume(HERE / "runs" / name, info["front"], c.depth, a.dp)
    elif a.kind in ("propagation", "theoryfile"):
        heights = [mean_height(t, ds[g].values, info["window"]) for g in gauges]
        out.update(window=info["window"], heights=heights,
                   error_percent=100 * (np.mean(heights) / c.height - 1))
    else:
        hr = np.array([mean_height(t, ds[g].values, info["reflected"]) for g in gauges])
        hrr = np.array([mean_height(t, ds[g].values, info["rereflected"]) for g in gauges])
        out.update(windows=[info["reflected"], info["rereflected"]],
                   normalised_reflected=(hr / (2 * c.height)).round(3).tolist(),
                   normalised_rereflected=(hrr / (2 * c.height)).round(3).tolist(),
                   ratio=(hrr / hr).round(3).tolist(), ratio_mean=float(np.mean(hrr / hr)))
    # Mean water level over the SPH domain's gauges across the whole run after the ramp.
    late = t > c.ramp
    out["mean_level_percent_of_d"] = float(
        100 * np.mean([ds[g].values[late].mean() for g in gauges]) / c.depth)
    (HERE / "results").mkdir(exist_ok=True)
    (HERE / "results" / f"{name}.json").write_text(json.dumps(out, indent=1))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
