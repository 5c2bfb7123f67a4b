"""Mesh phasing of a planetary set (Parker & Lin 2004, J. Mech. Des. 126:365): with N
equally spaced planets, the h-th mesh harmonic excites the rotational modes only if
h Z_s / N is whole, and the translational ones only if (h Z_s +- 1) / N is; the
planet phases cancel every other family. Checked on the response, not the phases."""

import numpy as np
import pytest

import geartrain as gt


def planetary(n=3, z_sun=20, z_ring=70, ring_torsion=1e7, ste=1e-6):
    """An N-planet set; ``ring_torsion=None`` leaves the ring free to turn (a star set,
    its carrier held), ``ste=0`` gives its meshes no STE."""
    t = gt.GearTrain("phased")
    t.add_planetary(
        "s",
        planets=n,
        sun=dict(mass=1.2, inertia=2e-4, base_radius=0.018, bearing={"kx": 3e8, "ky": 3e8},
                 teeth=z_sun),
        ring=dict(mass=5.0, inertia=0.1, base_radius=0.14, bearing={"kx": 3e8, "ky": 3e8},
                  torsion=ring_torsion, teeth=z_ring),
        carrier=dict(mass=7.5, inertia=4.4e-2, radius=0.062, bearing={"kx": 6e8, "ky": 6e8},
                     torsion=1e5),
        planet=dict(mass=0.9, inertia=6e-4, base_radius=0.035, pin={"kr": 2e8, "kt": 2e8}),
        sun_mesh=dict(stiffness=4.2e8, pressure_angle=22.5, ste=ste),
        ring_mesh=dict(stiffness=5.1e8, pressure_angle=22.5, ste=ste),
    )  # fmt: skip
    return t


def sun_response(t, h, phased=True):
    ex = gt.Excitation(friction=False, harmonic=h, phased=phased)
    r = gt.frf(t, (100.0, 8000.0, 200), excitation=ex, damping=0.02,
               outputs=["displacement:s.sun"])  # fmt: skip
    return {part: np.abs(r.output("displacement", "s.sun", part)).max()
            for part in ("x", "y", "theta")}  # fmt: skip


def test_phases_follow_the_tooth_numbers():
    t = planetary()
    phase = {e.name: e.attrs["phase"] for e in t.elements() if "phase" in e.attrs}
    # sun: frac(20 (n-1) / 3); ring: frac(-70 (n-1) / 3): equal, since 90 / 3 is whole
    np.testing.assert_allclose([phase[f"s.sun-p{n}"] for n in (1, 2, 3)], [0, 2 / 3, 1 / 3])
    np.testing.assert_allclose([phase[f"s.ring-p{n}"] for n in (1, 2, 3)], [0, 2 / 3, 1 / 3])


@pytest.mark.parametrize("n, z_sun, z_ring", [(3, 20, 70), (4, 21, 63), (5, 23, 77)])
def test_harmonics_excite_only_their_mode_family(n, z_sun, z_ring):
    t = planetary(n, z_sun, z_ring)
    # the scale: every mesh in phase, and a translation the sun has under some harmonic
    ref = sun_response(t, 1, phased=False)["theta"]
    moves = max(max(r["x"], r["y"]) for r in (sun_response(t, h) for h in range(1, n + 1)))
    for h in range(1, 2 * n + 1):
        r = sun_response(t, h)
        rotational = (h * z_sun) % n == 0
        translational = (h * z_sun + 1) % n == 0 or (h * z_sun - 1) % n == 0
        # the sun turns only under rotational excitation, moves only under translational
        assert (r["theta"] > 1e-8 * ref) == rotational, (h, r)
        assert (max(r["x"], r["y"]) > 1e-8 * moves) == translational, (h, r)
        if rotational:  # all N meshes in phase again: the full in-phase response
            np.testing.assert_allclose(r["theta"], ref, rtol=1e-9)


def test_in_phase_meshes_excite_the_sun_rotation_at_every_harmonic():
    t = planetary()
    ex = gt.Excitation(friction=False, harmonic=1, phased=False)
    r = gt.frf(t, (100.0, 8000.0, 200), excitation=ex, damping=0.02)
    assert np.abs(r.output("displacement", "s.sun", "theta")).max() > 0
    with pytest.raises(gt.ParameterError, match="harmonic must be a positive integer"):
        gt.Excitation(harmonic=0)
