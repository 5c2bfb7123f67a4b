"""Energies of mode shapes, element by element.

Each element's strain energy in a shape ``phi`` is formed from its own deflections,
``1/2 delta^T H delta`` with ``delta = Cd phi_e`` (for every kind geartrain has, ``H``
is diagonal: a sum of non-negative terms in which each strain is formed once). The
global quadratic form ``phi^T K phi`` instead subtracts large, nearly equal products
(a soft torsional mode of a train with stiff meshes), which costs its low eigenvalues
several digits. These energies give

* the stiffness of a subspace of shapes, for Rayleigh-Ritz eigenvalues accurate to
  about 1e-12 where ``eigh`` alone gives ``1e-16 * max(omega^2) / omega_r^2`` (see
  :func:`refine`);
* the per-element strain-energy fractions used to label modes.
"""

from __future__ import annotations

import numpy as np

from geartrain.numeric.matrices import is_diagonal

#: Strains are formed in extended precision where the platform has it (x86: 64-bit
#: mantissa), which removes the rounding of the one remaining subtraction.
_WIDE = np.longdouble


def _local(shapes: np.ndarray, dofs: np.ndarray) -> np.ndarray:
    """Shapes restricted to each element's coordinates: (..., n_e, n_coords, n_modes)."""
    loc = shapes[..., dofs.clip(0), :]
    return np.where((dofs >= 0)[:, :, None], loc, 0.0)


def deflection_energies(groups: dict, shapes: np.ndarray) -> dict[str, np.ndarray]:
    """Strain energy of every deflection of every element instance in every mode.

    Each element's strain energy is ``1/2 delta^T H delta`` with its deflections
    ``delta = Cd phi_e`` formed directly from the shape (:mod:`geartrain.numeric.derive`), in
    extended precision; a deflection's share is its row of that sum.

    Returns
    -------
    dict
        ``{kind name: array (..., n_e, n_deflections, n_modes)}`` for the kinds that
        store potential energy.
    """
    out = {}
    for name, grp in groups.items():
        H = grp.matrix("H")  # (..., n_e, n_d, n_d)
        if H.shape[-1] == 0 or not np.any(H):
            continue
        Cd = grp.matrix("Cd").astype(_WIDE)  # (..., n_e, n_d, n_coords)
        loc = _local(shapes, grp.dofs).astype(_WIDE)
        delta = np.einsum("...edc,...ecr->...edr", Cd, loc)
        Hd = np.einsum("...edk,...ekr->...edr", H.astype(_WIDE), delta)
        out[name] = (0.5 * delta * Hd).astype(float)
    return out


def stiffness_in(groups: dict, basis: np.ndarray) -> np.ndarray:
    """``B^T K B`` formed element by element from deflections, ``sum_e (Cd_e B_e)^T H_e
    (Cd_e B_e)``, in extended precision: never from the assembled K, whose sums of a
    stiff and a soft element have already rounded the soft one away."""
    out = 0
    for grp in groups.values():
        H = grp.matrix("H")
        if H.shape[-1] == 0 or not np.any(H):
            continue
        Cd = grp.matrix("Cd").astype(_WIDE)
        delta = np.einsum("...edc,...ecr->...edr", Cd, _local(basis, grp.dofs).astype(_WIDE))
        Hd = np.einsum("...edk,...ekr->...edr", H.astype(_WIDE), delta)
        out = out + np.einsum("...edr,...eds->...rs", delta, Hd)
    if isinstance(out, int):
        return np.zeros(basis.shape[:-2] + (basis.shape[-1],) * 2)
    return out.astype(float)


#: Modes whose omega^2 is below this fraction of the largest in their block are solved
#: again (a Rayleigh-Ritz step on their own subspace): above it the eigensolver's own
#: error, ``1e-16 * max / omega_r^2``, is already below 1e-12.
REFINE_BELOW = 1e-4


def _ritz(groups: dict, M: np.ndarray, basis: np.ndarray):
    """Eigenpairs of the train restricted to ``basis`` (..., N, k), K from element
    energies; shapes stay mass-normalised."""
    Kb = stiffness_in(groups, basis)
    diag = np.diagonal(M, axis1=-2, axis2=-1)
    if is_diagonal(M):
        Mb = np.swapaxes(basis, -1, -2) @ (diag[..., :, None] * basis)
    else:
        Mb = np.swapaxes(basis, -1, -2) @ M @ basis
    Linv = np.linalg.inv(np.linalg.cholesky((Mb + np.swapaxes(Mb, -1, -2)) / 2))
    A = Linv @ Kb @ np.swapaxes(Linv, -1, -2)
    lam, U = np.linalg.eigh((A + np.swapaxes(A, -1, -2)) / 2)
    return lam, basis @ (np.swapaxes(Linv, -1, -2) @ U)


def refine(groups: dict, M: np.ndarray, omega2: np.ndarray, shapes: np.ndarray, n_rigid):
    """Refine the eigensolution of one block of coupled DOFs, scale by scale.

    The eigensolver resolves ``omega^2`` to about ``1e-16`` of the largest. Modes below
    ``REFINE_BELOW`` of the largest are solved again on their own subspace, with the
    stiffness formed from element deflections (:func:`stiffness_in`), so that the
    stiff elements they barely strain no longer swamp the soft ones; the step repeats
    while the modes left span more than that ratio. A mode's error is then about
    ``1e-32 * max omega^2 / omega_r^2`` (second order in the subspace's), which keeps a
    mode beside a mesh 1e11 times too stiff, or on a pinion of 1e-12 kg, to ~1e-12.
    The lowest ``n_rigid`` modes (counted from the graph,
    :func:`geartrain.numeric.rigid.rigid_counts`) are the rigid-body ones: exactly 0.

    Parameters
    ----------
    groups : dict
        Element groups.
    M : ndarray, shape (..., N, N)
        Mass matrix.
    omega2 : ndarray, shape (..., k)
        The block's eigenvalues, ascending.
    shapes : ndarray, shape (..., N, k)
        Its mass-normalised shapes (zero outside the block).
    n_rigid : int or ndarray of int, shape (...)
        Rigid-body modes in the block.

    Returns
    -------
    omega2, shapes, rigid
        Refined eigenvalues (ascending, rigid ones 0), shapes, rigid-body mask.
    """
    omega2, shapes = omega2.copy(), shapes.copy()
    n_rigid = np.asarray(n_rigid)
    hi = omega2.shape[-1]
    while hi > 1:
        top = omega2[..., hi - 1 : hi]
        below = np.count_nonzero(omega2[..., :hi] < REFINE_BELOW * top, axis=-1)
        # the rigid-body modes alone below: they need no refinement (they are set to 0)
        n_low = int(np.max(np.where(below > n_rigid, below, 0), initial=0))
        if n_low == 0:
            break
        lam, basis = _ritz(groups, M, shapes[..., :n_low])
        omega2[..., :n_low], shapes[..., :n_low] = lam, basis
        hi = n_low
    order = np.argsort(omega2, axis=-1, kind="stable")
    if np.any(order != np.arange(order.shape[-1])):  # usually still in order: no copy
        omega2 = np.take_along_axis(omega2, order, axis=-1)
        shapes = np.take_along_axis(shapes, order[..., None, :], axis=-1)
    rigid = np.arange(omega2.shape[-1]) < n_rigid[..., None]
    return np.where(rigid, 0.0, omega2), shapes, rigid
