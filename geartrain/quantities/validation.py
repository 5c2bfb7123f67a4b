"""Checks applied at the boundary, before any numerics run.

Each check names the component and the field so that a mistake in a large train is
found from the message alone.
"""

from __future__ import annotations

import math
import numbers
import unicodedata

from geartrain.errors import ParameterError, TopologyError

#: Whitespace a component name may not contain (it could not be told apart in tables).
_FORBIDDEN_IN_NAMES = "\n\t "

_SMALLEST_NORMAL = 2.2250738585072014e-308


def check_name(kind: str, name: object) -> str:
    """Return ``name`` if it is a usable component name, else raise TopologyError.

    A name may contain ``.`` (a planetary set's ``s1.sun``): a DOF name splits at its
    last ``.``, and no coordinate name has one.
    """
    if not isinstance(name, str) or not name:
        raise TopologyError(f"{kind} name must be a non-empty string, got {name!r}")
    bad = sorted({c for c in name if c in _FORBIDDEN_IN_NAMES or c.isspace()})
    if bad:
        raise TopologyError(
            f"{kind} name {name!r} contains {''.join(bad)!r}; names may not contain whitespace"
        )
    control = sorted({c for c in name if unicodedata.category(c) in ("Cc", "Cs", "Cn")})
    if control:
        raise TopologyError(
            f"{kind} name {name!r} contains {[hex(ord(c)) for c in control]}: control "
            "characters, lone surrogates and unassigned code points cannot be written to "
            "a train file (UTF-8 TOML)"
        )
    return name


def check_number(
    component: str,
    field: str,
    value: object,
    *,
    minimum: float | None = 0.0,
    strict: bool = True,
    normal: bool | None = None,
) -> float:
    """Return ``value`` as a float after checking type, finiteness and lower bound.

    Parameters
    ----------
    component : str
        Human-readable component description, e.g. ``"gear 'p'"``.
    field : str
        Field name as the user wrote it, e.g. ``"mass"``.
    value : object
        The value to check. ``bool`` is rejected although it is an ``int``.
    minimum : float or None
        Lower bound; ``None`` for none.
    strict : bool
        If true the bound is exclusive (``value > minimum``).
    normal : bool, optional
        Refuse a positive value below the smallest normal double (a field that
        divides); default: as ``strict``.
    """
    where = f"{component}: {field}"
    # ``type(...) is float`` first: the ABC check costs more than the rest, and a study
    # validates every value of every case
    if type(value) is not float and (
        isinstance(value, bool) or not isinstance(value, numbers.Real)
    ):
        raise ParameterError(f"{where} must be a real number, got {type(value).__name__} {value!r}")
    try:
        x = float(value)
    except OverflowError:  # a Python int beyond the float range
        bits = int(value).bit_length()
        raise ParameterError(
            f"{where} must be finite, got an integer of about {int(bits * 0.30103)} digits"
        ) from None
    if not math.isfinite(x):
        raise ParameterError(f"{where} must be finite, got {x!r}")
    if (strict if normal is None else normal) and minimum == 0.0 and 0 < x < _SMALLEST_NORMAL:
        # a non-negative field may divide (a mass, a radius; 0 means none): the square
        # root or the reciprocal of a subnormal loses every digit or overflows
        raise ParameterError(
            f"{where} is {x!r}, below the smallest normal double ({_SMALLEST_NORMAL:.3g}), "
            "too small to compute with: rescale the units"
        )
    if minimum is not None:
        if strict and not x > minimum:
            raise ParameterError(f"{where} must be > {minimum:g}, got {x!r}")
        if not strict and not x >= minimum:
            raise ParameterError(f"{where} must be >= {minimum:g}, got {x!r}")
    return x


def shown(value: object) -> str:
    """``value`` for a message: a huge integer by its size (``"an integer of 300
    digits"``), a long text cut, anything else as ``repr``."""
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10**30:
        return f"an integer of {len(str(abs(value)))} digits"
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def check_count(component: str, field: str, value: object, minimum: int, maximum: int) -> int:
    """Return ``value`` as an int after checking it is a whole number (an int, or a
    float with no fraction) in ``minimum ... maximum``.

    Parameters
    ----------
    component, field : str
        For the message: ``"rpm"``, ``"points"``.
    value : object
    minimum, maximum : int
        The bounds, inclusive (the maximum where the physics or the memory ends).

    Returns
    -------
    int
    """
    where = f"{component} {field}".strip()
    whole = not isinstance(value, bool) and (
        isinstance(value, numbers.Integral)
        or (isinstance(value, float) and math.isfinite(value) and value.is_integer())
    )
    if not whole:
        raise ParameterError(f"{where} must be a whole number, got {shown(value)}")
    n = int(value)
    if n < minimum:
        raise ParameterError(f"{where} must be at least {minimum:,}, got {shown(n)}")
    if n > maximum:
        raise ParameterError(f"{where} must be at most {maximum:,}, got {shown(n)}")
    return n
