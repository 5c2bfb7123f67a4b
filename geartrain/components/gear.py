"""Gear body: a rigid disk translating in x, y and turning in theta.

Its base radius is not an energy parameter of the disk itself: the meshes it takes
part in read it (see :mod:`geartrain.components.mesh`). Its number of teeth (optional,
0: not given) enters no energy either: kinematics takes the speed ratio of a mesh
between two gears with teeth from them, exactly, rather than from the rounded base
radii (:mod:`geartrain.numeric.kinematics`), and gives the mesh frequency.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from geartrain.components.base import BODY_3D, Design, Field, FileForm, Kind, Param, Table
from geartrain.errors import ParameterError
from geartrain.quantities.flank import FLANK_DIMS, check_flank
from geartrain.quantities.order_tables import RUNOUT as RUNOUT_KEY
from geartrain.quantities.order_tables import TORQUE_ORDERS as TORQUE_ORDERS_KEY
from geartrain.quantities.order_tables import parse_runout, parse_torque_orders
from geartrain.quantities.validation import check_number

#: A body's mass; 0 is a massless translation (a pinion on a rigid bearing, whose mass
#: nothing uses, or one that follows its bearings statically).
MASS_FIELD = Field(
    "mass",
    rule="massless",
    dim="mass",
    symbol=("m", "m"),
    doc="mass (0: massless, where its bearings or rigid connections carry it)",
)

#: A body's polar inertia; 0 is a massless rotation, which rigid connections or static
#: condensation remove (:mod:`geartrain.numeric.constraints`).
INERTIA_FIELD = Field(
    "inertia",
    rule="massless",
    dim="moment of inertia",
    symbol=("J", "J"),
    doc="polar mass moment of inertia (0: massless, where rigid connections or its "
    "stiffnesses carry its rotation)",
)


#: Teeth: a count, optional (0: not given, and then not written to a train file).
TEETH_FIELD = Field(
    "teeth",
    0,
    "nonnegative",
    "count",
    hide_zero=True,
    doc="number of teeth (0: not given); kinematics takes speed ratios from it",
    integer=True,
    given_min=5,
)


#: A body's diametral inertia, about an axis through its centre normal to its own
#: (read in 3-D trains only: the tilts theta_x, theta_y); 0 is massless tilting.
DIAMETRAL_FIELD = Field(
    "diametral_inertia",
    0.0,
    "massless",
    "moment of inertia",
    ("I_d", "I_{d,%s}"),
    True,
    "diametral mass moment of inertia (3-D trains: tilting; 0: massless)",
)

#: A body's static unbalance ``m e`` (mass times its distance from the axis), the
#: source of a force ``m e Omega^2`` turning with the body (the run-up's once-per-rev
#: shaft order, :func:`geartrain.analysis.orders.unbalance_force`); enters no energy.
UNBALANCE_FIELD = Field(
    "unbalance",
    0.0,
    "nonnegative",
    "mass*length",
    hide_zero=True,
    doc="static unbalance m e (mass times eccentricity, e.g. '5 g mm'; 0: none): a "
    "force m e Omega^2 turning with the body",
)

#: Where the unbalance lies at t = 0: its angle from +x towards +y (degrees).
UNBALANCE_PHASE_FIELD = Field(
    "unbalance_phase",
    0.0,
    "any",
    "angle (degrees)",
    hide_zero=True,
    doc="angle of the unbalance at t = 0, degrees from +x towards +y (counter-clockwise "
    "seen from +z)",
)


def _energies(s):
    """A rigid disk's kinetic energy in 3-D (translation along x, y, z, turning about
    its axis, tilting about x and y), and the work of a torque on its rotation; the
    planar model reads z, theta_x, theta_y as zero."""
    m, J, I_d = s.p["m"], s.p["J"], s.p["I_d"]
    v = s.v
    T = (
        m * (v["x"] ** 2 + v["y"] ** 2 + v["z"] ** 2) / 2
        + J * v["theta"] ** 2 / 2
        + I_d * (v["theta_x"] ** 2 + v["theta_y"] ** 2) / 2
    )
    return T, 0, 0, s.u["torque"] * s.q["theta"]


def _spin(s):
    """A rigid axisymmetric body spinning at ``Omega`` about z: the angular velocity
    about its axis is ``Omega + theta' + theta_x' theta_y`` to second order (the tilt
    ``Rx(theta_x) Ry(theta_y)``, as :func:`geartrain.components.beam.slice_quadratic`
    derives), so ``T`` holds ``Omega J theta_x' theta_y``: per unit ``Omega``, this."""
    return s.p["J"] * s.v["theta_x"] * s.q["theta_y"]


