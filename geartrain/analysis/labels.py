"""Mode labels in an engineer's words, from each mode's energy distribution.

For every mode the strain energy is split by element deflection (each bearing
direction, each mesh, each shaft) and the kinetic energy by DOF; each kind's share goes
to its label family (:attr:`Kind.family`), and the label follows from where it sits:

* **rigid body**: no strain energy;
* **coupled torsional/bending, mesh M**: the ``mesh`` family holds the largest share,
  M the most;
* **torsional**: the ``torsional`` family holds the largest share; named by the purely
  rotational body (an inertia) that carries most kinetic energy (``torsional,
  driver``), or else by the element with most strain (``torsional, shaft g1=p2``);
* **bending**: the ``bending`` family (bearings) holds the largest share. The body whose
  support deflection stores most names the mode, with its direction: ``LOA`` or ``OLOA``
  when the body's meshes share a line of action (the direction of the dominant
  deflection is read against it: along within 45 degrees is LOA), else the global
  ``x`` or ``y``. If a mesh partner of that body also bends along the same deflection
  with at least ``PARTNER_SHARE`` of the support energy, the pair moves *in phase*
  (same sign of displacement) or *out of phase* across that mesh.

* **axial** and **tilting** (3-D trains, ``docs/three_d.md``): the bodies' z, or
  their theta_x and theta_y, hold at least ``MOTION_SHARE`` of the kinetic energy;
  named by the body with most of it (``axial, p1``, ``tilting, g1``);

* **a family of a kind's own** (any other :attr:`Kind.family`, e.g. a user's
  ``"axial"``): that family holds the largest share; named by it and its element
  with most strain (``axial, thrust_pad p1``).

The families are those the registered kinds declare (in registry order), not a list
kept here: a kind from outside brings its own.

A mode of a planetary set with equally spaced identical planets is named by its
family in the set instead (:mod:`geartrain.analysis.families`): ``rotational``,
``translational pair`` or ``planet mode xM`` (M = N - 3 when more than one), ``...,
planetary set on <carrier>``, when the set holds at least ``SET_SHARE`` of the mode's
kinetic energy. A set without that structure is labelled by its energies as above.

:func:`mode_energies` exposes the fractions so each label can be checked.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from geartrain.analysis.families import set_modes
from geartrain.analysis.modes import Modes, modes_of_system
from geartrain.components import label_families
from geartrain.model.services import provide
from geartrain.model.sets import find_sets
from geartrain.numeric.assembly import assemble, frozen
from geartrain.numeric.channels import lines_of_action, same_direction
from geartrain.numeric.energy import deflection_energies

#: A mesh partner bends "with" the dominant gear when it holds this share of the
#: support strain energy.
PARTNER_SHARE = 0.05

#: A mode is named after a planetary set's family when the set holds this share of
#: its kinetic energy.
SET_SHARE = 0.5


@dataclass(frozen=True)
class ModeLabel:
    """A mode's family and the components it involves.

    ``family`` is one of ``"rigid"``, ``"torsional"``, ``"bending"``, ``"mesh"``, a
    family a registered kind declares (then ``element`` names the element with most
    strain), or for a mode of a planetary set with the cyclic structure,
    ``"rotational"``, ``"translational"``, ``"planet"``. ``planetary`` is that family also for a
    rigid-body mode, ``multiplicity`` the family's (1, 2 or N - 3) and ``carrier`` the
    set's carrier; all three None for any other mode.
    """

    family: str
    text: str
    gear: str | None = None
    partner: str | None = None
    direction: str | None = None  # "LOA"/"OLOA", or "x"/"y" without a common LOA
    phase: str | None = None  # "in-phase" or "out-of-phase"
    mesh: str | None = None
    body: str | None = None
    shaft: str | None = None
    planetary: str | None = None  # "rotational", "translational" or "planet"
    multiplicity: int | None = None
    carrier: str | None = None
    element: str | None = None  # the element naming a mode of a kind's own family


@dataclass
class ModeEnergies:
    """Energy fractions of every mode (columns), by element deflection and by DOF.

    ``strain`` maps element labels to arrays of strain-energy fractions per mode:
    ``"<kind> <name>"`` for an element with one deflection (``"mesh p1-g1"``,
    ``"shaft driver=p1"``), ``"<kind> <name> <deflection>"`` for one with several
    (``"bearing p1 x"``); ``kinetic`` maps DOF names to kinetic-energy fractions.
    ``family`` maps each strain label to its kind's label family and ``where`` to
    ``(kind, element name, deflection, ends, axis)``, ``axis`` the unit direction
    ``(x, y)`` in which the deflection moves its first body (``None`` if it moves it
    in neither).
    """

    strain: dict[str, np.ndarray]
    kinetic: dict[str, np.ndarray]
    family: dict[str, str | None]
    where: dict[str, tuple]
    meshes_at: dict[str, list] = None  # body -> [(mesh-family element, ends)]
    lines: dict = None  # body -> {element: LOA angle}, from the same element groups


def mode_energies(train, modes: Modes | None = None) -> tuple[Modes, ModeEnergies]:
    """Modes of ``train`` and their strain/kinetic energy fractions."""

    train = frozen(train)  # read once: a prepared system or a snapshot
    system = assemble(train)
    modes = modes_of_system(system) if modes is None else modes
    strain, family, where = {}, {}, {}
    for kname, energy in deflection_energies(system.groups, modes.shapes).items():
        grp = system.groups[kname]
        springs = list(grp.numeric.springs)
        Cd = grp.matrix("Cd")
        for i, name in enumerate(grp.names):
            for j, d in enumerate(springs):
                key = f"{kname} {name}" + (f" {d}" if len(springs) > 1 else "")
                strain[key] = energy[i, j]
                family[key] = grp.kind.label_family(d)
                where[key] = (kname, name, d, grp.ends[i], _axis(grp.kind, Cd[i, j]))
    total = sum(strain.values())
    total = np.where(total > 0, total, 1.0)
    strain = {k: v / total for k, v in strain.items()}
    kinetic = {d: modes.participation[i] for i, d in enumerate(modes.dofs)}
    meshes_at: dict[str, list] = {}
    for grp in system.groups.values():
        if grp.kind.family == "mesh":
            for name, ends in zip(grp.names, grp.ends):
                for b in ends:
                    meshes_at.setdefault(b, []).append((name, ends))
    lines = lines_of_action(system.groups)
    return modes, ModeEnergies(strain, kinetic, family, where, meshes_at, lines)


def _axis(kind, row) -> tuple[float, float] | None:
    """The unit direction in the plane in which a deflection (its row of ``Cd``) moves
    the element's first body, from the kind's coordinates; None if it moves it in
    neither x nor y."""
    if kind.is_body:
        return None
    local = kind.local_coords()
    role = kind.ends[0]
    u = [row[local.index(f"{c}_{role}")] if f"{c}_{role}" in local else 0.0 for c in "xy"]
    norm = float(np.hypot(*u))
    return None if norm == 0 else (round(u[0] / norm, 12), round(u[1] / norm, 12))


def _direction(body: str, deflection: str, axis, lines) -> str:
    """LOA/OLOA of the body's dominant support deflection against its meshes' common
    line of action (along within 45 degrees is LOA); without one, the global axis
    nearer the deflection's direction."""
    if axis is None:
        return deflection
    psi = list(lines.get(body, {}).values())
    if not psi or not all(same_direction(p, psi[0]) for p in psi):
        return "x" if abs(axis[0]) >= abs(axis[1]) else "y"
    n = (np.cos(psi[0]), np.sin(psi[0]))
    return "LOA" if abs(n[0] * axis[0] + n[1] * axis[1]) >= np.sqrt(0.5) else "OLOA"


