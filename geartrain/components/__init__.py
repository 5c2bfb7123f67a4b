"""The registry of component kinds: one file per kind, every stage iterates this.

Register a new kind with :func:`register`; see ``docs/theory.md`` ("Component kinds:
the registry, and how to add a kind") for a worked example. Registry order is the
order of element groups, inputs and outputs, and of the sections of a written train
file.
"""

from __future__ import annotations

from ..errors import TopologyError
from .base import GROUND, REQUIRED, Field, FileForm, Kind, Param, Report, Symbols
from .bearing import BEARING
from .gear import GEAR
from .inertia import INERTIA
from .mesh import MESH
from .shaft import SHAFT

#: Every kind, by name, in registry order.
KINDS: dict[str, Kind] = {}


def register(kind: Kind, *, replace: bool = False) -> Kind:
    """Add ``kind`` to the registry (``replace=True`` to redefine one of that name).

    Parameters
    ----------
    kind : Kind
    replace : bool

    Returns
    -------
    Kind
        ``kind``, so that a module can write ``MY_KIND = register(Kind(...))``.
    """
    if not isinstance(kind, Kind):
        raise TypeError(f"register() takes a Kind, got {type(kind).__name__}")
    if kind.name in KINDS and not replace:
        raise TopologyError(f"a component kind {kind.name!r} is already registered")
    if kind.name == GROUND:
        raise TopologyError(f"{GROUND!r} is reserved for the ground node")
    KINDS[kind.name] = kind
    return kind


def unregister(name: str) -> None:
    """Remove a kind from the registry (tests that define their own)."""
    KINDS.pop(name, None)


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
        for parts in (k.reports.get(output_kind),):
            if parts:
                return next(iter(parts.values())).dim
    raise TopologyError(f"no registered kind reports {output_kind!r}")


def body_kinds() -> list[Kind]:
    return [k for k in KINDS.values() if k.is_body]


def element_kinds() -> list[Kind]:
    return [k for k in KINDS.values() if not k.is_body]


for _k in (INERTIA, GEAR, BEARING, MESH, SHAFT):
    register(_k)

__all__ = [
    "GROUND",
    "KINDS",
    "REQUIRED",
    "Field",
    "FileForm",
    "Kind",
    "Param",
    "Report",
    "Symbols",
    "body_kinds",
    "element_kinds",
    "kind",
    "output_dimension",
    "register",
    "unregister",
]
