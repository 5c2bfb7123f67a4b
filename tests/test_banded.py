"""The large-train path (issue 11, scale): banded eigenpairs and the split modal sum
give the numbers of the dense path, checked against a second method."""

import sys
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
import geartrain.core.harmonic as harmonic
import geartrain.core.modes as modes
from geartrain.core import banded

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from chains import chain  # noqa: E402


def _banded_matrix(n, b, seed):
    rng = np.random.default_rng(seed)
    A = np.zeros((n, n))
    for k in range(b + 1):
        d = rng.standard_normal(n - k)
        A += np.diag(d, k) + (np.diag(d, -k) if k else 0)
    return A


@pytest.mark.parametrize("seed", range(3))
def test_banded_eigh_against_dense(seed):
    A = _banded_matrix(400, 3, seed)
    order, b = banded.bandwidth_order(A)
    lam, V = banded.banded_eigh(A, order, b)
    ref = np.linalg.eigvalsh(A)
    top = np.abs(ref).max()
    np.testing.assert_allclose(lam, ref, rtol=0, atol=1e-13 * top)
    np.testing.assert_allclose(V.T @ V, np.eye(len(A)), rtol=0, atol=1e-11)
    assert np.linalg.norm(A @ V - V * lam, axis=0).max() <= 1e-13 * top


def test_banded_eigh_with_exactly_repeated_eigenvalues():
    """Two identical uncoupled halves: every eigenvalue twice. Inverse iteration alone
    would find one vector twice; the cluster step keeps them orthonormal."""
    half = _banded_matrix(200, 2, 7)
    A = np.block([[half, np.zeros_like(half)], [np.zeros_like(half), half]])
    order, b = banded.bandwidth_order(A)
    lam, V = banded.banded_eigh(A, order, b)
    np.testing.assert_allclose(lam[0::2], lam[1::2], rtol=0, atol=1e-12 * np.abs(lam).max())
    np.testing.assert_allclose(V.T @ V, np.eye(len(A)), rtol=0, atol=1e-11)
    assert np.linalg.norm(A @ V - V * lam, axis=0).max() <= 1e-12 * np.abs(lam).max()


def test_compiled_and_lapack_banded_solves_agree():
    A = _banded_matrix(300, 3, 3)
    order, b = banded.bandwidth_order(A)
    P = A[np.ix_(order, order)]
    band = np.zeros((3 * b + 1, len(P)))
    for k in range(-b, b + 1):
        if k >= 0:
            band[2 * b - k, k:] = np.diagonal(P, k)
        else:
            band[2 * b - k, :k] = np.diagonal(P, k)
    x = np.random.default_rng(0).standard_normal(len(P))
    shift = 0.37
    exact = np.linalg.solve(P - shift * np.eye(len(P)), x)
    banded._shifted_solver(band, b)  # loads the compiled loops where numba is
    solvers = [banded._LapackSolver(band, b)]
    if banded._loops:
        solvers.append(banded._CompiledSolver(band, b, banded._loops))
    for s in solvers:
        np.testing.assert_allclose(s(s.factor(shift), x), exact, rtol=1e-10)


@pytest.fixture(scope="module")
def long_chain():
    return chain(800)  # its x-theta block of 1,602 DOF takes the banded path


def test_long_chain_banded_modes_and_frf_equal_dense(long_chain, monkeypatch):
    t = long_chain
    m = t.modes()
    r = gt.frf(t, (10, 20000, 200), outputs=["bearing_force"])
    monkeypatch.setattr(modes, "BANDED_MIN", 10**9)  # the dense eigh, as before
    monkeypatch.setattr(harmonic, "SPLIT_MIN", 10**18)  # and one dense modal sum
    m_dense = t.modes()
    r_dense = gt.frf(t, (10, 20000, 200), outputs=["bearing_force"])
    assert m.n_rigid == m_dense.n_rigid
    np.testing.assert_allclose(m.omega2, m_dense.omega2, rtol=1e-11)
    peak = np.abs(r_dense.values).max()
    np.testing.assert_allclose(r.values, r_dense.values, rtol=0, atol=1e-11 * peak)


def test_split_modal_sum_equals_the_single_product(monkeypatch):
    t = chain(60)
    whole = gt.frf(t, (10, 20000, 300))
    monkeypatch.setattr(harmonic, "SPLIT_MIN", 0)
    assert gt.HarmonicAnalysis(t)._sparse_split() is not None
    split = gt.frf(t, (10, 20000, 300))
    peak = np.abs(whole.values).max()
    np.testing.assert_allclose(split.values, whole.values, rtol=0, atol=1e-14 * peak)
