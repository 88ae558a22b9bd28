"""What a campaign loses when its members share cores: `hybridflume sweep` of identical SPH
members (the dam_break template; the members differ in title only) with the threads the
sweep picks (the cores over the members at once), with every member taking all the cores
(oversubscribed), and one member alone on all the cores.

Prints each setting's members per hour, each member's ns per particle-step and the campaign's
wall time. Run it alone on the machine; the settings run one after another in one sitting.

    python benchmarks/campaign_threads.py [--members 2] [--tmax 0.3]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from importlib.resources import files
from pathlib import Path

import tomli_w

from hybridflume.io.rundir import available_cores


def sweep(folder: Path, members: int, tmax: float | None, options: list[str]
          ) -> tuple[float, list]:
    """(wall seconds, the members' run summaries) of one fresh sweep."""
    base = (files("hybridflume") / "examples" / "dam_break.toml").read_text()
    (folder / "base.toml").write_text(base)
    vary = {"title": [f"member {i}" for i in range(members)]}
    if tmax is not None:
        vary["numerics.tmax"] = [tmax]
    (folder / "campaign.toml").write_text(tomli_w.dumps({"case": "base.toml", "vary": vary}))
    out = folder / "out"
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "hybridflume", "sweep", str(folder / "campaign.toml"),
                    "-o", str(out), "--quiet", *options], check=True, capture_output=True)
    wall = time.perf_counter() - start
    runs = [json.loads(p.read_text())["run"] for p in (out / "members").glob("*/result.json")]
    return wall, runs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--members", type=int, default=available_cores())
    ap.add_argument("--tmax", type=float, default=None, help="default the template's 0.3 s")
    args = ap.parse_args()
    cores = available_cores()
    settings = {
        f"sweep's choice ({args.members} at once, {max(1, cores // args.members)} thread(s))":
            ["--workers", str(args.members)],
        f"oversubscribed ({args.members} at once, {cores} threads each)":
            ["--workers", str(args.members), "--threads", str(cores)],
        f"one after another ({cores} threads)": ["--workers", "1", "--threads", str(cores)],
    }
    print(f"{'setting':>48} {'members/h':>10} {'campaign [s]':>13} {'ns per particle-step':>22}")
    for name, options in settings.items():
        with tempfile.TemporaryDirectory() as tmp:
            wall, runs = sweep(Path(tmp), args.members, args.tmax, options)
        ns = " / ".join(f"{r['ns_per_unit_step']:.0f}" for r in runs)
        print(f"{name:>48} {3600 * len(runs) / wall:10.0f} {wall:13.1f} {ns:>22}")


if __name__ == "__main__":
    main()
