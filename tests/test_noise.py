"""From bearing force to sound (geartrain.analysis.noise) and the transfer-file contract
(geartrain.quantities.transfer_files): levels against a second computation (an FRF at
the excitation's frequency, the closed-form level), sums, and refused files."""

import json

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis.excitation import Excitation
from geartrain.analysis.noise import noise
from geartrain.errors import ParameterError, TrainFileError
from geartrain.quantities import acoustics as ac
from geartrain.quantities.transfer_files import (
    interpolate,
    read_receptance,
    read_transfers,
    write_table,
)
from geartrain.quantities.values import rescale

TRAIN = "examples/model_c_teeth.toml"
F = np.geomspace(1.0, 60000.0, 400)


def _paths(bearings, receivers, h):
    return {(f"{b}:{c}", r): h(b, c, r) for b in bearings for c in "xy" for r in receivers}


def _file(tmp_path, paths, f=F, name="tf.csv"):
    p = tmp_path / name
    write_table(p, f, paths)
    return p


@pytest.fixture(scope="module")
def train():
    return gt.load(TRAIN)


def test_level_is_the_coherent_sum_of_paths_at_one_speed(train, tmp_path):
    # transfer functions flat in magnitude with a phase per path (exactly representable
    # by the interpolation): the level at one speed, order 1, is the complex sum of
    # H_bc F_bc over bearings and components, F from an FRF at that frequency
    bearings = train.names_of("bearing")
    phase = {b: 0.7 * i for i, b in enumerate(bearings)}
    gains = {"x": 2e-3, "y": 1e-3}
    paths = _paths(bearings, ["mic"], lambda b, c, r: gains[c] * np.exp(1j * phase[b]) + 0 * F)
    rpm = 2300.0
    r = noise(train, _file(tmp_path, paths), input="driver", rpm=[rpm], orders=(1,), weighting="Z")
    ru = r.runup
    n_newton = rescale("force", train.units, "SI")
    for comp in ru.components:
        f = comp.frequency_hz
        frf = gt.frf(
            train,
            f,
            damping=gt.analysis.damping.SPEED_DAMPING,
            excitation=Excitation(ste={m: (True if m in comp.meshes else 0.0) for m in
                                       train.names_of("mesh")}, harmonic=1),
        )  # fmt: skip
        p = sum(
            gains[c] * np.exp(1j * phase[b]) * frf.bearing_force(b, c)[0] * n_newton
            for b in bearings
            for c in "xy"
        )
        assert float(r.sources["mic"][comp.name][0]) == pytest.approx(float(ac.spl(p)), abs=1e-9)
    # the order's level adds its mesh line groups' energies
    e = sum(10 ** (r.sources["mic"][c.name] / 10) for c in ru.components)
    assert r.level_db["mic"][1] == pytest.approx(10 * np.log10(e), abs=1e-9)


def test_orders_add_as_energies_and_a_weighting_shifts_each_line(train, tmp_path):
    bearings = train.names_of("bearing")
    paths = _paths(bearings, ["mic"], lambda b, c, r: 1e-3 + 0j * F)
    tf = _file(tmp_path, paths)
    kw = dict(input="driver", rpm=gt.Sweep(500, 4000, 12), orders=(1, 2, 3))
    z = noise(train, tf, weighting="Z", **kw)
    a = noise(train, tf, weighting="A", **kw)
    L = z.level_db["mic"]
    assert np.allclose(L["total"], ac.level_sum([L[1], L[2], L[3]]), atol=1e-10)
    for c in z.runup.components:
        shift = a.sources["mic"][c.name] - z.sources["mic"][c.name]
        assert np.allclose(shift, ac.a_weighting(c.frequency_hz), atol=1e-10)
    # a path's level is the level of that path alone: a file holding only it
    assert set(z.paths["mic"]) == set(bearings)
    alone = noise(train, _file(tmp_path, _paths(["g1"], ["mic"], lambda b, c, r: 1e-3 + 0j * F),
                               name="g1.csv"), weighting="Z", **kw)  # fmt: skip
    assert np.allclose(alone.level_db["mic"]["total"], z.paths["mic"]["g1"], atol=1e-10)


