"""Derive an element type's matrices from its energies, and lambdify them once.

For an element with coordinates ``q``, velocities ``v``, inputs ``u`` and input rates
``du`` (all quadratic/linear forms, which the derivation checks):

* mass ``M = d2T/dv2``, stiffness ``K = d2V/dq2``, damping ``C = d2R/dv2``;
* the generalised force at rest ``Q = -dV/dq - dR/dv + dW/dq`` at ``q = v = 0`` gives the
  load matrices ``B = dQ/du`` and ``B_rate = dQ/d(du)``, so that under harmonic inputs
  ``F(omega) = (B + i omega B_rate) u``;
* each reported output ``y`` gives ``Cq = dy/dq``, ``Cv = dy/dv``, ``D = dy/du``,
  ``D_rate = dy/d(du)``: ``y(omega) = (Cq + i omega Cv) q + (D + i omega D_rate) u``.

Symbolic results are cached per element type, and so are their numeric (lambdified)
versions; after the first call, numeric assembly never touches sympy.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np

from .elements import ELEMENT_TYPES, ElementType, Symbols

MATRICES = ("M", "K", "C", "B", "B_rate")
OUTPUT_MATRICES = ("Cq", "Cv", "D", "D_rate")


@dataclass(frozen=True)
class SymbolicElement:
    """The derived sympy matrices of one element type."""

    etype: ElementType
    symbols: Symbols
    matrices: dict[str, Any]  # name -> sympy Matrix
    outputs: dict[str, dict[str, Any]]  # output -> {"Cq": Matrix(1, nc), ...}


def _jacobian(exprs, variables):
    import sympy as sp

    rows = len(exprs)
    if not variables:
        return sp.zeros(rows, 0)
    return sp.Matrix(exprs).jacobian(list(variables))


def _check_quadratic(etype: ElementType, what: str, expr, variables) -> None:
    import sympy as sp

    hess = sp.hessian(expr, list(variables)) if variables else sp.zeros(0, 0)
    for v in variables:
        for h in hess.diff(v):
            if sp.simplify(h) != 0:
                raise TypeError(f"element type {etype.name!r}: {what} is not quadratic")


@cache
def symbolic(name: str) -> SymbolicElement:
    """Derive (once) the symbolic matrices of the element type ``name``."""
    import sympy as sp

    etype = ELEMENT_TYPES[name]
    s = Symbols(etype)
    q, v = list(s.q.values()), list(s.v.values())
    u, du = list(s.u.values()), list(s.du.values())
    T, V, R, W = (sp.expand(e) for e in etype.energies(s))
    _check_quadratic(etype, "kinetic energy", T, v)
    _check_quadratic(etype, "potential energy", V, q + u)
    _check_quadratic(etype, "dissipation", R, v + du)

    rest = {x: 0 for x in q + v}
    Q = [(-V.diff(qi) - R.diff(vi) + W.diff(qi)).subs(rest) for qi, vi in zip(q, v)]
    mats = {
        "M": sp.hessian(T, v) if v else sp.zeros(0, 0),
        "K": sp.hessian(V, q),
        "C": sp.hessian(R, v),
        "B": _jacobian(Q, u),
        "B_rate": _jacobian(Q, du),
    }
    outs = {}
    for oname, expr in etype.outputs(s).items():
        expr = sp.expand(expr)
        outs[oname] = {
            "Cq": _jacobian([expr], q),
            "Cv": _jacobian([expr], v),
            "D": _jacobian([expr], u),
            "D_rate": _jacobian([expr], du),
        }
        residual = expr - sum(
            (outs[oname][k] * sp.Matrix(x))[0] if x else 0
            for k, x in (("Cq", q), ("Cv", v), ("D", u), ("D_rate", du))
        )
        if sp.simplify(residual) != 0:
            raise TypeError(f"element type {name!r}: output {oname!r} is not linear")
    return SymbolicElement(etype, s, mats, outs)


def _lambdify_matrix(matrix, params) -> Callable[..., np.ndarray]:
    """Numeric version of a sympy matrix, broadcasting over parameter arrays.

    Returns ``f(*param_arrays) -> ndarray`` of shape ``matrix.shape + broadcast_shape``.
    """
    import sympy as sp

    shape = tuple(matrix.shape)
    entries = list(matrix)
    f = sp.lambdify(params, entries, modules="numpy", cse=True)

    def evaluate(*values):
        bshape = np.broadcast_shapes(*(np.shape(x) for x in values)) if values else ()
        out = np.empty(shape + bshape)
        if not entries:
            return out
        flat = out.reshape((len(entries),) + bshape)
        for i, e in enumerate(f(*values)):
            flat[i] = e
        return out

    return evaluate


@dataclass(frozen=True)
class NumericElement:
    """Lambdified matrices of one element type.

    ``matrix(name, params)`` and ``output(name, part, params)`` take ``params`` as a
    mapping from parameter name to a scalar or array (broadcast together) and return
    ``shape_of_matrix + broadcast_shape``.
    """

    etype: ElementType
    functions: dict[str, Callable[..., np.ndarray]]
    output_functions: dict[tuple[str, str], Callable[..., np.ndarray]]

    def _args(self, params):
        return [params[p] for p in self.etype.params]

    def matrix(self, name: str, params) -> np.ndarray:
        return self.functions[name](*self._args(params))

    def output(self, name: str, part: str, params) -> np.ndarray:
        return self.output_functions[(name, part)](*self._args(params))


@cache
def numeric(name: str) -> NumericElement:
    """Lambdify (once) every matrix of the element type ``name``."""
    sym = symbolic(name)
    params = [sym.symbols.p[p] for p in sym.etype.params]
    funcs = {k: _lambdify_matrix(m, params) for k, m in sym.matrices.items()}
    ofuncs = {
        (o, part): _lambdify_matrix(m, params)
        for o, parts in sym.outputs.items()
        for part, m in parts.items()
    }
    return NumericElement(sym.etype, funcs, ofuncs)
