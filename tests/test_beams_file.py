"""Beam and disk tables of a train file: units at the boundary, errors that name the beam
(or disk) and the field, stations resolved to nodes."""

import copy

import numpy as np
import pytest

from geartrain.errors import ParameterError, TopologyError, TrainFileError
from geartrain.numeric import rotor
from geartrain.quantities.beams import parse_beam, parse_beams

DOC = {
    "beams": {
        "s": {
            "material": {
                "youngs_modulus": "211 GPa",
                "shear_modulus": "81.2 GPa",
                "density": "7810 kg/m^3",
            },
            "sections": [
                {"length": "0.25 m", "outer_diameter": "50 mm"},
                {"length": "250 mm", "outer_diameter": "0.05 m", "inner_diameter": "20 mm"},
                {"length": "0.5 m", "outer_diameter": "50 mm"},
            ],
        }
    },
    "disks": {
        "d": {
            "at": "s:0.5 m",
            "mass": "30 kg",
            "inertia": "0.3 kg m^2",
            "diametral_inertia": "0.17 kg*m^2",
        }
    },
}


def test_nodes_positions_and_sections():
    beams, disks = parse_beams(DOC)
    s = beams["s"]
    assert s.nodes == ("s.n0", "s.n1", "s.n2", "s.n3")
    np.testing.assert_allclose(s.z, [0, 0.25, 0.5, 1.0])
    np.testing.assert_allclose(s.inner_diameter, [0, 0.02, 0])
    assert s.elements == (("s.n0", "s.n1"), ("s.n1", "s.n2"), ("s.n2", "s.n3"))
    assert disks["d"].at == "s.n2" and disks["d"].mass == 30.0


def test_a_rotor_in_mm_n_s_has_the_frequencies_of_the_si_one():
    def wn(units):
        beams, disks = parse_beams(DOC, units)
        k = 1e6 if units == "SI" else 1e3  # N/m, N/mm
        sup = [rotor.Support.isotropic(n, k) for n in ("s.n0", "s.n3")]
        return rotor.whirl(rotor.assemble(beams, disks.values(), sup), 300.0).wn[:8]

    np.testing.assert_allclose(wn("mm-N-s"), wn("SI"), rtol=1e-9)
    beams, _ = parse_beams(DOC, "mm-N-s")
    assert beams["s"].z[-1] == pytest.approx(1000.0)
    assert beams["s"].youngs_modulus == pytest.approx(211e3)  # N/mm^2


def broken(path, value):
    doc = copy.deepcopy(DOC)
    *head, last = path
    t = doc
    for p in head:
        t = t[p]
    if value is KeyError:
        del t[last]
    else:
        t[last] = value
    return doc


@pytest.mark.parametrize(
    "path, value, error, words",
    [
        (
            ("beams", "s", "sections", 1, "length"),
            "-1 m",
            ParameterError,
            ["beam 's'", "sections[1]", "length"],
        ),
        (
            ("beams", "s", "sections", 0, "outer_diameter"),
            "50 kg",
            ParameterError,
            ["beam 's'", "sections[0]", "outer_diameter", "mass"],
        ),
        (
            ("beams", "s", "sections", 1, "inner_diameter"),
            "60 mm",
            ParameterError,
            ["beam 's'", "sections[1]", "inner_diameter", "below outer_diameter"],
        ),
        (
            ("beams", "s", "sections", 0, "outer_diam"),
            "5 mm",
            TrainFileError,
            ["beam 's'", "sections[0]", "unknown key 'outer_diam'"],
        ),
        (
            ("beams", "s", "material", "density"),
            KeyError,
            ParameterError,
            ["beam 's'", "material", "density is required"],
        ),
        (
            ("beams", "s", "material", "shear_modulus"),
            "20 GPa",
            ParameterError,
            ["beam 's'", "Poisson"],
        ),
        (
            ("beams", "s", "material", "youngs_modulus"),
            float("nan"),
            ParameterError,
            ["beam 's'", "youngs_modulus", "finite"],
        ),
        (("beams", "s", "sections"), [], ParameterError, ["beam 's'", "sections"]),
        (("beams", "s", "shear"), "timoshenko", ParameterError, ["beam 's'", "shear"]),
        (
            ("disks", "d", "at"),
            "s:0.3 m",
            TopologyError,
            ["disk 'd'", "at = 's:0.3 m'", "beam 's'", "s.n1 at 0.25", "s.n2 at 0.5"],
        ),
        (("disks", "d", "at"), "t.n1", TopologyError, ["disk 'd'", "'t.n1' is no beam node"]),
        (("disks", "d", "at"), "q:0.5 m", TopologyError, ["disk 'd'", "no beam 'q'"]),
        (("disks", "d", "mass"), "-3 kg", ParameterError, ["disk 'd'", "mass"]),
        (("disks", "d", "inertia"), "3 m", ParameterError, ["disk 'd'", "inertia"]),
        (("disks", "d", "spin"), 3, TrainFileError, ["disk 'd'", "unknown key 'spin'"]),
    ],
)
def test_bad_input_names_the_component_and_the_field(path, value, error, words):
    with pytest.raises(error) as info:
        parse_beams(broken(path, value))
    for w in words:
        assert w in str(info.value), (w, str(info.value))


