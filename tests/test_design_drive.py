"""The drive sense carried from one declared input through the kinematics to every
positioned mesh (``GearTrain.set_drive``, the train-file key ``drive``), and derived
fields following a later ``t.set(...)`` (``docs/design_data.md``)."""

import math
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
from geartrain.errors import ParameterError, TopologyError
from geartrain.numeric.assembly import assemble

EXAMPLES = Path(__file__).parents[1] / "examples"
TWO_STAGE = (EXAMPLES / "two_stage_design.toml").read_text()
M = 3e-3


def without_senses(text: str, sense: int) -> str:
    """The two-stage example with its per-mesh driver_sense keys replaced by a drive."""
    lines = text.splitlines(keepends=True)
    out = "".join(x for x in lines if not x.startswith("driver_sense"))
    assert len(lines) - out.count("\n") == 2
    return out.replace(
        'units = "m-N-s"', f'units = "m-N-s"\ndrive = {{ input = "motor", sense = {sense} }}'
    )


def test_a_drive_gives_the_per_mesh_senses_of_the_example():
    """The example types -1 on p1-g1 (the motor turns p1 clockwise) and +1 on p2-g2;
    the drive from the motor, clockwise, finds the same and the same M and K."""
    typed = gt.loads(TWO_STAGE)
    driven = gt.loads(without_senses(TWO_STAGE, -1))
    for m in typed.meshes:
        assert driven.element(m).attrs["angle"] == typed.element(m).attrs["angle"]
        assert driven.derived(m)["driver_sense"] == typed.derived(m)["driver_sense"]
    a, b = assemble(typed), assemble(driven)
    assert np.array_equal(a.M, b.M) and np.array_equal(a.K, b.K)


def _direction(t, mesh):
    a, b = (t.design_data(n)["position"] for n in t.element(mesh).ends)
    return math.degrees(math.atan2(b[1] - a[1], b[0] - a[0]))


def test_reversing_the_input_mirrors_every_loa_angle():
    """Spec §3: reversing the drive moves contact to the other flank (alpha_wt ->
    -alpha_wt): each LOA is mirrored in its line of centres, angle(+) + angle(-) =
    2 theta_e + 180 degrees, theta_e the direction of the line of centres."""
    plus = gt.loads(without_senses(TWO_STAGE, 1))
    minus = gt.loads(without_senses(TWO_STAGE, -1))
    for m in plus.meshes:
        s = plus.element(m).attrs["angle"] + minus.element(m).attrs["angle"]
        want = 2 * _direction(plus, m) + 180.0
        assert math.cos(math.radians(s - want)) == pytest.approx(1.0, abs=1e-14)
        # alpha_wt itself is the centres'; the flank's side of the line of centres flips
        alpha = plus.derived(m)["alpha_wt_positions"]
        assert minus.derived(m)["alpha_wt_positions"] == alpha
        off = [((t.element(m).attrs["angle"] - _direction(t, m)) % 360) for t in (plus, minus)]
        assert {round(x, 9) for x in off} == {round(90 - alpha, 9), round(90 + alpha, 9)}
        assert plus.derived(m)["driver_sense"] == -minus.derived(m)["driver_sense"]


def idler(sense=1, reverse_second=False, **second):
    """p drives i drives g, in a row along x at their reference distances; the second
    mesh declared i -> g, or g -> i."""
    t = gt.GearTrain("idler", units="m-N-s")
    teeth = {"p": 20, "i": 31, "g": 45}
    # at the reference distances, off a straight line (each line of centres its own way)
    a1, a2, t1, t2 = (20 + 31) * M / 2, (31 + 45) * M / 2, math.radians(10), math.radians(-25)
    i = (a1 * math.cos(t1), a1 * math.sin(t1))
    x = {"p": (0.0, 0.0), "i": i, "g": (i[0] + a2 * math.cos(t2), i[1] + a2 * math.sin(t2))}
    for n, z in teeth.items():
        t.add_gear(n, teeth=z, module=M, face_width=0.03, position=x[n], bearing=(1e9, 1e9))
    t.add_mesh("p", "i", stiffness="iso6336")
    ends = ("g", "i") if reverse_second else ("i", "g")
    t.add_mesh(*ends, stiffness="iso6336", **second)
    t.add_inertia("motor", inertia=0.01)
    t.add_shaft("motor", "p", stiffness=1e4)
    t.set_drive("motor", sense)
    return t


