"""Figures of the contact analysis: a :class:`~geartrain.analysis.contact.TEResult`
(STE, loaded stiffness and load sharing over the cycle) and a
:class:`~geartrain.analysis.contact.HarrisMap` (peak-to-peak STE and harmonics
against load)."""

from __future__ import annotations

import numpy as np

from geartrain.analysis.contact import ContactStudy, HarrisMap, TEResult
from geartrain.analysis.results import drawer
from geartrain.views.plotting import figure_axes, save_figure, set_title


@drawer("transmission_error")
def plot_transmission_error(result: TEResult, *, ax=None, path=None, overwrite: bool = False):
    """The loaded STE (um, left axis) and the load share of each tooth pair (right
    axis) over the mesh cycle.

    Parameters
    ----------
    result : TEResult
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
    result = result.to_units("SI")  # drawn in um and N m whatever the train's units
    x = result.position
    ax.plot(x, result.ste * 1e6, color="k", lw=1.5, label="loaded STE")
    ax.set_xlabel("mesh cycle position (cycles)")
    ax.set_ylabel("loaded STE (um)")
    share = ax.twinx()
    for j in range(result.load_share.shape[1]):
        if np.any(result.load_share[:, j] > 0):
            share.plot(x, result.load_share[:, j], lw=0.8, alpha=0.7)
    share.set_ylabel("load share per tooth pair")
    share.set_ylim(0, 1.05)
    set_title(
        ax,
        f"mesh {result.mesh}: {result.torque:g} N m, ptp STE "
        f"{result.peak_to_peak * 1e6:.3g} um ({result.tooth_model})",
    )
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax


@drawer("harris_map")
def plot_harris_map(result: HarrisMap, *, ax=None, path=None, overwrite: bool = False):
    """Peak-to-peak STE and mesh orders 1-3 (um) against the torque.

    Parameters
    ----------
    result : HarrisMap
    ax : matplotlib Axes, optional
    path : str or Path, optional
        Write the figure there (refused if it exists unless ``overwrite``).
    overwrite : bool

    Returns
    -------
    matplotlib Axes
    """
    plt, ax = figure_axes(ax, path, overwrite)
    result = result.to_units("SI")
    ax.plot(result.torque, result.peak_to_peak * 1e6, "k-", lw=1.5, label="peak to peak")
    for h in range(3):
        ax.plot(result.torque, result.harmonics[:, h] * 1e6, lw=1, label=f"order {h + 1}")
    ax.set_xlabel("torque on the driver (N m)")
    ax.set_ylabel("STE (um)")
    ax.legend()
    set_title(ax, f"Harris map of mesh {result.mesh} ({result.tooth_model})")
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax


@drawer("contact_study")
def plot_contact_study(result: ContactStudy, *, ax=None, path=None, overwrite: bool = False):
    """Peak-to-peak STE and mesh order 1 (um) of every flank variant.

    Parameters
    ----------
    result : ContactStudy
    ax : matplotlib Axes, optional
    path : str or Path, optional
        Write the figure there (refused if it exists unless ``overwrite``).
    overwrite : bool

    Returns
    -------
    matplotlib Axes
    """
    plt, ax = figure_axes(ax, path, overwrite)
    result = result.to_units("SI")
    x = np.arange(len(result.variants))
    ax.bar(x - 0.2, result.peak_to_peak * 1e6, 0.4, label="peak to peak")
    ax.bar(x + 0.2, result.harmonics[:, 0] * 1e6, 0.4, label="order 1")
    ax.set_xticks(x)
    ax.set_xticklabels([f"#{i}" for i in x])
    ax.set_xlabel("variant (ContactStudy.variants)")
    ax.set_ylabel("STE (um)")
    ax.legend()
    set_title(ax, f"flank variants of mesh {result.mesh} at {result.torque:g} N m")
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax
