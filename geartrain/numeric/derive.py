"""Derive a kind's matrices from its energies, and make them numeric once.

For a kind with coordinates ``q``, velocities ``v``, inputs ``u`` and input rates
``du`` (quadratic and linear forms, which the derivation checks), and deflections
``delta(q, u)`` through which the energies are written (``V`` and ``R`` must be; ``T``
and ``W`` may be):

* rates ``delta_dot`` come from sympy's own differentiation in time;
* every energy has its deflections and their rates substituted before anything is
  differentiated (:func:`on_coordinates`), and may then depend only on what it is a
  function of (``T`` on velocities, ``W`` linearly on coordinates ...): no deflection
  symbol survives into a derivative, so none can drop out of a matrix unseen;
* mass ``M = d2T/dv2``, stiffness ``K = d2V/dq2``, damping ``C = d2R/dv2``;
* the generalised force at rest gives load matrices: ``B_V = d(-dV/dq)/du``,
  ``B_W = d(dW/dq)/du`` and ``B_R = d(-dR/dv)/d(du)`` (a rate input);
* a reported force of deflection ``delta`` is ``dV/d delta + dR/d delta_dot``: its
  elastic part gives the rows ``Cq`` (on q) and ``D`` (on u), its damping part ``Cv``
  and ``D_rate``; a reported deflection is ``delta`` itself;
* Rayleigh's stiffness-proportional damping needs nothing more: its dissipation is
  ``beta V`` written in rates, so its damping matrix is ``beta K``, its rate load
  ``beta B_V`` and its share of a force ``beta`` times the elastic rows, rated;
* strains: ``V = 1/2 delta^T H delta`` (at zero input) with ``Cd = d delta/dq``, so an
  element's strain energy in a shape is formed from its deflections, not from a
  factorisation of ``K`` (:mod:`geartrain.numeric.energy`).

Derivations are cached per :class:`~geartrain.components.Kind` object (a redefined kind
is a new object and is derived afresh), and their generated numeric code on disk
(:mod:`geartrain.numeric.codecache`), keyed by this module, the kind's declarations and the code
of its energy functions: a changed energy never meets stale code, and a new process
loads the code of an unchanged kind without importing sympy.
"""

from __future__ import annotations

import types
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np

from geartrain.components import Kind, Symbols
from geartrain.errors import KindError
from geartrain.numeric import codecache
from geartrain.numeric.codecache import callable_fingerprint, python_source, source_key

MATRICES = ("M", "K", "C", "B_V", "B_W", "B_R", "Cd", "Dd", "H")
OUTPUT_PARTS = ("Cq", "D", "Cv", "D_rate")


@dataclass(frozen=True)
class SymbolicElement:
    """The derived sympy matrices of one kind.

    ``matrices`` holds ``M, K, C`` (coords x coords), ``B_V, B_W`` (coords x inputs),
    ``B_R`` (coords x input rates), ``Cd`` (deflections x coords), ``Dd`` (deflections
    x inputs) and ``H`` (deflections x deflections). ``outputs`` maps ``(output kind,
    part)`` to ``{"Cq", "D", "Cv", "D_rate"}`` rows (1 x ...) and ``damped`` says
    whether the output is a force (rated by damping) rather than a deflection.
    """

    kind: Kind
    symbols: Symbols
    matrices: dict[str, Any]
    outputs: dict[tuple[str, str | None], dict[str, Any]]
    damped: dict[tuple[str, str | None], bool]
    springs: dict[str, tuple[str | None, str | None]]


def _springs(s: Symbols, V_d, R_d) -> dict[str, tuple[str | None, str | None]]:
    """Each deflection's stiffness and damping parameter, where ``d2V/d delta2`` and
    ``d2R/d delta_dot2`` are single parameters (a spring and its dashpot)."""
    import sympy as sp

    by_symbol = {sym: name for name, sym in s.p.items()}
    out = {}
    for n in s.d:
        k = sp.expand(V_d.diff(s.d[n], 2))
        c = sp.expand(R_d.diff(s.dd[n], 2))
        out[n] = (by_symbol.get(k), by_symbol.get(c))
    return out


