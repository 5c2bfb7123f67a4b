"""Plausibility of gears and meshes from design data (issue 13): an inertia no body of
that mass inside its tip (or rim) circle can have, a contact ratio below 1 and a gear
that cannot fit its centre distance; each names the component and the field. The
bounds are closed forms written out here."""

import math
import warnings

import pytest

import geartrain as gt
from geartrain.errors import ParameterError

M = 3e-3


def _messages(action):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        action()
    return [str(w.message) for w in caught if w.category is gt.GearTrainWarning]


def _joined(t, body):
    """A motor on a shaft, so that the train validates."""
    t.add_inertia("motor", inertia=0.01)
    t.add_shaft("motor", body, stiffness=1e4)
    return t


def small_pinion(factor, base=False):
    """A 7-tooth pinion shifted +0.6 (undercut limit 0.59): its tip radius is 1.55
    r_b, so J up to 2.4 m r_b^2 is possible; ``factor`` times m r_a^2 (or m r_b^2)."""
    z, x = 7, 0.6
    r_a = (z * M + 2 * M * (1 + x)) / 2  # ISO 21771 tip, h_aP* = 1
    r_b = z * M * math.cos(math.radians(20)) / 2
    t = gt.GearTrain("small", units="m-N-s")
    m = 0.05
    J = factor * m * (r_b if base else r_a) ** 2
    t.add_gear("p", teeth=z, module=M, face_width=0.02, shift=x, mass=m, inertia=J,
               bearing="rigid")  # fmt: skip
    return _joined(t, "p"), r_a / r_b


@pytest.mark.parametrize("factor", [0.5, 0.99])
def test_an_inertia_within_m_r_tip_squared_is_silent(factor):
    t, ratio = small_pinion(factor)
    assert ratio**2 > 2.25  # beyond the 1.5 r_b rule of thumb, yet possible
    assert _messages(t.validate) == []


def test_an_inertia_beyond_m_r_tip_squared_is_impossible():
    t, _ = small_pinion(1.01)
    text = _messages(t.validate)
    assert len(text) == 1 and "gear 'p': inertia" in text[0] and "tip radius" in text[0], text
    assert "J <= m r_max^2" in text[0]


def test_without_design_data_the_rule_of_thumb_stays():
    t = gt.GearTrain("plain", units="m-N-s")
    r = 0.02
    t.add_gear("p", mass=1.0, inertia=2.3 * r * r, base_radius=r, bearing="rigid")
    _joined(t, "p")
    assert any("more than a thin ring at 1.5 r_b" in m for m in _messages(t.validate))


def test_a_ring_with_its_rim_is_bounded_by_the_rim():
    t = gt.GearTrain("ring", units="m-N-s")
    D = 0.3
    t.add_ring("r", teeth=80, module=M, face_width=0.03, outer_diameter=D, bearing="rigid")
    _joined(t, "r")
    m = t.body("r")["mass"]
    t.set("r", "inertia", 1.01 * m * (D / 2) ** 2)
    text = _messages(t.validate)
    assert any("ring 'r': inertia" in x and "rim's outer radius" in x for x in text), text
    t.set("r", "inertia", 0.99 * m * (D / 2) ** 2)
    assert _messages(t.validate) == []


def _pair(addendum, position=False, stiffness="iso6336"):
    t = gt.GearTrain("pair", units="m-N-s")
    t.add_gear("p", teeth=20, module=M, face_width=0.04, addendum=addendum, bearing="rigid",
               **({"position": (0.0, 0.0)} if position else {}))  # fmt: skip
    t.add_gear("g", teeth=61, module=M, face_width=0.04, addendum=addendum, bearing="rigid",
               **({"position": (0.1215, 0.0)} if position else {}))  # fmt: skip
    t.add_mesh("p", "g", stiffness=stiffness)
    return t


def eps_alpha(h):
    """Spec §3 at the reference distance (alpha_wt = 20 degrees), tips d + 2 h m."""
    a, alpha = 0.1215, math.radians(20)
    path = -a * math.sin(alpha)
    for z in (20, 61):
        r_a, r_b = (z * M + 2 * h * M) / 2, z * M * math.cos(alpha) / 2
        path += math.sqrt(r_a**2 - r_b**2)
    return path / (math.pi * M * math.cos(alpha))


@pytest.mark.parametrize(
    "position, stiffness", [(False, "iso6336"), (True, "iso6336"), (True, 5e8)]
)
def test_a_contact_ratio_below_one_warns_naming_the_mesh(position, stiffness):
    eps = eps_alpha(0.55)
    assert eps < 1
    text = _messages(lambda: _pair(0.55, position, stiffness))
    ours = [m for m in text if m.startswith("mesh 'p-g'") and "eps_alpha" in m]
    assert len(ours) == 1 and f"{eps:.4g}" in ours[0], text
    assert _messages(lambda: _pair(0.6, position, stiffness)) == []  # eps 1.06


def test_a_positioned_mesh_reports_its_contact_ratio():
    t = _pair(1.0, position=True, stiffness=5e8)
    assert t.derived("p-g")["eps_alpha"] == pytest.approx(eps_alpha(1.0), rel=1e-12)


def test_a_gear_that_cannot_fit_its_centre_distance():
    """Tip clearance at the reference distance is m (0.25 - x1 - x2): shifts of +0.3
    each put each tip 0.35 m into the other's root."""
    t = gt.GearTrain("tight", units="m-N-s")
    t.add_gear("p", teeth=20, module=M, face_width=0.04, shift=0.3, position=(0.0, 0.0))
    t.add_gear("g", teeth=61, module=M, face_width=0.04, shift=0.3, position=(0.1215, 0.0))
    with pytest.raises(ParameterError, match=r"mesh 'p-g': 'p' cannot fit 0.1215 m from 'g'"):
        t.add_mesh("p", "g", stiffness=5e8)
    assert t.meshes == []
