"""The `hybridflume` command line: init, check, run, analyse, report, animate, export-swash,
sweep."""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from .case.budget import budget_problems, estimate
from .case.geometry import wave_model_grid
from .case.schema import CaseError, load_case
from .case.setup import geometric_setup, resolve
from .cli_analyse import analyse_app, printed_warnings
from .cli_sweep import sweep

app = typer.Typer(help="hybridflume: a hybrid numerical wave flume (SPH + wave model).",
                  no_args_is_help=True, add_completion=False)
console = Console()
err_console = Console(stderr=True)
app.add_typer(analyse_app, name="analyse")
app.command()(sweep)

TEMPLATES = ("dike_flume", "dam_break", "wave_channel", "source_zone", "beach_flume",
             "dike_foreshore_hybrid")


def _refuse(case_path: Path, lines: list[str], what: str = "invalid case"):
    err_console.print(f"[bold red]{what} {case_path}:[/]")
    for line in lines:
        err_console.print(f"  - {line}", markup=False, highlight=False)
    raise typer.Exit(2)


def _load(case_path: Path, force: bool = False):
    """The validated case, refused (exit 2, one line per problem) when invalid or beyond this
    machine (case.budget: memory always, run time unless force)."""
    with printed_warnings():
        try:
            case = load_case(case_path)
        except CaseError as err:
            _refuse(case_path, str(err).splitlines())
    problems = budget_problems(case, force)
    if problems:
        _refuse(case_path, problems, "too large for this machine:")
    return case


@app.command()
def init(name: Annotated[str, typer.Argument(help="name of the case file to write")],
         template: Annotated[str, typer.Option(help=f"one of {', '.join(TEMPLATES)}")]
         = "dike_flume") -> None:
    """Write an example case file NAME.toml to start from."""
    if template not in TEMPLATES:
        err_console.print(f"--template {template!r}: no such template; use one of {TEMPLATES}")
        raise typer.Exit(2)
    path = Path(name if name.endswith(".toml") else f"{name}.toml")
    if path.exists():
        err_console.print(f"{path} exists already; choose another name or delete it first")
        raise typer.Exit(2)
    path.write_text((files("hybridflume") / "examples" / f"{template}.toml").read_text())
    console.print(f"wrote {path}; next: hybridflume check {path}")


@app.command()
def check(case_path: Annotated[Path, typer.Argument(metavar="CASE")]) -> None:
    """Validate a case and print particle counts, h, c0 and the estimated dt and run time."""
    case = _load(case_path)
    if case.solver == "wave_model":
        _check_wave_model(case, case_path)
        return
    if case.solver == "hybrid":
        _check_hybrid(case, case_path)
        return
    from .io.rundir import available_cores
    from .sph.damping import damping_zones
    from .sph.source_generation import source_damping
    from .sph.speed_probe import PROBE_SECONDS, probe_ns_per_particle_step

    setup, ps = resolve(case)
    n = case.numerics
    dt = n.cflnumber * setup.h / setup.c0
    steps = n.tmax / dt
    threads = n.threads or available_cores()
    ns = probe_ns_per_particle_step(threads)
    seconds = steps * len(ps.x) * ns * 1e-9
    memory = estimate(case).memory_bytes
    table = Table(title=f"{case_path}: {case.title}", show_header=False)
    rows = [("fluid particles", f"{ps.n_fluid:,}"), ("boundary particles", f"{ps.n_boundary:,}"),
            ("dp", f"{n.dp:g} m"), ("h", f"{setup.h:.5g} m"), ("c0", f"{setup.c0:.4g} m/s"),
            ("highest water column", f"{setup.d_max:.4g} m"),
            ("estimated dt", f"{dt:.3e} s (CFL limit h/c0)"),
            ("estimated steps", f"{steps:,.0f} to tmax = {n.tmax:g} s"),
            ("estimated run time", f"{_duration(seconds)} on {threads} threads, at {ns:.0f} ns "
             f"per particle-step measured now on this machine ({PROBE_SECONDS:g} s probe)"),
            ("estimated memory", f"{memory / 1e6:.0f} MB at the peak (the run with its output)")]
    if case.wavemaker is not None:
        rows += _wavemaker_rows(case, setup, case_path)
    if case.source_generation:
        rows += _source_rows(case, setup, ps, case_path)
    if case.wavemaker is not None or case.source_generation:
        rows += [("damping zone", f"x = {x0:g} .. {x1:g} m, beta = {beta:g}")
                 for x0, x1, beta, _, _ in source_damping(case, setup) + damping_zones(case, setup)]
    for k, v in rows:
        table.add_row(escape(k), escape(v))
    console.print(table)


