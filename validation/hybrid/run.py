"""Run and analyse the hybrid model's validation (one case, two models: `coupling.hybrid`);
the numbers go into README.md. Each run is a hybridflume run directory under runs/ (resumed
when killed); a finished one is not rerun.

    python validation/hybrid/run.py propagation case1 --method source|piston --dp 0.04
    python validation/hybrid/run.py wall case1 --method source|piston [--no-awas] --dp 0.04
    python validation/hybrid/run.py swash case1 --dp 0.04

propagation: a flat flume, the wave model from x = 0 to the coupling point 2 L out, SPH from
there (the zone one wavelength wide, or the piston) to a damping zone; the SPH elevation 0.5 L
and 1 L past the zone's shoreward end against the wave model run alone over the same flume
(with a sponge where SPH has its damping zone): mean height and correlation over three periods
once the wave is developed there.
wall: no damping at SPH's end but the tank's end wall 2.5 L from the coupling point (seed
appendix A section IV, Fig. 8), 22 gauges over the last L/2; the wave heights once the wall's
reflection covers them (reflected) and once what the zone or the piston sent back again covers
them (re-reflected), and their ratio H_re-re / H_re (section V.F: 1 for no re-reflection).
swash: driven by SWASH 7.01's own Case 1 run (`../shared/validation/swash_output/
swash701_case1_3layers`, kinematics on x = 2..10 m), SPH 1 L past the zone at x = 12 m against
SWASH's elevation there.
"""

from __future__ import annotations

import argparse
import json
import sys
import tomllib
from importlib.resources import files
from pathlib import Path

import numpy as np
import xarray as xr

from hybridflume.case.schema import validate_case
from hybridflume.runs import open_run, run_to_end

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent / "source_generation"))
from cases import (  # noqa: E402
    CONDITIONS,
    SWASH_CASE1,
    Condition,
    mean_height,
    read_swash_gauges,
)

WAVE_MODEL = {"dx": 0.02, "layers": 3, "breaking": False, "output_interval": 0.02}
NUMERICS = {"coefsound": 10.0}
OUTPUT = {"gauge_interval": 0.02, "snapshot_interval": 100.0, "checkpoint_every": 20000}


def incident(c: Condition) -> dict:
    return {"type": "regular", "height": c.height, "period": c.period, "order": 2,
            "ramp_time": c.ramp}


def propagation(c: Condition, dp: float, method: str) -> tuple[dict, dict, dict]:
    """(hybrid case, the wave model alone over the same flume, windows and gauges)."""
    L = c.length
    x_c = 2.0 * L
    edge = x_c + 0.5 * L
    gauges = [edge + 0.5 * L, edge + L]
    x_damp = edge + 2.0 * L
    x_max = x_damp + L
    start = c.ramp + gauges[-1] / c.group_velocity + c.period
    window = (start, start + 3 * c.period)
    domain = {"bathymetry": [[0.0, -c.depth], [x_max, -c.depth]], "x_max": x_max}
    named = [{"name": f"g{i + 1}", "kind": "elevation", "x": round(x, 4)}
             for i, x in enumerate(gauges)]
    hybrid = {"title": f"hybrid propagation {c.name} {method} dp {dp}", "solver": "hybrid",
              "numerics": {"dp": dp, "tmax": window[1], **NUMERICS}, "output": OUTPUT,
              "domain": domain, "wave_model": {**WAVE_MODEL, "incident": incident(c)},
              "coupling": {"x": x_c, "method": method, "width": L},
              "damping": [{"x0": x_damp, "length": L}], "gauges": named}
    alone = {"title": f"wave model alone {c.name}", "solver": "wave_model",
             "numerics": {"tmax": window[1]}, "domain": domain, "gauges": named,
             "wave_model": {**WAVE_MODEL, "sponge_width": L, "incident": incident(c)}}
    return hybrid, alone, {"window": window, "gauges": gauges}


def wall(c: Condition, dp: float, method: str, awas: bool) -> tuple[dict, dict]:
    """(hybrid case, windows and gauges) of the highly reflective flume: the windows of
    `validation/source_generation` (from the coupling point) shifted by the waves' travel
    from the wave model's boundary."""
    L = c.length
    x_c = 2.0 * L
    distance = 2.5 * L
    x_wall = x_c + distance
    gauges = [x_wall - L / 2 + i * (L / 2 - 2 * dp) / 21 for i in range(22)]
    cg = c.group_velocity
    shift = x_c / cg
    reflected = (shift + c.ramp + (distance + L / 2) / cg, shift + (3 * distance - L / 2) / cg)
    start = shift + c.ramp + (3 * distance + L / 2) / cg
    rereflected = (start, start + 3 * c.period)
    coupling = {"x": x_c, "method": method, "width": L}
    if method == "piston":
        coupling["awas"] = awas
    hybrid = {"title": f"hybrid wall {c.name} {method} dp {dp}", "solver": "hybrid",
              "numerics": {"dp": dp, "tmax": rereflected[1], **NUMERICS}, "output": OUTPUT,
              "domain": {"bathymetry": [[0.0, -c.depth], [x_wall, -c.depth]],
                         "x_max": x_wall},
              "wave_model": {**WAVE_MODEL, "incident": incident(c)}, "coupling": coupling,
              "gauges": [{"name": f"w{i:02d}", "kind": "elevation", "x": round(x, 4)}
                         for i, x in enumerate(gauges)]}
    return hybrid, {"reflected": reflected, "rereflected": rereflected, "gauges": gauges}


