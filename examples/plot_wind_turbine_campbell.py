"""
Wind-turbine drivetrain at speed: Campbell diagram and run-up, carrier turning
===============================================================================

The drivetrain of ``wind_turbine.toml`` driven at its rotor, 0-30 rpm (rated 22 rpm).
Its planetary carrier turns with the rotor, so the set's members are analysed in the
carrier's turning frame, with the gyroscopic and centripetal terms derived from their
kinetic energy (:mod:`geartrain.numeric.gyroscopic`): every natural frequency is solved at
every speed (batched over speed), the translational pairs of the set split into a
forward and a backward whirl, and the crossings are found on the speed-dependent
curves. At 22 rpm the carrier turns at 2.3 rad/s, small against the set's modes
(hundreds of Hz): the splitting is a fraction of a hertz, as a turbine's slow carrier
makes it. The run-up solves each speed's response with that speed's terms.

Run: ``python examples/plot_wind_turbine_campbell.py [OUT_DIR]`` (with OUT_DIR, the
figure is written there as ``wind_turbine_campbell.png``).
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

train = gt.load(HERE / "wind_turbine.toml")
RATED = 22.0

# %%
# The modes at the rated speed: frequencies in the carrier frame for the set's members;
# a pair's forward whirl is seen from the housing at ``f + f_c``, its backward whirl at
# ``|f - f_c|`` (``f_c`` the carrier's speed in Hz).
rest = train.modes()
at = train.modes(input="rotor", rpm=RATED)
f_c = at.carriers["lss.carrier"] / 60
print(f"carrier at {at.carriers['lss.carrier']:.1f} rpm ({f_c:.3f} Hz)")
print(" mode  at rest (Hz)  at speed (Hz)  whirl      seen from the housing (Hz)")
for r in range(1, 12):
    d = at.direction[r]
    fixed = at.frequencies_hz[r] + f_c if d == "forward" else abs(at.frequencies_hz[r] - f_c)
    seen = f"{fixed:10.3f}" if d else ""
    print(
        f" {r + 1:4d}  {rest.frequencies_hz[r]:12.3f}  {at.frequencies_hz[r]:13.3f}  {d:9s}  {seen}"
    )

# %%
# The interference diagram at speed and its strongest crossings.
campbell = gt.campbell(train, input="rotor", rpm=gt.Sweep(0.0, 30.0, 301), orders=(1, 2, 3))
print(f"gyroscopic: {campbell.gyroscopic}; {len(campbell.crossings)} crossings; strongest:")
print(f"{'line':30s} {'mode':>4s} {'rpm':>7s} {'Hz':>8s} {'energy':>6s}  label")
for x in campbell.strongest(8):
    print(
        f"{x.line:30s} {x.mode:4d} {x.rpm:7.2f} {x.frequency_hz:8.2f} "
        f"{x.energy_fraction:6.3f}  {x.label}"
    )

# %%
# The run-up: every mesh order at its own frequency, each speed with its own
# turning-frame terms.
runup = gt.runup(train, input="rotor", rpm=gt.Sweep(2.0, 30.0, 141), orders=(1, 2, 3), damping=0.02)
peak = {m: float(np.max(runup.mesh_force[m]["total"])) for m in ("lss.sun-p1", "ims", "hss")}
print("run-up: largest total dynamic mesh force (N):", end="")
print(", ".join(f" {m} {v:.3g}" for m, v in peak.items()))

fig, (left, right) = plt.subplots(2, 1, figsize=(10, 10), layout="constrained")
campbell.plot(ax=left, fmax=1500.0)
for m in ("lss.sun-p1", "ims", "hss"):
    right.semilogy(runup.speeds_rpm, runup.mesh_force[m]["total"], label=f"mesh {m}")
right.axvline(RATED, color="0.6", linestyle=":", label="rated")
right.set_xlabel("rotor speed (rpm)")
right.set_ylabel("dynamic mesh force, orders 1-3 (N)")
right.set_title("run-up, carrier turning")
right.legend(fontsize="small")
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "wind_turbine_campbell.png", overwrite=True)
else:
    plt.show()
