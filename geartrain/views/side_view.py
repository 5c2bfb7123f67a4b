"""The side view of a 3-D train (``docs/three_d.md``, *Drawings*): the train projected
on the y-z plane, the shaft axis ``z`` across and ``y`` up, as it is seen from ``+x``.

A beam shaft is a line through its nodes (dots) at their stations ``z`` (the beam's
node coordinates, :class:`geartrain.quantities.beams.Beam`), at the height ``y`` of its
axis in the end view; a gear or disk on a node is a bar across the shaft at the node's
station, as tall as its drawing diameter; a body on no beam stands at ``z = 0``; a
bearing is a support (a triangle on a ground line) under its body. In a mode drawing
the beam's nodes move by their ``y`` (solid) and ``x`` (dashed) deflections, scaled as
the end view's (the dominant motion drawn as a third of the largest radius).
"""

from __future__ import annotations

import math

import numpy as np

from geartrain.components import GROUND, KINDS
from geartrain.model.beam_shafts import parsed
from geartrain.numeric.dimension import dimension_of
from geartrain.quantities.units import unit_of

#: Kinds whose two ends share one axis in a 3-D train: the end view puts them on one
#: centre, and the side view shows them along it.
COAXIAL = ("beam", "joint")


def is_3d(train) -> bool:
    """Whether ``train`` is a 3-D train (drawn with a side view)."""
    return dimension_of(train) == "3d"


def beams(train) -> dict:
    """The train's beam shafts, parsed (nodes and their stations ``z``), by name."""
    return parsed(train) if is_3d(train) else {}


def stations(train) -> dict[str, float]:
    """``{body: z}``: each beam node at its station, a body on a node at the node's;
    every other body at 0 (the train's length unit)."""
    z = {n: 0.0 for n in train.bodies}
    for beam in beams(train).values():
        for node, at in zip(beam.nodes, beam.z):
            z[node] = float(at)
    node_of = _on_nodes(train)
    for body, node in node_of.items():
        z[body] = z[node]
    return z


def _on_nodes(train) -> dict[str, str]:
    """``{body: beam node}`` of the bodies joined to a node (``at = "s.n2"``)."""
    nodes = {n for b in beams(train).values() for n in b.nodes}
    out = {}
    for e in train.elements():
        if e.kind == "joint":
            a, b = e.ends[0], e.ends[1]
            if b in nodes and a not in nodes:
                out[a] = b
            elif a in nodes and b not in nodes:
                out[b] = a
    return out


def drawing_radii(train, radius: dict[str, float]) -> dict[str, float]:
    """The drawing radius of every body of a 3-D train: ``radius`` (the planar rule,
    :func:`geartrain.model.sizes.radii`) but for a beam node, the shaft's outer radius
    there, and a body without a drawing radius of its kind that has a mass and a polar
    inertia (a disk), that of a uniform disk of both, ``sqrt(2 I_p / m)``."""
    out = dict(radius)
    for n in train.bodies:
        d = train.body(n)
        if KINDS[d["kind"]].draw_radius is None and d.get("mass") and d.get("inertia"):
            out[n] = math.sqrt(2.0 * float(d["inertia"]) / float(d["mass"]))
    for beam in beams(train).values():
        outer = np.asarray(beam.outer_diameter, float) / 2
        for i, node in enumerate(beam.nodes):
            near = outer[max(i - 1, 0) : i + 1]
            out[node] = float(near.max())
    return out


def beam_nodes(train) -> set[str]:
    """Every beam node of the train."""
    return {n for b in beams(train).values() for n in b.nodes}


