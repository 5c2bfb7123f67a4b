"""Planetary sets: the builder's geometry, and the mode structure of Lin & Parker (1999).

With N equally spaced identical planets, every mode is rotational (single; the central
members sun, ring and carrier only rotate, every planet moves alike), translational
(degenerate pairs; the central members only translate) or, for N >= 4, a planet mode
(multiplicity N - 3; the central members stay still). ``../shared/spec/wave2.md`` §2.
"""

import math

import numpy as np
import pytest

import geartrain as gt

#: Lin & Parker (1999), Table 1: masses [kg], I/r^2 [kg], radii [m]; stiffness [N/m].
LP = {
    "sun": (0.4, 0.39, 0.0387),
    "ring": (2.35, 3.0, 0.1375),
    "carrier": (5.43, 6.29, 0.0884),
    "planet": (0.66, 0.61, 0.05015),
}


def lin_parker(planets=3, angles=None, **changes):
    """Lin & Parker's example set: bearings 1e8 N/m, pins 1e8, meshes 5e8 at 24.6 deg,
    the ring held by 1e9 N/m on u_r = r_r theta_r (sun and carrier free to turn)."""
    t = gt.GearTrain(f"Lin & Parker, {planets} planets")
    bearing = {"kx": 1e8, "ky": 1e8}
    (ms, js, rs), (mr, jr, rr), (mc, jc, rc), (mp, jp, rp) = LP.values()
    spec = dict(
        planets=planets,
        angles=angles,
        sun=dict(mass=ms, inertia=js * rs**2, base_radius=rs, bearing=bearing),
        ring=dict(
            mass=mr, inertia=jr * rr**2, base_radius=rr, bearing=bearing, torsion=1e9 * rr**2
        ),
        carrier=dict(mass=mc, inertia=jc * rc**2, radius=rc, bearing=bearing),
        planet=dict(mass=mp, inertia=jp * rp**2, base_radius=rp, pin={"kr": 1e8, "kt": 1e8}),
        sun_mesh=dict(stiffness=5e8, pressure_angle=24.6),
        ring_mesh=dict(stiffness=5e8, pressure_angle=24.6),
    )
    for part, fields in changes.items():
        spec[part] = {**spec[part], **fields} if isinstance(fields, dict) else fields
    t.add_planetary("s", **spec)
    return t


@pytest.mark.parametrize("planets", [3, 4, 5])
def test_the_builder_writes_mesh_angles_within_a_turn(planets):
    """LOA angles psi_n -+ alpha + 90 deg are written modulo 360: a planet at 288 deg
    or 270 deg must not carry a 'LOA angle outside +-360' warning (an error here)."""
    t = lin_parker(planets)
    for kind in ("mesh", "internal_mesh"):
        for e in t.elements(kind):
            assert 0.0 <= e.attrs["angle"] < 360.0, e
    # the ring mesh of planet n lies at psi_n + alpha_r + 90 deg, on the circle
    for n, e in enumerate(t.elements("internal_mesh")):
        want = math.radians(360.0 * n / planets + 24.6 + 90.0)
        got = math.radians(e.attrs["angle"])
        assert math.cos(got) == pytest.approx(math.cos(want), abs=1e-12)
        assert math.sin(got) == pytest.approx(math.sin(want), abs=1e-12)
    assert np.isfinite(t.modes().frequencies_hz).all()


# ----------------------------------------------------------------- mode structure
STEEL = 7850.0  # kg/m^3


