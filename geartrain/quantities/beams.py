"""Beam shafts and rigid disks as a train file gives them: read, converted, validated.

The contract (``../shared/spec/wave3.md`` §3, ``docs/three_d.md`` (*Beam shafts*))::

    [beams.s]
    material = { youngs_modulus = "211 GPa", shear_modulus = "81.2 GPa",
                 density = "7810 kg/m^3" }
    sections = [ { length = "0.25 m", outer_diameter = "50 mm" }, ... ]
    # optional: inner_diameter per section (0), shear = "cowper" | "hutchinson",
    # stations = ["0.35 m"]: points inside sections that become nodes s.s0, s.s1 ...

    [disks.d1]
    at = "s.n2"                 # a node, or a station "s:0.5 m" (split there if need be)
    mass = 32.59
    inertia = 0.3296            # polar, about the axis
    diametral_inertia = 0.1781

Each section is one 2-node Timoshenko element; the nodes at the section ends are named
``s.n0, s.n1, ...`` with ``s.n0`` at ``z = 0``. A station (``stations``, or a body's
``at = "s:0.35 m"`` between section ends) splits its section there into two elements
of the same cross-section, joined at a node ``s.s0``, ``s.s1`` ... (numbered in the order
of ``stations``); the elements ``s.e0, s.e1, ...`` are numbered along the axis. Every
value may carry a unit (a string such as ``"50 mm"`` or a pint Quantity) and is
converted to the train's unit system; a bare number is in that system. Every error is
raised here, before any numerics, and names the beam (or disk), the field and, for a
section, its index.

Nothing here knows a train: :func:`parse_beams` returns plain structures (node names,
positions, section constants) that the 3-D model places as bodies and elements.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from geartrain.errors import ParameterError, TopologyError, TrainFileError
from geartrain.quantities.validation import check_name, check_number
from geartrain.quantities.values import convert

#: The keys of a ``[beams.NAME]`` table, of its ``material`` and of each section.
BEAM_KEYS = ("material", "sections", "shear", "stations", "damping")
#: The keys of a beam's ``damping`` table: Rayleigh's stiffness-proportional ``beta``
#: (time), or a loss factor matched at one frequency (``at_hz``, Hz).
DAMPING_KEYS = ("beta", "loss_factor", "at_hz")
MATERIAL_KEYS = {
    "youngs_modulus": "pressure",
    "shear_modulus": "pressure",
    "density": "density",
}
SECTION_KEYS = {"length": "length", "outer_diameter": "length", "inner_diameter": "length"}
#: The keys of a ``[disks.NAME]`` table and their dimensions.
DISK_KEYS = {
    "at": None,
    "mass": "mass",
    "inertia": "moment of inertia",
    "diametral_inertia": "moment of inertia",
}
SHEAR_METHODS = ("cowper", "hutchinson")
#: A station within this share of the beam's length of a node *is* that node; one
#: farther than that but within :data:`STATION_GAP` is refused as ambiguous (it would
#: make an element thousands of times shorter than the beam, ill-conditioned).
NODE_TOL, STATION_GAP = 1e-9, 1e-6


@dataclass(frozen=True)
class Beam:
    """A shaft cut into Timoshenko elements, one per section.

    Attributes
    ----------
    name : str
    nodes : tuple of str
        ``("s.n0", "s.n1", ...)``, one more than the sections.
    z : ndarray
        Node positions along the axis (train length unit), ``z[0] = 0``, increasing.
    length, outer_diameter, inner_diameter : ndarray
        Per element (a section, or its part between stations), in the train's length
        unit.
    youngs_modulus, shear_modulus, density : float
        The material, in the train's units.
    shear : str
        Shear coefficient formula (``"cowper"`` or ``"hutchinson"``).
    """

    name: str
    nodes: tuple[str, ...]
    z: np.ndarray
    length: np.ndarray
    outer_diameter: np.ndarray
    inner_diameter: np.ndarray
    youngs_modulus: float
    shear_modulus: float
    density: float
    shear: str = "cowper"
    stations: tuple[float, ...] = ()
    #: Material damping: ``beta`` (s) of ``C_e = beta K_e`` on every element (0: none).
    damping: float = 0.0

    @property
    def elements(self) -> tuple[tuple[str, str], ...]:
        """The elements as ``(node 1, node 2)`` pairs, in order."""
        return tuple(zip(self.nodes[:-1], self.nodes[1:]))

    def node_at(self, position: float, tol: float = NODE_TOL) -> str:
        """The node at ``position`` along the axis (within ``tol`` times the length).

        Parameters
        ----------
        position : float
            Distance from ``s.n0`` in the train's length unit.
        tol : float
            Relative tolerance on the beam's length.

        Returns
        -------
        str
            The node's name.

        Raises
        ------
        TopologyError
            When no section ends there (naming the nearest nodes).
        """
        total = float(self.z[-1])
        i = int(np.argmin(np.abs(self.z - position)))
        if abs(self.z[i] - position) <= tol * total:
            return self.nodes[i]
        near = ", ".join(f"{self.nodes[j]} at {self.z[j]:g}" for j in _around(self.z, position))
        raise TopologyError(
            f"beam {self.name!r}: no section ends at {position:g} (nodes near it: {near}); "
            "split a section there to put a node at the station"
        )


@dataclass(frozen=True)
class Disk:
    """A rigid disk on a beam node.

    Attributes
    ----------
    name, at : str
        The disk's name and the node it sits on.
    mass, polar_inertia, diametral_inertia : float
        In the train's units.
    """

    name: str
    at: str
    mass: float
    polar_inertia: float
    diametral_inertia: float


def _around(z: np.ndarray, position: float) -> list[int]:
    i = int(np.searchsorted(z, position))
    return [j for j in (i - 1, i) if 0 <= j < len(z)]


def _table(where: str, value: Any, what: str) -> Mapping:
    if not isinstance(value, Mapping):
        raise TrainFileError(f"{where}: {what} must be a table, got {type(value).__name__}")
    return value


def _unknown(where: str, table: Mapping, allowed) -> None:
    extra = sorted(set(table) - set(allowed))
    if extra:
        raise TrainFileError(
            f"{where}: unknown key {extra[0]!r} (expected {', '.join(sorted(allowed))})"
        )


def _value(where: str, key: str, table: Mapping, dim: str, units: str, minimum=0.0, strict=True):
    if key not in table:
        raise ParameterError(f"{where}: {key} is required")
    return check_number(
        where, key, convert(where, key, table[key], dim, units), minimum=minimum, strict=strict
    )


def parse_beam(name: str, table: Any, units: str = "SI") -> Beam:
    """Read one ``[beams.NAME]`` table.

    Parameters
    ----------
    name : str
        The beam's name (its nodes are ``NAME.n0``, ``NAME.n1`` ...).
    table : mapping
        ``material`` (``youngs_modulus``, ``shear_modulus``, ``density``),
        ``sections`` (a list of tables with ``length``, ``outer_diameter`` and
        optional ``inner_diameter``), optional ``shear``.
    units : str
        The train's unit system (``"SI"``, ``"mm-N-s"`` ...): values with a unit are
        converted to it, bare numbers are taken in it.

    Returns
    -------
    Beam

    Raises
    ------
    TrainFileError
        For a wrong structure or an unknown key (naming the beam and the key).
    ParameterError
        For a missing, non-positive or non-finite value, an inner diameter not below
        the outer one, or a material with a Poisson's ratio ``E/(2G) - 1`` outside
        (-1, 0.5] (naming the beam, the section and the field).
    """
    check_name("beam", name)
    where = f"beam {name!r}"
    table = _table(where, table, "the beam")
    _unknown(where, table, BEAM_KEYS)
    if "material" not in table:
        raise ParameterError(
            f"{where}: material is required (youngs_modulus, shear_modulus, density)"
        )
    mat = _table(f"{where}: material", table["material"], "material")
    _unknown(f"{where}: material", mat, MATERIAL_KEYS)
    e, g, rho = (_value(f"{where}: material", k, mat, d, units) for k, d in MATERIAL_KEYS.items())
    nu = e / (2 * g) - 1
    if not -1 < nu <= 0.5:
        raise ParameterError(
            f"{where}: material: youngs_modulus / (2 shear_modulus) - 1 = {nu:.4g} is no "
            "Poisson's ratio of an isotropic solid (-1 < nu <= 0.5): check the two moduli"
        )
    shear = table.get("shear", "cowper")
    if shear not in SHEAR_METHODS:
        raise ParameterError(
            f"{where}: shear = {shear!r}: expected one of {', '.join(map(repr, SHEAR_METHODS))}"
        )
    sections = table.get("sections")
    if not isinstance(sections, list) or not sections:
        raise ParameterError(
            f"{where}: sections must be a non-empty list of tables "
            "(length, outer_diameter, inner_diameter)"
        )
    rows = []
    for i, sec in enumerate(sections):
        w = f"{where}: sections[{i}]"
        sec = _table(w, sec, "a section")
        _unknown(w, sec, SECTION_KEYS)
        length = _value(w, "length", sec, "length", units)
        outer = _value(w, "outer_diameter", sec, "length", units)
        inner = 0.0
        if "inner_diameter" in sec:
            inner = _value(w, "inner_diameter", sec, "length", units, strict=False)
        if not inner < outer:
            raise ParameterError(
                f"{w}: inner_diameter {inner:g} must be below outer_diameter {outer:g}"
            )
        rows.append((length, outer, inner))
    stations = table.get("stations", [])
    if not isinstance(stations, (list, tuple)):
        raise ParameterError(
            f"{where}: stations must be a list of positions along the beam ('0.35 m'), "
            f"got {stations!r}"
        )
    ends = np.concatenate([[0.0], np.cumsum([r[0] for r in rows])])
    positions = []
    for k, value in enumerate(stations):
        positions.append(
            _station(f"{where}: stations[{k}]", value, ends, positions, f"{name}.n", units)
        )
    damping = beam_damping(where, table.get("damping"), units)
    return _split(name, rows, positions, e, g, rho, shear, damping)


def beam_damping(where: str, value: Any, units: str = "SI") -> float:
    """The material damping ``beta`` (seconds) of a beam's ``damping`` table.

    Parameters
    ----------
    where : str
        The beam, for messages.
    value : mapping or None
        ``{beta = ...}`` (a time: a bare number in seconds or ``"2e-6 s"``), or
        ``{loss_factor = eta, at_hz = f}``: the viscous ``beta = eta / (2 pi f)`` whose
        modal damping ratio ``beta omega / 2`` is ``eta / 2`` at ``f`` (a hysteretic
        loss factor is not viscous: it is matched there only). None: no damping.
    units : str
        The train's unit system.

    Returns
    -------
    float
        ``beta`` in seconds (``>= 0``).

    Raises
    ------
    ParameterError, TrainFileError
        Naming the beam and the key: an unknown key, both forms or neither, a negative
        or non-finite value, ``at_hz`` not positive.
    """
    if value is None:
        return 0.0
    w = f"{where}: damping"
    table = _table(w, value, "damping")
    _unknown(w, table, DAMPING_KEYS)
    if "beta" in table:
        if "loss_factor" in table or "at_hz" in table:
            raise ParameterError(f"{w}: give beta, or loss_factor with at_hz, not both")
        return _value(w, "beta", table, "time", units, strict=False)
    if "loss_factor" not in table or "at_hz" not in table:
        raise ParameterError(
            f"{w}: expected {{beta = ...}} (s) or {{loss_factor = ..., at_hz = ...}}, "
            f"got keys {sorted(table)}"
        )
    eta, f0 = loss_factor_numbers(where, table, units)
    return float(eta / (2 * np.pi * f0))


def loss_factor_numbers(where: str, table: Mapping, units: str = "SI") -> tuple[float, float]:
    """The loss factor and its frequency of a beam's ``{loss_factor, at_hz}`` damping.

    Parameters
    ----------
    where : str
        The beam, for messages.
    table : mapping
        The damping table: ``loss_factor`` (dimensionless) and ``at_hz`` (a frequency:
        a bare number in Hz or ``"100 Hz"``, ``"6 kHz"``).
    units : str
        The train's unit system.

    Returns
    -------
    eta : float
        The loss factor (``>= 0``).
    f0 : float
        The frequency it is matched at, Hz (``> 0``).
    """
    w = f"{where}: damping"
    eta = _value(w, "loss_factor", table, "", units, strict=False)
    f0 = _value(w, "at_hz", table, "frequency", units)
    return float(eta), float(f0)


def _station(where: str, value: Any, ends: np.ndarray, taken: list, prefix: str, units: str):
    """A station's position, checked to lie inside a section, apart from every node."""
    if isinstance(value, str):
        text = value.strip()
        try:
            value = float(text)
        except ValueError:
            value = text
    pos = check_number(where, "position", convert(where, "position", value, "length", units))
    total = float(ends[-1])
    if not 0.0 < pos < total:
        raise ParameterError(
            f"{where}: {pos:g} is not inside the beam (0 to {total:g}): a station splits a section"
        )
    points = [(f"{prefix}{i}", z) for i, z in enumerate(ends)]
    points += [(f"station {j}", z) for j, z in enumerate(taken)]
    for label, z in points:
        if abs(pos - z) <= STATION_GAP * total:
            raise ParameterError(
                f"{where}: {pos:.9g} is within {STATION_GAP:g} of the beam's length of "
                f"{label} at {z:.9g}: name that node, or place the station clearly apart"
            )
    return pos


