"""Two SPH runs at once on the machine's cores, against one alone (issue: a campaign, two cases
side by side, or a browser beside a run).

Runs `sph_throughput.py` on its 28k-particle flume (one block of --steps steps, default
threads) alone, then two copies started together, under each OpenMP setting given; prints ns
per particle-step alone, each copy's figure together and their speed as a share of the solo
speed. Every setting is run in the same sitting, alternating, so the ratios compare.

    python benchmarks/two_at_once.py [--steps 200] [--setting NAME=VAR=VALUE,...] ...
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
from pathlib import Path

THROUGHPUT = Path(__file__).with_name("sph_throughput.py")
DEFAULT_SETTINGS = ["default=", "passive=OMP_WAIT_POLICY=passive"]


def ns_of(output: str) -> float:
    """The ns per particle-step of sph_throughput.py's one result row."""
    return float(re.findall(r"^\s*[\d.]+\s+\d+\s+([\d.]+)", output, re.M)[-1])


def start(env: dict, steps: int) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, str(THROUGHPUT), "--sizes", "0.02", "--repeat", "1",
                             "--steps", str(steps)], env=env, stdout=subprocess.PIPE, text=True)


def measure(variables: dict, steps: int) -> tuple[float, list[float]]:
    env = {**os.environ, **variables}
    solo = ns_of(start(env, steps).communicate()[0])
    pair = [start(env, steps), start(env, steps)]
    return solo, [ns_of(p.communicate()[0]) for p in pair]


def parse_setting(text: str) -> tuple[str, dict]:
    name, _, rest = text.partition("=")
    variables = dict(item.split("=", 1) for item in rest.split(",") if item)
    return name, variables


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--setting", action="append", default=None,
                    help="NAME=VAR=VALUE[,VAR=VALUE]; default: the libgomp default and passive")
    args = ap.parse_args()
    print(f"{'setting':>12} {'alone [ns]':>11} {'together [ns]':>16} {'share of solo speed':>20}")
    for name, variables in map(parse_setting, args.setting or DEFAULT_SETTINGS):
        solo, pair = measure(variables, args.steps)
        together = " / ".join(f"{ns:.0f}" for ns in pair)
        shares = " / ".join(f"{solo / ns:.0%}" for ns in pair)
        print(f"{name:>12} {solo:11.0f} {together:>16} {shares:>20}")


if __name__ == "__main__":
    main()
