"""Periodic steady state by harmonic balance (geartrain.analysis.hill, issue 15 item 3).

Independent sources: today's frequency response (constant stiffness), time
integration of the same linear time-varying equations with scipy's solve_ivp
(tests/hill_reference.py: long runs from rest for small trains, shooting for Model C),
and the physical law that an input at f_x not on a mesh harmonic responds only at
|f_x + k f_mesh|.
"""

import cmath
import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest
from hill_reference import TimeModel

import geartrain as gt
from geartrain.analysis.hill import HillSystem, periodic, steady_state
from geartrain.errors import ParameterError, TopologyError

EXAMPLES = Path(__file__).parents[1] / "examples"
RECT = {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5, "phase": 0.1}


def _pair(variation=None, bearing="rigid", driver=False, **mesh):
    """A spur pair; ``driver`` adds a driving inertia on a shaft (3 torsional DOFs)."""
    t = gt.GearTrain("pair", units="SI")
    if driver:
        t.add_inertia("m", inertia=1e-3)
    t.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, teeth=20, bearing=bearing)
    t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, teeth=60, bearing=bearing)
    if driver:
        t.add_shaft("m", "p", stiffness=2e5)
    mesh = {"stiffness": 2e8, "ste": 1e-6, "friction": 0.0, **mesh}
    t.add_mesh("p", "g", variation=variation, **mesh)
    return t


def _model_c(varying=True):
    t = gt.load(EXAMPLES / "model_c_teeth.toml")
    for m in ("p1-g1", "p2-g2"):
        t.set(m, "friction", 0.0)
    if varying:
        t.set("p1-g1", "variation", {"model": "rectangular", "contact_ratio": 1.55, "ratio": 1.6})
        t.set(
            "p2-g2",
            "variation",
            {"model": "rectangular", "contact_ratio": 1.7, "ratio": 1.4, "phase": 0.3},
        )
    return t


def _line_values(r, freqs, names):
    cols = [r.outputs.index(o) for o in names]
    return np.array([r.spectrum.values[r.line(f)][cols] for f in freqs])


def _close(a, b, rtol, names=None):
    """Per output column, ``|a - b| <= rtol * max |b|``; a column below 1e-6 of its
    kind's largest (a force the inputs do not reach, zero but for the integrator's
    rounding) is held to ``rtol`` of that kind's largest."""
    scale = np.abs(b).max(axis=0)
    if names is not None:
        kinds = {}
        for j, o in enumerate(names):
            kinds[o[0]] = max(kinds.get(o[0], 0.0), scale[j])
        top = np.array([kinds[o[0]] for o in names])
        scale = np.where(scale < 1e-6 * top, top, scale)
    err = np.abs(a - b).max(axis=0) / scale
    assert err.max() <= rtol, (err.max(), err)


# --- constant stiffness: today's FRF ---------------------------------------------------


@pytest.mark.parametrize(
    "damping", [0.03, gt.RayleighDamping(alpha=20.0, beta=2e-6), "element"], ids=str
)
def test_constant_stiffness_equals_the_frf_at_every_mesh_order(damping):
    t = gt.load(EXAMPLES / "model_c_teeth.toml")  # friction on: STE and friction inputs
    if damping == "element":
        for c in ("p1-g1", "p2-g2", "p1", "g1", "p2", "g2"):
            gt.set_damping_ratio(t, c, 0.04)
    exc = gt.Excitation()
    r = periodic(t, "driver", 2600, damping=damping, excitation={1: exc, 2: exc})
    assert r.harmonics <= 64 and r.truncation_error == 0.0  # nothing couples harmonics
    f_mesh = r.fundamental_hz
    assert f_mesh == pytest.approx(21 * 2600 / 60)
    for h in (1, 2):
        ref = gt.frf(
            t, [h * f_mesh], damping=damping, excitation=dataclasses.replace(exc, harmonic=h)
        )
        hb = r.spectrum.values[r.line(h * f_mesh)]
        assert r.frequency_hz[r.line(h * f_mesh)] == pytest.approx(h * f_mesh, rel=1e-14)
        np.testing.assert_allclose(hb, ref.values[0], rtol=0, atol=1e-10 * np.abs(ref.values).max())
    others = [
        i
        for i, f in enumerate(r.frequency_hz)
        if not np.isclose(f / f_mesh % 1, 0) or f / f_mesh > 2.5
    ]
    assert np.abs(r.spectrum.values[others]).max() <= 1e-12 * np.abs(r.spectrum.values).max()


