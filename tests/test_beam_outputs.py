"""Beam outputs (shear, bending moment, axial force, torque along a shaft) and beam
material damping (issue 27).

Independent sources: the Timoshenko closed form of a propped cantilever on elastic
supports (compatibility of cantilever deflections, shear compliance ``1 / (kappa G A)``
included), statics of a cantilever (axial force, torque), the equilibrium of every node
of a forced response rebuilt from the stand-alone element matrices of
``geartrain.numeric.beam`` (a second derivation), and the modal damping of a
stiffness-proportional damping matrix, ``zeta_r = beta omega_r / 2``, exactly."""

import numpy as np
import pytest

import geartrain as gt
from geartrain.components.beam import section_properties, shear_coefficient
from geartrain.errors import ParameterError, TrainFileError
from geartrain.numeric import beam
from geartrain.numeric.assembly import prepare
from geartrain.numeric.channels import build_channels

E, G, RHO = 2.0e11, 8.0e10, 7800.0
MAT = {"youngs_modulus": E, "shear_modulus": G, "density": RHO}


def _train(length, diameter, n, supports, damping=None, torsion=False):
    """A beam of ``n`` equal sections on ``{node: 5 x 5 diagonal}`` bearings."""
    t = gt.GearTrain("b", dimension="3d")
    sec = [{"length": length / n, "outer_diameter": diameter}] * n
    t.add_beam("s", material=MAT, sections=sec, damping=damping)
    for node, diag in supports.items():
        t.add_bearing(node, matrix=np.diag(diag).tolist(), name=f"b{node[-1]}")
    if torsion:
        t.add_element("torsion", "s.n0", stiffness=1e7)
    return t


def _static(t, loads):
    """Static response to ``{dof: force}``: ``K q = f`` (least squares: the free twist or
    axial motion, orthogonal to the loads, takes no part), and every output."""
    sysm = prepare(t)
    ch = build_channels(sysm.groups, sysm.dofs)
    f = np.zeros(len(sysm.dofs))
    for dof, v in loads.items():
        f[sysm.dofs.index(dof)] = v
    q = np.linalg.lstsq(sysm.K, f, rcond=None)[0]
    y = ch.Cq @ q
    return {o: y[i] for i, o in enumerate(ch.outputs)}


def _compliance(zo, zl, EI, kGA, kt, kr):
    """Deflection at ``zo`` of a cantilever on a root spring (``kt`` translation, ``kr``
    rotation) under a unit force at ``zl`` (Timoshenko: bending plus shear)."""
    zm, zM = min(zo, zl), max(zo, zl)
    return 1 / kt + zo * zl / kr + zm**2 * (3 * zM - zm) / (6 * EI) + zm / kGA


@pytest.mark.parametrize("length, diameter", [(1.0, 0.05), (0.2, 0.1)])
def test_propped_cantilever_shear_and_moment_equal_the_timoshenko_closed_form(length, diameter):
    n, kt, kr, kb = 4, 5e9, 2e7, 3e8
    t = _train(length, diameter, n, {
        "s.n0": [kt, kt, 1e9, kr, kr],
        f"s.n{n}": [kb, kb, 0, 0, 0],
    })  # fmt: skip
    a, P, Q = length / 2, 1000.0, -400.0  # P along x, Q along y at the middle node
    out = _static(t, {"s.n2.x": P, "s.n2.y": Q})
    A, second, _ = section_properties(diameter)
    kga = shear_coefficient(diameter, 0.0, E / (2 * G) - 1) * G * A
    EI = E * second

    def reaction(F, kga):  # the prop's force on the beam, from compatibility
        c_la, c_ll = (_compliance(length, z, EI, kga, kt, kr) for z in (a, length))
        return -kb * c_la * F / (1 + kb * c_ll)

    z = np.linspace(0, length, n + 1)
    Rx, Ry = reaction(P, kga), reaction(Q, kga)
    for k in range(n):
        zb = z[k + 1]  # element k's end b: the resultants the shaft beyond exerts
        beyond = zb <= a  # the face is inside the element: the node's load lies beyond
        vx = Rx + P * beyond
        vy = Ry + Q * beyond
        my = Rx * (length - zb) + P * (a - zb) * beyond
        mx = -(Ry * (length - zb) + Q * (a - zb) * beyond)
        scale = abs(P) * length
        assert out[("beam_shear", f"s.e{k}", "x")] == pytest.approx(vx, abs=1e-10 * abs(P))
        assert out[("beam_shear", f"s.e{k}", "y")] == pytest.approx(vy, abs=1e-10 * abs(P))
        assert out[("beam_moment", f"s.e{k}", "y")] == pytest.approx(my, abs=1e-10 * scale)
        assert out[("beam_moment", f"s.e{k}", "x")] == pytest.approx(mx, abs=1e-10 * scale)
    # the bearings' reactions on the shaft are the end shears at their stations
    assert out[("bearing_force", "b0", "x")] == pytest.approx(
        out[("beam_shear", "s.e0", "x")], abs=1e-10 * P
    )
    assert -out[("bearing_force", f"b{n}", "x")] == pytest.approx(
        out[("beam_shear", f"s.e{n - 1}", "x")], abs=1e-10 * P
    )
    assert -out[("bearing_force", f"b{n}", "y")] == pytest.approx(
        out[("beam_shear", f"s.e{n - 1}", "y")], abs=1e-10 * P
    )
    # shear flexibility matters in the stubby beam: Euler-Bernoulli's prop force differs
    eb = reaction(P, np.inf)
    if length / diameter < 5:
        assert abs(eb - Rx) > 1e-3 * abs(Rx)


