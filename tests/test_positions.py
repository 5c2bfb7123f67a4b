"""Layouts from centre positions (issue 13, item 4): gears carry ``position = [x, y]``
and a mesh between two positioned gears derives its LOA angle from the centres by
``../shared/spec/wave2.md`` §3's rule (:func:`geartrain.geometry.line_of_action`)."""

from __future__ import annotations

import math
import re
import warnings
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
from geartrain.components import kind as kind_of
from geartrain.errors import GearTrainWarning, ParameterError
from geartrain.numeric.assembly import assemble

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def pair(a=0.1, theta=0.0, sense=None, angle=None, r1=0.03, r2=0.06, origin=(0.0, 0.0)):
    """A pinion at ``origin`` driving a wheel ``a`` away along direction ``theta``."""
    t = gt.GearTrain("pair")
    c, s = math.cos(math.radians(theta)), math.sin(math.radians(theta))
    o2 = (origin[0] + a * c, origin[1] + a * s)
    t.add_gear("p", mass=1.0, inertia=4e-4, base_radius=r1, position=origin, bearing=(1e8, 2e8))
    t.add_gear("g", mass=3.0, inertia=5e-3, base_radius=r2, position=o2, bearing=(3e8, 1e8))
    t.add_mesh("p", "g", stiffness=2e8, driver_sense=sense, angle=angle)
    return t


def angle_of(t, mesh="p-g"):
    return t.element(mesh).attrs["angle"]


def same_angle(a, b, tol=1e-9):
    return abs((a - b + 180.0) % 360.0 - 180.0) <= tol


# ---------------------------------------------------------------- a pair
def test_pair_along_x_is_90_minus_alpha_wt():
    # hand computation: driver at O, CCW; pitch-line velocity t = +y at P on +x; the
    # push n = cos(alpha) t + sin(alpha) e leans towards the driven gear: 90 - alpha
    t = pair()
    alpha = math.degrees(math.acos((0.03 + 0.06) / 0.1))
    assert math.isclose(angle_of(t), 90.0 - alpha, abs_tol=1e-12)
    loa = gt.geometry.line_of_action((0, 0), (0.1, 0), 0.03, 0.06)
    assert math.isclose(angle_of(t), float(loa.mesh_angle), abs_tol=1e-12)
    d = t.derived("p-g")
    assert math.isclose(d["alpha_wt_positions"], alpha, abs_tol=1e-12)
    assert d["position_distance"] == pytest.approx(0.1, rel=1e-15)
    assert d["driver_sense"] == 1


@pytest.mark.parametrize("theta", [0.0, 37.0, 90.0, 163.0, 250.0, 331.0])
@pytest.mark.parametrize("sense", [1, -1])
def test_pair_any_direction(theta, sense):
    t = pair(a=0.12, theta=theta, sense=sense, origin=(0.4, -0.2))
    alpha = math.degrees(math.acos(0.09 / 0.12))
    assert same_angle(angle_of(t), theta + 90.0 - sense * alpha)
    loa = gt.geometry.line_of_action(
        (0.4, -0.2), t.design_data("g")["position"], 0.03, 0.06, sense=sense
    )
    assert same_angle(angle_of(t), float(loa.mesh_angle), 1e-12)


def test_reversing_driver_sense_takes_the_other_flank():
    # the other tangent of the base circles: the mirror image about the line of centres
    for theta in (0.0, 55.0, 200.0):
        up, down = pair(theta=theta, sense=1), pair(theta=theta, sense=-1)
        assert same_angle(angle_of(up) + angle_of(down), 2 * theta + 180.0)
        assert not same_angle(angle_of(up), angle_of(down), 1.0)
        # the same K only if the flank does not matter: it does
        assert np.abs(assemble(up).K - assemble(down).K).max() > 1e-3 * 2e8


def test_positioned_pair_equals_typed_angle():
    typed = gt.GearTrain("typed")
    typed.add_gear("p", mass=1.0, inertia=4e-4, base_radius=0.03, bearing=(1e8, 2e8))
    typed.add_gear("g", mass=3.0, inertia=5e-3, base_radius=0.06, bearing=(3e8, 1e8))
    alpha = math.degrees(math.acos(0.09 / 0.1))
    typed.add_mesh("p", "g", stiffness=2e8, angle=90.0 - alpha)
    a, b = assemble(typed), assemble(pair())
    assert a.dofs == b.dofs
    np.testing.assert_allclose(b.K, a.K, rtol=0, atol=1e-12 * np.abs(a.K).max())
    np.testing.assert_array_equal(b.M, a.M)


