"""The fuzz harness at full size: 10,000 mutated train files and the API harness.

    python benchmarks/bench_fuzz.py                   # 10,000 mutations, 800 API calls
    python benchmarks/bench_fuzz.py --mutations 2000 --api 300 --jobs 2
    python benchmarks/bench_fuzz.py --show-train 42   # one case's file and outcome
    python benchmarks/bench_fuzz.py --show-api 17     # one API call and its outcome
    python benchmarks/bench_fuzz.py --mutations 0 --api 0 --new-mutations 5000 --cli 600 \
        --new-api 1000 --seeds 1 2 3                  # the new surfaces (issue 22)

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

# one BLAS thread per job, as the other benchmarks (small matrices on a shared machine:
# threads only contend)
for _key in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
    os.environ.setdefault(_key, "1")

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

import fuzz  # noqa: E402

_WORKDIR = None


def _init():
    global _WORKDIR
    os.environ.setdefault("MPLBACKEND", "Agg")
    _WORKDIR = Path(tempfile.mkdtemp(prefix="gt-fuzz-"))
    fuzz.sources()
    fuzz.warm_up()  # imports and compiled kernels: not a case's time


def _train(args):
    seed, i = args
    return fuzz.train_case(seed, i, _WORKDIR)


def _api(args):
    seed, i = args
    return fuzz.api_case(seed, i)


def _new_train(args):
    seed, i = args
    return fuzz.new_train_case(seed, i, _WORKDIR)


def _cli(args):
    seed, i = args
    return fuzz.cli_case(seed, i)


def _new_api(args):
    seed, i = args
    return fuzz.new_api_case(seed, i)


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


def _show_new(seed: int, i: int, which: str) -> None:
    if which == "train":
        source, mutation, desc, data = fuzz.new_mutated_train(seed, i)
        print(f"# {source}, {mutation}: {desc}\n")
        print(data.decode("utf-8", errors="backslashreplace")[:5000])
        with tempfile.TemporaryDirectory() as d:
            c = fuzz.new_train_case(seed, i, Path(d), cli_every=1)
    else:
        c = fuzz.cli_case(seed, i) if which == "cli" else fuzz.new_api_case(seed, i)
    print(c.description)
    print(c.outcome)
    print("cli:", c.cli)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", type=int, default=20240611)
    p.add_argument(
        "--seeds", type=int, nargs="+", help="run every harness once per seed (default --seed)"
    )
    p.add_argument("--mutations", type=int, default=10_000)
    p.add_argument("--api", type=int, default=800)
    p.add_argument(
        "--new-mutations", type=int, default=0, help="mutated train files of the new surfaces"
    )
    p.add_argument("--cli", type=int, default=0, help="bad command lines of every command")
    p.add_argument("--new-api", type=int, default=0, help="bad calls of the speed analyses")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--show-train", type=int, metavar="INDEX")
    p.add_argument("--show-api", type=int, metavar="INDEX")
    p.add_argument("--show-new-train", type=int, metavar="INDEX")
    p.add_argument("--show-cli", type=int, metavar="INDEX")
    p.add_argument("--show-new-api", type=int, metavar="INDEX")
    args = p.parse_args(argv)
    if args.show_train is not None:
        _show_train(args.seed, args.show_train)
        return 0
    if args.show_api is not None:
        _show_api(args.seed, args.show_api)
        return 0
    for which, i in (("train", args.show_new_train), ("cli", args.show_cli),
                     ("api", args.show_new_api)):  # fmt: skip
        if i is not None:
            _show_new(args.seed, i, which)
            return 0
    bad = 0
    totals = {}
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(args.jobs, initializer=_init) as pool:
        for seed in args.seeds or [args.seed]:
            for label, fn, n in (
                ("train files", _train, args.mutations),
                ("API calls", _api, args.api),
                ("new-surface train files", _new_train, args.new_mutations),
                ("command lines", _cli, args.cli),
                ("speed-analysis API calls", _new_api, args.new_api),
            ):
                if not n:
                    continue
                start = time.perf_counter()
                work = [(seed, i) for i in range(n)]
                cases = list(pool.imap_unordered(fn, work, chunksize=10))
                cases.sort(key=lambda c: c.index)
                found = _report(f"seed {seed}, {label}", cases, time.perf_counter() - start)
                totals[(seed, label)] = (len(cases), found)
                bad += found
    print("\nper seed and harness: cases, bad")
    for (seed, label), (n, found) in totals.items():
        print(f"  seed {seed:>10}  {label:<26} {n:>6} {found:>4}")
    print(f"\n{bad} bad case(s)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
