"""Fixes of the sampling and study-command layer found by review: Sobol indices of an
output with a nonzero mean (against the closed form and scipy.stats.sobol_indices), the
far tails of a truncated normal (against scipy.stats.truncnorm), component names that
hold '.' or '=' in --vary, overlapping change keys, and flags refused by name."""

import argparse
import math
import random

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis.sampling import (
    Dist,
    Sampler,
    field_key,
    sobol,
    sobol_indices,
    study_command,
)
from geartrain.errors import GearTrainError, ResourceError


def _args(**kw):
    base = dict(
        vary=["p1.bearing.kx=normal(82e4, 5%)"],
        samples=8,
        outputs="mode6_hz",
        method="lhs",
        seed=0,
        fmin=10.0,
        fmax=20000.0,
        points=50,
        workers=None,
        scheduler=None,
    )
    return argparse.Namespace(**(base | kw))


# ------------------------------------------------------------------ item 2: Sobol


def test_sobol_indices_do_not_depend_on_the_outputs_mean():
    # y = c + x1 + x2, x uniform on (0, 1): S1 = S2 = ST1 = ST2 = 1/2 for every c
    d = [Dist("uniform", 0, 1)] * 2
    runs = [sobol_indices(lambda x: (c + x[0] + x[1])[None], d, 256, seed=1) for c in (0, 1e3, 1e6)]
    for r in runs:
        np.testing.assert_allclose(r.first_order, runs[0].first_order, rtol=0, atol=1e-8)
        np.testing.assert_allclose(r.total_order, runs[0].total_order, rtol=0, atol=1e-8)
        np.testing.assert_allclose(r.first_order_ci, runs[0].first_order_ci, rtol=0, atol=1e-8)
    np.testing.assert_allclose(runs[2].first_order[0], [0.5, 0.5], atol=2e-2)
    np.testing.assert_allclose(runs[2].total_order[0], [0.5, 0.5], atol=2e-2)
    lo, hi = runs[2].first_order_ci[:, 0]
    assert np.all(lo <= 0.5) and np.all(hi >= 0.5) and np.all(hi - lo < 0.5)


def test_sobol_indices_agree_with_scipy_on_an_offset_ishigami():
    stats = pytest.importorskip("scipy.stats")
    a, b = 7.0, 0.1

    def f(x):  # Ishigami, shifted far from 0 (a frequency's scale)
        return 1e4 + np.sin(x[0]) + a * np.sin(x[1]) ** 2 + b * x[2] ** 4 * np.sin(x[0])

    V1, V2 = 0.5 * (1 + b * np.pi**4 / 5) ** 2, a**2 / 8
    V13 = b**2 * np.pi**8 * (1 / 18 - 1 / 50)
    V = V1 + V2 + V13
    n = 2**12
    r = sobol_indices(f, [Dist("uniform", -np.pi, np.pi)] * 3, n, seed=7, resamples=20)
    np.testing.assert_allclose(r.first_order[0], [V1 / V, V2 / V, 0.0], atol=2e-2)
    np.testing.assert_allclose(r.total_order[0], [(V1 + V13) / V, V2 / V, V13 / V], atol=2e-2)
    # scipy as a second implementation, same function and sample size
    u = stats.uniform(-np.pi, 2 * np.pi)
    s = stats.sobol_indices(func=f, n=n, dists=[u] * 3, rng=np.random.default_rng(7))
    np.testing.assert_allclose(r.first_order[0], s.first_order, atol=3e-2)
    np.testing.assert_allclose(r.total_order[0], s.total_order, atol=3e-2)


def test_sobol_refuses_bad_bootstrap_settings_by_name():
    t = gt.models.model_c()
    fields = {"p1.bearing.kx": "normal(82e4, 5%)"}
    for kw, fragment in (
        (dict(confidence=1.5), "confidence"),
        (dict(confidence=float("nan")), "confidence"),
        (dict(confidence=0), "confidence"),
        (dict(resamples=0), "resamples"),
        (dict(resamples=-1), "resamples"),
        (dict(resamples=2.5), "resamples"),
        (dict(seed=-1), "seed"),
    ):
        with pytest.raises(gt.ParameterError, match=fragment):
            sobol(t, fields, ("mode6_hz",), n=64, **kw)
        with pytest.raises(gt.ParameterError, match=fragment):
            sobol_indices(lambda x: x[:1], [Dist("uniform", 0, 1)], 64, **kw)


# ------------------------------------------------------------------ item 3: truncated normal


