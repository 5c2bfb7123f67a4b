"""No result carries NaN or infinity without a named error first (issue 11): the
classes of input that used to produce them, each with the law or closed form the
clean result must obey."""

import warnings

import numpy as np
import pytest

import geartrain as gt


def test_subnormal_positive_field_is_refused_naming_it():
    t = gt.models.model_a()
    with pytest.raises(gt.ParameterError, match="gear 'p1': mass .*smallest normal"):
        t.set("p1", "mass", 1e-310)


def test_mass_scaled_overflow_names_the_dof():
    t = gt.models.model_a()
    t.set("p1", "mass", 1e-300)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(gt.ParameterError, match="DOF 'p1.x'"):
            t.modes()


def test_undamped_frf_on_a_natural_frequency_is_refused():
    t = gt.models.model_a()
    f = t.modes().frequencies_hz[3]
    with pytest.raises(gt.ParameterError, match="undamped mode"):
        gt.frf(t, [f], damping=0.0)
    # just off it the undamped response is finite and large: 1/(w_r^2 - w^2) diverges
    near = gt.frf(t, [f * (1 + 1e-9)], damping=0.0).mesh_force("p1-g1")
    far = gt.frf(t, [f * 1.01], damping=0.0).mesh_force("p1-g1")
    assert np.isfinite(near).all() and abs(near[0]) > 1e5 * abs(far[0])


@pytest.mark.parametrize("damping", [0.01, gt.RayleighDamping(1e-3, 1e-6)])
def test_vanishing_frequency_with_a_rigid_mode_is_refused(damping):
    with pytest.raises(gt.GearTrainError, match="Hz"):
        gt.frf(gt.models.model_a(), [1e-300], damping=damping)


def test_force_magnitudes_that_overflow_when_squared_stay_finite():
    """|F|^2 overflows beyond 1.3e154; the magnitude does not. By linearity in the STE,
    ste = 5e-5 * 1e160 gives 1e160 times the response."""
    base, big = gt.models.model_a(), gt.models.model_a()
    for t, scale in ((base, 1.0), (big, 1e160)):
        for e in t.elements("mesh"):
            t.set(e.name, "ste", 5e-5 * scale)
            t.set(e.name, "friction", 0.0)
    grid = (10, 20000, 50)
    a, b = gt.frf(base, grid), gt.frf(big, grid)
    mag = b.bearing_force("p1")
    assert np.isfinite(mag).all() and mag.max() > 1e154
    # to rounding of each spectrum's peak (the small values are differences of modes)
    ref = 1e160 * a.bearing_force("p1")
    np.testing.assert_allclose(mag, ref, rtol=0, atol=1e-12 * ref.max())
    total = 1e160 * a.bearing_force_sum()
    np.testing.assert_allclose(b.bearing_force_sum(), total, rtol=0, atol=1e-12 * total.max())


def test_study_warns_like_a_single_train():
    """A study's cases get the checks a single train gets: a damping ratio >= 1 and a
    stiffness ratio beyond what double precision resolves, naming the case."""
    base = gt.models.model_a()
    k = base.element("p1-g1").attrs["stiffness"]
    cases = {"ok": {}, "stiff": {("p1-g1", "stiffness"): k * 1e21}, "over": {"zeta": 1.5}}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gt.Study(base, cases)
    text = [str(w.message) for w in caught if w.category is gt.GearTrainWarning]
    assert any("case 'stiff'" in m and "1 of 3 cases" in m for m in text), text
    assert any(">= 1" in m and "'over'" in m for m in text), text
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gt.Study(base, {"ok": {}, "soft": {("p1-g1", "stiffness"): k * 0.5}})
