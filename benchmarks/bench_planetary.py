"""Planetary benchmark.

(a) Modes of a two-stage planetary gearbox: an input inertia on the first sun, the
    first carrier on the second sun by a shaft, the second carrier on an output
    inertia, both rings held in the housing by a torsional support; ``--planets``
    planets per stage (default 3 and 6: a 6-planet gearbox of 3 + 3, and one of 6 + 6).
    ``train.modes()`` end to end, and geartrain's eigensolution alone from the
    assembled system, against ``scipy.linalg.eigh(K, M)`` of the same assembled M, K
    (the baseline, measured in the same run; assembly not timed for it).
(b) A study of ``--variants`` random variants (default 10,000) of a 3-planet set: the
    pin stiffness (``pin_scale``) and every sun and ring mesh stiffness each within
    +-20 % (seeded), natural frequencies plus the peak summed bearing force over
    ``--points`` frequencies, batched, against a per-variant loop of ``frf`` and
    ``modes`` run on the first ``--loop-variants`` variants in the same run and scaled
    per variant to the full count (stated in the output).

Times are medians of ``--repeat`` runs in this process; ratios compare methods measured
in the same run ((b): interleaved pairs, the median of the pairs' ratios).

Run: python benchmarks/bench_planetary.py [--planets 3 6] [--variants N] [--repeat R]

A multi-threaded BLAS can spend milliseconds synchronising its threads on matrices
this small (on a shared two-CPU machine an eigh of 38 DOF took ~8 ms on two threads,
~0.4 ms on one, and the timings jumped by 8 ms steps), which would hide every
difference being measured: the script runs BLAS on one thread unless
``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` are set (``OPENBLAS_NUM_THREADS=2
python benchmarks/bench_planetary.py`` for two). The setting is printed.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

# before numpy loads its BLAS: see the module docstring
for _key in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_key, "1")

import numpy as np  # noqa: E402
import scipy.linalg  # noqa: E402

import geartrain as gt  # noqa: E402
from geartrain.analysis.modes import modes_of_system  # noqa: E402
from geartrain.numeric.assembly import assemble  # noqa: E402

# add_planetary writes LOA angles psi_n + alpha + 90 unreduced, so with 4 planets or
# more the plausibility check warns about angles beyond 360 degrees that no user wrote
# (a known builder bug, tests/test_planetary.py::test_builder_angles_raise_no_warning):
# silenced here so that it is not printed once per timed run.


def median_time(fn, repeat: int):
    """Median wall time of ``repeat`` runs of ``fn`` and its last result."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def stage(ratio: float, n_planets: int, pin: float = 2e8, ste: float = 0.0) -> dict:
    """The parts of one planetary stage of ``ratio`` r_ring / r_sun (base radii), its
    geometry closed: r_c cos(alpha) = r_s + r_p and r_r = r_s + 2 r_p."""
    alpha = 22.5
    r_s = 0.02
    r_p = r_s * (ratio - 1) / 2
    r_r = r_s + 2 * r_p
    r_c = (r_s + r_p) / np.cos(np.radians(alpha))
    if 1.1 * r_p > r_c * np.sin(np.pi / n_planets):  # neighbours must not touch
        raise SystemExit(f"ratio {ratio} leaves no room for {n_planets} planets")
    steel = 7850.0 * np.pi * 0.03  # kg per m^2 of a 30 mm wide disk
    return dict(
        planets=n_planets,
        sun=dict(
            mass=steel * r_s**2,
            inertia=0.5 * steel * r_s**4,
            base_radius=r_s,
            bearing={"kx": 3e8, "ky": 3e8},
            torsion=0.0,
        ),
        ring=dict(
            mass=steel * 0.4 * r_r**2,
            inertia=0.8 * steel * 0.4 * r_r**4,
            base_radius=r_r,
            bearing={"kx": 5e8, "ky": 5e8},
            torsion=1e9,
        ),
        carrier=dict(
            mass=steel * 0.6 * r_c**2,
            inertia=0.3 * steel * 0.6 * r_c**4,
            radius=r_c,
            bearing={"kx": 6e8, "ky": 6e8},
            torsion=0.0,
        ),
        planet=dict(
            mass=steel * r_p**2,
            inertia=0.5 * steel * r_p**4,
            base_radius=r_p,
            pin={"kr": pin, "kt": pin},
        ),
        sun_mesh=dict(stiffness=4.2e8, pressure_angle=alpha, ste=ste),
        ring_mesh=dict(stiffness=5.1e8, pressure_angle=alpha, ste=ste),
    )


