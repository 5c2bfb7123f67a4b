"""Gyroscopic terms of a 3-D train whose rotors spin (``docs/three_d.md``, *Modes at
speed*).

A body or element whose kind declares :attr:`~geartrain.components.Kind.spin` (a rigid
body's ``J theta_x' theta_y``, a beam element's ``int rho J PX' PY dz``: the part of its
kinetic energy linear in a steady spin ``Omega`` about z, per unit ``Omega``) adds
``Omega G`` to the damping term, with ``G = N - N^T`` and ``N = d2 S / dv dq``
(Lagrange's equations of ``Omega S(v, q)``). Each spins at its own speed: the input
speed times its speed ratio from the kinematics (:func:`geartrain.numeric.kinematics.
speeds`; an element at the ratio of its first end). ``G`` is derived once per kind in
sympy from the kind's own ``spin`` expression and its numeric code cached on disk, as
every other derived matrix (:mod:`geartrain.numeric.codecache`).

The frame stays fixed (a shaft's spin is not a carrier's turning): no centripetal term,
and frequencies are those seen from the fixed frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

import numpy as np

from geartrain.components import Kind, Symbols
from geartrain.errors import DimensionError, KindError, ParameterError
from geartrain.model.sets import find_sets
from geartrain.numeric import codecache
from geartrain.numeric.assembly import assemble
from geartrain.numeric.codecache import python_source
from geartrain.numeric.dimension import dimension_of
from geartrain.numeric.gyroscopic import TURNING, CarrierFrame, carrier_frame
from geartrain.numeric.kinematics import speeds

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain
    from geartrain.numeric.assembly import System


def _symbolic(kind: Kind):
    """``(params, G entries)`` of ``kind`` per unit spin, on its local coordinates."""
    import sympy as sp

    s = Symbols(kind)
    q = [s.q[c] for c in kind.local_coords()]
    v = [s.v[c] for c in kind.local_coords()]
    S = sp.expand(kind.spin(s))
    N = sp.Matrix([[S.diff(a, b) for b in q] for a in v])
    G = sp.expand(N - N.T)
    if S != 0:
        poly = sp.Poly(S, *v, *q)
        if any(sum(m[: len(v)]) != 1 or sum(m[len(v) :]) != 1 for m in poly.monoms()):
            raise KindError(
                f"component kind {kind.name!r}: spin must be bilinear in the velocities "
                "and the coordinates"
            )
    return [s.p[p] for p in kind.params], list(G)


@cache
def spin_matrix(kind: Kind):
    """The numeric gyroscopic matrix of ``kind`` (its 3-D form), or None.

    Parameters
    ----------
    kind : Kind

    Returns
    -------
    callable or None
        A function of the kind's parameters (:attr:`Kind.params` order) returning the
        flat entries of ``G`` per unit spin on :meth:`Kind.local_coords`.
    """
    import types
    from importlib.metadata import version
    from pathlib import Path

    if kind.spin is None:
        return None
    fp = codecache.callable_fingerprint(kind.spin)

    def source():
        params, G = _symbolic(kind)
        return python_source({"gyroscopic": (params, G)})

    if fp is None:
        module = types.ModuleType(f"geartrain_spin_{kind.name}")
        exec(compile(source(), module.__name__, "exec"), module.__dict__)
    else:
        key = codecache.source_key(
            "geartrain.spin",
            version("sympy"),
            Path(__file__).read_bytes(),
            repr((kind.name, kind.coords, dict(kind.params))),
            fp,
        )
        module = codecache.load(key, source)
    return module.gyroscopic


@dataclass
class SpinFrame(CarrierFrame):
    """:class:`~geartrain.numeric.gyroscopic.CarrierFrame` of a 3-D train whose rotors
    spin: ``G`` from the spinning members, ``K_Omega`` zero, no carrier.

    Attributes
    ----------
    spinning : dict of str to float
        Each spinning body's speed per input speed (signed).
    """

    spinning: dict[str, float] = field(default_factory=dict)

    @property
    def turning(self) -> bool:
        return bool(self.spinning)


def spin_frame(train: GearTrain, system: System, input: str, *, check: bool = True) -> SpinFrame:
    """The gyroscopic terms of 3-D ``train`` (assembled as ``system``) driven at ``input``.

    Parameters
    ----------
    train : GearTrain
    system : System
        Its assembly (one train).
    input : str
        The body driven; every other body spins at its speed ratio.
    check : bool
        Refuse a turning planetary carrier (False: the caller keeps the modes at rest,
        so the terms are not used).

    Returns
    -------
    SpinFrame
        ``G`` (per unit input speed, rad/s) on the physical DOFs; ``central`` holds the
        spinning bodies with ``x`` and ``y`` (for the whirl direction).
    """
    if system.M.ndim != 2:
        raise ParameterError("the analysis at speed takes one train, not a batch of variants")
    unit = speeds(train, input=input, rpm=1.0, groups=system.groups)
    for s in find_sets(train):
        if check and abs(float(unit.ratios.get(s.carrier, 0.0))) > TURNING:
            # a turning carrier's frame (numeric/gyroscopic.py) is planar: refused rather
            # than solved without its Coriolis and centripetal terms
            raise DimensionError(
                f"the analysis at speed (modes at speed, Campbell diagram, run-up): train "
                f"{train.name!r} is 3-D and carrier {s.carrier!r} turns: the turning "
                "carrier frame models planar trains only so far (a 3-D train at speed "
                "takes spinning rotors on fixed axes; a Campbell diagram with the modes "
                "at rest: at_speed=False, --at-rest)"
            )
    n = len(system.dofs)
    G = np.zeros((n, n))
    spinning: dict[str, float] = {}
    for grp in system.groups.values():
        fn = spin_matrix(grp.kind)
        if fn is None:
            continue
        firsts = grp.names if grp.kind.is_body else [ends[0] for ends in grp.ends]
        ratio = np.array([float(unit.ratios.get(b, 0.0)) for b in firsts])
        c = grp.dofs.shape[1]
        values = [np.asarray(grp.params[p], dtype=float) for p in grp.kind.params]
        flat = np.zeros((c * c, len(firsts)))
        for i, e in enumerate(fn(*values)):
            flat[i] = e
        blocks = flat.T.reshape(len(firsts), c, c) * ratio[:, None, None]
        for d, g, r, b in zip(grp.dofs, blocks, ratio, firsts):
            if abs(r) <= TURNING:
                continue
            live = np.flatnonzero(d >= 0)
            G[np.ix_(d[live], d[live])] += g[np.ix_(live, live)]
            if grp.kind.is_body:
                spinning[b] = float(r)
    plane = {d for d in system.dofs if d.endswith((".x", ".y"))}
    central = {input: tuple(b for b in spinning if f"{b}.x" in plane and f"{b}.y" in plane)}
    return SpinFrame(input, {}, {}, central, G, np.zeros((n, n)), spinning)


def speed_frame(train: GearTrain, system: System, input: str, *, check: bool = True):
    """The terms at speed of ``train`` driven at ``input``: its spinning rotors'
    gyroscopic terms in 3-D (:func:`spin_frame`), its turning carriers' frame in a planar
    train (:func:`geartrain.numeric.gyroscopic.carrier_frame`). Every analysis at speed
    (modes at speed, the Campbell diagram, the forced response and the run-up) takes its
    terms from here, so that they cannot disagree.

    Parameters
    ----------
    train : GearTrain
    system : System
        Its assembly (one train).
    input : str
        The body driven.
    check : bool
        Planar trains: refuse couplings a turning frame cannot carry.

    Returns
    -------
    CarrierFrame
        A :class:`SpinFrame` for a 3-D train.
    """
    if dimension_of(train) == "3d":
        return spin_frame(train, system, input, check=check)
    return carrier_frame(train, system, input, check=check)


# -- time-varying analyses of a 3-D train (stability, periodic state, simulation) --


def spinning_gyroscopic(train: GearTrain, input: str, T=None):
    """The gyroscopic matrix of 3-D ``train``'s spinning rotors per unit input speed, in
    the coordinates ``q = T q_r`` of a time-varying analysis, or None where it has none.

    The terms are :func:`spin_frame`'s, those of every analysis at speed (each kind's
    :attr:`~geartrain.components.Kind.spin` times its speed ratio); a rotor that
    does not turn, or whose tilts are held (``fixed``, the planar limit), adds none.
    Turning carriers are not a frame here: these analyses are in the fixed frame, the
    planar model's.

    Parameters
    ----------
    train : GearTrain
        Frozen (the analysis's snapshot).
    input : str
        The body whose speed is given.
    T : ndarray, shape (N, n), optional
        The reduced coordinates (default: the physical DOFs).

    Returns
    -------
    G : ndarray (n, n) or None
        ``Omega G`` is the gyroscopic term at input speed ``Omega`` (rad/s); None when
        it vanishes (a planar train, held tilts, nothing spinning).
    spinning : list of str
        The spinning bodies whose tilts are both free.
    """
    if dimension_of(train) != "3d":
        return None, []
    system = assemble(train)
    # the terms every analysis at speed takes (turning carriers: not a frame here)
    frame = spin_frame(train, system, input, check=False)
    G = frame.G
    scale = float(np.abs(G).max(initial=0.0))
    if T is not None:
        G = T.T @ G @ T
    if scale == 0.0 or float(np.abs(G).max(initial=0.0)) <= 1e-12 * scale:
        return None, []  # (every spinning rotor's tilt held, or tied to one that is)
    dofs = set(system.dofs)
    owners = [b for b in frame.spinning if {f"{b}.theta_x", f"{b}.theta_y"} <= dofs]
    return G, owners


def refuse_spinning_tilts(train: GearTrain, input: str, T, stage: str) -> None:
    """Refuse a 3-D train whose spinning rotors carry gyroscopic terms
    (:func:`spinning_gyroscopic`) in an analysis that does not model them (stability,
    the periodic state): never numbers without them.

    Parameters
    ----------
    train : GearTrain
        Frozen (the analysis's snapshot).
    input : str
        The body whose speed is given.
    T : ndarray, shape (N, n)
        The reduced coordinates the analysis integrates, ``q = T q_r``.
    stage : str
        What was asked, for the message (``"the stability analysis"``).

    Returns
    -------
    None

    Raises
    ------
    DimensionError
        Naming the spinning rotors with free tilts and the ways out.
    """
    G, names = spinning_gyroscopic(train, input, T)
    if G is None:
        return
    shown = ", ".join(repr(x) for x in names[:6]) + (" ..." if len(names) > 6 else "")
    raise DimensionError(
        f"train {train.name!r} is 3-D and its rotors {shown} spin with both tilts free: "
        f"{stage} does not model their gyroscopic terms (Omega J coupling theta_x and "
        "theta_y) yet; hold their tilts (fixed = [\"theta_x\", \"theta_y\"]), or use "
        "gt.simulate or modes at speed (gt.modes_at_speed), which have them "
        "(docs/three_d.md, Stages)"
    )
