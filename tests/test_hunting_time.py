"""Hunting orders in the time domain (issue 24, item 1 of "hunting"): with pitch
deviations a mesh's contact STE repeats over the hunting cycle of ``L`` mesh cycles;
gt.periodic and gt.simulate take its every line ``q / L`` (docs/contact.md, *Hunting
orders in the dynamics*).

Independent checks: the FRF at each hunting order (a time-invariant mesh); one
harmonic balance over the hunting cycle as its base period (the classes ``q mod L``
are then solved together, not apart); a simulation from rest, which knows nothing of
harmonics; superposition of the mesh orders and the hunting lines."""

from fractions import Fraction

import numpy as np
import pytest
from test_contact_chain import TRAIN

import geartrain as gt
from geartrain.analysis.hill import HillSystem
from geartrain.analysis.orders import hunting_lines, series_orders
from geartrain.errors import GearTrainWarning

MESH = "pinion-wheel"
RPM = 1500.0
FM = RPM / 60 * 25  # the pinion (25 teeth) turns with the motor
PERIOD = 25  # one displaced pinion tooth: the STE repeats every 25 mesh cycles
PITCH = ", ".join(["4e-6", "-4e-6"] + ["0.0"] * 23)


def _train(varying: bool, orders: int = 4, wheel: bool = False) -> gt.GearTrain:
    src = TRAIN.replace(
        'flank = { tip_relief = "8 um", tip_relief_diameter = "77 mm" }',
        f"flank = {{ pitch_deviations = [{PITCH}] }}",
    ).replace(
        'ste = { model = "contact", torque = "150 N m" }',
        f'ste = {{ model = "contact", torque = "150 N m", positions = 32, orders = {orders} }}',
    )
    if wheel:  # the wheel's teeth too: lines at multiples of 1/25 and of 1/50
        src = src.replace(
            "bore = 0.04\n", 'bore = 0.04\nflank = { pitch_spread = { std = "2 um", seed = 3 } }\n'
        )
    if not varying:
        src = src.replace('variation = { model = "contact" }\n', "")
    return gt.loads(src)


@pytest.fixture(scope="module")
def steady():
    return _train(False)


@pytest.fixture(scope="module")
def varying():
    return _train(True)


def test_default_lines_are_the_series_lines_above_rounding(steady):
    system = HillSystem(steady, damping=0.03)
    cycles, terms = next(iter(system.hunting.values()))
    assert cycles == 50
    lines = hunting_lines(system.hunting)
    # a pinion tooth's deviation repeats every 25 mesh cycles: lines k / 25 only, the
    # odd q / 50 are the contact FFT's rounding (below 1e-12 of the largest)
    assert lines and all((h * PERIOD).denominator == 1 and h.denominator > 1 for h in lines)
    a = np.abs(terms)
    odd = a[0::2]
    assert odd.max() < 1e-12 * a.max()
    assert len(lines) == 4 * PERIOD - 4  # every k / 25 up to order 4 but the mesh orders


def test_periodic_at_each_hunting_order_is_the_frf_there(steady):
    r = gt.periodic(steady, "motor", RPM, damping=0.03)
    assert r.fundamental_hz == pytest.approx(FM, rel=1e-12)
    for h in (Fraction(1, 25), Fraction(7, 25), Fraction(31, 25), 1, 2):
        f = float(h) * FM
        i = r.line(f)
        assert r.frequency_hz[i] == pytest.approx(f, rel=1e-12)
        want = gt.frf(steady, [f], damping=0.03, excitation=gt.Excitation(harmonic=h))
        np.testing.assert_allclose(r.spectrum.values[i], want.values[0], rtol=1e-10, atol=0)
        assert abs(r.mesh_force(MESH)[i]) > 0
    # one hunting order asked for alone: its line only
    one = gt.periodic(
        steady, "motor", RPM, damping=0.03, excitation={Fraction(7, 25): gt.Excitation()}
    )
    assert np.allclose(one.frequency_hz[np.abs(one.mesh_force(MESH)) > 0], 7 / 25 * FM)


