"""Follow a train through one analysis: the modules its calls pass through.

    python benchmarks/trace_train.py [TRAIN_FILE [INPUT RPM]]

Default: examples/model_c.toml at rest, then examples/planetary_3.toml with its
carrier turning at 1000 rpm. Loads the train file and runs ``gt.frf`` on it (at speed
with INPUT and RPM) under a profiler. A *stop* is a Python
call in geartrain that receives the train; consecutive stops in one module count once.
Printed, each with its modules and its returns to a module already visited (issue
21's measure: at most 10 modules and 3 returns from file to result):

* **passed on**: calls that take the train, or the frozen snapshot the prepared system
  keeps of it (:meth:`GearTrain.snapshot`), as an argument (the train's own methods,
  ``self``, not counted): where the train travels;
* **asked, the train**: every call that receives the user's train, its own methods
  included: how often the user's train is asked;
* **asked, its snapshot**: the same for the snapshot, the prepared data the stages
  read.

Runs on an older checkout too (``PYTHONPATH=OLD python benchmarks/trace_train.py``):
there, with no snapshot, the two "asked" traces are one.
"""

from __future__ import annotations

import sys
from pathlib import Path

import geartrain as gt

ROOT = Path(__file__).resolve().parents[1]


def trace(path: Path, input: str | None = None, rpm: float | None = None) -> dict[str, list[str]]:
    """The stops of the three traces during ``gt.frf`` of the train file ``path``.

    Parameters
    ----------
    path : Path
        A train file.
    input : str, optional
        With ``rpm``: the body driven, for the response at speed.
    rpm : float, optional

    Returns
    -------
    dict
        ``{"passed on", "asked, the train", "asked, its snapshot"}``: module names in
        call order.
    """
    train = gt.load(path)
    snaps: set[int] = set()
    cls = type(train)
    orig = getattr(cls, "snapshot", None)
    if orig is not None:

        def snapshot(self):
            out = orig(self)
            if out is not self:
                snaps.add(id(out))
            return out

        cls.snapshot = snapshot
    out: dict[str, list[str]] = {"passed on": [], "asked, the train": [], "asked, its snapshot": []}

    def add(key: str, mod: str) -> None:
        stops = out[key]
        if not stops or stops[-1] != mod:
            stops.append(mod)

    def profile(frame, event, arg):
        if event != "call":
            return
        mod = frame.f_globals.get("__name__", "")
        if not mod.startswith("geartrain"):
            return
        code = frame.f_code
        names = code.co_varnames[: code.co_argcount + code.co_kwonlyargcount]
        ids = {n: id(frame.f_locals.get(n)) for n in names}
        if any(i == id(train) or i in snaps for n, i in ids.items() if n != "self"):
            add("passed on", mod)
        if id(train) in ids.values():
            add("asked, the train", mod)
        if snaps & set(ids.values()):
            add("asked, its snapshot", mod)

    sys.setprofile(profile)
    try:
        gt.frf(train, gt.frequency_grid(points=50), input=input, rpm=rpm)
    finally:
        sys.setprofile(None)
        if orig is not None:
            cls.snapshot = orig
    for key in ("passed on", "asked, the train"):
        out[key].insert(0, "geartrain.model.trainfile")
    return out


def summary(stops: list[str]) -> str:
    """``"N stops, M modules, R returns ..."`` of one trace.

    Parameters
    ----------
    stops : list of str

    Returns
    -------
    str
    """
    seen: set[str] = set()
    returns = 0
    for s in stops:
        returns += s in seen
        seen.add(s)
    return f"{len(stops)} stops, {len(seen)} modules, {returns} returns to a module visited"


def main() -> int:
    if len(sys.argv) > 1:
        runs = [
            (Path(sys.argv[1]), *(sys.argv[2:3] or [None]), *(map(float, sys.argv[3:4]) or [None]))
        ]
    else:
        runs = [
            (ROOT / "examples" / "model_c.toml", None, None),
            (ROOT / "examples" / "planetary_3.toml", "s1.carrier", 1000.0),
        ]
    for path, input, rpm in runs:
        print(f"== gt.frf({path.name}" + (f", input={input!r}, rpm={rpm:g})" if input else ")"))
        for key, stops in trace(path, input, rpm).items():
            if stops:
                print(f"{key}: " + " -> ".join(s.removeprefix("geartrain.") for s in stops))
                print(f"    {summary(stops)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