def test_truncated_normal_tails_agree_with_scipy():
    stats = pytest.importorskip("scipy.stats")
    rng = random.Random(3)
    cases = [(0, 1, 10, 11), (0, 1, 8, 9), (0, 1, 8.5, math.inf), (0, 1, 7, math.inf)]
    cases += [(0, 1, -11, -10), (0, 1, -math.inf, -30), (0, 1, 35, math.inf)]
    cases += [(82e4, 41000, 1.3e6, 1.4e6), (5, 2, -math.inf, 6), (5, 2, 4, math.inf)]
    for _ in range(60):  # a seeded fuzz: either side, near and far, narrow and wide
        mean, sd = rng.uniform(-1e3, 1e3), 10 ** rng.uniform(-3, 3)
        z = rng.uniform(-25, 25)
        w = 10 ** rng.uniform(-2, 1.5)
        lo, hi = (z, z + w) if rng.random() < 0.8 else (z, math.inf)
        if rng.random() < 0.5:
            lo, hi = -hi, -lo
        cases.append((mean, sd, mean + sd * lo, mean + sd * hi))
    u = np.array([1e-9, 1e-4, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1 - 1e-4, 1 - 1e-9])
    for mean, sd, low, high in cases:
        d = Dist("normal", mean, sd, low, high)
        ref = stats.truncnorm((low - mean) / sd, (high - mean) / sd, loc=mean, scale=sd)
        where = f"normal({mean}, {sd}, {low}, {high})"
        np.testing.assert_allclose(d.ppf(u), ref.ppf(u), rtol=1e-10, atol=0, err_msg=where)
        assert d.mean() == pytest.approx(float(ref.mean()), rel=1e-10), where
        x = d.ppf(u)
        assert np.all((x >= low) & (x <= high)) and np.all(np.diff(x) >= 0), where


def test_a_far_upper_tail_study_has_its_spread():
    # the reviewer's case: kx truncated 12 to 14 sd above its mean
    t = gt.models.model_c()
    r = study_command(t, _args(vary=["p1.bearing.kx=normal(82e4, 5%, 1.3e6, 1.4e6)"], samples=20))
    s = Sampler(t, {"p1.bearing.kx": "normal(82e4, 5%, 1.3e6, 1.4e6)"}, 20)
    x = np.concatenate(list(s.samples()))[:, 0]
    assert 1.3e6 < x.min() < 1.31e6 and np.unique(x).size == 20
    assert r.moments.std[0] > 0 and r.moments.min[0] < r.moments.max[0]


# ------------------------------------------------------------------ item 5, 6: seed, memory


def test_a_bad_seed_is_refused_by_name():
    t = gt.models.model_c()
    for seed in (-1, "abc", 1.5, True):
        with pytest.raises(gt.ParameterError, match="seed"):
            Sampler(t, {"p1.bearing.kx": "normal(82e4, 5%)"}, 4, seed=seed)
    with pytest.raises(gt.ParameterError, match="--seed"):
        study_command(t, _args(seed=-1))


def test_a_latin_hypercube_beyond_memory_is_refused(monkeypatch):
    monkeypatch.setenv("GEARTRAIN_MEMORY_LIMIT", "1G")
    t = gt.models.model_c()
    # 32 bytes a sample and field: 1e9 samples need ~30 GiB
    with pytest.raises(ResourceError, match="--samples 1000000000 --method lhs.*method mc"):
        study_command(t, _args(samples=10**9))
    Sampler(t, {"p1.bearing.kx": "normal(82e4, 5%)"}, 10**9, method="mc")  # streamed
    Sampler(t, {"p1.bearing.kx": "normal(82e4, 5%)"}, 10**6)  # 32 MB


def test_a_latin_hypercube_in_blocks_gives_the_same_numbers():
    t = gt.models.model_c()
    fields = {"p1.bearing.kx": "normal(82e4, 5%)", "g1.mass": "uniform(0.0106, 10%)"}
    s = Sampler(t, fields, 3 * Sampler.BLOCK + 5, seed=2)
    blocks = list(s.samples())
    assert [len(b) for b in blocks] == [Sampler.BLOCK] * 3 + [5]
    from scipy.stats import qmc

    u = qmc.LatinHypercube(2, seed=2).random(3 * Sampler.BLOCK + 5)
    whole = np.column_stack([d.ppf(u[:, j]) for j, d in enumerate(s.dists)])
    assert np.array_equal(np.concatenate(blocks), whole)


# ------------------------------------------------------------------ item 10: names with . and =


