"""Tolerance and sensitivity studies: field distributions, samplers, streaming
statistics and Sobol indices over a :class:`~geartrain.analysis.study.Study`.

* :class:`Dist`: a normal, uniform or truncated normal distribution of one field, in
  the field's units (the train's system; a value with a unit is converted, a spread
  may be a percentage of the mean);
* :class:`Sampler`: Monte Carlo or Latin hypercube samples of several fields, yielded
  as a stream of study cases (never all held as cases);
* :class:`Moments`: count, mean, variance, minimum and maximum that combine exactly in
  any tree (the ``combine=`` of :meth:`Study.run`), so a million cases are summarised
  in the memory of a few chunks;
* :class:`Outputs`: named scalar outputs of a study's chunk (a peak summed bearing force,
  a natural frequency), picklable for process pools and dask workers;
* :func:`sobol`: first-order and total Sobol indices with bootstrap confidence intervals
  of any study output, through :func:`scipy.stats.sobol_indices` (Saltelli 2010 and
  Jansen estimators).

The distribution syntax the command line takes (:func:`parse_dist`)::

    normal(MEAN, SD)                 SD a number or a percentage of MEAN: normal(1e8, 5%)
    normal(MEAN, SD, LOW, HIGH)      truncated to [LOW, HIGH] (either may be -inf / inf)
    uniform(LOW, HIGH)               uniform(8e7, 1.2e8)
    uniform(CENTRE, P%)              CENTRE * (1 -+ P/100): uniform(1e8, 20%)

Numbers may carry a unit the field's dimension accepts (``normal(3 mm, 0.1 mm)``).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from geartrain.analysis.harmonic import output_channels
from geartrain.analysis.response import frequency_grid
from geartrain.analysis.results import Result, table
from geartrain.analysis.study import Study, _scale_keys, process_pool, scaled_fields
from geartrain.components import KINDS
from geartrain.components.base import RULES
from geartrain.errors import ParameterError, ResourceError, TopologyError
from geartrain.model.train import GearTrain
from geartrain.quantities.memory import require
from geartrain.quantities.units import unit_of
from geartrain.quantities.values import convert

# ------------------------------------------------------------------ distributions


@dataclass(frozen=True)
class Dist:
    """A distribution of one field's values.

    The inverse distribution function :meth:`ppf` maps uniform samples on (0, 1) to
    values, so Monte Carlo, Latin hypercube and Sobol sampling share it (and
    :func:`scipy.stats.sobol_indices` takes a ``Dist`` as it is).

    Parameters
    ----------
    kind : {"normal", "uniform"}
    a, b : float
        ``normal``: mean and standard deviation; ``uniform``: the lower and upper ends.
    low, high : float
        Truncation bounds of a normal (default: none).
    """

    kind: str
    a: float
    b: float
    low: float = -math.inf
    high: float = math.inf

    def __post_init__(self):
        where = f"distribution {self.kind}({self.a:g}, {self.b:g})"
        if self.kind not in ("normal", "uniform"):
            raise ParameterError(f"{where}: kind must be 'normal' or 'uniform'")
        for v in (self.a, self.b):
            if not math.isfinite(v):
                raise ParameterError(f"{where}: parameters must be finite")
        if self.kind == "normal" and not self.b > 0:
            raise ParameterError(f"{where}: the standard deviation must be > 0")
        if self.kind == "uniform" and not self.b > self.a:
            raise ParameterError(f"{where}: the upper end must exceed the lower")
        if not self.high > self.low:
            raise ParameterError(f"{where}: truncation bounds must satisfy low < high")

    @property
    def bounds(self) -> tuple[float, float]:
        """The support: ``(low, high)``."""
        if self.kind == "uniform":
            return self.a, self.b
        return self.low, self.high

    def ppf(self, u) -> np.ndarray:
        """Values at the probabilities ``u`` (inverse distribution function).

        Parameters
        ----------
        u : array_like
            Probabilities in (0, 1).

        Returns
        -------
        ndarray
            Same shape as ``u``.
        """
        u = np.asarray(u, dtype=float)
        if self.kind == "uniform":
            return self.a + u * (self.b - self.a)
        from scipy.special import ndtri  # not scipy.stats: seconds to import

        if math.isinf(self.low) and math.isinf(self.high):
            return self.a + self.b * ndtri(u)
        alpha, beta = (self.low - self.a) / self.b, (self.high - self.a) / self.b
        # truncated: the quantile through the log of the tail the interval lies in (a
        # bound far above the mean has Phi = 1 to rounding; its survival function is
        # tiny but exact), mirrored for an interval above the mean, as
        # scipy.stats.truncnorm does
        if alpha < 0:
            z = _lower_ppf(alpha, beta, u)
        else:
            z = -_lower_ppf(-beta, -alpha, 1.0 - u)
        return np.clip(self.a + self.b * z, self.low, self.high)

    def mean(self) -> float:
        """The distribution's mean.

        Returns
        -------
        float
        """
        if self.kind == "uniform":
            return 0.5 * (self.a + self.b)
        if math.isinf(self.low) and math.isinf(self.high):
            return self.a
        alpha, beta = (self.low - self.a) / self.b, (self.high - self.a) / self.b
        # mu + sigma (phi(alpha) - phi(beta)) / (Phi(beta) - Phi(alpha)), in logs of the
        # tail the interval lies in (mirrored above the mean), so that a far tail's mass
        # neither rounds to 0 nor cancels
        if alpha < 0:
            return self.a + self.b * _lower_mean(alpha, beta)
        return self.a - self.b * _lower_mean(-beta, -alpha)

    def __str__(self) -> str:
        if self.kind == "uniform":
            return f"uniform({self.a:g}, {self.b:g})"
        cut = "" if self.bounds == (-math.inf, math.inf) else f", {self.low:g}, {self.high:g}"
        return f"normal({self.a:g}, {self.b:g}{cut})"


def _log_mass(alpha: float, beta: float) -> float:
    """``log(Phi(beta) - Phi(alpha))`` for ``alpha < beta``, exact in the lower tail."""
    from scipy.special import log_ndtr

    la, lb = float(log_ndtr(alpha)), float(log_ndtr(beta))
    return lb + math.log1p(-math.exp(la - lb)) if la > -math.inf else lb


def _lower_ppf(alpha: float, beta: float, u) -> np.ndarray:
    """The standard normal truncated to ``[alpha, beta]`` (``alpha < 0``) at ``u``:
    ``Phi(z) = Phi(alpha) + u (Phi(beta) - Phi(alpha))`` solved in logs."""
    from scipy.special import log_ndtr, ndtri_exp

    la, lm = float(log_ndtr(alpha)), _log_mass(alpha, beta)
    with np.errstate(divide="ignore"):  # u = 0 is log 0 = -inf: z = alpha
        # at most log Phi(beta): rounding above it is past the bound (a log above 0,
        # whose quantile is NaN); u = 1 is the bound itself, which the logs round off
        z = ndtri_exp(np.minimum(np.logaddexp(la, np.log(u) + lm), float(log_ndtr(beta))))
    return np.where(np.asarray(u) >= 1.0, beta, z)


def _lower_mean(alpha: float, beta: float) -> float:
    """The mean of the standard normal truncated to ``[alpha, beta]`` (``alpha < 0``)."""
    lm = _log_mass(alpha, beta)
    log_phi = lambda z: -math.inf if math.isinf(z) else -0.5 * z * z - 0.5 * math.log(2 * math.pi)  # noqa: E731
    return math.exp(log_phi(alpha) - lm) - math.exp(log_phi(beta) - lm)


_DIST = re.compile(r"^\s*(normal|uniform)\s*\((.*)\)\s*$", re.IGNORECASE)


def parse_dist(text: str, *, where: str = "distribution", dim: str = "", units=None) -> Dist:
    """A :class:`Dist` from the syntax of the module docstring (``normal(1e8, 5%)``).

    Parameters
    ----------
    text : str
        The distribution.
    where : str
        Names the field or flag in messages.
    dim : str
        The field's dimension, to convert numbers that carry a unit.
    units : str, optional
        The train's unit system, which the values are in.

    Returns
    -------
    Dist

    Raises
    ------
    ParameterError
        Naming ``where``, for anything that is not that syntax.
    """
    m = _DIST.match(text) if isinstance(text, str) else None
    syntax = "normal(MEAN, SD[, LOW, HIGH]) or uniform(LOW, HIGH) / uniform(CENTRE, P%)"
    if m is None:
        raise ParameterError(f"{where}: {text!r} is not a distribution; expected {syntax}")
    kind = m.group(1).lower()
    args = [s.strip() for s in m.group(2).split(",")]
    if kind == "normal" and len(args) not in (2, 4) or kind == "uniform" and len(args) != 2:
        raise ParameterError(f"{where}: {text!r} has {len(args)} arguments; expected {syntax}")

    def number(s: str, i: int) -> float:
        if s.lower() in ("inf", "+inf", "-inf") and i >= 2:
            return float(s)
        try:
            return float(s)
        except ValueError:
            pass
        try:
            v = convert(where, kind, s, dim, units)
            return float(v)
        except (ParameterError, TypeError, ValueError) as err:
            raise ParameterError(
                f"{where}: {text!r}: argument {s!r} is not a number ({err})"
            ) from None

    first = number(args[0], 0)
    second_text = args[1]
    if second_text.endswith("%"):
        try:
            p = float(second_text[:-1]) / 100.0
        except ValueError:
            raise ParameterError(
                f"{where}: {text!r}: {second_text!r} is not a percentage"
            ) from None
        spread = abs(first) * p
        if kind == "uniform":
            lo_hi = (first - spread, first + spread)
        second = spread
    else:
        second = number(second_text, 1)
        lo_hi = None
    try:
        if kind == "uniform":
            a, b = lo_hi if lo_hi is not None else (first, second)
            return Dist("uniform", a, b)
        if len(args) == 4:
            return Dist("normal", first, second, number(args[2], 2), number(args[3], 3))
        return Dist("normal", first, second)
    except ParameterError as err:
        raise ParameterError(f"{where}: {text!r}: {err}") from None


def field_key(train: GearTrain, text: str):
    """A study's change key from its command-line spelling: ``"p1.bearing.kx"`` is
    ``("p1", "bearing.kx")`` (component, then field), ``"p1-g1.stiffness"`` a mesh's;
    a word with no dot (``"bearing_scale"``, ``"ste"``, ``"zeta"``) stays as it is.

    A component's name may itself hold dots (a beam's elements ``s.e1``) or ``=`` (a
    shaft ``driver=p1``): the component is the one known name the text starts with
    (then a dot) whose kind has the rest as a field; two such readings are refused.

    Parameters
    ----------
    train : GearTrain
    text : str

    Returns
    -------
    str or tuple of (str, str)

    Raises
    ------
    TopologyError
        Naming the component and its fields, or both readings of an ambiguous text.
    """
    if "." not in text:
        return text
    names = set(train.bodies) | {e.name for e in train.elements()}
    found, first_error = [], None
    for i, c in enumerate(text):
        if c != "." or text[:i] not in names:
            continue
        try:
            train.resolve(text[:i], text[i + 1 :])
            found.append((text[:i], text[i + 1 :]))
        except TopologyError as err:
            first_error = first_error or err
    if len(found) > 1:
        readings = " or ".join(f"component {c!r} field {f!r}" for c, f in found)
        raise TopologyError(f"{text!r} is ambiguous: {readings}; rename a component")
    if found:
        return found[0]
    if first_error is not None:
        raise first_error
    component, _, rest = text.partition(".")
    train.resolve(component, rest)  # raises naming the component and its fields
    return (component, rest)


def _dim_of(train: GearTrain, key) -> str:
    """The dimension of a change key's values ('' for a scale, a ratio, unknown)."""
    if isinstance(key, tuple):
        role, name, fname = train.resolve(*key)
        d = train.attrs_of(role, name)
        return KINDS[d["kind"]].field(fname).dim
    for e in train.elements():
        k = KINDS[e.kind]
        if key in k.field_names:
            return k.field(key).dim
    return ""


