"""Time-domain benchmark at equal accuracy: ``--periods`` mesh periods (default 1,000)
of Model C with a rectangular mesh stiffness on both meshes and a backlash.

The system: ``examples/model_c_teeth.toml`` (14 DOF; modes up to 7.7 kHz), both meshes
``variation = {model = "rectangular", contact_ratio = 1.6, ratio = 1.5}``, a backlash
of ``1e-4`` in on both, 100 lbf in on the driver against 100 lbf in on the load, each
mesh's own STE (5e-5 in) and friction, 2 % modal damping, at 4,500 rpm of the driver
(mesh frequency 1,575 Hz, near the mesh modes: the teeth separate on part of the cycle).

* ``gt.simulate`` at its default accuracy (``rtol`` 1e-3): Newmark runs with the step
  halved until the estimated error is below it, contact changes located, the result
  the Richardson extrapolation of the two finest runs.
* The reference: the same equations, ``M q'' + C q' + K_0 q + sum_e rho_e k_e
  g(delta_e - eps_e) d_e = f(t)``, as a first-order system for ``solve_ivp`` (RK45) at
  ``rtol=1e-8``, from the same state, sampled at the same times. The agreement of a
  run is the largest difference of the meshes' DTEs from the reference, against each
  DTE's range.
* The baselines (the ratios' numerators): the same ``solve_ivp`` at the loosest of
  ``--base-rtols`` whose agreement with the reference is at least gt.simulate's (equal
  accuracy), and at the loosest within 0.5 % of the DTE range (the issue's agreement;
  gt.simulate is then the more accurate of the two); found once, then timed.

Timings are paired and interleaved (gt.simulate, baseline, gt.simulate, ...) over
``--repeat`` pairs; the ratio printed is the median of the pairs' ratios, with both
agreements beside it, in wall time and in the process's CPU time (the fairer measure
on a machine shared with other work: one thread each). Nothing is extrapolated: every
run covers all the periods. BLAS runs on one thread. gt.simulate takes its plain
steps and located contact changes in a compiled loop (numba,
``geartrain.numeric.stepping``) for runs of at least ``KERNEL_MIN_STEPS`` steps;
``--python`` times it with the Python steps only, as before that loop.

The reference over 1,000 periods takes long (some ten minutes of CPU): ``--reference
FILE`` keeps its answer (the DTEs at gt.simulate's sample times, with those times and the
start) in an ``.npz`` file and reuses it while the times and the start are the same;
the file is written only if it does not exist (it is a result: keep it out of the repo).

Run: python benchmarks/bench_simulate.py [--periods N] [--repeat R] [--reference FILE]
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


def baseline(train, sim, rtol: float):
    """The same equations as a first-order system for ``solve_ivp`` (RK45) at ``rtol``,
    from ``sim``'s first state, sampled at its times: ``(seconds, DTE per mesh)``."""
    model = _Model(train, backlash=BACKLASH, load=LOAD, excitation=None, damping=0.02, outputs=None)
    model.input = "driver"
    hz, f_ref = model.frequencies(RPM)
    n = model.n
    C, K0 = model.C, model.P.K0
    Minv = np.linalg.inv(model.M)
    els = model.elements
    Gc, Grate = model.Gc, model.Grate
    harmonics = model.amplitudes(f_ref)
    cyc = [hz[e.name] for e in els]

    def rhs(t, y):
        q, v = y[:n], y[n:]
        u, ud = _inputs_at(model, hz, harmonics, t)
        f = Gc @ u + Grate @ ud - C @ v - K0 @ q
        for e, fe in zip(els, cyc):
            rho = float(e.variation.relative(fe * t))
            x = e.d @ q - u[e.inputs] @ e.w
            g = x if x > 0 else (x + e.backlash if x < -e.backlash else 0.0)
            f -= rho * e.k * g * e.d
        return np.concatenate([v, Minv @ f])

    y0 = np.concatenate([sim.q[0], sim.v[0]])
    t0, c0 = time.perf_counter(), time.process_time()
    r = solve_ivp(rhs, (0, sim.t[-1]), y0, method="RK45", t_eval=sim.t, rtol=rtol, atol=1e-14)
    elapsed = (time.perf_counter() - t0, time.process_time() - c0)
    if not r.success:
        raise RuntimeError(f"solve_ivp rtol {rtol:g}: {r.message}")
    return elapsed, np.stack([r.y[:n].T @ e.d for e in els], -1), r.nfev


def reference(train, sim, path: Path | None):
    """The rtol 1e-8 reference (:func:`baseline`), read from ``path`` where it holds one
    for ``sim``'s times and start, else computed (and written to ``path`` if it is new)."""
    if path is not None and path.exists():
        with np.load(path) as d:
            same = (
                d["t"].shape == sim.t.shape
                and np.array_equal(d["t"], sim.t)
                and np.array_equal(d["q0"], sim.q[0])
                and np.array_equal(d["v0"], sim.v[0])
            )
            if same:
                return tuple(d["elapsed"].tolist()), d["ref"], int(d["nfev"])
        print(f"{path}: another run's reference (other times or start): computed again")
    elapsed, ref, nfev = baseline(train, sim, 1e-8)
    if path is not None and not path.exists():
        tmp = path.with_name(path.name + ".part.npz")
        np.savez(tmp, t=sim.t, q0=sim.q[0], v0=sim.v[0], ref=ref, elapsed=elapsed, nfev=nfev)
        os.replace(tmp, path)
    return elapsed, ref, nfev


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


