"""Internal spur mesh: a ring's internal teeth with an external gear inside it (a
planet), time-averaged stiffness along the LOA from the ring to the planet.

Everything but the deflection is the external mesh's (:mod:`geartrain.components.mesh`):
the same fields, STE and friction. Inside a ring both contact points lie on the same
side of the LOA, so a rotation of ring and planet in the common positive sense moves
both along it: the planet's rotation *opens* the mesh,

``delta = n . (u_ring - u_planet) + r_ring theta_ring - r_planet theta_planet``,

which is Lin & Parker's ring-planet deflection (``../shared/spec/wave2.md`` §2) with
``n = (-sin psi_rn, cos psi_rn)``, i.e. an LOA angle ``psi_n + alpha_r + 90°``.
"""

from __future__ import annotations

from geartrain.components.base import FileForm
from geartrain.components.mesh import mesh_kind

INTERNAL_MESH = mesh_kind(
    "internal_mesh",
    ("ring", "planet"),
    planet_sign=-1,
    end_kinds=(("ring",), ("gear",)),
    file=FileForm("internal_meshes", ends=("ring", "planet"), required_ends=2),
    description="internal spur mesh, ring to planet, time-averaged stiffness along the LOA",
    planetary="ring_mesh",
    internal=True,
)