def _along(modes: Modes, body: str, axis, r: int) -> float:
    """The body's motion in mode ``r`` along ``axis``."""
    out = 0.0
    for c, a in zip("xy", axis or (0.0, 0.0)):
        dof = f"{body}.{c}"
        if a and dof in modes.dofs:
            out += a * modes.shapes[modes.dofs.index(dof), r]
    return out


class _Shares:
    """The strain fractions of every mode as arrays, so that each mode's family and
    its top element are looked up, not searched (labels cost O(N) a mode)."""

    def __init__(self, train, modes: Modes, e: ModeEnergies):
        self.keys = list(e.strain)
        n = len(modes)
        S = np.array([e.strain[k] for k in self.keys]).reshape(len(self.keys), n)
        # every family of the registry (a family with no element here holds 0), in
        # registry order: the built-in ones come first, bending, mesh, torsional
        self.families = label_families()
        self.family_sum = np.zeros((len(self.families), n))
        self.top: dict[str, np.ndarray] = {}
        for f, fam in enumerate(self.families):
            idx = np.array([i for i, k in enumerate(self.keys) if e.family[k] == fam], np.intp)
            if len(idx):
                for i in idx:  # in key order, as the fractions were formed
                    self.family_sum[f] += S[i]
                self.top[fam] = idx[np.argmax(S[idx], axis=0)]
        self.rotors = [b for b in train.bodies if train.coords(b) == ("theta",)]
        self.rotor_kinetic = np.array([e.kinetic[f"{b}.theta"] for b in self.rotors])

    def family(self, r: int) -> str:
        return self.families[int(np.argmax(self.family_sum[:, r]))]

    def top_key(self, fam: str, r: int) -> str:
        return self.keys[int(self.top[fam][r])]


