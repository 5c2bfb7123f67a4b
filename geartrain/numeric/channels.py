"""Input and output channels of an assembled system.

An *input channel* is one excitation amplitude of one component: the STE of a mesh,
the size of its friction force, the torque on a body. The system's load is
``F(omega) = (G + i omega G_rate) u(omega)`` with ``u`` the channel amplitudes.

An *output channel* is one reported quantity: a bearing force component, a mesh force,
a DTE, a shaft torque, a displacement. Each is
``y(omega) = (Cq + i omega Cv) q(omega) + (D + i omega D_rate) u(omega)``.

Both come from the kinds' derivations (``derive.py``) through the element groups, so
forces are recovered from the same energies that gave M and K. The damping parts are
kept apart (:meth:`Channels.damped_by`): element damping uses the elements' own
dissipation, Rayleigh's ``beta K`` the elastic rows rated, modal damping neither.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from geartrain.components import KINDS
from geartrain.numeric.assembly import ElementGroup
from geartrain.numeric.matrices import scatter_columns

#: The output kind of every DOF's own displacement.
DISPLACEMENT = "displacement"


def output_kinds() -> tuple[str, ...]:
    """Every output kind the registered kinds report (the planar ones, then those only
    a 3-D train has: ``bearing_moment`` ...), then ``"displacement"``."""

    seen: list[str] = []
    for k in KINDS.values():
        seen += [o for o in k.reports if o not in seen]
    for k in KINDS.values():  # a 3-D train's own kinds: requested by name like any
        seen += [o for o in k.reports_3d if o not in seen]
    return tuple(seen) + (DISPLACEMENT,)


@dataclass
class Channels:
    """Input and output channel matrices of one system (arrays may carry batch axes).

    ``G`` is the load of the elastic and applied-work terms, ``G_R`` the rate load of
    the elements' own dissipation and ``G_V`` the elastic part of ``G`` (whose rate
    Rayleigh damping adds). ``Cq, D`` are the elastic (or deflection) rows of the
    outputs, ``Cv, D_rate`` their element-damping rows, and ``damped`` marks the force
    outputs (which Rayleigh damping rates).
    """

    inputs: list[tuple[str, str, str]]  # (kind, component, input)
    defaults: np.ndarray  # (..., n_in) default amplitudes from the fields
    outputs: list[tuple[str, str, str | None]]  # (output kind, component, part)
    G: np.ndarray  # (..., N, n_in)
    G_V: np.ndarray
    G_R: np.ndarray
    Cq: np.ndarray  # (..., n_out, N)
    Cv: np.ndarray
    D: np.ndarray  # (..., n_out, n_in)
    D_rate: np.ndarray
    damped: np.ndarray  # (n_out,) bool
    phases: np.ndarray | None = None  # (..., n_in) cycle fractions (Kind.phases)

    def input_index(self, kind: str, name: str, inp: str) -> int:
        return self.inputs.index((kind, name, inp))

    def damped_by(self, element: bool, beta: float):
        """``(G_rate, Cv, D_rate)`` under a damping model: the elements' own
        dissipation (``element``) and/or Rayleigh's stiffness-proportional ``beta``.
        ``Cv`` is None when no output has a velocity part (modal damping)."""
        if hasattr(self.G_R, "tocsr"):  # the sparse channels of one large train
            from scipy import sparse as sp

            if not element and beta == 0:
                return sp.csr_matrix(self.G_R.shape), None, sp.csr_matrix(self.D_rate.shape)
            w = 1.0 if element else 0.0
            rows = sp.diags(self.damped.astype(float))
            G_rate = (w * self.G_R + beta * self.G_V).tocsr()
            Cv = (w * self.Cv + beta * (rows @ self.Cq)).tocsr()
            return G_rate, Cv, (w * self.D_rate + beta * (rows @ self.D)).tocsr()
        if not element and beta == 0:
            return np.zeros_like(self.G_R), None, np.zeros_like(self.D_rate)
        w = 1.0 if element else 0.0
        rows = self.damped[:, None]
        G_rate = w * self.G_R + beta * self.G_V
        Cv = w * self.Cv + beta * np.where(rows, self.Cq, 0.0)
        D_rate = w * self.D_rate + beta * np.where(rows, self.D, 0.0)
        return G_rate, Cv, D_rate


def _cat(parts, axis, empty_shape):
    if not parts:
        return np.zeros(empty_shape)
    batch = np.broadcast_shapes(*(p.shape[:-2] for p in parts))
    return np.concatenate([_to(p, batch + p.shape[-2:]) for p in parts], axis=axis)


def _to(a: np.ndarray, shape: tuple) -> np.ndarray:
    """``a`` broadcast to ``shape``, without a view when it has that shape already."""
    return a if a.shape == shape else np.broadcast_to(a, shape)


def build_channels(
    groups: dict[str, ElementGroup],
    dofs: list[str],
    kinds: set[str] | None = None,
    *,
    sparse: bool = False,
) -> Channels:
    """Channel matrices for every input, and for every reported output of ``groups``
    whose kind is in ``kinds`` (default all, ``"displacement"`` included).

    With ``sparse`` (one train, no case axis) every matrix is a ``scipy.sparse`` CSR
    matrix: each input loads and each output reads a handful of DOFs, so a large
    train's dense channels (every input by every DOF) would cost O(N^2) memory."""
    if sparse:
        return _sparse_channels(groups, dofs, kinds)
    n = len(dofs)
    inputs, col_of = _input_channels(groups)
    parts = {"G_V": [], "G_W": [], "G_R": []}
    defaults = []
    for grp in groups.values():
        names = tuple(grp.kind.inputs)
        if not names:
            continue
        # the three load matrices side by side: one scatter, then split
        k = len(names) * len(grp.names)
        both = scatter_columns(
            grp, np.concatenate([grp.matrix(b) for b in ("B_V", "B_W", "B_R")], -1), n
        )
        for j, key in enumerate(("G_V", "G_W", "G_R")):
            parts[key].append(both[..., j * k : (j + 1) * k])
        dflt = grp.input_defaults()  # (..., n_e, n_inputs) -> input-major
        defaults.append(np.swapaxes(dflt, -1, -2).reshape(dflt.shape[:-2] + (-1,)))

    outputs, rows = [], {"Cq": [], "Cv": [], "D": [], "D_rate": []}
    damped = []
    n_in = len(inputs)
    e_of = {}
    for grp, chosen in _reported(groups, kinds):
        n_e = len(grp.names)
        _label(outputs, damped, grp, chosen)
        # Cq and Cv side by side, (..., n_e, n_coords, 2 k) -> rows (..., 2 k n_e, N)
        local = np.concatenate([grp.outputs(r)[..., chosen, :] for r in ("Cq", "Cv")], -2)
        both = np.swapaxes(scatter_columns(grp, np.swapaxes(local, -1, -2), n), -1, -2)
        half = len(chosen) * n_e
        rows["Cq"].append(both[..., :half, :])
        rows["Cv"].append(both[..., half:, :])
        e = e_of.setdefault(n_e, np.arange(n_e))
        for r in ("D", "D_rate"):
            local = grp.outputs(r)[..., chosen, :]  # (..., n_e, k, n_inputs_of_kind)
            full = np.zeros(local.shape[:-3] + (len(chosen), n_e, n_in))
            for k, inp in enumerate(grp.kind.inputs):
                full[..., e, col_of[(grp.kind.name, inp)] + e] = np.swapaxes(local[..., k], -1, -2)
            rows[r].append(full.reshape(local.shape[:-3] + (len(chosen) * n_e, n_in)))

    if kinds is None or DISPLACEMENT in kinds:  # every DOF: an identity block
        outputs += [(DISPLACEMENT, d.rsplit(".", 1)[0], d.rsplit(".", 1)[1]) for d in dofs]
        damped += [False] * n
        rows["Cq"].append(np.eye(n))
        rows["Cv"].append(np.zeros((n, n)))
        rows["D"].append(np.zeros((n, n_in)))
        rows["D_rate"].append(np.zeros((n, n_in)))

    if defaults:
        batch = np.broadcast_shapes(*(np.shape(d)[:-1] for d in defaults))
        dflt = np.concatenate([_to(d, batch + d.shape[-1:]) for d in defaults], -1)
    else:
        dflt = np.zeros(0)
    G_V = _cat(parts["G_V"], -1, (n, 0))
    return Channels(
        inputs=inputs,
        defaults=dflt,
        outputs=outputs,
        G=G_V + _cat(parts["G_W"], -1, (n, 0)),
        G_V=G_V,
        G_R=_cat(parts["G_R"], -1, (n, 0)),
        Cq=_cat(rows["Cq"], -2, (0, n)),
        Cv=_cat(rows["Cv"], -2, (0, n)),
        D=_cat(rows["D"], -2, (0, n_in)),
        D_rate=_cat(rows["D_rate"], -2, (0, n_in)),
        damped=np.array(damped, dtype=bool),
        phases=input_phases(groups),
    )


