"""Damping models, chosen per analysis.

* :class:`ModalDamping` (thesis Eq. 2.10): a ratio per flexible mode,
  ``C = M Phi diag(2 zeta_r omega_r) Phi^T M``; rigid-body modes are undamped.
* :class:`RayleighDamping`: ``C = alpha M + beta K``. Its stiffness-proportional part is
  carried by the elements, as the damping ``c = beta k`` of every spring (bearing, mesh,
  shaft) acting on that spring's stretch rate; its mass-proportional part acts on
  absolute velocities.
* :class:`ElementDamping`: the damping coefficients the train's elements carry
  (``bearing.cx/cy``, mesh ``damping``, shaft ``damping``); see
  :func:`set_damping_ratio` to set one from a ratio.

Force-recovery convention (``docs/theory.md``): under modal damping the reported
element forces are the elastic ones, ``k x`` and ``k_m (delta - epsilon)``, because
modal damping belongs to no element; where elements carry damping (Rayleigh or
element damping) they include ``c`` times the stretch rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from .errors import ParameterError, warn
from .validation import check_number

if TYPE_CHECKING:
    from .train import GearTrain

#: The damping parameter of each spring element type, with the stiffness it scales.
SPRING_DAMPING = {
    "bearing": (("cx", "kx"), ("cy", "ky")),
    "mesh": (("c", "k"),),
    "shaft": (("c", "k"),),
}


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

    def __post_init__(self):
        if np.ndim(self.zeta) == 0:
            object.__setattr__(self, "zeta", _check_ratio("modal damping", self.zeta))
        else:
            values = tuple(
                _check_ratio(f"modal damping of mode {i + 1}", z) for i, z in enumerate(self.zeta)
            )
            object.__setattr__(self, "zeta", values)

    def ratios(self, rigid: np.ndarray) -> np.ndarray:
        """The ratio of every mode (0 for rigid-body modes)."""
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

    def element_params(self, groups: dict) -> dict:
        """Element damping parameters under this model: none."""
        return _with_spring_damping(groups, lambda k, c: np.zeros_like(k))

    def mass_coefficient(self) -> float:
        return 0.0


@dataclass(frozen=True)
class RayleighDamping:
    """``C = alpha M + beta K`` (``alpha`` in 1/s, ``beta`` in s)."""

    alpha: float = 0.0
    beta: float = 0.0

    def __post_init__(self):
        object.__setattr__(
            self, "alpha", check_number("Rayleigh damping", "alpha", self.alpha, strict=False)
        )
        object.__setattr__(
            self, "beta", check_number("Rayleigh damping", "beta", self.beta, strict=False)
        )

    def element_params(self, groups: dict) -> dict:
        return _with_spring_damping(groups, lambda k, c: self.beta * k)

    def mass_coefficient(self) -> float:
        return self.alpha


@dataclass(frozen=True)
class ElementDamping:
    """The damping coefficients carried by the train's elements."""

    def element_params(self, groups: dict) -> dict:
        return groups

    def mass_coefficient(self) -> float:
        return 0.0


def _with_spring_damping(groups: dict, rule) -> dict:
    """Copies of the groups with each spring's damping replaced by ``rule(k, c)``."""
    from .assembly import ElementGroup

    out = {}
    for name, grp in groups.items():
        pairs = SPRING_DAMPING.get(name, ())
        params = dict(grp.params)
        for c, k in pairs:
            params[c] = rule(params[k], params[c])
        out[name] = ElementGroup(grp.etype, grp.names, grp.dofs, params) if pairs else grp
    return out


def resolve(damping) -> ModalDamping | RayleighDamping | ElementDamping:
    """Accept a damping model, a bare ratio (modal damping), or ``"element"``."""
    if damping is None:
        return ModalDamping()
    if isinstance(damping, (ModalDamping, RayleighDamping, ElementDamping)):
        return damping
    if damping == "element":
        return ElementDamping()
    if isinstance(damping, (int, float)) and not isinstance(damping, bool):
        return ModalDamping(damping)
    raise ParameterError(
        f"damping must be a ratio, ModalDamping, RayleighDamping, ElementDamping or "
        f"'element', got {damping!r}"
    )


def set_damping_ratio(train: GearTrain, component: str, zeta: float) -> None:
    """Give one bearing, mesh or shaft the damping coefficient of a ratio ``zeta``.

    ``c = 2 zeta sqrt(k m_e)`` with the element's own effective mass ``m_e``: the gear
    mass for a bearing (both directions), ``J_a J_b / (J_a r_b^2 + J_b r_a^2)`` for a
    mesh, ``J_a J_b / (J_a + J_b)`` for a shaft (``J_a`` if clamped).
    """
    zeta = _check_ratio(f"{component!r}", zeta)
    g = train.graph
    if component in g and g.nodes[component]["kind"] == "gear":
        d = g.nodes[component]
        b = d["bearing"]
        if not isinstance(b, dict):
            raise ParameterError(f"gear {component!r} has no compliant bearing to damp")
        for c, k in SPRING_DAMPING["bearing"]:
            train.set(component, f"bearing.{c}", 2 * zeta * math.sqrt(b[k] * d["mass"]))
        return
    a, b, d = train.edge(component)
    if d["kind"] == "mesh":
        ja, jb = g.nodes[a]["inertia"], g.nodes[b]["inertia"]
        ra, rb = g.nodes[a]["base_radius"], g.nodes[b]["base_radius"]
        me = ja * jb / (ja * rb**2 + jb * ra**2)
    else:
        ja = g.nodes[a]["inertia"]
        me = (
            ja
            if g.nodes[b]["kind"] == "ground"
            else ja * g.nodes[b]["inertia"] / (ja + g.nodes[b]["inertia"])
        )
    train.set(component, "damping", 2 * zeta * math.sqrt(d["stiffness"] * me))
