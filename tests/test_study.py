"""Parameter studies: batched cases equal the same cases run one by one."""

from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest
from compare import kind_scaled_error

import geartrain as gt

GRID = (10, 20000, 300)
CASES = {
    "I": {},
    "II": {"friction": 0.15},
    "III": {"ste": 250e-6},
    "IV": {"zeta": 0.05},
    "V": {"bearing_scale": 1.2},
    "VI": {"friction": {"p1-g1": 0.15}, "ste": {"g1-g2": 1e-5}},
    "VII": {("p1", "bearing.kx"): 9e5, ("p1-g1", "stiffness"): 3e6, ("g1", "inertia"): 0.02},
    "VIII": {("g2", "base_radius"): 1.5, ("g1-g2", "angle"): 10.0, ("g2", "mass"): 6e-3},
}


def one_by_one(base, changes):
    t, zeta = base.copy(), 0.01
    for key, value in changes.items():
        if key == "zeta":
            zeta = value
        elif key == "bearing_scale":
            t.scale_bearings(value)
        elif key in ("ste", "friction"):
            values = value if isinstance(value, dict) else {m: value for m in t.meshes}
            for m, v in values.items():
                t.set(m, key, v)
        else:
            t.set(*key, value)
    return gt.frf(t, GRID, damping=zeta), t.modes().frequencies_hz


def test_batched_study_equals_cases_run_one_by_one():
    base = gt.models.model_b()
    result = gt.Study(base, CASES).run(GRID)
    assert result.names == list(CASES)
    for i, (name, changes) in enumerate(CASES.items()):
        single, freqs = one_by_one(base, changes)
        batched = result.case(name)
        assert batched.outputs == single.outputs
        # same numbers up to summation order (batched dense vs sparse recovery products)
        assert kind_scaled_error(batched, single) <= 1e-12, name
        np.testing.assert_allclose(result.frequencies_hz[i], freqs, rtol=1e-12, atol=1e-9)


def test_chunks_and_executors_give_identical_numbers():
    base = gt.models.model_c()
    rng = np.random.default_rng(3)
    cases = {
        f"v{i}": {
            ("p1", "bearing.kx"): 82e4 * rng.uniform(0.8, 1.2),
            "zeta": rng.uniform(0.005, 0.05),
        }
        for i in range(12)
    }
    study = gt.Study(base, cases)
    reduce = lambda r: r.bearing_force_sum().max(axis=-1)  # noqa: E731
    a = study.run(GRID, reduce=reduce, chunk=12)
    b = study.run(GRID, reduce=reduce, chunk=5)
    with ProcessPoolExecutor(2) as ex:
        c = study.run(GRID, outputs=["bearing_force"], reduce=_peak, chunk=4, executor=ex)
    assert np.array_equal(a.reduced, b.reduced)
    np.testing.assert_allclose(c.reduced, a.reduced, rtol=1e-13)
    assert np.array_equal(a.frequencies_hz, c.frequencies_hz)


def test_default_chunk_follows_the_response_size(monkeypatch):
    import geartrain.analysis.study as study_module

    base = gt.models.model_c()
    cases = {f"s{i}": {"bearing_scale": 0.9 + 0.02 * i} for i in range(10)}
    study = gt.Study(base, cases)
    whole = study.run(GRID, outputs=["bearing_force"], chunk=10)
    n_out = len(whole.response.outputs)  # 4 gears, LOA and OLOA
    # room for three cases' complex responses, and a bit
    monkeypatch.setattr(study_module, "CHUNK_BYTES", 3 * 16 * 300 * n_out + 100)
    auto = study.run(GRID, outputs=["bearing_force"])
    assert n_out == 8 and auto.info["chunks"] == 4  # 3 + 3 + 3 + 1
    assert np.array_equal(auto.response.values, whole.response.values)
    monkeypatch.setattr(study_module, "CHUNK_BYTES", 1)
    assert study.run((), chunk=None).info["chunks"] == 1  # modes only: no response to size
    assert study.run(GRID, outputs=["bearing_force"]).info["chunks"] == 10  # one case each


def _peak(r):  # module level: process pools pickle it
    return r.bearing_force_sum().max(axis=-1)


