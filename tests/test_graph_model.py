"""The graph model: elements keyed by name, several per pair of bodies, bearings as
edges (to ground or to another body), outputs and labels in each element's own frame."""

import json
import math

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis.labels import label_modes


def stacked_pair(k1=2e8, k2=5e7, m1=1.5, m2=0.4):
    """A gear on its bearing to ground and a second gear on a bearing carried by the
    first (a planet on its carrier, reduced to x): coaxial, and also joined by a shaft,
    so the pair carries two elements."""
    t = gt.GearTrain("stacked")
    t.add_gear("a", mass=m1, inertia=1e-3, base_radius=0.05, bearing=(k1, k1))
    t.add_gear("b", mass=m2, inertia=2e-4, base_radius=0.02)
    t.add_bearing("b", "a", kx=k2, ky=k2)
    t.add_shaft("a", "b", stiffness=800.0)
    t.add_shaft("a", stiffness=300.0)
    return t


def test_bearing_between_bodies_gives_the_two_mass_closed_form():
    k1, k2, m1, m2 = 2e8, 5e7, 1.5, 0.4
    t = stacked_pair(k1, k2, m1, m2)
    assert t.bearings == ["a", "b"] and t.element("b").ends == ("b", "a")
    # x (and y): m1 on k1 to ground, m2 on k2 to m1: det(K - w^2 M) = 0
    a, b, c = m1 * m2, -(m1 * k2 + m2 * (k1 + k2)), k1 * k2
    w2 = sorted(((-b - s * math.sqrt(b * b - 4 * a * c)) / (2 * a)) for s in (1, -1))
    lam = t.modes().omega2
    for root in w2:  # each twice: x and y
        assert np.sum(np.isclose(lam, root, rtol=1e-12)) == 2
    # the bearing force of b is k2 (x_b - x_a), the force it puts on its carrier a
    r = gt.frf(t, (10, 5000, 50), excitation=gt.Excitation(torque={"a": 1.0}))
    assert r.components("bearing_force") == ["a", "b"]


def test_several_elements_per_pair_and_duplicate_rules():
    t = stacked_pair()
    assert {e.kind for e in t.elements() if set(e.ends) == {"a", "b"}} == {"bearing", "shaft"}
    with pytest.raises(gt.TopologyError, match="already joined by shaft 'a=b'"):
        t.add_shaft("b", "a", stiffness=1.0)
    with pytest.raises(gt.TopologyError, match="duplicate element name 'b'"):
        t.add_bearing("b", kx=1.0, ky=1.0)
    t.add_bearing("b", kx=1e6, ky=1e6, name="b-ground")  # a second support, named
    assert t.element("b-ground").ends == ("b", gt.GROUND)


def test_bearings_table_in_train_files_round_trips(tmp_path):
    text = """
[gears.a]
mass = 1.5
inertia = 1e-3
base_radius = 0.05
bearing = { kx = 2e8, ky = 2e8 }
[gears.b]
mass = 0.4
inertia = 2e-4
base_radius = 0.02
[[bearings]]
body = "b"
to = "a"
kx = 5e7
ky = 5e7
cx = 10.0
[[shafts]]
between = ["a", "b"]
stiffness = 800.0
[[shafts]]
between = ["a"]
stiffness = 300.0
"""
    t = gt.loads(text)
    ref = stacked_pair()
    ref.set("b", "cx", 10.0)
    np.testing.assert_array_equal(t.assemble().K, ref.assemble().K)
    np.testing.assert_array_equal(t.assemble().C, ref.assemble().C)
    back = gt.loads(gt.dumps(t))
    assert list(back.graph.edges(keys=True, data=True)) == list(t.graph.edges(keys=True, data=True))
    assert "[[bearings]]" in gt.dumps(t) and 'to = "a"' in gt.dumps(t)
    path = tmp_path / "t.toml"
    gt.save(t, path)
    with pytest.raises(gt.TrainFileError, match="overwrite=True"):
        gt.save(t, path)
    gt.save(t, path, overwrite=True)


