"""Design data beyond a solid disk and the ISO 53 rack, from add_* keywords and train
files: the basic-rack factors (``addendum``, ``dedendum``), web-and-rim blanks (``web``,
``rim``, ``hub``: mass, inertia and ISO 6336-1's C_R), the light-load factor (``load``)
and user materials (``docs/design_data.md``). Expected numbers are closed forms
written out here, not the library's own functions."""

import math

import pytest

import geartrain as gt
from geartrain.errors import ParameterError

RHO = gt.geometry.MATERIALS["steel"].density
M, B = 3e-3, 0.04


def pair(pinion=None, wheel=None, **mesh):
    t = gt.GearTrain("pair", units="m-N-s")
    t.add_gear("p", teeth=20, module=M, face_width=B, bore=0.02, bearing="rigid", **(pinion or {}))
    t.add_gear("g", teeth=61, module=M, face_width=B, bore=0.03, bearing="rigid", **(wheel or {}))
    t.add_mesh("p", "g", stiffness="iso6336", **mesh)
    return t


def annulus(outer, inner, width):
    """m and J of a hollow cylinder of steel: rho pi (D^2 - d^2) w / 4, m (D^2 + d^2) / 8."""
    m = RHO * math.pi * (outer**2 - inner**2) * width / 4
    return m, m * (outer**2 + inner**2) / 8


def test_rack_factors_set_tip_and_root_and_the_blank():
    h_a, h_f = 0.9, 1.4
    t = pair(pinion={"addendum": h_a, "dedendum": h_f})
    d = 20 * M
    da, df = d + 2 * M * h_a, d - 2 * M * h_f  # ISO 21771, x = 0
    got = t.derived("p")
    assert got["tip_diameter"] == pytest.approx(da, rel=1e-14)
    assert got["root_diameter"] == pytest.approx(df, rel=1e-14)
    m, J = annulus((da + df) / 2, 0.02, B)
    assert t.body("p")["mass"] == pytest.approx(m, rel=1e-13)
    assert t.body("p")["inertia"] == pytest.approx(J, rel=1e-13)


def test_dedendum_sets_c_b_as_iso_6336_writes_it():
    """C_B = [1 + 0.5 (1.2 - h_fP/m_n)] [1 - 0.02 (20 - alpha_n)], the mean over the two
    racks; everything else equal, the stiffness scales with it."""
    base, deep = pair(), pair(pinion={"dedendum": 1.4})
    c_b = (1 + 0.5 * (1.2 - 1.4) + 1 + 0.5 * (1.2 - 1.25)) / 2
    assert deep.derived("p-g")["C_B"] == pytest.approx(c_b, rel=1e-14)
    ratio = deep.derived("p-g")["stiffness"] / base.derived("p-g")["stiffness"]
    # eps_alpha is unchanged (the tips are): only C_B moves
    assert deep.derived("p-g")["eps_alpha"] == base.derived("p-g")["eps_alpha"]
    assert ratio == pytest.approx(c_b / 0.975, rel=1e-13)


def test_web_and_rim_blank_mass_inertia_and_c_r():
    web, rim, hub = 0.3, 0.009, 0.06
    t = pair(wheel={"web": web, "rim": rim, "hub": hub})
    solid = pair()
    d = 61 * M
    da, df = d + 2 * M, d - 2.5 * M
    inner = df - 2 * rim
    parts = [
        annulus((da + df) / 2, inner, B),  # rim
        annulus(inner, hub, web * B),  # web
        annulus(hub, 0.03, B),  # hub
    ]
    assert t.body("g")["mass"] == pytest.approx(sum(p[0] for p in parts), rel=1e-13)
    assert t.body("g")["inertia"] == pytest.approx(sum(p[1] for p in parts), rel=1e-13)
    # ISO 6336-1: C_R = 1 + ln(b_s/b) / (5 exp(s_R / (5 m_n))), s_R/m_n = 3
    c_r = 1 + math.log(web) / (5 * math.exp(rim / M / 5))
    assert t.derived("p-g")["C_R"] == pytest.approx(c_r, rel=1e-14)
    k, k0 = t.derived("p-g")["stiffness"], solid.derived("p-g")["stiffness"]
    assert k / k0 == pytest.approx(c_r, rel=1e-13)


def test_web_without_hub_reaches_the_bore_and_the_more_compliant_blank_governs():
    t = pair(pinion={"web": 0.5, "rim": 0.006}, wheel={"web": 0.25, "rim": 0.004})
    df = 20 * M - 2.5 * M
    inner = df - 2 * 0.006
    m = annulus((20 * M + 2 * M + df) / 2, inner, B)[0] + annulus(inner, 0.02, 0.5 * B)[0]
    assert t.body("p")["mass"] == pytest.approx(m, rel=1e-13)
    # two webs: the smaller C_R (s_R/m_n held to >= 1: 0.004 m is 1.33 m_n)
    c_r = [
        1 + math.log(w) / (5 * math.exp(max(s / M, 1) / 5))
        for w, s in ((0.5, 0.006), (0.25, 0.004))
    ]
    assert t.derived("p-g")["C_R"] == pytest.approx(min(c_r), rel=1e-14)


