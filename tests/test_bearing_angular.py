"""Angular-contact ball bearings under combined radial and axial load (issue 27).

The bearing's equilibrium is checked against a second solver (``scipy.optimize.root``
on the contact equations written here again, from the geometry), against closed forms
in the pure-axial and pure-radial limits, and against Harris's load integrals
``J_r(eps)``, ``J_a(eps)`` (Harris & Kotzalas 2007, ch. 7) for many balls."""

import math

import numpy as np
import pytest
from scipy import integrate, optimize

import geartrain as gt
from geartrain.errors import ParameterError
from geartrain.geometry.bearings import ball_bearing, palmgren_ball_constant

Z, D, PD = 12, 11.9e-3, 60e-3  # a 7208-size bearing's balls and pitch circle
KN = palmgren_ball_constant(D)


def _normals(balls, alpha_deg, phase=0.0):
    psi = np.radians(phase) + 2 * np.pi * np.arange(balls) / balls
    a = math.radians(alpha_deg)
    return np.stack([math.cos(a) * np.cos(psi), math.cos(a) * np.sin(psi),
                     np.full(balls, math.sin(a))], axis=1)  # fmt: skip


def _root(load, alpha, balls=Z, clearance=0.0):
    """Rings held aligned: the translations only, F(u) = sum Q_j e_j = load."""
    e = _normals(balls, alpha)
    scale = 1e-5

    def residual(u):
        d = np.clip(e @ (u * scale) - clearance, 0, None)
        return (e.T @ (KN * d**1.5) - load) / np.abs(load).max()

    u0 = np.array([0.0, 0.5, 1.0])
    sol = optimize.root(residual, u0, method="hybr", tol=1e-14)
    # (hybr may report that xtol cannot be met once the residual is at rounding)
    assert np.abs(residual(sol.x)).max() < 1e-12, sol.message
    return sol.x * scale


@pytest.mark.parametrize("alpha", [15.0, 25.0, 40.0])
@pytest.mark.parametrize("load", [(0, 2000, 2000), (500, 2000, 3000), (0, 800, 5000)])
def test_combined_load_converges_to_the_independent_root(alpha, load):
    load = np.array(load, dtype=float)
    assert load[2] > math.hypot(*load[:2]) * math.tan(math.radians(alpha))  # carried
    r = ball_bearing(Z, D, PD, (*load, 0, 0), contact_angle=alpha)
    u = _root(load, alpha)
    np.testing.assert_allclose(r.q[:3], u, rtol=1e-8, atol=1e-9 * np.abs(u).max())
    assert r.q[3] == r.q[4] == 0.0  # the rings held aligned
    np.testing.assert_allclose(r.force[:3], load, rtol=1e-9, atol=1e-9 * load.max())
    # the moment it carries about its centre is P x F, P the pressure centre on the axis
    zp = -PD / 2 * math.tan(math.radians(alpha))
    np.testing.assert_allclose(r.force[3:], [-zp * load[1], zp * load[0]], atol=1e-9 * load.max())
    # its stiffness is the Jacobian of the same sum: a central difference of the forces
    h = 1e-9
    for i in range(3):
        dq = np.zeros(5)
        dq[i] = h
        e = _normals(Z, alpha)

        def f(q):
            return e.T @ (KN * np.clip(e @ q, 0, None) ** 1.5)

        col = (f(r.q[:3] + dq[:3]) - f(r.q[:3] - dq[:3])) / (2 * h)
        np.testing.assert_allclose(r.K[:3, i], col, rtol=1e-5, atol=1e-6 * np.abs(r.K).max())


def test_pure_axial_limit_is_the_closed_form():
    """Every ball carries F_a / (Z sin a); approach and stiffness in closed form."""
    fa, alpha = 3000.0, 25.0
    a = math.radians(alpha)
    r = ball_bearing(Z, D, PD, (0, 0, fa, 0, 0), contact_angle=alpha)
    q_ball = fa / (Z * math.sin(a))
    dn = (q_ball / KN) ** (2 / 3)
    assert r.q[2] == pytest.approx(dn / math.sin(a), rel=1e-10)
    np.testing.assert_allclose(r.element_loads, q_ball, rtol=1e-10)
    tangent = 1.5 * KN * dn**0.5
    assert r.K[2, 2] == pytest.approx(Z * tangent * math.sin(a) ** 2, rel=1e-10)
    assert r.K[0, 0] == pytest.approx(Z / 2 * tangent * math.cos(a) ** 2, rel=1e-10)


