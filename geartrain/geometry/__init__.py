"""Gears from their design data: involute geometry, ISO 6336-1 mesh stiffness, blanks,
materials and lines of action from centre positions.

Pure, vectorised functions (numpy only). Angles are in degrees, lengths in metres
(pure geometry works in any one unit), internal gears have negative tooth counts;
``docs/theory.md`` (*Gear geometry*) documents every convention. It imports only
:mod:`geartrain.errors`: nothing here knows a train.

>>> import geartrain as gt
>>> s = gt.geometry.iso6336(z=(23, 61), module=4e-3, helix_angle=12.0, face_width=0.045,
...                         shift=(0.2, -0.1), center_distance=0.172)
>>> s.c_gamma_alpha > s.c_prime > 0
True
"""

from __future__ import annotations

from geartrain.geometry import blanks, involute, layout, materials, stiffness
from geartrain.geometry.blanks import Blank, annulus, disk, gear_disk, mean_diameter, web_and_rim
from geartrain.geometry.involute import (
    base_diameter,
    base_helix_angle,
    base_pitch,
    center_distance,
    contact_ratio,
    inverse_involute,
    mesh_frequency,
    mesh_period,
    overlap_ratio,
    reference_diameter,
    root_diameter,
    shift_sum,
    tip_diameter,
    transverse_module,
    transverse_pressure_angle,
    undercut_shift,
    virtual_teeth,
    working_pressure_angle,
    zero_backlash_pressure_angle,
)
from geartrain.geometry.involute import involute as inv
from geartrain.geometry.layout import LineOfAction, line_of_action
from geartrain.geometry.materials import MATERIALS, Material, material
from geartrain.geometry.stiffness import (
    MeshStiffness,
    iso6336,
    reduced_mass,
    resonance_speed,
    single_stiffness,
)

__all__ = [
    "Blank",
    "LineOfAction",
    "MATERIALS",
    "Material",
    "MeshStiffness",
    "annulus",
    "base_diameter",
    "base_helix_angle",
    "base_pitch",
    "blanks",
    "center_distance",
    "contact_ratio",
    "disk",
    "gear_disk",
    "inv",
    "inverse_involute",
    "involute",
    "iso6336",
    "layout",
    "line_of_action",
    "material",
    "materials",
    "mean_diameter",
    "mesh_frequency",
    "mesh_period",
    "overlap_ratio",
    "reduced_mass",
    "reference_diameter",
    "resonance_speed",
    "root_diameter",
    "shift_sum",
    "single_stiffness",
    "stiffness",
    "tip_diameter",
    "transverse_module",
    "transverse_pressure_angle",
    "undercut_shift",
    "virtual_teeth",
    "web_and_rim",
    "working_pressure_angle",
    "zero_backlash_pressure_angle",
]