@pytest.mark.parametrize("sense", [1, -1])
@pytest.mark.parametrize("reverse_second", [False, True])
def test_idler_train_flanks_follow_the_speeds(sense, reverse_second):
    """Power flows p -> i -> g: at each mesh the contact force (along the LOA n, the
    push of the mesh's first end on its second) puts power into the downstream gear
    (torque times speed > 0), takes it from the upstream one, and pushes the
    downstream gear towards its own centre."""
    t = idler(sense, reverse_second)
    rpm = t.speeds("motor", 1000.0 * sense).rpm
    for mesh, up in (("p-i", "p"), ("g-i" if reverse_second else "i-g", "i")):
        d = t.derived(mesh)
        first, second = t.element(mesh).ends
        n = np.array(
            [math.cos(math.radians(d["loa_angle"])), math.sin(math.radians(d["loa_angle"]))]
        )
        P = np.array(d["pitch_point"])
        for body, force in ((first, -n), (second, n)):
            r = P - np.array(t.design_data(body)["position"])
            torque = r[0] * force[1] - r[1] * force[0]
            power = torque * rpm[body]
            if body == up:
                assert power < 0, (mesh, body)
            else:
                assert power > 0, (mesh, body)
                assert force @ -r > 0  # a push, towards the gear's own centre


def test_declaring_a_mesh_the_other_way_round_is_the_same_contact():
    """g -> i instead of i -> g: the same contact line, pointing the other way (the
    angle 180 degrees apart), and identical M and K (the deflection is the same)."""
    a, b = idler(), idler(reverse_second=True)
    diff = b.element("g-i").attrs["angle"] - a.element("i-g").attrs["angle"]
    assert math.cos(math.radians(diff)) == pytest.approx(-1.0, abs=1e-14)
    ka, kb = assemble(a), assemble(b)
    assert np.allclose(ka.K, kb.K, rtol=0, atol=1e-6 * np.abs(ka.K).max())
    assert np.array_equal(ka.M, kb.M)


def test_the_per_mesh_key_overrides_the_drive():
    free = idler(1)
    own = idler(1, driver_sense=-free.derived("i-g")["driver_sense"])
    assert own.derived("i-g")["driver_sense"] == -free.derived("i-g")["driver_sense"]
    assert own.derived("p-i") == free.derived("p-i")
    assert "driver_sense" in own.design_data("i-g")


def test_a_mesh_added_after_the_drive_is_placed_at_the_next_analysis():
    t = idler(-1)
    t.add_gear("h", teeth=25, module=M, face_width=0.03, bearing=(1e9, 1e9),
               position=(0.0, -(20 + 25) * M / 2))  # fmt: skip
    t.add_mesh("p", "h", stiffness="iso6336")  # p turns clockwise: -1
    assert t.derived("p-h")["driver_sense"] == -1
    t.modes()
    u = gt.loads(gt.dumps(t))
    assert u.element("p-h").attrs["angle"] == t.element("p-h").attrs["angle"]


def test_the_drive_round_trips_and_can_be_removed():
    t = idler(-1)
    text = gt.dumps(t)
    assert 'drive = { input = "motor", sense = -1 }' in text
    assert gt.loads(text).drive == ("motor", -1)
    t.set_drive(None)
    assert t.drive is None and t.derived("p-i")["driver_sense"] == 1


@pytest.mark.parametrize(
    "args, error, message",
    [
        (("nobody", 1), TopologyError, "drive: unknown input body 'nobody'"),
        (("motor", 0), ParameterError, "drive sense must be \\+1 or -1"),
        (("motor", True), ParameterError, "drive sense must be \\+1 or -1"),
    ],
)
def test_bad_drives(args, error, message):
    t = idler()
    before = {m: t.element(m).attrs["angle"] for m in t.meshes}
    with pytest.raises(error, match=message):
        t.set_drive(*args)
    assert {m: t.element(m).attrs["angle"] for m in t.meshes} == before
    assert t.drive == ("motor", 1)


