"""A mode shape's internal forces along a beam shaft (``Modes.beam_forces``,
``docs/three_d.md``, *Beam outputs*, *Of a mode shape*).

Independent sources: the Euler-Bernoulli closed form of a free-free uniform beam's
first bending mode (``beta L = 4.730040744862704``, its ``EI w''`` and ``-EI w'''``);
the free end's vanishing moment and shear (the boundary conditions); Newton's law on
each element as a rigid body (the face forces' resultant and moment about end ``a``
equal those of the element's inertia ``-omega^2 M_e u_e``), with ``M_e`` of the
stand-alone element of ``geartrain.numeric.beam`` (a second derivation); the channels'
output rows that ``gt.frf`` reports (the far face's elastic part)."""

import json
import pickle

import numpy as np
import pytest

import geartrain as gt
from geartrain.cli import main
from geartrain.components.beam import section_properties
from geartrain.errors import DimensionError, ParameterError
from geartrain.numeric import beam
from geartrain.numeric.assembly import prepare
from geartrain.numeric.channels import build_channels

E, G, RHO = 2.0e11, 8.0e10, 7800.0
MAT = {"youngs_modulus": E, "shear_modulus": G, "density": RHO}
BETA_L = 4.730040744862704  # free-free beam, first root of cos(bL) cosh(bL) = 1
PARTS = ("shear_x", "shear_y", "axial", "moment_x", "moment_y", "torque")
COORDS = beam.NODE_COORDS  # x, y, z, theta_x, theta_y, theta: the parts' rows

pytestmark = pytest.mark.filterwarnings("ignore:.*have no bearing")


def _beam(length, diameters, supports=None, torsion=False):
    """A beam of equal sections of ``diameters`` on ``{node: 5 x 5 diagonal}`` bearings."""
    t = gt.GearTrain("beam under test", dimension="3d")
    n = len(diameters)
    t.add_beam("s", material=MAT, sections=[
        {"length": length / n, "outer_diameter": d} for d in diameters])  # fmt: skip
    for node, diag in (supports or {}).items():
        t.add_bearing(node, matrix=np.diag(diag).tolist(), name=f"b{node[-1]}")
    if torsion:
        t.add_element("torsion", "s.n0", stiffness=1e5)
    return t


def _closed_form(length):
    """``W, W'', W'''`` of the free-free first bending mode (unit amplitude scale)."""
    b = BETA_L / length
    sig = (np.cosh(BETA_L) - np.cos(BETA_L)) / (np.sinh(BETA_L) - np.sin(BETA_L))

    def w(z):
        return np.cosh(b * z) + np.cos(b * z) - sig * (np.sinh(b * z) + np.sin(b * z))

    def w2(z):
        return b**2 * (np.cosh(b * z) - np.cos(b * z) - sig * (np.sinh(b * z) - np.sin(b * z)))

    def w3(z):
        return b**3 * (np.sinh(b * z) + np.sin(b * z) - sig * (np.cosh(b * z) - np.cos(b * z)))

    return w, w2, w3


def _nodal(m, n, coord, r):
    return np.array([m.shapes[m.dofs.index(f"s.n{i}.{coord}"), r] for i in range(n + 1)])


