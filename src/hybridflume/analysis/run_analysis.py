"""Analysis of a run directory: every gauge's record turned into the numbers engineers report.

From the resolved case and `gauges.nc` alone (DESIGN.md section 1), over an analysis window:
- elevation gauges: spectrum (Welch) and its parameters, zero-crossing statistics, and for a
  regular wavemaker Taylor statistics against Stokes 2nd order in the paddle's phase;
- reflection: the elevation gauges named (default: all, when they stand on one depth), by
  Goda & Suzuki (2), Mansard & Funke (3) or Zelt & Skjelbreia (more);
- force gauges: events above a threshold (default mean + 3 std), peaks, impulses;
- overtopping gauges: mean discharge, individual volumes, and EurOtop's estimate for the
  structure behind the section from Hm0 and Tm-1,0 at a toe gauge;
- run-up gauges: the highest waterline, the run-up maxima (one per wave) and the level
  exceeded by 2 % of them, and EurOtop's Ru2% for the dike from the same toe gauge.
The default window starts when the waves are fully generated at the farthest elevation gauge:
the ramp time plus the travel at the group velocity of the peak period.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import xarray as xr

from ..case.schema import Case, Dike, VerticalWall
from ..case.setup import Setup, load_run_setup
from ..io.rundir import GAUGES, SUMMARY, load_run_case, results_dir
from ..sph.source_generation import generated_target
from ..waves.dispersion import group_velocity_ratio, wavenumber
from .forces import force_events
from .overtopping import eurotop_dike, eurotop_vertical_wall, mean_discharge, overtopping_volumes
from .reflection import reflection_analysis
from .runup import eurotop_runup, exceedance_level, runup_maxima
from .spectral import spectral_parameters, variance_spectrum
from .taylor import taylor_statistics
from .zero_crossing import wave_statistics


@dataclass
class RunAnalysis:
    """Results of :func:`analyse_run`: a JSON-ready summary plus tables as xarray objects."""

    summary: dict
    spectra: xr.Dataset
    tables: dict[str, xr.Dataset] = field(default_factory=dict)

    def write(self, out_dir: str | Path) -> list[Path]:
        """summary.json, spectra.csv and one CSV per table into out_dir; returns the paths."""
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        paths = [out / "summary.json"]
        paths[0].write_text(json.dumps(self.summary, indent=2, default=float) + "\n")
        if self.spectra.data_vars:
            paths.append(out / "spectra.csv")
            self.spectra.to_dataframe().to_csv(paths[-1])
        for name, table in self.tables.items():
            paths.append(out / f"{name}.csv")
            table.to_dataframe().to_csv(paths[-1])
        return paths


def wave_period(case: Case) -> tuple[float | None, float, float | None]:
    """(period or Tp, ramp time, height or Hm0) of the case's generated waves, if any."""
    src = case.generator if case.generator is not None else (
        case.wave_model.incident if case.wave_model is not None else None)
    if src is None:
        return None, 0.0, None
    period = src.period if src.period is not None else src.tp
    height = src.height if src.height is not None else src.hm0
    return period, src.ramp, height


def default_start(case: Case, setup: Setup) -> float:
    """Ramp time plus the group travel time to the farthest elevation gauge."""
    period, ramp, _ = wave_period(case)
    xs = [g.x for g in case.gauges if g.kind == "elevation"]
    if period is None or not xs:
        return 0.0
    sources = [sg.x for sg in case.source_generation]
    x0 = setup.piston_x if setup.piston_x is not None else (
        sources[0] if sources else setup.x_min)
    depth = float(min(setup.depth(np.array([x0, *xs]))))
    k = wavenumber(2 * np.pi / period, depth, setup.g)
    cg = group_velocity_ratio(k * depth) * 2 * np.pi / period / k
    return float(ramp + (max(xs) - x0) / cg)


