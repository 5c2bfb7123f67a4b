"""Rotating carriers (issue 14, item 2): a planetary set analysed in its carrier's
turning frame.

The reference is Lin & Parker's gyroscopic model assembled here from
``../shared/spec/wave2.md`` §2: M and K from the mesh, pin, bearing and torsion vectors
(:func:`test_planetary.reference_matrices`, written from the same section), and the
turning-frame terms written out below from the spec, per body ``G_j = [[0, -2m, 0],
[2m, 0, 0], [0, 0, 0]]`` and ``K_Omega,j = diag(m, m, 0)``, in Lin & Parker's coordinates
(planets radial and tangential); its eigenvalues come from the general (non-Hermitian)
eigensolver of the first-order form, a second method beside geartrain's Hermitian one.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from test_planetary import (
    CENTRAL,
    build,
    lin_parker_1999,
    mode_types,
    random_parameters,
    reference_matrices,
    to_geartrain,
)

import geartrain as gt
from geartrain.errors import ParameterError
from geartrain.numeric.assembly import assemble
from geartrain.numeric.gyroscopic import RAD_PER_RPM, carrier_frame

SPEEDS_RPM = (0.0, 1500.0, 6000.0, 20000.0, -9000.0)


def reference_gyroscopic(p: dict) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """G and K_Omega of spec §2 (per unit carrier speed) in Lin & Parker's coordinates:
    every body's (x, y) or (zeta, eta) pair takes [[0, -2m], [2m, 0]] and diag(m, m);
    rotations u take nothing."""
    M, _, names = reference_matrices(p)
    at = {n: i for i, n in enumerate(names)}
    G, KO = np.zeros_like(M), np.zeros_like(M)
    bodies = list(CENTRAL) + [f"p{n + 1}" for n in range(len(p["psi"]))]
    for b in bodies:
        first, second = ("zeta", "eta") if b.startswith("p") else ("x", "y")
        i, j = at[f"{b}.{first}"], at[f"{b}.{second}"]
        m = M[i, i]
        G[i, j], G[j, i] = -2 * m, 2 * m
        KO[i, i] = KO[j, j] = m
    return G, KO, names


def turning(p: dict) -> dict:
    """Ground bearings isotropic (the turning frame refuses others; pins keep their own
    radial and tangential stiffnesses), and the sun and carrier free to turn (the ring
    on its torsional support holds)."""
    for j in CENTRAL:
        p[j]["ky"] = p[j]["kx"]
    p["sun"]["kth"] = p["carrier"]["kth"] = 0.0
    return p


def reference_frequencies(M, K, G, KO, omega):
    """Natural frequencies (rad/s, ascending) and eigenvalues of ``M q'' + omega G q' +
    (K - omega^2 KO) q = 0`` by the general eigensolver of the first-order form."""
    n = len(M)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ (K - omega**2 * KO), -omega * Minv @ G]])
    lam = np.linalg.eigvals(A)
    lam = lam[np.argsort(lam.imag)][n:]
    return np.sort(np.abs(lam.imag)), lam


def case(n_p: int, seed: int):
    p = turning(random_parameters(np.random.default_rng(seed), n_p, equally_spaced=True))
    t, built = build(p)
    M, K, names = reference_matrices(p)
    G, KO, _ = reference_gyroscopic(p)
    return p, t, built, (M, K, G, KO, names)


# ------------------------------------------------------------------ matrices, laws
@pytest.mark.parametrize("n_p", [3, 4])
def test_turning_frame_matrices_equal_the_spec(n_p):
    """geartrain's M, G and K_Omega, derived from the bodies' kinetic energy in a
    turning frame, against spec §2's, through the change of coordinates q_LP = T q."""
    p, t, built, (M, K, G, KO, names) = case(n_p, 4100 + n_p)
    system = assemble(t)
    frame = carrier_frame(t, system, input="s1.carrier")
    assert frame.carriers == {"s1.carrier": pytest.approx(1.0, abs=1e-12)}
    T = to_geartrain(p, names, t.dofs)
    for mine, ref in ((system.M, M), (system.K, K), (frame.G, G), (frame.K_Omega, KO)):
        want = T.T @ ref @ T
        assert np.abs(mine - want).max() <= 1e-10 * np.abs(want).max()


