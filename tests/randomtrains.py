"""Random trains for tests: chains, branches and compound shafts, built through the
public API only. Gears are steel disks (radius 10-150 mm, face 10-40 mm) so mass,
inertia and radius stay physically consistent while spreading over two to four
decades; stiffnesses spread over two decades each. (Random values that no gear has,
e.g. 1e-5 kg m^2 with a 3 m radius, make eigenproblems ill-conditioned enough that
double precision, not the method, decides the result.)"""

import numpy as np

import geartrain as gt


def random_train(seed: int, n_gears: int | None = None, angles: bool = True, ground: bool = False):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 7)) if n_gears is None else n_gears
    t = gt.GearTrain(f"random-{seed}")
    t.add_inertia("motor", inertia=10 ** rng.uniform(-3, -1))
    names = [f"g{i}" for i in range(n)]
    for name in names:
        kind = rng.choice(["compliant", "compliant", "compliant", "rigid"])
        bearing = "rigid" if kind == "rigid" else tuple(10 ** rng.uniform(7, 9, size=2))
        radius = rng.uniform(0.01, 0.15)
        mass = 7800 * np.pi * radius**2 * rng.uniform(0.01, 0.04)
        t.add_gear(
            name,
            mass=mass,
            inertia=mass * radius**2 / 2,
            base_radius=radius * 0.94,
            bearing=bearing,
        )
    t.add_inertia("load", inertia=10 ** rng.uniform(-3, -1))
    t.add_shaft("motor", names[0], stiffness=10 ** rng.uniform(2, 4))
    for i in range(1, n):
        # join to a random earlier gear (branches) or the previous one (chain)
        j = i - 1 if rng.random() < 0.6 else int(rng.integers(0, i))
        a, b = names[j], names[i]
        if rng.random() < 0.25:
            t.add_shaft(a, b, stiffness=10 ** rng.uniform(3, 5))  # compound shaft
        else:
            t.add_mesh(
                a,
                b,
                stiffness=10 ** rng.uniform(7.5, 9),
                angle=float(rng.uniform(-180, 180)) if angles else 0.0,
                ste=10 ** rng.uniform(-6, -4),
                friction=float(rng.uniform(0, 0.2)),
            )
    t.add_shaft(names[-1], "load", stiffness=10 ** rng.uniform(2, 4))
    if ground:
        t.add_shaft("load", stiffness=10 ** rng.uniform(2, 3))
    if not t.meshes:  # every random train has at least one mesh
        t.add_gear("extra", mass=0.6, inertia=7.5e-4, base_radius=0.047, bearing=(1e8, 1e8))
        t.add_mesh(names[0], "extra", stiffness=1e8, ste=1e-5, friction=0.05)
    return t