def _jacobian(exprs, variables):
    import sympy as sp

    if not variables or not exprs:
        return sp.zeros(len(exprs), len(variables))
    return sp.Matrix(exprs).jacobian(list(variables))


def _check_degree(kind: Kind, what: str, expr, variables, degree: int) -> None:
    import sympy as sp

    expr = sp.expand(expr)
    if expr == 0:
        return
    try:
        poly = sp.Poly(expr, *variables) if variables else None
    except sp.PolynomialError:  # sin(q), 1/q ...: not a polynomial at all
        poly = None
    if (
        poly is None
        or poly.total_degree() > degree
        or (degree == 2 and any(sum(m) not in (0, 2) for m in poly.monoms()))
    ):
        raise KindError(
            f"component kind {kind.name!r}: {what} is not "
            f"{'quadratic' if degree == 2 else 'linear'} in its coordinates"
        )


#: The energies by name, and what each may depend on once its deflections are
#: substituted: (symbol groups of :class:`Symbols` allowed, what the energy is).
ENERGIES = (
    ("T", "kinetic energy", ("v", "p"), "a quadratic form of the velocities s.v"),
    ("V", "potential energy", ("q", "u", "p"), "a function of the coordinates and inputs"),
    ("R", "dissipation", ("v", "du", "p"), "a function of the velocities and input rates"),
    ("W", "load work", ("q", "u", "p"), "linear in the coordinates, its loads the inputs"),
)

_GROUPS = {
    "q": "coordinate",
    "v": "velocity",
    "p": "parameter",
    "u": "input",
    "du": "input rate",
}


def through_deflections(kind: Kind, s: Symbols) -> dict:
    """``{deflection symbol: expression, deflection-rate symbol: expression}`` of
    ``kind``: what ``s.d[name]`` and ``s.dd[name]`` stand for in coordinates, inputs
    and their rates (rates by sympy's differentiation in time)."""
    import sympy as sp

    defl = {n: sp.expand(e) for n, e in s.deflection_exprs.items()}
    rate = _rates(defl, s)
    return {s.d[n]: e for n, e in defl.items()} | {s.dd[n]: r for n, r in rate.items()}


def on_coordinates(kind: Kind, s: Symbols, energies, through: dict | None = None) -> tuple:
    """The energies ``(T, V, R, W)`` with every deflection and deflection rate written
    out in coordinates, inputs and rates, expanded.

    Every energy may be written through the deflections (``s.d``, ``s.dd``): a load's
    work ``W = u * s.d["slip"]`` and a kinetic energy ``T = m * s.dd["slip"]**2 / 2``
    mean what they say. What an energy may depend on once substituted is checked
    (:data:`ENERGIES`): a velocity in ``V`` or ``W``, a coordinate in ``T`` or ``R``,
    an input rate in ``T`` (a deflection rate that moves with an input), or a symbol
    that is none of the kind's are refused, naming the energy and the symbol.

    Parameters
    ----------
    kind : Kind
    s : Symbols
        The kind's symbols, on which ``energies`` were written.
    energies : tuple of 4 sympy expressions
    through : dict, optional
        :func:`through_deflections` of the kind, if already formed.

    Returns
    -------
    tuple of 4 sympy expressions

    Raises
    ------
    KindError
        Naming the kind, the energy and the symbol it may not depend on.
    """
    import sympy as sp

    through = through_deflections(kind, s) if through is None else through
    names = {}
    for group, what in _GROUPS.items():
        for key, sym in getattr(s, group).items():
            names[sym] = (group, f"{what} {key!r}")
    wrote = {sym: f"deflection {key!r}" for key, sym in s.d.items()}
    wrote |= {sym: f"deflection rate {key!r}" for key, sym in s.dd.items()}
    out = []
    for (letter, title, allowed, form), expr in zip(ENERGIES, energies):
        expr = sp.sympify(expr)
        done = sp.expand(expr.xreplace(through))
        for sym in sorted(done.free_symbols, key=str):
            group, what = names.get(sym, (None, f"symbol {str(sym)!r}, none of the kind's"))
            if group in allowed:
                continue
            via = [w for d, w in wrote.items() if d in expr.free_symbols and sym in
                   through[d].free_symbols]  # fmt: skip
            how = f" (through its {', '.join(via)})" if via else ""
            raise KindError(
                f"component kind {kind.name!r}: the {title} {letter} depends on the "
                f"{what}{how}; {letter} must be {form}"
            )
        if letter == "W":
            for x in s.q.values():
                if done.diff(x).free_symbols & set(s.q.values()):
                    raise KindError(
                        f"component kind {kind.name!r}: the load work W is not linear in "
                        f"the coordinate {str(x)!r}; W must be {form}"
                    )
        out.append(done)
    return tuple(out)


