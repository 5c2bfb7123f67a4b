"""The frequency-sweep kernels: numpy and numba paths agree, and the dispatcher
chooses between them by the work done so far (geartrain.numeric.kernels)."""

import subprocess
import sys
import warnings

import numpy as np
import pytest

from geartrain.numeric import kernels

numba = pytest.importorskip("numba")


@pytest.fixture
def fresh(monkeypatch):
    """The dispatcher as a new process finds it: nothing counted, numba not loaded."""
    monkeypatch.setattr(kernels, "_compiled", None)
    monkeypatch.setattr(kernels, "_numpy_work", 0)
    monkeypatch.setattr(kernels, "calls", {"numpy": 0, "numba": 0})
    monkeypatch.setattr(kernels, "numba_error", None)
    return kernels


def compiled():
    kernels._load_numba()
    assert kernels._compiled, kernels.numba_error
    return kernels._compiled


def receptance_inputs(cases, m, n_f, seed=0):
    rng = np.random.default_rng(seed)
    lam = rng.uniform(0.0, 4e9, (cases, m))
    c = rng.uniform(0.0, 2e3, (cases, m))
    w = np.linspace(0.0, 2 * np.pi * 20000, n_f)
    lam[:, 0] = 0.0  # a rigid-body mode: 0/0 at w = 0
    if m > 1 and n_f > 3:
        c[:, 1] = 0.0  # an undamped mode, exactly at its resonance: 1/0
        w[3] = np.sqrt(lam[0, 1])
        lam[0, 1] = w[3] * w[3]
    return lam, c, w


def pair_inputs(cases, n_f, n_out, n, seed=0):
    rng = np.random.default_rng(seed)
    parts = rng.standard_normal((cases, n_f, 2 * n_out)) * 10.0 ** rng.uniform(-3, 3)
    first = rng.integers(0, n_out, n).astype(np.intp)
    second = rng.integers(0, n_out, n).astype(np.intp)
    return parts, first, second


@pytest.mark.parametrize("cases, m, n_f", [(1, 34, 2000), (4, 7, 301), (1, 1, 1)])
def test_receptance_rows_numpy_equals_numba_bitwise(cases, m, n_f):
    lam, c, w = receptance_inputs(cases, m, n_f)
    want = np.full((cases, 2 * m + 1, n_f), np.nan)
    got = want.copy()
    compiled()[0](lam, c, w, want)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the loop is silent about 1/0; so must numpy be
        kernels._receptance_rows_numpy(lam, c, w, got)
    np.testing.assert_array_equal(got, want)
    assert np.isfinite(got).sum() < got.size  # the zero denominator was exercised


def test_receptance_rows_numpy_writes_into_a_strided_block():
    # _modal_sum hands over a slice of a reused buffer, shorter along frequency
    lam, c, w = receptance_inputs(2, 5, 40)
    buffer = np.zeros((2, 11, 64))
    kernels._receptance_rows_numpy(lam, c, w, buffer[:, :, :40])
    want = np.empty((2, 11, 40))
    kernels._receptance_rows_numpy(lam, c, w, want)
    np.testing.assert_array_equal(buffer[:, :, :40], want)
    assert not buffer[:, :, 40:].any()


@pytest.mark.parametrize("cases, n_f, n_out, n", [(1, 2000, 20, 4), (3, 17, 9, 12), (2, 5, 3, 0)])
def test_pair_magnitudes_numpy_equals_numba_bitwise(cases, n_f, n_out, n):
    parts, first, second = pair_inputs(cases, n_f, n_out, n)
    want, want_total = np.full((cases, n_f, n), np.nan), np.full((cases, n_f), np.nan)
    got, got_total = want.copy(), want_total.copy()
    compiled()[1](parts, first, second, want, want_total)
    kernels._pair_magnitudes_numpy(parts, first, second, got, got_total)
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(got_total, want_total)


def test_dispatcher_uses_numpy_below_the_threshold(fresh, monkeypatch):
    monkeypatch.setattr(fresh, "NUMBA_THRESHOLD", 10**9)
    lam, c, w = receptance_inputs(1, 3, 50)
    out = np.empty((1, 7, 50))
    fresh.receptance_rows(lam, c, w, out)
    parts, first, second = pair_inputs(1, 50, 4, 2)
    fresh.pair_magnitudes(parts, first, second, np.empty((1, 50, 2)), np.empty((1, 50)))
    assert fresh.calls == {"numpy": 2, "numba": 0}
    assert fresh._compiled is None and fresh._numpy_work == 3 * 50 + 50 * 2


