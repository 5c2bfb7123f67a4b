"""The run-up with the time-varying mesh stiffness (``gt.runup(..., time_varying=True)``).

At every speed the periodic steady state of the time-varying train
(:mod:`geartrain.analysis.hill`) is solved once, with every mesh's STE at every order of
the run-up acting together (coherently: they are phase-locked by the teeth), and each
run-up component (order ``k``, mesh line group) takes the lines at ``k f_group``: the
mesh forces' moduli and the bearing forces' magnitudes there (and, with beam
``outputs``, each beam element's stress resultants: the same lines of its outputs
``(K_e u_e)_b``, read from the DOF harmonics as gt.periodic reads them). Mesh line groups that
share their frequency at every speed (Model C's two meshes) are one component, since
the periodic state has one line at that frequency. Lines at other frequencies (the
higher harmonics the stiffness variation creates, combination tones of meshes at
different frequencies) are not run-up orders and are left out of the totals.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from geartrain.analysis.campbell import mesh_name
from geartrain.analysis.excitation import Excitation
from geartrain.analysis.floquet import warn_if_unstable
from geartrain.analysis.hill import HillSystem, steady_state
from geartrain.analysis.response import Response
from geartrain.components import input_role


def periodic_components(
    train,
    input: str,
    speeds: np.ndarray,
    orders: tuple[int, ...],
    groups: list[list[str]],
    toothed: Mapping[str, float],
    amplitudes: Mapping[int, Any],
    damping: Any,
    mesh_names: list[str],
    bearings: list[str],
    lines: Mapping | None = None,
    beam_requests: tuple[str, ...] | list[str] = (),
    beam_outs: tuple | list = (),
    silent: tuple | list = (),
) -> list:
    """The run-up components from the periodic state at every speed, as the fields of
    :class:`geartrain.analysis.runup.RunupComponent`.

    Parameters
    ----------
    train : GearTrain
    input : str
    speeds : ndarray
        rpm.
    orders : tuple of int
    groups : list of list of str
        Mesh line groups (:func:`geartrain.analysis.campbell.mesh_line_groups`).
    toothed : mapping
        ``{mesh: Hz per rpm}``.
    amplitudes : mapping
        The run-up's checked ``ste`` (``{order: amplitude or {mesh: amplitude}}``).
    damping : Any
    mesh_names, bearings : list of str
        The outputs to fill.
    lines : mapping, optional
        The bodies' lines of action (:attr:`Response.lines`), for the bearing forces'
        ``loa`` and ``oloa`` parts.
    beam_requests : list of str, optional
        The run-up's checked beam output requests (``"beam_moment"``,
        ``"beam_shear:s.e2"``), added to the periodic state's outputs.
    beam_outs : list of tuple, optional
        Their ``(kind, element, part)`` labels, the keys of the phasors returned.
    silent : list, optional
        Orders at which no mesh's STE acts: not excited; their components are the lines
        other orders drive there (a whole order's parametric response), else zeros.

    Returns
    -------
    list of tuple
        ``(name, order, meshes, frequency_hz, mesh_force, bearing_force,
        bearing_parts, beam_phasors)`` each; ``beam_phasors`` is ``{label: complex
        array (n_speeds,)}``, the line of each beam output (empty without).
    """

    wanted = ["mesh_force", "bearing_force", *beam_requests]
    system = HillSystem(train, damping=damping, outputs=wanted)
    column = {o: c for c, o in enumerate(system.outputs)}

    warn_if_unstable(train, system.P, input, speeds, damping, "runup (time_varying)")
    meshes = [c for k, c, inp in system.inputs if input_role(k, inp) == "ste"]
    by_order = {}
    for k in orders:
        if k in silent:  # no STE there: only the lines other orders drive (a whole order's)
            continue
        given = amplitudes.get(k, True)
        if isinstance(given, Mapping):
            ste = {m: given.get(m, True) for m in meshes}
        else:
            ste = {m: given for m in meshes}
        by_order[k] = Excitation(ste=ste)
    # groups at one frequency per rpm are one line of the periodic state
    merged: dict[float, list[str]] = {}
    for ms in groups:
        key = next((f for f in merged if np.isclose(f, toothed[ms[0]], rtol=1e-12)), None)
        merged.setdefault(toothed[ms[0]] if key is None else key, []).extend(ms)
    n = len(speeds)
    out = {
        (k, f): (
            {m: np.zeros(n) for m in mesh_names},
            {b: np.zeros(n) for b in bearings},
            {b: {} for b in bearings},
            {o: np.zeros(n, dtype=complex) for o in beam_outs},
        )
        for k in orders
        for f in merged
    }
    start = None  # each speed's doubling starts from the last one's converged H / 2
    # the whole orders reported: up to the highest asked for (a hunting order 1/25 is
    # reported with the first)
    top = max(1, math.ceil(max(orders)))
    for i, rpm in enumerate(speeds):
        if rpm <= 0 or not by_order:
            continue  # nothing turns (or no order has an STE): nothing is excited
        r = steady_state(system, input, float(rpm), excitation=by_order, orders=top, start=start)
        start = r.harmonics // 4  # the doubling compares H / 2 with H: start one below
        spectrum = r.spectrum
        if lines:  # read along the lines of action too
            spectrum = Response(
                spectrum.frequency_hz, spectrum.outputs, spectrum.values, lines=lines
            )
        for (k, f), (mf, bf, bp, bo) in out.items():
            want = float(k * f * rpm)
            j = r.line(want)
            if abs(r.frequency_hz[j] - want) > 1e-9 * want:
                continue  # no line there (a fraction of no class solved): zeros, not a neighbour's
            for m in mesh_names:
                mf[m][i] = abs(r.mesh_force(m)[j])
            for b in bearings:
                bf[b][i] = r.bearing_force(b)[j]
                for p, v in spectrum.bearing_force_parts(b).items():
                    bp[b].setdefault(p, np.zeros(n))[i] = v[j]
            for o, v in bo.items():  # the line's complex value, as the mesh force's
                v[i] = r.spectrum.values[j, column[o]]
    return [
        (f"{k}x {mesh_name(merged[f])}", k, tuple(merged[f]), k * f * speeds, mf, bf, bp, bo)
        for (k, f), (mf, bf, bp, bo) in out.items()
    ]
