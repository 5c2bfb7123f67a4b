"""The time-varying stages on a 3-D train (issue 27, item 5; docs/three_d.md, *Stages*):
stability and its chart, the periodic state, time simulation (with backlash), the
simulated sweep and studies. Every expected number comes from an independent source:
the planar model of the same train (the planar limit), a physical law (the axial force
of a helical mesh, F_t tan beta_w, from the gears' geometry) or the same cases run one
by one.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
from compare import kind_scaled_error

import geartrain as gt
from geartrain.model.trainfile import from_dict

ROOT = Path(__file__).resolve().parents[1]
VARYING = ROOT / "examples" / "spur_pair_varying.toml"
HELD = ["theta_x", "theta_y"]


def varying_3d(kz=5e9, held=True, diametral=True, **mesh) -> gt.GearTrain:
    """examples/spur_pair_varying.toml built with ``dimension = "3d"``: its gears on
    bearings stiff along z (``kz``) and, with ``held``, their tilts held (the planar
    limit); ``mesh`` changes the mesh's fields."""
    doc = tomllib.loads(VARYING.read_text())
    doc["dimension"] = "3d"
    for g in doc["gears"].values():
        g["bearing"].update(kz=kz, ktx=1e7, kty=1e7)
        if diametral:
            g["diametral_inertia"] = g["inertia"] / 2
        if held:
            g["fixed"] = list(HELD)
    doc["meshes"][0].update(mesh)
    return from_dict(doc)


def common(a_outputs, b_outputs):
    """The columns of the planar outputs in the 3-D result."""
    cols = {o: i for i, o in enumerate(b_outputs)}
    return [(i, cols[o]) for i, o in enumerate(a_outputs)]


def rel_to_range(a, b, outputs):
    """The largest difference of the columns, each relative to the largest range of
    the planar columns of its output kind (the largest magnitude, for a spectrum): a
    column that is zero but for rounding (a bearing force across the LOA) cannot be its
    own scale."""
    span = np.ptp(a, axis=0) if np.isrealobj(a) else np.max(np.abs(a), axis=0)
    scale = {}
    for (kind, _, _), x in zip(outputs, span):
        scale[kind] = max(scale.get(kind, 0.0), float(x))
    worst = 0.0
    for i, (kind, _, _) in enumerate(outputs):
        worst = max(worst, float(np.max(np.abs(a[:, i] - b[:, i]))) / (scale[kind] or 1.0))
    return worst


def test_planar_limit_reproduces_the_stability_chart():
    planar, three = gt.load(VARYING), varying_3d()
    assert "p.z" in three.dofs and "p.theta_x" not in three.dofs
    rpm = gt.Sweep(500, 12000, 80)
    a = gt.stability(planar, input="p", rpm=rpm, damping=0.01)
    b = gt.stability(three, input="p", rpm=rpm, damping=0.01)
    assert a.unstable.any()  # (a chart with something in it)
    np.testing.assert_array_equal(a.unstable, b.unstable)
    rng = np.ptp(a.max_multiplier)
    assert np.max(np.abs(a.max_multiplier - b.max_multiplier)) <= 1e-9 * rng
    assert [r.type for r in a.regions] == [r.type for r in b.regions]
    ends = lambda s: [x for r in s.regions for x in (r.rpm_from, r.rpm_to)]  # noqa: E731
    assert ends(b) == pytest.approx(ends(a), rel=1e-9)
    # the chart over a second parameter too
    vary = ("p-g", "variation.contact_ratio", [1.3, 1.6, 1.9])
    ca = gt.stability_chart(planar, input="p", rpm=gt.Sweep(4000, 12000, 30), vary=vary)
    cb = gt.stability_chart(three, input="p", rpm=gt.Sweep(4000, 12000, 30), vary=vary)
    top_a, top_b = np.asarray(ca.max_multiplier), np.asarray(cb.max_multiplier)
    assert np.max(np.abs(top_a - top_b)) <= 1e-9 * np.ptp(top_a)


def test_planar_limit_reproduces_the_periodic_state():
    exc = gt.Excitation(ste={"p-g": 2e-6})
    a = gt.periodic(gt.load(VARYING), input="p", rpm=3000, damping=0.02, excitation=exc)
    b = gt.periodic(varying_3d(), input="p", rpm=3000, damping=0.02, excitation=exc)
    np.testing.assert_allclose(b.frequency_hz, a.frequency_hz, rtol=1e-12)
    pairs = common(a.outputs, b.outputs)
    assert len(pairs) == len(a.outputs) >= 6
    A = a.spectrum.values[:, [i for i, _ in pairs]]
    B = b.spectrum.values[:, [j for _, j in pairs]]
    assert rel_to_range(A, B, a.outputs) <= 1e-9
    # the 3-D outputs the planar model has not: no axial force without a helix
    axial = b.spectrum.values[:, b.outputs.index(("axial_force", "p-g", None))]
    assert np.all(axial == 0.0)


@pytest.mark.parametrize("backlash", [None, 20e-6])
def test_planar_limit_reproduces_the_simulation(backlash):
    """At a fixed step the 3-D run is the planar one: with a backlash the teeth part
    (contact loss on the 3-D normal deflection) and the dead zone acts the same."""
    kw = dict(input="p", rpm=6500, damping=0.02, steps_per_period=64, load={"p": 20.0})
    kw["excitation"] = gt.Excitation(ste={"p-g": 10e-6})
    a = gt.simulate(gt.load(VARYING), 0.02, backlash=backlash, **kw)
    b = gt.simulate(varying_3d(), 0.02, backlash=backlash, **kw)
    np.testing.assert_array_equal(a.t, b.t)
    pairs = common(a.outputs, b.outputs)
    assert len(pairs) == len(a.outputs)
    A, B = a.y[:, [i for i, _ in pairs]], b.y[:, [j for _, j in pairs]]
    assert rel_to_range(A, B, a.outputs) <= 1e-9
    if backlash:
        apart = a.contact["p-g"] == 0
        assert 0 < apart.mean() < 1  # the teeth part for a while, in both
        np.testing.assert_array_equal(a.contact["p-g"], b.contact["p-g"])


@pytest.mark.parametrize("backlash, tol", [(None, 1e-9), (20e-6, 1e-7)])
def test_planar_limit_reproduces_the_simulated_sweep(backlash, tol):
    """Up and down, each speed from the last one's state. With a backlash the teeth
    part at the lower speeds, and the impacts amplify the rounding of the two models
    over the sweep (measured: 4.5e-10 of the largest RMS, 1.1e-8 of the largest peak,
    both on the way down; 1e-13 without backlash): a tolerance of 1e-7 there."""
    kw = dict(input="p", damping=0.03, steps_per_period=48, periods=60, load={"p": 20.0})
    kw["excitation"] = gt.Excitation(ste={"p-g": 10e-6})
    rpm = [5000.0, 6500.0, 8000.0]
    a = gt.simulate_sweep(gt.load(VARYING), rpm=rpm, backlash=backlash, **kw)
    b = gt.simulate_sweep(varying_3d(), rpm=rpm, backlash=backlash, **kw)
    for way in ("up", "down"):
        for what in ("rms", "peak", "loss"):
            x, y = getattr(a, way)["p-g"][what], getattr(b, way)["p-g"][what]
            assert np.max(np.abs(x - y)) <= tol * max(np.max(np.abs(x)), 1e-300), (way, what)
    if backlash:
        assert 0 < np.max(a.up["p-g"]["loss"]) < 1  # contact lost part of the time


def test_zero_helix_keeps_the_axial_motion_out_of_the_time_varying_model():
    """helix = 0 with the axial coordinates free (soft axial bearings): the constant and
    varying stiffness, mass and damping have exactly no entry between the in-plane and
    the axial coordinates, and a run leaves the axial motion at rest (to the rounding
    of the modal start) with the planar outputs."""
    from geartrain.numeric.parametric import parametric

    t = varying_3d(kz=3e7, helix=0.0)
    P = parametric(t)
    z = [i for i, d in enumerate(P.dofs) if d.endswith(".z")]
    inp = [i for i in range(len(P.dofs)) if i not in z]
    assert len(z) == 2 and P.elements
    for A in (P.M, P.C, P.K0, *(e.K for e in P.elements)):
        assert np.all(A[np.ix_(inp, z)] == 0.0)
    kw = dict(input="p", rpm=5000, damping=0.02, steps_per_period=64, load={"p": 20.0})
    kw["excitation"] = gt.Excitation(ste={"p-g": 5e-6})
    three = gt.simulate(t, 0.01, **kw)
    axial = [i for i, (k, c, p) in enumerate(three.outputs) if p == "z" or k == "axial_force"]
    assert len(axial) == 5  # the bearings' and the gears' z, the axial force
    lateral = np.ptp(three.output("bearing_force", "p", "x"))
    assert np.max(np.abs(three.y[:, axial[:2]])) <= 1e-12 * lateral  # bearing forces
    assert np.all(three.output("axial_force", "p-g") == 0.0)
    planar = gt.simulate(gt.load(VARYING), 0.01, **kw)
    pairs = common(planar.outputs, three.outputs)
    A, B = planar.y[:, [i for i, _ in pairs]], three.y[:, [j for _, j in pairs]]
    assert rel_to_range(A, B, planar.outputs) <= 1e-9


