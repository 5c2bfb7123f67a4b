"""Harmonic balance benchmark (issue 15, item 3): the periodic steady state of a spur
pair and of Model C with rectangular mesh stiffness.

* ``pair``: the 6-DOF spur pair (x, y, theta per gear), ``gt.periodic`` to ``tol=1e-8``
  against ``solve_ivp`` (DOP853, rtol 1e-10, piecewise between the stiffness jumps) run
  from rest until the slowest transient has fallen by e^-17, then one period for the
  Fourier coefficients (tests/hill_reference.py): the same lines to ~1e-7.
* ``hill``: Model C at a fixed truncation ``H``: the structured solve (modes of the mean
  system, the coupling on the meshes' own coordinates by FFT-GMRES) against the dense
  block Hill matrix of all ``n (2 H + 1)`` unknowns solved by LU, the textbook method.
* ``long`` (with ``--long``): Model C's periodic state by ``solve_ivp`` from rest, its
  three slow torsional modes damped at 0.9 so that the run to steady state is ~750 mesh
  periods, against ``gt.periodic`` with the same per-mode damping.
* ``runup``: ``gt.runup`` of Model C over ``--speeds`` speeds with ``time_varying=True``
  against the constant-stiffness run-up.

Times are medians of ``--repeat`` runs in this process; ratios compare times measured in
the same run. BLAS runs on one thread unless ``OPENBLAS_NUM_THREADS`` /
``OMP_NUM_THREADS`` are set.

Run: python benchmarks/bench_hill.py [--repeat R] [--speeds N] [--harmonics H] [--long]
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
from geartrain.analysis.hill import HillSystem, steady_state  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

RECT = {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5, "phase": 0.1}


def pair() -> gt.GearTrain:
    t = gt.GearTrain("pair", units="SI")
    t.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, teeth=20, bearing=(1e8, 1e8))
    t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, teeth=60, bearing=(1e8, 1e8))
    t.add_mesh("p", "g", stiffness=2e8, ste=1e-6, friction=0.0, variation=RECT)
    return t


def model_c() -> gt.GearTrain:
    t = gt.load(ROOT / "examples" / "model_c_teeth.toml")
    for m in ("p1-g1", "p2-g2"):
        t.set(m, "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    return t


def median(f, repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def dense_hill(system: HillSystem, rpm: float, H: int) -> np.ndarray:
    """The textbook block Hill matrix, ``n (2 H + 1)`` square, by LU: the response
    harmonics of every coordinate to the meshes' own STE at mesh order 1."""
    P = system.P
    f0, p, _ = system.frequencies("driver", system.varying)
    groups = system.input_lines(rpm, f0, p, {}, {1: gt.Excitation(friction=False)}, {})
    (U,) = groups.values()
    k = np.arange(-H, H + 1)
    w = 2 * np.pi * k * f0 * rpm
    n, N = P.n, 2 * H + 1
    c = system._coefficients(p, 2 * H + 1)
    L = (c.shape[1] - 1) // 2
    A = np.zeros((N * n, N * n), dtype=complex)
    for i in range(N):
        A[i * n : (i + 1) * n, i * n : (i + 1) * n] = P.K - w[i] ** 2 * P.M + 1j * w[i] * system.C
    for e, el in enumerate(P.elements):
        T = c[e][L + k[:, None] - k[None, :]] - np.eye(N)
        A += np.kron(T, el.K)
    R = system.rigid_shapes  # the rigid-body mode held at rest in the mean (k = 0) block
    A[H * n : (H + 1) * n, H * n : (H + 1) * n] += system.lam_max * (P.M @ R @ R.T @ P.M)
    F = np.zeros((N, n), dtype=complex)
    for m, u in U.items():
        F[m + H] += system.Gc @ u
        for e, cols in enumerate(system.input_cols):
            F += c[e, L + k - m][:, None] * (system.GV[:, cols] @ u[cols])[None, :]
    import scipy.linalg as sl

    return sl.solve(A, F.reshape(-1)).reshape(N, n)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--speeds", type=int, default=40)
    ap.add_argument("--harmonics", type=int, default=96)
    ap.add_argument("--long", action="store_true", help="also Model C's long time integration")
    args = ap.parse_args()

    from hill_reference import TimeModel

    # -- pair: harmonic balance against time integration --------------------------------
    t = pair()
    rpm, zeta = 2500.0, 0.05
    t_hb, r = median(lambda: gt.periodic(t, "p", rpm, damping=zeta, tol=1e-8), args.repeat)
    fm = r.fundamental_hz
    tm = TimeModel(t, zeta, r.mesh_hz, [(fm, {("p-g", "ste"): 1e-6})])
    rows = [tm.ch.outputs.index(("mesh_force", "p-g", None))]
    periods = tm.settling_periods(fm)
    t_ode, (Y, _) = median(lambda: tm.fourier(1 / fm, periods, rows, list(range(6)), fm), 1)
    F = r.mesh_force("p-g")[[r.line(h * fm) for h in range(6)]]
    err = np.abs(F - Y[:, 0]).max() / np.abs(Y).max()
    print(f"pair (6 DOF), {rpm:g} rpm, rectangular stiffness")
    print(f"  gt.periodic tol 1e-8   {t_hb * 1e3:9.1f} ms  (H = {r.harmonics})")
    print(f"  solve_ivp, {periods} periods {t_ode * 1e3:9.1f} ms  (difference {err:.1e})")
    print(f"  ratio                  {t_ode / t_hb:9.1f} x")

    # -- Model C: structured against dense Hill ----------------------------------------
    c = model_c()
    S = HillSystem(c, damping=0.02)
    H = args.harmonics
    exc = gt.Excitation(friction=False)
    t_s, rs = median(
        lambda: steady_state(S, "driver", 3000, excitation=exc, harmonics=H, orders=4),
        args.repeat,
    )
    t_d, Q = median(lambda: dense_hill(S, 3000, H), 1)
    dte = S.outputs.index(("dte", "p1-g1", None))
    y_d = Q @ S.Cq[dte]
    lines = [rs.line(h * rs.fundamental_hz) for h in range(1, 5)]
    y_s = rs.spectrum.values[lines, dte]
    y_dd = y_d[H + 1 : H + 5] + np.conj(y_d[H - 1 : H - 5 : -1])
    err = np.abs(y_s - y_dd).max() / np.abs(y_dd).max()
    print(f"Model C ({S.P.n} DOF), H = {H}: {S.P.n * (2 * H + 1)} unknowns dense")
    print(f"  structured (H and H/2) {t_s * 1e3:9.1f} ms")
    print(f"  dense block LU         {t_d * 1e3:9.1f} ms  (DTE difference {err:.1e})")
    print(f"  ratio                  {t_d / t_s:9.1f} x")

    if args.long:
        zeta = (0.0, 0.9, 0.9, 0.9) + (0.05,) * (S.P.n - 4)
        exc = gt.Excitation(friction=False)
        t_hb, r = median(
            lambda: gt.periodic(
                c, "driver", 2600, damping=gt.ModalDamping(zeta), excitation=exc, tol=1e-8
            ),
            1,
        )
        fm = r.fundamental_hz
        lines = [(fm, {(m, "ste"): 5e-5 for m in ("p1-g1", "p2-g2")})]
        tm = TimeModel(c, zeta, r.mesh_hz, lines)
        names = [o for o in tm.ch.outputs if o[0] in ("mesh_force", "dte")]
        rows = [tm.ch.outputs.index(o) for o in names]
        periods = tm.settling_periods(fm)
        t_ode, (Y, _) = median(lambda: tm.fourier(1 / fm, periods, rows, list(range(6)), fm), 1)
        cols = [r.outputs.index(o) for o in names]
        Yh = np.array([r.spectrum.values[r.line(h * fm)][cols] for h in range(6)])
        err = (np.abs(Yh - Y).max(0) / np.abs(Y).max(0)).max()
        print(f"Model C, 2600 rpm, from rest: {periods} mesh periods of solve_ivp")
        print(f"  gt.periodic tol 1e-8   {t_hb * 1e3:9.1f} ms  (H = {r.harmonics})")
        print(f"  solve_ivp              {t_ode * 1e3:9.1f} ms  (largest difference {err:.1e})")
        print(f"  ratio                  {t_ode / t_hb:9.1f} x")

    # -- run-up ---------------------------------------------------------------------
    rpm_range = gt.Sweep(300.0, 6000.0, args.speeds)
    t_lti, _ = median(lambda: gt.runup(c, input="driver", rpm=rpm_range, damping=0.02), args.repeat)
    t_tv, _ = median(
        lambda: gt.runup(c, input="driver", rpm=rpm_range, damping=0.02, time_varying=True), 1
    )
    print(f"Model C run-up, {args.speeds} speeds, orders 1-3")
    print(f"  constant stiffness     {t_lti * 1e3:9.1f} ms")
    print(
        f"  time_varying=True      {t_tv * 1e3:9.1f} ms  ({t_tv / args.speeds * 1e3:.1f} ms/speed)"
    )
    print(f"  ratio                  {t_tv / t_lti:9.1f} x")


if __name__ == "__main__":
    main()
