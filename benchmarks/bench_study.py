"""Study benchmark: 10,000 random variants of Model C (every bearing stiffness within
+-20 %), natural frequencies plus the peak summed bearing force over 2,000 points,
batched against a fair Python loop over variants (one eigen-solution and one frequency
response per variant, the same answers; over every variant, or timed on a subset and
scaled per variant only with ``--loop-variants N``, labelled EXTRAPOLATED). The agreement of the
batched study with the loop (frequencies, peaks) is printed beside the ratios.

Each repeat times the batched study and the loop one after the other (interleaved, so
the load of this shared machine falls on both alike) and the medians are quoted, with
the CPU time of this process beside the wall time. The batched study also runs on two
threads, on two worker processes (:func:`geartrain.analysis.study.process_pool`: BLAS
pinned to one thread each, the prepared system unpickled once per worker) and, with
dask.distributed installed, on a local cluster of two workers; the pools are started
and warmed before the clock starts.

``--stream N`` instead streams N/100, N/10 and N variants from a generator (never held)
through ``reduce=`` with a tree fold of :class:`~geartrain.analysis.sampling.Moments` on
a 2-worker local dask cluster (:func:`~geartrain.analysis.study.local_cluster`, or
``--scheduler ADDRESS``), and prints for each count the time per variant (wall, and the
CPU of the workers and of this process, which also runs the scheduler and the nannies),
the peak memory of this process and of each worker and the memory of any other child
process, summed against 1 GB; with ``--check M`` (one of those counts) the same M
variants then run ``--repeat`` times in one process and on the cluster, interleaved in
pairs, the median wall times compared and every run's statistics compared bit for bit
with the streamed run's.

Every timing is printed with the machine load beside it: on this shared machine the
wall time of a run measures its share of the cores as much as its work.

Run: python benchmarks/bench_study.py [--variants N] [--repeat R] [--no-dask]
     python benchmarks/bench_study.py --stream 1000000 [--check 100000] [--repeat R]
"""

from __future__ import annotations

import argparse
import os
import resource
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import geartrain as gt
from geartrain.analysis.harmonic import HarmonicAnalysis
from geartrain.analysis.sampling import Moments, Outputs
from geartrain.analysis.study import DASK_CONFIG, local_cluster, process_pool

GRID = (10, 20000, 2000)
KEYS = [(gear, f"bearing.{k}") for gear in ("p1", "g1", "p2", "g2") for k in ("kx", "ky")]


def variants(n: int, seed: int = 1):
    base = gt.models.model_c()
    rng = np.random.default_rng(seed)
    cases = {
        f"v{i}": {
            (gear, f"bearing.{k}"): base.support(gear)[k] * rng.uniform(0.8, 1.2)
            for gear in base.gears
            for k in ("kx", "ky")
        }
        for i in range(n)
    }
    return base, cases


def stream(n: int, seed: int = 1, block: int = 4096):
    """The same kind of variants as a generator: drawn a block at a time, never held."""
    base = gt.models.model_c()
    nominal = np.array([base.support(g)[k.split(".")[1]] for g, k in KEYS])
    rng = np.random.default_rng(seed)
    for start in range(0, n, block):
        x = nominal * rng.uniform(0.8, 1.2, (min(block, n - start), len(KEYS)))
        for i, row in enumerate(x.tolist(), start):
            yield f"v{i}", dict(zip(KEYS, row))


def peak_sum(r):
    return r.bearing_force_sum().max(axis=-1)


def loop(base, cases):
    """The baseline: build, solve and reduce each variant on its own, one eigen-solution
    per variant (the frequency response's own modes give its natural frequencies; a
    separate ``t.modes()`` would solve each variant twice)."""
    freqs, peaks = [], []
    for changes in cases.values():
        t = base.copy()
        for (component, field), value in changes.items():
            t.set(component, field, value)
        a = HarmonicAnalysis(t, damping=0.01, outputs=["bearing_force"])
        r = a.response(GRID)
        freqs.append(np.sqrt(np.clip(a.omega2, 0.0, None)) / (2 * np.pi))
        peaks.append(r.bearing_force_sum().max())
    return np.array(freqs), np.array(peaks)


