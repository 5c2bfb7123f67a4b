"""Streamed studies: a generator of cases, chunks in flight, folds combined as a tree;
the numbers are those of the same cases given as a mapping, in one process."""

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis import study as study_module
from geartrain.analysis.sampling import Moments, Outputs

GRID = (10, 20000, 200)


def cases(n, seed=3):
    base = gt.models.model_c()
    rng = np.random.default_rng(seed)
    for i in range(n):
        yield (
            f"v{i}",
            {
                ("p1", "bearing.kx"): 82e4 * rng.uniform(0.8, 1.2),
                ("g2", "bearing.ky"): base.support("g2")["ky"] * rng.uniform(0.8, 1.2),
                "zeta": rng.uniform(0.005, 0.05),
            },
        )


PEAKS = Outputs(("peak_force", "mode1_hz"))
MOMENTS = Outputs(("peak_force", "mode1_hz"), moments=True)


def test_a_stream_gives_the_numbers_of_the_same_mapping_bit_for_bit():
    base = gt.models.model_c()
    mapping = gt.Study(base, dict(cases(40))).run(GRID, reduce=PEAKS, chunk=7)
    stream = gt.Study(base, cases(40)).run(GRID, reduce=PEAKS, chunk=7)
    assert stream.names == mapping.names
    assert np.array_equal(stream.reduced, mapping.reduced)
    assert np.array_equal(stream.frequencies_hz, mapping.frequencies_hz)
    # and the per-case outputs are those of the response: its peak, its lowest mode
    full = gt.Study(base, dict(cases(40))).run(GRID, outputs=["bearing_force"])
    assert np.array_equal(mapping.reduced[:, 0], full.response.bearing_force_sum().max(-1))
    fr = full.frequencies_hz
    assert np.array_equal(mapping.reduced[:, 1], np.min(np.where(fr > 0, fr, np.inf), -1))


def test_a_stream_is_read_no_further_ahead_than_the_chunks_in_flight():
    pulled = [0]
    seen = []

    def counted():
        for pair in cases(60):
            pulled[0] += 1
            yield pair

    def spy(r):
        seen.append(pulled[0])  # cases read when this chunk is reduced
        return PEAKS(r)

    gt.Study(gt.models.model_c(), counted()).run(GRID, reduce=spy, chunk=10)
    # in this process each chunk is solved as soon as it is read: one chunk ahead at most
    assert seen == [10 * (k + 1) for k in range(6)]


def test_a_fold_combines_chunks_as_a_tree_and_equals_the_whole():
    base = gt.models.model_c()
    per_case = gt.Study(base, cases(50)).run(GRID, reduce=PEAKS, chunk=50).reduced
    fold = gt.Study(base, cases(50)).run(GRID, reduce=MOMENTS, combine=Moments.combine, chunk=6)
    whole = Moments.of(per_case)
    assert fold.reduced.n == 50 and fold.info["chunks"] == 9 and fold.names == []
    np.testing.assert_allclose(fold.reduced.mean, whole.mean, rtol=1e-13)
    # (the lowest mode hardly moves with the bearings: its spread is rounding, 1e-10 of it)
    assert np.all(np.abs(fold.reduced.std - whole.std) <= 1e-9 * whole.std + 1e-12 * whole.mean)
    assert np.array_equal(fold.reduced.max, per_case.max(0))
    # the tree's shape depends on the count alone: ((1 2) (3 4)) ((5 6) 7) ...
    order = []
    tree = study_module._Tree(lambda a, b: order.append((a, b)) or f"({a} {b})")
    for k in range(1, 8):
        tree.push(str(k))
    assert tree.result() == "(((1 2) (3 4)) ((5 6) 7))"


