"""The interference (Campbell) diagram of a :class:`~geartrain.analysis.campbell.CampbellResult`."""

from __future__ import annotations

from geartrain.analysis.results import drawer
from geartrain.views.plotting import MARKERS, declutter, figure_axes, save_figure, set_title

#: Marker area (points^2) of a crossing with all of its mode's energy in the line.
MAX_MARKER = 220.0
#: and of one with none of it.
MIN_MARKER = 6.0

#: Line styles by mesh order (1x, 2x, 3x ...): every order of one mesh shares its
#: colour and differs in its dashes. Parametric and combination lines are thinner and
#: fainter, shaft lines grey.
ORDER_DASHES = ("-", "--", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (8, 2)))
#: A hunting order's line (q/L x mesh, not a whole order): dash-dot-dot, like none of
#: the whole orders' nor the parametric lines' dots.
HUNTING_DASH = (0, (6, 2, 1, 2, 1, 2))
WIDTH = {"shaft": 0.9, "mesh": 1.5, "parametric": 1.0, "combination": 0.7}
ALPHA = {"shaft": 1.0, "mesh": 1.0, "parametric": 0.6, "combination": 0.45}
#: Crossing shares shown in the marker-size key.
KEY_SHARES = (1.0, 0.5, 0.1)


def line_style(line, group: int, index: int, count: int, points: int, colours) -> dict:
    """Matplotlib properties of a Campbell line: colour by its mesh (or shaft) group,
    dashes by its order, and a hollow marker per group, staggered along the line from
    one line to the next, so that lines which coincide (two meshes of one frequency, a
    mesh line and a parametric one) both stay visible.

    Parameters
    ----------
    line : Line
    group : int
        Its mesh or shaft group's index (its colour and marker).
    index, count : int
        Its position among the diagram's lines, and their number (where its markers
        sit: no two lines put theirs on the same points).
    points : int
        The line's number of points.
    colours : sequence of colours
        The colour cycle.

    Returns
    -------
    dict
    """
    order = max(int(round(line.order)), 1) if line.kind in ("mesh", "shaft") else 0
    dash = ":" if line.kind in ("parametric", "combination") else ORDER_DASHES[
        (order - 1) % len(ORDER_DASHES)]  # fmt: skip
    if line.kind == "mesh" and abs(line.order - round(line.order)) > 1e-9:
        dash = HUNTING_DASH  # 1/25 rounds to the 1x line's dashes otherwise
    colour = "0.45" if line.kind == "shaft" else colours[group % len(colours)]
    marker = MARKERS[1 + group % (len(MARKERS) - 1)]
    step = max(1, points // 10)
    offset = (index * step) // max(count, 1) % step
    return {"color": colour, "linestyle": dash, "linewidth": WIDTH[line.kind],
            "alpha": ALPHA[line.kind], "marker": marker, "markevery": (offset, step),
            "markersize": 4, "markerfacecolor": "none"}  # fmt: skip


@drawer("campbell")
def plot_campbell(result, *, ax=None, path=None, overwrite: bool = False, fmax=None):
    """Draw the interference diagram of a :class:`CampbellResult`.

    Parameters
    ----------
    result : CampbellResult
    ax : matplotlib Axes, optional
        Drawn into; a new figure otherwise.
    path : str or Path, optional
        Write the figure there (atomically; refused if it exists unless
        ``overwrite``), then close it.
    overwrite : bool
    fmax : float, optional
        Upper frequency limit, Hz (default: the highest line frequency or the highest
        mode crossed, whichever is lower, with a margin).

    Returns
    -------
    matplotlib Axes
    """

    plt, ax = figure_axes(ax, path, overwrite, figsize=(12, 6))
    from matplotlib.lines import Line2D

    n = result.speeds_rpm
    freqs = result.natural_frequencies_hz
    top_line = max((float(result.line_frequency_hz(ln).max()) for ln in result.lines), default=1)
    crossed = max((c.frequency_hz for c in result.crossings), default=top_line)
    if fmax is None:
        fmax = 1.1 * max(min(top_line, float(freqs.max(initial=0.0))), crossed)
    numbers = []
    for r in range(freqs.shape[1]):
        if 0 < freqs[0, r] <= fmax:
            ax.plot(n, freqs[:, r], color="0.3", linewidth=0.7)
            numbers.append(ax.annotate(
                f"{r + 1}", (n[-1], freqs[-1, r]), xytext=(3, 0), textcoords="offset points",
                fontsize=7, va="center", annotation_clip=False,
            ))  # fmt: skip
    colours = plt.rcParams["axes.prop_cycle"].by_key().get("color", ["C0"])
    groups = list(dict.fromkeys(ln.meshes or ln.bodies for ln in result.lines))
    for i, ln in enumerate(result.lines):
        g = groups.index(ln.meshes or ln.bodies)
        style = line_style(ln, g, i, len(result.lines), len(n), colours)
        f = result.line_frequency_hz(ln)
        ax.plot(n, f, label=ln.name if ln.kind != "combination" else None, **style)
    handles, _ = ax.get_legend_handles_labels()
    if result.crossings:
        x = [c.rpm for c in result.crossings]
        y = [c.frequency_hz for c in result.crossings]
        s = [MIN_MARKER + (MAX_MARKER - MIN_MARKER) * c.energy_fraction for c in result.crossings]
        ax.scatter(x, y, s=s, facecolors="none", edgecolors="k", linewidths=1.0, zorder=3)
        # the size key: the crossing marker at three shares of the mode's strain energy
        handles.append(Line2D([], [], linestyle="none", label="crossings, by the share of "
                              "the mode's strain energy in the line:"))  # fmt: skip
        for share in KEY_SHARES:
            area = MIN_MARKER + (MAX_MARKER - MIN_MARKER) * share
            handles.append(Line2D([], [], linestyle="none", marker="o", markersize=area**0.5,
                                  markerfacecolor="none", markeredgecolor="k",
                                  label=f"{share:.0%}"))  # fmt: skip
    ax.set_xlim(n[0], n[-1])
    ax.set_ylim(0, fmax)
    ax.set_xlabel(f"speed of {result.input} (rpm)")
    ax.set_ylabel("frequency (Hz)")
    note = " (carrier frame, at speed)" if result.gyroscopic else " (modes at rest)"
    set_title(ax, f"{result.train}: interference diagram{note}")
    # outside the axes, on the right, beyond the mode numbers: it hides no line
    ax.legend(handles=handles, fontsize=8, loc="upper left", bbox_to_anchor=(1.04, 1.0),
              borderaxespad=0.0, labelspacing=0.6, title="lines (colour: mesh, dashes: order)",
              title_fontsize=8)  # fmt: skip
    declutter(ax, numbers, step=3.0, tries=30, directions=((0, 1), (0, -1)))
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax
