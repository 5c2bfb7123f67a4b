"""External spur mesh, driver to driven, with time-averaged stiffness along its line of
action (LOA) and sliding friction along the off-line of action (OLOA).

Sign conventions (``docs/theory.md``): each ``theta`` is measured in its own body's
sense of rotation under load, so that positive rotations of driver and driven both
*close* the mesh. The deflection (dynamic transmission error) is
``delta = n . (u_driver - u_driven) + r_driver theta_driver + r_driven theta_driven``
with ``n = (cos psi, sin psi)`` the LOA from driver to driven; the static transmission
error ``ste`` (epsilon) is the unloaded deflection, so the mesh stores
``1/2 k (delta - epsilon)^2``.

Friction: the sliding force ``F_f = mu (k epsilon_f + W)`` acts along the OLOA
``t = (-sin psi, cos psi)``, ``+t`` on the driver and ``-t`` on the driven gear, with
optional signed moment arms ``l`` giving the torque ``F_f l`` in each gear's positive
sense. Its size comes from the input ``friction_ste`` (``epsilon_f``: Eq. 2.2,
``F_f = mu k epsilon``) or the input ``normal_load`` (``W``: ``F_f = mu W``); both
default to the mesh's own ``ste`` and zero.
"""

from __future__ import annotations

import contextlib
import math

from geartrain.components.base import (
    BODY_3D,
    Design,
    Field,
    FileForm,
    Kind,
    Param,
    Report,
    Table,
)
from geartrain.errors import ParameterError
from geartrain.quantities.order_tables import STE_ORDERS as STE_ORDERS_KEY
from geartrain.quantities.order_tables import parse_ste_orders
from geartrain.quantities.validation import check_number
from geartrain.quantities.variation import parse_variation

#: The ``stiffness`` value that asks for ISO 6336-1 (method B) from the gears' design data.
ISO6336 = "iso6336"


def _gear_data(comp: str, name: str, attrs: dict) -> dict:
    """One end's design data with defaults, or an error naming the mesh, the body and
    what it lacks."""
    from geartrain.components.gear import DESIGN_DEFAULTS

    data = attrs.get("design") or {}
    missing = [k for k in ("module", "face_width") if k not in data]
    if not attrs.get("teeth"):
        missing.insert(0, "teeth")
    if missing:
        raise ParameterError(
            f"{comp}: stiffness = {ISO6336!r} needs the design data of both gears: "
            f"{attrs['kind']} {name!r} has no {', '.join(missing)}"
        )
    return {**DESIGN_DEFAULTS, **data, "teeth": attrs["teeth"]}


#: Plausibility bound on the centre distance of positioned gears with design data:
#: farther than this (in modules) from the zero-backlash distance, the pitch circles
#: overlap or leave a gap.
CENTRE_SLACK = 0.1


def _sense(comp: str, value) -> int:
    if isinstance(value, bool) or value not in (1, -1):
        raise ParameterError(f"{comp}: driver_sense must be +1 or -1, got {value!r}")
    return int(value)


