"""Parametric stability (geartrain.analysis.stability, core.floquet, core.resonances):
Floquet multipliers against independent Floquet computations (solve_ivp of the
fundamental matrix, written here) and against the damped Mathieu equation's closed-form
instability tongues."""

import json
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import geartrain as gt
from geartrain.cli import main
from geartrain.errors import ParameterError, TopologyError
from geartrain.numeric.parametric import parametric

KM, JP, JG, RP, RG = 1e8, 1e-3, 4e-3, 0.03, 0.06
W = np.sqrt(KM * (RP**2 / JP + RG**2 / JG))  # the pair's one flexible mode, rad/s
ZP = 20  # pinion teeth: the mesh frequency is ZP rpm / 60


def _torsional_pair(variation, teeth=(ZP, 40)):
    """Two gears on rigid bearings joined by one mesh: one rigid-body mode and one
    flexible mode, eta'' + w^2 (rho(f t)) eta = 0, a Mathieu equation for a cosine rho."""
    t = gt.GearTrain("pair", units="SI")
    t.add_gear("p", mass=1.0, inertia=JP, base_radius=RP, bearing="rigid", teeth=teeth[0])
    t.add_gear("g", mass=2.0, inertia=JG, base_radius=RG, bearing="rigid", teeth=teeth[1])
    t.add_mesh("p", "g", stiffness=KM, variation=variation)
    return t


def _mathieu_multipliers(w, zeta, h, nu):
    """Floquet multipliers of x'' + 2 zeta w x' + w^2 (1 + h cos nu t) x = 0, from the
    fundamental matrix over one period (solve_ivp, tight tolerances)."""

    def f(t, y):
        Y = y.reshape(2, 2)
        A = np.array([[0.0, 1.0], [-(w**2) * (1 + h * np.cos(nu * t)), -2 * zeta * w]])
        return (A @ Y).ravel()

    T = 2 * np.pi / nu
    sol = solve_ivp(f, (0, T), np.eye(2).ravel(), method="DOP853", rtol=1e-12, atol=1e-13)
    return np.linalg.eigvals(sol.y[:, -1].reshape(2, 2))


def _rpm(nu):
    """Input speed of the pinion whose mesh frequency is nu (rad/s)."""
    return nu / (2 * np.pi) * 60 / ZP


# ------------------------------------------------------------------ Mathieu
@pytest.mark.parametrize("zeta, h", [(0.0, 0.1), (0.01, 0.2), (0.002, 0.05)])
def test_mathieu_multipliers_against_an_independent_floquet_computation(zeta, h):
    t = _torsional_pair({"model": "fourier", "cos": [h]})
    nus = W * np.array([0.7, 1.0, 1.9, 2.0, 2.02, 3.1])
    s = gt.stability(t, input="p", rpm=gt.Sweep(_rpm(nus[0]), _rpm(nus[-1]), 2), damping=zeta)
    assert s.natural_frequencies_hz[1] == pytest.approx(W / (2 * np.pi), rel=1e-12)
    for nu in nus:
        r = gt.stability(t, input="p", rpm=gt.Sweep(_rpm(nu), _rpm(nu) * 1.001, 2), damping=zeta)
        ours = np.sort_complex(r.multipliers[0])
        ref = np.sort_complex(_mathieu_multipliers(W, zeta, h, nu))
        assert r.multipliers.shape == (2, 2)  # the rigid-body mode left out
        np.testing.assert_allclose(np.abs(ours), np.abs(ref), atol=1e-6)
        np.testing.assert_allclose(np.prod(ours), np.prod(ref), atol=1e-6)  # det: damping
        assert r.accuracy < 1e-7


