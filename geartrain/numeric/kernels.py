"""The two elementwise passes of a frequency sweep, in numpy or as compiled loops.

numpy evaluates an expression such as ``(lam - w^2) / ((lam - w^2)^2 + (c w)^2)`` one
operation at a time, each a full pass over memory; for the modal receptances of a
large study that is eight passes over hundreds of millions of values. The compiled
loops make one pass, in registers. numba compiles them on first use and caches the
machine code on disk (``cache=True``), so a new process loads them instead of
compiling again; ``nogil=True`` lets threads run them side by side, and
``error_model="numpy"`` drops Python's zero-division check, which would keep LLVM from
vectorising the division (the denominators here are positive wherever damping is).

numba is not free to start: in a new process, importing it takes about 0.22 s and
the first call of a loop another 0.42 s (setting up its compiler and loading the
cached machine code), some 0.65 s in all on the machine this was measured on. numpy
needs about 4.1 ns an entry for the receptances of one case of Model C (34 modes,
2,000 frequencies), the compiled loop 1.0 ns; so a single FRF of Model C, 0.07-0.7
million receptances for 2,000-20,000 frequencies, takes 0.3-3 ms in numpy, far less
than loading numba, while a study of 10,000 variants (680 million) takes 2.8 s in
numpy and 0.7 s compiled. :func:`receptance_rows` and :func:`pair_magnitudes`
therefore dispatch: they count the entries this process has computed with numpy, and
once the count would pass :data:`NUMBA_THRESHOLD` they load numba and use the
compiled loops from then on. The count is cumulative because the callers work in
cache-sized blocks, so that no single call of a large study is large.

The threshold, 20 million entries, is 25 times the largest single FRF of Model C
above; the numpy work done before switching costs a large study about 0.08 s more
than starting compiled would. (Switching at the break-even point, about 200 million
entries, would bound any job at twice its best time, but cost a 10,000-variant study
0.6 s on a 2 s budget; studies are what the compiled loops are for.)

Both paths do the same IEEE operations in the same order (numba compiles without
fast-math, so nothing is fused or reassociated) and agree bitwise, including the
inf/nan of a zero denominator, which numpy produces silently too; the tests check it.

numba's cache lives in geartrain's code cache (:func:`geartrain.numeric.codecache.cache_dir`,
``numba/``), unless ``NUMBA_CACHE_DIR`` is set.

If numba fails to import (a numba built for another numpy, say) or to compile the
loops, the numpy implementations serve every call and no error is raised;
:data:`numba_error` then says why. :data:`calls` counts the calls each path served.

:func:`sparse_modal_magnitudes` fuses :func:`sparse_modal_sum` with
:func:`pair_magnitudes` for a study whose reduce reads only vector magnitudes: the same
operations in the same order, block by block of frequencies in the first-level cache,
without writing the complex outputs (22 ns a case and frequency for Model C's bearing
forces against 48 ns for the two passes).

Importing this module does not import numba.
"""

from __future__ import annotations

import threading

import numpy as np

from geartrain.numeric.codecache import cache_dir

NUMBA_THRESHOLD = 20_000_000
"""Entries computed with numpy, summed over the calls of one process, after which the
dispatchers switch to the compiled loops (the module docstring gives the measurements
behind the value)."""

calls = {"numpy": 0, "numba": 0}
"""How many calls each implementation served in this process (diagnostics)."""

numba_error: str | None = None
"""Why numba could not be used, once that has been found out; else ``None``."""

_numpy_work = 0
_compiled = None  # None: not tried yet; False: unavailable; else (receptance, pairs)
_lock = threading.Lock()