VARIATION = {"model": "rectangular", "contact_ratio": 1.45, "ratio": 1.4}
S = {"kx": 6e8, "ky": 6e8, "kz": 4e8, "ktx": 2e6, "kty": 2e6}


def helical_pair(fixed=HELD, **mesh) -> gt.GearTrain:
    """The helical pair of examples/helical_pair.toml's geometry (12 degrees, opposite
    hands) in 3-D, between a motor and a load, its mesh stiffness varying."""
    t = gt.GearTrain("helical, 3-D", dimension="3d")
    t.add_inertia("motor", inertia=0.02)
    common = dict(module=4e-3, face_width=0.045, bearing=S, fixed=fixed)
    t.add_gear("p", teeth=23, helix_angle=12.0, shift=0.2, bore=0.03, **common)
    t.add_gear("g", teeth=61, helix_angle=-12.0, shift=-0.1, bore=0.05, **common)
    t.add_inertia("load", inertia=0.5)
    t.add_shaft("motor", "p", stiffness=2e5)
    t.add_shaft("g", "load", stiffness=8e5)
    mesh = {"variation": VARIATION} | mesh
    if mesh["variation"] is None:
        del mesh["variation"]
    t.add_mesh("p", "g", stiffness="iso6336", center_distance=0.172, **mesh)
    return t


@pytest.mark.parametrize("varying", [False, True])
def test_helical_pair_simulated_axial_force_is_f_t_tan_beta_w(varying):
    """Under a torque the simulated axial force of the mesh, and the axial bearing
    force of each gear, is F_t tan beta_w (F_t at the working pitch circle, beta_w the
    helix angle there: the gears' geometry, ISO 21771). With a constant mesh stiffness
    the run is static: every sample, to rounding; with a varying one, its mean over
    the settled mesh periods, to the run's accuracy (the mean of the transverse force
    is T / r_b to about 1e-4 at rtol 1e-5, planar or 3-D)."""
    t = helical_pair(variation=None if not varying else VARIATION)
    T = 300.0
    s = gt.simulate(t, 0.08, input="p", rpm=1500, load={"p": T}, damping=0.05, rtol=1e-5)
    geo = t.derived("p-g")
    a_wt = math.radians(geo["alpha_wt"])
    r_w = t.body("p")["base_radius"] / math.cos(a_wt)  # working pitch radius
    beta = math.radians(12.0)
    beta_b = math.asin(math.sin(beta) * math.cos(math.radians(20.0)))  # ISO 21771
    beta_w = math.atan(math.tan(beta_b) / math.cos(a_wt))
    F_a = T / r_w * math.tan(beta_w)
    for (kind, comp, part), sign in {
        ("axial_force", "p-g", None): -1,
        ("bearing_force", "p", "z"): 1,
        ("bearing_force", "g", "z"): -1,
    }.items():
        y = s.output(kind, comp, part)[s.window]
        if varying:
            assert np.mean(y) == pytest.approx(sign * F_a, rel=1e-3), (kind, comp)
        else:
            np.testing.assert_allclose(y, sign * F_a, rtol=1e-9, err_msg=str((kind, comp)))
    # the axial force is the transverse force times tan beta_b at every instant
    np.testing.assert_allclose(
        s.output("axial_force", "p-g"), -math.tan(beta_b) * s.mesh_force("p-g"), rtol=1e-9
    )


