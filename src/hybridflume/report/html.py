"""`hybridflume report RUN_DIR`: one self-contained HTML page (figures embedded as PNG data, no
network needed) with the case, its signals, gauges against theory, spectra, reflection, Taylor
diagram, forces, overtopping, run-up, particle snapshots and the run's cost.

The page checks itself when it loads: every figure must have decoded, else it logs an error to
the console; `data-figures-loaded` on <body> counts the figures that did (the report test reads
it through headless Chromium).
"""

from __future__ import annotations

import base64
import html
import io
import json
import re
from pathlib import Path

import matplotlib.pyplot as plt
import xarray as xr

from ..analysis.run_analysis import analyse_run
from ..case.setup import load_run_setup
from ..io.rundir import (
    GAUGES,
    HYBRID_SPH,
    HYBRID_WAVE_MODEL,
    SERIES,
    SUMMARY,
    load_run_case,
    results_dir,
)
from ..io.vtk import read_vtp
from ..sph.wavemaker import make_paddle
from . import figures

SNAPSHOTS_SHOWN = 3
_CHECK = """<script>
window.addEventListener("load", function () {
  var images = document.images, ok = 0;
  for (var i = 0; i < images.length; i++) {
    if (images[i].complete && images[i].naturalWidth > 0) ok++;
    else console.error("figure failed to load: " + images[i].alt);
  }
  document.body.setAttribute("data-figures-loaded", ok + "/" + images.length);
});
</script>"""
_STYLE = """<style>
body { font-family: sans-serif; max-width: 1100px; margin: 1em auto; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 2px 8px; text-align: right; }
th { background: #eee; } td:first-child { text-align: left; }
img { max-width: 100%; } h2 { border-bottom: 1px solid #aaa; margin-top: 1.5em; }
</style>"""


def _png(fig) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90, bbox_inches="tight")
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def html_page(title: str, parts: list[str]) -> str:
    """A self-contained page of the parts, checking its figures when it loads."""
    return ("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>"
            f"{html.escape(title)}</title>{_STYLE}</head><body>" + "\n".join(parts) + _CHECK
            + "</body></html>\n")


def image(fig, alt: str) -> str:
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{_png(fig)}">'


def html_table(rows: list[list], header: list[str]) -> str:
    def cell(v):
        if isinstance(v, float):
            return f"{v:.4g}"
        return html.escape(str(v))

    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{cell(v)}</td>" for v in r) + "</tr>" for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def snapshot_list(run_dir: Path) -> list[tuple[float, Path]]:
    """(time, path) of the run's snapshots, from its .pvd series."""
    pvd = run_dir / SERIES
    if not pvd.exists():
        return []
    entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd.read_text())
    return [(float(t), run_dir / f) for t, f in entries if (run_dir / f).exists()]