def test_third_octaves_keep_the_energy(train, tmp_path):
    tf = _file(tmp_path, _paths(train.names_of("bearing"), ["mic"], lambda b, c, r: 1e-3 + 0j * F))
    r = noise(train, tf, input="driver", rpm=gt.Sweep(300, 6000, 12), orders=(1, 2, 3))
    centres, L = r.third_octaves("mic")
    assert L.shape == (12, len(centres)) and len(centres) == 34
    # every line lies in 10 Hz - 20 kHz: the bands' energies add up to the total
    assert np.allclose(ac.level_sum(L, axis=1), r.level_db["mic"]["total"], atol=1e-10)
    # the lowest band with sound holds the lowest line
    band = int(np.argmax(L[5] > -np.inf))
    lo, hi = ac.third_octave_edges(centres[band])
    assert lo <= min(r.frequency_hz[c.name][5] for c in r.runup.components) < hi


def test_erp_of_velocity_patches(train, tmp_path):
    # two patches moving with the same transfer: ERP = 1/2 rho c (A1 + A2) |v|^2
    bearings = train.names_of("bearing")
    h = {("p1:x",): 1e-2}
    paths = _paths(bearings, ["s1", "s2"], lambda b, c, r: (h.get((f"{b}:{c}",), 0.0)) + 0j * F)
    tf = _file(tmp_path, paths)
    t = train.copy()
    t.add_receiver("s1", kind="velocity", area=0.02)
    t.add_receiver("s2", kind="velocity", area=0.03)
    assert gt.loads(gt.dumps(t)).receivers == t.receivers  # written back as declared
    r = noise(t, tf, input="driver", rpm=[3000.0], orders=(1,), weighting="Z")
    assert r.receivers == ["ERP"] and r.kinds["ERP"] == "power"
    n_newton = rescale("force", train.units, "SI")
    w = 0.0
    for c in r.runup.components:
        v = 1e-2 * c.bearing_phasors["p1"][0, 0] * n_newton
        w += 0.5 * 1.204 * 343.2 * 0.05 * abs(v) ** 2
    assert float(r.level_db["ERP"]["total"][0]) == pytest.approx(10 * np.log10(w / 1e-12), abs=1e-9)
    assert r.to_dict()["reference"] == {"ERP": "1 pW"}


def test_result_protocol_json_csv_and_plot(train, tmp_path):
    bearings = train.names_of("bearing")
    tf = _file(tmp_path, _paths(bearings, ["mic", "mic2"], lambda b, c, r: 1e-3 + 0j * F))
    r = noise(train, tf, input="driver", rpm=gt.Sweep(100, 6000, 30), orders=(1, 2))
    d = json.loads(r.to_json())
    for key in ("speeds_rpm", "receivers", "level_db", "weighting", "reference", "orders",
                "paths", "units"):  # fmt: skip
        assert key in d
    assert d["weighting"] == "A" and d["reference"]["mic"] == "20 uPa"
    assert set(d["level_db"]["mic"]) == {"1", "2", "total"}
    assert len(d["paths"]["mic"]["p1"]) == 30
    assert d["peaks"]["mic"] and d["peaks"]["mic"][0]["paths"][0][0] in bearings
    out = tmp_path / "noise.csv"
    r.to_csv(out)
    with pytest.raises(Exception, match="exists"):
        r.to_csv(out)
    assert out.read_text().splitlines()[0].startswith("speed_rpm,mic:1_dbA")
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    ax = r.plot(path=tmp_path / "w.png")
    assert (tmp_path / "w.png").exists() and ax is not None
    one = noise(train, tf, input="driver", rpm=gt.Sweep(100, 6000, 5), receivers="mic2")
    assert one.receivers == ["mic2"]
    with pytest.raises(ParameterError, match="no receiver 'nope'"):
        noise(train, tf, input="driver", rpm=[100.0], receivers="nope")
    with pytest.raises(ParameterError, match="weighting"):
        noise(train, tf, input="driver", rpm=[100.0], weighting="C")


