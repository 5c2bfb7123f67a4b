"""Packaging-level behaviour: cheap import, caching, CLI."""

import json
import subprocess
import sys

import pytest
from conftest import EXAMPLES

from geartrain.cli import main


def test_import_does_not_load_sympy_or_matplotlib():
    code = "import sys, geartrain; print('sympy' in sys.modules, 'matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False"]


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


def test_cli_thesis_writes_table(tmp_path, capsys):
    assert main(["thesis", "--out", str(tmp_path)]) == 0
    csv = (tmp_path / "table_3_2.csv").read_text().splitlines()
    assert len(csv) == 1 + 8 + 11 + 14


def test_cli_error_is_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[gears.p]\nmass = 0\ninertia = 1\nbase_radius = 1\n")
    assert main(["modes", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "mass must be > 0" in err and "Traceback" not in err
