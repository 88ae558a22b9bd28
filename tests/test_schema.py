"""Each class of bad input fails with a message naming the field, the value and the fix."""

import copy
import warnings

import pytest

from hybridflume.case.schema import CaseError, CaseWarning, load_case, validate_case

from conftest import small_dike_case, tank_case, wave1_case


def _error(data) -> str:
    with pytest.raises(CaseError) as err:
        validate_case(data)
    return str(err.value)


def test_valid_case_gets_seed_defaults():
    case = validate_case(tank_case())
    n = case.numerics
    assert (n.coefh, n.coefsound, n.cflnumber, n.visco) == (1.2, 20.0, 0.2, 0.01)
    assert (n.densitydt, n.densitydt_value, n.integrator) == ("fourtakas", 0.1, "symplectic")


def test_unknown_key_names_it_and_lists_allowed_keys():
    data = tank_case()
    data["numerics"]["cfl"] = 0.2
    msg = _error(data)
    assert "numerics.cfl = 0.2" in msg and "cflnumber" in msg and "spelling" in msg


def test_unknown_top_level_section():
    data = tank_case()
    data["numeric"] = {}
    msg = _error(data)
    assert "numeric" in msg and "allowed here: title, solver, numerics" in msg


def test_non_positive_dp():
    msg = _error(tank_case(dp=-0.01))
    assert "numerics.dp = -0.01" in msg and "use a value > 0" in msg


def test_coarse_dp_warns_with_the_spacing_to_use():
    with pytest.warns(CaseWarning, match=r"numerics.dp = 0.05: only 6.0 particles .* dp <= 0.03"):
        validate_case(tank_case(dp=0.05))


def test_kgc_at_coefh_1_5_without_artificial_viscosity_warns():
    for numerics in ({"visco": 0.0}, {"viscotype": "laminar", "visco": 1e-6}):
        with pytest.warns(CaseWarning, match="this pair made energy"):
            validate_case(tank_case(coefh=1.5, **numerics))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        validate_case(tank_case(coefh=1.5))                 # alpha 0.01: measured to dissipate
        validate_case(tank_case(coefh=1.2, visco=0.0))      # loses energy at alpha 0
        validate_case(tank_case(coefh=1.5, visco=0.0, pressure_gradient="standard"))


def test_coefh_1_5_with_an_overtopping_gauge_warns():
    case = small_dike_case()
    case["numerics"]["coefh"] = 1.5
    with pytest.warns(CaseWarning, match="for overtopping use coefh = 1.2"):
        validate_case(case)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        validate_case(small_dike_case())


def test_verlet_with_molteni_warns():
    with pytest.warns(CaseWarning, match="use integrator = 'symplectic'"):
        validate_case(tank_case(integrator="verlet", densitydt="molteni"))


def test_water_above_the_tank():
    data = tank_case()
    data["domain"]["z_top"] = -0.05
    msg = _error(data)
    assert "domain.z_top = -0.05" in msg and "raise z_top" in msg


def test_self_intersecting_polygon():
    data = tank_case()
    data["structures"] = [{"name": "bowtie", "kind": "polygon",
                           "points": [[0.5, -0.3], [0.7, 0.0], [0.7, -0.3], [0.5, 0.0]]}]
    msg = _error(data)
    assert "structures 'bowtie'.points" in msg and "intersects itself" in msg


def test_bathymetry_must_increase_and_cover_the_tank():
    data = tank_case()
    data["domain"]["bathymetry"] = [[0.0, -0.3], [0.6, -0.3], [0.5, -0.3]]
    msg = _error(data)
    assert "x must increase strictly" in msg and "extend the profile" in msg


def test_wrong_choice_lists_the_choices():
    msg = _error(tank_case(integrator="euler"))
    assert "numerics.integrator = 'euler'" in msg and "'symplectic' or 'verlet'" in msg


def test_gauge_problems():
    data = tank_case()
    data["gauges"] = [{"name": "v", "kind": "velocity", "x": 0.5}]
    assert "gauge 'v' of kind velocity needs z: add z" in _error(data)
    data["gauges"] = [{"name": "g", "kind": "elevation", "x": 3.0},
                      {"name": "f", "kind": "force", "structure": "dyke"}]
    msg = _error(data)
    assert "gauges 'g'.x = 3.0: outside the tank" in msg
    assert "gauges 'f'.structure = 'dyke': no such structure; use one of ['tank']" in msg
    data["gauges"] = [{"name": "r", "kind": "runup", "x_end": 0.5}]
    assert "gauge 'r' of kind runup needs x: add x" in _error(data)
    data["gauges"] = [{"name": "r", "kind": "runup", "x": 0.6, "x_end": 0.5}]
    assert "gauges 'r'.x_end = 0.5: must lie beyond its x = 0.6" in _error(data)