def receptance_rows(lam, c, w, out):
    """Fill ``out`` with the rows ``[Re h | -Im h | 1]`` of the modal receptances.

    ``h_r = 1 / (lam_r - w^2 + i w c_r)``, formed as ``Re h = a / (a^2 + b^2)`` and
    ``-Im h = b / (a^2 + b^2)`` with ``a = lam - w^2``, ``b = c w``: one reciprocal per
    entry instead of a complex division.

    Parameters
    ----------
    lam, c : ndarray, shape (cases, m)
        Squared natural frequencies and modal damping coefficients, float64.
    w : ndarray, shape (n_f,)
        Circular frequencies, float64, contiguous.
    out : ndarray, shape (cases, 2 m + 1, n_f)
        Written in place, float64.

    Returns
    -------
    None
    """
    work = lam.size * w.shape[0]
    loops = _choose(work)
    if loops:
        loops[0](lam, c, w, out)
    else:
        _receptance_rows_numpy(lam, c, w, out)


def pair_magnitudes(parts, first, second, out, total):
    """Magnitudes of forces given by two complex components, and their sum.

    ``out[k, f, j] = sqrt(|y_first[j]|^2 + |y_second[j]|^2)`` where ``y_i`` is the
    complex value stored interleaved in ``parts[k, f, 2 i : 2 i + 2]``;
    ``total[k, f]`` is the sum of ``out[k, f, :]``, added in order of ``j``.

    Parameters
    ----------
    parts : ndarray, shape (cases, n_f, 2 n_out)
        Interleaved real and imaginary parts, float64.
    first, second : ndarray of intp, shape (n,)
        Indices (into the ``n_out`` complex values) of the two components.
    out : ndarray, shape (cases, n_f, n)
        Written in place, float64.
    total : ndarray, shape (cases, n_f)
        Written in place, float64.

    Returns
    -------
    None
    """
    work = parts.shape[0] * parts.shape[1] * first.shape[0]
    loops = _choose(work)
    if loops:
        loops[1](parts, first, second, out, total)
    else:
        _pair_magnitudes_numpy(parts, first, second, out, total)


def sparse_modal_sum(lam, c, w, W, start, modes, d, out):
    """Fill ``out`` with ``y_o(w) = sum_r h_r(w) W[r, o] + d_o`` for real weights, summed
    only over the modes each output can reach.

    ``h_r = 1 / (lam_r - w^2 + i w c_r)`` as in :func:`receptance_rows`. For output
    ``o`` the modes ``modes[start[o] : start[o + 1]]`` are added in that order, each
    only where its weight is non-zero in that case (an exactly zero weight adds
    nothing, so a case's numbers do not depend on the other cases of its batch):
    ``Re y = (sum Re h W) + Re d`` and ``Im y = Im d - (sum -Im h W)``.

    Parameters
    ----------
    lam, c : ndarray, shape (cases, m)
        Squared natural frequencies and modal damping coefficients, float64.
    w : ndarray, shape (n_f,)
        Circular frequencies, float64, contiguous.
    W : ndarray, shape (cases, m, n_out)
        Real modal weights, float64.
    start : ndarray of intp, shape (n_out + 1,)
        Where each output's modes begin in ``modes``.
    modes : ndarray of intp
        The modes of every output, output by output.
    d : ndarray, shape (cases, n_out, 2)
        Feed-through, real and imaginary parts.
    out : ndarray, shape (cases, n_f, 2 n_out)
        Written in place, float64: the interleaved complex result.

    Returns
    -------
    None
    """
    work = lam.shape[0] * w.shape[0] * (lam.shape[1] + modes.shape[0])
    loops = _choose(work)
    if loops:
        loops[2](lam, c, w, W, start, modes, d, out)
    else:
        _sparse_modal_sum_numpy(lam, c, w, W, start, modes, d, out)


