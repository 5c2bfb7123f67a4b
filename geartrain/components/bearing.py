"""Bearing: lumped shaft-bending and bearing support of a body, to ground or to another
body (a planet on its carrier), with stiffness and damping in the global x and y (and,
in a 3-D train, along z and about x and y: ``docs/three_d.md``).

Deflections ``x = x_body - x_to`` and ``y = y_body - y_to`` (``to`` ground: its
coordinates are zero), and in 3-D ``z``, ``theta_x``, ``theta_y`` likewise; the
reported force is the one the support exerts on ``to``, ``kx x + cx x_dot`` (and y),
which is the thesis's dynamic bearing force. A gear's bearing to ground is usually
written inline in its train-file table, ``bearing = {kx = ..., ky = ...}`` (or
``"rigid"``: its centre does not move; in 3-D it neither moves nor tilts).

The stiffness is a symmetric matrix over the five coordinates ``(x, y, z, theta_x,
theta_y)``: the diagonal ``kx, ky, kz, ktx, kty`` and the couplings ``kxy ... ktxty``
(default 0), or the whole matrix at once as the design key ``matrix`` (5 x 5, rows and
columns in that order; ``damping_matrix`` likewise for ``cx ...``). The planar model
reads only ``kx, ky, kxy`` (and their dampings).
"""

from __future__ import annotations

from geartrain.components.base import (
    SUPPORT_3D,
    Design,
    Field,
    FileForm,
    Kind,
    Param,
    Report,
)
from geartrain.errors import ParameterError
from geartrain.quantities.validation import check_number

#: The bearing's deflections, in the order of its matrices, and their short names in
#: field names (``ktx``: the moment stiffness about x).
DIRECTIONS = SUPPORT_3D
SHORT = ("x", "y", "z", "tx", "ty")
#: Per direction: translation (a length) or rotation (an angle).
_ROTATION = (False, False, False, True, True)


def _pairs():
    """``(i, j)`` of the upper triangle of the 5 x 5 matrix, diagonal first."""
    n = len(SHORT)
    return [(i, i) for i in range(n)] + [(i, j) for i in range(n) for j in range(i + 1, n)]


def stiffness_name(i: int, j: int, letter: str = "k") -> str:
    """The field holding entry ``(i, j)`` of the stiffness (``letter="c"``: damping)
    matrix over :data:`DIRECTIONS`.

    Parameters
    ----------
    i, j : int
        Row and column, 0 ... 4 (``x, y, z, theta_x, theta_y``), either order.
    letter : {"k", "c"}

    Returns
    -------
    str
        ``kx`` ... on the diagonal, ``kxy`` ... off it.
    """
    i, j = min(i, j), max(i, j)
    return f"{letter}{SHORT[i]}" if i == j else f"{letter}{SHORT[i]}{SHORT[j]}"


def _dim(i: int, j: int, damping: bool) -> str:
    rot = _ROTATION[i] + _ROTATION[j]
    base = ("force/length", "force/angle", "torque/angle")[rot]
    if not damping:
        return base
    return {"force/length": "force*time/length", "force/angle": "force*time/angle"}.get(
        base, "torque*time/angle"
    )


def _field(i: int, j: int, damping: bool) -> Field:
    name = stiffness_name(i, j, "c" if damping else "k")
    what = "damping" if damping else "stiffness"
    sub = SHORT[i] if i == j else f"{SHORT[i]}{SHORT[j]}"
    if i == j:
        doc = (
            f"{what} along {SHORT[i]}" if not _ROTATION[i] else f"moment {what} about {SHORT[i][1]}"
        )
    else:
        doc = f"{what} coupling {DIRECTIONS[i]} and {DIRECTIONS[j]} (3-D matrix entry)"
    if i == j and i < 2 and not damping:  # kx, ky: required, as ever
        return Field(name, dim=_dim(i, j, damping), symbol=(f"k_{sub}", f"k_{{{sub},%s}}"), doc=doc)
    letter = "c" if damping else "k"
    return Field(
        name,
        0.0,
        "nonnegative" if i == j else "any",
        _dim(i, j, damping),
        (f"{letter}_{sub}", f"{letter}_{{{sub},%s}}"),
        True,
        doc,
    )


#: kx, ky, cx, cy first (the planar fields, in their order), then the 3-D ones.
_ORDER = [("k", 0, 0), ("k", 1, 1), ("c", 0, 0), ("c", 1, 1)]
_ORDER += [(t, i, j) for t in ("k", "c") for i, j in _pairs() if (t, i, j) not in _ORDER]
FIELDS = tuple(_field(i, j, t == "c") for t, i, j in _ORDER)


def _deflections(s):
    a, b = s.end(0), s.end(1)
    return {d: a[d] - b[d] for d in DIRECTIONS}


def _energies(s):
    p, d, dd = s.p, s.d, s.dd
    V = R = 0
    for i, j in _pairs():
        twice = 1 if i == j else 2  # a symmetric matrix's off-diagonal entry counts twice
        di, dj = DIRECTIONS[i], DIRECTIONS[j]
        V += twice * p[stiffness_name(i, j)] * d[di] * d[dj] / 2
        R += twice * p[stiffness_name(i, j, "c")] * dd[di] * dd[dj] / 2
    return 0, V, R, 0