def test_constant_stiffness_torque_ripple_equals_the_frf():
    t = gt.load(EXAMPLES / "model_c_teeth.toml")
    r = periodic(
        t,
        "driver",
        1800,
        damping=0.02,
        excitation=gt.Excitation(ste=False, friction=False),
        torque={"driver": {3.0: 2.0 - 1.0j}},
    )
    f = 3 * 1800 / 60
    ref = gt.frf(
        t,
        [f],
        damping=0.02,
        excitation=gt.Excitation(ste=False, friction=False, torque={"driver": 2.0 - 1.0j}),
    )
    i = r.line(f)
    assert r.frequency_hz[i] == pytest.approx(f, rel=1e-12)
    np.testing.assert_allclose(
        r.spectrum.values[i], ref.values[0], rtol=0, atol=1e-10 * np.abs(ref.values).max()
    )


# --- time integration -----------------------------------------------------------------


@pytest.mark.parametrize(
    "variation, driver, rpm",
    [
        (RECT, False, 2000.0),
        ({"model": "fourier", "cos": [0.2, 0.05], "sin": [0.1, 0.0, 0.02]}, False, 9000.0),
        (RECT, True, 2600.0),
    ],
    ids=["rectangular-2dof", "fourier-2dof", "rectangular-3dof"],
)
def test_harmonic_balance_equals_long_time_integration(variation, driver, rpm):
    t = _pair(variation, driver=driver)
    zeta = 0.08
    r = periodic(t, "p", rpm, damping=zeta, tol=1e-9, orders=10)
    fm = r.fundamental_hz
    assert fm == pytest.approx(20 * rpm / 60)
    tm = TimeModel(t, zeta, r.mesh_hz, [(fm, {("p-g", "ste"): 1e-6})])
    names = [o for o in tm.ch.outputs if o[0] in ("mesh_force", "dte")]
    rows = [tm.ch.outputs.index(o) for o in names]
    periods = tm.settling_periods(fm)
    Y, _ = tm.fourier(1 / fm, periods, rows, list(range(7)), fm)
    _close(_line_values(r, np.arange(7) * fm, names), Y, 1e-6)


def test_element_damping_harmonic_balance_equals_long_time_integration():
    """Element damping: the direct (non-modal) path, and the mesh force's damping part
    c (delta' - epsilon') beside the rho-scaled elastic part."""
    t = _pair(RECT, driver=True)
    for c in ("p-g", "m=p"):
        gt.set_damping_ratio(t, c, 0.15)
    r = periodic(t, "p", 2600, damping="element", tol=1e-9, orders=10)
    fm = r.fundamental_hz
    tm = TimeModel(t, 0.0, r.mesh_hz, [(fm, {("p-g", "ste"): 1e-6})], element_damping=True)
    names = [o for o in tm.ch.outputs if o[0] in ("mesh_force", "dte", "shaft_torque")]
    rows = [tm.ch.outputs.index(o) for o in names]
    Y, _ = tm.fourier(1 / fm, tm.settling_periods(fm), rows, list(range(6)), fm)
    _close(_line_values(r, np.arange(6) * fm, names), Y, 1e-6, names)


