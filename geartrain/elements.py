"""Element physics, each element type written once as energy.

An element type is a kinetic energy ``T``, a potential energy ``V``, a Rayleigh
dissipation function ``R`` and the virtual work ``W`` of its applied excitations, all
in sympy on the element's own local coordinates, plus the quantities it reports
(forces, deflections) as expressions in the same symbols. Everything numeric is
derived from these expressions (see :mod:`geartrain.derive`): mass, stiffness and
damping matrices are Hessians, load vectors are generalised forces at rest, recovered
outputs are Jacobians. Nothing here is typed in as a matrix.

Sign conventions (see ``docs/theory.md``):

* ``x`` and ``y`` are translations along the train's global axes; in the thesis models
  every line of action (LOA) lies along ``x``, so ``x`` is the LOA and ``y`` the OLOA.
* each ``theta`` is measured in its own body's sense of rotation under load, so that
  positive rotations of driver and driven both *close* the mesh.
* a mesh's deflection (dynamic transmission error) is
  ``delta = n . (u_a - u_b) + r_a theta_a + r_b theta_b`` with ``n = (cos psi, sin psi)``
  the LOA direction pointing from driver ``a`` to driven ``b``; the static transmission
  error ``ste`` (epsilon) is the unloaded deflection, so the mesh spring stores
  ``1/2 k (delta - epsilon)^2``.
* sliding friction of magnitude ``friction`` acts along the OLOA
  ``t = (-sin psi, cos psi)``: ``+t`` on the driver, ``-t`` on the driven gear, with
  optional signed moment arms ``l_a``, ``l_b`` giving the torque ``friction * l`` in each
  gear's positive sense.

The module does not import sympy at import time: ``import geartrain`` stays cheap and
sympy is paid for on first use of an element's derivation.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class ElementType:
    """One kind of element, defined by its energies.

    Attributes
    ----------
    name : str
        Identifier, e.g. ``"mesh"``.
    coords : tuple of str
        Local generalised coordinates, in the order of the element's matrices.
    params : tuple of str
        Numeric parameters, in the order the numeric functions take them.
    inputs : tuple of str
        Excitation amplitudes the element responds to (e.g. ``ste``); their time
        derivatives are available as ``d_<name>`` inside the energy functions.
    energies : callable
        ``energies(s) -> (T, V, R, W)`` with ``s`` a :class:`Symbols` namespace.
    outputs : callable
        ``outputs(s) -> dict`` of named expressions linear in coordinates, velocities,
        inputs and input rates: the quantities this element reports.
    description : str
        One line for documentation.
    """

    name: str
    coords: tuple[str, ...]
    params: tuple[str, ...]
    inputs: tuple[str, ...]
    energies: Callable[[Symbols], tuple[Any, Any, Any, Any]]
    outputs: Callable[[Symbols], dict[str, Any]] = field(default=lambda s: {})
    description: str = ""


class Symbols:
    """Namespace of the sympy symbols of one element type.

    ``s.q[name]`` coordinate, ``s.v[name]`` its velocity, ``s.p[name]`` parameter,
    ``s.u[name]`` excitation amplitude and ``s.du[name]`` its rate.
    """

    def __init__(self, etype: ElementType):
        import sympy as sp

        self.q = {c: sp.Symbol(c, real=True) for c in etype.coords}
        self.v = {c: sp.Symbol(f"d{c}", real=True) for c in etype.coords}
        self.p = {p: sp.Symbol(p, real=True) for p in etype.params}
        self.u = {u: sp.Symbol(u, real=True) for u in etype.inputs}
        self.du = {u: sp.Symbol(f"d{u}", real=True) for u in etype.inputs}


def _zero():
    import sympy as sp

    return sp.Integer(0)


# --------------------------------------------------------------------------- bodies


def _gear_body(s: Symbols):
    m, J = s.p["m"], s.p["J"]
    v = s.v
    T = m * (v["x"] ** 2 + v["y"] ** 2) / 2 + J * v["theta"] ** 2 / 2
    W = s.u["torque"] * s.q["theta"]
    return T, _zero(), _zero(), W


GEAR_BODY = ElementType(
    name="gear_body",
    coords=("x", "y", "theta"),
    params=("m", "J"),
    inputs=("torque",),
    energies=_gear_body,
    description="rigid disk: translation in x, y and rotation theta",
)


def _inertia(s: Symbols):
    T = s.p["J"] * s.v["theta"] ** 2 / 2
    return T, _zero(), _zero(), s.u["torque"] * s.q["theta"]


INERTIA = ElementType(
    name="inertia",
    coords=("theta",),
    params=("J",),
    inputs=("torque",),
    energies=_inertia,
    description="rotational inertia (motor, load, flywheel)",
)


# ------------------------------------------------------------------------- springs


def _bearing(s: Symbols):
    q, v, p = s.q, s.v, s.p
    V = p["kx"] * q["x"] ** 2 / 2 + p["ky"] * q["y"] ** 2 / 2
    R = p["cx"] * v["x"] ** 2 / 2 + p["cy"] * v["y"] ** 2 / 2
    return _zero(), V, R, _zero()


def _bearing_outputs(s: Symbols):
    q, v, p = s.q, s.v, s.p
    return {
        "force_x": p["kx"] * q["x"] + p["cx"] * v["x"],
        "force_y": p["ky"] * q["y"] + p["cy"] * v["y"],
    }


BEARING = ElementType(
    name="bearing",
    coords=("x", "y"),
    params=("kx", "ky", "cx", "cy"),
    inputs=(),
    energies=_bearing,
    outputs=_bearing_outputs,
    description="lumped shaft-bending and bearing support of one gear, to ground",
)


def _mesh_deflection(s: Symbols):
    import sympy as sp

    q, p = s.q, s.p
    psi = p["psi"]
    return (
        (q["x_a"] - q["x_b"]) * sp.cos(psi)
        + (q["y_a"] - q["y_b"]) * sp.sin(psi)
        + p["r_a"] * q["theta_a"]
        + p["r_b"] * q["theta_b"]
    )


def _rate(expr, s: Symbols):
    """Time derivative of an expression linear in coordinates and inputs."""
    out = 0
    for c in s.q:
        out += expr.diff(s.q[c]) * s.v[c]
    for u in s.u:
        out += expr.diff(s.u[u]) * s.du[u]
    return out


def _mesh(s: Symbols):
    import sympy as sp

    q, p, u = s.q, s.p, s.u
    stretch = _mesh_deflection(s) - u["ste"]
    V = p["k"] * stretch**2 / 2
    R = p["c"] * _rate(stretch, s) ** 2 / 2
    psi = p["psi"]
    slide = -(q["x_a"] - q["x_b"]) * sp.sin(psi) + (q["y_a"] - q["y_b"]) * sp.cos(psi)
    W = u["friction"] * (slide + p["l_a"] * q["theta_a"] + p["l_b"] * q["theta_b"])
    return _zero(), V, R, W


def _mesh_outputs(s: Symbols):
    delta = _mesh_deflection(s)
    stretch = delta - s.u["ste"]
    return {
        "dte": delta,
        "force": s.p["k"] * stretch + s.p["c"] * _rate(stretch, s),
    }


MESH = ElementType(
    name="mesh",
    coords=("x_a", "y_a", "theta_a", "x_b", "y_b", "theta_b"),
    params=("k", "c", "r_a", "r_b", "psi", "l_a", "l_b"),
    inputs=("ste", "friction"),
    energies=_mesh,
    outputs=_mesh_outputs,
    description="spur mesh, driver a to driven b, time-averaged stiffness along the LOA",
)


def _shaft(s: Symbols):
    q, v, p = s.q, s.v, s.p
    V = p["k"] * (q["theta_a"] - q["theta_b"]) ** 2 / 2
    R = p["c"] * (v["theta_a"] - v["theta_b"]) ** 2 / 2
    return _zero(), V, R, _zero()


def _shaft_outputs(s: Symbols):
    q, v, p = s.q, s.v, s.p
    return {
        "torque": p["k"] * (q["theta_a"] - q["theta_b"]) + p["c"] * (v["theta_a"] - v["theta_b"])
    }


SHAFT = ElementType(
    name="shaft",
    coords=("theta_a", "theta_b"),
    params=("k", "c"),
    inputs=(),
    energies=_shaft,
    outputs=_shaft_outputs,
    description="torsional shaft between two coaxial bodies (or one body and ground)",
)

#: Every element type, by name.
ELEMENT_TYPES: dict[str, ElementType] = {
    e.name: e for e in (GEAR_BODY, INERTIA, BEARING, MESH, SHAFT)
}
