"""Excitation orders (issue 14, item 3): a mesh's STE as a series in mesh orders, a
gear's once-per-revolution runout and a body's torque ripple orders, in the harmonic
response, the run-up and the Campbell diagram.

Independent references: the closed-form response of a gear pair on rigid bearings (one
torsional mode, ``m_e delta'' + c delta' + k delta = k epsilon + m_e r_p T / J_p``), the
runout's transmission error derived here from the geometry of an eccentric gear, the
planet phasing rule of Parker & Lin (2004), and linearity (superposition)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from test_planetary_phasing import planetary

import geartrain as gt
from geartrain.analysis.orders import runout_ste
from geartrain.errors import GearTrainError, GearTrainWarning, ParameterError

RP, RG, JP, JG, K = 0.02, 0.06, 2e-4, 4e-3, 2e8
ZETA = 0.02
ME = 1 / (RP**2 / JP + RG**2 / JG)  # the pair's equivalent mass on the LOA
C = 2 * ZETA * math.sqrt(K * ME)  # modal damping of its one flexible mode


def pair(bearing="rigid", **mesh):
    """A 20/60 pair; on rigid bearings it has one flexible (torsional) mode."""
    t = gt.GearTrain("pair")
    t.add_gear("p", mass=1, inertia=JP, base_radius=RP, teeth=20, bearing=bearing)
    t.add_gear("g", mass=2, inertia=JG, base_radius=RG, teeth=60, bearing=bearing)
    t.add_mesh("p", "g", stiffness=K, angle=mesh.pop("angle", 20.0), **mesh)
    return t


def ste_force(f_hz, eps):
    """Closed form: the dynamic mesh force k (delta - eps) of the pair under STE eps."""
    w = 2 * np.pi * np.asarray(f_hz)
    return K * eps * (ME * w**2 - 1j * w * C) / (K - ME * w**2 + 1j * w * C)


def torque_force(f_hz, torque):
    """Closed form: the mesh force k delta of the pair under a torque on the pinion."""
    w = 2 * np.pi * np.asarray(f_hz)
    return K * ME * RP * torque / JP / (K - ME * w**2 + 1j * w * C)


F = np.array([200.0, 1500.0, 4200.0, 9000.0])


# --- the STE series ------------------------------------------------------------------


def test_a_series_of_one_order_is_the_single_ste_exactly():
    flat = gt.frf(pair(ste=1e-6), F, damping=ZETA)
    one = gt.frf(pair(ste_orders={"amplitude": [1e-6]}), F, damping=ZETA)
    np.testing.assert_array_equal(one.mesh_force("p-g"), flat.mesh_force("p-g"))
    np.testing.assert_allclose(flat.mesh_force("p-g"), ste_force(F, 1e-6), rtol=1e-10)
    # beyond the series there is nothing; a flat ste is the same at every harmonic
    ex2 = gt.Excitation(harmonic=2)
    with pytest.warns(GearTrainWarning, match="no excitation acts"):
        r2 = gt.frf(pair(ste_orders={"amplitude": [1e-6]}), F, excitation=ex2)
    assert not np.any(r2.mesh_force("p-g"))
    r2 = gt.frf(pair(ste=1e-6), F, damping=ZETA, excitation=ex2)
    np.testing.assert_array_equal(r2.mesh_force("p-g"), flat.mesh_force("p-g"))


def test_each_order_is_its_amplitude_and_lag():
    """Order h of the series: a_h exp(-i phi_h) times the response to a unit STE."""
    a, phi = [1e-6, 3e-7, 1e-7], [0.0, 30.0, 75.0]
    t = pair(ste_orders={"amplitude": a, "phase": phi})
    for h in (1, 2, 3):
        r = gt.frf(t, F, damping=ZETA, excitation=gt.Excitation(harmonic=h))
        ref = ste_force(F, a[h - 1] * np.exp(-1j * math.radians(phi[h - 1])))
        np.testing.assert_allclose(r.mesh_force("p-g"), ref, rtol=1e-10)


def test_runup_of_a_series_is_the_sum_of_its_orders():
    """Linearity: each order of the run-up is the response to that order alone at its
    frequency (a train with a flat STE of that amplitude, order k only), and the
    total their power sum."""
    a, phi = [1e-6, 3e-7, 1e-7], [0.0, 30.0, 75.0]
    t = pair(bearing={"kx": 1e8, "ky": 1e8}, ste_orders={"amplitude": a, "phase": phi})
    rpm = gt.Sweep(300, 6000, 9)
    r = gt.runup(t, input="p", rpm=rpm, damping=ZETA)
    assert r.orders == (1, 2, 3)  # 1 ... N of the series by default
    power = 0.0
    for k in (1, 2, 3):
        alone = gt.runup(pair(bearing={"kx": 1e8, "ky": 1e8}, ste=a[k - 1]), input="p",
                         rpm=rpm, orders=(k,), damping=ZETA)  # fmt: skip
        for kind in ("mesh_force", "bearing_force"):
            for c, per in getattr(r, kind).items():
                np.testing.assert_allclose(per[k], getattr(alone, kind)[c][k], rtol=1e-10)
        power = power + alone.mesh_force["p-g"][k] ** 2
    np.testing.assert_allclose(r.mesh_force["p-g"]["total"], np.sqrt(power), rtol=1e-12)
    # at a fixed speed, order k equals the closed form at k f_mesh
    f = 2 * 20 * r.speeds_rpm / 60
    ref = np.abs(ste_force(f, a[1]))
    rigid = gt.runup(pair(ste_orders={"amplitude": a}), input="p", rpm=rpm, damping=ZETA)
    np.testing.assert_allclose(rigid.mesh_force["p-g"][2], ref, rtol=1e-10)


def test_phases_of_one_mesh_group_add_coherently():
    """An idler's two meshes are one excitation per order: the run-up's force of order
    h is the modulus of the sum of the two meshes' responses to their own complex terms
    a_h exp(-i phi_h) (each computed alone), not their power sum."""
    t = gt.GearTrain("idler")
    for g, r, z in (("p", 0.02, 20), ("i", 0.03, 30), ("g", 0.05, 50)):
        t.add_gear(g, mass=1, inertia=r**2 / 2, base_radius=r, teeth=z,
                   bearing={"kx": 1e8, "ky": 1e8})  # fmt: skip
    a = {"p-i": [1e-6, 4e-7], "i-g": [8e-7, 5e-7]}
    phi = {"p-i": [0.0, 20.0], "i-g": [110.0, 250.0]}
    t.add_mesh("p", "i", stiffness=2e8, angle=20.0,
               ste_orders={"amplitude": a["p-i"], "phase": phi["p-i"]})  # fmt: skip
    t.add_mesh("i", "g", stiffness=2e8, angle=160.0,
               ste_orders={"amplitude": a["i-g"], "phase": phi["i-g"]})  # fmt: skip
    r = gt.runup(t, input="p", rpm=gt.Sweep(500, 5000, 4), damping=ZETA)
    for h in (1, 2):
        (comp,) = [c for c in r.components if c.kind == "mesh" and c.order == h]
        assert set(comp.meshes) == {"p-i", "i-g"}
        f = comp.frequency_hz
        alone = {}
        for m in ("p-i", "i-g"):
            c = a[m][h - 1] * np.exp(-1j * math.radians(phi[m][h - 1]))
            ste = {"p-i": 0.0, "i-g": 0.0} | {m: c}
            ex = gt.Excitation(ste=ste, harmonic=h)
            alone[m] = gt.frf(t, f, damping=ZETA, excitation=ex)
        for m in ("p-i", "i-g"):
            both = alone["p-i"].mesh_force(m) + alone["i-g"].mesh_force(m)
            np.testing.assert_allclose(comp.mesh_force[m], np.abs(both), rtol=1e-10)
            power = np.hypot(np.abs(alone["p-i"].mesh_force(m)), np.abs(alone["i-g"].mesh_force(m)))
            assert np.max(np.abs(comp.mesh_force[m] - power) / power) > 1e-3


@pytest.mark.parametrize("n, z_sun, z_ring", [(3, 20, 70), (4, 21, 63)])
def test_planet_phasing_cancels_orders_in_the_runup(n, z_sun, z_ring):
    """Parker & Lin (2004), as tests/test_planetary_phasing.py states it: mesh order h
    moves the sun's centre only if (h Z_s +- 1) / N is whole, and turns it only if
    h Z_s / N is; with a series on every mesh, the run-up's sun bearing force (its
    centre's motion) vanishes at every other order."""
    t = planetary(n, z_sun, z_ring, ring_torsion=None, ste=0.0)  # a star set: the ring turns
    orders = 2 * n
    series = {"amplitude": [1e-6 / h for h in range(1, orders + 1)],
              "phase": [10.0 * h for h in range(1, orders + 1)]}  # fmt: skip
    meshes = [e.name for e in t.elements() if e.kind in ("mesh", "internal_mesh")]
    assert len(meshes) == 2 * n  # the sun's and the ring's meshes of every planet
    for m in meshes:
        t.set(m, "ste_orders", series)
    r = gt.runup(t, input="s.sun", rpm=gt.Sweep(100, 3000, 6), damping=ZETA)
    assert r.orders == tuple(range(1, orders + 1))
    sun = r.bearing_force["s.sun"]
    scale = max(sun[h].max() for h in r.orders)
    for h in r.orders:
        translational = (h * z_sun + 1) % n == 0 or (h * z_sun - 1) % n == 0
        assert (sun[h].max() > 1e-8 * scale) == translational, (h, sun[h].max() / scale)


