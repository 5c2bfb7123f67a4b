"""Parametric stability of a train with time-varying mesh stiffness: Floquet multipliers
against input speed (:func:`stability`), a stability chart over speed and a second
parameter (:func:`stability_chart`), and their figures.

At each input speed the varying elements' stiffness repeats with the common period
``T`` (:func:`geartrain.analysis.floquet.common_period`); the train is **unstable** where the
largest Floquet multiplier modulus (eigenvalue of the monodromy matrix, the state
transition over ``T``) exceeds ``1 + 1e-6``. The multipliers are exact for a
piecewise-constant (rectangular) stiffness and integrated to a checked accuracy for a
smooth one (:mod:`geartrain.analysis.floquet`). Rigid-body modes are left out of the state
(their multiplier is 1, a drift). Beside the exact result, the first-order closed-form
screen (:mod:`geartrain.analysis.resonances`) gives the regions each primary and
combination resonance would make unstable, as a fast estimate and a guide to the
labels. See ``docs/time_varying.md``.

**Damping.** ``damping=Z``: a modal damping ratio of the mean system's flexible modes,
held constant over the period, ``C = M Phi diag(2 Z omega_r) Phi^T M``; ``None``: the
train's element damping (undamped if it has none).

**Speeds** must be > 0: at rest nothing varies in time (the period is infinite).

**Spinning rotors (3-D).** A 3-D train whose spinning rotors have free tilts adds
``Omega G`` to the damping term (:func:`geartrain.numeric.spin.spinning_gyroscopic`, the
terms of every analysis at speed): ``M q'' + (C + Omega G) q' + K(t) q = 0`` at input
speed ``Omega``, solved in the mean system's modes at rest with ``G`` projected on them
and on the rigid-body velocities it couples (no mode is truncated: the state holds
every flexible mode, so the multipliers are exact), one monodromy per speed
(``docs/three_d.md``, *Stability with spinning rotors*). The first-order screen is
that of the modes at rest, which speed splits: it is left out (``screen`` empty) there,
and the labels name the modes at rest the unstable motion is made of.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from geartrain.analysis.damping import SPEED_DAMPING
from geartrain.analysis.floquet import (
    UNSTABLE_TOL,
    common_period,
    floquet,
    is_unstable,
    modal_system,
)
from geartrain.analysis.resonances import label, screen
from geartrain.analysis.results import Result, table
from geartrain.errors import ParameterError
from geartrain.model.beam_shafts import input_body
from geartrain.numeric.assembly import frozen
from geartrain.numeric.parametric import VARIATION, cycles_per_revolution, parametric
from geartrain.numeric.spin import refuse_rotating_damping, spinning_gyroscopic
from geartrain.quantities.speeds import check_rpm
from geartrain.quantities.validation import check_number, shown
from geartrain.quantities.variation import parse_variation, variation_of

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain


@dataclass
class Region:
    """An unstable range of input speed.

    Attributes
    ----------
    rpm_from, rpm_to : float
        Its ends, rpm of the input (exact result: where the largest multiplier modulus
        crosses 1, interpolated linearly between the speeds; the sweep's ends where the
        region reaches them).
    modes : tuple of int
        Mode numbers (1-based, as ``geartrain modes`` prints them).
    type : {"primary", "combination"}
    harmonic : int
        The harmonic of the common period's frequency that drives it.
    peak_rpm, peak_multiplier : float or None
        Exact result: the speed of the largest multiplier in the region, and its modulus.
    """

    rpm_from: float
    rpm_to: float
    modes: tuple[int, ...]
    type: str
    harmonic: int
    peak_rpm: float | None = None
    peak_multiplier: float | None = None

    def to_dict(self) -> dict:
        out = {
            "rpm_from": float(self.rpm_from),
            "rpm_to": float(self.rpm_to),
            "modes": list(self.modes),
            "type": self.type,
            "harmonic": int(self.harmonic),
        }
        if self.peak_rpm is not None:
            out["peak_rpm"] = float(self.peak_rpm)
            out["peak_multiplier"] = float(self.peak_multiplier)
        return out

    def text(self) -> str:
        """``"mode 3, primary (j = 2)"``: a label for figures."""
        modes = " + ".join(map(str, self.modes))
        return (
            f"mode{'s' if len(self.modes) > 1 else ''} {modes}, {self.type} (j = {self.harmonic})"
        )


@dataclass(repr=False)
class Stability(Result):
    """Floquet stability against input speed (:func:`stability`).

    Attributes
    ----------
    train, input : str
    speeds_rpm : ndarray (S,)
    mesh_frequency_hz : dict of str to ndarray (S,)
        Each varying element's mesh frequency.
    multipliers : ndarray of complex (S, n_state)
        Floquet multipliers, largest modulus first (rigid-body modes left out).
    max_multiplier : ndarray (S,)
        The largest multiplier modulus.
    unstable : ndarray of bool (S,)
    regions : list of Region
        The unstable ranges of the exact result, labelled.
    screen : list of Region
        The first-order screen's unstable ranges within the sweep.
    natural_frequencies_hz : ndarray
        The mean system's modes (rigid-body modes 0), numbered from 1.
    period_cycles : dict of str to int
        Each varying element's cycles in one common period.
    damping : float or None
        The modal damping ratio, or None for the element damping.
    method : str
    accuracy : float
        0 (exact product) or the smooth integration's last change of ``max_multiplier``.
    system : str
        The train's unit system (:mod:`geartrain.quantities.units`).
    damped : bool
        Whether any damping acts (a modal ratio > 0, or element damping in the train).
    spinning : list of str
        3-D: the spinning rotors whose gyroscopic terms the multipliers include (their
        tilts free); empty otherwise.

    ``multipliers`` are complex, ``max_multiplier`` their real largest modulus.
    ``print()`` shows what ``geartrain stability`` prints (:meth:`summary`),
    :meth:`to_dict` its ``--json``; ``units`` is :attr:`system`.
    """

    train: str
    input: str
    speeds_rpm: np.ndarray
    mesh_frequency_hz: dict[str, np.ndarray]
    multipliers: np.ndarray
    max_multiplier: np.ndarray
    unstable: np.ndarray
    regions: list[Region]
    screen: list[Region]
    natural_frequencies_hz: np.ndarray
    period_cycles: dict[str, int] = field(default_factory=dict)
    damping: float | None = None
    method: str = ""
    accuracy: float = 0.0
    system: str = ""
    damped: bool = True
    spinning: list[str] = field(default_factory=list)

    drawer: ClassVar[str] = "stability"
    arrays: ClassVar[tuple[str, ...]] = (
        "speeds_rpm",
        "multipliers",
        "max_multiplier",
        "unstable",
        "natural_frequencies_hz",
    )

    @property
    def units(self) -> str:
        """The train's unit system (:attr:`system`)."""
        return self.system

    def _title(self) -> str:
        n = self.speeds_rpm
        return (
            f"{self.train!r}, {self.input!r} at {n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds), "
            f"{len(self.regions)} unstable region(s), largest multiplier "
            f"{self.max_multiplier.max():.6g}"
        )

    def summary(self) -> str:
        """What ``geartrain stability`` prints: the sweep, the damping, the method and
        the largest multiplier, then one line per unstable region (its speeds, modes,
        type and peak).

        Returns
        -------
        str
        """
        n = self.speeds_rpm
        damp = "element damping" if self.damping is None else f"modal damping {self.damping:g}"
        if not self.damped:
            damp = (
                "undamped (--damping element, and no element carries damping)"
                if self.damping is None
                else "undamped (--damping 0)"
            )
        if self.spinning:  # (3-D: the rotors whose gyroscopic terms are in)
            damp += ", gyroscopic terms of " + ", ".join(repr(b) for b in self.spinning)
        lines = [
            f"{self.train}: {self.input!r} at {n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds), {damp}; "
            f"{self.method}; largest multiplier {self.max_multiplier.max():.6g}"
        ]
        if not self.regions:
            lines.append("stable at every speed (no multiplier outside the unit circle)")
        for g in self.regions:
            lines.append(
                f"unstable {g.rpm_from:10.6g} - {g.rpm_to:<10.6g} rpm  {g.text()}, "
                f"|mu| up to {g.peak_multiplier:.5g} at {g.peak_rpm:.6g} rpm"
            )
        return "\n".join(lines)

    def to_dict(self) -> dict:
        """Plain data (JSON), the contract: ``speeds_rpm``, ``mesh_frequency_hz`` (``{mesh:
        [...]}`` per speed), ``max_multiplier``, ``unstable``, ``regions`` (each
        ``rpm_from``, ``rpm_to``, ``modes``, ``type``, and ``harmonic``, ``peak_rpm``,
        ``peak_multiplier``); also ``screen`` (regions of the first-order screen),
        ``natural_frequencies_hz``, ``period_cycles``, ``damping``, ``method``,
        ``accuracy``, ``spinning`` (3-D: the rotors whose gyroscopic terms are in),
        ``train``, ``input``, ``units``.

        Returns
        -------
        dict
            JSON-ready; speeds in rpm of the input body, frequencies in Hz.
        """
        return {
            "train": self.train,
            "input": self.input,
            "speeds_rpm": self.speeds_rpm.tolist(),
            "mesh_frequency_hz": {m: v.tolist() for m, v in self.mesh_frequency_hz.items()},
            "max_multiplier": self.max_multiplier.tolist(),
            "unstable": [bool(u) for u in self.unstable],
            "regions": [r.to_dict() for r in self.regions],
            "screen": [r.to_dict() for r in self.screen],
            "natural_frequencies_hz": self.natural_frequencies_hz.tolist(),
            "period_cycles": dict(self.period_cycles),
            "damping": self.damping,
            "method": self.method,
            "accuracy": self.accuracy,
            "spinning": list(self.spinning),
            "units": {
                "system": self.system,
                "speeds_rpm": "rpm of the input body",
                "rpm_from": "rpm of the input body",
                "rpm_to": "rpm of the input body",
                "peak_rpm": "rpm of the input body",
                "mesh_frequency_hz": "Hz",
                "natural_frequencies_hz": "Hz (the mean, time-invariant system's)",
                "damping": "modal damping ratio of the mean system (null: element damping)",
                "accuracy": "1 (last change of max_multiplier; 0 for the exact product)",
                "max_multiplier": "1 (modulus of the Floquet multiplier over one period)",
                "modes": "mode numbers, 1-based, as geartrain modes prints them",
                "harmonic": "multiple of the common period's frequency",
            },
        }


