"""Parameter studies: many variants of one train, solved together.

A :class:`Study` is a base train plus named cases, each a mapping of changes:

* ``"zeta"``: the modal damping ratio of that case;
* ``"<tag>_scale"``: a factor on every field a kind tags so (``"bearing_scale"``: every
  bearing stiffness);
* a field name (``"ste"``, ``"friction"``): one value for every element that has the
  field, or ``{element: value}``;
* ``(component, field)``: any validated field of a body or element, e.g.
  ``("p1", "bearing.kx")``, ``("p1-g1", "stiffness")``, ``("g1", "inertia")``.

Variants share the topology, so the changed fields are stacked along a leading case
axis and go through the same forward map as a single train's
(:func:`geartrain.numeric.assembly.element_groups`); they are assembled, decomposed and swept
in batched array operations (numpy's ``eigh`` and matmul broadcast over it): there is
no Python loop over cases in the linear algebra. Cases are cut into chunks that any
:class:`concurrent.futures.Executor` may run (a ``dask.distributed`` client's
``get_executor()`` spreads them over a cluster); every chunk computes the same numbers
wherever it runs.
"""

from __future__ import annotations

import collections
import contextlib
import dataclasses
import functools
import itertools
import os
import pickle
import sys
import uuid
import warnings
from collections.abc import Callable, Iterable, Iterator, Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from geartrain.analysis.excitation import Excitation
from geartrain.analysis.harmonic import HarmonicAnalysis, _vector_lines, output_channels
from geartrain.analysis.orders import series_table
from geartrain.analysis.response import Response, frequency_grid
from geartrain.analysis.results import Result, draw, shape, table
from geartrain.components import KINDS
from geartrain.components.base import RULES
from geartrain.errors import (
    GearTrainError,
    GearTrainWarning,
    ParameterError,
    TopologyError,
    warn,
)
from geartrain.model.train import GearTrain
from geartrain.numeric.assembly import assemble, element_groups
from geartrain.numeric.checks import check_conditioning
from geartrain.quantities.memory import require
from geartrain.quantities.validation import _SMALLEST_NORMAL, check_number

#: Default chunk size: about this many bytes of response per chunk, at most CHUNK_MAX cases
#: (python benchmarks/bench_study.py: 100-200 cases of Model C at 2,000 points ran fastest).
CHUNK_BYTES = 32 * 2**20
CHUNK_MAX = 1024

#: A reduced run (``reduce=``) sweeps its chunk in slices of about this many bytes of
#: response, each reduced while it is in the cache (python benchmarks/bench_study.py),
#: and sizes its chunk by the set-up instead: about SETUP_BYTES for SETUP_ARRAYS arrays
#: of N x (N + outputs) doubles per case (M, K, shapes, channels and their products).
SWEEP_BYTES = 16 * 2**20
SETUP_BYTES = 64 * 2**20
SETUP_ARRAYS = 16


def _scale_keys() -> dict[str, list[tuple[str, str]]]:
    """``{"<tag>_scale": [(kind, field), ...]}`` from the kinds' scale tags."""
    out: dict[str, list[tuple[str, str]]] = {}
    for k in KINDS.values():
        for tag, fields in k.scale_tags.items():
            out.setdefault(f"{tag}_scale", []).extend((k.name, f) for f in fields)
    return out


def scaled_fields(train: GearTrain, pairs) -> list[tuple[str, str]]:
    """``(element, field)`` of every element a scale acts on: of a kind in ``pairs``
    (``[(kind, field), ...]``, :func:`_scale_keys`), the field not ``"rigid"``."""
    return [
        (e.name, f)
        for e in train.elements()
        for kname, f in pairs
        if e.kind == kname and f in e.attrs and not isinstance(e.attrs[f], str)
    ]


def _holders(train: GearTrain, fieldname: str) -> dict[str, str]:
    """Every compliant element whose kind has ``fieldname``: ``{name: kind}`` (a rigid
    one has no field to vary)."""
    return {
        e.name: e.kind
        for e in train.elements()
        if fieldname in KINDS[e.kind].field_names and not KINDS[e.kind].is_rigid(e.attrs)
    }


def _check_variable(train: GearTrain, slot: tuple) -> None:
    """A rigid element's fields are fixed: a study varies compliant ones (a rigid
    connection changes the equations, not a parameter of them)."""
    role, name, field = slot
    d = train.attrs_of(role, name)
    if role == "element" and KINDS[d["kind"]].is_rigid(d):
        raise ParameterError(f"{d['kind']} {name!r} is rigid: a study cannot vary its fields")
    # a field a series replaces (a mesh's ste beside ste_orders, or computed from the
    # teeth: ste = {model = "contact"}) would be a column the series overrules: the
    # study's cases would all give the base train's answer
    kind = KINDS.get(d.get("kind"))
    for t in kind.tables if kind is not None else ():
        table, derived = series_table(d, t.name) if t.series_of == field else (None, False)
        if table is None:
            continue
        why = (
            f"its {field} is computed from the teeth ({field} = {{ model = ... }})"
            if derived
            else f"its {field} is given per order by {t.name}"
        )
        raise ParameterError(
            f"{d['kind']} {name!r}: a study cannot vary {field}: {why} (a series a study "
            f"holds fixed); to vary it, give {field} as a number in the base train"
        )


def _number(value, key) -> float:
    if isinstance(value, str):
        raise ParameterError(f"{key}: a study varies numbers, got {value!r}")
    return value


