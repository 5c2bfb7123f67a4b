"""The plain steps of the simulation's Newmark rule as one compiled loop.

A step of :func:`geartrain.analysis.simulate._integrate` is ``z_new = P z + Gamma r``
with ``(P, Gamma)`` fixed by the stiffness level and the contact states, and ``r`` the
load at the step's end less what a mesh apart (or on its back flank) takes off. In
Python each step costs some 100 µs of interpreter work for a few thousand
floating-point operations, and a located contact change some 1-2 ms.
:func:`plain_steps` runs the steps in a loop compiled by numba, contact changes
included: each is located on the cubic through the step's ends (``_locate``,
``_cubic_roots``), the step split there, the acceleration restarted from the
equilibrium in the new state, and the rest of the step taken, as the Python code does
(up to :data:`MAX_EVENTS` changes a step, :func:`_advance`). Where the stiffness level
changes from one step to the next the acceleration restarts from the equilibrium at
the new level first; a step with a stiffness jump inside is taken as its sub-steps
(each one solve of its own length, its level and its end's inputs given by the caller).
It stops at the first step it does not take (one whose states need Newton's
iterations, or whose propagator is not formed yet), which the Python code then takes
exactly as before before handing back. The propagators are the ones the Python code
forms, gathered into arrays by level and contact state (their displacement rows as the
change ``X - I``, from which the rate and the acceleration follow as the rule forms
them), and the loads are formed from the same inputs in the same order, so a compiled
step does the same operations as the Python one up to round-off.

numba compiles the loop on first use and caches it on disk (``cache=True``, in
geartrain's code cache, as :mod:`geartrain.numeric.kernels` does); if numba cannot be
loaded, :func:`load` returns None and the simulation keeps to Python.

Importing this module does not import numba.
"""

from __future__ import annotations

import math
import threading
from types import SimpleNamespace

import numpy as np

from geartrain.numeric.kernels import _numba_cache_dir

#: Why numba could not be used, once that has been found out; else ``None``.
numba_error: str | None = None

#: Steps taken by the compiled loop and handed to the Python code, in this process
#: (diagnostics).
calls = {"compiled": 0, "python": 0}

#: Stop reasons of :func:`plain_steps`.
DONE, PYTHON, MISSING = 0, 1, 2

_compiled = None  # None: not tried; False: unavailable; else the compiled loop
_lock = threading.Lock()


def load():
    """The compiled :func:`plain_steps`, or None where numba is unavailable."""
    global _compiled, numba_error
    if _compiled is None:
        with _lock:
            if _compiled is None:
                try:
                    _numba_cache_dir()
                    import numba

                    # the helpers the loop calls are compiled first, in place: numba
                    # resolves them as globals when it compiles the loop
                    g = globals()
                    for name in _HELPERS:
                        g[name] = numba.njit(cache=True, nogil=True)(g[name])
                    _compiled = numba.njit(cache=True, nogil=True)(plain_steps)
                except Exception as exc:  # ImportError, a numba broken against numpy
                    numba_error = f"{type(exc).__name__}: {exc}"
                    _compiled = False
    return _compiled or None


#: The functions the compiled loop calls, compiled with it.
_HELPERS = ("_matvec", "_terms", "_load", "_load_at", "_stiffness", "_restart", "_direct",
            "_cubic_roots", "_locate", "_graze", "_inputs_at", "_advance", "_same")  # fmt: skip

#: As :data:`geartrain.analysis.simulate.MAX_EVENTS` and ``EVENT_TOL``.
MAX_EVENTS = 8
EVENT_TOL = 1e-6


def _matvec(A, x, out):  # pragma: no cover - compiled by numba
    for r in range(A.shape[0]):
        acc = 0.0
        for i in range(A.shape[1]):
            acc += A[r, i] * x[i]
        out[r] = acc


def _terms(u, ud, lev, Gc, Gr, GV, bl, kbd, R0, Ge):  # pragma: no cover - compiled
    """``R0 = Gc u + Grate ud`` and each element's ``Ge_i = GV_i u`` at one sample."""
    for r in range(Gc.shape[0]):
        acc = 0.0
        for i in range(Gc.shape[1]):
            acc += Gc[r, i] * u[i] + Gr[r, i] * ud[i]
        R0[r] = acc
    for e in range(GV.shape[0]):
        _matvec(GV[e], u, Ge[e])


