"""
A backlash sweep and its jump
=============================

A spur pair (torsional: 20 and 60 teeth, mesh stiffness 200 N/um, one mesh mode near
3.8 kHz) carries a mean mesh force of 1,000 N (5 um of deflection) and is excited by a
1 um STE at the mesh frequency. With a backlash of 50 um the teeth can separate: near
the mesh resonance the dynamic mesh force would exceed the mean one, the teeth fly
apart for part of every mesh period, and the mesh is softer on average than its linear
stiffness. The resonance bends to lower speeds (a softening nonlinearity, Kahraman and
Singh 1991), and the response depends on where it came from.

``gt.simulate_sweep`` steps the speed up and then back down, each speed starting from
the state the last one ended in. Speeding up, the response stays on the linear branch
until the teeth start to separate; slowing down it stays on the contact-loss branch
below the speed where the up-sweep left the linear one: between the two, two responses
coexist (the hysteresis), and at its ends the amplitude jumps. Without backlash the
two sweeps are the same curve, the frequency response's.

Run: ``python examples/plot_backlash_sweep.py [OUT_DIR]`` (with OUT_DIR, the figure is
written there as ``backlash_sweep.png``).
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import geartrain as gt
from geartrain.views.plotting import save_figure

train = gt.GearTrain("spur pair", units="SI")
train.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, teeth=20, bearing="rigid")
train.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, teeth=60, bearing="rigid")
train.add_mesh("p", "g", stiffness=2e8, ste=1e-6)

f_mesh_mode = train.modes().frequencies_hz[1]
resonance_rpm = f_mesh_mode * 60 / 20  # the pinion speed whose mesh frequency is it
speeds = resonance_rpm * np.linspace(0.82, 1.1, 29)
force = 1000.0  # mean mesh force, N: balanced torques on both gears (r = 0.02, 0.06 m)
common = dict(
    input="p",
    rpm=speeds,
    periods=50,
    load={"p": force * 0.02, "g": force * 0.06},
    damping=0.05,
    steps_per_period=20,
    excitation=gt.Excitation(friction=False),
)
nonlinear = gt.simulate_sweep(train, backlash=50e-6, **common)
# without backlash the steady response is the frequency response's, RMS = |F| / sqrt 2,
# at the frequency where the integrator's rule responds as the continuous system does:
# tan(pi f dt) / (pi dt) (docs/simulation.md; 20 steps per period move it by 0.8 %)
f_mesh = 20 * speeds / 60
dt = 1 / (f_mesh * common["steps_per_period"])
warped = np.tan(np.pi * f_mesh * dt) / (np.pi * dt)
frf = gt.frf(train, warped, damping=0.05, excitation=common["excitation"])
linear = np.abs(frf.mesh_force("p-g")) / np.sqrt(2)

print(f"mesh mode {f_mesh_mode:.0f} Hz: resonance at {resonance_rpm:.0f} rpm of the pinion")
print("  rpm    linear    up       down     apart (up, down)")
for i, n in enumerate(speeds):
    up, down = nonlinear.up["p-g"], nonlinear.down["p-g"]
    print(
        f"{n:7.0f} {linear[i]:8.1f} {up['rms'][i]:8.1f} {down['rms'][i]:8.1f}"
        f"   {up['loss'][i]:.2f}, {down['loss'][i]:.2f}"
    )
gap = np.abs(nonlinear.hysteresis("p-g"))
both = speeds[gap > 0.05 * nonlinear.up["p-g"]["rms"]]
if len(both):
    print(f"two responses between {both.min():.0f} and {both.max():.0f} rpm")

# at the resonance, from rest: the time series, with and without backlash
run = dict(input="p", rpm=resonance_rpm, load=common["load"], damping=0.05,
           excitation=common["excitation"])  # fmt: skip
duration = 100 / (20 * resonance_rpm / 60)
apart = gt.simulate(train, duration, backlash=50e-6, **run)
tight = gt.simulate(train, duration, **run)
share = 100 * apart.contact_loss("p-g")
print(f"at {resonance_rpm:.0f} rpm the teeth are apart {share:.0f} % of the time")

fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5), layout="constrained")
ax = left
ax.plot(speeds, linear, "k-", lw=1, label="no backlash (gt.frf)")
nonlinear.plot("p-g", ax=ax)
ax.set_ylabel("RMS dynamic mesh force (N)")
ax.set_title("speed up and down through the mesh resonance")
ax.legend()
w = apart.window
t_ms = (apart.t[w] - apart.t[w][0]) * 1e3
n = 5 * apart.steps_per_period  # five mesh periods
right.plot(t_ms[:n], tight.mesh_force("p-g")[w][:n], "k-", lw=1, label="no backlash")
right.plot(t_ms[:n], apart.mesh_force("p-g")[w][:n], label="backlash 50 um")
right.axhline(0, color="grey", lw=0.5)
right.set_xlabel("time (ms)")
right.set_ylabel("mesh force (N)")
right.set_title(
    f"at {resonance_rpm:.0f} rpm: apart {100 * apart.contact_loss('p-g'):.0f} % of the time"
)
right.legend()
if len(sys.argv) > 1:
    save_figure(fig, Path(sys.argv[1]) / "backlash_sweep.png", overwrite=True)
else:
    plt.show()