def _split(name, rows, positions, e, g, rho, shear, damping=0.0) -> Beam:
    """The beam of sections ``rows`` with nodes added at ``positions`` (stations)."""
    ends = np.concatenate([[0.0], np.cumsum([r[0] for r in rows])])
    points = [(float(z), f"{name}.n{i}") for i, z in enumerate(ends)]
    points += [(float(z), f"{name}.s{k}") for k, z in enumerate(positions)]
    points.sort()
    z = np.array([p[0] for p in points])
    nodes = tuple(p[1] for p in points)
    # each piece keeps the cross-section of the section it lies in; a piece's length is
    # the section's own where no station cuts it (bit for bit the unsplit beam)
    section = np.searchsorted(ends, (z[:-1] + z[1:]) / 2) - 1
    length = np.diff(z)
    whole = np.array([not any(ends[i] < p < ends[i + 1] for p in positions) for i in section])
    length[whole] = np.array([rows[i][0] for i in section])[whole]
    outer = np.array([rows[i][1] for i in section])
    inner = np.array([rows[i][2] for i in section])
    return Beam(name, nodes, z, length, outer, inner, e, g, rho, shear, tuple(positions), damping)


def parse_disk(name: str, table: Any, beams: Mapping[str, Beam], units: str = "SI") -> Disk:
    """Read one ``[disks.NAME]`` table.

    Parameters
    ----------
    name : str
    table : mapping
        ``at`` (a node name such as ``"s.n2"`` or a station ``"s:0.5 m"``), ``mass``,
        ``inertia`` (polar) and ``diametral_inertia``.
    beams : mapping
        The train's beams by name (:func:`parse_beam`), to resolve ``at``.
    units : str
        The train's unit system.

    Returns
    -------
    Disk

    Raises
    ------
    TrainFileError, ParameterError, TopologyError
        Naming the disk and the field: a wrong structure, a bad value, or an ``at``
        that is no node of a beam.
    """
    check_name("disk", name)
    where = f"disk {name!r}"
    table = _table(where, table, "the disk")
    _unknown(where, table, DISK_KEYS)
    if "at" not in table:
        raise ParameterError(f"{where}: at is required (a beam node such as 's.n2')")
    at = resolve(where, table["at"], beams, units)
    mass = _value(where, "mass", table, "mass", units, strict=False)
    polar = _value(where, "inertia", table, "moment of inertia", units, strict=False)
    diametral = _value(where, "diametral_inertia", table, "moment of inertia", units, strict=False)
    return Disk(name, at, mass, polar, diametral)


