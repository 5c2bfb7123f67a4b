"""Run-up response: the forced response to every mesh order at its own frequency, over
a sweep of input speeds, superposed.

At every input speed ``n`` (rpm) of the sweep and for every mesh order ``k`` of
``orders``, each **mesh line group** (the meshes that share a body and a tooth-pass
frequency: an idler's two meshes, the sun and ring meshes of one planetary set; the
groups of :func:`geartrain.views.campbell.mesh_line_groups`, as the Campbell diagram
draws them) is one excitation: the order-``k`` STE of its meshes, at its own frequency
``k f_mesh(n)``, ``f_mesh = z |n - n_frame| / 60`` (from the kinematics, teeth where
given). It is solved as ``gt.frf`` solves it, with
``Excitation(ste={its meshes: amplitude, every other mesh: 0}, harmonic=k)``: the
planet mesh phases are applied at harmonic ``k`` (so at orders where a planetary set's
phases cancel, the modes they would excite stay quiet), and friction acts as in
``gt.frf``'s default (each mesh's own ``mu``, sized by the same STE). Meshes of other
groups run at other tooth-pass frequencies and are separate excitations at their own
frequencies.

**STE amplitudes** (``ste``): by default every mesh's own ``ste`` field is its
amplitude at every order (a flat spectrum). ``ste={order: amplitude}`` gives one
amplitude to every mesh at that order, ``ste={order: {mesh: amplitude}}`` per mesh;
orders not named, and meshes not named in an order's mapping, keep their own ``ste``.

**Superposition.** The responses at different frequencies are not coherent, so they add
in power: the force of one order is ``sqrt(sum_g |F_{k,g}|^2)`` over the mesh groups
``g``, and the total at a speed ``F_dyn = sqrt(sum_k sum_g |F_{k,g}|^2)`` over orders
and groups (an RMS-like amplitude, not a peak). Mesh forces are the complex dynamic mesh
force's modulus; bearing forces the magnitude ``sqrt(|F_x|^2 + |F_y|^2)``, added in
power the same way.

**Dynamic factor** ``K_v = 1 + F_dyn / F_static`` per mesh, with ``F_dyn`` the total
above and ``F_static`` the static mesh force given by ``load`` (N, or the train's force
unit; one number for every mesh with teeth, or ``{mesh: force}``). Without ``load``
there is no ``K_v``: no static load is invented.

At an input speed of 0 nothing turns and nothing is excited: the response there is 0.
The frequencies are those of the train at rest (no gyroscopic terms of a turning
carrier), as in the Campbell diagram.

This module is a view of the forced response and the kinematics, beside
:mod:`geartrain.views.campbell`.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ParameterError, TopologyError
from .campbell import check_orders, mesh_line_groups, mesh_name, speed_range

if TYPE_CHECKING:
    from ..core.train import GearTrain


@dataclass
class RunupComponent:
    """One excitation of the run-up: mesh order ``order`` of the mesh line group
    ``meshes``, at ``frequency_hz`` (per speed), with the force amplitudes it gives
    (``{mesh: |F|}``, ``{bearing: |F|}``, arrays over the speeds)."""

    name: str
    order: int
    meshes: tuple[str, ...]
    frequency_hz: np.ndarray
    mesh_force: dict[str, np.ndarray]
    bearing_force: dict[str, np.ndarray]


@dataclass
class RunupResult:
    """A run-up response (:func:`runup`).

    Attributes
    ----------
    train, input : str
    speeds_rpm : ndarray (n_speeds,)
    orders : tuple of int
    components : list of RunupComponent
        Every (order, mesh line group) excitation, its frequency and its forces.
    mesh_force, bearing_force : dict
        ``{component: {order: array, "total": array}}``: the force amplitude per order
        (power sum over the mesh line groups) and in total (power sum over orders too),
        against speed.
    k_v : dict or None
        ``{mesh: array}``: ``1 + F_dyn / F_static`` per mesh of ``load``; None without
        a load.
    load : dict or None
        The static mesh forces ``{mesh: F_static}``.
    damping : Any
    units : str
        The train's unit system (forces in its force unit).
    untoothed : list of str
        Meshes without teeth: no mesh frequency, not excited.
    """

    train: str
    input: str
    speeds_rpm: np.ndarray
    orders: tuple[int, ...]
    components: list[RunupComponent]
    mesh_force: dict[str, dict]
    bearing_force: dict[str, dict]
    k_v: dict[str, np.ndarray] | None = None
    load: dict[str, float] | None = None
    damping: Any = None
    units: str = ""
    untoothed: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        """Plain data (JSON): ``speeds_rpm``, ``orders``, ``mesh_force`` and
        ``bearing_force`` (``{component: {"1": [...], ..., "total": [...]}}``), ``k_v``
        (``{mesh: [...]}``, only with a load), ``load``, ``components`` (``name``,
        ``order``, ``meshes``, ``frequency_hz``), ``units``, and ``train``, ``input``,
        ``untoothed``."""

        def table(d):
            return {
                c: {str(k): np.asarray(v).tolist() for k, v in per.items()} for c, per in d.items()
            }

        out = {
            "train": self.train,
            "input": self.input,
            "speeds_rpm": self.speeds_rpm.tolist(),
            "orders": list(self.orders),
            "mesh_force": table(self.mesh_force),
            "bearing_force": table(self.bearing_force),
            "components": [
                {
                    "name": c.name,
                    "order": c.order,
                    "meshes": list(c.meshes),
                    "frequency_hz": c.frequency_hz.tolist(),
                }
                for c in self.components
            ],
            "untoothed": list(self.untoothed),
            "units": {
                "system": self.units,
                "speeds_rpm": "rpm of the input body",
                "frequency_hz": "Hz",
                "mesh_force": f"force [{self.units}], amplitude; totals add orders in power",
                "bearing_force": f"force [{self.units}], amplitude; totals add orders in power",
                "k_v": "1 (1 + F_dyn / F_static)",
            },
        }
        if self.k_v is not None:
            out["k_v"] = {m: v.tolist() for m, v in self.k_v.items()}
            out["load"] = dict(self.load)
        return out

    def plot(self, **kwargs):
        """The figure: :func:`plot_runup` (``path``, ``overwrite``, ``ax``)."""
        return plot_runup(self, **kwargs)


def _check_load(load, toothed: list[str], meshes: list[str]) -> dict[str, float] | None:
    if load is None:
        return None

    def value(m, v):
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
            raise ParameterError(f"runup: load of mesh {m!r} must be a finite number, got {v!r}")
        if v <= 0:
            raise ParameterError(f"runup: load of mesh {m!r} must be > 0 (N), got {v!r}")
        return float(v)

    if isinstance(load, Mapping):
        for m in load:
            if m not in meshes:
                raise TopologyError(f"runup: load given for unknown mesh {m!r} (meshes: {meshes})")
            if m not in toothed:
                raise ParameterError(f"runup: load given for mesh {m!r}, which has no teeth")
        return {m: value(m, v) for m, v in load.items()}
    return {m: value(m, load) for m in toothed}


def _check_ste(ste, orders, meshes: list[str]) -> dict[int, Any]:
    if ste is None:
        return {}
    if not isinstance(ste, Mapping):
        raise ParameterError(
            f"runup: ste must be None or {{order: amplitude or {{mesh: amplitude}}}}, got {ste!r}"
        )
    out = {}
    for k, v in ste.items():
        if k not in orders:
            raise ParameterError(f"runup: ste given for order {k!r}, not one of orders {orders}")
        if isinstance(v, Mapping):
            for m in v:
                if m not in meshes:
                    raise TopologyError(
                        f"runup: ste of order {k} given for unknown mesh {m!r} (meshes: {meshes})"
                    )
        elif isinstance(v, bool) or not isinstance(v, numbers.Number):
            raise ParameterError(
                f"runup: ste of order {k} must be a number or {{mesh: amplitude}}, got {v!r}"
            )
        out[int(k)] = v
    return out


def runup(
    train: GearTrain,
    input: str,
    rpm=(100.0, 6000.0, 300),
    orders=(1, 2, 3),
    ste=None,
    damping: Any = 0.02,
    load=None,
    time_varying: bool = False,
) -> RunupResult:
    """The run-up response of ``train`` driven at ``input`` (module docstring).

    Parameters
    ----------
    train : GearTrain
    input : str
        The body driven.
    rpm : (start, stop, points)
        Input speeds, rpm: ``points`` (>= 2) evenly spaced, ``0 <= start < stop``.
    orders : sequence of int
        Mesh orders ``k`` (> 0), each excited at ``k f_mesh``.
    ste : mapping, optional
        ``{order: amplitude}`` or ``{order: {mesh: amplitude}}``; default each mesh's
        own ``ste`` at every order.
    damping : float or damping model
        As for :func:`geartrain.frf` (a bare number: modal damping ratio).
    load : float or mapping, optional
        Static mesh force ``F_static`` (one for every mesh with teeth, or ``{mesh:
        force}``), for ``K_v = 1 + F_dyn / F_static``; no ``K_v`` without it.
    time_varying : bool
        Include the meshes' time-varying stiffness (their ``variation``): the periodic
        steady state at every speed (:mod:`geartrain.views.periodic_runup`) instead of
        the constant-stiffness frequency response.

    Returns
    -------
    RunupResult

    Raises
    ------
    ParameterError
        A bad ``rpm``, ``orders``, ``ste`` or ``load``.
    TopologyError
        An unknown input body or mesh, ratios that cannot be found, or no mesh with
        teeth (no mesh frequency).

    Examples
    --------
    >>> import geartrain as gt
    >>> t = gt.GearTrain("pair")
    >>> t.add_gear("p", mass=1, inertia=2e-4, base_radius=0.02, teeth=20,
    ...            bearing={"kx": 1e8, "ky": 1e8})
    >>> t.add_gear("g", mass=2, inertia=4e-3, base_radius=0.06, teeth=60,
    ...            bearing={"kx": 1e8, "ky": 1e8})
    >>> t.add_mesh("p", "g", stiffness=2e8, ste=1e-6)
    >>> r = gt.runup(t, input="p", rpm=(100, 6000, 50), orders=(1, 2), load=500.0)
    >>> list(r.mesh_force["p-g"]), r.k_v["p-g"].shape
    ([1, 2, 'total'], (50,))
    """
    from ..core.excitation import Excitation
    from ..core.harmonic import HarmonicAnalysis

    speeds = speed_range(rpm)
    orders = check_orders(orders)
    unit, toothed, untoothed, groups = mesh_line_groups(train, input, who="runup")
    if not toothed:
        raise TopologyError(
            f"runup: train {train.name!r} has no mesh with teeth: no mesh frequency to "
            "excite (give the gears teeth = N)"
        )
    analysis = HarmonicAnalysis(train, damping=damping, outputs=["mesh_force", "bearing_force"])
    meshes = [name for _, name, inp in analysis.channels.inputs if inp == "ste"]
    amplitudes = _check_ste(ste, orders, meshes)
    load = _check_load(load, list(toothed), meshes)

    n = len(speeds)
    components: list[RunupComponent] = []
    mesh_names = list(dict.fromkeys(c for k, c, _ in analysis.outputs if k == "mesh_force"))
    bearings = list(dict.fromkeys(c for k, c, _ in analysis.outputs if k == "bearing_force"))
    if not isinstance(time_varying, (bool, np.bool_)):
        raise ParameterError(f"runup: time_varying must be True or False, got {time_varying!r}")
    if time_varying:  # the periodic state of the time-varying train at every speed
        from .periodic_runup import periodic_components

        fields = periodic_components(
            train, input, speeds, orders, groups, toothed, amplitudes, damping, mesh_names, bearings
        )
        components = [RunupComponent(*f) for f in fields]
    for k in () if time_varying else orders:
        given = amplitudes.get(k, True)
        for ms in groups:
            f = k * toothed[ms[0]] * speeds
            on = f > 0
            own = {}
            for m in meshes:
                if m not in ms:
                    own[m] = 0.0
                elif isinstance(given, Mapping):
                    own[m] = given.get(m, True)
                else:
                    own[m] = given
            exc = Excitation(ste=own, harmonic=k)
            mf = {m: np.zeros(n) for m in mesh_names}
            bf = {b: np.zeros(n) for b in bearings}
            silent = all(own[m] is not True and own[m] == 0 for m in ms)  # nothing to solve
            if np.any(on) and not silent:
                r = analysis.response(f[on], exc)
                for m in mesh_names:
                    mf[m][on] = np.abs(r.mesh_force(m))
                for b in bearings:
                    bf[b][on] = r.bearing_force(b)
            components.append(RunupComponent(f"{k}x {mesh_name(ms)}", k, tuple(ms), f, mf, bf))

    def superpose(attr, names):
        out = {}
        for c in names:
            per = {k: np.zeros(n) for k in orders}
            for comp in components:
                per[comp.order] += getattr(comp, attr)[c] ** 2
            total = np.sqrt(sum(per.values()))
            out[c] = {**{k: np.sqrt(v) for k, v in per.items()}, "total": total}
        return out

    mesh_force = superpose("mesh_force", mesh_names)
    bearing_force = superpose("bearing_force", bearings)
    k_v = None
    if load is not None:
        k_v = {m: 1.0 + mesh_force[m]["total"] / f0 for m, f0 in load.items()}
    return RunupResult(
        train.name,
        input,
        speeds,
        orders,
        components,
        mesh_force,
        bearing_force,
        k_v=k_v,
        load=load,
        damping=damping,
        units=train.units,
        untoothed=untoothed,
    )


def plot_runup(result: RunupResult, *, ax=None, path=None, overwrite: bool = False):
    """A colour map of the run-up: every excitation (order, mesh line group) is a trace
    at its frequency against the input speed, coloured by its total mesh force
    ``sqrt(sum_m |F_m|^2)`` over the meshes (log scale).

    Parameters
    ----------
    result : RunupResult
    ax : matplotlib Axes, optional
    path : str or Path, optional
        Write the figure there (atomically; refused if it exists unless
        ``overwrite``), then close it.
    overwrite : bool

    Returns
    -------
    matplotlib Axes
    """
    from .plotting import figure_axes, save_figure

    plt, ax = figure_axes(ax, path, overwrite)
    from matplotlib.colors import LogNorm

    n = result.speeds_rpm
    traces = []
    for c in result.components:
        level = np.sqrt(sum(v**2 for v in c.mesh_force.values()))
        traces.append((c, level))
    positive = np.concatenate([lv[lv > 0] for _, lv in traces] or [np.zeros(0)])
    norm = None
    if positive.size:
        hi = float(positive.max())
        norm = LogNorm(vmin=max(float(positive.min()), hi * 1e-4), vmax=hi)
    sc = None
    for c, level in traces:
        keep = level > 0
        sc = ax.scatter(
            n[keep], c.frequency_hz[keep], c=level[keep], s=10, cmap="viridis", norm=norm
        )
    if sc is not None and norm is not None:
        ax.figure.colorbar(sc, ax=ax, label=f"dynamic mesh force, force unit of [{result.units}]")
    ax.set_xlim(n[0], n[-1])
    ax.set_xlabel(f"speed of {result.input} (rpm)")
    ax.set_ylabel("excitation frequency (Hz)")
    ax.set_title(f"{result.train}: run-up, mesh orders {', '.join(map(str, result.orders))}")
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax
