"""FRF benchmark: the modal fast path against per-frequency and stacked direct solves,
and scaling over gear chains. Timings are medians of repeated runs in this process;
ratios compare methods measured in the same run.

Run: python benchmarks/bench_frf.py [--quick]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from chains import chain  # noqa: E402

import geartrain as gt  # noqa: E402
from geartrain.numeric.assembly import assemble, element_groups  # noqa: E402
from geartrain.numeric.channels import build_channels  # noqa: E402


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def model_c_comparison(points: int, repeat: int):
    train = gt.models.model_c()
    f = gt.frequency_grid((10, 20000, points))
    w = 2 * np.pi * f
    # the baselines get the assembled matrices for free: only their solves are timed
    system = assemble(train, element_groups(train))
    modes = train.modes()
    c = 2 * 0.01 * modes.omega * ~modes.rigid
    C = system.M @ (modes.shapes * c) @ modes.shapes.T @ system.M
    ch = build_channels(system.groups, system.dofs)
    u = gt.Excitation().amplitudes(ch.inputs, ch.defaults, f[:1])[0]
    F = ch.G @ u
    Cq, feed = ch.Cq, ch.D @ u

    def loop():
        Y = np.empty((len(f), Cq.shape[0]), dtype=complex)
        for i, wi in enumerate(w):
            q = np.linalg.solve(system.K - wi**2 * system.M + 1j * wi * C, F)
            Y[i] = Cq @ q + feed
        return Y

    def stacked():
        A = system.K - (w**2)[:, None, None] * system.M + 1j * w[:, None, None] * C
        q = np.linalg.solve(A, np.broadcast_to(F, (len(f), len(F)))[..., None])[..., 0]
        return q @ Cq.T + feed

    end_to_end = lambda: gt.frf(train, f, damping=0.01)  # noqa: E731 - assembly, modes, FRF
    end_to_end()  # warm the element cache (first-use sympy derivation is not an FRF cost)
    t_e2e, _ = median_time(end_to_end, repeat)
    # like the baselines, the FRF stage alone starts from the assembled, decomposed model
    prepared = gt.HarmonicAnalysis(train, damping=0.01)
    t_fast, r = median_time(lambda: prepared.response(f), repeat)
    t_prep, _ = median_time(lambda: gt.HarmonicAnalysis(train, damping=0.01), repeat)
    t_stack, y_stack = median_time(stacked, repeat)
    t_loop, y_loop = median_time(loop, max(1, repeat // 2))
    assert np.allclose(y_stack, y_loop, rtol=1e-9, atol=1e-12 * np.abs(y_loop).max())
    # same numbers, every output
    ref = np.abs(y_loop).max(axis=0)
    err = np.max(np.abs(r.values - y_loop) / np.where(ref > 0, ref, 1))
    print(f"Model C, every output ({len(r.outputs)}), {points} frequencies")
    print(f"  fast path, FRF stage (modal)   : {t_fast * 1e3:9.1f} ms")
    print(
        f"  fast path, end to end          : {t_e2e * 1e3:9.1f} ms   (assembly + modes + FRF;"
        f" loop / end-to-end = {t_loop / t_e2e:.0f}x; end-to-end / stage = {t_e2e / t_fast:.2f}x)"
    )
    print(f"  preparation alone              : {t_prep * 1e3:9.1f} ms")
    print(
        f"  (b) stacked direct solve       : {t_stack * 1e3:9.1f} ms"
        f"   ratio {t_stack / t_fast:7.1f}x"
    )
    print(
        f"  (a) loop of numpy.linalg.solve : {t_loop * 1e3:9.1f} ms   ratio {t_loop / t_fast:7.1f}x"
    )
    print(f"  max difference fast vs loop, relative to each output's peak: {err:.1e}")
    return t_loop / t_fast, t_e2e / t_fast


def scaling(sizes, points: int, repeat: int):
    print(
        f"\nChains of N gears: modes + {points}-point FRF of every bearing force"
        f" (median of {repeat})"
    )
    times = []
    for n in sizes:
        t = chain(n)
        t_modes, _ = median_time(t.modes, repeat)
        t_all, _ = median_time(
            lambda t=t: gt.frf(t, (10, 20000, points), outputs=["bearing_force"]), repeat
        )
        times.append(t_all)
        print(
            f"  N = {n:5d} ({len(t.dofs):5d} DOF): modes {t_modes:7.3f} s,"
            f" modes + FRF {t_all:7.3f} s"
        )
    for (n0, t0), (n1, t1) in zip(zip(sizes, times), zip(sizes[1:], times[1:])):
        print(f"  growth exponent {n0} -> {n1}: {np.log(t1 / t0) / np.log(n1 / n0):.2f}")
    return times[-1]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quick", action="store_true", help="fewer points and repeats (smoke run)")
    a = p.parse_args()
    points, repeat = (2000, 3) if a.quick else (20000, 5)
    sizes = (10, 100, 300) if a.quick else (10, 100, 1000)
    ratio, e2e = model_c_comparison(points, repeat)
    t_big = scaling(sizes, 2000, 1 if a.quick else 3)
    print(
        f"\ntargets: loop ratio >= 100x: {'met' if ratio >= 100 else 'NOT met'} ({ratio:.0f}x); "
        f"largest chain <= 10 s: {'met' if t_big <= 10 else 'NOT met'} ({t_big:.2f} s); "
        f"end to end <= 2x the FRF stage: {'met' if e2e <= 2 else 'NOT met'} ({e2e:.2f}x)"
    )


if __name__ == "__main__":
    main()
