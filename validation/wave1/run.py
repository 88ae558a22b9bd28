"""Seed appendix D Wave #1 in SPH (Altomare et al. 2017): regular and irregular generation.

    python validation/wave1/run.py regular DP [TMAX] [key=value ...]   # [numerics] overrides
    python validation/wave1/run.py irregular DP ORDER [TMAX] [hm0=M] [tank=L] [key=value ...]
    python validation/wave1/run.py irregular-so-far DP ORDER TMAX [END] [hm0=M] [tank=L] [...]
    python validation/wave1/run.py bichromatic DP   # a small wave beside a large one, and alone

regular: H = 0.15 m, T = 2 s, d = 0.66 m, damping zone 11-15.5 m (the paper's tank); prints the
wave height at WG1-3 and at gauges along the tank (the decay per wavelength), Taylor statistics
against Stokes 2nd order and the stream-function wave at WG1-3 and VG over the last whole
periods, and the damping zone's reflection coefficient (Mansard & Funke over WG1-3).
`validation/wave2/run.py` runs Wave #2 through the same `regular`.

irregular: JONSWAP Hm0 = 0.15 m, Tp = 2 s, gamma 3.3, 64 components (energy_stretched, seed 1)
in a 30 m tank with a damping zone from 26 m, to TMAX (default 40 s). Prints Hm0 and Tp at WG1-3
from 8 s to TMAX, against the nominal values and, over the same window (a finite record of a
random sea does not hold Hm0 = 0.15 m), against the paddle's linear target series at the gauge
and against the nonlinear reference (the wave model driven by the same components, the sea
without SPH's numerics), the incident Hm0 (Mansard & Funke over WG1-3) against both, the energy
ratio measured / reference in frequency bands (WG1-3 together, and against the target series the
peak band at every gauge along the tank, with its decay per wavelength), and the low-frequency
(f < fp/2) elevation at 2, 6.5 and 10 m against Hasselmann's bound long wave and, for order 1,
the bound wave plus the parasitic free long wave, over the window before the first free long
wave from the paddle returns from the end wall. With both orders' runs present it compares their
low-frequency variance (measured and predicted) and their difference against the parasitic wave.
Near the paddle the parasitic wave is nearly in anti-phase with the bound wave, so there the
order-1 run holds less low-frequency energy than the order-2 run; the two come into phase
further along (predicted variance order 1 / order 2: 0.29 at 2 m, 1.12 at 6.5 m, 2.77 at 10 m in
these windows).
hm0= scales the sea (the same seed and spectrum shape); tank=15.5 is the paper's tank with its
damping zone from 11 m, where the long waves are back from the end wall too soon to compare;
any other key=value overrides [numerics] as for regular (coefh=1.5).

Runs go into runs/ next to this script (gauges in NetCDF, checkpoints): running the same command
again continues a killed run. They are not committed. irregular-so-far reports an irregular run's
record up to END (default: as far as it is written) without running it, for a run that spans
sessions or to compare runs over the same window.

bichromatic: a 20 mm wave at 0.67 Hz beside a 75 mm one at 0.5 Hz, and each alone, from a
first-order piston in a 10 m flume, in SPH and in the wave model: the sea's own nonlinearity,
which takes energy out of the irregular sea's 0.55-0.75 Hz band in both models alike.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import xarray as xr

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "tests"))
from hybridflume.analysis.reflection import reflection_analysis  # noqa: E402
from hybridflume.analysis.spectral import (  # noqa: E402
    harmonic_fit,
    spectral_parameters,
    variance_spectrum,
)
from hybridflume.analysis.zero_crossing import individual_waves  # noqa: E402
from hybridflume.case.schema import validate_case  # noqa: E402
from hybridflume.case.setup import resolve_setup  # noqa: E402
from hybridflume.io.checkpoint import CHECKPOINT  # noqa: E402
from hybridflume.io.rundir import GAUGES  # noqa: E402
from hybridflume.sph.run import SPHRun  # noqa: E402
from hybridflume.sph.wavemaker import make_paddle  # noqa: E402
from hybridflume.waves.bound import bound_long_wave  # noqa: E402
from hybridflume.waves.dispersion import G, wavelength, wavenumber  # noqa: E402
from hybridflume.waves.kinematics import irregular_kinematics  # noqa: E402
from hybridflume.waves.paddle import (  # noqa: E402
    IrregularPaddle,
    biesel_height_to_stroke,
    subharmonic_stroke,
)
from hybridflume.waves.spectra import Components  # noqa: E402
from hybridflume.waves2dv import NonHydrostaticFlume  # noqa: E402
from test_wave_generation_sph import (  # noqa: E402
    SAMPLE,
    StreamFunctionWave,
    first_harmonic,
    wave_report,
)

from conftest import WAVE1, PaperWave, paper_wave_case, wave1_case  # noqa: E402

ALONG = (1.0, 2.0, 3.0, 4.0, 5.0, 8.0, 9.0, 10.0)
SEA_BANDS = (0.25, 0.4, 0.55, 0.75, 1.0, 1.5)  # [Hz]; fp = 0.5 Hz
SEA_FROM = 8.0  # [s]: the irregular sea is developed at 10 m (peak components) from here on
LONG_WAVE_CUTOFF = 0.25  # [Hz], fp / 2
INCIDENT_FMAX = 1.1  # [Hz]: WG2-WG3 and WG1-WG2 are half a wavelength apart at 1.14 and 1.25 Hz
# Where the long waves are compared. Near the paddle a first-order paddle's parasitic free long
# wave is nearly in anti-phase with the bound wave; it comes into phase over the beat length
# 2 pi / (k_bound - k_free), ~100 m at 0.1 Hz: at 2 m the order-1 run is predicted to hold less
# low-frequency energy than the order-2 run, at 10 m more (module docstring).
LONG_WAVE_GAUGES = (2.0, 6.5, 10.0)  # [m]
LONG_WAVE_RECORD = 10.0  # [s]: two periods of 0.2 Hz, the least record they are compared over
IRREGULAR_TANK = 30.0  # [m], a damping zone over its last 4 m; tank= on the command line
HM0 = 0.15  # [m], the irregular Wave #1 of the paper; hm0= on the command line scales it
# The nonlinear reference. A sea this steep is not the linear sum of its components: beside the
# peak waves the 0.55-1 Hz components come out lower (a 20 mm 0.67 Hz wave is 18.9 mm 1 m out
# beside a 75 mm 0.5 Hz one and 19.9 mm alone, in the wave model and in SPH alike: `bichromatic`)
# and the sum-frequency waves add energy at 1-1.5 Hz. The non-hydrostatic wave model driven at
# x = 0 by the paddle's components gives that sea without SPH's numerics. Converged: Hm0 at WG1-3
# within 0.1 point from 3 to 8 layers; 0.5-0.6, 0.3, 0.1-0.2 point from dx 20 to 10 to 5 to 2.5 mm.
REFERENCE_LAYERS = 5
REFERENCE_DX = 0.005  # [m]
REFERENCE_FLUME = 45.0  # [m]: with a 15 m sponge at its end nothing is back at 10 m by 22 s
REFERENCE_SPONGE = 15.0  # [m]
REFERENCE = "wave_model_reference.nc"  # kept in the SPH run's directory
# `bichromatic`: the small wave of 0.55-0.75 Hz the sea loses, beside a peak wave and alone.
BICHROMATIC = {"pair": ((0.5, 0.075), (2 / 3, 0.02)), "small": ((2 / 3, 0.02),),
               "large": ((0.5, 0.075),)}  # (f [Hz], amplitude [m]) per wave
BICHROMATIC_GAUGES = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0)  # [m]
BICHROMATIC_RAMP = 4.0  # [s]
BICHROMATIC_WINDOW = (9.0, 15.0)  # [s]: 6 s, a common period; the waves are at 5 m by 9 s


def run_resumable(case, run_dir: Path) -> tuple[np.ndarray, dict[str, np.ndarray], float]:
    """Run into run_dir (gauges flushed, checkpoints), continuing a killed run found there, so a
    run longer than a session is not lost; returns (t, {variable: series}, wall seconds)."""
    resume = (run_dir / CHECKPOINT).exists()
    sim = SPHRun(case, run_dir, resume=resume, overwrite=not resume)
    summary = sim.run()
    return *read_gauges(run_dir), summary.wall_seconds


def read_gauges(run_dir: Path) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """A run's gauge records as written so far: (t, {variable: series})."""
    with xr.open_dataset(run_dir / GAUGES, decode_times=False) as ds:
        return ds["time"].values, {v: ds[v].values for v in ds.data_vars}