def test_model_c_harmonic_balance_equals_the_integrated_periodic_state():
    t = _model_c()
    zeta = 0.05
    r = periodic(t, "driver", 2600, damping=zeta, tol=1e-8)
    fm = r.fundamental_hz
    lines = [(fm, {(m, "ste"): 5e-5 for m in ("p1-g1", "p2-g2")})]
    tm = TimeModel(t, zeta, r.mesh_hz, lines)
    names = [o for o in tm.ch.outputs if o[0] in ("mesh_force", "dte", "bearing_force")]
    rows = [tm.ch.outputs.index(o) for o in names]
    # the periodic orbit of the integration by shooting (its slow torsional modes
    # would take ~1000 mesh periods to settle from rest), then one more period
    x0 = tm.periodic_start(1 / fm)
    Y, x1 = tm.fourier(1 / fm, 1, rows, list(range(6)), fm, x0=x0)
    assert np.abs(x1 - x0).max() <= 1e-8 * np.abs(x0).max()  # it is periodic
    _close(_line_values(r, np.arange(6) * fm, names), Y, 1e-6, names)


def test_time_series_is_the_integrated_dte():
    t = _pair(RECT)
    r = periodic(t, "p", 2000, damping=0.06, tol=1e-9, orders=400)
    fm = r.fundamental_hz
    tm = TimeModel(t, 0.06, r.mesh_hz, [(fm, {("p-g", "ste"): 1e-6})])
    row = tm.ch.outputs.index(("dte", "p-g", None))
    x = tm.integrate(np.zeros(2 * tm.n), 0.0, 11 / fm)[0]
    _, pieces = tm.integrate(x, 11 / fm, 12 / fm, nodes=8)
    tn = np.concatenate([p[0] for p in pieces])
    ode = np.concatenate([tm.outputs(p[0], p[2], p[3], [row], {})[:, 0] for p in pieces])
    hb = r.time_series(tn)[:, r.outputs.index(("dte", "p-g", None))]
    assert np.abs(hb - ode).max() <= 1e-6 * np.abs(ode).max()


# --- truncation -----------------------------------------------------------------------


def test_truncation_error_falls_with_h_and_bounds_the_true_error():
    t = _pair(RECT, bearing=(1e8, 1e8))
    S = HillSystem(t, damping=0.04)
    ref = steady_state(S, "p", 2500, harmonics=4096, orders=6)
    errs = []
    for H in (32, 64, 128, 256):
        r = steady_state(S, "p", 2500, harmonics=H, orders=6)
        true = np.abs(r.spectrum.values - ref.spectrum.values).max(0) / np.abs(
            ref.spectrum.values
        ).max(0).clip(1e-300)
        big = np.abs(ref.spectrum.values).max(0) > 1e-9 * np.abs(ref.spectrum.values).max()
        errs.append(true[big].max())
        # the estimate (change from H/2 to H) is above the error that remains at H
        assert r.truncation_error >= errs[-1]
    # a jump in stiffness: algebraic convergence, about H^-3 (a factor ~8 a doubling)
    assert all(b < a / 4 for a, b in zip(errs, errs[1:])), errs
    auto = steady_state(S, "p", 2500, tol=1e-7, orders=6)
    assert auto.truncation_error <= 1e-7 and auto.tol == 1e-7
    assert (
        np.abs(auto.spectrum.values - ref.spectrum.values).max()
        <= 1e-7 * np.abs(ref.spectrum.values).max()
    )


# --- sidebands: a physical law --------------------------------------------------------


