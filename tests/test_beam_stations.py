"""Stations between section ends (issue 27): ``at = "s:0.35 m"`` splits the section there.

The check is a second construction of the same rotor: the section cut by hand into two
sections at the station must give the same mass and stiffness matrices (entry for
entry, after matching the DOF names) and the same natural frequencies."""

import numpy as np
import pytest

import geartrain as gt
from geartrain.errors import ParameterError, TopologyError
from geartrain.numeric.assembly import prepare

STEEL = {"youngs_modulus": "211 GPa", "shear_modulus": "81.2 GPa", "density": "7810 kg/m^3"}


def _rotor(sections, d1, d2, bearing):
    t = gt.GearTrain("stations", dimension="3d")
    sections = [{"length": f"{L} m", "outer_diameter": "50 mm"} for L in sections]
    t.add_beam("s", material=STEEL, sections=sections)
    t.add_disk("d1", at=d1, mass=32.59, inertia=0.3296, diametral_inertia=0.1781)
    t.add_disk("d2", at=d2, mass=20.0, inertia=0.2, diametral_inertia=0.1)
    t.add_bearing("s.n0", kx=1e6, ky=1e6, kz=1e7, ktx=1e3, kty=1e3)
    t.add_bearing(bearing, kx=2e6, ky=1e6, name="b2")
    return t


# Friswell's shaft (six 0.25 m sections): the disk at 0.6 m splits the third section;
# "s:1000 mm" is the end of the fourth (a node), the bearing's body "s:1.5 m" the last
STATION = ([0.25] * 6, "s:0.6 m", "s:1000 mm", "s:1.5 m")
BY_HAND = ([0.25, 0.25, 0.1, 0.15, 0.25, 0.25, 0.25], "s.n3", "s.n5", "s.n7")
#: the by-hand names of the station rotor's nodes
RENAME = {"s.s0": "s.n3", "s.n3": "s.n4", "s.n4": "s.n5", "s.n5": "s.n6", "s.n6": "s.n7"}


def _matched(a, b):
    sa, sb = prepare(a), prepare(b)
    names = [RENAME.get(d.rpartition(".")[0], d.rpartition(".")[0]) + "." + d.rpartition(".")[2]
             for d in sa.dofs]  # fmt: skip
    idx = [list(sb.dofs).index(d) for d in names]
    return sa, sb, idx


def test_a_station_inside_a_section_equals_the_section_split_by_hand():
    a, b = _rotor(*STATION), _rotor(*BY_HAND)
    assert "s.s0" in a.bodies and a.body("s.s0")["kind"] == "beam_node"
    sa, sb, idx = _matched(a, b)
    assert len(sa.dofs) == len(sb.dofs)
    for X in ("M", "K"):
        A, B = np.asarray(getattr(sa, X)), np.asarray(getattr(sb, X))[np.ix_(idx, idx)]
        # 0.6 - 0.5 is 0.1 to rounding: the pieces' lengths differ in the last bit
        np.testing.assert_allclose(A, B, rtol=0, atol=1e-14 * np.abs(B).max())
    fa, fb = a.modes().frequencies_hz, b.modes().frequencies_hz
    np.testing.assert_allclose(fa, fb, rtol=1e-12, atol=1e-9)
    assert fa[1] > 1.0  # flexible modes compared, not only the free twist


def test_a_station_in_any_length_unit_and_a_bearing_body_at_a_station():
    base = _rotor(*STATION)
    mm = _rotor([0.25] * 6, "s:600 mm", "s:1 m", "s:1500 mm")
    np.testing.assert_array_equal(base.modes().frequencies_hz, mm.modes().frequencies_hz)
    t = _rotor([0.25] * 6, "s.n2", "s.n4", "s:0.35 m")  # the bearing splits the second
    assert t.element("b2").ends[0] == "s.s0"
    assert t.body("s.s0")["kind"] == "beam_node"


