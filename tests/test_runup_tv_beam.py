"""Beam outputs in the time-varying run-up (``gt.runup(..., time_varying=True,
outputs=[...])``): a shaft's stress resultants per order against speed from the
periodic state of the varying mesh.

Independent sources: with a constant mesh stiffness, the constant-stiffness run-up
(the frequency response at every speed, another solver); with a varying one,
``gt.periodic`` solved at one speed on its own (its own truncation), and the beam's
axial force and torque written out from the DOF harmonics (``N = EA / L (w_b - w_a)``,
``T = G J / L (theta_b - theta_a)``, elastic only under modal damping)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
BEAM_KINDS = ("beam_shear", "beam_moment", "beam_axial", "beam_torque")
RPM = np.array([800.0, 2500.0, 4000.0])
ZETA = 0.02
E, G, RHO = 211e9, 81.2e9, 7810.0
SPANS = {"a": (0.30, 0.045), "b": (0.36, 0.055)}  # length, outer diameter (m)
VARIATION = {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.5}


def helical_pair(variation=None, elements: int = 2) -> gt.GearTrain:
    """A helical pair (15 degrees, 21 / 67 teeth) at mid-span of two beam shafts of
    ``elements`` (even) elements each, between ball-bearing-like supports at their ends
    (50 DOFs with 2), driven by a motor through a torsional coupling: the mesh
    frequency is one line."""
    t = gt.GearTrain("helical pair on beam shafts", dimension="3d")
    steel = {"youngs_modulus": E, "shear_modulus": G, "density": RHO}
    for name, (length, dia) in SPANS.items():
        sec = {"length": length / elements, "outer_diameter": dia}
        t.add_beam(name, material=steel, sections=[sec] * elements)
    beta = np.radians(15.0)
    centre = 3e-3 * (21 + 67) / (2 * np.cos(beta))
    for g, z, helix, pos, node in (
        ("p", 21, 15.0, [0.0, 0.0], f"a.n{elements // 2}"),
        ("w", 67, -15.0, [centre, 0.0], f"b.n{elements // 2}"),
    ):
        t.add_gear(g, teeth=z, module=3e-3, helix_angle=helix, face_width=0.04, bore=0.04,
                   position=pos)  # fmt: skip
        t.place(g, node)
    more = {} if variation is None else {"variation": variation}
    t.add_mesh("p", "w", stiffness="iso6336", ste=2e-6, damping=0.0, **more)
    support = {"kx": 4e8, "ky": 4e8, "kz": 2e8, "ktx": 1e5, "kty": 1e5}
    for s in SPANS:
        for end in (0, elements):
            t.add_bearing(f"{s}.n{end}", name=f"{s}{end}", **support)
    t.add_inertia("motor", inertia=0.05)
    t.add_inertia("load", inertia=4.0)
    t.add_shaft("motor", "a.n0", stiffness=2.0e4)
    t.add_shaft(f"b.n{elements}", "load", stiffness=3.0e5)
    return t


@pytest.fixture(scope="module")
def constant():
    return helical_pair()


@pytest.fixture(scope="module")
def varying():
    return helical_pair(VARIATION)


def test_constant_stiffness_gives_the_constant_runups_beam_outputs(constant):
    """No variation: every component's beam phasors, amplitudes, per-order curves,
    totals and parts equal the constant-stiffness run-up's (1e-10), at every speed and
    order."""
    kw = dict(input="a", rpm=RPM, orders=(1, 2, 3), damping=ZETA, outputs=BEAM_KINDS)
    lti = gt.runup(constant, **kw)
    tv = gt.runup(constant, **kw, time_varying=True)
    assert [c.name for c in tv.components] == [c.name for c in lti.components]
    for a, b in zip(lti.components, tv.components):
        assert set(b.beam_phasors) == set(a.beam_phasors) and a.beam_phasors
        for o, v in a.beam_phasors.items():
            top = max(np.max(np.abs(w)) for p, w in a.beam_phasors.items() if p[0] == o[0])
            assert top > 0
            assert np.max(np.abs(b.beam_phasors[o] - v)) <= 1e-10 * top, (a.name, o)
        for key, v in a.beam_output.items():
            np.testing.assert_allclose(b.beam_output[key], v, rtol=1e-10, atol=1e-10 * v.max())
    assert set(tv.beam_outputs) == set(BEAM_KINDS)
    for kind, per in lti.beam_outputs.items():
        assert set(tv.beam_outputs[kind]) == set(per) == {"a.e0", "a.e1", "b.e0", "b.e1"}
        for e, curves in per.items():
            for k, v in curves.items():
                np.testing.assert_allclose(tv.beam_outputs[kind][e][k], v, rtol=1e-10)
    for kind, per in lti.beam_parts.items():
        for e, parts in per.items():
            for p, v in parts.items():
                np.testing.assert_allclose(tv.beam_parts[kind][e][p], v, rtol=1e-10)
    # the forces too, as before
    np.testing.assert_allclose(
        tv.mesh_force["p-w"]["total"], lti.mesh_force["p-w"]["total"], rtol=1e-10
    )


def _dof_line(p, dof, j):
    """The line ``j`` of one DOF's displacement in ``gt.periodic``'s result."""
    node, _, coord = dof.rpartition(".")
    col = p.outputs.index(("displacement", node, coord))
    return p.spectrum.values[j, col]


def test_varying_stiffness_beam_outputs_equal_the_periodic_state_at_each_speed(varying):
    """With the varying stiffness: each component's beam phasors at each speed = the
    line of ``gt.periodic`` at that speed (every output kind), and the axial force and
    torque = the element's own stiffness (EA / L, GJ / L) times the DOF harmonics."""
    r = gt.runup(
        varying, input="a", rpm=RPM, orders=(1, 2), damping=ZETA, outputs=BEAM_KINDS,
        time_varying=True,
    )  # fmt: skip
    lti = gt.runup(varying, input="a", rpm=RPM, orders=(1, 2), damping=ZETA, outputs=BEAM_KINDS)
    excitation = {1: gt.Excitation(), 2: gt.Excitation()}
    dofs = [f"displacement:{s}.n{k}" for s in SPANS for k in range(3)]
    for i, n in enumerate(RPM):
        p = gt.periodic(varying, "a", n, damping=ZETA, excitation=excitation, orders=2,
                        outputs=[*BEAM_KINDS, *dofs])  # fmt: skip
        for comp in r.components:
            j = p.line(comp.order * p.fundamental_hz)
            assert p.frequency_hz[j] == pytest.approx(comp.frequency_hz[i], rel=1e-12)
            for o, v in comp.beam_phasors.items():
                ref = p.spectrum.values[j, p.outputs.index(o)]
                top = max(
                    abs(p.spectrum.values[j, c]) for c, q in enumerate(p.outputs) if q[0] == o[0]
                )
                assert top > 0
                assert abs(v[i] - ref) <= 1e-8 * top, (comp.name, n, o)
            for s, (length, dia) in SPANS.items():
                area, polar = np.pi * dia**2 / 4, np.pi * dia**4 / 32
                for k in (0, 1):
                    el, a, b = f"{s}.e{k}", f"{s}.n{k}", f"{s}.n{k + 1}"
                    axial = (
                        E
                        * area
                        / (length / 2)
                        * (_dof_line(p, f"{b}.z", j) - _dof_line(p, f"{a}.z", j))
                    )
                    twist = (
                        G
                        * polar
                        / (length / 2)
                        * (_dof_line(p, f"{b}.theta", j) - _dof_line(p, f"{a}.theta", j))
                    )
                    got = comp.beam_phasors
                    assert abs(got[("beam_axial", el, None)][i] - axial) <= 1e-8 * abs(axial)
                    assert abs(got[("beam_torque", el, None)][i] - twist) <= 1e-8 * abs(twist)
    # the variation moves the moments (its sidebands feed each order)
    m_tv = r.beam_outputs["beam_moment"]["b.e0"][1]
    m_lti = lti.beam_outputs["beam_moment"]["b.e0"][1]
    assert np.all(m_tv > 0)
    assert not np.allclose(m_tv, m_lti, rtol=1e-3)


