"""Torsional support: a torsional spring and dashpot from a body's rotation to ground
(or to another body), e.g. a ring held in its housing, or a sun on a soft input.

Deflection ``theta_body - theta_to``; the reported torque is the one the support
exerts on ``to``. In a body's train-file table it is written inline,
``torsion = 2e5`` (its stiffness; ``0``: free) or ``torsion = "rigid"`` (the body's
rotation is held: not a DOF).
"""

from __future__ import annotations

from geartrain.components.base import Field, FileForm, Kind, Param, Report
from geartrain.components.shaft import SHAFT

TORSION = Kind(
    name="torsion",
    fields=(
        Field(
            "stiffness", dim="torque/angle", symbol=("k_u", "k_{u,%s}"), doc="torsional stiffness"
        ),
        Field(
            "damping",
            0.0,
            "nonnegative",
            "torque*time/angle",
            ("c_u", "c_{u,%s}"),
            True,
            "torsional damping",
        ),
    ),
    ends=("body", "to"),
    coords=(("theta",), ("theta",)),
    ground_end=1,
    default_name="{0}.torsion",
    params={"k": Param("stiffness"), "c": Param("damping")},
    # a torsional spring and dashpot on a twist, as a shaft is
    deflections=SHAFT.deflections,
    energies=SHAFT.energies,
    reports={"torsion_torque": {None: Report("twist", dim="torque")}},
    family="torsional",
    file=FileForm(
        "torsions",
        ends=("body", "to"),
        required_ends=1,
        inline="torsion",
        inline_name="{0}.torsion",
    ),
    plural="torsional supports",
    description="torsional spring from a body's rotation to ground (or another body)",
)
