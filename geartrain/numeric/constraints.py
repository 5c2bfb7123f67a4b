"""Rigid connections and massless bodies: an exact reduction ``q = T q_r``.

A rigid element (a mesh or shaft whose stiffness is ``"rigid"``) holds its
deflections at zero: its deflection rows ``Cd`` (the same rows a compliant one is
strained by) are linear constraints ``C q = 0`` on the physical DOFs. They are
eliminated exactly, with no penalty stiffness:

1. **Constraints.** A set of *dependent* DOFs, one per independent constraint, is
   chosen by a column-pivoted QR of the row-equilibrated ``C`` in which massless DOFs
   are preferred (so that a massless pinion between two rigid meshes is eliminated
   whole). The others are kept, and ``q_d = -C_d^+ C_k q_k``: ``q = T1 q_k``, each kept
   coordinate being one physical DOF, so names and labels keep their meaning.
   Redundant constraints (a closed loop of consistent ratios) drop out by rank; a
   loop whose ratios multiply to anything but 1 cannot turn and is refused.
2. **Massless DOFs.** Kept coordinates with no mass (``inertia = 0`` not eliminated by
   a constraint) carry no inertia force: they follow the others statically. With
   ``K1 = T1^T K T1`` split into massive ``m`` and massless ``s`` parts,
   ``q_s = -K_ss^-1 K_sm q_m + K_ss^-1 f_s`` (static condensation; exact for an
   undamped massless DOF). Then ``T = T1 T2`` with ``T2 = [I; -K_ss^-1 K_sm]``, and the
   static flexibility of the loads on them, ``R = T1_s K_ss^-1 T1_s^T``, is added to
   every response (:mod:`geartrain.analysis.harmonic`).

The dynamic problem is ``T^T M T``, ``T^T K T``; mode shapes are reported on the
physical DOFs (``T phi_r``), so rigid and massless bodies appear in them and in every
output.
"""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx
import numpy as np

from geartrain.components import GROUND
from geartrain.components import kind as kind_of
from geartrain.errors import TopologyError
from geartrain.numeric.matrices import scatter_columns

#: Constraint entries below this fraction of their row's largest are rounding.
ENTRY_TOL = 1e-13
#: Pivots below this fraction of the largest are dependent constraints.
RANK_TOL = 1e-10
#: Weight that makes the pivoting prefer a massless DOF as the one eliminated.
MASSLESS_PREFERENCE = 1e3


@dataclass
class Reduction:
    """The exact reduction of a train with rigid connections or massless DOFs.

    Attributes
    ----------
    kept : ndarray of int
        Physical DOFs kept by the constraints (the coordinates of ``T1``).
    dynamic : ndarray of int
        Physical DOFs that are the coordinates of ``T`` (kept and massive).
    T1 : ndarray, shape (..., N, n1)
        Constraint map: every motion the rigid elements allow is ``T1 q_k``.
    T : ndarray, shape (..., N, n)
        Dynamic map, ``T1 T2`` (massless DOFs condensed).
    residual : ndarray, shape (..., N, N) or None
        Static flexibility of the condensed massless DOFs, ``T1_s K_ss^-1 T1_s^T``.
    condensed : ndarray of int
        Physical DOFs that are massless and condensed statically.
    constraints : list of str
        ``"kind 'name'"`` of each rigid element.
    """

    kept: np.ndarray
    dynamic: np.ndarray
    T1: np.ndarray
    T: np.ndarray
    residual: np.ndarray | None
    constraints: list[str]
    condensed: np.ndarray


def constraint_rows(rigid: dict, n: int) -> tuple[np.ndarray, list[str]]:
    """The rows ``C`` (``(..., n_c, N)``) of every rigid element's deflections, and the
    element each row belongs to (``"mesh 'p-g'"``)."""
    rows, owners = [], []
    for grp in rigid.values():
        Cd = grp.matrix("Cd")  # (..., n_e, n_d, n_coords)
        n_e, n_d = Cd.shape[-3], Cd.shape[-2]
        held = _held(grp)
        if held is not None:  # a partly rigid kind: zero the rows its springs keep
            Cd = Cd * held[:, :, None]
        cols = scatter_columns(grp, np.swapaxes(Cd, -1, -2), n)  # (..., N, n_d * n_e)
        rows.append(np.swapaxes(cols, -1, -2))
        owners += [f"{grp.kind.name} {grp.names[e]!r}" for _ in range(n_d) for e in range(n_e)]
    if not rows:
        return np.zeros((0, n)), []
    batch = np.broadcast_shapes(*(r.shape[:-2] for r in rows))
    return np.concatenate([np.broadcast_to(r, batch + r.shape[-2:]) for r in rows], -2), owners


