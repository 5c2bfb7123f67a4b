"""Bodies in a frame turning with a planetary carrier: gyroscopic and centripetal terms.

A planetary set whose carrier turns at ``Omega`` (rad/s, counter-clockwise seen from
+z, the sense of :func:`geartrain.numeric.kinematics.speeds`) is analysed in the frame that
turns with its carrier (Lin & Parker 1999; ``../shared/spec/wave2.md`` §2): every member
(sun, ring, carrier, planets) keeps its coordinates ``x, y, theta``, with ``x, y`` now
along axes that turn with the carrier and ``theta`` the rotation relative to the steady
one. Its equations of motion are

    M q'' + Omega G q' + (K - Omega^2 K_Omega) q = f

with ``G`` skew-symmetric (Coriolis) and ``K_Omega`` symmetric (centripetal softening).

**Derived, not typed in.** For every body kind with coordinates ``x`` and ``y`` the
kind's own kinetic energy ``T(v)`` is rewritten in the turning frame, once, in sympy
(:func:`turning_frame`): the velocity of a point at ``(X0 + x, Y0 + y)`` seen from a frame
turning at ``Omega`` is ``(x' - Omega (Y0 + y), y' + Omega (X0 + x))``. Writing the
result as ``1/2 v^T M v + v^T N q + 1/2 q^T P q`` (+ terms linear in ``q`` or ``v``,
which give a steady centrifugal load and no vibration), Lagrange's equations give
``Omega G = N - N^T`` and ``Omega^2 K_Omega = P``. For a rigid body (mass ``m``) this is
``G = [[0, -2m], [2m, 0]]`` on ``x, y`` and ``K_Omega = diag(m, m)``, the rest position
``(X0, Y0)`` drops out (checked), and the rotation takes no term (its angular velocity
``Omega + theta'`` is linear in ``theta'``). The numeric code is generated once per kind
and cached on disk like every other derived matrix (:mod:`geartrain.numeric.codecache`).

**Which bodies turn.** The members of each planetary set
(:func:`geartrain.model.sets.find_sets`, read from the components) whose carrier
turns at the given input speed, each set at its own carrier speed. Every other body stays
in the fixed frame. Two couplings would make the equations time-varying in the turning
frame, and are refused with an error naming the element (:func:`carrier_frame`):

* an element acting on a member's ``x`` or ``y`` whose other end is a body outside the
  set (a mesh from the sun to a gear on a fixed axis); couplings through rotations only
  (a shaft or a coupling on ``theta``) are fine, since a rotation is the same in both
  frames;
* an element from a member to ground whose stiffness or damping on ``x, y`` is not
  isotropic (``kx != ky``): seen from the turning frame it would turn.

Elements between members (meshes, pins, anisotropic pins included) turn with the
carrier and stay constant.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING

import numpy as np

from geartrain.components import GROUND, KINDS, Kind, Symbols
from geartrain.errors import KindError, ParameterError
from geartrain.model.sets import find_sets
from geartrain.numeric import codecache
from geartrain.numeric.codecache import python_source
from geartrain.numeric.derive import on_coordinates
from geartrain.numeric.kinematics import speeds

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain
    from geartrain.numeric.assembly import System

#: The coordinates a turning frame acts on.
PLANE = ("x", "y")
#: In 3-D, the tilts turn with the frame too (a rotation vector in the plane).
TILT = ("theta_x", "theta_y")
#: A carrier turns when its speed per input rpm exceeds this (as the Campbell diagram
#: reads speeds).
TURNING = 1e-9
#: Relative tolerance of the isotropy check of a ground element.
ISOTROPY_TOL = 1e-12
#: rad/s per rpm.
RAD_PER_RPM = 2 * np.pi / 60


def _symbolic(kind: Kind):
    """``(params, G entries, K_Omega entries)`` of ``kind`` in a turning frame: the
    coefficient matrices of ``Omega`` and ``Omega^2`` (module docstring), derived from the
    kind's own kinetic energy."""
    import sympy as sp

    s = Symbols(kind)
    W = sp.Symbol("Omega", real=True)
    X0, Y0 = sp.symbols("X0 Y0", real=True)
    q, v = [s.q[c] for c in kind.coords], [s.v[c] for c in kind.coords]
    # T as the derivation reads it: a kinetic energy written through deflection rates
    # is the same T here as in the mass matrix
    T = on_coordinates(kind, s, kind.energies(s))[0]
    turning = {
        s.v["x"]: s.v["x"] - W * (Y0 + s.q["y"]),
        s.v["y"]: s.v["y"] + W * (X0 + s.q["x"]),
    }
    if {"theta_x", "theta_y"} <= set(kind.coords):
        # 3-D: the tilt (a small rotation vector in the plane, measured along the turning
        # axes) turns with the frame as a position does; its spin part is numeric/spin.py's
        turning[s.v["theta_x"]] = s.v["theta_x"] - W * s.q["theta_y"]
        turning[s.v["theta_y"]] = s.v["theta_y"] + W * s.q["theta_x"]
    Tw = sp.expand(T.xreplace(turning))
    N = sp.Matrix([[Tw.diff(a, b) for b in q] for a in v])
    G = sp.expand((N - N.T) / W)
    K_om = sp.expand(sp.hessian(Tw, q) / W**2)  # P / Omega^2
    M0, Mw = sp.hessian(sp.expand(T), v), sp.hessian(Tw, v)
    for what, m in (("G", G), ("K_Omega", K_om), ("M", Mw - M0)):
        stray = m.free_symbols & {W, X0, Y0}
        if stray or (what == "M" and any(e != 0 for e in m)):
            raise KindError(
                f"component kind {kind.name!r}: its kinetic energy in a turning frame is not "
                f"of the form a turning carrier's analysis needs ({what})"
            )
    params = [s.p[p] for p in kind.params]
    return params, list(G), list(K_om)


