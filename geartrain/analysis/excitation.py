"""Harmonic excitation: the amplitudes of the input channels, and nothing else.

Every excitation is a complex amplitude per frequency; excitations superpose, and each
can be switched on alone. The laws that turn amplitudes into loads live in the kinds'
energies (a mesh's friction force ``mu (k epsilon_f + W)``, see
:mod:`geartrain.components.mesh`); an :class:`Excitation` only says how large each
input is, from the channel list and the default amplitudes the components' fields give
(a mesh's own ``ste``). It never reads the train.

* **STE** ``epsilon`` along each mesh's LOA (Eq. 2.1): the mesh's own ``ste`` by
  default, or a constant or a function of frequency (Hz) for every mesh or per mesh;
* **sliding friction** along each mesh's OLOA, equal and opposite on the two gears:
  ``F_f = mu k_m epsilon`` (Eq. 2.2, the default reading ``friction_load="ste"``) or
  ``F_f = mu W`` with a given normal load ``W`` (``friction_load="normal"``); it is in
  phase with the STE;
* **torque** on any inertia node or gear (motor or load torque fluctuation), which the
  thesis left out.

An excitation reads each input's *role* from its kind (:attr:`Kind.roles
<geartrain.components.base.Kind.roles>`), never its name: ``ste`` (the STE that loads
the LOA), ``friction_ste`` (the STE that sizes the friction force), ``normal_load``
(``W``) and ``torque``. A kind from outside joins a role by declaring it (its own
torque input is then driven by ``torque={body: ...}``); an input with no role, or with a
role this model does not name, acts with its default amplitude unless ``inputs=``
gives one.
"""

from __future__ import annotations

import cmath
import math
import numbers
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from geartrain.analysis.orders import hunting_term, term
from geartrain.components import input_role
from geartrain.errors import ParameterError, TopologyError

Amplitude = float | complex | Callable[[np.ndarray], Any]