#: A gear lies inside its tip circle, at most ~1.5 r_b (a 6-tooth pinion): no gear has
#: more inertia than a thin ring there. And a disk of that mass and radius has m r_b^2 / 2:
#: one with a thousandth of that is a unit slip (mm for m, g for kg), not a gear.
RING_FACTOR = 1.5**2
DISK_FLOOR = 1e-3


def _plausible_of(ring: bool):
    def plausible(f) -> list[str]:
        """Inertia impossible for the mass and radius: ``J = int r^2 dm <= m r_max^2``
        for a body whose mass lies within ``r_max`` of its axis (equality: all of it
        at ``r_max``). ``r_max`` is a gear's tip radius when design data give it, a
        ring's rim radius (``outer_diameter``) when given, else 1.5 r_b; an inertia
        below a thousandth of a disk's is a unit slip."""
        m, J, r = f["mass"], f["inertia"], f["base_radius"]
        if J == 0 or m == 0:  # a massless pinion: deliberate
            return []
        # in logs: m r^2 of extreme values underflows or overflows
        ratio = math.exp(min(700.0, max(-700.0, math.log(J) - math.log(m) - 2 * math.log(r))))
        what = f"inertia {J:g} is {ratio:.3g} m r_b^2 (mass {m:g}, base radius {r:g})"
        if ring:
            outer = (f.get("design") or {}).get("outer_diameter")
            edge, where = (outer / 2, "its rim's outer radius") if outer else (None, "")
        else:
            tip = (f.get("geometry") or {}).get("tip_diameter")
            edge, where = (tip / 2, "its tip radius") if tip else (None, "")
        if edge is not None and ratio > (edge / r) ** 2 * (1 + 1e-12):
            return [
                f"{what}: more than m r_max^2 = {m * edge**2:.4g} with r_max = "
                f"{edge:.6g}, {where}: no body of that mass inside it has that inertia "
                "(J <= m r_max^2); check the values and units"
            ]
        if edge is None and ratio > RING_FACTOR:
            return [f"{what}: more than a thin ring at 1.5 r_b has; check the units"]
        if ratio < DISK_FLOOR:
            return [f"{what}: a disk of that mass and radius has 0.5 m r_b^2; check the units"]
        return []

    return plausible


_plausible = _plausible_of(ring=False)