def gearbox(n_planets: int) -> gt.GearTrain:
    """Two stages in series, input and output inertias, shafts between them; ring to
    sun ratios 4 and 3.5 (2.5 and 2.7 with more than 4 planets, which need room)."""
    t = gt.GearTrain(f"two-stage planetary, {n_planets} + {n_planets} planets", units="m-N-s")
    ratios = (4.0, 3.5) if n_planets <= 4 else (2.5, 2.7)
    t.add_inertia("input", inertia=2e-3)
    t.add_planetary("s1", **stage(ratios[0], n_planets))
    t.add_planetary("s2", **stage(ratios[1], n_planets))
    t.add_inertia("output", inertia=0.5)
    t.add_shaft("input", "s1.sun", stiffness=2e4)
    t.add_shaft("s1.carrier", "s2.sun", stiffness=8e4)
    t.add_shaft("s2.carrier", "output", stiffness=5e5)
    return t


def bench_modes(n_planets: int, repeat: int) -> None:
    train = gearbox(n_planets)
    t_e2e, modes = median_time(train.modes, repeat)
    system = assemble(train)  # the baselines start from the assembled matrices
    t_stage, modes2 = median_time(lambda: modes_of_system(system), repeat)
    M, K = system.M, system.K
    assert np.array_equal(M, np.diag(np.diag(M)))  # every kind here has a diagonal M

    def numpy_eigh():  # mass-scaled standard problem, as a user would write it
        d = 1.0 / np.sqrt(np.diag(M))
        lam, x = np.linalg.eigh(d[:, None] * K * d[None, :])
        return lam, d[:, None] * x

    t_eigh, (lam, _) = median_time(lambda: scipy.linalg.eigh(K, M), repeat)
    t_np, (lam_np, _) = median_time(numpy_eigh, repeat)
    t_vals, _ = median_time(lambda: scipy.linalg.eigh(K, M, eigvals_only=True), repeat)
    f_ref = np.sqrt(np.clip(lam, 0, None)) / (2 * np.pi)
    f_np = np.sqrt(np.clip(lam_np, 0, None)) / (2 * np.pi)
    f = modes.frequencies_hz
    flex = ~modes.rigid
    err = np.max(np.abs(f[flex] - f_ref[flex]) / f_ref[flex])
    err_np = np.max(np.abs(f[flex] - f_np[flex]) / f_np[flex])
    print(
        f"(a) {train.name}: {len(train.dofs)} DOF, {modes.n_rigid} rigid-body mode(s), "
        f"median of {repeat}"
    )
    rows = [
        ("scipy.linalg.eigh(K, M), vectors (baseline)", t_eigh),
        ("scipy.linalg.eigh(K, M), values only", t_vals),
        ("numpy.linalg.eigh of M^-1/2 K M^-1/2, vectors", t_np),
        ("geartrain eigensolution of the assembled system", t_stage),
        ("geartrain train.modes(), end to end", t_e2e),
    ]
    for label, t in rows:
        print(
            f"  {label:48s}: {t * 1e3:7.2f} ms   / scipy = {t / t_eigh:5.2f}x"
            f"   / numpy = {t / t_np:5.2f}x"
        )
    print("  (end to end: assembly, checks, coupled blocks, energy refinement, rigid count)")
    print(
        f"  flexible frequencies, geartrain vs scipy {err:.1e}, vs numpy {err_np:.1e} "
        "(max relative difference)"
    )
    assert np.array_equal(modes.frequencies_hz, modes2.frequencies_hz)


def variants(n: int, seed: int = 12):
    base = gt.GearTrain("3-planet set", units="m-N-s")
    built = base.add_planetary("s1", **stage(4.0, 3, ste=5e-6))
    meshes = built.sun_meshes + built.ring_meshes
    k0 = {m: base.element(m).attrs["stiffness"] for m in meshes}
    rng = np.random.default_rng(seed)
    factors = rng.uniform(0.8, 1.2, size=(n, 1 + len(meshes)))
    cases = {}
    for i in range(n):
        case = {"pin_scale": float(factors[i, 0])}
        for j, m in enumerate(meshes, start=1):
            case[(m, "stiffness")] = k0[m] * float(factors[i, j])
        cases[f"v{i}"] = case
    return base, cases


