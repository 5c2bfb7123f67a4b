"""
Two-stage reduction from design data: interference diagram and run-up
======================================================================

``two_stage_design.toml`` (the gears from their teeth, module, face width and
material; the mesh stiffness from ISO 6336-1) driven by its motor from 0 to 3000 rpm.
Its excitations are given per order (``docs/campbell.md``, *Excitation orders*):

* each mesh's STE as a series in mesh orders 1-3 (in place of the file's flat 5 µm),
  amplitudes falling off with the order, each order lagging by its own phase;
* a 20 µm runout of the input pinion ``p1`` and a 30 µm runout of the first-stage wheel
  ``g1``, each once per revolution of its shaft;
* the motor's torque ripple at 6 and 12 times its speed (a three-phase drive).

The interference diagram shows the modes against motor speed with every shaft line,
the motor's ripple orders, the mesh orders and the parametric lines; the crossings
table lists the strongest crossings by the share of the mode's strain energy in the
exciting element. The run-up gives the dynamic mesh force of every order and source
against speed, and the dynamic factor ``K_v = 1 + F_dyn / F_static`` at a motor torque
of 100 N m.

Run: ``python examples/plot_two_stage_speed.py [OUT_DIR]`` (with OUT_DIR, the figures
are also written there as ``two_stage_campbell.png`` and ``two_stage_runup.png``).
"""

import sys
from pathlib import Path

import matplotlib.pyplot as plt

import geartrain as gt

try:
    HERE = Path(__file__).resolve().parent
except NameError:  # sphinx-gallery runs an example in its own folder, without __file__
    HERE = Path.cwd()

train = gt.load(HERE / "two_stage_design.toml")
for m, a in (("p1-g1", 5e-6), ("p2-g2", 6e-6)):
    train.set(m, "ste", 0.0)  # the series replaces the flat STE
    train.set(m, "ste_orders", {"amplitude": [a, 0.3 * a, 0.1 * a], "phase": [0, 30, 75]})
train.set("p1", "runout", {"eccentricity": 20e-6, "angle": 0.0})
train.set("g1", "runout", {"eccentricity": 30e-6, "angle": 90.0})
train.set("motor", "torque_orders", {"order": [6, 12], "amplitude": [2.0, 0.5]})

# %%
# The interference diagram, 0-3000 rpm of the motor, mesh orders 1-3.
c = gt.campbell(train, input="motor", rpm=gt.Sweep(0, 3000, 301), orders=(1, 2, 3))
print(f"{'line':<28} {'mode':>4}  {'label':<34} {'rpm':>7} {'Hz':>8} {'energy':>7}")
for x in c.strongest(12):
    print(
        f"{x.line:<28} {x.mode:>4}  {x.label[:34]:<34} {x.rpm:>7.0f} {x.frequency_hz:>8.1f} "
        f"{x.energy_fraction:>7.1%}"
    )

# %%
# The run-up, 100-3000 rpm: every mesh order and shaft-order source at its own
# frequency, 2 % modal damping; the static mesh forces of 100 N m at the motor.
torque = 100.0
ratio_1 = train.body("g1")["teeth"] / train.body("p1")["teeth"]
load = {
    "p1-g1": torque / train.body("p1")["base_radius"],
    "p2-g2": torque * ratio_1 / train.body("p2")["base_radius"],
}
# the motor turns p1 clockwise (the file's driver_sense = -1): the runouts turn so
r = gt.runup(train, input="motor", rpm=gt.Sweep(100, 3000, 300), damping=0.02, load=load, sense=-1)
for m, per in r.mesh_force.items():
    i = int(per["total"].argmax())
    print(
        f"{m}: F_static {load[m]:.0f} N, max F_dyn {per['total'][i]:.0f} N at "
        f"{r.speeds_rpm[i]:.0f} rpm, max K_v {r.k_v[m].max():.3f}"
    )
    for key, v in per.items():
        if key != "total":
            print(f"    {str(key):<28} max {v.max():9.2f} N")

ax = c.plot()
ax.figure.set_size_inches(9, 6)
ax2 = r.plot()
if len(sys.argv) > 1:
    from geartrain.views.plotting import save_figure

    out = Path(sys.argv[1])
    save_figure(ax.figure, out / "two_stage_campbell.png", overwrite=True)
    save_figure(ax2.figure, out / "two_stage_runup.png", overwrite=True)
else:
    plt.show()
