"""From the graph to global, DOF-indexed matrices.

The graph is turned into *element groups*: all instances of one component kind, with
their global DOF indices (``-1`` where a local coordinate is grounded or fixed), their
fields as arrays, and their energy parameters from the kind's one forward map
(:attr:`Kind.params`). Each group's matrices come from the derived kind
(:func:`geartrain.numeric.derive.numeric`) in one vectorised call and are scattered into the
global arrays.

A study varies fields through the same map: ``overrides`` give some fields an array
over a leading case axis, and every parameter, matrix and global array then carries
that axis too (variants of one topology).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from geartrain.components import KINDS, RIGID, Kind, in_dimension
from geartrain.errors import ParameterError
from geartrain.model.services import provide
from geartrain.numeric.constraints import reduction
from geartrain.numeric.derive import numeric
from geartrain.quantities.memory import require

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain

GROUNDED = -1


@dataclass
class ElementGroup:
    """Every instance of one component kind in a train.

    Attributes
    ----------
    kind : Kind
    names : list of str
        Component name of each instance (the body, the mesh, the bearing ...).
    ends : list of tuple of str
        Bodies at each instance's ends (``(name,)`` for a body kind).
    dofs : ndarray of int, shape (n, n_coords)
        Global DOF index of each local coordinate, ``-1`` where grounded or fixed.
    fields : dict of str to ndarray
        Each field of the kind, shape ``(..., n)`` (leading axes: a batch of variants).
    params : dict of str to ndarray
        Each energy parameter, shape ``(..., n)``.
    """

    kind: Kind
    names: list[str]
    ends: list[tuple[str, ...]]
    dofs: np.ndarray
    fields: dict[str, np.ndarray] = field(default_factory=dict)
    params: dict[str, np.ndarray] = field(default_factory=dict)
    # evaluated matrices, by name: a group's parameters do not change once built
    _evaluated: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def numeric(self):
        return numeric(self.kind)

    def _all(self) -> dict[str, np.ndarray]:
        if not self._evaluated:
            for name, m in self.numeric.evaluate(self.params).items():
                # (rows, cols, ..., n) -> (..., n, rows, cols)
                self._evaluated[name] = m.transpose(tuple(range(2, m.ndim)) + (0, 1))
        return self._evaluated

    def pairs(self) -> tuple[np.ndarray, np.ndarray]:
        """Flat (local, global) positions of the element matrices' live entries: the
        ``(instance, row, col)`` index into ``(n, r, c)`` and the global ``row * N + col``
        (``N`` recovered by the caller), for entries whose DOFs are both live."""
        if "_pairs" not in self._evaluated:
            d = self.dofs
            keep = (d[:, :, None] >= 0) & (d[:, None, :] >= 0)
            e, i, j = np.nonzero(keep)
            self._evaluated["_pairs"] = ((e, i, j), (d[e, i], d[e, j]))
        return self._evaluated["_pairs"]

    def matrix(self, name: str) -> np.ndarray:
        """Element matrices ``name`` ("M", "K", ...), shape ``(..., n, rows, cols)``."""
        return self._all()[name]

    def outputs(self, part: str) -> np.ndarray:
        """Rows ``part`` ("Cq", "D" ...) of every output of the kind, stacked in
        ``numeric.outputs`` order: shape ``(..., n, n_outputs, cols)``."""
        return self._all()[f"o_{part}"]

    def input_defaults(self) -> np.ndarray:
        """Default amplitude of each input of each instance, ``(..., n, n_inputs)``:
        the field the kind names for it (0 where it names none)."""
        n = len(self.names)
        cols = []
        for fname in self.kind.inputs.values():
            cols.append(self.fields[fname] if fname else np.zeros(n))
        if not cols:
            return np.zeros((n, 0))
        batch = np.broadcast_shapes(*(np.shape(c)[:-1] for c in cols))
        return np.stack([np.broadcast_to(c, batch + (n,)) for c in cols], axis=-1)


def dof_index(train: GearTrain) -> dict[str, int]:
    """Map each DOF name (``"p.theta"``) to its global index."""
    return {d: i for i, d in enumerate(train.dofs)}


def _column(values: list[float], names: list[str], fname: str, overrides: dict) -> np.ndarray:
    """One field over the instances ``names``; overridden entries carry a case axis."""
    col = np.array(values, dtype=float)
    hits = [(i, overrides[(n, fname)]) for i, n in enumerate(names) if (n, fname) in overrides]
    if not hits:
        return col
    cases = np.broadcast_shapes(*(np.shape(v) for _, v in hits))
    out = np.repeat(col[None], int(np.prod(cases, dtype=int)), axis=0).reshape(cases + col.shape)
    for i, v in hits:
        out[..., i] = v
    return out


class Groups(dict):
    """The element groups of a train, by kind name, with its rigid elements apart.

    Attributes
    ----------
    rigid : dict of str to ElementGroup
        Per kind, the instances that are rigid (a field ``"rigid"``,
        :attr:`~geartrain.components.Field.rigid`), with that field set to 1 so that
        their deflection rows ``Cd`` can be evaluated: they carry no energy, and hold
        their deflections at zero (:mod:`geartrain.numeric.constraints`).
    """

    rigid: dict


def element_groups(train: GearTrain, overrides: dict | None = None) -> Groups:
    """Group the train's components by kind, with DOF indices, fields and parameters.

    Parameters
    ----------
    train : GearTrain
    overrides : dict, optional
        ``{(name, field): array}`` replacing fields by values along leading case axes;
        bodies are keyed by body name, elements by element name (see
        :meth:`GearTrain.resolve`, whose ``("body" | "element", name, field)`` triples
        the keys are made from, less the first entry).

    Returns
    -------
    Groups
        One group per kind present, in registry order; rigid elements in
        ``groups.rigid``.
    """
    if train.stale:  # a declared drive's pending placements, made on a snapshot
        train = train.snapshot()
    store = train.cache if not overrides else None
    if store is not None and "groups" in store:
        return store["groups"]
    groups = _element_groups(train, overrides)
    if store is not None:
        store["groups"] = groups
    return groups


def _element_groups(train: GearTrain, overrides: dict | None) -> Groups:
    idx = dof_index(train)
    body_over = {k[1:]: v for k, v in (overrides or {}).items() if k[0] == "body"}
    elem_over = {k[1:]: v for k, v in (overrides or {}).items() if k[0] == "element"}
    groups, groups.rigid = Groups(), {}
    inventory = train.inventory()  # the train read once
    bodies = {n: a for k in KINDS.values() if k.is_body for n, _, a in inventory.get(k.name, [])}
    for kind in KINDS.values():
        kind = in_dimension(kind, train.dimension)  # (a planar train: the kind itself)
        every = inventory.get(kind.name, [])
        rigid = [(n, e, _unit_rigid(kind, a)) for n, e, a in every if kind.is_rigid(a)]
        compliant = [it for it in every if not kind.is_rigid(it[2])]
        # a partly rigid instance (a pin with kr = "rigid", kt a number) is in both: its
        # springs, the rigid stiffness 0, carry the other directions' energy
        compliant += [
            (n, e, {k: (0.0 if v == RIGID else v) for k, v in a.items()})
            for n, e, a in every
            if kind.rigid_fields(a)
        ]
        for items, out in ((compliant, groups), (rigid, groups.rigid)):
            if items:
                out[kind.name] = _group(bodies, kind, items, idx, body_over, elem_over)
    return groups


def _unit_rigid(kind: Kind, attrs: dict) -> dict:
    """A rigid instance's fields with its ``"rigid"`` values as 1 (no energy is taken
    from them: only the deflection rows). A partly rigid one's other rigid-capable
    stiffnesses are 0: its constraint rows are then those whose spring is 1
    (:func:`geartrain.numeric.constraints.constraint_rows`)."""
    partly = kind.rigid_fields(attrs) is not None
    capable = {f.name for f in kind.fields if f.rigid}
    return {
        k: (1.0 if v == RIGID else 0.0 if partly and k in capable else v) for k, v in attrs.items()
    }


def _group(bodies, kind: Kind, items, idx, body_over, elem_over) -> ElementGroup:
    """The group of ``items`` ``(name, ends, attrs)`` of one kind; ``bodies`` maps each
    body to its attributes."""
    names = [it[0] for it in items]
    own = body_over if kind.is_body else elem_over
    fields = {f: _column([it[2][f] for it in items], names, f, own) for f in kind.field_names}
    if kind.is_body:
        dofs = [[idx.get(f"{n}.{c}", GROUNDED) for c in kind.coords] for n in names]
    else:
        dofs = [
            [idx.get(f"{b}.{c}", GROUNDED) for b, cs in zip(ends, kind.coords) for c in cs]
            for _, ends, _ in items
        ]
    params = {}
    for pname, p in kind.params.items():
        if p.end is None:
            col = fields[p.field]
        else:
            ends = [it[1][p.end] for it in items]
            col = _column([bodies[b][p.field] for b in ends], ends, p.field, body_over)
        params[pname] = col * p.scale if p.scale != 1.0 else col
    return ElementGroup(
        kind,
        names,
        [it[1] for it in items],
        np.array(dofs, dtype=np.intp).reshape(len(items), -1),
        fields,
        params,
    )


def scatter_matrix(groups, name: str, n_dof: int) -> np.ndarray:
    """Sum element matrices ``name`` of every group into a dense ``(..., N, N)`` array.

    The scatter is one sparse product (entries x destinations), so a batch of variants
    costs one pass however many cases it holds; a single train's is one weighted count.
    """
    flats, vals = [], []
    for grp in groups.values():
        v = grp.matrix(name)  # (..., n, r, c)
        if v.shape[-1] == 0:
            continue
        local, (rows, cols) = grp.pairs()
        flats.append(rows * n_dof + cols)
        vals.append(v[(...,) + local])
    batch = np.broadcast_shapes(*(v.shape[:-1] for v in vals)) if vals else ()
    if not vals or not any(np.any(v) for v in vals):
        # nothing to scatter (no element carries damping): a read-only zero view, no
        # N x N memory
        return np.broadcast_to(np.zeros((1, 1)), batch + (n_dof, n_dof))
    flat = np.concatenate(flats)
    values = np.concatenate(
        [v if v.shape[:-1] == batch else np.broadcast_to(v, batch + v.shape[-1:]) for v in vals],
        axis=-1,
    )
    if not batch:  # one train: a weighted count is the whole scatter
        return np.bincount(flat, weights=values, minlength=n_dof * n_dof).reshape(n_dof, n_dof)
    # imported here, not at the top: a single train never gets this far, and
    # scipy.sparse costs a new process tens of milliseconds it would not use
    from scipy.sparse import csr_matrix

    S = csr_matrix(
        (np.ones(len(flat)), (flat, np.arange(len(flat)))), shape=(n_dof * n_dof, len(flat))
    )
    out = S @ values.reshape(-1, len(flat)).T  # (N*N, cases)
    return np.ascontiguousarray(out.T).reshape(batch + (n_dof, n_dof))


@dataclass
class System:
    """Numeric global model of a train.

    Attributes
    ----------
    dofs : list of str
        DOF names; index ``i`` of every array is ``dofs[i]``.
    M, K, C : ndarray, shape (..., N, N)
        Mass, stiffness and element damping matrices (``C`` holds only the damping
        that elements carry; modal and Rayleigh damping are added by the analysis).
    groups : dict of str to ElementGroup
        The element groups, for load vectors and output recovery.
    name : str
        The train's name, for messages.
    reduction : Reduction or None
        The exact reduction by rigid connections and massless DOFs
        (:mod:`geartrain.numeric.constraints`); None when the train has neither.
    train : GearTrain or None
        The frozen snapshot of the train it was assembled from
        (:meth:`GearTrain.snapshot`): what every analysis of this system reads for
        names, units and topology, so that none asks the user's train again.
    """

    dofs: list[str]
    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    groups: dict[str, ElementGroup]
    name: str = ""
    reduction: Any = None
    train: Any = None

    @property
    def units(self) -> str:
        """The unit system of the train's numbers."""
        return self.train.units if self.train is not None else ""

    @property
    def n_dof(self) -> int:
        """The number of DOFs, ``len(dofs)``."""
        return len(self.dofs)


