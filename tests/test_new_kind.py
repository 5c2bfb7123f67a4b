"""A new component kind, defined in one file (tests/torsion_support.py) and registered,
works at once in every stage. Its numbers are checked against a second, independent
model of the same physics: a shaft clamped to ground, which the built-in shaft kind
already knows."""

import numpy as np
import pytest
import torsion_support
from compare import kind_scaled_error

import geartrain as gt
from geartrain.analysis.labels import label_modes, mode_energies
from geartrain.numeric.channels import output_kinds
from geartrain.numeric.symbolic import symbolic_model
from geartrain.views.latex import to_latex

K_SUPPORT = 3.5  # lbf in / rad, soft against Model A's shafts (7.09, 10.08)
C_SUPPORT = 2e-3


@pytest.fixture(autouse=True)
def kind():
    torsion_support.install()
    yield torsion_support.TORSION_SUPPORT
    torsion_support.uninstall()


def supported(damping=C_SUPPORT):
    t = gt.models.model_a()
    t.add_element("torsion_support", "load", stiffness=K_SUPPORT, damping=damping)
    return t


def clamped(damping=C_SUPPORT):
    t = gt.models.model_a()
    t.add_shaft("load", stiffness=K_SUPPORT, damping=damping)
    return t


def test_modes_equal_a_clamped_shaft():
    m, ref = supported().modes(), clamped().modes()
    assert m.n_rigid == 0 and gt.models.model_a().modes().n_rigid == 1
    np.testing.assert_allclose(m.frequencies_hz, ref.frequencies_hz, rtol=1e-12)


def test_frf_modal_under_rayleigh_damping_and_its_output():
    damping = gt.RayleighDamping(alpha=2.0, beta=3e-6)
    r = gt.frf(supported(), (10, 20000, 400), damping=damping)
    ref = gt.frf(clamped(), (10, 20000, 400), damping=damping)
    assert r.info["method"] == "modal"  # beta K includes the new kind's stiffness
    direct = gt.frf(supported(), (10, 20000, 400), damping=damping, method="direct")
    assert kind_scaled_error(r, direct) < 1e-8
    torque = r.output("support_torque", "load-ground")
    np.testing.assert_allclose(torque, ref.shaft_torque("load=ground"), rtol=1e-9, atol=0)
    # element damping carries the kind's own dashpot; the clamped shaft's is the same
    e, e_ref = (gt.frf(t, (10, 20000, 200), damping="element") for t in (supported(), clamped()))
    np.testing.assert_allclose(
        e.output("support_torque", "load-ground"), e_ref.shaft_torque("load=ground"), rtol=1e-9
    )
    assert "support_torque" in output_kinds()
    assert r.components("support_torque") == ["load-ground"]


def test_labels_symbolic_model_and_latex():
    t = supported()
    labels = label_modes(t)
    _, e = mode_energies(t)
    # the lowest mode winds the load against its soft support: the support's strain
    # energy dominates, and the label names it
    key = "torsion_support load-ground"
    assert e.strain[key][0] == max(v[0] for v in e.strain.values()) and e.strain[key][0] > 0.5
    assert labels[0].family == "torsional" and labels[0].shaft == "load-ground"
    assert labels[0].text == "torsional, torsion_support load-ground"
    m = symbolic_model(t)
    k = m.symbol("load-ground", "stiffness")
    assert str(k) == "k_s[load-ground]" and m.values[k] == K_SUPPORT
    num = m.numeric()
    np.testing.assert_allclose(num["K"], t.assemble().K, rtol=1e-14)
    np.testing.assert_allclose(num["C"], t.assemble().C, rtol=1e-14)
    assert "k_{s,\\mathrm{load-ground}}" in to_latex(m, "K")


def test_train_file_round_trip(tmp_path):
    t = supported()
    text = gt.dumps(t)
    assert "[[torsion_supports]]" in text and 'body = "load"' in text
    back = gt.loads(text)
    assert list(back.graph.edges(keys=True, data=True)) == list(t.graph.edges(keys=True, data=True))
    np.testing.assert_array_equal(back.modes().omega2, t.modes().omega2)


def test_study_varies_the_new_field():
    base = supported()
    cases = {
        "soft": {("load-ground", "stiffness"): 1.0},
        "stiff": {("load-ground", "stiffness"): 9.0},
    }
    result = gt.Study(base, cases).run((10, 20000, 200))
    for name, changes in cases.items():
        t = base.copy()
        t.set("load-ground", "stiffness", changes[("load-ground", "stiffness")])
        single = gt.frf(t, (10, 20000, 200))
        assert kind_scaled_error(result.case(name), single) <= 1e-12
        i = result.names.index(name)
        np.testing.assert_allclose(
            result.frequencies_hz[i], t.modes().frequencies_hz, rtol=1e-12, atol=1e-9
        )


def test_a_redefined_kind_never_uses_stale_code():
    """Replacing a kind's energy (a stiffer shaft law) gives the new matrices at once,
    in this process and through the disk cache."""
    from geartrain.components import KINDS, register
    from geartrain.components.shaft import SHAFT

    t = gt.models.model_a()
    before = t.assemble().K

    def doubled(s):
        T, V, R, W = SHAFT.energies(s)
        return T, 2 * V, R, W

    import dataclasses

    try:
        register(dataclasses.replace(SHAFT, energies=doubled), replace=True)
        after = t.assemble().K
    finally:
        register(SHAFT, replace=True)
    assert KINDS["shaft"] is SHAFT
    i = t.dofs.index("driver.theta")
    assert after[i, i] == pytest.approx(2 * before[i, i], rel=1e-15)
    np.testing.assert_array_equal(t.assemble().K, before)


def test_cached_code_loads_without_sympy(tmp_path):
    import os
    import subprocess
    import sys

    env = dict(os.environ, GEARTRAIN_CACHE_DIR=str(tmp_path))
    probe = (
        "import sys, geartrain as gt; m = gt.models.model_c().modes(); "
        "gt.frf(gt.models.model_c(), (10, 20000, 2000)); "
        "print('sympy' in sys.modules, 'numba' in sys.modules, round(m.frequencies_hz[-1], 6))"
    )
    first, second = (
        subprocess.run(
            [sys.executable, "-c", probe], env=env, capture_output=True, text=True, check=True
        ).stdout.split()
        for _ in range(2)
    )
    assert first[0] == "True" and second[:2] == ["False", "False"]  # derived once, then loaded
    assert first[2] == second[2]