def test_a_process_pool_gives_the_numbers_of_one_process_bit_for_bit():
    base = gt.models.model_c()
    one = gt.Study(base, cases(48)).run(GRID, reduce=MOMENTS, combine=Moments.combine, chunk=6)
    with study_module.process_pool(2) as ex:
        two = gt.Study(base, cases(48)).run(
            GRID, reduce=MOMENTS, combine=Moments.combine, chunk=6, executor=ex, in_flight=3
        )
        per = gt.Study(base, cases(48)).run(GRID, reduce=PEAKS, chunk=6, executor=ex)
    for a in ("n", "mean", "m2", "min", "max"):
        assert np.array_equal(getattr(one.reduced, a), getattr(two.reduced, a)), a
    assert np.array_equal(
        per.reduced, gt.Study(base, cases(48)).run(GRID, reduce=PEAKS, chunk=6).reduced
    )


def _profiler_setting():  # module level: run in the workers
    import dask

    return dask.config.get("distributed.worker.profile.enabled")


def test_a_dask_cluster_gives_the_numbers_of_one_process_bit_for_bit():
    distributed = pytest.importorskip("distributed")
    base = gt.models.model_c()
    one = gt.Study(base, cases(24)).run(GRID, reduce=MOMENTS, combine=Moments.combine, chunk=4)
    with study_module.local_cluster(2) as cluster, distributed.Client(cluster) as client:
        # its workers run without dask's profiler (study.DASK_CONFIG)
        settings = client.run(_profiler_setting)
        assert len(settings) == 2 and not any(settings.values())
        two = gt.Study(base, cases(24)).run(
            GRID, reduce=MOMENTS, combine=Moments.combine, chunk=4, executor=client
        )
        ex = gt.Study(base, cases(24)).run(
            GRID, reduce=MOMENTS, combine=Moments.combine, chunk=4, executor=client.get_executor()
        )
    for a in ("n", "mean", "m2", "min", "max"):
        assert np.array_equal(getattr(one.reduced, a), getattr(two.reduced, a)), a
        assert np.array_equal(getattr(one.reduced, a), getattr(ex.reduced, a)), a


def test_a_local_cluster_leaves_port_8787_alone():
    """local_cluster() starts no dashboard: its scheduler's HTTP routes take a port the
    system picks, so a cluster already on 8787 (another user's) draws no "Port 8787 is
    already in use" warning."""
    import socket
    import warnings

    distributed = pytest.importorskip("distributed")
    with socket.socket() as busy:
        try:
            busy.bind(("127.0.0.1", 8787))
            busy.listen()
        except OSError:
            pass  # another program has it already: the case this test is about
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            with study_module.local_cluster(1) as cluster, distributed.Client(cluster) as client:
                port = cluster.scheduler.http_server.port
                assert client.submit(sum, [1, 2]).result() == 3
    assert port not in (0, 8787)
    assert not [w for w in caught if "8787" in str(w.message)], [str(w.message) for w in caught]


@pytest.mark.parametrize(
    "stream, fragment",
    [
        ([("a", {("p1", "mass"): -1})], "study case 'a'.*mass must be >= 0"),
        ([("a", {}), ("b", {("p1", "bearing.kx"): float("nan")})], "study case 'b'.*finite"),
        ([("a", {}), "b"], "yields \\(name, changes\\) pairs"),
        ([("a", {}), ("a", {})], "'a' appears twice"),
        ([], "at least one case"),
    ],
)
def test_bad_streams_name_the_case(stream, fragment):
    study = gt.Study(gt.models.model_c(), iter(stream))
    with pytest.raises(gt.ParameterError, match=fragment):
        study.run(GRID, reduce=PEAKS)


def test_a_stream_runs_once_and_keeps_no_response():
    study = gt.Study(gt.models.model_c(), cases(3))
    with pytest.raises(gt.ParameterError, match="keeps no responses"):
        study.run(GRID)  # refused before any case is read
    assert study.run(GRID, reduce=PEAKS).reduced.shape == (3, 2)
    with pytest.raises(gt.ParameterError, match="run already"):
        study.run(GRID, reduce=PEAKS)
    with pytest.raises(gt.ParameterError, match="in_flight must be a positive"):
        gt.Study(gt.models.model_c(), cases(3)).run((), in_flight=0)
    with pytest.raises(gt.ParameterError, match="combine= folds reduce="):
        gt.Study(gt.models.model_c(), cases(3)).run(GRID, combine=Moments.combine)


