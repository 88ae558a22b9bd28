"""The case file: pydantic models of the TOML input, with defaults of the seed (DualSPHysics names).

Every parameter lives here with its meaning, unit and default (STYLE.md, example 2). Names follow
DualSPHysics (`dp`, `coefh`, `coefsound`, `cflnumber`, `visco`, `densitydt`) so users can carry
settings over. Invalid input raises :class:`CaseError` whose lines name the field, the value and
the fix; doubtful but legal input gives :class:`CaseWarning` lines.

Example
-------
>>> case = Case.model_validate({"numerics": {"dp": 0.02, "tmax": 1.0},
...     "domain": {"bathymetry": [[0, -0.5], [4, -0.5]], "x_max": 4.0}})
>>> case.numerics.coefh
1.2
"""

from __future__ import annotations

import tomllib
import warnings
from datetime import date, datetime
from pathlib import Path
from typing import Annotated, ClassVar, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator
from pydantic_core import PydanticCustomError

Point = tuple[float, float]
_NEEDED = {**dict.fromkeys((float, int, float | None, int | None), "a number"),
           **dict.fromkeys((bool, bool | None), "true or false")}


class CaseError(ValueError):
    """An invalid case file; the message lists each problem with its fix."""


class CaseWarning(UserWarning):
    """A legal but doubtful case setting."""


def _raise_if(problems: list[str], model):
    """A model validator's end: all problems found at once, one line each."""
    if problems:
        raise ValueError("\n".join(problems))
    return model


class _Strict(BaseModel):
    # No number of a case may be infinite or NaN (a tmax = inf would run for ever, a NaN bed
    # has no lattice).
    model_config = ConfigDict(extra="forbid", validate_assignment=True, allow_inf_nan=False)

    @model_validator(mode="before")
    @classmethod
    def _no_quoted_values(cls, data):
        # pydantic would read dp = "0.02" as 0.02 and delay = "no" as false: a quoted number
        # or switch is most often a slip (a value pasted with its quotes), so it is refused
        # rather than guessed.
        if isinstance(data, dict):
            quoted = [(k, v, _NEEDED[cls.model_fields[k].annotation])
                      for k, v in data.items() if isinstance(v, str) and k in cls.model_fields
                      and cls.model_fields[k].annotation in _NEEDED]
            if quoted:
                raise PydanticCustomError("quoted_value", "values given as text: {quoted}",
                                          {"quoted": quoted})
        return data


# Names become NetCDF variable names ({name}_eta), file names and HTML: letters, digits, '_',
# '-' and '.', starting with a letter.
NAME_PATTERN = r"^[A-Za-z][A-Za-z0-9_.-]{0,63}$"


class Numerics(_Strict):
    dp: float | None = Field(None, gt=0, description="initial particle spacing [m] (SPH)")
    coefh: float = Field(1.2, gt=0.5, le=3.0, description="h = coefh * sqrt(2) * dp; 1.5 "
                         "propagates waves at H/dp >= 7.5 with a third (7.5) to a tenth (10) "
                         "of 1.2's height loss")
    coefsound: float = Field(20.0, gt=1.0, description="c0 = coefsound * sqrt(g * d_max)")
    cflnumber: float = Field(0.2, gt=0, le=1.0, description="Courant number of the variable dt")
    viscotype: Literal["artificial", "laminar"] = "artificial"
    visco: float = Field(0.01, ge=0, description="artificial viscosity alpha, or nu [m^2/s]")
    viscoboundfactor: float = Field(
        0.0, ge=0, description="multiplies the viscosity between fluid and boundary particles; "
        "0 (no artificial viscosity at walls and bed) keeps Wave #1's height within 4.2 % at "
        "H/dp 3.75 where 1 loses up to 9.7 % (validation/viscoboundfactor); DualSPHysics' "
        "default is 1")
    densitydt: Literal["fourtakas", "molteni", "none"] = "fourtakas"
    densitydt_value: float = Field(0.1, ge=0, le=1.0, description="density diffusion delta")
    pressure_gradient: Literal["kgc", "standard"] = Field(
        "kgc", description="kgc: kernel-gradient-corrected pressure term in the layers near the "
        "free surface (Wave #1 at dp 0.04 m loses 2.0 % of its height per wavelength instead of "
        "3.3 %); standard: DualSPHysics' form, 20 % cheaper")
    integrator: Literal["symplectic", "verlet"] = "symplectic"
    verlet_steps: int = Field(40, ge=1, description="Verlet: Euler step every N steps")
    rho0: float = Field(1000.0, gt=0, description="reference density [kg/m^3]")
    gamma: float = Field(7.0, gt=1.0, le=10.0, description="Tait EOS exponent (DualSPHysics "
                         "Gamma); B = c0^2 rho0 / gamma")
    gravity: float = Field(9.81, gt=0, description="gravitational acceleration [m/s^2]")
    threads: int | None = Field(None, ge=1, description="OpenMP threads of the run; default "
                                "the cores this process may use (`run --threads` overrides)")
    tmax: float = Field(gt=0, description="simulated time [s]")
    dtmin: float | None = Field(
        None, gt=0, description="floor of dt [s]; default 1e-3 * cflnumber * h / c0")
    rhop_out_min: float = Field(700.0, gt=0, description="fluid below this density is removed")
    rhop_out_max: float = Field(1300.0, gt=0, description="fluid above this density is removed")


UNIX_EPOCH = datetime(1970, 1, 1)