def rotated_model_a(alpha: float):
    """Model A turned by ``alpha`` degrees: every LOA at alpha; at 90 degrees each
    bearing's kx and ky swap roles, so the train is Model A seen from another angle."""
    t = gt.models.model_a()
    t.set("p1-g1", "angle", alpha)
    if alpha % 180 == 90:
        for g in t.gears:
            b = t.support(g)
            t.set(g, "bearing.kx", b["ky"])
            t.set(g, "bearing.ky", b["kx"])
    return t


def test_labels_follow_the_line_of_action_not_the_axes():
    reference = [lb.text for lb in label_modes(gt.models.model_a())]
    turned = [lb.text for lb in label_modes(rotated_model_a(90.0))]
    assert turned == reference
    assert any("OLOA" in x for x in reference) and any(
        "LOA," in x or x.endswith("LOA") for x in reference
    )


def test_bearing_forces_along_the_line_of_action_are_invariant_under_rotation():
    grid = (10, 20000, 300)
    r0, r90 = gt.frf(gt.models.model_a(), grid), gt.frf(rotated_model_a(90.0), grid)
    for g in ("p1", "g1"):
        for part in ("loa", "oloa", "magnitude"):
            y0, y1 = np.abs(r0.bearing_force(g, part)), np.abs(r90.bearing_force(g, part))
            np.testing.assert_allclose(y1, y0, rtol=1e-9, atol=1e-12 * y0.max())
        # global parts rotate: x of the turned train is minus y of the original, y is x
        np.testing.assert_allclose(r90.bearing_force(g, "y"), r0.bearing_force(g, "x"), rtol=1e-9)
    np.testing.assert_allclose(
        np.abs(r90.mesh_force("p1-g1")), np.abs(r0.mesh_force("p1-g1")), rtol=1e-9
    )


def test_loa_of_a_gear_with_two_lines_of_action_names_them():
    t = gt.GearTrain("branch")
    t.add_gear("p", mass=0.8, inertia=1e-3, base_radius=0.03, bearing=(3e8, 2e8))
    t.add_gear("g1", mass=2.1, inertia=7e-3, base_radius=0.06, bearing=(4e8, 5e8))
    t.add_gear("g2", mass=1.7, inertia=5e-3, base_radius=0.05, bearing=(2.5e8, 2.2e8))
    t.add_mesh("p", "g1", stiffness=4e8, angle=20.0, ste=1e-5)
    t.add_mesh("p", "g2", stiffness=3.5e8, angle=-145.0, ste=1e-5)
    r = gt.frf(t, (10, 20000, 100))
    with pytest.raises(gt.TopologyError, match=r"p-g1 at 20.0 deg.*p-g2 at -145.0 deg.*loa:p-g1"):
        r.bearing_force("p", "loa")
    psi = math.radians(20.0)
    expected = math.cos(psi) * r.bearing_force("p", "x") + math.sin(psi) * r.bearing_force("p", "y")
    np.testing.assert_allclose(r.bearing_force("p", "loa:p-g1"), expected, rtol=1e-14)
    # g1 has one mesh: its LOA is defined, and loa/oloa keep the magnitude
    loa, oloa = r.bearing_force("g1", "loa"), r.bearing_force("g1", "oloa")
    np.testing.assert_allclose(np.hypot(abs(loa), abs(oloa)), r.bearing_force("g1"), rtol=1e-12)
    d = r.to_dict()
    assert set(d["bearing_force"]["p"]) == {"x", "y", "magnitude"}
    # every gear has x, y and magnitude; loa and oloa are added where its meshes share
    # one line of action (issue 21: a script need not branch per gear)
    assert set(d["bearing_force"]["g1"]) == {"x", "y", "loa", "oloa", "magnitude"}
    json.dumps(d, allow_nan=False)