def _normalise_case(train: GearTrain, name: str, changes: Mapping, cache: dict) -> dict:
    """A case's changes as ``{"zeta": value, (role, component, field): value}``, each
    value validated; ``cache`` keeps :meth:`GearTrain.resolve` per key, and the scale
    tags and field holders, across the cases of one study."""
    if not isinstance(changes, Mapping):
        raise ParameterError(f"study case {name!r}: changes must be a mapping, got {changes!r}")
    out: dict[Any, Any] = {}
    where = f"study case {name!r}"
    by: dict[Any, Any] = {}  # which key set each slot: two keys for one field are refused
    factors = []  # scales apply after every explicit value, so the order does not matter
    for key, value in changes.items():
        if isinstance(key, tuple) and len(key) == 2:
            # first and lean: a study may hold many thousands of these
            slot = cache.get(key)
            try:
                if slot is None:
                    slot = cache[key] = train.resolve(*key)
                    _check_variable(train, slot)
                if slot in out:  # named with the case below
                    raise ParameterError(_overlap(slot, by[slot], key))
                out[slot] = _number(train.check(*key, value), key)
                by[slot] = key
            except (ParameterError, TopologyError) as err:  # only now naming the case
                raise type(err)(f"{where}: {err}") from None
            continue
        if key == "zeta":
            out[key] = check_number(where, "zeta", value, strict=False)
            continue
        scales = cache.get("_scales")
        if scales is None:  # once per study, not once per case
            scales = cache["_scales"] = _scale_keys()
        if key in scales:
            factors.append((key, check_number(where, key, value)))
            continue
        holders = {}
        if isinstance(key, str):
            holders = cache.get(("_holders", key))
            if holders is None:
                holders = cache[("_holders", key)] = _holders(train, key)
        if not holders:
            raise ParameterError(
                f"{where}: unknown change {key!r}; expected 'zeta', one of "
                f"{tuple(_scale_keys())}, a field name or a (component, field) pair"
            )
        values = value if isinstance(value, Mapping) else {m: value for m in holders}
        for m, v in values.items():
            if m not in holders:
                label = "/".join(sorted(set(holders.values())))
                raise TopologyError(
                    f"{where}: {key} for unknown {label} {m!r} ({label}: {list(holders)})"
                )
            slot = ("element", m, key)
            if slot in out:
                raise ParameterError(f"{where}: {_overlap(slot, by[slot], key)}")
            try:
                _check_variable(train, slot)
                out[slot] = _number(train.check(m, key, v), (m, key))
                by[slot] = key
            except (ParameterError, TopologyError) as err:
                raise type(err)(f"{where}: {key}: {err}") from None
    # a scale multiplies the field's value in this case: the explicit one if the case
    # sets it, else the train's (docs/studies.md)
    for key, factor in factors:
        for name, f in scaled_fields(train, scales[key]):
            slot = ("element", name, f)
            out[slot] = out.get(slot, train.element(name).attrs[f]) * factor
    return out


def _overlap(slot: tuple, first, second) -> str:
    """The message refusing two changes of one case that set the same field, naming
    both (which one won would depend on the order of the mapping)."""
    name = lambda k: ".".join(k) if isinstance(k, tuple) else str(k)  # noqa: E731
    return f"{name(first)} and {name(second)} both set {slot[1]}.{slot[2]}; give one"


@dataclass(repr=False)
class StudyResult(Result):
    """What a study computed, by case.

    Attributes
    ----------
    names : list of str
        Case names, in order (the leading axis of every array).
    frequencies_hz : ndarray, shape (n_cases, n_modes)
    response : Response or None
        Batched response (``values`` of shape ``(n_cases, n_f, n_outputs)``), unless the
        run was reduced.
    reduced : ndarray or None
        ``reduce(response)`` of every case, when the run asked for it.
    info : dict
        How it was computed (train, cases, chunks).
    units : str
        The base train's unit system.

    The response's values are complex (:class:`Response`); ``frequencies_hz`` real.
    ``print()`` shows each case's lowest flexible frequency and peak summed bearing
    force (:meth:`summary`).
    """

    names: list[str]
    frequencies_hz: np.ndarray
    response: Response | None = None
    reduced: np.ndarray | None = None
    info: dict = field(default_factory=dict)
    units: str = ""

    drawer: ClassVar[str] = "spectra"
    arrays: ClassVar[tuple[str, ...]] = ("frequencies_hz", "reduced")

    def _title(self) -> str:
        kept = (
            f"response {self.response.values.shape}"
            if self.response is not None
            else "reduced"
            if self.reduced is not None
            else "modes only"
        )
        train = self.info.get("train", "")
        return f"{train!r}, {len(self.names)} cases; {kept}; units {self.units or '?'}"

    def summary(self) -> str:
        """A table of the cases: the lowest flexible natural frequency and, with a kept
        response, the peak of the summed bearing force (magnitude) and its frequency.

        Returns
        -------
        str
        """
        if not self.names and self.reduced is not None:  # a fold: no case kept
            count = self.info.get("cases", 0)
            return f"{self.info.get('train', '')}: study of {count} cases, folded: {self.reduced}"
        r = self.response
        forces = r is not None and bool(r.components("bearing_force"))
        heads = ["case", "lowest flexible (Hz)"]
        if forces:
            heads += ["peak summed bearing force", "at (Hz)"]
            total = r.bearing_force_sum()
        rows = []
        for i, name in enumerate(self.names):
            f = self.frequencies_hz[i]
            flexible = f[f > 0]
            row = [str(name), f"{flexible.min():.6g}" if flexible.size else "-"]
            if forces:
                j = int(np.argmax(total[i]))
                row += [f"{total[i, j]:.5g}", f"{r.frequency_hz[j]:.6g}"]
            rows.append(row)
        unit = f"; bearing forces in {r.unit('bearing_force')}" if forces else ""
        head = f"{self.info.get('train', '')}: study of {len(self.names)} cases{unit}"
        return head + "\n" + table(heads, rows)

    def to_dict(self) -> dict:
        """Plain data (JSON-ready).

        Returns
        -------
        dict
            ``train``, ``names``, ``frequencies_hz`` (cases x modes), ``response`` (its
            :meth:`Response.to_dict`, one list per case, or None), ``reduced`` (or
            None; a fold's result as its own ``to_dict`` or its fields, e.g.
            :class:`~geartrain.analysis.sampling.Moments`' ``n``, ``mean``, ``m2``,
            ``min``, ``max``), ``cases`` (how many ran) and ``units``.
        """
        response = None if self.response is None else self.response.to_dict()
        return {
            "train": self.info.get("train", ""),
            "names": [str(n) for n in self.names],
            "frequencies_hz": np.asarray(self.frequencies_hz).tolist(),
            "response": response,
            "reduced": _plain(self.reduced),
            "cases": self.info.get("cases", len(self.names)),
            "units": {"system": self.units, "frequencies_hz": "Hz"}
            | ({} if response is None else {"response": response["units"]}),
        }

    def case(self, name: str) -> Response:
        """The response of one case.

        Parameters
        ----------
        name : str
            The case's name, one of :attr:`names`.

        Returns
        -------
        Response
            Its (unbatched) response.

        Raises
        ------
        ParameterError
            If the study was run with ``reduce=`` (no responses kept).
        """
        if self.response is None:
            raise ParameterError("this study was run with reduce=...: no responses kept")
        if name not in self.names:
            shown = ", ".join(repr(n) for n in self.names[:10])
            more = " ..." if len(self.names) > 10 else ""
            raise TopologyError(f"study: no case named {name!r} (cases: {shown}{more})")
        return self.response.case(self.names.index(name))

    def plot(
        self,
        quantity: Callable[[Response], np.ndarray] | None = None,
        *,
        ylabel: str | None = None,
        title: str = "",
        ax=None,
        path=None,
        overwrite: bool = False,
    ):
        """Overlay ``quantity(response)`` (e.g. ``lambda r: r.bearing_force("p1")``) of every
        case on log axes, labelled by case name.

        Parameters
        ----------
        quantity : callable, optional
            A real curve of a case's :class:`Response` (default: the summed bearing
            force, a magnitude).
        ylabel : str, optional
            Default: the summed bearing force's unit, without ``quantity``.
        title : str
        ax : matplotlib.axes.Axes, optional
        path : str or Path, optional
            Also save it there (atomically).
        overwrite : bool
            Replace an existing ``path``.

        Returns
        -------
        matplotlib.axes.Axes
        """
        if self.response is None:
            raise ParameterError("this study kept no responses (reduce=... or no frequencies)")
        if quantity is None:
            quantity = Response.bearing_force_sum
            ylabel = ylabel or f"summed bearing force, {self.response.unit('bearing_force')}"
        if ylabel is None:
            raise ParameterError("plot(quantity, ylabel=...): name the quantity's axis")
        f = self.response.frequency_hz
        curves = {n: (f, quantity(self.case(n))) for n in self.names}
        return draw(
            "spectra", curves, ylabel=ylabel, title=title, ax=ax, path=path, overwrite=overwrite
        )


