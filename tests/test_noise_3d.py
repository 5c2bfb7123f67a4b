"""Noise transfer paths of a 3-D train (issue 27 with the sound chain of issue 25): a
path may start from a bearing's axial force ``z`` and its moments ``mx``, ``my``.

Independent sources: the planar train's own levels (the planar limit: a 3-D train
whose out-of-plane coordinates are held), the level computed here by hand from
gt.frf's axial bearing force at the excitation's frequency and speed, and the
contract's refusals."""


import numpy as np
import pytest
from planar_limit import held_3d

import geartrain as gt
from geartrain.analysis.damping import SPEED_DAMPING
from geartrain.analysis.excitation import Excitation
from geartrain.analysis.noise import noise
from geartrain.errors import TrainFileError
from geartrain.quantities import acoustics as ac
from geartrain.quantities.transfer_files import read_transfers, write_table

F = np.geomspace(1.0, 60000.0, 300)
SUPPORT = {"kx": 1e8, "ky": 1e8, "kz": 1e8, "ktx": 1e6, "kty": 1e6}


def _file(tmp_path, paths, name="tf.csv"):
    p = tmp_path / name
    write_table(p, F, paths)
    return p


def _phase(i):
    """A flat path of phase ``0.4 i`` (exactly what the interpolation returns)."""
    return np.exp(0.4j * i) + 0 * F


@pytest.fixture(scope="module")
def planar():
    return gt.load("examples/model_c_teeth.toml")


def test_held_3d_train_gives_the_planar_levels_with_every_component(planar, tmp_path):
    bearings = planar.names_of("bearing")
    xy = {(f"{b}:{c}", r): 1e-3 * _phase(i + j) for i, b in enumerate(bearings)
          for j, c in enumerate("xy") for r in ("mic", "mic2")}  # fmt: skip
    every = dict(xy)
    every.update({(f"{b}:{c}", r): 2e-3 * _phase(i - j) for i, b in enumerate(bearings)
                  for j, c in enumerate(("z", "mx", "my")) for r in ("mic", "mic2")})  # fmt: skip
    kw = dict(input="driver", rpm=gt.Sweep(200.0, 6000.0, 25), orders=(1, 2, 3))
    flat = noise(planar, _file(tmp_path, xy, "xy.csv"), **kw)
    held = held_3d(planar)
    assert held.dimension == "3d"
    # the planar file on the 3-D train, and the file with z, mx, my paths too: the held
    # coordinates carry no out-of-plane bearing load, so every level is the planar one
    for tf in (_file(tmp_path, xy, "xy3.csv"), _file(tmp_path, every, "all.csv")):
        r = noise(held, tf, **kw)
        for rec in ("mic", "mic2"):
            for k, v in flat.level_db[rec].items():
                np.testing.assert_allclose(r.level_db[rec][k], v, rtol=0, atol=1e-9)
            for b, v in flat.paths[rec].items():
                np.testing.assert_allclose(r.paths[rec][b], v, rtol=0, atol=1e-9)
    assert read_transfers(_file(tmp_path, every, "all2.csv")).components == (
        "x", "y", "z", "mx", "my"
    )  # fmt: skip


def helical_pair(**over):
    """A 3-D helical pair from design data (12 degrees, opposite hands) on bearings with
    axial and moment stiffness, driven through a motor shaft, its wheel held by a
    torsional spring; STE 3 um."""
    t = gt.GearTrain("helical", dimension="3d", units="m-N-s")
    common = dict(module=4e-3, face_width=0.045)
    t.add_inertia("motor", inertia=0.02)
    t.add_gear("p", teeth=23, helix_angle=12.0, shift=0.2, bore=0.03, bearing=SUPPORT,
               **common)  # fmt: skip
    t.add_gear("g", teeth=61, helix_angle=-12.0, shift=-0.1, bore=0.05, bearing=SUPPORT,
               torsion=1e7, **common)  # fmt: skip
    t.add_shaft("motor", "p", stiffness=3e4)
    t.add_mesh("p", "g", stiffness="iso6336", center_distance=0.172, ste=3e-6, **over)
    return t