def _load(R0, Ge, lev, st, bl, kbd, out):  # pragma: no cover - compiled by numba
    """The step's load at levels ``lev`` in states ``st``, as ``terms`` and ``load``
    form it: every mesh in contact, less what one apart or on its back flank takes off."""
    n = R0.shape[0]
    for i in range(n):
        out[i] = R0[i]
    for e in range(Ge.shape[0]):
        for i in range(n):
            out[i] += lev[e] * Ge[e, i]
    for j in range(st.shape[0]):
        e = bl[j]
        if st[j] == 0:
            for i in range(n):
                out[i] -= lev[e] * Ge[e, i]
        elif st[j] == -1:
            for i in range(n):
                out[i] -= lev[e] * kbd[j, i]


def _load_at(R0, Ge, lev, st, pos, kbd, out):  # pragma: no cover - compiled by numba
    """``load_at``: the load of a restart at levels ``lev`` in states ``st``."""
    n = R0.shape[0]
    for i in range(n):
        out[i] = R0[i]
    for e in range(Ge.shape[0]):
        p = pos[e]
        s = st[p] if p >= 0 else 1
        if s != 0:
            for i in range(n):
                out[i] += lev[e] * Ge[e, i]
        if s == -1:
            for i in range(n):
                out[i] -= lev[e] * kbd[p, i]


def _stiffness(K0, Kel, lev, st, pos):  # pragma: no cover - compiled by numba
    A = K0.copy()
    for e in range(Kel.shape[0]):
        p = pos[e]
        if p < 0 or st[p] != 0:
            A += lev[e] * Kel[e]
    return A


def _restart(z, st, lev, R0, Ge, pos, kbd, M_inv, C, K0, Kel, n):  # pragma: no cover
    """The state with the acceleration of the equilibrium at levels ``lev``."""
    f = np.empty(n)
    _load_at(R0, Ge, lev, st, pos, kbd, f)
    K = _stiffness(K0, Kel, lev, st, pos)
    q, v = z[:n], z[n : 2 * n]
    f -= C @ v
    f -= K @ q
    out = z.copy()
    out[2 * n :] = M_inv @ f
    return out


def _direct(z, st, hs, lev, f, M, C, K0, Kel, pos, n):  # pragma: no cover - compiled
    """A sub-step of its own length ``hs`` under load ``f``: one solve."""
    a0, a1, a2 = 4.0 / hs**2, 2.0 / hs, 4.0 / hs
    q, v, a = z[:n], z[n : 2 * n], z[2 * n :]
    A = a0 * M + a1 * C
    rhs = f + A @ q + (a2 * M + C) @ v + M @ a
    q1 = np.linalg.solve(A + _stiffness(K0, Kel, lev, st, pos), rhs)
    out = np.empty(3 * n)
    for i in range(n):
        dq = q1[i] - q[i]
        out[i] = q1[i]
        out[n + i] = a1 * dq - v[i]
        out[2 * n + i] = a0 * dq - a2 * v[i] - a[i]
    return out


def _cubic_roots(f0, d0, f1, d1, out):
    """The roots inside ``(0, 1)`` of the Hermite cubic with values ``f0, f1`` and
    (step-scaled) slopes ``d0, d1`` at its ends, ascending, into ``out`` (3 places);
    their number. The cubic is monotone between its turning points, so each sign change
    there is bracketed and refined by Newton's method kept in the bracket. Scalars
    only: the simulation's Python steps call this function as it is
    (:data:`python`), the compiled loop its numba compilation."""
    c3 = 2 * f0 + d0 - 2 * f1 + d1
    c2 = -3 * f0 - 2 * d0 + 3 * f1 - d1
    # the turning points inside (0, 1), ascending (2.0: none)
    p1 = p2 = 2.0
    if c3 != 0:
        disc = c2 * c2 - 3 * c3 * d0
        if disc > 0:
            r = math.sqrt(disc)
            x1, x2 = (-c2 - r) / (3 * c3), (-c2 + r) / (3 * c3)
            if x1 > x2:
                x1, x2 = x2, x1
            if 0 < x1 < 1:
                p1 = x1
            if 0 < x2 < 1:
                if p1 == 2.0:
                    p1 = x2
                else:
                    p2 = x2
    elif c2 != 0 and 0 < -d0 / (2 * c2) < 1:
        p1 = -d0 / (2 * c2)
    count = 0
    lo = 0.0
    for q in range(3):
        hi = p1 if q == 0 else (p2 if q == 1 else 1.0)
        if hi == 2.0:
            continue
        a, b = lo, hi
        lo = hi
        fa = ((c3 * a + c2) * a + d0) * a + f0
        fb = ((c3 * b + c2) * b + d0) * b + f0
        if fa == 0 or fa * fb > 0:
            continue
        x = (a * fb - b * fa) / (fb - fa)
        for _ in range(60):
            fx = ((c3 * x + c2) * x + d0) * x + f0
            if fx == 0:
                break
            if (fx > 0) == (fa > 0):
                a, fa = x, fx
            else:
                b, fb = x, fx
            dfx = (3 * c3 * x + 2 * c2) * x + d0
            xn = x - fx / dfx if dfx != 0 else 0.5 * (a + b)
            if not a < xn < b:
                xn = 0.5 * (a + b)
            if abs(xn - x) < 1e-15:
                x = xn
                break
            x = xn
        if EVENT_TOL < x < 1 - EVENT_TOL:
            out[count] = x
            count += 1
    return count


