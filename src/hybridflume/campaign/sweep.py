"""`hybridflume sweep`: a campaign's members run on Dask's distributed scheduler.

Each member has its own directory, `members/<key>/` (key: a hash of its resolved case, so the
same case is the same directory whatever its place in the campaign), holding `case.toml`,
`member.json` (its parameters), the run in `run/` and, once it has ended, `result.json`. A member
with a result is never run again; a restart continues the others, each from its checkpoint.
A worker that dies takes its member with it: the scheduler gives the member to another worker
(up to `distributed.scheduler.allowed-failures` times), which resumes it from its checkpoint.

The run directories must be on a file system every worker sees (any cluster's shared disk).
Threads: each member runs with OpenMP threads = the cores of its host divided by the members
that host's workers may run at once, so members never share a core (benchmarks/README.md,
"Campaigns", measures what sharing costs).
"""

from __future__ import annotations

import json
import logging
import os
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from ..case.schema import Case
from ..io.rundir import available_cores, resolved_case_text
from .spec import Campaign, Member

MEMBERS = "members"
RESULT = "result.json"


def member_dir(out: Path, member: Member) -> Path:
    return out / MEMBERS / member.key


def run_member(case: Case, directory: str, threads: int, analysis: dict) -> dict:
    """On a worker: the member's run to its end (resuming a killed one) and its analysis,
    written to result.json; errors are the result's, not the worker's."""
    from ..analysis.run_analysis import analyse_run
    from ..runs import run_to_end

    start = time.perf_counter()
    directory = Path(directory)
    try:
        summary = run_to_end(case, directory / "run", threads=threads)
        analysed = analyse_run(directory / "run", **analysis)
        analysed.write(directory / "run" / "analysis")
        record = {"status": "done", "analysis": analysis, "run": summary,
                  "summary": json.loads(json.dumps(analysed.summary, default=float))}
    except Exception as err:  # noqa: BLE001 (a member's failure is its record)
        record = {"status": "failed", "analysis": analysis,
                  "error": f"{type(err).__name__}: {err}",
                  "traceback": traceback.format_exc()}
    record["wall_seconds"] = time.perf_counter() - start
    record["host"] = os.uname().nodename
    _write_json(directory / RESULT, record)
    return record


def _write_json(path: Path, record: dict) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(record, indent=1) + "\n")
    tmp.replace(path)  # a reader never sees half a record


def stored_record(out: Path, member: Member) -> dict | None:
    path = member_dir(out, member) / RESULT
    return json.loads(path.read_text()) if path.exists() else None


@dataclass
class SweepPlan:
    """What a sweep does: the members to run and the records of the others."""

    to_run: list[Member]
    records: dict[int, dict]  # by member index: ended members (done, failed, invalid)


def plan(campaign: Campaign, members: list[Member], out: Path,
         retry_failed: bool = False) -> SweepPlan:
    """What to run: a member runs unless it has a result (done with the same analysis options,
    or failed and not retried) or its case is invalid. Reads the directories only."""
    to_run, records = [], {}
    for m in members:
        if m.case is None:
            records[m.index] = {"status": "invalid", "error": m.error}
            continue
        record = stored_record(out, m)
        ended = record is not None and (
            record["status"] == "done" and record["analysis"] == campaign.analysis
            or record["status"] == "failed" and not retry_failed)
        if ended:
            records[m.index] = record
        else:
            to_run.append(m)
    return SweepPlan(to_run, records)


def prepare(members: list[Member], out: Path) -> None:
    """Each member's directory with its parameters and, when valid, its resolved case."""
    for m in members:
        directory = member_dir(out, m)
        directory.mkdir(parents=True, exist_ok=True)
        _write_json(directory / "member.json", {"index": m.index, "key": m.key,
                                                "parameters": m.parameters})
        if m.case is not None and not (directory / "case.toml").exists():
            (directory / "case.toml").write_text(resolved_case_text(m.case))


def member_threads(client) -> int:
    """OpenMP threads per member: a host's cores (as a worker process sees them) over the
    members its workers run at once (their threads), the smallest over the hosts."""
    workers = client.scheduler_info(n_workers=-1)["workers"]
    cores = client.run(available_cores)  # by worker address
    slots: dict[str, int] = {}
    host_cores: dict[str, int] = {}
    for address, w in workers.items():
        slots[w["host"]] = slots.get(w["host"], 0) + w["nthreads"]
        host_cores[w["host"]] = cores[address]
    return max(1, min(host_cores[h] // slots[h] for h in slots))


def local_cluster(workers: int | None):
    """A LocalCluster on this machine: a worker process per member at a time (one thread each,
    so one member each), as many as the cores unless workers is given."""
    from distributed import LocalCluster

    n = workers or available_cores()
    return LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                        dashboard_address=None, silence_logs=logging.ERROR)


def execute(members: list[Member], out: Path, analysis: dict, client, threads: int | None,
            on_end: Callable[[Member, dict], None] | None = None) -> dict[int, dict]:
    """Run the members on the client's cluster; returns their records by index. A member whose
    workers died too often is recorded as failed."""
    from distributed import as_completed

    threads = threads or member_threads(client)
    where = out.resolve()  # a worker elsewhere has its own working directory
    futures = {client.submit(run_member, m.case, str(member_dir(where, m)), threads, analysis,
                             key=f"member-{m.key}", pure=False): m for m in members}
    records = {}
    for future in as_completed(futures):
        m = futures[future]
        try:
            record = future.result()
        except Exception as err:  # noqa: BLE001 (KilledWorker and the like)
            record = {"status": "failed", "analysis": analysis,
                      "error": f"{type(err).__name__}: {err}"}
            _write_json(member_dir(out, m) / RESULT, record)
        records[m.index] = record
        if on_end is not None:
            on_end(m, record)
    return records