def test_response_object(tmp_path):
    s = gt.Study(gt.models.model_b(), {"I": {}, "II": {"friction": 0.15}})
    r = s.run((10, 20000, 40)).response
    text = repr(r)
    # a few lines (issue 21: what it is, its sizes, how to get the arrays)
    assert len(text) < 2000 and len(text.splitlines()) <= 5
    assert "2 cases" in text and "40 points" in text and "values (2, 40, " in text
    d = r.to_dict()
    assert np.shape(d["bearing_force"]["p1"]["magnitude"]) == (2, 40)
    path = tmp_path / "study.csv"
    r.to_csv(path)
    rows = path.read_text().splitlines()
    assert rows[0].startswith("case,frequency_hz,") and len(rows) == 1 + 2 * 40
    with pytest.raises(gt.GearTrainError, match="overwrite=True"):
        r.to_csv(path)
    # the unit of each dimension in the train's system (docs/units.md)
    assert r.unit("bearing_force") == "force [lbf]" and r.unit("displacement", "theta") == (
        "angle [rad]"
    )
    ax = r.case(0).plot("bearing_force:p1", "mesh_force:p1-g1")
    assert len(ax.get_lines()) == 2 and ax.get_xscale() == "log"


def test_building_is_linear_in_elements():
    """Element lookups are dictionary hits: adding E elements never scans the others
    (timed in benchmarks/bench_build.py); here, the index agrees with the graph."""
    t = gt.GearTrain()
    for i in range(300):
        t.add_gear(f"g{i}", mass=1.0, inertia=1e-3, base_radius=0.05, bearing=(1e8, 1e8))
        if i:
            t.add_mesh(f"g{i - 1}", f"g{i}", stiffness=1e8)
    assert len(t.elements()) == 300 + 299
    assert all(t.element(e.name).ends == e.ends for e in t.elements())


def test_output_reads_displacements_and_vector_parts():
    r = gt.frf(gt.models.model_a(), (10, 20000, 30))
    np.testing.assert_array_equal(
        r.output("displacement", "p1", "theta"), r.displacement("p1.theta")
    )
    np.testing.assert_array_equal(
        r.output("bearing_force", "p1", "loa"), r.bearing_force("p1", "loa")
    )
    np.testing.assert_array_equal(r.output("mesh_force", "p1-g1"), r.mesh_force("p1-g1"))


def test_small_contracts_of_the_new_api(tmp_path):
    import os
    import stat

    t = gt.models.model_a()
    r = gt.frf(t, (10, 20000, 20))
    with pytest.raises(gt.ParameterError, match="part must be"):
        r.bearing_force("p1", "loa:")
    with pytest.raises(gt.ParameterError, match="not a batch"):
        r.case(0)
    assert repr(r).count("2 bearing_force") == 1  # components, not columns
    with pytest.raises(gt.TopologyError, match="reserved for the ground node"):
        t.add_shaft("load", name="ground", stiffness=1.0)
    # written files get the umask's permissions, not mkstemp's private 0600
    path = tmp_path / "r.csv"
    r.to_csv(path)
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~umask
    # a bearing on a gear whose centre is fixed moves nothing: said, not ignored
    rigid = gt.GearTrain()
    rigid.add_gear("p", mass=1, inertia=1e-3, base_radius=0.03, bearing="rigid")
    rigid.add_gear("g", mass=1, inertia=1e-3, base_radius=0.03, bearing="rigid")
    rigid.add_mesh("p", "g", stiffness=1e8)
    rigid.add_bearing("p", kx=1e8, ky=1e8)
    with pytest.warns(gt.GearTrainWarning, match=r"\['p'\] move no DOF"):
        rigid.validate()


def test_latex_names_stay_distinct():
    from geartrain.numeric.symbolic import symbolic_model

    t = gt.GearTrain()
    for name in ("ab", "a~b", "a^b"):
        t.add_gear(name, mass=1, inertia=1e-3, base_radius=0.03, bearing=(1e8, 1e8))
    t.add_mesh("ab", "a~b", stiffness=1e8)
    t.add_mesh("a~b", "a^b", stiffness=1e8)
    names = symbolic_model(t).latex_names
    masses = [v for v in names.values() if v.startswith("m_")]
    assert len(set(masses)) == 3, masses
