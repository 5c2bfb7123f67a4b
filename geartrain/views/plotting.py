"""Spectra on log axes (matplotlib, the ``plot`` extra; imported only when used)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from geartrain.analysis.results import drawer
from geartrain.errors import GearTrainError, ParameterError
from geartrain.quantities.files import check_target, replace_atomic
from geartrain.quantities.units import unit_of

#: Length and force unit names of the unit systems trains declare.
QUANTITY = {
    "force": ("force", "force"),
    "bearing_force": ("dynamic bearing force", "force"),
    "bearing_force_sum": ("summed dynamic bearing force", "force"),
    "mesh_force": ("dynamic mesh force", "force"),
    "dte": ("dynamic transmission error", "length"),
}


#: Line styles and markers of overlaid series, so that curves which coincide (a study
#: case that changes nothing at some output) still show every legend entry.
LINESTYLES = ("-", "--", "-.", ":")
MARKERS = ("", "o", "s", "^", "v", "D", "x", "+")

#: About this many markers along each series.
MARKS_PER_SERIES = 12


def series_style(index: int, count: int = 1, points: int = 0) -> dict:
    """Matplotlib line properties of series ``index`` of ``count`` overlaid on one axes.

    Each series gets its own (line style, marker) pair, distinct for the first
    ``len(LINESTYLES) * len(MARKERS)`` series whatever their colours: where two curves
    coincide, the dashes of the upper one and the markers of both stay visible. The
    markers are hollow and staggered along the curve from one series to the next, so
    coinciding curves do not put their markers on the same points. Colours are left
    to the axes' colour cycle.

    Parameters
    ----------
    index : int
        The series' position, from 0.
    count : int
        How many series share the axes (spreads the marker offsets).
    points : int
        Number of points of the series; 0 if unknown (markers on every point).

    Returns
    -------
    dict
        Keyword arguments for :meth:`matplotlib.axes.Axes.plot` and ``loglog``.
    """
    n_ls, n_mk = len(LINESTYLES), len(MARKERS)
    # (index % 4, (index + index // 8) % 8) runs through all 32 pairs before repeating
    marker = MARKERS[(index + index // n_mk) % n_mk]
    style = {"linestyle": LINESTYLES[index % n_ls], "marker": marker}
    if marker:
        step = max(1, points // MARKS_PER_SERIES) if points else 1
        offset = (index * step) // max(count, 1) % step
        style.update(markevery=(offset, step), markersize=5, markerfacecolor="none")
    return style


def _pyplot():
    try:
        # the backend is the user's choice (a notebook's, a GUI's); matplotlib itself
        # falls back to Agg without a display, and the CLI asks for Agg explicitly
        import matplotlib.pyplot as plt
    except ImportError as err:  # pragma: no cover - depends on the environment
        raise ImportError("plotting needs matplotlib: pip install 'geartrain[plot]'") from err
    return plt


def figure_axes(ax, path, overwrite: bool, figsize=(8, 6)):
    """``(pyplot, ax)`` for a figure about to be drawn: a target ``path`` that exists is
    refused first (before any drawing, unless ``overwrite``), and new axes are made
    when ``ax`` is None.

    Parameters
    ----------
    ax : matplotlib Axes or None
    path : str or Path or None
    overwrite : bool
    figsize : (float, float)

    Returns
    -------
    (module, matplotlib Axes)
    """
    if path is not None:
        check_target(path, overwrite=overwrite)
    plt = _pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=figsize, layout="constrained")
    return plt, ax


#: Points between an axes and its title: room for a tick label at the top of the y axis
#: (half its height stands above the axes), which matplotlib's 6 points do not leave.
TITLE_PAD = 9.0


def set_title(ax, text: str, **options):
    """Title ``ax`` with ``text``, wrapped at draw time to the figure's width (a title
    longer than its figure is never clipped, even after the figure is resized) and
    standing clear of the tick labels.

    Parameters
    ----------
    ax : matplotlib Axes
    text : str
    **options
        Passed to :meth:`matplotlib.axes.Axes.set_title` (``fontsize`` ...).

    Returns
    -------
    matplotlib.text.Text
    """
    options.setdefault("pad", TITLE_PAD)
    return ax.set_title(text, wrap=True, **options)


def axis_label(quantity: str, units: str = "") -> str:
    """``"dynamic mesh force (lbf)"`` from a quantity key and a unit system (a train's
    ``units``; ``""`` is SI)."""
    name, dim = QUANTITY[quantity]
    return f"{name} ({unit_of(dim, units)})"


@drawer("spectra")
def plot_spectra(
    curves: Mapping[str, tuple[np.ndarray, np.ndarray]],
    *,
    ylabel: str,
    title: str = "",
    ax=None,
    path: str | Path | None = None,
    markers: Mapping[str, np.ndarray] | None = None,
    overwrite: bool = False,
):
    """Overlay magnitude spectra on log-log axes, one legend entry per curve.

    Each curve has its own line style and marker (:func:`series_style`), so a curve
    that coincides with another stays visible, and so does its legend entry.

    Parameters
    ----------
    curves : mapping
        ``{label: (frequency_hz, magnitude)}``.
    markers : mapping, optional
        ``{label: frequencies}`` drawn as thin vertical lines (e.g. natural frequencies).
    path : path, optional
        Write the figure there (PNG by suffix) and close it (see :func:`save_figure`).
    overwrite : bool
        Replace an existing file at ``path``.

    Returns
    -------
    matplotlib.axes.Axes
    """
    if ax is not None and not callable(getattr(ax, "loglog", None)):
        raise ParameterError(f"plot: ax must be a matplotlib Axes, got {ax!r}")
    plt = _pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 4.5), layout="constrained")
    for i, (label, (f, y)) in enumerate(curves.items()):
        style = series_style(i, len(curves), len(np.atleast_1d(f)))
        ax.loglog(f, np.abs(y), label=label, lw=1.2, **style)
    for label, freqs in (markers or {}).items():
        for i, fr in enumerate(np.asarray(freqs)):
            ax.axvline(fr, color="0.6", lw=0.5, ls=":", label=label if i == 0 else None)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel(ylabel)
    if title:
        set_title(ax, title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    if path is not None:
        save_figure(ax.figure, path, dpi=120, overwrite=overwrite)
    return ax


def save_figure(fig, path, *, dpi: int = 120, overwrite: bool = False) -> None:
    """Write ``fig`` to ``path`` atomically and close it: refused, before drawing, if
    the file exists (unless ``overwrite``), its folder does not, or matplotlib has no
    writer for its suffix.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str or Path
    dpi : int
    overwrite : bool

    Returns
    -------
    None
    """
    from pathlib import Path

    plt = _pyplot()
    path = Path(path)
    try:
        check_target(path, overwrite=overwrite)
        fmt = path.suffix.lstrip(".").lower()
        if fmt not in fig.canvas.get_supported_filetypes():
            known = ", ".join(sorted(fig.canvas.get_supported_filetypes()))
            raise GearTrainError(f"{path}: no figure format {fmt!r} (known: {known})")
        replace_atomic(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format=fmt), overwrite=overwrite)
    finally:
        plt.close(fig)


#: The moves :func:`declutter` tries: up, down, right, left.
AROUND = ((0, 1), (0, -1), (1, 0), (-1, 0))


def declutter(ax, texts, step: float = 7.0, tries: int = 16, directions=AROUND) -> None:
    """Move the annotations ``texts`` (offset in points from their anchor) apart until
    no two overlap, nor any of them the axes' title and tick labels: each in turn keeps
    its place if free, else takes the nearest free offset among steps of ``step``
    points in ``directions``. Their anchors
    (``xy``) do not move, and they are left out of the constrained layout, so that the
    figure keeps the axes' size it had when they were placed.

    Parameters
    ----------
    ax : matplotlib Axes
    texts : list of matplotlib.text.Annotation
        Placed with ``textcoords="offset points"``, in order of priority.
    step : float
        Points per move.
    tries : int
        Moves tried in each direction before a label is left where it overlaps least.
    directions : sequence of (int, int)
        The moves tried, nearest first: :data:`AROUND` (up, down, right, left);
        ``((0, 1), (0, -1))`` for a column of labels (a diagram's mode numbers),
        ``((0, -1),)`` for labels hung from the top.

    Returns
    -------
    None
    """
    fig = ax.figure
    for t in texts:
        t.set_in_layout(False)
    fig.canvas.draw()  # settle the layout (and the axes' scale) first
    renderer = fig.canvas.get_renderer()
    placed = [a.get_window_extent(renderer).padded(1.0) for a in _fixed_texts(ax)]
    moves = [(0.0, 0.0)]
    for k in range(1, tries + 1):
        moves += [(k * step * dx, k * step * dy) for dx, dy in directions]
    for t in texts:
        x0, y0 = t.xyann
        best, fewest = (x0, y0), None
        for dx, dy in moves:
            t.xyann = (x0 + dx, y0 + dy)
            box = t.get_window_extent(renderer).padded(1.0)
            hits = sum(box.overlaps(p) for p in placed)
            if fewest is None or hits < fewest:
                best, fewest = t.xyann, hits
            if hits == 0:
                break
        t.xyann = best
        placed.append(t.get_window_extent(renderer).padded(1.0))


def _fixed_texts(ax) -> list:
    """The texts of ``ax`` that :func:`declutter` does not move: its titles and the
    tick labels it draws (those of ticks within the view)."""
    out = [t for t in (ax.title, ax._left_title, ax._right_title) if t.get_text().strip()]
    if not ax.axison:
        return out
    for axis, (lo, hi) in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        lo, hi = min(lo, hi), max(lo, hi)
        if not axis.get_visible():
            continue
        for tick in axis.get_major_ticks():
            loc = tick.get_loc()
            if loc is not None and lo <= loc <= hi:
                out += [t for t in (tick.label1, tick.label2) if t.get_visible() and t.get_text()]
    return out
