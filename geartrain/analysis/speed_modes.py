"""Modes at speed: the gyroscopic quadratic eigenproblem of a train whose planetary
carriers turn.

``M q'' + Omega G q' + (K - Omega^2 K_Omega) q = 0`` (terms from
:mod:`geartrain.numeric.gyroscopic`, ``Omega`` the input speed in rad/s, each set's terms
scaled by its carrier's ratio) is solved in the coordinates the rigid connections and
massless bodies leave (``T^T M T`` ..., as :func:`geartrain.analysis.modes.eigensolution`
solves the problem at rest; ``G`` and ``K_Omega`` vanish on massless DOFs, so the
condensation is that at rest).

**Hermitian form.** With ``M = L L^T``, ``p = L^T q``, ``Kt = L^-1 (K - Omega^2 K_Omega)
L^-T = S^2`` (``S`` its symmetric square root, from ``eigh``) and ``Gt = L^-1 G L^-T``
(skew), the state ``z = [S p; p']`` obeys ``z' = A z`` with ``A = [[0, S], [-S, -Omega
Gt]]`` real skew-symmetric, so ``H = -i A`` is Hermitian and ``numpy.linalg.eigh`` (which
broadcasts over a stack of speeds) gives real ``omega``: the eigenvalues ``lambda = i
omega`` are purely imaginary, as they are for an undamped gyroscopic system below its
first divergence speed. The ``n`` largest of the ``2n`` values (they come in pairs
``+-omega``) are the natural frequencies, and ``p = z_lower / (i omega)``. Where ``Kt``
is not positive semidefinite (centripetal softening beyond a divergence speed) the
state matrix is solved by the general ``eig`` instead (stacked over speed too), and a
frequency is ``|Im lambda|`` (a growing mode is reported by :attr:`SpeedModes.growth`).
A set free to turn (the free rotation of the whole train at rest) is such a case at
every speed: ``K_Omega`` softens its planets' path round the pin circle, which in this
model (the spec's, Lin & Parker's) no centrifugal preload of the pins stiffens again, so
that one mode diverges slowly (a small real eigenvalue, reported at 0 Hz with its
growth) and every speed takes the general path; the other modes are unaffected.

**Frames.** Frequencies are those of the turning frame for the members of a turning set
(their ``x, y`` turn with the carrier) and of the fixed frame for every other body: a
rotation is the same in both. A whirl of a central member at ``omega`` in the carrier
frame is seen from the fixed frame at ``omega + Omega_c`` when forward and
``|omega - Omega_c|`` when backward (``Omega_c`` the carrier's speed).

**Forward and backward.** A mode's whirl is ``w = sum m (|a|^2 - |b|^2) / sum m (|a|^2
+ |b|^2)`` over the translations of the central members (sun, ring, carrier) of turning
sets, ``a = (phi_x + i phi_y) / 2`` the part turning counter-clockwise at ``+omega``,
``b = (phi_x - i phi_y)^* / 2`` the part turning clockwise, signed so that ``w > 0``
is whirl in the carrier's own sense. Modes with ``w > WHIRL`` are ``"forward"``,
``w < -WHIRL`` ``"backward"`` (the two members of a translational pair that speed
splits); others (rotational and planet modes, which whirl
neither way, and every mode at rest) have no direction. In a 3-D train the pairs are
the spinning bodies' ``(x, y)`` and ``(theta_x, theta_y)`` (the tilt vector is the
slope turned by 90 degrees about z, so it turns the same way), weighted by their
kinetic energy, each signed by its own body's spin (forward: in the body's sense).

**At rest.** At zero speed (or when no carrier turns at all) :func:`modes_at_speed`
returns today's modes exactly: the frequencies and the real, mass-normalised shapes of
:func:`geartrain.analysis.modes.modal_analysis`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from geartrain.analysis.modes import (
    RIGID_TOL,
    Modes,
    _symmetric,
    modal_analysis,
    modes_of_system,
    of_train,
)
from geartrain.analysis.results import Result
from geartrain.errors import ParameterError, TopologyError
from geartrain.model.beam_shafts import input_body
from geartrain.model.services import provide
from geartrain.numeric.assembly import assemble, frozen
from geartrain.numeric.gyroscopic import PLANE, RAD_PER_RPM, CarrierFrame
from geartrain.numeric.spin import speed_frame
from geartrain.quantities.speeds import check_rpm

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain
    from geartrain.numeric.assembly import System

#: A mode whirls forward (backward) when its whirl exceeds this (is below minus this).
WHIRL = 0.5
#: Central members whose share of a mode's kinetic energy is below this do not whirl.
WHIRL_FLOOR = 1e-6
#: Eigenvalues of ``Kt`` below ``-NEGATIVE_TOL * max`` make it indefinite (a divergence).
NEGATIVE_TOL = 1e-10
#: The tilts of a spinning body in 3-D, whose whirl counts beside its translation's.
TILTS = ("theta_x", "theta_y")
#: Bytes of the stacked state matrices solved at once.
CHUNK_BYTES = 64 * 2**20


@dataclass(repr=False)
class SpeedModes(Result):
    """The modes of a train at one input speed (:func:`modes_at_speed`).

    Attributes
    ----------
    dofs : list of str
    input : str
    rpm : float
        The input speed, rpm.
    omega : ndarray (n,)
        Natural frequencies, rad/s, ascending (module docstring: frames).
    shapes : ndarray (N, n), complex
        Mode shapes on the physical DOFs, ``phi^H M phi = 1``, phased so that the largest
        entry is real and positive (real at rest).
    rigid : ndarray of bool
    whirl : ndarray (n,)
        In [-1, 1]; 0 where no turning member translates (and at rest).
    carriers : dict of str to float
        Each turning carrier's speed, rpm (signed, counter-clockwise positive).
    growth : ndarray (n,)
        Growth rates, 1/s, >= 0: a mode's amplitude grows as ``exp(growth t)``; 0
        below any divergence speed. Positive means growing: the undamped gyroscopic
        spectrum is symmetric (``lambda, -lambda``), so a mode whose eigenvalue has a
        real part always has a growing partner, and ``growth = |Re lambda|``. Its size
        is not small: a set free to turn diverges at a rate of the order of its
        carrier's angular speed (``Omega`` times the square root of the planets' share
        of the set's rotary inertia about the centre), e.g. hundreds of 1/s at a few
        thousand rpm.
    M, K, G, K_Omega : ndarray (N, N)
        Physical matrices; ``G`` and ``K_Omega`` per unit input speed (rad/s), so the
        equations carry ``Omega G`` and ``Omega^2 K_Omega``.
    train : str
        The train's name.
    units : str
        The train's unit system (frequencies are Hz, speeds rpm).
    spinning : dict of str to float
        3-D trains: each spinning body's speed, rpm (its gyroscopic terms; fixed frame).

    ``shapes`` are complex; ``frequencies_hz``, ``omega``, ``whirl`` and ``growth`` real.
    Modes at speed of a train (:func:`modes_at_speed`) know the modes at rest and their
    labels: ``print()`` is the table ``geartrain modes --input --rpm`` prints, and
    :meth:`to_dict` its ``--json``.
    """

    dofs: list[str]
    input: str
    rpm: float
    omega: np.ndarray
    shapes: np.ndarray
    rigid: np.ndarray
    whirl: np.ndarray
    carriers: dict[str, float]
    M: np.ndarray
    K: np.ndarray
    G: np.ndarray
    K_Omega: np.ndarray
    growth: np.ndarray = field(default_factory=lambda: np.zeros(0))
    train: str = ""
    units: str = ""
    #: 3-D trains: each spinning body's speed, rpm (gyroscopic terms, fixed frame).
    spinning: dict[str, float] = field(default_factory=dict)

    drawer: ClassVar[str] = "frequencies"
    arrays: ClassVar[tuple[str, ...]] = ("frequencies_hz", "whirl", "growth", "shapes", "M", "K")
    #: The train (its frozen snapshot), for the modes at rest and their labels, when known.
    _source = None

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Natural frequencies, Hz, ascending; rigid-body modes exactly 0."""
        return self.omega / (2 * np.pi)

    @property
    def omega2(self) -> np.ndarray:
        """The squares of :attr:`omega`, (rad/s)^2."""
        return self.omega**2

    @property
    def n_rigid(self) -> int:
        """The number of rigid-body modes (0 Hz)."""
        return int(np.count_nonzero(self.rigid))

    @property
    def direction(self) -> list[str]:
        """``"forward"``, ``"backward"`` or ``""`` per mode (module docstring)."""
        return ["forward" if w > WHIRL else "backward" if w < -WHIRL else "" for w in self.whirl]

    def __len__(self) -> int:
        return len(self.omega)

    @cached_property
    def at_rest(self) -> Modes | None:
        """The train's modes at rest (None when the train is not known)."""
        if self._source is None:
            return None
        return modal_analysis(self._source)

    def to_dict(self) -> dict:
        """Plain data (JSON-ready), what ``geartrain modes --input --rpm --json`` prints.

        Returns
        -------
        dict
            ``train``, ``dofs``, ``input``, ``rpm``, ``carriers_rpm``, ``frame``,
            ``frequencies_hz``, ``rigid_body``, ``whirl``, ``direction``, ``growth``;
            for the modes of a train ``labels_at_rest``, ``frequencies_at_rest_hz`` and
            ``modes`` (per mode at speed: its label, its at-rest counterpart, shape
            match, whirl and growth, :func:`counterparts`); ``units``.
        """
        out = {
            "train": self.train,
            "dofs": list(self.dofs),
            "input": self.input,
            "rpm": self.rpm,
            "carriers_rpm": dict(self.carriers),
            "frame": "carrier frame for the members of turning sets",
            "frequencies_hz": [float(f) for f in self.frequencies_hz],
            "rigid_body": [bool(r) for r in self.rigid],
            "whirl": [float(w) for w in self.whirl],
            "direction": self.direction,
            "growth": [float(g) for g in self.growth] if len(self.growth) else [0.0] * len(self),
        }
        if self.spinning:  # a 3-D train's spinning rotors (their gyroscopic terms)
            out["frame"] = "fixed frame: spinning rotors' gyroscopic terms"
            out["spinning_rpm"] = dict(self.spinning)
        rest = self.at_rest
        units = {"system": self.units, "frequencies_hz": "Hz", "rpm": "rpm"}
        units["growth"] = "1/s, >= 0: the amplitude grows as exp(growth t)"
        if rest is not None:
            labels = list(rest.labels)
            out["labels_at_rest"] = labels
            out["frequencies_at_rest_hz"] = [float(f) for f in rest.frequencies_hz]
            # per mode at speed, in its own (ascending) order: the at-rest mode it
            # continues (by mode shape, one to one), whose label it carries, its whirl
            # and its growth
            index, mac = counterparts(self, rest)
            out["modes"] = [
                {
                    "frequency_hz": float(self.frequencies_hz[i]),
                    "label": labels[j],
                    "at_rest_mode": int(j) + 1,
                    "at_rest_frequency_hz": float(rest.frequencies_hz[j]),
                    "shape_match": float(mac[i]),
                    "whirl": float(self.whirl[i]),
                    "direction": self.direction[i],
                    "growth": float(self.growth[i]) if len(self.growth) else 0.0,
                }
                for i, j in enumerate(index.tolist())
            ]
            units["whirl"] = "1 (-1 backward ... 1 forward)"
            units["shape_match"] = "1 (mass-weighted modal assurance with the at-rest mode)"
            units["at_rest_mode"] = "1-based index of the modes at rest"
        out["units"] = units
        return out

    def _title(self) -> str:
        turning = ", ".join(f"{c} at {n:g} rpm" for c, n in self.carriers.items())
        return (
            f"{self.train!r}, {self.input!r} at {self.rpm:g} rpm, {len(self)} modes "
            f"({self.n_rigid} rigid){'; carrier frame: ' + turning if turning else ''}"
        )

    def summary(self) -> str:
        """The table ``geartrain modes --input --rpm`` prints: each mode's frequency at
        rest (when the train is known) and at speed, its whirl and its label at rest.

        Returns
        -------
        str
        """
        turning = ", ".join(f"{c} at {n:g} rpm" for c, n in self.carriers.items())
        lines = [
            f"{self.train}: {self.input!r} at {self.rpm:g} rpm; "
            + (
                f"carrier frame: {turning}"
                if turning
                else f"fixed frame, {len(self.spinning)} bodies spinning (gyroscopic terms)"
                if self.spinning
                else "no carrier turns: the modes at rest"
            )
        ]
        rest = self.at_rest
        if rest is None:
            lines.append(f"{'mode':>4}  {'at speed (Hz)':>13}  whirl")
            for i, f in enumerate(self.frequencies_hz):
                lines.append(f"{i + 1:>4}  {f:>13.1f}  {self.direction[i]}".rstrip())
            return "\n".join(lines)
        lines.append(
            f"{'mode':>4}  {'at rest (Hz)':>12}  {'at speed (Hz)':>13}  {'whirl':<8}  label at rest"
        )
        for i, f in enumerate(self.frequencies_hz):
            lines.append(
                f"{i + 1:>4}  {rest.frequencies_hz[i]:>12.1f}  {f:>13.1f}  "
                f"{self.direction[i]:<8}  {rest.labels[i]}"
            )
        return "\n".join(lines)


