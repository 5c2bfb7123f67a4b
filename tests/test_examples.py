"""Every example train file loads and gives its modes (the gallery scripts use them)."""

from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
from geartrain.core.assembly import assemble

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
