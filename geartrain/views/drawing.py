"""Drawings of a train: its topology, and mode shapes in the style of thesis Figs. 3.1-3.3.

Layout: the first body sits at the origin; a meshing gear sits at the sum of the base
radii from its partner, along the mesh angle (every thesis mesh: to the right); a body
on the same shaft is drawn one row lower, joined by a dashed line. Inertia nodes are
squares. In a mode drawing each gear is a circle with a radius line, grey at rest and
coloured when displaced; the shape is scaled so that its dominant motion (largest of
``|x|``, ``|y|``, ``|r theta|``) is 1, drawn as a third of the largest radius (and a
rotation of 1 as 45 degrees).

A planetary set (:mod:`geartrain.model.sets`) is placed whole, where the rule
above puts the first of its bodies reached: sun, ring and carrier at the set's centre,
planet n at ``r_c (cos psi_n, sin psi_n)`` from it, ``psi_n`` its pin's angle.

Gears and rings with a ``position`` (design data) sit there, and the rule above places
the rest from them. The topology drawing then adds, for a positioned gear with design
data, its pitch (reference) circle, dashed; the body's circle is its base circle; and
a mesh between positioned gears is drawn as its line of action, the segment between
the base circles' points of tangency, instead of the line of centres. A train without
positions is drawn as before.
"""

from __future__ import annotations

import math

import numpy as np

from geartrain.analysis.labels import label_modes
from geartrain.components import GROUND, KINDS
from geartrain.model.sets import find_sets
from geartrain.model.sizes import radii
from geartrain.quantities.values import from_si
from geartrain.views.plotting import _pyplot, declutter, save_figure, set_title
from geartrain.views.side_view import COAXIAL, beam_nodes, beams, draw_side, drawing_radii, is_3d


def _shape(train, n: str) -> str:
    return KINDS[train.body(n)["kind"]].draw_shape


def positions(train) -> dict[str, tuple[float, float]]:
    """The bodies given a ``position`` (design data), at it, in the train's length unit
    (design data are stored in SI, the radii drawn beside them in the train's system)."""
    out = {}
    for n in train.bodies:
        p = (train.body(n).get("design") or {}).get("position")
        if p is not None:
            out[n] = (_length(train, p[0]), _length(train, p[1]))
    return out


def _length(train, x_si: float) -> float:
    """A length of the design data or derived geometry (SI) in the train's system."""
    return float(from_si(float(x_si), "length", train.units))


def layout(train) -> dict[str, tuple[float, float]]:
    """Drawing positions of every body: a positioned body at its ``position``."""
    size = radii(train)
    big = max(size.values())
    given = positions(train)
    pos: dict[str, tuple[float, float]] = dict(given)
    neighbours: dict[str, list] = {n: [] for n in train.bodies}
    coaxial = COAXIAL if is_3d(train) else ()  # a beam's nodes, a body on one: one axis
    for e in train.elements():
        a, b = e.ends[0], e.ends[1]
        if GROUND in (a, b):
            continue
        loa = KINDS[e.kind].line_of_action
        psi = "axis" if e.kind in coaxial else (math.radians(e.attrs[loa]) if loa else None)
        neighbours[a].append((b, psi, 1.0))
        neighbours[b].append((a, psi, -1.0))
    sets = {}
    for s in find_sets(train):
        for b in s.bodies:
            sets.setdefault(b, s)  # a body of two sets goes with the first

    def place(b, at) -> list[str]:
        """Put ``b`` at ``at``, and the rest of its set around it; the bodies placed."""
        s = sets.get(b)
        if s is None:
            pos[b] = at
            return [b]
        off = s.offsets()
        anchor = next((n for n in s.bodies if n in given), b)  # a positioned member
        at = given.get(anchor, at)
        cx, cy = at[0] - off[anchor][0], at[1] - off[anchor][1]
        placed = [n for n in s.bodies if n not in pos]
        for n in placed:
            pos[n] = (cx + off[n][0], cy + off[n][1])
        return placed

    def grow(stack: list[str]) -> None:
        while stack:
            a = stack.pop()
            for b, psi, sign in neighbours[a]:
                if b in pos:
                    continue
                x, y = pos[a]
                if psi == "axis":  # on one shaft axis (3-D): one centre
                    at = (x, y)
                elif psi is not None:  # meshing bodies sit one sum of radii apart on the LOA
                    dist = size[a] + size[b]
                    at = (x + sign * dist * math.cos(psi), y + sign * dist * math.sin(psi))
                elif a in given:  # beside a positioned gear: the rows are its layout's
                    at = (x + 2.6 * big, y)
                else:  # coaxial bodies (a shaft) or a support: one row lower
                    at = (x, y - 2.6 * big)
                stack.extend(place(b, at))

    grow(list(pos))  # from the positioned bodies (none: nothing)
    for start in train.bodies:
        if start in pos:
            continue
        grow(place(start, (len(pos) * 3.0 * big, 0.0)))
    return pos


