"""Planetary sets from design data (issue 23, item 4): teeth, module, face width and
shifts derive the radii, masses, inertias, carrier radius, mesh angles and ISO 6336
stiffnesses, checked against closed forms (ISO 21771's diameters, the disk blank) and a
second method (the same gears as an ordinary pair); the set with the derived numbers
typed in has the same modes; train files round-trip; unassemblable sets are refused.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize

import geartrain as gt
from geartrain.errors import GearTrainError, ParameterError, TopologyError
from geartrain.numeric.assembly import assemble

M_N, B = 2e-3, 0.03  # module and face width, m
Z_S, Z_P, Z_R = 21, 30, 81  # z_r = z_s + 2 z_p; (21 + 81) / 3 = 34
BEARING = {"kx": 3e8, "ky": 3e8}
PIN = {"kr": 2e8, "kt": 2e8}
CARRIER = {"mass": 7.5, "inertia": 4.4e-2, "bearing": {"kx": 6e8, "ky": 6e8}}


def designed(planets=3, *, units="m-N-s", shifts=(0.0, 0.0, 0.0), teeth=(Z_S, Z_P, Z_R), **extra):
    """A set written from design data (shifts of sun, planet, ring)."""
    t = gt.GearTrain("designed", units=units)
    spec = {
        "planets": planets,
        "module": M_N,
        "face_width": B,
        "sun": {"teeth": teeth[0], "shift": shifts[0], "bore": 0.01, "bearing": BEARING},
        "planet": {"teeth": teeth[1], "shift": shifts[1], "bore": 0.015, "pin": PIN},
        "ring": {
            "teeth": teeth[2],
            "shift": shifts[2],
            "outer_diameter": 0.2,
            "bearing": BEARING,
            "torsion": 1e7,
        },  # fmt: skip
        "carrier": dict(CARRIER),
        "sun_mesh": {"stiffness": "iso6336", "ste": 1e-6},
        "ring_mesh": {"stiffness": "iso6336"},
    }
    for key, value in extra.items():
        if isinstance(value, dict):
            spec[key] = {**spec[key], **value}
        else:
            spec[key] = value
    s = t.add_planetary("s1", **spec)
    return t, s


def typed_in(t: gt.GearTrain, s) -> gt.GearTrain:
    """The same set with every derived number typed in (no design data)."""
    u = gt.GearTrain("typed", units=t.units)

    def body(name):
        b = t.body(name)
        return {k: b[k] for k in ("mass", "inertia", "base_radius", "teeth")}

    u.add_planetary(
        "s1",
        planets=len(s.planets),
        sun={**body(s.sun), "bearing": BEARING},
        planet={**body(s.planets[0]), "pin": PIN},
        ring={**body(s.ring), "bearing": BEARING, "torsion": 1e7},
        carrier={**CARRIER, "radius": t.body(s.carrier)["radius"]},
        sun_mesh={
            "stiffness": t.element(s.sun_meshes[0]).attrs["stiffness"],
            "ste": 1e-6,
            "pressure_angle": t.derived(s.sun_meshes[0])["alpha_wt"],
        },  # fmt: skip
        ring_mesh={
            "stiffness": t.element(s.ring_meshes[0]).attrs["stiffness"],
            "pressure_angle": t.derived(s.ring_meshes[0])["alpha_wt"],
        },  # fmt: skip
    )
    return u


def eig_hz(t):
    sys_ = assemble(t)
    w2 = scipy.linalg.eigh(sys_.K, sys_.M, eigvals_only=True)
    return np.sqrt(np.clip(w2, 0, None)) / (2 * math.pi), sys_


def test_derived_numbers_are_iso_21771_and_the_disk_blank():
    t, s = designed()
    a = math.cos(math.radians(20.0))
    rho = gt.geometry.material("steel").density
    # r_c: the zero-backlash centre distance of unshifted gears, m (z_s + z_p) / 2
    assert math.isclose(t.body(s.carrier)["radius"], M_N * (Z_S + Z_P) / 2, rel_tol=1e-14)
    for name, z in ((s.sun, Z_S), (s.planets[1], Z_P), (s.ring, Z_R)):
        assert math.isclose(t.body(name)["base_radius"], M_N * z * a / 2, rel_tol=1e-14)
    # the planet's blank: a disk of the mean of tip (z + 2) m and root (z - 2.5) m
    # diameters with its 15 mm bore (ISO 6336-1's equivalent disk)
    r_o, r_i = M_N * (2 * Z_P - 0.5) / 4, 0.015 / 2
    m = rho * math.pi * (r_o**2 - r_i**2) * B
    assert math.isclose(t.body(s.planets[2])["mass"], m, rel_tol=1e-12)
    assert math.isclose(t.body(s.planets[2])["inertia"], m * (r_o**2 + r_i**2) / 2, rel_tol=1e-12)
    # unshifted, standard centres: the meshes' LOA at the 20 degree pressure angle
    for n, psi in enumerate(s.angles):
        assert math.isclose(t.element(s.sun_meshes[n]).attrs["angle"], (psi + 70.0) % 360.0)
        assert math.isclose(t.element(s.ring_meshes[n]).attrs["angle"], (psi + 110.0) % 360.0)


def test_mesh_stiffnesses_equal_those_of_the_same_gears_as_a_pair():
    t, s = designed()
    pair = gt.GearTrain("pair", units="m-N-s")
    pair.add_gear("s", teeth=Z_S, module=M_N, face_width=B, bore=0.01, bearing="rigid")
    pair.add_gear("p", teeth=Z_P, module=M_N, face_width=B, bore=0.015, bearing="rigid")
    pair.add_ring("r", teeth=Z_R, module=M_N, face_width=B, outer_diameter=0.2, bearing="rigid")
    pair.add_mesh("s", "p", stiffness="iso6336")
    pair.add_element("internal_mesh", "r", "p", name="r-p", stiffness="iso6336", angle=0.0)
    for mine, theirs in ((s.sun_meshes, "s-p"), (s.ring_meshes, "r-p")):
        k = pair.element(theirs).attrs["stiffness"]
        for e in mine:
            assert math.isclose(t.element(e).attrs["stiffness"], k, rel_tol=1e-12)
    # and they differ from each other (the internal mesh is stiffer), so the test can fail
    assert (
        t.element(s.ring_meshes[0]).attrs["stiffness"]
        > 1.2 * (t.element(s.sun_meshes[0]).attrs["stiffness"])
    )


@pytest.mark.parametrize("planets", [2, 3])
def test_designed_set_has_the_modes_of_its_numbers_typed_in(planets):
    t, s = designed(planets)
    u = typed_in(t, s)
    f_t, a = eig_hz(t)
    f_u, b = eig_hz(u)
    assert a.dofs == b.dofs
    assert np.abs(a.K - b.K).max() <= 1e-12 * np.abs(a.K).max()
    assert np.abs(a.M - b.M).max() <= 1e-12 * np.abs(a.M).max()
    np.testing.assert_allclose(f_t, f_u, rtol=1e-12, atol=1e-12 * f_t.max())
    # the comparison can fail: a planet 1 % heavier moves the modes
    u.set(s.planets[0], "mass", 1.01 * u.body(s.planets[0])["mass"])
    assert np.abs(eig_hz(u)[0] - f_t).max() > 1e-6 * f_t.max()


def test_shifted_set_runs_at_the_zero_backlash_centre_distance():
    """Shifts x_s + x_p = 0.3: r_c from inv alpha_wt = inv alpha + 2 tan alpha (x_s +
    x_p) / (z_s + z_p) solved here by brentq; the ring's shift chosen so that the ring
    mesh meets the same centres without backlash (ISO 21771's signed form for an
    internal pair, z_ring < 0: inv alpha_wt = inv alpha + 2 tan alpha (x_p + x_r) /
    (z_p - z_r))."""

    def inv(x):
        return math.tan(x) - x

    alpha = math.radians(20.0)
    xs, xp = 0.1, 0.2
    target = inv(alpha) + 2 * math.tan(alpha) * (xs + xp) / (Z_S + Z_P)
    awt = scipy.optimize.brentq(lambda x: inv(x) - target, 0.1, 1.0, xtol=1e-15)
    a = M_N * (Z_S + Z_P) * math.cos(alpha) / (2 * math.cos(awt))
    # the internal pair at the same a: (z_r - z_p) m cos(alpha) / (2 cos a_wr) = a
    awr = math.acos(M_N * (Z_R - Z_P) * math.cos(alpha) / (2 * a))
    xr = -xp - (inv(awr) - inv(alpha)) * (Z_R - Z_P) / (2 * math.tan(alpha))
    t, s = designed(shifts=(xs, xp, xr))
    assert math.isclose(t.body(s.carrier)["radius"], a, rel_tol=1e-12)
    assert math.isclose(t.derived(s.sun_meshes[0])["alpha_wt"], math.degrees(awt), rel_tol=1e-9)
    assert math.isclose(t.derived(s.ring_meshes[0])["alpha_wt"], math.degrees(awr), rel_tol=1e-9)
    psi = s.angles[1]
    assert math.isclose(
        t.element(s.sun_meshes[1]).attrs["angle"],
        (psi - math.degrees(awt) + 90) % 360,
        rel_tol=1e-9,
    )
    assert math.isclose(
        t.element(s.ring_meshes[1]).attrs["angle"],
        (psi + math.degrees(awr) + 90) % 360,
        rel_tol=1e-9,
    )


def test_mesh_phases_follow_the_teeth():
    """z_s = 20, z_r = 82, 3 planets: (20 + 82) / 3 = 34 assembles, and planet n's sun
    phase frac(z_s psi_n / 360) (Parker & Lin 2004) is 2/3, 1/3: equal to its ring phase."""
    t, s = designed(teeth=(20, 31, 82))
    expect = [(20 * psi / 360.0) % 1.0 for psi in s.angles]
    np.testing.assert_allclose(s.sun_phases, [0.0, 2 / 3, 1 / 3], atol=1e-12)
    np.testing.assert_allclose(s.sun_phases, expect, atol=1e-12)
    np.testing.assert_allclose(s.ring_phases, s.sun_phases, atol=1e-12)


def test_units_preset_gives_the_same_matrices():
    t, _ = designed()
    u = gt.GearTrain("mm", units="mm-N-s")
    u.add_planetary(
        "s1", planets=3, module="2 mm", face_width="30 mm",
        sun={"teeth": Z_S, "bore": "10 mm", "bearing": {"kx": "3e8 N/m", "ky": "3e8 N/m"}},
        planet={"teeth": Z_P, "bore": "15 mm", "pin": {"kr": "2e8 N/m", "kt": "2e8 N/m"}},
        ring={"teeth": Z_R, "outer_diameter": "200 mm", "torsion": "1e7 N*m/rad",
              "bearing": {"kx": "3e8 N/m", "ky": "3e8 N/m"}},
        carrier={"mass": "7.5 kg", "inertia": "4.4e-2 kg*m^2",
                 "bearing": {"kx": "6e8 N/m", "ky": "6e8 N/m"}},
        sun_mesh={"stiffness": "iso6336", "ste": "1e-6 m"}, ring_mesh={"stiffness": "iso6336"},
    )  # fmt: skip
    assert math.isclose(u.body("s1.carrier")["radius"], 1e3 * t.body("s1.carrier")["radius"])
    # the flexible modes (the rigid-body one is round-off about 0 in either system)
    np.testing.assert_allclose(eig_hz(u)[0][1:], eig_hz(t)[0][1:], rtol=1e-9)


TOML = """
name = "designed"
units = "m-N-s"

