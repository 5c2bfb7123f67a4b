"""Campbell diagrams, run-ups and unbalance of 3-D trains (issue 27, item 5).

Independent sources: the planar train's own Campbell diagram and run-up (the planar
limit: a 3-D train whose out-of-plane coordinates are held is the planar one);
Friswell et al. (2010) Example 5.9.1 at 4000 rpm (as ROSS pins it) and the stand-alone
rotor's first-order eigenproblem (:mod:`geartrain.numeric.rotor`, a second assembly and
solver); the closed form of a rigid disk with gyroscopic coupling on isotropic
supports; a direct solve of ``(K - w^2 M + i w (C + Omega G)) q = F`` built here; the
Jeffcott rotor's closed-form unbalance response."""

import json
import math
import tomllib
import warnings
from pathlib import Path

import numpy as np
import pytest
from planar_limit import held_3d

import geartrain as gt
from geartrain.numeric import rotor
from geartrain.numeric.assembly import prepare
from geartrain.quantities.beams import parse_beams

EXAMPLES = Path(__file__).parents[1] / "examples"
FRISWELL = EXAMPLES / "friswell_rotor.toml"
#: Friswell et al. (2010) Example 5.9.1 at 4000 rpm, rad/s (ROSS's test_examples.py).
BOOK_4000 = [85.39, 87.80, 251.78, 294.71, 600.18, 827.08]


PLANAR = [("model_c", "driver"), ("star.toml", "motor"), ("two_stage_design.toml", None)]


def _planar(name):
    return getattr(gt.models, name)() if not name.endswith(".toml") else gt.load(EXAMPLES / name)


def _input(train, given):
    return given or next(b for b in train.bodies if "theta" in train.coords(b))


# ---------------------------------------------------------------- Campbell, planar limit
@pytest.mark.parametrize("name, inp", PLANAR, ids=[n for n, _ in PLANAR])
def test_campbell_planar_limit_equals_the_planar_diagram(name, inp):
    planar = _planar(name)
    held = held_3d(planar)
    inp = _input(planar, inp)
    rpm = gt.Sweep(0.0, 8000.0, 41)
    c2 = gt.campbell(planar, input=inp, rpm=rpm, combination=True)
    c3 = gt.campbell(held, input=inp, rpm=rpm, combination=True)
    f2, f3 = c2.natural_frequencies_hz, c3.natural_frequencies_hz
    np.testing.assert_allclose(f3, f2, rtol=1e-9, atol=1e-9 * f2.max())
    assert [ln.name for ln in c3.lines] == [ln.name for ln in c2.lines]
    assert not c3.gyroscopic and not c3.spinning  # the held tilts take no gyroscopic term
    assert len(c3.crossings) == len(c2.crossings) > 0
    for a, b in zip(c2.crossings, c3.crossings):
        assert (b.line, b.mode) == (a.line, a.mode)
        assert b.rpm == pytest.approx(a.rpm, rel=1e-9)
        assert b.frequency_hz == pytest.approx(a.frequency_hz, rel=1e-9)
        assert b.energy_fraction == pytest.approx(a.energy_fraction, abs=1e-9)


# ---------------------------------------------------------------- Friswell's rotor
@pytest.fixture(scope="module")
def friswell():
    return gt.load(FRISWELL)


def _standalone(t):
    """The stand-alone rotor of the same shaft, disks and bearings (tests/test_beam_train)."""
    doc = {"beams": {"s": dict(t.graph.graph["beams"]["s"])}, "disks": {}}
    for d, at in (("d1", "s.n2"), ("d2", "s.n4")):
        a = t.body(d)
        doc["disks"][d] = {"at": at, "mass": a["mass"], "inertia": a["inertia"],
                           "diametral_inertia": a["diametral_inertia"]}  # fmt: skip
    beams, disks = parse_beams(doc)
    sup = [rotor.Support("s.n0", np.diag([1e6, 1e6, 1e7, 0, 0, 0]), np.zeros((6, 6))),
           rotor.Support.isotropic("s.n6", 1e6)]  # fmt: skip
    return rotor.assemble(beams, disks.values(), sup)