def _plain(value):
    """A study's ``reduced`` as JSON data: arrays and numbers as lists and floats, a fold's
    result by its own ``to_dict`` or, a dataclass, its fields."""
    if value is None:
        return None
    if hasattr(value, "to_dict"):
        return value.to_dict()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: _plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    out = np.asarray(value)
    if out.dtype == object:
        raise ParameterError(
            f"study: the reduced result {type(value).__name__} has no to_dict: give it one "
            "for JSON"
        )
    return out.tolist()


def _overrides(base: GearTrain, block: _Block, excitation: Excitation) -> dict:
    """The changed fields of a block of cases as ``{(role, name, field): array over
    cases}``, in sorted order; a field enters only if some case of the block sets it
    (so a chunk is assembled as it would be alone); the excitation's own field changes
    (a per-mesh friction coefficient) apply to all."""
    n = len(block.names)
    overrides = {k: block.cols[k] for k in sorted(block.cols) if block.touched[k].any()}
    meshes = [e.name for e in base.elements() if "ste" in KINDS[e.kind].roles.values()]
    for (m, fieldname), v in excitation.field_changes(meshes).items():
        overrides[("element", m, fieldname)] = np.full(n, v)
    return overrides


@dataclass
class _Block:
    """Cases as arrays: their names, damping ratios and one column per changed field
    (the base value where a case leaves it), with a mask of the cases that set it."""

    names: list[str]
    zeta: np.ndarray
    cols: dict
    touched: dict

    def __len__(self) -> int:
        return len(self.names)

    def slice(self, i: int, j: int) -> _Block:
        return _Block(
            self.names[i:j],
            self.zeta[i:j],
            {k: v[i:j] for k, v in self.cols.items()},
            {k: v[i:j] for k, v in self.touched.items()},
        )


class _Raw:
    """A stream's chunk as read, for a worker to normalise (:class:`_Cases`) and check:
    so that the client of a cluster only reads the stream and ships it.

    Its pairs are pickled once, here, into one bytes object, and only that and the first
    and last names travel: dask keeps its recent messages (up to
    ``distributed.admin.low-level-log-length`` of them, each holding a task's arguments)
    in the client, the scheduler and the workers, which as Python objects made a chunk of
    1,024 cases of Model C 0.67 MB wherever it was kept, and as bytes 0.1 MB. ``names``
    is every name here (the study may keep them), the first and last after a pickle."""

    def __init__(self, pairs: list):
        self.data = pickle.dumps(pairs, protocol=pickle.HIGHEST_PROTOCOL)
        self.names = [str(n) for n, _ in pairs]
        self.n = len(pairs)

    def __len__(self) -> int:
        return self.n

    @property
    def pairs(self) -> list:
        return pickle.loads(self.data)

    def __getstate__(self) -> dict:
        return {"data": self.data, "names": self.names[:1] + self.names[-1:], "n": self.n}


#: The plain numbers a study applies as arrays: anything else (a unit, a string, a
#: bool) goes through the field's own check, case by case.
_PLAIN = (float, int, np.float64)


