"""Time to build the symbolic model (and its LaTeX) of gear chains, median of 3.

Beside each time: the numeric assembly of the same train (``train.assemble()``, median
of 3) as the baseline that computes the same M and K, the ratio symbolic / numeric, and
the agreement: the symbolic M and K with every parameter substituted against the
numeric ones (max difference relative to each matrix's largest entry).

Run: python benchmarks/bench_symbolic.py
"""

import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
import numpy as np  # noqa: E402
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
    num_times = []
    for _ in range(3):
        t0 = time.perf_counter()
        a = t.assemble()
        num_times.append(time.perf_counter() - t0)
    sym = m.numeric()
    agree = max(
        float(np.abs(sym[k] - getattr(a, k)).max() / np.abs(getattr(a, k)).max()) for k in "MK"
    )
    t_sym, t_num = statistics.median(times), statistics.median(num_times)
    print(
        f"chain of {n:3d} gears ({len(t.dofs):3d} DOF): symbolic model "
        f"{t_sym:6.2f} s, LaTeX {statistics.median(tex_times):6.2f} s; numeric assembly "
        f"{t_num * 1e3:7.2f} ms (symbolic / numeric {t_sym / t_num:6.0f}x); "
        f"M, K agreement {agree:.1e}"
    )