def test_friswell_campbell_equals_modes_at_speed_and_the_book(friswell):
    speeds = np.linspace(0.0, 4000.0, 11)
    c = gt.campbell(friswell, input="s", rpm=speeds)
    assert c.gyroscopic and c.input == "s.n0"
    assert set(c.spinning) == set(friswell.bodies)  # every node and disk spins at 1x
    at = gt.modes_at_speed(friswell, input="s", rpm=4000)
    np.testing.assert_allclose(c.natural_frequencies_hz[-1], at.frequencies_hz, rtol=1e-10,
                               atol=1e-12)  # fmt: skip
    # the book's whirl frequencies at 4000 rpm, each within its printed digits
    w = c.natural_frequencies_hz[-1] * 2 * np.pi
    for book in BOOK_4000:
        assert np.min(np.abs(w - book)) <= 0.0051, book
    # at every speed: the stand-alone rotor's state eigenproblem (a second solver)
    ref_rotor = _standalone(friswell)
    for i, n in enumerate(speeds):
        ref = rotor.whirl(ref_rotor, n * np.pi / 30).wn
        ref = np.sort(ref[ref > 1e-3])[:12]
        ours = c.natural_frequencies_hz[i] * 2 * np.pi
        np.testing.assert_allclose(np.sort(ours[ours > 0])[:12], ref, rtol=1e-8)


def test_friswell_crossings_are_where_the_whirl_meets_the_shaft_speed(friswell):
    c = gt.campbell(friswell, input="s", rpm=gt.Sweep(0.0, 4000.0, 81))
    whirls = [x for x in c.crossings if x.line == "1x s.n0" and "whirl" in x.label]
    labels = {x.label for x in whirls}
    assert "bending of s.n6 (backward whirl)" in labels
    assert "bending of s.n6 (forward whirl)" in labels
    for x in whirls:
        # a second method: the modes solved at the crossing speed have a mode there
        at = gt.modes_at_speed(friswell, input="s", rpm=x.rpm)
        f = at.frequencies_hz[x.mode - 1]
        assert f == pytest.approx(x.rpm / 60.0, rel=2e-4)
        assert x.label.endswith(f"({at.direction[x.mode - 1]} whirl)")


def test_cli_campbell_json_of_friswell_rotor(capsys):
    from geartrain.cli import main

    assert main(["campbell", str(FRISWELL), "--input", "s", "--rpm", "0:4000:21", "--json"]) in (
        0,
        None,
    )
    d = json.loads(capsys.readouterr().out)
    assert d["gyroscopic"] is True and d["spinning_rpm"]["d2"] == pytest.approx(1.0)
    w = np.array(d["natural_frequencies_hz"][-1]) * 2 * np.pi
    assert np.min(np.abs(w - BOOK_4000[0])) <= 0.0051
    assert any("whirl" in x["label"] for x in d["crossings"])


# ---------------------------------------------------------------- a rigid disk, closed form
M_DISK, J_P, I_D = 12.0, 0.09, 0.05  # kg, kg m^2 (I_p > I_d: a thin disk)
K_R, K_Z, K_T = 4e6, 9e6, 2.5e5  # N/m, N/m, N m/rad
J_M, K_S = 0.02, 3e4  # the motor's inertia, kg m^2, and its shaft's stiffness, N m/rad


def disk_train(dim="3d", **extra):
    t = gt.GearTrain("jeffcott disk", dimension=dim)
    bearing = {"kx": K_R, "ky": K_R}
    if dim == "3d":
        bearing |= {"kz": K_Z, "ktx": K_T, "kty": K_T}
        extra.setdefault("diametral_inertia", I_D)
    t.add_gear("d", mass=M_DISK, inertia=J_P, base_radius=0.1, bearing=bearing, **extra)
    t.add_inertia("motor", inertia=J_M)  # its drive, through a torsional shaft
    t.add_shaft("motor", "d", stiffness=K_S)
    return t


def tilting(omega):
    """Forward and backward whirl of a rigid disk (I_p, I_d) on a tilting stiffness
    k_t: I_d w^2 -+ I_p Omega w - k_t = 0."""
    root = np.sqrt((J_P * omega) ** 2 + 4 * I_D * K_T)
    return (J_P * omega + root) / (2 * I_D), (-J_P * omega + root) / (2 * I_D)


def test_disk_whirl_frequencies_follow_the_closed_form():
    speeds = np.linspace(0.0, 30000.0, 61)
    c = gt.campbell(disk_train(), input="motor", rpm=speeds)
    assert c.gyroscopic
    W = speeds * np.pi / 30
    fwd, bwd = tilting(W)
    rest = np.full_like(W, math.sqrt(K_R / M_DISK))
    twist = math.sqrt(K_S * (1 / J_M + 1 / J_P)) + 0 * W
    axial = np.sqrt(K_Z / M_DISK) + 0 * W
    expected = np.sort(np.stack([0 * W, twist, axial, rest, rest, fwd, bwd], axis=1), axis=1)
    np.testing.assert_allclose(c.natural_frequencies_hz * 2 * np.pi, expected, rtol=1e-9,
                               atol=1e-9)  # fmt: skip
    # which is which: the upper tilting branch whirls forward
    at = gt.modes_at_speed(disk_train(), input="motor", rpm=20000.0)
    f, b = tilting(20000.0 * np.pi / 30)
    i_f, i_b = np.argmin(np.abs(at.omega - f)), np.argmin(np.abs(at.omega - b))
    assert (at.direction[i_f], at.direction[i_b]) == ("forward", "backward")
    # spinning clockwise (a negative speed) turns forward to the clockwise sense
    back = gt.modes_at_speed(disk_train(), input="motor", rpm=-20000.0)
    np.testing.assert_allclose(back.omega, at.omega, rtol=1e-12)
    assert (back.direction[i_f], back.direction[i_b]) == ("forward", "backward")
    # the synchronous (1x) line meets the backward branch where
    # (I_d + I_p) Omega^2 = k_t; the forward branch never (I_p > I_d)
    n_star = math.sqrt(K_T / (I_D + J_P)) * 30 / math.pi
    hits = [x for x in c.crossings if x.line == "1x d" and "whirl" in x.label]
    assert [x.label for x in hits] == ["tilting, d (backward whirl)"]
    assert hits[0].rpm == pytest.approx(n_star, rel=1e-4)  # (sampled every 500 rpm)
    # the torsional mode it passed keeps its own label (by shape, not by index)
    twist_hz = math.sqrt(K_S * (1 / J_M + 1 / J_P)) / (2 * math.pi)
    (tw,) = [x for x in c.crossings if x.label.startswith("torsional")]
    assert tw.rpm == pytest.approx(60 * twist_hz, rel=1e-9)


# ---------------------------------------------------------------- run-up, planar limit
RUNUP = [("model_c_teeth.toml", None), ("star.toml", "motor")]


@pytest.mark.parametrize("name, inp", RUNUP, ids=[n for n, _ in RUNUP])
def test_runup_planar_limit_equals_the_planar_runup(name, inp):
    planar = _planar(name)
    held = held_3d(planar)
    inp = _input(planar, inp)
    rpm = gt.Sweep(100.0, 8000.0, 40)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", gt.GearTrainWarning)
        r2, r3 = gt.runup(planar, input=inp, rpm=rpm), gt.runup(held, input=inp, rpm=rpm)
    for attr in ("mesh_force", "bearing_force"):
        a, b = getattr(r2, attr), getattr(r3, attr)
        assert a.keys() == b.keys() and a
        top = max(np.max(per["total"]) for per in a.values())
        for c, per in a.items():
            assert per.keys() == b[c].keys()
            for k in per:
                np.testing.assert_allclose(b[c][k], per[k], rtol=0, atol=1e-9 * top)


# ---------------------------------------------------------------- unbalance, Jeffcott rotor
ME = 5e-6  # kg m: 5 g mm


@pytest.mark.parametrize("dim", ["2d", "3d"])
@pytest.mark.parametrize("sense", [1, -1])
def test_jeffcott_unbalance_response_is_the_closed_form(dim, sense):
    t = disk_train(dim, unbalance="5 g mm", unbalance_phase=30.0)
    rpm = np.linspace(200.0, 9000.0, 45)
    zeta = 0.02
    r = gt.runup(t, input="motor", rpm=rpm, damping=zeta, sense=sense)
    (c,) = r.components
    assert (c.name, c.kind, c.order) == ("1x unbalance d", "shaft", 1)
    assert r.orders == () and list(r.bearing_force["d"]) == ["1x unbalance d", "total"]
    W = rpm * np.pi / 30
    np.testing.assert_allclose(c.frequency_hz, rpm / 60, rtol=1e-12)
    # modal damping of the translation mode: c = 2 zeta sqrt(k M)
    x = (
        ME
        * W**2
        * np.exp(1j * sense * math.radians(30.0))
        / (K_R - M_DISK * W**2 + 2j * zeta * math.sqrt(K_R * M_DISK) * W)
    )
    F = c.bearing_phasors["d"]  # the bearing's force k x (its spring, no dashpot)
    np.testing.assert_allclose(np.abs(F[:, 0]), K_R * np.abs(x), rtol=1e-9)
    np.testing.assert_allclose(np.abs(F[:, 1]), K_R * np.abs(x), rtol=1e-9)
    # circular whirl in the rotor's own sense: y lags x by 90 degrees turning
    # counter-clockwise (x = cos, y = sin), leads it turning clockwise
    np.testing.assert_allclose(F[:, 1], -1j * sense * F[:, 0], rtol=1e-9)
    # the phase: the unbalance's angle at t = 0 and the closed form's lag, up to the
    # bearing's sign convention (one sign for every speed)
    ratio = F[:, 0] / (K_R * x)
    np.testing.assert_allclose(ratio, ratio[0], rtol=1e-9)
    assert abs(abs(ratio[0].real) - 1) < 1e-9
    np.testing.assert_allclose(r.bearing_force["d"]["total"], np.abs(K_R * x) * math.sqrt(2),
                               rtol=1e-9)  # fmt: skip


