"""gt.frf driven by a body's unbalance (``Excitation(unbalance=BODY)``): the frequency
axis is the body's own 1x, ``Omega = 2 pi f``. Independent sources: the Jeffcott rotor's
closed form, the run-up's 1x unbalance component (a second path through the shaft-order
sources) at each speed, and the CLI."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis.excitation import Excitation
from geartrain.errors import ParameterError, TopologyError

M_DISK, J_P, I_D = 12.0, 0.09, 0.05  # kg, kg m^2
K_R, K_Z, K_T = 4e6, 9e6, 2.5e5  # N/m, N/m, N m/rad
J_M, K_S = 0.02, 3e4  # the motor's inertia, kg m^2, and its shaft's stiffness, N m/rad
ME = 5e-6  # kg m: 5 g mm


def disk_train(dim="2d", **extra):
    """A Jeffcott disk on isotropic bearings, driven by a motor through a shaft."""
    t = gt.GearTrain("jeffcott disk", dimension=dim)
    bearing = {"kx": K_R, "ky": K_R}
    if dim == "3d":
        bearing |= {"kz": K_Z, "ktx": K_T, "kty": K_T}
        extra.setdefault("diametral_inertia", I_D)
    t.add_gear("d", mass=M_DISK, inertia=J_P, base_radius=0.1, bearing=bearing,
               unbalance="5 g mm", unbalance_phase=30.0, **extra)  # fmt: skip
    t.add_inertia("motor", inertia=J_M)
    t.add_shaft("motor", "d", stiffness=K_S)
    return t


@pytest.mark.parametrize("dim", ["2d", "3d"])
@pytest.mark.parametrize("sense", [1, -1])
def test_unbalance_frf_is_the_jeffcott_closed_form(dim, sense):
    t = disk_train(dim)
    f = np.geomspace(5.0, 200.0, 60)
    zeta = 0.02
    r = gt.frf(t, f, damping=zeta, excitation=Excitation.unbalance_only("d", sense))
    W = 2 * np.pi * f
    x = (ME * W**2 * np.exp(1j * sense * math.radians(30.0))
         / (K_R - M_DISK * W**2 + 2j * zeta * math.sqrt(K_R * M_DISK) * W))  # fmt: skip
    Fx, Fy = r.bearing_force("d", "x"), r.bearing_force("d", "y")
    np.testing.assert_allclose(np.abs(Fx), K_R * np.abs(x), rtol=1e-9)
    np.testing.assert_allclose(Fy, -1j * sense * Fx, rtol=1e-9)  # a forward circular force
    ratio = Fx / (K_R * x)  # the phase, up to the bearing's sign convention
    np.testing.assert_allclose(ratio, ratio[0], rtol=1e-9)
    assert abs(abs(ratio[0].real) - 1) < 1e-9
    np.testing.assert_allclose(r.displacement("d.x"), x, rtol=1e-9)


def overhung(**extra):
    """A disk on the tip of a cantilever (translation and tilt coupled, so the run-up's
    gyroscopic terms change its unbalance response)."""
    EI, L = 3e4, 0.3
    kb = np.zeros((5, 5))
    kb[np.ix_([0, 4], [0, 4])] = EI / L**3 * np.array([[12, -6 * L], [-6 * L, 4 * L * L]])
    kb[np.ix_([1, 3], [1, 3])] = EI / L**3 * np.array([[12, 6 * L], [6 * L, 4 * L * L]])
    kb[2, 2] = 1e7
    t = gt.GearTrain("overhung", dimension="3d")
    t.add_gear("d", mass=M_DISK, inertia=J_P, base_radius=0.1, diametral_inertia=I_D,
               unbalance=ME, unbalance_phase=-50.0, **extra)  # fmt: skip
    t.add_bearing("d", matrix=kb.tolist(), damping_matrix=np.diag([40.0, 40, 0, 0, 0]).tolist())
    t.add_inertia("motor", inertia=J_M)
    t.add_shaft("motor", "d", stiffness=K_S)
    return t


@pytest.mark.parametrize("sense", [1, -1])
def test_unbalance_frf_equals_the_runups_1x_component_at_each_speed(sense):
    # a planar disk: one FRF over every speed's 1x frequency
    t = disk_train("2d")
    rpm = np.linspace(200.0, 9000.0, 30)
    ru = gt.runup(t, input="motor", rpm=rpm, damping=0.02, sense=sense)
    (c,) = ru.components
    r = gt.frf(t, c.frequency_hz, damping=0.02,
               excitation=Excitation.unbalance_only("d", sense))  # fmt: skip
    for j, part in enumerate("xy"):
        F = c.bearing_phasors["d"][:, j]
        np.testing.assert_allclose(r.bearing_force("d", part), F, rtol=1e-12, atol=0)
    # a 3-D overhung disk at speed (gyroscopic): gt.frf at each speed, the body turning
    # in the run-up's sense
    t = overhung()
    rpm = np.array([1500.0, 4000.0, 9000.0])
    ru = gt.runup(t, input="motor", rpm=rpm, damping="element", sense=sense)
    (c,) = ru.components
    for i, n in enumerate(rpm):
        r = gt.frf(t, [c.frequency_hz[i]], damping="element", input="motor", rpm=sense * n,
                   excitation=Excitation.unbalance_only("d", sense))  # fmt: skip
        for j, part in enumerate("xy"):
            F = c.bearing_phasors["d"][i, j]
            assert abs(r.bearing_force("d", part)[0] - F) <= 1e-12 * abs(F)
        # the bearing's moments (the tilt the cantilever couples to x, y) agree too
        for q, part in (("mx", "x"), ("my", "y")):
            M = r.values[0, r.outputs.index(("bearing_moment", "d", part))]
            assert abs(M) > 1e-6 * abs(F)  # (coupled: the comparison can fail)
            assert abs(M - c.bearing_phasors_3d["d"][q][i]) <= 1e-12 * abs(M)
        # an in-plane unbalance on a spur disk loads no axial coordinate (symmetry)
        assert r.values[0, r.outputs.index(("bearing_force", "d", "z"))] == 0


def test_unbalance_adds_to_the_ste_and_bad_requests_are_refused():
    t = disk_train("2d")
    f = np.geomspace(5.0, 200.0, 20)
    alone = gt.frf(t, f, excitation=Excitation.unbalance_only("d"))
    # a disk without teeth: the default excitation adds nothing beside the unbalance
    both = gt.frf(t, f, excitation=Excitation(unbalance="d", friction=False))
    np.testing.assert_array_equal(both.bearing_force("d", "x"), alone.bearing_force("d", "x"))
    # with teeth: the unbalance adds to the STE's response (superposition, complex)
    c = gt.load("examples/model_c_teeth.toml")
    c.set("p1", "unbalance", "5 g mm")
    fc = np.geomspace(50.0, 8000.0, 40)
    sum_ = gt.frf(c, fc, excitation=Excitation(unbalance="p1"))
    ste = gt.frf(c, fc, excitation=Excitation())
    unb = gt.frf(c, fc, excitation=Excitation.unbalance_only("p1"))
    assert np.abs(unb.values).max() > 1e-3 * np.abs(ste.values).max()  # both matter
    scale = np.maximum(np.abs(ste.values).max(axis=0), np.abs(unb.values).max(axis=0))
    # (1e-10: the free driver's rotation near the rigid-body mode cancels to 6.8e-12)
    assert np.all(np.abs(sum_.values - ste.values - unb.values) <= 1e-10 * scale)
    with pytest.raises(TopologyError, match="'nope'"):
        gt.frf(t, f, excitation=Excitation.unbalance_only("nope"))
    with pytest.raises(ParameterError, match=r"'motor'.*unbalance"):
        gt.frf(t, f, excitation=Excitation.unbalance_only("motor"))
    with pytest.raises(ParameterError, match="unbalance_sense"):
        Excitation(unbalance="d", unbalance_sense=2)
    with pytest.raises(ParameterError, match="unbalance must be"):
        Excitation(unbalance=3)
    # an array sense raised numpy's ambiguous-truth ValueError, not naming the field
    for bad in (np.array([1, 1]), np.array([1]), "1", None):
        with pytest.raises(ParameterError, match="unbalance_sense"):
            Excitation(unbalance="d", unbalance_sense=bad)
    assert Excitation(unbalance="d", unbalance_sense=np.int64(-1)).unbalance_sense == -1
    # a repeated body was refused only at solve time, as a force 'beside' its own unbalance
    for bodies in (("d", "d"), ["d", "motor", "d"]):
        with pytest.raises(ParameterError, match=r"unbalance names body 'd' more than once"):
            Excitation(unbalance=bodies)
    with pytest.raises(ParameterError, match="beside the unbalance"):
        gt.frf(t, f, excitation=Excitation(unbalance="d", force={"d.x": 1.0}))


def test_cli_frf_takes_an_unbalance(tmp_path):
    t = disk_train("2d")
    path = tmp_path / "disk.toml"
    gt.save(t, path)
    run = [sys.executable, "-m", "geartrain", "frf", str(path), "--fmin", "5", "--fmax",
           "200", "--points", "7", "--damping", "0.02", "--unbalance", "d", "--json"]  # fmt: skip
    out = subprocess.run(run, capture_output=True, text=True, check=True)
    d = json.loads(out.stdout)
    r = gt.frf(t, (5.0, 200.0, 7), damping=0.02, excitation=Excitation.unbalance_only("d"))
    got = d["bearing_force"]["d"]["x"] if "bearing_force" in d else None
    assert got is not None
    np.testing.assert_allclose(got, np.abs(r.bearing_force("d", "x")), rtol=1e-12)
    bad = subprocess.run(run[:-3] + ["--unbalance", "motor"], capture_output=True, text=True)
    assert bad.returncode == 2 and "geartrain: error:" in bad.stderr and "motor" in bad.stderr


def test_cli_frf_refuses_unbalance_flags_it_would_ignore(tmp_path, capsys):
    # an empty --unbalance was falsy and ran the STE response instead; --unbalance-sense
    # without --unbalance, and --harmonic beside it (the body's own 1x, no mesh order),
    # were dropped unseen
    from geartrain.cli import main

    t = disk_train("2d")
    path = tmp_path / "disk.toml"
    gt.save(t, path)
    run = ["frf", str(path), "--fmin", "5", "--fmax", "200", "--points", "7", "--json"]
    for extra, flag in [
        (["--unbalance", ""], "--unbalance"),
        (["--unbalance", "  "], "--unbalance"),
        (["--unbalance-sense", "-1"], "--unbalance-sense"),
        (["--unbalance", "d", "--harmonic", "2"], "--harmonic"),
    ]:
        assert main([*run, *extra]) == 2, extra
        err = capsys.readouterr().err
        assert err.startswith("geartrain: error: frf:") and flag in err, (extra, err)
    # the sense still reaches the response when --unbalance is given: F_y = -i s F_x,
    # so y leads x by 90 degrees turning clockwise (s = -1), a phase the magnitudes hide
    csv = tmp_path / "out.csv"
    assert main([*run[:-1], "--unbalance", "d", "--unbalance-sense", "-1", "--csv", str(csv)]) == 0
    capsys.readouterr()
    rows = np.genfromtxt(csv, delimiter=",", names=True)
    lead = rows["bearing_forcedyphase_deg"] - rows["bearing_forcedxphase_deg"]
    np.testing.assert_allclose((lead + 180.0) % 360.0 - 180.0, 90.0, atol=1e-9)


def test_time_domain_stages_refuse_an_unbalance_they_would_leave_out():
    t = gt.GearTrain("pair")
    t.add_gear("p", mass=1.0, inertia=1e-3, base_radius=0.03, teeth=20,
               bearing={"kx": 1e8, "ky": 1e8}, unbalance="5 g mm")  # fmt: skip
    t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, teeth=40, bearing="rigid")
    t.add_mesh("p", "g", stiffness=2e8, ste=1e-6,
               variation={"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})  # fmt: skip
    exc = Excitation(unbalance="p")
    with pytest.raises(ParameterError, match=r"unbalance \(p\)"):
        gt.periodic(t, input="p", rpm=3000, excitation=exc)
    with pytest.raises(ParameterError, match=r"unbalance \(p\)"):
        gt.simulate(t, 0.01, input="p", rpm=3000, excitation=exc)


def test_time_domain_stages_refuse_a_dof_force_they_would_leave_out():
    # Excitation(force=) on a DOF was dropped unseen by both (the periodic state of Model C
    # with 1e3 N m on driver.theta equalled the one without it, to the last bit)
    t = gt.load("examples/model_c_teeth.toml")
    exc = Excitation(force={"driver.theta": 1e3})
    with pytest.raises(ParameterError, match=r"force on 'driver.theta'"):
        gt.periodic(t, input="driver", rpm=1500, excitation=exc)
    with pytest.raises(ParameterError, match=r"force on 'driver.theta'"):
        gt.simulate(t, 0.01, input="driver", rpm=1500, excitation=exc)