def _rates(exprs: dict, s: Symbols) -> dict:
    """Time derivatives of expressions in coordinates and inputs, by sympy."""
    import sympy as sp

    t = sp.Symbol("t", real=True)
    funcs = {x: sp.Function(x.name)(t) for x in list(s.q.values()) + list(s.u.values())}
    rate_of = {funcs[s.q[c]]: s.v[c] for c in s.q}
    rate_of.update({funcs[s.u[u]]: s.du[u] for u in s.u})
    out = {}
    for name, expr in exprs.items():
        d = sp.diff(sp.sympify(expr).xreplace(funcs), t)
        d = d.xreplace({sp.Derivative(f, t): r for f, r in rate_of.items()})
        out[name] = sp.expand(d.xreplace({f: x for x, f in funcs.items()}))
    return out


@cache
def symbolic(kind: Kind) -> SymbolicElement:
    """Derive (once per kind object) the symbolic matrices of ``kind``.

    Raises
    ------
    KindError
        Naming the kind, when its energies or deflections are not of the form the
        derivation needs (or fail when evaluated on the symbols).
    """
    import sympy as sp

    try:
        return _derive(kind)
    except TypeError as err:
        if str(err).startswith(f"component kind {kind.name!r}"):
            raise
        raise KindError(f"component kind {kind.name!r}: {err}") from err
    except (KeyError, IndexError, ValueError, AttributeError, sp.PolynomialError) as err:
        raise KindError(
            f"component kind {kind.name!r}: its energies or deflections failed on the "
            f"kind's symbols ({type(err).__name__}: {err}); use s.q, s.v, s.p, s.u, s.d, "
            "s.dd and s.end(i) with the names the kind declares"
        ) from err