def test_a_torque_ripple_off_the_mesh_harmonics_responds_only_at_its_sidebands():
    """Torque at 3x the pinion speed, meshes at 20x: the periodic state (period one pinion
    revolution) has lines only at |3 + 20 k| shaft orders; the integrated response shows
    the same lines and nothing else."""
    t = _pair(RECT, ste=0.0)
    rpm, zeta = 2000.0, 0.06
    r = periodic(
        t,
        "p",
        rpm,
        damping=zeta,
        excitation=gt.Excitation(ste=False),
        torque={"p": {3.0: 0.4}},
        tol=1e-9,
        orders=2,
    )
    fs = rpm / 60
    order = r.frequency_hz / fs
    assert np.allclose(order, np.round(order))
    assert {int(round(o)) % 20 for o in order} == {3, 17}  # |3 + 20 k|
    tm = TimeModel(t, zeta, r.mesh_hz, [(3 * fs, {("p", "torque"): 0.4})])
    names = [("mesh_force", "p-g", None), ("dte", "p-g", None)]
    rows = [tm.ch.outputs.index(o) for o in names]
    Y, _ = tm.fourier(1 / fs, 3, rows, list(range(44)), fs)
    on = np.array([h % 20 in (3, 17) for h in range(44)])
    scale = np.abs(Y).max(0)
    assert np.abs(Y[~on]).max(0).max() <= 1e-9 * scale.max()  # nothing between sidebands
    assert np.all(np.abs(Y[on]).max(0) > 1e-3 * scale)
    _close(_line_values(r, np.arange(44)[on] * fs, names), Y[on], 1e-6)


def test_rectangular_stiffness_spreads_one_ste_harmonic_over_every_mesh_harmonic():
    """With constant stiffness only the STE's own mesh harmonic responds; the rectangle's
    rho(t) epsilon(t) and rho-scaled force feed every harmonic; a free pair (nothing
    reacts a torque) carries no mean dynamic force."""
    const = periodic(_pair(), "p", 2000, damping=0.05)
    vary = periodic(
        _pair({"model": "rectangular", "contact_ratio": 1.5, "ratio": 1.8}), "p", 2000, damping=0.05
    )
    fm = const.fundamental_hz
    F0 = np.abs(const.mesh_force("p-g"))
    F1 = np.abs(vary.mesh_force("p-g"))
    k0 = np.round(const.frequency_hz / fm).astype(int)  # each reports its own lines
    k = np.round(vary.frequency_hz / fm).astype(int)
    assert F0[k0 != 1].max() <= 1e-12 * F0.max()
    assert F1[(k >= 2) & (k <= 6)].min() > 1e-3 * F1.max()
    assert F1[k == 0].max() <= 1e-9 * F1.max()  # a free pair carries no mean force


# --- a seeded fuzz --------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(3))
def test_fuzz_harmonic_balance_against_time_integration(seed):
    rng = np.random.default_rng(1500 + seed)
    if rng.random() < 0.5:
        var = {
            "model": "rectangular",
            "contact_ratio": float(rng.uniform(1.1, 1.9)),
            "ratio": float(rng.uniform(1.1, 2.0)),
            "phase": float(rng.uniform(0, 1)),
        }
    else:
        var = {
            "model": "fourier",
            "cos": list(rng.uniform(-0.15, 0.15, 3)),
            "sin": list(rng.uniform(-0.15, 0.15, 2)),
        }
    t = gt.GearTrain("fuzz", units="SI")
    zp, zg = int(rng.integers(15, 30)), int(rng.integers(30, 80))
    for name, z in (("p", zp), ("g", zg)):
        rb = 0.001 * z
        t.add_gear(
            name,
            mass=1.0,
            inertia=float(rng.uniform(0.3, 1.0)) * rb**2,
            base_radius=rb,
            teeth=z,
            bearing="rigid",
        )
    t.add_mesh(
        "p", "g", stiffness=float(rng.uniform(1e8, 5e8)), ste=1e-6, friction=0.0, variation=var
    )
    fn = t.modes().frequencies_hz[-1]
    fm = fn * rng.uniform(0.25, 1.4)
    rpm = fm * 60 / zp
    zeta = float(rng.uniform(0.05, 0.1))
    r = periodic(t, "p", rpm, damping=zeta, tol=1e-9, orders=10)
    tm = TimeModel(t, zeta, r.mesh_hz, [(fm, {("p-g", "ste"): 1e-6})])
    names = [("mesh_force", "p-g", None), ("dte", "p-g", None)]
    rows = [tm.ch.outputs.index(o) for o in names]
    periods = tm.settling_periods(fm)
    Y, _ = tm.fourier(1 / fm, periods, rows, list(range(5)), fm)
    _close(_line_values(r, np.arange(5) * fm, names), Y, 1e-6)