def test_light_load_factor():
    """Below F_t K_A / b = 100 N/mm, c' carries (F_t K_A / b / 100 N/mm)^0.25; above, 1.
    ``load`` is a force per face width: a bare number in the train's system (N/m in
    m-N-s), or with a unit."""
    k0 = pair().derived("p-g")["stiffness"]
    for load in ("50 N/mm", 5e4):
        got = pair(load=load).derived("p-g")["stiffness"] / k0
        assert got == pytest.approx(0.5**0.25, 1e-13)
    assert pair(load=250e3).derived("p-g")["stiffness"] == k0
    assert pair(load="250 N/mm").derived("p-g")["stiffness"] == k0


def test_the_keys_in_a_train_file_give_the_same_numbers(tmp_path):
    t = pair(
        pinion={"dedendum": 1.3, "material": {"E": 1.1e11, "nu": 0.34, "density": 8800.0}},
        wheel={"web": 0.3, "rim": 0.009, "hub": 0.06},
        load="60 N/mm",
    )
    text = gt.dumps(t)  # design data written back in the train's m-N-s (N/m)
    for key in ("dedendum = 1.3", "web = 0.3", "rim = 0.009", "hub = 0.06", "load = 60000.0"):
        assert key in text
    path = tmp_path / "pair.toml"
    path.write_text(text)
    u = gt.load(path)
    for n in ("p", "g", "p-g"):
        assert u.derived(n) == t.derived(n)
    # a user material: its density sets the mass, its E the stiffness (E / E_st)
    m_steel = pair(pinion={"dedendum": 1.3}).body("p")["mass"]
    assert u.body("p")["mass"] / m_steel == pytest.approx(8800.0 / RHO, rel=1e-13)


@pytest.mark.parametrize(
    "gear, mesh, message",
    [
        ({"web": 0.3}, {}, "gear 'g': web is given without rim"),
        ({"rim": 0.01}, {}, "gear 'g': rim is given without web"),
        ({"hub": 0.06}, {}, "gear 'g': hub is read only with web and rim"),
        ({"web": 0.3, "rim": 0.08}, {}, "gear 'g': rim = 0.08 m leaves no web"),
        ({"web": 0.3, "rim": 0.009, "hub": 0.02}, {}, "gear 'g': hub = 0.02 m must exceed"),
        ({"web": -0.3, "rim": 0.009}, {}, "gear 'g': web"),
        ({"dedendum": 0.0}, {}, "gear 'g': dedendum"),
        ({}, {"load": -5.0}, "mesh 'p-g': load"),
    ],
)
def test_bad_blank_and_rack_data_name_the_gear_and_the_field(gear, mesh, message):
    with pytest.raises(ParameterError, match=message):
        pair(wheel=gear, **mesh)


def test_load_without_iso6336_is_an_error():
    t = gt.GearTrain("pair", units="m-N-s")
    t.add_gear("p", teeth=20, module=M, face_width=B)
    t.add_gear("g", teeth=61, module=M, face_width=B)
    with pytest.raises(ParameterError, match="mesh 'p-g': load is read by stiffness = 'iso6336'"):
        t.add_mesh("p", "g", stiffness=3e8, load=50.0)


def test_a_train_reproduces_kisssofts_stage_3_single_stiffness_from_its_keys():
    """KISSsoft's ISO 6336:2006 method B report of the NREL 5 MW gearbox's helical
    stage (tests/test_geometry_iso6336.py cites it): z 24/95, m_n 14 mm, beta 10
    degrees, b 360 mm, x 0.48/0.6691, a 861 mm, a web-and-rim wheel with b_s/b 0.25 and
    s_R/m_n 5. Its c' (13.832), C_R (0.898), C_B (0.975) and eps_beta (1.421) do not
    depend on the tips (KISSsoft's tip alteration has no train key), so the train's
    keys reproduce them to the printed digits."""
    t = gt.GearTrain("nrel stage 3", units="m-N-s")
    kw = dict(module=14e-3, face_width=0.36, bearing="rigid")
    t.add_gear("pinion", teeth=24, helix_angle=10.0, shift=0.48, **kw)
    t.add_gear("wheel", teeth=95, helix_angle=-10.0, shift=0.6691, web=0.25, rim=0.07, **kw)
    t.add_mesh("pinion", "wheel", stiffness="iso6336", center_distance=0.861)
    d = t.derived("pinion-wheel")
    for field, text in (("c_prime", "13.832"), ("C_R", "0.898"), ("C_B", "0.975"),
                        ("eps_beta", "1.421"), ("alpha_wt", "22.856")):  # fmt: skip
        assert abs(d[field] - float(text)) <= 0.5e-3, (field, d[field], text)