def _source(kind: Kind) -> str:

    params, G, K = _symbolic(kind)
    return python_source({"gyroscopic": (params, G), "centripetal": (params, K)})


@cache
def turning_frame(kind: Kind):
    """The numeric turning-frame terms of a body kind with ``x`` and ``y``, or None.

    Returns
    -------
    (gyroscopic, centripetal) or None
        Functions of the kind's parameters (in :attr:`Kind.params` order) returning the
        flat entries of ``G`` and ``K_Omega`` on :attr:`Kind.coords` (per unit ``Omega``
        and ``Omega^2``).
    """
    import types
    from importlib.metadata import version
    from pathlib import Path

    if not kind.is_body or not set(PLANE) <= set(kind.coords):
        return None
    fp = codecache.callable_fingerprint(kind.energies)
    if fp is None:
        module = types.ModuleType(f"geartrain_turning_{kind.name}")
        exec(compile(_source(kind), module.__name__, "exec"), module.__dict__)
    else:
        here = Path(__file__).parents[1]
        key = codecache.source_key(
            "geartrain.gyroscopic",
            version("sympy"),
            Path(__file__).read_bytes(),
            (here / "components" / "base.py").read_bytes(),
            repr((kind.name, kind.coords, dict(kind.params))),
            fp,
        )
        module = codecache.load(key, lambda: _source(kind))
    return module.gyroscopic, module.centripetal


def _body_matrices(grp, rows: np.ndarray):
    """``(G, K_Omega)`` of the instances ``rows`` of body group ``grp``: (n, c, c)."""
    fns = turning_frame(grp.kind)
    c = len(grp.kind.coords)
    values = [np.asarray(grp.params[p])[..., rows] for p in grp.kind.params]
    out = []
    for fn in fns:
        flat = np.zeros((c * c, len(rows)))
        for i, e in enumerate(fn(*values)):
            flat[i] = e
        out.append(flat.T.reshape(len(rows), c, c))
    return out


