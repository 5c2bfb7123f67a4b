"""Rigid planet pins (issue 23, item 3): ``kr = kt = "rigid"`` carries each planet's
centre with the carrier exactly, so a planetary on rigid central bearings is purely
torsional. Checked against the purely torsional model's closed form and an
independent assembly of it.

The purely torsional planetary (Kahraman, "Natural modes of planetary gear trains",
J. Sound Vib. 173(1), 1994, 125-130; Lin & Parker 1999, J. Vib. Acoust. 121:316, its
purely rotational model) in the coordinates ``u = r theta``: sun, ring, carrier and N
planets, mesh deflections ``u_s + u_n - u_c cos(alpha_s)`` and ``u_r - u_n -
u_c cos(alpha_r)``, the carrier carrying the planets' mass. Its planet modes have the
central members still and ``sum_n u_n = 0``: multiplicity ``N - 1`` at

    omega^2 = (k_sp + k_rp) / (I_p / r_p^2),

each planet rolling between sun and ring with both its meshes in series with nothing
else (derived in ``docs/theory.md``, *Pins*).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

import geartrain as gt

D = {"sun": 77.4e-3, "ring": 275.0e-3, "carrier": 176.8e-3, "planet": 100.3e-3}
MASS = {"sun": 0.4, "ring": 2.35, "carrier": 5.43, "planet": 0.66}
I_R2 = {"sun": 0.39, "ring": 3.00, "carrier": 6.29, "planet": 0.61}
R = {k: v / 2 for k, v in D.items()}
KS, KR, ALPHA, KRU = 5e8, 3e8, 24.6, 1e9  # Lin & Parker's values, the ring mesh softer


def torsional(n_p: int, pin=None, dimension: str = "2d") -> gt.GearTrain:
    """Lin & Parker's Table 1 set on rigid bearings, its pins rigid (or ``pin``)."""

    def body(k, key="base_radius"):
        return {"mass": MASS[k], "inertia": I_R2[k] * R[k] ** 2, key: R[k], "bearing": "rigid"}

    t = gt.GearTrain(f"torsional, N = {n_p}", dimension=dimension)
    t.add_planetary(
        "s",
        planets=n_p,
        sun=body("sun"),
        ring=body("ring") | {"torsion": KRU * R["ring"] ** 2},
        carrier=body("carrier", "radius"),
        planet={
            "mass": MASS["planet"],
            "inertia": I_R2["planet"] * R["planet"] ** 2,
            "base_radius": R["planet"],
            "pin": pin or {"kr": "rigid", "kt": "rigid"},
        },
        sun_mesh={"stiffness": KS, "pressure_angle": ALPHA},
        ring_mesh={"stiffness": KR, "pressure_angle": ALPHA},
    )
    return t


def torsional_reference(n_p: int) -> np.ndarray:
    """Frequencies (Hz) of the purely torsional model, assembled here in u = r theta
    (module docstring): DOFs u_c, u_r, u_s, u_1 .. u_N."""
    c = math.cos(math.radians(ALPHA))
    n = 3 + n_p
    M = np.diag([I_R2["carrier"] + n_p * MASS["planet"], I_R2["ring"], I_R2["sun"]]
                + [I_R2["planet"]] * n_p)  # fmt: skip
    K = np.zeros((n, n))
    K[1, 1] += KRU
    for p in range(n_p):
        for k, row in ((KS, {2: 1.0, 3 + p: 1.0, 0: -c}), (KR, {1: 1.0, 3 + p: -1.0, 0: -c})):
            v = np.zeros(n)
            for i, x in row.items():
                v[i] = x
            K += k * np.outer(v, v)
    w2 = scipy.linalg.eigh(K, M, eigvals_only=True)
    return np.sqrt(np.clip(w2, 0.0, None)) / (2 * math.pi)


@pytest.mark.parametrize("n_p", [3, 4, 5])
def test_planet_modes_match_the_closed_form(n_p):
    f = torsional(n_p).modes().frequencies_hz
    assert len(f) == 3 + n_p  # sun, ring, carrier and planet rotations: no translation
    closed = math.sqrt((KS + KR) / I_R2["planet"]) / (2 * math.pi)
    hits = np.abs(f - closed) <= 1e-10 * closed
    assert np.count_nonzero(hits) == n_p - 1


