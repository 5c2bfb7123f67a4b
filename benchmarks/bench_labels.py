"""Mode labels and the modes JSON cost no more than twice the modes themselves.

For a chain of N gears (1,202 DOF at N = 400), times ``modes()``, ``Modes.to_dict()``
(the ``geartrain modes --json`` payload) and ``label_modes`` on those modes, medians of
repeated runs in this process, and prints each against ``modes()``: the target is 2x.

Run: python benchmarks/bench_labels.py [--gears 400] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from chains import chain  # noqa: E402

from geartrain.analysis.labels import label_modes  # noqa: E402


def median(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--gears", type=int, default=400)
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    t = chain(a.gears)
    t.modes()  # warm the generated code
    t_modes = median(t.modes, a.repeat)
    m = t.modes()
    # a fresh Modes each time: its participation is computed once per object
    t_json = median(lambda: t.modes().to_dict(), a.repeat) - t_modes
    t_labels = median(lambda: label_modes(t, m), a.repeat)
    print(f"chain of {a.gears} gears ({len(t.dofs)} DOF), median of {a.repeat}")
    print(f"  modes()            : {t_modes:7.3f} s")
    print(f"  to_dict() (--json) : {t_json:7.3f} s   ratio {t_json / t_modes:5.2f}x")
    print(f"  label_modes        : {t_labels:7.3f} s   ratio {t_labels / t_modes:5.2f}x")
    worst = max(t_json, t_labels) / t_modes
    verdict = "met" if worst <= 2 else "NOT met"
    print(f"target: labels and JSON <= 2x modes(): {verdict} ({worst:.2f}x)")


if __name__ == "__main__":
    main()
