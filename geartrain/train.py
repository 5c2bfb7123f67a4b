"""The gear train as a graph: the single source of truth for topology and parameters.

A :class:`GearTrain` wraps a :class:`networkx.DiGraph`:

* nodes are bodies, with attribute ``kind``:

  - ``"gear"``: ``mass``, ``inertia``, ``base_radius`` and ``bearing`` (a dict
    ``{"kx", "ky"}`` with optional damping ``{"cx", "cy"}``, the string ``"rigid"`` for a
    gear whose centre does not move, or ``None`` for a free-floating centre); DOFs
    ``x``, ``y``, ``theta`` (``theta`` only for a rigid bearing);
  - ``"inertia"``: ``inertia``; DOF ``theta``;
  - ``"ground"``: the reserved node :data:`GROUND`, present once a shaft is clamped to it;
    no DOFs.

* edges are elements, with attribute ``kind``:

  - ``"mesh"``, directed driver -> driven: ``stiffness``, ``ste`` (epsilon), ``friction``
    (mu), ``angle`` (psi, degrees), optional ``damping``, ``arm_driver``, ``arm_driven``;
  - ``"shaft"``: ``stiffness`` and optional ``damping``, between two coaxial bodies or a
    body and :data:`GROUND`.

  Every edge has a unique ``name``; a mesh defaults to ``"driver-driven"``.

Attribute dicts are plain data, so ``train.graph`` can be inspected with any networkx
tool. Use the ``add_*`` methods to build a train: they validate every field.
"""

from __future__ import annotations

import copy
from collections.abc import Iterator, Mapping
from typing import Any

import networkx as nx

from .errors import TopologyError
from .validation import check_name, check_number

#: Name of the reserved ground node (a clamped shaft end).
GROUND = "ground"

#: Coordinates of each kind of body, in DOF order.
_BODY_COORDS = {"gear": ("x", "y", "theta"), "inertia": ("theta",), "ground": ()}


def _bearing_value(component: str, bearing: Any) -> dict | str | None:
    if bearing is None or bearing == "rigid":
        return bearing
    if isinstance(bearing, str):
        raise TopologyError(
            f"{component}: bearing must be {{'kx': ..., 'ky': ...}}, (kx, ky), 'rigid' "
            f"or None, got {bearing!r}"
        )
    if isinstance(bearing, Mapping):
        unknown = set(bearing) - {"kx", "ky", "cx", "cy"}
        if unknown:
            raise TopologyError(
                f"{component}: bearing has unknown field(s) {sorted(unknown)}; "
                "expected kx, ky and optional damping cx, cy"
            )
        missing = {"kx", "ky"} - set(bearing)
        if missing:
            raise TopologyError(f"{component}: bearing is missing {sorted(missing)}")
        values = dict(bearing)
    elif isinstance(bearing, (tuple, list)) and len(bearing) == 2:
        values = {"kx": bearing[0], "ky": bearing[1]}
    else:
        raise TopologyError(
            f"{component}: bearing must be {{'kx': ..., 'ky': ...}}, (kx, ky), 'rigid' "
            f"or None, got {bearing!r}"
        )
    out = {k: check_number(component, f"bearing.{k}", values[k]) for k in ("kx", "ky")}
    for k in ("cx", "cy"):
        if k in values:
            out[k] = check_number(component, f"bearing.{k}", values[k], strict=False)
    return out


#: Fields that take any finite value, and fields that may be zero; all others must be > 0.
SIGNED_FIELDS = ("angle", "arm_driver", "arm_driven")
NONNEGATIVE_FIELDS = ("ste", "friction", "damping", "bearing.cx", "bearing.cy")


def check_field(component: str, field: str, value: Any) -> float:
    """Validate a new value of a node or element field (the rule :meth:`GearTrain.set` uses)."""
    minimum = None if field in SIGNED_FIELDS else 0.0
    return check_number(
        component, field, value, minimum=minimum, strict=field not in NONNEGATIVE_FIELDS
    )


