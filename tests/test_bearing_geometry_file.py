"""Rolling bearings from geometry in train files (issue 27): ``geometry = {...}`` on a
bearing gives the stiffness matrix of :mod:`geartrain.geometry.bearings`, the same as
the Python functions compute, in any unit system, and writes back as given."""

import numpy as np
import pytest

import geartrain as gt
from geartrain.components.bearing import DIRECTIONS, stiffness_name
from geartrain.errors import GearTrainError
from geartrain.geometry.bearings import (
    ball_bearing,
    cylindrical_roller_bearing,
    thrust_ball_bearing,
)

HEAD = """
name = "geometry"
dimension = "3d"
{units}
[gears.p]
mass = 1.0
inertia = 0.01
base_radius = 0.04
[[bearings]]
name = "b"
body = "p"
"""
BALL = """[[bearings.geometry]]
type = "ball"
balls = 12
ball_diameter = "11.9 mm"
pitch_diameter = "60 mm"
clearance = "-5 um"
load = [0, "2 kN", 0, 0, 0]
"""
THRUST = """[[bearings.geometry]]
type = "thrust_ball"
balls = 14
ball_diameter = "9.5 mm"
pitch_diameter = "70 mm"
load = [0, 0, "1 kN", 0, 0]
"""
ROLLER = """[bearings.geometry]
type = "roller"
rollers = 14
roller_length = "12 mm"
pitch_diameter = "65 mm"
load = [0, 5000, 0, 0, 0]
slices = 6
fixed = ["z"]
"""


def _matrix(train, name="b"):
    a = train.element(name).attrs
    n = len(DIRECTIONS)
    return np.array([[a.get(stiffness_name(min(i, j), max(i, j)), 0.0) for j in range(n)]
                     for i in range(n)])  # fmt: skip


def test_ball_beside_thrust_in_a_file_equals_the_python_sum():
    t = gt.loads(HEAD.format(units="") + BALL + THRUST)
    K = ball_bearing(12, 11.9e-3, 60e-3, (0, 2000, 0, 0, 0), clearance=-5e-6).K
    K = K + thrust_ball_bearing(14, 9.5e-3, 70e-3, (0, 0, 1000, 0, 0)).K
    np.testing.assert_allclose(_matrix(t), (K + K.T) / 2, rtol=1e-12, atol=1e-12 * K.max())
    # written back as given, and read again to the same matrix, bit for bit
    text = gt.dumps(t)
    assert "geometry = [" in text and 'type = "thrust_ball"' in text
    again = gt.loads(text)
    assert gt.dumps(again) == text
    np.testing.assert_array_equal(_matrix(again), _matrix(t))


def test_roller_in_another_unit_system():
    si = gt.loads(HEAD.format(units="") + ROLLER)
    mm = gt.loads(HEAD.format(units='units = "mm-N-s"') + ROLLER.replace("5000", '"5 kN"'))
    K = cylindrical_roller_bearing(14, 12e-3, 65e-3, (0, 5000, 0, 0, 0), slices=6,
                                   fixed=("z",)).K  # fmt: skip
    np.testing.assert_allclose(_matrix(si), K, rtol=1e-12, atol=1e-12 * K.max())
    # the same bearing in mm-N-s: N/mm, N mm/rad, N/rad
    scale = np.array([1e-3, 1e-3, 1e-3, 1.0, 1.0])
    expect = K * np.outer(scale, scale) / 1e-3
    np.testing.assert_allclose(_matrix(mm), expect, rtol=1e-12, atol=1e-12 * expect.max())


def test_python_api_takes_the_same_table():
    t = gt.GearTrain("api", dimension="3d")
    t.add_gear("p", mass=1.0, inertia=0.01, base_radius=0.04)
    spec = {"type": "ball", "balls": 8, "ball_diameter": 0.012, "pitch_diameter": 0.05,
            "load": [0, 1000, 0, 0, 0]}  # fmt: skip
    t.add_bearing("p", name="b", geometry=spec)
    K = ball_bearing(8, 0.012, 0.05, (0, 1000, 0, 0, 0)).K
    np.testing.assert_allclose(_matrix(t), K, rtol=1e-12, atol=1e-12 * K.max())


@pytest.mark.parametrize(
    "geometry, words",
    [
        ('{ type = "needle", balls = 8 }', ["bearing 'b'", "geometry", "type", "needle"]),
        ('{ type = "ball", balls = 8, ball_diameter = 0.01 }',
         ["bearing 'b'", "geometry", "pitch_diameter is required"]),
        ('{ type = "ball", balls = 8, ball_diameter = 0.01, pitch_diameter = 0.05, rollers = 3 }',
         ["bearing 'b'", "geometry", "unknown key 'rollers'"]),
        ('{ type = "ball", balls = 8, ball_diameter = "1 kg", pitch_diameter = 0.05 }',
         ["bearing 'b'", "ball_diameter"]),
        ('{ type = "ball", balls = 8, ball_diameter = 0.01, pitch_diameter = 0.05, load = [1, 2] }',
         ["bearing 'b'", "geometry", "load must be 5 numbers"]),
        ('{ type = "thrust_ball", balls = 8, ball_diameter = 0.01, pitch_diameter = 0.05, '
         "load = [0, 0, 100, 0, 0] }", ["bearing 'b'", "kx = 0", "beside a radial one"]),
        ('{ type = "ball", balls = 8, ball_diameter = 0.01, pitch_diameter = 0.05, '
         "contact_angle = 25, load = [0, 1000, 0, 0, 0] }", ["bearing 'b'", "F_z >= F_r tan"]),
    ],
)  # fmt: skip
def test_bad_geometry_is_refused_naming_the_bearing_and_key(geometry, words):
    with pytest.raises(GearTrainError) as err:
        gt.loads(HEAD.format(units="") + f"geometry = {geometry}\n")
    for w in words:
        assert w in str(err.value), str(err.value)


def test_geometry_beside_a_matrix_or_a_field_is_refused():
    one = ('geometry = { type = "ball", balls = 8, ball_diameter = 0.01, pitch_diameter = 0.05,'
           " load = [0, 1000, 0, 0, 0] }\n")  # fmt: skip
    with pytest.raises(GearTrainError, match="bearing 'b'.*matrix or geometry"):
        gt.loads(HEAD.format(units="") + one + "matrix = " + str(np.eye(5).tolist()) + "\n")
    with pytest.raises(GearTrainError, match="bearing 'b'.*kx is given twice"):
        gt.loads(HEAD.format(units="") + one + "kx = 1e8\n")