def analyse_run(run_dir: str | Path, start: float | None = None, end: float | None = None,
                reflection_gauges: list[str] | None = None, toe_gauge: str | None = None,
                force_threshold: float | None = None) -> RunAnalysis:
    """Analyse the run in run_dir over [start, end] (defaults: see the module docstring); of a
    hybrid run, its SPH part (the wave model's gauges are in its wave_model/ folder)."""
    top, run_dir = Path(run_dir), results_dir(run_dir)
    case = load_run_case(run_dir)
    setup = load_run_setup(run_dir, case)
    with xr.open_dataset(run_dir / GAUGES, decode_times=False) as ds:
        ds = ds.load()
    t = ds["time"].values
    if len(t) < 8:
        raise ValueError(f"{run_dir / GAUGES} holds {len(t)} samples; the run is too short to "
                         "analyse (run it longer or lower output.gauge_interval)")
    developed_from = default_start(case, setup)
    start = developed_from if start is None else start
    end = float(t[-1]) if end is None else end
    if start >= end or start >= t[-1]:
        warnings.warn(f"analysis window starts at {start:.2f} s, after the record "
                      f"({t[-1]:.2f} s); the whole record is analysed instead", stacklevel=2)
        start = float(t[0])
    dt = float(np.median(np.diff(t)))
    grid = np.arange(start, end + 0.5 * dt, dt)
    series = {name: np.interp(grid, t, ds[name].values) for name in ds.data_vars
              if ds[name].dims == ("time",) and np.isfinite(ds[name].values).any()}
    summary = {"run_dir": str(run_dir), "title": case.title, "solver": case.solver,
               "window": [float(grid[0]), float(grid[-1])], "sample_interval": dt}
    runner = _Analysis(case, setup, grid, series, summary)
    spectra = runner.elevation()
    if grid[0] >= developed_from - 1e-9:
        runner.reflection(reflection_gauges)
        runner.taylor()
    else:
        # Before the ramp and the travel time the gauges see still water or the front, not
        # the generated waves: Kr and the Taylor statistics against theory mean nothing.
        note = (f"not computed: the window starts at {grid[0]:.2f} s, before the waves are "
                f"developed at the farthest gauge ({developed_from:.2f} s: ramp + travel at "
                "the group velocity); run longer or give --start")
        summary["reflection"] = summary["taylor_vs_stokes2"] = note
    runner.forces(force_threshold)
    runner.overtopping(toe_gauge)
    runner.runup(toe_gauge)
    cost = top / SUMMARY
    if cost.exists():
        summary["run_cost"] = json.loads(cost.read_text())
    return RunAnalysis(summary, spectra, runner.tables)