# ------------------------------------------------------------------ samplers


class Sampler:
    """Samples of several fields, as a stream of study cases.

    Parameters
    ----------
    train : GearTrain
        The base train (for the fields' units and names).
    fields : mapping
        ``{change key: Dist or str}``: a key as :class:`Study` takes it
        (``("p1", "bearing.kx")``, ``"bearing_scale"``) or its spelling
        ``"p1.bearing.kx"``; a str is parsed with :func:`parse_dist` in the field's
        units.
    n : int
        Samples.
    method : {"lhs", "mc"}
        Latin hypercube (each field's range cut into ``n`` equally likely strata, each
        sampled once) or plain Monte Carlo.
    seed : int
        Of the random generator: the same seed, the same samples.

    Examples
    --------
    >>> import geartrain as gt
    >>> from geartrain.analysis.sampling import Sampler
    >>> t = gt.models.model_c()
    >>> s = Sampler(t, {"p1.bearing.kx": "normal(82e4, 5%)"}, 100, seed=1)
    >>> r = gt.Study(t, s.cases()).run(())
    >>> r.frequencies_hz.shape[0]
    100
    """

    #: Samples drawn at a time by a Monte Carlo stream.
    BLOCK = 8192

    def __init__(
        self,
        train: GearTrain,
        fields: Mapping,
        n: int,
        *,
        method: str = "lhs",
        seed: int = 0,
    ):
        if not isinstance(fields, Mapping) or not fields:
            raise ParameterError("sampler: fields must be a non-empty {field: distribution}")
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ParameterError(f"sampler: n must be a positive integer, got {n!r}")
        if method not in ("lhs", "mc"):
            raise ParameterError(f"sampler: method must be 'lhs' or 'mc', got {method!r}")
        _check_seed(seed, "sampler")
        if method == "lhs":
            # scipy draws the hypercube whole: its uniforms, its permutations (int64),
            # their difference and the result, n x fields each
            require(
                32.0 * n * len(fields),
                f"a Latin hypercube of {n} samples of {len(fields)} field(s)",
                "Monte Carlo (method 'mc', --method mc) streams its samples; or ask fewer",
            )
        self.keys, self.dists = [], []
        for key, dist in fields.items():
            if isinstance(key, str) and "." in key:
                key = field_key(train, key)
            if key in self.keys:  # "p1.bearing.kx" and ("p1", "bearing.kx"): one field
                raise ParameterError(f"sampler: {_label(key)} is given twice; give one")
            if isinstance(dist, str):
                dist = parse_dist(
                    dist, where=f"{_label(key)}", dim=_dim_of(train, key), units=train.units
                )
            if not isinstance(dist, Dist):
                raise ParameterError(f"sampler: {_label(key)}: expected a Dist, got {dist!r}")
            self.keys.append(key)
            self.dists.append(dist)
        self.n, self.method, self.seed = int(n), method, seed

    @property
    def names(self) -> list[str]:
        """The fields' labels (``"p1.bearing.kx"``)."""
        return [_label(k) for k in self.keys]

    def unit_samples(self) -> Iterator[np.ndarray]:
        """Blocks of samples on the unit cube.

        Returns
        -------
        iterator of ndarray, shape (block, fields)
        """
        d = len(self.keys)
        if self.method == "lhs":
            from scipy.stats import qmc

            # the strata span all n samples: one draw (8 bytes per sample and field)
            yield qmc.LatinHypercube(d, seed=self.seed).random(self.n)
            return
        rng = np.random.default_rng(self.seed)
        for start in range(0, self.n, self.BLOCK):
            yield rng.random((min(self.BLOCK, self.n - start), d))

    def samples(self) -> Iterator[np.ndarray]:
        """Blocks of field values in the fields' units.

        Returns
        -------
        iterator of ndarray, shape (block, fields)
        """
        for whole in self.unit_samples():
            for start in range(0, len(whole), self.BLOCK):  # a hypercube's, in blocks
                u = whole[start : start + self.BLOCK]
                yield np.column_stack([dist.ppf(u[:, j]) for j, dist in enumerate(self.dists)])

    def cases(self) -> Iterator[tuple[str, dict]]:
        """The samples as study cases, one at a time.

        Returns
        -------
        iterator of (str, dict)
            ``("s0", {key: value, ...})``, ``("s1", ...)`` ...
        """
        i = 0
        keys = self.keys
        for block in self.samples():
            for row in block.tolist():
                yield f"s{i}", dict(zip(keys, row))
                i += 1


