"""
Five planets: mesh phasing suppresses a parametric instability
==============================================================

``planetary_5.toml`` with a rectangular mesh stiffness on its ten meshes (contact ratio
1.6, double contact 1.5 times single). The builder phases the planets' meshes
sequentially (0, 1/5, ..., 4/5 of a mesh cycle, from the tooth numbers: Parker & Lin
2004), and the variation carries the same phases.

The mesh harmonic ``l`` reaches a mode through a sum over the planets of
``exp(-2 pi i l n / 5)`` weighted by each planet mesh's share of the mode. For a
rotational mode the shares are equal and the sum vanishes unless ``l`` is a multiple of
5 (to first order); with the meshes in phase (every ``phase`` set to 0) nothing
cancels. Below, with the meshes in phase, the planet modes 15 + 16 (one repeated
frequency) are unstable where ``2 f_mesh ~ 2 f_15`` (about 19,900-20,700 rpm of the
sun): the phased set is stable there. The rotational mode 24 is unstable in phase where
``4 f_mesh ~ 2 f_24`` (24,000-24,600 rpm), which the phasing removes, but there the
phased set has a combination instability of other modes (15 + 16 + 21) whose
frequencies happen to add up to the same: phasing changes which resonances a harmonic
can drive; it does not remove them all. The first-order screen (blue bars) shows the
same: no mode 24 resonance at ``l = 4`` when phased.

Run: ``python examples/plot_planetary_phasing_stability.py [OUT_DIR]`` (with OUT_DIR,
the figure is also written there as ``planetary_phasing_stability.png``).
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import geartrain as gt
from geartrain.views.plotting import save_figure

try:
    HERE = Path(__file__).resolve().parent
except NameError:  # sphinx-gallery runs an example in its own folder, without __file__
    HERE = Path.cwd()

phased = gt.load(HERE / "planetary_5.toml")
meshes = phased.names_of("mesh") + phased.names_of("internal_mesh")
for m in meshes:
    phased.set(m, "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
in_phase = phased.copy()
for m in meshes:
    in_phase.set(m, "phase", 0.0)
print("mesh phases:", [round(phased.element(m).attrs["phase"], 2) for m in meshes])

# %%
# Mode classes, from each mode's kinetic energy in the central members' coordinates
# (as in plot_planetary_5.py).
modes = phased.modes()
p = modes.participation
rows = [
    i
    for i, d in enumerate(modes.dofs)
    if d.rpartition(".")[0] in ("s5.sun", "s5.ring", "s5.carrier")
]
turn = sum(p[i] for i in rows if modes.dofs[i].endswith(".theta"))
move = sum(p[i] for i in rows if not modes.dofs[i].endswith(".theta"))
classes = np.where(turn > 1e-9, "rotational", np.where(move > 1e-9, "translational", "planet"))
for k in (15, 16, 23, 24):
    print(f"mode {k}: {modes.frequencies_hz[k - 1]:8.1f} Hz, {classes[k - 1]}")

# %%
# The largest Floquet multiplier against sun speed, 1 % modal damping.
rpm = gt.Sweep(18500, 25000, 300)
results = {
    "phased (as built)": gt.stability(phased, input="s5.sun", rpm=rpm, damping=0.01),
    "in phase": gt.stability(in_phase, input="s5.sun", rpm=rpm, damping=0.01),
}
for name, r in results.items():
    print(f"{name}:")
    for g in r.regions:
        print(f"  unstable {g.rpm_from:7.0f}-{g.rpm_to:7.0f} rpm: {g.text()}")

fig, axes = plt.subplots(2, 1, figsize=(8, 7), sharex=True, layout="constrained")
for ax, (name, r) in zip(axes, results.items()):
    r.plot(ax=ax)
    ax.set_title(f"{name}: largest multiplier (red: unstable, blue: first-order screen)")
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "planetary_phasing_stability.png", overwrite=True)
else:
    plt.show()
