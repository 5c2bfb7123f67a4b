"""3-D benchmark: modes and a 20,000-point FRF of every bearing force against a
per-frequency solve loop in the same run (ratio with agreement printed), for a
Timoshenko-beam rotor (about 300 DOFs, through :mod:`geartrain.numeric.rotor`) and for
the two-stage helical gearbox of ``examples/helical_two_stage_3d.py`` (332 DOFs, the
whole ``gt.frf`` pipeline); and ROSS side by side on Friswell et al.'s Example 5.9.1
where ROSS is installed. Numbers: ``docs/three_d.md`` (*Benchmark*).

Run: python benchmarks/bench_3d.py [--quick]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from geartrain.numeric import beam, rotor
from geartrain.quantities.beams import Beam, Disk


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def friswell(elements: int = 6, support: bool = False):
    """Friswell et al. (2010) Example 5.9.1 in ``elements`` equal elements (a multiple of
    3); ``support``: add an axial and a torsional spring at the left bearing, so the
    rotor has no rigid-body motion, and bearing damping (100 N s/m)."""
    n = elements
    length = np.full(n, 1.5 / n)
    z = np.concatenate([[0.0], np.cumsum(length)])
    nodes = tuple(f"s.n{i}" for i in range(n + 1))
    shaft = Beam("s", nodes, z, length, np.full(n, 0.05), np.zeros(n), 211e9, 81.2e9, 7810.0)
    disks = []
    for name, at, do in (("d1", n // 3, 0.28), ("d2", 2 * n // 3, 0.35)):
        m, ip, idd = beam.disk_from_geometry(0.07, do, 0.05, 7810.0)
        disks.append(Disk(name, nodes[at], float(m), float(ip), float(idd)))
    c = 100.0 if support else 0.0
    left = np.diag([1e6, 1e6, 1e7 if support else 0, 0, 0, 1e4 if support else 0])
    damp = np.diag([c, c, c, 0, 0, 0])
    bearings = [
        rotor.Support(nodes[0], left, damp, "b0"),
        rotor.Support(nodes[-1], np.diag([1e6, 1e6, 0, 0, 0, 0.0]), damp, "b1"),
    ]
    return rotor.assemble([shaft], disks, bearings), bearings


def frf_comparison(points: int, repeat: int):
    r, bearings = friswell(48, support=True)
    speed = 4000 * np.pi / 30
    w = 2 * np.pi * np.linspace(1.0, 500.0, points)
    ins = [r.index("s.n16", "x"), r.index("s.n32", "y")]
    # bearing forces F = K_b q + i w C_b q: the stiffness and damping rows of each bearing
    rows_k, rows_c = [], []
    for b in bearings:
        i = r.index(b.node, "x")
        for j in range(3):
            rk, rc = np.zeros(len(r.dofs)), np.zeros(len(r.dofs))
            rk[i : i + 6], rc[i : i + 6] = b.stiffness[j], b.damping[j]
            rows_k.append(rk)
            rows_c.append(rc)
    rows = np.vstack([rows_k, rows_c])
    p = len(rows_k)

    def forces(h):
        return h[:, :p] + 1j * w[:, None, None] * h[:, p:]

    t_modes, whirl = median_time(lambda: rotor.whirl(r, speed), repeat)
    t_fast, fast = median_time(lambda: forces(rotor.receptance(r, speed, w, ins, rows)), repeat)
    t_loop, slow = median_time(
        lambda: forces(rotor.receptance(r, speed, w, ins, rows, method="direct")), 1
    )
    # each output against its own peak; outputs the inputs do not reach (the axial
    # forces, decoupled from x and y forcing) are rounding on both sides and left out
    peak = np.abs(slow).max(axis=0)
    live = peak > 1e-9 * peak.max()
    err = np.max(np.abs(fast - slow)[:, live] / peak[live])
    print(f"Beam rotor (Friswell 5.9.1 in 48 elements, {len(r.dofs)} DOFs) at 4000 rpm")
    print(
        f"  modes (first-order eigenproblem)  : {t_modes * 1e3:9.1f} ms;"
        f" first whirl {whirl.wn[0] / 2 / np.pi:.3f} Hz"
    )
    print(f"  {points}-point FRF of {p} bearing forces x {len(ins)} inputs:")
    print(f"    modal (one eigensolve + GEMM)   : {t_fast * 1e3:9.1f} ms")
    print(
        f"    loop of numpy.linalg.solve      : {t_loop * 1e3:9.1f} ms"
        f"   ratio {t_loop / t_fast:7.1f}x"
    )
    print(
        f"    modes + FRF vs loop             :            ratio"
        f" {t_loop / (t_fast + t_modes):7.1f}x"
    )
    print(
        f"    max difference, relative to each output's peak: {err:.1e}"
        f" ({live.sum()} of {live.size} outputs reached; the rest are zero to rounding)"
    )
    return t_loop / t_fast, err


def ross_side_by_side():
    try:
        import ross as rs
        from ross.materials import steel
    except Exception as err:  # ROSS is optional; any import failure skips it
        print(f"\nROSS not available ({type(err).__name__}): side-by-side skipped")
        return None
    shaft = [rs.ShaftElement(L=0.25, material=steel, n=i, idl=0, odl=0.05) for i in range(6)]
    disks = [
        rs.DiskElement.from_geometry(n=2, material=steel, width=0.07, i_d=0.05, o_d=0.28),
        rs.DiskElement.from_geometry(n=4, material=steel, width=0.07, i_d=0.05, o_d=0.35),
    ]
    brg = [rs.BearingElement(n=n, kxx=1e6, kyy=1e6, cxx=0, cyy=0) for n in (0, 6)]
    theirs = rs.Rotor(shaft, disks, brg)
    ours, _ = friswell(6)
    print("\nFriswell 5.9.1, 6 elements: natural frequencies (rad/s), geartrain vs ROSS")
    worst = 0.0
    for rpm in (0, 4000):
        speed = rpm * np.pi / 30
        a = rotor.whirl(ours, speed).wn[:8]
        t0 = time.perf_counter()
        b = theirs.run_modal(speed, num_modes=24).wn[:8]
        t_ross = time.perf_counter() - t0
        t0 = time.perf_counter()
        rotor.whirl(ours, speed)
        t_ours = time.perf_counter() - t0
        rel = np.abs(a / b - 1).max()
        worst = max(worst, rel)
        print(f"  {rpm:4d} rpm: ours {np.round(a, 2)}")
        print(
            f"            ROSS {np.round(b, 2)}  max rel diff {rel:.1e}"
            f"  (modal: ours {t_ours * 1e3:.1f} ms, ROSS {t_ross * 1e3:.1f} ms; ROSS's"
            " first call includes its start-up)"
        )
    return worst


def gearbox_comparison(points: int, repeat: int, elements: int = 16):
    """The two-stage helical gearbox of ``examples/helical_two_stage_3d.py`` through the
    train pipeline: modes plus a ``points``-point FRF of every bearing force (its mesh
    STEs as inputs, 2 % modal damping), against a per-frequency solve loop of the same
    equations in the same run; timings interleaved (fast, loop, fast, loop ...),
    medians."""
    import sys
    from pathlib import Path

    import geartrain as gt
    from geartrain.numeric.assembly import prepare
    from geartrain.numeric.channels import build_channels

    sys.path.insert(0, str(Path(__file__).parents[1] / "examples"))
    from helical_two_stage_3d import build

    train = build(elements)
    f = np.linspace(10.0, 10000.0, points)
    w = 2 * np.pi * f
    zeta = 0.02
    system = prepare(train)
    modes = train.modes()
    ch = build_channels(system.groups, system.dofs)
    rows = [i for i, o in enumerate(ch.outputs) if o[0] == "bearing_force"]
    u = gt.Excitation().amplitudes(ch.inputs, ch.defaults, f[:1])[0]
    F, Cq, feed = ch.G @ u, ch.Cq[rows], (ch.D @ u)[rows]
    c = 2 * zeta * modes.omega * ~modes.rigid
    C = system.M @ (modes.shapes * c) @ modes.shapes.T @ system.M
    red = system.reduction
    T1 = np.eye(len(system.dofs)) if red is None else red.T1
    K1, M1, C1, F1 = T1.T @ system.K @ T1, T1.T @ system.M @ T1, T1.T @ C @ T1, T1.T @ F

    def loop():
        Y = np.empty((len(f), len(rows)), dtype=complex)
        for i, wi in enumerate(w):
            q = T1 @ np.linalg.solve(K1 - wi**2 * M1 + 1j * wi * C1, F1)
            Y[i] = Cq @ q + feed
        return Y

    def fast():  # assembly, modes and FRF: the whole pipeline
        return gt.frf(train, f, damping=zeta, outputs=["bearing_force"])

    fast()  # warm: generated code loaded, not a per-run cost
    t_fast, t_loop = [], []
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = fast()
        t_fast.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        y = loop()
        t_loop.append(time.perf_counter() - t0)
    tf, tl = statistics.median(t_fast), statistics.median(t_loop)
    keys = [ch.outputs[i] for i in rows]
    index = {tuple(o): j for j, o in enumerate(r.outputs)}
    cols = [index[tuple(k)] for k in keys]
    fastv = np.asarray(r.values)[:, cols]
    peak = np.abs(y).max(axis=0)
    live = peak > 1e-9 * peak.max()
    err = np.max(np.abs(fastv - y)[:, live] / peak[live])
    print(
        f"\nTwo-stage helical gearbox, beam shafts ({len(system.dofs)} DOFs, "
        f"{len(modes)} modes after the rigid joints), {len(rows)} bearing forces, {points} points"
    )
    print(f"  modes + FRF through gt.frf (median of {repeat}) : {tf * 1e3:9.1f} ms")
    print(
        f"  loop of numpy.linalg.solve (interleaved)      : {tl * 1e3:9.1f} ms"
        f"   ratio {tl / tf:7.1f}x   max difference {err:.1e} of each output's peak"
        f" ({live.sum()} of {live.size} outputs reached)"
    )
    return tl / tf, err


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quick", action="store_true", help="fewer points and repeats")
    a = p.parse_args()
    points, repeat = (2000, 2) if a.quick else (20000, 3)
    frf_comparison(points, repeat)
    gearbox_comparison(points, repeat)
    ross_side_by_side()


if __name__ == "__main__":
    main()
