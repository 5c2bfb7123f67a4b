"""Values with units at the boundary: ``"3 mm"``, ``"20 deg"``, ``"4e8 N/m"`` or a pint
``Quantity``, converted into a train's unit system (:mod:`geartrain.quantities.units`).

A train stores plain numbers in its coherent system; this module is where a value
that carries a unit becomes one. A bare number is already in the system (it takes the
train's ``units``). A string is a number followed by a unit pint reads (``"0.05 kg
m^2"``, ``"2e5 N m/rad"``, ``"0.3 rad"``); a string of a number alone is refused (a
quoted number is a slip more often than a choice).
The number is read by Python's ``float`` (so ``repr`` of a float reads back exactly) and
only the unit by pint, whose factor then multiplies it: a unit already the system's
converts by exactly 1.

pint (a well-kept, widely used units library: its parser and dimension algebra are
what geartrain would otherwise write) is imported on the first unit met, so
``import geartrain`` and trains of bare numbers never load it.

Design data (a gear's module, face width, material table) are stored in SI, the units
of :mod:`geartrain.geometry`, whatever the train's system: their bare numbers are read
in the system and converted (:func:`design_to_si`), and what they derive (a mass, a mesh
stiffness) is converted back into the system (:func:`from_si`).
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Mapping
from typing import Any

from geartrain.errors import ParameterError
from geartrain.quantities.units import (
    DEFAULT_SYSTEM,
    DIMENSIONS,
    SI_VALUES,
    UNIT_SYSTEMS,
    system_of,
    unit_of,
)

#: A leading number (what ``float`` reads) and the rest, the unit.
_NUMBER = re.compile(r"^\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)\s*(.*?)\s*$")

#: The longest value with a unit read (characters): a unit is a few symbols, and pint's
#: work grows with the text it parses.
MAX_TEXT = 100
#: The largest power a unit may raise to (``m^4`` of an area moment is the most physics
#: needs; pint evaluates ``9**9**9`` as an integer while parsing, which never ends).
MAX_EXPONENT = 12
#: An exponent operator and what follows it (a signed plain number, else anything).
_POWER = re.compile(r"(\*\*|\^)\s*([+-]?\s*(?:\d+(?:\.\d*)?|\.\d+))?")


def _check_unit_text(where: str, text: str) -> None:
    """Refuse, before pint evaluates it, a unit whose parsing could take unbounded work:
    an exponent that is not a plain number of at most :data:`MAX_EXPONENT`, or one
    raised again (an exponent tower such as ``m**9**9**9``)."""
    for m in _POWER.finditer(text):
        power = m.group(2)
        rest = text[m.end() :].lstrip()
        if power is None or rest.startswith(("**", "^")) or rest[:1].isdigit():
            raise ParameterError(
                f"{where}: the unit {text!r} raises to a power that is not a plain number "
                f"(write a power as m^2 or s^-1, at most {MAX_EXPONENT})"
            )
        if abs(float(power.replace(" ", ""))) > MAX_EXPONENT:
            raise ParameterError(
                f"{where}: the unit {text!r} raises to the power {power.strip()}, more than "
                f"{MAX_EXPONENT} (no physical unit needs it)"
            )


@functools.cache
def registry():
    """The one pint unit registry (imported and built on first use)."""
    import pint

    return pint.UnitRegistry()


def is_quantity(value: Any) -> bool:
    """Whether ``value`` may carry a unit: a string, or a pint ``Quantity``."""
    if isinstance(value, str):
        return True
    return type(value).__module__.split(".")[0] == "pint" and hasattr(value, "magnitude")


def _dims_text(unit) -> str:
    """A unit's dimensionality in words: ``"[mass]"``, ``"dimensionless"``."""
    d = unit.dimensionality
    return str(d) if d else "dimensionless"


