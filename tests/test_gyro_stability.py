"""Stability with gyroscopic terms (issue 27, stop "gyro", item 1; docs/three_d.md,
*Stability with spinning rotors*): a 3-D train whose spinning gears have free tilts.

Each expected number comes from a second method: the quadratic eigenvalues of the modes
at speed (a time-invariant train: its multipliers are ``exp(lambda T)``), and the
monodromy integrated by ``scipy.integrate.solve_ivp`` on the equations of motion written
out here (the mass and stiffness from the assembly, the gyroscopic term from the law
``J Omega theta_x' theta_y`` of each spinning gear, the rectangular stiffness from its
definition).
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import linear_sum_assignment
from test_time3d import varying_3d

import geartrain as gt
from geartrain.numeric.assembly import assemble

CONSTANT = {"model": "rectangular", "contact_ratio": 1.6, "ratio": 1.0}  # no variation
TEETH = 23  # the pinion's: one mesh cycle per tooth, the common period


def matched(a: np.ndarray, b: np.ndarray) -> float:
    """The largest distance between the points of ``a`` and their partners in ``b``
    (one to one, the assignment of least total distance; ``b`` may hold more)."""
    cost = np.abs(a[:, None] - b[None, :])
    i, j = linear_sum_assignment(cost)
    assert len(i) == len(a)
    return float(cost[i, j].max())


@pytest.mark.parametrize("rpm", [1500.0, 4000.0, 9000.0])
def test_time_invariant_multipliers_are_the_modes_at_speed(rpm):
    """A constant mesh stiffness: the monodromy is ``exp(A T)``, so its multipliers are
    ``exp(+-i omega_r T)`` of the quadratic eigenvalues ``+-i omega_r`` of the modes at
    speed (undamped: ``|mu| = exp(Re(lambda) T) = 1``), the tilting pairs split by the
    spin. The split is what is checked: the multipliers of the modes at rest miss."""
    t = varying_3d(held=False, variation=CONSTANT)
    s = gt.stability(t, input="p", rpm=[rpm], damping=0.0)
    assert s.spinning == ["p", "g"]
    T = 60.0 / (TEETH * rpm)
    mu = s.multipliers[0]
    m = gt.modes_at_speed(t, input="p", rpm=rpm)
    w = 2 * np.pi * np.asarray(m.frequencies_hz)
    w = w[w > 0]  # (the drive's free rotation is not in the Floquet state)
    assert len(mu) == 2 * len(w)
    expected = np.concatenate([np.exp(1j * w * T), np.exp(-1j * w * T)])
    np.testing.assert_allclose(np.abs(mu), 1.0, atol=1e-8)
    assert matched(expected, mu) <= 1e-8
    rest = 2 * np.pi * np.asarray(gt.modal_analysis(t).frequencies_hz)
    rest = rest[rest > 0]
    assert matched(np.concatenate([np.exp(1j * rest * T), np.exp(-1j * rest * T)]), mu) > 1e-3


def equations(t: gt.GearTrain, Z: float):
    """``(M, C, K_0, K_e, G)`` of the spur pair on its 3-D bearings, written out: ``M``
    and the stiffness from the assembly (the mesh's part ``K_e`` at its mean stiffness
    by linearity in the stiffness), a modal damping ``Z`` of the mean system's flexible
    modes, ``G`` per unit input speed from each gear's spin energy ``J Omega_b
    theta_x' theta_y`` (Lagrange: ``+J Omega_b`` at ``[theta_x, theta_y]``), the wheel
    at ``-23/61`` of the pinion's speed."""
    import scipy.linalg

    k = t.element("p-g").attrs["stiffness"]
    s = assemble(t)
    assert s.reduction is None
    half = t.copy()
    half.set("p-g", "stiffness", k / 2)
    K = s.K
    K_e = 2 * (K - assemble(half).K)
    lam, V = scipy.linalg.eigh(K, s.M)
    flex = lam > 1e-6 * lam.max()
    Phi = V[:, flex]
    C = s.M @ Phi @ np.diag(2 * Z * np.sqrt(lam[flex])) @ Phi.T @ s.M
    G = np.zeros_like(K)
    for gear, ratio in (("p", 1.0), ("g", -23 / 61)):
        i, j = s.dofs.index(f"{gear}.theta_x"), s.dofs.index(f"{gear}.theta_y")
        J = t.body(gear)["inertia"]
        G[i, j], G[j, i] = J * ratio, -J * ratio
    return s.M, C, K - K_e, K_e, G


