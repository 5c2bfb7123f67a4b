"""Involute spur and helical gears, external and internal (ISO 21771 relations).

Every function is pure and vectorised: arguments broadcast as numpy arrays, and a
scalar call returns a float.

Conventions (``docs/theory.md``, *Gear geometry*):

* **Angles** are in degrees (pressure and helix angles, results such as the working
  pressure angle). ``pressure_angle`` is the normal pressure angle alpha_n of the basic
  rack, ``helix_angle`` the reference helix angle beta (its sign, the hand of the
  helix, does not enter these formulas).
* **Lengths** are in any one unit (geartrain uses metres); ``module`` is the normal
  module m_n.
* **Internal gears have a negative tooth count** ``z``, as in ISO 21771's signed
  formulas: their reference, base, tip and root diameters come out negative, and
  ``|d_a| = |z| m_t - 2 m_n (h_aP + x + k)``, so a positive profile shift ``x`` draws an
  internal gear's tip circle in (the convention of ISO 21771 and of KISSsoft, whose
  reports list a ring of ``z = -56, x = -0.5013`` with ``d_a = 2475.118`` mm at
  m_n = 45 mm).
* **Centre distances are positive** for every pair (a physical distance); the signed
  formulas use ``a * sign(z1 + z2)``, negative for an internal pair (whose internal gear
  has more teeth).
* Pairs are given as ``z=(z1, z2)``, ``shift=(x1, x2)``: a tuple or list of one value
  per gear, or one value for both (a numpy array is a batch of values, not a pair).
"""

from __future__ import annotations

import numpy as np

from geartrain.errors import ParameterError
from geartrain.geometry import validate as v

__all__ = [
    "involute",
    "inverse_involute",
    "transverse_pressure_angle",
    "transverse_module",
    "base_helix_angle",
    "virtual_teeth",
    "reference_diameter",
    "base_diameter",
    "tip_diameter",
    "root_diameter",
    "base_pitch",
    "working_pressure_angle",
    "zero_backlash_pressure_angle",
    "center_distance",
    "shift_sum",
    "contact_ratio",
    "overlap_ratio",
    "undercut_shift",
    "mesh_frequency",
    "mesh_period",
]

_R = np.pi / 180.0


def _rad(deg):
    return np.asarray(deg, dtype=float) * _R


def involute(angle):
    """The involute function ``inv(alpha) = tan(alpha) - alpha``.

    Parameters
    ----------
    angle : float or array_like
        alpha in degrees, ``0 <= alpha < 90``.

    Returns
    -------
    float or numpy.ndarray
        ``inv(alpha)`` (dimensionless, the angle in radians).
    """
    a = _rad(v.bounded("involute", "angle", angle, at_least=0.0, below=90.0))
    return v.result(np.tan(a) - a)


def _inverse_involute(value: np.ndarray) -> np.ndarray:
    """Newton's method on ``f(a) = tan a - a - value`` (radians in, radians out).

    ``f`` is increasing and convex on [0, pi/2), so Newton from a point right of the
    root converges monotonically. Both starts are right of it: ``(3 value)^(1/3)``
    because ``inv(a) > a^3/3``, and ``atan(value + pi/2)`` because the root has
    ``tan a = value + a < value + pi/2``.
    """
    value = np.asarray(value, dtype=float)
    a = np.minimum(np.cbrt(3.0 * value), np.arctan(value + np.pi / 2))
    for _ in range(60):
        t = np.tan(a)
        slope = t * t
        step = np.divide(t - a - value, slope, out=np.zeros_like(a), where=slope > 0)
        a = a - step
        if np.all(np.abs(step) <= 4e-16 * np.maximum(a, 1e-300)):
            break
    return np.where(value == 0, 0.0, a)


def inverse_involute(value):
    """The angle whose involute is ``value``: solves ``tan(a) - a = value`` by Newton's
    method, vectorised (to a few ulp in under ten iterations).

    Parameters
    ----------
    value : float or array_like
        ``inv(alpha) >= 0``.

    Returns
    -------
    float or numpy.ndarray
        alpha in degrees.
    """
    val = v.bounded("inverse_involute", "value", value, at_least=0.0)
    return v.result(_inverse_involute(val) / _R)