def _check_seed(seed, where: str = "", flag: str = "seed") -> None:
    """A generator's seed: a non-negative integer (numpy's rule), refused by name
    (``where: flag``, or the flag alone)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        prefix = f"{where}: " if where else ""
        raise ParameterError(f"{prefix}{flag} must be a non-negative integer, got {seed!r}")


def _label(key) -> str:
    return ".".join(key) if isinstance(key, tuple) else str(key)


def cases_of(keys: list, x: np.ndarray, prefix: str = "s") -> Iterator[tuple[str, dict]]:
    """Study cases from a matrix of values.

    Parameters
    ----------
    keys : list
        Change keys, one per column.
    x : ndarray, shape (n, len(keys))
    prefix : str
        Case names are ``prefix`` and the row number.

    Returns
    -------
    iterator of (str, dict)
    """
    for i, row in enumerate(np.asarray(x, dtype=float).tolist()):
        yield f"{prefix}{i}", dict(zip(keys, row))


# ------------------------------------------------------------------ streaming statistics


@dataclass
class Moments:
    """Count, mean, sum of squared deviations, minimum and maximum of values along the
    case axis, combined pairwise with Chan, Golub and LeVeque's update (exact in exact
    arithmetic, and stable), so chunks summarised anywhere combine into the whole.

    Attributes
    ----------
    n : int
    mean, m2, min, max : ndarray
        One entry per output.
    """

    n: int
    mean: np.ndarray
    m2: np.ndarray
    min: np.ndarray
    max: np.ndarray

    @classmethod
    def of(cls, values) -> Moments:
        """The moments of ``values`` (cases along the first axis).

        Parameters
        ----------
        values : array_like, shape (n, ...)

        Returns
        -------
        Moments
        """
        x = np.asarray(values, dtype=float)
        mean = x.mean(axis=0)
        return cls(len(x), mean, ((x - mean) ** 2).sum(axis=0), x.min(axis=0), x.max(axis=0))

    @staticmethod
    def combine(a: Moments, b: Moments) -> Moments:
        """The moments of two sets together.

        Parameters
        ----------
        a, b : Moments

        Returns
        -------
        Moments
        """
        n = a.n + b.n
        delta = b.mean - a.mean
        mean = a.mean + delta * (b.n / n)
        m2 = a.m2 + b.m2 + delta**2 * (a.n * b.n / n)
        return Moments(n, mean, m2, np.minimum(a.min, b.min), np.maximum(a.max, b.max))

    @property
    def std(self) -> np.ndarray:
        """The sample standard deviation (``n - 1`` in the denominator)."""
        return np.sqrt(self.m2 / max(self.n - 1, 1))


#: Named outputs a study's chunk gives per case: name -> (label, unit kind).
OUTPUT_NAMES = {
    "peak_force": "peak summed bearing force over the grid",
    "peak_force_hz": "frequency of that peak, Hz",
    "mode1_hz": "lowest flexible natural frequency, Hz (mode2_hz ... the next)",
}


@dataclass(frozen=True)
class Outputs:
    """Scalar outputs of every case of a study's chunk (a ``reduce=`` for
    :meth:`Study.run`): ``"peak_force"``, ``"peak_force_hz"``, ``"modeK_hz"`` (the K-th
    flexible natural frequency). With ``moments=True`` it returns the chunk's
    :class:`Moments` (for ``combine=Moments.combine``).

    Parameters
    ----------
    names : tuple of str
    moments : bool
    """

    names: tuple[str, ...]
    moments: bool = False

    def __post_init__(self):
        for n in self.names:
            if n not in ("peak_force", "peak_force_hz") and not re.fullmatch(r"mode[1-9]\d*_hz", n):
                raise ParameterError(
                    f"output {n!r}: expected one of peak_force, peak_force_hz, modeK_hz "
                    "(K = 1, 2, ...: the K-th flexible natural frequency)"
                )

    @property
    def needs_response(self) -> bool:
        return any(n.startswith("peak") for n in self.names)

    def of_frequencies(self, fr: np.ndarray) -> np.ndarray:
        """The ``modeK_hz`` outputs from natural frequencies ``(cases, modes)``; the
        rigid-body modes (0 Hz) are skipped."""
        cols = []
        for n in self.names:
            if not n.startswith("mode"):
                continue
            k = int(n[4:-3])
            flexible = np.sort(np.where(fr > 0, fr, np.inf), axis=-1)
            if k > fr.shape[-1] or not np.isfinite(flexible[:, k - 1]).all():
                raise TopologyError(f"output {n!r}: the train has fewer flexible modes")
            cols.append(flexible[:, k - 1])
        return np.column_stack(cols) if cols else np.empty((len(fr), 0))

    def __call__(self, r) -> np.ndarray | Moments:
        fr = np.asarray(r.info["natural_frequencies_hz"])
        total = None
        cols = []
        modes = iter(self.of_frequencies(fr).T)
        for n in self.names:
            if n.startswith("peak"):
                if total is None:
                    total = r.bearing_force_sum()
                    j = np.argmax(total, axis=-1)
                cols.append(
                    np.take_along_axis(total, j[:, None], -1)[:, 0]
                    if n == "peak_force"
                    else r.frequency_hz[j]
                )
            else:
                cols.append(next(modes))
        out = np.column_stack(cols)
        return Moments.of(out) if self.moments else out


def run_outputs(study, outputs: Outputs, frequencies=None, **run) -> np.ndarray:
    """Every case's ``outputs`` as an array ``(cases, outputs)``: modes only when no
    output needs a response.

    Parameters
    ----------
    study : Study
    outputs : Outputs
    frequencies : optional
        The grid of the peak outputs (:func:`geartrain.frequency_grid`).
    **run
        Passed to :meth:`Study.run` (``executor``, ``chunk``).

    Returns
    -------
    ndarray
    """
    if outputs.needs_response:
        return study.run(frequencies, reduce=outputs, outputs=["bearing_force"], **run).reduced
    r = study.run((), **run)
    return outputs.of_frequencies(r.frequencies_hz)


# ------------------------------------------------------------------ Sobol indices


@dataclass(repr=False)
class Sensitivity(Result):
    """Sobol indices of study outputs with respect to fields.

    Attributes
    ----------
    fields : list of str
    outputs : list of str
    first_order, total_order : ndarray, shape (n_outputs, n_fields)
    first_order_ci, total_order_ci : ndarray, shape (2, n_outputs, n_fields)
        The bootstrap confidence interval (low, high) at ``confidence``.
    confidence : float
    n : int
        Base samples (the function ran ``n * (fields + 2)`` times).
    units : str
    info : dict
        The run's details (the train's name), for the report and the JSON.
    """

    fields: list[str]
    outputs: list[str]
    first_order: np.ndarray
    total_order: np.ndarray
    first_order_ci: np.ndarray
    total_order_ci: np.ndarray
    confidence: float = 0.95
    n: int = 0
    units: str = ""
    info: dict = field(default_factory=dict)

    drawer: ClassVar[str] = "sensitivity"
    arrays: ClassVar[tuple[str, ...]] = ("first_order", "total_order")

    def _title(self) -> str:
        return (
            f"Sobol indices of {len(self.outputs)} output(s) over {len(self.fields)} "
            f"field(s), {self.n} base samples, {self.confidence:.0%} intervals"
        )

    def ranking(self, output: int | str = 0) -> list[str]:
        """The fields by total index, largest first.

        Parameters
        ----------
        output : int or str
            Which output.

        Returns
        -------
        list of str
        """
        i = self.outputs.index(output) if isinstance(output, str) else int(output)
        return [self.fields[j] for j in np.argsort(-self.total_order[i], kind="stable")]

    def summary(self) -> str:
        """A table per output: each field's first-order and total index with intervals.

        Returns
        -------
        str
        """
        lines = [self._title()]
        for i, out in enumerate(self.outputs):
            rows = []
            for j in np.argsort(-self.total_order[i], kind="stable"):
                rows.append(
                    [
                        self.fields[j],
                        f"{self.first_order[i, j]:.3f}",
                        f"[{self.first_order_ci[0, i, j]:.3f}, {self.first_order_ci[1, i, j]:.3f}]",
                        f"{self.total_order[i, j]:.3f}",
                        f"[{self.total_order_ci[0, i, j]:.3f}, {self.total_order_ci[1, i, j]:.3f}]",
                    ]
                )
            lines.append(f"{out}:")
            lines.append(table(["field", "first", "interval", "total", "interval"], rows))
        return "\n".join(lines)

    def to_dict(self) -> dict:
        """Plain data (JSON-ready).

        Returns
        -------
        dict
            ``fields``, ``outputs``, ``first_order``, ``total_order`` (outputs x fields),
            their ``*_ci`` (low, high), ``confidence``, ``n`` and ``units``.
        """
        return {
            "fields": list(self.fields),
            "outputs": list(self.outputs),
            "first_order": self.first_order.tolist(),
            "total_order": self.total_order.tolist(),
            "first_order_ci": self.first_order_ci.tolist(),
            "total_order_ci": self.total_order_ci.tolist(),
            "confidence": self.confidence,
            "n": self.n,
            "units": {"system": self.units, "indices": "1"},
        }


def sobol_indices(
    func: Callable[[np.ndarray], np.ndarray],
    dists: list[Dist],
    n: int,
    *,
    seed: int = 0,
    confidence: float = 0.95,
    resamples: int = 200,
    fields: list[str] | None = None,
    outputs: list[str] | None = None,
    units: str = "",
) -> Sensitivity:
    """First-order and total Sobol indices of ``func`` over independent ``dists``:
    Saltelli's sampling on a scrambled Sobol' sequence, the Saltelli (2010) and Jansen
    estimators (those of :func:`scipy.stats.sobol_indices`, whose bootstrap holds
    every resample at once: gigabytes at 10^5 samples) and a bootstrap over the base
    samples for the intervals.

    Parameters
    ----------
    func : callable
        ``func(x)`` with ``x`` of shape ``(fields, N)`` returns ``(outputs, N)``.
    dists : list of Dist
    n : int
        Base samples, a power of 2 (``n * (fields + 2)`` evaluations).
    seed : int
    confidence : float
        Of the bootstrap intervals.
    resamples : int
        Bootstrap resamples.
    fields, outputs : list of str, optional
        Labels.
    units : str

    Returns
    -------
    Sensitivity
    """
    from scipy.stats import qmc

    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2 or n & (n - 1):
        raise ParameterError(f"sobol: n must be a power of 2 (Sobol' sequences), got {n!r}")
    _check_bootstrap(confidence, resamples)
    _check_seed(seed, "sobol")
    d = len(dists)
    # Saltelli's scheme: two independent matrices A and B from one scrambled Sobol'
    # sequence in 2d dimensions, and for each field i the matrix A with column i of B
    u = qmc.Sobol(2 * d, scramble=True, seed=seed).random(n)
    x = np.stack([dist.ppf(u[:, j]) for j, dist in enumerate(dists + dists)])
    A, B = x[:d], x[d:]
    AB = np.repeat(A[None], d, axis=0)
    for i in range(d):
        AB[i, i] = B[i]
    y = np.atleast_2d(np.asarray(func(np.hstack([A, B, *AB])), dtype=float))
    f_A, f_B = y[:, :n], y[:, n : 2 * n]
    f_AB = y[:, 2 * n :].reshape(y.shape[0], d, n).transpose(1, 0, 2)  # (d, outputs, n)
    first, total = _saltelli_jansen(f_A, f_B, f_AB)
    # bootstrap over the base samples (rows resampled together, as the estimators pair
    # f_A, f_B and f_AB row by row)
    rng = np.random.default_rng(seed)
    boots = [
        _saltelli_jansen(f_A[:, k], f_B[:, k], f_AB[:, :, k])
        for k in (rng.integers(0, n, n) for _ in range(resamples))
    ]
    tail = (1 - confidence) / 2
    ci = lambda i: np.quantile(np.stack([b[i] for b in boots]), [tail, 1 - tail], axis=0)  # noqa: E731
    first_ci, total_ci = ci(0), ci(1)
    return Sensitivity(
        fields or [f"x{j + 1}" for j in range(len(dists))],
        outputs or [f"y{i + 1}" for i in range(first.shape[0])],
        first,
        total,
        first_ci,
        total_ci,
        confidence,
        n,
        units,
    )


def _saltelli_jansen(f_A, f_B, f_AB) -> tuple[np.ndarray, np.ndarray]:
    """First-order (Saltelli 2010) and total (Jansen 1999) estimators, as
    :func:`scipy.stats.sobol_indices` computes them: ``(outputs, fields)`` each."""
    # centred on the mean of f_A and f_B first (Sobol' and Levitan 1999; scipy does
    # too): the first-order estimator mean(f_B (f_AB - f_A)) carries mean(f) times the
    # sampling noise of mean(f_AB - f_A), which swamps the index for an output whose
    # mean is large beside its spread (a natural frequency, a force)
    mean = np.mean(np.concatenate([f_A, f_B], axis=-1), axis=-1, keepdims=True)
    f_A, f_B, f_AB = f_A - mean, f_B - mean, f_AB - mean
    var = np.var(np.concatenate([f_A, f_B], axis=-1), axis=-1)  # (outputs,)
    with np.errstate(divide="ignore", invalid="ignore"):
        first = np.mean(f_B * (f_AB - f_A), axis=-1) / var  # (d, outputs)
        total = 0.5 * np.mean((f_A - f_AB) ** 2, axis=-1) / var
    # a constant output has no variance to apportion: its indices are 0, as scipy's
    first[~np.isfinite(first)] = 0.0
    total[~np.isfinite(total)] = 0.0
    return first.T, total.T


def _check_bootstrap(confidence, resamples) -> None:
    """The bootstrap's settings, refused by name before any sampling."""
    if (
        isinstance(confidence, bool)
        or not isinstance(confidence, (int, float, np.integer, np.floating))
        or not 0 < confidence < 1
    ):
        raise ParameterError(
            f"sobol: confidence must be a number in (0, 1) (0.95 for 95 % intervals), "
            f"got {confidence!r}"
        )
    if isinstance(resamples, bool) or not isinstance(resamples, (int, np.integer)) or resamples < 1:
        raise ParameterError(
            f"sobol: resamples must be a positive integer (bootstrap resamples), got {resamples!r}"
        )


