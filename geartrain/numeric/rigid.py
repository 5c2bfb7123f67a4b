"""How many rigid-body modes a train has, from its elements' deflections alone.

A motion ``q`` is a rigid-body mode exactly when it strains no element: every row of
every element's deflection matrix ``H^{1/2} Cd`` gives zero. The count is therefore
the nullity of the stacked deflection rows ``D``, which hold only geometry (radii,
angle cosines, ``±1``), never a stiffness or a mass: it does not depend on how stiff or
how light anything is, so a very stiff mesh or a nearly massless pinion cannot turn a
genuine soft mode into a "rigid" one.

Most of ``D`` is settled by its pattern, exactly:

* a row with one entry (a bearing to ground, a shaft to a held body) forces its
  coordinate to zero: drop both;
* a coordinate in one row only (a gear at the end of a chain) can always satisfy that
  row: drop both;
* a coordinate left in no row is free: one rigid-body motion.

What remains (closed loops of meshes, say) is small, and its rank is read from the
singular values of the row- and column-equilibrated rows.
"""

from __future__ import annotations

import numpy as np

#: Entries below this fraction of their row's largest are rounding (``cos 90°``).
ENTRY_TOL = 1e-12

#: An entry of the reduced rows ``D T`` below this fraction of the sum of its terms
#: sizes is what is left of their cancellation.
CANCELLATION_TOL = 1e-10

#: Singular values below this fraction of the largest, after equilibration, are zero.
RANK_TOL = 1e-9


