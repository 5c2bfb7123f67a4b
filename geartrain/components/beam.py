"""Beam element: a 2-node Timoshenko shaft element of circular section (issue 27),
the section of a ``[beams.NAME]`` shaft between two of its nodes (``docs/three_d.md``,
*Beam shafts*).

Its energies are written once, here, on the twelve end coordinates (node 1's ``x, y,
z, theta_x, theta_y, theta``, then node 2's) as the integrals over the element of the
Timoshenko strain density and of a thin slice's kinetic energy, with Nelson's (1980)
interdependent shape functions (:func:`bending_shapes`); the derivation
(:mod:`geartrain.numeric.derive`) makes ``M``, ``K`` their Hessians. The stand-alone
matrices of :mod:`geartrain.numeric.beam` (and the gyroscopic matrix, which is no energy
Hessian) come from the same functions: :func:`strain_density`,
:func:`slice_quadratic`, :func:`bending_shapes`.

Signs (``docs/three_d.md``): bending in x-z has slope ``dx/dz = +theta_y``, in y-z
``dy/dz = -theta_x``. In a planar train the element keeps only the twist: a
torsional spring ``G J / L`` (and the polar inertia of its mass).

Outputs (3-D, :data:`BEAM_REPORTS`): the stress resultants on the face of end ``b``,
``beam_shear`` (x, y), ``beam_moment`` (x, y), ``beam_axial``, ``beam_torque``. Material
damping: the field ``material_damping`` (``beta``, s) makes ``R = beta V`` of the
deformation rates, ``C_e = beta K_e`` (``docs/three_d.md``, *Beam outputs*, *Beam
material damping*).
"""

from __future__ import annotations

from functools import cache

import numpy as np

from geartrain.components.base import BODY_3D, REQUIRED, Field, Kind, Param, Report
from geartrain.errors import ParameterError

#: Shear coefficient formulas :func:`shear_coefficient` knows.
SHEAR_METHODS = ("cowper", "hutchinson")
#: The element's parameters (fields), in the order of its section constants.
PARAMS = ("L", "EI", "Phi", "EA", "GJ", "rhoA", "rhoI", "rhoJ")
#: The twelve end coordinates, end ``a``'s then end ``b``'s.
_ENDS = tuple((i, c) for i in (0, 1) for c in BODY_3D)


def section_properties(outer_diameter, inner_diameter=0.0):
    """Area, second moment of area and polar moment of a (hollow) circular section.

    Parameters
    ----------
    outer_diameter, inner_diameter : float or array_like
        Diameters (any one length unit; ``inner_diameter`` 0 for a solid section).

    Returns
    -------
    tuple of float or ndarray
        ``(A, I, J)``: ``A = pi (D^2 - d^2) / 4``, ``I = pi (D^4 - d^4) / 64`` about a
        diameter and ``J = 2 I`` about the axis.
    """
    do = np.asarray(outer_diameter, dtype=float)
    di = np.asarray(inner_diameter, dtype=float)
    area = np.pi * (do**2 - di**2) / 4
    second = np.pi * (do**4 - di**4) / 64
    return area, second, 2 * second


def shear_coefficient(outer_diameter, inner_diameter=0.0, poisson=0.3, method="cowper"):
    """Timoshenko shear coefficient ``kappa`` of a solid or hollow circular section.

    Parameters
    ----------
    outer_diameter, inner_diameter : float or array_like
        Diameters (only their ratio ``r = d / D`` matters).
    poisson : float or array_like
        Poisson's ratio ``nu`` (``E / (2 G) - 1`` for an isotropic material).
    method : {"cowper", "hutchinson"}
        ``"cowper"``: Cowper (1966), Table 1, hollow circle,
        ``6 (1 + nu) (1 + r^2)^2 / ((7 + 6 nu) (1 + r^2)^2 + (20 + 12 nu) r^2)``
        (the coefficient Friswell et al. 2010 use). ``"hutchinson"``: Hutchinson
        (2001), hollow circle, ``6 (1 + nu)^2 (1 + r^2)^2 / ((7 + 12 nu + 4 nu^2)
        (1 + r^2)^2 + 4 r^2 (5 + 6 nu + 2 nu^2))``, which for a solid section is the
        ``6 (1 + nu)^2 / (7 + 12 nu + 4 nu^2)`` most authors consider best.

    Returns
    -------
    float or ndarray
        ``kappa`` (dimensionless, below 1).
    """
    r2 = (np.asarray(inner_diameter, dtype=float) / np.asarray(outer_diameter, dtype=float)) ** 2
    nu = np.asarray(poisson, dtype=float)
    s = (1 + r2) ** 2
    if method == "cowper":
        return 6 * (1 + nu) * s / ((7 + 6 * nu) * s + (20 + 12 * nu) * r2)
    if method == "hutchinson":
        return (
            6
            * (1 + nu) ** 2
            * s
            / ((7 + 12 * nu + 4 * nu**2) * s + 4 * r2 * (5 + 6 * nu + 2 * nu**2))
        )
    raise ParameterError(
        f"shear coefficient method {method!r}: expected one of {', '.join(SHEAR_METHODS)}"
    )