def _reported(groups, kinds):
    """``(group, indices of its outputs)`` of every group reporting a requested kind."""
    for grp in groups.values():
        out = grp.numeric.outputs
        chosen = [i for i, (okind, _) in enumerate(out) if kinds is None or okind in kinds]
        if chosen:
            yield grp, chosen


def _label(outputs: list, damped: list, grp, chosen: list[int]) -> None:
    """Append the labels ``(kind, component, part)`` of a group's chosen outputs, output
    by output, and whether each is a force that Rayleigh damping rates."""
    num = grp.numeric
    for i in chosen:
        outputs += [(num.outputs[i][0], name, num.outputs[i][1]) for name in grp.names]
        damped += [num.damped[num.outputs[i]]] * len(grp.names)


def input_phases(groups) -> np.ndarray:
    """The phase of every input channel, as a fraction of its element's cycle
    (:attr:`Kind.phases`; 0 for an input without one), in channel order, ``(..., n_in)``."""
    parts = []
    for grp in groups.values():
        n = len(grp.names)
        for inp in grp.kind.inputs:
            fname = grp.kind.phases.get(inp)
            parts.append(grp.fields[fname] if fname else np.zeros(n))
    if not parts:
        return np.zeros(0)
    batch = np.broadcast_shapes(*(np.shape(p)[:-1] for p in parts))
    return np.concatenate([np.broadcast_to(p, batch + np.shape(p)[-1:]) for p in parts], -1)