@dataclass
class CarrierFrame:
    """The turning-frame terms of a train per unit input speed.

    At input speed ``Omega_in`` (rad/s) the train's equations carry ``Omega_in * G`` and
    ``Omega_in^2 * K_Omega`` (each set's terms scaled by its carrier's ratio and its
    square).

    Attributes
    ----------
    input : str
        The body driven.
    carriers : dict of str to float
        Each turning carrier's speed per input speed (signed).
    members : dict of str to tuple of str
        Each turning carrier's set members (in the turning frame).
    central : dict of str to tuple of str
        Each turning carrier's central members (sun, ring, carrier: those present).
    G, K_Omega : ndarray (N, N)
        On the train's physical DOFs.
    """

    input: str
    carriers: dict[str, float]
    members: dict[str, tuple[str, ...]]
    central: dict[str, tuple[str, ...]]
    G: np.ndarray
    K_Omega: np.ndarray

    @property
    def turning(self) -> bool:
        return bool(self.carriers)


def _check_couplings(system: System, members: set[str], carrier: str) -> None:
    """Refuse the couplings that vary with time in the turning frame (module docstring)."""

    def plane_cols(kind, j):
        start = sum(len(cs) for cs in kind.coords[:j])
        return [start + i for i, c in enumerate(kind.coords[j]) if c in PLANE + TILT]

    def end_cols(kind, j):
        start = sum(len(cs) for cs in kind.coords[:j])
        return list(range(start, start + len(kind.coords[j])))

    groups = list(system.groups.values()) + list(getattr(system.groups, "rigid", {}).values())
    for grp in groups:
        kind = KINDS[grp.kind.name]
        if kind.is_body:
            continue
        if any(TILT[0] in cs for cs in grp.kind.coords):
            kind = grp.kind  # a 3-D form: its matrices are on its 3-D coordinates
        rigid = grp is not system.groups.get(kind.name)
        mats = [grp.matrix("Cd")] if rigid else [grp.matrix("K"), grp.matrix("C")]
        for e, ends in enumerate(grp.ends):
            inside = [j for j, b in enumerate(ends) if b in members]
            if not inside:
                continue
            outside = [b for b in ends if b not in members and b != GROUND]
            grounded = any(b == GROUND for b in ends)
            for j in inside:
                cols = plane_cols(kind, j)
                if not cols:
                    continue
                if rigid:
                    blocks = [m[e][:, cols] for m in mats]
                else:
                    blocks = [m[e][np.ix_(cols, cols)] for m in mats] + [
                        m[e][cols, :] for m in mats
                    ]
                acts = any(np.any(b != 0) for b in blocks)
                if not acts:
                    continue
                what = f"{kind.name} {grp.names[e]!r}"
                if outside:
                    raise ParameterError(
                        f"{what} joins {ends[j]!r}, a member of the planetary set of turning "
                        f"carrier {carrier!r}, in x, y (or its tilts) to {outside[0]!r} outside "
                        "the set: in "
                        "the carrier's turning frame that coupling varies with time, which "
                        "the analysis at speed does not model (join them through rotations "
                        "only, e.g. a shaft, or hold the carrier)"
                    )
                if len(cols) == 4:  # 3-D: x, y and the tilts
                    full = [m[e][:, end_cols(kind, j)] if rigid
                            else m[e][np.ix_(end_cols(kind, j), end_cols(kind, j))]
                            for m in mats]  # fmt: skip
                    local = [c - end_cols(kind, j)[0] for c in cols]
                    same = _invariant(full, rigid, local)
                else:
                    same = _isotropic(blocks, rigid, len(cols))
                if grounded and not same:
                    raise ParameterError(
                        f"{what}: its stiffness or damping on {ends[j]!r} (a member of the "
                        f"planetary set of turning carrier {carrier!r}) differs between x "
                        "and y (or, in 3-D, between the tilts, or couples them to z): seen "
                        "from the carrier's turning frame it would turn (vary with time), "
                        "which the analysis at speed does not model; give it equal x and y "
                        "values (kx = ky, cx = cy; ktx = kty)"
                    )


