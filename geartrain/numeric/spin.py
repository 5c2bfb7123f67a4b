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
from geartrain.model.beam_shafts import damped_spinning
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


def spin_frame(
    train: GearTrain, system: System, input: str, *, check: bool = True, carriers: bool = False
) -> SpinFrame:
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
    carriers : bool
        Analyse a set whose carrier turns in its carrier's frame (:func:`_turning_sets`;
        the modes at speed); else such a set is refused (``check``) or left out.

    Returns
    -------
    SpinFrame
        ``G`` (per unit input speed, rad/s) on the physical DOFs; ``central`` holds the
        spinning bodies with ``x`` and ``y`` (for the whirl direction).
    """
    if system.M.ndim != 2:
        raise ParameterError("the analysis at speed takes one train, not a batch of variants")
    unit = speeds(train, input=input, rpm=1.0, groups=system.groups)
    turning = [s for s in find_sets(train) if abs(float(unit.ratios.get(s.carrier, 0.0))) > TURNING]
    if turning and check and not carriers:
        # every analysis at speed asks for the carrier frame (carriers=True); a caller
        # that does not is refused rather than solved without it
        raise DimensionError(
            f"the analysis at speed: train {train.name!r} is 3-D and carrier "
            f"{turning[0].carrier!r} turns: its set needs the carrier's frame "
            "(spin_frame(..., carriers=True), as the modes at speed, the Campbell "
            "diagram, the run-up and the forced response at speed take it)"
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
    if not turning or not carriers:
        return SpinFrame(input, {}, {}, central, G, np.zeros((n, n)), spinning)
    return _turning_sets(train, system, input, G, central, spinning)


def _turning_sets(train, system, input, G_spin, central, spinning) -> SpinFrame:
    """A 3-D train whose planetary carriers turn: each set in its carrier's frame.

    The members' translations and tilts are measured along the turning axes
    (:func:`geartrain.numeric.gyroscopic.carrier_frame` on the 3-D forms: Coriolis and
    centripetal terms of the masses and of the diametral inertias), each body's own
    spin term stays that of its absolute speed ``Omega_b`` (``G`` above), and the spin
    axis tilted in a frame turning at ``Omega_c`` adds the stiffness ``J Omega_b
    Omega_c`` on each tilt (the second-order part of ``1/2 J omega_z^2``, ``omega_z =
    Omega_b - Omega_c (theta_x^2 + theta_y^2) / 2 + ...``; docs/three_d.md). The
    frequencies are then those seen from each set's carrier.
    """
    cf = carrier_frame(train, system, input)
    K_om = np.array(cf.K_Omega)
    index = {d: i for i, d in enumerate(system.dofs)}
    for carrier, members in cf.members.items():
        rc = cf.carriers[carrier]
        for b in members:
            i, j = index.get(f"{b}.theta_x"), index.get(f"{b}.theta_y")
            if i is None or j is None or b not in spinning:
                continue
            # the body's polar inertia times its speed: G_spin[theta_x, theta_y] per unit
            # input speed (its spin term J Omega_b theta_x' theta_y)
            j_omega = G_spin[i, j]
            K_om[i, i] -= j_omega * rc  # K - Omega_in^2 K_Omega: + J Omega_b Omega_c
            K_om[j, j] -= j_omega * rc
    merged = {**central, **cf.central}
    return SpinFrame(input, cf.carriers, cf.members, merged, cf.G + G_spin, K_om, spinning)


def speed_frame(
    train: GearTrain, system: System, input: str, *, check: bool = True, carriers: bool = False
):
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
    carriers : bool
        3-D trains: take turning carriers' frames (:func:`spin_frame`).

    Returns
    -------
    CarrierFrame
        A :class:`SpinFrame` for a 3-D train.
    """
    if dimension_of(train) == "3d":
        return spin_frame(train, system, input, check=check, carriers=carriers)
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


def refuse_rotating_damping(train: GearTrain, input: str, element: bool, spinning=None) -> None:
    """Refuse element damping of spinning beams (issue 27) in an analysis at speed: their
    material damping turns with them, and at speed it adds the circulatory stiffness
    ``-Omega C_i E`` that destabilises above the first critical; a train does not model
    that term yet, so every analysis at speed (forced response, run-up, stability,
    periodic state, simulation) refuses rather than computing as if the damping stood
    still.

    Parameters
    ----------
    train : GearTrain
        Frozen (the analysis's snapshot).
    input : str
        The body whose speed is given.
    element : bool
        Whether the analysis takes the elements' own damping (``damping="element"``).
    spinning : mapping of str to float, optional
        Each spinning body's speed per input speed, where the caller has it (its speed
        frame's); default None: from :func:`spin_frame`.

    Returns
    -------
    None

    Raises
    ------
    ParameterError
        Naming the damped spinning beam elements and the ways out.
    """
    if not element or dimension_of(train) != "3d":
        return
    if not damped_spinning(train, dict.fromkeys(train.bodies, 1.0)):
        return  # (no damped beam at all: no speed frame to look up)
    if spinning is None:
        spinning = spin_frame(train, assemble(train), input, check=False).spinning
    names = damped_spinning(train, spinning)
    if names:
        shown = ", ".join(map(repr, names[:4])) + (" ..." if len(names) > 4 else "")
        raise ParameterError(
            f"train {train.name!r}: beam elements {shown} carry material damping and spin: "
            "at speed their rotating (internal) damping adds circulatory terms Omega C_i "
            "that a train does not model yet; use modal or Rayleigh damping at speed, or "
            "the stand-alone rotor (geartrain.numeric.rotor, internal damping) "
            "(docs/three_d.md, Beam material damping)"
        )