def test_a_drive_the_kinematics_cannot_follow_is_an_error_naming_it():
    """Two positioned gears that nothing joins: driving one leaves the other's speed
    open, and the error says it came from the drive."""
    t = gt.GearTrain("loop", units="m-N-s")
    for n, pos in (("a", (0.0, 0.0)), ("b", (0.1, 0.0))):
        t.add_gear(n, teeth=20, module=M, face_width=0.03, position=pos, bearing="rigid")
    with pytest.raises(TopologyError, match="drive from 'a'"):
        t.set_drive("a", 1)  # the gears are not joined: no kinematics


def test_set_position_moves_the_angle_and_the_stiffness_as_a_fresh_build():
    """t.set of a position re-derives the mesh exactly as building the train with the
    new position would (angle, centre distance, alpha_wt, eps_alpha, stiffness)."""
    t, ref = idler(), idler()
    i = t.design_data("i")["position"]
    a = (20 + 31) * M / 2
    new = [i[0] - a * math.cos(math.radians(40)), i[1] - a * math.sin(math.radians(40))]
    t.set("p", "position", new)  # p swung 30 degrees round i
    fresh = gt.loads(gt.dumps(t))  # the file holds the new position
    assert fresh.design_data("p")["position"] == new
    assert t.derived("p-i") == fresh.derived("p-i")
    # the line of centres turned by 30 degrees, and the LOA with it
    turn = t.element("p-i").attrs["angle"] - ref.element("p-i").attrs["angle"]
    assert math.cos(math.radians(turn - 30.0)) == pytest.approx(1.0, abs=1e-14)
    assert t.derived("p-i")["stiffness"] == ref.derived("p-i")["stiffness"]


def test_set_design_values_re_derive_mass_inertia_and_stiffness():
    t = idler()
    k_steel = t.derived("p-i")["stiffness"]
    m_steel = t.body("p")["mass"]
    t.set("i", "face_width", 0.05)
    t.set("p", "material", "bronze")
    rebuilt = gt.loads(gt.dumps(t))
    for n in ("p", "i", "p-i", "i-g"):
        assert t.derived(n) == rebuilt.derived(n)
    b = 0.03
    r_mean = lambda z: (z * M + 2 * M + z * M - 2.5 * M) / 4  # noqa: E731
    rho = gt.geometry.MATERIALS["steel"].density
    assert t.body("i")["mass"] == pytest.approx(rho * math.pi * r_mean(31) ** 2 * 0.05, 1e-13)
    bronze, steel = (gt.geometry.MATERIALS[n] for n in ("bronze", "steel"))
    assert t.body("p")["mass"] / m_steel == pytest.approx(bronze.density / steel.density, 1e-13)
    e1, e2 = bronze.youngs_modulus, steel.youngs_modulus
    e_ratio = 2 * e1 * e2 / (e1 + e2) / gt.geometry.materials.E_STEEL  # ISO's E / E_st
    assert t.derived("p-i")["stiffness"] / k_steel == pytest.approx(e_ratio, rel=1e-13)
    # the common face width is the narrower gear's: p-i keeps 0.03
    assert t.derived("p-i")["stiffness"] / b == pytest.approx(
        rebuilt.derived("p-i")["c_gamma_alpha"] * 1e9, 1e-13
    )


def test_a_given_base_radius_moves_the_loa_and_the_mesh_sense_can_be_set():
    t = idler()
    alpha = t.derived("p-i")["alpha_wt_positions"]
    r = t.body("p")["base_radius"] * 0.99
    t.set("p", "base_radius", r)
    a = t.derived("p-i")["position_distance"]
    r_i = t.body("i")["base_radius"]
    assert t.derived("p-i")["alpha_wt_positions"] == pytest.approx(
        math.degrees(math.acos((r + r_i) / a)), rel=1e-12
    )
    assert t.derived("p-i")["alpha_wt_positions"] > alpha
    assert "base_radius" in gt.dumps(t).split("[gears.p]")[1].split("[")[0]
    before = t.element("p-i").attrs["angle"]
    t.set("p-i", "driver_sense", -t.derived("p-i")["driver_sense"])
    assert t.element("p-i").attrs["angle"] != before


def test_a_failed_set_changes_nothing():
    t = idler()
    before = {n: dict(t.derived(n)) for n in ("p", "i", "p-i", "i-g")}
    i = t.design_data("i")["position"]
    with pytest.raises(ParameterError, match="mesh 'p-i'"):
        t.set("p", "position", (i[0] - 0.01, i[1]))  # the base circles overlap
    with pytest.raises(ParameterError, match="gear 'i': module"):
        t.set("i", "module", -1.0)
    assert {n: t.derived(n) for n in before} == before


def test_set_on_trains_without_design_data_is_unchanged():
    t = gt.models.model_a()
    m = t.meshes[0]
    t.set(m, "stiffness", 1.5 * t.element(m).attrs["stiffness"])
    assert "design" not in t.element(m).attrs and t.derived(m) == {}


@pytest.mark.parametrize(
    "line, message",
    [
        ('drive = "motor"', "drive must be a table"),
        ("drive = { sense = 1 }", "drive: missing required key 'input'"),
        ('drive = { input = "motor", sense = 1, speed = 3 }', "drive: unknown key 'speed'"),
        ('drive = { input = "motor", sense = 2 }', "drive: .*sense must be \\+1 or -1"),
        ('drive = { input = "nobody" }', "drive: .*unknown input body 'nobody'"),
    ],
)
def test_bad_drive_in_a_train_file_names_the_key(line, message):
    text = without_senses(TWO_STAGE, -1).replace('drive = { input = "motor", sense = -1 }', line)
    with pytest.raises(gt.errors.GearTrainError, match=message):
        gt.loads(text)


def positioned_set(source, held, sense, angles=(0.0, 120.0, 240.0)):
    """A planetary set of positioned sun, ring and planets on a carrier, ``held``
    held (torsion rigid) and a motor on ``source``, driven in ``sense``."""
    r_c, r_p, a_s, a_r = 0.08, 0.025, math.radians(21.0), math.radians(24.0)
    t = gt.GearTrain("set", units="m-N-s")

    def hold(n):
        return {"torsion": "rigid"} if n == held else {}

    brg = {"bearing": (2e8, 2e8)}
    t.add_gear("sun", mass=1.0, inertia=1e-3, base_radius=r_c * math.cos(a_s) - r_p,
               position=(0.0, 0.0), **brg, **hold("sun"))  # fmt: skip
    t.add_ring("ring", mass=5.0, inertia=5e-2, base_radius=r_c * math.cos(a_r) + r_p,
               position=(0.0, 0.0), **brg, **hold("ring"))  # fmt: skip
    t.add_carrier("carrier", mass=3.0, inertia=2e-2, radius=r_c, **brg, **hold("carrier"))
    for i, psi in enumerate(angles):
        c = (r_c * math.cos(math.radians(psi)), r_c * math.sin(math.radians(psi)))
        t.add_gear(f"p{i}", mass=0.5, inertia=1e-4, base_radius=r_p, position=c)
        t.add_pin("carrier", f"p{i}", angle=psi, kr=2e8, kt=3e8)
        t.add_mesh("sun", f"p{i}", stiffness=4e8)
        t.add_internal_mesh("ring", f"p{i}", stiffness=5e8)
    t.add_inertia("motor", inertia=0.01)
    t.add_shaft("motor", source, stiffness=1e5)
    t.set_drive("motor", sense)
    return t


SETS = [("sun", "ring"), ("sun", "carrier"), ("ring", "sun"), ("ring", "carrier"),
        ("carrier", "sun"), ("carrier", "ring")]  # fmt: skip


@pytest.mark.parametrize("sense", [1, -1])
@pytest.mark.parametrize("source, held", SETS)
def test_planetary_flanks_follow_the_planets_equilibrium(source, held, sense):
    """A planet in equilibrium takes opposite pushes on its two sides: the sun and the
    ring push it the same way round the set, its pin the other. Driven through a
    central gear (sense s), the planets push back on it, -s, and so on the other
    central gear; driven through the carrier, they push both central gears forward,
    +s. The contact force on each central gear (the first end of its meshes: -n, n
    the LOA) must turn it that way, whichever member is held."""
    t = positioned_set(source, held, sense)
    want = sense if source == "carrier" else -sense
    for mesh in t.meshes + t.names_of("internal_mesh"):
        d = t.derived(mesh)
        n = np.array(
            [math.cos(math.radians(d["loa_angle"])), math.sin(math.radians(d["loa_angle"]))]
        )
        r = np.array(d["pitch_point"])  # from the central gear's centre, the origin
        torque = r[0] * -n[1] - r[1] * -n[0]
        assert np.sign(torque) == want, (mesh, d["driver_sense"])


