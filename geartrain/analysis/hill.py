"""Periodic steady state of the linear time-varying train: harmonic balance (Hill's method).

The train with varying mesh stiffness (:mod:`geartrain.numeric.parametric`)::

    M q'' + C q' + (K_0 + sum_e rho_e(f_e t) K_e) q = F(t)

driven by harmonic inputs (each mesh's STE at its mesh harmonics, torque ripples at
any shaft order) has, where it is stable, one steady response: periodic in the common
fundamental ``f_0`` of its meshes (``f_e = p_e f_0``, integers ``p_e``) when every input
is at a harmonic of ``f_0``, and otherwise a sum of lines ``f_x + k f_0`` around each
input frequency ``f_x`` (the sidebands). Writing the response to the complex input
``u exp(i 2 pi f_x t)`` as ``q(t) = sum_k Q_k exp(i omega_k t)``, ``omega_k = 2 pi (s +
k f_0)`` over ``k = -H ... H`` (``s`` the input frequency modulo ``f_0``), balancing
each harmonic gives Hill's block system::

    D_k Q_k + sum_e sum_j (c^e_{k-j} - delta_kj) K_e Q_j = F_k,
    D_k = K - omega_k^2 M + i omega_k C

with ``c^e_l`` the Fourier coefficients of ``rho_e`` (:meth:`Variation.harmonics`,
non-zero only at multiples of ``p_e``) and the mean stiffness ``K`` on the block
diagonal. The real response to a real input is the real part (the system is real).

**Low-rank solve.** ``K_e`` has the rank of its element (1 for a spur mesh: ``k b
b^T``), so with ``K_e = B_e diag(lambda_e) B_e^T`` the coupling acts only on the
element coordinates ``z = B^T q``: ``Q_k = D_k^-1 (F_k - B (Delta z)_k)`` and
``(I + R Delta) z = B^T D^-1 F`` with ``R_k = B^T D_k^-1 B``, the receptances between
the varying elements. The dense solve has ``r (2 H + 1)`` unknowns (``r`` the summed
ranks), not ``n (2 H + 1)``.

**Inputs.** The load is ``F = G u + G_rate u'`` (:mod:`geartrain.numeric.channels`); the
elastic load ``G_V`` of a varying element's inputs (its STE) scales with ``rho_e``, so
an STE at mesh harmonic ``h`` loads every harmonic ``h + l p_e``. Friction (applied
work) and the element's own damping load do not scale. A hunting line (a contact STE
with pitch deviations, ``Fraction(q, L)`` of the mesh frequency) is an input off the
harmonics: its class ``q mod L`` is a group of its own, shifted by ``(q mod L) / L``
(``docs/contact.md``, *Hunting orders in the dynamics*).

**Outputs.** ``y = Cq q + Cv q' + D u + D_rate u'``; the elastic part ``Cq q + D u`` of a
varying element's force rows (its mesh force ``rho k (delta - epsilon)``) is multiplied
by ``rho_e(t)``, its damping part is not. Displacements and DTE are not scaled.

**Truncation.** ``H`` is doubled until the reported lines (``orders`` mesh orders) change
by at most ``tol`` relative to each output's largest line (module constant
:data:`TOL`); the result is the larger solve, and ``truncation_error`` the last change.
``harmonics=H`` fixes ``H`` (the error estimate is then the change from ``H // 2``).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, ClassVar

import numpy as np

from geartrain.analysis.damping import damping_matrix, resolve
from geartrain.analysis.excitation import Excitation, refuse_unmodelled
from geartrain.analysis.floquet import warn_if_unstable
from geartrain.analysis.harmonic import _requested_kinds, _select
from geartrain.analysis.modes import RIGID_TOL, check_rigid_tol, eigensolution
from geartrain.analysis.orders import hunting_lines, hunting_series, input_series, series_orders
from geartrain.analysis.response import Response
from geartrain.analysis.results import Result, peaks, table
from geartrain.components import input_role
from geartrain.errors import ParameterError, TopologyError
from geartrain.model.beam_shafts import input_body
from geartrain.model.train import GearTrain
from geartrain.numeric.assembly import assemble, frozen
from geartrain.numeric.parametric import parametric
from geartrain.numeric.spin import refuse_rotating_damping, spinning_gyroscopic
from geartrain.quantities.memory import require
from geartrain.quantities.progress import stage
from geartrain.quantities.speeds import check_rpm

#: Default relative change of the reported lines between ``H`` and ``2 H`` accepted.
TOL = 1e-6

#: The first truncation tried (harmonics of the fundamental, each side).
START_HARMONICS = 16

#: The largest truncation the doubling may reach.
MAX_HARMONICS = 8192

#: Mesh orders reported by default.
ORDERS = 10

#: Frequency ratios of the meshes must be fractions with at most this denominator
#: (within :data:`RATIO_TOL`): otherwise their stiffness is not periodic in any
#: practical fundamental.
MAX_DENOMINATOR = 64
RATIO_TOL = 1e-9

#: Harmonics each side solved exactly as the preconditioner of the Hill system's GMRES:
#: those up to 1.5 times the highest natural frequency, at least CENTRAL, at most
#: CENTRAL_MAX.
CENTRAL = 24
CENTRAL_MAX = 1024

#: Relative residual the GMRES solve of the Hill system reaches, in at most so many steps.
GMRES_TOL = 1e-13
GMRES_STEPS = 100

#: An eigenvalue of an element's stiffness below this fraction of its largest is zero.
RANK_TOL = 1e-12


def _fundamental(freqs: dict[str, float]) -> tuple[float, dict[str, int]]:
    """The common fundamental of frequencies (per rpm) and each one's multiple of it."""
    ref_name = max(freqs, key=lambda m: freqs[m])
    ref = freqs[ref_name]
    fracs = {}
    for m, f in freqs.items():
        q = Fraction(f / ref).limit_denominator(MAX_DENOMINATOR)
        if abs(float(q) - f / ref) > RATIO_TOL * (f / ref):
            raise ParameterError(
                f"periodic: the frequencies of {ref_name!r} ({ref:.9g}) and {m!r} ({f:.9g}, "
                f"per rpm) have no common fundamental: their ratio {f / ref:.12g} is no "
                f"fraction with a denominator up to {MAX_DENOMINATOR} (incommensurate, or "
                "periodic only over so many mesh cycles that harmonic balance would need "
                "too many harmonics)"
            )
        fracs[m] = q
    lcm = 1
    for q in fracs.values():
        lcm = lcm * q.denominator // math.gcd(lcm, q.denominator)
    n = {m: int(q * lcm) for m, q in fracs.items()}
    g = 0
    for v in n.values():
        g = math.gcd(g, v)
    return ref * g / lcm, {m: v // g for m, v in n.items()}


def _check_torque(torque, bodies: list[str]) -> dict[str, dict[float, complex]]:
    """``{node: {shaft order: amplitude}}``, checked."""
    if torque is None:
        return {}
    if not isinstance(torque, Mapping):
        raise ParameterError(
            f"periodic: torque must be {{node: {{shaft order: amplitude}}}}, got {torque!r}"
        )
    out = {}
    for node, lines in torque.items():
        if node not in bodies:
            raise TopologyError(f"periodic: torque on unknown node {node!r} (known: {bodies})")
        if not isinstance(lines, Mapping):
            raise ParameterError(
                f"periodic: torque on {node!r} must be {{shaft order: amplitude}}, got {lines!r}"
            )
        per = {}
        for order, amp in lines.items():
            ok = isinstance(order, numbers.Real) and not isinstance(order, bool)
            if not (ok and math.isfinite(order) and order > 0):
                raise ParameterError(
                    f"periodic: torque on {node!r}: shaft order must be a finite number > 0, "
                    f"got {order!r}"
                )
            if isinstance(amp, bool) or not isinstance(amp, numbers.Number):
                raise ParameterError(
                    f"periodic: torque on {node!r} at order {order:g} must be a number, got {amp!r}"
                )
            if not np.isfinite(complex(amp)):
                raise ParameterError(
                    f"periodic: torque on {node!r} at order {order:g} must be finite, got {amp!r}"
                )
            per[float(order)] = complex(amp)
        out[node] = per
    return out


def _check_orders_of(excitation) -> dict[int, Excitation]:
    """``excitation`` as ``{mesh order: Excitation}`` (an Excitation alone: order 1)."""
    if excitation is None:
        excitation = Excitation()
    if isinstance(excitation, Excitation):
        excitation = {1: excitation}
    if not isinstance(excitation, Mapping):
        raise ParameterError(
            f"periodic: excitation must be an Excitation or {{mesh order: Excitation}}, "
            f"got {excitation!r}"
        )
    out = {}
    for h, exc in excitation.items():
        if isinstance(h, Fraction) and h.denominator == 1:
            h = int(h)
        hunting = isinstance(h, Fraction) and h > 0  # a hunting order q / L
        if not hunting and (isinstance(h, bool) or not isinstance(h, numbers.Integral) or h < 1):
            raise ParameterError(
                "periodic: mesh orders are whole numbers >= 1 or hunting orders "
                f"Fraction(q, L) > 0, got {h!r}"
            )
        if not isinstance(exc, Excitation):
            raise ParameterError(
                f"periodic: the excitation of mesh order {h} must be an Excitation, got {exc!r}"
            )
        if exc.torque:
            raise ParameterError(
                "periodic: a torque in an Excitation has no frequency of its own here; give "
                "torque ripples as torque={node: {shaft order: amplitude}}"
            )
        refuse_unmodelled(exc, "periodic", "the periodic state")
        h = h if hunting else int(h)
        out[h] = dataclasses.replace(exc, harmonic=h)
    return out


@dataclass(repr=False)
class PeriodicResponse(Result):
    """The periodic (or quasi-periodic) steady state of a time-varying train
    (:func:`periodic`).

    Attributes
    ----------
    train, input : str
    rpm : float
        Speed of the input body.
    fundamental_hz : float
        The common fundamental ``f_0`` of the meshes (Hz).
    mesh_hz : dict
        ``{mesh: frequency}`` of the meshes that vary or are excited.
    spectrum : Response
        The lines: ``frequency_hz`` ascending (0 Hz, the mean, first when present) and
        the one-sided complex amplitude of every output at each, so that
        ``y(t) = sum_lines Re(Y exp(i 2 pi f t))``.
    harmonics : int
        The truncation ``H`` (harmonics of ``f_0`` each side of every input frequency).
    truncation_error : float
        The truncation estimate: without ``orders``, the largest change (RMS over a
        period) of an output's waveform between ``H // 2`` and ``H`` harmonics (a
        line missing from the smaller balance counts as its whole amplitude), against
        the output's range (the forces of varying meshes, which jump with a
        piecewise-constant stiffness, left out);
        with ``orders``, the largest change of a reported line, relative to its
        output's largest line.
    tol : float or None
        The tolerance ``H`` was chosen for (None when ``harmonics`` was given).
    damping : str
        The damping it was computed with, as text.
    units : str
        The unit system of the amplitudes (the train's).
    varying : list of str
        The elements whose stiffness varies over their mesh cycle.

    The lines are complex amplitudes (:meth:`mesh_force`, ``spectrum.values``);
    :meth:`bearing_force` gives real magnitudes. ``print()`` shows each output's largest
    line (:meth:`summary`).
    """

    train: str
    input: str
    rpm: float
    fundamental_hz: float
    mesh_hz: dict[str, float]
    spectrum: Response
    harmonics: int
    truncation_error: float
    tol: float | None
    damping: str = ""
    units: str = ""
    varying: list[str] = field(default_factory=list)

    drawer: ClassVar[str] = "lines"
    arrays: ClassVar[tuple[str, ...]] = ("frequency_hz", "orders")

    def _title(self) -> str:
        return (
            f"{self.train!r}, {self.input!r} at {self.rpm:g} rpm, f_0 = "
            f"{self.fundamental_hz:.6g} Hz, {len(self.frequency_hz)} lines x "
            f"{len(self.outputs)} outputs (spectrum.values {self.spectrum.values.shape}), "
            f"H = {self.harmonics}, units {self.units or '?'}"
        )

    def summary(self) -> str:
        """The periodic state and, per mesh force, DTE and bearing force (magnitude),
        its largest line: amplitude, frequency and order ``f / f_0``.

        Returns
        -------
        str
        """
        sp = self.spectrum
        curves, units = {}, {}
        for kind, label in (("mesh_force", "mesh force"), ("dte", "DTE")):
            for c in sp.components(kind):
                curves[f"{label} {c}"] = np.abs(sp.output(kind, c))
                units[f"{label} {c}"] = sp.unit(kind)
        for g in sp.components("bearing_force"):
            curves[f"bearing force {g}"] = sp.bearing_force(g)
            units[f"bearing force {g}"] = sp.unit("bearing_force")
        rows = []
        for row in peaks(curves, self.frequency_hz, units):
            y = curves[row[0]]
            i = int(np.argmax(y)) if y.size else 0
            rows.append(row[:3] + [f"{self.orders[i]:.4g}" if y.size else "-"] + row[3:])
        head = (
            f"{self.train}: periodic state, {self.input!r} at {self.rpm:g} rpm, f_0 = "
            f"{self.fundamental_hz:.6g} Hz, H = {self.harmonics} (truncation error "
            f"{self.truncation_error:.2g}), damping {self.damping}"
        )
        heads = ["output", "largest line", "at (Hz)", "order", "unit"]
        return head + "\n" + table(heads, rows, left=(0, 4))

    @property
    def frequency_hz(self) -> np.ndarray:
        """The lines' frequencies, Hz, ascending (those of :attr:`spectrum`)."""
        return self.spectrum.frequency_hz

    @property
    def outputs(self) -> list:
        """The outputs' labels ``(kind, component, part)``, as :attr:`spectrum` has them."""
        return self.spectrum.outputs

    @property
    def orders(self) -> np.ndarray:
        """Each line's frequency in fundamentals ``f / f_0``."""
        return self.spectrum.frequency_hz / self.fundamental_hz

    def mesh_force(self, mesh: str) -> np.ndarray:
        """Complex amplitude of the dynamic mesh force of ``mesh`` at every line.

        Parameters
        ----------
        mesh : str
            The mesh's name.

        Returns
        -------
        ndarray, complex, shape (n_lines,)
            One-sided amplitudes at :attr:`frequency_hz`, in the train's force unit.
        """
        return self.spectrum.mesh_force(mesh)

    def bearing_force(self, bearing: str) -> np.ndarray:
        """Bearing force magnitude ``sqrt(|F_x|^2 + |F_y|^2)`` at every line.

        Parameters
        ----------
        bearing : str
            The bearing's name (a gear's, for its bearing to ground).

        Returns
        -------
        ndarray, shape (n_lines,)
            Real magnitudes at :attr:`frequency_hz`, in the train's force unit.
        """
        return self.spectrum.bearing_force(bearing)

    def line(self, frequency_hz: float) -> int:
        """Index of the line nearest ``frequency_hz``.

        Parameters
        ----------
        frequency_hz : float
            A frequency, Hz.

        Returns
        -------
        int
            The index into :attr:`frequency_hz` (and the lines of every output).
        """
        return int(np.argmin(np.abs(self.frequency_hz - frequency_hz)))

    def time_series(self, t) -> np.ndarray:
        """Every output at times ``t`` (s): ``y(t) = sum Re(Y exp(i 2 pi f t))``.

        Parameters
        ----------
        t : array_like, shape (n_t,)
            Times, s (finite; any range: the state is periodic).

        Returns
        -------
        ndarray, shape (n_t, n_outputs), real
            Column ``j`` is output ``outputs[j]``, in the train's units.
        """
        t = np.asarray(t, dtype=float)
        if t.ndim != 1 or not np.all(np.isfinite(t)):
            raise ParameterError("time_series: t must be a 1-D array of finite times (s)")
        phase = np.exp(2j * np.pi * t[:, None] * self.frequency_hz[None, :])
        return (phase @ self.spectrum.values).real

    def to_dict(self) -> dict:
        """Plain data (JSON): ``frequency_hz``, ``orders`` (``f / f_0``), and per output
        ``{"kind", "component", "part", "amplitude", "phase_deg"}`` (``y = amplitude
        cos(2 pi f t + phase)``), with ``train``, ``input``, ``rpm``, ``fundamental_hz``,
        ``mesh_hz``, ``harmonics``, ``truncation_error``, ``tol``, ``damping`` and
        ``units``; ``bearing_force`` (``{gear: {"x", "y", "magnitude": [...]}}``, the
        amplitude of each part at every line, as every JSON with bearing forces has
        them), when bearing forces are reported.

        Returns
        -------
        dict
        """
        Y = self.spectrum.values
        outs = []
        for i, (kind, comp, part) in enumerate(self.outputs):
            outs.append(
                {
                    "kind": kind,
                    "component": comp,
                    "part": part,
                    "amplitude": np.abs(Y[:, i]).tolist(),
                    "phase_deg": np.degrees(np.angle(Y[:, i])).tolist(),
                }
            )
        return {
            "train": self.train,
            "input": self.input,
            "rpm": self.rpm,
            "fundamental_hz": self.fundamental_hz,
            "mesh_hz": dict(self.mesh_hz),
            "varying": list(self.varying),
            "frequency_hz": self.frequency_hz.tolist(),
            "orders": self.orders.tolist(),
            "harmonics": self.harmonics,
            "truncation_error": self.truncation_error,
            "tol": self.tol,
            "damping": self.damping,
            "outputs": outs,
            **self._bearing_forces(),
            "units": {
                "system": self.units,
                "frequency_hz": "Hz",
                "rpm": "rpm of the input body",
                "orders": "1 (frequency / fundamental_hz)",
                "amplitude": f"the output's unit in [{self.units}] (forces, lengths, radians)",
                "phase_deg": "degrees, y = amplitude cos(2 pi f t + phase)",
            }
            | ({"bearing_force": self.spectrum.unit("bearing_force")} if self._gears() else {}),
        }

    def _gears(self) -> list[str]:
        return self.spectrum.components("bearing_force")

    def _bearing_forces(self) -> dict:
        """``{"bearing_force": {gear: {part: amplitudes}}}`` (x, y, loa and oloa where
        known, and the magnitude) at every line, or nothing without bearing forces."""
        out = {}
        for g in self._gears():
            parts = {p: v.tolist() for p, v in self.spectrum.bearing_force_parts(g).items()}
            parts["magnitude"] = self.spectrum.bearing_force(g).tolist()
            out[g] = parts
        return {"bearing_force": out} if out else {}


class HillSystem:
    """A train prepared for periodic steady states (everything that does not depend on
    the speed): the reduced matrices, the damping, the channels and the low-rank
    factors of the varying elements.

    Parameters
    ----------
    train : GearTrain
    damping : float, ModalDamping, RayleighDamping, ElementDamping or "element"
        As for :func:`geartrain.frf`: a bare number is a modal damping ratio of the
        mean system, ``C = M Phi diag(2 zeta omega_r) Phi^T M``.
    outputs : list of str, optional
        As for :func:`geartrain.frf`.
    rigid_tol : float
    """

    def __init__(self, train, *, damping: Any = 0.01, outputs=None, rigid_tol: float = RIGID_TOL):

        if not isinstance(train, GearTrain):
            raise ParameterError(f"train must be a GearTrain, got {type(train).__name__} {train!r}")
        train = train.snapshot()  # read once; its groups and assembly are cached on it
        self.damping = damping = resolve(damping)
        check_rigid_tol(rigid_tol)
        self.train = train
        self.P = P = parametric(train, _requested_kinds(outputs))
        # the meshes' STE series (ste_orders, typed or from the teeth): each order h's
        # own term a_h exp(-i phi_h) is that input's amplitude at mesh harmonic h, as
        # gt.frf reads it (docs/contact.md, *The STE in the time domain*)
        self.series = input_series(train, P.channels.inputs)
        # and their hunting lines (pitch deviations): Fraction(q, L) orders, each a line
        # (q / L) f_m, which the balance takes as a shifted group (input_lines)
        self.hunting = hunting_series(train, P.channels.inputs)
        ch = P.channels
        sel = _select(ch.outputs, outputs)
        self.outputs = [ch.outputs[i] for i in sel]
        T = P.T
        # the mean system's modes as every time-invariant analysis has them (refined,
        # rigid-body modes counted from the elements), on the reduced coordinates
        lam, Phi, rigid = eigensolution(assemble(train), rigid_tol)
        if not np.array_equal(T, np.eye(len(T))):
            Phi = np.linalg.lstsq(T, Phi, rcond=None)[0]
        self.rigid_shapes = Phi[:, rigid]
        self.lam_max = float(lam.max()) if lam.size else 1.0
        self.C = damping_matrix(damping, P.M, P.K, P.C, (Phi, lam, rigid))
        # the modal path where the damping is proportional (as gt.frf decides)
        Cm = Phi.T @ self.C @ Phi
        cr = np.diag(Cm).copy()
        off = np.abs(Cm - np.diag(cr)).max(initial=0.0)
        proportional = off <= 1e-9 * max(np.abs(cr).max(initial=0.0), np.finfo(float).tiny)
        self.modal = (Phi, lam, cr, rigid) if proportional else None
        # a 3-D train's spinning rotors: Omega G per unit input speed (steady_state
        # sets it for its input; the direct path then adds it at each speed)
        self.G_spin = None
        G_rate, Cv, D_rate = ch.damped_by(damping.element, damping.beta)
        self.inputs = ch.inputs
        self.defaults, self.phases = ch.defaults, ch.phases
        varying_cols = np.zeros(len(ch.inputs), dtype=bool)
        for e in P.elements:
            varying_cols[e.inputs] = True
        self.GV = T.T @ np.where(varying_cols[None, :], ch.G_V, 0.0)  # scales with rho
        self.Gc = T.T @ ch.G - self.GV  # does not
        self.Grate = T.T @ G_rate
        self.Cq = ch.Cq[sel] @ T
        self.Cv = np.zeros_like(self.Cq) if Cv is None else Cv[sel] @ T
        self.D, self.D_rate = ch.D[sel], D_rate[sel]
        row_of = {int(j): i for i, j in enumerate(sel)}
        self.force_rows = [
            np.array([row_of[int(j)] for j in e.forces if int(j) in row_of], dtype=int)
            for e in P.elements
        ]
        self.input_cols = [np.asarray(e.inputs, dtype=int) for e in P.elements]
        # each varying element's stiffness as B diag(lambda) B^T (its rank: 1 for a mesh)
        Bs, ls, owner = [], [], []
        for i, e in enumerate(P.elements):
            w, V = np.linalg.eigh(e.K)
            keep = np.abs(w) > RANK_TOL * max(np.abs(w).max(), np.finfo(float).tiny)
            Bs.append(V[:, keep])
            ls.append(w[keep])
            owner += [i] * int(keep.sum())
        n = P.n
        self.B = np.concatenate(Bs, axis=1) if Bs else np.zeros((n, 0))
        self.lam = np.concatenate(ls) if ls else np.zeros(0)
        self.owner = np.array(owner, dtype=int)
        self.varying = [e.name for e in P.elements]
        self.PB = Phi.T @ self.B  # the elements' coordinates in the modes
        # a rigid-body mode strains no element: its element outputs are exactly zero
        # (as gt.frf has them), not rounding noise times a large rigid motion
        strain = np.array([o[0] != "displacement" for o in self.outputs], dtype=bool)
        no_strain = strain[:, None] & rigid[None, :]
        self.CqPhi = np.where(no_strain, 0.0, self.Cq @ Phi)
        self.CvPhi = np.where(no_strain, 0.0, self.Cv @ Phi)

    # -- frequencies -------------------------------------------------------------------

    def frequencies(self, input: str, excited: list[str]) -> tuple[float, dict[str, int], dict]:
        """``(f_0 per rpm, {mesh: p}, {mesh: f per rpm})`` over the varying meshes and
        the excited ones ``excited``."""
        if not isinstance(input, str) or input not in self.train.bodies:
            raise TopologyError(
                f"periodic: train {self.train.name!r}: unknown input body {input!r} (bodies: "
                f"{', '.join(repr(b) for b in self.train.bodies)})"
            )
        unit = self.train.speeds(input=input, rpm=1.0).mesh_hz
        per_rpm = {}
        for m in list(self.varying) + [m for m in excited if m not in self.varying]:
            hz = unit.get(m)
            if hz is None or hz == 0:
                raise TopologyError(
                    f"periodic: train {self.train.name!r}: mesh {m!r} "
                    + ("varies over its mesh cycle" if m in self.varying else "is excited")
                    + ", but its mesh frequency is unknown (or zero): give its gears `teeth`"
                )
            per_rpm[m] = hz
        if not per_rpm:  # torque ripples on constant meshes: any fundamental serves
            per_rpm = {m: hz for m, hz in unit.items() if hz} or {input: 1.0 / 60.0}
        f0, p = _fundamental(per_rpm)
        return f0, p, per_rpm

    # -- inputs ------------------------------------------------------------------------

    def input_lines(self, rpm, f0, p, per_rpm, orders: dict[int, Excitation], torque):
        """The complex inputs, grouped by their frequency modulo ``f_0``:
        ``{shift_hz: {index: u}}`` with the input ``u exp(i 2 pi (shift + index f_0) t)``."""
        groups: dict[float, dict[int, np.ndarray]] = {}
        n_in = len(self.inputs)
        comps = [c for _, c, _ in self.inputs]
        shifts: dict[Fraction, float] = {}  # a hunting line's shift (fundamentals) -> Hz
        for h, exc in orders.items():
            mult = {m: h * p[m] for m in p}
            fs = sorted({mult[m] for m in mult})
            f_hz = np.array([float(f) for f in fs]) * f0 * rpm
            u_all = exc.amplitudes(
                self.inputs, self.defaults, f_hz, self.phases, self.series, self.hunting
            )
            for j in range(n_in):
                col = u_all[:, j]
                if not np.any(col):
                    continue
                if comps[j] not in mult:
                    kind, comp, inp = self.inputs[j]
                    raise TopologyError(
                        f"periodic: {kind} {comp!r}: its {inp} is excited, but it has no "
                        "mesh frequency (give its gears `teeth`, or set it to 0)"
                    )
                m = mult[comps[j]]
                key, idx = 0.0, m
                if isinstance(m, Fraction) and m.denominator != 1:
                    # a hunting line (q / L) f_m = (shift + idx) f_0: the lines of one
                    # class q mod L couple through a mesh-periodic stiffness only among
                    # themselves, a balance of their own (docs/contact.md)
                    idx = math.floor(m)
                    key = shifts.setdefault(m - idx, float(m - idx) * f0 * rpm)
                u = groups.setdefault(key, {}).setdefault(int(idx), np.zeros(n_in, complex))
                u[j] += col[fs.index(m)]
        for node, lines in torque.items():
            j = self.inputs.index(
                next(i for i in self.inputs if i[1] == node and input_role(i[0], i[2]) == "torque")
            )
            f0_hz = f0 * rpm
            for order, amp in lines.items():
                f = order * rpm / 60.0
                idx = math.floor(f / f0_hz + 1e-9)
                s = f - idx * f0_hz
                if s < 1e-9 * f0_hz or f0_hz - s < 1e-9 * f0_hz:
                    idx, s = int(round(f / f0_hz)), 0.0
                key = min((k for k in groups if abs(k - s) <= 1e-9 * f0_hz), default=s)
                u = groups.setdefault(key, {}).setdefault(idx, np.zeros(n_in, complex))
                u[j] += amp
        return groups

    # -- the Hill solve ----------------------------------------------------------------

    def _coefficients(self, p, L: int) -> np.ndarray:
        """``c^e_l`` for ``l = -L ... L`` (fundamentals) of every element, ``(E, 2 L + 1)``."""
        out = np.zeros((len(self.P.elements), 2 * L + 1), dtype=complex)
        for i, e in enumerate(self.P.elements):
            pe = p[e.name]
            lmax = L // pe
            c = e.variation.harmonics(lmax)
            idx = np.arange(lmax + 1) * pe
            out[i, L + idx] = c
            out[i, L - idx] = np.conj(c)
        return out

    def solve(self, rpm, f0, p, shift, U: dict[int, np.ndarray], H: int):
        """Response harmonics ``k = -H ... H`` at ``omega_k = 2 pi (shift + k f_0)`` to the
        complex inputs ``U`` (``{index: u}``): ``(omega, Y)`` with ``Y`` of shape
        ``(2 H + 1, n_outputs)``."""
        f0 = f0 * rpm
        P = self.P
        n, r, N = P.n, len(self.lam), 2 * H + 1
        require(
            16.0 * N * (n * (n + r + 2) + 4 * r + 2 * len(self.outputs)),
            f"harmonic balance with {N} harmonics of {n} coordinates",
            "ask for fewer harmonics (harmonics=...) or a looser tol",
        )
        k = np.arange(-H, H + 1)
        w = 2 * np.pi * (shift + k * f0)
        top = max((abs(m) for m in U), default=0)
        if top > H:
            raise ParameterError(
                f"periodic: an input at harmonic {top} of the fundamental lies beyond the "
                f"truncation H = {H}: give more harmonics"
            )
        # the same for every group of one balance (many with hunting lines): once
        key = (tuple(sorted(p.items())), 2 * H + top, N)
        cache = getattr(self, "_conv", {})
        if key not in cache:
            c = self._coefficients(p, 2 * H + top)
            self._conv = cache = {key: (c, _Toeplitz(c, N))}  # keep one balance's only
        c, conv = cache[key]
        Lc = (c.shape[1] - 1) // 2
        F = np.zeros((N, n), dtype=complex)
        Uk = np.zeros((N, len(self.inputs)), dtype=complex)
        for m, u in U.items():
            Uk[m + H] += u
            for i, cols in enumerate(self.input_cols):
                load = self.GV[:, cols] @ u[cols]
                if np.any(load):
                    F += c[i, Lc + k - m][:, None] * load[None, :]
        F += Uk @ self.Gc.T + (1j * w)[:, None] * (Uk @ self.Grate.T)
        if self.modal is not None and self.G_spin is None:  # modal coordinates
            Q, Cq, Cv = self._modal_solve(F, w, conv, rpm), self.CqPhi, self.CvPhi
        else:
            Q, Cq, Cv = self._direct_solve(F, w, conv, rpm), self.Cq, self.Cv
        E = Q @ Cq.T + Uk @ self.D.T
        Y = (1j * w)[:, None] * (Q @ Cv.T + Uk @ self.D_rate.T)
        for i, rows in enumerate(self.force_rows):
            if len(rows):
                E[:, rows] = conv.apply(i, E[:, rows])
        return w, E + Y

    def _check_static(self, load_rigid: np.ndarray, F: np.ndarray) -> None:
        """A mean load on a rigid-body mode has no steady state: refuse it."""
        if np.abs(load_rigid).max(initial=0.0) > 1e-9 * max(np.abs(F).max(), np.finfo(float).tiny):
            raise ParameterError(
                f"periodic: train {self.train.name!r}: the inputs have a mean part that "
                "drives a rigid-body mode: the response grows without bound"
            )

    def _modal_solve(self, F, w, conv, rpm) -> np.ndarray:
        """Hill's system by the mean system's modes (proportional damping): ``D_k^-1 =
        Phi diag(h_k) Phi^T``, never an n x n solve per harmonic."""
        Phi, lam, cr, rigid = self.modal
        with np.errstate(divide="ignore", invalid="ignore"):
            h = 1.0 / (lam[None, :] - (w**2)[:, None] + 1j * w[:, None] * cr[None, :])
        PF = F @ Phi  # Phi^T F_k
        static = np.flatnonzero(w == 0)
        if len(static) and rigid.any():
            i0 = int(static[0])
            self._check_static(PF[i0, rigid] * np.abs(Phi).max(), F)
            # a rigid-body mode carries no mean load: held at rest (a constant rigid
            # motion strains nothing)
            h[i0, rigid] = 0.0
        if not np.all(np.isfinite(h)):
            raise ParameterError(
                f"periodic: train {self.train.name!r}: a harmonic falls on the natural "
                "frequency of an undamped mode: the response is unbounded; add damping"
            )
        eta = h * PF
        if len(self.lam):
            PB = self.PB
            Rz = np.einsum("ma,km,mb->kab", PB, h, PB)
            dz = self._coupling(Rz, eta @ PB, conv, rpm, w)
            eta = eta - h * (dz @ PB.T)
        return eta

    def _direct_solve(self, F, w, conv, rpm) -> np.ndarray:
        """Hill's system by a batched solve of ``D_k`` (non-proportional damping)."""
        P = self.P
        N, n, r = F.shape[0], P.n, len(self.lam)
        C = self.C
        if self.G_spin is not None:  # the rotors' gyroscopic terms at this speed
            C = C + (2 * np.pi * rpm / 60.0) * self.G_spin
        Dk = P.K[None] - (w**2)[:, None, None] * P.M[None] + 1j * w[:, None, None] * C[None]
        static = np.flatnonzero(w == 0)
        if len(static) and self.rigid_shapes.shape[1]:
            R = self.rigid_shapes
            i0 = int(static[0])
            self._check_static((R.T @ F[i0]) * np.abs(R).max(), F)
            # the rigid-body modes carry no mean load: hold them at rest (a constant
            # rigid motion strains nothing)
            Dk[i0] = Dk[i0] + self.lam_max * (P.M @ R @ R.T @ P.M)
        rhs = np.concatenate([F[:, :, None], np.broadcast_to(self.B, (N, n, r))], axis=-1)
        try:
            X = np.linalg.solve(Dk, rhs)
        except np.linalg.LinAlgError:
            raise ParameterError(
                f"periodic: train {self.train.name!r}: K - omega^2 M + i omega C is singular "
                "at a harmonic (an undamped resonance): add damping"
            ) from None
        Q = X[..., 0]
        if r:
            Rb = X[..., 1:]
            Rz = np.einsum("na,knb->kab", self.B, Rb)
            dz = self._coupling(Rz, Q @ self.B, conv, rpm, w)
            Q = Q - np.einsum("knb,kb->kn", Rb, dz)
        return Q

    def _coupling(self, Rz, g, conv, rpm, w) -> np.ndarray:
        """Solve ``(I + R Lambda (C - I)) z = g`` for the element coordinates and return
        ``Lambda (C - I) z``. ``C`` is Toeplitz (applied by FFT) and ``R_k`` decays like
        ``1 / k^2``: GMRES, preconditioned by the exact solve of the central harmonics,
        where the coupling is strong (every harmonic up to 1.5 times the highest natural
        frequency, at least :data:`CENTRAL` each side), in a few steps at any truncation."""
        from scipy.linalg import lu_factor, lu_solve

        N, r = g.shape
        lam, owner = self.lam, self.owner

        def delta(z):  # Lambda (C - I) z, per element coordinate b
            out = np.empty_like(z)
            for b in range(r):
                out[:, b] = conv.apply(owner[b], z[:, b : b + 1])[:, 0] - z[:, b]
            return lam[None, :] * out

        def matvec(x):
            z = x.reshape(N, r)
            return (z + np.einsum("kab,kb->ka", Rz, delta(z))).reshape(-1)

        H = (N - 1) // 2
        step = abs(w[1] - w[0]) if N > 1 else 1.0
        below = int(np.ceil(1.5 * np.sqrt(self.lam_max) / step))
        hc = min(H, max(CENTRAL, min(below, CENTRAL_MAX)))
        mid = slice(H - hc, H + hc + 1)
        Nc = 2 * hc + 1
        kk = np.arange(Nc)
        Tb = conv.c[owner][:, conv.L + kk[:, None] - kk[None, :]]
        Tb[:, kk, kk] -= 1.0
        A = np.einsum("kab,b,bkj->kajb", Rz[mid], lam, Tb).reshape(Nc * r, Nc * r)
        A[np.diag_indices_from(A)] += 1.0
        lu = lu_factor(A, check_finite=False)
        if N == Nc:
            z = lu_solve(lu, g.reshape(-1))
        else:
            lo, hi = (H - hc) * r, (H + hc + 1) * r

            def precondition(v):
                out = v.copy()
                out[lo:hi] = lu_solve(lu, v[lo:hi])
                return out

            z = _gmres(matvec, precondition, g.reshape(-1), GMRES_TOL, GMRES_STEPS)
            if z is None:
                raise ParameterError(
                    f"periodic: train {self.train.name!r} at {rpm:g} rpm: the Hill system did "
                    f"not converge in {GMRES_STEPS} GMRES steps (a speed near a parametric "
                    "instability, where no periodic steady state exists, or one so low that "
                    "thousands of harmonics lie below the highest natural frequency): check "
                    "the stability chart, add damping"
                )
        return delta(z.reshape(N, r))

    def lines(self, rpm, f0, p, groups, H: int, K_rep: int):
        """The folded one-sided lines ``(frequency_hz, Y)`` of every input group,
        harmonics ``|k| <= K_rep`` of each, at truncation ``H >= K_rep``."""
        acc: dict[int, tuple[float, np.ndarray]] = {}
        f0_hz = f0 * rpm
        for shift, U in groups.items():
            w, Y = self.solve(rpm, f0, p, shift, U, H)
            k = np.arange(-H, H + 1)
            for kk in np.flatnonzero(np.abs(k) <= K_rep):
                f = w[kk] / (2 * np.pi)
                y = Y[kk]
                if f < 0:
                    f, y = -f, np.conj(y)
                elif f == 0:
                    y = y.real.astype(complex)
                key = int(round(f / f0_hz * 1e6))
                if key in acc:
                    acc[key] = (acc[key][0], acc[key][1] + y)
                else:
                    acc[key] = (f, y.copy())
        keys = sorted(acc)
        freq = np.array([acc[q][0] for q in keys])
        Y = np.array([acc[q][1] for q in keys]).reshape(len(keys), len(self.outputs))
        return freq, Y


def _gmres(matvec, precondition, b: np.ndarray, tol: float, steps: int):
    """Right-preconditioned GMRES without restarts (the Hill system needs a few steps);
    None if ``steps`` do not reach the relative residual ``tol``. (scipy's restarted
    GMRES spends its time allocating for long vectors.)"""
    beta = float(np.linalg.norm(b))
    if beta == 0:
        return np.zeros_like(b)
    V = np.zeros((steps + 1, len(b)), dtype=complex)
    Hm = np.zeros((steps + 1, steps), dtype=complex)
    V[0] = b / beta
    for j in range(steps):
        w = matvec(precondition(V[j]))
        for _ in range(2):  # classical Gram-Schmidt, twice: orthogonal to rounding
            # einsum, not BLAS: complex gemv of a few long rows is no faster there, and
            # threaded BLAS stalls on a busy machine
            h = np.einsum("ij,j->i", V[: j + 1], w.conj()).conj()
            w = w - np.einsum("i,ij->j", h, V[: j + 1])
            Hm[: j + 1, j] += h
        Hm[j + 1, j] = np.linalg.norm(w)
        e1 = np.zeros(j + 2, dtype=complex)
        e1[0] = beta
        y = np.linalg.lstsq(Hm[: j + 2, : j + 1], e1, rcond=None)[0]
        res = np.linalg.norm(Hm[: j + 2, : j + 1] @ y - e1)
        if res <= tol * beta or Hm[j + 1, j].real <= tol * beta * 1e-3:
            return precondition(y @ V[: j + 1])
        V[j + 1] = w / Hm[j + 1, j]
    return None


class _Toeplitz:
    """Products with the Toeplitz matrices ``C_e[k, j] = c^e_{k-j}`` of every element
    (``k, j`` over ``N`` harmonics), by FFT: ``O(N log N)`` instead of ``O(N^2)``."""

    def __init__(self, c: np.ndarray, N: int):
        self.c, self.N = c, N
        self.L = (c.shape[1] - 1) // 2
        size = 1 << int(np.ceil(np.log2(c.shape[1] + N - 1)))
        self.size = size
        self.fft = np.fft.fft(c, size, axis=1)

    def apply(self, e: int, x: np.ndarray) -> np.ndarray:
        """``C_e x`` for ``x`` of shape ``(N, m)``."""
        full = np.fft.ifft(self.fft[e][:, None] * np.fft.fft(x, self.size, axis=0), axis=0)
        return full[self.L : self.L + self.N]  # (C x)_k = full[k + L]


def _change(Y_a: np.ndarray, Y_b: np.ndarray, outputs: list) -> float:
    """Largest change of a line, relative to its output's largest line; outputs at
    rounding level of their kind and part (``<= 1e-10`` of the largest) are skipped."""
    big = np.abs(Y_b).max(axis=0)
    top: dict = {}
    for i, (kind, _, part) in enumerate(outputs):
        top[(kind, part)] = max(top.get((kind, part), 0.0), big[i])
    err = 0.0
    for i, (kind, _, part) in enumerate(outputs):
        if big[i] <= 1e-10 * top[(kind, part)] or big[i] == 0:
            continue
        err = max(err, float(np.abs(Y_a[:, i] - Y_b[:, i]).max() / big[i]))
    return err


def _check_rpm(rpm) -> float:

    return check_rpm("periodic", rpm, single=True, minimum=0.0, strict=True)


def _check_harmonics(harmonics, tol, orders):
    if harmonics is not None:
        ok = isinstance(harmonics, numbers.Integral) and not isinstance(harmonics, bool)
        if not ok or not 1 <= harmonics <= MAX_HARMONICS:
            raise ParameterError(
                f"periodic: harmonics must be a whole number in 1 ... {MAX_HARMONICS}, "
                f"got {harmonics!r}"
            )
    ok = isinstance(tol, numbers.Real) and not isinstance(tol, bool)
    if not (ok and 0 < tol < 1):
        raise ParameterError(f"periodic: tol must be a number in (0, 1), got {tol!r}")
    ok = isinstance(orders, numbers.Integral) and not isinstance(orders, bool)
    if orders is not None and not (ok and orders >= 1):
        raise ParameterError(f"periodic: orders must be a whole number >= 1, got {orders!r}")


def _waveform_change(fa, Ya, fb, Yb, f0_hz: float, outputs: list, jumps=()) -> float:
    """The largest change of an output's waveform from lines ``(fa, Ya)`` to lines
    ``(fb, Yb)`` (a line missing from one is zero there), against the output's range:
    the RMS of the change over a period, the range the waveform's over one
    fundamental period (by FFT where every line is a multiple of the fundamental, else
    bounded by twice the sum of its amplitudes). Outputs at rounding level of
    their kind and part are skipped as :func:`_change` does, and so are the outputs
    ``jumps`` (indices): the force rows of the varying meshes, which the balance
    scales with ``rho(t)`` (:attr:`HillSystem.force_rows`: the mesh force, and a 3-D
    helical mesh's axial force ``F tan beta_b``): a piecewise-constant stiffness makes
    them jump, and their lines fall as ``1 / k`` (the DTE that carries them
    converges)."""
    keys_b = {int(round(f / f0_hz * 1e6)): i for i, f in enumerate(fb)}
    D = Yb.copy()
    for i, f in enumerate(fa):
        j = keys_b.get(int(round(f / f0_hz * 1e6)))
        if j is None:
            D = np.vstack([D, -Ya[i : i + 1]])
        else:
            D[j] -= Ya[i]
    # the RMS of the change over a period (Parseval: a one-sided line Y is Y^2 / 2 of
    # the mean square, the mean its square): a force with a stiffness jump has lines
    # falling as 1 / k, which no bound on the largest change sums
    dc = np.isclose(fb, 0.0)
    w = np.ones(len(D))
    w[: len(fb)][dc] = 2.0
    change = np.sqrt(((np.abs(D) ** 2) * (w[:, None] / 2)).sum(axis=0))
    orders = fb / f0_hz
    whole = np.allclose(orders, np.round(orders), atol=1e-6)
    if whole:
        k = np.round(orders).astype(int)
        n = 1 << int(np.ceil(np.log2(2 * k.max() + 2)))
        spec = np.zeros((n, Yb.shape[1]), complex)
        np.add.at(spec, k, Yb)  # y(t) = Re(sum Y_k exp(i 2 pi k t / T))
        y = (np.fft.ifft(spec, axis=0) * n).real
        rng = np.ptp(y, axis=0)
    else:
        rng = 2 * np.abs(Yb[orders > 0]).sum(axis=0)
    big = np.abs(Yb).max(axis=0)
    top: dict = {}
    for i, (kind, _, part) in enumerate(outputs):
        top[(kind, part)] = max(top.get((kind, part), 0.0), big[i])
    err = 0.0
    for i, (kind, _comp, part) in enumerate(outputs):
        if big[i] <= 1e-10 * top[(kind, part)] or big[i] == 0 or rng[i] == 0:
            continue
        if i in jumps:
            continue
        err = max(err, float(change[i] / rng[i]))
    return err


def _jumps(system) -> set[int]:
    """The outputs that jump with a piecewise-constant stiffness: every varying
    element's force rows (those the balance multiplies by ``rho(t)``), whatever their
    output kind (a 3-D mesh's ``axial_force`` as its ``mesh_force``)."""
    return {int(i) for rows in system.force_rows for i in rows}


def _every_line(system, input, rpm, f0, p, per_rpm, groups, top, harmonics, tol, start):
    """:func:`steady_state` reporting every line of the balance: ``H`` doubles, from the
    excitation's own content (twice its highest line and the meshes' orders), until
    the waveform changes by at most ``tol`` of its range (:func:`_waveform_change`)."""
    f0_hz = f0 * rpm
    if harmonics is not None:
        H = harmonics
        lo = system.lines(rpm, f0, p, groups, max(H // 2, 1), max(H // 2, 1))
        freq, Y = system.lines(rpm, f0, p, groups, H, H)
        err = _waveform_change(*lo, freq, Y, f0_hz, system.outputs, _jumps(system))
        used_tol = None
    else:
        H = max(4, 2 * (top + max(p.values())), int(start or 0))
        (freq, Y), H, err = _doubled(
            system,
            rpm,
            tol,
            H,
            "waveform",
            solve=lambda h: system.lines(rpm, f0, p, groups, h, h),
            change=lambda lo, hi: _waveform_change(*lo, *hi, f0_hz, system.outputs, _jumps(system)),
        )
        used_tol = float(tol)
    return _result(system, input, rpm, f0, per_rpm, freq, Y, H, err, used_tol)


def _doubled(system, rpm, tol, H, what, *, solve, change):
    """Double the truncation from ``H`` until ``change(previous, solve(2 H)) <= tol``.

    Returns ``(solve's result, H reached, last change)``; refuses past
    :data:`MAX_HARMONICS`, naming ``what`` had not converged."""
    lo = solve(H)
    err = math.inf
    while True:
        if 2 * H > MAX_HARMONICS:
            raise ParameterError(
                f"periodic: train {system.train.name!r} at {rpm:g} rpm: the {what} "
                f"has not converged to tol = {tol:g} within {MAX_HARMONICS} harmonics "
                f"(change {err:.3g}); give a looser tol or harmonics=..."
            )
        stage("periodic", f"{2 * H} harmonics at {rpm:g} rpm", _work(system, 2 * H))
        hi = solve(2 * H)
        err = change(lo, hi)
        H *= 2
        if err <= tol:
            return hi, H, err
        lo = hi


def _result(system, input, rpm, f0, per_rpm, freq, Y, H, err, used_tol) -> PeriodicResponse:
    """The periodic state's result from the lines ``(freq, Y)`` of truncation ``H``."""
    spectrum = Response(
        freq,
        list(system.outputs),
        Y,
        {"train": system.train.name, "damping": repr(system.damping), "method": "hill"},
        {},
        system.train.units,
    )
    return PeriodicResponse(
        system.train.name,
        input,
        rpm,
        f0 * rpm,
        {m: f * rpm for m, f in per_rpm.items()},
        spectrum,
        H,
        err,
        used_tol,
        repr(system.damping),
        system.train.units,
        list(system.varying),
    )


def _work(system, H: int) -> float:
    """A rough operation count of one balance with ``H`` harmonics (a dense solve of
    the mesh deflections at every harmonic), for progress lines."""
    return float(2 * H + 1) ** 3 * max(len(system.outputs), 1)


def steady_state(
    system: HillSystem,
    input: str,
    rpm: float,
    *,
    excitation=None,
    torque=None,
    harmonics: int | None = None,
    tol: float = TOL,
    orders: int | None = None,
    start: int | None = None,
) -> PeriodicResponse:
    """:func:`periodic` on a prepared :class:`HillSystem` (one speed). ``start``: the
    first truncation the doubling tries (a sweep passes one below its last speed's)."""
    rpm = _check_rpm(rpm)
    _check_harmonics(harmonics, tol, orders)
    if excitation is None and (system.series or system.hunting):
        # every order of the meshes' STE series, and every hunting line beside them
        own = series_orders(system.series) + hunting_lines(system.hunting)
        excitation = {h: Excitation() for h in own}
    by_order = _check_orders_of(excitation)
    bodies = [c for k, c, inp in system.inputs if input_role(k, inp) == "torque"]
    torque = _check_torque(torque, bodies)
    excited = []  # the meshes whose inputs act (a function of frequency: every mesh)
    for exc in by_order.values():
        u = exc.amplitudes(
            system.inputs,
            system.defaults,
            np.ones(1),
            system.phases,
            system.series,
            system.hunting,
        )[0]
        live = np.ones(len(u), bool) if not exc.is_constant() else u != 0
        excited += [
            c for (k, c, inp), x in zip(system.inputs, live) if x and input_role(k, inp) != "torque"
        ]
    excited = list(dict.fromkeys(excited))
    f0, p, per_rpm = system.frequencies(input, excited)
    system.G_spin, _ = spinning_gyroscopic(system.train, input, system.P.T)
    refuse_rotating_damping(system.train, input, system.damping.element and rpm > 0)
    groups = system.input_lines(rpm, f0, p, per_rpm, by_order, torque)
    if not groups:
        raise ParameterError(
            f"periodic: train {system.train.name!r}: no excitation acts (every STE, friction "
            "and torque amplitude is zero)"
        )
    top = max(abs(m) for U in groups.values() for m in U)
    if orders is None:
        return _every_line(system, input, rpm, f0, p, per_rpm, groups, top, harmonics, tol, start)
    K_rep = orders * max(p.values()) + top
    if harmonics is not None:
        H_lo = max(harmonics // 2, 1)
        out_lo = system.lines(rpm, f0, p, groups, H_lo, min(K_rep, H_lo))
        freq, Y = system.lines(rpm, f0, p, groups, harmonics, min(K_rep, H_lo))
        H = harmonics
        err = _change(out_lo[1], Y, system.outputs)
        used_tol = None
    else:
        H = max(START_HARMONICS, 2 * K_rep, int(start or 0))
        if 2 * H > MAX_HARMONICS:
            raise ParameterError(
                f"periodic: train {system.train.name!r}: {K_rep} reported harmonics of the "
                f"fundamental ({f0 * rpm:.6g} Hz) need more than {MAX_HARMONICS} in the "
                "balance; ask for fewer orders"
            )
        (freq, Y), H, err = _doubled(
            system,
            rpm,
            tol,
            H,
            "response",
            solve=lambda h: system.lines(rpm, f0, p, groups, h, K_rep),
            change=lambda lo, hi: _change(lo[1], hi[1], system.outputs),
        )
        used_tol = float(tol)
    return _result(system, input, rpm, f0, per_rpm, freq, Y, H, err, used_tol)


def periodic(
    train,
    input: str,
    rpm: float,
    *,
    damping: Any = 0.01,
    excitation=None,
    torque=None,
    outputs=None,
    harmonics: int | None = None,
    tol: float = TOL,
    orders: int | None = None,
) -> PeriodicResponse:
    """The periodic steady state of ``train`` with its time-varying mesh stiffness, driven
    at ``input`` at ``rpm``, by harmonic balance (module docstring, ``docs/steady_state.md``).

    Parameters
    ----------
    train : GearTrain
    input : str
        The body whose speed is given.
    rpm : float
        Its speed (> 0).
    damping : float or damping model
        As for :func:`geartrain.frf` (a bare number: modal damping ratio of the mean
        system).
    excitation : Excitation or mapping, optional
        The mesh excitation at mesh order 1 (default ``Excitation()``: every mesh's
        own STE and friction, as :func:`geartrain.frf`), or ``{order: Excitation}`` for
        several mesh orders (each mesh's inputs at ``order`` times its own frequency,
        planet phases at that order). A mesh with an STE series (``ste_orders``,
        typed or computed by ``ste = { model = "contact" }``) has its term ``h`` at
        order ``h``; by default then every order of the longest series acts. A key
        ``Fraction(q, L)`` is a hunting order (a contact STE with pitch deviations,
        ``docs/contact.md``): its line ``(q / L) f_m`` is balanced with its class ``q
        mod L``; by default every hunting line above rounding acts beside the orders.
    torque : mapping, optional
        ``{node: {shaft order: amplitude}}``: torque ripples at ``order`` times the
        input body's rotation frequency (any order > 0; complex amplitudes carry a
        phase). An order that is no multiple of the fundamental gives sidebands
        ``f_x + k f_0``.
    outputs : list of str, optional
        As for :func:`geartrain.frf`.
    harmonics : int, optional
        Fix the truncation ``H`` instead of choosing it for ``tol``.
    tol : float
        Without ``orders``: the accepted change of every output's waveform (its RMS
        over a period), against its range, when ``H`` is doubled (``H`` starts from
        the excitation's own lines and doubles until then; ``truncation_error`` is the
        last change; the forces of varying meshes, discontinuous where a stiffness
        jumps, are left out of the measure though reported). With
        ``orders``: the accepted relative change of the reported lines.
    orders : int, optional
        Report only the lines up to this many mesh orders around every input
        frequency (the older default, :data:`ORDERS`, drops the response's higher
        harmonics, a resonant one among them). Default: every line of the balance.

    Returns
    -------
    PeriodicResponse

    Examples
    --------
    >>> import geartrain as gt
    >>> t = gt.GearTrain("pair")
    >>> t.add_gear("p", mass=1, inertia=2e-4, base_radius=0.02, teeth=20, bearing="rigid")
    >>> t.add_gear("g", mass=2, inertia=4e-3, base_radius=0.06, teeth=60, bearing="rigid")
    >>> t.add_mesh("p", "g", stiffness=2e8, ste=1e-6,
    ...            variation={"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    >>> r = gt.periodic(t, input="p", rpm=3000, damping=0.05)
    >>> r.fundamental_hz
    1000.0
    """

    train = frozen(train)  # read once: a prepared system or a snapshot
    input = input_body(train, input)  # a beam shaft by its name: its first node
    system = HillSystem(train, damping=damping, outputs=outputs)
    result = steady_state(
        system,
        input,
        rpm,
        excitation=excitation,
        torque=torque,
        harmonics=harmonics,
        tol=tol,
        orders=orders,
    )

    # (the check has the spinning rotors' gyroscopic terms, as the solve)
    warn_if_unstable(train, system.P, input, rpm, damping, "periodic")
    return result
