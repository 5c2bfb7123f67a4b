"""The size of every body, as drawings show it and as mode shapes are read in lengths
(``r theta`` beside ``x`` and ``y``)."""

from __future__ import annotations

from geartrain.components import KINDS


def radii(train) -> dict[str, float]:
    """Drawing radius of every body: its kind's ``draw_radius`` field, or a third of the
    largest such radius for kinds without one (an inertia's square)."""
    own = {}
    for n in train.bodies:
        d = train.body(n)
        field = KINDS[d["kind"]].draw_radius
        own[n] = d[field] if field else None
    big = max([r for r in own.values() if r] or [1.0])
    return {n: (r if r else 0.35 * big) for n, r in own.items()}