def test_vary_reaches_components_named_with_equals_and_dots():
    t = gt.models.model_c()
    assert field_key(t, "driver=p1.stiffness") == ("driver=p1", "stiffness")
    k = t.attrs_of("element", "driver=p1")["stiffness"]
    r = study_command(t, _args(vary=[f"driver=p1.stiffness = normal({k}, 5%)"], samples=16))
    assert r.fields == {"driver=p1.stiffness": str(Dist("normal", k, 0.05 * k))}
    beam = gt.load("examples/friswell_rotor.toml")
    assert field_key(beam, "s.e1.bending_stiffness") == ("s.e1", "bending_stiffness")
    ei = beam.attrs_of("element", "s.e1")["bending_stiffness"]
    # a stiffer element raises the lowest frequency: the study's value reaches the beam
    # the ends of the range bound the sampled frequencies: the value reaches the beam
    ends = {
        "lo": {("s.e1", "bending_stiffness"): ei},
        "hi": {("s.e1", "bending_stiffness"): 4 * ei},
    }
    fr = gt.Study(beam, ends).run(()).frequencies_hz
    lo, hi = (np.sort(f[f > 0])[0] for f in fr)
    vary = [f"s.e1.bending_stiffness=uniform({ei}, {4 * ei})"]
    s = study_command(beam, _args(vary=vary, outputs="mode1_hz", samples=4))
    assert lo - 1e-9 <= s.moments.min[0] < s.moments.max[0] <= hi + 1e-9


def test_an_ambiguous_component_name_is_refused():
    t = gt.GearTrain("ambiguous")
    t.add_gear("a", mass=1.0, inertia=1e-3, base_radius=0.05, bearing=(1e7, 1e7))
    t.add_gear("a.bearing", mass=1.0, inertia=1e-3, base_radius=0.05, bearing=(1e7, 1e7))
    t.add_mesh("a", "a.bearing", stiffness=1e8)
    # one reading: the gear 'a' has no field 'bearing.mass'
    assert field_key(t, "a.bearing.mass") == ("a.bearing", "mass")
    # two: a's inline bearing's kx, or the inline bearing of the gear 'a.bearing'
    with pytest.raises(gt.TopologyError, match="ambiguous.*'a'.*'bearing.kx'.*'a.bearing'.*'kx'"):
        field_key(t, "a.bearing.kx")
    with pytest.raises(gt.TopologyError, match="--vary a.bearing.kx: .*ambiguous"):
        study_command(t, _args(vary=["a.bearing.kx=normal(1e7, 5%)"], outputs="mode1_hz"))
    with pytest.raises(gt.TopologyError, match="no field"):
        field_key(t, "a.colour")


# ------------------------------------------------------------------ item 11: overlaps


def test_a_scale_and_an_explicit_value_give_one_answer_in_either_order():
    t = gt.models.model_c()
    kx = ("p1", "bearing.kx")
    one = gt.Study(t, {"a": {"bearing_scale": 2.0, kx: 1e6}}).run(()).frequencies_hz
    two = gt.Study(t, {"a": {kx: 1e6, "bearing_scale": 2.0}}).run(()).frequencies_hz
    # the definition (docs/studies.md): the scale multiplies the explicit value
    ref = gt.models.model_c()
    for e in ref.elements("bearing"):
        for f in ("kx", "ky", "kz", "ktx", "kty"):
            if f in e.attrs and not isinstance(e.attrs[f], str) and e.attrs[f]:
                ref.set(e.name, f, 2.0 * e.attrs[f])
    ref.set("p1", "bearing.kx", 2e6)
    want = gt.Study(ref, {"a": {}}).run(()).frequencies_hz
    np.testing.assert_array_equal(one, two)
    np.testing.assert_allclose(one, want, rtol=1e-9)


def test_two_keys_for_one_field_are_refused():
    t = gt.models.model_c()
    for case in (
        {("p1", "bearing.kx"): 1e6, ("p1", "kx"): 2e6},
        {("p1", "bearing.kx"): 1e6, "kx": 2e6},
        {"kx": 2e6, ("p1", "bearing.kx"): 1e6},
    ):
        with pytest.raises(gt.ParameterError, match="both set p1.kx"):
            gt.Study(t, {"a": case}).run(())
    with pytest.raises(gt.ParameterError, match="given twice"):
        Sampler(
            t, {"p1.bearing.kx": "normal(82e4, 5%)", ("p1", "bearing.kx"): "normal(82e4, 5%)"}, 4
        )
    with pytest.raises(gt.ParameterError, match="--vary p1.bearing.kx: given twice"):
        study_command(
            t, _args(vary=["p1.bearing.kx=normal(82e4, 5%)", "p1.bearing.kx=uniform(8e5, 9e5)"])
        )


# ------------------------------------------------------------------ item 16: flags by name


