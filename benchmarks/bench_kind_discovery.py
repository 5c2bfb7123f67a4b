"""What discovering installed kinds (entry-point group ``geartrain.kinds``) costs.

``import geartrain`` scans no entry point: the registry loads the installed kinds at
its first lookup (:func:`geartrain.components.load_installed`). Timed, each in fresh
subprocesses, interleaved so that the machine's load affects all alike (median of
``--repeat`` runs after one untimed run of each):

* the baseline ``import geartrain`` (the registry still pending);
* ``import geartrain`` then the first lookup, with nothing declaring kinds;
* the same with a distribution on ``PYTHONPATH`` declaring one kind (written to a
  temporary folder: a module and its ``*.dist-info`` with ``entry_points.txt``).

Each child prints what it registered, so the agreement column shows that the three
computed what they should (pending; no kind added; the one kind added).

Run: python benchmarks/bench_kind_discovery.py [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

KIND = """
from geartrain.components import Field, FileForm, Kind, Param


def _energies(s):
    return 0, s.p["k"] * s.d["twist"] ** 2 / 2, 0, 0


BENCH_MOUNT = Kind(
    name="bench_mount",
    fields=(Field("stiffness", dim="torque/angle"),),
    ends=("body", "to"),
    coords=(("theta",), ("theta",)),
    ground_end=1,
    params={"k": Param("stiffness")},
    deflections=lambda s: {"twist": s.end(0)["theta"] - s.end(1)["theta"]},
    energies=_energies,
    family="torsional",
    file=FileForm("bench_mounts", ends=("body", "to"), required_ends=1),
)
"""

CHILDREN = {
    "import geartrain": "import geartrain.components as c; print('pending', c._installed.pending)",
    "import + first lookup": (
        "import geartrain.components as c; added = c.load_installed(); print('added', "
        "[k.name for k in added])"
    ),
}


def distribution(root: Path) -> Path:
    (root / "bench_mount.py").write_text(KIND)
    info = root / "bench_mount-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: bench_mount\nVersion: 0.1\n")
    entry = "[geartrain.kinds]\nbench_mount = bench_mount:BENCH_MOUNT\n"
    (info / "entry_points.txt").write_text(entry)
    return root


def run(code: str, env: dict) -> tuple[float, str]:
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if out.returncode != 0:
        raise SystemExit(out.stderr)
    return wall, out.stdout.strip()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        plain = dict(os.environ)
        plain.pop("PYTHONPATH", None)
        with_kind = dict(plain, PYTHONPATH=str(distribution(Path(tmp))))
        cases = [
            ("import geartrain", CHILDREN["import geartrain"], plain),
            ("import + first lookup", CHILDREN["import + first lookup"], plain),
            ("import + lookup, 1 kind installed", CHILDREN["import + first lookup"], with_kind),
        ]
        said = {name: run(code, env)[1] for name, code, env in cases}  # warm caches
        times: dict[str, list[float]] = {name: [] for name, _, _ in cases}
        for _ in range(args.repeat):
            for name, code, env in cases:
                times[name].append(run(code, env)[0])
    base = statistics.median(times["import geartrain"])
    print(f"{'process':36s} {'median ms':>10s} {'ratio':>7s}  registered")
    for name, _, _ in cases:
        t = statistics.median(times[name])
        print(f"{name:36s} {1e3 * t:10.1f} {t / base:7.3f}  {said[name]}")


if __name__ == "__main__":
    main()
