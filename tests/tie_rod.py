"""A second user-defined kind, unlike the built-in ones: a tie rod between two bodies'
x coordinates only, with its own excitation input (a length error ``runout``, the
analogue of a mesh's STE) and deflection named ``stretch``; in the ``bending`` family,
so mode labels must read its direction from its deflection, not from its name."""

from geartrain.components import Field, FileForm, Kind, Param, Report, register, unregister


def _deflections(s):
    return {"stretch": s.end(0)["x"] - s.end(1)["x"]}


def _energies(s):
    k, c, e = s.p["k"], s.p["c"], s.u["runout"]
    return 0, k * (s.d["stretch"] - e) ** 2 / 2, c * (s.dd["stretch"] - s.du["runout"]) ** 2 / 2, 0


TIE_ROD = Kind(
    name="tie_rod",
    fields=(
        Field("rate", dim="force/length", symbol=("k_r", "k_{r,%s}")),
        Field("viscous", 0.0, "nonnegative", "force*time/length", ("c_r", "c_{r,%s}"), True),
        Field("runout", 0.0, "nonnegative", "length", ("e_r", "e_{r,%s}")),
    ),
    ends=("a", "b"),
    coords=(("x",), ("x",)),
    default_name="{0}~{1}",
    params={"k": Param("rate"), "c": Param("viscous")},
    inputs={"runout": "runout"},
    deflections=_deflections,
    energies=_energies,
    reports={"tie_force": {None: Report("stretch")}},
    family="bending",
    file=FileForm("tie_rods", ends=("a", "b"), required_ends=2),
    plural="tie rods",
)


def install():
    register(TIE_ROD, replace=True)


def uninstall():
    unregister(TIE_ROD.name)
