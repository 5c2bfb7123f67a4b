"""Beam outputs in the run-up (issue 27): a shaft's shear force, bending moment, axial
force and torque per order against speed.

Independent source: ``gt.frf`` at each speed alone (its own analysis at that ``rpm``,
the excitation of one mesh line group at order ``k``, at the component's frequency),
a second path through the same model; the power sum over the groups and orders checked
from the components; units by the factor between unit systems."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
BEAM_KINDS = ("beam_shear", "beam_moment", "beam_axial", "beam_torque")
RPM = np.array([800.0, 2500.0, 4000.0])
ZETA = 0.02


@pytest.fixture(scope="module")
def train():
    """The two-stage helical reduction with two elements per shaft (80 DOFs): three
    beam shafts geared together, on rolling bearings."""
    sys.path.insert(0, str(EXAMPLES))
    try:
        from helical_two_stage_3d import build
    finally:
        sys.path.remove(str(EXAMPLES))
    return build(2)


@pytest.fixture(scope="module")
def run(train):
    return gt.runup(train, input="a", rpm=RPM, orders=(1, 2), damping=ZETA, outputs=BEAM_KINDS)


def test_beam_outputs_at_each_speed_and_order_equal_the_frf(train, run):
    """Every component's beam output phasors at every speed = gt.frf at that speed and
    the component's frequency, with the component's own excitation."""
    meshes = list(run.mesh_force)
    elements = {e for per in run.beam_outputs.values() for e in per}
    assert elements == {f"{s}.e{k}" for s in "abc" for k in (0, 1)}
    assert len(run.components) == 4  # orders 1, 2 of two stages
    for comp in run.components:
        own = {m: (True if m in comp.meshes else 0.0) for m in meshes}
        exc = gt.Excitation(ste=own, harmonic=comp.order)
        for i, n in enumerate(RPM):
            f = comp.frequency_hz[i]
            one = gt.frf(
                train,
                [f],
                damping=ZETA,
                excitation=exc,
                input=run.input,
                rpm=n,
                outputs=list(BEAM_KINDS),
            )
            ref = {o: one.values[0, j] for j, o in enumerate(one.outputs)}
            assert set(ref) == set(comp.beam_phasors)
            scale = max(abs(v) for o, v in ref.items() if o[0] == "beam_moment")
            assert scale > 0
            for o, v in ref.items():
                top = max(abs(w) for p, w in ref.items() if p[0] == o[0])
                assert abs(comp.beam_phasors[o][i] - v) <= 1e-12 * top, (comp.name, n, o)
            for (kind, e), a in comp.beam_output.items():  # the amplitude: |x, y| or |v|
                parts = [abs(v) for o, v in ref.items() if o[:2] == (kind, e)]
                assert a[i] == pytest.approx(np.sqrt(np.sum(np.square(parts))), rel=1e-12)


def test_beam_outputs_add_in_power_over_groups_and_orders(run):
    for kind, per in run.beam_outputs.items():
        for e, curves in per.items():
            by_order = {
                k: np.sqrt(
                    sum(c.beam_output[(kind, e)] ** 2 for c in run.components if c.order == k)
                )
                for k in run.orders
            }
            for k in run.orders:
                np.testing.assert_allclose(curves[k], by_order[k], rtol=1e-12)
            total = np.sqrt(sum(v**2 for v in by_order.values()))
            np.testing.assert_allclose(curves["total"], total, rtol=1e-12)
            if kind in ("beam_shear", "beam_moment"):  # parts: |total|^2 = x^2 + y^2
                parts = run.beam_parts[kind][e]
                np.testing.assert_allclose(np.hypot(parts["x"], parts["y"]), total, rtol=1e-12)
    # a helical train loads the shafts in bending, axially and in torsion
    for kind in BEAM_KINDS:
        assert np.max(run.beam_outputs[kind]["b.e0"]["total"]) > 0


def test_one_element_and_the_json_and_units(train, run):
    one = gt.runup(
        train, input="a", rpm=RPM, orders=(1, 2), damping=ZETA, outputs="beam_moment:b.e1"
    )
    assert list(one.beam_outputs) == ["beam_moment"]
    assert list(one.beam_outputs["beam_moment"]) == ["b.e1"]
    np.testing.assert_allclose(
        one.beam_outputs["beam_moment"]["b.e1"]["total"],
        run.beam_outputs["beam_moment"]["b.e1"]["total"],
        rtol=1e-12,
    )
    d = run.to_dict()
    m = d["beam_moment"]["b.e1"]
    assert set(m) == {"1", "2", "total", "x", "y", "magnitude"}
    assert m["magnitude"] == m["total"]
    assert set(d["beam_axial"]["b.e1"]) == {"1", "2", "total"}
    assert d["units"]["beam_moment"].startswith("torque [N m]")
    assert d["units"]["beam_shear"].startswith("force [N]")
    # mm-N-s: a moment in N mm is 1000 times its N m; a force unchanged
    mm = run.to_units("mm-N-s")
    for kind, factor in (("beam_moment", 1e3), ("beam_torque", 1e3), ("beam_shear", 1.0)):
        np.testing.assert_allclose(
            mm.beam_outputs[kind]["b.e1"]["total"],
            factor * run.beam_outputs[kind]["b.e1"]["total"],
            rtol=1e-14,
        )
        c0, c1 = run.components[0], mm.components[0]
        np.testing.assert_allclose(
            c1.beam_output[(kind, "b.e1")], factor * c0.beam_output[(kind, "b.e1")], rtol=1e-14
        )
    np.testing.assert_allclose(
        mm.beam_parts["beam_moment"]["b.e1"]["x"],
        1e3 * run.beam_parts["beam_moment"]["b.e1"]["x"],
        rtol=1e-14,
    )
    # without outputs= nothing changes: no beam keys
    plain = gt.runup(train, input="a", rpm=RPM[:1], orders=(1,), damping=ZETA)
    assert plain.beam_outputs == {} and "beam_moment" not in plain.to_dict()


def test_bad_beam_requests_are_refused_naming_them(train):
    planar = gt.load(EXAMPLES / "model_c_teeth.toml")
    with pytest.raises(gt.ParameterError, match=r"'beam_moment'.*'.*' is planar"):
        gt.runup(planar, input="driver", rpm=[1000.0], outputs=["beam_moment"])
    with pytest.raises(gt.TopologyError, match=r"beam_moment:s\.e9.*no beam_moment for 's\.e9'"):
        gt.runup(train, input="a", rpm=[1000.0], outputs=["beam_moment:s.e9"])
    with pytest.raises(gt.ParameterError, match=r"'mesh_stiffness'"):
        gt.runup(train, input="a", rpm=[1000.0], outputs=["mesh_stiffness"])
    with pytest.raises(gt.ParameterError, match=r"not 'bearing_moment'"):
        gt.runup(train, input="a", rpm=[1000.0], outputs=["bearing_moment"])
    with pytest.raises(gt.ParameterError, match="string"):
        gt.runup(train, input="a", rpm=[1000.0], outputs=[3])
    # time_varying=True gives them too now (tests/test_runup_tv_beam.py)


def test_cli_outputs(train, tmp_path, capsys):
    import json

    from geartrain.cli import main

    path = tmp_path / "two_stage.toml"
    path.write_text(gt.dumps(train))
    args = [
        "runup",
        str(path),
        "--input",
        "a",
        "--rpm",
        "800:4000:3",
        "--orders",
        "1,2",
        "--damping",
        str(ZETA),
    ]
    assert main([*args, "--outputs", "beam_moment:b.e1, beam_torque", "--json"]) in (0, None)
    d = json.loads(capsys.readouterr().out)
    ref = gt.runup(
        train,
        input="a",
        rpm=gt.Sweep(800, 4000, 3),
        orders=(1, 2),
        damping=ZETA,
        outputs=["beam_moment:b.e1"],
    )
    np.testing.assert_allclose(
        d["beam_moment"]["b.e1"]["total"],
        ref.beam_outputs["beam_moment"]["b.e1"]["total"],
        rtol=1e-12,
    )
    assert set(d["beam_torque"]) == {f"{s}.e{k}" for s in "abc" for k in (0, 1)}
    planar = EXAMPLES / "model_c_teeth.toml"
    bad = ["runup", str(planar), "--input", "driver", "--rpm", "1000", "--outputs", "beam_shear"]
    assert main(bad) == 2
    assert "geartrain: error: runup: outputs 'beam_shear'" in capsys.readouterr().err


def test_unbalance_source_beam_moment_equals_the_frf():
    """A shaft-order component (Friswell's rotor, an unbalance on disk d1): its beam
    moments at every speed = gt.frf of the same source at that speed."""
    from geartrain.analysis.campbell import mesh_line_groups
    from geartrain.analysis.runup import shaft_sources
    from geartrain.numeric.assembly import frozen

    t = gt.load(EXAMPLES / "friswell_rotor.toml")
    t.set("d1", "unbalance", "20 g mm")
    rpm = np.array([500.0, 1500.0, 3500.0])
    r = gt.runup(t, input="s", rpm=rpm, damping=ZETA, outputs=["beam_moment", "beam_shear"])
    (comp,) = r.components
    assert comp.name == "1x unbalance d1" and comp.kind == "shaft"
    unit = mesh_line_groups(frozen(t), r.input, who="test")[0]
    ((name, _, slope, exc, _),) = shaft_sources(frozen(t), unit, [], 1)
    assert name == comp.name
    for i, n in enumerate(rpm):
        assert comp.frequency_hz[i] == pytest.approx(slope * n, rel=1e-12)
        one = gt.frf(t, [slope * n], damping=ZETA, excitation=exc, input=r.input, rpm=n,
                     outputs=["beam_moment", "beam_shear"])  # fmt: skip
        for kind in ("beam_moment", "beam_shear"):
            ref = {o: one.values[0, j] for j, o in enumerate(one.outputs) if o[0] == kind}
            top = max(abs(v) for v in ref.values())
            assert top > 0
            for o, v in ref.items():
                assert abs(comp.beam_phasors[o][i] - v) <= 1e-12 * top, (n, o)
    # one source: its curve is the total
    m = r.beam_outputs["beam_moment"]["s.e2"]
    np.testing.assert_allclose(m["1x unbalance d1"], m["total"], rtol=1e-14)
