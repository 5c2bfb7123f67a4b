"""Hypothesis strategies: random gear trains (chains, branches, compound shafts).

Topologies are trees (each new gear meshes with, or shares a shaft with, one earlier
gear): a closed loop of external meshes locks rotation, which is a different train.
Gears are steel disks (radius 10-200 mm, face 10-50 mm), so mass (3 decades) and
inertia (5 decades) stay consistent with the radius; stiffnesses span 2-3 decades each.
"""

import math

from hypothesis import strategies as st

import geartrain as gt

RADIUS = st.floats(0.01, 0.2)
FACE = st.floats(0.01, 0.05)
LOG = lambda lo, hi: st.floats(lo, hi).map(lambda e: 10.0**e)  # noqa: E731


@st.composite
def trains(draw, isotropic: bool = False, max_gears: int = 7):
    n = draw(st.integers(2, max_gears))
    t = gt.GearTrain("hypothesis")
    names = [f"g{i}" for i in range(n)]
    for name in names:
        r, b = draw(RADIUS), draw(FACE)
        mass = 7800 * math.pi * r * r * b
        if draw(st.integers(0, 4)) == 0:
            bearing = "rigid"
        elif isotropic:
            k = draw(LOG(7, 9))
            bearing = (k, k)
        else:
            bearing = (draw(LOG(7, 9)), draw(LOG(7, 9)))
        t.add_gear(name, mass=mass, inertia=mass * r * r / 2, base_radius=0.94 * r, bearing=bearing)
    for i in range(1, n):
        j = draw(st.integers(0, i - 1))
        if draw(st.integers(0, 3)) == 0:
            t.add_shaft(names[j], names[i], stiffness=draw(LOG(3, 6)))
        else:
            t.add_mesh(
                names[j],
                names[i],
                stiffness=draw(LOG(7, 9)),
                angle=draw(st.floats(-180, 180)),
                ste=draw(LOG(-6, -4)),
                friction=draw(st.floats(0, 0.2)),
            )
    for end, at in (("motor", names[0]), ("load", names[-1])):
        if draw(st.booleans()):
            t.add_inertia(end, inertia=draw(LOG(-3, -1)))
            t.add_shaft(end, at, stiffness=draw(LOG(3, 5)))
    if draw(st.integers(0, 3)) == 0:
        t.add_shaft(draw(st.sampled_from(t.bodies)), stiffness=draw(LOG(3, 5)))  # clamp
    return t
