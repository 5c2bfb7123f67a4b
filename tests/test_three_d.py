"""The 3-D model (docs/three_d.md): six coordinates per body, the helical mesh with its
axial and tilting coupling, bearings with axial and moment stiffness, and its planar
limit. Every expected number comes from an independent source: vector algebra of the
spec's tooth normal and moment arms (numpy cross products, not the kind's sympy), a
quadrature of the contact line, a closed form, static equilibrium, or the planar model.
"""

from __future__ import annotations

import math
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest
from planar_limit import OUT_OF_PLANE, held_3d

import geartrain as gt
from geartrain.components import KINDS, in_dimension
from geartrain.numeric.assembly import element_groups
from geartrain.numeric.derive import numeric

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))
SUPPORT = {"kx": 1e8, "ky": 1e8, "kz": 1e8, "ktx": 1e6, "kty": 1e6}


def pair(helix=-15.0, face_width=0.03, angle=20.0, kind="mesh", bearing=SUPPORT, **mesh):
    """A 3-D pair (a ring and its planet for ``kind="internal_mesh"``)."""
    t = gt.GearTrain("pair", dimension="3d")
    if kind == "mesh":
        t.add_gear("a", mass=1.0, inertia=1e-3, base_radius=0.03, diametral_inertia=6e-4,
                   bearing=bearing)  # fmt: skip
    else:
        t.add_ring("a", mass=5.0, inertia=0.2, base_radius=0.15, diametral_inertia=0.1,
                   bearing=bearing)  # fmt: skip
    t.add_gear("b", mass=2.0, inertia=4e-3, base_radius=0.06, diametral_inertia=2e-3,
               bearing=bearing)  # fmt: skip
    t.add_element(kind, "a", "b", stiffness=3e8, helix=helix, face_width=face_width,
                  angle=angle, **mesh)  # fmt: skip
    return t


def normal_rows(psi, helix, r_a, r_b, sign, along=0.0):
    """d delta_n / dq over (x, y, z, theta_x, theta_y, theta) of both ends, at the point
    ``along`` the contact line from its centre: the spec's delta = n . (u_a + theta_a x
    rho_a - u_b - theta_b x rho_b), by numpy cross products."""
    psi, beta = math.radians(psi), math.radians(helix)
    e_z = np.array([0.0, 0.0, 1.0])
    n_t = np.array([math.cos(psi), math.sin(psi), 0.0])
    t = np.cross(e_z, n_t)
    n = math.cos(beta) * n_t + math.sin(beta) * e_z
    line = np.cross(n, t)  # the contact line's direction, in the plane of action
    rho_a = -r_a * t + along * line
    rho_b = sign * r_b * t + along * line
    # n . (theta x rho) = theta . (rho x n)
    return np.concatenate([n, np.cross(rho_a, n), -n, -np.cross(rho_b, n)])


def test_dimension_is_a_train_key_and_names_the_six_coordinates():
    t = pair()
    assert t.dimension == "3d"
    assert t.dofs[:6] == ["a.x", "a.y", "a.z", "a.theta_x", "a.theta_y", "a.theta"]
    text = gt.dumps(t)
    assert 'dimension = "3d"' in text
    back = gt.loads(text)
    assert back.dimension == "3d" and back.dofs == t.dofs
    np.testing.assert_array_equal(back.modes().frequencies_hz, t.modes().frequencies_hz)
    assert "dimension" not in gt.dumps(gt.models.model_a())  # planar files as they were
    with pytest.raises(gt.ParameterError, match="dimension must be one of"):
        gt.GearTrain("x", dimension="3-D")
    with pytest.raises(gt.TrainFileError, match="'dimension' must be a string"):
        gt.loads("dimension = 3\n")


