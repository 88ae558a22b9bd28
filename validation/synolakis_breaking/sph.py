"""Breaking solitary wave run-up on a 1:19.85 beach in SPH (Synolakis 1987, NTHMP benchmark 4):
H/d = 0.3 from Goring's piston, against the laboratory run-up and surface profiles.

    python validation/synolakis_breaking/sph.py D_OVER_DP [key=value ...]   # [numerics] overrides

Depth d = 0.2 m (the laboratory's 13-21 cm for its H/d = 0.27-0.33 runs); the piston at x = 0
makes the wave (`waves.solitary`, stroke sqrt(16 H d / 3)), the beach's toe is 15 d from it and
the slope rises to 0.75 d above still water, dry. SPH at a fixed d/dp is the same flow at any d
(the artificial viscosity alpha h c0 scales with dp sqrt(d)), so d only sets the units.

Printed: the solitary wave's height at gauges over the flat bed (what reaches the beach, against
the target 0.3 d); the maximum of the run-up gauge (`sph.gauges`, the waterline on the slope)
as R/d against the laboratory's: the mean of its runs with H/d within 0.03 of 0.3 and a power
law fitted to its breaking runs (H/d 0.2-0.45) read at the height that reached the toe; and the
surface along the beach at t* = t sqrt(g/d) = 15, 20, 25, 30 against the laboratory profiles,
with t* = 0 when the crest passes arccosh(sqrt 20) / gamma before the toe (the benchmark's
start, as `run.py` for the wave model). Runs go into runs/ here and continue when the same
command is run again.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "wave1"))
from run import overrides_from, run_name, run_resumable  # noqa: E402

from hybridflume.case.schema import validate_case  # noqa: E402
from hybridflume.waves.solitary import SolitaryPaddle  # noqa: E402

DATA = HERE.parents[0] / "data" / "synolakis" / "nthmp_lab"
COT_BETA, D, HD, G = 19.85, 0.2, 0.3, 9.81
X_TOE = 15 * D  # [m] from the piston's rest position
X_SHORE = X_TOE + COT_BETA * D
BEACH_TOP = 0.75 * D  # [m] above still water, beyond the highest laboratory run-up (0.64 d)
FLAT_GAUGES = (1.0, 1.5, 2.0, 2.5)  # [m], over the flat bed
PROFILE_TIMES = (15, 20, 25, 30)
RELEASE = np.arccosh(np.sqrt(20.0)) / np.sqrt(3 * HD / 4) * D  # [m] before the toe, at t* = 0
T_STAR_MAX = 70.0  # through the maximum run-up into the backwash


def case(d_over_dp: float, **numerics) -> dict:
    dp = D / d_over_dp
    x_end = X_SHORE + BEACH_TOP * COT_BETA
    profile_x = np.arange(X_TOE - 1.0, X_SHORE + 3.5 * D, 0.25 * D)
    gauges = [{"name": f"wg{x:g}", "kind": "elevation", "x": x} for x in FLAT_GAUGES]
    gauges += [{"name": "release", "kind": "elevation", "x": X_TOE - RELEASE}]
    gauges += [{"name": f"p{i}", "kind": "elevation", "x": float(x)}
               for i, x in enumerate(profile_x)]
    gauges += [{"name": "runup", "kind": "runup", "x": X_TOE, "x_end": x_end - dp}]
    # The crest leaves the paddle's mid-stroke at half its duration, reaches the release
    # point at the solitary wave's celerity, then runs to t* = T_STAR_MAX.
    paddle = SolitaryPaddle(HD * D, D)
    tmax = (0.5 * paddle.duration + (X_TOE - RELEASE - 0.5 * paddle.stroke) / paddle.celerity
            + T_STAR_MAX / np.sqrt(G / D))
    return {
        "title": f"Synolakis breaking solitary wave, d/dp = {d_over_dp:g}",
        "numerics": {"dp": dp, "tmax": round(float(tmax), 2), **numerics},
        "output": {"gauge_interval": 0.01, "snapshot_interval": 0.5},
        "domain": {"bathymetry": [[-0.2, -D], [X_TOE, -D], [x_end, BEACH_TOP]], "x_min": -0.2,
                   "x_max": x_end, "z_top": BEACH_TOP + D},
        "wavemaker": {"type": "solitary", "x": 0.0, "height": HD * D},
        "gauges": gauges,
    }


def lab_runup() -> tuple[float, int, np.ndarray]:
    """The laboratory's R/d: the mean over its runs with H/d within 0.03 of HD, their count,
    and the power law (log a, b) of R/d = a (H/d)^b over its breaking runs with H/d 0.2-0.45."""
    lab = np.loadtxt(DATA / "Lab_runup.txt", comments="#")
    near = np.abs(lab[:, 0] - HD) <= 0.03
    fit = (lab[:, 0] >= 0.2) & (lab[:, 0] <= 0.45)
    b, log_a = np.polyfit(np.log(lab[fit, 0]), np.log(lab[fit, 1]), 1)
    scatter = np.std(np.log(lab[fit, 1]) - (log_a + b * np.log(lab[fit, 0])))
    print(f"laboratory: R/d = {np.exp(log_a):.3f} (H/d)^{b:.3f} over {fit.sum()} breaking runs "
          f"(H/d 0.2-0.45, scatter {100 * scatter:.1f} %)")
    return float(lab[near, 1].mean()), int(near.sum()), np.array([log_a, b])


def report(data: dict, t: np.ndarray, series: dict[str, np.ndarray]) -> None:
    mean_r, n_near, law = lab_runup()
    heights = {x: np.nanmax(series[f"wg{x:g}_eta"]) / D for x in FLAT_GAUGES}
    print("solitary wave H/d over the flat bed (target 0.3): "
          + ", ".join(f"{h:.3f} at {x:g} m" for x, h in heights.items()))
    runup = series["runup_level"]
    i = int(np.nanargmax(runup))
    r = runup[i] / D
    t0 = t[int(np.nanargmax(series["release_eta"]))]
    at_toe = heights[FLAT_GAUGES[-1]]
    law_r = float(np.exp(law[0]) * at_toe ** law[1])
    print(f"run-up R/d = {r:.3f} at t* = {(t[i] - t0) * np.sqrt(G / D):.1f}; laboratory "
          f"{mean_r:.3f} (mean of {n_near} runs with H/d within 0.03 of {HD}) -> "
          f"{100 * (r / mean_r - 1):+.1f} %; the law at the H/d that reached the toe "
          f"({at_toe:.3f}): {law_r:.3f} -> {100 * (r / law_r - 1):+.1f} %")
    xs = np.array([g["x"] for g in data["gauges"] if g["name"].startswith("p")])
    names = [g["name"] for g in data["gauges"] if g["name"].startswith("p")]
    for ts in PROFILE_TIMES:
        when = t0 + ts / np.sqrt(G / D)
        eta = np.array([np.interp(when, t, series[f"{n}_eta"]) for n in names]) / D
        lab = np.loadtxt(DATA / f"Case0_3.t={ts}")
        model = np.interp(X_SHORE - lab[:, 0] * D, xs, eta, left=np.nan, right=np.nan)
        i_lab, i_model = np.argmax(lab[:, 1]), np.nanargmax(eta)
        rms = np.sqrt(np.nanmean((model - lab[:, 1]) ** 2))
        print(f"  t* = {ts}: crest {eta[i_model]:.3f} at x/d = "
              f"{(X_SHORE - xs[i_model]) / D:.2f} (lab {lab[i_lab, 1]:.3f} at "
              f"{lab[i_lab, 0]:.2f}), rms difference {rms:.3f} (wet gauges; eta/d)")


def main(d_over_dp: float, **numerics) -> None:
    data = case(d_over_dp, **numerics)
    run_dir = HERE / "runs" / run_name(f"sph_d_over_dp{d_over_dp:g}", numerics)
    t, series, wall = run_resumable(validate_case(data), run_dir)
    print(f"{data['title']} ({run_dir.name}), {wall:.0f} s wall")
    report(data, t, series)


if __name__ == "__main__":
    main(float(sys.argv[1]), **overrides_from(sys.argv[2:]))
