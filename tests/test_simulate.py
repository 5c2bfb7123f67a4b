"""Time-domain simulation with time-varying stiffness and backlash (geartrain.analysis.simulate).

Checked against physical laws and independent methods: energy conservation of an
undamped system, the closed-form modal solution of free vibration (second order in the
step), the frequency response ``gt.frf`` at steady state, an independent ``solve_ivp``
of the linear time-varying equations written here, and the linear simulation itself
where the teeth never separate.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import eigh

import geartrain as gt
from geartrain.errors import GearTrainError, ParameterError, TopologyError
from geartrain.numeric.parametric import parametric

MODEL_C = Path(__file__).parents[1] / "examples" / "model_c_teeth.toml"
QUIET = gt.Excitation(ste=False, friction=False)
STE = gt.Excitation(friction=False)


def _pair(ste=1e-6, variation=None, **mesh):
    """A spur pair with lateral DOFs (6 DOF): modes near 1.0, 1.1, 1.4, 1.6, 4.8 kHz."""
    t = gt.GearTrain("pair", units="SI")
    t.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, bearing=(1e8, 1e8), teeth=20)
    t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, bearing=(1e8, 1e8), teeth=60)
    t.add_mesh("p", "g", stiffness=2e8, ste=ste, variation=variation, **mesh)
    return t


def _torsional(ste=1e-6):
    """A torsional pair: one mesh mode at sqrt(k (r_p^2/J_p + r_g^2/J_g)) / 2 pi."""
    t = gt.GearTrain("torsional", units="SI")
    t.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, teeth=20, bearing="rigid")
    t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, teeth=60, bearing="rigid")
    t.add_mesh("p", "g", stiffness=2e8, ste=ste)
    return t


def _load(force):
    """Balanced torques giving the torsional pair a static mesh force ``force``: both
    rotations close the mesh, so ``T_p / r_p = T_g / r_g`` (no net torque on the
    rigid-body mode, r_p theta_p + r_g theta_g = 0)."""
    return {"p": force * 0.02, "g": force * 0.06}


def _torsional_hz():
    return math.sqrt(2e8 * (0.02**2 / 2e-4 + 0.06**2 / 4e-3)) / (2 * math.pi)


def test_undamped_free_vibration_keeps_energy_and_converges_as_the_step_squared():
    t = _pair(ste=0.0)
    P = parametric(t)
    q0 = np.zeros(P.n)
    q0[P.dofs.index("p.theta")] = 2e-4
    q0[P.dofs.index("g.x")] = 1e-6
    lam, Phi = eigh(P.K, P.M)  # the closed form: q = Phi cos(omega t) Phi^T M q0
    w = np.sqrt(np.clip(lam, 0, None))
    errors = []
    for N in (160, 320, 640):
        s = gt.simulate(
            t, 0.004, input="p", rpm=3000, damping=0.0, excitation=QUIET,
            initial=(q0, np.zeros(P.n)), steps_per_period=N,
        )  # fmt: skip
        E = 0.5 * np.einsum("ti,ij,tj->t", s.v, P.M, s.v)
        E += 0.5 * np.einsum("ti,ij,tj->t", s.q, P.K, s.q)
        # the trapezoidal rule keeps a linear system's energy exactly: round-off only
        assert np.abs(E - E[0]).max() < 1e-11 * E[0]
        exact = (Phi * np.cos(np.outer(s.t, w))[:, None, :]) @ (Phi.T @ P.M @ q0)
        errors.append(np.abs(s.q - exact).max() / np.abs(exact).max())
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    np.testing.assert_allclose(ratios, 4.0, rtol=0.05)  # second order


def test_energy_with_backlash_converges():
    """Free vibration through the backlash (impacts on both flanks), undamped: the
    energy of the dead zone's potential is conserved as the step shrinks."""
    t = _pair(ste=0.0)
    P = parametric(t, split={"p-g"})
    k, b = 2e8, 1e-6
    q0 = np.zeros(P.n)
    q0[P.dofs.index("p.theta")] = 2e-4  # 4 um of mesh deflection: through the gap
    drift = []
    for N in (320, 640, 1280):
        s = gt.simulate(
            t, 0.005, input="p", rpm=3000, damping=0.0, excitation=QUIET, backlash=b,
            initial=(q0, np.zeros(P.n)), steps_per_period=N,
        )  # fmt: skip
        x = s.dte("p-g")
        assert np.any(s.contact["p-g"] == -1) and np.any(s.contact["p-g"] == 0)
        G = np.where(x > 0, x**2, np.where(x < -b, (x + b) ** 2, 0.0))
        E = 0.5 * np.einsum("ti,ij,tj->t", s.v, P.M, s.v)
        E += 0.5 * np.einsum("ti,ij,tj->t", s.q, P.K0, s.q) + 0.5 * k * G
        drift.append(np.abs(E - E[0]).max() / E[0])
    assert drift[-1] < 1e-3
    assert drift[0] > 3 * drift[1] > 9 * drift[2]


