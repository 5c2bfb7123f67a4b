"""Run-up response: each order at its own frequency against ``gt.frf``, the power sum
of orders against single-order runs, K_v, planet mesh phasing, the JSON and the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
from geartrain.cli import main

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
MODEL_C = EXAMPLES / "model_c_teeth.toml"
WIND = EXAMPLES / "wind_turbine.toml"
PLANETARY = EXAMPLES / "planetary_5.toml"
ZETA = 0.02


@pytest.fixture(scope="module")
def model_c():
    return gt.load(MODEL_C)


@pytest.fixture(scope="module")
def run(model_c):
    return gt.runup(
        model_c, input="driver", rpm=gt.Sweep(100, 3000, 7), orders=(1, 2, 3), damping=ZETA
    )


def _ste_only(train, meshes, k, amplitude=True):
    """The excitation of one mesh line group at order k: its own STE, no other mesh's."""
    names = list(train.speeds(input=train.bodies[0], rpm=1.0).mesh_hz)
    return gt.Excitation(ste={m: (amplitude if m in meshes else 0.0) for m in names}, harmonic=k)


def test_fixed_speed_equals_frf(model_c, run):
    """At every speed, the response to order k of a mesh equals gt.frf at k f_mesh."""
    f1 = model_c.speeds(input="driver", rpm=1.0).mesh_hz
    for comp in run.components:
        (mesh,) = comp.meshes
        exc = _ste_only(model_c, comp.meshes, comp.order)
        for i in (0, 3, 6):
            n = run.speeds_rpm[i]
            f = comp.order * f1[mesh] * n
            assert comp.frequency_hz[i] == pytest.approx(f, rel=1e-12)
            r = gt.frf(model_c, [f], damping=ZETA, excitation=exc)
            for m in ("p1-g1", "p2-g2"):
                ref = abs(r.mesh_force(m)[0])
                assert comp.mesh_force[m][i] == pytest.approx(ref, rel=1e-10, abs=1e-300)
            for b in ("p1", "g1", "p2", "g2"):
                ref = r.bearing_force(b)[0]
                assert comp.bearing_force[b][i] == pytest.approx(ref, rel=1e-10)


def test_orders_add_in_power(model_c, run):
    """The total is sqrt(sum |F_k|^2) of separate single-order runs."""
    single = {
        k: gt.runup(model_c, input="driver", rpm=gt.Sweep(100, 3000, 7), orders=(k,), damping=ZETA)
        for k in (1, 2, 3)
    }
    for kind in ("mesh_force", "bearing_force"):
        for c, per in getattr(run, kind).items():
            for k in (1, 2, 3):
                np.testing.assert_allclose(per[k], getattr(single[k], kind)[c][k], rtol=1e-12)
                np.testing.assert_allclose(getattr(single[k], kind)[c]["total"], per[k], rtol=1e-12)
            power = sum(getattr(single[k], kind)[c]["total"] ** 2 for k in (1, 2, 3))
            np.testing.assert_allclose(per["total"], np.sqrt(power), rtol=1e-12)


def test_groups_of_one_order_add_in_power(run):
    """Model C's two meshes are separate excitations (no shared body): an order's force
    is the power sum of the two."""
    for m in ("p1-g1", "p2-g2"):
        for k in (1, 2, 3):
            comps = [c for c in run.components if c.order == k]
            assert len(comps) == 2
            power = sum(c.mesh_force[m] ** 2 for c in comps)
            np.testing.assert_allclose(run.mesh_force[m][k], np.sqrt(power), rtol=1e-12)


def test_k_v(model_c, run):
    assert run.k_v is None
    assert "k_v" not in run.to_dict()
    r = gt.runup(
        model_c,
        input="driver",
        rpm=gt.Sweep(100, 3000, 7),
        damping=ZETA,
        load={"p1-g1": 250.0, "p2-g2": 340.0},
    )
    for m, f0 in (("p1-g1", 250.0), ("p2-g2", 340.0)):
        np.testing.assert_allclose(
            r.k_v[m], 1 + np.abs(run.mesh_force[m]["total"]) / f0, rtol=1e-12
        )
    one = gt.runup(model_c, input="driver", rpm=gt.Sweep(100, 3000, 7), damping=ZETA, load=100.0)
    assert sorted(one.k_v) == ["p1-g1", "p2-g2"]
    np.testing.assert_allclose(one.k_v["p1-g1"], 1 + run.mesh_force["p1-g1"]["total"] / 100)