# --- results and bad input ------------------------------------------------------------


def test_to_dict_is_json_and_time_series_reconstructs_the_lines():
    r = periodic(_pair(RECT), "p", 2000, damping=0.05, orders=4)
    d = json.loads(json.dumps(r.to_dict()))
    assert d["fundamental_hz"] == pytest.approx(2000 / 3)
    assert d["orders"] == pytest.approx(list(range(len(d["frequency_hz"]))))
    out = next(o for o in d["outputs"] if o["kind"] == "mesh_force")
    tt = np.linspace(0, 3 / r.fundamental_hz, 7)
    manual = sum(
        a * np.cos(2 * np.pi * f * tt + np.radians(ph))
        for f, a, ph in zip(d["frequency_hz"], out["amplitude"], out["phase_deg"])
    )
    np.testing.assert_allclose(
        r.time_series(tt)[:, r.outputs.index(("mesh_force", "p-g", None))],
        manual,
        rtol=1e-12,
        atol=1e-12 * max(out["amplitude"]),
    )
    assert "amplitude" in d["units"] and d["harmonics"] == r.harmonics


def test_bad_input_is_refused_naming_the_field():
    t = _pair(RECT)
    with pytest.raises(ParameterError, match="rpm must be"):
        periodic(t, "p", 0.0)
    with pytest.raises(ParameterError, match="harmonics must be"):
        periodic(t, "p", 1000.0, harmonics=0)
    with pytest.raises(ParameterError, match="tol must be"):
        periodic(t, "p", 1000.0, tol=2.0)
    with pytest.raises(TopologyError, match="unknown node 'x'"):
        periodic(t, "p", 1000.0, torque={"x": {1.0: 1.0}})
    with pytest.raises(ParameterError, match="shaft order"):
        periodic(t, "p", 1000.0, torque={"p": {-1.0: 1.0}})
    with pytest.raises(ParameterError, match="torque=\\{node"):
        periodic(t, "p", 1000.0, excitation=gt.Excitation(torque={"p": 1.0}))
    with pytest.raises(TopologyError, match="unknown input body"):
        periodic(t, "q", 1000.0)
    c = _model_c()
    c.set("g1", "teeth", 97)  # mesh frequencies 29/97 apart: no practical fundamental
    with pytest.raises(ParameterError, match="no common fundamental"):
        periodic(c, "driver", 1000.0)
    u = gt.GearTrain("untoothed", units="SI")
    u.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, bearing="rigid")
    u.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, bearing="rigid")
    u.add_mesh("p", "g", stiffness=2e8, ste=1e-6, variation=RECT)
    with pytest.raises(TopologyError, match="give its gears `teeth`"):
        periodic(u, "p", 1000.0)


# --- the run-up with the time-varying stiffness ----------------------------------------


def test_time_varying_runup_with_constant_stiffness_is_todays_runup():
    t = _pair(bearing=(1e8, 1e8), friction=0.03)
    kw = dict(input="p", rpm=gt.Sweep(500, 12000, 6), orders=(1, 2, 3), damping=0.03, load=400.0)
    lti = gt.runup(t, **kw)
    tv = gt.runup(t, **kw, time_varying=True)
    assert [c.name for c in tv.components] == [c.name for c in lti.components]
    for k in (1, 2, 3, "total"):
        a, b = tv.mesh_force["p-g"][k], lti.mesh_force["p-g"][k]
        np.testing.assert_allclose(a, b, rtol=1e-10)
        np.testing.assert_allclose(tv.bearing_force["p"][k], lti.bearing_force["p"][k], rtol=1e-10)
    np.testing.assert_allclose(tv.k_v["p-g"], lti.k_v["p-g"], rtol=1e-12)