def write_report(run_dir: str | Path, out: str | Path | None = None) -> Path:
    """Write the report of the run in run_dir (default RUN_DIR/report.html); returns its path.
    Of a hybrid run: both models' gauges on one figure with the joint, then its SPH part."""
    top, run_dir = Path(run_dir), results_dir(run_dir)
    case = load_run_case(run_dir)
    setup = load_run_setup(run_dir, case)
    result = analyse_run(run_dir)
    s = result.summary
    with xr.open_dataset(run_dir / GAUGES, decode_times=False) as ds:
        gauges = ds.load()
    t_end = float(gauges["time"].values[-1])
    parts = [f"<h1>{html.escape(case.title)}</h1>",
             f"<p>run directory <code>{html.escape(str(run_dir.resolve()))}</code>, solver "
             f"{case.solver}, simulated {t_end:.3f} s of {case.numerics.tmax:g} s; analysis "
             f"window {s['window'][0]:.2f} .. {s['window'][1]:.2f} s.</p>"]
    if run_dir != top:
        parts[0] = f"<h1>{html.escape(load_run_case(top).title)}</h1>"
        parts.append(_hybrid_section(top))

    parts.append("<h2>Case</h2>" + _case_table(case, setup)
                 + image(figures.geometry_sketch(case, setup), "geometry"))
    bodies = figures.moving_bodies(gauges)
    if bodies:
        w = case.wavemaker
        open_loop = make_paddle(case, setup) if w is not None and w.absorption else None
        parts.append("<h2>Moving bodies</h2>" + image(
            figures.body_motion(gauges, bodies, open_loop), "body motion"))
    if s.get("elevation"):
        parts.append("<h2>Waves at the gauges</h2>" + image(figures.gauge_series(
            case, gauges, tuple(s["window"]), figures.theory(case, setup)), "gauge series"))
        parts.append(_waves_table(s["elevation"]) + image(figures.spectra(result.spectra, case),
                                                         "spectra"))
    for key, heading in (("reflection", "Reflection"), ("taylor_vs_stokes2", "Taylor statistics")):
        if isinstance(s.get(key), str):  # why it was not computed
            parts.append(f"<h2>{heading}</h2><p>{html.escape(s[key])}</p>")
    if isinstance(s.get("reflection"), dict):
        r = s["reflection"]
        parts.append(f"<h2>Reflection</h2><p>{r['method']} over "
                     f"{html.escape(', '.join(r['gauges']))}: "
                     f"Kr = {r['Kr']:.3f}, incident Hm0 = {r['Hm0_incident']:.4f} m, "
                     f"Tm-1,0 = {r['Tm_10_incident']:.3f} s.</p>"
                     + image(figures.reflection(result.tables["reflection"], r), "reflection"))
    if isinstance(s.get("taylor_vs_stokes2"), dict) and s["taylor_vs_stokes2"]:
        rows = s["taylor_vs_stokes2"]
        parts.append("<h2>Taylor statistics</h2>" + html_table(
            [[k, v["correlation"], v["normalised_std"], v["normalised_crmsd"]]
             for k, v in rows.items()], ["series", "R", "std_n", "E'_n"])
            + image(figures.taylor_diagram(rows), "Taylor diagram"))
    if s.get("forces"):
        parts.append("<h2>Forces</h2>" + html_table(
            [[k, v["threshold"], v["events"], v["max"], v["F1/10"] or "-",
              v["max_impulse"] or "-"] for k, v in s["forces"].items()],
            ["gauge", "threshold [N/m]", "events", "max [N/m]", "F1/10 [N/m]",
             "max impulse [N s/m]"]) + image(figures.forces(case, gauges, s["forces"]),
                                            "forces"))
    if s.get("overtopping"):
        parts.append("<h2>Overtopping</h2>" + _overtopping_table(s["overtopping"])
                     + image(figures.gauge_kind_series(case, gauges, "overtopping", "volume",
                                                      "volume [l/m]", "overtopped volume", 1e3),
                            "overtopping"))
    runups = {k: v for k, v in (s.get("runup") or {}).items() if v is not None}
    if runups:
        parts.append("<h2>Run-up</h2>" + _runup_table(runups)
                     + image(figures.gauge_kind_series(case, gauges, "runup", "level",
                                                      "above still water [m]",
                                                      "run-up waterline"), "run-up"))
    snaps = snapshot_list(run_dir)
    if snaps:
        chosen = snaps[-1:] if len(snaps) < 2 else [
            snaps[i * (len(snaps) - 1) // (SNAPSHOTS_SHOWN - 1)] for i in range(SNAPSHOTS_SHOWN)]
        parts.append("<h2>Particle snapshots</h2>")
        for t, path in chosen[1:] or chosen:
            particles = read_vtp(path)
            parts += [image(figures.snapshot(particles, t, "velocity", case),
                           f"snapshot {t:.2f} s velocity"),
                      image(figures.snapshot(particles, t, "pressure", case),
                           f"snapshot {t:.2f} s pressure")]
    if "run_cost" in s:
        c = s["run_cost"]
        details = c.get("details", {})
        parts.append("<h2>Run cost</h2>" + html_table(
            [[c["solver"], c["work_units"], c["steps"], c["wall_seconds"],
              c["ns_per_unit_step"], json.dumps(details)]],
            ["solver", "particles or cell-layers", "steps", "wall [s]", "ns per unit-step",
             "details"]))
    out = Path(out) if out is not None else top / "report.html"
    out.write_text(html_page(f"{case.title} - hybridflume report", parts))
    return out


def _hybrid_section(top: Path) -> str:
    """The joint of a hybrid run: where the models meet, their gauges on one figure, the cost
    of each part."""
    hybrid = load_run_case(top)
    runs = {}
    for name in (HYBRID_WAVE_MODEL, HYBRID_SPH):
        if (top / name / GAUGES).exists():
            with xr.open_dataset(top / name / GAUGES, decode_times=False) as ds:
                runs[name] = (load_run_case(top / name), ds.load())
    c = hybrid.coupling
    text = (f"<h2>Hybrid: wave model and SPH</h2><p>{c.method} coupling at x = {c.x:g} m, "
            f"driven by {html.escape(c.source)}; the wave model runs with an absorbing end "
            "beyond the zone (incident waves), SPH from behind the zone to the structure. "
            "Gauges in both domains show the joint.</p>")
    cost = top / SUMMARY
    if cost.exists():
        d = json.loads(cost.read_text())["details"]
        w = d.get("wave_model") or {}
        rows = [["wave model", w.get("work_units", "-"), w.get("steps", "-"),
                 w.get("wall_seconds", "-")],
                ["SPH", "-", d["sph"]["steps"], d["sph"]["wall_seconds"]]]
        text += html_table(rows, ["part", "cell-layers", "steps", "wall [s]"])
    return text + image(figures.joint_gauges(hybrid, runs), "both models' gauges")


def _case_table(case, setup) -> str:
    n = case.numerics
    rows = [["solver", case.solver], ["tmax [s]", n.tmax], ["g [m/s2]", setup.g]]
    if setup.dp is not None:
        rows += [["dp [m]", setup.dp], ["h [m]", setup.h], ["c0 [m/s]", setup.c0],
                 ["coefsound", n.coefsound],
                 ["viscosity", f"{n.viscotype} {n.visco:g}"],
                 ["density diffusion", f"{n.densitydt} {n.densitydt_value:g}"]]
    if case.wavemaker is not None:
        w = case.wavemaker
        wave = (f"H = {w.height} m, T = {w.period} s" if w.type == "regular" else
                f"Hm0 = {w.hm0} m, Tp = {w.tp} s, gamma = {w.gamma}, N = {w.components}, "
                f"{w.discretisation}, seed {w.seed}" if w.type == "irregular" else w.type)
        rows.append(["wavemaker", f"{w.type} at x = {w.x} m, order {w.order}: {wave}"])
    for i, sg in enumerate(case.source_generation):
        target = sg.source if sg.source is not None else (
            f"{sg.type}: H = {sg.height} m, T = {sg.period} s, order {sg.order}"
            if sg.type != "irregular" else
            f"irregular: Hm0 = {sg.hm0} m, Tp = {sg.tp} s, gamma = {sg.gamma}, order {sg.order}")
        weight = f"tanh({sg.alpha:g}, {sg.beta:g})" if sg.weighting == "tanh" else sg.weighting
        rows.append([f"source zone {i}", f"x = {sg.x} m, width {sg.width or 'L'}, {weight}, "
                     f"coefdt {sg.coefdt:g}: {target}"])
    rows += [[f"structure {st.name}", st.kind] for st in case.structures]
    return html_table(rows, ["", "value"])


def _waves_table(rows: dict) -> str:
    keys = [("x", "x [m]"), ("spectral_hm0", "Hm0 [m]"), ("spectral_tp_smoothed", "Tp [s]"),
            ("spectral_tm_10", "Tm-1,0 [s]"), ("spectral_tm02", "Tm02 [s]"),
            ("zero_crossing_h1_3", "H1/3 [m]"), ("zero_crossing_hmax", "Hmax [m]"),
            ("zero_crossing_count", "waves")]
    return html_table([[name] + [r.get(k, "-") for k, _ in keys] for name, r in rows.items()],
                  ["gauge"] + [h for _, h in keys])


def _eurotop_basis(e: dict, more: str = "") -> str:
    """What an EurOtop prediction was made from: formula, Hm0, Tm-1,0 (and `more`), its note."""
    return (f"{e['formula']}, Hm0 = {e['hm0']:.3f} m, Tm-1,0 = {e['tm_10']:.2f} s{more}. "
            f"{e['note']}")


def _overtopping_table(rows: dict) -> str:
    out = []
    for name, r in rows.items():
        e = r["eurotop"]
        eurotop = "-" if e is None else (
            f"{e['q_l_per_s_per_m']:.4g} ({e['band_90_l_per_s_per_m'][0]:.3g} .. "
            f"{e['band_90_l_per_s_per_m'][1]:.3g}); "
            + _eurotop_basis(e, f", Rc = {e['rc']:.3f} m"))
        out.append([name, r["mean_q_l_per_s_per_m"], r["events"], r["max_volume_l_per_m"],
                    eurotop])
    return html_table(out, ["gauge", "q [l/s/m]", "events", "Vmax [l/m]",
                        "EurOtop q [l/s/m] (90 % band)"])


def _runup_table(rows: dict) -> str:
    out = []
    for name, r in rows.items():
        e = r["eurotop"]
        eurotop = "-" if e is None else f"{e['ru2_m']:.4f}; " + _eurotop_basis(e)
        out.append([name, r["max_m"], r["ru2_m"] if r["ru2_m"] is not None else "-",
                    r["events"], eurotop])
    return html_table(out, ["gauge", "max [m]", "Ru2% [m]", "run-ups", "EurOtop Ru2% [m]"])
