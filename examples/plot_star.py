"""
Star gearbox: the carrier held, the ring the output
===================================================

``star.toml`` holds the carrier (``torsion = "rigid"``: its rotation is not a DOF),
drives the sun from a motor through the input shaft and takes the output from the ring
through the output shaft, which turns the other way. The planets spin on fixed pins.

``Z_s = 25 = 1 (mod 3)`` and ``Z_r = 95 = -1 (mod 3)``: the planets' meshes are
sequentially phased. At the first mesh harmonic the three mesh forces on the ring add up
to a net force but no net moment (only translational modes respond: the ring's bearing
is loaded, the output shaft is not); at the third they add up to a moment (rotational
modes: the output shaft twists and the bearings carry nothing).

Run: ``python examples/plot_star.py [OUT_DIR]`` (with OUT_DIR, the figure is also
written there as ``star.png``).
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

train = gt.load(HERE / "star.toml")
print(train)
print("DOFs:", ", ".join(train.dofs))  # no star.carrier.theta: the carrier is held
modes = train.modes()
for f, label in zip(modes.frequencies_hz, label_modes(train, modes)):
    print(f"{f:9.1f} Hz  {label.text}")

# %%
# Each mesh's own STE at mesh harmonic ``h``, lagging by ``2 pi h`` times its phase
# (``Excitation(harmonic=h)`` applies the phases the builder gave the meshes).
f = np.geomspace(20, 20000, 3000)
meshes = train.names_of("mesh") + train.names_of("internal_mesh")


def harmonic(h):
    return gt.frf(train, f, damping=0.02, excitation=gt.Excitation(friction=False, harmonic=h))


first, third = harmonic(1), harmonic(3)
print(f"harmonic 1: output torque up to {np.abs(first.shaft_torque('output')).max():.2g} N m")
print(f"harmonic 3: ring bearing force up to {third.bearing_force('star.ring').max():.2g} N")

fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5), layout="constrained")
plot_spectra(
    {
        "ring bearing, harmonic 1": (f, first.bearing_force("star.ring")),
        "sun bearing, harmonic 1": (f, first.bearing_force("star.sun")),
    },
    ylabel="bearing force (N)",
    title="first mesh harmonic: a net force",
    ax=left,
)
plot_spectra(
    {"output shaft, harmonic 3": (f, third.shaft_torque("output"))},
    ylabel="shaft torque (N m)",
    title="third mesh harmonic: a net moment",
    ax=right,
)
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "star.png", overwrite=True)
else:
    plt.show()