def sparse_modal_magnitudes(lam, c, w, W, start, modes, d, first, second, out, total):
    """The magnitudes of vector outputs of :func:`sparse_modal_sum`, and their sum,
    computed from the modal data without forming the complex outputs.

    Equal bit for bit to :func:`sparse_modal_sum` followed by :func:`pair_magnitudes`
    (the same operations in the same order), but each block of frequencies is summed
    and reduced while it is in the first-level cache, and only the outputs named in
    ``first`` and ``second`` are summed: the complex result (8 doubles a frequency for
    each vector) is never written to memory and read back.

    Parameters
    ----------
    lam, c, w, W, start, modes, d : ndarray
        As :func:`sparse_modal_sum`.
    first, second : ndarray of intp, shape (n,)
        The two components of each vector, indices of outputs (as
        :func:`pair_magnitudes`).
    out : ndarray, shape (cases, n_f, n) or (cases, n_f, 0)
        Each vector's magnitude, written in place; with no columns, not computed.
    total : ndarray, shape (cases, n_f)
        The sum of the magnitudes, in order of ``first``; written in place.

    Returns
    -------
    None
    """
    work = lam.shape[0] * w.shape[0] * (lam.shape[1] + modes.shape[0])
    loops = _choose(work)
    if loops:
        loops[3](lam, c, w, W, start, modes, d, first, second, out, total)
    else:
        _sparse_modal_magnitudes_numpy(lam, c, w, W, start, modes, d, first, second, out, total)


def _choose(work: int):
    """The compiled loops if this call takes the process past the threshold (or it
    already has), else ``None`` for numpy; counts the call either way."""
    global _numpy_work
    if _compiled is None and _numpy_work + work > NUMBA_THRESHOLD:
        _load_numba()
    if _compiled:
        calls["numba"] += 1
        return _compiled
    # unlocked read-modify-write: threads may lose a few counts, which only moves the
    # switch a little later
    _numpy_work += work
    calls["numpy"] += 1
    return None


def _numba_cache_dir() -> None:
    """Keep numba's machine code beside geartrain's own generated code, not in
    ``__pycache__`` next to this file: in an installed package that is site-packages,
    where the files outlive an uninstall and leave a ``geartrain`` directory that
    shadows a later editable install. A ``NUMBA_CACHE_DIR`` the user set is kept."""
    import os

    os.environ.setdefault("NUMBA_CACHE_DIR", str(cache_dir() / "numba"))


def _load_numba() -> None:
    global _compiled, numba_error
    with _lock:  # one thread imports and wraps, the others wait and reuse
        if _compiled is not None:
            return
        try:
            _numba_cache_dir()
            import numba

            opts = dict(cache=True, nogil=True, error_model="numpy")
            loops = (
                numba.njit(**opts)(_receptance_rows_loop),
                numba.njit(**opts)(_pair_magnitudes_loop),
                numba.njit(**opts)(_sparse_modal_sum_loop),
                numba.njit(**opts)(_sparse_modal_magnitudes_loop),
            )
            # compile (or load from numba's cache) here, under the lock and inside the
            # try, rather than in whichever caller comes first
            lam, index = np.zeros((1, 1)), np.zeros(1, np.intp)
            loops[0](lam, lam, np.zeros(1), np.zeros((1, 3, 1)))
            loops[1](np.zeros((1, 1, 2)), index, index, np.zeros((1, 1, 1)), lam)
            start = np.array([0, 1], np.intp)
            loops[2](
                lam,
                lam,
                np.ones(1),
                np.zeros((1, 1, 1)),
                start,
                index,
                np.zeros((1, 1, 2)),
                np.zeros((1, 1, 2)),
            )
            loops[3](
                lam,
                lam,
                np.ones(1),
                np.zeros((1, 1, 1)),
                start,
                index,
                np.zeros((1, 1, 2)),
                index,
                index,
                np.zeros((1, 1, 1)),
                lam,
            )
        except Exception as exc:  # ImportError, or a numba broken against this numpy
            numba_error = f"{type(exc).__name__}: {exc}"
            _compiled = False
        else:
            _compiled = loops


def _receptance_rows_numpy(lam, c, w, out):
    cases, m = lam.shape
    a, b = out[:, :m, :], out[:, m : 2 * m, :]
    np.subtract(lam[:, :, None], w * w, out=a)
    np.multiply(c[:, :, None], w, out=b)
    inv = np.multiply(a, a)
    inv += np.multiply(b, b)
    # a zero denominator (an undamped mode at resonance) gives inf/nan, silently, as
    # the compiled loop does
    with np.errstate(divide="ignore", invalid="ignore"):
        np.divide(1.0, inv, out=inv)
        a *= inv
        b *= inv
    out[:, 2 * m, :] = 1.0


