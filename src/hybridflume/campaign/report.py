"""A campaign's report page (report.html beside results.csv): the members, and for each result
its spread: the ensemble mean and the 90 % band (5 % to 95 % of the members) over the ensemble
key (the seeds) for each combination of the other parameters, drawn against the swept one."""

from __future__ import annotations

import html
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from ..report.html import html_page, html_table, image
from .spec import Campaign

REPORT = "report.html"


def spread(values: np.ndarray) -> dict:
    """Mean and 90 % band of the finite values (the band by linear interpolation between the
    ordered members, numpy's default percentile)."""
    v = values[np.isfinite(values)]
    if not len(v):
        return {"n": 0, "mean": np.nan, "p05": np.nan, "p95": np.nan, "std": np.nan}
    return {"n": len(v), "mean": float(v.mean()), "p05": float(np.percentile(v, 5)),
            "p95": float(np.percentile(v, 95)),
            "std": float(v.std(ddof=1)) if len(v) > 1 else np.nan}


def groups(campaign: Campaign, table: xr.Dataset) -> tuple[list[str], dict[tuple, np.ndarray]]:
    """The varied keys other than the ensemble key, and the members (row positions) of each
    combination of their values."""
    ensemble = campaign.ensemble_key()
    others = [k for f in campaign.factors() for k in f if k != ensemble]
    out: dict[tuple, list[int]] = {}
    for row in range(table.sizes["member"]):
        out.setdefault(tuple(table[k].values[row].item() for k in others), []).append(row)
    return others, {label: np.array(rows) for label, rows in out.items()}


def _figure(name: str, campaign: Campaign, table: xr.Dataset):
    others, by_group = groups(campaign, table)
    numeric = len(others) == 1 and np.issubdtype(table[others[0]].dtype, np.number)
    labels = list(by_group)
    x = np.array([g[0] for g in labels], float) if numeric else np.arange(len(labels))
    stats = [spread(table[name].values[rows]) for rows in by_group.values()]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    for xi, rows in zip(x, by_group.values(), strict=True):
        ax.plot(np.full(len(rows), xi), table[name].values[rows], "o", color="0.6", ms=4)
    order = np.argsort(x)
    mean = np.array([s["mean"] for s in stats])[order]
    ax.plot(x[order], mean, "k-o", ms=5, label="ensemble mean")
    if campaign.ensemble_key() is not None:
        ax.fill_between(x[order], np.array([s["p05"] for s in stats])[order],
                        np.array([s["p95"] for s in stats])[order], color="C0", alpha=0.25,
                        label="90 % band (5-95 %)")
    if numeric:
        ax.set_xlabel(others[0])
    else:
        ax.set_xticks(x, [", ".join(str(v) for v in g) or "all" for g in labels],
                      rotation=20, fontsize=7)
    ax.set_ylabel(name)
    ax.set_title(f"{name} ({table[name].attrs.get('summary_path', '')})", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def write_campaign_report(campaign: Campaign, table: xr.Dataset, out: Path) -> Path:
    """report.html in out; returns its path."""
    ensemble = campaign.ensemble_key()
    keys = [k for f in campaign.factors() for k in f]
    status = table["status"].values
    parts = [f"<h1>Campaign {html.escape(out.name)}</h1>",
             f"<p>Base case {html.escape(campaign.case)}; {len(status)} members, "
             f"{int((status == 'done').sum())} done. Ensemble over: "
             f"{html.escape(ensemble or 'none (each member alone)')}.</p>"]
    results = list(campaign.collect)
    rows = [[int(table["member"].values[i]), *(table[k].values[i].item() for k in keys),
             str(status[i]), *(float(table[r].values[i]) for r in results),
             float(table["wall_seconds"].values[i])] for i in range(len(status))]
    parts.append("<h2>Members</h2>" + html_table(
        rows, ["member", *keys, "status", *results, "wall [s]"]))
    others, by_group = groups(campaign, table)
    for name in results:
        stats = [spread(table[name].values[r]) for r in by_group.values()]
        parts.append(f"<h2>{html.escape(name)}</h2>" + html_table(
            [[*label, s["n"], s["mean"], s["p05"], s["p95"], s["std"]]
             for label, s in zip(by_group, stats, strict=True)],
            [*others, "members", "mean", "5 %", "95 %", "std"]))
        if np.isfinite(table[name].values).any():
            parts.append(image(_figure(name, campaign, table), f"spread of {name}"))
    failed = [(int(table["member"].values[i]), str(status[i]), str(table["error"].values[i]))
              for i in range(len(status)) if status[i] != "done"]
    if failed:
        parts.append("<h2>Members without results</h2>" + html_table(
            failed, ["member", "status", "error"]))
    path = out / REPORT
    path.write_text(html_page(f"campaign {out.name} - hybridflume", parts))
    return path