def section_constants(length, outer_diameter, inner_diameter, youngs_modulus,
                      shear_modulus, density, shear="cowper"):  # fmt: skip
    """The element fields of Timoshenko sections of circular cross-section.

    Parameters
    ----------
    length, outer_diameter, inner_diameter : float or array_like
        Element length and section diameters (``inner_diameter`` 0: solid).
    youngs_modulus, shear_modulus, density : float or array_like
        ``E``, ``G``, ``rho``; Poisson's ratio is ``E / (2 G) - 1``.
    shear : {"cowper", "hutchinson"}
        Shear coefficient formula (:func:`shear_coefficient`).

    Returns
    -------
    dict
        ``{field: value}`` of the beam kind's fields (:data:`PARAMS` order): ``L``,
        ``EI``, ``Phi = 12 E I / (kappa G A L^2)``, ``EA``, ``GJ``, ``rhoA``, ``rhoI``,
        ``rhoJ``.
    """
    L, E, G, rho = (np.asarray(v, dtype=float) for v in (length, youngs_modulus,
                                                         shear_modulus, density))  # fmt: skip
    A, second, J = section_properties(outer_diameter, inner_diameter)
    kappa = shear_coefficient(outer_diameter, inner_diameter, E / (2 * G) - 1, shear)
    phi = 12 * E * second / (kappa * G * A * L**2)
    values = (L, E * second, phi, E * A, G * J, rho * A, rho * second, rho * J)
    return {f: values[i] for i, f in enumerate(FIELD_NAMES)}


def strain_density(e, L, EI, Phi, EA, GJ):
    """The Timoshenko strain energy per length in the strains ``e = (PX', PY', (X' -
    PY) / Phi, (Y' + PX) / Phi, Z', TZ')``: bending, shear (``kGA = 12 EI / (Phi
    L^2)``, so ``kGA gamma^2 = 12 EI Phi / L^2 (gamma / Phi)^2``), axial and twist.

    Parameters
    ----------
    e : sequence of sympy expressions
    L, EI, Phi, EA, GJ : sympy expressions

    Returns
    -------
    sympy expression
    """
    return (
        EI * (e[0] ** 2 + e[1] ** 2)
        + 12 * EI / L**2 * Phi * (e[2] ** 2 + e[3] ** 2)
        + EA * e[4] ** 2
        + GJ * e[5] ** 2
    ) / 2


