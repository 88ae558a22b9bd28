"""Active wave absorption (seed appendix D section 4.3; Altomare et al. 2017): the numbers of
README.md. Each run is a run directory under runs/ (resumed when killed, not rerun when done).

    python validation/awas/run.py standing DP [--tmax 70] [--no-awas] [--no-drift]
        [--filter dispersive|long_wave|long_wave_delayed] [--threads N]
    python validation/awas/run.py irregular DP [--tmax 120] [--tank wall|damping] [--no-drift]
        [--filter ...]
    python validation/awas/run.py dike DP [--tmax 40] [--filter ...]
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

dike: the small dike flume of the tests (d 0.3 m, a 1:2 dike at 2.2 m, crest at the still water
level) under a JONSWAP sea (Hm0 0.08 m, Tp 1.2 s, gamma 3.3, 64 components energy_stretched,
seed 1, order 2) from the absorbing piston: the surface at the AWAS gauge against its target
(standard deviation and the share of the variance in 1.2-2.5 Hz, where the long-wave laws
resonate), the incident sea by Mansard & Funke over WG1-3 (0.3-2.0 Hz) from 10 s, the paddle's
excursion and the overtopped volume.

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
from conftest import WAVE1, paper_wave_case, small_dike_case  # noqa: E402

TANK = 11.3          # [m]: 5 L / 2 (seed section 4.3.1)
ANTINODE, NODE = 9.04, 10.17  # [m]: L/2 and L/4 from the wall
WINDOW = 10.0        # [s]: five periods


def awas_settings(drift: bool, law: str) -> dict:
    return {"drift_correction": drift, "filter": law}


def standing_case(dp: float, tmax: float, awas: bool, drift: bool, law: str) -> dict:
    data = paper_wave_case(WAVE1, dp, tmax, length=TANK, damping_x0=0.0)
    data["title"] = f"AWAS standing wave, Wave #1, dp {dp}, awas {awas}"
    if awas:
        data["wavemaker"]["awas"] = awas_settings(drift, law)
    data["gauges"] += [{"name": "antinode", "kind": "elevation", "x": ANTINODE},
                       {"name": "node", "kind": "elevation", "x": NODE}]
    data["output"].update(snapshot_interval=1000.0, checkpoint_every=20000)
    return data


IRREGULAR_BAND = (0.25, 1.1)  # [Hz]
IRREGULAR_FROM = 20.0         # [s]: the sea and, in the wall tank, its reflection developed


def irregular_case(dp: float, tmax: float, tank: str, drift: bool, law: str) -> dict:
    wall = tank == "wall"
    data = paper_wave_case(WAVE1, dp, tmax, length=11.0 if wall else WAVE1.length,
                           damping_x0=0.0 if wall else WAVE1.damping_x0)
    data["title"] = f"AWAS irregular Wave #1, dp {dp}, {tank} tank"
    data["wavemaker"] = {"type": "irregular", "x": 0.0, "hm0": 0.15, "tp": 2.0, "gamma": 3.3,
                         "components": 64, "discretisation": "energy_stretched", "seed": 1,
                         "order": 2, "ramp_time": 2.0}
    if wall:
        data["wavemaker"]["awas"] = awas_settings(drift, law)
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


DIKE_SEA = {"type": "irregular", "x": 0.0, "hm0": 0.08, "tp": 1.2, "gamma": 3.3,
            "components": 64, "discretisation": "energy_stretched", "seed": 1, "order": 2,
            "ramp_time": 2.0}
DIKE_GAUGES = (0.6, 0.9, 1.35)  # [m]: the small dike case's WG1-3
DIKE_FROM, DIKE_BAND, DIKE_HIGH = 10.0, (0.3, 2.0), (1.2, 2.5)  # [s], [Hz], [Hz]


def dike_case(dp: float, tmax: float, law: str) -> dict:
    data = small_dike_case(tmax)
    data["title"] = f"AWAS small dike, irregular sea, dp {dp}, {law}"
    data["numerics"]["dp"] = dp
    data["wavemaker"] = {**DIKE_SEA, "awas": awas_settings(True, law)}
    data["domain"]["x_min"] = data["domain"]["bathymetry"][0][0] = -0.6  # room for the stroke
    data["domain"]["water_region"][0][0] = data["domain"]["water_region"][3][0] = -0.6
    data["output"].update(snapshot_interval=1000.0, checkpoint_every=20000)
    return data


def high_share(t, eta, band) -> float:
    """The share of eta's variance (after 2 s) in the band [Hz]."""
    sel = t >= 2.0
    x = eta[sel] - eta[sel].mean()
    power = np.abs(np.fft.rfft(x)) ** 2
    f = np.fft.rfftfreq(len(x), np.median(np.diff(t)))
    return float(power[(f >= band[0]) & (f <= band[1])].sum() / power[1:].sum())