def _locate(x0, s0, x1, s1, e0, e1, hs, st, new, bvec):  # pragma: no cover - compiled
    """``_locate`` of the simulation: ``(theta, j, state)`` of the first change of
    contact inside the step; ``j = -1``: none found."""
    best_t, best_j, best_s = 2.0, -1, 0
    roots = np.empty(3)
    for j in range(st.shape[0]):
        a, b = st[j], new[j]
        de = e1[j] - e0[j]
        g0, g1 = x0[j] - e0[j], x1[j] - e1[j]
        d0, d1 = s0[j] * hs - de, s1[j] * hs - de
        edges = np.empty(2)
        afters = np.empty(2, dtype=np.int8)
        ne = 0
        if a != b:
            if a == 1 or (a == 0 and b == 1):
                edges[0], afters[0] = 0.0, (0 if a == 1 else 1)
            else:
                edges[0], afters[0] = -bvec[j], (0 if a == -1 else -1)
            ne = 1
        elif a == 1:
            edges[0], afters[0], ne = 0.0, 0, 1
        elif a == -1:
            edges[0], afters[0], ne = -bvec[j], 0, 1
        else:
            edges[0], afters[0] = 0.0, 1
            edges[1], afters[1] = -bvec[j], -1
            ne = 2
        for q in range(ne):
            edge = edges[q]
            nr = _cubic_roots(g0 - edge, d0, g1 - edge, d1, roots)
            first = -1.0
            if a == b:
                if nr >= 2 and roots[1] - roots[0] > EVENT_TOL:
                    first = roots[0]
            elif nr > 0:
                first = roots[0]
            elif g0 != g1:
                theta = (g0 - edge) / (g0 - g1)
                if EVENT_TOL < theta < 1 - EVENT_TOL:
                    first = theta
            if first >= 0 and (best_j < 0 or first < best_t):
                best_t, best_j, best_s = first, j, afters[q]
    return best_t, best_j, best_s


def _graze(x0, s0, x1, s1, e0, e1, hs, st, bvec):
    """Whether a mesh whose state is the same at both ends of a step may leave it
    inside: its cubic strays from the chord by at most ``4/27`` of the slopes' excess
    over the chord's, so the bound is cheap (scalars: the Python steps call it as it
    is, :data:`python`)."""
    for j in range(len(st)):
        g0 = x0[j] - e0[j]
        g1 = x1[j] - e1[j]
        ch = g1 - g0 + e1[j] - e0[j]
        dev = (abs(s0[j] * hs - ch) + abs(s1[j] * hs - ch)) * 0.14814814814814814
        if g0 < g1:
            lo, hi = g0 - dev, g1 + dev
        else:
            lo, hi = g1 - dev, g0 + dev
        a = st[j]
        if a == 1:
            if lo <= 0:
                return True
        elif a == -1:
            if hi >= -bvec[j]:
                return True
        elif hi >= 0 or lo <= -bvec[j]:
            return True
    return False


