"""Figures of tolerance and sensitivity studies: they read results, compute nothing."""

from __future__ import annotations

import numpy as np

from geartrain.analysis.results import drawer
from geartrain.views.plotting import figure_axes, save_figure, set_title


def _done(ax, path, overwrite: bool):
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax


@drawer("sensitivity")
def plot_sensitivity(result, *, output=0, ax=None, path=None, overwrite: bool = False):
    """First-order and total Sobol indices of one output, as bars with their intervals.

    Parameters
    ----------
    result : Sensitivity
    output : int or str
        Which output.
    ax : matplotlib.axes.Axes, optional
    path : str or Path, optional
        Also save it there (atomically).
    overwrite : bool

    Returns
    -------
    matplotlib.axes.Axes
    """
    i = result.outputs.index(output) if isinstance(output, str) else int(output)
    _, ax = figure_axes(ax, path, overwrite, figsize=(7, 4.5))
    x = np.arange(len(result.fields))
    for shift, name, values, ci in (
        (-0.2, "first order", result.first_order[i], result.first_order_ci[:, i]),
        (0.2, "total", result.total_order[i], result.total_order_ci[:, i]),
    ):
        err = np.abs(ci - values)
        ax.bar(x + shift, values, 0.4, yerr=err, capsize=3, label=name)
    ax.set_xticks(x, result.fields, rotation=30, ha="right")
    ax.set_ylabel("Sobol index")
    set_title(ax, f"{result.outputs[i]}: {result.n} base samples")
    ax.legend()
    return _done(ax, path, overwrite)


@drawer("tolerance")
def plot_tolerance(result, *, ax=None, path=None, overwrite: bool = False):
    """Each output's mean, one standard deviation and range over the samples, relative
    to its mean.

    Parameters
    ----------
    result : Tolerance
    ax : matplotlib.axes.Axes, optional
    path : str or Path, optional
    overwrite : bool

    Returns
    -------
    matplotlib.axes.Axes
    """
    _, ax = figure_axes(ax, path, overwrite, figsize=(7, 4.5))
    m = result.moments
    x = np.arange(len(result.outputs))
    scale = np.where(m.mean != 0, np.abs(m.mean), 1.0)
    ax.errorbar(x, np.ones_like(x, float), yerr=m.std / scale, fmt="o", capsize=4, label="+-1 std")
    ax.vlines(x, m.min / scale, m.max / scale, alpha=0.4, label="range")
    ax.set_xticks(x, result.outputs)
    ax.set_ylabel("value / mean")
    set_title(ax, f"{m.n} samples ({result.method})")
    ax.legend()
    return _done(ax, path, overwrite)
