"""Stability-chart benchmark: a 200 x 50 chart (input speed x contact ratio) of a spur
pair with lateral DOFs, batched exact monodromy against a loop of ``solve_ivp``.

The train (8 DOF, examples/spur_pair_varying.toml): a motor inertia (theta) -> shaft ->
pinion (x, y, theta; 23 teeth) meshing with a gear (x, y, theta; 61 teeth) -> shaft ->
load inertia (theta), both gears on x/y bearings; one rigid-body mode (the free drive).
The mesh stiffness is rectangular (``ratio = 1.5``), its contact ratio one axis of the
chart (1.1 ... 1.95), the pinion speed the other (500 ... 12,000 rpm); modal damping ``Z = 0.01``.

* ``gt.stability_chart``: every grid point's Floquet multipliers, from the exact
  product of matrix exponentials over the mesh period's two constant pieces, batched
  over speeds and contact ratios, with the variants' trains built and checked, the
  unstable regions found and labelled.
* The loop: at each grid point, the monodromy matrix of the same system (the reduced
  ``M``, ``C``, ``K(t)``, 16 states) by ``solve_ivp`` (DOP853, rtol 1e-8) of the
  fundamental matrix, restarted at each stiffness switch, then its eigenvalues: what a
  chart costs point by point. It runs on ``--loop-points`` grid points drawn at random
  (fixed seed); its time for the whole grid is **extrapolated** from their mean time
  per point (stated as such in the output). A few of them are checked against the
  batched result (the same largest multiplier to 1e-6).

Times are medians of ``--repeat`` runs; the ratio compares the two measured in the same
run. BLAS runs on one thread unless ``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` are
set.

Run: python benchmarks/bench_stability.py [--speeds 200] [--ratios 50] [--repeat 3]
[--loop-points 30]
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
from scipy.integrate import solve_ivp  # noqa: E402

import geartrain as gt  # noqa: E402
from geartrain.analysis.floquet import modal_system  # noqa: E402
from geartrain.numeric.parametric import parametric  # noqa: E402

ZETA = 0.01
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def spur_pair() -> gt.GearTrain:
    """Motor - pinion / gear - load, gears on x/y bearings: 8 DOF."""
    return gt.load(EXAMPLES / "spur_pair_varying.toml")


def loop_point(train, eps: float, rpm: float) -> float:
    """Largest Floquet multiplier modulus at one grid point by solve_ivp."""
    t = train.copy()
    t.set("p-g", "variation", {**train.table("p-g", "variation"), "contact_ratio": eps})
    P = parametric(t)
    ms = modal_system(P, ZETA)
    # the same modal damping in the reduced coordinates: C = M Phi diag(2 Z w) Phi^T M
    C = P.M @ ms.Phi @ np.diag(2 * ZETA * ms.omega) @ ms.Phi.T @ P.M
    (e,) = P.elements
    f = 23 * rpm / 60.0
    T = 1.0 / f
    v = e.variation
    cuts = sorted({0.0, T, *(((x % 1.0) * T) for x in (v.phase, v.phase + v.fraction))})
    n = P.n
    Minv = np.linalg.inv(P.M)
    Y = np.eye(2 * n)
    for a, b in zip(cuts[:-1], cuts[1:]):
        if b - a <= 0:
            continue
        K = P.stiffness(np.array([f * (a + b) / 2]))
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
        sol = solve_ivp(
            lambda _, y, A=A: (A @ y.reshape(2 * n, -1)).ravel(),
            (a, b),
            Y.ravel(),
            method="DOP853",
            rtol=1e-8,
            atol=1e-10,
        )
        Y = sol.y[:, -1].reshape(2 * n, 2 * n)
    mu = np.abs(np.linalg.eigvals(Y))
    # the rigid-body mode's multiplier 1 (twice) is not a result: leave it out
    return float(np.sort(mu[np.argsort(np.abs(mu - 1.0))[2:]])[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--speeds", type=int, default=200)
    ap.add_argument("--ratios", type=int, default=50)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument(
        "--loop-points", type=int, default=30, help="grid points the loop runs (>= grid: all)"
    )
    args = ap.parse_args()
    train = spur_pair()
    eps = np.linspace(1.1, 1.95, args.ratios)
    rpm = gt.Sweep(500.0, 12000.0, args.speeds)
    vary = ("p-g", "variation.contact_ratio", eps)
    gt.stability_chart(train, input="p", rpm=rpm, vary=vary, damping=ZETA)  # warm caches
    times = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        chart = gt.stability_chart(train, input="p", rpm=rpm, vary=vary, damping=ZETA)
        times.append(time.perf_counter() - t0)
    batched = statistics.median(times)
    points = args.speeds * args.ratios
    rng = np.random.default_rng(1)
    pick = rng.choice(points, size=min(args.loop_points, points), replace=False)
    per_point, worst = [], 0.0
    for k in pick:
        i, j = divmod(int(k), args.speeds)
        t0 = time.perf_counter()
        mu = loop_point(train, float(eps[i]), float(chart.speeds_rpm[j]))
        per_point.append(time.perf_counter() - t0)
        worst = max(worst, abs(mu - chart.max_multiplier[i, j]))
    loop = statistics.mean(per_point) * points
    # the ratio line itself says whether the loop's time was measured or extrapolated
    how = (
        f"loop MEASURED on all {points} points"
        if len(pick) == points
        else f"loop EXTRAPOLATED from {len(pick)} of {points} points"
    )
    print(f"train: {train.name} ({len(train.dofs)} DOF), chart {args.speeds} speeds x "
          f"{args.ratios} contact ratios = {points} points, {chart.method}")  # fmt: skip
    print(f"unstable points: {int(chart.unstable.sum())}, regions: {len(chart.regions)}")
    print(f"batched gt.stability_chart: median {batched:.3f} s of {args.repeat} runs")
    print(f"solve_ivp loop: {statistics.median(per_point) * 1e3:.1f} ms per point (median of "
          f"{len(pick)} random points), {loop:.1f} s for the grid ({how}: mean "
          f"{statistics.mean(per_point) * 1e3:.1f} ms per point)")  # fmt: skip
    print(f"largest difference of max |mu| on those points: {worst:.2e}")
    print(f"ratio loop / batched: {loop / batched:.0f}x ({how})")


if __name__ == "__main__":
    main()
