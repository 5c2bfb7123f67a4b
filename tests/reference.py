"""An independent, deliberately plain assembly of M and K, written from the formulas in
the spec (thesis.md Sec. 3) with explicit loops. Tests compare the library against it:
it shares no code with geartrain's energy/derivation path."""

import math

import numpy as np


def reference_mk(train):
    dofs = train.dofs
    idx = {d: i for i, d in enumerate(dofs)}
    n = len(dofs)
    M = np.zeros((n, n))
    K = np.zeros((n, n))
    g = train.graph

    def add_outer(vec, k):
        for a, va in vec.items():
            for b, vb in vec.items():
                K[idx[a], idx[b]] += k * va * vb

    for node in train.bodies:
        d = g.nodes[node]
        if d["kind"] == "inertia":
            M[idx[f"{node}.theta"], idx[f"{node}.theta"]] += d["inertia"]
            continue
        M[idx[f"{node}.theta"], idx[f"{node}.theta"]] += d["inertia"]
        if d["bearing"] == "rigid":
            continue
        for c in "xy":
            M[idx[f"{node}.{c}"], idx[f"{node}.{c}"]] += d["mass"]
        if isinstance(d["bearing"], dict):
            K[idx[f"{node}.x"], idx[f"{node}.x"]] += d["bearing"]["kx"]
            K[idx[f"{node}.y"], idx[f"{node}.y"]] += d["bearing"]["ky"]

    for a, b, d in train.iter_meshes():
        psi = math.radians(d["angle"])
        vec = {}
        for node, s in ((a, 1.0), (b, -1.0)):
            if f"{node}.x" in idx:
                vec[f"{node}.x"] = s * math.cos(psi)
                vec[f"{node}.y"] = s * math.sin(psi)
        vec[f"{a}.theta"] = g.nodes[a]["base_radius"]
        vec[f"{b}.theta"] = g.nodes[b]["base_radius"]
        add_outer(vec, d["stiffness"])

    for a, b, d in train.iter_shafts():
        vec = {f"{a}.theta": 1.0}
        if f"{b}.theta" in idx:
            vec[f"{b}.theta"] = -1.0
        add_outer(vec, d["stiffness"])
    return M, K