def _loa_segment(train, e, pos):
    """The line of action of a mesh between positioned gears: its ends, the points
    where it touches the base circles (or None for other elements)."""
    geometry = e.attrs.get("geometry") or {}
    if "loa_angle" not in geometry:
        return None
    psi = math.radians(geometry["loa_angle"])
    n = np.array([math.cos(psi), math.sin(psi)])
    p = np.array([_length(train, c) for c in geometry["pitch_point"]])
    ends = []
    for b in e.ends[:2]:
        o = np.array(pos[b])
        ends.append(tuple(float(c) for c in p + float((o - p) @ n) * n))
    return ends


def _body(ax, centre, radius, shape, angle, style):
    plt = _pyplot()
    x, y = centre
    if shape == "square":
        ax.add_patch(
            plt.Rectangle((x - radius, y - radius), 2 * radius, 2 * radius, fill=False, **style)
        )
    else:
        ax.add_patch(plt.Circle(centre, radius, fill=False, **style))
    ax.plot([x, x + radius * math.cos(angle)], [y, y + radius * math.sin(angle)], **style)


def _radii(train) -> dict[str, float]:
    """Drawing radii: :func:`radii`, and a 3-D train's beam nodes and disks sized."""
    radius = radii(train)
    return drawing_radii(train, radius) if is_3d(train) else radius


def plot_topology(train, ax=None, path=None, overwrite: bool = False):
    """Gears (circles), inertias (squares), meshes (solid) and shafts (dashed); a 3-D
    train in two views, its end view (x-y, as a planar train) beside its side view along
    the shaft axis (:mod:`geartrain.views.side_view`).

    Parameters
    ----------
    train : GearTrain
    ax : matplotlib Axes, optional
        Drawn into (a 3-D train: the end view; its side view needs a figure of its own).
    path : str or Path, optional
        Write the figure there (atomically), then close it.
    overwrite : bool

    Returns
    -------
    matplotlib Axes
        The end view.
    """
    plt = _pyplot()
    side = None
    if ax is None and is_3d(train):
        _, (ax, side) = plt.subplots(1, 2, figsize=(12, 4.5), layout="constrained",
                                     width_ratios=(1, 1.4))  # fmt: skip
    elif ax is None:
        _, ax = plt.subplots(figsize=(8, 4), layout="constrained")
    pos = layout(train)
    placed = positions(train)
    radius = _radii(train)
    big = max(radius.values())
    on_beam = beam_nodes(train)  # drawn as their shaft's circle, named by the shaft
    for beam in beams(train).values():
        centre, r = pos[beam.nodes[0]], max(radius[n] for n in beam.nodes)
        _body(ax, centre, r, "circle", math.pi / 2, {"color": "0.3", "lw": 1.0})
    smallest: dict[tuple, float] = {}  # at each centre, the smallest body's radius
    for n in train.bodies:
        smallest[pos[n]] = min(radius[n], smallest.get(pos[n], math.inf))
    labels = []  # every name, moved apart once drawn (declutter)
    for name, beam in beams(train).items():
        labels.append(ax.annotate(name, pos[beam.nodes[0]], xytext=(0, 0), fontsize=9,
                                  textcoords="offset points", ha="center"))  # fmt: skip
    for n in train.bodies:
        if n in on_beam:
            continue
        _body(ax, pos[n], radius[n], _shape(train, n), math.pi / 2, {"color": "k", "lw": 1.2})
        x, y = pos[n]
        inner = radius[n] > smallest[pos[n]]  # round a smaller body: named on its rim
        labels.append(ax.annotate(
            n, (x, y + radius[n]) if inner else (x, y), xytext=(0, 0),
            textcoords="offset points", ha="center", va="bottom" if inner else "center",
            fontsize=9,
        ))  # fmt: skip
        pitch = (train.body(n).get("geometry") or {}).get("reference_diameter")
        if n in placed and pitch:
            r = _length(train, pitch) / 2
            ax.add_patch(plt.Circle(pos[n], r, fill=False, ls="--", color="0.5", lw=0.8))
    names_at: dict[tuple, int] = {}
    for e in train.elements():
        a, b = e.ends[0], e.ends[1]
        k = KINDS[e.kind]
        if b == GROUND:
            if k.family == "bending":  # supports are drawn with the bodies' own rings
                continue
            x, y = pos[a]
            ax.plot([x, x], [y, y - 1.2 * big], "k:", lw=1)
            ax.plot([x - 0.3 * big, x + 0.3 * big], [y - 1.2 * big] * 2, "k-", lw=2)
            continue
        if is_3d(train) and e.kind in COAXIAL:  # on one axis: shown in the side view
            continue
        style = "-" if k.line_of_action else "--"
        loa = _loa_segment(train, e, pos) if k.line_of_action else None
        (x0, y0), (x1, y1) = (pos[a], pos[b]) if loa is None else loa
        ax.plot([x0, x1], [y0, y1], style, color="tab:blue", lw=1)
        mid = ((x0 + x1) / 2, (y0 + y1) / 2)
        k = names_at[mid] = names_at.get(mid, -1) + 1  # several elements on one segment
        labels.append(ax.annotate(
            e.name, mid, xytext=(0, -8 * k), textcoords="offset points", fontsize=7,
            color="tab:blue",
        ))  # fmt: skip
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()
    view = ", end view" if side is not None else ""
    set_title(ax, f"{train.name}: topology{view} (meshes solid, shafts dashed)")
    if side is not None:  # drawn first: the layout settles before the names move
        draw_side(train, side, pos, radius, big=big)
        set_title(side, "side view from +x (beams: nodes; gears, disks: bars; bearings: "
                  "supports)", fontsize=9)  # fmt: skip
    declutter(ax, labels)  # the bodies' names first: they keep their places
    if path is not None:
        save_figure(ax.figure, path, dpi=120, overwrite=overwrite)
    return ax


