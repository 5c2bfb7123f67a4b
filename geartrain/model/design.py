"""Design data and the drive: what a designed component derives, and what a declared
drive places.

A component given its design data (teeth, module, face width, positions:
:class:`~geartrain.components.base.Design`) keeps them and derives its fields from
them; a body's change re-derives the elements that read it (a mesh's angle and
stiffness), and a declared drive (:meth:`DesignData.set_drive`) gives each mesh between
positioned gears its loaded flank from the kinematics (``docs/design_data.md``).
:class:`DesignData` is the part of :class:`~geartrain.model.train.GearTrain` that does
this; the kinematics it needs is a service of the numeric layer
(:mod:`geartrain.model.services`).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from typing import Any

from geartrain.components import GROUND, Kind, describe
from geartrain.components import kind as kind_of
from geartrain.errors import GearTrainWarning, ParameterError, TopologyError
from geartrain.model import services
from geartrain.quantities import values as quantities


class DesignData:
    """Design data and the drive of a train (mixed into
    :class:`~geartrain.model.train.GearTrain`, whose graph and accessors it uses)."""

    def _design_target(self, component: str, field: str) -> tuple[str, str] | None:
        """``(role, name)`` if ``field`` is a design-data key of ``component``'s kind."""
        if not isinstance(component, str) or not isinstance(field, str):
            return None
        if component in self._graph and component != GROUND:
            k = kind_of(self._graph.nodes[component]["kind"])
            if k.design is not None and field in k.design.keys:
                return ("body", component)
        if self.has_element(component):
            k = kind_of(self.element(component).kind)
            if k.design is not None and field in k.design.keys:
                return ("element", component)
        return None

    def _set_token(self, component: str, field: str, value: Any) -> bool:
        """``set()`` of a field to a token of its kind's design (a mesh's ``ste = {
        model = "contact", torque = ... }``): the table becomes design data (in SI, as
        loading keeps it) and the component derives again; a plain value given to a
        field that held a token drops the token (its derived series goes with it) and
        is set as any field. True when the token was set here.

        Parameters
        ----------
        component, field : str
        value : Any

        Returns
        -------
        bool
        """
        if not isinstance(component, str) or not self.has_element(component):
            return False
        d = self._attrs("element", component)
        k = kind_of(d["kind"])
        if k.design is None or field not in k.design.tokens or field in k.design.derives:
            return False
        data = d.get("design") or {}
        if not k.design.is_token(field, value):
            if value is not None and field in data:  # back to a plain value
                comp = describe(k.name, component)
                checked = k.field(field).check(comp, value, self.units)
                self._retoken(component, field, None, checked)
                return True
            return False
        comp = describe(k.name, component)
        token = {field: copy.deepcopy(value)}
        given = quantities.design_to_si(comp, token, k.design.dims, self.units)
        self._retoken(component, field, given[field], k.field(field).default_value)
        return True

    def _retoken(self, name: str, field: str, token: Any, plain: Any) -> None:
        """Give element ``name``'s ``field`` the design token ``token`` (None: none) and
        the field value ``plain``, derive it again; on an error nothing changes."""
        d = self._attrs("element", name)
        before = self._snapshot([("element", name)])
        try:
            data = d.setdefault("design", {})
            if token is None:
                data.pop(field, None)
            else:
                data[field] = token
            d[field] = plain
            self._rederive("element", name)
            for table in kind_of(d["kind"]).tables:  # a table that reads what went
                if d.get(table.name) is not None:
                    table.parse(describe(d["kind"], name), d[table.name], d)
        except Exception:
            self._restore(before)
            raise

    def _readers(self, role: str, name: str) -> list[tuple[str, str]]:
        """The elements whose derivation reads the body ``name`` (none for an element)."""
        if role != "body":
            return []
        return [
            ("element", e.name)
            for e in self.elements()
            if name in e.ends and kind_of(e.kind).design is not None
        ]

    def _snapshot(self, items) -> list:
        return [(self._attrs(r, n), copy.deepcopy(dict(self._attrs(r, n)))) for r, n in items]

    @staticmethod
    def _restore(snapshot) -> None:
        for d, saved in snapshot:
            d.clear()
            d.update(saved)

    def _rederive(self, role: str, name: str) -> None:
        """Derive ``(role, name)`` again from its design data, and then every element
        that reads it (a body's meshes), with the declared drive's senses."""
        items = [(role, name)] + self._readers(role, name)
        items = [(r, n) for r, n in items if kind_of(self._attrs(r, n)["kind"]).design]
        if not items:  # nothing designed: a plain train's set() stays a plain set
            return
        drive = {}
        if self.drive is not None and any(_drive_hook(self._attrs(*i)["kind"]) for i in items):
            drive = self._drive_data(check=False)
        for r, n in items:
            self._rederive_one(r, n, drive.get(n))

    def _rederive_one(self, role: str, name: str, extra: dict | None = None) -> None:
        d = self._attrs(role, name)
        k = kind_of(d["kind"])
        if k.design is None:
            return
        comp = describe(k.name, name)
        ends = ()
        if role == "element":
            ends = tuple((b, self._graph.nodes[b]) for b in self._elements[name] if b != GROUND)
        data = copy.deepcopy(d.get("design", {}))
        if not data and not k.design.wanted_by(ends) and "derived" not in d:
            return
        given = d.get("given")
        if given is None:  # never designed: those off their defaults were given
            given = [
                f for f in k.design.derives if k.field(f).required or d[f] != k.field(f).default
            ]
        previous = d.get("derived", {})
        fields = {f: d[f] for f in k.field_names if f not in k.design.derives or f in given}
        work = {**data, **(extra or {})}
        derived, geometry = _derive_si(k, comp, work, fields, ends, self.units)
        for key in data:  # derive normalises some (a position as floats)
            data[key] = work[key]
        for f in previous:  # derived before, not now (a position removed): its default
            if f not in derived and not k.field(f).required:
                d[f] = k.field(f).default_value
        for f, x in derived.items():
            d[f] = k.field(f).check(comp, x, self.units)
        if data or derived or geometry:
            d["design"] = data
            d["derived"] = {f: d[f] for f in derived}
            d["geometry"] = dict(geometry)
            d["given"] = sorted(given)
        else:
            for key in DESIGN_ATTRS:
                d.pop(key, None)

    @property
    def drive(self) -> tuple[str, int] | None:
        """The declared drive ``(input body, sense)`` (:meth:`set_drive`), or ``None``."""
        d = self._graph.graph.get("drive")
        return None if d is None else (d[0], d[1])

    def set_drive(self, input: str | None, sense: int = 1) -> None:
        """Declare the body that drives the train and its sense of rotation (+1
        counter-clockwise seen from +z, -1 clockwise): every mesh between positioned
        gears that gives no ``driver_sense`` of its own then takes its loaded flank
        from the kinematics (``docs/design_data.md``, *The drive*): the end nearer the
        input drives, in the sense :meth:`speeds` gives it (relative to a carrier for
        planets). ``None`` removes the drive (each mesh's own ``driver_sense``, default
        +1, again). Elements added later are placed at the next analysis.

        Parameters
        ----------
        input : str or None
            The driving body (a motor inertia, a gear ...); ``None``: no drive.
        sense : {+1, -1}
            Its sense of rotation.

        Raises
        ------
        TopologyError
            An unknown input body, or kinematics that cannot drive the train from it.
        ParameterError
            A sense other than +1 or -1, or a mesh whose driving end the kinematics
            cannot tell (a loop; one that does not turn): it needs its own
            ``driver_sense``.
        """
        self._writable()
        where = f"train {self.name!r}"
        if input is not None:
            if not isinstance(input, str) or input == GROUND or input not in self._graph:
                raise TopologyError(
                    f"{where}: drive: unknown input body {input!r} (bodies: "
                    f"{', '.join(repr(b) for b in self.bodies)})"
                )
            if isinstance(sense, bool) or sense not in (1, -1):
                raise ParameterError(f"{where}: drive sense must be +1 or -1, got {sense!r}")
        old = self._graph.graph.get("drive")
        items = [("element", e.name) for e in self.elements() if _drive_hook(e.kind)]
        before = self._snapshot(items)
        try:
            if input is None:
                self._graph.graph.pop("drive", None)
            else:
                self._graph.graph["drive"] = (input, int(sense))
            self._refresh(check=True)
        except Exception:
            self._restore(before)
            if old is None:
                self._graph.graph.pop("drive", None)
            else:
                self._graph.graph["drive"] = old
            raise

    def refresh(self) -> None:
        """Place what a declared drive places (:meth:`set_drive`) if elements were
        added since; analyses call it before reading the fields."""
        if self._graph.graph.get("stale"):
            self._refresh(check=False)

    def _refresh(self, check: bool) -> None:
        import warnings

        self._graph.graph.pop("stale", None)  # first: kinematics reads the groups
        try:
            with warnings.catch_warnings():
                # the validation of the kinematics: its warnings are the analyses' to give
                warnings.simplefilter("ignore", GearTrainWarning)
                senses = self._drive_data(check)
            for e in self.elements():
                if _drive_hook(e.kind):
                    self._rederive_one("element", e.name, senses.get(e.name))
        except Exception:
            self._graph.graph["stale"] = True
            raise

    def _drive_data(self, check: bool) -> dict:
        """``{element: design data}`` that the declared drive gives (:attr:`Design.drive`)."""
        if self.drive is None:
            return {}
        drive_senses = services.use("drive_senses")
        source, sense = self.drive
        try:
            found = drive_senses(self, source, sense, check=check)
        except TopologyError as err:
            raise TopologyError(f"drive from {source!r} ({sense:+d}): {err}") from None
        out = {}
        for e in self.elements():
            k = kind_of(e.kind)
            if not _drive_hook(e.kind) or e.name not in found:
                continue
            ends = [self._graph.nodes[b] for b in e.ends if b != GROUND]
            placed = len(ends) == len(k.ends) and all(
                all(key in (a.get("design") or {}) for key in k.design.from_ends) for a in ends
            )
            own = e.attrs.get("design") or {}
            keys = k.design.drive(0, 1)
            if not placed or any(key in own for key in keys):
                continue
            end, s = found[e.name]
            if end is None or s == 0:
                why = (
                    "both its ends are equally near the input (a loop)"
                    if end is None
                    else f"its driving end {e.ends[end]!r} does not turn"
                )
                raise ParameterError(
                    f"{describe(k.name, e.name)}: the drive from {source!r} cannot tell its "
                    f"loaded flank: {why}; give it {', '.join(keys)}"
                )
            out[e.name] = k.design.drive(end, s)
        return out

    def derived(self, name: str) -> dict:
        """What a body or element derived from its design data: the derived fields and
        further geometry, e.g. a gear's ``base_radius``, ``mass``, ``inertia``,
        ``root_diameter`` ...; a ``stiffness="iso6336"`` mesh's ``stiffness``,
        ``eps_alpha`` (transverse contact ratio), ``eps_beta``, ``center_distance``,
        ``alpha_wt`` (degrees), ``c_gamma_alpha`` (N/(mm um)).

        Parameters
        ----------
        name : str
            A body or element name.

        Returns
        -------
        dict
            The derived fields (in the train's units) and the further geometry (SI);
            empty without design data.
        """
        self.refresh()
        d = self.body(name) if name in self._graph and name != GROUND else self.element(name).attrs
        return {**d.get("derived", {}), **d.get("geometry", {})}

    def design_data(self, name: str) -> dict:
        """The design data a body or element was given (what a train file writes).

        Parameters
        ----------
        name : str
            A body or element name.

        Returns
        -------
        dict
            A copy of its design data, in SI (empty if it has none).
        """
        d = self.body(name) if name in self._graph and name != GROUND else self.element(name).attrs
        return dict(d.get("design", {}))