@dataclass
class SpeedProblem:
    """A train prepared for modes at many speeds: the static solution and the reduced,
    mass-scaled matrices (:func:`speed_problem`)."""

    train_name: str
    input: str
    system: System
    frame: CarrierFrame
    static: Modes
    T: np.ndarray | None  # physical <- reduced
    Linv: np.ndarray  # p = L^T q; mass-scaled X = Linv X Linv^T
    Kt: np.ndarray
    KOt: np.ndarray
    Gt: np.ndarray
    weights: np.ndarray  # (N,) the mass of each turning member's x and y DOF, else 0
    xy: tuple[np.ndarray, np.ndarray]  # paired x and y DOF indices of turning members
    sense: float  # sign of the carriers' speed per input speed
    #: 3-D: per (x, y) and (theta_x, theta_y) pair, the sign of its body's spin per
    #: input speed (forward is each body's own sense); None: ``sense`` for every pair
    pair_sense: np.ndarray | None = None

    @property
    def moving(self) -> bool:
        """Whether the modes depend on the speed (something turns or spins and its
        terms act on the coordinates solved for)."""
        return self.Kt.size > 0

    def mass_scaled(self, omega_in: np.ndarray):
        """``(Kt, Gt)`` at input speeds ``omega_in`` (rad/s), stacked."""
        w = np.asarray(omega_in, dtype=float)[..., None, None]
        with np.errstate(over="ignore", invalid="ignore"):
            Kt, Gt = self.Kt - w**2 * self.KOt, w * self.Gt
        if not (np.all(np.isfinite(Kt)) and np.all(np.isfinite(Gt))):
            # a mass or stiffness near the float range, or a speed that squares past it:
            # named here, before an eigensolver meets inf (LinAlgError)
            top = float(np.max(np.abs(omega_in))) / RAD_PER_RPM
            raise ParameterError(
                f"modes at speed: train {self.train_name!r}: the turning frame's stiffness "
                f"and gyroscopic matrices at {top:.6g} rpm are not finite (a mass, an "
                "inertia or a stiffness near the floating-point range); check the train's "
                "values"
            )
        return Kt, Gt