def test_ste_per_order(model_c, run):
    """Order amplitudes: a number for every mesh, or per mesh; the response is linear."""
    r = gt.runup(
        model_c,
        input="driver",
        rpm=gt.Sweep(100, 3000, 7),
        damping=ZETA,
        ste={2: 0.0, 3: {"p1-g1": 1e-4}},  # the file's ste is 5e-5
    )
    for m in ("p1-g1", "p2-g2"):
        np.testing.assert_allclose(r.mesh_force[m][1], run.mesh_force[m][1], rtol=1e-12)
        assert np.all(r.mesh_force[m][2] == 0)
    (c3,) = [c for c in r.components if c.order == 3 and c.meshes == ("p1-g1",)]
    (c3_own,) = [c for c in run.components if c.order == 3 and c.meshes == ("p1-g1",)]
    np.testing.assert_allclose(c3.mesh_force["p2-g2"], 2 * c3_own.mesh_force["p2-g2"], rtol=1e-10)


def test_planet_phasing(tmp_path):
    """A 5-planet set: the order-h response is that of Excitation(harmonic=h), whose
    planet mesh phases differ from the first harmonic's."""
    t = gt.load(PLANETARY)
    body = "s5.sun"
    r = gt.runup(t, input=body, rpm=gt.Sweep(500, 3000, 4), orders=(1, 2, 5), damping=ZETA)
    f1 = t.speeds(input=body, rpm=1.0).mesh_hz
    (comp2,) = [c for c in r.components if c.order == 2]
    assert len(comp2.meshes) == 10  # the sun and ring meshes of the set: one excitation
    names = list(f1)
    for comp in r.components:
        k = comp.order
        f = k * f1[comp.meshes[0]] * r.speeds_rpm

        def at_speed(harmonic, m):  # the carrier turns: each speed's frf at that speed
            exc = gt.Excitation(harmonic=harmonic)
            return np.array([
                np.abs(gt.frf(t, [fi], damping=ZETA, excitation=exc, input=body, rpm=n)
                       .mesh_force(m))[0]
                for fi, n in zip(f, r.speeds_rpm)
            ])  # fmt: skip

        for m in names[:3]:
            np.testing.assert_allclose(comp.mesh_force[m], at_speed(k, m), rtol=1e-10)
        if k != 1:  # the first harmonic's phases give another response at that frequency
            diff = max(np.max(np.abs(at_speed(1, m) - comp.mesh_force[m])) for m in names[:3])
            assert diff > 1e-3 * max(comp.mesh_force[m].max() for m in names[:3])


def test_json_keys(model_c, run):
    d = json.loads(json.dumps(run.to_dict(), allow_nan=False))
    for key in ("speeds_rpm", "orders", "mesh_force", "bearing_force", "units", "components"):
        assert key in d
    assert d["orders"] == [1, 2, 3]
    assert sorted(d["mesh_force"]) == ["p1-g1", "p2-g2"]
    assert sorted(d["mesh_force"]["p1-g1"]) == ["1", "2", "3", "total"]
    assert sorted(d["bearing_force"]) == ["g1", "g2", "p1", "p2"]
    assert len(d["mesh_force"]["p1-g1"]["total"]) == 7
    kv = gt.runup(model_c, input="driver", rpm=gt.Sweep(100, 3000, 7), load=300.0).to_dict()
    assert sorted(kv["k_v"]) == ["p1-g1", "p2-g2"] and kv["load"]["p1-g1"] == 300.0


def test_zero_speed_is_quiet(model_c):
    r = gt.runup(model_c, input="driver", rpm=gt.Sweep(0, 3000, 4))
    for per in r.mesh_force.values():
        assert per["total"][0] == 0 and np.all(per["total"][1:] > 0)