class _Cases:
    """Turns ``(name, changes)`` pairs into :class:`_Block` s. Each key is resolved once
    per study (its slot, its field's rule, the base value); plain numbers are written
    straight into the columns and checked as arrays; any other key or value goes through
    :func:`_normalise_case`. On any error the cases up to the failing one are run
    through :func:`_normalise_case` in order, so the first bad case raises its own
    message, as when each case was normalised alone."""

    def __init__(self, base: GearTrain, damping: float):
        self.base = base
        self.damping = damping
        self.cache: dict = {}  # _normalise_case's
        self.slots: dict = {}  # key -> (slot, field) or None (not a fast key)
        self.defaults: dict = {}  # slot -> base value

    def _slot(self, key):
        try:
            return self.slots[key]
        except KeyError:
            pass
        out = None
        if isinstance(key, tuple) and len(key) == 2:
            slot = self.base.resolve(*key)  # raises naming the component and field
            _check_variable(self.base, slot)
            d = self.base.attrs_of(slot[0], slot[1])
            f = KINDS[d["kind"]].field(slot[2]) if d["kind"] in KINDS else None
            if f is not None and not (f.integer or f.given_min is not None):
                out = (slot, f)
                self.defaults[slot] = d[slot[2]]
        self.slots[key] = out
        return out

    def block(self, items: list) -> _Block:
        uniform = self._uniform(items)
        if uniform is not None:
            return uniform
        n = len(items)
        names = [str(name) for name, _ in items]
        zeta = np.full(n, float(self.damping))
        cols: dict = {}
        touched: dict = {}
        plain: dict = {}  # slot -> mask of values to check as arrays
        rules: dict = {}
        c = 0
        try:
            for c, (_, changes) in enumerate(items):
                if not isinstance(changes, Mapping):
                    raise ParameterError
                rest = False
                for key, value in changes.items():
                    if key == "zeta" and type(value) in _PLAIN:
                        zeta[c] = value
                        if not value >= 0.0 or not np.isfinite(zeta[c]):
                            raise ParameterError
                        continue
                    fast = self._slot(key) if type(value) in _PLAIN else None
                    if fast is None:
                        rest = True
                        break
                    slot, f = fast
                    col = cols.get(slot)
                    if col is None:
                        col = cols[slot] = np.full(n, self.defaults[slot])
                        touched[slot] = np.zeros(n, bool)
                        plain[slot] = np.zeros(n, bool)
                        rules[slot] = f
                    elif touched[slot][c]:  # two keys, one field: refused, named below
                        raise ParameterError
                    col[c] = value
                    touched[slot][c] = plain[slot][c] = True
                if rest:  # the reference path, for the whole case (order matters)
                    zeta[c] = self.damping
                    for slot, mask in touched.items():
                        if mask[c]:
                            cols[slot][c] = self.defaults[slot]
                            mask[c] = plain[slot][c] = False
                    out = _normalise_case(self.base, names[c], changes, self.cache)
                    for slot, value in out.items():
                        if slot == "zeta":
                            zeta[c] = value
                            continue
                        col = cols.get(slot)
                        if col is None:
                            default = self.base.attrs_of(slot[0], slot[1])[slot[2]]
                            self.defaults.setdefault(slot, default)
                            col = cols[slot] = np.full(n, default)
                            touched[slot] = np.zeros(n, bool)
                            plain[slot] = np.zeros(n, bool)
                        col[c] = value
                        touched[slot][c] = True
        except (GearTrainError, OverflowError, TypeError, ValueError):
            self._reference(items[: c + 1])
            raise
        bad = [int(np.argmax(m)) for m in self._bad(cols, plain, rules) if m.any()]
        if bad:
            self._reference(items[: min(bad) + 1])
        return _Block(names, zeta, cols, touched)

    def _uniform(self, items: list) -> _Block | None:
        """:meth:`block` for the usual chunk, every case a dict of the same keys, each a
        field applied as an array (or ``"zeta"``), every value a plain number: its
        values read a case at a time into one table, then checked column by column (a
        tenth of the work of the case-by-case path, whose numbers it gives); None for any
        other chunk."""
        if not items or type(items[0][1]) is not dict:
            return None
        keys = tuple(items[0][1])
        try:
            slots = [None if k == "zeta" else self._slot(k) for k in keys]
        except (ParameterError, TopologyError):  # refused by the path that names the case
            return None
        fields = [x for x in slots if x is not None]
        if len(fields) + keys.count("zeta") != len(keys) or keys.count("zeta") > 1:
            return None
        if len({slot for slot, _ in fields}) < len(fields):  # two keys, one field
            return None
        rows = []
        for _, changes in items:
            if type(changes) is not dict or tuple(changes) != keys:
                return None
            rows.append(tuple(changes.values()))
        if not set(map(type, itertools.chain.from_iterable(rows))) <= set(_PLAIN):
            return None
        n = len(items)
        try:
            table = np.array(rows, dtype=float).reshape(n, len(keys))
        except (OverflowError, ValueError):  # an integer beyond a double: named the slow way
            return None
        zeta = np.full(n, float(self.damping))
        cols, touched, plain, rules = {}, {}, {}, {}
        for j, x in enumerate(slots):
            if x is None:
                zeta = np.ascontiguousarray(table[:, j])
                bad = ~(zeta >= 0.0) | ~np.isfinite(zeta)
                if bad.any():
                    self._reference(items[: int(np.argmax(bad)) + 1])
                continue
            slot, f = x
            cols[slot] = np.ascontiguousarray(table[:, j])
            touched[slot] = plain[slot] = np.ones(n, bool)
            rules[slot] = f
        bad = [int(np.argmax(m)) for m in self._bad(cols, plain, rules) if m.any()]
        if bad:
            self._reference(items[: min(bad) + 1])
        return _Block([str(name) for name, _ in items], zeta, cols, touched)

    @staticmethod
    def _bad(cols, plain, rules):
        """Per slot, the plainly given values a field's check would refuse (as
        :meth:`Field.check` and :func:`check_number` do, on arrays)."""
        for slot, f in rules.items():
            minimum, strict = RULES[f.rule]
            normal = strict or f.rule == "massless"
            x = cols[slot]
            with np.errstate(invalid="ignore"):
                bad = ~np.isfinite(x)
                if normal and minimum == 0.0:
                    bad |= (x > 0) & (x < _SMALLEST_NORMAL)
                if minimum is not None:
                    bad |= ~(x > minimum) if strict else ~(x >= minimum)
            yield bad & plain[slot]

    def _reference(self, items) -> None:
        """Normalise ``items`` one by one the reference way (raises at the first bad)."""
        for name, changes in items:
            _normalise_case(self.base, str(name), changes, self.cache)
        raise ParameterError(f"study: a case was refused ({items[-1][0]!r})")  # not reached


def _check_block(base: GearTrain, excitation: Excitation, block: _Block) -> None:
    """The warnings a single train gets, for every case of ``block`` at once: damping
    ratios of 1 or more, and stiffness ratios double precision cannot resolve."""
    over = [block.names[i] for i in np.flatnonzero(block.zeta >= 1.0)]
    if over:
        warn(
            f"study of {base.name!r}: damping ratio >= 1 (critically damped or "
            f"more) in {len(over)} case(s): {over[:5]}{' ...' if len(over) > 5 else ''}"
        )
    overrides = _overrides(base, block, excitation)
    if overrides:
        groups = element_groups(base, overrides)
        check_conditioning(base, groups, block.names)


def _chunks(cases: Iterable, size: int) -> Iterator[list]:
    """``(name, changes)`` pairs, ``size`` at a time (the last shorter)."""
    it = iter(cases)
    while True:
        piece = list(itertools.islice(it, size))
        if not piece:
            return
        for pair in piece:
            if not (isinstance(pair, tuple) and len(pair) == 2):
                raise ParameterError(
                    f"study: a stream of cases yields (name, changes) pairs, got {pair!r:.80}"
                )
        yield piece


