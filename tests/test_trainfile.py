"""Train files: the examples agree with the Python builders; round trips are lossless."""

import numpy as np
import pytest
from conftest import EXAMPLES
from test_assembly import branch_train

import geartrain as gt
from geartrain.numeric.assembly import assemble

BUILDERS = {"a": gt.models.model_a, "b": gt.models.model_b, "c": gt.models.model_c}


@pytest.mark.parametrize("key", BUILDERS)
def test_example_files_equal_python_builders(key):
    from_file = gt.load(EXAMPLES / f"model_{key}.toml")
    built = BUILDERS[key]()
    assert from_file.dofs == built.dofs
    a, b = assemble(from_file), assemble(built)
    np.testing.assert_array_equal(a.M, b.M)
    np.testing.assert_array_equal(a.K, b.K)
    assert from_file.modes().frequencies_hz.tolist() == built.modes().frequencies_hz.tolist()
    for (_, _, d1), (_, _, d2) in zip(from_file.iter_meshes(), built.iter_meshes()):
        assert d1 == d2


def _same(t1, t2):
    assert t1.name == t2.name and t1.units == t2.units
    assert list(t1.graph.nodes(data=True)) == list(t2.graph.nodes(data=True))
    assert list(t1.graph.edges(data=True)) == list(t2.graph.edges(data=True))


@pytest.mark.parametrize("build", [*BUILDERS.values(), branch_train])
def test_round_trip_is_lossless(build, tmp_path):
    t = build()
    t.set(t.meshes[0], "damping", 12.5)
    t.set(t.meshes[0], "arm_driver", -0.1 / 3)
    t.set(t.meshes[0], "ste", 1 / 3 * 1e-5)  # not exactly representable in decimal
    path = tmp_path / "t.toml"
    gt.save(t, path)
    _same(gt.load(path), t)
    assert gt.dumps(gt.load(path)) == gt.dumps(t)


def test_schema_example_from_the_contract():
    text = """
name = "Model A"
units = "in-lbf-s"
[inertias.driver]
inertia = 1.2e-3
[gears.p]
mass = 5.5e-3
inertia = 5.3e-3
base_radius = 1.39
bearing = { kx = 82e4, ky = 73.8e4 }
[gears.g]
mass = 10.6e-3
inertia = 19.5e-3
base_radius = 1.92
bearing = { kx = 98e4, ky = 88.2e4 }
[inertias.load]
inertia = 1.2e-3
[[meshes]]
driver = "p"
driven = "g"
stiffness = 2.77e6
ste = 50e-6
friction = 0.03
angle = 0.0
[[shafts]]
between = ["driver", "p"]
stiffness = 7.09
[[shafts]]
between = ["g", "load"]
stiffness = 10.08
"""
    t = gt.loads(text)
    # without 'order', inertias come first: the same train in another DOF order
    assert t.dofs[:2] == ["driver.theta", "load.theta"]
    f = t.modes().frequencies_hz
    np.testing.assert_allclose(f, gt.models.model_a().modes().frequencies_hz, rtol=1e-9)
    assert t.meshes == ["p-g"]