def check_outputs(train: GearTrain, names, where: str = "outputs") -> Outputs:
    """Study outputs checked against the base train before any sampling: names known,
    a ``modeK_hz`` within its flexible modes (cases change values, not the DOFs), a
    ``peak_force`` only where some body sits on a bearing (else a table of zeros).

    Parameters
    ----------
    train : GearTrain
    names : sequence of str
        :class:`Outputs` names.
    where : str
        How the caller names them, for the errors (``"--outputs a,b"``).

    Returns
    -------
    Outputs

    Raises
    ------
    ParameterError, TopologyError
        Naming ``where``.
    """
    if isinstance(names, str) or not len(names):
        raise ParameterError(
            f"{where}: give a list of outputs (peak_force, peak_force_hz, modeK_hz), got "
            f"{names!r}"
        )
    try:
        out = Outputs(tuple(names))
        if any(n.startswith("peak_force") for n in out.names) and not output_channels(
            train, ["bearing_force"]
        ):
            raise TopologyError(
                f"train {train.name!r} has no bearing forces (no body on a bearing), so no "
                "peak_force: ask for modeK_hz"
            )
        if any(n.startswith("mode") for n in out.names):
            fr = np.asarray(train.modes().frequencies_hz, dtype=float)[None]
            out.of_frequencies(fr)
    except (ParameterError, TopologyError) as err:
        raise type(err)(f"{where}: {err}") from None
    return out


