"""The piston's complete linear field (Havelock 1929; Dean & Dalrymple 1991 section 6.2), the
ground of the dispersive absorber: its progressive part against Biesel's transfer, its
evanescent modes against an independent solution of the wavemaker problem."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from hybridflume.waves.dispersion import wavenumber
from hybridflume.waves.paddle import biesel_height_to_stroke
from hybridflume.waves.piston_field import evanescent_wavenumbers, piston_field

G = 9.81


@pytest.mark.parametrize("depth", [0.3, 0.66, 1.5])
def test_the_progressive_part_is_biesels_wave_and_its_flux(depth):
    omega = 2 * np.pi * np.array([0.2, 0.8, 2.0])
    k = wavenumber(omega, depth)
    field = piston_field(omega, depth, 0.4)
    # Per unit velocity: the amplitude a = (H/S0) e_0 with the velocity w e_0, so |eta| w = H/S0.
    np.testing.assert_allclose(np.abs(field.eta_progressive) * omega,
                               biesel_height_to_stroke(k * depth),
                               rtol=1e-12)
    np.testing.assert_allclose(np.angle(field.eta_progressive / np.abs(field.eta_progressive)),
                               np.angle(np.exp(-1j * k * 0.4)), atol=1e-12)
    np.testing.assert_allclose(field.flux_progressive, omega / k * field.eta_progressive,
                               rtol=1e-12)


@pytest.mark.parametrize("depth", [0.3, 1.5])
def test_at_the_face_the_modes_carry_the_paddles_whole_flux(depth):
    # u(0, z) = U at every z, so the flux through the face is U d: the progressive and the
    # evanescent modes together, to the truncation of 200 modes.
    omega = 2 * np.pi * np.array([0.1, 0.5, 1.5, 4.0])
    field = piston_field(omega, depth, 0.0)
    total = field.flux_progressive + field.flux_evanescent
    np.testing.assert_allclose(total.real, depth, rtol=2e-5)
    # Not the progressive mode alone: at 4 Hz the evanescent modes carry most of it.
    assert abs(field.flux_evanescent[-1]) > 0.5 * depth


def test_the_evanescent_wavenumbers_solve_their_dispersion_relation():
    omega, depth = 2 * np.pi * 1.3, 0.4
    kappa = evanescent_wavenumbers(omega, depth, 50)
    np.testing.assert_allclose(omega**2 + G * kappa * np.tan(kappa * depth), 0.0, atol=1e-8)
    n = np.arange(1, 51)
    assert np.all((kappa * depth > (n - 0.5) * np.pi) & (kappa * depth < n * np.pi))


@pytest.mark.parametrize("frequency,distance", [(0.8, 0.1), (1.5, 0.2), (2.5, 0.05)])
def test_the_near_field_matches_a_collocation_solution_of_the_wavemaker(frequency, distance):
    # Independently: roots by bracketing, the modes' coefficients by least squares on
    # u(0, z) = 1 at 400 depths (no orthogonality used), the surface -(i w / g) phi(x, 0) and
    # the flux by quadrature of u(x, z) over the depth.
    depth, modes = 0.3, 60
    omega = 2 * np.pi * frequency
    k = brentq(lambda q: omega**2 - G * q * np.tanh(q * depth), 1e-9, 1e4)
    kappa = np.array([brentq(lambda q: omega**2 + G * q * np.tan(q * depth),
                             ((n - 0.5) * np.pi + 1e-12) / depth, (n * np.pi - 1e-12) / depth)
                      for n in range(1, modes + 1)])
    z = np.linspace(-depth, 0.0, 400)
    # u = dphi/dx at x = 0 of A_0 cosh(k(z+d)) e^(-ikx) + sum A_n cos(kappa_n (z+d)) e^(-kappa x)
    columns = np.column_stack([-1j * k * np.cosh(k * (z + depth))]
                              + [-q * np.cos(q * (z + depth)) for q in kappa])
    coeff = np.linalg.lstsq(columns, np.ones(len(z), dtype=complex), rcond=None)[0]
    evanescent_phi0 = np.sum(coeff[1:] * np.cos(kappa * depth) * np.exp(-kappa * distance))
    evanescent_u = sum(-c * q * np.cos(q * (z + depth)) * np.exp(-q * distance)
                       for c, q in zip(coeff[1:], kappa, strict=True))
    field = piston_field(omega, depth, distance)
    assert field.eta_evanescent[()] == pytest.approx(-1j * omega / G * evanescent_phi0,
                                                     rel=2e-3)
    assert field.flux_evanescent[()] == pytest.approx(np.trapezoid(evanescent_u, z), rel=2e-3)
    progressive_eta = -1j * omega / G * coeff[0] * np.cosh(k * depth) * np.exp(-1j * k * distance)
    assert field.eta_progressive[()] == pytest.approx(progressive_eta, rel=1e-3)
