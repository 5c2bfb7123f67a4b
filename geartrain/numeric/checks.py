"""Whole-train checks run before any numerics (single-field checks live in the kinds)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import networkx as nx
import numpy as np

from geartrain.components import GROUND
from geartrain.components import kind as kind_of
from geartrain.errors import TopologyError, warn
from geartrain.model.services import provide
from geartrain.numeric.assembly import element_groups
from geartrain.numeric.derive import numeric
from geartrain.quantities.values import fields_si

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain

#: Translational coordinates: a body that has them and no support floats.
_TRANSLATIONS = ("x", "y")


def check_train(train: GearTrain, groups=None) -> None:
    """Raise :class:`TopologyError` for an unusable train; warn for a suspicious one.

    ``groups`` are the train's element groups, if the caller has them. A frozen
    snapshot (:meth:`GearTrain.snapshot`) is checked once: its checks (and their
    warnings) are not repeated by the analyses that read it."""
    store = train.cache
    if store is not None:
        if store.get("checked"):
            return
        _check_train(train, groups)
        store["checked"] = True
        return
    _check_train(train, groups)


def _check_train(train: GearTrain, groups=None) -> None:
    bodies = train.bodies
    if not bodies:
        raise TopologyError(f"train {train.name!r} is empty: add gears or inertias first")
    touched: dict[str, set[str]] = {n: set() for n in bodies}
    partners: dict[str, set[str]] = {n: set() for n in bodies}
    # a centre is supported when bearings (or pins) link it to ground, perhaps through
    # another body (a planet on its carrier)
    supports = nx.Graph()
    for e in train.elements():
        k = train.form_of(e.kind)  # (its 3-D form in a 3-D train)
        for end, coords in zip(e.ends, k.coords):
            if end != GROUND:
                touched[end].update(coords)
                partners[end].update(x for x in e.ends if x not in (end, GROUND))
        if k.family == "bending":
            supports.add_edge(*e.ends[:2])
    for n in bodies:  # a centre held (bearing = "rigid") is on ground
        if set(_TRANSLATIONS) & set(kind_of(train.body(n)["kind"]).coords) and not (
            set(_TRANSLATIONS) & set(train.coords(n))
        ):
            supports.add_edge(n, GROUND)
    supported = nx.node_connected_component(supports, GROUND) if GROUND in supports else set()
    idle = [
        e.name
        for e in train.elements()
        if not any(
            c in train.coords(end)
            for end, cs in zip(e.ends, train.form_of(e.kind).coords)
            if end != GROUND
            for c in cs
        )
    ]
    if idle:
        warn(
            f"train {train.name!r}: element(s) {idle} move no DOF (the coordinates they "
            "join are fixed or ground): they have no effect"
        )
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
    _check_rigid(train)
    check_conditioning(train, groups)
    _check_plausible(train)
    g = train.graph
    parts = [sorted(c) for c in nx.weakly_connected_components(g.subgraph(bodies))]
    if len(parts) > 1:
        warn(
            f"train {train.name!r} is disconnected into {len(parts)} parts: {parts}; "
            "they are analysed together but do not interact"
        )


def _check_rigid(train: GearTrain) -> None:
    """A rigid element carries no energy: a magnitude it would carry (an STE, a
    friction coefficient, a damping) would silently do nothing, so it is refused."""
    for e in train.elements():
        k = kind_of(e.kind)
        if not k.is_rigid(e.attrs):
            continue
        partly = k.rigid_fields(e.attrs)
        if partly is not None:
            _check_partly_rigid(train, e, k, partly)
            continue
        for f in k.fields:
            if f.rule == "nonnegative" and f.default == 0 and e.attrs[f.name] != 0:
                raise TopologyError(
                    f"train {train.name!r}: {e.kind} {e.name!r} is rigid: its {f.name} "
                    f"({e.attrs[f.name]:g}) would "
                    "act on nothing (a rigid connection carries no energy); remove it, or "
                    "give the element a stiffness"
                )
        for t in k.table_names:
            if e.attrs.get(t) is not None:
                raise TopologyError(
                    f"train {train.name!r}: {e.kind} {e.name!r} is rigid: its {t} would act "
                    "on nothing (a rigid connection carries no energy); remove it, or give "
                    "the element a stiffness"
                )


def _check_partly_rigid(train: GearTrain, e, k, held: tuple[str, ...]) -> None:
    """A partly rigid element (a pin with ``kr = "rigid"``, ``kt`` a number) keeps its
    other springs and their dampers; a damper on a held direction would act on nothing,
    and a rigid stiffness that is no single direction's spring holds nothing."""
    field_of = {p: v.field for p, v in k.params.items() if v.end is None}
    springs = {
        field_of.get(kp): (d, field_of.get(cp)) for d, (kp, cp) in numeric(k).springs.items()
    }
    for name in held:
        if name not in springs:
            raise TopologyError(
                f'train {train.name!r}: {e.kind} {e.name!r}: {name} = "rigid" is not the '
                "stiffness of one deflection, so it cannot be held alone; make every "
                "stiffness rigid, or none"
            )
        d, damper = springs[name]
        if damper is not None and e.attrs[damper] != 0:
            raise TopologyError(
                f'train {train.name!r}: {e.kind} {e.name!r} has {name} = "rigid": its '
                f"{damper} ({e.attrs[damper]:g}) would act on nothing (its {d} deflection "
                f"is held); remove it, or give {name} a stiffness"
            )


