"""The analyses a train calls on itself, provided by the layers above the model.

``train.modes()``, ``train.assemble()``, ``train.validate()``, ``train.speeds()`` and
the drive's derivation of design data need numerics that live above the model
(:mod:`geartrain.numeric`, :mod:`geartrain.analysis`). The model does not import them:
those layers :func:`provide` their functions here under a name when they are imported
(``import geartrain`` imports them all), and the train looks them up with :func:`use`.
This keeps imports pointing downward while the train keeps its shortcuts.
"""

from __future__ import annotations

from collections.abc import Callable

from geartrain.errors import GearTrainError

_SERVICES: dict[str, Callable] = {}


def provide(name: str, fn: Callable) -> Callable:
    """Make ``fn`` the service called ``name``.

    Parameters
    ----------
    name : str
        The service (``"modes"``, ``"assemble"`` ...).
    fn : callable
        Its implementation.

    Returns
    -------
    callable
        ``fn``, unchanged (so that this may decorate).
    """
    _SERVICES[name] = fn
    return fn


def use(name: str) -> Callable:
    """The service called ``name``.

    Parameters
    ----------
    name : str

    Returns
    -------
    callable

    Raises
    ------
    GearTrainError
        No layer has provided it (only ``geartrain.model`` was imported by path, without
        the package).
    """
    try:
        return _SERVICES[name]
    except KeyError:
        raise GearTrainError(
            f"the {name!r} analysis is not loaded: import geartrain first"
        ) from None
