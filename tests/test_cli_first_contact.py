"""What a first-time user of the command line meets: the version, ``python -m``, help for
every option, warnings printed once and plainly, units in tables and JSON."""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import geartrain as gt
from geartrain.cli import build_parser, main

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SCRIPT = Path(sys.executable).with_name("geartrain")


def run(*argv: str, cwd=None) -> subprocess.CompletedProcess:
    """``python -m geartrain ARGV`` in a fresh process, with no inherited warning filter."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONWARNINGS"}
    return subprocess.run(
        [sys.executable, "-m", "geartrain", *argv],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
        timeout=300,
    )


# ---------------------------------------------------------------- version, python -m
def test_python_m_version():
    p = run("--version")
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == f"geartrain {gt.__version__}"


@pytest.mark.skipif(not SCRIPT.exists(), reason="no geartrain script beside this Python")
def test_script_version():
    p = subprocess.run([str(SCRIPT), "--version"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == f"geartrain {gt.__version__}"


def test_python_m_runs_a_command():
    p = run("modes", "model-a", "--json")
    assert p.returncode == 0, p.stderr
    assert len(json.loads(p.stdout)["frequencies_hz"]) == 8


def test_python_m_error_exit_status(tmp_path):
    p = run("modes", str(tmp_path / "missing.toml"))
    assert p.returncode == 2
    assert p.stderr.startswith("geartrain: error:") and "Traceback" not in p.stderr


# ---------------------------------------------------------------- warnings
NO_BEARING_MESSAGE = "gear(s) ['p1'] have no bearing"


@pytest.fixture
def no_bearing_train(tmp_path) -> Path:
    """Model A with pinion p1's bearing left out: accepted, with a GearTrainWarning."""
    text = (EXAMPLES / "model_a.toml").read_text(encoding="utf-8")
    bearing = "bearing = { kx = 820000.0, ky = 738000.0 }\n"
    assert text.count(bearing) == 1
    path = tmp_path / "no_bearing.toml"
    path.write_text(text.replace(bearing, ""), encoding="utf-8")
    return path


@pytest.mark.parametrize("argv", [["modes"], ["modes", "--json"], ["frf", "--points", "30"]])
def test_cli_prints_each_warning_once(no_bearing_train, argv):
    p = run(argv[0], str(no_bearing_train), *argv[1:])
    assert p.returncode == 0, p.stderr
    assert p.stderr.count(NO_BEARING_MESSAGE) == 1, p.stderr
    lines = p.stderr.splitlines()
    assert lines and all(line.startswith("geartrain: warning: ") for line in lines), p.stderr
    assert "GearTrainWarning" not in p.stderr  # no Python warning header ...
    assert ".py:" not in p.stderr and "args.func" not in p.stderr  # ... nor source line
    assert NO_BEARING_MESSAGE not in p.stdout


def test_cli_warning_in_process(no_bearing_train, capsys):
    """Called as a function too: once, on stderr, and the caller's filters are restored."""
    import warnings

    before = list(warnings.filters)
    assert main(["modes", str(no_bearing_train)]) == 0
    err = capsys.readouterr().err
    assert err.count(NO_BEARING_MESSAGE) == 1
    assert err.startswith("geartrain: warning: ")
    assert warnings.filters == before


def test_cli_distinct_warnings_each_shown(capsys):
    """Only repeats are dropped: two different warnings are both printed."""
    from geartrain.cli import _warning_printer

    show = _warning_printer()
    for message in ("one", "two", "one"):
        show(message, gt.GearTrainWarning, "x.py", 1)
    show("three", RuntimeWarning, "x.py", 1)
    assert capsys.readouterr().err.splitlines() == [
        "geartrain: warning: one",
        "geartrain: warning: two",
        "geartrain: warning: RuntimeWarning: three",
    ]


# ---------------------------------------------------------------- --help
def _parsers(parser: argparse.ArgumentParser, name: str = "geartrain"):
    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub_name, sub in action.choices.items():
                yield from _parsers(sub, f"{name} {sub_name}")


def test_every_option_has_help():
    missing, no_default = [], []
    for name, parser in _parsers(build_parser()):
        for action in parser._actions:
            if isinstance(action, argparse._HelpAction | argparse._SubParsersAction):
                continue
            label = f"{name} {'/'.join(action.option_strings) or action.dest}"
            if not action.help or action.help == argparse.SUPPRESS:
                missing.append(label)
                continue
            # a value-taking option with a default value says what it is
            if action.option_strings and action.nargs != 0 and action.default is not None:
                if "default" not in action.help.lower():
                    no_default.append(label)
    assert not missing, f"options without help: {missing}"
    assert not no_default, f"options whose help does not give the default: {no_default}"


def test_help_renders_for_every_subcommand():
    for cmd in ("modes", "frf", "speeds", "latex", "thesis"):
        p = run(cmd, "--help")
        assert p.returncode == 0 and "usage: geartrain" in p.stdout, p.stderr
        assert "%(" not in p.stdout  # every placeholder filled in
    assert "Hz (default 10)" in run("frf", "--help").stdout


# ---------------------------------------------------------------- units
def test_modes_json_carries_units(capsys):
    assert main(["modes", "model-a", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    # the existing keys stay as they were
    assert {"train", "dofs", "frequencies_hz", "rigid_body", "dominant_dofs", "labels"} <= set(out)
    assert out["units"]["frequencies_hz"] == "Hz"
    assert out["units"]["system"] == gt.models.model_a().units


def test_frf_json_carries_units(capsys):
    assert main(["frf", "model-c", "--points", "20", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    r = gt.frf(gt.models.model_c(), (10.0, 20000.0, 20), damping=0.01)
    quantities = set(r.to_dict()) - {"units"}
    assert quantities | {"units"} == set(out)  # keys only added, none renamed
    units = out["units"]
    assert quantities <= set(units), "every quantity key names its unit"
    assert units["frequency_hz"] == "Hz" and units["system"] == r.units
    assert units["bearing_force"] == units["bearing_force_sum"] == r.unit("bearing_force")
    assert units["mesh_force"] == r.unit("mesh_force") and units["dte"] == r.unit("dte")


def test_frf_table_has_units(tmp_path, capsys):
    csv = tmp_path / "r.csv"
    assert main(["frf", "model-a", "--points", "20", "--csv", str(csv)]) == 0
    out = capsys.readouterr().out.splitlines()
    r = gt.frf(gt.models.model_a(), (10.0, 20000.0, 20), damping=0.01)
    header = next(i for i, line in enumerate(out) if line.startswith("output"))
    assert out[header].split()[-1] == "unit" and "at (Hz)" in out[header]
    rows = {line.split()[0] + " " + line.split()[1]: line for line in out[header + 1 :]}
    assert rows["mesh force"].endswith(r.unit("mesh_force"))
    assert rows["DTE p1-g1"].endswith(r.unit("dte"))
    assert any(line.startswith("wrote CSV:") and "Hz" in line for line in out)


def test_closed_pipe_ends_quietly():
    """``geartrain frf ... --json | head -1`` (870 kB, more than a pipe holds): no
    BrokenPipeError traceback."""
    p = subprocess.run(
        f"{sys.executable} -m geartrain frf model-c --points 2000 --json | head -1",
        shell=True,
        capture_output=True,
        text=True,
    )
    assert len(p.stdout.splitlines()) == 1
    assert "Traceback" not in p.stderr and "BrokenPipe" not in p.stderr, p.stderr


def test_unwritable_output_is_a_clean_error():
    """``geartrain modes ... > /dev/full``: the write fails; no traceback, status 2."""
    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full here")
    p = subprocess.run(
        f"{sys.executable} -m geartrain modes model-c --json > /dev/full",
        shell=True,
        capture_output=True,
        text=True,
    )
    assert p.returncode == 2, p.stderr
    assert "geartrain: error: cannot write the output" in p.stderr
    assert "Traceback" not in p.stderr


def test_thesis_out_refuses_a_foreign_folder_before_computing(tmp_path, capsys):
    (tmp_path / "mine.txt").write_text("keep")
    assert main(["thesis", "--out", str(tmp_path)]) == 2
    out, err = capsys.readouterr()
    assert "Table 3.2" not in out and "geartrain: error:" in err
    assert (tmp_path / "mine.txt").read_text() == "keep"
