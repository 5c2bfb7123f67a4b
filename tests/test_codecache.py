"""The on-disk cache of generated source modules (geartrain.numeric.codecache)."""

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import geartrain
from geartrain.numeric import codecache

PACKAGE_ROOT = str(Path(geartrain.__file__).resolve().parents[1])


@pytest.fixture(autouse=True)
def cache(tmp_path, monkeypatch):
    """A private cache folder, and no modules remembered from other tests."""
    monkeypatch.setenv("GEARTRAIN_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(codecache, "_loaded", {})
    return tmp_path / "cache"


def forget():
    """As a new process would: nothing loaded yet."""
    codecache._loaded.clear()


def counted(source):
    calls = []

    def build():
        calls.append(1)
        return source

    return build, calls


def example_functions():
    # names that are not identifiers, a keyword, a module alias and a cse-like name
    k, m, lam, np_, x0 = sp.symbols("k_{m} m lambda np x0", real=True)
    exprs = [
        sp.sqrt(k / m) + sp.cos(lam) * k**2 * m,
        k / m**3 - x0 + sp.exp(lam) * sp.sin(k * m) ** 2 + sp.sin(k * m),
        sp.Integer(0),
        sp.pi * x0 * np_ + sp.Rational(1, 3) * k,
        sp.Abs(k - m) + sp.atan2(k, np_) + sp.Float("0.1") * m * k * lam,
        sp.Integer(2),
    ]
    return {"f": ([k, m, lam, np_, x0], exprs), "g": ([m], [m**2 / 2, 1 / m])}


def test_generated_functions_equal_lambdify_bitwise():
    functions = example_functions()
    source = codecache.python_source(functions)
    assert "import sympy" not in source
    module = codecache.load(codecache.source_key(source), lambda: source)
    rng = np.random.default_rng(7)
    for name, (params, exprs) in functions.items():
        reference = sp.lambdify(params, exprs, modules="numpy", cse=True)
        args = [rng.uniform(0.5, 3.0, (4, 25)) for _ in params]
        got, want = getattr(module, name)(*args), reference(*args)
        assert len(got) == len(want)
        # as a caller assembles a matrix: constant entries broadcast on assignment
        out_got, out_want = np.empty((len(got), 4, 25)), np.empty((len(want), 4, 25))
        for i, (a, b) in enumerate(zip(got, want)):
            out_got[i], out_want[i] = a, b
        np.testing.assert_array_equal(out_got, out_want)
        scalars = [float(a[0, 0]) for a in args]
        np.testing.assert_array_equal(
            np.broadcast_arrays(*getattr(module, name)(*scalars)),
            np.broadcast_arrays(*reference(*scalars)),
        )
    assert module.f.__code__.co_varnames[:5] == ("p0", "p1", "p2", "p3", "p4")


def test_python_source_rejects_symbols_outside_the_parameters():
    a, b = sp.symbols("a b")
    with pytest.raises(ValueError, match="not in params"):
        codecache.python_source({"f": ([a], [a * b])})
    with pytest.raises(ValueError, match="identifier"):
        codecache.python_source({"not valid": ([a], [a])})
    with pytest.raises(ValueError, match="shadow"):
        codecache.python_source({"np": ([a], [a])})


def test_cached_module_is_written_once_and_reused(cache):
    key = codecache.source_key("v1")
    build, calls = counted("def f(x):\n    return [x + 1]\n")
    assert codecache.load(key, build).f(1) == [2]
    forget()
    assert codecache.load(key, build).f(1) == [2]
    assert len(calls) == 1
    (path,) = cache.glob(f"*/{key}.py")
    assert path.read_text().splitlines()[-1] == f"# geartrain.codecache key {key}"
    assert path.parent.name.startswith(geartrain.__version__ + "-")
    assert not list(cache.glob("*/*.tmp"))


def test_a_changed_source_under_a_new_key_never_returns_the_stale_module():
    old_key, new_key = codecache.source_key("energy", "v1"), codecache.source_key("energy", "v2")
    assert codecache.load(old_key, lambda: "def f():\n    return [1]\n").f() == [1]
    new = codecache.load(new_key, lambda: "def f():\n    return [2]\n")
    assert new.f() == [2]
    forget()  # and from disk, in a new process
    assert codecache.load(new_key, lambda: pytest.fail("rebuilt")).f() == [2]
    assert codecache.load(old_key, lambda: pytest.fail("rebuilt")).f() == [1]


@pytest.mark.parametrize(
    "damage",
    [
        lambda text, key: text[: len(text) // 2],  # truncated
        lambda text, key: "",
        lambda text, key: text.replace(key, "0" * len(key)),  # another key's file
        lambda text, key: "def f(:\n" + text,  # does not compile
        lambda text, key: "raise RuntimeError('boom')\n" + text,  # fails when run
    ],
    ids=["truncated", "empty", "foreign-marker", "syntax", "raises"],
)
def test_a_corrupt_cache_file_is_rebuilt(cache, damage):
    key = codecache.source_key("corrupt")
    source = "def f(x):\n    return [2 * x]\n"
    codecache.load(key, lambda: source)
    (path,) = cache.glob(f"*/{key}.py")
    path.write_text(damage(path.read_text(), key))
    forget()
    build, calls = counted(source)
    assert codecache.load(key, build).f(3) == [6]
    assert len(calls) == 1
    forget()  # the rebuilt file is good again
    assert codecache.load(key, lambda: pytest.fail("rebuilt twice")).f(3) == [6]


def test_an_unwritable_cache_dir_falls_back_to_memory(tmp_path, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    # a folder below a regular file can be neither made nor written, even by root
    monkeypatch.setenv("GEARTRAIN_CACHE_DIR", str(blocker / "cache"))
    key = codecache.source_key("memory")
    build, calls = counted("def f(x):\n    return [x * x]\n")
    module = codecache.load(key, build)
    assert module.f(3) == [9]
    assert codecache.load(key, build) is module
    forget()
    assert codecache.load(key, build).f(4) == [16]
    assert len(calls) == 2  # nothing on disk to come back to
    assert blocker.read_text() == ""


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root ignores chmod")
def test_a_read_only_cache_dir_falls_back_to_memory(tmp_path, monkeypatch):
    root = tmp_path / "ro"
    root.mkdir()
    root.chmod(0o555)
    try:
        monkeypatch.setenv("GEARTRAIN_CACHE_DIR", str(root))
        key = codecache.source_key("read-only")
        assert codecache.load(key, lambda: "def f():\n    return [5]\n").f() == [5]
        assert list(root.iterdir()) == []
    finally:
        root.chmod(0o755)


def test_a_build_that_fails_leaves_nothing_behind(cache):
    key = codecache.source_key("broken build")
    with pytest.raises(SyntaxError):
        codecache.load(key, lambda: "def f(:\n")
    assert not list(cache.glob(f"*/{key}*"))


def test_bad_keys_are_refused():
    for key in ("../../etc/passwd", "ABCDEF0123456789", "abc", 123):
        with pytest.raises(ValueError, match="hex"):
            codecache.load(key, lambda: "")


def run(code, cache):
    env = dict(os.environ, GEARTRAIN_CACHE_DIR=str(cache), PYTHONPATH=PACKAGE_ROOT)
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        env=env,
        check=True,
    ).stdout


def test_loading_from_the_cache_does_not_import_sympy(cache):
    source = codecache.python_source(example_functions())
    key = codecache.source_key(source)
    codecache.load(key, lambda: source)
    out = run(
        f"""
        import sys
        from geartrain.numeric import codecache
        m = codecache.load({key!r}, lambda: 1 / 0)
        print(m.g(2.0), "sympy" in sys.modules)
        """,
        cache,
    )
    assert out.split() == ["[2.0,", "0.5]", "False"]


def test_processes_building_one_key_at_once_all_get_a_whole_module(cache):
    key = codecache.source_key("race")
    code = f"""
        import time
        from geartrain.numeric import codecache
        def build():
            time.sleep(0.2)  # so that every process is building before any has written
            return "def f():\\n    return [42]\\n" + "# padding\\n" * 20000
        print(codecache.load({key!r}, build).f())
        """
    env = dict(os.environ, GEARTRAIN_CACHE_DIR=str(cache), PYTHONPATH=PACKAGE_ROOT)
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", textwrap.dedent(code)], stdout=subprocess.PIPE, env=env
        )
        for _ in range(4)
    ]
    outs = [p.communicate()[0] for p in procs]
    assert [p.returncode for p in procs] == [0] * 4
    assert outs == [b"[42]\n"] * 4
    assert codecache.load(key, lambda: pytest.fail("rebuilt")).f() == [42]
    assert not list(cache.glob("*/*.tmp"))


