"""Every exported callable documents its signature (numpydoc), as python-control's
tests/docstrings_test.py does.

Exported: everything in ``geartrain.__all__`` (for the modules listed there,
``geometry`` and ``models``, their public functions and classes), and the public
methods of every exported class. For each one:

- every parameter of the signature is documented under *Parameters* (a class's
  constructor in the class docstring; a dataclass's fields may be documented under
  *Attributes* instead, since they are both), and every documented parameter exists;
- a function that returns a value (a ``return <expr>`` in its own body, or a return
  annotation other than ``None``) has a *Returns* section, and one that returns nothing
  has none (a stale *Returns* is as misleading as a missing one).

The docstrings are parsed with numpydoc's own parser (``numpydoc.docscrape``), so a
section numpydoc would not see (a wrong underline, a misspelt heading) does not count.
"""

from __future__ import annotations

import ast
import dataclasses
import functools
import inspect
import textwrap
import types

import pytest
from numpydoc import docscrape  # the test extra installs it

import geartrain as gt


def _own_classes(cls: type) -> list[type]:
    """``cls`` and the geartrain classes it inherits from (a mixin's methods are the
    class's methods), most derived first."""
    return [c for c in cls.__mro__ if c.__module__.startswith("geartrain")]


def _public_members(cls: type) -> list[tuple[str, object]]:
    """The public methods of a class, its own and those of its geartrain bases."""
    out, seen = [], set()
    for owner in _own_classes(cls):
        for name, member in vars(owner).items():
            if name.startswith("_") or name in seen:
                continue
            seen.add(name)
            if isinstance(member, (staticmethod, classmethod)):
                member = member.__func__
            if inspect.isfunction(member):
                out.append((f"{cls.__name__}.{name}", member))
    return out


def _add_class(items: dict, prefix: str, cls: type) -> None:
    if issubclass(cls, BaseException):
        return  # the errors take one message, like every exception
    items[prefix + cls.__name__] = cls
    for name, member in _public_members(cls):
        items[prefix + name] = member


def _add_module(items: dict, prefix: str, module: types.ModuleType) -> None:
    names = getattr(module, "__all__", None)
    if names is None:
        names = [
            n
            for n, o in vars(module).items()
            if not n.startswith("_") and getattr(o, "__module__", None) == module.__name__
        ]
    for name in names:
        obj = getattr(module, name)
        if inspect.isclass(obj):
            _add_class(items, prefix, obj)
        elif inspect.isfunction(obj):
            items[prefix + name] = obj


def exported() -> dict[str, object]:
    """Every exported callable by its dotted name under ``geartrain``."""
    items: dict[str, object] = {}
    for name in gt.__all__:
        obj = getattr(gt, name)
        if isinstance(obj, types.ModuleType):
            _add_module(items, f"{name}.", obj)
        elif inspect.isclass(obj):
            _add_class(items, "", obj)
        elif inspect.isfunction(obj):
            items[name] = obj
    return items


def _returns_value(func) -> bool:
    """Whether ``func`` returns a value: a return annotation other than ``None``, or
    a ``return <expr>`` (other than ``return None``) in its own body, not in a nested
    function."""
    annotation = inspect.signature(func).return_annotation
    if annotation is not inspect.Signature.empty and annotation not in (None, "None"):
        return True
    try:
        source = textwrap.dedent(inspect.getsource(func))
    except (OSError, TypeError):
        return False
    tree = ast.parse(source).body[0]

    def walk(node):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
                continue
            if isinstance(child, ast.ClassDef):
                continue
            if isinstance(child, ast.Return) and child.value is not None:
                if not (isinstance(child.value, ast.Constant) and child.value.value is None):
                    return True
            if walk(child):
                return True
        return False

    return walk(tree)


def _documented(section) -> list[str]:
    """The parameter names of a numpydoc section ("a, b : float" names two)."""
    names = []
    for param in section:
        for name in param.name.split(","):
            name = name.strip().lstrip("*")
            if name:
                names.append(name)
    return names


def _signature_names(obj) -> tuple[list[str], bool]:
    """The parameters a caller passes (``self``/``cls`` excluded), and whether the
    signature takes ``**kwargs`` (then further documented keywords are allowed)."""
    sig = inspect.signature(obj)
    names, var_kw = [], False
    for i, p in enumerate(sig.parameters.values()):
        if i == 0 and p.name in ("self", "cls"):
            continue
        names.append(p.name)
        var_kw |= p.kind is p.VAR_KEYWORD
    return names, var_kw


