"""Incident waves at the wave model's generating boundary, through `waves.kinematics`.

The boundary takes the layer-averaged velocity of the kinematics' modes (the exact integrals of
their vertical profiles over each still-water layer), so the vertical structure of a K-layer
boundary is consistent with the wave whatever K; a start-up ramp (`waves.paddle.ramp`) applies
to eta and u alike. Regular waves are Stokes' first or second order (the bound second harmonic
included); spectra are linear components, at order 2 with their bound long wave, which keeps
the boundary from radiating the free long waves a first-order signal would.
"""

from __future__ import annotations

from ..case.schema import IncidentWaves
from ..case.setup import Setup
from ..waves.kinematics import HarmonicKinematics, irregular_kinematics, stokes_kinematics
from ..waves.spectra import sea_components


def incident_from_case(settings: IncidentWaves, setup: Setup, depth: float,
                       duration: float) -> HarmonicKinematics:
    """The incident waves of a case's [wave_model.incident] at a boundary of still-water depth
    d (at x_min), in a run of the given duration [s]: difference frequencies below 1/duration
    are no wave within it, as for the paddle (`sph.wavemaker.make_paddle`)."""
    if settings.type == "regular":
        return stokes_kinematics(settings.height, settings.period, depth, settings.order,
                                 x0=setup.x_min, ramp_time=settings.ramp, g=setup.g)
    return irregular_kinematics(sea_components(settings), depth, settings.order, x0=setup.x_min,
                                ramp_time=settings.ramp, g=setup.g,
                                min_difference_frequency=1.0 / duration)
