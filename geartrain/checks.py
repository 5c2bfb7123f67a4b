"""Whole-train checks run before any numerics (single-field checks live in ``validation``)."""

from __future__ import annotations

import warnings
from typing import TYPE_CHECKING

import networkx as nx

from .errors import GearTrainWarning, TopologyError

if TYPE_CHECKING:
    from .train import GearTrain


def check_train(train: "GearTrain") -> None:
    """Raise :class:`TopologyError` for an unusable train; warn for a suspicious one."""
    bodies = train.bodies
    if not bodies:
        raise TopologyError(f"train {train.name!r} is empty: add gears or inertias first")
    g = train.graph
    isolated = [n for n in bodies if g.degree(n) == 0]
    if isolated:
        raise TopologyError(
            f"train {train.name!r}: isolated bod{'y' if len(isolated) == 1 else 'ies'} "
            f"{isolated}: every gear or inertia needs a mesh or a shaft"
        )
    if not train.gears:
        warnings.warn(
            f"train {train.name!r} has no gears: a purely torsional model",
            GearTrainWarning,
            stacklevel=3,
        )
    parts = [sorted(c) for c in nx.weakly_connected_components(g.subgraph(bodies))]
    if len(parts) > 1:
        warnings.warn(
            f"train {train.name!r} is disconnected into {len(parts)} parts: {parts}; "
            "they are analysed together but do not interact",
            GearTrainWarning,
            stacklevel=3,
        )
