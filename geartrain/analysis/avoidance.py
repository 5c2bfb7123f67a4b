"""Resonance-avoidance design: keep every natural frequency clear of the mesh orders
over a speed range, by choosing fields (stiffnesses, masses) and integer teeth.

**The objective** (:func:`mesh_margin`). For the input speed range ``[n_lo, n_hi]``
(rpm), each mesh line ``k f_mesh`` (the Campbell diagram's mesh lines,
:func:`geartrain.analysis.campbell.mesh_line_groups`: ``f_mesh = z |n_b| / 60``) sweeps
the band ``[k a n_lo, k a n_hi]`` Hz. A flexible mode of frequency ``f_r`` is at the
relative distance::

    d = 0                                 if f_r lies in the band,
    d = min |f_r - band end| / f_r         otherwise,

from the line, and carries the share ``e`` of its strain energy in the line's meshes
(``1/2 delta^T H delta`` of every element, :func:`geartrain.numeric.energy.
deflection_energies`, as the Campbell diagram's ``energy_fraction``). The mesh excites a
mode in proportion to that share, so the **weighted separation** is ``d / e``: a mode
with all its strain energy in the mesh counts at its distance, one with a tenth of it at
ten times its distance, and one with less than ``E_MIN`` of it not at all. The
**margin** is the smallest weighted separation over the modes and lines; 0 means a
mode that the mesh loads sits on a line inside the range.

**The optimiser** (:func:`avoid_resonances`): differential evolution
(:func:`scipy.optimize.differential_evolution`), which needs no gradient of a margin
that is a minimum (kinked) and takes integer variables (teeth) as they are; each
generation's population is solved as one batched study (the fields stacked along a
case axis, one batched eigen-solution per teeth combination), within bounds given in
the fields' units.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from geartrain.analysis.campbell import campbell, check_orders, mesh_line_groups, mesh_name
from geartrain.analysis.modes import eigensolution
from geartrain.analysis.results import Result, table
from geartrain.analysis.sampling import field_key
from geartrain.errors import ParameterError, TopologyError
from geartrain.model.train import GearTrain
from geartrain.numeric.assembly import assemble, element_groups
from geartrain.numeric.energy import deflection_energies
from geartrain.quantities.speeds import Sweep
from geartrain.quantities.validation import check_number

#: Modes with less of their strain energy in a line's meshes are not excited by it.
E_MIN = 1e-3


@dataclass
class _Lines:
    """The mesh lines of one teeth combination: names, bands (Hz) and mesh groups."""

    names: list[str]
    low: np.ndarray
    high: np.ndarray
    meshes: list[tuple[str, ...]]


def _lines(train: GearTrain, input: str, rpm: tuple[float, float], orders) -> _Lines:
    _, toothed, _, groups = mesh_line_groups(train, input, who="resonance avoidance")
    if not groups:
        raise TopologyError(
            f"resonance avoidance: train {train.name!r} has no meshes with teeth: no mesh "
            "lines to avoid (give the gears' teeth)"
        )
    names, low, high, meshes = [], [], [], []
    for ms in groups:
        for k in orders:
            names.append(f"{k}x {mesh_name(ms)}")
            low.append(k * toothed[ms[0]] * rpm[0])
            high.append(k * toothed[ms[0]] * rpm[1])
            meshes.append(tuple(ms))
    return _Lines(names, np.array(low), np.array(high), meshes)


def _margins(train: GearTrain, overrides: dict | None, lines: _Lines):
    """Weighted separations of every case: ``(margin (cases,), mode, line)``, the mode
    0-based in frequency order (rigid ones included) and the line an index."""
    groups = element_groups(train, overrides)
    system = assemble(train, groups, validate=False)
    lam, shapes, rigid = eigensolution(system)
    energies = deflection_energies(system.groups, shapes)
    per_element = {
        (kind, name): e[..., i, :, :].sum(axis=-2)
        for kind, e in energies.items()
        for i, name in enumerate(system.groups[kind].names)
    }
    total = sum(per_element.values())
    total = np.where(total > 0, total, 1.0)
    f = np.sqrt(np.clip(lam, 0.0, None)) / (2 * np.pi)  # (..., modes)
    flexible = ~rigid & (f > 0)
    worst = np.full(f.shape[:-1], np.inf)
    mode = np.zeros(f.shape[:-1], dtype=int)
    line = np.zeros(f.shape[:-1], dtype=int)
    for j, ms in enumerate(lines.meshes):
        share = sum(e for (kind, name), e in per_element.items() if name in ms) / total
        lo, hi = lines.low[j], lines.high[j]
        with np.errstate(divide="ignore", invalid="ignore"):
            d = np.where((f >= lo) & (f <= hi), 0.0, np.minimum(np.abs(f - lo), np.abs(f - hi)) / f)
            w = np.where(flexible & (share >= E_MIN), d / share, np.inf)
        k = np.argmin(w, axis=-1)
        wk = np.take_along_axis(w, k[..., None], -1)[..., 0]
        better = wk < worst
        worst, mode, line = (
            np.where(better, wk, worst),
            np.where(better, k, mode),
            np.where(better, j, line),
        )
    return worst, mode, line


def mesh_margin(
    train: GearTrain,
    *,
    input: str,
    rpm: tuple[float, float],
    orders=(1, 2, 3),
) -> float:
    """The smallest weighted separation of the train's modes from its mesh lines over
    the speed range (module docstring).

    Parameters
    ----------
    train : GearTrain
    input : str
        The body driven.
    rpm : (float, float)
        The input speed range, rpm.
    orders : sequence of int
        Mesh orders.

    Returns
    -------
    float
        The margin (0: a mesh-loaded mode on a line in the range; inf: no mode the
        meshes load).
    """
    rpm = _check_rpm(rpm)
    orders = _check_orders(orders)
    return float(_margins(train.snapshot(), None, _lines(train, input, rpm, orders))[0])


def _check_orders(orders) -> tuple:
    """The mesh orders (whole, or hunting orders ``Fraction(q, L)``), refused by name
    before any numerics (a NaN order gave the margin inf, a 0 a margin at all)."""
    try:
        return check_orders(orders, hunting=True)
    except ParameterError as err:
        raise ParameterError(f"resonance avoidance: {err}") from None


def _check_rpm(rpm) -> tuple[float, float]:
    if not (isinstance(rpm, (tuple, list)) and len(rpm) == 2):
        raise ParameterError(f"resonance avoidance: rpm must be (low, high), got {rpm!r}")
    lo = check_number("resonance avoidance", "rpm low", rpm[0], strict=False)
    hi = check_number("resonance avoidance", "rpm high", rpm[1])
    if not hi > lo:
        raise ParameterError(f"resonance avoidance: rpm must have low < high, got {rpm!r}")
    return lo, hi


@dataclass(repr=False)
class Avoidance(Result):
    """The outcome of :func:`avoid_resonances`.

    Attributes
    ----------
    variables : list of str
        The fields and teeth varied (``"p1-g1.stiffness"``, ``"p1.teeth"``).
    bounds : list of (float, float)
        Their bounds, in the train's units.
    start, best : ndarray
        Their values in the base train and at the optimum.
    margin_start, margin : float
        The objective there (module docstring).
    worst : dict
        At the optimum: the closest mode (1-based) and line.
    train : GearTrain
        The base train with the optimum applied.
    before, after : CampbellResult
        The Campbell diagrams over the speed range (mesh orders), before and after.
    units : str
    info : dict
        The optimiser's evaluations, generations, message.
    """

    variables: list[str]
    bounds: list[tuple[float, float]]
    start: np.ndarray
    best: np.ndarray
    margin_start: float
    margin: float
    worst: dict
    train: GearTrain
    before: object
    after: object
    units: str = ""
    info: dict = field(default_factory=dict)

    drawer: ClassVar[str] = "campbell"
    arrays: ClassVar[tuple[str, ...]] = ("start", "best")

    def _title(self) -> str:
        return (
            f"{self.train.name!r}: mesh-order margin {self.margin_start:.4g} -> "
            f"{self.margin:.4g} over {len(self.variables)} variable(s)"
        )

    def plot(self, ax=None, path=None, overwrite: bool = False, **options):
        """The Campbell diagram of the optimised train (``before.plot()`` for the
        base).

        Parameters
        ----------
        ax, path, overwrite, **options
            As for :meth:`CampbellResult.plot`.

        Returns
        -------
        matplotlib.axes.Axes
        """
        return self.after.plot(ax=ax, path=path, overwrite=overwrite, **options)

    def summary(self) -> str:
        """A table of the variables: bounds, start and optimum.

        Returns
        -------
        str
        """
        rows = [
            [v, f"{lo:.6g}", f"{hi:.6g}", f"{s:.6g}", f"{b:.6g}"]
            for v, (lo, hi), s, b in zip(self.variables, self.bounds, self.start, self.best)
        ]
        worst = f"closest: mode {self.worst['mode']} to {self.worst['line']}"
        return (
            self._title()
            + f"; {worst}\n"
            + table(["variable", "low", "high", "start", "optimum"], rows)
        )

    def to_dict(self) -> dict:
        """Plain data (JSON-ready).

        Returns
        -------
        dict
        """
        return {
            "train": self.train.name,
            "variables": list(self.variables),
            "bounds": [list(b) for b in self.bounds],
            "start": self.start.tolist(),
            "best": self.best.tolist(),
            "margin_start": self.margin_start,
            "margin": self.margin,
            "worst": dict(self.worst),
            "units": {"system": self.units, "margin": "1 (relative separation / share)"},
        }


def avoid_resonances(
    train: GearTrain,
    *,
    input: str,
    rpm: tuple[float, float],
    vary: Mapping | None = None,
    teeth: Mapping | None = None,
    orders=(1, 2, 3),
    seed: int = 0,
    maxiter: int = 30,
    popsize: int = 12,
    speeds: int = 201,
) -> Avoidance:
    """Fields and teeth that keep the train's mesh-loaded modes off its mesh orders.

    Parameters
    ----------
    train : GearTrain
    input : str
        The body driven.
    rpm : (float, float)
        The input speed range, rpm.
    vary : mapping, optional
        ``{field: (low, high)}``: a field as :class:`Study` takes it
        (``("p1-g1", "stiffness")``) or spelled ``"p1-g1.stiffness"``; the bounds in the
        train's units or with a unit (``"1e8 N/m"``).
    teeth : mapping, optional
        ``{gear: (low, high)}``: whole numbers of teeth, bounds included.
    orders : sequence of int
        Mesh orders to avoid.
    seed : int
    maxiter, popsize : int
        Of :func:`scipy.optimize.differential_evolution`.
    speeds : int
        Points of the Campbell diagrams before and after.

    Returns
    -------
    Avoidance
    """
    from scipy.optimize import differential_evolution

    base = train.snapshot()
    rpm = _check_rpm(rpm)
    orders = _check_orders(orders)
    vary, teeth = dict(vary or {}), dict(teeth or {})
    if not vary and not teeth:
        raise ParameterError("resonance avoidance: give fields (vary=) or teeth (teeth=)")
    names, keys, bounds, start, integral = [], [], [], [], []
    for key, bd in vary.items():
        key = field_key(base, key) if isinstance(key, str) else key
        if not isinstance(key, tuple):
            raise ParameterError(f"resonance avoidance: vary {key!r}: give COMPONENT.FIELD")
        label = ".".join(key)
        if not (isinstance(bd, (tuple, list)) and len(bd) == 2):
            raise ParameterError(f"resonance avoidance: {label}: bounds must be (low, high)")
        lo, hi = (float(base.check(*key, v)) for v in bd)
        if not hi > lo:
            raise ParameterError(f"resonance avoidance: {label}: bounds need low < high")
        role, name, fname = base.resolve(*key)
        names.append(label), keys.append((role, name, fname)), bounds.append((lo, hi))
        start.append(float(base.attrs_of(role, name)[fname])), integral.append(False)
    for gear, bd in teeth.items():
        if not (isinstance(bd, (tuple, list)) and len(bd) == 2):
            raise ParameterError(f"resonance avoidance: teeth of {gear!r}: bounds (low, high)")
        lo, hi = (int(base.check(gear, "teeth", v)) for v in bd)
        if not hi > lo:
            raise ParameterError(f"resonance avoidance: teeth of {gear!r}: need low < high")
        names.append(f"{gear}.teeth"), keys.append(("teeth", gear, "teeth"))
        bounds.append((lo, hi)), start.append(float(base.body(gear).get("teeth", 0)))
        integral.append(True)
    n_fields = len(vary)
    line_cache: dict = {}
    evaluations = [0]

    def trains_of(z: tuple) -> tuple[GearTrain, _Lines]:
        if z not in line_cache:
            t = base.copy()
            for (_, gear, _), v in zip(keys[n_fields:], z):
                t.set(gear, "teeth", int(v))
            t = t.snapshot()
            line_cache[z] = (t, _lines(t, input, rpm, orders))
        return line_cache[z]

    def margins(X: np.ndarray):
        """Margins of the columns of ``X`` (variables x cases), a batch per teeth."""
        X = np.atleast_2d(X)
        out = np.empty(X.shape[1])
        mode = np.zeros(X.shape[1], dtype=int)
        line: list = [None] * X.shape[1]
        Z = np.rint(X[n_fields:]).astype(int)
        combos: dict = {}
        for c in range(X.shape[1]):
            combos.setdefault(tuple(Z[:, c]), []).append(c)
        for z, cols in combos.items():
            t, lines = trains_of(z)
            overrides = {k: X[i, cols] for i, k in enumerate(keys[:n_fields])} or None
            m, md, ln = _margins(t, overrides, lines)
            m, md, ln = (np.broadcast_to(a, (len(cols),)) for a in (m, md, ln))
            out[cols], mode[cols] = m, md
            for c, j in zip(cols, ln):
                line[c] = lines.names[j]
        evaluations[0] += X.shape[1]
        return out, mode, line

    def objective(X):
        m, _, _ = margins(X)
        return -np.minimum(m, 1e6)  # no mesh-loaded mode at all: as good as any

    x0 = np.array(start)
    m0 = float(margins(x0[:, None])[0][0])
    x0_in = np.clip(x0, [b[0] for b in bounds], [b[1] for b in bounds])
    res = differential_evolution(
        objective,
        bounds,
        integrality=integral,
        vectorized=True,
        updating="deferred",
        seed=seed,
        maxiter=maxiter,
        popsize=popsize,
        polish=False,
        x0=x0_in,
        tol=1e-6,
    )
    best = np.asarray(res.x, dtype=float)
    best[n_fields:] = np.rint(best[n_fields:])
    m, md, ln = margins(best[:, None])
    optimum = base.copy()
    for (_, name, fname), v in zip(keys[:n_fields], best[:n_fields]):
        optimum.set(name, fname, float(v))
    for (_, gear, _), v in zip(keys[n_fields:], best[n_fields:]):
        optimum.set(gear, "teeth", int(v))
    sweep = Sweep(rpm[0], rpm[1], speeds)
    diagram = dict(input=input, rpm=sweep, orders=tuple(orders), parametric=False)
    return Avoidance(
        names,
        bounds,
        x0,
        best,
        m0,
        float(m[0]),
        {"mode": int(md[0]) + 1, "line": ln[0]},
        optimum,
        campbell(base, **diagram),
        campbell(optimum, **diagram),
        base.units,
        {"evaluations": evaluations[0], "generations": int(res.nit), "message": res.message},
    )