# --- runout --------------------------------------------------------------------------


def test_runout_ste_is_the_projection_of_the_turning_eccentricity():
    """Derived here: the gear's teeth sit on a centre c(t) = e (cos(beta + s W t),
    sin(beta + s W t)); a translation of the driver by c closes the mesh by n . c (of
    the driven gear by -n . c), so the unloaded deflection moves by -n . c (+n . c):
    its amplitude is e whatever the angles, and its time history as below."""
    e, beta, psi = 2e-5, 35.0, 20.0
    t = pair(bearing={"kx": 1e8, "ky": 1e8}, angle=psi)
    n = np.array([math.cos(math.radians(psi)), math.sin(math.radians(psi))])
    wt = np.linspace(0, 2 * np.pi, 17)
    for body, sign in (("p", -1.0), ("g", 1.0)):
        for s in (1, -1):
            (te,) = runout_ste(t, body, {"eccentricity": e, "angle": beta}, s).values()
            c = e * np.array([np.cos(math.radians(beta) + s * wt),
                              np.sin(math.radians(beta) + s * wt)])  # fmt: skip
            np.testing.assert_allclose(
                (te * np.exp(1j * wt)).real, sign * n @ c, rtol=0, atol=1e-12 * e
            )
            assert abs(te) == pytest.approx(e, rel=1e-12)


