"""Time-domain benchmark: ``--periods`` mesh periods (default 1,000) of Model C with a
rectangular mesh stiffness on both meshes and a backlash, at 40 steps per mesh period,
against a plain ``scipy.integrate.solve_ivp`` of the same system.

The system: ``examples/model_c_teeth.toml`` (14 DOF; modes up to 7.7 kHz), both meshes
``variation = {model = "rectangular", contact_ratio = 1.6, ratio = 1.5}``, a backlash
of ``1e-4`` in on both, 100 lbf in on the driver against 100 lbf in on the load, each
mesh's own STE (5e-5 in) and friction, 2 % modal damping, at 4,500 rpm of the driver
(mesh frequency 1,575 Hz, near the mesh modes: the teeth separate on part of the cycle).

* ``gt.simulate``: Newmark average acceleration with Newton iterations on the contact
  states, 40 steps per mesh period (``dt`` = 15.9 us).
* The baseline: the same equations, ``M q'' + C q' + K_0 q + sum_e rho_e k_e
  g(delta_e - eps_e) d_e = f(t)``, as a first-order system for ``solve_ivp`` (its
  default RK45, ``rtol=1e-6``, and Radau with the same tolerance and the exact
  Jacobian; ``--skip-radau`` to leave Radau out), sampled at the same times. Both runs
  start from the same state (the static equilibrium plus the mean system's steady
  state); the table gives the largest difference of the meshes' DTEs against each
  DTE's range. ``gt.simulate`` also runs at 160 steps per period: at 40 steps the
  7.7 kHz modes, which the stiffness jumps excite, have 8 steps per period.

Times are medians of ``--repeat`` runs (the baseline: ``--base-repeat``); the ratios
compare runs measured in this process. BLAS runs on one thread.

Run: python benchmarks/bench_simulate.py [--periods N] [--repeat R] [--base-repeat B]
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
from geartrain.analysis.simulate import _Model  # noqa: E402

TRAIN = Path(__file__).parents[1] / "examples" / "model_c_teeth.toml"
RPM = 4500.0
BACKLASH = 1e-4
LOAD = {"driver": 100.0, "load": -100.0}
STEPS = 40


def model_c() -> gt.GearTrain:
    t = gt.load(TRAIN)
    for m in ("p1-g1", "p2-g2"):
        t.set(m, "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    return t


def baseline(train, sim, method: str):
    """The same equations as a first-order system for ``solve_ivp``."""
    model = _Model(train, backlash=BACKLASH, load=LOAD, excitation=None, damping=0.02, outputs=None)
    model.input = "driver"
    hz, f_ref = model.frequencies(RPM)
    n = model.n
    M, C, K0 = model.M, model.C, model.P.K0
    Minv = np.linalg.inv(M)
    els = model.elements
    Gc, Grate = model.Gc, model.Grate
    harmonics = model.amplitudes(f_ref)
    cyc = [hz[e.name] for e in els]

    def inputs(t):
        u, ud = _inputs_at(model, hz, harmonics, t)
        return u, ud

    def rhs(t, y):
        q, v = y[:n], y[n:]
        u, ud = inputs(t)
        f = Gc @ u + Grate @ ud - C @ v - K0 @ q
        for e, fe in zip(els, cyc):
            rho = float(e.variation.relative(fe * t))
            x = e.d @ q - u[e.inputs] @ e.w
            g = x if x > 0 else (x + e.backlash if x < -e.backlash else 0.0)
            f -= rho * e.k * g * e.d
        return np.concatenate([v, Minv @ f])

    def jac(t, y):
        q = y[:n]
        u, _ = inputs(t)
        Kt = K0.copy()
        for e, fe in zip(els, cyc):
            x = e.d @ q - u[e.inputs] @ e.w
            if not (-e.backlash <= x <= 0):
                Kt += float(e.variation.relative(fe * t)) * e.K
        J = np.zeros((2 * n, 2 * n))
        J[:n, n:] = np.eye(n)
        J[n:, :n] = -Minv @ Kt
        J[n:, n:] = -Minv @ C
        return J

    y0 = np.concatenate([sim.q[0], sim.v[0]])
    kw = {"jac": jac} if method == "Radau" else {}
    t0 = time.perf_counter()
    r = solve_ivp(rhs, (0, sim.t[-1]), y0, method=method, t_eval=sim.t, rtol=1e-6,
                  atol=1e-12, **kw)  # fmt: skip
    elapsed = time.perf_counter() - t0
    return elapsed, r, model


def _inputs_at(model, hz, harmonics, t):
    """``u(t)`` and its rate at one time (as the simulation forms them on its grid)."""
    u = model.u_static.copy()
    ud = np.zeros_like(u)
    for h, U in harmonics:
        f = np.array([hz.get(c, 0.0) for c in model.components]) * h
        ph = np.exp(2j * np.pi * f * t)
        u += np.real(U * ph)
        ud += np.real(2j * np.pi * f * U * ph)
    return u, ud


def _rms(sim, x):
    w = x[sim.window]
    return float(np.sqrt(np.mean((w - w.mean()) ** 2)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--periods", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--base-repeat", type=int, default=1)
    ap.add_argument(
        "--radau-periods", type=int, default=50,
        help="periods Radau integrates (its time is scaled to --periods); 0: no Radau",
    )  # fmt: skip
    args = ap.parse_args()
    train = model_c()
    f_mesh = 21 * RPM / 60
    duration = args.periods / f_mesh
    kw = dict(input="driver", rpm=RPM, backlash=BACKLASH, load=LOAD)
    gt.simulate(train, 10 / f_mesh, steps_per_period=STEPS, **kw)  # warm: derivations
    runs = {}
    for steps in (STEPS, 4 * STEPS):
        times = []
        for _ in range(args.repeat if steps == STEPS else 1):
            t0 = time.perf_counter()
            sim = gt.simulate(train, duration, steps_per_period=steps, **kw)
            times.append(time.perf_counter() - t0)
        runs[steps] = (statistics.median(times), len(times), sim)
    ours, _, sim = runs[STEPS]
    print(f"Model C, rectangular stiffness and backlash {BACKLASH:g} in, {RPM:g} rpm")
    print(f"{args.periods} mesh periods, {len(sim.t) - 1} steps of {sim.dt * 1e6:.2f} us")
    for steps, (med, reps, s) in runs.items():
        loss = {m: round(s.contact_loss(m), 3) for m in s.contact}
        print(
            f"gt.simulate, {steps} steps/period: median {med:.3f} s of {reps}; contact loss "
            f"{loss}; RMS dynamic mesh force "
            + ", ".join(f"{m} {_rms(s, s.mesh_force(m)):.4g}" for m in s.contact)
        )
    methods = [("RK45", args.periods)]
    if args.radau_periods:
        methods.append(("Radau", min(args.radau_periods, args.periods)))
    for method, periods in methods:
        short = gt.simulate(train, periods / f_mesh, steps_per_period=STEPS, **kw)
        base = []
        for _ in range(args.base_repeat):
            elapsed, r, model = baseline(train, short, method)
            base.append(elapsed)
        if not r.success:
            print(f"solve_ivp {method}: failed ({r.message})")
            continue
        med = statistics.median(base) * args.periods / periods
        n_t = r.y.shape[1]
        # the same start: the largest DTE difference of the 40- and 160-step runs from
        # it over that span, against each DTE's range
        diffs = []
        for k, (_, _, s) in runs.items():
            worst = 0.0
            for e in model.elements:
                xb = r.y[: model.n].T @ e.d
                x = s.dte(e.name)[: n_t * (k // STEPS) : k // STEPS]
                worst = max(worst, float(np.abs(xb - x).max() / np.ptp(xb)))
            diffs.append(worst)
        how = "" if periods == args.periods else f" (over {periods} periods, scaled)"
        print(
            f"solve_ivp {method} (rtol 1e-6): median {med:.3f} s{how} of {args.base_repeat}, "
            f"{r.nfev} rhs calls; ratio {med / ours:.1f}x against {STEPS} steps/period; "
            f"largest DTE difference over its span: {diffs[0]:.2e} ({STEPS} steps/period), "
            f"{diffs[1]:.2e} ({4 * STEPS}) of the DTE's range"
        )


if __name__ == "__main__":
    main()