def swash(dp: float) -> tuple[dict, dict]:
    """The hybrid driven by SWASH's Case 1 record: SWASH's flume coordinates, the zone
    4.90..8.45 m (one wavelength, its shoreward end 1 L before x = 12 m), SPH's damping behind
    it down to x = 2 m (where SWASH's record starts) and from 13.8 m."""
    c = CONDITIONS["case1"]
    L = c.length
    x_c = 12.0 - 1.5 * L
    window = (12.0, 19.6)
    return {"title": f"hybrid driven by SWASH 7.01 dp {dp}", "solver": "hybrid",
            "numerics": {"dp": dp, "tmax": window[1], **NUMERICS}, "output": OUTPUT,
            "domain": {"bathymetry": [[0.0, -c.depth], [13.8 + L, -c.depth]],
                       "x_max": 13.8 + L},
            "coupling": {"x": x_c, "width": L, "damping_length": x_c - 0.5 * L - 2.0,
                         "source": f"swash:{SWASH_CASE1 / 'zone_velk_vz.tbl'}",
                         "swash_input": str(SWASH_CASE1 / "INPUT")},
            "damping": [{"x0": 13.8, "length": L}],
            "gauges": [{"name": "g10", "kind": "elevation", "x": 10.0},
                       {"name": "g12", "kind": "elevation", "x": 12.0}]}, {"window": window}


# The structure comparison: a short foreshore (0.5 m deep to x = 3 m, 1:25 up to 0.2 m deep at
# 10.5 m, flat to a vertical wall at 12 m whose crest is 0.04 m above still water, a dry basin
# behind it) under regular waves H 0.07 m, T 1.5 s, Stokes 2nd order from x = 0; short enough
# that SPH over all of it is affordable at the hybrid's dp.
FORESHORE = [[-0.6, -0.5], [3.0, -0.5], [10.5, -0.2], [14.0, -0.2]]
WALL_X, WALL_CREST = 12.0, 0.04
WAVE_GAUGES = (9.5, 10.5, 11.0, 11.95)  # SPH's part in both runs; the last at the wall's face
STRUCTURE_WAVE = Condition("foreshore", 0.07, 1.5, 0.5)
STRUCTURE_COUPLING = 8.0  # 0.30 m deep


def foreshore_depth(x: float) -> float:
    xs, zs = np.asarray(FORESHORE).T
    return float(-np.interp(x, xs, zs))


def structure(dp: float, method: str, all_sph: bool, periods: int = 8) -> tuple[dict, dict]:
    """(case, analysis window) of the hybrid or of SPH alone (a piston at x = 0 with AWAS)
    on the foreshore with the wall; the window starts two periods after the ramped wave front
    (travelling at the local linear group velocity) has reached the wall."""
    c = STRUCTURE_WAVE
    xs = np.linspace(0.0, WALL_X, 241)
    cg = [Condition("local", c.height, c.period, foreshore_depth(x)).group_velocity for x in xs]
    travel = float(np.trapezoid(1.0 / np.asarray(cg), xs))
    start = c.ramp + travel + 2 * c.period
    window = (start, start + periods * c.period)
    data = {"numerics": {"dp": dp, "tmax": window[1], **NUMERICS}, "output": OUTPUT,
            "domain": {"bathymetry": FORESHORE, "x_min": 0.0, "x_max": 14.0, "z_top": 0.3},
            "structures": [{"name": "wall", "kind": "vertical_wall", "x": WALL_X,
                            "thickness": 0.1, "crest": WALL_CREST}],
            "gauges": [{"name": f"x{x:g}".replace(".", "_"), "kind": "elevation", "x": x}
                       for x in WAVE_GAUGES]
            + [{"name": "wall_force", "kind": "force", "structure": "wall"},
               {"name": "over", "kind": "overtopping", "x": WALL_X + 0.1}]}
    if all_sph:
        data["domain"]["x_min"] = FORESHORE[0][0]  # room behind the piston's face at x = 0
        data.update(title=f"all-SPH structure dp {dp}", solver="sph",
                    wavemaker={**incident(c), "x": 0.0, "awas": True})
    else:
        data.update(title=f"hybrid structure {method} dp {dp}", solver="hybrid",
                    wave_model={**WAVE_MODEL, "incident": incident(c)},
                    coupling={"x": STRUCTURE_COUPLING, "method": method})
    return data, {"window": window}