def _check_plausible(train: GearTrain) -> None:
    """One warning listing what each kind finds valid but unlikely (:attr:`Kind.plausible`).

    A designed component's test reads its fields in SI, as its design data and geometry
    are stored (a gear's tip radius against its base radius), whatever the train's
    units; the others' fields stand alone (their tests compare ratios)."""

    def fields(attrs):
        k = kind_of(attrs["kind"])
        return fields_si(k.fields, attrs, train.units) if "design" in attrs else attrs

    found = []
    for name in train.bodies:
        attrs = train.body(name)
        test = kind_of(attrs["kind"]).plausible
        found += [f"{attrs['kind']} {name!r}: {m}" for m in (test(fields(attrs)) if test else [])]
    for e in train.elements():
        test = kind_of(e.kind).plausible
        found += [f"{e.kind} {e.name!r}: {m}" for m in (test(fields(e.attrs)) if test else [])]
    if found:
        more = f" (and {len(found) - 5} more)" if len(found) > 5 else ""
        warn(f"train {train.name!r}, unlikely values: " + "; ".join(found[:5]) + more)


#: Beyond this ratio of element frequency scales, low modes lose digits in double
#: precision even after refinement, whose error grows as ~1e-33 times the ratio of the
#: largest omega^2 to the mode's (against 80-digit references, Model A with its mesh
#: 1e17 times stiffer, a ratio of 3e22 here, keeps 4e-11; 1e20 times, 3e25, keeps 2e-7).
CONDITIONING_LIMIT = 1e22


def _log_scale_arrays(train: GearTrain, groups=None):
    """Per element group, ``log(k / m_e)`` of every deflection of every instance,
    ``(group, array (..., n, deflections))`` (leading axes: the cases of a study);
    ``nan`` where a deflection has no stiffness or moves no mass."""

    groups = element_groups(train) if groups is None else groups
    batch = np.broadcast_shapes(*(g.matrix(m).shape[:-3] for g in groups.values() for m in "MH"))
    log_m = np.full(batch + (len(train.dofs),), np.inf)  # log of each DOF's mass (inf: none)
    for grp in groups.values():
        if grp.kind.is_body:
            m = np.broadcast_to(
                np.diagonal(grp.matrix("M"), axis1=-2, axis2=-1), batch + grp.dofs.shape
            )
            live = grp.dofs >= 0
            with np.errstate(divide="ignore"):
                log_m[..., grp.dofs[live]] = np.log(m[..., live])
    out = []
    for grp in groups.values():
        H = grp.matrix("H")
        if grp.kind.is_body or H.shape[-1] == 0:
            continue
        _check_definite(grp, H)
        k = np.diagonal(H, axis1=-2, axis2=-1)  # (..., n, deflections)
        with np.errstate(divide="ignore", invalid="ignore"):
            # log(Cd^2 / m) per deflection and coordinate; -inf where Cd = 0 or no DOF
            held = np.where(grp.dofs >= 0, log_m[..., grp.dofs.clip(0)], np.inf)
            terms = 2 * np.log(np.abs(grp.matrix("Cd"))) - held[..., :, None, :]
            top = terms.max(axis=-1)
            shift = np.where(np.isfinite(top), top, 0.0)
            lse = top + np.log(np.exp(terms - shift[..., None]).sum(-1))
            scale = np.log(k) + lse
        out.append(
            (
                grp,
                np.broadcast_to(
                    np.where(np.isfinite(scale), scale, np.nan), batch + scale.shape[-2:]
                ),
            )
        )
    return out