def test_dispatcher_switches_to_numba_once_the_work_adds_up(fresh, monkeypatch):
    lam, c, w = receptance_inputs(1, 3, 50)  # 150 entries a call
    monkeypatch.setattr(fresh, "NUMBA_THRESHOLD", 200)
    results = []
    for _ in range(3):
        out = np.empty((1, 7, 50))
        fresh.receptance_rows(lam, c, w, out)
        results.append(out)
    assert fresh.calls == {"numpy": 1, "numba": 2}  # 150 <= 200 < 300
    np.testing.assert_array_equal(results[0], results[1])
    parts, first, second = pair_inputs(1, 4, 2, 1)
    fresh.pair_magnitudes(parts, first, second, np.empty((1, 4, 1)), np.empty((1, 4)))
    assert fresh.calls["numba"] == 3  # and stays there


def test_dispatcher_uses_numba_at_once_for_one_large_call(fresh, monkeypatch):
    monkeypatch.setattr(fresh, "NUMBA_THRESHOLD", 100)
    lam, c, w = receptance_inputs(1, 3, 50)
    fresh.receptance_rows(lam, c, w, np.empty((1, 7, 50)))
    assert fresh.calls == {"numpy": 0, "numba": 1}


def test_without_numba_numpy_serves_every_call(fresh, monkeypatch):
    lam, c, w = receptance_inputs(2, 4, 30)
    want = np.empty((2, 9, 30))
    compiled()[0](lam, c, w, want)
    monkeypatch.setattr(fresh, "_compiled", None)
    monkeypatch.setitem(sys.modules, "numba", None)  # import numba raises ImportError
    monkeypatch.setattr(fresh, "NUMBA_THRESHOLD", 0)
    out = np.empty_like(want)
    fresh.receptance_rows(lam, c, w, out)
    fresh.receptance_rows(lam, c, w, out)
    assert fresh.calls == {"numpy": 2, "numba": 0}
    assert fresh._compiled is False and "numba" in fresh.numba_error
    np.testing.assert_array_equal(out, want)


def test_importing_the_kernels_does_not_import_numba():
    code = "import sys, geartrain.numeric.kernels; print('numba' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False"]


def test_a_single_model_c_frf_stays_below_the_threshold():
    # 34 modes at 20,000 frequencies, its bearing forces too: far from the switch
    assert 34 * 20_000 + 20_000 * 8 < kernels.NUMBA_THRESHOLD / 10


