"""Figures a reader can read (issue 26): a train draws the same in any unit system, no
two labels overlap, coincident curves differ in style, Campbell lines are styled per
order and their crossing markers keyed, the run-up has per-order curves."""

import re
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

#: The SI unit of each dimensional key of two_stage_design.toml, to write the same train
#: in mm-N-s with every value carrying its unit (pint converts: an independent path)
SI_UNITS = {"position": "m", "module": "m", "face_width": "m", "bore": "m", "kx": "N/m",
            "ky": "N/m", "inertia": "kg m^2", "ste": "m", "stiffness": "N m/rad"}  # fmt: skip


def _with_units(text: str) -> str:
    def number(unit):
        return lambda m: f'"{m.group(0)} {unit}"'

    out = []
    for line in text.splitlines():
        key = line.split("=")[0].strip()
        if line.startswith("units"):
            line = 'units = "mm-N-s"'
        elif key in SI_UNITS and '"' not in line:
            head, _, value = line.partition("=")
            value = re.sub(r"-?\d+(\.\d*)?(e-?\d+)?", number(SI_UNITS[key]), value.split("#")[0])
            line = f"{head}={value}"
        elif key == "bearing":
            line = re.sub(r"(k[xy]) = ([\d.e+]+)", r'\1 = "\2 N/m"', line)
        out.append(line)
    return "\n".join(out) + "\n"


def drawn(ax):
    """Every line's points, every patch's outline and every label's anchor, offset and
    text: what the drawing shows, in data coordinates."""
    lines = [np.column_stack([ln.get_xdata(), ln.get_ydata()]).astype(float) for ln in ax.lines]
    patches = [p.get_patch_transform().transform(p.get_path().vertices[:4]) for p in ax.patches]
    texts = [(t.get_text(), np.array(t.xy, float)) for t in ax.texts]
    return lines, patches, texts


def _ticklabels_not_drawn(fig) -> set[int]:
    """The tick labels matplotlib keeps but does not draw: of ticks outside the view,
    or of an axis switched off."""
    from matplotlib.transforms import _interval_contains_close

    out = set()
    for ax in fig.axes:
        for axis in ax._axis_map.values():
            view = tuple(sorted(axis.get_view_interval()))
            drawn = ax.axison and axis.get_visible()
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                loc = tick.get_loc()
                if not (drawn and loc is not None and _interval_contains_close(view, loc)):
                    out |= {id(tick.label1), id(tick.label2)}
    return out


def shown_texts(fig) -> list:
    """``(text, window extent)`` of every text artist ``fig`` draws: titles, axis and
    tick labels, annotations, legend entries and titles, colour bar labels."""
    from matplotlib.text import Annotation, Text

    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    hidden = _ticklabels_not_drawn(fig)
    out = []
    for t in fig.findobj(Text):
        if id(t) in hidden or not t.get_text().strip() or not t.get_visible():
            continue
        if t.axes is not None and not t.axes.get_visible():
            continue
        legend = t.get_parent() if hasattr(t, "get_parent") else None
        if legend is not None and not legend.get_visible():
            continue
        if isinstance(t, Annotation) and not t._check_xy(r):  # an anchor out of view
            continue
        box = t.get_window_extent(r)
        if box.width > 0 and box.height > 0:
            out.append((t.get_text(), box))
    return out


def overlaps(fig) -> list[tuple[str, str]]:
    """Pairs of texts of ``fig`` (labels, annotations, titles, tick labels, legend
    entries) whose rendered boxes overlap."""
    boxes = shown_texts(fig)
    return [(a, b) for i, (a, ba) in enumerate(boxes) for b, bb in boxes[i + 1:]
            if ba.overlaps(bb)]  # fmt: skip


def clipped(fig) -> list[str]:
    """The texts of ``fig`` that reach outside it: what a saved figure cuts off (the
    drawers save the whole figure, without ``bbox_inches``, and so does the gallery)."""
    f = fig.bbox.padded(0.5)
    return [text for text, b in shown_texts(fig)
            if b.x0 < f.x0 or b.y0 < f.y0 or b.x1 > f.x1 or b.y1 > f.y1]  # fmt: skip


def readable(fig) -> dict:
    """What a reader cannot read in ``fig``: overlapping and clipped texts (empty: all)."""
    bad = {"overlap": overlaps(fig), "clipped": clipped(fig)}
    return {k: v for k, v in bad.items() if v}


