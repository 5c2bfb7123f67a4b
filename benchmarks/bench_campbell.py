"""Campbell benchmark: the interference diagram of a three-stage parallel train over
``--speeds`` input speeds (default 1,000), against a Python loop of single-speed solves.

The train: motor inertia -> shaft -> p1 (23 teeth) / g1 (67) = shaft = p2 (19) / g2 (71)
= shaft = p3 (17) / g3 (79) -> shaft -> load inertia, every gear on x/y bearings (20
DOF).

* ``gt.campbell``: lines, crossings, labels and energy fractions over all speeds. Its
  natural frequencies do not depend on speed (no turning carrier), so it solves the
  modes once and broadcasts them.
* The loop: at every speed ``train.modes()`` (assembly and eigen-solution) and
  ``train.speeds(input, rpm)`` (the body speeds and mesh frequencies), and the line
  frequencies (shaft speeds / 60 and ``k f_mesh`` for each order) from them: what a
  diagram costs solved speed by speed, without labels, energies or crossings.

Times are medians of ``--repeat`` runs in this process (the loop: ``--loop-repeat``);
the ratio compares the two measured in the same run. BLAS runs on one thread unless
``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` are set (see bench_planetary.py).

Run: python benchmarks/bench_campbell.py [--speeds N] [--repeat R] [--loop-repeat L]
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

for _key in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_key, "1")

import numpy as np  # noqa: E402

import geartrain as gt  # noqa: E402

STAGES = ((23, 67), (19, 71), (17, 79))
ORDERS = (1, 2, 3)


def three_stage() -> gt.GearTrain:
    """A three-stage parallel reduction with teeth, SI units."""
    t = gt.GearTrain("three-stage parallel", units="m-N-s")
    t.add_inertia("motor", inertia=0.05)
    t.add_inertia("load", inertia=20.0)
    module = 0.004
    prev = "motor"
    for i, (zp, zg) in enumerate(STAGES, 1):
        for name, z in ((f"p{i}", zp), (f"g{i}", zg)):
            rb = module * z / 2 * np.cos(np.radians(20))
            mass = 7850 * np.pi * (module * z / 2) ** 2 * 0.04
            t.add_gear(
                name,
                mass=float(mass),
                inertia=float(mass * (module * z / 2) ** 2 / 2),
                base_radius=float(rb),
                teeth=z,
                bearing={"kx": 1e9, "ky": 1e9},
            )
        t.add_shaft(prev, f"p{i}", stiffness=5e5 * 4**i)
        t.add_mesh(f"p{i}", f"g{i}", stiffness=8e8, angle=20.0 + 30 * i)
        prev = f"g{i}"
    t.add_shaft(prev, "load", stiffness=5e7)
    return t


def loop(train, speeds):
    """Modes and line frequencies speed by speed."""
    freqs, lines = [], []
    for n in speeds:
        m = train.modes()
        s = train.speeds(input="motor", rpm=float(n))
        shaft = sorted({round(abs(v) / 60, 12) for v in s.rpm.values() if v != 0})
        mesh = [k * f for f in s.mesh_hz.values() if f for k in ORDERS]
        freqs.append(m.frequencies_hz)
        lines.append(shaft + mesh)
    return np.array(freqs), lines


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--speeds", type=int, default=1000)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--loop-repeat", type=int, default=3)
    a = p.parse_args(argv)
    print(
        f"BLAS threads: OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, "
        f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}"
    )
    train = three_stage()
    rpm = gt.Sweep(0.0, 6000.0, a.speeds)
    speeds = rpm.values
    gt.campbell(train, input="motor", rpm=rpm, orders=ORDERS)  # warm: derivations cached
    t_c, c = median_time(
        lambda: gt.campbell(train, input="motor", rpm=rpm, orders=ORDERS), a.repeat
    )
    t_l, (freqs, lines) = median_time(lambda: loop(train, speeds), a.loop_repeat)
    t_m, _ = median_time(train.modes, 21)
    # the same natural frequencies and line frequencies both ways
    assert np.allclose(freqs, c.natural_frequencies_hz, rtol=1e-12, atol=1e-9)
    for i in (1, len(speeds) // 2, len(speeds) - 1):  # (at 0 rpm the loop has none)
        ours = sorted(c.line_frequency_hz(ln)[i] for ln in c.lines if ln.kind in ("shaft", "mesh"))
        assert np.allclose(ours, sorted(lines[i]), rtol=1e-9, atol=1e-12)
    print(
        f"{train.name}: {len(train.dofs)} DOF, {a.speeds} speeds, orders {ORDERS}: "
        f"{len(c.lines)} lines, {len(c.crossings)} crossings"
    )
    print(f"gt.campbell (median of {a.repeat}):           {t_c * 1e3:10.1f} ms")
    print(f"loop of single-speed solves (median of {a.loop_repeat}): {t_l * 1e3:10.1f} ms")
    print(f"one train.modes() (median of 21):          {t_m * 1e3:10.2f} ms")
    print(f"ratio loop / campbell: {t_l / t_c:.1f}x (target >= 20x)")
    print(
        f"campbell / {a.speeds} eigen-solves (modes() x {a.speeds}): "
        f"{t_c / (t_m * a.speeds):.4f} (target < 2)"
    )


if __name__ == "__main__":
    main()