def test_unbalance_of_an_overhung_disk_at_speed_is_a_direct_solve():
    """A disk on the tip of a cantilever (translation and tilt coupled, so its
    gyroscopic terms change the unbalance response): the run-up against
    ``(K - w^2 M + i w (C + Omega G)) q = F`` written out here from the closed forms."""
    EI, L, c = 3e4, 0.3, 40.0
    kb = np.zeros((5, 5))  # x, y, z, theta_x, theta_y: slope dx/dz = theta_y, dy/dz = -theta_x
    kb[np.ix_([0, 4], [0, 4])] = EI / L**3 * np.array([[12, -6 * L], [-6 * L, 4 * L * L]])
    kb[np.ix_([1, 3], [1, 3])] = EI / L**3 * np.array([[12, 6 * L], [6 * L, 4 * L * L]])
    kb[2, 2] = 1e7
    cb = np.diag([c, c, 0, 0, 0.0])
    t = gt.GearTrain("overhung", dimension="3d")
    t.add_gear("d", mass=M_DISK, inertia=J_P, base_radius=0.1, diametral_inertia=I_D,
               unbalance=ME)  # fmt: skip
    t.add_bearing("d", matrix=kb.tolist(), damping_matrix=cb.tolist())
    t.add_inertia("motor", inertia=J_M)
    t.add_shaft("motor", "d", stiffness=K_S)
    rpm = np.array([1500.0, 4000.0, 9000.0])
    r = gt.runup(t, input="motor", rpm=rpm, damping="element")
    (comp,) = r.components
    F = comp.bearing_phasors["d"]
    dofs = prepare(t).dofs
    i = {d: dofs.index(d) for d in dofs}
    n = len(dofs)
    M, K, C, G = (np.zeros((n, n)) for _ in range(4))
    body = [i[f"d.{q}"] for q in ("x", "y", "z", "theta_x", "theta_y")]
    K[np.ix_(body, body)] = kb
    C[np.ix_(body, body)] = cb
    for q, v in (("x", M_DISK), ("y", M_DISK), ("z", M_DISK), ("theta_x", I_D),
                 ("theta_y", I_D), ("theta", J_P)):  # fmt: skip
        M[i[f"d.{q}"], i[f"d.{q}"]] = v
    M[i["motor.theta"], i["motor.theta"]] = J_M
    a, b = i["d.theta"], i["motor.theta"]
    K[np.ix_([a, b], [a, b])] += K_S * np.array([[1, -1], [-1, 1]])
    G[i["d.theta_x"], i["d.theta_y"]], G[i["d.theta_y"], i["d.theta_x"]] = J_P, -J_P
    for row, n_rpm in enumerate(rpm):
        W = n_rpm * np.pi / 30
        f = np.zeros(n, complex)
        f[i["d.x"]], f[i["d.y"]] = ME * W**2, -1j * ME * W**2
        q = np.linalg.solve(K - W**2 * M + 1j * W * (C + W * G), f)
        force = kb @ q[body] + 1j * W * cb @ q[body]
        np.testing.assert_allclose(np.abs(F[row]), np.abs(force[:2]), rtol=1e-9)
        np.testing.assert_allclose(F[row, 1] / F[row, 0], force[1] / force[0], rtol=1e-9)
    # and the gyroscopic terms matter here: without them the answer differs
    W = rpm[-1] * np.pi / 30
    f = np.zeros(n, complex)
    f[i["d.x"]], f[i["d.y"]] = ME * W**2, -1j * ME * W**2
    still = np.linalg.solve(K - W**2 * M + 1j * W * C, f)
    assert abs(abs((kb @ still[body])[0]) / abs(F[-1, 0]) - 1) > 0.05