#: Attribute keys of a designed component (:class:`~geartrain.components.base.Design`):
#: its design data, the fields derived, further geometry and the fields given.
DESIGN_ATTRS = ("design", "derived", "geometry", "given")


def _drive_hook(kind: str) -> bool:
    """Whether elements of ``kind`` derive with a declared drive (:attr:`Design.drive`)."""
    k = kind_of(kind)
    return k.design is not None and k.design.drive is not None


def designed(k: Kind, comp: str, fields: dict, ends: tuple, units: str):
    """``(fields, design data, derived fields, geometry)``: the design data split from
    the fields, and the fields the kind derives from them filled in where not given.

    The kind derives in SI (:attr:`Design.dims`): its design data are stored in SI, the
    fields it reads (its own given ones, its end bodies') are handed to it in SI, and
    the fields it derives come back into the train's system ``units``."""
    if k.design is None:
        return fields, {}, {}, {}
    fields, data = k.design.split(fields)
    if not data and not k.design.wanted_by(ends):
        return fields, {}, {}, {}
    unknown = sorted(set(data) - set(k.design.keys) - set(k.design.tokens))
    if unknown:  # pragma: no cover - split only returns known keys
        raise TopologyError(f"{comp}: unknown design data {unknown}")
    data = quantities.design_to_si(comp, data, k.design.dims, units)
    fields = {f: _in_system(k, comp, f, v, units) for f, v in fields.items()}
    derived, geometry = _derive_si(k, comp, data, fields, ends, units)
    return {**fields, **derived}, data, derived, geometry


