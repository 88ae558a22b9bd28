"""Boundary bodies follow their motion (prescribed or in the loop), push the water, and the
motion they actually made is recorded."""

import numpy as np
import pytest

from hybridflume.case.schema import validate_case
from hybridflume.sph import SPHModel
from hybridflume.sph.motion import BodyMover

from conftest import tank_case


def _paddle_case(motion):
    data = tank_case(depth=0.2, length=1.0, dp=0.02, tmax=1.0)
    data["structures"] = [{"name": "paddle", "kind": "polygon",
                           "points": [[0.1, -0.25], [0.16, -0.25], [0.16, 0.05], [0.1, 0.05]],
                           "motion": motion}]
    return validate_case(data)


@pytest.mark.parametrize("motion", [
    {"type": "oscillation", "amplitude": [0.03, 0.0], "period": 0.5, "phase": 0.3},
    {"type": "linear", "velocity": [0.2, 0.0], "start": 0.05, "stop": 0.15},
])
def test_body_follows_its_prescribed_path(motion):
    case = _paddle_case(motion)
    model = SPHModel(case)
    body0 = model.arrays()
    on_body = body0["body"] == 1
    model.advance_to(0.2)
    now = model.arrays()
    shift = case.structures[0].motion.displacement(model.time)
    np.testing.assert_allclose(now["x"][on_body] - body0["x"][on_body], shift[0], atol=1e-6)
    np.testing.assert_allclose(now["z"][on_body] - body0["z"][on_body], shift[1], atol=1e-6)
    fixed = body0["type"] == 1
    fixed &= ~on_body
    np.testing.assert_array_equal(now["x"][fixed], body0["x"][fixed])


def test_moving_paddle_pushes_the_water():
    model = SPHModel(_paddle_case({"type": "linear", "velocity": [0.3, 0.0]}))
    model.advance_to(0.1)
    f = model.fluid()
    ahead = (f["x"] > 0.16) & (f["x"] < 0.3)
    assert np.mean(f["vx"][ahead]) > 0.05


def test_the_recorded_motion_is_the_motion_the_particles_made():
    case = _paddle_case({"type": "oscillation", "amplitude": [0.03, 0.01], "period": 0.5})
    model = SPHModel(case)
    x0 = model.arrays()["x"][model.arrays()["body"] == 1]
    model.advance_to(0.3)
    a = model.arrays()
    moved = a["x"][a["body"] == 1] - x0
    dx, dz, u, w = model.mover.record()
    np.testing.assert_allclose(moved, dx, atol=1e-12)
    assert (dx, dz) == pytest.approx(case.structures[0].motion.displacement(model.time),
                                     abs=1e-9)
    assert [v.name for v in model.mover.variables] == ["paddle_dx", "paddle_dz", "paddle_u",
                                                       "paddle_w"]
    assert abs(u) > 0 and abs(w) > 0


class FollowTheWater:
    """A motion in the loop: the body moves with the water's velocity sampled ahead of it."""

    name = "follower"

    def __init__(self):
        self.calls = []

    def velocity(self, t, dt, engine):
        sums = engine.sample(np.array([0.3]), np.array([-0.1]))
        self.calls.append((t, dt))
        return float(sums[1] / sums[0]), 0.0


def test_a_motion_in_the_loop_is_one_class_given_time_step_and_engine():
    model = SPHModel(_paddle_case({"type": "linear", "velocity": [0.3, 0.0]}))
    model.mover = BodyMover([FollowTheWater()])       # replaces the prescribed motion
    model.advance_to(0.05)
    follower = model.mover.motions[0]
    assert len(follower.calls) == model.engine.nstep
    t, dt = follower.calls[-1]
    assert t + dt == pytest.approx(model.time, rel=1e-12)
    a = model.arrays()
    body = a["body"] == 1
    x0 = SPHModel(_paddle_case({"type": "linear", "velocity": [0.3, 0.0]})).arrays()["x"][body]
    np.testing.assert_allclose(a["x"][body] - x0, model.mover.displacement[0, 0], atol=1e-12)
