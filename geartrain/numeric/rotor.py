"""A minimal rotor over beam nodes: stack element matrices, whirl at speed, respond.

A stand-alone assembly for shafts built from :mod:`geartrain.numeric.beam` elements,
rigid disks and bearings to ground, so that the beam element can be checked against
published rotors (Friswell et al. 2010, Example 5.9.1) before the 3-D train model
exists; the 3-D model stacks the same element matrices into its own DOF map.

DOFs are named ``"<node>.<coord>"`` (``"s.n0.x"``), six per node in
:data:`geartrain.numeric.beam.NODE_COORDS` order, nodes in beam order then node order.
The equations are ``M q'' + (C + Omega G) q' + K q = f`` (spin ``Omega`` in rad/s about
``+z``). Their eigenvalues come from the first-order form ``A s = lambda B s`` with
``s = (q, q')``, ``A = [[0, I], [-K, -(C + Omega G)]]``, ``B = [[I, 0], [0, M]]``; a
natural frequency is ``|lambda|`` (rad/s), as Friswell et al. and ROSS report it. The
pencil is solved as the standard problem ``B^-1 A`` (``M`` is positive definite).

**Internal (rotating) damping.** A beam's material damping (``Beam.damping``, ``beta``)
turns with the shaft: ``C_i = beta K_e`` acts on the velocity seen in the rotating
frame, ``q' - Omega E q``, where ``E`` turns each node's ``(x, y)`` and ``(theta_x,
theta_y)`` by 90 degrees about ``+z`` (``E (x, y) = (-y, x)``). In the fixed frame the
equations become ``M q'' + (C + C_i + Omega G) q' + (K - Omega C_i E) q = f``: the
circulatory term ``-Omega C_i E`` (skew for an isotropic rotor) destabilises forward
whirl above ``omega_n (1 + c_e / c_i)`` (the Jeffcott rotor, ``tests/test_beam_outputs.py``).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from geartrain.errors import ParameterError, TopologyError
from geartrain.numeric import beam as beam_element
from geartrain.quantities.beams import Beam, Disk

COORDS = beam_element.NODE_COORDS


@dataclass(frozen=True)
class Support:
    """A bearing from a beam node to ground.

    Attributes
    ----------
    node : str
        The beam node (``"s.n0"``).
    stiffness : ndarray
        ``(6, 6)`` on :data:`~geartrain.numeric.beam.NODE_COORDS` (a 5 x 5 over
        ``x, y, z, theta_x, theta_y`` from :mod:`geartrain.geometry.bearings` is
        padded with zero twist stiffness).
    damping : ndarray
        ``(6, 6)``, zero by default.
    name : str
    """

    node: str
    stiffness: np.ndarray
    damping: np.ndarray | None = None
    name: str = ""

    @classmethod
    def isotropic(cls, node: str, k: float, c: float = 0.0, name: str = "") -> Support:
        """A bearing of stiffness ``k`` (and damping ``c``) in ``x`` and ``y`` only.

        Parameters
        ----------
        node : str
        k, c : float
            Radial stiffness and damping.
        name : str

        Returns
        -------
        Support
        """
        return cls(node, np.diag([k, k, 0, 0, 0, 0.0]), np.diag([c, c, 0, 0, 0, 0.0]), name)


def _six(where: str, a) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    if a.shape == (5, 5):
        out = np.zeros((6, 6))
        out[:5, :5] = a
        a = out
    if a.shape != (6, 6):
        raise ParameterError(f"{where}: a bearing matrix must be 5 x 5 or 6 x 6, got {a.shape}")
    if not np.isfinite(a).all():
        raise ParameterError(f"{where}: a bearing matrix must be finite")
    return a


@dataclass(frozen=True)
class Rotor:
    """The assembled matrices of a rotor on beam nodes.

    Attributes
    ----------
    dofs : tuple of str
        ``"<node>.<coord>"`` per row.
    M, K, C, G : ndarray
        ``(n, n)``; ``G`` per unit spin (rad/s).
    nodes : tuple of str
        Node names, in DOF order (six DOFs each).
    Ci : ndarray or None
        ``(n, n)`` internal (rotating) damping, ``beta K_e`` of the damped beams' elements
        (None: none): at spin ``Omega`` it adds ``C_i`` to the damping and the
        circulatory ``-Omega C_i E`` to the stiffness (the module docstring).
    """

    dofs: tuple[str, ...]
    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    G: np.ndarray
    nodes: tuple[str, ...] = field(default=())
    Ci: np.ndarray | None = None

    def turning(self) -> np.ndarray:
        """``E``: each node's ``(x, y)`` and ``(theta_x, theta_y)`` turned by 90 degrees
        about ``+z`` (the rate of a vector fixed in the spinning frame, per unit spin).

        Returns
        -------
        ndarray
            ``(n, n)``.
        """
        e = np.zeros((6, 6))
        e[1, 0] = e[4, 3] = 1.0
        e[0, 1] = e[3, 4] = -1.0
        return np.kron(np.eye(len(self.dofs) // 6), e)

    def at_speed(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """``(K - Omega C_i E, C + C_i + Omega G)``: stiffness and damping at spin
        ``speed`` (rad/s) in the fixed frame.

        Parameters
        ----------
        speed : float

        Returns
        -------
        tuple of ndarray
        """
        if self.Ci is None:
            return self.K, self.C + speed * self.G
        return self.K - speed * self.Ci @ self.turning(), self.C + self.Ci + speed * self.G

    def index(self, node: str, coord: str) -> int:
        """The row of ``coord`` at ``node``.

        Parameters
        ----------
        node, coord : str

        Returns
        -------
        int
        """
        return self.nodes.index(node) * 6 + COORDS.index(coord)


def assemble(
    beams: Mapping[str, Beam] | Iterable[Beam],
    disks: Iterable[Disk] = (),
    supports: Iterable[Support] = (),
    **element_options,
) -> Rotor:
    """Stack beam elements, disks and bearings into a rotor's matrices.

    Parameters
    ----------
    beams : mapping or iterable of Beam
        From :func:`geartrain.quantities.beams.parse_beams` (or built directly).
    disks : iterable of Disk
    supports : iterable of Support
    **element_options
        Passed to :func:`geartrain.numeric.beam.timoshenko` (``shear_deformation``,
        ``rotary_inertia``); each beam's own ``shear`` formula is used.

    Returns
    -------
    Rotor
    """
    beams = list(beams.values()) if isinstance(beams, Mapping) else list(beams)
    nodes = tuple(n for b in beams for n in b.nodes)
    if len(set(nodes)) != len(nodes):
        raise TopologyError("beams: two beams share a node name")
    where = {n: i for i, n in enumerate(nodes)}
    size = 6 * len(nodes)
    M, K, C, G, Ci = (np.zeros((size, size)) for _ in range(5))
    for b in beams:
        el = beam_element.timoshenko(
            b.length,
            b.outer_diameter,
            b.inner_diameter,
            b.youngs_modulus,
            b.shear_modulus,
            b.density,
            shear=b.shear,
            **element_options,
        )
        for e, (n1, n2) in enumerate(b.elements):
            rows = np.r_[6 * where[n1] : 6 * where[n1] + 6, 6 * where[n2] : 6 * where[n2] + 6]
            ix = np.ix_(rows, rows)
            M[ix] += el.M[e]
            K[ix] += el.K[e]
            G[ix] += el.G[e]
            Ci[ix] += getattr(b, "damping", 0.0) * el.K[e]
    disks = list(disks)
    if disks:
        md, gd = beam_element.disk(
            [d.mass for d in disks],
            [d.polar_inertia for d in disks],
            [d.diametral_inertia for d in disks],
        )
        for d, m, g in zip(disks, md, gd):
            if d.at not in where:
                raise TopologyError(f"disk {d.name!r}: at = {d.at!r} is no beam node")
            s = slice(6 * where[d.at], 6 * where[d.at] + 6)
            M[s, s] += m
            G[s, s] += g
    for sup in supports:
        w = f"bearing {sup.name or sup.node!r}"
        if sup.node not in where:
            raise TopologyError(f"{w}: node {sup.node!r} is no beam node")
        s = slice(6 * where[sup.node], 6 * where[sup.node] + 6)
        K[s, s] += _six(w, sup.stiffness)
        if sup.damping is not None:
            C[s, s] += _six(w, sup.damping)
    dofs = tuple(f"{n}.{c}" for n in nodes for c in COORDS)
    return Rotor(dofs, M, K, C, G, nodes, Ci if Ci.any() else None)


@dataclass(frozen=True)
class Whirl:
    """Eigenvalues and right/left eigenvectors of a rotor at one speed.

    Attributes
    ----------
    speed : float
        Spin, rad/s.
    eigenvalues : ndarray
        ``lambda_r`` (rad/s), one of each conjugate pair (``Im >= 0``), sorted by
        ``|lambda|``, rigid-body (zero) ones left out.
    wn : ndarray
        Natural frequencies ``|lambda_r|`` (rad/s).
    shapes : ndarray
        ``(n, r)`` displacement parts of the right eigenvectors.
    """

    speed: float
    eigenvalues: np.ndarray
    wn: np.ndarray
    shapes: np.ndarray


def _first_order(rotor: Rotor, speed: float) -> np.ndarray:
    """``B^-1 A = [[0, I], [-M^-1 K, -M^-1 (C + Omega G)]]``: a standard eigenproblem
    (M is positive definite), several times cheaper than the generalised one."""
    n = len(rotor.dofs)
    factor = scipy.linalg.cho_factor(rotor.M)
    lower = -scipy.linalg.cho_solve(factor, np.hstack(rotor.at_speed(speed)))
    return np.block([[np.zeros((n, n)), np.eye(n)], [lower]])


def whirl(rotor: Rotor, speed: float = 0.0, rigid_tol: float = 1e-6) -> Whirl:
    """The complex eigenvalues of the rotor spinning at ``speed``.

    Parameters
    ----------
    rotor : Rotor
    speed : float
        Spin ``Omega`` in rad/s.
    rigid_tol : float
        Eigenvalues with ``|lambda|`` below ``rigid_tol`` times the largest are rigid-body
        motions (a free axial or twist motion) and left out.

    Returns
    -------
    Whirl
    """
    lam, vec = np.linalg.eig(_first_order(rotor, speed))
    scale = np.abs(lam[np.isfinite(lam)]).max()
    keep = np.isfinite(lam) & (np.abs(lam) > rigid_tol * scale) & (lam.imag >= 0)
    lam, vec = lam[keep], vec[:, keep]
    order = np.lexsort((lam.imag, np.abs(lam)))
    lam, vec = lam[order], vec[:, order]
    return Whirl(float(speed), lam, np.abs(lam), vec[: len(rotor.dofs)])


def receptance(
    rotor: Rotor,
    speed: float,
    omega: Sequence[float],
    inputs: Sequence[int],
    outputs: Sequence[int] | np.ndarray,
    method: str = "modal",
) -> np.ndarray:
    """Receptances ``H[k, o, i] = q_o / f_i`` at forcing frequencies ``omega``.

    Parameters
    ----------
    rotor : Rotor
    speed : float
        Spin, rad/s (gyroscopic terms at this speed).
    omega : sequence of float
        Forcing frequencies, rad/s.
    inputs : sequence of int
        DOF rows that carry a unit force.
    outputs : sequence of int or ndarray
        DOF rows read out, or a ``(p, n)`` matrix of output rows (e.g. bearing forces
        ``K_b`` rows), applied to ``q``.
    method : {"modal", "direct"}
        ``"modal"``: the first-order form diagonalised once (``B^-1 A V = V Lambda``),
        ``H = C_o V diag(1 / (i omega - lambda)) (V^-1 B^-1)_inputs``, vectorised over
        frequency; ``"direct"``: one dense solve of ``(K - omega^2 M + i omega (C +
        Omega G)) q = f`` per frequency (the reference). A rotor free to move as a
        rigid body (no axial or twist support) has a defective zero eigenvalue, which
        the modal path cannot diagonalise accurately: support it, or use ``"direct"``.

    Returns
    -------
    ndarray
        ``(len(omega), p, len(inputs))`` complex.
    """
    n = len(rotor.dofs)
    omega = np.asarray(omega, dtype=float)
    out = np.asarray(outputs)
    rows = np.eye(n)[out] if out.ndim == 1 else out.astype(float)
    inputs = np.asarray(inputs, dtype=int)
    if method == "direct":
        stiff, damp = rotor.at_speed(speed)
        f = np.zeros((n, len(inputs)))
        f[inputs, np.arange(len(inputs))] = 1.0
        res = np.empty((len(omega), rows.shape[0], len(inputs)), dtype=complex)
        for k, w in enumerate(omega):
            z = stiff - w**2 * rotor.M + 1j * w * damp
            res[k] = rows @ np.linalg.solve(z, f)
        return res
    if method != "modal":
        raise ParameterError(f"receptance: method {method!r}: expected 'modal' or 'direct'")
    lam, vec = np.linalg.eig(_first_order(rotor, speed))
    # state force: s' = B^-1 A s + (0, M^-1 f); modal coordinates eta = V^-1 s
    force = np.zeros((2 * n, len(inputs)))
    force[n:] = scipy.linalg.cho_solve(scipy.linalg.cho_factor(rotor.M), np.eye(n)[:, inputs])
    left = np.linalg.solve(vec, force)
    right = rows @ vec[:n]
    # each mode's output-by-input residue, flattened: one matrix product per block
    residues = (right.T[:, :, None] * left[:, None, :]).reshape(len(lam), -1)
    out = np.empty((len(omega), residues.shape[1]), dtype=complex)
    step = max(1, 2**21 // len(lam))  # frequencies per block: about 32 MB of 1/(i w - l)
    for k in range(0, len(omega), step):
        out[k : k + step] = (1.0 / (1j * omega[k : k + step, None] - lam[None, :])) @ residues
    return out.reshape(len(omega), rows.shape[0], len(inputs))