#: Bytes per entry of an N x N matrix that assembly plus modal analysis, or a forced
#: response, hold at their peak (M, K, the block being solved, the mode shapes, with
#: LAPACK's work space), and a fixed part beside them (python benchmarks/bench_scale.py:
#: chains of 3,002, 6,002 and 9,002 DOF peak at 0.49, 1.52 and 3.31 GB beyond the
#: interpreter, modes and FRF alike: a forced response keeps its channels sparse).
DENSE_BYTES_PER_ENTRY = 48
DENSE_BYTES_FIXED = 64 * 2**20


def require_dense(n: int, cases: int = 1, per_entry: float = DENSE_BYTES_PER_ENTRY) -> None:
    """Refuse, before allocating, dense work of ``per_entry`` bytes per entry of ``cases``
    N x N matrices that would not fit (:func:`geartrain.quantities.memory.require`).

    Parameters
    ----------
    n : int
        DOFs.
    cases : int
        Variants solved together.
    per_entry : float
        Peak bytes per matrix entry of the analysis asked for.

    Returns
    -------
    None
    """
    require(
        per_entry * float(n) ** 2 * cases + DENSE_BYTES_FIXED,
        f"the dense matrices of {n} DOFs" + (f" for {cases} cases" if cases > 1 else ""),
        "model fewer DOFs (a rigid bearing removes a gear's x and y), or run a study in "
        "smaller chunks (Study.run(chunk=...))",
    )


