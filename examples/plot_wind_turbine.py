"""
Wind-turbine drivetrain: a planetary stage and two parallel stages
==================================================================

``wind_turbine.toml`` joins a ``[planetary.lss]`` set (ring held, ``torsion =
"rigid"``; carrier driven by the rotor through the low-speed shaft; sun out) to two
parallel stages written as ordinary ``[gears.*]``, ``[[meshes]]`` and ``[[shafts]]``
tables, which refer to the set's members by name (``"lss.carrier"``, ``"lss.sun"``).

Left: the drivetrain's torsional response to a fluctuating rotor torque (the shaft
torques per N m at the rotor). Right: the mesh forces excited by the planetary stage's
STE; the dotted lines are the three mesh frequencies at the rated 22 rpm. ``Z_s = 21``
and ``Z_r = 99`` are multiples of 3, so the three planets mesh in phase: only the set's
rotational modes respond, and the sun, ring and carrier bearings carry no force.

Run: ``python examples/plot_wind_turbine.py [OUT_DIR]`` (with OUT_DIR, the figure is
also written there as ``wind_turbine.png``).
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

train = gt.load(HERE / "wind_turbine.toml")
print(train)
modes = train.modes()
for f, label in list(zip(modes.frequencies_hz, label_modes(train, modes)))[:12]:
    print(f"{f:9.1f} Hz  {label.text}")

# %%
# Speeds and mesh frequencies at the rated rotor speed, from the teeth (the ratio is
# ``(1 + 99/21) (82/23) (88/22)``; each mesh frequency is ``z |n - n_carrier| / 60``).
speeds = train.speeds(input="rotor", rpm=22.0)
mesh_hz = {
    "planetary": speeds.mesh_hz["lss.ring-p1"],
    "intermediate": speeds.mesh_hz["ims"],
    "high-speed": speeds.mesh_hz["hss"],
}
print(f"generator {speeds['generator']:.0f} rpm; mesh frequencies (Hz):", end="")
print(", ".join(f" {k} {v:.1f}" for k, v in mesh_hz.items()))

# %%
# Torque at the rotor, no STE; then the planetary meshes' STE alone.
torsion = gt.frf(
    train,
    np.geomspace(0.5, 500, 2000),
    damping=0.02,
    excitation=gt.Excitation(ste=False, friction=False, torque={"rotor": 1.0}),
    outputs=["shaft_torque"],
)
planetary_ste = {m: 0.0 for m in train.names_of("mesh") if not m.startswith("lss.")}
gears = gt.frf(
    train,
    np.geomspace(20, 5000, 2000),
    damping=0.02,
    excitation=gt.Excitation(ste=planetary_ste, friction=False),
    outputs=["mesh_force", "bearing_force"],
)
central = max(gears.bearing_force(b).max() for b in ("lss.sun", "lss.ring", "lss.carrier"))
print(f"largest sun, ring or carrier bearing force: {central:.2g} N")

fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5), layout="constrained")
plot_spectra(
    {f"shaft {s}": (torsion.frequency_hz, torsion.shaft_torque(s)) for s in ("lss", "coupling")},
    ylabel="shaft torque per rotor torque (N m / N m)",
    title="rotor torque fluctuation",
    ax=left,
)
plot_spectra(
    {
        f"mesh {m}": (gears.frequency_hz, gears.mesh_force(m))
        for m in ("lss.sun-p1", "lss.ring-p1", "ims", "hss")
    },
    ylabel="dynamic mesh force (N)",
    title="planetary-stage STE, 5 um",
    ax=right,
    markers={"mesh frequencies, rated speed": list(mesh_hz.values())},
)
right.legend(loc="lower left", fontsize="small")
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "wind_turbine.png", overwrite=True)
else:
    plt.show()
