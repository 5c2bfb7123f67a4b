"""All eigenpairs of a large symmetric matrix of small bandwidth: chains and most real
trains, once their DOFs are put in reverse Cuthill-McKee order.

LAPACK's banded driver (``dsbevd``) spends O(N^3) in plane rotations to accumulate its
reduction; a dense ``eigh`` of a 6,000-DOF block takes about a minute. Here the
eigenvalues come from the banded reduction without vectors (``dsbev``: O(N^2 b), a
backward-stable sweep), and each eigenvector from inverse iteration on the banded
``A - lambda I`` (one LU and two solves, O(N b^2)). Eigenvalues closer together than
``CLUSTER`` times the largest are solved as a cluster, as LAPACK's ``dstein`` does: each
new iterate is orthogonalised against the cluster's previous vectors, and the cluster
is finished by a Rayleigh-Ritz step on its span, so nearly equal eigenvalues (identical
stages) still give orthonormal vectors; vectors of different clusters are then
orthogonal to about ``1e-16 / CLUSTER``.
"""

from __future__ import annotations

import numpy as np

from geartrain.numeric.kernels import _numba_cache_dir

#: Eigenvalues nearer than this fraction of the largest are one cluster.
CLUSTER = 1e-5

#: Inverse-iteration steps per vector (the shift is accurate to rounding: two suffice).
STEPS = 2


def bandwidth_order(A: np.ndarray) -> tuple[np.ndarray, int]:
    """A reverse Cuthill-McKee permutation of ``A``'s pattern and the bandwidth it gives.

    Parameters
    ----------
    A : ndarray, shape (N, N)

    Returns
    -------
    order : ndarray of int
    bandwidth : int
        Largest ``|i - j|`` of a nonzero of ``A[order][:, order]``.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import reverse_cuthill_mckee

    order = reverse_cuthill_mckee(csr_matrix(A != 0), symmetric_mode=True)
    i, j = np.nonzero(A[np.ix_(order, order)])
    return np.asarray(order, dtype=np.intp), int(np.max(np.abs(i - j), initial=0))


def banded_eigh(A: np.ndarray, order: np.ndarray, b: int) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (ascending) and orthonormal eigenvectors of symmetric ``A``.

    Parameters
    ----------
    A : ndarray, shape (N, N)
        Symmetric; ``A[order][:, order]`` has bandwidth ``b``.
    order : ndarray of int
    b : int

    Returns
    -------
    lam : ndarray, shape (N,)
    V : ndarray, shape (N, N)
        Eigenvectors as columns, in ``A``'s own DOF order.
    """
    from scipy.linalg import eig_banded

    P = A[np.ix_(order, order)]
    n = len(P)
    upper = np.zeros((b + 1, n))
    for k in range(b + 1):
        upper[b - k, k:] = np.diagonal(P, k)
    lam = eig_banded(upper, eigvals_only=True)
    # general band storage for LU with pivoting: rows kl + ku - k hold diagonal k
    band = np.zeros((3 * b + 1, n))
    for k in range(-b, b + 1):
        row = 2 * b - k
        if k >= 0:
            band[row, k:] = np.diagonal(P, k)
        else:
            band[row, :k] = np.diagonal(P, k)
    diagonals = {k: np.diagonal(P, k).copy() for k in range(-b, b + 1)}
    solve = _shifted_solver(band, b)
    top = max(np.abs(lam).max(), np.finfo(float).tiny)
    tiny = np.finfo(float).eps * top
    rng = np.random.default_rng(0)  # seeded: the same vectors on every run
    V = np.empty((n, n))  # eigenvectors as rows: a cluster's block stays contiguous
    start = 0
    while start < n:
        stop = start + 1
        while stop < n and lam[stop] - lam[stop - 1] < CLUSTER * top:
            stop += 1
        for i in range(start, stop):
            # nudge the shift off the eigenvalue by rounding, so the LU is not exactly
            # singular, and by its rank in a cluster so equal values get distinct ones
            factors = solve.factor(lam[i] + tiny * (1 + i - start))
            x = rng.standard_normal(n)
            for _ in range(STEPS):
                x = solve(factors, x)
                if i > start:  # against the cluster's earlier vectors (the QR below
                    # restores full orthogonality; this keeps the iterates apart)
                    x -= (V[start:i] @ x) @ V[start:i]
                x /= np.linalg.norm(x)
            V[i] = x
        if stop - start > 1:  # Rayleigh-Ritz on the cluster's span
            Q, _ = np.linalg.qr(V[start:stop].T)
            w, U = np.linalg.eigh(Q.T @ _band_product(diagonals, Q))
            lam[start:stop], V[start:stop] = w, (Q @ U).T
        start = stop
    out = np.empty_like(V)
    out[order] = V.T
    return lam, out