def test_gyroscopic_matrix_is_skew_and_centripetal_symmetric():
    """Laws: G is skew-symmetric (Coriolis forces do no work), K_Omega symmetric and
    positive semidefinite, with trace 2 x (mass of the set's translations)."""
    t = lin_parker_1999(5)
    system = assemble(t)
    frame = carrier_frame(t, system, input="s1.carrier")
    G, KO = frame.G, frame.K_Omega
    assert np.array_equal(G, -G.T) and np.any(G)
    assert np.array_equal(KO, KO.T)
    assert np.linalg.eigvalsh(KO).min() >= 0
    masses = sum(t.graph.nodes[b]["mass"] for b in t.bodies)
    assert np.trace(KO) == pytest.approx(2 * masses, rel=1e-14)
    # q'^T G q' = 0 for any velocity: no work done by the gyroscopic forces
    v = np.random.default_rng(0).normal(size=len(G))
    assert abs(v @ G @ v) <= 1e-12 * np.abs(G).max() * (v @ v)


# ------------------------------------------------------------------ eigenvalues
@pytest.mark.parametrize("n_p", [3, 4])
def test_modes_at_speed_equal_the_reference_model(n_p):
    p, t, built, (M, K, G, KO, names) = case(n_p, 4200 + n_p)
    for rpm in SPEEDS_RPM:
        m = gt.modes_at_speed(t, input="s1.carrier", rpm=rpm)
        want, lam = reference_frequencies(M, K, G, KO, rpm * RAD_PER_RPM)
        # the free rotation of the set (its rigid-body mode at rest): at 0 Hz, and
        # at speed divergent in this model (K_Omega softens the planets' path round the
        # pin circle, whose steady centrifugal preload the model leaves out), with the
        # reference's real eigenvalue as its growth rate
        assert m.n_rigid == 1 and m.omega[0] == 0 and want[0] <= 1e-6 * want[-1]
        sigma = lam.real[np.argmax(np.abs(lam.real))]
        # a defined sign: positive, the growing member of the pair (+-sigma)
        assert np.all(m.growth >= 0)
        assert abs(m.growth.max() - abs(sigma)) <= 1e-8 * abs(lam).max()
        # every other eigenvalue purely imaginary, the frequencies the reference's
        flexible = np.argsort(np.abs(lam.real))[:-1]
        assert np.abs(lam.real[flexible]).max() <= 1e-9 * np.abs(lam).max()
        np.testing.assert_allclose(m.omega[1:], want[1:], rtol=1e-10, atol=0)


def test_the_carrier_speed_follows_from_the_input():
    """Driven at the sun of examples/planetary_5.toml (ring held by its torsional
    support), the carrier turns at Z_s / (Z_s + Z_r) = 21 / 90 of the sun's speed
    (Willis): the modes are those with the carrier driven at that speed."""
    t = gt.load("examples/planetary_5.toml")
    by_sun = gt.modes_at_speed(t, input="s5.sun", rpm=9000.0)
    assert by_sun.carriers["s5.carrier"] == pytest.approx(9000.0 * 21 / 90, rel=1e-12)
    by_carrier = gt.modes_at_speed(t, input="s5.carrier", rpm=9000.0 * 21 / 90)
    np.testing.assert_allclose(by_sun.omega, by_carrier.omega, rtol=1e-12, atol=0)


def test_zero_speed_is_the_static_analysis_exactly():
    t = lin_parker_1999(4)
    rest = t.modes()
    m = t.modes(input="s1.carrier", rpm=0)
    assert np.array_equal(m.frequencies_hz, rest.frequencies_hz)
    assert np.array_equal(m.shapes, rest.shapes)
    assert np.array_equal(m.rigid, rest.rigid)
    assert m.direction == [""] * len(rest)


# ------------------------------------------------------------------ qualitative
def test_translational_pairs_split_rotational_and_planet_modes_do_not():
    """Lin & Parker's structure at speed (Cooley & Parker 2012): each degenerate
    translational pair splits into a forward and a backward whirl; rotational modes
    stay single with the central members only rotating, planet modes keep their
    multiplicity N - 3 with the central members still; every eigenvalue stays purely
    imaginary (below divergence)."""
    n_p = 4
    t = lin_parker_1999(n_p)
    rest = t.modes()
    types = mode_types(t, rest)
    m = t.modes(input="s1.carrier", rpm=8000)
    f0, f = rest.frequencies_hz, m.frequencies_hz
    # at speed, modes keep their types (central members' motion read from the shapes)
    index = {d: i for i, d in enumerate(t.dofs)}
    trans = [index[f"s1.{j}.{c}"] for j in CENTRAL for c in ("x", "y")]
    rot = [index[f"s1.{j}.theta"] for j in CENTRAL]
    diag = np.diagonal(m.M)

    def share(r, dofs):
        return float(np.sum(diag[dofs] * np.abs(m.shapes[dofs, r]) ** 2))

    speed_types = []
    for r in range(len(m)):
        tr, ro = share(r, trans), share(r, rot)
        speed_types.append(
            "P" if tr < 1e-9 and ro < 1e-9 else "R" if tr < 1e-9 else "T" if ro < 1e-9 else "?"
        )
    assert speed_types.count("T") == types.count("T") == 2 * 6
    assert speed_types.count("R") == types.count("R") == 6
    assert speed_types.count("P") == types.count("P") == 3 * (n_p - 3)
    tf0 = f0[[x == "T" for x in types]]
    tf = f[[x == "T" for x in speed_types]]
    # pairs at rest: equal to rounding
    assert np.all(np.abs(tf0[1::2] - tf0[0::2]) <= 1e-9 * tf0[1::2])
    # at speed: every pair split by more than 1 % of its frequency ...
    gaps = np.diff(tf)[0::2] / tf[1::2]
    assert np.all(gaps > 1e-3), gaps
    # ... into one forward and one backward whirl
    dirs = [d for d, x in zip(m.direction, speed_types) if x == "T"]
    assert sorted(dirs) == ["backward"] * 6 + ["forward"] * 6
    assert all(d == "" for d, x in zip(m.direction, speed_types) if x != "T")
    # no flexible mode grows (the free rotation does: see the reference test)
    assert np.abs(m.growth[~m.rigid]).max() <= 1e-9 * m.omega.max()


def test_the_sense_of_the_carrier_swaps_forward_and_backward():
    t = lin_parker_1999(3)
    a = t.modes(input="s1.carrier", rpm=5000)
    b = t.modes(input="s1.carrier", rpm=-5000)
    np.testing.assert_allclose(a.frequencies_hz, b.frequencies_hz, rtol=1e-12)
    swap = {"forward": "backward", "backward": "forward", "": ""}
    assert [swap[d] for d in a.direction] == b.direction


# ------------------------------------------------------------------ forced response
def test_frf_at_speed_equals_the_reference_model():
    """(K - Omega^2 K_Omega - omega^2 M + i omega (C + Omega G)) X = F, solved in Lin &
    Parker's coordinates with Rayleigh damping, against gt.frf(..., input, rpm): a
    torque on the sun, every displacement."""
    p, t, built, (M, K, G, KO, names) = case(4, 4400)
    alpha, beta = 20.0, 2e-6
    rpm = 7000.0
    f = np.linspace(200.0, 4000.0, 40)
    r = gt.frf(
        t,
        f,
        damping=gt.RayleighDamping(alpha, beta),
        excitation=gt.Excitation(ste=False, friction=False, torque={"s1.sun": 1.0}),
        outputs=["displacement"],
        input="s1.carrier",
        rpm=rpm,
    )
    assert r.info["method"] == "direct" and r.info["rpm"] == rpm
    T = to_geartrain(p, names, t.dofs)
    # a unit torque on theta_s is a force 1 / r_s on u_s = r_s theta_s
    F = np.zeros(len(names))
    F[names.index("sun.u")] = 1.0 / p["sun"]["r"]
    w_c = rpm * RAD_PER_RPM
    Tinv = np.linalg.inv(T)
    for k, fk in enumerate(f):
        w = 2 * math.pi * fk
        A = K - w_c**2 * KO - w**2 * M + 1j * w * (alpha * M + beta * K + w_c * G)
        q = Tinv @ np.linalg.solve(A, F)
        for j, (_, comp, part) in enumerate(r.outputs):
            want = q[t.dofs.index(f"{comp}.{part}")]
            assert abs(r.values[k, j] - want) <= 1e-9 * np.abs(q).max()