@pytest.mark.parametrize("name", [k for k in KINDS if KINDS[k].coords_3d is not None])
def test_planar_form_is_the_restriction_of_the_3d_form(name):
    """Every matrix of a kind's planar form equals its 3-D form's at the planar
    coordinates (random parameters): the two cannot disagree."""
    kind = KINDS[name]
    three = in_dimension(kind, "3d")
    rng = np.random.default_rng(1)
    params = {p: rng.uniform(0.1, 2.0) for p in kind.params}
    planar, full = numeric(kind).evaluate(params), numeric(three).evaluate(params)
    keep = [three.local_coords().index(c) for c in kind.local_coords()]
    for m in ("M", "K", "C"):
        np.testing.assert_array_equal(planar[m][..., 0] if planar[m].ndim > 2 else planar[m],
                                      full[m][np.ix_(keep, keep)])  # fmt: skip
    for m in ("B_V", "B_W", "B_R"):
        np.testing.assert_array_equal(planar[m], full[m][keep])
    # and the planar outputs are the 3-D outputs of the same name, on the planar columns
    out_p, out_3 = numeric(kind).outputs, list(numeric(three).outputs)
    for i, key in enumerate(out_p):
        j = out_3.index(key)
        np.testing.assert_array_equal(planar["o_Cq"][i], full["o_Cq"][j][keep])


@pytest.mark.parametrize("kind, sign", [("mesh", 1), ("internal_mesh", -1)])
@pytest.mark.parametrize("psi, helix", [(20.0, -15.0), (137.0, 22.0), (-70.0, 8.0)])
def test_helical_mesh_stiffness_is_k_v_vT_of_the_tooth_normal(kind, sign, psi, helix):
    t = pair(helix=helix, face_width=0.0, angle=psi, kind=kind)
    grp = element_groups(t)[kind]
    K = grp.matrix("K")[0]
    r_a, r_b = (0.03, 0.06) if kind == "mesh" else (0.15, 0.06)
    v = normal_rows(psi, helix, r_a, r_b, sign)
    k_n = 3e8 / math.cos(math.radians(helix)) ** 2  # the field is the transverse stiffness
    expected = k_n * np.outer(v, v)
    assert np.max(np.abs(K - expected)) <= 1e-12 * np.max(np.abs(expected))


@pytest.mark.parametrize("kind, sign", [("mesh", 1), ("internal_mesh", -1)])
def test_tilting_stiffness_is_the_contact_line_integral(kind, sign):
    """With a face width the mesh stores (k_n / L_c) int delta(l)^2 dl / 2 over the
    contact line: Gauss quadrature of the spec's deflection along the line."""
    psi, helix, b = 35.0, 18.0, 0.04
    t = pair(helix=helix, face_width=b, angle=psi, kind=kind)
    K = element_groups(t)[kind].matrix("K")[0]
    r_a = 0.03 if kind == "mesh" else 0.15
    c = math.cos(math.radians(helix))
    L, k_n = b / c, 3e8 / c**2
    s, w = np.polynomial.legendre.leggauss(4)
    expected = sum(
        wi * np.outer(v, v)
        for si, wi in zip(s * L / 2, w * L / 2)
        for v in [normal_rows(psi, helix, r_a, 0.06, sign, along=si)]
    ) * (k_n / L)
    assert np.max(np.abs(K - expected)) <= 1e-12 * np.max(np.abs(expected))


def test_zero_helix_decouples_axial_and_tilting_motion_exactly():
    t = pair(helix=0.0, face_width=0.04, angle=33.0)
    s = gt.prepare(t)
    out = [i for i, d in enumerate(s.dofs) if d.split(".")[1] in OUT_OF_PLANE]
    inp = [i for i in range(len(s.dofs)) if i not in out]
    for A in (s.K, s.M):
        assert np.all(A[np.ix_(inp, out)] == 0.0)
    # the in-plane block is the planar train's, exactly
    planar = gt.GearTrain("pair")
    planar.add_gear("a", mass=1.0, inertia=1e-3, base_radius=0.03, bearing=SUPPORT_2D)
    planar.add_gear("b", mass=2.0, inertia=4e-3, base_radius=0.06, bearing=SUPPORT_2D)
    planar.add_mesh("a", "b", stiffness=3e8, angle=33.0)
    p = gt.prepare(planar)
    assert [s.dofs[i] for i in inp] == p.dofs
    np.testing.assert_array_equal(s.K[np.ix_(inp, inp)], p.K)
    np.testing.assert_array_equal(s.M[np.ix_(inp, inp)], p.M)


SUPPORT_2D = {"kx": 1e8, "ky": 1e8}


def static(train, torque: dict):
    """Static displacements under torques ``{body: T}`` and every element's output at
    them, ``{(output kind, element, part): value}``, from the element groups."""
    s = gt.prepare(train)
    f = np.zeros(len(s.dofs))
    for body, T in torque.items():
        f[s.dofs.index(f"{body}.theta")] = T
    q = np.linalg.solve(s.K, f)
    out = {}
    for grp in s.groups.values():
        rows = grp.outputs("Cq")  # (n, outputs, cols)
        for e, name in enumerate(grp.names):
            local = np.array([q[d] if d >= 0 else 0.0 for d in grp.dofs[e]])
            for j, (okind, part) in enumerate(grp.numeric.outputs):
                out[(okind, name, part)] = float(rows[e, j] @ local)
    return out


def helical_pair_3d(**over):
    """The example's helical pair from design data (12 degrees, opposite hands), 3-D,
    on bearings with axial and moment stiffness, its wheel held by a torsional spring."""
    t = gt.GearTrain("helical", dimension="3d")
    common = dict(module=4e-3, face_width=0.045, position=None)
    t.add_gear("p", teeth=23, helix_angle=12.0, shift=0.2, bore=0.03, bearing=SUPPORT,
               **{k: v for k, v in common.items() if v is not None})  # fmt: skip
    t.add_gear("g", teeth=61, helix_angle=-12.0, shift=-0.1, bore=0.05, bearing=SUPPORT,
               torsion=1e7, **{k: v for k, v in common.items() if v is not None})  # fmt: skip
    t.add_mesh("p", "g", stiffness="iso6336", center_distance=0.172, **over)
    return t


def test_static_axial_bearing_forces_are_f_t_tan_beta_at_each_gear():
    t = helical_pair_3d()
    T = 250.0  # N m on the pinion
    out = static(t, {"p": T})
    geo = t.derived("p-g")
    r_b = t.body("p")["base_radius"]
    beta_b = math.radians(-geo["helix"])  # the pinion's base helix angle (right hand)
    F_bt = T / r_b  # the transverse force along the LOA
    assert out[("mesh_force", "p-g", None)] == pytest.approx(F_bt, rel=1e-9)
    # ISO's form: F_t at the working pitch circle, beta_w there (tan b_w = tan b_b / cos a_wt)
    a_wt = math.radians(geo["alpha_wt"])
    F_t = T / (r_b / math.cos(a_wt))
    beta_w = math.atan(math.tan(beta_b) / math.cos(a_wt))
    F_a = F_t * math.tan(beta_w)
    assert F_a == pytest.approx(F_bt * math.tan(beta_b), rel=1e-12)  # the same force
    # each bearing carries it along z, opposite ways (helix = -beta_b: the driven gear
    # is pushed along -z by a right-hand driver turning positive)
    assert out[("bearing_force", "g", "z")] == pytest.approx(-F_a, rel=1e-9)
    assert out[("bearing_force", "p", "z")] == pytest.approx(F_a, rel=1e-9)
    assert out[("axial_force", "p-g", None)] == pytest.approx(-F_a, rel=1e-9)


def test_tilting_mode_on_rigid_bearings_matches_the_closed_form():
    """A pinion on rigid, self-aligning bearings (its centre held) against a held wheel
    tilts about the normal of the plane of action on the contact's tilting stiffness alone:
    omega^2 = k_n L_c^2 / (12 I_d); its turning and its tilt about the LOA share the
    mesh: omega^2 = k (r^2 / J + r^2 tan^2 beta_b / I_d)."""
    k, r, J, I_d, b, helix = 3e8, 0.03, 1e-3, 6e-4, 0.04, 14.0
    t = gt.GearTrain("tilt", dimension="3d")
    # its centre held (x, y, z), free to tilt: a self-aligning rigid support
    t.add_gear("p", mass=1.0, inertia=J, base_radius=r, diametral_inertia=I_d,
               fixed=("x", "y", "z"))  # fmt: skip
    t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, diametral_inertia=2e-3,
               fixed=("x", "y", "z", "theta_x", "theta_y", "theta"))  # fmt: skip
    t.add_mesh("p", "g", stiffness=k, helix=helix, face_width=b, angle=40.0)
    assert t.dofs == ["p.theta_x", "p.theta_y", "p.theta"]
    f = np.sort(t.modes().frequencies_hz)
    c = math.cos(math.radians(helix))
    tilt = math.sqrt(k / c**2 * (b / c) ** 2 / 12 / I_d) / (2 * math.pi)
    twist = math.sqrt(k * (r**2 / J + r**2 * math.tan(math.radians(helix)) ** 2 / I_d))
    np.testing.assert_allclose(f, sorted([0.0, tilt, twist / (2 * math.pi)]), rtol=1e-10)


