"""The Timoshenko shaft element, the rigid disk and the beam rotor, against independent
sources: the closed-form element matrices printed by Friswell, Penny, Garvey & Lees
(2010, §5.4; Nelson 1980), the Euler-Bernoulli (Hermite) matrices, Timoshenko's static
cantilever deflection, the shear coefficients of Cowper (1966) and Hutchinson (2001),
and the natural frequencies of Friswell et al.'s Example 5.9.1 (as ROSS's test suite
pins them); ROSS itself side by side where it is installed."""

import os
import subprocess
import sys

import numpy as np
import pytest

from geartrain.numeric import beam, rotor
from geartrain.quantities.beams import parse_beams

# x-z plane (x, theta_y) and y-z plane (y, theta_x) rows of a 12-coordinate element
XZ = [0, 4, 6, 10]
YZ = [1, 3, 7, 9]
S = np.diag([1.0, -1.0, 1.0, -1.0])  # the y-z plane bends with -theta_x


def printed(L, EI, phi, rhoA, rhoI):
    """Friswell et al. (2010) eqs. for the Timoshenko element in one plane
    (w1, psi1, w2, psi2): translational and rotary mass and stiffness."""
    p = phi
    m1, m2 = 312 + 588 * p + 280 * p**2, (44 + 77 * p + 35 * p**2) * L
    m3, m4 = 108 + 252 * p + 140 * p**2, -(26 + 63 * p + 35 * p**2) * L
    m5, m6 = (8 + 14 * p + 7 * p**2) * L**2, -(6 + 14 * p + 7 * p**2) * L**2
    mt = (rhoA * L / (840 * (1 + p) ** 2)) * np.array(
        [[m1, m2, m3, m4], [m2, m5, -m4, m6], [m3, -m4, m1, -m2], [m4, m6, -m2, m5]]
    )
    m7, m8 = 36, (3 - 15 * p) * L
    m9, m10 = (4 + 5 * p + 10 * p**2) * L**2, (-1 - 5 * p + 5 * p**2) * L**2
    mr = (
        (rhoI / (30 * L * (1 + p)))
        / (1 + p)
        * np.array([[m7, m8, -m7, m8], [m8, m9, -m8, m10], [-m7, -m8, m7, -m8], [m8, m10, -m8, m9]])
    )
    k = (EI / (L**3 * (1 + p))) * np.array(
        [
            [12, 6 * L, -12, 6 * L],
            [6 * L, (4 + p) * L**2, -6 * L, (2 - p) * L**2],
            [-12, -6 * L, 12, -6 * L],
            [6 * L, (2 - p) * L**2, -6 * L, (4 + p) * L**2],
        ]
    )
    return mt, mr, k


CASES = [
    # L, D, d, E, G, rho: Friswell's shaft element, a short hollow one, a slender one
    (0.25, 0.05, 0.0, 211e9, 81.2e9, 7810.0),
    (0.04, 0.08, 0.03, 200e9, 77e9, 7850.0),
    (1.0, 0.01, 0.0, 70e9, 26e9, 2700.0),
]