def test_frf_at_zero_speed_is_todays_frf_exactly():
    t = gt.load("examples/planetary_3.toml")
    f = (100.0, 8000.0, 60)
    a = gt.frf(t, f)
    b = gt.frf(t, f, input="s1.carrier", rpm=0)
    assert np.array_equal(a.values, b.values)
    # a train without a planetary set turns no frame at any speed
    c = gt.load("examples/model_c.toml")
    assert np.array_equal(gt.frf(c, f).values, gt.frf(c, f, input="driver", rpm=3000).values)


def test_gyroscopic_reciprocity():
    """With gyroscopic terms the receptance is not symmetric, but H(Omega)^T =
    H(-Omega) (the adjoint system turns the other way)."""
    t = lin_parker_1999(3)
    f = (300.0, 3000.0, 7)
    exc = {"s1.sun": gt.Excitation(ste=False, friction=False, torque={"s1.sun": 1.0})}
    exc["s1.carrier"] = gt.Excitation(ste=False, friction=False, torque={"s1.carrier": 1.0})

    def h(at, to, rpm):
        r = gt.frf(t, f, excitation=exc[at], outputs=[f"displacement:{to}.theta"],
                   input="s1.carrier", rpm=rpm, damping=gt.RayleighDamping(10.0, 1e-6))  # fmt: skip
        return r.values[:, 0]

    a = h("s1.sun", "s1.carrier", 9000.0)
    b = h("s1.carrier", "s1.sun", -9000.0)
    np.testing.assert_allclose(a, b, rtol=1e-9)
    assert np.abs(a - h("s1.carrier", "s1.sun", 9000.0)).max() > 1e-6 * np.abs(a).max()


# ------------------------------------------------------------------ refusals
def test_lateral_coupling_to_a_body_outside_the_set_is_refused():
    t = lin_parker_1999(3)
    t.add_gear("g", mass=1.0, inertia=1e-3, base_radius=0.05, bearing={"kx": 1e8, "ky": 1e8})
    t.add_mesh("s1.sun", "g", stiffness=1e8, name="outside")
    with pytest.raises(ParameterError, match=r"mesh 'outside' joins 's1.sun'.*'g' outside"):
        t.modes(input="s1.carrier", rpm=1000)
    # at rest nothing turns and nothing is refused: the modes are those at rest
    rest = t.modes(input="s1.carrier", rpm=0)
    assert np.array_equal(rest.frequencies_hz, t.modes().frequencies_hz)


def test_anisotropic_ground_bearing_on_a_member_is_refused():
    t = lin_parker_1999(3)
    t.set("s1.carrier", "ky", 2e8)
    with pytest.raises(ParameterError, match=r"bearing 's1.carrier'.*differs between x and y"):
        gt.frf(t, (100, 1000, 5), input="s1.carrier", rpm=100)


def test_campbell_at_rest_draws_what_the_turning_frame_refuses(capsys):
    from geartrain.cli import main

    t = lin_parker_1999(3)
    t.set("s1.carrier", "ky", 2e8)  # anisotropic: refused in the turning frame
    with pytest.raises(ParameterError, match="differs between x and y"):
        gt.campbell(t, input="s1.carrier", rpm=gt.Sweep(0, 1000, 5))
    c = gt.campbell(t, input="s1.carrier", rpm=gt.Sweep(0, 1000, 5), at_speed=False)
    assert c.gyroscopic is False
    # the modes at rest at every speed
    rest = t.modes().frequencies_hz
    assert np.array_equal(c.natural_frequencies_hz, np.broadcast_to(rest, (5, len(rest))))
    path = Path(gt.__file__).parent.parent / "examples" / "wind_turbine.toml"
    if path.exists():
        assert (
            main(["campbell", str(path), "--input", "rotor", "--rpm", "0:25:6", "--at-rest"]) == 0
        )
        assert "are those at rest (no gyroscopic terms)" in capsys.readouterr().out


