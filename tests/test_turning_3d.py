"""Modes at speed of a 3-D planetary set whose carrier turns (issue 27).

Two independent checks: the frame shift (a rotor seen from a frame turning at
``Omega_c`` whirls at its fixed-frame frequencies less ``Omega_c`` forward and plus
``Omega_c`` backward; the fixed-frame whirl of a spinning rotor on isotropic tilt
springs is a quadratic in closed form), and the planar limit (the in-plane modes of the
3-D set at speed are the planar set's, whose turning frame has its own tests)."""

import math
import tomllib

import numpy as np
import pytest

import geartrain as gt
from geartrain.model.trainfile import from_dict

EXAMPLE = "examples/helical_planetary_3d.toml"
OUT = ("z", "theta_x", "theta_y")


def _set(helix=None, face_width=None):
    doc = tomllib.loads(open(EXAMPLE).read())
    s1 = doc["planetary"]["s1"]
    for key, sign in (("sun_mesh", 1), ("ring_mesh", -1)):
        if helix is not None:
            s1[key] = {**s1[key], "helix": sign * helix}
        if face_width is not None:
            s1[key] = {**s1[key], "face_width": face_width}
    return from_dict(doc)


def _share(m, bodies_coords):
    rows = [i for i, d in enumerate(m.dofs) if d in bodies_coords]
    return (np.abs(m.shapes[rows]) ** 2).sum(0) / (np.abs(m.shapes) ** 2).sum(0)


def test_sun_tilt_whirl_is_the_fixed_frame_whirl_shifted_by_the_carrier_speed():
    # straight teeth without face width: nothing but its bearing holds the sun's tilt
    t = _set(helix=0.0, face_width=0.0)
    rpm = 3000.0
    m = gt.modes_at_speed(t, input="s1.sun", rpm=rpm)
    (carrier_rpm,) = m.carriers.values()
    share = _share(m, {"s1.sun.theta_x", "s1.sun.theta_y"})
    ours = np.sort(m.omega[share > 1 - 1e-9])
    assert len(ours) == 2
    sun = t.body("s1.sun")
    Id, J = sun["diametral_inertia"], sun["inertia"]
    k = t.element("s1.sun").attrs["ktx"]
    ws, wc = rpm * math.pi / 30, carrier_rpm * math.pi / 30
    root = math.sqrt((J * ws) ** 2 + 4 * Id * k)
    forward, backward = (J * ws + root) / (2 * Id), (-J * ws + root) / (2 * Id)
    expect = np.sort([forward - wc, backward + wc])
    np.testing.assert_allclose(ours, expect, rtol=1e-10)
    # and it did turn: the shift is far above the tolerance
    assert abs(ours[1] - ours[0]) > 1e3 * 1e-10 * ours[0]


def test_in_plane_modes_at_speed_are_the_planar_sets():
    rpm = 3000.0
    t = _set(helix=0.0)
    m = gt.modes_at_speed(t, input="s1.sun", rpm=rpm)
    out = {d for d in m.dofs if d.rpartition(".")[2] in OUT}
    ours = np.sort(m.omega[_share(m, out) < 1e-12])
    planar = gt.modes_at_speed(gt.load("examples/planetary_3.toml"), input="s1.sun", rpm=rpm)
    np.testing.assert_allclose(ours, np.sort(planar.omega), rtol=1e-9, atol=1e-6)


def test_helical_set_at_speed_runs_and_at_rest_is_the_modes():
    t = _set()
    rest = gt.modes_at_speed(t, input="s1.sun", rpm=0.0)
    np.testing.assert_allclose(np.sort(rest.omega), np.sort(t.modes().omega), rtol=1e-9, atol=1e-6)
    fast = gt.modes_at_speed(t, input="s1.sun", rpm=3000.0)
    assert np.all(np.isfinite(fast.omega)) and len(fast.omega) == len(rest.omega)


def test_an_anisotropic_tilt_support_of_a_turning_member_is_refused():
    doc = tomllib.loads(open(EXAMPLE).read())
    sun = doc["planetary"]["s1"]["sun"]
    sun["bearing"] = {**sun["bearing"], "kty": 5e5}
    with pytest.raises(gt.ParameterError, match="s1.sun.*turning"):
        gt.modes_at_speed(from_dict(doc), input="s1.sun", rpm=3000.0)
