"""Rolling-bearing stiffness from geometry: Hertzian contacts summed over the elements.

Each rolling element ``j`` (at angle ``psi_j`` from ``+x`` toward ``+y``, contact angle
``alpha``, pitch radius ``R``; a roller cut into slices at axial offsets ``s``) carries
``Q_j = K_n max(delta_j, 0)^n`` (``n = 3/2`` ball, point contact; ``10/9`` roller,
line contact), where ``delta_j`` is the approach of the inner ring to the outer one
projected on the contact normal ``e_j = (cos a cos psi, cos a sin psi, sin a)``, less
the clearance ``c`` (negative: an interference preload)::

    delta_j = b_j . q - c,
    b_j = (e_j, (r_j x e_j)_x, (r_j x e_j)_y),  r_j = (R cos psi, R sin psi, s)

over the inner ring's displacement relative to the outer ``q = (x, y, z, theta_x,
theta_y)`` (:data:`COORDS`; the twist carries nothing). The ring load it balances is
``F(q) = sum_j Q_j b_j`` and the stiffness is the Jacobian at the mean load (Lim & Singh
1990, JSV 139:179, with the contact angle held at its unloaded value, a small
displacement linearisation of their geometry; Harris & Kotzalas 2007, ch. 7):

    K = dF/dq = sum_j n K_n delta_j^(n - 1) b_j b_j^T      (loaded elements only)

The mean displacement is solved from ``F(q) = load`` by Newton's method over the
coordinates the bearing can carry (a radial ball bearing at ``alpha = 0`` carries no
axial load here) and those not held (``fixed``). A thrust bearing is the same sum at
``alpha = 90`` degrees.

**Contact constants** (:func:`palmgren_ball_constant`, :func:`palmgren_roller_constant`):
Palmgren's steel-on-steel approaches, as Harris & Kotzalas give them, the ball between
both races ``delta = 4.36e-4 Q^(2/3) / D^(1/3)`` and a roller on one race ``delta =
3.84e-5 Q^0.9 / l^0.8`` (mm, N; both races: twice). Friswell et al. (2010, pp.
182-185) give closed forms for the radial stiffness (:func:`radial_closed_form`);
``docs/three_d.md`` (*Beam shafts*) compares them with the sums here.

Pure numpy; angles in degrees, any one coherent unit system (the Palmgren constants
and the closed forms are SI, as stated on each).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from geartrain.errors import ParameterError

#: The coordinates of a bearing's stiffness matrix, in order.
COORDS = ("x", "y", "z", "theta_x", "theta_y")
#: Load-deflection exponents: point (ball) and line (roller) contact.
BALL, ROLLER = 1.5, 10.0 / 9.0


@dataclass(frozen=True)
class BearingStiffness:
    """A rolling bearing at its mean load.

    Attributes
    ----------
    K : ndarray
        ``(5, 5)`` stiffness on :data:`COORDS` (symmetric).
    q : ndarray
        ``(5,)`` mean displacement of the inner ring relative to the outer.
    force : ndarray
        ``(5,)`` load the bearing carries at ``q`` (equals the load asked for on the
        coordinates solved for).
    element_loads : ndarray
        Contact load of each element (of each slice, summed per element).
    deflections : ndarray
        ``delta_j`` per element (the largest over its slices).
    """

    K: np.ndarray
    q: np.ndarray
    force: np.ndarray
    element_loads: np.ndarray
    deflections: np.ndarray

    def as_6x6(self) -> np.ndarray:
        """The stiffness padded to ``x, y, z, theta_x, theta_y, theta`` (no twist).

        Returns
        -------
        ndarray
            ``(6, 6)``.
        """
        out = np.zeros((6, 6))
        out[:5, :5] = self.K
        return out


def _directions(elements, pitch_radius, contact_angle, slices, length, phase):
    """``(psi, b)``: element angles and the ``(elements * slices, 5)`` rows ``b``."""
    psi = np.radians(phase) + 2 * np.pi * np.arange(elements) / elements
    s = (np.arange(slices) + 0.5) / slices * length - length / 2 if slices > 1 else np.zeros(1)
    a = math.radians(contact_angle)
    ca, sa = math.cos(a), math.sin(a)
    cp, sp_ = np.repeat(np.cos(psi), len(s)), np.repeat(np.sin(psi), len(s))
    ss = np.tile(s, elements)
    r = pitch_radius
    b = np.stack(
        [
            ca * cp,
            ca * sp_,
            np.full_like(cp, sa),
            r * sa * sp_ - ss * ca * sp_,
            ss * ca * cp - r * sa * cp,
        ],
        axis=1,
    )
    # clean the rounding of cos(90 deg) and the like, so that a thrust bearing carries
    # exactly nothing radially and a radial one nothing axially
    b[np.abs(b) < 1e-15 * max(1.0, r, abs(length))] = 0.0
    return psi, b


#: Approaches below this share of the largest count as no contact: at the edge of the
#: loaded zone an element at zero approach is touched by rounding (1e-22 m), and the
#: tangent ``n K delta^(n - 1)`` (not Lipschitz at 0; ``delta^0.11`` for a roller) would
#: give it a stiffness it does not have.
EDGE = 1e-9


def _aligned(where, b, w, free, load, contact_angle, fixed):
    """The coordinates to solve for, with the tilts held where the contacts cannot take
    them on their own.

    The contact lines of an angular-contact bearing (``0 < alpha < 90``) all pass
    through one point of the axis, its pressure centre ``P = (0, 0, -R tan alpha)``: a
    rotation about an axis through ``P`` strains no element, so the tilts are not
    determined and a moment about the bearing's centre other than ``P x F`` cannot be
    carried. Then the rings are held aligned (``theta_x``, ``theta_y`` at ``mean``), as in
    Harris's analysis of a bearing under combined radial and axial load; the moment the
    bearing carries is in ``force``. A moment given must be that one, or zero (read as
    not given). And as every element pushes the rings apart along ``+z sin alpha``, a
    radial load ``F_r`` needs ``F_z >= F_r tan alpha`` unless ``z`` is held.
    """
    cols = np.flatnonzero(free)
    B = b[:, cols] * w[cols]
    sv = np.linalg.svd(B, compute_uv=False) if len(cols) else np.zeros(0)
    if len(cols) == 0 or sv.min() > 1e-9 * sv.max():
        return free
    tilts = [3, 4]
    held = free.copy()
    held[tilts] = False
    keep = np.flatnonzero(held)
    sv2 = np.linalg.svd(b[:, keep] * w[keep], compute_uv=False)
    if sv2.min() <= 1e-9 * sv2.max():  # pragma: no cover - no built-in geometry does this
        raise ParameterError(f"{where}: the elements leave a displacement unstrained")
    # the moment about the centre the contacts carry for the force F: P x F
    a = math.radians(contact_angle)
    force = load[:3]
    if any(load[i] != 0 for i in tilts if free[i]):
        # the moment must be P x F, or no equilibrium exists (P from a row: b_theta = P x e)
        zp = -b[0, 3] / b[0, 1] if b[0, 1] != 0 else -b[1, 3] / b[1, 1]
        implied = np.array([-zp * force[1], zp * force[0]])
        scale = max(np.abs(force).max() * abs(zp), 1e-300)
        if np.abs(load[3:] - implied).max() > 1e-9 * scale:
            raise ParameterError(
                f"{where}: an angular-contact bearing (contact angle {contact_angle:g} "
                f"degrees) carries a moment about its centre only as P x F, its contact "
                f"lines meeting the axis at z = {zp:.6g}: for this force (Mx, My) = "
                f"({implied[0]:.6g}, {implied[1]:.6g}), not ({load[3]:g}, {load[4]:g}); "
                "give zero moments (the rings held aligned), or pair it with another "
                "bearing in one matrix"
            )
    if "z" not in fixed and free[2]:
        radial = math.hypot(force[0], force[1])
        need = radial * math.tan(a)
        if radial > 0 and force[2] * math.copysign(1.0, math.sin(a)) < need * (1 - 1e-12):
            raise ParameterError(
                f"{where}: an angular-contact bearing (contact angle {contact_angle:g} "
                f"degrees) pushes its rings apart axially: under a radial load of "
                f"{radial:g} it needs an axial load F_z >= F_r tan(alpha) = {need:.6g} "
                f'along the contact angle\'s sense, got {force[2]:g} (or hold z: fixed = ["z"])'
            )
    return held


def _sum(q, b, kn, n, clearance):
    delta = b @ q - clearance
    on = delta > EDGE * delta.max()
    d = np.where(on, delta, 0.0)
    load = kn * d**n
    force = b.T @ load
    tangent = np.where(on, n * kn * d ** (n - 1), 0.0)
    return force, (b * tangent[:, None]).T @ b, load, delta


def rolling_stiffness(
    elements,
    contact_constant,
    exponent,
    pitch_radius,
    load=(0.0, 0.0, 0.0, 0.0, 0.0),
    *,
    contact_angle=0.0,
    clearance=0.0,
    roller_length=0.0,
    slices=1,
    phase=0.0,
    fixed=(),
    mean=None,
    tol=1e-10,
    max_iter=100,
) -> BearingStiffness:
    """Stiffness of a rolling bearing at its mean load, from its elements' contacts.

    Parameters
    ----------
    elements : int
        Number of rolling elements, evenly spaced.
    contact_constant : float
        ``K_n`` of one element (both races), ``Q = K_n delta^n``; a sliced roller
        shares it equally among its slices.
    exponent : float
        ``n``: :data:`BALL` (3/2) or :data:`ROLLER` (10/9).
    pitch_radius : float
        Radius of the element centres (half the pitch diameter).
    load : sequence of 5 float
        ``(F_x, F_y, F_z, M_x, M_y)`` the bearing carries (on the inner ring).
    contact_angle : float
        Degrees; 0 radial, 90 thrust.
    clearance : float
        Along the contact normal (radial clearance of a radial bearing); negative for
        an interference preload.
    roller_length : float
        Effective roller length, over which ``slices`` slices spread (tilt stiffness of
        a line contact); 0 for balls.
    slices : int
        Slices per roller (1 for balls).
    phase : float
        Angle of the first element from ``+x``, degrees.
    fixed : sequence of str
        Coordinates held at ``mean`` (not solved), e.g. ``("z", "theta_x", "theta_y")``
        for a bearing axially located by its partner.
    mean : sequence of 5 float, optional
        Starting (and, for ``fixed`` coordinates, held) displacement.
    tol : float
        Newton's stopping rule: residual below ``tol`` times the load's size.
    max_iter : int

    Returns
    -------
    BearingStiffness

    Raises
    ------
    ParameterError
        For a bad count, constant, exponent or radius; a load on a coordinate the
        bearing cannot carry (naming it); for an angular-contact bearing, a moment
        other than the one its force implies or an axial load below ``F_r tan alpha``
        (:func:`_aligned`: its tilts are held, the rings aligned); no convergence.
    """
    where = "rolling bearing"
    if isinstance(elements, bool) or int(elements) != elements or elements < 3:
        raise ParameterError(f"{where}: elements must be a whole number >= 3, got {elements!r}")
    for name, v in (
        ("contact_constant", contact_constant),
        ("pitch_radius", pitch_radius),
        ("exponent", exponent),
    ):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ParameterError(f"{where}: {name} must be a positive finite number, got {v!r}")
    if not exponent >= 1:
        raise ParameterError(f"{where}: exponent must be >= 1 (Hertz: 3/2 or 10/9)")
    load = np.asarray(load, dtype=float)
    if load.shape != (5,) or not np.isfinite(load).all():
        raise ParameterError(f"{where}: load must be 5 finite numbers (Fx, Fy, Fz, Mx, My)")
    bad = [f for f in fixed if f not in COORDS]
    if bad:
        raise ParameterError(f"{where}: fixed: unknown coordinate {bad[0]!r} (of {COORDS})")
    slices = int(slices)
    psi, b = _directions(int(elements), pitch_radius, contact_angle, slices, roller_length, phase)
    kn = contact_constant / slices
    free = np.array([c not in fixed and np.abs(b[:, i]).max() > 0 for i, c in enumerate(COORDS)])
    for i, c in enumerate(COORDS):
        if load[i] != 0 and not free[i] and c not in fixed:
            raise ParameterError(
                f"{where}: a load on {c} ({load[i]:g}) that a contact angle of "
                f"{contact_angle:g} degrees cannot carry"
            )
    q = np.zeros(5) if mean is None else np.asarray(mean, dtype=float).copy()
    # scale: moments by the pitch radius, so the residual weighs forces and moments alike
    w = np.array([1, 1, 1, 1 / pitch_radius, 1 / pitch_radius])
    free = _aligned(where, b, w, free, load, contact_angle, fixed)
    size = max(np.abs(load * w).max(), 1e-300)
    if not np.any(load[free]) and np.all(b @ q - clearance <= 0):
        # no load and no preload: no element touches, the tangent stiffness is zero
        force, k, loads, delta = _sum(q, b, kn, exponent, clearance)
        return _result(k, q, force, loads, delta, elements, slices)
    if np.all(b @ q - clearance <= 0):
        # a first guess: along the load, far enough that the element best placed to
        # carry it takes the approach one element alone would need
        direction = np.where(free, load * w, 0.0)
        dhat = direction * w / np.linalg.norm(direction * w)  # a displacement (theta by R)
        reach = (b @ dhat).max()
        if not reach > 0:
            raise ParameterError(f"{where}: no element can carry the load {tuple(load)}")
        step = (np.linalg.norm(direction) / (kn * slices)) ** (1 / exponent)
        q = q + dhat * (max(clearance, 0.0) + step) / reach

    # Equilibrium minimises the convex potential Pi(q) = sum K_n/(n+1) delta_+^(n+1)
    # - load . q (its gradient is F(q) - load): Newton steps with a backtracking line
    # search on Pi always descend, however many elements engage or leave on the way.
    def potential(x):
        d = np.clip(b @ x - clearance, 0.0, None)
        return kn * (d ** (exponent + 1)).sum() / (exponent + 1) - load[free] @ x[free]

    for _ in range(max_iter):
        force, k, loads, delta = _sum(q, b, kn, exponent, clearance)
        r = (force - load)[free]
        # the residual against the load, or the contact loads (a preload with no load)
        if np.abs(r * w[free]).max() <= tol * max(size, loads.sum()):
            return _result(k, q, force, loads, delta, elements, slices)
        # in scaled coordinates u = q / w (rotations times R), forces F w (M / R)
        kk = k[np.ix_(free, free)] * np.outer(w[free], w[free])
        ridge = 1e-12 * max(np.trace(kk), 1e-300) * np.eye(len(kk))
        dq = -w[free] * np.linalg.solve(kk + ridge, r * w[free])
        p0, slope, t = potential(q), r @ dq, 1.0
        for _ in range(60):
            trial = q.copy()
            trial[free] += t * dq
            # descent of Pi, or (near the root, where Pi's changes are rounding) of the
            # residual itself
            if (
                potential(trial) <= p0 + 1e-4 * t * slope
                or np.abs((_sum(trial, b, kn, exponent, clearance)[0] - load)[free] * w[free]).max()
                < (1 - 1e-4 * t) * np.abs(r * w[free]).max()
            ):
                break
            t /= 2
        q = trial
    raise ParameterError(
        f"{where}: the mean load found no equilibrium in {max_iter} steps "
        "(is the load within what the elements can carry?)"
    )


def ball_bearing(
    balls,
    ball_diameter,
    pitch_diameter,
    load,
    *,
    contact_angle=0.0,
    clearance=0.0,
    contact_constant=None,
    phase=0.0,
    fixed=(),
) -> BearingStiffness:
    """A ball bearing (point contact, ``n = 3/2``) at its mean load.

    Parameters
    ----------
    balls : int
    ball_diameter, pitch_diameter : float
        Metres when ``contact_constant`` is left to Palmgren's (SI); else any unit.
    load : sequence of 5 float
        ``(F_x, F_y, F_z, M_x, M_y)``.
    contact_angle : float
        Degrees (0: deep groove; 90: a thrust ball bearing, :func:`thrust_ball_bearing`).
    clearance : float
        Along the contact normal; negative: interference preload.
    contact_constant : float, optional
        ``K_n``; default :func:`palmgren_ball_constant` of the ball diameter.
    phase : float
        Angle of the first ball from ``+x``, degrees.
    fixed : sequence of str
        Coordinates held (see :func:`rolling_stiffness`).

    Returns
    -------
    BearingStiffness
    """
    kn = palmgren_ball_constant(ball_diameter) if contact_constant is None else contact_constant
    return rolling_stiffness(
        balls,
        kn,
        BALL,
        pitch_diameter / 2,
        load,
        contact_angle=contact_angle,
        clearance=clearance,
        phase=phase,
        fixed=fixed,
    )


def cylindrical_roller_bearing(
    rollers,
    roller_length,
    pitch_diameter,
    load,
    *,
    clearance=0.0,
    contact_constant=None,
    slices=8,
    phase=0.0,
    fixed=(),
) -> BearingStiffness:
    """A cylindrical roller bearing (line contact, ``n = 10/9``) at its mean load; the
    rollers are cut into ``slices`` along their length, which gives the tilt stiffness.
    It carries no axial load (no flanges modelled): hold ``z`` or leave ``F_z = 0``.

    Parameters
    ----------
    rollers : int
    roller_length, pitch_diameter : float
        Metres when ``contact_constant`` is left to Palmgren's (SI).
    load : sequence of 5 float
        ``(F_x, F_y, 0, M_x, M_y)``.
    clearance : float
        Radial; negative: interference preload.
    contact_constant : float, optional
        ``K_n`` of a whole roller; default :func:`palmgren_roller_constant`.
    slices : int
    phase : float
        Degrees.
    fixed : sequence of str

    Returns
    -------
    BearingStiffness
    """
    kn = palmgren_roller_constant(roller_length) if contact_constant is None else contact_constant
    return rolling_stiffness(
        rollers,
        kn,
        ROLLER,
        pitch_diameter / 2,
        load,
        clearance=clearance,
        roller_length=roller_length,
        slices=slices,
        phase=phase,
        fixed=fixed,
    )


def thrust_ball_bearing(
    balls, ball_diameter, pitch_diameter, load, *, contact_constant=None, phase=0.0
) -> BearingStiffness:
    """A thrust ball bearing (contact angle 90 degrees): axial and tilt stiffness under
    an axial load (or preload) ``load = (0, 0, F_z, M_x, M_y)``; nothing radially.

    Parameters
    ----------
    balls : int
    ball_diameter, pitch_diameter : float
    load : sequence of 5 float
    contact_constant : float, optional
        Default :func:`palmgren_ball_constant`.
    phase : float
        Degrees.

    Returns
    -------
    BearingStiffness
    """
    return ball_bearing(
        balls,
        ball_diameter,
        pitch_diameter,
        load,
        contact_angle=90.0,
        contact_constant=contact_constant,
        phase=phase,
    )


def _result(k, q, force, loads, delta, elements, slices):
    per = loads.reshape(int(elements), slices).sum(axis=1)
    dmax = delta.reshape(int(elements), slices).max(axis=1)
    return BearingStiffness((k + k.T) / 2, q, force, per, dmax)


def palmgren_ball_constant(ball_diameter):
    """``K_n`` (N/m^1.5) of a steel ball between two steel races, from Palmgren's
    ``delta = 4.36e-4 Q^(2/3) / D^(1/3)`` (mm, N; Harris & Kotzalas).

    Parameters
    ----------
    ball_diameter : float
        Metres.

    Returns
    -------
    float
    """
    d_mm = ball_diameter * 1e3
    return math.sqrt(d_mm) / 4.36e-4**1.5 * 1e3**1.5


def palmgren_roller_constant(roller_length):
    """``K_n`` (N/m^(10/9)) of a steel roller between two steel races, from Palmgren's
    ``delta = 3.84e-5 Q^0.9 / l^0.8`` for one race (mm, N; Harris & Kotzalas), twice.

    Parameters
    ----------
    roller_length : float
        Effective length, metres.

    Returns
    -------
    float
    """
    l_mm = roller_length * 1e3
    return (l_mm**0.8 / (2 * 3.84e-5)) ** (1 / 0.9) * 1e3 ** (1 / 0.9)


def stribeck_number(exponent):
    """``Z / sum_j cos^(n+1) psi_j`` for many elements: ``2 pi`` over the integral of
    ``cos^(n+1)`` across the loaded half (4.37 for balls: Stribeck's number).

    Parameters
    ----------
    exponent : float
        ``n``.

    Returns
    -------
    float
    """
    p = exponent + 1
    integral = math.sqrt(math.pi) * math.gamma((p + 1) / 2) / math.gamma(p / 2 + 1)
    return 2 * math.pi / integral


def radial_closed_form(kind, count, size, radial_load, contact_angle=0.0):
    """Friswell et al. (2010, pp. 182-185) closed forms for a radial bearing (SI).

    Parameters
    ----------
    kind : {"ball", "roller"}
    count : int
        Balls or rollers.
    size : float
        Ball diameter or roller length, m.
    radial_load : float
        N.
    contact_angle : float
        Degrees.

    Returns
    -------
    tuple of float
        ``(k_yy, k_xx)`` N/m along and across the load: ``k_yy = 13e6 n^(2/3)
        d^(1/3) F^(1/3) cos^(5/3) a`` (balls) or ``1e9 n^0.9 l^0.8 F^0.1 cos^1.9 a``
        (rollers), and ``k_xx`` from the book's ratios (0.46, 0.64, 0.73 for 8, 12, 16
        balls; 0.49, 0.66, 0.74 rollers), for those counts only.
    """
    a = math.radians(contact_angle)
    if kind == "ball":
        kyy = 13e6 * count ** (2 / 3) * size ** (1 / 3) * radial_load ** (1 / 3)
        kyy *= math.cos(a) ** (5 / 3)
        ratio = {8: 0.46, 12: 0.64, 16: 0.73}
    elif kind == "roller":
        kyy = 1e9 * count**0.9 * size**0.8 * radial_load**0.1 * math.cos(a) ** 1.9
        ratio = {8: 0.49, 12: 0.66, 16: 0.74}
    else:
        raise ParameterError(f"radial_closed_form: kind {kind!r}: expected 'ball' or 'roller'")
    if count not in ratio:
        raise ParameterError(
            f"radial_closed_form: the book gives k_xx/k_yy for "
            f"{sorted(ratio)} elements only, got {count!r}"
        )
    return kyy, ratio[count] * kyy


#: The rolling bearings a ``geometry`` table names (``type``), their function and keys
#: (the function's own keywords; ``load`` and the sizes in SI, angles in degrees; the
#: bearing kind converts them: ``geartrain.components.bearing.GEOMETRY_DIMS``).
TYPES = {
    "ball": (
        "balls",
        ("balls", "ball_diameter", "pitch_diameter"),
        ("load", "contact_angle", "clearance", "contact_constant", "phase", "fixed"),
    ),
    "roller": (
        "rollers",
        ("rollers", "roller_length", "pitch_diameter"),
        ("load", "clearance", "contact_constant", "slices", "phase", "fixed"),
    ),
    "thrust_ball": (
        "balls",
        ("balls", "ball_diameter", "pitch_diameter"),
        ("load", "contact_constant", "phase"),
    ),
}
def from_table(where: str, spec) -> BearingStiffness:
    """A rolling bearing from a train file's ``geometry`` table (in SI).

    Parameters
    ----------
    where : str
        The component and key, for messages (``"bearing 'b0': geometry"``).
    spec : mapping
        ``type`` (``"ball"``, ``"roller"``, ``"thrust_ball"``) and the keywords of
        :func:`ball_bearing`, :func:`cylindrical_roller_bearing` or
        :func:`thrust_ball_bearing` (``load`` a list of 5 numbers; default no load).

    Returns
    -------
    BearingStiffness

    Raises
    ------
    ParameterError
        Naming ``where`` and the key: an unknown type or key, a missing or bad value,
        a load the bearing cannot carry.
    """
    if not isinstance(spec, dict):
        raise ParameterError(f"{where}: must be a table {{ type = 'ball', ... }}, got {spec!r:.60}")
    kind = spec.get("type")
    if kind not in TYPES:
        raise ParameterError(
            f"{where}: type must be one of {', '.join(map(repr, TYPES))}, got {kind!r}"
        )
    _, required, optional = TYPES[kind]
    extra = sorted(set(spec) - {"type", *required, *optional})
    if extra:
        raise ParameterError(
            f"{where}: unknown key {extra[0]!r} for type {kind!r} (expected "
            f"{', '.join(required + optional)})"
        )
    missing = [k for k in required if k not in spec]
    if missing:
        raise ParameterError(f"{where}: {missing[0]} is required for type {kind!r}")
    args = {}
    for key in required + optional:
        if key not in spec:
            continue
        v = spec[key]
        if key == "fixed":
            if not isinstance(v, (list, tuple)) or not all(isinstance(c, str) for c in v):
                raise ParameterError(f"{where}: fixed must be a list of coordinates {COORDS}")
            args[key] = tuple(v)
            continue
        if key == "load":
            ok = isinstance(v, (list, tuple)) and len(v) == 5
            if not ok or not all(_real(x) for x in v):
                raise ParameterError(
                    f"{where}: load must be 5 numbers [Fx, Fy, Fz, Mx, My], got {v!r:.80}"
                )
            args[key] = tuple(float(x) for x in v)
            continue
        if not _real(v) or not math.isfinite(v):
            raise ParameterError(f"{where}: {key} must be a finite number, got {v!r:.60}")
        if key in ("balls", "rollers", "slices") and int(v) != v:
            raise ParameterError(f"{where}: {key} must be a whole number, got {v!r}")
        args[key] = int(v) if key in ("balls", "rollers", "slices") else float(v)
    if "load" not in args:
        args["load"] = (0.0,) * 5
    count = args.pop(required[0])
    size, pitch = args.pop(required[1]), args.pop(required[2])
    for key, v in ((required[1], size), ("pitch_diameter", pitch)):
        if not v > 0:
            raise ParameterError(f"{where}: {key} must be > 0, got {v!r}")
    make = {"ball": ball_bearing, "roller": cylindrical_roller_bearing,
            "thrust_ball": thrust_ball_bearing}[kind]  # fmt: skip
    load = args.pop("load")
    try:
        return make(count, size, pitch, load, **args)
    except ParameterError as err:
        raise ParameterError(f"{where}: {err}") from None


def _real(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)
