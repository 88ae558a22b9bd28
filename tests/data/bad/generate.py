"""Writes the hostile and mistaken cases of this folder (tests/test_bad_input.py): one case per
file, its first line '# expect: TEXT' the words its one-line error must contain. Add a case
here (or a file by hand) for each new schema field's bad values.

    python tests/data/bad/generate.py
"""
import copy
from pathlib import Path

import tomli_w

SPH = {"title": "bad case", "numerics": {"dp": 0.02, "tmax": 1.0},
       "domain": {"bathymetry": [[0.0, -0.3], [2.0, -0.3]], "x_max": 2.0, "z_top": 0.2}}
WAVE = {"solver": "wave_model", "numerics": {"tmax": 2.0},
        "domain": {"bathymetry": [[0.0, -0.4], [10.0, -0.4]], "x_max": 10.0},
        "wave_model": {"dx": 0.05, "sponge_width": 2.0,
                       "incident": {"type": "regular", "height": 0.05, "period": 1.5}}}
WALL = {"name": "wall", "kind": "vertical_wall", "x": 1.5, "thickness": 0.1, "crest": 0.1}
PISTON = {"type": "regular", "x": 0.5, "height": 0.05, "period": 1.5}
SOURCE = {"type": "regular", "x": 1.0, "width": 0.8, "height": 0.04, "period": 1.0}
PISTON_DOMAIN = {"bathymetry": [[-0.5, -0.3], [4.0, -0.3]], "x_min": -0.5, "x_max": 4.0,
                 "z_top": 0.2}

PISTON_SPH = {**SPH, "domain": PISTON_DOMAIN, "wavemaker": PISTON}
HYBRID = {"title": "bad case", "solver": "hybrid", "numerics": {"dp": 0.02, "tmax": 1.0},
          "domain": {"bathymetry": [[0.0, -0.4], [10.0, -0.4]], "x_max": 10.0},
          "wave_model": {"dx": 0.05, "incident": {"type": "regular", "height": 0.05,
                                                  "period": 1.5}},
          "coupling": {"x": 5.0}}


def case(base, path_values=(), **top):
    data = copy.deepcopy(base)
    for path, value in path_values:
        node = data
        for key in path[:-1]:
            node = node.setdefault(key, {}) if isinstance(key, str) else node[key]
        node[path[-1]] = value
    for key, value in top.items():  # None: leave the section out
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    return data