def dike_summary(ds: xr.Dataset) -> dict:
    t = ds["time"].values
    records = np.array([ds[f"wg{i}_eta"].values[t >= DIKE_FROM] for i in (1, 2, 3)])
    r = reflection_analysis(records, np.array(DIKE_GAUGES), 1.0 / np.median(np.diff(t)), 0.3,
                            fmin=DIKE_BAND[0], fmax=DIKE_BAND[1]).attrs
    measured, target = ds["wavemaker_eta_sph"].values, ds["wavemaker_eta_target"].values
    e = ds["wavemaker_dx"].values
    return {"window": [DIKE_FROM, float(t[-1])], "Hm0_incident": r["Hm0_incident"],
            "Tm_10_incident": r["Tm_10_incident"], "Kr": r["Kr"],
            "awas_gauge_std": float(measured[t >= 2.0].std()),
            "target_std": float(target[t >= 2.0].std()),
            "awas_gauge_high_share": high_share(t, measured, DIKE_HIGH),
            "target_high_share": high_share(t, target, DIKE_HIGH),
            "paddle_largest_excursion": float(np.max(np.abs(e))),
            "paddle_mean": float(e[t >= 2.0].mean()),
            "overtopped_volume": float(ds["over_volume"].values[-1])}


BEACH_TOE, BEACH_SLOPE = 8.0, 10.0  # [m], cot(alpha)
BEACH_FROM = {"regular": 18.0, "irregular": 20.0}  # [s]


def beach_case(dp: float, tmax: float, sea: str) -> dict:
    data = paper_wave_case(WAVE1, dp, tmax, length=18.0, damping_x0=0.0)
    data["title"] = f"dissipative beach 1:{BEACH_SLOPE:g}, {sea} Wave #1, dp {dp}"
    if sea == "irregular":
        data["wavemaker"] = irregular_case(dp, tmax, "damping", False, "")["wavemaker"]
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
    ap.add_argument("kind", choices=["standing", "irregular", "dike", "beach"])
    ap.add_argument("dp", type=float)
    ap.add_argument("--tmax", type=float, default=None,
                    help="default: standing 70 s, irregular 120 s, dike 40 s, beach 30 s")
    ap.add_argument("--tank", choices=["wall", "damping"], default="wall")
    ap.add_argument("--sea", choices=["regular", "irregular"], default="regular")
    ap.add_argument("--no-awas", action="store_true")
    ap.add_argument("--no-drift", action="store_true")
    ap.add_argument("--filter", default="dispersive",
                    choices=["dispersive", "long_wave", "long_wave_delayed"],
                    help="the AWAS law (wavemaker.awas.filter)")
    ap.add_argument("--threads", type=int, default=None)
    a = ap.parse_args()
    variant = ("_nodrift" if a.no_drift else "") + f"_{a.filter}"
    if a.kind == "standing":
        tmax, awas = a.tmax or 70.0, not a.no_awas
        name = f"standing_dp{a.dp:g}_t{tmax:g}_" + ("awas" + variant if awas else "no_awas")
        data = standing_case(a.dp, tmax, awas, not a.no_drift, a.filter)
    elif a.kind == "beach":
        tmax = a.tmax or 30.0
        name = f"beach_{a.sea}_dp{a.dp:g}_t{tmax:g}"
        data = beach_case(a.dp, tmax, a.sea)
    elif a.kind == "dike":
        tmax = a.tmax or 40.0
        name = f"dike_dp{a.dp:g}_t{tmax:g}_{a.filter}"
        data = dike_case(a.dp, tmax, a.filter)
    else:
        tmax = a.tmax or 120.0
        name = f"irregular_dp{a.dp:g}_t{tmax:g}_{a.tank}" + (variant if a.tank == "wall" else "")
        data = irregular_case(a.dp, tmax, a.tank, not a.no_drift, a.filter)
    ds, summary = run(data, name, a.threads)
    height = DIKE_SEA["hm0"] if a.kind == "dike" else WAVE1.height
    out = {"name": name, "dp": a.dp, "H/dp": height / a.dp,
           "wall_seconds": summary["wall_seconds"], "steps": summary["steps"],
           "fluid_particles": summary["details"].get("fluid_particles")}
    if a.kind == "standing":
        out.update(incident_amplitude=WAVE1.height / 2, windows=standing_windows(ds))
    elif a.kind == "beach":
        out.update(beach_reflection(ds, a.sea))
    elif a.kind == "dike":
        out.update(dike_summary(ds))
    else:
        out.update(irregular_summary(ds))
    (HERE / "results").mkdir(exist_ok=True)
    (HERE / "results" / f"{name}.json").write_text(json.dumps(out, indent=1))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
