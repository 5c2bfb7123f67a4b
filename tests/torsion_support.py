"""A component kind defined the way a user would, in one file: a torsional support of a
body's rotation to ground (or to another body), with stiffness and damping.

Nothing else in geartrain is edited to use it: registering it is enough for modes,
FRF, outputs, labels, the symbolic model and LaTeX, train files and studies
(``tests/test_new_kind.py``). The worked example of ``docs/theory.md``.
"""

from geartrain.components import Field, FileForm, Kind, Param, Report, register, unregister


def _deflections(s):
    return {"twist": s.end(0)["theta"] - s.end(1)["theta"]}


def _energies(s):
    k, c = s.p["k"], s.p["c"]
    return 0, k * s.d["twist"] ** 2 / 2, c * s.dd["twist"] ** 2 / 2, 0


TORSION_SUPPORT = Kind(
    name="torsion_support",
    fields=(
        Field("stiffness", dim="torque/angle", symbol=("k_s", "k_{s,%s}")),
        Field("damping", 0.0, "nonnegative", "torque*time/angle", ("c_s", "c_{s,%s}"), True),
    ),
    ends=("body", "to"),
    coords=(("theta",), ("theta",)),
    ground_end=1,
    default_name="{0}-{1}",
    params={"k": Param("stiffness"), "c": Param("damping")},
    deflections=_deflections,
    energies=_energies,
    reports={"support_torque": {None: Report("twist", dim="torque")}},
    family="torsional",
    file=FileForm("torsion_supports", ends=("body", "to"), required_ends=1),
    plural="torsion supports",
    description="torsional spring and dashpot from a body's rotation to ground",
)


def install():
    register(TORSION_SUPPORT, replace=True)


def uninstall():
    unregister(TORSION_SUPPORT.name)
