"""Linear standing wave in a closed SPH tank: how fast does the solver lose a gravity wave?

    python validation/standing_wave/run.py DP [PERIODS] [key=value ...]

key=value: `amplitude` [m] and `period` [s] of the wave, `mode` (the tank is `mode` half
wavelengths long, default 1: more tell the walls' share of the loss from the rest), `settle` [s]
of still water before the wave starts (settled rather than lattice particles), or any
[numerics] field (visco=0, densitydt=none, coefh=1.6, ...). The depth is d = 0.66 m; the
default period 2 s is Wave #1's (kd = 0.92), so the wave is the one the flume tests propagate,
without a paddle, a damping zone or gauges. The fluid starts flat with the
linear standing-wave velocity field (Dean & Dalrymple 1991, eq. 4.33, phase where eta = 0).

Measured: the velocity field projected on the mode's shape (so particle noise does not count)
peaks twice per period; its envelope decays as exp(-gamma t), gamma the amplitude decay rate,
printed with the loss per period (= per wavelength of a progressive wave). For scale: a fluid
with the artificial viscosity's kinematic viscosity nu = alpha h c0 / 8 (Monaghan 2005,
eq. 4.9 in 2-D) decays at 2 nu k^2 (Lamb 1932, art. 348). The energy budget over the run
(kinetic + potential + Tait internal energy) tells dissipated energy from energy that only left
the mode for non-modal particle motion.
"""

from __future__ import annotations

import sys

import numpy as np

from hybridflume.case.geometry import FLUID
from hybridflume.case.schema import validate_case
from hybridflume.sph import SPHModel
from hybridflume.waves.dispersion import wavenumber

DEPTH, PERIOD, AMPLITUDE = 0.66, 2.0, 0.03


def standing_wave(dp: float, periods: float, amplitude: float = AMPLITUDE, period: float = PERIOD,
                  settle: float = 0.0, mode: int = 1, **numerics) -> dict:
    k = wavenumber(2 * np.pi / period, DEPTH)
    length = mode * np.pi / k
    omega = 2 * np.pi / period
    case = validate_case({
        "numerics": {"dp": dp, "tmax": settle + periods * period, **numerics},
        "domain": {"bathymetry": [[0.0, -DEPTH], [length, -DEPTH]], "x_max": length,
                   "z_top": 0.2}})
    model = SPHModel(case)
    model.advance_to(settle)  # still water first: the wave then starts on settled particles
    state = model.state()
    fluid = state["type"] == FLUID
    x, z = state["x"][fluid], state["z"][fluid]
    # Velocity potential a g / omega cosh(k(z+d)) / cosh(kd) cos(kx) at the instant eta = 0.
    scale = amplitude * omega / np.sinh(k * DEPTH)
    for key, value in (("vx", -scale * np.cosh(k * (z + DEPTH)) * np.sin(k * x)),
                       ("vz", scale * np.sinh(k * (z + DEPTH)) * np.cos(k * x))):
        state[key][fluid] = value
        state[key + "_prev"][fluid] = value
    model.restore(state)
    times, modal, energy = [], [], []
    B, rho0, g = model.params.B, model.params.rho0, -model.params.gz

    def total_energy(a, keep):
        r = a["rho"][keep].astype(float) / rho0
        internal = B / rho0 * r**6 / 6.0 + B / (rho0 * r)   # int p / rho^2 d rho, Tait gamma 7
        return model.params.mass_fluid * np.sum(
            0.5 * (a["vx"][keep] ** 2 + a["vz"][keep] ** 2) + g * a["z"][keep] + internal)
    while model.time < settle + periods * period:
        model.advance_to(model.time + period / 100)
        a = model.engine.arrays()
        keep = a["type"] == FLUID
        px, pz = a["x"][keep], a["z"][keep]
        # Projection of the velocity field on the mode's shape (filters particle noise out).
        su = -np.cosh(k * (pz + DEPTH)) * np.sin(k * px)
        sw = np.sinh(k * (pz + DEPTH)) * np.cos(k * px)
        times.append(model.time - settle)
        energy.append(total_energy(a, keep))
        modal.append(np.sum(a["vx"][keep] * su + a["vz"][keep] * sw)
                     / np.sum(su**2 + sw**2) / scale)
    times, modal = np.array(times), np.abs(np.array(modal))
    # Peaks of the modal velocity amplitude, one per half period.
    peaks = [np.argmax(np.where(np.abs(times - t0) < period / 4, modal, -1.0))
             for t0 in np.arange(period / 2, periods * period - period / 4, period / 2)]
    tp, ap = times[peaks], modal[peaks]
    gamma = -np.polyfit(tp, np.log(ap), 1)[0]
    n = case.numerics
    nu_av = n.visco * model.setup.h * model.setup.c0 / 8.0
    wave_energy = 0.25 * rho0 * g * amplitude**2 * length
    print("modal velocity peaks (t: amplitude / initial): "
          + " ".join(f"{t:.2f}: {a:.3f}" for t, a in zip(tp, ap, strict=True)))
    return {"dp": dp, "gamma": gamma, "loss_per_period": 1 - np.exp(-gamma * period),
            "energy_lost": (energy[0] - energy[-1]) / wave_energy,
            "modal_energy_lost": 1 - ap[-1] ** 2,
            "first_peak": ap[0], "av_rate": 2 * nu_av * k**2,
            "particles": int(fluid.sum())}


if __name__ == "__main__":
    dp = float(sys.argv[1])
    periods = float(sys.argv[2]) if len(sys.argv) > 2 else 5.0
    overrides = {}
    for arg in sys.argv[3:]:
        key, value = arg.split("=")
        try:
            overrides[key] = int(value) if key == "mode" else float(value)
        except ValueError:
            overrides[key] = value
    r = standing_wave(dp, periods, **overrides)
    print(f"dp = {dp:g} {overrides}: {r['particles']} fluid particles, amplitude decay rate "
          f"{r['gamma']:.4f} 1/s = {100 * r['loss_per_period']:.2f} % per period; first peak "
          f"{r['first_peak']:.3f} of the initial one; AV as a viscosity: "
          f"{r['av_rate']:.4f} 1/s; over the run the fluid's energy lost "
          f"{r['energy_lost']:.3f} and the mode {r['modal_energy_lost']:.3f} of the wave's "
          "energy")
