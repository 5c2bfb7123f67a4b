"""Mass and polar moment of inertia of gear blanks from a material density.

A blank is a stack of coaxial annuli (hollow cylinders): a solid disk, a disk with a
bore, or a web-and-rim wheel (rim, web and hub). An annulus of outer diameter D, inner
diameter d, width w and density rho has

    m = rho pi (D^2 - d^2) w / 4,        J = m (D^2 + d^2) / 8.

The toothed part is taken as a disk of the mean diameter ``d_m = (d_a + d_f) / 2``, as
ISO 6336-1 does for the reduced mass of a pair (:func:`gear_disk`). SI units: lengths
in m, density in kg/m³, mass in kg, inertia in kg m². All functions are vectorised.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from geartrain.errors import ParameterError
from geartrain.geometry import involute
from geartrain.geometry import validate as v
from geartrain.geometry.materials import Material, material

__all__ = ["Blank", "annulus", "disk", "web_and_rim", "gear_disk", "mean_diameter"]


@dataclass(frozen=True)
class Blank:
    """Mass and polar inertia of a blank.

    Attributes
    ----------
    mass : float or numpy.ndarray
        kg.
    inertia : float or numpy.ndarray
        Polar mass moment of inertia about the gear axis, kg m².
    """

    mass: float | np.ndarray
    inertia: float | np.ndarray

    def __add__(self, other: Blank) -> Blank:
        return Blank(
            v.result(np.add(self.mass, other.mass)), v.result(np.add(self.inertia, other.inertia))
        )


def _density(where: str, density) -> np.ndarray:
    """A density in kg/m^3, given as a number or as a material."""
    if isinstance(density, (str, Material, Mapping)):
        return np.asarray(material(density).density)
    return v.positive(where, "density", density, "kg/m^3")


def annulus(outer_diameter, inner_diameter, width, density) -> Blank:
    """A hollow cylinder: ``m = rho pi (D^2 - d^2) w / 4``, ``J = m (D^2 + d^2) / 8``.

    Parameters
    ----------
    outer_diameter, inner_diameter : float or array_like
        D > d >= 0, m.
    width : float or array_like
        Axial width w, m.
    density : float, array_like or str
        rho in kg/m³, or a material name (:data:`~geartrain.geometry.materials.MATERIALS`).

    Returns
    -------
    Blank
    """
    where = "annulus"
    D = v.positive(where, "outer_diameter", outer_diameter, "m")
    d = v.bounded(where, "inner_diameter", inner_diameter, at_least=0.0)
    w = v.positive(where, "width", width, "m")
    rho = _density(where, density)
    bad = d >= D
    if bad.any():
        raise ParameterError(
            f"{where}: inner_diameter must be smaller than outer_diameter "
            f"(a bore {float(np.max(d)):g} in a disk of {float(np.min(D)):g})"
        )
    m = rho * np.pi * (D**2 - d**2) * w / 4
    return Blank(v.result(m), v.result(m * (D**2 + d**2) / 8))


def disk(diameter, width, density, bore=0.0) -> Blank:
    """A solid disk, or one with a central bore.

    Parameters
    ----------
    diameter : float or array_like
        Outer diameter, m.
    width : float or array_like
        Face width, m.
    density : float, array_like or str
        kg/m³, or a material name.
    bore : float or array_like
        Bore diameter, m (0: solid).

    Returns
    -------
    Blank
    """
    return annulus(diameter, bore, width, density)


def web_and_rim(
    diameter,
    width,
    density,
    *,
    rim_diameter,
    web_width,
    hub_diameter,
    bore=0.0,
    hub_width=None,
) -> Blank:
    """A web-and-rim wheel: a rim (``diameter`` to ``rim_diameter``, full ``width``),
    a web (``rim_diameter`` to ``hub_diameter``, ``web_width``) and a hub
    (``hub_diameter`` to ``bore``, ``hub_width``, default ``width``).

    Parameters
    ----------
    diameter : float or array_like
        Outer diameter of the rim (for a gear, :func:`mean_diameter`), m.
    width : float or array_like
        Rim (face) width b, m.
    density : float, array_like or str
        kg/m³, or a material name.
    rim_diameter : float or array_like
        Inner diameter of the rim, m.
    web_width : float or array_like
        Web thickness b_s, m (ISO 6336-1's C_R uses b_s / b).
    hub_diameter : float or array_like
        Outer diameter of the hub, m.
    bore : float or array_like
        Bore diameter, m.
    hub_width : float or array_like, optional
        Hub width, m (default ``width``).

    Returns
    -------
    Blank
        The sum of the three annuli.
    """
    hub_width = width if hub_width is None else hub_width
    rim = annulus(diameter, rim_diameter, width, density)
    web = annulus(rim_diameter, hub_diameter, web_width, density)
    hub = annulus(hub_diameter, bore, hub_width, density)
    return rim + web + hub


def mean_diameter(z, module, shift=0.0, helix_angle=0.0, addendum=1.0, dedendum=1.25):
    """Mean diameter of the toothed ring, ``d_m = (d_a + d_f) / 2`` (ISO 6336-1's
    equivalent disk diameter for the reduced mass), positive.

    Parameters
    ----------
    z : int or array_like
        Tooth count (external).
    module : float or array_like
        Normal module m_n, m.
    shift, helix_angle, addendum, dedendum
        As for :func:`~geartrain.geometry.involute.tip_diameter` and
        :func:`~geartrain.geometry.involute.root_diameter`.

    Returns
    -------
    float or numpy.ndarray
        d_m, m.
    """
    v.teeth("mean_diameter", "z", z, signed=False)
    da = involute.tip_diameter(z, module, shift, helix_angle, addendum)
    df = involute.root_diameter(z, module, shift, helix_angle, dedendum)
    return v.result((np.asarray(da) + df) / 2)


def gear_disk(
    z,
    module,
    face_width,
    material="steel",
    *,
    bore=0.0,
    shift=0.0,
    helix_angle=0.0,
    addendum=1.0,
    dedendum=1.25,
) -> Blank:
    """A solid (or bored) external gear as a disk of its mean diameter
    ``(d_a + d_f) / 2``.

    Parameters
    ----------
    z : int or array_like
        Tooth count (external).
    module : float or array_like
        Normal module m_n, m.
    face_width : float or array_like
        b, m.
    material : str, Material, mapping or float
        A material (name or user values) or a density in kg/m³.
    bore : float or array_like
        Bore diameter, m.
    shift, helix_angle, addendum, dedendum
        As for :func:`mean_diameter`.

    Returns
    -------
    Blank
    """
    dm = mean_diameter(z, module, shift, helix_angle, addendum, dedendum)
    return disk(dm, face_width, material, bore)