def transverse_pressure_angle(pressure_angle=20.0, helix_angle=0.0):
    """Transverse pressure angle ``tan alpha_t = tan alpha_n / cos beta``.

    Parameters
    ----------
    pressure_angle : float or array_like
        Normal pressure angle alpha_n, degrees.
    helix_angle : float or array_like
        Reference helix angle beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        alpha_t in degrees.
    """
    an = _rad(v.angle("transverse_pressure_angle", "pressure_angle", pressure_angle))
    b = _rad(v.angle("transverse_pressure_angle", "helix_angle", helix_angle))
    return v.result(np.arctan(np.tan(an) / np.cos(b)) / _R)


def transverse_module(module, helix_angle=0.0):
    """Transverse module ``m_t = m_n / cos beta``.

    Parameters
    ----------
    module : float or array_like
        Normal module m_n.
    helix_angle : float or array_like
        Reference helix angle beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        m_t, in the unit of ``module``.
    """
    m = v.positive("transverse_module", "module", module)
    b = _rad(v.angle("transverse_module", "helix_angle", helix_angle))
    return v.result(m / np.cos(b))


def base_helix_angle(pressure_angle=20.0, helix_angle=0.0):
    """Base helix angle ``sin beta_b = sin beta cos alpha_n``.

    Parameters
    ----------
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        beta_b in degrees (with the sign of ``helix_angle``).
    """
    an = _rad(v.angle("base_helix_angle", "pressure_angle", pressure_angle))
    b = _rad(v.angle("base_helix_angle", "helix_angle", helix_angle))
    return v.result(np.arcsin(np.sin(b) * np.cos(an)) / _R)


def virtual_teeth(z, pressure_angle=20.0, helix_angle=0.0):
    """Virtual number of teeth of a helical gear, ``z_n = z / (cos^2 beta_b cos beta)``
    (ISO 6336-1; signed like ``z``).

    Parameters
    ----------
    z : int or array_like
        Tooth count (negative: internal).
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        z_n.
    """
    zz = v.teeth("virtual_teeth", "z", z)
    bb = _rad(base_helix_angle(pressure_angle, helix_angle))
    b = _rad(helix_angle)
    return v.result(zz / (np.cos(bb) ** 2 * np.cos(b)))


def reference_diameter(z, module, helix_angle=0.0):
    """Reference diameter ``d = z m_t`` (negative for an internal gear).

    Parameters
    ----------
    z : int or array_like
        Tooth count (negative: internal).
    module : float or array_like
        Normal module m_n.
    helix_angle : float or array_like
        Reference helix angle, degrees.

    Returns
    -------
    float or numpy.ndarray
        d, in the unit of ``module``.
    """
    zz = v.teeth("reference_diameter", "z", z)
    return v.result(zz * transverse_module(module, helix_angle))


def base_diameter(z, module, pressure_angle=20.0, helix_angle=0.0):
    """Base diameter ``d_b = d cos alpha_t`` (negative for an internal gear).

    Parameters
    ----------
    z : int or array_like
        Tooth count (negative: internal).
    module : float or array_like
        Normal module m_n.
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        d_b, in the unit of ``module``.
    """
    at = _rad(transverse_pressure_angle(pressure_angle, helix_angle))
    return v.result(reference_diameter(z, module, helix_angle) * np.cos(at))


def tip_diameter(z, module, shift=0.0, helix_angle=0.0, addendum=1.0, tip_alteration=0.0):
    """Tip diameter ``d_a = d + 2 m_n (h_aP* + x + k)`` (ISO 21771; signed: negative
    for an internal gear, whose tip circle is inside its reference circle).

    Parameters
    ----------
    z : int or array_like
        Tooth count (negative: internal).
    module : float or array_like
        Normal module m_n.
    shift : float or array_like
        Profile shift coefficient x.
    helix_angle : float or array_like
        Reference helix angle, degrees.
    addendum : float or array_like
        Addendum factor of the basic rack, h_aP* = h_aP / m_n (1.0 for ISO 53).
    tip_alteration : float or array_like
        Tip alteration coefficient k (negative: tips shortened to keep the clearance
        at a centre distance above the reference one).

    Returns
    -------
    float or numpy.ndarray
        d_a, in the unit of ``module``.
    """
    where = "tip_diameter"
    x = v.real(where, "shift", shift)
    h = v.bounded(where, "addendum", addendum, at_least=0.0)
    k = v.real(where, "tip_alteration", tip_alteration)
    m = v.positive(where, "module", module)
    return v.result(reference_diameter(z, module, helix_angle) + 2 * m * (h + x + k))