#: A mode of a 3-D train is axial (tilting) when its z (theta_x and theta_y)
#: coordinates hold this share of its kinetic energy.
MOTION_SHARE = 0.5


def _motion(train, e: ModeEnergies, r: int) -> ModeLabel | None:
    """A 3-D train's mode named by its motion out of the plane: ``axial, <body>`` when
    the bodies' z hold most of its kinetic energy, ``tilting, <body>`` when their
    theta_x and theta_y do (the body with most of it named); None otherwise (the mode
    is labelled as a planar one is). Whirl (forward or backward) needs the rotors
    spinning: at rest an axisymmetric rotor's two tilting modes are one pair."""
    if getattr(train, "dimension", "2d") == "2d":
        return None
    for family, coords in (("axial", ("z",)), ("tilting", ("theta_x", "theta_y"))):
        share: dict[str, float] = {}
        for dof, k in e.kinetic.items():
            body, _, c = dof.rpartition(".")
            if c in coords:
                share[body] = share.get(body, 0.0) + float(k[r])
        if share and sum(share.values()) >= MOTION_SHARE:
            body = max(share, key=share.get)
            return ModeLabel(family, f"{family}, {body}", body=body)
    return None


def _label(train, modes: Modes, e: ModeEnergies, r: int, lines, supports, shares) -> ModeLabel:
    if modes.rigid[r]:
        return ModeLabel("rigid", "rigid body")
    motion = _motion(train, e, r)
    if motion is not None:
        return motion
    family = shares.family(r)

    def top(fam):
        return shares.top_key(fam, r)

    if family == "mesh":
        mesh = e.where[top("mesh")][1]
        return ModeLabel("mesh", f"coupled torsional/bending, mesh {mesh}", mesh=mesh)
    if family == "torsional":
        if shares.rotors:
            k = int(np.argmax(shares.rotor_kinetic[:, r]))
            if shares.rotor_kinetic[k, r] >= 0.5:
                body = shares.rotors[k]
                return ModeLabel("torsional", f"torsional, {body}", body=body)
        kname, shaft = e.where[top("torsional")][:2]
        return ModeLabel("torsional", f"torsional, {kname} {shaft}", shaft=shaft)
    if family != "bending":  # a family of a kind's own: named by its top element
        kname, element = e.where[top(family)][:2]
        return ModeLabel(family, f"{family}, {kname} {element}", element=element)

    key = top("bending")
    kname, support, deflection, ends, axis = e.where[key]
    gear = ends[0]
    direction = _direction(gear, deflection, axis, lines)
    share = shares.family_sum[shares.families.index("bending"), r]
    best = None
    for mesh, ends_m in e.meshes_at.get(gear, ()):
        other = ends_m[1] if ends_m[0] == gear else ends_m[0]
        for k2 in supports.get((other, axis), ()):
            frac = e.strain[k2][r]
            if frac >= PARTNER_SHARE * share and (best is None or frac > best[1]):
                best = (other, frac, mesh)
    if best is None:
        return ModeLabel(
            "bending", f"bending of {gear}, {direction}", gear=gear, direction=direction
        )
    other, _, mesh = best
    same = _along(modes, gear, axis, r) * _along(modes, other, axis, r) > 0
    phase = "in-phase" if same else "out-of-phase"
    text = f"{phase} bending, {gear} and {other} (mesh {mesh}), {direction}"
    return ModeLabel(
        "bending", text, gear=gear, partner=other, direction=direction, phase=phase, mesh=mesh
    )