class Output(_Strict):
    snapshot_interval: float = Field(0.1, gt=0, description="time between VTK snapshots [s]")
    gauge_interval: float = Field(0.01, gt=0, description="time between gauge samples [s]")
    checkpoint_every: int = Field(2000, ge=1, description="steps between checkpoints")
    reference_time: datetime = Field(
        UNIX_EPOCH, description="date and time of t = 0 (e.g. a storm's, 2026-01-05T06:00:00): "
        "the NetCDF time is 'seconds since' it (CF); by default 1970-01-01, so that the stored "
        "numbers are the seconds from the start")

    @field_validator("reference_time", mode="before")
    @classmethod
    def _a_date(cls, value):
        # pydantic would take a number as seconds since 1970: a date is wanted, written out.
        if isinstance(value, str):
            try:
                return datetime.fromisoformat(value)
            except ValueError:
                pass
        elif isinstance(value, datetime):
            return value
        elif isinstance(value, date):  # a TOML date: its midnight
            return datetime(value.year, value.month, value.day)
        raise ValueError(f"output.reference_time = {value!r}: not a date and time; give t = 0's "
                         "as a TOML date-time or ISO 8601 text, e.g. 2026-01-05T06:00:00")


class Domain(_Strict):
    bathymetry: list[Point] = Field(min_length=2, description="bed profile (x, z_b) [m]")
    still_water_level: float = Field(0.0, description="z of the still water surface [m]")
    x_min: float = Field(0.0, description="x of the left tank end wall [m]")
    x_max: float = Field(description="x of the right tank end wall [m]")
    z_top: float | None = Field(None, description="top of the tank [m]; fluid above is removed")
    walls: list[Literal["left", "right"]] = Field(default_factory=lambda: ["left", "right"])
    water_region: list[Point] | None = Field(
        None, description="polygon limiting the initial water (e.g. a dam-break column)")

    @model_validator(mode="after")
    def _check(self) -> Domain:
        xs = np.array([p[0] for p in self.bathymetry])
        problems = []
        if np.any(np.diff(xs) <= 0):
            problems.append(
                f"domain.bathymetry x = {xs.tolist()}: x must increase strictly; "
                "list the (x, z_b) points from the wave maker towards the shore")
        if xs[0] > self.x_min or xs[-1] < self.x_max:
            problems.append(
                f"domain.bathymetry spans x = {xs[0]}..{xs[-1]} but the tank is "
                f"{self.x_min}..{self.x_max}: extend the profile to cover the whole tank")
        if self.x_max <= self.x_min:
            problems.append(f"domain.x_max = {self.x_max} <= x_min = {self.x_min}: "
                            "x_max must lie right of x_min")
        if self.z_top is not None and self.z_top <= self.still_water_level:
            problems.append(
                f"domain.z_top = {self.z_top}: the water (still_water_level = "
                f"{self.still_water_level}) is above the tank; raise z_top above the water")
        if self.water_region is not None:
            problems += polygon_problems("domain.water_region", self.water_region)
        return _raise_if(problems, self)


class Oscillation(_Strict):
    """Harmonic translation x(t) = amplitude sin(2 pi t / period + phase)."""

    type: Literal["oscillation"]
    amplitude: Point = Field(description="displacement amplitude (ax, az) [m]")
    period: float = Field(gt=0, description="[s]")
    phase: float = Field(0.0, description="[rad]")

    def displacement(self, t: float) -> tuple[float, float]:
        """(dx, dz) from the initial position at time t [m]."""
        s = float(np.sin(2 * np.pi * t / self.period + self.phase) - np.sin(self.phase))
        return self.amplitude[0] * s, self.amplitude[1] * s


class LinearMotion(_Strict):
    """Constant velocity between start and stop."""

    type: Literal["linear"]
    velocity: Point = Field(description="(vx, vz) [m/s]")
    start: float = Field(0.0, ge=0, description="[s]")
    stop: float = Field(float("inf"), description="[s]")

    def displacement(self, t: float) -> tuple[float, float]:
        """(dx, dz) from the initial position at time t [m]."""
        active = float(np.clip(t, self.start, self.stop)) - self.start
        return self.velocity[0] * active, self.velocity[1] * active


Motion = Annotated[Oscillation | LinearMotion, Field(discriminator="type")]


class _Structure(_Strict):
    name: str = Field(pattern=NAME_PATTERN)
    motion: Motion | None = None


class PolygonStructure(_Structure):
    """Any solid outline, e.g. a recurve wall or a caisson."""

    kind: Literal["polygon"]
    points: list[Point] = Field(min_length=3, description="outline (x, z), either orientation")

    def top(self) -> float:
        return max(p[1] for p in self.points)

    @model_validator(mode="after")
    def _check(self) -> PolygonStructure:
        return _raise_if(polygon_problems(f"structures '{self.name}'.points", self.points), self)


class _Crested(_Structure):
    crest: float = Field(description="crest level z [m]")

    def top(self) -> float:
        return self.crest


class VerticalWall(_Crested):
    """A vertical wall standing on the bed, seaward face at x."""

    kind: Literal["vertical_wall"]
    x: float = Field(description="seaward face [m]")
    thickness: float = Field(gt=0, description="[m]")


class Dike(_Structure):
    """A sea dike: seaward slope 1:slope from the toe up to the crest, optional parapet."""

    kind: Literal["dike"]
    toe_x: float = Field(description="x where the seaward slope meets the bed [m]")
    slope: float = Field(gt=0, description="cot(alpha): horizontal per vertical")
    crest: float = Field(description="crest level z [m]")
    crest_width: float = Field(gt=0, description="[m]")
    parapet_height: float = Field(0.0, ge=0, description="wall on the seaward crest edge [m]")
    parapet_width: float = Field(0.0, ge=0, description="[m]")

    def top(self) -> float:
        return self.crest + self.parapet_height


