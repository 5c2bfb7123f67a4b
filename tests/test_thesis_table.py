"""Table 3.2 of the thesis (the published reference) against the generic builder."""

import numpy as np
import pytest

from geartrain.thesis import table as thesis
from geartrain.thesis.models import model_a, model_b, model_c

BUILD = {"A": model_a, "B": model_b, "C": model_c}


def _pairs(model):
    f = BUILD[model]().modes().frequencies_hz
    ref = thesis.printed(model)
    assert len(f) == len(ref)
    return [(desc, hz, fi) for (desc, hz), fi in zip(ref, f)]


@pytest.mark.parametrize("model", ["A", "B", "C"])
def test_exactly_one_rigid_body_mode(model):
    m = BUILD[model]().modes()
    assert m.n_rigid == 1
    assert m.frequencies_hz[0] == 0.0
    assert m.frequencies_hz[1] > 1.0


@pytest.mark.parametrize("model", ["A", "C"])
def test_models_a_and_c_reproduce_every_mode(model):
    for desc, printed, computed in _pairs(model):
        if printed > 100:
            assert computed == pytest.approx(printed, rel=1e-3), desc
        else:
            assert abs(computed - printed) <= 1.5, desc


def test_model_b_support_modes_within_two_percent():
    for desc, printed, computed in _pairs("B"):
        if 100 < printed < 5000:
            assert computed == pytest.approx(printed, rel=0.02), desc
        elif printed <= 100:
            assert abs(computed - printed) <= 1.5, desc


def test_model_b_mesh_modes_split_by_the_idler():
    """Spec Sec. 6: B's printed mesh modes equal C's uncoupled ones; the idler couples
    the two meshes and pushes them apart. This documents the discrepancy."""
    fb = model_b().modes().frequencies_hz[-2:]
    fc = model_c().modes().frequencies_hz[-2:]
    assert fb[0] < fc[0] * 0.985 and fb[1] > fc[1] * 1.015
    assert fb == pytest.approx([6737, 7848], abs=1.0)


def test_model_a_printed_gear_inertia_does_not_reproduce_table():
    """Spec Sec. 5: the printed 10.6e-3 for g1's inertia gives 1401/1790/8385 Hz."""
    f = model_a(overrides={("g1", "inertia"): 10.6e-3}).modes().frequencies_hz
    assert f[[3, 5, 7]] == pytest.approx([1401, 1790, 8385], abs=1.0)


def test_reproduction_rows_cover_the_table():
    rows = thesis.reproduce_table_3_2()
    assert len(rows) == 8 + 11 + 14
    md = thesis.table_3_2_markdown(rows)
    assert md.count("\n") == len(rows) + 1
    assert np.isfinite([r.computed_hz for r in rows]).all()