def _derive(kind: Kind) -> SymbolicElement:
    import sympy as sp

    s = Symbols(kind)
    q, v = list(s.q.values()), list(s.v.values())
    u, du = list(s.u.values()), list(s.du.values())
    d_sym = list(s.d.values())
    defl = {n: sp.expand(e) for n, e in s.deflection_exprs.items()}
    for n, e in defl.items():
        _check_degree(kind, f"deflection {n!r}", e, q + u, 1)
    through = through_deflections(kind, s)
    energies = kind.energies(s)
    if not isinstance(energies, (tuple, list)) or len(energies) != 4:
        raise KindError(f"component kind {kind.name!r}: energies(s) must return (T, V, R, W)")
    T_d, V_d, R_d, W_d = (sp.sympify(e) for e in energies)
    stray = V_d.free_symbols & set(q) | R_d.free_symbols & set(v)
    if stray:
        raise KindError(
            f"component kind {kind.name!r}: write V and R through the deflections "
            f"(s.d, s.dd), not the coordinates {sorted(map(str, stray))}"
        )
    # every energy goes through the same substitution: a deflection left standing in T
    # or W would be a symbol no derivative is taken by, and its physics lost silently
    T, V, R, W = on_coordinates(kind, s, (T_d, V_d, R_d, W_d), through)
    _check_degree(kind, "kinetic energy", T, v, 2)
    _check_degree(kind, "potential energy", V, q + u, 2)
    _check_degree(kind, "dissipation", R, v + du, 2)

    rest_q, rest_v = {x: 0 for x in q}, {x: 0 for x in v}
    QV = [(-V.diff(x)).xreplace(rest_q) for x in q]
    QW = [W.diff(x).xreplace(rest_q) for x in q]
    QR = [(-R.diff(x)).xreplace(rest_v) for x in v]
    Cd = _jacobian(list(defl.values()), q)
    H = sp.hessian(V_d.xreplace({x: 0 for x in u}), d_sym) if d_sym else sp.zeros(0, 0)
    mats = {
        "M": sp.hessian(T, v) if v else sp.zeros(0, 0),
        "K": sp.hessian(V, q) if q else sp.zeros(0, 0),
        "C": sp.hessian(R, v) if v else sp.zeros(0, 0),
        "B_V": _jacobian(QV, u),
        "B_W": _jacobian(QW, u),
        "B_R": _jacobian(QR, du),
        "Cd": Cd,
        "Dd": _jacobian(list(defl.values()), u),
        "H": H,
    }
    # cancel too: a kind whose parameters enter as ratios (a beam's 1/(1 + Phi)^2)
    if d_sym and any(sp.expand(e) != 0 and sp.cancel(e) != 0 for e in Cd.T * H * Cd - mats["K"]):
        raise KindError(
            f"component kind {kind.name!r}: V must be a quadratic form of the deflections"
        )

    outs, damped = {}, {}
    for okind, parts in kind.reports.items():
        for part, rep in parts.items():
            if rep.deflection not in defl:
                raise KindError(
                    f"component kind {kind.name!r}: output {okind!r} reports the unknown "
                    f"deflection {rep.deflection!r} (deflections: {list(defl)})"
                )
            if rep.quantity == "deflection":
                elastic, damping = defl[rep.deflection], sp.Integer(0)
            else:
                times = 1 if rep.times is None else sp.sympify(rep.times(s))
                elastic = sp.expand(times * V_d.diff(s.d[rep.deflection]).xreplace(through))
                damping = sp.expand(times * R_d.diff(s.dd[rep.deflection]).xreplace(through))
            outs[(okind, part)] = {
                "Cq": _jacobian([elastic], q),
                "D": _jacobian([elastic], u),
                "Cv": _jacobian([damping], v),
                "D_rate": _jacobian([damping], du),
            }
            damped[(okind, part)] = rep.quantity != "deflection"
    return SymbolicElement(kind, s, mats, outs, damped, _springs(s, V_d, R_d))


@dataclass(frozen=True)
class NumericElement:
    """Numeric matrices of one kind, from one generated function that evaluates every
    matrix at once (shared subexpressions computed once, structural zeros skipped).

    :meth:`evaluate` takes ``params`` as a mapping from parameter name to a scalar or
    array (broadcast together) and returns ``{name: array}`` of shape
    ``shape_of_matrix + broadcast_shape``; matrices are named ``"M"``, ``"K"`` ... and
    the stacked output rows ``"o_Cq"``, ``"o_D"`` ... (:attr:`outputs` order).
    """

    kind: Kind
    function: Callable[..., list]
    layout: tuple[tuple[str, tuple[int, int]], ...]  # (name, shape), in entry order
    nonzero: np.ndarray  # flat entry index of each value the function returns
    outputs: tuple[tuple[str, str | None], ...]
    damped: dict[tuple[str, str | None], bool]
    springs: dict[str, tuple[str | None, str | None]]

    def evaluate(self, params) -> dict[str, np.ndarray]:
        values = [params[p] for p in self.kind.params]
        bshape = np.broadcast_shapes(*(np.shape(x) for x in values)) if values else ()
        total = sum(r * c for _, (r, c) in self.layout)
        flat = np.zeros((total,) + bshape)
        # an overflow (a stiffness near 1e308) is reported by name where the matrices
        # are solved (modes.eigensolution), not as numpy's anonymous RuntimeWarning
        with np.errstate(over="ignore", invalid="ignore"):
            for i, e in zip(self.nonzero, self.function(*values)):
                flat[i] = e
        out, start = {}, 0
        for name, (r, c) in self.layout:
            out[name] = flat[start : start + r * c].reshape((r, c) + bshape)
            start += r * c
        return out

    def matrix(self, name: str, params) -> np.ndarray:
        return self.evaluate(params)[name]

    def outputs_matrix(self, part: str, params) -> np.ndarray:
        """Rows ``part`` (``"Cq"``, ``"D"`` ...) of every output, stacked in
        :attr:`outputs` order: ``(n_outputs, cols) + broadcast_shape``."""
        return self.evaluate(params)[f"o_{part}"]


