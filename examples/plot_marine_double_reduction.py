"""
Marine double reduction: two turbines, a locked train, rigid meshes
===================================================================

``marine_double_reduction.toml`` is a torsional model of a cross-compound marine
gearbox: an HP and an LP turbine each drive a first-reduction pinion meshing with two
first-reduction gears, and each of those drives, through a quill shaft, a
second-reduction pinion on the bull gear. Each turbine's power reaches the bull gear
along two paths: the train has closed loops.

The first-reduction meshes are written ``stiffness = "rigid"``: each is a constraint
``r_a theta_a + r_b theta_b = 0``, eliminated before the eigensolver, and the
first-reduction pinions between two of them have ``inertia = 0.0`` (condensed: not a
DOF of the reduced model). See "Rigid connections" in the theory page.

The figure: the shaft torques per N m of propeller torque fluctuation (the
blade-rate excitation), with the natural frequencies.

Run: ``python examples/plot_marine_double_reduction.py [OUT_DIR]`` (with OUT_DIR, the
figure is also written there as ``marine_double_reduction.png``).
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

train = gt.load(HERE / "marine_double_reduction.toml")
print(train)
modes = train.modes()
print(f"{len(modes)} modes ({modes.n_rigid} rigid-body)")
for f, label in zip(modes.frequencies_hz, label_modes(train, modes)):
    print(f"{f:9.2f} Hz  {label.text}")

# %%
# A harmonic torque on the propeller; no STE.
r = gt.frf(
    train,
    np.geomspace(0.5, 2000, 3000),
    damping=0.02,
    excitation=gt.Excitation(ste=False, friction=False, torque={"propeller": 1.0}),
    outputs=["shaft_torque"],
)
shafts = ("line_shaft", "hp_quill_a", "lp_quill_a", "hp_coupling", "lp_coupling")
ax = plot_spectra(
    {f"shaft {s}": (r.frequency_hz, r.shaft_torque(s)) for s in shafts},
    ylabel="shaft torque per propeller torque (N m / N m)",
    title="marine double reduction: propeller torque fluctuation, 2 %",
    markers={"natural frequencies": [f for f in modes.frequencies_hz if 0 < f < 2000]},
)
ax.legend(loc="lower left", fontsize="small")
if len(sys.argv) > 1:
    save_figure(ax.figure, Path(sys.argv[1]) / "marine_double_reduction.png", overwrite=True)
else:
    plt.show()