def _inputs_at(tm, us, Ure, Uim, F, u, ud):  # pragma: no cover - compiled by numba
    """``u, u'`` at one time from the harmonic amplitudes (``Re(U exp(2 pi i f t))``)."""
    for i in range(us.shape[0]):
        u[i] = us[i]
        ud[i] = 0.0
    for h in range(F.shape[0]):
        for i in range(us.shape[0]):
            w = 2 * np.pi * F[h, i]
            ph = 2 * np.pi * tm * F[h, i]
            c, s = np.cos(ph), np.sin(ph)
            u[i] += Ure[h, i] * c - Uim[h, i] * s
            ud[i] += -w * Uim[h, i] * c - w * Ure[h, i] * s


def _advance(z, xs, st, zn, hs, tc, lev, e0, e1, R0, Ge, M, C, M_inv, K0, Kel, Gc, Gr,
             GV, W, bl, pos, kbd, DZV, bvec, us, Ure, Uim, F, out_z, out_xs,
             out_st):  # fmt: skip  # pragma: no cover
    """``advance`` of the simulation: the (sub-)step from ``z`` (time ``tc``, length
    ``hs``, levels ``lev``) whose plain prediction is ``zn``, split at each located
    contact change; ``R0, Ge`` its end's terms, ``e0, e1`` the STE at its ends. The
    state reached goes into ``out_z, out_xs, out_st``; False (nothing written) where
    the step needs Newton's iterations on the states (the Python step)."""
    nb = st.shape[0]
    n = z.shape[0] // 3
    n_el = GV.shape[0]
    xs1 = out_xs
    _matvec(DZV, zn, xs1)
    same = True
    for j in range(nb):
        x = xs1[j] - e1[j]
        s = 1 if x > 0 else (-1 if x < -bvec[j] else 0)
        if s != st[j]:
            same = False
    if same and not _graze(xs[:nb], xs[nb:], xs1[:nb], xs1[nb:], e0, e1, hs, st, bvec):
        out_z[:] = zn  # the common step: no change of contact inside it
        out_st[:] = st
        return True
    xs1 = np.empty(2 * nb)
    new = np.empty(nb, dtype=np.int8)
    em = np.empty(nb)
    um = np.empty(W.shape[1])
    udm = np.empty(W.shape[1])
    R0m = np.empty(n)
    Gem = np.empty((n_el, n))
    f = np.empty(n)
    zc = z.copy()
    xc = xs.copy()
    sc = st.copy()
    hc = hs
    ec = e0.copy()
    events = 0
    done = False
    while True:
        _matvec(DZV, zn, xs1)
        same = True
        for j in range(nb):
            x = xs1[j] - e1[j]
            new[j] = 1 if x > 0 else (-1 if x < -bvec[j] else 0)
            if new[j] != sc[j]:
                same = False
        if events < MAX_EVENTS:
            if same and not _graze(xc[:nb], xc[nb:], xs1[:nb], xs1[nb:], ec, e1, hc, sc,
                                   bvec):  # fmt: skip
                done = True
                break
            theta, jj, sj = _locate(xc[:nb], xc[nb:], xs1[:nb], xs1[nb:], ec, e1, hc, sc,
                                    new, bvec)  # fmt: skip
            if jj >= 0:
                tm = tc + theta * hc
                _inputs_at(tm, us, Ure, Uim, F, um, udm)
                _terms(um, udm, lev, Gc, Gr, GV, bl, kbd, R0m, Gem)
                for j in range(nb):
                    acc = 0.0
                    for i in range(W.shape[1]):
                        acc += W[j, i] * um[i]
                    em[j] = acc
                fm = np.empty(n)
                _load(R0m, Gem, lev, sc, bl, kbd, fm)
                zs = _direct(zc, sc, theta * hc, lev, fm, M, C, K0, Kel, pos, n)
                sc[jj] = sj
                zc = _restart(zs, sc, lev, R0m, Gem, pos, kbd, M_inv, C, K0, Kel, n)
                _matvec(DZV, zc, xc)
                hc = (1 - theta) * hc
                tc = tm
                ec[:] = em
                events += 1
                _load(R0, Ge, lev, sc, bl, kbd, f)
                zn = _direct(zc, sc, hc, lev, f, M, C, K0, Kel, pos, n)
                continue
        if same:
            done = True
        break
    if not done:
        return False
    if events > 0:
        zn = _restart(zn, sc, lev, R0, Ge, pos, kbd, M_inv, C, K0, Kel, n)
    out_z[:] = zn
    out_xs[:] = xs1
    out_st[:] = sc
    return True