def test_missing_required_field():
    data = tank_case()
    del data["numerics"]["tmax"]
    assert "numerics.tmax: Field required; fix: add it" in _error(data)


def test_structure_names_unique_and_not_reserved():
    data = tank_case()
    wall = {"name": "tank", "kind": "vertical_wall", "x": 0.8, "thickness": 0.05, "crest": 0.05}
    data["structures"] = [wall, copy.deepcopy(wall)]
    msg = _error(data)
    assert "'tank' is reserved" in msg and "used twice" in msg
    data = wave1_case()
    data["structures"] = [dict(wall, name="wavemaker", x=10.0, crest=0.3)]
    assert "'wavemaker' names the piston" in _error(data)


def test_export_stretch_inside_the_flume():
    data = {"solver": "wave_model", "numerics": {"tmax": 1.0},
            "domain": {"bathymetry": [[0, -0.5], [10, -0.5]], "x_max": 10.0},
            "wave_model": {"dx": 0.05, "export": {"x": [8.0, 12.0], "interval": 0.05}}}
    assert "wave_model.export.x = [8, 12]: outside the flume 0..10" in _error(data)
    data["wave_model"]["export"]["x"] = [5.0, 4.0]
    assert "give [x_start, x_end] with x_start < x_end" in _error(data)


def test_structure_above_the_tank_top():
    data = tank_case()
    data["structures"] = [{"name": "wall", "kind": "vertical_wall", "x": 0.8, "thickness": 0.05,
                           "crest": 0.3}]
    assert "structures 'wall' reaches z = 0.3, above domain.z_top = 0.1" in _error(data)


def test_bad_toml_and_missing_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[numerics\ndp = 1")
    with pytest.raises(CaseError, match="not valid TOML"):
        load_case(bad)
    with pytest.raises(CaseError, match="hybridflume init"):
        load_case(tmp_path / "none.toml")


def test_wave_model_case_needs_its_section_and_supported_gauges():
    data = tank_case()
    data["solver"] = "wave_model"
    assert "solver = 'wave_model' needs a [wave_model] section" in _error(data)
    data["wave_model"] = {"dx": 0.05, "incident": {"type": "spectrum", "hm0": 0.1}}
    assert "needs tp: add tp" in _error(data)
    data["wave_model"]["incident"]["tp"] = 2.0
    data["gauges"] = [{"name": "p", "kind": "pressure", "x": 0.5, "z": -0.1}]
    assert "elevation and velocity gauges only" in _error(data)


def test_sph_case_needs_dp():
    data = tank_case()
    del data["numerics"]["dp"]
    assert "numerics.dp: Field required for solver = 'sph'" in _error(data)


def test_a_crest_the_lattice_moves_warns_with_the_level_it_stands_at():
    """Faces of solids lie whole dp from the still water level: a 0.04 m freeboard stands at
    0.05 m at dp 0.025 m (25 % higher: a warning naming both), 0.06 m at dp 0.03 m as given
    (none). The level in the line is the lattice's own, read off the built particles."""
    from hybridflume.case.geometry import build_particles
    from hybridflume.case.setup import geometric_setup

    def dike(crest, dp):
        data = small_dike_case()
        data["numerics"]["dp"] = dp
        data["structures"][0]["crest"] = crest
        return data

    with pytest.warns(CaseWarning, match=r"'dike': its crest at z = 0.04 m stands at 0.05 m on "
                                         r"the particle lattice .* refine dp"):
        case = validate_case(dike(0.04, 0.025))
    particles = build_particles(case, geometric_setup(case))
    assert particles.z[particles.tag == 1].max() + 0.025 / 2 == pytest.approx(0.05)
    with pytest.warns(CaseWarning, match=r"crest at z = -0.05 m stands at -0.06 m"):
        validate_case(dike(-0.05, 0.03))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        validate_case(dike(0.06, 0.03))
        validate_case(dike(0.062, 0.03))        # within a tenth of the freeboard