class _Analysis:
    """The steps of :func:`analyse_run`, sharing the window's resampled series."""

    def __init__(self, case: Case, setup: Setup, t: np.ndarray, series: dict, summary: dict):
        self.case, self.setup, self.t, self.series, self.summary = case, setup, t, series, summary
        self.tables: dict[str, xr.Dataset] = {}
        self.elevation_gauges = [g for g in case.gauges if g.kind == "elevation"
                                 and f"{g.name}_eta" in series]

    def elevation(self) -> xr.Dataset:
        fs = 1.0 / (self.t[1] - self.t[0])
        spectra, rows = {}, {}
        for g in self.elevation_gauges:
            eta = self.series[f"{g.name}_eta"]
            s = variance_spectrum(eta, fs, nperseg=min(len(eta), 4 * int(round(fs * self.tp))))
            spectra[g.name] = s
            p = spectral_parameters(s, fmin=0.5 / self.tp, fmax=3.0 / self.tp)
            try:
                zc = wave_statistics(self.t, eta).__dict__
            except ValueError:
                zc = {}
            rows[g.name] = {"x": g.x, **{f"spectral_{k}": v for k, v in p.__dict__.items()},
                            **{f"zero_crossing_{k}": v for k, v in zc.items()}}
        self.summary["elevation"] = rows
        if rows:
            keys = sorted({k for r in rows.values() for k in r})
            self.tables["waves"] = xr.Dataset(
                {k: ("gauge", [rows[g].get(k, np.nan) for g in rows]) for k in keys},
                coords={"gauge": list(rows)})
        if not spectra:
            return xr.Dataset()
        return xr.Dataset({name: s.rename(None) for name, s in spectra.items()})

    @cached_property
    def tp(self) -> float:
        """The generated period (Tp), else the peak of the first elevation gauge's spectrum."""
        period, _, _ = wave_period(self.case)
        if period is not None:
            return period
        eta = self.series[f"{self.elevation_gauges[0].name}_eta"]
        s = variance_spectrum(eta, 1.0 / (self.t[1] - self.t[0]))
        return 1.0 / float(s["f"].values[1:][np.argmax(s.values[1:])])

    def reflection(self, names: list[str] | None) -> None:
        gauges = self.elevation_gauges if names is None else [
            g for g in self.elevation_gauges if g.name in names]
        if names is not None and len(gauges) != len(names):
            known = [g.name for g in self.elevation_gauges]
            raise ValueError(f"reflection gauges {names}: not all are elevation gauges of the "
                             f"run; choose from {known}")
        depths = [float(self.setup.depth(g.x)) for g in gauges]
        if len(gauges) < 2 or (names is None and np.ptp(depths) > 1e-6):
            self.summary["reflection"] = None
            return
        method = {2: "goda_suzuki", 3: "mansard_funke"}.get(len(gauges), "zelt_skjelbreia")
        order = np.argsort([g.x for g in gauges])
        eta = np.array([self.series[f"{gauges[i].name}_eta"] for i in order])
        x = np.array([gauges[i].x for i in order])
        tp = self.tp
        ds = reflection_analysis(eta, x, 1.0 / (self.t[1] - self.t[0]), float(np.mean(depths)),
                                 method, fmin=0.5 / tp, fmax=3.0 / tp, g=self.setup.g)
        self.summary["reflection"] = {"gauges": [gauges[i].name for i in order], **ds.attrs}
        self.tables["reflection"] = ds

    def taylor(self) -> None:
        w = self.case.generator
        if w is None or w.type != "regular":
            return
        wave = generated_target(self.case, self.setup)
        rows = {}
        for g in self.elevation_gauges:
            ts = taylor_statistics(self.series[f"{g.name}_eta"], wave.eta(g.x, self.t))
            rows[g.name] = ts.__dict__
        for g in self.case.gauges:
            if g.kind == "velocity" and f"{g.name}_u" in self.series:
                u, v = wave.velocity(g.x, g.z - self.setup.still_water_level, self.t)
                rows[f"{g.name}_u"] = taylor_statistics(self.series[f"{g.name}_u"], u).__dict__
                rows[f"{g.name}_w"] = taylor_statistics(self.series[f"{g.name}_w"], v).__dict__
        self.summary["taylor_vs_stokes2"] = rows
        if rows:
            self.tables["taylor"] = xr.Dataset(
                {k: ("series", [r[k] for r in rows.values()]) for k in next(iter(rows.values()))},
                coords={"series": list(rows)})

    def forces(self, threshold: float | None) -> None:
        rows = {}
        for g in (g for g in self.case.gauges if g.kind == "force"):
            f = self.series[f"{g.name}_fx"]
            level = float(f.mean() + 3 * f.std()) if threshold is None else threshold
            ev = force_events(self.t, f, level)
            rows[g.name] = {"threshold": level, "events": len(ev), "max": float(f.max()),
                            "min": float(f.min()),
                            "F1/10": ev.highest_mean(0.1) if len(ev) else None,
                            "max_impulse": float(ev.impulse.max()) if len(ev) else None}
            self.tables[f"force_events_{g.name}"] = xr.Dataset(
                {k: ("event", getattr(ev, k)) for k in ("start", "end", "peak", "impulse")},
                coords={"peak_time": ("event", ev.peak_time)})
        self.summary["forces"] = rows

    def overtopping(self, toe_gauge: str | None) -> None:
        rows = {}
        for g in (g for g in self.case.gauges if g.kind == "overtopping"):
            v = self.series[f"{g.name}_volume"]
            dp2 = self.setup.particle_volume or 0.0
            period, _, _ = wave_period(self.case)
            starts, volumes = overtopping_volumes(self.t, v, min_volume=2 * dp2,
                                                  gap=0.25 * (period or 1.0))
            q = mean_discharge(self.t, v)
            rows[g.name] = {"mean_q_l_per_s_per_m": 1e3 * q, "events": len(volumes),
                            "max_volume_l_per_m": 1e3 * float(volumes.max()) if len(volumes)
                            else 0.0, "eurotop": self._eurotop(g, toe_gauge)}
            self.tables[f"overtopping_{g.name}"] = xr.Dataset(
                {"volume": ("event", volumes)}, coords={"start": ("event", starts)})
        self.summary["overtopping"] = rows

    def runup(self, toe_gauge: str | None) -> None:
        rows = {}
        for g in (g for g in self.case.gauges if g.kind == "runup"):
            level = self.series.get(f"{g.name}_level")
            if level is None:  # dry at its start the whole window
                rows[g.name] = None
                continue
            maxima = runup_maxima(self.t, level)
            rows[g.name] = {"max_m": float(np.nanmax(level)), "events": len(maxima),
                            "ru2_m": exceedance_level(maxima) if len(maxima) else None,
                            "eurotop": self._eurotop_runup(toe_gauge)}
            self.tables[f"runup_{g.name}"] = xr.Dataset({"maximum": ("event", maxima)})
        self.summary["runup"] = rows

    def _toe_waves(self, toe_gauge: str | None) -> tuple | None:
        """(structure, toe gauge, Hm0, Tm-1,0) at the toe of the case's dike or wall, from the
        named elevation gauge or the farthest one seaward of the toe; None without either."""
        structure = next((s for s in self.case.structures if isinstance(s, Dike | VerticalWall)),
                         None)
        waves = self.summary.get("elevation", {})
        if structure is None or not waves:
            return None
        toe_x = structure.toe_x if isinstance(structure, Dike) else structure.x
        if toe_gauge is None:
            seaward = [g for g in self.elevation_gauges if g.x < toe_x]
            if not seaward:
                return None
            toe_gauge = max(seaward, key=lambda g: g.x).name
        if toe_gauge not in waves:
            raise ValueError(f"toe gauge {toe_gauge!r}: no such elevation gauge; choose from "
                             f"{list(waves)}")
        hm0, tm_10 = waves[toe_gauge]["spectral_hm0"], waves[toe_gauge]["spectral_tm_10"]
        if not (hm0 > 0 and np.isfinite(tm_10)):  # no waves at the toe in the window
            return None
        return structure, toe_gauge, hm0, tm_10

    def _regular_note(self) -> str:
        return "" if self.case.generator is None or self.case.generator.type == "irregular" \
            else "EurOtop is fitted to irregular seas; for regular waves it is only indicative"

    def _eurotop(self, gauge, toe_gauge: str | None) -> dict | None:
        toe = self._toe_waves(toe_gauge)
        if toe is None:
            return None
        structure, toe_gauge, hm0, tm_10 = toe
        rc = structure.top() - self.setup.still_water_level
        g = self.setup.g
        est = eurotop_dike(hm0, tm_10, rc, structure.slope, g=g) \
            if isinstance(structure, Dike) else eurotop_vertical_wall(hm0, rc, g)
        q, low, high = est.in_litres()
        return {"structure": structure.name, "toe_gauge": toe_gauge, "hm0": hm0,
                "tm_10": tm_10, "rc": rc, "formula": est.formula, "q_l_per_s_per_m": q,
                "band_90_l_per_s_per_m": [low, high], "note": self._regular_note()}

    def _eurotop_runup(self, toe_gauge: str | None) -> dict | None:
        toe = self._toe_waves(toe_gauge)
        if toe is None or not isinstance(toe[0], Dike):
            return None
        structure, toe_gauge, hm0, tm_10 = toe
        return {"structure": structure.name, "toe_gauge": toe_gauge, "hm0": hm0,
                "tm_10": tm_10, "formula": "EurOtop (2018) eqs. 5.1-5.2, smooth slope",
                "ru2_m": eurotop_runup(hm0, tm_10, structure.slope, g=self.setup.g),
                "note": self._regular_note()}
