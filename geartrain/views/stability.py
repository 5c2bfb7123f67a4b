"""Figures of parametric stability: :class:`~geartrain.analysis.stability.Stability`
and :class:`~geartrain.analysis.stability.StabilityChart`."""

from __future__ import annotations

import numpy as np

from geartrain.analysis.results import drawer
from geartrain.analysis.stability import Stability, StabilityChart
from geartrain.views.plotting import declutter, figure_axes, save_figure, set_title


@drawer("stability")
def plot_stability(result: Stability, *, ax=None, path=None, overwrite: bool = False):
    """The largest Floquet multiplier modulus against input speed, the unstable regions
    shaded and labelled by mode(s), type and harmonic (labels level near the top, moved
    apart where they would overlap), the first-order screen's regions as bars along
    the bottom.

    Parameters
    ----------
    result : Stability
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
    n = result.speeds_rpm
    ax.plot(n, result.max_multiplier, color="k", lw=1.2)
    ax.axhline(1.0, color="0.4", lw=0.8, ls="--")
    for r in result.screen:
        ax.axvspan(r.rpm_from, r.rpm_to, ymax=0.04, color="tab:blue", alpha=0.5, lw=0)
    labels = []
    for r in result.regions:
        ax.axvspan(r.rpm_from, r.rpm_to, color="tab:red", alpha=0.2, lw=0)
        # level, near the top (x in rpm, y in axes fraction), on a pale box over the
        # curve; moved down one below the other where two would overlap
        labels.append(ax.annotate(
            r.text(), ((r.rpm_from + r.rpm_to) / 2, 0.97), xycoords=ax.get_xaxis_transform(),
            xytext=(0, 0), textcoords="offset points", ha="center", va="top", fontsize=7,
            bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "tab:red", "alpha": 0.7},
        ))  # fmt: skip
    ax.set_xlim(n[0], n[-1])
    ax.set_xlabel(f"speed of {result.input} (rpm)")
    ax.set_ylabel("largest Floquet multiplier |mu|")
    damp = "element damping" if result.damping is None else f"zeta = {result.damping:g}"
    set_title(ax, f"{result.train}: parametric stability ({damp})")
    declutter(ax, labels, step=4.0, tries=120, directions=((0, -1),))
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax


@drawer("stability_chart")
def plot_stability_chart(result: StabilityChart, *, ax=None, path=None, overwrite: bool = False):
    """The chart as a colour map of the largest multiplier modulus over speed and the
    parameter (diverging about 1: red unstable), the boundary ``|mu| = 1`` drawn, and
    each unstable region labelled at its peak by mode(s) and type.

    Parameters
    ----------
    result : StabilityChart
    ax : matplotlib Axes, optional
    path : str or Path, optional
        Write the figure there (atomically; refused if it exists unless ``overwrite``).
    overwrite : bool

    Returns
    -------
    matplotlib Axes
    """

    plt, ax = figure_axes(ax, path, overwrite)
    from matplotlib.colors import TwoSlopeNorm

    top = np.log10(np.maximum(result.max_multiplier, 1e-300))
    lo, hi = float(top.min()), float(top.max())
    norm = TwoSlopeNorm(vcenter=0.0, vmin=min(lo, -1e-3), vmax=max(hi, 1e-3))
    mesh = ax.pcolormesh(
        result.speeds_rpm, result.values, top, cmap="RdBu_r", norm=norm, shading="nearest"
    )
    ax.figure.colorbar(mesh, ax=ax, label="log10 of the largest Floquet multiplier |mu|")
    if result.unstable.any() and not result.unstable.all():
        ax.contour(result.speeds_rpm, result.values, result.unstable.astype(float), [0.5],
                   colors="k", linewidths=0.8)  # fmt: skip
    for r in result.regions:
        modes = " + ".join(map(str, r["modes"]))
        ax.annotate(
            f"{modes} {r['type'][:4]}. j={r['harmonic']}",
            (r["peak_rpm"], r["peak_value"]),
            fontsize=7,
            ha="center",
        )
    ax.set_xlabel(f"speed of {result.input} (rpm)")
    ax.set_ylabel(result.parameter)
    set_title(ax, f"{result.train}: stability chart (labels: modes, type, harmonic j)")
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax
