"""Train files: TOML read with :mod:`tomllib` and written back losslessly.

Schema (a contract: extend it, do not change it)::

    name = "Model A"
    units = "in-lbf-s"              # informative
    order = ["driver", "p", "g"]    # optional: body order in the DOF vector
    [inertias.driver]
    inertia = 1.2e-3
    [gears.p]
    mass = 5.5e-3
    inertia = 5.3e-3
    base_radius = 1.39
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

Optional extensions: ``bearing.cx``/``cy`` and mesh/shaft ``damping`` (element damping),
mesh ``arm_driver``/``arm_driven`` (friction moment arms), ``name`` on meshes and
shafts. Without ``order``, inertias come first, then gears, each in file order.
"""

from __future__ import annotations

import difflib
import json
import math
import re
import tomllib
from pathlib import Path
from typing import Any

from .errors import GearTrainError, TrainFileError
from .train import GROUND, GearTrain

TOP_KEYS = ("name", "units", "order", "inertias", "gears", "meshes", "shafts")
INERTIA_KEYS = ("inertia",)
GEAR_KEYS = ("mass", "inertia", "base_radius", "bearing")
MESH_KEYS = (
    "driver",
    "driven",
    "stiffness",
    "ste",
    "friction",
    "angle",
    "damping",
    "arm_driver",
    "arm_driven",
    "name",
)
SHAFT_KEYS = ("between", "stiffness", "damping", "name")
MESH_REQUIRED = ("driver", "driven", "stiffness")


def _check_keys(where: str, table: Any, allowed, required=()) -> dict:
    if not isinstance(table, dict):
        raise TrainFileError(f"{where}: expected a table, got {type(table).__name__} {table!r}")
    for key in table:
        if key not in allowed:
            close = difflib.get_close_matches(key, allowed, n=1)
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


def from_dict(doc: dict, source: str = "<train>") -> GearTrain:
    """Build a train from a parsed TOML document; errors name ``source`` and the table."""
    _check_keys(source, doc, TOP_KEYS)
    name = doc.get("name", Path(source).stem if source != "<train>" else "gear train")
    train = GearTrain(str(name), units=str(doc.get("units", "")))
    inertias = _table_of(source, doc, "inertias", dict)
    gears = _table_of(source, doc, "gears", dict)
    meshes = _table_of(source, doc, "meshes", list)
    shafts = _table_of(source, doc, "shafts", list)

    bodies: dict[str, tuple[str, dict]] = {}
    for kind, tables, keys, required in (
        ("inertias", inertias, INERTIA_KEYS, INERTIA_KEYS),
        ("gears", gears, GEAR_KEYS, ("mass", "inertia", "base_radius")),
    ):
        for nname, table in tables.items():
            where = f"{source}: [{kind}.{nname}]"
            _check_keys(where, table, keys, required)
            if nname in bodies:
                raise TrainFileError(f"{where}: duplicate node name {nname!r}")
            bodies[nname] = (kind, table)

    order = doc.get("order", list(inertias) + list(gears))
    if not isinstance(order, list) or sorted(map(str, order)) != sorted(bodies):
        raise TrainFileError(
            f"{source}: 'order' must list every inertia and gear exactly once, "
            f"got {order!r} for bodies {sorted(bodies)}"
        )
    for nname in order:
        kind, table = bodies[nname]
        where = f"{source}: [{kind}.{nname}]"
        try:
            if kind == "inertias":
                train.add_inertia(nname, **table)
            else:
                train.add_gear(nname, **table)
        except GearTrainError as err:
            raise _relabel(where, err) from None

    for i, table in enumerate(meshes):
        where = f"{source}: [[meshes]] #{i + 1}"
        _check_keys(where, table, MESH_KEYS, MESH_REQUIRED)
        args = dict(table)
        driver, driven = args.pop("driver"), args.pop("driven")
        try:
            train.add_mesh(driver, driven, **args)
        except GearTrainError as err:
            raise _relabel(where, err) from None

    for i, table in enumerate(shafts):
        where = f"{source}: [[shafts]] #{i + 1}"
        _check_keys(where, table, SHAFT_KEYS, ("between", "stiffness"))
        args = dict(table)
        between = args.pop("between")
        if not (isinstance(between, list) and len(between) in (1, 2)):
            raise TrainFileError(
                f"{where}: 'between' must be [a, b] or [a] (clamped to ground), got {between!r}"
            )
        try:
            train.add_shaft(*between, **args)
        except GearTrainError as err:
            raise _relabel(where, err) from None
    return train


def loads(text: str, source: str = "<string>") -> GearTrain:
    """Parse a train from TOML text."""
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise TrainFileError(f"{source}: not valid TOML: {err}") from None
    return from_dict(doc, source)


def load(path: str | Path) -> GearTrain:
    """Read a train file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise TrainFileError(f"{path}: cannot read train file: {err.strerror}") from None
    return loads(text, str(path))


_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k: str) -> str:
    return k if _BARE.match(k) else json.dumps(k)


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
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    raise TrainFileError(f"cannot write value of type {type(v).__name__}")


def dumps(train: GearTrain) -> str:
    """The train as TOML text; ``loads(dumps(t))`` rebuilds ``t`` exactly."""
    g = train.graph
    lines = [f"name = {_value(train.name)}", f"units = {_value(train.units)}"]
    lines.append(f"order = {_value(train.bodies)}")
    for n in train.inertias:
        lines += ["", f"[inertias.{_key(n)}]", f"inertia = {_value(g.nodes[n]['inertia'])}"]
    for n in train.gears:
        d = g.nodes[n]
        lines += ["", f"[gears.{_key(n)}]"]
        lines += [f"{k} = {_value(d[k])}" for k in ("mass", "inertia", "base_radius")]
        if d["bearing"] is not None:
            lines.append(f"bearing = {_value(d['bearing'])}")
    for a, b, d in train.iter_meshes():
        lines += ["", "[[meshes]]", f"name = {_value(d['name'])}"]
        lines += [f"driver = {_value(a)}", f"driven = {_value(b)}"]
        for k in ("stiffness", "ste", "friction", "angle", "damping", "arm_driver", "arm_driven"):
            if k in ("stiffness", "ste", "friction", "angle") or d[k] != 0.0:
                lines.append(f"{k} = {_value(d[k])}")
    for a, b, d in train.iter_shafts():
        between = [a] if b == GROUND else [a, b]
        lines += ["", "[[shafts]]", f"name = {_value(d['name'])}"]
        lines += [f"between = {_value(between)}", f"stiffness = {_value(d['stiffness'])}"]
        if d["damping"] != 0.0:
            lines.append(f"damping = {_value(d['damping'])}")
    return "\n".join(lines) + "\n"


def save(train: GearTrain, path: str | Path) -> None:
    """Write ``train`` to a TOML file."""
    Path(path).write_text(dumps(train), encoding="utf-8")