def peak_sum(r):
    return r.bearing_force_sum().max(axis=-1)


def loop(base, cases, grid):
    """The baseline: copy, change, solve and reduce each variant on its own."""
    freqs, peaks = [], []
    for changes in cases.values():
        t = base.copy()
        for key, value in changes.items():
            if key == "pin_scale":
                t.scale("pin", value)
            else:
                t.set(*key, value)
        r = gt.frf(t, grid, outputs=["bearing_force"])
        freqs.append(t.modes().frequencies_hz)
        peaks.append(r.bearing_force_sum().max())
    return np.array(freqs), np.array(peaks)


def bench_study(n: int, n_loop: int, points: int, repeat: int) -> None:
    grid = (10.0, 20000.0, points)
    base, cases = variants(n)
    small_base, small = variants(4)
    gt.Study(small_base, small).run(grid, outputs=["bearing_force"], reduce=peak_sum)  # warm
    run = lambda: gt.Study(base, cases).run(grid, outputs=["bearing_force"], reduce=peak_sum)  # noqa: E731
    sub = dict(list(cases.items())[:n_loop])
    m = len(sub)
    # interleaved pairs (batched, loop, batched, ...): a change in the shared machine's
    # load falls on both; the ratio is the median of the pairs' own ratios
    pairs = []
    for _ in range(repeat):
        t_b, result = median_time(run, 1)
        t_s, (f_loop, p_loop) = median_time(lambda: loop(base, sub, grid), 1)
        pairs.append((t_b, t_s / m * n))
    t_batched = statistics.median(p[0] for p in pairs)
    t_loop = statistics.median(p[1] for p in pairs)
    per_variant = t_loop / n
    ratio = statistics.median(p[1] / p[0] for p in pairs)
    err_f = np.max(np.abs(result.frequencies_hz[:m] - f_loop) / np.maximum(f_loop, 1.0))
    err_p = np.max(np.abs(result.reduced[:m] - p_loop) / p_loop)
    print(
        f"\n(b) {n} variants of a 3-planet set ({len(base.dofs)} DOF): pin stiffness and "
        f"each of {2 * 3} mesh stiffnesses +-20 %; modes + peak summed bearing force over "
        f"{points} points; median of {repeat}"
    )
    print(
        f"  per-variant loop of frf + modes: {per_variant * 1e3:7.2f} ms per variant, "
        f"measured on {m} variants, scaled to {n}: {t_loop:7.2f} s"
    )
    print(
        f"  batched study ({result.info['chunks']} chunks)          : "
        f"{t_batched:7.2f} s   loop / batched = {ratio:5.1f}x"
        + ("" if m == n else f" (loop EXTRAPOLATED from {m} of {n} variants)")
    )
    print(f"  batched vs loop on {m} variants: frequencies {err_f:.1e}, peaks {err_p:.1e}")
    f = result.frequencies_hz
    print(
        f"  spread of the highest mode over the variants: {f[:, -1].min():.0f}-"
        f"{f[:, -1].max():.0f} Hz (median {np.median(f[:, -1]):.0f} Hz)"
    )


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument(
        "--planets", type=int, nargs="+", default=[3, 6], help="planets per stage for (a)"
    )
    p.add_argument("--variants", type=int, default=10_000, help="study variants for (b)")
    p.add_argument("--loop-variants", type=int, default=200, help="variants the loop baseline runs")
    p.add_argument("--points", type=int, default=500, help="frequencies of the study's FRF")
    p.add_argument("--repeat", type=int, default=3, help="runs per timing (median)")
    a = p.parse_args()
    keys = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS")
    threads = ", ".join(f"{k}={os.environ[k]}" for k in keys)
    print(f"BLAS threads: {threads}; {os.cpu_count()} CPUs\n")
    gearbox(3).modes()  # warm the element cache: first-use derivation is no modal cost
    for n in a.planets:
        bench_modes(n, max(a.repeat, 5))
    bench_study(a.variants, min(a.loop_variants, a.variants), a.points, a.repeat)


if __name__ == "__main__":
    main()