def test_a_positioned_train_draws_the_same_in_mm_and_in_si():
    from geartrain.views.drawing import plot_topology

    si = gt.load(EXAMPLES / "two_stage_design.toml")
    mm = gt.loads(_with_units((EXAMPLES / "two_stage_design.toml").read_text()))
    assert mm.units == "mm-N-s"
    np.testing.assert_allclose(mm.modes().frequencies_hz, si.modes().frequencies_hz, rtol=1e-9)
    a, b = plot_topology(si), plot_topology(mm)
    try:
        (la, pa, ta), (lb, pb, tb) = drawn(a), drawn(b)
        assert len(la) == len(lb) and len(pa) == len(pb) and len(ta) == len(tb)
        for x, y in zip(la + pa, lb + pb):
            np.testing.assert_allclose(1000 * x, y, rtol=1e-9, atol=1e-9)
        for (sa, xa), (sb, xb) in zip(ta, tb):
            assert sa == sb
            np.testing.assert_allclose(1000 * xa, xb, rtol=1e-9, atol=1e-9)
        # the gears are not concentric: p1, g1 and g2 stand 132 mm and 184 mm apart
        centres = {n: tuple(p) for n, p in gt.views.drawing.layout(mm).items()}
        assert centres["p1"] == (0.0, 132.0) and centres["g2"] == (0.0, -184.0)
    finally:
        plt.close(a.figure)
        plt.close(b.figure)


@pytest.mark.parametrize(
    "name", ["two_stage_design.toml", "planetary_3.toml", "model_c.toml", "star.toml"]
)
def test_no_two_labels_of_a_drawing_overlap(name):
    from geartrain.views.drawing import plot_topology

    ax = plot_topology(gt.load(EXAMPLES / name))
    try:
        assert overlaps(ax.figure) == []
    finally:
        plt.close(ax.figure)


def _visible_style(ln):
    return (str(ln.get_linestyle()), ln.get_marker(), str(ln.get_markevery()))


def test_campbell_lines_styled_per_order_coincident_lines_both_visible():
    # Model C with teeth: p1-g1 and p2-g2 have one tooth-pass frequency per rpm, so
    # each order's two lines coincide (the issue: p1-g1 invisible under p2-g2)
    c = gt.campbell(gt.load(EXAMPLES / "model_c_teeth.toml"), input="driver",
                    rpm=gt.Sweep(0, 6000, 121))  # fmt: skip
    ax = c.plot()
    try:
        lines = {ln.get_label(): ln for ln in ax.lines if not ln.get_label().startswith("_")}
        a, b = lines["1x mesh p1-g1"], lines["1x mesh p2-g2"]
        np.testing.assert_allclose(a.get_ydata(), b.get_ydata(), rtol=1e-12)  # coincide
        # every pair of coinciding curves differs in what shows on top of the other:
        # its marker, or where its markers sit
        names = list(lines)
        pairs = 0
        for i, p in enumerate(names):
            for q in names[i + 1 :]:
                yp, yq = lines[p].get_ydata(), lines[q].get_ydata()
                if np.allclose(yp, yq, rtol=1e-9):
                    pairs += 1
                    sp, sq = _visible_style(lines[p]), _visible_style(lines[q])
                    assert sp[1:] != sq[1:], (p, q, sp, sq)
        assert pairs >= 3
        # one mesh, one colour; its orders differ in their dashes
        orders = [lines[f"{k}x mesh p1-g1"] for k in (1, 2, 3)]
        assert len({str(ln.get_color()) for ln in orders}) == 1
        assert len({str(ln.get_linestyle()) for ln in orders}) == 3
        # the legend names every line and keys the crossing marker sizes
        texts = [t.get_text() for t in ax.get_legend().get_texts()]
        assert set(lines) <= set(texts)
        assert {"100%", "50%", "10%"} <= set(texts)
        assert min(t.get_fontsize() for t in ax.get_legend().get_texts()) >= 8
        assert overlaps(ax.figure) == []
    finally:
        plt.close(ax.figure)


def test_overlaid_spectra_of_equal_curves_differ_in_style():
    from geartrain.views.plotting import plot_spectra

    f = np.geomspace(10, 1000, 100)
    y = 1 / np.abs(100.0**2 - f**2 + 0.1j * f)
    ax = plot_spectra({"a": (f, y), "b": (f, y), "c": (f, y)}, ylabel="force (N)")
    try:
        styles = [_visible_style(ln) for ln in ax.lines]
        assert len(set(styles)) == 3
    finally:
        plt.close(ax.figure)


