"""
Internal-gear pair from design data: a pinion inside a ring
===========================================================

``internal_pair.toml``: a 23-tooth pinion inside an 80-tooth ring (``internal = true``),
module 3 mm, face width 30 mm, the centres at the reference distance
``m (z_ring - z_pinion) / 2 = 85.5 mm``. The ring's blank is an annulus from the mean
diameter of its teeth out to its rim (``outer_diameter``); the internal mesh's
``stiffness = "iso6336"`` treats the ring as ISO 6336-1's internal wheel (its virtual
tooth count infinite), and its contact ratio is the internal one,
``[sqrt(r_a1^2 - r_b1^2) - sqrt(r_a2^2 - r_b2^2) + a sin alpha_wt] / p_bt``.
Ring and pinion turn the same way, at the ratio 23/80.

The figure: the layout and the dynamic bearing forces of ring and pinion per 3 µm of
STE, 2 % damping, with the mesh frequency at a motor speed of 3000 rpm.

Run: ``python examples/plot_internal_pair.py [OUT_DIR]`` (with OUT_DIR, the figure is
also written there as ``internal_pair.png``).
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import geartrain as gt
from geartrain.views.drawing import plot_topology
from geartrain.views.plotting import plot_spectra, save_figure

try:
    HERE = Path(__file__).resolve().parent
except NameError:  # sphinx-gallery runs an example in its own folder, without __file__
    HERE = Path.cwd()

train = gt.load(HERE / "internal_pair.toml")
mesh = train.names_of("internal_mesh")[0]
d = train.derived(mesh)
speeds = train.speeds("motor", 3000.0)
print(
    f"{mesh}: k = {d['stiffness']:.4g} N/m (c_gamma_alpha = {d['c_gamma_alpha']:.3f} "
    f"N/(mm um)), eps_alpha = {d['eps_alpha']:.4f}; ring at {speeds['ring']:.1f} rpm, "
    f"mesh frequency {speeds.mesh_hz[mesh]:.1f} Hz at 3000 rpm"
)
for name in ("ring", "pinion"):
    b = train.body(name)
    print(f"{name}: r_b = {b['base_radius'] * 1e3:.3f} mm, m = {b['mass']:.3f} kg")
modes = train.modes()
print("natural frequencies (Hz):", np.round(modes.frequencies_hz, 1))

# %%
# What the housing feels: the force in each bearing per unit STE.
f = np.geomspace(20, 20000, 1000)
response = gt.frf(train, f, damping=0.02, excitation=gt.Excitation(friction=False))
forces = {f"bearing of the {b}": (f, response.bearing_force(b)) for b in ("ring", "pinion")}
natural = [x for x in modes.frequencies_hz if 0 < x < 20000]
fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), layout="constrained")
plot_topology(train, ax=axes[0])
axes[0].set_title(f"pinion inside a ring, eps_alpha {d['eps_alpha']:.3f}")
markers = {"natural frequencies": natural, "mesh frequency, 3000 rpm": [speeds.mesh_hz[mesh]]}
plot_spectra(forces, ylabel="bearing force (N)", ax=axes[1], markers=markers,
             title="STE excitation (3 µm) of the internal mesh, 2 % damping")  # fmt: skip
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "internal_pair.png", overwrite=True)
else:
    plt.show()