def test_free_free_first_bending_moment_and_shear_equal_the_closed_form():
    """A slender (L/D = 1000) free-free beam in 10 elements: the moment and shear at both
    faces of every element against ``EI w''`` and ``-EI w'''`` of the Euler-Bernoulli
    mode, in both planes (the pair of first bending modes, x-z and y-z).

    Tolerance 1e-5 of the largest: the face forces converge as h^4 (8.8e-5 with 4
    elements, 2.3e-6 with 8 to 32: there the floor is the Timoshenko model's shear and
    rotary inertia, of order (D/L)^2 = 1e-6, which the closed form leaves out)."""
    length, d, n = 1.0, 0.001, 10
    t = _beam(length, [d] * n)
    m = t.modes()
    _, second, _ = section_properties(d)
    EI = E * second
    w, w2, w3 = _closed_form(length)
    z = np.linspace(0, length, n + 1)
    k = m.n_rigid
    assert k == 6  # free-free in 3-D: three translations, three rotations
    assert m.frequencies_hz[k] == pytest.approx(m.frequencies_hz[k + 1], rel=1e-9)
    planes = set()
    for r in (k, k + 1):
        f = m.beam_forces(r)
        # the shape's amplitude in each plane, from its nodal displacements
        ax = _nodal(m, n, "x", r) @ w(z) / (w(z) @ w(z))
        ay = _nodal(m, n, "y", r) @ w(z) / (w(z) @ w(z))
        planes.add("x" if abs(ax) > abs(ay) else "y")
        m_scale = EI * np.hypot(ax, ay) * np.abs(w2(z)).max()
        v_scale = EI * np.hypot(ax, ay) * np.abs(w3(z)).max()
        assert len(f["elements"]) == n
        for e in f["elements"].values():
            for j, face in enumerate("ab"):
                zz = e["z"][j]
                got = e[face]
                # M_y = +EI x'', M_x = -EI y'' (M = r x F); V = -dM/dz (x), +dM_x/dz (y)
                assert got["moment_y"] == pytest.approx(EI * ax * w2(zz), abs=1e-5 * m_scale)
                assert got["moment_x"] == pytest.approx(-EI * ay * w2(zz), abs=1e-5 * m_scale)
                assert got["shear_x"] == pytest.approx(-EI * ax * w3(zz), abs=1e-5 * v_scale)
                assert got["shear_y"] == pytest.approx(-EI * ay * w3(zz), abs=1e-5 * v_scale)
        # the peak: at the middle of the beam, where w'' is largest
        assert f["peak"]["z"] == pytest.approx(length / 2, abs=1e-12)
        assert f["peak"]["moment"] == pytest.approx(m_scale, rel=1e-5)
    assert planes == {"x", "y"}


def test_a_modes_moment_and_shear_at_a_free_end_are_zero():
    """Free ends carry nothing: every part at both ends 0 to rounding (1e-9 of the
    largest force, or moment and torque, of the mode) in the first eight flexible modes
    of a stubby, stepped free-free beam (bending pairs, torsion, axial); without the
    elements' consistent inertia (``inertia=False``, ``K_e u_e`` alone) a bending mode's
    end moment is not 0 (the interpolation's error, above 1e-3 of its largest with 8
    elements)."""
    n = 8
    t = _beam(0.6, [0.08, 0.08, 0.06, 0.05, 0.05, 0.06, 0.07, 0.08])
    m = t.modes()
    forces, moments = ("shear_x", "shear_y", "axial"), ("moment_x", "moment_y", "torque")
    bending = 0
    for r in range(m.n_rigid, m.n_rigid + 8):
        e = m.beam_forces(r)["elements"]
        ends = (e["s.e0"]["a"], e[f"s.e{n - 1}"]["b"])
        for group in (forces, moments):
            top = max(abs(x[face][p]) for x in e.values() for face in "ab" for p in group)
            # (a torsion mode has no force, a bending mode no torque: 0 == 0 there)
            assert max(abs(x[p]) for x in ends for p in group) <= 1e-9 * top
        elastic = m.beam_forces(r, inertia=False)
        if elastic["peak"]["moment"] > 0:  # a bending mode
            bending += 1
            ends = (elastic["elements"]["s.e0"]["a"], elastic["elements"][f"s.e{n - 1}"]["b"])
            mom = max(abs(x[p]) for x in ends for p in ("moment_x", "moment_y"))
            assert mom > 1e-3 * elastic["peak"]["moment"]
    assert bending == 6


def _element_vectors(m, r, k):
    return np.array([m.shapes[m.dofs.index(f"s.n{k + i}.{c}"), r] for i in (0, 1) for c in COORDS])


