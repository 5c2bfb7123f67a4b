"""Time to build the symbolic model (and its LaTeX) of gear chains, median of 3.

Run: python benchmarks/bench_symbolic.py
"""

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from chains import chain  # noqa: E402

import geartrain as gt  # noqa: E402
from geartrain.numeric.symbolic import symbolic_model  # noqa: E402
from geartrain.views.latex import to_latex  # noqa: E402

gt.models.model_a().modes()  # sympy imported and element types derived once
for n in (5, 50, 100):
    t = chain(n)
    times, tex_times = [], []
    for _ in range(3):
        t0 = time.perf_counter()
        m = symbolic_model(t)
        t1 = time.perf_counter()
        to_latex(m, standalone=True, split=8)
        times.append(t1 - t0)
        tex_times.append(time.perf_counter() - t1)
    print(
        f"chain of {n:3d} gears ({len(t.dofs):3d} DOF): symbolic model "
        f"{statistics.median(times):6.2f} s, LaTeX {statistics.median(tex_times):6.2f} s"
    )