def _input_channels(groups) -> tuple[list, dict]:
    """Every input of every instance, ``(kind, component, input)``, and the column where
    each (kind, input) pair's instances start: the order both builders share."""
    inputs, col_of = [], {}
    for grp in groups.values():
        for inp in grp.kind.inputs:
            col_of[(grp.kind.name, inp)] = len(inputs)
            inputs += [(grp.kind.name, name, inp) for name in grp.names]
    return inputs, col_of


def _sparse_channels(groups, dofs, kinds) -> Channels:
    """:func:`build_channels` for one train, as CSR matrices built from their entries."""
    from scipy import sparse as sp

    n = len(dofs)
    inputs, col_of = _input_channels(groups)
    defaults = []
    entries = {k: ([], [], []) for k in ("G_V", "G_W", "G_R")}
    for grp in groups.values():
        names = tuple(grp.kind.inputs)
        if not names:
            continue
        inst, local = np.nonzero(grp.dofs >= 0)
        rows = grp.dofs[inst, local]
        for key, part in (("G_V", "B_V"), ("G_W", "B_W"), ("G_R", "B_R")):
            B = grp.matrix(part)  # (n_e, n_coords, n_inputs)
            for k, inp in enumerate(names):
                r, c, v = entries[key]
                r.append(rows)
                c.append(col_of[(grp.kind.name, inp)] + inst)
                v.append(B[inst, local, k])
        dflt = grp.input_defaults()
        defaults.append(np.swapaxes(dflt, -1, -2).reshape(-1))
    n_in = len(inputs)

    def build(parts, shape):
        r, c, v = parts
        if not r:
            return sp.csr_matrix(shape)
        m = sp.csr_matrix((np.concatenate(v), (np.concatenate(r), np.concatenate(c))), shape=shape)
        m.eliminate_zeros()
        return m

    G = {k: build(entries[k], (n, n_in)) for k in entries}
    outputs, damped = [], []
    out_entries = {k: ([], [], []) for k in ("Cq", "Cv", "D", "D_rate")}
    for grp, chosen in _reported(groups, kinds):
        n_e = len(grp.names)
        start = len(outputs)
        _label(outputs, damped, grp, chosen)
        inst, local = np.nonzero(grp.dofs >= 0)
        for key in ("Cq", "Cv"):
            rows_of = grp.outputs(key)  # (n_e, n_outputs, n_coords)
            r, c, v = out_entries[key]
            for j, i in enumerate(chosen):
                r.append(start + j * n_e + inst)
                c.append(grp.dofs[inst, local])
                v.append(rows_of[inst, i, local])
        e = np.arange(n_e)
        for key in ("D", "D_rate"):
            loc = grp.outputs(key)  # (n_e, n_outputs, n_inputs_of_kind)
            r, c, v = out_entries[key]
            for j, i in enumerate(chosen):
                for k, inp in enumerate(grp.kind.inputs):
                    r.append(start + j * n_e + e)
                    c.append(col_of[(grp.kind.name, inp)] + e)
                    v.append(loc[:, i, k])
    if kinds is None or DISPLACEMENT in kinds:
        start = len(outputs)
        outputs += [(DISPLACEMENT, d.rsplit(".", 1)[0], d.rsplit(".", 1)[1]) for d in dofs]
        damped += [False] * n
        r, c, v = out_entries["Cq"]
        r.append(start + np.arange(n))
        c.append(np.arange(n))
        v.append(np.ones(n))
    n_out = len(outputs)
    rows = {
        k: build(out_entries[k], (n_out, n if k in ("Cq", "Cv") else n_in)) for k in out_entries
    }
    return Channels(
        inputs=inputs,
        defaults=np.concatenate(defaults) if defaults else np.zeros(0),
        outputs=outputs,
        G=(G["G_V"] + G["G_W"]).tocsr(),
        G_V=G["G_V"],
        G_R=G["G_R"],
        Cq=rows["Cq"],
        Cv=rows["Cv"],
        D=rows["D"],
        D_rate=rows["D_rate"],
        damped=np.array(damped, dtype=bool),
        phases=input_phases(groups),
    )


def same_direction(a, b, tol: float = 1e-12) -> np.ndarray:
    """Whether angles ``a`` and ``b`` (radians) point the same way, modulo a turn.

    Parameters
    ----------
    a, b : float or array_like
        Angles, radians (lines of action, say).
    tol : float
        The largest difference, radians, that is the same direction.

    Returns
    -------
    ndarray of bool
    """
    return np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b))))) <= tol


def lines_of_action(groups: dict[str, ElementGroup]) -> dict[str, dict[str, np.ndarray]]:
    """For every body, the LOA angle (radians) of each element with a line of action
    that joins it: ``{body: {element: psi}}`` (``psi`` may carry case axes)."""
    out: dict[str, dict[str, np.ndarray]] = {}
    for grp in groups.values():
        fname = grp.kind.line_of_action
        if fname is None:
            continue
        psi = np.radians(grp.fields[fname])
        for i, (name, ends) in enumerate(zip(grp.names, grp.ends)):
            for body in ends:
                out.setdefault(body, {})[name] = psi[..., i]
    return out