def test_each_element_balances_its_inertia_and_adjoining_faces_agree():
    """Every element of a stepped beam on two bearings (with a torsion spring), in its
    first 16 modes: the face forces (on the element: ``+F_b`` at b, ``-F_a`` at a)
    have the resultant and the moment about end a of the element's inertia ``-omega^2
    M_e u_e`` (``M_e`` of the stand-alone element), to 1e-9; at a node between two
    elements with no bearing the two faces carry the same forces."""
    diam = [0.05, 0.05, 0.07, 0.04, 0.05]
    n, length = len(diam), 0.5
    t = _beam(length, diam, {"s.n0": [1e8, 1e8, 1e8, 0, 0], f"s.n{n}": [2e7, 2e7, 0, 0, 0]},
              torsion=True)  # fmt: skip
    m = t.modes()
    Le = length / n
    Me = beam.timoshenko(Le, np.array(diam), 0.0, E, G, RHO).M
    checked = 0
    for r in range(16):
        f = m.beam_forces(r)["elements"]
        w2 = m.omega2[r]
        for k in range(n):
            a = np.array([f[f"s.e{k}"]["a"][p] for p in PARTS])
            b = np.array([f[f"s.e{k}"]["b"][p] for p in PARTS])
            on = np.r_[-a, b]  # the forces on the element, in COORDS order per end
            inertia = -w2 * Me[k] @ _element_vectors(m, r, k)

            def resultant(v):  # forces, and moments about end a (r = Le z at end b)
                x, y, z, mx, my, tz = v[:6] + v[6:]
                return np.array([x, y, z, mx - Le * v[7], my + Le * v[6], tz])

            scale = np.abs(on).max() * max(Le, 1.0)
            np.testing.assert_allclose(resultant(on), resultant(inertia), rtol=0,
                                       atol=1e-9 * scale)  # fmt: skip
            if 0 < k:  # node s.nk joins s.e(k-1) and s.ek and nothing else
                before = np.array([f[f"s.e{k - 1}"]["b"][p] for p in PARTS])
                np.testing.assert_allclose(before, a, rtol=0, atol=1e-9 * np.abs(a).max())
            checked += 1
    assert checked == 16 * n


def test_far_face_elastic_part_is_what_the_frf_outputs_report():
    """``inertia=False`` at end b: the kind's declared output rows (``gt.frf``'s
    ``beam_*`` channels) applied to the shape, to 1e-12; with the inertia, the
    difference is ``-omega^2 (M_e u_e)`` at end b."""
    t = _beam(0.5, [0.05, 0.06, 0.05], {"s.n0": [1e8, 1e8, 1e8, 0, 0], "s.n3": [1e8] * 3 + [0, 0]},
              torsion=True)  # fmt: skip
    m = t.modes()
    sysm = prepare(t)
    ch = build_channels(sysm.groups, sysm.dofs)
    names = {("beam_shear", "x"): "shear_x", ("beam_shear", "y"): "shear_y",
             ("beam_moment", "x"): "moment_x", ("beam_moment", "y"): "moment_y",
             ("beam_axial", None): "axial", ("beam_torque", None): "torque"}  # fmt: skip
    for r in (0, 3, 7):
        y = ch.Cq @ m.shapes[:, r]
        f = m.beam_forces(r, inertia=False)["elements"]
        top = max(abs(v) for e in f.values() for v in e["b"].values())
        for i, (okind, element, part) in enumerate(ch.outputs):
            if (okind, part) in names:
                assert f[element]["b"][names[(okind, part)]] == pytest.approx(y[i], abs=1e-12 * top)