def test_axial_path_of_a_helical_pair_is_the_level_of_gt_frf_axial_force(tmp_path):
    t = helical_pair()
    # a unit axial transfer from the pinion's bearing alone (no x, y paths: allowed)
    tf = _file(tmp_path, {("p:z", "mic"): 1.0 + 0 * F})
    rpm = np.array([300.0, 1700.0, 4200.0])
    r = noise(t, tf, input="motor", rpm=rpm, orders=(1, 2), weighting="Z")
    assert r.paths["mic"].keys() == {"p"}
    for comp in r.runup.components:
        for i, n in enumerate(rpm):
            f = comp.frequency_hz[i]
            frf = gt.frf(t, [f], damping=SPEED_DAMPING, input="motor", rpm=n,
                         excitation=Excitation(harmonic=comp.order))  # fmt: skip
            axial = frf.values[0, frf.outputs.index(("bearing_force", "p", "z"))]
            assert abs(axial) > 1e-3  # the helix makes an axial force
            by_hand = 20 * np.log10(abs(1.0 * axial) / (np.sqrt(2) * ac.P_REF))
            assert float(r.sources["mic"][comp.name][i]) == pytest.approx(by_hand, abs=1e-12)
    # the same level from the whole path: a moment path of zero changes nothing
    both = _file(tmp_path, {("p:z", "mic"): 1.0 + 0 * F, ("p:mx", "mic"): 0 * F,
                            ("p:my", "mic"): 0 * F}, "zm.csv")  # fmt: skip
    r2 = noise(t, both, input="motor", rpm=rpm, orders=(1, 2), weighting="Z")
    np.testing.assert_array_equal(r2.level_db["mic"]["total"], r.level_db["mic"]["total"])


def test_moment_paths_add_coherently_with_the_force_paths(tmp_path):
    # the level of x, y, z, mx, my paths at one speed: the complex sum of H F over
    # every component, F from gt.frf's bearing forces and moments
    t = helical_pair()
    gains = {"x": 1e-3, "y": 2e-3, "z": 3e-3, "mx": 0.05, "my": 0.02}
    paths = {(f"{b}:{c}", "mic"): g * _phase(i + j) for i, b in enumerate(("p", "g"))
             for j, (c, g) in enumerate(gains.items())}  # fmt: skip
    n = 2500.0
    r = noise(t, _file(tmp_path, paths), input="motor", rpm=[n], orders=(1,), weighting="Z")
    (comp,) = r.runup.components
    frf = gt.frf(t, comp.frequency_hz, damping=SPEED_DAMPING, input="motor", rpm=n)
    out = {"x": ("bearing_force", "x"), "y": ("bearing_force", "y"),
           "z": ("bearing_force", "z"), "mx": ("bearing_moment", "x"),
           "my": ("bearing_moment", "y")}  # fmt: skip
    p = 0j
    for i, b in enumerate(("p", "g")):
        for j, (c, g) in enumerate(gains.items()):
            k, part = out[c]
            p += g * np.exp(0.4j * (i + j)) * frf.values[0, frf.outputs.index((k, b, part))]
    assert float(r.level_db["mic"]["total"][0]) == pytest.approx(float(ac.spl(p)), abs=1e-9)
    # a moment path is no zero here: leaving it out changes the level
    xyz = {k: v for k, v in paths.items() if not k[0].endswith(("mx", "my"))}
    r3 = noise(t, _file(tmp_path, xyz, "xyz.csv"), input="motor", rpm=[n], orders=(1,),
               weighting="Z")  # fmt: skip
    assert abs(float(r3.level_db["mic"]["total"][0]) - float(r.level_db["mic"]["total"][0])) > 1e-3


def test_out_of_plane_path_on_a_planar_train_is_refused(planar, tmp_path):
    bearings = planar.names_of("bearing")
    paths = {(f"{b}:{c}", "mic"): 1e-3 + 0 * F for b in bearings for c in "xy"}
    paths[("p1:z", "mic")] = 1e-3 + 0 * F
    tf = _file(tmp_path, paths)
    with pytest.raises(TrainFileError) as err:
        noise(planar, tf, input="driver", rpm=[1000.0], orders=(1,))
    msg = str(err.value)
    assert "'p1'" in msg and "'z'" in msg and str(tf) in msg and "column" in msg
    assert "re(p1:z->mic)" in msg and "3d" in msg
    # a moment path needs its pair; an unknown component is refused by the reader
    half = {("p1:x", "mic"): 1 + 0 * F, ("p1:y", "mic"): 1 + 0 * F, ("p1:mx", "mic"): 1 + 0 * F}
    with pytest.raises(TrainFileError, match=r"missing path p1:my->mic"):
        read_transfers(_file(tmp_path, half, "half.csv"))
    with pytest.raises(TrainFileError, match=r"BEARING:mx"):
        read_transfers(_file(tmp_path, {("p1:mz", "mic"): 1 + 0 * F}, "mz.csv"))


def test_response_reads_a_3d_bearing_force_axial_part_by_name():
    # Response.bearing_force(b, "z") is the column the FRF computed (it was refused as
    # "not x, y, loa ..."), and an unknown part names the parts this bearing has
    t = helical_pair()
    frf = gt.frf(t, [150.0, 900.0], input="motor")
    col = frf.values[:, frf.outputs.index(("bearing_force", "p", "z"))]
    np.testing.assert_array_equal(frf.bearing_force("p", "z"), col)
    with pytest.raises(gt.errors.ParameterError, match="x, y, z, loa"):
        frf.bearing_force("p", "w")