def test_runup_of_a_3d_helical_pair_at_speed_equals_the_frf_at_each_speed():
    """The run-up's per-frequency speeds (one solve per order and speed) against
    ``gt.frf(..., input=, rpm=)`` at each speed alone (the analysis made at one speed):
    two paths through the gyroscopic terms."""
    t = gt.load(EXAMPLES / "helical_pair.toml")
    doc = tomllib.loads(gt.dumps(t))
    doc["dimension"] = "3d"
    for g in doc["gears"].values():
        g["bearing"] = {"kx": 5e8, "ky": 5e8, "kz": 4e8, "ktx": 3e6, "kty": 3e6}
    from geartrain.model.trainfile import from_dict

    t3 = from_dict(doc)
    inp = next(iter(doc["gears"]))
    rpm = np.array([1000.0, 3000.0, 7000.0])
    r = gt.runup(t3, input=inp, rpm=rpm, orders=(1, 2))
    (mesh,) = r.mesh_force
    for comp in r.components:
        for row, n_rpm in enumerate(rpm):
            f = comp.frequency_hz[row]
            one = gt.frf(t3, [f], excitation=gt.Excitation(harmonic=comp.order),
                         input=inp, rpm=n_rpm, damping=0.02)  # fmt: skip
            assert abs(one.mesh_force(mesh)[0]) == pytest.approx(comp.mesh_force[mesh][row],
                                                                 rel=1e-9)  # fmt: skip
            for b in comp.bearing_parts:  # the axial part of a helical pair's bearings
                z = abs(one.values[0, one.outputs.index(("bearing_force", b, "z"))])
                assert comp.bearing_parts[b]["z"][row] == pytest.approx(z, rel=1e-9)
    assert all(np.max(r.bearing_parts[b]["z"]) > 0 for b in r.bearing_parts)


# ---------------------------------------------------------------- bad input
def test_unbalance_bad_input_is_refused_naming_body_and_field(tmp_path):
    for bad, match in ((-1.0, ">= 0"), ("abc", "number"), ("5 kg", "kg m")):
        with pytest.raises(gt.ParameterError, match=f"gear 'd': unbalance.*{match}"):
            disk_train(unbalance=bad)
    t = disk_train(unbalance=ME)
    with pytest.raises(gt.ParameterError, match="unbalance_phase"):
        t.set("d", "unbalance_phase", float("nan"))
    # a body that does not turn
    t.add_gear("h", mass=1.0, inertia=1e-3, base_radius=0.05, diametral_inertia=1e-3,
               bearing={"kx": 1e6, "ky": 1e6, "kz": 1e6, "ktx": 1e4, "kty": 1e4},
               torsion="rigid", unbalance=ME)  # fmt: skip
    with warnings.catch_warnings(), pytest.raises(gt.ParameterError, match="gear 'h': unb"
                                                  "alance.*does not turn"):  # fmt: skip
        warnings.simplefilter("ignore", gt.GearTrainWarning)  # (h is on its own)
        gt.runup(t, input="motor", rpm=[1000.0])
    # a body with no x, y to move (an inertia has none: not a field of its kind)
    (tmp_path / "t.toml").write_text(
        'name = "t"\n[inertias.m]\ninertia = 0.1\nunbalance = "5 g mm"\n'
    )
    with pytest.raises(gt.GearTrainError, match=r"inertias.m.*unknown key .unbalance"):
        gt.load(tmp_path / "t.toml")
    # a body whose x and y are held: the force would load nothing
    held = gt.GearTrain("held", dimension="3d")
    held.add_gear("d", mass=M_DISK, inertia=J_P, base_radius=0.1, bearing="rigid", unbalance=ME)
    held.add_inertia("motor", inertia=J_M)
    held.add_shaft("motor", "d", stiffness=K_S)
    with pytest.raises(gt.ParameterError, match="gear 'd': unbalance.*held"):
        gt.runup(held, input="motor", rpm=[1000.0])