def random_spec(rng, planets):
    """Plausible random parameters of a set (steel disks and an annulus, meshes of
    2-8e8 N/m, bearings of 0.5-5e8 N/m, pins of 0.5-3e8 N/m) whose planets fit round
    the sun for up to 6 planets (r_p <= 0.9 r_s keeps neighbours apart on the pin
    circle)."""
    u = lambda lo, hi: float(rng.uniform(lo, hi))  # noqa: E731
    rs = u(0.02, 0.05)
    rp = u(0.5, 0.9) * rs
    rc, rr, b = rs + rp, rs + 2 * rp, u(0.015, 0.04)

    def disk(r):
        m = STEEL * math.pi * r**2 * b
        return dict(mass=m, inertia=u(0.45, 0.55) * m * r**2, base_radius=r)

    def bearing():
        k = u(5e7, 5e8)
        return {"kx": k, "ky": k}

    rim = u(0.1, 0.2)
    mr = STEEL * math.pi * ((rr * (1 + rim)) ** 2 - rr**2) * b
    mc = STEEL * math.pi * (1.2 * rc) ** 2 * b
    return dict(
        planets=planets,
        sun=dict(disk(rs), bearing=bearing()),
        ring=dict(
            mass=mr,
            inertia=mr * rr**2 * (1 + (1 + rim) ** 2) / 2,
            base_radius=rr,
            bearing=bearing(),
            torsion=u(0.5, 2.0) * 1e9 * rr**2,
        ),
        carrier=dict(mass=mc, inertia=mc * (1.2 * rc) ** 2 / 2, radius=rc, bearing=bearing()),
        planet=dict(disk(rp), pin={"kr": u(5e7, 3e8), "kt": u(5e7, 3e8)}),
        sun_mesh=dict(stiffness=u(2e8, 8e8), pressure_angle=u(20.0, 25.0)),
        ring_mesh=dict(stiffness=u(2e8, 8e8), pressure_angle=u(20.0, 25.0)),
    )


def random_set(planets, seed, **changes):
    spec = random_spec(np.random.default_rng(seed), planets)
    for part, fields in changes.items():
        spec[part] = {**spec[part], **fields}
    t = gt.GearTrain(f"random set of {planets}")
    t.add_planetary("s", **spec)
    return t, spec


def lengths(t, modes):
    """Mode shapes in lengths: x, y as they are, theta times the body's radius."""
    out = modes.shapes.copy()
    for i, dof in enumerate(modes.dofs):
        body, coord = dof.rsplit(".", 1)
        if coord == "theta":
            attrs = t.body(body)
            out[i] *= attrs["base_radius"] if "base_radius" in attrs else attrs["radius"]
    return out


def rows(modes, bodies, coords):
    """The rows of ``modes`` holding coordinates ``coords`` of ``bodies``."""
    want = {f"{b}.{c}" for b in bodies for c in coords}
    return [i for i, d in enumerate(modes.dofs) if d in want]


def groups(freqs):
    """Equal frequencies (to 1e-9 relative) grouped, ascending."""
    out = []
    for f in sorted(freqs):
        if out and abs(f - out[-1][-1]) <= 1e-9 * max(f, 1.0):
            out[-1].append(f)
        else:
            out.append([f])
    return out


def single_planet_hz(spec):
    """The planet modes' frequencies from the spec's own formulas (wave2 §2): with sun,
    ring and carrier still, each planet oscillates alone in (zeta, eta, u) on its pin
    (k_r on zeta, k_t on eta) and its two meshes, deflections
    (-sin a_s, -cos a_s, 1) and (sin a_r, -cos a_r, -1)."""
    p, pin = spec["planet"], spec["planet"]["pin"]
    a_s = math.radians(spec["sun_mesh"]["pressure_angle"])
    a_r = math.radians(spec["ring_mesh"]["pressure_angle"])
    vs = np.array([-math.sin(a_s), -math.cos(a_s), 1.0])
    vr = np.array([math.sin(a_r), -math.cos(a_r), -1.0])
    K = np.diag([pin["kr"], pin["kt"], 0.0])
    K += spec["sun_mesh"]["stiffness"] * np.outer(vs, vs)
    K += spec["ring_mesh"]["stiffness"] * np.outer(vr, vr)
    M = np.diag([p["mass"], p["mass"], p["inertia"] / p["base_radius"] ** 2])
    lam = np.linalg.eigvals(np.linalg.solve(M, K)).real
    return np.sort(np.sqrt(lam)) / (2 * math.pi)