#: Design data of a gear or ring (``add_gear(..., module=3e-3, face_width=0.04)``):
#: lengths in m, angles in degrees; defaults as below when design data are given.
DESIGN_KEYS = (
    "module",
    "pressure_angle",
    "helix_angle",
    "face_width",
    "shift",
    "bore",
    "material",
    "position",
    "addendum",
    "dedendum",
)
#: Design data of a gear's blank other than a (bored) disk: a web-and-rim wheel, its
#: ``web`` (b_s/b, the web's width over the face width) and ``rim`` (s_R, the rim
#: thickness under the tooth roots, m), with an optional ``hub`` (the hub's outer
#: diameter, m; without it the web reaches the bore). They set the mass and inertia
#: and, on a ``stiffness = "iso6336"`` mesh, ISO 6336-1's C_R.
BLANK_KEYS = ("web", "rim", "hub")
#: The dimensions of the design data that are quantities (units at the boundary: a
#: train in mm-N-s reads ``module = 3`` as 3 mm; ``"3 mm"`` reads so in any system).
DESIGN_DIMS = {
    "module": "length",
    "pressure_angle": "angle (degrees)",
    "helix_angle": "angle (degrees)",
    "face_width": "length",
    "shift": "",
    "bore": "length",
    "position": ("length",),  # [x, y]
    "material": {"E": "pressure", "nu": "", "density": "density"},
    "addendum": "",
    "dedendum": "",
    "web": "",
    "rim": "length",
    "hub": "length",
    "flank": FLANK_DIMS,  # micro-geometry and pitch errors (geartrain.quantities.flank)
}
#: The flank micro-geometry of a gear or ring (:mod:`geartrain.quantities.flank`): read by
#: the contact analysis only, checked against the gear's tooth when it derives.
FLANK_KEYS = ("flank",)
#: Defaults of the optional design data (``addendum``, ``dedendum``: the basic rack's
#: h_aP/m_n and h_fP/m_n).
DESIGN_DEFAULTS = {
    "pressure_angle": 20.0,
    "helix_angle": 0.0,
    "shift": 0.0,
    "bore": 0.0,
    "material": "steel",
    "addendum": 1.0,
    "dedendum": 1.25,
}


def _material(comp: str, value):
    """A material name or user table ``{E, nu, density}``, checked (the message names
    the component and the key)."""
    from geartrain.geometry import material

    if isinstance(value, Mapping):
        value = {k: value[k] for k in value}
    try:
        material(value)
    except ParameterError as err:
        raise ParameterError(f"{comp}: material: {str(err).removeprefix('material: ')}") from None
    return value


def position(comp: str, value) -> list[float]:
    """A gear's centre ``position = [x, y]`` (m, in the train's global frame), checked:
    two finite numbers (the message names the component)."""
    if isinstance(value, (str, bytes, Mapping)) or not hasattr(value, "__len__") or len(value) != 2:
        raise ParameterError(f"{comp}: position must be [x, y] (two numbers, m), got {value!r}")
    return [check_number(comp, f"position[{i}]", x, minimum=None) for i, x in enumerate(value)]


def design_data(comp: str, data: Mapping, *, ring: bool = False) -> dict:
    """The design data of a gear (or ring) checked, with their defaults filled in.

    Raises
    ------
    ParameterError
        Naming the component and the key: a module or face width <= 0, a pressure angle
        outside (0, 45) degrees, a helix angle of 45 degrees or more, a negative bore,
        an unknown material.
    """
    out = dict(DESIGN_DEFAULTS)
    out.update({k: v for k, v in data.items() if v is not None})
    for key in ("module", "face_width"):
        if key not in out:
            raise ParameterError(f"{comp}: design data need {key!r} (given: {sorted(data)})")
        out[key] = check_number(comp, key, out[key])
    for key in ("pressure_angle", "helix_angle", "shift", "bore", "outer_diameter"):
        if key in out:
            out[key] = check_number(comp, key, out[key], minimum=None)
    for key in ("addendum", "dedendum"):  # h_aP/m_n, h_fP/m_n: 1 and 1.25 for ISO 53 A
        out[key] = check_number(comp, key, out[key])
    for key in BLANK_KEYS:
        if key in out:
            out[key] = check_number(comp, key, out[key])
    if ("web" in out) != ("rim" in out):
        have, need = ("web", "rim") if "web" in out else ("rim", "web")
        raise ParameterError(
            f"{comp}: {have} is given without {need}: a web-and-rim blank needs both web "
            "(b_s/b, the web's width over the face width) and rim (s_R, the rim thickness "
            "under the tooth roots, m)"
        )
    if "hub" in out and "web" not in out:
        raise ParameterError(f"{comp}: hub is read only with web and rim (a web-and-rim blank)")
    if not 0 < out["pressure_angle"] < 45:
        alpha = out["pressure_angle"]
        raise ParameterError(f"{comp}: pressure_angle must be in (0, 45) degrees, got {alpha!r}")
    if abs(out["helix_angle"]) >= 45:
        raise ParameterError(
            f"{comp}: helix_angle = {out['helix_angle']:g} degrees: ISO 6336 covers |beta| < 45"
        )
    if out["bore"] < 0:
        raise ParameterError(f"{comp}: bore must be >= 0, got {out['bore']!r}")
    if ring and out.get("internal", True) is not True:
        raise ParameterError(f"{comp}: internal must be true for a ring (its teeth are internal)")
    out["material"] = _material(comp, out["material"])
    return out


