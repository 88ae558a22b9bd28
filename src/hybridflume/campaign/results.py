"""A campaign's results in one table: a row per member with its parameters, its status and
the results the campaign collects (results.csv and results.nc beside `members/`)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

from .spec import Campaign, Member

RESULTS_CSV = "results.csv"
RESULTS_NC = "results.nc"


class MissingResult(KeyError):
    """A collected path that the analysis summary does not hold."""


def collected(summary: dict, path: str) -> float:
    """The number at the dotted path of an analysis summary (a list's element by its index);
    MissingResult names what is there where the path leaves the summary."""
    node = summary
    for depth, part in enumerate(path.split(".")):
        where = ".".join(path.split(".")[:depth]) or "the summary"
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
            continue
        if not isinstance(node, dict) or part not in node:
            there = sorted(node) if isinstance(node, dict) else (
                f"a list of {len(node)}: index it 0-{len(node) - 1}" if isinstance(node, list)
                else f"a value ({node!r})")
            raise MissingResult(f"{path}: {where} has no {part!r}; there: {there}")
        node = node[part]
    if node is None:
        return math.nan  # the analysis found none (e.g. no overtopping event)
    if isinstance(node, dict):
        raise MissingResult(f"{path}: is a table, not a number; go on with one of {sorted(node)}")
    if isinstance(node, bool) or not isinstance(node, int | float):
        raise MissingResult(f"{path}: is {node!r}, not a number; give a path to a number")
    return float(node)


def results_table(campaign: Campaign, members: list[Member], records: dict[int, dict]
                  ) -> tuple[xr.Dataset, list[str]]:
    """The table, and a line per collected path that a finished member's summary lacks."""
    problems: dict[str, str] = {}
    rows = []
    for m in members:
        record = records.get(m.index, {"status": "pending"})
        row = {"key": m.key, "status": record["status"], "error": record.get("error", ""),
               "wall_seconds": record.get("wall_seconds", math.nan)}
        for name, path in campaign.collect.items():
            row[name] = math.nan
            if record["status"] == "done":
                try:
                    row[name] = collected(record["summary"], path)
                except MissingResult as err:
                    problems.setdefault(name, f"collect.{name}: {err.args[0]}")
        rows.append((m, row))
    index = np.array([m.index for m in members])
    data = {}
    for column in ["key", "status", "error", "wall_seconds", *campaign.collect]:
        values = [row[column] for _, row in rows]
        data[column] = ("member", np.array(values, dtype=object if isinstance(
            values[0], str) else float))
    coords = {"member": index}
    for key in (k for f in campaign.factors() for k in f):
        coords[key] = ("member", np.array([m.parameters[key] for m in members]))
    table = xr.Dataset(data, coords=coords, attrs={
        "title": "hybridflume campaign results", "base_case": campaign.case,
        "ensemble": campaign.ensemble_key() or "none"})
    for name, path in campaign.collect.items():
        table[name].attrs["summary_path"] = path
    return table, list(problems.values())


def write_results(table: xr.Dataset, out: Path) -> list[Path]:
    """results.csv and results.nc in out, each written whole and then moved into place (a
    reader holding the old table open keeps it); returns their paths."""
    encoded = table.copy()
    for name in ("key", "status", "error"):
        encoded[name] = encoded[name].astype(str)
    paths = [out / RESULTS_CSV, out / RESULTS_NC]
    for path, write in zip(paths, (table.to_dataframe().to_csv, encoded.to_netcdf),
                           strict=True):
        tmp = path.with_name(f".{path.name}.tmp")
        write(tmp)
        tmp.replace(path)
    return paths