def problems(name: str, obj) -> list[str]:
    """What is wrong with ``obj``'s docstring against its signature (empty if nothing)."""
    is_class = inspect.isclass(obj)
    doc = inspect.getdoc(obj) if is_class else obj.__doc__
    if not doc or not doc.strip():
        return [f"{name}: no docstring"]
    if is_class and obj.__init__ is object.__init__:
        return []  # nothing to pass (ElementDamping)
    parsed = docscrape.NumpyDocString(inspect.cleandoc(doc))
    params, var_kw = _signature_names(obj)
    in_parameters = _documented(parsed["Parameters"])
    documented = list(in_parameters)
    if is_class and dataclasses.is_dataclass(obj):
        documented += _documented(parsed["Attributes"])  # a field is both
    out = []
    missing = [p for p in params if p not in documented]
    if missing:
        out.append(f"{name}: parameters not documented: {', '.join(missing)}")
    # a name under Parameters must be one the signature takes (Attributes may list
    # more: properties); with **kwargs, the keywords it passes on may be named too
    extra = [p for p in in_parameters if p not in params]
    if extra and not var_kw:
        out.append(f"{name}: documented parameters not in the signature: {', '.join(extra)}")
    if not is_class:
        returns = _returns_value(obj)
        if returns and not (parsed["Returns"] or parsed["Yields"]):
            out.append(f"{name}: returns a value but has no Returns section")
        if not returns and parsed["Returns"]:
            out.append(f"{name}: has a Returns section but returns nothing")
    return out


ITEMS = exported()


def test_the_exported_surface_is_collected():
    # a collector that found nothing would let every docstring pass
    assert {"frf", "GearTrain", "GearTrain.add_mesh", "Response.mesh_force"} <= set(ITEMS)
    assert "GearTrain.derived" in ITEMS  # a method inherited from a geartrain base
    assert {"geometry.iso6336", "models.model_c", "geometry.MeshStiffness"} <= set(ITEMS)
    assert len(ITEMS) > 150


@pytest.mark.parametrize("name", sorted(ITEMS))
def test_docstring_matches_signature(name):
    assert problems(name, ITEMS[name]) == []


def test_every_public_property_says_what_it_is():
    # a property takes no parameters, but an undocumented one is still an unknown
    missing = []
    for name, cls in ITEMS.items():
        if not inspect.isclass(cls):
            continue
        for owner in _own_classes(cls):
            for attr, member in vars(owner).items():
                if attr.startswith("_"):
                    continue
                if isinstance(member, property | functools.cached_property):
                    if not (member.__doc__ or "").strip():
                        missing.append(f"{name}.{attr}")
    assert missing == []


def test_the_check_finds_what_it_should():
    def good(a, b=1.0, *, c=None):
        """Do.

        Parameters
        ----------
        a : float
            A.
        b, c : float, optional
            B and C.

        Returns
        -------
        float
        """
        return a

    def undocumented(a, b):
        """Do.

        Parameters
        ----------
        a : float
            A.
        z : float
            Gone.
        """

    def unreturned(a):
        """Do.

        Parameters
        ----------
        a : float
            A.
        """
        return a

    def stale(a):
        """Do.

        Parameters
        ----------
        a : float
            A.

        Returns
        -------
        float
        """

        def inner():
            return a  # a nested function's return is not this function's

        inner()

    class Plain:
        """A class.

        Parameters
        ----------
        a : float
            A.
        """

        def __init__(self, a, b=0):
            self.a, self.b = a, b

    @dataclasses.dataclass
    class Fields:
        """A result.

        Attributes
        ----------
        a : float
            A field, so a parameter of the constructor too.
        total : float
            A property: listed, not a parameter.
        """

        a: float

        @property
        def total(self):
            return self.a

    assert problems("Plain", Plain) == ["Plain: parameters not documented: b"]
    assert problems("Fields", Fields) == []
    assert problems("good", good) == []
    assert problems("undocumented", undocumented) == [
        "undocumented: parameters not documented: b",
        "undocumented: documented parameters not in the signature: z",
    ]
    assert problems("unreturned", unreturned) == [
        "unreturned: returns a value but has no Returns section"
    ]
    assert problems("stale", stale) == ["stale: has a Returns section but returns nothing"]


def test_the_transfer_file_classes_pass_the_same_check():
    # not exported (gt.noise and the coupled housing take them from their files), so
    # the collector above does not reach them: their public surface, checked alike
    from geartrain.quantities import transfer_files as tf

    out = []
    for cls in (tf.Table, tf.Transfers, tf.Receptance, tf.Receiver):
        for attr, member in vars(cls).items():
            if attr.startswith("_"):
                continue
            name = f"{cls.__name__}.{attr}"
            if isinstance(member, property | functools.cached_property):
                if not (member.__doc__ or "").strip():
                    out.append(f"{name}: no docstring")
            elif inspect.isfunction(member):
                out += problems(name, member)
    assert out == []
