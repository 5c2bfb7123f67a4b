"""Natural frequencies and mode shapes: the generalised symmetric eigenproblem.

``(K - omega_i^2 M) phi_i = 0`` (thesis Eqs. 2.8-2.9) is solved by
:func:`numpy.linalg.eigh` on the mass-scaled stiffness ``M^-1/2 K M^-1/2`` (M is
diagonal for every element type geartrain has; a general symmetric positive-definite
M is handled by a Cholesky factor), which broadcasts over leading batch axes. Shapes
are mass-normalised, ``Phi^T M Phi = I``.

Low modes are refined scale by scale by Rayleigh-Ritz steps whose stiffness is formed
from element energies (:func:`geartrain.numeric.energy.refine`), which keeps them accurate
to about 1e-12 beside very stiff meshes or nearly massless bodies; the number of
rigid-body modes is counted from the elements' deflections
(:mod:`geartrain.numeric.rigid`), and those modes are reported as exactly 0 Hz.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from geartrain.analysis.mode_beam import NORMALISATION
from geartrain.analysis.mode_beam import beam_forces as _beam_forces
from geartrain.analysis.results import Result
from geartrain.errors import GearTrainError, ParameterError, warn
from geartrain.model.services import provide, use
from geartrain.numeric.assembly import prepare
from geartrain.numeric.banded import banded_eigh, bandwidth_order
from geartrain.numeric.energy import refine
from geartrain.numeric.matrices import is_diagonal
from geartrain.numeric.rigid import rigid_counts
from geartrain.quantities.validation import check_number

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain
    from geartrain.numeric.assembly import System

#: Up to this many DOFs the coupled blocks are found without a sparse graph.
SMALL_BLOCKS = 64

#: A flexible mode below this fraction of the largest omega^2 is at the limit of what
#: the refinement resolves (its error is about 1e-32 of the largest): warn.
RIGID_TOL = 1e-24


def _mass_factor(M: np.ndarray) -> tuple[np.ndarray, bool]:
    """Return ``L`` with ``M = L L^T`` (diagonal sqrt if M is diagonal)."""
    diag = np.diagonal(M, axis1=-2, axis2=-1)
    if is_diagonal(M):
        if np.any(diag <= 0):
            raise GearTrainError("mass matrix is singular: a DOF has no mass or inertia")
        return np.sqrt(diag), True
    try:
        return np.linalg.cholesky(M), False
    except np.linalg.LinAlgError:
        raise GearTrainError("mass matrix is not positive definite") from None


#: Blocks of at least this many DOFs, of bandwidth at most 1/BANDED_RATIO of their
#: size in reverse Cuthill-McKee order, are solved by :mod:`geartrain.numeric.banded`
#: (a 6,002-DOF chain block: 11 s against about a minute dense).
BANDED_MIN = 1500
BANDED_RATIO = 30


def _eigh_block(M: np.ndarray, K: np.ndarray):
    """Eigenvalues and mass-normalised shapes of one coupled block."""
    L, diagonal = _mass_factor(M)
    if diagonal:
        s = 1.0 / L
        A = K * s[..., :, None] * s[..., None, :]
    else:
        Linv = np.linalg.inv(L)
        A = Linv @ K @ np.swapaxes(Linv, -1, -2)
    A = (A + np.swapaxes(A, -1, -2)) / 2
    lam = V = None
    if A.ndim == 2 and len(A) >= BANDED_MIN:
        order, b = bandwidth_order(A)
        if b * BANDED_RATIO <= len(A):
            lam, V = banded_eigh(A, order, b)
    if lam is None:
        lam, V = np.linalg.eigh(A)
    shapes = V * s[..., :, None] if diagonal else np.swapaxes(Linv, -1, -2) @ V
    return lam, shapes


def coupled_blocks(M: np.ndarray, K: np.ndarray) -> list[np.ndarray]:
    """DOF index sets that M and K couple (over every batch entry), largest first."""
    pattern = (K != 0) | (M != 0)
    pattern = pattern.reshape((-1,) + pattern.shape[-2:]).any(axis=0)
    pattern = pattern | pattern.T
    if len(pattern) > SMALL_BLOCKS:
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import connected_components

        n, labels = connected_components(csr_matrix(pattern), directed=False)
        blocks = [np.flatnonzero(labels == c) for c in range(n)]
    else:  # a few DOFs: growing each block by its rows costs less than a sparse graph
        free = np.ones(len(pattern), dtype=bool)
        blocks = []
        while free.any():
            block = np.zeros(len(pattern), dtype=bool)
            block[np.argmax(free)] = True
            while True:
                grown = pattern[block].any(axis=0) | block
                if (grown == block).all():
                    break
                block = grown
            free &= ~block
            blocks.append(np.flatnonzero(block))
    return sorted(blocks, key=len, reverse=True)


def _block_solutions(M: np.ndarray, K: np.ndarray, blocks: list[np.ndarray]):
    """Eigenvalues and mass-normalised shapes (on the block's own DOFs) of each block
    of two DOFs or more."""
    for idx in blocks:
        sub = np.ix_(idx, idx)
        yield idx, *_eigh_block(M[(...,) + sub], K[(...,) + sub])


def _one_dof_blocks(M: np.ndarray, K: np.ndarray, d: np.ndarray):
    """Every one-DOF block ``d`` at once (an OLOA motion on its bearing, one per gear of
    a chain): eigenvalues ``k / m`` and shape entries ``1 / sqrt(m)``."""
    m, k = M[..., d, d], K[..., d, d]
    if np.any(m <= 0):
        raise GearTrainError("mass matrix is singular: a DOF has no mass or inertia")
    s = 1.0 / np.sqrt(m)
    return k * s * s, s


def _sorted(lam: np.ndarray, shapes: np.ndarray, *more: np.ndarray):
    order = np.argsort(lam, axis=-1, kind="stable")
    return (
        np.take_along_axis(lam, order, axis=-1),
        np.take_along_axis(shapes, order[..., None, :], axis=-1),
        *(np.take_along_axis(x, order, axis=-1) for x in more),
    )


def solve_modes(M: np.ndarray, K: np.ndarray, rigid_tol: float = 1e-10):
    """The plain eigensolution: eigenvalues ``omega^2`` (ascending), mass-normalised
    shapes and a rigid-body mask by the threshold ``omega^2 <= rigid_tol * max``, for
    possibly batched ``M``, ``K`` of shape ``(..., N, N)``, without refinement.

    Blocks of DOFs that M and K do not couple (e.g. every OLOA motion of a train whose
    meshes all lie along x) are solved separately: their shapes then have exact zeros
    outside their block, and the eigensolver's work drops with the cube of block size.
    """
    lam = np.empty(M.shape[:-1])
    shapes = np.zeros(M.shape)
    col = 0
    blocks = coupled_blocks(M, K)
    for idx, lb, sb in _block_solutions(M, K, [b for b in blocks if len(b) > 1]):
        cols = slice(col, col + len(idx))
        lam[..., cols] = lb
        shapes[..., idx, cols] = sb
        col += len(idx)
    d = np.array([b[0] for b in blocks if len(b) == 1], dtype=np.intp)
    if len(d):
        cols = np.arange(col, col + len(d))
        lam[..., cols], shapes[..., d, cols] = _one_dof_blocks(M, K, d)
    lam, shapes = _sorted(lam, shapes)
    scale = np.max(np.abs(lam), axis=-1, keepdims=True)
    rigid = lam <= rigid_tol * scale
    return np.where(rigid, 0.0, lam), shapes, rigid


@dataclass(repr=False)
class Modes(Result):
    """Result of a modal analysis.

    Attributes
    ----------
    dofs : list of str
        DOF names (rows of ``shapes``).
    omega2 : ndarray
        Eigenvalues ``omega^2`` in (rad/s)^2, ascending; rigid-body modes exactly 0.
    shapes : ndarray, shape (N, n)
        Mass-normalised mode shapes on the N physical DOFs, one per column (``n < N``
        where rigid connections or massless bodies reduce the dynamic problem).
    rigid : ndarray of bool
        Rigid-body mask.
    M, K : ndarray
        The physical mass and stiffness matrices, on ``dofs`` (with rigid connections or
        massless bodies the eigenproblem solved is their reduction ``T^T M T``,
        ``T^T K T``; :mod:`geartrain.numeric.constraints`).
    train : str
        The train's name.
    units : str
        The train's unit system (of ``M`` and ``K``; frequencies are Hz).

    Modes of a train (``train.modes()``, :func:`modal_analysis`) know their labels:
    ``print(modes)`` is the table ``geartrain modes`` prints, and :meth:`to_dict` its
    ``--json``. All values are real: ``frequencies_hz`` (Hz), ``omega2`` ((rad/s)^2),
    real mass-normalised ``shapes``.
    """

    dofs: list[str]
    omega2: np.ndarray
    shapes: np.ndarray
    rigid: np.ndarray
    M: np.ndarray
    K: np.ndarray
    train: str = ""
    units: str = ""

    drawer: ClassVar[str] = "frequencies"
    arrays: ClassVar[tuple[str, ...]] = ("frequencies_hz", "omega2", "rigid", "shapes", "M", "K")
    #: The train the modes are of (its frozen snapshot, for the labels), when known.
    _source = None

    @property
    def omega(self) -> np.ndarray:
        """Natural angular frequencies, rad/s."""
        return np.sqrt(self.omega2)

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Natural frequencies, Hz, ascending; rigid-body modes exactly 0."""
        return self.omega / (2 * np.pi)

    @property
    def n_rigid(self) -> int:
        """The number of rigid-body modes (0 Hz)."""
        return int(np.count_nonzero(self.rigid))

    def __len__(self) -> int:
        return len(self.omega2)

    @cached_property
    def participation(self) -> np.ndarray:
        """Kinetic-energy fraction of each DOF in each mode, shape (N, n_modes).

        ``p[i, r] = phi_ir (M phi_r)_i``; each column sums to 1. Computed once (a
        diagonal M, as every kind geartrain has gives, costs O(N^2), not a product).
        """
        diag = np.diagonal(self.M)
        if is_diagonal(self.M):
            return self.shapes * (diag[:, None] * self.shapes)
        return self.shapes * (self.M @ self.shapes)

    def dominant_dofs(
        self, mode: int, n: int = 3, threshold: float = 0.05
    ) -> list[tuple[str, float]]:
        """The ``n`` DOFs with the largest participation in ``mode`` (above ``threshold``).

        Parameters
        ----------
        mode : int
            Mode index (0-based, in ascending frequency).
        n : int, optional
            At most this many DOFs; default 3.
        threshold : float, optional
            The least kinetic-energy fraction (:attr:`participation`) a DOF must
            have to be listed; default 0.05.

        Returns
        -------
        list of (str, float)
            ``(dof, fraction)``, largest first.
        """
        p = self.participation[:, mode]
        order = np.argsort(-p)[:n]
        return [(self.dofs[i], float(p[i])) for i in order if p[i] >= threshold]

    @cached_property
    def _described(self) -> dict:
        """Labels, planetary families and sets (:func:`~geartrain.analysis.labels.
        describe_modes`) of the modes of a known train; else empty."""
        if self._source is None:
            return {}
        return use("describe_modes")(self._source, self)

    @property
    def labels(self) -> list[str] | None:
        """Each mode's label (``geartrain modes``), or None when the train is not known
        (modes of an assembled system)."""
        return self._described.get("labels")

    def beam_forces(self, mode: int, shaft: str | None = None, inertia: bool = True) -> dict:
        """A mode's internal forces at both faces of every beam element (a 3-D train
        with beam shafts; ``docs/three_d.md``, *Beam outputs*, *Of a mode shape*).

        The shape is the result's mass-normalised one (``Phi^T M Phi = I``): the forces
        are per unit modal coordinate, and their overall sign is the eigensolver's.

        Parameters
        ----------
        mode : int
            0-based mode index (ascending frequency).
        shaft : str, optional
            Only this beam shaft's elements; default every beam element.
        inertia : bool, optional
            Include each element's consistent inertia ``-omega^2 M_e u_e`` (default:
            the forces through its faces); False: ``K_e u_e`` alone.

        Returns
        -------
        dict
            :func:`geartrain.analysis.mode_beam.beam_forces`: ``elements`` ``{element:
            {"beam_shaft", "z", "a": {...}, "b": {...}}}`` with ``shear_x``, ``shear_y``,
            ``moment_x``, ``moment_y``, ``axial``, ``torque`` at the near (``a``) and far
            (``b``) face, the ``peak`` bending moment, ``units``.
        """
        return _beam_forces(self, mode, shaft, inertia)

    def to_dict(self, beam_forces: bool = False) -> dict:
        """Plain data (JSON-ready), what ``geartrain modes --json`` prints.

        Parameters
        ----------
        beam_forces : bool, optional
            Add ``beam_forces``: each mode's :meth:`beam_forces` (``geartrain modes
            --json --beam-forces``; a 3-D train with beam shafts). Default False.

        Returns
        -------
        dict
            ``train``, ``dofs``, ``frequencies_hz`` (Hz), ``rigid_body``,
            ``dominant_dofs`` (``[dof, kinetic-energy fraction]`` per mode), and for the
            modes of a train ``labels``, ``planetary``, ``planetary_sets``; ``units``.
            With ``beam_forces``, that key: per mode ``{"elements", "peak"}``.
        """
        out = {
            "train": self.train,
            "dofs": list(self.dofs),
            "frequencies_hz": [float(f) for f in self.frequencies_hz],
            "rigid_body": [bool(r) for r in self.rigid],
            "dominant_dofs": [
                [[d, round(p, 4)] for d, p in self.dominant_dofs(i)] for i in range(len(self))
            ],
        }
        out.update(self._described)
        out["units"] = {
            "system": self.units,
            "frequencies_hz": "Hz",
            "dominant_dofs": "fraction of the mode's kinetic energy",
            "angles_deg": "degrees",
        }
        if beam_forces:  # per mode, its elements' face forces (mode_beam.beam_forces)
            per = [self.beam_forces(i) for i in range(len(self))]
            out["beam_forces"] = [{k: f[k] for k in ("elements", "peak")} for f in per]
            parts = ", ".join(f"{k} [{u}]" for k, u in per[0]["units"].items()) if per else ""
            out["units"]["beam_forces"] = f"{parts}; {NORMALISATION}"
        return out

    def _title(self) -> str:
        f = self.frequencies_hz
        span = f", {f[0]:.6g}-{f[-1]:.6g} Hz" if len(f) else ""
        return (
            f"{self.train!r}, {len(self)} modes on {len(self.dofs)} DOF "
            f"({self.n_rigid} rigid){span}, units {self.units or '?'}"
        )

    def summary(self) -> str:
        """The table ``geartrain modes`` prints: each mode's frequency, label (when the
        train is known) and dominant DOFs.

        Returns
        -------
        str
        """
        reduced = len(self.dofs) - len(self)
        extra = f" ({len(self)} modes: rigid connections and massless bodies remove {reduced})"
        lines = [
            f"{self.train}: {len(self.dofs)} DOF{extra if reduced else ''}, "
            f"{self.n_rigid} rigid-body mode(s)"
        ]
        if self._described.get("planetary_sets"):
            lines += use("planetary_set_lines")(self._described["planetary_sets"])
        labels = self.labels
        head = f"{'mode':>4}  {'frequency (Hz)':>14}  "
        head += f"{'label':<52}  " if labels is not None else ""
        lines.append(head + "dominant DOFs (kinetic energy)")
        for i, f in enumerate(self.frequencies_hz):
            dom = ", ".join(f"{d} {p:.0%}" for d, p in self.dominant_dofs(i))
            label = f"{labels[i]:<52}  " if labels is not None else ""
            lines.append(f"{i + 1:>4}  {f:>14.1f}  {label}{dom}")
        return "\n".join(lines)


def of_train(result, train):
    """``result`` (modes of ``train``) with the train's name and unit system, and its
    frozen snapshot (:meth:`GearTrain.snapshot`) for the labels its
    :meth:`~Result.to_dict` and table show.

    Parameters
    ----------
    result : Modes or SpeedModes
    train : GearTrain

    Returns
    -------
    The same ``result``.
    """
    result.train = train.name
    result.units = train.units
    result._source = train.snapshot()  # frozen: the labels describe the train as solved
    return result


def check_rigid_tol(rigid_tol) -> float:
    """``rigid_tol`` as a float in (0, 1), or a ParameterError."""

    tol = check_number("modal analysis", "rigid_tol", rigid_tol)
    if not tol < 1:
        raise ParameterError(f"modal analysis: rigid_tol must be < 1, got {tol!r}")
    return tol


def eigensolution(system: System, rigid_tol: float = RIGID_TOL):
    """``(omega2, shapes, rigid)`` of an assembled system (batched or not).

    Each block of coupled DOFs is solved by the eigensolver, then refined scale by
    scale from element energies (:func:`geartrain.numeric.energy.refine`); its rigid-body
    modes are counted from the elements' deflections
    (:func:`geartrain.numeric.rigid.rigid_counts`), never guessed from a threshold. A
    flexible mode whose ``omega^2`` is below ``rigid_tol`` times the largest is reported
    with a warning: that far below, even the refined value may be off by more than 1e-8.
    """

    rigid_tol = check_rigid_tol(rigid_tol)
    M, K = system.M, system.K
    if not (np.all(np.isfinite(M)) and np.all(np.isfinite(K))):
        raise ParameterError(
            f"train {system.name!r}: {_overflowing(system)}: its mass or stiffness matrix "
            "overflows (a value near 1e308, or products of such values, e.g. k r^2): "
            "rescale the train's units"
        )
    _check_scaled(system)
    red = system.reduction
    T = None if red is None else red.T
    if T is not None:  # rigid connections, massless bodies: solve T^T M T, T^T K T
        Tt = np.swapaxes(T, -1, -2)
        M, K = _symmetric(Tt @ M @ T), _symmetric(Tt @ K @ T)
    blocks = coupled_blocks(M, K)
    counts = rigid_counts(system.groups, M.shape[-1], blocks, T, reduction=red)
    n_phys = system.M.shape[-1]
    lam = np.empty(M.shape[:-1])
    shapes = np.zeros(M.shape[:-2] + (n_phys, M.shape[-1]))
    rigid = np.zeros(M.shape[:-1], dtype=bool)
    col = 0
    multi = [b for b, idx in enumerate(blocks) if len(idx) > 1]
    for b, (idx, lb, sb) in zip(multi, _block_solutions(M, K, [blocks[b] for b in multi])):
        cols = slice(col, col + len(idx))
        if T is None:
            full = np.zeros(M.shape[:-1] + (len(idx),))
            full[..., idx, :] = sb
        else:  # on the physical DOFs: the energies refine them element by element
            full = T[..., :, idx] @ sb
        lam[..., cols], shapes[..., cols], rigid[..., cols] = refine(
            system.groups, system.M, lb, full, counts[..., b]
        )
        col += len(idx)
    single = [b for b, idx in enumerate(blocks) if len(idx) == 1]
    if single:
        d = np.array([blocks[b][0] for b in single], dtype=np.intp)
        cols = np.arange(col, col + len(d))
        free = counts[..., single] > 0  # no element acts on it: a rigid-body mode
        lb, s = _one_dof_blocks(M, K, d)
        if T is None:
            shapes[..., d, cols] = s
        else:
            shapes[..., cols] = T[..., :, d] * s[..., None, :]
        lam[..., cols] = np.where(free, 0.0, lb)
        rigid[..., cols] = free
    lam, shapes, rigid = _sorted(lam, shapes, rigid)
    _warn_unresolved(lam, rigid, rigid_tol)
    return lam, shapes, rigid


def _symmetric(A: np.ndarray) -> np.ndarray:
    return (A + np.swapaxes(A, -1, -2)) / 2


def _extremes(system: System, grp, e: int) -> str:
    """Fields beyond 1e+-100 of instance ``e`` of ``grp`` and of the bodies at its ends
    (an element reads their fields too: a mesh its gears' base radii)."""
    bodies = {
        n: (g, g.names.index(n)) for g in system.groups.values() if g.kind.is_body for n in g.names
    }
    found = []
    for g, i, who in [(grp, e, "")] + [
        (*bodies[b], f"{b}.") for b in grp.ends[e] if b in bodies and not grp.kind.is_body
    ]:
        for f, v in g.fields.items():
            x = np.ravel(v[..., i])
            big = (np.abs(x) > 1e100) | ((x != 0) & (np.abs(x) < 1e-100))
            if big.any():
                found.append(f"{who}{f} = {float(x[np.argmax(big)]):g}")
    return f" ({', '.join(found)})" if found else ""


def _overflowing(system: System) -> str:
    """The first component whose own matrices overflow, else the first DOF whose
    assembled entries do."""
    for grp in system.groups.values():
        for name in ("M", "K"):
            bad = ~np.isfinite(grp.matrix(name)).reshape(
                -1, len(grp.names), *grp.matrix(name).shape[-2:]
            )
            hit = np.flatnonzero(bad.any(axis=(0, 2, 3)))
            if len(hit):
                e = int(hit[0])
                return f"{grp.kind.name} {grp.names[e]!r}{_extremes(system, grp, e)}"
    bad = ~(np.isfinite(system.M) & np.isfinite(system.K))
    i = int(np.argmax(bad.reshape(-1, *bad.shape[-2:]).any(axis=(0, 1))))
    return f"DOF {system.dofs[i]!r}"


def _acting_on(system: System, i: int) -> str:
    """The components whose matrices reach DOF ``i``, with any field beyond 1e+-100
    (the likely culprit of an overflow)."""
    names = []
    for grp in system.groups.values():
        for e in np.flatnonzero((grp.dofs == i).any(axis=1)):
            names.append(f"{grp.kind.name} {grp.names[e]!r}{_extremes(system, grp, int(e))}")
    return ", ".join(names)


def _check_scaled(system: System) -> None:
    """The mass-scaled stiffness ``K_ii / M_ii`` of every DOF must be a finite double
    (for positive semidefinite K it bounds every entry of ``M^-1/2 K M^-1/2``), or the
    eigensolver would meet infinities: name the DOF instead."""
    k = np.abs(np.diagonal(system.K, axis1=-2, axis2=-1))
    m = np.diagonal(system.M, axis1=-2, axis2=-1)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        ratio = k / m
    bad = ~np.isfinite(ratio) | (ratio > 1e300)
    bad = bad.reshape(-1, bad.shape[-1]).any(axis=0) & (m.reshape(-1, m.shape[-1]) > 0).all(0)
    if np.any(bad):
        i = int(np.argmax(bad))
        raise ParameterError(
            f"train {system.name!r}: DOF {system.dofs[i]!r} ({_acting_on(system, i)}): its "
            "stiffness over its mass or inertia overflows a double (a mass near 1e-300, or "
            "a stiffness near 1e300): rescale the train's units"
        )


def _warn_unresolved(lam: np.ndarray, rigid: np.ndarray, rigid_tol: float) -> None:
    top = np.max(lam, axis=-1, keepdims=True)
    soft = ~rigid & (lam <= rigid_tol * top)
    if np.any(soft):
        ratio = float(np.min(np.where(soft, lam / np.where(top > 0, top, 1), np.inf)))
        warn(
            f"a flexible mode's omega^2 is {ratio:.1e} of the largest (below rigid_tol = "
            f"{rigid_tol:.0e}): it is not a rigid-body mode (the elements' deflections "
            "allow none there), but double precision may not resolve its frequency"
        )


def modes_of_system(system: System, rigid_tol: float = RIGID_TOL) -> Modes:
    """Modal analysis of an assembled (unbatched) system."""
    lam, shapes, rigid = eigensolution(system, rigid_tol)
    modes = Modes(list(system.dofs), lam, shapes, rigid, system.M, system.K, train=system.name)
    return modes if system.train is None else of_train(modes, system.train)


def modal_analysis(train: GearTrain, rigid_tol: float = RIGID_TOL) -> Modes:
    """Natural frequencies (Hz, ascending) and mass-normalised mode shapes of ``train``.

    Parameters
    ----------
    train : GearTrain
        The train (validated first).
    rigid_tol : float, optional
        A flexible mode whose omega^2 is below this fraction of the largest is
        reported with a warning (rigid-body modes are counted from the elements'
        deflections, not by this threshold); in (0, 1), default 1e-24.

    Returns
    -------
    Modes
        Frequencies, mass-normalised shapes and the rigid-body mask.

    Examples
    --------
    >>> import geartrain as gt
    >>> m = gt.models.model_a().modes()
    >>> m.n_rigid, round(float(m.frequencies_hz[-1]))
    (1, 7704)
    """

    return modes_of_system(prepare(train), rigid_tol)


provide("modes", modal_analysis)