@dataclass(repr=False)
class StabilityChart(Result):
    """A stability chart over input speed and one more parameter (:func:`stability_chart`).

    Attributes
    ----------
    train, input : str
    parameter : str
        ``"damping"`` or ``"component.field"`` (``"p-g.variation.contact_ratio"``).
    values : ndarray (V,)
    speeds_rpm : ndarray (S,)
    max_multiplier : ndarray (V, S)
    unstable : ndarray of bool (V, S)
    regions : list of dict
        Each connected unstable region of the chart: ``value_from``, ``value_to``,
        ``rpm_from``, ``rpm_to`` (its extent on the grid), ``modes``, ``type``,
        ``harmonic`` (labelled at its largest multiplier), ``peak_value``,
        ``peak_rpm``, ``peak_multiplier``.
    natural_frequencies_hz : ndarray (V, n)
    method : str
    units : str
        The train's unit system.

    Every value is real (multiplier moduli). ``print()`` shows the regions
    (:meth:`summary`).
    """

    train: str
    input: str
    parameter: str
    values: np.ndarray
    speeds_rpm: np.ndarray
    max_multiplier: np.ndarray
    unstable: np.ndarray
    regions: list[dict]
    natural_frequencies_hz: np.ndarray
    method: str = ""
    units: str = ""

    drawer: ClassVar[str] = "stability_chart"
    arrays: ClassVar[tuple[str, ...]] = (
        "values",
        "speeds_rpm",
        "max_multiplier",
        "unstable",
        "natural_frequencies_hz",
    )

    def _title(self) -> str:
        n = self.speeds_rpm
        return (
            f"{self.train!r}, {self.input!r} at {n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds) by "
            f"{self.parameter} ({len(self.values)} values), {len(self.regions)} unstable "
            "region(s)"
        )

    def summary(self) -> str:
        """The chart's size and a table of its unstable regions (their extent in speed
        and in the parameter, modes, type and peak).

        Returns
        -------
        str
        """
        head = (
            f"{self.train}: stability chart over {self.parameter} and the speed of "
            f"{self.input!r}; {self.method}; largest multiplier {self.max_multiplier.max():.6g}"
        )
        if not self.regions:
            return head + "\nstable everywhere on the chart"
        rows = [
            [
                f"{r['rpm_from']:.6g}-{r['rpm_to']:.6g}",
                f"{r['value_from']:.6g}-{r['value_to']:.6g}",
                " + ".join(map(str, r["modes"])),
                str(r["type"]),
                f"{r.get('peak_multiplier', float('nan')):.5g}",
            ]
            for r in self.regions
        ]
        heads = ["rpm", self.parameter, "modes", "type", "peak |mu|"]
        return head + "\n" + table(heads, rows, left=(0, 1, 2, 3))

    def to_dict(self) -> dict:
        """Plain data (JSON): every attribute, arrays as lists, and ``units``.

        Returns
        -------
        dict
        """
        return {
            "train": self.train,
            "input": self.input,
            "parameter": self.parameter,
            "values": self.values.tolist(),
            "speeds_rpm": self.speeds_rpm.tolist(),
            "max_multiplier": self.max_multiplier.tolist(),
            "unstable": self.unstable.tolist(),
            "regions": list(self.regions),
            "natural_frequencies_hz": self.natural_frequencies_hz.tolist(),
            "method": self.method,
            "units": {
                "system": self.units,
                "speeds_rpm": "rpm of the input body",
                "rpm_from": "rpm of the input body",
                "rpm_to": "rpm of the input body",
                "peak_rpm": "rpm of the input body",
                "natural_frequencies_hz": "Hz (the mean, time-invariant system's)",
                "max_multiplier": "1 (modulus of the Floquet multiplier over one period)",
                "values": "the varied parameter's own unit in the train's system",
            },
        }