class Beach(_Crested):
    """A dissipative beach (seed appendix D section 3.2): a plane slope 1:slope from the toe up
    to the crest level (above the highest water), flat from there to the tank's end wall."""

    kind: Literal["beach"]
    toe_x: float = Field(description="x where the slope meets the bed [m]")
    slope: float = Field(gt=0, description="cot(alpha): horizontal per vertical")


Structure = Annotated[PolygonStructure | VerticalWall | Dike | Beach,
                      Field(discriminator="kind")]


class Gauge(_Strict):
    name: str = Field(pattern=NAME_PATTERN)
    kind: Literal["elevation", "velocity", "pressure", "force", "overtopping", "runup"]
    x: float | None = Field(None, description="[m]; elevation, velocity, pressure; overtopping: "
                            "the section, placed where what crosses it stays (the crest's "
                            "landward edge over a dry basin, as a flume's overtopping tank), so "
                            "the volume beyond it only grows; runup: the seaward start of the "
                            "slope it follows, below the lowest run-down")
    x_end: float | None = Field(None, description="runup: the landward end of the slope it "
                                "follows [m] (default: the tank's end)")
    z: float | None = Field(None, description="[m]; velocity, pressure; overtopping: count only "
                            "water above this level")
    structure: str | None = Field(None, description="force: structure name, or 'tank'")

    @model_validator(mode="after")
    def _check(self) -> Gauge:
        need = {"elevation": ("x",), "velocity": ("x", "z"), "pressure": ("x", "z"),
                "force": ("structure",), "overtopping": ("x",), "runup": ("x",)}[self.kind]
        missing = [k for k in need if getattr(self, k) is None]
        if missing:
            raise ValueError(f"gauge '{self.name}' of kind {self.kind} needs "
                             f"{' and '.join(missing)}: add {missing[0]} = ... to it")
        return self


class _WaveParameters(_Strict):
    """The wave of a generator: regular (H, T, order) or a spectrum (Hm0, Tp, gamma, N, ...)."""

    height: float | None = Field(None, gt=0, description="regular/solitary: wave height H [m]")
    period: float | None = Field(None, gt=0, description="regular: period T [s]")
    order: Literal[1, 2] = Field(2, description="order of the generation theory (1 or 2)")
    hm0: float | None = Field(None, gt=0, description="spectrum: Hm0 [m]")
    tp: float | None = Field(None, gt=0, description="spectrum: peak period [s]")
    gamma: float = Field(3.3, ge=1.0, description="spectrum: JONSWAP peak enhancement (1: PM)")
    components: int = Field(100, ge=2, le=2000, description="spectrum: number of components N")
    discretisation: Literal["uniform", "uneven", "cosine_stretched", "energy_stretched"] = \
        "uneven"
    seed: int = Field(0, ge=0, description="spectrum: phase seed (PCG64)")
    ramp_time: float | None = Field(None, ge=0, description="start-up ramp [s]; default 2 T")

    _section: ClassVar[str] = ""
    _needs: ClassVar[dict] = {}

    @model_validator(mode="after")
    def _check(self) -> _WaveParameters:
        missing = [k for k in self._needs.get(self.type, ()) if getattr(self, k) is None]
        problems = [f"{self._section} of type {self.type} needs {' and '.join(missing)}: "
                    f"add {missing[0]} = ..."] if missing else []
        return _raise_if(problems, self)

    @property
    def ramp(self) -> float:
        if self.ramp_time is not None:
            return self.ramp_time
        period = self.period if self.period is not None else self.tp
        return 2.0 * period if period is not None else 0.0


class IncidentWaves(_WaveParameters):
    """Incident waves at the wave model's generating boundary (x_min)."""

    type: Literal["regular", "spectrum"]
    _section: ClassVar[str] = "wave_model.incident"
    _needs: ClassVar[dict] = {"regular": ("height", "period"), "spectrum": ("hm0", "tp")}


class ActiveAbsorption(_Strict):
    """Active wave absorption at the piston (AWAS, seed appendix D section 3.3, eqs. 12-16):
    what is measured in front of the paddle, less the target wave there, corrects its velocity
    (`sph.awas`); drift correction pulls it back to its rest position once it passes a fraction
    of its stroke."""

    filter: Literal["dispersive", "long_wave", "long_wave_delayed"] = Field(
        "dispersive", description="the correction law: 'dispersive' separates the wave coming "
        "back by the surface and flux at the gauge and absorbs it with Biesel's transfer at "
        "any depth (`sph.awas_filter`); 'long_wave' is the seed's U_R = (eta_target - "
        "eta_SPH) sqrt(g / d) at once; 'long_wave_delayed' the same delayed by the travel "
        "time from the gauge to the face")
    gauge_distance: float | None = Field(
        None, gt=0, description="the gauge this far in front of the moving piston face [m]; "
        "default 1.5 d for 'dispersive' (what its causal filters need), 4 h for the long-wave "
        "laws (the seed: clear of the paddle's neighbours)")
    sample_interval: float | None = Field(
        None, gt=0, description="time between readings of the gauge [s]; default T/50 (T the "
        "period or Tp)")
    band: float | None = Field(
        None, gt=0, description="'dispersive': absorb up to this frequency [Hz], tapering to "
        "none at twice it; default 3 / T")
    drift_correction: bool = Field(True, description="pull the paddle back to rest when it "
                                   "drifts (the seed's drift correction)")
    drift_limit: float = Field(0.8, gt=0, lt=1, description="fraction of the paddle's largest "
                               "theoretical excursion at which the pull-back starts")
    drift_time: float | None = Field(
        None, gt=0, description="time scale of the pull-back [s]; default 5 T")


class _AwasSwitch(BaseModel):
    """`awas = true / false` switches the defaults of ActiveAbsorption on and off; a table
    sets them."""

    @field_validator("awas", mode="before", check_fields=False)
    @classmethod
    def _awas_switch(cls, value):
        if isinstance(value, bool):
            return {} if value else None
        return value