def _layout(comp: str, data, fields, ends, internal: bool) -> tuple[dict, dict]:
    """The LOA ``angle`` of a mesh between two positioned gears (spec §3's rule via
    :func:`geartrain.geometry.line_of_action`), checked against an explicit one."""
    from geartrain.geometry import line_of_action

    sense = _sense(comp, data.get("driver_sense", 1))
    pos = [(a.get("design") or {}).get("position") for _, a in ends]
    if len(ends) < 2 or any(p is None for p in pos):
        if "driver_sense" in data:
            have = [n for (n, _), p in zip(ends, pos) if p is not None]
            raise ParameterError(
                f"{comp}: driver_sense is read only between two gears with a position "
                f"(positioned: {have})"
            )
        return {}, {}
    (n1, a1), (n2, a2) = ends
    r1, r2 = a1["base_radius"], a2["base_radius"]
    o1, o2 = pos
    a = math.hypot(o2[0] - o1[0], o2[1] - o1[1])
    span = r1 - r2 if internal else r1 + r2
    need = "r_b,ring - r_b,planet" if internal else "r_b1 + r_b2"
    if internal and r1 <= r2:
        raise ParameterError(
            f"{comp}: ring {n1!r} (base radius {r1:g}) must be larger than planet {n2!r} "
            f"(base radius {r2:g})"
        )
    if a <= span:
        raise ParameterError(
            f"{comp}: the centres of {n1!r} {o1} and {n2!r} {o2} are {a:.6g} m apart: the "
            f"base circles need more than {span:.6g} m ({need}); these gears cannot mesh there"
        )
    loa = line_of_action(o1, o2, r1, r2, sense=sense, internal=internal)
    angle = float(loa.mesh_angle)
    derived = {}
    given = fields.get("angle")
    if given is None:
        derived["angle"] = angle
    else:
        given = check_number(comp, "angle", given, minimum=None)
        if abs((given - angle + 180.0) % 360.0 - 180.0) > 1e-6:
            raise ParameterError(
                f"{comp}: angle = {given:.9g} degrees disagrees with the gears' positions, "
                f"which give {angle:.9g} (driver_sense {sense:+d}); give one or the other"
            )
    geometry = {
        "position_distance": a,
        "alpha_wt_positions": float(loa.alpha_wt),
        "loa_angle": float(loa.angle),
        "pitch_point": [float(x) for x in loa.pitch_point],
        "driver_sense": sense,
    }
    geometry |= _check_pitch(
        comp, (n1, a1), (n2, a2), a, internal, data.get("stiffness") == ISO6336
    )
    return derived, geometry


def _check_pitch(comp: str, e1, e2, a: float, internal: bool, iso: bool) -> dict:
    """Positioned gears with design data at centre distance ``a``: an error if a tip
    cuts into the other gear's root (the gears cannot fit there); a warning if ``a``
    is far (more than :data:`CENTRE_SLACK` modules) from their zero-backlash centre
    distance (the reference distance of unshifted gears: pitch circles overlapping or
    apart), and if the contact ratio there is below 1 (unless ``iso``: ISO 6336's
    stiffness reports it). Returns ``{"eps_alpha": ...}`` when it is known."""
    from geartrain.components.gear import DESIGN_DEFAULTS
    from geartrain.errors import warn
    from geartrain.geometry import involute

    g = []
    for _, attrs in (e1, e2):
        d = {**DESIGN_DEFAULTS, **(attrs.get("design") or {})}
        if "module" not in d or not attrs.get("teeth"):
            return {}
        g.append(d | {"teeth": attrs["teeth"]})
    if not math.isclose(g[0]["module"], g[1]["module"], rel_tol=1e-12):
        return {}  # the stiffness (if asked) reports the mismatch
    z = (-g[0]["teeth"], g[1]["teeth"]) if internal else (g[0]["teeth"], g[1]["teeth"])
    m = g[0]["module"]
    alpha, beta = g[0]["pressure_angle"], g[0]["helix_angle"]
    _check_fit(comp, (e1[0], e2[0]), g, z, a, internal)
    a0 = float(involute.center_distance(z, m, (g[0]["shift"], g[1]["shift"]), alpha, beta))
    if abs(a - a0) > CENTRE_SLACK * m:
        how = "overlap" if a < a0 else "leave a gap"
        warn(
            f"{comp}: {e1[0]!r} and {e2[0]!r} are {a:.6g} m apart but mesh without "
            f"backlash at {a0:.6g} m: their pitch circles {how} of {abs(a - a0) / m:.3g} "
            f"modules (more than {CENTRE_SLACK:g}); check the positions"
        )
    if iso:  # ISO 6336's stiffness computes (and reports) the contact ratio
        return {}
    # the external gear first, as the signed contact ratio takes an internal pair
    order = (1, 0) if internal else (0, 1)
    eps = float(
        involute.contact_ratio(
            tuple(z[i] for i in order),
            m,
            a,
            tuple(g[i]["shift"] for i in order),
            alpha,
            beta,
            tuple(g[i]["addendum"] for i in order),
        )
    )
    if eps < 1:
        warn(
            f"{comp}: eps_alpha = {eps:.4g} < 1 at the positions' centre distance {a:.6g} "
            f"m: {e1[0]!r} and {e2[0]!r} lose contact once per mesh cycle"
        )
    return {"eps_alpha": eps}