@pytest.mark.parametrize(
    "kw, fragment",
    [
        (dict(vary=["zeta=uniform(-0.1,0.1)"]), r"--vary zeta=uniform\(-0.1,0.1\): .*>= 0"),
        (dict(vary=["bearing_scale=normal(1, 0.5)"]), "--vary bearing_scale.*truncate"),
        (dict(vary=["p1.bearing.kx=uniform(0, 1e6)"]), "--vary p1.bearing.kx.*> 0"),
        (dict(vary=["pin_scale=normal(1, 0.1, 0.5, 1.5)"]), "--vary pin_scale.*pin"),
        (dict(outputs="mode99_hz"), "--outputs: .*mode99_hz.*fewer flexible modes"),
        (dict(outputs=""), "--outputs: give at least one"),
        (dict(outputs=" , "), "--outputs: give at least one"),
        (dict(outputs="mode6_hz,,mode7_hz"), "--outputs .*empty"),
        (dict(outputs="peak_force,peak_force"), "--outputs: peak_force given twice"),
    ],
)
def test_study_flags_are_refused_by_name_before_the_numerics(kw, fragment):
    with pytest.raises(GearTrainError, match=fragment):
        study_command(gt.models.model_c(), _args(**kw))


def test_a_bounded_field_within_its_bounds_is_taken():
    t = gt.models.model_c()
    r = study_command(t, _args(vary=["zeta=uniform(0, 0.05)"], outputs="mode6_hz", samples=4))
    assert r.moments.n == 4
    r = study_command(t, _args(vary=["bearing_scale=normal(1, 0.1)"], samples=4))
    assert r.moments.n == 4


def test_fuzzed_vary_strings_fail_only_by_name():
    t = gt.models.model_c()
    valid = [
        "p1.bearing.kx=normal(82e4, 5%)",
        "driver=p1.stiffness=uniform(1e5, 2e5)",
        "bearing_scale=normal(1, 0.1, 0.8, 1.2)",
        "g1.mass=uniform(0.0106, 10%)",
        "zeta=uniform(0.01, 0.03)",
        "p1-g1.stiffness=normal(2.77e6, 1e5)",
    ]
    alphabet = "=.,()%- 0123456789eEinfaxnormaluniform_p1g"
    rng = random.Random(11)
    failures = 0
    for _ in range(400):
        s = list(rng.choice(valid))
        for _ in range(rng.randint(1, 4)):
            op, i = rng.random(), rng.randrange(len(s) + 1)
            if op < 0.4 and s:
                del s[min(i, len(s) - 1)]
            elif op < 0.8:
                s.insert(i, rng.choice(alphabet))
            else:
                s[i:i] = rng.choice(valid)[: rng.randrange(12)]
        item = "".join(s)
        try:
            # samples=0: everything is parsed and checked, then refused before sampling
            study_command(t, _args(vary=[item], samples=0))
        except GearTrainError as err:
            failures += 1
            assert str(err).startswith(("--vary", "--samples")), (item, str(err))
        else:
            raise AssertionError(f"{item!r}: samples=0 was not refused")
    assert failures == 400


@pytest.mark.parametrize(
    "outputs, error, fragment",
    [(("mode99_hz",), "TopologyError", "fewer flexible modes"),
     ((), "ParameterError", "give a list"), ("mode1_hz", "ParameterError", "give a list"),
     (("nope",), "ParameterError", "nope")],
)  # fmt: skip
def test_sobol_and_tolerance_check_their_outputs_before_sampling(outputs, error, fragment,
                                                                 monkeypatch):  # fmt: skip
    """sobol() checked its outputs only after the whole Saltelli evaluation (a mode past
    the train's, an empty list that gave an empty result); both Python entry points now
    check them first, as the study command does (the study is made to fail here)."""
    import geartrain.analysis.sampling as sampling

    def never(*a, **k):
        raise AssertionError("a study ran before the outputs were checked")

    monkeypatch.setattr(sampling, "Study", never)
    t = gt.models.model_c()
    fields = {"p1.bearing.kx": "normal(82e4, 5%)"}
    calls = ((lambda: sampling.sobol(t, fields, outputs, n=64), "sobol: outputs"),
             (lambda: sampling.tolerance(t, fields, 8, outputs), "tolerance: outputs"))  # fmt: skip
    for call, where in calls:
        with pytest.raises(getattr(gt, error), match=f"{where}: .*{fragment}"):
            call()


@pytest.mark.parametrize("low, high", [(-0.5, math.inf), (-3.0, 50.0), (1.0, math.inf),
                                       (-math.inf, 0.5), (-50.0, 3.0), (8.0, 9.0)])  # fmt: skip
def test_a_truncated_normals_quantile_reaches_its_bounds(low, high):
    """At u = 1 (and 0) the quantile is the bound: it was NaN for (-0.5, inf) and 8.93
    for (-3, 50), where scipy.stats.truncnorm gives inf and 50; inside, scipy's."""
    from scipy.stats import truncnorm

    d = Dist("normal", 0.0, 1.0, low, high)
    assert d.ppf(0.0) == low and d.ppf(1.0) == high
    u = np.array([1e-12, 1e-6, 0.3, 0.5, 0.9, 1 - 1e-6])
    np.testing.assert_allclose(d.ppf(u), truncnorm(low, high).ppf(u), rtol=1e-10, atol=1e-12)
