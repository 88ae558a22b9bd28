"""Incident waves at the wave model's generating boundary, through `waves.kinematics`.

The boundary takes the layer-averaged velocity of the kinematics' modes (the exact integrals of
their vertical profiles over each still-water layer), so the vertical structure of a K-layer
boundary is consistent with the wave whatever K; a start-up ramp (`waves.paddle.ramp`) applies
to eta and u alike. Regular waves are Stokes' first or second order (the bound second harmonic
included); spectra are linear components, at order 2 with their bound long wave, which keeps
the boundary from radiating the free long waves a first-order signal would. A depth-uniform
return current carries the free waves' mass flux back (a flume is closed beyond its sponge):
without it the regular Wave #1 channel stood 1 mm above still water instead of at Stokes'
set-down (tests/test_wave_model.py).
"""

from __future__ import annotations

import numpy as np

from ..case.schema import IncidentWaves
from ..case.setup import Setup
from ..waves.dispersion import free_wave_flux
from ..waves.kinematics import HarmonicKinematics, irregular_kinematics, stokes_kinematics
from ..waves.spectra import sea_components


def incident_from_case(settings: IncidentWaves, setup: Setup, depth: float,
                       duration: float) -> HarmonicKinematics:
    """The incident waves of a case's [wave_model.incident] at a boundary of still-water depth
    d (at x_min), in a run of the given duration [s]: difference frequencies below 1/duration
    are no wave within it, as for the paddle (`sph.wavemaker.make_paddle`)."""
    if settings.type == "regular":
        waves = stokes_kinematics(settings.height, settings.period, depth, settings.order,
                                  x0=setup.x_min, ramp_time=settings.ramp, g=setup.g)
        freq, amp = 1.0 / settings.period, 0.5 * settings.height
    else:
        comps = sea_components(settings)
        waves = irregular_kinematics(comps, depth, settings.order, x0=setup.x_min,
                                     ramp_time=settings.ramp, g=setup.g,
                                     min_difference_frequency=1.0 / duration)
        freq, amp = comps.frequency, comps.amplitude
    return waves + return_current(free_wave_flux(freq, amp, depth, setup.g), depth,
                                  setup.x_min, settings.ramp)


def return_current(flux: float, depth: float, x0: float, ramp_time: float
                   ) -> HarmonicKinematics:
    """The depth-uniform current -flux / d that carries the waves' mass flux back (a mode of
    zero frequency), so the boundary puts no net mass into a flume closed at its far end."""
    zero = np.zeros(1)
    return HarmonicKinematics(depth, zero, zero, zero, zero, np.array([-flux / depth]),
                              np.ones(1, bool), x0, ramp_time)
