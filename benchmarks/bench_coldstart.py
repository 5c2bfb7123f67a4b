"""Cold-start benchmark: wall time of new ``geartrain`` processes against the imports
they cannot avoid.

Times, each in fresh subprocesses:

* the baseline ``python -c "import numpy, scipy.linalg, networkx, tomllib"``;
* ``geartrain modes model-c`` (target: at most 1.0x the baseline);
* ``geartrain frf model-c --points 2000 --json``, output discarded (target: 2x).

Each in two settings:

* **bytecode**: ``PYTHONDONTWRITEBYTECODE`` unset, so that the package's own
  ``__pycache__`` is written by the warm-up run and read by every timed one (an
  installed package, or a source tree that has been run once);
* **no bytecode**: ``PYTHONDONTWRITEBYTECODE=1`` and the package's source copied (no
  ``__pycache__``) into a temporary folder put first on ``PYTHONPATH``: every module
  of geartrain is compiled from source in every process, as it is for anyone who runs
  a source tree with that variable set (as many containers do). The installed
  dependencies keep the bytecode their installer wrote, for the baseline as for
  geartrain.

Each command runs once untimed first, so that the on-disk caches (generated element
code, numba's machine code, bytecode) are in place, as they are for every run after a
user's first; then ``--repeat`` rounds, each running every command of both settings
once, interleaved so that a change in the machine's load affects all alike, and the
median of each is quoted: the wall time, and beside it the processor time (user +
system) of the child, which a busy machine disturbs much less. The printed agreement
is that the ``modes`` output is the same, byte for byte, in both settings. One more,
untimed, in-process run of the frf command reports which kernel path served it and
whether sympy, numba and scipy.sparse were imported.

The commands use the ``geartrain`` script next to this Python if there is one, else
``python -m geartrain.cli``; the cache folder is the usual one unless
``--cache-dir`` (or ``$GEARTRAIN_CACHE_DIR``) says otherwise.

Run: python benchmarks/bench_coldstart.py [--repeat N] [--cache-dir DIR]
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BASELINE = "import numpy, scipy.linalg, networkx, tomllib"
FRF_ARGS = ["frf", "model-c", "--points", "2000", "--json"]
TARGETS = {"modes": 1.0, "frf": 2.0}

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
      f"sympy imported: {{'sympy' in sys.modules}}, numba imported: {{'numba' in sys.modules}}, "
      f"scipy.sparse imported: {{'scipy.sparse' in sys.modules}}"
      + (f"; numba unavailable: {{kernels.numba_error}}" if kernels.numba_error else ""),
      file=sys.stderr)
"""

# which geartrain a child imports (the copy, in the no-bytecode setting)
WHERE = "import geartrain, sys; print(geartrain.__file__)"


def geartrain_command() -> list[str]:
    script = Path(sys.executable).with_name("geartrain")
    if script.is_file() and os.access(script, os.X_OK):
        return [str(script)]
    return [sys.executable, "-m", "geartrain.cli"]


def run(cmd: list[str], env: dict[str, str], cwd: Path) -> tuple[float, bytes]:
    """Wall time and output of one run of ``cmd``; exits with its error output if it
    fails."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=cwd)
    out, err = proc.communicate()
    elapsed = time.perf_counter() - t0
    if proc.returncode:
        sys.exit(f"{' '.join(cmd)} failed ({proc.returncode}):\n{err.decode()}")
    return elapsed, out


def timed(cmd: list[str], env: dict[str, str], cwd: Path) -> tuple[float, float, bytes]:
    """:func:`run` with the child's processor time (user + system, seconds): the
    difference of this process's totals over its children, one child at a time."""
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    elapsed, out = run(cmd, env, cwd)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return elapsed, cpu, out


