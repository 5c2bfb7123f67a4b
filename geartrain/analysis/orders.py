"""Excitation orders: what the order tables mean for an assembled train.

The tables themselves (``ste_orders``, ``runout``, ``torque_orders``) are parsed and
checked where the kinds declare them (:mod:`geartrain.quantities.order_tables`, whose
docstring gives their meaning); this module turns them into the input channels'
amplitudes per order (which the frequency response, the run-up, the periodic state
and the simulation all read) and the STE a runout causes.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from fractions import Fraction

import numpy as np

from geartrain.components import describe
from geartrain.components import kind as kind_of
from geartrain.errors import ParameterError, TopologyError
from geartrain.numeric.assembly import element_groups
from geartrain.quantities import values as quantities
from geartrain.quantities.order_tables import complex_terms


def input_series(train, inputs) -> dict[int, np.ndarray]:
    """The series tables that give input channels their amplitude per order.

    A kind's table with :attr:`~geartrain.components.Table.series_of` ``= field`` is
    the series of every input whose default amplitude is that field (a mesh's
    ``ste_orders``: its STE and the friction the STE sizes). A component without the
    table may have derived it (a mesh's ``ste = { model = "contact" }`` keeps the
    computed ``ste_orders`` in its geometry).

    Parameters
    ----------
    train : GearTrain
    inputs : list of (kind, component, input)
        The input channels (:attr:`Channels.inputs`).

    Returns
    -------
    dict
        ``{column: complex array (a_h exp(-i phi_h), h = 1 ... n)}`` of the channels
        with a series.

    Raises
    ------
    ParameterError
        A component with both a series and a nonzero field it replaces (the field set
        after the series).
    """

    out = {}
    found: dict = {}  # (kind, input) -> (kind, field, its series tables), looked up once
    for j, (kname, name, inp) in enumerate(inputs):
        if (kname, inp) not in found:
            k = kind_of(kname)
            fname = k.inputs.get(inp)
            found[(kname, inp)] = (
                k,
                fname,
                [t for t in k.tables if fname is not None and t.series_of == fname],
            )
        k, fname, tables = found[(kname, inp)]
        if not tables:
            continue
        attrs = train.body(name) if k.is_body else train.element(name).attrs
        for t in tables:
            table, derived = series_table(attrs, t.name)
            if table is None:
                continue
            if derived:  # geometry is SI; the channels are in the train's
                f = quantities.from_si(1.0, k.field(fname).dim, train.units)
                table = {**table, "amplitude": [a * f for a in table["amplitude"]]}
            if attrs.get(fname):
                raise ParameterError(
                    f"{describe(kname, name)}: {fname} = {attrs[fname]:g} together with "
                    f"{t.name}: give {fname} or {t.name}, not both"
                )
            out[j] = complex_terms(table)
    return out


def series_table(attrs: Mapping, name: str) -> tuple[Mapping | None, bool]:
    """A component's series table ``name``, given or derived.

    Parameters
    ----------
    attrs : mapping
        The component's fields.
    name : str
        The table (:attr:`~geartrain.components.Table.name`, ``"ste_orders"``).

    Returns
    -------
    (table or None, bool)
        The table as given, or else the one its geometry derived (``ste = { model =
        "contact" }``, in SI units: ``True``); ``(None, False)`` without either.
    """
    table = attrs.get(name)
    if table is not None:
        return table, False
    table = (attrs.get("geometry") or {}).get(name)
    return table, table is not None


def term(series: np.ndarray, h: int) -> complex:
    """Order ``h`` (1-based) of a series of complex terms: 0 beyond its end."""
    return complex(series[h - 1]) if 1 <= h <= len(series) else 0j


#: The geometry key of a mesh's hunting orders (``ste = { model = "contact" }`` with
#: pitch deviations, :func:`geartrain.geometry.contact.contact_series`).
HUNTING = "ste_hunting"


def hunting_series(train, inputs) -> dict[int, tuple[int, np.ndarray]]:
    """The hunting orders of the input channels whose STE a contact analysis over a
    hunting cycle computed (pitch deviations, ``docs/contact.md``).

    Parameters
    ----------
    train : GearTrain
    inputs : list of (kind, component, input)
        The input channels.

    Returns
    -------
    dict
        ``{column: (L, complex terms c_q, q = 1 ...)}``: term ``q`` at the hunting
        order ``q / L`` of the mesh frequency, in the train's units; the inputs the
        mesh's STE sizes (its STE and the friction it sizes), as :func:`input_series`.
    """
    out = {}
    for j, (kname, name, inp) in enumerate(inputs):
        k = kind_of(kname)
        fname = k.inputs.get(inp)
        if k.is_body or fname is None or not any(t.series_of == fname for t in k.tables):
            continue
        table = (train.element(name).attrs.get("geometry") or {}).get(HUNTING)
        if table is None:
            continue
        f = quantities.from_si(1.0, k.field(fname).dim, train.units)
        out[j] = (int(table["cycles"]), complex_terms(table) * f)
    return out


def hunting_term(cycles: int, series: np.ndarray, h) -> complex:
    """The term of a hunting series at the (rational) mesh order ``h``: ``c_q`` for
    ``q = h L`` where that is a whole number, else 0 (no line there)."""
    q = h * cycles
    if abs(q - round(q)) > 1e-9 * max(1.0, abs(q)):
        return 0j
    return term(series, int(round(q)))


#: A hunting line below this fraction of its series' largest is not driven by default
#: (the FFT's rounding of the contact STE, some 1e-16 of it, is not a line).
HUNTING_NOISE = 1e-12


def noise_floor(amplitudes, axis=None):
    """:data:`HUNTING_NOISE` of the largest amplitude (along ``axis``): a line at or
    below it is the contact solve's rounding, not a line.

    Parameters
    ----------
    amplitudes : array_like
        Complex or real amplitudes of one series (or of several, along ``axis``).
    axis : int, optional
        The axis of the lines; default the whole array.

    Returns
    -------
    float or ndarray
        The floor (of each series along ``axis``); 0 for no line.
    """
    return HUNTING_NOISE * np.max(np.abs(np.asarray(amplitudes)), axis=axis, initial=0.0)


def hunting_lines(hunting: Mapping[int, tuple[int, np.ndarray]]) -> tuple:
    """The hunting orders a train's own hunting series excite beside its mesh orders:
    ``Fraction(q, L)`` for every nonzero term ``q`` that is no multiple of ``L`` (those
    are the mesh orders, :func:`series_orders`), ascending. The time-domain analyses
    drive these by default with the mesh orders.

    Parameters
    ----------
    hunting : mapping
        ``{column: (L, terms)}`` (:func:`hunting_series`).

    Returns
    -------
    tuple of Fraction
    """
    out = set()
    for cycles, terms in hunting.values():
        a = np.abs(np.asarray(terms))
        # a line at rounding level of the series' largest is the contact solve's noise
        # (a pinion's pitch deviations alone give lines at multiples of 1 / z_1 only)
        q = np.flatnonzero(a > noise_floor(a)) + 1
        out.update(Fraction(int(k), int(cycles)) for k in q if k % cycles)
    return tuple(sorted(out))


def runout_ste(train, body: str, table: Mapping, sense: int, groups=None) -> dict:
    """The STE that a gear's runout makes on each of its meshes (module docstring).

    The mesh deflection's coefficients of the gear's translation are read from the
    element's own deflection rows (the ones its energy is written through), so the
    projection on the line of action and its sign at either end are the element's.

    Parameters
    ----------
    train : GearTrain
    body : str
        The gear with the runout.
    table : mapping
        Its normalised ``runout`` table (``eccentricity``, ``angle`` in degrees).
    sense : {+1, -1}
        The sign of the gear's speed relative to the meshes' frame (+1:
        counter-clockwise seen from +z).
    groups : dict, optional
        The train's element groups (:func:`geartrain.numeric.assembly.element_groups`),
        if already built. Elements with an ``ste`` input, a line of action and one
        deflection (the meshes) take part.

    Returns
    -------
    dict
        ``{element: complex STE amplitude at the gear's shaft frequency}``; the
        amplitude ``-e exp(i s beta) (d_x - i s d_y)``.
    """

    e = float(table["eccentricity"])
    rot = e * np.exp(1j * sense * math.radians(float(table["angle"])))
    out = {}
    for grp in (element_groups(train) if groups is None else groups).values():
        k = grp.kind
        if "ste" not in k.roles.values() or k.line_of_action is None:
            continue
        if body not in {b for ends in grp.ends for b in ends}:
            continue
        Cd = np.asarray(grp.matrix("Cd"), dtype=float)
        if Cd.ndim != 3 or Cd.shape[1] != 1:
            continue
        coords = list(k.local_coords())
        for i_e, ends in enumerate(grp.ends):
            for i, end in enumerate(ends):
                if end != body:
                    continue
                role = k.ends[i]
                dx = Cd[i_e, 0, coords.index(f"x_{role}")]
                dy = Cd[i_e, 0, coords.index(f"y_{role}")]
                out[grp.names[i_e]] = complex(-rot * (dx - 1j * sense * dy))
    return out


def unbalance_force(train, body: str, sense: int, who: str = "runup") -> dict:
    """The force of a body's unbalance per unit squared spin, on its ``x`` and ``y``.

    A static unbalance ``m e`` (field ``unbalance``) at angle ``phi`` (field
    ``unbalance_phase``, degrees from +x towards +y at t = 0) turns with its body: its
    angle is ``phi + s Omega t`` (``Omega = |Omega_b|``, ``s = +1`` counter-clockwise
    seen from +z), and it pulls the body's centre outward with the force

        F(t) = m e Omega^2 (cos(phi + s Omega t), sin(phi + s Omega t)),

    whose phasors (``F = Re(F_hat exp(i Omega t))``) are ``F_x = m e Omega^2
    exp(i s phi)`` and ``F_y = -i s F_x``: y lags x by a quarter turn when the body
    turns counter-clockwise (a forward circular force; leads it when clockwise).

    Parameters
    ----------
    train : GearTrain
    body : str
        The body with an unbalance (a gear, a disk: a body with ``x`` and ``y``).
    sense : {+1, -1}
        The sign of the body's spin (+1: counter-clockwise seen from +z).
    who : str
        The analysis, for the messages.

    Returns
    -------
    dict
        ``{dof: complex}``: ``F_x / Omega^2`` on ``"body.x"`` and ``F_y / Omega^2`` on
        ``"body.y"`` (mass times length; multiply by the square of the body's spin,
        rad/s, for the force).

    Raises
    ------
    ParameterError
        A body whose ``x`` or ``y`` is not a coordinate of the train (held, or a kind
        without them), naming the body and the field.
    """
    d = train.body(body)
    me = float(d.get("unbalance", 0.0))
    dofs = set(train.dofs)
    missing = [c for c in ("x", "y") if f"{body}.{c}" not in dofs]
    if missing:
        raise ParameterError(
            f"{who}: {describe(d['kind'], body)}: unbalance = {me:g} needs the body's x and "
            f"y to move, but {', '.join(missing)} {'is' if len(missing) == 1 else 'are'} "
            "held (fixed, or a rigid bearing): the force would load nothing"
        )
    fx = me * np.exp(1j * sense * math.radians(float(d.get("unbalance_phase", 0.0))))
    return {f"{body}.x": complex(fx), f"{body}.y": complex(-1j * sense * fx)}


def spun_force(c: complex):
    """``f -> c (2 pi f)^2``: an unbalance's force at its own shaft frequency ``f`` (Hz),
    ``c`` a term of :func:`unbalance_force`.

    Parameters
    ----------
    c : complex
        The force per unit squared spin (mass times length).

    Returns
    -------
    callable
        ``f_hz -> ndarray`` of complex forces.
    """
    return lambda f_hz: c * (2 * np.pi * np.asarray(f_hz, dtype=float)) ** 2


def unbalance_excitation_forces(train, excitation, who: str = "frf") -> dict:
    """The DOF forces of an :class:`~geartrain.analysis.excitation.Excitation`'s
    ``unbalance`` (its bodies' 1x forces at the frequency axis, :func:`spun_force`)
    added to its own ``force``.

    Parameters
    ----------
    train : GearTrain or prepared system
    excitation : Excitation
    who : str
        The analysis, for the messages.

    Returns
    -------
    dict
        ``{dof: amplitude}``: ``excitation.force`` and the unbalance forces.

    Raises
    ------
    TopologyError
        A body the train does not have.
    ParameterError
        A body without an ``unbalance`` (or 0), or whose ``x``, ``y`` are held; a force
        given on the same DOF.
    """
    out = dict(excitation.force)
    for b in excitation.unbalance or ():
        if b not in train.bodies:
            raise TopologyError(
                f"{who}: excitation: unbalance of unknown body {b!r} (bodies: "
                f"{list(train.bodies)})"
            )
        if not float(train.body(b).get("unbalance", 0.0) or 0.0) > 0:
            raise ParameterError(
                f"{who}: excitation: unbalance of {describe(train.body(b)['kind'], b)}, "
                "which has none (its field unbalance is 0: give it, e.g. '5 g mm')"
            )
        for dof, c in unbalance_force(train, b, excitation.unbalance_sense, who=who).items():
            if dof in out:
                raise ParameterError(
                    f"{who}: excitation: a force on {dof!r} beside the unbalance of {b!r} "
                    "(give one of them)"
                )
            out[dof] = spun_force(c)
    return out


def series_orders(series: Mapping[int, np.ndarray]) -> tuple[int, ...]:
    """The mesh orders a train's own STE series excite: ``1 ... n`` for the longest
    series ``n`` (empty without a series). The time-domain analyses (periodic state,
    simulation) drive these by default, as :func:`geartrain.runup` reports them.

    Parameters
    ----------
    series : mapping
        ``{column: complex terms}`` (:func:`input_series`).

    Returns
    -------
    tuple of int
    """
    return tuple(range(1, max((len(c) for c in series.values()), default=0) + 1))
