"""Harmonic excitation at each mesh and body: amplitudes of the input channels.

Every excitation is a complex amplitude per frequency; excitations superpose, and each
can be switched on alone:

* **STE** ``epsilon`` along each mesh's LOA (Eq. 2.1): the mesh's own ``ste`` by
  default, or a constant or a function of frequency (Hz) for every mesh or per mesh;
* **sliding friction** along each mesh's OLOA, equal and opposite on the two gears:
  ``F_f = mu k_m epsilon`` (Eq. 2.2, the default reading ``friction_load="ste"``) or
  ``F_f = mu W`` with a given normal load ``W`` (``friction_load="normal"``); it is in
  phase with the STE;
* **torque** on any inertia node or gear (motor or load torque fluctuation), which the
  thesis left out.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .errors import ParameterError, TopologyError

Amplitude = float | complex | Callable[[np.ndarray], Any]


def _amplitude(where: str, value: Any, f_hz: np.ndarray, *, nonneg: bool) -> np.ndarray:
    """Evaluate a constant or a function of frequency; check it is finite."""
    if callable(value):
        try:
            out = np.asarray(value(f_hz))
        except Exception as err:  # the user's function failed: say which one
            raise ParameterError(f"{where}: the amplitude function raised {err!r}") from err
        out = np.broadcast_to(out, f_hz.shape) if out.ndim == 0 else out
        if out.shape != f_hz.shape:
            raise ParameterError(
                f"{where}: the amplitude function returned shape {out.shape}, "
                f"expected {f_hz.shape} (one value per frequency)"
            )
    else:
        if isinstance(value, bool) or not isinstance(value, numbers.Number):
            raise ParameterError(
                f"{where} must be a number or a function of frequency, got {value!r}"
            )
        out = np.full(f_hz.shape, value, dtype=complex)
    if not np.all(np.isfinite(out)):
        raise ParameterError(f"{where} must be finite, got non-finite values")
    if nonneg and np.isrealobj(out) and np.any(out < 0):
        raise ParameterError(f"{where} must be >= 0")
    return out.astype(complex)


@dataclass
class Excitation:
    """Which excitations act, and how large they are.

    Parameters
    ----------
    ste : bool, number, callable or mapping
        ``True``: each mesh's own ``ste``. ``False``: no STE. A number or a function
        ``f(f_hz) -> array``: that amplitude at every mesh. A mapping
        ``{mesh: amplitude}``: per-mesh values; meshes not named keep their own ``ste``.
    friction : bool or mapping
        ``True``: each mesh's own ``friction`` coefficient. ``False``: no friction.
        ``{mesh: mu}``: per-mesh coefficients; the others keep their own.
    friction_load : {"ste", "normal"}
        ``"ste"``: ``F_f = mu k_m epsilon`` (Eq. 2.2); ``"normal"``: ``F_f = mu W``.
    normal_load : float or mapping, optional
        ``W`` for ``friction_load="normal"``, one value or ``{mesh: W}`` for every mesh.
    torque : mapping
        ``{node: amplitude}``: harmonic torque on an inertia node or a gear, in the
        node's positive rotation sense.
    ste_load : bool
        Whether the STE loads its mesh along the LOA. ``False`` keeps the STE only as
        the size of the friction force ``mu k_m epsilon``: friction alone.
    """

    ste: Any = True
    friction: Any = True
    friction_load: str = "ste"
    normal_load: Any = None
    torque: Mapping[str, Amplitude] = field(default_factory=dict)
    ste_load: bool = True

    @classmethod
    def ste_only(cls) -> Excitation:
        """The meshes' own STE, no friction."""
        return cls(ste=True, friction=False)

    @classmethod
    def friction_only(cls) -> Excitation:
        """Friction from the meshes' own mu and STE, without the STE's own LOA load."""
        return cls(ste=True, friction=True, ste_load=False)

    def is_constant(self) -> bool:
        """True when no amplitude is a function of frequency."""
        values = [self.ste, self.normal_load, self.torque]
        flat = []
        for v in values:
            flat += list(v.values()) if isinstance(v, Mapping) else [v]
        return not any(callable(v) for v in flat)

    def amplitudes(
        self, train, inputs: list[tuple[str, str, str]], f_hz: np.ndarray, mesh_attrs=None
    ) -> np.ndarray:
        """Channel amplitudes ``u``, shape ``(n_f, n_inputs)``, for ``train``.

        ``mesh_attrs`` (``{mesh: attributes}``) replaces the meshes' own attributes
        (``ste``, ``friction``, ``stiffness``): a study's variant of the train."""
        if self.friction_load not in ("ste", "normal"):
            raise ParameterError(
                f"excitation: friction_load must be 'ste' or 'normal', got {self.friction_load!r}"
            )
        meshes = {d["name"]: d for _, _, d in train.iter_meshes()}
        if mesh_attrs is not None:
            meshes = {m: mesh_attrs.get(m, d) for m, d in meshes.items()}
        self._check_names("ste", self.ste, meshes)
        self._check_names("friction", self.friction, meshes)
        self._check_names("normal_load", self.normal_load, meshes)
        for node in self.torque:
            if node not in train.graph or train.graph.nodes[node]["kind"] == "ground":
                raise TopologyError(
                    f"excitation: torque on unknown node {node!r} (known: {train.bodies})"
                )

        eps = {m: self._ste(m, d, f_hz) for m, d in meshes.items()}
        u = np.zeros((len(f_hz), len(inputs)), dtype=complex)
        for j, (_, name, inp) in enumerate(inputs):
            if inp == "ste":
                u[:, j] = eps[name] if self.ste_load else 0.0
            elif inp == "friction":
                u[:, j] = self._friction_force(name, meshes[name], eps[name], f_hz)
            elif inp == "torque" and name in self.torque:
                u[:, j] = _amplitude(
                    f"excitation: torque on {name!r}", self.torque[name], f_hz, nonneg=False
                )
        return u

    @staticmethod
    def _check_names(what, value, meshes):
        if isinstance(value, Mapping):
            for m in value:
                if m not in meshes:
                    raise TopologyError(
                        f"excitation: {what} given for unknown mesh {m!r} (meshes: {list(meshes)})"
                    )

    def _ste(self, mesh: str, d: dict, f_hz) -> np.ndarray:
        value = self.ste
        if isinstance(value, Mapping):
            value = value.get(mesh, True)
        if value is True:
            value = d["ste"]
        elif value is False:
            value = 0.0
        return _amplitude(f"excitation: ste of mesh {mesh!r}", value, f_hz, nonneg=True)

    def _friction_force(self, mesh: str, d: dict, eps: np.ndarray, f_hz) -> np.ndarray:
        mu = self.friction
        if isinstance(mu, Mapping):
            mu = mu.get(mesh, True)
        if mu is False:
            return np.zeros_like(eps)
        mu = d["friction"] if mu is True else mu
        where = f"excitation: friction coefficient of mesh {mesh!r}"
        if (
            isinstance(mu, bool)
            or not isinstance(mu, numbers.Real)
            or not math.isfinite(mu)
            or mu < 0
        ):
            raise ParameterError(f"{where} must be a finite number >= 0, got {mu!r}")
        if self.friction_load == "ste":
            return mu * d["stiffness"] * eps
        w = self.normal_load
        if isinstance(w, Mapping):
            if mesh not in w:
                raise ParameterError(f"excitation: normal_load missing for mesh {mesh!r}")
            w = w[mesh]
        if w is None:
            raise ParameterError(
                "excitation: friction_load='normal' needs normal_load (W per mesh)"
            )
        return mu * _amplitude(f"excitation: normal_load of mesh {mesh!r}", w, f_hz, nonneg=True)