def sobol(
    train: GearTrain,
    fields: Mapping,
    outputs=("mode1_hz",),
    *,
    n: int = 1024,
    frequencies=None,
    seed: int = 0,
    confidence: float = 0.95,
    resamples: int = 200,
    **run,
) -> Sensitivity:
    """Sobol indices of study outputs with respect to field distributions.

    Parameters
    ----------
    train : GearTrain
    fields : mapping
        As for :class:`Sampler`.
    outputs : sequence of str
        :class:`Outputs` names.
    n : int
        Base samples, a power of 2: the study runs ``n * (fields + 2)`` cases.
    frequencies : optional
        The grid for peak outputs.
    seed, confidence, resamples
        As for :func:`sobol_indices`.
    **run
        Passed to :meth:`Study.run` (``executor``, ``chunk``).

    Returns
    -------
    Sensitivity
    """
    _check_bootstrap(confidence, resamples)
    sampler = Sampler(train, fields, 1, seed=seed)
    out = check_outputs(train, outputs, "sobol: outputs")

    def func(x):
        study = Study(train, cases_of(sampler.keys, x.T))
        return run_outputs(study, out, frequencies, **run).T

    return sobol_indices(
        func,
        sampler.dists,
        n,
        seed=seed,
        confidence=confidence,
        resamples=resamples,
        fields=sampler.names,
        outputs=list(out.names),
        units=train.units,
    )


