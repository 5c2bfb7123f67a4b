"""Kinds a user declares: malformed declarations are refused when registered (or when
first derived) with a TypeError naming the kind; a kind's own inputs act; labels read a
deflection's direction from the kind, not from its name; a redefined kind never meets
another's generated code."""

import dataclasses

import numpy as np
import pytest
import tie_rod
import torsion_support

import geartrain as gt
from geartrain.analysis.labels import label_modes
from geartrain.components import Field, Param, Report, register, unregister

BASE = torsion_support.TORSION_SUPPORT


def variant(**changes):
    return dataclasses.replace(BASE, **({"name": "probe", "file": None, "reports": {}} | changes))


@pytest.mark.parametrize(
    "changes, fragment",
    [
        (dict(params={"k": Param("stiffnes"), "c": Param("damping")}), "unknown field 'stiffnes'"),
        (dict(params={"k": Param("stiffness", end=5), "c": Param("damping")}), "end 5"),
        (dict(coords=(("theta",),)), "coords gives 1 tuples for 2 ends"),
        (dict(fields=(Field("stiffness", rule="big"), Field("damping", 0.0))), "rule 'big'"),
        (dict(fields=(Field("stiffness"), Field("damping", "ten"))), "default must be a finite"),
        (dict(fields=(Field("stiffness"), Field("name", 0.0))), "reserved"),
        (dict(fields=(Field("stiffness"), Field("stiffness", 1.0))), "duplicate field"),
        (dict(scale_tags={"s": ("nope",)}), "unknown fields ['nope']"),
        (dict(inputs={"kick": "nope"}), "unknown field 'nope'"),
        (dict(line_of_action="nope"), "line_of_action"),
        # families and planetary parts are open (a kind brings its own), but names
        (dict(family="axial load"), "family 'axial load' must be None or a name"),
        (dict(planetary=3), "planetary 3 must be None or a name"),
        (dict(roles={"kick": "ste"}), "roles: 'kick' is not one of its inputs"),
        (dict(inputs={"kick": None}, roles={"kick": ""}), "role of input 'kick' must be a name"),
        (dict(planetary="pin"), "planetary pin reads the planet angle"),
        (dict(reports={"torque": {None: Report("twist", quantity="energy")}}), "quantity"),
        (dict(reports={"shaft_torque": {None: Report("twist")}}), "already reported by kind"),
        (dict(file=gt.components.FileForm("meshes")), "section 'meshes' is taken"),
        (dict(ground_end=4), "ground_end 4"),
    ],
)
def test_malformed_declarations_are_refused_at_registration(changes, fragment):
    with pytest.raises(TypeError, match=r"component kind 'probe'") as info:
        register(variant(**changes))
    assert fragment in str(info.value)
    assert "probe" not in gt.components.KINDS


def _use(kind, what="modes"):
    register(kind, replace=True)
    try:
        t = gt.models.model_a()
        t.add_element(kind.name, "load", stiffness=3.0)
        return t.modes() if what == "modes" else t.assemble().K
    finally:
        unregister(kind.name)


@pytest.mark.parametrize(
    "energies, fragment",
    [
        (lambda s: (0, s.p["k"] * s.d["twist"] ** 2 / 2, 0), "must return (T, V, R, W)"),
        (lambda s: (0, s.p["kk"] * s.d["twist"] ** 2 / 2, 0, 0), "KeyError"),
        (lambda s: (0, s.p["k"] * s.d["twist"] ** 4, 0, 0), "not quadratic"),
        (lambda s: (0, s.p["k"] * s.end(0)["theta"] ** 2 / 2, 0, 0), "through the deflections"),
    ],
)
def test_bad_energies_name_the_kind(energies, fragment):
    with pytest.raises(TypeError, match="component kind 'probe'") as info:
        _use(variant(energies=energies))
    assert fragment in str(info.value)


def test_a_nonlinear_deflection_is_refused():
    import sympy as sp

    kind = variant(deflections=lambda s: {"twist": sp.sin(s.end(0)["theta"])})
    with pytest.raises(TypeError, match="component kind 'probe'.*not linear"):
        _use(kind)


def test_a_negative_stiffness_is_an_error_not_a_rigid_mode():
    kind = variant(energies=lambda s: (0, -s.p["k"] * s.d["twist"] ** 2 / 2, 0, 0))
    with pytest.raises(gt.TopologyError, match="not positive semidefinite"):
        _use(kind)


def test_two_lambdas_in_one_file_keep_their_own_code():
    """Fingerprints include the code object: two lambdas of one file (same name
    '<lambda>', same file bytes) give their own matrices."""
    soft = variant(energies=lambda s: (0, s.p["k"] * s.d["twist"] ** 2 / 2, 0, 0))
    stiff = variant(energies=lambda s: (0, 100 * s.p["k"] * s.d["twist"] ** 2 / 2, 0, 0))
    base = gt.models.model_a().assemble().K
    added_soft, added_stiff = _use(soft, "K") - base, _use(stiff, "K") - base
    np.testing.assert_allclose(added_stiff, 100 * added_soft, rtol=1e-14)
    assert np.abs(added_soft).max() == pytest.approx(3.0)


@pytest.fixture
def rod():
    tie_rod.install()
    yield
    tie_rod.uninstall()


