"""Building a train is linear in its elements: element lookups are dictionary hits.

Builds chains of N gears (each with its bearing to ground, joined by meshes: 2N - 1
elements) through the public API and prints the median build time, the time per
element and the growth exponent between sizes; per-element time staying flat (exponent
near 1) is the claim. Timings are medians of repeated builds in this process.

Run: python benchmarks/bench_build.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import geartrain as gt


def build(n: int) -> gt.GearTrain:
    t = gt.GearTrain(f"chain-{n}")
    for i in range(n):
        t.add_gear(f"g{i}", mass=1.0, inertia=1e-3, base_radius=0.05, bearing=(1e8, 1e8))
        if i:
            t.add_mesh(f"g{i - 1}", f"g{i}", stiffness=1e8)
    return t


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=5)
    a = p.parse_args()
    sizes = (500, 1000, 2000, 4000, 8000)
    times = []
    print(f"building chains of N gears (2N - 1 elements), median of {a.repeat}")
    for n in sizes:
        samples = []
        for _ in range(a.repeat):
            t0 = time.perf_counter()
            build(n)
            samples.append(time.perf_counter() - t0)
        times.append(statistics.median(samples))
        print(
            f"  N = {n:5d}: {times[-1] * 1e3:8.1f} ms, "
            f"{times[-1] / (2 * n - 1) * 1e6:6.2f} us per element"
        )
    for (n0, t0), (n1, t1) in zip(zip(sizes, times), zip(sizes[1:], times[1:])):
        print(f"  growth exponent {n0} -> {n1}: {np.log(t1 / t0) / np.log(n1 / n0):.2f}")
    worst = max(
        np.log(t1 / t0) / np.log(n1 / n0)
        for t0, t1, n0, n1 in zip(times, times[1:], sizes, sizes[1:])
    )
    print(f"target: exponent <= 1.2 (linear): {'met' if worst <= 1.2 else 'NOT met'} ({worst:.2f})")


if __name__ == "__main__":
    main()