def test_numba_caches_beside_geartrains_code_not_in_the_package(tmp_path):
    """An installed package's own folder is site-packages: numba's cache files there
    outlive an uninstall and shadow a later editable install. They go to geartrain's
    code cache instead."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    probe = (
        "import numpy as np; from geartrain.numeric import kernels; kernels.NUMBA_THRESHOLD = 0; "
        "a = np.ones((1, 2)); kernels.receptance_rows(a, a, np.ones(3), np.empty((1, 5, 3))); "
        "print(kernels.calls['numba'], kernels.numba_error)"
    )
    env = dict(os.environ, GEARTRAIN_CACHE_DIR=str(tmp_path))
    env.pop("NUMBA_CACHE_DIR", None)
    package = Path(kernels.__file__).parent
    before = set(package.rglob("*.nb[ic]"))
    out = subprocess.run(
        [sys.executable, "-c", probe], env=env, capture_output=True, text=True, check=True
    ).stdout.split()
    if out[1] != "None":
        pytest.skip(f"numba unavailable: {' '.join(out[1:])}")
    assert out[0] == "1"
    assert list(tmp_path.rglob("*.nbi")), "numba's index should be in the code cache"
    assert set(package.rglob("*.nb[ic]")) == before


def sparse_sum_inputs(cases, m, n_out, n_f, seed=0):
    """Weights of a few modes per output (uncoupled blocks), one case with a zero weight
    where the others have one, and complex feed-through."""
    rng = np.random.default_rng(seed)
    lam = rng.uniform(1e4, 4e9, (cases, m))
    c = rng.uniform(1.0, 2e3, (cases, m))
    w = np.linspace(60.0, 2 * np.pi * 20000, n_f)
    W = rng.standard_normal((cases, m, n_out)) * (rng.random((m, n_out)) < 0.4)
    W[0, :, :] *= rng.random((m, n_out)) < 0.7  # case 0 drops some pairs the others use
    reach = np.any(W != 0, axis=0).T
    start = np.zeros(n_out + 1, np.intp)
    np.cumsum(reach.sum(axis=1), out=start[1:])
    modes = np.nonzero(reach)[1].astype(np.intp)
    d = rng.standard_normal((cases, n_out, 2))
    return lam, c, w, W, start, modes, d


@pytest.mark.parametrize("cases, m, n_out, n_f", [(5, 14, 8, 300), (2, 3, 2, 1), (1, 9, 4, 257)])
def test_sparse_modal_sum_numpy_equals_numba_bitwise_and_the_dense_sum(cases, m, n_out, n_f):
    args = sparse_sum_inputs(cases, m, n_out, n_f)
    lam, c, w, W, start, modes, d = args
    want = np.full((cases, n_f, 2 * n_out), np.nan)
    got = want.copy()
    compiled()[2](*args, want)
    kernels._sparse_modal_sum_numpy(*args, got)
    np.testing.assert_array_equal(got, want)
    # the second method: the complex sum over every mode, zero weights included
    h = 1.0 / (lam[:, None, :] - (w**2)[None, :, None] + 1j * w[None, :, None] * c[:, None, :])
    dense = np.einsum("kfr,kro->kfo", h, W) + d.view(complex)[..., 0][:, None, :]
    scale = np.abs(dense).max()
    assert np.abs(want.view(complex) - dense).max() <= 1e-14 * scale


def test_sparse_modal_sum_of_a_case_does_not_depend_on_its_batch():
    lam, c, w, W, start, modes, d = sparse_sum_inputs(4, 10, 6, 200)
    together = np.empty((4, 200, 12))
    compiled()[2](lam, c, w, W, start, modes, d, together)
    alone = np.empty((1, 200, 12))
    own = np.any(W[:1] != 0, axis=0).T  # case 0 alone: only its own pairs listed
    start0 = np.zeros(7, np.intp)
    np.cumsum(own.sum(axis=1), out=start0[1:])
    modes0 = np.nonzero(own)[1].astype(np.intp)
    compiled()[2](lam[:1], c[:1], w, W[:1], start0, modes0, d[:1], alone)
    np.testing.assert_array_equal(alone, together[:1])


@pytest.mark.parametrize(
    "cases, m, n_out, n_f, pairs",
    [(5, 14, 8, 300, ([0, 1, 2, 3], [4, 5, 6, 7])), (3, 9, 6, 257, ([4, 0], [1, 5])),
     (2, 3, 2, 1, ([0], [1]))],
)  # fmt: skip
def test_sparse_modal_magnitudes_equal_the_sum_then_the_magnitudes_bitwise(
    cases, m, n_out, n_f, pairs
):
    """The fused kernel gives the bits of sparse_modal_sum followed by pair_magnitudes
    (the same operations in the same order), compiled and in numpy, with each vector's
    magnitude or the sum alone, and with outputs no pair uses left out."""
    args = sparse_sum_inputs(cases, m, n_out, n_f, seed=2)
    first, second = (np.array(p, np.intp) for p in pairs)
    parts = np.empty((cases, n_f, 2 * n_out))
    compiled()[2](*args, parts)
    want, want_total = np.empty((cases, n_f, len(first))), np.empty((cases, n_f))
    compiled()[1](parts, first, second, want, want_total)
    for run in (compiled()[3], kernels._sparse_modal_magnitudes_numpy):
        got, total = np.full_like(want, np.nan), np.full_like(want_total, np.nan)
        run(*args, first, second, got, total)
        np.testing.assert_array_equal(got, want)
        np.testing.assert_array_equal(total, want_total)
        total[...] = np.nan
        run(*args, first, second, np.empty((cases, n_f, 0)), total)
        np.testing.assert_array_equal(total, want_total)
    # the second method: magnitudes of the dense complex sum
    lam, c, w, W, _, _, d = args
    h = 1.0 / (lam[:, None, :] - (w**2)[None, :, None] + 1j * w[None, :, None] * c[:, None, :])
    y = np.einsum("kfr,kro->kfo", h, W) + d.view(complex)[..., 0][:, None, :]
    dense = np.sqrt(np.abs(y[..., first]) ** 2 + np.abs(y[..., second]) ** 2)
    assert np.abs(want - dense).max() <= 1e-14 * np.abs(y).max()