@pytest.mark.parametrize(
    "damping, tol",
    # modal damping: exact at the pre-warped frequency; Rayleigh's rate load of the STE
    # is the exact rate i omega u, not the rule's, so equal there to the step's order
    [(0.05, 1e-8), (gt.RayleighDamping(beta=2e-6), 1e-3)],
)
def test_linear_steady_state_equals_the_frequency_response(damping, tol):
    t = _pair()
    rpm = 6000.0
    f = 20 * rpm / 60
    # one run of the rule at a fixed step (an rtol run extrapolates two)
    s = gt.simulate(t, 0.3, input="p", rpm=rpm, damping=damping, excitation=STE,
                    steps_per_period=40)  # fmt: skip
    # the trapezoidal rule responds at f exactly as the continuous system at the
    # pre-warped tan(pi f dt) / (pi dt): equal to round-off there
    fw = math.tan(math.pi * f * s.dt) / (math.pi * s.dt)
    r = gt.frf(t, [fw], damping=damping, excitation=STE)
    r_true = gt.frf(t, [f], damping=damping, excitation=STE)
    for kind, comp, part in [
        ("mesh_force", "p-g", None),
        ("dte", "p-g", None),
        ("bearing_force", "p", "x"),
        ("bearing_force", "g", "x"),
    ]:
        A = s.harmonic(s.output(kind, comp, part))
        Y = r.output(kind, comp, part)[0]
        assert abs(A - Y) < tol * abs(Y), (kind, comp)
        # and to the step's order, (2 pi f dt)^2 / 12 relative, at the true frequency
        assert abs(A - r_true.output(kind, comp, part)[0]) < 0.05 * abs(Y)
    fs, amp = s.spectrum(s.mesh_force("p-g"))
    i = int(np.argmax(amp[1:])) + 1
    assert fs[i] == pytest.approx(f)
    assert amp[i] == pytest.approx(abs(r.mesh_force("p-g")[0]), rel=tol)


def test_backlash_with_a_large_mean_load_equals_the_linear_simulation():
    variation = {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5}
    t = _pair(variation=variation)
    load = {"p": 20.0, "g": 60.0}  # 1,000 N on the mesh: 5 um, against 1 um of STE
    kw = dict(input="p", rpm=4000.0, damping=0.05, load=load, excitation=STE)
    lin = gt.simulate(t, 0.05, **kw)
    nl = gt.simulate(t, 0.05, backlash=2e-5, **kw)
    assert np.all(nl.contact["p-g"] == 1)  # never apart
    assert lin.outputs == nl.outputs
    scale = np.abs(lin.y).max(0)
    np.testing.assert_allclose(nl.y, lin.y, rtol=0, atol=1e-9 * scale.max())
    F = lin.mesh_force("p-g")
    assert F.mean() == pytest.approx(1000.0, rel=0.02)  # the static mesh force
    # a constant mesh: with backlash it is split out of K_0 (rho = 1), without it stays
    plain = _pair()
    lin = gt.simulate(plain, 0.05, **kw)
    nl = gt.simulate(plain, 0.05, backlash=2e-5, **kw)
    assert np.all(nl.contact["p-g"] == 1)
    np.testing.assert_allclose(nl.y, lin.y, rtol=0, atol=1e-9 * np.abs(lin.y).max())