def test_explicit_angle_agreeing_is_kept_disagreeing_is_an_error():
    alpha = math.degrees(math.acos(0.09 / 0.1))
    t = pair(angle=90.0 - alpha + 360.0)  # the same line, modulo 360
    assert t.element("p-g").attrs["angle"] == 90.0 - alpha + 360.0
    assert "angle" not in t.derived("p-g")
    with pytest.raises(ParameterError, match=r"mesh 'p-g'.*angle = 70.*disagrees"):
        pair(angle=70.0)


def test_unpositioned_trains_are_unchanged():
    t = gt.GearTrain("plain")
    t.add_gear("p", mass=1.0, inertia=4e-4, base_radius=0.03)
    t.add_gear("g", mass=3.0, inertia=5e-3, base_radius=0.06, position=(0.1, 0.0))
    t.add_mesh("p", "g", stiffness=2e8)  # one end positioned: nothing derived
    assert t.element("p-g").attrs["angle"] == 0.0
    assert t.derived("p-g") == {}


# ---------------------------------------------------------------- planetary sets
def rebuild_positioned(src: gt.GearTrain, positions: dict) -> gt.GearTrain:
    """``src`` rebuilt body by body and element by element, with ``positions`` on its
    gears and rings and no LOA angle on meshes between positioned gears."""
    t = gt.GearTrain(src.name)
    for n in src.bodies:
        d = src.body(n)
        k = kind_of(d["kind"])
        fields = {f: d[f] for f in k.field_names}
        if n in positions:
            fields["position"] = positions[n]
        t.add_body(d["kind"], n, fixed=d.get("fixed", ()), **fields)
    for e in src.elements():
        k = kind_of(e.kind)
        fields = {f: e.attrs[f] for f in k.field_names}
        if k.line_of_action and all(x in positions for x in e.ends):
            del fields["angle"]
        t.add_element(e.kind, *e.ends, name=e.name, **fields)
    return t


def planetary(angles, alpha_s=21.0, alpha_r=24.0, r_c=0.08, r_p=0.025):
    r_s = r_c * math.cos(math.radians(alpha_s)) - r_p
    r_r = r_c * math.cos(math.radians(alpha_r)) + r_p
    t = gt.GearTrain("planetary")

    def central(m, r, key="base_radius"):
        j = 0.6 * m * r * r
        return {"mass": m, "inertia": j, key: r, "bearing": (2e8, 3e8), "torsion": 1e6}

    built = t.add_planetary(
        "s",
        planets=None,
        angles=list(angles),
        sun=central(1.0, r_s),
        ring=central(5.0, r_r),
        carrier=central(3.0, r_c, "radius"),
        planet={"mass": 0.5, "inertia": 1e-4, "base_radius": r_p, "pin": {"kr": 2e8, "kt": 3e8}},
        sun_mesh={"stiffness": 4e8, "pressure_angle": alpha_s},
        ring_mesh={"stiffness": 5e8, "pressure_angle": alpha_r},
    )
    positions = {built.sun: (0.0, 0.0), built.ring: (0.0, 0.0)}
    for p, psi in zip(built.planets, built.angles):
        positions[p] = (r_c * math.cos(math.radians(psi)), r_c * math.sin(math.radians(psi)))
    return t, built, positions


@pytest.mark.parametrize(
    "angles", [[0.0, 120.0, 240.0], [10.0, 95.0, 183.0, 290.0], [0.0, 72.0, 144.0, 216.0, 288.0]]
)
def test_positions_reproduce_the_planetary_builder(angles):
    t, built, positions = planetary(angles)
    u = rebuild_positioned(t, positions)
    for sm, rm, psi in zip(built.sun_meshes, built.ring_meshes, built.angles):
        assert same_angle(u.element(sm).attrs["angle"], psi - 21.0 + 90.0)
        assert same_angle(u.element(rm).attrs["angle"], psi + 24.0 + 90.0)
        assert "angle" in u.derived(sm) and "angle" in u.derived(rm)
    a, b = assemble(t), assemble(u)
    assert a.dofs == b.dofs
    np.testing.assert_array_equal(b.M, a.M)
    np.testing.assert_allclose(b.K, a.K, rtol=0, atol=1e-12 * np.abs(a.K).max())


