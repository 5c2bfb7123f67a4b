"""Progress of long runs, one line per stage on stderr.

A long analysis (a Floquet sweep, a simulation) calls :func:`stage` at each stage it
starts; the line is printed when progress is on: on the command line (which turns it
on, :func:`enable`), or with ``GEARTRAIN_PROGRESS=1`` in the environment. Library
calls print nothing unless asked: a script's stderr is its own.
"""

from __future__ import annotations

import os
import sys
import time

#: Work (in the caller's units, roughly floating-point operations) below which a stage
#: is too short to report.
QUIET_BELOW = 2e8

_enabled: bool | None = None
_start = time.monotonic()


def enable(on: bool = True) -> None:
    """Turn progress lines on (the command line does) or off.

    Parameters
    ----------
    on : bool

    Returns
    -------
    None
    """
    global _enabled, _start
    _enabled = bool(on)
    _start = time.monotonic()


def enabled() -> bool:
    """Whether progress lines are printed."""
    if _enabled is not None:
        return _enabled
    return os.environ.get("GEARTRAIN_PROGRESS", "") not in ("", "0")


def stage(analysis: str, text: str, work: float = float("inf")) -> None:
    """Print ``geartrain: <analysis>: <text>`` on stderr if progress is on and the
    stage's ``work`` is large enough to be worth a line.

    Parameters
    ----------
    analysis : str
        The analysis, for the line (``"stability"``).
    text : str
        What starts (``"Magnus pass 2: 8192 steps per period at 300 speeds"``).
    work : float
        The stage's work estimate (:data:`QUIET_BELOW`).

    Returns
    -------
    None
    """
    if work < QUIET_BELOW or not enabled():
        return
    elapsed = time.monotonic() - _start
    try:
        print(f"geartrain: {analysis}: {text} ({elapsed:.1f} s)", file=sys.stderr, flush=True)
    except (OSError, ValueError):  # a closed stderr: progress is never worth a failure
        pass
