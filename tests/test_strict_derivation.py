"""Every energy of a kind may be written through its deflections: ``T`` and ``W`` get
them substituted like ``V`` and ``R`` (geartrain/numeric/derive.py). Each energy is
written both ways (through a deflection, and on the coordinates) and gives the same
matrices, loads and FRF; the FRF is also checked against a second model of the same
physics made of built-in kinds (a body torque, a heavier inertia). What an energy may
not depend on is refused when the kind is derived, naming the energy and the symbol."""

import dataclasses

import numpy as np
import pytest
import torsion_support

import geartrain as gt
from geartrain.components import Field, Param, register, unregister
from geartrain.numeric.derive import symbolic

BASE = torsion_support.TORSION_SUPPORT
K_SUPPORT = 3.5  # lbf in / rad, as in test_new_kind.py
KICK = 0.25  # lbf in: the default amplitude of the kind's own torque input
J_ADDED = 4e-4  # lbf in s^2 / rad, of the order of Model A's inertias
GRID = (10, 20000, 300)


def _twist_work(s):
    """The kick's work on the twist, written through the deflection."""
    T, V, R, _ = BASE.energies(s)
    return T, V, R, s.u["kick"] * s.d["twist"]


def _coordinate_work(s):
    T, V, R, _ = BASE.energies(s)
    return T, V, R, s.u["kick"] * (s.end(0)["theta"] - s.end(1)["theta"])


def _twist_inertia(s):
    """A flywheel on the twist: its kinetic energy through the deflection's rate."""
    _, V, R, W = BASE.energies(s)
    return s.p["J"] * s.dd["twist"] ** 2 / 2, V, R, W


def _coordinate_inertia(s):
    _, V, R, W = BASE.energies(s)
    dtwist = s.v["theta_body"] - s.v["theta_to"]
    return s.p["J"] * dtwist**2 / 2, V, R, W


def kicked(name, energies):
    return dataclasses.replace(
        BASE,
        name=name,
        fields=BASE.fields + (Field("kick", KICK, "any", "torque"),),
        inputs={"kick": "kick"},
        energies=energies,
        file=None,
        reports={},
    )


def flywheel(name, energies):
    return dataclasses.replace(
        BASE,
        name=name,
        fields=BASE.fields + (Field("inertia", 0.0, "massless", "inertia"),),
        params=dict(BASE.params) | {"J": Param("inertia")},
        energies=energies,
        file=None,
        reports={},
    )


@pytest.fixture
def kinds():
    made = {
        "kick_d": kicked("kick_d", _twist_work),
        "kick_q": kicked("kick_q", _coordinate_work),
        "fly_d": flywheel("fly_d", _twist_inertia),
        "fly_q": flywheel("fly_q", _coordinate_inertia),
    }
    for k in made.values():
        register(k)
    yield made
    for name in made:
        unregister(name)


def _matrices(kind):
    return {k: np.array(v.tolist(), dtype=object) for k, v in symbolic(kind).matrices.items()}


def _same_matrices(a, b):
    ma, mb = _matrices(a), _matrices(b)
    assert ma.keys() == mb.keys()
    for name in ma:
        assert ma[name].shape == mb[name].shape, name
        assert all(x.equals(y) for x, y in zip(ma[name].flat, mb[name].flat)), name


def test_load_work_through_a_deflection_is_the_coordinate_form(kinds):
    _same_matrices(kinds["kick_d"], kinds["kick_q"])
    B_W = symbolic(kinds["kick_d"]).matrices["B_W"]
    assert list(B_W) == [1, -1]  # the kick turns the body against its other end: not lost


def test_kinetic_energy_through_a_deflection_rate_is_the_coordinate_form(kinds):
    _same_matrices(kinds["fly_d"], kinds["fly_q"])
    J = symbolic(kinds["fly_d"]).symbols.p["J"]
    assert symbolic(kinds["fly_d"]).matrices["M"].tolist() == [[J, -J], [-J, J]]


def _with(kind, **fields):
    t = gt.models.model_a()
    t.add_element(kind, "load", stiffness=K_SUPPORT, **fields)
    return t


