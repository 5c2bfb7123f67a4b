"""Beam shafts wired into 3-D trains: ``[beams]``/``[disks]``, ``at``, the beam kind.

Checks against independent sources: the book's natural frequencies of Friswell et
al. (2010) Example 5.9.1 (as ROSS pins them), the stand-alone rotor assembly of
``geartrain.numeric.rotor`` (a second assembly of the same elements), and the
element matrices of ``geartrain.numeric.beam`` (derived by the B-matrix route, not
as Hessians of the kind's energies)."""

import numpy as np
import pytest

import geartrain as gt
from geartrain.errors import DimensionError, TopologyError
from geartrain.numeric import beam, rotor
from geartrain.numeric.assembly import prepare
from geartrain.quantities.beams import parse_beams

EXAMPLE = "examples/friswell_rotor.toml"
#: Friswell et al. (2010) Example 5.9.1 at rest, rad/s (lateral pairs) and the first
#: twist mode ROSS reports (650.41).
BOOK_0 = [86.66, 86.66, 274.31, 274.31, 716.78, 716.78]
TWIST = 650.41


@pytest.fixture(scope="module")
def friswell():
    return gt.load(EXAMPLE)


def _lateral(modes, dofs):
    """The frequencies (rad/s) of the lateral modes and of the twist modes."""

    def share(coords):
        rows = [i for i, d in enumerate(dofs) if d.rsplit(".", 1)[1] in coords]
        return np.linalg.norm(modes.shapes[rows], axis=0) / np.linalg.norm(modes.shapes, axis=0)

    w = modes.frequencies_hz * 2 * np.pi
    lateral = share(("x", "y", "theta_x", "theta_y")) > 0.99
    twist = share(("theta",)) > 0.99
    return w[lateral & (w > 0)], w[twist & (w > 0)]


def test_friswell_train_at_rest_matches_the_book_and_the_standalone_rotor(friswell):
    m = friswell.modes()
    lat, other = _lateral(m, m.dofs)
    # the book prints 716.78 for 716.786: one unit of its last digit
    np.testing.assert_allclose(lat[:6], BOOK_0, atol=0.01)
    assert other[0] == pytest.approx(TWIST, abs=0.005)
    # the same rotor through the stand-alone assembly (its own scatter, its own solver)
    doc = {"beams": {"s": dict(friswell.graph.graph["beams"]["s"])}, "disks": {}}
    for d in ("d1", "d2"):
        a = friswell.body(d)
        at = {"d1": "s.n2", "d2": "s.n4"}[d]
        doc["disks"][d] = {"at": at, "mass": a["mass"], "inertia": a["inertia"],
                           "diametral_inertia": a["diametral_inertia"]}  # fmt: skip
    beams, disks = parse_beams(doc)
    sup = [rotor.Support("s.n0", np.diag([1e6, 1e6, 1e7, 0, 0, 0]), np.zeros((6, 6))),
           rotor.Support.isotropic("s.n6", 1e6)]  # fmt: skip
    ref = rotor.whirl(rotor.assemble(beams, disks.values(), sup), 0.0).wn
    ref = np.sort(ref[ref > 1e-3])
    ours = np.sort(m.frequencies_hz[m.frequencies_hz > 0] * 2 * np.pi)
    np.testing.assert_allclose(ours[:20], ref[:20], rtol=1e-9)


def test_beam_kind_matrices_equal_the_standalone_element(friswell):
    grp = prepare(friswell).groups["beam"]
    ref = beam.timoshenko(0.25, 0.05, 0.0, 211e9, 81.2e9, 7810.0)
    K, M = grp.matrix("K")[0], grp.matrix("M")[0]
    np.testing.assert_allclose(K, ref.K[0], rtol=0, atol=1e-12 * np.abs(ref.K).max())
    np.testing.assert_allclose(M, ref.M[0], rtol=0, atol=1e-12 * np.abs(ref.M).max())


def test_round_trip_and_python_api_agree(friswell):
    text = gt.dumps(friswell)
    again = gt.loads(text)
    assert gt.dumps(again) == text
    assert "[beams.s]" in text and 'at = "s.n2"' in text and "s.e0" not in text
    np.testing.assert_array_equal(again.modes().frequencies_hz, friswell.modes().frequencies_hz)
    t = gt.GearTrain("api", dimension="3d")
    t.add_beam("s", material=friswell.graph.graph["beams"]["s"]["material"],
               sections=[{"length": "250 mm", "outer_diameter": "50 mm"}] * 6)  # fmt: skip
    for d, at in (("d1", "s.n2"), ("d2", "s:1 m")):  # a station where a section ends
        a = friswell.body(d)
        t.add_disk(d, at=at, mass=a["mass"], inertia=a["inertia"],
                   diametral_inertia=a["diametral_inertia"])  # fmt: skip
    t.add_bearing("s.n0", kx=1e6, ky=1e6, kz=1e7, name="b0")
    t.add_bearing("s.n6", kx=1e6, ky=1e6, name="b6")
    np.testing.assert_allclose(
        t.modes().frequencies_hz, friswell.modes().frequencies_hz, rtol=1e-12, atol=1e-9
    )


