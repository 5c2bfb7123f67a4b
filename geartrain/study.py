"""Parameter studies: many variants of one train, solved together.

A :class:`Study` is a base train plus named cases, each a mapping of changes:

* ``"zeta"``: the modal damping ratio of that case;
* ``"bearing_scale"``: a factor on every bearing stiffness;
* ``"ste"``, ``"friction"``: one value for every mesh, or ``{mesh: value}``;
* ``(component, field)``: any validated field of a node or element, e.g.
  ``("p1", "bearing.kx")``, ``("p1-g1", "stiffness")``, ``("g1", "inertia")``.

Variants share the topology, so their element parameters are stacked along a leading
case axis and assembled, decomposed and swept in batched array operations (numpy's
``eigh`` and matmul broadcast over it); there is no Python loop over cases in the
linear algebra. Cases are cut into chunks that any :class:`concurrent.futures.Executor`
may run (a ``dask.distributed`` client's ``get_executor()`` spreads them over a
cluster); every chunk computes the same numbers wherever it runs.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .assembly import ElementGroup, element_groups, parameter_slots
from .errors import ParameterError, TopologyError
from .excitation import Excitation
from .response import HarmonicAnalysis, Response, frequency_grid, output_channels
from .train import GearTrain, check_field
from .validation import check_number

SPECIAL = ("zeta", "bearing_scale", "ste", "friction")

#: Default chunk size: about this many bytes of response per chunk, at most CHUNK_MAX cases
#: (python benchmarks/bench_study.py: 100-200 cases of Model C at 2,000 points ran fastest).
CHUNK_BYTES = 32 * 2**20
CHUNK_MAX = 1024


def _normalise_case(
    train: GearTrain, name: str, changes: Mapping, slots: dict, meshes: list[str]
) -> dict:
    """Validate a case's changes and return them keyed uniformly; ``slots`` caches
    :func:`parameter_slots` per (component, field), ``meshes`` is ``train.meshes``."""
    if not isinstance(changes, Mapping):
        raise ParameterError(f"study case {name!r}: changes must be a mapping, got {changes!r}")
    out: dict[Any, Any] = {}
    for key, value in changes.items():
        if isinstance(key, tuple) and len(key) == 2:
            # first and lean: a study may hold many thousands of these
            if key not in slots:  # raises for unknown ones
                slots[key] = parameter_slots(train, *key)
            try:
                out[key] = check_field(key[0], key[1], value)
            except ParameterError:  # again, only now spending time on naming the case
                check_field(f"study case {name!r}, {key[0]!r}", key[1], value)
            continue
        where = f"study case {name!r}"
        if key == "zeta":
            out[key] = check_number(where, "zeta", value, strict=False)
        elif key == "bearing_scale":
            out[key] = check_number(where, "bearing_scale", value)
        elif key in ("ste", "friction"):
            values = value if isinstance(value, Mapping) else {m: value for m in meshes}
            for m in values:
                if m not in meshes:
                    raise TopologyError(f"{where}: {key} for unknown mesh {m!r} (meshes: {meshes})")
            out[key] = {m: check_field(f"{where}, mesh {m!r}", key, v) for m, v in values.items()}
        else:
            raise ParameterError(
                f"{where}: unknown change {key!r}; expected one of {SPECIAL} or a "
                "(component, field) pair"
            )
    return out


@dataclass
class StudyResult:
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
    """

    names: list[str]
    frequencies_hz: np.ndarray
    response: Response | None = None
    reduced: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    def case(self, name: str) -> Response:
        """The response of one case."""
        if self.response is None:
            raise ParameterError("this study was run with reduce=...: no responses kept")
        return self.response.case(self.names.index(name))

    def plot(
        self,
        quantity: Callable[[Response], np.ndarray],
        *,
        ylabel: str,
        title: str = "",
        ax=None,
        path=None,
    ):
        """Overlay ``quantity(response)`` (e.g. ``lambda r: r.bearing_force("p1")``) of every
        case on log axes, labelled by case name."""
        from .plotting import plot_spectra

        f = self.response.frequency_hz
        curves = {n: (f, quantity(self.case(n))) for n in self.names}
        return plot_spectra(curves, ylabel=ylabel, title=title, ax=ax, path=path)