def test_modes_only_and_progress(capsys):
    r = gt.Study(
        gt.models.model_a(), {"soft": {"bearing_scale": 0.8}, "stiff": {"bearing_scale": 1.2}}
    )
    out = r.run((), progress=True)
    assert out.response is None and out.frequencies_hz.shape == (2, 8)
    assert "2 cases" in capsys.readouterr().err
    # stiffer bearings: every support mode rises
    assert np.all(out.frequencies_hz[1, 3:7] > out.frequencies_hz[0, 3:7])


@pytest.mark.parametrize(
    "cases, error, fragment",
    [
        ({}, gt.ParameterError, "at least one case"),
        ({"a": {"zeta": -1}}, gt.ParameterError, "zeta must be >= 0"),
        ({"a": {"bearing_scale": 0}}, gt.ParameterError, "bearing_scale must be > 0"),
        ({"a": {"friction": {"nope": 0.1}}}, gt.TopologyError, "unknown mesh 'nope'"),
        ({"a": {("p1", "colour"): 1}}, gt.TopologyError, "no field 'colour'"),
        ({"a": {("p1", "mass"): -1}}, gt.ParameterError, "mass must be >= 0"),
        ({"a": {"speed": 3}}, gt.ParameterError, "unknown change 'speed'"),
        ({"a": 3}, gt.ParameterError, "changes must be a mapping"),
    ],
)
def test_bad_study_input(cases, error, fragment):
    with pytest.raises(error, match=fragment.replace("(", r"\(")):
        gt.Study(gt.models.model_a(), cases)


def test_study_plot_overlays_every_case(tmp_path):
    r = gt.Study(gt.models.model_b(), {"I": {}, "II": {"friction": 0.15}}).run((10, 20000, 50))
    ax = r.plot(lambda resp: resp.bearing_force("p1"), ylabel="force (lbf)", title="t")
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["I", "II"]
    assert len(ax.get_lines()) == 2 and ax.get_xscale() == "log"


def test_a_reduced_run_sweeps_its_chunk_in_slices_with_the_same_numbers(monkeypatch):
    """A reduced run sets up a large chunk once and sweeps it a few cases at a time
    (study.SWEEP_BYTES): each case gets the bits it gets swept whole, or kept."""
    import geartrain.analysis.study as study_module

    base = gt.models.model_c()
    rng = np.random.default_rng(5)
    cases = {
        f"v{i}": {("p1", "bearing.kx"): 82e4 * rng.uniform(0.8, 1.2), "zeta": 0.01 + 0.001 * i}
        for i in range(11)
    }
    kept = gt.Study(base, cases).run(GRID, outputs=["bearing_force"], chunk=11)
    whole = gt.Study(base, cases).run(GRID, outputs=["bearing_force"], reduce=_peak, chunk=11)
    monkeypatch.setattr(study_module, "SWEEP_BYTES", 3 * 16 * 300 * 8)  # three cases a slice
    seen = []

    def spy(r):
        seen.append(len(r.info["cases"]))
        return _peak(r)

    sliced = gt.Study(base, cases).run(GRID, outputs=["bearing_force"], reduce=spy, chunk=11)
    assert seen == [3, 3, 3, 2]
    assert np.array_equal(sliced.reduced, whole.reduced)
    assert np.array_equal(sliced.reduced, kept.response.bearing_force_sum().max(axis=-1))
    # and the default chunk of a reduced run holds many slices (the set-up amortised)
    assert (
        gt.Study(base, cases).run(GRID, outputs=["bearing_force"], reduce=spy).info["chunks"] == 1
    )


def _batched_model_c():
    """Model C batched over five bearing stiffnesses of p1 (2 % damping) and the
    default excitation's inputs at 10 Hz: ``(base, kx, analysis, inputs)``."""
    from geartrain.analysis.harmonic import HarmonicAnalysis
    from geartrain.numeric.assembly import assemble, element_groups

    base = gt.models.model_c()
    kx = np.linspace(7e5, 9e5, 5)
    groups = element_groups(base, {("element", "p1", "kx"): kx})
    a = HarmonicAnalysis.from_system(
        base, assemble(base, groups, validate=False), zeta=np.full(5, 0.02)
    )
    u = np.broadcast_to(a.amplitudes(gt.Excitation(), np.array([10.0]))[..., 0, :], (5, 12))
    return base, kx, a, u


