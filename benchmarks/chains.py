"""A chain of N identical spur stages for scaling benchmarks (public API only)."""

import geartrain as gt


def chain(n_gears: int) -> gt.GearTrain:
    t = gt.GearTrain(f"chain-{n_gears}")
    t.add_inertia("motor", inertia=1.2e-3)
    for i in range(n_gears):
        small = i % 2 == 0
        t.add_gear(
            f"g{i}",
            mass=5.5e-3 if small else 10.6e-3,
            inertia=5.3e-3 if small else 19.5e-3,
            base_radius=1.39 if small else 1.92,
            bearing=(82e4 * (1 + 0.01 * (i % 7)), 73.8e4),
        )
        if i:
            t.add_mesh(
                f"g{i - 1}",
                f"g{i}",
                stiffness=2.77e6 * (1 - 0.002 * (i % 11)),
                ste=50e-6,
                friction=0.03,
            )
    t.add_inertia("load", inertia=1.2e-3)
    t.add_shaft("motor", "g0", stiffness=7.09)
    t.add_shaft(f"g{n_gears - 1}", "load", stiffness=10.08)
    return t