class Wavemaker(_WaveParameters, _AwasSwitch):
    """A piston wavemaker in the SPH tank (seed appendix D section 3.1): a boundary body of the
    kernel's thickness whose face rests at x, moved with the paddle signal e(t)."""

    type: Literal["regular", "irregular", "solitary", "series", "record"]
    x: float = Field(description="rest position of the piston face [m]")
    file: str | None = Field(None, description="series: file of (t [s], e [m]) rows")
    source: str | None = Field(None, pattern=r"^(run|swash):.+", description="record: the "
                               "piston moves with the depth-averaged velocity of a recorded "
                               "wave ('run:DIR', a wave-model run with [wave_model.export], "
                               "or 'swash:TABLE') at its face, AWAS taking the record's "
                               "surface as target (Altomare et al. 2015)")
    swash_input: str | None = Field(None, description="swash: the SWASH command file naming "
                                    "the table; default INPUT beside it")
    awas: ActiveAbsorption | None = Field(
        None, description="active absorption: true (defaults) or a table of its settings")
    _section: ClassVar[str] = "wavemaker"
    _needs: ClassVar[dict] = {"regular": ("height", "period"), "irregular": ("hm0", "tp"),
              "solitary": ("height",), "series": ("file",), "record": ("source",)}

    @model_validator(mode="after")
    def _check_record(self) -> Wavemaker:
        problems = []
        if self.source is not None and self.type != "record":
            problems.append(f"wavemaker.source: only for type = 'record' (this one is "
                            f"{self.type!r}); remove it or set type = 'record'")
        if self.swash_input is not None and not (self.source or "").startswith("swash:"):
            problems.append("wavemaker.swash_input: only for source = 'swash:...'")
        return _raise_if(problems, self)

    @property
    def absorption(self) -> ActiveAbsorption | None:
        """The AWAS settings, None when it is off."""
        return self.awas


class SourceGeneration(_WaveParameters):
    """A source-generation (relaxation) zone (seed appendix A eqs. 1-2, 5-6 and 7): inside
    x -+ width/2 the fluid velocity is relaxed every step towards a target wave,
    u <- u + F (u_target - u), F from the weighting C(xi), xi = 2 (x - x_centre) / width.
    The target is a wave of theory (type and the [wavemaker] keys) or a record (source)."""

    type: Literal["regular", "irregular", "stream_function"] | None = Field(
        None, description="target from theory: Stokes (order 1-2), a spectrum, or Fenton's "
        "stream function; leave out with source")
    x: float = Field(description="centre of the zone [m]")
    width: float | None = Field(None, gt=0, description="Wsg [m]; default one wavelength "
                                "(L/Wsg = 1, seed appendix A section III)")
    weighting: Literal["tanh", "ni_feng", "table"] = Field(
        "tanh", description="C: eq. 7 tanh(alpha, beta), the quarter cosine of Ni & Feng "
        "(2013), or a table of (xi, C)")
    alpha: float = Field(0.1, gt=0, lt=1, description="eq. 7 alpha (0.5 with beta 2.5 is "
                         "the seed's Ni & Feng; 0.1 with beta 5 its optimum)")
    beta: float = Field(5.0, gt=0, description="eq. 7 beta")
    table: list[Point] | None = Field(None, min_length=2, description="weighting 'table': "
                                      "(xi, C) rows, xi from -1 to 1 increasing, 0 <= C <= 1")
    coefdt: float = Field(1000.0, ge=0, description="relaxation rate [1/s]: F = 1 - exp("
                          "-coefdt C dt), dt-independent (DualSPHysics' C coefdt dt to first "
                          "order); 0: F = C every step as eqs. 1-2 are written")
    vertical: bool = Field(True, description="relax w too (eqs. 2 and 6); false: w is free")
    return_flow: bool = Field(True, description="theory targets: add the depth-uniform "
                              "return current -M/d of the waves' mass flux M, so the zone "
                              "does not pump water shoreward")
    stream_order: int = Field(10, ge=2, le=40, description="stream_function: Fenton's N")
    source: str | None = Field(None, pattern=r"^(run|swash):.+", description="a recorded "
                               "target: 'run:DIR' (a wave-model run with [wave_model.export]) "
                               "or 'swash:TABLE' (SWASH STAB table with WATL, VELK, VZ)")
    swash_input: str | None = Field(None, description="swash: the SWASH command file naming "
                                    "the table; default INPUT beside it")
    damping: bool = Field(True, description="a damping zone from the zone's offshore edge to "
                          "the wall behind it")
    damping_beta: float = Field(10.0, gt=0, description="its strength beta [1/s]")
    _section: ClassVar[str] = "source_generation"
    _needs: ClassVar[dict] = {"regular": ("height", "period"), "irregular": ("hm0", "tp"),
                              "stream_function": ("height", "period")}

    @model_validator(mode="after")
    def _check_source(self) -> SourceGeneration:
        problems = []
        if (self.type is None) == (self.source is None):
            problems.append("source_generation: give either type (a wave of theory) or source "
                            "(a record: 'run:DIR' or 'swash:TABLE'), not both or neither")
        if self.source is not None and self.width is None:
            problems.append("source_generation.width: no default for a recorded source; set "
                            "it (one wavelength of the recorded waves is the seed's L/Wsg = 1)")
        if self.swash_input is not None and not (self.source or "").startswith("swash:"):
            problems.append("source_generation.swash_input: only for source = 'swash:...'")
        if (self.weighting == "table") != (self.table is not None):
            problems.append("source_generation.table: give it exactly when weighting = "
                            "'table' (rows (xi, C), xi = 2 (x - x_centre) / width)")
        if self.table is not None:
            xi = [p[0] for p in self.table]
            c = [p[1] for p in self.table]
            if xi[0] != -1 or xi[-1] != 1 or any(b <= a for a, b in zip(xi, xi[1:], strict=False)):
                problems.append(f"source_generation.table: xi = {xi} must increase from -1 "
                                "to 1 (the zone's edges)")
            if any(not 0 <= v <= 1 for v in c):
                problems.append(f"source_generation.table: C = {c} must lie in [0, 1]")
        return _raise_if(problems, self)

    @property
    def wave_period(self) -> float | None:
        return self.period if self.period is not None else self.tp