def ivp_multipliers(M, C, K0, Ke, G, rpm, eps=1.6, ratio=1.5):
    """The multipliers of the monodromy over one mesh period, integrated column by
    column (rtol 1e-10), the rectangular stiffness (double contact ``ratio`` times single
    for the first ``eps - 1`` of the cycle, mean 1) taken piece by piece."""
    n = len(M)
    Minv = np.linalg.inv(M)
    Om = 2 * np.pi * rpm / 60.0
    T = 60.0 / (TEETH * rpm)
    f = eps - 1
    low = 1.0 / (f * ratio + 1 - f)
    X = np.eye(2 * n)
    for rho, span in ((ratio * low, f * T), (low, (1 - f) * T)):
        A = np.block(
            [
                [np.zeros((n, n)), np.eye(n)],
                [-Minv @ (K0 + rho * Ke), -Minv @ (C + Om * G)],
            ]
        )
        sol = solve_ivp(
            lambda _, y, A=A: (A @ y.reshape(2 * n, 2 * n)).ravel(),
            (0.0, span),
            X.ravel(),
            method="DOP853",
            rtol=1e-10,
            atol=1e-12,
        )
        X = sol.y[:, -1].reshape(2 * n, 2 * n)
    return np.linalg.eigvals(X)


@pytest.mark.parametrize("rpm", [2500.0, 7000.0])
def test_monodromy_with_a_varying_stiffness_equals_solve_ivp(rpm):
    """A varying mesh stiffness and modal damping: every Floquet multiplier is one of
    the integrated monodromy's (which holds, in addition, the drive's free rotation:
    1 twice), to 1e-6; without the gyroscopic term the integration gives others."""
    t = varying_3d(held=False)
    Z = 0.01
    s = gt.stability(t, input="p", rpm=[rpm], damping=Z)
    M, C, K0, Ke, G = equations(t, Z)
    mu = ivp_multipliers(M, C, K0, Ke, G, rpm)
    assert matched(s.multipliers[0], mu) <= 1e-6
    without = ivp_multipliers(M, C, K0, Ke, 0 * G, rpm)
    assert matched(s.multipliers[0], without) > 1e-4


def test_chart_with_spinning_rotors_equals_the_sweep_at_each_value():
    """The chart over the damping ratio: each row is gt.stability at that damping (the
    same per-speed monodromy), and its JSON names the spinning rotors' speeds."""
    t = varying_3d(held=False)
    rpm = gt.Sweep(3000, 12000, 6)
    c = gt.stability_chart(t, input="p", rpm=rpm, vary=("damping", [0.0, 0.02]))
    for row, Z in zip(c.max_multiplier, (0.0, 0.02)):
        one = gt.stability(t, input="p", rpm=rpm, damping=Z)
        np.testing.assert_allclose(row, one.max_multiplier, rtol=1e-12)
        assert one.screen == []  # (the screen's modes at rest are split by the spin)


