"""Gear body: a rigid disk translating in x, y and turning in theta.

Its base radius is not an energy parameter of the disk itself: the meshes it takes
part in read it (see :mod:`geartrain.components.mesh`).
"""

from __future__ import annotations

from .base import Field, FileForm, Kind, Param


def _energies(s):
    m, J = s.p["m"], s.p["J"]
    v = s.v
    T = m * (v["x"] ** 2 + v["y"] ** 2) / 2 + J * v["theta"] ** 2 / 2
    return T, 0, 0, s.u["torque"] * s.q["theta"]


GEAR = Kind(
    name="gear",
    fields=(
        Field("mass", dim="mass", symbol=("m", "m"), doc="mass"),
        Field("inertia", dim="inertia", symbol=("J", "J"), doc="polar mass moment of inertia"),
        Field("base_radius", dim="length", symbol=("r", "r"), doc="base-circle radius"),
    ),
    coords=("x", "y", "theta"),
    params={"m": Param("mass"), "J": Param("inertia")},
    inputs={"torque": None},
    energies=_energies,
    file=FileForm("gears"),
    draw_radius="base_radius",
    plural="gears",
    description="rigid disk: translation in x, y and rotation theta",
)