@pytest.mark.parametrize("case", CASES)
def test_element_matrices_equal_the_printed_closed_forms(case):
    L, do, di, E, G, rho = case
    el = beam.timoshenko(L, do, di, E, G, rho)
    A, second, J = beam.section_properties(do, di)
    phi = float(el.phi[0])
    mt, mr, k = printed(L, E * second, phi, rho * A, rho * second)
    M, K, Gy = el.M[0], el.K[0], el.G[0]
    scale = np.abs(K).max()
    np.testing.assert_allclose(K[np.ix_(XZ, XZ)], k, rtol=1e-12, atol=1e-12 * scale)
    np.testing.assert_allclose(K[np.ix_(YZ, YZ)], S @ k @ S, rtol=1e-12, atol=1e-12 * scale)
    mscale = np.abs(M).max()
    np.testing.assert_allclose(M[np.ix_(XZ, XZ)], mt + mr, rtol=1e-12, atol=1e-12 * mscale)
    np.testing.assert_allclose(M[np.ix_(YZ, YZ)], S @ (mt + mr) @ S, atol=1e-12 * mscale)
    # axial and twist: EA/L, GJ/L and the consistent rod masses rho A L/6 [2 1; 1 2]
    rod = np.array([[1.0, -1.0], [-1.0, 1.0]])
    lumped = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6
    np.testing.assert_allclose(K[np.ix_([2, 8], [2, 8])], E * A / L * rod, rtol=1e-12)
    np.testing.assert_allclose(K[np.ix_([5, 11], [5, 11])], G * J / L * rod, rtol=1e-12)
    np.testing.assert_allclose(M[np.ix_([2, 8], [2, 8])], rho * A * L * lumped, rtol=1e-12)
    np.testing.assert_allclose(M[np.ix_([5, 11], [5, 11])], rho * J * L * lumped, rtol=1e-12)
    # gyroscopic (Nelson 1980): the rotary-inertia matrix with the polar inertia 2 rho I,
    # coupling the planes: G[yz, xz] = -2 S M_R, G[xz, yz] = 2 M_R S (skew-symmetric)
    gyro = np.zeros((12, 12))
    gyro[np.ix_(YZ, XZ)] = -2 * S @ mr
    gyro[np.ix_(XZ, YZ)] = 2 * mr @ S
    np.testing.assert_allclose(Gy, gyro, atol=1e-12 * np.abs(gyro).max())
    # nothing else couples: the planes, the axial and the twist stand apart at rest
    others = np.ones((12, 12), bool)
    for block in (XZ, YZ, [2, 8], [5, 11]):
        others[np.ix_(block, block)] = False
    assert not K[others].any() and not M[others].any()


