"""Natural frequencies and mode shapes: the generalised symmetric eigenproblem.

``(K - omega_i^2 M) phi_i = 0`` (thesis Eqs. 2.8-2.9) is solved by
:func:`numpy.linalg.eigh` on the mass-scaled stiffness ``M^-1/2 K M^-1/2`` (M is
diagonal for every element type geartrain has; a general symmetric positive-definite
M is handled by a Cholesky factor), which broadcasts over leading batch axes. Shapes
are mass-normalised, ``Phi^T M Phi = I``.

Low modes are refined by element-energy Rayleigh quotients (:mod:`geartrain.core.energy`),
which keeps them accurate to about 1e-12 beside very stiff meshes and tells rigid-body
modes (strain energy at rounding level, below 1e-15 of the largest ``omega^2``) from
soft flexible ones; rigid-body modes are reported as exactly 0 Hz. A batched solve
(parameter studies) uses the plain threshold ``omega^2 <= rigid_tol * max(omega^2)``,
as does an explicit ``rigid_tol``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np

from ..errors import GearTrainError, ParameterError

if TYPE_CHECKING:
    from .assembly import System
    from .train import GearTrain

#: Up to this many DOFs the coupled blocks are found without a sparse graph.
SMALL_BLOCKS = 64

#: Default relative tolerance on omega^2 below which a mode is rigid-body.
RIGID_TOL = 1e-10


def _mass_factor(M: np.ndarray) -> tuple[np.ndarray, bool]:
    """Return ``L`` with ``M = L L^T`` (diagonal sqrt if M is diagonal)."""
    diag = np.diagonal(M, axis1=-2, axis2=-1)
    off = M - diag[..., :, None] * np.eye(M.shape[-1])
    if not np.any(off):
        if np.any(diag <= 0):
            raise GearTrainError("mass matrix is singular: a DOF has no mass or inertia")
        return np.sqrt(diag), True
    try:
        return np.linalg.cholesky(M), False
    except np.linalg.LinAlgError:
        raise GearTrainError("mass matrix is not positive definite") from None


def _eigh_block(M: np.ndarray, K: np.ndarray):
    """Eigenvalues and mass-normalised shapes of one coupled block."""
    L, diagonal = _mass_factor(M)
    if diagonal:
        s = 1.0 / L
        A = K * s[..., :, None] * s[..., None, :]
    else:
        Linv = np.linalg.inv(L)
        A = Linv @ K @ np.swapaxes(Linv, -1, -2)
    A = (A + np.swapaxes(A, -1, -2)) / 2
    lam, V = np.linalg.eigh(A)
    shapes = V * s[..., :, None] if diagonal else np.swapaxes(Linv, -1, -2) @ V
    return lam, shapes


def coupled_blocks(M: np.ndarray, K: np.ndarray) -> list[np.ndarray]:
    """DOF index sets that M and K couple (over every batch entry), largest first."""
    pattern = (K != 0) | (M != 0)
    pattern = pattern.reshape((-1,) + pattern.shape[-2:]).any(axis=0)
    pattern = pattern | pattern.T
    if len(pattern) > SMALL_BLOCKS:
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import connected_components

        n, labels = connected_components(csr_matrix(pattern), directed=False)
        blocks = [np.flatnonzero(labels == c) for c in range(n)]
    else:  # a few DOFs: growing each block by its rows costs less than a sparse graph
        free = np.ones(len(pattern), dtype=bool)
        blocks = []
        while free.any():
            block = np.zeros(len(pattern), dtype=bool)
            block[np.argmax(free)] = True
            while True:
                grown = pattern[block].any(axis=0) | block
                if (grown == block).all():
                    break
                block = grown
            free &= ~block
            blocks.append(np.flatnonzero(block))
    return sorted(blocks, key=len, reverse=True)


def solve_modes(M: np.ndarray, K: np.ndarray, rigid_tol: float = RIGID_TOL):
    """Eigenvalues ``omega^2`` (ascending, rigid ones exactly 0), mass-normalised shapes
    and the rigid-body mask, for possibly batched ``M``, ``K`` of shape ``(..., N, N)``.

    Blocks of DOFs that M and K do not couple (e.g. every OLOA motion of a train whose
    meshes all lie along x) are solved separately: their shapes then have exact zeros
    outside their block, and the eigensolver's work drops with the cube of block size.
    """
    n = M.shape[-1]
    lam = np.empty(M.shape[:-1])
    shapes = np.zeros(M.shape)
    col = 0
    blocks = coupled_blocks(M, K)
    for idx in (b for b in blocks if len(b) > 1):
        sub = np.ix_(idx, idx)
        lb, sb = _eigh_block(M[(...,) + sub], K[(...,) + sub])
        cols = slice(col, col + len(idx))
        lam[..., cols] = lb
        shapes[..., idx, cols] = sb
        col += len(idx)
    single = np.array([b[0] for b in blocks if len(b) == 1], dtype=np.intp)
    if len(single):  # one-DOF blocks (an OLOA motion on its bearing): k / m, 1 / sqrt(m)
        m, k = M[..., single, single], K[..., single, single]
        if np.any(m <= 0):
            raise GearTrainError("mass matrix is singular: a DOF has no mass or inertia")
        s = 1.0 / np.sqrt(m)
        cols = np.arange(col, col + len(single))
        lam[..., cols] = k * s * s
        shapes[..., single, cols] = s
        col += len(single)
    assert col == n
    order = np.argsort(lam, axis=-1, kind="stable")
    lam = np.take_along_axis(lam, order, axis=-1)
    shapes = np.take_along_axis(shapes, order[..., None, :], axis=-1)
    scale = np.max(np.abs(lam), axis=-1, keepdims=True)
    rigid = lam <= rigid_tol * scale
    lam = np.where(rigid, 0.0, lam)
    return lam, shapes, rigid


@dataclass
class Modes:
    """Result of a modal analysis.

    Attributes
    ----------
    dofs : list of str
        DOF names (rows of ``shapes``).
    omega2 : ndarray
        Eigenvalues ``omega^2`` in (rad/s)^2, ascending; rigid-body modes exactly 0.
    shapes : ndarray, shape (N, N)
        Mass-normalised mode shapes, one per column.
    rigid : ndarray of bool
        Rigid-body mask.
    M, K : ndarray
        The matrices solved.
    """

    dofs: list[str]
    omega2: np.ndarray
    shapes: np.ndarray
    rigid: np.ndarray
    M: np.ndarray
    K: np.ndarray

    @property
    def omega(self) -> np.ndarray:
        """Natural angular frequencies, rad/s."""
        return np.sqrt(self.omega2)

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Natural frequencies, Hz, ascending; rigid-body modes exactly 0."""
        return self.omega / (2 * np.pi)

    @property
    def n_rigid(self) -> int:
        return int(np.count_nonzero(self.rigid))

    def __len__(self) -> int:
        return len(self.omega2)

    @cached_property
    def participation(self) -> np.ndarray:
        """Kinetic-energy fraction of each DOF in each mode, shape (N, n_modes).

        ``p[i, r] = phi_ir (M phi_r)_i``; each column sums to 1. Computed once (a
        diagonal M, as every kind geartrain has gives, costs O(N^2), not a product).
        """
        diag = np.diagonal(self.M)
        if np.array_equal(self.M, np.diag(diag)):
            return self.shapes * (diag[:, None] * self.shapes)
        return self.shapes * (self.M @ self.shapes)

    def dominant_dofs(
        self, mode: int, n: int = 3, threshold: float = 0.05
    ) -> list[tuple[str, float]]:
        """The ``n`` DOFs with the largest participation in ``mode`` (above ``threshold``)."""
        p = self.participation[:, mode]
        order = np.argsort(-p)[:n]
        return [(self.dofs[i], float(p[i])) for i in order if p[i] >= threshold]

    def to_dict(self) -> dict:
        """Plain-data summary (JSON-ready)."""
        return {
            "dofs": list(self.dofs),
            "frequencies_hz": [float(f) for f in self.frequencies_hz],
            "rigid_body": [bool(r) for r in self.rigid],
            "dominant_dofs": [
                [[d, round(p, 4)] for d, p in self.dominant_dofs(i)] for i in range(len(self))
            ],
        }