def plot_mode(train, modes, r: int, ax=None, label: str | None = None, side=None):
    """One mode shape: rest (grey) and displaced (coloured) positions of every body; a
    3-D train's end view in ``ax`` and, given ``side`` axes, its side view there.

    Parameters
    ----------
    train : GearTrain
    modes : Modes
    r : int
        The mode's index.
    ax : matplotlib Axes, optional
    label : str, optional
        Its label, under the frequency in the title.
    side : matplotlib Axes, optional
        A 3-D train's side view (the beams' deflection lines) drawn there.

    Returns
    -------
    matplotlib Axes
    """
    plt = _pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3.5), layout="constrained")
    pos = layout(train)
    radius = _radii(train)
    big = max(radius.values())
    phi = dict(zip(modes.dofs, modes.shapes[:, r]))
    across = "xyz" if is_3d(train) else "xy"
    motion = [abs(phi.get(f"{n}.{c}", 0.0)) for n in train.bodies for c in across]
    motion += [abs(phi.get(f"{n}.theta", 0.0)) * radius[n] for n in train.bodies]
    scale = 1.0 / max(max(motion), 1e-300)
    on_beam = beam_nodes(train)
    for beam in beams(train).values():  # the shaft's section, moved by its nodes'
        x, y = pos[beam.nodes[0]]
        rb = max(radius[n] for n in beam.nodes)
        _body(ax, (x, y), rb, "circle", math.pi / 2, {"color": "0.75", "lw": 1})
        for n in beam.nodes:
            dx, dy = (scale * phi.get(f"{n}.{c}", 0.0) * big / 3 for c in "xy")
            turn = scale * phi.get(f"{n}.theta", 0.0) * rb * math.pi / 4
            _body(ax, (x + dx, y + dy), rb, "circle", math.pi / 2 + turn,
                  {"color": "tab:red", "lw": 0.8})  # fmt: skip
    for n in train.bodies:
        if n in on_beam:
            continue
        kind = _shape(train, n)
        _body(ax, pos[n], radius[n], kind, math.pi / 2, {"color": "0.75", "lw": 1})
        dx = scale * phi.get(f"{n}.x", 0.0) * big / 3
        dy = scale * phi.get(f"{n}.y", 0.0) * big / 3
        turn = scale * phi.get(f"{n}.theta", 0.0) * radius[n] * math.pi / 4
        x, y = pos[n]
        _body(
            ax,
            (x + dx, y + dy),
            radius[n],
            kind,
            math.pi / 2 + turn,
            {"color": "tab:red", "lw": 1.4},
        )
    f = modes.frequencies_hz[r]
    set_title(ax, f"mode {r + 1}: {f:.1f} Hz" + (f"\n{label}" if label else ""), fontsize=9)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()
    if side is not None and is_3d(train):
        draw_side(train, side, pos, radius, shape=phi, scale=scale, big=big)
        side.xaxis.label.set_fontsize(7)
        side.yaxis.label.set_fontsize(7)
        side.tick_params(labelsize=6)
        set_title(side, "side view (y solid, x dashed)", fontsize=8)
    return ax


def plot_modes(train, path=None, modes=None, columns: int = 3, overwrite: bool = False):
    """Every mode of ``train`` in a grid, each titled with its frequency and label; a
    3-D train's modes each as its end view beside its side view.

    Parameters
    ----------
    train : GearTrain
    path : str or Path, optional
        Write the figure there (atomically), then close it.
    modes : Modes, optional
        Default ``train.modes()``.
    columns : int
        Modes per row.
    overwrite : bool

    Returns
    -------
    matplotlib Figure
    """
    plt = _pyplot()
    modes = train.modes() if modes is None else modes
    labels = label_modes(train, modes)
    n = len(modes)
    rows = int(np.ceil(n / columns))
    three = is_3d(train)
    per = 2 if three else 1
    fig, axes = plt.subplots(
        rows, columns * per, figsize=(4.2 * columns * per, 2.8 * rows), layout="constrained",
        squeeze=False,
    )  # fmt: skip
    for r in range(rows * columns):
        ax = axes[r // columns, per * (r % columns)]
        side = axes[r // columns, per * (r % columns) + 1] if three else None
        if r < n:
            plot_mode(train, modes, r, ax, labels[r].text, side=side)
        else:
            ax.set_axis_off()
            if side is not None:
                side.set_axis_off()
    fig.suptitle(f"{train.name}: mode shapes (grey: at rest)", wrap=True)
    if path is not None:
        save_figure(fig, path, dpi=110, overwrite=overwrite)
    return fig
