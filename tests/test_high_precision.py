"""Model C's eigenvalues against a 50-digit mpmath solution built from the parameters."""

import mpmath as mp
import numpy as np
import pytest

import geartrain as gt


def mp_eigenvalues(train, dps=50):
    """omega^2 of ``train`` at ``dps`` digits, assembled from the spec's formulas
    (thesis.md Sec. 3) with every parameter read as its decimal repr."""
    mp.mp.dps = dps
    g = train.graph
    idx = {d: i for i, d in enumerate(train.dofs)}
    n = len(idx)
    K = mp.zeros(n, n)
    m = [mp.mpf(0)] * n

    def val(x):
        return mp.mpf(repr(float(x)))

    def add(vec, k):
        for a, va in vec.items():
            for b, vb in vec.items():
                K[idx[a], idx[b]] += k * va * vb

    for node in train.bodies:
        d = g.nodes[node]
        m[idx[f"{node}.theta"]] = val(d["inertia"])
        if d["kind"] == "gear":
            for c, k in (("x", "kx"), ("y", "ky")):
                m[idx[f"{node}.{c}"]] = val(d["mass"])
                add({f"{node}.{c}": 1}, val(d["bearing"][k]))
    for a, b, d in train.iter_meshes():
        assert d["angle"] == 0.0
        r = {n_: val(g.nodes[n_]["base_radius"]) for n_ in (a, b)}
        add(
            {f"{a}.x": 1, f"{b}.x": -1, f"{a}.theta": r[a], f"{b}.theta": r[b]}, val(d["stiffness"])
        )
    for a, b, d in train.iter_shafts():
        add({f"{a}.theta": 1, f"{b}.theta": -1}, val(d["stiffness"]))
    A = mp.matrix(n, n)
    for i in range(n):
        for j in range(n):
            A[i, j] = K[i, j] / mp.sqrt(m[i] * m[j])
    ev, _ = mp.eigsy(A)
    return sorted(ev[i] for i in range(n))


def test_model_c_eigenvalues_to_1e_10():
    t = gt.models.model_c()
    ref = mp_eigenvalues(t)
    lam = t.modes().omega2
    assert abs(ref[0]) < mp.mpf("1e-30")  # the reference's rigid-body mode
    assert lam[0] == 0.0
    for computed, exact in zip(lam[1:], ref[1:]):
        assert abs(computed - float(exact)) <= 1e-10 * float(exact)


def test_high_precision_reference_sees_the_unrefined_error():
    """The check is sharp: eigh alone misses the 3.7 Hz mode by more than 1e-10."""
    from geartrain.assembly import assemble
    from geartrain.modes import solve_modes

    t = gt.models.model_c()
    s = assemble(t)
    raw, _, _ = solve_modes(s.M, s.K)
    exact = float(mp_eigenvalues(t)[1])
    assert abs(raw[1] - exact) > 1e-10 * exact
    assert np.isclose(raw[1], exact, rtol=1e-8)
    assert t.modes().omega2[1] == pytest.approx(exact, rel=1e-10)
