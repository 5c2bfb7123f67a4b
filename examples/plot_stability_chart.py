"""
Stability chart of a spur pair: speed against contact ratio
===========================================================

``spur_pair_varying.toml`` is an 8-DOF spur pair (motor, pinion and gear with x, y,
theta, load) whose mesh stiffness is rectangular: 1.5 times stiffer in double contact,
for the fraction ``eps - 1`` of every mesh cycle. Its ``l``-th harmonic has the
amplitude ``2 dk |sin(l pi eps)| / (l pi)``, so the contact ratio decides which
harmonics drive the train: at ``eps = 1.5`` the even harmonics vanish, at ``eps = 1.25``
every fourth.

``gt.stability_chart`` computes the Floquet multipliers at every (speed, contact ratio)
point of the grid in one batch, exactly (products of matrix exponentials over the two
constant pieces of the mesh cycle). Red is unstable: the largest multiplier's modulus
exceeds 1 and a disturbance grows from one mesh period to the next. Each region is
labelled at its peak by the mode(s) of its Floquet vector, the type (primary:
``j f_mesh ~ 2 f_m``; combination: ``j f_mesh ~ f_m + f_n``) and the harmonic ``j``.

Run: ``python examples/plot_stability_chart.py [OUT_DIR]`` (with OUT_DIR, the figure is
also written there as ``stability_chart.png``).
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

train = gt.load(HERE / "spur_pair_varying.toml")
for i, f in enumerate(train.modes().frequencies_hz, 1):
    print(f"mode {i}: {f:8.1f} Hz")

eps = np.linspace(1.1, 1.95, 35)
chart = gt.stability_chart(
    train,
    input="p",
    rpm=gt.Sweep(2000, 12000, 200),
    vary=("p-g", "variation.contact_ratio", eps),
    damping=0.01,
)
print(f"{chart.unstable.sum()} of {chart.unstable.size} grid points unstable ({chart.method})")
for r in chart.regions:
    print(
        f"modes {r['modes']} {r['type']:11s} j = {r['harmonic']}: {r['rpm_from']:6.0f}-"
        f"{r['rpm_to']:6.0f} rpm, eps {r['value_from']:.2f}-{r['value_to']:.2f}, "
        f"|mu| up to {r['peak_multiplier']:.3f}"
    )

# %%
# The first-order screen at one contact ratio, beside the exact result: the closed-form
# tongue widths from the modal projections of the stiffness harmonics.
one = gt.stability(train, input="p", rpm=gt.Sweep(2000, 12000, 400), damping=0.01)
for r in one.screen:
    print(f"screen: {r.text():32s} {r.rpm_from:6.0f}-{r.rpm_to:6.0f} rpm")

ax = chart.plot()
ax.axhline(1.5, color="k", lw=0.5, ls=":")
if len(sys.argv) > 1:
    save_figure(ax.figure, Path(sys.argv[1]) / "stability_chart.png", overwrite=True)
else:
    plt.show()