# --------------------------------------------------------------------- checks
def _speeds(where: str, rpm) -> np.ndarray:

    why = " (at rest nothing varies in time: the period is infinite)"
    return check_rpm(where, rpm, minimum=0.0, strict=True, why=why)


def _damping(damping) -> float | None:
    if damping is None or (isinstance(damping, str) and damping == "element"):
        return None

    return check_number("stability", "damping", damping, minimum=0.0, strict=False)


def _tol(tol) -> float:

    return check_number("stability", "tol", tol, minimum=0.0)


#: The most harmonics the first-order screen sums (the stiffness shapes' own are at
#: most :data:`geartrain.quantities.variation.MAX_TERMS`; a screen past a few dozen
#: adds resonances far above any mode) and the most cycles of one element in a period.
MAX_SCREEN_HARMONICS = 1000
MAX_CYCLES = 100_000


def _whole(name: str, value, minimum: int, maximum: int) -> int:

    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ParameterError(
            f"stability: {name} must be a whole number >= {minimum}, got {shown(value)}"
        )
    if value > maximum:
        raise ParameterError(
            f"stability: {name} must be at most {maximum:,}, got {shown(int(value))}"
        )
    return int(value)


def _varying(train):

    P = parametric(train)
    if not P.elements:
        raise ParameterError(
            f"train {train.name!r}: stability needs a stiffness that varies in time, but no "
            f"element has a {VARIATION!r} table (give a mesh "
            '`variation = { model = "rectangular", contact_ratio = 1.6, ratio = 1.5 }`)'
        )
    return P


