"""What every result shares, and the drawers through which results plot.

Results live in the analysis layer and draw through functions that
:mod:`geartrain.views` registers here by name (:func:`drawer`), so that no analysis
imports a view: ``result.plot(...)`` calls :func:`draw`, which finds the view's function.
The package imports the views only when a result first draws: it gives :func:`draw` the
function that imports them (:func:`load_drawers_with`).
"""

from __future__ import annotations

from collections.abc import Callable

from geartrain.errors import GearTrainError

_DRAWERS: dict[str, Callable] = {}
#: imports the views (which register the drawers); set by ``geartrain/__init__``
_LOADERS: list[Callable[[], object]] = []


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


def load_drawers_with(loader: Callable[[], object]) -> None:
    """Have :func:`draw` call ``loader`` (which imports the views) the first time it
    finds no drawer of a name.

    Parameters
    ----------
    loader : callable
        Without arguments; imports the modules that register drawers.

    Returns
    -------
    None
    """
    _LOADERS.append(loader)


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
    while name not in _DRAWERS and _LOADERS:
        _LOADERS.pop()()
    try:
        fn = _DRAWERS[name]
    except KeyError:
        raise GearTrainError(
            f"no drawer {name!r}: plotting needs geartrain.views (import geartrain)"
        ) from None
    return fn(*args, **kwargs)
