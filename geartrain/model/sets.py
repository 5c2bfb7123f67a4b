"""Planetary sets recognised from a train's graph: from the kinds' declarations and the
way the bodies are joined, never from names or from what built them.

A set is a carrier with pins to two planets or more: elements whose kind declares
``planetary="pin"`` (:attr:`~geartrain.components.base.Kind.planetary`), end 0 the
carrier and end 1 the planet. Its **sun** is the one body the planets mesh with through
``"sun_mesh"`` elements (external teeth), its **ring** the one they mesh with through
``"ring_mesh"`` elements (internal teeth). Either may be missing (a set without sun is
still a set), and a held coordinate changes nothing (a star set, whose carrier does
not turn). These three parts are what recognition reads; the parts are declared by the
kinds, not listed here, so a user's kind that declares one takes part, and a kind
declaring any other part joins a planet in a way recognition does not read (the set is
then not :attr:`~RecognisedSet.regular`). The same set is found whether
:func:`~geartrain.model.planetary.add_planetary` built it or a train file wrote its
components one by one (``[[pins]]``, ``[[internal_meshes]]``, ``[[meshes]]``).

Planet ``n`` sits at ``r_c (cos psi_n, sin psi_n)`` from the set's centre, ``psi_n`` its
pin's angle and ``r_c`` the carrier's pin-circle radius (the pin kind's parameters
``psi`` and ``r_c``); sun, ring and carrier sit at the centre.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from geartrain.components import KINDS

#: Equal spacing: every gap between neighbouring planets is 2 pi / N within this
#: (radians).
SPACING_TOL = 1e-9


@dataclass(frozen=True)
class RecognisedSet:
    """A planetary set found in a train's graph (what
    :func:`~geartrain.model.planetary.add_planetary` returns, a
    :class:`~geartrain.model.planetary.PlanetarySet`, is the builder's record; this
    is read from the components alone).

    Attributes
    ----------
    carrier : str
        The carrier body; the set is named after it.
    planets : tuple of str
        The planets, in the order of their pins.
    angles : tuple of float
        Each planet's angle psi_n on the pin circle, radians (from its pin).
    radius : float
        The pin-circle radius r_c.
    sun, ring : str or None
        The central gears the planets mesh with, if any.
    regular : bool
        Every planet is joined alike: by its pin(s) to the carrier, by one mesh to the
        sun (if there is one), by one to the ring (if there is one), and by nothing else.
    """

    carrier: str
    planets: tuple[str, ...]
    angles: tuple[float, ...]
    radius: float
    sun: str | None = None
    ring: str | None = None
    regular: bool = True

    @property
    def central(self) -> tuple[str, ...]:
        """The central members present: sun, ring, carrier (in that order)."""
        return tuple(b for b in (self.sun, self.ring, self.carrier) if b is not None)

    @property
    def bodies(self) -> tuple[str, ...]:
        """Central members, then planets."""
        return self.central + self.planets

    def equally_spaced(self) -> bool:
        """Whether the planets divide the pin circle into N equal gaps."""
        n = len(self.angles)
        psi = sorted(a % (2 * math.pi) for a in self.angles)
        gaps = [b - a for a, b in zip(psi, psi[1:])] + [psi[0] + 2 * math.pi - psi[-1]]
        return all(abs(g - 2 * math.pi / n) <= SPACING_TOL for g in gaps)

    def offsets(self) -> dict[str, tuple[float, float]]:
        """Each body's position relative to the set's centre: the central members at
        the centre, planet n at ``r_c (cos psi_n, sin psi_n)``."""
        out = {b: (0.0, 0.0) for b in self.central}
        for p, psi in zip(self.planets, self.angles):
            out[p] = (self.radius * math.cos(psi), self.radius * math.sin(psi))
        return out


def _param(train, element, name: str) -> float:
    """The value of a kind's energy parameter ``name`` for one element (its own field,
    or a field of the body at the end the parameter reads), as the energies see it."""
    p = KINDS[element.kind].params[name]
    attrs = element.attrs if p.end is None else train.body(element.ends[p.end])
    return p.scale * attrs[p.field]


def find_sets(train) -> list[RecognisedSet]:
    """Every planetary set of ``train``, in the order of their carriers' first pins.

    Parameters
    ----------
    train : GearTrain

    Returns
    -------
    list of RecognisedSet
    """
    pins: dict[str, dict[str, list]] = {}  # carrier -> planet -> its pins
    for e in train.elements():
        if KINDS[e.kind].planetary == "pin":
            pins.setdefault(e.ends[0], {}).setdefault(e.ends[1], []).append(e)
    out = []
    for carrier, planets in pins.items():
        if len(planets) < 2:
            continue
        first = [p[0] for p in planets.values()]
        angles = tuple(_param(train, e, "psi") for e in first)
        radius = _param(train, first[0], "r_c")
        names = tuple(planets)
        partners, regular = _partners(train, carrier, names)
        if any(len({round(_param(train, e, "psi"), 12) for e in p}) > 1 for p in planets.values()):
            regular = False  # one planet pinned at two angles
        sun, ring = (next(iter(partners[part])) if len(partners[part]) == 1 else None
                     for part in ("sun_mesh", "ring_mesh"))  # fmt: skip
        out.append(RecognisedSet(carrier, names, angles, radius, sun, ring, regular))
    return out


def _partners(train, carrier: str, planets: tuple[str, ...]):
    """The bodies the planets mesh with through sun and ring meshes, and whether every
    planet is joined alike (its pins, one mesh with each central gear, nothing else)."""
    partners = {"sun_mesh": set(), "ring_mesh": set()}
    patterns = set()
    members = set(planets) | {carrier}
    g = train.graph  # a read-only copy, once
    for p in planets:
        pattern = []
        for a, b, name in list(g.in_edges(p, keys=True)) + list(g.out_edges(p, keys=True)):
            part = KINDS[g.edges[a, b, name]["kind"]].planetary
            other = a if b == p else b
            if part == "pin" and other == carrier and b == p:
                pattern.append("pin")
            elif part in partners and other not in members:
                partners[part].add(other)
                pattern.append(part)
            else:
                pattern.append(None)  # anything else joins this planet: not alike
        patterns.add(tuple(sorted(pattern, key=str)))
    pattern = next(iter(patterns))
    regular = (
        len(patterns) == 1
        and None not in pattern
        and all(pattern.count(part) == len(partners[part]) for part in partners)
        and not (partners["sun_mesh"] & partners["ring_mesh"])
    )
    return partners, regular
