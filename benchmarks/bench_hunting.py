"""Hunting orders in the time domain (issue 24, "hunting"): what a 23:61 pair, whose
hunting cycle is 1,403 mesh cycles, costs in gt.periodic and gt.simulate.

* ``classes``: ``gt.periodic`` at a fixed truncation ``H`` (the classes ``q mod L``
  solved apart, each a shifted balance on the mesh frequency) against one balance
  over the hunting cycle as its base period (``f_m / L``: ``L`` times the harmonics,
  every line in one system), the method the classes replace: the same lines
  (agreement printed beside the ratio).
* ``periodic``: ``gt.periodic`` to its default ``tol`` (the doubling of ``H``), every
  line of the series above rounding (both gears with a pitch spread).
* ``inputs``: the simulation's inputs over two hunting cycles on its grid, the
  hunting lines by one inverse FFT against the term-by-term sum over the same times
  (the path any time off the grid takes): the same numbers.
* ``simulate``: ``gt.simulate`` over two hunting cycles to its default ``rtol``.

CPU times (``time.process_time``), medians of ``--repeat`` runs in this process,
interleaved; ratios compare times measured in the same run. BLAS on one thread unless
``OMP_NUM_THREADS`` is set.

Run: python benchmarks/bench_hunting.py [--repeat R] [--harmonics H] [--orders N]
[--no-simulate]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

for _key in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_key, "1")

import numpy as np  # noqa: E402

import geartrain as gt  # noqa: E402
import geartrain.errors  # noqa: E402, F401
from geartrain.analysis import simulate as sim_mod  # noqa: E402
from geartrain.analysis.hill import HillSystem  # noqa: E402
from geartrain.analysis.orders import hunting_lines, series_orders  # noqa: E402

RPM = 1500.0
MESH = "pinion-wheel"

TRAIN = """
name = "{z1}:{z2} pair with pitch spread"
units = "m-N-s"
[inertias.motor]
inertia = 0.01
[inertias.load]
inertia = 0.5
[gears.pinion]
teeth = {z1}
module = 3e-3
face_width = 0.03
bore = 0.025
bearing = {{ kx = 5e8, ky = 5e8 }}
flank = {{ pitch_spread = {{ std = "3 um", seed = 1 }} }}
[gears.wheel]
teeth = {z2}
module = 3e-3
face_width = 0.03
bore = 0.04
bearing = {{ kx = 8e8, ky = 8e8 }}
flank = {{ pitch_spread = {{ std = "3 um", seed = 2 }} }}
[[meshes]]
driver = "pinion"
driven = "wheel"
stiffness = "iso6336"
ste = {{ model = "contact", torque = "150 N m", positions = 32, orders = {orders} }}
variation = {{ model = "contact" }}
[[shafts]]
between = ["motor", "pinion"]
stiffness = 2.0e4
[[shafts]]
between = ["wheel", "load"]
stiffness = 4.0e5
"""


def cpu(fn):
    t0 = time.process_time()
    out = fn()
    return time.process_time() - t0, out


def one_balance(train, H: int):
    """Every line in one balance whose fundamental is the hunting cycle's."""
    system = HillSystem(train, damping=0.03)
    (L, _), *_ = system.hunting.values()
    own = series_orders(system.series) + hunting_lines(system.hunting)
    by = {h: gt.Excitation(harmonic=h) for h in own}
    f0, p, per = system.frequencies("motor", [MESH])
    slow = {m: v * L for m, v in p.items()}
    groups = system.input_lines(RPM, f0 / L, slow, per, by, {})
    return L, f0 * RPM, system.lines(RPM, f0 / L, slow, groups, H * L, H * L)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--harmonics", type=int, default=16)
    ap.add_argument("--orders", type=int, default=4, help="STE mesh orders kept")
    ap.add_argument("--no-simulate", action="store_true")
    a = ap.parse_args()

    H = a.harmonics
    for z1, z2 in ((25, 49), (23, 61)):
        src = TRAIN.format(orders=a.orders, z1=z1, z2=z2)
        t_load, train = cpu(lambda src=src: gt.loads(src))
        g = train.element(MESH).attrs["geometry"]["ste_hunting"]
        amp = np.abs(np.array(g["amplitude"]))
        lines = hunting_lines(HillSystem(train, damping=0.03).hunting)
        classes = {h.numerator % h.denominator * (g["cycles"] // h.denominator) for h in lines}
        print(
            f"{z1}:{z2}, hunting cycle {g['cycles']} mesh cycles; {len(amp)} series lines, "
            f"{len(lines)} hunting lines above rounding in {len(classes)} classes; "
            f"contact analysis + load {t_load:.2f} s"
        )
        apart, together = [], []
        for _ in range(a.repeat):
            ta, r = cpu(lambda t=train: gt.periodic(t, "motor", RPM, damping=0.03, harmonics=H))
            apart.append(ta)
            try:
                tb, (L, fm, (freq, Y)) = cpu(lambda t=train: one_balance(t, H))
            except gt.errors.ParameterError as e:
                print(f"  one balance over the hunting cycle: refused ({str(e)[:90]}...)")
                break
            together.append(tb)
        ma = statistics.median(apart)
        if not together:
            print(f"  classes   H = {H}: apart {ma:.3f} s")
            continue
        at = {round(f / fm * L): i for i, f in enumerate(freq)}
        top = np.abs(Y).max(axis=0)
        top[top == 0] = np.inf  # an output that is zero throughout (a held coordinate)
        inner = r.frequency_hz <= H / 4 * fm
        diff = max(
            float((np.abs(r.spectrum.values[i] - Y[at[round(f / fm * L)]]) / top).max())
            for i, f in zip(np.flatnonzero(inner), r.frequency_hz[inner])
        )
        mb = statistics.median(together)
        print(
            f"  classes   H = {H}: apart {ma:.3f} s, one balance over the hunting cycle "
            f"({2 * H * L + 1} harmonics) {mb:.3f} s, ratio {mb / ma:.1f}x; agreement "
            f"{diff:.1e} of each output's largest line ({int(inner.sum())} lines)"
        )

    runs = [cpu(lambda: gt.periodic(train, "motor", RPM, damping=0.03)) for _ in range(a.repeat)]
    t_p = statistics.median(t for t, _ in runs)
    r = runs[-1][1]
    print(
        f"23:61 periodic  default tol: {t_p:.2f} s, H = {r.harmonics}, truncation error "
        f"{r.truncation_error:.1e}, {len(r.frequency_hz)} lines"
    )

    model, _, _ = sim_mod._prepare(
        train, 1.0, None, "newmark", input="motor", backlash=None, load=None,
        excitation=None, damping=0.03, outputs=None, reaction=None,
    )  # fmt: skip
    hz, f_ref = model.frequencies(RPM)
    N = sim_mod.DEFAULT_STEPS
    t = np.arange(2 * model.cycles * N + 1) / (f_ref * N)
    shifted = t + model.cycles / f_ref  # a whole period on: off the grid from 0
    fast, slow = [], []
    for _ in range(a.repeat):
        model._amplitudes = {}
        tf, (u, ud) = cpu(lambda: sim_mod._inputs(model, hz, f_ref, t))
        ts, (w, wd) = cpu(lambda: sim_mod._inputs(model, hz, f_ref, shifted))
        fast.append(tf)
        slow.append(ts)
    agree = float(np.abs(u - w).max() / np.abs(u).max())
    mf, ms = statistics.median(fast), statistics.median(slow)
    print(
        f"23:61 inputs    {len(t)} samples: FFT {mf:.3f} s, term by term {ms:.3f} s, ratio "
        f"{ms / mf:.1f}x; agreement {agree:.1e} of the largest input"
    )

    if a.no_simulate:
        return
    duration = 2 * model.cycles / f_ref
    t_s, s = cpu(lambda: gt.simulate(train, duration, input="motor", rpm=RPM, damping=0.03))
    print(
        f"23:61 simulate  {duration:.3g} s (two hunting cycles): {t_s:.1f} s, runs {s.runs}, "
        f"accuracy {s.accuracy:.1e}, window {s.window.stop - s.window.start} samples"
    )


if __name__ == "__main__":
    main()