def test_planet_angles_all_round_both_senses():
    r_c, r_p, alpha_s, alpha_r = 0.08, 0.025, 21.0, 24.0
    r_s = r_c * math.cos(math.radians(alpha_s)) - r_p
    r_r = r_c * math.cos(math.radians(alpha_r)) + r_p
    for psi in np.linspace(0.0, 360.0, 25):
        c = (r_c * math.cos(math.radians(psi)), r_c * math.sin(math.radians(psi)))
        for sense in (1, -1):
            t = gt.GearTrain("one")
            t.add_gear("sun", mass=1, inertia=1e-3, base_radius=r_s, position=(0, 0))
            t.add_ring("ring", mass=5, inertia=5e-2, base_radius=r_r, position=(0, 0))
            t.add_gear("p", mass=0.5, inertia=1e-4, base_radius=r_p, position=c)
            t.add_mesh("sun", "p", stiffness=1e8, driver_sense=sense)
            t.add_internal_mesh("ring", "p", stiffness=1e8, driver_sense=sense)
            assert same_angle(t.element("sun-p").attrs["angle"], psi + 90.0 - sense * alpha_s)
            assert same_angle(t.element("ring-p").attrs["angle"], psi + 90.0 + sense * alpha_r)


# ---------------------------------------------------------------- two stages, files
def test_two_stage_example_modes_equal_typed_angles():
    positioned = gt.load(EXAMPLES / "two_stage_design.toml")
    text = (EXAMPLES / "two_stage_design.toml").read_text()
    text = re.sub(r"(?m)^position = .*\n", "", text)  # the file as it was: typed angles
    typed = gt.loads(
        text.replace("driver_sense = -1\n", "angle = 20.0\n").replace(
            "driver_sense = 1\n", "angle = -20.0\n"
        )
    )
    assert "position" not in gt.dumps(typed)
    for m in ("p1-g1", "p2-g2"):
        assert "angle" in positioned.derived(m) and "angle" not in typed.derived(m)
        assert same_angle(positioned.element(m).attrs["angle"], typed.element(m).attrs["angle"])
    # the stiffness at the positions' centre distance equals the zero-backlash one
    for m in ("p1-g1", "p2-g2"):
        assert positioned.element(m).attrs["stiffness"] == pytest.approx(
            typed.element(m).attrs["stiffness"], rel=1e-12
        )
    f1, f2 = positioned.modes().frequencies_hz, typed.modes().frequencies_hz
    np.testing.assert_allclose(f1, f2, rtol=1e-10, atol=1e-8)


def test_round_trip():
    t = pair(theta=33.0, sense=-1)
    text = gt.dumps(t)
    assert "position = [0.0, 0.0]" in text and "driver_sense = -1" in text
    assert "angle" not in text.split("[[meshes]]")[1]
    u = gt.loads(text)
    assert gt.dumps(u) == text
    assert u.element("p-g").attrs["angle"] == t.element("p-g").attrs["angle"]
    assert u.design_data("g")["position"] == t.design_data("g")["position"]
    np.testing.assert_array_equal(assemble(u).K, assemble(t).K)


def test_round_trip_of_a_file_with_positions():
    text = (EXAMPLES / "two_stage_design.toml").read_text()
    t = gt.loads(text)
    u = gt.loads(gt.dumps(t))
    assert gt.dumps(u) == gt.dumps(t)
    assert t.design_data("p1")["position"] == [0.0, 0.132]


# ---------------------------------------------------------------- design data checks
def designed(z1=21, z2=67, m=3e-3, a=None, theta=-90.0):
    a = m * (z1 + z2) / 2 if a is None else a
    t = gt.GearTrain("designed")
    t.add_gear("p", teeth=z1, module=m, face_width=0.03, position=(0.0, 0.0))
    o = (a * math.cos(math.radians(theta)), a * math.sin(math.radians(theta)))
    t.add_gear("g", teeth=z2, module=m, face_width=0.03, position=o)
    t.add_mesh("p", "g", stiffness="iso6336")
    return t


def test_reference_centre_distance_gives_the_reference_pressure_angle():
    with warnings.catch_warnings():
        warnings.simplefilter("error", GearTrainWarning)
        t = designed()
    d = t.derived("p-g")
    assert d["alpha_wt_positions"] == pytest.approx(20.0, abs=1e-9)
    assert d["alpha_wt"] == pytest.approx(20.0, abs=1e-9)
    assert same_angle(t.element("p-g").attrs["angle"], -90.0 + 90.0 - 20.0)
    # within 0.1 module: no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error", GearTrainWarning)
        designed(a=0.132 + 0.09 * 3e-3)