def _invariant(blocks, rigid: bool, cols: list[int]) -> bool:
    """Whether a 3-D element end's matrices (over its coordinates; ``cols`` the ``x, y,
    theta_x, theta_y`` among them) are unchanged by a rotation of the frame about z:
    ``Q^T B Q = B`` with ``Q`` turning ``(x, y)`` and ``(theta_x, theta_y)`` alike (so
    ``kx = ky``, ``ktx = kty``, no ``kxz``); a rigid element holds each pair whole."""
    n = blocks[0].shape[-1]
    c, s = np.cos(1.0), np.sin(1.0)
    Q = np.eye(n)
    for a, b in ((cols[0], cols[1]), (cols[2], cols[3])):
        Q[np.ix_([a, b], [a, b])] = [[c, -s], [s, c]]
    for B in blocks:
        if rigid:
            for a, b in ((cols[0], cols[1]), (cols[2], cols[3])):
                rank = np.linalg.matrix_rank(B[:, [a, b]]) if B.size else 0
                if rank not in (0, 2):
                    return False
            continue
        scale = max(float(np.abs(B).max()), 1e-300)
        if np.abs(Q.T @ B @ Q - B).max() > ISOTROPY_TOL * 10 * scale:
            return False
    return True


def _isotropic(blocks, rigid: bool, n: int) -> bool:
    """A 2 x 2 block of the form ``[[a, -b], [b, a]]`` (it commutes with rotations); a
    rigid element's rows hold both plane coordinates or neither."""
    if n != 2:
        return False
    if rigid:
        rank = np.linalg.matrix_rank(blocks[0]) if blocks[0].size else 0
        return rank in (0, 2)
    for B in blocks[: len(blocks) // 2]:
        scale = max(float(np.abs(B).max()), 1e-300)
        if abs(B[0, 0] - B[1, 1]) > ISOTROPY_TOL * scale or abs(B[0, 1] + B[1, 0]) > (
            ISOTROPY_TOL * scale
        ):
            return False
    return True


def carrier_frame(
    train: GearTrain, system: System, input: str, *, check: bool = True
) -> CarrierFrame:
    """The turning-frame terms of ``train`` (assembled as ``system``) driven at ``input``.

    Parameters
    ----------
    train : GearTrain
    system : System
        Its assembly (one train, not a batch).
    input : str
        The body driven; each set's carrier speed follows from the kinematics.
    check : bool
        Refuse the couplings the turning frame cannot carry (False: at rest, where
        nothing turns and the terms are not used).

    Returns
    -------
    CarrierFrame

    Raises
    ------
    TopologyError
        An unknown input body, or a train whose speed ratios cannot be found.
    ParameterError
        A coupling the turning frame cannot carry (module docstring), naming the element.
    """

    if system.M.ndim != 2:
        raise ParameterError("the analysis at speed takes one train, not a batch of variants")
    unit = speeds(train, input=input, rpm=1.0, groups=system.groups)
    n = len(system.dofs)
    G, K_om = np.zeros((n, n)), np.zeros((n, n))
    carriers, members, central = {}, {}, {}
    index = {d: i for i, d in enumerate(system.dofs)}
    for s in find_sets(train):
        ratio = float(unit.ratios.get(s.carrier, 0.0))
        if abs(ratio) <= TURNING:
            continue
        bodies = set(s.bodies)
        if check:
            _check_couplings(system, bodies, s.carrier)
        carriers[s.carrier], members[s.carrier] = ratio, s.bodies
        central[s.carrier] = s.central
        for grp in system.groups.values():
            if turning_frame(grp.kind) is None:
                continue
            rows = np.array([i for i, b in enumerate(grp.names) if b in bodies], dtype=np.intp)
            if not len(rows):
                continue
            Gb, Kb = _body_matrices(grp, rows)
            for r, g, k in zip(rows, Gb, Kb):
                d = [index.get(f"{grp.names[r]}.{c}", -1) for c in grp.kind.coords]
                live = [i for i, x in enumerate(d) if x >= 0]
                at = np.ix_([d[i] for i in live], [d[i] for i in live])
                G[at] += ratio * g[np.ix_(live, live)]
                K_om[at] += ratio**2 * k[np.ix_(live, live)]
    return CarrierFrame(input, carriers, members, central, G, K_om)