def _held(grp) -> np.ndarray | None:
    """``(n_e, n_d)`` mask of the deflections each instance of a partly rigid kind
    (:attr:`~geartrain.components.Kind.partly_rigid`) holds, or None (every kind that
    is rigid in all its deflections). The rigid group carries a rigid stiffness as 1
    and the rest of the kind's rigid-capable ones as 0
    (:func:`geartrain.numeric.assembly._unit_rigid`): an instance with all of them 1
    holds every deflection; one with some 0 only those whose spring is a 1."""
    if not grp.kind.partly_rigid:
        return None
    capable = [f.name for f in grp.kind.fields if f.rigid]
    field_of = {p: v.field for p, v in grp.kind.params.items() if v.end is None}
    unit = {c: np.asarray(grp.fields[c]).reshape(-1, len(grp.names))[0] == 1.0 for c in capable}
    full = np.logical_and.reduce([unit[c] for c in capable])
    mask = np.ones((len(grp.names), len(grp.numeric.springs)))
    for j, (k, _) in enumerate(grp.numeric.springs.values()):
        f = field_of.get(k)
        mask[:, j] = np.where(full, 1.0, unit[f] if f in unit else False)
    return mask


def _clean(a: np.ndarray) -> np.ndarray:
    """Entries that are rounding (``cos 90°``) set to exact zeros, which keep the
    block structure of the reduced matrices."""
    top = np.abs(a).max(axis=-1, keepdims=True)
    return np.where(np.abs(a) > ENTRY_TOL * top, a, 0.0)


def _check_loops(train, rigid: dict, C: np.ndarray, owners: list[str], dofs: list[str]) -> None:
    """A closed loop of rigid elements turns only if its speed ratios multiply to 1."""
    graph = nx.MultiGraph()
    for grp in rigid.values():
        for name, ends in zip(grp.names, grp.ends):
            if GROUND not in ends:
                graph.add_edge(ends[0], ends[1], key=name, kind=grp.kind.name)
    col = {d: i for i, d in enumerate(dofs)}
    row_of = {o: i for i, o in enumerate(owners)}
    cases = C.reshape((-1,) + C.shape[-2:])
    for c, c0 in enumerate(cases):  # a study may change a ratio case by case
        _check_cycles(train, graph, c0, col, row_of, f" (case {c + 1})" if len(cases) > 1 else "")


def _check_cycles(train, graph, c0, col, row_of, case: str) -> None:
    for cycle in nx.cycle_basis(nx.Graph(graph)):
        product, names = 1.0, []
        for a, b in zip(cycle, cycle[1:] + cycle[:1]):
            key, d = next(iter(graph.get_edge_data(a, b).items()))
            ia, ib = col.get(f"{a}.theta"), col.get(f"{b}.theta")
            if ia is None or ib is None:
                break  # a held rotation in the loop: nothing turns
            r = c0[row_of[f"{d['kind']} {key!r}"]]
            if r[ib] == 0 or r[ia] == 0:
                break
            product *= -r[ia] / r[ib]  # omega_b / omega_a of this element
            names.append(f"{d['kind']} {key!r}")
        else:
            if abs(product - 1.0) > 1e-9:
                raise TopologyError(
                    f"train {train.name!r}{case}: a loop of rigid connections "
                    f"({', '.join(names)}) has speed ratios that multiply to {product:.6g}, "
                    "not 1: it cannot turn; make one of them compliant or correct its radii"
                )


def _dependent(C: np.ndarray, massless: np.ndarray) -> np.ndarray:
    """Indices of the DOFs the constraints ``C`` (one case) eliminate."""
    from scipy.linalg import qr

    top = np.abs(C).max(axis=-1, keepdims=True)
    A = C / np.where(top > 0, top, 1.0)
    w = np.where(massless, MASSLESS_PREFERENCE, 1.0)
    _, R, piv = qr(A * w, pivoting=True, mode="economic")
    d = np.abs(np.diagonal(R))
    rank = int(np.count_nonzero(d > RANK_TOL * d[0])) if len(d) and d[0] > 0 else 0
    return np.sort(piv[:rank])


def _constraint_map(C: np.ndarray, dep: np.ndarray, kept: np.ndarray) -> np.ndarray:
    """``T1`` of one case: identity on the kept DOFs, ``-C_d^+ C_k`` on the dependent."""
    n = C.shape[-1]
    T1 = np.zeros((n, len(kept)))
    T1[kept, np.arange(len(kept))] = 1.0
    X, *_ = np.linalg.lstsq(C[:, dep], -C[:, kept], rcond=None)
    T1[dep] = X
    return _clean(T1)