def _check_fit(comp: str, names, g, z, a: float, internal: bool) -> None:
    """A gear cannot fit at centre distance ``a`` if its tip circle cuts into the
    other gear's root circle (negative tip clearance along the line of centres)."""
    from geartrain.geometry import involute

    ra, rf = [], []
    for d, zi in zip(g, z):
        h = (d["shift"], d["helix_angle"])
        ra.append(abs(float(involute.tip_diameter(zi, d["module"], *h, d["addendum"]))) / 2)
        rf.append(abs(float(involute.root_diameter(zi, d["module"], *h, d["dedendum"]))) / 2)
    if internal:  # ends (ring, pinion): the pinion's tip and root against the ring's
        clear = ((rf[0] - a - ra[1], 1, 0), (ra[0] - a - rf[1], 0, 1))
    else:
        clear = ((a - ra[0] - rf[1], 0, 1), (a - ra[1] - rf[0], 1, 0))
    for c, tip, root in clear:
        if c < -1e-12 * a:
            raise ParameterError(
                f"{comp}: {names[tip]!r} cannot fit {a:.6g} m from {names[root]!r}: its tip "
                f"cuts into the root of {names[root]!r} (tip clearance {c:.3g} m); check "
                "the positions"
            )


@contextlib.contextmanager
def _named(comp: str, skip: str | None = None):
    """Issue the geometry functions' warnings again, named for the component (they
    name only the function and the field); those containing ``skip`` (said already)
    are dropped."""
    import warnings

    from geartrain.errors import GearTrainWarning, warn

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        yield
    for w in caught:
        if issubclass(w.category, GearTrainWarning):
            if skip is None or skip not in str(w.message):
                warn(f"{comp}: {w.message}")
        else:  # not ours: as it was
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)


def _governing_blank(g) -> tuple:
    """``(web, rim)`` for ISO 6336-1's C_R from the two gears' blanks: ``(None, None)``
    if both are solid; else the web-and-rim gear's, and of two web-and-rim gears the
    one with the smaller C_R (ISO gives C_R for a pair with one such wheel; the more
    compliant blank governs, the conservative choice for the stiffness)."""
    from geartrain.geometry.stiffness import blank_factor

    webbed = [d for d in g if "web" in d]
    if not webbed:
        return None, None
    best = min(webbed, key=lambda d: float(blank_factor(d["web"], d["rim"], d["module"])))
    return best["web"], best["rim"]


