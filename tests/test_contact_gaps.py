"""The chain's small gaps (issue 24, item 3): ``geartrain te --loads`` with units,
``set()`` switching a mesh's STE and variation to the contact model and back, and the
contact results in the train's units (as Response has them)."""

import json
import tomllib

import numpy as np
import pytest
from test_contact_chain import TRAIN
from test_units import _rewrite, si_factor

import geartrain as gt
from geartrain.cli import main
from geartrain.errors import ParameterError
from geartrain.model.trainfile import from_dict

MESH = "pinion-wheel"
RELIEF = "examples/spur_pair_relief.toml"


def _in_system(train, system: str):
    """The same train written in another unit system (every number converted by this
    file's own factors from the exact unit definitions, tests/test_units.py)."""
    doc = tomllib.loads(gt.dumps(train))
    here = train.units
    doc["units"] = system
    return from_dict(
        _rewrite(doc, lambda x, dim: x * si_factor(dim, here) / si_factor(dim, system))
    )


# ---------------------------------------------------------------- --loads with units
def _harris(capsys, path, loads):
    assert main(["te", path, "--mesh", MESH, "--loads", loads, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_cli_loads_take_a_unit_per_value(capsys, tmp_path):
    bare = _harris(capsys, RELIEF, "50:300:6")
    for text in ("50 N m:300 N m:6", "0.05 kN m:300:6", "50000 N mm:0.3 kN m:6"):
        d = _harris(capsys, RELIEF, text)
        np.testing.assert_allclose(d["loads"], bare["loads"], rtol=1e-12)
        np.testing.assert_allclose(d["peak_to_peak"], bare["peak_to_peak"], rtol=1e-12)
    # a train in mm-N-s: bare numbers are N mm, the JSON in the train's units
    mm = tmp_path / "mm.toml"
    gt.save(_in_system(gt.load(RELIEF), "mm-N-s"), mm)
    d = _harris(capsys, str(mm), "50 N m:300 N m:6")
    assert d["units"]["loads"] == "N mm" and d["units"]["peak_to_peak"] == "mm"
    np.testing.assert_allclose(d["loads"], np.array(bare["loads"]) * 1e3, rtol=1e-12)
    np.testing.assert_allclose(d["peak_to_peak"], np.array(bare["peak_to_peak"]) * 1e3, rtol=1e-9)
    assert _harris(capsys, str(mm), "50000:300000:6")["loads"] == pytest.approx(d["loads"])


@pytest.mark.parametrize(
    "loads, fragment",
    [
        ("50:300", "START:STOP:POINTS"),
        ("50:300:0", "POINTS"),
        ("50 N m:300 kg:4", "STOP"),
        ("-5 N m:300 N m:4", "START"),
    ],
)
def test_cli_bad_loads_are_named(capsys, loads, fragment):
    assert main(["te", RELIEF, "--mesh", MESH, "--loads", loads]) == 2
    err = capsys.readouterr().err
    assert err.startswith("geartrain: error:") and fragment in err


# ---------------------------------------------------------------- set() to contact and back
def _plain():
    src = TRAIN.replace('ste = { model = "contact", torque = "150 N m" }\n', "ste = 1e-6\n")
    return gt.loads(src.replace('variation = { model = "contact" }\n', ""))


def test_set_switches_the_ste_and_variation_to_the_contact_model_and_back():
    t = _plain()
    want = gt.loads(TRAIN)  # the same mesh loaded with the contact model
    freqs = [625.0, 1250.0, 1875.0]

    def frf(x, h=1):
        return gt.frf(x, freqs, damping=0.03, excitation=gt.Excitation(harmonic=h)).values

    before = frf(t)
    t.set(MESH, "ste", {"model": "contact", "torque": "150 N m"})
    assert t.element(MESH).attrs["ste"] == 0.0
    for h in (1, 2):
        np.testing.assert_array_equal(frf(t, h), frf(want, h))
    assert not np.allclose(frf(t), before)
    t.set(MESH, "variation", {"model": "contact"})
    kw = dict(damping=0.05, harmonics=32)
    np.testing.assert_array_equal(
        gt.periodic(t, "motor", 1500.0, **kw).spectrum.values,
        gt.periodic(want, "motor", 1500.0, **kw).spectrum.values,
    )
    assert gt.dumps(t) == gt.dumps(want)
    # back: the variation first (it reads what the contact STE computes)
    with pytest.raises(ParameterError, match="variation = { model = 'contact' }"):
        t.set(MESH, "ste", 1e-6)
    assert "ste_orders" in t.element(MESH).attrs["geometry"]  # nothing changed
    t.set(MESH, "variation", None)
    t.set(MESH, "ste", 1e-6)
    assert "ste_orders" not in t.element(MESH).attrs["geometry"]
    np.testing.assert_array_equal(frf(t), before)
    assert gt.dumps(t) == gt.dumps(_plain())


def test_set_contact_ste_is_checked_naming_the_mesh():
    t = _plain()
    with pytest.raises(ParameterError, match="mesh 'pinion-wheel'.*ste.torque"):
        t.set(MESH, "ste", {"model": "contact", "torque": "-3 N m"})
    assert t.element(MESH).attrs["ste"] == 1e-6
    assert "ste_orders" not in t.element(MESH).attrs["geometry"]


# ---------------------------------------------------------------- the train's units
def test_contact_results_are_in_the_trains_units():
    si = gt.loads(TRAIN)
    mm = _in_system(si, "mm-N-s")
    a, b = gt.contact(si, MESH, "150 N m"), gt.contact(mm, MESH, "150 N m")
    assert b.units == "mm-N-s" and b.torque == pytest.approx(150e3, rel=1e-12)
    for name, factor in (("ste", 1e3), ("stiffness", 1e-3), ("amplitude", 1e3),
                         ("line_load", 1e-3), ("pressure", 1e-6)):  # fmt: skip
        np.testing.assert_allclose(getattr(b, name), getattr(a, name) * factor, rtol=1e-9)
    units = b.to_dict()["units"]
    assert (units["ste"], units["stiffness"], units["torque"]) == ("mm", "N/mm", "N mm")
    back = b.to_units("SI")
    np.testing.assert_allclose(back.ste, a.ste, rtol=1e-12)
    assert back.to_dict()["units"]["ste"] == "m"
    h = gt.harris_map(mm, MESH, ["100 N m", "150 N m"])
    ha = gt.harris_map(si, MESH, [100.0, 150.0])
    np.testing.assert_allclose(h.peak_to_peak, ha.peak_to_peak * 1e3, rtol=1e-9)
    grid = {"tip_relief": ["6 um", "8 um"]}
    s, sa = gt.contact_study(mm, MESH, "150 N m", grid), gt.contact_study(si, MESH, 150.0, grid)
    np.testing.assert_allclose(s.peak_to_peak, sa.peak_to_peak * 1e3, rtol=1e-9)
    assert s.to_dict()["units"]["peak_to_peak"] == "mm"


def test_the_contact_ste_drives_a_train_in_any_units_alike():
    """Physical law: the whine of a train does not depend on the units it is written
    in; the STE orders the contact model computes (kept in SI) reach the channels in
    the train's units (a mm train once saw them as mm: 1000 times too small)."""
    si = gt.loads(TRAIN)
    mm = _in_system(si, "mm-N-s")
    freqs = [625.0, 1250.0]
    a, b = gt.frf(si, freqs, damping=0.03), gt.frf(mm, freqs, damping=0.03)
    np.testing.assert_allclose(b.mesh_force(MESH), a.mesh_force(MESH), rtol=1e-9)
    np.testing.assert_allclose(b.dte(MESH), a.dte(MESH) * 1e3, rtol=1e-9)
    pa = gt.periodic(si, "motor", 1500.0, damping=0.05, harmonics=32)
    pb = gt.periodic(mm, "motor", 1500.0, damping=0.05, harmonics=32)
    np.testing.assert_allclose(pb.mesh_force(MESH), pa.mesh_force(MESH), rtol=1e-8,
                               atol=1e-10 * np.abs(pa.mesh_force(MESH)).max())  # fmt: skip