def test_a_disk_may_not_take_a_node_name():
    doc = copy.deepcopy(DOC)
    doc["disks"] = {"s.n1": doc["disks"]["d"]}
    with pytest.raises(TopologyError, match="taken by a beam"):
        parse_beams(doc)


def test_a_beam_table_must_be_a_table():
    with pytest.raises(TrainFileError, match="beam 'b'"):
        parse_beam("b", [1, 2])


@pytest.mark.parametrize("units", ["SI", "mm-N-s", "in-lbf-s"])
def test_damping_at_hz_reads_a_frequency(units):
    # docs call at_hz a frequency, but "100 Hz" was refused as a dimensioned value of a
    # dimensionless field (and a train's table kept it as text for float() to fail on)
    import geartrain as gt

    doc = copy.deepcopy(DOC["beams"]["s"])
    eta = 0.004
    beta = eta / (2 * np.pi * 100.0)  # the viscous beta whose ratio is eta / 2 at 100 Hz
    for at in (100.0, "100 Hz", "0.1 kHz", "6000 1/min"):
        doc["damping"] = {"loss_factor": eta, "at_hz": at}
        assert parse_beam("s", doc, units).damping == pytest.approx(beta, rel=1e-14), at
    t = gt.GearTrain("b", dimension="3d", units=units)
    sec = [{"length": "0.5 m", "outer_diameter": "50 mm"}] * 2
    mat = DOC["beams"]["s"]["material"]
    t.add_beam("s", material=mat, sections=sec, damping={"loss_factor": eta, "at_hz": "100 Hz"})
    assert "damping = { loss_factor = 0.004, at_hz = 100.0 }" in gt.dumps(t)
    for bad in ("6000 rpm", "628 rad/s"):  # angular speeds (radians count as no unit)
        doc["damping"] = {"loss_factor": eta, "at_hz": bad}
        with pytest.raises(ParameterError, match=r"at_hz = .* is an angular speed"):
            parse_beam("s", doc, units)
    for bad in ("3 m", "100", "-5 Hz"):
        doc["damping"] = {"loss_factor": eta, "at_hz": bad}
        with pytest.raises(ParameterError, match=r"beam 's': damping: at_hz"):
            parse_beam("s", doc, units)


def test_a_beam_element_outside_a_shaft_is_refused_on_writing_not_dropped(tmp_path):
    """A beam element added on its own (add_element("beam", ...)) has no file form: the
    file was written without it and loaded as another train (nothing is lost: refused
    by name, nothing written); the shafts alone round-trip to the same modes."""
    import geartrain as gt
    from geartrain.model import trainfile

    mat = {"youngs_modulus": 2e11, "shear_modulus": 8e10, "density": 7800.0}
    t = gt.GearTrain("branch", dimension="3d")
    for name in ("s", "u"):
        t.add_beam(name, material=mat, sections=[{"length": 0.1, "outer_diameter": 0.02}] * 2)
    t.add_bearing("s.n0", kx=1e7, ky=1e7, kz=1e7, ktx=1e3, kty=1e3)
    t.add_bearing("u.n0", kx=1e7, ky=1e7, kz=1e7, ktx=1e3, kty=1e3)
    t.add_element("torsion", "s.n0", stiffness=1e4)
    t.add_joint("s.n2", "u.n0")  # one train, joined as a file can say it
    again = trainfile.loads(trainfile.dumps(t))
    np.testing.assert_allclose(again.modes().frequencies_hz, t.modes().frequencies_hz, rtol=1e-12)
    e = next(e for e in t.elements() if e.kind == "beam")
    attrs = {k: v for k, v in e.attrs.items() if k not in ("kind", "name", "of_beam")}
    t.add_element("beam", "s.n1", "u.n1", name="j1", **attrs)
    with pytest.raises(TrainFileError, match="beam 'j1' is not part of a beam shaft"):
        trainfile.dumps(t)
    with pytest.raises(TrainFileError, match="'j1'"):
        trainfile.save(t, tmp_path / "t.toml")
    assert not (tmp_path / "t.toml").exists()