def _source(kind: Kind) -> str:
    """The generated module of ``kind``: one function ``evaluate`` returning the
    non-zero entries of every matrix and stacked output row, and the metadata (layout,
    outputs, springs) a process needs without sympy."""

    sym = symbolic(kind)
    params = [sym.symbols.p[p] for p in kind.params]
    layout, entries = [], []
    for name, m in sym.matrices.items():
        layout.append((name, tuple(m.shape)))
        entries += list(m)
    outputs = list(sym.outputs)
    for part in OUTPUT_PARTS:  # every output's rows of one part, stacked: (n_outputs, cols)
        cols = sym.outputs[outputs[0]][part].shape[1] if outputs else 0
        layout.append((f"o_{part}", (len(outputs), cols)))
        entries += [e for key in outputs for e in sym.outputs[key][part]]
    nonzero = [i for i, e in enumerate(entries) if e != 0]
    meta = {
        "LAYOUT": layout,
        "NONZERO": nonzero,
        "OUTPUTS": outputs,
        "DAMPED": [sym.damped[k] for k in outputs],
        "SPRINGS": dict(sym.springs),
    }
    body = python_source({"evaluate": (params, [entries[i] for i in nonzero])})
    return body + "".join(f"\n{k} = {v!r}\n" for k, v in meta.items())


@cache
def _sympy_version() -> str:
    """sympy's version, read once a process (each read parses its metadata)."""
    from importlib.metadata import version

    return version("sympy")


def cache_key(kind: Kind) -> str | None:
    """The disk-cache key of ``kind``'s generated code: everything it depends on (this
    derivation, the kind's declarations and the code of its energy functions); None
    when a function cannot be fingerprinted (then the code is made in memory)."""
    from pathlib import Path

    prints = [callable_fingerprint(f) for f in (kind.deflections, kind.energies)]
    # a report's factor (a helical mesh's tan beta_b) by its code, not its repr: the
    # repr holds the function's address, which changes every process (the 3-D mesh
    # kinds were derived again in each, ~15 s)
    times = {
        (out, part): callable_fingerprint(r.times)
        for out, parts in kind.reports.items()
        for part, r in parts.items()
        if r.times is not None
    }
    if any(p is None for p in prints) or any(p is None for p in times.values()):
        return None
    reports = {
        out: {p: (r.deflection, r.quantity, r.dim, times.get((out, p))) for p, r in parts.items()}
        for out, parts in kind.reports.items()
    }
    here = Path(__file__).parents[1]
    declared = repr(
        (
            kind.name,
            kind.coords,
            kind.coords_3d,
            kind.ends,
            dict(kind.params),
            dict(kind.inputs),
            reports,
        )
    )
    return source_key(
        "geartrain.derive",
        _sympy_version(),
        (here / "numeric" / "derive.py").read_bytes(),
        (here / "components" / "base.py").read_bytes(),
        declared,
        *prints,
    )


@cache
def numeric(kind: Kind) -> NumericElement:
    """Make (once per kind object) every matrix of ``kind`` numeric: from the disk cache
    when its code was generated before (no sympy), else derived and generated now."""

    key = cache_key(kind)
    if key is None:
        module = types.ModuleType(f"geartrain_{kind.name}")
        exec(compile(_source(kind), module.__name__, "exec"), module.__dict__)
    else:
        module = codecache.load(key, lambda: _source(kind))
    outputs = tuple(tuple(k) for k in module.OUTPUTS)
    damped = dict(zip(outputs, module.DAMPED))
    return NumericElement(
        kind,
        module.evaluate,
        tuple((name, tuple(shape)) for name, shape in module.LAYOUT),
        np.array(module.NONZERO, dtype=np.intp),
        outputs,
        damped,
        dict(module.SPRINGS),
    )