def _duration(seconds: float) -> str:
    if seconds < 120:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.1f} min" if seconds < 7200 else f"{seconds / 3600:.1f} h"


def _invalid(case_path: Path, err: Exception) -> None:
    err_console.print(f"[bold red]invalid case {case_path}:[/] {escape(str(err))}",
                      highlight=False)


def _wavemaker_rows(case, setup, case_path: Path) -> list[tuple[str, str]]:
    from .sph.wavemaker import check_piston_room, make_paddle, paddle_excursion, wave_summary

    with printed_warnings():
        try:
            paddle = make_paddle(case, setup)
            excursion = paddle_excursion(case, paddle)
            check_piston_room(case, setup, excursion)
            rows, _ = wave_summary(case, setup, paddle, excursion)
        except ValueError as err:
            _invalid(case_path, err)
            raise typer.Exit(2) from None
    return rows


def _source_rows(case, setup, ps, case_path: Path) -> list[tuple[str, str]]:
    from .sph.source_generation import source_zones, zone_summary

    try:
        zones = source_zones(case, setup)
    except ValueError as err:
        _invalid(case_path, err)
        raise typer.Exit(2) from None
    return [row for i, zone in enumerate(zones) for row in zone_summary(zone, i, setup, ps)]


def _check_wave_model(case, case_path: Path) -> None:
    setup = geometric_setup(case)
    try:
        x, depth = wave_model_grid(case, setup)
    except ValueError as err:
        _invalid(case_path, err)
        raise typer.Exit(2) from None
    s = case.wave_model
    dt = s.cflnumber * s.dx / np.sqrt(setup.g * depth.max())
    cost = estimate(case)
    steps, seconds = cost.steps, cost.seconds
    table = Table(title=f"{case_path}: {case.title} (wave model)", show_header=False)
    rows = [("cells", f"{len(x):,} of {s.dx:g} m"), ("layers", str(s.layers)),
            ("depth", f"{depth.min():.3g} .. {depth.max():.3g} m"),
            ("dt", f"{dt:.3e} s at most (CFL {s.cflnumber:g}, variable)"),
            ("estimated steps", f"{steps:,.0f} to tmax = {case.numerics.tmax:g} s"),
            ("estimated run time", _duration(seconds)),
            ("estimated memory", f"{cost.memory_bytes / 1e6:.0f} MB at the peak")]
    if s.incident is not None and s.incident.type == "regular":
        from .waves.dispersion import wavelength
        from .waves.paddle import check_regular_wave, ursell_number

        L = wavelength(s.incident.period, float(depth[0]), setup.g)
        rows += [("incident wave", f"H = {s.incident.height:g} m, T = {s.incident.period:g} s,"
                  f" L = {L:.3f} m, kd = {2 * np.pi / L * depth[0]:.3f}, Ursell = "
                  f"{ursell_number(s.incident.height, L, float(depth[0])):.2f}")]
        with printed_warnings():
            check_regular_wave(s.incident.height, s.incident.period, float(depth[0]),
                               s.incident.order, setup.g)
    elif s.incident is not None:
        from .waves.spectra import generated_band

        rows.append(("incident sea", generated_band(s.incident)))
    for k, v in rows:
        table.add_row(escape(k), escape(v))
    console.print(table)