def moments_table(names: list[str], m: Moments) -> list[list[str]]:
    """Rows ``output, n, mean, std, min, max`` for a table.

    Parameters
    ----------
    names : list of str
    m : Moments

    Returns
    -------
    list of list of str
    """
    return [
        [n, str(m.n), f"{m.mean[i]:.6g}", f"{m.std[i]:.4g}", f"{m.min[i]:.6g}", f"{m.max[i]:.6g}"]
        for i, n in enumerate(names)
    ]


__all__ = [
    "Dist",
    "Moments",
    "Outputs",
    "Sampler",
    "Sensitivity",
    "cases_of",
    "field_key",
    "parse_dist",
    "run_outputs",
    "sobol",
    "sobol_indices",
]


# ------------------------------------------------------------------ tolerance studies


@dataclass(repr=False)
class Tolerance(Result):
    """The spread of study outputs over sampled fields (a production batch).

    Attributes
    ----------
    fields : dict of str to str
        Each varied field and its distribution.
    outputs : list of str
    moments : Moments
        Of every output over the samples.
    method : str
        ``"lhs"`` or ``"mc"``.
    units : str
        The train's unit system (peak forces in its force unit; frequencies in Hz).
    info : dict
    """

    fields: dict
    outputs: list[str]
    moments: Moments
    method: str = "lhs"
    units: str = ""
    info: dict = field(default_factory=dict)

    drawer: ClassVar[str] = "tolerance"
    arrays: ClassVar[tuple[str, ...]] = ()

    def _title(self) -> str:
        return (
            f"{self.info.get('train', '')!r}: {self.moments.n} samples ({self.method}) of "
            f"{len(self.fields)} field(s); units {self.units or '?'}"
        )

    def unit(self, output: str) -> str:
        """The unit of an output's values.

        Parameters
        ----------
        output : str

        Returns
        -------
        str
        """
        if output.endswith("_hz"):
            return "Hz"
        return unit_of("force", self.units or "SI")

    def summary(self) -> str:
        """A table of each output's statistics over the samples.

        Returns
        -------
        str
        """
        head = [self._title()] + [f"  {k} ~ {v}" for k, v in self.fields.items()]
        rows = moments_table(self.outputs, self.moments)
        for r, o in zip(rows, self.outputs):
            r.append(self.unit(o))
        heads = ["output", "n", "mean", "std", "min", "max", "unit"]
        return "\n".join(head) + "\n" + table(heads, rows, left=(0, 6))

    def to_dict(self) -> dict:
        """Plain data (JSON-ready).

        Returns
        -------
        dict
            ``train``, ``fields`` (name: distribution), ``method``, ``samples`` and per
            output ``statistics`` (``n``, ``mean``, ``std``, ``min``, ``max``), and
            ``units`` naming each output's.
        """
        m = self.moments
        stats = {
            o: {
                "n": m.n,
                "mean": float(m.mean[i]),
                "std": float(m.std[i]),
                "min": float(m.min[i]),
                "max": float(m.max[i]),
            }
            for i, o in enumerate(self.outputs)
        }
        return {
            "train": self.info.get("train", ""),
            "fields": dict(self.fields),
            "method": self.method,
            "samples": m.n,
            "statistics": stats,
            "units": {"system": self.units} | {o: self.unit(o) for o in self.outputs},
        }


