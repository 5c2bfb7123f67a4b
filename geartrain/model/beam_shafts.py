"""Beam shafts in a 3-D train: ``[beams.NAME]`` becomes nodes and Timoshenko elements,
and ``at`` puts a body on a node (``docs/three_d.md``, *Beam shafts*).

A beam ``s`` with ``n`` sections adds the bodies ``s.n0 ... s.nn`` (massless nodes,
kind ``beam_node``; ``s.n0`` at ``z = 0``) and the elements ``s.e0 ...`` (kind
``beam``), whose fields are the sections' constants (:func:`geartrain.components.beam.
section_constants`). The train keeps the beam's table (numbers in its unit system) and
writes it back; its nodes and elements are not written on their own. A body with
``at = "s.n2"`` (or a station ``"s:0.35 m"`` where a section ends) is joined to that node
by a rigid joint (kind ``joint``), written back as the body's ``at``. A station between
section ends (``"s:0.35 m"``, as a body's ``at`` or a bearing's ``body``) splits that
section there: the beam gets a node ``s.s0`` (``s.s1`` ...), its elements are made again
along the axis, and the position joins the beam's ``stations`` (written back with its
table, so the file makes the same node with the beam).
"""

from __future__ import annotations

from typing import Any

from geartrain.components.beam import DAMPING_FIELD, section_constants
from geartrain.errors import DimensionError, GearTrainError, TopologyError
from geartrain.quantities.beams import (
    NODE_TOL,
    STATION_GAP,
    beam_damping,
    loss_factor_numbers,
    parse_beam,
    resolve,
    station,
)

#: The train-file section of beams and the body key placing a body on a node.
BEAMS_KEY = "beams"
AT_KEY = "at"
#: Graph attributes marking what a beam made (not written on their own).
OF_BEAM = "of_beam"


def _require_3d(train, what: str) -> None:
    if train.dimension != "3d":
        raise DimensionError(
            f'{what}: beam shafts need a 3-D train (dimension = "3d"); train '
            f"{train.name!r} is planar"
        )


def beams_of(train) -> dict:
    """The train's beams as given, ``{name: table}`` (numbers in its unit system).

    Parameters
    ----------
    train : GearTrain

    Returns
    -------
    dict
    """
    return dict(train.graph.graph.get(BEAMS_KEY, {}))


def parsed(train) -> dict:
    """The train's beams parsed (:class:`geartrain.quantities.beams.Beam`), by name."""
    units = train.units or "SI"
    return {n: parse_beam(n, t, units) for n, t in beams_of(train).items()}