def _batch(groups: dict) -> tuple[int, ...]:
    shapes = [np.shape(v)[:-1] for g in groups.values() for v in g.params.values()]
    return np.broadcast_shapes(*shapes) if shapes else ()


def assemble(
    train: GearTrain, groups: dict[str, ElementGroup] | None = None, *, validate: bool = True
) -> System:
    """Assemble the global M, K and element-damping C of ``train``.

    The train is validated first, unless the caller has (``validate=False``).
    ``groups`` may be passed to assemble modified (e.g. batched) parameters of the same
    topology. The system keeps a frozen snapshot of the train (:attr:`System.train`).

    Parameters
    ----------
    train : GearTrain
    groups : Groups, optional
        Its element groups (default: built here).
    validate : bool
        Run the whole-train checks first.

    Returns
    -------
    System
    """
    train = train.snapshot()
    store = train.cache if groups is None and validate else None
    if store is not None and "system" in store:
        return store["system"]  # validated, grouped and assembled once per snapshot
    groups = element_groups(train) if groups is None else groups
    if validate:
        train.validate(groups)

    n = len(train.dofs)
    require_dense(n, int(np.prod(_batch(groups), dtype=np.int64)))
    M, K = scatter_matrix(groups, "M", n), scatter_matrix(groups, "K", n)
    system = System(
        dofs=train.dofs,
        M=M,
        K=K,
        C=scatter_matrix(groups, "C", n),
        groups=groups,
        name=train.name,
        reduction=reduction(train, train.dofs, M, K, getattr(groups, "rigid", {})),
        train=train,
    )
    if store is not None:
        for a in (system.M, system.K, system.C):
            a.flags.writeable = False  # shared by every analysis of this snapshot
        store["system"] = system
    return system


def frozen(train):
    """The frozen snapshot an analysis reads: of a train (:meth:`GearTrain.snapshot`),
    or the one a prepared :class:`System` keeps. Every analysis starts here, so that it
    reads the train once and every later grouping and assembly of the snapshot is the
    one done first (cached on it).

    Parameters
    ----------
    train : GearTrain or System

    Returns
    -------
    GearTrain
        Frozen.

    Raises
    ------
    ParameterError
        ``train`` is neither.
    """
    if isinstance(train, System):
        return train.train
    if not hasattr(train, "snapshot"):
        raise ParameterError(f"train must be a GearTrain, got {type(train).__name__} {train!r}")
    return train.snapshot()


def prepare(train) -> System:
    """The prepared system every analysis takes: the train read once, in one forward
    pass (a frozen snapshot, its element groups, the whole-train checks, the assembly
    and the exact reduction).

    Parameters
    ----------
    train : GearTrain or System
        A train, or a system already prepared (returned as it is).

    Returns
    -------
    System
        With :attr:`System.train` the snapshot it was made from.

    Raises
    ------
    ParameterError
        ``train`` is neither.
    """
    if isinstance(train, System):
        return train
    return assemble(frozen(train))


provide("assemble", assemble)