def _condense(K1: np.ndarray, s: np.ndarray, m: np.ndarray, name_of) -> tuple:
    """``(T2, K_ss^-1)`` of one case, or a TopologyError naming a massless DOF that no
    stiffness holds."""
    Kss = K1[np.ix_(s, s)]
    w, V = np.linalg.eigh(Kss)
    # singular against its own scale: a massless hub on soft couplings in a train of
    # stiff meshes is held, however soft
    top = max(float(np.abs(Kss).max()), np.finfo(float).tiny)
    if w[0] <= 1e-12 * top:
        i = int(np.argmax(np.abs(V[:, 0])))
        raise TopologyError(
            f"{name_of(s[i])} has no mass and nothing holds it: give it inertia, or a "
            "stiffness or rigid connection that carries it"
        )
    inv = (V / w) @ V.T
    T2 = np.zeros((K1.shape[-1], len(m)))
    T2[m, np.arange(len(m))] = 1.0
    T2[s] = -inv @ K1[np.ix_(s, m)]
    return T2, inv


def reduction(train, dofs: list[str], M: np.ndarray, K: np.ndarray, rigid: dict):
    """The :class:`Reduction` of a system, or None when it has neither rigid elements
    nor massless DOFs (the usual case: nothing changes).

    Parameters
    ----------
    train : GearTrain
        For messages.
    dofs : list of str
    M, K : ndarray, shape (..., N, N)
        Physical mass and stiffness (the rigid elements carry none).
    rigid : dict
        The rigid element groups (:attr:`geartrain.numeric.assembly.Groups.rigid`).

    Returns
    -------
    Reduction or None
    """
    n = len(dofs)
    mass = np.diagonal(M, axis1=-2, axis2=-1).reshape(-1, n)
    massless = (mass == 0).all(axis=0)
    if not rigid and not massless.any():
        return None

    def name_of(i: int) -> str:
        node = dofs[kept[i]].rpartition(".")[0]
        d = train.body(node)
        zero = [f"{f} 0" for f in kind_of(d["kind"]).field_names if d[f] == 0]
        return (
            f"train {train.name!r}: DOF {dofs[kept[i]]!r} of {d['kind']} {node!r} "
            f"({', '.join(zero)})"
        )

    C, owners = constraint_rows(rigid, n)
    C = _clean(C)
    cases = C.reshape((int(np.prod(C.shape[:-2], dtype=int)),) + C.shape[-2:])
    if len(owners):
        _check_loops(train, rigid, C, owners, dofs)
        dep = _dependent(cases[0], massless)
    else:
        dep = np.zeros(0, dtype=np.intp)
    kept = np.setdiff1d(np.arange(n), dep)
    if not len(kept):
        raise TopologyError(
            f"train {train.name!r}: the rigid connections ({', '.join(sorted(set(owners)))}) "
            "hold every DOF: nothing can move"
        )
    batch = np.broadcast_shapes(C.shape[:-2], M.shape[:-2], K.shape[:-2])
    flat = int(np.prod(batch, dtype=int))
    Cb = np.broadcast_to(C, batch + C.shape[-2:]).reshape((flat,) + C.shape[-2:])
    T1 = np.stack([_constraint_map(c, dep, kept) for c in Cb]) if len(dep) else None
    if T1 is not None:  # every case's constraints hold on the coordinates of the first's
        bad = np.abs(Cb @ T1).max(axis=(-2, -1)) > 1e-9 * np.abs(Cb).max(axis=(-2, -1))
        if np.any(bad):
            raise TopologyError(
                f"train {train.name!r}: case {int(np.argmax(bad)) + 1} changes which motions "
                "the rigid connections allow; vary it in a train of its own"
            )
    if T1 is None:
        T1 = np.broadcast_to(np.eye(n)[:, kept], (flat, n, len(kept)))
    Mb = np.broadcast_to(M, batch + (n, n)).reshape(flat, n, n)
    Kb = np.broadcast_to(K, batch + (n, n)).reshape(flat, n, n)
    M1 = np.swapaxes(T1, -1, -2) @ Mb @ T1
    s = np.flatnonzero((np.diagonal(M1, axis1=-2, axis2=-1) == 0).all(axis=0))
    m = np.setdiff1d(np.arange(len(kept)), s)
    if len(m) == 0:
        raise TopologyError(f"train {train.name!r}: no DOF has mass or inertia")
    if len(s):
        K1 = np.swapaxes(T1, -1, -2) @ Kb @ T1
        parts = [_condense(k1, s, m, name_of) for k1 in K1]
        T = T1 @ np.stack([p[0] for p in parts])
        T1s = T1[..., s]
        residual = T1s @ np.stack([p[1] for p in parts]) @ np.swapaxes(T1s, -1, -2)
        residual = residual.reshape(batch + (n, n))
    else:
        T, residual = T1, None
    return Reduction(
        kept=kept,
        dynamic=kept[m],
        T1=np.ascontiguousarray(T1).reshape(batch + T1.shape[-2:]),
        T=_clean(np.ascontiguousarray(T)).reshape(batch + T.shape[-2:]),
        residual=residual,
        constraints=sorted(set(owners)),
        condensed=kept[s],
    )
