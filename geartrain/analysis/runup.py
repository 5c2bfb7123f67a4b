"""Run-up response: the forced response to every mesh order and every shaft-order
source (runout, torque ripple) at its own frequency, over a sweep of input speeds,
superposed.

At every input speed ``n`` (rpm) of the sweep and for every mesh order ``k`` of
``orders``, each **mesh line group** (the meshes that share a body and a tooth-pass
frequency: an idler's two meshes, the sun and ring meshes of one planetary set; the
groups of :func:`geartrain.analysis.campbell.mesh_line_groups`, as the Campbell diagram
draws them) is one excitation: the order-``k`` STE of its meshes, at its own frequency
``k f_mesh(n)``, ``f_mesh = z |n - n_frame| / 60`` (from the kinematics, teeth where
given). It is solved as ``gt.frf`` solves it, with
``Excitation(ste={its meshes: amplitude, every other mesh: 0}, harmonic=k)``: the
planet mesh phases are applied at harmonic ``k`` (so at orders where a planetary set's
phases cancel, the modes they would excite stay quiet), and friction acts as in
``gt.frf``'s default (each mesh's own ``mu``, sized by the same STE). Meshes of other
groups run at other tooth-pass frequencies and are separate excitations at their own
frequencies.

**STE amplitudes** (``ste``): by default every mesh's own STE: order ``k`` of its
``ste_orders`` series where it has one (:mod:`geartrain.analysis.orders`; 0 beyond the
series), else its ``ste`` field at every order (a flat spectrum).
``ste={order: amplitude}`` gives one amplitude to every mesh at that order,
``ste={order: {mesh: amplitude}}`` per mesh; orders not named, and meshes not named in
an order's mapping, keep their own STE.

**Shaft orders.** Every gear with a ``runout`` and every body with ``torque_orders``
is excited too (:func:`shaft_sources`): a runout at the gear's speed relative to its
meshes' frame, ``|n_g - n_frame| / 60``, its eccentricity turning in the gear's
physical sense (``sense``, the input's, times the sign of its speed in the
kinematics), as the STE it makes on each of its meshes (its projection on their lines
of action, :func:`geartrain.analysis.orders.runout_ste`, not phased by the planet mesh
phases: it turns once per revolution, not per tooth); a
torque ripple order ``k`` at ``k |n_b| / 60`` as a torque on the body. Sources at the
same frequency (per input rpm, a compound shaft's runouts, a motor's 1x ripple and its
pinion's runout) are one excitation, their complex amplitudes added with their phases;
each such excitation is a component of kind ``"shaft"``, named after its sources
(``"1x runout p1"``, ``"2x torque motor"``, joined by ``" + "``), and its forces are
listed under that name beside the mesh orders.

**Unbalance.** A gear or disk with an ``unbalance`` ``m e`` (mass times
eccentricity, ``"5 g mm"``) at ``unbalance_phase`` (degrees from +x towards +y at
t = 0) is a 1x source at its own speed ``|n_b| / 60`` (fixed frame): the force ``m e
Omega^2`` turning with the body, on its ``x`` and ``y``
(:func:`geartrain.analysis.orders.unbalance_force`; ``Omega`` its spin, so the force
grows with the square of the speed), in the body's physical sense (``sense`` times the
sign of its speed). Its component is named ``"1x unbalance <body>"``, and it joins
the other shaft-order sources at its frequency like any of them. A train with shaft
orders only (an unbalanced rotor without teeth) has no mesh orders (``orders`` empty
by default). Refused: an unbalance on a body that does not turn, on one whose ``x``,
``y`` are held, and on a body that turns with the frame of its planetary set (a
turning carrier itself: the force stands still in that frame).

**Unbalance in a turning carrier's frame.** A member of a planetary set whose carrier
turns at ``Omega_c`` has its ``x``, ``y`` along the carrier's axes, which have turned by
``Omega_c t``. The force ``m e Omega_b^2 (cos(phi + Omega_b t), sin(phi + Omega_b t))``
(``Omega_b`` the body's absolute speed) has, along those axes, the components ``m e
Omega_b^2 (cos(phi + (Omega_b - Omega_c) t), sin(...))``: seen from the carrier it
turns at the relative speed ``Omega_b - Omega_c`` (its sense that of the difference)
with the size of the absolute spin. Its frequency is ``|n_b - n_c| / 60``, as the mesh
orders of the set are, and its forces are the carrier frame's (docs/three_d.md).

**3-D trains.** Every speed's response carries the spinning rotors' gyroscopic terms
``Omega G`` (:mod:`geartrain.numeric.spin`, the same terms as the modes at speed and
the Campbell diagram), ``Omega`` signed by ``sense``; the bearing forces add their
axial part ``z`` to ``bearing_parts`` (the magnitude stays the radial ``sqrt(|F_x|^2 +
|F_y|^2)``). A 3-D train whose tilts are all held (the planar limit) has no
gyroscopic term and gives the planar run-up.

**Superposition.** The responses at different frequencies are not coherent, so they add
in power: the force of one order is ``sqrt(sum_g |F_{k,g}|^2)`` over the mesh groups
``g``, and the total at a speed ``F_dyn = sqrt(sum_k sum_g |F_{k,g}|^2)`` over orders
and groups, and over the shaft-order components (an RMS-like amplitude, not a peak).
Mesh-order and shaft-order sources are always added in power, even where their
frequencies meet: the data give no common time origin for an STE series and a runout.
Mesh forces are the complex dynamic mesh force's modulus; bearing forces the magnitude
``sqrt(|F_x|^2 + |F_y|^2)``, added in power the same way.

**Dynamic factor** ``K_v = 1 + F_dyn / F_static`` per mesh, with ``F_dyn`` the total
above and ``F_static`` the static mesh force given by ``load`` (N, or the train's force
unit; one number for every mesh with teeth, or ``{mesh: force}``). Without ``load``
there is no ``K_v``: no static load is invented.

At an input speed of 0 nothing turns and nothing is excited: the response there is 0.
Where a planetary carrier turns, each speed's response is solved in the carrier's
turning frame with that speed's gyroscopic and centripetal terms
(:mod:`geartrain.numeric.gyroscopic`; ``HarmonicAnalysis.response(..., rpm=...)``), as the
Campbell diagram's natural frequencies are; trains without one are solved as at rest.

**Beam outputs** (``outputs``). ``outputs=["beam_moment"]`` (or ``"beam_moment:s.e2"``,
any of ``beam_shear``, ``beam_moment``, ``beam_axial``, ``beam_torque``; a 3-D train
with beam shafts, ``docs/three_d.md``, *Beam outputs*) adds each element's stress
resultants to every excitation, read from the same response as the forces (so each
equals ``gt.frf`` at that speed and frequency): per component the complex phasors
(``beam_phasors``) and the amplitude (``beam_output``: the magnitude ``sqrt(|x|^2 +
|y|^2)`` of shear and moment, ``|N|``, ``|T|``), superposed in power as the forces are
(:attr:`RunupResult.beam_outputs`, the parts' totals in ``beam_parts``). With
``time_varying=True`` they are the periodic state's lines at each component's
frequency, read as its mesh forces are (:mod:`geartrain.analysis.periodic_runup`).

This module is a view of the forced response and the kinematics, beside
:mod:`geartrain.analysis.campbell`.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from geartrain.analysis.campbell import (
    SAME_SPEED,
    check_orders,
    mesh_line_groups,
    mesh_name,
)
from geartrain.analysis.damping import SPEED_DAMPING
from geartrain.analysis.excitation import Excitation
from geartrain.analysis.harmonic import HarmonicAnalysis, output_channels
from geartrain.analysis.orders import (
    hunting_term,
    noise_floor,
    runout_ste,
    spun_force,
    unbalance_force,
)
from geartrain.analysis.periodic_runup import periodic_components
from geartrain.analysis.results import Result
from geartrain.analysis.simulate import static_mesh_forces
from geartrain.components import describe, input_role, output_dimension
from geartrain.components.beam import BEAM_REPORTS
from geartrain.errors import ParameterError, TopologyError, warn
from geartrain.model.beam_shafts import input_body
from geartrain.model.sets import find_sets
from geartrain.numeric.assembly import element_groups, frozen
from geartrain.numeric.dimension import dimension_of
from geartrain.quantities.memory import require
from geartrain.quantities.order_tables import RUNOUT, TORQUE_ORDERS, complex_terms
from geartrain.quantities.progress import stage
from geartrain.quantities.speeds import Sweep, check_rpm
from geartrain.quantities.transfer_files import OUTPUT_OF
from geartrain.quantities.units import unit_of
from geartrain.quantities.values import check_system, convert, rescale

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain


@dataclass
class RunupComponent:
    """One excitation of the run-up: mesh order ``order`` of the mesh line group
    ``meshes`` (``kind`` ``"mesh"``), or the shaft-order sources at one frequency
    (``kind`` ``"shaft"``: runouts and torque ripple orders, ``order`` the first
    source's shaft order, ``meshes`` the meshes a runout loads), at ``frequency_hz``
    (per speed), with the force amplitudes it gives (``{mesh: |F|}``, ``{bearing:
    |F|}``, arrays over the speeds; a bearing's ``|F|`` is its magnitude
    ``sqrt(|F_x|^2 + |F_y|^2)``), and ``bearing_parts``, ``{bearing: {part: |F_part|}}``
    of the parts ``x``, ``y`` (and ``loa``, ``oloa`` where the gear's meshes share a
    line of action)."""

    name: str
    order: int
    meshes: tuple[str, ...]
    frequency_hz: np.ndarray
    mesh_force: dict[str, np.ndarray]
    bearing_force: dict[str, np.ndarray]
    kind: str = "mesh"
    bearing_parts: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    #: ``{bearing: complex array (n_speeds, 2)}``: the bearing force phasors (peak) in
    #: global ``x``, ``y`` at each speed (0 where nothing is excited), for the noise
    #: analysis (:mod:`geartrain.analysis.noise`), which adds paths coherently
    bearing_phasors: dict[str, np.ndarray] = field(default_factory=dict)
    #: A 3-D train's: ``{bearing: {"z": array, "mx": array, "my": array}}``, complex
    #: (n_speeds,): the axial force and the moments about x and y (peak), beside
    #: ``bearing_phasors``, for the noise analysis's out-of-plane paths (empty planar)
    bearing_phasors_3d: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    #: With beam ``outputs``: ``{(kind, element): |value| array (n_speeds,)}``, the
    #: amplitude of each beam output (a shear's or moment's magnitude over ``x``, ``y``)
    beam_output: dict[tuple[str, str], np.ndarray] = field(default_factory=dict)
    #: With beam ``outputs``: ``{(kind, element, part): complex array (n_speeds,)}``,
    #: the phasors (peak) of each beam output part, 0 where nothing is excited
    beam_phasors: dict[tuple, np.ndarray] = field(default_factory=dict)

    @property
    def key(self):
        """The key of its superposed curve: its ``order`` (a mesh order) or its
        ``name`` (a shaft-order component)."""
        return self.order if self.kind == "mesh" else self.name


@dataclass(repr=False)
class RunupResult(Result):
    """A run-up response (:func:`runup`).

    Attributes
    ----------
    train, input : str
    speeds_rpm : ndarray (n_speeds,)
    orders : tuple of int
    components : list of RunupComponent
        Every (order, mesh line group) excitation, its frequency and its forces.
    mesh_force, bearing_force : dict
        ``{component: {order: array, ..., shaft component name: array, "total":
        array}}``: the force amplitude per mesh order (power sum over the mesh line
        groups), per shaft-order component, and in total (power sum over all),
        against speed.
    k_v : dict or None
        ``{mesh: array}``: ``1 + F_dyn / F_static`` per mesh of ``load``; None without
        a load.
    load : dict or None
        The static mesh forces ``{mesh: F_static}``.
    torque : dict or None
        ``{body: torque}`` given as the load, the static mesh forces following from them
        (:func:`~geartrain.analysis.simulate.static_mesh_forces`); None when the load
        was given as mesh forces.
    reaction : dict
        ``{body: torque}``: the reaction supplied to balance ``torque`` (one torque
        alone: at the output, or at ``reaction=``); empty when none was.
    damping : Any
    units : str
        The unit system of the forces (the train's; :meth:`to_units` converts).
    untoothed : list of str
        Meshes without teeth: no mesh frequency, not excited.
    bearing_parts : dict
        ``{bearing: {part: array}}``: the amplitude of each part of its force, ``x``,
        ``y`` (global) and ``loa``, ``oloa`` where the gear's meshes share a line of
        action, in total (power sum over all components) against speed;
        ``x^2 + y^2 = loa^2 + oloa^2`` is the total magnitude squared (the radial
        force: a 3-D train's bearings add the axial part ``z``, not in the magnitude).
    beam_outputs : dict
        With beam ``outputs``: ``{kind: {element: {order: array, ..., shaft component
        name: array, "total": array}}}``, the amplitude of each beam output (shear and
        moment: the magnitude over ``x``, ``y``) per order and in total, as
        ``mesh_force``; empty without.
    beam_parts : dict
        ``{kind: {element: {part: array}}}``: the totals of the ``x``, ``y`` parts of
        the shear and moment (power sums over all components).

    Every force here is a real amplitude (a magnitude), not a complex value.
    ``print()`` shows the table of ``geartrain runup`` (:meth:`summary`), and
    :meth:`to_dict` its ``--json``.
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
    bearing_parts: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    torque: dict[str, float] | None = None
    reaction: dict[str, float] = field(default_factory=dict)
    beam_outputs: dict[str, dict[str, dict]] = field(default_factory=dict)
    beam_parts: dict[str, dict[str, dict[str, np.ndarray]]] = field(default_factory=dict)

    drawer: ClassVar[str] = "runup"
    arrays: ClassVar[tuple[str, ...]] = ("speeds_rpm", "components", "mesh_force", "bearing_force")

    def _title(self) -> str:
        n = self.speeds_rpm
        return (
            f"{self.train!r}, {self.input!r} at {n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds), "
            f"orders {', '.join(map(str, self.orders))}, {len(self.components)} components, "
            f"forces in {self.units or '?'}"
        )

    def summary(self) -> str:
        """The table ``geartrain runup`` prints: each mesh's largest dynamic force (the
        total over the orders) and its speed, and the largest ``K_v`` with a load; a
        largest force at the first or last speed is flagged (the maximum may lie
        outside the range).

        Returns
        -------
        str
        """

        n = self.speeds_rpm
        damping = self.damping
        damping = f"{damping:g}" if isinstance(damping, numbers.Real) else repr(damping)
        lines = [
            f"{self.train}: {self.input!r} at {n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds), orders "
            f"{', '.join(map(str, self.orders)) or 'none (shaft orders only)'}, damping {damping}; "
            f"forces in {unit_of('force', self.units)} ({self.units})"
        ]
        width = max([len("mesh")] + [len(m) for m in self.mesh_force or self.bearing_force])
        lines.append(
            f"{'mesh':<{width}}  {'max F_dyn':>11}  {'at rpm':>8}"
            + ("  max K_v" if self.k_v else "")
        )
        # a largest value at either end of the sweep may not be the maximum: say so
        end = {0: "  (at the start of the range)", len(n) - 1: "  (at the end of the range)"}
        for m, per in self.mesh_force.items():
            total = per["total"]
            i = int(total.argmax())
            kv = f"  {self.k_v[m].max():.4g}" if self.k_v and m in self.k_v else ""
            flag = end.get(i, "") if len(n) > 1 else ""
            lines.append(f"{m:<{width}}  {total[i]:>11.4g}  {n[i]:>8.5g}{kv}{flag}")
        if not self.mesh_force:  # shaft orders only (an unbalanced rotor): the bearings
            lines[-1] = f"{'bearing':<{width}}  {'max F_dyn':>11}  {'at rpm':>8}"
            for b, per in self.bearing_force.items():
                total = per["total"]
                i = int(total.argmax())
                flag = end.get(i, "") if len(n) > 1 else ""
                lines.append(f"{b:<{width}}  {total[i]:>11.4g}  {n[i]:>8.5g}{flag}")
        return "\n".join(lines)

    def to_dict(self) -> dict:
        """Plain data (JSON), what ``geartrain runup --json`` prints: ``speeds_rpm``,
        ``orders``, ``mesh_force`` and ``bearing_force`` (``{component: {"1": [...],
        ..., "total": [...]}}``; every bearing also has the totals of its parts ``x``,
        ``y`` and ``magnitude`` (= ``total``), and ``loa``, ``oloa`` where the gear's
        meshes share a line of action), ``k_v`` (``{mesh: [...]}``, only with a load),
        ``load``, ``components`` (``name``, ``order``, ``meshes``, ``frequency_hz``),
        ``units``, and ``train``, ``input``, ``untoothed``. With beam ``outputs``, each
        kind asked for (``"beam_moment"``, ...) is a key ``{element: {"1": [...], ...,
        "total": [...]}}`` as ``mesh_force``, shear and moment with the totals of
        their parts ``x``, ``y`` and ``magnitude``.

        Returns
        -------
        dict
            JSON-ready; ``units`` names the unit of each key.
        """

        force = unit_of("force", self.units)

        def table(d):
            return {
                c: {str(k): np.asarray(v).tolist() for k, v in per.items()} for c, per in d.items()
            }

        out = {
            "train": self.train,
            "input": self.input,
            "speeds_rpm": self.speeds_rpm.tolist(),
            "orders": [str(k) if isinstance(k, Fraction) else k for k in self.orders],
            "mesh_force": table(self.mesh_force),
            "bearing_force": {
                b: {**per, **self._parts_of(b)} for b, per in table(self.bearing_force).items()
            },
            "components": [
                {
                    "name": c.name,
                    "kind": c.kind,
                    # a hunting order as the orders name it ("1/50": JSON has no fractions)
                    "order": str(c.order) if isinstance(c.order, Fraction) else c.order,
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
                "mesh_force": f"force [{force}], amplitude; totals add orders in power",
                "bearing_force": f"force [{force}], amplitude; totals add orders in power",
                "load": f"force [{force}], static mesh force",
                "k_v": "1 (1 + F_dyn / F_static)",
            },
        }
        for kind, per in self.beam_outputs.items():  # beam outputs asked for, by kind
            parts = self.beam_parts.get(kind, {})
            out[kind] = {
                e: {
                    **t,
                    **{p: np.asarray(v).tolist() for p, v in parts.get(e, {}).items()},
                    **({"magnitude": t["total"]} if parts.get(e) else {}),
                }
                for e, t in table(per).items()
            }
            unit = unit_of(output_dimension(kind), self.units)
            what = "magnitude over x, y" if kind in _BEAM_VECTOR else "modulus"
            out["units"][kind] = (
                f"{output_dimension(kind)} [{unit}], amplitude ({what}) at the element's "
                "end b; totals add orders in power"
            )
        if self.k_v is not None:
            out["k_v"] = {m: v.tolist() for m, v in self.k_v.items()}
            out["load"] = dict(self.load)
        if self.torque is not None:
            torque = unit_of("torque", self.units)
            out["torque"] = dict(self.torque)
            out["reaction"] = dict(self.reaction)
            out["units"]["torque"] = f"torque [{torque}], constant, on each body named"
            out["units"]["reaction"] = f"torque [{torque}], the reaction that balances it"
        return out

    def _parts_of(self, bearing: str) -> dict:
        """The JSON parts of a bearing's total force: ``x``, ``y``, (``loa``, ``oloa``)
        and ``magnitude``."""
        parts = self.bearing_parts.get(bearing)
        if not parts:
            return {}
        out = {p: np.asarray(v).tolist() for p, v in parts.items()}
        out["magnitude"] = np.asarray(self.bearing_force[bearing]["total"]).tolist()
        return out

    def to_units(self, units: str) -> RunupResult:
        """The same run-up with its forces (and static loads) in unit system ``units``;
        speeds, frequencies and ``k_v`` are unchanged.

        Parameters
        ----------
        units : str
            A unit system (:mod:`geartrain.quantities.units`).

        Returns
        -------
        RunupResult
            A new result; this one is unchanged.

        Raises
        ------
        ParameterError
            If ``units`` is not a known system.
        """
        from dataclasses import replace

        units = check_system("units", units)
        f = rescale("force", self.units, units)
        ft = rescale("torque", self.units, units)

        def table(d):
            return {c: {k: np.asarray(v) * f for k, v in per.items()} for c, per in d.items()}

        def forces(d):
            return {c: np.asarray(v) * f for c, v in d.items()}

        def beam_scale(kind):  # a shear or axial force, or a moment or torque
            return ft if output_dimension(kind) == "torque" else f

        return replace(
            self,
            components=[
                replace(
                    c,
                    mesh_force=forces(c.mesh_force),
                    bearing_force=forces(c.bearing_force),
                    bearing_parts=table(c.bearing_parts),
                    bearing_phasors=forces(c.bearing_phasors),
                    bearing_phasors_3d={
                        b: {p: v * (f if p == "z" else ft) for p, v in per.items()}
                        for b, per in c.bearing_phasors_3d.items()
                    },
                    beam_output={o: v * beam_scale(o[0]) for o, v in c.beam_output.items()},
                    beam_phasors={o: v * beam_scale(o[0]) for o, v in c.beam_phasors.items()},
                )
                for c in self.components
            ],
            mesh_force=table(self.mesh_force),
            bearing_force=table(self.bearing_force),
            bearing_parts=table(self.bearing_parts),
            load=None if self.load is None else {m: v * f for m, v in self.load.items()},
            torque=None if self.torque is None else {b: v * ft for b, v in self.torque.items()},
            reaction={b: v * ft for b, v in self.reaction.items()},
            beam_outputs={
                kind: {
                    e: {k: np.asarray(v) * beam_scale(kind) for k, v in per.items()}
                    for e, per in d.items()
                }
                for kind, d in self.beam_outputs.items()
            },
            beam_parts={
                kind: {
                    e: {p: np.asarray(v) * beam_scale(kind) for p, v in per.items()}
                    for e, per in d.items()
                }
                for kind, d in self.beam_parts.items()
            },
            units=units,
        )


def _check_load(
    load, toothed: list[str], meshes: list[str], units: str = ""
) -> dict[str, float] | None:
    if load is None:
        return None

    def value(m, v):
        if isinstance(v, str):  # "500 N"
            v = convert(f"runup: load of mesh {m!r}", "load", v, "force", units or None)
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
            raise ParameterError(f"runup: load of mesh {m!r} must be a finite number, got {v!r}")
        if v <= 0:
            raise ParameterError(f"runup: load of mesh {m!r} must be > 0 (N), got {v!r}")
        return float(v)

    if isinstance(load, Mapping):
        for m in load:
            if m not in meshes:
                raise TopologyError(
                    f"runup: load given for unknown mesh {m!r} (meshes: {meshes}; or "
                    "constant torques on bodies, {body: torque}, every key a body)"
                )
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
        out[k if isinstance(k, Fraction) else int(k)] = v
    return out


def _zero(own, field: float, terms, k: int, hunting=None) -> bool:
    """Whether a mesh's order-``k`` amplitude is 0: given as 0, or its own (``True``)
    and its series has no order ``k`` (without a series: its ``ste`` field is 0); at a
    hunting order (a Fraction) its own is its hunting series' term there, if any and above
    its :func:`~geartrain.analysis.orders.noise_floor`."""
    if own is True:
        if isinstance(k, Fraction):  # a line at the contact FFT's rounding is none
            return hunting is None or abs(hunting_term(*hunting, k)) <= noise_floor(hunting[1])
        if terms is None:
            return field == 0
        return k > len(terms) or terms[k - 1] == 0
    return not callable(own) and own == 0


def shaft_sources(train: GearTrain, unit, meshes: list[str], sense: int = 1) -> list[tuple]:
    """The shaft-order excitations of ``train``: gears' runouts and bodies' torque
    ripple orders (:mod:`geartrain.analysis.orders`), those at the same frequency joined
    into one excitation (their amplitudes add with their phases).

    Parameters
    ----------
    train : GearTrain
    unit : Speeds
        The kinematics at 1 rpm of the input.
    meshes : list of str
        Every mesh (the ``ste`` inputs), each given an amplitude (0 where no runout
        loads it).
    sense : {+1, -1}
        The input's physical sense of rotation (+1 counter-clockwise seen from +z):
        a body turns in ``sense`` times the sign of its speed in the kinematics, and
        its eccentricity with it.

    Returns
    -------
    list of (name, order, slope, Excitation, meshes)
        ``slope``: the frequency per input rpm (Hz/rpm); ``meshes``: those a runout
        loads. A source whose body does not turn (relative to its meshes' frame) is
        left out.
    """

    found = []  # (slope, name, order, {mesh: ste}, {body: torque})
    groups = None
    for b in train.bodies:
        d = train.body(b)
        table = d.get(RUNOUT)
        if table is not None and table["eccentricity"] > 0:
            groups = element_groups(train) if groups is None else groups
            by_speed: list = []  # [|relative speed per rpm|, {mesh: ste}]
            for s in (1, -1):
                for m, te in runout_ste(train, b, table, s, groups).items():
                    rel = unit.ratios.get(b, 0.0) - unit.frame_rpm.get(m, 0.0)
                    if abs(rel) <= SAME_SPEED or sense * (1 if rel > 0 else -1) != s:
                        continue
                    for entry in by_speed:
                        if abs(entry[0] - abs(rel)) <= SAME_SPEED * abs(rel):
                            entry[1][m] = te
                            break
                    else:
                        by_speed.append([abs(rel), {m: te}])
            for rel, ste in by_speed:
                found.append((rel / 60.0, f"1x runout {b}", 1, ste, {}, {}))
        table = d.get(TORQUE_ORDERS)
        r = abs(unit.ratios.get(b, 0.0))
        if table is not None and r > SAME_SPEED:
            for k, c in zip(table["order"], complex_terms(table)):
                if c != 0:
                    found.append((k * r / 60.0, f"{k}x torque {b}", k, {}, {b: complex(c)}, {}))
        if d.get("unbalance", 0.0) > 0:
            ratio, frame = _unbalanced_spin(train, unit, b)
            # in a turning carrier's frame the force turns at the body's speed relative
            # to the carrier, its size that of the body's own spin (module docstring)
            rel = ratio - frame
            spin = sense * (1 if rel > 0 else -1)
            force = unbalance_force(train, b, spin)
            if frame:
                force = {dof: c * (ratio / rel) ** 2 for dof, c in force.items()}
            found.append((abs(rel) / 60.0, f"1x unbalance {b}", 1, {}, {}, force))
    joined: list[list] = []
    for slope, name, order, ste, torque, force in found:
        for j in joined:
            if abs(j[0] - slope) <= SAME_SPEED * max(j[0], slope):
                j[1].append(name)
                for m, v in ste.items():
                    j[3][m] = j[3].get(m, 0.0) + v
                for body, v in torque.items():
                    j[4][body] = j[4].get(body, 0.0) + v
                for dof, v in force.items():
                    j[5][dof] = j[5].get(dof, 0.0) + v
                break
        else:
            joined.append([slope, [name], order, dict(ste), dict(torque), dict(force)])
    out = []
    for slope, names, order, ste, torque, force in joined:
        exc = Excitation(
            ste={m: ste.get(m, 0.0) for m in meshes},
            torque=torque,
            harmonic=1,
            phased=False,
            # an unbalance's force grows with the square of its spin, which is the
            # excitation's own frequency: m e (2 pi f)^2
            force={dof: _spun(c) for dof, c in force.items()},
        )
        out.append((" + ".join(names), order, slope, exc, tuple(ste)))
    return out


#: ``f -> c (2 pi f)^2`` (gt.frf's unbalance excitation uses the same)
_spun = spun_force


def _unbalanced_spin(train, unit, body: str) -> tuple[float, float]:
    """``(speed, frame speed)`` per input rpm of a body with an unbalance (signed): its
    own, and that of the carrier whose turning frame its ``x``, ``y`` are measured in (0
    outside a turning set); or an error naming the body and the field: a body that
    does not turn has no unbalance force, and a turning carrier's own unbalance is a
    steady force in its own frame (no vibration there to sweep)."""
    ratio = float(unit.ratios.get(body, 0.0))
    where = f"runup: {describe(train.body(body)['kind'], body)}: unbalance"
    if abs(ratio) <= SAME_SPEED:
        raise ParameterError(
            f"{where} = {train.body(body)['unbalance']:g} on a body that does not turn "
            f"(its speed is 0 for input {unit.input!r}): no unbalance force; remove it"
        )
    for s in find_sets(train):
        frame = float(unit.ratios.get(s.carrier, 0.0))
        if body in s.bodies and abs(frame) > SAME_SPEED:
            if abs(ratio - frame) <= SAME_SPEED * abs(ratio):
                # its set is analysed in the frame turning with it: there the force
                # stands still (a static load turning with the carrier), not a 1x order
                raise ParameterError(
                    f"{where}: {body!r} turns with the frame of its planetary set (carrier "
                    f"{s.carrier!r}), in which the set is analysed: there its unbalance is "
                    "a steady force, not a vibration the run-up sweeps; remove it (the "
                    "modes at speed and the static load are the carrier frame's)"
                )
            return ratio, frame
    return ratio, 0.0


def runup(
    train: GearTrain,
    *,
    input: str,
    rpm=Sweep(100.0, 6000.0, 300),  # noqa: B008  (frozen: one shared default is safe)
    orders=None,
    ste=None,
    damping: Any = SPEED_DAMPING,
    load=None,
    sense: int = 1,
    time_varying: bool = False,
    reaction: str | None = None,
    outputs=None,
) -> RunupResult:
    """The run-up response of ``train`` driven at ``input`` (module docstring).

    Parameters
    ----------
    train : GearTrain
    input : str
        The body driven.
    rpm : float, array_like or Sweep
        Input speeds, rpm, >= 0: one, an ascending array of them, or
        :class:`~geartrain.Sweep` ``(start, stop, points)``
        (:mod:`geartrain.quantities.speeds`).
    orders : sequence of int or Fraction, optional
        Mesh orders ``k`` (> 0), each excited at ``k f_mesh``. Default ``1 ... N``, ``N``
        the longest ``ste_orders`` series of the train's meshes, or ``(1, 2, 3)`` when
        none has one. A ``Fraction(q, L)`` is a hunting order (a contact STE with pitch
        deviations over a hunting cycle of ``L`` mesh cycles, ``docs/contact.md``): only
        the meshes' hunting series act there, named ``"q/Lx mesh"``.
    ste : mapping, optional
        ``{order: amplitude}`` or ``{order: {mesh: amplitude}}``; default each mesh's
        own STE at every order: its ``ste_orders`` series' term, or its ``ste``.
    damping : float or damping model
        As for :func:`geartrain.frf` (a bare number: modal damping ratio); default
        :data:`~geartrain.analysis.damping.SPEED_DAMPING`, the modal ratio 0.02.
    load : float or mapping, optional
        Static mesh force ``F_static`` (one for every mesh with teeth, or ``{mesh:
        force}``; a bare number in the train's force unit or a string with a unit,
        ``"500 N"``), for ``K_v = 1 + F_dyn / F_static``; no ``K_v`` without it. Or
        constant torques ``{body: torque}`` (every key a body; ``"100 N m"`` allowed),
        balanced as :func:`~geartrain.simulate` balances its load (one torque alone:
        the reaction at the output, or at ``reaction``): the static mesh forces are
        then the mean system's under them, and ``K_v`` is given for every toothed mesh
        they load.
    sense : {+1, -1}
        The input's physical sense of rotation: +1 counter-clockwise seen from +z,
        -1 clockwise (a train drawn with ``driver_sense = -1`` at its input). Only the
        phases of runouts depend on it (their eccentricities turn with their gears).
    reaction : str, optional
        With torques as ``load``: the body whose torque balances them (default: the
        output, with one torque given).
    time_varying : bool
        Include the meshes' time-varying stiffness (their ``variation``): the periodic
        steady state at every speed (:mod:`geartrain.analysis.periodic_runup`) instead of
        the constant-stiffness frequency response. Beam ``outputs`` are read from it too; refused
        with a turning carrier, housings, and ``sense = -1`` where rotors spin.
    outputs : str or sequence of str, optional
        Beam outputs to add to the forces (module docstring): ``"beam_shear"``,
        ``"beam_moment"``, ``"beam_axial"``, ``"beam_torque"``, each for every beam
        element or for one (``"beam_moment:s.e2"``); a 3-D train with beam shafts.
        The mesh and bearing forces are always given.

    Returns
    -------
    RunupResult

    Raises
    ------
    ParameterError
        A bad ``rpm``, ``orders``, ``ste`` or ``load``; ``outputs`` naming another
        kind than a beam output, or on a train without beams (a planar one).
    TopologyError
        An unknown input body or mesh, ratios that cannot be found, or no mesh with
        teeth (no mesh frequency); ``outputs`` naming an unknown element.

    Examples
    --------
    >>> import geartrain as gt
    >>> t = gt.GearTrain("pair")
    >>> t.add_gear("p", mass=1, inertia=2e-4, base_radius=0.02, teeth=20,
    ...            bearing={"kx": 1e8, "ky": 1e8})
    >>> t.add_gear("g", mass=2, inertia=4e-3, base_radius=0.06, teeth=60,
    ...            bearing={"kx": 1e8, "ky": 1e8})
    >>> t.add_mesh("p", "g", stiffness=2e8, ste=1e-6)
    >>> r = gt.runup(t, input="p", rpm=gt.Sweep(100, 6000, 50), orders=(1, 2), load=500.0)
    >>> list(r.mesh_force["p-g"]), r.k_v["p-g"].shape
    ([1, 2, 'total'], (50,))
    """
    # the speeds first: a bad rpm is refused before the train is read
    speeds = check_rpm("runup", rpm, why=" (speeds are magnitudes here)")

    train = frozen(train)  # read once: a prepared system or a snapshot
    input = input_body(train, input)  # a beam shaft by its name: its first node
    beam_requests = _check_beam_outputs(train, outputs)

    if isinstance(sense, bool) or sense not in (1, -1):
        raise ParameterError(f"runup: sense must be +1 or -1 (the input's rotation), got {sense!r}")
    if orders is not None:
        orders = check_orders(orders, hunting=True)
    unit, toothed, untoothed, groups = mesh_line_groups(train, input, who="runup")
    if not toothed and not any(
        train.body(b).get(key) for b in train.bodies for key in (RUNOUT, TORQUE_ORDERS, "unbalance")
    ):
        raise TopologyError(
            f"runup: train {train.name!r} has no mesh with teeth and no shaft-order source "
            "(runout, torque_orders, unbalance): nothing to excite (give the gears teeth = N)"
        )
    # a 3-D train's bearing moments too: the noise paths from them (bearing_phasors_3d)
    wanted = ["mesh_force", "bearing_force"]
    wanted += ["bearing_moment"] if dimension_of(train) == "3d" else []
    wanted += beam_requests
    analysis = HarmonicAnalysis(train, damping=damping, outputs=wanted, input=input)
    inputs = analysis.channels.inputs
    meshes = [name for k, name, inp in inputs if input_role(k, inp) == "ste"]
    series = {inputs[j][1]: c for j, c in analysis.series.items()
              if input_role(inputs[j][0], inputs[j][2]) == "ste"}  # fmt: skip
    flat = {name: analysis.channels.defaults[j] for j, (k, name, inp) in enumerate(inputs)
            if input_role(k, inp) == "ste"}  # fmt: skip
    hunting = {inputs[j][1]: c for j, c in analysis.hunting.items()
               if input_role(inputs[j][0], inputs[j][2]) == "ste"}  # fmt: skip
    # an asked-for order no mesh's STE reaches, in a train whose meshes have STE, is said
    # (a train without any, run for its shaft sources, is not warned of its mesh orders)
    asked = orders is not None and any(
        flat.get(m, 0) != 0 or m in series or m in hunting for m in meshes
    )
    if orders is None:
        orders = tuple(range(1, max((len(c) for c in series.values()), default=3) + 1))
        orders = orders if toothed else ()  # no mesh with teeth: shaft orders only
    amplitudes = _check_ste(ste, orders, meshes)
    torque, supplied = None, {}
    if isinstance(load, Mapping) and load and all(k in train.bodies for k in load):
        forces, applied, supplied = static_mesh_forces(train, load, reaction=reaction)
        torque = {b: v for b, v in applied.items() if b not in supplied}
        top = max((abs(f) for m, f in forces.items() if m in toothed), default=0.0)
        load = {m: abs(f) for m, f in forces.items() if m in toothed and abs(f) > 1e-9 * top}
        if not load:
            raise ParameterError(
                f"runup: the torques {dict(torque)} load no mesh with teeth (no static mesh "
                "force for K_v)"
            )
    elif reaction is not None:
        raise ParameterError("runup: reaction= balances constant torques: give load={body: torque}")
    load = _check_load(load, list(toothed), meshes, train.units)

    n = len(speeds)
    # the input's signed speed, for the terms at speed: a 3-D train's spinning rotors'
    # gyroscopic terms turn with the input's physical sense (a planar train's turning
    # carriers are solved at the speeds' magnitudes, as before)
    spun = speeds * (sense if dimension_of(train) == "3d" else 1)
    components: list[RunupComponent] = []
    mesh_names = list(dict.fromkeys(c for k, c, _ in analysis.outputs if k == "mesh_force"))
    bearings = list(dict.fromkeys(c for k, c, _ in analysis.outputs if k == "bearing_force"))
    beam_outs = [o for o in analysis.outputs if o[0] in BEAM_REPORTS]
    beam_keys = list(dict.fromkeys((k, c) for k, c, _ in beam_outs))
    if not isinstance(time_varying, (bool, np.bool_)):
        raise ParameterError(f"runup: time_varying must be True or False, got {time_varying!r}")

    # per speed and order: the complex response of every output and DOF, a few copies
    n_out = len(analysis.outputs)
    require(
        16.0 * 4 * n * len(orders) * (n_out + len(train.dofs)),
        f"runup: {n} speeds x {len(orders)} orders x {n_out} outputs",
        "ask for fewer speeds (rpm points) or fewer orders",
    )
    def own_of(k, ms):
        """The STE amplitudes of order ``k`` acting on the meshes ``ms`` alone."""
        given = amplitudes.get(k, True)
        pick = given.get if isinstance(given, Mapping) else (lambda m, d: given)
        return {m: pick(m, True) if m in ms else 0.0 for m in meshes}

    def silent(k, ms) -> bool:
        own = own_of(k, ms)
        return all(_zero(own[m], flat[m], series.get(m), k, hunting.get(m)) for m in ms)

    # asked-for orders no mesh's STE reaches: their components are zeros, and said
    quiet = [k for k in orders if asked and groups and all(silent(k, ms) for ms in groups)]
    if time_varying:  # the periodic state of the time-varying train at every speed
        # a 3-D train's spinning rotors alone (no carrier turns) the periodic state
        # carries itself (Omega G, hill.steady_state), at the input's +1 sense
        if analysis.frame is not None and analysis.frame.carriers:
            raise ParameterError(
                "runup: time_varying=True does not model a turning carrier's gyroscopic "
                "terms: use the constant-stiffness run-up at speed"
            )
        if analysis.frame is not None and sense != 1:
            raise ParameterError(
                f"runup: time_varying=True with sense = {sense}: the periodic state takes "
                f"the spinning rotors' gyroscopic terms of train {train.name!r} at the "
                "input's sense +1 only; use sense = +1 or the constant-stiffness run-up"
            )
        if analysis.coupling is not None:
            raise ParameterError(
                "runup: time_varying=True does not couple housings (their receptance acts "
                f"per frequency): train {train.name!r} has housings "
                f"{', '.join(train.housings)}; use the constant-stiffness run-up"
            )

        fields = periodic_components(
            train,
            input,
            speeds,
            orders,
            groups,
            toothed,
            amplitudes,
            damping,
            mesh_names,
            bearings,
            lines=analysis.lines,
            beam_requests=beam_requests,
            beam_outs=beam_outs,
            silent=quiet,
        )
        components = [
            RunupComponent(*f[:6], bearing_parts=f[6], beam_phasors=f[7],
                           beam_output=_beam_amplitudes(f[7], beam_keys))
            for f in fields
        ]  # fmt: skip
    for k in () if time_varying else orders:
        for ms in groups:
            f = float(k) * toothed[ms[0]] * speeds
            on = f > 0
            own = own_of(k, ms)
            exc = Excitation(ste=own, harmonic=k)
            mf = {m: np.zeros(n) for m in mesh_names}
            bf = {b: np.zeros(n) for b in bearings}
            bp = {b: {} for b in bearings}
            ph = {b: np.zeros((n, 2), dtype=complex) for b in bearings}
            ph3 = _phasors_3d(analysis, bearings, n)
            bo = {o: np.zeros(n, dtype=complex) for o in beam_outs}
            # nothing to solve: no STE on the group's meshes at this order
            if np.any(on) and not silent(k, ms):
                count = int(np.count_nonzero(on))
                stage(
                    "runup",
                    f"order {k} of {mesh_name(ms)}: {count} speeds",
                    float(count) * len(analysis.system.dofs) ** 2,
                )
                r = analysis.response(f[on], exc, rpm=spun[on])  # at its own speed
                _collect(r, on, mesh_names, bearings, mf, bf, bp, ph, ph3, bo)
            components.append(
                RunupComponent(
                    f"{k}x {mesh_name(ms)}",
                    k,
                    tuple(ms),
                    f,
                    mf,
                    bf,
                    bearing_parts=bp,
                    bearing_phasors=ph,
                    bearing_phasors_3d=ph3,
                    beam_output=_beam_amplitudes(bo, beam_keys),
                    beam_phasors=bo,
                )
            )
    # (the time-varying train answers at a whole order from the others' lines)
    quiet = [k for k in quiet if not any(
        np.any(v) for c in components if c.kind == "mesh" and c.order == k
        for v in (*c.mesh_force.values(), *c.bearing_force.values()))]  # fmt: skip
    if quiet:
        warn(
            f"runup: no mesh's STE acts at order(s) {', '.join(str(k) for k in quiet)} (no "
            "series term, hunting line or given amplitude there): their components are zero"
        )
    for name, order, slope, exc, loaded in shaft_sources(train, unit, meshes, sense):
        f = slope * speeds
        on = f > 0
        mf = {m: np.zeros(n) for m in mesh_names}
        bf = {b: np.zeros(n) for b in bearings}
        bp = {b: {} for b in bearings}
        ph = {b: np.zeros((n, 2), dtype=complex) for b in bearings}
        ph3 = _phasors_3d(analysis, bearings, n)
        bo = {o: np.zeros(n, dtype=complex) for o in beam_outs}
        if np.any(on):
            r = analysis.response(f[on], exc, rpm=spun[on])
            _collect(r, on, mesh_names, bearings, mf, bf, bp, ph, ph3, bo)
        components.append(
            RunupComponent(
                name, order, loaded, f, mf, bf, kind="shaft", bearing_parts=bp, bearing_phasors=ph,
                bearing_phasors_3d=ph3, beam_output=_beam_amplitudes(bo, beam_keys),
                beam_phasors=bo,
            )  # fmt: skip
        )

    def superpose(attr, names):
        out = {}
        for c in names:
            # squares of amplitudes scaled by the largest, so that an amplitude past
            # 1e154 (an STE of 1e200) is summed without overflowing: the same sum
            parts = [(comp, np.abs(getattr(comp, attr)[c])) for comp in components]
            scale = max((float(np.max(a, initial=0.0)) for _, a in parts), default=0.0)
            scale = scale if 0.0 < scale < np.inf else 1.0
            per = {k: np.zeros(n) for k in orders}
            for comp, a in parts:
                key = comp.order if comp.kind == "mesh" else comp.name
                per[key] = per.get(key, 0.0) + (a / scale) ** 2
            total = np.sqrt(sum(per.values())) * scale
            out[c] = {**{k: np.sqrt(v) * scale for k, v in per.items()}, "total": total}
        return out

    mesh_force = superpose("mesh_force", mesh_names)
    bearing_force = superpose("bearing_force", bearings)
    beam_outputs, beam_parts = {}, {}
    for (kind, e), per in superpose("beam_output", beam_keys).items():
        beam_outputs.setdefault(kind, {})[e] = per
        if kind in _BEAM_VECTOR:  # each part's total, as a bearing's
            beam_parts.setdefault(kind, {})[e] = {
                o[2]: _power_sum([np.abs(c.beam_phasors[o]) for c in components])
                for o in beam_outs
                if o[:2] == (kind, e)
            }
    parts = {}
    for b in bearings:  # each part's total: the power sum over every component
        names = list(dict.fromkeys(p for c in components for p in c.bearing_parts.get(b, {})))
        parts[b] = {
            p: _power_sum(
                [
                    np.abs(c.bearing_parts[b][p])
                    for c in components
                    if p in c.bearing_parts.get(b, {})
                ]
            )
            for p in names
        }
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
        bearing_parts=parts,
        torque=torque,
        reaction=supplied,
        beam_outputs=beam_outputs,
        beam_parts=beam_parts,
    )


#: A 3-D bearing's out-of-plane loads: ``(name in bearing_phasors_3d, output kind, part)``.
# a 3-D bearing's components beyond x, y, as a transfer path names them
_OUT_OF_PLANE = tuple((q, k, p) for q, (k, p) in OUTPUT_OF.items() if q not in ("x", "y"))


def _phasors_3d(analysis, bearings, n) -> dict:
    """Zero out-of-plane phasors ``{bearing: {"z", "mx", "my": (n,)}}`` of the bearings
    whose outputs carry them (none on a planar train)."""
    have = set(analysis.outputs)
    return {
        b: {q: np.zeros(n, dtype=complex) for q, k, p in _OUT_OF_PLANE if (k, b, p) in have}
        for b in bearings
        if any((k, b, p) in have for _, k, p in _OUT_OF_PLANE)
    }


def _collect(r, on, mesh_names, bearings, mf, bf, bp, ph, ph3=None, beam=None) -> None:
    """One excitation's response ``r`` at the speeds ``on`` into the component's
    arrays: mesh force moduli, bearing force magnitudes, parts and phasors (and a 3-D
    train's out-of-plane phasors ``ph3``, the beam outputs' phasors ``beam``)."""
    for m in mesh_names:
        mf[m][on] = np.abs(r.mesh_force(m))
    column = {o: i for i, o in enumerate(r.outputs)}
    for b in bearings:
        bf[b][on] = r.bearing_force(b)
        for p, v in r.bearing_force_parts(b).items():
            bp[b].setdefault(p, np.zeros(len(on)))[on] = v
        axial = column.get(("bearing_force", b, "z"))
        if axial is not None:  # 3-D: the axial part beside the radial x, y
            bp[b].setdefault("z", np.zeros(len(on)))[on] = np.abs(r.values[:, axial])
        ph[b][on, 0] = r.bearing_force(b, "x")
        ph[b][on, 1] = r.bearing_force(b, "y")
        for q, k, p in _OUT_OF_PLANE:
            if ph3 is not None and q in ph3.get(b, {}):
                ph3[b][q][on] = r.values[:, column[(k, b, p)]]
    for o, v in (beam or {}).items():
        v[on] = r.values[:, column[o]]


#: The beam output kinds with parts ``x``, ``y`` (a vector in the cross-section).
_BEAM_VECTOR = tuple(k for k, parts in BEAM_REPORTS.items() if None not in parts)


def _beam_amplitudes(phasors: dict, keys: list) -> dict:
    """``{(kind, element): amplitude}`` from the phasors ``{(kind, element, part):
    complex}``: the modulus, or the magnitude ``sqrt(|x|^2 + |y|^2)`` of a vector."""
    return {
        key: np.sqrt(sum(np.abs(v) ** 2 for o, v in phasors.items() if o[:2] == key))
        for key in keys
    }


def _check_beam_outputs(train, outputs) -> list[str]:
    """The beam output requests of ``runup(outputs=)``, checked before any numerics:
    only beam output kinds, on a train with beam elements, every element named known
    (:func:`~geartrain.analysis.harmonic.output_channels` names an unknown one)."""
    if outputs is None:
        return []
    request = [outputs] if isinstance(outputs, str) else outputs
    try:
        request = list(request)
    except TypeError:
        raise ParameterError(
            f"runup: outputs must be a string or a list of strings, got {outputs!r}"
        ) from None
    for item in request:
        if not isinstance(item, str):
            raise ParameterError(f"runup: outputs: each entry must be a string, got {item!r}")
        kind = item.partition(":")[0]
        if kind not in BEAM_REPORTS:
            raise ParameterError(
                f"runup: outputs {item!r}: the run-up adds beam outputs "
                f"({', '.join(BEAM_REPORTS)}) to its mesh and bearing forces, not {kind!r}"
            )
    if not request:
        return []
    planar = dimension_of(train) != "3d"
    # an unknown element is refused here, named (a planar train has no beam channels)
    if planar or not output_channels(train, request):
        plane = "planar" if planar else "3-D without beam shafts"
        raise ParameterError(
            f"runup: outputs {request[0]!r}: train {train.name!r} is {plane}; beam outputs "
            'need beam shafts in a 3-D train (dimension = "3d", [beams])'
        )
    return request


def _power_sum(amplitudes: list) -> np.ndarray:
    """``sqrt(sum a_k^2)`` of non-negative arrays, scaled by the largest so that an
    amplitude past 1e154 (an STE of 1e200) does not overflow its square."""
    scale = max((float(np.max(a, initial=0.0)) for a in amplitudes), default=0.0)
    scale = scale if 0.0 < scale < np.inf else 1.0
    return np.sqrt(sum((a / scale) ** 2 for a in amplitudes)) * scale
