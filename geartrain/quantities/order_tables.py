"""Excitation orders: the tables that give an excitation per order, and what they mean.

Three structured tables (:class:`~geartrain.components.Table`) carry excitation
orders; the component kinds declare them, this module checks and interprets them
(``docs/campbell.md``, *Excitation orders*):

* ``ste_orders = { amplitude = [a_1, a_2, ...], phase = [phi_1, phi_2, ...] }`` on a
  mesh: its STE as a harmonic series in mesh orders,
  ``epsilon(t) = sum_h a_h cos(2 pi h f_mesh t - phi_h - 2 pi h gamma)``, ``a_h >= 0``
  (length), ``phi_h`` in degrees (a lag of order ``h`` in its own cycle; default 0),
  ``gamma`` the mesh's ``phase`` field (planet phasing). Order ``h``'s complex
  amplitude is ``a_h exp(-i phi_h)`` times the planet factor ``exp(-2 pi i h gamma)``
  (:class:`~geartrain.analysis.excitation.Excitation`); orders beyond the list are 0. The
  table replaces the mesh's ``ste`` field as the default amplitude of the inputs it
  sizes (the STE and the friction it sizes), so a nonzero ``ste`` with a series is
  refused: ``ste`` alone is a flat spectrum, the same amplitude at every order.
* ``runout = { eccentricity = e, angle = beta }`` on a gear: its geometric centre sits
  ``e`` (length, >= 0) from its axis of rotation, in the direction ``beta`` (degrees,
  the train's global frame, at ``t = 0``; default 0), and turns with the gear. Its
  teeth move as if the gear translated by ``c(t) = e (cos(beta + s Omega t), sin(beta +
  s Omega t))`` (``Omega`` its speed relative to the frame the mesh's line of action is
  fixed in, ``s`` the sign of that speed: +1 counter-clockwise), so each of its meshes
  sees a transmission error once per revolution: with ``d`` the mesh deflection's
  coefficients of that end's ``x`` and ``y`` (``+n`` for the first end, ``-n`` for the
  second, ``n = (cos psi, sin psi)``), the unloaded deflection shifts by ``-d . c``,
  an STE of complex amplitude ``-e exp(i s beta) (d_x - i s d_y)`` at ``Omega``: for a
  driver ``-e exp(i s (beta - psi))``, of modulus ``e`` (:func:`runout_ste`).
* ``torque_orders = { order = [k, ...], amplitude = [T_k, ...], phase = [phi_k, ...] }``
  on a body with a torque input: ``T(t) = sum_k T_k cos(2 pi k f_b t - phi_k)`` in
  the body's positive rotation sense, ``f_b = |n_b| / 60`` its own shaft speed; orders
  whole numbers > 0, distinct; amplitudes >= 0; phases in degrees, default 0.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from geartrain.errors import ParameterError
from geartrain.quantities.validation import check_number

#: The most orders a table may list.
MAX_ORDERS = 10_000

#: The table names (train-file keys).
STE_ORDERS = "ste_orders"
RUNOUT = "runout"
TORQUE_ORDERS = "torque_orders"


def _table(where: str, key: str, value: Any, allowed: tuple, example: str) -> Mapping:
    if not isinstance(value, Mapping):
        raise ParameterError(f"{where}: {key} must be a table like {example}, got {value!r}")
    unknown = sorted(str(k) for k in value if k not in allowed)
    if unknown:
        raise ParameterError(f"{where}: {key} has unknown key(s) {unknown}; keys: {list(allowed)}")
    return value


def _list(where: str, key: str, value: Any) -> list:
    if isinstance(value, (str, bytes, Mapping)) or not isinstance(value, (list, tuple)):
        raise ParameterError(f"{where}: {key} must be a list of numbers, got {value!r}")
    if not value or len(value) > MAX_ORDERS:
        raise ParameterError(f"{where}: {key} must list 1 to {MAX_ORDERS} values, got {len(value)}")
    return list(value)


def _numbers(where: str, key: str, value: Any, minimum: float | None) -> list[float]:
    return [
        check_number(where, f"{key}[{i}]", v, minimum=minimum, strict=False)
        for i, v in enumerate(_list(where, key, value))
    ]


def _phases(where: str, key: str, value: Mapping, n: int) -> list[float]:
    if "phase" not in value:
        return [0.0] * n
    phase = _numbers(where, f"{key}.phase", value["phase"], None)
    if len(phase) != n:
        raise ParameterError(
            f"{where}: {key}.phase lists {len(phase)} values but {key}.amplitude {n}: "
            "one phase per order"
        )
    return phase


def parse_ste_orders(where: str, value: Any, attrs: Mapping) -> dict:
    """Check a mesh's ``ste_orders`` table (module docstring) and normalise it.

    Parameters
    ----------
    where : str
        The component, for messages.
    value : mapping
        ``{amplitude = [...], phase = [...]}`` as given.
    attrs : mapping
        The mesh's checked fields: its ``ste`` must be 0 (the series replaces it).

    Returns
    -------
    dict
        ``{"amplitude": [floats], "phase": [floats]}``.

    Raises
    ------
    ParameterError
        Naming the component and the key: not a table, an unknown key, no amplitudes,
        a negative or non-finite amplitude, phases of another length, a nonzero ``ste``.
    """
    example = "{ amplitude = [1e-6, 3e-7], phase = [0.0, 30.0] }"
    value = _table(where, STE_ORDERS, value, ("amplitude", "phase"), example)
    if "amplitude" not in value:
        raise ParameterError(f"{where}: {STE_ORDERS}.amplitude (one per mesh order) is required")
    amplitude = _numbers(where, f"{STE_ORDERS}.amplitude", value["amplitude"], 0.0)
    phase = _phases(where, STE_ORDERS, value, len(amplitude))
    _check_no_flat(where, attrs)
    return {"amplitude": amplitude, "phase": phase}


def _check_no_flat(where: str, attrs: Mapping) -> None:
    ste = attrs.get("ste", 0.0)
    if ste:
        raise ParameterError(
            f"{where}: ste = {ste:g} together with {STE_ORDERS}: give ste (one amplitude "
            f"at every order) or {STE_ORDERS} (an amplitude per order), not both"
        )


def parse_runout(where: str, value: Any, attrs: Mapping) -> dict:
    """Check a gear's ``runout`` table (module docstring) and normalise it.

    Parameters
    ----------
    where : str
        The component, for messages.
    value : mapping
        ``{eccentricity = e, angle = beta}`` as given.
    attrs : mapping
        The gear's checked fields (unused: a runout needs nothing of them).

    Returns
    -------
    dict
        ``{"eccentricity": e, "angle": beta}`` as floats.

    Raises
    ------
    ParameterError
        Naming the component and the key.
    """
    value = _table(
        where, RUNOUT, value, ("eccentricity", "angle"), "{ eccentricity = 2e-5, angle = 0.0 }"
    )
    if "eccentricity" not in value:
        raise ParameterError(f"{where}: {RUNOUT}.eccentricity (length) is required")
    e = check_number(
        where, f"{RUNOUT}.eccentricity", value["eccentricity"], minimum=0.0, strict=False
    )
    angle = check_number(where, f"{RUNOUT}.angle", value.get("angle", 0.0), minimum=None)
    return {"eccentricity": e, "angle": angle}


def parse_torque_orders(where: str, value: Any, attrs: Mapping) -> dict:
    """Check a body's ``torque_orders`` table (module docstring) and normalise it.

    Parameters
    ----------
    where : str
        The component, for messages.
    value : mapping
        ``{order = [...], amplitude = [...], phase = [...]}`` as given.
    attrs : mapping
        The body's checked fields (unused).

    Returns
    -------
    dict
        ``{"order": [ints], "amplitude": [floats], "phase": [floats]}``.

    Raises
    ------
    ParameterError
        Naming the component and the key: an order that is not a whole number > 0 or
        is repeated, a negative amplitude, lists of different lengths.
    """
    key = TORQUE_ORDERS
    example = "{ order = [2, 4], amplitude = [5.0, 1.0], phase = [0.0, 90.0] }"
    value = _table(where, key, value, ("order", "amplitude", "phase"), example)
    for need in ("order", "amplitude"):
        if need not in value:
            raise ParameterError(f"{where}: {key}.{need} is required ({example})")
    orders = []
    for i, k in enumerate(_list(where, f"{key}.order", value["order"])):
        whole = not isinstance(k, bool) and (
            isinstance(k, (int, np.integer)) or (isinstance(k, float) and k.is_integer())
        )
        if not whole or k <= 0:
            raise ParameterError(
                f"{where}: {key}.order[{i}] must be a whole number > 0 (an order of the "
                f"shaft speed), got {k!r}"
            )
        orders.append(int(k))
    if len(set(orders)) != len(orders):
        raise ParameterError(f"{where}: {key}.order lists an order twice: {orders}")
    amplitude = _numbers(where, f"{key}.amplitude", value["amplitude"], 0.0)
    if len(amplitude) != len(orders):
        raise ParameterError(
            f"{where}: {key}.amplitude lists {len(amplitude)} values but {key}.order "
            f"{len(orders)}: one amplitude per order"
        )
    phase = _phases(where, key, value, len(orders))
    return {"order": orders, "amplitude": amplitude, "phase": phase}


def complex_terms(table: Mapping) -> np.ndarray:
    """``a_h exp(-i phi_h)`` of a series table (``amplitude``, ``phase`` in degrees)."""
    a = np.asarray(table["amplitude"], dtype=float)
    phi = np.radians(np.asarray(table["phase"], dtype=float))
    return a * np.exp(-1j * phi)