def test_gyroscopic_matrix_of_the_spinning_gears():
    """The time-varying analyses' gyroscopic term of a 3-D pair with free tilts, per
    unit input speed: each gear's polar inertia times its speed ratio (the teeth)
    between its theta_x and theta_y (G[theta_x, theta_y] = +J Omega_b / Omega: Lagrange
    on the spin energy J Omega theta_x' theta_y), nothing else; and none with the
    tilts held."""
    from geartrain.numeric.spin import spinning_gyroscopic

    t = helical_pair(fixed=())
    G, names = spinning_gyroscopic(t.snapshot(), "p")
    assert sorted(names) == ["g", "p"]
    expected = np.zeros((len(t.dofs), len(t.dofs)))
    for gear, ratio in (("p", 1.0), ("g", -23 / 61)):
        i, j = t.dofs.index(f"{gear}.theta_x"), t.dofs.index(f"{gear}.theta_y")
        J = t.body(gear)["inertia"]
        expected[i, j], expected[j, i] = J * ratio, -J * ratio
    np.testing.assert_allclose(G, expected, rtol=1e-12, atol=1e-15 * np.abs(expected).max())
    assert spinning_gyroscopic(helical_pair().snapshot(), "p") == (None, [])


SMOOTH = {"model": "fourier", "cos": [0.15, 0.03], "sin": [0.05, 0.0]}


@pytest.mark.slow
def test_spinning_helical_pair_periodic_state_and_simulation_agree_with_gyroscopic_terms(
    monkeypatch,
):
    """A helical pair with free tilts at 6000 rpm, its mesh stiffness varying: the
    periodic state (harmonic balance, the direct path with Omega G) and the time
    simulation (Newmark with Omega G) are two methods on one model; they agree on the
    mesh orders, and on a bearing moment that only the gyroscopic coupling makes (the
    wheel's moment about y: zero without G)."""
    t = helical_pair(fixed=(), variation=SMOOTH)
    exc = gt.Excitation(ste={"p-g": 2e-6})
    kw = dict(input="p", rpm=6000.0, damping=0.02, excitation=exc)
    r = gt.periodic(t, tol=1e-8, **kw)
    s = gt.simulate(t, 0.04, rtol=1e-5, **kw)
    f0 = r.fundamental_hz
    for key, tol in {
        ("mesh_force", "p-g", None): 1e-4,
        ("bearing_force", "p", "z"): 1e-4,
        ("bearing_moment", "p", "x"): 1e-4,
        ("bearing_moment", "g", "y"): 1e-3,
    }.items():
        y = s.output(*key)
        line = r.spectrum.values[r.line(f0), r.outputs.index(key)]
        assert abs(s.harmonic(y, 1) - line) <= tol * abs(line), key
    # without its gyroscopic terms the wheel's moment about y is not excited at all
    import geartrain.analysis.hill as hill

    monkeypatch.setattr(hill, "spinning_gyroscopic", lambda *a: (None, []))
    without = gt.periodic(t, tol=1e-8, **kw)
    gy = without.outputs.index(("bearing_moment", "g", "y"))
    moment = r.spectrum.values[r.line(f0), r.outputs.index(("bearing_moment", "g", "y"))]
    assert np.max(np.abs(without.spectrum.values[:, gy])) <= 1e-9 * abs(moment)


def test_compiled_stepping_carries_the_gyroscopic_terms(monkeypatch):
    """A spinning helical pair with free tilts and a piecewise-constant mesh stiffness:
    the compiled stepping loop (numeric/stepping.py) and the Python steps give one run."""
    import geartrain.analysis.simulate as simulate

    t = helical_pair(fixed=())
    kw = dict(input="p", rpm=6000.0, damping=0.02, steps_per_period=64, load={"p": 100.0})
    kw["excitation"] = gt.Excitation(ste={"p-g": 2e-6})
    a = gt.simulate(t, 0.02, **kw)
    assert len(a.t) > simulate.KERNEL_MIN_STEPS  # (the compiled loop's size)
    monkeypatch.setattr(simulate, "KERNEL_MIN_STEPS", 10**9)  # the Python steps
    b = gt.simulate(t, 0.02, **kw)
    # round-off: the compiled loop takes a step split at a stiffness jump by a solve,
    # the Python steps by an explicit inverse (test_stepping's bound)
    assert rel_to_range(a.y, b.y, a.outputs) <= 1e-10


