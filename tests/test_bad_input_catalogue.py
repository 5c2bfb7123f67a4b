"""The bad-input catalogue (tests/bad_inputs/): every case raises the documented
exception with its message fragment, from geartrain's own code, before any numerics."""

import traceback
from pathlib import Path

import pytest
from bad_inputs.python_cases import CASES

import geartrain as gt

HERE = Path(__file__).parent / "bad_inputs"
TOML_CASES = sorted(HERE.glob("*.toml"))
PACKAGE = str(Path(gt.__file__).parent)


def _expectation(path):
    first = path.read_text().splitlines()[0]
    assert first.startswith("# expect: "), path
    name, fragment = first[len("# expect: ") :].split(": ", 1)
    return name, fragment


def _raised_inside_geartrain(err):
    frame = traceback.extract_tb(err.__traceback__)[-1]
    return frame.filename.startswith(PACKAGE)


def test_catalogue_is_large_enough():
    assert len(TOML_CASES) + len(CASES) >= 30


@pytest.mark.parametrize("path", TOML_CASES, ids=[p.stem for p in TOML_CASES])
def test_toml_case(path):
    name, fragment = _expectation(path)
    with pytest.raises(gt.GearTrainError) as info:
        gt.load(path).modes()
    assert type(info.value).__name__ == name
    assert fragment in str(info.value)
    assert _raised_inside_geartrain(info.value)
    # the file is named, except for whole-train checks (which name the train)
    assert str(path) in str(info.value) or "train " in str(info.value)


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
@pytest.mark.filterwarnings("ignore::geartrain.errors.GearTrainWarning")  # may come first
def test_python_case(case):
    _, action, name, fragment = case
    with pytest.raises(gt.GearTrainError) as info:
        action(gt.models.model_a())
    assert type(info.value).__name__ == name
    assert fragment in str(info.value)
    assert _raised_inside_geartrain(info.value)