def structure_results(ds: xr.Dataset, window) -> dict:
    """Per wave period over the window: the overtopping volume, and the peak and impulse (the
    integral of its positive part) of the wall's horizontal force above the still-water load;
    their means over the periods, and the volume's total."""
    t = ds["time"].values
    period = STRUCTURE_WAVE.period
    volume = ds["over_volume"].values
    force = ds["wall_force_fx"].values - 0.5 * 1000.0 * 9.81 * foreshore_depth(WALL_X) ** 2
    starts = np.arange(window[0], window[1] - 0.5 * period, period)
    volumes, peaks, impulses = [], [], []
    for t0 in starts:
        sel = (t >= t0) & (t <= t0 + period)
        volumes.append(float(np.interp(t0 + period, t, volume) - np.interp(t0, t, volume)))
        peaks.append(float(force[sel].max()))
        impulses.append(float(np.trapezoid(np.maximum(force[sel], 0.0), t[sel])))
    return {"window": list(window), "waves": len(starts),
            "overtopping_total": float(sum(volumes)),
            "overtopping_per_wave": float(np.mean(volumes)),
            "force_peak_mean": float(np.mean(peaks)), "force_peak_max": float(np.max(peaks)),
            "impulse_mean": float(np.mean(impulses)),
            "per_wave": {"overtopping": np.round(volumes, 6).tolist(),
                         "force_peak": np.round(peaks, 2).tolist(),
                         "impulse": np.round(impulses, 3).tolist()},
            "heights": {name: mean_height(t, ds[name].values, window)
                        for name in ds.data_vars if name.startswith("x")}}


def template_cost(steps: int, threads: int | None) -> dict:
    """The >= 50 m example, the template dike_foreshore_hybrid: the hybrid (the wave model over
    its whole tmax, then `steps` SPH steps) and the same flume in SPH alone (a piston at x = 0
    making the same sea, AWAS on, 1 m of room behind it) for as many steps; each one's
    measured ns per particle-step and mean dt of those steps, extrapolated to tmax. The set-up
    (geometry, the first pass) is outside the steps' time."""
    template = tomllib.loads((files("hybridflume.examples") / "dike_foreshore_hybrid.toml")
                             .read_text())
    template["output"]["snapshot_interval"] = 1000.0
    alone = {k: v for k, v in template.items() if k not in ("coupling", "wave_model")}
    alone.update(solver="sph", title="all-SPH: the template's flume",
                 domain={**template["domain"], "x_min": -1.0,
                         "bathymetry": [[-1.0, template["domain"]["bathymetry"][0][1]],
                                        *template["domain"]["bathymetry"]]},
                 wavemaker={"type": "irregular", "x": 0.0,
                            **{k: v for k, v in template["wave_model"]["incident"].items()
                               if k != "type"}})
    tmax = template["numerics"]["tmax"]
    out = {}
    for name, data in (("hybrid", template), ("all_sph", alone)):
        run_dir = HERE / "runs" / f"cost_{name}"
        summary = open_run(validate_case(data), run_dir, overwrite=True,
                           threads=threads).run(max_steps=steps)
        sph = summary.details.get("sph", summary.details)
        dt = float(gauges_of(run_dir)["time"].values[-1]) / summary.steps
        particles = summary.work_units
        seconds = tmax / dt * particles * summary.ns_per_unit_step * 1e-9
        out[name] = {"particles": particles, "fluid_particles": sph.get("fluid_particles"),
                     "steps_measured": summary.steps, "mean_dt": dt,
                     "ns_per_particle_step": summary.ns_per_unit_step,
                     "steps_to_tmax": tmax / dt, "sph_seconds_to_tmax": seconds}
        if name == "hybrid":
            out[name]["wave_model_seconds"] = summary.details["wave_model"]["wall_seconds"]
    out["ratio"] = out["all_sph"]["sph_seconds_to_tmax"] / (
        out["hybrid"]["sph_seconds_to_tmax"] + out["hybrid"]["wave_model_seconds"])
    return out


def run(data: dict, name: str, threads: int | None) -> tuple[dict, Path]:
    run_dir = HERE / "runs" / name
    return run_to_end(validate_case(data), run_dir, threads), run_dir


