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
    from geartrain.core.assembly import assemble
    from geartrain.core.modes import solve_modes

    t = gt.models.model_c()
    s = assemble(t)
    raw, _, _ = solve_modes(s.M, s.K)
    exact = float(mp_eigenvalues(t)[1])
    assert abs(raw[1] - exact) > 1e-10 * exact
    assert np.isclose(raw[1], exact, rtol=1e-8)
    assert t.modes().omega2[1] == pytest.approx(exact, rel=1e-10)
