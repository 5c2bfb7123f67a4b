"""Damping models, chosen per analysis.

* :class:`ModalDamping` (thesis Eq. 2.10): a ratio per flexible mode,
  ``C = M Phi diag(2 zeta_r omega_r) Phi^T M``; rigid-body modes are undamped.
* :class:`RayleighDamping`: ``C = alpha M + beta K``. Its stiffness-proportional part is
  the dissipation ``beta V`` of every element, written in rates: it damps each
  element's own stretch rate, so element forces include ``beta`` times the rate of
  their elastic force; its mass-proportional part acts on absolute velocities.
* :class:`ElementDamping`: the damping coefficients the train's elements carry
  (``bearing.cx/cy``, mesh ``damping``, shaft ``damping``); see
  :func:`set_damping_ratio` to set one from a ratio.

Force-recovery convention (``docs/theory.md``): under modal damping the reported
element forces are the elastic ones, ``k x`` and ``k_m (delta - epsilon)``, because
modal damping belongs to no element; where elements carry damping (Rayleigh or
element damping) they include the damping force of their stretch rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from geartrain.components import kind as kind_of
from geartrain.errors import ParameterError, warn
from geartrain.numeric.assembly import assemble
from geartrain.numeric.derive import numeric
from geartrain.quantities.validation import check_number

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain

#: The damping of the analyses over input speed (:func:`~geartrain.runup`,
#: :func:`~geartrain.stability`, :func:`~geartrain.stability_chart`,
#: :func:`~geartrain.simulate_sweep`) when none is given: modal damping, this ratio for
#: every flexible mode (docs/campbell.md, "Damping of the speed analyses").
SPEED_DAMPING = 0.02


def _check_ratio(where: str, zeta: float) -> float:
    z = check_number(where, "damping ratio", zeta, strict=False)
    if z >= 1.0:
        warn(f"{where}: damping ratio {z:g} >= 1 (critically damped or more)")
    return z


@dataclass(frozen=True)
class ModalDamping:
    """One ratio ``zeta`` for every flexible mode, or one per mode.

    Parameters
    ----------
    zeta : float or sequence of float
        A scalar, or one value per mode (all modes, rigid ones ignored) or per
        flexible mode, in ascending frequency order.
    """

    zeta: float | tuple[float, ...] = 0.01

    #: whether the elements' own dissipation acts, and Rayleigh's beta
    element = False
    beta = 0.0
    alpha = 0.0

    def __post_init__(self):
        if np.ndim(self.zeta) == 0:
            object.__setattr__(self, "zeta", _check_ratio("modal damping", self.zeta))
        else:
            values = tuple(
                _check_ratio(f"modal damping of mode {i + 1}", z) for i, z in enumerate(self.zeta)
            )
            object.__setattr__(self, "zeta", values)

    def ratios(self, rigid: np.ndarray) -> np.ndarray:
        """The ratio of every mode (0 for rigid-body modes).

        Parameters
        ----------
        rigid : ndarray of bool, shape (n_modes,)
            The rigid-body mask of the modes (:attr:`Modes.rigid`).

        Returns
        -------
        ndarray, shape (n_modes,)
            ``zeta`` of each mode, in the modes' order.

        Raises
        ------
        ParameterError
            If ``zeta`` has neither one value, one per mode nor one per flexible mode.
        """
        n, flexible = len(rigid), ~rigid
        if np.ndim(self.zeta) == 0:
            return np.where(flexible, self.zeta, 0.0)
        z = np.asarray(self.zeta, dtype=float)
        if len(z) == n:
            return np.where(flexible, z, 0.0)
        if len(z) == int(flexible.sum()):
            out = np.zeros(n)
            out[flexible] = z
            return out
        raise ParameterError(
            f"modal damping: {len(z)} ratios given for {n} modes "
            f"({int(flexible.sum())} flexible); give one, {n} or {int(flexible.sum())}"
        )


@dataclass(frozen=True)
class RayleighDamping:
    """Rayleigh (proportional) damping, ``C = alpha M + beta K``.

    Parameters
    ----------
    alpha : float, optional
        The mass-proportional coefficient, 1/s, >= 0; default 0.
    beta : float, optional
        The stiffness-proportional coefficient, s, >= 0; default 0.
    """

    alpha: float = 0.0
    beta: float = 0.0

    element = False

    def __post_init__(self):
        object.__setattr__(
            self, "alpha", check_number("Rayleigh damping", "alpha", self.alpha, strict=False)
        )
        object.__setattr__(
            self, "beta", check_number("Rayleigh damping", "beta", self.beta, strict=False)
        )


@dataclass(frozen=True)
class ElementDamping:
    """The damping coefficients carried by the train's elements."""

    element = True
    beta = 0.0
    alpha = 0.0


