"""The fuzz harness at full size: 10,000 mutated train files and the API harness.

    python benchmarks/bench_fuzz.py                   # 10,000 mutations, 800 API calls
    python benchmarks/bench_fuzz.py --mutations 2000 --api 300 --jobs 2
    python benchmarks/bench_fuzz.py --show-train 42   # one case's file and outcome
    python benchmarks/bench_fuzz.py --show-api 17     # one API call and its outcome

Prints outcome counts overall, per mutation class and per API class, then every case
whose outcome is bad (``escape``, ``nonfinite``, ``slow``) or doubtful
(``vague_error``, ``warning_then_nonfinite``, ``known_numeric``), grouped by
signature, with a reproducer for the first of each. Exit status 1 if any case is bad.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

import fuzz  # noqa: E402

_WORKDIR = None


def _init():
    global _WORKDIR
    os.environ.setdefault("MPLBACKEND", "Agg")
    _WORKDIR = Path(tempfile.mkdtemp(prefix="gt-fuzz-"))
    fuzz.sources()


def _train(args):
    seed, i = args
    return fuzz.train_case(seed, i, _WORKDIR)


def _api(args):
    seed, i = args
    return fuzz.api_case(seed, i)


def _table(title: str, counts: dict[str, dict[str, int]]) -> None:
    cols = [k for k in fuzz.OUTCOMES if any(row[k] for row in counts.values())]
    print(f"\n{title}")
    print(f"{'class':<16}" + "".join(f"{c:>24}" for c in cols))
    for name, row in sorted(counts.items()):
        print(f"{name:<16}" + "".join(f"{row[c]:>24}" for c in cols))


def _report(label: str, cases: list, seconds: float) -> int:
    s = fuzz.summary(cases)
    print(f"\n=== {label}: {len(cases)} cases in {seconds:.1f} s")
    print("outcomes:", {k: v for k, v in s["total"].items() if v})
    if any(s["cli"].values()):
        print("cli runs:", {k: v for k, v in s["cli"].items() if v})
    _table(f"{label} per class", s["per_class"])
    groups = defaultdict(list)
    for c in cases:
        for where, o in (("", c.outcome), ("cli ", c.cli)):
            if o is not None and o.kind not in ("ok", "clean_error"):
                groups[(o.kind, where + o.signature)].append((c, o))
    bad = 0
    for (kind, sig), items in sorted(groups.items()):
        if kind in fuzz.BAD:
            bad += len(items)
        c, o = items[0]
        print(f"\n[{kind}] {sig}: {len(items)} case(s), e.g. {c.mutation}: {c.description}")
        print(f"    {o.detail[:300]}")
        for line in c.reproducer.splitlines():
            print(f"    {line}")
    return bad


def _show_train(seed: int, i: int) -> None:
    source, mutation, desc, data = fuzz.mutated_train(seed, i)
    print(f"# {source}, {mutation}: {desc}\n")
    print(data.decode("utf-8", errors="backslashreplace"))
    with tempfile.TemporaryDirectory() as d:
        c = fuzz.train_case(seed, i, Path(d), cli_every=1)
    print(c.outcome)
    print("cli:", c.cli)


def _show_api(seed: int, i: int) -> None:
    c = fuzz.api_case(seed, i)
    print(c.description)
    print(c.outcome)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", type=int, default=20240611)
    p.add_argument("--mutations", type=int, default=10_000)
    p.add_argument("--api", type=int, default=800)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--show-train", type=int, metavar="INDEX")
    p.add_argument("--show-api", type=int, metavar="INDEX")
    args = p.parse_args(argv)
    if args.show_train is not None:
        _show_train(args.seed, args.show_train)
        return 0
    if args.show_api is not None:
        _show_api(args.seed, args.show_api)
        return 0
    bad = 0
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(args.jobs, initializer=_init) as pool:
        for label, fn, n in (
            ("train files", _train, args.mutations),
            ("API calls", _api, args.api),
        ):
            start = time.perf_counter()
            work = [(args.seed, i) for i in range(n)]
            cases = list(pool.imap_unordered(fn, work, chunksize=20))
            cases.sort(key=lambda c: c.index)
            bad += _report(label, cases, time.perf_counter() - start)
    print(f"\n{bad} bad case(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