@cache
def slice_quadratic():
    """The second-order kinetic energy of a spinning axisymmetric rigid body, in
    symbols: ``(T2, (m, I_d, I_p, Omega), (u_x', u_y', u_z', theta_x', theta_y',
    theta_z', theta_x, theta_y))``.

    The body turns by ``Rx(theta_x) Ry(theta_y)`` and then spins by ``Omega t +
    theta_z`` about its own axis; its angular velocity in the tilted (non-spinning)
    frame is ``skew^-1(B^T dB/dt) + (Omega + theta_z') e_z`` with ``B = Rx Ry``, and
    ``T = 1/2 m |u'|^2 + 1/2 I_d (w1^2 + w2^2) + 1/2 I_p w3^2``, kept to second order
    in the small coordinates and their rates (the constant and the term linear in
    ``theta_z'`` dropped: they add nothing to the equations of motion).
    """
    import sympy as sp

    eps = sp.Symbol("epsilon")
    m, i_d, i_p, spin = sp.symbols("m I_d I_p Omega")
    vx, vy, vz, wx, wy, wz, ax, ay = small = sp.symbols("v_x v_y v_z w_x w_y w_z a_x a_y")

    def rot(axis, a):
        # to second order in a: cos a = 1 - a^2/2, sin a = a (exact for T to eps^2)
        c, s = 1 - a**2 / 2, a
        if axis == "x":
            return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])
        return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])

    b = rot("x", eps * ax) * rot("y", eps * ay)
    # the chain rule in time: d(eps a)/dt = eps w, and b.diff(a) carries the eps already
    b_dot = b.diff(ax) * wx + b.diff(ay) * wy
    w = (b.T * b_dot).applyfunc(sp.expand)
    omega = [w[2, 1], w[0, 2], w[1, 0] + spin + eps * wz]
    energy = sp.expand((i_d * (omega[0] ** 2 + omega[1] ** 2) + i_p * omega[2] ** 2) / 2)
    second = energy.coeff(eps, 2)
    return m * (vx**2 + vy**2 + vz**2) / 2 + second, (m, i_d, i_p, spin), small


def slice_kinetic(sp, m, i_d, i_p, rates, angles, spin):
    """:func:`slice_quadratic` with the inertias, the spin, the rates ``(u_x', u_y',
    u_z', theta_x', theta_y', theta_z')`` and the ``angles`` ``(theta_x, theta_y)``
    substituted (symbols or field expressions)."""
    t2, consts, small = slice_quadratic()
    sub = dict(zip(consts + small, (m, i_d, i_p, spin, *rates, *angles)))
    return t2.subs(sub, simultaneous=True)


def bending_shapes(sp, z, L, Phi):
    """Nelson's interdependent shape functions: ``(w, psi)`` times ``1 + Phi`` (both
    have that denominator; the numerators are polynomials) in terms of the nodal
    ``(w1, psi1, w2, psi2)``, solving the static homogeneous Timoshenko equations
    exactly (``kGA = 12 EI / (Phi L^2)``)."""
    a = sp.symbols("a0:4")
    b = sp.symbols("b0:3")
    EI = sp.Symbol("EI_shape", positive=True)
    kga = 12 * EI / (Phi * L**2)
    w = sum(a[i] * z**i for i in range(4))
    psi = sum(b[i] * z**i for i in range(3))
    eq = sp.Poly(sp.expand((EI * psi.diff(z, 2) + kga * (w.diff(z) - psi)) * Phi), z)
    solb = sp.solve(eq.coeffs(), b, dict=True)[0]
    psi = psi.subs(solb)
    nodal = sp.symbols("w1 p1 w2 p2")
    cond = [
        w.subs(z, 0) - nodal[0],
        psi.subs(z, 0) - nodal[1],
        w.subs(z, L) - nodal[2],
        psi.subs(z, L) - nodal[3],
    ]
    sola = sp.solve(cond, a, dict=True)[0]
    out = []
    for f in (w.subs(sola), psi.subs(sola)):
        num = sp.cancel(f * (1 + Phi))
        # the denominator is 1 + Phi, as Nelson's (and powers of L)
        assert not sp.fraction(num)[1].has(Phi, z), num
        out.append(sp.expand(num))
    return out[0], out[1], nodal


def element_fields(sp, z, L, Phi, q):
    """The displacement and rotation fields ``(X, Y, Z, PX, PY, TZ)`` times ``D = 1 +
    Phi`` over ``0 <= z <= L``, linear in the twelve end values ``q`` (the
    coordinates, or their rates), and the strains of :func:`strain_density` times
    ``D``.

    Returns
    -------
    tuple of sympy expressions
        ``(fields, strains)``.
    """
    w_shape, p_shape, nodal = bending_shapes(sp, z, L, Phi)

    def bend(values):
        sub = dict(zip(nodal, values))
        return w_shape.subs(sub), p_shape.subs(sub)

    x1, y1, z1, tx1, ty1, tz1, x2, y2, z2, tx2, ty2, tz2 = q
    D = 1 + Phi
    X, PY = bend((x1, ty1, x2, ty2))
    Y, mPX = bend((y1, -tx1, y2, -tx2))  # the y-z plane bends with -theta_x
    PX = -mPX
    Z = D * (z1 + (z2 - z1) * z / L)
    TZ = D * (tz1 + (tz2 - tz1) * z / L)
    strains = (
        PX.diff(z),
        PY.diff(z),
        sp.cancel((X.diff(z) - PY) / Phi),
        sp.cancel((Y.diff(z) + PX) / Phi),
        Z.diff(z),
        TZ.diff(z),
    )
    return (X, Y, Z, PX, PY, TZ), strains