def test_runout_of_an_idler_on_its_two_meshes():
    """An idler drives one mesh and is driven by the other: its runout makes TEs
    -e exp(i s (beta - psi2)) and +e exp(i s (beta - psi1)), whose sum has the modulus
    e |exp(-i s psi1) - exp(-i s psi2)| = 2 e |sin((psi1 - psi2) / 2)| (and their
    difference 2 e |cos((psi1 - psi2) / 2)|)."""
    t = gt.GearTrain("idler")
    for g, r in (("p", 0.02), ("i", 0.03), ("g", 0.05)):
        t.add_gear(g, mass=1, inertia=r**2 / 2, base_radius=r, teeth=int(r * 1000),
                   bearing={"kx": 1e8, "ky": 1e8})  # fmt: skip
    psi1, psi2, e, beta = 20.0, 130.0, 1e-5, 60.0
    t.add_mesh("p", "i", stiffness=2e8, angle=psi1)
    t.add_mesh("i", "g", stiffness=2e8, angle=psi2)
    for s in (1, -1):
        te = runout_ste(t, "i", {"eccentricity": e, "angle": beta}, s)
        b = math.radians(beta)
        assert te["p-i"] == pytest.approx(e * np.exp(1j * s * (b - math.radians(psi1))))
        assert te["i-g"] == pytest.approx(-e * np.exp(1j * s * (b - math.radians(psi2))))
        total = abs(te["p-i"] + te["i-g"])
        assert total == pytest.approx(2 * e * abs(math.sin(math.radians(psi1 - psi2) / 2)))
        diff = abs(te["p-i"] - te["i-g"])
        assert diff == pytest.approx(2 * e * abs(math.cos(math.radians(psi1 - psi2) / 2)))


