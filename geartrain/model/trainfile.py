"""Train files: TOML read with :mod:`tomllib` and written back losslessly.

Schema (a contract: extend it, do not change it)::

    name = "Model A"
    units = "in-lbf-s"              # the system bare numbers are in (default "SI")
    order = ["driver", "p", "g"]    # optional: body order in the DOF vector
    dimension = "3d"                # optional: "2d" (default, planar) or "3d"
    [inertias.driver]
    inertia = 1.2e-3
    [gears.p]
    mass = 5.5e-3
    inertia = 5.3e-3
    base_radius = 1.39
    teeth = 17                      # optional, a whole number >= 5 (kinematics)
    bearing = { kx = 82e4, ky = 73.8e4 }   # or "rigid"; omitted: free centre
    [[meshes]]
    driver = "p"
    driven = "g"
    stiffness = 2.77e6
    ste = 50e-6                     # optional, default 0
    friction = 0.03                 # optional, default 0
    angle = 0.0                     # optional, degrees, default 0
    [[shafts]]
    between = ["driver", "p"]       # second entry "ground" for a clamped end
    stiffness = 7.09
    [[bearings]]                    # optional: bearings as elements
    name = "p-on-g"
    body = "p"
    to = "g"                        # a body, or "ground" (the default)
    kx = 1e8
    ky = 1e8                        # optional cx, cy

Gears and rings from design data (``docs/design_data.md``): instead of ``mass``,
``inertia`` and ``base_radius`` (each still overrides what is derived)::

    [gears.p]
    teeth = 20                      # required with design data
    module = 3e-3                   # normal module (m in SI; or "3 mm")
    face_width = 0.04               # m in SI
    pressure_angle = 20.0           # optional, degrees (default 20)
    helix_angle = 0.0               # optional, degrees (default 0), |beta| < 45
    shift = 0.0                     # optional, profile shift coefficient (default 0)
    bore = 0.02                     # optional, m (default 0: solid)
    material = "steel"              # optional: steel, cast_iron, bronze, aluminium,
                                    # or { E = 2.1e11, nu = 0.3, density = 7850.0 }
    bearing = "rigid"
    [rings.r]                       # the same, with outer_diameter (the rim's, m) for
    outer_diameter = 0.5            # mass and inertia, and optional internal = true
    [[meshes]]
    driver = "p"
    driven = "g"
    stiffness = "iso6336"           # ISO 6336-1 method B from both gears' design data
    center_distance = 0.12          # optional, m (default: zero backlash)

``base_radius = d_b / 2``; mass and inertia are a disk of the mean diameter
``(d_a + d_f) / 2`` with the bore (a ring: an annulus from it to ``outer_diameter``).
The design data are written back as given, and loading derives the rest again.

Units (``docs/units.md``): bare numbers are in the ``units`` preset (``"SI"`` when the
key is absent); any number may instead be a string with a unit, ``mass = "3 kg"``,
``stiffness = "4e8 N/m"``, ``angle = "0.3 rad"``, converted into the preset on loading.
Design data are stored in SI and written back in the preset.

Optional extensions: ``bearing.cx``/``cy`` and mesh/shaft ``damping`` (element damping),
mesh ``arm_driver``/``arm_driven`` (friction moment arms), ``name`` on every element,
``teeth`` on gears and rings (0 or absent: not given, and not written back).
Without ``order``, bodies come in registry order of their sections (inertias, then
gears), each in file order.

Every section and its keys come from the registry of component kinds
(:mod:`geartrain.components`): a kind's :class:`FileForm` names its section, its end
keys and the body-table key under which it is written inline; its fields are the keys.
"""

from __future__ import annotations

import difflib
import math
import re
import tomllib
from os import PathLike
from pathlib import Path
from typing import Any

