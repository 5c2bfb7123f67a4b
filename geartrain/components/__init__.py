"""The registry of component kinds: one file per kind, every stage iterates this.

Register a new kind with :func:`register` (``geartrain.register_kind``), or from an
installed package through the entry-point group ``geartrain.kinds``
(:data:`ENTRY_POINTS`), whose kinds are loaded once, at the registry's first lookup;
see ``docs/theory.md`` ("Component kinds: the registry, and how to add a kind") for a
worked example. Registry order is the order of element groups, inputs and outputs, and
of the sections of a written train file: the built-in kinds, then installed ones, then
those registered since.

A kind imports only :mod:`geartrain.quantities`, :mod:`geartrain.geometry` and
:mod:`geartrain.errors`: it knows no train, no assembly and no analysis.
"""

from __future__ import annotations

from geartrain.components.base import (
    DIMENSIONS,
    GROUND,
    REQUIRED,
    RIGID,
    Field,
    FileForm,
    Kind,
    Param,
    Report,
    Symbols,
    Table,
    in_dimension,
)
from geartrain.components.beam import BEAM
from geartrain.components.beam_node import BEAM_NODE
from geartrain.components.bearing import BEARING
from geartrain.components.carrier import CARRIER
from geartrain.components.disk import DISK
from geartrain.components.gear import GEAR
from geartrain.components.inertia import INERTIA
from geartrain.components.internal_mesh import INTERNAL_MESH
from geartrain.components.joint import JOINT
from geartrain.components.mesh import MESH
from geartrain.components.pin import PIN
from geartrain.components.ring import RING
from geartrain.components.shaft import SHAFT
from geartrain.components.torsion import TORSION
from geartrain.errors import KindError, TopologyError

#: The entry-point group through which an installed package declares kinds: each entry
#: point names a :class:`Kind` (or a list or tuple of kinds), e.g. in its
#: ``pyproject.toml``: ``[project.entry-points."geartrain.kinds"]`` ``tie_rod =
#: "mypackage.kinds:TIE_ROD"``.
ENTRY_POINTS = "geartrain.kinds"


class Registry(dict):
    """The kinds by name, in registry order: a dict that loads the kinds installed
    packages declare (:data:`ENTRY_POINTS`) the first time it is read, so that
    ``import geartrain`` does not pay for scanning the installed packages and a kind
    from outside is there for every stage that looks one up."""

    def _read(self):
        if _installed.pending:
            load_installed()

    def __getitem__(self, name):
        self._read()
        return dict.__getitem__(self, name)

    def __contains__(self, name):
        self._read()
        return dict.__contains__(self, name)

    def __iter__(self):
        self._read()
        return dict.__iter__(self)

    def __len__(self):
        self._read()
        return dict.__len__(self)

    def get(self, name, default=None):
        self._read()
        return dict.get(self, name, default)

    def keys(self):
        self._read()
        return dict.keys(self)

    def values(self):
        self._read()
        return dict.values(self)

    def items(self):
        self._read()
        return dict.items(self)

    def __repr__(self):
        self._read()
        return dict.__repr__(self)


class _Installed:
    """Where the installed kinds stand: ``pending`` until the registry is first read
    (after the built-in kinds are in), ``loaded`` the entry points already registered
    (by ``(location, name, value)``, so that a second scan adds only new ones)."""

    def __init__(self):
        self.pending = False
        self.loaded: dict[tuple[str, str, str], tuple[str, ...]] = {}


_installed = _Installed()

#: Every kind, by name, in registry order.
KINDS: dict[str, Kind] = Registry()