def resolve(where: str, at: Any, beams: Mapping[str, Beam], units: str = "SI") -> str:
    """The beam node an ``at`` value names: a node (``"s.n2"``) or a station
    (``"s:0.5 m"``, or a bare number in the train's length unit after the colon) at
    which a section ends.

    Parameters
    ----------
    where : str
        The component, for messages (``"disk 'd1'"``).
    at : str
    beams : mapping
        Beams by name.
    units : str
        The train's unit system.

    Returns
    -------
    str
        The node's name.

    Raises
    ------
    TopologyError
        Naming the component: an unknown beam or node, or a station between nodes.
    """
    if not isinstance(at, str) or not at:
        raise ParameterError(
            f"{where}: at must be a beam node name ('s.n2') or a station ('s:0.35 m'), got {at!r}"
        )
    if ":" in at:
        beam, pos = station(where, at, beams, units)
        try:
            return beams[beam].node_at(pos)
        except TopologyError as err:
            raise TopologyError(f"{where}: at = {at!r}: {err}") from None
    for b in beams.values():
        if at in b.nodes:
            return at
    raise TopologyError(
        f"{where}: at = {at!r} is no beam node"
        + (
            f" (beam nodes are named like {next(iter(beams.values())).nodes[0]!r})"
            if beams
            else " (the train has no beams)"
        )
    )