def check_rigid_tol(rigid_tol) -> float:
    """``rigid_tol`` as a float in (0, 1), or a ParameterError."""
    from .validation import check_number

    tol = check_number("modal analysis", "rigid_tol", rigid_tol)
    if not tol < 1:
        raise ParameterError(f"modal analysis: rigid_tol must be < 1, got {tol!r}")
    return tol


def eigensolution(system: System, rigid_tol: float = RIGID_TOL):
    """``(omega2, shapes, rigid)`` of an assembled system (batched or not): the block
    eigensolve, then, at the default ``rigid_tol``, low modes refined and rigid-body
    modes decided from element energies (:func:`geartrain.core.energy.refine`)."""
    from .energy import refine

    rigid_tol = check_rigid_tol(rigid_tol)
    if not (np.all(np.isfinite(system.M)) and np.all(np.isfinite(system.K))):
        raise ParameterError(
            "the assembled mass or stiffness matrix overflows (a value near 1e308, or "
            "products of such values): rescale the train's units"
        )
    lam, shapes, rigid = solve_modes(system.M, system.K, rigid_tol)
    if rigid_tol == RIGID_TOL:
        lam, rigid = refine(system.groups, lam, shapes)
    return lam, shapes, rigid


def modes_of_system(system: System, rigid_tol: float = RIGID_TOL) -> Modes:
    """Modal analysis of an assembled (unbatched) system."""
    lam, shapes, rigid = eigensolution(system, rigid_tol)
    return Modes(list(system.dofs), lam, shapes, rigid, system.M, system.K)


def modal_analysis(train: GearTrain, rigid_tol: float = RIGID_TOL) -> Modes:
    """Natural frequencies (Hz, ascending) and mass-normalised mode shapes of ``train``.

    Examples
    --------
    >>> import geartrain as gt
    >>> m = gt.models.model_a().modes()
    >>> m.n_rigid, round(float(m.frequencies_hz[-1]))
    (1, 7704)
    """
    from .assembly import assemble

    return modes_of_system(assemble(train), rigid_tol)