def _period(train, P, input: str, max_cycles: int):

    cpr = cycles_per_revolution(train, P.elements, input)
    return cpr, common_period(cpr, [e.name for e in P.elements], max_cycles)


def _floquet(systems, P_list, period, n, tol, Z, rpm):
    """:func:`~geartrain.analysis.floquet.floquet`, with a failure of the numerics (a
    state transition beyond the floating-point range) named by its likely cause: the
    damping ratio when one is given and large, else the speeds or the train's scale."""
    omega = max((float(np.max(ms.omega, initial=0.0)) for ms in systems), default=0.0)
    with np.errstate(all="ignore"):
        try:
            F = floquet(systems, P_list, period, n, tol=tol)
        except ParameterError as err:
            if "state transition" not in str(err):
                raise
            F = None
        ok = F is not None and np.all(np.isfinite(F.max_modulus))
    if ok:
        return F
    T = 60.0 / (period.per_revolution * float(n[0]))
    if Z is not None and Z >= 1 and Z * omega * T > 700:  # exp(-Z omega T) out of range
        raise ParameterError(
            f"stability: damping = {Z!r} is too large to integrate over a period (Z omega T "
            f"= {Z * omega * T:.3g}: the decay exp(-Z omega T) is beyond the floating-point "
            "range); a modal damping ratio is well below 1 for gears"
        )
    raise ParameterError(
        f"stability: the Floquet multipliers at rpm = {rpm!r} are not finite (the state "
        f"transition over a period overflows: the highest mode, {omega / (2 * np.pi):.4g} "
        "Hz, or the element damping, is too large for the period); check the train's "
        "stiffness and damping values"
    )