def test_time_varying_runup_takes_the_periodic_lines_at_each_speed():
    t = _pair(RECT, bearing=(1e8, 1e8))
    r = gt.runup(
        t, input="p", rpm=gt.Sweep(1000, 9000, 3), orders=(1, 2), damping=0.03, time_varying=True
    )
    lti = gt.runup(t, input="p", rpm=gt.Sweep(1000, 9000, 3), orders=(1, 2), damping=0.03)
    for i, n in enumerate(r.speeds_rpm):
        p = periodic(
            t, "p", n, damping=0.03, excitation={1: gt.Excitation(), 2: gt.Excitation()}, orders=2
        )
        for k in (1, 2):
            F = abs(p.mesh_force("p-g")[p.line(k * p.fundamental_hz)])
            assert r.mesh_force["p-g"][k][i] == pytest.approx(F, rel=1e-12)
    # the stiffness variation moves the forces (sidebands feed every order)
    assert not np.allclose(r.mesh_force["p-g"][1], lti.mesh_force["p-g"][1], rtol=1e-3)
    with pytest.raises(ParameterError, match="time_varying"):
        gt.runup(t, input="p", rpm=gt.Sweep(1000, 9000, 3), time_varying="yes")


def test_an_ste_given_as_a_function_of_frequency_is_evaluated_at_the_mesh_frequency():
    t = _pair(RECT)
    seen = []

    def ste(f_hz):
        seen.append(np.array(f_hz))
        return 2e-6 * np.ones_like(f_hz)

    a = periodic(t, "p", 1800, damping=0.05, excitation=gt.Excitation(ste=ste))
    b = periodic(t, "p", 1800, damping=0.05, excitation=gt.Excitation(ste=2e-6))
    assert any(np.allclose(f, [600.0]) for f in seen)  # 20 teeth at 1800 rpm
    np.testing.assert_allclose(a.spectrum.values, b.spectrum.values, rtol=0, atol=0)


def test_cli_runup_time_varying(tmp_path, capsys):
    from geartrain.cli import main

    path = tmp_path / "pair.toml"
    gt.save(_pair(RECT, bearing=(1e8, 1e8)), path)
    args = ["runup", str(path), "--input", "p", "--rpm", "1000:9000:3", "--json"]
    assert main(args) == 0
    lti = json.loads(capsys.readouterr().out)
    assert main([*args, "--time-varying"]) == 0
    tv = json.loads(capsys.readouterr().out)
    direct = gt.runup(
        _pair(RECT, bearing=(1e8, 1e8)), input="p", rpm=gt.Sweep(1000, 9000, 3), time_varying=True
    )
    np.testing.assert_allclose(tv["mesh_force"]["p-g"]["total"], direct.mesh_force["p-g"]["total"])
    assert tv["mesh_force"]["p-g"]["total"] != lti["mesh_force"]["p-g"]["total"]


def test_a_mesh_phase_delays_the_whole_periodic_state():
    """The mesh's own ``phase`` gamma lags its STE and its stiffness alike: the periodic
    state is the same one delayed by gamma mesh periods, each line k turned by
    exp(-2 pi i k gamma) (time invariance)."""
    var = {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5}
    a = periodic(_pair(var), "p", 2400, damping=0.05, tol=1e-9, orders=10)
    b = periodic(_pair(var, phase=0.3), "p", 2400, damping=0.05, tol=1e-9, orders=10)
    turn = np.exp(-2j * np.pi * a.orders * 0.3)[:, None]
    np.testing.assert_allclose(
        b.spectrum.values,
        a.spectrum.values * turn,
        rtol=0,
        atol=1e-9 * np.abs(a.spectrum.values).max(),
    )