def test_cli_stability_with_free_tilts(tmp_path, capsys):
    """``geartrain stability`` on a 3-D file with spinning free tilts: numbers (it was
    refused), the JSON's ``spinning`` naming the rotors."""
    from geartrain.cli import main

    path = tmp_path / "free_tilts.toml"
    path.write_text(gt.dumps(varying_3d(held=False)))
    assert main(["stability", str(path), "--input", "p", "--rpm", "500:12000:12", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["spinning"] == ["p", "g"]
    assert len(out["max_multiplier"]) == 12 and all(map(math.isfinite, out["max_multiplier"]))


def test_smooth_stiffness_per_speed_magnus_equals_solve_ivp():
    """A smooth (Fourier) stiffness, ``rho = 1 + 0.2 cos(2 pi t / T)``: the per-speed
    Magnus product (its accuracy checked by doubling) against the integrated
    monodromy."""
    t = varying_3d(held=False, variation={"model": "fourier", "cos": [0.2]})
    rpm, Z = 5000.0, 0.01
    s = gt.stability(t, input="p", rpm=[rpm], damping=Z, tol=1e-10)
    M, C, K0, Ke, G = equations(t, Z)
    n = len(M)
    Minv = np.linalg.inv(M)
    Om, T = 2 * np.pi * rpm / 60.0, 60.0 / (TEETH * rpm)

    def rhs(time, y):
        rho = 1.0 + 0.2 * np.cos(2 * np.pi * time / T)
        X = y.reshape(2 * n, 2 * n)
        q, v = X[:n], X[n:]
        return np.vstack([v, -Minv @ ((K0 + rho * Ke) @ q + (C + Om * G) @ v)]).ravel()

    sol = solve_ivp(rhs, (0.0, T), np.eye(2 * n).ravel(), method="DOP853", rtol=1e-10, atol=1e-12)
    mu = np.linalg.eigvals(sol.y[:, -1].reshape(2 * n, 2 * n))
    assert matched(s.multipliers[0], mu) <= 1e-6


def test_summary_names_the_spinning_rotors(tmp_path, capsys):
    from geartrain.cli import main

    path = tmp_path / "free_tilts.toml"
    path.write_text(gt.dumps(varying_3d(held=False)))
    assert (
        main(["stability", str(path), "--input", "p", "--rpm", "8000:9500:16", "--damping", "0.01"])
        == 0
    )
    out = capsys.readouterr().out
    assert "gyroscopic terms of 'p', 'g'" in out and "unstable" in out
    held = tmp_path / "held.toml"
    held.write_text(gt.dumps(varying_3d()))
    assert (
        main(["stability", str(held), "--input", "p", "--rpm", "8000:9500:16", "--damping", "0.01"])
        == 0
    )
    assert "gyroscopic" not in capsys.readouterr().out


def friswell_with_a_gear(damping=None) -> gt.GearTrain:
    """Friswell's rotor (examples/friswell_rotor.toml: a Timoshenko beam shaft, two
    disks) with a pinion on node 3 meshing with a wheel on its own bearings, the mesh
    stiffness constant: every beam element, disk and gear spins (beam elements by their
    ``int rho J PX' PY dz``)."""
    import tomllib

    from geartrain.model.trainfile import from_dict

    doc = tomllib.loads(open("examples/friswell_rotor.toml").read())
    bearing = {"kx": 5e7, "ky": 5e7, "kz": 5e7, "ktx": 1e5, "kty": 1e5}
    doc["gears"] = {
        "p": {"at": "s.n3", "teeth": 30, "mass": 2.0, "inertia": 2e-3,
              "diametral_inertia": 1e-3, "base_radius": 0.045},
        "g": {"teeth": 45, "mass": 4.0, "inertia": 9e-3, "diametral_inertia": 5e-3,
              "base_radius": 0.0675, "bearing": bearing},
    }  # fmt: skip
    doc["meshes"] = [{"driver": "p", "driven": "g", "stiffness": 2e7, "variation": CONSTANT}]
    if damping is not None:
        doc["beams"]["s"]["damping"] = damping
    return from_dict(doc)


@pytest.mark.parametrize("rpm", [1000.0, 4000.0])
def test_beam_rotor_multipliers_are_the_modes_at_speed(rpm):
    """The same check on Friswell's beam rotor geared to a wheel (66 DOFs): the
    multipliers are exp(+-i omega_r T) of gt.modes_at_speed, the beam's distributed
    gyroscopic terms included; the input given by the shaft's name."""
    t = friswell_with_a_gear()
    s = gt.stability(t, input="s", rpm=[rpm], damping=0.0)
    assert {"p", "g", "d1", "d2", "s.n3"} <= set(s.spinning)
    T = 60.0 / (30 * rpm)
    w = 2 * np.pi * np.asarray(gt.modes_at_speed(t, input="s", rpm=rpm).frequencies_hz)
    w = w[w > 0]
    mu = s.multipliers[0]
    assert len(mu) == 2 * len(w)
    assert matched(np.concatenate([np.exp(1j * w * T), np.exp(-1j * w * T)]), mu) <= 1e-8


def test_time_varying_stages_refuse_a_spinning_beams_material_damping():
    """Element damping of a spinning beam adds circulatory terms Omega C_i a train does not
    model: the forced response at speed refused it, stability, its chart, the periodic
    state and the simulation returned numbers without them (stability printed |mu| = 1
    for Friswell's rotor with beta = 2e-4 s). Each refuses now; modal damping and rest
    stay accepted."""
    t = friswell_with_a_gear(damping={"beta": "2e-4 s"})
    msg = "material damping and spin"
    with pytest.raises(gt.errors.ParameterError, match=msg):
        gt.stability(t, input="s", rpm=[3000.0], damping="element")
    with pytest.raises(gt.errors.ParameterError, match=msg):
        gt.stability_chart(t, input="s", rpm=[1000.0, 3000.0], damping="element",
                           vary=("g", "mass", [4.0, 5.0]))  # fmt: skip
    with pytest.raises(gt.errors.ParameterError, match=msg):
        gt.periodic(t, input="s", rpm=3000.0, damping="element")
    with pytest.raises(gt.errors.ParameterError, match=msg):
        gt.simulate(t, 0.005, input="s", rpm=3000.0, damping="element", steps_per_period=20)
    s = gt.stability(t, input="s", rpm=[3000.0], damping=0.01)  # modal damping: accepted
    assert np.all(np.abs(s.multipliers[0]) < 1.0)