def _constant(where: str, value: Any, *, nonneg: bool) -> complex:
    """A constant amplitude as a complex number, after checking type, finiteness and
    (for a real value, where ``nonneg``) sign."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Number):
        raise ParameterError(
            f"{where} must be a number or a function of frequency, got "
            f"{type(value).__name__} {value!r}"
        )
    try:
        z = complex(value)
    except (OverflowError, TypeError, ValueError):  # an int beyond the float range
        raise ParameterError(f"{where} must be finite, got {value!r:.40}") from None
    if not cmath.isfinite(z):
        raise ParameterError(f"{where} must be finite, got {value!r}")
    if nonneg and isinstance(value, numbers.Real) and z.real < 0:
        raise ParameterError(f"{where} must be >= 0, got {value!r}")
    return z


def _check_amplitude(where: str, value: Any, *, nonneg: bool) -> None:
    """A constant or a function of frequency; constants are checked now."""
    if not callable(value):
        _constant(where, value, nonneg=nonneg)


def _check_mapping(where: str, value: Any, key_shape: str) -> Mapping:
    if not isinstance(value, Mapping):
        raise ParameterError(f"{where} must be {key_shape}, got {type(value).__name__} {value!r}")
    return value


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
        out = np.full(f_hz.shape, _constant(where, value, nonneg=nonneg), dtype=complex)
    if not np.all(np.isfinite(out)):
        raise ParameterError(f"{where} must be finite, got non-finite values")
    if nonneg and np.isrealobj(out) and np.any(out < 0):
        raise ParameterError(f"{where} must be >= 0")
    return out.astype(complex)


def _friction_coefficient(mesh, mu) -> float:
    """A per-mesh friction coefficient: a finite real number >= 0."""
    where = f"excitation: friction coefficient of mesh {mesh!r}"
    ok = isinstance(mu, numbers.Real) and not isinstance(mu, (bool, np.bool_))
    try:
        x = float(mu) if ok else math.nan
    except OverflowError:  # an int beyond the float range
        x = math.nan
    if not (math.isfinite(x) and x >= 0):
        raise ParameterError(f"{where} must be a finite number >= 0, got {mu!r:.40}")
    return x


@dataclass
class Excitation:
    """Which excitations act, and how large they are.

    Parameters
    ----------
    ste : bool, number, callable or mapping
        ``True``: each mesh's own ``ste``. ``False``: no STE. A number or a function
        ``f(f_hz) -> array``: that amplitude at every mesh. A mapping
        ``{mesh: amplitude}``: per-mesh values; meshes not named keep their own ``ste``.
        A mesh's own STE at harmonic ``h`` is its ``ste`` field (the same at every
        harmonic), or order ``h`` of its ``ste_orders`` series where it has one
        (:mod:`geartrain.analysis.orders`).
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
    inputs : mapping
        ``{(component, input): amplitude}`` for any input channel, overriding all of the
        above for that channel: a constant or a function of frequency. An input of a
        kind the roles above do not name (a user's kind with its own input, say) acts
        with its default amplitude (the field the kind names for it) unless given here.
    force : mapping
        ``{dof: amplitude}``: a harmonic force (or moment) on a DOF of the train
        (``"p.x"``), in the DOF's positive sense and the train's units, beside every
        input channel: a constant or a function of frequency. A shaft-order source
        that is no input of a kind takes this path (an unbalance's force turning with
        its body, :func:`geartrain.analysis.orders.unbalance_force`).
    harmonic : int or Fraction
        The mesh harmonic ``h`` the response is at (1: the mesh frequency), or a
        hunting order ``Fraction(q, L)`` (``L`` a mesh's hunting cycle: the lines of
        a contact STE with pitch deviations; only those series act there). A mesh with
        a phase ``gamma`` (the fraction of a mesh cycle by which it lags, e.g. a
        planet's, :mod:`geartrain.model.planetary`) has its STE, friction and normal
        load multiplied by ``exp(-2 pi i h gamma)``: at the harmonics where a planetary
        set's phases cancel, the modes they would excite stay quiet.
    phased : bool
        ``False``: every mesh in phase (the phases are ignored).
    unbalance : str or sequence of str, optional
        A body (or bodies) whose ``unbalance`` ``m e`` (at ``unbalance_phase``) acts as
        the run-up's 1x source (``docs/campbell.md``): the frequency axis is the body's
        own spin frequency, ``Omega = 2 pi f``, and the force on its ``x``, ``y`` is
        ``F_x = m e Omega^2 exp(i s phi)``, ``F_y = -i s F_x``
        (:func:`geartrain.analysis.orders.unbalance_force`). It adds to every other
        excitation given (the meshes' own STE by default: :meth:`unbalance_only` for the
        unbalance alone). Read from the train when the response is solved, which
        refuses a body without ``unbalance`` or whose ``x``, ``y`` are held.
    unbalance_sense : {+1, -1}
        ``s``: the sense the unbalanced body turns, +1 counter-clockwise seen from +z
        (the run-up's ``sense`` times the sign of the body's speed).
    """

    ste: Any = True
    friction: Any = True
    friction_load: str = "ste"
    normal_load: Any = None
    torque: Mapping[str, Amplitude] = field(default_factory=dict)
    ste_load: bool = True
    inputs: Mapping[tuple[str, str], Amplitude] = field(default_factory=dict)
    harmonic: int = 1
    phased: bool = True
    force: Mapping[str, Amplitude] = field(default_factory=dict)
    unbalance: str | tuple[str, ...] | None = None
    unbalance_sense: int = 1

    def __post_init__(self):
        """Check every field's type, sign and finiteness now, naming the field (the
        names of meshes and nodes are checked against the train when it is solved)."""
        where = "excitation"
        if isinstance(self.ste, Mapping):
            for m, v in self.ste.items():
                if not isinstance(v, bool):
                    _check_amplitude(f"{where}: ste of mesh {m!r}", v, nonneg=True)
        elif not isinstance(self.ste, bool):
            _check_amplitude(f"{where}: ste", self.ste, nonneg=True)
        if isinstance(self.friction, Mapping):
            for m, mu in self.friction.items():
                if not isinstance(mu, bool):  # True/False: the mesh's own mu, or none
                    _friction_coefficient(m, mu)
        elif not isinstance(self.friction, bool):
            raise ParameterError(
                f"{where}: friction must be True, False or {{mesh: mu}}, got "
                f"{type(self.friction).__name__} {self.friction!r} (a coefficient for every "
                "mesh is a change of the train: train.set(mesh, 'friction', mu), or a Study)"
            )
        if not isinstance(self.friction_load, str) or self.friction_load not in ("ste", "normal"):
            raise ParameterError(
                f"{where}: friction_load must be 'ste' or 'normal', got {self.friction_load!r}"
            )
        if isinstance(self.normal_load, Mapping):
            for m, v in self.normal_load.items():
                _check_amplitude(f"{where}: normal_load of mesh {m!r}", v, nonneg=True)
        elif self.normal_load is not None:
            _check_amplitude(f"{where}: normal_load", self.normal_load, nonneg=True)
        for n, v in _check_mapping(f"{where}: torque", self.torque, "{node: amplitude}").items():
            if not isinstance(n, str):
                raise ParameterError(f"{where}: torque: node names are strings, got {n!r}")
            _check_amplitude(f"{where}: torque on {n!r}", v, nonneg=False)
        if not isinstance(self.ste_load, (bool, np.bool_)):
            raise ParameterError(f"{where}: ste_load must be True or False, got {self.ste_load!r}")
        h = self.harmonic
        if isinstance(h, Fraction) and h.denominator == 1:
            self.harmonic = h = int(h)
        integral = isinstance(h, numbers.Integral) and h >= 1
        hunting = isinstance(h, Fraction) and h > 0
        if isinstance(h, (bool, np.bool_)) or not (integral or hunting):
            raise ParameterError(
                f"{where}: harmonic must be a positive integer (a mesh order) or a "
                f"Fraction (a hunting order, Fraction(q, L)), got {h!r}"
            )
        if not isinstance(self.phased, (bool, np.bool_)):
            raise ParameterError(f"{where}: phased must be True or False, got {self.phased!r}")
        for d, v in _check_mapping(f"{where}: force", self.force, "{dof: amplitude}").items():
            if not isinstance(d, str):
                raise ParameterError(f"{where}: force: DOF names are strings, got {d!r}")
            _check_amplitude(f"{where}: force on {d!r}", v, nonneg=False)
        if self.unbalance is not None:
            bodies = (self.unbalance,) if isinstance(self.unbalance, str) else self.unbalance
            if not isinstance(bodies, (list, tuple)) or not bodies or not all(
                isinstance(b, str) for b in bodies
            ):
                raise ParameterError(
                    f"{where}: unbalance must be a body's name or a list of them, got "
                    f"{self.unbalance!r}"
                )
            repeated = sorted({b for b in bodies if bodies.count(b) > 1})
            if repeated:
                # refused here, not later as a force 'beside the unbalance' of itself
                raise ParameterError(
                    f"{where}: unbalance names body {repeated[0]!r} more than once (each "
                    "body's unbalance m e is its whole 1x source: give it once)"
                )
            self.unbalance = tuple(bodies)
        sense = self.unbalance_sense
        # a scalar first: `in` on an array raises numpy's ambiguous-truth ValueError
        if (
            isinstance(sense, (bool, np.bool_))
            or not isinstance(sense, numbers.Real)
            or sense not in (1, -1)
        ):
            raise ParameterError(
                f"{where}: unbalance_sense must be +1 or -1 (the body's sense of rotation), "
                f"got {self.unbalance_sense!r}"
            )
        shape = "{(component, input): amplitude}"
        for key, v in _check_mapping(f"{where}: inputs", self.inputs, shape).items():
            if not (
                isinstance(key, tuple) and len(key) == 2 and all(isinstance(k, str) for k in key)
            ):
                raise ParameterError(
                    f"{where}: inputs: keys are (component, input) strings, got {key!r}"
                )
            _check_amplitude(f"{where}: input {key[1]} of {key[0]!r}", v, nonneg=False)

    @classmethod
    def ste_only(cls) -> Excitation:
        """The meshes' own STE, no friction.

        Returns
        -------
        Excitation
            ``Excitation(ste=True, friction=False)``.
        """
        return cls(ste=True, friction=False)

    @classmethod
    def friction_only(cls) -> Excitation:
        """Friction from the meshes' own mu and STE, without the STE's own LOA load.

        Returns
        -------
        Excitation
            ``Excitation(ste=True, friction=True, ste_load=False)``.
        """
        return cls(ste=True, friction=True, ste_load=False)

    @classmethod
    def unbalance_only(cls, body, sense: int = 1) -> Excitation:
        """The unbalance of ``body`` alone, against its own spin frequency.

        Parameters
        ----------
        body : str or sequence of str
            The unbalanced body (bodies).
        sense : {+1, -1}
            Its sense of rotation (+1 counter-clockwise seen from +z).

        Returns
        -------
        Excitation
            ``Excitation(ste=False, friction=False, unbalance=body,
            unbalance_sense=sense)``.
        """
        return cls(ste=False, friction=False, unbalance=body, unbalance_sense=sense)

    def is_constant(self) -> bool:
        """Whether every amplitude is the same at every frequency.

        Returns
        -------
        bool
            True when no amplitude (STE, normal load, torque, input) is a function of
            frequency.
        """
        flat = []
        for v in (self.ste, self.normal_load, self.torque, self.inputs, self.force):
            flat += list(v.values()) if isinstance(v, Mapping) else [v]
        # an unbalance's force grows with the square of its frequency
        return self.unbalance is None and not any(callable(v) for v in flat)

    def field_changes(self, meshes: list[str]) -> dict[tuple[str, str], float]:
        """Fields this excitation replaces: ``{(mesh, "friction"): mu}``. The friction
        coefficient is a parameter of the mesh's energy, so a per-mesh ``mu`` is a
        change of the component, applied through the same forward map as a study's.

        Parameters
        ----------
        meshes : list of str
            The train's mesh names (a friction given for another name is refused).

        Returns
        -------
        dict of (str, str) to float
            ``{(mesh, "friction"): mu}``; empty unless ``friction`` is a per-mesh
            mapping of coefficients.
        """
        self._check_names("friction", self.friction, meshes)
        if not isinstance(self.friction, Mapping):
            return {}
        out = {}
        for m, mu in self.friction.items():
            if isinstance(mu, bool):
                continue
            out[(m, "friction")] = _friction_coefficient(m, mu)
        return out

    def amplitudes(
        self,
        inputs: list[tuple[str, str, str]],
        defaults: np.ndarray,
        f_hz: np.ndarray,
        phases: np.ndarray | None = None,
        series: Mapping[int, np.ndarray] | None = None,
        hunting: Mapping[int, tuple[int, np.ndarray]] | None = None,
    ) -> np.ndarray:
        """Channel amplitudes ``u``, shape ``(..., n_f, n_inputs)``.

        Parameters
        ----------
        inputs : list of (kind, component, input)
            The input channels (:attr:`Channels.inputs`).
        defaults : ndarray, shape (..., n_inputs)
            Their default amplitudes (:attr:`Channels.defaults`), possibly per case.
        f_hz : ndarray
            Frequencies, Hz.
        phases : ndarray, shape (..., n_inputs), optional
            Each input's phase in cycles (:attr:`Channels.phases`); see ``harmonic``.
        series : mapping, optional
            ``{column: complex terms c_1 ... c_n}``
            (:func:`geartrain.analysis.orders.input_series`): those inputs' own amplitude
            at harmonic ``h`` is ``c_h`` (0 beyond ``n``), in place of their default (a
            mesh's ``ste_orders`` in place of its ``ste``).
        hunting : mapping, optional
            ``{column: (L, terms)}`` (:func:`geartrain.analysis.orders.hunting_series`):
            at a hunting ``harmonic`` (a Fraction) those inputs' own amplitude is the
            term ``q = harmonic L``; every other input's own amplitude is 0 there (a
            flat ``ste`` acts at mesh orders only).

        Returns
        -------
        ndarray, complex
        """
        if self.friction_load not in ("ste", "normal"):
            raise ParameterError(
                f"excitation: friction_load must be 'ste' or 'normal', got {self.friction_load!r}"
            )
        roles = [input_role(k, inp) for k, _, inp in inputs]
        meshes = [name for (_, name, _), role in zip(inputs, roles) if role == "ste"]
        bodies = [name for (_, name, _), role in zip(inputs, roles) if role == "torque"]
        self._check_names("ste", self.ste, meshes)
        self._check_names("friction", self.friction, meshes)
        self._check_names("normal_load", self.normal_load, meshes)
        if not isinstance(self.torque, Mapping):
            raise ParameterError(
                f"excitation: torque must be {{node: amplitude}}, got {self.torque!r}"
            )
        for node in self.torque:
            if node not in bodies:
                raise TopologyError(
                    f"excitation: torque on unknown node {node!r} (known: {bodies})"
                )
        if not isinstance(self.inputs, Mapping):
            raise ParameterError(
                f"excitation: inputs must be {{(component, input): amplitude}}, got {self.inputs!r}"
            )
        channels = {(name, inp) for _, name, inp in inputs}
        for key in self.inputs:
            if key not in channels:
                raise TopologyError(
                    f"excitation: no input channel {key!r} (channels: {sorted(channels)})"
                )

        defaults = np.asarray(defaults, dtype=float)
        if not isinstance(self.harmonic, numbers.Integral):  # a hunting order
            defaults = np.zeros(defaults.shape, dtype=complex)
            for j, (cycles, terms) in (hunting or {}).items():
                defaults[..., j] = hunting_term(cycles, terms, self.harmonic)
        elif series:  # an input's series: its own amplitude at this harmonic
            defaults = defaults.astype(complex)
            for j, terms in series.items():
                defaults[..., j] = term(terms, self.harmonic)
        batch = defaults.shape[:-1]
        u = np.zeros(batch + (len(f_hz), len(inputs)), dtype=complex)
        ones = np.ones(len(f_hz))
        for j, ((_, name, inp), role) in enumerate(zip(inputs, roles)):
            own = defaults[..., j, None] * ones  # (..., n_f)
            if (name, inp) in self.inputs:
                u[..., j] = _amplitude(
                    f"excitation: {inp} of {name!r}", self.inputs[(name, inp)], f_hz, nonneg=False
                )
            elif role == "ste":
                u[..., j] = self._ste(name, own, f_hz) if self.ste_load else 0.0
            elif role == "friction_ste":
                if self._rubs(name) and self.friction_load == "ste":
                    u[..., j] = self._ste(name, own, f_hz)
            elif role == "normal_load":
                if self._rubs(name) and self.friction_load == "normal":
                    u[..., j] = self._normal_load(name, f_hz)
            elif role == "torque":
                if name in self.torque:
                    u[..., j] = _amplitude(
                        f"excitation: torque on {name!r}", self.torque[name], f_hz, nonneg=False
                    )
            else:  # no role this model names (a kind's own input): its default amplitude
                u[..., j] = own
        if self.phased and phases is not None and np.any(phases):
            lag = np.exp(-2j * np.pi * float(self.harmonic) * np.asarray(phases, dtype=float))
            u = u * lag[..., None, :]
        return u

    def forces(self, dofs: list[str], f_hz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The DOF forces of :attr:`force`: their DOF indices and amplitudes.

        Parameters
        ----------
        dofs : list of str
            The train's DOFs (a force on another name is refused).
        f_hz : ndarray, shape (n_f,)
            Frequencies, Hz.

        Returns
        -------
        index : ndarray of int, shape (k,)
        amplitudes : ndarray, complex, shape (n_f, k)
        """
        where = {d: i for i, d in enumerate(dofs)}
        index, cols = [], []
        for d, v in self.force.items():
            if d not in where:
                raise TopologyError(
                    f"excitation: force on {d!r}, which is no DOF of the train (a held "
                    "coordinate, or an unknown name)"
                )
            index.append(where[d])
            cols.append(_amplitude(f"excitation: force on {d!r}", v, f_hz, nonneg=False))
        amplitudes = np.stack(cols, axis=-1) if cols else np.zeros((len(f_hz), 0), complex)
        return np.array(index, dtype=np.intp), amplitudes

    @staticmethod
    def _check_names(what, value, meshes):
        if isinstance(value, Mapping):
            for m in value:
                if m not in meshes:
                    raise TopologyError(
                        f"excitation: {what} given for unknown mesh {m!r} (meshes: {meshes})"
                    )

    def _rubs(self, mesh: str) -> bool:
        mu = self.friction
        if isinstance(mu, Mapping):
            mu = mu.get(mesh, True)
        return mu is not False

    def _ste(self, mesh: str, own: np.ndarray, f_hz) -> np.ndarray:
        value = self.ste
        if isinstance(value, Mapping):
            value = value.get(mesh, True)
        if value is True:
            return own.astype(complex)
        if value is False:
            value = 0.0
        return _amplitude(f"excitation: ste of mesh {mesh!r}", value, f_hz, nonneg=True)

    def _normal_load(self, mesh: str, f_hz) -> np.ndarray:
        w = self.normal_load
        if isinstance(w, Mapping):
            if mesh not in w:
                raise ParameterError(f"excitation: normal_load missing for mesh {mesh!r}")
            w = w[mesh]
        if w is None:
            raise ParameterError(
                "excitation: friction_load='normal' needs normal_load (W per mesh)"
            )
        return _amplitude(f"excitation: normal_load of mesh {mesh!r}", w, f_hz, nonneg=True)


def refuse_unmodelled(excitation: Excitation, where: str, stage: str) -> None:
    """Refuse what an Excitation asks that the time-domain stages (the periodic state,
    the simulation) do not model, rather than leave it out unseen: a force on a DOF
    and an unbalance (each at a frequency of its own, not at a mesh order).

    Parameters
    ----------
    excitation : Excitation
    where : str
        The message's prefix (``"periodic"``, ``"simulate: train 'x'"``).
    stage : str
        The stage, for the message (``"the periodic state"``, ``"the time domain"``).

    Returns
    -------
    None

    Raises
    ------
    ParameterError
        Naming the DOFs or the bodies and the stages that take them.
    """
    if excitation.force:
        raise ParameterError(
            f"{where}: the Excitation's force on {', '.join(map(repr, excitation.force))} "
            f"is not modelled in {stage} (gt.frf takes it)"
        )
    if excitation.unbalance is not None:
        raise ParameterError(
            f"{where}: the Excitation's unbalance ({', '.join(excitation.unbalance)}) acts at "
            f"its body's own 1x, not at a mesh order: not modelled in {stage} (gt.runup or "
            "gt.frf take it)"
        )
