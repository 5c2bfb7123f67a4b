"""CLI ``--orders`` of runup and campbell take hunting orders ``q/L`` (issue 24, item 2
of "hunting"), named in JSON as the Python API names them (``"1/25"``); a bad part
exits 2 naming the part."""

import json
from fractions import Fraction

import numpy as np
import pytest
from test_contact_hunting import TRAIN

import geartrain as gt
from geartrain.cli import main

PITCH = ", ".join(["4e-6", "-4e-6"] + ["0.0"] * 23)


@pytest.fixture(scope="module")
def path(tmp_path_factory):
    src = TRAIN.replace(
        'flank = { tip_relief = "8 um", tip_relief_diameter = "77 mm" }',
        f"flank = {{ pitch_deviations = [{PITCH}] }}",
    ).replace(
        'ste = { model = "contact", torque = "150 N m" }',
        'ste = { model = "contact", torque = "150 N m", positions = 32, orders = 4 }',
    )
    p = tmp_path_factory.mktemp("hunt") / "hunt.toml"
    p.write_text(src.replace('variation = { model = "contact" }\n', ""))
    return p


def test_runup_orders_take_fractions_as_the_python_api(path, capsys):
    argv = ["runup", str(path), "--input", "motor", "--rpm", "600:2400:4", "--damping", "0.03"]
    assert main([*argv, "--orders", "2/50,3/50,1,2", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    orders = (Fraction(1, 25), Fraction(3, 50), 1, 2)  # 2/50 is the order 1/25
    with pytest.warns(gt.GearTrainWarning, match=r"order\(s\) 3/50 "):  # no line: 25 cycles
        r = gt.runup(gt.load(path), input="motor", rpm=np.linspace(600, 2400, 4), orders=orders,
                     damping=0.03)  # fmt: skip
    want = json.loads(json.dumps(r.to_dict()))  # the Python API's own JSON names
    assert d["orders"] == want["orders"] == ["1/25", "3/50", 1, 2]
    assert [c["order"] for c in d["components"]] == ["1/25", "3/50", 1, 2]
    got = d["mesh_force"]["pinion-wheel"]
    np.testing.assert_allclose(got["1/25"], want["mesh_force"]["pinion-wheel"]["1/25"], rtol=1e-12)
    assert max(got["1/25"]) > 0


def test_campbell_orders_take_fractions(path, capsys):
    assert main(["campbell", str(path), "--input", "motor", "--orders", "1/25,1", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    line = next(ln for ln in d["lines"] if ln["name"] == "1/25x mesh pinion-wheel")
    mesh = next(ln for ln in d["lines"] if ln["name"] == "1x mesh pinion-wheel")
    assert line["order"] == pytest.approx(mesh["order"] / 25, rel=1e-12)


@pytest.mark.parametrize("bad", ["1,x", "1/0", "0", "-1/2", "1.5", "1/50/2", "1,,2", "1e3"])
@pytest.mark.parametrize("command", ["runup", "campbell"])
def test_a_bad_part_exits_2_naming_it(path, capsys, command, bad):
    argv = [command, str(path), "--input", "motor", "--orders", bad]
    if command == "runup":
        argv += ["--rpm", "600:2400:4"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("geartrain: error: --orders")
    part = {"1,x": "'x'", "1,,2": "''"}.get(bad, repr(bad))
    assert f"part {part}" in err and "Traceback" not in err


def test_noise_orders_take_fractions_and_its_json_names_them(path, tmp_path, capsys):
    """``geartrain noise --orders`` takes hunting orders as runup does (it refused them),
    its JSON and the Python result's ``to_json`` name them ``"1/25"`` (a Fraction is not
    JSON), and the CLI's levels are the Python API's."""
    rows = ["frequency_hz," + ",".join(f"re({b}:{d}->mic),im({b}:{d}->mic)"
                                       for b in ("pinion", "wheel") for d in "xy")]  # fmt: skip
    rows += [f"{f:g}," + ",".join(["1e-3,0"] * 4) for f in np.geomspace(1, 40000, 60)]
    transfer = tmp_path / "flat.csv"
    transfer.write_text("\n".join(rows) + "\n")
    argv = ["noise", str(path), "--transfer", str(transfer), "--input", "motor",
            "--rpm", "600:2400:4", "--orders", "1/25,1", "--json"]  # fmt: skip
    assert main(argv) == 0
    d = json.loads(capsys.readouterr().out)
    r = gt.noise(gt.load(path), transfer, input="motor", rpm=np.linspace(600, 2400, 4),
                 orders=(Fraction(1, 25), 1))  # fmt: skip
    want = json.loads(r.to_json())
    assert d["orders"] == want["orders"] == ["1/25", 1]
    np.testing.assert_allclose(d["level_db"]["mic"]["1/25"], want["level_db"]["mic"]["1/25"],
                               rtol=1e-12)  # fmt: skip
    assert max(want["level_db"]["mic"]["1/25"]) > -999  # a line, not silence


def test_a_hunting_order_at_the_contact_ffts_rounding_is_no_line(path):
    """One displaced pinion tooth repeats every 25 mesh cycles: order 1/50 (and 101/50)
    is no line, though the contact FFT leaves some 1e-17 of the largest there. The
    run-up treats it as none, as the periodic state's default lines do (HUNTING_NOISE):
    zero components and the warning, where it reported 2e-17 N; 1/25 is a line."""
    from geartrain.errors import GearTrainWarning

    t = gt.load(path)
    rpm = np.linspace(600, 2400, 4)
    with pytest.warns(GearTrainWarning, match=r"order\(s\) 1/50, 101/50 "):
        r = gt.runup(t, input="motor", rpm=rpm, orders=(Fraction(1, 50), Fraction(101, 50),
                                                         Fraction(1, 25)))  # fmt: skip
    force = {c.order: c.mesh_force["pinion-wheel"] for c in r.components}
    assert np.all(force[Fraction(1, 50)] == 0) and np.all(force[Fraction(101, 50)] == 0)
    ref = gt.frf(t, [float(Fraction(1, 25)) * 25 * 2400 / 60], damping=0.02,
                 excitation=gt.Excitation(harmonic=Fraction(1, 25)))  # fmt: skip
    assert force[Fraction(1, 25)][-1] == pytest.approx(abs(ref.mesh_force("pinion-wheel")[0]),
                                                      rel=1e-10)  # fmt: skip
