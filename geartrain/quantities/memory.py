"""Memory estimates, checked before solving: refuse up front, never fail half-way.

The limit is ``GEARTRAIN_MEMORY_LIMIT`` (bytes, or with a suffix: ``"4G"``, ``"500M"``)
if set, else the memory the operating system reports available (``MemAvailable`` of
``/proc/meminfo``; physical memory elsewhere).
"""

from __future__ import annotations

import os

from geartrain.errors import ParameterError, ResourceError

_SUFFIX = {"": 1, "K": 2**10, "M": 2**20, "G": 2**30, "T": 2**40}


def limit() -> int | None:
    """Bytes a request may use, or None if this platform does not say.

    Returns
    -------
    int or None
    """
    text = os.environ.get("GEARTRAIN_MEMORY_LIMIT", "").strip()
    if text:
        head, unit = text.rstrip("bB"), ""
        if head[-1:].upper() in _SUFFIX:
            head, unit = head[:-1], head[-1].upper()
        try:
            value = float(head) * _SUFFIX[unit]
        except ValueError:
            raise ParameterError(
                f"GEARTRAIN_MEMORY_LIMIT must be a number of bytes (e.g. 4G, 500M), got {text!r}"
            ) from None
        if not value > 0:
            raise ParameterError(f"GEARTRAIN_MEMORY_LIMIT must be positive, got {text!r}")
        return int(value)
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None


def gib(nbytes: float) -> str:
    """``nbytes`` for a message, in the binary units the limit is written in:
    ``"3.2 GiB"``."""
    return f"{nbytes / 2**30:.3g} GiB" if nbytes >= 2**27 else f"{nbytes / 2**20:.3g} MiB"


def require(nbytes: float, what: str, remedy: str) -> None:
    """Raise :class:`ResourceError` if ``what`` would need more than :func:`limit`.

    Parameters
    ----------
    nbytes : float
        The estimate, bytes.
    what : str
        What needs it, for the message.
    remedy : str
        How to ask for less.

    Returns
    -------
    None
    """
    available = limit()
    if available is not None and nbytes > available:
        raise ResourceError(
            f"{what} would take about {gib(nbytes)} of memory, more than the "
            f"{gib(available)} available (set GEARTRAIN_MEMORY_LIMIT to change the limit): "
            f"{remedy}"
        )