def register(kind: Kind, *, replace: bool = False) -> Kind:
    """Add ``kind`` to the registry (``replace=True`` to redefine one of that name).

    Once registered, a kind works in every stage: ``add_body``/``add_element``, train
    files (its :class:`FileForm`), the CLI, assembly, responses, labels (its
    :attr:`~Kind.family`), excitation (its :attr:`~Kind.roles`), planetary sets (its
    :attr:`~Kind.planetary` part), the symbolic model, drawings and studies.

    Parameters
    ----------
    kind : Kind
        The kind, checked against its own declarations and against the registered
        kinds (file sections, output kinds) before it joins.
    replace : bool
        Redefine the kind of that name (a kind's derivation is cached per object, so
        the new definition is derived afresh).

    Returns
    -------
    Kind
        ``kind``, so that a module can write ``MY_KIND = register(Kind(...))``.

    Raises
    ------
    KindError
        Naming the kind: not a :class:`Kind`, a name already registered (without
        ``replace``) or reserved, or a malformed declaration (:func:`check_kind`).
    """
    if not isinstance(kind, Kind):
        raise KindError(f"register_kind() takes a Kind, got {type(kind).__name__} {kind!r:.60}")
    if kind.name in KINDS and not replace:
        where = _origin(kind.name)
        raise KindError(f"a component kind {kind.name!r} is already registered{where}")
    if kind.name == GROUND:
        raise KindError(f"{GROUND!r} is reserved for the ground node, not a kind's name")
    check_kind(kind, [k for k in KINDS.values() if k.name != kind.name])
    dict.__setitem__(KINDS, kind.name, kind)
    return kind


def _origin(name: str) -> str:
    """Where a registered kind came from, for messages: `` (built in)``, `` (entry
    point ...)`` or nothing (registered in Python)."""
    if name in BUILT_IN:
        return " (built in)"
    for (_, ep, value), names in _installed.loaded.items():
        if name in names:
            return f" (entry point {ep!r} = {value!r} of group {ENTRY_POINTS!r})"
    return ""


def load_installed(*, rescan: bool = False) -> list[Kind]:
    """Register the kinds that installed packages declare in the entry-point group
    :data:`ENTRY_POINTS` (once: the registry calls it at its first lookup).

    Parameters
    ----------
    rescan : bool
        Scan the installed packages again (after ``sys.path`` changed, say) and add the
        kinds of entry points not loaded before.

    Returns
    -------
    list of Kind
        The kinds this call registered.

    Raises
    ------
    KindError
        Naming the entry point (and its distribution) whose module fails to import,
        whose object is not a kind, or whose kind is refused (a name already taken, a
        malformed declaration). The kinds of the other entry points stay registered.
    """
    import importlib
    from importlib.metadata import entry_points

    _installed.pending = False
    if rescan:
        importlib.invalidate_caches()
    added, failures = [], []
    for ep in entry_points(group=ENTRY_POINTS):
        dist = getattr(ep, "dist", None)
        # an entry point is the same one only from the same place on the path
        key = (str(dist.locate_file("")) if dist is not None else "", ep.name, ep.value)
        if key in _installed.loaded:
            continue
        where = f"entry point {ep.name!r} = {ep.value!r} of group {ENTRY_POINTS!r}"
        if dist is not None:
            where += f" (distribution {dist.name} {dist.version})"
        try:
            obj = ep.load()
        except Exception as err:  # a broken package: say which, and go on with the others
            failures.append(f"{where} failed to import: {type(err).__name__}: {err}")
            _installed.loaded[key] = ()
            continue
        kinds = list(obj) if isinstance(obj, (list, tuple)) else [obj]
        bad = [k for k in kinds if not isinstance(k, Kind)]
        if bad or not kinds:
            failures.append(
                f"{where} names {type(bad[0] if bad else obj).__name__} {obj!r:.60}, not a "
                "component Kind (or a list of kinds)"
            )
            _installed.loaded[key] = ()
            continue
        names, mine = [], []
        try:
            for k in kinds:
                if dict.get(KINDS, k.name) is not k:  # (its module may have registered it)
                    mine.append(register(k))
                names.append(k.name)
        except KindError as err:
            # an entry point's kinds join together or not at all
            for k in mine:
                KINDS.pop(k.name, None)
            failures.append(f"{where}: {err}")
            names, mine = [], []
        added += mine
        _installed.loaded[key] = tuple(names)
    if failures:
        raise KindError("; ".join(failures))
    return added


#: Attribute names the graph itself uses (and the design data a kind keeps beside its
#: fields): no field may take them.
RESERVED_FIELDS = ("kind", "name", "fixed", "design", "derived", "geometry", "given")
QUANTITIES = ("force", "deflection")