def root_diameter(z, module, shift=0.0, helix_angle=0.0, dedendum=1.25):
    """Root diameter ``d_f = d - 2 m_n (h_fP* - x)`` (ISO 21771; signed: negative for
    an internal gear, whose root circle is outside its reference circle).

    Parameters
    ----------
    z : int or array_like
        Tooth count (negative: internal).
    module : float or array_like
        Normal module m_n.
    shift : float or array_like
        Profile shift coefficient x.
    helix_angle : float or array_like
        Reference helix angle, degrees.
    dedendum : float or array_like
        Dedendum factor of the basic rack, h_fP* = h_fP / m_n (1.25 for ISO 53).

    Returns
    -------
    float or numpy.ndarray
        d_f, in the unit of ``module``.
    """
    where = "root_diameter"
    x = v.real(where, "shift", shift)
    h = v.bounded(where, "dedendum", dedendum, at_least=0.0)
    m = v.positive(where, "module", module)
    return v.result(reference_diameter(z, module, helix_angle) - 2 * m * (h - x))


def base_pitch(module, pressure_angle=20.0, helix_angle=0.0):
    """Transverse base pitch ``p_bt = pi m_t cos alpha_t``, the distance between
    neighbouring flanks along the line of action.

    Parameters
    ----------
    module : float or array_like
        Normal module m_n.
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        p_bt, in the unit of ``module``.
    """
    at = _rad(transverse_pressure_angle(pressure_angle, helix_angle))
    return v.result(np.pi * transverse_module(module, helix_angle) * np.cos(at))


def _pair_teeth(where: str, z) -> tuple[np.ndarray, np.ndarray]:
    z1, z2 = v.pair(where, "z", z)
    z1 = v.teeth(where, "z[0]", z1)
    z2 = v.teeth(where, "z[1]", z2)
    both = (z1 < 0) & (z2 < 0)
    if both.any():
        raise ParameterError(f"{where}: z: two internal gears (both counts negative) cannot mesh")
    inner = (z1 + z2) * np.minimum(z1, z2) < 0  # an internal gear with fewer teeth
    if ((z1 + z2 == 0) | inner).any():
        raise ParameterError(
            f"{where}: z = ({_num(z1)}, {_num(z2)}): an internal gear (negative count) must "
            "have more teeth than the gear inside it"
        )
    return z1, z2


def _num(a) -> str:
    a = np.asarray(a)
    return f"{float(a):g}" if a.ndim == 0 else "array"


def _working_cos(where, z, module, center_distance, pressure_angle, helix_angle):
    z1, z2 = _pair_teeth(where, z)
    a = v.positive(where, "center_distance", center_distance, "a physical distance")
    db1 = base_diameter(z1, module, pressure_angle, helix_angle)
    db2 = base_diameter(z2, module, pressure_angle, helix_angle)
    signed = a * np.sign(z1 + z2)
    return (np.asarray(db1) + db2) / (2 * signed), z1, z2, a, signed


def working_pressure_angle(z, module, center_distance, pressure_angle=20.0, helix_angle=0.0):
    """Working transverse pressure angle from the centre distance,
    ``cos alpha_wt = (d_b1 + d_b2) / (2 a)`` (signed: an internal gear's d_b and the
    pair's a are negative).

    Parameters
    ----------
    z : (int, int) or pair of array_like
        Tooth counts (negative: internal).
    module : float or array_like
        Normal module m_n.
    center_distance : float or array_like
        Working centre distance a, positive.
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        alpha_wt in degrees.

    Raises
    ------
    ParameterError
        If the base circles need more than ``a`` (``cos alpha_wt > 1``): no involute
        pair reaches.
    """
    where = "working_pressure_angle"
    c, *_ = _working_cos(where, z, module, center_distance, pressure_angle, helix_angle)
    bad = c >= 1.0
    if bad.any():
        raise ParameterError(
            f"{where}: center_distance is too small for these base circles "
            f"(cos alpha_wt = {float(np.max(c)):.6g} > 1): the gears cannot reach it"
        )
    return v.result(np.arccos(c) / _R)