inf, nan = float("inf"), float("nan")
CASES = {
    # non-finite numbers
    "x_max_inf": (case(SPH, [(("domain", "x_max"), inf)]), "domain.x_max = inf"),
    "bathymetry_nan": (case(SPH, [(("domain", "bathymetry"), [[0.0, nan], [2.0, -0.3]])]),
                       "give a finite number"),
    "still_level_nan": (case(SPH, [(("domain", "still_water_level"), nan)]),
                        "domain.still_water_level = nan"),
    "dp_inf": (case(SPH, [(("numerics", "dp"), inf)]), "numerics.dp = inf"),
    "tmax_inf": (case(SPH, [(("numerics", "tmax"), inf)]), "numerics.tmax = inf"),
    "gravity_inf": (case(SPH, [(("numerics", "gravity"), inf)]), "numerics.gravity = inf"),
    "coefsound_inf": (case(SPH, [(("numerics", "coefsound"), inf)]), "numerics.coefsound"),
    "visco_inf": (case(SPH, [(("numerics", "visco"), inf)]), "numerics.visco = inf"),
    "gauge_x_nan": (case(SPH, gauges=[{"name": "g", "kind": "elevation", "x": nan}]),
                    "gauges.0.x = nan"),
    "structure_point_inf": (case(SPH, structures=[{"name": "p", "kind": "polygon", "points":
                                                   [[1, -0.3], [1.2, -0.3], [1.2, inf]]}]),
                            "give a finite number"),
    "dtmin_inf": (case(SPH, [(("numerics", "dtmin"), inf)]), "numerics.dtmin = inf"),
    "wave_height_inf": (case(WAVE, [(("wave_model", "incident", "height"), inf)]),
                        "wave_model.incident.height = inf"),
    # out of range and wrong types
    "dp_zero": (case(SPH, [(("numerics", "dp"), 0.0)]), "use a value > 0"),
    "dp_negative": (case(SPH, [(("numerics", "dp"), -0.01)]), "numerics.dp = -0.01"),
    "dp_text": (case(SPH, [(("numerics", "dp"), "fine")]), "numerics.dp = 'fine'"),
    "tmax_zero": (case(SPH, [(("numerics", "tmax"), 0.0)]), "numerics.tmax = 0.0"),
    "coefh_huge": (case(SPH, [(("numerics", "coefh"), 5.0)]), "use a value <= 3"),
    "cfl_above_one": (case(SPH, [(("numerics", "cflnumber"), 2.0)]), "use a value <= 1"),
    "gamma_below_one": (case(SPH, [(("numerics", "gamma"), 0.5)]), "numerics.gamma = 0.5"),
    "threads_zero": (case(SPH, [(("numerics", "threads"), 0)]), "numerics.threads = 0"),
    "checkpoint_every_zero": (case(SPH, [(("output", "checkpoint_every"), 0)]),
                              "output.checkpoint_every = 0"),
    "gauge_interval_negative": (case(SPH, [(("output", "gauge_interval"), -1.0)]),
                                "output.gauge_interval"),
    "layers_zero": (case(WAVE, [(("wave_model", "layers"), 0)]), "wave_model.layers = 0"),
    "components_huge": (case(SPH, wavemaker={"type": "irregular", "x": 0.5, "hm0": 0.05,
                                             "tp": 1.5, "components": 10_000_000},
                             domain=PISTON_DOMAIN), "use a value <= 2000"),
    "unknown_key": (case(SPH, [(("numerics", "cfl"), 0.2)]), "correct its spelling"),
    "unknown_section": (case(SPH, numeric={}), "allowed here: title"),
    "rho_limits": (case(SPH, [(("numerics", "rhop_out_min"), 1100.0)]), "bracket rho0"),
    "x_max_left_of_x_min": (case(SPH, [(("domain", "x_min"), 3.0)]), "x_max must lie right"),
    "bathymetry_one_point": (case(SPH, [(("domain", "bathymetry"), [[0.0, -0.3]])]),
                             "give at least 2 entries"),
    "bathymetry_not_increasing": (case(SPH, [(("domain", "bathymetry"),
                                              [[0.0, -0.3], [2.0, -0.3], [1.0, -0.2]])]),
                                  "x must increase strictly"),
    "bathymetry_short": (case(SPH, [(("domain", "bathymetry"), [[0.5, -0.3], [2.0, -0.3]])]),
                         "extend the profile"),
    "water_above_tank": (case(SPH, [(("domain", "z_top"), -0.1)]), "raise z_top"),
    # names that NetCDF, file names or HTML would not take
    "gauge_name_slash": (case(SPH, gauges=[{"name": "wg/1", "kind": "elevation", "x": 1.0}]),
                         "letters, digits"),
    "gauge_name_html": (case(SPH, gauges=[{"name": "<b>wg</b>", "kind": "elevation",
                                           "x": 1.0}]), "gauges.0.name"),
    "structure_name_space": (case(SPH, structures=[dict(WALL, name="my wall")]),
                             "structures.0.vertical_wall.name"),
    "gauge_name_twice": (case(SPH, gauges=[{"name": "g", "kind": "elevation", "x": 1.0},
                                           {"name": "g", "kind": "elevation", "x": 1.2}]),
                         "is used twice"),
    "structure_named_tank": (case(SPH, structures=[dict(WALL, name="tank")]),
                             "'tank' is reserved"),
    # geometry conflicts
    "bed_above_top": (case(SPH, [(("domain", "bathymetry"), [[0.0, -0.3], [2.0, 0.5]])]),
                      "at or above domain.z_top"),
    "structures_overlap": (case(SPH, structures=[WALL, dict(WALL, name="wall2", x=1.55)]),
                           "overlap"),
    "structure_outside_tank": (case(SPH, structures=[dict(WALL, x=5.0)]),
                               "outside the tank"),
    "dike_toe_beyond_tank": (case(SPH, structures=[{"name": "dike", "kind": "dike",
                                                    "toe_x": 3.0, "slope": 2.0, "crest": 0.1,
                                                    "crest_width": 0.3}]), "outside the tank"),
    "structure_behind_piston": (case(SPH, wavemaker=PISTON, domain=PISTON_DOMAIN,
                                     structures=[dict(WALL, x=0.2)]),
                                "behind the piston face"),
    "body_into_wall": (case(SPH, structures=[dict(WALL, x=1.8, motion={
        "type": "linear", "velocity": [0.5, 0.0]})]), "through the tank's end wall"),
    "velocity_gauge_in_bed": (case(SPH, gauges=[{"name": "v", "kind": "velocity", "x": 1.0,
                                                 "z": -0.5}]), "inside the bed"),
    "pressure_gauge_above_top": (case(SPH, gauges=[{"name": "p", "kind": "pressure", "x": 1.0,
                                                    "z": 0.5}]), "above the tank top"),
    "gauge_outside_tank": (case(SPH, gauges=[{"name": "g", "kind": "elevation", "x": 3.0}]),
                           "move it inside"),
    "velocity_gauge_without_z": (case(SPH, gauges=[{"name": "v", "kind": "velocity",
                                                    "x": 1.0}]), "needs z"),
    "force_on_no_structure": (case(SPH, gauges=[{"name": "f", "kind": "force",
                                                 "structure": "nothing"}]), "no such structure"),
    "water_region_outside": (case(SPH, [(("domain", "water_region"),
                                         [[3, -0.3], [4, -0.3], [4, 0], [3, 0]])]),
                             "outside the tank"),
    "polygon_self_crossing": (case(SPH, structures=[{"name": "p", "kind": "polygon", "points":
                                                     [[1, -0.3], [1.2, 0.1], [1.2, -0.3],
                                                      [1, 0.1]]}]), "intersects itself"),
    "polygon_zero_area": (case(SPH, structures=[{"name": "p", "kind": "polygon", "points":
                                                 [[1, -0.3], [1.1, -0.2], [1.2, -0.1]]}]),
                          "zero area"),
    "wall_crest_above_top": (case(SPH, structures=[dict(WALL, crest=0.5)]), "raise z_top"),
    # settings that cannot resolve what they ask for
    "dtmin_above_stable": (case(SPH, [(("numerics", "dtmin"), 1.0)]), "a Courant number of 1"),
    "period_too_short_sph": (case(SPH, wavemaker=dict(PISTON, period=0.01),
                                  domain=PISTON_DOMAIN), "wavemaker.period = 0.01"),
    "period_too_short_wave_model": (case(WAVE, [(("wave_model", "incident", "period"), 0.05)]),
                                    "wave_model.incident.period = 0.05"),
    "wave_model_dx_above_domain": (case(WAVE, [(("wave_model", "dx"), 20.0)]),
                                   "cells over the flume"),
    "sponge_wider_than_flume": (case(WAVE, [(("wave_model", "sponge_width"), 12.0)]),
                                "as wide as the flume"),
    "export_outside_flume": (case(WAVE, [(("wave_model", "export"),
                                          {"x": [8.0, 12.0], "interval": 0.05})]),
                             "outside the flume"),
    "wave_model_force_gauge": (case(WAVE, gauges=[{"name": "f", "kind": "force",
                                                   "structure": "tank"}]),
                               "elevation and velocity gauges only"),
    "wave_model_without_section": ({k: v for k, v in WAVE.items() if k != "wave_model"},
                                   "needs a [wave_model] section"),
    "wavemaker_outside_tank": (case(SPH, wavemaker=dict(PISTON, x=5.0)), "wavemaker.x = 5"),
    "wavemaker_without_period": (case(SPH, wavemaker={"type": "regular", "x": 0.5,
                                                      "height": 0.05}, domain=PISTON_DOMAIN),
                                 "needs period"),
    "damping_without_length": (case(SPH, damping=[{"x0": 1.0}]), "damping[0].length"),
    "damping_z_inverted": (case(SPH, damping=[{"x0": 1.0, "length": 0.5, "z_min": 0.0,
                                               "z_max": -0.1}]), "z_min must lie below"),
    "piston_in_wave_model": (case(WAVE, wavemaker=PISTON), "is for solver = 'sph'"),
    "body_into_structure": (case(SPH, structures=[
        {"name": "gate", "kind": "vertical_wall", "x": 0.8, "thickness": 0.05, "crest": 0.1,
         "motion": {"type": "oscillation", "amplitude": [0.3, 0.0], "period": 2.0}},
        {"name": "wall", "kind": "vertical_wall", "x": 1.0, "thickness": 0.1, "crest": 0.1}]),
        "moves into 'wall'"),
    # active absorption
    "awas_delay_word": (case(PISTON_SPH, [(("wavemaker", "awas"), {"delay": "yes"})]),
                        "wavemaker.awas.delay"),
    "awas_drift_limit_above_one": (case(PISTON_SPH, [(("wavemaker", "awas"),
                                                      {"drift_limit": 1.5})]),
                                   "wavemaker.awas.drift_limit = 1.5"),
    "awas_unknown_key": (case(PISTON_SPH, [(("wavemaker", "awas"), {"gauge_dist": 0.1})]),
                         "correct its spelling"),
    # the hybrid model
    "hybrid_without_coupling": (case(HYBRID, coupling=None), "needs a [coupling] section"),
    "coupling_in_sph": (case(HYBRID, solver="sph"), "only for solver = 'hybrid'"),
    "coupling_method_word": (case(HYBRID, [(("coupling", "method"), "paddle")]),
                             "coupling.method = 'paddle'"),
    "coupling_outside": (case(HYBRID, [(("coupling", "x"), 12.0)]), "coupling.x = 12"),
    "coupling_too_close": (case(HYBRID, [(("coupling", "x"), 2.0)]),
                           "move the coupling point shoreward"),
    "coupling_record_missing": (case(HYBRID, coupling={"x": 5.0, "width": 2.0,
                                                       "source": "run:no_such_run"}),
                                "no kinematics.nc"),
    "coupling_with_wavemaker": (case(HYBRID, wavemaker=PISTON), "remove [wavemaker]"),
    "coupling_structure_seaward": (case(HYBRID, structures=[dict(WALL, x=4.0)]),
                                   "starts seaward of coupling.x"),
    "coupling_without_incident": (case(HYBRID, wave_model={"dx": 0.05}),
                                  "needs [wave_model.incident]"),
    "wavemaker_source_not_record": (case(PISTON_SPH, [(("wavemaker", "source"), "run:x")]),
                                    "only for type = 'record'"),
    # source generation
    "source_without_target": (case(SPH, source_generation=[{"x": 1.0, "width": 0.8}]),
                              "give either type"),
    "source_type_and_record": (case(SPH, source_generation=[dict(SOURCE, source="run:x")]),
                               "not both or neither"),
    "source_out_of_tank": (case(SPH, source_generation=[dict(SOURCE, x=0.2)]),
                           "runs out of the tank"),
    "source_centre_outside": (case(SPH, source_generation=[dict(SOURCE, x=5.0)]),
                              "source_generation[0].x = 5.0"),
    "source_with_piston": (case(PISTON_SPH, source_generation=[dict(SOURCE, x=2.0)]),
                           "has a [wavemaker] too"),
    "source_table_falling": (case(SPH, source_generation=[dict(
        SOURCE, weighting="table", table=[[-1, 0], [0.5, 1], [0.2, 1], [1, 0]])]),
        "must increase from -1"),
    "source_table_above_one": (case(SPH, source_generation=[dict(
        SOURCE, weighting="table", table=[[-1, 0], [0, 1.5], [1, 0]])]), "must lie in [0, 1]"),
    "source_table_without_rows": (case(SPH, source_generation=[dict(SOURCE, weighting="table")]),
                                  "exactly when weighting = 'table'"),
    "source_alpha_one": (case(SPH, source_generation=[dict(SOURCE, alpha=1.0)]),
                         "source_generation.0.alpha = 1.0"),
    "source_coefdt_negative": (case(SPH, source_generation=[dict(SOURCE, coefdt=-1.0)]),
                               "source_generation.0.coefdt = -1.0"),
    "source_record_missing": (case(SPH, source_generation=[{"source": "run:no_such_run",
                                                            "x": 1.0, "width": 0.8}]),
                              "no kinematics.nc in"),
    "source_swash_missing": (case(SPH, source_generation=[{"source": "swash:no.tbl", "x": 1.0,
                                                           "width": 0.8}]), "not found"),
    "source_record_without_width": (case(SPH, source_generation=[{"source": "run:x",
                                                                  "x": 1.0}]),
                                    "no default for a recorded source"),
    "source_bad_prefix": (case(SPH, source_generation=[{"source": "file:x", "x": 1.0,
                                                        "width": 0.8}]), "source_generation.0"),
    "source_swash_input_for_run": (case(SPH, source_generation=[{
        "source": "run:x", "swash_input": "INPUT", "x": 1.0, "width": 0.8}]),
        "only for source = 'swash:"),
    # beyond the machine
    "dp_micrometre": (case(SPH, [(("numerics", "dp"), 1e-6)]), "beyond the"),
    "dp_days": (case(SPH, [(("numerics", "dp"), 2e-4)]), "days on this machine"),
    "domain_megametre": (case(SPH, [(("domain", "x_max"), 1e6),
                                    (("domain", "bathymetry"), [[0.0, -0.3], [1e6, -0.3]])]),
                         "GB"),
    "wave_model_dx_micrometre": (case(WAVE, [(("wave_model", "dx"), 1e-6)]),
                                 "days on this machine"),
}



