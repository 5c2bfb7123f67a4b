"""The unit systems a train may declare (``units = "m-N-s"``).

Every number of a train must be in one consistent system; geartrain does not convert.
The declared name labels plots and reports, so a name it does not know is warned
about (its plots would say "force unit").
"""

from __future__ import annotations

#: Unit systems by name: (length, force, time) unit names.
UNIT_SYSTEMS = {
    "m-N-s": ("m", "N", "s"),
    "SI": ("m", "N", "s"),
    "mm-N-s": ("mm", "N", "s"),
    "in-lbf-s": ("in", "lbf", "s"),
}


def check_units(train_name: str, units: str) -> None:
    """Warn when ``units`` is neither empty nor a known system.

    Parameters
    ----------
    train_name : str
        For the message.
    units : str
        The declared system.

    Returns
    -------
    None
    """
    from ..errors import warn

    if units and units not in UNIT_SYSTEMS:
        warn(
            f"train {train_name!r}: unknown units {units!r}; known systems are "
            f"{', '.join(UNIT_SYSTEMS)} (geartrain converts nothing: every number must be "
            "in one consistent system; plots label the axes 'length unit', 'force unit')"
        )
