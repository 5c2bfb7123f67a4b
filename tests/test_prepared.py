"""One prepared system (docs/theory.md, *Architecture*): a train is read once into a
frozen snapshot; validation, grouping and assembly happen once per snapshot, whatever
the analysis; reading never mutates the train; its graph is read-only."""

import networkx as nx
import numpy as np
import pytest

import geartrain as gt
from geartrain.numeric import assembly, checks
from geartrain.numeric.assembly import System, prepare


def _counting(monkeypatch):
    calls = {"check": 0, "groups": 0}
    check, groups = checks._check_train, assembly._element_groups

    def counted_check(*a, **k):
        calls["check"] += 1
        return check(*a, **k)

    def counted_groups(*a, **k):
        calls["groups"] += 1
        return groups(*a, **k)

    monkeypatch.setattr(checks, "_check_train", counted_check)
    monkeypatch.setattr(assembly, "_element_groups", counted_groups)
    return calls


def test_frf_at_speed_validates_and_groups_once(monkeypatch):
    t = gt.load("examples/planetary_3.toml")
    carrier = next(b for b in t.bodies if t.body(b)["kind"] == "carrier")
    calls = _counting(monkeypatch)
    gt.frf(t, gt.frequency_grid(points=20), input=carrier, rpm=1000.0)
    assert calls == {"check": 1, "groups": 1}


@pytest.mark.parametrize(
    "run",
    [
        lambda t: t.modes(),
        lambda t: gt.frf(t, gt.frequency_grid(points=20)),
        lambda t: gt.modes_at_speed(t, input="driver", rpm=1500.0),
        lambda t: gt.campbell(t, input="driver", rpm=gt.Sweep(0, 3000, 5)),
    ],
)
def test_reading_never_mutates_the_train(run):
    t = gt.load("examples/model_c_teeth.toml")
    before = gt.dumps(t)
    graph_before = nx.to_dict_of_dicts(t.graph)
    run(t)
    assert gt.dumps(t) == before
    assert nx.to_dict_of_dicts(t.graph) == graph_before


def test_a_stale_drive_is_placed_on_the_snapshot_not_the_train():
    t = gt.GearTrain("pair")
    t.add_inertia("motor", inertia=1e-3)
    kw = dict(teeth=23, module=3e-3, face_width=0.02, bearing={"kx": 1e8, "ky": 1e8})
    t.add_gear("p", position=(0.0, 0.0), **kw)
    t.add_shaft("motor", "p", stiffness=1e4)
    t.add_gear("g", **{**kw, "teeth": 61}, position=(3e-3 * (23 + 61) / 2, 0.0))
    t.add_mesh("p", "g", stiffness="iso6336")
    t.set_drive("motor", -1)
    t.add_gear("g2", **{**kw, "teeth": 31}, position=(3e-3 * (23 + 61 + 61 + 31) / 2, 0.0))
    t.add_mesh("g", "g2", stiffness="iso6336")  # added after the drive: placed later
    assert t.stale
    before = gt.dumps(t)
    snap = t.snapshot()
    assert not snap.stale and snap.frozen and t.stale  # placed on the copy only
    assert gt.dumps(t) == before
    # the analysis reads the placed snapshot: the same numbers as a refreshed train
    fresh = t.copy()
    fresh.refresh()
    np.testing.assert_array_equal(t.modes().frequencies_hz, fresh.modes().frequencies_hz)


def test_a_snapshot_refuses_changes_and_is_independent():
    t = gt.models.model_c()
    snap = t.snapshot()
    with pytest.raises(gt.TopologyError, match="frozen snapshot"):
        snap.set("p1-g1", "stiffness", 1e8)
    with pytest.raises(gt.TopologyError, match="frozen snapshot"):
        snap.add_inertia("extra", inertia=1.0)
    k = t.element("p1-g1").attrs["stiffness"]
    t.set("p1-g1", "stiffness", 2 * k)
    assert snap.element("p1-g1").attrs["stiffness"] == k  # the snapshot kept its value
    assert snap.copy().frozen is False  # a copy of a snapshot is a writable train


def test_the_graph_and_attribute_views_are_read_only():
    t = gt.models.model_c()
    g = t.graph
    with pytest.raises(nx.NetworkXError):
        g.add_node("x")
    body = "p1"
    g.nodes[body]["mass"] = -1.0  # a copy: the train is untouched
    assert t.body(body)["mass"] > 0
    with pytest.raises(TypeError):
        t.body(body)["mass"] = -1.0
    with pytest.raises(TypeError):
        t.element("p1-g1").attrs["stiffness"] = -1.0


def test_a_prepared_system_is_assembled_once_and_shared():
    t = gt.models.model_c()
    s = prepare(t)
    assert isinstance(s, System) and s.train.frozen
    assert prepare(s) is s
    assert gt.frf(s, gt.frequency_grid(points=10)).values.shape[0] == 10
    with pytest.raises(ValueError):
        s.K[0, 0] = 1.0  # shared by every analysis of the snapshot: read-only
    np.testing.assert_array_equal(gt.modal_analysis(s).frequencies_hz, t.modes().frequencies_hz)
    with pytest.raises(gt.ParameterError, match="must be a GearTrain"):
        prepare("model_c")


def test_every_speed_analysis_takes_a_prepared_system():
    t = gt.load("examples/model_c_teeth.toml")
    s = gt.prepare(t)
    a = gt.modes_at_speed(t, input="driver", rpm=1500.0)
    b = gt.modes_at_speed(s, input="driver", rpm=1500.0)
    np.testing.assert_array_equal(a.frequencies_hz, b.frequencies_hz)
    rpm = gt.Sweep(500, 3000, 6)
    c1 = gt.campbell(t, input="driver", rpm=rpm)
    c2 = gt.campbell(s, input="driver", rpm=rpm)
    np.testing.assert_array_equal(c1.natural_frequencies_hz, c2.natural_frequencies_hz)
    r1 = gt.runup(t, input="driver", rpm=rpm)
    r2 = gt.runup(s, input="driver", rpm=rpm)
    assert [k.name for k in r1.components] == [k.name for k in r2.components]
    for k1, k2 in zip(r1.components, r2.components):
        for m in k1.mesh_force:
            np.testing.assert_array_equal(k1.mesh_force[m], k2.mesh_force[m])


def test_one_command_checks_and_groups_the_train_once(monkeypatch, capsys):
    from geartrain.cli import main

    calls = _counting(monkeypatch)
    assert main(["modes", "examples/model_c_teeth.toml"]) == 0
    assert "label" in capsys.readouterr().out
    assert calls == {"check": 1, "groups": 1}


def test_attrs_of_is_a_read_only_view_too():
    t = gt.models.model_c()
    with pytest.raises(TypeError):
        t.attrs_of("element", "p1-g1")["stiffness"] = -1.0
    with pytest.raises(TypeError):
        t.attrs_of("body", "p1")["mass"] = -1.0
