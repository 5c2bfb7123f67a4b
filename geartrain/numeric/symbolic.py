"""The symbolic global model of any train, from the same element energies and DOF map
as the numeric path, so the two cannot disagree.

Every parameter of every component becomes one sympy symbol, named from the train and
the field's own symbol stem (:attr:`Field.symbol` in its kind's file); for the built-in
kinds:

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

Names are unique because component names are, and each field has its own prefix;
:attr:`SymbolicModel.parameters` maps every symbol back to ``(component, field)``.
Zero values of fields marked ``hide_zero`` (absent damping, friction arms, and mesh
angles of 0) are written as 0. The load is that of the default excitation: every input
with a default field (a mesh's STE, and the STE that sizes its friction force, Eq. 2.2:
``F_f = mu k_m eps``), with that field's symbol as amplitude.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from geartrain.components import KINDS, is_inline
from geartrain.errors import ParameterError
from geartrain.numeric.assembly import element_groups
from geartrain.numeric.derive import symbolic as element_symbolic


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
    F_parts: dict = field(default_factory=dict)
    parameters: dict = field(default_factory=dict)
    values: dict = field(default_factory=dict)
    latex_names: dict = field(default_factory=dict)
    train: Any = None

    @property
    def F_ste(self):
        """The STE load along the LOA."""
        return self._part("ste")

    @property
    def F_friction(self):
        """The friction load sized by the STE."""
        return self._part("friction_ste")

    def _part(self, name):
        import sympy as sp

        return self.F_parts.get(name, sp.zeros(len(self.dofs), 1))

    @property
    def F(self):
        import sympy as sp

        return sum(self.F_parts.values(), sp.zeros(len(self.dofs), 1))

    def symbol(self, component: str, fieldname: str):
        """The symbol of a train field, e.g. ``symbol("p1-g1", "stiffness")``."""
        for s, key in self.parameters.items():
            if key == (component, fieldname):
                return s
        if self.train is not None:
            where = self.train.resolve(component, fieldname)
            for s, key in self.parameters.items():
                if self.train.resolve(*key) == where:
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
    if coord.startswith("theta_"):  # a 3-D tilt: theta_{x,p1}
        return f"\\theta_{{{coord[6:]},{_tex(node)}}}"
    stem = "\\theta" if coord == "theta" else coord
    return f"{stem}_{{{_tex(node)}}}"


def _tex(name: str) -> str:
    """A component name as upright text, safe inside a LaTeX subscript."""
    # characters with a meaning in LaTeX: escaped, or spelled by a math symbol, so that
    # no two names print alike
    spelled = {"\\": "\\backslash{}", "^": "\\wedge{}", "~": "\\sim{}"}
    out = "".join(spelled.get(ch, "\\" + ch if ch in "_#&%${}" else ch) for ch in name)
    return "\\mathrm{" + out + "}"


def _address(train, kind, name: str, fieldname: str) -> tuple[str, str]:
    """How a user names a field: an inline support through its body (``p1``,
    ``bearing.kx``), anything else as ``(component, field)``."""
    ends = () if kind.is_body else train.element(name).ends
    if not kind.is_body and is_inline(kind, name, ends):
        return ends[0], f"{kind.file.inline}.{fieldname}"
    return name, fieldname


def symbolic_model(train, symbolic_angles: bool = False) -> SymbolicModel:
    """Assemble the symbolic global model of ``train``.

    A 3-D train (``dimension = "3d"``) gives its six-coordinate matrices from the same
    3-D element energies as its numeric assembly (helical mesh, bearing matrix, beam
    elements); a beam kind's symbolic derivation takes tens of seconds once per process.

    Parameters
    ----------
    symbolic_angles : bool
        Keep every mesh angle as a symbol ``psi``, zero ones included; by default an
        angle of 0 is written as 0 (``cos 0 = 1`` for the thesis trains), which keeps
        the matrices readable, and any other angle is a symbol.

    Returns
    -------
    SymbolicModel
    """
    import sympy as sp

    train.validate()
    groups = element_groups(train)
    if groups.rigid:
        names = [f"{g.kind.name} {n!r}" for g in groups.rigid.values() for n in g.names]
        raise ParameterError(
            f"train {train.name!r}: the symbolic model does not eliminate rigid connections "
            f"({', '.join(names)}); give them a stiffness to see the matrices"
        )
    dofs = train.dofs
    n = len(dofs)
    q = sp.Matrix([sp.Symbol(d, real=True) for d in dofs])
    latex = {q[i]: _dof_latex(d) for i, d in enumerate(dofs)}
    M, C, K = sp.zeros(n, n), sp.zeros(n, n), sp.zeros(n, n)
    F_parts: dict[str, Any] = {}
    params, values, made = {}, {}, {}

    def field_symbol(component, kind, fname, value, angle=False):
        """The symbol of ``kind``'s field ``fname`` on ``component`` (made once)."""
        f = kind.field(fname)
        if f.hide_zero and value == 0.0 and not (angle and symbolic_angles):
            return sp.Integer(0)
        key = (component, fname, kind.is_body)
        if key not in made:
            prefix, stem = f.symbol or (fname, fname)
            s = sp.Symbol(f"{prefix}[{component}]", real=True)
            params[s] = _address(train, kind, component, fname)
            values[s] = value
            latex[s] = (stem % _tex(component)) if "%s" in stem else f"{stem}_{{{_tex(component)}}}"
            made[key] = s
        return made[key]

    for grp in groups.values():
        kind = grp.kind
        sym = element_symbolic(kind)
        inputs = list(kind.inputs)
        for i, name in enumerate(grp.names):
            subs = {}
            for pname, local in sym.symbols.p.items():
                p = kind.params[pname]
                owner = name if p.end is None else grp.ends[i][p.end]
                okind = kind if p.end is None else KINDS[train.body(owner)["kind"]]
                raw = (
                    float(grp.fields[p.field][i])
                    if p.end is None
                    else float(train.body(owner)[p.field])
                )
                angle = p.scale != 1.0
                s = field_symbol(owner, okind, p.field, raw * p.scale, angle=angle)
                subs[local] = s
            mats = {k: sym.matrices[k].xreplace(subs) for k in ("M", "K", "C", "B_V", "B_W")}
            B = mats["B_V"] + mats["B_W"]
            amps = {}
            for inp, fname in kind.inputs.items():
                if fname:
                    amps[inp] = field_symbol(name, kind, fname, float(grp.fields[fname][i]))
            dof_idx = grp.dofs[i]
            for a, ga in enumerate(dof_idx):
                if ga < 0:
                    continue
                for b, gb in enumerate(dof_idx):
                    if gb < 0:
                        continue
                    M[ga, gb] += mats["M"][a, b]
                    K[ga, gb] += mats["K"][a, b]
                    C[ga, gb] += mats["C"][a, b]
                for inp, amp in amps.items():
                    F_parts.setdefault(inp, sp.zeros(n, 1))
                    F_parts[inp][ga] += B[a, inputs.index(inp)] * amp
    simplify = lambda X: X.applyfunc(sp.expand)  # noqa: E731
    return SymbolicModel(
        dofs,
        q,
        simplify(M),
        simplify(C),
        simplify(K),
        {k: simplify(v) for k, v in F_parts.items()},
        params,
        values,
        latex,
        train,
    )
