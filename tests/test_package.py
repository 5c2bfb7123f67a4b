"""Packaging-level behaviour: cheap import, caching, CLI."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import EXAMPLES

from geartrain.cli import main


def test_import_does_not_load_sympy_matplotlib_or_numba():
    lazy = ("sympy", "matplotlib", "numba")
    code = f"import sys, geartrain; print(*(m in sys.modules for m in {lazy}))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False", "False"]


def test_one_train_modes_do_not_load_scipy_sparse():
    # scipy.sparse (with what it pulls in, ~0.2 s of a new process) serves batches of
    # variants only; neither the import nor one train's modes through the CLI need it
    code = (
        "import sys, io, contextlib, geartrain; a = 'scipy.sparse' in sys.modules\n"
        "from geartrain.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()): main(['modes', 'model-c'])\n"
        "print(a, 'scipy.sparse' in sys.modules)\n"
        "print(*sorted(m for m in sys.modules if m.startswith('geartrain.views') or m in "
        "('geartrain.analysis.harmonic', 'geartrain.analysis.simulate', 'geartrain.analysis.hill',"
        " 'geartrain.analysis.campbell', 'geartrain.analysis.stability', 'geartrain.geometry')))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    sparse, loaded = out.stdout.splitlines()
    assert sparse.split() == ["False", "False"]
    # nor do they compile and run the other analyses or the views (imported on first use)
    assert loaded == ""


def test_every_exported_name_resolves():
    import geartrain as gt

    for name in gt.__all__:
        assert getattr(gt, name) is not None, name
    assert gt.campbell.__module__ == "geartrain.analysis.campbell"
    assert set(gt.__all__) <= set(dir(gt))


def test_numeric_assembly_does_not_call_sympy_after_first_derivation(monkeypatch):
    import sympy

    import geartrain as gt

    gt.models.model_c().modes()  # derive and cache

    def boom(*a, **k):
        raise AssertionError("sympy called during numeric assembly")

    monkeypatch.setattr(sympy, "lambdify", boom)
    monkeypatch.setattr(sympy, "hessian", boom)
    gt.models.model_c().modes()


@pytest.mark.parametrize("train", ["model-a", "model-b", "model-c", str(EXAMPLES / "model_c.toml")])
def test_cli_modes_json(train, capsys):
    assert main(["modes", train, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    f = out["frequencies_hz"]
    assert f == sorted(f) and f[0] == 0.0
    assert len(out["dofs"]) == len(f)


def test_cli_modes_table(capsys):
    assert main(["modes", "model-a"]) == 0
    out = capsys.readouterr().out
    assert "7704.4" in out and "rigid body" in out


@pytest.mark.slow  # over 10 s: CI runs it in its own step (-m slow)
def test_cli_thesis_writes_table(tmp_path, capsys):
    assert main(["thesis", "--out", str(tmp_path)]) == 0
    csv = (tmp_path / "table_3_2.csv").read_text().splitlines()
    assert len(csv) == 1 + 8 + 11 + 14


def test_cli_error_is_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[gears.p]\nmass = -2\ninertia = 1\nbase_radius = 1\n")
    assert main(["modes", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "mass must be >= 0" in err and "Traceback" not in err


def test_cli_frf_json_schema(capsys):
    assert main(["frf", "model-c", "--points", "50", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    f = out["frequency_hz"]
    assert len(f) == 50 and f[0] == 10.0 and abs(f[-1] - 20000) < 1e-9
    assert set(out["bearing_force"]) == {"p1", "g1", "p2", "g2"}
    # the thesis models' parts, and the global x and y every gear has (issue 21)
    assert set(out["bearing_force"]["p1"]) == {"loa", "oloa", "magnitude", "x", "y"}
    assert set(out["mesh_force"]) == set(out["dte"]) == {"p1-g1", "p2-g2"}
    total = [
        sum(out["bearing_force"][g]["magnitude"][i] for g in out["bearing_force"])
        for i in range(50)
    ]
    assert out["bearing_force_sum"] == pytest.approx(total, rel=1e-12)


def test_cli_frf_csv_and_plot(tmp_path, capsys):
    csv, png = tmp_path / "r.csv", tmp_path / "r.png"
    assert main(["frf", "model-a", "--points", "20", "--csv", str(csv), "--plot", str(png)]) == 0
    assert len(csv.read_text().splitlines()) == 21
    assert png.stat().st_size > 10_000
    assert "summed bearing force" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv",
    [["--fmin", "0"], ["--fmax", "1", "--fmin", "5"], ["--points", "1"], ["--damping", "-1"]],
)
def test_cli_frf_bad_input(argv, capsys):
    assert main(["frf", "model-a", *argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("geartrain: error:") and "Traceback" not in err


def test_plot_axes_are_labelled(tmp_path):
    import geartrain as gt
    from geartrain.views.plotting import axis_label, plot_spectra

    r = gt.frf(gt.models.model_a(), (10, 20000, 50))
    ax = plot_spectra(
        {"A": (r.frequency_hz, r.mesh_force("p1-g1"))},
        ylabel=axis_label("mesh_force", "in-lbf-s"),
        title="t",
    )
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert ax.get_xlabel() == "frequency (Hz)" and ax.get_ylabel() == "dynamic mesh force (lbf)"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["A"]


@pytest.mark.parametrize(
    "script, figures",
    [
        ("fig_3_4.py", [4]),
        ("fig_3_5.py", [5]),
        ("fig_3_6.py", [6]),
        pytest.param("fig_3_7_to_3_14.py", range(7, 15), marks=pytest.mark.slow),  # over 10 s
    ],
)
def test_example_figure_scripts(script, figures, tmp_path):
    out = subprocess.run(
        [sys.executable, str(EXAMPLES / script), str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr
    for i in figures:
        assert (tmp_path / f"fig_3_{i}.png").stat().st_size > 10_000


def test_drawings_write_images(tmp_path):
    import geartrain as gt
    from geartrain.views.drawing import layout, plot_modes, plot_topology

    t = gt.models.model_c()
    pos = layout(t)
    # a meshing gear sits at the sum of the base radii, along the mesh angle (0: right)
    assert pos["g1"][0] - pos["p1"][0] == pytest.approx(1.39 + 1.92)
    assert pos["g1"][1] == pos["p1"][1]
    plot_modes(t, tmp_path / "modes.png")
    plot_topology(t, path=tmp_path / "topology.png")
    assert (tmp_path / "modes.png").stat().st_size > 20_000
    assert (tmp_path / "topology.png").stat().st_size > 5_000


def test_a_broken_numba_falls_back_to_numpy_with_the_same_numbers(monkeypatch):
    import numpy as np

    import geartrain as gt
    from geartrain.numeric import kernels

    def sweep():
        r = gt.frf(gt.models.model_a(), (10, 100, 5))
        return r.values, r.bearing_force_sum()

    monkeypatch.setattr(kernels, "NUMBA_THRESHOLD", 0)  # every call wants numba
    kernels._load_numba()
    expected = sweep()  # compiled loops, if this numba imports at all
    # as a new process whose numba fails to import
    monkeypatch.setitem(sys.modules, "numba", None)  # import numba raises ImportError
    monkeypatch.setattr(kernels, "_compiled", None)
    monkeypatch.setattr(kernels, "numba_error", None)
    monkeypatch.setattr(kernels, "calls", {"numpy": 0, "numba": 0})
    values, total = sweep()
    assert kernels.calls["numba"] == 0 and kernels.calls["numpy"] >= 2
    assert "numba" in kernels.numba_error
    np.testing.assert_array_equal(values, expected[0])
    np.testing.assert_array_equal(total, expected[1])


def test_every_module_is_in_the_api_reference():
    """A new module cannot be left out of docs/api (it would have no reference page)."""
    root = Path(__file__).resolve().parents[1]
    listed = (root / "docs" / "api" / "index.rst").read_text(encoding="utf-8")
    missing = []
    for path in sorted((root / "geartrain").rglob("*.py")):
        rel = path.relative_to(root).with_suffix("")
        if rel.name in ("__init__", "__main__", "cli") or "thesis" in rel.parts:
            continue
        name = ".".join(rel.parts)
        if f"automodule:: {name}\n" not in listed:
            missing.append(name)
    assert not missing, missing
