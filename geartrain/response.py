"""The forced-response (FRF) engine, shared by every train.

``q(omega) = (K - omega^2 M + i omega C)^-1 F(omega)`` (thesis Eq. 2.11), with
``F = (G + i omega G_rate) u`` from the excitation and every reported quantity
``y = (Cq + i omega Cv) q + (D + i omega D_rate) u`` (see :mod:`geartrain.channels`).

Two paths give the same numbers:

* **modal** (fast): for proportional damping, ``q = Phi diag(h_r) Phi^T F`` with
  ``h_r = 1 / (omega_r^2 - omega^2 + i omega c_r)``, vectorised over frequency as a few
  matrix products, straight into the requested outputs;
* **direct** (reference): a batched solve of the full system at every frequency,
  needed for non-proportional (element) damping.
"""

from __future__ import annotations

import csv
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

import numpy as np

from .assembly import assemble, element_groups
from .channels import build_channels
from .damping import ElementDamping, ModalDamping, resolve
from .errors import GearTrainWarning, ParameterError, TopologyError
from .excitation import Excitation
from .modes import RIGID_TOL, solve_modes
from .validation import check_number

KINDS = ("bearing_force", "mesh_force", "dte", "shaft_torque", "displacement")


def frequency_grid(frequencies=None, *, fmin=10.0, fmax=20000.0, points=1000) -> np.ndarray:
    """Frequencies in Hz: an explicit array, a ``(fmin, fmax, n)`` tuple, or the keywords.

    Tuples and keywords give ``n`` log-spaced points, ``fmin`` and ``fmax`` included.
    """
    if frequencies is not None and not (isinstance(frequencies, tuple) and len(frequencies) == 3):
        f = np.asarray(frequencies, dtype=float).ravel()
        if f.size == 0:
            raise ParameterError("frequencies: empty array")
        if not np.all(np.isfinite(f)) or np.any(f <= 0):
            raise ParameterError("frequencies must be finite and > 0 Hz")
        return f
    if frequencies is not None:
        fmin, fmax, points = frequencies
    fmin = check_number("frequency grid", "fmin", fmin)
    fmax = check_number("frequency grid", "fmax", fmax)
    if fmax < fmin:
        raise ParameterError(f"frequency grid: fmax ({fmax:g}) < fmin ({fmin:g})")
    if isinstance(points, bool) or not isinstance(points, (int, np.integer)) or points < 2:
        raise ParameterError(f"frequency grid: points must be an integer >= 2, got {points!r}")
    return np.geomspace(fmin, fmax, int(points))


