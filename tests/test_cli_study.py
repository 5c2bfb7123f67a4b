"""``geartrain study``: statistics over sampled fields, flags validated by name."""

import json

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis.sampling import Outputs, Sampler
from geartrain.cli import main


def test_study_prints_the_statistics_of_the_samples(capsys):
    vary = ["--vary", "p1.bearing.kx=normal(82e4, 5%)", "--vary", "g1.mass=uniform(0.0106, 10%)"]
    argv = ["study", "model-c", *vary, "--samples", "64", "--outputs", "mode6_hz,mode7_hz"]
    assert main([*argv, "--json", "--seed", "2"]) == 0
    d = json.loads(capsys.readouterr().out)
    # the same samples through a study of a mapping, and numpy's statistics
    t = gt.models.model_c()
    s = Sampler(
        t, {"p1.bearing.kx": "normal(82e4, 5%)", "g1.mass": "uniform(0.0106, 10%)"}, 64, seed=2
    )
    fr = gt.Study(t, dict(s.cases())).run(()).frequencies_hz
    y = Outputs(("mode6_hz", "mode7_hz")).of_frequencies(fr)
    for i, name in enumerate(("mode6_hz", "mode7_hz")):
        st = d["statistics"][name]
        assert st["n"] == 64 and d["units"][name] == "Hz"
        np.testing.assert_allclose(st["mean"], y[:, i].mean(), rtol=1e-12)
        np.testing.assert_allclose(st["std"], y[:, i].std(ddof=1), rtol=1e-9)
        assert st["min"] == y[:, i].min() and st["max"] == y[:, i].max()
    assert d["fields"] == {
        "p1.bearing.kx": "normal(820000, 41000)",
        "g1.mass": "uniform(0.00954, 0.01166)",
    }
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "64 samples (lhs)" in out and "mode7_hz" in out


@pytest.mark.parametrize(
    "extra, fragment",
    [
        (
            ["--vary", "p1.colour=normal(1, 2%)"],
            "--vary p1.colour: gear 'p1' has no field 'colour'",
        ),
        (
            ["--vary", "p1.bearing.kx=gauss(1, 2)"],
            "--vary p1.bearing.kx: 'gauss(1, 2)' is not a distribution",
        ),
        (["--vary", "nope=normal(1, 2%)"], "--vary nope: unknown field 'nope'"),
        (["--vary", "p1.bearing.kx"], "expected FIELD=DIST"),
        (
            ["--vary", "p1.bearing.kx=normal(1, 2%)", "--samples", "0"],
            "--samples must be a positive",
        ),
        (["--vary", "p1.bearing.kx=normal(1, 2%)", "--outputs", "rms"], "--outputs: output 'rms'"),
        (["--vary", "p1.bearing.kx=normal(1, 2%)", "--workers", "0"], "--workers must be"),
        ([], "--vary: give at least one"),
    ],
)
def test_study_flags_are_checked_by_name(capsys, extra, fragment):
    assert main(["study", "model-c", *extra]) == 2
    err = capsys.readouterr().err
    assert err.startswith("geartrain: error: ") and fragment in err, err


def test_a_peak_force_of_a_train_without_bearings_is_refused(capsys):
    """A train with no body on a bearing has no bearing force: its peak_force would be a
    table of zeros (it was a reshape traceback, exit 1). The command refuses it by name
    before sampling; its modes are studied as asked."""
    from pathlib import Path

    path = Path(__file__).resolve().parent.parent / "examples/marine_double_reduction.toml"
    argv = ["study", str(path), "--vary", "zeta=uniform(0.01,0.03)", "--samples", "4",
            "--points", "50"]  # fmt: skip
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "geartrain: error: --outputs: train" in err and "no bearing forces" in err
    assert main([*argv, "--outputs", "mode1_hz", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    f1 = gt.load(path).modes().frequencies_hz
    mode1 = min(f for f in f1 if f > 0)
    # damping moves no natural frequency: every sample's is the train's own
    assert d["statistics"]["mode1_hz"]["mean"] == pytest.approx(mode1, rel=1e-12)
