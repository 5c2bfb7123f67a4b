"""Follow a train through one analysis: the modules whose functions receive it.

    python benchmarks/trace_train.py [TRAIN_FILE]      (default examples/model_c.toml)

Loads the train file, then runs ``gt.frf`` on it with a profiler that records every
Python call one of whose arguments (``self`` included) is the train object: each such
call is a *stop*; consecutive stops in one module count once. Prints the stops in
order, the modules visited and the returns to a module already visited (issue 21's
measure: at most 10 modules and 3 returns from file to result).

The user's train is read once, into the frozen snapshot the prepared system keeps
(:meth:`GearTrain.snapshot`, :func:`geartrain.numeric.assembly.prepare`); the second
trace follows that snapshot, the prepared data the stages read.
"""

from __future__ import annotations

import sys
from pathlib import Path

import geartrain as gt

ROOT = Path(__file__).resolve().parents[1]


def trace(path: Path) -> tuple[list[str], list[str]]:
    """The stops of the user's train and of its snapshot during ``gt.frf``.

    Parameters
    ----------
    path : Path
        A train file.

    Returns
    -------
    tuple of list of str
        Module names, in call order, for the train and for its snapshot.
    """
    train = gt.load(path)
    watched = {id(train): []}  # id -> stops
    orig = type(train).snapshot

    def snapshot(self):
        out = orig(self)
        if id(self) == id(train) and out is not self:
            watched.setdefault(id(out), [])
        return out

    def profile(frame, event, arg):
        if event != "call":
            return
        mod = frame.f_globals.get("__name__", "")
        if not mod.startswith("geartrain"):
            return
        code = frame.f_code
        names = code.co_varnames[: code.co_argcount + code.co_kwonlyargcount]
        hit = {id(frame.f_locals.get(n)) for n in names} & watched.keys()
        for key in hit:
            stops = watched[key]
            if not stops or stops[-1] != mod:
                stops.append(mod)

    type(train).snapshot = snapshot
    sys.setprofile(profile)
    try:
        gt.frf(train, gt.frequency_grid(points=50))
    finally:
        sys.setprofile(None)
        type(train).snapshot = orig
    mine = ["geartrain.model.trainfile"] + watched.pop(id(train))
    snap = next(iter(watched.values()), [])
    return mine, snap


def _summary(stops: list[str]) -> str:
    seen: set[str] = set()
    returns = 0
    for s in stops:
        returns += s in seen
        seen.add(s)
    return f"{len(stops)} stops, {len(seen)} modules, {returns} returns to a module visited"


def main() -> int:
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "examples" / "model_c.toml"
    mine, snap = trace(path)
    print("the train:   ", " -> ".join(s.removeprefix("geartrain.") for s in mine))
    print("             ", _summary(mine))
    print("its snapshot:", " -> ".join(s.removeprefix("geartrain.") for s in snap))
    print("             ", _summary(snap))
    return 0


if __name__ == "__main__":
    sys.exit(main())