def test_cantilever_axial_force_and_torque_are_constant():
    t = _train(1.0, 0.05, 3, {"s.n0": [1e9, 1e9, 1e9, 1e8, 1e8]}, torsion=True)
    out = _static(t, {"s.n3.z": 250.0, "s.n3.theta": 40.0, "s.n3.x": 10.0})
    for k in range(3):
        assert out[("beam_axial", f"s.e{k}", None)] == pytest.approx(250.0, rel=1e-10)
        assert out[("beam_torque", f"s.e{k}", None)] == pytest.approx(40.0, rel=1e-10)
        # a tip force: the moment grows linearly toward the root
        assert out[("beam_moment", f"s.e{k}", "y")] == pytest.approx(
            10.0 * (1 - (k + 1) / 3), abs=1e-10 * 10.0
        )
    assert out[("bearing_force", "b0", "z")] == pytest.approx(250.0, rel=1e-10)
    assert out[("torsion_torque", "s.n0.torsion", None)] == pytest.approx(40.0, rel=1e-10)


def test_forced_response_balances_at_every_node():
    """At one frequency, each element's end-b resultants equal ``(1 + i w beta) K_e
    u_e`` of the stand-alone element at end b, and every node balances: element end
    forces, their consistent inertia, the bearings and the external force."""
    n, beta, w = 4, 3e-6, 2 * np.pi * 180.0
    kb, cb = 2e6, 40.0
    t = _train(1.0, 0.05, n, {"s.n0": [kb, kb, 1e8, 0, 0], f"s.n{n}": [kb, kb, 0, 0, 0]},
               damping={"beta": beta}, torsion=True)  # fmt: skip
    for b in ("b0", f"b{n}"):
        t.set(b, "cx", cb)
        t.set(b, "cy", cb)
    fext = {"s.n1.x": 3.0, "s.n3.y": -2.0, "s.n2.theta_y": 0.5}
    r = gt.frf(t, [w / (2 * np.pi)], damping="element",
               excitation=gt.Excitation(ste=False, friction=False, force=fext))  # fmt: skip
    el = beam.timoshenko(1.0 / n, 0.05, 0.0, E, G, RHO)
    Ke, Me = el.K[0], el.M[0]
    coords = beam.NODE_COORDS
    u = {f"s.n{i}": np.array([r.displacement(f"s.n{i}.{c}")[0] for c in coords])
         for i in range(n + 1)}  # fmt: skip
    parts = [("beam_shear", "x"), ("beam_shear", "y"), ("beam_axial", None),
             ("beam_moment", "x"), ("beam_moment", "y"), ("beam_torque", None)]  # fmt: skip
    order = [0, 1, 2, 3, 4, 5]  # NODE_COORDS: x, y, z, theta_x, theta_y, theta
    balance = {node: np.zeros(6, complex) for node in u}
    for k in range(n):
        a, b = f"s.n{k}", f"s.n{k + 1}"
        ue = np.r_[u[a], u[b]]
        elastic = (1 + 1j * w * beta) * Ke @ ue
        reported = np.array([r.output(o, f"s.e{k}", p)[0] for o, p in parts])
        scale = np.abs(elastic).max()
        np.testing.assert_allclose(reported, elastic[6:][order], rtol=0, atol=1e-9 * scale)
        inertia = -(w**2) * Me @ ue
        # the node's share: end a from the element matrices, end b from the outputs
        balance[a] += elastic[:6] + inertia[:6]
        balance[b] += reported + inertia[6:]
    for i, b in ((0, "b0"), (n, f"b{n}")):
        node = f"s.n{i}"
        for j, c in enumerate(("x", "y")):
            balance[node][j] += r.output("bearing_force", b, c)[0]
        # (Response.output reads a bearing force's in-plane parts only: the column)
        balance[node][2] += r.values[0, r.outputs.index(("bearing_force", b, "z"))]
    balance["s.n0"][5] += r.output("torsion_torque", "s.n0.torsion")[0]
    for dof, v in fext.items():
        node, _, c = dof.rpartition(".")
        balance[node][coords.index(c)] -= v
    for node, res in balance.items():
        assert np.abs(res).max() < 1e-9 * 3.0, (node, res)