@pytest.mark.parametrize("off, how", [(-0.2, "overlap"), (0.3, "leave a gap")])
def test_pitch_circles_far_off_warn(off, how):
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        designed(a=0.132 + off * 3e-3)
    ours = [str(w.message) for w in got if str(w.message).startswith("mesh 'p-g'")]
    assert len(ours) == 1 and re.search(rf"'p' and 'g'.*{how}", ours[0]), ours
    assert all(issubclass(w.category, GearTrainWarning) for w in got)


def test_centre_distance_the_base_circles_cannot_span():
    with pytest.raises(ParameterError, match=r"mesh 'p-g'.*'p'.*'g'.*cannot mesh"):
        pair(a=0.089)
    with pytest.raises(ParameterError, match=r"mesh 'p-g'.*'p'.*'g'.*cannot mesh"):
        pair(a=0.09)


def test_internal_pair_cannot_span():
    t = gt.GearTrain("int")
    t.add_ring("r", mass=5, inertia=5e-2, base_radius=0.1, position=(0, 0))
    t.add_gear("p", mass=0.5, inertia=1e-4, base_radius=0.03, position=(0.06, 0.0))
    with pytest.raises(ParameterError, match=r"internal_mesh 'r-p'.*'r'.*'p'.*cannot mesh"):
        t.add_internal_mesh("r", "p", stiffness=1e8)


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"position": (0.0,)}, r"gear 'q': position must be \[x, y\]"),
        ({"position": "0, 0"}, r"gear 'q': position must be \[x, y\]"),
        ({"position": (0.0, float("nan"))}, r"gear 'q'.*position\[1\]"),
    ],
)
def test_bad_positions(kw, match):
    t = gt.GearTrain("bad")
    with pytest.raises(ParameterError, match=match):
        t.add_gear("q", mass=1, inertia=1e-3, base_radius=0.03, **kw)


@pytest.mark.parametrize("sense", [0, 2, True, "+1", 1.5])
def test_bad_driver_sense(sense):
    with pytest.raises(ParameterError, match=r"mesh 'p-g'.*driver_sense must be \+1 or -1"):
        pair(sense=sense)


def test_driver_sense_without_positions_is_an_error():
    t = gt.GearTrain("plain")
    t.add_gear("p", mass=1.0, inertia=4e-4, base_radius=0.03)
    t.add_gear("g", mass=3.0, inertia=5e-3, base_radius=0.06)
    with pytest.raises(ParameterError, match=r"mesh 'p-g'.*driver_sense is read only"):
        t.add_mesh("p", "g", stiffness=2e8, driver_sense=-1)


def test_center_distance_disagreeing_with_positions():
    t = designed()
    t2 = gt.GearTrain("x")
    for n in ("p", "g"):
        d = t.design_data(n)
        t2.add_gear(n, teeth=t.body(n)["teeth"], **d)
    with pytest.raises(ParameterError, match=r"mesh 'p-g'.*center_distance = 0.14.*disagrees"):
        t2.add_mesh("p", "g", stiffness="iso6336", center_distance=0.14)


def test_position_only_gear_needs_its_fields():
    with pytest.raises(gt.errors.GearTrainError, match=r"gear 'q'.*missing required field"):
        gt.loads("[gears.q]\nposition = [0.0, 0.0]\n")


# ---------------------------------------------------------------- the drawing
#: sha256 of ``_fingerprint`` of ``plot_topology`` of every example train (positions
#: stripped, typed angles) as drawn before positions existed (main at 7003cd3): a
#: train without positions is drawn exactly as before.
DRAWN_BEFORE = {
    "marine_double_reduction.toml": (
        "53ebca48d8929ec899b27a6a8650a8b6935d652ecdc28a858e40e23c51caec09"
    ),
    "model_a.toml": "5ade9d848ce56505efbcb1e9fdc5ff3eeefea383f18d5e84871e9edf038efb66",
    "model_b.toml": "bf74f2b7c9b443e649398241a4321b1ce4382c502a455177348597062d22f97a",
    "model_c.toml": "44a06448a907e7f86a9a948bea3d405c6a71d77fca4b9d500ba825422a4d4db0",
    "model_c_teeth.toml": "44a06448a907e7f86a9a948bea3d405c6a71d77fca4b9d500ba825422a4d4db0",
    "planetary_3.toml": "76988a7e5d2e06db65fb503f612dd1c82f02e2f6e7f2691ca2bd78fda21dc99d",
    "planetary_5.toml": "e3e5db03212b2550361103296f92eaace80055d9aefde666290c8ab4372d15b0",
    "star.toml": "19b5151c472254143f234b60987ea487025c9f660da8a01a93f373328d3615bc",
    "two_stage_design.toml": "0e7b627b528efa5c4790b86f0c119ed3270ecd5e8185d840beaa018ecd5bfed7",
    "wind_turbine.toml": "1a4448a12709fd5dadec2ae6338e60b74a5cc945d94b37f307032fa4b30574dd",
}


