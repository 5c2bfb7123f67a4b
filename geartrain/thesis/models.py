"""The thesis trains (Models A, B, C) built through the public graph API.

Parameters are the spec's Table 3.1 (inch, lbf, second; mass in lbf s^2/in, inertia
in lbf in s^2). Model A's first-gear inertia is 19.5e-3, not the 10.6e-3 the table
prints: see ``docs/thesis.md``.

Node names are shared by the three models: ``driver`` (motor inertia), ``p1`` (first
pinion), ``g1`` (first gear; Model B's idler), ``p2`` (Model C's second pinion, on
``g1``'s shaft), ``g2`` (second, output gear) and ``load``. Meshes are ``p1-g1`` and
``g1-g2`` (B) or ``p2-g2`` (C).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from geartrain.errors import ParameterError
from geartrain.model.train import GearTrain

#: Nominal excitation of the thesis (Sec. 3.1).
NOMINAL_STE = 50e-6  # in
NOMINAL_FRICTION = 0.03

SMALL_GEAR = {"mass": 5.5e-3, "inertia": 5.3e-3, "base_radius": 1.39}  # 17 teeth
LARGE_GEAR = {"mass": 10.6e-3, "inertia": 19.5e-3, "base_radius": 1.92}  # 31 teeth
MOTOR_INERTIA = 1.2e-3
LOAD_INERTIA = 1.2e-3
DRIVER_SHAFT = 7.09
LOAD_SHAFT = 10.08
INTERMEDIATE_SHAFT = 8.6
FIRST_MESH = 2.77e6
SECOND_MESH = 2.216e6  # first mesh reduced 20 %

BEARINGS = {
    "p1": (82e4, 73.8e4),
    "g1": (98e4, 88.2e4),
    "p2": (78.4e4, 70.56e4),  # g1's bearing reduced 20 %
    "g2": (65.6e4, 59.04e4),  # p1's bearing reduced 20 %
}


def _pair(value: float | Sequence[float], n: int, what: str) -> list[float]:
    if isinstance(value, (int, float)):
        return [value] * n
    values = list(value)
    if len(values) != n:
        raise ParameterError(
            f"thesis model: {what} expected one value or {n} (one per mesh), got {value!r}"
        )
    return values


def _build(
    name: str,
    gears: list[tuple[str, dict]],
    meshes: list[tuple[str, str, float]],
    shafts: list[tuple[str, str, float]],
    *,
    ste,
    friction,
    bearing_scale: float,
    overrides: Mapping[tuple[str, str], Any] | None,
) -> GearTrain:
    train = GearTrain(name, units="in-lbf-s")
    train.add_inertia("driver", inertia=MOTOR_INERTIA)
    for gname, body in gears:
        train.add_gear(gname, bearing=BEARINGS[gname], **body)
    train.add_inertia("load", inertia=LOAD_INERTIA)
    stes = _pair(ste, len(meshes), "ste")
    mus = _pair(friction, len(meshes), "friction")
    for (a, b, k), e, mu in zip(meshes, stes, mus):
        train.add_mesh(a, b, stiffness=k, ste=e, friction=mu)
    for a, b, k in shafts:
        train.add_shaft(a, b, stiffness=k)
    if bearing_scale != 1.0:
        train.scale_bearings(bearing_scale)
    for (component, fieldname), value in (overrides or {}).items():
        train.set(component, fieldname, value)
    return train


def model_a(
    *,
    ste: float = NOMINAL_STE,
    friction: float = NOMINAL_FRICTION,
    bearing_scale: float = 1.0,
    overrides: Mapping[tuple[str, str], Any] | None = None,
) -> GearTrain:
    """Model A: one mesh, 8 DOF (driver, p1, g1, load).

    Parameters
    ----------
    ste, friction : float
        STE amplitude epsilon (in) and friction coefficient mu of the mesh.
    bearing_scale : float
        Factor on every bearing stiffness (Table 3.6 uses 0.8, 1.0, 1.2).
    overrides : mapping, optional
        ``{(component, field): value}`` applied last with :meth:`GearTrain.set`,
        e.g. ``{("g1", "inertia"): 10.6e-3}``.

    Returns
    -------
    GearTrain
        The train, in the in-lbf-s system (Table 3.1's units).
    """
    return _build(
        "Model A",
        [("p1", SMALL_GEAR), ("g1", LARGE_GEAR)],
        [("p1", "g1", FIRST_MESH)],
        [("driver", "p1", DRIVER_SHAFT), ("g1", "load", LOAD_SHAFT)],
        ste=ste,
        friction=friction,
        bearing_scale=bearing_scale,
        overrides=overrides,
    )


def model_b(
    *,
    ste: float | Sequence[float] = NOMINAL_STE,
    friction: float | Sequence[float] = NOMINAL_FRICTION,
    bearing_scale: float = 1.0,
    overrides: Mapping[tuple[str, str], Any] | None = None,
) -> GearTrain:
    """Model B: p1 -> g1 (idler) -> g2, each on its own shaft, 11 DOF.

    Parameters
    ----------
    ste : float or (float, float), optional
        STE amplitude epsilon (in), one for both meshes or (first mesh, second mesh);
        default 50e-6 in (Sec. 3.1).
    friction : float or (float, float), optional
        Friction coefficient mu, one for both meshes or a pair; default 0.03.
    bearing_scale : float, optional
        Factor on every bearing stiffness (Table 3.6 uses 0.8, 1.0, 1.2); default 1.
    overrides : mapping, optional
        ``{(component, field): value}`` applied last with :meth:`GearTrain.set`.

    Returns
    -------
    GearTrain
        The train, in the in-lbf-s system.
    """
    return _build(
        "Model B",
        [("p1", SMALL_GEAR), ("g1", LARGE_GEAR), ("g2", SMALL_GEAR)],
        [("p1", "g1", FIRST_MESH), ("g1", "g2", SECOND_MESH)],
        [("driver", "p1", DRIVER_SHAFT), ("g2", "load", LOAD_SHAFT)],
        ste=ste,
        friction=friction,
        bearing_scale=bearing_scale,
        overrides=overrides,
    )


def model_c(
    *,
    ste: float | Sequence[float] = NOMINAL_STE,
    friction: float | Sequence[float] = NOMINAL_FRICTION,
    bearing_scale: float = 1.0,
    overrides: Mapping[tuple[str, str], Any] | None = None,
) -> GearTrain:
    """Model C: p1 -> g1 = shaft = p2 -> g2, a compound intermediate shaft, 14 DOF.

    Parameters
    ----------
    ste : float or (float, float), optional
        STE amplitude epsilon (in), one for both meshes or (first mesh, second mesh);
        default 50e-6 in (Sec. 3.1).
    friction : float or (float, float), optional
        Friction coefficient mu, one for both meshes or a pair; default 0.03.
    bearing_scale : float, optional
        Factor on every bearing stiffness (Table 3.6 uses 0.8, 1.0, 1.2); default 1.
    overrides : mapping, optional
        ``{(component, field): value}`` applied last with :meth:`GearTrain.set`.

    Returns
    -------
    GearTrain
        The train, in the in-lbf-s system.
    """
    return _build(
        "Model C",
        [("p1", SMALL_GEAR), ("g1", LARGE_GEAR), ("p2", LARGE_GEAR), ("g2", SMALL_GEAR)],
        [("p1", "g1", FIRST_MESH), ("p2", "g2", SECOND_MESH)],
        [
            ("driver", "p1", DRIVER_SHAFT),
            ("g1", "p2", INTERMEDIATE_SHAFT),
            ("g2", "load", LOAD_SHAFT),
        ],
        ste=ste,
        friction=friction,
        bearing_scale=bearing_scale,
        overrides=overrides,
    )


#: The thesis models by letter, and the same by CLI name.
THESIS_MODELS = {"A": model_a, "B": model_b, "C": model_c}
BUILTIN = {f"model-{k.lower()}": build for k, build in THESIS_MODELS.items()}