class Damping(_Strict):
    """A damping zone (seed appendix D eqs. 10-11): fluid velocities are reduced every step by
    f = 1 - dt beta ((x - x0)/(x1 - x0))^2, with the ratio held at 1 beyond x1."""

    x0: float = Field(description="start of the zone [m]")
    length: float | None = Field(
        None, gt=0, description="x1 - x0 [m]; default one wavelength of the wavemaker's wave")
    direction: Literal["+x", "-x"] = Field("+x", description="side of x0 that is damped")
    beta: float = Field(10.0, gt=0, description="strength beta [1/s]")
    z_min: float | None = Field(None, description="damp only above this z [m]")
    z_max: float | None = Field(None, description="damp only below this z [m]")


class Coupling(_Strict, _AwasSwitch):
    """The hybrid model (seed main report section 3, appendix A section V; DESIGN.md section
    6): the wave model carries the waves over the foreshore from x_min to the coupling point,
    SPH computes the flow from there to the structure. The wave model runs first over
    [x_min, zone end + absorber] with the structures left out and an absorbing sponge beyond
    the zone, so it yields the incident waves there (`coupling.hybrid`); SPH then runs over
    [x - width/2 - damping_length, x_max] with the same bed, driven by that record."""

    x: float = Field(description="coupling point [m]: the source zone's centre, or the "
                     "piston face at rest")
    method: Literal["source", "piston"] = Field(
        "source", description="source: a relaxation zone fed with the wave model's eta, u_k "
        "and w (seed appendix A eqs. 5-6); piston: a piston moved with its depth-averaged "
        "velocity, AWAS absorbing against its surface (Altomare et al. 2015)")
    source: str = Field("model", pattern=r"^(model|(run|swash):.+)$", description="what "
                        "drives SPH: 'model' (the case's own wave model, run first), "
                        "'run:DIR' (an existing wave-model run with [wave_model.export] "
                        "over the zone) or 'swash:TABLE' (SWASH STAB table: WATL, VELK, VZ)")
    swash_input: str | None = Field(None, description="swash: the SWASH command file naming "
                                    "the table; default INPUT beside it")
    width: float | None = Field(None, gt=0, description="source: the zone's width Wsg [m]; "
                                "default one wavelength of the incident waves at x (L/Wsg = 1)")
    damping_length: float | None = Field(
        None, gt=0, description="source: the SPH water behind the zone, damped [m]; default "
        "one wavelength. piston: the water behind the face, room for its stroke [m]; default "
        "its largest excursion twice over (AWAS) plus the boundary's layers")
    absorber_length: float | None = Field(
        None, gt=0, description="the wave model's sponge beyond the zone [m]; default two "
        "wavelengths (replaces wave_model.sponge_width in the coupled run)")
    exchange_interval: float | None = Field(
        None, gt=0, description="time between the wave model's records of the zone [s]; "
        "default T/50 (linear interpolation in time then errs by 2e-3 of the amplitude)")
    weighting: Literal["tanh", "ni_feng"] = Field("tanh", description="source: the zone's C")
    alpha: float = Field(0.1, gt=0, lt=1, description="source: eq. 7 alpha")
    beta: float = Field(5.0, gt=0, description="source: eq. 7 beta")
    coefdt: float = Field(1000.0, ge=0, description="source: relaxation rate [1/s] (see "
                          "[[source_generation]])")
    vertical: bool = Field(True, description="source: relax w too (eq. 6)")
    awas: ActiveAbsorption | None = Field(
        ActiveAbsorption(), description="piston: active absorption (default on); false: the "
        "piston only follows the record, and what the structure reflects comes back")


class KinematicsExport(_Strict):
    """Layer kinematics written along a stretch of the flume, to drive an SPH zone."""

    x: Point = Field(description="(x_start, x_end) of the cells written [m]")
    interval: float = Field(gt=0, description="time between records [s]")

    @model_validator(mode="after")
    def _check(self) -> KinematicsExport:
        problems = [] if self.x[0] < self.x[1] else [
            f"wave_model.export.x = {list(self.x)}: give [x_start, x_end] with x_start < x_end"]
        return _raise_if(problems, self)


class WaveModelSettings(_Strict):
    """The multi-layer non-hydrostatic wave model (SWASH names where SWASH has one)."""

    dx: float = Field(gt=0, description="grid spacing [m]")
    layers: int = Field(2, ge=1, le=10, description="number of equidistant layers K")
    sponge_width: float = Field(0.0, ge=0, description="absorbing sponge before x_max [m]")
    manning: float = Field(0.0, ge=0, description="Manning n of the bed [s m^-1/3]")
    cflnumber: float = Field(0.5, gt=0, le=1.0, description="Courant number of dt")
    nonhydrostatic: bool = True
    breaking: bool = Field(True, description="hydrostatic front approximation (Smit et al. 2013)")
    breaking_alpha: float = Field(0.6, gt=0, description="onset: d eta/dt > alpha sqrt(g h)")
    breaking_beta: float = Field(0.3, gt=0, description="persistence: d eta/dt > beta sqrt(g h)")
    vertical_mixing: bool = Field(
        True, description="turbulent stress between the layers, Prandtl's mixing length on the "
        "vorticity (limits the surf zone's undertow; SWASH: VISCOSITY VERTICAL)")
    output_interval: float = Field(0.05, gt=0, description="time between gauge samples [s]")
    profile_interval: float | None = Field(
        None, gt=0, description="time between profiles of eta and u along the flume [s]")
    incident: IncidentWaves | None = Field(None, description="waves entering at x_min")
    export: KinematicsExport | None = Field(
        None, description="write eta, layer u_k and interface w of the cells in x to "
        "kinematics.nc every interval (coupling.records.LayeredRecord reads it)")


