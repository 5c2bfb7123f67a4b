"""The run-up figure of a :class:`~geartrain.analysis.runup.RunupResult`."""

from __future__ import annotations

import numpy as np

from geartrain.analysis.results import drawer
from geartrain.analysis.runup import RunupResult
from geartrain.quantities.units import unit_of
from geartrain.views.plotting import figure_axes, save_figure


@drawer("runup")
def plot_runup(result: RunupResult, *, ax=None, path=None, overwrite: bool = False):
    """A colour map of the run-up: every excitation (order, mesh line group) is a trace
    at its frequency against the input speed, coloured by its total mesh force
    ``sqrt(sum_m |F_m|^2)`` over the meshes (log scale).

    Parameters
    ----------
    result : RunupResult
    ax : matplotlib Axes, optional
    path : str or Path, optional
        Write the figure there (atomically; refused if it exists unless
        ``overwrite``), then close it.
    overwrite : bool

    Returns
    -------
    matplotlib Axes
    """

    plt, ax = figure_axes(ax, path, overwrite)
    from matplotlib.colors import LogNorm

    n = result.speeds_rpm
    traces = []
    for c in result.components:
        level = np.sqrt(sum(v**2 for v in c.mesh_force.values()))
        traces.append((c, level))
    positive = np.concatenate([lv[lv > 0] for _, lv in traces] or [np.zeros(0)])
    norm = None
    if positive.size:
        hi = float(positive.max())
        norm = LogNorm(vmin=max(float(positive.min()), hi * 1e-4), vmax=hi)
    sc = None
    for c, level in traces:
        keep = level > 0
        sc = ax.scatter(
            n[keep], c.frequency_hz[keep], c=level[keep], s=10, cmap="viridis", norm=norm
        )
    if sc is not None and norm is not None:
        force = unit_of("force", result.units)
        ax.figure.colorbar(sc, ax=ax, label=f"dynamic mesh force ({force})")
    ax.set_xlim(n[0], n[-1])
    ax.set_xlabel(f"speed of {result.input} (rpm)")
    ax.set_ylabel("excitation frequency (Hz)")
    shaft = sum(c.kind == "shaft" for c in result.components)
    more = f" + {shaft} shaft-order excitation{'s' if shaft > 1 else ''}" if shaft else ""
    ax.set_title(f"{result.train}: run-up, mesh orders {', '.join(map(str, result.orders))}{more}")
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax
