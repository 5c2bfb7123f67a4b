"""Rigid connections and massless bodies (geartrain.numeric.constraints), against the
limit of stiff elements, hand-reduced closed forms and a second solution path."""

import numpy as np
import pytest

import geartrain as gt
from geartrain.numeric.assembly import assemble
from geartrain.numeric.symbolic import symbolic_model

F = (10.0, 3000.0, 300)


def disk(J, r):
    """The mass of a solid disk of inertia J and radius r (plausible, and unused by the
    torsional results below)."""
    return 2 * J / r**2


TORQUE = gt.Excitation(ste=0.0, friction=False, torque={"motor": 1.0})


def pair(k, *, clamp=False):
    """Motor - shaft - pinion = mesh k = gear - shaft - load, gears on bearings."""
    t = gt.GearTrain("pair")
    t.add_inertia("motor", inertia=1e-3)
    t.add_gear("p", mass=5.0, inertia=1e-3, base_radius=0.02, bearing=(1e8, 1e8))
    t.add_gear("g", mass=5.0, inertia=4e-3, base_radius=0.04, bearing=(1e8, 1e8))
    t.add_mesh("p", "g", stiffness=k, angle=20.0)
    t.add_shaft("motor", "p", stiffness=1e3)
    t.add_inertia("load", inertia=2e-3)
    t.add_shaft("g", "load", stiffness=2e3)
    if clamp:
        t.add_shaft("load", stiffness=5e2)
    return t


def test_rigid_mesh_is_the_limit_of_stiff_meshes():
    # f(k) = f_rigid + a/k + O(1/k^2): Richardson's 2 f(2k) - f(k) removes the a/k term
    rigid = pair("rigid").modes().frequencies_hz
    k = 2e11
    f1, f2 = pair(k).modes().frequencies_hz, pair(2 * k).modes().frequencies_hz
    # the stiff train has one mode more: the mesh mode, which goes to infinity
    assert len(f1) == len(rigid) + 1 and f1[-1] > 10 * rigid[-1]
    richardson = 2 * f2[:-1] - f1[:-1]
    flexible = rigid > 0
    plain = np.abs(f2[:-1] - rigid)[flexible] / rigid[flexible]
    extrapolated = np.abs(richardson - rigid)[flexible] / rigid[flexible]
    assert extrapolated.max() < 1e-9
    assert extrapolated.max() < plain.max() / 100  # the convergence is the 1/k kind


def test_rigid_mesh_response_is_the_limit_and_both_paths_agree():
    r = gt.frf(pair("rigid", clamp=True), F, excitation=TORQUE, damping=0.02, method="modal")
    d = gt.frf(pair("rigid", clamp=True), F, excitation=TORQUE, damping=0.02, method="direct")
    assert r.outputs == d.outputs
    assert np.abs(r.values - d.values).max() < 1e-10 * np.abs(r.values).max()
    k = 1e12
    s1 = gt.frf(pair(k, clamp=True), F, excitation=TORQUE, damping=0.02)
    s2 = gt.frf(pair(2 * k, clamp=True), F, excitation=TORQUE, damping=0.02)
    cols = [s1.outputs.index(o) for o in r.outputs]  # the stiff mesh reports more
    limit = 2 * s2.values[:, cols] - s1.values[:, cols]
    assert np.abs(limit - r.values).max() < 1e-6 * np.abs(r.values).max()


def test_torsional_branched_train_with_rigid_meshes_matches_the_reduced_inertias():
    # motor -k1- pinion, which drives two gears rigidly, each turning a load through a
    # shaft: seen from the pinion, gear i adds J_gi n_i^2 (n_i = r_p / r_gi) and its
    # shaft and load are k_i n_i^2 and J_Li n_i^2
    Jm, Jp, rp, k1 = 2e-3, 1e-3, 0.02, 800.0
    gears = [(4e-3, 0.05, 1.5e3, 3e-3), (2e-3, 0.03, 2.5e3, 1e-3)]  # J_g, r_g, k, J_L
    t = gt.GearTrain("branched")
    t.add_inertia("motor", inertia=Jm)
    t.add_gear("p", mass=disk(Jp, rp), inertia=Jp, base_radius=rp, bearing="rigid")
    t.add_shaft("motor", "p", stiffness=k1)
    for i, (Jg, rg, k, JL) in enumerate(gears):
        t.add_gear(f"g{i}", mass=disk(Jg, rg), inertia=Jg, base_radius=rg, bearing="rigid")
        t.add_mesh("p", f"g{i}", stiffness="rigid", angle=90.0 * i)
        t.add_inertia(f"L{i}", inertia=JL)
        t.add_shaft(f"g{i}", f"L{i}", stiffness=k)
    n = [rp / g[1] for g in gears]
    Jeq = Jp + sum(g[0] * ni**2 for g, ni in zip(gears, n))
    M = np.diag([Jm, Jeq] + [g[3] * ni**2 for g, ni in zip(gears, n)])
    K = np.zeros((4, 4))
    for a, b, k in [(0, 1, k1), (1, 2, gears[0][2] * n[0] ** 2), (1, 3, gears[1][2] * n[1] ** 2)]:
        K[np.ix_([a, b], [a, b])] += k * np.array([[1, -1], [-1, 1]])
    L = np.diag(1 / np.sqrt(np.diag(M)))
    expected = np.sqrt(np.clip(np.linalg.eigvalsh(L @ K @ L), 0, None)) / (2 * np.pi)
    m = t.modes()
    assert m.n_rigid == 1 and len(m) == 4
    np.testing.assert_allclose(m.frequencies_hz[1:], expected[1:], rtol=1e-12)
    # and the shapes hold the constraints: r_p theta_p + r_g theta_g = 0
    i = {d: j for j, d in enumerate(m.dofs)}
    for g, (_, rg, _, _) in enumerate(gears):
        np.testing.assert_allclose(
            rp * m.shapes[i["p.theta"]], -rg * m.shapes[i[f"g{g}.theta"]], atol=1e-12
        )


def test_two_mode_closed_form():
    # motor -k- (pinion + rigid gear): omega^2 = k (1/J_m + 1/J_eq)
    t = gt.GearTrain("two")
    t.add_inertia("motor", inertia=2e-3)
    t.add_gear("p", mass=5.0, inertia=1e-3, base_radius=0.02, bearing="rigid")
    t.add_gear("g", mass=6.4, inertia=8e-3, base_radius=0.05, bearing="rigid")
    t.add_mesh("p", "g", stiffness="rigid")
    t.add_shaft("motor", "p", stiffness=700.0)
    Jeq = 1e-3 + 8e-3 * (0.02 / 0.05) ** 2
    f = np.sqrt(700.0 * (1 / 2e-3 + 1 / Jeq)) / (2 * np.pi)
    np.testing.assert_allclose(t.modes().frequencies_hz, [0.0, f], rtol=1e-13)


def idler_chain(massless: bool, stiffness="rigid"):
    t = gt.GearTrain("idler")
    t.add_inertia("motor", inertia=1e-3)
    t.add_gear("a", mass=5.0, inertia=1e-3, base_radius=0.02, bearing="rigid")
    t.add_gear("b", mass=5.0, inertia=4e-3, base_radius=0.04, bearing="rigid")
    if massless:
        t.add_gear("i", mass=0.3, inertia=0.0, base_radius=0.03, bearing="rigid")
        t.add_mesh("a", "i", stiffness=stiffness)
        t.add_mesh("i", "b", stiffness=stiffness)
    else:
        t.add_mesh("a", "b", stiffness=stiffness)
    t.add_shaft("motor", "a", stiffness=1e3)
    t.add_inertia("load", inertia=2e-3)
    t.add_shaft("b", "load", stiffness=2e3)
    return t


def test_massless_pinion_between_rigid_meshes_changes_nothing():
    without, with_ = idler_chain(False).modes(), idler_chain(True).modes()
    np.testing.assert_allclose(with_.frequencies_hz, without.frequencies_hz, rtol=1e-13)
    assert with_.n_rigid == without.n_rigid == 1


def test_massless_pinion_with_compliant_meshes_is_the_light_limit():
    # static condensation: a massless idler between two springs in series; the light
    # idler's low modes converge to it as J -> 0 (error ~ J)
    k = 1e7
    massless = idler_chain(True, stiffness=k).modes().frequencies_hz
    light = []
    for J in (1e-9, 2e-9):
        t = idler_chain(True, stiffness=k)
        t.set("i", "inertia", J)
        with pytest.warns(gt.GearTrainWarning, match="a disk of that mass"):
            light.append(t.modes().frequencies_hz[:-1])  # its own mode flies off
    richardson = 2 * light[0] - light[1]
    flexible = massless > 0
    err = np.abs(richardson - massless)[flexible] / massless[flexible]
    assert err.max() < 1e-9
    # series springs: the two meshes act as one of k_a k_b / (k_a + k_b) on the
    # rotations (both r-weighted): against the two-gear train with that stiffness
    direct = idler_chain(False, stiffness=k / 2).modes().frequencies_hz
    np.testing.assert_allclose(massless, direct, rtol=1e-10)


def test_massless_response_modal_with_static_residual_equals_direct():
    t = idler_chain(True, stiffness=1e7)
    t.add_shaft("load", stiffness=300.0)
    ex = gt.Excitation(torque={"motor": 1.0})
    for damping in (0.03, gt.RayleighDamping(alpha=2.0, beta=1e-6)):
        r = gt.frf(t, F, excitation=ex, damping=damping)
        d = gt.frf(t, F, excitation=ex, damping=damping, method="direct")
        assert np.abs(r.values - d.values).max() < 1e-9 * np.abs(d.values).max()
    # mass-proportional damping leaves the massless idler alone: the modal path stays
    alpha = gt.RayleighDamping(alpha=2.0, beta=0.0)
    r = gt.frf(t, F, excitation=ex, damping=alpha, method="modal")
    d = gt.frf(t, F, excitation=ex, damping=alpha, method="direct")
    assert np.abs(r.values - d.values).max() < 1e-9 * np.abs(d.values).max()
    with pytest.raises(gt.ParameterError, match="acts on massless DOFs"):
        gt.frf(t, F, excitation=ex, damping=gt.RayleighDamping(alpha=0, beta=1e-6),
               method="modal")  # fmt: skip
    # the STE of a mesh at the massless idler loads it: the residual carries it
    ste = gt.Excitation(ste={"a-i": 1e-6}, friction=False)
    r = gt.frf(t, F, excitation=ste, damping=0.03, method="modal")
    d = gt.frf(t, F, excitation=ste, damping=0.03, method="direct")
    assert np.abs(r.values - d.values).max() < 1e-9 * np.abs(d.values).max()


def double_reduction(pinion_inertia=0.0):
    """Two turbines drive a main gear through two branches: turbine -shaft- pinion =
    rigid mesh= intermediate gear -shaft- second pinion = rigid = main gear -shaft-
    propeller. The pinions are massless."""
    t = gt.GearTrain("double reduction")
    t.add_gear("bull", mass=50.0, inertia=8.0, base_radius=0.6, bearing="rigid")
    t.add_inertia("prop", inertia=40.0)
    t.add_shaft("bull", "prop", stiffness=4e6)
    for side, angle in (("port", 30.0), ("stbd", 150.0)):
        t.add_inertia(f"{side}.turbine", inertia=0.8)
        t.add_gear(f"{side}.hp", mass=5.0, inertia=pinion_inertia, base_radius=0.05,
                   bearing="rigid")  # fmt: skip
        t.add_gear(f"{side}.mid", mass=20.0, inertia=1.2, base_radius=0.3, bearing="rigid")
        t.add_gear(f"{side}.lp", mass=8.0, inertia=pinion_inertia, base_radius=0.1,
                   bearing="rigid")  # fmt: skip
        t.add_shaft(f"{side}.turbine", f"{side}.hp", stiffness=2e5)
        t.add_mesh(f"{side}.hp", f"{side}.mid", stiffness="rigid", angle=angle)
        t.add_shaft(f"{side}.mid", f"{side}.lp", stiffness=9e5)
        t.add_mesh(f"{side}.lp", "bull", stiffness="rigid", angle=angle)
    return t


