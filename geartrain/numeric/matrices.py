"""Small operations on the dense (possibly batched) matrices of an assembled system:
predicates, and the scatter of per-element columns into global ones."""

from __future__ import annotations

import numpy as np


def is_diagonal(M: np.ndarray) -> bool:
    """Whether every ``(..., N, N)`` matrix of ``M`` is diagonal: it has as many nonzeros
    as its diagonal (one pass, no N x N temporary).

    Parameters
    ----------
    M : ndarray

    Returns
    -------
    bool
    """
    return np.count_nonzero(M) == np.count_nonzero(np.diagonal(M, axis1=-2, axis2=-1))


def scatter_columns(grp, cols: np.ndarray, n_dof: int) -> np.ndarray:
    """Per-instance columns ``(..., n, n_coords, k)`` (one per input) to global load
    columns ``(..., N, k * n)``, input-major: column ``i * n + e`` is input ``i`` of
    instance ``e``."""
    n, k = grp.dofs.shape[0], cols.shape[-1]
    batch = cols.shape[:-3]
    inst, local = np.nonzero(grp.dofs >= 0)
    # each (instance, DOF) pair is reached by one local coordinate: plain assignment
    flat = inst * n_dof + grp.dofs[inst, local]
    out = np.zeros(batch + (k, n * n_dof))
    out[..., flat] = np.swapaxes(cols[..., inst, local, :], -1, -2)
    out = out.reshape(batch + (k, n, n_dof))
    return np.swapaxes(out.reshape(batch + (k * n, n_dof)), -1, -2)