def test_classes_apart_equal_one_balance_over_the_hunting_cycle(varying):
    """Second method: the balance whose base period is the hunting cycle (f_m / 25,
    the stiffness at every 25th harmonic), all lines in one system."""
    H = 128
    r = gt.periodic(varying, "motor", RPM, damping=0.03, harmonics=H)
    system = HillSystem(varying, damping=0.03)
    own = series_orders(system.series) + hunting_lines(system.hunting)
    by = {h: gt.Excitation(harmonic=h) for h in own}
    f0, p, per = system.frequencies("motor", [MESH])
    slow = {m: v * PERIOD for m, v in p.items()}
    groups = system.input_lines(RPM, f0 / PERIOD, slow, per, by, {})
    assert list(groups) == [0.0]  # one group: every line a harmonic of f_m / 25
    freq, Y = system.lines(RPM, f0 / PERIOD, slow, groups, H * PERIOD, H * PERIOD)
    at = {round(f / FM * PERIOD): i for i, f in enumerate(freq)}
    top = np.abs(Y).max(axis=0)
    inner = r.frequency_hz <= H / 4 * FM  # away from either truncation's edge
    assert inner.sum() > 2 * PERIOD * 4
    for i in np.flatnonzero(inner):
        j = at[round(r.frequency_hz[i] / FM * PERIOD)]
        assert np.all(np.abs(r.spectrum.values[i] - Y[j]) <= 1e-10 * top)
    # the hunting lines carry response of their own, which the variation spreads
    hunt = np.abs(np.round(r.orders * PERIOD) % PERIOD) > 0
    assert np.abs(r.mesh_force(MESH)[hunt]).max() > 1e-3 * np.abs(r.mesh_force(MESH)).max()


def test_superposition_of_mesh_orders_and_hunting_lines(varying):
    H = 64
    system = HillSystem(varying, damping=0.03)
    mesh = {h: gt.Excitation() for h in series_orders(system.series)}
    hunt = {h: gt.Excitation() for h in hunting_lines(system.hunting)}
    kw = dict(damping=0.03, harmonics=H)
    both = gt.periodic(varying, "motor", RPM, **kw)
    a = gt.periodic(varying, "motor", RPM, excitation=mesh, **kw)
    b = gt.periodic(varying, "motor", RPM, excitation=hunt, **kw)
    total = {}
    for r in (a, b):
        for f, y in zip(r.frequency_hz, r.spectrum.values):
            k = round(f / FM * PERIOD)
            total[k] = total.get(k, 0) + y
    assert len(total) == len(both.frequency_hz)
    top = np.abs(both.spectrum.values).max(axis=0)
    for f, y in zip(both.frequency_hz, both.spectrum.values):
        assert np.all(np.abs(total[round(f / FM * PERIOD)] - y) <= 1e-12 * top)


@pytest.fixture(scope="module")
def from_rest(varying):
    # four STE periods (0.16 s), the first two dropped: the slowest mode (~ 225 Hz at
    # 10 % damping) decays by e^-28 before the window
    return gt.simulate(varying, 4 * PERIOD / FM, input="motor", rpm=RPM, damping=0.1,
                       initial="rest")  # fmt: skip


@pytest.fixture(scope="module")
def damped(varying):
    return gt.periodic(varying, "motor", RPM, damping=0.1)


def test_simulation_from_rest_settles_on_the_periodic_state(from_rest, damped):
    s, p = from_rest, damped
    assert s.cycles == PERIOD
    w = s.window
    assert (w.stop - w.start) % (PERIOD * s.steps_per_period) == 0
    every = slice(w.start, w.stop, 7)  # a sample of the window (the sums are n_t x lines)
    y = p.time_series(s.t[every])
    for kind in ("mesh_force", "dte"):
        for j, out in enumerate(s.outputs):
            if out[0] != kind:
                continue
            i = p.outputs.index(out)
            rng = np.ptp(s.y[:, j])
            err = np.abs(s.y[every, j] - y[:, i]).max()
            assert err <= 3 * s.accuracy * rng + 3 * p.truncation_error * rng, (out, err / rng)


def test_simulated_hunting_lines_are_the_periodic_state_lines(from_rest, damped):
    """A line of an error e(t) is at most 2 max|e|: the simulated lines are the
    periodic state's within twice the run's estimated accuracy (against its range)."""
    s, p = from_rest, damped
    F = s.mesh_force(MESH)
    bound = 2 * s.accuracy * np.ptp(F)
    f, A = s.spectrum(F)
    P = p.mesh_force(MESH)
    hunt = np.flatnonzero(np.round(p.orders * PERIOD) % PERIOD != 0)
    big = hunt[np.argsort(-np.abs(P[hunt]))[:3]]  # the largest hunting lines
    for i in big:
        k = int(np.argmin(np.abs(f - p.frequency_hz[i])))
        assert f[k] == pytest.approx(p.frequency_hz[i], rel=1e-9)  # a line of the window
        assert abs(P[i]) > 5 * bound
        assert abs(A[k] - abs(P[i])) <= bound
        assert abs(s.harmonic(F, p.orders[i]) - P[i]) <= bound


