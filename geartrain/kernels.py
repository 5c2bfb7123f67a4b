"""Compiled loops for the two elementwise passes of a frequency sweep.

numpy evaluates an expression such as ``(lam - w^2) / ((lam - w^2)^2 + (c w)^2)`` one
operation at a time, each a full pass over memory with its own temporary; for the
modal receptances of a large study that is eight passes over hundreds of millions of
values. Each loop here makes one pass, in registers. numba compiles them on first use
and caches the machine code on disk (``cache=True``), so a new process loads them
instead of compiling again; ``nogil=True`` lets threads run them side by side, and
``error_model="numpy"`` drops Python's zero-division check, which would keep LLVM from
vectorising the division (the denominators here are positive wherever damping is).

The module is imported on first use, so ``import geartrain`` does not load numba.
"""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True, nogil=True, error_model="numpy")
def receptance_rows(lam, c, w, out):  # pragma: no cover - compiled
    """Fill ``out`` (cases, 2m + 1, n_f) with the rows ``[Re h | -Im h | 1]`` of the
    modal receptances ``h_r = 1 / (lam_r - w^2 + i w c_r)`` (``lam``, ``c``: (cases, m)).

    ``Re h = a / (a^2 + b^2)`` and ``-Im h = b / (a^2 + b^2)`` with ``a = lam - w^2``,
    ``b = c w``: one reciprocal per entry instead of a complex division.
    """
    cases, m = lam.shape
    n_f = w.shape[0]
    for k in range(cases):
        for r in range(m):
            lr, cr = lam[k, r], c[k, r]
            for f in range(n_f):
                a = lr - w[f] * w[f]
                b = cr * w[f]
                inv = 1.0 / (a * a + b * b)
                out[k, r, f] = a * inv
                out[k, m + r, f] = b * inv
        for f in range(n_f):
            out[k, 2 * m, f] = 1.0


@numba.njit(cache=True, nogil=True, error_model="numpy")
def pair_magnitudes(parts, first, second, out, total):  # pragma: no cover - compiled
    """``out[k, f, j] = sqrt(|y_first[j]|^2 + |y_second[j]|^2)`` for interleaved complex
    ``parts`` (cases, n_f, 2 n_out): the magnitude of a force given by two components;
    ``total[k, f]`` is their sum over ``j``, added in order."""
    cases, n_f = parts.shape[0], parts.shape[1]
    for k in range(cases):
        for f in range(n_f):
            acc = 0.0
            for j in range(first.shape[0]):
                p, q = 2 * first[j], 2 * second[j]
                s = parts[k, f, p] * parts[k, f, p] + parts[k, f, p + 1] * parts[k, f, p + 1]
                s += parts[k, f, q] * parts[k, f, q] + parts[k, f, q + 1] * parts[k, f, q + 1]
                out[k, f, j] = np.sqrt(s)
                acc += out[k, f, j]
            total[k, f] = acc