def test_time_varying_stiffness_against_an_independent_solve_ivp():
    variation = {"model": "fourier", "cos": [0.15, 0.03], "sin": [0.05], "phase": 0.1}
    t = _pair(variation=variation)
    rpm, zeta = 5000.0, 0.05
    fm = 20 * rpm / 60
    P = parametric(t)
    (e,) = P.elements
    ch = P.channels
    # the linear time-varying system, written here: modal damping of the mean system
    lam, Phi = eigh(P.K, P.M)
    w = np.sqrt(np.clip(lam, 0, None))
    C = P.M @ Phi @ np.diag(2 * zeta * w * (lam > 1e-6 * lam.max())) @ Phi.T @ P.M
    j = ch.inputs.index(("mesh", "p-g", "ste"))
    g = P.T.T @ ch.G_V[:, j] * 1e-6  # rho k epsilon d for epsilon = 1 um cos(2 pi f t)
    Minv = np.linalg.inv(P.M)
    n = P.n

    def rhs(time, y):
        rho = float(e.variation.relative(fm * time))
        q, v = y[:n], y[n:]
        f = rho * g * math.cos(2 * math.pi * fm * time)
        return np.concatenate([v, Minv @ (f - C @ v - (P.K0 + rho * e.K) @ q)])

    d = ch.Cq[ch.outputs.index(("dte", "p-g", None))] @ P.T
    errors = []
    for N in (80, 160):
        s = gt.simulate(t, 0.01, input="p", rpm=rpm, damping=zeta, excitation=STE,
                        initial=(np.zeros(n), np.zeros(n)), steps_per_period=N)  # fmt: skip
        ref = solve_ivp(rhs, (0, s.t[-1]), np.zeros(2 * n), method="DOP853", t_eval=s.t,
                        rtol=1e-9, atol=1e-18)  # fmt: skip
        x = ref.y[:n].T @ d
        np.testing.assert_allclose(s.dte("p-g"), x, atol=0.03 * np.abs(x).max())
        errors.append(np.abs(s.dte("p-g") - x).max())
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.1)  # second order


def _dead_zone_pair():
    """The 6-DOF pair with a rectangular stiffness, 1 um of STE, a backlash and a small
    load, started from rest: impacts on both flanks. Its equations for solve_ivp,
    written here from the parametric matrices."""
    variation = {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5}
    t = _pair(variation=variation)
    rpm, zeta, b = 5000.0, 0.02, 2e-7
    fm = 20 * rpm / 60
    load = {"p": 1.0, "g": 3.0}  # 50 N on the mesh: 0.25 um against 1 um of STE
    P = parametric(t, split={"p-g"})
    (e,) = P.elements
    ch = P.channels
    n = P.n
    lam, Phi = eigh(P.K, P.M)
    w = np.sqrt(np.clip(lam, 0, None))
    C = P.M @ Phi @ np.diag(2 * zeta * w * (lam > 1e-6 * lam.max())) @ Phi.T @ P.M
    d = ch.Cq[ch.outputs.index(("dte", "p-g", None))] @ P.T
    k = float(d @ e.K @ d) / float(d @ d) ** 2
    np.testing.assert_allclose(e.K, k * np.outer(d, d), atol=1e-9 * np.abs(e.K).max())
    j = ch.inputs.index(("mesh", "p-g", "ste"))
    g = P.T.T @ ch.G_V[:, j]  # the load of a unit STE: k d, up to its sign
    sign = float(np.sign(g @ d))
    np.testing.assert_allclose(g, sign * k * d, atol=1e-9 * np.abs(g).max())
    f0 = np.zeros(n)
    for body, torque in load.items():
        f0 += P.T.T @ ch.G[:, ch.inputs.index(("gear", body, "torque"))] * torque
    Minv = np.linalg.inv(P.M)

    def rhs(time, y):
        q, v = y[:n], y[n:]
        x = d @ q - sign * 1e-6 * math.cos(2 * math.pi * fm * time)
        gap = x if x > 0 else (x + b if x < -b else 0.0)
        rho = float(e.variation.relative(fm * time))
        f = f0 - C @ v - P.K0 @ q - rho * k * gap * d
        return np.concatenate([v, Minv @ f])

    kw = dict(input="p", rpm=rpm, damping=zeta, excitation=STE, backlash=b, load=load,
              initial=(np.zeros(n), np.zeros(n)))  # fmt: skip
    return t, kw, rhs, d, n


