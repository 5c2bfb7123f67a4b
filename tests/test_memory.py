"""Scale honesty (issue 11): requests are sized before solving, refused up front when
they cannot fit, and streamed in slices where they can, with the same numbers."""

import os
import subprocess
import sys

import numpy as np
import pytest

import geartrain as gt
import geartrain.analysis.harmonic as harmonic
import geartrain.analysis.study as study
from geartrain.quantities import memory


@pytest.mark.parametrize(
    "text, value", [("4G", 4 * 2**30), ("500M", 500 * 2**20), ("123", 123), ("2gb", 2 * 2**30)]
)
def test_limit_from_the_environment(monkeypatch, text, value):
    monkeypatch.setenv("GEARTRAIN_MEMORY_LIMIT", text)
    assert memory.limit() == value


@pytest.mark.parametrize("text", ["lots", "-1G", "0"])
def test_bad_limit_is_named(monkeypatch, text):
    monkeypatch.setenv("GEARTRAIN_MEMORY_LIMIT", text)
    with pytest.raises(gt.ParameterError, match="GEARTRAIN_MEMORY_LIMIT"):
        memory.limit()


def test_modes_refused_before_assembly(monkeypatch):
    monkeypatch.setenv("GEARTRAIN_MEMORY_LIMIT", "1M")
    t = gt.models.model_a()
    for i in range(200):
        t.add_inertia(f"i{i}", inertia=1e-3)
        t.add_shaft("load" if i == 0 else f"i{i - 1}", f"i{i}", stiffness=10.0)
    with pytest.raises(gt.ResourceError, match=r"208 DOFs would take about .* MiB.*rigid bearing"):
        t.modes()


def test_study_keeping_every_response_is_refused_up_front(monkeypatch):
    """100,000 cases at 2,000 points: refused with the figure and the ways out before a
    single case is solved."""
    monkeypatch.setenv("GEARTRAIN_MEMORY_LIMIT", "4G")

    def never(payload):
        raise AssertionError("a chunk was solved before the memory check")

    monkeypatch.setattr(study, "_run_chunk", never)
    cases = {f"c{i}": {"friction": 0.01 + 1e-7 * i} for i in range(100_000)}
    s = gt.Study(gt.models.model_c(), cases)
    with pytest.raises(gt.ResourceError, match=r"100000 cases .*reduce=.*outputs="):
        s.run((10, 20000, 2000))


def test_response_refused_with_the_way_out(monkeypatch):
    a = gt.HarmonicAnalysis(gt.models.model_c())
    monkeypatch.setenv("GEARTRAIN_MEMORY_LIMIT", "1M")
    with pytest.raises(gt.ResourceError, match="fewer outputs"):
        a.response((10, 20000, 20000))


def test_cli_reports_a_resource_error(tmp_path):
    env = {**os.environ, "GEARTRAIN_MEMORY_LIMIT": "1K"}
    p = subprocess.run(
        [sys.executable, "-m", "geartrain", "modes", "model-c"],
        capture_output=True,
        text=True,
        env=env,
    )
    assert p.returncode == 2
    assert p.stderr.startswith("geartrain: error: the dense matrices of 14 DOFs")
    assert "Traceback" not in p.stderr


def test_sliced_outputs_and_direct_chunks_give_the_same_numbers(monkeypatch):
    t = gt.models.model_c()
    grid = (10, 20000, 300)
    whole = gt.frf(t, grid)
    direct = gt.frf(t, grid, method="direct")
    monkeypatch.setattr(harmonic, "MODAL_OUT_BYTES", 1)  # one output per slice
    monkeypatch.setattr(harmonic, "DIRECT_BYTES", 1)  # one frequency per solve
    peak = np.abs(whole.values).max()  # BLAS may block a narrower product otherwise
    np.testing.assert_allclose(gt.frf(t, grid).values, whole.values, rtol=0, atol=1e-14 * peak)
    np.testing.assert_allclose(
        gt.frf(t, grid, method="direct").values,
        direct.values,
        rtol=0,
        atol=1e-12 * np.abs(direct.values).max(),
    )
