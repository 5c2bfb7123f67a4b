"""The unit systems a train may declare (``units = "in-lbf-s"``), and the unit of each
physical dimension in each of them.

A train runs in one *coherent* system: every field it stores is a number in its
declared system, so the equations of motion need no factors. A system is given by its
length, force and time units; mass and inertia follow (``F = m a``):

* ``SI`` and ``m-N-s``: m, N, s; mass kg; inertia kg m^2; torque N m;
* ``mm-N-s``: mm, N, s; mass t (the tonne, N s^2/mm); inertia t mm^2 (N s^2 mm);
  torque N mm;
* ``in-lbf-s``: in, lbf, s; mass lbf s^2/in (175.127 kg); inertia lbf s^2 in;
  torque lbf in.

Angles are degrees where a field says so (an LOA angle), radians in stiffnesses per
angle (``N m/rad``) and in rotations; frequencies are Hz in every system. A train that
declares no system is ``SI``. This module holds names only and imports nothing heavy;
parsing and converting values is :mod:`geartrain.quantities.values` (pint, imported
when a unit is met).
"""

from __future__ import annotations

from geartrain.errors import ParameterError

#: Unit systems by name: (length, force, time) unit names.
UNIT_SYSTEMS = {
    "m-N-s": ("m", "N", "s"),
    "SI": ("m", "N", "s"),
    "mm-N-s": ("mm", "N", "s"),
    "in-lbf-s": ("in", "lbf", "s"),
}

#: The SI value of each preset's length and force unit, exact by definition (the inch
#: of 1959; the pound-force, 0.45359237 kg x 9.80665 m/s^2). Conversions between
#: presets use these, not a float product pint would round once more.
SI_VALUES = {"m": 1.0, "mm": 1e-3, "in": 0.0254, "N": 1.0, "lbf": 4.4482216152605}

#: The system of a train that declares none (a new file, ``GearTrain()``).
DEFAULT_SYSTEM = "SI"

#: The coherent mass and inertia units of each system (``F = m a`` in its units).
MASS_UNITS = {
    "m-N-s": ("kg", "kg m^2"),
    "SI": ("kg", "kg m^2"),
    "mm-N-s": ("t", "t mm^2"),
    "in-lbf-s": ("lbf s^2/in", "lbf s^2 in"),
}

#: Each physical dimension a field, a design datum or an output may declare, as a
#: unit pattern over the system's units: ``{L}`` length, ``{F}`` force, ``{M}`` mass,
#: ``{J}`` inertia (pint reads the results: a space multiplies, ``^`` raises).
#: Dimensionless dimensions have the pattern ``""``.
DIMENSIONS = {
    "": "",
    "count": "",
    "mesh cycles": "",
    "length": "{L}",
    "force": "{F}",
    "time": "s",
    "mass": "{M}",
    "moment of inertia": "{J}",
    "torque": "{F} {L}",
    "angle": "rad",
    "angle (degrees)": "deg",
    "force/length": "{F}/{L}",
    "force*time/length": "{F} s/{L}",
    "torque/angle": "{F} {L}/rad",
    # a 3-D bearing's couplings of a translation and a tilt
    "force/angle": "{F}/rad",
    "force*time/angle": "{F} s/rad",
    "torque*time/angle": "{F} {L} s/rad",
    "pressure": "{F}/{L}^2",
    "density": "{M}/{L}^3",
    # a body's unbalance: mass times eccentricity ("5 g mm")
    "mass*length": "{M} {L}",
    # a frequency matched by a field (a beam's damping at_hz): Hz in every preset
    "frequency": "Hz",
}


def system_of(units: str) -> str:
    """The system a train's ``units`` declaration names (``""``: the default, SI)."""
    return units or DEFAULT_SYSTEM


def unit_of(dim: str, units: str) -> str:
    """The unit of dimension ``dim`` in system ``units``, as text pint reads
    (``unit_of("force/length", "in-lbf-s") == "lbf/in"``; ``""``: dimensionless).

    Raises
    ------
    KeyError
        For an unknown dimension or system (kinds and systems are checked where they
        are declared).
    """
    length, force, _ = UNIT_SYSTEMS[system_of(units)]
    mass, inertia = MASS_UNITS[system_of(units)]
    return DIMENSIONS[dim].format(L=length, F=force, M=mass, J=inertia)


def check_units(train_name: str, units: str) -> str:
    """``units`` if it names a known system (or is empty: SI), else an error.

    Parameters
    ----------
    train_name : str
        For the message.
    units : str
        The declared system.

    Returns
    -------
    str
        The system's name (``"SI"`` for an empty declaration).

    Raises
    ------
    ParameterError
        Naming the train's ``units`` key and the known systems.
    """

    if not isinstance(units, str) or (units and units not in UNIT_SYSTEMS):
        raise ParameterError(
            f"train {train_name!r}: units = {units!r} is not a known unit system; known "
            f"systems are {', '.join(UNIT_SYSTEMS)} (bare numbers are read in it, values "
            'with a unit such as "3 mm" are converted into it)'
        )
    return system_of(units)
