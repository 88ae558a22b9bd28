"""`hybridflume sweep CAMPAIGN`: run a campaign's members on Dask (a LocalCluster unless
--scheduler names one), then its results table and report page."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from .cli_analyse import printed_warnings

console = Console()
err_console = Console(stderr=True)


def _say(line: str, error: bool = False) -> None:
    (err_console if error else console).print(escape(line), highlight=False)


def _refuse_too_large(members, force: bool) -> None:
    """Members beyond this machine (memory, or run time unless force) are kept as invalid."""
    from .case.budget import budget_problems

    for m in members:
        if m.case is not None:
            problems = budget_problems(m.case, force)
            if problems:
                m.case, m.error = None, "too large for this machine: " + "; ".join(problems)


def sweep(campaign_path: Annotated[Path, typer.Argument(metavar="CAMPAIGN")],
          output: Annotated[Path | None, typer.Option(
              "-o", "--output", help="campaign directory; default campaigns/<CAMPAIGN's name>")]
          = None,
          scheduler: Annotated[str | None, typer.Option(
              help="address of a running Dask scheduler (tcp://host:8786); default a "
              "LocalCluster on this machine")] = None,
          workers: Annotated[int | None, typer.Option(
              min=1, help="LocalCluster workers, i.e. members at once (default the cores "
              "over --threads)")] = None,
          threads: Annotated[int | None, typer.Option(
              min=1, help="OpenMP threads per member (default a host's cores over the "
              "members it runs at once)")] = None,
          retry_failed: Annotated[bool, typer.Option(
              help="run again the members that failed before")] = False,
          force: Annotated[bool, typer.Option(
              help="run members estimated to take days (never one beyond the memory)")]
          = False,
          quiet: Annotated[bool, typer.Option(help="no progress bar")] = False,
          list_only: Annotated[bool, typer.Option(
              "--list", help="list the members, their state and estimated run time; run "
              "nothing")] = False) -> None:
    """Run a campaign: every member of its parameter product in its own run directory, the
    results in one table (results.csv, results.nc) and a report page (report.html)."""
    from .campaign.results import results_table, write_results
    from .campaign.spec import load_campaign
    from .campaign.sweep import plan, prepare
    from .case.schema import CaseError
    from .io.rundir import available_cores

    with printed_warnings():
        try:
            campaign, members = load_campaign(campaign_path)
        except CaseError as err:
            err_console.print(f"[bold red]invalid campaign {campaign_path}:[/]")
            for line in str(err).splitlines():
                _say(f"  - {line}", error=True)
            raise typer.Exit(2) from None
    _refuse_too_large(members, force)
    out = output if output is not None else Path("campaigns") / campaign_path.stem
    the_plan = plan(campaign, members, out, retry_failed)
    ended = the_plan.records
    counts = {s: sum(r["status"] == s for r in ended.values())
              for s in ("done", "failed", "invalid")}
    _say(f"{campaign_path}: {len(members)} members; {counts['done']} done, {counts['failed']} "
         f"failed before, {counts['invalid']} invalid, {len(the_plan.to_run)} to run; in {out}")
    if list_only:
        _print_members(members, ended)
        return
    prepare(members, out)
    for m in members:
        if ended.get(m.index, {}).get("status") == "invalid":
            _say(f"member {m.index} ({m.label}) is invalid: {ended[m.index]['error']}",
                 error=True)
    if the_plan.to_run:
        ended.update(_execute(the_plan.to_run, out, campaign.analysis, scheduler, workers,
                              threads, available_cores(), quiet))
    table, problems = results_table(campaign, members, ended)
    paths = write_results(table, out)
    from .campaign.report import write_campaign_report

    paths.append(write_campaign_report(campaign, table, out))
    _print_spread(campaign, table)
    for line in problems:
        _say(line, error=True)
    _say(f"wrote {', '.join(str(p) for p in paths)}")
    if any(r["status"] != "done" for r in ended.values()) or problems:
        raise typer.Exit(1)


def _print_members(members, ended) -> None:
    from rich.table import Table

    from .case.budget import estimate
    from .cli import _duration

    out = Table(title="members")
    for heading in ("member", "parameters", "key", "state", "estimated run time"):
        out.add_column(heading)
    total = 0.0
    for m in members:
        state = ended.get(m.index, {}).get("status", "to run")
        cost = "-"
        if m.case is not None:
            seconds = estimate(m.case).seconds
            total += seconds if state == "to run" else 0.0
            cost = _duration(seconds)
        out.add_row(str(m.index), escape(m.label), m.key, state, cost)
    console.print(out)
    _say(f"to run: {_duration(total)} of run time one after another on this machine "
         "(check's estimate)")


def _print_spread(campaign, table) -> None:
    """Each result's ensemble mean and 90 % band for each combination of the other keys."""
    from rich.table import Table

    from .campaign.report import groups, spread

    if not campaign.collect:
        return
    others, by_group = groups(campaign, table)
    out = Table(title=f"results (ensemble over {campaign.ensemble_key() or 'none'})")
    for heading in ("result", ", ".join(others) or "members", "n", "mean", "5 %", "95 %"):
        out.add_column(heading, justify="left" if heading == "result" else "right")
    for name in campaign.collect:
        for label, rows in by_group.items():
            s = spread(table[name].values[rows])
            out.add_row(name, ", ".join(str(v) for v in label) or "all", str(s["n"]),
                        *(f"{s[k]:.4g}" for k in ("mean", "p05", "p95")))
    console.print(out)


def _execute(to_run, out, analysis, scheduler, workers, threads, cores, quiet):
    from contextlib import ExitStack

    from distributed import Client

    from .campaign.sweep import execute, local_cluster

    if scheduler is None and workers is None:
        workers = max(1, cores // (threads or 1))
    columns = (TextColumn("[bold]members"), BarColumn(), MofNCompleteColumn(),
               TimeElapsedColumn())
    with ExitStack() as stack:
        where = scheduler if scheduler is not None else stack.enter_context(
            local_cluster(workers))
        client = stack.enter_context(Client(where))
        bar = stack.enter_context(Progress(*columns, console=console, disable=quiet))
        task = bar.add_task("members", total=len(to_run))

        def on_end(member, record):
            bar.advance(task)
            if record["status"] != "done":
                _say(f"member {member.index} ({member.label}) failed: {record['error']}",
                     error=True)

        return execute(to_run, out, analysis, client, threads, on_end)
