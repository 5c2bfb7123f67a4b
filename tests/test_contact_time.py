"""The STE's orders in the time-domain analyses (issue 24, the chain's gaps, item 1).

A mesh's STE series (``ste_orders``, typed or computed by ``ste = { model = "contact"
}``) is the displacement excitation ``e(t) = sum_h a_h cos(2 pi h f_m t - phi_h)``
(``docs/contact.md``, *The STE in the time domain*), the convention the FRF's orders
use: the periodic state and the simulation read the same terms the FRF reads.
"""

import numpy as np
import pytest
from test_contact_chain import TRAIN, typed

import geartrain as gt
from geartrain.analysis.simulate import _inputs, _Model
from geartrain.numeric.kinematics import speeds

MESH = "pinion-wheel"
RPM = 1500.0  # motor (and pinion): mesh frequency 625 Hz
ZETA = 0.05


def _train(orders: int = 16, varying: bool = False):
    src = TRAIN.replace('torque = "150 N m" }', f'torque = "150 N m", orders = {orders} }}')
    if not varying:
        src = src.replace('variation = { model = "contact" }\n', "")
    return gt.loads(src), src


def _mesh_hz(t) -> float:
    return float(abs(speeds(t, "motor", RPM).mesh_hz[MESH]))


def test_the_time_domain_ste_is_the_contact_ste_less_its_mean():
    """The STE the simulation applies, sampled at the contact analysis' positions
    ``xi = f_m t``, is the loaded STE of gt.contact less its mean, exactly when every
    order up to Nyquist is kept (64 positions: 32 orders): one sign and phase
    convention from the teeth to the time domain."""
    t, _ = _train(orders=32)
    te = gt.contact(t, MESH, "150 N m")
    model = _Model(
        t,
        backlash=None,
        load=None,
        excitation=None,
        damping=ZETA,
        outputs=None,
        reaction=None,
    )
    fm = _mesh_hz(t)
    hz = {MESH: fm}
    times = te.position / fm
    u, _ = _inputs(model, hz, fm, times)
    j = next(
        i for i, (_, c, inp) in enumerate(model.P.channels.inputs) if c == MESH and inp == "ste"
    )
    want = te.ste - te.ste.mean()
    assert np.ptp(want) > 0
    np.testing.assert_allclose(u[:, j], want, rtol=0, atol=1e-12 * np.ptp(want))


def test_periodic_state_of_a_time_invariant_mesh_is_the_frf_at_each_order():
    t, _ = _train(orders=6)
    r = gt.periodic(t, "motor", RPM, damping=ZETA)
    fm = _mesh_hz(t)
    peak = np.abs(r.mesh_force(MESH)).max()
    assert peak > 0
    for h in range(1, 7):
        f = gt.frf(t, [h * fm], damping=ZETA, excitation=gt.Excitation(harmonic=h))
        j = r.line(h * fm)
        assert abs(r.frequency_hz[j] - h * fm) <= 1e-9 * fm
        for out in r.outputs:
            a = r.spectrum.values[j, r.outputs.index(out)]
            b = f.values[0, f.outputs.index(out)]
            scale = np.abs(r.spectrum.values[:, r.outputs.index(out)]).max()
            assert abs(a - b) <= 1e-10 * max(scale, 1e-300), (h, out)
    # and nothing between the orders: a time-invariant train answers at the inputs'
    # lines only
    others = [i for i, o in enumerate(r.orders) if not np.isclose(o % 1, 0) or o > 6 or o < 1]
    assert np.abs(r.mesh_force(MESH)[others]).max(initial=0.0) <= 1e-12 * peak


@pytest.mark.parametrize("varying", [False, True])
def test_contact_ste_and_the_same_orders_typed_give_the_same_time_domain(varying):
    a, src = _train(orders=4, varying=varying)
    b = gt.loads(typed(src.replace(", orders = 4", ""), a.element(MESH).attrs["geometry"]))
    assert "ste_orders" in b.element(MESH).attrs
    pa = gt.periodic(a, "motor", RPM, damping=ZETA, harmonics=16)
    pb = gt.periodic(b, "motor", RPM, damping=ZETA, harmonics=16)
    assert pa.to_dict() == pb.to_dict()
    kw = dict(input="motor", rpm=RPM, damping=ZETA, steps_per_period=96, outputs=["dte"])
    sa = gt.simulate(a, 20 / _mesh_hz(a), **kw)
    sb = gt.simulate(b, 20 / _mesh_hz(b), **kw)
    np.testing.assert_array_equal(sa.dte(MESH), sb.dte(MESH))
    assert np.ptp(sa.dte(MESH)) > 0


@pytest.mark.parametrize("varying", [False, True])
def test_simulation_after_transients_is_the_periodic_state(varying):
    """Damped: the simulation settles on the periodic state, to the simulation's own
    accuracy (its reported error against an output's range). The time-invariant mesh
    starts from rest; the varying one from the default start (the mean linear
    system's steady state), which its stiffness variation moves off by far more than
    the tolerance."""
    t, _ = _train(orders=4, varying=varying)
    fm = _mesh_hz(t)
    r = gt.periodic(t, "motor", RPM, damping=ZETA, tol=1e-9)
    # the slowest flexible mode (206 Hz, zeta 0.05) decays as exp(-t / 15 ms): 120 mesh
    # periods (192 ms) from rest leave ~3e-6 of the start's transient; from the steady
    # start 50 periods do (the variation's transient is small)
    periods, start = (50, None) if varying else (120, "rest")
    s = gt.simulate(t, periods / fm, input="motor", rpm=RPM, damping=ZETA, outputs=["dte"],
                    initial=start)  # fmt: skip
    last = s.t > s.t[-1] - 1 / fm - 1e-12
    x = s.dte(MESH)[last]
    j = r.outputs.index(("dte", MESH, None))
    y = r.time_series(s.t[last])[:, j]
    assert np.ptp(y) > 0
    assert 0 < s.accuracy <= 1e-3
    assert np.abs(x - y).max() <= 3 * s.accuracy * np.ptp(y)
    if varying:  # the variation matters: the mean system's state is far off
        lti = gt.periodic(_train(orders=4)[0], "motor", RPM, damping=ZETA, tol=1e-9)
        z = lti.time_series(s.t[last])[:, lti.outputs.index(("dte", MESH, None))]
        assert np.abs(z - y).max() > 30 * s.accuracy * np.ptp(y)