def check_kind(kind: Kind, others: list[Kind]) -> None:
    """Check a kind's declaration before it joins the registry.

    Parameters
    ----------
    kind : Kind
    others : list of Kind
        The kinds it joins (for clashes of file sections and output kinds).

    Raises
    ------
    KindError
        Naming the kind and the declaration that is malformed (a
        :class:`~geartrain.errors.GearTrainError` and a :class:`TypeError`).
    """
    import math
    import numbers

    from geartrain.components.base import RULES

    def bad(what: str):
        raise KindError(f"component kind {kind.name!r}: {what}")

    if not isinstance(kind.name, str) or not kind.name or "." in kind.name:
        bad("name must be a non-empty string without '.'")
    names = [f.name for f in kind.fields]
    if len(set(names)) != len(names):
        bad(f"duplicate field names in {names}")
    for f in kind.fields:
        if not isinstance(f, Field):
            bad(f"fields must be Field objects, got {f!r}")
        if f.name in RESERVED_FIELDS:
            bad(f"field name {f.name!r} is reserved ({', '.join(RESERVED_FIELDS)})")
        if f.rule not in RULES:
            bad(f"field {f.name!r}: rule {f.rule!r} is not one of {list(RULES)}")
        if not f.required:
            ok = isinstance(f.default, numbers.Real) and not isinstance(f.default, bool)
            if not ok or not math.isfinite(f.default):
                bad(f"field {f.name!r}: default must be a finite number, got {f.default!r}")
            f.check(f"component kind {kind.name!r} default", f.default)
        if f.given_min is not None and (f.required or f.default != 0):
            bad(f"field {f.name!r}: given_min needs the default 0 (not given)")
    if kind.design is not None:
        d = kind.design
        if not callable(d.derive):
            bad("design.derive must be a function (component, data, fields, ends)")
        clash = sorted(set(d.keys) & set(names))
        if clash:
            bad(f"design keys {clash} are also fields")
        for f in tuple(d.derives) + tuple(d.tokens):
            if f not in names:
                bad(f"design derives the unknown field {f!r} (fields: {names})")
    for t in kind.tables:
        if not isinstance(t, Table) or not callable(t.parse):
            bad(f"tables must be Table objects with a parse function, got {t!r}")
        design_keys = kind.design.keys if kind.design is not None else ()
        if t.name in names or t.name in RESERVED_FIELDS or t.name in design_keys:
            bad(f"table {t.name!r} clashes with a field, design key or reserved name")
    if len(set(kind.table_names)) != len(kind.table_names):
        bad(f"duplicate table names in {list(kind.table_names)}")
    if kind.is_body:
        if not kind.coords or not all(isinstance(c, str) for c in kind.coords):
            bad("a body kind needs its coordinates, e.g. coords=('x', 'y', 'theta')")
    else:
        if len(kind.coords) != len(kind.ends):
            bad(f"coords gives {len(kind.coords)} tuples for {len(kind.ends)} ends {kind.ends}")
        if kind.ground_end is not None and not 0 <= kind.ground_end < len(kind.ends):
            bad(f"ground_end {kind.ground_end!r} is not an end (0 ... {len(kind.ends) - 1})")
        try:
            kind.default_name.format(*kind.ends)
        except (IndexError, KeyError, ValueError):
            bad(f"default_name {kind.default_name!r} does not format with {len(kind.ends)} ends")
    for pname, p in kind.params.items():
        if not isinstance(p, Param):
            bad(f"parameter {pname!r} must be a Param, got {p!r}")
        if p.end is None:
            if p.field not in names:
                bad(f"parameter {pname!r} reads the unknown field {p.field!r} (fields: {names})")
        elif kind.is_body or not 0 <= p.end < len(kind.ends):
            bad(f"parameter {pname!r}: end {p.end!r} is not one of its ends {kind.ends}")
        elif not any(p.field in b.field_names for b in others + [kind] if b.is_body):
            bad(f"parameter {pname!r} reads {p.field!r} of end {p.end}, which no body kind has")
    for inp, fname in kind.inputs.items():
        if fname is not None and fname not in names:
            bad(f"input {inp!r} defaults to the unknown field {fname!r}")
    for inp, fname in kind.phases.items():
        if inp not in kind.inputs or fname not in names:
            bad(f"phases: input {inp!r} or field {fname!r} is not the kind's")
    theirs = {o: k for k in others for o in k.reports}
    for okind, parts in kind.reports.items():
        if okind == "displacement":
            bad("'displacement' is the DOFs' own output kind")
        if okind in theirs and _shape(theirs[okind].reports[okind]) != _shape(parts):
            # kinds may share an output kind (an internal mesh's force is a mesh force),
            # but only with the same parts in the same dimensions
            bad(
                f"output kind {okind!r} is already reported by kind {theirs[okind].name!r} "
                "with other parts or dimensions"
            )
        for part, rep in parts.items():
            if not isinstance(rep, Report) or rep.quantity not in QUANTITIES:
                bad(f"output {okind!r} part {part!r}: a Report with quantity in {QUANTITIES}")
    words = [("family", kind.family), ("planetary", kind.planetary)]
    words += [(f"deflection_families[{d!r}]", f) for d, f in kind.deflection_families.items()]
    for what, word in words:
        # open vocabularies: the stages that read them read what the kinds declare
        if word is not None and (not isinstance(word, str) or not word.isidentifier()):
            bad(f"{what} {word!r} must be None or a name (letters, digits, '_')")
    for inp, role in kind.roles.items():
        if inp not in kind.inputs:
            bad(f"roles: {inp!r} is not one of its inputs {list(kind.inputs)}")
        if not isinstance(role, str) or not role.isidentifier():
            bad(f"roles: the role of input {inp!r} must be a name, got {role!r}")
    if kind.line_of_action is not None and kind.line_of_action not in names:
        bad(f"line_of_action names the unknown field {kind.line_of_action!r}")
    if kind.planetary is not None and len(kind.ends) != 2:
        bad(f"planetary {kind.planetary!r} is an element joining two bodies")
    if kind.planetary == "pin":
        psi, r_c = kind.params.get("psi"), kind.params.get("r_c")
        if psi is None or psi.end is not None or r_c is None or r_c.end != 0:
            bad(
                "a planetary pin reads the planet angle as its own parameter 'psi' and the "
                "pin-circle radius as parameter 'r_c' of end 0 (the carrier)"
            )
    for tag, fields in kind.scale_tags.items():
        unknown = [f for f in fields if f not in names]
        if unknown:
            bad(f"scale tag {tag!r} names unknown fields {unknown}")
    if kind.energies is None or not callable(kind.energies) or not callable(kind.deflections):
        bad("energies and deflections must be functions of the symbols")
    form = kind.file
    if form is not None:
        used = {k.file.section: k.name for k in others if k.file is not None}
        if form.section in used or form.section in ("name", "units", "order"):
            owner = used.get(form.section, "a top-level key")
            bad(f"train-file section {form.section!r} is taken ({owner})")
        if not kind.is_body and not isinstance(form.ends, str) and len(form.ends) != len(kind.ends):
            bad(f"train-file end keys {form.ends} do not match its ends {kind.ends}")
        if form.inline is not None:
            taken = {k.file.inline: k.name for k in others if k.file is not None and k.file.inline}
            if form.inline in taken:
                bad(f"inline key {form.inline!r} is taken ({taken[form.inline]})")
            try:
                form.inline_name.format("body")
            except (IndexError, KeyError, ValueError):
                bad(f"inline_name {form.inline_name!r} does not format with the body's name")
    if kind.teeth is not None:
        if not kind.is_body or len(kind.teeth) != 2 or not set(kind.teeth) <= set(names):
            bad(f"teeth {kind.teeth!r}: a body kind's (count field, radius field)")
        if not kind.field(kind.teeth[0]).integer:
            bad(f"teeth: the count field {kind.teeth[0]!r} must be an integer field")
    if kind.end_kinds and len(kind.end_kinds) != len(kind.ends):
        bad(f"end_kinds gives {len(kind.end_kinds)} entries for {len(kind.ends)} ends")
    if kind.coords_3d is not None:
        # the 3-D coordinates hold the planar ones, end by end: the planar form is a
        # restriction of the 3-D one
        pairs = [(kind.coords, kind.coords_3d)] if kind.is_body else None
        if pairs is None:
            if len(kind.coords_3d) != len(kind.ends):
                bad(f"coords_3d gives {len(kind.coords_3d)} tuples for {len(kind.ends)} ends")
            pairs = list(zip(kind.coords, kind.coords_3d))
        for planar, three in pairs:
            if not all(isinstance(c, str) for c in three) or not set(planar) <= set(three):
                bad(f"coords_3d {three!r} must name every planar coordinate {planar!r}")