def _blank(comp: str, d: Mapping, dm: float, df: float, b: float, rho: float):
    """A gear's blank: a disk of the mean diameter with its bore, or a web-and-rim
    wheel (rim from the mean diameter down to ``d_f - 2 s_R`` over the face width, web
    of width ``web b`` down to the hub or the bore, hub of the face width)."""
    from geartrain.geometry import blanks

    bore = d["bore"]
    if d["bore"] >= df:
        raise ParameterError(
            f"{comp}: bore = {bore:g} m must be smaller than the root diameter {df:.6g} m"
        )
    if "web" not in d:
        return blanks.disk(dm, b, rho, bore)
    inner = df - 2 * d["rim"]
    hub = d.get("hub")
    below = max(bore, hub or 0.0)
    if inner <= below:
        what = (
            f"the hub ({hub:g} m)" if hub is not None and hub >= bore else f"the bore ({bore:g} m)"
        )
        raise ParameterError(
            f"{comp}: rim = {d['rim']:g} m leaves no web: the rim's inner diameter "
            f"d_f - 2 s_R = {inner:.6g} m must exceed {what}"
        )
    if hub is not None and hub <= bore:
        raise ParameterError(f"{comp}: hub = {hub:g} m must exceed the bore {bore:g} m")
    if hub is None:
        return blanks.annulus(dm, inner, b, rho) + blanks.annulus(inner, bore, d["web"] * b, rho)
    return blanks.web_and_rim(
        dm, b, rho, rim_diameter=inner, web_width=d["web"] * b, hub_diameter=hub, bore=bore
    )


def _derive(ring: bool):
    def derive(comp: str, data: Mapping, fields: Mapping, ends=()) -> tuple[dict, dict]:
        """Base radius, mass and inertia of a gear (a ring) from its design data.

        A ``position`` alone (the centre, which meshes read for their LOA) derives
        nothing; it is checked and stored as ``[x, y]`` floats."""
        from geartrain.geometry import blanks, involute, material

        rest = {k: x for k, x in data.items() if k != "position"}
        if "position" in data:
            data["position"] = position(comp, data["position"])  # stored normalised
        if not rest:
            return {}, {}
        d = design_data(comp, rest, ring=ring)
        z = fields.get("teeth", 0)
        z = TEETH_FIELD.check(comp, z)
        if z == 0:
            raise ParameterError(f"{comp}: design data need 'teeth' (a whole number >= 5)")
        m, b, x = d["module"], d["face_width"], d["shift"]
        alpha, beta = d["pressure_angle"], d["helix_angle"]
        zs = -z if ring else z  # the geometry's signed convention: internal teeth < 0
        h_a, h_f = d["addendum"], d["dedendum"]
        if not ring:
            x_min = float(involute.undercut_shift(z, alpha, beta, h_a))
            if x < x_min - 1e-12:
                raise ParameterError(
                    f"{comp}: shift = {x:g}: {z} teeth at {alpha:g} degrees are undercut; "
                    f"the pinion needs a profile shift of at least {x_min:.4f}"
                )
        ref = abs(float(involute.reference_diameter(zs, m, beta)))
        db = abs(float(involute.base_diameter(zs, m, alpha, beta)))
        da = abs(float(involute.tip_diameter(zs, m, x, beta, h_a)))
        df = abs(float(involute.root_diameter(zs, m, x, beta, h_f)))
        dm = (da + df) / 2
        geometry = {
            "reference_diameter": ref,
            "base_diameter": db,
            "tip_diameter": da,
            "root_diameter": df,
            "mean_diameter": dm,
        }
        derived = {"base_radius": db / 2}
        if "flank" in d:  # stored normalised, in SI
            data["flank"] = check_flank(
                comp, d["flank"], teeth=z, geometry=geometry, module=m, internal=ring
            )
        rho = material(d["material"]).density
        if ring:
            outer = d.get("outer_diameter")
            if outer is not None and outer <= df:
                raise ParameterError(
                    f"{comp}: outer_diameter = {outer:g} m must exceed the ring's root "
                    f"diameter {df:.6g} m"
                )
            if outer is not None:
                blank = blanks.annulus(outer, dm, b, rho)
                derived.update(mass=blank.mass, inertia=blank.inertia)
                derived["diametral_inertia"] = _diametral(blank, b)
            else:
                missing = [f for f in ("mass", "inertia") if fields.get(f) is None]
                if missing:
                    raise ParameterError(
                        f"{comp}: missing required field {missing[0]!r}: a ring derives its "
                        "mass and inertia from design data only with its rim's outer_diameter"
                    )
        else:
            blank = _blank(comp, d, dm, df, b, rho)
            derived.update(mass=blank.mass, inertia=blank.inertia)
            derived["diametral_inertia"] = _diametral(blank, b)
        return {k: v for k, v in derived.items() if fields.get(k) is None}, geometry

    return derive