def _derive(internal: bool):
    def derive(comp: str, data, fields, ends) -> tuple[dict, dict]:
        """The LOA angle from positioned gears, and the ISO 6336-1 stiffness
        c_gamma_alpha b of the mesh from both gears' design data (and the centre
        distance: given, from the positions, or zero-backlash)."""
        from geartrain.geometry import iso6336

        derived, geometry = _layout(comp, data, fields, ends, internal)
        derived |= _helix(comp, fields, ends)
        contact = data.get("ste")  # ste = { model = "contact", torque = ... }
        if contact is not None and data.get("stiffness") != ISO6336:
            raise ParameterError(
                f"{comp}: ste = {{ model = 'contact' }} computes the STE from the teeth: it "
                f"needs the gears' design data and stiffness = {ISO6336!r}"
            )
        if data.get("misalignment") is not None:  # f_ma, read by the contact analysis
            data["misalignment"] = check_number(
                comp, "misalignment", data["misalignment"], minimum=None
            )
        a = data.get("center_distance")
        if data.get("stiffness") != ISO6336:
            for key in ("center_distance", "load"):
                if data.get(key) is not None:
                    raise ParameterError(f"{comp}: {key} is read by stiffness = {ISO6336!r} only")
            return derived, geometry
        if a is not None:
            a = check_number(comp, "center_distance", a)
            apart = geometry.get("position_distance")
            if apart is not None and not math.isclose(a, apart, rel_tol=1e-9):
                raise ParameterError(
                    f"{comp}: center_distance = {a:.9g} m disagrees with the gears' "
                    f"positions, {apart:.9g} m apart"
                )
        else:
            a = geometry.get("position_distance")
        g = [_gear_data(comp, n, d) for n, d in ends]
        if internal:  # ends (ring, planet); ISO: the external gear first
            g = g[::-1]
        for key in ("module", "pressure_angle"):
            if not math.isclose(g[0][key], g[1][key], rel_tol=1e-12):
                raise ParameterError(
                    f"{comp}: the gears' {key} differ ({g[0][key]:g}, {g[1][key]:g}): "
                    "gears that mesh share their basic rack"
                )
        if not math.isclose(abs(g[0]["helix_angle"]), abs(g[1]["helix_angle"]), rel_tol=1e-12):
            raise ParameterError(
                f"{comp}: the gears' helix_angle differ ({g[0]['helix_angle']:g}, "
                f"{g[1]['helix_angle']:g}): meshing helical gears share |beta|"
            )
        mats = (g[0]["material"], g[1]["material"])
        steel = all(isinstance(x, str) and x == "steel" for x in mats)
        web, rim = _governing_blank(g)
        load = data.get("load")
        if load is not None:  # stored in SI, N/m; ISO 6336-1 reads it in N/mm
            load = check_number(comp, "load", load) / 1000.0
        try:
            # positioned: the pitch check has named the gears that sit too close
            jam = "the teeth jam" if "position_distance" in geometry else None
            with _named(comp, skip=jam):
                s = iso6336(
                    z=(g[0]["teeth"], -g[1]["teeth"] if internal else g[1]["teeth"]),
                    module=g[0]["module"],
                    pressure_angle=g[0]["pressure_angle"],
                    helix_angle=abs(g[0]["helix_angle"]),
                    face_width=min(g[0]["face_width"], g[1]["face_width"]),
                    shift=(g[0]["shift"], g[1]["shift"]),
                    center_distance=a,
                    internal=internal,
                    material=None if steel else mats,
                    dedendum=(g[0]["dedendum"], g[1]["dedendum"]),
                    addendum=(g[0]["addendum"], g[1]["addendum"]),
                    web=web,
                    rim=rim,
                    load=load,
                )
        except ParameterError as err:
            raise ParameterError(f"{comp}: {err}") from None
        if "stiffness" not in fields:
            derived["stiffness"] = s.stiffness
        geometry |= {
            "eps_alpha": s.eps_alpha,
            "eps_beta": s.eps_beta,
            "center_distance": s.center_distance,
            "alpha_wt": s.alpha_wt,
            "c_gamma_alpha": s.c_gamma_alpha,
            "c_prime": s.c_prime,
            "C_R": s.C_R,
            "C_B": s.C_B,
            "light_load": s.light_load,
        }
        if contact is not None:
            geometry |= _contact_ste(comp, data, geometry, ends, internal)
        return derived, geometry

    return derive