# --------------------------------------------------------------------- analyses
def stability(
    train: GearTrain,
    *,
    input: str,
    rpm,
    damping: float | str | None = SPEED_DAMPING,
    harmonics: int = 6,
    max_cycles: int = 200,
    tol: float = 1e-7,
) -> Stability:
    """Floquet stability of ``train`` at every input speed of ``rpm``.

    Parameters
    ----------
    train : GearTrain
        With at least one mesh ``variation`` and teeth on its gears (for the mesh
        frequencies).
    input : str
        The body whose speed ``rpm`` gives.
    rpm : float, array_like or Sweep
        Input speeds, rpm, > 0: one, an ascending array of them, or
        :class:`~geartrain.Sweep` ``(start, stop, points)``
        (:mod:`geartrain.quantities.speeds`).
    damping : float, "element" or None
        Modal damping ratio ``Z >= 0`` of the mean system's flexible modes, default
        :data:`~geartrain.analysis.damping.SPEED_DAMPING` (0.02); ``"element"`` (or
        None): the train's element damping.
    harmonics : int
        Harmonics of each element's stiffness in the first-order screen.
    max_cycles : int
        The most cycles of one element in the common period (more: incommensurate).
    tol : float
        Smooth stiffness: the accuracy asked of the largest multiplier modulus.

    Returns
    -------
    Stability

    Raises
    ------
    ParameterError
        Bad speeds or damping, no varying element, incommensurate mesh periods.
    TopologyError
        A varying mesh without teeth (its frequency is unknown), an unknown input.

    Examples
    --------
    >>> import geartrain as gt
    >>> t = gt.GearTrain("pair", units="SI")
    >>> t.add_gear("p", mass=1.0, inertia=1e-3, base_radius=0.03, bearing="rigid", teeth=20)
    >>> t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, bearing="rigid", teeth=40)
    >>> t.add_mesh("p", "g", stiffness=1e8, variation={"model": "fourier", "cos": [0.2]})
    >>> s = gt.stability(t, input="p", rpm=gt.Sweep(1000, 60000, 400), damping=0.01)
    >>> [(r.modes, r.type) for r in s.regions][:1]
    [((2,), 'primary')]
    """
    n = _speeds("stability", rpm)  # before the train is read

    train = frozen(train)  # read once: a prepared system or a snapshot
    input = input_body(train, input)  # a beam shaft by its name: its first node

    Z = _damping(damping)
    harmonics = _whole("harmonics", harmonics, 1, MAX_SCREEN_HARMONICS)
    max_cycles = _whole("max_cycles", max_cycles, 1, MAX_CYCLES)
    tol = _tol(tol)
    P = _varying(train)
    cpr, period = _period(train, P, input, max_cycles)
    G, spinning = spinning_gyroscopic(train, input, P.T)
    refuse_rotating_damping(train, input, Z is None and bool(np.any(n > 0)))
    ms = modal_system(P, Z, G)
    F = _floquet([ms], [P], period, n, tol, Z, rpm)
    top = F.max_modulus[0]
    unstable = is_unstable(top)
    regions = _regions(n, top, unstable, F, ms, period)
    lo, hi = n[0], n[-1]
    scr = []
    # (the screen is of the modes at rest: without it where the rotors' spin splits them)
    for r in screen(ms, P, period, harmonics) if G is None else ():
        a, b = r.rpm(period.per_revolution)
        if b > lo and a < hi:
            scr.append(Region(max(a, lo), min(b, hi), r.modes, r.type, r.harmonic))
    names = [e.name for e in P.elements]
    return Stability(
        train=train.name,
        input=input,
        speeds_rpm=n,
        mesh_frequency_hz={m: p * n / 60.0 for m, p in zip(names, cpr)},
        multipliers=F.multipliers[0],
        max_multiplier=top,
        unstable=unstable,
        regions=regions,
        screen=scr,
        natural_frequencies_hz=np.sqrt(ms.omega2) / (2 * np.pi),
        period_cycles={m: int(c) for m, c in zip(names, period.cycles)},
        damping=Z,
        method=F.method,
        accuracy=F.accuracy,
        system=train.units,
        damped=bool(Z) if Z is not None else bool(np.any(P.C)),
        spinning=list(spinning),
    )