CENTRAL = ("s.sun", "s.ring", "s.carrier")


@pytest.mark.parametrize("planets", [3, 4, 5, 6])
def test_equally_spaced_identical_planets_have_lin_parkers_families(planets):
    """Counts derived from the model: 3 central members and N planets with x, y, theta
    each, 3 (N + 3) DOFs. Rotational modes: the 3 central rotations and the 3
    coordinates every planet shares, 6 single modes. Translational: the 3 central (x, y)
    pairs and the planets' cos/sin pattern of 3 coordinates, 6 pairs. The rest,
    3 (N + 3) - 6 - 12 = 3 (N - 3), are planet modes: the 3 coordinates of the N - 3
    remaining harmonics round the set, 3 frequencies of multiplicity N - 3 (Lin &
    Parker 1999)."""
    from geartrain.analysis.labels import label_modes

    t, spec = random_set(planets, seed=100 + planets)
    modes = t.modes()
    labels = label_modes(t, modes)
    assert len(modes) == 3 * (planets + 3)
    family = [lb.planetary for lb in labels]
    f = modes.frequencies_hz
    by = {
        k: [f[r] for r in range(len(f)) if family[r] == k]
        for k in ("rotational", "translational", "planet")
    }
    assert len(by["rotational"]) == 6
    assert len(by["translational"]) == 12
    assert len(by["planet"]) == 3 * (planets - 3)
    assert [len(g) for g in groups(by["rotational"])] == [1] * 6
    assert [len(g) for g in groups(by["translational"])] == [2] * 6
    if planets >= 4:
        assert [len(g) for g in groups(by["planet"])] == [planets - 3] * 3
        # central members still: each planet alone on its pin and meshes
        np.testing.assert_allclose(
            [g[0] for g in groups(by["planet"])], single_planet_hz(spec), rtol=1e-9
        )
    # the multiplicity each label states is the one counted
    for lb in labels:
        assert (
            lb.multiplicity
            == {"rotational": 1, "translational": 2, "planet": planets - 3}[lb.planetary]
        )
        assert lb.carrier == "s.carrier"
    assert (
        labels[0].family == "rigid" and labels[0].planetary == "rotational"
    )  # sun and carrier turn freely

    # the shapes, in lengths, against the whole shape's norm
    X = lengths(t, modes)
    norm = np.linalg.norm(X, axis=0)
    central_xy = np.linalg.norm(X[rows(modes, CENTRAL, "xy")], axis=0) / norm
    central_u = np.linalg.norm(X[rows(modes, CENTRAL, ("theta",))], axis=0) / norm
    for r, fam in enumerate(family):
        if fam == "planet":
            assert central_xy[r] < 1e-10 and central_u[r] < 1e-10, r
        elif fam == "rotational":
            assert central_xy[r] < 1e-10 < central_u[r], r
        else:
            assert central_u[r] < 1e-10 < central_xy[r], r


def _families(t):
    from geartrain.analysis.labels import label_modes

    return [lb.planetary for lb in label_modes(t)]


def test_a_star_set_with_its_carrier_held_keeps_the_structure():
    """The carrier's rotation held: 5 rotational modes (2 central rotations and the 3
    planet coordinates), still 6 translational pairs and 3 (N - 3) planet modes."""
    t, _ = random_set(5, seed=7, carrier={"torsion": "rigid"})
    assert "s.carrier.theta" not in t.dofs
    family = _families(t)
    assert (family.count("rotational"), family.count("translational")) == (5, 12)
    assert family.count("planet") == 6


