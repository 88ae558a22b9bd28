"""Particles that leave the domain or go bad are removed and counted; the run goes on."""

import numpy as np
import pytest

from hybridflume.case.geometry import FLUID
from hybridflume.case.schema import CaseWarning, validate_case
from hybridflume.sph import SPHModel

from conftest import tank_case


def test_bad_particles_are_removed_and_counted():
    model = SPHModel(validate_case(tank_case(depth=0.2, length=0.4, dp=0.02, tmax=1.0)))
    state = model.state()
    fluid = np.nonzero(state["type"] == FLUID)[0]
    n0 = len(state["x"])
    state["z"][fluid[0]] = 5.0             # far above the tank top
    state["vx"][fluid[1]] = np.nan         # non-finite
    state["rho"][fluid[2]] = 500.0         # below rhop_out_min = 700
    model.restore(state)
    model.advance_to(0.02)
    assert model.engine.removed() == {"out_of_domain": 1, "non_finite": 1,
                                      "density_out_of_range": 1}
    assert model.engine.size == n0 - 3
    assert np.all(np.isfinite(model.fluid()["vx"]))


def test_splash_out_of_the_tank_is_removed_not_fatal():
    model = SPHModel(validate_case(tank_case(depth=0.2, length=0.4, dp=0.02, tmax=1.0)))
    state = model.state()
    top = (state["type"] == FLUID) & (state["z"] > -0.04)
    state["vz"][top] = 20.0                # the top two layers leave through z_top = 0.1
    model.restore(state)
    model.advance_to(0.05)
    # A slab two particles thick keeps its density and leaves whole. (A single row torn off at
    # this speed thins by continuity, its kernel mostly empty, and falls below rhop_out_min on
    # the way: 2 of 20 particles at coefh 1.2, all 20 at 1.5.)
    assert model.engine.removed() == {"out_of_domain": int(top.sum()), "non_finite": 0,
                                      "density_out_of_range": 0}
    assert model.engine.size == len(state["x"]) - int(top.sum())


def test_dt_floor_is_applied_and_counted():
    # A floor above the CFL limit: every pass hits it, the step length is the floor (legal,
    # with a warning; at or above h / c0 it would be refused).
    with pytest.warns(CaseWarning, match="every step is taken at the floor"):
        case = validate_case(tank_case(depth=0.2, length=0.4, dp=0.02, tmax=1.0, dtmin=1e-3))
    model = SPHModel(case)
    model.advance_to(0.01)
    assert model.engine.dt_next == 1e-3
    assert model.engine.dt_clamped >= 2 * (model.engine.nstep - 1)
