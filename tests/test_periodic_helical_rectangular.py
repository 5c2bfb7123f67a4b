"""The periodic state of a 3-D helical pair with a rectangular (piecewise-constant)
mesh stiffness variation converges (it did not within 8,192 harmonics: its axial
force ``F tan beta_b`` jumps with the stiffness, as the mesh force does, and was
measured for convergence though its lines fall only as ``1 / k``). Independent
source: gt.simulate on the same case (a second method: time stepping with the jumps
located), line by line."""

import numpy as np
import pytest

import geartrain as gt

RECTANGULAR = {"model": "rectangular", "contact_ratio": 1.45, "ratio": 1.4}
S = {"kx": 6e8, "ky": 6e8, "kz": 4e8, "ktx": 2e6, "kty": 2e6}


def helical_pair(fixed=(), **mesh) -> gt.GearTrain:
    """examples/helical_pair.toml's geometry (12 degrees, opposite hands) in 3-D,
    tilts free, between a motor and a load, its mesh stiffness rectangular."""
    t = gt.GearTrain("helical, 3-D", dimension="3d")
    t.add_inertia("motor", inertia=0.02)
    common = dict(module=4e-3, face_width=0.045, bearing=S, fixed=list(fixed))
    t.add_gear("p", teeth=23, helix_angle=12.0, shift=0.2, bore=0.03, **common)
    t.add_gear("g", teeth=61, helix_angle=-12.0, shift=-0.1, bore=0.05, **common)
    t.add_inertia("load", inertia=0.5)
    t.add_shaft("motor", "p", stiffness=2e5)
    t.add_shaft("g", "load", stiffness=8e5)
    t.add_mesh("p", "g", stiffness="iso6336", center_distance=0.172,
               variation=RECTANGULAR, **mesh)  # fmt: skip
    return t


KEYS = [
    ("mesh_force", "p-g", None),
    ("axial_force", "p-g", None),
    ("dte", "p-g", None),
    ("bearing_force", "p", "z"),
    ("bearing_moment", "p", "x"),
]


@pytest.mark.parametrize("fixed", [(), ("theta_x", "theta_y")], ids=["tilting", "held"])
def test_rectangular_variation_converges_and_matches_the_simulation(fixed):
    t = helical_pair(fixed)
    # 20 % damping: the slow torsional modes settle within the simulated 0.03 s
    kw = dict(input="p", rpm=1500.0, damping=0.2, excitation=gt.Excitation(ste={"p-g": 2e-6}))
    r = gt.periodic(t, **kw)
    assert r.truncation_error <= 1e-6 and r.harmonics <= 4096
    s = gt.simulate(t, 0.03, rtol=1e-4, **kw)
    f0 = r.fundamental_hz
    for key in KEYS:
        if key[0] == "bearing_moment" and fixed:
            continue  # (held tilts: no moment about x from the mesh)
        y = s.output(*key)
        col = r.outputs.index(key)
        first = abs(r.spectrum.values[r.line(f0), col])
        # the forces that jump with the stiffness: a Fourier coefficient from samples
        # of a jump is first-order accurate in the step only
        tol = 2e-3 if key[0] in ("mesh_force", "axial_force") else 2e-5
        for k in (1, 2, 3):
            line = r.spectrum.values[r.line(k * f0), col]
            assert abs(line) > 1e-4 * first
            assert abs(s.harmonic(y, k) - line) <= tol * first, (key, k)
    # the axial force is the transverse force times tan beta_b in the periodic state too
    mf = r.spectrum.values[:, r.outputs.index(KEYS[0])]
    ax = r.spectrum.values[:, r.outputs.index(KEYS[1])]
    tan_b = np.tan(np.radians(t.derived("p-g")["helix"]))
    np.testing.assert_allclose(ax, tan_b * mf, rtol=1e-9, atol=1e-12 * np.abs(mf).max())