@dataclass
class Response:
    """Complex frequency responses, labelled by component.

    Attributes
    ----------
    frequency_hz : ndarray, shape (n_f,)
    outputs : list of (kind, component, part)
        Label of each column of ``values``; ``kind`` is one of ``KINDS``. Bearing
        force parts are ``"loa"`` (global x) and ``"oloa"`` (global y); displacement
        parts are the coordinate (``"x"``, ``"y"``, ``"theta"``); others ``None``.
    values : ndarray, complex, shape (n_f, n_outputs)
    info : dict
        How it was computed (train, damping, method).
    """

    frequency_hz: np.ndarray
    outputs: list[tuple[str, str, str | None]]
    values: np.ndarray
    info: dict = field(default_factory=dict)

    def _column(self, kind: str, component: str, part: str | None = None) -> np.ndarray:
        try:
            return self.values[:, self.outputs.index((kind, component, part))]
        except ValueError:
            known = sorted({c for k, c, _ in self.outputs if k == kind})
            raise TopologyError(
                f"response has no {kind} for {component!r}"
                + (f" part {part!r}" if part else "")
                + f" (available: {known})"
            ) from None

    def components(self, kind: str) -> list[str]:
        """Components that have an output of ``kind``, in order."""
        seen = []
        for k, c, _ in self.outputs:
            if k == kind and c not in seen:
                seen.append(c)
        return seen

    def bearing_force(self, gear: str, part: str = "magnitude") -> np.ndarray:
        """Dynamic bearing force of ``gear``: complex ``"loa"``/``"oloa"`` parts, or the
        real ``"magnitude"`` ``sqrt(|F_loa|^2 + |F_oloa|^2)`` (Eqs. 2.12-2.14)."""
        if part == "magnitude":
            return np.hypot(
                np.abs(self._column("bearing_force", gear, "loa")),
                np.abs(self._column("bearing_force", gear, "oloa")),
            )
        if part not in ("loa", "oloa"):
            raise ParameterError(f"bearing force part must be loa, oloa or magnitude, got {part!r}")
        return self._column("bearing_force", gear, part)

    def bearing_force_sum(self) -> np.ndarray:
        """Sum of every gear's bearing-force magnitude (thesis Fig. 3.4)."""
        gears = self.components("bearing_force")
        return np.sum([self.bearing_force(g) for g in gears], axis=0)

    def mesh_force(self, mesh: str) -> np.ndarray:
        """Complex dynamic mesh force (Eq. 2.16)."""
        return self._column("mesh_force", mesh)

    def dte(self, mesh: str) -> np.ndarray:
        """Complex dynamic transmission error (Eq. 2.15)."""
        return self._column("dte", mesh)

    def shaft_torque(self, shaft: str) -> np.ndarray:
        return self._column("shaft_torque", shaft)

    def displacement(self, dof: str) -> np.ndarray:
        """Complex response of the DOF ``dof`` (e.g. ``"p1.x"``)."""
        node, _, coord = dof.rpartition(".")
        return self._column("displacement", node, coord)

    def to_dict(self) -> dict:
        """Magnitudes, in the CLI's JSON layout."""
        out: dict[str, Any] = {"frequency_hz": self.frequency_hz.tolist()}
        gears = self.components("bearing_force")
        if gears:
            out["bearing_force"] = {
                g: {p: np.abs(self.bearing_force(g, p)).tolist() for p in ("loa", "oloa", "magnitude")}
                for g in gears
            }
            out["bearing_force_sum"] = self.bearing_force_sum().tolist()
        for kind in ("mesh_force", "dte"):
            if self.components(kind):
                out[kind] = {m: np.abs(self._column(kind, m)).tolist() for m in self.components(kind)}
        return out

    def to_csv(self, path: str | Path) -> None:
        """One row per frequency; magnitude and phase (degrees) of every output."""
        header = ["frequency_hz"]
        for kind, comp, part in self.outputs:
            label = f"{kind}:{comp}" + (f":{part}" if part else "")
            header += [f"{label}:abs", f"{label}:phase_deg"]
        with open(path, "w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(header)
            mag, ph = np.abs(self.values), np.degrees(np.angle(self.values))
            for i, f in enumerate(self.frequency_hz):
                row = [repr(float(f))]
                for j in range(len(self.outputs)):
                    row += [repr(float(mag[i, j])), repr(float(ph[i, j]))]
                w.writerow(row)


def _select(outputs: list, request: Iterable[str] | None) -> np.ndarray:
    """Indices of the output channels a request names; errors name unknown components."""
    if request is None:
        return np.arange(len(outputs))
    if isinstance(request, str):
        request = [request]
    keep = []
    for item in request:
        kind, _, comp = str(item).partition(":")
        if kind not in KINDS:
            raise ParameterError(f"unknown output kind {kind!r}; expected one of {KINDS}")
        if kind == "displacement" and comp:
            node, _, coord = comp.rpartition(".")
            hits = [i for i, o in enumerate(outputs) if o == (kind, node, coord)]
        else:
            hits = [i for i, o in enumerate(outputs) if o[0] == kind and (not comp or o[1] == comp)]
        if comp and not hits:
            known = sorted({c for k, c, _ in outputs if k == kind})
            raise TopologyError(f"output {item!r}: no {kind} for {comp!r} (known: {known})")
        keep += [i for i in hits if i not in keep]
    return np.array(keep, dtype=np.intp)


def _is_proportional(Phi, C, tol=1e-9) -> tuple[bool, np.ndarray]:
    Cm = Phi.T @ C @ Phi
    diag = np.diag(Cm).copy()
    off = Cm - np.diag(diag)
    scale = max(np.abs(diag).max(), np.finfo(float).tiny)
    return bool(np.abs(off).max() <= tol * scale), diag


def frf(
    train,
    frequencies=None,
    *,
    damping: Any = 0.01,
    excitation: Excitation | None = None,
    outputs: Iterable[str] | None = None,
    method: str = "auto",
    rigid_tol: float = RIGID_TOL,
    chunk: int = 256,
) -> Response:
    """Frequency response of ``train`` to its harmonic excitation.

    Parameters
    ----------
    train : GearTrain
    frequencies : array, (fmin, fmax, n) or None
        Hz; a tuple or None gives log-spaced points, ends included (None: 10-20,000 Hz,
        1,000 points).
    damping : float, ModalDamping, RayleighDamping, ElementDamping or "element"
        A bare number is a modal damping ratio for every flexible mode.
    excitation : Excitation, optional
        Defaults to every mesh's own STE and friction (``F_f = mu k_m epsilon``).
    outputs : list of str, optional
        Kinds (``"bearing_force"``) or ``"kind:component"`` (``"mesh_force:p1-g1"``,
        ``"displacement:p1.x"``); default every output.
    method : {"auto", "modal", "direct"}
        ``"auto"`` takes the modal path whenever the damping is proportional.

    Examples
    --------
    >>> import geartrain as gt
    >>> r = gt.frf(gt.models.model_a(), (10, 20000, 200))
    >>> r.mesh_force("p1-g1").shape
    (200,)
    """
    if method not in ("auto", "modal", "direct"):
        raise ParameterError(f"method must be 'auto', 'modal' or 'direct', got {method!r}")
    f = frequency_grid(frequencies)
    model = resolve(damping)
    excitation = Excitation() if excitation is None else excitation
    train.validate()
    groups = model.element_params(element_groups(train))
    system = assemble(train, groups)
    ch = build_channels(groups, system.dofs)
    sel = _select(ch.outputs, outputs)
    u = excitation.amplitudes(train, ch.inputs, f)  # (n_f, n_in)

    lam, Phi, rigid = solve_modes(system.M, system.K, rigid_tol)
    w_max = np.sqrt(lam.max())
    if 2 * np.pi * f.max() > 10 * w_max:
        warnings.warn(
            f"frequencies up to {f.max():g} Hz reach far beyond the highest natural "
            f"frequency ({w_max / 2 / np.pi:.4g} Hz)",
            GearTrainWarning,
            stacklevel=2,
        )
    if isinstance(model, ModalDamping):
        c_modal = 2 * model.ratios(rigid) * np.sqrt(lam)
        C = system.M @ (Phi * c_modal) @ Phi.T @ system.M
        proportional = True
    else:
        C = system.C + model.mass_coefficient() * system.M
        proportional, c_modal = _is_proportional(Phi, C)
    if method == "modal" and not proportional:
        raise ParameterError(
            "method='modal' needs proportional damping; this element damping is not "
            "(use method='direct' or 'auto')"
        )
    use_modal = method == "modal" or (method == "auto" and proportional)

    iw = 1j * 2 * np.pi * f
    Cq, Cv, D, Dr = ch.Cq[sel], ch.Cv[sel], ch.D[sel], ch.D_rate[sel]
    if use_modal:
        h = 1.0 / (lam - (iw.imag**2)[:, None] + iw[:, None] * c_modal)  # (n_f, n_modes)
        fm = u @ (Phi.T @ ch.G).T + iw[:, None] * (u @ (Phi.T @ ch.G_rate).T)
        eta = h * fm
        CqPhi, CvPhi = Cq @ Phi, Cv @ Phi
        # A rigid-body mode strains no element (K phi = 0 makes every spring's stretch
        # vanish), so its element outputs are exactly zero; computed, they would be
        # rounding noise times the large rigid-body motion, swamping small stretches.
        strain = np.array([ch.outputs[i][0] != "displacement" for i in sel], dtype=bool)
        CqPhi[np.ix_(strain, rigid)] = 0.0
        CvPhi[np.ix_(strain, rigid)] = 0.0
        Y = eta @ CqPhi.T + iw[:, None] * (eta @ CvPhi.T)
    else:
        F = u @ ch.G.T + iw[:, None] * (u @ ch.G_rate.T)
        Y = np.empty((len(f), len(sel)), dtype=complex)
        for s in range(0, len(f), chunk):
            w = iw[s : s + chunk]
            A = system.K - (w.imag**2)[:, None, None] * system.M + w[:, None, None] * C
            q = np.linalg.solve(A, F[s : s + chunk, :, None])[..., 0]
            Y[s : s + chunk] = q @ Cq.T + w[:, None] * (q @ Cv.T)
    Y = Y + u @ D.T + iw[:, None] * (u @ Dr.T)
    info = {
        "train": train.name,
        "damping": repr(model),
        "method": "modal" if use_modal else "direct",
    }
    if isinstance(model, ElementDamping) and not np.any(C):
        info["note"] = "element damping requested but no element carries damping"
    return Response(f, [ch.outputs[i] for i in sel], Y, info)
