"""Independent test helpers: a deliberately plain assembly of M and K, written from the
formulas in the spec (thesis.md Sec. 3) with explicit loops, in any number type (floats
here, 50-digit mpmath in test_high_precision), sharing no code with geartrain's
energy/derivation path; and a rebuild of a train under other names and orders."""

import math

import numpy as np

import geartrain as gt


def reference_entries(train, val=float, cos=math.cos, sin=math.sin, radians=math.radians):
    """Diagonal of M and the entries of K, ``(m, {(i, j): k})``, in the number type of
    ``val`` (applied to every parameter)."""
    idx = {d: i for i, d in enumerate(train.dofs)}
    m = [val(0)] * len(idx)
    K = {}
    g = train.graph

    def add(vec, k):
        for a, va in vec.items():
            for b, vb in vec.items():
                K[idx[a], idx[b]] = K.get((idx[a], idx[b]), val(0)) + k * va * vb

    for node in train.bodies:
        d = g.nodes[node]
        m[idx[f"{node}.theta"]] = val(d["inertia"])
        if d["kind"] == "inertia" or train.support(node) == "rigid":
            continue
        for c in "xy":
            m[idx[f"{node}.{c}"]] = val(d["mass"])
            if isinstance(train.support(node), dict):
                add({f"{node}.{c}": 1}, val(train.support(node)[f"k{c}"]))

    for a, b, d in train.iter_meshes():
        psi = radians(val(d["angle"]))
        vec = {}
        for node, s in ((a, 1), (b, -1)):
            if f"{node}.x" in idx:
                vec[f"{node}.x"] = s * cos(psi)
                vec[f"{node}.y"] = s * sin(psi)
        vec[f"{a}.theta"] = val(g.nodes[a]["base_radius"])
        vec[f"{b}.theta"] = val(g.nodes[b]["base_radius"])
        add(vec, val(d["stiffness"]))

    for a, b, d in train.iter_shafts():
        vec = {f"{a}.theta": 1}
        if f"{b}.theta" in idx:
            vec[f"{b}.theta"] = -1
        add(vec, val(d["stiffness"]))
    return m, K


def reference_mk(train):
    """Dense float M and K from :func:`reference_entries`."""
    m, entries = reference_entries(train)
    n = len(m)
    K = np.zeros((n, n))
    for (i, j), v in entries.items():
        K[i, j] = v
    return np.diag(m), K


def renamed(train, mapping, order, edges=None):
    """Rebuild ``train`` with node names mapped, bodies added in ``order`` and elements
    in ``edges`` order (default: reversed)."""
    g = train.graph
    new = gt.GearTrain("renamed")
    for n in order:
        d = g.nodes[n]
        if d["kind"] == "gear":
            new.add_gear(
                mapping[n],
                mass=d["mass"],
                inertia=d["inertia"],
                base_radius=d["base_radius"],
                bearing=train.support(n),
            )
        else:
            new.add_inertia(mapping[n], inertia=d["inertia"])
    if edges is None:
        edges = list(reversed(list(train.iter_meshes()) + list(train.iter_shafts())))
    for a, b, d in edges:
        ends = (mapping[a], mapping.get(b, b))
        if d["kind"] == "mesh":
            new.add_mesh(*ends, stiffness=d["stiffness"], angle=d["angle"])
        else:
            new.add_shaft(*ends, stiffness=d["stiffness"])
    return new