def test_backlash_on_a_3d_mesh_with_its_tilting_stiffness():
    """A helical mesh with a face width (the contact's tilting term) and free tilts
    takes a backlash: the dead zone acts on the DTE along the tooth normal and the
    tilting term goes with the contact. Loaded so that the teeth never part, the run is
    the run without backlash; excited so that they part, the mesh carries no force,
    transverse or axial, while apart."""
    t = helical_pair(fixed=(), variation=None)
    assert t.derived("p-g")["face_width"] > 0
    kw = dict(input="p", rpm=3000.0, damping=0.03, steps_per_period=96, load={"p": 300.0})
    kw["excitation"] = gt.Excitation(ste={"p-g": 2e-6})
    a = gt.simulate(t, 0.01, **kw)
    b = gt.simulate(t, 0.01, backlash=50e-6, **kw)
    assert np.all(b.contact["p-g"] == 1)
    # (the backlash path's own agreement with the linear one on a helical mesh,
    # measured: 7.5e-11 here, 1.3e-10 with the tilts held, where the split is not used)
    forces = [i for i, o in enumerate(a.outputs) if o[0] != "displacement"]
    outputs = [a.outputs[i] for i in forces]
    assert rel_to_range(a.y[:, forces], b.y[:, forces], outputs) <= 1e-9
    kw |= {"load": {"p": 5.0}, "excitation": gt.Excitation(ste={"p-g": 40e-6})}
    c = gt.simulate(t, 0.01, backlash=50e-6, **kw)
    apart = c.contact["p-g"] == 0
    assert 0 < apart.mean() < 1
    for kind in ("mesh_force", "axial_force"):
        y = c.output(kind, "p-g")
        top = np.max(np.abs(y))
        assert top > 0 and np.max(np.abs(y[apart])) <= 1e-12 * top, kind  # (rounding)


CASES = {
    "base": {},
    "soft": {("p", "bearing.kz"): 1e8, ("p", "bearing.ktx"): 5e5},
    "heavy": {("g", "mass"): 9.0, ("g", "diametral_inertia"): 0.04},
    "damped": {"zeta": 0.04, "bearing_scale": 1.3},
}


def test_study_over_a_3d_train_equals_the_cases_one_by_one():
    base = helical_pair(fixed=())  # tilts free: a study has no speed
    grid = (100, 20000, 120)
    exc = gt.Excitation(ste={"p-g": 1e-6})
    result = gt.Study(base, CASES, excitation=exc).run(grid)
    for i, (name, changes) in enumerate(CASES.items()):
        t, zeta = base.copy(), 0.01
        for key, value in changes.items():
            if key == "zeta":
                zeta = value
            elif key == "bearing_scale":
                t.scale_bearings(value)
            else:
                t.set(*key, value)
        single = gt.frf(t, grid, damping=zeta, excitation=exc)
        batched = result.case(name)
        assert batched.outputs == single.outputs
        assert any(o[0] == "axial_force" for o in single.outputs)
        # same numbers up to summation order (the batched sparse modal sum, as in
        # test_study): the frequencies bit for bit, the responses to 1e-12 of each
        # kind's peak
        np.testing.assert_array_equal(result.frequencies_hz[i], t.modes().frequencies_hz)
        assert kind_scaled_error(batched, single) <= 1e-12, name


def test_cli_runs_the_time_stages_on_a_3d_file(tmp_path, capsys):
    """``geartrain stability`` and ``geartrain simulate`` on a 3-D train file print what
    they print for the planar file (the planar limit), with the 3-D outputs beside."""
    import json

    from geartrain.cli import main

    path = tmp_path / "varying_3d.toml"
    path.write_text(gt.dumps(varying_3d()))
    assert 'dimension = "3d"' in path.read_text()
    stab = ["--input", "p", "--rpm", "500:12000:40", "--damping", "0.01", "--json"]
    sim = ["--input", "p", "--rpm", "3000", "--duration", "0.01", "--load", "p=20"]
    sim += ["--steps", "64", "--json"]
    out = {}
    for name, file in (("2d", VARYING), ("3d", path)):
        for cmd, args in (("stability", stab), ("simulate", sim)):
            assert main([cmd, str(file), *args]) == 0, (cmd, name)
            out[cmd, name] = json.loads(capsys.readouterr().out)
    a, b = (np.array(out["stability", d]["max_multiplier"]) for d in ("2d", "3d"))
    assert np.max(np.abs(a - b)) <= 1e-9 * np.ptp(a)
    rows = {d: {(r["kind"], r["component"], r["part"]): r for r in out["simulate", d]["summary"]}
            for d in ("2d", "3d")}  # fmt: skip
    assert ("bearing_force", "p", "z") in rows["3d"]
    for key, r in rows["2d"].items():
        if key[0] in ("mesh_force", "dte"):
            for stat in ("mean", "rms", "peak"):
                assert rows["3d"][key][stat] == pytest.approx(r[stat], rel=1e-9), (key, stat)
