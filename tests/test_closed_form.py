"""Modes against closed-form answers."""

import math

import numpy as np
import pytest

import geartrain as gt

# closed forms on abstract trains (unit masses, inertias no real disk has): the
# plausibility warning is beside the point here
pytestmark = pytest.mark.filterwarnings(
    "ignore:.*unlikely values:geartrain.errors.GearTrainWarning"
)


def _nonzero(train):
    m = train.modes()
    return m.omega2[~m.rigid], m


def test_gear_pair_without_bearings():
    mp, jp, rp, mg, jg, rg, k = 0.7, 2e-3, 0.03, 1.9, 9e-3, 0.05, 3e8
    t = gt.GearTrain()
    t.add_gear("p", mass=mp, inertia=jp, base_radius=rp)
    t.add_gear("g", mass=mg, inertia=jg, base_radius=rg)
    t.add_mesh("p", "g", stiffness=k)
    with pytest.warns(gt.GearTrainWarning, match="have no bearing"):
        w2, m = _nonzero(t)
    assert len(w2) == 1 and m.n_rigid == 5
    assert w2[0] == pytest.approx(k * (1 / mp + rp**2 / jp + 1 / mg + rg**2 / jg), rel=1e-12)


def test_torsional_pair_with_rigid_bearings():
    jp, rp, jg, rg, k = 2e-3, 0.03, 9e-3, 0.05, 3e8
    t = gt.GearTrain()
    t.add_gear("p", mass=1, inertia=jp, base_radius=rp, bearing="rigid")
    t.add_gear("g", mass=1, inertia=jg, base_radius=rg, bearing="rigid")
    t.add_mesh("p", "g", stiffness=k)
    assert t.dofs == ["p.theta", "g.theta"]
    w2, m = _nonzero(t)
    assert m.n_rigid == 1
    assert w2 == pytest.approx([k * (rp**2 / jp + rg**2 / jg)], rel=1e-12)


def test_two_disk_shaft():
    j1, j2, k = 0.3, 0.7, 1234.0
    t = gt.GearTrain()
    t.add_inertia("a", inertia=j1)
    t.add_inertia("b", inertia=j2)
    t.add_shaft("a", "b", stiffness=k)
    with pytest.warns(gt.GearTrainWarning, match="no gears"):
        w2, m = _nonzero(t)
    assert w2 == pytest.approx([k * (1 / j1 + 1 / j2)], rel=1e-12)


def test_clamped_disk():
    t = gt.GearTrain()
    t.add_gear("a", mass=1, inertia=0.25, base_radius=0.1, bearing="rigid")
    t.add_shaft("a", stiffness=100.0)  # to ground
    m = t.modes()
    assert m.n_rigid == 0
    assert m.omega2 == pytest.approx([400.0], rel=1e-12)


def test_uncoupled_bearing_modes_of_model_a():
    """With every LOA along x, each gear's y motion touches only its bearing: sqrt(ky/m)."""
    t = gt.models.model_a()
    m = t.modes()
    for gear in ("p1", "g1"):
        d = t.graph.nodes[gear]
        f = math.sqrt(t.support(gear)["ky"] / d["mass"]) / (2 * math.pi)
        assert np.min(np.abs(m.frequencies_hz - f)) / f < 1e-12
        mode = int(np.argmin(np.abs(m.frequencies_hz - f)))
        assert m.participation[m.dofs.index(f"{gear}.y"), mode] == pytest.approx(1.0, abs=1e-10)


def test_symmetric_branch_torsional():
    """One pinion driving two identical gears (rigid bearings): the antisymmetric mode
    leaves the pinion still, w^2 = k rg^2/Jg; the symmetric one has w^2 = k(2 rp^2/Jp + rg^2/Jg)."""
    jp, rp, jg, rg, k = 1e-3, 0.02, 6e-3, 0.06, 2e8
    t = gt.GearTrain()
    t.add_gear("p", mass=1, inertia=jp, base_radius=rp, bearing="rigid")
    for g in ("g1", "g2"):
        t.add_gear(g, mass=1, inertia=jg, base_radius=rg, bearing="rigid")
        t.add_mesh("p", g, stiffness=k)
    w2, m = _nonzero(t)
    assert m.n_rigid == 1
    assert sorted(w2) == pytest.approx(
        sorted([k * rg**2 / jg, k * (2 * rp**2 / jp + rg**2 / jg)]), rel=1e-12
    )


def test_three_stage_compound_train_rigid_limit():
    """Motor - shaft - three-stage compound train (very stiff meshes and intermediate
    shafts) - shaft - load. The flexible low modes tend to those of the reduced 3-inertia
    free-free chain, whose w^2 solve a closed-form quadratic."""
    r = {"p1": 0.02, "g1": 0.05, "p2": 0.02, "g2": 0.06, "p3": 0.025, "g3": 0.05}
    J = {n: 1e-4 * (1 + i) for i, n in enumerate(r)}
    jm, jl, km, kl = 2e-3, 5e-3, 50.0, 80.0
    t = gt.GearTrain("three stages")
    t.add_inertia("motor", inertia=jm)
    for n in r:
        t.add_gear(n, mass=1.0, inertia=J[n], base_radius=r[n], bearing="rigid")
    t.add_inertia("load", inertia=jl)
    t.add_shaft("motor", "p1", stiffness=km)
    stiff = 1e11  # w^2 ~1e7 x the soft modes: the limit error is ~1e-6
    for a, b in (("p1", "g1"), ("p2", "g2"), ("p3", "g3")):
        t.add_mesh(a, b, stiffness=stiff)
    t.add_shaft("g1", "p2", stiffness=stiff * 1e-2)
    t.add_shaft("g2", "p3", stiffness=stiff * 1e-2)
    t.add_shaft("g3", "load", stiffness=kl)
    # rigid kinematics in the thesis sign convention: r_a th_a + r_b th_b = 0
    n1 = -r["p1"] / r["g1"]
    n2 = n1 * (-r["p2"] / r["g2"])
    n3 = n2 * (-r["p3"] / r["g3"])
    ratio = {"p1": 1, "g1": n1, "p2": n1, "g2": n2, "p3": n2, "g3": n3}
    j2 = sum(J[n] * ratio[n] ** 2 for n in r)
    # load referred to p1's angle: its shaft sees th_g3 = n3 th_p1
    j1, j3, k1, k2 = jm, jl * n3**2, km, kl * n3**2
    a = j1 * j2 * j3
    b = k1 * j3 * (j1 + j2) + k2 * j1 * (j2 + j3)
    c = k1 * k2 * (j1 + j2 + j3)
    disc = math.sqrt(b * b - 4 * a * c)
    roots = [(b - disc) / (2 * a), (b + disc) / (2 * a)]
    w2, m = _nonzero(t)
    assert m.n_rigid == 1
    assert sorted(w2)[:2] == pytest.approx(roots, rel=1e-5)
