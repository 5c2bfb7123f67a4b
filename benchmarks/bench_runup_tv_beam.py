"""The cost of beam outputs in the time-varying run-up (``gt.runup(...,
time_varying=True, outputs=[...])``): the same run-up with and without every beam
element's four output kinds, on the helical pair on beam shafts of
tests/test_runup_tv_beam.py (``--elements`` per shaft).

Both runs solve the same periodic states; the beam outputs add rows to the recovery.
The mesh and bearing forces of the two runs are the same answer: their largest
difference, relative to each curve's largest value, is printed beside the ratio (the
periodic state chooses its truncation over all its outputs, so with beam outputs it
may take more harmonics: a difference within its tolerance). Times are CPU times
(``time.process_time``), medians of ``--repeat`` interleaved pairs after one warm-up
pair. BLAS runs on one thread unless ``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS``
are set.

Run: python benchmarks/bench_runup_tv_beam.py [--repeat R] [--speeds N] [--elements E]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

for _key in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_key, "1")

import numpy as np  # noqa: E402

import geartrain as gt  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from test_runup_tv_beam import BEAM_KINDS, VARIATION, helical_pair  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--speeds", type=int, default=30)
    ap.add_argument("--elements", type=int, default=8)
    args = ap.parse_args()
    t = helical_pair(VARIATION, elements=args.elements)
    kw = dict(input="a", rpm=gt.Sweep(500, 6000, args.speeds), orders=(1, 2, 3), damping=0.02)
    n_beam = sum(1 for e in t.elements() if e.kind == "beam")

    def run(tv, beams):
        outputs = list(BEAM_KINDS) if beams else None
        t0 = time.process_time()
        r = gt.runup(t, **kw, time_varying=tv, outputs=outputs)
        return time.process_time() - t0, r

    print(f"{t.name}: {len(t.dofs)} DOFs, {n_beam} beam elements, {args.speeds} speeds, "
          f"orders 1-3, median of {args.repeat} interleaved pairs (CPU s)")  # fmt: skip
    for tv in (True, False):
        run(tv, False), run(tv, True)  # warm-up: caches, compiled kernels
        plain, beams = [], []
        for _ in range(args.repeat):
            a, ra = run(tv, False)
            b, rb = run(tv, True)
            plain.append(a)
            beams.append(b)
        # relative to each curve's largest value: the periodic state's truncation is
        # chosen over all its outputs, so the beam outputs may move H (within its tol)
        curves = [(ra.mesh_force[m]["total"], rb.mesh_force[m]["total"]) for m in ra.mesh_force]
        curves += [
            (ra.bearing_force[g]["total"], rb.bearing_force[g]["total"]) for g in ra.bearing_force
        ]
        diff = max(float(np.max(np.abs(x - y)) / np.max(np.abs(x))) for x, y in curves)
        a, b = statistics.median(plain), statistics.median(beams)
        label = "time-varying" if tv else "constant    "
        print(f"{label}: without {a:.3f} s, with beam outputs {b:.3f} s, ratio {b / a:.2f} "
              f"(forces agree to {diff:.1e} relative)")  # fmt: skip


if __name__ == "__main__":
    main()