def tolerance(
    train: GearTrain,
    fields: Mapping,
    samples: int,
    outputs=("peak_force", "mode1_hz"),
    *,
    frequencies=(10, 20000, 2000),
    method: str = "lhs",
    seed: int = 0,
    executor=None,
    chunk: int | None = None,
    progress: bool = False,
) -> Tolerance:
    """Statistics of study outputs over ``samples`` draws of field distributions,
    streamed (never held as cases) and folded as a tree (:class:`Moments`).

    Parameters
    ----------
    train : GearTrain
    fields : mapping
        ``{field: Dist or str}`` as for :class:`Sampler`.
    samples : int
    outputs : sequence of str
        :class:`Outputs` names.
    frequencies : optional
        The grid of peak outputs.
    method : {"lhs", "mc"}
    seed : int
    executor : concurrent.futures.Executor or dask client, optional
    chunk : int, optional
    progress : bool

    Returns
    -------
    Tolerance
    """
    check_outputs(train, outputs, "tolerance: outputs")
    sampler = Sampler(train, fields, samples, method=method, seed=seed)
    out = Outputs(tuple(outputs), moments=True)
    study = Study(train, sampler.cases())
    run = dict(executor=executor, chunk=chunk, progress=progress)
    if out.needs_response:
        r = study.run(
            frequencies, outputs=["bearing_force"], reduce=out, combine=Moments.combine, **run
        )
        m = r.reduced
    else:  # modes only: the frequencies of each chunk, folded here
        r = study.run((), **run)
        m = Moments.of(Outputs(tuple(outputs)).of_frequencies(r.frequencies_hz))
    labels = dict(zip(sampler.names, (str(d) for d in sampler.dists)))
    return Tolerance(
        labels,
        list(out.names),
        m,
        method,
        train.units,
        {"train": train.name, "chunks": r.info["chunks"]},
    )