def to_unit(component: str, key: str, value: Any, target: str) -> float:
    """``value`` (a string or a pint Quantity) as a float in unit ``target``.

    A string must carry a unit: ``"3"`` is refused (a quoted number is a slip).

    Raises
    ------
    ParameterError
        Naming ``component`` and ``key``: a string that is no number with a unit, a unit
        pint does not know, or one of another dimension than ``target``.
    """
    if isinstance(value, str) and len(value) > MAX_TEXT:
        raise ParameterError(
            f"{component}: {key} = {value[:40]!r}...: a value with a unit must be at most "
            f"{MAX_TEXT} characters, got {len(value)}"
        )
    where = f"{component}: {key} = {value!r}"
    if isinstance(value, str):
        m = _NUMBER.match(value)
        if m is None or not m.group(2):
            # a quoted bare number is a slip, not a unit: say what a string must hold
            raise ParameterError(
                f"{component}: {key} must be a real number, got str {value!r} (a string "
                f'is a number with a unit, such as "3 mm" or "4e8 N/m")'
            )
        magnitude, text = float(m.group(1)), m.group(2)
        _check_unit_text(where, text)
        ureg = registry()
        try:
            unit = ureg.parse_units(text)
        except Exception as err:  # pint raises several types (undefined, syntax)
            raise ParameterError(f"{where}: cannot read the unit {text!r} ({err})") from None
    else:  # a pint Quantity, of any registry: converted by its own
        if getattr(value, "unitless", False):
            return float(value.magnitude)
        try:
            out = value.to(target or "dimensionless").magnitude
        except Exception:  # pint's DimensionalityError
            raise ParameterError(
                f"{where}: a quantity of {_dims_text(value)}, but {key} is in "
                f"{target or 'no unit (dimensionless)'}"
            ) from None
        try:
            return float(out)
        except (TypeError, ValueError):
            raise ParameterError(f"{where}: expected a scalar quantity") from None
    want = ureg.parse_units(target) if target else ureg.dimensionless
    try:
        scale = ureg.Quantity(1.0, unit).to(want).magnitude
    except Exception:  # pint's DimensionalityError
        raise ParameterError(
            f"{where}: a unit of {_dims_text(unit)}, but {key} is in "
            f"{target or 'no unit (dimensionless)'} ({_dims_text(want)})"
        ) from None
    try:
        out = magnitude if scale == 1 else magnitude * float(scale)
    except OverflowError:  # a factor beyond a float (an integer power of a number)
        out = math.inf
    if not math.isfinite(out) or (out == 0 and magnitude != 0):
        raise ParameterError(
            f"{where}: out of range in {target or 'no unit'} (the unit's factor "
            "overflows or underflows a float)"
        )
    return out


def convert(component: str, key: str, value: Any, dim: str, units: str | None) -> Any:
    """A field's value in the train's system: ``value`` converted when it carries a
    unit (a string or a Quantity), else unchanged (a bare number is in the system).

    Parameters
    ----------
    component, key : str
        For messages: ``"gear 'p'"``, ``"mass"``.
    value
        The value as given.
    dim : str
        The field's dimension (:data:`geartrain.quantities.units.DIMENSIONS`).
    units : str or None
        The train's system; ``None``: none known (a value with a unit is then an error,
        unless the field is dimensionless).

    Returns
    -------
    float or the value unchanged
    """
    if not is_quantity(value):
        return value
    if units is None and DIMENSIONS.get(dim, "x"):
        raise ParameterError(
            f"{component}: {key} = {value!r}: a value with a unit needs the train's unit "
            "system (set it through the train: add_*, set, a train file)"
        )
    if dim == "frequency":
        _refuse_angular(component, key, value)
    return to_unit(component, key, value, unit_of(dim, units or DEFAULT_SYSTEM))


def _refuse_angular(component: str, key: str, value) -> None:
    """Refuse an angular speed for a frequency: pint counts radians as no unit, so
    ``"6000 rpm"`` would read as 628 Hz, not 100 Hz (a cycle is 2 pi radians)."""
    try:
        q = value if hasattr(value, "units") else registry().Quantity(str(value))
        root = str(q.to_root_units().units)
    except Exception:  # unparsable: to_unit names it
        return
    if "radian" in root:
        raise ParameterError(
            f"{component}: {key} = {value!r} is an angular speed; give a frequency in Hz "
            "(cycles per second: 6000 rpm is '100 Hz')"
        )


@functools.cache
def factor(dim: str, units: str) -> float:
    """How many SI units one unit of ``dim`` in system ``units`` is (``factor("length",
    "in-lbf-s") == 0.0254``); exactly 1.0 where the two units are the same.

    A dimension of ``[length]^x [mass]^y [time]^z`` is ``F^y L^(x - y)`` in a preset's
    force and length units (``m = F s^2 / L``; the presets share the second), so its
    factor is built from their exact SI values (:data:`SI_VALUES`); pint gives the
    exponents."""
    here, si = unit_of(dim, units), unit_of(dim, DEFAULT_SYSTEM)
    if here == si:
        return 1.0
    d = registry().parse_units(si).dimensionality
    x, y = d.get("[length]", 0), d.get("[mass]", 0)
    length, force, _ = UNIT_SYSTEMS[system_of(units)]
    out = 1.0
    for value, power in ((SI_VALUES[force], y), (SI_VALUES[length], x - y)):
        if power > 0:
            out *= value**power
        elif power < 0:  # a division rounds once, a negative power twice
            out /= value**-power
    return out


def to_si(x: float, dim: str, units: str) -> float:
    """A bare number ``x`` of system ``units`` in SI."""
    f = factor(dim, system_of(units))
    return x if f == 1.0 else x * f


def from_si(x: float, dim: str, units: str) -> float:
    """An SI number ``x`` in system ``units``."""
    f = factor(dim, system_of(units))
    return x if f == 1.0 else x / f