def _shape(parts) -> dict:
    return {part: (rep.quantity, rep.dim) for part, rep in parts.items()}


def unregister(name: str) -> None:
    """Remove a kind from the registry (tests that define their own)."""
    KINDS.pop(name, None)


def input_role(kind_name: str, input_name: str) -> str | None:
    """The excitation role of an input, as its kind declares it (:attr:`Kind.roles`).

    Parameters
    ----------
    kind_name : str
        A registered kind's name.
    input_name : str
        One of its inputs.

    Returns
    -------
    str or None
        The role (``"ste"``, ``"torque"`` ...), or None: an input without one acts
        with its default amplitude unless an excitation gives it by channel.
    """
    return KINDS[kind_name].roles.get(input_name)


def label_families() -> tuple[str, ...]:
    """Every label family the registered kinds declare (:attr:`Kind.family`).

    Returns
    -------
    tuple of str
        In registry order of each family's first kind: the built-in ``bending``,
        ``mesh``, ``torsional``, then the families of kinds from outside.
    """
    every = (f for k in KINDS.values() for f in (k.family, *k.deflection_families.values()))
    return tuple(dict.fromkeys(f for f in every if f is not None))


def is_inline(kind: Kind, name: str, ends: tuple) -> bool:
    """Whether an element is written inline in its body's table: its kind is written
    so, it is named after its first end (:attr:`FileForm.inline_name`), and its other
    end is ground."""
    if not (kind.file and kind.file.inline) or len(ends) != 2 or ends[1] != GROUND:
        return False
    return name == kind.file.inline_name.format(ends[0])


