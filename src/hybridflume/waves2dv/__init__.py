"""Driver of the multi-layer non-hydrostatic wave model (SWASH class): boundaries, sponge, gauges.

The numerics are in the C++ core (`cpp/waves2dv/`); see `model.NonHydrostaticFlume`.
"""

from .model import NonHydrostaticFlume

__all__ = ["NonHydrostaticFlume"]
