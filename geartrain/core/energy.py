"""Energies of mode shapes, element by element.

Each element's strain energy in a shape ``phi`` is formed from its own deflections,
``1/2 delta^T H delta`` with ``delta = Cd phi_e`` (for every kind geartrain has, ``H``
is diagonal: a sum of non-negative terms in which each strain is formed once). The
global quadratic form ``phi^T K phi`` instead subtracts large, nearly equal products
(a soft torsional mode of a train with stiff meshes), which costs its low eigenvalues
several digits. These energies give

* Rayleigh-quotient eigenvalues accurate to about 1e-12 where ``eigh`` alone gives
  ``1e-16 * max(omega^2) / omega_r^2`` (see :func:`refined_eigenvalues`);
* the per-element strain-energy fractions used to label modes.
"""

from __future__ import annotations

import numpy as np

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
    ``delta = Cd phi_e`` formed directly from the shape (:mod:`geartrain.core.derive`), in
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


def strain_energies(groups: dict, shapes: np.ndarray) -> dict[str, np.ndarray]:
    """Strain energy of every element instance in every mode:
    ``{kind name: array (..., n_e, n_modes)}``."""
    return {k: e.sum(axis=-2) for k, e in deflection_energies(groups, shapes).items()}


def kinetic_energies(groups: dict, shapes: np.ndarray) -> dict[str, np.ndarray]:
    """``1/2 phi_e^T M_e phi_e`` of every body (gear, inertia) in every mode (unit omega)."""
    out = {}
    for etype, grp in groups.items():
        Me = grp.matrix("M")
        if Me.shape[-1] == 0 or not np.any(Me):
            continue
        loc = _local(shapes, grp.dofs)
        out[etype] = 0.5 * np.einsum("...eir,...eij,...ejr->...er", loc, Me, loc)
    return out


def refined_eigenvalues(groups: dict, shapes: np.ndarray) -> np.ndarray:
    """Rayleigh quotients ``2 V(phi_r) / (phi_r^T M phi_r)`` from element energies."""
    V = sum(e.sum(axis=-2) for e in strain_energies(groups, shapes).values())
    T = sum(e.sum(axis=-2) for e in kinetic_energies(groups, shapes).values())
    return V / T


#: Modes whose omega^2 is below this fraction of the largest are refined: above it the
#: eigensolver's own error bound (1e-16 * max / omega_r^2) is already below 1e-12.
REFINE_BELOW = 1e-4

#: After refinement a mode is rigid-body when its omega^2 is below this fraction of the
#: largest. A rigid mode's element strains are rounding noise (Model C: 1.3e-26 of the
#: largest, formed from deflections), while a flexible one keeps ~1e-12 relative
#: accuracy however soft it is; a train would need a 3e7 ratio of natural frequencies
#: to reach the threshold.
RIGID_BELOW = 1e-15


def refine(groups: dict, omega2: np.ndarray, shapes: np.ndarray):
    """Refine the low modes of an eigensolution (possibly batched: ``omega2`` of shape
    ``(..., n)``) by element-energy Rayleigh quotients and decide which are rigid-body
    modes. Returns ``(omega2, rigid)`` with rigid-body modes exactly 0."""
    top = np.max(omega2, axis=-1, keepdims=True)
    low = omega2 < REFINE_BELOW * top
    out = omega2.copy()
    if omega2.ndim == 1:
        if np.any(low):
            out[low] = refined_eigenvalues(groups, shapes[:, low])
    else:  # modes low in any case (the low set may differ from case to case)
        cols = np.flatnonzero(low.reshape(-1, low.shape[-1]).any(axis=0))
        if len(cols):
            refined = refined_eigenvalues(groups, shapes[..., cols])
            out[..., cols] = np.where(low[..., cols], refined, omega2[..., cols])
    rigid = low & (out <= RIGID_BELOW * top)
    return np.where(rigid, 0.0, out), rigid