@pytest.mark.parametrize("zeta, h", [(0.0, 0.04), (0.002, 0.04), (0.004, 0.06)])
def test_mathieu_tongue_boundaries_against_the_first_order_closed_form(zeta, h):
    # (nu - 2 w)^2 < w^2 (h^2 / 4 - 4 zeta^2): spec section 5, Nayfeh & Mook
    half = W * np.sqrt(h**2 / 4 - 4 * zeta**2)
    t = _torsional_pair({"model": "fourier", "cos": [h]})
    s = gt.stability(t, input="p", rpm=gt.Sweep(_rpm(1.9 * W), _rpm(2.1 * W), 801), damping=zeta)
    (region,) = s.regions
    assert region.modes == (2,) and region.type == "primary" and region.harmonic == 1
    lo, hi = (2 * np.pi * ZP / 60 * np.array([region.rpm_from, region.rpm_to]) - 2 * W) / W
    # the first-order boundaries, to the second order in h that they neglect
    assert lo == pytest.approx(-half / W, abs=h**2 / 4)
    assert hi == pytest.approx(half / W, abs=h**2 / 4)
    assert (hi - lo) == pytest.approx(2 * half / W, rel=0.05)
    # the screen is the closed form itself
    (scr,) = [r for r in s.screen if r.harmonic == 1]
    nu_scr = 2 * np.pi * ZP / 60 * np.array([scr.rpm_from, scr.rpm_to])
    np.testing.assert_allclose(nu_scr, [2 * W - half, 2 * W + half], rtol=1e-12)


def test_mathieu_tongue_needs_h_above_4_zeta():
    h = 0.04
    for zeta, expect in ((0.9 * h / 4, True), (1.1 * h / 4, False)):
        t = _torsional_pair({"model": "fourier", "cos": [h]})
        s = gt.stability(
            t, input="p", rpm=gt.Sweep(_rpm(1.95 * W), _rpm(2.05 * W), 401), damping=zeta
        )
        assert bool(s.unstable.any()) is expect
        assert bool([r for r in s.screen if r.harmonic == 1]) is expect


# ------------------------------------------------------------------ exact product
def _lateral_pair(phase=0.0):
    t = gt.GearTrain("lateral", units="SI")
    t.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, bearing=(1e8, 1e8), teeth=20)
    t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, bearing=(1e8, 1e8), teeth=60)
    t.add_mesh(
        "p",
        "g",
        stiffness=2e8,
        damping=300.0,
        variation={"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.6, "phase": phase},
    )
    return t


def _two_stage():
    """Mesh frequencies 20 n and 15 n: a common period of 4 and 3 cycles."""
    t = gt.GearTrain("two stage", units="SI")
    t.add_gear("p1", mass=1.0, inertia=2e-4, base_radius=0.02, bearing=(2e8, 2e8), teeth=20)
    t.add_gear("g1", mass=2.0, inertia=3e-3, base_radius=0.04, bearing=(2e8, 2e8), teeth=40)
    t.add_gear("p2", mass=1.5, inertia=6e-4, base_radius=0.03, bearing=(2e8, 2e8), teeth=30)
    t.add_gear("g2", mass=2.5, inertia=4e-3, base_radius=0.045, bearing=(2e8, 2e8), teeth=45)
    t.add_shaft("g1", "p2", stiffness=2e5, damping=2.0)
    t.add_mesh("p1", "g1", stiffness=3e8, damping=200.0,
               variation={"model": "rectangular", "contact_ratio": 1.7, "ratio": 1.5})  # fmt: skip
    t.add_mesh("p2", "g2", stiffness=4e8, damping=200.0,
               variation={"model": "rectangular", "contact_ratio": 1.45, "ratio": 1.4,
                          "phase": 0.3})  # fmt: skip
    return t


def _physical_multipliers(t, rpm, input):
    """Floquet multipliers of M q'' + C q' + K(t) q = 0 in physical coordinates over
    the common period, integrated with solve_ivp piece by piece between the switches."""
    P = parametric(t)
    s = t.speeds(input=input, rpm=rpm)
    f = np.array([s.mesh_hz[e.name] for e in P.elements])
    base = f.min()
    for n in range(1, 50):  # the common period: whole cycles of every mesh
        T = n / base
        if np.allclose(f * T, np.round(f * T), atol=1e-9):
            break
    switches = {0.0, T}
    for e, fe in zip(P.elements, f):
        v = e.variation
        for k in range(-1, int(round(fe * T)) + 1):
            for x in (v.phase, v.phase + v.fraction):
                ts = (k + x) / fe
                if 0 < ts < T:
                    switches.add(ts)
    edges = sorted(switches)
    Minv = np.linalg.inv(P.M)
    n = P.n
    Y = np.eye(2 * n)
    for a, b in zip(edges[:-1], edges[1:]):
        K = P.stiffness(f * (a + b) / 2)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ P.C]])
        sol = solve_ivp(lambda _, y: (A @ y.reshape(2 * n, -1)).ravel(), (a, b), Y.ravel(),
                        method="DOP853", rtol=1e-11, atol=1e-12)  # fmt: skip
        Y = sol.y[:, -1].reshape(2 * n, 2 * n)
    return np.linalg.eigvals(Y), round(float(base * T))


