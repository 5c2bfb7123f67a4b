"""The internal forces of a mode shape along beam shafts (``docs/three_d.md``, *Beam
outputs*, *Of a mode shape*).

For mode ``r`` (``omega_r``, mass-normalised shape ``phi_r``, ``Phi^T M Phi = I``) each
beam element ``e`` with end coordinates ``u_e = phi_r`` on its twelve DOFs carries the
nodal forces ``p_e = K_e u_e - omega_r^2 M_e u_e``: what the shaft before and beyond
exert on it through its two faces while it vibrates in the mode. The elastic part at
end ``b`` is the kind's declared output (:data:`~geartrain.components.beam.BEAM_REPORTS`:
the output rows the derivation made, the rows ``gt.frf`` reports); its part at end ``a``
is the same element stiffness's rows there, and the inertia part the element's own
consistent mass. Nothing of the element's physics is written here: the rows and
matrices come from the kind's energies through its element group.

The consistent inertia belongs in a mode's face forces: without it (``inertia=False``,
``K_e u_e`` alone) the moment at a free end is not zero but the error of the cubic
interpolation (2.8 % of the largest moment with 8 elements, 0.2 % with 32 on a slender
(L/D = 200) free-free beam's first bending mode), and two elements meeting at an unloaded node
disagree by the node's consistent inertia; with it, a free end carries 0 to rounding
and adjoining faces agree.
"""

from __future__ import annotations

import numbers

import numpy as np

from geartrain.components.beam import BEAM_FACES, BEAM_REPORTS
from geartrain.errors import DimensionError, ParameterError
from geartrain.model.beam_shafts import OF_BEAM, parsed
from geartrain.numeric.assembly import prepare
from geartrain.quantities.units import unit_of

#: The parts a face reports, ``(name, output kind, part)``: ``shear_x``, ``shear_y``,
#: ``moment_x``, ``moment_y``, ``axial``, ``torque`` (the output kinds without ``beam_``).
PARTS = tuple(
    (okind.removeprefix("beam_") + (f"_{part}" if part else ""), okind, part)
    for okind, parts in BEAM_REPORTS.items()
    for part in parts
)
#: What the shapes' scale is, for docstrings, results and JSON.
NORMALISATION = "mass-normalised shape (phi^T M phi = 1): forces per unit modal coordinate"


def beam_groups(system) -> list:
    """The element groups of a system whose kind reports every beam output (the beam
    elements of a 3-D train), in the system's order."""
    return [g for g in system.groups.values() if set(BEAM_REPORTS) <= set(g.kind.reports)]


def _system(modes):
    """The assembled system the modes are of: prepared from the train's frozen
    snapshot, which caches it (the modes keep no system: its kinds do not pickle)."""
    if modes._source is None:
        raise ParameterError(
            f"modes of {modes.train!r}: beam forces need the train the modes were solved "
            "for (these are the modes of an assembled system without one)"
        )
    return prepare(modes._source)


def check_mode(modes, mode) -> int:
    """``mode`` as a 0-based index into ``modes``, or a ParameterError naming it."""
    n = len(modes)
    if isinstance(mode, bool) or not isinstance(mode, numbers.Integral) or not 0 <= mode < n:
        raise ParameterError(
            f"modes of train {modes.train!r}: mode must be an integer index from 0 to "
            f"{n - 1} (0-based, ascending frequency), got {mode!r}"
        )
    return int(mode)


def _shafts(system) -> dict[str, str | None]:
    """Each element's beam shaft (``None``: a beam element added on its own)."""
    graph = system.train.graph if system.train is not None else None
    if graph is None:
        return {}
    return {e: d.get(OF_BEAM) for _, _, e, d in graph.edges(keys=True, data=True)}


def _positions(system, grp, shafts: dict) -> np.ndarray:
    """``[z_a, z_b]`` of each element's ends along its shaft: the beam's own node
    positions (0 at its first node); an element on its own (no shaft) spans 0 to its
    length."""
    train = system.train
    z_of = {} if train is None else {
        n: float(z) for b in parsed(train).values() for n, z in zip(b.nodes, b.z)
    }  # fmt: skip
    L = np.asarray(grp.params["L"], dtype=float).reshape(-1)
    out = np.empty((len(grp.names), 2))
    for i, (name, (a, b)) in enumerate(zip(grp.names, grp.ends)):
        on_shaft = shafts.get(name) is not None and a in z_of and b in z_of
        out[i] = (z_of[a], z_of[b]) if on_shaft else (0.0, L[i])
    return out


def _columns(kind) -> dict[str, dict[str, int]]:
    """``{face: {part name: local column}}``: the coordinate each part's report reads,
    at the face's end (the end's offset among the kind's coordinates)."""
    offsets = np.cumsum([0] + [len(c) for c in kind.coords])
    out = {}
    for face, (end, _) in BEAM_FACES.items():
        out[face] = {
            name: int(offsets[end]) + kind.coords[end].index(BEAM_REPORTS[okind][part].deflection)
            for name, okind, part in PARTS
        }
    return out