def test_runout_in_the_runup_is_the_closed_form_once_per_revolution():
    e = 2e-5
    t = pair(ste=1e-6)
    t.set("p", "runout", {"eccentricity": e, "angle": 45.0})
    r = gt.runup(t, input="p", rpm=gt.Sweep(600, 6000, 7), orders=(1,), damping=ZETA)
    (comp,) = [c for c in r.components if c.kind == "shaft"]
    assert comp.name == "1x runout p" and comp.meshes == ("p-g",)
    np.testing.assert_allclose(comp.frequency_hz, r.speeds_rpm / 60, rtol=1e-12)
    ref = np.abs(ste_force(r.speeds_rpm / 60, e))
    np.testing.assert_allclose(comp.mesh_force["p-g"], ref, rtol=1e-10)
    np.testing.assert_allclose(r.mesh_force["p-g"]["1x runout p"], ref, rtol=1e-10)
    mesh1 = r.mesh_force["p-g"][1]
    np.testing.assert_allclose(r.mesh_force["p-g"]["total"], np.hypot(ref, mesh1), rtol=1e-12)
    # the wheel's runout turns at a third of the speed (20/60 teeth)
    t.set("p", "runout", None)
    t.set("g", "runout", {"eccentricity": e})
    r = gt.runup(t, input="p", rpm=gt.Sweep(600, 6000, 7), orders=(1,), damping=ZETA)
    (comp,) = [c for c in r.components if c.kind == "shaft"]
    np.testing.assert_allclose(comp.frequency_hz, r.speeds_rpm / 180, rtol=1e-12)
    np.testing.assert_allclose(comp.mesh_force["p-g"], np.abs(ste_force(comp.frequency_hz, e)),
                               rtol=1e-10)  # fmt: skip


# --- torque ripple -------------------------------------------------------------------


def test_torque_ripple_order_is_the_torque_response_at_k_times_shaft_speed():
    t = pair()
    t.set("p", "torque_orders", {"order": [2, 5], "amplitude": [3.0, 0.5], "phase": [0, 40]})
    r = gt.runup(t, input="p", rpm=gt.Sweep(300, 6000, 8), orders=(1,), damping=ZETA)
    comps = {c.name: c for c in r.components if c.kind == "shaft"}
    assert set(comps) == {"2x torque p", "5x torque p"}
    for name, k, T in (("2x torque p", 2, 3.0), ("5x torque p", 5, 0.5)):
        f = k * r.speeds_rpm / 60
        np.testing.assert_allclose(comps[name].frequency_hz, f, rtol=1e-12)
        np.testing.assert_allclose(comps[name].mesh_force["p-g"], np.abs(torque_force(f, T)),
                                   rtol=1e-10)  # fmt: skip
        ex = gt.Excitation(ste=False, friction=False, torque={"p": T})
        fr = gt.frf(t, f, damping=ZETA, excitation=ex)
        np.testing.assert_allclose(comps[name].mesh_force["p-g"], np.abs(fr.mesh_force("p-g")),
                                   rtol=1e-10)  # fmt: skip
    # no STE in the train: the mesh orders are silent
    assert r.mesh_force["p-g"][1].max() == 0