@pytest.mark.parametrize("make, input, rpms", [(_lateral_pair, "p", (2500.0, 5200.0, 9000.0)),
                                               (_two_stage, "p1", (1800.0, 4100.0))])  # fmt: skip
def test_exact_product_against_integration_of_the_same_rectangular_system(make, input, rpms):
    t = make()
    for rpm in rpms:
        r = gt.stability(t, input=input, rpm=[rpm, rpm * 1.0001], damping="element")
        assert r.method == "exact product"
        ref, _ = _physical_multipliers(t, rpm, input)
        # the full system has a multiplier 1 twice (the rigid-body mode's Jordan block);
        # ours leaves it out: compare the rest
        ref = ref[np.argsort(np.abs(ref - 1.0))][2:]
        ours = r.multipliers[0]
        assert len(ours) == len(ref)
        np.testing.assert_allclose(
            np.sort(np.abs(ours)), np.sort(np.abs(ref)), atol=1e-7 * max(1, np.abs(ref).max())
        )


def test_several_meshes_share_a_common_period():
    t = _two_stage()
    r = gt.stability(t, input="p1", rpm=gt.Sweep(1000, 2000, 3), damping=None)
    assert r.period_cycles == {"p1-g1": 4, "p2-g2": 3}  # 20 n : 15 n
    np.testing.assert_allclose(r.mesh_frequency_hz["p1-g1"], 20 * r.speeds_rpm / 60)
    np.testing.assert_allclose(r.mesh_frequency_hz["p2-g2"], 15 * r.speeds_rpm / 60)
    _, cycles = _physical_multipliers(t, 1000.0, "p1")
    assert cycles == 3


def test_constant_stiffness_is_stable_everywhere():
    for variation in (
        {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.0},
        {"model": "fourier", "cos": [0.0]},
    ):
        t = _lateral_pair()
        t.set("p-g", "variation", variation)
        t.set("p-g", "damping", 0.0)
        r = gt.stability(t, input="p", rpm=gt.Sweep(500, 20000, 60), damping=None)
        np.testing.assert_allclose(np.abs(r.multipliers), 1.0, atol=1e-8)  # undamped
        assert not r.unstable.any() and not r.regions and not r.screen
        d = gt.stability(t, input="p", rpm=gt.Sweep(500, 20000, 60), damping=0.01)
        assert np.all(d.max_multiplier < 1.0)


def test_damping_shrinks_the_unstable_regions():
    t = _lateral_pair()
    chart = gt.stability_chart(
        t,
        input="p",
        rpm=gt.Sweep(1000, 15000, 300),
        vary=("damping", [0.0, 0.005, 0.01, 0.02, 0.04]),
    )
    count = chart.unstable.sum(axis=1)
    assert count[0] > 0
    assert np.all(np.diff(count) <= 0) and count[-1] < count[0]
    # the batched chart is the single computation at each value
    one = gt.stability(t, input="p", rpm=gt.Sweep(1000, 15000, 300), damping=0.01)
    np.testing.assert_allclose(chart.max_multiplier[2], one.max_multiplier, rtol=1e-9)


def test_chart_over_contact_ratio_matches_single_computations():
    t = _lateral_pair()
    eps = [1.3, 1.5, 1.8]
    chart = gt.stability_chart(
        t, input="p", rpm=gt.Sweep(2000, 12000, 50), vary=("p-g", "variation.contact_ratio", eps),
        damping=0.01,
    )  # fmt: skip
    assert chart.max_multiplier.shape == (3, 50)
    for i, e in enumerate(eps):
        u = t.copy()
        u.set("p-g", "variation", {**t.table("p-g", "variation"), "contact_ratio": e})
        one = gt.stability(u, input="p", rpm=gt.Sweep(2000, 12000, 50), damping=0.01)
        np.testing.assert_allclose(chart.max_multiplier[i], one.max_multiplier, rtol=1e-9)
    for r in chart.regions:
        assert set(r) >= {"rpm_from", "rpm_to", "value_from", "value_to", "modes", "type"}


