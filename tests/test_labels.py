"""Automatic mode labels against the descriptions of Table 3.2 (thesis), mode by mode.

The thesis's "first pinion/gear" are p1/g1; in Model C its "second gear" is p2 (the
31-tooth copy of g1) and its "second pinion" g2.
"""

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis.labels import label_modes, mode_energies

R = ("rigid",)
TA = ("torsional", "body")
TS = ("torsional", "shaft")
OLOA = ("bending", "gear", "direction")
PAIR = ("bending", "phase", "mesh", "direction")
MESH = ("mesh", "mesh")

EXPECTED = {
    "A": [
        (R,),
        (TA, "driver"),
        (TA, "load"),
        (PAIR, "out-of-phase", "p1-g1", "LOA"),
        (OLOA, "g1", "OLOA"),
        (PAIR, "in-phase", "p1-g1", "LOA"),
        (OLOA, "p1", "OLOA"),
        (MESH, "p1-g1"),
    ],
    "C": [
        (R,),
        (TS, "g1=p2"),
        (TA, "driver"),
        (TA, "load"),
        (PAIR, "out-of-phase", "p2-g2", "LOA"),
        (OLOA, "p2", "OLOA"),
        (PAIR, "out-of-phase", "p1-g1", "LOA"),
        (OLOA, "g1", "OLOA"),
        (PAIR, "in-phase", "p2-g2", "LOA"),
        (OLOA, "g2", "OLOA"),
        (PAIR, "in-phase", "p1-g1", "LOA"),
        (OLOA, "p1", "OLOA"),
        (MESH, "p2-g2"),
        (MESH, "p1-g1"),
    ],
}
BUILD = {"A": gt.models.model_a, "C": gt.models.model_c}


def _check(label, expected, rename=lambda n: n):
    (family, *fields), *values = expected
    assert label.family == family, label
    for f, v in zip(fields, values):
        if f in ("body", "gear", "mesh", "shaft"):
            v = rename(v)
        assert getattr(label, f) == v, (label, f, v)


@pytest.mark.parametrize("model", ["A", "C"])
def test_labels_match_table_3_2(model):
    labels = label_modes(BUILD[model]())
    assert len(labels) == len(EXPECTED[model])
    for label, expected in zip(labels, EXPECTED[model]):
        _check(label, expected)


def test_labels_stable_under_renaming():
    from reference import renamed

    t = gt.models.model_c()
    mapping = {n: f"X{n.upper()}" for n in t.bodies}
    new = renamed(t, mapping, list(reversed(t.bodies)))
    rename_node = lambda n: mapping.get(n, n)  # noqa: E731

    def rename(name):
        for sep in ("-", "="):
            if sep in name:
                return sep.join(rename_node(p) for p in name.split(sep))
        return rename_node(name)

    for label, expected in zip(label_modes(new), EXPECTED["C"]):
        _check(label, expected, rename)


def test_energy_fractions_are_exposed_and_sum_to_one():
    t = gt.models.model_a()
    modes, e = mode_energies(t)
    for r in range(len(modes)):
        if modes.rigid[r]:
            continue
        assert sum(v[r] for v in e.strain.values()) == pytest.approx(1.0, abs=1e-12)
        assert sum(v[r] for v in e.kinetic.values()) == pytest.approx(1.0, abs=1e-12)
    # the mesh mode keeps most of its strain in the mesh
    assert e.strain["mesh p1-g1"][-1] > 0.5


def test_participation_is_computed_once_and_matches_the_product():
    """Cached, and for a diagonal M computed without the N^3 product; the same numbers."""
    m = gt.models.model_c().modes()
    p = m.participation
    assert m.participation is p
    np.testing.assert_allclose(p, m.shapes * (m.M @ m.shapes), rtol=1e-14, atol=1e-16)