#: A set written component by component, names that say nothing, no sun, the
#: carrier's rotation held and the first planet at 45 degrees: found all the same.
RING_ONLY = """
name = "drum and arm"
[rings.drum]
mass = 2.35
inertia = 0.0567
base_radius = 0.1375
bearing = {{ kx = 1e8, ky = 1e8 }}
[carriers.arm]
mass = 5.43
inertia = 0.0492
radius = 0.0884
bearing = {{ kx = 1e8, ky = 1e8 }}
torsion = "rigid"
{planets}
"""
WHEEL = """
[gears.w{n}]
mass = 0.66
inertia = 0.00153
base_radius = 0.05015
[[internal_meshes]]
ring = "drum"
planet = "w{n}"
stiffness = 5e8
angle = {loa}
[[pins]]
carrier = "arm"
planet = "w{n}"
angle = {psi}
kr = 1e8
kt = 1e8
"""


def ring_only(tmp_path):
    wheels = []
    for n in range(4):
        psi = 45.0 + 90.0 * n
        wheels.append(WHEEL.format(n=n + 1, psi=psi, loa=(psi + 24.6 + 90.0) % 360))
    path = tmp_path / "ring_only.toml"
    path.write_text(RING_ONLY.format(planets="".join(wheels)))
    return gt.load(path)


def test_a_set_written_component_by_component_is_found(tmp_path):
    """Ring (x, y, theta) and carrier (x, y): 1 + 3 = 4 rotational modes, 2 + 3 = 5
    translational pairs and 3 (4 - 3) = 3 planet modes, 17 DOFs. One frequency holds
    modes of two families, and both are counted."""
    from geartrain.model.sets import find_sets

    t = ring_only(tmp_path)
    (s,) = find_sets(t)
    assert (s.carrier, s.ring, s.sun, s.planets) == ("arm", "drum", None, ("w1", "w2", "w3", "w4"))
    assert s.radius == 0.0884 and s.equally_spaced()
    family = _families(t)
    assert len(family) == 17
    assert [family.count(k) for k in ("rotational", "translational", "planet")] == [4, 10, 3]
    # on isotropic pins a planet moving across its one mesh strains its pin alone, at
    # sqrt(k_p / m_p): all planets alike (rotational) or in the 2nd harmonic (planet)
    f = t.modes().frequencies_hz
    alone = [
        family[r] for r in range(17) if abs(f[r] - math.sqrt(1e8 / 0.66) / (2 * math.pi)) < 1e-6
    ]
    assert alone == ["rotational", "planet"]


def test_a_saved_and_reloaded_set_is_the_same_set(tmp_path):
    """gt.save writes a built set as plain components ([[pins]], [[internal_meshes]]):
    read back, every mode has the family it had."""
    t = lin_parker(5)
    gt.save(t, tmp_path / "lp5.toml")
    assert "[[pins]]" in (tmp_path / "lp5.toml").read_text()
    assert _families(gt.load(tmp_path / "lp5.toml")) == _families(t)


def _energy_labels(t, monkeypatch):
    """The labels a train gets when no set is recognised: by energies alone."""
    from geartrain.analysis import labels

    with monkeypatch.context() as m:
        m.setattr(labels, "find_sets", lambda train: [])
        return labels.label_modes(t)


@pytest.mark.parametrize(
    "build, reason",
    [
        (lambda: lin_parker(4, angles=[0, 80, 180, 260]), "not equally spaced"),
        (lambda: _changed(lin_parker(4), ("s.p2", "mass"), 0.7), "not rotational, translational"),
        (lambda: _changed(lin_parker(5), ("s.sun", "bearing.ky"), 1.3e8), "not a multiple of 2"),
    ],
    ids=["unequal-spacing", "one-planet-heavier", "anisotropic-sun-bearing"],
)
def test_a_set_without_the_structure_is_labelled_by_its_energies(build, reason, monkeypatch):
    """Planets not equally spaced (0, 80, 180, 260 deg: two-fold symmetric, so the
    central members of every mode still only rotate, only translate or stay still, but
    the pairs split), one planet 6% heavier, or a sun bearing stiffer in y (the pairs
    split): no family is forced, and every label is the energy label."""
    from geartrain.analysis.families import set_modes
    from geartrain.analysis.labels import label_modes
    from geartrain.model.sets import find_sets

    t = build()
    (s,) = find_sets(t)
    assert reason in set_modes(t, t.modes(), s).broken
    labels = label_modes(t)
    assert all(lb.planetary is None and lb.multiplicity is None for lb in labels)
    assert labels == _energy_labels(t, monkeypatch)


