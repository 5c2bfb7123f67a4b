"""Bearing: lumped shaft-bending and bearing support of a body, to ground or to another
body (a planet on its carrier), with stiffness and damping in the global x and y.

Deflections ``x = x_body - x_to`` and ``y = y_body - y_to`` (``to`` ground: its
coordinates are zero); the reported force is the one the support exerts on ``to``,
``kx x + cx x_dot`` (and y), which is the thesis's dynamic bearing force. A gear's
bearing to ground is usually written inline in its train-file table,
``bearing = {kx = ..., ky = ...}`` (or ``"rigid"``: its centre does not move).
"""

from __future__ import annotations

from geartrain.components.base import Field, FileForm, Kind, Param, Report


def _deflections(s):
    a, b = s.end(0), s.end(1)
    return {"x": a["x"] - b["x"], "y": a["y"] - b["y"]}


def _energies(s):
    p, d, dd = s.p, s.d, s.dd
    V = p["kx"] * d["x"] ** 2 / 2 + p["ky"] * d["y"] ** 2 / 2
    R = p["cx"] * dd["x"] ** 2 / 2 + p["cy"] * dd["y"] ** 2 / 2
    return 0, V, R, 0


BEARING = Kind(
    name="bearing",
    fields=(
        Field("kx", dim="force/length", symbol=("k_x", "k_{x,%s}"), doc="stiffness along x"),
        Field("ky", dim="force/length", symbol=("k_y", "k_{y,%s}"), doc="stiffness along y"),
        Field(
            "cx",
            0.0,
            "nonnegative",
            "force*time/length",
            ("c_x", "c_{x,%s}"),
            True,
            "damping along x",
        ),
        Field(
            "cy",
            0.0,
            "nonnegative",
            "force*time/length",
            ("c_y", "c_{y,%s}"),
            True,
            "damping along y",
        ),
    ),
    ends=("body", "to"),
    coords=(("x", "y"), ("x", "y")),
    ground_end=1,
    default_name="{0}",
    params={"kx": Param("kx"), "ky": Param("ky"), "cx": Param("cx"), "cy": Param("cy")},
    deflections=_deflections,
    energies=_energies,
    reports={"bearing_force": {"x": Report("x"), "y": Report("y")}},
    family="bending",
    scale_tags={"bearing": ("kx", "ky")},
    file=FileForm("bearings", ends=("body", "to"), required_ends=1, inline="bearing"),
    plural="bearings",
    description="support of a body in x and y, to ground or to another body",
)
