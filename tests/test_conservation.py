"""Momentum between fluid and walls: every pair force acts on both particles, equal and opposite.

Over one step the fluid's momentum change, less gravity, is the opposite of the force on the
tank's boundary particles. This holds only if every particle finds all of its neighbours in every
pass: it caught a neighbour search that, for one pass, looked around the wrong cell for particles
that had just moved to a later cell (an in-place gather of the sorted cell numbers), which broke
the balance by up to 10 % of the wall force at some steps of a dam break.
"""

import numpy as np
import pytest

from hybridflume.case.schema import validate_case
from hybridflume.sph import SPHModel

from conftest import dam_break_case


def fluid_force_and_wall_reaction(model: SPHModel) -> tuple[np.ndarray, np.ndarray]:
    before = model.fluid()
    dt = model.step()
    after = model.fluid()
    assert np.array_equal(before["id"], after["id"])
    mass = model.params.mass_fluid
    change = mass * np.array([np.sum(after["vx"] - before["vx"], dtype=np.float64),
                              np.sum(after["vz"] - before["vz"], dtype=np.float64)]) / dt
    gravity = np.array([0.0, -model.case.numerics.gravity])
    force_on_fluid = change - mass * len(after["id"]) * gravity
    return force_on_fluid, np.asarray(model.engine.tag_forces())[:2]  # tag 0: the tank


@pytest.mark.parametrize("pressure_gradient", ["kgc", "standard"])
@pytest.mark.parametrize("viscoboundfactor", [1.0, 0.0])
def test_fluid_and_walls_exchange_equal_and_opposite_forces(viscoboundfactor, pressure_gradient):
    # The surge of a dam break, pressures far from hydrostatic and particles crossing cells. The
    # corrected pressure term must keep this too: a one-sided correction, (P_b - P_a) B_a, would
    # break it by the size of the correction, percents of the force.
    model = SPHModel(validate_case(dam_break_case(a=0.1, n=20, viscoboundfactor=viscoboundfactor,
                                                  pressure_gradient=pressure_gradient)))
    for t in np.arange(0.03, 0.105, 0.01):
        model.advance_to(t)
        on_fluid, on_tank = fluid_force_and_wall_reaction(model)
        assert np.abs(on_tank).max() > 10.0  # N/m: the walls hold the column
        assert on_fluid == pytest.approx(-on_tank, abs=1e-4 * np.abs(on_tank).max()), t


@pytest.mark.parametrize("pressure_gradient,viscotype", [("kgc", "artificial"),
                                                         ("standard", "laminar")])
def test_pair_once_pass_gives_the_gathers_sums(pressure_gradient, viscotype):
    # The CPU's pass visits each pair once and adds its terms to both particles; the gather (a
    # GPU kernel's form) sums each particle over all its neighbours. On a surging dam break
    # (particles crossing cells, boundary pairs, the surface) they must agree to the rounding
    # of float sums in another order: a wrong sign or mass on the neighbour's side of any term,
    # or a pair missed or counted twice, is off by the size of that term.
    model = SPHModel(validate_case(dam_break_case(a=0.1, n=20, viscotype=viscotype,
                                                  pressure_gradient=pressure_gradient)))
    model.advance_to(0.06)
    state = model.state()
    sums = {}
    for gather in (False, True):
        model.restore(state)
        model.engine.evaluate(gather=gather)
        sums[gather] = model.engine.arrays()
    assert np.array_equal(sums[False]["id"], sums[True]["id"])
    for key in ("ax", "az", "drho", "bxx", "bxz", "bzz"):
        pair_once, gather = sums[False][key], sums[True][key]
        scale = float(np.abs(gather).max())
        assert scale > 0 or key == "bxz"
        assert pair_once == pytest.approx(gather, abs=2e-5 * max(scale, 1.0)), key