def resolve(damping) -> ModalDamping | RayleighDamping | ElementDamping:
    """Accept a damping model, a bare ratio (modal damping), or ``"element"``."""
    if damping is None:
        return ModalDamping()
    if isinstance(damping, (ModalDamping, RayleighDamping, ElementDamping)):
        return damping
    if isinstance(damping, str) and damping == "element":
        return ElementDamping()
    if isinstance(damping, (int, float)) and not isinstance(damping, bool):
        return ModalDamping(damping)
    raise ParameterError(
        f"damping must be a ratio, ModalDamping, RayleighDamping, ElementDamping or "
        f"'element', got {damping!r}"
    )


def damping_matrix(model, M, K, C_element, modes=None) -> np.ndarray:
    """The damping matrix that a damping model puts on a system (the module docstring):
    ``M Phi diag(2 zeta_r omega_r) Phi^T M`` for :class:`ModalDamping` (rigid-body modes
    undamped), else ``alpha M + beta K`` plus the elements' own ``C_element`` where the
    model lets them act.

    Parameters
    ----------
    model : ModalDamping, RayleighDamping or ElementDamping
    M, K, C_element : ndarray, shape (..., n, n)
        Mass, stiffness and element damping, in the coordinates wanted.
    modes : (shapes, lam, rigid), optional
        Mass-normalised mode shapes (n, m) in those coordinates, their squared circular
        frequencies and rigid-body flags; needed for :class:`ModalDamping`.

    Returns
    -------
    ndarray, shape (..., n, n)
    """
    if isinstance(model, ModalDamping):
        shapes, lam, rigid = modes
        c = 2 * model.ratios(rigid) * np.sqrt(np.where(rigid, 0.0, lam))
        return M @ (shapes * c) @ shapes.T @ M
    C = model.alpha * M + model.beta * K
    return C + C_element if model.element else C


def effective_masses(train: GearTrain, name: str) -> dict[str, float]:
    """The mass each deflection of element ``name`` acts on: ``1 / (Cd M^-1 Cd^T)``
    over the DOFs it moves, from the element and body matrices (a bearing: the body's
    mass; a shaft: ``J_a J_b / (J_a + J_b)``; a mesh: its translational and rotational
    share, ``1 / (1/m_a + 1/m_b + r_a^2/J_a + r_b^2/J_b)`` on compliant bearings)."""

    e = train.element(name)  # raises, naming the known elements
    if kind_of(e.kind).is_rigid(e.attrs):
        raise ParameterError(f"{e.kind} {name!r} is rigid: it has no deflection to damp")
    system = assemble(train)
    grp = next(g for g in system.groups.values() if name in g.names and not g.kind.is_body)
    i = grp.names.index(name)
    Cd = grp.matrix("Cd")[i]  # (n_deflections, n_coords)
    inv_mass = np.zeros(grp.dofs.shape[1])
    dofs = grp.dofs[i]
    diag = np.diagonal(system.M)
    live = dofs >= 0
    if np.any(diag[dofs[live]] == 0):
        # a massless body follows statically: the deflection has no mass of its own
        raise ParameterError(
            f"{e.kind} {name!r} acts on a massless body: a damping ratio needs the mass it "
            "moves; give its damping coefficient instead"
        )
    inv_mass[live] = 1.0 / diag[dofs[live]]
    out = {}
    for j, d in enumerate(grp.numeric.springs):
        s = float(np.sum(Cd[j] ** 2 * inv_mass))
        out[d] = 1.0 / s if s > 0 else math.inf
    return out


def set_damping_ratio(train: GearTrain, component: str, zeta: float) -> None:
    """Give an element (a bearing, mesh, shaft ...; a gear's name means its bearing) the
    damping coefficient of a ratio ``zeta`` on each of its deflections.

    ``c = 2 zeta sqrt(k m_e)`` with the deflection's stiffness ``k`` and effective
    mass ``m_e`` (:func:`effective_masses`).

    Parameters
    ----------
    train : GearTrain
        The train, changed in place (through :meth:`GearTrain.set`).
    component : str
        An element's name (a gear's name means its bearing to ground).
    zeta : float
        The damping ratio, >= 0 (a warning at 1 or more: critically damped).

    Raises
    ------
    ParameterError
        If the element is rigid (nothing to damp) or ``zeta`` is not a number >= 0.
    """
    zeta = _check_ratio(f"{component!r}", zeta)
    e = train.element(component)  # raises, naming the known elements
    k = kind_of(e.kind)
    if k.is_rigid(e.attrs):
        raise ParameterError(f"{e.kind} {component!r} is rigid: it has no deflection to damp")

    springs = numeric(k).springs
    masses = effective_masses(train, component)
    for d, (kp, cp) in springs.items():
        if kp is None or cp is None:
            continue
        kf, cf = k.params[kp].field, k.params[cp].field
        train.set(component, cf, 2 * zeta * math.sqrt(e.attrs[kf] * masses[d]))
