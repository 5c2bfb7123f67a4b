"""Mode labels in an engineer's words, from each mode's energy distribution.

For every mode the strain energy is split by element (each bearing direction, mesh
and shaft) and the kinetic energy by DOF; the label follows from where it sits:

* **rigid body**: no strain energy;
* **coupled torsional/bending, mesh M**: the meshes hold the largest share, M the most;
* **torsional**: the shafts hold the largest share; named by the inertia node that
  carries most kinetic energy (``torsional, driver``), or else by the shaft with most
  strain (``torsional, shaft g1=p2``);
* **bending**: the bearings hold the largest share. The gear and direction whose
  bearing stores most give ``LOA`` (global x) or ``OLOA`` (global y); if a mesh partner
  of that gear also bends in the same direction with at least ``PARTNER_SHARE`` of the
  bearing energy, the pair moves *in phase* (same sign of displacement) or *out of
  phase* across that mesh.

:func:`mode_energies` exposes the fractions so each label can be checked.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .assembly import assemble
from .energy import strain_energies
from .modes import Modes, modes_of_system

#: A mesh partner bends "with" the dominant gear when it holds this share of the
#: bearing strain energy.
PARTNER_SHARE = 0.05


@dataclass(frozen=True)
class ModeLabel:
    """A mode's family and the components it involves.

    ``family`` is one of ``"rigid"``, ``"torsional"``, ``"bending"``, ``"mesh"``.
    """

    family: str
    text: str
    gear: str | None = None
    partner: str | None = None
    direction: str | None = None  # "LOA" (x) or "OLOA" (y)
    phase: str | None = None  # "in-phase" or "out-of-phase"
    mesh: str | None = None
    body: str | None = None
    shaft: str | None = None


@dataclass
class ModeEnergies:
    """Energy fractions of every mode (columns), by element and by DOF.

    ``strain`` maps element labels (``"bearing p1 x"``, ``"mesh p1-g1"``,
    ``"shaft driver=p1"``) to arrays of strain-energy fractions per mode; ``kinetic``
    maps DOF names to kinetic-energy fractions.
    """

    strain: dict[str, np.ndarray]
    kinetic: dict[str, np.ndarray]


def mode_energies(train, modes: Modes | None = None) -> tuple[Modes, ModeEnergies]:
    """Modes of ``train`` and their strain/kinetic energy fractions."""
    system = assemble(train)
    modes = modes_of_system(system) if modes is None else modes
    groups = system.groups
    strain = {}
    if "bearing" in groups:  # each bearing split into its x and y springs
        grp, Phi = groups["bearing"], modes.shapes
        for i, gear in enumerate(grp.names):
            for j, axis in enumerate("xy"):
                k = grp.params["k" + axis][i]
                strain[f"bearing {gear} {axis}"] = 0.5 * k * Phi[grp.dofs[i, j]] ** 2
    others = {k: g for k, g in groups.items() if k != "bearing"}
    for etype, energy in strain_energies(others, modes.shapes).items():
        for i, name in enumerate(groups[etype].names):
            strain[f"{etype} {name}"] = energy[i]
    total = sum(strain.values())
    total = np.where(total > 0, total, 1.0)
    strain = {k: v / total for k, v in strain.items()}
    kinetic = {d: modes.participation[i] for i, d in enumerate(modes.dofs)}
    return modes, ModeEnergies(strain, kinetic)


def _label(train, modes: Modes, e: ModeEnergies, r: int) -> ModeLabel:
    if modes.rigid[r]:
        return ModeLabel("rigid", "rigid body")
    by_kind = {"bearing": 0.0, "mesh": 0.0, "shaft": 0.0}
    for key, frac in e.strain.items():
        by_kind[key.split()[0]] += frac[r]
    family = max(by_kind, key=by_kind.get)

    def top(prefix):
        keys = [k for k in e.strain if k.startswith(prefix)]
        return max(keys, key=lambda k: e.strain[k][r])

    if family == "mesh":
        mesh = top("mesh ").split(" ", 1)[1]
        return ModeLabel("mesh", f"coupled torsional/bending, mesh {mesh}", mesh=mesh)
    if family == "shaft":
        inertias = [f"{n}.theta" for n in train.inertias]
        kin = {d: e.kinetic[d][r] for d in inertias}
        if kin and max(kin.values()) >= 0.5:
            body = max(kin, key=kin.get).split(".")[0]
            return ModeLabel("torsional", f"torsional, {body}", body=body)
        shaft = top("shaft ").split(" ", 1)[1]
        return ModeLabel("torsional", f"torsional, shaft {shaft}", shaft=shaft)

    key = top("bearing ")
    _, gear, axis = key.split()
    direction = "LOA" if axis == "x" else "OLOA"
    share = sum(v[r] for k, v in e.strain.items() if k.startswith("bearing "))
    best = None
    for a, b, d in train.iter_meshes():
        if gear not in (a, b):
            continue
        other = b if gear == a else a
        frac = e.strain.get(f"bearing {other} {axis}", np.zeros(len(modes)))[r]
        if frac >= PARTNER_SHARE * share and (best is None or frac > best[1]):
            best = (other, frac, d["name"])
    if best is None:
        return ModeLabel(
            "bending", f"bending of {gear}, {direction}", gear=gear, direction=direction
        )
    other, _, mesh = best
    i, j = modes.dofs.index(f"{gear}.{axis}"), modes.dofs.index(f"{other}.{axis}")
    phase = "in-phase" if modes.shapes[i, r] * modes.shapes[j, r] > 0 else "out-of-phase"
    text = f"{phase} bending, {gear} and {other} (mesh {mesh}), {direction}"
    return ModeLabel(
        "bending", text, gear=gear, partner=other, direction=direction, phase=phase, mesh=mesh
    )


def label_modes(train, modes: Modes | None = None) -> list[ModeLabel]:
    """A :class:`ModeLabel` for every mode of ``train``, in ascending order."""
    modes, e = mode_energies(train, modes)
    return [_label(train, modes, e, r) for r in range(len(modes))]