def test_bad_speed_arguments():
    t = lin_parker_1999(3)
    with pytest.raises(ParameterError, match="rpm"):
        t.modes(input="s1.carrier", rpm=float("nan"))
    with pytest.raises(gt.TopologyError, match="unknown input body 'nope'"):
        t.modes(input="nope", rpm=100)
    with pytest.raises(ParameterError, match="give both input"):
        gt.frf(t, (100, 1000, 5), rpm=100)
    with pytest.raises(ParameterError, match="method='modal'"):
        gt.frf(t, (100, 1000, 5), input="s1.carrier", rpm=100, method="modal")


# ------------------------------------------------------------------ Campbell, run-up
def test_campbell_with_a_turning_carrier_is_speed_dependent():
    """The batched diagram's rows are the single-speed solves' (to rounding), its first
    row (0 rpm) today's modes exactly; each crossing lies on its mode's curve: the
    mode solved at the crossing speed has the line's frequency there (to the linear
    interpolation between samples, second order in the step)."""
    t = gt.load("examples/planetary_5.toml")
    c = gt.campbell(t, input="s5.carrier", rpm=gt.Sweep(0, 6000, 121), orders=(1, 2))
    assert c.gyroscopic and c.turning_carriers == ["s5.carrier"]
    assert np.array_equal(c.natural_frequencies_hz[0], t.modes().frequencies_hz)
    for i in (1, 60, 120):
        single = gt.modes_at_speed(t, input="s5.carrier", rpm=c.speeds_rpm[i]).frequencies_hz
        np.testing.assert_allclose(c.natural_frequencies_hz[i], single, rtol=1e-12, atol=1e-9)
    assert np.ptp(c.natural_frequencies_hz[:, 1]) > 1.0  # the lowest pair splits
    assert c.crossings
    for x in c.crossings[:20]:
        f = gt.modes_at_speed(t, input="s5.carrier", rpm=x.rpm).frequencies_hz[x.mode - 1]
        assert abs(f - x.frequency_hz) <= 1e-3 * f
    assert any(x.label.endswith("(forward)") for x in c.crossings)
    assert any(x.label.endswith("(backward)") for x in c.crossings)
    d = c.to_dict()
    assert np.shape(d["natural_frequencies_hz"]) == (121, len(t.dofs))
    assert d["gyroscopic"] is True


def test_campbell_without_a_turning_carrier_is_unchanged():
    """A held carrier (a star set) turns nothing: one eigen-solution, exact crossings."""
    t = gt.load("examples/planetary_5.toml")
    c = gt.campbell(t, input="s5.sun", rpm=gt.Sweep(0, 6000, 31), orders=(1,))
    assert c.gyroscopic  # the ring is held, the carrier turns
    p = turning(random_parameters(np.random.default_rng(7), 3, equally_spaced=True))
    p["carrier"]["kth"], p["ring"]["kth"] = "rigid", 0.0  # the carrier held: a star set
    t, _ = build(p)
    c = gt.campbell(t, input="s1.sun", rpm=gt.Sweep(0, 6000, 31), orders=(1,))
    assert not c.gyroscopic and c.turning_carriers == []
    assert np.all(c.natural_frequencies_hz == c.natural_frequencies_hz[0])


# ------------------------------------------------------------------ solvers
def test_mode_shapes_solve_the_quadratic_eigenproblem():
    """Each complex mode satisfies (K - W^2 K_Omega - w^2 M + i w W G) phi = 0 and is
    mass-normalised, phi^H M phi = 1."""
    t = gt.load("examples/planetary_5.toml")
    rpm = 5000.0
    m = t.modes(input="s5.carrier", rpm=rpm)
    W = rpm * RAD_PER_RPM
    scale = np.abs(m.K).max()
    for r in np.flatnonzero(~m.rigid):
        w, phi = m.omega[r], m.shapes[:, r]
        res = (m.K - W**2 * m.K_Omega - w**2 * m.M + 1j * w * W * m.G) @ phi
        assert np.abs(res).max() <= 1e-9 * scale * np.abs(phi).max()
        assert (phi.conj() @ m.M @ phi).real == pytest.approx(1.0, rel=1e-12)