def test_sun_driven_set_with_the_ring_held_is_the_builders():
    """Lin & Parker's set, as the planetary builder writes it (the sun driving
    counter-clockwise, the ring held): the drive gives the builder's mesh angles."""
    t = positioned_set("sun", "ring", 1, angles=(10.0, 95.0, 183.0, 290.0))
    for i, psi in enumerate((10.0, 95.0, 183.0, 290.0)):
        for mesh, want in ((f"sun-p{i}", psi + 90 - 21.0), (f"ring-p{i}", psi + 90 + 24.0)):
            diff = t.element(mesh).attrs["angle"] - want
            assert math.cos(math.radians(diff)) == pytest.approx(1.0, abs=1e-13), mesh


# ------------------------------------ re-derivation in SI, whatever the train's units
#: What a mm-N-s number is in SI, per dimension (tonne, t mm^2, N/mm, N mm/rad).
MM = {"length": 1e-3, "mass": 1e3, "inertia": 1e-3, "force/length": 1e3, "torque/angle": 1e-3}


def designed_pair(units: str, drive: bool = False):
    """A positioned, designed pair driven by a motor, built from the same numbers
    written in ``units`` (``"SI"`` or ``"mm-N-s"``): p at the origin, g at the pair's
    zero-backlash distance along x, both on bearings, g turning a brake's inertia."""
    f = {k: 1.0 for k in MM} if units == "SI" else {k: 1 / v for k, v in MM.items()}
    L = f["length"]
    t = gt.GearTrain("pair", units=units)
    a = (20 + 61) * M / 2
    kw = dict(module=M * L, bore=0.02 * L, bearing=(1e9 * f["force/length"],) * 2)
    t.add_gear("p", teeth=20, face_width=0.04 * L, position=(0.0, 0.0), **kw)
    t.add_gear("g", teeth=61, face_width=0.04 * L, position=(a * L, 0.0), **kw)
    t.add_mesh("p", "g", stiffness="iso6336", load=60e3 * f["force/length"])
    t.add_inertia("motor", inertia=0.01 * f["inertia"])
    t.add_inertia("brake", inertia=0.5 * f["inertia"])
    t.add_shaft("motor", "p", stiffness=1e4 * f["torque/angle"])
    t.add_shaft("g", "brake", stiffness=2e5 * f["torque/angle"])
    if drive:
        t.set_drive("motor", -1)
    return t


def _moved(t, with_units: bool):
    """Widen g (50 mm), narrow p (35 mm), and move g round p by 30 degrees at the same
    centre distance: with unit strings, or with bare numbers of the train's units."""
    a = (20 + 61) * M / 2
    gx, gy = a * math.cos(math.radians(30)), a * math.sin(math.radians(30))
    if with_units:
        t.set("g", "face_width", "50 mm")
        t.set("p", "face_width", "3.5 cm")
        t.set("g", "position", (f"{gx * 1e3!r} mm", f"{gy!r} m"))
    else:
        L = 1.0 if t.units == "SI" else 1e3
        t.set("g", "face_width", 0.05 * L)
        t.set("p", "face_width", 0.035 * L)
        t.set("g", "position", (gx * L, gy * L))
    return t


