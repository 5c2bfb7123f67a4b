"""
Two-stage reduction from design data: teeth, module, face width, material
=========================================================================

``two_stage_design.toml`` gives each gear as a gear engineer would: its teeth, module,
face width, bore and material, no mass, inertia or base radius. geartrain derives the
base radius ``d_b / 2``, and the mass and inertia of a disk of the mean diameter
``(d_a + d_f) / 2`` with the bore; each mesh's ``stiffness = "iso6336"`` is the
ISO 6336-1 (method B) mean mesh stiffness ``c_gamma_alpha b`` from both gears at their
zero-backlash centre distance, with its transverse contact ratio ``eps_alpha``.

The figure: the dynamic mesh force per unit STE of each stage (each mesh's own STE,
5 µm), with the natural frequencies, and the two stages' mesh frequencies at a motor
speed of 1500 rpm.

Run: ``python examples/plot_two_stage_design.py [OUT_DIR]`` (with OUT_DIR, the figure
is also written there as ``two_stage_design.png``).
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import geartrain as gt
from geartrain.analysis.labels import label_modes
from geartrain.views.plotting import plot_spectra, save_figure

try:
    HERE = Path(__file__).resolve().parent
except NameError:  # sphinx-gallery runs an example in its own folder, without __file__
    HERE = Path.cwd()

train = gt.load(HERE / "two_stage_design.toml")
print(train)
for g in train.gears:
    d = train.body(g)
    print(
        f"{g}: {d['teeth']} teeth, r_b = {d['base_radius'] * 1e3:.3f} mm, "
        f"m = {d['mass']:.3f} kg, J = {d['inertia']:.4g} kg m^2"
    )
for m in train.meshes:
    d = train.derived(m)
    print(
        f"{m}: k = {d['stiffness']:.4g} N/m (c_gamma_alpha = {d['c_gamma_alpha']:.3f} "
        f"N/(mm um)), eps_alpha = {d['eps_alpha']:.4f}, a = {d['center_distance'] * 1e3:g} mm"
    )
speeds = train.speeds("motor", 1500.0)
for m, hz in speeds.mesh_hz.items():
    print(f"{m}: mesh frequency {hz:.1f} Hz at 1500 rpm motor speed")

modes = train.modes()
for f, label in zip(modes.frequencies_hz, label_modes(train, modes)):
    print(f"{f:9.1f} Hz  {label.text}")

# %%
# Each mesh's STE (5 µm, in phase), 2 % modal damping; the mesh forces.
f = np.geomspace(20, 20000, 3000)
r = gt.frf(train, f, damping=0.02, excitation=gt.Excitation(friction=False))
ax = plot_spectra(
    {f"mesh {m}": (r.frequency_hz, r.mesh_force(m)) for m in train.meshes},
    ylabel="dynamic mesh force (N)",
    title="two-stage reduction from design data: STE excitation, 2 %",
    markers={
        "natural frequencies": [x for x in modes.frequencies_hz if 0 < x < 20000],
        "mesh frequencies, 1500 rpm": list(speeds.mesh_hz.values()),
    },
)
ax.legend(loc="lower left", fontsize="small")
if len(sys.argv) > 1:
    save_figure(ax.figure, Path(sys.argv[1]) / "two_stage_design.png", overwrite=True)
else:
    plt.show()
