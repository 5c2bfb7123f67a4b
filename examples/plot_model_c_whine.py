"""
Whine spectrum of Model C with a rectangular mesh stiffness
===========================================================

``model_c_teeth.toml`` is the thesis's Model C (two spur meshes, 21 and 29 teeth) with
teeth. Here both meshes get the rectangular stiffness of a contact ratio of 1.6: two
tooth pairs share the load for 60 % of each mesh cycle, one pair for the rest, and the
double-contact stiffness is 1.5 times the single-contact one (the mean, the
``stiffness`` field, is unchanged). Both meshes' STE acts at the mesh frequency, and a
once-per-revolution torque ripple on the first pinion (an eccentric shaft, a coupling)
acts at the shaft frequency.

With constant stiffness (today's frequency response) the mesh force has two lines: the
STE's at the mesh frequency and the ripple's at the shaft frequency. The time-varying
stiffness multiplies both: the STE's load ``rho(t) k epsilon(t)`` and the elastic force
``rho(t) k (delta - epsilon)`` have a line at every mesh harmonic, and the ripple's
response is carried to sidebands ``k f_mesh +- f_shaft`` around each (the periodic
steady state by harmonic balance, :func:`geartrain.periodic`; docs/steady_state.md).

Run: ``python examples/plot_model_c_whine.py [OUT_DIR]`` (with OUT_DIR, the figure is
also written there as ``model_c_whine.png``).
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

RPM = 3000.0  # of the driver: mesh frequency 21 * 3000 / 60 = 1050 Hz
RIPPLE = {"p1": {1.0: 20.0}}  # lbf in at once per revolution of the driver (and p1)

constant = gt.load(HERE / "model_c_teeth.toml")
varying = gt.load(HERE / "model_c_teeth.toml")
for mesh in ("p1-g1", "p2-g2"):
    varying.set(mesh, "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})


def spectrum(train):
    return gt.periodic(
        train, input="driver", rpm=RPM, damping=0.02, torque=RIPPLE, orders=6, tol=1e-6
    )


flat, whine = spectrum(constant), spectrum(varying)
f_mesh = whine.fundamental_hz
print(f"mesh frequency {f_mesh:.1f} Hz; harmonic balance with {whine.harmonics} harmonics")
print(f"truncation error estimate {whine.truncation_error:.1e}")
print(" f / f_mesh   |F p1-g1| constant   |F p1-g1| rectangular  (lbf)")
F_flat, F_whine = np.abs(flat.mesh_force("p1-g1")), np.abs(whine.mesh_force("p1-g1"))
for o, f in zip(whine.orders, whine.frequency_hz):
    a = F_flat[flat.line(f)] if np.isclose(flat.frequency_hz[flat.line(f)], f) else 0.0
    b = F_whine[whine.line(f)]
    if max(a, b) > 1e-3 * F_whine.max():
        print(f"{o:10.3f}   {a:18.4g}   {b:20.4g}")

# %%
# The dynamic mesh force of the first mesh at every line: mesh harmonics (the STE's
# response) and their sidebands (the shaft-order ripple's), against the constant
# stiffness. Lines below 1e-6 of the largest are not drawn.
fig, ax = plt.subplots(figsize=(9, 4.5), layout="constrained")
floor = 1e-6 * F_whine.max()
keep = F_flat > floor
ax.vlines(flat.orders[keep], floor, F_flat[keep], color="C0", lw=4, alpha=0.5)
ax.plot(
    flat.orders[keep],
    F_flat[keep],
    "s",
    mfc="none",
    color="C0",
    ms=10,
    label="constant stiffness (today's FRF)",
)
keep = F_whine > floor
ax.vlines(whine.orders[keep], floor, F_whine[keep], color="C3", lw=1)
ax.plot(
    whine.orders[keep],
    F_whine[keep],
    "o",
    color="C3",
    ms=4,
    label="rectangular stiffness (harmonic balance)",
)
ax.set_yscale("log")
ax.set_xlabel("frequency / mesh frequency")
ax.set_ylabel("dynamic mesh force p1-g1 (lbf)")
ax.set_title(f"Model C at {RPM:g} rpm: whine spectrum with sidebands of a 1x ripple")
ax.legend(loc="upper right")
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "model_c_whine.png", overwrite=True)
else:
    plt.show()
