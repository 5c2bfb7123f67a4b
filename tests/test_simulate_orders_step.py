"""The first step of a simulation resolves the excitation's highest line (issue 24,
item 3 of "hunting"): an STE series up to order 16 at the default 40 steps per mesh
period had 2.5 steps a period of its top line, outside the range where the step
halving's error estimate holds. The first run now takes at least
MIN_STEPS_PER_ORDER steps per period of that line (and MIN_STEPS_PER_MODE of the
highest mode, as before); the answer is checked against the FRF (a second method:
the mesh is time-invariant, so each line is the FRF at its order)."""

import math

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis import simulate as sim_mod

RPM = 600.0
FM = RPM / 60 * 20  # 200 Hz
K = 2e7  # the torsional mode near 1.2 kHz: it alone would take the default 40 steps
A = [1e-6] + [0.0] * 14 + [0.2e-6]  # orders 1 and 16


def _pair(amplitude=A):
    t = gt.GearTrain("pair")
    t.add_gear("p", mass=1.0, inertia=2e-4, base_radius=0.02, teeth=20, bearing="rigid")
    t.add_gear("g", mass=2.0, inertia=4e-3, base_radius=0.06, teeth=60, bearing="rigid")
    t.add_mesh("p", "g", stiffness=K, ste_orders={"amplitude": list(amplitude)})
    return t


def _mode_hz():
    me = 1 / (0.02**2 / 2e-4 + 0.06**2 / 4e-3)  # the torsional mode's equivalent mass
    return math.sqrt(K / me) / (2 * math.pi)


def test_the_first_run_takes_ten_steps_per_period_of_the_top_order():
    by_mode = math.ceil(sim_mod.MIN_STEPS_PER_MODE * _mode_hz() / FM)
    assert by_mode < 160  # (the mode alone would take fewer)
    s = gt.simulate(_pair(), 20 / FM, input="p", rpm=RPM, damping=0.03)
    assert s.runs[0] == sim_mod.MIN_STEPS_PER_ORDER * 16 == 160
    # only order 1: as before, the mode or the default sets it
    one = gt.simulate(_pair([1e-6]), 20 / FM, input="p", rpm=RPM, damping=0.03)
    assert one.runs[0] == max(sim_mod.DEFAULT_STEPS, by_mode)
    # a line at rounding level of its series counts for nothing
    tiny = gt.simulate(_pair([1e-6] + [0.0] * 14 + [1e-20]), 20 / FM, input="p", rpm=RPM,
                       damping=0.03)  # fmt: skip
    assert tiny.runs[0] == one.runs[0]


def test_the_answer_is_the_frf_within_the_accuracy():
    t = _pair()
    s = gt.simulate(t, 20 / FM, input="p", rpm=RPM, damping=0.03)
    F = s.mesh_force("p-g")
    bound = 2 * s.accuracy * np.ptp(F)  # a line of an error e(t) is at most 2 max|e|
    for h in (1, 16):
        want = gt.frf(t, [h * FM], damping=0.03, excitation=gt.Excitation(harmonic=h))
        w = want.mesh_force("p-g")[0]
        assert abs(w) > 20 * bound
        assert abs(s.harmonic(F, h) - w) <= bound
    assert s.accuracy <= sim_mod.DEFAULT_RTOL


@pytest.mark.parametrize("order", [4, 16])
def test_top_order_reads_the_lines(order):
    a = [1e-6] + [0.0] * (order - 2) + [1e-7]
    model, _, _ = sim_mod._prepare(
        _pair(a), 0.01, None, "newmark", input="p", backlash=None, load=None,
        excitation=None, damping=0.03, outputs=None, reaction=None,
    )  # fmt: skip
    hz, f_ref = model.frequencies(RPM)
    assert model.top_order(hz, f_ref) == order