def _helix(comp: str, fields, ends) -> dict:
    """The mesh's ``helix`` and ``face_width`` from its gears' design data, where both
    have them and the fields are not given: ``helix`` is minus the first end's signed
    base helix angle (``helix_angle > 0``: right hand), the axial part of the tooth
    normal along which the DTE is measured (``docs/three_d.md``, *Helical mesh*: the
    same for either drive sense, as the DTE's sign convention turns with it), and
    ``face_width`` the narrower gear's."""
    from geartrain.components.gear import DESIGN_DEFAULTS
    from geartrain.geometry import base_helix_angle

    data = [(a.get("design") or {}) for _, a in ends]
    if len(ends) < 2 or not all("face_width" in d for d in data):
        return {}
    out = {}
    if fields.get("helix") is None:
        first = {**DESIGN_DEFAULTS, **data[0]}
        beta_b = float(base_helix_angle(first["pressure_angle"], first["helix_angle"]))
        out["helix"] = -beta_b if beta_b else 0.0  # (not -0.0)
    if fields.get("face_width") is None:
        out["face_width"] = float(min(d["face_width"] for d in data))
    return out


#: The keys of a mesh's ``ste = { model = "contact", ... }`` (docs/contact.md): the
#: torque on its first end, the tooth model, the sampling, and the mesh orders kept
#: (0: none, the loaded stiffness only).
CONTACT_STE_KEYS = ("model", "torque", "tooth_model", "positions", "slices", "orders")
CONTACT_STE_DEFAULTS = {"tooth_model": "iso6336", "positions": 64, "slices": 40, "orders": 16}


def _contact_ste(comp: str, data: dict, geometry: dict, ends, internal: bool) -> dict:
    """``ste = { model = "contact" }``: the loaded STE's mesh orders (``ste_orders``,
    which the excitation reads where the mesh has no table of its own) and its loaded
    stiffness over the cycle (``contact``, which ``variation = { model = "contact" }``
    reads), computed once here from the gears' design data and flank tables
    (:mod:`geartrain.geometry.contact`); set() and a changed gear derive them again."""
    from geartrain.geometry.contact import build_mesh, contact_series

    table = data["ste"]
    unknown = sorted(str(k) for k in table if k not in CONTACT_STE_KEYS)
    if unknown:
        raise ParameterError(
            f"{comp}: ste (contact) has unknown key(s) {unknown}; keys: {list(CONTACT_STE_KEYS)}"
        )
    if "torque" not in table:
        raise ParameterError(f"{comp}: ste = {{ model = 'contact' }} needs its torque")
    t = {**CONTACT_STE_DEFAULTS, **table}
    torque = check_number(comp, "ste.torque", t["torque"], strict=True)
    if t["tooth_model"] not in ("iso6336", "potential_energy"):
        raise ParameterError(
            f"{comp}: ste.tooth_model must be 'iso6336' or 'potential_energy', got "
            f"{t['tooth_model']!r}"
        )
    n = {}
    # orders = 0: the loaded stiffness only (for the periodic state and simulation,
    # which read no STE orders)
    for key, least in (("positions", 4), ("slices", 1), ("orders", 0)):
        x = t[key]
        if isinstance(x, bool) or not isinstance(x, int) or x < least:
            raise ParameterError(f"{comp}: ste.{key} must be a whole number >= {least}, got {x!r}")
        n[key] = x
    name = comp.split(" ", 1)[-1].strip("'\"")  # "mesh 'p-g'" names the mesh p-g
    cm = build_mesh(comp, name, internal, geometry, ends, data.get("misalignment", 0.0))
    out = contact_series(
        cm,
        torque,
        orders=n["orders"],
        model=t["tooth_model"],
        positions=n["positions"],
        slices=n["slices"],
    )
    computed = {"contact": {"values": out["values"], "mean_stiffness": out["mean_stiffness"]}}
    if n["orders"]:
        computed["ste_orders"] = {"amplitude": out["amplitude"], "phase": out["phase"]}
        if out["hunting"] is not None:  # pitch deviations: the hunting orders too
            computed["ste_hunting"] = out["hunting"]
    return computed