def test_beams_need_a_3d_train_and_at_names_a_node():
    with pytest.raises(DimensionError, match="beam 's'"):
        gt.GearTrain("flat").add_beam(
            "s", material={"youngs_modulus": 2e11, "shear_modulus": 8e10, "density": 7800},
            sections=[{"length": 1, "outer_diameter": 0.05}],
        )  # fmt: skip
    t = gt.GearTrain("t", dimension="3d")
    t.add_beam("s", material={"youngs_modulus": 2e11, "shear_modulus": 8e10, "density": 7800},
               sections=[{"length": 1, "outer_diameter": 0.05}])  # fmt: skip
    # a station between section ends splits the section (tests/test_beam_stations.py);
    # one beyond the beam is refused, naming the disk and its `at`
    with pytest.raises(TopologyError, match="disk 'd'.*s:1.5.*beyond"):
        t.add_disk("d", at="s:1.5", mass=1.0, inertia=0.1)
    assert "d" not in t.bodies


#: At 4000 rpm (rad/s): backward and forward whirl of each pair, the book's values.
BOOK_4000 = [85.39, 87.80, 251.78, 294.71, 600.18, 827.08]


def _standalone(friswell):
    doc = {"beams": {"s": dict(friswell.graph.graph["beams"]["s"])}, "disks": {}}
    for d, at in (("d1", "s.n2"), ("d2", "s.n4")):
        a = friswell.body(d)
        doc["disks"][d] = {"at": at, "mass": a["mass"], "inertia": a["inertia"],
                           "diametral_inertia": a["diametral_inertia"]}  # fmt: skip
    beams, disks = parse_beams(doc)
    sup = [rotor.Support("s.n0", np.diag([1e6, 1e6, 1e7, 0, 0, 0]), np.zeros((6, 6))),
           rotor.Support.isotropic("s.n6", 1e6)]  # fmt: skip
    return rotor.assemble(beams, disks.values(), sup)


def test_friswell_train_at_4000_rpm_whirls_as_the_book_says(friswell):
    at = gt.modes_at_speed(friswell, input="s", rpm=4000)  # the beam by its name
    lat, other = _lateral(at, at.dofs)
    np.testing.assert_allclose(lat[:6], BOOK_4000, atol=0.0051)
    assert other[0] == pytest.approx(TWIST, abs=0.005)  # the twist does not whirl
    # forward above backward in each pair
    d = [at.direction[i] for i in np.flatnonzero(at.omega > 0)][:2]
    assert d == ["backward", "forward"]
    # the stand-alone rotor's first-order state eigenproblem (a second solver)
    ref = rotor.whirl(_standalone(friswell), 4000 * np.pi / 30).wn
    ref = np.sort(ref[ref > 1e-3])
    ours = np.sort(at.omega[at.omega > 0])
    np.testing.assert_allclose(ours[:20], ref[:20], rtol=1e-8)


def test_cli_modes_at_speed_json_of_a_beam_train(capsys):
    from geartrain.cli import main

    assert main(["modes", EXAMPLE, "--input", "s", "--rpm", "4000", "--json"]) in (0, None)
    import json

    d = json.loads(capsys.readouterr().out)
    w = np.array(d["frequencies_hz"]) * 2 * np.pi
    assert w[w > 0][0] == pytest.approx(BOOK_4000[0], abs=0.005)
    assert d["spinning_rpm"]["d1"] == pytest.approx(4000)


def test_modes_at_speed_of_a_3d_train_at_rest_are_the_modes(friswell):
    at = gt.modes_at_speed(friswell, input="s.n0", rpm=0)
    np.testing.assert_array_equal(at.frequencies_hz, friswell.modes().frequencies_hz)


def test_two_stage_gearbox_example_round_trips_with_gears_on_nodes():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parents[1] / "examples"))
    from helical_two_stage_3d import build

    t = build(4)
    text = gt.dumps(t)
    assert 'at = "a.n1"' in text and "[beams.c]" in text
    back = gt.loads(text)
    np.testing.assert_allclose(back.modes().frequencies_hz, t.modes().frequencies_hz,
                               rtol=1e-12, atol=1e-9)  # fmt: skip
    # a gear on a node moves with it: the rigid joint leaves the gear no DOF of its own
    s = prepare(t)
    assert s.reduction is not None and len(s.reduction.kept) < len(s.dofs)


def test_modes_at_speed_of_a_3d_train_whose_carrier_turns():
    # in the carrier's turning frame (tests/test_turning_3d.py checks the numbers)
    from test_three_d import helical_planetary

    t = helical_planetary()
    t.set("s1.carrier.torsion", "turning", True)  # the carrier drives a load: it turns
    m = gt.modes_at_speed(t, input="s1.sun", rpm=1000)
    assert "s1.carrier" in m.carriers and np.all(np.isfinite(m.omega))