@dataclass
class _Prepared:
    """What every chunk of one run shares: a worker keeps it (see :func:`_system`)."""

    base: GearTrain
    damping: float
    excitation: Excitation
    outputs: Any
    f: np.ndarray
    reduce: Callable | None
    combine: Callable | None = None
    sweep: int | None = None  # cases per response of a reduced run (None: the chunk)
    # a worker's normaliser of raw stream chunks (made there, once per run)
    normaliser: Any = field(default=None, repr=False, compare=False)

    def block(self, raw: _Raw) -> _Block:
        """``raw`` normalised and checked, as :meth:`Study._stream_blocks` does."""
        if self.normaliser is None:
            self.normaliser = _Cases(self.base, self.damping)
        b = self.normaliser.block(raw.pairs)
        _check_block(self.base, self.excitation, b)
        return b


#: A worker's prepared systems, by token: shipped once, reused for every chunk.
_SYSTEMS: dict = {}


def _system(token, shipped) -> _Prepared:
    """The prepared system of a run: ``shipped`` is the object itself (same process, a
    dask future resolved on the worker) or its pickle, unpickled once per worker."""
    if not isinstance(shipped, (bytes, bytearray)):
        return shipped
    prep = _SYSTEMS.get(token)
    if prep is None:
        if len(_SYSTEMS) > 8:  # old runs' systems
            _SYSTEMS.clear()
        prep = _SYSTEMS[token] = pickle.loads(shipped)
    return prep


def pin_threads(threads: int = 1) -> None:
    """Pin this process's BLAS/OpenMP pools to ``threads`` threads (a worker's
    initializer: two workers on two cores each running a two-thread BLAS fight for the
    cores). Through threadpoolctl when installed, else through the environment
    variables, which only bind a BLAS not yet loaded.

    Parameters
    ----------
    threads : int
        Threads per pool.
    """
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = str(threads)
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        return
    global _LIMITS
    _LIMITS = threadpool_limits(threads)  # kept: the limit holds while it lives


_LIMITS = None


@contextlib.contextmanager
def _blas_threads(threads: int | None):
    """BLAS limited to ``threads`` while a study runs here (None: as it is). A chunk's
    products are many small matrices, which a threaded BLAS splits at a loss: on two
    shared cores its spinning threads made the 10,000-case benchmark several times
    slower (python benchmarks/bench_study.py). Needs threadpoolctl, else a no-op."""
    if threads is None:
        yield
        return
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        yield
        return
    with threadpool_limits(threads, user_api="blas"):
        yield


def process_pool(workers: int = 2):
    """A process pool for :meth:`Study.run`: each worker pins its BLAS to one thread
    (:func:`pin_threads`) and keeps each run's prepared system after its first chunk.

    Parameters
    ----------
    workers : int
        Worker processes.

    Returns
    -------
    concurrent.futures.ProcessPoolExecutor
    """
    from concurrent.futures import ProcessPoolExecutor

    return ProcessPoolExecutor(workers, initializer=pin_threads, initargs=(1,))


#: The dask settings :func:`local_cluster` starts its workers with, and why.
DASK_CONFIG = {
    # nannies fix MALLOC_TRIM_THRESHOLD_ in their workers, which turns off glibc's
    # adaptive mmap threshold: every large temporary is then mapped and page-faulted
    # afresh (a worker's CPU per variant fell from 1,490 to 920 us with it unset)
    "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
    # the statistical profiler samples every thread's stack each 10 ms: on this
    # machine 15-20 % of a worker's CPU in a study (python benchmarks/bench_study.py)
    "distributed.worker.profile.enabled": False,
    # the system monitor's default 0.5 s polling, for a dashboard nobody watches; the
    # event loops' health tick (20 ms) and the memory monitors (100 ms), slower: they
    # wake every process of the cluster, the client's too, however long a task runs
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.admin.tick.interval": "200ms",
    "distributed.worker.memory.monitor-interval": "1s",
    # every comm keeps its last messages, the scheduler its last transitions and events
    # and a worker its last stimuli, this many of each (default 1,000), for debugging:
    # each a task with its arguments, a chunk of cases, so that a stream's memory grew
    # with its count up to 1,000 chunks (python benchmarks/bench_study.py --stream). The
    # client's own comm takes the setting when the Client is made in it.
    "distributed.admin.low-level-log-length": 50,
}