def first_harmonic_decay(t, series, window, xs, wave: PaperWave
                         ) -> tuple[np.ndarray, float, float]:
    """First-harmonic amplitude at each x, its exponential decay per wavelength [-] along the
    tank, and the slope of its phase against the linear wavenumber [-]."""
    amplitude, phase = first_harmonic(t, [series[name] for name in xs.values()], window,
                                      wave.period)
    x = np.array(list(xs))
    length = wavelength(wave.period, wave.depth)
    decay = 1.0 - np.exp(np.polyfit(x, np.log(amplitude), 1)[0] * length)
    k_slope = np.polyfit(x, np.unwrap(phase), 1)[0]
    return amplitude, decay, k_slope * length / (2 * np.pi) - 1.0


def overrides_from(words: list[str]) -> dict:
    """[numerics] overrides from key=value words (a number, or a word as pressure_gradient=kgc)."""
    overrides = {}
    for key, value in (word.split("=") for word in words):
        try:
            overrides[key] = float(value)
        except ValueError:
            overrides[key] = value
    return overrides


def run_name(prefix: str, numerics: dict) -> str:
    """A run directory's name: prefix and the [numerics] overrides, so each set has its own."""
    return "_".join([prefix] + [f"{k}{v:g}" if isinstance(v, float) else f"{k}{v}"
                                for k, v in sorted(numerics.items())])


