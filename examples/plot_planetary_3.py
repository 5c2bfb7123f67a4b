"""
Planetary set with three planets
================================

``planetary_3.toml`` is one ``[planetary.s1]`` table: a sun, a ring held in its
housing, a free carrier and three equally spaced planets on pins. Loading it builds the
bodies ``s1.sun``, ``s1.ring``, ``s1.carrier``, ``s1.p1`` ... ``s1.p3`` and the
elements ``s1.sun-p1`` (sun mesh), ``s1.ring-p1`` (ring mesh), ``s1.pin1`` ....

The modes come in Lin & Parker's classes: *rotational* modes (single; the sun, ring
and carrier only rotate) and *translational* modes (pairs; they only translate). With
every mesh excited in phase, only the rotational modes respond and the sun's bearing
carries nothing; an error on one planet's meshes excites the pairs as well.

Run: ``python examples/plot_planetary_3.py [OUT_DIR]`` (with OUT_DIR, the figure is
also written there as ``planetary_3.png``).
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

train = gt.load(HERE / "planetary_3.toml")
print(train)
modes = train.modes()
for f, label in zip(modes.frequencies_hz, label_modes(train, modes)):
    print(f"{f:9.1f} Hz  {label.text}")

# %%
# Forced response to the meshes' static transmission error (1 um, no friction): all six
# meshes in phase, then only planet 1's two meshes.
f = np.geomspace(200, 20000, 3000)
meshes = train.names_of("mesh") + train.names_of("internal_mesh")
one_planet = {m: (1e-6 if m.endswith("-p1") else 0.0) for m in meshes}
in_phase = gt.frf(train, f, damping=0.02, excitation=gt.Excitation(friction=False))
planet_1 = gt.frf(train, f, damping=0.02, excitation=gt.Excitation(ste=one_planet, friction=False))
print(f"largest sun bearing force, in phase: {in_phase.bearing_force('s1.sun').max():.2g} N")

ax = plot_spectra(
    {
        "mesh force s1.sun-p1, all meshes in phase": (f, in_phase.mesh_force("s1.sun-p1")),
        "mesh force s1.sun-p1, planet 1 only": (f, planet_1.mesh_force("s1.sun-p1")),
        "bearing force s1.sun, planet 1 only": (f, planet_1.bearing_force("s1.sun")),
    },
    ylabel="force (N)",
    title="three-planet set: STE 1 um, modal damping 2 %",
    markers={"natural frequencies": modes.frequencies_hz[~modes.rigid]},
)
ax.legend(loc="lower right", fontsize="small")
if len(sys.argv) > 1:
    save_figure(ax.figure, Path(sys.argv[1]) / "planetary_3.png", overwrite=True)
else:
    plt.show()