def local_cluster(workers: int = 2, **kwargs):
    """A local dask cluster for :meth:`Study.run`: ``workers`` processes of one thread
    each (dask's nannies pin their BLAS to one thread), started with
    :data:`DASK_CONFIG` (glibc's adaptive mmap threshold kept, the workers' profiler
    off), so that the study's work, not the cluster's, takes the cores. Needs
    ``geartrain[parallel]``.

    Parameters
    ----------
    workers : int
        Worker processes.
    **kwargs
        Passed to ``dask.distributed.LocalCluster`` (e.g. ``memory_limit``).

    Returns
    -------
    dask.distributed.LocalCluster
        Use it as a context manager; ``Client(cluster)`` is the study's executor.
    """
    try:
        import dask
        from dask.distributed import LocalCluster
    except ImportError:
        raise ParameterError(
            "a dask cluster needs dask.distributed: pip install 'geartrain[parallel]'"
        ) from None
    opts = dict(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    opts |= kwargs
    if opts["dashboard_address"] is None:
        # no dashboard, but dask's scheduler still serves its HTTP routes (health,
        # metrics) on dashboard_address, or on port 8787 when that is None: with another
        # cluster on this machine it then warns "Port 8787 is already in use". A port the
        # system picks, on this machine only, is what "no dashboard" means here.
        http = {"dashboard": False, "dashboard_address": "127.0.0.1:0"}
        opts["scheduler_kwargs"] = http | (opts.get("scheduler_kwargs") or {})
    with dask.config.set(DASK_CONFIG):
        return LocalCluster(**opts)


def _run_chunk(payload) -> tuple:
    """Solve one chunk of cases (a module-level function, so process pools and dask can
    ship it): the changed fields are batched along a case axis and go through the same
    forward map (:func:`element_groups`) as a single train."""
    token, shipped, block = payload
    p = _system(token, shipped)
    if isinstance(block, _Raw):  # normalised here; the warnings go back with the result
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            out = _solve_chunk(p, p.block(block))
        return out + ([(str(w.message), w.category) for w in caught],)
    return _solve_chunk(p, block) + ([],)


def _solve_chunk(p: _Prepared, block: _Block) -> tuple:
    base, excitation, outputs, f, reduce = p.base, p.excitation, p.outputs, p.f, p.reduce
    n = len(block)
    zeta = block.zeta
    overrides = _overrides(base, block, excitation)
    groups = element_groups(base, overrides)
    # Cases whose changes alter which DOFs couple (a mesh angle leaving 0 couples x and
    # y) are solved apart: each case then gets the block partition it would get alone,
    # and so the same numbers as when run by itself. Usually every case couples alike
    # and the analysis of the whole chunk is the one used.
    analysis = HarmonicAnalysis.from_system(
        base, assemble(base, groups, validate=False), zeta=zeta, outputs=outputs
    )
    K = np.broadcast_to(analysis.system.K, (n,) + analysis.system.K.shape[-2:])
    nonzero = np.packbits((K != 0).reshape(n, -1), axis=1)
    _, pattern = np.unique(nonzero.view(f"V{nonzero.shape[1]}").ravel(), return_inverse=True)
    pieces = [np.flatnonzero(pattern == k) for k in range(pattern.max() + 1)]
    freq = values = reduced = None
    outs: list = []
    for idx in pieces:
        if len(pieces) > 1:
            sub = {k: v[idx] for k, v in overrides.items()}
            system = assemble(base, element_groups(base, sub), validate=False)
            analysis = HarmonicAnalysis.from_system(base, system, zeta=zeta[idx], outputs=outputs)
        fr = np.sqrt(analysis.omega2) / (2 * np.pi)
        fr = np.broadcast_to(fr, (len(idx),) + fr.shape[-1:])
        freq = np.empty((n,) + fr.shape[1:]) if freq is None else freq
        freq[idx] = fr
        if f.size == 0:
            continue
        u = analysis.amplitudes(excitation, f[:1])[..., 0, :]
        u = np.broadcast_to(u, (len(idx),) + u.shape[-1:])
        if reduce is None:
            r = analysis.response(f, inputs=u)
            outs = r.outputs
            values = np.empty((n,) + r.values.shape[1:], complex) if values is None else values
            values[idx] = np.broadcast_to(r.values, (len(idx),) + r.values.shape[-2:])
            continue
        # a reduced run sweeps the chunk a few cases at a time, each slice's response
        # reduced while it is still in the cache (the chunk's set-up is shared)
        step = len(idx) if analysis.coupling is not None else min(p.sweep or len(idx), len(idx))
        for s in range(0, len(idx), step):
            sub = analysis if step == len(idx) else analysis._cases(slice(s, s + step))
            r = sub.response(f, inputs=u[s : s + step])
            outs = r.outputs
            r.info = r.info | {
                "natural_frequencies_hz": fr[s : s + step],
                "cases": [block.names[i] for i in idx[s : s + step]],
            }
            if p.combine is not None:  # a fold: the slices' results, combined in order
                part = reduce(r)
                reduced = part if reduced is None else p.combine(reduced, part)
                continue
            value = reduce(r)
            part = np.asarray(value)
            count = len(idx[s : s + step])
            if part.dtype.kind not in "biuf" or part.ndim == 0 or len(part) != count:
                raise ParameterError(
                    f"study: reduce= gave {type(value).__name__} {shape(value)} for {count} "
                    "cases: without combine= it must give real numbers, one row per case "
                    "(give combine= to fold chunk results of any other kind)"
                )
            reduced = np.empty((n,) + part.shape[1:]) if reduced is None else reduced
            reduced[idx[s : s + step]] = part
    return freq, values, reduced, outs


class Study:
    """A base train and named cases of changes, run together.

    Parameters
    ----------
    base : GearTrain
        The train every case changes (it is not modified).
    cases : mapping or iterable
        ``{case name: {change: value}}``, or any iterable of ``(name, changes)`` pairs
        (a generator, a sampler's :meth:`~geartrain.analysis.sampling.Sampler.cases`):
        a stream is consumed chunk by chunk when the study runs, never held whole, and
        can be run once. See the module docstring for the changes.
    damping : float
        Modal damping ratio of every case that does not set ``"zeta"``.
    excitation : Excitation, optional
        Constant-amplitude excitation (default: every mesh's STE and friction).

    Examples
    --------
    >>> import geartrain as gt
    >>> s = gt.Study(gt.models.model_b(), {"I": {}, "II": {"friction": 0.15}})
    >>> r = s.run((10, 20000, 100))
    >>> r.frequencies_hz.shape, r.case("II").bearing_force("p1").shape
    ((2, 11), (100,))
    """

    def __init__(
        self,
        base: GearTrain,
        cases: Mapping[str, Mapping] | Iterable[tuple[str, Mapping]],
        *,
        damping: float = 0.01,
        excitation: Excitation | None = None,
    ):
        if not isinstance(base, GearTrain):
            raise ParameterError(f"study: base must be a GearTrain, got {type(base).__name__}")
        base = base.snapshot()  # the study reads the base as it is now, once
        stream = not isinstance(cases, Mapping)
        if stream and (isinstance(cases, (str, bytes)) or not isinstance(cases, Iterable)):
            raise ParameterError(
                f"study: cases must be a mapping {{case name: {{change: value}}}} or an "
                f"iterable of (name, changes) pairs, got {type(cases).__name__} {cases!r:.80}"
            )
        if isinstance(cases, (list, tuple)):  # held already: checked and normalised now
            bad = next((p for p in cases if not (isinstance(p, tuple) and len(p) == 2)), None)
            if bad is not None:
                raise ParameterError(
                    f"study: cases must be a mapping {{case name: {{change: value}}}} or an "
                    f"iterable of (name, changes) pairs, got {type(cases).__name__} with "
                    f"{bad!r:.80}"
                )
            stream = False
        base.validate()
        if not stream and not cases:
            raise ParameterError("a study needs at least one case")
        self.base = base
        self.damping = check_number("study", "damping ratio", damping, strict=False)
        self.excitation = Excitation() if excitation is None else excitation
        if not isinstance(self.excitation, Excitation):
            raise ParameterError(f"study: excitation must be an Excitation, got {excitation!r}")
        if not self.excitation.is_constant():
            raise ParameterError("studies take constant excitation amplitudes")
        self._normaliser = _Cases(base, self.damping)
        self._stream = iter(cases) if stream else None
        self._block = None
        if stream:
            return
        pairs = list(cases.items()) if isinstance(cases, Mapping) else list(cases)
        seen: dict[str, object] = {}
        for n, _ in pairs:  # names are strings in the result: 1 and "1" would be one
            if str(n) in seen:
                raise ParameterError(
                    f"study: case names {seen[str(n)]!r} and {n!r} are the same name "
                    f"{str(n)!r} (case names are strings); rename one"
                )
            seen[str(n)] = n
        self._block = self._normaliser.block(pairs)
        self._check(self._block)

    @property
    def cases(self) -> list[tuple[str, dict]]:
        """The cases as ``(name, {"zeta": value, (role, component, field): value})``,
        each value validated (a mapping's; a stream's are not held)."""
        b = self._block
        if b is None:
            raise ParameterError("study: a stream of cases is not held (it is run once)")
        out = []
        for c, name in enumerate(b.names):
            changes = {k: b.cols[k][c].item() for k in b.cols if b.touched[k][c]}
            if b.zeta[c] != self.damping:
                changes["zeta"] = float(b.zeta[c])
            out.append((name, changes))
        return out

    def _check(self, block: _Block) -> None:
        """The warnings a single train gets, for every case of ``block`` at once
        (:func:`_check_block`)."""
        _check_block(self.base, self.excitation, block)

    def run(
        self,
        frequencies=None,
        *,
        outputs=None,
        reduce: Callable | None = None,
        combine: Callable | None = None,
        chunk: int | None = None,
        executor=None,
        in_flight: int | None = None,
        progress: bool = False,
    ) -> StudyResult:
        """Solve every case.

        Parameters
        ----------
        frequencies : see :func:`geartrain.frequency_grid`; ``()`` for modes only.
        outputs : list of str, optional
            As for :func:`geartrain.frf`; fewer outputs, less memory.
        reduce : callable, optional
            ``reduce(batched_response) -> array (n_cases_in_chunk, ...)``, applied per
            chunk; only its results are kept (large studies). The chunk's response
            carries ``info["natural_frequencies_hz"]`` (cases x modes) and
            ``info["cases"]`` (their names).
        combine : callable, optional
            ``combine(a, b)``: with ``reduce``, fold the studies' chunk results (any
            value, e.g. :class:`~geartrain.analysis.sampling.Moments`) pairwise as a
            balanced tree over the chunks in order, so the answer does not depend on
            where or when a chunk ran; nothing per case is kept (``names`` empty,
            ``frequencies_hz`` of no rows) and memory stays bounded by the chunks in
            flight. ``reduced`` is the fold.
        chunk : int, optional
            Cases per batched solve. By default, as many as keep one chunk's response
            near ``CHUNK_BYTES`` (32 MB), between 1 and ``CHUNK_MAX`` cases: larger
            chunks amortise the batched set-up, smaller ones stay in cache and keep the
            memory of a long sweep bounded.
        executor : concurrent.futures.Executor or dask.distributed.Client, optional
            Runs the chunks; default: in this process, one after another. A process
            pool gets the prepared system pickled once (each worker unpickles it once,
            :func:`process_pool` also pins its BLAS threads); a dask client gets it
            scattered to every worker once.
        in_flight : int, optional
            Chunks submitted and not yet collected (default: twice the executor's
            workers, at least 4): a stream is read no further ahead.
        progress : bool
            Print a progress bar to stderr.

        Returns
        -------
        StudyResult
            The natural frequencies of every case, and the batched response (or the
            reduced results with ``reduce``).
        """
        f = (
            np.array([])
            if isinstance(frequencies, tuple) and not frequencies
            else frequency_grid(frequencies)
        )
        if combine is not None and (reduce is None or not f.size):
            raise ParameterError("study: combine= folds reduce=: pass reduce= and frequencies")
        if combine is not None and not callable(combine):
            raise ParameterError(f"study: combine must be callable, got {combine!r}")
        block = self._block
        if block is None and self._stream is None:
            raise ParameterError("study: its stream of cases has been run already")
        if block is None and reduce is None and f.size:
            raise ParameterError(  # a stream's cases are not held to label the response
                "study: a stream of cases keeps no responses: pass reduce= (or run modes "
                "only, frequencies=())"
            )
        if reduce is None and f.size and block is not None:
            per_case = 16 * len(f) * max(1, len(output_channels(self.base, outputs)))
            require(
                per_case * len(block),
                f"keeping the response of {len(block)} cases at {len(f)} frequencies",
                "pass reduce= to keep a summary of each case, ask for fewer outputs "
                "(outputs=), or fewer frequencies",
            )
        if chunk is None:
            chunk = self._default_chunk(len(f), outputs, reduced=reduce is not None)
        if isinstance(chunk, bool) or not isinstance(chunk, (int, np.integer)) or chunk < 1:
            raise ParameterError(f"study: chunk must be a positive integer, got {chunk!r}")
        chunk = int(chunk)
        if executor is not None and not callable(getattr(executor, "submit", None)):
            raise ParameterError(
                f"study: executor must be a concurrent.futures.Executor (with submit), "
                f"got {executor!r}"
            )
        sweep = self._sweep(len(f), outputs) if reduce is not None and f.size else None
        prep = _Prepared(
            self.base, self.damping, self.excitation, outputs, f, reduce, combine, sweep
        )
        token, shipped = _ship(prep, executor)
        if in_flight is None:
            in_flight = max(4, 2 * _workers(executor))
        if (
            isinstance(in_flight, bool)
            or not isinstance(in_flight, (int, np.integer))
            or in_flight < 1
        ):
            raise ParameterError(f"study: in_flight must be a positive integer, got {in_flight!r}")
        in_flight = int(in_flight)
        if block is not None:
            blocks = (block.slice(i, i + chunk) for i in range(0, len(block), chunk))
            total = -(-len(block) // chunk)
        else:
            stream, self._stream = self._stream, None
            # on processes or a cluster the workers normalise and check the cases
            raw = executor is not None and not isinstance(executor, ThreadPoolExecutor)
            blocks = self._stream_blocks(stream, chunk, keep_names=combine is None, raw=raw)
            total = None
        tree = _Tree(combine) if combine is not None else None
        client = _dask_client(executor)
        if client is executor and client is not None:
            # a dask client hashes a pure call's arguments (every chunk's arrays) to name
            # its task: each chunk is a new task anyway
            submit = functools.partial(client.submit, pure=False)
        else:
            submit = getattr(executor, "submit", None)
        results, names, pending = [], [], collections.deque()
        done = cases = 0

        def collect():
            nonlocal done, cases
            b, fut = pending.popleft()
            try:
                r = fut.result() if executor is not None else _run_chunk((token, shipped, b))
            except GearTrainError as err:  # name the cases: the chunk's numerics cannot
                which = repr(b.names[0]) if len(b) == 1 else f"{b.names[0]!r} ... {b.names[-1]!r}"
                raise type(err)(f"study case(s) {which} ({len(b)}): {err}") from None
            for message, category in r[4]:  # a worker's warnings, here
                if issubclass(category, GearTrainWarning):
                    warn(message)
                else:
                    warnings.warn(message, category, stacklevel=2)
            done, cases = done + 1, cases + len(b)
            if tree is not None:
                tree.push(r[2])
            else:
                results.append(r)
                names.extend(b.names)
            _progress(progress, done, total, cases)

        with _blas_threads(
            1 if executor is None or isinstance(executor, ThreadPoolExecutor) else None
        ):
            for b in blocks:
                fut = None if executor is None else submit(_run_chunk, (token, shipped, b))
                pending.append((b, fut))
                if executor is None or len(pending) >= in_flight:
                    collect()
            while pending:
                collect()
        if not done:
            raise ParameterError("a study needs at least one case")
        info = {"train": self.base.name, "cases": cases, "chunks": done}
        units = self.base.units
        if tree is not None:
            n_modes = len(self.base.dofs)
            return StudyResult(
                [], np.empty((0, n_modes)), reduced=tree.result(), info=info, units=units
            )
        freq = np.concatenate([r[0] for r in results])
        if f.size == 0:
            return StudyResult(names, freq, info=info, units=units)
        if reduce is not None:
            return StudyResult(
                names,
                freq,
                reduced=np.concatenate([r[2] for r in results]),
                info=info,
                units=units,
            )
        values = np.concatenate([r[1] for r in results])
        lines = _vector_lines(
            element_groups(self.base, _overrides(self.base, block, self.excitation))
        )
        response = Response(f, results[0][3], values, info, lines, self.base.units)
        return StudyResult(names, freq, response, info=info, units=units)

    def _stream_blocks(
        self, stream, chunk: int, keep_names: bool, raw: bool = False
    ) -> Iterator[_Block | _Raw]:
        """A stream's chunks as blocks, each checked (names unique while they are kept;
        the warnings, chunk by chunk); with ``raw``, as read (:class:`_Raw`), for the
        workers to normalise and check."""
        seen: set = set()
        for piece in _chunks(stream, chunk):
            b = _Raw(piece) if raw else self._normaliser.block(piece)
            if keep_names:
                for n in b.names:
                    if n in seen:
                        raise ParameterError(
                            f"study: case name {n!r} appears twice in the stream; rename one"
                        )
                    seen.add(n)
            if not raw:
                self._check(b)
            yield b

    def _default_chunk(self, n_f: int, outputs, reduced: bool = False) -> int:
        """Cases whose batched response (complex, ``n_f`` by the requested outputs) fills
        about ``CHUNK_BYTES``; ``CHUNK_MAX`` for modes only. A reduced run holds no
        response beyond one slice (:meth:`_sweep`): its chunk is as large as keeps the
        set-up's matrices near ``SETUP_BYTES``, at most ``CHUNK_MAX`` cases and at least
        one slice, so that the set-up's fixed cost (grouping, assembly, channels,
        rigid-body counts: some milliseconds a chunk) is spread over many cases."""
        if n_f == 0:  # modes only: no response to hold
            return CHUNK_MAX
        per_case = 16 * n_f * max(1, len(output_channels(self.base, outputs)))
        if reduced:
            n = len(self.base.dofs)
            setup = 8 * SETUP_ARRAYS * n * (n + len(output_channels(self.base, outputs)))
            return int(min(CHUNK_MAX, max(self._sweep(n_f, outputs), SETUP_BYTES // setup)))
        return int(min(CHUNK_MAX, max(1, CHUNK_BYTES // per_case)))

    def _sweep(self, n_f: int, outputs) -> int:
        """Cases per response of a reduced run: about ``SWEEP_BYTES`` of response, so that
        it is still in the cache when ``reduce`` reads it."""
        per_case = 16 * n_f * max(1, len(output_channels(self.base, outputs)))
        return int(max(1, SWEEP_BYTES // per_case))


class _Tree:
    """A balanced binary fold of chunk results in chunk order: a stack of partial
    results, each covering 2**level chunks, merged as in a binary counter, so memory is
    O(log chunks) and the order of combination depends only on the chunk count."""

    def __init__(self, combine: Callable):
        self.combine = combine
        self.stack: list = []  # (level, value)

    def push(self, value) -> None:
        level = 0
        while self.stack and self.stack[-1][0] == level:
            _, left = self.stack.pop()
            value = self.combine(left, value)
            level += 1
        self.stack.append((level, value))

    def result(self):
        value = self.stack[-1][1]
        for _, left in reversed(self.stack[:-1]):
            value = self.combine(left, value)
        return value


def _workers(executor) -> int:
    """How many workers an executor has (1 when it does not say)."""
    if executor is None:
        return 1
    n = getattr(executor, "_max_workers", None)
    if n:
        return int(n)
    client = _dask_client(executor)
    if client is not None:
        try:
            return max(1, len(client.scheduler_info().get("workers", {})))
        except Exception:  # a scheduler that does not answer: the default
            return 1
    return 1


def _dask_client(executor):
    """The dask client behind ``executor`` (a Client, or its ``get_executor()``), or
    None."""
    for obj in (executor, getattr(executor, "_client", None)):
        if obj is not None and callable(getattr(obj, "scatter", None)):
            return obj
    return None


def _ship(prep: _Prepared, executor) -> tuple:
    """``(token, shipped)``: how the chunks reach the prepared system. In this process
    or on threads the object itself; on a dask cluster a future of it scattered to
    every worker once; on any other executor its pickle, made once here and unpickled
    once per worker (:func:`_system`)."""
    token = uuid.uuid4().hex
    if executor is None or isinstance(executor, ThreadPoolExecutor):
        return token, prep
    client = _dask_client(executor)
    if client is not None:
        return token, client.scatter(prep, broadcast=True, hash=False)
    return token, pickle.dumps(prep, protocol=pickle.HIGHEST_PROTOCOL)


def _progress(show: bool, done: int, total: int | None, cases: int) -> None:
    if not show:
        return
    width = 30
    if total is None:  # a stream: its length is unknown
        sys.stderr.write(f"\r{done} chunks ({cases} cases)")
    else:
        filled = int(width * done / total)
        sys.stderr.write(
            f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} chunks ({cases} cases)"
        )
        if done == total:
            sys.stderr.write("\n")
    sys.stderr.flush()
