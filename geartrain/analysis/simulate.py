"""Time-domain simulation with time-varying mesh stiffness and backlash.

In the coordinates the rigid connections leave (:mod:`geartrain.numeric.parametric`),
measured from the nominal rotation at constant speed::

    M q'' + C q' + K_0 q + sum_e rho_e(f_e t) F_e(q, t) = f(t)

* ``K_0`` is the constant part of the stiffness, ``rho_e`` the stiffness of element
  ``e`` (a mesh with a ``variation`` table, or one given a backlash) relative to its
  mean, at its mesh phase ``f_e t`` (``f_e`` its mesh frequency at the speed).
* The elastic force of such a mesh, with mean stiffness ``k_e``, deflection
  ``delta_e = d_e^T q`` (its DTE) and STE ``epsilon_e(t)``, is
  ``F_e = k_e g_e(delta_e - epsilon_e) d_e``, where ``g_e`` is the **dead zone** of a
  backlash ``b_e >= 0`` (length along the line of action)::

      g(x) = x        x > 0          contact on the drive flank
      g(x) = 0        -b <= x <= 0   free flight: the teeth are apart
      g(x) = x + b    x < -b         contact on the back flank (a back-side impact)

  Without backlash ``g(x) = x`` (``b = 0`` is the same: both flanks touch). With a
  mean load large enough ``x`` stays on one side and the mesh is linear. Which flank
  the load closes follows from the sign conventions (``docs/theory.md``): in a chain
  such as Model C one mesh may run on its ``x < -b`` flank, which is the same physics
  mirrored; the run starts from the static equilibrium with the dead zones, and
  *contact loss* is the time the teeth spend apart, on neither flank. ``d_e`` is the row
  of the mesh's deflection output (its ``dte``) and ``k_e`` follows from its stiffness
  matrix ``K_e = k_e d_e d_e^T`` (a 3-D mesh with a face width: plus its contact's
  tilting term ``R``, ``R d_e = 0``, which acts while either flank touches).
* A 3-D train's spinning rotors with free tilts add ``Omega G`` to the damping at each
  speed (:func:`geartrain.numeric.spin.spinning_gyroscopic`).
* Damping is linear (Kahraman and Singh 1991 keep the viscous mesh damping while the
  teeth are apart): ``damping`` is a modal ratio of the *mean* system
  (``C = M Phi diag(2 zeta omega) Phi^T M``, rigid-body modes undamped), a Rayleigh
  model (``alpha M + beta K`` with the mean ``K``) or ``"element"`` (the elements' own).
* ``f(t)`` is the static load (constant torques, ``load={body: torque}``, which must
  not accelerate a rigid-body mode) plus the harmonic inputs: every input of a mesh
  at each harmonic ``h`` of its mesh frequency, ``Re(U_h exp(2 pi i h f_e t))``, with
  the amplitudes ``U_h`` the frequency response uses (:class:`Excitation`, its
  ``harmonic``; a mesh's ``ste`` with its ``phase``). The load of a mesh's STE scales
  with its stiffness (``rho k epsilon``), its friction does not.

**Integrator.** Newmark's average-acceleration rule (the trapezoidal rule in
``q, q'``), written once, at a fixed step ``dt = 1 / (f_mesh N)`` (``N =
steps_per_period``, ``f_mesh`` the highest mesh frequency): unconditionally stable
(stiff bearings cost accuracy in modes no one excites, never a blow-up), second order,
without numerical damping, and for a linear undamped system it keeps the discrete
energy exactly. Each step solves the piecewise-linear equations by Newton iteration on
the contact states (exact once the states of the step agree with the deflections they
give); the matrices of every (step, stiffness level, contact state) combination of a
piecewise-constant stiffness are factorised once. A step in which such a stiffness
jumps is split at the jump and the acceleration restarts there from the equilibrium
at the new level, so the rectangular model stays second order; a smooth stiffness is
taken at each step's end. A change of contact inside a step is located (on the
step's Hermite cubic of each mesh deflection) and the step is split there, so the
kink of the dead zone costs no order. A fixed step gives whole mesh periods for the
spectra; by default that step is chosen from ``rtol`` (halving until the estimated
error is below it, Richardson), ``steps_per_period`` overrides it. The error of a
mode of frequency ``f`` is a period elongation of ``(2 pi f dt)^2 / 12``: a step with fewer than
:data:`MIN_STEPS_PER_MODE` steps per period of the highest mode of the mean system (a
period error above ~9 %) is refused unless ``allow_coarse=True``.

**Start.** By default from the static equilibrium under the load (with the dead
zones) plus the periodic steady state of the mean linear system (``gt.frf``'s), so
that only the stiffness variation and the contact loss start a transient; or
``initial="rest"``, or a previous run's last state (a sweep).

**Spectra.** The first ``transient`` seconds (default half the run, in whole mesh
periods) are dropped; the amplitude spectrum of a series is the FFT over the largest
whole number of mesh periods left, as one-sided amplitudes (the mean at 0 Hz).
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

from geartrain.analysis.damping import SPEED_DAMPING, damping_matrix, resolve
from geartrain.analysis.excitation import Excitation, refuse_unmodelled
from geartrain.analysis.floquet import warn_if_unstable
from geartrain.analysis.harmonic import _requested_kinds, _select
from geartrain.analysis.orders import (
    hunting_lines,
    hunting_series,
    input_series,
    noise_floor,
    series_orders,
)
from geartrain.analysis.results import Result, table
from geartrain.components import input_role
from geartrain.components import kind as kind_of
from geartrain.errors import ParameterError, ResourceError, TopologyError, warn
from geartrain.model.beam_shafts import input_body
from geartrain.numeric import stepping
from geartrain.numeric.assembly import element_groups, frozen
from geartrain.numeric.kinematics import speeds
from geartrain.numeric.parametric import VARIATION, parametric
from geartrain.numeric.spin import refuse_rotating_damping, spinning_gyroscopic
from geartrain.quantities import values as quantities
from geartrain.quantities.memory import require
from geartrain.quantities.progress import stage
from geartrain.quantities.speeds import check_rpm
from geartrain.quantities.validation import check_number, shown

#: Fewest steps per period of the highest mode of the mean system (period error
#: ``pi^2 / (3 N^2)``, 9 % at 6) accepted without ``allow_coarse``.
MIN_STEPS_PER_MODE = 6

#: Steps per mesh period of the first run under ``rtol`` (or more, as the highest mode
#: needs), and the base of a sweep's step.
DEFAULT_STEPS = 40

#: Steps per period of the highest excitation line (mesh order, hunting line) the
#: first run under ``rtol`` takes at least: a phase error of ``pi^2 / (3 N^2)`` (3 %
#: at 10) per period, inside the range where the step halving's Richardson estimate
#: holds (2.5 steps a period of order 16 at 40 per mesh period is not).
MIN_STEPS_PER_ORDER = 10

#: The accuracy of a simulation when neither ``rtol`` nor ``steps_per_period`` is given:
#: the largest error of an output against its range over the run.
DEFAULT_RTOL = 1e-3

#: Most Newton iterations on the contact states in one step.
MAX_NEWTON = 30

#: Most contact changes located inside one step (more: Newton on the states at its end).
MAX_EVENTS = 8

#: A contact change closer than this fraction of a step to its ends is at that end.
EVENT_TOL = 1e-6

#: Most steps of one run, and most stored values (steps times coordinates).
MAX_STEPS = 20_000_000
MAX_VALUES = 400_000_000

#: Most distinct stiffness levels of a piecewise-constant stiffness whose matrices are
#: factorised once (more: solved at every step).
MAX_LEVELS = 64

#: Stiffness jumps closer than this many steps to each other or to a step's end are
#: taken as one, at that end (a sub-step that short would only lose digits).
JUMP_TOL = 1e-6

#: A mode whose omega^2 is below this fraction of the largest is a rigid-body mode.
RIGID_REL = 1e-12

METHODS = ("newmark",)

#: Contact states of a mesh with backlash.
DRIVE, FREE, BACK = 1, 0, -1


def _where(train) -> str:
    return f"simulate: train {train.name!r}"


def _check_backlash(train, value, candidates: list[str]) -> dict[str, float]:
    """``{mesh: b}`` from a number (every mesh) or a mapping, checked."""
    if value is None:
        return {}

    def one(mesh, b):
        where = "simulate" if mesh is None else f"simulate: mesh {mesh!r}"
        b = quantities.convert(where, "backlash", b, "length", train.units)  # "50 um"
        return check_number(where, "backlash", b, minimum=0.0, strict=False)

    if isinstance(value, Mapping):
        out = {}
        for m, b in value.items():
            if m not in candidates:
                raise TopologyError(
                    f"{_where(train)}: backlash given for unknown mesh {m!r} (meshes: {candidates})"
                )
            out[m] = one(m, b)
        return out
    b = one(None, value)
    return {m: b for m in candidates}


#: The widest span of the inertias of a train's coordinates that the time integration
#: takes: past it the light bodies' steps are lost in rounding of the heavy ones'
#: (a 1e200 kg carrier beside 1 kg planets overflowed after seconds of stepping).
MASS_SPAN = 1e30


def _check_hunting_order(train, harmonic, hunting, inputs) -> None:
    """Refuse a hunting order ``q / L`` that is a line of no mesh's hunting series: it
    would run with nothing excited, over a period (and an allocation) sized by ``L``."""
    d = Fraction(harmonic).denominator
    if d == 1:
        return
    cycles = {inputs[j][1]: L for j, (L, _) in hunting.items()}
    if any(L % d == 0 for L in cycles.values()):
        return
    have = (
        "its meshes' hunting cycles are "
        + ", ".join(f"{m!r}: {L} mesh cycles" for m, L in cycles.items())
        + " (orders q / L)"
        if cycles
        else "no mesh's STE has hunting lines (a contact STE with pitch deviations)"
    )
    raise ParameterError(
        f"{_where(train)}: excitation.harmonic = {harmonic} is a hunting order of no mesh: "
        f"{have}"
    )


def _check_mass_span(train, P) -> None:
    """Refuse, before any stepping, inertias so far apart that double precision cannot
    step them together, naming the heaviest and the lightest coordinate."""
    d = np.abs(np.diag(P.M))
    live = np.flatnonzero(d > 0)
    if len(live) < 2:
        return
    hi, lo = live[np.argmax(d[live])], live[np.argmin(d[live])]
    if d[hi] > MASS_SPAN * d[lo]:
        raise ParameterError(
            f"{_where(train)}: the inertia of {P.dofs[hi]} ({d[hi]:.3g}) is "
            f"{d[hi] / d[lo]:.1e} times that of {P.dofs[lo]} ({d[lo]:.3g}), beyond the "
            f"{MASS_SPAN:.0e} a time integration can step together: check the mass and "
            f"inertia of {P.dofs[hi].rsplit('.', 1)[0]!r} (a support meant to hold a body is a "
            "bearing or a rigid support, not a huge mass)"
        )


def _check_load(train, load, bodies: list[str]) -> dict[str, float]:
    if load is None:
        return {}
    if not isinstance(load, Mapping):
        raise ParameterError(
            f"{_where(train)}: load must be {{body: torque}} (a constant torque on each "
            f"body named), got {load!r}"
        )
    out = {}
    for b, v in load.items():
        if b not in bodies:
            raise TopologyError(
                f"{_where(train)}: load on unknown body {b!r} (bodies with a torque: {bodies})"
            )
        where = f"simulate: load on {b!r}"
        v = quantities.convert(where, "torque", v, "torque", train.units)  # "100 N m"
        out[b] = check_number(where, "torque", v, minimum=None)
    return out


@dataclass
class _Element:
    """A mesh of the simulation: its stiffness shape and the terms of its force."""

    name: str
    variation: Any
    K: np.ndarray  # mean stiffness matrix (reduced)
    GV: np.ndarray  # (n, n_in_e) elastic load of its inputs (reduced)
    inputs: np.ndarray
    forces: np.ndarray
    backlash: float | None = None
    d: np.ndarray | None = None  # deflection row (reduced), backlash meshes
    k: float = 0.0
    w: np.ndarray | None = None  # epsilon = u[inputs] . w
    row_scale: dict = field(default_factory=dict)  # force row -> its factor of x


class _Model:
    """A train prepared for simulation (once for every speed of a sweep)."""

    def __init__(self, train, *, backlash, load, excitation, damping, outputs, reaction=None):

        self.train = train
        candidates = [
            el.name for el in train.elements() if VARIATION in kind_of(el.kind).table_names
        ]
        self.backlash = _check_backlash(train, backlash, candidates)
        own = excitation is None  # the train's own STE: every order of its series
        if excitation is None:
            excitation = Excitation()
        if not isinstance(excitation, Excitation):
            raise ParameterError(
                f"{_where(train)}: excitation must be an Excitation, got {excitation!r}"
            )
        if excitation.torque:
            raise ParameterError(
                f"{_where(train)}: excitation.torque has no frequency in the time domain; "
                "give a constant torque as load={body: torque}"
            )
        refuse_unmodelled(excitation, _where(train), "the time domain")
        self.damping = resolve(damping)
        kinds = _requested_kinds(outputs)
        P = parametric(train, None, split=set(self.backlash))
        # the meshes' STE series (ste_orders, typed or from the teeth): order h's term
        # is the input's amplitude at harmonic h, as gt.frf and gt.periodic read it
        self.series = input_series(train, P.channels.inputs)
        # and their hunting lines (pitch deviations): the STE's full series over the
        # hunting cycle of L mesh cycles, lines at Fraction(q, L) (docs/contact.md)
        self.hunting = hunting_series(train, P.channels.inputs)
        self.P = P
        ch = P.channels
        T = P.T
        n = P.n
        self.M, self.K = P.M, P.K
        _check_mass_span(train, P)
        from scipy.linalg import eigh

        lam, Phi = eigh(P.K, P.M)  # the mean system's modes
        self.f_max = math.sqrt(max(lam.max(), 0.0)) / (2 * math.pi)
        rigid = lam <= RIGID_REL * lam.max()
        self._Phi, self._lam, self._rigid = Phi, lam, rigid
        dmp = self.damping
        self.C = damping_matrix(dmp, P.M, P.K, P.C, (Phi, lam, rigid))
        G_rate, Cv, D_rate = ch.damped_by(dmp.element, dmp.beta)
        n_out = len(ch.outputs)
        if Cv is None:
            Cv = np.zeros((n_out, len(P.dofs)))

        # inputs: static torques and harmonic amplitudes per harmonic (a series of
        # harmonics, e.g. of the STE, adds entries here)
        bodies = [c for k, c, inp in ch.inputs if input_role(k, inp) == "torque"]
        self.load = _check_load(train, load, bodies)
        n_in = len(ch.inputs)
        self.u_static = np.zeros(n_in)
        for j, (k, c, inp) in enumerate(ch.inputs):
            if input_role(k, inp) == "torque" and c in self.load:
                self.u_static[j] = self.load[c]
        self.excitation = excitation
        self.harmonics = (excitation.harmonic,)
        if own and (self.series or self.hunting):
            self.harmonics = series_orders(self.series) + hunting_lines(self.hunting)
        _check_hunting_order(train, excitation.harmonic, self.hunting, ch.inputs)
        # the inputs' period in mesh periods: the hunting cycle with hunting lines
        self.cycles = math.lcm(1, *(Fraction(h).denominator for h in self.harmonics))
        self._amplitudes: dict = {}
        self.components = [c for _, c, _ in ch.inputs]

        self.elements: list[_Element] = []
        varying_cols = []
        for e in P.elements:
            el = _Element(e.name, e.variation, e.K, T.T @ ch.G_V[:, e.inputs], e.inputs, e.forces)
            varying_cols += list(e.inputs)
            if e.name in self.backlash:
                self._rank_one(el, kind_of(train.element(e.name).kind), ch, T)
                el.backlash = self.backlash[e.name]
            self.elements.append(el)
        Gc = ch.G.copy()
        Gc[:, varying_cols] -= ch.G_V[:, varying_cols]
        self.Gc = T.T @ Gc
        self.Gall = T.T @ ch.G
        self.Grate = T.T @ G_rate
        self.reaction = self._balance(reaction, bodies)
        self._check_balanced()

        sel = _select(ch.outputs, outputs) if kinds is not None else np.arange(n_out)
        self.rows = np.asarray(sel, dtype=int)
        self.outputs = [ch.outputs[i] for i in self.rows]
        self.Rq = ch.Cq @ T
        self.Rv = Cv @ T
        self.D, self.D_rate = ch.D, D_rate
        self.n = n

    def _rank_one(self, el: _Element, kind, ch, T) -> None:
        """The deflection row ``d`` and stiffness ``k`` of a mesh with backlash."""
        rows = [
            j
            for j, (okind, comp, part) in enumerate(ch.outputs)
            if comp == el.name
            and okind in kind.reports
            and kind.reports[okind][part].quantity == "deflection"
        ]
        d = (ch.Cq[rows[0]] @ T) if rows else None
        dd = float(d @ d) if d is not None else 0.0
        k = float(d @ el.K @ d) / dd**2 if dd > 0 else 0.0
        off = np.abs(el.K - k * np.outer(d, d)).max() if d is not None else np.inf
        if d is not None and off > 1e-9 * np.abs(el.K).max():
            k, off = self._rank_one_and_rest(el, kind, ch.outputs[rows[0]])
        if k <= 0 or off > 1e-9 * np.abs(el.K).max():
            raise ParameterError(
                f"simulate: {kind.name} {el.name!r}: backlash needs one deflection along "
                "one line of action (a stiffness matrix k d d^T, and in 3-D a part that "
                "strains no deflection along it, the contact's tilting)"
            )
        el.d, el.k = d, k
        el.w = el.GV.T @ d / (k * dd)
        el.row_scale = {int(r): float(self.P.channels.Cq[r] @ T @ d) / dd for r in el.forces}

    def _rank_one_and_rest(self, el: _Element, kind, output) -> tuple[float, float]:
        """``(k, 0.0)`` when the mesh's stiffness, on its own coordinates, is
        ``k c c^T + R`` with ``c`` its deflection row and ``R c = 0``: a 3-D mesh with
        a face width, whose contact's tilting term (``docs/three_d.md``) strains no
        deflection along the tooth normal. The dead zone acts on ``c``; ``R`` goes
        with the contact (on either flank; off while the teeth are apart), as the
        stepping does with the whole matrix. ``(0.0, inf)`` when it is not so split."""
        grp = element_groups(self.train)[kind.name]
        i = grp.names.index(el.name)
        j = list(grp.numeric.outputs).index(output[::2])  # (kind, part)
        K, c = grp.matrix("K")[i], grp.outputs("Cq")[i, j]
        cc = float(c @ c)
        k = float(c @ K @ c) / cc**2
        rest = K - k * np.outer(c, c)
        if np.abs(rest @ c).max() > 1e-12 * np.abs(K).max() * np.abs(c).max():
            return 0.0, np.inf
        return k, 0.0

    def _balance(self, reaction, bodies: list[str]) -> dict[str, float]:
        """Supply the reaction torque that balances the load on the train's one
        rigid-body mode: at ``reaction`` (a body), or, with one torque given and no
        ``reaction``, at the output (the torque-carrying body the kinematics couples
        that lies farthest from the loaded one in the train). ``{body: torque}`` of
        the reaction added (empty when none is)."""
        if reaction is not None and (not isinstance(reaction, str) or reaction not in bodies):
            raise TopologyError(
                f"{_where(self.train)}: reaction at unknown body {reaction!r} (bodies with a "
                f"torque: {bodies})"
            )
        if reaction is not None and reaction in self.load:
            raise ParameterError(
                f"{_where(self.train)}: reaction at {reaction!r}, which load already loads: "
                "name another body"
            )
        auto = reaction is None and len(self.load) == 1
        if not self.load or not np.any(self._rigid) or not (auto or reaction is not None):
            return {}
        Pr = self._Phi[:, self._rigid]
        if Pr.shape[1] != 1:
            if reaction is None:
                return {}  # more than one free motion: the check below says which
            raise ParameterError(
                f"{_where(self.train)}: reaction: the train has {Pr.shape[1]} rigid-body "
                "modes, one reaction cannot balance them all: give balanced torques"
            )
        ch = self.P.channels
        col = {c: j for j, (k, c, inp) in enumerate(ch.inputs) if input_role(k, inp) == "torque"}
        net = float(Pr[:, 0] @ (self.Gc @ self.u_static))
        coupling = {c: float(Pr[:, 0] @ self.Gc[:, j]) for c, j in col.items()}
        tiny = 1e-12 * max(abs(x) for x in coupling.values())
        if reaction is None:
            if abs(net) <= 1e-9 * max(abs(x) for x in coupling.values()) * max(
                abs(v) for v in self.load.values()
            ):
                return {}  # balanced already
            import networkx as nx

            (loaded,) = self.load
            g = nx.Graph(self.train.graph)
            dist = nx.single_source_shortest_path_length(g, loaded)
            order = list(self.train.bodies)
            options = [c for c in col if c != loaded and abs(coupling[c]) > tiny and c in dist]
            if not options:
                return {}
            reaction = max(options, key=lambda c: (dist[c], order.index(c)))
        if abs(coupling[reaction]) <= tiny:
            raise ParameterError(
                f"{_where(self.train)}: reaction at {reaction!r}: a torque there does not "
                "act on the train's free rotation; name a body the kinematics couples"
            )
        torque = -net / coupling[reaction]
        self.load[reaction] = torque
        self.u_static[col[reaction]] = torque
        return {reaction: torque}

    def _check_balanced(self) -> None:
        """A static load must not accelerate a rigid-body mode (the simulation is about
        a nominal constant speed)."""
        if not np.any(self.u_static) or not np.any(self._rigid):
            return
        f = self.Gc @ self.u_static
        Pr = self._Phi[:, self._rigid]
        net = Pr.T @ f
        if np.abs(net).max() > 1e-9 * np.abs(f).max() * np.abs(Pr).max():
            hint = ""
            if Pr.shape[1] == 1:
                ch = self.P.channels
                tips = []
                for j, (k, c, inp) in enumerate(ch.inputs):
                    if input_role(k, inp) == "torque" and c not in self.load:
                        s = float(Pr[:, 0] @ self.Gc[:, j])
                        if abs(s) > 1e-12 * np.abs(Pr).max():
                            tips.append(f"{c!r}: {-float(net[0]) / s:.6g}")
                if tips:
                    hint = "; a reaction torque on one of " + ", ".join(tips[:4]) + " balances it"
            raise ParameterError(
                f"{_where(self.train)}: load does not balance: its torques accelerate the "
                f"train as a rigid body (net {float(np.abs(net).max()):.6g} on a rigid-body "
                f"mode){hint}"
            )

    def frequencies(self, rpm: float) -> tuple[dict[str, float], float]:

        s = speeds(self.train, self.input, rpm)
        hz = {m: float(abs(f)) for m, f in s.mesh_hz.items() if f is not None}
        if not hz or max(hz.values()) <= 0:
            raise TopologyError(
                f"{_where(self.train)}: no mesh with teeth turns: no mesh frequency "
                "(give the gears teeth = N)"
            )
        for e in self.elements:
            if e.name not in hz:
                raise TopologyError(
                    f"{_where(self.train)}: mesh {e.name!r} varies over its mesh cycle or has "
                    "a backlash, but its mesh frequency is unknown: give its gears `teeth`"
                )
        return hz, max(hz.values())

    def amplitudes(self, f_ref: float) -> list[tuple[int, np.ndarray]]:
        """``[(h, U_h)]``: the complex amplitude of every input channel at harmonic
        ``h`` of its mesh's frequency (the excitation's own harmonic, its phases
        applied). Everything downstream (the load over time, the steady start) sums
        over this list, so a series of STE harmonics per mesh adds entries here."""
        if f_ref in self._amplitudes:  # each run asks several times; the same numbers
            return self._amplitudes[f_ref]
        ch = self.P.channels
        out = []
        for h in self.harmonics:
            exc = self.excitation
            if exc.harmonic != h:
                exc = dataclasses.replace(exc, harmonic=h)
            U = exc.amplitudes(
                ch.inputs,
                ch.defaults,
                np.array([float(h) * f_ref]),
                ch.phases,
                self.series,
                self.hunting,
            )[0]
            out.append((h, U))
        self._amplitudes = {f_ref: out}
        return out

    def top_order(self, hz, f_ref: float) -> float:
        """The highest frequency of an input line, in periods of ``f_ref``: a line
        whose amplitude is below :data:`~geartrain.analysis.orders.HUNTING_NOISE` of
        its input's largest (a contact STE's rounding) does not count."""
        amps = self.amplitudes(f_ref)
        if not amps:
            return 0.0
        freqs = np.array([hz.get(c, 0.0) for c in self.components]) / f_ref
        A = np.abs(np.array([U for _, U in amps]))  # (lines, inputs)
        big = A > noise_floor(A, axis=0)[None, :]
        orders = np.array([float(h) for h, _ in amps])[:, None] * freqs[None, :]
        return float(np.max(np.where(big, orders, 0.0), initial=0.0))

    def steps(self, f_ref: float, steps_per_period, allow_coarse: bool, hz=None) -> int:
        need = MIN_STEPS_PER_MODE * self.f_max / f_ref
        if steps_per_period is None:
            # every line of the excitation resolved too, not only the highest mode
            lines = MIN_STEPS_PER_ORDER * self.top_order(hz, f_ref) if hz else 0.0
            return max(DEFAULT_STEPS, math.ceil(need), math.ceil(lines - 1e-9))
        if (
            isinstance(steps_per_period, bool)
            or not isinstance(steps_per_period, numbers.Integral)
            or not 2 <= steps_per_period <= MAX_STEPS
        ):
            raise ParameterError(
                f"{_where(self.train)}: steps_per_period must be an integer in 2 ... "
                f"{MAX_STEPS:,}, got {shown(steps_per_period)}"
            )
        N = int(steps_per_period)
        if N < need and not allow_coarse:
            dt = 1.0 / (f_ref * N)
            raise ParameterError(
                f"{_where(self.train)}: steps_per_period = {N} is too coarse: the step "
                f"{dt:.4g} s gives {1 / (self.f_max * dt):.3g} steps per period of the highest "
                f"mode ({self.f_max:.6g} Hz), below {MIN_STEPS_PER_MODE}; give "
                f"steps_per_period >= {math.ceil(need)} (or allow_coarse=True)"
            )
        return N


@dataclass(repr=False)
class Simulation(Result):
    """A time-domain simulation (:func:`simulate`).

    Attributes
    ----------
    train, input : str
    rpm : float
        The input body's speed.
    mesh_hz : dict
        Every toothed mesh's frequency, Hz.
    frequency_hz : float
        The mesh frequency the step and the spectra count periods of (the highest).
    dt : float
        The time step, s.
    steps_per_period : int
    t : ndarray (n_t,)
        Times, s, from 0 to the duration (``n_t = steps + 1``).
    outputs : list of (kind, component, part)
    y : ndarray (n_t, n_outputs)
        Every output over time: forces elastic plus damping (of element and Rayleigh
        damping; the elastic force alone under modal damping), as ``gt.frf`` recovers
        them, with the stiffness variation and the dead zone.
    contact : dict
        ``{mesh: int8 array (n_t,)}`` for meshes with backlash: +1 drive flank, 0 apart,
        -1 back flank.
    backlash : dict
        ``{mesh: b}``: the backlash of each mesh that has one, length along the line
        of action in the train's units.
    transient : float
        Seconds dropped before the spectra.
    q, v : ndarray (n_t, n)
        Displacements and velocities in the reduced coordinates (``q_phys = T q``).
    T : ndarray
        The reduction to physical DOFs (``q_phys = T q``).
    units : str
        The unit system of the outputs (the train's).
    unresolved : int
        Steps whose contact iteration did not settle in :data:`MAX_NEWTON` iterations
        (accepted: ``g`` is continuous, so the force error is small).
    a : ndarray (n_t, n) or None
        Accelerations in the reduced coordinates, as the integrator found them.
    runs : tuple of int
        The steps per mesh period of each run made (one with ``steps_per_period``
        given; the doubling sequence under ``rtol``).
    rtol : float or None
        The accuracy asked for (None: a fixed step was given).
    accuracy : float or None
        The estimated error of the result: the largest over the meshes' DTE and force
        (or, where none is among the outputs, every output but the displacements) of
        its error against that output's range over the run, from the differences of
        the runs (:func:`simulate`); None for a single fixed-step run, which carries
        no estimate.
    reaction : dict
        ``{body: torque}``: the reaction torque the run supplied to balance the load
        (empty when the load balanced as given).
    extrapolated : bool
        Whether the result is the Richardson extrapolation of the two finest runs
        (sampled at the coarser's steps, :attr:`dt`) rather than one run's values.
    cycles : int
        The inputs' period in mesh periods: 1, or the hunting cycle ``L`` where a
        mesh's contact STE has hunting lines (pitch deviations); :attr:`window` then
        spans whole hunting cycles where it can.

    Every series is real (forces over time); :meth:`harmonic` is complex, :meth:`spectrum`
    real amplitudes. ``print()`` shows the table of ``geartrain simulate``
    (:meth:`table`); :meth:`summary` is kept as the list of its rows.
    """

    train: str
    input: str
    rpm: float
    mesh_hz: dict[str, float]
    frequency_hz: float
    dt: float
    steps_per_period: int
    t: np.ndarray
    outputs: list
    y: np.ndarray
    contact: dict[str, np.ndarray]
    backlash: dict[str, float]
    transient: float
    q: np.ndarray
    v: np.ndarray
    T: np.ndarray
    units: str = "SI"
    unresolved: int = 0
    a: np.ndarray | None = field(default=None, repr=False)
    runs: tuple = ()
    rtol: float | None = None
    accuracy: float | None = None
    extrapolated: bool = False
    reaction: dict = field(default_factory=dict)
    cycles: int = 1

    drawer: ClassVar[str] = "time_series"
    arrays: ClassVar[tuple[str, ...]] = ("t", "y", "q", "v")

    def _title(self) -> str:
        return (
            f"{self.train!r}, {self.rpm:g} rpm of {self.input!r}, "
            f"{len(self.t) - 1} steps of {self.dt:.4g} s, {len(self.outputs)} outputs, "
            f"units {self.units}"
        )

    def table(self) -> str:
        """What ``geartrain simulate`` prints: the run, each backlash mesh's contact
        loss, and per output its mean and the RMS, peak and first mesh harmonic of its
        dynamic part over :attr:`window`.

        Returns
        -------
        str
        """
        lines = [
            f"{self.train}: {self.input!r} at {self.rpm:g} rpm, {len(self.t) - 1} steps of "
            f"{self.dt:.4g} s ({self.steps_per_period} per mesh period of "
            f"{self.frequency_hz:.6g} Hz); the last "
            f"{self.t[-1] - self.t[self.window][0] + self.dt:.4g} s; units {self.units}"
        ]
        if self.accuracy is not None:
            how = "extrapolated from" if self.extrapolated else "the finest of"
            lines.append(
                f"accuracy: estimated error {self.accuracy:.2g} of each mesh output's range "
                f"(rtol {self.rtol:g}); {how} runs at {', '.join(map(str, self.runs))} "
                "steps per mesh period"
            )
        else:
            lines.append("accuracy: not estimated (a fixed --steps; give --rtol for an estimate)")
        for body, torque in self.reaction.items():
            lines.append(
                f"reaction: {torque:.6g} on {body!r} balances the load (from the kinematics)"
            )
        for m, share in ((m, self.contact_loss(m)) for m in self.contact):
            lines.append(
                f"mesh {m!r}: backlash {self.backlash[m]:g}, teeth apart {100 * share:.1f} %"
            )
        rows = self.summary()
        names = [r["component"] + (f".{r['part']}" if r["part"] else "") for r in rows]
        width = max([len("output")] + [len(r["kind"]) + 1 + len(n) for r, n in zip(rows, names)])
        heads = ("mean", "RMS dyn", "peak dyn", "at 1x mesh")
        lines.append(f"{'output':<{width}}" + "".join(f"  {h:>11}" for h in heads))
        for r, n in zip(rows, names):
            label = f"{r['kind']} {n}"
            lines.append(
                f"{label:<{width}}  {r['mean']:>11.4g}  {r['rms']:>11.4g}  {r['peak']:>11.4g}  "
                f"{r['harmonics'][0]:>11.4g}"
            )
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.table()

    def output(self, kind: str, component: str, part: str | None = None) -> np.ndarray:
        """One output over time.

        Parameters
        ----------
        kind : str
            The output kind (``"mesh_force"``, ``"dte"``, ``"bearing_force"``,
            ``"shaft_torque"``, ``"displacement"`` ...).
        component : str
            The component's name.
        part : str, optional
            Its part (a bearing force's ``"x"`` or ``"y"``); default None.

        Returns
        -------
        ndarray, shape (n_t,)
            In the train's units, at the times :attr:`t`.
        """
        key = (kind, component, part)
        if key not in self.outputs:
            have = sorted({c for k, c, _ in self.outputs if k == kind})
            raise TopologyError(
                f"simulation: no output {kind} of {component!r}"
                + (f" part {part!r}" if part else "")
                + f" (components: {have})"
            )
        return self.y[:, self.outputs.index(key)]

    def mesh_force(self, mesh: str) -> np.ndarray:
        """The mesh force over time (static plus dynamic).

        Parameters
        ----------
        mesh : str
            The mesh's name.

        Returns
        -------
        ndarray, shape (n_t,)
            Force in the train's units, at the times :attr:`t`.
        """
        return self.output("mesh_force", mesh)

    def dte(self, mesh: str) -> np.ndarray:
        """The dynamic transmission error (the mesh deflection) over time.

        Parameters
        ----------
        mesh : str
            The mesh's name.

        Returns
        -------
        ndarray, shape (n_t,)
            Length along the line of action, in the train's units.
        """
        return self.output("dte", mesh)

    def bearing_force(self, gear: str, part: str = "magnitude") -> np.ndarray:
        """A bearing's force over time.

        Parameters
        ----------
        gear : str
            The gear (its bearing's name).
        part : {"magnitude", "x", "y"}, optional
            A global component, or the magnitude ``hypot(F_x, F_y)`` (default).

        Returns
        -------
        ndarray, shape (n_t,)
            Force in the train's units.
        """
        if part == "magnitude":
            return np.hypot(self.bearing_force(gear, "x"), self.bearing_force(gear, "y"))
        return self.output("bearing_force", gear, part)

    @property
    def window(self) -> slice:
        """The samples after the transient over whole mesh periods, for the spectra:
        over whole periods of the inputs (:attr:`cycles` mesh periods, the hunting
        cycle) where at least one fits, so that the hunting lines fall on the
        spectrum's lines; else whole mesh periods (:func:`simulate` warns)."""
        N = self.steps_per_period
        n_t = len(self.t)
        first = min(int(math.ceil(self.transient / self.dt - 1e-9)), n_t - 1)
        if (n_t - 1 - first) // (N * self.cycles) >= 1:
            N = N * self.cycles
        m = (n_t - 1 - first) // N
        if m < 1:
            raise ParameterError(
                f"simulation: no whole mesh period after the transient ({self.transient:g} "
                "s): simulate longer or drop less"
            )
        return slice(n_t - m * N, n_t)

    def spectrum(self, series) -> tuple[np.ndarray, np.ndarray]:
        """The one-sided amplitude spectrum of a series (an array over :attr:`t`, e.g.
        ``sim.mesh_force("p-g")``) over :attr:`window`.

        Parameters
        ----------
        series : array_like, shape (n_t,)
            Values at the times :attr:`t`.

        Returns
        -------
        f_hz, amplitude : ndarray
            ``amplitude[0]`` the mean, ``amplitude[k]`` the amplitude at ``f_hz[k]``.
        """
        x = np.asarray(series, dtype=float)[self.window]
        X = np.fft.rfft(x) / len(x)
        X[1:] *= 2
        if len(x) % 2 == 0:
            X[-1] /= 2
        return np.fft.rfftfreq(len(x), self.dt), np.abs(X)

    def harmonic(self, series, h: float = 1.0) -> complex:
        """The complex amplitude of a series at ``h`` times the mesh frequency
        (``series ~ Re(A exp(2 pi i h f t))``) over :attr:`window`.

        Parameters
        ----------
        series : array_like, shape (n_t,)
            Values at the times :attr:`t`.
        h : float, optional
            The multiple of the mesh frequency :attr:`frequency_hz`; default 1.

        Returns
        -------
        complex
            ``A``, in the series' unit (``abs`` is the amplitude).
        """
        s = self.window
        x = np.asarray(series, dtype=float)[s]
        t = self.t[s]
        return complex(2 * np.mean(x * np.exp(-2j * np.pi * h * self.frequency_hz * t)))

    def contact_loss(self, mesh: str) -> float:
        """The fraction of :attr:`window` that the teeth of ``mesh`` spend apart (in
        the backlash, on neither flank).

        Parameters
        ----------
        mesh : str
            A mesh with backlash.

        Returns
        -------
        float
            Between 0 and 1.
        """
        if mesh not in self.contact:
            raise TopologyError(
                f"simulation: mesh {mesh!r} has no backlash (meshes with one: {list(self.contact)})"
            )
        return float(np.mean(self.contact[mesh][self.window] == FREE))

    @property
    def final(self) -> tuple[np.ndarray, np.ndarray]:
        """The last state ``(q, v)`` (reduced coordinates), to continue from."""
        return self.q[-1].copy(), self.v[-1].copy()

    def summary(self, harmonics: int = 3) -> list[dict]:
        """Per output (displacements left out) over :attr:`window`: its mean, the RMS and
        the peak of its dynamic part (less the mean), and its amplitude at the first
        ``harmonics`` multiples of the mesh frequency.

        Parameters
        ----------
        harmonics : int, optional
            How many multiples of the mesh frequency; default 3.

        Returns
        -------
        list of dict
            ``{"kind", "component", "part", "mean", "rms", "peak", "harmonics"}``.
        """
        out = []
        for kind, comp, part in self.outputs:
            if kind == "displacement":
                continue
            y = self.output(kind, comp, part)
            out.append({"kind": kind, "component": comp, "part": part, **self._stats(y, harmonics)})
        return out

    def _stats(self, y: np.ndarray, harmonics: int = 3) -> dict:
        """A series' mean, the RMS and peak of its dynamic part over :attr:`window`, and
        its amplitudes at the first ``harmonics`` mesh orders."""
        w = y[self.window]
        dyn = w - w.mean()
        return {
            "mean": float(w.mean()),
            "rms": float(np.sqrt(np.mean(dyn**2))),
            "peak": float(np.abs(dyn).max()),
            "harmonics": [abs(self.harmonic(y, h)) for h in range(1, harmonics + 1)],
        }

    def _bearing_forces(self) -> dict:
        """``{"bearing_force": {gear: {"x", "y", "magnitude": statistics}}}`` (those of
        :meth:`summary`; the magnitude is ``sqrt(F_x^2 + F_y^2)`` at each time), as every
        JSON with bearing forces has them; nothing without bearing forces."""
        gears = list(dict.fromkeys(c for k, c, _ in self.outputs if k == "bearing_force"))
        out = {
            g: {p: self._stats(self.bearing_force(g, p)) for p in ("x", "y", "magnitude")}
            for g in gears
        }
        return {"bearing_force": out} if out else {}

    def to_dict(self, series: bool = True) -> dict:
        """The run as plain JSON data: its :meth:`summary`, every gear's bearing force
        statistics (``bearing_force``: ``x``, ``y`` and ``magnitude``), and with ``series`` the
        time series of every output but the displacements and their spectra over the
        window (``geartrain simulate --json`` prints it without, ``--series`` with).

        Parameters
        ----------
        series : bool

        Returns
        -------
        dict
        """
        out = {
            "train": self.train,
            "input": self.input,
            "rpm": self.rpm,
            "units": {
                "system": self.units,
                "rpm": "rpm of the input body",
                "mesh_frequency_hz": "Hz",
                "dt": "s",
                "accuracy": "estimated largest error of a mesh's DTE or force, fraction of "
                "its range over the run (null: a fixed step, not estimated)",
                "transient": "s",
                "t": "s",
                "spectrum_hz": "Hz",
                "backlash": f"length [{self.units}], along the line of action",
                "contact_loss": "fraction of the window with the teeth apart, 0-1",
                "summary": f"each output in its own unit (force, length, torque) [{self.units}]",
                "bearing_force": f"force [{self.units}], statistics as in summary",
            },
            "mesh_frequency_hz": self.mesh_hz,
            "dt": self.dt,
            "steps_per_period": self.steps_per_period,
            "runs_steps_per_period": list(self.runs),
            "rtol": self.rtol,
            "accuracy": self.accuracy,
            "extrapolated": self.extrapolated,
            "reaction": dict(self.reaction),
            "cycles": self.cycles,
            "transient": self.transient,
            "backlash": self.backlash,
            "contact_loss": {m: self.contact_loss(m) for m in self.contact},
            "summary": self.summary(),
            **self._bearing_forces(),
        }
        if not series:
            return out
        out |= {"t": self.t.tolist(), "series": {}, "spectra": {}}
        f = None
        for kind, comp, part in self.outputs:
            if kind == "displacement":
                continue
            key = f"{kind}:{comp}" + (f":{part}" if part else "")
            y = self.output(kind, comp, part)
            f, a = self.spectrum(y)
            out["series"][key] = y.tolist()
            out["spectra"][key] = a.tolist()
        out["spectrum_hz"] = [] if f is None else f.tolist()
        return out


def _check_initial(train, initial, n: int):
    if initial is None or (isinstance(initial, str) and initial == "rest"):
        return initial
    if isinstance(initial, Simulation):
        initial = initial.final
    try:
        q, v = (np.asarray(x, dtype=float) for x in initial)
    except (TypeError, ValueError):
        raise ParameterError(
            f"{_where(train)}: initial must be a Simulation, (q, v) or 'rest', got {initial!r:.60}"
        ) from None
    finite = np.all(np.isfinite(q)) and np.all(np.isfinite(v))
    if q.shape != (n,) or v.shape != (n,) or not finite:
        raise ParameterError(
            f"{_where(train)}: initial (q, v) must be two finite arrays of {n} reduced "
            f"coordinates, got shapes {q.shape}, {v.shape}"
        )
    return q, v


def simulate(
    train,
    duration: float,
    *,
    input: str,
    rpm: float,
    backlash=None,
    load: Mapping[str, float] | None = None,
    excitation=None,
    damping: Any = SPEED_DAMPING,
    steps_per_period: int | None = None,
    method: str = "newmark",
    transient: float | None = None,
    initial=None,
    outputs=None,
    allow_coarse: bool = False,
    rtol: float | None = None,
    reaction: str | None = None,
) -> Simulation:
    """Integrate ``train`` in time at a constant speed (module docstring).

    Parameters
    ----------
    train : GearTrain
    duration : float
        Seconds (> 0); rounded to whole steps.
    input : str
        The body whose speed is given.
    rpm : float
        Its speed (> 0), rpm; the mesh frequencies follow from the kinematics.
    backlash : float or mapping, optional
        A dead zone ``b >= 0`` (length along the line of action) for every mesh, or
        ``{mesh: b}``; default none (linear meshes).
    load : mapping, optional
        ``{body: torque}``: constant torques (the mean load), in each body's positive
        sense, numbers in the train's system or strings with a unit (``"100 N m"``).
        They must balance (no net torque on a rigid-body mode), or be balanced by a
        reaction: with one torque given, the reaction at the output (the
        torque-carrying body farthest from the loaded one) is taken from the
        kinematics; ``reaction`` names another body.
    excitation : Excitation, optional
        The harmonic inputs (default each mesh's own STE and friction), at its
        ``harmonic`` of each mesh's frequency; a function of frequency is read at that
        harmonic of the highest mesh frequency. No harmonic torque. A mesh with an
        STE series (``ste_orders``, typed or from ``ste = { model = "contact" }``) has
        its term ``h`` at harmonic ``h``; by default then every order of the longest
        series acts, and with pitch deviations every hunting line ``q / L`` above
        rounding too (the STE's full series over the hunting cycle; a ``harmonic =
        Fraction(q, L)`` runs one). The spectra then span whole hunting cycles
        (:attr:`Simulation.cycles`); a run too short for one warns.
    damping : float or damping model
        As for :func:`geartrain.frf`; a bare number is a modal ratio of the mean system.
        Default :data:`~geartrain.analysis.damping.SPEED_DAMPING` (0.02).
    steps_per_period : int, optional
        A fixed step: steps per period of the highest mesh frequency (at least as the
        highest mode needs); one run, no error estimate (``accuracy`` None). Default:
        the step ``rtol`` needs.
    method : {"newmark"}
        The integrator (average acceleration, Newton on the contact states).
    transient : float, optional
        Seconds dropped before the spectra; default half the duration.
    initial : Simulation, (q, v) or "rest", optional
        The state to start from: a previous run's last, or ``"rest"``, the static
        equilibrium under ``load`` (with the dead zones). Default: that equilibrium
        plus the periodic steady state of the mean linear system under the harmonic
        inputs, which leaves a small transient (from the stiffness variation, the
        contact loss and the step) in place of the shock of a start from rest.
    outputs : list of str, optional
        As for :func:`geartrain.frf`; default every output.
    allow_coarse : bool
        Accept a step that resolves the highest mode with fewer than
        :data:`MIN_STEPS_PER_MODE` steps per period.
    reaction : str, optional
        The body whose constant torque balances ``load`` on the train's free rotation
        (computed from the kinematics, reported as :attr:`Simulation.reaction`).
    rtol : float, optional
        The accuracy asked for when no ``steps_per_period`` is given (default
        :data:`DEFAULT_RTOL`): the largest error of a mesh's DTE or force over the
        run (or, where no such output is asked for, of any output but the
        displacements), against that output's range. The step halves,
        from :data:`DEFAULT_STEPS` per mesh period (or as the highest mode needs),
        until the error estimated from the runs' differences is below it; the result
        is then the Richardson extrapolation of the two finest runs (fourth order),
        and ``accuracy`` its estimated error. Where the step limit stops the halving
        first, a :class:`~geartrain.errors.GearTrainWarning` says so and gives the
        accuracy reached.

    Returns
    -------
    Simulation

    Raises
    ------
    ParameterError
        A duration or speed that is not a finite number > 0, a negative or non-finite
        backlash, steps too coarse for the highest mode, a load that does not balance.
    TopologyError
        An unknown input body, mesh or loaded body; a mesh with a variation or a
        backlash but no teeth.

    Examples
    --------
    >>> import geartrain as gt
    >>> t = gt.GearTrain("pair")
    >>> t.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, teeth=20, bearing="rigid")
    >>> t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, teeth=60, bearing="rigid")
    >>> t.add_mesh("p", "g", stiffness=2e8, ste=1e-6)
    >>> s = gt.simulate(t, 0.05, input="p", rpm=3000, backlash=5e-6,
    ...                 load={"p": 10.0, "g": 30.0})
    >>> s.mesh_force("p-g").shape == s.t.shape
    True
    """

    train = frozen(train)  # read once: a prepared system or a snapshot
    model, duration, transient = _prepare(
        train,
        duration,
        transient,
        method,
        backlash=backlash,
        load=load,
        excitation=excitation,
        damping=damping,
        outputs=outputs,
        input=input,
        reaction=reaction,
    )
    rpm = check_rpm(_where(train), rpm, single=True, minimum=0.0, strict=True)
    initial = _check_initial(train, initial, model.n)

    # with full tooth contact: a backlash bounds the growth by losing it (the check
    # has the spinning rotors' gyroscopic terms, as the run)
    warn_if_unstable(train, model.P, input, rpm, damping, "simulate")
    if rtol is None:
        rtol = DEFAULT_RTOL if steps_per_period is None else None
    elif steps_per_period is not None:
        raise ParameterError(
            f"{_where(train)}: give rtol (the accuracy) or steps_per_period (a fixed "
            "step), not both"
        )
    else:
        rtol = check_number(_where(train), "rtol", rtol, minimum=0.0)
        if rtol >= 1:
            raise ParameterError(f"{_where(train)}: rtol must be below 1, got {rtol!r}")
    sim = _run(model, rpm, duration, transient, steps_per_period, allow_coarse, initial, rtol)
    _warn_short(sim)
    return sim


def _warn_short(sim: Simulation) -> None:
    """Warn where the spectra's window holds no whole hunting cycle: its lines then
    smear the hunting lines (the spectra are over whole mesh periods only)."""
    if sim.cycles == 1 or not len(sim.t):
        return
    first = min(int(math.ceil(sim.transient / sim.dt - 1e-9)), len(sim.t) - 1)
    if (len(sim.t) - 1 - first) // (sim.steps_per_period * sim.cycles) < 1:
        period = sim.cycles / sim.frequency_hz
        warn(
            f"simulate: train {sim.train!r}: the excitation repeats over the hunting cycle "
            f"of {sim.cycles} mesh periods ({period:.4g} s), longer than the "
            f"{sim.t[-1] - sim.transient:.4g} s after the transient: the spectra (over whole "
            "mesh periods) do not resolve the hunting lines; simulate at least "
            f"transient + {period:.4g} s"
        )


def _prepare(train, duration, transient, method, *, input, **kw):
    """Check the run's arguments and prepare the train."""
    duration = check_number(_where(train), "duration", duration, minimum=0.0)
    if transient is not None:
        transient = check_number(_where(train), "transient", transient, minimum=0.0, strict=False)
        if transient >= duration:
            raise ParameterError(
                f"{_where(train)}: transient = {transient:g} s must be shorter than the "
                f"duration ({duration:g} s)"
            )
    if method not in METHODS:
        raise ParameterError(f"{_where(train)}: method must be one of {METHODS}, got {method!r}")
    input = input_body(train, input)  # a beam shaft by its name: its first node
    if not isinstance(input, str) or input not in train.bodies:
        raise TopologyError(
            f"{_where(train)}: unknown input body {input!r} (bodies: {list(train.bodies)})"
        )
    model = _Model(train, **kw)
    model.input = input
    # a 3-D train's spinning rotors: Omega G joins the damping at each speed (_run)
    model.C_rest = model.C
    model.G_spin, _ = spinning_gyroscopic(train, input, model.P.T)
    return model, duration, transient


def _run(
    model: _Model, rpm, duration, transient, steps_per_period, allow_coarse, initial, rtol=None
):
    """One fixed-step run (``steps_per_period`` given), or the runs that reach ``rtol``
    (:func:`_converge`)."""
    refuse_rotating_damping(model.train, model.input, model.damping.element and rpm > 0)
    hz, f_ref = model.frequencies(rpm)
    if model.G_spin is not None:  # the rotors' gyroscopic terms at this speed
        model.C = model.C_rest + (2 * math.pi * rpm / 60.0) * model.G_spin
    N = model.steps(f_ref, steps_per_period, allow_coarse, hz)
    n_steps = _check_steps(model, duration * f_ref * N)
    if steps_per_period is None and N > DEFAULT_STEPS and n_steps > MAX_AUTO_STEPS:
        # the step is set by the highest mode, not asked for: a very stiff element (a
        # bearing of 1e18) would make minutes of work out of a few periods, unasked
        top = model.top_order(hz, f_ref)
        what = (
            f"the highest mode, {model.f_max:.4g} Hz, needs {N:,} steps per mesh period "
            f"({MIN_STEPS_PER_MODE} per period of that mode)"
            if N <= math.ceil(MIN_STEPS_PER_MODE * model.f_max / f_ref)
            else f"the excitation's highest line, order {top:.4g}, needs {N:,} steps per "
            f"mesh period ({MIN_STEPS_PER_ORDER} per period of that line)"
        )
        raise ResourceError(
            f"{_where(model.train)}: {what}: "
            f"{n_steps:,} steps for duration = {duration:g} s, more than the "
            f"{MAX_AUTO_STEPS:,} taken unasked; check the train's stiffest element, or "
            "give steps_per_period (--steps) and allow_coarse"
        )
    _require_memory(model, n_steps, duration)
    if steps_per_period is None and rtol is not None:
        return _converge(model, rpm, hz, f_ref, N, n_steps, transient, initial, rtol)
    return _one(model, rpm, hz, f_ref, N, n_steps, transient, initial)


def _check_steps(model: _Model, steps: float) -> int:
    """``steps`` (a float: a duration of 1e300 s is refused, never printed whole) as a
    whole number of steps, within the limits."""
    if steps > MAX_STEPS or steps * model.n > MAX_VALUES:
        raise ResourceError(
            f"{_where(model.train)}: {float(steps):.3g} steps of {model.n} coordinates exceed "
            f"the limit ({MAX_STEPS} steps, {MAX_VALUES} values): simulate less time, fewer "
            "steps per period or a looser rtol"
        )
    return max(1, int(round(steps)))


def _one(model: _Model, rpm, hz, f_ref, N, n_steps, transient, initial) -> Simulation:
    """A run of ``n_steps`` steps of ``1 / (f_ref N)``."""
    dt = 1.0 / (f_ref * N)
    if transient is None:
        transient = math.floor(n_steps / N / 2) * N * dt

    work = float(n_steps) * model.n**2 * 4
    stage("simulate", f"{n_steps} steps of {dt:.3g} s, {model.n} coordinates", work)
    t = np.arange(n_steps + 1) * dt
    u, ud = _inputs(model, hz, f_ref, t)
    offset = _steady(model, hz, f_ref) if initial is None else None
    q, v, a, states, unresolved = _integrate(model, hz, t, u, ud, initial, offset)
    stage("simulate", "forces from the motion", work)
    y, contact = _recover(model, hz, t, u, ud, q, v, states)
    _check_finite(model, y)
    return Simulation(
        model.train.name,
        model.input,
        rpm,
        hz,
        f_ref,
        dt,
        N,
        t,
        model.outputs,
        y,
        contact,
        dict(model.backlash),
        float(transient),
        q,
        v,
        model.P.T,
        units=model.train.units,
        unresolved=unresolved,
        a=a,
        runs=(N,),
        reaction=dict(model.reaction),
        cycles=_cycles(model, hz, f_ref),
    )


def _cycles(model: _Model, hz, f_ref) -> int:
    """The inputs' period in periods of ``f_ref``: the hunting cycle ``L`` of a mesh
    at ``f_ref``, ``L b`` of one at ``a / b`` of it (1 without hunting lines)."""
    out = model.cycles
    if out > 1:
        for j in model.hunting:
            ratio = _simple_ratio(hz.get(model.components[j], 0.0), f_ref)
            # (a ratio that is no simple fraction leaves the window at the hunting cycle,
            # as the inputs then take the term-by-term sum: _hunting_inputs)
            if ratio is not None:
                out = math.lcm(out, model.cycles * ratio.denominator)
    return out


def _simple_ratio(f: float, f_ref: float) -> Fraction | None:
    """``f / f_ref`` as a fraction of denominator at most 64, to 1e-12 of ``f``; None
    where it is no such fraction (or ``f`` is 0): the hunting inputs of a mesh at that
    frequency are then summed term by term, off the run's grid."""
    ratio = Fraction(f / f_ref).limit_denominator(64) if f > 0 else None
    if ratio is None or abs(float(ratio) * f_ref - f) > 1e-12 * f:
        return None
    return ratio


#: The most steps a simulation takes where the highest mode, not the caller, sets the
#: step (``steps_per_period`` not given and above :data:`DEFAULT_STEPS`).
MAX_AUTO_STEPS = 1_000_000

#: The largest output a simulation returns (any unit system): beyond it the squares
#: in its RMS values and spectra overflow a double.
MAX_OUTPUT = 1e150


def _require_memory(model: _Model, n_steps: int, duration: float) -> None:
    """Refuse, before allocating, a run whose time series do not fit in memory: the
    motion (q, v, a), the inputs and their rates, and the outputs, per step."""

    # twice the arrays kept: the integration's and the spectra's temporaries
    per_step = 2 * (3 * model.n + 2 * len(model.u_static) + 2 * len(model.outputs) + 4)
    require(
        8.0 * (n_steps + 1) * per_step,
        f"{_where(model.train)}: duration = {duration:g} s ({n_steps} steps of {model.n} "
        "coordinates)",
        "simulate less time (duration) or fewer steps per period",
    )


def _check_finite(model: _Model, y: np.ndarray) -> None:
    """Refuse a response beyond the floating-point range (a load of 1e300): named by
    its inputs, never printed as ``inf``."""
    with np.errstate(all="ignore"):
        top = float(np.max(np.abs(y), initial=0.0))
    if math.isfinite(top) and top <= MAX_OUTPUT:
        return
    zeta = np.asarray(getattr(model.damping, "zeta", 0.0), dtype=float)
    if zeta.size and np.max(zeta) > 1e3:
        raise ParameterError(
            f"{_where(model.train)}: damping = {float(np.max(zeta))!r} (a modal damping "
            "ratio) is beyond any physical damping: the integration does not stay finite; "
            "give a ratio well below 1"
        )
    raise ParameterError(
        f"{_where(model.train)}: the response reaches {top:.3g}, beyond what can be "
        f"computed with (> {MAX_OUTPUT:g}: its squares overflow); the load or the "
        "excitation is out of range: check load, backlash and the meshes' ste"
    )


#: The outputs an accuracy is measured on when the run has any: the meshes' response.
ACCURACY_KINDS = ("dte", "mesh_force")


def _ranges(sim: Simulation) -> tuple[np.ndarray, np.ndarray]:
    """The outputs the accuracy is measured on, and each one's range over the run: the
    meshes' DTE and force (:data:`ACCURACY_KINDS`), or where none is asked for every
    output but the displacements; an output that stays constant is left out."""
    kinds = [k for k, _, _ in sim.outputs]
    want = ACCURACY_KINDS if any(k in ACCURACY_KINDS for k in kinds) else None
    cols = np.array([(k in want) if want else (k != "displacement") for k in kinds], dtype=bool)
    # the ranges of the outputs measured only (a long run's other columns cost time)
    rng = np.zeros(len(kinds))
    y = sim.y[:, cols]
    rng[cols] = np.ptp(y, axis=0)
    size = np.zeros(len(kinds))
    size[cols] = np.abs(y).max(axis=0, initial=0.0)
    cols &= rng > 1e-9 * np.maximum(size, np.finfo(float).tiny)
    return cols, rng


def _error(a: np.ndarray, b: np.ndarray, cols, rng) -> float:
    """The largest difference of two runs' outputs at the same times, against each
    output's range."""
    if not np.any(cols):
        return 0.0
    return float((np.abs(a[:, cols] - b[:, cols]).max(axis=0) / rng[cols]).max())


def _converge(model: _Model, rpm, hz, f_ref, N0, n0, transient, initial, rtol) -> Simulation:
    """Runs at ``N0, 2 N0, 4 N0, ...`` steps per mesh period until the estimated error
    is below ``rtol`` of each output's range.

    The trapezoidal rule's error is even in the step (``e(t) = c_2(t) h^2 + c_4(t) h^4
    + ...``) once the stiffness jumps and the contact changes fall on step ends (they
    are split there and located), so two runs at ``h`` and ``h/2`` give Richardson's
    extrapolation ``R = (4 y_{h/2} - y_h) / 3`` of fourth order. With two runs the
    result is the finer, its error estimated as ``|y_{h/2} - y_h| / 3``; with three or
    more the extrapolation of the two finest, its error estimated from the one before
    as ``|R_{h/2} - R_h| / 15``. The result samples the finer of its two runs' grid.
    """
    runs = [_one(model, rpm, hz, f_ref, N0, n0, transient, initial)]
    R_prev = None
    while True:
        N, n_steps = runs[-1].steps_per_period, len(runs[-1].t) - 1
        try:
            _check_steps(model, 2 * n_steps)
        except ResourceError:
            best = runs[-1] if len(runs) == 1 else _extrapolated(runs, None)
            warn(
                f"{_where(model.train)}: rtol = {rtol:g} not reached within the step limit "
                f"({MAX_STEPS} steps, {MAX_VALUES} values): the result at "
                f"{best.steps_per_period} steps per mesh period has an estimated error of "
                f"{best.accuracy if best.accuracy is not None else float('nan'):.3g} of "
                "its outputs' ranges"
            )
            return best
        runs.append(_one(model, rpm, hz, f_ref, 2 * N, 2 * n_steps, transient, initial))
        runs = runs[-2:]
        coarse, fine = runs
        cols, rng = _ranges(fine)
        yc, yf = coarse.y, fine.y[::2]
        R = (4 * yf - yc) / 3
        if R_prev is None:
            est = _error(yf, yc, cols, rng) / 3
            if est <= rtol:
                fine.accuracy, fine.rtol = est, rtol
                fine.runs = tuple(_levels(N0, fine.steps_per_period))
                return fine
        else:
            est = _error(R[::2], R_prev, cols, rng) / 15
            if est <= rtol:
                return _extrapolated(runs, (est, rtol, N0))
        R_prev = R
        # the extrapolation's estimate if a further run is not made: the finer run's
        runs[-1].accuracy = _error(yf, yc, cols, rng) / 3


def _levels(N0: int, N: int) -> list[int]:
    out = [N0]
    while out[-1] < N:
        out.append(2 * out[-1])
    return out


def _extrapolated(runs: list[Simulation], accuracy) -> Simulation:
    """The Richardson extrapolation of the last two runs, on the coarser one's grid
    (where both have samples); the contact states are the finer run's."""
    coarse, fine = runs
    out = coarse
    for name in ("y", "q", "v", "a"):
        setattr(out, name, (4 * getattr(fine, name)[::2] - getattr(coarse, name)) / 3)
    out.contact = {m: c[::2].copy() for m, c in fine.contact.items()}
    out.unresolved = coarse.unresolved + fine.unresolved
    if accuracy is None:
        out.accuracy, out.rtol = fine.accuracy, None
        out.runs = tuple(_levels(coarse.runs[0], fine.steps_per_period))
    else:
        out.accuracy, out.rtol, N0 = accuracy
        out.runs = tuple(_levels(N0, fine.steps_per_period))
    out.extrapolated = True
    return out


def _inputs_at_times(model: _Model, hz, t):
    return _inputs(model, hz, max(hz.values()), t)


def _inputs(model: _Model, hz, f_ref, t, amplitudes=None):
    """Every input channel over time, ``u(t)`` and its rate, ``(n_t, n_in)``
    (``amplitudes``: :meth:`_Model.amplitudes` at ``f_ref``, if the caller has them)."""
    n_in = len(model.u_static)
    u = np.broadcast_to(model.u_static, (len(t), n_in)).copy()
    ud = np.zeros_like(u)
    amplitudes = model.amplitudes(f_ref) if amplitudes is None else amplitudes
    if model.cycles > 1:  # hunting lines: the series over the hunting cycle at once
        amplitudes = _hunting_inputs(model, hz, f_ref, t, amplitudes, u, ud)
    for h, U in amplitudes:
        f = np.array([hz.get(c, 0.0) for c in model.components]) * float(h)
        silent = f == 0
        if np.any(np.abs(U[silent]) > 0):
            j = int(np.flatnonzero(silent & (np.abs(U) > 0))[0])
            raise TopologyError(
                f"{_where(model.train)}: {_input_label(model, j)} is excited but has no mesh "
                "frequency (give the gears teeth)"
            )
        # one phase series per distinct frequency, for the inputs it drives only: the
        # same numbers as the full (n_t, n_in) product, at a fraction of the exponentials
        live = np.flatnonzero(U != 0)
        for fj in np.unique(f[live]).tolist():
            cols = live[f[live] == fj]
            ph = np.exp(2j * np.pi * t[:, None] * fj)
            u[:, cols] += np.real(U[cols] * ph)
            ud[:, cols] += np.real(2j * np.pi * f[cols] * U[cols] * ph)
    return u, ud


def _hunting_inputs(model: _Model, hz, f_ref, t, amplitudes, u, ud) -> list:
    """Add the hunting lines (Fraction harmonics) of the inputs to ``u, u'`` on the
    run's grid ``t = k dt`` (``dt = 1 / (f_ref N)``) by one inverse FFT per input
    frequency over the inputs' period (``M = L b N`` samples for a mesh at ``a / b``
    of ``f_ref``): line ``h`` at mesh frequency ``f`` is ``exp(2 pi i m k / M)``, ``m =
    h (a / b) L b`` whole, the same sum as term by term, at the cost of one FFT.

    Returns the lines left to :func:`_inputs`' term-by-term sum (all of them off the
    grid, or for a mesh whose frequency is no simple fraction of ``f_ref``)."""
    if len(t) < 2 or t[0] != 0:
        return amplitudes
    dt = t[1] - t[0]
    N = int(round(1.0 / (f_ref * dt)))
    if abs(N * f_ref * dt - 1) > 1e-9 or not np.allclose(np.diff(t), dt, rtol=1e-9, atol=0):
        return amplitudes
    D = model.cycles
    freqs = np.array([hz.get(c, 0.0) for c in model.components])
    hunt = [(h, U) for h, U in amplitudes if isinstance(h, Fraction) and h.denominator > 1]
    rest = [(h, U) for h, U in amplitudes if not (isinstance(h, Fraction) and h.denominator > 1)]
    live = np.zeros(len(freqs), bool)
    for _, U in hunt:
        live |= U != 0
    left = []
    for fj in np.unique(freqs[live]).tolist():
        ratio = _simple_ratio(fj, f_ref)
        cols = np.flatnonzero(live & (freqs == fj))
        if ratio is None:
            left += [(h, np.where(freqs == fj, U, 0)) for h, U in hunt]
            continue
        a, b = ratio.numerator, ratio.denominator
        M = D * b * N
        S = np.zeros((M, len(cols)), complex)
        Sd = np.zeros((M, len(cols)), complex)
        for h, U in hunt:
            m = int(h * D) * a % M
            S[m] += U[cols]
            Sd[m] += 2j * np.pi * float(h) * fj * U[cols]
        k = np.arange(len(t)) % M
        u[:, cols] += (np.fft.ifft(S, axis=0) * M).real[k]
        ud[:, cols] += (np.fft.ifft(Sd, axis=0) * M).real[k]
    return rest + left


def _input_label(model, j) -> str:
    kind, comp, inp = model.P.channels.inputs[j]
    return f"input {inp} of {kind} {comp!r}"


def _rho(model: _Model, hz, t) -> np.ndarray:
    cols = [e.variation.relative(hz[e.name] * t) for e in model.elements]
    return np.stack(cols, -1) if cols else np.zeros((len(t), 0))


def _state(x, b) -> tuple:
    """The contact state of each mesh with backlash from its ``x = delta - epsilon``."""
    return tuple(DRIVE if xi > 0 else (BACK if xi < -bi else FREE) for xi, bi in zip(x, b))


def _steady(model: _Model, hz, f_ref) -> tuple[np.ndarray, np.ndarray]:
    """``(q, v)`` at ``t = 0`` of the mean linear system's steady response to the
    harmonic inputs, ``Q = (K - w^2 M + i w C)^-1 (G + i w G_rate) U`` per frequency."""
    n = model.n
    q, v = np.zeros(n), np.zeros(n)
    for h, U in model.amplitudes(f_ref):
        f = np.array([hz.get(c, 0.0) for c in model.components]) * float(h)
        for fj in np.unique(f[(f > 0) & (np.abs(U) > 0)]):
            cols = f == fj
            w = 2 * np.pi * fj
            F = (model.Gall[:, cols] + 1j * w * model.Grate[:, cols]) @ U[cols]
            Q = np.linalg.solve(model.K - w**2 * model.M + 1j * w * model.C, F)
            q += Q.real
            v += (1j * w * Q).real
    return q, v


def _jumps(model: _Model, hz, t) -> np.ndarray:
    """The times strictly inside the run where a piecewise-constant stiffness jumps and
    that are not on the step grid (those are the ends of steps already)."""
    h, end = t[1] - t[0], t[-1]
    out = []
    for e in model.elements:
        pieces = _pieces(e.variation)
        if pieces is None or len(pieces) < 2:
            continue
        f = hz[e.name]
        for edge in np.cumsum([d for d, _ in pieces])[:-1].tolist() + [0.0]:
            m = np.arange(math.floor(-edge), math.ceil(end * f - edge) + 1)
            out.append((m + edge) / f)
    if not out:
        return np.zeros(0)
    # jumps closer than JUMP_TOL steps (the same phase of two meshes, up to round-off)
    # are one, and one that close to a step's end is at that end
    tj = np.sort(np.concatenate(out))
    tj = tj[(tj > JUMP_TOL * h) & (tj < end - JUMP_TOL * h)]
    if len(tj):
        tj = tj[np.concatenate([[True], np.diff(tj) > JUMP_TOL * h])]
    k = tj / h
    return tj[np.abs(k - np.round(k)) > JUMP_TOL]


def _pieces(variation) -> list[tuple[float, float]] | None:
    """A stiffness's constant pieces over its cycle (``Variation.pieces``); a constant
    one (a mesh split out of the constant part for its backlash only) is one piece, so
    that its steps take the factorised propagators and the compiled loop rather than a
    solve at every step (the same equations: its ``rho`` is 1 at every time)."""
    pieces = variation.pieces()
    if pieces is None and variation.model == "fourier":
        if not np.any(variation.cos) and not np.any(variation.sin):
            return [(1.0, 1.0)]
    return pieces


def _piecewise(model: _Model) -> bool:
    return all(_pieces(e.variation) is not None for e in model.elements)


def _step_rho(model: _Model, hz, t) -> np.ndarray:
    """The stiffness each step ending at ``t`` integrates with: a piecewise-constant
    stiffness's level over the step (at its midpoint; the steps are split at the jumps),
    a smooth one's value at the step's end (Newmark's equilibrium there)."""
    if not _piecewise(model) or len(t) < 2:
        return _rho(model, hz, t)
    h = t[1] - t[0] if len(t) > 1 else 0.0
    mid = np.concatenate([[t[0]], t[1:] - h / 2])
    return _rho(model, hz, mid)


def _integrate(model: _Model, hz, t, u, ud, initial, offset=None):
    """Newmark average acceleration with Newton iterations on the contact states.

    The state ``z = (q, v, a)`` of a step follows from the last by
    ``z_new = P z + Gamma r``, with ``r`` the load and the meshes' terms at the step's
    end; ``P, Gamma`` depend on the step, the stiffness level and the contact states
    only, so for a piecewise-constant stiffness each combination is formed once. A step
    in which such a stiffness jumps is split at the jump, and where the level changes
    the acceleration restarts from the equilibrium at the new level (its jump), which
    keeps the rule second order.
    """
    M, C, K0 = model.M, model.C, model.P.K0
    els = model.elements
    n, n_t = model.n, len(t)
    h = t[1] - t[0]
    rho = _step_rho(model, hz, t)
    bl = [i for i, e in enumerate(els) if e.backlash is not None]
    pos = {i: j for j, i in enumerate(bl)}
    bvec = [els[i].backlash for i in bl]
    Db = np.array([els[i].d for i in bl]).reshape(len(bl), n)
    kbd = [els[i].backlash * els[i].k * els[i].d for i in bl]
    Minv = np.linalg.inv(M)
    f_top = max(hz.values())
    amps = model.amplitudes(f_top)  # the inputs at a contact change inside a step
    freqs = np.array([hz.get(c, 0.0) for c in model.components])
    at_change = [(freqs * float(hm), U) for hm, U in amps]

    def inputs_at(tm):
        """``u, u'`` at one time (a located contact change), as :func:`_inputs` forms
        them (its checks made on the grid already)."""
        u, ud = model.u_static.copy(), np.zeros(len(model.u_static))
        for f, U in at_change:
            ph = np.exp(2j * np.pi * tm * f)
            u += np.real(U * ph)
            ud += np.real(2j * np.pi * f * U * ph)
        return u[None, :], ud[None, :]

    def terms(u, ud, rho, as_list=True):
        """The right-hand sides at samples of ``u`` with the levels ``rho``: every mesh
        in contact (``L``), and what a mesh with backlash takes off when apart (``P``:
        its ``rho G_e u``) and on the back flank (``B``: ``rho k b d``); its STE; and the
        parts at ``rho = 1`` for a restart at another level."""
        R0 = u @ model.Gc.T + ud @ model.Grate.T
        Ge = [u[:, e.inputs] @ e.GV.T for e in els]
        L = R0.copy()
        for i in range(len(els)):
            L += rho[:, i, None] * Ge[i]
        P = [rho[:, i, None] * Ge[i] for i in bl]
        B = [rho[:, i, None] * kbd[j] for j, i in enumerate(bl)]
        eps = np.stack([u[:, els[i].inputs] @ els[i].w for i in bl], -1) if bl else None
        if eps is not None and as_list:
            eps = eps.tolist()  # read one sample at a time, as floats
        return L, P, B, eps, R0, Ge

    def load(T, m, st):
        """The right-hand side at sample ``m`` of terms ``T`` in the contact states."""
        L, P, B = T[0], T[1], T[2]
        out = L[m]
        for j, s in enumerate(st):
            if s == FREE:
                out = out - P[j][m]
            elif s == BACK:
                out = out - B[j][m]
        return out

    def load_at(T, m, r, st):
        """The same at other levels ``r`` (a restart where the stiffness jumps)."""
        R0, Ge = T[4], T[5]
        out = R0[m].copy()
        for i in range(len(els)):
            s = st[pos[i]] if i in pos else DRIVE
            if s != FREE:
                out += r[i] * Ge[i][m]
            if s == BACK:
                out -= r[i] * kbd[pos[i]]
        return out

    # the steps split at a stiffness jump: the ends of their sub-steps and levels
    split: dict[int, list] = {}
    tj = _jumps(model, hz, t)
    extra = ends = sub_in = None
    if len(tj):
        k_of = np.floor(tj / h).astype(int) + 1  # the step (ending at t_k) each is in
        starts, ends, steps = [], [], []
        for k in np.unique(k_of).tolist():
            pts = [float(t[k - 1])] + sorted(tj[k_of == k].tolist()) + [float(t[k])]
            starts += pts[:-1]
            ends += pts[1:]
            steps += [k] * (len(pts) - 1)
        a, b = np.array(starts), np.array(ends)
        ends = b
        rj = _rho(model, hz, (a + b) / 2)
        sub_in = _inputs_at_times(model, hz, b)
        extra = terms(*sub_in, rj)
        for m, k in enumerate(steps):
            split.setdefault(k, []).append((m, b[m] - a[m], rj[m]))

    I3 = np.eye(3 * n)
    Eq, Ev, Ea = I3[:n], I3[n : 2 * n], I3[2 * n :]

    def stiffness(r, st):
        A = K0.copy()
        for i, e in enumerate(els):
            if i not in pos or st[pos[i]] != FREE:
                A += r[i] * e.K
        return A

    def propagator(hs, r, st):
        a0, a1, a2 = 4.0 / hs**2, 2.0 / hs, 4.0 / hs
        inv = np.linalg.inv(a0 * M + a1 * C + stiffness(r, st))
        X = inv @ np.hstack([a0 * M + a1 * C, a2 * M + C, M])  # r_step = r + Wm z
        P = np.vstack([X, a1 * (X - Eq) - Ev, a0 * (X - Eq) - a2 * Ev - Ea])
        return P, np.vstack([inv, a1 * inv, a0 * inv])

    piecewise = _piecewise(model)
    if els and piecewise:
        code, n_levels = _level_codes(rho)
        code = code if n_levels <= MAX_LEVELS else None
    elif els:
        code = None  # a smooth stiffness: a new matrix at every step
    else:
        code = [0] * n_t
    cache: dict = {}

    def step(z, st, hs, r, T, m, key):
        """The propagator of a (sub-)step in the contact states ``st`` applied."""
        if key is None:
            # a sub-step of its own length (to or from a located contact change): one
            # solve, rather than forming the propagator for one use
            a0, a1, a2 = 4.0 / hs**2, 2.0 / hs, 4.0 / hs
            q, v, a = z[:n], z[n : 2 * n], z[2 * n :]
            rhs = load(T, m, st) + (a0 * M + a1 * C) @ q + (a2 * M + C) @ v + M @ a
            q1 = np.linalg.solve(a0 * M + a1 * C + stiffness(r, st), rhs)
            dq = q1 - q
            return np.concatenate([q1, a1 * dq - v, a0 * dq - a2 * v - a])
        full = key + (st,)
        pg = cache.get(full)
        if pg is None:
            pg = propagator(hs, r, st)
            if len(cache) < 4096:
                cache[full] = pg
        return pg[0] @ z + pg[1] @ load(T, m, st)

    def advance(z, xs, st, hs, r, T, m, key, t0, start, events=0):
        """One (sub-)step from ``t0`` to sample ``m`` of terms ``T``: where a mesh's
        contact changes inside it the step is split at the change (located on the
        cubic through both ends' deflections and rates) and continued in the new state;
        past :data:`MAX_EVENTS` changes in one step, Newton iterations on the states.
        ``xs``: the deflections and rates of the meshes with backlash at the start."""
        zn = step(z, st, hs, r, T, m, key)
        if not bl:
            return zn, xs, st, 0
        xs1 = (DZV @ zn).tolist()
        e1 = T[3][m]
        new = _state([x - e for x, e in zip(xs1, e1)], bvec)
        if events < MAX_EVENTS:
            e0 = start[0][3][start[1]]
            x0, s0, x1, s1 = xs[:nb], xs[nb:], xs1[:nb], xs1[nb:]
            if new == st and not _may_graze(x0, s0, x1, s1, e0, e1, hs, st, bvec):
                return (zn if events == 0 else restart(zn, st, r, T, m)), xs1, st, 0
            hit = _locate(x0, s0, x1, s1, e0, e1, hs, st, new, bvec)
            if hit is not None:
                theta, j, s_j = hit
                tm = t0 + theta * hs
                rm = r if piecewise else _rho(model, hz, np.array([tm]))[0]
                Tm = terms(*inputs_at(tm), rm[None, :])
                st2 = st[:j] + (s_j,) + st[j + 1 :]
                # the acceleration at the change from the equilibrium there (the same in
                # exact arithmetic; the rule's own divides by a short sub-step squared)
                zm = restart(step(z, st, theta * hs, rm, Tm, 0, None), st2, rm, Tm, 0)
                xm = (DZV @ zm).tolist()
                return advance(
                    zm, xm, st2, (1 - theta) * hs, r, T, m, None, tm, (Tm, 0), events + 1
                )
        if new == st:
            return (zn if events == 0 else restart(zn, st, r, T, m)), xs1, st, 0
        st = new
        for _ in range(MAX_NEWTON):
            zn = step(z, st, hs, r, T, m, key)
            xs1 = (DZV @ zn).tolist()
            new = _state([x - e for x, e in zip(xs1, e1)], bvec)
            if new == st:
                break
            st = new
        else:
            return zn, xs1, st, 1
        return (zn if events == 0 else restart(zn, st, r, T, m)), xs1, st, 0

    def restart(z, st, r, T, m):
        """The acceleration of the equilibrium at sample ``m`` at the levels ``r``."""
        q, v = z[:n], z[n : 2 * n]
        acc = Minv @ (load_at(T, m, r, st) - C @ v - stiffness(r, st) @ q)
        return np.concatenate([q, v, acc])

    if initial is None or isinstance(initial, str):
        us = model.u_static
        q0 = _static(model, model.Gc @ us + sum((e.GV @ us[e.inputs] for e in els), np.zeros(n)))
        if bl:
            q0 = _static_contact(model, q0, bl, Db, bvec)
        v0 = np.zeros(n)
        if offset is not None:
            q0, v0 = q0 + offset[0], v0 + offset[1]
    else:
        q0, v0 = initial
    Z = np.empty((n_t, 3 * n))
    S = np.empty((n_t, len(bl)), dtype=np.int8)
    Dz = np.hstack([Db, np.zeros((len(bl), 2 * n))])
    Dv = np.hstack([np.zeros((len(bl), n)), Db, np.zeros((len(bl), n))])
    DZV, nb = np.vstack([Dz, Dv]), len(bl)
    # each step's stiffness level as a tuple: where it changes the acceleration jumps
    lid = _Levels(rho if piecewise and els else np.zeros((n_t, 0)))
    kern = _Kernel.make(model, code, t, u, ud, bl, split, lid, DZV, bvec, kbd, amps, freqs)
    if kern is not None:
        kern.substeps(split, ends, sub_in)
        # the compiled loop forms its own loads: the few Python steps left (a start,
        # Newton's iterations) take their terms one sample at a time, not as arrays
        # over the whole run (a fifth of a long run's time, for a handful of samples)
        cached: dict = {}

        def grid_at(k):
            T = cached.get(k)
            if T is None:
                if len(cached) >= 64:
                    cached.clear()
                T = cached[k] = terms(u[k : k + 1], ud[k : k + 1], rho[k : k + 1])
            return T, 0
    else:
        grid = terms(u, ud, rho)

        def grid_at(k):
            return grid, k

    st = _state((Db @ q0 - grid_at(0)[0][3][0]).tolist(), bvec) if bl else ()
    r_now = lid[1] if n_t > 1 else lid[0]
    z = restart(np.concatenate([q0, v0, np.zeros(n)]), st, rho[min(1, n_t - 1)], *grid_at(0))
    Z[0], S[0] = z, st
    xs = (DZV @ z).tolist()
    start = grid_at(0)  # the terms at the start of the next (sub-)step
    unresolved = 0
    plain = [(None, h, None)]
    k = 0
    while k + 1 < n_t:
        k += 1
        if kern is not None:
            k_new, reason = kern.run(k, z, xs, st, Z, S, r_now)
            stepping.calls["compiled"] += k_new - k
            stepping.calls["python"] += int(k_new < n_t and reason != stepping.MISSING)
            if k_new > k:
                z, xs, st = kern.z.copy(), kern.xs.tolist(), tuple(int(x) for x in kern.st)
                start, r_now = grid_at(k_new - 1), tuple(kern.cur.tolist())
            if k_new >= n_t:
                break
            k = k_new
            if reason == stepping.MISSING:  # form it as the Python step would, then go on
                full = (code[k], st)
                pg = cache.get(full)
                if pg is None:
                    pg = propagator(h, rho[k], st)
                    if len(cache) < 4096:
                        cache[full] = pg
                kern.store(code[k], st, pg)
                k -= 1
                continue
        for m, hs, r in split.get(k, plain):
            if m is None:
                r, key, rid = rho[k], (None if code is None else (code[k],)), lid[k]
                (T, m), t_end = grid_at(k), t[k]
            else:
                rid = tuple(r.tolist())
                T, key, t_end = extra, ("split", round(hs / h, 9), rid), ends[m]
            if rid != r_now:
                z = restart(z, st, r, *start)
                r_now = rid
            z, xs, st, bad = advance(z, xs, st, hs, r, T, m, key, t_end - hs, start)
            unresolved += bad
            start = (T, m)
        Z[k] = z
        if bl:
            S[k] = st
    return Z[:, :n], Z[:, n : 2 * n], Z[:, 2 * n :], S, unresolved


#: Runs of at least this many steps take their plain steps in the compiled loop
#: (:mod:`geartrain.numeric.stepping`); shorter ones do not pay for loading numba.
KERNEL_MIN_STEPS = 2_000
#: The most memory the compiled loop's propagators may take, bytes.
KERNEL_MAX_BYTES = 64e6


def _level_codes(rho: np.ndarray) -> tuple[np.ndarray, int]:
    """A code per sample for each distinct row of stiffness levels ``rho`` (n_t,
    n_elements), and their number: the elements' own distinct values combined (a
    row-wise ``np.unique`` sorts the rows, which costs far more)."""
    flat = np.zeros(len(rho), dtype=np.int64)
    mult = 1
    for i in range(rho.shape[1]):
        values, inv = np.unique(rho[:, i], return_inverse=True)
        flat += inv.reshape(-1) * mult
        mult *= len(values)
    _, code = np.unique(flat, return_inverse=True)
    code = code.reshape(-1)
    return code, int(code.max()) + 1 if len(code) else 0


class _Levels:
    """Each sample's stiffness levels as a tuple (the key a restart compares), formed
    when asked for: a run reads a few of its samples'."""

    def __init__(self, rho: np.ndarray):
        self.rho = rho

    def __getitem__(self, k) -> tuple:
        return tuple(self.rho[k].tolist())


class _Kernel:
    """The compiled steps of one run (:mod:`geartrain.numeric.stepping`): the system,
    the inputs and the propagators by level and contact state, as arrays."""

    @classmethod
    def make(cls, model, code, t, u, ud, bl, split, lid, DZV, bvec, kbd, amps, freqs):
        """The kernel of a run, or None where it does not pay or cannot be used (a
        smooth stiffness, a short run, too many contact states, no numba)."""
        n_t, n = len(t), model.n
        if code is None or n_t < KERNEL_MIN_STEPS:
            return None
        els = model.elements
        nb = len(bl)
        first = np.unique(code, return_index=True)[1]
        levels = {int(code[k]): lid[k] for k in first.tolist()}
        n_levels = max(levels) + 1 if levels else 1
        n3 = 3 * n
        if 8.0 * n_levels * 3**nb * n3 * (n3 + n) > KERNEL_MAX_BYTES:
            return None
        loop = stepping.load()
        if loop is None:
            return None
        self = cls()
        self.loop, self.nb, self.h = loop, nb, float(t[1] - t[0])
        self.PP = np.zeros((n_levels, 3**nb, n3, n3))
        self.GG = np.zeros((n_levels, 3**nb, n3, n))
        self.have = np.zeros((n_levels, 3**nb), dtype=bool)
        self.code = np.asarray(code, dtype=np.intp)
        self.levels = np.zeros((n_levels, len(els)))
        for c, lv in levels.items():
            self.levels[c, :] = lv
        n_in = len(model.u_static)
        f64 = np.ascontiguousarray
        self.args = dict(
            U=f64(u, dtype=float),
            UD=f64(ud, dtype=float),
            t=f64(t, dtype=float),
            M=f64(model.M, dtype=float),
            C=f64(model.C, dtype=float),
            M_inv=f64(np.linalg.inv(model.M)),
            K0=f64(model.P.K0, dtype=float),
            Kel=f64(np.array([e.K for e in els], dtype=float).reshape(len(els), n, n)),
            Gc=f64(model.Gc, dtype=float),
            Gr=f64(model.Grate, dtype=float),
        )
        GV = np.zeros((len(els), n, n_in))
        for i, e in enumerate(els):
            GV[i][:, e.inputs] = e.GV
        W = np.zeros((nb, n_in))
        for j, i in enumerate(bl):
            W[j, els[i].inputs] = els[i].w
        pos = np.full(len(els), -1, dtype=np.intp)
        for j, i in enumerate(bl):
            pos[i] = j
        Ure = np.array([np.real(U) for _, U in amps], dtype=float).reshape(-1, n_in)
        Uim = np.array([np.imag(U) for _, U in amps], dtype=float).reshape(-1, n_in)
        F = np.array([freqs * hm for hm, _ in amps], dtype=float).reshape(-1, n_in)
        self.args.update(
            GV=GV,
            W=W,
            bl=np.asarray(bl, dtype=np.intp),
            pos=pos,
            kbd=f64(np.array(kbd, dtype=float).reshape(nb, n)),
            DZV=f64(DZV, dtype=float),
            bvec=np.array(bvec, dtype=float),
            us=f64(model.u_static, dtype=float),
            Ure=Ure,
            Uim=Uim,
            F=F,
        )
        return self

    def substeps(self, split, ends, inputs) -> None:
        """The sub-steps of the steps split at a stiffness jump (``split``: step ->
        ``[(m, length, levels)]``; ``ends``, ``inputs``: each sub-step's end time and
        the inputs and rates there), as the arrays the loop reads."""
        n_t, n_el, n_in = len(self.code), self.levels.shape[1], self.args["U"].shape[1]
        count = np.zeros(n_t + 1, dtype=np.intp)
        rows = []
        for k in sorted(split):
            count[k + 1] = len(split[k])
            rows += split[k]
        self.sub = np.cumsum(count)
        ms = [m for m, _, _ in rows]
        self.sub_h = np.array([hs for _, hs, _ in rows], dtype=float)
        self.sub_t = np.asarray(ends, dtype=float)[ms] if rows else np.zeros(0)
        self.sub_lev = np.zeros((len(rows), n_el))
        for i, (_, _, r) in enumerate(rows):
            self.sub_lev[i] = r
        if rows:
            self.sub_U = np.ascontiguousarray(inputs[0][ms], dtype=float)
            self.sub_UD = np.ascontiguousarray(inputs[1][ms], dtype=float)
        else:
            self.sub_U = self.sub_UD = np.zeros((0, n_in))

    def store(self, c, st, pg) -> None:
        """The propagator of level ``c`` in contact states ``st``; its displacement rows
        kept as the change ``X - I`` (the loop forms the rate and acceleration from that
        change, as the rule does, rather than from the larger displacement)."""
        s = sum((x + 1) * 3**j for j, x in enumerate(st))
        self.PP[c, s], self.GG[c, s] = pg
        n = pg[1].shape[1]
        self.PP[c, s, :n, :n] -= np.eye(n)
        self.have[c, s] = True

    def run(self, k, z, xs, st, Z, S, r_now):
        """The steps from ``k`` on; ``(first step not taken, reason)``; the state
        reached is in ``self.z``, ``self.xs``, ``self.st``, the levels of its last
        (sub-)step in ``self.cur``. ``r_now``: the levels of the (sub-)step before
        (where a step's differ, the loop restarts the acceleration at its levels first,
        as the Python step does)."""
        self.z = np.array(z, dtype=float)
        self.xs = np.array(xs, dtype=float).reshape(2 * self.nb)
        self.st = np.array(st, dtype=np.int8).reshape(self.nb)
        self.cur = np.array(r_now, dtype=float).reshape(self.levels.shape[1])
        a = self.args
        return self.loop(
            k, len(Z), self.z, self.xs, self.st, Z, S, self.PP, self.GG, self.have,
            self.code, self.cur, self.sub, self.sub_h, self.sub_t, self.sub_lev, self.sub_U,
            self.sub_UD, self.levels, a["U"], a["UD"], a["t"], a["M"],
            a["C"], a["M_inv"], a["K0"], a["Kel"], a["Gc"], a["Gr"], a["GV"], a["W"],
            a["bl"], a["pos"], a["kbd"], a["DZV"], a["bvec"], self.h, a["us"], a["Ure"],
            a["Uim"], a["F"],
        )  # fmt: skip


def _cubic_roots(f0, d0, f1, d1) -> list[float]:
    """The roots inside ``(0, 1)`` of the Hermite cubic with values ``f0, f1`` and
    (step-scaled) slopes ``d0, d1`` at its ends, ascending: the compiled loop's own
    function (``stepping.python.cubic_roots``), called as plain Python."""
    out = [0.0, 0.0, 0.0]
    return out[: stepping.python.cubic_roots(f0, d0, f1, d1, out)]


def _locate(x0, s0, x1, s1, e0, e1, hs, st, new, bvec):
    """The first change of contact inside a step, ``(theta, j, state)``: the fraction of
    the step at which mesh ``j`` reaches the edge of its dead zone, and its state after.

    Each mesh's deflection over the step is the cubic (Hermite) through its values
    ``x0, x1`` and rates ``s0, s1`` at both ends (the rule's own displacement is exact
    to that order), its STE the straight line from ``e0`` to ``e1``. A mesh whose state
    is the same at both ends is checked too: its teeth may part (or touch) and close
    again inside the step (a short loss of contact that the ends do not show).
    ``None`` when no crossing is found inside the step."""
    best = None
    for j, (a, b) in enumerate(zip(st, new)):
        de = e1[j] - e0[j]
        g0, g1 = x0[j] - e0[j], x1[j] - e1[j]
        d0, d1 = s0[j] * hs - de, s1[j] * hs - de
        if a != b:
            # the edge crossed first on the way from a to b, and the state beyond it
            if a == DRIVE or (a == FREE and b == DRIVE):
                edges = [(0.0, FREE if a == DRIVE else DRIVE)]
            else:
                edges = [(-bvec[j], FREE if a == BACK else BACK)]
        else:
            edges = {DRIVE: [(0.0, FREE)], BACK: [(-bvec[j], FREE)]}.get(
                a, [(0.0, DRIVE), (-bvec[j], BACK)]
            )
        for edge, after in edges:
            roots = _cubic_roots(g0 - edge, d0, g1 - edge, d1)
            if a == b:
                # a crossing and its return: a tangency (a double root) is none
                roots = roots[:1] if len(roots) >= 2 and roots[1] - roots[0] > EVENT_TOL else []
            elif not roots and g0 != g1:
                theta = (g0 - edge) / (g0 - g1)  # the chord, if the cubic's root fell on an end
                roots = [theta] if EVENT_TOL < theta < 1 - EVENT_TOL else []
            if roots and (best is None or roots[0] < best[0]):
                best = (roots[0], j, after)
    return best


def _may_graze(x0, s0, x1, s1, e0, e1, hs, st, bvec) -> bool:
    """Whether a mesh whose state is the same at both ends of a step may leave it
    inside (the compiled loop's ``stepping.python.graze``, called as plain Python)."""
    return stepping.python.graze(x0, s0, x1, s1, e0, e1, hs, st, bvec)


def _static_contact(model: _Model, q_lin, bl, Db, bvec) -> np.ndarray:
    """The static equilibrium with the dead zones: a mesh that the load closes on its
    back flank (``x < 0``) sits a backlash further, ``K q = f - sum_back k b d``."""
    els = model.elements
    eps = np.array([model.u_static[els[i].inputs] @ els[i].w for i in bl])
    shift = np.zeros_like(q_lin)
    for _ in range(MAX_NEWTON):
        st = _state((Db @ (q_lin + shift) - eps).tolist(), bvec)
        f = np.zeros_like(q_lin)
        for j, i in enumerate(bl):
            if st[j] == BACK:
                f -= els[i].k * bvec[j] * els[i].d
        new = _static(model, f)
        if np.array_equal(new, shift):
            break
        shift = new
    return q_lin + shift


def static_mesh_forces(train, load, *, reaction: str | None = None) -> tuple[dict, dict, dict]:
    """The static force of every mesh under constant torques, balanced as
    :func:`simulate` balances its ``load``.

    Parameters
    ----------
    train : GearTrain
    load : mapping
        ``{body: torque}``: bare numbers in the train's system or strings with a unit
        (``"100 N m"``). One torque alone is balanced by a reaction at the output (the
        torque-carrying body the kinematics couples that lies farthest from the loaded
        one), or at ``reaction``.
    reaction : str, optional
        The body whose torque balances ``load``.

    Returns
    -------
    forces : dict of str to float
        ``{mesh: force}``, signed as the mesh's ``mesh_force`` output, in the train's
        force unit: the mean system's static deflection under the balanced torques.
    torques : dict of str to float
        ``{body: torque}``: every torque applied, in the train's system, the reaction
        included.
    reaction : dict of str to float
        ``{body: torque}`` of the reaction supplied (empty when none was needed).

    Raises
    ------
    ParameterError, TopologyError
        As :func:`simulate` for its ``load`` and ``reaction``: an unknown body, a bad
        torque, torques that do not balance.
    """
    model = _Model(
        train,
        backlash=None,
        load=load,
        excitation=None,
        damping=SPEED_DAMPING,
        outputs=None,
        reaction=reaction,
    )
    us = model.u_static
    q = _static(model, model.Gc @ us + sum((e.GV @ us[e.inputs] for e in model.elements), 0.0))
    y = model.Rq @ q + model.D @ us
    forces = {
        comp: float(y[i])
        for i, (okind, comp, part) in enumerate(model.P.channels.outputs)
        if okind == "mesh_force" and part is None
    }
    return forces, dict(model.load), dict(model.reaction)


def _static(model: _Model, f: np.ndarray) -> np.ndarray:
    """The static deflection of the mean system under ``f``, without rigid-body motion."""
    Phi, lam, rigid = model._Phi, model._lam, model._rigid
    flex = ~rigid
    return Phi[:, flex] @ ((Phi[:, flex].T @ f) / lam[flex])


def _recover(model: _Model, hz, t, u, ud, q, v, states):
    """Every output over time, with the stiffness variation and the dead zone."""
    rows = model.rows
    Rq, Rv, D, Dr = model.Rq[rows], model.Rv[rows], model.D[rows], model.D_rate[rows]
    y = q @ Rq.T + u @ D.T
    # the rate terms vanish under modal damping (the elastic force alone): a product
    # of zeros over every sample is a third of the recovery's time, for nothing
    if np.any(Rv):
        y += v @ Rv.T
    if np.any(Dr):
        y += ud @ Dr.T
    # the stiffness at each sample: a piecewise-constant one's level just before it (the
    # level of the last sub-step to end there; just after, at the first sample), not
    # the level at the step's midpoint, which a jump inside the step differs from
    if _piecewise(model) and len(t) > 1:
        eps = 1e-7 * (t[1] - t[0])
        rho = _rho(model, hz, np.concatenate([[t[0] + eps], t[1:] - eps]))
    else:
        rho = _step_rho(model, hz, t)
    where = {int(r): j for j, r in enumerate(rows)}
    contact = {}
    bl = [e for e in model.elements if e.backlash is not None]
    for i, e in enumerate(model.elements):
        for r in e.forces:
            j = where.get(int(r))
            if j is None:
                continue
            el = q @ model.Rq[r] + u @ model.D[r]  # the elastic part at the mean stiffness
            if e.backlash is not None:
                s = states[:, bl.index(e)]
                x = q @ e.d - u[:, e.inputs] @ e.w
                gap = np.where(s == DRIVE, 0.0, np.where(s == FREE, x, -e.backlash))
                new = rho[:, i] * (el - e.row_scale[int(r)] * gap)
            else:
                new = rho[:, i] * el
            y[:, j] += new - el
    for j, e in enumerate(bl):
        contact[e.name] = states[:, j].astype(np.int8)
    return y, contact


@dataclass(repr=False)
class SweepResult(Result):
    """A speed sweep up and then down (:func:`simulate_sweep`).

    Attributes
    ----------
    train, input : str
    speeds_rpm : ndarray (n,)
        The speeds, ascending; the down-sweep's values are in the same order.
    mesh_hz : dict
        ``{mesh: array (n,)}``, each toothed mesh's frequency.
    up, down : dict
        ``{mesh: {"rms": array, "peak": array, "loss": array}}``: the RMS and the peak
        of the dynamic mesh force (the force less its mean over the window) and the
        fraction of the window with the teeth apart (0 without backlash), per speed.
    backlash : dict
    periods : int
        Mesh periods simulated at each speed.
    units : str
    rtol : float or None
        The accuracy asked of every speed's run (None: a fixed step was given).
    accuracy : dict
        ``{"up": array (n,), "down": array (n,)}``: each speed's estimated error, the
        largest of its meshes' outputs against their ranges (:attr:`Simulation.accuracy`;
        NaN where a fixed step gives no estimate).
    steps_per_period : dict
        ``{"up": array (n,), "down": array (n,)}``: the finest step of each speed's run.

    Every value is real. ``print()`` shows the RMS force up and down per speed.
    """

    train: str
    input: str
    speeds_rpm: np.ndarray
    mesh_hz: dict[str, np.ndarray]
    up: dict[str, dict[str, np.ndarray]]
    down: dict[str, dict[str, np.ndarray]]
    backlash: dict[str, float]
    periods: int
    units: str = "SI"
    rtol: float | None = None
    accuracy: dict[str, np.ndarray] = field(default_factory=dict)
    steps_per_period: dict[str, np.ndarray] = field(default_factory=dict)

    drawer: ClassVar[str] = "sweep"
    arrays: ClassVar[tuple[str, ...]] = ("speeds_rpm",)

    def _title(self) -> str:
        n = self.speeds_rpm
        return (
            f"{self.train!r}, {self.input!r} at {n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds, up "
            f"and down), meshes {', '.join(self.up)}, {self.periods} periods each, units "
            f"{self.units}"
        )

    def summary(self) -> str:
        """Per speed and mesh: the RMS dynamic mesh force speeding up and slowing down,
        and the fraction of the time the teeth were apart.

        Returns
        -------
        str
        """
        heads = ["rpm"]
        for m in self.up:
            heads += [f"{m} RMS up", f"{m} RMS down", f"{m} apart up", f"{m} apart down"]
        rows = []
        for i, n in enumerate(self.speeds_rpm):
            row = [f"{n:.6g}"]
            for m in self.up:
                row += [f"{self.up[m]['rms'][i]:.4g}", f"{self.down[m]['rms'][i]:.4g}"]
                row += [f"{self.up[m]['loss'][i]:.1%}", f"{self.down[m]['loss'][i]:.1%}"]
            rows.append(row)
        head = f"{self.train}: speed sweep of {self.input!r}; forces in {self.units}"
        out = head + "\n" + table(heads, rows, left=())
        est = [a for a in self.accuracy.values() if len(a) and np.any(np.isfinite(a))]
        if est:
            worst = max(float(np.nanmax(a)) for a in est)
            out += f"\naccuracy: estimated error at most {worst:.2e} of the meshes' ranges" + (
                f" (rtol {self.rtol:g})" if self.rtol is not None else ""
            )
        elif self.rtol is None:
            out += "\naccuracy: not estimated (a fixed step was given)"
        return out

    def hysteresis(self, mesh: str, what: str = "rms") -> np.ndarray:
        """``up - down`` of the RMS (or ``"peak"``) dynamic force of ``mesh``, per speed:
        nonzero where the two sweeps are on different branches (the jump).

        Parameters
        ----------
        mesh : str
            The mesh's name.
        what : {"rms", "peak", "loss"}, optional
            The RMS (default) or peak dynamic force, or the contact-loss fraction.

        Returns
        -------
        ndarray, shape (n,)
            Per speed of :attr:`speeds_rpm`, force in the train's units (``"loss"``:
            a fraction).
        """
        if mesh not in self.up:
            raise TopologyError(f"sweep: no mesh {mesh!r} (meshes: {list(self.up)})")
        if what not in ("rms", "peak", "loss"):
            raise ParameterError(f"sweep: what must be 'rms', 'peak' or 'loss', got {what!r}")
        return self.up[mesh][what] - self.down[mesh][what]

    def to_dict(self) -> dict:
        """Plain JSON data.

        Returns
        -------
        dict
        """

        def lists(d):
            return {m: {k: v.tolist() for k, v in x.items()} for m, x in d.items()}

        return {
            "train": self.train,
            "input": self.input,
            "units": {
                "system": self.units,
                "speeds_rpm": "rpm of the input body",
                "mesh_frequency_hz": "Hz",
                "rms": f"force [{self.units}]",
                "peak": f"force [{self.units}]",
                "loss": "fraction of the window with the teeth apart, 0-1",
                "backlash": f"length [{self.units}]",
                "accuracy": "estimated error of each speed's run against its meshes' ranges",
            },
            "speeds_rpm": self.speeds_rpm.tolist(),
            "mesh_frequency_hz": {m: f.tolist() for m, f in self.mesh_hz.items()},
            "up": lists(self.up),
            "down": lists(self.down),
            "backlash": self.backlash,
            "periods": self.periods,
            # issue 23: each speed's accuracy (null: a fixed step, not estimated)
            "rtol": self.rtol,
            "accuracy": {
                w: [None if not np.isfinite(x) else float(x) for x in a]
                for w, a in self.accuracy.items()
            },
            "steps_per_period": {w: [int(x) for x in a] for w, a in self.steps_per_period.items()},
        }

    def plot(
        self, mesh: str | None = None, *, ax=None, path=None, overwrite: bool = False, what="rms"
    ):
        """The up- and down-sweep's dynamic mesh force against speed
        (:func:`~geartrain.views.plotting.plot_sweep`).

        Parameters
        ----------
        mesh : str, optional
            The mesh drawn (default: the first).
        ax : matplotlib.axes.Axes, optional
        path : str or Path, optional
            Also save it there (atomically).
        overwrite : bool
            Replace an existing ``path``.
        what : {"rms", "peak", "loss"}

        Returns
        -------
        matplotlib.axes.Axes
        """
        if mesh is not None and mesh not in self.up:
            raise TopologyError(f"sweep: no mesh {mesh!r} (meshes: {list(self.up)})")
        if what not in ("rms", "peak", "loss"):
            raise ParameterError(f"sweep: what must be 'rms', 'peak' or 'loss', got {what!r}")
        mesh = next(iter(self.up)) if mesh is None else mesh
        return super().plot(ax=ax, path=path, overwrite=overwrite, mesh=mesh, what=what)


def simulate_sweep(
    train,
    *,
    input: str,
    rpm,
    periods: int = 150,
    drop: float = 0.5,
    backlash=None,
    load: Mapping[str, float] | None = None,
    excitation=None,
    damping: Any = SPEED_DAMPING,
    steps_per_period: int | None = None,
    allow_coarse: bool = False,
    rtol: float | None = None,
) -> SweepResult:
    """Step the speed up through ``rpm`` and back down, each speed starting from the
    last state of the one before, and report the dynamic mesh forces of both sweeps.

    Near a mesh resonance with backlash the two differ: speeding up, the response
    follows the large-amplitude (contact-loss, softening) branch until it drops; slowing
    down it stays on the small one until it jumps up (Kahraman and Singh 1991).

    Parameters
    ----------
    train : GearTrain
    input : str
        The body whose speed is given.
    rpm : float, array_like or Sweep
        Input speeds, rpm, > 0: one, an ascending array of them, or
        :class:`~geartrain.Sweep` ``(start, stop, points)``
        (:mod:`geartrain.quantities.speeds`).
    periods : int
        Mesh periods simulated at each speed (>= 2).
    drop : float
        The fraction of them dropped as transient before the forces are measured.
    backlash, load, excitation, damping, steps_per_period, allow_coarse, rtol
        As for :func:`simulate` (``damping`` by default
        :data:`~geartrain.analysis.damping.SPEED_DAMPING`): every speed's run reaches
        ``rtol`` (default 1e-3 of its meshes' ranges) by step halving and Richardson's
        extrapolation, and reports the accuracy it reached (:attr:`SweepResult.accuracy`);
        ``steps_per_period`` is a fixed step instead, with no estimate.

    Returns
    -------
    SweepResult
    """
    speeds = check_rpm(_where(train), rpm, minimum=0.0, strict=True)  # before it is read

    train = frozen(train)  # read once: a prepared system or a snapshot
    if isinstance(periods, bool) or not isinstance(periods, numbers.Integral) or periods < 2:
        raise ParameterError(f"{_where(train)}: periods must be an integer >= 2, got {periods!r}")
    drop = check_number(_where(train), "drop", drop, minimum=0.0, strict=False)
    if drop >= 1:
        raise ParameterError(f"{_where(train)}: drop must be below 1, got {drop!r}")
    if rtol is not None and steps_per_period is not None:
        raise ParameterError(
            f"{_where(train)}: give rtol (the accuracy) or steps_per_period (a fixed "
            "step), not both"
        )
    if rtol is not None:
        rtol = check_number(_where(train), "rtol", rtol, minimum=0.0)
        if rtol >= 1:
            raise ParameterError(f"{_where(train)}: rtol must be below 1, got {rtol!r}")
    elif steps_per_period is None:
        rtol = DEFAULT_RTOL
    model, _, _ = _prepare(
        train,
        1.0,
        None,
        "newmark",
        backlash=backlash,
        load=load,
        excitation=excitation,
        damping=damping,
        outputs=["mesh_force"],
        input=input,
    )
    _, f_low = model.frequencies(float(speeds[0]))
    N = None if rtol is not None else model.steps(f_low, steps_per_period, allow_coarse)
    meshes = [c for _, c, _ in model.outputs]
    n = len(speeds)

    def blank():
        return {m: {k: np.zeros(n) for k in ("rms", "peak", "loss")} for m in meshes}

    up, down = blank(), blank()
    accuracy = {"up": np.full(n, np.nan), "down": np.full(n, np.nan)}
    steps = {"up": np.zeros(n, dtype=int), "down": np.zeros(n, dtype=int)}
    hz_of = {}
    state = None
    for way, order, out in (("up", range(n), up), ("down", range(n - 1, -1, -1), down)):
        for i in order:
            hz, f_ref = model.frequencies(float(speeds[i]))
            T = 1.0 / f_ref
            sim = _run(
                model,
                float(speeds[i]),
                periods * T,
                math.floor(periods * drop) * T,
                N,
                True if N is not None else allow_coarse,
                state,
                rtol,
            )
            state = sim.final
            if sim.accuracy is not None:
                accuracy[way][i] = sim.accuracy
            steps[way][i] = sim.runs[-1] if sim.runs else sim.steps_per_period
            w = sim.window
            for m in meshes:
                F = sim.mesh_force(m)[w]
                dyn = F - F.mean()
                out[m]["rms"][i] = math.sqrt(float(np.mean(dyn**2)))
                out[m]["peak"][i] = float(np.abs(dyn).max())
                if m in sim.contact:
                    out[m]["loss"][i] = sim.contact_loss(m)
            for m, f in hz.items():
                hz_of.setdefault(m, np.zeros(n))[i] = f
    return SweepResult(
        train.name,
        input,
        speeds,
        hz_of,
        up,
        down,
        dict(model.backlash),
        int(periods),
        train.units,
        rtol=rtol,
        accuracy=accuracy,
        steps_per_period=steps,
    )
