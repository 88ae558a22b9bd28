"""One SPH simulation in memory: the case's particles in the compiled engine, and its motions.

The physics (seed appendix D eqs. 1-4, DESIGN.md section 3) is in the C++ core (`cpp/sph/`); this
module turns the case into the core's parameters:
  h = coefh sqrt(2) dp,  c0 = coefsound sqrt(g d_max),  B = c0^2 rho0 / 7,  m = rho0 dp^2.
"""

from __future__ import annotations

import numpy as np

from .. import _core
from ..case.geometry import FLUID, ParticleSet, build_particles, speed_of_sound
from ..case.schema import Case
from .damping import damping_zones
from .motion import BodyMover
from .wavemaker import check_piston_room, make_paddle, paddle_excursion

_DDT = {"none": 0, "molteni": 1, "fourtakas": 2}
_VISCO = {"artificial": 0, "laminar": 1}
_INTEGRATOR = {"symplectic": 0, "verlet": 1}
_GRADIENT = {"standard": 0, "kgc": 1}
STATE_KEYS = ("x", "z", "vx", "vz", "rho", "vx_prev", "vz_prev", "rho_prev",
              "id", "type", "body", "tag", "bxx", "bxz", "bzz")


def make_params(case: Case, ps: ParticleSet) -> _core.Params:
    """Core parameters of a case (DualSPHysics definitions)."""
    n = case.numerics
    p = _core.Params()
    p.h = n.h
    p.kernel_alpha = 7.0 / (4.0 * np.pi * n.h**2)
    p.mass_fluid = p.mass_bound = n.rho0 * n.dp**2
    p.rho0 = n.rho0
    p.c0 = speed_of_sound(case, ps.depth_max)
    p.gamma = 7.0
    p.B = p.c0**2 * n.rho0 / 7.0
    p.gx, p.gz = 0.0, -n.gravity
    p.viscosity = _VISCO[n.viscotype]
    p.visco = n.visco
    p.visco_bound_factor = n.viscoboundfactor
    p.density_diffusion = _DDT[n.densitydt]
    p.delta = n.densitydt_value
    p.gradient_correction = _GRADIENT[n.pressure_gradient]
    p.integrator = _INTEGRATOR[n.integrator]
    p.verlet_steps = n.verlet_steps
    p.cfl = n.cflnumber
    p.dtmin = n.dtmin if n.dtmin is not None else 1e-3 * n.cflnumber * n.h / p.c0
    p.xmin, p.xmax, p.zmin, p.zmax = ps.box
    p.rho_min, p.rho_max = n.rhop_out_min, n.rhop_out_max
    return p


class SPHModel:
    """The SPH solver for one case.

    Example
    -------
    >>> model = SPHModel(case)          # doctest: +SKIP
    >>> model.advance_to(1.0)           # doctest: +SKIP
    >>> model.fluid()["z"].max()        # doctest: +SKIP
    """

    def __init__(self, case: Case, particles: ParticleSet | None = None):
        self.case = case
        self.particles = ps = particles if particles is not None else build_particles(case)
        self.params = make_params(case, ps)
        n = len(ps.x)
        arrays = {"x": ps.x, "z": ps.z, "vx": np.zeros(n, np.float32),
                  "vz": np.zeros(n, np.float32), "rho": ps.rho,
                  "id": np.arange(n, dtype=np.int32), "type": ps.type, "body": ps.body,
                  "tag": ps.tag}
        self.motions = [case.structures[i].motion for i in ps.body_structures]
        self.paddle = None
        if case.wavemaker is not None:
            self.paddle = make_paddle(case)
            check_piston_room(case, paddle_excursion(case, self.paddle))
            self.motions.append(self.paddle)
        self.mover = BodyMover(self.motions)
        self.damping = damping_zones(case)
        self.engine = self._make_engine(arrays)

    def _make_engine(self, arrays: dict) -> _core.Engine:
        engine = _core.Engine(self.params, arrays, nbodies=len(self.motions) + 1,
                              ntags=len(self.particles.tag_names))
        for zone in self.damping:
            engine.add_damping(*zone)
        return engine

    @property
    def time(self) -> float:
        return self.engine.time

    def step(self) -> float:
        """One time step; returns dt."""
        if self.motions:
            self.mover.apply(self.engine)
        return self.engine.step()

    def advance_to(self, t_end: float, max_steps: int | None = None) -> int:
        """Step until the time reaches t_end (or max_steps); returns the steps taken."""
        steps = 0
        while self.engine.time < t_end and (max_steps is None or steps < max_steps):
            self.step()
            steps += 1
        return steps

    def arrays(self) -> dict[str, np.ndarray]:
        """All particle arrays in input order (by id), with pressure."""
        a = self.engine.arrays()
        a["p"] = self.engine.pressure()
        order = np.argsort(a["id"], kind="stable")
        return {k: v[order] for k, v in a.items()}

    def fluid(self) -> dict[str, np.ndarray]:
        """The arrays of the fluid particles only."""
        a = self.arrays()
        keep = a["type"] == FLUID
        return {k: v[keep] for k, v in a.items()}

    def fluid_mass(self) -> float:
        return float(np.sum(self.engine.arrays()["type"] == FLUID)) * self.params.mass_fluid

    def state(self) -> dict:
        """Everything needed to continue the run bit for bit (see :meth:`restore`)."""
        a = self.engine.arrays()
        state = {k: a[k] for k in STATE_KEYS}
        state.update(time=self.engine.time, nstep=self.engine.nstep, dt_next=self.engine.dt_next,
                     dt_clamped=self.engine.dt_clamped, **self.engine.removed())
        return state

    def restore(self, state: dict) -> None:
        """Continue from a :meth:`state`; the engine is rebuilt from the stored arrays."""
        # Checkpoints written before the gradient correction lack its matrix: the engine then
        # starts from the identity. Any other missing array is a broken checkpoint.
        optional = ("bxx", "bxz", "bzz")
        missing = [k for k in STATE_KEYS if k not in state and k not in optional]
        if missing:
            raise ValueError(f"checkpoint lacks the particle arrays {missing}: it is not one "
                             "that hybridflume wrote; start the run again without --resume")
        arrays = {k: np.ascontiguousarray(state[k]) for k in STATE_KEYS if k in state}
        self.engine = self._make_engine(arrays)
        self.engine.time = float(state["time"])
        self.engine.nstep = int(state["nstep"])
        self.engine.dt_next = float(state["dt_next"])
        self.engine.dt_clamped = int(state["dt_clamped"])
        # Counts from before the checkpoint, plus any particle the new engine dropped at once.
        now = self.engine.removed()
        self.engine.set_removed(*(int(state[k]) + now[k] for k in
                                  ("out_of_domain", "non_finite", "density_out_of_range")))
