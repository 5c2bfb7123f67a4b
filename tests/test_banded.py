"""The large-train path (issue 11, scale): banded eigenpairs and the split modal sum
give the numbers of the dense path, checked against a second method."""

import sys
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
import geartrain.analysis.harmonic as harmonic
import geartrain.analysis.modes as modes
from geartrain.numeric import banded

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


@pytest.mark.slow  # over 10 s: CI runs it in its own step (-m slow)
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


def test_sparse_channels_hold_the_dense_entries():
    from geartrain.numeric.assembly import element_groups
    from geartrain.numeric.channels import build_channels

    for t in (gt.models.model_a(), gt.models.model_c(), chain(5)):
        g = element_groups(t)
        dense, sparse = build_channels(g, t.dofs), build_channels(g, t.dofs, sparse=True)
        assert dense.inputs == sparse.inputs and dense.outputs == sparse.outputs
        for k in ("G", "G_V", "G_R", "Cq", "Cv", "D", "D_rate"):
            np.testing.assert_array_equal(getattr(sparse, k).toarray(), getattr(dense, k))
        np.testing.assert_array_equal(sparse.defaults, dense.defaults)
        for element, beta in ((False, 0.0), (True, 0.0), (False, 1e-6), (True, 1e-6)):
            for a, b in zip(dense.damped_by(element, beta), sparse.damped_by(element, beta)):
                if a is None:
                    assert b is None
                else:
                    np.testing.assert_allclose(b.toarray(), a, rtol=1e-15, atol=0)


@pytest.mark.parametrize(
    "options",
    [
        {},
        {"method": "direct"},
        {"damping": gt.RayleighDamping(1e-3, 1e-6)},
        {"damping": "element"},
        {"excitation": gt.Excitation(friction={"p1-g1": 0.1})},
        {"excitation": gt.Excitation(torque={"driver": 1.0})},
        {"excitation": gt.Excitation(ste=lambda f: 1e-5 * (1 + f / 1e4))},
        {"outputs": ["displacement:p1.x", "mesh_force"]},
    ],
    ids=["modal", "direct", "rayleigh", "element", "friction", "torque", "ste(f)", "outputs"],
)
def test_sparse_channels_give_the_dense_response(options, monkeypatch):
    """Every path through the engine with the large-train channels forced on Model C."""
    t = gt.models.model_c()
    dense = gt.frf(t, (10, 20000, 80), **options)
    monkeypatch.setattr(harmonic, "SPARSE_CHANNELS", 0)
    sparse = gt.frf(t, (10, 20000, 80), **options)
    peak = np.abs(dense.values).max()
    np.testing.assert_allclose(sparse.values, dense.values, rtol=0, atol=1e-13 * peak)
    if not options:
        a = gt.HarmonicAnalysis(t).response((10, 20000, 40), contributions=True)
        monkeypatch.setattr(harmonic, "SPARSE_CHANNELS", 10**9)
        b = gt.HarmonicAnalysis(t).response((10, 20000, 40), contributions=True)
        np.testing.assert_allclose(
            a.contributions, b.contributions, rtol=0, atol=1e-13 * np.abs(b.contributions).max()
        )


def test_real_weights_modal_sum_against_the_closed_form(monkeypatch):
    """The real-weight layout of the modal sum against h @ W + d written out."""
    rng = np.random.default_rng(0)
    lam, c = np.sort(rng.uniform(1, 1e8, (3, 12)), axis=-1), rng.uniform(0, 10, (3, 12))
    w = np.geomspace(1, 1e5, 300)
    W, d = rng.standard_normal((3, 12, 5)), rng.standard_normal((3, 5)) + 1j
    h = 1 / (lam[:, None, :] - (w**2)[None, :, None] + 1j * w[None, :, None] * c[:, None, :])
    ref = h @ W + d[:, None, :]
    monkeypatch.setattr(harmonic, "REAL_SUM_MIN", 0)  # the real layout at this size
    for weights in (W, W.astype(complex)):  # real, and complex with zero imaginary part
        Y = harmonic._modal_sum(lam, c, w, weights, d)
        np.testing.assert_allclose(Y, ref, rtol=0, atol=1e-15 * np.abs(ref).max())
    Y = harmonic._modal_sum(lam, c, w, W + 1e-3j * W, d)  # the complex layout
    ref = h @ (W + 1e-3j * W) + d[:, None, :]
    np.testing.assert_allclose(Y, ref, rtol=0, atol=1e-15 * np.abs(ref).max())
