"""Checks shared by the geometry functions: every input is a real, finite number (or a
broadcastable array of them) within its field's range, and a bad one raises
:class:`~geartrain.errors.ParameterError` naming the function, the field and the
offending value.

These helpers are vectorised: a field may be an array, and the message quotes the
first bad entry.
"""

from __future__ import annotations

import numbers

import numpy as np

from geartrain.errors import ParameterError


def _first_bad(values: np.ndarray, bad: np.ndarray) -> str:
    v = values[bad].flat[0] if values.ndim else values
    if values.ndim == 0:
        return f"{float(v):g}"
    idx = tuple(int(i) for i in np.argwhere(bad)[0])
    return f"{float(v):g} (at index {idx})"


def real(where: str, field: str, value: object) -> np.ndarray:
    """``value`` as a float array after checking it is real and finite.

    Parameters
    ----------
    where : str
        The calling function, e.g. ``"iso6336"``.
    field : str
        The field as the user wrote it, e.g. ``"module"`` or ``"z[1]"``.
    value : float or array_like
        Number(s) to check; ``bool`` and strings are refused.

    Returns
    -------
    numpy.ndarray
        ``value`` as a float array (0-d for a scalar).
    """
    if isinstance(value, (bool, np.bool_, str, bytes)) or value is None:
        raise ParameterError(f"{where}: {field} must be a real number, got {value!r}")
    if not isinstance(value, numbers.Real):
        try:
            arr = np.asarray(value)
        except Exception as err:  # ragged lists and the like
            raise ParameterError(
                f"{where}: {field} must be a real number or array: {err}"
            ) from None
        if arr.dtype == bool or not (
            np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)
        ):
            raise ParameterError(
                f"{where}: {field} must be real numbers, got {arr.dtype} {value!r}"
            )
    arr = np.asarray(value, dtype=float)
    bad = ~np.isfinite(arr)
    if bad.any():
        raise ParameterError(f"{where}: {field} must be finite, got {_first_bad(arr, bad)}")
    return arr


def bounded(
    where: str,
    field: str,
    value: object,
    *,
    above: float | None = None,
    below: float | None = None,
    at_least: float | None = None,
    at_most: float | None = None,
    what: str = "",
) -> np.ndarray:
    """:func:`real`, then every entry ``> above``, ``< below``, ``>= at_least`` and
    ``<= at_most`` (those given); ``what`` explains the bound in the message."""
    arr = real(where, field, value)
    for bound, op, text in (
        (above, np.less_equal, "greater than"),
        (below, np.greater_equal, "less than"),
        (at_least, np.less, "at least"),
        (at_most, np.greater, "at most"),
    ):
        if bound is None:
            continue
        bad = op(arr, bound)
        if bad.any():
            note = f" ({what})" if what else ""
            raise ParameterError(
                f"{where}: {field} must be {text} {bound:g}{note}, got {_first_bad(arr, bad)}"
            )
    return arr


def positive(where: str, field: str, value: object, what: str = "") -> np.ndarray:
    """:func:`real` and every entry > 0."""
    return bounded(where, field, value, above=0.0, what=what)


def teeth(where: str, field: str, value: object, *, signed: bool = True) -> np.ndarray:
    """Tooth counts: whole numbers with ``|z| >= 5`` (negative for an internal gear
    when ``signed``)."""
    arr = real(where, field, value)
    bad = arr != np.round(arr)
    if bad.any():
        raise ParameterError(
            f"{where}: {field} must be a whole number of teeth, got {_first_bad(arr, bad)}"
        )
    if not signed:
        bad = arr < 0
        if bad.any():
            raise ParameterError(
                f"{where}: {field} must be a positive tooth count here (an external gear), "
                f"got {_first_bad(arr, bad)}"
            )
    bad = np.abs(arr) < 5
    if bad.any():
        raise ParameterError(
            f"{where}: {field} = {_first_bad(arr, bad)}: a gear needs 5 teeth or more "
            "(negative counts are internal gears)"
        )
    return arr


def pair(where: str, field: str, value: object) -> tuple[object, object]:
    """Split a per-gear pair ``(v1, v2)``; a scalar applies to both gears."""
    if isinstance(value, (tuple, list)):
        if len(value) != 2:
            raise ParameterError(
                f"{where}: {field} must be one value or a pair (gear 1, gear 2), "
                f"got {len(value)} values"
            )
        return value[0], value[1]
    return value, value


def angle(where: str, field: str, value: object, *, below: float = 90.0) -> np.ndarray:
    """An angle in degrees, ``0 <= |value| < below``."""
    arr = real(where, field, value)
    bad = np.abs(arr) >= below
    if bad.any():
        raise ParameterError(
            f"{where}: {field} must be below {below:g} degrees, got {_first_bad(arr, bad)}"
        )
    return arr


def result(value):
    """A 0-d array as a Python float; arrays unchanged."""
    arr = np.asarray(value)
    return float(arr) if arr.ndim == 0 else arr