def add_beam(train, name: str, *, material: Any, sections: Any, shear: str = "cowper", stations=(),
             damping: Any = None):  # fmt: skip
    """Add a beam shaft: its nodes ``name.n0 ...`` and its elements ``name.e0 ...``.

    Parameters
    ----------
    train : GearTrain
        A 3-D train.
    name : str
        The beam's name.
    material : dict
        ``youngs_modulus``, ``shear_modulus``, ``density`` (numbers in the train's
        system, or values with units).
    sections : list of dict
        ``length``, ``outer_diameter``, optional ``inner_diameter`` per section.
    shear : {"cowper", "hutchinson"}
        Shear coefficient formula.
    stations : list, optional
        Positions inside sections (``"0.35 m"``) that become nodes ``name.s0 ...``.
    damping : dict, optional
        Material damping of every element: ``{"beta": ...}`` (s, ``C_e = beta K_e``) or
        ``{"loss_factor": eta, "at_hz": f}`` (``beta = eta / (2 pi f)``)
        (:func:`geartrain.quantities.beams.beam_damping`). Elements carry it: it acts
        under element damping (``damping="element"``).

    Returns
    -------
    tuple of str
        The node names, along the axis.

    Raises
    ------
    DimensionError
        For a planar train.
    ParameterError, TrainFileError, TopologyError
        Naming the beam and the field (:func:`geartrain.quantities.beams.parse_beam`),
        or a name taken.
    """
    _require_3d(train, f"beam {name!r}")
    if name in beams_of(train):
        raise TopologyError(f"beam {name!r}: duplicate beam name")
    given = {"material": material, "sections": sections, "shear": shear}
    if len(stations):
        given["stations"] = stations
    if damping is not None:
        given["damping"] = damping
    beam = parse_beam(name, given, train.units or "SI")
    g = train._graph  # the writable graph: the marks are the train's own
    added_nodes, added_elements = [], []
    try:
        for n in beam.nodes:
            train.add_body("beam_node", n)
            added_nodes.append(n)
            g.nodes[n][OF_BEAM] = name
        added_elements += _add_elements(train, beam)
    except Exception:
        for n in added_nodes:
            g.remove_node(n)
        for e in added_elements:
            train._elements.pop(e, None)
        raise
    # the table keeps the sections as given; the stations cut them when it is read
    sec = beam
    if beam.stations:
        sec = parse_beam(name, {**given, "stations": []}, train.units or "SI")
    table = {
        "material": {
            "youngs_modulus": beam.youngs_modulus,
            "shear_modulus": beam.shear_modulus,
            "density": beam.density,
        },
        "sections": [
            {"length": float(L), "outer_diameter": float(do), "inner_diameter": float(di)}
            for L, do, di in zip(sec.length, sec.outer_diameter, sec.inner_diameter)
        ],
        "shear": beam.shear,
    }
    if beam.stations:
        table["stations"] = [float(z) for z in beam.stations]
    if damping is not None:  # as given (the train's numbers), read again on loading
        table["damping"] = _damping_numbers(damping, train.units or "SI")
    g.graph[BEAMS_KEY] = {**beams_of(train), name: table}  # a copy shares no dict
    return beam.nodes


def _add_elements(train, beam) -> list[str]:
    """The beam's elements ``name.e0 ...`` along the axis, as kind ``beam``."""
    consts = section_constants(beam.length, beam.outer_diameter, beam.inner_diameter,
                               beam.youngs_modulus, beam.shear_modulus, beam.density,
                               beam.shear)  # fmt: skip
    added = []
    for i, (a, b) in enumerate(beam.elements):
        fields = {f: float(v[i]) for f, v in consts.items()}
        if beam.damping:
            fields[DAMPING_FIELD] = float(beam.damping)
        e = train.add_element("beam", a, b, name=f"{beam.name}.e{i}", **fields)
        added.append(e)
        train._graph.edges[a, b, e][OF_BEAM] = beam.name
    return added


def _damping_numbers(damping, units: str) -> dict:
    """A beam's ``damping`` table in numbers: ``beta`` in seconds, as read."""
    if "beta" in damping:
        return {"beta": beam_damping("beam", damping, units)}
    eta, f0 = loss_factor_numbers("beam", damping, units)  # "100 Hz" is a number here
    return {"loss_factor": eta, "at_hz": f0}


def _split(train, name: str, position: float, what: str) -> str:
    """Split beam ``name`` at ``position`` (inside a section): its new node."""
    table = beams_of(train)[name]
    positions = list(table.get("stations", [])) + [position]
    beam = parse_beam(name, {**table, "stations": positions}, train.units or "SI")
    g = train._graph
    node = f"{name}.s{len(positions) - 1}"
    if node in g:
        raise TopologyError(f"{what}: the station node {node!r} of beam {name!r} is taken")
    old = [(a, b, e) for a, b, e, d in g.edges(keys=True, data=True)
           if d.get(OF_BEAM) == name and d.get("kind") == "beam"]  # fmt: skip
    saved = [(a, b, e, dict(g.edges[a, b, e])) for a, b, e in old]
    train.add_body("beam_node", node)  # first: a train that cannot change refuses here
    g.nodes[node][OF_BEAM] = name
    for a, b, e in old:
        g.remove_edge(a, b, key=e)
        train._elements.pop(e)
    try:
        _add_elements(train, beam)
    except Exception:  # restore the beam as it was
        for _, _, e, _ in saved:
            if e in train._elements:
                g.remove_edge(*train._elements.pop(e), key=e)
        for a, b, e, d in saved:
            g.add_edge(a, b, key=e, **d)
            train._elements[e] = (a, b)
        g.remove_node(node)
        raise
    g.graph[BEAMS_KEY] = {**beams_of(train), name: {**table, "stations": positions}}
    return node