def test_cli_runup_json_of_an_unbalanced_friswell_rotor(tmp_path, capsys):
    from geartrain.cli import main

    doc = tomllib.loads(FRISWELL.read_text())
    doc["disks"]["d1"] |= {"unbalance": "20 g mm", "unbalance_phase": 45.0}
    from geartrain.model.trainfile import from_dict

    t = from_dict(doc)
    assert t.body("d1")["unbalance"] == pytest.approx(2e-5, rel=1e-12)
    path = tmp_path / "rotor.toml"
    path.write_text(gt.dumps(t))
    assert main(["runup", str(path), "--input", "s", "--rpm", "100:4000:20", "--json"]) in (0, None)
    d = json.loads(capsys.readouterr().out)
    assert [c["name"] for c in d["components"]] == ["1x unbalance d1"]
    assert d["orders"] == []
    np.testing.assert_allclose(d["components"][0]["frequency_hz"], np.linspace(100, 4000, 20) / 60)
    peak = np.array(d["bearing_force"]["b0"]["total"])
    # the largest bearing force near a forward critical speed (the crossings of the 1x
    # line with the forward whirl branches of the diagram)
    c = gt.campbell(t, input="s", rpm=gt.Sweep(0.0, 4000.0, 81))
    forward = [x.rpm for x in c.crossings if "forward whirl" in x.label]
    n = np.linspace(100, 4000, 20)[int(np.argmax(peak))]
    assert min(abs(n - f) for f in forward) < 250.0
    # the Python form is the same train
    again = gt.load(FRISWELL)
    again.set("d1", "unbalance", "20 g mm")
    again.set("d1", "unbalance_phase", 45.0)
    assert gt.dumps(again) == gt.dumps(t)


# ---------------------------------------------------------------- noise rides on the run-up
def test_noise_of_3d_trains(tmp_path):
    from geartrain.analysis.noise import noise
    from geartrain.quantities import acoustics as ac
    from geartrain.quantities.transfer_files import write_table

    f = np.geomspace(1.0, 60000.0, 300)

    def transfers(bearings, name):
        gains = {"x": 2e-3, "y": 1e-3}
        paths = {
            (f"{b}:{c}", "mic"): gains[c] * np.exp(0.7j * i) + 0 * f
            for i, b in enumerate(bearings)
            for c in "xy"
        }
        write_table(tmp_path / name, f, paths)
        return tmp_path / name, gains

    # the planar limit: the planar train's levels
    planar = gt.load(EXAMPLES / "model_c_teeth.toml")
    tf, _ = transfers(planar.names_of("bearing"), "c.csv")
    rpm = gt.Sweep(200.0, 6000.0, 12)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", gt.GearTrainWarning)
        n2 = noise(planar, tf, input="driver", rpm=rpm, weighting="A")
        n3 = noise(held_3d(planar), tf, input="driver", rpm=rpm, weighting="A")
    np.testing.assert_allclose(n3.level_db["mic"]["total"], n2.level_db["mic"]["total"], atol=1e-9)
    # an unbalanced beam rotor: the level is the coherent sum of H F over its bearings'
    # x, y forces from the run-up (gyroscopic terms included)
    t = gt.load(FRISWELL)
    t.set("d2", "unbalance", "50 g mm")
    tf, gains = transfers(t.names_of("bearing"), "r.csv")
    n = noise(t, tf, input="s", rpm=[2500.0], weighting="Z")
    (comp,) = n.runup.components
    p = sum(
        gains[c] * np.exp(0.7j * i) * comp.bearing_phasors[b][0, j]
        for i, b in enumerate(t.names_of("bearing"))
        for j, c in enumerate("xy")
    )
    assert n.level_db["mic"]["total"][0] == pytest.approx(float(ac.spl(p)), abs=1e-9)


def test_a_3d_train_whose_carrier_turns_is_taken_at_speed_and_drawn_at_rest():
    from test_three_d import helical_planetary

    t = helical_planetary()
    t.set("s1.carrier.torsion", "turning", True)  # the carrier drives a load: it turns
    # at speed in its carrier's frame (tests/test_gyro_turning.py), as the modes at speed
    at = gt.campbell(t, input="s1.sun", rpm=gt.Sweep(0, 3000, 4))
    m = gt.modes_at_speed(t, input="s1.sun", rpm=3000.0)
    top = float(np.max(m.frequencies_hz))
    assert at.gyroscopic and np.allclose(
        np.sort(at.natural_frequencies_hz[-1]), np.sort(m.frequencies_hz), rtol=0, atol=1e-10 * top
    )
    r = gt.runup(t, input="s1.sun", rpm=[1000.0])
    assert all(np.all(np.isfinite(v["total"])) for v in r.bearing_force.values())
    c = gt.campbell(t, input="s1.sun", rpm=gt.Sweep(0, 3000, 4), at_speed=False)
    np.testing.assert_allclose(c.natural_frequencies_hz[-1], t.modes().frequencies_hz, rtol=1e-12)
    assert not c.gyroscopic and c.turning_carriers == ["s1.carrier"]