def speed_problem(
    train: GearTrain,
    input: str,
    rigid_tol: float = RIGID_TOL,
    *,
    check: bool = True,
    system: System | None = None,
) -> SpeedProblem:
    """Assemble ``train``, its turning-frame terms and its modes at rest, once.

    Parameters
    ----------
    train : GearTrain
    input : str
        The body driven.
    rigid_tol : float
    check : bool
        Refuse couplings the turning frame cannot carry (:func:`carrier_frame`).
    system : System, optional
        The train's assembly, if the caller has it.

    Returns
    -------
    SpeedProblem
    """
    system = assemble(train) if system is None else system
    # 3-D: spinning rotors, fixed frame; planar: turning carriers (numeric/spin.py)
    frame = speed_frame(train, system, input, check=check)
    static = modes_of_system(system, rigid_tol)
    M, K = system.M, system.K
    G, KO = frame.G, frame.K_Omega
    # nothing turns, or what spins has no coordinates its terms act on (a 3-D train
    # whose tilts are all held: the planar limit): the modes at rest are the answer
    if not frame.turning or not (np.any(G) or np.any(KO)):
        none = np.zeros((0, 0))
        empty = np.zeros(0, dtype=np.intp)
        return SpeedProblem(
            train.name, input, system, frame, static, None, none, none, none, none,
            np.zeros(len(system.dofs)), (empty, empty), 1.0,
        )  # fmt: skip
    red = system.reduction
    T = None if red is None else red.T
    if T is not None:
        M, K, G, KO = (T.T @ X @ T for X in (M, K, G, KO))
        M, K, KO = _symmetric(M), _symmetric(K), _symmetric(KO)
        G = (G - G.T) / 2
    L = np.linalg.cholesky(_symmetric(M))
    Linv = np.linalg.inv(L)

    def scaled(X):
        return Linv @ X @ Linv.T

    index = {d: i for i, d in enumerate(system.dofs)}
    xs, ys = [], []
    # 3-D: a spinning body's tilts whirl too ((theta_x, theta_y) is its slope turned by
    # 90 degrees about z, so it turns the same way), each pair in its own body's sense
    spinning = getattr(frame, "spinning", {})
    pairs = (PLANE, TILTS) if spinning else (PLANE,)
    own = []
    for bodies in frame.central.values():
        for b in bodies:
            for a, c in pairs:
                i, j = index.get(f"{b}.{a}"), index.get(f"{b}.{c}")
                if i is not None and j is not None:
                    xs.append(i)
                    ys.append(j)
                    own.append(np.sign(spinning.get(b, 1.0)))
    diag = np.diagonal(system.M)
    weights = np.zeros(len(system.dofs))
    weights[xs] = diag[xs]
    signs = {np.sign(r) for r in frame.carriers.values()}
    return SpeedProblem(
        train.name,
        input,
        system,
        frame,
        static,
        T,
        Linv,
        _symmetric(scaled(K)),
        _symmetric(scaled(KO)),
        (scaled(G) - scaled(G).T) / 2,
        weights,
        (np.array(xs, dtype=np.intp), np.array(ys, dtype=np.intp)),
        float(signs.pop()) if len(signs) == 1 else 1.0,
        np.array(own) if spinning else None,
    )


