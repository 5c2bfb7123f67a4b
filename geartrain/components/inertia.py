"""Rotational inertia (motor, load, flywheel): one coordinate, theta."""

from __future__ import annotations

from geartrain.components.base import FileForm, Kind, Param
from geartrain.components.gear import INERTIA_FIELD, TORQUE_ORDERS


def _energies(s):
    return s.p["J"] * s.v["theta"] ** 2 / 2, 0, 0, s.u["torque"] * s.q["theta"]


INERTIA = Kind(
    name="inertia",
    fields=(INERTIA_FIELD,),
    coords=("theta",),
    params={"J": Param("inertia")},
    inputs={"torque": None},
    roles={"torque": "torque"},
    energies=_energies,
    file=FileForm("inertias"),
    draw_shape="square",
    plural="inertias",
    description="rotational inertia (motor, load, flywheel)",
    tables=(TORQUE_ORDERS,),
)