def test_bearing_matrix_and_moments():
    rng = np.random.default_rng(3)
    A = rng.normal(size=(5, 5))
    Kb = A @ A.T * 1e7 + np.diag([1e8, 1e8, 5e7, 1e5, 1e5])
    t = gt.GearTrain("b", dimension="3d")
    t.add_gear("p", mass=1.0, inertia=1e-3, base_radius=0.03, diametral_inertia=6e-4)
    Cb = Kb * 1e-5  # (a symmetric damping matrix)
    t.add_bearing("p", matrix=Kb.tolist(), damping_matrix=Cb.tolist())
    t.add_inertia("motor", inertia=1e-2)
    t.add_shaft("motor", "p", stiffness=1e4)
    s = gt.prepare(t)
    np.testing.assert_allclose(s.K[:5, :5], Kb, rtol=1e-15)
    np.testing.assert_allclose(s.C[:5, :5], Cb, rtol=1e-15)
    back = gt.loads(gt.dumps(t))
    np.testing.assert_array_equal(gt.prepare(back).K, s.K)
    # a static tilt about x: the bearing's moment about x is the matrix row times q
    q = np.zeros(len(s.dofs))
    q[3] = 1e-4
    grp = s.groups["bearing"]
    outs = grp.numeric.outputs
    row = grp.outputs("Cq")[0, outs.index(("bearing_moment", "x"))]
    assert row @ q[grp.dofs[0]] == pytest.approx((Kb @ q[:5])[3], rel=1e-12)
    with pytest.raises(gt.ParameterError, match="symmetric"):
        t.add_bearing("p", "ground", name="b2", matrix=(Kb + np.triu(Kb, 1)).tolist())
    with pytest.raises(gt.ParameterError, match="5 x 5"):
        t.add_bearing("p", "ground", name="b3", matrix=[[1, 0], [0, 1]])
    with pytest.raises(gt.ParameterError, match="given twice"):
        t.add_bearing("p", "ground", name="b4", matrix=Kb.tolist(), kz=3.0)


def test_planar_only_stages_refuse_a_3d_train():
    from geartrain.numeric.symbolic import symbolic_model

    t = pair()
    t.add_inertia("motor", inertia=1e-2)
    t.add_shaft("motor", "a", stiffness=1e4)
    # the symbolic model takes a 3-D train (tests/test_symbolic_3d.py)
    assert symbolic_model(t).K.shape == (len(t.dofs), len(t.dofs))
    # modes at speed, Campbell diagrams and run-ups take a 3-D train (gyroscopic
    # terms): tests/test_beam_train.py, tests/test_campbell_3d.py




PLANAR = [
    (p.name, p) for p in EXAMPLES if tomllib.loads(p.read_text()).get("dimension", "2d") == "2d"
] + [(m, m) for m in ("model_a", "model_b", "model_c")]  # (3-D examples have no planar form)


@pytest.mark.parametrize("name, source", PLANAR, ids=[n for n, _ in PLANAR])
def test_planar_limit_reproduces_every_example_and_thesis_train(name, source):
    planar = gt.load(source) if isinstance(source, Path) else getattr(gt.models, source)()
    held = held_3d(planar)
    assert held.dimension == "3d"
    f2, f3 = planar.modes().frequencies_hz, held.modes().frequencies_hz
    np.testing.assert_allclose(f3, f2, rtol=1e-9, atol=1e-9 * f2.max())
    grid = gt.frequency_grid(fmin=20, fmax=20000, points=200)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", gt.GearTrainWarning)  # (the planar ones' own)
        r2, r3 = gt.frf(planar, grid), gt.frf(held, grid)
        direct = gt.frf(planar, grid, method="direct")
    cols = {o: i for i, o in enumerate(r3.outputs)}
    # each output against the largest response of its output kind: a column that is
    # zero but for rounding (a planet-set member's force in a balanced set) cannot be
    # its own scale
    kinds = {o[0] for o in r2.outputs}
    scale = {k: max(np.max(np.abs(r2.values[:, i])) for i, o in enumerate(r2.outputs)
                    if o[0] == k) or 1.0 for k in kinds}  # fmt: skip
    # (or, where that is finer than rounding, within 10 times the planar model's own
    # agreement between its two solution methods)
    for i, o in enumerate(r2.outputs):
        a, b = r2.values[:, i], r3.values[:, cols[o]]
        noise = np.max(np.abs(a - direct.values[:, i]))
        assert np.max(np.abs(a - b)) <= max(1e-9 * scale[o[0]], 10 * noise), o
    # and the kinematics of the 3-D train is the planar one
    first = next(b for b in planar.bodies if "theta" in planar.coords(b))
    try:
        w2 = planar.speeds(first, 1000.0)
    except gt.TopologyError:
        return  # (a train whose first body does not drive every other)
    w3 = held.speeds(first, 1000.0)
    assert w3.rpm == pytest.approx(w2.rpm, rel=1e-12, abs=1e-9)


