"""The report's interactive figures (plotly): each reads a train or a result and builds
a figure with axis titles in units, a legend and hover values. They compute nothing
the analyses do not give, but the points of a circle."""

from __future__ import annotations

import math

import numpy as np

from geartrain.components import GROUND, KINDS
from geartrain.model.sizes import radii
from geartrain.quantities.units import unit_of
from geartrain.quantities.values import from_si
from geartrain.views.drawing import layout, positions
from geartrain.views.side_view import drawing_radii, is_3d

#: Dash patterns of the Campbell lines, by mesh order (1x, 2x, 3x ...), so that every
#: order of one mesh shares its colour and differs in its dash.
DASHES = ("solid", "dash", "dot", "dashdot", "longdash", "longdashdot")
#: Marker symbols of overlaid FRF and run-up curves: coincident curves stay visible.
SYMBOLS = (
    "circle-open",
    "square-open",
    "diamond-open",
    "triangle-up-open",
    "x-thin-open",
    "cross-thin-open",
    "star-open",
    "hexagon-open",
)
COLOURS = (
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
)


def _go():
    import plotly.graph_objects as go

    return go


def curve_style(i: int, n_points: int) -> dict:
    """Line and marker of overlaid curve ``i``: its own colour, dash and (hollow,
    staggered) marker, so that curves which coincide show both.

    Parameters
    ----------
    i : int
    n_points : int

    Returns
    -------
    dict
        ``line``, ``marker`` (at most about 14 shown, a different count per curve so
        that coinciding curves put theirs at different points) and ``mode``.
    """
    colour = COLOURS[i % len(COLOURS)]
    return {
        "line": {
            "color": colour,
            "dash": DASHES[(i // len(COLOURS) + i) % len(DASHES)],
            "width": 1.5,
        },
        "marker": {
            "symbol": SYMBOLS[i % len(SYMBOLS)],
            "size": 7,
            "color": colour,
            "maxdisplayed": 14 + i,
        },
        "mode": "lines+markers",
    }


def _radii(train) -> dict:
    """Drawing radii, as the static drawings' (a 3-D train's beam nodes and disks sized)."""
    return drawing_radii(train, radii(train)) if is_3d(train) else radii(train)


def _circle(cx, cy, r, square: bool, n: int = 48):
    if square:
        xs = [cx - r, cx + r, cx + r, cx - r, cx - r]
        ys = [cy - r, cy - r, cy + r, cy + r, cy - r]
        return xs, ys
    t = np.linspace(0, 2 * np.pi, n)
    return list(cx + r * np.cos(t)), list(cy + r * np.sin(t))


def _join(pieces):
    """Polylines joined into one trace's arrays, separated by gaps (None)."""
    xs, ys = [], []
    for x, y in pieces:
        xs += list(x) + [None]
        ys += list(y) + [None]
    return xs, ys


def frame(fig, title: str, height: int, x: str, y: str, *, xaxis=None, yaxis=None, **layout):
    """Lay ``fig`` out as every report figure is: its title and height, each axis
    titled with its unit, and whatever else its layout needs (a legend's place, a menu).

    Parameters
    ----------
    fig : plotly.graph_objects.Figure
    title : str
    height : int
        Pixels.
    x, y : str
        The axis titles, each with its unit (``"speed of motor (rpm)"``).
    xaxis, yaxis : dict, optional
        More properties of each axis (``type="log"``, ``range``).
    **layout
        More layout properties.

    Returns
    -------
    plotly.graph_objects.Figure
    """
    fig.update_layout(title=title, height=height, **layout)
    fig.update_xaxes(title_text=x, **(xaxis or {}))
    fig.update_yaxes(title_text=y, **(yaxis or {}))
    return fig


def hover_lines(*lines: str) -> str:
    """A hover template of ``lines`` (plotly's ``%{x}`` ... fields), one under the other,
    without the trace's name box."""
    return "<br>".join(lines) + "<extra></extra>"


def _curve(go, x, y, name: str, style: dict, template: str):
    """One overlaid curve (:func:`curve_style`), hovering its ``template``."""
    return go.Scatter(x=x, y=y, name=name, line=style["line"], mode=style["mode"],
                      marker=style["marker"], hovertemplate=template)  # fmt: skip


def _equal_axes(fig, title: str, length: str, height: int, **layout):
    """:func:`frame` of a drawing: x and y in ``length``, to one scale."""
    plane = {"zeroline": False}
    frame(fig, title, height, f"x ({length})", f"y ({length})", xaxis=plane,
          yaxis={"scaleanchor": "x", "scaleratio": 1, **plane}, **layout)  # fmt: skip


def topology(train):
    """The train drawn to scale: bodies (gears circles, inertias squares), meshes
    (solid), shafts (dashed), pitch circles of positioned gears (dotted); hover names
    each with its size.

    Parameters
    ----------
    train : GearTrain

    Returns
    -------
    plotly.graph_objects.Figure
    """
    go = _go()
    length = unit_of("length", train.units)
    pos, radius = layout(train), _radii(train)
    placed = positions(train)
    fig = go.Figure()
    for shape, name in (("circle", "gears (base circles)"), ("square", "inertias")):
        members = [n for n in train.bodies if KINDS[train.body(n)["kind"]].draw_shape == shape]
        if not members:
            continue
        xs, ys = _join(_circle(*pos[n], radius[n], shape == "square") for n in members)
        fig.add_trace(
            go.Scatter(
                x=xs,
                y=ys,
                mode="lines",
                name=name,
                hoverinfo="skip",
                line={"color": "black", "width": 1.5},
            )
        )
    pitch = []
    for n in train.bodies:
        d = (train.body(n).get("geometry") or {}).get("reference_diameter")
        if n in placed and d:
            pitch.append(_circle(*pos[n], from_si(d, "length", train.units) / 2, False))
    if pitch:
        xs, ys = _join(pitch)
        fig.add_trace(
            go.Scatter(
                x=xs,
                y=ys,
                mode="lines",
                name="pitch circles",
                hoverinfo="skip",
                line={"color": "grey", "dash": "dot"},
            )
        )
    segments = {"mesh": [], "shaft": []}
    hover = {"mesh": [], "shaft": []}
    for e in train.elements():
        a, b = e.ends[0], e.ends[1]
        if GROUND in (a, b):
            continue
        family = "mesh" if KINDS[e.kind].line_of_action else "shaft"
        (x0, y0), (x1, y1) = pos[a], pos[b]
        segments[family].append(([x0, x1], [y0, y1]))
        hover[family].append((e.name, e.kind, (x0 + x1) / 2, (y0 + y1) / 2))
    for family, dash, colour in (("mesh", "solid", "#1f77b4"), ("shaft", "dash", "#2ca02c")):
        if not segments[family]:
            continue
        xs, ys = _join(segments[family])
        fig.add_trace(
            go.Scatter(
                x=xs,
                y=ys,
                mode="lines",
                name=f"{family}es" if family == "mesh" else "shafts, pins, couplings",
                hoverinfo="skip",
                line={"color": colour, "dash": dash, "width": 2},
            )
        )
        fig.add_trace(
            go.Scatter(
                x=[h[2] for h in hover[family]],
                y=[h[3] for h in hover[family]],
                mode="markers",
                marker={"size": 7, "color": colour, "symbol": "diamond"},
                showlegend=False,
                name=family,
                hovertemplate=hover_lines("%{text}"),
                text=[f"{h[0]} ({h[1]})" for h in hover[family]],
            )
        )
    names = list(train.bodies)
    smallest: dict[tuple, float] = {}  # at each centre, the smallest body's radius
    for n in names:
        smallest[pos[n]] = min(radius[n], smallest.get(pos[n], math.inf))
    # a body round a smaller one on its centre (a ring, a carrier) is named on its rim
    rim = [n for n in names if radius[n] > smallest[pos[n]]]
    fig.add_trace(
        go.Scatter(
            x=[pos[n][0] for n in names],
            y=[pos[n][1] for n in names],
            mode="markers",
            name="body centres",
            text=names,
            marker={"size": 5, "color": "black"},
            customdata=[[train.body(n)["kind"], radius[n]] for n in names],
            hovertemplate=hover_lines(
                "%{text} (%{customdata[0]})",
                f"x %{{x:.4g}} {length}, y %{{y:.4g}} {length}",
                f"drawn radius %{{customdata[1]:.4g}} {length}",
            ),
        )
    )
    fig.add_trace(
        go.Scatter(
            x=[pos[n][0] for n in names],
            y=[pos[n][1] + (radius[n] if n in rim else 0.0) for n in names],
            mode="text",
            text=names,
            textposition=["top center" if n in rim else "bottom center" for n in names],
            name="names",
            showlegend=False,
            hoverinfo="skip",
        )
    )
    _equal_axes(fig, f"{train.name}: topology, drawn in {length}", length, 460,
                legend={"orientation": "h", "y": -0.15})  # fmt: skip
    return fig


def mode_shapes(train, modes, labels):
    """Every flexible mode shape, one at a time from a menu: the bodies at rest (grey)
    and displaced (red), scaled as the static drawings are
    (:mod:`geartrain.views.drawing`); hover gives each body's normalised motion.

    Parameters
    ----------
    train : GearTrain
    modes : Modes
    labels : list of ModeLabel

    Returns
    -------
    plotly.graph_objects.Figure
    """
    go = _go()
    length = unit_of("length", train.units)
    pos, radius = layout(train), _radii(train)
    big = max(radius.values())
    names = list(train.bodies)
    square = {n: KINDS[train.body(n)["kind"]].draw_shape == "square" for n in names}

    def outline(n, dx=0.0, dy=0.0, turn=0.0):
        x, y = pos[n][0] + dx, pos[n][1] + dy
        cx, cy = _circle(x, y, radius[n], square[n])
        a = math.pi / 2 + turn
        return [(cx, cy), ([x, x + radius[n] * math.cos(a)], [y, y + radius[n] * math.sin(a)])]

    rest = _join([p for n in names for p in outline(n)])
    fig = go.Figure()
    fig.add_trace(
        go.Scatter(
            x=rest[0],
            y=rest[1],
            mode="lines",
            name="at rest",
            hoverinfo="skip",
            line={"color": "#bbbbbb", "width": 1},
        )
    )
    flexible = [r for r in range(len(modes)) if modes.frequencies_hz[r] > 0]
    buttons = []
    for k, r in enumerate(flexible):
        phi = dict(zip(modes.dofs, modes.shapes[:, r]))
        motion = [abs(phi.get(f"{n}.{c}", 0.0)) for n in names for c in "xy"]
        motion += [abs(phi.get(f"{n}.theta", 0.0)) * radius[n] for n in names]
        scale = 1.0 / max(max(motion), 1e-300)
        parts, cx, cy, text = [], [], [], []
        for n in names:
            ux = scale * phi.get(f"{n}.x", 0.0)
            uy = scale * phi.get(f"{n}.y", 0.0)
            ut = scale * phi.get(f"{n}.theta", 0.0) * radius[n]
            parts += outline(n, ux * big / 3, uy * big / 3, ut * math.pi / 4)
            cx.append(pos[n][0] + ux * big / 3)
            cy.append(pos[n][1] + uy * big / 3)
            text.append(f"{n}: x {ux:+.3f}, y {uy:+.3f}, r theta {ut:+.3f} (largest motion 1)")
        xs, ys = _join(parts)
        visible = k == 0
        fig.add_trace(
            go.Scatter(
                x=xs,
                y=ys,
                mode="lines",
                name="mode shape",
                visible=visible,
                hoverinfo="skip",
                line={"color": "#d62728", "width": 2},
            )
        )
        fig.add_trace(
            go.Scatter(
                x=cx,
                y=cy,
                mode="markers",
                name="displaced centres",
                visible=visible,
                text=text,
                marker={"color": "#d62728", "size": 6},
                hovertemplate=hover_lines("%{text}"),
            )
        )
        show = [True] + [False] * (2 * len(flexible))
        show[1 + 2 * k] = show[2 + 2 * k] = True
        f = modes.frequencies_hz[r]
        title = f"{train.name}: mode {r + 1}, {f:.1f} Hz: {labels[r].text}"
        buttons.append(
            {
                "label": f"mode {r + 1}: {f:.1f} Hz",
                "method": "update",
                "args": [{"visible": show}, {"title": title}],
            }
        )
    first = flexible[0] if flexible else 0
    f0 = modes.frequencies_hz[first]
    _equal_axes(
        fig,
        f"{train.name}: mode {first + 1}, {f0:.1f} Hz: {labels[first].text}",
        length,
        480,
        updatemenus=[
            {
                "buttons": buttons,
                "direction": "down",
                "x": 1.0,
                "xanchor": "right",
                "y": 1.12,
                "yanchor": "top",
            }
        ],
        legend={"orientation": "h", "y": -0.15},
    )
    return fig


def campbell(result):
    """The interference diagram: modes (grey), excitation lines (a colour per mesh or
    shaft, a dash per order), crossings sized by the share of the mode's strain energy
    in the line (a key of three sizes in the legend); hover gives each value.

    Parameters
    ----------
    result : CampbellResult

    Returns
    -------
    plotly.graph_objects.Figure
    """
    go = _go()
    n = result.speeds_rpm
    freqs = result.natural_frequencies_hz
    top_line = max((float(result.line_frequency_hz(ln).max()) for ln in result.lines), default=1)
    crossed = max((c.frequency_hz for c in result.crossings), default=top_line)
    fmax = 1.1 * max(min(top_line, float(freqs.max(initial=0.0))), crossed)
    fig = go.Figure()
    first = True
    for r in range(freqs.shape[1]):
        if 0 < freqs[0, r] <= fmax:
            fig.add_trace(
                go.Scatter(
                    x=n,
                    y=freqs[:, r],
                    mode="lines",
                    line={"color": "#777777", "width": 1},
                    name="natural frequencies",
                    legendgroup="modes",
                    showlegend=first,
                    hovertemplate=hover_lines(
                        f"mode {r + 1}: {result.labels[r]}", "%{x:.5g} rpm, %{y:.5g} Hz"
                    ),
                )
            )
            first = False
    groups = list(dict.fromkeys(ln.meshes or ln.bodies for ln in result.lines))
    for ln in result.lines:
        colour = COLOURS[groups.index(ln.meshes or ln.bodies) % len(COLOURS)]
        dash = DASHES[(max(int(round(ln.order)), 1) - 1) % len(DASHES)]
        width = {"shaft": 1.0, "mesh": 2.0}.get(ln.kind, 1.2)
        opacity = 0.6 if ln.kind in ("parametric", "combination") else 1.0
        fig.add_trace(
            go.Scatter(
                x=n,
                y=result.line_frequency_hz(ln),
                mode="lines",
                name=ln.name,
                opacity=opacity,
                line={"color": colour, "dash": dash, "width": width},
                hovertemplate=hover_lines(ln.name, "%{x:.5g} rpm, %{y:.5g} Hz"),
            )
        )
    if result.crossings:
        cs = result.crossings
        fig.add_trace(
            go.Scatter(
                x=[c.rpm for c in cs],
                y=[c.frequency_hz for c in cs],
                mode="markers",
                name="crossings (size: strain energy in the line)",
                marker={
                    "size": [6 + 18 * c.energy_fraction for c in cs],
                    "color": "rgba(0,0,0,0)",
                    "line": {"color": "#d62728", "width": 1.5},
                },
                text=[
                    f"{c.line} x mode {c.mode} ({c.label})<br>{c.rpm:.5g} rpm, "
                    f"{c.frequency_hz:.5g} Hz<br>{100 * c.energy_fraction:.0f} % of the mode's "
                    "strain energy in the line"
                    for c in cs
                ],
                hovertemplate=hover_lines("%{text}"),
            )
        )
        for share in (1.0, 0.5, 0.1):  # the size key: markers off the plotted range
            fig.add_trace(
                go.Scatter(
                    x=[None],
                    y=[None],
                    mode="markers",
                    name=f"  {share:.0%} of the mode's energy",
                    marker={
                        "size": 6 + 18 * share,
                        "color": "rgba(0,0,0,0)",
                        "line": {"color": "#d62728", "width": 1.5},
                    },
                    hoverinfo="skip",
                )
            )
    note = " (carrier frame, at speed)" if result.gyroscopic else " (modes at rest)"
    return frame(fig, f"{result.train}: interference diagram{note}", 560,
                 f"speed of {result.input} (rpm)", "frequency (Hz)",
                 xaxis={"range": [n[0], n[-1]]}, yaxis={"range": [0, fmax]})  # fmt: skip


def spectra(title, curves, ylabel, peaks=()):
    """Magnitudes against frequency, log-log, one styled curve each, the peaks marked.

    Parameters
    ----------
    title : str
    curves : dict of str to (ndarray, ndarray)
        ``{name: (frequency_hz, magnitude)}``.
    ylabel : str
        With its unit.
    peaks : iterable of (name, frequency_hz, value)

    Returns
    -------
    plotly.graph_objects.Figure
    """
    go = _go()
    fig = go.Figure()
    for i, (name, (f, y)) in enumerate(curves.items()):
        template = hover_lines(name, "%{x:.5g} Hz: %{y:.4g}")
        fig.add_trace(_curve(go, f, y, name, curve_style(i, len(f)), template))
    peaks = list(peaks)
    if peaks:
        fig.add_trace(
            go.Scatter(
                x=[p[1] for p in peaks],
                y=[p[2] for p in peaks],
                mode="markers",
                name="peaks",
                marker={"symbol": "x", "size": 9, "color": "black"},
                text=[p[0] for p in peaks],
                hovertemplate=hover_lines("peak of %{text}", "%{x:.5g} Hz: %{y:.4g}"),
            )
        )
    return frame(fig, title, 480, "frequency (Hz)", ylabel, xaxis={"type": "log"},
                 yaxis={"type": "log", "exponentformat": "power"})  # fmt: skip


def order_label(order) -> str:
    """A legend name of a per-order table's key: ``order 3``, a source's own name, or
    the ``total`` (the orders' power sum).

    Parameters
    ----------
    order : int or str

    Returns
    -------
    str
    """
    if order == "total":
        return "total (power sum)"
    return f"order {order}" if isinstance(order, int) else str(order)


def runup_orders(result, component: str, table: dict, unit: str):
    """One force's amplitude per order (and in total) against the input speed.

    Parameters
    ----------
    result : RunupResult
    component : str
        The mesh or bearing.
    table : dict
        ``{order: array, ..., "total": array}`` of that component.
    unit : str

    Returns
    -------
    plotly.graph_objects.Figure
    """
    go = _go()
    n = result.speeds_rpm
    fig = go.Figure()
    for i, (order, y) in enumerate(table.items()):
        name = order_label(order)
        style = curve_style(i, len(n))
        if order == "total":
            style["line"] = {"color": "black", "width": 2.5, "dash": "solid"}
            style["marker"]["color"] = "black"
        template = hover_lines(name, f"%{{x:.5g}} rpm: %{{y:.4g}} {unit}")
        fig.add_trace(_curve(go, n, np.asarray(y), name, style, template))
    return frame(fig, f"{result.train}: {component}, dynamic force per order", 420,
                 f"speed of {result.input} (rpm)", f"dynamic force amplitude ({unit})",
                 yaxis={"type": "log", "exponentformat": "power"})  # fmt: skip


def runup_map(result, unit: str):
    """Every excitation's frequency against the input speed, coloured by its total
    mesh force ``sqrt(sum_m |F_m|^2)`` (log colour scale), hover giving the values.

    Parameters
    ----------
    result : RunupResult
    unit : str

    Returns
    -------
    plotly.graph_objects.Figure
    """
    go = _go()
    n = result.speeds_rpm
    xs, ys, level, text = [], [], [], []
    for c in result.components:
        lv = np.sqrt(sum(np.asarray(v) ** 2 for v in c.mesh_force.values()))
        keep = lv > 0
        xs += list(n[keep])
        ys += list(np.asarray(c.frequency_hz)[keep])
        level += list(lv[keep])
        text += [c.name] * int(keep.sum())
    level = np.asarray(level, dtype=float)
    fig = go.Figure()
    if level.size:
        floor = level.max() * 1e-4
        fig.add_trace(
            go.Scatter(
                x=xs,
                y=ys,
                mode="markers",
                name="excitations",
                text=text,
                customdata=level,
                marker={
                    "color": np.log10(np.maximum(level, floor)),
                    "colorscale": "Viridis",
                    "size": 6,
                    "colorbar": {"title": {"text": f"log10 mesh force ({unit})"}},
                },
                hovertemplate=hover_lines(
                    "%{text}", "%{x:.5g} rpm, %{y:.5g} Hz",
                    f"total mesh force %{{customdata:.4g}} {unit}",
                ),  # fmt: skip
            )
        )
    return frame(fig, f"{result.train}: run-up map (colour: total dynamic mesh force)", 460,
                 f"speed of {result.input} (rpm)", "excitation frequency (Hz)",
                 showlegend=True)  # fmt: skip


def stability(result):
    """The largest Floquet multiplier modulus against speed, ``|mu| = 1`` dashed and the
    unstable regions shaded, each named in its hover.

    Parameters
    ----------
    result : Stability

    Returns
    -------
    plotly.graph_objects.Figure
    """
    go = _go()
    n = result.speeds_rpm
    fig = go.Figure()
    fig.add_trace(
        go.Scatter(
            x=n,
            y=result.max_multiplier,
            mode="lines",
            name="largest |mu|",
            line={"color": "black"},
            hovertemplate=hover_lines("%{x:.5g} rpm: |mu| = %{y:.5g}"),
        )
    )
    fig.add_trace(
        go.Scatter(
            x=[n[0], n[-1]],
            y=[1, 1],
            mode="lines",
            name="|mu| = 1",
            line={"color": "grey", "dash": "dash"},
            hoverinfo="skip",
        )
    )
    top = float(np.max(result.max_multiplier))
    for i, r in enumerate(result.regions):
        fig.add_trace(
            go.Scatter(
                x=[r.rpm_from, r.rpm_to, r.rpm_to, r.rpm_from, r.rpm_from],
                y=[0, 0, top, top, 0],
                fill="toself",
                mode="lines",
                line={"width": 0},
                fillcolor="rgba(214,39,40,0.2)",
                name="unstable" if i == 0 else r.text(),
                legendgroup="unstable",
                showlegend=i == 0,
                text=r.text(),
                hovertemplate=hover_lines(
                    f"unstable: {r.text()}", f"{r.rpm_from:.5g}-{r.rpm_to:.5g} rpm"
                ),
            )
        )
    damp = "element damping" if result.damping is None else f"zeta = {result.damping:g}"
    return frame(fig, f"{result.train}: parametric stability ({damp})", 420,
                 f"speed of {result.input} (rpm)", "largest Floquet multiplier |mu| (1)")


def curves(title: str, named: dict, x: str, y: str, template: str, *, log_y: bool = False):
    """Plain overlaid curves against one abscissa (a transmission error over the mesh
    cycle, a sound level against speed), one styled curve each.

    Parameters
    ----------
    title : str
    named : dict of str to (ndarray, ndarray)
        ``{name: (x, y)}``.
    x, y : str
        The axis titles, each with its unit.
    template : str
        The hover line of a point (plotly's ``%{x}``, ``%{y}`` fields).
    log_y : bool
        A logarithmic ordinate.

    Returns
    -------
    plotly.graph_objects.Figure
    """
    go = _go()
    fig = go.Figure()
    for i, (name, (xs, ys)) in enumerate(named.items()):
        style = curve_style(i, len(xs))
        fig.add_trace(_curve(go, xs, np.asarray(ys), name, style, hover_lines(name, template)))
    yaxis = {"type": "log", "exponentformat": "power"} if log_y else None
    # a legend even for one curve: the reader is told what the curve is
    return frame(fig, title, 420, x, y, yaxis=yaxis, showlegend=True)
