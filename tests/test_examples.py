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
