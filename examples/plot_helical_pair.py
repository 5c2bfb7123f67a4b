"""
Helical pair from design data: ISO 6336-1 stiffness with overlap
================================================================

``helical_pair.toml``: 23 and 61 teeth, normal module 4 mm, helix angle 12° (the wheel
of the opposite hand), face width 45 mm, profile shifts +0.2 and -0.1, centres 172 mm
apart. The mesh's ``stiffness = "iso6336"`` is ISO 6336-1 method B's mean mesh
stiffness ``c_gamma_alpha b``: the theoretical single stiffness ``c'_th`` of the
virtual spur teeth ``z_n = z / (cos^2 beta_b cos beta)``, times ``C_M C_R C_B cos
beta``, times ``0.75 eps_alpha + 0.25``. A helical pair has an overlap ratio
``eps_beta = b sin beta / (pi m_n) > 0`` besides its transverse contact ratio.

The figure: the layout (the line of action from the centres and the drive's sense)
and the dynamic mesh force per 3 µm of STE, 2 % modal damping.

Run: ``python examples/plot_helical_pair.py [OUT_DIR]`` (with OUT_DIR, the figure is
also written there as ``helical_pair.png``).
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

train = gt.load(HERE / "helical_pair.toml")
mesh = train.meshes[0]
d = train.derived(mesh)
print(
    f"{mesh}: c_gamma_alpha = {d['c_gamma_alpha']:.3f} N/(mm um) (c' = {d['c_prime']:.3f}), "
    f"k = {d['stiffness']:.4g} N/m, eps_alpha = {d['eps_alpha']:.4f}, "
    f"eps_beta = {d['eps_beta']:.4f}, alpha_wt = {d['alpha_wt']:.4f} deg"
)
modes = train.modes()
print("natural frequencies (Hz):", np.round(modes.frequencies_hz, 1))

# %%
# The mesh force per unit STE.
f = np.geomspace(20, 20000, 1000)
r = gt.frf(train, f, damping=0.02, excitation=gt.Excitation(friction=False))
fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5), layout="constrained")
plot_topology(train, ax=left)
left.set_title(f"helical pair, eps_alpha {d['eps_alpha']:.3f}, eps_beta {d['eps_beta']:.3f}")
plot_spectra(
    {f"mesh {mesh}": (r.frequency_hz, r.mesh_force(mesh))},
    ylabel="dynamic mesh force (N)",
    title="STE excitation (3 µm), 2 % damping",
    ax=right,
    markers={"natural frequencies": [x for x in modes.frequencies_hz if 0 < x < 20000]},
)
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "helical_pair.png", overwrite=True)
else:
    plt.show()
