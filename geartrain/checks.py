"""Whole-train checks run before any numerics (single-field checks live in the kinds)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import networkx as nx
import numpy as np

from .components import kind as kind_of
from .errors import TopologyError, warn

if TYPE_CHECKING:
    from .train import GearTrain

#: Translational coordinates: a body that has them and no support floats.
_TRANSLATIONS = ("x", "y")


def check_train(train: GearTrain) -> None:
    """Raise :class:`TopologyError` for an unusable train; warn for a suspicious one."""
    from .train import GROUND

    bodies = train.bodies
    if not bodies:
        raise TopologyError(f"train {train.name!r} is empty: add gears or inertias first")
    touched: dict[str, set[str]] = {n: set() for n in bodies}
    partners: dict[str, set[str]] = {n: set() for n in bodies}
    supported = set()
    for e in train.elements():
        k = kind_of(e.kind)
        for end, coords in zip(e.ends, k.coords):
            if end != GROUND:
                touched[end].update(coords)
                partners[end].update(x for x in e.ends if x not in (end, GROUND))
        if k.family == "bending":
            supported.add(e.ends[0])
    isolated = [n for n in bodies if not partners[n] and set(train.coords(n)) - touched[n]]
    if isolated:
        raise TopologyError(
            f"train {train.name!r}: isolated bod{'y' if len(isolated) == 1 else 'ies'} "
            f"{isolated}: every gear or inertia needs a mesh or a shaft"
        )
    if not any(set(_TRANSLATIONS) & set(kind_of(train.body(n)["kind"]).coords) for n in bodies):
        warn(f"train {train.name!r} has no gears: a purely torsional model")
    free = [n for n in bodies if set(_TRANSLATIONS) & set(train.coords(n)) and n not in supported]
    if free:
        warn(
            f"train {train.name!r}: gear(s) {free} have no bearing: their centres are free "
            "(rigid-body translation modes); give bearing=(kx, ky) or 'rigid' if that is "
            "not meant"
        )
    _check_conditioning(train)
    g = train.graph
    parts = [sorted(c) for c in nx.weakly_connected_components(g.subgraph(bodies))]
    if len(parts) > 1:
        warn(
            f"train {train.name!r} is disconnected into {len(parts)} parts: {parts}; "
            "they are analysed together but do not interact"
        )


#: Beyond this ratio of element frequency scales, low modes lose digits in double precision.
CONDITIONING_LIMIT = 1e12


def log_scales(train: GearTrain) -> dict[str, float]:
    """``log(k / m_e)`` of every deflection of every element: its stiffness over the
    effective mass it acts on, ``k Cd M^-1 Cd^T``, from the element matrices; in logs
    so that no value overflows or underflows."""
    from .assembly import element_groups

    groups = element_groups(train)
    mass = {}
    for grp in groups.values():
        if grp.kind.is_body:
            M = grp.matrix("M")
            for i, n in enumerate(grp.names):
                for j, c in enumerate(grp.kind.coords):
                    mass[f"{n}.{c}"] = M[i, j, j]
    idx = {d: i for i, d in enumerate(train.dofs)}
    log_m = np.full(len(idx), np.inf)
    for d, i in idx.items():
        if mass.get(d, 0.0) > 0:
            log_m[i] = np.log(mass[d])
    out = {}
    with np.errstate(divide="ignore"):
        for grp in groups.values():
            H = grp.matrix("H")
            if grp.kind.is_body or H.shape[-1] == 0:
                continue
            Cd = grp.matrix("Cd")
            for i, name in enumerate(grp.names):
                live = grp.dofs[i] >= 0
                for j, d in enumerate(grp.numeric.springs):
                    k = H[i, j, j]
                    terms = 2 * np.log(np.abs(Cd[i, j, live])) - log_m[grp.dofs[i, live]]
                    terms = terms[np.isfinite(terms)]
                    if k <= 0 or not terms.size:
                        continue
                    top = terms.max()
                    lse = top + np.log(np.exp(terms - top).sum())
                    label = f"{grp.kind.name} {name!r}" + (
                        f" {d}" if len(grp.numeric.springs) > 1 else ""
                    )
                    out[label] = float(np.log(k) + lse)
    return out


def _check_conditioning(train: GearTrain) -> None:
    """Warn when the stiffest and softest elements are so far apart, relative to the
    inertia they act on, that double precision cannot resolve the soft modes."""
    scales = log_scales(train)
    if len(scales) < 2:
        return
    hi, lo = max(scales, key=scales.get), min(scales, key=scales.get)
    log_ratio = scales[hi] - scales[lo]
    if log_ratio > np.log(CONDITIONING_LIMIT):
        ratio = np.exp(min(log_ratio, 700.0))
        warn(
            f"train {train.name!r}: stiffness-to-inertia ratio of {hi} over {lo} is "
            f"{ratio:.1e} (> {CONDITIONING_LIMIT:.0e}): the softest modes lose accuracy "
            "in double precision"
        )