def zero_backlash_pressure_angle(z, shift=(0.0, 0.0), pressure_angle=20.0, helix_angle=0.0):
    """Working transverse pressure angle of a pair meshing without backlash,
    ``inv alpha_wt = inv alpha_t + 2 tan alpha_n (x1 + x2) / (z1 + z2)``.

    Parameters
    ----------
    z : (int, int) or pair of array_like
        Tooth counts (negative: internal).
    shift : (float, float) or pair of array_like
        Profile shift coefficients (x1, x2).
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        alpha_wt in degrees.
    """
    where = "zero_backlash_pressure_angle"
    z1, z2 = _pair_teeth(where, z)
    x1, x2 = (v.real(where, f"shift[{i}]", s) for i, s in enumerate(v.pair(where, "shift", shift)))
    at = _rad(transverse_pressure_angle(pressure_angle, helix_angle))
    an = _rad(pressure_angle)
    inv = np.tan(at) - at + 2 * np.tan(an) * (x1 + x2) / (z1 + z2)
    bad = inv <= 0
    if bad.any():
        raise ParameterError(
            f"{where}: shift: x1 + x2 = {_num(x1 + x2)} is too negative for these tooth "
            "counts: no working pressure angle (inv alpha_wt <= 0)"
        )
    return v.result(_inverse_involute(inv) / _R)


def center_distance(z, module, shift=(0.0, 0.0), pressure_angle=20.0, helix_angle=0.0):
    """Centre distance at which a pair with profile shifts ``(x1, x2)`` meshes without
    backlash: ``a = (z1 + z2) m_t cos alpha_t / (2 cos alpha_wt)`` with alpha_wt from
    :func:`zero_backlash_pressure_angle` (the inverse involute by Newton's method).

    Parameters
    ----------
    z : (int, int) or pair of array_like
        Tooth counts (negative: internal).
    module : float or array_like
        Normal module m_n.
    shift : (float, float) or pair of array_like
        Profile shift coefficients (x1, x2).
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        a, positive, in the unit of ``module``.
    """
    z1, z2 = _pair_teeth("center_distance", z)
    awt = _rad(zero_backlash_pressure_angle(z, shift, pressure_angle, helix_angle))
    at = _rad(transverse_pressure_angle(pressure_angle, helix_angle))
    mt = transverse_module(module, helix_angle)
    return v.result(np.abs((z1 + z2) * mt * np.cos(at) / (2 * np.cos(awt))))


def shift_sum(z, module, center_distance, pressure_angle=20.0, helix_angle=0.0):
    """Sum of profile shift coefficients ``x1 + x2`` that makes a pair mesh without
    backlash at ``center_distance`` (the inverse of :func:`center_distance`).

    Parameters
    ----------
    z : (int, int) or pair of array_like
        Tooth counts (negative: internal).
    module : float or array_like
        Normal module m_n.
    center_distance : float or array_like
        Working centre distance a, positive.
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        x1 + x2.
    """
    z1, z2 = _pair_teeth("shift_sum", z)
    awt = _rad(working_pressure_angle(z, module, center_distance, pressure_angle, helix_angle))
    at = _rad(transverse_pressure_angle(pressure_angle, helix_angle))
    an = _rad(pressure_angle)
    inv = (np.tan(awt) - awt) - (np.tan(at) - at)
    return v.result(inv * (z1 + z2) / (2 * np.tan(an)))


def contact_ratio(
    z,
    module,
    center_distance,
    shift=(0.0, 0.0),
    pressure_angle=20.0,
    helix_angle=0.0,
    addendum=1.0,
    tip_alteration=(0.0, 0.0),
):
    """Transverse contact ratio eps_alpha, the length of the path of contact over the
    base pitch. External pairs::

        eps_alpha = [sqrt(r_a1^2 - r_b1^2) + sqrt(r_a2^2 - r_b2^2) - a sin alpha_wt] / p_bt

    internal pairs (gear 2 internal, radii as magnitudes)::

        eps_alpha = [sqrt(r_a1^2 - r_b1^2) - sqrt(r_a2^2 - r_b2^2) + a sin alpha_wt] / p_bt

    Both are one signed formula: each root signed like its ``z``, ``a`` like
    ``z1 + z2``. The tips are those of :func:`tip_diameter`; alpha_wt is from the
    centre distance (:func:`working_pressure_angle`).

    Parameters
    ----------
    z : (int, int) or pair of array_like
        Tooth counts (negative: internal).
    module : float or array_like
        Normal module m_n.
    center_distance : float or array_like
        Working centre distance a, positive.
    shift : (float, float) or pair of array_like
        Profile shift coefficients (x1, x2).
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.
    addendum : float or pair
        Addendum factor h_aP* of each gear's basic rack.
    tip_alteration : float or pair
        Tip alteration coefficients (k1, k2).

    Returns
    -------
    float or numpy.ndarray
        eps_alpha (0 or less: the tips do not reach each other).
    """
    where = "contact_ratio"
    z1, z2 = _pair_teeth(where, z)
    xs = v.pair(where, "shift", shift)
    hs = v.pair(where, "addendum", addendum)
    ks = v.pair(where, "tip_alteration", tip_alteration)
    awt = _rad(working_pressure_angle(z, module, center_distance, pressure_angle, helix_angle))
    a = np.asarray(center_distance, dtype=float) * np.sign(z1 + z2)
    path = -a * np.sin(awt)
    for i, zi in enumerate((z1, z2)):
        ra = np.asarray(tip_diameter(zi, module, xs[i], helix_angle, hs[i], ks[i])) / 2
        rb = np.asarray(base_diameter(zi, module, pressure_angle, helix_angle)) / 2
        bad = np.abs(ra) <= np.abs(rb)
        if bad.any():
            raise ParameterError(
                f"{where}: gear {i + 1}'s tip circle lies inside its base circle (tip "
                f"radius {float(np.max(np.abs(ra))):.6g}, base radius "
                f"{float(np.max(np.abs(rb))):.6g}): no involute flank to mesh"
            )
        path = path + np.sign(zi) * np.sqrt(ra**2 - rb**2)
    return v.result(path / base_pitch(module, pressure_angle, helix_angle))


