"""The forced-response (FRF) engine, shared by every train.

``q(omega) = (K - omega^2 M + i omega C)^-1 F(omega)`` (thesis Eq. 2.11), with
``F = (G + i omega G_rate) u`` from the excitation and every reported quantity
``y = (Cq + i omega Cv) q + (D + i omega D_rate) u`` (see :mod:`geartrain.numeric.channels`).

Two paths give the same numbers:

* **modal** (fast): for proportional damping, ``q = Phi diag(h_r) Phi^T F`` with
  ``h_r = 1 / (omega_r^2 - omega^2 + i omega c_r)``, vectorised over frequency as a few
  matrix products, straight into the requested outputs;
* **direct** (reference): a batched solve of the full system at every frequency,
  needed for non-proportional (element) damping.
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Iterable
from typing import Any

import numpy as np

from geartrain.analysis.coupling import couple, coupling_of, requested_kinds
from geartrain.analysis.damping import ElementDamping, ModalDamping, damping_matrix, resolve
from geartrain.analysis.excitation import Excitation
from geartrain.analysis.modes import RIGID_TOL, check_rigid_tol, eigensolution
from geartrain.analysis.orders import hunting_series, input_series, unbalance_excitation_forces
from geartrain.analysis.response import VECTOR, Response, deferred_response, frequency_grid
from geartrain.components import input_role
from geartrain.errors import GearTrainError, ParameterError, TopologyError, warn
from geartrain.numeric import kernels
from geartrain.numeric.assembly import System, element_groups, prepare, require_dense
from geartrain.numeric.channels import build_channels, lines_of_action, output_kinds
from geartrain.numeric.gyroscopic import RAD_PER_RPM
from geartrain.numeric.spin import refuse_rotating_damping, speed_frame
from geartrain.quantities.memory import require
from geartrain.quantities.progress import stage
from geartrain.quantities.speeds import check_rpm

#: Entries of the receptance block formed at once by the modal sum (~2 MB).
MODAL_BLOCK = 250_000

#: Bytes of modal weights the modal sum forms at once (outputs are taken in slices).
MODAL_OUT_BYTES = 128 * 2**20

#: A single train's modal sum is split between few-output modes and the rest when it
#: has this many (output, mode) weights and the split halves the work: a chain's OLOA
#: modes each reach one bearing force.
SPLIT_MIN = 4_000_000
SPARSE_MODE_OUTPUTS = 8

#: Real modal weights of at least this many (mode, output) pairs are summed as two
#: real products (half the arithmetic); below it the one interleaved product of the
#: complex layout costs less than writing real and imaginary parts apart.
REAL_SUM_MIN = 200_000

#: A single train of this many DOFs or more keeps its channel matrices sparse.
SPARSE_CHANNELS = 2000

#: Bytes of dynamic-stiffness matrices the direct path solves at once.
DIRECT_BYTES = 256 * 2**20

#: Up to this many DOFs recovery rows multiply the shapes densely, as a batch of
#: variants does, so a study and its cases run one by one share their arithmetic.
DENSE_RECOVERY_MAX = 500

METHODS = ("auto", "modal", "direct")


def _requested_kinds(request: Iterable[str] | str | None) -> set[str] | None:
    if request is None:
        return None
    if not isinstance(request, str):
        try:
            request = list(request)
        except TypeError:
            raise ParameterError(
                f"outputs must be a string or a list of strings, got {request!r}"
            ) from None
        bad = [r for r in request if not isinstance(r, str)]
        if bad:
            raise ParameterError(f"outputs: each entry must be a string, got {bad[0]!r}")
    request = [request] if isinstance(request, str) else request
    kinds = {str(item).partition(":")[0] for item in request}
    known = output_kinds()
    unknown = kinds - set(known)
    if unknown:
        raise ParameterError(f"unknown output kind {sorted(unknown)[0]!r}; expected one of {known}")
    return kinds


def output_channels(train, outputs=None) -> list[tuple[str, str, str | None]]:
    """The ``(kind, component, part)`` outputs that ``outputs`` (as for :func:`frf`) names
    on ``train``, in response order, without solving anything."""
    ch = build_channels(element_groups(train), train.dofs, _requested_kinds(outputs), sparse=True)
    return [ch.outputs[i] for i in _select(ch.outputs, outputs)]


def _cmatmul(x: np.ndarray, A) -> np.ndarray:
    """``x @ A.T`` for complex ``x`` and real ``A`` (dense, or sparse for one train), as
    two real products (half the work of promoting ``A`` to complex)."""
    if _is_sparse(A):
        return (A @ x.real.T).T + 1j * (A @ x.imag.T).T
    return x.real @ A.T + 1j * (x.imag @ A.T)


def _is_sparse(a) -> bool:
    return hasattr(a, "tocsr")


def _rows(a, index):
    """Rows ``index`` of a channel matrix (dense with case axes, or sparse)."""
    return a[index] if _is_sparse(a) else a[..., index, :]


def _cols(a, index):
    """Columns ``index`` of a channel matrix."""
    return a[:, index] if _is_sparse(a) else a[..., :, index]


def _nonzero(a) -> bool:
    return bool(a.nnz and np.any(a.data)) if _is_sparse(a) else bool(np.any(a))


def _dense(a):
    return a.toarray() if _is_sparse(a) else a


def _apply(u: np.ndarray, *factors: np.ndarray, constant: bool) -> np.ndarray:
    """``u @ (A1 @ A2 @ ...).T`` for input amplitudes ``u`` (..., n_f, k). When every
    frequency has the same amplitudes (the usual constant STE and friction) it is one
    chain of matrix-vector products, evaluated right to left (batched over cases)."""
    n_f, m = u.shape[-2], factors[0].shape[-2]
    batch = np.broadcast_shapes(u.shape[:-2], *(A.shape[:-2] for A in factors))
    if m == 0 or u.shape[-1] == 0:
        return np.zeros(batch + (n_f, m), dtype=complex)
    if constant:
        v = u[..., 0, :]
        for A in reversed(factors):
            v = A @ v if _is_sparse(A) else np.einsum("...ij,...j->...i", A, v)
        return np.broadcast_to(v[..., None, :], batch + (n_f, m))
    A = factors[0]
    for B in factors[1:]:
        A = (B.T @ A.T).T if _is_sparse(B) else A @ B
    return _cmatmul(u, A)


def _select(outputs: list, request: Iterable[str] | None) -> np.ndarray:
    """Indices of the output channels a request names; errors name unknown components."""
    if request is None:
        return np.arange(len(outputs))
    if isinstance(request, str):
        request = [request]
    known_kinds = output_kinds()
    keep = []
    for item in request:
        if not isinstance(item, str):
            raise ParameterError(f"outputs: each entry must be a string, got {item!r}")
        kind, _, comp = item.partition(":")
        if kind not in known_kinds:
            raise ParameterError(f"unknown output kind {kind!r}; expected one of {known_kinds}")
        if kind == "displacement" and comp:
            # a body (every coordinate of it), or one DOF "body.coord"
            node, _, coord = comp.rpartition(".")
            hits = [i for i, o in enumerate(outputs) if o[0] == kind and o[1] == comp]
            hits = hits or [i for i, o in enumerate(outputs) if o == (kind, node, coord)]
        else:
            hits = [i for i, o in enumerate(outputs) if o[0] == kind and (not comp or o[1] == comp)]
        if comp and not hits:
            known = sorted({c for k, c, _ in outputs if k == kind})
            raise TopologyError(f"output {item!r}: no {kind} for {comp!r} (known: {known})")
        keep += [i for i in hits if i not in keep]
    return np.array(keep, dtype=np.intp)


def _receptance_blocks(lam, c, w, batch: tuple, m: int):
    """The receptance rows ``[Re h | -Im h | 1]`` (:mod:`geartrain.numeric.kernels`) block by
    block: yields ``(cases slice, frequency slice, H^T)`` with ``H^T`` of shape
    ``(cases in block, frequencies in block, 2 m + 1)``.

    Blocks hold whole cases, or frequencies when one case is too large, small enough for
    the cache between building ``H`` and the product, yet long along the frequency axis:
    BLAS is slow on many short products. One buffer serves every block: under a fixed
    malloc trim threshold (dask workers set one) each fresh block would be mapped and
    page-faulted anew.
    """
    n_f = len(w)
    cases = int(np.prod(batch, dtype=int))
    lam = np.ascontiguousarray(np.broadcast_to(lam, batch + (m,)), dtype=float).reshape(cases, m)
    c = np.ascontiguousarray(np.broadcast_to(c, batch + (m,)), dtype=float).reshape(cases, m)
    w = np.ascontiguousarray(w, dtype=float)  # so every slice of it is contiguous too
    rows = 2 * m + 1
    per_case = max(1, MODAL_BLOCK // (rows * n_f))
    step = n_f if per_case > 1 else max(16, MODAL_BLOCK // rows)
    buffer = np.empty((min(per_case, cases), rows, min(step, n_f)))  # modes along rows
    for k in range(0, cases, per_case):
        kk = slice(k, k + per_case)
        for s in range(0, n_f, step):
            ws = w[s : s + step]
            H = buffer[: len(lam[kk]), :, : len(ws)]
            kernels.receptance_rows(lam[kk], c[kk], ws, H)
            yield kk, slice(s, s + step), np.swapaxes(H, -1, -2)


def _modal_sum(lam, c, w, W, feedthrough) -> np.ndarray:
    """``Y[f] = sum_r h_r(w_f) W[r] + d`` with ``h_r = 1 / (lam_r - w^2 + i w c_r)``.

    ``h`` is formed from real parts in one pass (:mod:`geartrain.numeric.kernels`) and the
    complex product is one real matrix product laid out so that its result *is* the
    interleaved complex array: rows ``[Re h | -Im h | 1]`` against
    ``[[Re W, Im W], [Im W, -Re W], [Re d, Im d]]`` with columns interleaved.
    """
    n_f, (m, o) = len(w), W.shape[-2:]
    batch = W.shape[:-2]
    d = np.broadcast_to(feedthrough, batch + (o,))
    if m * o >= REAL_SUM_MIN and (not np.iscomplexobj(W) or not np.any(W.imag)):
        return _real_modal_sum(lam, c, w, np.real(W), d)
    B = np.empty(batch + (2 * m + 1, 2 * o))
    B[..., :m, 0::2], B[..., :m, 1::2] = W.real, W.imag
    B[..., m : 2 * m, 0::2], B[..., m : 2 * m, 1::2] = W.imag, -W.real
    B[..., -1, 0::2], B[..., -1, 1::2] = d.real, d.imag
    out = np.empty(batch + (n_f, 2 * o))
    cases = int(np.prod(batch, dtype=int))
    flat_B, flat_out = B.reshape(cases, 2 * m + 1, 2 * o), out.reshape(cases, n_f, 2 * o)
    for kk, ss, Ht in _receptance_blocks(lam, c, w, batch, m):
        np.matmul(Ht, flat_B[kk], out=flat_out[kk, ss])
    return out.view(complex)


def _real_modal_sum(lam, c, w, W, d) -> np.ndarray:
    """:func:`_modal_sum` for real weights (real input amplitudes, the usual STE and
    friction): ``Re Y = Re h W + Re d`` and ``Im Y = Im h W + Im d``, written straight
    into the interleaved complex result, half the work of the complex layout (whose
    blocks of ``Im W`` would be zeros)."""
    n_f, (m, o) = len(w), W.shape[-2:]
    batch = W.shape[:-2]
    cases = int(np.prod(batch, dtype=int))
    out = np.empty(batch + (n_f, o), dtype=complex)
    parts = out.reshape(cases, n_f, o).view(float).reshape(cases, n_f, o, 2)
    re, im = parts[..., 0], parts[..., 1]
    flat_W = np.ascontiguousarray(W, dtype=float).reshape(cases, m, o)
    flat_d = np.ascontiguousarray(d).reshape(cases, o)
    for kk, ss, Ht in _receptance_blocks(lam, c, w, batch, m):
        r, i = re[kk, ss], im[kk, ss]
        np.matmul(Ht[..., :m], flat_W[kk], out=r)
        np.matmul(Ht[..., m : 2 * m], flat_W[kk], out=i)  # rows -Im h
        r += flat_d[kk, None, :].real
        np.negative(i, out=i)
        i += flat_d[kk, None, :].imag
    return out


def _sliced_modal_sum(lam, c, w, fm, CqPhi, feedthrough) -> np.ndarray:
    """:func:`_modal_sum` with weights ``W = fm * CqPhi^T``, taking outputs in slices
    whose weights (and their real layout, 3x as large) stay near ``MODAL_OUT_BYTES``:
    a large train's response is then all it holds."""
    m, o = CqPhi.shape[-1], CqPhi.shape[-2]
    batch = np.broadcast_shapes(np.shape(fm)[:-1], CqPhi.shape[:-2])
    cases = int(np.prod(batch, dtype=np.int64))
    feed = np.broadcast_to(feedthrough, batch + (o,))
    step = max(1, int(MODAL_OUT_BYTES // (48 * (m + 1) * cases)))
    if step >= o:
        W = fm[..., :, None] * np.swapaxes(CqPhi, -1, -2)
        return _modal_sum(lam, c, w, W, feed)
    Y = np.empty(batch + (len(w), o), dtype=complex)
    for s in range(0, o, step):
        W = fm[..., :, None] * np.swapaxes(CqPhi[..., s : s + step, :], -1, -2)
        Y[..., s : s + step] = _modal_sum(lam, c, w, W, feed[..., s : s + step])
    return Y


def _batched_modal_sum(lam, c, w, fm, CqPhi, feedthrough) -> _BatchedSum | None:
    """:func:`_modal_sum` for a batch of variants with real weights ``W = fm CqPhi^T``
    (real input amplitudes, the usual STE and friction), summed over only the (mode,
    output) pairs whose weight is non-zero in some case, by
    :func:`geartrain.numeric.kernels.sparse_modal_sum`; None for complex weights. The
    modes of uncoupled blocks reach only their own outputs (a gear's OLOA mode its one
    bearing force; no rigid-body mode an element output), so most pairs drop out: for
    Model C's bearing forces 44 of the 112, and the real sum needs half the arithmetic
    of the complex layout. The sum runs in another order than the BLAS product, so the
    numbers agree with it to rounding (1e-15 of the output's scale), not bitwise; each
    case's numbers depend on its own weights only, so any chunking gives the same bits.

    Returns the sum prepared (:class:`_BatchedSum`): its ``values()`` are the outputs,
    its ``magnitudes()`` the vector outputs' magnitudes straight from the modal data.
    """
    if np.iscomplexobj(fm) and np.any(fm.imag):
        return None
    return _BatchedSum(lam, c, w, fm, CqPhi, feedthrough)


class _BatchedSum:
    """The arguments of the sparse real modal sum of a batch, laid out once, for its
    outputs (:meth:`values`) or for the magnitudes of vector outputs alone
    (:meth:`magnitudes`, which never forms the complex outputs: a study's reduce that
    reads only bearing-force magnitudes costs a third less)."""

    def __init__(self, lam, c, w, fm, CqPhi, feedthrough):
        batch = np.broadcast_shapes(np.shape(fm)[:-1], CqPhi.shape[:-2])
        m, o = CqPhi.shape[-1], CqPhi.shape[-2]
        cases = int(np.prod(batch, dtype=np.int64))
        W = np.ascontiguousarray(
            np.broadcast_to(np.real(fm)[..., :, None] * np.swapaxes(CqPhi, -1, -2), batch + (m, o)),
            dtype=float,
        ).reshape(cases, m, o)
        reach = np.any(W != 0.0, axis=0).T  # (outputs, modes) that some case joins
        start = np.zeros(o + 1, dtype=np.intp)
        np.cumsum(reach.sum(axis=1), out=start[1:])
        modes = np.nonzero(reach)[1].astype(np.intp)
        d = np.empty((cases, o), dtype=complex)
        d[...] = np.broadcast_to(feedthrough, batch + (o,)).reshape(cases, o)
        flat = lambda x: np.ascontiguousarray(  # noqa: E731
            np.broadcast_to(x, batch + (m,)), dtype=float
        ).reshape(cases, m)
        self.batch, self.cases, self.outputs = batch, cases, o
        self.w = np.ascontiguousarray(w, dtype=float)
        d = d.view(float).reshape(cases, o, 2)
        self.args = (flat(lam), flat(c), self.w, W, start, modes, d)

    def values(self) -> np.ndarray:
        """The outputs, complex, shape ``batch + (n_f, outputs)``."""
        out = np.empty(self.batch + (len(self.w), self.outputs), dtype=complex)
        kernels.sparse_modal_sum(*self.args, out.reshape(self.cases, len(self.w), -1).view(float))
        return out

    def magnitudes(self, first, second, each: bool) -> tuple[np.ndarray | None, np.ndarray]:
        """``sqrt(|y_first|^2 + |y_second|^2)`` of each pair of outputs (``each``), else
        None, and their sum, as :meth:`values` then
        :func:`geartrain.numeric.kernels.pair_magnitudes` give them, bit for bit."""
        n_f = len(self.w)
        out = np.empty((self.cases, n_f, len(first) if each else 0))
        total = np.empty((self.cases, n_f))
        first = np.ascontiguousarray(first, dtype=np.intp)
        second = np.ascontiguousarray(second, dtype=np.intp)
        with np.errstate(over="ignore", invalid="ignore"):  # the caller checks the sum
            kernels.sparse_modal_magnitudes(*self.args, first, second, out, total)
        each_out = out.reshape(self.batch + out.shape[1:]) if each else None
        return each_out, total.reshape(self.batch + (n_f,))


def _sparse_rows(A: np.ndarray):
    """Recovery rows touch a handful of DOFs each: a sparse product with the mode
    shapes costs O(nnz N) instead of O(rows N^2)."""
    from scipy import sparse

    return sparse.csr_matrix(A)


def _is_proportional(Phi, C, tol=1e-9) -> tuple[bool, np.ndarray]:
    Cm = Phi.T @ C @ Phi
    diag = np.diag(Cm).copy()
    off = Cm - np.diag(diag)
    scale = max(np.abs(diag).max(), np.finfo(float).tiny)
    return bool(np.abs(off).max() <= tol * scale), diag


def _vector_lines(groups) -> dict:
    """LOA angles at the body of every vector output's component (:attr:`Response.lines`)."""
    at_body = lines_of_action(groups)
    out = {}
    for grp in groups.values():
        if any(set(parts) == set(VECTOR) for parts in grp.kind.reports.values()):
            for name, ends in zip(grp.names, grp.ends):
                out[name] = at_body.get(ends[0], {})
    return out


class HarmonicAnalysis:
    """A train prepared for forced response: assembled, decomposed, channels built.

    Everything that does not depend on the frequencies or the excitation is done once
    here, so that many responses (other grids, other excitations) cost only the
    frequency sweep. :func:`frf` is the one-call form; :meth:`from_system` prepares a
    batch of variants (a study).

    Parameters
    ----------
    train : GearTrain or System
        The train, or its prepared system (:func:`geartrain.numeric.assembly.prepare`).
    damping : float, ModalDamping, RayleighDamping, ElementDamping or "element"
        A bare number is a modal damping ratio for every flexible mode.
    outputs : list of str, optional
        Kinds (``"bearing_force"``) or ``"kind:component"`` (``"mesh_force:p1-g1"``,
        ``"displacement:p1.x"``); default every output.
    rigid_tol : float
        A flexible mode whose ``omega^2 / max(omega^2)`` is below it is reported with
        a warning (rigid-body modes are counted from the elements' deflections,
        :func:`~geartrain.analysis.modes.modal_analysis`); default 1e-24.
    input : str, optional
        With ``rpm``: the body driven at that speed. Where a planetary carrier then
        turns, its set is solved in the carrier's turning frame
        (:mod:`geartrain.numeric.gyroscopic`): ``(K - Omega^2 K_Omega - omega^2 M + i omega
        (C + Omega G)) X = F``, by the direct path (``G`` couples the modes at rest),
        with ``C`` the damping asked for (modal damping: the damping matrix of the modes
        at rest). At ``rpm = 0``, or when no carrier turns, the response is the one
        without ``input`` and ``rpm``, exactly.
    rpm : float, optional
        The input speed, rpm (signed: counter-clockwise seen from +z positive). With
        ``input`` alone, each :meth:`response` may give its own speed per frequency
        (``response(f, exc, rpm=...)``, a run-up).
    """

    def __init__(
        self,
        train,
        *,
        damping: Any = 0.01,
        outputs=None,
        rigid_tol: float = RIGID_TOL,
        input: str | None = None,
        rpm: float | None = None,
    ):
        if not isinstance(train, System):
            if not hasattr(train, "snapshot"):
                raise ParameterError(
                    f"train must be a GearTrain, got {type(train).__name__} {train!r}"
                )
        damping = resolve(damping)
        check_rigid_tol(rigid_tol)
        _requested_kinds(outputs)  # a bad request is refused before any numerics
        if not isinstance(train, System):
            require_dense(len(train.dofs))
        # the arguments first, then the numerics
        speed = _check_speed(train.train if isinstance(train, System) else train, input, rpm)
        system = prepare(train)
        self._prepare(system.train, damping, system, outputs, rigid_tol)
        if speed is not None:
            self._per_response = speed[1] is None
            self._at_speed(*speed)

    @classmethod
    def from_system(
        cls, train, system, *, zeta: np.ndarray, outputs=None, rigid_tol: float = RIGID_TOL
    ) -> HarmonicAnalysis:
        """A batch of variants of ``train``'s topology under modal damping.

        Parameters
        ----------
        train : GearTrain
            The base train (names, units, topology).
        system : System
            Its assembly with parameters along leading case axes:
            ``assemble(train, element_groups(train, overrides))``.
        zeta : ndarray
            The modal damping ratio of each case.
        outputs : list of str, optional
            As for :class:`HarmonicAnalysis`; default every output.
        rigid_tol : float, optional
            As for :class:`HarmonicAnalysis`; default 1e-24.

        Returns
        -------
        HarmonicAnalysis
        """
        self = cls.__new__(cls)
        self._prepare(train, ModalDamping(), system, outputs, rigid_tol, np.asarray(zeta, float))
        return self

    def _prepare(self, train, damping, system, outputs, rigid_tol, case_zeta=None):
        self.train = train
        self.damping = damping
        self.system = system
        groups = system.groups
        red = system.reduction
        # a study may change only what the rigid connections read (a base radius)
        self.batch_shape = np.broadcast_shapes(
            system.K.shape[:-2], () if red is None else red.T.shape[:-2]
        )
        # one large train: sparse channels (a dense one is every input by every DOF)
        self.sparse = not self.batch_shape and len(self.system.dofs) >= SPARSE_CHANNELS
        self.channels = ch = build_channels(
            groups,
            self.system.dofs,
            requested_kinds(train, _requested_kinds(outputs)),
            sparse=self.sparse,
        )
        # inputs given per order (a mesh's ste_orders): their amplitude at each harmonic
        self.series = input_series(train, ch.inputs)
        self.hunting = hunting_series(train, ch.inputs)  # lines at Fraction(q, L) orders
        self.selection = sel = _select(ch.outputs, outputs)
        # housings at the bearings (analysis/coupling.py): the coupled bearings' force
        # rows ride along after the rows asked for, and are dropped from the result
        self.coupling = coupling_of(train, ch.outputs, sel, self.system.dofs)
        if self.coupling is not None:
            self.selection = sel = np.concatenate([sel, self.coupling.extra]).astype(np.intp)
        self.outputs = [ch.outputs[i] for i in sel]
        self.lines = _vector_lines(groups)
        self.residual = None if red is None else red.residual
        self.massless_damped = False
        self._constrained = None  # T1^T (M, K, C) T1 of the direct path
        self.speed = None  # (input, rpm, K - Omega^2 K_Omega, Omega G) at speed
        self.frame = None  # the turning-frame terms, for speeds given per response
        self._per_response = False  # made with input= and no rpm
        self._turning_members = {}  # {member: its carrier} of each set whose carrier turns
        self.omega2, self.shapes, self.rigid = eigensolution(self.system, rigid_tol)
        lam, Phi = self.omega2, self.shapes
        if isinstance(damping, ModalDamping):
            if case_zeta is not None:
                ratios = np.where(self.rigid, 0.0, case_zeta[..., None])
            else:
                ratios = damping.ratios(self.rigid)
            self.modal_damping = 2 * ratios * np.sqrt(lam)
            self.proportional = True
            self.C = None  # built only if the direct path needs it
        else:
            if self.batch_shape:
                raise ParameterError("batched variants take modal damping only")
            sysm = self.system
            self.C = C = damping_matrix(damping, sysm.M, sysm.K, sysm.C)
            self.proportional, self.modal_damping = _is_proportional(Phi, C)
            if self.residual is not None and np.any(C[..., red.condensed, :]):
                # a massless DOF that a damping matrix acts on moves with it, not
                # statically: only the direct solve is exact (mass-proportional damping
                # leaves it alone)
                self.proportional = False
                self.massless_damped = True
        self.G_rate, Cv, self.D_rate = ch.damped_by(damping.element, damping.beta)
        self.Cq = _rows(ch.Cq, sel)
        self.Cv = None if Cv is None else _rows(Cv, sel)
        # A rigid-body mode strains no element (K phi = 0 makes every spring's stretch
        # vanish), so its element outputs are exactly zero; computed, they would be
        # rounding noise times the large rigid-body motion, swamping small stretches.
        cases = int(np.prod(self.batch_shape, dtype=np.int64))
        require(
            8.0 * len(self.outputs) * lam.shape[-1] * cases * (1 if Cv is None else 2),
            f"the recovery of {len(self.outputs)} outputs from {lam.shape[-1]} modes",
            "ask for fewer outputs (outputs=[...])",
        )
        strain = np.array([o[0] != "displacement" for o in self.outputs], dtype=bool)
        no_strain = strain[:, None] & self.rigid[..., None, :]
        self.CqPhi = np.where(no_strain, 0.0, self._recover(self.Cq))
        self.CvPhi = None
        if self.Cv is not None and _nonzero(self.Cv):
            self.CvPhi = np.where(no_strain, 0.0, self._recover(self.Cv))

    def _at_speed(self, input: str, rpm: float) -> None:
        """Carry the turning-frame terms of the carriers that turn at ``rpm`` of
        ``input`` (none at rest: the analysis stays exactly as it is)."""

        if rpm == 0:
            return
        # planar: turning carriers; 3-D: spinning rotors' gyroscopic terms, a set whose
        # carrier turns in its carrier's frame (numeric/spin.py), as the modes at speed
        frame = speed_frame(self.train, self.system, input, carriers=True)
        self._turning_members = {b: c for c, ms in frame.members.items() for b in ms}
        if not frame.turning or not (np.any(frame.G) or np.any(frame.K_Omega)):
            return  # (a 3-D train whose tilts are all held spins on no coordinate)
        element = getattr(self.damping, "element", False)
        refuse_rotating_damping(self.train, input, element, getattr(frame, "spinning", {}))
        if rpm is None:  # speeds given per response (a run-up)
            self.frame = frame
            return
        w = rpm * RAD_PER_RPM
        self.speed = (input, rpm, self.system.K - w**2 * frame.K_Omega, w * frame.G)
        self.proportional = False  # the modes at rest no longer decouple

    def __repr__(self) -> str:
        return (
            f"<HarmonicAnalysis {self.train.name!r}: {len(self.system.dofs)} DOF, "
            f"{len(self.outputs)} outputs, {self.damping!r}"
            + (f", {int(np.prod(self.batch_shape))} cases" if self.batch_shape else "")
            + ">"
        )

    def _cases(self, index: slice) -> HarmonicAnalysis:
        """The analysis of cases ``index`` of a batch of variants (one case axis), for
        :meth:`response`: every array with a case axis cut along it, the rest shared
        (a study prepares a large chunk at once and sweeps it a few cases at a time, so
        that each slice's response stays in the cache until it is reduced). Each case's
        numbers are those of the whole batch: every operation is per case.

        Parameters
        ----------
        index : slice
            Cases to keep.

        Returns
        -------
        HarmonicAnalysis
        """
        if len(self.batch_shape) != 1 or self.coupling is not None or self.speed is not None:
            raise ParameterError("only a batch of variants along one case axis is sliced")

        def cut(a, ndim: int):
            if a is None or np.ndim(a) == ndim or np.shape(a)[0] == 1:
                return a  # no case axis, or one shared by every case
            return a[index]

        new = copy.copy(self)
        new.batch_shape = (len(range(*index.indices(self.batch_shape[0]))),)
        for name, ndim in self._CASE_ARRAYS:
            setattr(new, name, cut(getattr(self, name), ndim))
        ch = self.channels
        new.channels = dataclasses.replace(
            ch,
            **{
                f.name: cut(getattr(ch, f.name), 1 if f.name in ("defaults", "phases") else 2)
                for f in dataclasses.fields(ch)
                if f.name not in ("inputs", "outputs", "damped")
            },
        )
        return new

    #: The arrays :meth:`_cases` cuts, with their number of axes for one train.
    _CASE_ARRAYS = (
        ("omega2", 1),
        ("rigid", 1),
        ("modal_damping", 1),
        ("shapes", 2),
        ("CqPhi", 2),
        ("CvPhi", 2),
        ("Cq", 2),
        ("Cv", 2),
        ("G_rate", 2),
        ("D_rate", 2),
        ("residual", 2),
    )

    def _recover(self, rows: np.ndarray) -> np.ndarray:
        """Recovery rows times mode shapes; sparse for one train (rows touch a handful of
        DOFs each: O(nnz N) instead of O(rows N^2)), batched matmul for variants."""
        if self.batch_shape or rows.shape[-1] <= DENSE_RECOVERY_MAX:
            return rows @ self.shapes
        return _sparse_rows(rows) @ self.shapes

    def _damping_matrix(self) -> np.ndarray:
        if self.C is None:  # modal damping, needed only by the direct path
            M, Phi = self.system.M, self.shapes
            self.C = M @ (Phi * self.modal_damping) @ Phi.T @ M
        return self.C

    def amplitudes(self, excitation: Excitation, f_hz: np.ndarray) -> np.ndarray:
        """The channel amplitudes of ``excitation``.

        Parameters
        ----------
        excitation : Excitation
            What excites the train.
        f_hz : ndarray, shape (n_f,)
            Frequencies, Hz (amplitudes may be functions of frequency).

        Returns
        -------
        ndarray, shape (..., n_f, n_inputs)
            One column per input channel (:attr:`channels`), in the train's units.
        """
        ch = self.channels
        return excitation.amplitudes(
            ch.inputs, ch.defaults, f_hz, ch.phases, self.series, self.hunting
        )

    def _load(self, excitation: Excitation):
        """``(G, G_rate)`` under the excitation's field changes (a per-mesh friction
        coefficient), through the same forward map as any other field."""
        changes = excitation.field_changes(
            [n for k, n, inp in self.channels.inputs if input_role(k, inp) == "ste"]
        )
        if not changes:
            return self.channels.G, self.G_rate
        if self.batch_shape:
            raise ParameterError("a study varies friction coefficients through its cases")
        overrides = {("element", m, f): np.float64(v) for (m, f), v in changes.items()}
        ch = build_channels(
            element_groups(self.train, overrides),
            self.system.dofs,
            {"displacement"},
            sparse=self.sparse,
        )
        G_rate, _, _ = ch.damped_by(self.damping.element, self.damping.beta)
        return ch.G, G_rate

    def response(
        self,
        frequencies=None,
        excitation: Excitation | None = None,
        *,
        method: str = "auto",
        chunk: int = 256,
        inputs: np.ndarray | None = None,
        contributions: bool = False,
        rpm=None,
    ) -> Response:
        """The frequency response to ``excitation`` (default: every mesh's own STE and
        friction) at ``frequencies`` (see :func:`frequency_grid`).

        Parameters
        ----------
        frequencies : array, (fmin, fmax, n) or None
            Hz: the frequencies themselves, or a tuple for log-spaced points, ends
            included (None: 10-20,000 Hz, 1,000 points; :func:`frequency_grid`).
        excitation : Excitation, optional
            Default: every mesh's own STE and friction.
        method : {"auto", "modal", "direct"}
            ``"auto"``: modal whenever the damping is proportional.
        chunk : int
            Frequencies per batched solve on the direct path.
        inputs : ndarray, optional
            Constant channel amplitudes, one row per case of a batch (shape
            ``(..., n_inputs)``), instead of ``excitation``.
        contributions : bool
            Also keep each input's share of every output (source contributions,
            :attr:`Response.contributions`, whose sum over inputs is ``values``); one
            train only, modal path.
        rpm : float or array, optional
            For an analysis made with ``input`` and no ``rpm``: the input speed at each
            frequency (a run-up: each order at its own speed), rpm. Where carriers
            turn, each frequency is solved with its own speed's turning-frame terms by
            the direct path; elsewhere (and at 0 rpm) as without it.

        Returns
        -------
        Response
        """
        if method not in METHODS:
            raise ParameterError(f"method must be 'auto', 'modal' or 'direct', got {method!r}")
        if method == "modal" and self.massless_damped:
            raise ParameterError(
                "method='modal' cannot carry this damping: it acts on massless DOFs, "
                "which then move with their dashpots, not statically (use method='direct' "
                "or 'auto')"
            )
        if method == "modal" and self.speed is not None:
            raise ParameterError(
                "method='modal' cannot carry a turning carrier's gyroscopic terms (they "
                "couple the modes at rest): use method='direct' or 'auto' at speed"
            )
        if method == "modal" and not self.proportional:
            raise ParameterError(
                "method='modal' needs proportional damping; this element damping is not "
                "(use method='direct' or 'auto')"
            )
        if isinstance(chunk, bool) or not isinstance(chunk, (int, np.integer)) or chunk < 1:
            raise ParameterError(f"chunk must be a positive integer, got {chunk!r}")
        f = frequency_grid(frequencies)
        speeds = None
        if rpm is not None:
            if self.speed is not None or (self.frame is None and not self._per_response):
                raise ParameterError(
                    "response(rpm=...) takes an analysis made with input= and no rpm"
                )
            speeds = np.broadcast_to(np.asarray(rpm, dtype=float), f.shape)
            if not np.all(np.isfinite(speeds)):
                raise ParameterError(f"rpm must be finite, got {rpm!r}")
            if self.frame is None or not np.any(speeds):
                speeds = None  # nothing turns: the response at rest, exactly
        w_max = np.sqrt(self.omega2.max())
        if 2 * np.pi * f.max() > 10 * w_max:
            warn(
                f"frequencies up to {f.max():g} Hz reach far beyond the highest natural "
                f"frequency ({w_max / 2 / np.pi:.4g} Hz)"
            )
        excitation = Excitation() if excitation is None else excitation
        if not isinstance(excitation, Excitation):
            raise ParameterError(f"excitation must be an Excitation, got {excitation!r}")
        if excitation.unbalance is not None:  # the bodies' 1x forces, read from the train
            named = excitation.unbalance
            for b in (named,) if isinstance(named, str) else named:
                if b in self._turning_members:
                    # in the carrier's frame the force turns at the body's speed relative
                    # to the carrier with the size of its own spin (docs/three_d.md): a
                    # frequency axis of its own 1x does not hold it
                    raise ParameterError(
                        f"frf: excitation: unbalance of {b!r}, a member of the planetary "
                        f"set of carrier {self._turning_members[b]!r}, which turns: in the "
                        "carrier's frame its force turns at its speed relative to the "
                        "carrier, not along its own 1x axis; use gt.runup, which excites it "
                        "there"
                    )
            forces = unbalance_excitation_forces(self.train, excitation)
            excitation = dataclasses.replace(excitation, force=forces, unbalance=None)
        ch, sel = self.channels, self.selection
        G, G_rate = self._load(excitation)
        if inputs is not None:
            u = np.asarray(inputs, dtype=complex)[..., None, :]  # (..., 1, n_in)
            constant = True
        else:
            constant = excitation.is_constant()
            u = self.amplitudes(excitation, f[:1] if constant else f)
        if self.batch_shape and not constant:
            raise ParameterError("batched variants take constant excitation amplitudes")
        active = np.flatnonzero(np.any(u != 0, axis=tuple(range(u.ndim - 1))))
        if not len(active) and not excitation.force:
            warn(
                f"train {self.train.name!r}: no excitation acts (every STE, friction and "
                "torque amplitude is zero): the response is zero"
            )
        u = np.broadcast_to(u[..., active], u.shape[:-2] + (len(f), len(active)))
        G, G_rate = _cols(G, active), _cols(G_rate, active)
        self._check_load(G, u, [ch.inputs[i] for i in active])
        D = _cols(_rows(ch.D, sel), active)
        D_rate = _cols(_rows(self.D_rate, sel), active)
        if excitation.force:  # forces on DOFs: unit load columns beside the channels'
            u, G, G_rate, D, D_rate = self._with_forces(excitation, f, constant, u, G, G_rate,
                                                        D, D_rate)  # fmt: skip
        use_modal = method == "modal" or (method == "auto" and self.proportional)
        if speeds is not None:
            if method == "modal":
                raise ParameterError(
                    "method='modal' cannot carry a turning carrier's gyroscopic terms: "
                    "use method='direct' or 'auto' at speed"
                )
            use_modal = False
        if use_modal and self.residual is not None:
            # massless DOFs follow their loads statically: R G u beside the modal sum
            D = _dense(D) + _dense(self.Cq) @ (self.residual @ _dense(G))
            if _nonzero(G_rate):
                D_rate = _dense(D_rate) + _dense(self.Cq) @ (self.residual @ _dense(G_rate))
        if self.batch_shape and not use_modal:
            raise ParameterError("batched variants are solved by modal superposition only")

        cases = int(np.prod(self.batch_shape, dtype=np.int64))
        require(
            16.0 * len(f) * len(self.outputs) * cases * (1 + contributions * len(active)),
            f"a response of {len(f)} frequencies by {len(self.outputs)} outputs"
            + (f" for {cases} cases" if cases > 1 else ""),
            "ask for fewer outputs (outputs=[...] in Python) or fewer frequencies (--points)",
        )
        w = 2 * np.pi * f
        if use_modal:
            self._check_bounded(f, w)
        iw = (1j * w)[:, None]
        rate = _nonzero(G_rate)
        if contributions:
            if excitation.force:
                raise ParameterError("contributions are not computed with DOF forces yet")
            if self.coupling is not None:
                raise ParameterError("contributions are not computed with housings coupled yet")
            if self.batch_shape or not use_modal:
                raise ParameterError("contributions are computed for one train on the modal path")
            H = self._transfer(G, G_rate if rate else None, D, D_rate, w)
            parts = H * u[..., None, :]  # (n_f, n_out, n_active)
            labels = [ch.inputs[i] for i in active]
            r = self._result(f, parts.sum(axis=-1), use_modal)
            r.contributions, r.inputs = parts, labels
            return r
        feed = _apply(u, D, constant=constant)
        if use_modal:
            Y = self._modal(u, G, G_rate if rate else None, constant, w, feed)
            if isinstance(Y, _BatchedSum):  # a batch of variants: the outputs when read
                if not _nonzero(D_rate) and self.coupling is None:
                    return self._deferred(f, Y)
                Y = Y.values()
        else:
            Y = self._direct(u, G, G_rate if rate else None, constant, w, chunk, speeds) + feed
        if _nonzero(D_rate):
            Y = Y + iw * _apply(u, D_rate, constant=constant)
        if self.coupling is not None:
            Y = couple(self, f, w, Y, use_modal, speeds)
        return self._result(f, Y, use_modal)

    def _with_forces(self, excitation, f, constant, u, G, G_rate, D, D_rate):
        """``u, G, G_rate, D, D_rate`` with a column per DOF force of ``excitation``
        appended (:meth:`Excitation.forces`): a unit load on its DOF, no rate term and
        no feedthrough, so that both solution paths carry it as any input."""
        if self.batch_shape:
            raise ParameterError("batched variants take no DOF forces (Excitation.force)")
        index, amp = excitation.forces(self.system.dofs, f[:1] if constant else f)
        n, k = len(self.system.dofs), len(index)
        E = np.zeros((n, k))
        E[index, np.arange(k)] = 1.0
        amp = np.broadcast_to(amp, (u.shape[-2], k))
        u = np.concatenate([u, amp.astype(complex)], axis=-1)

        def wider(A, cols):
            if _is_sparse(A):
                from scipy import sparse

                return sparse.hstack([A, sparse.csr_matrix(cols)], format="csr")
            return np.concatenate([A, cols], axis=-1)

        zero_out = np.zeros((D.shape[-2], k))
        return (u, wider(G, E), wider(G_rate, np.zeros((n, k))), wider(D, zero_out),
                wider(D_rate, zero_out))  # fmt: skip

    def _check_load(self, G: np.ndarray, u: np.ndarray, inputs: list) -> None:
        """Each input's load ``G u`` must be a finite double (an STE of 1e308 times a
        mesh stiffness is not): name the input before solving."""
        if not inputs or G.shape[-2] == 0 or u.shape[-2] == 0:
            return
        if u.strides[-2] == 0:  # the same amplitudes at every frequency: one row is all
            u = u[..., :1, :]
        with np.errstate(over="ignore", invalid="ignore"):
            top = abs(G).max(axis=0).toarray().ravel() if _is_sparse(G) else np.abs(G).max(axis=-2)
            load = top * np.abs(u).max(axis=-2)
        bad = ~np.isfinite(load).reshape(-1, load.shape[-1]).all(axis=0)
        if np.any(bad):
            kind, comp, inp = inputs[int(np.argmax(bad))]
            raise ParameterError(
                f"train {self.train.name!r}: {kind} {comp!r}: its {inp} load overflows a "
                "double (an amplitude or a coefficient near 1e308, times a stiffness): "
                "rescale the train's units"
            )

    def _check_bounded(self, f: np.ndarray, w: np.ndarray) -> None:
        """An undamped mode's receptance ``1 / (omega_r^2 - omega^2)`` is unbounded on its
        natural frequency, and a rigid-body mode's ``-1 / omega^2`` overflows at a
        vanishing one: refuse such a grid, naming the frequency, before solving."""
        tol = 4 * np.finfo(float).eps
        lam = np.broadcast_to(
            self.omega2, np.broadcast_shapes(np.shape(self.omega2), np.shape(self.modal_damping))
        )
        c = np.broadcast_to(self.modal_damping, lam.shape)
        free = np.abs(c) * w.max() <= tol * lam + 1e-150  # damping below rounding
        if not np.any(free):
            return
        lam, c = lam[free], c[free]
        if lam.size > 1:  # a study repeats them (every case's rigid-body mode): once each,
            # in order of first appearance, so the first bad one is still the one named
            pairs = np.stack([lam, c], axis=-1)
            _, first = np.unique(pairs, axis=0, return_index=True)
            first.sort()
            lam, c = lam[first], c[first]
        a = np.abs(lam[None, :] - (w**2)[:, None])  # (n_f, undamped modes)
        b = np.abs(c[None, :]) * w[:, None]
        bad = ((a <= tol * lam) | (a < 1e-150)) & ((b <= tol * lam) | (b < 1e-150))
        if not np.any(bad):
            return
        k, r = np.unravel_index(int(np.argmax(bad)), bad.shape)
        if lam[r] == 0:
            raise ParameterError(
                f"frequency {f[k]:.6g} Hz: a rigid-body mode's response 1/omega^2 overflows "
                "there; use frequencies above 1e-70 Hz"
            )
        raise ParameterError(
            f"frequency {f[k]:.6g} Hz falls on the natural frequency of an undamped mode "
            f"({np.sqrt(lam[r]) / (2 * np.pi):.6g} Hz): the response is unbounded; give "
            "that mode damping or move the grid off it"
        )

    def _overflow_cause(self) -> str:
        """What most likely made a response overflow, for its message: an argument (a
        damping ratio, an input's amplitude) before the train's own scale."""
        zeta = np.asarray(getattr(self.damping, "zeta", 0.0), dtype=float)
        if isinstance(self.damping, ModalDamping) and zeta.size and np.max(zeta) > 1e3:
            return (
                f"damping = {float(np.max(zeta))!r} (a modal damping ratio) is beyond any "
                "physical damping and overflows double precision; give a ratio well below 1"
            )
        amplitudes = np.abs(np.asarray(self.channels.defaults, dtype=float))
        amplitudes = amplitudes.reshape(-1, amplitudes.shape[-1]) if amplitudes.size else None
        if amplitudes is not None and np.max(amplitudes) > 1e100:
            j = int(np.argmax(amplitudes.max(axis=0)))
            kind, comp, inp = self.channels.inputs[j]
            return (
                f"{kind} {comp!r}: {inp} = {float(amplitudes[:, j].max())!r} overflows double "
                "precision in the response; give it in the train's units (an amplitude of "
                "that size is no excitation)"
            )
        return "the train's values overflow double precision there; rescale its units"

    def _result(self, f, Y, use_modal: bool) -> Response:
        self._check_finite(f, Y)
        outputs = self.outputs if self.coupling is None else self.outputs[: self.coupling.n_user]
        info, units = self._info(use_modal), self.train.units
        return Response(f, list(outputs), np.ascontiguousarray(Y), info, self.lines, units)

    def _check_finite(self, f, Y) -> None:
        # a last guard: no result carries NaN or inf unannounced (a sum is finite only
        # if every term is, and costs a tenth of an element-wise test)
        if not np.isfinite(np.sum(Y)) and not (finite := np.isfinite(Y)).all():
            idx = np.unravel_index(int(np.argmin(finite)), Y.shape)
            raise GearTrainError(
                f"train {self.train.name!r}: the response at {f[idx[-2]]:.6g} Hz "
                f"({' '.join(str(p) for p in self.outputs[idx[-1]] if p)}) is not finite: "
                f"{self._overflow_cause()}"
            )

    def _deferred(self, f, batched: _BatchedSum) -> Response:
        """The response of a batch of variants, its outputs computed when first read
        (and checked as :meth:`_result` checks them); the magnitudes of its vector
        outputs, while they are not, straight from the modal sum (a study's reduce that
        asks for bearing-force magnitudes only never forms the complex outputs). A
        magnitude that is not finite, or overflows, is left to the outputs' own path,
        which names the frequency and output or takes the scaled one."""

        def values():
            Y = batched.values()
            self._check_finite(f, Y)
            return Y

        def magnitudes(first, second, each):
            out, total = batched.magnitudes(first, second, each)
            if not np.isfinite(np.sum(total)) and not np.isfinite(total).all():
                return None
            return out, total

        info, units = self._info(True), self.train.units
        return deferred_response(f, list(self.outputs), values, magnitudes, info, self.lines, units)

    def _info(self, use_modal: bool) -> dict:
        info = {
            "train": self.train.name,
            "damping": repr(self.damping),
            "method": "modal" if use_modal else "direct",
        }
        if self.speed is not None:
            info["input"], info["rpm"] = self.speed[0], self.speed[1]
        if isinstance(self.damping, ElementDamping) and not np.any(self.system.C):
            info["note"] = "element damping requested but no element carries damping"
        return info

    def _transfer(self, G, G_rate, D, D_rate, w) -> np.ndarray:
        """``H[f, output, input]``: each output per unit amplitude of each input, by
        modal superposition (``y = H u``)."""
        lam, Phi = self.omega2, self.shapes
        G, D, D_rate = _dense(G), _dense(D), _dense(D_rate)
        G_rate = None if G_rate is None else _dense(G_rate)
        iw = (1j * w)[:, None, None]
        h = 1.0 / (lam - (w**2)[:, None] + 1j * w[:, None] * self.modal_damping)  # (n_f, m)
        load = Phi.T @ G  # (m, k)
        H = np.einsum("or,fr,rk->fok", self.CqPhi, h, load)
        if G_rate is not None:
            H = H + iw * np.einsum("or,fr,rk->fok", self.CqPhi, h, Phi.T @ G_rate)
        if self.CvPhi is not None:
            eta = h[:, :, None] * load[None]
            if G_rate is not None:
                eta = eta + iw * h[:, :, None] * (Phi.T @ G_rate)[None]
            H = H + iw * np.einsum("or,frk->fok", self.CvPhi, eta)
        return H + D[None] + iw * D_rate[None]

    def _sparse_split(self):
        """``(dense modes, their output rows, few-output modes, their sparse weights)``
        when splitting the modal sum between few-output modes and the rest saves at
        least half its work, else None (small trains keep the one dense product)."""
        o, m = self.CqPhi.shape
        if o * m < SPLIT_MIN:
            return None
        few = np.count_nonzero(self.CqPhi, axis=0) <= SPARSE_MODE_OUTPUTS
        dense = np.flatnonzero(~few)
        rows = np.flatnonzero(np.count_nonzero(self.CqPhi[:, dense], axis=1))
        if 2 * len(dense) * len(rows) > o * m:
            return None
        from scipy import sparse

        S = sparse.csr_matrix(self.CqPhi[:, few]) if few.any() else None
        return dense, rows, np.flatnonzero(few), S

    def _modal(self, u, G, G_rate, constant, w, feedthrough):
        lam, Phi = self.omega2, self.shapes
        iw = (1j * w)[:, None]
        if constant and G_rate is None and self.CvPhi is None:
            # fixed amplitudes, no rate terms: every output is a weighted sum of the
            # modal receptances, y = sum_r h_r(w) W_r + d, done in one real product
            fm = _apply(u, np.swapaxes(Phi, -1, -2), G, constant=True)[..., 0, :]
            split = None if self.batch_shape else self._sparse_split()
            if self.batch_shape:  # a study: the sparse real sum, for real weights
                Y = _batched_modal_sum(
                    lam, self.modal_damping, w, fm, self.CqPhi, feedthrough[..., 0, :]
                )
                if Y is not None:
                    return Y
            if split is None:
                return _sliced_modal_sum(
                    lam, self.modal_damping, w, fm, self.CqPhi, feedthrough[..., 0, :]
                )
            # modes of many small blocks (each gear's OLOA motion on its bearing) touch
            # a few outputs each: summed sparsely; the large blocks' modes densely, over
            # the outputs they reach
            dense, rows, few, S = split
            Y = np.array(np.broadcast_to(feedthrough[0], (len(w), len(self.outputs))))
            if len(dense):
                sub = self.CqPhi[np.ix_(rows, dense)]
                Y[:, rows] += _sliced_modal_sum(
                    lam[dense], self.modal_damping[dense], w, fm[dense], sub, 0.0
                )
            if S is not None:
                h = 1.0 / (lam[few] - (w**2)[:, None] + 1j * w[:, None] * self.modal_damping[few])
                Y += (S @ (h * fm[few]).T).T
            return Y
        h = 1.0 / (lam - (w**2)[:, None] + iw * self.modal_damping)  # (n_f, n_modes)
        eta = _apply(u, Phi.T, G, constant=constant) * h
        if G_rate is not None:
            eta = eta + iw * _apply(u, Phi.T, G_rate, constant=constant) * h
        Y = _cmatmul(eta, self.CqPhi)
        if self.CvPhi is not None:
            Y = Y + iw * _cmatmul(eta, self.CvPhi)
        return Y + feedthrough

    def _direct(self, u, G, G_rate, constant, w, chunk, speeds=None):

        M, K, C = self.system.M, self.system.K, self._damping_matrix()
        if self.speed is not None:  # in the carriers' turning frame
            K, C = self.speed[2], C + self.speed[3]
        turning = None  # per-frequency speeds: their G and K_Omega
        if speeds is not None:
            turning = (speeds * RAD_PER_RPM, self.frame.G, self.frame.K_Omega)
        iw = (1j * w)[:, None]
        F = _apply(u, G, constant=constant)
        if G_rate is not None:
            F = F + iw * _apply(u, G_rate, constant=constant)
        T1 = None if self.system.reduction is None else self.system.reduction.T1
        if T1 is not None:  # solved on the coordinates the rigid connections leave
            if self._constrained is None:  # once per analysis, not per response
                self._constrained = tuple(T1.T @ X @ T1 for X in (M, K, C))
            M, K, C = self._constrained
            F = F @ T1
            if turning is not None:
                turning = (turning[0], T1.T @ turning[1] @ T1, T1.T @ turning[2] @ T1)
        Y = np.empty((len(w), len(self.outputs)), dtype=complex)
        # frequencies per solve bounded by memory too: each holds a complex N x N
        # matrix and its LU factors
        chunk = max(1, min(chunk, int(DIRECT_BYTES // (48 * float(K.shape[-1]) ** 2))))
        for s in range(0, len(w), chunk):
            ws = w[s : s + chunk, None, None]
            A = K - ws**2 * M + 1j * ws * C
            if turning is not None:
                wc = turning[0][s : s + chunk, None, None]
                A = A - wc**2 * turning[2] + 1j * ws * wc * turning[1]
            try:
                q = np.linalg.solve(A, F[s : s + chunk, :, None])[..., 0]
            except np.linalg.LinAlgError:
                raise ParameterError(
                    f"the dynamic stiffness K - omega^2 M + i omega C is singular between "
                    f"{w[s] / 2 / np.pi:.6g} and {w[s : s + chunk][-1] / 2 / np.pi:.6g} Hz "
                    "(an undamped resonance, or a rigid-body mode at a vanishing "
                    "frequency): add damping or move the grid"
                ) from None
            if T1 is not None:
                q = q @ T1.T
            Y[s : s + chunk] = _cmatmul(q, self.Cq)
            if self.Cv is not None:
                Y[s : s + chunk] += iw[s : s + chunk] * _cmatmul(q, self.Cv)
        return Y


def frf(
    train,
    frequencies=None,
    *,
    damping: Any = 0.01,
    excitation: Excitation | None = None,
    outputs: Iterable[str] | None = None,
    method: str = "auto",
    rigid_tol: float = RIGID_TOL,
    chunk: int = 256,
    input: str | None = None,
    rpm: float | None = None,
) -> Response:
    """Frequency response of ``train`` to its harmonic excitation.

    One call of :class:`HarmonicAnalysis` followed by its ``response``.

    Parameters
    ----------
    train : GearTrain
    frequencies : array, (fmin, fmax, n) or None
        Hz; a tuple or None gives log-spaced points, ends included (None: 10-20,000 Hz,
        1,000 points).
    damping : float, ModalDamping, RayleighDamping, ElementDamping or "element"
        A bare number is a modal damping ratio for every flexible mode.
    excitation : Excitation, optional
        Defaults to every mesh's own STE and friction (``F_f = mu k_m epsilon``).
    outputs : list of str, optional
        Kinds (``"bearing_force"``) or ``"kind:component"`` (``"mesh_force:p1-g1"``,
        ``"displacement:p1.x"``); default every output.
    method : {"auto", "modal", "direct"}
        ``"auto"`` takes the modal path whenever the damping is proportional.
    rigid_tol : float, optional
        A flexible mode whose ``omega^2`` is below this fraction of the largest is
        reported with a warning (rigid-body modes are counted from the elements'
        deflections); default 1e-24.
    chunk : int, optional
        Frequencies per batched solve on the direct path (memory against speed);
        default 256.
    input, rpm : str and float, optional
        The response at that input speed, with the gyroscopic and centripetal terms of
        every planetary carrier that turns (:class:`HarmonicAnalysis`); at ``rpm = 0``
        exactly the response at rest.

    Returns
    -------
    Response

    Examples
    --------
    >>> import geartrain as gt
    >>> r = gt.frf(gt.models.model_a(), (10, 20000, 200))
    >>> r.mesh_force("p1-g1").shape
    (200,)
    """
    if method not in METHODS:
        raise ParameterError(f"method must be 'auto', 'modal' or 'direct', got {method!r}")
    f = frequency_grid(frequencies)  # reject a bad grid before any numerics
    analysis = HarmonicAnalysis(
        train, damping=damping, outputs=outputs, rigid_tol=rigid_tol, input=input, rpm=rpm
    )
    n = len(analysis.system.dofs)
    stage(
        "frf",
        f"{len(f)} frequencies by {len(analysis.outputs)} outputs",
        # the modal sum is frequencies x modes x outputs; a direct solve, N^3 each
        float(len(f)) * n * max(len(analysis.outputs), n if method == "direct" else 1),
    )
    return analysis.response(f, excitation, method=method, chunk=chunk)


def _check_speed(train, input, rpm):
    """``(input, rpm)`` checked (``rpm`` None: speeds per response), or None when
    neither is given."""
    if input is None and rpm is None:
        return None
    if input is None:
        raise ParameterError(
            "forced response at speed: give both input (the body driven) and rpm, got "
            f"input={input!r}, rpm={rpm!r}"
        )

    if not isinstance(input, str) or input not in train.bodies:
        raise TopologyError(
            f"forced response at speed: train {train.name!r}: unknown input body {input!r}"
        )
    if rpm is None:
        return input, None
    return input, check_rpm("forced response at speed", rpm, single=True, minimum=None)
