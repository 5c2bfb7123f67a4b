"""Property-based tests over random trains (hypothesis): physical laws that hold for
every train, checked on at least 200 random trains each."""

import math

import networkx as nx
import numpy as np
import pytest
from compare import kind_scaled_error
from hypothesis import given, settings
from hypothesis import strategies as st
from reference import renamed
from strategies import trains

import geartrain as gt
from geartrain.numeric.assembly import assemble

pytestmark = pytest.mark.filterwarnings("ignore::geartrain.errors.GearTrainWarning")
PROPERTY = settings(max_examples=200, deadline=None)


def _eig_close(a, b, rtol=1e-9):
    """Eigenvalues agree to rtol, or to the solver's absolute bound (~1e-13 max)."""
    np.testing.assert_allclose(a, b, rtol=rtol, atol=1e-13 * max(np.max(b), 1.0))


@PROPERTY
@given(trains())
def test_matrices_symmetric_and_definite(t):
    s = assemble(t)
    np.testing.assert_array_equal(s.M, s.M.T)
    np.testing.assert_allclose(s.K, s.K.T, rtol=0, atol=1e-12 * np.abs(s.K).max())
    assert np.linalg.eigvalsh(s.M).min() > 0
    lam = np.linalg.eigvalsh(s.K)
    assert lam.min() >= -1e-12 * lam.max()


def _free_rotation_groups(t):
    """Groups of bodies turning together (joined by meshes and shafts) that no shaft
    ties to ground: each is one rigid-body rotation (bearings hold translations only)."""
    g = nx.Graph()
    g.add_nodes_from(t.bodies)
    torsional = t.elements("mesh") + t.elements("shaft")
    g.add_edges_from(e.ends for e in torsional if gt.GROUND not in e.ends)
    grounded = {e.ends[0] for e in t.elements("shaft") if e.ends[1] == gt.GROUND}
    return sum(1 for c in nx.connected_components(g) if not (c & grounded))


@PROPERTY
@given(trains())
def test_rigid_body_modes_count_free_rotation_groups(t):
    assert t.modes().n_rigid == _free_rotation_groups(t)


@PROPERTY
@given(trains(), st.randoms(use_true_random=False))
def test_frequencies_invariant_under_renaming_and_reordering(t, rnd):
    order = t.bodies[:]
    rnd.shuffle(order)
    name = {n: f"n{k}_{rnd.randint(0, 10**6)}" for k, n in enumerate(order)}
    edges = list(t.iter_meshes()) + list(t.iter_shafts())
    rnd.shuffle(edges)
    new = renamed(t, name, order, edges)
    _eig_close(new.modes().omega2, t.modes().omega2)


@PROPERTY
@given(trains(isotropic=True), st.floats(-180, 180))
def test_frequencies_invariant_under_a_common_rotation(t, alpha):
    f0 = t.modes().omega2
    for m in t.meshes:
        t.set(m, "angle", t.edge(m)[2]["angle"] + alpha)
    _eig_close(t.modes().omega2, f0)


@PROPERTY
@given(trains(), st.floats(-3, 3).map(lambda e: 10.0**e))
def test_scaling_every_stiffness_scales_omega_squared(t, s):
    w0 = t.modes().omega2
    for g in t.gears:
        b = t.support(g)
        if isinstance(b, dict):
            t.set(g, "bearing.kx", b["kx"] * s)
            t.set(g, "bearing.ky", b["ky"] * s)
    for name in t.meshes + t.shafts:  # writes go through the train's methods
        t.set(name, "stiffness", t.element(name).attrs["stiffness"] * s)
    _eig_close(t.modes().omega2, s * w0)


GRID = np.geomspace(10, 20000, 40)


@PROPERTY
@given(trains(), st.floats(0.001, 0.2))
def test_modal_frf_equals_direct_frf(t, zeta):
    a = gt.HarmonicAnalysis(t, damping=zeta)
    exc = gt.Excitation(torque={t.bodies[0]: 1.0})
    modal, direct = (a.response(GRID, exc, method=m) for m in ("modal", "direct"))
    # 1e-6, not the 1e-8 of the fixed random trains: hypothesis hunts down
    # near-degenerate pairs and meshes a hundredth of a degree off an axis, whose weak
    # y coupling is 1e-5 of the x response; there the differences are ~1e-13 of the
    # peak (rounding). A wrong mode, load or recovery row shows as O(1).
    assert kind_scaled_error(modal, direct) < 1e-6


@PROPERTY
@given(trains())
def test_reciprocity_between_two_bodies(t):
    a_node, b_node = t.bodies[0], t.bodies[-1]
    an = gt.HarmonicAnalysis(t, damping=0.02, outputs=["displacement"])
    only = lambda n: gt.Excitation(ste=False, friction=False, torque={n: 1.0})  # noqa: E731
    hab = an.response(GRID, only(b_node)).displacement(f"{a_node}.theta")
    hba = an.response(GRID, only(a_node)).displacement(f"{b_node}.theta")
    np.testing.assert_allclose(hab, hba, rtol=1e-8, atol=1e-12 * np.abs(hab).max())
    assert math.isfinite(float(np.abs(hab).max()))