def _run_chunk(payload) -> tuple[np.ndarray, np.ndarray | None, np.ndarray | None, list]:
    """Solve one chunk of cases (a module-level function, so process pools and dask can
    ship it)."""
    base, cases, slots, damping, excitation, outputs, f, reduce = payload
    groups = element_groups(base)
    n = len(cases)
    batched = {
        k: ElementGroup(
            g.etype, g.names, g.dofs, {p: np.repeat(v[None], n, 0) for p, v in g.params.items()}
        )
        for k, g in groups.items()
    }
    zeta = np.full(n, float(damping))
    base_attrs = {d["name"]: d for _, _, d in base.iter_meshes()}
    mesh_attrs = [None] * n  # None: the base train's own excitation
    for c, (_, changes) in enumerate(cases):
        attrs = None
        for key, value in changes.items():
            if key == "zeta":
                zeta[c] = value
            elif key == "bearing_scale" and "bearing" in batched:
                for p in ("kx", "ky"):
                    batched["bearing"].params[p][c] *= value
            elif key in ("ste", "friction"):
                attrs = attrs or {m: dict(d) for m, d in base_attrs.items()}
                for m, v in value.items():
                    attrs[m][key] = v
            else:
                component, fieldname = key
                for etype, i, p in slots[key]:
                    batched[etype].params[p][c, i] = math.radians(value) if p == "psi" else value
                if fieldname == "stiffness" and component in base_attrs:
                    attrs = attrs or {m: dict(d) for m, d in base_attrs.items()}
                    attrs[component]["stiffness"] = value  # friction force mu k eps
        mesh_attrs[c] = attrs
    # Cases whose changes alter which DOFs couple (a mesh angle leaving 0 couples x and
    # y) are solved apart: each case then gets the block partition it would get alone,
    # and so the same numbers as when run by itself. Usually every case couples alike
    # and the analysis of the whole chunk is the one used.
    analysis = HarmonicAnalysis(base, damping=0.01, outputs=outputs, groups=batched, case_zeta=zeta)
    nonzero = np.packbits((analysis.system.K != 0).reshape(n, -1), axis=1)
    _, pattern = np.unique(nonzero.view(f"V{nonzero.shape[1]}").ravel(), return_inverse=True)
    pieces = [np.flatnonzero(pattern == k) for k in range(pattern.max() + 1)]
    freq = values = reduced = None
    outs: list = []
    for idx in pieces:
        if len(pieces) > 1:
            sub = {
                k: ElementGroup(g.etype, g.names, g.dofs, {p: v[idx] for p, v in g.params.items()})
                for k, g in batched.items()
            }
            analysis = HarmonicAnalysis(
                base, damping=0.01, outputs=outputs, groups=sub, case_zeta=zeta[idx]
            )
        fr = np.sqrt(analysis.omega2) / (2 * np.pi)
        freq = np.empty((n,) + fr.shape[1:]) if freq is None else freq
        freq[idx] = fr
        if f.size == 0:
            continue
        inputs = analysis.channels.inputs
        u0 = excitation.amplitudes(base, inputs, f[:1])[0]
        u = np.stack(
            [
                u0
                if mesh_attrs[c] is None
                else excitation.amplitudes(base, inputs, f[:1], mesh_attrs[c])[0]
                for c in idx
            ]
        )
        r = analysis.response(f, inputs=u)
        outs = r.outputs
        if reduce is not None:
            part = np.asarray(reduce(r))
            reduced = np.empty((n,) + part.shape[1:]) if reduced is None else reduced
            reduced[idx] = part
        else:
            values = np.empty((n,) + r.values.shape[1:], complex) if values is None else values
            values[idx] = r.values
    return freq, values, reduced, outs