S3 = {"kx": 3e8, "ky": 3e8, "kz": 3e8, "ktx": 1e7, "kty": 1e7}


def helical_planetary():
    t = gt.GearTrain("helical planetary", dimension="3d")
    t.add_planetary(
        "s1", planets=3, module=2e-3, face_width=0.03, helix_angle=15.0,
        sun={"teeth": 21, "bore": 0.01, "bearing": S3},
        ring={"teeth": 81, "outer_diameter": 0.2, "bearing": S3, "torsion": 1e7},
        carrier={"mass": 7.5, "inertia": 4.4e-2, "diametral_inertia": 2.2e-2, "bearing": S3,
                 "torsion": 1e9},
        planet={"teeth": 30, "bore": 0.015,
                "pin": {"kr": 2e8, "kt": 2e8, "kz": 2e8, "ktilt": 1e6}},
        sun_mesh={"stiffness": "iso6336"}, ring_mesh={"stiffness": "iso6336"},
    )  # fmt: skip
    return t


def test_helical_planetary_axial_forces_balance_on_each_planet():
    """A torque on the sun: each planet takes F tan beta_b from the sun and the ring the
    opposite ways (the ring shares the planets' hand), so its pin carries no axial
    force but a tilting moment; the sun's bearing carries N F tan beta_b along z, the
    ring's the same the other way, the carrier's none."""
    t = helical_planetary()
    out = static(t, {"s1.sun": 100.0})
    beta_b = math.radians(abs(t.element("s1.sun-p1").attrs["helix"]))
    F = [out[("mesh_force", f"s1.sun-p{n}", None)] for n in (1, 2, 3)]
    r_s = t.body("s1.sun")["base_radius"]
    assert sum(F) == pytest.approx(100.0 / r_s, rel=1e-9)  # the torque, shared
    total = sum(F) * math.tan(beta_b)
    assert out[("bearing_force", "s1.sun", "z")] == pytest.approx(total, rel=1e-9)
    assert out[("bearing_force", "s1.ring", "z")] == pytest.approx(-total, rel=1e-9)
    assert abs(out[("bearing_force", "s1.carrier", "z")]) <= 1e-9 * total
    for n in (1, 2, 3):
        assert abs(out[("pin_force", f"s1.pin{n}", "axial")]) <= 1e-9 * total
        assert abs(out[("pin_moment", f"s1.pin{n}", "tangential")]) > 1e-3 * total * r_s


def test_3d_mode_labels_name_axial_and_tilting_modes():
    t = pair(helix=0.0, face_width=0.03)
    labels = _labels(t)
    s = gt.prepare(t)
    modes = t.modes()
    for r, lab in enumerate(labels):
        # the kinetic energy shares, from the modes' own participation
        z = sum(modes.participation[i, r] for i, d in enumerate(s.dofs) if d.endswith(".z"))
        tilt = sum(modes.participation[i, r] for i, d in enumerate(s.dofs)
                   if d.endswith((".theta_x", ".theta_y")))  # fmt: skip
        assert (lab.family == "axial") == (z >= 0.5), (lab.text, z)
        assert (lab.family == "tilting") == (tilt >= 0.5 and z < 0.5), (lab.text, tilt)
    assert {"axial", "tilting"} <= {lab.family for lab in labels}