@pytest.mark.parametrize("drive", [False, True])
@pytest.mark.parametrize("units_in", ["SI", "mm-N-s"])
def test_set_re_derives_in_si_in_any_units(drive, units_in):
    """The same designed pair in mm-N-s numbers and in SI has the same frequencies
    (1e-12), built and after set() of face widths and of a position (unit strings in
    one train, bare numbers of its own units in the other): set() stores design data
    in SI and re-derives in SI, the derived fields coming back in the train's units."""
    si, mm = designed_pair("SI", drive), designed_pair("mm-N-s", drive)
    f0 = si.modes().frequencies_hz
    np.testing.assert_allclose(mm.modes().frequencies_hz, f0, rtol=1e-12)
    _moved(si, with_units=units_in == "SI")
    _moved(mm, with_units=units_in == "mm-N-s")
    f1 = si.modes().frequencies_hz
    assert not np.allclose(f1, f0, rtol=1e-6)  # the sets changed the train
    np.testing.assert_allclose(mm.modes().frequencies_hz, f1, rtol=1e-12)
    # stored in SI on both, and the derived fields in each train's own units
    assert mm.design_data("g")["face_width"] == pytest.approx(0.05, rel=1e-15)
    assert mm.design_data("p")["face_width"] == pytest.approx(0.035, rel=1e-15)
    np.testing.assert_allclose(mm.design_data("g")["position"], si.design_data("g")["position"],
                               rtol=1e-15, atol=1e-18)  # fmt: skip
    for n, field, dim in (("g", "mass", "mass"), ("g", "inertia", "inertia"),
                          ("g", "base_radius", "length")):  # fmt: skip
        assert mm.body(n)[field] * MM[dim] == pytest.approx(si.body(n)[field], rel=1e-13)
    k_mm, k_si = mm.element("p-g").attrs["stiffness"], si.element("p-g").attrs["stiffness"]
    assert k_mm * MM["force/length"] == pytest.approx(k_si, rel=1e-13)
    assert mm.element("p-g").attrs["angle"] == pytest.approx(si.element("p-g").attrs["angle"],
                                                             abs=1e-10)  # fmt: skip
    # a fresh build from the final data is the same train
    fresh = gt.loads(gt.dumps(mm))
    np.testing.assert_allclose(fresh.modes().frequencies_hz, f1, rtol=1e-12)


def test_a_drive_with_positions_in_mm():
    """A declared drive on a mm-N-s train with positions in mm takes the same flanks
    and LOA angles as the SI train, follows a set() of a position (a bare mm number)
    and of the drive's sense, and round-trips through a train file."""
    si, mm = designed_pair("SI", drive=True), designed_pair("mm-N-s", drive=True)
    assert mm.design_data("g")["position"] == pytest.approx([0.1215, 0.0], rel=1e-15)
    for t in (si, mm):
        assert t.derived("p-g")["driver_sense"] == -1  # the motor turns p clockwise
    assert mm.element("p-g").attrs["angle"] == pytest.approx(si.element("p-g").attrs["angle"],
                                                             abs=1e-10)  # fmt: skip
    a = (20 + 61) * M / 2
    si.set("g", "position", (0.0, a))
    mm.set("g", "position", (0.0, a * 1e3))
    si.set_drive("motor", 1)
    mm.set_drive("motor", 1)
    for t in (si, mm):
        assert t.derived("p-g")["driver_sense"] == 1
    assert mm.element("p-g").attrs["angle"] == pytest.approx(si.element("p-g").attrs["angle"],
                                                             abs=1e-10)  # fmt: skip
    np.testing.assert_allclose(mm.modes().frequencies_hz, si.modes().frequencies_hz, rtol=1e-12)
    text = gt.dumps(mm)
    assert 'drive = { input = "motor", sense = 1 }' in text
    u = gt.loads(text)
    assert u.units == "mm-N-s" and u.drive == ("motor", 1)
    assert u.design_data("g")["position"] == mm.design_data("g")["position"]
    assert u.element("p-g").attrs == mm.element("p-g").attrs


def test_set_of_a_table_and_of_a_field_with_units_on_a_designed_train():
    """set() of a mesh's table (variation) still sets it (and None removes it); set()
    of a field takes a unit string in the train's units; neither touches what the
    design data derive."""
    t = designed_pair("mm-N-s")
    k = t.element("p-g").attrs["stiffness"]
    t.set("p-g", "variation", {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5})
    assert t.table("p-g", "variation")["contact_ratio"] == 1.6
    t.set("p-g", "variation", None)
    assert t.table("p-g", "variation") is None
    t.set("p-g", "damping", "2 N s/m")
    assert t.element("p-g").attrs["damping"] == pytest.approx(2e-3, rel=1e-15)  # N s/mm
    t.set("g", "bearing.kx", "2e9 N/m")
    assert t.element("g").attrs["kx"] == pytest.approx(2e6, rel=1e-15)
    assert t.element("p-g").attrs["stiffness"] == k