def _derive_si(k: Kind, comp: str, data: dict, fields: Mapping, ends: tuple, units: str):
    """``(derived fields, geometry)`` of ``k.design.derive``, run in SI: ``data`` (design
    data, stored in SI) as they are, the ``fields`` (numbers of the train's system
    ``units``) and the end bodies' ``(name, attrs)`` handed over in SI, and the fields
    derived converted back into ``units`` (geometry stays in SI). Every derivation
    goes through it: a component added (:func:`designed`) and one derived again
    (:meth:`GearTrain.set`, a declared drive)."""
    import numpy as np

    # design data near the float range (a module of 1e300) overflow in the geometry:
    # no raw RuntimeWarning, the derived fields' own checks name the value
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        derived, geometry = k.design.derive(
            comp,
            data,
            _fields_si(k, fields, units),
            tuple((n, _attrs_si(a, units)) for n, a in ends),
        )
    derived = {f: quantities.from_si(v, k.field(f).dim, units) for f, v in derived.items()}
    return derived, geometry


def _in_system(k: Kind, comp: str, fname: str, value: Any, units: str) -> Any:
    """A given field's value in the train's system (a value with a unit converted)."""
    if fname not in k.field_names:
        return value
    f = k.field(fname)
    if f.rigid and isinstance(value, str) and value == "rigid":
        return value
    return quantities.convert(comp, fname, value, f.dim, units)