def _changed(t, where, value):
    t.set(*where, value)
    return t


@pytest.mark.parametrize("model", ["model_a", "model_b", "model_c"])
def test_parallel_trains_have_no_set_and_the_labels_they_had(model, monkeypatch):
    from geartrain.analysis.labels import label_modes
    from geartrain.model.sets import find_sets

    t = getattr(gt.models, model)()
    assert find_sets(t) == []
    assert label_modes(t) == _energy_labels(t, monkeypatch)


def test_a_set_driving_a_parallel_stage_keeps_its_translational_and_planet_modes(monkeypatch):
    """A shaft from the sun's rotation to a pinion meshing with a gear: only the
    rotational modes can feel it. The translational pairs and planet modes keep the
    lone set's frequencies; the rest are rotational modes of the set where it holds
    most of the kinetic energy, and energy labels elsewhere."""
    from geartrain.analysis.families import set_modes
    from geartrain.analysis.labels import SET_SHARE, label_modes
    from geartrain.model.sets import find_sets

    alone = lin_parker(4)
    t = lin_parker(4)
    t.add_gear("pinion", mass=0.3, inertia=1.5e-4, base_radius=0.03, bearing=(2e8, 2e8))
    t.add_gear("wheel", mass=1.2, inertia=2.4e-3, base_radius=0.06, bearing=(2e8, 2e8))
    t.add_mesh("pinion", "wheel", stiffness=3e8, angle=20.0)
    t.add_shaft("s.sun", "pinion", stiffness=2e4)
    modes, labels = t.modes(), label_modes(t)
    lone = alone.modes()
    lone_family = [lb.planetary for lb in label_modes(alone, lone)]
    for fam in ("translational", "planet"):
        got = [f for f, lb in zip(modes.frequencies_hz, labels) if lb.planetary == fam]
        want = [f for f, k in zip(lone.frequencies_hz, lone_family) if k == fam]
        np.testing.assert_allclose(got, want, rtol=1e-9)
    (sm,) = [set_modes(t, modes, s) for s in find_sets(t)]
    energy = _energy_labels(t, monkeypatch)
    for r, lb in enumerate(labels):
        named = sm.family[r] is not None and sm.share[r] >= SET_SHARE
        assert lb == energy[r] if not named else lb.planetary == sm.family[r]
        if sm.family[r] is None:  # the stage's own modes: the set takes no part
            assert sm.share[r] < 1e-6 or modes.rigid[r]
    assert any(lb.planetary is None and lb.family != "rigid" for lb in labels)


# ----------------------------------------------------------------- drawings
def test_a_set_is_drawn_round_its_centre(tmp_path):
    """Sun, ring and carrier at one point; planet n at r_c (cos psi_n, sin psi_n) from
    it, psi_n from its pin (the hand-written set's first planet sits at 45 deg)."""
    from geartrain.views.drawing import layout

    for t, centre, planets in [
        (lin_parker(5), ("s.sun", "s.ring", "s.carrier"), [f"s.p{n}" for n in range(1, 6)]),
        (ring_only(tmp_path), ("drum", "arm"), ["w1", "w2", "w3", "w4"]),
    ]:
        pos = layout(t)
        x0, y0 = pos[centre[0]]
        for b in centre:
            assert pos[b] == pytest.approx((x0, y0), abs=1e-15)
        carrier = centre[-1]
        r_c = t.body(carrier)["radius"]
        for p in planets:
            (pin,) = [e for e in t.elements("pin") if e.ends[1] == p]
            psi = math.radians(pin.attrs["angle"])
            want = (x0 + r_c * math.cos(psi), y0 + r_c * math.sin(psi))
            assert pos[p] == pytest.approx(want, abs=1e-12)


