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
from geartrain.cli import build_parser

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
    for cmd in ("modes", "frf", "latex", "thesis"):
        p = run(cmd, "--help")
        assert p.returncode == 0 and "usage: geartrain" in p.stdout, p.stderr
        assert "%(" not in p.stdout  # every placeholder filled in
    assert "Hz (default 10)" in run("frf", "--help").stdout