def test_exact_labels_agree_with_the_screen():
    # a mild variation, where first order holds: every exact region has the screen's
    # modes and type, and every screened region wider than the grid is found exactly.
    # (With strong variation, e.g. ratio 1.6, higher orders shift and even close some
    # tongues; the exact result, checked above against integration, is the reference.)
    t = _lateral_pair()
    t.set("p-g", "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.2})
    r = gt.stability(t, input="p", rpm=gt.Sweep(3000, 15000, 1200), damping=0.002, harmonics=12)
    assert len(r.regions) >= 3
    for reg in r.regions:
        near = [s for s in r.screen if s.rpm_from <= reg.rpm_to and s.rpm_to >= reg.rpm_from]
        assert any(s.modes == reg.modes and s.type == reg.type for s in near), reg
    step = r.speeds_rpm[1] - r.speeds_rpm[0]
    for s in r.screen:
        if s.rpm_to - s.rpm_from > 4 * step:
            assert any(g.rpm_from <= s.rpm_to and g.rpm_to >= s.rpm_from for g in r.regions), s


# ------------------------------------------------------------------ bad input
def test_bad_input_is_refused_at_the_boundary():
    t = _torsional_pair({"model": "fourier", "cos": [0.1]})
    with pytest.raises(ParameterError, match="no element has a 'variation' table"):
        gt.stability(_torsional_pair(None), input="p", rpm=gt.Sweep(100, 200, 5))
    with pytest.raises(TopologyError, match="teeth"):
        gt.stability(_torsional_pair({"model": "fourier", "cos": [0.1]}, teeth=(0, 0)),
                     input="p", rpm=gt.Sweep(100, 200, 5))  # fmt: skip
    with pytest.raises(ParameterError, match="rpm start must be > 0"):
        gt.stability(t, input="p", rpm=gt.Sweep(0, 200, 5))
    with pytest.raises(ParameterError, match="rpm stop"):
        gt.stability(t, input="p", rpm=gt.Sweep(300, 200, 5))
    with pytest.raises(ParameterError, match="rpm points"):
        gt.stability(t, input="p", rpm=gt.Sweep(100, 200, 1))
    with pytest.raises(ParameterError, match="damping"):
        gt.stability(t, input="p", rpm=gt.Sweep(100, 200, 5), damping=-0.01)
    with pytest.raises(ParameterError, match="damping"):
        gt.stability_chart(t, input="p", rpm=gt.Sweep(100, 200, 5), vary=("damping", [0.01, -1]))
    with pytest.raises(ParameterError, match="contact_ratio must be > 1"):
        gt.stability_chart(
            _lateral_pair(), input="p", rpm=gt.Sweep(100, 200, 5),
            vary=("p-g", "variation.contact_ratio", [1.5, 0.9]),
        )  # fmt: skip


def test_incommensurate_mesh_periods_are_refused():
    t = _two_stage()
    with pytest.raises(ParameterError, match="incommensurate"):
        gt.stability(t, input="p1", rpm=gt.Sweep(100, 200, 5), max_cycles=3)  # needs 4 cycles
    for name, z in (("g1", 211), ("p2", 223)):  # 223 / 211: 211 cycles in the period
        t.set(name, "teeth", z)
    with pytest.raises(ParameterError, match="incommensurate"):
        gt.stability(t, input="p1", rpm=gt.Sweep(100, 200, 5))


# ------------------------------------------------------------------ CLI
#: a spur pair with lateral DOFs and a rectangular mesh stiffness (8 DOF)
TRAIN = Path(__file__).parents[1] / "examples" / "spur_pair_varying.toml"


def test_cli_json_contract(tmp_path, capsys):
    path = TRAIN
    assert main(["stability", str(path), "--input", "p", "--rpm", "1000:15000:200",
                 "--damping", "0.005", "--json"]) == 0  # fmt: skip
    out = json.loads(capsys.readouterr().out)
    assert {"speeds_rpm", "mesh_frequency_hz", "max_multiplier", "unstable", "regions"} <= set(out)
    assert len(out["speeds_rpm"]) == len(out["max_multiplier"]) == len(out["unstable"]) == 200
    np.testing.assert_allclose(
        out["mesh_frequency_hz"]["p-g"], 23 * np.array(out["speeds_rpm"]) / 60
    )
    assert out["regions"]
    for r in out["regions"]:
        assert {"rpm_from", "rpm_to", "modes", "type"} <= set(r)
        assert r["type"] in ("primary", "combination")
        i = [k for k, n in enumerate(out["speeds_rpm"]) if r["rpm_from"] <= n <= r["rpm_to"]]
        assert all(out["unstable"][k] for k in i)
    args = ["stability", str(path), "--input", "p", "--rpm", "1000:15000:20"]
    assert main([*args, "--damping", "element"]) == 0
    assert "unstable" in capsys.readouterr().out


def test_cli_plot_refuses_to_overwrite_and_bad_input_exits_2(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    path = TRAIN
    fig = tmp_path / "s.png"
    args = ["stability", str(path), "--input", "p", "--rpm", "1000:15000:30", "--plot", str(fig)]
    assert main(args) == 0 and fig.stat().st_size > 0
    assert main(args) == 2
    assert "exists" in capsys.readouterr().err
    assert main(args + ["--force"]) == 0
    for bad in (["--rpm", "0:100:5"], ["--rpm", "1:2"], ["--damping", "-1"]):
        assert main(["stability", str(path), "--input", "p", *bad]) == 2
        assert capsys.readouterr().err.startswith("geartrain: error: ")


# ------------------------------------------------------------------ planet phasing
def test_sequential_planet_phasing_suppresses_an_instability():
    """Five planets phased 0, 1/5, ... 4/5 (planetary_5.toml): the mesh harmonic l
    reaches a mode through phase sums over the planets, sum_n exp(-2 pi i l n / 5)
    weighted by the planets' share of the mode. For a rotational mode the weights are
    equal and the sum vanishes unless l is a multiple of 5 (Parker & Lin 2004): the
    screen's strength of mode 24 (rotational) at harmonic 4 is zero phased, not in
    phase. The exact multipliers: the planet pair 15 + 16 is unstable where
    2 f_mesh ~ 2 f_15 with the meshes in phase, and stable there phased."""
    phased = gt.load(Path(__file__).parents[1] / "examples" / "planetary_5.toml")
    meshes = phased.names_of("mesh") + phased.names_of("internal_mesh")
    for m in meshes:
        phased.set(m, "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    in_phase = phased.copy()
    for m in meshes:
        in_phase.set(m, "phase", 0.0)
    rpm = gt.Sweep(19950, 20600, 9)
    a = gt.stability(phased, input="s5.sun", rpm=rpm, damping=0.01)
    b = gt.stability(in_phase, input="s5.sun", rpm=rpm, damping=0.01)
    assert not a.unstable.any() and b.unstable.all()
    assert [(r.modes, r.type, r.harmonic) for r in b.regions] == [((15, 16), "primary", 2)]
    f15 = b.natural_frequencies_hz[14]
    assert b.mesh_frequency_hz["s5.sun-p1"][4] == pytest.approx(f15, rel=0.02)
    wide = gt.Sweep(18000, 26000, 3)
    a, b = (gt.stability(t, input="s5.sun", rpm=wide, damping=0.0) for t in (phased, in_phase))
    assert any(r.modes == (24,) and r.harmonic == 4 for r in b.screen)
    assert not any(r.modes == (24,) and r.harmonic == 4 for r in a.screen)


def test_chart_over_a_plain_field_rebuilds_the_train():
    t = _lateral_pair()
    kx = [5e7, 2e8]
    chart = gt.stability_chart(
        t, input="p", rpm=gt.Sweep(2000, 12000, 30), vary=("p", "bearing.kx", kx), damping=0.01
    )
    for i, k in enumerate(kx):
        u = t.copy()
        u.set("p", "bearing.kx", k)
        one = gt.stability(u, input="p", rpm=gt.Sweep(2000, 12000, 30), damping=0.01)
        np.testing.assert_allclose(chart.max_multiplier[i], one.max_multiplier, rtol=1e-9)
        np.testing.assert_allclose(chart.natural_frequencies_hz[i], one.natural_frequencies_hz)
    assert chart.natural_frequencies_hz[0][1] != chart.natural_frequencies_hz[1][1]
    with pytest.raises(ParameterError, match="changes the mesh periods"):
        gt.stability_chart(
            t, input="p", rpm=gt.Sweep(2000, 12000, 5), vary=("p", "teeth", [20, 21])
        )


def test_damped_rigid_body_velocity_is_kept():
    """Mass-proportional damping C = c M damps the free drive's rotation (C r != 0): its
    velocity stays in the state, its multiplier exp(-c T); only the position's
    multiplier 1 is left out of the full system's."""
    import dataclasses

    from geartrain.analysis.floquet import common_period, floquet, modal_system
    from geartrain.numeric.parametric import cycles_per_revolution

    t = _lateral_pair()
    c = 40.0
    P = parametric(t)
    P = dataclasses.replace(P, C=P.C + c * P.M)
    ms = modal_system(P)
    assert ms.n_rigid_velocities == 1
    period = common_period(cycles_per_revolution(t, P.elements, "p"), ["p-g"])
    rpm = 5200.0
    F = floquet([ms], [P], period, np.array([rpm]))
    T = 60.0 / (period.per_revolution * rpm)
    n = P.n
    Minv = np.linalg.inv(P.M)
    v = P.elements[0].variation
    cuts = sorted({0.0, T, v.phase % 1 * T, (v.phase + v.fraction) % 1 * T})
    Y = np.eye(2 * n)
    for a, b in zip(cuts[:-1], cuts[1:]):
        K = P.stiffness(np.array([(a + b) / 2 / T]))
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ P.C]])
        sol = solve_ivp(lambda _, y: (A @ y.reshape(2 * n, -1)).ravel(), (a, b), Y.ravel(),
                        method="DOP853", rtol=1e-11, atol=1e-12)  # fmt: skip
        Y = sol.y[:, -1].reshape(2 * n, 2 * n)
    ref = np.linalg.eigvals(Y)
    ref = ref[np.argsort(np.abs(ref - 1.0))][1:]  # the position's multiplier 1
    ours = F.multipliers[0, 0]
    np.testing.assert_allclose(np.sort(np.abs(ours)), np.sort(np.abs(ref)), atol=1e-8)
    assert np.min(np.abs(np.abs(ours) - np.exp(-c * T))) < 1e-9