def _crossing(n, top, i_out, i_in) -> float:
    """The speed between ``n[i_out]`` (stable) and ``n[i_in]`` (unstable) where ``top``
    crosses the threshold, linearly."""

    a, b = top[i_out] - 1.0 - UNSTABLE_TOL, top[i_in] - 1.0 - UNSTABLE_TOL
    f = a / (a - b) if a != b else 0.5
    return float(n[i_out] + f * (n[i_in] - n[i_out]))


def _regions(n, top, unstable, F, ms, period) -> list[Region]:

    out = []
    idx = np.flatnonzero(unstable)
    if not len(idx):
        return out
    runs = np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1)
    for run in runs:
        i0, i1 = int(run[0]), int(run[-1])
        a = n[0] if i0 == 0 else _crossing(n, top, i0 - 1, i0)
        b = n[-1] if i1 == len(n) - 1 else _crossing(n, top, i1 + 1, i1)
        k = int(run[np.argmax(top[run])])
        omega0 = 2 * np.pi * period.per_revolution * n[k] / 60.0
        modes, kind, j = label(ms, F.vector((0, k)), omega0)
        out.append(Region(a, b, modes, kind, j, float(n[k]), float(top[k])))
    return out


def _modal(train, P, Z, input: str):
    """The :class:`~geartrain.analysis.floquet.ModalSystem` of ``P`` (of ``train``) with
    its spinning rotors' gyroscopic terms, if it has any (3-D)."""
    G, _ = spinning_gyroscopic(train, input, P.T)
    return modal_system(P, Z, G)


def _parse_vary(train, vary):
    """``(parameter name, values, variants)``: ``variants(P0, Z, period, input,
    max_cycles)`` gives the lists of Parametric and of ModalSystem, one per value."""

    if not isinstance(vary, Sequence) or isinstance(vary, str) or len(vary) not in (2, 3):
        raise ParameterError(
            "stability_chart: vary must be ('damping', values) or (component, field, values), "
            f"e.g. ('p-g', 'variation.contact_ratio', [1.2, 1.4]), got {vary!r}"
        )
    *where, values = vary
    values = np.asarray(values, dtype=float).ravel()
    if len(values) < 2 or not np.all(np.isfinite(values)):
        raise ParameterError(
            f"stability_chart: vary needs at least 2 finite values, got {len(values)}"
        )
    if len(where) == 1:
        if where[0] != "damping":
            raise ParameterError(
                f"stability_chart: vary ({where[0]!r}, values) is only for 'damping'; give "
                "(component, field, values) for a field"
            )
        for v in values:
            _damping(float(v))

        def damped(P0, Z, period, input, max_cycles):
            G, _ = spinning_gyroscopic(train, input, P0.T)
            return [P0] * len(values), [modal_system(P0, float(v), G) for v in values]

        return "damping", values, damped
    component, fname = where
    head, _, key = str(fname).partition(".")
    if head == VARIATION and key:
        table = train.table(component, VARIATION)
        if table is None:
            raise ParameterError(
                f"stability_chart: {component!r} has no {VARIATION} table to vary {fname!r} in"
            )

        e = train.element(component)
        here = f"{e.kind} {component!r}"
        # each value checked as the train file checks it; only this element's shape
        # changes: the mean system, its modes and the mesh periods stay
        shapes = [
            variation_of(here, parse_variation(here, {**table, key: float(v)}, e.attrs), e.attrs)
            for v in values
        ]

        def reshaped(P0, Z, period, input, max_cycles):
            import dataclasses

            ms = _modal(train, P0, Z, input)
            P_list = [
                dataclasses.replace(
                    P0,
                    elements=[
                        dataclasses.replace(x, variation=shape) if x.name == component else x
                        for x in P0.elements
                    ],
                )
                for shape in shapes
            ]
            return P_list, [ms] * len(values)

        return f"{component}.{fname}", values, reshaped

    parameter = f"{component}.{fname}"

    def rebuilt(P0, Z, period, input, max_cycles):
        P_list, systems = [], []
        for v in values:
            t = train.copy()
            t.set(component, fname, float(v))
            P = _varying(t)
            _, p = _period(t, P, input, max_cycles)
            if not np.array_equal(p.cycles, period.cycles) or not math.isclose(
                p.per_revolution, period.per_revolution, rel_tol=1e-12
            ):
                raise ParameterError(
                    f"stability_chart: varying {parameter} changes the mesh periods (the "
                    "chart holds them fixed); vary another field"
                )
            P_list.append(P)
            systems.append(_modal(t, P, Z, input))
        return P_list, systems

    return parameter, values, rebuilt