def _check_hybrid(case, case_path: Path) -> None:
    """The joint, each part's size and estimated cost, and an all-SPH run of the same flume at
    the same dp for comparison (the measured split is in the run's run_summary.json)."""
    from .case.budget import estimate, hybrid_estimate
    from .coupling.hybrid import parts
    from .io.rundir import available_cores
    from .sph.speed_probe import PROBE_SECONDS, probe_ns_per_particle_step

    joint, wave_case, sph_case = parts(case)
    hybrid, wave, sph = hybrid_estimate(wave_case, sph_case)
    all_sph = estimate(case.model_copy(update={"solver": "sph"}))
    threads = case.numerics.threads or available_cores()
    ns = probe_ns_per_particle_step(threads)
    setup, ps = resolve(sph_case)
    c = case.coupling
    a, b = joint.zone
    rows = [("coupling", f"{c.method} at x = {c.x:g} m (depth {float(setup.depth(c.x)):.4g} "
             f"m), {'zone' if c.method == 'source' else 'recorded stretch'} {a:.4g} .. {b:.4g} "
             f"m, driven by {c.source}"),
            ("incident waves", f"T = {joint.period:.4g} s, L = {joint.wavelength:.4g} m at the "
             f"coupling point; records every {joint.interval:.4g} s")]
    if wave is not None:
        layers = case.wave_model.layers
        rows += [("wave model", f"x = {case.domain.x_min:g} .. {joint.wave_model_x_max:.4g} m "
                  f"(sponge {joint.absorber:.4g} m beyond the zone): {wave.units / layers:,.0f}"
                  f" cells x {layers} layers, {wave.steps:,.0f} steps, about "
                  f"{_duration(wave.seconds)}")]
    sph_seconds = sph.steps * len(ps.x) * ns * 1e-9
    rows += [("SPH", f"x = {joint.sph_x_min:.4g} .. {case.domain.x_max:g} m: {ps.n_fluid:,} "
              f"fluid + {ps.n_boundary:,} boundary particles at dp = {setup.dp:g} m, "
              f"{sph.steps:,.0f} steps, about {_duration(sph_seconds)} on {threads} threads "
              f"({ns:.0f} ns per particle-step measured now, {PROBE_SECONDS:g} s probe)"),
             ("all-SPH instead", f"x = {case.domain.x_min:g} .. {case.domain.x_max:g} m at the "
              f"same dp: about {all_sph.units:,.0f} particles, "
              f"{_duration(all_sph.steps * all_sph.units * ns * 1e-9)}")]
    hybrid_seconds = sph_seconds + (wave.seconds if wave is not None else 0.0)
    rows += [("cost split", f"the hybrid about {_duration(hybrid_seconds)}, "
              f"{all_sph.steps * all_sph.units * ns * 1e-9 / max(hybrid_seconds, 1e-9):.1f} "
              "times cheaper than all-SPH"),
             ("estimated memory", f"{hybrid.memory_bytes / 1e6:.0f} MB at the peak (the parts "
              f"run one after the other; all-SPH {all_sph.memory_bytes / 1e6:.0f} MB)")]
    table = Table(title=f"{case_path}: {case.title} (hybrid)", show_header=False)
    for k, v in rows:
        table.add_row(escape(k), escape(v))
    console.print(table)


@app.command()
def report(run_dir: Annotated[Path, typer.Argument(metavar="RUN_DIR")],
           output: Annotated[Path | None, typer.Option("-o", "--output",
                                                       help="default RUN_DIR/report.html")]
           = None) -> None:
    """Write a self-contained HTML report of a run (figures embedded, no network needed)."""
    from .report import write_report

    try:
        with printed_warnings():
            path = write_report(run_dir, output)
    except (FileNotFoundError, ValueError, CaseError) as err:
        err_console.print(f"cannot report on {run_dir}: {escape(str(err))}", highlight=False)
        raise typer.Exit(2) from None
    console.print(f"wrote {path}")


