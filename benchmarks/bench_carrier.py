"""Rotating-carrier benchmark: the Campbell diagram of a 5-planet set whose carrier
turns (examples/planetary_5.toml, driven at its carrier), over ``--speeds`` input speeds
(default 1,000), batched over speed against a Python loop of single-speed solves.

* batched: :func:`geartrain.analysis.speed_modes.speed_frequencies` on one prepared problem
  (the gyroscopic state matrices of every speed stacked, one batched ``eigh``, or the
  batched general ``eig`` where the free rotation diverges), and the whole
  ``gt.campbell`` (frequencies, lines, crossings on the speed-dependent curves, the
  modes at every crossing speed for the energy fractions and whirl labels);
* the loop: ``gt.modes_at_speed(train, input=..., rpm=n)`` at every speed through the public
  API (assembly, turning-frame terms, the state-space solution, shapes and whirl), its
  frequencies stacked: what the diagram's frequencies cost solved speed by speed.

The batched frequencies are checked against the loop's (max relative difference
printed). Times are medians of ``--repeat`` runs in this process (the loop:
``--loop-repeat``); the ratios compare measurements of the same run. BLAS runs on one
thread unless ``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` are set.

Run: python benchmarks/bench_carrier.py [--speeds N] [--repeat R] [--loop-repeat L]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

for _key in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_key, "1")

import numpy as np  # noqa: E402

import geartrain as gt  # noqa: E402
from geartrain.analysis.speed_modes import speed_frequencies, speed_problem  # noqa: E402

TRAIN = Path(__file__).resolve().parents[1] / "examples" / "planetary_5.toml"
INPUT = "s5.carrier"
TOP_RPM = 6000.0


def median_time(fn, repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--loop-repeat", type=int, default=3)
    args = ap.parse_args()
    train = gt.load(TRAIN)
    speeds = np.linspace(0.0, TOP_RPM, args.speeds)
    gt.modes_at_speed(train, input=INPUT, rpm=1000.0)  # code generation, imports: not timed

    def batched():
        return speed_frequencies(speed_problem(train, INPUT), speeds)

    def campbell():
        return gt.campbell(train, input=INPUT, rpm=gt.Sweep(0.0, TOP_RPM, args.speeds))

    def loop():
        return np.array(
            [gt.modes_at_speed(train, input=INPUT, rpm=n).frequencies_hz for n in speeds]
        )

    t_batch, f_batch = median_time(batched, args.repeat)
    t_camp, c = median_time(campbell, args.repeat)
    t_loop, f_loop = median_time(loop, args.loop_repeat)
    flexible = f_loop > 0
    diff = np.max(np.abs(f_batch - f_loop)[flexible] / f_loop[flexible])
    n_dof = len(train.dofs)
    print(f"{train.name}: {n_dof} DOF, carrier turning, {args.speeds} speeds 0-{TOP_RPM:g} rpm")
    print(f"  batched frequencies (speed_frequencies)   {t_batch * 1e3:9.1f} ms (median)")
    print(f"  gt.campbell (with {len(c.crossings)} crossings)     {t_camp * 1e3:9.1f} ms (median)")
    print(f"  loop of gt.modes_at_speed               {t_loop * 1e3:9.1f} ms (median)")
    print(f"  max relative difference batched vs loop  {diff:.1e}")
    print(f"  ratio loop / batched frequencies         {t_loop / t_batch:9.1f}x (target >= 20x)")
    print(f"  ratio loop / gt.campbell                 {t_loop / t_camp:9.1f}x")


if __name__ == "__main__":
    main()