def test_pure_radial_limit_with_z_held_is_the_closed_form():
    """z held: each ball's approach is d_r cos a cos psi, so F_r = K_n (d_r cos a)^1.5
    cos a sum cos^2.5 psi over the loaded half: d_r in closed form."""
    fr, alpha = 2000.0, 25.0
    a = math.radians(alpha)
    r = ball_bearing(Z, D, PD, (0, fr, 0, 0, 0), contact_angle=alpha, fixed=("z",), phase=90.0)
    psi = 2 * np.pi * np.arange(Z) / Z
    s = np.sum(np.clip(np.cos(psi), 0, None) ** 2.5)
    dr = (fr / (KN * math.cos(a) ** 2.5 * s)) ** (2 / 3)
    assert r.q[1] == pytest.approx(dr, rel=1e-10)
    assert r.q[2] == 0.0


def _harris(eps, which):
    """Harris's J_r(eps) and J_a(eps) for point contact, by quadrature."""
    edge = math.acos(max(-1.0, 1 - 2 * eps))

    def load(psi):
        return max(1 - (1 - math.cos(psi)) / (2 * eps), 0.0) ** 1.5

    f = (lambda p: load(p) * math.cos(p)) if which == "r" else load
    return integrate.quad(f, -edge, edge, epsabs=1e-13, epsrel=1e-12)[0] / (2 * math.pi)


def test_harris_integrals_are_the_many_ball_limit():
    # the printed value of the pure-radial case: J_r(1/2) = 0.2288 (Stribeck's 1/4.37)
    assert _harris(0.5, "r") == pytest.approx(0.2288, abs=5e-5)
    balls, alpha = 720, 25.0
    a = math.radians(alpha)
    for fz in (1000.0, 2000.0, 6000.0):
        load = (0.0, 2000.0, fz, 0.0, 0.0)
        r = ball_bearing(balls, D, PD, load, contact_angle=alpha, phase=90.0)
        dr, da = r.q[1], r.q[2]
        eps = 0.5 * (1 + da * math.tan(a) / dr)
        qmax = KN * (dr * math.cos(a) + da * math.sin(a)) ** 1.5
        assert balls * qmax * _harris(eps, "r") * math.cos(a) == pytest.approx(2000.0, rel=2e-5)
        assert balls * qmax * _harris(eps, "a") * math.sin(a) == pytest.approx(fz, rel=2e-5)


def test_what_a_single_angular_bearing_cannot_carry_is_refused():
    with pytest.raises(ParameterError, match=r"F_z >= F_r tan\(alpha\) = 932\.6"):
        ball_bearing(Z, D, PD, (0, 2000, 0, 0, 0), contact_angle=25)
    with pytest.raises(ParameterError, match="P x F"):
        ball_bearing(Z, D, PD, (0, 2000, 1000, 50, 0), contact_angle=25)
    # the moment it does carry, given explicitly, is accepted: the same equilibrium
    r = ball_bearing(Z, D, PD, (0, 2000, 1000, 0, 0), contact_angle=25)
    again = ball_bearing(Z, D, PD, (0, 2000, 1000, *r.force[3:]), contact_angle=25)
    np.testing.assert_array_equal(r.q, again.q)


def test_angular_bearing_from_geometry_in_a_train_file():
    text = """
name = "angular"
dimension = "3d"
[gears.p]
mass = 1.0
inertia = 0.01
base_radius = 0.04
[[bearings]]
name = "b"
body = "p"
[bearings.geometry]
type = "ball"
balls = 12
ball_diameter = "11.9 mm"
pitch_diameter = "60 mm"
contact_angle = "25 deg"
load = [0, "2 kN", "1 kN", 0, 0]
"""
    t = gt.loads(text)
    K = ball_bearing(Z, D, PD, (0, 2000, 1000, 0, 0), contact_angle=25).K
    e = t.element("b").attrs
    ours = [e["kx"], e["ky"], e["kz"], e["kyz"], e["ktx"]]
    np.testing.assert_allclose(ours, [K[0, 0], K[1, 1], K[2, 2], K[1, 2], K[3, 3]], rtol=1e-12)
