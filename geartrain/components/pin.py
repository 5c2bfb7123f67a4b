"""Planet pin: the bearing of a planet on its carrier, a radial and a tangential spring
between the carrier point at angle ``psi`` on the pin circle (radius ``r_c``, the
carrier's ``radius``) and the planet's centre.

Deflections (Lin & Parker; ``../shared/spec/wave2.md`` §2), with ``e_r = (cos psi,
sin psi)`` and ``e_t = (-sin psi, cos psi)``:

* radial ``e_r . (u_carrier - u_planet)``;
* tangential ``e_t . (u_carrier - u_planet) + r_c theta_carrier``: a carrier rotation
  carries the pin point along ``e_t``.

The reported force is the one the pin exerts on the planet (its second end, as a
bearing's is on what supports it), ``k delta + c
delta_dot`` per direction. Radial and tangential stiffness may differ (an anisotropic
pin). ``kr = kt = "rigid"`` makes the pin a constraint: the planet's centre is
carried by the carrier exactly (no pin DOF is left: a purely torsional planetary with
rigid central bearings; :mod:`geartrain.numeric.constraints`). One of them rigid and
the other a number (``kr = "rigid"``, ``kt = 1e8``) holds only that direction, the
planet's radial (or tangential) motion relative to the carrier point, and keeps the
other a spring; a damping on the rigid direction is refused (it would act on nothing).
"""

from __future__ import annotations

import math

from geartrain.components.base import BODY_3D, SUPPORT_3D, Field, FileForm, Kind, Param, Report


def _deflections(s):
    """Radial and tangential as above; in 3-D also the axial deflection of the pin
    point (a carrier tilt carries it along z: ``theta_c x r_c e_r``) and the planet's
    tilt relative to the carrier about ``e_r`` and ``e_t`` (zero in the planar form)."""
    import sympy as sp

    c, p, psi = s.end(0), s.end(1), s.p["psi"]
    dx, dy = c["x"] - p["x"], c["y"] - p["y"]
    e_r, e_t = (sp.cos(psi), sp.sin(psi)), (-sp.sin(psi), sp.cos(psi))
    tx, ty = c["theta_x"] - p["theta_x"], c["theta_y"] - p["theta_y"]
    return {
        "radial": e_r[0] * dx + e_r[1] * dy,
        "tangential": e_t[0] * dx + e_t[1] * dy + s.p["r_c"] * c["theta"],
        "axial": c["z"] - p["z"] + s.p["r_c"] * (c["theta_x"] * e_r[1] - c["theta_y"] * e_r[0]),
        "tilt_radial": e_r[0] * tx + e_r[1] * ty,
        "tilt_tangential": e_t[0] * tx + e_t[1] * ty,
    }


def _energies(s):
    p, d, dd = s.p, s.d, s.dd
    V = p["kr"] * d["radial"] ** 2 / 2 + p["kt"] * d["tangential"] ** 2 / 2
    R = p["cr"] * dd["radial"] ** 2 / 2 + p["ct"] * dd["tangential"] ** 2 / 2
    V += p["kz"] * d["axial"] ** 2 / 2
    V += p["ktilt"] * (d["tilt_radial"] ** 2 + d["tilt_tangential"] ** 2) / 2
    R += p["cz"] * dd["axial"] ** 2 / 2
    R += p["ctilt"] * (dd["tilt_radial"] ** 2 + dd["tilt_tangential"] ** 2) / 2
    return 0, V, R, 0


def _damping(name: str, doc: str) -> Field:
    return Field(
        name,
        0.0,
        "nonnegative",
        "force*time/length",
        (f"c_{name[1]}", f"c_{{{name[1]},%s}}"),
        True,
        doc,
    )


PIN = Kind(
    name="pin",
    fields=(
        Field("angle", 0.0, "any", "angle (degrees)", ("psi_p", "\\psi_{%s}"), doc="pin angle"),
        Field(
            "kr",
            dim="force/length",
            symbol=("k_r", "k_{r,%s}"),
            doc="radial stiffness",
            rigid=True,
        ),
        Field(
            "kt",
            dim="force/length",
            symbol=("k_t", "k_{t,%s}"),
            doc="tangential stiffness",
            rigid=True,
        ),
        _damping("cr", "radial damping"),
        _damping("ct", "tangential damping"),
        # 3-D trains only: axial and tilting stiffness of the pin
        Field(
            "kz",
            0.0,
            "nonnegative",
            "force/length",
            ("k_z", "k_{z,%s}"),
            True,
            "axial stiffness (3-D)",
        ),
        Field(
            "ktilt",
            0.0,
            "nonnegative",
            "torque/angle",
            ("k_phi", "k_{\\varphi,%s}"),
            True,
            "tilting (moment) stiffness about e_r and e_t (3-D)",
        ),
        _damping("cz", "axial damping (3-D)"),
        Field(
            "ctilt",
            0.0,
            "nonnegative",
            "torque*time/angle",
            ("c_phi", "c_{\\varphi,%s}"),
            True,
            "tilting damping (3-D)",
        ),
    ),
    ends=("carrier", "planet"),
    end_kinds=(("carrier",), ("gear",)),
    coords=(("x", "y", "theta"), ("x", "y")),
    coords_3d=(BODY_3D, SUPPORT_3D),
    default_name="{0}-{1}",
    params={
        "psi": Param("angle", scale=math.pi / 180),
        "r_c": Param("radius", end=0),
        "kr": Param("kr"),
        "kt": Param("kt"),
        "cr": Param("cr"),
        "ct": Param("ct"),
        "kz": Param("kz"),
        "ktilt": Param("ktilt"),
        "cz": Param("cz"),
        "ctilt": Param("ctilt"),
    },
    deflections=_deflections,
    energies=_energies,
    reports={"pin_force": {"radial": Report("radial"), "tangential": Report("tangential")}},
    reports_3d={
        "pin_force": {"axial": Report("axial")},
        "pin_moment": {
            "radial": Report("tilt_radial", dim="torque"),
            "tangential": Report("tilt_tangential", dim="torque"),
        },
    },
    family="bending",
    planetary="pin",
    scale_tags={"pin": ("kr", "kt", "kz", "ktilt")},
    file=FileForm("pins", ends=("carrier", "planet"), required_ends=2),
    plural="pins",
    description="planet pin: radial and tangential springs from a carrier point to a planet",
    partly_rigid=True,
)
