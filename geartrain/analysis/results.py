"""What every result shares, and the drawers through which results plot.

Results live in the analysis layer and draw through functions that
:mod:`geartrain.views` registers here by name (:func:`drawer`), so that no analysis
imports a view: ``result.plot(...)`` calls :func:`draw`, which finds the view's function
(``geartrain.views`` is imported with the package, so its drawers are always there).
"""

from __future__ import annotations

from collections.abc import Callable

from geartrain.errors import GearTrainError

_DRAWERS: dict[str, Callable] = {}


def drawer(name: str) -> Callable[[Callable], Callable]:
    """Register the decorated function as the drawer called ``name``.

    Parameters
    ----------
    name : str
        What results call it by (``"spectra"``, ``"campbell"`` ...).

    Returns
    -------
    callable
        The decorator, which returns the function unchanged.
    """

    def register(fn: Callable) -> Callable:
        _DRAWERS[name] = fn
        return fn

    return register


def draw(name: str, *args, **kwargs):
    """Call the drawer ``name`` with the given arguments.

    Parameters
    ----------
    name : str
        A drawer registered with :func:`drawer`.
    *args, **kwargs
        Passed on.

    Returns
    -------
    matplotlib.axes.Axes
        What the drawer returns.
    """
    try:
        fn = _DRAWERS[name]
    except KeyError:
        raise GearTrainError(
            f"no drawer {name!r}: plotting needs geartrain.views (import geartrain)"
        ) from None
    return fn(*args, **kwargs)