def deflection_rows(groups: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The live deflection rows ``H^{1/2} Cd`` of every element, as sparse entries.

    Parameters
    ----------
    groups : dict
        Element groups of a train (:func:`geartrain.numeric.assembly.element_groups`).

    Returns
    -------
    row, col : ndarray of int, shape (nnz,)
        Row number and global DOF of each entry (rows numbered over all elements).
    value : ndarray, shape (..., nnz)
        The entries (leading axes: cases); an entry is kept where it is not rounding in
        some case.
    """
    rows, cols, vals, start = [], [], [], 0
    for grp in groups.values():
        H = grp.matrix("H")
        if grp.kind.is_body or H.shape[-1] == 0:
            continue
        diag = np.diagonal(H, axis1=-2, axis2=-1)
        if np.array_equal(H, diag[..., :, None] * np.eye(H.shape[-1])):
            # every built-in kind: the rows are the deflections, in the same order in
            # every case (an eigen-decomposition would sort them by stiffness, case by
            # case, and so blur the pattern that settles most of the count)
            local = np.sqrt(np.clip(diag, 0.0, None))[..., :, None] * grp.matrix("Cd")
        else:
            w, U = np.linalg.eigh(H)  # (..., n_e, n_d), (..., n_e, n_d, n_d)
            local = np.sqrt(np.clip(w, 0.0, None))[..., :, None] * (
                np.swapaxes(U, -1, -2) @ grp.matrix("Cd")
            )  # (..., n_e, n_d, n_c)
        n_e, n_d, n_c = local.shape[-3:]
        scale = np.abs(local).max(axis=-1, keepdims=True)
        keep = np.abs(local) > ENTRY_TOL * scale
        keep &= (grp.dofs >= 0)[:, None, :]
        keep = keep.reshape((-1, n_e, n_d, n_c)).any(axis=0)
        e, d, c = np.nonzero(keep)
        rows.append(start + e * n_d + d)
        cols.append(grp.dofs[e, c])
        vals.append(local[..., e, d, c])
        start += n_e * n_d
    if not rows:
        return np.zeros(0, np.intp), np.zeros(0, np.intp), np.zeros(0)
    batch = np.broadcast_shapes(*(v.shape[:-1] for v in vals))
    value = np.concatenate([np.broadcast_to(v, batch + v.shape[-1:]) for v in vals], -1)
    return np.concatenate(rows), np.concatenate(cols), value


def _peel(row: np.ndarray, col: np.ndarray, n_cols: int):
    """Settle what the pattern of entries ``(row, col)`` settles. Returns the
    coordinates found free, and the core rows and columns left for a numerical rank."""
    n_rows = int(row.max()) + 1 if len(row) else 0
    row_cols = [set() for _ in range(n_rows)]
    col_rows = [set() for _ in range(n_cols)]
    for r, c in zip(row.tolist(), col.tolist()):
        row_cols[r].add(c)
        col_rows[c].add(r)
    rows_left, cols_left = set(range(n_rows)), set(range(n_cols))
    free = []
    queue = list(range(n_cols)) + [("r", r) for r in range(n_rows)]
    while queue:
        item = queue.pop()
        if isinstance(item, tuple):  # a row: one entry forces its coordinate to zero
            r = item[1]
            if r not in rows_left or len(row_cols[r]) > 1:
                continue
            rows_left.discard(r)
            for c in row_cols[r]:  # 0 or 1 columns
                cols_left.discard(c)
                for r2 in col_rows[c] - {r}:
                    row_cols[r2].discard(c)
                    queue.append(("r", r2))
                    queue.extend(row_cols[r2])
            continue
        c = item  # a column
        if c not in cols_left:
            continue
        if not col_rows[c]:
            cols_left.discard(c)
            free.append(c)
        elif len(col_rows[c]) == 1:  # it alone can satisfy its row
            (r,) = col_rows[c]
            cols_left.discard(c)
            rows_left.discard(r)
            for c2 in row_cols[r] - {c}:
                col_rows[c2].discard(r)
                queue.append(c2)
    return (
        np.array(sorted(free), dtype=np.intp),
        np.array(sorted(rows_left), dtype=np.intp),
        np.array(sorted(cols_left), dtype=np.intp),
    )


def _rank(core: np.ndarray) -> np.ndarray:
    """Numerical rank of ``(..., rows, cols)`` after equilibrating rows and columns."""
    a = np.abs(core)
    for _ in range(3):  # a few sweeps bring radii of 1e-170 and 1 to the same scale
        r = a.max(axis=-1, keepdims=True)
        core, a = core / np.where(r > 0, r, 1), a / np.where(r > 0, r, 1)
        c = a.max(axis=-2, keepdims=True)
        core, a = core / np.where(c > 0, c, 1), a / np.where(c > 0, c, 1)
    s = np.linalg.svd(core, compute_uv=False)
    top = s.max(axis=-1, keepdims=True) if s.shape[-1] else np.zeros(core.shape[:-2] + (1,))
    return np.count_nonzero(s > RANK_TOL * top, axis=-1)


def rigid_counts(
    groups: dict, n_dofs: int, blocks: list[np.ndarray], T=None, reduction=None
) -> np.ndarray:
    """Number of rigid-body modes in each block of coupled DOFs.

    Parameters
    ----------
    groups : dict
        Element groups of the train (possibly with a leading case axis).
    n_dofs : int
        Number of global DOFs.
    blocks : list of ndarray
        DOF index sets no element couples to one another
        (:func:`geartrain.analysis.modes.coupled_blocks`).
    T : ndarray, shape (..., N, n), optional
        The reduction by rigid connections (:mod:`geartrain.numeric.constraints`): the
        blocks and the count are then in its coordinates, ``D T``.

    reduction : Reduction, optional
        The reduction ``T`` comes from (:func:`geartrain.numeric.constraints.reduction`):
        with massless DOFs condensed, the count is taken in the coordinates of its
        constraint map ``T1``, before the condensation (see :func:`_condensed_counts`).

    Returns
    -------
    ndarray of int, shape (..., n_blocks)
        The nullity of the deflection rows restricted to each block, per case.
    """
    row, col, value = deflection_rows(groups)
    if reduction is not None and len(reduction.condensed):
        return _condensed_counts(row, col, value, reduction, blocks)
    if T is not None:
        return _reduced_counts(row, col, value, T, blocks)
    free, core_rows, core_cols = _peel(row, col, n_dofs)
    block_of = np.empty(n_dofs, dtype=np.intp)
    for b, idx in enumerate(blocks):
        block_of[idx] = b
    batch = value.shape[:-1]
    counts = np.zeros(batch + (len(blocks),), dtype=np.intp)
    np.add.at(counts, (..., block_of[free]), 1)
    in_core = np.isin(row, core_rows) & np.isin(col, core_cols)
    for b in _distinct(block_of[core_cols]):
        cols = core_cols[block_of[core_cols] == b]
        hit = in_core & np.isin(col, cols)
        rws = _distinct(row[hit])
        core = np.zeros(batch + (len(rws), len(cols)))
        core[..., np.searchsorted(rws, row[hit]), np.searchsorted(cols, col[hit])] = value[..., hit]
        counts[..., b] += len(cols) - _rank(core)
    return counts


def _distinct(a: np.ndarray) -> np.ndarray:
    """The sorted distinct values of ``a``: ``np.unique(a)``, which imports numpy.ma (a
    new process's modes would pay some 30 ms for it)."""
    a = np.sort(a, axis=None)
    return a[np.concatenate(([True], a[1:] != a[:-1]))] if a.size else a


def _reduced_counts(row, col, value, T: np.ndarray, blocks: list[np.ndarray]) -> np.ndarray:
    """:func:`rigid_counts` in the coordinates of a reduction ``T``: the nullity of the
    dense rows ``D T`` on each block (trains with rigid connections are small)."""
    batch = np.broadcast_shapes(value.shape[:-1], T.shape[:-2])
    n_rows = int(row.max()) + 1 if len(row) else 0
    if n_rows == 0:  # only rigid elements: nothing strains, every coordinate is free
        return np.broadcast_to(np.array([len(b) for b in blocks]), batch + (len(blocks),))
    D = np.zeros(batch + (n_rows, T.shape[-2]))
    np.add.at(D, (..., row, col), np.broadcast_to(value, batch + value.shape[-1:]))
    Dr = D @ T
    # an entry is zero when it is the cancellation of its terms (a shaft to a massless
    # body that follows it statically: 1 - (1 + 1e-16)), judged against their sizes
    size = np.abs(D) @ np.abs(T)
    Dr = np.where(np.abs(Dr) > CANCELLATION_TOL * size, Dr, 0.0)
    counts = np.zeros(batch + (len(blocks),), dtype=np.intp)
    for b, idx in enumerate(blocks):
        sub = Dr[..., idx]
        live = np.flatnonzero(np.abs(sub).reshape(-1, *sub.shape[-2:]).max(axis=(0, 2)) > 0)
        counts[..., b] = len(idx) - (_rank(sub[..., live, :]) if len(live) else 0)
    return counts


def _condensed_counts(row, col, value, red, blocks: list[np.ndarray]) -> np.ndarray:
    """:func:`rigid_counts` of a reduction that condenses massless DOFs, from the
    deflection rows on the constraint map's coordinates ``D T1``, which hold geometry
    and the square roots of stiffnesses but no ratio of them.

    A static condensation keeps every rigid-body mode (a motion that strains no element
    leaves the massless DOFs nothing to balance: they follow it as they follow any
    static motion), so the nullity of ``D T1`` on a block's coordinates, massive and
    the condensed ones tied to them, is the count of ``D T``. ``D T`` itself weighs the
    rows by the condensation's ratios ``k1 / (k1 + k2)``: beside a shaft 1e9 times
    stiffer, ``1 - k2 / (k1 + k2)`` keeps only its rounding, and a rigid-body mode would
    be read as flexible.
    """
    T1, T = red.T1, red.T
    batch = np.broadcast_shapes(value.shape[:-1], T1.shape[:-2])
    n_rows = int(row.max()) + 1 if len(row) else 0
    if n_rows == 0:
        return np.broadcast_to(np.array([len(b) for b in blocks]), batch + (len(blocks),))
    D = np.zeros(batch + (n_rows, T1.shape[-2]))
    np.add.at(D, (..., row, col), np.broadcast_to(value, batch + value.shape[-1:]))
    D1 = D @ T1
    size = np.abs(D) @ np.abs(T1)
    D1 = np.where(np.abs(D1) > CANCELLATION_TOL * size, D1, 0.0)
    kept = list(red.kept)
    at = {int(d): i for i, d in enumerate(kept)}
    massive = np.array([at[int(d)] for d in red.dynamic], dtype=np.intp)
    light = np.array([at[int(d)] for d in red.condensed], dtype=np.intp)
    # T2 = T[kept]: the condensed coordinates each dynamic one carries along
    T2s = np.abs(T[..., red.kept[light], :]).reshape(-1, len(light), T.shape[-1]).max(axis=0)
    counts = np.zeros(batch + (len(blocks),), dtype=np.intp)
    for b, idx in enumerate(blocks):
        tied = light[(T2s[:, idx] > 0).any(axis=1)]
        cols = np.concatenate([massive[idx], tied])
        sub = D1[..., cols]
        live = np.flatnonzero(np.abs(sub).reshape(-1, *sub.shape[-2:]).max(axis=(0, 2)) > 0)
        counts[..., b] = len(cols) - (_rank(sub[..., live, :]) if len(live) else 0)
    return counts
