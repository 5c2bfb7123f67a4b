"""Global matrices: physical laws and an independent reference assembly."""

import numpy as np
import pytest
from reference import reference_mk, renamed

import geartrain as gt
from geartrain.numeric.assembly import assemble
from geartrain.numeric.channels import build_channels
from geartrain.thesis.models import model_a, model_b, model_c


def branch_train():
    """One pinion driving two gears on different LOAs, plus a compound idler: none of A, B, C."""
    t = gt.GearTrain("branch")
    t.add_inertia("motor", inertia=2e-3)
    t.add_gear("p", mass=0.8, inertia=1e-3, base_radius=0.03, bearing={"kx": 3e8, "ky": 2e8})
    t.add_gear("g1", mass=2.1, inertia=7e-3, base_radius=0.06, bearing=(4e8, 5e8))
    t.add_gear("g2", mass=1.7, inertia=5e-3, base_radius=0.05, bearing=(2.5e8, 2.2e8))
    t.add_gear("q", mass=0.9, inertia=1.2e-3, base_radius=0.025, bearing=(3.1e8, 2.9e8))
    t.add_gear("h", mass=1.1, inertia=2e-3, base_radius=0.035, bearing="rigid")
    t.add_inertia("load1", inertia=4e-3)
    t.add_inertia("load2", inertia=6e-3)
    t.add_mesh("p", "g1", stiffness=4e8, angle=20.0)
    t.add_mesh("p", "g2", stiffness=3.5e8, angle=-145.0)
    t.add_shaft("g2", "q", stiffness=900.0)
    t.add_mesh("q", "h", stiffness=3e8, angle=77.0)
    t.add_shaft("motor", "p", stiffness=500.0)
    t.add_shaft("g1", "load1", stiffness=700.0)
    t.add_shaft("h", "load2", stiffness=650.0)
    t.add_shaft("load2", stiffness=40.0)  # clamped to ground
    return t


TRAINS = {"A": model_a, "B": model_b, "C": model_c, "branch": branch_train}


@pytest.mark.parametrize("name", TRAINS)
def test_matches_independent_reference(name):
    t = TRAINS[name]()
    s = assemble(t)
    M, K = reference_mk(t)
    np.testing.assert_allclose(s.M, M, rtol=1e-13, atol=0)
    np.testing.assert_allclose(s.K, K, rtol=1e-12, atol=1e-12 * np.abs(K).max())


@pytest.mark.parametrize("name", TRAINS)
def test_symmetric_positive(name):
    s = assemble(TRAINS[name]())
    np.testing.assert_array_equal(s.M, s.M.T)
    np.testing.assert_allclose(s.K, s.K.T, rtol=0, atol=1e-9 * np.abs(s.K).max())
    assert np.linalg.eigvalsh(s.M).min() > 0
    lam = np.linalg.eigvalsh(s.K)
    assert lam.min() > -1e-12 * lam.max()


def test_branch_rigid_body_count():
    # ground shaft on load2 ties the only rotation group to ground
    assert branch_train().modes().n_rigid == 0


def test_mass_normalised_shapes():
    m = model_c().modes()
    np.testing.assert_allclose(m.shapes.T @ m.M @ m.shapes, np.eye(14), atol=1e-12)
    np.testing.assert_allclose(
        m.shapes.T @ m.K @ m.shapes, np.diag(m.omega2), atol=1e-6 * m.omega2.max()
    )
    np.testing.assert_allclose(m.participation.sum(axis=0), 1.0, atol=1e-12)


@pytest.mark.parametrize("name", TRAINS)
def test_renaming_and_reordering_leave_frequencies_unchanged(name):
    t = TRAINS[name]()
    rng = np.random.default_rng(7)
    order = list(rng.permutation(t.bodies))
    mapping = {n: f"node_{i}_{n[::-1]}" for i, n in enumerate(t.bodies)}
    f0 = t.modes().frequencies_hz
    f1 = renamed(t, mapping, order).modes().frequencies_hz
    np.testing.assert_allclose(f1, f0, rtol=1e-10, atol=1e-6)


def test_dof_names():
    assert model_a().dofs == [
        "driver.theta",
        "p1.x",
        "p1.y",
        "p1.theta",
        "g1.x",
        "g1.y",
        "g1.theta",
        "load.theta",
    ]
    assert len(model_b().dofs) == 11 and len(model_c().dofs) == 14


def test_mesh_load_vector_is_derived_from_the_energy():
    """STE load k eps d(delta)/dq (spec Sec. 3) against the reference gradient."""
    t = branch_train()
    s = assemble(t)
    ch = build_channels(s.groups, s.dofs)
    cols = [ch.input_index("mesh", m, "ste") for m in t.meshes]
    B = ch.G[:, cols]
    idx = {d: i for i, d in enumerate(s.dofs)}
    for j, (a, b, d) in enumerate(t.iter_meshes()):
        psi = np.radians(d["angle"])
        grad = np.zeros(s.n_dof)
        for node, sgn in ((a, 1), (b, -1)):
            if f"{node}.x" in idx:
                grad[idx[f"{node}.x"]] += sgn * np.cos(psi)
                grad[idx[f"{node}.y"]] += sgn * np.sin(psi)
        grad[idx[f"{a}.theta"]] += t.graph.nodes[a]["base_radius"]
        grad[idx[f"{b}.theta"]] += t.graph.nodes[b]["base_radius"]
        np.testing.assert_allclose(B[:, j], d["stiffness"] * grad, rtol=1e-13, atol=1e-6)


def test_small_block_search_agrees_with_the_sparse_graph(monkeypatch):
    """Up to SMALL_BLOCKS DOFs the coupled blocks are grown row by row; above, found by
    scipy's connected components. Both give the same partition."""
    from randomtrains import random_train

    from geartrain.analysis import modes

    for t in [model_a(), model_b(), model_c(), branch_train()] + [
        random_train(s) for s in range(20)
    ]:
        s = assemble(t)
        small = modes.coupled_blocks(s.M, s.K)
        monkeypatch.setattr(modes, "SMALL_BLOCKS", 0)
        sparse = modes.coupled_blocks(s.M, s.K)
        monkeypatch.setattr(modes, "SMALL_BLOCKS", 64)
        assert sorted(map(tuple, small)) == sorted(map(tuple, sparse))
        assert sorted(np.concatenate(small)) == list(range(len(t.dofs)))