def test_sources_at_one_frequency_add_with_their_phases():
    """A pinion's runout and its motor's 1x torque ripple meet at one frequency: one
    excitation, the complex sum of the two closed forms (not their power sum)."""
    e, T, phi = 1e-5, 2.0, 60.0
    t = pair()
    t.set("p", "runout", {"eccentricity": e, "angle": 0.0})
    t.set("p", "torque_orders", {"order": [1], "amplitude": [T], "phase": [phi]})
    r = gt.runup(t, input="p", rpm=gt.Sweep(600, 6000, 5), orders=(1,), damping=ZETA)
    (comp,) = [c for c in r.components if c.kind == "shaft"]
    assert comp.name == "1x runout p + 1x torque p"
    f = r.speeds_rpm / 60
    (te,) = runout_ste(t, "p", t.body("p")["runout"], 1).values()
    ref = ste_force(f, te) + torque_force(f, T * np.exp(-1j * math.radians(phi)))
    np.testing.assert_allclose(comp.mesh_force["p-g"], np.abs(ref), rtol=1e-10)
    apart = np.hypot(np.abs(ste_force(f, te)), np.abs(torque_force(f, T)))
    assert np.max(np.abs(comp.mesh_force["p-g"] - apart) / apart) > 1e-3
    # driven clockwise, the eccentricity turns the other way: its STE is the one of s = -1
    r = gt.runup(t, input="p", rpm=gt.Sweep(600, 6000, 5), orders=(1,), damping=ZETA, sense=-1)
    (comp,) = [c for c in r.components if c.kind == "shaft"]
    (te,) = runout_ste(t, "p", t.body("p")["runout"], -1).values()
    ref_cw = ste_force(f, te) + torque_force(f, T * np.exp(-1j * math.radians(phi)))
    np.testing.assert_allclose(comp.mesh_force["p-g"], np.abs(ref_cw), rtol=1e-10)
    assert np.max(np.abs(np.abs(ref_cw) - np.abs(ref)) / np.abs(ref)) > 1e-3
    with pytest.raises(ParameterError, match="sense must be"):
        gt.runup(t, input="p", rpm=gt.Sweep(600, 6000, 5), sense=0)


def test_campbell_lines_of_torque_orders_cross_at_the_closed_form_speed():
    t = pair(bearing={"kx": 1e8, "ky": 1e8})
    t.set("g", "torque_orders", {"order": [1, 3], "amplitude": [1.0, 1.0]})
    c = gt.campbell(t, input="p", rpm=gt.Sweep(0, 60000, 11), orders=(1,))
    lines = {ln.name: ln for ln in c.lines if ln.kind == "shaft"}
    assert set(lines) == {"1x p", "1x g", "3x g"}
    assert lines["3x g"].order == 3
    fn = [x for x in c.natural_frequencies_hz[0] if x > 0]
    crossings = [x for x in c.crossings if x.line == "3x g"]
    for x in crossings:  # n* = f_n 60 / (k |n_g / n_p|), |n_g / n_p| = 20/60
        assert x.rpm == pytest.approx(x.frequency_hz * 60 / (3 * 20 / 60), rel=1e-12)
    assert len(crossings) == sum(f * 60 / 1.0 <= 60000 for f in fn)
    d = c.to_dict()
    assert {ln["kind"] for ln in d["lines"]} <= {"shaft", "mesh", "parametric", "combination"}


# --- files and bad input -------------------------------------------------------------


