"""The thesis's conclusions that hold physically (spec Sec. 7), tested on our models.

The numbers are computed by the studies of Tables 3.3-3.6; the assertions are the
physical statements themselves (which way a force moves, how many peaks, by how much
a mode shifts), not stored results.
"""

import numpy as np
import pytest

from geartrain.thesis import report as tr
from geartrain.thesis import studies as ts
from geartrain.thesis.figures import nominal_responses


@pytest.fixture(scope="module")
def responses():
    return nominal_responses((10, 20000, 3000))


def test_1_dual_mesh_summed_bearing_force_above_single_mesh_near_mesh_modes(responses):
    f = responses["A"].frequency_hz
    band = (f > 5000) & (f < 10000)
    peak = {k: r.bearing_force_sum()[band].max() for k, r in responses.items()}
    assert peak["B"] > peak["A"] and peak["C"] > peak["A"]


def test_2_two_peaks_in_the_mesh_mode_range(responses):
    c = tr.conclusion_2(responses)
    counts = [len(v) for v in c["numbers"].values()]
    assert counts == [1, 2, 2]  # A, B, C


@pytest.mark.parametrize("model", ["B", "C"])
def test_3_mu_and_ste_raise_zeta_lowers_the_input_pinion_force(model):
    r = ts.run("3.3", model)
    peak = {n: np.abs(r.case(n).bearing_force("p1")).max() for n in r.names}
    base, mu5, ste5, zeta5 = (peak[n] for n in r.names)
    assert mu5 > base and ste5 > base and zeta5 < base
    assert ste5 == pytest.approx(5 * base, rel=1e-9)  # linear in eps with F_f = mu k eps


@pytest.mark.parametrize("model", ["B", "C"])
def test_4_both_friction_readings(model):
    """With F_f = mu k eps the OLOA force scales with eps; with a fixed normal load it
    does not, and 'only friction affects the OLOA' holds."""
    c = tr.conclusion_4()["numbers"]
    assert c[f"{model}, F_f = mu k eps: OLOA peak, eps x5 / nominal"] == pytest.approx(5, rel=1e-6)
    assert c[f"{model}, F_f = mu W, W fixed: OLOA peak, eps x5 / nominal"] == pytest.approx(
        1, rel=1e-6
    )
    for reading in ("F_f = mu k eps", "F_f = mu W, W fixed"):
        assert c[f"{model}, {reading}: LOA peak, eps x5 / nominal"] == pytest.approx(5, rel=1e-6)


@pytest.mark.parametrize("model", ["B", "C"])
def test_5_first_mesh_friction_matters_below_support_modes_second_barely(model):
    r = ts.run("3.5", model)
    f = r.response.frequency_hz
    low = f < 1000
    level = {n: np.abs(r.case(n).bearing_force("p1"))[low].mean() for n in r.names}
    base, first, second = level[r.names[0]], level[r.names[1]], level[r.names[2]]
    assert first / base > 2
    assert abs(second / base - 1) < 0.02


@pytest.mark.parametrize("model", ["B", "C"])
def test_6_stiffer_bearings_raise_support_modes_and_keep_mesh_modes(model):
    c = tr.conclusion_6()["numbers"]
    assert all(x > 0 for x in c[f"{model}: support-mode rise with bearings x1.2 (%)"])
    assert all(x < 1 for x in c[f"{model}: mesh-mode shift with bearings x1.2 (%)"])


@pytest.mark.slow  # over 10 s: CI runs it in its own step (-m slow)
def test_every_thesis_figure_is_written(tmp_path):
    paths = ts.write_all(tmp_path)
    assert sorted(paths) == sorted(f"fig_3_{i}" for i in range(7, 15))
    assert all(p.stat().st_size > 20_000 for p in paths.values())


def test_4_verdict_is_computed_from_the_numbers(monkeypatch):
    """The claim holds only for the fixed-normal-load reading: 'partly reproduced'. Were
    the OLOA tolerance loose enough to accept x5 as unchanged, the same computation
    would call it reproduced."""
    assert tr.conclusion_4()["verdict"] == "partly reproduced"
    monkeypatch.setattr(tr, "OLOA_TOL", 5.0)
    assert tr.conclusion_4()["verdict"] == "reproduced"