def test_double_reduction_has_one_rigid_mode_and_no_false_zero():
    m = double_reduction().modes()
    assert m.n_rigid == 1
    f = m.frequencies_hz
    assert np.all(f[1:] > 1.0)
    # hand reduction to the bull-gear side: every branch's pinion is massless and held
    # by its rigid mesh, so each DOF below is (turbine, mid, bull, prop) referred
    t2 = gt.GearTrain("hand")
    n1, n2 = 0.05 / 0.3, 0.1 / 0.6  # pinion / gear radii
    t2.add_inertia("bull", inertia=8.0)
    t2.add_inertia("prop", inertia=40.0)
    t2.add_shaft("bull", "prop", stiffness=4e6)
    for side in ("port", "stbd"):
        # referred to the bull: mid turns 1/n2 times faster, turbine 1/(n1 n2)
        t2.add_inertia(f"{side}.mid", inertia=1.2 / n2**2)
        t2.add_inertia(f"{side}.turbine", inertia=0.8 / (n1 * n2) ** 2)
        t2.add_shaft(f"{side}.mid", "bull", stiffness=9e5 / n2**2)
        t2.add_shaft(f"{side}.turbine", f"{side}.mid", stiffness=2e5 / (n1 * n2) ** 2)
    with pytest.warns(gt.GearTrainWarning, match="purely torsional"):
        expected = t2.modes().frequencies_hz
    np.testing.assert_allclose(f, expected, rtol=1e-11, atol=1e-9)


def test_rigid_loop_of_inconsistent_ratios_is_refused():
    t = gt.GearTrain("loop")
    for name, r in (("a", 0.02), ("b", 0.03), ("c", 0.05)):
        t.add_gear(name, mass=disk(1e-3, r), inertia=1e-3, base_radius=r, bearing="rigid")
    t.add_mesh("a", "b", stiffness="rigid")
    t.add_mesh("b", "c", stiffness="rigid")
    t.add_mesh("a", "c", stiffness="rigid")
    with pytest.raises(gt.TopologyError, match="multiply to -1, not 1: it cannot turn"):
        t.modes()


def split_path(r_b2):
    """Two rigid paths from shaft a=a2 to shaft b=b2: consistent when the ratios agree."""
    t = gt.GearTrain("split")
    for name, r in (("a", 0.02), ("b", 0.04), ("a2", 0.03), ("b2", r_b2)):
        t.add_gear(name, mass=disk(1e-3, r), inertia=1e-3, base_radius=r, bearing="rigid")
    t.add_mesh("a", "b", stiffness="rigid")
    t.add_mesh("a2", "b2", stiffness="rigid")
    t.add_shaft("a", "a2", stiffness="rigid")
    t.add_shaft("b", "b2", stiffness="rigid")
    t.add_inertia("m", inertia=1e-3)
    t.add_shaft("m", "a", stiffness=100.0)
    return t


def test_a_consistent_rigid_loop_drops_its_redundant_constraint():
    m = split_path(0.06).modes()  # 0.02/0.04 == 0.03/0.06
    J = 1e-3 + 1e-3 + (1e-3 + 1e-3) * 0.5**2  # a, a2, and b, b2 referred
    f = np.sqrt(100.0 * (1 / 1e-3 + 1 / J)) / (2 * np.pi)
    np.testing.assert_allclose(m.frequencies_hz, [0.0, f], rtol=1e-12)
    with pytest.raises(gt.TopologyError, match="cannot turn"):
        split_path(0.07).modes()


def test_rigid_elements_refuse_what_they_cannot_carry():
    t = pair("rigid")
    t.set("p-g", "ste", 1e-6)
    with pytest.raises(gt.TopologyError, match="'p-g' is rigid: its ste"):
        t.modes()
    with pytest.raises(gt.ParameterError, match="'p-g' is rigid: a study cannot vary"):
        gt.Study(pair("rigid"), {"a": {("p-g", "stiffness"): 1e9}})
    with pytest.raises(gt.ParameterError, match="rigid connections"):
        symbolic_model(pair("rigid"))
    with pytest.raises(gt.ParameterError, match="must be a real number"):
        pair("stiff")