class Study:
    """A base train and named cases of changes, run together.

    Parameters
    ----------
    base : GearTrain
    cases : mapping
        ``{case name: {change: value}}``; see the module docstring for the changes.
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
        cases: Mapping[str, Mapping],
        *,
        damping: float = 0.01,
        excitation: Excitation | None = None,
    ):
        base.validate()
        if not cases:
            raise ParameterError("a study needs at least one case")
        self.base = base
        self.damping = check_number("study", "damping ratio", damping, strict=False)
        self.excitation = Excitation() if excitation is None else excitation
        if not self.excitation.is_constant():
            raise ParameterError("studies take constant excitation amplitudes")
        self.slots: dict = {}
        meshes = base.meshes
        self.cases = [
            (str(n), _normalise_case(base, str(n), c, self.slots, meshes)) for n, c in cases.items()
        ]

    def run(
        self,
        frequencies=None,
        *,
        outputs=None,
        reduce: Callable | None = None,
        chunk: int | None = None,
        executor=None,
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
            chunk; only its results are kept (large studies).
        chunk : int, optional
            Cases per batched solve. By default, as many as keep one chunk's response
            near ``CHUNK_BYTES`` (32 MB), between 1 and ``CHUNK_MAX`` cases: larger
            chunks amortise the batched set-up, smaller ones stay in cache and keep the
            memory of a long sweep bounded.
        executor : concurrent.futures.Executor, optional
            Runs the chunks; default: in this process, one after another.
        progress : bool
            Print a progress bar to stderr.
        """
        f = (
            np.array([])
            if isinstance(frequencies, tuple) and not frequencies
            else frequency_grid(frequencies)
        )
        if chunk is None:
            chunk = self._default_chunk(len(f), outputs)
        if isinstance(chunk, bool) or not isinstance(chunk, int) or chunk < 1:
            raise ParameterError(f"study: chunk must be a positive integer, got {chunk!r}")
        pieces = [self.cases[i : i + chunk] for i in range(0, len(self.cases), chunk)]
        common = (self.damping, self.excitation, outputs, f, reduce)
        payloads = [(self.base, p, self.slots, *common) for p in pieces]
        if executor is None:
            results = []
            for k, p in enumerate(payloads):
                results.append(_run_chunk(p))
                _progress(progress, k + 1, len(payloads), len(self.cases))
        else:
            futures = [executor.submit(_run_chunk, p) for p in payloads]
            results = []
            for k, fut in enumerate(futures):
                results.append(fut.result())
                _progress(progress, k + 1, len(payloads), len(self.cases))
        freq = np.concatenate([r[0] for r in results])
        names = [n for n, _ in self.cases]
        info = {"train": self.base.name, "cases": len(names), "chunks": len(pieces)}
        if f.size == 0:
            return StudyResult(names, freq, info=info)
        if reduce is not None:
            return StudyResult(
                names, freq, reduced=np.concatenate([r[2] for r in results]), info=info
            )
        values = np.concatenate([r[1] for r in results])
        return StudyResult(names, freq, Response(f, results[0][3], values, info), info=info)

    def _default_chunk(self, n_f: int, outputs) -> int:
        """Cases whose batched response (complex, ``n_f`` by the requested outputs) fills
        about ``CHUNK_BYTES``; ``CHUNK_MAX`` for modes only."""
        if n_f == 0:  # modes only: no response to hold
            return CHUNK_MAX
        per_case = 16 * n_f * max(1, len(output_channels(self.base, outputs)))
        return int(min(CHUNK_MAX, max(1, CHUNK_BYTES // per_case)))


def _progress(show: bool, done: int, total: int, cases: int) -> None:
    if not show:
        return
    width = 30
    filled = int(width * done / total)
    sys.stderr.write(
        f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} chunks ({cases} cases)"
    )
    if done == total:
        sys.stderr.write("\n")
    sys.stderr.flush()