@pytest.mark.parametrize("n_p", [3, 4])
def test_every_mode_matches_the_torsional_model(n_p):
    f = torsional(n_p).modes().frequencies_hz
    ref = torsional_reference(n_p)
    assert f[0] == 0.0 and ref[0] < 1e-6 * ref[-1]  # the train turning as one body
    assert np.allclose(f[1:], ref[1:], rtol=1e-10, atol=0)


def test_stiff_pins_tend_to_the_rigid_ones():
    rigid = torsional(4).modes().frequencies_hz
    stiff = torsional(4, {"kr": 1e14, "kt": 1e14}).modes().frequencies_hz
    # the stiff pins' torsional modes: the rigid pins' plus pin modes far above
    low = stiff[: len(rigid)]
    assert np.allclose(low[1:], rigid[1:], rtol=1e-4)


def test_rigid_pins_in_a_train_file():
    t = torsional(3)
    text = gt.dumps(t)
    assert 'kr = "rigid"' in text and 'kt = "rigid"' in text
    assert np.array_equal(gt.loads(text).modes().frequencies_hz, t.modes().frequencies_hz)


# Pins rigid in one direction only: the other stays a spring (KP, a soft pin, so that
# its modes are among the train's). The limit of stiff pins in the held direction is
# the independent source: f(k) - f_rigid falls like 1/k (the first-order term of the
# penalty), so each decade of k divides it by 10 and the Richardson extrapolation
# f(k) + (f(k) - f(k/10)) / 9 removes that term, leaving one in 1/k^2.
KP = 1e8
HALF = [("kr", "kt"), ("kt", "kr")]


@pytest.mark.parametrize("held, spring", HALF)
def test_a_pin_rigid_in_one_direction_is_the_limit_of_a_stiff_one(held, spring):
    rigid = torsional(3, {held: "rigid", spring: KP}).modes().frequencies_hz
    # sun, ring, carrier rotation and each planet's rotation and one pin direction
    assert len(rigid) == 3 + 2 * 3 and rigid[0] == 0.0
    ks = [1e10, 1e11, 1e12, 1e13, 1e14]
    f = [torsional(3, {held: k, spring: KP}).modes().frequencies_hz[: len(rigid)] for k in ks]
    err = [np.max(np.abs(x[1:] - rigid[1:]) / rigid[1:]) for x in f]
    assert err[-1] < 2e-6  # at 1e14 N/m
    for a, b in zip(err[1:], err[2:]):  # past the first decade: 1/k
        assert b / a == pytest.approx(0.1, rel=0.02)
    extrapolated = f[4] + (f[4] - f[3]) / 9  # from 1e13 and 1e14 N/m: left with 1/k^2
    assert np.allclose(extrapolated[1:], rigid[1:], rtol=1e-9, atol=0)
    assert err[4] > 100 * 1e-9  # the extrapolation gains: 1e14 alone is not that close


@pytest.mark.parametrize("held, spring", HALF)
def test_a_pin_rigid_in_one_direction_round_trips(held, spring, tmp_path):
    t = torsional(3, {held: "rigid", spring: KP, "c" + spring[1]: 50.0})
    text = gt.dumps(t)
    assert f'{held} = "rigid"' in text
    back = gt.loads(text)
    assert np.array_equal(back.modes().frequencies_hz, t.modes().frequencies_hz)
    path = tmp_path / "half.toml"
    gt.save(t, path)
    assert np.array_equal(gt.load(path).modes().frequencies_hz, t.modes().frequencies_hz)


@pytest.mark.parametrize("held, spring", HALF)
def test_a_damper_on_the_held_direction_is_refused(held, spring):
    damper = "c" + held[1]
    with pytest.raises(gt.TopologyError, match=rf'{held} = "rigid": its {damper} \(50\)'):
        torsional(3, {held: "rigid", spring: KP, damper: 50.0}).modes()


def test_a_pin_rigid_in_one_direction_in_3d_keeps_its_axial_and_tilt_springs():
    out = {"kt": KP, "kz": KP, "ktilt": 1e5}
    rigid = torsional(3, {"kr": "rigid"} | out, "3d").modes().frequencies_hz
    stiff = torsional(3, {"kr": 1e14} | out, "3d").modes().frequencies_hz
    # only the three radial directions go: the axial and tilting springs stay
    assert len(stiff) - len(rigid) == 3
    assert np.allclose(stiff[1 : len(rigid)], rigid[1:], rtol=2e-6, atol=0)
