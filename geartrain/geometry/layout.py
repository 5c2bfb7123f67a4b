"""The line of action of a mesh from the gears' centre positions (any layout).

The rule (``../shared/spec/wave2.md`` §3): with the driver's signed speed sigma
(``sense``: +1 counter-clockwise seen from +z, geartrain's positive rotation), the
pitch point P on the line of centres, the pitch-line velocity direction of the driver
``t = sigma z x (P - O_driver) / |P - O_driver|`` and ``s`` the unit vector from P
towards the driven gear's centre (away from it when the driven gear is the internal
one; so ``s = e`` for an external pair and ``s = -e`` for an internal one, ``e`` the
unit vector from the driver's centre to the driven gear's),

    n = cos(alpha_wt) t + sin(alpha_wt) s

is the direction in which the driver pushes the driven gear, along the common tangent
of the base circles that the loaded flanks touch. The moment arms
``[(P - O_i) x n]_z`` are ``+-r_bi``. Reversing the drive (``sense=-1``) moves the
contact to the other flank: the other tangent.

geartrain's mesh kinds fix the signs of their rotation terms (``+r_a theta_a +
r_b theta_b`` for ``mesh``, ``+r_ring theta_ring - r_planet theta_planet`` for
``internal_mesh``): their ``angle`` field is that of ``sigma n`` (``mesh_angle``),
which is ``n`` for a counter-clockwise driver and ``-n`` (the same line, the same
energy) for a clockwise one. ``docs/theory.md`` (*Gear geometry*) derives it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from geartrain.errors import ParameterError
from geartrain.geometry import validate as v

__all__ = ["LineOfAction", "line_of_action"]

_WHERE = "line_of_action"


@dataclass(frozen=True)
class LineOfAction:
    """A mesh's line of action (:func:`line_of_action`); arrays broadcast over the
    inputs' leading dimensions.

    Attributes
    ----------
    n : numpy.ndarray
        Unit vector(s) ``(..., 2)``: the direction of the driver's push on the driven
        gear.
    angle : float or numpy.ndarray
        Angle of ``n``, degrees in [0, 360): ``n = (cos angle, sin angle)``.
    mesh_angle : float or numpy.ndarray
        The ``angle`` field of geartrain's ``mesh`` (driver to driven) or
        ``internal_mesh`` (ring to planet) for this flank: the angle of ``sense * n``.
    arms : (float, float)
        Signed moment arms ``[(P - O_driver) x n]_z`` and ``[(P - O_driven) x n]_z``
        (magnitudes: the base radii).
    pitch_point : numpy.ndarray
        P, ``(..., 2)``.
    alpha_wt : float or numpy.ndarray
        Working transverse pressure angle, degrees.
    """

    n: np.ndarray
    angle: float | np.ndarray
    mesh_angle: float | np.ndarray
    arms: tuple
    pitch_point: np.ndarray
    alpha_wt: float | np.ndarray


def _centre(field, value):
    c = v.real(_WHERE, field, value)
    if c.ndim == 0 or c.shape[-1] != 2:
        raise ParameterError(f"{_WHERE}: {field} must be a point [x, y] (or an array of them)")
    return c


def _deg(vec):
    return np.degrees(np.arctan2(vec[..., 1], vec[..., 0])) % 360.0


def line_of_action(
    driver_centre,
    driven_centre,
    r_b_driver,
    r_b_driven,
    alpha_wt=None,
    sense=+1,
    internal=False,
) -> LineOfAction:
    """The line of action and moment arms of a mesh from its gears' centres.

    Parameters
    ----------
    driver_centre, driven_centre : array_like
        Centre positions ``[x, y]`` (or arrays ``(..., 2)`` of them).
    r_b_driver, r_b_driven : float or array_like
        Base radii (positive; of an internal pair, the ring's is the larger).
    alpha_wt : float or array_like, optional
        Working transverse pressure angle, degrees. Default: from the centre distance,
        ``cos alpha_wt = (r_b1 + r_b2) / a`` (internal: ``(r_b,ring - r_b,pinion) / a``);
        if given, it must agree with the centres (relative 1e-6).
    sense : {+1, -1}
        The driver's direction of rotation: +1 counter-clockwise seen from +z
        (geartrain's positive rotation), -1 clockwise.
    internal : bool
        An internal pair: one gear (the one with the larger base radius) is an
        internal-toothed ring with the other inside it.

    Returns
    -------
    LineOfAction

    Raises
    ------
    ParameterError
        Coincident centres, a ``sense`` other than +-1, a centre distance the base
        circles cannot span, or an ``alpha_wt`` that disagrees with the centres.
    """
    o1 = _centre("driver_centre", driver_centre)
    o2 = _centre("driven_centre", driven_centre)
    r1 = v.positive(_WHERE, "r_b_driver", r_b_driver)
    r2 = v.positive(_WHERE, "r_b_driven", r_b_driven)
    if sense not in (1, -1) or isinstance(sense, bool):
        raise ParameterError(f"{_WHERE}: sense must be +1 or -1, got {sense!r}")
    d = o2 - o1
    a = np.hypot(d[..., 0], d[..., 1])
    if (a <= 0).any():
        raise ParameterError(f"{_WHERE}: driver_centre and driven_centre coincide")
    e = d / a[..., None]
    if internal:
        if (r1 == r2).any():
            raise ParameterError(f"{_WHERE}: an internal pair needs a ring larger than its pinion")
        span = np.abs(r1 - r2)
    else:
        span = r1 + r2
    cos_a = span / a
    if (cos_a >= 1).any():
        need = "r_b,ring - r_b,pinion" if internal else "r_b1 + r_b2"
        raise ParameterError(
            f"{_WHERE}: the centres are {float(np.min(a)):.6g} apart: the base circles "
            f"need {float(np.max(span)):.6g} ({need}); these gears cannot mesh there"
        )
    if alpha_wt is None:
        alpha = np.arccos(cos_a)
    else:
        alpha = np.radians(v.bounded(_WHERE, "alpha_wt", alpha_wt, above=0.0, below=90.0))
        a_given = span / np.cos(alpha)
        if not np.allclose(a_given, a, rtol=1e-6, atol=0.0):
            raise ParameterError(
                f"{_WHERE}: alpha_wt disagrees with the centres: with these base radii it "
                f"needs a centre distance {float(np.max(a_given)):.9g}, the centres are "
                f"{float(np.max(a)):.9g} apart"
            )
    r_w1 = r1 / np.cos(alpha)
    if internal:
        ring_drives = r1 > r2
        # P lies beyond the pinion's centre, seen from the ring's
        u = np.where(ring_drives[..., None], e, -e)
        s = -e  # towards a driven pinion's centre, or away from a driven ring's
    else:
        u = e
        s = e
    p = o1 + r_w1[..., None] * u
    t = sense * np.stack([-u[..., 1], u[..., 0]], axis=-1)  # z x u
    ca, sa = np.cos(alpha)[..., None], np.sin(alpha)[..., None]
    n = ca * t + sa * s

    def arm(o):
        r = p - o
        return v.result(r[..., 0] * n[..., 1] - r[..., 1] * n[..., 0])

    return LineOfAction(
        n=n,
        angle=v.result(_deg(n)),
        mesh_angle=v.result(_deg(sense * n)),
        arms=(arm(o1), arm(o2)),
        pitch_point=p,
        alpha_wt=v.result(np.degrees(alpha)),
    )