def regular(wave: PaperWave, dp: float, tmax: float, runs: Path, along: tuple[float, ...],
            **numerics) -> Path:
    """Run (or continue) one regular PaperWave at dp, print its report and return its run
    directory."""
    data = paper_wave_case(wave, dp=dp, tmax=tmax, **numerics)
    data["gauges"] += [{"name": f"x{x:g}", "kind": "elevation", "x": x} for x in along]
    data["output"]["snapshot_interval"] = tmax  # the gauges are what is analysed
    run_dir = runs / run_name(f"regular_dp{dp:g}", numerics)
    t, series, wall = run_resumable(validate_case(data), run_dir)
    periods = int((tmax - wave.developed_from) // wave.period)
    window = (tmax - wave.period * periods, tmax)
    report = wave_report(t, series, window, wave)
    print(f"H = {wave.height:g} m, T = {wave.period:g} s, d = {wave.depth:g} m: dp = {dp:g} m "
          f"(H/dp = {wave.height / dp:.1f}) {numerics}, window {window} s, {wall:.0f} s wall")
    for i in range(3):
        r = report[f"wg{i + 1}"]
        ts = r["taylor"]
        print(f"  WG{i + 1}: H = {r['H']:.4f} m ({100 * (r['H'] / wave.height - 1):+.1f} %), "
              f"R = {ts.correlation:.3f}, E'n = {ts.normalised_crmsd:.3f}, std_n = "
              f"{ts.normalised_std:.3f}")
    for name in ("vg_u", "vg_w"):
        ts = report[name]
        print(f"  {name}: R = {ts.correlation:.3f}, E'n = {ts.normalised_crmsd:.3f}, std_n = "
              f"{ts.normalised_std:.3f}")
    print(f"  Kr = {report['Kr']:.3f}, incident H = {report['H_incident']:.4f} m")
    nonlinear = wave_report(t, series, window, wave, theory=StreamFunctionWave(wave))
    print("  against the stream-function wave (R / E'n / std_n): " + ", ".join(
        f"{name.upper()} {ts.correlation:.3f} / {ts.normalised_crmsd:.3f} / "
        f"{ts.normalised_std:.3f}" for name, ts in
        [(f"wg{i + 1}", nonlinear[f"wg{i + 1}"]["taylor"]) for i in range(3)]
        + [("vg_u", nonlinear["vg_u"]), ("vg_w", nonlinear["vg_w"])]))
    grid = np.arange(*window, SAMPLE)
    heights = []
    for x in along:
        h, _ = individual_waves(grid, np.interp(grid, t, series[f"x{x:g}_eta"]))
        heights.append(h.mean())
    print("  H along the tank: " + ", ".join(f"x = {x:g}: {h:.4f}" for x, h in
                                             zip(along, heights, strict=True)))
    xs = dict(sorted({**{x: f"x{x:g}_eta" for x in along},
                      **{x: f"wg{i + 1}_eta" for i, x in enumerate(wave.gauges)}}.items()))
    amplitude, decay, k_error = first_harmonic_decay(t, series, window, xs, wave)
    print("  first harmonic [mm]: " + ", ".join(f"x = {x:g}: {1000 * a:.1f}" for x, a in
                                              zip(xs, amplitude, strict=True)))
    print(f"  first harmonic decay {100 * decay:.1f} % per wavelength; wavenumber "
          f"{100 * k_error:+.1f} % against linear theory")
    return run_dir


def bichromatic(dp: float) -> None:
    """A small wave beside a large one (BICHROMATIC), and each alone, from a first-order piston
    in SPH and from the wave model's boundary (the nonlinear reference's settings): the
    amplitudes at each gauge, fitted at the pair's frequencies, harmonics and sum and
    difference over BICHROMATIC_WINDOW."""
    runs = HERE / "runs"
    runs.mkdir(exist_ok=True)
    for name, waves in BICHROMATIC.items():
        f, a = (np.array(column) for column in zip(*waves, strict=True))
        components = Components(f, np.zeros_like(f), a, np.zeros_like(f))
        paddle = IrregularPaddle(components, WAVE1.depth, BICHROMATIC_RAMP)
        motion = runs / f"bichromatic_{name}.txt"
        times = np.arange(0.0, BICHROMATIC_WINDOW[1] + 0.01, 0.005)
        np.savetxt(motion, np.column_stack([times, paddle.displacement(times)]))
        data = wave1_case(dp=dp, tmax=BICHROMATIC_WINDOW[1], length=10.0, damping_x0=6.0)
        data["wavemaker"] = {"type": "series", "x": 0.0, "file": str(motion)}
        data["gauges"] = [{"name": f"x{x:g}", "kind": "elevation", "x": x}
                          for x in BICHROMATIC_GAUGES]
        data["output"]["snapshot_interval"] = BICHROMATIC_WINDOW[1]
        t, series, wall = run_resumable(validate_case(data), runs / f"bichromatic_dp{dp:g}_{name}")
        model = wave_model_sea(components, BICHROMATIC_RAMP, BICHROMATIC_WINDOW[1],
                               BICHROMATIC_GAUGES)
        frequencies = sorted({*f, *(2 * f), *np.abs(f[:, None] + f[None, :]).ravel(),
                              *np.abs(f[:, None] - f[None, :]).ravel()} - {0.0})
        print(f"{name}: {', '.join(f'{fi:.3f} Hz {1000 * ai:g} mm' for fi, ai in waves)}; "
              f"dp = {dp:g} m, {wall:.0f} s wall; amplitude [mm] SPH / wave model at")
        for i, x in enumerate(BICHROMATIC_GAUGES):
            sph = harmonic_amplitudes(t, series[f"x{x:g}_eta"], frequencies)
            wm = harmonic_amplitudes(model["time"].values, model["eta"].values[:, i], frequencies)
            print(f"  x = {x:g} m: " + ", ".join(f"{fi:.3f} Hz {1000 * s:.1f} / {1000 * w:.1f}"
                                                 for fi, s, w in zip(frequencies, sph, wm,
                                                                     strict=True)))


def harmonic_amplitudes(t, eta, frequencies) -> np.ndarray:
    """Least-squares amplitudes of eta at the given frequencies over BICHROMATIC_WINDOW (one
    common period of them all, so the fit separates them exactly)."""
    keep = (t >= BICHROMATIC_WINDOW[0]) & (t <= BICHROMATIC_WINDOW[1])
    return harmonic_fit(t[keep], eta[keep], frequencies)[0]


def band_energy(eta: np.ndarray, edges=SEA_BANDS) -> np.ndarray:
    """Periodogram energy of a record in each frequency band [m^2 s]."""
    f = np.fft.rfftfreq(len(eta), SAMPLE)
    power = np.abs(np.fft.rfft(eta - eta.mean())) ** 2
    return np.array([power[(f >= lo) & (f < hi)].sum() for lo, hi in
                     zip(edges[:-1], edges[1:], strict=True)])


def irregular_case(dp: float, order: int, tmax: float, hm0: float = HM0,
                   tank: float = IRREGULAR_TANK, **numerics):
    """The irregular sea in a tank of length tank: the paper's damping zone (11-15.5 m) in the
    paper's tank, else one over the last 4 m (30 m: the long waves stay out of the windows);
    numerics overrides the [numerics] defaults."""
    damping_x0 = WAVE1.damping_x0 if tank == WAVE1.length else tank - 4.0
    data = wave1_case(dp=dp, tmax=tmax, length=tank, damping_x0=damping_x0, **numerics)
    data["wavemaker"] = {"type": "irregular", "x": 0.0, "hm0": hm0, "tp": 2.0, "gamma": 3.3,
                         "components": 64, "discretisation": "energy_stretched", "seed": 1,
                         "order": order, "ramp_time": 2.0}
    data["gauges"] += [{"name": f"x{x:g}", "kind": "elevation", "x": x}
                       for x in sorted({*LONG_WAVE_GAUGES, *ALONG}) if x not in WAVE1.gauges]
    data["output"]["snapshot_interval"] = tmax
    return validate_case(data)


def irregular_run_dir(dp: float, order: int, tmax: float, hm0: float = HM0,
                      tank: float = IRREGULAR_TANK, **numerics) -> Path:
    options = (f"_hm0_{hm0:g}" if hm0 != HM0 else "") + (f"_tank{tank:g}"
                                                         if tank != IRREGULAR_TANK else "")
    return HERE / "runs" / run_name(f"irregular_dp{dp:g}_order{order}_t{tmax:g}{options}",
                                    numerics)


def irregular(dp: float, order: int, tmax: float = 40.0, **options) -> None:
    case = irregular_case(dp, order, tmax, **options)
    run_dir = irregular_run_dir(dp, order, tmax, **options)
    t, series, wall = run_resumable(case, run_dir)
    print(f"irregular Wave #1 {options}, order {order}, dp = {dp:g} m, {wall:.0f} s wall")
    irregular_report(case, t, series, nonlinear_reference(case, run_dir))
    other = irregular_run_dir(dp, 3 - order, tmax, **options)
    if (other / GAUGES).exists():
        runs = ((t, series), read_gauges(other))
        compare_orders(irregular_case(dp, 1, tmax, **options),
                       *(runs if order == 1 else runs[::-1]))


def irregular_so_far(dp: float, order: int, tmax: float, end: float | None = None,
                     **options) -> None:
    """The report of an irregular run's record up to end, as far as it is written."""
    run_dir = irregular_run_dir(dp, order, tmax, **options)
    t, series = read_gauges(run_dir)
    keep = t <= (t[-1] if end is None else end)
    series = {name: values[keep] for name, values in series.items()}
    print(f"irregular Wave #1 {options}, order {order}, dp = {dp:g} m, the record to "
          f"{t[keep][-1]:.1f} s")
    case = irregular_case(dp, order, tmax, **options)
    irregular_report(case, t[keep], series, nonlinear_reference(case, run_dir))


def nonlinear_reference(case, run_dir: Path) -> tuple[np.ndarray, dict[float, np.ndarray]]:
    """The case's sea at its elevation gauges without SPH's numerics (`wave_model_sea` of the
    paddle's components), to the case's tmax; made once and kept in run_dir, remade when the
    REFERENCE settings have changed. Returns (t, {x: elevation})."""
    path = run_dir / REFERENCE
    settings = {"layers": REFERENCE_LAYERS, "dx": REFERENCE_DX, "flume": REFERENCE_FLUME,
                "sponge": REFERENCE_SPONGE}
    if path.exists():
        with xr.open_dataset(path, decode_times=False) as ds:
            stale = {k: ds.attrs.get(k) for k in settings} != settings
        if stale:
            path.unlink()
    if not path.exists():
        paddle = make_paddle(case, resolve_setup(case))
        xs = sorted(g.x for g in case.gauges if g.kind == "elevation")
        sea = wave_model_sea(paddle.components, paddle.ramp_time, case.numerics.tmax, xs,
                             paddle.order, paddle.min_difference_frequency)
        sea.attrs.update(settings)
        sea.to_netcdf(path)
    with xr.open_dataset(path, decode_times=False) as ds:
        return ds["time"].values, {float(x): ds["eta"].values[:, i]
                                   for i, x in enumerate(ds["x"].values)}


def wave_model_sea(components: Components, ramp_time: float, tmax: float, xs, order: int = 1,
                   min_difference_frequency: float = 0.0) -> xr.Dataset:
    """The elevation at xs [m] to tmax of the sea of these components on Wave #1's depth, from
    the non-hydrostatic wave model driven at x = 0 (the REFERENCE settings)."""
    incident = irregular_kinematics(components, WAVE1.depth, order, ramp_time=ramp_time,
                                    min_difference_frequency=min_difference_frequency)
    flume = NonHydrostaticFlume(np.full(round(REFERENCE_FLUME / REFERENCE_DX), WAVE1.depth),
                                REFERENCE_DX, REFERENCE_LAYERS, incident,
                                sponge_width=REFERENCE_SPONGE)
    return flume.run(tmax, xs, SAMPLE)[["eta"]]


def compare_orders(case, first, second) -> None:
    """The two orders' low-frequency energy at each long-wave gauge, measured against predicted
    (bound + parasitic for order 1, bound for order 2), and the order-1 run's long waves less the
    order-2 run's against the parasitic free long wave the 2nd-order correction cancels: the sea
    of both runs is the same, so this difference is the correction's effect alone."""
    paddle = make_paddle(case, resolve_setup(case))
    for x in long_wave_gauges(case):
        grid, low1 = measured_long_waves(paddle, *first, x, case.numerics.tmax,
                                         case.domain.x_max)
        _, low2 = measured_long_waves(paddle, *second, x, case.numerics.tmax, case.domain.x_max)
        bound, parasitic = predicted_long_waves(paddle, x, grid)
        diff = low1 - low2
        print(f"  x = {x:g} m, {grid[0]:.0f}-{grid[-1]:.1f} s, f < {LONG_WAVE_CUTOFF:g} Hz: "
              f"variance order 1 / order 2 {low1.var() / low2.var():.2f} (predicted "
              f"{(bound + parasitic).var() / bound.var():.2f}); order 1 less order 2: std "
              f"{1000 * diff.std():.2f} mm, the parasitic wave: std {1000 * parasitic.std():.2f} "
              f"mm, R {np.corrcoef(diff, parasitic)[0, 1]:.2f}, std of the difference "
              f"{1000 * (diff - parasitic).std():.2f} mm")


def irregular_report(case, t: np.ndarray, series: dict[str, np.ndarray],
                     reference: tuple[np.ndarray, dict[float, np.ndarray]]) -> None:
    """Hm0, Tp and band energies at WG1-3 against the target series and against the nonlinear
    reference (`nonlinear_reference`); long waves at LONG_WAVE_GAUGES against the bound wave and
    the bound + parasitic wave."""
    paddle = make_paddle(case, resolve_setup(case))
    hm0 = case.wavemaker.hm0
    tmax = min(case.numerics.tmax, t[-1])  # a run still going has a shorter record
    sea = np.arange(SEA_FROM, tmax, SAMPLE)

    # (measured, target series, nonlinear reference) elevation at each of WG1-3 over the window
    records = {x: (np.interp(sea, t, series[elevation_name(x)]), paddle.elevation(x, sea),
                   np.interp(sea, reference[0], reference[1][x])) for x in WAVE1.gauges}
    bands = np.zeros((3, len(SEA_BANDS) - 1))
    for i, x in enumerate(WAVE1.gauges):
        p, q, r = (spectral_parameters(variance_spectrum(e, 1 / SAMPLE, method="periodogram"),
                                       fmin=0.25, fmax=1.5) for e in records[x])
        print(f"  WG{i + 1}, {sea[0]:.0f}-{tmax:.1f} s: Hm0 = {p.hm0:.4f} m "
              f"({100 * (p.hm0 / hm0 - 1):+.1f} % of {hm0:g} m; target series {q.hm0:.4f} m: "
              f"{100 * (p.hm0 / q.hm0 - 1):+.1f} %; nonlinear reference {r.hm0:.4f} m: "
              f"{100 * (p.hm0 / r.hm0 - 1):+.1f} %), Tp = {p.tp_smoothed:.2f} s (target series "
              f"{q.tp_smoothed:.2f} s, nonlinear reference {r.tp_smoothed:.2f} s)")
        bands += [band_energy(e) for e in records[x]]
    incident_hm0(records)
    measured, target, nonlinear = bands
    print("  energy measured / target series / nonlinear reference, WG1-3 together: " + ", ".join(
        f"{lo:g}-{hi:g} Hz {m / tb:.3f} / {m / nb:.3f} ({100 * tb / target.sum():.0f} % of the "
        "target's energy)" for lo, hi, m, tb, nb in
        zip(SEA_BANDS[:-1], SEA_BANDS[1:], measured, target, nonlinear, strict=True)))
    along_the_tank(case, paddle, sea, t, series)
    for x in long_wave_gauges(case):
        grid, low = measured_long_waves(paddle, t, series, x, tmax, case.domain.x_max)
        bound, parasitic = predicted_long_waves(paddle, x, grid)
        expected = {"bound": bound, "bound + parasitic": bound + parasitic}
        print(f"  long waves at x = {x:g} m (f < {LONG_WAVE_CUTOFF:g} Hz, measured less the "
              f"linear sea), {grid[0]:.0f}-{grid[-1]:.1f} s: std {1000 * low.std():.2f} mm; "
              + "; ".join(f"{name}: std {1000 * e.std():.2f} mm, R "
                          f"{np.corrcoef(low, e)[0, 1]:.2f}, std of the difference "
                          f"{1000 * (low - e).std():.2f} mm" for name, e in expected.items()))


def incident_hm0(records: dict[float, tuple[np.ndarray, np.ndarray, np.ndarray]]) -> None:
    """Incident Hm0 (Mansard & Funke over WG1-3) measured, of the target series and of the
    nonlinear reference (records[x], the three at gauge x): the tank's reflection out of the
    comparison (in the paper's 15.5 m tank the damping zone's 3 % makes a standing pattern along
    the tank). The other two are incident only; their Kr is what the method reads into a short
    record of a random sea that has none."""
    measured, target, nonlinear = (reflection_analysis(
        np.array([records[x][i] for x in WAVE1.gauges]), WAVE1.gauges, 1 / SAMPLE, WAVE1.depth,
        fmin=SEA_BANDS[0], fmax=INCIDENT_FMAX).attrs for i in range(3))
    print(f"  incident (Mansard & Funke, WG1-3, {SEA_BANDS[0]:g}-{INCIDENT_FMAX:g} Hz): Hm0 = "
          f"{measured['Hm0_incident']:.4f} m, target series {target['Hm0_incident']:.4f} m: "
          f"{100 * (measured['Hm0_incident'] / target['Hm0_incident'] - 1):+.1f} %, nonlinear "
          f"reference {nonlinear['Hm0_incident']:.4f} m: "
          f"{100 * (measured['Hm0_incident'] / nonlinear['Hm0_incident'] - 1):+.1f} %; "
          f"Kr {measured['Kr']:.3f} (target series {target['Kr']:.3f}, nonlinear reference "
          f"{nonlinear['Kr']:.3f})")


def along_the_tank(case, paddle: IrregularPaddle, sea: np.ndarray, t, series) -> None:
    """Energy measured / target series in the peak band and in all of 0.4-1.5 Hz at every
    elevation gauge the record holds: where along the tank the sea loses or regains energy."""
    xs, peak, whole = [], [], []
    for gauge in sorted(case.gauges, key=lambda g: g.x):
        name = f"{gauge.name}_eta"
        if gauge.kind != "elevation" or name not in series:
            continue  # runs made before the gauges at ALONG were added lack them
        measured = band_energy(np.interp(sea, t, series[name]))
        target = band_energy(paddle.elevation(gauge.x, sea))
        xs.append(gauge.x)
        peak.append(measured[1] / target[1])
        whole.append(measured[1:].sum() / target[1:].sum())
    # The peak band's amplitude decay per wavelength at Tp, fitted over the gauges.
    slope = np.polyfit(xs, 0.5 * np.log(peak), 1)[0]
    decay = 1.0 - np.exp(slope * wavelength(case.wavemaker.tp, WAVE1.depth))
    print(f"  energy measured / target series along the tank, {SEA_BANDS[1]:g}-{SEA_BANDS[2]:g}"
          f" Hz / {SEA_BANDS[1]:g}-{SEA_BANDS[-1]:g} Hz: " + ", ".join(
              f"x = {x:g}: {p:.3f} / {w:.3f}" for x, p, w in zip(xs, peak, whole, strict=True))
          + f"; the peak band's amplitude decays {100 * decay:.1f} % per wavelength")


def elevation_name(x: float) -> str:
    """The case's name for the elevation record at x (WG1-3 or a long-wave gauge)."""
    if x in WAVE1.gauges:
        return f"wg{WAVE1.gauges.index(x) + 1}_eta"
    return f"x{x:g}_eta"


def long_wave_gauges(case) -> list[float]:
    """The LONG_WAVE_GAUGES whose record before the paddle's free long wave is back from the end
    wall is long enough to hold the long waves (in a short tank, none)."""
    return [x for x in LONG_WAVE_GAUGES
            if return_time(x, case.domain.x_max) - SEA_FROM >= LONG_WAVE_RECORD]


def return_time(x: float, tank: float) -> float:
    """When the first free long wave from the paddle is back at x from the end wall [s]."""
    return (2 * tank - x) / np.sqrt(G * WAVE1.depth)


def measured_long_waves(paddle: IrregularPaddle, t, series, x: float, tmax: float,
                        tank: float) -> tuple[np.ndarray, np.ndarray]:
    """The low-passed elevation at x, from 8 s (the sea developed) until the first free long
    wave from the paddle is back at x from the end wall; returns (times, elevation)."""
    grid = np.arange(SEA_FROM, min(tmax, return_time(x, tank)), SAMPLE)
    # The linear sea is known at the gauge: taking it out before the low-pass leaves far less
    # of the 0.35-0.8 Hz sea to leak into the 3-4 bins below 0.25 Hz of a 13 s record.
    return grid, low_pass(np.interp(grid, t, series[elevation_name(x)])
                          - paddle.elevation(x, grid))


def predicted_long_waves(paddle: IrregularPaddle, x: float, grid: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Low-passed Hasselmann bound wave and the first-order paddle's parasitic free wave at x."""
    bound = bound_long_wave(paddle.components, WAVE1.depth, grid, x=x,
                            min_frequency=paddle.min_difference_frequency)
    return low_pass(bound), low_pass(parasitic_long_wave(paddle, x, grid))


def low_pass(eta: np.ndarray, cutoff: float = LONG_WAVE_CUTOFF) -> np.ndarray:
    """The record's Fourier components below cutoff [Hz] (mean removed)."""
    spectrum = np.fft.rfft(eta - eta.mean())
    spectrum[np.fft.rfftfreq(len(eta), SAMPLE) > cutoff] = 0.0
    return np.fft.irfft(spectrum, len(eta))


def parasitic_long_wave(paddle: IrregularPaddle, x: float, t) -> np.ndarray:
    """The free long wave at x of a first-order paddle: minus the wave that the sub-harmonic
    stroke X2 = sum A sin(dw t + p) (waves.paddle.subharmonic_stroke) radiates as a piston
    motion of its own, Biesel's eta = m1 A cos(dw t - k x + p) per pair (seed appendix D
    eq. 6); with it, the 2nd-order paddle radiates none (Barthel et al. 1983)."""
    stroke, omega, phase = subharmonic_stroke(paddle.components, paddle.depth, paddle.g,
                                              paddle.min_difference_frequency)
    m1 = biesel_height_to_stroke(wavenumber(omega, paddle.depth, paddle.g) * paddle.depth)
    pairs = Components(omega / (2 * np.pi), np.zeros_like(omega), m1 * stroke, phase)
    return -IrregularPaddle(pairs, paddle.depth, paddle.ramp_time, g=paddle.g).elevation(x, t)


if __name__ == "__main__":
    kind, dp = sys.argv[1], float(sys.argv[2])
    if kind == "regular":
        regular(WAVE1, dp, float(sys.argv[3]) if len(sys.argv) > 3 else 16.0, HERE / "runs",
                ALONG, **overrides_from(sys.argv[4:]))
    elif kind == "bichromatic":
        bichromatic(dp)
    elif kind in ("irregular", "irregular-so-far"):
        numbers = [float(a) for a in sys.argv[4:] if "=" not in a]
        options = overrides_from([a for a in sys.argv[4:] if "=" in a])
        run = irregular if kind == "irregular" else irregular_so_far
        run(dp, int(sys.argv[3]), *numbers, **options)
    else:
        sys.exit(f"run.py: unknown kind {kind!r}; use regular, bichromatic, irregular or "
                 "irregular-so-far")
