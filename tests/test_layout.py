"""The layout shows the architecture, and the code keeps to it: read from the source.

* the imports between geartrain's modules (at module level and inside functions, a
  package's ``__init__`` importing its own submodules included; not those only for type
  checking) form no circle;
* layers point one way (:data:`LAYERS`): errors <- quantities, geometry <- components
  <- model <- numeric <- analysis <- views <- thesis, cli; results draw through the
  drawers views register (:mod:`geartrain.analysis.results`), and the train calls its
  analyses through the services they provide (:mod:`geartrain.model.services`);
* the model, numeric and analysis layers name no component kind (the planetary builder
  aside, which writes kinds as a user would): what they know of kinds comes from the
  registry.
"""

import ast
from pathlib import Path

import networkx as nx

import geartrain
from geartrain.components import KINDS

PACKAGE = Path(geartrain.__file__).parent

#: GearTrain's convenience builders and accessors are the one place in the core that
#: spells kinds out, by design: add_gear, add_mesh ... are the documented Python API.
CONVENIENCE = {
    "add_gear",
    "add_ring",
    "add_carrier",
    "add_internal_mesh",
    "add_pin",
    "add_torsion",
    "_supported",
    "add_inertia",
    "add_mesh",
    "add_shaft",
    "add_bearing",
    "gears",
    "inertias",
    "meshes",
    "shafts",
    "bearings",
    "support",
    "scale_bearings",
    "iter_meshes",
    "iter_shafts",
}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _type_checking_lines(tree) -> set[int]:
    lines = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            for sub in ast.walk(node):
                if hasattr(sub, "lineno"):
                    lines.add(sub.lineno)
    return lines


def imports(path: Path, load_time: bool = False) -> set[str]:
    """geartrain modules imported by ``path``; ``load_time``: only those at module level."""
    tree = ast.parse(path.read_text())
    skip = _type_checking_lines(tree)
    if load_time:
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                skip |= {n.lineno for n in ast.walk(node) if hasattr(n, "lineno")}
    here = module_name(path).split(".")
    package = here if path.name == "__init__.py" else here[:-1]
    out = set()
    for node in ast.walk(tree):
        if getattr(node, "lineno", None) in skip:
            continue
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if not target.startswith("geartrain"):
                continue
            for alias in node.names:  # "from . import kernels" imports a module
                candidate = f"{target}.{alias.name}"
                out.add(candidate if candidate in MODULES else target)
        elif isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.startswith("geartrain")}
    return {m for m in out if m in MODULES and m != module_name(path)}


FILES = sorted(PACKAGE.rglob("*.py"))
MODULES = {module_name(p) for p in FILES}


#: The layers, lowest first: a module may import its own layer and those below it only.
#: The package itself (``geartrain/__init__.py``) sits on top of them all.
LAYERS = (
    ("geartrain.errors", "geartrain.version"),
    ("geartrain.quantities", "geartrain.geometry"),
    ("geartrain.components",),
    ("geartrain.model",),
    ("geartrain.numeric",),
    ("geartrain.analysis",),
    ("geartrain.views",),
    ("geartrain.thesis", "geartrain.cli", "geartrain.__main__", "geartrain.webreport"),
)


def layer(module: str) -> int:
    if module == "geartrain":
        return len(LAYERS)
    for i, names in enumerate(LAYERS):
        if any(module == n or module.startswith(n + ".") for n in names):
            return i
    raise AssertionError(f"{module} is in no layer: add its folder to LAYERS")


def graph() -> nx.DiGraph:
    """Every import the interpreter runs: module-level and function-level ones, a
    package's ``__init__`` importing its own submodules included."""
    g = nx.DiGraph()
    g.add_nodes_from(MODULES)
    for p in FILES:
        for target in imports(p):
            g.add_edge(module_name(p), target)
    return g


def test_no_import_circle():
    cycles = [c for c in nx.strongly_connected_components(graph()) if len(c) > 1]
    assert not cycles, cycles


def test_every_import_points_down():
    up = [(a, b) for a, b in graph().edges if layer(b) > layer(a)]
    assert not up, up


def test_every_folder_says_what_it_holds_and_may_import():
    for init in PACKAGE.glob("*/__init__.py"):
        doc = ast.get_docstring(ast.parse(init.read_text())) or ""
        assert "import" in doc, f"{init.parent.name}/__init__.py: say what it may import"


def test_layer_check_catches_an_upward_import(tmp_path):
    # the check itself can fail: a model module importing an analysis is caught
    fake = tmp_path / "geartrain" / "model" / "x.py"
    fake.parent.mkdir(parents=True)
    fake.write_text("def f():\n    from geartrain.analysis.modes import Modes\n")
    assert layer("geartrain.analysis.modes") > layer("geartrain.model.x")


#: Modules that spell kind names by design: the per-kind shorthands (add_gear ...) and
#: the planetary builder write kinds as a user would; a Campbell line's kind (``"mesh"``,
#: ``"shaft"``) and a label family share their words with kinds, not their meaning.
NAMING = (
    "shorthands.py",
    "planetary.py",
    "campbell.py",
    "runup.py",
    "labels.py",
    "families.py",
    "sets.py",
    # the beam-shaft builder writes its nodes and elements as a user would (as planetary.py)
    "beam_shafts.py",
)


def _docstrings(tree) -> set[int]:
    ids = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef)) and node.body:
            first = node.body[0]
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant):
                ids.add(id(first.value))
    return ids


def test_the_core_names_no_kind():
    names = set(KINDS)
    found = []
    layers = ("model", "numeric", "analysis")
    files = [p for d in layers for p in (PACKAGE / d).glob("*.py") if p.name not in NAMING]
    for p in sorted(files):
        tree = ast.parse(p.read_text())
        docs = _docstrings(tree)
        allowed = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef) and node.name in CONVENIENCE:
                allowed |= {id(n) for n in ast.walk(node)}
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Constant)
                and node.value in names
                and id(node) not in docs | allowed
            ):
                found.append(f"{p.name}:{node.lineno} {node.value!r}")
    assert not found, found


#: Where a geartrain module may be imported inside a function: the CLI loads each
#: command's analyses when that command runs; the gear and mesh kinds and the planetary
#: builder (and the bearing kind, for a ``geometry`` table) load the geometry only for a
#: component with design data; the registry scans
#: the installed kinds on first use. Everywhere else imports sit at the top
#: (docs/theory.md, Architecture).
DEFERRED_ALLOWED = {
    "geartrain.cli",
    "geartrain.components.gear",
    "geartrain.components.mesh",
    "geartrain.components.bearing",
    "geartrain.model.planetary",
    "geartrain.components",
}


def test_deferred_imports_only_where_they_spare_a_heavy_load():
    found = []
    for p in FILES:
        name = module_name(p)
        if name in DEFERRED_ALLOWED:
            continue
        tree = ast.parse(p.read_text())
        skip = _type_checking_lines(tree)
        for fn in ast.walk(tree):
            if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            for node in ast.walk(fn):
                if isinstance(node, ast.ImportFrom) and node.lineno not in skip:
                    target = node.module or ""
                    if node.level or target.startswith("geartrain"):
                        found.append(f"{name}:{node.lineno} {ast.unparse(node)}")
    assert not found, found
