"""A mesh with a backlash but no stiffness variation (issue 23): its constant stiffness
is one constant piece (simulate._pieces), so its steps take the factorised propagators
and the compiled loop rather than a solve at every step. The same equations: the run
equals the per-step solve's to round-off, contact losses included."""

from __future__ import annotations

import numpy as np
from test_simulate import STE, _load, _torsional, _torsional_hz

import geartrain as gt
import geartrain.analysis.simulate as simulate
from geartrain.numeric import stepping


def test_constant_backlash_mesh_is_one_piece_and_equals_the_per_step_solve(monkeypatch):
    t = _torsional()
    kw = dict(input="p", rpm=3 * _torsional_hz(), backlash=5e-5, load=_load(200.0),
              damping=0.05, excitation=STE)  # fmt: skip
    (e,) = simulate._Model(t, backlash=5e-5, load=_load(200.0), excitation=STE,
                           damping=0.05, outputs=None).elements  # fmt: skip
    assert e.variation.pieces() is None and simulate._pieces(e.variation) == [(1.0, 1.0)]
    before = dict(stepping.calls)
    one = gt.simulate(t, 0.02, **kw)
    compiled = stepping.calls["compiled"] - before["compiled"]
    monkeypatch.setattr(simulate, "_pieces", lambda v: v.pieces())  # the former path
    smooth = gt.simulate(t, 0.02, **kw)
    assert 0.2 < one.contact_loss("p-g") < 0.8  # the teeth part and close every period
    assert one.runs == smooth.runs and one.accuracy <= 1e-3
    cols = [i for i, (k, _, _) in enumerate(one.outputs) if k in ("dte", "mesh_force")]
    err = np.abs(one.y[:, cols] - smooth.y[:, cols]).max(axis=0) / np.ptp(smooth.y[:, cols], 0)
    assert err.max() < 1e-9
    if stepping.load() is not None:
        assert compiled > 0  # the finest run's steps went through the compiled loop