from geartrain.components import GROUND, KINDS, Kind, describe, in_dimension, is_inline
from geartrain.errors import GearTrainError, TrainFileError
from geartrain.model import beam_shafts
from geartrain.model.housings import housing_from_file
from geartrain.model.planetary import SET_KEYS
from geartrain.model.train import GearTrain
from geartrain.quantities.files import write_text
from geartrain.quantities.values import design_from_si

#: Top-level keys besides the kinds' sections.
HEAD_KEYS = ("name", "units", "order", "drive", "dimension")
#: The keys of the top-level ``drive = { input = "motor", sense = -1 }`` (GearTrain.set_drive).
DRIVE_KEYS = ("input", "sense")
#: Builder sections: a table of sets, each built by a function of the train.
PLANETARY = "planetary"
#: Sections of housings (receptance at bearing points) and receivers of sound
#: (``docs/acoustics.md``): ``[housings.h]`` with ``receptance`` and ``points``, a bearing
#: ``to = "h.p1"``; ``[receivers.mic]`` with ``kind`` and ``area``.
SOUND_KEYS = ("housings", "receivers")
RECEIVER_KEYS = ("kind", "area", "sigma")
#: Body-table key listing coordinates held at zero (beyond an inline "rigid").
FIXED_KEY = "fixed"


def _inline_kinds() -> dict[str, Kind]:
    return {k.file.inline: k for k in KINDS.values() if k.file is not None and k.file.inline}


def top_keys() -> tuple[str, ...]:
    sections = tuple(k.file.section for k in KINDS.values() if k.file is not None)
    return HEAD_KEYS + sections + (PLANETARY,) + SOUND_KEYS + (beam_shafts.BEAMS_KEY,)


def _design_keys(kind: Kind) -> tuple[str, ...]:
    """The keys a table of ``kind`` may hold beside its fields: design data and
    structured tables (a mesh's ``variation``)."""
    return (kind.design.keys if kind.design is not None else ()) + kind.table_names


def body_keys(kind: Kind) -> tuple[str, ...]:
    return (
        kind.field_names
        + _design_keys(kind)
        + tuple(_inline_kinds())
        + (FIXED_KEY, beam_shafts.AT_KEY)
    )


def element_keys(kind: Kind) -> tuple[str, ...]:
    ends = kind.file.ends
    ends = (ends,) if isinstance(ends, str) else tuple(ends)
    return ends + kind.field_names + _design_keys(kind) + ("name",)


def _required(kind: Kind, table: dict) -> tuple[str, ...]:
    """The required keys of a table: the kind's required fields, less those its design
    data derive when the table has design data."""
    skip = kind.design.derives if kind.design is not None and kind.design.given(table) else ()
    return tuple(f.name for f in kind.fields if f.required and f.name not in skip)


