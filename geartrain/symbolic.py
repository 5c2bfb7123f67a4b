"""The symbolic global model of any train, from the same element energies and DOF map
as the numeric path, so the two cannot disagree.

Every parameter of every component becomes one sympy symbol, named from the train:

============================  ================  ======================
parameter                     symbol name       LaTeX
============================  ================  ======================
gear/inertia inertia          ``J[p1]``         ``J_{p1}``
gear mass                     ``m[p1]``         ``m_{p1}``
gear base radius              ``r[p1]``         ``r_{p1}``
bearing stiffness / damping   ``k_x[p1]`` ...   ``k_{x,p1}``
mesh stiffness / damping      ``k_m[p1-g1]``    ``k_{m,p1-g1}``
mesh angle                    ``psi[p1-g1]``    ``\\psi_{p1-g1}``
friction moment arms          ``l_a[p1-g1]``    ``l_{a,p1-g1}``
shaft stiffness / damping     ``k_t[g1=p2]``    ``k_{t,g1=p2}``
STE, friction coefficient     ``eps[p1-g1]``,   ``\\varepsilon_{p1-g1}``,
                              ``mu[p1-g1]``     ``\\mu_{p1-g1}``
DOF                           ``p1.x`` ...      ``x_{p1}``, ``\\theta_{p1}``
============================  ================  ======================

Names are unique because component names are, and each kind has its own prefix;
:attr:`SymbolicModel.parameters` maps every symbol back to ``(component, field)``.
The friction load uses the default reading of Eq. 2.2, ``F_f = mu k_m eps``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from .assembly import element_groups
from .derive import symbolic as element_symbolic

#: element parameter -> (symbol prefix, LaTeX stem, train field) for every element type
_PARAMS = {
    "gear_body": {"m": ("m", "m", "mass"), "J": ("J", "J", "inertia")},
    "inertia": {"J": ("J", "J", "inertia")},
    "bearing": {
        "kx": ("k_x", "k_{x,%s}", "bearing.kx"),
        "ky": ("k_y", "k_{y,%s}", "bearing.ky"),
        "cx": ("c_x", "c_{x,%s}", "bearing.cx"),
        "cy": ("c_y", "c_{y,%s}", "bearing.cy"),
    },
    "mesh": {
        "k": ("k_m", "k_{m,%s}", "stiffness"),
        "c": ("c_m", "c_{m,%s}", "damping"),
        "psi": ("psi", "\\psi_{%s}", "angle"),
        "l_a": ("l_a", "l_{a,%s}", "arm_driver"),
        "l_b": ("l_b", "l_{b,%s}", "arm_driven"),
    },
    "shaft": {"k": ("k_t", "k_{t,%s}", "stiffness"), "c": ("c_t", "c_{t,%s}", "damping")},
}


@dataclass
class SymbolicModel:
    """Symbolic M, C (element damping), K, load F and DOF vector q of a train.

    Attributes
    ----------
    q : sympy.Matrix
        DOF symbols, in :attr:`GearTrain.dofs` order.
    M, C, K : sympy.Matrix
    F : sympy.Matrix
        STE plus friction load, ``F = F_ste + F_friction`` (torques not included).
    F_ste, F_friction : sympy.Matrix
    parameters : dict
        Symbol -> ``(component, field)``.
    values : dict
        Symbol -> the train's value (angles in radians).
    latex_names : dict
        Symbol -> LaTeX, for :func:`sympy.latex` ``symbol_names``.
    """

    dofs: list[str]
    q: Any
    M: Any
    C: Any
    K: Any
    F_ste: Any
    F_friction: Any
    parameters: dict = field(default_factory=dict)
    values: dict = field(default_factory=dict)
    latex_names: dict = field(default_factory=dict)

    @property
    def F(self):
        return self.F_ste + self.F_friction

    def symbol(self, component: str, fieldname: str):
        """The symbol of a train field, e.g. ``symbol("p1-g1", "stiffness")``."""
        for s, key in self.parameters.items():
            if key == (component, fieldname):
                return s
        raise KeyError(f"no symbol for {component!r} {fieldname!r}")

    def substitute(self, keep=(), matrices=("M", "C", "K", "F")) -> dict:
        """Matrices with every parameter replaced by its value, except the symbols in
        ``keep`` (e.g. keep ``k_m`` symbolic in Model A)."""
        keep = set(keep)
        subs = {s: v for s, v in self.values.items() if s not in keep}
        return {m: getattr(self, m).xreplace(subs) for m in matrices}

    def numeric(self) -> dict:
        """``{"M", "C", "K", "F"}`` as numpy arrays, every parameter substituted."""
        import numpy as np

        return {k: np.array(v.evalf(), dtype=float) for k, v in self.substitute().items()}

    def characteristic_polynomial(self, lam=None):
        """``det(K - lam M)`` as a sympy polynomial in ``lam`` (small trains)."""
        import sympy as sp

        lam = sp.Symbol("lambda") if lam is None else lam
        return sp.factor((self.K - lam * self.M).det(method="berkowitz")), lam

    def eigenvalues(self):
        """Closed-form roots ``omega^2`` of the characteristic polynomial (small trains)."""
        import sympy as sp

        poly, lam = self.characteristic_polynomial()
        return [sp.simplify(r) for r in sp.solve(poly, lam)]


def _dof_latex(dof: str) -> str:
    node, coord = dof.rsplit(".", 1)
    stem = "\\theta" if coord == "theta" else coord
    return f"{stem}_{{{_tex(node)}}}"


def _tex(name: str) -> str:
    """A component name as upright text, safe inside a LaTeX subscript."""
    for ch in "\\_#&%$^{}~":
        name = name.replace(ch, "\\" + ch if ch not in "\\^~" else "")
    return "\\mathrm{" + name + "}"


def symbolic_model(train, symbolic_angles: bool = False) -> SymbolicModel:
    """Assemble the symbolic global model of ``train``.

    Parameters
    ----------
    symbolic_angles : bool
        Keep mesh angles as symbols ``psi``; by default their values are substituted
        (``cos 0 = 1`` for the thesis trains), which keeps the matrices readable.
    """
    import sympy as sp

    train.validate()
    dofs = train.dofs
    n = len(dofs)
    q = sp.Matrix([sp.Symbol(d, real=True) for d in dofs])
    latex = {q[i]: _dof_latex(d) for i, d in enumerate(dofs)}
    M, C, K = sp.zeros(n, n), sp.zeros(n, n), sp.zeros(n, n)
    F_ste, F_fric = sp.zeros(n, 1), sp.zeros(n, 1)
    params, values = {}, {}

    def param_symbol(prefix, stem, component, fieldname, value):
        s = sp.Symbol(f"{prefix}[{component}]", real=True)
        params[s] = (component, fieldname)
        values[s] = value
        latex[s] = (stem % _tex(component)) if "%s" in stem else f"{stem}_{{{_tex(component)}}}"
        return s

    for etype, grp in element_groups(train).items():
        sym = element_symbolic(etype)
        for i, name in enumerate(grp.names):
            a, b, d = train.edge(name) if etype in ("mesh", "shaft") else (name, None, {})
            subs = {}
            for p, local in sym.symbols.p.items():
                value = float(grp.params[p][i])
                if etype == "mesh" and p in ("r_a", "r_b"):
                    gear = a if p == "r_a" else b
                    subs[local] = param_symbol("r", "r", gear, "base_radius", value)
                elif etype == "mesh" and p == "psi" and not symbolic_angles:
                    deg = d["angle"]
                    subs[local] = sp.nsimplify(deg) * sp.pi / 180 if deg else sp.Integer(0)
                elif value == 0.0 and p in ("c", "cx", "cy", "l_a", "l_b"):
                    subs[local] = sp.Integer(0)  # absent damping and arms stay out of sight
                else:
                    prefix, stem, fieldname = _PARAMS[etype][p]
                    v = math.radians(d["angle"]) if p == "psi" else value
                    subs[local] = param_symbol(prefix, stem, name, fieldname, v)
            if etype == "mesh":
                eps = param_symbol("eps", "\\varepsilon", name, "ste", d["ste"])
                mu = param_symbol("mu", "\\mu", name, "friction", d["friction"])
                inputs = {"ste": eps, "friction": mu * subs[sym.symbols.p["k"]] * eps}
            dof_idx = grp.dofs[i]
            mats = {k: sym.matrices[k].xreplace(subs) for k in ("M", "K", "C", "B")}
            for a, ga in enumerate(dof_idx):
                if ga < 0:
                    continue
                for b, gb in enumerate(dof_idx):
                    if gb < 0:
                        continue
                    M[ga, gb] += mats["M"][a, b]
                    K[ga, gb] += mats["K"][a, b]
                    C[ga, gb] += mats["C"][a, b]
                if etype == "mesh":
                    names = list(sym.etype.inputs)
                    F_ste[ga] += mats["B"][a, names.index("ste")] * inputs["ste"]
                    F_fric[ga] += mats["B"][a, names.index("friction")] * inputs["friction"]
    simplify = lambda X: X.applyfunc(sp.expand)  # noqa: E731
    return SymbolicModel(
        dofs,
        q,
        simplify(M),
        simplify(C),
        simplify(K),
        simplify(F_ste),
        simplify(F_fric),
        params,
        values,
        latex,
    )