def test_stability_region_labels_do_not_overlap():
    # undamped, over a wide range: 23 unstable regions, many a few hundred rpm apart
    t = gt.load(EXAMPLES / "spur_pair_varying.toml")
    s = gt.stability(t, input="p", rpm=gt.Sweep(1000, 30000, 400), damping=0.0)
    assert len(s.regions) > 10
    ax = s.plot()
    try:
        labels = [x for x in ax.texts if x.get_text()]
        assert len(labels) == len(s.regions)
        assert overlaps(ax.figure) == []
    finally:
        plt.close(ax.figure)


def test_runup_draws_per_order_curves_beside_the_map():
    train = gt.load(EXAMPLES / "two_stage_design.toml")
    r = gt.runup(train, input="motor", rpm=gt.Sweep(100, 6000, 60))
    ax = r.plot()
    try:
        fig = ax.figure
        assert len(fig.axes) == 3  # the map, its colour bar, the per-order curves
        curves = fig.axes[-1] if fig.axes[-1] is not ax and fig.axes[-1].lines else fig.axes[1]
        drawn = {ln.get_label(): ln for ln in curves.lines}
        for mesh, per in r.mesh_force.items():
            for order in r.orders:
                ln = drawn[f"{mesh}, order {order}"]
                np.testing.assert_allclose(ln.get_ydata(), per[order], rtol=1e-12)
        assert "(N)" in curves.get_ylabel() and "(rpm)" in curves.get_xlabel()
        assert len({_visible_style(ln) for ln in curves.lines}) == len(curves.lines)
        assert overlaps(fig) == []
    finally:
        plt.close(ax.figure)


def test_a_planetary_line_names_its_meshes():
    # was "1x meshes s5.sun-p1 +9": which nine?
    from geartrain.analysis.campbell import mesh_name

    t = gt.load(EXAMPLES / "planetary_5.toml")
    c = gt.campbell(t, input="s5.sun", rpm=gt.Sweep(0, 6000, 11))
    line = next(ln for ln in c.lines if ln.kind == "mesh" and ln.order == 1)
    assert line.name == "1x meshes s5.sun-p1..p5, s5.ring-p1..p5"
    assert set(line.meshes) == {f"s5.{m}-p{i}" for m in ("sun", "ring") for i in range(1, 6)}
    assert mesh_name(["a.sun-p1", "a.sun-p3"]) == "meshes a.sun-p1, a.sun-p3"  # no gap hidden
    assert mesh_name(["p1-g1"]) == "mesh p1-g1"


# ------------------------------------------------------------------ every drawer
def _figure(drawn):
    return drawn if hasattr(drawn, "savefig") else drawn.figure


def test_every_drawer_is_drawn_below():
    # the drawers registered (views/) are exactly those the result classes name, and
    # every result class has a maker (tests/test_results.py checks MAKERS covers them):
    # so the test below draws every drawer; a new one is covered as its result is
    from test_results import MAKERS

    import geartrain.views  # noqa: F401  (registers the drawers)
    from geartrain.analysis.results import _DRAWERS, Result

    for name in gt.__all__:  # the lazily imported analyses (and their results) too
        getattr(gt, name)

    def subclasses(c):
        return {d for s in c.__subclasses__() for d in {s} | subclasses(s)}

    named = {c.drawer for c in subclasses(Result) if c.__name__ in MAKERS}
    assert set(_DRAWERS) <= named, set(_DRAWERS) - named


def _result_names():
    from test_results import MAKERS

    return sorted(MAKERS)


#: The results whose making compiles the stepping loop (~30 s the first time)
STEPPED = ("Simulation", "SweepResult")


@pytest.mark.parametrize(
    "name",
    [pytest.param(n, marks=[pytest.mark.slow] if n in STEPPED else []) for n in _result_names()],
)
def test_every_result_figure_has_no_overlapping_or_clipped_text(name):
    from test_results import made

    fig = _figure(made(name).plot())
    try:
        assert readable(fig) == {}
    finally:
        plt.close(fig)


PLANAR = sorted(p.name for p in EXAMPLES.glob("*.toml") if 'dimension = "3d"' not in p.read_text())


@pytest.mark.parametrize("name", PLANAR)
def test_every_example_drawing_is_readable(name):
    from geartrain.views.drawing import plot_topology

    fig = plot_topology(gt.load(EXAMPLES / name)).figure
    try:
        assert readable(fig) == {}
    finally:
        plt.close(fig)