def clock(run):
    """Wall and CPU (this process) seconds of ``run()``, and its result."""
    t0, c0 = time.perf_counter(), time.process_time()
    result = run()
    return time.perf_counter() - t0, time.process_time() - c0, result


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--variants", type=int, default=10_000)
    p.add_argument(
        "--loop-variants",
        type=int,
        default=None,
        help="time the loop on the first N variants only and scale it (default: all)",
    )
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--chunk", type=int, default=None, help="cases per chunk (default: auto)")
    p.add_argument("--no-dask", action="store_true")
    p.add_argument("--stream", type=int, default=0, help="stream this many variants")
    p.add_argument("--scheduler", default=None, help="a dask scheduler's address")
    p.add_argument(
        "--check", type=int, default=0, metavar="M", help="--stream: also M of them in one process"
    )
    a = p.parse_args()
    if a.stream:
        return streamed(a)
    base, cases = variants(a.variants)
    kw = dict(outputs=["bearing_force"], reduce=peak_sum, chunk=a.chunk)
    _warm(0)  # the element cache and the compiled loops

    def run(executor=None):
        return gt.Study(base, cases).run(GRID, executor=executor, **kw)

    sub = dict(list(cases.items())[: a.loop_variants or a.variants])
    n = len(sub)
    scale = a.variants / n
    wall, cpu, loop_wall, loop_cpu = [], [], [], []
    for _ in range(a.repeat):  # interleaved: batched, loop, batched, loop ...
        w, c, r1 = clock(run)
        wall.append(w), cpu.append(c)
        w, c, (f_loop, p_loop) = clock(lambda: loop(base, sub))
        loop_wall.append(w * scale), loop_cpu.append(c * scale)
    t_batched, c_batched = np.median(wall), np.median(cpu)
    t_loop, c_loop = np.median(loop_wall), np.median(loop_cpu)
    err_f = np.max(np.abs(r1.frequencies_hz[:n] - f_loop) / np.maximum(f_loop, 1))
    err_p = np.max(np.abs(r1.reduced[:n] - p_loop) / p_loop)
    agree = f"(agreement: frequencies {err_f:.1e}, peaks {err_p:.1e})"

    with ThreadPoolExecutor(2) as ex:
        t_threads = np.median([clock(lambda: run(ex))[0] for _ in range(a.repeat)])
        r2 = run(ex)
    with process_pool(2) as ex:
        list(ex.map(_warm, range(2)))
        t_procs = np.median([clock(lambda: run(ex))[0] for _ in range(a.repeat)])
        r3 = run(ex)
    same = all(_identical(r, r1) for r in (r2, r3))

    print(
        f"{a.variants} variants of Model C, bearings +-20 %, modes + peak summed bearing "
        f"force over {GRID[2]} points (medians of {a.repeat}, interleaved; "
        f"{r1.info['chunks']} chunks); machine load (1, 5, 15 min) now {_load()}"
    )
    label = "Python loop over every variant"
    if n < a.variants:  # a scaled subset: say so
        label = f"Python loop, EXTRAPOLATED ({n} timed, x {scale:g})"
    print(f"  {label:52s}: {t_loop:7.2f} s  (cpu {c_loop:6.2f} s)")
    print(
        f"  {'batched study, one process':52s}: {t_batched:7.2f} s  (cpu {c_batched:6.2f} s)"
        f"   loop / batched = {t_loop / t_batched:5.1f}x wall, {c_loop / c_batched:5.1f}x cpu "
        f"{agree}"
    )
    for label, t in (
        ("batched study, 2 threads", t_threads),
        ("batched study, 2 worker processes", t_procs),
    ):
        print(f"  {label:52s}: {t:7.2f} s   loop / batched = {t_loop / t:5.1f}x {agree}")
    print(f"  numbers identical across the three runs: {same}")
    if a.variants == 10_000:
        print(
            f"  target <= 2 s in one process: {'met' if t_batched <= 2 else 'NOT met'} "
            f"(wall), {'met' if c_batched <= 2 else 'NOT met'} (cpu); "
            f">= 20x the loop: {'met' if t_loop / t_batched >= 20 else 'NOT met'}"
        )

    if a.no_dask:
        return
    try:
        import dask.distributed  # noqa: F401 - the cluster's run needs it
    except ImportError:
        print("  dask.distributed not installed: pip install 'geartrain[parallel]' for that run")
        return
    with local_cluster(2) as cluster, _client(cluster) as client:
        client.run(_warm, 0)
        rows = []
        for _ in range(a.repeat):  # interleaved with one process, as above
            w1, c1, _ = clock(run)
            before = client.run(_cpu)
            w2, c2, r4 = clock(lambda: run(client))
            spent = sum(v - before[k] for k, v in client.run(_cpu).items())
            rows.append((w1, c1, w2, c2, spent))
    w1, c1, w2, c2, spent = np.median(rows, axis=0)
    print(
        f"  {'local dask cluster, 2 workers (local_cluster)':52s}: {w2:7.2f} s   loop / batched = "
        f"{t_loop / w2:5.1f}x; one process (interleaved: {w1:.2f} s wall, cpu {c1:.2f} s) / "
        f"dask = {w1 / w2:4.2f}x wall; cpu: workers {spent:.2f} s + client and scheduler "
        f"{c2:.2f} s; identical numbers: {_identical(r4, r1)}"
    )
    # what the cores gave this session: with the kernel's autogroups on, CPU time is
    # shared fairly between sessions, and every process of a local cluster is in this
    # one: two workers then get together what one process gets alone, and the cluster
    # can win only when the other sessions leave more than a core idle
    print(
        f"  cores this session got: one process {c1 / w1:.2f}, the cluster {(spent + c2) / w2:.2f} "
        f"(workers and client); {_autogroup()}"
    )
    print(f"  machine load (1, 5, 15 min): {_load()}")


