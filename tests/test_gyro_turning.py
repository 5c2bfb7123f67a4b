"""Campbell diagram, run-up and forced response at speed of a 3-D planetary set whose
carrier turns (issue 27, stop "gyro", item 2; docs/three_d.md, *Turning carriers in
3-D*): the analyses at speed take the carrier's frame of the modes at speed
(``spin_frame(..., carriers=True)``).

Independent checks: the planar limit (the 3-D set with straight teeth, whose in-plane
motion decouples from the out-of-plane one exactly, against planetary_3.toml's planar
set, whose turning frame has its own tests) and the modes at speed (the Campbell
diagram's rows are their frequencies)."""

from __future__ import annotations

import tomllib

import numpy as np
import pytest
from test_gyro_stability import matched

import geartrain as gt
from geartrain.model.trainfile import from_dict

#: Teeth that assemble at three equally spaced planets ((18 + 96) / 3 whole) and make
#: the ring the sun plus two planets.
TEETH = {"sun": 18, "planet": 39, "ring": 96}
ONE_MESH = {"s1.sun-p1": 1e-6} | {
    m: 0.0 for m in ("s1.sun-p2", "s1.sun-p3", "s1.ring-p1", "s1.ring-p2", "s1.ring-p3")
}
RPM = gt.Sweep(100, 6000, 25)


def toothed(path: str, helix: float | None = None, torsion=None) -> gt.GearTrain:
    """A planetary example with teeth (for the mesh orders), its helix set and its
    members' ``torsion`` to ground (``{member: stiffness}``) changed."""
    doc = tomllib.loads(open(path).read())
    s1 = doc["planetary"]["s1"]
    for member, k in (torsion or {}).items():
        s1[member]["torsion"] = k
    for member, z in TEETH.items():
        s1[member]["teeth"] = z
    if helix is not None:
        for key in ("sun_mesh", "ring_mesh"):
            s1[key]["helix"] = helix
    return from_dict(doc)


@pytest.fixture(scope="module")
def pair():
    planar = toothed("examples/planetary_3.toml")
    three = toothed("examples/helical_planetary_3d.toml", helix=0.0)
    return planar, three


def test_campbell_rows_are_the_modes_at_speed_and_hold_the_planar_sets(pair):
    planar, three = pair
    c3 = gt.campbell(three, input="s1.sun", rpm=RPM)
    c2 = gt.campbell(planar, input="s1.sun", rpm=RPM)
    assert c3.gyroscopic and c3.turning_carriers == ["s1.carrier"]
    a, b = np.asarray(c2.natural_frequencies_hz), np.asarray(c3.natural_frequencies_hz)
    for i, n in enumerate(c3.speeds_rpm):
        m = gt.modes_at_speed(three, input="s1.sun", rpm=float(n))
        top = b[i].max()
        assert np.max(np.abs(np.sort(b[i]) - np.sort(m.frequencies_hz))) <= 1e-10 * top
        assert matched(a[i], b[i]) <= 1e-9 * top  # every planar frequency is one of them
    # every crossing of the planar set's modes with a line is one of the 3-D set's
    lines = {}
    for c in c3.crossings:
        lines.setdefault(c.line, []).append(c.rpm)
    assert c2.crossings
    for c in c2.crossings:
        assert min(abs(np.array(lines[c.line]) - c.rpm)) <= 1e-9 * c.rpm, c


def test_forced_response_at_speed_is_the_planar_sets(pair):
    """One sun mesh excited (the sun's translation moves), at 3000 rpm: every planar
    output of the 3-D set equals the planar set's, each relative to its kind's largest
    (the shaft's and pins' forces and the mesh's are one scale)."""
    planar, three = pair
    exc = gt.Excitation(ste=ONE_MESH)
    f = (50.0, 8000.0, 200)
    a = gt.frf(planar, f, input="s1.sun", rpm=3000.0, excitation=exc)
    b = gt.frf(three, f, input="s1.sun", rpm=3000.0, excitation=exc)
    rest = gt.frf(three, f, excitation=exc)
    cols = {o: i for i, o in enumerate(b.outputs)}
    A, B = np.asarray(a.values), np.asarray(b.values)
    R = np.asarray(rest.values)
    scale = {}
    for i, (kind, _, _) in enumerate(a.outputs):
        scale[kind] = max(scale.get(kind, 0.0), float(np.abs(A[:, i]).max()))
    moved = 0.0
    for i, o in enumerate(a.outputs):
        j = cols[o]
        assert np.max(np.abs(A[:, i] - B[:, j])) <= 1e-9 * scale[o[0]], o
        moved = max(moved, float(np.max(np.abs(B[:, j] - R[:, j]))) / scale[o[0]])
    assert moved > 1e-3  # (the carrier's frame changed the response)


