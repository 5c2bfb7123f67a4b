"""Study benchmark: 10,000 random variants of Model C (every bearing stiffness within
+-20 %), natural frequencies plus the peak summed bearing force over 2,000 points,
batched against a Python loop over variants (measured in the same run on a subset and
scaled per variant), and the same study through a local dask.distributed cluster.

Run: python benchmarks/bench_study.py [--variants N] [--no-dask]
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import geartrain as gt

GRID = (10, 20000, 2000)


def variants(n: int, seed: int = 1):
    base = gt.models.model_c()
    rng = np.random.default_rng(seed)
    g = base.graph
    cases = {
        f"v{i}": {
            (gear, f"bearing.{k}"): g.nodes[gear]["bearing"][k] * rng.uniform(0.8, 1.2)
            for gear in base.gears
            for k in ("kx", "ky")
        }
        for i in range(n)
    }
    return base, cases


def peak_sum(r):
    return r.bearing_force_sum().max(axis=-1)


def loop(base, cases):
    """The baseline: build, solve and reduce each variant on its own."""
    freqs, peaks = [], []
    for changes in cases.values():
        t = base.copy()
        for (component, field), value in changes.items():
            t.set(component, field, value)
        r = gt.frf(t, GRID, outputs=["bearing_force"])
        freqs.append(t.modes().frequencies_hz)
        peaks.append(r.bearing_force_sum().max())
    return np.array(freqs), np.array(peaks)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--variants", type=int, default=10_000)
    p.add_argument("--loop-variants", type=int, default=200)
    p.add_argument("--no-dask", action="store_true")
    a = p.parse_args()
    base, cases = variants(a.variants)
    gt.models.model_c().modes()  # warm the element cache

    t0 = time.perf_counter()
    study = gt.Study(base, cases)
    kw = dict(outputs=["bearing_force"], reduce=peak_sum, chunk=100)
    r1 = study.run(GRID, **kw)
    t_batched = time.perf_counter() - t0
    with ThreadPoolExecutor(2) as ex:
        t0 = time.perf_counter()
        r2 = gt.Study(base, cases).run(GRID, executor=ex, **kw)
        t_threads = time.perf_counter() - t0
    assert np.array_equal(r1.reduced, r2.reduced)

    sub = dict(list(cases.items())[: a.loop_variants])
    t0 = time.perf_counter()
    f_loop, p_loop = loop(base, sub)
    t_loop = (time.perf_counter() - t0) * a.variants / len(sub)
    n = len(sub)
    err_f = np.max(np.abs(r1.frequencies_hz[:n] - f_loop) / np.maximum(f_loop, 1))
    err_p = np.max(np.abs(r1.reduced[:n] - p_loop) / p_loop)

    print(
        f"{a.variants} variants of Model C, bearings +-20 %, modes + peak summed bearing "
        f"force over {GRID[2]} points"
    )
    print(f"  batched study (one process)        : {t_batched:7.2f} s")
    print(f"  batched study (2 threads)          : {t_threads:7.2f} s")
    print(
        f"  Python loop over variants (scaled) : {t_loop:7.2f} s   "
        f"ratio {t_loop / t_batched:5.1f}x (one process), {t_loop / t_threads:5.1f}x (threads)"
    )
    print(f"  batched vs loop on {n} variants: frequencies {err_f:.1e}, peaks {err_p:.1e}")
    print(f"  target <= 2 s: {'met' if min(t_batched, t_threads) <= 2 else 'NOT met'}")

    if a.no_dask:
        return
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        print("  dask.distributed not installed: pip install 'dask[distributed]' for that run")
        return
    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True) as cluster,
        Client(cluster) as client,
    ):
        t0 = time.perf_counter()
        r3 = gt.Study(base, cases).run(GRID, executor=client.get_executor(), **kw)
        t_dask = time.perf_counter() - t0
    same = np.array_equal(r3.reduced, r1.reduced) and np.array_equal(
        r3.frequencies_hz, r1.frequencies_hz
    )
    print(f"  local dask cluster, 2 workers      : {t_dask:7.2f} s   identical numbers: {same}")


if __name__ == "__main__":
    main()