def _autogroup() -> str:
    try:
        with open("/proc/sys/kernel/sched_autogroup_enabled") as fh:
            on = fh.read().strip() == "1"
    except OSError:
        return "scheduler autogroups unknown"
    return (
        "autogroups ON: the cores are shared per session, and the cluster is one session"
        if on
        else "autogroups off: the cores are shared per process"
    )


def streamed(a):
    """``--stream N``: the fold of N/100, N/10 and N streamed variants on a 2-worker
    local dask cluster (:func:`~geartrain.analysis.study.local_cluster`, or
    ``--scheduler ADDRESS``): time per variant, CPU of the workers and of this process,
    and the peak memory of every process (this one, which also runs the scheduler and
    the nannies, each worker, and any other child); ``--check M`` also runs M of them
    (one of those counts) in one process and compares the statistics bit for bit."""
    fold = Outputs(("peak_force", "mode1_hz", "mode5_hz"), moments=True)
    kw = dict(outputs=["bearing_force"], reduce=fold, combine=Moments.combine, chunk=a.chunk)
    base = gt.models.model_c()
    _warm(0)

    def run(n, executor=None):
        return gt.Study(base, stream(n)).run(GRID, executor=executor, **kw)

    sizes = sorted({max(1, a.stream // 100), max(1, a.stream // 10), a.stream})
    if a.check and a.check not in sizes:
        raise SystemExit(f"--check {a.check}: one of {sizes}")
    cluster = None if a.scheduler else local_cluster(2)
    rows, folds, pairs = [], {}, []
    print(f"machine load (1, 5, 15 min) at the start: {_load()}", flush=True)
    with _client(a.scheduler or cluster) as client:
        client.run(_warm, 0)
        for n in sizes:
            before = client.run(_cpu)
            w, c, r = clock(lambda n=n: run(n, client))
            spent = sum(v - before[k] for k, v in client.run(_cpu).items())
            workers = client.run(_peak_rss)
            others = _children_rss(exclude=set(client.run(os.getpid).values()))
            total = _peak_rss() + sum(workers.values()) + others
            rows.append((n, w))
            folds[n] = r.reduced
            print(
                f"{n:>9} variants streamed on {len(workers)} dask workers: {w:8.1f} s wall "
                f"({1e6 * w / n:6.1f} us/variant; cpu: workers {1e6 * spent / n:6.1f} us/variant, "
                f"this process {1e6 * c / n:5.1f} us/variant; {r.info['chunks']} chunks); "
                f"peak RSS here {_peak_rss() / 2**20:.0f} MB, workers "
                f"{', '.join(f'{v / 2**20:.0f}' for v in workers.values())} MB, other children "
                f"{others / 2**20:.0f} MB: {total / 2**30:.2f} GB in all "
                f"({'within' if total <= 2**30 else 'ABOVE'} 1 GB); load {_load()}",
                flush=True,
            )
        # one process against the cluster on the same M variants, in interleaved pairs
        # (the load of this shared machine falls on both alike), every fold compared
        for _ in range(a.repeat if a.check else 0):
            w1, c1, one = clock(lambda: run(a.check))
            w2, _, clus = clock(lambda: run(a.check, client))
            same = all(
                np.array_equal(getattr(x.reduced, k), getattr(folds[a.check], k))
                for x in (one, clus)
                for k in ("n", "mean", "m2", "min", "max")
            )
            pairs.append((w1, c1, w2, same))
            print(
                f"  pair: one process {w1:.1f} s wall (cpu {c1:.1f} s), cluster {w2:.1f} s; "
                f"load {_load()}",
                flush=True,
            )
    if cluster is not None:
        cluster.close()
    (n1, w1), (n2, w2) = rows[0], rows[-1]
    print(f"  time per variant, {n2} against {n1}: {w2 / n2 / (w1 / n1):.2f} (1 = linear)")
    m = folds[sizes[-1]]
    for i, name in enumerate(fold.names):
        print(
            f"  {name:10s} mean {m.mean[i]:.6g}  std {m.std[i]:.4g}  min {m.min[i]:.6g}  "
            f"max {m.max[i]:.6g}"
        )
    if pairs:
        w1, c1, w2 = np.median([p[:3] for p in pairs], axis=0)
        print(
            f"  the same {a.check} variants, medians of {len(pairs)} interleaved pairs: one "
            f"process {w1:.1f} s wall (cpu {c1:.1f} s), the 2-worker cluster {w2:.1f} s: one "
            f"process / cluster = {w1 / w2:.2f}x wall; statistics identical to the cluster's "
            f"streamed run bit for bit, every run: {all(p[3] for p in pairs)}"
        )


def _client(address):
    """A dask Client made with the study's dask settings (DASK_CONFIG: its comm keeps
    50 recent messages, not 1,000 chunks of cases)."""
    import dask
    from dask.distributed import Client

    with dask.config.set(DASK_CONFIG):
        return Client(address)


def _cpu(*_) -> float:
    """CPU seconds of this process so far, every thread (a worker's event loop too)."""
    return time.process_time()


def _load() -> str:
    return ", ".join(f"{x:.1f}" for x in os.getloadavg())


def _children_rss(exclude: set) -> int:
    """Resident memory now of every child process of this one (recursively) not in
    ``exclude`` (the workers, whose peaks are measured in them), bytes."""
    import psutil

    total = 0
    for p in psutil.Process().children(recursive=True):
        try:
            if p.pid not in exclude:
                total += p.memory_info().rss
        except psutil.NoSuchProcess:
            pass
    return total


def _peak_rss() -> int:
    """Peak resident memory of this process, bytes (Linux reports kB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def _identical(a, b) -> bool:
    return np.array_equal(a.reduced, b.reduced) and np.array_equal(
        a.frequencies_hz, b.frequencies_hz
    )


def _warm(_):
    """Build and solve once in a worker, so the clock does not time its imports, the
    element derivation or loading the compiled loops (which the kernels choose above a
    size: hence a full chunk)."""
    base, cases = variants(200)
    gt.Study(base, cases).run(GRID, outputs=["bearing_force"], reduce=peak_sum)


if __name__ == "__main__":
    main()
