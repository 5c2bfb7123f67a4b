"""One speed argument (issue 21, item 6): ``rpm`` is a number, an explicit ascending
array (those speeds, as given) or ``gt.Sweep(start, stop, points)``, checked by one
validator for every analysis that takes speeds.

The references: the diagram's speeds are the ones given, exactly; its natural
frequencies at each are the single-speed solve's (``modes_at_speed``, another route
through the turning frame) and its mesh lines the kinematics' mesh frequencies
(``train.speeds``); every analysis over speed solves each speed on its own, so one speed
alone gives that speed's row of the array.
"""

from __future__ import annotations

import inspect
import json

import numpy as np
import pytest
from conftest import EXAMPLES

import geartrain as gt
from geartrain.analysis.damping import SPEED_DAMPING
from geartrain.cli import main

PLANETARY = EXAMPLES / "planetary_5.toml"
TEETH = EXAMPLES / "model_c_teeth.toml"
VARYING = EXAMPLES / "spur_pair_varying.toml"


def test_campbell_runs_at_exactly_the_given_speeds():
    t = gt.load(PLANETARY)
    given = [1000, 2000, 3000]
    c = gt.campbell(t, input="s5.carrier", rpm=given, orders=(1,))
    assert c.speeds_rpm.tolist() == given  # three speeds, not 3,000 from 1000 to 2000
    assert c.gyroscopic
    for i, n in enumerate(given):
        single = gt.modes_at_speed(t, input="s5.carrier", rpm=n).frequencies_hz
        np.testing.assert_allclose(c.natural_frequencies_hz[i], single, rtol=1e-12, atol=1e-9)
        mesh_hz = t.speeds(input="s5.carrier", rpm=n).mesh_hz
        for ln in (ln for ln in c.lines if ln.kind == "mesh"):
            want = ln.order * abs(mesh_hz[ln.meshes[0]])
            assert ln.slope * n + ln.offset == pytest.approx(want, rel=1e-12)


def test_a_sweep_is_its_evenly_spaced_values():
    s = gt.Sweep(1000, 3000, 5)
    assert (s.start, s.stop, s.points) == (1000.0, 3000.0, 5)
    np.testing.assert_array_equal(s.values, [1000.0, 1500.0, 2000.0, 2500.0, 3000.0])
    t = gt.load(PLANETARY)
    a = gt.campbell(t, input="s5.carrier", rpm=s, orders=(1,))
    b = gt.campbell(t, input="s5.carrier", rpm=np.array([1000, 1500, 2000, 2500, 3000]))
    np.testing.assert_array_equal(a.speeds_rpm, b.speeds_rpm)
    np.testing.assert_array_equal(a.natural_frequencies_hz, b.natural_frequencies_hz)


def test_one_speed_is_that_row_of_the_array():
    t = gt.load(TEETH)
    many = gt.runup(t, input="driver", rpm=[1000.0, 2000.0, 3000.0], orders=(1, 2))
    one = gt.runup(t, input="driver", rpm=2000.0, orders=(1, 2))
    assert one.speeds_rpm.tolist() == [2000.0]
    for m, per in many.mesh_force.items():
        np.testing.assert_allclose(one.mesh_force[m]["total"], per["total"][1:2], rtol=1e-12)
    v = gt.load(VARYING)
    many = gt.stability(v, input="p", rpm=[4000.0, 8000.0], damping=0.01)
    one = gt.stability(v, input="p", rpm=8000.0, damping=0.01)
    np.testing.assert_allclose(one.max_multiplier, many.max_multiplier[1:], rtol=1e-12)


def test_the_speed_analyses_share_one_signature():
    analyses = (
        gt.campbell,
        gt.runup,
        gt.stability,
        gt.stability_chart,
        gt.simulate_sweep,
        gt.modes_at_speed,
    )
    for f in analyses:
        params = list(inspect.signature(f).parameters.values())
        assert params[0].name == "train" and params[0].kind is params[0].POSITIONAL_OR_KEYWORD
        assert [p.name for p in params[1:3]] == ["input", "rpm"], f.__name__
        assert all(p.kind is p.KEYWORD_ONLY for p in params[1:]), f.__name__
        damping = inspect.signature(f).parameters.get("damping")
        # the analyses of forces and stability damp; the diagram and the modes are of
        # the undamped system and take no damping
        assert (damping is None) == (f in (gt.campbell, gt.modes_at_speed)), f.__name__
        if damping is not None:
            assert damping.default == SPEED_DAMPING == 0.02, f.__name__


@pytest.mark.parametrize(
    "args, match",
    [
        ((0, 6000, 1), "Sweep: rpm points must be at least 2, got 1"),
        ((0, 6000, 10.5), "Sweep: rpm points must be a whole number"),
        ((0, 6000, True), "Sweep: rpm points must be a whole number"),
        ((6000, 0, 10), r"Sweep: rpm stop \(0\) must be greater than rpm start \(6000\)"),
        ((0, float("nan"), 10), "Sweep: rpm stop must be finite"),
        (("0", 6000, 10), "Sweep: rpm start must be a number, got str '0'"),
    ],
)
def test_a_bad_sweep_is_refused_naming_rpm_and_the_field(args, match):
    with pytest.raises(gt.ParameterError, match=match):
        gt.Sweep(*args)


def test_each_analysis_bounds_the_speeds_its_own_way():
    t = gt.load(TEETH)
    with pytest.raises(gt.ParameterError, match="campbell: rpm start must be >= 0"):
        gt.campbell(t, input="driver", rpm=gt.Sweep(-10, 6000, 10))
    with pytest.raises(gt.ParameterError, match=r"stability: every rpm must be > 0 \(at rest"):
        gt.stability(gt.load(VARYING), input="p", rpm=[0, 1000])
    with pytest.raises(gt.ParameterError, match="rpm must be speeds in ascending order"):
        gt.simulate_sweep(t, input="driver", rpm=[2000, 1000])
    # one speed only, signed where the analysis allows it
    for call in (
        lambda: gt.modes_at_speed(t, input="driver", rpm=[1000, 2000]),
        lambda: t.modes(input="driver", rpm=gt.Sweep(0, 100, 3)),
        lambda: gt.simulate(t, 0.01, input="driver", rpm=[1000, 2000]),
        lambda: gt.frf(t, (10, 100, 3), input="driver", rpm=np.array([1000.0, 2000.0])),
    ):
        with pytest.raises(gt.ParameterError, match="rpm must be one speed"):
            call()
    assert gt.modes_at_speed(t, input="driver", rpm=-1000).rpm == -1000.0


@pytest.mark.parametrize(
    "text, speeds",
    [
        ("1000,2000,3000", [1000.0, 2000.0, 3000.0]),
        ("2500", [2500.0]),
        ("0:6000:7", [0.0, 1000.0, 2000.0, 3000.0, 4000.0, 5000.0, 6000.0]),
    ],
)
def test_cli_rpm_reads_a_sweep_one_speed_or_those_speeds(text, speeds, capsys):
    assert main(["campbell", str(TEETH), "--input", "driver", "--rpm", text, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["speeds_rpm"] == speeds


@pytest.mark.parametrize(
    "text, match",
    [
        ("1000,x", "--rpm must be START:STOP:POINTS"),
        ("3000,1000", "rpm must be speeds in ascending order"),
        ("0:6000:2.5", "--rpm POINTS must be a whole number"),
        ("6000:0:10", "rpm stop"),
    ],
)
def test_cli_bad_rpm_exits_2(text, match, capsys):
    assert main(["runup", str(TEETH), "--input", "driver", f"--rpm={text}"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("geartrain: error: ") and match in err