def overlap_ratio(face_width, module, helix_angle=0.0):
    """Overlap ratio ``eps_beta = b sin|beta| / (pi m_n)``.

    Parameters
    ----------
    face_width : float or array_like
        Face width b, in the unit of ``module``.
    module : float or array_like
        Normal module m_n.
    helix_angle : float or array_like
        Reference helix angle beta, degrees.

    Returns
    -------
    float or numpy.ndarray
        eps_beta (0 for spur gears).
    """
    b = v.positive("overlap_ratio", "face_width", face_width)
    m = v.positive("overlap_ratio", "module", module)
    beta = _rad(v.angle("overlap_ratio", "helix_angle", helix_angle))
    return v.result(b * np.abs(np.sin(beta)) / (np.pi * m))


def undercut_shift(z, pressure_angle=20.0, helix_angle=0.0, addendum=1.0):
    """Smallest profile shift that keeps a rack-generated external gear free of
    undercut, ``x_min = h_aP* - z sin^2 alpha_t / (2 cos beta)`` (so
    ``z_min = 2 h_aP* cos beta / sin^2 alpha_t`` without shift: 17.1 at 20°).

    Parameters
    ----------
    z : int or array_like
        Tooth count (external, > 0).
    pressure_angle, helix_angle : float or array_like
        alpha_n and beta, degrees.
    addendum : float or array_like
        Addendum factor h_aP* of the mating basic rack (the tool cuts to this depth
        with its straight flank).

    Returns
    -------
    float or numpy.ndarray
        x_min (negative: any shift down to it is free of undercut).
    """
    zz = v.teeth("undercut_shift", "z", z, signed=False)
    h = v.bounded("undercut_shift", "addendum", addendum, at_least=0.0)
    at = _rad(transverse_pressure_angle(pressure_angle, helix_angle))
    b = _rad(helix_angle)
    return v.result(h - zz * np.sin(at) ** 2 / (2 * np.cos(b)))


def mesh_frequency(z, speed):
    """Tooth-mesh frequency ``f = |z n| / 60`` of a gear of ``z`` teeth turning at
    ``speed`` rpm (the same for both gears of a pair, ``z1 n1 = z2 n2``).

    Parameters
    ----------
    z : int or array_like
        Tooth count (its sign, and the speed's, do not matter).
    speed : float or array_like
        Shaft speed n in rpm.

    Returns
    -------
    float or numpy.ndarray
        f in Hz.
    """
    zz = v.teeth("mesh_frequency", "z", z)
    n = v.real("mesh_frequency", "speed", speed)
    return v.result(np.abs(zz * n) / 60.0)


def mesh_period(z, speed):
    """Tooth-mesh period ``T = 60 / |z n| = 2 pi / (z Omega)`` s, ``Omega = 2 pi n / 60``
    the shaft's angular speed: the time one tooth takes to advance one pitch.

    Parameters
    ----------
    z : int or array_like
        Tooth count.
    speed : float or array_like
        Shaft speed n in rpm, nonzero.

    Returns
    -------
    float or numpy.ndarray
        T in seconds.
    """
    zz = v.teeth("mesh_period", "z", z)
    n = v.real("mesh_period", "speed", speed)
    if (n == 0).any():
        raise ParameterError("mesh_period: speed must be nonzero (a gear at rest never meshes)")
    return v.result(60.0 / np.abs(zz * n))
