"""Figures of the results that have no figure module of their own: natural frequencies
(:class:`~geartrain.analysis.modes.Modes`, :class:`~geartrain.analysis.speed_modes.
SpeedModes`), the lines of a periodic state, a simulation's time series and a speed
sweep up and down. Each is the drawer its result's ``plot()`` calls.
"""

from __future__ import annotations

import numpy as np

from geartrain.analysis.results import drawer
from geartrain.views.plotting import declutter, figure_axes, save_figure, series_style, set_title


def _done(ax, path, overwrite: bool):
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax


@drawer("frequencies")
def plot_frequencies(result, *, ax=None, path=None, overwrite: bool = False):
    """The natural frequencies against mode number (log axis; rigid-body modes left
    out), labelled when the result knows its labels.

    Parameters
    ----------
    result : Modes or SpeedModes
    ax : matplotlib Axes, optional
    path : str or Path, optional
        Write the figure there (atomically; refused if it exists unless ``overwrite``),
        then close it.
    overwrite : bool

    Returns
    -------
    matplotlib Axes
    """
    _, ax = figure_axes(ax, path, overwrite, figsize=(7, 4.5))
    f = np.asarray(result.frequencies_hz)
    number = np.arange(1, len(f) + 1)
    keep = f > 0
    ax.semilogy(number[keep], f[keep], "o", ms=5)
    labels = getattr(result, "labels", None)
    placed = []
    if labels:
        # frequencies rise with the mode number: a label left of its point in the upper
        # half (above the lower modes), right of it in the lower half, stays in the figure
        middle = (number[0] + number[-1]) / 2
        for n, y, text in zip(number[keep], f[keep], np.asarray(labels, dtype=object)[keep]):
            left = n > middle
            placed.append(ax.annotate(
                text, (n, y), xytext=(-4 if left else 4, 0), textcoords="offset points",
                fontsize=6, va="center", ha="right" if left else "left",
            ))  # fmt: skip
    ax.set_xlabel("mode")
    ax.set_ylabel("natural frequency (Hz)")
    rpm = getattr(result, "rpm", None)
    speed = f", {result.input} at {rpm:g} rpm" if rpm is not None else ""
    set_title(ax, f"{result.train}: natural frequencies{speed}")
    ax.grid(True, which="both", alpha=0.3)
    # neighbouring modes of close frequencies: their labels moved apart, not piled up
    declutter(ax, placed, step=3.0, tries=40, directions=((0, -1), (0, 1)))
    return _done(ax, path, overwrite)


@drawer("lines")
def plot_lines(result, *, ax=None, path=None, overwrite: bool = False):
    """The lines of a periodic state: every mesh force's amplitude at each line
    frequency, as stems.

    Parameters
    ----------
    result : PeriodicResponse
    ax, path, overwrite
        As :func:`plot_frequencies`.

    Returns
    -------
    matplotlib Axes
    """
    _, ax = figure_axes(ax, path, overwrite, figsize=(8, 4.5))
    sp = result.spectrum
    meshes = sp.components("mesh_force")
    f = result.frequency_hz
    for i, m in enumerate(meshes):
        ax.vlines(f, 0, np.abs(sp.mesh_force(m)), color=f"C{i}", lw=1.5, label=m)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel(f"mesh force amplitude, {sp.unit('mesh_force')}" if meshes else "amplitude")
    set_title(ax, f"{result.train}: periodic state at {result.rpm:g} rpm of {result.input}")
    if meshes:
        ax.legend()
    ax.grid(True, alpha=0.3)
    return _done(ax, path, overwrite)


@drawer("time_series")
def plot_time_series(result, *, ax=None, path=None, overwrite: bool = False):
    """Every mesh force of a simulation over time.

    Parameters
    ----------
    result : Simulation
    ax, path, overwrite
        As :func:`plot_frequencies`.

    Returns
    -------
    matplotlib Axes
    """
    _, ax = figure_axes(ax, path, overwrite, figsize=(8, 4.5))
    meshes = [c for k, c, _ in result.outputs if k == "mesh_force"]
    for i, m in enumerate(meshes):
        style = series_style(i, len(meshes), len(result.t))
        ax.plot(result.t, result.mesh_force(m), lw=0.8, label=m, **style)
    ax.axvline(result.transient, color="0.6", lw=0.6, ls=":", label="transient ends")
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"mesh force ({result.units})")
    set_title(ax, f"{result.train}: {result.rpm:g} rpm of {result.input}")
    ax.legend()
    ax.grid(True, alpha=0.3)
    return _done(ax, path, overwrite)


@drawer("sweep")
def plot_sweep(result, *, mesh: str, what: str = "rms", ax=None, path=None, overwrite=False):
    """A speed sweep's dynamic mesh force (or contact loss) against speed, up and down.

    Parameters
    ----------
    result : SweepResult
    mesh : str
    what : {"rms", "peak", "loss"}
    ax, path, overwrite
        As :func:`plot_frequencies`.

    Returns
    -------
    matplotlib Axes
    """
    _, ax = figure_axes(ax, path, overwrite, figsize=(6, 4))
    ax.plot(result.speeds_rpm, result.up[mesh][what], "o-", ms=3, label="speed up")
    ax.plot(result.speeds_rpm, result.down[mesh][what], "s--", ms=3, label="speed down")
    ax.set_xlabel(f"speed of {result.input} (rpm)")
    ax.set_ylabel(f"{what} dynamic mesh force of {mesh}")
    ax.legend()
    return _done(ax, path, overwrite)