#: Design data of a mesh: ``stiffness = "iso6336"`` and an optional ``center_distance``;
#: ``driver_sense`` (+1 or -1) between positioned gears, whose centres give the angle.
def mesh_design(internal: bool) -> Design:
    return Design(
        keys=("center_distance", "driver_sense", "load", "misalignment"),
        derives=("stiffness", "angle", "helix", "face_width"),
        tokens={"stiffness": (ISO6336,), "ste": ("contact",)},
        derive=_derive(internal),
        from_ends=("position",),
        reads_ends=("face_width",),
        dims={
            "center_distance": "length",
            "load": "force/length",
            "misalignment": "length",
            "ste": {"torque": "torque"},
        },
        drive=_drive(internal),
    )


def _drive(internal: bool):
    """The ``driver_sense`` of a mesh whose end ``end`` drives, turning in ``sense``
    (relative to the line of centres): the loaded flank depends only on the sign of
    the torque each gear receives, so an external mesh's driver_sense is the driving
    end's sense, whichever end it is; inside a ring, whose teeth turn with the planet's,
    a driving planet loads the flank a ring driving the other way would. A carrier
    that drives (``end == "frame"``, turning in ``sense``) makes each planet push both
    central gears forward, in ``sense``: the flank a central gear driving backwards
    (``-sense``) would load, external or internal."""

    def drive(end, sense: int) -> dict:
        if end == "frame":
            return {"driver_sense": -sense}
        return {"driver_sense": -sense if internal and end == 1 else sense}

    return drive


def _deflections(planet_sign: int):
    """The mesh's deflections in 3-D (``docs/three_d.md``): the DTE along the tooth
    normal ``n = cos beta_b n_t + sin beta_b e_z`` divided by ``cos beta_b`` (so that
    it is the transverse DTE of the planar model plus the helix's axial and tilting
    terms), and the rotation ``tilt`` of the contact line in the plane of action. The
    planar form reads z, theta_x, theta_y as zero: the DTE is then the planar one, term
    for term, and the tilt vanishes."""

    def deflections(s):
        import sympy as sp

        a, b, p = s.end(0), s.end(1), s.p
        psi = p["psi"]
        n_t = (sp.cos(psi), sp.sin(psi))  # the transverse LOA
        t = (-sp.sin(psi), sp.cos(psi))  # e_z x n_t: normal to the plane of action

        def tilt(e, axis):  # a body's rotation about an in-plane axis
            return e["theta_x"] * axis[0] + e["theta_y"] * axis[1]

        # n . (u_a + theta_a x rho_a - u_b - theta_b x rho_b) / cos beta_b, with rho
        # the arm from each centre to its base-circle tangent point (-r_a t; planet_sign
        # r_b t): the axial motion and the tilts about n_t act through tan beta_b
        axial = a["z"] - b["z"] - p["r_a"] * tilt(a, n_t) - planet_sign * p["r_b"] * tilt(b, n_t)
        return {
            "dte": (a["x"] - b["x"]) * n_t[0]
            + (a["y"] - b["y"]) * n_t[1]
            + p["r_a"] * a["theta"]
            + planet_sign * p["r_b"] * b["theta"]
            + sp.tan(p["beta_b"]) * axial,
            # the relative rotation about t, (theta_a - theta_b) . (l x n) with l the
            # contact line's direction: the normal deflection grows along the line by it
            "tilt": tilt(a, t) - tilt(b, t),
        }

    return deflections


