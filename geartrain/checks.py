"""Whole-train checks run before any numerics (single-field checks live in ``validation``)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import networkx as nx

from .errors import TopologyError, warn

if TYPE_CHECKING:
    from .train import GearTrain


def check_train(train: GearTrain) -> None:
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
        warn(f"train {train.name!r} has no gears: a purely torsional model")
    free = [n for n in train.gears if g.nodes[n]["bearing"] is None]
    if free:
        warn(
            f"train {train.name!r}: gear(s) {free} have no bearing: their centres are free "
            "(rigid-body translation modes); give bearing=(kx, ky) or 'rigid' if that is "
            "not meant"
        )
    _check_conditioning(train)
    parts = [sorted(c) for c in nx.weakly_connected_components(g.subgraph(bodies))]
    if len(parts) > 1:
        warn(
            f"train {train.name!r} is disconnected into {len(parts)} parts: {parts}; "
            "they are analysed together but do not interact"
        )


#: Beyond this ratio of element frequency scales, low modes lose digits in double precision.
CONDITIONING_LIMIT = 1e12


def _check_conditioning(train: GearTrain) -> None:
    """Warn when the stiffest and softest elements are so far apart, relative to the
    inertia they act on, that double precision cannot resolve the soft modes."""
    g = train.graph
    scales = {}
    for n in train.gears:
        d = g.nodes[n]
        if isinstance(d["bearing"], dict):
            for k in ("kx", "ky"):
                scales[f"bearing {k} of {n!r}"] = d["bearing"][k] / d["mass"]
    for a, b, d in train.iter_meshes():
        A, B = g.nodes[a], g.nodes[b]
        scales[f"mesh {d['name']!r}"] = d["stiffness"] * (
            A["base_radius"] ** 2 / A["inertia"] + B["base_radius"] ** 2 / B["inertia"]
        )
    for a, b, d in train.iter_shafts():
        inv = sum(1 / g.nodes[n]["inertia"] for n in (a, b) if g.nodes[n]["kind"] != "ground")
        scales[f"shaft {d['name']!r}"] = d["stiffness"] * inv
    if len(scales) < 2:
        return
    hi, lo = max(scales, key=scales.get), min(scales, key=scales.get)
    ratio = scales[hi] / scales[lo]
    if ratio > CONDITIONING_LIMIT:
        warn(
            f"train {train.name!r}: stiffness-to-inertia ratio of {hi} over {lo} is "
            f"{ratio:.1e} (> {CONDITIONING_LIMIT:.0e}): the softest modes lose accuracy "
            "in double precision"
        )
