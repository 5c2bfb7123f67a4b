"""Input speeds: the one ``rpm`` argument of every analysis that takes speeds.

``rpm`` is one of

* a number: one speed;
* an explicit array of speeds (a list, a tuple or a 1-D array): those speeds, as given,
  in ascending order (``[1000, 2000, 3000]`` is three speeds);
* a :class:`Sweep` ``(start, stop, points)``: ``points`` evenly spaced speeds from
  ``start`` to ``stop``, both included.

:func:`check_rpm` is the one validator the analyses call, at their boundary, before any
numerics; it names the analysis and the field (``rpm``) in its errors. The command
line's ``--rpm START:STOP:POINTS`` is read into a :class:`Sweep`.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import numpy as np

from geartrain.errors import ParameterError
from geartrain.quantities.validation import check_number

#: The most speeds an analysis takes (a sweep's points, an array's length): finer than
#: any curve needs; what a sweep's memory estimate is then checked against.
MAX_SPEEDS = 1_000_000
#: The highest input speed, rpm, in magnitude: a hundred times the fastest gear drives
#: (some 100,000 rpm); far beyond, the turning frame's centripetal and gyroscopic terms
#: swamp the stiffness and the eigenproblems lose every digit (or overflow).
MAX_RPM = 1e7


def _shown(value) -> str:
    from geartrain.quantities.validation import shown

    return shown(value)


def _real(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_))


@dataclass(frozen=True)
class Sweep:
    """Evenly spaced input speeds: ``points`` of them from ``start`` to ``stop``, rpm,
    ends included.

    Parameters
    ----------
    start : float
        The first speed, rpm (finite).
    stop : float
        The last speed, rpm (finite, greater than ``start``).
    points : int
        How many speeds, a whole number >= 2.

    Raises
    ------
    ParameterError
        A field that is not a finite number, ``points`` not a whole number >= 2, or
        ``stop <= start``; the message names ``rpm`` and the field. Whether a speed may
        be 0 or negative is for the analysis to say (:func:`check_rpm`).

    Examples
    --------
    >>> import geartrain as gt
    >>> gt.Sweep(1000, 2000, 3).values
    array([1000., 1500., 2000.])
    """

    start: float
    stop: float
    points: int

    def __post_init__(self):
        for name in ("start", "stop"):
            v = getattr(self, name)
            if not _real(v):
                raise ParameterError(
                    f"Sweep: rpm {name} must be a number, got {type(v).__name__} {v!r}"
                )
            if not math.isfinite(float(v)):
                raise ParameterError(f"Sweep: rpm {name} must be finite, got {v!r}")
            object.__setattr__(self, name, float(v))
        n = self.points
        whole = isinstance(n, numbers.Integral) or (isinstance(n, float) and n.is_integer())
        if isinstance(n, (bool, np.bool_)) or not whole:
            raise ParameterError(f"Sweep: rpm points must be a whole number, got {n!r}")
        if int(n) < 2:
            raise ParameterError(f"Sweep: rpm points must be at least 2, got {int(n)}")
        if int(n) > MAX_SPEEDS:
            raise ParameterError(
                f"Sweep: rpm points must be at most {MAX_SPEEDS:,}, got {_shown(int(n))}"
            )
        object.__setattr__(self, "points", int(n))
        for name in ("start", "stop"):
            if abs(getattr(self, name)) > MAX_RPM:
                raise ParameterError(
                    f"Sweep: rpm {name} must be at most {MAX_RPM:g} rpm in magnitude (beyond "
                    f"any machine), got {getattr(self, name):g}"
                )
        if not self.stop > self.start:
            raise ParameterError(
                f"Sweep: rpm stop ({self.stop:g}) must be greater than rpm start ({self.start:g})"
            )

    @property
    def values(self) -> np.ndarray:
        """The speeds, rpm: ``numpy.linspace(start, stop, points)``."""
        return np.linspace(self.start, self.stop, self.points)


def _array_hint(s: np.ndarray) -> str:
    """For three speeds out of order that look like the old ``(start, stop, points)``
    spelling of a sweep: how to write the sweep now."""
    if len(s) == 3 and s[2] >= 2 and float(s[2]).is_integer() and s[1] > s[0]:
        return (
            f" (for {int(s[2])} speeds from {s[0]:g} to {s[1]:g} give "
            f"gt.Sweep({s[0]:g}, {s[1]:g}, {int(s[2])}))"
        )
    return ""


def check_rpm(
    where: str,
    rpm,
    *,
    minimum: float | None = 0.0,
    strict: bool = False,
    single: bool = False,
    why: str = "",
):
    """The input speeds ``rpm`` of an analysis, checked (module docstring).

    Parameters
    ----------
    where : str
        The analysis, for the messages (``"campbell"``).
    rpm : float, array_like or Sweep
        One speed, an explicit ascending array of speeds, or a :class:`Sweep`.
    minimum : float or None
        The lowest speed allowed; None for none (signed speeds).
    strict : bool
        ``minimum`` itself is not allowed (``rpm > minimum``).
    single : bool
        The analysis takes one speed: ``rpm`` must be a number.
    why : str
        Said after the bound when a speed is below it (``" (at rest nothing varies)"``).

    Returns
    -------
    float or ndarray
        With ``single``: the speed as a float; else the speeds as a 1-D float array
        (one element for a number).

    Raises
    ------
    ParameterError
        Naming ``where`` and ``rpm``: not a number, an array or a Sweep; a speed that is
        not finite or below ``minimum``; speeds not in ascending order; several speeds
        where one is taken.
    """
    if single:
        if isinstance(rpm, Sweep) or (
            not _real(rpm) and not isinstance(rpm, (str, bytes)) and np.ndim(rpm) > 0
        ):
            raise ParameterError(
                f"{where}: rpm must be one speed (a number); this analysis takes no "
                f"sweep, got {rpm!r:.80}"
            )

        n = check_number(where, "rpm", rpm, minimum=minimum, strict=strict)
        if abs(n) > MAX_RPM:
            raise ParameterError(
                f"{where}: rpm must be at most {MAX_RPM:g} in magnitude (beyond any "
                f"machine), got {n!r}"
            )
        return n
    shape = "a number, an ascending list of speeds or gt.Sweep(start, stop, points)"
    if isinstance(rpm, Sweep):
        s, low, what = rpm.values, rpm.start, "rpm start"
    else:
        if isinstance(rpm, (str, bytes, dict, set, frozenset)) or (
            isinstance(rpm, (list, tuple)) and any(isinstance(x, (bool, np.bool_)) for x in rpm)
        ):
            raise ParameterError(f"{where}: rpm must be {shape}, got {rpm!r:.80}")
        try:
            s = np.asarray(rpm)
        except (TypeError, ValueError):  # ragged nesting, say
            raise ParameterError(f"{where}: rpm must be {shape}, got {rpm!r:.80}") from None
        if s.dtype.kind not in "iuf" or s.ndim > 1:
            raise ParameterError(f"{where}: rpm must be {shape}, got {rpm!r:.80}")
        s = s.astype(float).reshape(-1)
        if s.size == 0:
            raise ParameterError(f"{where}: rpm is empty: give at least one speed")
        if s.size > MAX_SPEEDS:
            raise ParameterError(f"{where}: rpm holds {s.size:,} speeds, more than {MAX_SPEEDS:,}")
        if not np.all(np.isfinite(s)):
            raise ParameterError(f"{where}: rpm must be finite speeds, got {rpm!r:.80}")
        if np.max(np.abs(s)) > MAX_RPM:
            raise ParameterError(
                f"{where}: every rpm must be at most {MAX_RPM:g} in magnitude (beyond any "
                f"machine), got {np.max(np.abs(s)):g}"
            )
        if np.any(np.diff(s) <= 0):
            raise ParameterError(
                f"{where}: rpm must be speeds in ascending order, each once, got "
                f"{rpm!r:.80}{_array_hint(s)}"
            )
        low, what = s[0], "rpm" if s.size == 1 else "every rpm"
    if minimum is not None and (low <= minimum if strict else low < minimum):
        raise ParameterError(
            f"{where}: {what} must be {'>' if strict else '>='} {minimum:g}{why}, got {low:g}"
        )
    return s


__all__ = ["Sweep", "check_rpm"]