def gauges_of(run_dir: Path) -> xr.Dataset:
    part = run_dir / "sph" if (run_dir / "sph").is_dir() else run_dir
    with xr.open_dataset(part / "gauges.nc", decode_times=False) as ds:
        return ds.load()


def against(ds: xr.Dataset, ref: xr.Dataset, names: list[str], window) -> dict:
    """Mean height and correlation of each SPH gauge against the reference's same gauge."""
    t, tr = ds["time"].values, ref["time"].values
    grid = np.arange(window[0], window[1], 0.02)
    out = {}
    for g in names:
        eta = np.interp(grid, t, ds[g].values)
        own = np.interp(grid, tr, ref[g].values)
        h, h_ref = mean_height(grid, eta, window), mean_height(grid, own, window)
        out[g] = {"H_sph": h, "H_reference": h_ref, "error_percent": 100 * (h / h_ref - 1),
                  "correlation": float(np.corrcoef(eta, own)[0, 1])}
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("kind", choices=["propagation", "wall", "swash", "structure", "cost"])
    ap.add_argument("condition", choices=sorted(CONDITIONS), nargs="?", default="case1")
    ap.add_argument("--steps", type=int, default=300, help="cost: SPH steps measured")
    ap.add_argument("--method", choices=["source", "piston"], default="source")
    ap.add_argument("--no-awas", action="store_true")
    ap.add_argument("--all-sph", action="store_true", help="structure: SPH over the whole flume")
    ap.add_argument("--dp", type=float, default=0.04)
    ap.add_argument("--threads", type=int, default=None)
    a = ap.parse_args()
    c = CONDITIONS[a.condition]
    name = f"{a.kind}_{c.name}_{a.method}_dp{a.dp:g}" + ("_noawas" if a.no_awas else "")
    if a.kind == "swash":
        name = f"swash_dp{a.dp:g}"
    if a.kind == "structure":
        name = f"structure_{'all_sph' if a.all_sph else a.method}_dp{a.dp:g}"
    out = {"name": name, "dp": a.dp, "H/dp": c.height / a.dp}
    if a.kind == "cost":
        result = {"name": "cost", **template_cost(a.steps, a.threads)}
        (HERE / "results").mkdir(exist_ok=True)
        (HERE / "results" / "cost.json").write_text(json.dumps(result, indent=1))
        print(json.dumps(result, indent=1))
        return
    if a.kind == "propagation":
        data, alone, info = propagation(c, a.dp, a.method)
        summary, run_dir = run(data, name, a.threads)
        run(alone, f"alone_{c.name}", a.threads)
        ds = gauges_of(run_dir)
        out["gauges"] = against(ds, gauges_of(HERE / "runs" / f"alone_{c.name}"),
                                ["g1_eta", "g2_eta"], info["window"])
        out["window"] = info["window"]
    elif a.kind == "structure":
        data, info = structure(a.dp, a.method, a.all_sph)
        summary, run_dir = run(data, name, a.threads)
        out["H/dp"] = STRUCTURE_WAVE.height / a.dp
        out.update(structure_results(gauges_of(run_dir), info["window"]))
    elif a.kind == "swash":
        data, info = swash(a.dp)
        summary, run_dir = run(data, name, a.threads)
        ds = gauges_of(run_dir)
        out["gauges"] = against(ds, read_swash_gauges(), ["g10_eta", "g12_eta"], info["window"])
    else:
        data, info = wall(c, a.dp, a.method, not a.no_awas)
        summary, run_dir = run(data, name, a.threads)
        ds = gauges_of(run_dir)
        t = ds["time"].values
        names = [v for v in ds.data_vars if v.startswith("w") and v.endswith("_eta")]
        hr = np.array([mean_height(t, ds[g].values, info["reflected"]) for g in names])
        hrr = np.array([mean_height(t, ds[g].values, info["rereflected"]) for g in names])
        out.update(windows=[info["reflected"], info["rereflected"]],
                   normalised_reflected=(hr / (2 * c.height)).round(3).tolist(),
                   normalised_rereflected=(hrr / (2 * c.height)).round(3).tolist(),
                   ratio=(hrr / hr).round(3).tolist(), ratio_mean=float(np.mean(hrr / hr)),
                   envelope_ratio=float(hrr.max() / hr.max()))
    d = summary["details"]
    sph = d.get("sph", d)
    out.update(wall_seconds=summary["wall_seconds"], sph_steps=summary["steps"],
               sph_particles=summary["work_units"],
               sph_fluid_particles=sph.get("fluid_particles"),
               wave_model_wall_seconds=(d.get("wave_model") or {}).get("wall_seconds"))
    (HERE / "results").mkdir(exist_ok=True)
    (HERE / "results" / f"{name}.json").write_text(json.dumps(out, indent=1))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