def test_the_cli_gives_the_same_beam_outputs(varying, tmp_path, capsys):
    from geartrain.cli import main

    path = tmp_path / "pair.toml"
    path.write_text(gt.dumps(varying))
    args = ["runup", str(path), "--input", "a", "--rpm", "800:4000:3", "--orders", "1,2",
            "--damping", str(ZETA), "--time-varying", "--json"]  # fmt: skip
    assert main([*args, "--outputs", "beam_moment:b.e0, beam_axial"]) in (0, None)
    d = json.loads(capsys.readouterr().out)
    ref = gt.runup(
        varying, input="a", rpm=gt.Sweep(800, 4000, 3), orders=(1, 2), damping=ZETA,
        outputs=["beam_moment:b.e0"], time_varying=True,
    )  # fmt: skip
    np.testing.assert_allclose(
        d["beam_moment"]["b.e0"]["total"],
        ref.beam_outputs["beam_moment"]["b.e0"]["total"],
        rtol=1e-12,
    )
    assert set(d["beam_moment"]["b.e0"]) == {"1", "2", "total", "x", "y", "magnitude"}
    assert set(d["beam_axial"]) == {"a.e0", "a.e1", "b.e0", "b.e1"}
    assert d["units"]["beam_moment"].startswith("torque")


def test_bad_requests_are_still_refused_naming_the_field(varying):
    planar = gt.load(EXAMPLES / "spur_pair_varying.toml")
    inp = next(iter(planar.bodies))
    with pytest.raises(gt.ParameterError, match=r"'beam_moment'.*is planar"):
        gt.runup(planar, input=inp, rpm=[1000.0], outputs=["beam_moment"], time_varying=True)
    with pytest.raises(gt.TopologyError, match=r"no beam_moment for 's\.e9'"):
        gt.runup(varying, input="a", rpm=[1000.0], outputs=["beam_moment:s.e9"], time_varying=True)
    with pytest.raises(gt.ParameterError, match=r"not 'mesh_force'"):
        gt.runup(varying, input="a", rpm=[1000.0], outputs=["mesh_force"], time_varying=True)
    # the periodic state takes the spinning rotors' gyroscopic terms at sense +1 only
    with pytest.raises(gt.ParameterError, match=r"sense = -1"):
        gt.runup(varying, input="a", rpm=[1000.0], time_varying=True, sense=-1)
    # the refusals time_varying keeps: a turning carrier (planar and 3-D)
    wind = gt.load(EXAMPLES / "wind_turbine.toml")
    with pytest.raises(gt.ParameterError, match="turning carrier"):
        gt.runup(wind, input="rotor", rpm=gt.Sweep(5, 20, 3), time_varying=True)
    # a 3-D set whose carrier turns (its rotors spin as well: the carrier is refused)
    spun = gt.load(EXAMPLES / "helical_planetary_3d.toml")
    for body, z in (("s1.sun", 24), ("s1.ring", 72), ("s1.p1", 24), ("s1.p2", 24), ("s1.p3", 24)):
        spun.set(body, "teeth", z)
    gt.runup(spun, input="s1.sun", rpm=[1000.0])  # accepted at constant stiffness
    with pytest.raises(gt.ParameterError, match="turning carrier"):
        gt.runup(spun, input="s1.sun", rpm=[1000.0], time_varying=True)
    # (housings stay refused: tests/test_coupling.py)
