"""Input and output channels of an assembled system.

An *input channel* is one excitation amplitude of one element instance: the STE or the
friction force of a mesh, the torque on a body. The system's load is
``F(omega) = (G + i omega G_rate) u(omega)`` with ``u`` the channel amplitudes.

An *output channel* is one reported quantity: a bearing force component, a mesh force,
a DTE, a shaft torque, a displacement. Each is
``y(omega) = (Cq + i omega Cv) q(omega) + (D + i omega D_rate) u(omega)``.

Both come from the element derivations (``derive.py``) through the element groups, so
forces are recovered from the same energies that gave M and K.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .assembly import ElementGroup, scatter_rows
from .derive import numeric

#: (element type, element output) -> (reported kind, part). Bearing x/y are reported as
#: LOA/OLOA: they are the LOA and OLOA exactly when every mesh angle is 0 (the thesis).
REPORTED = {
    ("bearing", "force_x"): ("bearing_force", "loa"),
    ("bearing", "force_y"): ("bearing_force", "oloa"),
    ("mesh", "force"): ("mesh_force", None),
    ("mesh", "dte"): ("dte", None),
    ("shaft", "torque"): ("shaft_torque", None),
}


@dataclass
class Channels:
    """Input and output channel matrices of one system (arrays may carry batch axes)."""

    inputs: list[tuple[str, str, str]]  # (element type, instance name, input)
    outputs: list[tuple[str, str, str | None]]  # (kind, component, part)
    G: np.ndarray  # (..., N, n_in)
    G_rate: np.ndarray
    Cq: np.ndarray  # (..., n_out, N)
    Cv: np.ndarray
    D: np.ndarray  # (..., n_out, n_in)
    D_rate: np.ndarray

    def input_index(self, etype: str, name: str, inp: str) -> int:
        return self.inputs.index((etype, name, inp))


def build_channels(
    groups: dict[str, ElementGroup], dofs: list[str], kinds: set[str] | None = None
) -> Channels:
    """Channel matrices for every input, and for every reported output of ``groups``
    whose kind is in ``kinds`` (default all, ``"displacement"`` included)."""
    n = len(dofs)
    inputs, g_parts, gr_parts = [], [], []
    col_of = {}
    for etype, grp in groups.items():
        names = numeric(etype).etype.inputs
        if not names:
            continue
        B, Br = grp.matrix("B"), grp.matrix("B_rate")  # (..., n_e, n_coords, n_inputs)
        for k, inp in enumerate(names):
            col_of[(etype, inp)] = len(inputs)
            inputs += [(etype, name, inp) for name in grp.names]
            g_parts.append(np.swapaxes(scatter_rows(grp, B[..., k], n), -1, -2))
            gr_parts.append(np.swapaxes(scatter_rows(grp, Br[..., k], n), -1, -2))

    outputs, rows = [], {"Cq": [], "Cv": [], "D": [], "D_rate": []}
    n_in = len(inputs)
    for etype, grp in groups.items():
        et = numeric(etype).etype
        sym_outputs = [o for (t, o) in REPORTED if t == etype]
        for oname in sym_outputs:
            kind, part = REPORTED[(etype, oname)]
            if kinds is not None and kind not in kinds:
                continue
            outputs += [(kind, name, part) for name in grp.names]
            for key in ("Cq", "Cv"):
                rows[key].append(scatter_rows(grp, grp.output(oname, key), n))
            for key in ("D", "D_rate"):
                local = grp.output(oname, key)  # (..., n_e, n_inputs_of_type)
                full = np.zeros(local.shape[:-1] + (n_in,))
                for k, inp in enumerate(et.inputs):
                    start = col_of[(etype, inp)]
                    e = np.arange(len(grp.names))
                    full[..., e, start + e] = local[..., k]
                rows[key].append(full)

    if kinds is None or "displacement" in kinds:  # every DOF: an identity block
        outputs += [("displacement", d.rsplit(".", 1)[0], d.rsplit(".", 1)[1]) for d in dofs]
        rows["Cq"].append(np.eye(n))
        rows["Cv"].append(np.zeros((n, n)))
        rows["D"].append(np.zeros((n, n_in)))
        rows["D_rate"].append(np.zeros((n, n_in)))

    def cat(parts, axis, empty_shape):
        if not parts:
            return np.zeros(empty_shape)
        batch = np.broadcast_shapes(*(p.shape[:-2] for p in parts))
        return np.concatenate([np.broadcast_to(p, batch + p.shape[-2:]) for p in parts], axis=axis)

    return Channels(
        inputs=inputs,
        outputs=outputs,
        G=cat(g_parts, -1, (n, 0)),
        G_rate=cat(gr_parts, -1, (n, 0)),
        Cq=cat(rows["Cq"], -2, (0, n)),
        Cv=cat(rows["Cv"], -2, (0, n)),
        D=cat(rows["D"], -2, (0, n_in)),
        D_rate=cat(rows["D_rate"], -2, (0, n_in)),
    )
