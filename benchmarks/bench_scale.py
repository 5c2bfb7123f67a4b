"""Scale honesty (issue 11): the largest gear chains, modes plus an FRF of every
bearing force, each size in a fresh process so that its peak memory is its own.

One :class:`geartrain.HarmonicAnalysis` gives both: "modes" is its preparation
(assembly, the eigensolution with its refinement, the output channels), "modes + FRF"
adds the response.

Targets: a 3,000-gear chain, modes + a 2,000-point FRF, in <= 30 s and <= 4 GB; and
the largest chain that modes + a 500-point FRF handle within 8 GB (the memory check
refuses larger ones up front, before assembling).

Run: python benchmarks/bench_scale.py [--sizes 1000 2000 3000] [--points 500 2000]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

CHILD = r"""
import json, resource, sys, time, warnings
sys.path.insert(0, sys.argv[1])
from chains import chain
import geartrain as gt
warnings.simplefilter("ignore")
n, points = int(sys.argv[2]), int(sys.argv[3])
t = chain(n)
t0 = time.perf_counter()
try:
    # one analysis gives both: its natural frequencies (and shapes), then the response
    a = gt.HarmonicAnalysis(t, outputs=["bearing_force"])
    hz = (a.omega2 ** 0.5) / (2 * 3.141592653589793)
    t1 = time.perf_counter()
    r = a.response((10, 20000, points))
    t2 = time.perf_counter()
    out = {"dofs": len(t.dofs), "modes_s": t1 - t0, "total_s": t2 - t0, "outputs": len(r.outputs)}
except gt.GearTrainError as err:
    out = {"dofs": len(t.dofs), "refused": str(err)[:160], "after_s": time.perf_counter() - t0}
out["peak_gb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6
print(json.dumps(out))
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000, 3000])
    ap.add_argument("--points", type=int, nargs="+", default=[500, 2000])
    ap.add_argument("--limit", default="8G", help="GEARTRAIN_MEMORY_LIMIT of the runs")
    ap.add_argument("--repeat", type=int, default=1, help="fresh runs per size (median)")
    args = ap.parse_args()
    env = {**os.environ, "GEARTRAIN_MEMORY_LIMIT": args.limit}
    here = str(Path(__file__).parent)
    print(f"chains, modes + FRF of every bearing force (memory limit {args.limit})")
    for points in args.points:
        for n in args.sizes:
            runs = []
            for _ in range(args.repeat):
                p = subprocess.run(
                    [sys.executable, "-c", CHILD, here, str(n), str(points)],
                    capture_output=True,
                    text=True,
                    env=env,
                )
                if p.returncode:
                    break
                runs.append(json.loads(p.stdout.strip().splitlines()[-1]))
            if not runs:
                print(f"  N = {n:5d}, {points} points: failed: {p.stderr.strip()[-300:]}")
                continue
            r = runs[0]
            if "refused" not in r:  # medians over the runs
                for key in ("modes_s", "total_s", "peak_gb"):
                    r[key] = statistics.median(x[key] for x in runs)
            if "refused" in r:
                print(
                    f"  N = {n:5d} ({r['dofs']} DOF), {points} points: refused after "
                    f"{r['after_s']:.2f} s, peak {r['peak_gb']:.2f} GB: {r['refused']}"
                )
            else:
                print(
                    f"  N = {n:5d} ({r['dofs']} DOF), {points} points: modes {r['modes_s']:.1f} s,"
                    f" modes + FRF {r['total_s']:.1f} s, peak {r['peak_gb']:.2f} GB"
                )


if __name__ == "__main__":
    main()