def _energies(s):
    import sympy as sp

    a, b, p, u, du = s.end(0), s.end(1), s.p, s.u, s.du
    # the load spread evenly over the contact line of length L_c = b / cos beta_b, of
    # normal stiffness k / cos^2 beta_b: (k_n / L_c) int delta(l)^2 dl / 2 is the DTE's
    # energy plus k_n L_c^2 / 12 times the tilt's (spec section 3)
    c2 = sp.cos(p["beta_b"]) ** 2
    spread = p["b"] ** 2 / (12 * c2**2)
    V = p["k"] * (s.d["dte"] - u["ste"]) ** 2 / 2 + p["k"] * spread * s.d["tilt"] ** 2 / 2
    R = p["c"] * (s.dd["dte"] - du["ste"]) ** 2 / 2 + p["c"] * spread * s.dd["tilt"] ** 2 / 2
    psi = p["psi"]
    slide = -(a["x"] - b["x"]) * sp.sin(psi) + (a["y"] - b["y"]) * sp.cos(psi)
    sliding_force = p["mu"] * (p["k"] * u["friction_ste"] + u["normal_load"])
    W = sliding_force * (slide + p["l_a"] * a["theta"] + p["l_b"] * b["theta"])
    return 0, V, R, W


#: Sliding friction of gear teeth: about 0.02-0.1 lubricated, up to ~0.3 dry steel.
FRICTION_PLAUSIBLE = 0.3


def _plausible(f) -> list[str]:
    out = []
    if f["friction"] > FRICTION_PLAUSIBLE:
        out.append(
            f"friction coefficient {f['friction']:g} is above {FRICTION_PLAUSIBLE:g} (gear "
            "teeth slide at 0.02-0.1 lubricated)"
        )
    if abs(f["angle"]) > 360:
        out.append(f"LOA angle {f['angle']:g} is outside +-360 degrees (angles are degrees)")
    return out


def mesh_kind(
    name: str,
    ends: tuple[str, str],
    *,
    planet_sign: int,
    end_kinds: tuple,
    file: FileForm,
    description: str,
    planetary: str,
    internal: bool = False,
) -> Kind:
    """A spur mesh kind: the external mesh below, or the internal mesh
    (:mod:`geartrain.components.internal_mesh`), which differ only in the sign of the
    second body's rotation in the deflection and in the bodies they join.

    Parameters
    ----------
    name : str
        Kind name.
    ends : (str, str)
        End roles; the LOA runs from the first to the second.
    planet_sign : {1, -1}
        Sign of ``r_b theta_b`` in the deflection: +1 for external teeth, whose
        rotations in the common sense both close the mesh; -1 inside a ring.
    end_kinds : tuple
        Body kinds accepted at each end.
    file : FileForm
    description : str
    planetary : {"sun_mesh", "ring_mesh"}
        Its part in a planetary set (:attr:`Kind.planetary`): a planet's mesh with the
        sun (external teeth) or with the ring (internal).
    internal : bool
        The first end is a ring (internal teeth): ``stiffness = "iso6336"`` takes it as
        ISO's internal wheel.

    Returns
    -------
    Kind
    """
    return Kind(
        name=name,
        fields=FIELDS,
        ends=ends,
        end_kinds=end_kinds,
        coords=(("x", "y", "theta"), ("x", "y", "theta")),
        coords_3d=(BODY_3D, BODY_3D),
        default_name="{0}-{1}",
        params=PARAMS,
        inputs={"ste": "ste", "friction_ste": "ste", "normal_load": None},
        roles={"ste": "ste", "friction_ste": "friction_ste", "normal_load": "normal_load"},
        phases={"ste": "phase", "friction_ste": "phase", "normal_load": "phase"},
        deflections=_deflections(planet_sign),
        energies=_energies,
        reports={
            "mesh_force": {None: Report("dte")},
            "dte": {None: Report("dte", "deflection", "length")},
        },
        # F_a = F tan beta_b along +z on the second end (F the transverse force along
        # the LOA; with F_t = F cos alpha_wt at the pitch circle, F_t tan beta_w)
        reports_3d={"axial_force": {None: Report("dte", times=_tan_beta)}},
        family="mesh",
        unique_pair=True,
        line_of_action="angle",
        planetary=planetary,
        file=file,
        plural=name.replace("_", " ").replace("mesh", "meshes"),
        description=description,
        plausible=_plausible,
        design=mesh_design(internal),
        tables=(VARIATION, STE_ORDERS),
    )