def test_mapping_cases_are_validated_as_arrays_like_one_by_one():
    # the array checks refuse what the field's own check refuses, naming the first bad
    base = gt.models.model_c()
    good = {f"c{i}": {("p1", "bearing.kx"): 1e5 + i} for i in range(5)}
    for bad, fragment in (
        (0.0, "kx must be > 0"),
        (5e-320, "below the smallest normal double"),
        (float("inf"), "finite"),
        (10**400, "finite"),
        (True, "real number"),
    ):
        cases = good | {"c3": {("p1", "bearing.kx"): bad}, "c4": {("p1", "bearing.kx"): -1.0}}
        with pytest.raises(gt.ParameterError, match=f"study case 'c3'.*{fragment}"):
            gt.Study(base, cases)
    # values with units go through the field's conversion (Model C is in lbf/in:
    # 1 lbf/in = 4.4482216152605 N / 0.0254 m)
    s = gt.Study(base, {"a": {("p1", "bearing.kx"): "1e5 N/m"}, "b": {"bearing_scale": 1.1}})
    assert s.cases[0][1] == {("element", "p1", "kx"): pytest.approx(1e5 * 0.0254 / 4.4482216152605)}
    assert s.cases[1][1][("element", "p1", "kx")] == pytest.approx(1.1 * base.support("p1")["kx"])


def test_a_list_of_pairs_is_held_and_checked_like_a_mapping():
    base = gt.models.model_c()
    pairs = list(cases(6))
    a = gt.Study(base, pairs).run(GRID, reduce=PEAKS)
    b = gt.Study(base, dict(pairs)).run(GRID, reduce=PEAKS)
    assert a.names == b.names and np.array_equal(a.reduced, b.reduced)
    with pytest.raises(gt.ParameterError, match="cases must be a mapping"):
        gt.Study(base, [{"friction": 0.1}])  # refused at once: it is held
    with pytest.raises(gt.ParameterError, match="are the same name"):
        gt.Study(base, [("a", {}), ("a", {})])


def test_on_a_process_pool_the_workers_normalise_a_stream_and_their_warnings_arrive():
    """A stream's chunks go to the workers as read; they normalise and check them there,
    and what they warn about is warned about here."""
    from concurrent.futures import ProcessPoolExecutor

    def overdamped():
        yield from cases(6)
        yield "heavy", {"zeta": 1.5}

    base = gt.models.model_c()
    one = gt.Study(base, cases(6)).run(GRID, reduce=PEAKS, chunk=4)
    with ProcessPoolExecutor(1) as pool:
        two = gt.Study(base, cases(6)).run(GRID, reduce=PEAKS, chunk=4, executor=pool)
        with pytest.warns(gt.GearTrainWarning, match=r"damping ratio >= 1.*'heavy'"):
            gt.Study(base, overdamped()).run(GRID, reduce=PEAKS, chunk=4, executor=pool)
        with pytest.raises(gt.ParameterError, match="study case 'bad'.*mass must be >= 0"):
            gt.Study(base, [("bad", {("p1", "mass"): -1.0})].__iter__()).run(
                GRID, reduce=PEAKS, executor=pool
            )
    assert two.names == one.names and np.array_equal(two.reduced, one.reduced)


