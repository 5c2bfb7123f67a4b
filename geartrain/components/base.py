"""What a component kind is: its fields, topology, energies and file form, as data.

A :class:`Kind` declares everything geartrain knows about one kind of component, so
that assembly, train files, the symbolic model, labels, damping, studies and checks
iterate the registry (:mod:`geartrain.components`) and never name a kind:

* **fields**: name, default, validation rule, physical dimension and LaTeX symbol;
* **topology**: a *body* kind (gear, inertia) is a graph node with coordinates; an
  *element* kind (mesh, shaft, bearing) is a graph edge joining ``ends`` (body roles),
  one of which may be ``ground``, and uses some coordinates of each end;
* **physics**: the energies ``T, V, R, W`` in sympy on local coordinates, written
  through the element's named *deflections* (a mesh's transmission error, a shaft's
  twist, a bearing's displacement); forces are derived from them, never typed in;
* **roles and families**: the excitation role of each input (:attr:`Kind.roles`) and
  the label family of its strain energy (:attr:`Kind.family`), which the excitation
  and the labels read; no stage keeps a closed list of them;
* **parameters**: how each energy parameter follows from the fields (a single
  vectorised forward map, so a study batches fields and a single train uses the same
  code);
* **outputs**: the quantities it reports, each a derived force or a deflection;
* **file form**: the train-file table it lives in and its keys.

The module does not import sympy: ``import geartrain`` stays cheap.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from geartrain.errors import ParameterError
from geartrain.quantities.validation import check_number
from geartrain.quantities.values import convert, is_quantity

#: Name of the reserved ground node: what an element end fixed in space is joined to.
GROUND = "ground"

#: Marks a field without default: the user must give it.
REQUIRED = object()

#: The value of a stiffness field that makes an element rigid (:attr:`Field.rigid`).
RIGID = "rigid"

#: Validation rules: the bound a value must respect.
RULES = {
    "positive": (0.0, True),
    "nonnegative": (0.0, False),
    # a mass or an inertia: 0 means massless, a positive value divides
    "massless": (0.0, False),
    "any": (None, False),
}


#: The largest whole-number field (a count: a gear's teeth); a girth gear has some
#: hundreds, and a mesh frequency of 10^18 teeth per turn only overflows what follows.
MAX_COUNT = 10_000


@dataclass(frozen=True)
class Field:
    """One field of a component kind.

    Parameters
    ----------
    name : str
        Key in ``train.graph`` attributes and in train files.
    default : float or REQUIRED
    rule : {"positive", "nonnegative", "massless", "any"}
        Every value must be a finite real number; ``positive`` means ``> 0``;
        ``massless`` is ``>= 0`` for a mass or an inertia (0: massless; a positive value
        divides, so it must be a normal double).
    dim : str
        Physical dimension, a key of :data:`geartrain.quantities.units.DIMENSIONS` (e.g.
        ``"mass"``, ``"force/length"``, ``"angle (degrees)"``, ``""`` dimensionless):
        a value with a unit (``"3 kg"``) is converted into the train's system by it, and
        outputs and plots name the field's unit by it.
    symbol : tuple of (str, str), optional
        ``(prefix, LaTeX stem)`` of the symbol in the symbolic model, e.g.
        ``("k_m", "k_{m,%s}")`` gives ``k_m[p1-g1]`` printed ``k_{m,p1-g1}``; ``%s``
        is replaced by the component name (without it, ``_{name}`` is appended).
    hide_zero : bool
        In the symbolic model a zero value is written as 0, not as a symbol (absent
        damping and moment arms stay out of sight).
    doc : str
        One line for documentation and messages.
    rigid : bool
        The field may be ``"rigid"`` (a stiffness): the element then holds all its
        deflections at zero, a constraint eliminated exactly from the equations of
        motion (:mod:`geartrain.numeric.constraints`), with no energy of its own.
    integer : bool
        The value is a whole number (a count, such as a gear's teeth): an int, or a
        float without fractional part; it is stored as an int.
    given_min : float or None
        For a field whose default 0 means "not given": a value that is given (not 0)
        must be at least this (a gear has 5 teeth or more).
    flag : bool
        The value is yes or no: ``True``/``False`` (or ``1``/``0``), stored as the int
        1 or 0 (so that it groups into arrays like every field and a train file writes
        it back as it reads it).
    """

    name: str
    default: Any = REQUIRED
    rule: str = "positive"
    dim: str = ""
    symbol: tuple[str, str] | None = None
    hide_zero: bool = False
    doc: str = ""
    rigid: bool = False
    integer: bool = False
    given_min: float | None = None
    flag: bool = False

    @property
    def required(self) -> bool:
        return self.default is REQUIRED

    def check(self, component: str, value: Any, units: str | None = None) -> float | int | str:
        """``value`` as a float (an int for an :attr:`integer` field) after checking
        type, finiteness and bounds (or ``"rigid"``, where the field allows it).

        A value with a unit (``"3 mm"``, a pint Quantity) is first converted into the
        train's system ``units`` (:func:`geartrain.quantities.values.convert`); a bare
        number is in that system already. ``units=None``: no system known, so only a
        dimensionless field takes a value with a unit."""
        if self.rigid and isinstance(value, str) and value == RIGID:
            return RIGID
        if self.flag:
            if isinstance(value, bool) or (isinstance(value, (int, float)) and value in (0, 1)):
                return int(bool(value))
            raise ParameterError(
                f"{component}: {self.name} must be true or false (or 1 or 0), got {value!r}"
            )
        if type(value) is not float and is_quantity(value):
            value = convert(component, self.name, value, self.dim, units)
        minimum, strict = RULES[self.rule]
        normal = strict or self.rule == "massless"
        if not (self.integer or self.given_min is not None):
            return check_number(
                component, self.name, value, minimum=minimum, strict=strict, normal=normal
            )
        x = check_number(component, self.name, value, minimum=None)
        if self.given_min is not None:
            fits = x == 0 or x >= self.given_min
            bound = f" >= {self.given_min:g} (or 0: not given)"
        elif minimum is None:
            fits, bound = True, ""
        else:
            fits = x > minimum if strict else x >= minimum
            bound = f" {'>' if strict else '>='} {minimum:g}"
        if not fits or (self.integer and not x.is_integer()):
            what = "a whole number" if self.integer else "a number"
            raise ParameterError(f"{component}: {self.name} must be {what}{bound}, got {value!r}")
        if self.integer and x > MAX_COUNT:
            raise ParameterError(
                f"{component}: {self.name} must be at most {MAX_COUNT:,} (no gear has more "
                f"teeth), got {value!r}"
            )
        return int(x) if self.integer else x

    @property
    def default_value(self) -> float | int:
        """The default as the field stores it (an int for an integer or flag field)."""
        return int(self.default) if self.integer or self.flag else float(self.default)


@dataclass(frozen=True)
class Param:
    """Where an energy parameter comes from: ``scale * field`` of the component itself
    (``end=None``) or of the body at end ``end``."""

    field: str
    end: int | None = None
    scale: float = 1.0


@dataclass(frozen=True)
class Report:
    """A quantity an element reports: the force of a deflection (``dV/d delta +
    dR/d delta_dot``) or the deflection itself; ``dim`` is its physical dimension
    (``"force"``, ``"torque"``, ``"length"``: units and plot labels)."""

    deflection: str
    quantity: str = "force"  # or "deflection"
    dim: str = "force"
    #: A factor of the kind's parameters the force is multiplied by (a helical mesh's
    #: axial force is its mesh force times ``tan beta_b``): ``times(s) -> expr``.
    times: Callable[[Any], Any] | None = None


@dataclass(frozen=True)
class FileForm:
    """How a kind appears in a train file.

    ``section`` is the top-level key: a table of tables keyed by name for bodies
    (``[gears.p1]``), an array of tables for elements (``[[meshes]]``). ``ends`` gives
    the keys of the element's ends: a tuple of keys (``("driver", "driven")``), or one
    key holding a list (``"between"``, whose missing second entry is ground). ``inline``
    is a body-table key under which an element of this kind attached to that body and
    to ground may be written as a table of its fields (``bearing = {kx, ky}``), as a
    bare number when the kind has one required field (``torsion = 2e5``; ``0``: none),
    or as ``"rigid"``: the body's coordinates used by the element are fixed instead.
    ``inline_name`` formats the name of such an element from its body's
    (``"{0}"``: the bearing of ``p1`` is ``p1``).
    """

    section: str
    ends: tuple[str, ...] | str = ()
    required_ends: int = 0
    inline: str | None = None
    inline_name: str = "{0}"


@dataclass(frozen=True)
class Design:
    """How a kind derives some of its fields from design data (a gear's teeth, module
    and face width; a mesh's ``stiffness = "iso6336"``).

    Design data are not fields (no energy reads them, they need not be numbers: a
    material is a name or a table): the train stores them on the component as
    ``attrs["design"]``, the fields derived from them as ``attrs["derived"]`` and any
    further geometry (a contact ratio) as ``attrs["geometry"]``. A train file writes the
    design data back, not the derived fields, and loading derives them again.

    Attributes
    ----------
    keys : tuple of str
        The design-data keys (``add_*`` keywords and train-file keys).
    derives : tuple of str
        The fields it can derive: required fields among them may be left out when
        design data are given (an explicit value still overrides).
    tokens : dict of str to tuple of str
        ``{field: values}``: a field given one of these strings asks for it to be
        derived (``{"stiffness": ("iso6336",)}``); the string is design data. So does
        a table whose ``model`` is one of them (a mesh's ``ste = { model = "contact",
        torque = ... }``); the table is design data.
    derive : callable
        ``derive(component, data, fields, ends) -> (derived, geometry)``: ``data`` the
        design data given, ``fields`` the fields given (derive only those missing),
        ``ends`` for an element ``((name, attrs), ...)`` of its end bodies (empty for a
        body); returns the derived field values and a dict of further geometry.
        Raises :class:`~geartrain.errors.ParameterError` naming the component and key.
    from_ends : tuple of str
        Element kinds: design-data keys of the *end bodies* that call for ``derive``
        even when the element has no design data of its own (a mesh between two
        gears with a ``position`` derives its LOA angle from their centres).
    dims : dict
        ``{key: dimension}`` of the design data that are quantities (a dimension of
        :data:`geartrain.quantities.units.DIMENSIONS`; a dict for a table of data, such as a
        material's ``{E, nu, density}``; a 1-tuple ``("length",)`` for a list of data of
        that dimension, such as a position ``[x, y]``). Design data are stored, and
        ``derive`` reads them, in SI: bare numbers are read in the train's system and
        values with a unit converted
        (:func:`geartrain.quantities.values.design_to_si`); the fields derived are
        converted back into the train's system. Keys not listed (names, flags) are kept
        as given.
    drive : callable or None
        Element kinds whose derivation depends on which end drives (a mesh's loaded
        flank): ``drive(end, sense) -> dict`` of design data for the end ``end`` (0 or
        1; ``"frame"``: the carrier of a mesh whose line of centres turns) driving in
        ``sense`` (+1, -1); a train with a declared drive
        (:meth:`~geartrain.model.train.GearTrain.set_drive`) derives with them where
        the component's own data do not give those keys.
    reads_ends : tuple of str
        Element kinds: further design-data keys of the end bodies that call for
        ``derive`` (a mesh between gears with a ``face_width`` derives its 3-D
        ``helix`` and ``face_width``), without marking the element placed as
        :attr:`from_ends` does.
    """

    keys: tuple[str, ...] = ()
    derives: tuple[str, ...] = ()
    tokens: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    derive: Callable[..., tuple[dict, dict]] | None = None
    from_ends: tuple[str, ...] = ()
    dims: Mapping[str, Any] = field(default_factory=dict)
    drive: Callable[[int, int], dict] | None = None
    reads_ends: tuple[str, ...] = ()

    def wanted_by(self, ends) -> bool:
        """Whether an end body ``(name, attrs)`` of ``ends`` holds one of the
        :attr:`from_ends` or :attr:`reads_ends` design-data keys."""
        keys = self.from_ends + self.reads_ends
        return any(key in (a.get("design") or {}) for key in keys for _, a in ends)

    def is_token(self, key: str, value: Any) -> bool:
        """Whether ``value`` given to field ``key`` asks for it to be derived (a token
        string, or a table whose ``model`` is a token: :attr:`tokens`)."""
        tokens = self.tokens.get(key, ())
        if isinstance(value, str):
            return value in tokens
        return isinstance(value, Mapping) and value.get("model") in tokens

    def given(self, values: Mapping) -> bool:
        """Whether ``values`` (keywords or a train-file table) hold design data."""
        return any(values.get(k) is not None for k in self.keys) or any(
            self.is_token(f, values.get(f)) for f in self.tokens
        )

    def split(self, values: Mapping) -> tuple[dict, dict]:
        """``(fields, design data)`` of ``values`` (``None`` values dropped from both)."""
        fields, data = {}, {}
        for k, x in values.items():
            if x is None:
                if k not in self.keys:
                    fields[k] = x
                continue
            (data if k in self.keys or self.is_token(k, x) else fields)[k] = x
        return fields, data


@dataclass(frozen=True)
class Table:
    """A structured value a component may carry beside its fields: a TOML table, such
    as a mesh's stiffness ``variation``, kept as given (normalised) and written back.

    A table is not a field: it is not one number and no energy reads it; the analyses
    that need it (the time-varying ones, :mod:`geartrain.numeric.parametric`) interpret it.

    Attributes
    ----------
    name : str
        The ``add_*`` keyword and train-file key.
    parse : callable
        ``parse(component, value, attrs) -> dict``: the value checked and normalised to
        plain TOML data, given the component's checked attributes (its fields and
        derived geometry); raises :class:`~geartrain.errors.ParameterError` naming the
        component and the key.
    doc : str
        One line for documentation and messages.
    series_of : str or None
        A harmonic series of this field: ``parse`` returns ``{"amplitude": [a_h],
        "phase": [phi_h]}`` (degrees), and order ``h``'s complex amplitude ``a_h
        exp(-i phi_h)`` is the default, at mesh harmonic ``h``, of every input whose
        default amplitude the field is (a mesh's ``ste_orders``,
        :mod:`geartrain.analysis.orders`).
    """

    name: str
    parse: Callable[[str, Any, Mapping], dict]
    doc: str = ""
    series_of: str | None = None


@dataclass(frozen=True, eq=False)
class Kind:
    """One kind of component; see the module docstring.

    Attributes
    ----------
    name : str
        Registry key and the ``kind`` attribute in the graph, e.g. ``"mesh"``.
    fields : tuple of Field
    coords : tuple of str
        Body kinds: their coordinates, in DOF order. Element kinds: for each end, the
        coordinates of that end's body the element uses (a tuple per end).
    ends : tuple of str
        Element kinds: the roles of the bodies joined (``("driver", "driven")``).
        Empty for a body kind.
    end_kinds : tuple
        Per end, the body kinds accepted there (``None`` or absent: any body kind with
        the coordinates and fields the element uses there).
    ground_end : int or None
        The end that may be ``ground`` (and is, by default).
    default_name : str
        Format of an element's default name from its ends, e.g. ``"{0}-{1}"``.
    params : dict of str to Param
        Energy parameters and the fields they come from.
    inputs : dict of str to (str or None)
        Excitation amplitudes and the field giving each one's default amplitude.
    roles : dict of str to str
        ``{input: role}``: the part an input plays in an
        :class:`~geartrain.analysis.excitation.Excitation` (and the speed analyses),
        which reads the roles from the kinds, never from input names: ``"ste"`` (an
        STE loading its element, set by ``Excitation(ste=...)``), ``"friction_ste"``
        (the STE that sizes a friction force), ``"normal_load"`` (``W``) and
        ``"torque"`` (a torque on a body, ``Excitation(torque={body: ...})``). An input
        without a role (or with a role no excitation names) acts with its default
        amplitude unless ``Excitation(inputs={(component, input): ...})`` gives one.
    deflections : callable
        ``deflections(s) -> {name: expr}``, linear in coordinates and inputs.
    energies : callable
        ``energies(s) -> (T, V, R, W)``; ``V`` and ``R`` are written through the
        deflection symbols ``s.d[name]`` and their rates ``s.dd[name]``, ``T`` and
        ``W`` may be (a load's work ``u * s.d["slip"]``, a kinetic energy of
        ``s.dd[...]``): the derivation substitutes them in every energy
        (:func:`geartrain.numeric.derive.on_coordinates`).
    reports : dict
        ``{output kind: {part: Report}}``; ``part`` is ``None`` for a scalar.
    family : str or None
        The label family its strain energy counts for in mode labels
        (:mod:`geartrain.analysis.labels`): ``"bending"`` (a support: labels name the
        body and the direction; checks and drawings take it for the body's support),
        ``"mesh"`` (coupled torsional/bending, named by the element), ``"torsional"``
        (named by the rotor or the element), or any other name, a family of the kind's
        own: a mode where it holds the largest share is labelled ``"<family>, <kind>
        <element>"``. None: no strain energy (a body).
    deflection_families : dict
        ``{deflection: family}``: the label family of a deflection's strain energy where
        it is not :attr:`family` (a beam's twist is torsional, its stretch axial, its
        bending a support's); only mode labels read it (:meth:`label_family`).
    unique_pair : bool
        At most one element of all the kinds so marked may join a pair of bodies (two
        gears mesh once; a shaft joins coaxial bodies, which do not mesh).
    line_of_action : str or None
        The field that is this element's LOA angle (degrees), if it has one.
    planetary : str or None
        The element's part in a planetary set, by which labels and drawings recognise
        sets from the graph alone (:mod:`geartrain.model.sets`): ``"pin"`` (end 0 a
        carrier, end 1 a planet; its parameters ``psi`` and ``r_c`` are the planet's
        angle and the pin-circle radius), ``"sun_mesh"`` (external teeth) or
        ``"ring_mesh"`` (internal teeth), a mesh with a planet at one end. Any other
        name is a part set recognition does not read: a planet joined by such an
        element is not joined like the others (its set is not regular).
    scale_tags : dict
        ``{tag: fields}``: fields scaled together by a study's ``<tag>_scale``.
    file : FileForm
    draw_shape : {"circle", "square"}
        How drawings show a body of this kind.
    draw_radius : str or None
        The field giving its drawn radius (None: a fixed fraction of the largest).
    plural : str
        For summaries: ``"meshes"``.
    description : str
    plausible : callable or None
        ``plausible(fields) -> list of str``: what is valid but unlikely in one
        instance's field values (an inertia no disk of that mass and radius has), each
        a short phrase; the train's checks warn with the component named.
    phases : dict of str to str
        ``{input: field}``: inputs that repeat once per cycle of the element (a mesh's
        STE, once per tooth), and the field giving the fraction of a cycle by which the
        instance lags (a planet mesh's phase); the excitation turns it into the factor
        ``exp(-2 pi i h gamma)`` at harmonic ``h``.
    teeth : tuple of (str, str) or None
        A body kind with teeth: ``(count field, radius field)``, the field holding its
        number of teeth (0: not given) and the field its meshes read that is
        proportional to it (the base radius). Kinematics takes a speed ratio from the
        teeth where every body whose radius an element reads has them given
        (:mod:`geartrain.numeric.kinematics`).
    design : Design or None
        How the kind derives fields from design data (:class:`Design`), if it can.
    tables : tuple of Table
        Structured values an instance may carry (:class:`Table`), e.g. a mesh's
        stiffness ``variation``.
    coords_3d : tuple or None
        The coordinates of the kind in a 3-D train (``docs/three_d.md``), in the form
        of :attr:`coords` (a body's tuple, or one tuple per end), a superset of them:
        ``("x", "y", "z", "theta_x", "theta_y", "theta")`` for a gear. The energies
        and deflections are written once, on these; the planar form (:attr:`coords`)
        reads the others as zeros, so it is the 3-D model's restriction ``z =
        theta_x = theta_y = 0``. None: the kind has no out-of-plane coordinates (an
        inertia, a torsional shaft), the same in both.
    reports_3d : dict
        Outputs its 3-D form reports besides :attr:`reports` (``{output kind: {part:
        Report}}``, parts added to an output kind of :attr:`reports` or new kinds): a
        bearing's force along z and its moments.
    spin : callable or None
        ``spin(s) -> expr``: the part of its kinetic energy linear in a steady spin
        ``Omega`` about the shaft axis, per unit ``Omega``, on its 3-D coordinates and
        velocities (a rigid body's ``J theta_x' theta_y``; a beam element's integral of
        ``rho J PX' PY``). Its gyroscopic matrix ``G = N - N^T``, ``N = d2/dv dq``, is
        no energy Hessian, so it takes its own path (:mod:`geartrain.numeric.spin`):
        modes at speed of a 3-D train. None: it does not spin (a bearing, a mesh).
    partly_rigid : bool
        Its :attr:`Field.rigid` stiffnesses may be ``"rigid"`` one at a time (a pin's
        ``kr`` alone): each rigid one then holds only the deflections it is the spring
        of, and the others stay springs (:mod:`geartrain.numeric.constraints`). False:
        rigid in all of them or in none.
    """

    name: str
    fields: tuple[Field, ...]
    coords: tuple = ()
    ends: tuple[str, ...] = ()
    end_kinds: tuple = ()
    ground_end: int | None = None
    default_name: str = "{0}-{1}"
    params: Mapping[str, Param] = field(default_factory=dict)
    inputs: Mapping[str, str | None] = field(default_factory=dict)
    roles: Mapping[str, str] = field(default_factory=dict)
    deflections: Callable[[Any], dict] = field(default=lambda s: {})
    energies: Callable[[Any], tuple] | None = None
    reports: Mapping[str, Mapping[str | None, Report]] = field(default_factory=dict)
    family: str | None = None
    deflection_families: Mapping[str, str] = field(default_factory=dict)
    unique_pair: bool = False
    line_of_action: str | None = None
    planetary: str | None = None
    scale_tags: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    file: FileForm | None = None
    draw_shape: str = "circle"
    draw_radius: str | None = None
    plural: str = ""
    description: str = ""
    plausible: Callable[[Mapping[str, float]], list[str]] | None = None
    phases: Mapping[str, str] = field(default_factory=dict)
    teeth: tuple[str, str] | None = None
    design: Design | None = None
    tables: tuple[Table, ...] = ()
    coords_3d: tuple | None = None
    reports_3d: Mapping[str, Mapping[str | None, Report]] = field(default_factory=dict)
    spin: Callable[[Any], Any] | None = None
    partly_rigid: bool = False

    def label_family(self, deflection: str) -> str | None:
        """The label family of one deflection's strain energy.

        Parameters
        ----------
        deflection : str
            One of the kind's deflections.

        Returns
        -------
        str or None
            Its :attr:`deflection_families` entry, else :attr:`family`.
        """
        return self.deflection_families.get(deflection, self.family)

    @property
    def is_body(self) -> bool:
        return not self.ends

    def field(self, name: str) -> Field:
        for f in self.fields:
            if f.name == name:
                return f
        raise KeyError(name)

    @property
    def field_names(self) -> tuple[str, ...]:
        return tuple(f.name for f in self.fields)

    @property
    def table_names(self) -> tuple[str, ...]:
        return tuple(t.name for t in self.tables)

    def table(self, name: str) -> Table:
        for t in self.tables:
            if t.name == name:
                return t
        raise KeyError(name)

    def checked_tables(self, component: str, values: Mapping, attrs: Mapping) -> dict:
        """``{name: normalised value}`` of the tables given in ``values`` (``None``
        values dropped), each parsed against the instance's checked ``attrs``."""
        return {
            t.name: t.parse(component, values[t.name], attrs)
            for t in self.tables
            if values.get(t.name) is not None
        }

    @property
    def all_coords(self) -> tuple:
        """The coordinates of the kind's 3-D form (:attr:`coords_3d`, else
        :attr:`coords`): what its energies are written on."""
        return self.coords if self.coords_3d is None else self.coords_3d

    def local_coords(self, three_d: bool = False) -> tuple[str, ...]:
        """Names of the element's local coordinates, in its matrices' order: a body's
        own coordinates, or ``<coord>_<end role>`` per end (``x_driver`` ...);
        ``three_d``: those of its 3-D form (:attr:`all_coords`)."""
        coords = self.all_coords if three_d else self.coords
        if self.is_body:
            return tuple(coords)
        return tuple(f"{c}_{role}" for role, cs in zip(self.ends, coords) for c in cs)

    def checked_fields(self, component: str, values: Mapping, units: str | None = None) -> dict:
        """Validate a complete set of field values (defaults filled in); values with a
        unit are converted into system ``units`` (:meth:`Field.check`).

        Raises
        ------
        ParameterError
            Naming the component and field of a missing or bad value.
        """
        out = {}
        for f in self.fields:
            if f.name in values and values[f.name] is not None:
                out[f.name] = f.check(component, values[f.name], units)
            elif f.required:
                raise ParameterError(f"{component}: missing required field {f.name!r}")
            else:
                out[f.name] = f.default_value
        rigid = [f.name for f in self.fields if f.rigid]
        held = [n for n in rigid if out.get(n) == RIGID]
        if held and len(held) < len(rigid) and not self.partly_rigid:
            # a rigid element holds all its deflections: a kind with several stiffnesses
            # is rigid in all of them or in none, unless the kind holds them one at a time
            loose = [n for n in rigid if n not in held]
            raise ParameterError(
                f'{component}: {", ".join(held)} = "rigid" with {", ".join(loose)} a number: '
                f"a {self.name} is rigid in all of {', '.join(rigid)} or in none; give "
                f'{", ".join(loose)} = "rigid" too, or a (large) number for each'
            )
        return out

    def __repr__(self) -> str:
        return f"Kind({self.name!r})"

    def is_rigid(self, values: Mapping) -> bool:
        """Whether an instance with field ``values`` is rigid (a field is ``"rigid"``)."""
        return any(f.rigid and values.get(f.name) == RIGID for f in self.fields)

    def rigid_fields(self, values: Mapping) -> tuple[str, ...] | None:
        """The ``"rigid"`` fields of a *partly* rigid instance (:attr:`partly_rigid`:
        some stiffnesses rigid, others numbers), or None (rigid in all, or in none)."""
        rigid = [f.name for f in self.fields if f.rigid]
        held = tuple(n for n in rigid if values.get(n) == RIGID)
        return held if held and len(held) < len(rigid) else None


class Symbols:
    """Namespace of the sympy symbols of one kind.

    ``s.q[c]`` local coordinate, ``s.v[c]`` its velocity, ``s.p[name]`` parameter,
    ``s.u[name]`` excitation amplitude, ``s.du[name]`` its rate, ``s.d[name]``
    deflection and ``s.dd[name]`` its rate. ``s.end(i)[coord]`` is the coordinate
    ``coord`` of end ``i`` (``s.end(0)["x"]`` is ``x_driver`` of a mesh).
    """

    def __init__(self, kind: Kind):
        import sympy as sp

        real = {"real": True}
        self.kind = kind
        # a kind writes its energies once, on its 3-D coordinates: the coordinates this
        # form of the kind does not carry (z, theta_x, theta_y of the planar form) read
        # as exact zeros, so the planar model is the restriction of the 3-D one
        live, every = kind.local_coords(), kind.local_coords(three_d=True)
        zero = tuple(c for c in every if c not in live)
        self.q = _Coords({c: sp.Symbol(c, **real) for c in live}, zero)
        self.v = _Coords({c: sp.Symbol(f"d{c}", **real) for c in live}, zero)
        self.p = {p: sp.Symbol(p, **real) for p in kind.params}
        self.u = {u: sp.Symbol(u, **real) for u in kind.inputs}
        self.du = {u: sp.Symbol(f"d{u}", **real) for u in kind.inputs}
        # a deflection of the 3-D model that the restriction makes identically zero (a
        # bearing's z in the planar form) is not one of this form's: it reads as 0
        self.deflection_exprs = {}
        gone = []
        for n, e in kind.deflections(self).items():
            if zero and sp.expand(e) == 0:
                gone.append(n)
            else:
                self.deflection_exprs[n] = e
        names = list(self.deflection_exprs)
        self.d = _Coords({n: sp.Symbol(f"delta_{n}", **real) for n in names}, gone)
        self.dd = _Coords({n: sp.Symbol(f"ddelta_{n}", **real) for n in names}, gone)

    def end(self, i: int) -> dict:
        """End ``i``'s coordinates by name, every 3-D one (0 where this form of the
        kind does not carry it)."""
        role = self.kind.ends[i]
        return {c: self.q[f"{c}_{role}"] for c in self.kind.all_coords[i]}

    def end_rate(self, i: int) -> dict:
        role = self.kind.ends[i]
        return {c: self.v[f"{c}_{role}"] for c in self.kind.all_coords[i]}


class _Coords(dict):
    """The live coordinate (or velocity) symbols of a kind, by name; a coordinate of
    the kind's 3-D form that this form does not carry reads as an exact 0 (its
    iteration gives only the live ones, which the derivation differentiates by)."""

    def __init__(self, live: dict, zero: tuple[str, ...]):
        super().__init__(live)
        self._zero = frozenset(zero)

    def __missing__(self, key):
        if key in self._zero:
            import sympy as sp

            return sp.Integer(0)
        raise KeyError(key)


#: A rigid body's coordinates in a 3-D train, in DOF order (``docs/three_d.md``):
#: translations along the global x, y, z (z along every shaft axis), rotations about
#: them (right-handed); ``theta`` is the planar model's rotation, about z.
BODY_3D = ("x", "y", "z", "theta_x", "theta_y", "theta")
#: What a support holds of a body in 3-D: all but its turning.
SUPPORT_3D = BODY_3D[:5]

#: The model dimensions a train may have (:attr:`GearTrain.dimension`).
DIMENSIONS = ("2d", "3d")


def in_dimension(kind: Kind, dimension: str) -> Kind:
    """The form of ``kind`` a train of ``dimension`` uses: the kind itself for a planar
    train (``"2d"``) or a kind without out-of-plane coordinates
    (:attr:`Kind.coords_3d` None); for a 3-D train, the kind with its coordinates
    :attr:`Kind.coords_3d` (the same object for every call, so that it is derived and
    its code generated once).

    Parameters
    ----------
    kind : Kind
    dimension : {"2d", "3d"}

    Returns
    -------
    Kind
    """
    if dimension == "2d" or kind.coords_3d is None or kind.coords == kind.coords_3d:
        return kind
    if dimension != "3d":
        raise ParameterError(f"dimension must be one of {DIMENSIONS}, got {dimension!r}")
    three = _THREE_D.get(kind)
    if three is None:
        import dataclasses

        reports = {okind: dict(parts) for okind, parts in kind.reports.items()}
        for okind, parts in kind.reports_3d.items():
            reports.setdefault(okind, {}).update(parts)
        three = dataclasses.replace(kind, coords=kind.coords_3d, reports=reports)
        _THREE_D[kind] = three
    return three


#: The 3-D form of each kind (:func:`in_dimension`), by kind object.
_THREE_D: dict = {}