class GearTrain:
    """A parallel-axis gear train: bodies joined by meshes and shafts.

    Parameters
    ----------
    name : str, optional
        A label for reports.
    units : str, optional
        Informative only: every number must be in one consistent system.

    Examples
    --------
    >>> import geartrain as gt
    >>> t = gt.GearTrain("pair")
    >>> t.add_inertia("motor", inertia=1e-3)
    >>> t.add_gear("p", mass=0.5, inertia=1e-3, base_radius=0.02, bearing=(1e8, 1e8))
    >>> t.add_gear("g", mass=1.0, inertia=4e-3, base_radius=0.04, bearing=(1e8, 1e8))
    >>> t.add_mesh("p", "g", stiffness=2e8)
    >>> t.add_shaft("motor", "p", stiffness=1e3)
    >>> t.dofs
    ['motor.theta', 'p.x', 'p.y', 'p.theta', 'g.x', 'g.y', 'g.theta']
    """

    def __init__(self, name: str = "gear train", units: str = ""):
        self.graph = nx.DiGraph(name=str(name), units=str(units))

    # ------------------------------------------------------------------ properties
    @property
    def name(self) -> str:
        return self.graph.graph["name"]

    @property
    def units(self) -> str:
        return self.graph.graph["units"]

    def __repr__(self) -> str:
        return (
            f"GearTrain({self.name!r}: {len(self.gears)} gears, {len(self.inertias)} "
            f"inertias, {len(self.meshes)} meshes, {len(self.shafts)} shafts)"
        )

    # ------------------------------------------------------------------ building
    def _new_node(self, kind: str, name: str, attrs: dict) -> None:
        check_name(kind, name)
        if name == GROUND:
            raise TopologyError(f"{kind} name {GROUND!r} is reserved for the ground node")
        if name in self.graph:
            other = self.graph.nodes[name]["kind"]
            raise TopologyError(f"duplicate node name {name!r}: already used by a {other}")
        self.graph.add_node(name, kind=kind, **attrs)

    def add_gear(
        self,
        name: str,
        *,
        mass: float,
        inertia: float,
        base_radius: float,
        bearing: Any = None,
    ) -> None:
        """Add a gear (a rigid disk on its own bearing).

        Parameters
        ----------
        name : str
            Unique node name; DOFs are ``name.x``, ``name.y``, ``name.theta``.
        mass, inertia, base_radius : float
            Positive and finite. ``inertia`` is the polar mass moment of inertia.
        bearing : dict, (kx, ky), "rigid" or None
            Lumped support stiffness in x and y (``{"kx", "ky"}``, optional damping
            ``{"cx", "cy"}``); ``"rigid"`` removes ``x`` and ``y`` from the DOFs; ``None``
            leaves the centre free.
        """
        comp = f"gear {name!r}"
        attrs = {
            "mass": check_number(comp, "mass", mass),
            "inertia": check_number(comp, "inertia", inertia),
            "base_radius": check_number(comp, "base_radius", base_radius),
            "bearing": _bearing_value(comp, bearing),
        }
        self._new_node("gear", name, attrs)

    def add_inertia(self, name: str, *, inertia: float) -> None:
        """Add a rotational inertia (motor, load, flywheel) with the single DOF ``name.theta``."""
        attrs = {"inertia": check_number(f"inertia {name!r}", "inertia", inertia)}
        self._new_node("inertia", name, attrs)

    def _check_edge(self, kind: str, a: str, b: str, name: str) -> None:
        check_name(kind, name)
        for end in (a, b):
            if end == GROUND and kind == "shaft":
                continue
            if not isinstance(end, str) or end not in self.graph:
                known = ", ".join(repr(n) for n in self.graph if n != GROUND) or "none yet"
                raise TopologyError(f"{kind} {name!r}: unknown node {end!r} (known nodes: {known})")
        if a == b:
            raise TopologyError(f"{kind} {name!r}: joins node {a!r} to itself")
        for u, v, d in self.graph.edges(data=True):
            if d["name"] == name:
                raise TopologyError(f"duplicate element name {name!r} ({d['kind']} {u}-{v})")
            if {u, v} == {a, b}:
                raise TopologyError(
                    f"{kind} {name!r}: {a!r} and {b!r} are already joined by "
                    f"{d['kind']} {d['name']!r}; a pair of bodies takes one element "
                    "(a shaft joins coaxial bodies, a mesh gears on parallel axes)"
                )

    def add_mesh(
        self,
        driver: str,
        driven: str,
        *,
        stiffness: float,
        ste: float = 0.0,
        friction: float = 0.0,
        angle: float = 0.0,
        damping: float = 0.0,
        arm_driver: float = 0.0,
        arm_driven: float = 0.0,
        name: str | None = None,
    ) -> None:
        """Add a mesh from ``driver`` to ``driven``.

        The line of action depends on which flank carries the load, so driver and
        driven are not interchangeable: ``angle`` (psi, degrees, in the train's global
        frame) is the direction of the LOA from driver to driven.

        Parameters
        ----------
        stiffness : float
            Time-averaged mesh stiffness, > 0.
        ste : float
            Static transmission error amplitude epsilon, >= 0.
        friction : float
            Sliding friction coefficient mu, >= 0.
        angle : float
            LOA angle psi in degrees (0: LOA along global x, as in the thesis).
        damping : float
            Mesh damping coefficient c_m, >= 0 (element damping; see docs).
        arm_driver, arm_driven : float
            Signed moment arms of the friction force about each gear's axis.
        name : str, optional
            Element name; defaults to ``"driver-driven"``.
        """
        name = f"{driver}-{driven}" if name is None else name
        self._check_edge("mesh", driver, driven, name)
        comp = f"mesh {name!r}"
        for end in (driver, driven):
            if self.graph.nodes[end]["kind"] != "gear":
                raise TopologyError(
                    f"{comp}: {end!r} is a {self.graph.nodes[end]['kind']} node; "
                    "meshes join two gears"
                )
        attrs = {
            "stiffness": check_number(comp, "stiffness", stiffness),
            "ste": check_number(comp, "ste", ste, strict=False),
            "friction": check_number(comp, "friction", friction, strict=False),
            "angle": check_number(comp, "angle", angle, minimum=None),
            "damping": check_number(comp, "damping", damping, strict=False),
            "arm_driver": check_number(comp, "arm_driver", arm_driver, minimum=None),
            "arm_driven": check_number(comp, "arm_driven", arm_driven, minimum=None),
        }
        self.graph.add_edge(driver, driven, kind="mesh", name=name, **attrs)

    def add_shaft(
        self,
        a: str,
        b: str = GROUND,
        *,
        stiffness: float,
        damping: float = 0.0,
        name: str | None = None,
    ) -> None:
        """Add a torsional shaft between coaxial bodies ``a`` and ``b``.

        ``b`` defaults to :data:`GROUND`: a shaft clamped at one end.
        """
        name = f"{a}={b}" if name is None else name
        self._check_edge("shaft", a, b, name)
        comp = f"shaft {name!r}"
        attrs = {
            "stiffness": check_number(comp, "stiffness", stiffness),
            "damping": check_number(comp, "damping", damping, strict=False),
        }
        if b == GROUND and GROUND not in self.graph:
            self.graph.add_node(GROUND, kind="ground")
        self.graph.add_edge(a, b, kind="shaft", name=name, **attrs)

    # ------------------------------------------------------------------ queries
    def _nodes_of(self, kind: str) -> list[str]:
        return [n for n, d in self.graph.nodes(data=True) if d["kind"] == kind]

    @property
    def gears(self) -> list[str]:
        """Gear node names, in insertion order."""
        return self._nodes_of("gear")

    @property
    def inertias(self) -> list[str]:
        """Inertia node names, in insertion order."""
        return self._nodes_of("inertia")

    @property
    def bodies(self) -> list[str]:
        """Every node that carries DOFs, in insertion order."""
        return [n for n, d in self.graph.nodes(data=True) if d["kind"] != "ground"]

    def _edges_of(self, kind: str) -> list[tuple[str, str, dict]]:
        return [(u, v, d) for u, v, d in self.graph.edges(data=True) if d["kind"] == kind]

    @property
    def meshes(self) -> list[str]:
        """Mesh names, in insertion order."""
        return [d["name"] for _, _, d in self._edges_of("mesh")]

    @property
    def shafts(self) -> list[str]:
        """Shaft names, in insertion order."""
        return [d["name"] for _, _, d in self._edges_of("shaft")]

    def edge(self, name: str) -> tuple[str, str, dict]:
        """``(a, b, attributes)`` of the element called ``name``."""
        for u, v, d in self.graph.edges(data=True):
            if d["name"] == name:
                return u, v, d
        raise TopologyError(f"no mesh or shaft named {name!r} (known: {self.meshes + self.shafts})")

    def iter_meshes(self) -> Iterator[tuple[str, str, dict]]:
        """``(driver, driven, attributes)`` of every mesh."""
        return iter(self._edges_of("mesh"))

    def iter_shafts(self) -> Iterator[tuple[str, str, dict]]:
        """``(a, b, attributes)`` of every shaft."""
        return iter(self._edges_of("shaft"))

    def coords(self, node: str) -> tuple[str, ...]:
        """The DOF coordinates a node carries (``()`` for ground)."""
        d = self.graph.nodes[node]
        if d["kind"] == "gear" and d["bearing"] == "rigid":
            return ("theta",)
        return _BODY_COORDS[d["kind"]]

    @property
    def dofs(self) -> list[str]:
        """DOF names in global order: nodes in insertion order, ``x, y, theta`` per gear."""
        return [f"{n}.{c}" for n in self.bodies for c in self.coords(n)]

    def copy(self) -> GearTrain:
        """An independent deep copy."""
        new = GearTrain.__new__(GearTrain)
        new.graph = copy.deepcopy(self.graph)
        return new

    # ------------------------------------------------------------------ modifying
    def set(self, component: str, field: str, value: Any) -> None:
        """Change one validated field of a node or element, e.g. ``set("p-g", "friction", 0.15)``.

        Bearing fields are addressed as ``"bearing.kx"``.
        """
        if component in self.graph and component != GROUND:
            d = self.graph.nodes[component]
            comp = f"{d['kind']} {component!r}"
            if field.startswith("bearing.") and d["kind"] == "gear":
                if not isinstance(d["bearing"], dict):
                    raise TopologyError(f"{comp} has no compliant bearing to set {field} on")
                b = dict(d["bearing"], **{field.split(".", 1)[1]: value})
                d["bearing"] = _bearing_value(comp, b)
                return
            keys = {k for k in d if k not in ("kind", "bearing")}
        else:
            _, _, d = self.edge(component)
            comp = f"{d['kind']} {component!r}"
            keys = {k for k in d if k not in ("kind", "name")}
        if field not in keys:
            raise TopologyError(f"{comp} has no field {field!r} (fields: {sorted(keys)})")
        d[field] = check_field(comp, field, value)

    def scale_bearings(self, factor: float) -> None:
        """Multiply every compliant bearing's stiffness by ``factor`` (> 0)."""
        factor = check_number("train", "bearing scale factor", factor)
        for g in self.gears:
            b = self.graph.nodes[g]["bearing"]
            if isinstance(b, dict):
                b["kx"] *= factor
                b["ky"] *= factor

    # ------------------------------------------------------------------ analysis
    def validate(self) -> None:
        """Check the whole train; raise :class:`~geartrain.errors.TopologyError` on errors.

        Called by every analysis before any numerics.
        """
        from .checks import check_train

        check_train(self)

    def assemble(self):
        """Numeric global matrices; see :func:`geartrain.assembly.assemble`."""
        from .assembly import assemble

        return assemble(self)

    def modes(self, **kwargs):
        """Natural frequencies and mode shapes; see :func:`geartrain.modes.modal_analysis`."""
        from .modes import modal_analysis

        return modal_analysis(self, **kwargs)
