"""`hybridflume animate RUN_DIR`: the particle snapshots as a movie, coloured by speed or
pressure, or of a wave-model run the free surface over the bed and the depth-averaged velocity
along the flume (its profiles.nc); MP4 through ffmpeg when it is installed, an animated GIF
(Pillow) otherwise."""

from __future__ import annotations

import shutil
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter, PillowWriter  # noqa: E402

from ..io.rundir import load_run_case, results_dir  # noqa: E402
from ..io.vtk import read_vtp  # noqa: E402
from .html import snapshot_list  # noqa: E402

FIELDS = ("velocity", "pressure")


def _values(particles: dict, field: str) -> np.ndarray:
    fluid = particles["type"] == 0
    if field == "velocity":
        return np.hypot(*particles["velocity"][fluid].T)
    return particles["pressure"][fluid]


def _movie(out: Path | None, default: Path, fps: int):
    """The output path (default's suffix .mp4 with ffmpeg, .gif without) and its writer."""
    use_ffmpeg = shutil.which("ffmpeg") is not None
    out = Path(out) if out is not None else default.with_suffix(".mp4" if use_ffmpeg else ".gif")
    if out.suffix == ".mp4" and not use_ffmpeg:
        raise ValueError(f"{out}: MP4 needs ffmpeg, which is not installed; give a .gif name "
                         "or install ffmpeg")
    return out, FFMpegWriter(fps=fps) if out.suffix == ".mp4" else PillowWriter(fps=fps)


def write_animation(run_dir: str | Path, out: str | Path | None = None,
                    field: str = "velocity", fps: int = 10) -> Path:
    """Write the movie of the run's snapshots (of a wave-model run, its profiles); returns its
    path (.mp4 or .gif)."""
    if field not in FIELDS:
        raise ValueError(f"field {field!r}: use one of {FIELDS}")
    run_dir = Path(run_dir)
    case = load_run_case(results_dir(run_dir))
    if case.solver == "wave_model":
        return write_profile_animation(run_dir, case, out, fps)
    snaps = snapshot_list(results_dir(run_dir))
    if len(snaps) < 2:
        raise ValueError(f"{run_dir} has {len(snaps)} snapshot(s); an animation needs two or "
                         "more (lower output.snapshot_interval or run longer)")
    out, writer = _movie(out, run_dir / f"animation_{field}", fps)
    first = read_vtp(snaps[0][1])
    limits = np.nanpercentile(np.concatenate(
        [_values(read_vtp(p), field) for _, p in (snaps[0], snaps[len(snaps) // 2],
                                                   snaps[-1])]), [0.5, 99.5])
    fig, ax = plt.subplots(figsize=(10, 3.2))
    fluid = first["type"] == 0
    walls = ax.scatter(first["x"][~fluid], first["z"][~fluid], s=0.5, c="0.6", lw=0)
    dots = ax.scatter(first["x"][fluid], first["z"][fluid], s=1.0, c=_values(first, field),
                      cmap="viridis" if field == "velocity" else "coolwarm",
                      vmin=limits[0], vmax=limits[1], lw=0)
    fig.colorbar(dots, ax=ax, label="|v| [m/s]" if field == "velocity" else "p [Pa]", pad=0.01)
    ax.set(xlabel="x [m]", ylabel="z [m]")
    with writer.saving(fig, str(out), dpi=80):
        for t, path in snaps:
            p = read_vtp(path)
            fluid = p["type"] == 0
            walls.set_offsets(np.column_stack([p["x"][~fluid], p["z"][~fluid]]))
            dots.set_offsets(np.column_stack([p["x"][fluid], p["z"][fluid]]))
            dots.set_array(_values(p, field))
            ax.set_title(f"t = {t:.2f} s")
            writer.grab_frame()
    plt.close(fig)
    return out


def write_profile_animation(run_dir: Path, case, out: str | Path | None, fps: int) -> Path:
    """A wave-model run's movie: eta(x) over the bed and the depth-averaged u(x), one frame per
    record of profiles.nc (wave_model.profile_interval)."""
    import xarray as xr

    from ..case.setup import load_run_setup

    path = run_dir / "profiles.nc"
    if not path.exists():
        raise ValueError(f"{run_dir} has no profiles.nc; a wave-model run writes it with "
                         "wave_model.profile_interval set")
    with xr.open_dataset(path, decode_times=False) as ds:
        t, x, eta, u = (ds[k].values for k in ("time", "x", "eta", "u"))
    if len(t) < 2:
        raise ValueError(f"{path} holds {len(t)} profile(s); an animation needs two or more "
                         "(lower wave_model.profile_interval or run longer)")
    bed = load_run_setup(run_dir, case).bed(x)
    out, writer = _movie(out, run_dir / "animation_profile", fps)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 4.2), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
    top.fill_between(x, bed, bed.min() - 0.05 * np.ptp(eta), color="0.6")
    surface, = top.plot(x, eta[0], color="tab:blue")
    top.set(ylabel="z [m]", ylim=(bed.min(), np.nanmax(eta) + 0.1 * (np.nanmax(eta) -
                                                                     bed.min())))
    velocity, = bottom.plot(x, u[0], color="tab:red")
    bottom.set(xlabel="x [m]", ylabel="depth-averaged u [m/s]",
               ylim=(np.nanmin(u) - 1e-3, np.nanmax(u) + 1e-3))
    with writer.saving(fig, str(out), dpi=80):
        for k in range(len(t)):
            surface.set_ydata(eta[k])
            velocity.set_ydata(u[k])
            top.set_title(f"t = {t[k]:.2f} s")
            writer.grab_frame()
    plt.close(fig)
    return out
