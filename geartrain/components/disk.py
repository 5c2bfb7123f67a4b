"""Disk: a rigid disk on a beam node (``[disks.NAME]``, ``at = "s.n2"``; spec
``../shared/spec/wave3.md`` §3): mass ``m``, polar inertia ``I_p`` about the shaft axis
and diametral inertia ``I_d``. Its kinetic energy is a gear's (a rigid axisymmetric
body, :func:`geartrain.components.gear._energies`); it has no teeth and no base circle.
At speed ``Omega`` its spin couples ``theta_x`` and ``theta_y`` by ``Omega I_p`` (the
gyroscopic path, :mod:`geartrain.numeric.spin`).
"""

from __future__ import annotations

from geartrain.components.base import BODY_3D, FileForm, Kind, Param
from geartrain.components.gear import (
    DIAMETRAL_FIELD,
    INERTIA_FIELD,
    MASS_FIELD,
    UNBALANCE_FIELD,
    UNBALANCE_PHASE_FIELD,
)
from geartrain.components.gear import _energies as _rigid_energies
from geartrain.components.gear import _spin as _rigid_spin

DISK = Kind(
    name="disk",
    fields=(MASS_FIELD, INERTIA_FIELD, DIAMETRAL_FIELD, UNBALANCE_FIELD, UNBALANCE_PHASE_FIELD),
    coords=("x", "y", "theta"),
    coords_3d=BODY_3D,
    params={"m": Param("mass"), "J": Param("inertia"), "I_d": Param("diametral_inertia")},
    inputs={"torque": None},
    roles={"torque": "torque"},
    energies=_rigid_energies,
    spin=_rigid_spin,
    file=FileForm("disks"),
    plural="disks",
    description="rigid disk on a beam node: mass, polar and diametral inertia",
)
