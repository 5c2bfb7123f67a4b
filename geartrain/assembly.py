"""From the graph to global, DOF-indexed matrices.

The graph is turned into *element groups*: all instances of one element type, with
their global DOF indices (``-1`` where a local coordinate is grounded) and their
parameters as arrays. Each group's matrices come from the lambdified element
(:func:`geartrain.derive.numeric`) in one vectorised call and are scattered into the
global arrays. Parameters may carry leading batch axes (variants of one topology), in
which case every global array carries them too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from .derive import numeric
from .errors import TopologyError

if TYPE_CHECKING:
    from .train import GearTrain

GROUNDED = -1


@dataclass
class ElementGroup:
    """Every instance of one element type in a train.

    Attributes
    ----------
    etype : str
        Element type name (a key of :data:`geartrain.elements.ELEMENT_TYPES`).
    names : list of str
        Component name of each instance (the gear for a bearing, the mesh name ...).
    dofs : ndarray of int, shape (n, n_coords)
        Global DOF index of each local coordinate, ``-1`` where grounded.
    params : dict of str to ndarray
        Each parameter, shape ``(..., n)`` (leading axes: batch of variants).
    """

    etype: str
    names: list[str]
    dofs: np.ndarray
    params: dict[str, np.ndarray] = field(default_factory=dict)

    def matrix(self, name: str) -> np.ndarray:
        """Element matrices ``name`` ("M", "K", ...), shape ``(..., n, rows, cols)``."""
        m = numeric(self.etype).matrix(name, self.params)
        return np.moveaxis(m, (0, 1), (-2, -1))

    def output(self, output: str, part: str) -> np.ndarray:
        """Output row ``part`` ("Cq", "D" ...) of ``output``, shape ``(..., n, cols)``."""
        m = numeric(self.etype).output(output, part, self.params)
        return np.moveaxis(m, (0, 1), (-2, -1))[..., 0, :]


def dof_index(train: GearTrain) -> dict[str, int]:
    """Map each DOF name (``"p.theta"``) to its global index."""
    return {d: i for i, d in enumerate(train.dofs)}


def _index(idx: dict[str, int], node: str, coord: str) -> int:
    return idx.get(f"{node}.{coord}", GROUNDED)


def element_groups(train: GearTrain) -> dict[str, ElementGroup]:
    """Group the train's elements by type, with DOF indices and parameter arrays.

    This is the one place that maps graph attributes to element parameters.
    """
    idx = dof_index(train)
    g = train.graph
    rows: dict[str, list] = {k: [] for k in ("gear_body", "inertia", "bearing", "mesh", "shaft")}

    for n in train.bodies:
        d = g.nodes[n]
        if d["kind"] == "gear":
            xyz = [_index(idx, n, c) for c in ("x", "y", "theta")]
            rows["gear_body"].append((n, xyz, {"m": d["mass"], "J": d["inertia"]}))
            b = d["bearing"]
            if isinstance(b, dict):
                p = {"kx": b["kx"], "ky": b["ky"], "cx": b.get("cx", 0.0), "cy": b.get("cy", 0.0)}
                rows["bearing"].append((n, xyz[:2], p))
        else:
            rows["inertia"].append((n, [_index(idx, n, "theta")], {"J": d["inertia"]}))

    for a, b, d in train.iter_meshes():
        dofs = [_index(idx, n, c) for n in (a, b) for c in ("x", "y", "theta")]
        p = {
            "k": d["stiffness"],
            "c": d["damping"],
            "r_a": g.nodes[a]["base_radius"],
            "r_b": g.nodes[b]["base_radius"],
            "psi": math.radians(d["angle"]),
            "l_a": d["arm_driver"],
            "l_b": d["arm_driven"],
        }
        rows["mesh"].append((d["name"], dofs, p))

    for a, b, d in train.iter_shafts():
        dofs = [_index(idx, a, "theta"), _index(idx, b, "theta")]
        rows["shaft"].append((d["name"], dofs, {"k": d["stiffness"], "c": d["damping"]}))

    groups = {}
    for etype, items in rows.items():
        if not items:
            continue
        names = [it[0] for it in items]
        dofs = np.array([it[1] for it in items], dtype=np.intp)
        params = {k: np.array([it[2][k] for it in items], dtype=float) for k in items[0][2]}
        groups[etype] = ElementGroup(etype, names, dofs, params)
    return groups


def parameter_slots(train: GearTrain, component: str, field: str) -> list[tuple[str, int, str]]:
    """Where a train field lives among the element-group parameters.

    The inverse of :func:`element_groups`: ``[(element type, instance index, parameter)]``
    for ``(component, field)`` (a gear's ``base_radius`` sits in every mesh it belongs
    to; a mesh ``angle`` is stored as ``psi`` in radians). Mesh ``ste`` and ``friction``
    are excitation, not element parameters, and return ``[]``. ``test_assembly`` checks
    every slot against a rebuilt train.
    """
    g = train.graph
    if component in g and component != "ground":
        kind = g.nodes[component]["kind"]
        table = {
            ("gear", "mass"): [("gear_body", component, "m")],
            ("gear", "inertia"): [("gear_body", component, "J")],
            ("inertia", "inertia"): [("inertia", component, "J")],
        }
        for k in ("kx", "ky", "cx", "cy"):
            table[("gear", f"bearing.{k}")] = [("bearing", component, k)]
        slots = table.get((kind, field))
        if (kind, field) == ("gear", "base_radius"):
            slots = [
                ("mesh", d["name"], "r_a" if a == component else "r_b")
                for a, b, d in train.iter_meshes()
                if component in (a, b)
            ]
    else:
        _, _, d = train.edge(component)
        kind = d["kind"]
        table = {
            ("mesh", "stiffness"): "k",
            ("mesh", "damping"): "c",
            ("mesh", "angle"): "psi",
            ("mesh", "arm_driver"): "l_a",
            ("mesh", "arm_driven"): "l_b",
            ("shaft", "stiffness"): "k",
            ("shaft", "damping"): "c",
        }
        if (kind, field) in (("mesh", "ste"), ("mesh", "friction")):
            return []
        slots = [(kind, component, table[(kind, field)])] if (kind, field) in table else None
    if slots is None:
        raise TopologyError(f"{kind} {component!r} has no field {field!r} that a study can vary")
    groups = element_groups(train)
    for etype, name, _ in slots:
        if etype not in groups or name not in groups[etype].names:
            raise TopologyError(f"{kind} {component!r} has no {etype} whose {field} could vary")
    return [(etype, groups[etype].names.index(name), param) for etype, name, param in slots]


def scatter_matrix(groups, name: str, n_dof: int) -> np.ndarray:
    """Sum element matrices ``name`` of every group into a dense ``(..., N, N)`` array.

    The scatter is one sparse product (entries x destinations), so a batch of variants
    costs one pass however many cases it holds.
    """
    from scipy.sparse import csr_matrix

    flats, vals = [], []
    for grp in groups.values():
        v = grp.matrix(name)  # (..., n, r, c)
        if v.shape[-1] == 0:
            continue
        r = np.broadcast_to(grp.dofs[:, :, None], v.shape[-3:])
        c = np.broadcast_to(grp.dofs[:, None, :], v.shape[-3:])
        keep = (r >= 0) & (c >= 0)
        flats.append(r[keep] * n_dof + c[keep])
        vals.append(v[..., keep])
    batch = np.broadcast_shapes(*(v.shape[:-1] for v in vals)) if vals else ()
    if not vals:
        return np.zeros(batch + (n_dof, n_dof))
    flat = np.concatenate(flats)
    values = np.concatenate([np.broadcast_to(v, batch + v.shape[-1:]) for v in vals], axis=-1)
    S = csr_matrix(
        (np.ones(len(flat)), (flat, np.arange(len(flat)))), shape=(n_dof * n_dof, len(flat))
    )
    out = S @ values.reshape(-1, len(flat)).T  # (N*N, cases)
    return np.ascontiguousarray(out.T).reshape(batch + (n_dof, n_dof))


def scatter_rows(grp: ElementGroup, rows: np.ndarray, n_dof: int) -> np.ndarray:
    """Per-instance rows ``(..., n, n_coords)`` to global rows ``(..., n, N)``."""
    out = np.zeros(rows.shape[:-1] + (n_dof,))
    n = grp.dofs.shape[0]
    for j in range(grp.dofs.shape[1]):
        col = grp.dofs[:, j]
        keep = col >= 0
        out[..., np.arange(n)[keep], col[keep]] += rows[..., keep, j]
    return out


@dataclass
class System:
    """Numeric global model of a train.

    Attributes
    ----------
    dofs : list of str
        DOF names; index ``i`` of every array is ``dofs[i]``.
    M, K, C : ndarray, shape (..., N, N)
        Mass, stiffness and element damping matrices (``C`` holds only damping that
        elements carry; modal and Rayleigh damping are added by the analysis).
    groups : dict of str to ElementGroup
        The element groups, for load vectors and output recovery.
    """

    dofs: list[str]
    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    groups: dict[str, ElementGroup]

    @property
    def n_dof(self) -> int:
        return len(self.dofs)


def assemble(train: GearTrain, groups: dict[str, ElementGroup] | None = None) -> System:
    """Assemble the global M, K and element-damping C of ``train``.

    The train is validated first. ``groups`` may be passed to assemble modified
    (e.g. batched) parameters of the same topology.
    """
    train.validate()
    groups = element_groups(train) if groups is None else groups
    n = len(train.dofs)
    return System(
        dofs=train.dofs,
        M=scatter_matrix(groups, "M", n),
        K=scatter_matrix(groups, "K", n),
        C=scatter_matrix(groups, "C", n),
        groups=groups,
    )