def agreement(X, ref) -> float:
    """Largest DTE difference from the reference, against each DTE's range."""
    return max(float(np.abs(X[:, j] - ref[:, j]).max() / np.ptp(ref[:, j])) for j in range(2))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--periods", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3, help="interleaved timing pairs")
    ap.add_argument("--base-rtols", default="1e-4,1e-5,1e-6,1e-7")
    ap.add_argument("--python", action="store_true", help="gt.simulate without the compiled steps")
    ap.add_argument("--reference", type=Path, help="an .npz file keeping the rtol 1e-8 reference")
    args = ap.parse_args()
    if args.python:
        import geartrain.analysis.simulate as simulate

        simulate.KERNEL_MIN_STEPS = 10**18
    train = model_c()
    f_mesh = 21 * RPM / 60
    duration = args.periods / f_mesh
    kw = dict(input="driver", rpm=RPM, backlash=BACKLASH, load=LOAD)
    gt.simulate(train, 10 / f_mesh, steps_per_period=STEPS, **kw)  # warm: derivations

    def ours():
        t0, c0 = time.perf_counter(), time.process_time()
        s = gt.simulate(train, duration, **kw)
        return (time.perf_counter() - t0, time.process_time() - c0), s

    t_first, sim = ours()
    meshes = ["p1-g1", "p2-g2"]
    X = np.stack([sim.dte(m) for m in meshes], -1)
    t_ref, ref, nfev = reference(train, sim, args.reference)
    a_ours = agreement(X, ref)
    fixed = gt.simulate(train, duration, steps_per_period=STEPS, **kw)
    k = sim.steps_per_period // STEPS
    a_fixed = None
    if k * STEPS == sim.steps_per_period:  # the old default's grid is every k-th sample
        X40 = np.stack([fixed.dte(m) for m in meshes], -1)
        n = min(len(X40), len(ref[::k]))
        a_fixed = agreement(X40[:n], ref[::k][:n])
    print(f"Model C, rectangular stiffness and backlash {BACKLASH:g} in, {RPM:g} rpm, "
          f"{args.periods} mesh periods")  # fmt: skip
    loss = {m: round(sim.contact_loss(m), 3) for m in sim.contact}
    print(
        f"gt.simulate (default rtol {sim.rtol:g}): runs at {sim.runs} steps/period, "
        f"estimated accuracy {sim.accuracy:.2e}, extrapolated {sim.extrapolated}; contact "
        f"loss {loss}; {t_first[0]:.2f} s ({t_first[1]:.2f} s CPU; the first call loads the "
        "compiled loop)"
    )
    print(
        f"reference solve_ivp RK45 rtol 1e-8: {t_ref[0]:.1f} s ({t_ref[1]:.1f} s CPU), "
        f"{nfev} rhs calls"
    )
    print(f"gt.simulate agreement with the reference: {a_ours:.2e} of the DTE range")
    if a_fixed is not None:
        print(f"(the former default, {STEPS} fixed steps/period: {a_fixed:.2e})")
    # the baselines: the loosest tolerance at least as accurate as gt.simulate (equal
    # accuracy), and the loosest within the 0.5 % of the DTE range
    found = {}
    for rt in sorted((float(x) for x in args.base_rtols.split(",")), reverse=True):
        el, Xb, nf = baseline(train, sim, rt)
        a = agreement(Xb, ref)
        print(
            f"  solve_ivp rtol {rt:g}: {el[0]:.1f} s ({el[1]:.1f} s CPU), {nf} rhs calls, "
            f"agreement {a:.2e}"
        )
        if a <= 5e-3:
            found.setdefault("within 0.5 %", (rt, a))
        if a <= a_ours:
            found.setdefault("equal accuracy", (rt, a))
            break
    if not found:
        print("no baseline tolerance reached 0.5 % or gt.simulate's agreement: no ratio")
        return
    for what, (rt, a) in found.items():
        ratios, cpu, mine, theirs = [], [], [], []
        for _ in range(args.repeat):
            t_o, _ = ours()
            t_b, _, _ = baseline(train, sim, rt)
            mine.append(t_o)
            theirs.append(t_b)
            ratios.append(t_b[0] / t_o[0])
            cpu.append(t_b[1] / t_o[1])
        print(
            f"{what}: baseline solve_ivp RK45 rtol {rt:g} (agreement {a:.2e}) vs gt.simulate "
            f"(agreement {a_ours:.2e}), {args.repeat} interleaved pairs: gt.simulate median "
            f"{statistics.median(x[0] for x in mine):.2f} s "
            f"({statistics.median(x[1] for x in mine):.2f} s CPU), baseline median "
            f"{statistics.median(x[0] for x in theirs):.2f} s "
            f"({statistics.median(x[1] for x in theirs):.2f} s CPU), ratio (median of "
            f"pairs) {statistics.median(ratios):.2f}x wall, {statistics.median(cpu):.2f}x "
            "CPU (target >= 10x)"
        )


if __name__ == "__main__":
    main()
