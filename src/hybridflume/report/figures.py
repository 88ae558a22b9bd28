"""The report's figures, each a function of the run (case, gauges, analysis) returning a
matplotlib Figure; like seed appendix D: time series against theory (figs. 6-9), spectra,
reflection, Taylor diagram (fig. 16), and particle snapshots coloured by velocity and by pressure
(figs. 10, 14, 21, 22)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from ..case.geometry import structure_polygon  # noqa: E402
from ..case.schema import Case  # noqa: E402
from ..case.setup import Setup  # noqa: E402
from ..sph.damping import damping_zones  # noqa: E402
from ..sph.motion import RECORDED  # noqa: E402
from ..sph.source_generation import (  # noqa: E402
    generated_target,
    source_damping,
    weighting,
    zone_width,
)
from ..waves.spectra import Spectrum  # noqa: E402

WIDTH = 10.0


def geometry_sketch(case: Case, setup: Setup):
    """The flume: bed, structures, piston, source zones with their weighting C(x), damping
    zones, still water level and gauges."""
    fig, ax = plt.subplots(figsize=(WIDTH, 3.0))
    d = case.domain
    bed_z = setup.bed
    x = np.linspace(d.x_min, d.x_max, 400)
    low = min(setup.bed_z) - 0.1 * case.max_depth()
    ax.fill_between(x, low, bed_z(x), color="0.55", label="bed")
    water = ax.fill_between(x, bed_z(x), d.still_water_level,
                            where=bed_z(x) < d.still_water_level, color="tab:blue", alpha=0.25,
                            label="still water" if d.water_region is None else "initial water")
    if d.water_region is not None:
        # The water stands only inside water_region (below the still level, above the bed).
        water.set_clip_path(Polygon(np.asarray(d.water_region), transform=ax.transData))
    for s in case.structures:
        poly = structure_polygon(s, bed_z)
        ax.fill(poly[:, 0], np.maximum(poly[:, 1], low), color="0.35")
        ax.text(poly[:, 0].mean(), s.top(), s.name, ha="center", va="bottom", fontsize=8)
    if setup.piston_x is not None:
        xf = setup.piston_x
        ax.axvspan(xf - 0.02 * (d.x_max - d.x_min), xf, color="tab:red", alpha=0.7,
                   label="piston")
    damping = source_damping(case, setup) + damping_zones(case, setup) \
        if case.solver == "sph" else []
    for x0, x1, *_ in damping:
        ax.axvspan(min(x0, x1), max(x0, x1), color="tab:orange", alpha=0.2,
                   label="damping zone")
    for sg in case.source_generation:
        half = zone_width(sg, setup) / 2
        xs = np.linspace(sg.x - half, sg.x + half, 201)
        c = weighting(sg, (xs - sg.x) / half)
        ax.axvspan(sg.x - half, sg.x + half, color="tab:green", alpha=0.12,
                   label="source zone")
        # C(x) drawn over the water column: 0 at the bed, 1 at the still water level.
        base = bed_z(xs)
        ax.plot(xs, base + c * (d.still_water_level - base), color="tab:green", lw=1.2,
                label=f"weighting C(x) ({sg.weighting})")
    for g in case.gauges:
        if g.x is not None:
            ax.axvline(g.x, color="k", lw=0.6, ls=":")
            ax.text(g.x, d.still_water_level + 0.02, g.name, rotation=90, fontsize=7,
                    va="bottom")
    ax.set(xlabel="x [m]", ylabel="z [m]", xlim=(d.x_min, d.x_max), title="geometry")
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles, strict=True))
    ax.legend(unique.values(), unique.keys(), fontsize=7, loc="lower right")
    return fig


def moving_bodies(gauges: xr.Dataset) -> list[str]:
    """Names of the bodies whose motion the run recorded (`sph.motion.BodyMover`)."""
    return [str(gauges[v].attrs["body"]) for v in gauges.data_vars
            if "body" in gauges[v].attrs and v.endswith(f"_{RECORDED[0][0]}")]


def body_motion(gauges: xr.Dataset, names: list[str], paddle=None):
    """The recorded displacement and velocity of each moving body: what moved, not what was
    prescribed (a body steered in the loop differs from any signal rebuilt afterwards); for a
    paddle in closed loop also its open-loop signal (`paddle`), the surface it measured and its
    corrections."""
    loops = [n for n in names if f"{n}_u_r" in gauges]
    fig, axes = plt.subplots(2 + 2 * bool(loops), 1, figsize=(WIDTH, 4.0 + 4.0 * bool(loops)),
                             sharex=True)
    t = gauges["time"].values
    for name in loops:
        # Seed appendix D Fig. 19: the paddle as it moved against its open-loop signal, and
        # what the loop measured and corrected.
        if paddle is not None:
            axes[0].plot(t, paddle.displacement(t), lw=0.8, ls="--", color="k",
                         label=f"{name} signal without AWAS")
        axes[2].plot(t, gauges[f"{name}_eta_target"].values, lw=0.8, ls="--", color="k",
                     label="eta target at the AWAS gauge")
        axes[2].plot(t, gauges[f"{name}_eta_sph"].values, lw=1, label="eta measured (eta_SPH)")
        axes[3].plot(t, gauges[f"{name}_u_r"].values, lw=1, label="U_R (absorption)")
        axes[3].plot(t, gauges[f"{name}_u_drift"].values, lw=1, label="drift correction")
        axes[2].set(ylabel="eta [m]", title="active absorption (AWAS)")
        axes[3].set(ylabel="velocity [m/s]")
    for name in names:
        axes[0].plot(t, gauges[f"{name}_dx"].values, lw=1, label=f"{name} dx")
        axes[1].plot(t, gauges[f"{name}_u"].values, lw=1, label=f"{name} u")
        if np.any(gauges[f"{name}_dz"].values != 0):
            axes[0].plot(t, gauges[f"{name}_dz"].values, lw=1, label=f"{name} dz")
            axes[1].plot(t, gauges[f"{name}_w"].values, lw=1, label=f"{name} w")
    axes[0].set(ylabel="displacement [m]", title="recorded body motion")
    axes[1].set(ylabel="velocity [m/s]")
    axes[-1].set_xlabel("t [s]")
    for ax in axes:
        ax.legend(fontsize=7, loc="upper left")
        ax.grid(alpha=0.3)
    return fig


def theory(case: Case, setup: Setup):
    """(eta(x, t), label) of the target wave of the wavemaker (`sph.wavemaker`) or of the
    first source zone with a theory target (`sph.source_generation`), or None."""
    w, target = case.generator, generated_target(case, setup)
    if target is None:
        return None
    if w.type == "stream_function":
        return target.eta, f"stream function (N = {w.stream_order})"
    if w.type == "series":
        return target.eta, "linear wave of the paddle's path"
    label = "Stokes 2nd order" if w.type == "regular" else \
        "linear components" + (" + bound long wave" if w.order == 2 else "")
    return target.eta, label


def gauge_series(case: Case, gauges: xr.Dataset, window: tuple[float, float], target=None):
    """Elevation gauges, with the target wave of :func:`theory` where there is one."""
    names = [g for g in case.gauges if g.kind == "elevation" and f"{g.name}_eta" in gauges]
    fig, axes = plt.subplots(len(names), 1, figsize=(WIDTH, 1.8 * len(names) + 0.6),
                             sharex=True, squeeze=False)
    t = gauges["time"].values
    for ax, g in zip(axes[:, 0], names, strict=True):
        ax.plot(t, gauges[f"{g.name}_eta"].values, lw=1, label="SPH" if case.solver == "sph"
                else "wave model")
        if target is not None:
            ax.plot(t, target[0](g.x, t), lw=0.8, ls="--", color="k", label=target[1])
        ax.axvspan(*window, color="tab:green", alpha=0.07)
        ax.set_ylabel(f"{g.name} eta [m]")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper left")
    axes[-1, 0].set_xlabel("t [s] (shaded: analysis window)")
    return fig


def joint_gauges(hybrid: Case, runs: dict):
    """A hybrid run's elevation gauges from both models (runs: part name -> (case, gauges)),
    over the flume's profile with both domains and the coupling point marked."""
    names = sorted({g.name for case, ds in runs.values() for g in case.gauges
                    if g.kind == "elevation" and f"{g.name}_eta" in ds},
                   key=lambda n: next(g.x for g in hybrid.gauges if g.name == n))
    fig, axes = plt.subplots(len(names) + 1, 1, figsize=(WIDTH, 1.6 * len(names) + 2.4),
                             squeeze=False)
    ax = axes[0, 0]
    d = hybrid.domain
    bx, bz = np.asarray(hybrid.domain.bathymetry, dtype=float).T
    x = np.linspace(d.x_min, d.x_max, 600)
    ax.fill_between(x, min(bz) - 0.05, np.interp(x, bx, bz), color="0.55")
    ax.axhline(d.still_water_level, color="tab:blue", lw=0.8)
    styles = {"wave_model": ("wave model", "tab:green"), "sph": ("SPH", "tab:purple")}
    for part, (case, _) in runs.items():
        label, color = styles[part]
        ax.axvspan(case.domain.x_min, case.domain.x_max, color=color, alpha=0.12, label=label)
    if "sph" in runs:
        for zone in runs["sph"][0].source_generation:
            ax.axvspan(zone.x - zone.width / 2, zone.x + zone.width / 2, fill=False,
                       hatch="//", edgecolor="k", lw=0, label="source zone")
    ax.axvline(hybrid.coupling.x, color="k", ls="--", lw=1, label="coupling point")
    for g in hybrid.gauges:
        if g.name in names:
            ax.axvline(g.x, color="tab:red", lw=0.6)
            ax.text(g.x, d.still_water_level, g.name, fontsize=7, rotation=90, va="bottom")
    ax.set(xlim=(d.x_min, d.x_max), ylabel="z [m]", xlabel="x [m]")
    ax.legend(fontsize=7, loc="lower left")
    for ax, name in zip(axes[1:, 0], names, strict=True):
        for part, (_, ds) in runs.items():
            if f"{name}_eta" in ds:
                label, color = styles[part]
                ax.plot(ds["time"].values, ds[f"{name}_eta"].values, lw=0.9, color=color,
                        label=label)
        ax.set_ylabel(f"{name} eta [m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    axes[-1, 0].set_xlabel("t [s]")
    fig.tight_layout()
    return fig


def spectra(spectra_ds: xr.Dataset, case: Case):
    """The gauges' spectra, with the target spectrum of an irregular generator."""
    fig, ax = plt.subplots(figsize=(WIDTH, 3.0))
    finite = [n for n in spectra_ds.data_vars if np.isfinite(spectra_ds[n].values).any()
              and np.nanmax(spectra_ds[n].values) > 0]
    if not finite:
        ax.text(0.5, 0.5, "no wave spectrum: the elevation records hold no waves in the "
                "analysis window (still water, or too short a record)", ha="center",
                va="center", transform=ax.transAxes)
        ax.set_axis_off()
        return fig
    for name in finite:
        ax.plot(spectra_ds["f"], spectra_ds[name], label=name)
    w = case.generator
    if w is not None and w.type == "irregular":
        f = spectra_ds["f"].values
        ax.plot(f, Spectrum(w.hm0, w.tp, gamma=w.gamma).density(f), "k--", lw=0.8,
                label=f"target (Hm0 = {w.hm0:g} m, Tp = {w.tp:g} s, gamma = {w.gamma:g})")
    ax.set(xlabel="f [Hz]", ylabel="S [m^2/Hz]", title="variance density spectra")
    ax.set_xlim(0, float(spectra_ds["f"].max()) / 4)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return fig


def reflection(ds: xr.Dataset, attrs: dict):
    fig, ax = plt.subplots(figsize=(WIDTH, 3.0))
    ax.plot(ds["f"], ds["S_incident"], label="incident")
    ax.plot(ds["f"], ds["S_reflected"], label="reflected")
    ax.set(xlabel="f [Hz]", ylabel="S [m^2/Hz]",
           title=f"reflection ({attrs['method']}): Kr = {attrs['Kr']:.3f}")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return fig


def taylor_diagram(rows: dict):
    """Taylor (2001): radius = normalised std, angle = arccos(correlation); the reference
    sits at (1, 0) and the distance to it is the normalised centred RMS difference."""
    fig = plt.figure(figsize=(5.0, 4.2))
    ax = fig.add_subplot(projection="polar")
    ax.set_thetamin(0)
    ax.set_thetamax(90)
    for name, r in rows.items():
        ax.plot(np.arccos(np.clip(r["correlation"], -1, 1)), r["normalised_std"], "o",
                label=name)
    ax.plot(0, 1, "k*", ms=12, label="theory")
    theta = np.linspace(0, np.pi / 2, 100)
    for e in (0.25, 0.5):   # centred RMS contours around the reference
        rr = np.linspace(0, 1.5, 300)
        th, rad = np.meshgrid(theta, rr)
        dist = np.sqrt(1 + rad**2 - 2 * rad * np.cos(th))
        ax.contour(th, rad, dist, levels=[e], colors="0.6", linewidths=0.6)
    ax.set_rmax(1.5)
    ax.set_title("Taylor diagram against Stokes 2nd order", fontsize=9)
    ax.legend(fontsize=6, loc="upper right", bbox_to_anchor=(1.35, 1.05))
    return fig


def forces(case: Case, gauges: xr.Dataset, summary: dict):
    names = [g.name for g in case.gauges if g.kind == "force"]
    fig, axes = plt.subplots(len(names), 1, figsize=(WIDTH, 2.2 * len(names) + 0.5),
                             squeeze=False)
    t = gauges["time"].values
    for ax, name in zip(axes[:, 0], names, strict=True):
        ax.plot(t, gauges[f"{name}_fx"].values, lw=0.8, label="Fx")
        ax.plot(t, gauges[f"{name}_fz"].values, lw=0.8, label="Fz")
        ax.axhline(summary[name]["threshold"], color="k", ls=":", lw=0.8,
                   label="event threshold")
        ax.set(ylabel=f"{name} [N/m]")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    return fig


def gauge_kind_series(case: Case, gauges: xr.Dataset, kind: str, quantity: str, ylabel: str,
                      title: str, scale: float = 1.0):
    """One quantity of every gauge of a kind against time, on one axis (overtopped volume in
    l/m, run-up waterline in m)."""
    names = [g.name for g in case.gauges if g.kind == kind]
    fig, ax = plt.subplots(figsize=(WIDTH, 2.5))
    for name in names:
        ax.plot(gauges["time"], scale * gauges[f"{name}_{quantity}"], label=name)
    ax.set(xlabel="t [s]", ylabel=ylabel, title=title)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return fig


def snapshot(particles: dict, time: float, field: str, case: Case):
    """Fluid particles at one time coloured by speed or pressure; boundary in grey."""
    fig, ax = plt.subplots(figsize=(WIDTH, 3.0))
    fluid = particles["type"] == 0
    ax.scatter(particles["x"][~fluid], particles["z"][~fluid], s=0.5, c="0.6", lw=0)
    if field == "velocity":
        values, label, cmap = np.hypot(*particles["velocity"][fluid].T), "|v| [m/s]", "viridis"
    else:
        values, label, cmap = particles["pressure"][fluid], "p [Pa]", "coolwarm"
    art = ax.scatter(particles["x"][fluid], particles["z"][fluid], s=1.0, c=values, cmap=cmap,
                     lw=0)
    fig.colorbar(art, ax=ax, label=label, pad=0.01)
    ax.set(xlabel="x [m]", ylabel="z [m]", title=f"t = {time:.2f} s, {field}")
    return fig
