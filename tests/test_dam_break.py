"""Dam break on a dry bed against Martin & Moyce (1952).

Column of width a and height 2a (n^2 = 2, as their a = 2.25 in series), front position
Z = x_front / a against T = t sqrt(2 g / a); values as tabulated from Martin & Moyce (1952) in
Koshizuka & Oka (1996) and many SPH papers since. The artificial viscosity is DualSPHysics'
for its dam-break case: alpha = 0.1 (the wave cases use 0.01), with the bed and walls included
(ViscoBoundFactor 1). Without viscosity at the walls (viscoboundfactor 0, the default) the
front leads by 5.6 % on average and at most 10.9 %, against 4.6 and 10.0 % with it
(validation/viscoboundfactor). The front is the
farthest fluid particle plus half a spacing (the particle's own extent).
"""

import numpy as np
import pytest

from hybridflume.case.schema import validate_case
from hybridflume.sph import SPHModel

from conftest import dam_break_case

MARTIN_MOYCE = np.array([  # T = t sqrt(2g/a), Z = x_front / a
    [0.41, 1.11], [0.84, 1.22], [1.19, 1.44], [1.43, 1.67], [1.63, 1.89], [1.83, 2.11],
    [1.98, 2.33], [2.20, 2.56], [2.32, 2.78], [2.51, 3.00]])
A = 0.1
N_ACROSS = 25


@pytest.fixture(scope="module")
def dam_break():
    model = SPHModel(validate_case(dam_break_case(a=A, n=N_ACROSS, visco=0.1,
                                                  viscoboundfactor=1.0)))
    mass0 = model.fluid_mass()
    fronts = []
    for T, _ in MARTIN_MOYCE:
        model.advance_to(T * np.sqrt(A / (2 * 9.81)))
        fronts.append((model.fluid()["x"].max() + 0.5 * A / N_ACROSS) / A)
    return model, mass0, np.array(fronts)


def test_surge_front_follows_martin_moyce(dam_break):
    # The SPH front leads the measured one most at T = 1-1.5 (by 10 %, with either pressure
    # gradient), where the experiment's gate was still being drawn; the mean over the record is
    # the front speed, which a wrong g or a wrong sound speed moves by far more than 6 %.
    _, _, fronts = dam_break
    error = fronts / MARTIN_MOYCE[:, 1] - 1.0
    assert np.all(np.abs(error) < 0.11), f"relative front error {np.round(error, 3)}"
    assert abs(error.mean()) < 0.06, f"mean front error {error.mean():.3f}"


def test_mass_is_conserved_exactly(dam_break):
    model, mass0, _ = dam_break
    assert model.engine.removed() == {"out_of_domain": 0, "non_finite": 0,
                                      "density_out_of_range": 0}
    assert model.fluid_mass() == mass0 == pytest.approx(1000.0 * A * 2 * A, rel=1e-6)