def test_a_batched_response_gives_its_magnitudes_without_forming_its_values():
    """A batch's response computes its outputs when first read; until then its
    bearing-force magnitudes come straight from the modal data (a reduce that reads
    only them never forms the complex outputs), with the bits the outputs give."""
    import pickle

    base, kx, a, u = _batched_model_c()
    lazy, read = a.response(GRID, inputs=u), a.response(GRID, inputs=u)
    want = (read.values, read.bearing_force_sum(), read.bearing_force("g1"))
    total, g1 = lazy.bearing_force_sum(), lazy.bearing_force("g1")
    assert lazy.__dict__.get("_values") is None  # not formed
    assert np.array_equal(total, want[1]) and np.array_equal(g1, want[2])
    # a single train's magnitudes of the same case: to rounding (another summation)
    t = base.copy()
    t.set("p1", "bearing.kx", kx[3])
    one = gt.frf(t, GRID, damping=0.02)
    assert np.abs(g1[3] - one.bearing_force("g1")).max() <= 1e-12 * one.bearing_force("g1").max()
    again = pickle.loads(pickle.dumps(lazy))  # pickled as a plain response, with its values
    assert type(again) is gt.Response and repr(lazy).startswith("<Response:")
    assert np.array_equal(again.values, want[0]) and np.array_equal(lazy.values, want[0])


def test_a_study_whose_squared_forces_overflow_keeps_finite_magnitudes():
    """|F|^2 overflows beyond 1.3e154: the magnitudes from the modal data are then not
    finite, and the study takes the outputs' scaled path (as a single train does),
    1e160 times the study of ste = 5e-5 by linearity."""
    base = gt.models.model_a()
    for e in base.elements("mesh"):
        base.set(e.name, "friction", 0.0)
    cases = {"a": {"ste": 5e-5}, "b": {"ste": 4e-5}}
    big = {n: {"ste": c["ste"] * 1e160} for n, c in cases.items()}
    run = lambda cs: gt.Study(base, cs).run(GRID, reduce=_total).reduced  # noqa: E731
    small, large = run(cases), run(big)
    assert np.isfinite(large).all() and large.max() > 1e154
    np.testing.assert_allclose(large, 1e160 * small, rtol=0, atol=1e-12 * 1e160 * small.max())


def _total(r):
    return r.bearing_force_sum()


def test_a_slice_of_a_batched_analysis_answers_as_the_batch():
    base, kx, a, u = _batched_model_c()
    whole = a.response(GRID, inputs=u)
    part = a._cases(slice(1, 4)).response(GRID, inputs=u[1:4])
    assert part.values.shape[0] == 3
    assert np.array_equal(part.values, whole.values[1:4])


def test_a_study_refuses_to_vary_an_ste_a_series_overrules():
    """A mesh whose STE is a series (``ste_orders``, or computed from the teeth) takes its
    amplitudes from the series, so a study's ``ste`` column would change nothing: every
    case would give the base train's answer. The study refuses it naming the mesh and
    why, by every way of naming the field; a plain ``ste`` varies as one train would."""
    from test_contact_chain import TRAIN

    contact = gt.loads(TRAIN)
    (mesh,) = contact.meshes
    series = gt.models.model_c()
    series.set("p1-g1", "ste", 0.0)
    series.set("p1-g1", "ste_orders", {"amplitude": [1e-4, 2e-5]})
    for train, m, why in ((contact, mesh, "computed from the teeth"),
                          (series, "p1-g1", "per order by ste_orders")):  # fmt: skip
        for changes in ({"ste": 1e-6}, {(m, "ste"): 1e-6}, {"ste": {m: 1e-6}}):
            with pytest.raises(gt.ParameterError, match=f"'{m}': a study cannot vary ste: .*{why}"):
                gt.Study(train, {"a": changes}).run(GRID)
    # the mesh without a series is varied as before: the case = the train set alone
    r = gt.Study(series, {"a": {("p2-g2", "ste"): 3e-5}}).run(GRID)
    alone = series.copy()
    alone.set("p2-g2", "ste", 3e-5)
    ref = gt.frf(alone, GRID, damping=0.01)
    np.testing.assert_allclose(r.case("a").bearing_force("p1"), ref.bearing_force("p1"), rtol=1e-12)