def beam_forces(modes, mode, shaft=None, inertia=True) -> dict:
    """The internal forces of one mode shape at both faces of every beam element.

    Parameters
    ----------
    modes : Modes
        Modes of a 3-D train with beam shafts.
    mode : int
        0-based mode index (ascending frequency).
    shaft : str, optional
        Only the elements of this beam shaft (its name, ``"s"``); default all.
    inertia : bool, optional
        Include each element's consistent inertia ``-omega^2 M_e u_e`` (default): the
        forces through the faces of the vibrating element. False: the elastic part
        ``K_e u_e`` alone, whose end ``b`` is what ``gt.frf`` reports for that shape.

    Returns
    -------
    dict
        ``mode``, ``frequency_hz``, ``normalisation``, ``with_inertia``, ``elements``
        ``{element: {"beam_shaft", "z": [z_a, z_b], "a": {part: value}, "b": {part:
        value}}}`` along each shaft
        (parts :data:`PARTS`: ``shear_x``, ``shear_y``, ``moment_x``, ``moment_y``,
        ``axial``, ``torque``; signs of ``docs/three_d.md``, *Beam outputs*; 0 for a
        rigid-body mode), ``peak``
        (the face of largest bending moment ``sqrt(M_x^2 + M_y^2)``: ``element``,
        ``face``, ``z``, ``moment``) and ``units``.

    Raises
    ------
    DimensionError
        A planar train (or one without beam shafts), naming the train.
    ParameterError
        A bad ``mode`` index or an unknown ``shaft``, naming the field.
    """
    system = _system(modes)
    groups = beam_groups(system)
    if not groups:
        raise DimensionError(
            f"train {modes.train!r}: beam forces of a mode need a 3-D train with beam "
            'shafts (dimension = "3d", [beams]); this one has no beam element'
            + (" (it is planar)" if getattr(system.train, "dimension", "3d") != "3d" else "")
        )
    r = check_mode(modes, mode)
    if not isinstance(inertia, (bool, np.bool_)):
        raise ParameterError(
            f"modes of train {modes.train!r}: beam forces: inertia must be True or False, "
            f"got {inertia!r}"
        )
    shafts = _shafts(system)
    known = sorted({s for s in shafts.values() if s is not None})
    if shaft is not None and shaft not in known:
        raise ParameterError(
            f"train {modes.train!r}: beam forces: shaft {shaft!r} is not a beam shaft of "
            f"the train (beams: {', '.join(known) or 'none'})"
        )
    # a rigid-body mode (0 Hz) strains nothing: its K u is only the shape's rounding
    phi = np.zeros(len(modes.dofs)) if bool(modes.rigid[r]) else modes.shapes[:, r]
    w2 = float(modes.omega2[r]) if inertia else 0.0
    elements = {}
    for grp in groups:
        u = np.where(grp.dofs >= 0, phi[np.maximum(grp.dofs, 0)], 0.0)  # (n_e, 12)
        elastic = np.einsum("eij,ej->ei", grp.matrix("K"), u)  # K_e u_e, both ends
        inert = w2 * np.einsum("eij,ej->ei", grp.matrix("M"), u)  # omega^2 M_e u_e
        # end b's elastic part: the kind's declared output rows (what gt.frf reports)
        declared = np.einsum("eoj,ej->eo", grp.outputs("Cq"), u)
        out_index = {o: i for i, o in enumerate(grp.numeric.outputs)}
        cols = _columns(grp.kind)
        z = _positions(system, grp, shafts)
        for i, name in enumerate(grp.names):
            if shaft is not None and shafts.get(name) != shaft:
                continue
            faces = {}
            for face, (end, sign) in BEAM_FACES.items():
                values = {}
                for part, okind, p in PARTS:
                    c = cols[face][part]
                    k_u = declared[i, out_index[(okind, p)]] if end == 1 else elastic[i, c]
                    values[part] = float(sign * (k_u - inert[i, c]))
                faces[face] = values
            elements[name] = {
                "beam_shaft": shafts.get(name),
                "z": [float(z[i, 0]), float(z[i, 1])],
                **faces,
            }
    order = sorted(elements, key=lambda e: (str(elements[e]["beam_shaft"]), elements[e]["z"][0]))
    elements = {e: elements[e] for e in order}
    units = modes.units or getattr(system, "units", "")
    force = unit_of("force", units) if units else "?"
    torque = unit_of("torque", units) if units else "?"
    return {
        "mode": r,
        "frequency_hz": float(modes.frequencies_hz[r]),
        "normalisation": NORMALISATION,
        "with_inertia": bool(inertia),
        "elements": elements,
        "peak": _peak(elements),
        "units": {
            "shear_x": force,
            "shear_y": force,
            "axial": force,
            "moment_x": torque,
            "moment_y": torque,
            "torque": torque,
            "z": unit_of("length", units) if units else "?",
        },
    }


def _peak(elements: dict) -> dict | None:
    """The face of the largest bending moment magnitude (None: no element)."""
    best = None
    for name, e in elements.items():
        for k, face in enumerate(BEAM_FACES):
            m = float(np.hypot(e[face]["moment_x"], e[face]["moment_y"]))
            if best is None or m > best["moment"]:
                best = {"element": name, "face": face, "z": e["z"][k], "moment": m}
    return best
