"""Active wave absorption (seed appendix D section 4.3; Altomare et al. 2017): the numbers of
README.md. Each run is a run directory under runs/ (resumed when killed, not rerun when done).

    python validation/awas/run.py standing DP [--tmax 70] [--no-awas] [--no-delay] [--no-drift]
        [--threads N]
    python validation/awas/run.py irregular DP [--tmax 120] [--tank wall|damping] [--no-drift]
    python validation/awas/run.py beach DP [--tmax 30] [--sea regular|irregular]

standing: regular Wave #1 (H 0.15 m, T 2 s, d 0.66 m, Madsen's 2nd-order paddle, ramp 4 s) in
the 11.3 m tank (5 L/2, where a re-reflecting paddle resonates) closed by a vertical wall, no
damping. With the paddle absorbing, the tank holds a standing wave: twice the incident
amplitude at the antinode (x = 9.04 m, L/2 from the wall), nearly nothing at the node (10.17 m,
L/4). Per 10 s window: the first-harmonic amplitude at both, and the incident and reflected
first harmonic by Mansard & Funke over WG1-3 (6.0, 6.5, 7.1 m), against H / 2; the paddle's
mean position per window.

irregular: JONSWAP Wave #1 (Hm0 0.15 m, Tp 2 s, gamma 3.3, 64 components energy_stretched, seed
1, order 2) in the paper's 11 m tank closed by a wall with the paddle absorbing (`--tank wall`),
or in its 15.5 m tank with the damping zone from 11 m and no AWAS (`--tank damping`: the
reference, where what comes back is about 9 % (Table 3) and is damped again). Incident Hm0 and
Tm-1,0 by Mansard & Funke over WG1-3 (0.25-1.1 Hz: WG pairs are half a wavelength apart at
1.14 and 1.25 Hz) from 20 s to the end, the paddle's mean position per 10 s and its largest
excursion.

beach: the paper's tank with the end wall replaced by a dissipative beach of slope 1:10
(section 4.2; its toe at 8 m, this driver's choice: the paper does not give it), the paddle
without AWAS; the beach's reflection coefficient by Mansard & Funke over WG1-3 from the
reflected waves' arrival (18 s for the regular wave, 20 s for the sea) to the end, against
Table 3's BEACH row (11.4 % regular, 8.5 % irregular). The re-reflected waves from the paddle
(from about 24 s) are in both the incident and the reflected spectra; their ratio stays the
beach's.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from hybridflume.analysis.reflection import reflection_analysis
from hybridflume.analysis.spectral import harmonic_fit
from hybridflume.case.schema import validate_case
from hybridflume.runs import run_to_end

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parents[1] / "tests"))
from conftest import WAVE1, paper_wave_case  # noqa: E402

TANK = 11.3          # [m]: 5 L / 2 (seed section 4.3.1)
ANTINODE, NODE = 9.04, 10.17  # [m]: L/2 and L/4 from the wall
WINDOW = 10.0        # [s]: five periods


def standing_case(dp: float, tmax: float, awas: bool, drift: bool, delay: bool) -> dict:
    data = paper_wave_case(WAVE1, dp, tmax, length=TANK, damping_x0=0.0)
    data["title"] = f"AWAS standing wave, Wave #1, dp {dp}, awas {awas}"
    if awas:
        data["wavemaker"]["awas"] = {"drift_correction": drift, "delay": delay}
    data["gauges"] += [{"name": "antinode", "kind": "elevation", "x": ANTINODE},
                       {"name": "node", "kind": "elevation", "x": NODE}]
    data["output"].update(snapshot_interval=1000.0, checkpoint_every=20000)
    return data


IRREGULAR_BAND = (0.25, 1.1)  # [Hz]
IRREGULAR_FROM = 20.0         # [s]: the sea and, in the wall tank, its reflection developed


def irregular_case(dp: float, tmax: float, tank: str, drift: bool, delay: bool = True) -> dict:
    wall = tank == "wall"
    data = paper_wave_case(WAVE1, dp, tmax, length=11.0 if wall else WAVE1.length,
                           damping_x0=0.0 if wall else WAVE1.damping_x0)
    data["title"] = f"AWAS irregular Wave #1, dp {dp}, {tank} tank"
    data["wavemaker"] = {"type": "irregular", "x": 0.0, "hm0": 0.15, "tp": 2.0, "gamma": 3.3,
                         "components": 64, "discretisation": "energy_stretched", "seed": 1,
                         "order": 2, "ramp_time": 2.0}
    if wall:
        data["wavemaker"]["awas"] = {"drift_correction": drift, "delay": delay}
        # Room behind the face for twice the open-loop stroke (the correction adds to it).
        data["domain"]["x_min"] = data["domain"]["bathymetry"][0][0] = -1.2
    data["output"].update(snapshot_interval=1000.0, checkpoint_every=20000)
    return data


def wg_reflection(ds: xr.Dataset, sel, band: tuple[float, float]) -> dict:
    """Mansard & Funke over WG1-3 on the samples sel, in band [Hz]: its attributes."""
    t = ds["time"].values
    records = np.array([ds[f"wg{i}_eta"].values[sel] for i in (1, 2, 3)])
    return reflection_analysis(records, WAVE1.gauges, 1.0 / np.median(np.diff(t)), WAVE1.depth,
                               fmin=band[0], fmax=band[1]).attrs


def irregular_summary(ds: xr.Dataset) -> dict:
    t = ds["time"].values
    r = wg_reflection(ds, t >= IRREGULAR_FROM, IRREGULAR_BAND)
    e = ds["wavemaker_dx"].values
    means = [float(e[(t >= a) & (t < a + WINDOW)].mean()) for a in np.arange(0.0, t[-1], WINDOW)]
    out = {"window": [IRREGULAR_FROM, float(t[-1])], "Hm0_incident": r["Hm0_incident"],
           "Tm_10_incident": r["Tm_10_incident"], "Kr": r["Kr"],
           "paddle_mean_per_10s": np.round(means, 4).tolist(),
           "paddle_largest_excursion": float(np.max(np.abs(e)))}
    if "wavemaker_u_drift" in ds:
        out["drift_velocity_largest"] = float(np.max(np.abs(ds["wavemaker_u_drift"].values)))
    return out


BEACH_TOE, BEACH_SLOPE = 8.0, 10.0  # [m], cot(alpha)
BEACH_FROM = {"regular": 18.0, "irregular": 20.0}  # [s]


def beach_case(dp: float, tmax: float, sea: str) -> dict:
    data = paper_wave_case(WAVE1, dp, tmax, length=18.0, damping_x0=0.0)
    data["title"] = f"dissipative beach 1:{BEACH_SLOPE:g}, {sea} Wave #1, dp {dp}"
    if sea == "irregular":
        data["wavemaker"] = irregular_case(dp, tmax, "damping", False)["wavemaker"]
    data["structures"] = [{"name": "beach", "kind": "beach", "toe_x": BEACH_TOE,
                           "slope": BEACH_SLOPE, "crest": 0.3}]
    data["output"].update(snapshot_interval=1000.0, checkpoint_every=20000)
    return data


def beach_reflection(ds: xr.Dataset, sea: str) -> dict:
    t = ds["time"].values
    band = (0.9 / WAVE1.period, 1.1 / WAVE1.period) if sea == "regular" else IRREGULAR_BAND
    r = wg_reflection(ds, t >= BEACH_FROM[sea], band)
    return {"window": [BEACH_FROM[sea], float(t[-1])], "band": list(band), "Kr": r["Kr"],
            "Hm0_incident": r["Hm0_incident"],
            "table3_beach": 0.114 if sea == "regular" else 0.085}


def run(data: dict, name: str, threads: int | None) -> tuple[xr.Dataset, dict]:
    summary = run_to_end(validate_case(data), HERE / "runs" / name, threads)
    with xr.open_dataset(HERE / "runs" / name / "gauges.nc", decode_times=False) as ds:
        return ds.load(), summary


def first_harmonic(t, eta, window) -> float:
    sel = (t >= window[0]) & (t < window[1])
    amplitude, _ = harmonic_fit(t[sel], eta[sel], [1.0 / WAVE1.period])
    return float(amplitude[0])


def standing_windows(ds: xr.Dataset) -> list[dict]:
    t = ds["time"].values
    f1 = 1.0 / WAVE1.period
    rows = []
    for start in np.arange(WINDOW, t[-1] - WINDOW + 1e-9, WINDOW):
        window = (start, start + WINDOW)
        sel = (t >= window[0]) & (t < window[1])
        r = wg_reflection(ds, sel, (0.9 * f1, 1.1 * f1))
        row = {"window": [float(start), float(start + WINDOW)],
               "antinode": first_harmonic(t, ds["antinode_eta"].values, window),
               "node": first_harmonic(t, ds["node_eta"].values, window),
               "antinode_height": float(np.ptp(ds["antinode_eta"].values[sel])),
               "incident": r["Hm0_incident"] / (2 * np.sqrt(2)),
               "reflected": r["Hm0_reflected"] / (2 * np.sqrt(2))}
        if "wavemaker_dx" in ds:
            row["paddle_mean"] = float(ds["wavemaker_dx"].values[sel].mean())
        rows.append(row)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("kind", choices=["standing", "irregular", "beach"])
    ap.add_argument("dp", type=float)
    ap.add_argument("--tmax", type=float, default=None,
                    help="default: standing 70 s, irregular 120 s, beach 30 s")
    ap.add_argument("--tank", choices=["wall", "damping"], default="wall")
    ap.add_argument("--sea", choices=["regular", "irregular"], default="regular")
    ap.add_argument("--no-awas", action="store_true")
    ap.add_argument("--no-drift", action="store_true")
    ap.add_argument("--no-delay", action="store_true", help="AWAS uses eta_R at once (the seed)")
    ap.add_argument("--threads", type=int, default=None)
    a = ap.parse_args()
    drift = ("_nodrift" if a.no_drift else "") + ("_nodelay" if a.no_delay else "")
    if a.kind == "standing":
        tmax, awas = a.tmax or 70.0, not a.no_awas
        name = f"standing_dp{a.dp:g}_t{tmax:g}_" + ("awas" if awas else "no_awas") + drift
        data = standing_case(a.dp, tmax, awas, not a.no_drift, not a.no_delay)
    elif a.kind == "beach":
        tmax = a.tmax or 30.0
        name = f"beach_{a.sea}_dp{a.dp:g}_t{tmax:g}"
        data = beach_case(a.dp, tmax, a.sea)
    else:
        tmax = a.tmax or 120.0
        name = f"irregular_dp{a.dp:g}_t{tmax:g}_{a.tank}" + (drift if a.tank == "wall" else "")
        data = irregular_case(a.dp, tmax, a.tank, not a.no_drift, not a.no_delay)
    ds, summary = run(data, name, a.threads)
    out = {"name": name, "dp": a.dp, "H/dp": WAVE1.height / a.dp,
           "wall_seconds": summary["wall_seconds"], "steps": summary["steps"],
           "fluid_particles": summary["details"].get("fluid_particles")}
    if a.kind == "standing":
        out.update(incident_amplitude=WAVE1.height / 2, windows=standing_windows(ds))
    elif a.kind == "beach":
        out.update(beach_reflection(ds, a.sea))
    else:
        out.update(irregular_summary(ds))
    (HERE / "results").mkdir(exist_ok=True)
    (HERE / "results" / f"{name}.json").write_text(json.dumps(out, indent=1))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