@pytest.mark.parametrize("model", ["model_a", "model_b", "model_c"])
def test_parallel_trains_are_drawn_as_before(model):
    """Each mesh's second gear at the sum of the base radii from its first, along the
    LOA; each shaft's bodies one row (2.6 largest radii) apart, one above the other."""
    from geartrain.views.drawing import layout, radii

    t = getattr(gt.models, model)()
    pos, r = layout(t), radii(t)
    big = max(r.values())
    for e in t.elements("mesh"):
        (xa, ya), (xb, yb) = (pos[b] for b in e.ends)
        psi = math.radians(e.attrs["angle"])
        dist = r[e.ends[0]] + r[e.ends[1]]
        assert (xb - xa, yb - ya) == pytest.approx((dist * math.cos(psi), dist * math.sin(psi)))
    for e in t.elements("shaft"):
        (xa, ya), (xb, yb) = (pos[b] for b in e.ends)
        assert xa == xb and abs(ya - yb) == pytest.approx(2.6 * big)


def test_a_planet_mode_drawing_leaves_the_central_members_at_rest():
    """In a planet mode the displaced (coloured) sun, ring and carrier lie on their
    rest (grey) circles, and the planets do not."""
    import matplotlib

    matplotlib.use("Agg")
    from geartrain.analysis.labels import label_modes
    from geartrain.views.drawing import plot_mode

    t = lin_parker(4)
    modes = t.modes()
    r = [lb.planetary for lb in label_modes(t, modes)].index("planet")
    ax = plot_mode(t, modes, r)
    circles = ax.patches  # per body, in train order: at rest, then displaced
    moved = {b: np.subtract(circles[2 * i + 1].center, circles[2 * i].center)
             for i, b in enumerate(t.bodies)}  # fmt: skip
    big = max(c.radius for c in circles)
    for b in CENTRAL:
        assert np.abs(moved[b]).max() < 1e-9 * big, b
    assert max(np.abs(moved[f"s.p{n}"]).max() for n in range(1, 5)) > 0.1 * big


# ----------------------------------------------------------------- command line
def test_geartrain_modes_shows_the_families(tmp_path, capsys):
    import json

    from geartrain.cli import main

    path = tmp_path / "lp5.toml"
    gt.save(lin_parker(5), path)
    assert main(["modes", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    before = {"train", "dofs", "frequencies_hz", "rigid_body", "dominant_dofs", "labels"}
    assert before | {"planetary", "planetary_sets", "units"} == set(out)
    fam = [p and p["family"] for p in out["planetary"]]
    assert (fam.count("rotational"), fam.count("translational"), fam.count("planet")) == (6, 12, 6)
    assert {p["multiplicity"] for p in out["planetary"] if p and p["family"] == "planet"} == {2}
    (s,) = out["planetary_sets"]
    assert (s["carrier"], s["sun"], s["ring"]) == ("s.carrier", "s.sun", "s.ring")
    assert s["families"] and s["broken"] is None
    assert s["angles_deg"] == pytest.approx([0, 72, 144, 216, 288])
    assert out["labels"][6] == "planet mode x2, planetary set on s.carrier"

    assert main(["modes", str(path)]) == 0
    table = capsys.readouterr().out
    assert "set on s.carrier: 5 planets, sun s.sun, ring s.ring; modes labelled by family" in table
    assert table.count("translational pair, planetary set on s.carrier") == 12

    gt.save(lin_parker(4, angles=[0, 80, 180, 260]), tmp_path / "uneven.toml")
    assert main(["modes", str(tmp_path / "uneven.toml"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["planetary"] == [None] * 21
    assert "not equally spaced" in out["planetary_sets"][0]["broken"]


def test_geartrain_modes_of_a_parallel_train_adds_only_empty_fields(capsys):
    import json

    from geartrain.cli import main

    assert main(["modes", "model-c", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["planetary"] == [None] * 14 and out["planetary_sets"] == []
    assert main(["modes", "model-c"]) == 0
    assert "planetary" not in capsys.readouterr().out