def test_simulation_at_one_hunting_order_is_the_frf_of_a_steady_mesh(steady):
    h = Fraction(7, 25)
    s = gt.simulate(steady, 2 * PERIOD / FM, input="motor", rpm=RPM, damping=0.03,
                    excitation=gt.Excitation(harmonic=h))  # fmt: skip
    assert s.cycles == PERIOD
    want = gt.frf(steady, [float(h) * FM], damping=0.03, excitation=gt.Excitation(harmonic=h))
    F = s.mesh_force(MESH)
    got = s.harmonic(F, float(h))
    assert abs(got - want.mesh_force(MESH)[0]) <= 3 * s.accuracy * np.ptp(F)


def test_a_run_shorter_than_the_hunting_cycle_warns():
    t = _train(False, orders=1)
    with pytest.warns(GearTrainWarning, match="hunting cycle of 25 mesh periods"):
        s = gt.simulate(t, 10 / FM, input="motor", rpm=RPM, damping=0.03, steps_per_period=80)
    assert s.window.stop - s.window.start == 5 * 80  # whole mesh periods only


def test_fft_inputs_equal_the_term_by_term_sum(steady):
    """The hunting lines' inputs on the run's grid by one inverse FFT are the sum of
    their terms: the times shifted by whole input periods (no grid from 0 any more)
    take the term-by-term path, and the inputs repeat there."""
    from geartrain.analysis import simulate as sim_mod

    model, _, _ = sim_mod._prepare(
        steady, 0.01, None, "newmark", input="motor", backlash=None, load=None,
        excitation=None, damping=0.03, outputs=None, reaction=None,
    )  # fmt: skip
    hz, f_ref = model.frequencies(RPM)
    t = np.arange(2 * PERIOD * 40 + 1) / (f_ref * 40)
    u, ud = sim_mod._inputs(model, hz, f_ref, t)
    w, wd = sim_mod._inputs(model, hz, f_ref, t + 2 * PERIOD / FM)
    assert np.abs(u).max() > 0
    np.testing.assert_allclose(u, w, rtol=0, atol=1e-11 * np.abs(u).max())
    np.testing.assert_allclose(ud, wd, rtol=0, atol=1e-11 * np.abs(ud).max())


def test_a_hunting_order_of_no_mesh_is_refused(steady):
    # Fraction(1, 3) is no line of the 50-cycle series: it ran with nothing excited
    # (a flat mesh force, cycles = 3); Fraction(1, 1000003) allocated 4 GiB first
    for h in (Fraction(1, 3), Fraction(1, 1000003)):
        exc = gt.Excitation(harmonic=h)
        with pytest.raises(gt.errors.ParameterError, match=r"hunting order of no mesh.*50 mesh"):
            gt.simulate(steady, 2 / FM, input="motor", rpm=RPM, excitation=exc)
    plain = gt.load("examples/model_c_teeth.toml")
    with pytest.raises(gt.errors.ParameterError, match="no mesh's STE has hunting lines"):
        gt.simulate(plain, 0.01, input="driver", rpm=1500,
                    excitation=gt.Excitation(harmonic=Fraction(1, 3)))  # fmt: skip


def test_a_time_varying_runup_of_hunting_orders_alone_is_the_periodic_state(varying):
    """``runup(time_varying=True)`` with hunting orders only (the highest order a
    fraction) was refused by an internal name; its mesh force at each speed is the
    periodic state's line there (gt.periodic, the same excitation), and the same
    component of a run with a mesh order beside it (its lines lie in other classes)."""
    q = Fraction(1, PERIOD)
    rpm = [1500.0, 1560.0]
    alone = gt.runup(varying, input="motor", rpm=rpm, orders=(q,), damping=0.03, time_varying=True)
    both = gt.runup(
        varying, input="motor", rpm=rpm, orders=(q, 1), damping=0.03, time_varying=True
    )
    (c,) = alone.components
    (c2,) = [x for x in both.components if x.order == q]
    for i, n in enumerate(rpm):
        p = gt.periodic(varying, "motor", n, damping=0.03, excitation={q: gt.Excitation()})
        j = int(np.argmin(np.abs(p.frequency_hz - q * n / 60 * 25)))
        ref = abs(p.mesh_force(MESH)[j])
        assert ref > 0
        assert c.mesh_force[MESH][i] == pytest.approx(ref, rel=1e-8)  # two truncations
        assert c2.mesh_force[MESH][i] == pytest.approx(c.mesh_force[MESH][i], rel=1e-8)
