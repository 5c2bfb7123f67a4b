"""
Two-stage helical reduction in 3-D
==================================

Three beam shafts, helical gears on their nodes, rolling bearings from geometry
(``docs/three_d.md``, *Beam shafts*; the bearings' ``geometry`` tables are what a train
file writes, ``geartrain.dumps(build())``).

Input shaft ``a`` carries pinion ``p1`` (21 teeth), intermediate shaft ``b`` the wheel
``w1`` (67) and pinion ``p2`` (23), output shaft ``c`` the wheel ``w2`` (71); normal
module 3 mm and 4 mm, helix angles 15 and 12 degrees. Each shaft is a steel beam of
``elements`` equal Timoshenko sections between two deep-groove ball bearings whose
5 x 5 stiffness is the Hertzian sum over their balls at the bearing's radial load
(:func:`geartrain.geometry.bearings.ball_bearing`) beside a preloaded thrust ball
bearing that holds the shaft axially and in tilt; a motor and a load inertia hang on torsional
couplings at the shaft ends. With 16 elements per shaft the train has 332 DOFs (306 of
them the beam nodes'; the gears' are eliminated by their rigid joints).

Run: python examples/helical_two_stage_3d.py
"""

from __future__ import annotations

import numpy as np

import geartrain as gt

STEEL = {"youngs_modulus": "211 GPa", "shear_modulus": "81.2 GPa", "density": "7810 kg/m^3"}


def bearing_geometry(radial_load: float, axial_preload: float) -> list[dict]:
    """A 6208-size deep-groove ball bearing (12 balls of 11.9 mm on a 60 mm pitch
    circle, 5 um interference) at ``radial_load`` N along y, beside a thrust ball
    bearing (14 balls of 9.5 mm on 70 mm) under ``axial_preload`` N: the bearing's
    ``geometry``, whose 5 x 5 Hertzian stiffnesses are summed (the radial one has no
    axial or tilt stiffness at zero contact angle; the thrust one no radial)."""
    radial = {"type": "ball", "balls": 12, "ball_diameter": "11.9 mm",
              "pitch_diameter": "60 mm", "clearance": -5e-6,
              "load": [0.0, radial_load, 0.0, 0.0, 0.0]}  # fmt: skip
    thrust = {"type": "thrust_ball", "balls": 14, "ball_diameter": "9.5 mm",
              "pitch_diameter": "70 mm", "load": [0.0, 0.0, axial_preload, 0.0, 0.0]}  # fmt: skip
    return [radial, thrust]


def build(elements: int = 16) -> gt.GearTrain:
    """The gearbox with ``elements`` beam sections per shaft.

    Parameters
    ----------
    elements : int
        Sections per shaft (even: the gears sit on nodes at a quarter and three
        quarters of the span).

    Returns
    -------
    GearTrain
    """
    t = gt.GearTrain("two-stage helical reduction, 3-D", dimension="3d")
    spans = {"a": (0.30, "45 mm"), "b": (0.36, "55 mm"), "c": (0.40, "70 mm")}
    for name, (length, dia) in spans.items():
        sec = {"length": f"{length / elements} m", "outer_diameter": dia}
        t.add_beam(name, material=STEEL, sections=[sec] * elements)
    q, h = elements // 4, 3 * elements // 4
    gears = {
        # name: (teeth, module, helix, face, position, node)
        "p1": (21, 3e-3, 15.0, 0.040, [0.0, 0.0], f"a.n{q}"),
        "w1": (67, 3e-3, -15.0, 0.040, None, f"b.n{q}"),
        "p2": (23, 4e-3, 12.0, 0.055, None, f"b.n{h}"),
        "w2": (71, 4e-3, -12.0, 0.055, None, f"c.n{h}"),
    }
    beta1, beta2 = np.radians(15.0), np.radians(12.0)
    a1 = 3e-3 * (21 + 67) / (2 * np.cos(beta1))
    a2 = 4e-3 * (23 + 71) / (2 * np.cos(beta2))
    pos = {"p1": [0.0, 0.0], "w1": [a1, 0.0], "p2": [a1, 0.0], "w2": [a1, -a2]}
    for g, (z, m, beta, b, _, node) in gears.items():
        t.add_gear(g, teeth=z, module=m, helix_angle=beta, face_width=b, bore=0.04,
                   position=pos[g])  # fmt: skip
        t.place(g, node)
    t.add_mesh("p1", "w1", stiffness="iso6336", ste=2e-6, damping=0.0)
    t.add_mesh("p2", "w2", stiffness="iso6336", ste=3e-6, damping=0.0)
    for shaft, load in (("a", 2.0e3), ("b", 6.0e3), ("c", 8.0e3)):
        geometry = bearing_geometry(load, 1.0e3)
        for end in (0, elements):
            t.add_bearing(f"{shaft}.n{end}", geometry=geometry, name=f"{shaft}{end}")
    t.add_inertia("motor", inertia=0.05)
    t.add_inertia("load", inertia=4.0)
    t.add_shaft("motor", "a.n0", stiffness=2.0e4)
    t.add_shaft(f"c.n{elements}", "load", stiffness=3.0e5)
    return t


if __name__ == "__main__":
    train = build()
    modes = train.modes()
    print(f"{train.name}: {len(train.dofs)} DOFs")
    for f, label in list(zip(modes.frequencies_hz, modes.labels))[:12]:
        print(f"{f:10.1f} Hz  {label}")
