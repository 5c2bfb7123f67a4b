"""Symbolic model and LaTeX: equal to the numeric path, and printable."""

import re
import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp
from randomtrains import random_train

import geartrain as gt
from geartrain.numeric.assembly import assemble
from geartrain.numeric.channels import build_channels
from geartrain.numeric.symbolic import symbolic_model
from geartrain.views.latex import to_latex

TRAINS = [gt.models.model_a, gt.models.model_b, gt.models.model_c] + [
    (lambda s=s: random_train(s)) for s in range(8)
]


@pytest.mark.parametrize("build", TRAINS)
def test_substituted_symbolic_matrices_equal_numeric(build):
    t = build()
    num = symbolic_model(t, symbolic_angles=True).numeric()
    s = assemble(t)
    ch = build_channels(s.groups, s.dofs)
    u = gt.Excitation().amplitudes(ch.inputs, ch.defaults, np.array([1.0]))[0].real
    F = ch.G @ u
    for name, ref in (("M", s.M), ("K", s.K), ("C", s.C), ("F", F[:, None])):
        scale = max(np.abs(ref).max(), 1e-300)
        assert np.abs(num[name] - ref).max() <= 1e-12 * scale, name


def test_symbols_are_named_from_the_train_and_map_back():
    m = symbolic_model(gt.models.model_a())
    k = m.symbol("p1-g1", "stiffness")
    assert str(k) == "k_m[p1-g1]" and m.parameters[k] == ("p1-g1", "stiffness")
    assert m.values[k] == 2.77e6
    assert m.latex_names[m.symbol("p1", "bearing.kx")] == r"k_{x,\mathrm{p1}}"
    assert len(set(map(str, m.parameters))) == len(m.parameters)  # collision-free


def test_gear_pair_without_bearings_has_rank_one_stiffness():
    t = gt.GearTrain()
    t.add_gear("p", mass=1, inertia=1, base_radius=1)
    t.add_gear("g", mass=1, inertia=1, base_radius=1)
    t.add_mesh("p", "g", stiffness=1)
    with pytest.warns(gt.GearTrainWarning):
        m = symbolic_model(t)
    assert m.K.rank() == 1


@pytest.mark.filterwarnings("ignore:.*unlikely values:geartrain.errors.GearTrainWarning")
def test_closed_form_eigenvalue_of_torsional_pair():
    t = gt.GearTrain()
    t.add_gear("p", mass=1, inertia=2e-3, base_radius=0.03, bearing="rigid")
    t.add_gear("g", mass=1, inertia=9e-3, base_radius=0.05, bearing="rigid")
    t.add_mesh("p", "g", stiffness=3e8)
    m = symbolic_model(t)
    roots = m.eigenvalues()
    k, rp, rg = (
        m.symbol("p-g", "stiffness"),
        m.symbol("p", "base_radius"),
        m.symbol("g", "base_radius"),
    )
    jp, jg = m.symbol("p", "inertia"), m.symbol("g", "inertia")
    assert 0 in roots
    (nonzero,) = [r for r in roots if r != 0]
    assert sp.simplify(nonzero - k * (rp**2 / jp + rg**2 / jg)) == 0
    numeric = float(nonzero.xreplace(m.values))
    assert numeric == pytest.approx(t.modes().omega2[-1], rel=1e-12)


def test_keep_some_parameters_symbolic():
    m = symbolic_model(gt.models.model_a())
    k = m.symbol("p1-g1", "stiffness")
    K = m.substitute(keep=[k])["K"]
    assert K.free_symbols == {k}
    assert float(K[1, 1].subs(k, 2.77e6)) == pytest.approx(2.77e6 + 82e4)


def _structure_ok(tex, n_dof):
    for env in ("equation*", "bmatrix", "smallmatrix", "document"):
        assert tex.count(f"\\begin{{{env}}}") == tex.count(f"\\end{{{env}}}"), env
    assert tex.count("{") == tex.count("}")
    for body in re.findall(r"\\begin\{(?:bmatrix|smallmatrix)\}\n(.*?)\n\\end", tex, re.S):
        assert body.count("\\\\\n") + 1 == n_dof  # one row per DOF


@pytest.mark.parametrize("style", ["bmatrix", "small"])
@pytest.mark.parametrize("zeros", ["0", "blank"])
def test_model_c_latex_structure(style, zeros):
    t = gt.models.model_c()
    tex = to_latex(symbolic_model(t), style=style, zeros=zeros, split=7, standalone=True)
    _structure_ok(tex, 14)
    assert tex.count("\\mathbf{K}_{:,") == 2  # two column blocks


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="no LaTeX engine installed")
def test_model_c_latex_compiles(tmp_path):
    tex = to_latex(symbolic_model(gt.models.model_c()), style="small", split=7, standalone=True)
    (tmp_path / "c.tex").write_text(tex)
    out = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "c.tex"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stdout[-2000:]
    assert (tmp_path / "c.pdf").stat().st_size > 10_000


def test_fifty_gear_chain_symbolic_model():
    """Built for any size (its time is measured in benchmarks/bench_symbolic.py)."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
    from chains import chain

    m = symbolic_model(chain(50))
    assert m.K.shape == (152, 152) and m.F.shape == (152, 1)
    assert len([p for p in m.parameters.values() if p[1] == "stiffness"]) == 49 + 2


def test_cli_latex(tmp_path, capsys):
    from geartrain.cli import main

    assert main(["latex", "model-a", "--matrix", "K"]) == 0
    assert "k_{m,\\mathrm{p1-g1}}" in capsys.readouterr().out
    out = tmp_path / "a.tex"
    assert main(["latex", "model-a", "--standalone", "-o", str(out)]) == 0
    _structure_ok(out.read_text(), 8)


def test_mesh_angles_are_symbols_in_the_latex():
    """An angled mesh prints cos(psi), not cos(7 pi / 18); an angle of 0 stays out of
    sight (cos 0 = 1), as in the thesis models."""
    t = gt.GearTrain()
    t.add_gear("p", mass=1, inertia=1e-3, base_radius=0.03, bearing=(1e8, 1e8))
    t.add_gear("g", mass=2, inertia=4e-3, base_radius=0.05, bearing=(1e8, 1e8))
    t.add_mesh("p", "g", stiffness=3e8, angle=70.0)
    m = symbolic_model(t)
    psi = m.symbol("p-g", "angle")
    assert m.parameters[psi] == ("p-g", "angle") and m.values[psi] == pytest.approx(
        np.radians(70.0), rel=1e-15
    )
    tex = to_latex(m, "K")
    assert "\\psi_{\\mathrm{p-g}}" in tex and "\\pi" not in tex
    np.testing.assert_allclose(m.numeric()["K"], assemble(t).K, rtol=1e-13, atol=1e-3)
    assert "psi" not in str(symbolic_model(gt.models.model_a()).K.free_symbols)