def test_train_file_round_trip(tmp_path):
    t = pair(bearing={"kx": 1e8, "ky": 1e8},
             ste_orders={"amplitude": [1e-6, 3e-7], "phase": [0.0, 30.0]})  # fmt: skip
    t.set("p", "runout", {"eccentricity": 2e-5, "angle": 15.0})
    t.set("g", "torque_orders", {"order": [2, 4], "amplitude": [5.0, 1.0]})
    t.add_inertia("motor", inertia=0.01, torque_orders={"order": [6], "amplitude": [2.0]})
    t.add_shaft("motor", "p", stiffness=1e4)
    text = gt.dumps(t)
    assert "ste_orders = {" in text and "runout = {" in text and "torque_orders = {" in text
    back = gt.loads(text)
    assert gt.dumps(back) == text
    assert back.element("p-g").attrs["ste_orders"] == {"amplitude": [1e-6, 3e-7],
                                                        "phase": [0.0, 30.0]}  # fmt: skip
    assert back.body("g")["torque_orders"]["phase"] == [0.0, 0.0]
    a = gt.runup(t, input="motor", rpm=gt.Sweep(100, 3000, 4))
    b = gt.runup(back, input="motor", rpm=gt.Sweep(100, 3000, 4))
    for c, per in a.mesh_force.items():
        for key, v in per.items():
            np.testing.assert_array_equal(v, b.mesh_force[c][key])
    path = tmp_path / "t.toml"
    gt.save(t, path)
    assert gt.dumps(gt.load(path)) == text


@pytest.mark.parametrize(
    "where, table, value, words",
    [
        ("mesh", "ste_orders", {"amplitude": [1e-6, -1e-7]}, ["'p-g'", "ste_orders.amplitude[1]"]),
        ("mesh", "ste_orders", {"amplitude": [1e-6], "phase": [0, 1]}, ["'p-g'", "phase"]),
        ("mesh", "ste_orders", {"phase": [0.0]}, ["'p-g'", "ste_orders.amplitude"]),
        ("mesh", "ste_orders", {"amplitude": []}, ["'p-g'", "ste_orders.amplitude"]),
        ("mesh", "ste_orders", {"amplitude": [1e-6], "lag": [1]}, ["'p-g'", "lag"]),
        ("mesh", "ste_orders", [1e-6], ["'p-g'", "ste_orders"]),
        ("gear", "runout", {"eccentricity": -1e-5}, ["'p'", "runout.eccentricity"]),
        ("gear", "runout", {"angle": 3.0}, ["'p'", "runout.eccentricity"]),
        ("gear", "runout", {"eccentricity": 1e-5, "angle": "x"}, ["'p'", "runout.angle"]),
        ("gear", "torque_orders", {"order": [2.5], "amplitude": [1.0]}, ["'p'", "order[0]"]),
        ("gear", "torque_orders", {"order": [0], "amplitude": [1.0]}, ["'p'", "order[0]"]),
        ("gear", "torque_orders", {"order": [-2], "amplitude": [1.0]}, ["'p'", "order[0]"]),
        ("gear", "torque_orders", {"order": [True], "amplitude": [1.0]}, ["'p'", "order[0]"]),
        ("gear", "torque_orders", {"order": [2, 2], "amplitude": [1, 1]}, ["'p'", "twice"]),
        ("gear", "torque_orders", {"order": [2, 3], "amplitude": [1.0]}, ["'p'", "amplitude"]),
        ("gear", "torque_orders", {"order": [2], "amplitude": [-1.0]}, ["'p'", "amplitude[0]"]),
        ("gear", "torque_orders", {"order": [2], "amplitude": [1], "phase": []}, ["'p'", "phase"]),
    ],
)
def test_bad_tables_name_the_component_and_key(where, table, value, words):
    t = pair()
    with pytest.raises(ParameterError) as err:
        t.set("p-g" if where == "mesh" else "p", table, value)
    for w in words:
        assert w in str(err.value), str(err.value)


def test_a_series_with_a_flat_ste_is_refused():
    with pytest.raises(ParameterError, match=r"mesh 'p-g'.*ste = 1e-06 together with ste_orders"):
        pair(ste=1e-6, ste_orders={"amplitude": [1e-6]})
    t = pair(ste_orders={"amplitude": [1e-6]})
    t.set("p-g", "ste", 2e-6)  # set after the series: refused where the series is read
    with pytest.raises(ParameterError, match=r"mesh 'p-g'.*not both"):
        gt.frf(t, F)


