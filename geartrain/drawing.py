"""Drawings of a train: its topology, and mode shapes in the style of thesis Figs. 3.1-3.3.

Layout: the first body sits at the origin; a meshing gear sits at the sum of the base
radii from its partner, along the mesh angle (every thesis mesh: to the right); a body
on the same shaft is drawn one row lower, joined by a dashed line. Inertia nodes are
squares. In a mode drawing each gear is a circle with a radius line, grey at rest and
coloured when displaced; the shape is scaled so that its dominant motion (largest of
``|x|``, ``|y|``, ``|r theta|``) is 1, drawn as a third of the largest radius (and a
rotation of 1 as 45 degrees).
"""

from __future__ import annotations

import math

import numpy as np

from .plotting import _pyplot


def layout(train) -> dict[str, tuple[float, float]]:
    """Drawing positions of every body."""
    g = train.graph
    size = {n: g.nodes[n].get("base_radius", 0.0) for n in train.bodies}
    big = max([r for r in size.values() if r > 0] or [1.0])
    for n in train.inertias:
        size[n] = 0.35 * big
    pos: dict[str, tuple[float, float]] = {}
    undirected = g.to_undirected(as_view=True)
    for start in train.bodies:
        if start in pos:
            continue
        pos[start] = (len(pos) * 3.0 * big, 0.0)
        stack = [start]
        while stack:
            a = stack.pop()
            for b in undirected.neighbors(a):
                if b in pos or b == "ground":
                    continue
                d = g.edges[a, b] if g.has_edge(a, b) else g.edges[b, a]
                x, y = pos[a]
                if d["kind"] == "mesh":
                    sign = 1.0 if g.has_edge(a, b) else -1.0
                    psi = math.radians(d["angle"])
                    dist = size[a] + size[b]
                    pos[b] = (x + sign * dist * math.cos(psi), y + sign * dist * math.sin(psi))
                else:
                    pos[b] = (x, y - 2.6 * big)
                stack.append(b)
    return pos


def _body(ax, centre, radius, kind, angle, style):
    plt = _pyplot()
    x, y = centre
    if kind == "inertia":
        ax.add_patch(
            plt.Rectangle((x - radius, y - radius), 2 * radius, 2 * radius, fill=False, **style)
        )
    else:
        ax.add_patch(plt.Circle(centre, radius, fill=False, **style))
    ax.plot([x, x + radius * math.cos(angle)], [y, y + radius * math.sin(angle)], **style)


def plot_topology(train, ax=None, path=None):
    """Gears (circles), inertias (squares), meshes (solid) and shafts (dashed)."""
    plt = _pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 4), layout="constrained")
    pos = layout(train)
    g = train.graph
    big = max([g.nodes[n].get("base_radius", 0) for n in train.bodies] or [1.0]) or 1.0
    for n in train.bodies:
        kind = g.nodes[n]["kind"]
        r = g.nodes[n]["base_radius"] if kind == "gear" else 0.35 * big
        _body(ax, pos[n], r, kind, math.pi / 2, {"color": "k", "lw": 1.2})
        ax.annotate(n, pos[n], ha="center", va="center", fontsize=9)
    for a, b, d in train.graph.edges(data=True):
        if b == "ground":
            x, y = pos[a]
            ax.plot([x, x], [y, y - 1.2 * big], "k:", lw=1)
            ax.plot([x - 0.3 * big, x + 0.3 * big], [y - 1.2 * big] * 2, "k-", lw=2)
            continue
        style = "-" if d["kind"] == "mesh" else "--"
        (x0, y0), (x1, y1) = pos[a], pos[b]
        ax.plot([x0, x1], [y0, y1], style, color="tab:blue", lw=1)
        ax.annotate(d["name"], ((x0 + x1) / 2, (y0 + y1) / 2), fontsize=7, color="tab:blue")
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()
    ax.set_title(f"{train.name}: topology (meshes solid, shafts dashed)")
    if path is not None:
        ax.figure.savefig(path, dpi=120)
        plt.close(ax.figure)
    return ax


def plot_mode(train, modes, r: int, ax=None, label: str | None = None):
    """One mode shape: rest (grey) and displaced (coloured) positions of every body."""
    plt = _pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3.5), layout="constrained")
    g = train.graph
    pos = layout(train)
    big = max([g.nodes[n].get("base_radius", 0) for n in train.bodies] or [1.0]) or 1.0
    phi = dict(zip(modes.dofs, modes.shapes[:, r]))
    radius = {
        n: g.nodes[n]["base_radius"] if g.nodes[n]["kind"] == "gear" else 0.35 * big
        for n in train.bodies
    }
    motion = [abs(phi.get(f"{n}.{c}", 0.0)) for n in train.bodies for c in "xy"]
    motion += [abs(phi[f"{n}.theta"]) * radius[n] for n in train.bodies]
    scale = 1.0 / max(max(motion), 1e-300)
    for n in train.bodies:
        kind = g.nodes[n]["kind"]
        _body(ax, pos[n], radius[n], kind, math.pi / 2, {"color": "0.75", "lw": 1})
        dx = scale * phi.get(f"{n}.x", 0.0) * big / 3
        dy = scale * phi.get(f"{n}.y", 0.0) * big / 3
        turn = scale * phi[f"{n}.theta"] * radius[n] * math.pi / 4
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
    ax.set_title(f"mode {r + 1}: {f:.1f} Hz" + (f"\n{label}" if label else ""), fontsize=9)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_axis_off()
    return ax


def plot_modes(train, path=None, modes=None, columns: int = 3):
    """Every mode of ``train`` in a grid, each titled with its frequency and label."""
    from .labels import label_modes

    plt = _pyplot()
    modes = train.modes() if modes is None else modes
    labels = label_modes(train, modes)
    n = len(modes)
    rows = int(np.ceil(n / columns))
    fig, axes = plt.subplots(
        rows, columns, figsize=(4.2 * columns, 2.8 * rows), layout="constrained"
    )
    for r, ax in enumerate(np.ravel(axes)):
        if r < n:
            plot_mode(train, modes, r, ax, labels[r].text)
        else:
            ax.set_axis_off()
    fig.suptitle(f"{train.name}: mode shapes (grey: at rest)")
    if path is not None:
        fig.savefig(path, dpi=110)
        plt.close(fig)
    return fig
