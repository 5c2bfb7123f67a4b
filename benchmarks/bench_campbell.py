"""Campbell benchmark: the interference diagram of a three-stage parallel train over
``--speeds`` input speeds (default 1,000), against a Python loop of single-speed solves.

The train: motor inertia -> shaft -> p1 (23 teeth) / g1 (67) = shaft = p2 (19) / g2 (71)
= shaft = p3 (17) / g3 (79) -> shaft -> load inertia, every gear on x/y bearings (20
DOF).

* ``gt.campbell``: lines, crossings, labels and energy fractions over all speeds. Its
  natural frequencies do not depend on speed (no turning carrier), so it solves the
  modes once and broadcasts them.
* The baseline, the same answer by hand: ``train.modes()`` once (the frequencies do not
  depend on speed here, so one eigen-solution is what a script would do too; solving
  the same modes at every speed overstated the lead 489x), and ``train.speeds`` once
  at 1 rpm, every line frequency (shaft speeds / 60 and ``k f_mesh`` for each order)
  scaled linearly to each speed: without labels, energies or crossings, which
  campbell adds (so a ratio below 1 is expected: the diagram costs more than its
  bare lines).

Timings are paired and interleaved (campbell, baseline, campbell, ...) over
``--repeat`` pairs; the ratio is the median of the pairs' ratios, printed with the
agreement of the two (natural frequencies, line frequencies). BLAS runs on one thread
unless ``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` are set (see bench_planetary.py).

Run: python benchmarks/bench_campbell.py [--speeds N] [--repeat R]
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
    """The modes once and the kinematics once (at 1 rpm: every speed and mesh
    frequency is linear in the input speed), the line frequencies of every speed
    scaled from them."""
    m = train.modes()
    s = train.speeds(input="motor", rpm=1.0)
    shaft = sorted({abs(v) / 60 for v in s.rpm.values() if v != 0})
    mesh = [k * f for f in s.mesh_hz.values() if f for k in ORDERS]
    per_rpm = np.array(shaft + mesh)
    freqs = np.broadcast_to(m.frequencies_hz, (len(speeds), len(m.frequencies_hz)))
    return freqs, np.outer(speeds, per_rpm)


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--speeds", type=int, default=1000)
    p.add_argument("--repeat", type=int, default=5, help="interleaved timing pairs")
    a = p.parse_args(argv)
    print(
        f"BLAS threads: OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, "
        f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}"
    )
    train = three_stage()
    rpm = gt.Sweep(0.0, 6000.0, a.speeds)
    speeds = rpm.values
    gt.campbell(train, input="motor", rpm=rpm, orders=ORDERS)  # warm: derivations cached
    pairs = []
    for _ in range(a.repeat):
        t_c, c = timed(lambda: gt.campbell(train, input="motor", rpm=rpm, orders=ORDERS))
        t_l, (freqs, lines) = timed(lambda: loop(train, speeds))
        pairs.append((t_c, t_l))
    # the same natural frequencies and line frequencies both ways
    err_f = float(np.abs(freqs - c.natural_frequencies_hz).max())
    err_l = 0.0
    for i in range(1, len(speeds)):  # (at 0 rpm the baseline has no lines)
        ours = sorted(c.line_frequency_hz(ln)[i] for ln in c.lines if ln.kind in ("shaft", "mesh"))
        theirs = sorted(lines[i].tolist())
        assert len(ours) == len(theirs)
        err_l = max(
            err_l, float(np.max(np.abs(np.subtract(ours, theirs)) / np.maximum(theirs, 1e-300)))
        )
    assert err_f < 1e-9 and err_l < 1e-9
    ratio = statistics.median(t_l / t_c for t_c, t_l in pairs)
    print(
        f"{train.name}: {len(train.dofs)} DOF, {a.speeds} speeds, orders {ORDERS}: "
        f"{len(c.lines)} lines, {len(c.crossings)} crossings"
    )
    t_c = statistics.median(p[0] for p in pairs)
    t_l = statistics.median(p[1] for p in pairs)
    print(f"gt.campbell (median of {a.repeat}):           {t_c * 1e3:10.1f} ms")
    print(f"baseline: modes and kinematics once, lines scaled: {t_l * 1e3:10.1f} ms")
    print(f"agreement: natural frequencies {err_f:.1e} Hz, line frequencies {err_l:.1e} (relative)")
    print(
        f"ratio baseline / campbell (median of {a.repeat} interleaved pairs): {ratio:.2f}x "
        "(campbell also labels the modes, finds the crossings and their energies)"
    )


if __name__ == "__main__":
    main()
