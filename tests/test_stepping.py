"""The compiled steps of the simulation (geartrain.numeric.stepping) against the
Python ones they replace: the same run, contact changes located inside the steps, to
round-off; and most steps taken compiled."""

from __future__ import annotations

import numpy as np
import pytest
from test_simulate import STE, _load, _pair, _torsional, _torsional_hz

import geartrain as gt
import geartrain.analysis.simulate as simulate
from geartrain.numeric import stepping

pytestmark = pytest.mark.skipif(stepping.load() is None, reason="numba unavailable")


def _both(monkeypatch, train, duration, **kw):
    out = []
    for least in (10**12, 1):  # Python only, then compiled wherever it can
        monkeypatch.setattr(simulate, "KERNEL_MIN_STEPS", least)
        out.append(gt.simulate(train, duration, **kw))
    return out


def test_contact_loss_and_stiffness_jumps_agree_with_the_python_steps(monkeypatch):
    t = _torsional()
    t.set("p-g", "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.3})
    before = dict(stepping.calls)
    kw = dict(input="p", rpm=3 * _torsional_hz(), backlash=5e-5, load=_load(200.0),
              damping=0.05, excitation=STE, steps_per_period=80)  # fmt: skip
    py, jit = _both(monkeypatch, t, 0.02, **kw)
    assert 0.2 < py.contact_loss("p-g") < 0.8  # the teeth part and close every period
    np.testing.assert_array_equal(py.contact["p-g"], jit.contact["p-g"])
    err = np.abs(py.y - jit.y).max(axis=0) / np.maximum(np.ptp(py.y, axis=0), 1e-300)
    assert err.max() < 1e-10
    compiled = stepping.calls["compiled"] - before["compiled"]
    handed = stepping.calls["python"] - before["python"]
    assert compiled > 10 * handed  # the stiffness jumps are compiled too


def test_steps_split_at_stiffness_jumps_are_compiled(monkeypatch):
    """Two meshes whose rectangular stiffnesses jump off the step grid (contact ratios
    1.6 and 1.45 at 64 steps a period: jumps at 38.4 and 28.8 steps): every step, split
    ones and level changes included, runs in the compiled loop, and the run is the
    Python steps' to round-off."""
    t = _pair(variation={"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    t.add_gear("w", mass=3.0, inertia=6e-3, base_radius=0.07, bearing=(1e8, 1e8), teeth=71)
    t.add_mesh("g", "w", stiffness=3e8, ste=1e-6,
               variation={"model": "rectangular", "contact_ratio": 1.45, "ratio": 1.4})  # fmt: skip
    kw = dict(input="p", rpm=3000.0, steps_per_period=64, excitation=STE)
    before = dict(stepping.calls)
    py, jit = _both(monkeypatch, t, 0.05, **kw)
    compiled = stepping.calls["compiled"] - before["compiled"]
    handed = stepping.calls["python"] - before["python"]
    assert handed == 0 and compiled == len(jit.t) - 1
    cols = [i for i, (k, _, _) in enumerate(py.outputs) if k in ("dte", "mesh_force")]
    err = np.abs(py.y[:, cols] - jit.y[:, cols]).max(axis=0) / np.ptp(py.y[:, cols], axis=0)
    assert err.max() < 1e-10


def test_an_accurate_run_agrees_to_its_tolerance(monkeypatch):
    """A converged run (step halving, Richardson) of a pair with lateral DOFs, a
    varying stiffness and a backlash: the two paths agree within the accuracy."""
    t = _pair(variation={"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    py, jit = _both(monkeypatch, t, 0.01, input="p", rpm=3000.0, backlash=5e-6,
                    load={"p": 10.0, "g": 30.0})  # fmt: skip
    assert py.runs == jit.runs and py.accuracy <= 1e-3
    cols = [i for i, (k, _, _) in enumerate(py.outputs) if k in ("dte", "mesh_force")]
    err = np.abs(py.y[:, cols] - jit.y[:, cols]).max(axis=0) / np.ptp(py.y[:, cols], axis=0)
    assert err.max() < 1e-9