def test_hermitian_and_general_state_space_solvers_agree():
    """The Hermitian form (eigh of -i A) and the general eig of the first-order form give
    the same frequencies for a positive definite stiffness (a shifted one here)."""
    from geartrain.analysis.speed_modes import _general, _indefinite, _state, speed_problem

    problem = speed_problem(gt.load("examples/planetary_5.toml"), "s5.carrier")
    Kt, Gw = problem.mass_scaled(np.array([2000.0, 9000.0]) * RAD_PER_RPM)
    shift = 2 * abs(np.linalg.eigvalsh(Kt).min()) + 1.0  # positive definite now
    Kt = Kt + shift * np.eye(len(Kt[0]))
    assert not _indefinite(Kt).any()
    w = np.linalg.eigvalsh(_state(Kt, Gw))[..., Kt.shape[-1] :]
    lam, _ = _general(Kt, Gw)
    np.testing.assert_allclose(w, np.sort(np.abs(lam.imag), axis=-1), rtol=1e-10)
    assert np.abs(lam.real).max() <= 1e-9 * np.abs(lam).max()


def test_cli_modes_at_speed(capsys):
    from geartrain.cli import main

    path = "examples/planetary_5.toml"
    assert main(["modes", path, "--input", "s5.carrier", "--rpm", "3000", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    want = gt.modes_at_speed(gt.load(path), input="s5.carrier", rpm=3000.0)
    assert out["frequencies_hz"] == [float(f) for f in want.frequencies_hz]
    assert out["direction"] == want.direction and out["carriers_rpm"] == {"s5.carrier": 3000.0}
    # each mode at speed with its at-rest counterpart (one to one), that mode's label,
    # its whirl and growth
    rows = out["modes"]
    assert sorted(r["at_rest_mode"] for r in rows) == list(range(1, len(rows) + 1))
    for r, f, w, g in zip(rows, want.frequencies_hz, want.whirl, want.growth):
        assert r["label"] == out["labels_at_rest"][r["at_rest_mode"] - 1]
        assert r["frequency_hz"] == float(f) and r["whirl"] == float(w)
        assert r["growth"] == float(g) >= 0
    # barely turning, an isolated mode at rest continues as itself, the same shape
    assert main(["modes", path, "--input", "s5.carrier", "--rpm", "0.01", "--json"]) == 0
    slow = json.loads(capsys.readouterr().out)
    f0 = np.array(slow["frequencies_at_rest_hz"])
    isolated = 0
    for i, r in enumerate(slow["modes"]):
        others = np.delete(f0, i)
        if f0[i] > 0 and np.abs(others - f0[i]).min() > 0.01 * f0[i]:
            assert r["at_rest_mode"] == i + 1 and r["shape_match"] > 0.999
            isolated += 1
    assert isolated >= 3
    assert main(["modes", path, "--rpm", "3000"]) == 2
    assert "give both --input BODY and --rpm N" in capsys.readouterr().err


def test_growth_of_the_free_rotation_is_positive_and_of_the_carrier_speeds_order():
    """The free rotation of a set at speed diverges (K_Omega softens the planets' path
    round the pin circle by ``Omega^2 m_p``, with nothing stiffening it): its growth
    rate is positive whatever the sense of rotation, and scales with the carrier's
    speed at a fraction of it (a softening ``Omega^2 m_eff`` on an inertia ``J_eff``
    gives ``Omega sqrt(m_eff / J_eff)``; the reference's real eigenvalue is checked
    above): hundreds of 1/s at a few thousand rpm, not small."""
    p, t, built, (M, K, G, KO, names) = case(3, 4203)
    rate = {}
    for rpm in SPEEDS_RPM[1:]:
        m = gt.modes_at_speed(t, input="s1.carrier", rpm=rpm)
        Om = abs(m.carriers["s1.carrier"]) * RAD_PER_RPM
        g = float(m.growth.max())
        assert np.all(m.growth >= 0) and 0.3 * Om < g < Om
        rate[rpm] = g / Om
    # nearly proportional to the speed over a factor of 4 (gyroscopic coupling bends it)
    assert rate[6000.0] == pytest.approx(rate[1500.0], rel=0.05)