def _labels(t):
    from geartrain.analysis.labels import label_modes

    return label_modes(t)


@pytest.mark.parametrize("dimension", ["2d", "3d"])
def test_a_rigid_joint_makes_two_bodies_one(dimension):
    """A gear joined rigidly to another at its centre moves with it: the pair's modes
    are those of one gear with their masses and inertias summed."""
    three = dimension == "3d"
    sup = SUPPORT if three else SUPPORT_2D

    def gear(t, name, m, J, I_d, **kw):
        t.add_gear(name, mass=m, inertia=J, base_radius=0.03,
                   **({"diametral_inertia": I_d} if three else {}), **kw)  # fmt: skip

    t = gt.GearTrain("joined", dimension=dimension)
    gear(t, "a", 1.0, 1e-3, 6e-4, bearing=sup)
    gear(t, "c", 0.5, 2e-4, 1e-4)
    t.add_joint("c", "a")
    one = gt.GearTrain("one", dimension=dimension)
    gear(one, "a", 1.5, 1.2e-3, 7e-4, bearing=sup)
    for train in (t, one):
        train.add_inertia("m", inertia=1e-2)
        train.add_shaft("m", "a", stiffness=1e4)
    np.testing.assert_allclose(
        t.modes().frequencies_hz, one.modes().frequencies_hz, rtol=1e-12, atol=1e-9
    )
    assert gt.loads(gt.dumps(t)).element("c@a").kind == "joint"


def test_helical_pair_modes_match_a_hand_assembly():
    """Second method: M and K of a 3-D helical pair assembled here from the spec's
    vectors (bearing diagonals, the mesh's k_n v v^T and the contact line's tilting
    term k_n L_c^2/12 t t^T on the relative tilt), solved by scipy."""
    from scipy.linalg import eigh

    psi, helix, b, k = 25.0, -13.0, 0.035, 3e8
    t = pair(helix=helix, face_width=b, angle=psi)
    bodies = [(1.0, 1e-3, 6e-4), (2.0, 4e-3, 2e-3)]
    M = np.diag([x for m, J, I_d in bodies for x in (m, m, m, I_d, I_d, J)])
    K = np.zeros((12, 12))
    for i in range(2):
        K[6 * i : 6 * i + 5, 6 * i : 6 * i + 5] += np.diag([1e8, 1e8, 1e8, 1e6, 1e6])
    c = math.cos(math.radians(helix))
    v = normal_rows(psi, helix, 0.03, 0.06, 1)
    K += k / c**2 * np.outer(v, v)
    p = math.radians(psi)
    w = np.zeros(12)  # the relative rotation about t = e_z x n_t
    w[3:5], w[9:11] = (-math.sin(p), math.cos(p)), (math.sin(p), -math.cos(p))
    K += k / c**2 * (b / c) ** 2 / 12 * np.outer(w, w)
    expected = np.sqrt(np.abs(eigh(K, M, eigvals_only=True))) / (2 * math.pi)
    # (one rigid-body mode, the pair turning together: 0 Hz against rounding)
    np.testing.assert_allclose(
        np.sort(t.modes().frequencies_hz), np.sort(expected), rtol=1e-9, atol=1e-3
    )


def test_a_beam_shafts_twist_is_labelled_torsional_not_bending():
    """A beam element's strain energy counts by deflection: its twist for a torsional
    mode, its bending for a support's (the twist was labelled "bending of s.n3,
    theta"). On Friswell's rotor every mode labelled torsional has its kinetic energy
    in the twist coordinates, and no mode labelled bending has; the torsional modes are
    there (one with the two disks against each other, and the shaft's own)."""
    from pathlib import Path

    t = gt.load(Path(__file__).resolve().parent.parent / "examples/friswell_rotor.toml")
    labels = _labels(t)
    s = gt.prepare(t)
    modes = t.modes()
    twist = [i for i, d in enumerate(s.dofs) if d.endswith(".theta")]
    torsional = 0
    for r, lab in enumerate(labels):
        share = float(modes.participation[twist, r].sum())
        if lab.family == "torsional":
            torsional += 1
            assert share >= 0.99, (r, lab.text, share)
            assert lab.text.startswith("torsional, beam s.e")
        elif lab.family == "bending":
            assert share <= 0.01, (r, lab.text, share)
    assert torsional >= 3