def _matrix(comp: str, key: str, value) -> list[list[float]]:
    """A 5 x 5 symmetric matrix of numbers, checked (the message names the bearing and
    the key)."""
    n = len(DIRECTIONS)
    rows = value if isinstance(value, (list, tuple)) else None
    if (
        rows is None
        or len(rows) != n
        or any(not isinstance(r, (list, tuple)) or len(r) != n for r in rows)
    ):
        raise ParameterError(
            f"{comp}: {key} must be a 5 x 5 matrix (rows and columns x, y, z, theta_x, "
            f"theta_y), got {value!r:.80}"
        )
    m = [[check_number(comp, f"{key}[{i}][{j}]", x, minimum=None) for j, x in enumerate(r)]
         for i, r in enumerate(rows)]  # fmt: skip
    for i in range(n):
        for j in range(i + 1, n):
            if abs(m[i][j] - m[j][i]) > 1e-12 * max(abs(m[i][j]), abs(m[j][i]), 1e-300):
                raise ParameterError(
                    f"{comp}: {key} must be symmetric: [{i}][{j}] = {m[i][j]!r} but "
                    f"[{j}][{i}] = {m[j][i]!r} (a bearing's stiffness stores an energy)"
                )
        if m[i][i] < 0:
            raise ParameterError(f"{comp}: {key}[{i}][{i}] must be >= 0, got {m[i][i]!r}")
    return m


def _from_geometry(comp: str, spec) -> list[list[float]]:
    """The stiffness matrix of ``geometry``: one rolling bearing's table, or a list of
    them (bearings side by side on one seat) summed; in SI."""
    from geartrain.geometry import bearings as rolling  # on first use: import stays cheap

    specs = spec if isinstance(spec, list) else [spec]
    if not specs:
        raise ParameterError(f"{comp}: geometry must be a table or a non-empty list of tables")
    K = None
    for i, one in enumerate(specs):
        where = f"{comp}: geometry" + (f"[{i}]" if isinstance(spec, list) else "")
        k = rolling.from_table(where, one).K
        K = k if K is None else K + k
    K = (K + K.T) / 2
    if not (K[0, 0] > 0 and K[1, 1] > 0):
        raise ParameterError(
            f"{comp}: geometry gives kx = {K[0, 0]:g}, ky = {K[1, 1]:g}; a bearing needs both "
            "> 0 (a thrust bearing, or an unloaded one with clearance, carries nothing "
            "radially: list it beside a radial one, geometry = [{...}, {...}])"
        )
    return K.tolist()


def _derive(comp: str, data, fields, ends=()) -> tuple[dict, dict]:
    """The stiffness (damping) fields from a full ``matrix`` (``damping_matrix``) or the
    rolling bearings of ``geometry``; a field given beside them is an error (one or the
    other)."""
    derived = {}
    if data.get("geometry") is not None and data.get("matrix") is not None:
        raise ParameterError(f"{comp}: give matrix or geometry, not both")
    for key, letter in (("matrix", "k"), ("damping_matrix", "c"), ("geometry", "k")):
        if data.get(key) is None:
            continue
        if key == "geometry":
            m = _from_geometry(comp, data[key])
        else:
            m = _matrix(comp, key, data[key])
        for i, j in _pairs():
            name = stiffness_name(i, j, letter)
            if fields.get(name) is not None:
                raise ParameterError(f"{comp}: {name} is given twice, by itself and by {key}")
            derived[name] = m[i][j]
        if letter == "k" and not (m[0][0] > 0 and m[1][1] > 0):
            raise ParameterError(f"{comp}: {key}[0][0] and [1][1] (kx, ky) must be > 0")
    return derived, {}


def _entry_dims(damping: bool) -> tuple:
    n = len(DIRECTIONS)
    return tuple(tuple(_dim(i, j, damping) for j in range(n)) for i in range(n))


#: The dimensions of a ``geometry`` table's keys (its reader converts them to SI; the
#: keys themselves: :data:`geartrain.geometry.bearings.TYPES`).
GEOMETRY_DIMS = {
    "ball_diameter": "length",
    "roller_length": "length",
    "pitch_diameter": "length",
    "clearance": "length",
    "contact_angle": "angle (degrees)",
    "phase": "angle (degrees)",
    "load": ("force", "force", "force", "torque", "torque"),
}

BEARING_DESIGN = Design(
    keys=("matrix", "damping_matrix", "geometry"),
    derives=tuple(f.name for f in FIELDS),
    derive=_derive,
    dims={
        "matrix": _entry_dims(False),
        "damping_matrix": _entry_dims(True),
        # one rolling bearing's table, or a list of them (each converted as a table)
        "geometry": GEOMETRY_DIMS,
    },
)

BEARING = Kind(
    name="bearing",
    fields=FIELDS,
    ends=("body", "to"),
    coords=(("x", "y"), ("x", "y")),
    coords_3d=(SUPPORT_3D, SUPPORT_3D),
    ground_end=1,
    default_name="{0}",
    params={f.name: Param(f.name) for f in FIELDS},
    deflections=_deflections,
    energies=_energies,
    reports={"bearing_force": {"x": Report("x"), "y": Report("y")}},
    reports_3d={
        "bearing_force": {"z": Report("z")},
        "bearing_moment": {
            "x": Report("theta_x", dim="torque"),
            "y": Report("theta_y", dim="torque"),
        },
    },
    family="bending",
    # every stiffness entry: the planar model's kx, ky (kxy) and the 3-D ones alike
    scale_tags={"bearing": tuple(f.name for f in FIELDS if f.name.startswith("k"))},
    file=FileForm("bearings", ends=("body", "to"), required_ends=1, inline="bearing"),
    plural="bearings",
    description="support of a body in x and y (3-D: and z, theta_x, theta_y), to ground "
    "or to another body",
    design=BEARING_DESIGN,
)
