"""Resonance avoidance: the optimiser moves a Model C-like train's mesh-loaded modes off
its mesh orders over a speed range, within bounds; the Campbell diagram confirms it."""

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis.avoidance import E_MIN, avoid_resonances, mesh_margin

RPM = (14000.0, 17000.0)


def model_c_with_teeth():
    t = gt.models.model_c()
    for gear, z in zip(t.gears, (26, 36, 36, 26)):  # near the base-radius ratio 1.92/1.39
        t.set(gear, "teeth", z)
    return t


def mesh_crossings(c):
    return [x for x in c.crossings if "mesh" in x.line and x.energy_fraction >= E_MIN]


def test_the_optimiser_moves_the_modes_off_the_mesh_orders_within_bounds():
    t = model_c_with_teeth()
    # before: the Campbell diagram has a mesh-loaded mode on the 1x mesh line in range
    before = gt.campbell(t, input="driver", rpm=gt.Sweep(*RPM, 101), orders=(1, 2, 3))
    assert any(x.energy_fraction > 0.5 for x in mesh_crossings(before))
    assert mesh_margin(t, input="driver", rpm=RPM) == 0.0
    vary = {"p1-g1.stiffness": (2e6, 3.6e6), "p2-g2.stiffness": ("2.4e7 lbf/ft", 3.6e6)}
    r = avoid_resonances(
        t, input="driver", rpm=RPM, vary=vary, teeth={"p1": (22, 30)}, maxiter=8, popsize=8
    )
    assert r.margin_start == 0.0 and r.margin > 0.1
    # every variable within its bounds (a bound with a unit converted: 2.4e7 lbf/ft
    # = 2.4e7 / 12 lbf/in), the teeth a whole number
    assert r.bounds[1][0] == pytest.approx(2.4e7 / 12)
    for (lo, hi), v in zip(r.bounds, r.best):
        assert lo <= v <= hi
    assert r.best[2] == int(r.best[2]) and r.train.body("p1")["teeth"] == int(r.best[2])
    # after: the Campbell diagram of the optimum has no mesh-loaded crossing in range
    assert mesh_crossings(r.after) == [] and mesh_crossings(r.before)
    # and the margin of the optimised train, solved alone, is the optimiser's
    assert mesh_margin(r.train, input="driver", rpm=RPM) == pytest.approx(r.margin, rel=1e-9)
    assert r.to_dict()["variables"] == ["p1-g1.stiffness", "p2-g2.stiffness", "p1.teeth"]


def test_the_margin_is_the_relative_distance_over_the_mesh_share():
    # the closed form on the mode the mesh loads most: above the band by d, share e
    t = model_c_with_teeth()
    c = gt.campbell(t, input="driver", rpm=gt.Sweep(*RPM, 3), orders=(1,))
    x = max(mesh_crossings(c), key=lambda x: x.energy_fraction)
    line = next(ln for ln in c.lines if ln.name == x.line)
    hi = 0.9 * x.rpm  # the band [.., slope hi] ends below the mode
    d = (x.frequency_hz - line.slope * hi) / x.frequency_hz
    m = mesh_margin(t, input="driver", rpm=(0.5 * x.rpm, hi), orders=(1,))
    assert m <= d / x.energy_fraction * (1 + 1e-9)  # the smallest over every mode


def test_bad_avoidance_input():
    t = model_c_with_teeth()
    with pytest.raises(gt.ParameterError, match="low < high"):
        avoid_resonances(t, input="driver", rpm=RPM, vary={"p1-g1.stiffness": (3e6, 2e6)})
    with pytest.raises(gt.ParameterError, match="rpm must have low < high"):
        mesh_margin(t, input="driver", rpm=(5.0, 1.0))
    with pytest.raises(gt.TopologyError, match="no meshes with teeth"):
        mesh_margin(gt.models.model_c(), input="driver", rpm=RPM)
    with pytest.raises(gt.ParameterError, match="give fields"):
        avoid_resonances(t, input="driver", rpm=RPM)
    assert np.isfinite(mesh_margin(t, input="driver", rpm=(100.0, 200.0)))


@pytest.mark.parametrize(
    "orders, fragment",
    [((float("nan"),), "whole numbers"), ((0,), "> 0"), ((-1,), "> 0"), ("abc", "non-empty"),
     ((), "non-empty"), ((1.5,), "whole numbers"), ((True,), "whole numbers")],
)  # fmt: skip
def test_bad_orders_are_refused_before_any_numerics(orders, fragment, monkeypatch):
    """A NaN order gave the margin inf ("no loaded mode"), 0 and -1 a margin, a string a
    raw TypeError, and avoid_resonances refused them only after its whole optimisation:
    now both refuse by name before any eigen-solution (which is made to fail here)."""
    from geartrain.analysis import avoidance

    t = model_c_with_teeth()

    def never(*a, **k):
        raise AssertionError("numerics ran before the orders were checked")

    monkeypatch.setattr(avoidance, "eigensolution", never)
    for call in (lambda: mesh_margin(t, input="driver", rpm=RPM, orders=orders),
                 lambda: avoid_resonances(t, input="driver", rpm=RPM, orders=orders,
                                          vary={"p1-g1.stiffness": (2e6, 3e6)})):  # fmt: skip
        with pytest.raises(gt.ParameterError, match=f"resonance avoidance: .*{fragment}"):
            call()