def inline_kind(key: str) -> Kind | None:
    """The element kind written inline in body tables under ``key`` (``"bearing"``)."""
    for k in KINDS.values():
        if k.file is not None and k.file.inline == key:
            return k
    return None


def describe(kind: str, name: str) -> str:
    """How messages name a component: ``mesh 'p1-g1'``.

    Parameters
    ----------
    kind : str
        The kind's name.
    name : str
        The component's name.

    Returns
    -------
    str
    """
    return f"{kind} {name!r}"


def kind(name: str) -> Kind:
    """The registered kind ``name``."""
    try:
        return KINDS[name]
    except KeyError:
        raise TopologyError(f"unknown component kind {name!r} (known: {list(KINDS)})") from None


def output_dimension(output_kind: str, part: str | None = None) -> str:
    """The physical dimension of an output kind (``"force"``, ``"torque"`` ...); a
    displacement is an ``"angle"`` for ``theta`` and a ``"length"`` otherwise."""
    if output_kind == "displacement":
        return "angle" if part == "theta" else "length"
    for k in KINDS.values():
        for parts in (k.reports.get(output_kind), k.reports_3d.get(output_kind)):
            if parts:
                return (parts.get(part) or next(iter(parts.values()))).dim
    raise TopologyError(f"no registered kind reports {output_kind!r}")


def body_kinds() -> list[Kind]:
    return [k for k in KINDS.values() if k.is_body]


def element_kinds() -> list[Kind]:
    return [k for k in KINDS.values() if not k.is_body]


#: The kinds geartrain defines, in registry order.
BUILT_IN = {
    k.name: k
    for k in (
        INERTIA,
        GEAR,
        RING,
        CARRIER,
        BEARING,
        MESH,
        INTERNAL_MESH,
        SHAFT,
        PIN,
        TORSION,
        JOINT,
        # beam shafts (3-D trains): their nodes, disks on them, their elements
        BEAM_NODE,
        DISK,
        BEAM,
    )
}
for _k in BUILT_IN.values():
    register(_k)
# the installed packages' kinds join at the first lookup, after the built-in ones
_installed.pending = True

__all__ = [
    "DIMENSIONS",
    "ENTRY_POINTS",
    "GROUND",
    "KINDS",
    "REQUIRED",
    "RIGID",
    "Field",
    "FileForm",
    "Kind",
    "Param",
    "Report",
    "Symbols",
    "Table",
    "body_kinds",
    "element_kinds",
    "check_kind",
    "input_role",
    "describe",
    "inline_kind",
    "is_inline",
    "in_dimension",
    "kind",
    "label_families",
    "load_installed",
    "output_dimension",
    "register",
    "unregister",
]