def label_modes(train, modes: Modes | None = None) -> list[ModeLabel]:
    """A :class:`ModeLabel` for every mode of ``train``, in ascending order."""

    train = frozen(train)  # read once: a prepared system or a snapshot
    modes, e = mode_energies(train, modes)
    lines = e.lines
    supports: dict[tuple[str, str], list[str]] = {}
    for key, (_, _, _, ends, axis) in e.where.items():
        if e.family[key] == "bending":
            supports.setdefault((ends[0], axis), []).append(key)
    shares = _Shares(train, modes, e)
    labels = [_label(train, modes, e, r, lines, supports, shares) for r in range(len(modes))]
    # the families of a set (Lin & Parker's) are those of planar motion: a 3-D train's
    # modes are labelled by their energies and motion (Eritenel & Parker's 3-D
    # families are not classified yet)
    planar = getattr(train, "dimension", "2d") == "2d"
    sets = [set_modes(train, modes, s) for s in find_sets(train)] if planar else []
    for r in range(len(modes)):
        named = [sm for sm in sets if sm.family[r] is not None and sm.share[r] >= SET_SHARE]
        if named:
            labels[r] = _set_label(labels[r], max(named, key=lambda sm: sm.share[r]), r)
    return labels


def _set_label(label: ModeLabel, sm, r: int) -> ModeLabel:
    """Mode ``r``'s label by its family in a planetary set (:class:`SetModes` ``sm``)."""
    family = sm.family[r]
    m = sm.multiplicity[family]
    words = {
        "rotational": "rotational",
        "translational": "translational pair" if m == 2 else "translational",
        "planet": f"planet mode x{m}" if m > 1 else "planet mode",
    }[family]
    text = f"{words}, planetary set on {sm.set.carrier}"
    if label.family == "rigid":
        family, text = "rigid", f"rigid body, {text}"
    return ModeLabel(family, text, planetary=sm.family[r], multiplicity=m, carrier=sm.set.carrier)


def planetary_sets(train, modes: Modes) -> list[dict]:
    """The train's planetary sets as plain data: members, planet angles (degrees) and
    whether their modes have the families (else why not), as ``geartrain modes --json``
    prints them under ``planetary_sets``.

    Parameters
    ----------
    train : GearTrain
    modes : Modes
        Its modes.

    Returns
    -------
    list of dict
        ``carrier``, ``sun``, ``ring``, ``planets``, ``angles_deg``, ``families`` (bool)
        and ``broken`` (why not, or None) per set.
    """
    import math

    out = []
    for s in find_sets(train):
        if getattr(train, "dimension", "2d") != "2d":
            broken = "a 3-D train: its set families are not classified yet (docs/three_d.md)"
        else:
            broken = set_modes(train, modes, s).broken
        out.append(
            {
                "carrier": s.carrier,
                "sun": s.sun,
                "ring": s.ring,
                "planets": list(s.planets),
                "angles_deg": [math.degrees(a) for a in s.angles],
                "families": broken is None,
                "broken": broken,
            }
        )
    return out


def describe_modes(train, modes: Modes) -> dict:
    """What a train adds to its modes' plain data: each mode's label and planetary
    family, and its planetary sets (the ``labels``, ``planetary`` and
    ``planetary_sets`` of ``geartrain modes --json``; :meth:`Modes.to_dict`).

    Parameters
    ----------
    train : GearTrain
    modes : Modes
        Its modes.

    Returns
    -------
    dict
        ``labels`` (list of str), ``planetary`` (per mode None or ``family``,
        ``multiplicity``, ``carrier``) and ``planetary_sets`` (:func:`planetary_sets`).
    """
    labels = label_modes(train, modes)
    return {
        "labels": [lb.text for lb in labels],
        "planetary": [
            None
            if lb.planetary is None
            else {"family": lb.planetary, "multiplicity": lb.multiplicity, "carrier": lb.carrier}
            for lb in labels
        ],
        "planetary_sets": planetary_sets(train, modes),
    }


def planetary_set_lines(sets: list[dict]) -> list[str]:
    """One line of text per planetary set of :func:`planetary_sets` (as ``geartrain
    modes`` prints them above its table).

    Parameters
    ----------
    sets : list of dict

    Returns
    -------
    list of str
    """
    lines = []
    for s in sets:
        parts = ", ".join(f"{k} {s[k]}" for k in ("sun", "ring") if s[k]) or "no sun or ring"
        how = (
            "modes labelled by family (rotational, translational, planet)"
            if s["families"]
            else f"modes labelled by energy: {s['broken']}"
        )
        n = len(s["planets"])
        lines.append(f"planetary set on {s['carrier']}: {n} planets, {parts}; {how}")
    return lines


# Modes describe themselves through these services (labels import modes, not back)
provide("describe_modes", describe_modes)
provide("planetary_set_lines", planetary_set_lines)
