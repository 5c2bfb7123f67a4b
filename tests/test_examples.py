"""Every example train file loads and gives its modes (the gallery scripts use them)."""

import math
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
from geartrain.numeric.assembly import assemble

EXAMPLES = Path(__file__).parents[1] / "examples"
FILES = sorted(EXAMPLES.glob("*.toml"))


def test_the_examples_are_found():
    names = {p.name for p in FILES}
    assert {
        "planetary_3.toml",
        "planetary_5.toml",
        "star.toml",
        "wind_turbine.toml",
        "marine_double_reduction.toml",
        "spur_pair_varying.toml",
    } <= names


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_example_loads_and_runs_modes(path):
    train = gt.load(path)
    modes = train.modes()
    # one mode per DOF, less the DOFs rigid connections and massless bodies remove
    red = assemble(train).reduction
    assert len(modes) == len(train.dofs) - (0 if red is None else len(train.dofs) - red.T.shape[-1])
    assert modes.shapes.shape == (len(train.dofs), len(modes))
    f = modes.frequencies_hz
    assert np.all(np.isfinite(f)) and np.all(np.diff(f) >= 0)
    assert modes.n_rigid <= 1  # every example turns as one drive, at most
    assert np.all(f[~modes.rigid] > 0)


def _classes(train, modes, set_name):
    """Lin & Parker's mode classes, from the kinetic energy of the central members."""
    central = {f"{set_name}.{m}" for m in ("sun", "ring", "carrier")}
    p = modes.participation
    rows = [i for i, d in enumerate(modes.dofs) if d.rpartition(".")[0] in central]
    turn = sum(p[i] for i in rows if modes.dofs[i].endswith(".theta"))
    move = sum(p[i] for i in rows if not modes.dofs[i].endswith(".theta"))
    return np.where(turn > 1e-9, "rotational", np.where(move > 1e-9, "translational", "planet"))


@pytest.mark.parametrize(
    "name, set_name, planets", [("planetary_3", "s1", 3), ("planetary_5", "s5", 5)]
)
def test_planetary_examples_have_lin_parker_mode_classes(name, set_name, planets):
    """Equally spaced identical planets: 6 rotational modes, 6 pairs of translational
    modes and 3 (N - 3)-fold planet modes; no mode is both."""
    train = gt.load(EXAMPLES / f"{name}.toml")
    modes = train.modes()
    kind = _classes(train, modes, set_name)
    counts = {
        c: int(np.count_nonzero(kind == c)) for c in ("rotational", "translational", "planet")
    }
    assert counts == {"rotational": 6, "translational": 12, "planet": 3 * (planets - 3)}
    f = modes.frequencies_hz[kind == "translational"]
    assert np.allclose(f[0::2], f[1::2], rtol=1e-9)


def test_five_planet_phases_are_sequential():
    """Z_sun = 21 = 1 (mod 5): the sun meshes lag 0, 1/5, ... 4/5 of a mesh cycle; Z_ring
    = 69 = -1 (mod 5), and a ring tooth meets the planets in the opposite order
    (frac(-Z_r psi_n / 2 pi)): the ring meshes lag alike."""
    train = gt.load(EXAMPLES / "planetary_5.toml")
    sun = [train.element(f"s5.sun-p{n}").attrs["phase"] for n in range(1, 6)]
    ring = [train.element(f"s5.ring-p{n}").attrs["phase"] for n in range(1, 6)]
    assert np.allclose(sun, [0, 0.2, 0.4, 0.6, 0.8])
    assert np.allclose(ring, [0, 0.2, 0.4, 0.6, 0.8])


def test_two_stage_speed_script_writes_its_figures(tmp_path, monkeypatch, capsys):
    """The gallery script of the two-stage reduction's interference diagram and run-up
    (issue 14): it runs, writes only into the directory it is given, and its run-up
    has the sources it sets (STE series, two runouts, the motor's ripple orders)."""
    import runpy

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    monkeypatch.setattr("sys.argv", ["plot_two_stage_speed.py", str(tmp_path)])
    ns = runpy.run_path(str(EXAMPLES / "plot_two_stage_speed.py"), run_name="__main__")
    plt.close("all")
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "two_stage_campbell.png",
        "two_stage_runup.png",
    ]
    r = ns["r"]
    assert r.orders == (1, 2, 3)
    shaft = {c.name for c in r.components if c.kind == "shaft"}
    assert shaft == {"1x runout p1", "1x runout g1", "6x torque motor", "12x torque motor"}
    out = capsys.readouterr().out
    assert "12x motor" in out and "max K_v" in out