def _diametral(blank, b: float) -> float:
    """The diametral inertia of a blank of face width ``b``: ``J/2 + m b^2/12``, exact
    for a disk or an annulus of that width (``m (3 (R^2 + r^2) + b^2) / 12``); of a
    web-and-rim wheel, whose web is narrower, an upper bound (all its mass counted
    across the full width)."""
    # b * b, not b**2: an absurd width overflows to inf (refused with the mass it also
    # makes infinite, naming the gear) instead of raising OverflowError here
    return blank.inertia / 2 + blank.mass * (b * b) / 12


GEAR_DESIGN = Design(
    keys=DESIGN_KEYS + BLANK_KEYS + FLANK_KEYS,
    derives=("mass", "inertia", "base_radius", "diametral_inertia"),
    derive=_derive(ring=False),
    dims=DESIGN_DIMS,
)

#: A gear's once-per-revolution runout (:mod:`geartrain.quantities.order_tables`): its geometric
#: centre ``eccentricity`` from its axis, towards ``angle`` (degrees) at t = 0, turning
#: with it: a transmission error at its shaft speed on each of its meshes.
RUNOUT = Table(
    RUNOUT_KEY,
    parse_runout,
    "once-per-revolution runout: { eccentricity = length, angle = degrees }",
)

#: Torque ripple of a body at orders of its own shaft speed (a motor's, an engine's):
#: ``T(t) = sum_k amplitude_k cos(2 pi k f_shaft t - phase_k)`` in its positive sense.
TORQUE_ORDERS = Table(
    TORQUE_ORDERS_KEY,
    parse_torque_orders,
    "torque ripple at shaft orders: { order = [k, ...], amplitude = [torque, ...], "
    "phase = [degrees, ...] }",
)

GEAR = Kind(
    name="gear",
    fields=(
        MASS_FIELD,
        INERTIA_FIELD,
        Field("base_radius", dim="length", symbol=("r", "r"), doc="base-circle radius"),
        TEETH_FIELD,
        DIAMETRAL_FIELD,
        UNBALANCE_FIELD,
        UNBALANCE_PHASE_FIELD,
    ),
    coords=("x", "y", "theta"),
    coords_3d=BODY_3D,
    params={"m": Param("mass"), "J": Param("inertia"), "I_d": Param("diametral_inertia")},
    inputs={"torque": None},
    roles={"torque": "torque"},
    energies=_energies,
    file=FileForm("gears"),
    draw_radius="base_radius",
    plural="gears",
    description="rigid disk: translation in x, y and rotation theta",
    plausible=_plausible,
    teeth=("teeth", "base_radius"),
    design=GEAR_DESIGN,
    tables=(RUNOUT, TORQUE_ORDERS),
    spin=_spin,
)
