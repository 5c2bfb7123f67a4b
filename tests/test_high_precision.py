"""Model C's eigenvalues against a 50-digit mpmath solution built from the parameters."""

import mpmath as mp
import numpy as np
import pytest
from reference import reference_entries

import geartrain as gt


def mp_eigenvalues(train, dps=50):
    """omega^2 of ``train`` at ``dps`` digits, from the independent reference assembly
    with every parameter read as its decimal repr."""
    mp.mp.dps = dps
    m, entries = reference_entries(
        train, val=lambda x: mp.mpf(repr(float(x))), cos=mp.cos, sin=mp.sin, radians=mp.radians
    )
    n = len(m)
    A = mp.matrix(n, n)
    for (i, j), k in entries.items():
        A[i, j] = k / mp.sqrt(m[i] * m[j])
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
    from geartrain.analysis.modes import solve_modes
    from geartrain.numeric.assembly import assemble

    t = gt.models.model_c()
    s = assemble(t)
    raw, _, _ = solve_modes(s.M, s.K)
    exact = float(mp_eigenvalues(t)[1])
    assert abs(raw[1] - exact) > 1e-10 * exact
    assert np.isclose(raw[1], exact, rtol=1e-8)
    assert t.modes().omega2[1] == pytest.approx(exact, rel=1e-10)


# --- stiff and nearly massless trains (issue 11): a mode must never pass for rigid ---


def _scaled_mesh(train, factor):
    for e in train.elements("mesh"):
        train.set(e.name, "stiffness", e.attrs["stiffness"] * factor)
    return train


def _light_body(train, body, value):
    train.set(body, "mass", value)
    train.set(body, "inertia", value)
    return train


STIFF_OR_LIGHT = {
    "A, mesh x1e11": lambda: _scaled_mesh(gt.models.model_a(), 1e11),
    "A, pinion 1e-12": lambda: _light_body(gt.models.model_a(), "p1", 1e-12),
    "C, meshes x1e11": lambda: _scaled_mesh(gt.models.model_c(), 1e11),
    "C, pinion 1e-12": lambda: _light_body(gt.models.model_c(), "p1", 1e-12),
    "A, mesh x1e14, pinion 1e-9": lambda: _light_body(
        _scaled_mesh(gt.models.model_a(), 1e14), "p1", 1e-9
    ),
}


@pytest.mark.filterwarnings("ignore::geartrain.errors.GearTrainWarning")
@pytest.mark.parametrize("make", STIFF_OR_LIGHT.values(), ids=STIFF_OR_LIGHT.keys())
def test_stiff_or_light_trains_against_50_digits(make):
    """Every flexible mode to 1e-10 of the 50-digit solution, and exactly as many rigid
    modes as the reference has (at a stiffness ratio of 1e16 the assembled K alone
    cannot do better than about 1 %: the refinement forms K from element energies)."""
    t = make()
    ref = np.array([float(x) for x in mp_eigenvalues(t)])
    m = t.modes()
    top = ref.max()
    n_ref = int(np.count_nonzero(ref < 1e-28 * top))
    assert m.n_rigid == n_ref == 1
    assert np.all(m.omega2[: m.n_rigid] == 0)
    np.testing.assert_allclose(m.omega2[m.n_rigid :], ref[n_ref:], rtol=1e-10)
    # an explicit rigid_tol keeps the refinement: the same numbers
    np.testing.assert_array_equal(t.modes(rigid_tol=1e-6).omega2, m.omega2)


@pytest.mark.filterwarnings("ignore::geartrain.errors.GearTrainWarning")
def test_stiff_train_defeats_the_plain_eigensolver():
    """The check is sharp: on the same matrices plain eigh misses the 12.6 Hz mode by
    more than 1 % and calls it rigid at the old threshold."""
    from geartrain.analysis.modes import solve_modes
    from geartrain.numeric.assembly import assemble

    t = STIFF_OR_LIGHT["A, mesh x1e11"]()
    s = assemble(t)
    raw, _, rigid = solve_modes(s.M, s.K, rigid_tol=1e-10)
    exact = float(mp_eigenvalues(t)[1])
    assert rigid.sum() > 1 or abs(raw[1] - exact) > 1e-2 * exact
    assert t.modes().omega2[1] == pytest.approx(exact, rel=1e-12)


@pytest.mark.filterwarnings("ignore::geartrain.errors.GearTrainWarning")
@pytest.mark.parametrize("seed", range(12))
def test_random_trains_with_an_extreme_element_against_50_digits(seed):
    """A seeded class test: random trains (chains, branches, compound shafts, free or
    held translations) with one mesh made 1e8-1e12 times stiffer or one gear 1e-8-1e-12
    times lighter: the rigid count equals the 50-digit reference's and every flexible
    mode agrees with it to 1e-9."""
    from randomtrains import random_train

    rng = np.random.default_rng(1000 + seed)
    t = random_train(seed, ground=bool(seed % 3 == 0))
    meshes, gears = t.elements("mesh"), t.bodies_of("gear")
    if meshes and seed % 2:
        e = meshes[int(rng.integers(len(meshes)))]
        t.set(e.name, "stiffness", e.attrs["stiffness"] * 10 ** rng.uniform(8, 12))
    else:
        g = gears[int(rng.integers(len(gears)))]
        f = 10 ** -rng.uniform(8, 12)
        _light_body(t, g, t.graph.nodes[g]["mass"] * f)
        t.set(g, "inertia", t.graph.nodes[g]["mass"] * 1e-4)
    ref = np.array([float(x) for x in mp_eigenvalues(t, dps=60)])
    m = t.modes()
    n_ref = int(np.count_nonzero(ref < 1e-30 * ref.max()))
    assert m.n_rigid == n_ref
    np.testing.assert_allclose(m.omega2[n_ref:], ref[n_ref:], rtol=1e-9)


def test_conditioning_warning_only_where_digits_are_lost():
    """Model A's mesh 1e11 times stiffer is resolved to 1e-12 (above): no warning; 1e20
    times stiffer loses digits even after refinement: a warning naming the mesh."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _scaled_mesh(gt.models.model_a(), 1e11).modes()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        _scaled_mesh(gt.models.model_a(), 1e20).modes()
    messages = [str(w.message) for w in caught if w.category is gt.GearTrainWarning]
    assert any("mesh 'p1-g1'" in m and "even after refinement" in m for m in messages)
    assert any("not a rigid-body mode" in m for m in messages)