@pytest.mark.filterwarnings("ignore:.*is disconnected")
def test_shaft_filter_and_json():
    t = _beam(0.5, [0.05, 0.06, 0.05], {"s.n0": [1e8, 1e8, 1e8, 0, 0], "s.n3": [1e8] * 3 + [0, 0]},
              torsion=True)  # fmt: skip
    t.add_beam("q", material=MAT, sections=[{"length": 0.2, "outer_diameter": 0.03}] * 2)
    t.add_bearing("q.n0", matrix=np.diag([1e8, 1e8, 1e8, 1e4, 1e4]).tolist(), name="bq")
    t.add_element("torsion", "q.n0", stiffness=1e5)
    m = t.modes()
    f = m.beam_forces(2, shaft="q")
    assert list(f["elements"]) == ["q.e0", "q.e1"]
    assert [e["beam_shaft"] for e in f["elements"].values()] == ["q", "q"]
    assert f["elements"]["q.e1"]["z"] == pytest.approx([0.2, 0.4])
    assert f["normalisation"].startswith("mass-normalised")
    assert f["units"]["moment_y"] == "N m" and f["units"]["shear_x"] == "N"
    plain, full = m.to_dict(), m.to_dict(beam_forces=True)
    assert "beam_forces" not in plain  # extends the JSON only when asked
    assert {k: v for k, v in full.items() if k not in ("beam_forces", "units")} == {
        k: v for k, v in plain.items() if k != "units"
    }
    assert len(full["beam_forces"]) == len(m)
    assert full["beam_forces"][2]["elements"]["q.e0"] == f["elements"]["q.e0"]
    json.dumps(full, allow_nan=False)
    # the modes still pickle (a study's workers send them), and give the same forces
    again = pickle.loads(pickle.dumps(m))
    assert again.beam_forces(2, shaft="q") == f


def test_planar_train_and_bad_indices_are_refused():
    planar = gt.models.model_a()
    m = planar.modes()
    with pytest.raises(DimensionError, match=repr(planar.name)):
        m.beam_forces(0)
    with pytest.raises(DimensionError, match=repr(planar.name)):
        m.to_dict(beam_forces=True)
    t = _beam(0.5, [0.05] * 3, {"s.n0": [1e8, 1e8, 1e8, 0, 0]})
    mb = t.modes()
    for bad in (-1, len(mb), 1.5, True, "0", None):
        with pytest.raises(ParameterError, match="mode must be an integer"):
            mb.beam_forces(bad)
    with pytest.raises(ParameterError, match="shaft 'x' is not a beam shaft"):
        mb.beam_forces(0, shaft="x")
    for bad in ("no", 0, None):  # a string was taken as True
        with pytest.raises(ParameterError, match="inertia must be True or False"):
            mb.beam_forces(0, inertia=bad)