def test_rigid_train_file_round_trip_and_outputs():
    t = pair("rigid", clamp=True)
    back = gt.loads(gt.dumps(t))
    assert back.element("p-g").attrs["stiffness"] == "rigid"
    np.testing.assert_array_equal(back.modes().frequencies_hz, t.modes().frequencies_hz)
    # a rigid mesh reports no force or DTE of its own; every DOF is in the shapes
    r = gt.frf(t, F, excitation=TORQUE)
    assert not [o for o in r.outputs if o[1] == "p-g"]
    assert t.modes().shapes.shape == (len(t.dofs), len(t.dofs) - 1)
    s = assemble(t)
    assert s.reduction is not None and s.reduction.constraints == ["mesh 'p-g'"]


def test_free_train_with_a_massless_hub_keeps_its_rigid_body_mode():
    # the hub follows shaft b=h statically: 1 - (1 + rounding) must not count as strain
    rng = np.random.default_rng(39)
    for _ in range(40):
        t = gt.GearTrain("hub")
        ra, rb = rng.uniform(0.05, 0.2, 2)
        t.add_inertia("m", inertia=float(rng.uniform(0.1, 2)))
        t.add_gear("a", mass=disk(1e-3, ra), inertia=1e-3, base_radius=ra, bearing=(1e8, 1e8))
        t.add_gear("b", mass=disk(1e-3, rb), inertia=1e-3, base_radius=rb, bearing=(1e8, 2e8))
        t.add_mesh("a", "b", stiffness=3e8, angle=float(rng.uniform(0, 90)))
        t.add_shaft("m", "a", stiffness=float(rng.uniform(1e4, 1e5)))
        t.add_inertia("h", inertia=0.0)
        t.add_shaft("b", "h", stiffness=float(rng.uniform(1e5, 1e6)))
        m = t.modes()
        assert m.n_rigid == 1 and m.frequencies_hz[1] > 1.0
        # a free massless end carries no torque (the light-hub limit, to rounding)
        r = gt.frf(t, (1e-2, 1.0, 3), excitation=gt.Excitation(torque={"m": 1.0}))
        shaft = np.abs(r.output("shaft_torque", "b=h"))
        assert shaft.max() < 1e-9 * np.abs(r.output("shaft_torque", "m=a")).max()


def test_study_of_what_only_the_constraints_read():
    # a pinion radius changes the rigid mesh's ratio only: the reduction is batched
    base = pair("rigid", clamp=True)
    study = gt.Study(base, {"I": {}, "II": {("p", "base_radius"): 0.025}}, excitation=TORQUE)
    res = study.run(F)
    one = pair("rigid", clamp=True)
    one.set("p", "base_radius", 0.025)
    np.testing.assert_allclose(res.frequencies_hz[1], one.modes().frequencies_hz, rtol=1e-12)
    direct = gt.frf(one, F, excitation=TORQUE)  # the study's default damping, 0.01
    np.testing.assert_allclose(res.case("II").values, direct.values, rtol=1e-9, atol=1e-30)
    # a field name varies the compliant elements and skips the rigid one
    gt.Study(base, {"a": {"stiffness": 800.0}}, excitation=TORQUE).run(F)


def test_edge_cases_of_rigid_trains():
    t = gt.GearTrain("rigid only")
    t.add_inertia("a", inertia=1.0)
    t.add_inertia("b", inertia=2.0)
    t.add_shaft("a", "b", stiffness="rigid")
    with pytest.warns(gt.GearTrainWarning, match="purely torsional"):
        m = t.modes()
    assert m.n_rigid == 1 and len(m) == 1
    t.add_shaft("a", stiffness="rigid")
    with pytest.warns(gt.GearTrainWarning, match="purely torsional"):
        with pytest.raises(gt.TopologyError, match="hold every DOF: nothing can move"):
            t.modes()
    with pytest.raises(gt.ParameterError, match="'p-g' is rigid: it has no deflection"):
        gt.set_damping_ratio(pair("rigid"), "p-g", 0.05)
    # a pinion on a rigid bearing needs no made-up mass
    u = pair("rigid", clamp=True)
    u.set("p", "mass", 0.0)
    np.testing.assert_array_equal(u.modes().frequencies_hz[:3] > -1, True)
