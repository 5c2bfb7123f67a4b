"""Gear materials: Young's modulus, Poisson's ratio and density (SI units).

The table :data:`MATERIALS` holds four common gear materials; a user material is a
:class:`Material` (or a mapping with ``E``, ``nu``, ``density``) wherever a material
name is accepted.

Sources:

* **steel**: E = 206 GPa and nu = 0.3 are the reference steel of ISO 6336-1/-2 (the
  E_st = 206 000 N/mm² of the mesh-stiffness material factor, the Z_E = 189.8 of
  steel/steel); the density is that of carbon steel in Budynas & Nisbett, *Shigley's
  Mechanical Engineering Design*, Table A-5 (unit weight 76.5 kN/m³, 0.282 lbf/in³).
* **cast_iron** (grey), **bronze** (phosphor bronze), **aluminium** (all alloys):
  E, nu and the unit weight w of the same Table A-5 (grey cast iron 100 GPa, 0.211,
  70.6 kN/m³; phosphor bronze 111 GPa, 0.349, 80.1 kN/m³; aluminium 71.7 GPa, 0.333,
  26.6 kN/m³), density = w / g to three digits.

These are typical values; a real alloy's data sheet overrides them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from geartrain.errors import ParameterError
from geartrain.geometry import validate as v

__all__ = ["Material", "MATERIALS", "material", "E_STEEL"]

#: ISO 6336-1's reference Young's modulus of steel, E_st, in Pa.
E_STEEL = 206e9


@dataclass(frozen=True)
class Material:
    """An isotropic gear material.

    Attributes
    ----------
    name : str
    youngs_modulus : float
        E, Pa.
    poisson : float
        nu, dimensionless (0 <= nu < 0.5).
    density : float
        rho, kg/m³.
    source : str
        Where the numbers come from.
    """

    name: str
    youngs_modulus: float
    poisson: float
    density: float
    source: str = "user"

    def __post_init__(self):
        where = f"material {self.name!r}"
        v.positive(where, "youngs_modulus", self.youngs_modulus, "Pa")
        v.bounded(where, "poisson", self.poisson, at_least=0.0, below=0.5)
        v.positive(where, "density", self.density, "kg/m^3")


_SHIGLEY = "Budynas & Nisbett, Shigley's Mechanical Engineering Design, Table A-5"

#: The built-in materials, by name.
MATERIALS: dict[str, Material] = {
    "steel": Material(
        "steel", 206e9, 0.3, 7800.0, "E, nu: ISO 6336-1/-2 reference steel; rho: " + _SHIGLEY
    ),
    "cast_iron": Material("cast_iron", 100e9, 0.211, 7200.0, _SHIGLEY + " (grey cast iron)"),
    "bronze": Material("bronze", 111e9, 0.349, 8170.0, _SHIGLEY + " (phosphor bronze)"),
    "aluminium": Material("aluminium", 71.7e9, 0.333, 2710.0, _SHIGLEY + " (all alloys)"),
}
_ALIASES = {"cast iron": "cast_iron", "grey cast iron": "cast_iron", "aluminum": "aluminium"}


def material(value) -> Material:
    """A material from its name (:data:`MATERIALS`), a :class:`Material`, or a mapping
    of user values ``{"E": ..., "nu": ..., "density": ...}`` (``name`` optional).

    Parameters
    ----------
    value : str, Material or mapping

    Returns
    -------
    Material

    Raises
    ------
    ParameterError
        An unknown name (the message lists the known ones) or bad user values.
    """
    if isinstance(value, Material):
        return value
    if isinstance(value, str):
        key = _ALIASES.get(value.strip().lower(), value.strip().lower())
        if key not in MATERIALS:
            raise ParameterError(
                f"material: unknown material {value!r}; known: {', '.join(MATERIALS)} "
                "(or give {'E': ..., 'nu': ..., 'density': ...})"
            )
        return MATERIALS[key]
    if isinstance(value, Mapping):
        keys = {"E", "nu", "density", "name"}
        unknown = sorted(set(value) - keys)
        missing = sorted({"E", "nu", "density"} - set(value))
        if unknown or missing:
            raise ParameterError(
                f"material: a user material takes E (Pa), nu and density (kg/m^3)"
                f"{'; unknown: ' + str(unknown) if unknown else ''}"
                f"{'; missing: ' + str(missing) if missing else ''}"
            )
        return Material(
            str(value.get("name", "user")), value["E"], value["nu"], value["density"], "user"
        )
    raise ParameterError(
        f"material: expected a name, a Material or {{'E', 'nu', 'density'}}, got {value!r}"
    )
