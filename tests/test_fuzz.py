"""The seeded fuzz harness (tests/fuzz.py), a fast subset: mutated train files and bad
API calls may end in a result or a named geartrain error, never in a traceback, an
unannounced NaN, a vague error or a hang. ``benchmarks/bench_fuzz.py`` runs it at
full size (10,000 train files)."""

import fuzz
import pytest

SEED = 20240611
TRAIN_CASES = 600
API_CASES = 300


def _failures(cases):
    lines = []
    for c in fuzz.bad_cases(cases):
        for label, o in (("", c.outcome), ("cli: ", c.cli)):
            if o is not None and o.kind in fuzz.BAD:
                lines.append(f"{label}[{o.kind}] {o.signature}: {c.description}\n  {o.detail}")
                lines.append("  " + c.reproducer.replace("\n", "\n  "))
    return "\n".join(lines)


@pytest.mark.slow  # over 10 s: CI runs it in its own step (-m slow)
def test_mutated_train_files_end_cleanly(tmp_path):
    cases = [fuzz.train_case(SEED, i, tmp_path) for i in range(TRAIN_CASES)]
    assert not fuzz.bad_cases(cases), _failures(cases)
    counts = fuzz.summary(cases)
    # the subset exercises every mutation class, and both verdicts that are allowed
    assert set(counts["per_class"]) == set(fuzz.MUTATIONS)
    assert counts["total"]["ok"] > 0 and counts["total"]["clean_error"] > 0
    assert sum(counts["cli"].values()) >= TRAIN_CASES // 5


def test_bad_api_calls_end_cleanly():
    cases = [fuzz.api_case(SEED, i) for i in range(API_CASES)]
    assert not fuzz.bad_cases(cases), _failures(cases)
    counts = fuzz.summary(cases)
    assert set(counts["per_class"]) == set(fuzz.API_CLASSES)
    assert counts["total"]["ok"] > 0 and counts["total"]["clean_error"] > 0


def test_generation_is_seeded():
    assert fuzz.mutated_train(SEED, 7) == fuzz.mutated_train(SEED, 7)
    assert fuzz.mutated_train(SEED, 7) != fuzz.mutated_train(SEED + 1, 7)
    assert fuzz.api_call(SEED, 3)[1] == fuzz.api_call(SEED, 3)[1]


@pytest.mark.parametrize(
    "action, kind",
    [
        (lambda: [("x", [1.0, float("nan")])], "nonfinite"),
        (lambda: [][1], "escape"),
        (lambda: [("x", [1.0])], "ok"),
    ],
)
def test_the_harness_sees_what_it_must(action, kind):
    # the classifier itself: an IndexError is an escape, a NaN is a non-finite result
    assert fuzz.run_guarded(action).kind == kind


def test_a_vague_error_is_not_clean():
    import geartrain as gt

    def action():
        raise gt.ParameterError("something is wrong")

    assert fuzz.run_guarded(action, names=("mass",)).kind == "vague_error"
    assert fuzz.run_guarded(action, names=("something",)).kind == "clean_error"


def test_slow_cases_are_caught():
    import time

    def action():
        time.sleep(2)
        return []

    assert fuzz.run_guarded(action, timeout=0.2).kind == "slow"


# the new surfaces (issue 22): planetary sets, bearings, units, design data, variation
# tables, every command's arguments and the speed analyses' API, a seeded subset
NEW_SEED = 22
NEW_TRAIN_CASES = 120
CLI_CASES = 60
NEW_API_CASES = 100


@pytest.fixture(scope="module")
def _warm():
    fuzz.warm_up()


def test_new_surface_train_files_end_cleanly(tmp_path, _warm):
    # the wind turbine's Campbell diagram at speed solves one eigenproblem per crossing
    # (some 350): seconds of legitimate work, measured by benchmarks/bench_fuzz.py only
    cases = [fuzz.new_train_case(NEW_SEED, i, tmp_path, skip=("wind_turbine.toml",))
             for i in range(NEW_TRAIN_CASES)]  # fmt: skip
    cases = [c for c in cases if c is not None]
    assert not fuzz.bad_cases(cases), _failures(cases)
    counts = fuzz.summary(cases)
    assert set(counts["per_class"]) == set(fuzz.NEW_MUTATIONS)
    assert counts["total"]["ok"] > 0 and counts["total"]["clean_error"] > 0
    assert sum(counts["cli"].values()) >= len(cases) // 8


def test_command_lines_end_cleanly(_warm):
    cases = [fuzz.cli_case(NEW_SEED, i) for i in range(CLI_CASES)]
    assert not fuzz.bad_cases(cases), _failures(cases)
    counts = fuzz.summary(cases)
    assert counts["total"]["ok"] > 0 and counts["total"]["clean_error"] > 0


def test_speed_analysis_calls_end_cleanly(_warm):
    cases = [fuzz.new_api_case(NEW_SEED, i) for i in range(NEW_API_CASES)]
    assert not fuzz.bad_cases(cases), _failures(cases)
    counts = fuzz.summary(cases)
    assert counts["total"]["ok"] > 0 and counts["total"]["clean_error"] > 0
    assert len(counts["per_class"]) >= 6


def test_new_generation_is_seeded():
    assert fuzz.new_mutated_train(NEW_SEED, 7) == fuzz.new_mutated_train(NEW_SEED, 7)
    assert fuzz.new_mutated_train(NEW_SEED, 7) != fuzz.new_mutated_train(NEW_SEED + 1, 7)