def _state_modes(sysm):
    n = len(sysm.dofs)
    lower = [-np.linalg.solve(sysm.M, sysm.K), -np.linalg.solve(sysm.M, sysm.C)]
    A = np.block([[np.zeros((n, n)), np.eye(n)], lower])
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 1.0]
    w = np.abs(lam)
    order = np.argsort(w)
    return w[order], (-lam.real / w)[order]


@pytest.mark.filterwarnings("ignore:.*have no bearing")
def test_free_free_modal_damping_is_beta_omega_over_two():
    beta = 2e-6
    t = _train(1.0, 0.05, 4, {}, damping={"beta": beta})
    sysm = prepare(t)
    # the elements' damping is beta times their stiffness, and nothing else
    np.testing.assert_allclose(sysm.C, beta * sysm.K, rtol=0, atol=1e-15 * beta * sysm.K.max())
    w, zeta = _state_modes(sysm)
    np.testing.assert_allclose(zeta, beta * w / 2, rtol=1e-10)
    # a loss factor matched at the first bending mode: zeta_1 = eta / 2 there
    eta = 0.004
    t2 = _train(1.0, 0.05, 4, {}, damping={"loss_factor": eta, "at_hz": w[0] / (2 * np.pi)})
    w2, zeta2 = _state_modes(prepare(t2))
    assert zeta2[0] == pytest.approx(eta / 2, rel=1e-10)


def test_frf_peak_width_and_modal_path_of_a_damped_beam():
    """Bearings damped in proportion too (c = beta k): the damping is proportional, so
    the modal path applies; it equals the direct solve, and the half-power width of the
    first peak is ``2 zeta_1 f_1`` (a well-separated, lightly damped mode)."""
    beta, kb = 1e-5, 5e6
    t = _train(1.0, 0.05, 4, {"s.n0": [kb, kb, 1e8, 0, 0], "s.n4": [kb, kb, 0, 0, 0]},
               damping={"beta": beta}, torsion=True)  # fmt: skip
    for b in ("b0", "b4"):
        t.set(b, "cx", beta * kb)
        t.set(b, "cy", beta * kb)
    t.set("b0", "cz", beta * 1e8)
    t.set("s.n0.torsion", "damping", beta * 1e7)
    m = t.modes()
    f1 = m.frequencies_hz[m.frequencies_hz > 0][0]
    zeta = beta * 2 * np.pi * f1 / 2
    f = np.linspace(0.97 * f1, 1.03 * f1, 6001)
    exc = gt.Excitation(ste=False, friction=False, force={"s.n1.x": 1.0})
    modal = gt.frf(t, f, damping="element", excitation=exc, method="modal")
    direct = gt.frf(t, f[::500], damping="element", excitation=exc, method="direct")
    h, hd = modal.displacement("s.n1.x"), direct.displacement("s.n1.x")
    assert np.abs(h[::500] - hd).max() < 1e-9 * np.abs(hd).max()
    mag = np.abs(h)
    k = int(np.argmax(mag))
    above = f[mag >= mag[k] / np.sqrt(2)]
    width = above[-1] - above[0]
    assert width == pytest.approx(2 * zeta * f1, rel=2e-3)


def test_damping_round_trips_and_bad_tables_name_the_beam():
    t = _train(1.0, 0.05, 2, {"s.n0": [1e6, 1e6, 1e6, 0, 0]}, damping={"beta": "3e-6 s"})
    text = gt.dumps(t)
    assert "damping = { beta = 3e-06 }" in text
    again = gt.loads(text)
    assert gt.dumps(again) == text
    np.testing.assert_array_equal(prepare(again).C, prepare(t).C)
    for bad, err, match in (
        ({"beta": -1.0}, ParameterError, "beam 's': damping"),
        ({"beta": 1e-6, "loss_factor": 0.01}, ParameterError, "not both"),
        ({"loss_factor": 0.01}, ParameterError, "at_hz"),
        ({"zeta": 0.01}, TrainFileError, "unknown key 'zeta'"),
    ):
        with pytest.raises(err, match=match):
            _train(1.0, 0.05, 2, {}, damping=bad)


