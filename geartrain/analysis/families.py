"""Mode families of planetary sets, read from the mode shapes and their multiplicities.

With N equally spaced identical planets a set is cyclically symmetric, and each of its
modes belongs to one family (Lin & Parker 1999; ``../shared/spec/wave2.md`` §2):

* **rotational** (single): the central members (sun, ring, carrier) only rotate, and
  every planet moves alike in its own radial/tangential frame;
* **translational** (degenerate pairs): the central members only translate, and the
  planets' motions follow ``cos psi_n`` and ``sin psi_n`` round the set;
* **planet** (multiplicity N - 3, N >= 4): the central members stay still.

The families are read from the shapes, in lengths (``x``, ``y`` and ``r theta``, r the
body's radius), with the planets' motions resolved into harmonics round the set (the
part every planet shares, the ``cos psi_n``/``sin psi_n`` part, the rest): each family
moves in its own blocks of these coordinates (:data:`KEEP`), and a part counts as still
below ``SHAPE_TOL`` of the set's motion. The modes at one frequency are read together,
since any combination of them is a mode: of the space they span, the part in each
family's blocks is that many modes of the family (a set without sun, or without ring,
on isotropic pins has a rotational and a planet mode at one frequency, a planet
moving across its one mesh on its pin alone).

The structure holds when the modes at every frequency the set takes part in (a
kinetic-energy share of ``SHARE_MIN`` or more; rigid-body modes apart) are whole
families, translational modes come in pairs and planet modes in groups of N - 3.
Otherwise (planets not equally spaced, not identical, a support that is not isotropic
...) no mode of the set gets a family: the structure is not forced on a set that does
not have it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from geartrain.model.sets import RecognisedSet
from geartrain.model.sizes import radii

#: A part of a mode's motion counts as still below this fraction of the set's motion.
SHAPE_TOL = 1e-6
#: Modes whose omega^2 differ by less than this fraction are one multiple frequency.
CLUSTER_TOL = 1e-6
#: The set takes part in a mode in which it holds this share of the kinetic energy.
SHARE_MIN = 1e-6

FAMILIES = ("rotational", "translational", "planet")


@dataclass
class SetModes:
    """The families of one set's modes.

    Attributes
    ----------
    set : RecognisedSet
    family : list of (str or None)
        Per mode: ``"rotational"``, ``"translational"``, ``"planet"``, or None (the set
        takes no part, or the structure does not hold).
    share : ndarray
        The set's share of each mode's kinetic energy.
    multiplicity : dict of str to int
        Of each family: 1, 2 (1 for two planets) and N - 3.
    broken : str or None
        Why the structure does not hold; None when it does.
    """

    set: RecognisedSet
    family: list
    share: np.ndarray
    multiplicity: dict
    broken: str | None = None


#: The blocks of harmonic coordinates (:func:`harmonics`) each family moves in.
KEEP = {
    "rotational": ("rotation", "alike"),
    "translational": ("translation", "cos_sin"),
    "planet": ("rest",),
}


def harmonics(train, modes, s: RecognisedSet) -> dict[str, np.ndarray]:
    """Every mode's motion in set ``s`` in orthonormal harmonic coordinates, in lengths.

    The planets' motions, each in its own radial, tangential, ``r theta`` frame, are
    resolved over the planets into the part they share, the part following ``cos
    psi_n`` and ``sin psi_n``, and the rest (the higher harmonics round the set). The
    transformation is orthogonal: the blocks together hold the set's whole motion.

    Returns
    -------
    dict of str to ndarray
        Blocks of shape ``(rows, modes)``: ``"translation"`` (x, y of each central
        member), ``"rotation"`` (``r theta`` of each), ``"alike"``, ``"cos_sin"`` and
        ``"rest"``.
    """
    index = {d: i for i, d in enumerate(modes.dofs)}
    size = radii(train)
    zero = np.zeros(modes.shapes.shape[1])

    def row(body, c):
        i = index.get(f"{body}.{c}")
        return zero if i is None else modes.shapes[i]

    Q = []  # planet n: radial, tangential, r theta
    for p, psi in zip(s.planets, s.angles):
        x, y = row(p, "x"), row(p, "y")
        c, n = np.cos(psi), np.sin(psi)
        Q.append([c * x + n * y, -n * x + c * y, size[p] * row(p, "theta")])
    Q = np.array(Q)  # (N, 3, modes)
    # orthonormal bases over the planets: the constant, span(cos psi, sin psi) (which
    # equal spacing makes orthogonal to the constant; sin psi is 0 for two), the rest
    N = len(s.planets)
    alike = np.full((N, 1), 1 / np.sqrt(N))
    u, sv, _ = np.linalg.svd(np.column_stack([np.cos(s.angles), np.sin(s.angles)]), False)
    trig = u[:, sv > 1e-9 * sv[0]]
    known = np.hstack([alike, trig])
    rest = np.linalg.svd(known, full_matrices=True)[0][:, known.shape[1] :]

    def resolve(B):
        return np.einsum("nj,nkr->jkr", B, Q).reshape(-1, Q.shape[-1])

    return {
        "translation": np.array([row(b, c) for b in s.central for c in "xy"]),
        "rotation": np.array([size[b] * row(b, "theta") for b in s.central]),
        "alike": resolve(alike),
        "cos_sin": resolve(trig),
        "rest": resolve(rest),
    }


def cluster_families(blocks: dict[str, np.ndarray], cols) -> list[str] | None:
    """The families of modes ``cols`` (one frequency), or None if their motion in the
    set is not made of whole families.

    The modes at one frequency span a space; of it, the part moving only in a family's
    blocks (:data:`KEEP`) has some dimension for each family. When these add up to the
    space's dimension, the modes are that many of each family (in the order of
    :data:`FAMILIES`: at a frequency two families share, any combination of their
    modes is a mode too).
    """
    Z = np.vstack([b[:, cols] for b in blocks.values()])
    W, sv, _ = np.linalg.svd(Z, full_matrices=False)
    if not len(sv) or sv[0] == 0:
        return None
    W = W[:, sv > SHAPE_TOL * sv[0]]  # orthonormal basis of the set's motion
    rows, start = {}, 0
    for k, b in blocks.items():
        rows[k] = slice(start, start + len(b))
        start += len(b)
    out = []
    for fam in FAMILIES:
        other = [W[rows[k]] for k in blocks if k not in KEEP[fam]]
        s = np.linalg.svd(np.vstack(other), compute_uv=False)
        s = np.concatenate([s, np.zeros(max(0, W.shape[1] - len(s)))])
        out += [fam] * int(np.sum(s <= SHAPE_TOL))
    return out if len(out) == W.shape[1] == len(cols) else None


def clusters(omega2: np.ndarray) -> list[list[int]]:
    """Modes (indices, ascending ``omega2``) grouped by equal frequency."""
    out: list[list[int]] = []
    for r, lam in enumerate(omega2):
        if out and abs(lam - omega2[out[-1][-1]]) <= CLUSTER_TOL * abs(lam):
            out[-1].append(r)
        else:
            out.append([r])
    return out


def set_modes(train, modes, s: RecognisedSet) -> SetModes:
    """The family of every mode of ``train`` in set ``s``, if the set has the structure.

    Parameters
    ----------
    train : GearTrain
    modes : Modes
    s : RecognisedSet

    Returns
    -------
    SetModes
    """
    n = len(s.planets)
    mult = {"rotational": 1, "translational": 2 if n >= 3 else 1, "planet": n - 3}
    dofs = {f"{b}.{c}" for b in s.bodies for c in train.coords(b)}
    rows = [i for i, d in enumerate(modes.dofs) if d in dofs]
    share = modes.participation[rows].sum(axis=0)
    none = [None] * len(modes)

    def broken(why: str) -> SetModes:
        return SetModes(s, none, share, mult, why)

    if not s.regular:
        return broken("its planets are not joined alike")
    if not s.equally_spaced():
        return broken("its planets are not equally spaced")
    blocks = harmonics(train, modes, s)
    family = list(none)
    taking_part = share >= SHARE_MIN
    for group in clusters(modes.omega2):
        cols = [r for r in group if taking_part[r]]
        if not cols:
            continue
        found = cluster_families(blocks, cols)
        rigid = bool(modes.rigid[cols].all())
        if found is None and not rigid:
            return broken(
                f"the mode(s) at {modes.frequencies_hz[cols[0]]:.6g} Hz are not rotational, "
                "translational or planet modes (planets not identical, or supports not "
                "isotropic)"
            )
        for fam in ("translational", "planet"):
            count = (found or []).count(fam)
            if count and not rigid and (mult[fam] < 1 or count % mult[fam]):
                return broken(
                    f"{count} {fam} mode(s) at {modes.frequencies_hz[cols[0]]:.6g} Hz, "
                    f"not a multiple of {mult[fam]}"
                )
        for r, fam in zip(cols, found or [None] * len(cols)):
            family[r] = fam
    return SetModes(s, family, share, mult)