def _band_product(diagonals: dict[int, np.ndarray], X: np.ndarray) -> np.ndarray:
    """``A @ X`` from ``A``'s diagonals ``{k: A.diagonal(k)}``: O(N b) per column."""
    Y = np.zeros_like(X)
    n = len(X)
    for k, d in diagonals.items():
        if k >= 0:
            Y[: n - k] += d[:, None] * X[k:]
        else:
            Y[-k:] += d[:, None] * X[: n + k]
    return Y


class _LapackSolver:
    """``(A - shift I)^-1 x`` by LAPACK's banded LU (``gbtrf``/``gbtrs``)."""

    def __init__(self, band: np.ndarray, b: int):
        from scipy.linalg import lapack

        self.band, self.b = np.asfortranarray(band), b
        self.trf, self.trs = lapack.get_lapack_funcs(("gbtrf", "gbtrs"), (band,))

    def factor(self, shift: float):
        shifted = self.band.copy(order="F")
        shifted[2 * self.b] -= shift
        lu, piv, _ = self.trf(shifted, self.b, self.b, overwrite_ab=1)
        return lu, piv

    def __call__(self, factors, x: np.ndarray) -> np.ndarray:
        lu, piv = factors
        return self.trs(lu, self.b, self.b, x, piv)[0]


class _CompiledSolver:
    """The same LU with partial pivoting as LAPACK's ``gbtf2``, compiled: for the
    bandwidths of gear trains LAPACK's per-column calls cost ~20x the arithmetic."""

    def __init__(self, band: np.ndarray, b: int, loops):
        self.band, self.b = np.ascontiguousarray(band.T), b
        self.lu, self.solve = loops

    def factor(self, shift: float):
        ab = self.band.copy()
        piv = np.empty(ab.shape[0], dtype=np.int64)
        self.lu(ab, self.b, shift, piv)
        return ab, piv

    def __call__(self, factors, x: np.ndarray) -> np.ndarray:
        ab, piv = factors
        out = np.array(x, dtype=float)
        self.solve(ab, self.b, piv, out)
        return out


_loops = None


def _shifted_solver(band: np.ndarray, b: int):
    """The compiled solver where numba loads, else LAPACK's."""
    global _loops
    if _loops is None:
        try:
            _numba_cache_dir()
            import numba

            opts = dict(cache=True, nogil=True, error_model="numpy")
            _loops = (numba.njit(**opts)(_band_lu), numba.njit(**opts)(_band_solve))
        except Exception:  # ImportError, or a numba broken against this numpy
            _loops = False
    return _CompiledSolver(band, b, _loops) if _loops else _LapackSolver(band, b)


def _band_lu(ab, b, shift, piv):  # pragma: no cover - compiled by numba
    """LU with partial pivoting of ``A - shift I`` in LAPACK's band storage transposed,
    so that a column is contiguous (``kl = ku = b``, ``ab[j, 2b + i - j] = A[i, j]``,
    entries 0..b-1 of a column room for fill-in), in place."""
    n = ab.shape[0]
    kv = 2 * b  # row of the diagonal
    for j in range(n):
        ab[j, kv] -= shift
    for j in range(b):  # fill-in entries start zero
        for i in range(n):
            ab[i, j] = 0.0
    for j in range(n):
        km = min(b, n - 1 - j)
        p, best = 0, abs(ab[j, kv])
        for r in range(1, km + 1):
            if abs(ab[j, kv + r]) > best:
                p, best = r, abs(ab[j, kv + r])
        piv[j] = j + p
        if ab[j, kv + p] == 0.0:
            continue
        ju = min(j + 2 * b, n - 1)  # last column row j reaches after fill-in
        if p != 0:
            for c in range(j, ju + 1):
                t = ab[c, kv + p + j - c]
                ab[c, kv + p + j - c] = ab[c, kv + j - c]
                ab[c, kv + j - c] = t
        inv = 1.0 / ab[j, kv]
        for r in range(1, km + 1):
            ab[j, kv + r] *= inv
        for c in range(j + 1, ju + 1):
            u = ab[c, kv + j - c]
            if u != 0.0:
                for r in range(1, km + 1):
                    ab[c, kv + j + r - c] -= ab[j, kv + r] * u


def _band_solve(ab, b, piv, x):  # pragma: no cover - compiled by numba
    """Solve with the factors of :func:`_band_lu`, in place."""
    n = ab.shape[0]
    kv = 2 * b
    for j in range(n):  # L, with the row swaps
        p = piv[j]
        if p != j:
            t = x[p]
            x[p] = x[j]
            x[j] = t
        km = min(b, n - 1 - j)
        for r in range(1, km + 1):
            x[j + r] -= ab[j, kv + r] * x[j]
    for j in range(n - 1, -1, -1):  # U, bandwidth 2b
        x[j] /= ab[j, kv]
        for i in range(max(0, j - 2 * b), j):
            x[i] -= ab[j, kv + i - j] * x[j]