def test_runup_is_the_planar_sets(pair):
    planar, three = pair
    ste = {k: ONE_MESH for k in (1, 2)}
    ra = gt.runup(planar, input="s1.sun", rpm=RPM, ste=ste, orders=(1, 2))
    rb = gt.runup(three, input="s1.sun", rpm=RPM, ste=ste, orders=(1, 2))
    top = max(np.max(v["total"]) for v in ra.mesh_force.values())
    for mesh, by in ra.mesh_force.items():
        for k, v in by.items():
            np.testing.assert_allclose(rb.mesh_force[mesh][k], v, rtol=0, atol=1e-9 * top)
    for bearing, parts in ra.bearing_parts.items():
        for p, v in parts.items():
            assert np.max(np.abs(rb.bearing_parts[bearing][p] - v)) <= 1e-9 * top, (bearing, p)
    sun = ra.bearing_parts["s1.sun"]["x"]
    assert np.max(sun) > 1e-3 * top  # (the sun moves: a check that can fail)


def unbalanced(carrier_turns: bool) -> gt.GearTrain:
    """The straight-toothed 3-D set with ``5 g mm`` on the sun: the ring held by its
    torsion and the carrier free (it turns), or the carrier held and the ring free (a
    star: nothing turns but the gears)."""
    star = {"carrier": 1e7, "ring": 0.0}
    t = toothed("examples/helical_planetary_3d.toml", 0.0, None if carrier_turns else star)
    t.set("s1.sun", "unbalance", 5e-6)
    t.set("s1.sun", "unbalance_phase", 30.0)
    return t


def direct_unbalance(t: gt.GearTrain, n: float, frame_ratio: float) -> tuple[float, float]:
    """``|F_x|, |F_y|`` of the sun's bearing at input speed ``n`` (rpm of the sun),
    solved directly on the carrier frame's equations ``M q'' + Omega G q' + (K -
    Omega^2 K_Omega) q = F`` (``spin_frame``'s terms, checked in test_turning_3d.py).
    ``F``: the unbalance ``m e Omega_s^2`` at angle ``phi + Omega_s t`` in the fixed
    frame is, along axes turned by ``Omega_c t``, a force turning at ``w = Omega_s -
    Omega_c``: ``F_x = m e Omega_s^2 e^{i phi}``, ``F_y = -i F_x`` (counter-clockwise)."""
    from geartrain.numeric.assembly import assemble
    from geartrain.numeric.spin import spin_frame

    s = assemble(t)
    assert s.reduction is None
    f = spin_frame(t, s, "s1.sun", carriers=True)
    Om = 2 * np.pi * n / 60.0
    w = Om * (1 - frame_ratio)
    F = np.zeros(len(s.dofs), complex)
    me = t.body("s1.sun")["unbalance"]
    i, j = s.dofs.index("s1.sun.x"), s.dofs.index("s1.sun.y")
    F[i] = me * Om**2 * np.exp(1j * np.radians(30.0))
    F[j] = -1j * F[i]
    D = s.K - Om**2 * f.K_Omega - w**2 * s.M + 1j * w * Om * f.G
    q = np.linalg.solve(D, F)
    k = t.element("s1.sun").attrs["kx"]
    return abs(k * q[i]), abs(k * q[j])


@pytest.mark.parametrize("carrier_turns", [True, False])
def test_sun_unbalance_with_a_fixed_and_a_turning_carrier(carrier_turns):
    """The sun's unbalance in the run-up: with the carrier turning at ``Z_s / (Z_s +
    Z_r)`` of the sun (ring held), at the sun's speed relative to the carrier and the
    size of its own spin; with the carrier held, at 1x. Both against the direct solve."""
    t = unbalanced(carrier_turns)
    ratio = TEETH["sun"] / (TEETH["sun"] + TEETH["ring"]) if carrier_turns else 0.0
    rpm = np.array([3000.0, 40000.0, 70000.0])  # (1x up to ~1 kHz: near the modes)
    r = gt.runup(t, input="s1.sun", rpm=rpm, orders=(1,), damping=0.0)
    (c,) = [c for c in r.components if c.name == "1x unbalance s1.sun"]
    np.testing.assert_allclose(c.frequency_hz, rpm * (1 - ratio) / 60.0, rtol=1e-12)
    for m, n in enumerate(rpm):
        fx, fy = direct_unbalance(t, float(n), ratio)
        parts = c.bearing_parts["s1.sun"]
        assert parts["x"][m] == pytest.approx(fx, rel=1e-8)
        assert parts["y"][m] == pytest.approx(fy, rel=1e-8)
    if carrier_turns:  # (the frame's shift matters: the fixed frame's 1x misses)
        fx, _ = direct_unbalance(t, float(rpm[-1]), 0.0)
        assert abs(c.bearing_parts["s1.sun"]["x"][-1] - fx) > 1e-3 * fx


def test_frf_refuses_an_unbalance_in_a_turning_carriers_frame():
    """gt.frf's unbalance sweeps the body's own 1x; in a turning carrier's frame the
    force is at the relative speed with the absolute spin's size: refused there, with
    the way out (the run-up), and taken where the carrier is held."""
    exc = gt.Excitation.unbalance_only("s1.sun")
    f = (50.0, 2000.0, 20)
    with pytest.raises(gt.errors.ParameterError, match="relative to the carrier"):
        gt.frf(unbalanced(True), f, input="s1.sun", rpm=3000.0, excitation=exc)
    r = gt.frf(unbalanced(False), f, input="s1.sun", rpm=3000.0, excitation=exc)
    assert np.all(np.isfinite(np.asarray(r.values)))