def test_a_split_beam_writes_its_stations_and_reads_back_the_same():
    a = _rotor(*STATION)
    text = gt.dumps(a)
    assert "stations = [0.6]" in text and 'at = "s:0.6 m"' in text
    b = gt.loads(text)
    assert gt.dumps(b) == text
    # the reloaded beam makes its station node with its other nodes, in axis order
    assert b.bodies[:8] == ["s.n0", "s.n1", "s.n2", "s.s0", "s.n3", "s.n4", "s.n5", "s.n6"]
    sa, sb, _ = prepare(a), prepare(b), None
    ia = [list(sa.dofs).index(d) for d in sb.dofs]
    np.testing.assert_array_equal(np.asarray(sa.K)[np.ix_(ia, ia)], np.asarray(sb.K))
    np.testing.assert_array_equal(a.modes().frequencies_hz, b.modes().frequencies_hz)


def test_stations_in_a_train_file():
    text = """
name = "stations"
dimension = "3d"
[beams.s]
material = { youngs_modulus = "211 GPa", shear_modulus = "81.2 GPa", density = "7810 kg/m^3" }
sections = [ { length = "0.5 m", outer_diameter = "50 mm" },
             { length = "0.5 m", outer_diameter = "50 mm" } ]
stations = ["350 mm"]
[disks.d1]
at = "s:0.35 m"
mass = 10.0
inertia = 0.1
diametral_inertia = 0.05
[disks.d2]
at = "s:0.8 m"
mass = 5.0
inertia = 0.05
diametral_inertia = 0.03
[[bearings]]
name = "b0"
body = "s.n0"
kx = 1e6
ky = 1e6
[[bearings]]
name = "b1"
body = "s:1 m"
kx = 1e6
ky = 1e6
"""
    t = gt.loads(text)
    joints = {e.ends[0]: e.ends[1] for e in t.elements("joint")}
    assert joints == {"d1": "s.s0", "d2": "s.s1"}
    assert t.element("b1").ends[0] == "s.n2"
    assert [e.name for e in t.elements("beam")] == ["s.e0", "s.e1", "s.e2", "s.e3"]
    lengths = [t.element(f"s.e{i}").attrs["length"] for i in range(4)]
    np.testing.assert_allclose(lengths, [0.35, 0.15, 0.3, 0.2], rtol=1e-15)
    assert gt.dumps(gt.loads(gt.dumps(t))) == gt.dumps(t)


@pytest.mark.parametrize(
    "at, error, words",
    [
        ("s:1.6 m", TopologyError, ["disk 'd1'", "beyond beam 's'", "1.5"]),
        ("s:0.5000001 m", TopologyError, ["disk 'd1'", "ambiguous", "'s.n2'"]),
        ("q:0.3 m", TopologyError, ["disk 'd1'", "no beam 'q'"]),
        ("s:-0.2 m", ParameterError, ["disk 'd1'", "at"]),
        ("s:0.3 kg", ParameterError, ["disk 'd1'", "at"]),
    ],
)
def test_a_bad_station_is_refused_naming_the_body_and_field(at, error, words):
    with pytest.raises(error) as err:
        _rotor([0.25] * 6, at, "s.n4", "s.n6")
    for w in words:
        assert w in str(err.value)


def test_bad_stations_key_is_refused_naming_the_beam():
    t = gt.GearTrain("s", dimension="3d")
    with pytest.raises(ParameterError, match=r"beam 's': stations\[0\].*not inside"):
        t.add_beam("s", material=STEEL, sections=[{"length": 1.0, "outer_diameter": 0.05}],
                   stations=[1.2])  # fmt: skip
    with pytest.raises(ParameterError, match=r"beam 's': stations\[1\].*within"):
        t.add_beam("s", material=STEEL, sections=[{"length": 1.0, "outer_diameter": 0.05}],
                   stations=[0.3, 0.3])  # fmt: skip
