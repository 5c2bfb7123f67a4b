"""
Two-stage reduction from design data, in Python: layout, modes and a TE-excited FRF
===================================================================================

The train of ``two_stage_design.toml`` written in Python from what a gear engineer
knows: each gear's teeth, module, face width, bore, material and centre position;
each mesh asks for the ISO 6336-1 stiffness (``stiffness="iso6336"``). No base radius,
mass, inertia, stiffness or line-of-action angle is typed: geartrain derives them, and
the drive (``set_drive``: the motor turns clockwise) gives each mesh its loaded flank
through the kinematics, where the TOML file types ``driver_sense`` on each mesh. The
two give the same mass and stiffness matrices (``tests/test_examples.py``).

The figure: the layout drawn from the positions (pitch circles dashed, base circles
and the lines of action), and the dynamic mesh force of each stage per 5 µm of static
transmission error (each mesh's STE, in phase, 2 % modal damping), with the natural
frequencies and the mesh frequencies at a motor speed of 1500 rpm.

Run: ``python examples/plot_two_stage_design_py.py [OUT_DIR]`` (with OUT_DIR, the
figure is also written there as ``two_stage_design_py.png``).
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import geartrain as gt
from geartrain.analysis.labels import label_modes
from geartrain.views.drawing import plot_topology
from geartrain.views.plotting import plot_spectra, save_figure

train = gt.GearTrain("two-stage reduction from design data", units="m-N-s")
train.add_inertia("motor", inertia=0.05)
train.add_inertia("load", inertia=4.0)
# stage 1, module 3 mm: the pinion above its wheel at the reference distance 132 mm
common = {"material": "steel"}
train.add_gear("p1", teeth=21, module=3e-3, face_width=0.04, bore=0.03, position=(0.0, 0.132),
               bearing={"kx": 5e8, "ky": 5e8}, **common)  # fmt: skip
train.add_gear("g1", teeth=67, module=3e-3, face_width=0.04, bore=0.05, position=(0.0, 0.0),
               bearing={"kx": 8e8, "ky": 8e8}, **common)  # fmt: skip
# stage 2, module 4 mm: its pinion on the intermediate shaft, the wheel 184 mm below
train.add_gear("p2", teeth=19, module=4e-3, face_width=0.06, bore=0.05, position=(0.0, 0.0),
               bearing={"kx": 8e8, "ky": 8e8}, **common)  # fmt: skip
train.add_gear("g2", teeth=73, module=4e-3, face_width=0.06, bore=0.08, position=(0.0, -0.184),
               material="cast_iron", bearing={"kx": 1.2e9, "ky": 1.2e9})  # fmt: skip
train.add_mesh("p1", "g1", stiffness="iso6336", ste=5e-6)
train.add_mesh("p2", "g2", stiffness="iso6336", ste=5e-6)
train.add_shaft("motor", "p1", stiffness=2.0e4)
train.add_shaft("g1", "p2", stiffness=4.0e5)
train.add_shaft("g2", "load", stiffness=1.5e6)
train.set_drive("motor", -1)  # clockwise seen from +z: every mesh's loaded flank follows

print(train)
# what geartrain derived from the design data (SI: m, kg, kg m^2)
for g in train.gears:
    print(
        g,
        {
            k: float(f"{v:.5g}")
            for k, v in train.derived(g).items()
            if k in ("base_radius", "mass", "inertia")
        },
    )
speeds = train.speeds("motor", -1500.0)
for m in train.meshes:
    d = train.derived(m)
    print(
        f"{m}: k = {d['stiffness']:.4g} N/m, eps_alpha = {d['eps_alpha']:.4f}, "
        f"LOA angle {d['angle']:.2f} deg (driver_sense {d['driver_sense']:+d}), "
        f"mesh frequency {speeds.mesh_hz[m]:.1f} Hz at 1500 rpm"
    )

modes = train.modes()
for f, label in zip(modes.frequencies_hz, label_modes(train, modes)):
    print(f"{f:9.1f} Hz  {label.text}")

# %%
# The layout from the positions, and the mesh forces per unit STE.
f = np.geomspace(20, 20000, 1200)
r = gt.frf(train, f, damping=0.02, excitation=gt.Excitation(friction=False))
fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5), layout="constrained")
plot_topology(train, ax=left)
left.set_title("layout from the centre positions")
plot_spectra(
    {f"mesh {m}": (r.frequency_hz, r.mesh_force(m)) for m in train.meshes},
    ylabel="dynamic mesh force (N)",
    title="STE excitation (5 µm per mesh), 2 % damping",
    ax=right,
    markers={
        "natural frequencies": [x for x in modes.frequencies_hz if 0 < x < 20000],
        "mesh frequencies, 1500 rpm": list(speeds.mesh_hz.values()),
    },
)
right.legend(loc="lower left", fontsize="small")
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "two_stage_design_py.png", overwrite=True)
else:
    plt.show()