def node_of(train, what: str, at: str) -> str:
    """The beam node ``at`` names, splitting a section at a station between its ends.

    Parameters
    ----------
    train : GearTrain
    what : str
        The component, for messages (``"gear 'p'"``).
    at : str
        A node (``"s.n2"``) or a station (``"s:0.35 m"``, ``"s:350 mm"``).

    Returns
    -------
    str
        The node's name.

    Raises
    ------
    TopologyError, ParameterError
        Naming the component and ``at``: an unknown beam or node, a station beyond the
        beam, or one so near a node that it is ambiguous.
    """
    beams = parsed(train)
    units = train.units or "SI"
    if isinstance(at, str) and ":" in at:
        name, pos = station(what, at, beams, units)
        beam = beams[name]
        i = int(abs(beam.z - pos).argmin())
        near, total = float(abs(beam.z[i] - pos)), float(beam.z[-1])
        if NODE_TOL * total < near <= STATION_GAP * total:
            raise TopologyError(
                f"{what}: at = {at!r} lies {near:.3g} from node {beam.nodes[i]!r} (at "
                f"{beam.z[i]:.9g}) of beam {name!r}: ambiguous (a split there would make "
                f"an element shorter than {STATION_GAP:g} of the beam); name the node, or "
                "place the station clearly apart"
            )
        if near > NODE_TOL * total:
            try:
                return _split(train, name, pos, what)
            except GearTrainError as err:
                raise type(err)(f"{what}: at = {at!r}: {err}") from None
    return resolve(what, at, beams, units)


def place(train, body: str, at: str) -> str:
    """Put ``body`` on a beam node by a rigid joint.

    Parameters
    ----------
    train : GearTrain
    body : str
        A body with six coordinates in 3-D (a gear, a disk ...).
    at : str
        A node (``"s.n2"``) or a station (``"s:0.35 m"``; between section ends it
        splits the section there, :func:`node_of`).

    Returns
    -------
    str
        The joint's name (``"body@node"``).
    """
    what = f"{train.body(body).get('kind', 'body')} {body!r}"
    _require_3d(train, what)
    node = node_of(train, what, at)
    name = train.add_joint(body, node)
    train._graph.edges[body, node, name][AT_KEY] = at
    return name


def placed(train) -> dict[str, str]:
    """``{body: at}`` of the bodies put on beam nodes by :func:`place`."""
    out = {}
    for u, _, d in train.graph.edges(data=True):
        if d.get(AT_KEY) is not None:
            out[u] = d[AT_KEY]
    return out


def input_body(train, name):
    """The body a speed is given for: a beam shaft's name means its first node.

    Parameters
    ----------
    train : GearTrain
    name : str

    Returns
    -------
    str
        ``name.n0`` for a beam ``name``; else ``name`` as given.
    """
    if isinstance(name, str) and name not in train.bodies and name in beams_of(train):
        return f"{name}.n0"
    return name


def damped_spinning(train, spinning) -> list[str]:
    """The beam elements with material damping that spin (either end in ``spinning``
    with a nonzero speed ratio): the analyses at speed refuse them under element
    damping, as their rotating damping is not modelled in a train (docs/three_d.md,
    *Beam material damping*).

    Parameters
    ----------
    train : GearTrain
    spinning : mapping of str to float
        Each spinning body's speed per input speed.

    Returns
    -------
    list of str
        The element names.
    """
    return [
        e.name
        for e in train.elements("beam")
        if e.attrs.get(DAMPING_FIELD, 0.0) > 0
        and any(spinning.get(n, 0.0) != 0 for n in e.ends)
    ]
