"""Predicates on the dense (possibly batched) matrices of an assembled system."""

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