def test_euler_bernoulli_limit_is_the_hermite_element():
    L, EI, rhoA = 0.3, 2.0e4, 15.0
    M, K, _ = beam.element_matrices(L, EI, 0.0, 1.0, 1.0, rhoA, 0.0, 1.0)
    hermite_k = (
        EI
        / L**3
        * np.array(
            [
                [12, 6 * L, -12, 6 * L],
                [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                [-12, -6 * L, 12, -6 * L],
                [6 * L, 2 * L**2, -6 * L, 4 * L**2],
            ]
        )
    )
    hermite_m = (
        rhoA
        * L
        / 420
        * np.array(
            [
                [156, 22 * L, 54, -13 * L],
                [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                [54, 13 * L, 156, -22 * L],
                [-13 * L, -3 * L**2, -22 * L, 4 * L**2],
            ]
        )
    )
    np.testing.assert_allclose(K[0][np.ix_(XZ, XZ)], hermite_k, rtol=1e-13)
    np.testing.assert_allclose(M[0][np.ix_(XZ, XZ)], hermite_m, rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("n", [1, 3, 8])
def test_cantilever_tip_deflection_is_timoshenkos(n):
    # P L^3 / (3 E I) + P L / (kappa G A): the interdependent shape functions solve the
    # static Timoshenko equations, so any mesh gives it exactly at the nodes
    L, do, di, E, G = 0.2, 0.06, 0.02, 210e9, 80e9
    el = beam.timoshenko(np.full(n, L / n), do, di, E, G, 7800.0)
    size = 6 * (n + 1)
    K = np.zeros((size, size))
    for e in range(n):
        K[6 * e : 6 * e + 12, 6 * e : 6 * e + 12] += el.K[e]
    free = np.arange(6, size)
    f = np.zeros(size)
    f[-6] = 1000.0  # x at the tip
    f[-4] = 500.0  # and z
    q = np.zeros(size)
    q[free] = np.linalg.solve(K[np.ix_(free, free)], f[free])
    A, second, _ = beam.section_properties(do, di)
    kappa = beam.shear_coefficient(do, di, E / (2 * G) - 1)
    expect = 1000 * L**3 / (3 * E * second) + 1000 * L / (kappa * G * A)
    assert q[-6] == pytest.approx(expect, rel=1e-12)
    assert q[-2] == pytest.approx(1000 * L**2 / (2 * E * second), rel=1e-12)  # the slope
    assert q[-4] == pytest.approx(500 * L / (E * A), rel=1e-12)


def test_rigid_motions_strain_nothing_and_carry_the_mass():
    el = beam.timoshenko(0.3, 0.05, 0.01, 211e9, 81.2e9, 7810.0)
    K, M = el.K[0], el.M[0]
    z = np.array([0.0, 0.3])
    for rigid in (
        np.tile([1, 0, 0, 0, 0, 0], 2),
        np.tile([0, 1, 0, 0, 0, 0], 2),
        np.tile([0, 0, 1, 0, 0, 0], 2),
        np.tile([0, 0, 0, 0, 0, 1], 2),
        np.r_[z[0], 0, 0, 0, 1, 0, z[1], 0, 0, 0, 1, 0],  # rotation about y: x = z theta
        np.r_[0, -z[0], 0, 1, 0, 0, 0, -z[1], 0, 1, 0, 0],  # about x: y = -z theta
    ):
        assert np.abs(K @ rigid).max() < 1e-6 * np.abs(K).max()
    A, _, _ = beam.section_properties(0.05, 0.01)
    ones = np.tile([1.0, 0, 0, 0, 0, 0], 2)
    assert ones @ M @ ones == pytest.approx(7810.0 * A * 0.3, rel=1e-13)


def test_shear_coefficients_are_cowpers_and_hutchinsons():
    nu = 0.3
    assert beam.shear_coefficient(1.0, 0.0, nu) == pytest.approx(6 * 1.3 / (7 + 6 * 0.3))
    assert beam.shear_coefficient(1.0, 0.0, nu, "hutchinson") == pytest.approx(
        6 * 1.3**2 / (7 + 12 * 0.3 + 4 * 0.09)
    )
    # Cowper's thin-walled tube: 2 (1 + nu) / (4 + 3 nu)
    assert beam.shear_coefficient(1.0, 0.999999, nu) == pytest.approx(2 * 1.3 / (4 + 0.9), rel=1e-6)
    with pytest.raises(ValueError, match="expected one of cowper, hutchinson"):
        beam.shear_coefficient(1.0, 0.0, nu, "timoshenko")


def test_disk_matrices_and_gyroscopic_sense():
    M, G = beam.disk(2.0, 0.3, 0.2)
    np.testing.assert_array_equal(M[0], np.diag([2.0, 2.0, 2.0, 0.2, 0.2, 0.3]))
    expect = np.zeros((6, 6))
    expect[3, 4], expect[4, 3] = 0.3, -0.3
    np.testing.assert_array_equal(G[0], expect)
    # the sense: a disk spinning about +z on tilt springs whirls forward (the tip of its
    # axis, (theta_y, -theta_x), turns counter-clockwise) at the higher frequency, which
    # is the closed form (I_p W + sqrt((I_p W)^2 + 4 I_d k)) / (2 I_d)
    k, spin = 5e4, 300.0
    r = rotor.Rotor(
        tuple("abcdef"), M[0], np.diag([1.0, 1, 1, k, k, 1]), np.zeros((6, 6)), G[0], ("d",)
    )
    w = rotor.whirl(r, spin)
    share = np.abs(w.shapes[3:5]).max(axis=0) / np.abs(w.shapes).max(axis=0)
    tilt = np.flatnonzero(share > 0.99)
    hi = max(tilt, key=lambda i: w.wn[i])
    ip, idd = 0.3, 0.2
    assert w.wn[hi] == pytest.approx(
        (ip * spin + np.sqrt((ip * spin) ** 2 + 4 * idd * k)) / (2 * idd), rel=1e-12
    )
    u = np.array([w.shapes[4, hi], -w.shapes[3, hi]])
    p, v = u.real, (1j * w.eigenvalues[hi].imag * u).real
    assert p[0] * v[1] - p[1] * v[0] > 0
    m, ip, idd = beam.disk_from_geometry(0.07, 0.28, 0.05, 7810.0)
    # the spec's disk d1 (32.59 kg, 0.3296 and 0.1781 kg m^2), to its printed digits
    assert abs(m - 32.59) < 0.005 and abs(ip - 0.3296) < 5e-5 and abs(idd - 0.1781) < 5e-5


def friswell_rotor():
    """Friswell et al. (2010) Example 5.9.1 from a train-file document."""
    m1, ip1, id1 = beam.disk_from_geometry(0.07, 0.28, 0.05, 7810.0)
    m2, ip2, id2 = beam.disk_from_geometry(0.07, 0.35, 0.05, 7810.0)
    doc = {
        "beams": {
            "s": {
                "material": {
                    "youngs_modulus": "211 GPa",
                    "shear_modulus": "81.2 GPa",
                    "density": "7810 kg/m^3",
                },
                "sections": [{"length": "0.25 m", "outer_diameter": "50 mm"}] * 6,
            }
        },
        "disks": {
            "d1": {
                "at": "s.n2",
                "mass": float(m1),
                "inertia": float(ip1),
                "diametral_inertia": float(id1),
            },
            "d2": {
                "at": "s:1 m",
                "mass": float(m2),
                "inertia": float(ip2),
                "diametral_inertia": float(id2),
            },
        },
    }
    beams, disks = parse_beams(doc)
    bearings = [rotor.Support.isotropic("s.n0", 1e6), rotor.Support.isotropic("s.n6", 1e6)]
    return rotor.assemble(beams, disks.values(), bearings)


#: Friswell et al. (2010) Example 5.9.1, natural frequencies in rad/s, as ROSS's
#: ross/tests/test_examples.py pins them (lateral modes; the book's model has no twist:
#: ROSS's 650.41, a torsional mode, is left out here and checked on its own below).
BOOK_0 = [86.66, 86.66, 274.31, 274.31, 716.78, 716.78]
BOOK_4000 = [85.39, 87.80, 251.78, 294.71, 600.18, 827.08]


def lateral(r, w):
    """The whirl frequencies whose shapes are lateral (not axial or twist)."""
    lat = np.r_[
        [i for i, d in enumerate(r.dofs) if d.rsplit(".", 1)[1] in ("x", "y", "theta_x", "theta_y")]
    ]
    share = np.linalg.norm(w.shapes[lat], axis=0) / np.linalg.norm(w.shapes, axis=0)
    return w.wn[share > 0.99], w.wn[share < 0.01]


def test_friswell_example_5_9_1_at_rest_and_at_4000_rpm():
    r = friswell_rotor()
    lat0, twist0 = lateral(r, rotor.whirl(r, 0.0))
    lat4, twist4 = lateral(r, rotor.whirl(r, 4000 * np.pi / 30))
    # within the printed digits: one unit of the last (716.786 prints as 716.78 in the
    # book, 716.79 rounded: the book's last digit is off by 0.6 of a unit there)
    np.testing.assert_allclose(lat0[:6], BOOK_0, atol=0.01)
    np.testing.assert_allclose(lat4[:6], BOOK_4000, atol=0.005)
    # the first twist mode does not change with speed (ROSS's 650.41)
    assert twist0[0] == pytest.approx(650.41, abs=0.005)
    assert twist4[0] == pytest.approx(twist0[0], rel=1e-12)
    # forward and backward whirl split about the rest frequency
    assert lat4[0] < lat0[0] < lat4[1]


def test_modal_receptance_equals_the_direct_solve():
    r = friswell_rotor()
    b = [r.index("s.n0", "x"), r.index("s.n6", "y")]
    w = np.linspace(10.0, 900.0, 37)
    ins = [r.index("s.n2", "x"), r.index("s.n4", "y")]
    direct = rotor.receptance(r, 400.0, w, ins, b, method="direct")
    modal = rotor.receptance(r, 400.0, w, ins, b)
    assert np.abs(modal - direct).max() < 1e-9 * np.abs(direct).max()


def test_assembly_loads_cached_code_without_sympy(tmp_path):
    beam.element_matrices(1.0, 1.0, 0.1, 1.0, 1.0, 1.0, 1.0, 1.0)  # the cache is built
    code = (
        "import sys\n"
        "from geartrain.numeric import beam\n"
        "m = beam.timoshenko(0.25, 0.05, 0.0, 211e9, 81.2e9, 7810.0)\n"
        "print('sympy' in sys.modules, m.M.shape)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env=dict(os.environ),
        check=True,
    ).stdout
    assert out.split() == ["False", "(1,", "12,", "12)"]


@pytest.mark.slow
def test_ross_agrees_on_the_same_rotor():
    """ROSS (>= 2.3, its Timoshenko ShaftElement: shear, rotary inertia, consistent mass,
    gyroscopic; Cowper's coefficient) on Friswell's rotor: the same 42 x 42 matrices in
    the same DOF order (x, y, z, alpha = theta_x, beta = theta_y, theta per node) and the
    same whirl frequencies at rest and at speed. Measured with ross-rotordynamics
    2.3.0: matrices to 1.4e-16 of their largest entry, the first 18 frequencies at 0,
    4000 and 10000 rpm to 7.7e-10 (relative)."""
    try:  # ROSS 2.3 fails at import (a ValueError) beside plotly >= 6: skip, saying so
        import ross as rs
        from ross.materials import steel
    except Exception as err:
        pytest.skip(f"ROSS not importable here ({type(err).__name__}): pip install -e "
                    "'.[ross]' 'plotly<6' in a venv of its own")  # fmt: skip

    # the spec's material: ROSS's steel is Friswell's (E 211 GPa, G 81.2 GPa, 7810 kg/m^3)
    assert (steel.E, steel.G_s, steel.rho) == (211e9, 81.2e9, 7810.0)
    shaft = [rs.ShaftElement(L=0.25, material=steel, n=i, idl=0, odl=0.05) for i in range(6)]
    disks = [
        rs.DiskElement.from_geometry(n=2, material=steel, width=0.07, i_d=0.05, o_d=0.28),
        rs.DiskElement.from_geometry(n=4, material=steel, width=0.07, i_d=0.05, o_d=0.35),
    ]
    bearings = [rs.BearingElement(n=n, kxx=1e6, kyy=1e6, cxx=0, cyy=0) for n in (0, 6)]
    theirs = rs.Rotor(shaft, disks, bearings)
    ours = friswell_rotor()
    assert theirs.M(0).shape == ours.M.shape
    for a, b in ((ours.M, theirs.M(0)), (ours.K, theirs.K(0)), (ours.G, theirs.G())):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-12 * np.abs(b).max())
    for rpm in (0.0, 4000.0, 10000.0):
        speed = rpm * np.pi / 30
        wn = theirs.run_modal(speed, num_modes=40).wn[:18]
        np.testing.assert_allclose(rotor.whirl(ours, speed).wn[:18], wn, rtol=1e-6)


@pytest.mark.slow
def test_symbolic_stiffness_is_the_printed_one_exactly():
    import sympy as sp

    params, K = beam.symbolic()["stiffness"]
    L, EI, Phi = params[:3]
    printed_k = (
        EI
        / (L**3 * (1 + Phi))
        * sp.Matrix(
            [
                [12, 6 * L, -12, 6 * L],
                [6 * L, (4 + Phi) * L**2, -6 * L, (2 - Phi) * L**2],
                [-12, -6 * L, 12, -6 * L],
                [6 * L, (2 - Phi) * L**2, -6 * L, (4 + Phi) * L**2],
            ]
        )
    )
    assert sp.simplify(K.extract(XZ, XZ) - printed_k) == sp.zeros(4, 4)