def test_model_c_whine_example_runs_and_writes_its_figure(tmp_path):
    """The gallery script of the whine spectrum (issue 15): it runs, prints its lines
    and writes only to the directory it is given."""
    import os
    import subprocess
    import sys

    env = {**os.environ, "MPLBACKEND": "Agg"}
    script = EXAMPLES / "plot_model_c_whine.py"
    out = subprocess.run(
        [sys.executable, str(script), str(tmp_path)],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
        check=True,
    ).stdout
    assert "mesh frequency 1050.0 Hz" in out
    assert [p.name for p in tmp_path.iterdir()] == ["model_c_whine.png"]


# ------------------------------------------------- examples from design data (issue 13)
DESIGN_SCRIPTS = ("plot_two_stage_design_py", "plot_helical_pair", "plot_internal_pair")


def _run(name, out, monkeypatch):
    """Run a gallery script as ``python examples/NAME.py OUT``; its globals."""
    import runpy
    import sys

    import matplotlib

    matplotlib.use("Agg")
    monkeypatch.setattr(sys, "argv", [str(EXAMPLES / f"{name}.py"), str(out)])
    return runpy.run_path(str(EXAMPLES / f"{name}.py"), run_name="__main__")


@pytest.mark.parametrize("name", DESIGN_SCRIPTS)
def test_design_scripts_write_only_their_figure_into_the_folder_given(name, tmp_path, monkeypatch):
    before = sorted(p.name for p in EXAMPLES.iterdir())
    _run(name, tmp_path, monkeypatch)
    assert [p.name for p in tmp_path.iterdir()] == [name.removeprefix("plot_") + ".png"]
    assert sorted(p.name for p in EXAMPLES.iterdir()) == before


def test_the_python_two_stage_example_is_the_toml_train(tmp_path, monkeypatch):
    """Built in Python from design data with a drive instead of the per-mesh senses:
    the same DOFs, M and K as examples/two_stage_design.toml."""
    py = _run("plot_two_stage_design_py", tmp_path, monkeypatch)["train"]
    toml = gt.load(EXAMPLES / "two_stage_design.toml")
    a, b = assemble(py), assemble(toml)
    assert py.dofs == toml.dofs
    assert np.array_equal(a.M, b.M)
    assert np.array_equal(a.K, b.K)
    assert all(py.derived(m)["driver_sense"] == toml.derived(m)["driver_sense"] for m in py.meshes)


def test_helical_pair_example_has_overlap_and_its_iso_stiffness():
    t = gt.load(EXAMPLES / "helical_pair.toml")
    d = t.derived("pinion-wheel")
    b, m_n, beta = 0.045, 4e-3, math.radians(12.0)
    assert d["eps_beta"] == pytest.approx(b * math.sin(beta) / (math.pi * m_n), rel=1e-13)
    assert d["eps_beta"] > 0
    # the same data through gt.geometry.iso6336 directly (the docs' worked call)
    s = gt.geometry.iso6336(z=(23, 61), module=m_n, helix_angle=12.0, face_width=b,
                            shift=(0.2, -0.1), center_distance=0.172)  # fmt: skip
    assert t.element("pinion-wheel").attrs["stiffness"] == s.stiffness
    # c' = c'_th C_M C_R C_B cos beta (solid steel blanks, ISO 53 racks: C_R 1, C_B 0.975)
    assert d["c_prime"] == pytest.approx(s.c_th * 0.8 * 0.975 * math.cos(beta), rel=1e-13)
    assert d["c_gamma_alpha"] == pytest.approx(d["c_prime"] * (0.75 * d["eps_alpha"] + 0.25))
    # d_b = d cos alpha_t, d = z m_n / cos beta, on both hands
    alpha_t = math.atan(math.tan(math.radians(20.0)) / math.cos(beta))
    for n, z in (("pinion", 23), ("wheel", 61)):
        r_b = z * m_n / math.cos(beta) * math.cos(alpha_t) / 2
        assert t.body(n)["base_radius"] == pytest.approx(r_b, rel=1e-14)