def _violations(info) -> list:
    """Values just outside each bound of a field (annotated_types Gt/Ge/Lt/Le)."""
    import annotated_types as at

    integer = info.annotation in (int, int | None)
    step = 1 if integer else 0.5
    out = []
    for m in info.metadata:
        if isinstance(m, at.Gt):
            out.append(("below", m.gt))
        elif isinstance(m, at.Ge):
            out.append(("below", m.ge - step * max(1, abs(m.ge)) if not integer else m.ge - 1))
        elif isinstance(m, at.Lt):
            out.append(("above", m.lt))
        elif isinstance(m, at.Le):
            out.append(("above", m.le + step * max(1, abs(m.le)) if not integer else m.le + 1))
    return out


def generated_cases() -> dict:
    """For every bounded number of the schema's sections a value just outside each bound, and
    the number written as text: each must be named with its value (`format_errors`)."""
    from hybridflume.case import schema

    sections = [(SPH, schema.Numerics, ("numerics",)), (SPH, schema.Output, ("output",)),
                (WAVE, schema.WaveModelSettings, ("wave_model",)),
                (case(SPH, damping=[{"x0": 1.0, "length": 0.5}]), schema.Damping,
                 ("damping", 0)),
                (case(SPH, source_generation=[SOURCE]), schema.SourceGeneration,
                 ("source_generation", 0)),
                (PISTON_SPH, schema.Wavemaker, ("wavemaker",)),
                (HYBRID, schema.Coupling, ("coupling",))]
    cases = {}
    for base, model, where in sections:
        for name, info in model.model_fields.items():
            dotted = ".".join(str(p) for p in (*where, name))
            tag = "_".join(str(p) for p in (*where, name))
            for side, value in _violations(info):
                cases[f"gen_{tag}_{side}"] = (case(base, [((*where, name), value)]),
                                              f"{dotted} = {value!r}")
            if schema._NEEDED.get(info.annotation) == "a number":
                cases[f"gen_{tag}_text"] = (case(base, [((*where, name), "1")]),
                                            f"{dotted} = '1': a number is needed")
    return cases


HERE = Path(__file__).resolve().parent
VALID = tomli_w.dumps(SPH)
RAW = {  # files that are not TOML at all, or not UTF-8
    "empty": b"# expect: numerics\n",
    "not_toml": b"# expect: not valid TOML\n[numerics\ndp = 0.02\n",
    "latin1_title": ("# expect: not UTF-8\n" + VALID.replace('"bad case"', '"digue \u00e0 Ostende"')
                     ).encode("latin-1"),
}

if __name__ == "__main__":
    for old in HERE.glob("gen_*.toml"):
        old.unlink()
    for name, (data, expect) in {**CASES, **generated_cases()}.items():
        (HERE / f"{name}.toml").write_text(f"# expect: {expect}\n" + tomli_w.dumps(data))
    for name, content in RAW.items():
        (HERE / f"{name}.toml").write_bytes(content)
    print(f"{len(list(HERE.glob('*.toml')))} cases in {HERE}")