def integrate(sp, expr, z, L, D):
    """``int_0^L expr dz / D^2`` of a polynomial in ``z`` (the fields carry ``D``)."""
    expr = sp.expand(expr)
    if expr == 0:
        return sp.Integer(0)
    poly = sp.Poly(expr, z)
    return sum(c * L ** (k + 1) / (k + 1) for (k,), c in poly.terms()) / D**2


@cache
def _energy_templates():
    """``(V, T, S, symbols)``: the element's strain and kinetic energy (at rest) and
    the kinetic energy's part linear in the spin (per unit spin), in template symbols,
    integrated once (the kind substitutes its own)."""
    import sympy as sp

    z = sp.Symbol("z", real=True)
    params = sp.symbols(" ".join(PARAMS), real=True)
    L, EI, Phi, EA, GJ, rA, rI, rJ = params
    q = sp.symbols("q0:12", real=True)
    v = sp.symbols("v0:12", real=True)
    D = 1 + Phi
    _, strains = element_fields(sp, z, L, Phi, q)
    V = integrate(sp, strain_density(strains, L, EI, Phi, EA, GJ), z, L, D)
    rates, _ = element_fields(sp, z, L, Phi, v)
    X, Y, Z, PX, PY, TZ = rates
    t2 = slice_kinetic(sp, rA, rI, rJ, (X, Y, Z, PX, PY, TZ), (0, 0), 0)
    T = integrate(sp, t2, z, L, D)
    # the spin's part: rates and tilts of the fields (slice_quadratic's Omega term)
    X, Y, Z, PX, PY, TZ = rates
    _, _, _, PXq, PYq, _ = element_fields(sp, z, L, Phi, q)[0]
    spin = sp.Symbol("Omega_spin", real=True)
    t_spin = slice_kinetic(sp, rA, rI, rJ, (X, Y, Z, PX, PY, TZ), (PXq, PYq), spin)
    S = integrate(sp, sp.expand(t_spin).coeff(spin, 1), z, L, D)
    # each coefficient in lowest terms, so that a form of the kind that keeps fewer
    # coordinates (the planar twist) reads the same expressions, not D^2 L / (3 D^2)
    V, T = (_lowest(sp, e, x) for e, x in ((V, q), (T, v)))
    return V, T, S, (params, q, v)


def _lowest(sp, expr, variables):
    poly = sp.Poly(sp.expand(expr), *variables)
    return sum(
        sp.factor(sp.cancel(c)) * sp.prod([x**k for x, k in zip(variables, m)])
        for m, c in poly.terms()
    )


def _deflections(s):
    """The six deformations: end ``b``'s motion less the rigid motion of end ``a``
    carried over the length (``x_b - x_a - L theta_y,a``, ``y_b - y_a + L theta_x,a``:
    the signs of ``docs/three_d.md``), and the relative rotations."""
    a, b, L = s.end(0), s.end(1), s.p["L"]
    rigid = {"x": L * a["theta_y"], "y": -L * a["theta_x"]}
    return {c: b[c] - a[c] - rigid.get(c, 0) for c in BODY_3D}


def _energies(s):
    V, T, _, (params, q, v) = _energy_templates()
    sub = dict(zip(params, (s.p[p] for p in PARAMS)))
    # V does not change under a rigid motion: end a at rest, end b at the deformations
    sub.update(zip(q, [0] * 6 + [s.d[c] for c in BODY_3D]))
    sub.update(zip(v, (s.end_rate(i)[c] for i, c in _ENDS)))
    # material damping, stiffness-proportional: R = beta V of the deformation rates, so
    # C_e = beta K_e, and the resultants carry beta times their rate (docs/three_d.md,
    # *Beam material damping*); beta = 0 (the default) makes R vanish term by term
    rates = dict(zip(q, [0] * 6 + [s.dd[c] for c in BODY_3D]))
    R = s.p["beta"] * V.xreplace({**sub, **rates})
    return T.xreplace(sub), V.xreplace(sub), R, 0


