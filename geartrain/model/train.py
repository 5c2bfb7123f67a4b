"""The gear train as a graph: the single source of truth for topology and parameters.

A :class:`GearTrain` wraps a :class:`networkx.MultiDiGraph`:

* nodes are bodies, with attribute ``kind`` (a body kind of the registry,
  :mod:`geartrain.components`: ``"gear"``, ``"inertia"`` ...) and that kind's fields;
  an optional ``fixed`` tuple lists coordinates held at zero (a gear on a rigid
  bearing has ``fixed=("x", "y")``). The reserved node :data:`GROUND` (kind
  ``"ground"``) has no DOFs and exists once an element ends on it.
* edges are elements, keyed by their unique name, with attributes ``kind`` (an element
  kind: ``"mesh"``, ``"shaft"``, ``"bearing"`` ...), ``name`` and that kind's fields. An
  edge runs from the element's first end to its second (driver to driven, a bearing's
  body to what supports it). Several elements may join the same pair of bodies.

Attribute dicts are plain data, so ``train.graph`` can be inspected with any networkx
tool. Build a train with the ``add_*`` methods (or the generic :meth:`GearTrain.add_body`
and :meth:`GearTrain.add_element`): they validate every field. Element lookups by name
are O(1), so building a train of E elements costs O(E).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any, NamedTuple

import networkx as nx

from geartrain.components import (
    DIMENSIONS,
    GROUND,
    KINDS,
    Kind,
    describe,
    in_dimension,
    inline_kind,
    is_inline,
)
from geartrain.components import kind as kind_of
from geartrain.errors import ParameterError, TopologyError
from geartrain.model import services
from geartrain.model.design import (
    DesignData,
    designed,
    keep_design,
)
from geartrain.model.housings import Housings
from geartrain.model.shorthands import Shorthands
from geartrain.quantities import values as quantities
from geartrain.quantities.units import check_units
from geartrain.quantities.validation import check_name, check_number

__all__ = ["GROUND", "Element", "GearTrain", "describe", "inline_kind", "is_inline"]


class Element(NamedTuple):
    """One element: its name, kind, the bodies at its ends (in the kind's role order)
    and its attributes (a read-only view: change a field with :meth:`GearTrain.set`)."""

    name: str
    kind: str
    ends: tuple[str, ...]
    attrs: Mapping


class GearTrain(Shorthands, DesignData, Housings):
    """A parallel-axis gear train: bodies joined by elements (meshes, shafts, bearings).

    Parameters
    ----------
    name : str, optional
        A label for reports.
    units : str, optional
        The unit system the train runs in (``"SI"``, ``"m-N-s"``, ``"mm-N-s"``,
        ``"in-lbf-s"``; :mod:`geartrain.quantities.units`); default (or ``""``) ``"SI"``. Bare
        numbers are in it; a value with a unit (``add_gear(mass="3 kg")``, a pint
        Quantity) is converted into it. An unknown name is a ParameterError.
    dimension : {"2d", "3d"}, optional
        The model: planar (default; x, y, theta per gear) or 3-D (x, y, z, theta_x,
        theta_y, theta per gear, helical meshes with their axial and tilting coupling,
        bearings with axial and moment stiffness: ``docs/three_d.md``).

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

    def __init__(self, name: str = "gear train", units: str = "", dimension: str = "2d"):
        system = check_units(str(name), units)
        if not isinstance(dimension, str) or dimension not in DIMENSIONS:
            raise ParameterError(
                f"train {str(name)!r}: dimension must be one of {list(DIMENSIONS)}, got "
                f"{dimension!r}"
            )
        self._graph = nx.MultiDiGraph(name=str(name), units=system)
        if dimension != "2d":  # a planar train's graph stays as it was
            self._graph.graph["dimension"] = dimension
        self._elements: dict[str, tuple[str, str]] = {}

    @property
    def dimension(self) -> str:
        """The model's dimension: ``"2d"`` (planar) or ``"3d"`` (``docs/three_d.md``)."""
        return self._graph.graph.get("dimension", "2d")

    def form_of(self, kind: str) -> Kind:
        """The form of the registered kind ``kind`` this train uses: the kind itself in
        a planar train, its 3-D form (:func:`geartrain.components.in_dimension`) in a
        3-D one.

        Parameters
        ----------
        kind : str
            A registered kind's name.

        Returns
        -------
        Kind
        """
        return in_dimension(kind_of(kind), self.dimension)

    # ------------------------------------------------------------------ properties
    @property
    def graph(self) -> nx.MultiDiGraph:
        """The train's graph, read-only: a frozen copy (writing to it, or to its
        attribute dicts, cannot change the train; change it through the train's
        methods: :meth:`add_body`, :meth:`add_element`, :meth:`set` ...)."""
        return nx.freeze(copy.deepcopy(self._graph))

    @property
    def frozen(self) -> bool:
        """Whether this train is a snapshot that refuses changes (:meth:`snapshot`)."""
        return self.__dict__.get("_frozen", False)

    @property
    def stale(self) -> bool:
        """Whether a declared drive has elements to place that were added since
        (:meth:`set_drive`); an analysis then reads a refreshed snapshot."""
        return bool(self._graph.graph.get("stale"))

    def snapshot(self) -> GearTrain:
        """The train as it is now, frozen: what a prepared system reads.

        The copy is independent of this train (changing one never changes the other)
        and refuses changes; a declared drive's pending placements
        (:meth:`set_drive`) are made on the copy, so reading never mutates this train.

        Returns
        -------
        GearTrain
            A frozen train (``self`` if this one is frozen already).
        """
        if self.frozen:
            return self
        snap = self.copy()
        if snap.stale:
            snap._refresh(check=False)
        snap._frozen = True
        snap._cache = {}  # what the numeric layer derives from it once (nothing can change)
        return snap

    def __getstate__(self) -> dict:
        # what a snapshot derived is rebuilt where it is used (a worker process), not
        # sent there: element groups hold the kinds, whose energies do not pickle
        state = self.__dict__.copy()
        if "_cache" in state:
            state["_cache"] = {}
        return state

    @property
    def cache(self) -> dict | None:
        """A frozen snapshot's store for what is derived from it once (its element
        groups, its assembled system); ``None`` for a writable train, whose numbers may
        change."""
        return self.__dict__.get("_cache") if self.frozen else None

    def _writable(self) -> None:
        if self.frozen:
            raise TopologyError(
                f"train {self.name!r} is a frozen snapshot of a prepared system: change "
                "the train it was made from (train.copy() gives a writable one)"
            )

    @property
    def name(self) -> str:
        """The train's label (reports, errors, train files)."""
        return self._graph.graph["name"]

    @property
    def units(self) -> str:
        """The unit system its bare numbers are in (``"SI"``, ``"in-lbf-s"`` ...)."""
        return self._graph.graph["units"]

    def __repr__(self) -> str:
        counts = []
        for k in KINDS.values():
            n = len(self.bodies_of(k.name) if k.is_body else self.names_of(k.name))
            if n:
                counts.append(f"{n} {k.plural or k.name}")
        return f"GearTrain({self.name!r}: {', '.join(counts) or 'empty'})"

    # ------------------------------------------------------------------ building
    def add_body(self, kind: str, name: str, *, fixed=(), inline=None, **fields) -> None:
        """Add a body of a registered body kind.

        Parameters
        ----------
        kind : str
            A body kind (``"gear"``, ``"inertia"`` ...).
        name : str
            Unique body name; its DOFs are ``name.<coord>``.
        fixed : tuple of str
            Coordinates held at zero (not DOFs).
        inline : dict, optional
            ``{key: value}`` for elements written inline (:attr:`FileForm.inline`):
            ``{"bearing": {"kx": ..., "ky": ...}}`` adds a bearing named ``name`` to
            ground, ``{"bearing": "rigid"}`` fixes the coordinates a bearing would
            support, ``None`` values add nothing; a kind with one required field takes
            a bare number (``{"torsion": 2e5}``; ``0`` adds nothing).
        **fields
            The kind's fields.
        """
        self._writable()
        self._kind(kind, body=True)
        check_name(kind, name)
        comp = describe(kind, name)
        fixed = _fixed_coords(comp, fixed)
        supports = []
        for key, value in (inline or {}).items():
            sk = inline_kind(key)
            if sk is None:
                raise TopologyError(f"{comp}: unknown field {key!r}")
            if isinstance(value, str) and value == "rigid":
                held = self.form_of(sk.name).coords[0]
                fixed = tuple(fixed) + tuple(c for c in held if c not in fixed)
            elif _is_zero(value):  # a bare 0: no support (``torsion = 0``: free)
                continue
            elif value is not None:
                supports.append((sk, _support_fields(sk, comp, value, self.units)))
        self._new_body(kind, name, fixed, fields)
        try:
            for sk, values in supports:
                self.add_element(sk.name, name, name=sk.file.inline_name.format(name), **values)
        except Exception:
            self._graph.remove_node(name)
            raise

    def _new_body(self, kind: str, name: str, fixed, fields: dict) -> None:
        k = self._kind(kind, body=True)
        check_name(kind, name)
        comp = describe(kind, name)
        if name == GROUND:
            raise TopologyError(f"{kind} name {GROUND!r} is reserved for the ground node")
        if name in self._graph:
            other = self._graph.nodes[name]["kind"]
            raise TopologyError(f"duplicate node name {name!r}: already used by a {other}")
        self._check_unknown(k, comp, fields)
        fields, tables = _split_tables(k, fields)
        given = dict(fields)
        fields, data, derived, geometry = designed(k, comp, fields, (), self.units)
        attrs = k.checked_fields(comp, fields, self.units)
        keep_design(k, attrs, data, derived, geometry, given)
        attrs.update(k.checked_tables(comp, tables, attrs))
        fixed = _fixed_coords(comp, fixed)
        coords = self.form_of(k.name).coords
        bad = [c for c in fixed if c not in coords]
        if bad:
            raise TopologyError(f"{comp}: cannot fix {bad}: its coordinates are {coords}")
        if fixed:
            attrs["fixed"] = fixed
        self._graph.add_node(name, kind=kind, **attrs)

    def add_element(self, kind: str, *ends: str, name: str | None = None, **fields) -> str:
        """Add an element of a registered element kind between bodies.

        Parameters
        ----------
        kind : str
            An element kind (``"mesh"``, ``"shaft"``, ``"bearing"`` ...).
        *ends : str
            The bodies joined, in the kind's role order (``driver, driven``); the end
            that may be ground (:attr:`Kind.ground_end`) defaults to :data:`GROUND`.
        name : str, optional
            Unique element name; default from the kind (``"driver-driven"``).
        **fields
            The kind's fields.

        Returns
        -------
        str
            The element's name.
        """
        self._writable()
        k = self._kind(kind, body=False)
        ends = tuple(ends)
        if len(ends) == len(k.ends) - 1 and k.ground_end == len(k.ends) - 1:
            ends = ends + (GROUND,)
        if len(ends) != len(k.ends):
            raise TopologyError(
                f"{kind}: takes {len(k.ends)} ends ({', '.join(k.ends)}), got {list(ends)}"
            )
        ends, housing_point = self._housing_end(k, ends)  # "h.p1": ground, coupled later
        for end in ends:
            if not isinstance(end, str):
                raise TopologyError(f"{kind}: body names must be strings, got {end!r}")
        if name is None:
            name = k.default_name.format(*ends)
        check_name(kind, name)
        if name == GROUND:
            raise TopologyError(f"{kind} name {GROUND!r} is reserved for the ground node")
        comp = describe(kind, name)
        if name in self._elements:
            a, b = self._elements[name]
            other = self._graph.edges[a, b, name]["kind"]
            raise TopologyError(f"duplicate element name {name!r} ({other} {a}-{b})")
        self._check_ends(k, comp, ends)
        if housing_point is not None:
            self._attach(name, housing_point, check=True)
        ends_attrs = tuple((e, self._graph.nodes[e]) for e in ends if e != GROUND)
        self._check_unknown(k, comp, fields)
        fields, tables = _split_tables(k, fields)
        given = dict(fields)
        fields, data, derived, geometry = designed(k, comp, fields, ends_attrs, self.units)
        attrs = k.checked_fields(comp, fields, self.units)
        keep_design(k, attrs, data, derived, geometry, given)
        attrs.update(k.checked_tables(comp, tables, attrs))
        if GROUND in ends and GROUND not in self._graph:
            self._graph.add_node(GROUND, kind="ground")
        self._graph.add_edge(ends[0], ends[1], key=name, kind=kind, name=name, **attrs)
        self._elements[name] = (ends[0], ends[1])
        if housing_point is not None:
            self._attach(name, housing_point)
        if self.drive is not None:  # the kinematics changed: place the meshes again
            self._graph.graph["stale"] = True
        return name

    @staticmethod
    def _kind(kind: str, body: bool) -> Kind:
        k = kind_of(kind)
        if k.is_body != body:
            what = "body" if body else "element"
            raise TopologyError(f"{kind!r} is not a {what} kind")
        return k

    @staticmethod
    def _check_unknown(k: Kind, comp: str, fields: Mapping) -> None:
        known = set(k.field_names) | set(k.design.keys if k.design is not None else ())
        unknown = sorted(set(fields) - known - set(k.table_names))
        if unknown:
            data = f"; design data: {list(k.design.keys)}" if k.design is not None else ""
            tables = f"; tables: {list(k.table_names)}" if k.tables else ""
            raise TopologyError(
                f"{comp}: unknown field(s) {unknown}; {k.name} fields: {list(k.field_names)}"
                + data
                + tables
            )

    def _check_ends(self, k: Kind, comp: str, ends: tuple[str, ...]) -> None:
        for i, end in enumerate(ends):
            if end == GROUND:
                if k.ground_end != i:
                    where = (
                        f"its {k.ends[k.ground_end]} end" if k.ground_end is not None else "none"
                    )
                    raise TopologyError(
                        f"{comp}: its {k.ends[i]} cannot be {GROUND!r} (ground may be {where})"
                    )
                continue
            if end not in self._graph:
                known = ", ".join(repr(n) for n in self.bodies) or "none yet"
                raise TopologyError(f"{comp}: unknown node {end!r} (known nodes: {known})")
        for i, end in enumerate(ends):
            if end == GROUND:
                continue
            body = kind_of(self._graph.nodes[end]["kind"])
            if not _fits(k, i, body):  # (planar forms: a 3-D form adds to both alike)
                fits = [b.name for b in KINDS.values() if b.is_body and _fits(k, i, b)]
                every = [
                    [b.name for b in KINDS.values() if b.is_body and _fits(k, j, b)]
                    for j in range(len(k.ends))
                ]
                if len(fits) == 1 and all(f == fits for f in every):
                    rule = f"{k.plural or k.name} join {len(k.ends)} {fits[0]}s".replace(
                        "join 2 ", "join two "
                    )
                else:
                    rule = (
                        f"the {k.ends[i]} of {_article(k.name)} {k.name} is "
                        f"{_article(fits[0]) if fits else 'a'} {' or '.join(fits) or 'body'}"
                    )
                takes = [
                    e.plural or e.name
                    for e in KINDS.values()
                    if not e.is_body and any(_fits(e, j, body) for j in range(len(e.ends)))
                ]
                also = f" ({_article(body.name)} {body.name} takes {', '.join(takes)})"
                raise TopologyError(
                    f"{comp}: {end!r} is {_article(body.name)} {body.name} node; {rule}"
                    + (also if takes else "")
                )
        if len(set(ends)) < len(ends):
            raise TopologyError(f"{comp}: joins node {ends[0]!r} to itself")
        if k.unique_pair:
            a, b = ends[0], ends[1]
            for u, v in ((a, b), (b, a)):
                for other, d in (self._graph.get_edge_data(u, v) or {}).items():
                    if KINDS[d["kind"]].unique_pair:
                        rivals = " or ".join(x.name for x in KINDS.values() if x.unique_pair)
                        raise TopologyError(
                            f"{comp}: {a!r} and {b!r} are already joined by {d['kind']} "
                            f"{other!r}; a pair of bodies takes one {rivals} (a shaft joins "
                            "coaxial bodies, a mesh gears on parallel axes)"
                        )

    # ------------------------------------------------------------------ queries
    def bodies_of(self, kind: str) -> list[str]:
        """Body names of ``kind``, in insertion order.

        Parameters
        ----------
        kind : str
            A body kind (``"gear"``, ``"inertia"``, ``"ring"``, ``"carrier"`` ...).

        Returns
        -------
        list of str
            The names (empty if there is none).
        """
        return [n for n, d in self._graph.nodes(data=True) if d["kind"] == kind]

    @property
    def bodies(self) -> list[str]:
        """Every node that carries DOFs, in insertion order."""
        return [n for n, d in self._graph.nodes(data=True) if d["kind"] != "ground"]

    def body(self, name: str) -> Mapping:
        """The attribute dict of body ``name``.

        Parameters
        ----------
        name : str
            A body's name (not :data:`GROUND`).

        Returns
        -------
        Mapping
            Its attributes (``kind``, its fields, ``fixed`` ...), a read-only view:
            change a field with :meth:`set`.

        Raises
        ------
        TopologyError
            If there is no such body.
        """
        if name == GROUND or name not in self._graph:
            raise TopologyError(f"no body named {name!r} (known: {self.bodies})")
        return MappingProxyType(self._graph.nodes[name])

    def elements(self, kind: str | None = None) -> list[Element]:
        """Every element (of ``kind``), in graph order (by first end, then insertion).

        Parameters
        ----------
        kind : str, optional
            An element kind (``"mesh"``, ``"bearing"`` ...); default None: every kind.

        Returns
        -------
        list of Element
            ``(name, kind, ends, attrs)`` of each.
        """
        out = []
        for a, b, name, d in self._graph.edges(keys=True, data=True):
            if kind is None or d["kind"] == kind:
                out.append(Element(name, d["kind"], (a, b), MappingProxyType(d)))
        return out

    def inventory(self) -> dict[str, list[tuple[str, tuple[str, ...], Mapping]]]:
        """Every component by kind, read in one pass: ``{kind: [(name, ends, attrs)]}``,
        bodies (``ends = (name,)``) in insertion order, elements in graph order; the
        attributes read-only. What assembly groups.

        Returns
        -------
        dict
        """
        out: dict[str, list] = {}
        for n, d in self._graph.nodes(data=True):
            if d["kind"] != "ground":
                out.setdefault(d["kind"], []).append((n, (n,), MappingProxyType(d)))
        for a, b, name, d in self._graph.edges(keys=True, data=True):
            out.setdefault(d["kind"], []).append((name, (a, b), MappingProxyType(d)))
        return out

    def names_of(self, kind: str) -> list[str]:
        """Element names of ``kind``, in graph order.

        Parameters
        ----------
        kind : str
            An element kind (``"mesh"``, ``"shaft"``, ``"bearing"`` ...).

        Returns
        -------
        list of str
            The names (empty if there is none).
        """
        return [e.name for e in self.elements(kind)]

    def element(self, name: str) -> Element:
        """The element called ``name`` (O(1)).

        Parameters
        ----------
        name : str
            The element's name.

        Returns
        -------
        Element
            Its ``(name, kind, ends, attrs)``; ``attrs`` is a read-only view.

        Raises
        ------
        TopologyError
            If there is no such element.
        """
        try:
            a, b = self._elements[name]
        except (KeyError, TypeError):
            raise TopologyError(
                f"no element named {name!r} (known: {list(self._elements)})"
            ) from None
        d = self._graph.edges[a, b, name]
        return Element(name, d["kind"], (a, b), MappingProxyType(d))

    def has_element(self, name: str) -> bool:
        """Whether the train has an element called ``name``.

        Parameters
        ----------
        name : str
            An element name (anything else is not one: False).

        Returns
        -------
        bool
        """
        return isinstance(name, str) and name in self._elements

    def edge(self, name: str) -> tuple[str, str, dict]:
        """The ends and attributes of the element called ``name``.

        Parameters
        ----------
        name : str
            The element's name.

        Returns
        -------
        tuple of (str, str, dict)
            ``(a, b, attributes)``: its first and second end and its attribute dict.
        """
        e = self.element(name)
        return e.ends[0], e.ends[1], e.attrs

    def inline_element(self, body: str, kind: Kind) -> Element | None:
        """The element of ``kind`` that is ``body``'s inline support.

        Parameters
        ----------
        body : str
            A body's name.
        kind : Kind
            An element kind written inline (:func:`inline_kind`, e.g. the bearing's).

        Returns
        -------
        Element or None
            The element named after the body, to ground (what ``bearing = {...}`` in
            its table makes), or None if it has none.
        """
        name = kind.file.inline_name.format(body)
        if not self.has_element(name):
            return None
        e = self.element(name)
        return e if e.kind == kind.name and is_inline(kind, e.name, e.ends) else None

    def coords(self, node: str) -> tuple[str, ...]:
        """The DOF coordinates a node carries.

        Parameters
        ----------
        node : str
            A node's name (a body, or :data:`GROUND`).

        Returns
        -------
        tuple of str
            Its kind's coordinates less the fixed ones (``("x", "y", "theta")`` for a
            free gear); ``()`` for ground.
        """
        d = self._graph.nodes[node]
        if d["kind"] == "ground":
            return ()
        fixed = d.get("fixed", ())
        return tuple(c for c in self.form_of(d["kind"]).coords if c not in fixed)

    @property
    def dofs(self) -> list[str]:
        """DOF names in global order: bodies in insertion order, each kind's coordinates
        in its own order (``x, y, theta`` for a gear)."""
        return [f"{n}.{c}" for n in self.bodies for c in self.coords(n)]

    def copy(self) -> GearTrain:
        """An independent deep copy.

        Returns
        -------
        GearTrain
            A train with a deep copy of the graph: editing one leaves the other.
        """
        new = GearTrain.__new__(GearTrain)
        new._graph = copy.deepcopy(self._graph)
        new._elements = dict(self._elements)
        return new

    # ------------------------------------------------------------------ modifying
    def resolve(self, component: str, field: str) -> tuple[str, str, str]:
        """Where ``(component, field)`` lives: ``("body" or "element", name, field)``.

        A body's inline support is addressed through the body, ``("p1", "bearing.kx")``.
        A name used by both a body and an element resolves to the one with the field.

        Parameters
        ----------
        component : str
            A body or element name.
        field : str
            One of its kind's fields (``"bearing.kx"`` for a body's inline support).

        Returns
        -------
        tuple of (str, str, str)
            ``(role, name, field)``: ``"body"`` or ``"element"``, the name of the one
            that holds the field, and the field's name there.

        Raises
        ------
        TopologyError
            Naming the component and its fields if there is no such field.
        """
        if not isinstance(component, str) or not isinstance(field, str):
            raise TopologyError(
                f"a field is addressed as (component, field) strings, got {(component, field)!r}"
            )
        if component in self._graph and component != GROUND:
            d = self._graph.nodes[component]
            k = kind_of(d["kind"])
            head, _, rest = field.partition(".")
            sk = inline_kind(head) if rest else None
            if sk is not None:
                if self.inline_element(component, sk) is None:
                    raise TopologyError(
                        f"{describe(k.name, component)} has no compliant {head} to set {field} on"
                    )
                if rest not in sk.field_names:
                    raise TopologyError(
                        f"{describe(k.name, component)}: {head} has no field {rest!r} "
                        f"(fields: {list(sk.field_names)})"
                    )
                return ("element", sk.file.inline_name.format(component), rest)
            if field in k.field_names:
                return ("body", component, field)
            other = (
                self._graph.edges[self._elements[component] + (component,)]
                if (self.has_element(component))
                else None
            )
            if other is None or field not in kind_of(other["kind"]).field_names:
                raise TopologyError(
                    f"{describe(k.name, component)} has no field {field!r} "
                    f"(fields: {sorted(k.field_names)})"
                )
        e = self.element(component)
        k = kind_of(e.kind)
        if field not in k.field_names:
            raise TopologyError(
                f"{describe(k.name, component)} has no field {field!r} "
                f"(fields: {sorted(k.field_names)})"
            )
        return ("element", component, field)

    def attrs_of(self, role: str, name: str) -> Mapping:
        """The attributes of a body or element, as :meth:`resolve` names it.

        Parameters
        ----------
        role : {"body", "element"}
            Which one ``name`` is.
        name : str
            Its name.

        Returns
        -------
        Mapping
            A read-only view of its attributes (change fields with :meth:`set`, which
            validates them).
        """
        return MappingProxyType(self._attrs(role, name))

    def _attrs(self, role: str, name: str) -> dict:
        """The live attribute dict: for the train's own writers only."""
        if role == "body":
            return self._graph.nodes[name]
        a, b = self._elements[name]
        return self._graph.edges[a, b, name]

    def check(self, component: str, field: str, value: Any) -> float:
        """Validate a new value of ``(component, field)`` without setting it.

        Parameters
        ----------
        component : str
            A body or element name.
        field : str
            One of its kind's fields (``"bearing.kx"`` for an inline support).
        value
            The candidate value: a bare number in the train's ``units`` or a value
            with a unit.

        Returns
        -------
        float or str
            The value as :meth:`set` would store it (converted into the train's
            units; ``"rigid"`` where the field allows it).

        Raises
        ------
        ParameterError
            Naming the component and the field, if the value is not allowed.
        """
        role, name, fname = self.resolve(component, field)
        d = self._attrs(role, name)
        return kind_of(d["kind"]).field(fname).check(describe(d["kind"], name), value, self.units)

    def set(self, component: str, field: str, value: Any) -> None:
        """Change one validated field of a body or element, e.g.
        ``set("p-g", "friction", 0.15)``; a body's inline bearing is ``("p", "bearing.kx")``.

        Design data may be changed too (``set("p", "position", (0.0, 0.13))``,
        ``set("g", "face_width", 0.05)``, ``set("p-g", "driver_sense", -1)``): what
        they derive follows, on the component and on every element that reads its
        body (a mesh's angle, stiffness and contact ratio). Setting a derived field
        makes it given (it is written to a train file from then on); the other derived
        fields follow it (a given ``base_radius`` moves the mesh's LOA angle). On an
        error nothing changes. A table (:attr:`Kind.tables`, a mesh's ``variation``)
        is set the same way, or removed with ``None``.

        Parameters
        ----------
        component : str
            A body or element name.
        field : str
            One of its kind's fields (``"bearing.kx"`` for an inline support),
            design-data keys or tables.
        value
            The new value: a bare number in the train's ``units``, or a value with a
            unit (``"50 mm"``, a pint Quantity); design data are stored in SI
            (``None`` removes a design-data key or a table).
        """
        self._writable()
        d = self._table_owner(component, field)
        if d is not None:
            k = kind_of(d["kind"])
            if value is None:
                d.pop(field, None)
            else:
                d[field] = k.table(field).parse(describe(k.name, component), value, d)
            return
        if self._set_token(component, field, value):  # ste = {model = "contact", ...}
            return
        target = self._design_target(component, field)
        if target is not None:
            role, name = target
            d = self._attrs(role, name)
            before = self._snapshot([(role, name)] + self._readers(role, name))
            try:
                data = d.setdefault("design", {})
                if value is None:
                    data.pop(field, None)
                else:  # in SI, as design data are stored (a bare number: the train's system)
                    k = kind_of(d["kind"])
                    given = {field: copy.deepcopy(value)}
                    comp = describe(k.name, name)
                    data |= quantities.design_to_si(comp, given, k.design.dims, self.units)
                self._rederive(role, name)
            except Exception:
                self._restore(before)
                raise
            return
        role, name, fname = self.resolve(component, field)
        d = self._attrs(role, name)
        k = kind_of(d["kind"])
        checked = k.field(fname).check(describe(d["kind"], name), value, self.units)
        before = self._snapshot([(role, name)] + self._readers(role, name))
        try:
            d[fname] = checked
            if fname in d.get("derived", {}):  # now given: no longer derived (nor its token)
                del d["derived"][fname]
                d.get("design", {}).pop(fname, None)
            if "given" in d and fname in k.design.derives and fname not in d["given"]:
                d["given"] = sorted([*d["given"], fname])
            self._rederive(role, name)
        except Exception:
            self._restore(before)
            raise

    def _table_owner(self, component: str, field: str) -> dict | None:
        """The attributes of the body or element ``component`` if ``field`` is one of
        its kind's tables, else None."""
        if not isinstance(component, str) or not isinstance(field, str):
            return None
        owners = []
        if component in self._graph and component != GROUND:
            owners.append(self._graph.nodes[component])
        if self.has_element(component):
            owners.append(self._attrs("element", component))
        for d in owners:
            if field in kind_of(d["kind"]).table_names:
                return d
        return None

    def table(self, component: str, name: str) -> dict | None:
        """The table ``name`` (a mesh's ``variation``) of a body or element.

        Parameters
        ----------
        component : str
            A body or element name.
        name : str
            One of its kind's tables (``"variation"``, ``"ste_orders"``,
            ``"torque_orders"`` ...).

        Returns
        -------
        dict or None
            A copy of the table as normalised, or None if the component has none.

        Raises
        ------
        TopologyError
            If the component's kind has no table ``name``.
        """
        d = self._table_owner(component, name)
        if d is None:
            raise TopologyError(f"{component!r} has no table {name!r}")
        value = d.get(name)
        return copy.deepcopy(value) if value is not None else None

    def scale(self, tag: str, factor: float) -> None:
        """Multiply every field tagged ``tag`` (:attr:`Kind.scale_tags`) in place.

        Parameters
        ----------
        tag : str
            A scale tag of the kinds (``"bearing"``: every bearing stiffness); fields
            that are ``"rigid"`` stay rigid.
        factor : float
            The factor, > 0 and finite.
        """
        self._writable()
        factor = check_number("train", f"{tag} scale factor", factor)
        for e in self.elements():
            for f in kind_of(e.kind).scale_tags.get(tag, ()):
                if not isinstance(e.attrs[f], str):  # "rigid" stays rigid
                    self._attrs("element", e.name)[f] *= factor

    # ------------------------------------------------------------------ analysis
    def validate(self, groups=None) -> None:
        """Check the whole train; raise :class:`~geartrain.errors.TopologyError` on errors.

        Called by every analysis before any numerics.

        Parameters
        ----------
        groups : optional
            The train's element groups (:func:`~geartrain.numeric.assembly.element_groups`),
            if the caller has them: saves building them twice. Default None: built here.

        Raises
        ------
        TopologyError
            Naming the component, for a train that cannot be analysed.
        """
        services.use("check_train")(self, groups)

    def assemble(self):
        """Numeric global matrices; see :func:`geartrain.numeric.assembly.assemble`.

        Returns
        -------
        System
            The numeric global model: DOF names and the global, DOF-indexed mass,
            stiffness and element damping matrices ``M``, ``K``, ``C`` (in the train's
            units), with the element groups for loads and outputs.
        """
        return services.use("assemble")(self)

    def modes(self, input: str | None = None, rpm: float | None = None, **kwargs):
        """Natural frequencies and mode shapes; see :func:`geartrain.analysis.modes.modal_analysis`.

        With ``input`` and ``rpm`` (the body driven and its speed): the modes at that
        speed, gyroscopic where planetary carriers turn, a
        :class:`~geartrain.analysis.speed_modes.SpeedModes`; see
        :func:`geartrain.analysis.speed_modes.modes_at_speed`.

        Parameters
        ----------
        input : str, optional
            The body driven (with ``rpm``); default None: the modes at standstill.
        rpm : float, optional
            Its speed, rev/min (with ``input``).
        **kwargs
            Passed on: ``rigid_tol`` (:func:`~geartrain.analysis.modes.modal_analysis`),
            the fraction of the largest omega^2 below which a flexible mode is
            reported with a warning.

        Returns
        -------
        Modes or SpeedModes
            The modes at standstill, or at the speed.
        """
        if input is None and rpm is None:
            return services.use("modes")(self, **kwargs)
        return services.use("modes_at_speed")(self, input=input, rpm=rpm, **kwargs)

    def speeds(self, input: str, rpm: float):
        """The steady speed of every body (rpm, signed in the common sense) and each
        mesh's frequency when body ``input`` turns at ``rpm``; see
        :func:`geartrain.numeric.kinematics.speeds`.

        Parameters
        ----------
        input : str
            The driving body.
        rpm : float
            Its speed, rev/min (signed: positive counter-clockwise seen from +z).

        Returns
        -------
        Speeds
            ``s[body]`` is a body's speed (rpm, signed); ``s.mesh_hz`` each mesh's
            frequency (Hz; None where neither gear has teeth), ``s.ratios`` the
            speed ratios to the input.

        Examples
        --------
        >>> import geartrain as gt
        >>> t = gt.GearTrain("pair")
        >>> t.add_gear("p", mass=1, inertia=2e-4, base_radius=0.02, bearing="rigid", teeth=20)
        >>> t.add_gear("g", mass=2, inertia=4e-3, base_radius=0.06, bearing="rigid", teeth=60)
        >>> t.add_mesh("p", "g", stiffness=2e8)
        >>> s = t.speeds(input="p", rpm=1500)
        >>> round(s["g"], 6), s.mesh_hz["p-g"]
        (-500.0, 500.0)
        """
        return services.use("speeds")(self, input, rpm)


def _split_tables(k: Kind, values: dict) -> tuple[dict, dict]:
    """``(fields and design data, tables)`` of the keywords ``values``."""
    names = set(k.table_names)
    return (
        {n: v for n, v in values.items() if n not in names},
        {n: v for n, v in values.items() if n in names},
    )


def _fits(k: Kind, i: int, body: Kind) -> bool:
    """Whether a body of kind ``body`` can be end ``i`` of an element of kind ``k``: it
    is of a kind accepted there (:attr:`Kind.end_kinds`), and it has the coordinates
    the element uses there and the fields it reads."""
    if k.end_kinds and k.end_kinds[i] is not None and body.name not in k.end_kinds[i]:
        return False
    return all(c in body.coords for c in k.coords[i]) and all(
        p.field in body.field_names for p in k.params.values() if p.end == i
    )


def _article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"


def _is_zero(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and value == 0


def _fixed_coords(comp: str, fixed: Any) -> tuple[str, ...]:
    """``fixed`` as a tuple of coordinate names: one name, or a list or tuple of them."""
    if isinstance(fixed, str):
        return (fixed,)
    if isinstance(fixed, (tuple, list)) and all(isinstance(c, str) for c in fixed):
        return tuple(fixed)
    raise TopologyError(
        f"{comp}: fixed must be a coordinate name or a list of them, got "
        f"{type(fixed).__name__} {fixed!r}"
    )


def _support_fields(sk: Kind, comp: str, support: Any, units: str) -> dict:
    """An inline support value as the support kind's fields (values with a unit
    converted into the train's system ``units``)."""
    names = [f.name for f in sk.fields if f.required]
    table = "{" + ", ".join(f"{n!r}: ..." for n in names) + "}"
    shape = f"{table}, ({', '.join(names)}), 'rigid' or None"
    if len(names) == 1:
        shape = f"a number ({names[0]}; 0: none), {shape}"
    if len(names) == 1 and (
        (isinstance(support, (int, float)) and not isinstance(support, bool))
        or quantities.is_quantity(support)
    ):  # a bare number or a value with a unit: the one required field
        values = {names[0]: support}
    elif isinstance(support, Mapping):
        design = set(sk.design.keys) if sk.design is not None else set()
        if design & set(support):
            # design data (a 3-D bearing's whole ``matrix``): the element derives and
            # checks its fields when it is added, as a [[bearings]] table's
            return dict(support)
        unknown = sorted(set(support) - set(sk.field_names))
        if unknown:
            raise TopologyError(
                f"{comp}: {sk.file.inline} has unknown field(s) {unknown}; expected "
                f"{', '.join(names)} and optional "
                f"{', '.join(f.name for f in sk.fields if not f.required)}"
            )
        missing = sorted(set(names) - set(support))
        if missing:
            raise TopologyError(f"{comp}: {sk.file.inline} is missing {missing}")
        values = dict(support)
    elif isinstance(support, (tuple, list)) and len(support) == len(names):
        values = dict(zip(names, support))
    else:
        raise TopologyError(f"{comp}: {sk.file.inline} must be {shape}, got {support!r}")
    try:
        return sk.checked_fields(comp, values, units)
    except ParameterError as err:
        # name the field as the user wrote it: bearing.kx
        raise ParameterError(
            str(err).replace(f"{comp}: ", f"{comp}: {sk.file.inline}.", 1)
        ) from None