[planetary.s1]
planets = 3
module = 2e-3
face_width = 0.03

[planetary.s1.sun]
teeth = 21
bore = 0.01
bearing = { kx = 3e8, ky = 3e8 }

[planetary.s1.ring]
teeth = 81
outer_diameter = 0.2
bearing = { kx = 3e8, ky = 3e8 }
torsion = 1e7

[planetary.s1.carrier]
mass = 7.5
inertia = 4.4e-2
bearing = { kx = 6e8, ky = 6e8 }

[planetary.s1.planet]
teeth = 30
bore = 0.015
pin = { kr = 2e8, kt = 2e8 }

[planetary.s1.sun_mesh]
stiffness = "iso6336"
ste = 1e-6

[planetary.s1.ring_mesh]
stiffness = "iso6336"
"""


def test_train_file_equals_python_and_round_trips(tmp_path):
    t, _ = designed()
    f = gt.loads(TOML)
    a, b = assemble(t), assemble(f)
    assert a.dofs == b.dofs and np.array_equal(a.M, b.M) and np.array_equal(a.K, b.K)
    path = tmp_path / "set.toml"
    gt.save(f, path)
    g = gt.load(path)
    assert gt.dumps(g) == gt.dumps(f)
    c = assemble(g)
    assert c.dofs == a.dofs and np.array_equal(c.M, a.M) and np.array_equal(c.K, a.K)
    for name in ("s1.sun", "s1.ring", "s1.p2", "s1.carrier"):
        assert dict(g.body(name)) == dict(f.body(name))
    with pytest.raises(GearTrainError):
        gt.save(f, path)  # refuses to overwrite


@pytest.mark.parametrize(
    "change, error, fragments",
    [
        ({"planets": 4}, TopologyError, ["'s1'", "teeth", "(z_sun + z_ring) / 4", "25.5"]),
        ({"teeth": (Z_S, Z_P, Z_R + 3)}, TopologyError, ["'s1'", "ring.teeth", "z_planet = 81"]),
        ({"angles": [0.0, 100.0, 200.0], "planets": None}, TopologyError, ["angles[1]", "p2"]),
        ({"carrier": {"radius": 0.05}}, ParameterError, ["carrier.radius", "0.051"]),
        ({"sun_mesh": {"pressure_angle": 22.0}}, ParameterError, ["sun_mesh.pressure_angle"]),
        (
            {"ring": {"module": 2.5e-3, "outer_diameter": 0.3}},
            ParameterError,
            ["ring.module", "basic rack"],
        ),
        ({"planet": {"teeth": 0}}, ParameterError, ["planet", "teeth"]),
        ({"module": -1.0}, ParameterError, ["s1", "module"]),
        ({"planets": 6}, TopologyError, ["overlap", "tip"]),
    ],
    ids=[
        "not-whole",
        "not-coaxial",
        "angles",
        "radius",
        "pressure-angle",
        "module",
        "teeth",
        "negative-module",
        "neighbours",
    ],  # fmt: skip
)
def test_bad_designed_sets_are_refused_naming_set_and_field(change, error, fragments):
    with pytest.raises(error) as err:
        designed(**change)
    for frag in fragments:
        assert frag in str(err.value), (frag, str(err.value))
    assert "planetary 's1'" in str(err.value)
    assert str(err.value).count("planetary 's1'") == 1


def test_bad_train_file_names_the_table():
    with pytest.raises(GearTrainError) as err:
        gt.loads(TOML.replace("teeth = 81", "teeth = 84"))
    assert "[planetary.s1]" in str(err.value) and "ring.teeth" in str(err.value)