#: Mode drawings of these in the quick run (each is a grid of every mode); all, slow
QUICK_MODES = ("model_c.toml", "planetary_3.toml", "spur_pair_varying.toml")


@pytest.mark.parametrize(
    "name",
    [pytest.param(n, marks=[] if n in QUICK_MODES else [pytest.mark.slow]) for n in PLANAR],
)
def test_every_example_mode_drawing_is_readable(name):
    from geartrain.views.drawing import plot_modes

    fig = plot_modes(gt.load(EXAMPLES / name))
    try:
        assert readable(fig) == {}
    finally:
        plt.close(fig)


def _spectra_cases():
    # the shipped trains with the most curves and the longest names on one figure
    def load(name):
        return gt.load(EXAMPLES / name)

    yield "planetary_5 FRF", lambda: gt.frf(load("planetary_5.toml"), (10.0, 2e4, 200))
    yield "wind turbine FRF", lambda: gt.frf(load("wind_turbine.toml"), (1.0, 5e3, 200))
    yield "two-stage run-up", lambda: gt.runup(
        load("two_stage_design.toml"), input="motor", rpm=gt.Sweep(100, 6000, 60)
    )
    yield "planetary_5 Campbell", lambda: gt.campbell(
        load("planetary_5.toml"), input="s5.sun", rpm=gt.Sweep(0, 6000, 61)
    )
    yield "planetary_3 modes at speed", lambda: gt.modes_at_speed(
        load("planetary_3.toml"), input="s1.sun", rpm=3000.0
    )


@pytest.mark.parametrize("case", list(_spectra_cases()), ids=lambda c: c[0])
def test_shipped_spectra_and_diagrams_are_readable(case):
    fig = _figure(case[1]().plot())
    try:
        assert readable(fig) == {}
    finally:
        plt.close(fig)


def test_a_long_title_wraps_in_a_narrow_figure():
    # the gallery's two-stage Campbell diagram, drawn 12 in wide and shown 9 in wide,
    # cut its title off at both ends
    train = gt.load(EXAMPLES / "two_stage_design.toml")
    ax = gt.campbell(train, input="motor", rpm=gt.Sweep(0, 3000, 31)).plot()
    try:
        ax.figure.set_size_inches(6, 6)
        assert readable(ax.figure) == {}
        assert len(ax.title._get_wrapped_text().splitlines()) >= 2
    finally:
        plt.close(ax.figure)


GALLERY = [("plot_two_stage_speed.py", True), ("plot_wind_turbine_campbell.py", True)]


@pytest.mark.parametrize(
    "script",
    [pytest.param(s, marks=[pytest.mark.slow] if slow else []) for s, slow in GALLERY],
)
def test_gallery_figures_are_readable(script, monkeypatch, capsys):
    # the docs gallery runs each script and saves every figure it leaves open
    import runpy

    monkeypatch.setattr("sys.argv", [script])
    plt.close("all")
    runpy.run_path(str(EXAMPLES / script), run_name="__main__")
    numbers = plt.get_fignums()
    assert numbers
    try:
        for n in numbers:
            assert readable(plt.figure(n)) == {}, (script, n)
    finally:
        plt.close("all")


# ------------------------------------------------------------------ 3-D drawings
def _end_and_side(fig):
    end, side = fig.axes[0], fig.axes[1]
    return end, side


def test_a_planar_train_built_in_3d_draws_the_planar_end_view():
    from planar_limit import held_3d

    from geartrain.views.drawing import plot_topology

    for name in ("two_stage_design.toml", "planetary_3.toml"):
        planar = gt.load(EXAMPLES / name)
        held = held_3d(planar)
        assert held.dimension == "3d"
        a, b = plot_topology(planar), plot_topology(held)
        try:
            assert len(b.figure.axes) == 2  # the end view and the side view
            (la, pa, ta), (lb, pb, tb) = drawn(a), drawn(b)
            assert len(la) == len(lb) and len(pa) == len(pb)
            for x, y in zip(la + pa, lb + pb):
                np.testing.assert_allclose(x, y, rtol=1e-12, atol=1e-12)
            assert [(s, tuple(x)) for s, x in ta] == [(s, tuple(x)) for s, x in tb]
            assert readable(b.figure) == {}
        finally:
            plt.close(a.figure)
            plt.close(b.figure)