def test_time_varying_runup_carries_an_ste_series_and_refuses_a_turning_carrier():
    t = _pair({"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5}, ste=0.0)
    t.set("p-g", "ste_orders", {"amplitude": [1e-6, 2e-7]})
    # the series reaches the periodic state at every speed (docs/contact.md, *The STE
    # in the time domain*): order 2 answers where order 1 alone would be its sideband
    r = gt.runup(t, input="p", rpm=gt.Sweep(500, 6000, 4), time_varying=True)
    assert tuple(r.orders) == (1, 2)
    assert all(np.max(c.mesh_force["p-g"]) > 0 for c in r.components)
    wind = gt.load(Path(__file__).parent.parent / "examples" / "wind_turbine.toml")
    with pytest.raises(ParameterError, match="turning carrier"):
        gt.runup(wind, input="rotor", rpm=gt.Sweep(5, 20, 3), time_varying=True)


def test_the_time_varying_analyses_read_an_ste_series_term_per_order():
    """A series' term h acts at mesh order h exactly as a flat STE of that amplitude
    given at that order alone (superposition: the train is linear)."""
    var = {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5}
    t = _pair(var, ste=0.0)
    t.set("p-g", "ste_orders", {"amplitude": [1e-6, 2e-7], "phase": [0.0, 30.0]})
    flat = _pair(var, ste=0.0)
    r = gt.periodic(t, input="p", rpm=3000, damping=0.05, harmonics=32)
    two = cmath.exp(-1j * math.radians(30.0)) * 2e-7
    by_order = {1: gt.Excitation(ste=1e-6), 2: gt.Excitation(ste={"p-g": lambda f: two + 0 * f})}
    q = gt.periodic(flat, input="p", rpm=3000, damping=0.05, harmonics=32, excitation=by_order)
    scale = np.abs(q.spectrum.values).max()
    assert scale > 0
    np.testing.assert_allclose(r.spectrum.values, q.spectrum.values, rtol=0, atol=1e-12 * scale)
    kw = dict(input="p", rpm=3000, damping=0.05, steps_per_period=64, outputs=["dte"])
    s = gt.simulate(t, 0.01, **kw)
    s1 = gt.simulate(flat, 0.01, excitation=gt.Excitation(ste=1e-6), **kw)
    s2 = gt.simulate(flat, 0.01, excitation=dataclasses.replace(by_order[2], harmonic=2), **kw)
    x, y = s.dte("p-g"), s1.dte("p-g") + s2.dte("p-g")
    assert np.abs(x - y).max() <= 1e-9 * np.ptp(y)


def test_default_periodic_state_keeps_every_harmonic_a_long_integration_from_rest_shows():
    """Issue 23's case: examples/spur_pair_varying.toml, 1 um of STE, zeta = 0.02, 1500
    rpm (stable). With no option given the balance grows from the excitation's own
    line until the DTE waveform settles, and agrees over one period with a time
    integration from rest (gt.simulate at its default accuracy, 200 mesh periods: the
    slowest mode's transient decays to ~1e-6) to 1e-4 of its range; the former
    default of 10 reported mesh orders drops a resonant higher harmonic (~2 %)."""
    t = gt.load(Path(__file__).parents[1] / "examples" / "spur_pair_varying.toml")
    t.set("p-g", "ste", 1e-6)
    r = periodic(t, "p", 1500.0, damping=0.02)
    assert r.tol == 1e-6 and r.truncation_error <= 1e-6
    fm = r.fundamental_hz
    s = gt.simulate(t, 200 / fm, input="p", rpm=1500.0, damping=0.02, initial="rest",
                    outputs=["dte"])  # fmt: skip
    assert s.accuracy <= 1e-3
    last = s.t > s.t[-1] - 1 / fm - 1e-12
    x = s.dte("p-g")[last]
    j = r.outputs.index(("dte", "p-g", None))
    y = r.time_series(s.t[last])[:, j]
    assert np.abs(x - y).max() <= 1e-4 * np.ptp(y)
    short = periodic(t, "p", 1500.0, damping=0.02, orders=10)
    assert np.abs(x - short.time_series(s.t[last])[:, j]).max() > 1e-2 * np.ptp(y)