def test_wind_turbine():
    t = gt.load(WIND)
    r = gt.runup(t, input="rotor", rpm=gt.Sweep(1, 20, 40), damping=ZETA)
    assert len(r.components) == 9  # ims, hss and the planetary set, at three orders
    for per in list(r.mesh_force.values()) + list(r.bearing_force.values()):
        assert np.all(np.isfinite(per["total"])) and np.all(per["total"] > 0)


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        ({"input": "nope"}, gt.TopologyError, "unknown input body"),
        ({"rpm": [3000, 100]}, gt.ParameterError, "ascending order"),
        ({"rpm": [-5, 100]}, gt.ParameterError, "every rpm must be >= 0"),
        ({"orders": (0, 1)}, gt.ParameterError, "> 0"),
        ({"orders": (-1,)}, gt.ParameterError, "> 0"),
        ({"ste": {4: 1e-6}}, gt.ParameterError, "not one of orders"),
        ({"ste": {1: {"nope": 1e-6}}}, gt.TopologyError, "unknown mesh"),
        ({"load": -1.0}, gt.ParameterError, "> 0"),
        ({"load": {"nope": 1.0}}, gt.TopologyError, "unknown mesh"),
    ],
)
def test_bad_input(model_c, kwargs, error, match):
    args = {"input": "driver", "rpm": gt.Sweep(100, 3000, 5), **kwargs}
    with pytest.raises(error, match=match):
        gt.runup(model_c, **args)


def test_no_teeth():
    with pytest.raises(gt.TopologyError, match="no mesh with teeth"):
        gt.runup(gt.models.model_c(), input="driver")


def test_cli(tmp_path, capsys):
    assert main(["runup", str(MODEL_C), "--input", "driver", "--rpm", "100:3000:7"]) == 0
    assert "p1-g1" in capsys.readouterr().out
    assert (
        main(
            ["runup", str(MODEL_C), "--input", "driver", "--rpm", "100:3000:7", "--json"]
            + ["--orders", "1,2", "--damping", "0.03", "--load", "p1-g1=250"]
        )
        == 0
    )
    d = json.loads(capsys.readouterr().out)
    assert d["orders"] == [1, 2] and list(d["k_v"]) == ["p1-g1"]
    model = gt.load(MODEL_C)
    ref = gt.runup(model, input="driver", rpm=gt.Sweep(100, 3000, 7), orders=(1, 2), damping=0.03)
    np.testing.assert_allclose(d["mesh_force"]["p2-g2"]["total"], ref.mesh_force["p2-g2"]["total"])
    png = tmp_path / "runup.png"
    args = ["runup", str(MODEL_C), "--input", "driver", "--rpm", "100:3000:7", "--plot", str(png)]
    assert main(args) == 0 and png.stat().st_size > 0
    capsys.readouterr()
    assert main(args) == 2
    assert "exists" in capsys.readouterr().err
    assert main(args + ["--force"]) == 0


@pytest.mark.parametrize(
    "train, extra, match",
    [
        (MODEL_C, ["--input", "nope"], "unknown input body"),
        (MODEL_C, ["--input", "driver", "--rpm", "3000:100:5"], "greater than"),
        (MODEL_C, ["--input", "driver", "--rpm", "100:3000:1"], "at least 2"),
        (MODEL_C, ["--input", "driver", "--rpm", "100:3000"], "START:STOP:POINTS"),
        (MODEL_C, ["--input", "driver", "--orders", "0,1"], "> 0"),
        (MODEL_C, ["--input", "driver", "--orders", "a"], "whole numbers"),
        (MODEL_C, ["--input", "driver", "--load", "x"], "--load"),
        ("model-c", ["--input", "driver"], "no mesh with teeth"),
    ],
)
def test_cli_errors_exit_2(capsys, train, extra, match):
    assert main(["runup", str(train), *extra]) == 2
    err = capsys.readouterr().err
    assert err.startswith("geartrain: error:") and match in err