def test_default_accuracy_against_an_independent_solve_ivp_through_impacts():
    """With no step given the run reaches its rtol (1e-3 of the range) through contact
    loss and back-flank impacts, and reports an estimate that holds; 40 steps per
    mesh period (the old default) do not."""
    t, kw, rhs, d, n = _dead_zone_pair()
    s = gt.simulate(t, 0.006, **kw)
    assert s.rtol == 1e-3 and s.accuracy <= 1e-3 and s.extrapolated
    assert set(np.unique(s.contact["p-g"])) == {-1, 0, 1}  # both flanks and apart
    ref = solve_ivp(rhs, (0, s.t[-1]), np.zeros(2 * n), method="DOP853", t_eval=s.t,
                    rtol=1e-11, atol=1e-20)  # fmt: skip
    x = ref.y[:n].T @ d
    err = np.abs(s.dte("p-g") - x).max() / np.ptp(x)
    assert err <= 1e-3
    assert err <= 3 * s.accuracy  # the estimate is of the right size (not 10x low)
    coarse = gt.simulate(t, 0.006, steps_per_period=40, **kw)
    assert coarse.accuracy is None
    assert np.abs(coarse.dte("p-g") - x[:: s.steps_per_period // 40]).max() > 10 * err * np.ptp(x)
    with pytest.raises(ParameterError, match="not both"):
        gt.simulate(t, 0.006, steps_per_period=40, rtol=1e-3, **kw)
    with pytest.raises(ParameterError, match="rtol"):
        gt.simulate(t, 0.006, rtol=0.0, **kw)


def test_phased_rectangular_meshes_converge_at_second_order():
    """Six meshes of a star gearbox, the planets' phased by thirds of a mesh cycle: the
    stiffness jumps inside steps (split there; the sun and ring meshes of a planet jump
    at the same instant up to round-off) and the DTE converges as the step squared."""
    t = gt.load(Path(__file__).parents[1] / "examples" / "star.toml")
    meshes = [e.name for e in t.elements() if "variation" in gt.components.kind(e.kind).table_names]
    assert len(meshes) == 6
    for m in meshes:
        t.set(m, "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    kw = dict(input="star.sun", rpm=3000.0, damping=0.03)
    ref = gt.simulate(t, 0.004, steps_per_period=800, **kw).dte("star.sun-p2")
    err = []
    for N in (100, 200):
        x = gt.simulate(t, 0.004, steps_per_period=N, **kw).dte("star.sun-p2")
        err.append(np.abs(x - ref[:: 800 // N]).max() / np.ptp(ref))
    assert err[0] < 0.01 and err[0] / err[1] > 3.0


def test_contact_is_lost_near_resonance_with_a_small_load():
    t = _torsional()
    rpm = 3 * _torsional_hz()  # mesh frequency at the mesh mode (20 / 60 rev)
    small = gt.simulate(t, 0.03, input="p", rpm=rpm, backlash=5e-5, load=_load(200.0),
                        damping=0.05, excitation=STE)  # fmt: skip
    assert 0.05 < small.contact_loss("p-g") < 0.95
    assert np.any(small.contact["p-g"] == 0)
    window = small.mesh_force("p-g")[small.window]
    # apart: no force (the elastic force, under modal damping), to round-off
    assert abs(window.min()) < 1e-12 * window.max()
    big = gt.simulate(t, 0.03, input="p", rpm=rpm, backlash=5e-5, load=_load(5000.0),
                      damping=0.05, excitation=STE)  # fmt: skip
    assert big.contact_loss("p-g") == 0.0


def test_sweep_shows_the_jump_with_backlash_and_none_without():
    t = _torsional()
    rpm = 3 * _torsional_hz() * np.linspace(0.75, 1.1, 8)
    kw = dict(input="p", rpm=rpm, periods=80, load=_load(1000.0), damping=0.05,
              steps_per_period=20, excitation=STE)  # fmt: skip
    lin = gt.simulate_sweep(t, **kw)
    np.testing.assert_allclose(lin.up["p-g"]["rms"], lin.down["p-g"]["rms"], rtol=1e-3)
    nl = gt.simulate_sweep(t, backlash=5e-5, **kw)
    gap = nl.hysteresis("p-g")
    rms = nl.up["p-g"]["rms"]
    i = int(np.argmax(np.abs(gap)))
    # slowing down, the response stays on the contact-loss branch below the speed
    # where speeding up left the linear one: softening (Kahraman and Singh 1991)
    assert gap[i] < -0.3 * rms[i]
    assert nl.down["p-g"]["loss"][i] > 0 and nl.up["p-g"]["loss"][i] == 0
    assert rpm[i] < 3 * _torsional_hz()
    far = [0, -1]  # far from resonance both are linear
    np.testing.assert_allclose(nl.up["p-g"]["rms"][far], lin.up["p-g"]["rms"][far], rtol=1e-3)
    data = nl.to_dict()
    assert set(data) >= {"speeds_rpm", "up", "down", "mesh_frequency_hz"}


def test_results_and_spectra_of_model_c_with_rectangular_stiffness():
    t = gt.load(MODEL_C)
    for m in ("p1-g1", "p2-g2"):
        t.set(m, "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    s = gt.simulate(t, 0.01, input="driver", rpm=4500.0, backlash=1e-4,
                    load={"driver": 100.0, "load": -100.0})  # fmt: skip
    f, a = s.spectrum(s.mesh_force("p1-g1"))
    assert f[1] == pytest.approx(s.frequency_hz / (len(s.t[s.window]) // s.steps_per_period))
    assert a[0] == pytest.approx(100.0 / 1.39, rel=0.05)  # the mean: the static force
    assert s.bearing_force("p1").shape == s.t.shape
    data = s.to_dict()
    assert "mesh_force:p1-g1" in data["series"] and data["contact_loss"]["p1-g1"] == 0.0


def test_bad_input():
    t = _torsional()
    kw = dict(input="p", rpm=3000.0)
    for bad in (0.0, -1.0, math.nan, math.inf, "1"):
        with pytest.raises(ParameterError, match="duration"):
            gt.simulate(t, bad, **kw)
    for bad in (-1e-6, math.nan):
        with pytest.raises(ParameterError, match="mesh 'p-g'.*backlash"):
            gt.simulate(t, 0.01, backlash={"p-g": bad}, **kw)
    with pytest.raises(ParameterError, match="backlash"):
        gt.simulate(t, 0.01, backlash=-1.0, **kw)
    with pytest.raises(TopologyError, match="unknown mesh 'x-y'"):
        gt.simulate(t, 0.01, backlash={"x-y": 1e-5}, **kw)
    with pytest.raises(ParameterError, match=r"too coarse.*highest mode \(3\d\d\d.* Hz\)"):
        gt.simulate(t, 0.01, input="p", rpm=600.0, steps_per_period=40)
    s = gt.simulate(t, 0.01, input="p", rpm=600.0, steps_per_period=40, allow_coarse=True)
    assert np.all(np.isfinite(s.y))  # unconditionally stable
    with pytest.raises(ParameterError, match="rpm"):
        gt.simulate(t, 0.01, input="p", rpm=0.0)
    with pytest.raises(TopologyError, match="unknown input body"):
        gt.simulate(t, 0.01, input="nope", rpm=100.0)
    with pytest.raises(TopologyError, match="unknown body 'q'"):
        gt.simulate(t, 0.01, load={"q": 1.0}, **kw)
    with pytest.raises(ParameterError, match="does not balance: its torques accelerate"):
        gt.simulate(t, 0.01, load={"p": 0.01, "g": 0.01}, **kw)  # two given: no guess
    with pytest.raises(ParameterError, match="torque"):
        gt.simulate(t, 0.01, excitation=gt.Excitation(torque={"p": 1.0}), **kw)
    with pytest.raises(ParameterError, match="transient"):
        gt.simulate(t, 0.01, transient=0.02, **kw)
    with pytest.raises(ParameterError, match="rpm"):
        gt.simulate_sweep(t, input="p", rpm=[2000.0, 1000.0])
    with pytest.raises(GearTrainError):
        gt.simulate(t, 0.01, steps_per_period=1, **kw)


def test_cli_simulate_json_and_errors(capsys):
    from geartrain.cli import main

    argv = ["simulate", str(MODEL_C), "--input", "driver", "--rpm", "4500", "--duration",
            "0.01", "--backlash", "1e-4", "--load", "driver=100,load=-100"]  # fmt: skip
    assert main(argv + ["--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert "series" not in data and set(data["contact_loss"]) == {"p1-g1", "p2-g2"}
    rows = {(r["kind"], r["component"]): r for r in data["summary"]}
    # the torque balance of each mesh's pinion: the mean mesh force is T / r_b
    assert abs(rows[("mesh_force", "p1-g1")]["mean"]) == pytest.approx(100 / 1.39, rel=1e-3)
    assert abs(rows[("mesh_force", "p2-g2")]["mean"]) == pytest.approx(100 / 1.39, rel=1e-3)
    assert main(argv) == 0
    assert "teeth apart" in capsys.readouterr().out
    assert main(argv[:6] + ["--duration", "-1"]) == 2
    assert "duration must be > 0" in capsys.readouterr().err
    assert main(argv[:8] + ["--backlash", "-1"]) == 2
    assert "backlash" in capsys.readouterr().err


def test_one_torque_is_balanced_at_the_output_from_the_kinematics(capsys):
    """Issue 23: a pair loaded at the pinion alone takes the reaction at the gear from
    the kinematics: no power flows into the free rotation, T_p w_p + T_g w_g = 0 with
    w_g / w_p = -r_b,p / r_b,g (the base radii, which the model's kinematics follow)
    for the torsional pair's sign convention, so T_g = T_p r_b,g / r_b,p; the mean
    mesh force is then T_p / r_b,p. A unit string is a torque."""
    t = _torsional()
    kw = dict(input="p", rpm=3000.0, damping=0.05, steps_per_period=40)
    s = gt.simulate(t, 0.01, load={"p": 10.0}, **kw)
    assert s.reaction == {"g": pytest.approx(10.0 * 0.06 / 0.02, rel=1e-12)}
    both = gt.simulate(t, 0.01, load={"p": 10.0, "g": 30.0}, **kw)
    np.testing.assert_allclose(s.y, both.y, rtol=0, atol=1e-9 * np.abs(both.y).max())
    assert both.reaction == {}
    assert np.mean(s.mesh_force("p-g")[s.window]) == pytest.approx(10.0 / 0.02, rel=1e-3)
    unit = gt.simulate(t, 0.01, load={"p": "10000 N mm"}, **kw)
    assert unit.reaction["g"] == pytest.approx(30.0, rel=1e-12)
    named = gt.simulate(t, 0.01, load={"g": 30.0}, reaction="p", **kw)
    assert named.reaction == {"p": pytest.approx(10.0, rel=1e-12)}
    with pytest.raises(TopologyError, match="reaction at unknown body 'x'"):
        gt.simulate(t, 0.01, load={"p": 10.0}, reaction="x", **kw)
    with pytest.raises(ParameterError, match="which load already loads"):
        gt.simulate(t, 0.01, load={"p": 10.0}, reaction="p", **kw)
    from geartrain.cli import main

    argv = ["simulate", str(MODEL_C), "--input", "driver", "--rpm", "4500", "--duration",
            "0.002", "--load", "driver=100", "--steps", "40", "--json"]  # fmt: skip
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["reaction"] == {"load": pytest.approx(-100.0, rel=1e-9)}  # output at input speed


def test_backlash_takes_a_unit_like_every_length():
    t = gt.load(Path(__file__).parents[1] / "examples" / "spur_pair_varying.toml")
    bare = gt.simulate(t, 0.001, input="p", rpm=5000, backlash=5e-6)
    unit = gt.simulate(t, 0.001, input="p", rpm=5000, backlash="5 um")
    assert unit.backlash["p-g"] == pytest.approx(bare.backlash["p-g"], rel=1e-12)
    with pytest.raises(ParameterError, match=r"simulate: backlash = '5 kg'.*\[length\]"):
        gt.simulate(t, 0.001, input="p", rpm=5000, backlash="5 kg")