class Case(_Strict):
    """A whole case file."""

    title: str = "hybridflume case"
    solver: Literal["sph", "wave_model", "hybrid"] = Field(
        "sph", description="which model `run` runs; hybrid: the wave model, then SPH driven "
        "by it ([coupling])")
    numerics: Numerics
    output: Output = Field(default_factory=Output)
    domain: Domain
    structures: list[Structure] = Field(default_factory=list)
    gauges: list[Gauge] = Field(default_factory=list)
    wave_model: WaveModelSettings | None = None
    wavemaker: Wavemaker | None = None
    damping: list[Damping] = Field(default_factory=list)
    source_generation: list[SourceGeneration] = Field(default_factory=list)
    coupling: Coupling | None = None

    @model_validator(mode="after")
    def _check(self) -> Case:
        d = self.domain
        problems = []
        names = [s.name for s in self.structures]
        for name in {n for n in names if names.count(n) > 1}:
            problems.append(f"structures: the name '{name}' is used twice; names must be unique")
        for s in self.structures:
            if d.z_top is not None and s.top() > d.z_top:
                problems.append(f"structures '{s.name}' reaches z = {s.top():g}, above "
                                f"domain.z_top = {d.z_top:g}; raise z_top above the structure")
        if "tank" in names:
            problems.append("structures: 'tank' is reserved for the tank bed and walls; rename it")
        if "wavemaker" in names and self.wavemaker is not None:
            problems.append("structures: 'wavemaker' names the piston of [wavemaker] (its force "
                            "and recorded motion); rename the structure")
        for g in self.gauges:
            if g.x is not None and not d.x_min < g.x < d.x_max:
                problems.append(f"gauges '{g.name}'.x = {g.x}: outside the tank "
                                f"{d.x_min}..{d.x_max}; move it inside")
            start = d.x_min if g.x is None else g.x
            if g.x_end is not None and not start < g.x_end <= d.x_max:
                problems.append(f"gauges '{g.name}'.x_end = {g.x_end}: must lie beyond its x "
                                f"= {g.x} and inside the tank (x_max = {d.x_max}); move it")
            if g.structure is not None and g.structure not in names + ["tank"]:
                problems.append(f"gauges '{g.name}'.structure = '{g.structure}': no such "
                                f"structure; use one of {names + ['tank']}")
        gnames = [g.name for g in self.gauges]
        for name in {n for n in gnames if gnames.count(n) > 1}:
            problems.append(f"gauges: the name '{name}' is used twice; names must be unique")
        if self.solver in ("sph", "hybrid") and self.numerics.dp is None:
            problems.append(f"numerics.dp: Field required for solver = '{self.solver}'; fix: "
                            "add dp = (the particle spacing, e.g. H/10)")
        problems += self._coupling_problems()
        if self.solver == "wave_model":
            if self.wave_model is None:
                problems.append("solver = 'wave_model' needs a [wave_model] section "
                                "(at least dx); add it or set solver = 'sph'")
            elif self.wave_model.export is not None:
                a, b = self.wave_model.export.x
                if a < d.x_min or b > d.x_max:
                    problems.append(f"wave_model.export.x = [{a:g}, {b:g}]: outside the flume "
                                    f"{d.x_min:g}..{d.x_max:g}; export a stretch inside it")
            for g in self.gauges:
                if g.kind in ("pressure", "force", "overtopping", "runup"):
                    problems.append(f"gauges '{g.name}' of kind {g.kind}: the wave model has "
                                    "elevation and velocity gauges only; remove it or use SPH")
        problems += self._generation_problems()
        n = self.numerics
        if not n.rhop_out_min < n.rho0 < n.rhop_out_max:
            problems.append(f"numerics.rhop_out_min/max = {n.rhop_out_min}/{n.rhop_out_max}: "
                            f"must bracket rho0 = {n.rho0}; set min below and max above it")
        return _raise_if(problems, self)

    def _coupling_problems(self) -> list[str]:
        c, d = self.coupling, self.domain
        if self.solver != "hybrid":
            return ["coupling: only for solver = 'hybrid'; set solver = 'hybrid' or remove "
                    "[coupling]"] if c is not None else []
        if c is None:
            return ["solver = 'hybrid' needs a [coupling] section (at least its x, the "
                    "coupling point); add it or set solver = 'sph'"]
        problems = []
        if not d.x_min < c.x < d.x_max:
            problems.append(f"coupling.x = {c.x}: outside the flume {d.x_min}..{d.x_max}; "
                            "put the coupling point inside it")
        if self.wavemaker is not None or self.source_generation:
            problems.append("solver = 'hybrid': the coupling generates SPH's waves; remove "
                            "[wavemaker] and [[source_generation]]")
        if d.water_region is not None:
            problems.append("domain.water_region: not for solver = 'hybrid' (the water is "
                            "the still water over the bed); remove it")
        if c.source == "model" and self.wave_model is None:
            problems.append("coupling.source = 'model' needs a [wave_model] section (dx, "
                            "layers, incident) for the foreshore; add it, or drive SPH by a "
                            "record (source = 'run:DIR' or 'swash:TABLE')")
        elif c.source == "model" and self.wave_model.incident is None:
            problems.append("coupling.source = 'model' needs [wave_model.incident], the waves "
                            "entering at x_min; add it, or drive SPH by a record (source = "
                            "'run:DIR' or 'swash:TABLE')")
        elif c.source != "model" and c.width is None and c.method == "source":
            problems.append("coupling.width: no default for a recorded source; set it (one "
                            "wavelength of the recorded waves)")
        if c.swash_input is not None and not c.source.startswith("swash:"):
            problems.append("coupling.swash_input: only for source = 'swash:...'")
        return problems

    def _generation_problems(self) -> list[str]:
        d, w = self.domain, self.wavemaker
        problems = []
        if w is not None:
            if self.solver != "sph":
                problems.append("wavemaker: a piston wavemaker is for solver = 'sph'; the wave "
                                "model takes [wave_model.incident] instead")
            if not d.x_min < w.x < d.x_max:
                problems.append(f"wavemaker.x = {w.x}: outside the tank {d.x_min}..{d.x_max}; "
                                "put the piston face inside, leaving room behind it for its "
                                "backward stroke")
            if w.absorption is not None and w.type == "solitary":
                problems.append("wavemaker.awas: active absorption needs a target wave "
                                "(regular, irregular or series), not a solitary wave; set "
                                "awas = false")
        sources = self.source_generation
        if sources and self.solver != "sph":
            problems.append("source_generation: a source zone is for solver = 'sph'")
        if sources and w is not None:
            problems.append("source_generation: this tank has a [wavemaker] too; generate "
                            "with one of them (remove [wavemaker] or the source zone)")
        for i, sg in enumerate(sources):
            if not d.x_min < sg.x < d.x_max:
                problems.append(f"source_generation[{i}].x = {sg.x}: outside the tank "
                                f"{d.x_min}..{d.x_max}; move the zone's centre inside")
            elif sg.width is not None and not d.x_min <= sg.x - sg.width / 2 < \
                    sg.x + sg.width / 2 <= d.x_max:
                problems.append(f"source_generation[{i}]: the zone {sg.x - sg.width / 2:g}.."
                                f"{sg.x + sg.width / 2:g} m runs out of the tank "
                                f"{d.x_min}..{d.x_max}; narrow it or move it inside")
        has_period = (w is not None and (w.period or w.tp) is not None) or any(
            sg.wave_period is not None for sg in sources)
        for i, z in enumerate(self.damping):
            if z.length is None and not has_period:
                problems.append(f"damping[{i}].length: no default without a [wavemaker] or "
                                "source zone of given period; set length (one wavelength is "
                                "recommended)")
            if z.z_min is not None and z.z_max is not None and z.z_min >= z.z_max:
                problems.append(f"damping[{i}]: z_min = {z.z_min} >= z_max = {z.z_max}; "
                                "z_min must lie below z_max")
        return problems

    @property
    def generator(self) -> Wavemaker | SourceGeneration | None:
        """What generates the SPH tank's waves from theory: the [wavemaker], else the first
        source zone with a theory target (None for recorded sources)."""
        if self.wavemaker is not None:
            return self.wavemaker
        return next((sg for sg in self.source_generation if sg.type is not None), None)

    def max_depth(self) -> float:
        """Deepest still-water depth over the tank [m]."""
        zb = min(p[1] for p in self.domain.bathymetry)
        return self.domain.still_water_level - zb


