"""Overlaid curves that coincide must still show every legend entry: each series has its
own line style and marker, not only its own colour (which the curve on top hides)."""

from __future__ import annotations

from itertools import combinations

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from geartrain.thesis import studies  # noqa: E402
from geartrain.views.plotting import LINESTYLES, MARKERS, plot_spectra, series_style  # noqa: E402

SMALL_GRID = (10.0, 20000.0, 200)


def _legend_styles(ax) -> list[tuple]:
    """``(linestyle, marker, color)`` of each legend entry's line, with the labels."""
    legend = ax.get_legend()
    assert legend is not None
    handles = legend.legend_handles
    labels = [t.get_text() for t in legend.get_texts()]
    assert len(handles) == len(labels)
    return [(h.get_linestyle(), h.get_marker(), h.get_color()) for h in handles], labels


def _assert_distinct(styles, labels):
    for (a, la), (b, lb) in combinations(zip(styles, labels), 2):
        assert a != b, f"legend entries {la!r} and {lb!r} look the same: {a}"
        # colour alone does not help where curves coincide: the upper one hides the other
        assert a[:2] != b[:2], f"{la!r} and {lb!r} differ only in colour: {a} vs {b}"


@pytest.mark.parametrize("model, number", [("B", "3.9"), ("C", "3.10")])
def test_thesis_figs_3_9_and_3_10_legend_entries_are_distinct(model, number):
    import matplotlib.pyplot as plt

    assert studies.STUDIES["3.4"]["figures"][model] == f"fig_{number.replace('.', '_')}"
    result = studies.run("3.4", model, grid=SMALL_GRID)
    fig = studies.figure("3.4", model, result=result)
    try:
        assert f"Fig. {number}" in fig.axes[0].get_title()
        for ax in fig.axes:  # the LOA and the OLOA panel
            styles, labels = _legend_styles(ax)
            assert labels == result.names
            _assert_distinct(styles, labels)
            # the lines drawn are those of the legend
            drawn = [(ln.get_linestyle(), ln.get_marker(), ln.get_color()) for ln in ax.lines]
            assert drawn == styles
    finally:
        plt.close(fig)


@pytest.mark.parametrize("model", ["B", "C"])
def test_figs_3_9_and_3_10_have_coinciding_curves(model):
    """Why it matters: friction acts across the line of action only, so on the LOA
    panel cases I and II are one curve; on the OLOA panel II (5x friction) and III
    (5x STE, so 5x mesh force and friction force) are one curve."""
    result = studies.run("3.4", model, grid=SMALL_GRID)
    loa, oloa = (
        [abs(result.case(n).bearing_force("p1", part)) for n in result.names]
        for part in ("loa", "oloa")
    )
    assert np.allclose(loa[0], loa[1], rtol=1e-9)
    assert np.allclose(oloa[1], oloa[2], rtol=1e-9)


def test_plot_spectra_identical_curves_all_visible():
    import matplotlib.pyplot as plt

    f = np.geomspace(10, 1e4, 300)
    curves = {f"case {i}": (f, 1 + f) for i in range(6)}
    ax = plot_spectra(curves, ylabel="force")
    try:
        styles, labels = _legend_styles(ax)
        assert labels == list(curves)
        _assert_distinct(styles, labels)
        # markers of coinciding curves fall on different points
        marked = [ln.get_markevery() for ln in ax.lines if ln.get_marker() not in ("", "None")]
        assert len(set(marked)) == len(marked)
    finally:
        plt.close(ax.figure)


def test_series_style_pairs_do_not_repeat():
    n = len(LINESTYLES) * len(MARKERS)
    pairs = [(s["linestyle"], s["marker"]) for s in map(series_style, range(n))]
    assert len(set(pairs)) == n
    assert series_style(0) == {"linestyle": "-", "marker": ""}  # the first is a plain line