def test_cli_modes_json_beam_forces(capsys):
    assert main(["modes", "examples/friswell_rotor.toml", "--json", "--beam-forces"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert len(d["beam_forces"]) == len(d["frequencies_hz"])
    assert set(d["beam_forces"][0]["elements"]) == {f"s.e{i}" for i in range(6)}
    assert "beam_forces" in d["units"]
    assert main(["modes", "examples/friswell_rotor.toml", "--beam-forces"]) == 2
    assert "--beam-forces is read only with --json" in capsys.readouterr().err


def test_friswell_rotor_faces_at_bearings_and_disks():
    """Friswell et al. (2010) Example 5.9.1 (examples/friswell_rotor.toml), its first 12
    modes: the near face at ``s.n0`` carries the bearing's force there (the bearing
    kind's own output channel applied to the shape; no moment: the bearings have no
    moment stiffness), the far face at ``s.n6`` minus the other's; across each disk's
    node the faces jump by the disk's inertia ``omega^2 (m x, m y, m z, I_d theta_x, I_d
    theta_y, J theta)`` with the masses and inertias read from the file (1e-9)."""
    import tomllib

    path = "examples/friswell_rotor.toml"
    with open(path, "rb") as fh:
        disks = tomllib.load(fh)["disks"]
    t = gt.load(path)
    m = t.modes()
    sysm = prepare(t)
    ch = build_channels(sysm.groups, sysm.dofs, {"bearing_force"})
    for r in range(12):
        f = m.beam_forces(r)["elements"]
        w2 = m.omega2[r]
        y = dict(zip(ch.outputs, ch.Cq @ m.shapes[:, r]))
        x = {d: m.shapes[i, r] for i, d in enumerate(m.dofs)}
        top = max(abs(v) for e in f.values() for face in "ab" for v in e[face].values())
        tol = 1e-9 * max(top, 1e-300)
        first, last = f["s.e0"]["a"], f["s.e5"]["b"]
        for part, c in (("shear_x", "x"), ("shear_y", "y"), ("axial", "z")):
            assert first[part] == pytest.approx(y[("bearing_force", "b0", c)], abs=tol)
        for part, c in (("shear_x", "x"), ("shear_y", "y")):
            assert last[part] == pytest.approx(-y[("bearing_force", "b6", c)], abs=tol)
        for face in (first, last):
            assert abs(face["moment_x"]) < tol and abs(face["moment_y"]) < tol
        for name, d in disks.items():
            k = int(d["at"].removeprefix("s.n"))
            before, after = f[f"s.e{k - 1}"]["b"], f[f"s.e{k}"]["a"]
            mass, j, i_d = d["mass"], d["inertia"], d["diametral_inertia"]
            expected = {
                "shear_x": mass * x[f"{name}.x"],
                "shear_y": mass * x[f"{name}.y"],
                "axial": mass * x[f"{name}.z"],
                "moment_x": i_d * x[f"{name}.theta_x"],
                "moment_y": i_d * x[f"{name}.theta_y"],
                "torque": j * x[f"{name}.theta"],
            }
            for part, v in expected.items():
                assert before[part] - after[part] == pytest.approx(w2 * v, abs=tol), (r, part)


def test_cli_refuses_beam_forces_of_a_planar_train_and_at_speed(capsys):
    assert main(["modes", "model-a", "--json", "--beam-forces"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("geartrain: error: train 'Model A'") and "3-D" in err
    argv = ["modes", "examples/friswell_rotor.toml", "--json", "--beam-forces"]
    assert main(argv + ["--input", "s.n0", "--rpm", "1000"]) == 2
    assert "at rest" in capsys.readouterr().err


def test_positions_follow_each_shaft_where_other_beam_elements_branch_off():
    """Two elements leaving one node (a shaft's and a standalone beam element's) made
    the walk along the ends keep one successor: a shaft's z went NaN or ran on through
    another shaft. Each shaft's z is now its own cumulative section lengths from 0; an
    element on its own starts at 0."""
    mat = {"youngs_modulus": 2e11, "shear_modulus": 8e10, "density": 7800.0}
    t = gt.GearTrain("branch", dimension="3d")
    for name in ("s", "u"):
        t.add_beam(name, material=mat, sections=[{"length": 0.1, "outer_diameter": 0.02}] * 2)
    e = next(e for e in t.elements() if e.kind == "beam")
    attrs = {k: v for k, v in e.attrs.items() if k not in ("kind", "name", "of_beam")}
    t.add_element("beam", "s.n1", "u.n0", name="j1", **attrs)
    t.add_element("beam", "s.n1", "u.n2", name="j2", **attrs)
    t.add_bearing("s.n0", kx=1e7, ky=1e7, kz=1e7, ktx=1e3, kty=1e3)
    t.add_element("torsion", "s.n0", stiffness=1e4)
    f = t.modes().beam_forces(3)["elements"]
    for shaft in ("s", "u"):
        np.testing.assert_allclose(f[f"{shaft}.e0"]["z"], [0.0, 0.1], rtol=1e-12)
        np.testing.assert_allclose(f[f"{shaft}.e1"]["z"], [0.1, 0.2], rtol=1e-12)
    for j in ("j1", "j2"):
        assert f[j]["beam_shaft"] is None
        np.testing.assert_allclose(f[j]["z"], [0.0, 0.1], rtol=1e-12)