def test_the_periodic_analyses_warn_where_the_train_is_parametrically_unstable():
    """Inside an instability tongue no periodic state exists: the harmonic balance, the
    time-varying run-up and the simulation (full contact) say so instead of returning
    numbers that look steady (the tongue of examples/spur_pair_varying.toml at 1 %
    modal damping, 8839-8960 rpm, from gt.stability)."""
    from geartrain.errors import GearTrainWarning

    t = gt.load(TRAIN)
    t.set("p-g", "ste", 1e-6)
    (region,) = gt.stability(t, input="p", rpm=gt.Sweep(8000, 9500, 61), damping=0.01).regions
    inside = (region.rpm_from + region.rpm_to) / 2
    with pytest.warns(GearTrainWarning, match="periodic: .* parametrically unstable at"):
        gt.periodic(t, input="p", rpm=inside, damping=0.01)
    with pytest.warns(GearTrainWarning, match="simulate: .* parametrically unstable"):
        gt.simulate(t, 0.002, input="p", rpm=inside, damping=0.01)
    with pytest.warns(GearTrainWarning, match=r"runup \(time_varying\): .* unstable at"):
        gt.runup(t, input="p", rpm=gt.Sweep(8900, 9400, 3), damping=0.01, time_varying=True)
    gt.periodic(t, input="p", rpm=7000, damping=0.01)  # outside: no warning (an error here)


def test_cli_says_undamped_and_json_names_the_unit_system(capsys):
    from geartrain.cli import main

    args = ["stability", str(TRAIN), "--input", "p", "--rpm", "500:12000:20"]
    assert main([*args, "--damping", "element"]) == 0
    assert "undamped (--damping element, and no element carries damping)" in capsys.readouterr().out
    assert main([*args, "--damping", "0"]) == 0
    assert "undamped (--damping 0)" in capsys.readouterr().out
    assert main(["stability", str(TRAIN), "--input", "p", "--rpm", "500:12000:20", "--json"]) == 0
    units = json.loads(capsys.readouterr().out)["units"]
    assert units["system"] == gt.load(TRAIN).units and units["rpm_from"].startswith("rpm")


def test_cli_runup_time_varying_needs_a_varying_mesh(capsys):
    from geartrain.cli import main

    model_c = Path(__file__).parents[1] / "examples" / "model_c_teeth.toml"
    args = ["runup", str(model_c), "--input", "driver", "--rpm", "300:6000:5", "--time-varying"]
    assert main(args) == 2
    assert "--time-varying: no mesh of train" in capsys.readouterr().err