def test_rotating_material_damping_is_refused_at_speed():
    t = _train(1.0, 0.05, 4, {"s.n0": [1e6, 1e6, 1e8, 0, 0], "s.n4": [1e6, 1e6, 0, 0, 0]},
               damping={"beta": 1e-6}, torsion=True)  # fmt: skip
    exc = gt.Excitation(ste=False, friction=False, force={"s.n2.x": 1.0})
    with pytest.raises(ParameterError, match="material damping and spin"):
        gt.frf(t, [50.0], damping="element", excitation=exc, input="s.n0", rpm=3000)
    # modal damping at speed stays available
    r = gt.frf(t, [50.0], damping=0.02, excitation=exc, input="s.n0", rpm=3000)
    assert np.isfinite(r.displacement("s.n2.x")).all()


def test_jeffcott_rotor_internal_damping_onset_equals_the_closed_form():
    """One node, mass m on a shaft of stiffness k with internal damping c_i, external
    c_e: forward whirl loses stability at Omega = omega_n (1 + c_e / c_i)."""
    from scipy.optimize import brentq

    from geartrain.numeric import rotor

    m, k, ce, ci = 10.0, 1e6, 30.0, 60.0
    wn = np.sqrt(k / m)
    jeff = rotor.Rotor(
        dofs=tuple(f"d.{c}" for c in beam.NODE_COORDS),
        M=np.diag([m, m, m, 1.0, 1.0, 1.0]),
        K=np.diag([k, k, 1e8, 1e7, 1e7, 1e7]),  # axial, tilt, twist far above omega_n
        C=np.diag([ce, ce, 0, 0, 0, 0.0]),
        G=np.zeros((6, 6)),
        nodes=("d",),
        Ci=np.diag([ci, ci, 0, 0, 0, 0.0]),
    )

    def growth(speed):
        lam = rotor.whirl(jeff, speed).eigenvalues
        return lam[np.abs(lam) < 2 * wn].real.max()

    assert growth(0.0) < 0 and growth(3 * wn) > 0
    onset = brentq(growth, 0.5 * wn, 3 * wn, xtol=1e-12, rtol=1e-14)
    assert onset == pytest.approx(wn * (1 + ce / ci), rel=1e-10)


def test_damped_beam_rotor_at_speed_modal_equals_direct():
    from geartrain.numeric import rotor
    from geartrain.quantities.beams import parse_beams

    sections = [{"length": 0.25, "outer_diameter": 0.05}] * 4
    doc = {"beams": {"s": {"material": MAT, "damping": {"beta": 2e-5}, "sections": sections}}}
    beams, _ = parse_beams(doc)
    sup = [rotor.Support("s.n0", np.diag([1e6, 1e6, 1e7, 0, 0, 1e5]), 20 * np.eye(6)),
           rotor.Support.isotropic("s.n4", 1e6, 20.0)]  # fmt: skip
    r = rotor.assemble(beams, (), sup)
    # internal damping: beta times the beams' stiffness, the bearings' left out
    beams_k = r.K - _supports(r, sup)
    np.testing.assert_allclose(r.Ci, 2e-5 * beams_k, rtol=0, atol=1e-15 * np.abs(beams_k).max())
    ins, outs = [r.index("s.n2", "x")], [r.index("s.n1", "x"), r.index("s.n3", "y")]
    w = np.linspace(50.0, 2000.0, 25)
    speed = 3000 * np.pi / 30
    direct = rotor.receptance(r, speed, w, ins, outs, method="direct")
    modal = rotor.receptance(r, speed, w, ins, outs)
    assert np.abs(modal - direct).max() < 1e-9 * np.abs(direct).max()


def _supports(r, sup):
    K = np.zeros_like(r.K)
    for s in sup:
        i = r.nodes.index(s.node) * 6
        K[i : i + 6, i : i + 6] += s.stiffness
    return K


def test_beam_outputs_are_requested_by_kind_and_exported_with_units():
    t = _train(1.0, 0.05, 4, {"s.n0": [1e6, 1e6, 1e8, 0, 0], "s.n4": [1e6, 1e6, 0, 0, 0]},
               torsion=True)  # fmt: skip
    exc = gt.Excitation(ste=False, friction=False, force={"s.n2.x": 1.0})
    r = gt.frf(t, [40.0, 60.0], excitation=exc, outputs=["beam_moment", "beam_shear:s.e1"])
    assert {o[0] for o in r.outputs} == {"beam_moment", "beam_shear"}
    assert [o for o in r.outputs if o[0] == "beam_shear"] == [
        ("beam_shear", "s.e1", "x"),
        ("beam_shear", "s.e1", "y"),
    ]
    assert r.unit("beam_moment", "y") == "torque [N m]"
    assert r.unit("beam_shear", "x") == "force [N]"
    d = r.to_dict()
    assert "beam_moment" in d and "beam_shear" in d
    # the 3-D-only kinds of other components may be asked for by name as well
    assert gt.frf(t, [40.0], excitation=exc, outputs=["bearing_moment"]).outputs
