"""Inputs that used to escape as non-geartrain exceptions, or to pass silently, from
the issue 11 list: each is refused at the boundary with a named geartrain error."""

import math

import numpy as np
import pytest

import geartrain as gt

PAIR = """
[gears.p]
mass = {mass}
inertia = 1e-3
base_radius = 0.03
bearing = {{ kx = 1e8, ky = 1e8 }}
[gears.g]
mass = 1.0
inertia = 1e-3
base_radius = 0.05
bearing = {{ kx = 1e8, ky = 1e8 }}
[[meshes]]
driver = "p"
driven = "g"
stiffness = 1e8
ste = 1e-5
"""


def test_python_ints_beyond_float_range():
    t = gt.GearTrain()
    with pytest.raises(gt.ParameterError, match="gear 'p': mass must be finite.*digits"):
        t.add_gear("p", mass=10**400, inertia=1e-3, base_radius=0.03)


def test_toml_integer_beyond_the_digit_limit(tmp_path):
    with pytest.raises(gt.TrainFileError, match="cannot read a value"):
        gt.loads(PAIR.format(mass="1" * 5000))


def test_non_string_entries_in_order():
    text = 'order = ["p", 1]\n' + PAIR.format(mass=1.0)
    with pytest.raises(gt.TrainFileError, match="'order' must list every"):
        gt.loads(text)


def test_not_utf8(tmp_path):
    path = tmp_path / "t.toml"
    path.write_bytes(PAIR.format(mass=1.0).encode("utf-8") + b"# \xff\xfe\n")
    with pytest.raises(gt.TrainFileError, match="not a UTF-8 text file"):
        gt.load(path)


def test_shaft_whose_first_end_is_ground():
    t = gt.models.model_a()
    with pytest.raises(gt.TopologyError, match="cannot be 'ground'"):
        t.add_shaft("ground", "load", stiffness=1.0)


def test_negative_constant_ste_is_refused_like_a_negative_function():
    t = gt.loads(PAIR.format(mass=1.0))
    for ste in (-1e-6, lambda f: -1e-6 * np.ones_like(f)):
        with pytest.raises(gt.ParameterError, match="ste of mesh 'p-g' must be >= 0"):
            gt.frf(t, (10, 1000, 5), excitation=gt.Excitation(ste=ste))


def test_no_excitation_at_all_is_said():
    t = gt.loads(PAIR.format(mass=1.0))
    with pytest.warns(gt.GearTrainWarning, match="no excitation acts"):
        r = gt.frf(t, (10, 1000, 5), excitation=gt.Excitation(ste=False, friction=False))
    assert not np.any(r.values)


def test_cli_json_is_strict():
    from geartrain.cli import _strict_json

    assert _strict_json({"a": [1.0]}) == '{"a": [1.0]}'
    with pytest.raises(gt.GearTrainError, match="non-finite"):
        _strict_json({"a": [math.nan]})


@pytest.mark.parametrize("tol", [-1.0, 0.0, 1.5, math.nan, "small", True])
def test_rigid_tol_is_checked(tol):
    with pytest.raises(gt.ParameterError, match="rigid_tol"):
        gt.models.model_a().modes(rigid_tol=tol)
    with pytest.raises(gt.ParameterError, match="rigid_tol"):
        gt.frf(gt.models.model_a(), (10, 100, 3), rigid_tol=tol)


@pytest.mark.parametrize("outputs", [3, [3], ["mesh_force", None], object()])
def test_outputs_are_checked(outputs):
    with pytest.raises(gt.ParameterError, match="outputs"):
        gt.frf(gt.models.model_a(), (10, 100, 3), outputs=outputs)


def test_executor_is_checked():
    s = gt.Study(gt.models.model_a(), {"a": {}})
    with pytest.raises(gt.ParameterError, match="executor"):
        s.run((10, 100, 3), executor="pool")


def test_stiffness_that_overflows_the_matrices():
    t = gt.models.model_a()
    t.set("p1-g1", "stiffness", 1e308)
    with pytest.warns(gt.GearTrainWarning), pytest.raises(gt.ParameterError, match="overflows"):
        t.modes()