def test_source_key_separates_its_parts():
    key = codecache.source_key("ab", "c")
    assert key == codecache.source_key("ab", "c")
    assert len(key) == 64 and int(key, 16) >= 0
    assert key != codecache.source_key("a", "bc")
    assert codecache.source_key("a") != codecache.source_key(b"a")


def module_level(x):
    return x + 1


def make(source):
    ns = {}
    exec(textwrap.dedent(source), ns)
    return ns["f"]


def test_callable_fingerprint_of_functions_in_files():
    fp = codecache.callable_fingerprint(module_level)
    assert fp == codecache.callable_fingerprint(module_level)
    assert fp != codecache.callable_fingerprint(test_source_key_separates_its_parts)
    from geartrain.components import KINDS

    # kinds may share a function (a ring's energies are a gear's); distinct functions,
    # even closures of one factory differing in a cell (the two mesh deflections),
    # have distinct fingerprints
    fns = {id(f): f for k in KINDS.values() for f in (k.energies, k.deflections)}
    fps = {codecache.callable_fingerprint(f) for f in fns.values()}
    assert None not in fps and len(fps) == len(fns)
    assert KINDS["mesh"].deflections is not KINDS["internal_mesh"].deflections


def test_callable_fingerprint_of_functions_without_source():
    f1 = make("def f(s):\n    return s * 2 + 1\n")
    assert codecache.callable_fingerprint(f1) == codecache.callable_fingerprint(
        make("def f(s):\n    return s * 2 + 1\n")
    )
    assert codecache.callable_fingerprint(f1) != codecache.callable_fingerprint(
        make("def f(s):\n    return s * 3 + 1\n")
    )
    nested = "def f(s):\n    return (lambda t: t + {})(s)\n"
    assert codecache.callable_fingerprint(make(nested.format(1))) != (
        codecache.callable_fingerprint(make(nested.format(2)))
    )
    # a helper it calls is part of it
    helper = "def h(s):\n    return s + {}\ndef f(s):\n    return h(s)\n"
    assert codecache.callable_fingerprint(make(helper.format(1))) != (
        codecache.callable_fingerprint(make(helper.format(2)))
    )


def test_callable_fingerprint_follows_closures_and_refuses_what_it_cannot_name():
    def scaled(k):
        return lambda s: k * s

    assert codecache.callable_fingerprint(scaled(2)) == codecache.callable_fingerprint(scaled(2))
    assert codecache.callable_fingerprint(scaled(2)) != codecache.callable_fingerprint(scaled(3))
    assert codecache.callable_fingerprint(scaled(object())) is None
    assert codecache.callable_fingerprint(len) is None
    assert codecache.callable_fingerprint("not a function") is None
