"""Torsional shaft between two coaxial bodies, or from a body to ground (clamped)."""

from __future__ import annotations

from geartrain.components.base import Field, FileForm, Kind, Param, Report


def _deflections(s):
    return {"twist": s.end(0)["theta"] - s.end(1)["theta"]}


def _energies(s):
    p = s.p
    return 0, p["k"] * s.d["twist"] ** 2 / 2, p["c"] * s.dd["twist"] ** 2 / 2, 0


SHAFT = Kind(
    name="shaft",
    fields=(
        Field(
            "stiffness",
            dim="torque/angle",
            symbol=("k_t", "k_{t,%s}"),
            doc='torsional stiffness, or "rigid" (a coupling)',
            rigid=True,
        ),
        Field(
            "damping",
            0.0,
            "nonnegative",
            "torque*time/angle",
            ("c_t", "c_{t,%s}"),
            True,
            "torsional damping",
        ),
    ),
    ends=("a", "b"),
    coords=(("theta",), ("theta",)),
    ground_end=1,
    default_name="{0}={1}",
    params={"k": Param("stiffness"), "c": Param("damping")},
    deflections=_deflections,
    energies=_energies,
    reports={"shaft_torque": {None: Report("twist", dim="torque")}},
    family="torsional",
    unique_pair=True,
    file=FileForm("shafts", ends="between", required_ends=1),
    plural="shafts",
    description="torsional shaft between two coaxial bodies (or one body and ground)",
)