def stability_chart(
    train: GearTrain,
    *,
    input: str,
    rpm,
    vary,
    damping: float | str | None = SPEED_DAMPING,
    max_cycles: int = 200,
    tol: float = 1e-7,
) -> StabilityChart:
    """A stability chart: the largest Floquet multiplier over input speed and one more
    parameter, every grid point in one batch.

    Parameters
    ----------
    train : GearTrain
    input : str
        The body whose speed ``rpm`` gives.
    rpm : float, array_like or Sweep
        Input speeds, rpm, > 0, as :func:`stability`.
    vary : tuple
        The second parameter and its values: ``("damping", values)`` (the modal damping
        ratio ``Z``), or ``(component, field, values)``: a field (``("p-g", "stiffness",
        ...)``) or a key of an element's variation table (``("p-g",
        "variation.contact_ratio", ...)``, ``"variation.ratio"``). Each value is checked as
        the train file would check it. It must not change the mesh periods.
    damping : float, "element" or None
        The modal damping ratio where ``vary`` is not the damping, default
        :data:`~geartrain.analysis.damping.SPEED_DAMPING` (0.02); ``"element"`` (or
        None): element damping.
    max_cycles, tol
        As :func:`stability`.

    Returns
    -------
    StabilityChart
    """
    n = _speeds("stability_chart", rpm)  # before the train is read

    train = frozen(train)  # read once: a prepared system or a snapshot
    input = input_body(train, input)  # a beam shaft by its name: its first node

    Z = _damping(damping)
    max_cycles = _whole("max_cycles", max_cycles, 1, MAX_CYCLES)
    tol = _tol(tol)
    parameter, values, variants = _parse_vary(train, vary)
    element = Z is None and parameter != "damping"  # (a damping sweep sets modal damping)
    refuse_rotating_damping(train, input, element and bool(np.any(n > 0)))
    P0 = _varying(train)
    _, period = _period(train, P0, input, max_cycles)
    P_list, systems = variants(P0, Z, period, input, max_cycles)
    if len({ms.size for ms in systems}) > 1:
        raise ParameterError(
            f"stability_chart: varying {parameter} changes the train's rigid-body modes; "
            "vary another field"
        )
    F = _floquet(systems, P_list, period, n, tol, Z, rpm)
    top = F.max_modulus
    unstable = is_unstable(top)
    regions = []
    if unstable.any():
        from scipy.ndimage import label as connected

        lab, count = connected(unstable)
        for r in range(1, count + 1):
            vi, si = np.nonzero(lab == r)
            k = int(np.argmax(top[vi, si]))
            v, s = int(vi[k]), int(si[k])
            omega0 = 2 * np.pi * period.per_revolution * n[s] / 60.0
            modes, kind, j = label(systems[v], F.vector((v, s)), omega0)
            regions.append(
                {
                    "value_from": float(values[vi.min()]),
                    "value_to": float(values[vi.max()]),
                    "rpm_from": float(n[si.min()]),
                    "rpm_to": float(n[si.max()]),
                    "modes": list(modes),
                    "type": kind,
                    "harmonic": j,
                    "peak_value": float(values[v]),
                    "peak_rpm": float(n[s]),
                    "peak_multiplier": float(top[v, s]),
                }
            )
    return StabilityChart(
        train=train.name,
        input=input,
        parameter=parameter,
        values=values,
        speeds_rpm=n,
        max_multiplier=top,
        unstable=unstable,
        regions=regions,
        natural_frequencies_hz=np.array([np.sqrt(ms.omega2) / (2 * np.pi) for ms in systems]),
        method=F.method,
        units=train.units,
    )


__all__: list[Any] = [
    "Region",
    "Stability",
    "StabilityChart",
    "stability",
    "stability_chart",
]
