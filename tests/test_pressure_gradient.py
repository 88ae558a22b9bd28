"""The kernel-gradient-corrected pressure term (`pressure_gradient = "kgc"`, the default).

Its effect on waves is checked where it matters, in the Wave #1 flume
(tests/test_wave_generation_sph.py) and the standing wave (validation/standing_wave), and its
momentum balance in tests/test_conservation.py; here: the correction matrix is right (the
identity inside an ordered lattice, blended out to it at the free surface).
"""

import numpy as np

from hybridflume import _core
from hybridflume.case.schema import validate_case
from hybridflume.sph import SPHModel

from conftest import tank_case


def lattice_correction_sums(coefh: float, lower_half: bool) -> tuple[float, float]:
    """M_xx, M_zz of a square lattice of spacing 1 (M = -sum_b V_b r_ab (x) grad W_ab), the whole
    support or only its lower half with the centre row (a particle in the free surface)."""
    h = coefh * np.sqrt(2.0)
    i = np.arange(-5, 6)
    x, z = np.meshgrid(i, i)
    keep = z <= 0 if lower_half else np.ones_like(z, bool)
    f = np.array([_core.wendland_grad_factor(float(q), h) for q in np.hypot(x, z)[keep] / h])
    return -np.sum(f * x[keep] ** 2), -np.sum(f * z[keep] ** 2)


def test_correction_inverts_the_lattice_sums_inside_and_at_the_surface():
    dp = 0.02
    # The lattice sums quoted are at coefh 1.2 (h/dp = 1.7), set here so they hold whatever the
    # default.
    model = SPHModel(validate_case(tank_case(depth=0.3, length=0.6, dp=dp, coefh=1.2)))
    model.step()
    a = model.fluid()
    h = model.params.h
    # Out of the surface's reach M is the full lattice sum, 0.994 I for Wendland C2 at
    # h/dp = 1.7 (walls and bed are particles too, so no other support is truncated): within
    # what disorder alone makes of M, so B is the identity there, not M's inverse.
    inside = a["z"] < -2 * h
    mxx, mzz = lattice_correction_sums(1.2, lower_half=False)
    assert min(mxx, mzz) > 0.99
    for key, value in (("bxx", 1.0), ("bzz", 1.0), ("bxz", 0.0)):
        assert np.array_equal(a[key][inside], np.full(inside.sum(), value, np.float32)), key
    # The top row has half a support: M = diag(0.71, 0.50), whose smallest eigenvalue is above
    # the blend's 0.4, so B is its full inverse, doubling the vertical gradient there (away from
    # the corners, where the wall particles stand at the DBC's own spacing).
    top = (a["z"] > a["z"].max() - 0.5 * dp) & (a["x"] > 2 * h) & (a["x"] < 0.6 - 2 * h)
    assert top.sum() > 20
    mxx, mzz = lattice_correction_sums(1.2, lower_half=True)
    assert np.abs(a["bxx"][top] / (1 / mxx) - 1).max() < 0.02
    assert np.abs(a["bzz"][top] / (1 / mzz) - 1).max() < 0.02
