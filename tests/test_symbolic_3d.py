"""The symbolic model and LaTeX of 3-D trains (issue 27): the same 3-D element energies
as the numeric assembly, so the substituted matrices equal it (a second path: the
numeric code is generated and lambdified, the symbolic one assembled in sympy)."""

import tomllib

import numpy as np
import pytest

import geartrain as gt
from geartrain.model.trainfile import from_dict
from geartrain.numeric.assembly import assemble
from geartrain.numeric.channels import build_channels
from geartrain.numeric.symbolic import symbolic_model
from geartrain.views.latex import to_latex

#: 3-D bearings with axial, moment and coupling stiffness (and damping)
BEARINGS = {
    "gears": {"kx": 6e8, "ky": 7e8, "kz": 3e8, "ktx": 2e6, "kty": 2.5e6, "kxz": 1e6,
              "kytx": -2e5, "cx": 50.0, "ctx": 0.5},
}  # fmt: skip


def _three_d(path, **extra):
    doc = tomllib.loads(open(path).read())
    doc["dimension"] = "3d"
    for g in doc.get("gears", {}).values():
        if isinstance(g.get("bearing"), dict):
            g["bearing"] = {**g["bearing"], **BEARINGS["gears"]}
    doc.update(extra)
    return from_dict(doc, path)


def _helical():
    return _three_d("examples/helical_pair.toml")


def _internal():
    return _three_d("examples/internal_pair.toml")


def _compare(t):
    num = symbolic_model(t, symbolic_angles=True).numeric()
    s = assemble(t)
    ch = build_channels(s.groups, s.dofs)
    u = gt.Excitation().amplitudes(ch.inputs, ch.defaults, np.array([1.0]))[0].real
    F = ch.G @ u
    for name, ref in (("M", s.M), ("K", s.K), ("C", s.C), ("F", F[:, None])):
        scale = max(np.abs(ref).max(), 1e-300)
        assert np.abs(num[name] - ref).max() <= 1e-12 * scale, name
    return num, s


@pytest.mark.parametrize("build", [_helical, _internal])
def test_3d_symbolic_matrices_equal_the_numeric_assembly(build):
    t = build()
    assert t.dimension == "3d"
    num, s = _compare(t)
    # the helical mesh couples axial and tilting motion (not a planar model padded)
    z = [i for i, d in enumerate(s.dofs) if d.endswith(".z")]
    assert np.abs(np.asarray(s.K)[np.ix_(z, z)]).max() > 0
    assert np.abs(num["K"][np.ix_(z, z)]).max() > 0


def test_3d_symbols_and_latex():
    t = _helical()
    m = symbolic_model(t)
    names = {str(p) for p in m.parameters}
    assert {"beta_b[pinion-wheel]", "k_z[pinion]", "k_xz[pinion]"} <= names
    # the DOF vector names the tilts theta_{x,body}; K prints the base helix angle
    assert "\\theta_{x,\\mathrm{pinion}}" in to_latex(m, "q")
    assert "\\beta" in to_latex(m, "K")
    assert to_latex(m, standalone=True).count("\\begin{document}") == 1


def test_cli_latex_of_a_3d_train_file(tmp_path, capsys):
    from geartrain.cli import main

    path = tmp_path / "pair3d.toml"
    path.write_text(gt.dumps(_helical()))
    assert main(["latex", str(path), "--matrix", "K"]) == 0
    out = capsys.readouterr().out
    assert "k_{m," in out and "k_{z," in out


@pytest.mark.slow
def test_beam_train_symbolic_matrices_equal_the_numeric_assembly():
    """A beam's symbolic derivation takes tens of seconds (once per process)."""
    t = gt.GearTrain("beam", dimension="3d")
    steel = {"youngs_modulus": 2.1e11, "shear_modulus": 8.1e10, "density": 7800.0}
    sections = [
        {"length": 0.4, "outer_diameter": 0.05},
        {"length": 0.3, "outer_diameter": 0.06, "inner_diameter": 0.02},
    ]
    t.add_beam("s", material=steel, sections=sections)
    t.add_bearing("s.n0", kx=1e6, ky=2e6, kz=1e7, ktx=10.0, kty=10.0)
    t.add_bearing("s.n2", kx=1e6, ky=1e6, name="b2")
    t.add_inertia("motor", inertia=0.1)
    t.add_shaft("motor", "s.n0", stiffness=1e4)
    _compare(t)