@app.command()
def animate(run_dir: Annotated[Path, typer.Argument(metavar="RUN_DIR")],
            field: Annotated[str, typer.Option(help="velocity or pressure")] = "velocity",
            fps: Annotated[int, typer.Option(min=1, help="frames per second")] = 10,
            output: Annotated[Path | None, typer.Option(
                "-o", "--output", help="default RUN_DIR/animation_FIELD.mp4 (.gif without ffmpeg)")]
            = None) -> None:
    """Animate the particle snapshots, or a wave-model run's surface and velocity profiles
    (MP4 with ffmpeg, GIF otherwise)."""
    from .report.animation import write_animation

    try:
        path = write_animation(run_dir, output, field, fps)
    except (FileNotFoundError, ValueError) as err:
        err_console.print(f"cannot animate {run_dir}: {escape(str(err))}", highlight=False)
        raise typer.Exit(2) from None
    console.print(f"wrote {path}")


@app.command("export-swash")
def export_swash_command(case_path: Annotated[Path, typer.Argument(metavar="CASE")],
                         out_dir: Annotated[Path, typer.Argument(metavar="DIR")]) -> None:
    """Write a SWASH command file and bottom file for the case's wave-model set-up."""
    from .io.swash import export_swash

    case = _load(case_path)
    try:
        path = export_swash(case, out_dir)
    except ValueError as err:
        err_console.print(f"cannot export {case_path}: {escape(str(err))}", highlight=False)
        raise typer.Exit(2) from None
    console.print(f"wrote {path} and {path.parent / 'bottom.txt'}")


@app.command()
def run(case_path: Annotated[Path | None, typer.Argument(metavar="CASE")] = None,
        output: Annotated[Path | None, typer.Option("-o", "--output", help="run directory")]
        = None,
        resume: Annotated[Path | None, typer.Option(help="continue the killed run in RUN_DIR")]
        = None,
        overwrite: Annotated[bool, typer.Option(help="replace the results in the run directory")]
        = False,
        threads: Annotated[int | None, typer.Option(
            min=1, help="OpenMP threads (default numerics.threads, else the cores this "
            "process may use)")] = None,
        quiet: Annotated[bool, typer.Option(help="no progress bar")] = False,
        force: Annotated[bool, typer.Option(
            help="run a case estimated to take days (never one beyond the memory)")]
        = False) -> None:
    """Run a case (SPH or the wave model) into a run directory, or --resume a killed run."""
    from .io.rundir import RESOLVED_CASE, RunDirExists, load_run_case, resolved_case_text
    from .runs import open_run

    if resume is not None:
        try:
            stored = load_run_case(resume)
            if case_path is not None and resolved_case_text(_load(case_path, force)) != \
                    resolved_case_text(stored):
                raise CaseError(f"{case_path} differs from the case the run was started with "
                                f"({resume / RESOLVED_CASE}); resume without CASE, or start "
                                "a new run of it with -o")
            sim = open_run(stored, resume, resume=True, threads=threads)
        except (FileNotFoundError, RunDirExists, CaseError) as err:
            err_console.print(f"cannot resume {resume}: {escape(str(err))}", highlight=False)
            raise typer.Exit(2) from None
    elif case_path is not None:
        case = _load(case_path, force)
        run_dir = output if output is not None else Path("runs") / case_path.stem
        try:
            sim = open_run(case, run_dir, overwrite=overwrite, threads=threads)
        except (RunDirExists, ValueError) as err:
            err_console.print(escape(str(err)), highlight=False)
            raise typer.Exit(2) from None
    else:
        err_console.print("give a CASE file to run, or --resume RUN_DIR")
        raise typer.Exit(2)

    tmax = sim.case.numerics.tmax
    if quiet:
        summary = sim.run()
    else:
        columns = (TextColumn("[bold]t = {task.fields[t]:.4f} s"), BarColumn(),
                   TextColumn("{task.fields[rate]:.0f} steps/s"), TimeRemainingColumn())
        with Progress(*columns, console=console) as bar:
            task = bar.add_task("run", total=tmax, t=sim.time, rate=0.0, completed=sim.time)

            def report(t, _tmax, _steps, rate):
                bar.update(task, completed=min(t, tmax), t=t, rate=rate)

            summary = sim.run(progress=report)
    console.print(f"{sim.run_dir}: {summary.line()}")