def station(where: str, at: str, beams: Mapping[str, Beam], units: str = "SI"):
    """The beam and position a station ``"s:0.35 m"`` names.

    Parameters
    ----------
    where : str
        The component, for messages.
    at : str
        ``"BEAM:POSITION"``: a length with a unit, or a bare number in the train's
        length unit.
    beams : mapping
        Beams by name.
    units : str
        The train's unit system.

    Returns
    -------
    tuple
        ``(beam name, position)``, the position in the train's length unit.

    Raises
    ------
    TopologyError
        Naming the component: an unknown beam, or a position beyond the beam's ends.
    ParameterError
        For a position that is no length.
    """
    beam, _, text = at.partition(":")
    if beam not in beams:
        raise TopologyError(
            f"{where}: at = {at!r}: no beam {beam!r}"
            + (f" (beams: {', '.join(sorted(beams))})" if beams else "")
        )
    text = text.strip()
    try:
        value: Any = float(text)
    except ValueError:
        value = text
    pos = check_number(
        where, "at", convert(where, "at", value, "length", units), minimum=0.0, strict=False
    )
    total = float(beams[beam].z[-1])
    if pos > total * (1 + NODE_TOL):
        raise TopologyError(
            f"{where}: at = {at!r} lies beyond beam {beam!r}, which ends at {total:g}"
        )
    return beam, pos


def parse_beams(document: Mapping, units: str = "SI") -> tuple[dict[str, Beam], dict[str, Disk]]:
    """The ``[beams.*]`` and ``[disks.*]`` tables of a train file.

    Parameters
    ----------
    document : mapping
        The train file as read by ``tomllib`` (other tables are ignored).
    units : str
        The train's unit system.

    Returns
    -------
    tuple of dict
        ``(beams, disks)`` by name, in file order.

    Raises
    ------
    TrainFileError, ParameterError, TopologyError
        As :func:`parse_beam` and :func:`parse_disk`; a disk and a beam node may not
        share a name, nor may two disks sit on one node twice under one name.
    """
    beams_tbl = _table("train file: beams", document.get("beams", {}), "[beams]")
    disks_tbl = _table("train file: disks", document.get("disks", {}), "[disks]")
    beams = {name: parse_beam(name, t, units) for name, t in beams_tbl.items()}
    nodes = {n for b in beams.values() for n in b.nodes}
    disks = {}
    for name, t in disks_tbl.items():
        if name in nodes or name in beams:
            raise TopologyError(f"disk {name!r}: the name is taken by a beam or a beam node")
        disks[name] = parse_disk(name, t, beams, units)
    return beams, disks