def _pair_magnitudes_numpy(parts, first, second, out, total):
    # the loop's order of additions: (p_re^2 + p_im^2) + (q_re^2 + q_im^2)
    square = np.empty_like(out)
    q = np.empty_like(out)
    for dest, re_index in ((out, 2 * first), (q, 2 * second)):
        # mode="clip": with the default "raise" numpy buffers the output; the indices
        # are the callers' own and always valid
        np.take(parts, re_index, axis=2, out=dest, mode="clip")
        dest *= dest
        np.take(parts, re_index + 1, axis=2, out=square, mode="clip")
        square *= square
        dest += square
    out += q
    np.sqrt(out, out=out)
    # one gear at a time, not np.sum, whose pairwise summation would add in another
    # order than the loop and differ in the last bit
    if out.shape[2] == 0:
        total[...] = 0.0
        return
    total[...] = out[:, :, 0]
    for j in range(1, out.shape[2]):
        total += out[:, :, j]


#: Frequencies the sparse modal sum takes at once: its receptances (2 m rows of this
#: length) stay in the cache while every output adds them up.
SUM_BLOCK = 128


def _sparse_modal_sum_numpy(lam, c, w, W, start, modes, d, out):
    # the loop's operations, in its order, on whole blocks of cases
    cases, m = lam.shape
    step = max(1, 250_000 // ((2 * m + 1) * max(1, w.shape[0])))  # ~2 MB of receptances
    if cases > step:
        for k in range(0, cases, step):
            kk = slice(k, k + step)
            _sparse_modal_sum_numpy(lam[kk], c[kk], w, W[kk], start, modes, d[kk], out[kk])
        return
    n_out = start.shape[0] - 1
    h = np.empty((cases, 2 * m + 1, w.shape[0]))
    _receptance_rows_numpy(lam, c, w, h)
    re, im = out[:, :, 0::2], out[:, :, 1::2]
    acc, term = np.empty((2, cases, w.shape[0])), np.empty((cases, w.shape[0]))
    for o in range(n_out):
        acc[...] = 0.0
        for r in modes[start[o] : start[o + 1]]:
            x = W[:, r, o, None]
            keep = np.broadcast_to(x != 0.0, term.shape)
            for part, row in ((0, r), (1, m + r)):
                np.multiply(h[:, row, :], x, out=term)
                np.add(acc[part], term, out=acc[part], where=keep)
        np.add(acc[0], d[:, o, 0, None], out=re[:, :, o])
        np.subtract(d[:, o, 1, None], acc[1], out=im[:, :, o])


def _sparse_modal_sum_loop(lam, c, w, W, start, modes, d, out):  # pragma: no cover
    # a block of frequencies at a time: its receptances and every output's sums stay in
    # the first-level cache, and the result is written once, frequency by frequency
    cases, m = lam.shape
    n_f = w.shape[0]
    n_out = start.shape[0] - 1
    block = min(SUM_BLOCK, n_f)
    h_re, h_im = np.empty((m, block)), np.empty((m, block))
    acc = np.empty((n_out, 2, block))
    for k in range(cases):
        for s in range(0, n_f, block):
            n = min(block, n_f - s)
            ws = w[s : s + n]
            for r in range(m):
                lr, cr = lam[k, r], c[k, r]
                hr, hi = h_re[r], h_im[r]
                for f in range(n):
                    a = lr - ws[f] * ws[f]
                    b = cr * ws[f]
                    inv = 1.0 / (a * a + b * b)
                    hr[f] = a * inv
                    hi[f] = b * inv
            for o in range(n_out):
                ar, ai = acc[o, 0], acc[o, 1]
                ar[:n] = 0.0
                ai[:n] = 0.0
                for p in range(start[o], start[o + 1]):
                    r = modes[p]
                    x = W[k, r, o]
                    if x == 0.0:
                        continue
                    hr, hi = h_re[r], h_im[r]
                    for f in range(n):
                        ar[f] += hr[f] * x
                    for f in range(n):
                        ai[f] += hi[f] * x
            for f in range(n):
                row = out[k, s + f]
                for o in range(n_out):
                    row[2 * o] = acc[o, 0, f] + d[k, o, 0]
                    row[2 * o + 1] = d[k, o, 1] - acc[o, 1, f]


def _sparse_modal_magnitudes_numpy(lam, c, w, W, start, modes, d, first, second, out, total):
    # the two numpy twins one after the other, on blocks of cases small enough that the
    # complex outputs between them stay a few megabytes: the loop's operations, in order
    cases, n_f = lam.shape[0], w.shape[0]
    n_out = start.shape[0] - 1
    step = max(1, 250_000 // max(1, n_f * 2 * n_out))
    each = out.shape[2] > 0
    for k in range(0, cases, step):
        kk = slice(k, k + step)
        n = len(lam[kk])
        parts = np.empty((n, n_f, 2 * n_out))
        _sparse_modal_sum_numpy(lam[kk], c[kk], w, W[kk], start, modes, d[kk], parts)
        mags = out[kk] if each else np.empty((n, n_f, first.shape[0]))
        _pair_magnitudes_numpy(parts, first, second, mags, total[kk])


def _sparse_modal_magnitudes_loop(
    lam, c, w, W, start, modes, d, first, second, out, total
):  # pragma: no cover - compiled by numba
    # _sparse_modal_sum_loop's sums for the outputs the vectors use, then
    # _pair_magnitudes_loop's arithmetic on them, block by block of frequencies
    cases, m = lam.shape
    n_f = w.shape[0]
    n_out = start.shape[0] - 1
    block = min(SUM_BLOCK, n_f)
    each = out.shape[2] > 0
    need = np.zeros(n_out, np.bool_)
    for j in range(first.shape[0]):
        need[first[j]] = True
        need[second[j]] = True
    h_re, h_im = np.empty((m, block)), np.empty((m, block))
    acc = np.empty((n_out, 2, block))
    tot = np.empty(block)
    for k in range(cases):
        for s in range(0, n_f, block):
            n = min(block, n_f - s)
            ws = w[s : s + n]
            for r in range(m):
                lr, cr = lam[k, r], c[k, r]
                hr, hi = h_re[r], h_im[r]
                for f in range(n):
                    a = lr - ws[f] * ws[f]
                    b = cr * ws[f]
                    inv = 1.0 / (a * a + b * b)
                    hr[f] = a * inv
                    hi[f] = b * inv
            for o in range(n_out):
                if not need[o]:
                    continue
                ar, ai = acc[o, 0], acc[o, 1]
                ar[:n] = 0.0
                ai[:n] = 0.0
                for p in range(start[o], start[o + 1]):
                    r = modes[p]
                    x = W[k, r, o]
                    if x == 0.0:
                        continue
                    hr, hi = h_re[r], h_im[r]
                    for f in range(n):
                        ar[f] += hr[f] * x
                    for f in range(n):
                        ai[f] += hi[f] * x
            tot[:n] = 0.0
            for j in range(first.shape[0]):
                p, q = first[j], second[j]
                dpr, dpi, dqr, dqi = d[k, p, 0], d[k, p, 1], d[k, q, 0], d[k, q, 1]
                apr, api, aqr, aqi = acc[p, 0], acc[p, 1], acc[q, 0], acc[q, 1]
                for f in range(n):
                    # the output as sparse_modal_sum writes it, then its magnitude
                    pr = apr[f] + dpr
                    pi = dpi - api[f]
                    qr = aqr[f] + dqr
                    qi = dqi - aqi[f]
                    sq = pr * pr + pi * pi
                    sq += qr * qr + qi * qi
                    mag = np.sqrt(sq)
                    tot[f] += mag
                    if each:
                        out[k, s + f, j] = mag
            for f in range(n):
                total[k, s + f] = tot[f]


def _receptance_rows_loop(lam, c, w, out):  # pragma: no cover - compiled by numba
    # module level, not nested in _load_numba, so that numba's on-disk cache can
    # find it again by file and name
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


def _pair_magnitudes_loop(parts, first, second, out, total):  # pragma: no cover - compiled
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