def polygon_problems(field: str, points: list[Point]) -> list[str]:
    """Problems of a polygon outline: too few points, zero area, self-intersection."""
    pts = np.asarray(points, dtype=float)
    if len(pts) < 3:
        return [f"{field} has {len(pts)} points: a polygon needs at least 3"]
    n = len(pts)
    for i in range(n):
        for j in range(i + 2, n):
            if i == 0 and j == n - 1:
                continue  # neighbouring edges through the closing vertex
            if segments_cross(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]):
                return [f"{field}: edges {i}-{i + 1} and {j}-{(j + 1) % n} cross (the polygon "
                        "intersects itself); list the corners in order around the outline"]
    x, z = pts[:, 0], pts[:, 1]
    if np.dot(x, np.roll(z, -1)) == np.dot(z, np.roll(x, -1)):
        return [f"{field} = {points}: the outline has zero area; give the corners of a solid"]
    return []


def segments_cross(p1, p2, p3, p4) -> bool:
    def orient(a, b, c):
        return np.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))

    return (orient(p1, p2, p3) * orient(p1, p2, p4) < 0
            and orient(p3, p4, p1) * orient(p3, p4, p2) < 0)


_FIXES = {
    "extra_forbidden": "remove it or correct its spelling; allowed here: {allowed}",
    "finite_number": "give a finite number",
    "string_pattern_mismatch": "use up to 64 letters, digits, '_', '-' and '.', starting "
                               "with a letter",
    "missing": "add it; it has no default",
    "greater_than": "use a value > {gt}",
    "greater_than_equal": "use a value >= {ge}",
    "less_than_equal": "use a value <= {le}",
    "literal_error": "use one of {expected}",
    "too_short": "give at least {min_length} entries",
}


def _allowed_keys(model: type[BaseModel], loc: tuple) -> list[str]:
    """Field names of the model that holds the key at loc, for 'did you mean' messages."""
    for part in loc[:-1]:
        if isinstance(part, int) or model is None:
            continue
        field = model.model_fields.get(part)
        if field is None:
            return []
        ann = field.annotation
        args = getattr(ann, "__args__", ())
        model = next((a for a in (ann, *args) if isinstance(a, type)
                      and issubclass(a, BaseModel)), None)
    return list(model.model_fields) if model else []