def rod_train(k1=2e8, k2=3e8, k=5e7, runout=2e-6):
    t = gt.GearTrain("rod")
    t.add_gear("a", mass=1.5, inertia=1e-3, base_radius=0.05, bearing=(k1, k1))
    t.add_gear("b", mass=0.8, inertia=4e-4, base_radius=0.03, bearing=(k2, k2))
    t.add_element("tie_rod", "a", "b", rate=k, runout=runout)
    t.add_shaft("a", stiffness=500.0)
    t.add_shaft("b", stiffness=300.0)
    return t


def test_a_kinds_own_input_acts_with_its_default_amplitude(rod):
    """Below every resonance the rod's runout e strains three springs in series:
    the rod force is -e / (1/k + 1/k1 + 1/k2) (a closed form, to (f/f_n)^2)."""
    k1, k2, k, e = 2e8, 3e8, 5e7, 2e-6
    t = rod_train(k1, k2, k, e)
    quiet = gt.Excitation(ste=False, friction=False)
    r = gt.frf(t, [0.5], excitation=quiet, damping=0.001)
    force = r.output("tie_force", "a~b")[0]
    assert force.real == pytest.approx(-e / (1 / k + 1 / k1 + 1 / k2), rel=1e-6)
    # an explicit amplitude for the channel overrides the field's
    doubled = gt.Excitation(ste=False, friction=False, inputs={("a~b", "runout"): 2 * e})
    r2 = gt.frf(t, [0.5], excitation=doubled, damping=0.001)
    assert r2.output("tie_force", "a~b")[0] == pytest.approx(2 * force, rel=1e-9)
    with pytest.raises(gt.TopologyError, match="no input channel"):
        gt.frf(t, [0.5], excitation=gt.Excitation(inputs={("a~b", "nope"): 1.0}))
    c = gt.HarmonicAnalysis(t).response([0.5], quiet, contributions=True)
    np.testing.assert_allclose(
        c.contribution("tie_rod", "a~b", "runout")[:, c.outputs.index(("tie_force", "a~b", None))],
        c.output("tie_force", "a~b"),
        rtol=1e-12,
    )


def test_labels_read_the_direction_from_the_deflection(rod):
    """The rod's deflection is named 'stretch' and moves x only: every bending mode is
    labelled x exactly when its kinetic energy is in the x DOFs (no shared line of
    action here, so the global axis names it)."""
    t = rod_train()
    labels = label_modes(t)
    m = t.modes()
    x = [m.dofs.index(d) for d in ("a.x", "b.x")]
    bending = [(r, lb) for r, lb in enumerate(labels) if lb.family == "bending"]
    assert len(bending) == 4  # a and b, in x and in y
    for r, lb in bending:
        in_x = m.participation[x, r].sum() > 0.5
        assert lb.direction == ("x" if in_x else "y"), (r, lb)


def _rod_of(kind, runout=2e-6):
    """rod_train's bodies and springs, joined by a rod of ``kind``."""
    t = gt.GearTrain("rod")
    t.add_gear("a", mass=1.5, inertia=1e-3, base_radius=0.05, bearing=(2e8, 2e8))
    t.add_gear("b", mass=0.8, inertia=4e-4, base_radius=0.03, bearing=(3e8, 3e8))
    t.add_element(kind.name, "a", "b", rate=5e7, runout=runout)
    t.add_shaft("a", stiffness=500.0)
    t.add_shaft("b", stiffness=300.0)
    return t


def _rod_force(kind, excitation):
    register(kind, replace=True)
    try:
        r = gt.frf(_rod_of(kind), [0.5], excitation=excitation, damping=0.001)
        return r.output("tie_force", "a~b")[0]
    finally:
        unregister(kind.name)


def test_an_input_plays_the_role_its_kind_declares_not_its_name():
    """Roles come from Kind.roles: the rod's runout given the role "ste" is switched off
    by Excitation(ste=False) and set by ste=; the same input renamed "ste" without a
    role acts with its default amplitude whatever ste= says (the rod force of its own
    runout, test above)."""
    e = 2e-6
    quiet = gt.Excitation(ste=False, friction=False)
    own = _rod_force(tie_rod.TIE_ROD, quiet)
    assert own.real == pytest.approx(-e / (1 / 5e7 + 1 / 2e8 + 1 / 3e8), rel=1e-6)
    as_ste = dataclasses.replace(tie_rod.TIE_ROD, name="rod_ste", roles={"runout": "ste"})
    with pytest.warns(gt.GearTrainWarning, match="no excitation acts"):
        assert _rod_force(as_ste, quiet) == 0
    assert _rod_force(as_ste, gt.Excitation(friction=False)) == pytest.approx(own, rel=1e-12)
    doubled = gt.Excitation(ste=2 * e, friction=False)
    assert _rod_force(as_ste, doubled) == pytest.approx(2 * own, rel=1e-12)

    def named_ste(s):
        k, c, u, du = s.p["k"], s.p["c"], s.u["ste"], s.du["ste"]
        V = k * (s.d["stretch"] - u) ** 2 / 2
        return 0, V, c * (s.dd["stretch"] - du) ** 2 / 2, 0

    no_role = dataclasses.replace(
        tie_rod.TIE_ROD, name="rod_named", inputs={"ste": "runout"}, energies=named_ste
    )
    assert _rod_force(no_role, quiet) == pytest.approx(own, rel=1e-12)
    assert _rod_force(no_role, doubled) == pytest.approx(own, rel=1e-12)