def _check_definite(grp, H: np.ndarray) -> None:
    """An element's potential energy ``1/2 delta^T H delta`` must never be negative: a
    negative stiffness would pass for a rigid-body mode."""
    lam = np.linalg.eigvalsh(H) if H.shape[-1] > 1 else H[..., 0]
    scale = np.abs(H).max(axis=(-2, -1)) if H.size else 0.0
    low = (lam.min(axis=-1) < -1e-12 * scale).reshape(-1, lam.shape[-2])
    bad = np.flatnonzero(low.any(axis=0))
    if len(bad):
        i = int(bad[0])
        values = lam.reshape(-1, *lam.shape[-2:])[int(np.argmax(low[:, i])), i]
        raise TopologyError(
            f"{grp.kind.name} {grp.names[i]!r}: its stiffness d2V/d(delta)2 is not positive "
            f"semidefinite (eigenvalues {values.tolist()}): a component kind's potential "
            "energy must not be negative"
        )


def _label(grp, i: int, j: int) -> str:
    springs = list(grp.numeric.springs)
    extra = f" {springs[j]}" if len(springs) > 1 else ""
    return f"{grp.kind.name} {grp.names[i]!r}{extra}"


def check_conditioning(train: GearTrain, groups=None, cases: list[str] | None = None) -> None:
    """Warn when the stiffest and softest elements are so far apart, relative to the
    inertia they act on, that double precision cannot resolve the soft modes. With a
    study's batched ``groups``, the worst of its ``cases`` is named."""
    arrays = _log_scale_arrays(train, groups)
    if not arrays:
        return
    batch = arrays[0][1].shape[:-2]
    flat = np.concatenate([a.reshape(batch + (-1,)) for _, a in arrays], axis=-1)
    flat = flat.reshape(-1, flat.shape[-1])
    counted = np.count_nonzero(~np.isnan(flat), axis=-1)
    if counted.max() < 2:
        return
    with np.errstate(invalid="ignore"):
        spread = np.where(counted >= 2, np.nanmax(flat, -1) - np.nanmin(flat, -1), -np.inf)
    case = int(np.argmax(spread))
    row = flat[case]
    hi, lo = int(np.nanargmax(row)), int(np.nanargmin(row))
    log_ratio = row[hi] - row[lo]
    if log_ratio > np.log(CONDITIONING_LIMIT):
        starts = np.cumsum([0] + [int(np.prod(a.shape[-2:])) for _, a in arrays])

        def label(k: int) -> str:
            g = int(np.searchsorted(starts, k, side="right")) - 1
            grp, a = arrays[g]
            return _label(grp, *np.unravel_index(k - starts[g], a.shape[-2:]))

        ratio = np.exp(min(log_ratio, 700.0))
        where = f"train {train.name!r}"
        if cases is not None and len(cases) == len(flat):
            bad = int(np.count_nonzero(spread > np.log(CONDITIONING_LIMIT)))
            where = f"study of {where}, case {cases[case]!r} ({bad} of {len(cases)} cases)"
        warn(
            f"{where}: stiffness-to-inertia ratio of {label(hi)} over "
            f"{label(lo)} is {ratio:.1e} (> {CONDITIONING_LIMIT:.0e}): the softest modes "
            "lose digits in double precision even after refinement"
        )


provide("check_train", check_train)