def _tan_beta(s):
    import sympy as sp

    return sp.tan(s.p["beta_b"])


#: The mesh stiffness over a mesh cycle (:mod:`geartrain.quantities.variation`); the
#: ``stiffness`` field stays its mean, which every time-invariant analysis uses.
VARIATION = Table(
    "variation",
    parse_variation,
    "stiffness over a mesh cycle relative to the mean: "
    '{ model = "rectangular", contact_ratio, ratio, phase } | '
    '{ model = "fourier", cos, sin, phase } | { model = "table", values, phase }',
)

#: The STE as a harmonic series in mesh orders (:mod:`geartrain.quantities.order_tables`): order
#: ``h`` has amplitude ``amplitude[h-1]`` and lags by ``phase[h-1]`` degrees of its own
#: cycle; it replaces ``ste`` (which must then be 0) at every harmonic.
STE_ORDERS = Table(
    STE_ORDERS_KEY,
    parse_ste_orders,
    "STE per mesh order 1, 2, ...: { amplitude = [length, ...], phase = [degrees, ...] }",
    series_of="ste",
)


FIELDS = (
    Field(
        "stiffness",
        dim="force/length",
        symbol=("k_m", "k_{m,%s}"),
        doc='mesh stiffness, "rigid", or "iso6336" (ISO 6336-1 from the gears\' design data)',
        rigid=True,
    ),
    Field("ste", 0.0, "nonnegative", "length", ("eps", "\\varepsilon"), doc="STE amplitude"),
    Field("friction", 0.0, "nonnegative", "", ("mu", "\\mu"), doc="friction coefficient"),
    Field("angle", 0.0, "any", "angle (degrees)", ("psi", "\\psi_{%s}"), True, "LOA angle"),
    Field(
        "damping",
        0.0,
        "nonnegative",
        "force*time/length",
        ("c_m", "c_{m,%s}"),
        True,
        "mesh damping",
    ),
    Field("arm_driver", 0.0, "any", "length", ("l_a", "l_{a,%s}"), True, "friction arm"),
    Field("arm_driven", 0.0, "any", "length", ("l_b", "l_{b,%s}"), True, "friction arm"),
    Field(
        "phase",
        0.0,
        "any",
        "mesh cycles",
        ("gamma", "\\gamma_{%s}"),
        True,
        "mesh phase: the fraction of a mesh cycle by which this mesh lags",
    ),
    Field(
        "helix",
        0.0,
        "any",
        "angle (degrees)",
        ("beta_b", "\\beta_{b,%s}"),
        True,
        "signed base helix angle: the tooth normal's axial part, sin(helix) along +z "
        "(3-D trains; from the gears' helix_angle: minus the first end's beta_b)",
    ),
    Field(
        "face_width",
        0.0,
        "nonnegative",
        "length",
        ("b", "b_{%s}"),
        True,
        "face width in contact (3-D trains: the contact's tilting stiffness; 0: none)",
    ),
)

PARAMS = {
    "k": Param("stiffness"),
    "c": Param("damping"),
    "r_a": Param("base_radius", end=0),
    "r_b": Param("base_radius", end=1),
    "psi": Param("angle", scale=math.pi / 180),
    "mu": Param("friction"),
    "l_a": Param("arm_driver"),
    "l_b": Param("arm_driven"),
    "beta_b": Param("helix", scale=math.pi / 180),
    "b": Param("face_width"),
}

MESH = mesh_kind(
    "mesh",
    ("driver", "driven"),
    planet_sign=1,
    end_kinds=(("gear",), ("gear",)),
    file=FileForm("meshes", ends=("driver", "driven"), required_ends=2),
    description="spur mesh, driver to driven, time-averaged stiffness along the LOA",
    planetary="sun_mesh",
)
