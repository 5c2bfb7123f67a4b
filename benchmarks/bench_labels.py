"""Mode labels and the modes JSON cost no more than twice the modes themselves.

For a chain of N gears (1,202 DOF at N = 400), times ``modes()`` (the baseline),
``Modes.to_dict()`` (the ``geartrain modes --json`` payload) of those modes and
``label_modes`` on them, in interleaved rounds, and prints each one's ratio to the
same round's ``modes()`` (the median over rounds): the target is 2x.

Run: python benchmarks/bench_labels.py [--gears 400] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from chains import chain  # noqa: E402

from geartrain.analysis.labels import label_modes  # noqa: E402


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--gears", type=int, default=400)
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    t = chain(a.gears)
    t.modes()  # warm the generated code
    # paired and interleaved: each round solves the modes and times the JSON of that
    # fresh Modes (its participation is computed once per object), then solves them
    # again and times the labels of those; each is divided by its own modes() time:
    # no difference of medians of separate runs
    rounds = []
    for _ in range(a.repeat):
        t_modes, m = timed(t.modes)
        t_json, data = timed(m.to_dict)
        t_modes2, m2 = timed(t.modes)
        t_labels, _ = timed(lambda m2=m2: label_modes(t, m2))
        rounds.append((t_modes, t_json, t_labels, t_modes2))
    # agreement: the JSON carries the eigen-solution it was made from
    f_json = np.array(data["frequencies_hz"])
    agree = float(np.abs(f_json - m.frequencies_hz).max())
    med = [statistics.median(r[i] for r in rounds) for i in range(3)]
    r_json = statistics.median(r[1] / r[0] for r in rounds)
    r_labels = statistics.median(r[2] / r[3] for r in rounds)
    print(f"chain of {a.gears} gears ({len(t.dofs)} DOF), {a.repeat} interleaved rounds")
    print(f"  modes() (baseline) : {med[0]:7.3f} s")
    print(f"  to_dict() (--json) : {med[1]:7.3f} s   ratio {r_json:5.2f}x (median of rounds)")
    print(f"  label_modes        : {med[2]:7.3f} s   ratio {r_labels:5.2f}x (median of rounds)")
    print(f"  JSON frequencies against the modes: largest difference {agree:.1e} Hz")
    worst = max(r_json, r_labels)
    verdict = "met" if worst <= 2 else "NOT met"
    print(f"target: labels and JSON <= 2x modes(): {verdict} ({worst:.2f}x)")


if __name__ == "__main__":
    main()
