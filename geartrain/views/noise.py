"""The whine waterfall of a :class:`~geartrain.analysis.noise.NoiseResult`."""

from __future__ import annotations

import numpy as np

from geartrain.analysis.noise import NoiseResult
from geartrain.analysis.results import drawer
from geartrain.errors import ParameterError
from geartrain.views.plotting import figure_axes, save_figure, set_title

#: The colour map spans this many dB below the loudest line.
RANGE_DB = 60.0


@drawer("noise")
def plot_noise(
    result: NoiseResult,
    *,
    ax=None,
    path=None,
    overwrite: bool = False,
    receiver: str | None = None,
    view: str = "both",
):
    """The whine waterfall at one receiver: the level of every order and the total
    against speed (``view="orders"``), and a colour map of every excitation's level at
    its frequency over speed (``view="map"``); both, one above the other, by default.

    Parameters
    ----------
    result : NoiseResult
    ax : matplotlib Axes, optional
        Drawn into (one view: ``"orders"`` unless ``view="map"``).
    path : str or Path, optional
        Write the figure there (atomically; refused if it exists unless ``overwrite``),
        then close it.
    overwrite : bool
    receiver : str, optional
        Default the first.
    view : {"both", "orders", "map"}

    Returns
    -------
    matplotlib Axes
        The per-order axes (the map's with ``view="map"``).
    """
    r = result.receivers[0] if receiver is None else receiver
    if r not in result.receivers:
        raise ParameterError(f"plot: no receiver {r!r} (receivers: {result.receivers})")
    if view not in ("both", "orders", "map"):
        raise ParameterError(f"plot: view must be 'both', 'orders' or 'map', got {view!r}")
    if ax is not None and view == "both":
        view = "orders"
    plt, first = figure_axes(ax, path, overwrite, figsize=(8, 8) if view == "both" else (8, 4.5))
    if view == "both":
        fig = first.figure
        fig.clear()
        top, bottom = fig.subplots(2, 1, sharex=True)
    else:
        top = bottom = first
    n = result.speeds_rpm
    q = "L_W" if result.kinds[r] == "power" else "L_p"
    unit = f"dB({result.weighting}) re {result.reference(r)}"
    levels = result.level_db[r]
    finite = np.concatenate([v[np.isfinite(v)] for v in levels.values()] or [np.zeros(1)])
    hi = float(finite.max()) if finite.size else 0.0
    if view in ("both", "orders"):
        for k, v in levels.items():
            style = dict(color="k", lw=2.0) if k == "total" else dict(lw=1.0)
            label = "total" if k == "total" else (f"order {k}" if isinstance(k, int) else k)
            top.plot(n, np.where(np.isfinite(v), v, np.nan), label=label, **style)
        top.set_ylim(hi - RANGE_DB, hi + 5)
        top.set_ylabel(f"{q}{result.weighting} ({unit})")
        top.grid(True, alpha=0.3)
        top.legend(fontsize="small", ncol=2)
        set_title(top, f"{result.train}: {q}{result.weighting} at {r!r} against speed")
    if view in ("both", "map"):
        from matplotlib.colors import Normalize

        norm = Normalize(vmin=hi - RANGE_DB, vmax=hi)
        sc = None
        for name, lv in result.sources[r].items():
            f = result.frequency_hz[name]
            keep = np.isfinite(lv) & (lv > hi - RANGE_DB)
            sc = bottom.scatter(n[keep], f[keep], c=lv[keep], s=10, cmap="magma", norm=norm)
        if sc is not None:
            bottom.figure.colorbar(sc, ax=bottom, label=f"{q}{result.weighting} ({unit})")
        bottom.set_ylabel("frequency (Hz)")
        set_title(bottom, f"excitations at {r!r}: level at their frequency")
    (bottom if view != "orders" else top).set_xlabel(f"speed of {result.input} (rpm)")
    top.set_xlim(n[0], n[-1])
    if path is not None:
        save_figure(top.figure, path, overwrite=overwrite)
    return top if view != "map" else bottom