# ------------------------------------------------------------ the file contract
def _write(tmp_path, text, name="bad.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_missing_path_is_refused_naming_file_line_and_column(tmp_path):
    p = _write(tmp_path, "frequency_hz,re(p1:x->mic),im(p1:x->mic)\n10,1,0\n20,1,0\n")
    with pytest.raises(TrainFileError, match=r"bad\.csv, line 1, column 2 're\(p1:x->mic\)'"
                       r".*missing path p1:y->mic"):  # fmt: skip
        read_transfers(p)
    p = _write(tmp_path, "frequency_hz,re(p1:x->mic)\n10,1\n20,1\n")
    with pytest.raises(TrainFileError, match=r"line 1, column 2 .*no im\(p1:x->mic\)"):
        read_transfers(p)


def test_non_increasing_frequencies_are_refused(tmp_path):
    text = "# measured\nfrequency_hz,re(p1:x->m),im(p1:x->m),re(p1:y->m),im(p1:y->m)\n"
    text += "10,1,0,1,0\n20,1,0,1,0\n20,1,0,1,0\n"
    p = _write(tmp_path, text)
    with pytest.raises(TrainFileError, match=r"bad\.csv, line 5, column 1 'frequency_hz'.*"
                       r"increase strictly"):  # fmt: skip
        read_transfers(p)
    p = _write(tmp_path, text.replace("20,1,0,1,0\n20,", "20,1,0,1,0\n30,").replace(
        "\n20,1,0,1,0", "\n20,1,x,1,0", 1))  # fmt: skip
    with pytest.raises(TrainFileError, match=r"line 4, column 3 'im\(p1:x->m\)': 'x' is not"):
        read_transfers(p)


def test_band_not_covering_the_run_up_is_refused(train, tmp_path):
    bearings = train.names_of("bearing")
    f = np.geomspace(50.0, 2000.0, 50)
    tf = _file(tmp_path, _paths(bearings, ["mic"], lambda b, c, r: 1e-3 + 0j * f), f=f)
    with pytest.raises(TrainFileError, match=r"tf\.csv, lines 2-51, column 1 'frequency_hz': "
                       r"the file covers 50-2000 Hz"):  # fmt: skip
        noise(train, tf, input="driver", rpm=gt.Sweep(100, 6000, 10), orders=(1,))


def test_point_naming_no_bearing_is_refused(train, tmp_path):
    paths = _paths(["p1", "shaft9"], ["mic"], lambda b, c, r: 1e-3 + 0j * F)
    tf = _file(tmp_path, paths)
    with pytest.raises(TrainFileError, match=r"tf\.csv, line 1, column 6 're\(shaft9:x->mic\)'"
                       r": 'shaft9' names no bearing"):  # fmt: skip
        noise(train, tf, input="driver", rpm=[1000.0])
    with pytest.raises(TrainFileError, match="not found"):
        read_transfers(tmp_path / "missing.csv")


def test_interpolation_is_linear_in_magnitude_and_unwrapped_phase_over_log_f():
    f = np.array([10.0, 100.0, 1000.0])
    # phase winding by 3 rad per decade: unwrapped, the midpoint is half-way
    h = np.array([1.0, 3.0 * np.exp(3j), 5.0 * np.exp(6j)])
    out = interpolate(f, h, [np.sqrt(10 * 100), 100.0, np.sqrt(100 * 1000)])
    assert np.allclose(np.abs(out), [2.0, 3.0, 4.0], rtol=1e-14)
    assert np.allclose(np.angle(out * np.exp(-1.5j)), [0.0, 1.5, 3.0], atol=1e-13)
    assert interpolate(f, np.zeros(3, complex), [50.0])[0] == 0.0


def test_receptance_reciprocity_and_missing_pair(tmp_path):
    f = [1.0, 2.0]
    Yxy = np.array([1e-6 + 1e-7j, 2e-6 + 0j])
    paths = {("a:x", "a:x"): Yxy, ("a:y", "a:y"): Yxy, ("a:x", "a:y"): 3 * Yxy}
    r = read_receptance(_file(tmp_path, paths, f=f), ["a"])
    assert np.array_equal(r.values[:, 0, 1], r.values[:, 1, 0])  # filled by reciprocity
    assert np.array_equal(r.values[:, 1, 0], 3 * Yxy)
    paths = {("a:x", "a:x"): Yxy, ("a:y", "a:y"): Yxy}
    with pytest.raises(TrainFileError, match=r"missing pair a:y->a:x"):
        read_receptance(_file(tmp_path, paths, f=f, name="r2.csv"), ["a"])


def test_uff58_needs_pyuff_or_skips(tmp_path):
    pyuff = pytest.importorskip("pyuff")
    path = tmp_path / "tf.unv"
    f = np.linspace(10.0, 1000.0, 20)
    h = {1: (1e-3 + 2e-4j) * np.exp(-1j * f / 300), 2: 5e-4 + 0j * f}
    uff = pyuff.UFF(str(path))
    for d, data in h.items():
        record = pyuff.prepare_58(
            binary=0, id1="mic", id2="", id3="", id4="", id5="", func_type=4, ver_num=0,
            load_case_id=0, rsp_ent_name="mic", rsp_node=100, rsp_dir=0, ref_ent_name="p1",
            ref_node=1, ref_dir=d, ord_data_type=5, num_pts=len(f), abscissa_spacing=0,
            abscissa_min=0.0, abscissa_inc=0.0, z_axis_value=0.0, abscissa_spec_data_type=18,
            abscissa_len_unit_exp=0, abscissa_force_unit_exp=0, abscissa_temp_unit_exp=0,
            abscissa_axis_units_lab="Hz", ordinate_spec_data_type=0, ordinate_len_unit_exp=0,
            ordinate_force_unit_exp=0, ordinate_temp_unit_exp=0,
            ordinate_axis_units_lab="Pa/N", orddenom_spec_data_type=13,
            orddenom_len_unit_exp=0, orddenom_force_unit_exp=0, orddenom_temp_unit_exp=0,
            orddenom_axis_units_lab="N", z_axis_spec_data_type=0, z_axis_len_unit_exp=0,
            z_axis_force_unit_exp=0, z_axis_temp_unit_exp=0, z_axis_axis_units_lab="",
            data=data, x=f,
        )  # fmt: skip
        uff.write_sets(record, mode="add")
    t = read_transfers(path)
    assert list(t.receivers) == ["mic"] and t.bearings == ("p1",)
    H = t.matrix([10.0, 500.0])
    # UFF stores single precision by default: the values to its 6 digits
    assert np.allclose(H[0, 0, 0], interpolate(f, h[1], [10.0, 500.0]), rtol=1e-5)
    assert np.allclose(H[0, 0, 1], 5e-4, rtol=1e-5)


def test_uff58_negative_directions_negate_the_data(tmp_path, monkeypatch):
    """A UFF direction -1..-5 is the axis pointing the other way: the record is the
    positive component's function times -1 per negated end (the sign convention of
    UFF 58), so x-read through -x must give back the same numbers. pyuff stands in as
    a module returning hand-written records, so this runs without the extra."""
    import sys
    import types

    from geartrain.quantities.transfer_files import _uff_direction, read_uff58

    f = np.linspace(10.0, 1000.0, 5)
    h = (1e-3 + 2e-4j) * np.exp(-1j * f / 300)

    def rec(ref, rsp, data):
        return {"type": 58, "x": f, "data": data, "ref_ent_name": "p1", "ref_node": 1,
                "ref_dir": ref, "rsp_ent_name": "q", "rsp_node": 2, "rsp_dir": rsp}  # fmt: skip

    records = [rec(-1, 2, -h), rec(2, -5, -2 * h), rec(-3, -4, 3 * h), rec(1, 1, h)]

    class UFF:
        def __init__(self, name):
            pass

        def read_sets(self):
            return records

    monkeypatch.setitem(sys.modules, "pyuff", types.SimpleNamespace(UFF=UFF))
    t = read_uff58(tmp_path / "tf.unv")
    assert np.allclose(t.paths[("p1:x", "q:y")], h)
    assert np.allclose(t.paths[("p1:y", "q:my")], 2 * h)
    assert np.allclose(t.paths[("p1:z", "q:mx")], 3 * h)  # two negated ends cancel
    assert np.allclose(t.paths[("p1:x", "q:x")], h)
    assert [_uff_direction(c) for c in (-1, -2, -3, -4, -5)] == [
        ("x", -1), ("y", -1), ("z", -1), ("mx", -1), ("my", -1)]  # fmt: skip
    assert [_uff_direction(c)[1] for c in (1, 2, 3, 4, 5)] == [1] * 5
    assert _uff_direction(0) == ("0", 1) and _uff_direction(7) == ("7", 1)


def test_cli_noise_json_keys_and_errors(train, tmp_path, capsys):
    from geartrain.cli import main

    tf = _file(tmp_path, _paths(train.names_of("bearing"), ["mic"], lambda b, c, r: 1e-3 + 0j * F))
    args = ["noise", TRAIN, "--transfer", str(tf), "--input", "driver", "--rpm", "100:6000:9"]
    assert main([*args, "--json", "--weighting", "Z", "--receiver", "mic"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["weighting"] == "Z" and d["receivers"] == ["mic"] and len(d["speeds_rpm"]) == 9
    assert set(d["level_db"]["mic"]) == {"1", "2", "3", "total"}
    assert main(args) == 0
    assert "L_pA" in capsys.readouterr().out
    assert main([*args[:3], str(tmp_path / "none.csv"), *args[4:]]) == 2
    assert "geartrain: error:" in capsys.readouterr().err
    assert main([*args, "--receiver", "nope"]) == 2


@pytest.mark.slow
def test_the_model_c_noise_example_runs(tmp_path, monkeypatch):
    import runpy
    import sys
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    script = Path(__file__).parents[1] / "examples" / "plot_model_c_noise.py"
    monkeypatch.setattr(sys, "argv", [str(script), str(tmp_path)])
    ns = runpy.run_path(str(script), run_name="__main__")
    r = ns["result"]
    assert r.receivers == ["front", "side", "ERP"] and r.coupled == ["h"]
    assert (tmp_path / "model_c_noise.png").exists()
    # the coupled train's bearings stand on the plate: its bearing forces differ from
    # the same train on rigid supports (the coupling acts), by the receptance it read
    t = gt.load(tmp_path / "model_c_housing.toml")
    assert t.housing_bearings == {b: ("h", b) for b in ("p1", "g1", "p2", "g2")}
    rigid = gt.runup(gt.load(TRAIN), input="driver", rpm=gt.Sweep(300, 6000, 300), orders=(1,))
    a, b = rigid.bearing_force["p1"][1], r.runup.bearing_force["p1"][1]
    assert np.abs(a - b).max() > 0.05 * a.max()


def test_source_detail_splits_ste_and_friction_linearly(train, tmp_path):
    from geartrain.analysis.noise import _source_phasors

    tf = _file(tmp_path, _paths(train.names_of("bearing"), ["mic"], lambda b, c, r: 1e-3 + 0j * F))
    kw = dict(input="driver", rpm=gt.Sweep(200, 6000, 15), orders=(1, 2))
    r = noise(train, tf, sources="detail", **kw)
    assert set(r.source_detail["mic"]) == {
        "STE p1-g1", "friction p1-g1", "STE p2-g2", "friction p2-g2"
    }  # fmt: skip
    # the parts of every excitation add back to it, phasor by phasor (superposition)
    comps = r.runup.components
    parts = _source_phasors(train, r.runup, comps, {**kw, "damping": 0.02, "sense": 1})
    for i, c in enumerate(comps):
        for b, v in c.bearing_phasors.items():
            total = sum(p[0][i][b] for p in parts.values())
            assert np.abs(total - v).max() <= 1e-12 * np.abs(v).max()
    # without friction there is no friction source, and each mesh's STE is its group
    quiet = train.copy()
    for m in ("p1-g1", "p2-g2"):
        quiet.set(m, "friction", 0.0)
    q = noise(quiet, tf, sources="detail", **kw)
    assert set(q.source_detail["mic"]) == {"STE p1-g1", "STE p2-g2"}
    e = sum(10 ** (q.sources["mic"][c.name] / 10) for c in comps if "p1-g1" in c.meshes)
    assert np.allclose(10 ** (q.source_detail["mic"]["STE p1-g1"] / 10), e, rtol=1e-10)
    with pytest.raises(ParameterError, match="sources"):
        noise(train, tf, sources="all", **kw)


def test_a_spreadsheets_byte_order_mark_is_not_part_of_the_header(tmp_path):
    """A spreadsheet's "CSV UTF-8" starts with a byte-order mark: the file reads as the
    same file without it (it was refused: no 'frequency_hz' column)."""
    h = {("p1:x", "mic"): np.full(F.size, 1e-3 + 2e-4j), ("p1:y", "mic"): np.full(F.size, 5e-4)}
    plain = _file(tmp_path, h)
    marked = tmp_path / "bom.csv"
    marked.write_bytes(b"\xef\xbb\xbf" + plain.read_bytes())
    a, b = read_transfers(plain), read_transfers(marked)
    assert a.bearings == b.bearings == ("p1",) and list(a.receivers) == list(b.receivers)
    np.testing.assert_array_equal(a.table.frequency_hz, b.table.frequency_hz)
    assert a.table.paths.keys() == b.table.paths.keys()
    for k in a.table.paths:
        np.testing.assert_array_equal(a.table.paths[k], b.table.paths[k])