def _unpositioned(path: Path) -> gt.GearTrain:
    text = re.sub(r"(?m)^position = .*\n", "", path.read_text())
    text = text.replace("driver_sense = -1\n", "angle = 20.0\n")
    return gt.loads(text.replace("driver_sense = 1\n", "angle = -20.0\n"))


def _fingerprint(ax) -> str:
    import hashlib
    import json

    def r(xs):
        return [round(float(x), 9) for x in xs]

    out = []
    for ln in ax.lines:
        out.append(
            ["L", r(ln.get_xdata()), r(ln.get_ydata()), ln.get_linestyle(), str(ln.get_color())]
        )
    for p in ax.patches:
        m = p.get_patch_transform().get_matrix().ravel()
        out.append(["P", type(p).__name__, r(p.get_path().vertices.ravel()[:8]), r(m)])
    for t in ax.texts:
        out.append(["T", t.get_text(), r(t.xy)])
    return hashlib.sha256(json.dumps(out).encode()).hexdigest()


@pytest.mark.parametrize("name", sorted(DRAWN_BEFORE))
def test_unpositioned_drawings_are_unchanged(name):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from geartrain.views.drawing import plot_topology

    ax = plot_topology(_unpositioned(EXAMPLES / name))
    try:
        assert _fingerprint(ax) == DRAWN_BEFORE[name]
    finally:
        plt.close(ax.figure)


def test_positioned_drawing_places_gears_and_draws_lines_of_action():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from geartrain.views.drawing import layout, plot_topology

    t = gt.load(EXAMPLES / "two_stage_design.toml")
    pos = layout(t)
    for n in ("p1", "g1", "p2", "g2"):
        assert pos[n] == tuple(t.design_data(n)["position"])
    ax = plot_topology(t)
    try:
        # a pitch circle (dashed) for each gear with design data, of the reference radius
        dashed = [p for p in ax.patches if p.get_linestyle() == "--"]
        radii = sorted(p.get_radius() for p in dashed)
        want = sorted(t.derived(n)["reference_diameter"] / 2 for n in ("p1", "g1", "p2", "g2"))
        np.testing.assert_allclose(radii, want, rtol=1e-12)
        # each mesh: a segment tangent to both base circles, along the derived LOA
        for m, (a, b) in (("p1-g1", ("p1", "g1")), ("p2-g2", ("p2", "g2"))):
            psi = math.radians(t.derived(m)["loa_angle"])
            n = np.array([math.cos(psi), math.sin(psi)])
            hits = []
            for ln in ax.lines:
                xy = np.column_stack([ln.get_xdata(), ln.get_ydata()]).astype(float)
                if len(xy) != 2 or ln.get_color() != "tab:blue":
                    continue
                d = xy[1] - xy[0]
                if np.linalg.norm(d) > 0 and abs(abs(d @ n) - np.linalg.norm(d)) < 1e-12:
                    hits.append(xy)
            assert len(hits) == 1, m
            for end, g in zip(hits[0], (a, b)):
                o = np.array(pos[g])
                assert np.linalg.norm(end - o) == pytest.approx(t.body(g)["base_radius"], rel=1e-9)
                assert abs((end - o) @ n) < 1e-12  # a radius perpendicular to the LOA
    finally:
        plt.close(ax.figure)


def test_positioned_planetary_drawing_keeps_the_set_round_its_centre():
    from geartrain.views.drawing import layout

    t, built, positions = planetary([10.0, 95.0, 183.0, 290.0])
    pos = layout(rebuild_positioned(t, positions))
    for n, at in positions.items():
        assert pos[n] == at
    assert pos[built.carrier] == pytest.approx((0.0, 0.0), abs=1e-15)
