"""The run-up figure of a :class:`~geartrain.analysis.runup.RunupResult`."""

from __future__ import annotations

import numpy as np

from geartrain.analysis.results import drawer
from geartrain.analysis.runup import RunupResult
from geartrain.quantities.files import check_target
from geartrain.quantities.units import unit_of
from geartrain.views.plotting import (
    LINESTYLES,
    _pyplot,
    figure_axes,
    save_figure,
    series_style,
    set_title,
)


@drawer("runup")
def plot_runup(result: RunupResult, *, ax=None, path=None, overwrite: bool = False):
    """A colour map of the run-up: every excitation (order, mesh line group) is a trace
    at its frequency against the input speed, coloured by its total mesh force
    ``sqrt(sum_m |F_m|^2)`` over the meshes (log scale); in a figure of its own (no
    ``ax``), each mesh's force per order against speed below it.

    Parameters
    ----------
    result : RunupResult
    ax : matplotlib Axes, optional
        Drawn into (the map only); a new figure of the map and the curves otherwise.
    path : str or Path, optional
        Write the figure there (atomically; refused if it exists unless
        ``overwrite``), then close it.
    overwrite : bool

    Returns
    -------
    matplotlib Axes
    """

    curves = None
    if ax is None:  # a figure of its own: the map, and the per-order curves below it
        if path is not None:  # refused before any drawing
            check_target(path, overwrite=overwrite)
        plt = _pyplot()
        _, (ax, curves) = plt.subplots(2, 1, figsize=(8, 9), layout="constrained",
                                       height_ratios=(1.2, 1))  # fmt: skip
    else:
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
    set_title(ax, f"{result.train}: run-up, mesh orders {', '.join(map(str, result.orders))}{more}")
    if curves is not None:
        _per_order(result, curves)
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax


def _per_order(result: RunupResult, ax) -> None:
    """Each mesh's dynamic force per mesh order (and shaft-order component) against
    the input speed: a colour per mesh, dashes and markers per order."""
    n = result.speeds_rpm
    force = unit_of("force", result.units)
    meshes = list(result.mesh_force)
    i = 0
    count = sum(len(per) - 1 for per in result.mesh_force.values())
    for m_index, (mesh, per) in enumerate(result.mesh_force.items()):
        for k, (order, y) in enumerate((o, v) for o, v in per.items() if o != "total"):
            y = np.asarray(y)
            if not np.any(y > 0):
                continue
            style = series_style(i, count, len(n))
            style["linestyle"] = LINESTYLES[k % len(LINESTYLES)]
            name = f"order {order}" if isinstance(order, int) else str(order)
            ax.semilogy(n, np.where(y > 0, y, np.nan), color=f"C{m_index % 10}", lw=1.2,
                        label=f"{mesh}, {name}", **style)  # fmt: skip
            i += 1
    ax.set_xlim(n[0], n[-1])
    ax.set_xlabel(f"speed of {result.input} (rpm)")
    ax.set_ylabel(f"dynamic mesh force ({force})")
    set_title(ax, f"per order: colour mesh ({', '.join(meshes)}), dashes order", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    if i:
        ax.legend(fontsize=8, ncol=2)
