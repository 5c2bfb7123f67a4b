"""The registry of the report's sections, and the context they read.

A section is a function ``fn(ctx) -> str | None`` registered with :func:`section`: it
returns the section's HTML body, or None where it does not apply (a Campbell diagram
without an input body, a stability map without a varying stiffness). Sections run in
their ``order``; each asks the :class:`Context` for the analyses it shows, which runs
each once and records the warnings it raised for the report's last section.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from geartrain.errors import GearTrainError
from geartrain.quantities.speeds import Sweep


@dataclass(frozen=True)
class Registered:
    """One section: its anchor ``name``, heading ``title``, position ``order`` and
    function."""

    name: str
    title: str
    order: float
    fn: Callable[[Context], str | None]


SECTIONS: dict[str, Registered] = {}


def section(name: str, title: str, order: float) -> Callable:
    """Register the decorated ``fn(ctx) -> str | None`` as the report section ``name``.

    Parameters
    ----------
    name : str
        Its anchor in the page (``"campbell"``); a second registration replaces the first.
    title : str
        Its heading.
    order : float
        Where it stands: model 10, modes 20, Campbell 30, FRF 40, run-up 50, stability
        60, warnings 1000 (an analysis added later picks a number between).

    Returns
    -------
    callable
        The decorator, which returns the function unchanged.
    """

    def register(fn):
        SECTIONS[name] = Registered(name, title, order, fn)
        return fn

    return register


def ordered() -> list[Registered]:
    """The registered sections in their order.

    Returns
    -------
    list of Registered
    """
    return sorted(SECTIONS.values(), key=lambda s: (s.order, s.name))


@dataclass
class Context:
    """What the sections read: the train, the speed range asked for, and each analysis
    run once on first request (:meth:`get`), with the warnings it raised.

    Attributes
    ----------
    train : GearTrain
        The (frozen) train.
    input : str or None
        The body driven, for the sections over speed; None: those sections are left out.
    rpm : Sweep or None
        The input speeds of those sections.
    frequencies : tuple
        ``(fmin, fmax, points)`` of the FRFs, Hz.
    damping : float
        The modal damping ratio of the FRFs.
    transfers : str, Path or None
        The transfer-function file of the sound levels; None: that section is left out.
    warnings : list of (str, str)
        ``(analysis, message)`` of every warning raised, in order, each once.
    skipped : list of (str, str)
        ``(section, reason)``: sections that did not apply, and why.
    """

    train: Any
    input: str | None = None
    rpm: Any = None
    frequencies: tuple = (10.0, 20000.0, 1000)
    damping: float = 0.01
    transfers: Any = None
    warnings: list = field(default_factory=list)
    skipped: list = field(default_factory=list)
    _cache: dict = field(default_factory=dict)
    _figures: int = 0

    def get(self, name: str, compute: Callable[[], Any]) -> Any:
        """The analysis ``name``, computed by ``compute()`` the first time; a
        :class:`~geartrain.errors.GearTrainError` it raises is kept and raised again.

        Parameters
        ----------
        name : str
        compute : callable

        Returns
        -------
        Any
        """
        if name not in self._cache:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                try:
                    self._cache[name] = compute()
                except GearTrainError as err:
                    self._cache[name] = err
            for w in caught:
                entry = (name, str(w.message))
                if entry not in self.warnings:
                    self.warnings.append(entry)
        value = self._cache[name]
        if isinstance(value, GearTrainError):
            raise value
        return value

    def speeds(self):
        """The input speeds :attr:`rpm` as an array, rpm.

        Returns
        -------
        ndarray
        """
        import numpy as np

        rpm = self.rpm
        return rpm.values if isinstance(rpm, Sweep) else np.atleast_1d(np.asarray(rpm, float))

    def skip(self, section_name: str, reason: str) -> None:
        """Record that ``section_name`` does not apply, and why.

        Parameters
        ----------
        section_name, reason : str

        Returns
        -------
        None
        """
        self.skipped.append((section_name, reason))

    def figure_id(self) -> str:
        """A new unique id for a figure's ``div``.

        Returns
        -------
        str
        """
        self._figures += 1
        return f"gt-figure-{self._figures}"