def test_the_side_view_puts_the_beam_nodes_at_their_stations():
    from geartrain.model.beam_shafts import parsed
    from geartrain.views.drawing import plot_modes, plot_topology

    train = gt.load(EXAMPLES / "friswell_rotor.toml")
    beam = parsed(train)["s"]
    # Friswell's shaft: seven nodes 0.25 m apart, disks at one and two thirds
    np.testing.assert_allclose(beam.z, np.linspace(0.0, 1.5, 7), rtol=0, atol=1e-15)
    ax = plot_topology(train)
    try:
        end, side = _end_and_side(ax.figure)
        line = next(ln for ln in side.lines if ln.get_label() == "beam s")
        np.testing.assert_array_equal(line.get_xdata(), beam.z)
        np.testing.assert_array_equal(line.get_ydata(), 0.0)  # its axis in the end view
        # the disks: bars across the shaft at their nodes' stations, as tall as a
        # uniform disk of their mass and polar inertia (d = sqrt(8 I_p / m))
        bars = [ln for ln in side.lines if len(ln.get_xdata()) == 2 and ln.get_linewidth() == 3]
        for disk, z in (("d1", 0.5), ("d2", 1.0)):
            d = train.body(disk)
            r = (2 * d["inertia"] / d["mass"]) ** 0.5
            assert any(np.allclose(b.get_xdata(), z) and np.allclose(b.get_ydata(), [-r, r])
                       for b in bars), disk  # fmt: skip
        # two supports (the bearings b0, b6) under the shaft's ends
        feet = [ln for ln in side.lines if str(ln.get_color()) == "tab:green" and
                len(ln.get_xdata()) == 2]  # fmt: skip
        assert sorted(float(np.mean(f.get_xdata())) for f in feet) == [0.0, 1.5]
        assert readable(ax.figure) == {}
    finally:
        plt.close(ax.figure)
    # a mode drawing: the deflected beam line through the nodes moved by the mode's y
    modes = train.modes()
    ys = [modes.dofs.index(f"{n}.y") for n in beam.nodes]
    r = int(np.argmax(np.max(np.abs(modes.shapes[ys, :]), axis=0)))  # a bending mode in y
    fig = plot_modes(train, modes=modes)
    try:
        side = fig.axes[2 * r + 1]
        phi = dict(zip(modes.dofs, modes.shapes[:, r]))
        red = [ln for ln in side.lines if ln.get_color() == "tab:red" and len(ln.get_xdata()) == 7]
        assert len(red) == 1
        dy = red[0].get_ydata()
        y = np.array([phi.get(f"{n}.y", 0.0) for n in beam.nodes])
        # the drawn deflection is the mode's y, scaled by one factor
        k = dy[np.argmax(np.abs(y))] / y[np.argmax(np.abs(y))]
        np.testing.assert_allclose(dy, k * y, rtol=1e-9, atol=1e-12)
        assert readable(fig) == {}
    finally:
        plt.close(fig)


def test_a_hunting_orders_line_has_dashes_of_its_own():
    """A hunting order's line (1/25x) was drawn with the 1x line's dashes (its order
    rounded to 0, then to 1), against the legend's "dashes: order"; it now has dashes
    no whole order and no parametric line has."""
    from fractions import Fraction

    from test_cli_hunting_orders import PITCH
    from test_contact_hunting import TRAIN

    src = TRAIN.replace(
        'flank = { tip_relief = "8 um", tip_relief_diameter = "77 mm" }',
        f"flank = {{ pitch_deviations = [{PITCH}] }}",
    ).replace('variation = { model = "contact" }\n', "")
    from geartrain.views.campbell import line_style

    c = gt.campbell(gt.loads(src), input="motor", orders=(Fraction(1, 25), 1, 2, 3))
    # (matplotlib reports every custom dash pattern as "--": read the styles given)
    style = {ln.name: str(line_style(ln, 0, 0, 1, 50, ["k"])["linestyle"]) for ln in c.lines}
    whole = {style[f"{k}x mesh pinion-wheel"] for k in (1, 2, 3)}
    others = {s for name, s in style.items() if name.startswith("parametric")}
    hunting = style["1/25x mesh pinion-wheel"]
    assert len(whole) == 3 and hunting not in whole | others
    ax = c.plot()  # and it draws
    try:
        assert "1/25x mesh pinion-wheel" in [ln.get_label() for ln in ax.lines]
    finally:
        plt.close(ax.figure)
