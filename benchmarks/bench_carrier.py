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
printed). Times are medians of ``--repeat`` interleaved rounds in this process (the
loop runs in the first ``--loop-repeat`` of them); each ratio is the median of the
rounds' own ratios. BLAS runs on one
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

    # interleaved rounds (batched, campbell, loop, batched, ...) so that a change in the
    # shared machine's load falls on all three alike; the loop runs in the first
    # --loop-repeat rounds and each ratio is the median of those rounds' own ratios
    t_b, t_c, t_l = [], [], []
    for r in range(max(args.repeat, args.loop_repeat)):
        dt, f_batch = median_time(batched, 1)
        t_b.append(dt)
        dt, c = median_time(campbell, 1)
        t_c.append(dt)
        if r < args.loop_repeat:
            dt, f_loop = median_time(loop, 1)
            t_l.append(dt)
    t_batch, t_camp, t_loop = (statistics.median(t) for t in (t_b, t_c, t_l))
    n_pair = len(t_l)
    r_batch = statistics.median(t_l[i] / t_b[i] for i in range(n_pair))
    r_camp = statistics.median(t_l[i] / t_c[i] for i in range(n_pair))
    flexible = f_loop > 0
    diff = np.max(np.abs(f_batch - f_loop)[flexible] / f_loop[flexible])
    n_dof = len(train.dofs)
    print(f"{train.name}: {n_dof} DOF, carrier turning, {args.speeds} speeds 0-{TOP_RPM:g} rpm")
    print(f"  batched frequencies (speed_frequencies)   {t_batch * 1e3:9.1f} ms (median)")
    print(f"  gt.campbell (with {len(c.crossings)} crossings)     {t_camp * 1e3:9.1f} ms (median)")
    print(f"  loop of gt.modes_at_speed               {t_loop * 1e3:9.1f} ms (median)")
    print(f"  max relative difference batched vs loop  {diff:.1e}")
    print(
        f"  ratio loop / batched frequencies         {r_batch:9.1f}x (target >= 20x; "
        f"median of {n_pair} interleaved rounds)"
    )
    print(f"  ratio loop / gt.campbell                 {r_camp:9.1f}x")


if __name__ == "__main__":
    main()
