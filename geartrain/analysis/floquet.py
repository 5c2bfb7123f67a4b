"""Floquet multipliers of a train whose element stiffness varies periodically.

The equation of motion of :mod:`geartrain.numeric.parametric`, without its inputs,
``M q'' + C q' + K(t) q = 0`` with ``K(t) = K_0 + sum_e rho_e(f_e t) K_e``, is written in
the mass-normalised modes ``Phi`` of the mean system (``K = K_0 + sum_e K_e``):

**Rigid-body modes.** A rigid-body mode ``r`` of the mean system strains no element
(``r^T K r = 0`` with every ``K_e`` and ``K_0`` positive semi-definite), so
``K(t) r = 0`` at every instant. Its coordinate ``a`` then enters the equations only
through its velocity ``a'``: the position is dropped from the state (it would give a
multiplier 1 with a Jordan block, a drift, not an instability). Its velocity is kept
only where the damping couples it to the flexible modes (``C r != 0``); where it does
not, the velocity is constant and uncoupled and is dropped too. So the state is
``z = [eta, v, eta']``: the flexible modal coordinates, the damped rigid velocities and
the flexible modal velocities, and ``z' = A(t) z`` with::

    A = [[0, 0, I], [0, -C_rr, -C_rf], [-Omega(t), -C_fr, -C_ff]]

``Omega(t) = Phi_f^T K(t) Phi_f``, ``C_.. = Psi^T C Psi`` on ``Psi = [R_c, Phi_f]``.
Every multiplier of this state is one of the full system's; the full system has, in
addition, a multiplier 1 (twice, a Jordan block) for every rigid-body mode.

**Spinning rotors (3-D).** With a gyroscopic term ``Omega G`` (per unit input speed
``G``, :func:`modal_system`'s ``G``) the damping block is ``C_w + Omega G_w``, ``G_w =
Psi^T G Psi``, and the rigid velocities kept are those ``C`` or ``G`` couples. The
generators then change with the speed: :func:`floquet` solves each speed on its own
(:meth:`ModalSystem.at_speed`), every flexible mode kept (docs/three_d.md, *Stability
with spinning rotors*).

**Common period.** Element ``e`` makes ``m_e`` whole cycles in the common period ``T``:
the elements' cycles per revolution of the input are turned into rationals
(:func:`common_period`), and ``T = 1 / f_0`` with ``f_e = m_e f_0``. Ratios that are
not a fraction with a denominator of at most ``max_cycles`` (to a relative ``1e-9``)
are refused as incommensurate.

**Monodromy.** ``Phi(T)``, the state transition over one period, as a product of
matrix exponentials ``exp(c_k T B_k)`` of generators ``B_k`` that do not depend on the
speed (only ``T`` does). Each is evaluated for every speed at once from one
eigen-decomposition ``B_k = V diag(lambda) V^-1`` (``exp(c T B) = V diag(exp(c T
lambda)) V^-1``); a generator whose eigenvector matrix has a condition number above
:data:`MAX_COND` (near-defective) is exponentiated by :func:`scipy.linalg.expm` instead.

* Piecewise-constant stiffness (every varying element rectangular): ``B_k`` is
  ``A`` on each interval of the common period between two switches of any element,
  ``c_k`` its length in periods; the product is exact (no integration).
* Smooth stiffness (Fourier, table): the fourth-order commutator-free Magnus method
  (Blanes & Moan 2006) on ``N`` equal steps, two exponentials a step of ``A`` at the
  Gauss points, ``exp(h (a_1 A_1 + a_2 A_2)) exp(h (a_2 A_1 + a_1 A_2))``,
  ``a_{1,2} = 1/4 -+ sqrt(3)/6``. Accuracy check: ``N`` is doubled until the largest
  multiplier modulus changes by less than ``tol`` at every speed; the change is reported
  as the accuracy (:attr:`Floquet.accuracy`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import scipy.linalg

from geartrain.analysis.damping import ElementDamping, ModalDamping, resolve
from geartrain.analysis.modes import solve_modes
from geartrain.errors import GearTrainError, ParameterError, ResourceError, warn
from geartrain.numeric.parametric import cycles_per_revolution
from geartrain.numeric.spin import spinning_gyroscopic
from geartrain.quantities.memory import require
from geartrain.quantities.progress import stage

#: Eigenvector matrices better conditioned than this give the exponentials directly.
MAX_COND = 1e8

#: Cycle ratios are rationals to this relative accuracy.
RATIO_RTOL = 1e-9

#: Most whole cycles of one element in the common period (default).
MAX_CYCLES = 200

#: Smooth stiffness: the accuracy asked of the largest multiplier modulus (default).
SMOOTH_TOL = 1e-7

#: Smooth stiffness: the most Magnus steps per common period.
MAX_STEPS = 8192

#: A multiplier modulus above 1 + this is unstable.
UNSTABLE_TOL = 1e-6

A1, A2 = 0.25 - math.sqrt(3) / 6, 0.25 + math.sqrt(3) / 6
G1, G2 = 0.5 - math.sqrt(3) / 6, 0.5 + math.sqrt(3) / 6


@dataclass
class ModalSystem:
    """The parametric system in the mean system's modes (see the module docstring).

    Attributes
    ----------
    omega2 : ndarray (n,)
        Every mode's ``omega^2`` of the mean system, ascending (rigid-body modes 0).
    flexible : ndarray of int
        Indices of the flexible modes (their mode numbers are ``index + 1``).
    Phi : ndarray (n, n_f)
        The flexible modes, mass-normalised, in the reduced coordinates.
    W0 : ndarray (n_f, n_f)
        ``Phi^T K_0 Phi``.
    We : ndarray (n_elements, n_f, n_f)
        ``Phi^T K_e Phi`` of each varying element.
    Cw : ndarray (n_w, n_w)
        The damping on the velocities ``[v, eta']``.
    n_rigid_velocities : int
        Damped rigid-body velocities kept in the state.
    mu : ndarray (n_f,)
        Each flexible mode's decay rate ``zeta omega = (Phi^T C Phi)_mm / 2``.
    Gw : ndarray (n_w, n_w) or None
        A 3-D train's spinning rotors: ``Psi^T G Psi`` on the velocities, per unit input
        speed (rad/s), so that the velocity block at input speed ``Omega`` is ``-(Cw +
        Omega Gw)`` (:meth:`at_speed`); None where nothing spins.
    """

    omega2: np.ndarray
    flexible: np.ndarray
    Phi: np.ndarray
    W0: np.ndarray
    We: np.ndarray
    Cw: np.ndarray
    n_rigid_velocities: int
    mu: np.ndarray
    Gw: np.ndarray | None = None

    def at_speed(self, omega: float) -> ModalSystem:
        """The system at input speed ``omega`` (rad/s): its gyroscopic term joined to
        the damping (``Cw + omega Gw``; ``G`` is skew, so the decay rates ``mu`` stay).

        Parameters
        ----------
        omega : float
            The input body's speed, rad/s (``G`` is per unit input speed).

        Returns
        -------
        ModalSystem
            Without a speed-dependent part (``Gw`` None).
        """
        if self.Gw is None:
            return self
        return dataclasses.replace(self, Cw=self.Cw + omega * self.Gw, Gw=None)

    @property
    def n_flexible(self) -> int:
        return len(self.flexible)

    @property
    def size(self) -> int:
        """State dimension."""
        return 2 * self.n_flexible + self.n_rigid_velocities

    @property
    def omega(self) -> np.ndarray:
        """The flexible modes' natural frequencies, rad/s."""
        return np.sqrt(self.omega2[self.flexible])

    def generator(self, rho: np.ndarray) -> np.ndarray:
        """``A`` at the elements' relative stiffness ``rho``.

        Parameters
        ----------
        rho : ndarray (..., n_elements)

        Returns
        -------
        ndarray (..., size, size)
        """
        rho = np.asarray(rho, dtype=float)
        nf, nw = self.n_flexible, self.n_flexible + self.n_rigid_velocities
        Om = self.W0 + np.einsum("...e,eij->...ij", rho, self.We)
        A = np.zeros(rho.shape[:-1] + (nf + nw, nf + nw))
        A[..., :nf, nf + self.n_rigid_velocities :] = np.eye(nf)
        A[..., nf + self.n_rigid_velocities :, :nf] = -Om
        A[..., nf:, nf:] = -self.Cw
        return A


def modal_system(P, damping: float | None = None, G=None) -> ModalSystem:
    """The :class:`ModalSystem` of a :class:`~geartrain.numeric.parametric.Parametric`.

    Parameters
    ----------
    P : Parametric
    damping : float, optional
        A modal damping ratio ``Z`` of every flexible mode of the mean system,
        ``C = M Phi diag(2 Z omega) Phi^T M`` (rigid-body modes undamped); None: the
        train's element damping ``P.C``.
    G : ndarray (n, n), optional
        A 3-D train's gyroscopic matrix per unit input speed in ``P``'s coordinates
        (:func:`geartrain.numeric.spin.spinning_gyroscopic`); the rigid-body velocities
        it couples to the flexible modes are kept in the state, as the damped ones.

    Returns
    -------
    ModalSystem
    """
    if G is not None:
        return _gyroscopic_system(P, damping, G)

    lam, flex, Phi, R, W0, We = _modal_basis(P)
    if damping is not None:
        Cw = np.diag(2 * damping * np.sqrt(lam[flex]))
        Rc = R[:, :0]
    else:
        C = P.C
        if R.shape[1]:
            # the rigid velocities the damping acts on: C r = 0 <=> r^T C r = 0 (C >= 0),
            # to round-off relative to the modal damping
            d, U = np.linalg.eigh(R.T @ C @ R)
            ref = max(float(np.abs(Phi.T @ C @ Phi).max(initial=0.0)), float(d.max(initial=0.0)))
            Rc = R @ U[:, d > 1e-10 * ref] if ref > 0 else R[:, :0]
        else:
            Rc = R
        Psi = np.hstack([Rc, Phi])
        Cw = Psi.T @ C @ Psi
    nf = len(flex)
    mu = np.diag(Cw)[Cw.shape[0] - nf :] / 2
    return ModalSystem(lam, flex, Phi, W0, We, Cw, Rc.shape[1], mu)


def _modal_basis(P):
    """``(lam, flex, Phi, R, W0, We)``: the mean system's modes, the flexible ones'
    indices and shapes, the rigid shapes, and the mean and elements' stiffness in the
    flexible modes (the Floquet state's basis, with or without gyroscopic terms)."""
    lam, shapes, rigid = solve_modes(P.M, P.K)
    flex = np.flatnonzero(~rigid)
    Phi = shapes[:, flex]
    W0 = Phi.T @ P.K0 @ Phi
    We = np.array([Phi.T @ e.K @ Phi for e in P.elements]).reshape(-1, len(flex), len(flex))
    return lam, flex, Phi, shapes[:, rigid], W0, We


def _acting(R: np.ndarray, X: np.ndarray, ref: float) -> np.ndarray:
    """An orthonormal basis (in the rigid modes' coordinates) of the rigid-body motions
    ``R`` on which ``X`` acts (``X R u != 0``), to round-off relative to ``ref``."""
    if not R.shape[1] or ref == 0.0:
        return np.zeros((R.shape[1], 0))
    XR = X @ R
    d, U = np.linalg.eigh(XR.T @ XR)
    return U[:, d > (1e-10 * ref) ** 2]


def _gyroscopic_system(P, damping, G) -> ModalSystem:
    """:func:`modal_system` with a spinning rotor's ``G`` (per unit input speed).

    The state is that of the module docstring with ``C + Omega G`` for ``C``: the rigid
    modes kept are those either acts on (a rigid-body mode neither touches has a
    constant, uncoupled velocity, as without ``G``); ``Cw`` and ``Gw`` are their
    projections on ``Psi = [R_c, Phi]``.
    """
    lam, flex, Phi, R, W0, We = _modal_basis(P)
    G = np.asarray(G, dtype=float)
    C = None if damping is not None else P.C
    parts = [_acting(R, G, float(np.abs(Phi.T @ G @ Phi).max(initial=0.0)))]
    if C is not None:
        parts.append(_acting(R, C, float(np.abs(Phi.T @ C @ Phi).max(initial=0.0))))
    U = np.hstack(parts)
    if U.shape[1]:
        # the union of the two spans, orthonormal (R is mass-normalised, so R U is too)
        u, sv, _ = np.linalg.svd(U, full_matrices=False)
        U = u[:, sv > 1e-8 * sv.max()]
    Rc = R @ U
    Psi = np.hstack([Rc, Phi])
    nr, nf = Rc.shape[1], len(flex)
    if C is None:
        Cw = np.zeros((nr + nf, nr + nf))
        Cw[nr:, nr:] = np.diag(2 * damping * np.sqrt(lam[flex]))
    else:
        Cw = Psi.T @ C @ Psi
    Gw = Psi.T @ G @ Psi
    Gw = (Gw - Gw.T) / 2
    mu = np.diag(Cw)[nr:] / 2
    return ModalSystem(lam, flex, Phi, W0, We, Cw, nr, mu, Gw)


@dataclass(frozen=True)
class Period:
    """The common period of the varying elements.

    Attributes
    ----------
    cycles : ndarray of int (n_elements,)
        ``m_e``: whole cycles of each element in one period.
    per_revolution : float
        Periods per revolution of the input: ``f_0 = per_revolution * rpm / 60``.
    """

    cycles: np.ndarray
    per_revolution: float


def common_period(cpr, names, max_cycles: int = MAX_CYCLES) -> Period:
    """The common period of elements with ``cpr`` cycles per input revolution.

    Parameters
    ----------
    cpr : array_like (n_elements,)
        Cycles per revolution of the input, each > 0.
    names : list of str
        The elements, for messages.
    max_cycles : int
        The most cycles of one element in the period.

    Returns
    -------
    Period

    Raises
    ------
    ParameterError
        Incommensurate cycles (no common period of at most ``max_cycles`` cycles),
        naming the elements.
    """
    cpr = np.asarray(cpr, dtype=float)
    for p, name in zip(cpr, names):
        if not p > 0:
            raise ParameterError(
                f"{name!r}: its mesh frequency is 0 at every input speed (it does not turn "
                "relative to its line of centres): it cannot vary in time"
            )
    ratios = []
    for p, name in zip(cpr, names):
        r = Fraction(float(p / cpr[0])).limit_denominator(max_cycles)
        if abs(float(r) - p / cpr[0]) > RATIO_RTOL * p / cpr[0]:
            raise ParameterError(
                f"{name!r} and {names[0]!r}: their mesh frequencies ({p:.12g} and "
                f"{cpr[0]:.12g} per input revolution) are incommensurate: no common period "
                f"holds at most {max_cycles} cycles of each (max_cycles)"
            )
        ratios.append(r)
    N = math.lcm(*(r.denominator for r in ratios))
    cycles = np.array([int(r * N) for r in ratios])
    if cycles.max() > max_cycles:
        i = int(cycles.argmax())
        raise ParameterError(
            f"{names[i]!r}: the varying elements' mesh frequencies are incommensurate within "
            f"max_cycles = {max_cycles}: their common period holds {cycles[i]} of its cycles"
        )
    return Period(cycles, float(cpr[0] / N))


def switch_pieces(P, period: Period):
    """The constant pieces of a piecewise-constant stiffness over the common period.

    Parameters
    ----------
    P : Parametric
    period : Period

    Returns
    -------
    (ndarray (n_pieces,), ndarray (n_pieces, n_elements)) or None
        Each piece's length in periods and every element's ``rho`` on it; None if an
        element's stiffness is not piecewise constant.
    """
    edges = [np.array([0.0, 1.0])]
    for e, m in zip(P.elements, period.cycles):
        pieces = e.variation.pieces()
        if pieces is None:
            return None
        own = np.cumsum([0.0] + [d for d, _ in pieces])
        edges.extend((k + own) / m for k in range(m))
    s = np.unique(np.clip(np.concatenate(edges), 0.0, 1.0))
    s = s[np.concatenate([[True], np.diff(s) > 1e-13])]
    s[-1] = 1.0
    mid = (s[:-1] + s[1:]) / 2
    return np.diff(s), P.relative(mid[:, None] * period.cycles[None, :])


def _exponentials(B: np.ndarray):
    """``(V, lambda, V^-1, ok)`` of generators ``B (..., d, d)``; ``ok`` False where V is
    near-singular (those are exponentiated by expm)."""
    lam, V = np.linalg.eig(B)
    ok = np.linalg.cond(V) < MAX_COND
    Vi = np.zeros_like(V)
    Vi[ok] = np.linalg.inv(V[ok])
    return V, lam, Vi, ok


def monodromy(B: np.ndarray, c: np.ndarray, T: np.ndarray) -> np.ndarray:
    """``prod_k exp(c_k T B_k)`` (``k = 0`` applied first) for every period ``T``.

    With ``B_k = V_k diag(lambda_k) V_k^-1`` the product is
    ``V_K E_K W_K ... E_2 W_2 E_1 V_1^-1``, ``E_k = diag(exp(c_k T lambda_k))`` and
    ``W_k = V_k^-1 V_{k-1}``: the ``W_k`` do not depend on the speed, so each step is
    one matrix product over all speeds at once and a diagonal scaling.

    Parameters
    ----------
    B : ndarray (V, K, d, d)
        Generators of ``V`` variants (their order over the period).
    c : ndarray (V, K) or (K,)
        Each generator's share of the period (0 for padding).
    T : ndarray (S,)
        Periods, s.

    Returns
    -------
    ndarray (V, S, d, d), real
    """
    nv, K, d, _ = B.shape
    S = len(T)
    c = np.broadcast_to(c, (nv, K))
    V, lam, Vi, ok = _exponentials(B)
    out = np.empty((nv, S, d, d))
    good = ok.all(axis=1)
    if good.any():
        g = np.flatnonzero(good)
        E = np.exp(lam[g][:, :, None, :] * (c[g][:, :, None] * T)[..., None])  # (v, K, S, d)
        X = E[:, 0, :, :, None] * Vi[g, 0][:, None]  # (v, S, d, d)
        for k in range(1, K):
            W = Vi[g, k] @ V[g, k - 1]  # (v, d, d)
            X = np.einsum("vij,vsjl->vsil", W, X, optimize=True)
            X *= E[:, k, :, :, None]
        out[g] = np.einsum("vij,vsjl->vsil", V[g, K - 1], X, optimize=True).real
    for v in np.flatnonzero(~good):
        # a near-defective generator: exponentials one by one (expm where needed)
        Phi = np.broadcast_to(np.eye(d), (S, d, d)).astype(complex)
        for k in range(K):
            t = c[v, k] * T
            if ok[v, k]:
                e = np.exp(lam[v, k][None, :] * t[:, None])
                step = V[v, k] @ (e[:, :, None] * Vi[v, k])
            else:
                step = scipy.linalg.expm(B[v, k] * t[:, None, None])
            Phi = step @ Phi
        out[v] = Phi.real
    return out


@dataclass
class Floquet:
    """Floquet multipliers of the variants and speeds of one computation.

    Attributes
    ----------
    monodromy : ndarray (V, S, size, size)
        The state transition over one period, in the state ``[eta, v, eta']``.
    multipliers : ndarray of complex (V, S, size)
        Its eigenvalues, sorted by modulus, largest first.
    method : str
        ``"exact product"`` or ``"commutator-free Magnus 4"``.
    steps : int
        Pieces (exact) or Magnus steps per period.
    accuracy : float
        0 for the exact product; for the smooth stiffness the last change of the largest
        multiplier modulus on doubling the steps.
    """

    monodromy: np.ndarray
    multipliers: np.ndarray
    method: str
    steps: int
    accuracy: float

    @property
    def max_modulus(self) -> np.ndarray:
        return np.abs(self.multipliers[..., 0])

    def vector(self, index) -> np.ndarray:
        """The eigenvector of the largest multiplier of monodromy ``index`` (a (variant,
        speed) pair)."""
        w, v = np.linalg.eig(self.monodromy[index])
        return v[:, int(np.argmax(np.abs(w)))]


def _sorted_multipliers(Phi: np.ndarray) -> np.ndarray:
    if not np.all(np.isfinite(Phi)):
        # the state transition overflowed: a damping, a stiffness or a speed so large
        # that exp(T lambda) leaves the floating-point range; the caller names which
        raise ParameterError(
            "stability: the state transition over a period is not finite (it overflows "
            "the floating-point range)"
        )
    try:
        w = np.linalg.eigvals(Phi)
    except np.linalg.LinAlgError:
        raise ParameterError(
            "stability: the multipliers of the state transition over a period cannot be "
            "found (its eigenvalues do not converge: entries beyond the floating-point range)"
        ) from None
    return np.take_along_axis(w, np.argsort(-np.abs(w), axis=-1), -1)


def _require(variants: int, K: int, S: int, d: int, what: str) -> None:
    """Refuse before allocating a monodromy product that would not fit in memory: the
    exponentials (variants x K x S x d, complex) and three (S, d, d) complex products."""

    nbytes = 16.0 * variants * (K * S * d + K * d * d * 3 + 3 * S * d * d)
    require(
        nbytes,
        f"stability: {S} speeds x {what} ({d} states)",
        "ask for fewer speeds (rpm points) or a coarser stiffness shape",
    )


def floquet(
    systems: list[ModalSystem],
    P_list: list,
    period: Period,
    speeds_rpm: np.ndarray,
    tol: float = SMOOTH_TOL,
    max_steps: int = MAX_STEPS,
) -> Floquet:
    """Floquet multipliers of each variant (``systems[i]`` of ``P_list[i]``) at every speed.

    Parameters
    ----------
    systems : list of ModalSystem
        One per variant, all of one state size.
    P_list : list of Parametric
        The variants' stiffness variations (the same elements in each).
    period : Period
    speeds_rpm : ndarray (S,)
        Input speeds, each > 0.
    tol : float
        Smooth stiffness: the accuracy asked of the largest multiplier modulus.
    max_steps : int
        Smooth stiffness: the most Magnus steps per period.

    Returns
    -------
    Floquet

    Raises
    ------
    ResourceError
        A smooth stiffness whose multipliers do not settle to ``tol`` within
        ``max_steps`` steps.
    """

    if any(ms.Gw is not None for ms in systems):
        return _at_each_speed(systems, P_list, period, speeds_rpm, tol, max_steps)
    T = 60.0 / (period.per_revolution * np.asarray(speeds_rpm, dtype=float))
    pieces = [switch_pieces(P, period) for P in P_list]
    if all(p is not None for p in pieces):
        K = max(len(c) for c, _ in pieces)
        d = systems[0].size
        _require(len(systems), K, len(T), d, "exact product")
        stage(
            "stability",
            f"exact product of {K} pieces at {len(T)} speeds",
            work=2.0 * K * len(T) * len(systems) * d**3,
        )
        c = np.zeros((len(pieces), K))
        B = np.zeros((len(pieces), K, systems[0].size, systems[0].size))
        for i, ((ci, rho), ms) in enumerate(zip(pieces, systems)):
            c[i, : len(ci)] = ci
            B[i, : len(ci)] = ms.generator(rho)
            B[i, len(ci) :] = 0.0
        Phi = monodromy(B, c, T)
        return Floquet(Phi, _sorted_multipliers(Phi), "exact product", K, 0.0)
    m_max = int(period.cycles.max())
    harmonics = max(_resolution(P) for P in P_list)
    n = max(16, 8 * harmonics * m_max)
    if 2 * n > max_steps:  # two passes are needed to check the accuracy: refuse now
        raise ResourceError(
            f"stability: the smooth stiffness ({harmonics} harmonics, {m_max} cycles per "
            f"period) needs {n} Magnus steps per period and twice that to check them, more "
            f"than max_steps = {max_steps}; use fewer Fourier terms or table samples, or "
            "raise max_steps"
        )
    prev = None
    passes = 0
    while True:
        passes += 1
        d = systems[0].size
        _require(len(systems), 2 * n, len(T), d, f"{n} Magnus steps per period")
        stage(
            "stability",
            f"Magnus pass {passes}: {n} steps per period at {len(T)} speeds",
            work=2.0 * n * len(T) * len(systems) * d**3,
        )
        Phi = _magnus(systems, P_list, period, T, n)
        w = _sorted_multipliers(Phi)
        top = np.abs(w[..., 0])
        if prev is not None:
            change = float(np.max(np.abs(top - prev)))
            if change < tol:
                return Floquet(Phi, w, "commutator-free Magnus 4", n, change)
            if 2 * n > max_steps:
                raise ResourceError(
                    f"stability: the multipliers of the smooth stiffness did not settle to "
                    f"{tol:g} within {n} steps per period (last change {change:.3g}); "
                    "raise max_steps or tol, or narrow the speeds"
                )
        prev, n = top, 2 * n


def _at_each_speed(systems, P_list, period, speeds_rpm, tol, max_steps) -> Floquet:
    """:func:`floquet` of systems with a gyroscopic term: ``Omega G`` changes the
    generators with the speed, so one eigendecomposition no longer serves every speed;
    each speed is its own computation (its systems at that speed, :meth:`ModalSystem.
    at_speed`), and the results are joined along the speed axis. The smooth stiffness's
    accuracy check runs at each speed; the steps and the accuracy reported are the
    largest."""
    parts = []
    for n in np.asarray(speeds_rpm, dtype=float):
        omega = 2 * np.pi * float(n) / 60.0
        here = [ms.at_speed(omega) for ms in systems]
        parts.append(floquet(here, P_list, period, np.array([n]), tol, max_steps))
    return Floquet(
        np.concatenate([f.monodromy for f in parts], axis=1),
        np.concatenate([f.multipliers for f in parts], axis=1),
        parts[0].method,
        max(f.steps for f in parts),
        max(f.accuracy for f in parts),
    )


def _resolution(P) -> int:
    """Harmonics of the stiffness worth resolving per cycle (smooth models)."""
    out = 1
    for e in P.elements:
        v = e.variation
        if v.model == "fourier":
            out = max(out, len(v.cos))
        elif v.model == "table":
            out = max(out, len(v.values) - 1)
    return out


def _magnus(systems, P_list, period, T, n) -> np.ndarray:
    s0 = np.arange(n) / n
    h = 1.0 / n
    B = []
    for P, ms in zip(P_list, systems):
        rho1 = P.relative((s0 + G1 * h)[:, None] * period.cycles[None, :])
        rho2 = P.relative((s0 + G2 * h)[:, None] * period.cycles[None, :])
        Am, Bm = ms.generator(rho1), ms.generator(rho2)
        # per step: exp(h (a2 A1 + a1 A2)) first, then exp(h (a1 A1 + a2 A2))
        gen = np.empty((2 * n,) + Am.shape[1:])
        gen[0::2] = A2 * Am + A1 * Bm
        gen[1::2] = A1 * Am + A2 * Bm
        B.append(gen)
    return monodromy(np.array(B), np.full(2 * n, h), T)


def is_unstable(max_modulus: np.ndarray) -> np.ndarray:
    """Unstable where the largest multiplier modulus exceeds ``1 + UNSTABLE_TOL``."""
    return np.asarray(max_modulus) > 1.0 + UNSTABLE_TOL


def warn_if_unstable(train, P, input: str, speeds_rpm, damping, analysis: str) -> None:
    """Warn where the train is parametrically unstable at ``speeds_rpm``: there its
    periodic state is never reached (the response grows without bound), whatever a
    periodic analysis or a finite simulation returns.

    The check is the exact Floquet analysis of :func:`floquet` under the same damping,
    where it can be told: a bare or single modal ratio, or element damping (a modal
    ratio per mode, Rayleigh damping, or incommensurate mesh periods: no check).
    A 3-D train's spinning rotors enter with their gyroscopic terms, as in
    :func:`geartrain.analysis.stability.stability`.

    Parameters
    ----------
    train : GearTrain
    P : Parametric
        Its constant and varying parts (:func:`geartrain.numeric.parametric.parametric`).
    input : str
        The body whose speed is given.
    speeds_rpm : array_like
        Input speeds, rpm.
    damping
        The analysis's damping (:func:`geartrain.analysis.damping.resolve`).
    analysis : str
        Its name, for the message.

    Returns
    -------
    None
    """

    if not P.elements:
        return
    model = resolve(damping)
    if isinstance(model, ElementDamping):
        Z = None
    elif isinstance(model, ModalDamping) and np.ndim(model.zeta) == 0:
        Z = float(model.zeta)
    else:
        return
    speeds = np.atleast_1d(np.asarray(speeds_rpm, dtype=float))
    speeds = speeds[speeds > 0]
    if not len(speeds):
        return
    try:
        cpr = cycles_per_revolution(train, P.elements, input)
        period = common_period(cpr, [e.name for e in P.elements])
        G, _ = spinning_gyroscopic(train, input, P.T)
        top = floquet([modal_system(P, Z, G)], [P], period, speeds).max_modulus[0]
    except GearTrainError:  # incommensurate periods, a smooth stiffness that will not settle
        return
    bad = is_unstable(top)
    if np.any(bad):
        where = speeds[bad]
        at = (
            f"{where[0]:.6g} rpm"
            if len(where) == 1
            else (f"{len(where)} of its speeds, {where.min():.6g}-{where.max():.6g} rpm")
        )
        warn(
            f"{analysis}: train {train.name!r} is parametrically unstable at {at} (largest "
            f"Floquet multiplier {top[bad].max():.6g} > 1): no periodic state exists there "
            "and the response grows without bound; see gt.stability"
        )