def _same(a, b):  # pragma: no cover - compiled by numba
    for i in range(a.shape[0]):
        if a[i] != b[i]:
            return False
    return True


def plain_steps(k, n_t, z, xs, st, Z, S, PP, GG, have, code, cur, sub, sub_h, sub_t,
                sub_lev, sub_U, sub_UD, levels, U, UD, t, M, C, M_inv, K0, Kel, Gc, Gr, GV,
                W, bl, pos, kbd, DZV, bvec, hs, us, Ure, Uim, F):  # fmt: skip  # pragma: no cover
    """Take the steps from ``k`` on, in place, until one is not for this loop.

    Parameters
    ----------
    k, n_t : int
        The first step to take (ending at sample ``k``), and the number of samples.
    z, xs, st : ndarray
        The state ``(q, v, a)`` at sample ``k - 1``, the deflections and rates of the
        meshes with backlash there, and their contact states (1 drive, 0 apart, -1 back
        flank, int8); updated.
    Z, S : ndarray (n_t, 3 n), (n_t, nb)
        Every sample's state and contact states; written from ``k`` on.
    PP, GG, have : ndarray
        The propagators by level code and contact state (index ``sum (s_j + 1) 3^j``),
        valid where ``have``.
    code : ndarray of int (n_t,)
        Each step's level.
    cur : ndarray (n_elements,)
        The levels of the (sub-)step before ``k``; updated. Where a (sub-)step's differ
        the acceleration restarts from the equilibrium at its levels first.
    sub : ndarray of int (n_t + 1,)
        The sub-steps of step ``k`` (split at a stiffness jump) are ``sub[k]`` to
        ``sub[k + 1]``: their lengths ``sub_h``, end times ``sub_t``, levels
        ``sub_lev`` and inputs and their rates at their ends ``sub_U, sub_UD``.
    levels : ndarray (n_levels, n_elements)
        The stiffness of every varying element at each level.
    U, UD, t : ndarray
        The inputs and their rates at every sample, and the times.
    M, C, M_inv, K0, Kel, Gc, Gr, GV, W, bl, pos, kbd, DZV, bvec : ndarray
        The system: mass, damping, its inverse mass, constant stiffness, the varying
        elements' stiffness, the loads of the inputs (constant, rates, each varying
        element's), each backlash mesh's STE row, its element, each element's backlash
        position (-1: none), each backlash mesh's back-flank load, the rows of the
        backlash meshes' deflections and rates, their backlash.
    hs : float
        The step.
    us, Ure, Uim, F : ndarray
        The static inputs, the harmonic amplitudes' real and imaginary parts, and their
        frequencies (n_harmonics, n_in): the inputs at a located change.

    Returns
    -------
    k : int
        The first step not taken (``n_t``: all taken).
    reason : int
        :data:`DONE`, :data:`PYTHON` (a step for the Python code) or :data:`MISSING`
        (the propagator of step ``k``'s level and state is not formed yet).
    """
    nb = st.shape[0]
    n3 = z.shape[0]
    n = n3 // 3
    n_el = GV.shape[0]
    f = np.empty(n)
    R0 = np.empty(n)
    Ge = np.empty((n_el, n))
    R0s = np.empty(n)
    Ges = np.empty((n_el, n))
    zn = np.empty(n3)
    e0 = np.empty(nb)
    e1 = np.empty(nb)
    zk = np.empty(n3)
    xk = np.empty(2 * nb)
    sk = np.empty(nb, dtype=np.int8)
    zo = np.empty(n3)
    xo = np.empty(2 * nb)
    so = np.empty(nb, dtype=np.int8)
    lk = np.empty(n_el)
    a0, a1, a2 = 4.0 / hs**2, 2.0 / hs, 4.0 / hs
    while k < n_t:
        for j in range(nb):
            acc0 = 0.0
            for i in range(W.shape[1]):
                acc0 += W[j, i] * U[k - 1, i]
            e0[j] = acc0
        if sub[k + 1] == sub[k]:
            c = code[k]
            s = 0
            p3 = 1
            for j in range(nb):
                s += (st[j] + 1) * p3
                p3 *= 3
            if not have[c, s]:
                return k, 2
            lev = levels[c]
            zk[:] = z
            if not _same(lev, cur):  # the level changes: restart at its start
                _terms(U[k - 1], UD[k - 1], lev, Gc, Gr, GV, bl, kbd, R0s, Ges)
                zk[:] = _restart(zk, st, lev, R0s, Ges, pos, kbd, M_inv, C, K0, Kel, n)
            _terms(U[k], UD[k], lev, Gc, Gr, GV, bl, kbd, R0, Ge)
            for j in range(nb):
                acc1 = 0.0
                for i in range(W.shape[1]):
                    acc1 += W[j, i] * U[k, i]
                e1[j] = acc1
            _load(R0, Ge, lev, st, bl, kbd, f)
            # the displacement rows of the propagator; the rate and acceleration follow
            # from it by the rule itself, as in a sub-step's solve (a third of the work)
            P = PP[c, s]
            G = GG[c, s]
            for r in range(n):
                dq = 0.0  # the first rows of P are X - I (_Kernel.store): no cancellation
                for i in range(n3):
                    dq += P[r, i] * zk[i]
                for i in range(n):
                    dq += G[r, i] * f[i]
                zn[r] = zk[r] + dq
                zn[n + r] = a1 * dq - zk[n + r]
                zn[2 * n + r] = a0 * dq - a2 * zk[n + r] - zk[2 * n + r]
            if nb == 0:
                zo[:] = zn
            elif not _advance(zk, xs, st, zn, hs, t[k] - hs, lev, e0, e1, R0, Ge, M, C,
                              M_inv, K0, Kel, Gc, Gr, GV, W, bl, pos, kbd, DZV, bvec, us,
                              Ure, Uim, F, zo, xo, so):  # fmt: skip
                return k, 1  # Newton's iterations on the states: the Python step
            lk[:] = lev
        else:
            # a step split at a stiffness jump: its sub-steps one after the other, each
            # a solve of its own length; nothing is kept unless all are taken here
            zk[:] = z
            xk[:] = xs
            sk[:] = st
            lk[:] = cur
            Us = U[k - 1]
            UDs = UD[k - 1]
            for m in range(sub[k], sub[k + 1]):
                lev = sub_lev[m]
                hm = sub_h[m]
                if not _same(lev, lk):
                    _terms(Us, UDs, lev, Gc, Gr, GV, bl, kbd, R0s, Ges)
                    zk[:] = _restart(zk, sk, lev, R0s, Ges, pos, kbd, M_inv, C, K0, Kel, n)
                    lk[:] = lev
                _terms(sub_U[m], sub_UD[m], lev, Gc, Gr, GV, bl, kbd, R0, Ge)
                for j in range(nb):
                    acc1 = 0.0
                    for i in range(W.shape[1]):
                        acc1 += W[j, i] * sub_U[m, i]
                    e1[j] = acc1
                _load(R0, Ge, lev, sk, bl, kbd, f)
                zn[:] = _direct(zk, sk, hm, lev, f, M, C, K0, Kel, pos, n)
                if nb == 0:
                    zo[:] = zn
                elif not _advance(zk, xk, sk, zn, hm, sub_t[m] - hm, lev, e0, e1, R0, Ge,
                                  M, C, M_inv, K0, Kel, Gc, Gr, GV, W, bl, pos, kbd, DZV,
                                  bvec, us, Ure, Uim, F, zo, xo, so):  # fmt: skip
                    return k, 1
                zk[:] = zo
                if nb > 0:
                    xk[:] = xo
                    sk[:] = so
                e0[:] = e1
                Us = sub_U[m]
                UDs = sub_UD[m]
            zo[:] = zk
            xo[:] = xk
            so[:] = sk
        for r in range(n3):
            z[r] = zo[r]
            Z[k, r] = zo[r]
        if nb > 0:
            for r in range(2 * nb):
                xs[r] = xo[r]
            for j in range(nb):
                st[j] = so[j]
                S[k, j] = so[j]
        cur[:] = lk
        k += 1
    return k, 0


#: The helpers both paths share, as plain Python, bound before :func:`load` compiles
#: them in place: the simulation's Python steps call these (one definition; calling
#: them costs no compilation and no numba import).
python = SimpleNamespace(cubic_roots=_cubic_roots, graze=_graze)