def _fields_si(k: Kind, fields: Mapping, units: str) -> dict:
    """Field values of kind ``k`` in the train's system, as SI numbers (others kept)."""
    return quantities.fields_si(k.fields, fields, units)


def _attrs_si(attrs: Mapping, units: str) -> dict:
    """A body's attribute dict with its fields in SI (its design data are already)."""
    return _fields_si(kind_of(attrs["kind"]), attrs, units)


def keep_design(k: Kind, attrs: dict, data: dict, derived: dict, geometry: dict, given) -> None:
    """Record on ``attrs`` what a designed component was given and derived (the
    :data:`DESIGN_ATTRS` keys), so that set() can derive it again and a train file can
    write it back.

    Parameters
    ----------
    k : Kind
    attrs : dict
        The component's checked fields, updated in place.
    data, derived, geometry : dict
        Its design data (SI), the fields derived and further geometry.
    given : iterable of str
        The fields the user gave.

    Returns
    -------
    None
    """
    if data or derived or geometry:
        attrs["design"] = copy.deepcopy(data)
        attrs["derived"] = {f: attrs[f] for f in derived}
        attrs["geometry"] = dict(geometry)
        # of the fields it can derive, those given (the others are derived or default)
        attrs["given"] = sorted(
            f for f in k.design.derives if given.get(f) is not None and f not in derived
        )
