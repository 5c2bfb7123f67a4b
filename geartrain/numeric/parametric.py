"""A train with time-varying element stiffness, split into its constant and varying parts.

Every element with a ``variation`` table (:attr:`~geartrain.components.Kind.tables`, a
mesh's stiffness over its cycle: :mod:`geartrain.quantities.variation`) has its potential
energy ``V`` scaled by ``rho_e(tau_e)``, the stiffness relative to its mean at the
element's cycle phase ``tau_e = f_e t`` (``f_e`` its mesh frequency); in a 3-D train
that is the kind's 3-D energy, a helical mesh's tilting term included
(``docs/three_d.md``, *Time-varying stages*). Everything that comes from ``V`` scales
with it: the element's stiffness matrix, the load of its inputs
through ``V`` (an STE), and the elastic part of its force outputs (a mesh force). Its
damping and applied work (friction, whose size is the mean ``mu k epsilon_f``) do not.
So, in the coordinates that the rigid connections leave (``q = T q_r``)::

    M q'' + C q' + (K_0 + sum_e rho_e(f_e t) K_e) q = sum_e rho_e G_e u + G_0 u

with ``K_0 + sum_e K_e`` the mean stiffness, the one every time-invariant analysis uses.
The analyses that read this (stability, periodic steady state, time simulation) need a
mass on every coordinate: massless DOFs left after the rigid constraints are refused.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from geartrain.errors import TopologyError
from geartrain.numeric.assembly import assemble, element_groups
from geartrain.numeric.channels import Channels, build_channels
from geartrain.numeric.kinematics import speeds
from geartrain.quantities.variation import Variation, variation_of

#: The table of an element kind that makes it time-varying.
VARIATION = "variation"

#: The shape of an element split out without a variation table: ``rho = 1``.
CONSTANT = Variation("fourier", cos=np.zeros(0), sin=np.zeros(0))


@dataclass
class VaryingElement:
    """One element whose stiffness varies over its cycle.

    Attributes
    ----------
    name, kind : str
    variation : Variation
        Its stiffness shape relative to the mean, phase included.
    K : ndarray, shape (n, n)
        Its mean stiffness matrix in the reduced coordinates.
    inputs : ndarray of int
        Its input channels (columns of :attr:`Parametric.channels`) whose elastic load
        scales with ``rho``.
    forces : ndarray of int
        Its force outputs (rows of the channels) whose elastic part scales with ``rho``.
    """

    name: str
    kind: str
    variation: Variation
    K: np.ndarray
    inputs: np.ndarray
    forces: np.ndarray


@dataclass
class Parametric:
    """The constant and time-varying parts of a train (see the module docstring).

    Attributes
    ----------
    name : str
        The train's name, for messages.
    dofs : list of str
        The physical DOFs.
    T : ndarray, shape (N, n)
        Physical motion of the reduced coordinates, ``q = T q_r`` (the identity
        without rigid connections).
    M, C, K : ndarray, shape (n, n)
        Reduced mass, element damping and *mean* stiffness.
    K0 : ndarray, shape (n, n)
        The constant part of the stiffness, ``K - sum_e K_e``.
    elements : list of VaryingElement
    channels : Channels
        Inputs and outputs in physical coordinates (as the frequency response's).
    """

    name: str
    dofs: list[str]
    T: np.ndarray
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    K0: np.ndarray
    elements: list[VaryingElement] = field(default_factory=list)
    channels: Channels | None = None

    @property
    def n(self) -> int:
        """Reduced coordinates."""
        return self.M.shape[0]

    def stiffness(self, tau) -> np.ndarray:
        """``K(tau) = K_0 + sum_e rho_e(tau_e) K_e``.

        Parameters
        ----------
        tau : array_like, shape (..., n_elements)
            Each varying element's cycle phase (cycles).

        Returns
        -------
        ndarray, shape (..., n, n)
        """
        tau = np.asarray(tau, dtype=float)
        out = np.broadcast_to(self.K0, tau.shape[:-1] + self.K0.shape).copy()
        for j, e in enumerate(self.elements):
            out += e.variation.relative(tau[..., j])[..., None, None] * e.K
        return out

    def relative(self, tau) -> np.ndarray:
        """Each element's ``rho_e(tau_e)``, shape of ``tau`` ``(..., n_elements)``."""
        tau = np.asarray(tau, dtype=float)
        cols = [e.variation.relative(tau[..., j]) for j, e in enumerate(self.elements)]
        return np.stack(cols, -1) if cols else np.zeros(tau.shape)


def parametric(train, outputs: set[str] | None = None, split=()) -> Parametric:
    """Split ``train`` into its constant and time-varying parts.

    Parameters
    ----------
    train : GearTrain
    outputs : set of str, optional
        Output kinds of the channels (default every one).
    split : collection of str, optional
        Elements (of a kind with a ``variation`` table) to split out even without
        one, with a constant shape ``rho = 1``: the time simulation gives such a mesh
        a backlash (:mod:`geartrain.analysis.simulate`).

    Returns
    -------
    Parametric

    Raises
    ------
    TopologyError
        A train with a massless DOF left after its rigid connections (a time-varying
        analysis integrates every coordinate), naming the DOFs.
    """
    groups = element_groups(train)
    train.validate(groups)
    system = assemble(train, groups, validate=False)
    N = system.n_dof
    red = system.reduction
    T = np.eye(N) if red is None else red.T1
    if red is not None and len(red.condensed):
        names = ", ".join(system.dofs[i] for i in red.condensed)
        raise TopologyError(
            f"train {train.name!r}: a time-varying analysis needs a mass on every "
            f"coordinate, but {names} {'is' if len(red.condensed) == 1 else 'are'} "
            "massless; give it a mass or an inertia, or join it rigidly to one that has"
        )
    ch = build_channels(groups, system.dofs, outputs)
    M, C, K = (T.T @ A @ T for A in (system.M, system.C, system.K))
    elements = []
    for grp in groups.values():
        if VARIATION not in grp.kind.table_names:
            continue
        for i, name in enumerate(grp.names):
            attrs = train.element(name).attrs
            table = attrs.get(VARIATION)
            if table is None and name not in split:
                continue
            where = f"{grp.kind.name} {name!r}"
            Ke = np.zeros((N, N))
            d = grp.dofs[i]
            live = d >= 0
            Ke[np.ix_(d[live], d[live])] = grp.matrix("K")[i][np.ix_(live, live)]
            inputs = [
                j
                for j, (kk, comp, _) in enumerate(ch.inputs)
                if kk == grp.kind.name and comp == name
            ]
            forces = [
                j
                for j, (okind, comp, _) in enumerate(ch.outputs)
                if comp == name and ch.damped[j] and okind in grp.kind.reports
            ]
            elements.append(
                VaryingElement(
                    name,
                    grp.kind.name,
                    CONSTANT if table is None else variation_of(where, table, attrs),
                    T.T @ Ke @ T,
                    np.array(inputs, dtype=int),
                    np.array(forces, dtype=int),
                )
            )
    K0 = K - sum((e.K for e in elements), np.zeros_like(K))
    return Parametric(train.name, list(system.dofs), T, M, C, K, K0, elements, ch)


def cycles_per_revolution(train, elements: list[VaryingElement], input: str) -> np.ndarray:
    """Each varying element's cycles per revolution of body ``input`` (its mesh
    frequency at 60 rpm), from the train's kinematics.

    Parameters
    ----------
    train : GearTrain
    elements : list of VaryingElement
    input : str
        The body whose speed is given.

    Returns
    -------
    ndarray, shape (n_elements,)

    Raises
    ------
    TopologyError
        A varying element whose frequency the kinematics cannot give (no teeth on
        either end), naming it.
    """

    s = speeds(train, input, 60.0)
    out = []
    for e in elements:
        hz = s.mesh_hz.get(e.name)
        if hz is None:
            raise TopologyError(
                f"train {train.name!r}: {e.kind} {e.name!r} varies over its mesh cycle, "
                "but its mesh frequency is unknown: give its gears `teeth`"
            )
        out.append(hz)
    return np.array(out, dtype=float)
