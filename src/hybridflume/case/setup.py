"""The resolved set-up of a case: every derived number, computed once from the validated case.

Engines, gauges, analysis and report read these numbers from here (or from `setup.json` in a
run directory) and derive none of them again (STYLE.md, example 9; Basilisk's single block of
fields and parameters in hydro.h, PySPH's TaitEOS computing B once):

  bed z_b(x)   piecewise linear through domain.bathymetry; depth d(x) = still level - z_b(x)
  h          = coefh sqrt(2) dp                       (DualSPHysics, 2D)
  alpha_D    = 7 / (4 pi h^2)                         (Wendland C2 in 2D, Crespo et al. 2015 eq. 5)
  c0         = coefsound sqrt(g d_max)                (seed appendix D section 2.1)
  B          = c0^2 rho0 / gamma                      (Tait EOS, seed appendix D eq. 4)
  m          = rho0 dp^2, V = dp^2                    (one lattice cell per particle)
  dtmin      = 1e-3 cflnumber h / c0 unless given
  piston face: wavemaker.x moved to the nearest midpoint between lattice columns
  boundary layers: rows of boundary particles that fill the kernel support 2h

d_max is the highest water column of the particle lattice for SPH (so c0 is the engine's), and
the deepest still water of the wave model's grid for the wave model: :func:`resolve` builds the
geometric part first, then the lattice or grid from it, then completes the set-up.
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .schema import Case

SETUP_FILE = "setup.json"


@dataclass(frozen=True)
class Setup:
    """Derived numbers of one case; SPH-only fields are None for the wave model.

    Example
    -------
    >>> setup = resolve_setup(case)                          # doctest: +SKIP
    >>> setup.depth(6.0), setup.c0, setup.B                  # doctest: +SKIP
    """

    solver: str
    g: float                  # gravitational acceleration [m/s^2]
    rho0: float               # reference density [kg/m^3]
    gamma: float              # Tait exponent
    still_water_level: float  # [m]
    x_min: float              # tank ends [m]
    x_max: float
    z_top: float              # tank top [m]
    bed_x: tuple[float, ...]  # bathymetry points [m]
    bed_z: tuple[float, ...]
    d_max: float              # highest water column [m]
    piston_x: float | None = None      # piston face at rest [m]
    paddle_depth: float | None = None  # still-water depth at the piston face [m]
    dp: float | None = None            # particle spacing [m]
    h: float | None = None             # smoothing length [m]
    kernel_alpha: float | None = None  # Wendland C2 normalisation [1/m^2]
    c0: float | None = None            # numerical speed of sound [m/s]
    B: float | None = None             # Tait stiffness [Pa]
    particle_volume: float | None = None  # dp^2 [m^2]
    particle_mass: float | None = None    # rho0 dp^2 [kg/m]
    dtmin: float | None = None         # floor of the variable time step [s]
    boundary_layers: int | None = None  # rows of boundary particles

    def bed(self, x):
        """Bed level z_b(x) [m], linear between the bathymetry points."""
        return np.interp(x, self.bed_x, self.bed_z)

    def depth(self, x):
        """Still-water depth d(x) = still level - z_b(x) [m]."""
        return self.still_water_level - self.bed(x)

    def tait_pressure(self, rho):
        """P = B ((rho / rho0)^gamma - 1) (seed appendix D eq. 4) [Pa]."""
        return self.B * ((np.asarray(rho, dtype=float) / self.rho0) ** self.gamma - 1.0)

    def hydrostatic_density(self, column):
        """Density under a water column of the given height: the EOS inverted at rho0 g column."""
        p = self.rho0 * self.g * np.maximum(column, 0.0)
        return self.rho0 * (1.0 + p / self.B) ** (1.0 / self.gamma)

    def to_json(self) -> str:
        return json.dumps(dataclasses.asdict(self), indent=2) + "\n"

    @classmethod
    def from_json(cls, text: str) -> Setup:
        data = json.loads(text)
        data["bed_x"], data["bed_z"] = tuple(data["bed_x"]), tuple(data["bed_z"])
        return cls(**data)


def default_z_top(case: Case) -> float:
    """Tank top when the case gives none: the highest solid or water plus one water depth."""
    tops = [case.domain.still_water_level] + [s.top() for s in case.structures]
    return max(tops) + case.max_depth()


def piston_face(case: Case) -> float:
    """The piston face at rest: wavemaker.x moved to the nearest midpoint between lattice
    columns, so that it lies dp/2 from the first fluid column like every other wall."""
    x_min, dp = case.domain.x_min, case.numerics.dp
    return x_min + round((case.wavemaker.x - x_min) / dp) * dp


def geometric_setup(case: Case) -> Setup:
    """The numbers that do not depend on the water body: bed, tank, piston, h, layers; d_max and
    the speed of sound are left unset (NaN, None) until :func:`with_water_depth`."""
    d, n = case.domain, case.numerics
    bed_x = tuple(float(p[0]) for p in d.bathymetry)
    bed_z = tuple(float(p[1]) for p in d.bathymetry)
    setup = Setup(solver=case.solver, g=n.gravity, rho0=n.rho0, gamma=n.gamma,
                  still_water_level=d.still_water_level, x_min=d.x_min, x_max=d.x_max,
                  z_top=d.z_top if d.z_top is not None else default_z_top(case),
                  bed_x=bed_x, bed_z=bed_z, d_max=float("nan"))
    if case.solver != "sph":
        return setup
    h = n.coefh * np.sqrt(2.0) * n.dp
    fields = dict(dp=n.dp, h=h, kernel_alpha=7.0 / (4.0 * np.pi * h * h),
                  particle_volume=n.dp**2, particle_mass=n.rho0 * n.dp**2,
                  boundary_layers=boundary_layers(n))
    if case.wavemaker is not None:
        x_face = piston_face(case)
        fields.update(piston_x=x_face, paddle_depth=float(setup.depth(x_face)))
    return dataclasses.replace(setup, **fields)


def boundary_layers(numerics) -> int:
    """Rows of boundary particles that fill the kernel support 2h = 2 coefh sqrt(2) dp."""
    return int(np.ceil(2.0 * numerics.coefh * np.sqrt(2.0) - 1e-9))


def sound_speed(case: Case, d_max: float) -> float:
    """c0 = coefsound sqrt(g d_max) (seed appendix D section 2.1) [m/s]."""
    return case.numerics.coefsound * float(np.sqrt(case.numerics.gravity * d_max))


def with_water_depth(setup: Setup, case: Case, d_max: float) -> Setup:
    """The set-up completed with the highest water column d_max: c0, B and dtmin for SPH."""
    if setup.solver != "sph":
        return dataclasses.replace(setup, d_max=float(d_max))
    n = case.numerics
    c0 = sound_speed(case, d_max)
    return dataclasses.replace(
        setup, d_max=float(d_max), c0=c0, B=c0 * c0 * n.rho0 / n.gamma,
        dtmin=n.dtmin if n.dtmin is not None else 1e-3 * n.cflnumber * setup.h / c0)


def resolve(case: Case):
    """(Setup, ParticleSet) of an SPH case, (Setup, None) of a wave-model case (the particle
    lattice, or the wave model's grid, gives d_max) or of a hybrid case (the geometric part)."""
    from .geometry import build_particles, wave_model_grid

    setup = geometric_setup(case)
    if case.solver == "hybrid":
        return setup, None  # bed and tank only: its two parts resolve their own
    if case.solver == "wave_model":
        return with_water_depth(setup, case, float(np.max(wave_model_grid(case, setup)[1]))), None
    particles = build_particles(case, setup)
    setup = with_water_depth(setup, case, particles.depth_max)
    particles.rho = setup.hydrostatic_density(particles.column).astype(np.float32)
    return setup, particles


def resolve_setup(case: Case) -> Setup:
    """The set-up of any case (see :func:`resolve`)."""
    return resolve(case)[0]


def write_setup(run_dir: str | Path, setup: Setup) -> Path:
    path = Path(run_dir) / SETUP_FILE
    path.write_text(setup.to_json())
    return path


def load_run_setup(run_dir: str | Path, case: Case) -> Setup:
    """The set-up a run directory was made with (`setup.json`); resolved again from its case
    for a run directory written before set-ups were stored."""
    path = Path(run_dir) / SETUP_FILE
    if path.exists():
        return Setup.from_json(path.read_text())
    return resolve_setup(case)