def _indefinite(Kt: np.ndarray) -> np.ndarray:
    """The speeds whose ``Kt`` is indefinite (a divergence: solved by :func:`_general`)."""
    lam = np.linalg.eigvalsh(Kt)
    top = np.max(np.abs(lam), axis=-1, keepdims=True)
    return np.any(lam < -NEGATIVE_TOL * top, axis=-1)


def _state(Kt: np.ndarray, Gw: np.ndarray):
    """The Hermitian state matrices ``H`` (..., 2n, 2n) of positive semidefinite ``Kt``
    (negative rounding clipped)."""
    lam, V = np.linalg.eigh(Kt)
    S = (V * np.sqrt(np.clip(lam, 0.0, None))[..., None, :]) @ np.swapaxes(V, -1, -2)
    n = Kt.shape[-1]
    H = np.zeros(Kt.shape[:-2] + (2 * n, 2 * n), dtype=complex)
    H[..., :n, n:] = -1j * S
    H[..., n:, :n] = 1j * S
    H[..., n:, n:] = 1j * Gw
    return H


def _general(Kt: np.ndarray, Gw: np.ndarray, vectors: bool = False):
    """Eigenvalues (and ``p``) by the general ``eig`` of the state matrix ``[[0, I],
    [-Kt, -Gw]]``, stacked over leading axes: the ``n`` with the largest imaginary
    parts (of a divergent pair, ``+-sigma`` on the real axis, one)."""
    n = Kt.shape[-1]
    A = np.zeros(Kt.shape[:-2] + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -Kt
    A[..., n:, n:] = -Gw
    if not vectors:
        lam = np.linalg.eigvals(A)
        order = np.argsort(lam.imag, axis=-1, kind="stable")[..., n:]
        return np.take_along_axis(lam, order, axis=-1), None
    lam, Z = np.linalg.eig(A)
    order = np.argsort(lam.imag, kind="stable")[n:]
    return lam[order], Z[:n, order]


def speed_frequencies(problem: SpeedProblem, speeds_rpm) -> np.ndarray:
    """Natural frequencies (Hz, ascending) at every input speed, batched over speed.

    Parameters
    ----------
    problem : SpeedProblem
        From :func:`speed_problem`.
    speeds_rpm : array_like (n_speeds,)

    Returns
    -------
    ndarray (n_speeds, n_modes)
        Rows at zero speed (or every row, when no carrier turns) are the frequencies at
        rest exactly; rigid-body modes exactly 0.
    """
    n_rpm = np.atleast_1d(np.asarray(speeds_rpm, dtype=float))
    rest = problem.static.frequencies_hz
    out = np.broadcast_to(rest, (len(n_rpm), len(rest))).copy()
    if not problem.moving:
        return out
    moving = np.flatnonzero(n_rpm != 0)
    n = problem.Kt.shape[-1]
    chunk = max(1, int(CHUNK_BYTES // (16 * 4 * n * n * 3)))
    n_rigid = problem.static.n_rigid
    for s in range(0, len(moving), chunk):
        idx = moving[s : s + chunk]
        Kt, Gw = problem.mass_scaled(n_rpm[idx] * RAD_PER_RPM)
        indefinite = _indefinite(Kt)
        w = np.empty(Kt.shape[:-1])
        ok = ~indefinite
        if ok.any():
            w[ok] = np.linalg.eigvalsh(_state(Kt[ok], Gw[ok]))[..., n:]
        if indefinite.any():
            lam, _ = _general(Kt[indefinite], Gw[indefinite])
            w[indefinite] = np.sort(np.abs(lam.imag), axis=-1)
        w = np.where(np.arange(n) < n_rigid, 0.0, np.clip(w, 0.0, None))
        out[idx, : w.shape[-1]] = w / (2 * np.pi)
    return out


def _phase(shapes: np.ndarray, M: np.ndarray) -> np.ndarray:
    """Mass-normalise complex shapes (``phi^H M phi = 1``) and turn each so that its
    largest entry is real and positive."""
    norm = np.sqrt(np.einsum("ir,ij,jr->r", shapes.conj(), M, shapes).real)
    shapes = shapes / np.where(norm > 0, norm, 1.0)
    big = np.argmax(np.abs(shapes), axis=0)
    lead = shapes[big, np.arange(shapes.shape[1])]
    return shapes * (np.abs(lead) / np.where(lead != 0, lead, 1.0))


def solve_at(problem: SpeedProblem, rpm: float) -> SpeedModes:
    """The modes of a prepared train at input speed ``rpm``."""
    st = problem.static
    frame = problem.frame
    carriers = {c: r * rpm for c, r in frame.carriers.items()}
    spinning = {b: r * rpm for b, r in getattr(frame, "spinning", {}).items()}
    if rpm == 0 or not problem.moving:
        return SpeedModes(
            list(st.dofs),
            problem.input,
            float(rpm),
            st.omega.copy(),
            st.shapes.astype(complex),
            st.rigid.copy(),
            np.zeros(len(st)),
            carriers,
            st.M,
            st.K,
            frame.G,
            frame.K_Omega,
            np.zeros(len(st)),
            spinning=spinning if rpm else {},
        )
    n = problem.Kt.shape[-1]
    Kt, Gw = problem.mass_scaled(rpm * RAD_PER_RPM)
    indefinite = bool(_indefinite(Kt))
    if indefinite:
        lam, p = _general(Kt, Gw, vectors=True)
        # the undamped gyroscopic spectrum is symmetric (lambda, -lambda): a mode with
        # a real part has a growing partner, whichever of the two eig returned
        omega, growth = np.abs(lam.imag), np.abs(lam.real)
    else:
        w, Z = np.linalg.eigh(_state(Kt, Gw))
        omega, Z = w[n:], Z[:, n:]
        growth = np.zeros(n)
        # p = z_lower / (i omega); a rigid-body mode (omega = 0) is its upper part's
        # preimage: S p = z_upper = 0 leaves p = z_lower
        p = Z[n:] / np.where(omega > 0, 1j * omega, 1.0)
    order = np.argsort(omega, kind="stable")
    omega, p, growth = omega[order], p[:, order], growth[order]
    rigid = np.arange(n) < st.n_rigid
    omega = np.where(rigid, 0.0, np.clip(omega, 0.0, None))
    if st.n_rigid and not indefinite:
        # a rigid-body mode is a null vector of Kt (its zero eigenvalue is double in H,
        # whose eigenvectors there need not carry it in their lower half)
        p[:, rigid] = np.linalg.eigh(Kt)[1][:, : st.n_rigid]
    q = problem.Linv.T @ p
    phys = q if problem.T is None else problem.T @ q
    shapes = _phase(phys, problem.system.M)
    return SpeedModes(
        list(problem.system.dofs),
        problem.input,
        float(rpm),
        omega,
        shapes,
        rigid,
        _whirl(problem, shapes, rpm),
        carriers,
        problem.system.M,
        problem.system.K,
        frame.G,
        frame.K_Omega,
        growth,
        spinning=spinning,
    )


def counterparts(at: SpeedModes, rest) -> tuple[np.ndarray, np.ndarray]:
    """Each mode at speed's counterpart at rest: the one-to-one assignment of the modes
    at speed to those at rest that maximises the total mass-weighted modal assurance
    ``|phi_s^H M phi_r|^2`` (both mass-normalised, so 1 for the same shape).

    Parameters
    ----------
    at : SpeedModes
    rest : Modes
        The same train's modes at rest (same DOFs).

    Returns
    -------
    index, mac : ndarray (n,)
        ``index[i]``: the at-rest mode (0-based) mode ``i`` at speed continues, and the
        assurance of the pair (a translational pair at rest that speed splits into a
        forward and a backward whirl shares its two shapes, ~0.5 each).
    """
    from scipy.optimize import linear_sum_assignment

    overlap = np.abs(at.shapes.conj().T @ at.M @ rest.shapes) ** 2
    rows, cols = linear_sum_assignment(-overlap)
    index = np.empty(len(at), dtype=int)
    index[rows] = cols
    return index, overlap[np.arange(len(at)), index]


def _whirl(problem: SpeedProblem, shapes: np.ndarray, rpm: float = 1.0) -> np.ndarray:
    xs, ys = problem.xy
    if not len(xs):
        return np.zeros(shapes.shape[1])
    m = problem.weights[xs][:, None]
    a = np.abs(shapes[xs] + 1j * shapes[ys]) ** 2
    b = np.abs(shapes[xs] - 1j * shapes[ys]) ** 2
    total = np.sum(m * (a + b), axis=0)
    if problem.pair_sense is None:
        sense = problem.sense
    else:  # spinning rotors: each pair against its own body's sense at this speed
        sense = 1.0
        m = m * (problem.pair_sense * np.sign(rpm))[:, None]
    w = np.sum(m * (a - b), axis=0) / np.where(total > 0, total, 1.0)
    # central members (nearly) still, as in rotational and planet modes: no whirl
    w = np.where(total > WHIRL_FLOOR, w, 0.0)
    return sense * w


def modes_at_speed(
    train: GearTrain, *, input: str, rpm: float, rigid_tol: float = RIGID_TOL
) -> SpeedModes:
    """The modes of ``train`` with body ``input`` turning at ``rpm``.

    Parameters
    ----------
    train : GearTrain
    input : str
        The body driven; each planetary carrier's speed follows from the kinematics.
    rpm : float
        Input speed, rpm (signed, counter-clockwise seen from +z positive).
    rigid_tol : float
        A flexible mode whose omega^2 is below this fraction of the largest is
        reported with a warning, as for :func:`~geartrain.analysis.modes.modal_analysis`;
        default 1e-24.

    Returns
    -------
    SpeedModes
        Complex modes (module docstring); at ``rpm = 0`` today's modes exactly.

    Raises
    ------
    ParameterError
        A bad ``rpm``, or a coupling the carrier's turning frame cannot carry.
    TopologyError
        An unknown input body, or speed ratios that cannot be found.

    Examples
    --------
    >>> import geartrain as gt
    >>> t = gt.load("examples/planetary_3.toml")  # doctest: +SKIP
    >>> m = gt.modes_at_speed(t, input="s1.carrier", rpm=3000)  # doctest: +SKIP
    """
    rpm = check_rpm("modes at speed", rpm, single=True, minimum=None)  # before it is read
    train = frozen(train)  # read once: a prepared system or a snapshot
    input = input_body(train, input)  # a beam shaft by its name: its first node
    if not isinstance(input, str) or input not in train.bodies:
        raise TopologyError(f"modes at speed: train {train.name!r}: unknown input body {input!r}")
    problem = speed_problem(train, input, rigid_tol, check=rpm != 0)
    return of_train(solve_at(problem, rpm), problem.system.train)


provide("modes_at_speed", modes_at_speed)