def format_errors(err: ValidationError, model: type[BaseModel] | None = None) -> str:
    """One line per problem: the field, the value given, what is wrong and the fix (the keys
    allowed where a key is unknown, from model, default the case)."""
    lines = []
    for e in err.errors():
        loc = ".".join(str(p) for p in e["loc"] if not str(p).startswith(("function-", "tagged")))
        if e["type"] == "value_error":
            lines.append(str(e["msg"]).removeprefix("Value error, "))
            continue
        if e["type"] == "quoted_value":
            lines += [f"{loc + '.' if loc else ''}{k} = {v!r}: {need} is needed, not text; "
                      "fix: write it without quotes" for k, v, need in e["ctx"]["quoted"]]
            continue
        ctx = dict(e.get("ctx", {}))
        ctx["allowed"] = ", ".join(_allowed_keys(model or Case, e["loc"]))
        fix = _FIXES.get(e["type"], "").format(**ctx) if e["type"] in _FIXES else ""
        value = "" if e["type"] == "missing" else f" = {e['input']!r}"
        lines.append(f"{loc}{value}: {e['msg']}" + (f"; fix: {fix}" if fix else ""))
    return "\n".join(lines)


def validate_case(data: dict) -> Case:
    """Validate a parsed case dictionary; raises CaseError, warns with CaseWarning."""
    try:
        case = Case.model_validate(data)
    except ValidationError as err:
        raise CaseError(format_errors(err)) from None
    from .consistency import case_problems

    problems = case_problems(case)
    if problems:
        raise CaseError("\n".join(problems))
    n = case.numerics
    if n.integrator == "verlet" and n.densitydt == "molteni":
        warnings.warn(
            "numerics.integrator = 'verlet' with densitydt = 'molteni': the leapfrog density "
            "update amplifies the diffusion of the hydrostatic gradient (a still tank goes "
            "unstable within a second); use integrator = 'symplectic' or densitydt = 'fourtakas'",
            CaseWarning, stacklevel=2)
    if n.pressure_gradient == "kgc" and n.coefh >= 1.5 and not (
            n.viscotype == "artificial" and n.visco >= 0.01):
        # validation/standing_wave: at alpha 0 the fluid gained 0.034 of the wave's energy over
        # 3 periods at dp 0.02 m (the standard form lost 0.043, kgc at coefh 1.2 lost 0.094).
        warnings.warn(
            f"numerics.coefh = {n.coefh:g} with pressure_gradient = 'kgc' and {n.viscotype} "
            f"viscosity {n.visco:g}: with no artificial viscosity this pair made energy (a "
            "standing wave's fluid gained 3.4 % of the wave's energy in 3 periods at dp 0.02 m, "
            "validation/standing_wave; alpha 0.01 was measured to dissipate); keep "
            "viscotype = 'artificial' with visco >= 0.01, or use coefh = 1.2",
            CaseWarning, stacklevel=2)
    if case.solver != "sph":
        return case
    if n.coefh >= 1.5 and any(g.kind == "overtopping" for g in case.gauges):
        # validation/wave1, "Why the default stays coefh 1.2": the suite's small dike.
        warnings.warn(
            f"numerics.coefh = {n.coefh:g} with an overtopping gauge: the longer kernel runs up "
            "less at a given dp (the suite's small dike overtopped by 0, 12.8 and 18.0 l/m in "
            "6 s at dp 0.03, 0.02 and 0.015 m, against 9.0, 25.6 and 25.7 at coefh 1.2, "
            "viscoboundfactor 1; validation/wave1); for overtopping use coefh = 1.2",
            CaseWarning, stacklevel=2)
    layers = case.max_depth() / case.numerics.dp
    if case.domain.water_region is None and layers < 10:
        warnings.warn(
            f"numerics.dp = {case.numerics.dp}: only {layers:.1f} particles over the depth "
            f"{case.max_depth():.3g} m; use dp <= {case.max_depth() / 10:.3g} for at least 10",
            CaseWarning, stacklevel=2)
    return case


def load_case(path: str | Path) -> Case:
    """Read and validate a TOML case file."""
    return validate_case(read_case_file(path))


def read_case_file(path: str | Path) -> dict:
    """The case file's TOML as a dictionary, its file names made absolute (not validated)."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CaseError(f"case file {path} not found; `hybridflume init NAME` writes one") from None
    except UnicodeDecodeError as err:
        raise CaseError(f"{path}: not UTF-8 text (byte {err.start}: {err.reason}); save it "
                        "as UTF-8 (TOML files are UTF-8)") from None
    except IsADirectoryError:
        raise CaseError(f"{path} is a folder; give the case file (.toml) in it") from None
    except tomllib.TOMLDecodeError as err:
        raise CaseError(f"{path}: not valid TOML ({err}); fix the syntax there") from None
    # A paddle series file and the records that drive a piston, a source zone or the coupling
    # are named relative to the case file; the run keeps their full paths.
    sections = [data.get("wavemaker"), data.get("coupling")]
    if isinstance(data.get("source_generation"), list):
        sections += data["source_generation"]
    for section in sections:
        if isinstance(section, dict):
            _resolve_paths(section, path.parent)
    return data


def _resolve_paths(section: dict, folder: Path) -> None:
    for key in ("file", "swash_input"):
        if isinstance(section.get(key), str) and not Path(section[key]).is_absolute():
            section[key] = str((folder / section[key]).resolve())
    source = section.get("source")
    if isinstance(source, str) and ":" in source:
        kind, _, where = source.partition(":")
        if where and not Path(where).is_absolute():
            section["source"] = f"{kind}:{(folder / where).resolve()}"