def study_command(train: GearTrain, args) -> Tolerance:
    """The ``geartrain study`` command's work: its flags checked (each error names its
    flag) before any numerics, then :func:`tolerance` on this process, a process pool
    (``--workers``) or a dask scheduler (``--scheduler``).

    Parameters
    ----------
    train : GearTrain
    args : argparse.Namespace
        ``vary``, ``samples``, ``outputs``, ``method``, ``seed``, ``fmin``, ``fmax``,
        ``points``, ``workers``, ``scheduler``.

    Returns
    -------
    Tolerance
    """
    if not args.vary:
        raise ParameterError("--vary: give at least one FIELD=DIST")
    fields: dict = {}
    given: dict = {}
    for item in args.vary:
        if not isinstance(item, str):
            raise ParameterError(f"--vary {item!r}: expected FIELD=DIST")
        # the split is at the '=' before the distribution: a component's name may hold
        # '=' (Model C's shafts 'driver=p1'), a distribution never does
        m = _VARY_SPLIT.search(item)
        name, eq, dist = (
            (item[: m.start()], "=", item[m.start() + 1 :]) if m else item.rpartition("=")
        )
        if not eq or not name.strip():
            raise ParameterError(
                f"--vary {item!r}: expected FIELD=DIST, e.g. p1.bearing.kx=normal(82e4, 5%)"
            )
        name = name.strip()
        try:
            key = field_key(train, name)
            if not isinstance(key, tuple) and key != "zeta" and not _known_word(train, key):
                raise ParameterError(
                    f"unknown field {key!r}: COMPONENT.FIELD (p1.bearing.kx), a field of "
                    "every element (ste, friction) or a scale (bearing_scale)"
                )
            if key in given:
                raise ParameterError(
                    f"--vary {name}: given twice ({given[key]!r} and {item!r}); give one"
                )
            given[key] = item
            fields[key] = parse_dist(
                dist, where=f"--vary {name}", dim=_dim_of(train, key), units=train.units
            )
            if key in _scale_keys() and not scaled_fields(train, _scale_keys()[key]):
                raise ParameterError(
                    f"{key} scales {sorted({k for k, _ in _scale_keys()[key]})} elements; "
                    "the train has none that is compliant"
                )
        except (ParameterError, TopologyError) as err:
            msg = str(err)
            raise type(err)(msg if msg.startswith("--vary") else f"--vary {name}: {msg}") from None
    for key, dist in fields.items():
        _check_support(train, key, dist, f"--vary {given[key]}")
    if args.samples is None or args.samples < 1:
        raise ParameterError(f"--samples must be a positive integer, got {args.samples!r}")
    _check_seed(args.seed, flag="--seed")
    names = tuple(o.strip() for o in str(args.outputs).split(","))
    if not any(names):
        raise ParameterError(
            f"--outputs: give at least one of peak_force, peak_force_hz, modeK_hz, "
            f"comma-separated, got {args.outputs!r}"
        )
    if "" in names:
        raise ParameterError(f"--outputs {args.outputs!r}: an empty name between commas")
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise ParameterError(f"--outputs: {', '.join(twice)} given twice; give each once")
    check_outputs(train, names, "--outputs")
    try:
        Sampler(train, fields, args.samples, method=args.method, seed=args.seed)
    except ResourceError as err:
        raise ResourceError(f"--samples {args.samples} --method {args.method}: {err}") from None
    if args.workers is not None and args.workers < 1:
        raise ParameterError(f"--workers must be a positive integer, got {args.workers!r}")
    if args.workers is not None and args.scheduler:
        raise ParameterError("--workers and --scheduler: give one (a scheduler has its workers)")
    grid = (args.fmin, args.fmax, args.points)
    try:
        frequency_grid(grid)
    except ParameterError as err:
        raise ParameterError(f"--fmin/--fmax/--points: {err}") from None
    run = dict(frequencies=grid, method=args.method, seed=args.seed)
    if args.scheduler:
        try:
            from distributed import Client
        except ImportError:
            raise ParameterError(
                "--scheduler needs dask.distributed: pip install 'geartrain[parallel]'"
            ) from None
        try:
            client = Client(args.scheduler, timeout=10)
        except (OSError, TimeoutError) as err:
            raise ParameterError(f"--scheduler {args.scheduler}: cannot connect ({err})") from None
        with client:
            return tolerance(train, fields, args.samples, names, executor=client, **run)
    if args.workers and args.workers > 1:
        with process_pool(args.workers) as pool:
            return tolerance(train, fields, args.samples, names, executor=pool, **run)
    return tolerance(train, fields, args.samples, names, **run)


def _check_support(train: GearTrain, key, dist: Dist, where: str) -> None:
    """A distribution's draws must be values its field takes: refused before sampling.

    A finite end of the support (a uniform's, a truncation bound) is checked exactly; an
    untruncated normal's tail 6 sd out (a draw beyond it: about 1e-9 per sample)."""
    bound = _lower_bound(train, key)
    if bound is None:
        return
    minimum, strict = bound
    low = dist.bounds[0]
    if math.isinf(low):
        low, how = dist.a - 6.0 * dist.b, "6 sd below its mean"
        remedy = f"; truncate it: normal({dist.a:g}, {dist.b:g}, LOW, HIGH)"
    else:
        how, remedy = "its lower end", ""
    if low < minimum or strict and low == minimum:
        rel = ">" if strict else ">="
        raise ParameterError(
            f"{where}: the field must be {rel} {minimum:g}, but {dist} reaches {low:g} "
            f"({how}){remedy}"
        )


def _lower_bound(train: GearTrain, key) -> tuple[float, bool] | None:
    """``(minimum, strict)`` of a change key's values, or None if it declares none."""
    if key == "zeta":
        return 0.0, False
    if key in _scale_keys():
        return 0.0, True
    if isinstance(key, tuple):
        role, name, fname = train.resolve(*key)
        f = KINDS[train.attrs_of(role, name)["kind"]].field(fname)
    else:
        kinds = [KINDS[e.kind] for e in train.elements() if key in KINDS[e.kind].field_names]
        if not kinds:
            return None
        f = kinds[0].field(key)
    minimum, strict = RULES[f.rule]
    return None if minimum is None else (float(minimum), bool(strict))


#: The '=' that starts a --vary item's distribution.
_VARY_SPLIT = re.compile(r"=\s*(?:normal|uniform)\s*\(", re.IGNORECASE)


def _known_word(train: GearTrain, key: str) -> bool:
    """A change word a study takes: a scale tag or a field of some element."""
    if key in _scale_keys():
        return True
    return any(key in KINDS[e.kind].field_names for e in train.elements())