def _spin(s):
    _, _, S, (params, q, v) = _energy_templates()
    sub = dict(zip(params, (s.p[p] for p in PARAMS)))
    sub.update(zip(q, (s.end(i)[c] for i, c in _ENDS)))
    sub.update(zip(v, (s.end_rate(i)[c] for i, c in _ENDS)))
    return S.xreplace(sub)


_FIELDS = (
    ("length", "length", "element length"),
    ("bending_stiffness", "", "E I, bending stiffness of the section"),
    ("shear_parameter", "", "Phi = 12 E I / (kappa G A L^2) (0: Euler-Bernoulli)"),
    ("axial_stiffness", "force", "E A"),
    ("torsional_stiffness", "", "G J"),
    ("mass_per_length", "", "rho A"),
    ("diametral_inertia_per_length", "", "rho I (rotary inertia)"),
    ("polar_inertia_per_length", "", "rho J"),
)
#: The material damping field (not a section constant): Rayleigh's stiffness-proportional
#: coefficient of the element, seconds (``C_e = beta K_e``; 0: undamped).
DAMPING_FIELD = "material_damping"
#: The kind's fields, in :data:`PARAMS` order.
FIELD_NAMES = tuple(f for f, _, _ in _FIELDS)


#: The beam's outputs: the resultants on the face of end ``b`` (outward normal ``+z``),
#: the force and moment the shaft beyond exerts on the element (``K_e u_e`` at end b).
BEAM_REPORTS = {
    "beam_shear": {"x": Report("x"), "y": Report("y")},
    "beam_moment": {
        "x": Report("theta_x", dim="torque"),
        "y": Report("theta_y", dim="torque"),
    },
    "beam_axial": {None: Report("z")},
    "beam_torque": {None: Report("theta", dim="torque")},
}

#: The two faces of an element whose resultants a mode's beam forces give
#: (``docs/three_d.md``, *Beam outputs*, *Of a mode shape*), ``{face: (end, sign)}``:
#: each is the resultant on the face of outward normal ``+z`` (what the shaft beyond
#: exerts on the shaft before, as :data:`BEAM_REPORTS`), just inside the element. At end
#: ``b`` it is the element's nodal force there; at end ``a`` the element is the shaft
#: beyond, so it is minus the element's nodal force at ``a``. A part's row at an end is
#: its :class:`Report` coordinate there (the deflections are end b's coordinates).
BEAM_FACES = {"a": (0, -1.0), "b": (1, 1.0)}


BEAM = Kind(
    name="beam",
    # section constants in the train's unit system (the [beams] table's sections give
    # them: geartrain.model.beam_shafts); "" dimensions: no unit conversion of their own
    fields=tuple(
        Field(
            f,
            0.0 if f == "shear_parameter" else REQUIRED,
            rule,
            dim,
            (f"b_{i}", f"b_{{{i},%s}}"),
            doc=doc,
        )
        for i, (f, dim, doc) in enumerate(_FIELDS)
        for rule in ("nonnegative" if f in ("shear_parameter",) or "inertia" in f else "positive",)
    )
    + (
        Field(
            DAMPING_FIELD,
            0.0,
            "nonnegative",
            "time",
            ("beta_b", "beta_{b,%s}"),
            doc="beta, stiffness-proportional material damping (C_e = beta K_e), s",
        ),
    ),
    ends=("a", "b"),
    coords=(("theta",), ("theta",)),
    coords_3d=(BODY_3D, BODY_3D),
    params={**{p: Param(f) for p, f in zip(PARAMS, FIELD_NAMES)}, "beta": Param(DAMPING_FIELD)},
    deflections=_deflections,
    energies=_energies,
    spin=_spin,
    # the stress resultants at end b (docs/three_d.md, *Beam outputs*): dV/d delta of
    # the deformations with end a held, so f_b = K_bb delta = (K_e u_e) at end b
    reports_3d=BEAM_REPORTS,
    family="bending",
    # in labels its twist is a shaft's torsion and its stretch axial, not a support's
    deflection_families={"theta": "torsional", "z": "axial"},
    plural="beam elements",
    description="2-node Timoshenko shaft element (3-D: bending in two planes with shear "
    "and rotary inertia, axial, torsion; planar: its twist)",
)