def test_a_load_written_through_a_deflection_drives_the_frf(kinds):
    """The kick, written either way, is a torque on ``load`` against ground: the same
    response as the built-in body torque of that amplitude on a train whose support
    has no input of its own."""
    quiet = dict(ste=False, friction=False)
    r_d = gt.frf(_with("kick_d"), GRID, excitation=gt.Excitation(**quiet))
    r_q = gt.frf(_with("kick_q"), GRID, excitation=gt.Excitation(**quiet))
    reference = _with("kick_q", kick=0.0)
    r_ref = gt.frf(reference, GRID, excitation=gt.Excitation(torque={"load": KICK}, **quiet))
    peak = np.abs(r_ref.values).max()
    assert peak > 0
    np.testing.assert_allclose(r_d.values, r_q.values, rtol=0, atol=1e-12 * peak)
    np.testing.assert_allclose(r_d.values, r_ref.values, rtol=0, atol=1e-12 * peak)


def test_a_kinetic_energy_written_through_a_deflection_rate_has_its_mass(kinds):
    """A flywheel on the twist to ground adds its inertia to ``load``: the modes and FRF
    of the same train with ``load``'s inertia raised by it (no flywheel)."""
    t_d, t_q = _with("fly_d", inertia=J_ADDED), _with("fly_q", inertia=J_ADDED)
    reference = _with("fly_q")
    reference.set("load", "inertia", reference.body("load")["inertia"] + J_ADDED)
    f = [t.modes().frequencies_hz for t in (t_d, t_q, reference)]
    np.testing.assert_allclose(f[0], f[1], rtol=1e-12)
    np.testing.assert_allclose(f[0], f[2], rtol=1e-12)
    assert f[0][0] < _with("fly_q").modes().frequencies_hz[0]  # heavier: lower
    r = [gt.frf(t, GRID) for t in (t_d, t_q, reference)]
    peak = np.abs(r[2].values).max()
    np.testing.assert_allclose(r[0].values, r[1].values, rtol=0, atol=1e-12 * peak)
    np.testing.assert_allclose(r[0].values, r[2].values, rtol=0, atol=1e-12 * peak)


def _derive(energies):
    kind = dataclasses.replace(
        BASE,
        name="probe",
        fields=BASE.fields + (Field("kick", KICK, "any", "torque"),),
        inputs={"kick": "kick"},
        energies=energies,
        file=None,
        reports={},
    )
    register(kind)
    try:
        return symbolic(kind)
    finally:
        unregister("probe")


@pytest.mark.parametrize(
    "energies, fragment",
    [
        # a kinetic energy of a deflection (not its rate) is a spring, not a mass
        (lambda s: (s.d["twist"] ** 2, 0, 0, 0), "kinetic energy T depends on the coordinate"),
        (lambda s: (s.q["theta_body"] ** 2, 0, 0, 0), "coordinate 'theta_body'"),
        (lambda s: (0, 0, 0, s.u["kick"] * s.dd["twist"]), "load work W depends on the velocity"),
        (lambda s: (0, 0, 0, s.d["twist"] ** 2), "load work W is not linear"),
        (lambda s: (0, 0, s.d["twist"] ** 2, 0), "dissipation R depends on the coordinate"),
        (lambda s: (0, s.p["k"] * s.d["twist"] * s.v["theta_body"], 0, 0), "potential energy V"),
        (lambda s: (s.du["kick"] ** 2, 0, 0, 0), "input rate 'kick'"),
    ],
)
def test_an_energy_depending_on_what_it_may_not_is_refused(energies, fragment):
    with pytest.raises(TypeError, match="component kind 'probe'") as info:
        _derive(energies)
    assert fragment in str(info.value)


def test_a_foreign_symbol_is_refused_by_name():
    import sympy as sp

    k = sp.Symbol("k_support")
    message = "potential energy V depends on the symbol 'k_support', none of the kind's"
    with pytest.raises(TypeError, match=message):
        _derive(lambda s: (0, k * s.d["twist"] ** 2 / 2, 0, 0))


def test_the_refusal_names_the_deflection_it_came_through():
    with pytest.raises(TypeError, match=r"through its deflection 'twist'"):
        _derive(lambda s: (s.d["twist"] ** 2, 0, 0, 0))