def test_a_raw_chunk_travels_as_one_pickle_with_its_first_and_last_names():
    """A stream's chunk shipped to workers holds its pairs as one bytes object (dask
    keeps recent messages whole: as bytes they are a sixth of the Python objects) and,
    once pickled, only its first and last names (for messages); the pairs come back
    equal."""
    import pickle

    pairs = list(cases(7))
    raw = study_module._Raw(pairs)
    assert raw.names == [n for n, _ in pairs] and len(raw) == 7
    shipped = pickle.loads(pickle.dumps(raw))
    assert shipped.names == ["v0", "v6"] and len(shipped) == 7
    assert shipped.pairs == pairs
    assert [type(v) for v in vars(shipped).values()] == [bytes, list, int]


def test_a_uniform_chunk_is_read_as_a_table_with_the_case_by_case_numbers(monkeypatch):
    """Cases of the same keys and plain numbers are read into one table: the same
    columns, damping ratios and masks as the case-by-case path, and its messages."""
    base = gt.models.model_c()
    pairs = [(n, c | {"zeta": 0.01 + 1e-4 * i}) for i, (n, c) in enumerate(cases(9))]
    fast = study_module._Cases(base, 0.01).block(pairs)
    assert study_module._Cases(base, 0.01)._uniform(pairs) is not None  # the table's path
    monkeypatch.setattr(study_module._Cases, "_uniform", lambda self, items: None)
    slow = study_module._Cases(base, 0.01).block(pairs)
    assert fast.names == slow.names and np.array_equal(fast.zeta, slow.zeta)
    assert list(fast.cols) == list(slow.cols) and len(fast.cols) == 2
    for k in slow.cols:
        assert np.array_equal(fast.cols[k], slow.cols[k]) and fast.touched[k].all()
    monkeypatch.undo()
    bad = pairs[:4] + [(pairs[4][0], pairs[4][1] | {"zeta": -0.5})] + pairs[5:]
    with pytest.raises(gt.ParameterError, match="study case 'v4'.*zeta"):
        study_module._Cases(base, 0.01).block(bad)


def test_a_folded_result_is_json_ready_and_counts_its_cases():
    """A fold keeps no case: its summary said "0 cases" and ``to_dict`` held the
    Moments object (not JSON). Now the count is the cases run and ``reduced`` is the
    fold's fields, equal to Moments of the per-case values (a second run)."""
    import json

    base = gt.models.model_c()
    fold = gt.Study(base, cases(30)).run(GRID, reduce=MOMENTS, combine=Moments.combine, chunk=7)
    d = json.loads(json.dumps(fold.to_dict()))
    assert d["cases"] == 30 and d["names"] == []
    per_case = gt.Study(base, cases(30)).run(GRID, reduce=PEAKS, chunk=30).reduced
    whole = Moments.of(per_case)
    assert d["reduced"]["n"] == 30
    np.testing.assert_allclose(d["reduced"]["mean"], whole.mean, rtol=1e-13)
    np.testing.assert_array_equal(d["reduced"]["max"], per_case.max(0))
    assert "study of 30 cases, folded" in fold.summary()
    assert "reduced Moments" in repr(fold)  # the short repr, not a TypeError
    # a fold to a value without to_dict or fields is refused by name, not half-written
    odd = gt.Study(base, cases(4)).run(GRID, reduce=lambda r: object(), combine=lambda a, b: a)
    with pytest.raises(gt.ParameterError, match="has no to_dict"):
        odd.to_dict()


@pytest.mark.parametrize(
    "reduce", [MOMENTS, lambda r: {"a": 1.0}, lambda r: 3.0, lambda r: np.zeros((2, 1)),
               lambda r: np.zeros(r.values.shape[0], complex)],
)  # fmt: skip
def test_a_reduce_without_combine_gives_a_row_per_case_or_is_refused(reduce):
    """Without combine= a reduce's chunk result fills one row per case: a fold's object,
    a dict, a scalar, the wrong count of rows or complex values were a raw TypeError
    (or silently broadcast); they are refused by name."""
    base = gt.models.model_c()
    with pytest.raises(gt.ParameterError, match="reduce= gave .* one row per case"):
        gt.Study(base, cases(10)).run(GRID, reduce=reduce, chunk=5)
