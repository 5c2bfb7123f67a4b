"""Cold-start benchmark: wall time of new ``geartrain`` processes against the imports
they cannot avoid.

Times, each in fresh subprocesses:

* the baseline ``python -c "import numpy, scipy.linalg, networkx, tomllib"``;
* ``geartrain modes model-c`` (target: at most 1.5x the baseline);
* ``geartrain frf model-c --points 2000 --json``, output discarded (target: 2x).

Each command runs once untimed first, so that the on-disk caches (generated element
code, numba's machine code, bytecode) are in place, as they are for every run after a
user's first; then ``--repeat`` timed runs of each, interleaved so that a change in the
machine's load affects all three alike, and the median is quoted. One more, untimed,
in-process run of the frf command reports which kernel path served it and whether
sympy and numba were imported.

The commands use the ``geartrain`` script next to this Python if there is one, else
``python -m geartrain.cli``; the cache folder is the usual one unless
``--cache-dir`` (or ``$GEARTRAIN_CACHE_DIR``) says otherwise.

Run: python benchmarks/bench_coldstart.py [--repeat N] [--cache-dir DIR]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

BASELINE = "import numpy, scipy.linalg, networkx, tomllib"
FRF_ARGS = ["frf", "model-c", "--points", "2000", "--json"]
TARGETS = {"modes": 1.5, "frf": 2.0}

# runs the frf command in this child, then reports on stderr what it loaded
PROBE = f"""
import sys
from geartrain import cli
sys.stdout = open(__import__("os").devnull, "w")
cli.main({FRF_ARGS!r})
from geartrain.numeric import kernels
calls = kernels.calls
path = "numba" if calls["numba"] else "numpy"
print(f"{{path}} (calls: numpy {{calls['numpy']}}, numba {{calls['numba']}}); "
      f"sympy imported: {{'sympy' in sys.modules}}, numba imported: {{'numba' in sys.modules}}"
      + (f"; numba unavailable: {{kernels.numba_error}}" if kernels.numba_error else ""),
      file=sys.stderr)
"""


def geartrain_command() -> list[str]:
    script = Path(sys.executable).with_name("geartrain")
    if script.is_file() and os.access(script, os.X_OK):
        return [str(script)]
    return [sys.executable, "-m", "geartrain.cli"]


def run(cmd: list[str], env: dict[str, str]) -> float:
    """Wall time of one run of ``cmd``; exits with its error output if it fails."""
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    elapsed = time.perf_counter() - t0
    if proc.returncode:
        sys.exit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr.decode()}")
    return elapsed


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=7, help="timed runs of each (default 7)")
    p.add_argument("--cache-dir", help="GEARTRAIN_CACHE_DIR for the runs")
    a = p.parse_args()
    env = dict(os.environ)
    if a.cache_dir:
        env["GEARTRAIN_CACHE_DIR"] = a.cache_dir
    gt = geartrain_command()
    commands = {
        "baseline": [sys.executable, "-c", BASELINE],
        "modes": gt + ["modes", "model-c"],
        "frf": gt + FRF_ARGS,
    }
    warm = {name: run(cmd, env) for name, cmd in commands.items()}
    times: dict[str, list[float]] = {name: [] for name in commands}
    for _ in range(a.repeat):
        for name, cmd in commands.items():
            times[name].append(run(cmd, env))
    probe = subprocess.run(
        [sys.executable, "-c", PROBE], capture_output=True, text=True, env=env, check=False
    )

    median = {name: statistics.median(t) for name, t in times.items()}
    print(f"cold start, median of {a.repeat} fresh processes each (interleaved), after one")
    print("untimed warm-up run of each to populate the on-disk caches")
    print(f"  python {sys.version.split()[0]}, geartrain via: {' '.join(gt)}")
    labels = {
        "baseline": f'python -c "{BASELINE}"',
        "modes": "geartrain modes model-c",
        "frf": "geartrain " + " ".join(FRF_ARGS),
    }
    for name, label in labels.items():
        t = times[name]
        print(
            f"  {label:58s} {median[name]:6.3f} s  (min {min(t):.3f}, max {max(t):.3f}; "
            f"warm-up {warm[name]:.3f})"
        )
    for name, target in TARGETS.items():
        ratio = median[name] / median["baseline"]
        verdict = "met" if ratio <= target else "NOT met"
        print(f"  {name} / baseline = {ratio:4.2f}x   (target <= {target}x: {verdict})")
    if probe.returncode == 0:
        print(f"  frf kernel path: {probe.stderr.strip().splitlines()[-1]}")
    else:
        print(f"  frf kernel path: probe failed: {probe.stderr.strip()[-300:]}")


if __name__ == "__main__":
    main()
