"""Inputs that used to escape as non-geartrain exceptions, or to pass silently, from
the issue 11 list: each is refused at the boundary with a named geartrain error."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import geartrain as gt

PAIR = """
[gears.p]
mass = {mass}
inertia = 1e-3
base_radius = 0.03
bearing = {{ kx = 1e8, ky = 1e8 }}
[gears.g]
mass = 1.0
inertia = 1e-3
base_radius = 0.05
bearing = {{ kx = 1e8, ky = 1e8 }}
[[meshes]]
driver = "p"
driven = "g"
stiffness = 1e8
ste = 1e-5
"""


def test_python_ints_beyond_float_range():
    t = gt.GearTrain()
    with pytest.raises(gt.ParameterError, match="gear 'p': mass must be finite.*digits"):
        t.add_gear("p", mass=10**400, inertia=1e-3, base_radius=0.03)


def test_toml_integer_beyond_the_digit_limit(tmp_path):
    with pytest.raises(gt.TrainFileError, match="cannot read a value"):
        gt.loads(PAIR.format(mass="1" * 5000))


def test_non_string_entries_in_order():
    text = 'order = ["p", 1]\n' + PAIR.format(mass=1.0)
    with pytest.raises(gt.TrainFileError, match="'order' must list every"):
        gt.loads(text)


def test_not_utf8(tmp_path):
    path = tmp_path / "t.toml"
    path.write_bytes(PAIR.format(mass=1.0).encode("utf-8") + b"# \xff\xfe\n")
    with pytest.raises(gt.TrainFileError, match="not a UTF-8 text file"):
        gt.load(path)


def test_shaft_whose_first_end_is_ground():
    t = gt.models.model_a()
    with pytest.raises(gt.TopologyError, match="cannot be 'ground'"):
        t.add_shaft("ground", "load", stiffness=1.0)


def test_negative_constant_ste_is_refused_like_a_negative_function():
    t = gt.loads(PAIR.format(mass=1.0))
    # a constant is refused when the excitation is made, a function when it is solved
    for ste, match in (
        (-1e-6, "excitation: ste must be >= 0"),
        ({"p-g": -1e-6}, "excitation: ste of mesh 'p-g' must be >= 0"),
        (lambda f: -1e-6 * np.ones_like(f), "ste of mesh 'p-g' must be >= 0"),
    ):
        with pytest.raises(gt.ParameterError, match=match):
            gt.frf(t, (10, 1000, 5), excitation=gt.Excitation(ste=ste))


def test_no_excitation_at_all_is_said():
    t = gt.loads(PAIR.format(mass=1.0))
    with pytest.warns(gt.GearTrainWarning, match="no excitation acts"):
        r = gt.frf(t, (10, 1000, 5), excitation=gt.Excitation(ste=False, friction=False))
    assert not np.any(r.values)


def test_cli_json_is_strict():
    from geartrain.cli import _strict_json

    assert _strict_json({"a": [1.0]}) == '{"a": [1.0]}'
    with pytest.raises(gt.GearTrainError, match="non-finite"):
        _strict_json({"a": [math.nan]})


@pytest.mark.parametrize("tol", [-1.0, 0.0, 1.5, math.nan, "small", True])
def test_rigid_tol_is_checked(tol):
    with pytest.raises(gt.ParameterError, match="rigid_tol"):
        gt.models.model_a().modes(rigid_tol=tol)
    with pytest.raises(gt.ParameterError, match="rigid_tol"):
        gt.frf(gt.models.model_a(), (10, 100, 3), rigid_tol=tol)


@pytest.mark.parametrize("outputs", [3, [3], ["mesh_force", None], object()])
def test_outputs_are_checked(outputs):
    with pytest.raises(gt.ParameterError, match="outputs"):
        gt.frf(gt.models.model_a(), (10, 100, 3), outputs=outputs)


def test_executor_is_checked():
    s = gt.Study(gt.models.model_a(), {"a": {}})
    with pytest.raises(gt.ParameterError, match="executor"):
        s.run((10, 100, 3), executor="pool")


def test_stiffness_that_overflows_the_matrices():
    t = gt.models.model_a()
    t.set("p1-g1", "stiffness", 1e308)
    with pytest.warns(gt.GearTrainWarning), pytest.raises(gt.ParameterError, match="overflows"):
        t.modes()


def test_figures_are_written_safely(tmp_path):
    r = gt.frf(gt.models.model_a(), (10, 20000, 20))
    path = tmp_path / "a.png"
    r.plot(path=path)
    assert path.stat().st_size > 1000
    with pytest.raises(gt.GearTrainError, match="exists"):
        r.plot(path=path)
    r.plot(path=path, overwrite=True)
    with pytest.raises(gt.GearTrainError, match="does not exist"):
        r.plot(path=tmp_path / "nope" / "a.png")
    with pytest.raises(gt.GearTrainError, match="no figure format 'xyz'"):
        r.plot(path=tmp_path / "a.xyz")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.png"]  # no temporary left


def test_cli_refuses_output_problems_before_any_numerics(tmp_path, capsys, monkeypatch):
    from geartrain import cli

    calls = []
    monkeypatch.setattr("geartrain.analysis.harmonic.frf", lambda *a, **k: calls.append(1))
    (tmp_path / "f.png").write_bytes(b"keep")
    for argv in (
        ["frf", "model-a", "--plot", str(tmp_path / "f.png")],
        ["frf", "model-a", "--csv", str(tmp_path / "missing" / "a.csv")],
    ):
        assert cli.main(argv) == 2
    assert not calls and (tmp_path / "f.png").read_bytes() == b"keep"
    assert capsys.readouterr().err.count("geartrain: error:") == 2


def test_thesis_out_replaces_only_its_own_files(tmp_path, monkeypatch, capsys):
    """A rerun into its own results replaces them; a folder holding other files is
    refused unless --force; the folder is swapped in whole (no temporary left)."""
    from geartrain import cli

    def fake_write(out, *args):
        (out / "report.md").write_text("r", encoding="utf-8")
        return ["report.md"]

    monkeypatch.setattr(cli, "_write_thesis", fake_write)
    out = tmp_path / "results"
    assert cli.main(["thesis", "--out", str(out)]) == 0
    assert cli.main(["thesis", "--out", str(out)]) == 0  # its own files: replaced
    (out / "mine.txt").write_text("keep", encoding="utf-8")
    assert cli.main(["thesis", "--out", str(out)]) == 2
    assert "mine.txt" in capsys.readouterr().err and (out / "mine.txt").exists()
    assert cli.main(["thesis", "--out", str(out), "--force"]) == 0
    assert sorted(p.name for p in out.iterdir()) == [".geartrain-thesis", "report.md"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["results"]


@given(st.lists(st.text(min_size=1, max_size=8), min_size=2, max_size=4, unique=True))
@settings(max_examples=150, deadline=None)
def test_every_accepted_name_survives_save_and_load(names):
    """Whatever add_gear accepts (emoji, quotes, backslashes ...) is written so that it
    loads back; what cannot be written (control characters, lone surrogates) is
    refused when added, never when saved."""
    t = gt.GearTrain("names")
    kept = []
    for n in names:
        try:
            t.add_gear(n, mass=1.0, inertia=1e-3, base_radius=0.03, bearing=(1e8, 1e8))
            kept.append(n)
        except gt.TopologyError:
            continue
    for a, b in zip(kept, kept[1:]):
        t.add_mesh(a, b, stiffness=1e8)
    back = gt.loads(gt.dumps(t))
    assert back.bodies == t.bodies and back.meshes == t.meshes


def test_plotting_leaves_the_users_backend_alone(monkeypatch):
    import matplotlib

    from geartrain.views.plotting import _pyplot

    def refuse(*args, **kwargs):
        raise AssertionError("geartrain switched the matplotlib backend")

    monkeypatch.setattr(matplotlib, "use", refuse)
    assert _pyplot() is __import__("matplotlib.pyplot").pyplot