def _check_keys(where: str, table: Any, allowed, required=()) -> dict:
    if not isinstance(table, dict):
        raise TrainFileError(f"{where}: expected a table, got {type(table).__name__} {table!r}")
    for key in table:
        if key not in allowed:
            close = difflib.get_close_matches(str(key), allowed, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise TrainFileError(
                f"{where}: unknown key {key!r}{hint}; allowed keys: {', '.join(allowed)}"
            )
    for key in required:
        if key not in table:
            raise TrainFileError(f"{where}: missing required key {key!r}")
    return table


def _table_of(where: str, doc: dict, key: str, kind: type) -> Any:
    value = doc.get(key, kind())
    if not isinstance(value, kind):
        shape = "table" if kind is dict else "array of tables ([[...]])"
        raise TrainFileError(f"{where}: {key!r} must be a {shape}, got {type(value).__name__}")
    return value


def _relabel(where: str, err: GearTrainError) -> GearTrainError:
    return type(err)(f"{where}: {err}")


def _ends(where: str, kind: Kind, table: dict) -> tuple:
    """The element's ends from its end keys; a missing last end is ground."""
    form = kind.file
    if isinstance(form.ends, str):
        ends = table.pop(form.ends)
        n = len(kind.ends)
        if not (isinstance(ends, list) and form.required_ends <= len(ends) <= n):
            raise TrainFileError(
                f"{where}: {form.ends!r} must be [a, b] or [a] (clamped to ground), got {ends!r}"
            )
        return tuple(ends)
    return tuple(table.pop(k) for k in form.ends if k in table)


def from_dict(doc: dict, source: str = "<train>") -> GearTrain:
    """Build a train from a parsed TOML document; errors name ``source`` and the table."""
    _check_keys(source, doc, top_keys())
    name = doc.get("name", Path(source).stem if source != "<train>" else "gear train")
    units = doc.get("units", "")
    dimension = doc.get("dimension", "2d")
    for key, value in (("name", name), ("units", units), ("dimension", dimension)):
        if not isinstance(value, str):
            raise TrainFileError(
                f"{source}: {key!r} must be a string, got {type(value).__name__} {value!r}"
            )
    try:
        train = GearTrain(name, units=units, dimension=dimension)
    except GearTrainError as err:
        raise _relabel(source, err) from None
    inline = _inline_kinds()
    # beam shafts first: their nodes are bodies that `at` and elements name
    for bname, table in _table_of(source, doc, beam_shafts.BEAMS_KEY, dict).items():
        where = f"{source}: [{beam_shafts.BEAMS_KEY}.{bname}]"
        if not isinstance(table, dict):
            raise TrainFileError(f"{where}: expected a table, got {type(table).__name__}")
        try:
            beam_shafts.add_beam(train, str(bname), **table)
        except TypeError:
            keys = ("material", "sections", "shear", "stations", "damping")
            _check_keys(where, table, keys, ("material", "sections"))
            raise
        except GearTrainError as err:
            raise _relabel(where, err) from None

    bodies: dict[str, tuple[Kind, dict]] = {}
    for k in KINDS.values():
        if not k.is_body or k.file is None:
            continue
        tables = _table_of(source, doc, k.file.section, dict)
        for nname, table in tables.items():
            where = f"{source}: [{k.file.section}.{nname}]"
            _check_keys(where, table, body_keys(k))
            _check_keys(where, table, body_keys(k), _required(k, table))
            if nname in bodies:
                raise TrainFileError(f"{where}: duplicate node name {nname!r}")
            bodies[nname] = (k, table)

    order = doc.get("order", list(bodies))
    if (
        not isinstance(order, list)
        or not all(isinstance(n, str) for n in order)
        or sorted(order) != sorted(bodies)
    ):
        kinds = ", ".join(k.plural or k.name for k in KINDS.values() if k.is_body and k.file)
        raise TrainFileError(
            f"{source}: 'order' must list every body ({kinds}) outside planetary sets "
            "exactly once (a set's bodies follow them), "
            f"got {order!r} for bodies {sorted(bodies)}"
        )
    for nname in order:
        k, table = bodies[str(nname)]
        where = f"{source}: [{k.file.section}.{nname}]"
        named = k.field_names + _design_keys(k)
        fields = {key: v for key, v in table.items() if key in named}
        supports = {key: v for key, v in table.items() if key in inline}
        try:
            train.add_body(
                k.name, str(nname), fixed=table.get(FIXED_KEY, ()), inline=supports, **fields
            )
        except GearTrainError as err:
            raise _relabel(where, err) from None
    for nname in order:  # bodies on beam nodes, once every body is there
        k, table = bodies[str(nname)]
        if table.get(beam_shafts.AT_KEY) is not None:
            where = f"{source}: [{k.file.section}.{nname}]"
            try:
                beam_shafts.place(train, str(nname), table[beam_shafts.AT_KEY])
            except GearTrainError as err:
                raise _relabel(where, err) from None

    # planetary sets after the bodies (their members follow them in the DOF order) and
    # before the elements, which may join their members (a shaft to "s1.sun")
    for sname, table in _table_of(source, doc, PLANETARY, dict).items():
        where = f"{source}: [{PLANETARY}.{sname}]"
        _check_keys(where, table, SET_KEYS)
        spec = dict(table)
        try:
            train.add_planetary(str(sname), **spec)
        except GearTrainError as err:
            raise _relabel(where, err) from None

    # housings before the elements: a bearing may join a housing point ("h.p1")
    folder = Path(source).parent if source not in ("<train>", "<string>") else Path.cwd()
    for hname, table in _table_of(source, doc, "housings", dict).items():
        where = f"{source}: [housings.{hname}]"
        if not isinstance(table, dict):
            raise TrainFileError(f"{where}: expected a table")
        try:
            housing_from_file(train, str(hname), table, where, folder)
        except TrainFileError:
            raise
        except GearTrainError as err:
            raise _relabel(where, err) from None
    for rname, table in _table_of(source, doc, "receivers", dict).items():
        where = f"{source}: [receivers.{rname}]"
        _check_keys(where, table, RECEIVER_KEYS)
        try:
            train.add_receiver(str(rname), **table)
        except GearTrainError as err:
            raise _relabel(where, err) from None

    for k in KINDS.values():
        if k.is_body or k.file is None:
            continue
        section = k.file.section
        for i, table in enumerate(_table_of(source, doc, section, list)):
            where = f"{source}: [[{section}]] #{i + 1}"
            form = k.file
            _check_keys(where, table, element_keys(k))
            required = _required(k, table)
            if isinstance(form.ends, str):
                required = (form.ends,) + required
            else:
                required = tuple(form.ends[: form.required_ends]) + required
            _check_keys(where, table, element_keys(k), required)
            args = dict(table)
            ends = _ends(where, k, args)
            try:
                train.add_element(k.name, *ends, **args)
            except GearTrainError as err:
                raise _relabel(where, err) from None
    if "drive" in doc:  # last: the meshes' loaded flanks follow the whole train's kinematics
        drive = doc["drive"]
        where = f"{source}: drive"
        if not isinstance(drive, dict):
            raise TrainFileError(f"{where} must be a table {{ input = body, sense = 1 or -1 }}")
        _check_keys(where, drive, DRIVE_KEYS, ("input",))
        try:
            train.set_drive(drive["input"], drive.get("sense", 1))
        except GearTrainError as err:
            raise _relabel(where, err) from None
    return train


def loads(text: str, source: str = "<string>") -> GearTrain:
    """Parse a train from TOML text; errors name ``source``.

    Parameters
    ----------
    text : str
        The train file's text (TOML, the schema of this module).
    source : str, optional
        What the text came from, named in every error; default ``"<string>"``.

    Returns
    -------
    GearTrain
        The train, every field validated.

    Raises
    ------
    TrainFileError
        Naming ``source`` and the table, for text that is not a valid train file.
    """
    if not isinstance(text, str):
        raise TrainFileError(
            f"{source}: a train file's text must be a str, got {type(text).__name__}"
            + (
                " (decode bytes first, or give the path to load())"
                if isinstance(text, bytes)
                else ""
            )
        )
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise TrainFileError(f"{source}: not valid TOML: {err}") from None
    except ValueError as err:  # e.g. an integer beyond Python's 4,300-digit limit
        raise TrainFileError(f"{source}: cannot read a value: {err}") from None
    return from_dict(doc, source)


def load(path: str | Path) -> GearTrain:
    """Read a train file (UTF-8 TOML); errors name the file and the table.

    Parameters
    ----------
    path : str or Path
        The train file (``examples/*.toml``).

    Returns
    -------
    GearTrain
        The train, every field validated.

    Raises
    ------
    TrainFileError
        If the file cannot be read, is not UTF-8, or is not a valid train file.
    """
    if not isinstance(path, (str, PathLike)) or (isinstance(path, str) and not path):
        raise TrainFileError(f"the train file to load must be a path (str or Path), got {path!r}")
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise TrainFileError(f"{path}: cannot read train file: {err.strerror or err}") from None
    except UnicodeDecodeError as err:
        raise TrainFileError(f"{path}: not a UTF-8 text file ({err.reason})") from None
    return loads(text, str(path))


_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _string(text: str) -> str:
    """A TOML basic string: quotes, backslashes and control characters escaped, every
    other character (an emoji too) as itself."""
    out = []
    for ch in text:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def _key(k: str) -> str:
    return k if _BARE.match(k) else _string(k)


def _value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        if not math.isfinite(v):
            raise TrainFileError(f"cannot write non-finite value {v!r}")
        return repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    raise TrainFileError(f"cannot write value of type {type(v).__name__}")


def _written_fields(k: Kind, d: dict, units: str) -> dict:
    """The fields worth writing: every one, except a zero that the kind hides; of a
    component with design data, the data as given instead of what they derive (stored
    in SI, written as numbers of the train's system ``units`` that read back exactly)."""
    derived = d.get("derived", {})
    out = {
        f.name: d[f.name]
        for f in k.fields
        if f.name not in derived and (f.required or not (f.hide_zero and d[f.name] == f.default))
    }
    design = d.get("design", {})
    if design:
        out.update(design_from_si(design, k.design.dims if k.design else {}, units))
    out.update({t: d[t] for t in k.table_names if d.get(t) is not None})
    return out


def _written_inline(g, k: Kind, e) -> bool:
    """Whether element ``e`` (of kind ``k``) is written in its body's table: named
    as an inline one, and its body's inline key is not already taken by ``"rigid"``
    (a body held rigidly that also has a support element of the same name writes it
    as a ``[[section]]``, or the table would hold the key twice)."""
    if not is_inline(k, e.name, e.ends):
        return False
    if g.nodes[e.ends[0]].get(beam_shafts.OF_BEAM):  # a beam node has no table of its own
        return False
    fixed = set(g.nodes[e.ends[0]].get("fixed", ()))
    return not (fixed and set(_held(g, k)) <= fixed)


def _held(g, k: Kind) -> tuple[str, ...]:
    """The coordinates of its body that an element of kind ``k`` at end 0 holds, in the
    dimension of the train whose graph is ``g`` (``"rigid"`` fixes them)."""
    return in_dimension(k, g.graph.get("dimension", "2d")).coords[0]


def dumps(train: GearTrain) -> str:
    """The train as TOML text; ``loads(dumps(t))`` rebuilds ``t`` exactly.

    Parameters
    ----------
    train : GearTrain
        The train to write.

    Returns
    -------
    str
        The train file's text.
    """
    if not isinstance(train, GearTrain):
        raise TrainFileError(f"can only write a GearTrain, got {type(train).__name__} {train!r}")
    for h, rec in train.housings.items():
        if rec.table is None:  # the receptance lives in its file; one made in Python has none
            raise TrainFileError(
                f"train {train.name!r}: housing {h!r} has no receptance file (it was given "
                "as a Receptance): write its receptance with write_table and add it by path"
            )
    attached = train.housing_bearings  # written as [[bearings]] with to = "h.p"
    g = train.graph
    # a kind without a file form is written only as part of a beam shaft: one added on
    # its own would be dropped, and the file would load as another train
    parts = [*g.nodes(data=True), *((e, d) for _, _, e, d in g.edges(keys=True, data=True))]
    for name, d in parts:
        k = KINDS.get(d.get("kind"))
        if k is not None and k.file is None and not d.get(beam_shafts.OF_BEAM):
            raise TrainFileError(
                f"train {train.name!r}: {describe(k.name, name)} is not part of a beam shaft: "
                f"a train file holds it only in [{beam_shafts.BEAMS_KEY}] (add_beam)"
            )
    lines = [f"name = {_value(train.name)}", f"units = {_value(train.units)}"]
    if train.dimension != "2d":
        lines.append(f"dimension = {_value(train.dimension)}")
    beams = beam_shafts.beams_of(train)
    at = beam_shafts.placed(train)
    made = {n for n in train.bodies if g.nodes[n].get(beam_shafts.OF_BEAM)}
    lines.append(f"order = {_value([n for n in train.bodies if n not in made])}")
    if train.drive is not None:
        lines.append(f"drive = {_value(dict(zip(DRIVE_KEYS, train.drive)))}")
    for bname, table in beams.items():
        lines += ["", f"[{beam_shafts.BEAMS_KEY}.{_key(bname)}]"]
        lines += [f"{key} = {_value(v)}" for key, v in table.items()]
    inline_of: dict[str, list] = {}
    for e in train.elements():
        k = KINDS[e.kind]
        if _written_inline(g, k, e) and e.name not in attached:
            inline_of.setdefault(e.ends[0], []).append((k, e.attrs))
    for k in KINDS.values():
        if not k.is_body or k.file is None:
            continue
        for n in train.bodies_of(k.name):
            d = g.nodes[n]
            lines += ["", f"[{k.file.section}.{_key(n)}]"]
            lines += [f"{f} = {_value(v)}" for f, v in _written_fields(k, d, train.units).items()]
            fixed = tuple(d.get("fixed", ()))
            for sk, attrs in inline_of.get(n, []):
                written = _written_fields(sk, attrs, train.units)
                lines.append(f"{sk.file.inline} = {_value(written)}")
            for key, sk in _inline_kinds().items():
                if fixed and set(_held(g, sk)) <= set(fixed):
                    lines.append(f'{key} = "rigid"')
                    fixed = tuple(c for c in fixed if c not in _held(g, sk))
            if fixed:
                lines.append(f"{FIXED_KEY} = {_value(list(fixed))}")
            if n in at:
                lines.append(f"{beam_shafts.AT_KEY} = {_value(at[n])}")
    for k in KINDS.values():
        if k.is_body or k.file is None:
            continue
        form = k.file
        for e in train.elements(k.name):
            if _written_inline(g, k, e) and e.name not in attached:
                continue
            if e.attrs.get(beam_shafts.AT_KEY) is not None:  # written as its body's `at`
                continue
            lines += ["", f"[[{form.section}]]", f"name = {_value(e.name)}"]
            ends = list(e.ends)
            if e.name in attached:  # its ground end is a housing's point
                ends[k.ground_end] = ".".join(attached[e.name])
            if k.ground_end is not None and ends[k.ground_end] == GROUND:
                del ends[k.ground_end]
            if isinstance(form.ends, str):
                lines.append(f"{form.ends} = {_value(ends)}")
            else:
                full = dict(zip(k.ends, ends if e.name in attached else e.ends))
                for key, role in zip(form.ends, k.ends):
                    if full[role] != GROUND:
                        lines.append(f"{key} = {_value(full[role])}")
            written = _written_fields(k, e.attrs, train.units)
            lines += [f"{f} = {_value(v)}" for f, v in written.items()]
    for h, rec in train.housings.items():
        lines += ["", f"[housings.{_key(h)}]"]
        lines += [f"receptance = {_value(str(Path(rec.path).resolve()))}"]
        lines += [f"points = {_value(list(rec.points))}"]
    for rname, r in train.receivers.items():
        lines += ["", f"[receivers.{_key(rname)}]", f"kind = {_value(r.kind)}"]
        lines += [f"area = {_value(r.area)}"] if r.area is not None else []
        lines += [f"sigma = {_value(r.sigma)}"] if r.sigma != 1.0 else []
    return "\n".join(lines) + "\n"


def save(train: GearTrain, path: str | Path, *, overwrite: bool = False) -> None:
    """Write ``train`` to a TOML file, atomically (a temporary file, then a rename).

    Parameters
    ----------
    train : GearTrain
        The train to write (as :func:`dumps` gives it).
    path : str or Path
        The file to write.
    overwrite : bool, optional
        Replace an existing file; default False.

    Raises
    ------
    TrainFileError
        If ``path`` exists and ``overwrite`` is false, or cannot be written.
    """
    write_text(path, dumps(train), overwrite=overwrite, error=TrainFileError)
