"""``gt.contact``, ``gt.harris_map`` and the STE orders and stiffness table they give
the dynamics (``docs/contact.md``)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from geartrain.analysis.contact.result import HarrisMap, TEResult
from geartrain.components import describe
from geartrain.errors import ParameterError
from geartrain.geometry.contact import cycle as cyc
from geartrain.geometry.contact.mesh import ContactMesh, build_mesh
from geartrain.geometry.contact.series import harmonics
from geartrain.geometry.contact.solve import solve
from geartrain.quantities import flank as flanks
from geartrain.quantities import values as quantities

#: Defaults: 64 cells per mesh cycle, 40 slices across the face.
POSITIONS = 64
SLICES = 40


def contact_mesh(train, mesh: str) -> ContactMesh:
    """The :class:`~geartrain.geometry.contact.ContactMesh` of ``mesh`` in ``train``.

    Parameters
    ----------
    train : GearTrain
    mesh : str
        A mesh or internal mesh with ``stiffness = "iso6336"`` design data.

    Returns
    -------
    ContactMesh

    Raises
    ------
    ParameterError
        No such mesh, or one without design data (naming it and what is missing).
    """
    train.refresh()
    if not train.has_element(mesh):
        names = [e.name for e in train.elements() if e.kind in ("mesh", "internal_mesh")]
        raise ParameterError(f"contact: no mesh {mesh!r} (meshes: {names})")
    e = train.element(mesh)
    comp = describe(e.kind, mesh)
    if e.kind not in ("mesh", "internal_mesh"):
        raise ParameterError(f"contact: {comp} is not a mesh")
    ends = tuple((b, train.body(b)) for b in e.ends)
    mis = (e.attrs.get("design") or {}).get("misalignment", 0.0)
    return build_mesh(
        comp, mesh, e.kind == "internal_mesh", e.attrs.get("geometry") or {}, ends, mis
    )


def check_flank(train, gear: str, value: Mapping, base: Mapping | None = None) -> dict:
    """A flank table given to an analysis for ``gear`` (a study's variant), in SI (bare
    numbers in the train's units), checked as the train checks its own.

    Parameters
    ----------
    train : GearTrain
    gear : str
    value : mapping
        The keys given (the train's units or values with a unit).
    base : mapping, optional
        A flank table in SI (the gear's own, as its design data keep it) that ``value``
        is applied on top of.

    Returns
    -------
    dict
    """
    comp = describe("gear", gear)
    data = quantities.design_to_si(
        comp, {"flank": value}, {"flank": flanks.FLANK_DIMS}, train.units
    )
    data["flank"] = {**(base or {}), **data["flank"]}
    attrs = train.body(gear)
    return flanks.check_flank(
        comp,
        data["flank"],
        teeth=int(attrs["teeth"]),
        geometry=attrs.get("geometry") or {},
        module=(attrs.get("design") or {}).get("module", 0.0),
        internal=attrs.get("kind") == "ring",
    )


def _torque(train, value, what: str = "torque") -> np.ndarray:
    """Torques in N m from the train's units or values with a unit; each > 0."""
    vals = value if isinstance(value, (list, tuple, np.ndarray)) else [value]
    out = []
    for i, v in enumerate(vals):
        key = (
            what
            if len(vals) == 1 and not isinstance(value, (list, tuple, np.ndarray))
            else (f"{what}[{i}]")
        )
        x = quantities.convert("contact", key, v, "torque", train.units)
        if isinstance(x, bool) or not isinstance(x, (int, float, np.floating, np.integer)):
            raise ParameterError(
                f"contact: {key} must be a number or a value with a unit, got {v!r}"
            )
        x = quantities.to_si(float(x), "torque", train.units)
        if not math.isfinite(x) or x <= 0:
            raise ParameterError(
                f"contact: {key} = {v!r} must be > 0 (the torque on the mesh's driver, which "
                "loads the flank the mesh's driver_sense names)"
            )
        out.append(x)
    return np.array(out)


def load_range(train, text: str) -> np.ndarray:
    """The torques of ``--loads START:STOP:POINTS``: ``POINTS`` evenly spaced from
    ``START`` to ``STOP``, each a number in the train's units or a value with a unit
    (``"50 N m:500 N m:10"``, ``"50:0.5 kN m:10"``), as the torque takes.

    Parameters
    ----------
    train : GearTrain
        Its unit system reads bare numbers.
    text : str
        ``START:STOP:POINTS``.

    Returns
    -------
    ndarray
        The torques in the train's units (``POINTS`` of them), each > 0.

    Raises
    ------
    ParameterError
        Not three parts, ``POINTS`` not a whole number >= 1, a value that is no torque
        or not > 0 (naming it).
    """
    parts = str(text).split(":")
    if len(parts) != 3 or not parts[2].strip().isdigit() or int(parts[2]) < 1:
        raise ParameterError(
            f"contact: --loads {text!r}: give START:STOP:POINTS (POINTS a whole number >= 1)"
        )
    ends = []
    for key, v in zip(("START", "STOP"), parts[:2]):
        v = v.strip()
        try:
            v = float(v)
        except ValueError:
            pass  # a value with a unit: converted below
        # checked (> 0, a torque) and in SI, then back in the train's units
        si = float(_torque(train, v, f"--loads {key}")[0])
        ends.append(quantities.from_si(si, "torque", train.units))
    return np.linspace(ends[0], ends[1], int(parts[2]))


def _options(tooth_model: str, positions: int, slices: int) -> None:
    if tooth_model not in cyc.TOOTH_MODELS:
        raise ParameterError(
            f"contact: tooth_model must be one of {', '.join(cyc.TOOTH_MODELS)}, "
            f"got {tooth_model!r}"
        )
    for key, n in (("positions", positions), ("slices", slices)):
        if (
            isinstance(n, bool)
            or not isinstance(n, (int, np.integer))
            or n < 4
            and key == "positions"
            or n < 1
        ):
            raise ParameterError(
                f"contact: {key} must be a whole number (>= 4 positions, >= 1 slice), got {n!r}"
            )


def _mesh(train, mesh: str, flank: Mapping | None, misalignment, tooth_model: str):
    cm = contact_mesh(train, mesh)
    if cm.internal and tooth_model == "potential_energy":
        raise ParameterError(
            f"{describe('internal_mesh', mesh)}: tooth_model = 'potential_energy' models "
            "external teeth only (a cantilever on the base circle); use 'iso6336'"
        )
    for gear, table in (flank or {}).items():
        cm = cm.with_flank(gear, check_flank(train, gear, table))
    if misalignment is not None:
        m = quantities.convert(
            describe("mesh", mesh), "misalignment", misalignment, "length", train.units
        )
        m = quantities.to_si(float(m), "length", train.units)
        cm = replace(cm, misalignment=m)
    return cm


def contact(
    train,
    mesh: str,
    torque,
    *,
    tooth_model: str = "iso6336",
    positions: int = POSITIONS,
    slices: int = SLICES,
    flank: Mapping | None = None,
    misalignment=None,
) -> TEResult:
    """Loaded tooth contact of a mesh over its mesh cycle (a hunting cycle with pitch
    deviations): loaded STE, stiffness, load sharing and pressures.

    Parameters
    ----------
    train : GearTrain
    mesh : str
        A mesh or internal mesh with ``stiffness = "iso6336"`` design data.
    torque : float or str
        Torque on the mesh's first end (its driver), > 0: a number in the train's
        units or a value with a unit (``"200 N m"``).
    tooth_model : {"iso6336", "potential_energy"}
        Single-pair stiffness along the path (``docs/contact.md``).
    positions : int
        Cells per mesh cycle.
    slices : int
        Slices across the face width.
    flank : dict, optional
        ``{gear: flank table}`` replacing the gears' own (a variant; the train is not
        changed).
    misalignment : float or str, optional
        Replaces the mesh's ``misalignment`` (f_ma, length).

    Returns
    -------
    TEResult

    Raises
    ------
    ParameterError
        A mesh without design data, a torque <= 0, a relief starting outside the
        active profile, an unknown tooth model (naming the component and the field).

    Examples
    --------
    >>> import geartrain as gt
    >>> from geartrain.model.trainfile import load
    >>> te = gt.contact(load("examples/helical_pair.toml"), "pinion-wheel", "200 N m")
    >>> round(te.mean_stiffness / 8.998302598e8, 6)
    1.0
    """
    _options(tooth_model, positions, slices)
    T = float(_torque(train, torque)[0])
    cm = _mesh(train, mesh, flank, misalignment, tooth_model)
    c, L, k, e = cyc.prepared(cm, positions, slices, tooth_model)
    F = T / cm.gears[0].base_radius
    delta, stiff = solve(k, e, F)
    N, J, S = c.weight.shape
    P = np.maximum(delta[:, None] - e, 0.0) * k  # slice loads, N
    P = P.reshape(L * N, J, S)
    share = P.sum(axis=-1) / F
    w = np.broadcast_to(c.weight[None], (L, N, J, S)).reshape(L * N, J, S)
    dy = cm.face_width / slices
    on = w > 0
    line = np.where(on, P / np.where(on, w * dy, 1.0), 0.0)
    pressure = _hertz(cm, np.broadcast_to(c.s[None], (L, N, J, S)).reshape(L * N, J, S), line)
    loss = np.any(on & (P <= 0), axis=(1, 2))
    orders, amp, phase = harmonics(delta, L)
    position = np.arange(L * N) / N
    return TEResult(
        mesh=mesh,
        torque=T,
        load=F,
        tooth_model=tooth_model,
        position=position,
        ste=delta,
        stiffness=stiff,
        load_share=share,
        line_load=line,
        pressure=pressure,
        contact_loss=loss,
        cycles=L,
        orders=orders,
        amplitude=amp,
        phase=phase,
        eps_alpha=cm.eps_alpha,
        eps_beta=cm.eps_beta,
        info={"positions": positions, "slices": slices, "pairs": c.pairs.tolist()},
    ).to_units(train.units)


def _hertz(cm, s, line):
    """Hertzian peak pressure ``sqrt(q E* / (pi R))`` of line loads ``q`` (normal
    force per unit contact-line length: the transverse load over the slice's width, the
    cos(beta_b) of force and length cancelling), ``1/R = cos(beta_b) (1/rho_1 +- 1/rho_2)``
    from the roll lengths (the transverse radii of curvature; minus for internal
    teeth), ``1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2``."""
    g1, g2 = cm.gears
    r1 = np.maximum(g1.rho(cm.path - s), 1e-12)
    r2 = np.maximum(g2.rho(s), 1e-12)
    curv = (-1 / r1 if g1.internal else 1 / r1) + 1 / r2
    curv = np.abs(curv) * math.cos(cm.base_helix)
    e_star = 1 / ((1 - g1.nu**2) / g1.E + (1 - g2.nu**2) / g2.E)
    return np.sqrt(np.maximum(line, 0.0) * e_star * curv / np.pi)


def harris_map(
    train,
    mesh: str,
    torques,
    *,
    tooth_model: str = "iso6336",
    positions: int = POSITIONS,
    slices: int = SLICES,
    flank: Mapping | None = None,
    misalignment=None,
) -> HarrisMap:
    """Peak-to-peak STE and mesh orders 1-3 against load, every load from one sort of
    the cycle's separations (:func:`geartrain.analysis.contact.solve.solve`).

    Parameters
    ----------
    train : GearTrain
    mesh : str
    torques : sequence of float or str
        Torques on the mesh's driver, each > 0 (train units or with a unit).
    tooth_model, positions, slices, flank, misalignment
        As :func:`contact`.

    Returns
    -------
    HarrisMap
    """
    _options(tooth_model, positions, slices)
    T = _torque(train, list(torques), "loads")
    cm = _mesh(train, mesh, flank, misalignment, tooth_model)
    _, L, k, e = cyc.prepared(cm, positions, slices, tooth_model)
    F = T / cm.gears[0].base_radius
    delta, _ = solve(k, e, F)
    orders, amp, _ = harmonics(delta, L)
    first = np.stack([amp[:, np.argmin(np.abs(orders - h))] for h in (1, 2, 3)], axis=1)
    return HarrisMap(
        mesh=mesh,
        torque=T,
        load=F,
        ste=delta,
        peak_to_peak=np.ptp(delta, axis=1),
        harmonics=first,
        tooth_model=tooth_model,
    ).to_units(train.units)