def fields_si(fields, values: Mapping, units: str) -> dict:
    """``values`` (``{field name: value}``, numbers of system ``units``) with those of
    the ``fields`` (:class:`~geartrain.components.base.Field`: their ``dim``; integer
    fields are counts) in SI; other entries kept."""
    out = dict(values)
    for f in fields:
        x = out.get(f.name)
        if isinstance(x, (int, float)) and not isinstance(x, bool) and not f.integer:
            out[f.name] = to_si(x, f.dim, units)
    return out


def rescale(dim: str, units: str, to: str) -> float:
    """The factor from system ``units`` to system ``to`` for dimension ``dim``: a value
    of ``dim`` in ``units`` times it is the value in ``to`` (outputs, ``--units``)."""
    a, b = factor(dim, system_of(units)), factor(dim, system_of(to))
    return 1.0 if a == b else a / b


def check_system(what: str, units: Any) -> str:
    """``units`` as a system name for output (``--units``), or an error naming ``what``."""
    if not isinstance(units, str) or units not in UNIT_SYSTEMS:
        raise ParameterError(
            f"{what} = {units!r} is not a unit system; known systems are {', '.join(UNIT_SYSTEMS)}"
        )
    return units


def _datum_to_si(component: str, key: str, value: Any, dim: Any, units: str) -> Any:
    """One design datum in SI: its dimension ``dim`` is a string, a 1-tuple (a list of
    data of that dimension), a mapping (a table of data: a material ``{E, nu,
    density}``) or absent (a name, a flag: kept)."""
    if dim is None or isinstance(value, bool):
        return value
    if isinstance(dim, Mapping):
        if isinstance(value, list):  # a list of such tables (rolling bearings side by side)
            return [
                _datum_to_si(component, f"{key}[{i}]", x, dim, units) for i, x in enumerate(value)
            ]
        if not isinstance(value, Mapping):  # a name ("steel"): the table's owner checks
            return value
        return {
            k: _datum_to_si(component, f"{key}.{k}", x, dim.get(k), units) for k, x in value.items()
        }
    if isinstance(dim, tuple):  # a list of data of one dimension (a position [x, y])
        if not isinstance(value, (list, tuple)):
            return value  # not a list: the datum's own check names it
        return [
            _datum_to_si(component, f"{key}[{i}]", x, _entry(dim, i, value), units)
            for i, x in enumerate(value)
        ]
    if is_quantity(value):
        if isinstance(value, str) and not _NUMBER.match(value):
            return value  # a token, or a slip its own check names
        return to_unit(component, key, value, unit_of(dim, DEFAULT_SYSTEM))
    if isinstance(value, (int, float)) and _finite(value):
        return to_si(value, dim, units)
    return value  # not a number: the datum's own check names it


def _entry(dim: tuple, i: int, value) -> Any:
    """The dimension of entry ``i`` of a list datum: a 1-tuple gives every entry's, a
    longer one each entry's own (a matrix: a tuple of row tuples); a list of another
    length than the tuple's is kept (its owner's check names it)."""
    if len(dim) == 1:
        return dim[0]
    return dim[i] if len(dim) == len(value) else None


def _finite(x: int | float) -> bool:
    """Whether a number is a finite double (an int beyond the float range is not)."""
    try:
        return math.isfinite(x)
    except OverflowError:
        return False


def design_to_si(component: str, data: Mapping, dims: Mapping, units: str) -> dict:
    """Design data in SI: values with units converted, bare numbers read in system
    ``units``; data without a dimension in ``dims`` (names, flags) kept as given.

    Raises
    ------
    ParameterError
        Naming the component and the key of a bad unit.
    """
    return {k: _datum_to_si(component, k, x, dims.get(k), units) for k, x in data.items()}


def _datum_from_si(value: Any, dim: Any, units: str) -> Any:
    if dim is None or isinstance(value, bool):
        return value
    if isinstance(dim, Mapping):
        if isinstance(value, list):
            return [_datum_from_si(x, dim, units) for x in value]
        if not isinstance(value, Mapping):
            return value
        return {k: _datum_from_si(x, dim.get(k), units) for k, x in value.items()}
    if isinstance(dim, tuple):
        if not isinstance(value, (list, tuple)):
            return value
        return [_datum_from_si(x, _entry(dim, i, value), units) for i, x in enumerate(value)]
    if not isinstance(value, (int, float)) or factor(dim, system_of(units)) == 1.0:
        return value
    f = factor(dim, system_of(units))
    bare = value / f
    if bare * f == value:  # reads back exactly as a bare number of the system
        return bare
    return f"{value!r} {unit_of(dim, DEFAULT_SYSTEM)}"


def design_from_si(data: Mapping, dims: Mapping, units: str) -> dict:
    """Design data stored in SI as a train file of system ``units`` writes them: bare
    numbers of the system where they read back exactly, else SI strings (``"0.003 m"``),
    so that loading the file gives the same SI values."""
    return {k: _datum_from_si(x, dims.get(k), units) for k, x in data.items()}