def draw_side(train, ax, pos, radius, *, shape=None, scale: float = 0.0, big: float = 1.0):
    """Draw the side view of ``train`` into ``ax``.

    Parameters
    ----------
    train : GearTrain
        A 3-D train.
    ax : matplotlib Axes
    pos : dict of str to (float, float)
        The end view's centres (:func:`geartrain.views.drawing.layout`).
    radius : dict of str to float
        Drawing radii (:func:`drawing_radii`).
    shape : dict of str to float, optional
        A mode shape ``{dof: value}``: the beams drawn at rest (grey) and deflected.
    scale : float
        The mode shape's scale (its dominant motion to 1).
    big : float
        The largest drawing radius (a unit motion is drawn as ``big / 3``).

    Returns
    -------
    dict of str to ndarray
        ``{beam: the nodes' drawn (z, y) at rest}``, for the tests.
    """
    z = stations(train)
    on = set(_on_nodes(train))
    nodes = beam_nodes(train)
    rest = "0.6" if shape is not None else "k"
    drawn = {}
    for name, beam in beams(train).items():
        y0 = pos[beam.nodes[0]][1]
        zs = np.asarray(beam.z, float)
        ys = np.full_like(zs, y0)
        ax.plot(zs, ys, "-", color=rest, lw=1.6, marker="o", ms=3, label=f"beam {name}")
        drawn[name] = np.column_stack([zs, ys])
        ax.annotate(name, (zs[-1], y0), xytext=(4, 0), textcoords="offset points",
                    fontsize=8, va="center")  # fmt: skip
        if shape is not None:
            u = big / 3 * scale
            dy = np.array([shape.get(f"{n}.y", 0.0) for n in beam.nodes]) * u
            dx = np.array([shape.get(f"{n}.x", 0.0) for n in beam.nodes]) * u
            dz = np.array([shape.get(f"{n}.z", 0.0) for n in beam.nodes]) * u
            ax.plot(zs + dz, ys + dy, "-", color="tab:red", lw=1.4, marker="o", ms=3)
            ax.plot(zs + dz, ys + dx, "--", color="tab:blue", lw=1.0)
    for n in train.bodies:
        if n in nodes:
            continue
        x, y = pos[n]
        r = radius[n]
        colour = "k" if n in on or shape is None else "0.6"
        ax.plot([z[n], z[n]], [y - r, y + r], "-", color=colour, lw=3, solid_capstyle="butt")
        if shape is not None:
            u = big / 3 * scale
            dy, dz = shape.get(f"{n}.y", 0.0) * u, shape.get(f"{n}.z", 0.0) * u
            tilt = shape.get(f"{n}.theta_x", 0.0) * scale * math.pi / 4  # about x: in view
            # a rotation about +x turns +y towards +z: the bar's top moves to +z
            ends_z = [z[n] + dz - r * math.sin(tilt), z[n] + dz + r * math.sin(tilt)]
            ends_y = [y + dy - r * math.cos(tilt), y + dy + r * math.cos(tilt)]
            ax.plot(ends_z, ends_y, "-", color="tab:red", lw=2, solid_capstyle="butt")
    low = min((pos[n][1] - radius[n] for n in train.bodies), default=0.0)
    foot = 0.12 * big
    for e in train.elements():
        if GROUND not in e.ends[:2] or KINDS[e.kind].family != "bending":
            continue
        b = e.ends[0] if e.ends[1] == GROUND else e.ends[1]
        x, y = pos[b]
        top = y - (radius[b] if b in nodes else 0.0)
        zb = z[b]
        ax.plot([zb, zb - foot, zb + foot, zb], [top, top - 2 * foot, top - 2 * foot, top],
                "-", color="tab:green", lw=1)  # fmt: skip
        ax.plot([zb - 1.5 * foot, zb + 1.5 * foot], [top - 2 * foot] * 2, "-",
                color="tab:green", lw=2)  # fmt: skip
        low = min(low, top - 2 * foot)
    length = _length_unit(train)
    ax.set_xlabel(f"z, along the shaft axis ({length})")
    ax.set_ylabel(f"y ({length})")
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    return drawn


def _length_unit(train) -> str:
    return unit_of("length", train.units)