def test_internal_pair_example_contact_ratio_kinematics_and_flank():
    t = gt.load(EXAMPLES / "internal_pair.toml")
    d = t.derived("ring-pinion")
    m, alpha = 3e-3, math.radians(20.0)
    a = m * (80 - 23) / 2
    r_b1, r_b2 = 23 * m * math.cos(alpha) / 2, 80 * m * math.cos(alpha) / 2
    r_a1, r_a2 = (23 * m + 2 * m) / 2, (80 * m - 2 * m) / 2  # an internal tip is inside
    # spec §3, internal: [sqrt(r_a1^2 - r_b1^2) - sqrt(r_a2^2 - r_b2^2) + a sin a_wt] / p_bt
    eps = (math.sqrt(r_a1**2 - r_b1**2) - math.sqrt(r_a2**2 - r_b2**2) + a * math.sin(alpha)) / (
        math.pi * m * math.cos(alpha)
    )
    assert d["alpha_wt"] == pytest.approx(20.0, abs=1e-9)
    assert d["eps_alpha"] == pytest.approx(eps, rel=1e-12)
    s = t.speeds("motor", 3000.0)
    assert s["ring"] == pytest.approx(3000.0 * 23 / 80, rel=1e-12)  # the same sense
    assert s.mesh_hz["ring-pinion"] == pytest.approx(23 * 3000.0 / 60, rel=1e-12)
    # the pinion drives: the contact force on the ring (-n, n the ring's push on the
    # pinion) turns the ring the way it turns (power in), and resists the pinion
    n = np.array([math.cos(math.radians(d["loa_angle"])), math.sin(math.radians(d["loa_angle"]))])
    P = np.array(d["pitch_point"])
    for body, force, sign in (("ring", -n, 1), ("pinion", n, -1)):
        r = P - np.array(t.design_data(body)["position"])
        assert sign * (r[0] * force[1] - r[1] * force[0]) * s[body] > 0


@pytest.mark.slow  # over 10 s: CI runs it in its own step (-m slow)
def test_backlash_sweep_example_shows_its_jump(tmp_path, capsys, monkeypatch):
    """The gallery's backlash sweep runs, writes its figure only where it is told, and
    prints the speeds with two responses (the hysteresis below the mesh resonance)."""
    import runpy
    import sys

    import matplotlib

    matplotlib.use("Agg")
    monkeypatch.setattr(sys, "argv", ["plot_backlash_sweep.py", str(tmp_path)])
    runpy.run_path(str(EXAMPLES / "plot_backlash_sweep.py"), run_name="__main__")
    assert [p.name for p in tmp_path.iterdir()] == ["backlash_sweep.png"]
    out = capsys.readouterr().out
    assert "two responses between" in out


def test_helical_planetary_example_is_the_planar_set_at_zero_helix():
    """examples/helical_planetary_3d.toml is planetary_3.toml in 3-D with helical meshes:
    with helix = 0 its in-plane modes (no z, theta_x, theta_y) are the planar set's, and
    with its 20 degrees the axial motion couples into modes that also turn the set."""
    import tomllib

    from geartrain.model.trainfile import from_dict

    doc = tomllib.loads((EXAMPLES / "helical_planetary_3d.toml").read_text())
    planar = gt.load(EXAMPLES / "planetary_3.toml").modes().frequencies_hz
    out = ("z", "theta_x", "theta_y")

    def modes(helix):
        d = {**doc, "planetary": {"s1": dict(doc["planetary"]["s1"])}}
        for key, sign in (("sun_mesh", 1), ("ring_mesh", -1)):
            d["planetary"]["s1"][key] = {**doc["planetary"]["s1"][key], "helix": sign * helix}
        m = from_dict(d).modes()
        rows = [i for i, dof in enumerate(m.dofs) if dof.rpartition(".")[2] in out]
        share = (m.shapes[rows] ** 2).sum(axis=0) / (m.shapes**2).sum(axis=0)
        return m, share

    flat, share = modes(0.0)
    in_plane = flat.frequencies_hz[share < 1e-20]
    np.testing.assert_allclose(in_plane, planar, rtol=1e-9, atol=1e-6)
    helical, share = modes(20.0)
    assert helical.n_rigid == 1 and np.all(helical.frequencies_hz[1:] > 0)
    mixed = (share > 1e-3) & (share < 1 - 1e-3)
    assert mixed.sum() >= 6  # axial and in-plane motion in the same modes
