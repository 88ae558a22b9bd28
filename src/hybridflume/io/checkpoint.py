"""Checkpoints: the whole model state in one .npz, replaced atomically.

A checkpoint holds the particle arrays and counters of the engine (see `SPHModel.state`) and the
run loop's bookkeeping (next output times and record counters), so that a resumed run repeats the
uninterrupted one bit for bit.
"""

from __future__ import annotations

import os
import zipfile
from pathlib import Path

import numpy as np

CHECKPOINT = "checkpoint.npz"


def save_checkpoint(run_dir: Path, state: dict) -> None:
    tmp = run_dir / (CHECKPOINT + ".tmp")
    with open(tmp, "wb") as f:
        np.savez(f, **state)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, run_dir / CHECKPOINT)


def load_checkpoint(run_dir: Path) -> dict:
    """The state of a checkpoint; FileNotFoundError with the remedy when it is missing or not
    one that hybridflume wrote (cut short, overwritten, another file)."""
    path = run_dir / CHECKPOINT
    if not path.exists():
        raise FileNotFoundError(f"{path} not found: this run has no checkpoint to resume from "
                                "(it was killed before the first one; start it again)")
    try:
        with np.load(path) as data:
            return {k: (data[k].item() if data[k].ndim == 0 else data[k]) for k in data.files}
    except (ValueError, OSError, EOFError, zipfile.BadZipFile) as err:
        raise FileNotFoundError(f"{path} is not a checkpoint hybridflume can read ({err}); "
                                "start the run again without --resume (or with --overwrite)"
                                ) from None
