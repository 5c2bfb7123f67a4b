"""ISO 6336-1 (method B) mesh stiffness of a spur or helical pair, external or internal.

:func:`iso6336` returns a :class:`MeshStiffness`: the theoretical single stiffness
c'_th, the single stiffness c' and the mean mesh stiffness c_gamma_alpha (ISO's unit,
N/(mm·µm)), the contact and overlap ratios, and the mesh stiffness
``stiffness = c_gamma_alpha b`` in N/m for a geartrain mesh. The relations
(``../shared/spec/wave2.md`` §3):

* virtual teeth ``z_n = z / (cos^2 beta_b cos beta)``;
* ``q' = C1 + C2/z_n1 + C3/z_n2 + C4 x1 + C5 x1/z_n1 + C6 x2 + C7 x2/z_n2 + C8 x1^2
  + C9 x2^2`` [mm·µm/N] with :data:`C`, ``c'_th = 1/q'``; index 1 is the **pinion**
  (the gear with fewer teeth; of an internal pair, the external gear) and an internal
  wheel has ``z_n2 -> infinity`` (its signed ISO 21771 shift still enters C6 x2 and
  C9 x2^2);
* ``c' = c'_th C_M C_R C_B cos beta`` times, for materials other than steel, the
  factor ``E / E_st`` (``E = 2 E1 E2 / (E1 + E2)``, ``E_st = 206 GPa``: KISSsoft's
  "material coefficient E/Est") and, at light load, ``(F_t K_A / b / 100)^0.25``;
  ``C_M = 0.8``;
  ``C_R = 1 + ln(b_s/b) / (5 exp(s_R / (5 m_n)))`` for a web-and-rim blank (1 solid),
  with b_s/b held to [0.2, 1.2] and s_R/m_n to >= 1 as ISO prescribes;
  ``C_B = [1 + 0.5 (1.2 - h_fP/m_n)] [1 - 0.02 (20° - alpha_Pn)]``, the mean over the
  two gears' basic racks;
* ``c_gamma_alpha = c' (0.75 eps_alpha + 0.25)``, the mean mesh stiffness of the
  dynamics (and of K_v, K_Halpha). ``c_gamma_beta = 0.85 c_gamma_alpha`` belongs to
  the face-load factor only and is **not** part of ``stiffness``.

Checked against KISSsoft 03/2017 reports of ISO 6336:2006 method B
(``tests/test_geometry_iso6336.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from geartrain.errors import ParameterError, warn
from geartrain.geometry import involute as inv
from geartrain.geometry import validate as v
from geartrain.geometry.materials import E_STEEL
from geartrain.geometry.materials import material as _material

__all__ = [
    "C",
    "MeshStiffness",
    "blank_factor",
    "iso6336",
    "reduced_mass",
    "resonance_speed",
    "single_stiffness",
]

#: ISO 6336-1 method B coefficients C1..C9 of q' (Table 8 of ISO 6336-1:2006).
C = (0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182)
#: ISO 6336-1's correction factor C_M (measured against theoretical stiffness).
C_M = 0.8

_R = np.pi / 180.0
_WHERE = "iso6336"


def single_stiffness(zn1, zn2, x1, x2):
    """ISO 6336-1's theoretical single stiffness ``c'_th = 1/q'`` of a solid steel pair.

    Parameters
    ----------
    zn1, zn2 : float or array_like
        Virtual tooth counts of the pinion (1) and the wheel (2); ``numpy.inf`` for an
        internal wheel.
    x1, x2 : float or array_like
        Their profile shift coefficients.

    Returns
    -------
    float or numpy.ndarray
        c'_th in N/(mm·µm).
    """
    zn1, zn2, x1, x2 = (np.asarray(a, dtype=float) for a in (zn1, zn2, x1, x2))
    q = (
        C[0]
        + C[1] / zn1
        + C[2] / zn2
        + C[3] * x1
        + C[4] * x1 / zn1
        + C[5] * x2
        + C[6] * x2 / zn2
        + C[7] * x1**2
        + C[8] * x2**2
    )
    return v.result(1.0 / q)


def reduced_mass(inertia, base_radius):
    """Mass of a mesh's two-inertia torsional model reduced to its line of action,
    ``m_red = J1 J2 / (J1 r_b2^2 + J2 r_b1^2)`` (ISO 6336-1 §6: the inertias of the two
    gears over their base radii).

    Parameters
    ----------
    inertia : (float, float)
        Polar inertias J1, J2, kg m².
    base_radius : (float, float)
        Base radii r_b1, r_b2 (magnitudes), m.

    Returns
    -------
    float or numpy.ndarray
        m_red, kg.
    """
    J1, J2 = (v.positive("reduced_mass", f"inertia[{i}]", J) for i, J in enumerate(inertia))
    r1, r2 = (
        np.abs(v.real("reduced_mass", f"base_radius[{i}]", r)) for i, r in enumerate(base_radius)
    )
    return v.result(J1 * J2 / (J1 * r2**2 + J2 * r1**2))


def resonance_speed(z1, c_gamma_alpha, reduced_mass_per_width):
    """ISO 6336-1's main resonance speed of the pinion,
    ``n_E1 = 30000 / (pi z1) sqrt(c_gamma_alpha / m_red)`` rpm, in ISO's units.

    Parameters
    ----------
    z1 : int or array_like
        Tooth count of the gear whose speed is wanted.
    c_gamma_alpha : float or array_like
        Mean mesh stiffness, N/(mm·µm).
    reduced_mass_per_width : float or array_like
        m_red per mm of face width, kg/mm.

    Returns
    -------
    float or numpy.ndarray
        n_E1 in rpm: the speed at which the mesh frequency ``z1 n / 60`` equals the
        natural frequency of the two-inertia mesh mode.
    """
    z = np.abs(v.teeth("resonance_speed", "z1", z1))
    c = v.positive("resonance_speed", "c_gamma_alpha", c_gamma_alpha)
    m = v.positive("resonance_speed", "reduced_mass_per_width", reduced_mass_per_width)
    return v.result(30000.0 / (np.pi * z) * np.sqrt(c / m))


@dataclass(frozen=True)
class MeshStiffness:
    """ISO 6336-1 method B stiffness of a gear pair (:func:`iso6336`).

    Stiffnesses per unit face width are in ISO's N/(mm·µm); ``stiffness`` is in N/m.
    Angles in degrees, lengths in m. Pair attributes follow the order of ``z``.

    Attributes
    ----------
    c_th : float
        Theoretical single stiffness c'_th = 1/q'.
    c_prime : float
        Single stiffness c' (maximum stiffness of one tooth pair).
    c_gamma_alpha : float
        Mean mesh stiffness c_gamma_alpha = c' (0.75 eps_alpha + 0.25).
    c_gamma_beta : float
        0.85 c_gamma_alpha, for ISO's face load factor only (not in ``stiffness``).
    stiffness : float
        Mesh stiffness for the dynamics, c_gamma_alpha b, N/m.
    eps_alpha, eps_beta : float
        Transverse contact and overlap ratios.
    q_prime : float
        q' = 1/c'_th, mm·µm/N.
    z_n : (float, float)
        Virtual tooth counts (signed).
    pinion : int
        Index in ``z`` of the gear ISO's formula takes as the pinion (index 1).
    C_M, C_R, C_B : float
        Correction, gear-blank and basic-rack factors.
    E_ratio : float
        Material factor E / E_st (1 for steel/steel).
    light_load : float
        Light-load factor (F_t K_A / b / 100)^0.25, 1 at 100 N/mm and above.
    alpha_t, alpha_wt, beta_b : float
        Transverse and working transverse pressure angles, base helix angle.
    center_distance : float
        Working centre distance a, m.
    zero_backlash_center_distance : float
        The centre distance at which these shifts mesh without backlash, m.
    face_width : float
        b, m.
    base_radius : (float, float)
        Base radii (magnitudes), m.
    internal : bool
        True for an internal pair (gear 2 internal).
    z : (int, int)
        The tooth counts, signed: an internal gear's (the second) negative.
    """

    c_th: float
    c_prime: float
    c_gamma_alpha: float
    c_gamma_beta: float
    stiffness: float
    eps_alpha: float
    eps_beta: float
    q_prime: float
    z_n: tuple
    pinion: int
    C_M: float
    C_R: float
    C_B: float
    E_ratio: float
    light_load: float
    alpha_t: float
    alpha_wt: float
    beta_b: float
    center_distance: float
    zero_backlash_center_distance: float
    face_width: float
    base_radius: tuple
    z: tuple
    internal: bool

    def reduced_mass(self, inertia):
        """:func:`reduced_mass` of the two gears with these base radii.

        Parameters
        ----------
        inertia : (float, float)
            J1, J2 in kg m², in the order of ``z``.

        Returns
        -------
        float
            m_red, kg.
        """
        return reduced_mass(inertia, self.base_radius)

    def resonance_speed(self, inertia):
        """ISO 6336-1's main resonance speed of the first gear of ``z``, from the two
        gears' polar inertias: :func:`resonance_speed` with m_red per mm of face width.

        Parameters
        ----------
        inertia : (float, float)
            J1, J2 in kg m², in the order of ``z``.

        Returns
        -------
        float
            rpm.
        """
        m_per_mm = np.asarray(self.reduced_mass(inertia)) / (np.asarray(self.face_width) * 1e3)
        return resonance_speed(self.z[0], self.c_gamma_alpha, m_per_mm)


def _factor_pair(field, value):
    a, b = v.pair(_WHERE, field, value)
    return v.bounded(_WHERE, f"{field}[0]", a, at_least=0.0), v.bounded(
        _WHERE, f"{field}[1]", b, at_least=0.0
    )


def _plausible_lengths(module, face_width):
    m = np.asarray(module)
    if (m > 0.1).any():
        warn(
            f"iso6336: module = {float(np.max(m)):g} m is more than 100 mm: lengths are in "
            "metres (a module of 4 mm is 4e-3)"
        )
    if (m < 1e-5).any():
        warn(f"iso6336: module = {float(np.min(m)):g} m is below 0.01 mm: lengths are in metres")
    ratio = np.asarray(face_width) / m
    if (ratio > 200).any():
        warn(
            f"iso6336: face_width is {float(np.max(ratio)):.4g} modules wide: lengths are in "
            "metres (check the face width's unit)"
        )


def _plausible_angles(pressure_angle, helix_angle):
    if (np.asarray(pressure_angle) < 10).any():
        warn(
            f"iso6336: pressure_angle = {float(np.min(pressure_angle)):g} degrees is below any "
            "basic rack's (14.5-25°): angles are in degrees, not radians"
        )
    beta = np.abs(np.asarray(helix_angle))
    if ((beta > 0) & (beta < 1)).any():
        warn(
            f"iso6336: helix_angle = {float(np.min(beta[beta > 0])):g} degrees: angles are in "
            "degrees, not radians (0 for spur gears)"
        )


def blank_factor(web, rim, module):
    """ISO 6336-1's gear blank factor ``C_R = 1 + ln(b_s/b) / (5 exp(s_R / (5 m_n)))``
    of a web-and-rim blank (1 for a solid one: both ``None``).

    Parameters
    ----------
    web : float or None
        b_s/b, the web's width over the face width (held to [0.2, 1.2]).
    rim : float or None
        s_R, the rim thickness under the tooth roots, m (s_R/m_n held to >= 1).
    module : float
        Normal module m_n, m.

    Returns
    -------
    numpy.ndarray
        C_R (0-d for scalars).
    """
    if web is None and rim is None:
        return np.asarray(1.0)
    if web is None or rim is None:
        missing = "rim" if rim is None else "web"
        raise ParameterError(
            f"{_WHERE}: {missing} is missing: a web-and-rim blank needs both web (b_s/b, "
            "the web's width over the face width) and rim (s_R, the rim thickness in m)"
        )
    ratio = v.positive(_WHERE, "web", web, "b_s/b, the web width over the face width")
    s_r = v.positive(_WHERE, "rim", rim, "s_R, the rim thickness under the roots, m")
    ratio = np.clip(ratio, 0.2, 1.2)  # ISO: substitute the bound outside [0.2, 1.2]
    s_over_m = np.maximum(s_r / module, 1.0)  # ISO: s_R/m_n < 1 counts as 1
    return 1.0 + np.log(ratio) / (5.0 * np.exp(s_over_m / 5.0))


def _material_factor(value):
    if value is None:
        return np.asarray(1.0)
    m1, m2 = v.pair(_WHERE, "material", value)
    e1, e2 = _material(m1).youngs_modulus, _material(m2).youngs_modulus
    return np.asarray(2 * e1 * e2 / (e1 + e2) / E_STEEL)


def _load_factor(load):
    if load is None:
        return np.asarray(1.0)
    w = v.positive(_WHERE, "load", load, "F_t K_A / b in N/mm")
    return np.where(w < 100.0, (w / 100.0) ** 0.25, 1.0)


def iso6336(
    z,
    module,
    pressure_angle=20.0,
    helix_angle=0.0,
    face_width=None,
    shift=(0.0, 0.0),
    center_distance=None,
    dedendum=1.25,
    addendum=1.0,
    *,
    web=None,
    rim=None,
    load=None,
    internal=False,
    tip_alteration=(0.0, 0.0),
    material=None,
    allow_undercut=False,
) -> MeshStiffness:
    """ISO 6336-1 method B mesh stiffness of a gear pair from its design data.

    >>> s = iso6336(z=(23, 61), module=4e-3, pressure_angle=20.0, helix_angle=12.0,
    ...             face_width=0.045, shift=(0.2, -0.1), center_distance=0.172)
    >>> round(s.c_gamma_alpha, 3), round(s.stiffness / 1e6, 1)  # N/(mm um), MN/m
    (19.996, 899.8)

    Parameters
    ----------
    z : (int, int)
        Tooth counts. An internal pair has the internal gear second, given negative
        or with ``internal=True``.
    module : float
        Normal module m_n, m.
    pressure_angle : float
        Normal pressure angle of the basic rack alpha_n (= alpha_Pn), degrees.
    helix_angle : float
        Reference helix angle beta, degrees, ``|beta| < 45``.
    face_width : float
        Common face width b, m.
    shift : (float, float)
        Profile shift coefficients (x1, x2) (an internal gear's in ISO 21771's sign,
        see :mod:`geartrain.geometry.involute`).
    center_distance : float, optional
        Working centre distance a, m; default: the zero-backlash distance of the
        shifts (:func:`~geartrain.geometry.involute.center_distance`).
    dedendum, addendum : float or (float, float)
        Basic rack factors h_fP/m_n (default 1.25) and h_aP/m_n (default 1.0), one
        for both gears or one each.
    web : float, optional
        b_s/b of a web-and-rim blank (web width over face width), with ``rim``.
    rim : float, optional
        s_R, the rim thickness under the tooth roots, m, with ``web``.
    load : float, optional
        F_t K_A / b in N/mm; below 100 the light-load factor reduces c'.
    internal : bool
        Gear 2 is internal (its count may also be given negative).
    tip_alteration : (float, float)
        Tip alteration coefficients k (tip diameters ``d + 2 m_n (h_aP* + x + k)``).
    material : str, Material or pair, optional
        The gears' materials (names of :data:`~geartrain.geometry.materials.MATERIALS`
        or user values): c' is multiplied by E/E_st, E = 2 E1 E2 / (E1 + E2),
        E_st = 206 GPa. Default: steel/steel.
    allow_undercut : bool
        Accept an external gear whose shift is below the undercut limit.

    Returns
    -------
    MeshStiffness

    Raises
    ------
    ParameterError
        Naming the field: fewer than 5 teeth, module or face width <= 0, a helix angle
        of 45° or more, an undercut pinion (shift below
        :func:`~geartrain.geometry.involute.undercut_shift`), a centre distance the
        gears cannot reach (base circles overlapping, a tip touching the other gear's
        root, tips that do not meet).

    Warns
    -----
    GearTrainWarning
        Implausible units (a module over 100 mm, an angle in radians), a contact ratio
        below 1, contact below a base circle (interference), teeth that jam at the
        centre distance (more than 0.1 m_n closer than the zero-backlash distance).
    """
    if face_width is None:
        raise ParameterError(f"{_WHERE}: missing required field 'face_width' (b, in m)")
    z1, z2 = v.pair(_WHERE, "z", z)
    z1 = v.teeth(_WHERE, "z[0]", z1)
    z2 = v.teeth(_WHERE, "z[1]", z2)
    if z1.ndim or z2.ndim:
        raise ParameterError(f"{_WHERE}: z must be a pair of tooth counts, not arrays")
    z1, z2 = float(z1), float(z2)
    if z1 < 0:
        raise ParameterError(
            f"{_WHERE}: z[0] = {z1:g}: give an internal pair with its internal gear second"
        )
    internal = bool(internal) or z2 < 0
    z2 = -abs(z2) if internal else z2
    if internal and abs(z2) <= z1:
        raise ParameterError(
            f"{_WHERE}: z = ({z1:g}, {z2:g}): the internal gear must have more teeth than "
            "the gear inside it"
        )
    m = v.positive(_WHERE, "module", module, "the normal module, m")
    alpha_n = v.bounded(_WHERE, "pressure_angle", pressure_angle, above=0.0, below=45.0)
    beta = v.real(_WHERE, "helix_angle", helix_angle)
    if (np.abs(beta) >= 45).any():
        raise ParameterError(
            f"{_WHERE}: helix_angle = {float(np.max(np.abs(beta))):g} degrees: ISO 6336 "
            "method B covers |beta| < 45°"
        )
    b = v.positive(_WHERE, "face_width", face_width, "b, m")
    _plausible_lengths(m, b)
    _plausible_angles(alpha_n, beta)
    xs = tuple(
        v.real(_WHERE, f"shift[{i}]", s) for i, s in enumerate(v.pair(_WHERE, "shift", shift))
    )
    h_f = _factor_pair("dedendum", dedendum)
    h_a = _factor_pair("addendum", addendum)
    ks = tuple(
        v.real(_WHERE, f"tip_alteration[{i}]", k)
        for i, k in enumerate(v.pair(_WHERE, "tip_alteration", tip_alteration))
    )
    zs = (z1, z2)

    for i in range(2):
        if zs[i] > 0 and not allow_undercut:
            x_min = inv.undercut_shift(zs[i], alpha_n, beta, h_a[i])
            bad = xs[i] < np.asarray(x_min) - 1e-12
            if bad.any():
                raise ParameterError(
                    f"{_WHERE}: shift[{i}] = {float(np.min(xs[i])):g}: gear {i + 1} "
                    f"({zs[i]:g} teeth) is undercut; it needs a profile shift of at least "
                    f"{float(np.max(x_min)):.4f} (or allow_undercut=True)"
                )

    alpha_t = inv.transverse_pressure_angle(alpha_n, beta)
    beta_b = inv.base_helix_angle(alpha_n, beta)
    db = [np.asarray(inv.base_diameter(zi, m, alpha_n, beta)) for zi in zs]
    da = [np.asarray(inv.tip_diameter(zs[i], m, xs[i], beta, h_a[i], ks[i])) for i in range(2)]
    df = [np.asarray(inv.root_diameter(zs[i], m, xs[i], beta, h_f[i])) for i in range(2)]
    a0 = inv.center_distance(zs, m, xs, alpha_n, beta)
    if center_distance is None:
        a = np.asarray(a0)
    else:
        a = v.positive(_WHERE, "center_distance", center_distance, "a, m")
    _check_reach(zs, a, db, da, df, internal)
    alpha_wt = inv.working_pressure_angle(zs, m, a, alpha_n, beta)
    eps_a = np.asarray(inv.contact_ratio(zs, m, a, xs, alpha_n, beta, h_a, ks))
    if (eps_a <= 0).any():
        raise ParameterError(
            f"{_WHERE}: center_distance = {_g(a)} m: the tips do not reach each other "
            f"(eps_alpha = {_g(eps_a)}); the gears cannot mesh there (lengths in metres)"
        )
    if (eps_a < 1).any():
        warn(
            f"iso6336: transverse contact ratio eps_alpha = {float(np.min(eps_a)):.4g} < 1: "
            "the pair loses contact once per mesh cycle"
        )
    _check_interference(a, alpha_wt, db, da, internal)
    jam = np.asarray(a) < np.asarray(a0) - 0.1 * m
    if jam.any():
        warn(
            f"iso6336: center_distance = {_g(a)} m is more than 0.1 m_n below the "
            f"zero-backlash distance {_g(a0)} m of shifts {tuple(_g(x) for x in xs)}: the "
            "teeth jam there"
        )
    eps_b = inv.overlap_ratio(b, m, beta)

    zn = [np.asarray(inv.virtual_teeth(zi, alpha_n, beta)) for zi in zs]
    pinion = 0 if internal or abs(z1) <= abs(z2) else 1
    wheel = 1 - pinion
    zn_wheel = np.inf if internal else zn[wheel]
    c_th = np.asarray(single_stiffness(zn[pinion], zn_wheel, xs[pinion], xs[wheel]))
    C_R = blank_factor(web, rim, m)
    C_B = 0.5 * sum((1 + 0.5 * (1.2 - h)) * (1 - 0.02 * (20.0 - alpha_n)) for h in h_f)
    E_ratio = _material_factor(material)
    light = _load_factor(load)
    c_prime = c_th * C_M * C_R * C_B * np.cos(beta * _R) * E_ratio * light
    c_ga = c_prime * (0.75 * eps_a + 0.25)
    r = v.result
    return MeshStiffness(
        c_th=r(c_th),
        c_prime=r(c_prime),
        c_gamma_alpha=r(c_ga),
        c_gamma_beta=r(0.85 * c_ga),
        stiffness=r(c_ga * b * 1e9),  # N/(mm um) * b[mm] = N/um = 1e6 N/m
        eps_alpha=r(eps_a),
        eps_beta=r(eps_b),
        q_prime=r(1.0 / c_th),
        z_n=(r(zn[0]), r(zn[1])),
        pinion=pinion,
        C_M=C_M,
        C_R=r(C_R),
        C_B=r(C_B),
        E_ratio=r(E_ratio),
        light_load=r(light),
        alpha_t=r(alpha_t),
        alpha_wt=r(alpha_wt),
        beta_b=r(beta_b),
        center_distance=r(a),
        zero_backlash_center_distance=r(a0),
        face_width=r(b),
        base_radius=(r(np.abs(db[0]) / 2), r(np.abs(db[1]) / 2)),
        z=(int(z1), int(z2)),
        internal=internal,
    )


def _g(x) -> str:
    x = np.asarray(x)
    return f"{float(x):.6g}" if x.ndim == 0 else f"[{float(x.min()):.6g}..{float(x.max()):.6g}]"


def _check_reach(zs, a, db, da, df, internal):
    """The gears cannot sit at ``a`` if the base circles need more room, or a tip
    touches the other gear's root (negative tip clearance)."""
    rb = [np.abs(d) / 2 for d in db]
    ra = [np.abs(d) / 2 for d in da]
    rf = [np.abs(d) / 2 for d in df]
    if internal:
        need = rb[1] - rb[0]
        clear = ((rf[1] - a - ra[0], "gear 1's tip", "gear 2's root"),
                 (ra[1] - a - rf[0], "gear 2's tip", "gear 1's root"))  # fmt: skip
    else:
        need = rb[0] + rb[1]
        clear = ((a - ra[0] - rf[1], "gear 1's tip", "gear 2's root"),
                 (a - ra[1] - rf[0], "gear 2's tip", "gear 1's root"))  # fmt: skip
    if (np.asarray(a) <= need).any():
        raise ParameterError(
            f"{_WHERE}: center_distance = {_g(a)} m: the gears cannot reach it, their base "
            f"circles need {'more than ' if not internal else ''}{_g(need)} m"
        )
    for c, tip, root in clear:
        if (np.asarray(c) < -1e-12 * np.asarray(a)).any():
            raise ParameterError(
                f"{_WHERE}: center_distance = {_g(a)} m: {tip} cuts into {root} (tip "
                f"clearance {_g(c)} m); the gears cannot reach it"
            )


def _check_interference(a, alpha_wt, db, da, internal):
    """External pairs: the path of contact must stay between the tangent points T1 T2
    (else a tip works below the other gear's base circle and eps_alpha overestimates)."""
    if internal:
        return
    line = np.asarray(a) * np.sin(np.asarray(alpha_wt) * _R)
    for i in range(2):
        reach = np.sqrt((da[i] / 2) ** 2 - (db[i] / 2) ** 2)
        if (reach > line * (1 + 1e-12)).any():
            warn(
                f"iso6336: gear {i + 1}'s tip reaches below gear {2 - i}'s base circle "
                "(involute interference): eps_alpha and the stiffness are overestimates"
            )
