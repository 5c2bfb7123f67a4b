"""The interference (Campbell) diagram of a :class:`~geartrain.analysis.campbell.CampbellResult`."""

from __future__ import annotations

from geartrain.analysis.results import drawer
from geartrain.views.plotting import figure_axes, save_figure

#: Marker area (points^2) of a crossing with all of its mode's energy in the line.
MAX_MARKER = 220.0
#: and of one with none of it.
MIN_MARKER = 6.0

STYLE = {
    "shaft": {"color": "0.55", "linewidth": 0.8, "linestyle": "-"},
    "mesh": {"linewidth": 1.3, "linestyle": "-"},
    "parametric": {"linewidth": 1.0, "linestyle": "--"},
    "combination": {"linewidth": 0.8, "linestyle": ":"},
}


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

    plt, ax = figure_axes(ax, path, overwrite)
    n = result.speeds_rpm
    freqs = result.natural_frequencies_hz
    top_line = max((float(result.line_frequency_hz(ln).max()) for ln in result.lines), default=1)
    crossed = max((c.frequency_hz for c in result.crossings), default=top_line)
    if fmax is None:
        fmax = 1.1 * max(min(top_line, float(freqs.max(initial=0.0))), crossed)
    for r in range(freqs.shape[1]):
        if 0 < freqs[0, r] <= fmax:
            ax.plot(n, freqs[:, r], color="0.3", linewidth=0.7)
            ax.annotate(
                f"{r + 1}",
                (n[-1], freqs[-1, r]),
                xytext=(3, 0),
                textcoords="offset points",
                fontsize=7,
                va="center",
            )
    colours = plt.rcParams["axes.prop_cycle"].by_key().get("color", ["C0"])
    meshes = list(dict.fromkeys(ln.meshes for ln in result.lines if ln.meshes))
    for ln in result.lines:
        style = dict(STYLE[ln.kind])
        if ln.meshes:
            style.setdefault("color", colours[meshes.index(ln.meshes) % len(colours)])
        f = result.line_frequency_hz(ln)
        ax.plot(n, f, label=ln.name if ln.kind != "combination" else None, **style)
    if result.crossings:
        x = [c.rpm for c in result.crossings]
        y = [c.frequency_hz for c in result.crossings]
        s = [MIN_MARKER + (MAX_MARKER - MIN_MARKER) * c.energy_fraction for c in result.crossings]
        ax.scatter(x, y, s=s, facecolors="none", edgecolors="C3", linewidths=1.0, zorder=3)
    ax.set_xlim(n[0], n[-1])
    ax.set_ylim(0, fmax)
    ax.set_xlabel(f"speed of {result.input} (rpm)")
    ax.set_ylabel("frequency (Hz)")
    note = " (carrier frame, at speed)" if result.gyroscopic else " (modes at rest)"
    ax.set_title(f"{result.train}: interference diagram{note}")
    ax.legend(fontsize=6, ncol=2, loc="upper left")
    if path is not None:
        save_figure(ax.figure, path, overwrite=overwrite)
    return ax