def test_train_file_errors_name_the_table():
    text = gt.dumps(pair(ste_orders={"amplitude": [1e-6]})).replace("1e-06", "-1e-06")
    with pytest.raises(GearTrainError, match=r"meshes.*ste_orders\.amplitude\[0\]"):
        gt.loads(text)


def test_an_asked_order_no_ste_reaches_is_warned_of_and_is_zero():
    """An order the user asks for at which no mesh's STE acts (past its series, or a
    hunting order of a mesh without pitch deviations) gives zero components, and says so
    once, naming those orders; the orders the series has are the closed form there. A
    train without any STE, run for its shaft sources, is not warned of its mesh orders."""
    from fractions import Fraction

    t = pair(ste_orders={"amplitude": [1e-6, 0.0, 3e-7]})
    rpm = gt.Sweep(300, 3000, 4)
    with pytest.warns(GearTrainWarning, match=r"order\(s\) 2, 1/3, 5 .* are zero") as got:
        r = gt.runup(t, input="p", rpm=rpm, orders=(1, 2, Fraction(1, 3), 3, 5), damping=ZETA)
    assert len(got) == 1
    for comp in r.components:
        force = comp.mesh_force["p-g"]
        if comp.order in (2, Fraction(1, 3), 5):
            assert np.all(force == 0.0)
        else:
            eps = 1e-6 if comp.order == 1 else 3e-7
            ref = np.abs(ste_force(comp.frequency_hz, eps))
            np.testing.assert_allclose(force, ref, rtol=1e-9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        gt.runup(t, input="p", rpm=rpm, damping=ZETA)  # the default orders: the series'
        q = pair()
        q.set("p", "torque_orders", {"order": [1], "amplitude": [1.0]})
        gt.runup(q, input="p", rpm=rpm, orders=(1,), damping=ZETA)


def test_the_time_varying_runup_reads_only_lines_the_periodic_state_has():
    """The time-varying run-up read an order's force at the periodic state's NEAREST
    line: order 12/23 (no line: no class of it was solved) reported the 1x line's force
    and the total counted it twice. Now such an order is zeros with the warning, and the
    total is the 1x run's alone. A whole order without STE (past a one-term series) is
    the parametric line other orders drive there: gt.periodic's, and not warned of."""
    from fractions import Fraction
    from pathlib import Path

    t = gt.load(Path(__file__).resolve().parent.parent / "examples/spur_pair_whine.toml")
    kw = dict(input="p", rpm=[500.0, 1750.0], damping=0.02, time_varying=True)
    one = gt.runup(t, orders=(1,), **kw)
    with pytest.warns(GearTrainWarning, match=r"order\(s\) 12/23 .* are zero"):
        both = gt.runup(t, orders=(Fraction(12, 23), 1), **kw)
    by = {c.order: c.mesh_force["p-g"] for c in both.components}
    assert np.all(by[Fraction(12, 23)] == 0)
    np.testing.assert_array_equal(by[1], one.components[0].mesh_force["p-g"])
    np.testing.assert_array_equal(both.mesh_force["p-g"]["total"], one.mesh_force["p-g"]["total"])

    t.set("p-g", "ste", 0.0)
    t.set("p-g", "ste_orders", {"amplitude": [1e-6]})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = gt.runup(t, orders=(1, 2), **kw)
    second = next(c for c in r.components if c.order == 2).mesh_force["p-g"]
    for i, n in enumerate(kw["rpm"]):
        p = gt.periodic(t, "p", n, damping=0.02)
        j = int(np.argmin(np.abs(p.frequency_hz - 2 * 23 * n / 60)))
        lines = np.abs(p.mesh_force("p-g"))  # two truncations, each within 1e-6 of the largest
        assert second[i] == pytest.approx(lines[j], abs=1e-6 * lines.max())
        assert second[i] > 1e-3 * next(c for c in r.components if c.order == 1).mesh_force["p-g"][i]
