"""`hybridflume animate RUN_DIR`: the particle snapshots as a movie, coloured by speed or
pressure; MP4 through ffmpeg when it is installed, an animated GIF (Pillow) otherwise."""

from __future__ import annotations

import shutil
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter, PillowWriter  # noqa: E402

from ..io.rundir import results_dir  # noqa: E402
from ..io.vtk import read_vtp  # noqa: E402
from .html import snapshot_list  # noqa: E402

FIELDS = ("velocity", "pressure")


def _values(particles: dict, field: str) -> np.ndarray:
    fluid = particles["type"] == 0
    if field == "velocity":
        return np.hypot(*particles["velocity"][fluid].T)
    return particles["pressure"][fluid]


def write_animation(run_dir: str | Path, out: str | Path | None = None,
                    field: str = "velocity", fps: int = 10) -> Path:
    """Write the movie of the run's snapshots; returns its path (.mp4 or .gif)."""
    if field not in FIELDS:
        raise ValueError(f"field {field!r}: use one of {FIELDS}")
    run_dir = Path(run_dir)
    snaps = snapshot_list(results_dir(run_dir))
    if len(snaps) < 2:
        raise ValueError(f"{run_dir} has {len(snaps)} snapshot(s); an animation needs two or "
                         "more (lower output.snapshot_interval or run longer)")
    use_ffmpeg = shutil.which("ffmpeg") is not None
    suffix = ".mp4" if use_ffmpeg else ".gif"
    out = Path(out) if out is not None else run_dir / f"animation_{field}{suffix}"
    if out.suffix == ".mp4" and not use_ffmpeg:
        raise ValueError(f"{out}: MP4 needs ffmpeg, which is not installed; give a .gif name "
                         "or install ffmpeg")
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
    writer = FFMpegWriter(fps=fps) if out.suffix == ".mp4" else PillowWriter(fps=fps)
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