def source_copy(dest: Path) -> Path:
    """The package's source, without bytecode, under ``dest``; returns ``dest``."""
    import geartrain

    package = Path(geartrain.__file__).parent
    shutil.copytree(package, dest / "geartrain", ignore=shutil.ignore_patterns("__pycache__"))
    return dest


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=7, help="timed rounds (default 7)")
    p.add_argument("--cache-dir", help="GEARTRAIN_CACHE_DIR for the runs")
    a = p.parse_args()
    base_env = dict(os.environ)
    if a.cache_dir:
        base_env["GEARTRAIN_CACHE_DIR"] = a.cache_dir
    gt = geartrain_command()
    commands = {
        "baseline": [sys.executable, "-c", BASELINE],
        "modes": gt + ["modes", "model-c"],
        "frf": gt + FRF_ARGS,
    }
    with tempfile.TemporaryDirectory(prefix="bench_coldstart_") as tmp:
        # every child runs in an empty folder: `python -c` puts its working folder
        # first on sys.path, and a source tree there would shadow the copy
        cwd, src = Path(tmp) / "run", Path(tmp) / "src"
        cwd.mkdir()
        bytecode = {k: v for k, v in base_env.items() if k != "PYTHONDONTWRITEBYTECODE"}
        plain = dict(base_env, PYTHONDONTWRITEBYTECODE="1")
        plain["PYTHONPATH"] = os.pathsep.join(
            [str(source_copy(src)), *filter(None, [base_env.get("PYTHONPATH")])]
        )
        settings = {"bytecode": bytecode, "no bytecode": plain}
        where = {
            s: run([sys.executable, "-c", WHERE], env, cwd)[1].decode().strip()
            for s, env in settings.items()
        }
        warm = {
            (s, name): timed(cmd, env, cwd)
            for s, env in settings.items()
            for name, cmd in commands.items()
        }
        if next(src.rglob("__pycache__"), None) is not None:
            sys.exit("the no-bytecode copy got a __pycache__: PYTHONDONTWRITEBYTECODE ignored?")
        same = warm[("bytecode", "modes")][2] == warm[("no bytecode", "modes")][2]
        times: dict[tuple[str, str], list[tuple[float, float]]] = {k: [] for k in warm}
        for _ in range(a.repeat):
            for s, env in settings.items():
                for name, cmd in commands.items():
                    wall, cpu, _ = timed(cmd, env, cwd)
                    times[(s, name)].append((wall, cpu))
        probe = subprocess.run(
            [sys.executable, "-c", PROBE], capture_output=True, text=True, env=bytecode,
            cwd=cwd, check=False,
        )  # fmt: skip

    median = {
        k: (statistics.median(w for w, _ in t), statistics.median(c for _, c in t))
        for k, t in times.items()
    }
    print(f"cold start, median of {a.repeat} fresh processes each (interleaved), after one")
    print("untimed warm-up run of each to populate the on-disk caches; wall time, and")
    print("processor time (user + system) of the child in brackets")
    print(f"  python {sys.version.split()[0]}, geartrain via: {' '.join(gt)}")
    labels = {
        "baseline": f'python -c "{BASELINE}"',
        "modes": "geartrain modes model-c",
        "frf": "geartrain " + " ".join(FRF_ARGS),
    }
    for s in settings:
        print(f"  {s} (geartrain from {where[s]}):")
        for name, label in labels.items():
            t = [w for w, _ in times[(s, name)]]
            print(
                f"    {label:56s} {median[(s, name)][0]:6.3f} s [cpu {median[(s, name)][1]:.3f}]"
                f"  (min {min(t):.3f}, max {max(t):.3f}; warm-up {warm[(s, name)][0]:.3f})"
            )
        for name, target in TARGETS.items():
            wall = median[(s, name)][0] / median[(s, "baseline")][0]
            cpu = median[(s, name)][1] / median[(s, "baseline")][1]
            verdict = "met" if wall <= target else "NOT met"
            print(
                f"    {name} / baseline = {wall:4.2f}x [cpu {cpu:4.2f}x]   "
                f"(target <= {target}x: {verdict})"
            )
    print(f"  agreement: modes output identical with and without bytecode: {same}")
    if probe.returncode == 0:
        print(f"  frf kernel path: {probe.stderr.strip().splitlines()[-1]}")
    else:
        print(f"  frf kernel path: probe failed: {probe.stderr.strip()[-300:]}")


if __name__ == "__main__":
    main()
