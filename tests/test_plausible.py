"""Plausibility warnings (issue 11): valid but unlikely values a gear engineer would
want to hear about, each naming the component, and silence for real gears."""

import warnings

import pytest
from randomtrains import random_train

import geartrain as gt


def _messages(action):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        action()
    return [str(w.message) for w in caught if w.category is gt.GearTrainWarning]


def _pair(inertia=None, friction=0.05, angle=0.0, units="m-N-s"):
    t = gt.GearTrain("pair", units=units)
    m, r = 2.0, 0.05
    t.add_gear(
        "p",
        mass=m,
        inertia=m * r * r / 2 if inertia is None else inertia,
        base_radius=r,
        bearing=(1e8, 1e8),
    )
    t.add_gear("g", mass=4.0, inertia=4.0 * 0.08**2 / 2, base_radius=0.08, bearing=(1e8, 1e8))
    t.add_mesh("p", "g", stiffness=3e8, ste=1e-6, friction=friction, angle=angle)
    return t


@pytest.mark.parametrize(
    "inertia, expected",
    [
        (2.0 * 0.05**2 * 3, "3 m r_b^2"),  # more than a thin ring at 1.5 r_b
        (2.0 * 0.05**2 * 1e-4, "0.0001 m r_b^2"),  # a unit slip: g for kg
    ],
)
def test_inertia_no_disk_of_that_mass_and_radius_has(inertia, expected):
    text = _messages(lambda: _pair(inertia).modes())
    assert any("gear 'p'" in m and expected in m for m in text), text


@pytest.mark.parametrize("ratio", [0.5, 1.0, 2.2, 0.002])  # disk, ring, just inside
def test_plausible_inertias_are_silent(ratio):
    assert _messages(lambda: _pair(2.0 * 0.05**2 * ratio).modes()) == []


@pytest.mark.parametrize(
    "change, expected",
    [({"friction": 0.35}, "friction coefficient 0.35"), ({"angle": 400.0}, "LOA angle 400")],
)
def test_mesh_values_outside_what_gears_have(change, expected):
    text = _messages(lambda: _pair(**change).modes())
    assert any("mesh 'p-g'" in m and expected in m for m in text), text


@pytest.mark.parametrize("change", [{"friction": 0.3}, {"angle": -360.0}, {"angle": 200.0}])
def test_mesh_values_at_the_limits_are_silent(change):
    assert _messages(lambda: _pair(**change).modes()) == []


def test_unknown_units_are_named():
    # an unknown system is an error (tests/test_units.py); the known ones are silent
    with pytest.raises(gt.ParameterError, match="units = 'furlong-stone-fortnight'"):
        _pair(units="furlong-stone-fortnight")
    for units in ("", "SI", "in-lbf-s", "mm-N-s"):
        assert _messages(lambda u=units: _pair(units=u)) == []


@pytest.mark.parametrize("seed", range(30))
def test_real_gears_are_never_called_unlikely(seed):
    """Steel disks of 10-150 mm with random stiffnesses: no plausibility warning."""
    text = _messages(lambda: random_train(seed).modes())
    assert not any("unlikely" in m for m in text), text
    for make in (gt.models.model_a, gt.models.model_b, gt.models.model_c):
        assert not any("unlikely" in m for m in _messages(lambda mk=make: mk().modes()))
