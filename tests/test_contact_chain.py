"""The chain design data -> loaded STE and stiffness -> dynamics (issue 24, item 5): a
mesh's ``ste = { model = "contact" }`` and ``variation = { model = "contact" }`` give
the dynamics exactly what the same STE orders and stiffness table typed by hand give."""

import numpy as np
import pytest

import geartrain as gt
from geartrain.errors import ParameterError

TRAIN = """
name = "spur pair, STE from the teeth"
units = "m-N-s"
[inertias.motor]
inertia = 0.01
[inertias.load]
inertia = 0.5
[gears.pinion]
teeth = 25
module = 3e-3
face_width = 0.03
bore = 0.025
bearing = { kx = 5e8, ky = 5e8 }
flank = { tip_relief = "8 um", tip_relief_diameter = "77 mm" }
[gears.wheel]
teeth = 50
module = 3e-3
face_width = 0.03
bore = 0.04
bearing = { kx = 8e8, ky = 8e8 }
[[meshes]]
driver = "pinion"
driven = "wheel"
stiffness = "iso6336"
ste = { model = "contact", torque = "150 N m" }
variation = { model = "contact" }
[[shafts]]
between = ["motor", "pinion"]
stiffness = 2.0e4
[[shafts]]
between = ["wheel", "load"]
stiffness = 4.0e5
"""


def typed(src: str, geometry: dict) -> str:
    """The same train with the computed STE orders and stiffness typed as tables."""
    amp, ph = geometry["ste_orders"]["amplitude"], geometry["ste_orders"]["phase"]
    values = geometry["contact"]["values"]
    return src.replace(
        'ste = { model = "contact", torque = "150 N m" }',
        f"ste_orders = {{ amplitude = {amp!r}, phase = {ph!r} }}",
    ).replace(
        'variation = { model = "contact" }',
        f'variation = {{ model = "table", values = {values!r} }}',
    )


def pair():
    a = gt.loads(TRAIN)
    return a, gt.loads(typed(TRAIN, a.element("pinion-wheel").attrs["geometry"]))


def test_computed_orders_are_the_contact_analysis():
    a, _ = pair()
    te = gt.contact(a, "pinion-wheel", "150 N m")
    g = a.element("pinion-wheel").attrs["geometry"]
    np.testing.assert_allclose(g["ste_orders"]["amplitude"], te.amplitude[:16], rtol=1e-13)
    np.testing.assert_allclose(
        g["contact"]["values"][:-1], te.stiffness / te.mean_stiffness, rtol=1e-13
    )


@pytest.mark.parametrize("h", [1, 2, 3])
def test_whine_frf_from_contact_equals_typed_orders(h):
    a, b = pair()
    ex = gt.Excitation(harmonic=h)
    ra = gt.frf(a, (100, 5000, 120), excitation=ex)
    rb = gt.frf(b, (100, 5000, 120), excitation=ex)
    x, y = ra.mesh_force("pinion-wheel"), rb.mesh_force("pinion-wheel")
    assert np.max(np.abs(x - y)) <= 1e-12 * np.max(np.abs(y))
    assert np.max(np.abs(y)) > 0


def test_periodic_state_from_contact_stiffness_equals_typed_table():
    # orders = 0 keeps the computed loaded stiffness only, with a flat STE (the STE
    # orders in the periodic state: tests/test_contact_time.py)
    src = TRAIN.replace('torque = "150 N m" }', 'torque = "150 N m", orders = 0 }')
    a = gt.loads(src)
    g = a.element("pinion-wheel").attrs["geometry"]
    assert "ste_orders" not in g
    values = g["contact"]["values"]
    b = gt.loads(
        src.replace('ste = { model = "contact", torque = "150 N m", orders = 0 }\n', "").replace(
            'variation = { model = "contact" }',
            f'variation = {{ model = "table", values = {values!r} }}',
        )
    )
    ripple = {"motor": {3.0: 5.0}}  # a torque ripple drives the varying mesh
    pa = gt.periodic(a, "motor", 1500.0, torque=ripple, harmonics=8)
    pb = gt.periodic(b, "motor", 1500.0, torque=ripple, harmonics=8)
    da, db = pa.to_dict(), pb.to_dict()
    assert da == db
    # and the computed variation matters: a constant stiffness answers otherwise
    c = gt.loads(src.replace('variation = { model = "contact" }', ""))
    assert gt.periodic(c, "motor", 1500.0, torque=ripple, harmonics=8).to_dict() != da


def test_a_changed_flank_derives_the_orders_again():
    a, _ = pair()
    before = list(a.element("pinion-wheel").attrs["geometry"]["ste_orders"]["amplitude"])
    a.set("pinion", "flank", {"tip_relief": "14 um", "tip_relief_diameter": "77 mm"})
    after = a.element("pinion-wheel").attrs["geometry"]["ste_orders"]["amplitude"]
    assert after != before
    te = gt.contact(a, "pinion-wheel", 150.0)
    np.testing.assert_allclose(after, te.amplitude[:16], rtol=1e-13)


def test_round_trip_keeps_the_contact_ste(tmp_path):
    a, _ = pair()
    path = tmp_path / "a.toml"
    gt.save(a, path)
    back = gt.load(path)
    g0 = a.element("pinion-wheel").attrs["geometry"]
    g1 = back.element("pinion-wheel").attrs["geometry"]
    assert g1["ste_orders"] == g0["ste_orders"] and g1["contact"] == g0["contact"]


def test_contact_ste_needs_design_data_and_a_torque():
    bad = TRAIN.replace('stiffness = "iso6336"', "stiffness = 6e8")
    with pytest.raises(ParameterError, match="mesh 'pinion-wheel'.*iso6336"):
        gt.loads(bad)
    with pytest.raises(ParameterError, match="mesh 'pinion-wheel'.*ste.torque"):
        gt.loads(TRAIN.replace('torque = "150 N m"', 'torque = "-3 N m"'))
    no_ste = TRAIN.replace('ste = { model = "contact", torque = "150 N m" }\n', "")
    with pytest.raises(ParameterError, match="variation.*model = 'contact'"):
        gt.loads(no_ste)
